//! Modified Rodrigues parameters (`axis · tan(θ/4)`) and Rodrigues (Gibbs)
//! vectors (`axis · tan(θ/2)`).
//!
//! From the canonical quaternion `(w, v)`, `w >= 0`: the modified Rodrigues
//! parameters are `p = v / (1 + w)` (no cancellation: `1 + w >= 1`), the set
//! with `|p| <= 1` (scipy's `as_mrp`); the Gibbs vector is `g = v / w`,
//! infinite at a half turn. Back, `q ∝ (1 − |p|², 2p)` and `q ∝ (1, g)`,
//! normalised; `1 − |p|²` is summed with error-free products so that it
//! keeps its digits near `|p| = 1` (near a half turn), and a huge `p` (the
//! shadow set of a small rotation) is scaled before squaring.

use glam::DQuat;

use crate::error::{finite, Error};
use crate::norm;
use crate::rotation::{canonical, Quaternion, Rotation};

/// Above this largest component, `1 − |p|²` is `−|p|²` to far below
/// rounding and the shadow form `(−1, 2p/|p|²)` is used (no squaring).
const HUGE: f64 = 1.2676506002282294e30; // 2¹⁰⁰

/// `a + b` as a sum and its exact rounding error (Knuth's TwoSum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's split of `a` into two halves of 26 bits (exact for
/// `|a| < 2⁹⁹⁶`).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2²⁷ + 1
    let high = c - (c - a);
    (high, a - high)
}

/// `a²` as a product and its exact rounding error (Dekker; no fused
/// multiply-add, which wasm does not have). Exact while `a²` neither
/// overflows nor underflows; an underflowed error term only costs bits
/// far below those of `1 − |p|²`.
#[inline]
fn two_square(a: f64) -> (f64, f64) {
    let p = a * a;
    let (h, l) = split(a);
    (p, ((h * h - p) + 2.0 * h * l) + l * l)
}

/// `1 − (x² + y² + z²)` to about one rounding of the result, for components
/// below [`HUGE`]: the squares are exact as double-doubles and the sum is
/// compensated, so there is no cancellation near `|p| = 1`.
fn one_minus_squares(p: [f64; 3]) -> f64 {
    let mut sum = 1.0;
    let mut low = 0.0;
    for c in p {
        let (square, error) = two_square(c);
        let (s, e) = two_sum(sum, -square);
        sum = s;
        low += e - error;
    }
    sum + low
}

impl Rotation {
    /// The rotation of modified Rodrigues parameters `p = axis · tan(θ/4)`
    /// (MRP, scipy's `from_mrp`). Any finite `p` is accepted: `|p| <= 1` is
    /// a rotation by at most π, and the shadow set `−p/|p|²` (`|p| > 1`,
    /// huge for small rotations) gives the same rotation.
    ///
    /// ```
    /// use rotations::Rotation;
    /// // tan(π/8) about z: 90° about z; its shadow set −z/tan(π/8) is the same rotation.
    /// let t = (std::f64::consts::PI / 8.0).tan();
    /// let r = Rotation::from_modified_rodrigues([0.0, 0.0, t])?;
    /// assert!((r.to_rotation_vector()[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// let shadow = Rotation::from_modified_rodrigues([0.0, 0.0, -1.0 / t])?;
    /// assert!(shadow.angle_to(&r) < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_modified_rodrigues(p: [f64; 3]) -> Result<Rotation, Error> {
        for (i, value) in p.iter().enumerate() {
            finite(|| format!("modified Rodrigues parameters[{i}]"), *value)?;
        }
        let largest = p[0].abs().max(p[1].abs()).max(p[2].abs());
        let [x, y, z] = p.map(|c| 2.0 * c);
        let q = if largest <= HUGE {
            // (1 − |p|², 2p) / (1 + |p|²), left to be normalised.
            Quaternion {
                w: one_minus_squares(p),
                x,
                y,
                z,
            }
        } else {
            // (−|p|², 2p) ∝ (−1, 2p/|p|²): scaled by 1/4 (exact here) so
            // that |p|/4 cannot overflow; 2p/|p|² = ((p/4)/(|p|/4))/(|p|/4)/2.
            let s = p.map(|c| 0.25 * c);
            let r = norm::norm(&s);
            let [x, y, z] = s.map(|c| 0.5 * ((c / r) / r));
            Quaternion { w: -1.0, x, y, z }
        };
        Rotation::from_quaternion(q)
    }

    /// The modified Rodrigues parameters `p = axis · tan(θ/4)` with `|p| <= 1`
    /// (scipy's `as_mrp`): `v / (1 + w)` of the canonical quaternion. At
    /// exactly a half turn `|p| = 1` (either of the two sets; this is the
    /// one of the canonical quaternion).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_rotation_vector([0.0, std::f64::consts::PI, 0.0])?;
    /// let p = r.to_modified_rodrigues();
    /// assert!((p[1] - 1.0).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_modified_rodrigues(&self) -> [f64; 3] {
        let q = canonical(self.unit());
        let d = 1.0 + q.w;
        [q.x / d, q.y / d, q.z / d]
    }

    /// The rotation of a Rodrigues (Gibbs) vector `g = axis · tan(θ/2)`: the
    /// quaternion `(1, g)` normalised. Any finite `g` is accepted, however
    /// large (it is scaled before squaring); a half turn has no finite
    /// Gibbs vector.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_rodrigues([1.0, 0.0, 0.0])?; // tan(45°): 90° about x
    /// assert!((r.to_rotation_vector()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_rodrigues(g: [f64; 3]) -> Result<Rotation, Error> {
        for (i, value) in g.iter().enumerate() {
            finite(|| format!("Rodrigues vector[{i}]"), *value)?;
        }
        // from_quaternion rescales a huge (1, g) by a power of two before squaring.
        Rotation::from_quaternion(Quaternion {
            w: 1.0,
            x: g[0],
            y: g[1],
            z: g[2],
        })
    }

    /// The Rodrigues (Gibbs) vector `g = axis · tan(θ/2) = v / w` of the
    /// canonical quaternion. A half turn (`w = 0`) has none, and a rotation
    /// so close to one that `v / w` overflows has none in `f64`: both are an
    /// [`Error::NoRodriguesVector`].
    ///
    /// ```
    /// use rotations::{Error, Quaternion, Rotation};
    /// let g = Rotation::from_rotation_vector([0.0, 0.0, std::f64::consts::FRAC_PI_2])?.to_rodrigues()?;
    /// assert!((g[2] - 1.0).abs() < 1e-15);
    /// // Exactly a half turn (w = 0; the rotation vector (π, 0, 0) has w = cos(π/2) = 6e-17).
    /// let half_turn = Rotation::from_quaternion(Quaternion { w: 0.0, x: 1.0, y: 0.0, z: 0.0 })?;
    /// assert!(matches!(half_turn.to_rodrigues(), Err(Error::NoRodriguesVector { .. })));
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_rodrigues(&self) -> Result<[f64; 3], Error> {
        let q: DQuat = canonical(self.unit());
        let g = [q.x / q.w, q.y / q.w, q.z / q.w];
        if q.w > 0.0 && g.iter().all(|c| c.is_finite()) {
            Ok(g.map(|c| c + 0.0))
        } else {
            // π − θ = 2·atan2(w, |v|).
            let distance = 2.0 * q.w.atan2(norm::norm(&[q.x, q.y, q.z]));
            Err(Error::NoRodriguesVector { distance })
        }
    }
}
