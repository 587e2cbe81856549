//! The mean rotation (Markley, Cheng, Crassidis & Oshman, 2007).

use glam::DQuat;

use crate::eigen::dominant_eigenvector;
use crate::error::Error;
use crate::norm;
use crate::rotation::Rotation;
use crate::weights::check_weights;

impl Rotation {
    /// The weighted mean rotation: the unit quaternion `q` maximising
    /// `Σ wᵢ (q·qᵢ)²`, the dominant eigenvector of `Σ wᵢ qᵢ qᵢᵀ` (Markley et al.
    /// 2007). It minimises the weighted sum of squared chordal distances, does
    /// not depend on the signs of the qᵢ, and is the usual mean of noisy
    /// orientation estimates. Weights default to 1; they must be finite, ≥ 0 and
    /// not all zero. When the answer is not unique (e.g. two rotations 180°
    /// apart with equal weights) one of the optimal rotations is returned.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::from_rotation_vector([0.0, 0.0, 0.1])?;
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, 0.3])?;
    /// let m = Rotation::mean(&[a, b], None)?;
    /// assert!((m.to_rotation_vector()[2] - 0.2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn mean(rotations: &[Rotation], weights: Option<&[f64]>) -> Result<Rotation, Error> {
        if rotations.is_empty() {
            return Err(Error::Empty {
                argument: "rotations",
                needs: "at least one rotation",
            });
        }
        let (weights, _) = check_weights(weights, rotations.len(), "rotations")?;
        let mut m = [[0.0; 4]; 4];
        for (r, w) in rotations.iter().zip(&weights) {
            let q = r.unit();
            let v = [q.w, q.x, q.y, q.z];
            for (i, row) in m.iter_mut().enumerate() {
                for (j, entry) in row.iter_mut().enumerate() {
                    *entry += w * v[i] * v[j];
                }
            }
        }
        let [w, x, y, z] =
            norm::normalize(dominant_eigenvector(&m)).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
    }
}
