//! Rotations fitted to vectors: the shortest arc between two vectors, and the
//! best rotation mapping one set of vectors onto another (Wahba's problem).

use glam::DQuat;

use crate::error::{finite, Error};
use crate::matrix::nearest_quaternion;
use crate::norm;
use crate::rotation::Rotation;
use crate::weights::check_weights;

/// `a·b − c·d` to about one ulp (Kahan's algorithm with fused multiply-add).
fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let error = (-c).mul_add(d, cd);
    a.mul_add(b, -cd) + error
}

/// `a × b` with each component to about one ulp, even for nearly parallel vectors.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        difference_of_products(a[1], b[2], a[2], b[1]),
        difference_of_products(a[2], b[0], a[0], b[2]),
        difference_of_products(a[0], b[1], a[1], b[0]),
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A power of two bringing the largest component of `v` near 1 (exact scaling).
pub(crate) fn power_of_two_scale(v: [f64; 3]) -> f64 {
    let largest = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    2f64.powi(-(largest.log2().floor() as i32).clamp(-1000, 1000))
}

fn check_vector(argument: &str, v: [f64; 3]) -> Result<[f64; 3], Error> {
    for (i, x) in v.iter().enumerate() {
        finite(|| format!("{argument}[{i}]"), *x)?;
    }
    Ok(v)
}

/// The result of [`Rotation::align_vectors`].
#[derive(Clone, Copy, Debug)]
pub struct Alignment {
    /// The rotation `R` minimising `Σ wᵢ |bᵢ − R aᵢ|²`.
    pub rotation: Rotation,
    /// The weighted RMS residual `√(Σ wᵢ |bᵢ − R aᵢ|² / Σ wᵢ)`.
    pub rms: f64,
}

impl Rotation {
    /// The shortest-arc rotation turning the direction of `from` onto the
    /// direction of `to` (lengths do not matter; neither may be zero).
    /// Exact to about an ulp even for nearly opposite vectors (the cross
    /// product is computed with fused multiply-adds and the scalar part
    /// without cancellation). For exactly opposite vectors every axis
    /// perpendicular to them works; the one chosen is `from × eₖ`, with `eₖ` the
    /// coordinate axis least aligned with `from`, and the angle is 180°.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::between([1.0, 0.0, 0.0], [0.0, 2.0, 0.0])?;
    /// let v = r.apply([1.0, 0.0, 0.0])?;
    /// assert!(v[0].abs() < 3e-16 && (v[1] - 1.0).abs() < 3e-16);
    /// let flip = Rotation::between([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0])?;
    /// assert_eq!(flip.to_axis_angle().angle, std::f64::consts::PI);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn between(from: [f64; 3], to: [f64; 3]) -> Result<Rotation, Error> {
        let (a, b) = (check_vector("from", from)?, check_vector("to", to)?);
        if a.iter().all(|x| *x == 0.0) {
            return Err(Error::ZeroLength { argument: "from" });
        }
        if b.iter().all(|x| *x == 0.0) {
            return Err(Error::ZeroLength { argument: "to" });
        }
        let (sa, sb) = (power_of_two_scale(a), power_of_two_scale(b));
        let (a, b) = (a.map(|x| x * sa), b.map(|x| x * sb));
        let c = cross(a, b);
        let d = dot(a, b);
        let lengths = norm::norm(&a) * norm::norm(&b);
        // A cross product whose square underflows (the vectors are parallel or
        // opposite to within ~1e-154 rad) is too imprecise to give an axis:
        // treat it as exactly parallel or opposite.
        if dot(c, c) == 0.0 {
            if d > 0.0 {
                return Ok(Rotation::IDENTITY);
            }
            // Exactly opposite: a half turn about an axis perpendicular to `from`.
            let k = (0..3).fold(0, |k, i| if a[i].abs() < a[k].abs() { i } else { k });
            let mut e = [0.0; 3];
            e[k] = 1.0;
            let [x, y, z] = norm::normalize(cross(a, e))
                .ok_or_else(|| Error::ZeroLength { argument: "from" })?;
            return Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, 0.0)));
        }
        // w = |a||b| + a·b, written without cancellation when a·b < 0.
        let w = if d >= 0.0 {
            lengths + d
        } else {
            dot(c, c) / (lengths - d)
        };
        let [w, x, y, z] = norm::normalize([w, c[0], c[1], c[2]])
            .ok_or_else(|| Error::ZeroLength { argument: "from" })?;
        Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
    }

    /// The rotation `R` that best maps vectors `a[i]` onto `b[i]` in the
    /// weighted least-squares sense, `min Σ wᵢ |bᵢ − R aᵢ|²` (Wahba's problem,
    /// as Kabsch): the Davenport q-method, the dominant eigenvector of a 4×4
    /// symmetric matrix, which always gives a proper rotation. Weights
    /// default to 1. With one pair it is [`Rotation::between`]; when all
    /// pairs are parallel the rotation about that direction is not determined
    /// and one of the optimal rotations is returned.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let truth = Rotation::from_rotation_vector([0.3, -0.2, 0.9])?;
    /// let a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.4, 0.5]];
    /// let b = a.map(|v| truth.apply(v).unwrap());
    /// let fit = Rotation::align_vectors(&a, &b, None)?;
    /// assert!(fit.rotation.angle_to(&truth) < 1e-15 && fit.rms < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn align_vectors(
        a: &[[f64; 3]],
        b: &[[f64; 3]],
        weights: Option<&[f64]>,
    ) -> Result<Alignment, Error> {
        if a.len() != b.len() {
            return Err(Error::UnequalCounts {
                first: "a",
                first_count: a.len(),
                second: "b",
                second_count: b.len(),
            });
        }
        if a.is_empty() {
            return Err(Error::Empty {
                argument: "a",
                needs: "at least one pair of vectors",
            });
        }
        for (i, (va, vb)) in a.iter().zip(b).enumerate() {
            check_vector("a", *va).map_err(|e| e.at_index(i))?;
            check_vector("b", *vb).map_err(|e| e.at_index(i))?;
        }
        let (weights, weight_sum) = check_weights(weights, a.len(), "a")?;
        let rotation = if a.len() == 1 {
            Rotation::between(a[0], b[0])?
        } else {
            // Scaling all a (or all b) by one positive factor does not move the
            // optimum; scale so that B = Σ wᵢ bᵢ aᵢᵀ cannot overflow.
            let largest = |v: &[[f64; 3]]| v.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            let (la, lb) = (largest(a), largest(b));
            if la == 0.0 || lb == 0.0 {
                return Err(Error::ZeroLength {
                    argument: if la == 0.0 { "a" } else { "b" },
                });
            }
            let mut m = [[0.0; 3]; 3];
            for ((va, vb), w) in a.iter().zip(b).zip(&weights) {
                for (r, row) in m.iter_mut().enumerate() {
                    for (c, entry) in row.iter_mut().enumerate() {
                        *entry += w * (vb[r] / lb) * (va[c] / la);
                    }
                }
            }
            if m.iter().flatten().all(|x| *x == 0.0) {
                return Err(Error::Undefined {
                    what: "the weighted vector pairs are all zero; give at least one non-zero pair with a positive weight",
                });
            }
            Rotation::from_unit(nearest_quaternion(&m))
        };
        // The weighted RMS of the residuals, computed on every vector scaled
        // by one power of two (exact) that brings the largest component near
        // 1, so that neither the rotated vectors, the differences nor the
        // squares can overflow; each square is taken relative to the largest
        // residual so that none underflows.
        let scale = power_of_two_scale(a.iter().chain(b).fold([0.0; 3], |m, v| {
            std::array::from_fn(|k| m[k].max(v[k].abs()))
        }));
        let mut residuals = Vec::with_capacity(a.len());
        for (va, vb) in a.iter().zip(b) {
            let r = rotation.apply(va.map(|x| x * scale))?;
            residuals.push(norm::norm(&std::array::from_fn::<f64, 3, _>(|k| {
                vb[k] * scale - r[k]
            })));
        }
        let largest = residuals.iter().fold(0.0_f64, |m, r| m.max(*r));
        let rms = if largest == 0.0 {
            0.0
        } else {
            let mean: f64 = residuals
                .iter()
                .zip(&weights)
                .map(|(r, w)| w * (r / largest).powi(2))
                .sum::<f64>()
                / weight_sum;
            largest * mean.sqrt() / scale
        };
        if !rms.is_finite() {
            return Err(Error::Overflow {
                argument: "RMS residual",
            });
        }
        Ok(Alignment { rotation, rms })
    }
}
