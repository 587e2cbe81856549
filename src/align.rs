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
    /// default to 1. With one pair it is [`Rotation::between`] (the shortest
    /// arc); when all pairs are parallel the rotation about that direction is
    /// not determined and one of the optimal rotations is returned.
    ///
    /// One weight may be `f64::INFINITY` (scipy's `align_vectors`): that pair
    /// is aligned exactly (the shortest arc between its directions) and the
    /// rotation about it is fitted to the other pairs, the limit of the fit as
    /// that weight grows; the RMS is then over the other pairs. Two or more
    /// infinite weights are an error ([`Error::TooManyInfiniteWeights`]).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let truth = Rotation::from_rotation_vector([0.3, -0.2, 0.9])?;
    /// let a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.4, 0.5]];
    /// let b = a.map(|v| truth.apply(v).unwrap());
    /// let fit = Rotation::align_vectors(&a, &b, None)?;
    /// assert!(fit.rotation.angle_to(&truth) < 1e-15 && fit.rms < 1e-15);
    /// // x onto y exactly (a primary pair), z turned about y as near (1, 0, 1) as it can go.
    /// let primary = Rotation::align_vectors(
    ///     &[[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
    ///     &[[0.0, 1.0, 0.0], [1.0, 0.0, 1.0]],
    ///     Some(&[f64::INFINITY, 1.0]),
    /// )?;
    /// let x = primary.rotation.apply([1.0, 0.0, 0.0])?;
    /// assert!(x[0].abs() < 1e-15 && (x[1] - 1.0).abs() < 1e-15);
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
        if let Some(w) = weights {
            if w.len() != a.len() {
                return Err(Error::UnequalCounts {
                    first: "weights",
                    first_count: w.len(),
                    second: "a",
                    second_count: a.len(),
                });
            }
            // Infinity is a valid weight here, so NaN and negative ones (−∞
            // included) are out of [0, Infinity] rather than "not finite".
            if let Some((i, value)) = w.iter().enumerate().find(|(_, v)| v.is_nan() || **v < 0.0) {
                return Err(Error::OutOfRange {
                    argument: format!("weights[{i}]"),
                    value: *value,
                    min: 0.0,
                    max: f64::INFINITY,
                });
            }
            let mut infinite = w.iter().enumerate().filter(|(_, v)| **v == f64::INFINITY);
            if let Some((primary, _)) = infinite.next() {
                if let Some((second, _)) = infinite.next() {
                    return Err(Error::TooManyInfiniteWeights {
                        first: primary,
                        second,
                    });
                }
                return align_with_primary(a, b, w, primary);
            }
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
        let rms = weighted_rms(&rotation, a, b, &weights, weight_sum)?;
        Ok(Alignment { rotation, rms })
    }
}

/// The weighted RMS of the residuals `|bᵢ − R aᵢ|`, computed on every vector
/// scaled by one power of two (exact) that brings the largest component near
/// 1, so that neither the rotated vectors, the differences nor the squares
/// can overflow; each square is taken relative to the largest residual so
/// that none underflows. `weights` are finite, `weight_sum` their sum (> 0).
fn weighted_rms(
    rotation: &Rotation,
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    weights: &[f64],
    weight_sum: f64,
) -> Result<f64, Error> {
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
            .zip(weights)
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
    Ok(rms)
}

/// `align_vectors` with `weights[primary]` infinite (scipy's semantics): the
/// shortest arc turning `a[primary]` onto `b[primary]`, then the rotation
/// about `b[primary]` that best aligns the other pairs (weighted least
/// squares in the plane perpendicular to it, a closed-form angle), composed.
/// This is the limit of the ordinary fit as that weight grows. The primary
/// pair is aligned exactly in direction and left out of the RMS (which is
/// over the other pairs, 0 when there are none or all their weights are 0).
fn align_with_primary(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    weights: &[f64],
    primary: usize,
) -> Result<Alignment, Error> {
    if weights.len() != a.len() {
        return Err(Error::UnequalCounts {
            first: "weights",
            first_count: weights.len(),
            second: "a",
            second_count: a.len(),
        });
    }
    for (i, value) in weights.iter().enumerate() {
        if i == primary {
            continue;
        }
        finite(|| format!("weights[{i}]"), *value)?;
        if *value < 0.0 {
            return Err(Error::OutOfRange {
                argument: format!("weights[{i}]"),
                value: *value,
                min: 0.0,
                max: f64::INFINITY,
            });
        }
    }
    for (argument, v) in [("a", a[primary]), ("b", b[primary])] {
        if v.iter().all(|x| *x == 0.0) {
            return Err(Error::ZeroLength { argument }.at_index(primary));
        }
    }
    let first = Rotation::between(a[primary], b[primary])?;
    // The others, each scaled by one power of two per side (the angle below
    // does not depend on a positive scale of all a or all b) so that the
    // products cannot overflow.
    let others: Vec<usize> = (0..a.len()).filter(|i| *i != primary).collect();
    let largest = |v: &[[f64; 3]]| {
        others
            .iter()
            .flat_map(|i| v[*i])
            .fold(0.0_f64, |m, x| m.max(x.abs()))
    };
    let (la, lb) = (largest(a), largest(b));
    let unit = norm::normalize(b[primary].map(|x| x * power_of_two_scale(b[primary])))
        .ok_or(Error::ZeroLength { argument: "b" })?;
    let largest_weight = others.iter().fold(0.0_f64, |m, i| m.max(weights[*i]));
    let (mut sin_sum, mut cos_sum) = (0.0, 0.0);
    if la > 0.0 && lb > 0.0 && largest_weight > 0.0 {
        let (sa, sb) = (
            power_of_two_scale([la, 0.0, 0.0]),
            power_of_two_scale([lb, 0.0, 0.0]),
        );
        for &i in &others {
            let w = weights[i] / largest_weight;
            let c = first.apply(a[i].map(|x| x * sa))?;
            let t = b[i].map(|x| x * sb);
            // The angle φ about `unit` turning c's projection onto t's:
            // sin ∝ (c × t)·n, cos ∝ c·t − (c·n)(t·n).
            sin_sum += w * dot(cross(c, t), unit);
            cos_sum += w * (dot(c, t) - dot(c, unit) * dot(t, unit));
        }
    }
    // atan2(0, 0) = 0: no information about the twist keeps the shortest arc
    // (exactly: not composed with an identity, which would round it again).
    let phi = sin_sum.atan2(cos_sum);
    let rotation = if phi == 0.0 {
        first
    } else {
        Rotation::from_axis_angle(unit, phi)?.compose(&first)
    };
    let rms = if largest_weight == 0.0 {
        0.0
    } else {
        let oa: Vec<[f64; 3]> = others.iter().map(|i| a[*i]).collect();
        let ob: Vec<[f64; 3]> = others.iter().map(|i| b[*i]).collect();
        let normalized: Vec<f64> = others
            .iter()
            .map(|i| weights[*i] / largest_weight)
            .collect();
        let sum = normalized.iter().sum();
        weighted_rms(&rotation, &oa, &ob, &normalized, sum)?
    };
    Ok(Alignment { rotation, rms })
}
