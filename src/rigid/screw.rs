//! The exponential and logarithm of SE(3) (exponential coordinates, scipy's
//! `from_exp_coords` / `as_exp_coords`), and what is built on them: real
//! powers and screw linear interpolation.
//!
//! Exponential coordinates are six numbers `(ω, u)`: `ω` the rotation
//! vector, `u` the translation part of the twist. With `θ = |ω|`, the unit
//! axis `a = ω/θ` and `A = [a]×` (`A x = a × x`),
//!
//! - `exp(ω, u) = (R, t)`, `R = exp([ω]×)`, `t = V u`,
//!   `V = I + c₁ A + c₂ A²`, `c₁ = (1 − cos θ)/θ`, `c₂ = 1 − sin θ / θ`
//!   (scipy writes `V = I + k₁ S + k₂ S²` with `S = θ A`, `k₁ = c₁/θ`, `k₂ = c₂/θ²`);
//! - `log(R, t) = (ω, u)`, `ω` the rotation vector of `R` (θ in [0, π]),
//!   `u = V⁻¹ t`, `V⁻¹ = I − (θ/2) A + c₃ A²`, `c₃ = 1 − (θ/2) cot(θ/2)`.
//!
//! Written with the unit axis, the coefficients are bounded (`c₁ ≤ 2/π·…`,
//! `c₂, c₃ ≤ 1` on [0, π]) and no product of `ω` with itself under- or
//! overflows, whatever θ. Near θ = 0 the cancelling `c₂` and `c₃` are Taylor
//! series (to θ < 2, where the direct forms lose no more than a bit), and
//! `c₁` is `sin²(θ/2)/(θ/2)` (no cancellation); near θ = π nothing cancels:
//! `cot(θ/2)` goes to 0.

use crate::error::{finite, Error};
use crate::fastmath;
use crate::norm;
use crate::rotation::Rotation;

use super::RigidTransform;

/// `1 − sin θ / θ = Σₙ₌₁ (−1)ⁿ⁺¹ θ²ⁿ/(2n+1)!`: the coefficients of θ², θ⁴, …
/// (to θ²⁶: the next term is below 1e-20 relative for θ < 2).
const C2_SERIES: [f64; 13] = [
    0.16666666666666666,
    -0.008333333333333333,
    0.0001984126984126984,
    -2.7557319223985893e-06,
    2.505210838544172e-08,
    -1.6059043836821613e-10,
    7.647163731819816e-13,
    -2.8114572543455206e-15,
    8.22063524662433e-18,
    -1.9572941063391263e-20,
    3.868170170630684e-23,
    -6.446950284384474e-26,
    9.183689863795546e-29,
];

/// `1 − (θ/2) cot(θ/2) = Σₙ₌₁ |B₂ₙ| θ²ⁿ/(2n)!` (Bernoulli numbers): the
/// coefficients of θ², θ⁴, … (to θ⁴⁰: the next term is below 1e-18 relative
/// for θ < 2; the series converges for θ < 2π).
const C3_SERIES: [f64; 20] = [
    0.08333333333333333,
    0.001388888888888889,
    3.306878306878307e-05,
    8.267195767195768e-07,
    2.08767569878681e-08,
    5.284190138687493e-10,
    1.3382536530684679e-11,
    3.3896802963225827e-13,
    8.586062056277845e-15,
    2.174868698558062e-16,
    5.5090028283602295e-18,
    1.3954464685812522e-19,
    3.534707039629467e-21,
    8.953517427037546e-23,
    2.267952452337683e-24,
    5.744790668872202e-26,
    1.455172475614865e-27,
    3.6859949406653103e-29,
    9.336734257095045e-31,
    2.36502241570063e-32,
];

/// From this angle on `pow` maps the translation in one step
/// ([`RigidTransform::direct_power`]); below it, through the exp coords
/// (whose maps are the identity plus small terms there).
const DIRECT_POWER: f64 = 1.0;

/// Below this angle `c₂` and `c₃` are their series.
const SERIES_LIMIT: f64 = 2.0;

/// `Σ cᵢ x^(i+1)` by Horner's rule (`x = θ²`).
fn series(x: f64, coefficients: &[f64]) -> f64 {
    coefficients.iter().rev().fold(0.0, |sum, c| (sum + c) * x)
}

/// `c₁ = (1 − cos θ)/θ = sin²(θ/2)/(θ/2)`, θ ≥ 0.
fn c1(theta: f64) -> f64 {
    if theta < 1e-4 {
        // θ/2 − θ³/24 + θ⁵/720: the next term is below 1e-19 relative.
        let x = theta * theta;
        0.5 * theta * (1.0 - x / 12.0 * (1.0 - x / 30.0))
    } else {
        let h = 0.5 * theta;
        let s = fastmath::sin(h);
        s * (s / h)
    }
}

/// `c₂ = 1 − sin θ / θ`, θ ≥ 0.
fn c2(theta: f64) -> f64 {
    if theta < SERIES_LIMIT {
        series(theta * theta, &C2_SERIES)
    } else {
        1.0 - fastmath::sin(theta) / theta
    }
}

/// `c₃ = 1 − (θ/2) cot(θ/2)`, θ in [0, π] (up to rounding above π).
fn c3(theta: f64) -> f64 {
    if theta < SERIES_LIMIT {
        series(theta * theta, &C3_SERIES)
    } else {
        let h = 0.5 * theta;
        let (s, c) = fastmath::sin_cos(h);
        1.0 - h * c / s
    }
}

/// Veltkamp's split of `v` (|v| ≤ 1e300) into two halves of 26 bits:
/// `v = hi + lo` exactly.
#[inline]
fn split(v: f64) -> (f64, f64) {
    let c = 134_217_729.0 * v; // 2²⁷ + 1
    let hi = c - (c - v);
    (hi, v - hi)
}

/// Dekker's product: `a·b = p + e` exactly (no FMA: wasm has none), unless
/// it under- or overflows.
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// Knuth's sum: `a + b = s + e` exactly.
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// A double-double `hi + lo`.
type Wide = (f64, f64);

/// `a × x` as double-doubles: each component `aᵢxⱼ − aⱼxᵢ` with both
/// products exact (`x` given as double-doubles, its low parts' products plain).
fn wide_cross(a: [f64; 3], x: [Wide; 3]) -> [Wide; 3] {
    std::array::from_fn(|k| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (p1, e1) = two_product(a[i], x[j].0);
        let (p2, e2) = two_product(a[j], x[i].0);
        let (s, es) = two_sum(p1, -p2);
        let lo = es + (e1 - e2) + (a[i] * x[j].1 - a[j] * x[i].1);
        two_sum(s, lo)
    })
}

/// `x + p (a × x) + q a × (a × x)` for a unit `a`; `None` when it overflows.
/// The cross products and the sum in double-double arithmetic, rounded once:
/// what is left is the rounding of `a`, `p` and `q` (about an ulp each).
fn screw_map(a: [f64; 3], x: [f64; 3], p: f64, q: f64) -> Option<[f64; 3]> {
    // Scale huge vectors by a power of two (exact) so that neither the
    // products nor the splits overflow before the sum does.
    let largest = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let scale = if largest > 1e290 { 2f64.powi(-32) } else { 1.0 };
    let x = x.map(|v| v * scale);
    let ax = wide_cross(a, x.map(|v| (v, 0.0)));
    let aax = wide_cross(a, ax);
    let out: [f64; 3] = std::array::from_fn(|k| {
        let (p1, e1) = two_product(p, ax[k].0);
        let (q1, f1) = two_product(q, aax[k].0);
        let (s, es) = two_sum(x[k], p1);
        let (s, et) = two_sum(s, q1);
        let tail = es + et + e1 + f1 + p * ax[k].1 + q * aax[k].1;
        (s + tail) / scale
    });
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The translation `V(ω) u` of the exponential (finite inputs).
pub(super) fn exp_translation(omega: [f64; 3], u: [f64; 3]) -> Result<[f64; 3], Error> {
    let theta = norm::norm(&omega);
    let Some(a) = norm::normalize(omega) else {
        return Ok(u);
    };
    screw_map(a, u, c1(theta), c2(theta)).ok_or(Error::Overflow {
        argument: "the translation (V(ω)·u)",
    })
}

/// The translation part `V(ω)⁻¹ t` of the logarithm, for the rotation
/// vector `ω` of the rotation (θ in [0, π]).
fn log_translation(omega: [f64; 3], t: [f64; 3]) -> Result<[f64; 3], Error> {
    let theta = norm::norm(&omega);
    let Some(a) = norm::normalize(omega) else {
        return Ok(t);
    };
    screw_map(a, t, -0.5 * theta, c3(theta)).ok_or(Error::Overflow {
        argument: "the translation part of the exp coords (V(ω)⁻¹·t)",
    })
}

impl RigidTransform {
    /// The transform of exponential coordinates (the SE(3) exponential),
    /// scipy's `from_exp_coords`: six numbers, the rotation vector `ω`
    /// (radians) and then the translation part `u` of the twist; the
    /// rotation is `exp([ω]×)` and the translation `V(ω) u` with
    /// `V = I + (1 − cos θ)/θ² [ω]× + (θ − sin θ)/θ³ [ω]×²`. For `ω = 0`
    /// the translation is `u` itself; near zero rotation the coefficients are
    /// series, exact for every angle down to subnormals.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// // A quarter turn about z while moving π/2 along z: a screw along the z axis.
    /// let h = std::f64::consts::FRAC_PI_2;
    /// let tf = RigidTransform::from_exp_coords([0.0, 0.0, h, 0.0, 0.0, h])?;
    /// assert!((tf.translation()[2] - h).abs() < 1e-15);
    /// // Moving (1, 0, 0) in the exp coords of a quarter turn ends at (2/π)(1, 1, 0).
    /// let tf = RigidTransform::from_exp_coords([0.0, 0.0, h, 1.0, 0.0, 0.0])?;
    /// let t = tf.translation();
    /// assert!((t[0] - 1.0 / h).abs() < 1e-15 && (t[1] - 1.0 / h).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_exp_coords(v: [f64; 6]) -> Result<RigidTransform, Error> {
        for (i, value) in v.iter().enumerate() {
            finite(|| format!("exp coords[{i}]"), *value)?;
        }
        let omega = [v[0], v[1], v[2]];
        let rotation = Rotation::from_rotation_vector(omega)?;
        let translation = exp_translation(omega, [v[3], v[4], v[5]])?;
        RigidTransform::from_components(translation, rotation)
    }

    /// The exponential coordinates (the SE(3) logarithm), scipy's
    /// `as_exp_coords`: the rotation vector `ω` of the rotation (θ in
    /// [0, π], as [`Rotation::to_rotation_vector`]), then `u = V(ω)⁻¹ t`
    /// with `V⁻¹ = I − ½[ω]× + (1 − (θ/2)cot(θ/2))/θ² [ω]×²`. Accurate
    /// near zero rotation (series) and near a half turn (nothing cancels
    /// there); at exactly θ = π the axis is the canonical one of
    /// `to_rotation_vector`. An error only when `u` overflows (a
    /// translation within a factor π/2 of `f64::MAX`).
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// let v = [0.1, -0.2, 0.3, 1.0, 2.0, 3.0];
    /// let back = RigidTransform::from_exp_coords(v)?.to_exp_coords()?;
    /// assert!(back.iter().zip(v).all(|(a, b)| (a - b).abs() < 1e-15));
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_exp_coords(&self) -> Result<[f64; 6], Error> {
        let omega = self.rotation().to_rotation_vector();
        let u = log_translation(omega, self.translation)?;
        Ok([omega[0], omega[1], omega[2], u[0], u[1], u[2]])
    }

    /// The real power `Tⁿ = exp(n · log T)` (scipy's `**`): the same screw,
    /// `n` times the angle and the distance along it. `pow(0)` is the
    /// identity, `pow(1)` the transform itself and `pow(-1)` its inverse
    /// exactly as [`RigidTransform::inverse`] gives it; the logarithm takes
    /// the rotation angle in [0, π], so `pow(0.5)` of a turn by θ turns by θ/2.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// let tf = RigidTransform::from_exp_coords([0.0, 0.0, 1.0, 2.0, 0.0, 0.0])?;
    /// let half = tf.pow(0.5)?;
    /// let twice = half.compose(&half)?;
    /// assert!(twice.equals(&tf, 1e-15, 1e-15)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn pow(&self, n: f64) -> Result<RigidTransform, Error> {
        finite(|| "exponent".to_owned(), n)?;
        if n == 0.0 {
            return Ok(RigidTransform::identity());
        }
        if n == 1.0 {
            return Ok(*self);
        }
        if n == -1.0 {
            return self.inverse();
        }
        let q = self.rotation;
        let v = [q.x, q.y, q.z];
        // The angle from the (canonical) quaternion directly, with the
        // platform's atan2 (within an ulp): its rounding is multiplied by n.
        let theta = 2.0 * norm::norm(&v).atan2(q.w);
        if theta >= DIRECT_POWER {
            let axis = norm::normalize(v).unwrap_or([1.0, 0.0, 0.0]);
            return self.direct_power(n, axis, theta);
        }
        let log = self.to_exp_coords()?;
        let scaled = log.map(|v| v * n);
        if !scaled.iter().all(|v| v.is_finite()) {
            return Err(Error::Overflow {
                argument: "exponent × the exp coords",
            });
        }
        RigidTransform::from_exp_coords(scaled)
    }

    /// `pow` for angles θ ≥ [`DIRECT_POWER`] about the unit axis `a`: the rotation `exp(n θ a)` and the
    /// translation `n V(nω) V(ω)⁻¹ t` in one step. Both `V`s are
    /// `I + α A + β A²` in the same `A = [a]×`, and with `A³ = −A` their
    /// product is `I + γ₁ A + γ₂ A²`, `γ₁ = c₁(φ)(θ/2)cot(θ/2) − (θ/2) sin φ/φ`,
    /// `γ₂ = 1 − (sin φ/φ)(θ/2)cot(θ/2) − c₁(φ) θ/2` (`φ = nθ`, `c₁` odd in φ):
    /// one rounding of the map instead of two and of the twist between.
    fn direct_power(&self, n: f64, a: [f64; 3], theta: f64) -> Result<RigidTransform, Error> {
        let phi = n * theta;
        if !phi.is_finite() {
            return Err(Error::Overflow {
                argument: "exponent × the rotation angle",
            });
        }
        let rotation = Rotation::from_axis_angle(a, phi)?;
        let h = 0.5 * theta;
        let (sin, cos) = fastmath::sin_cos(h);
        let h_cot_h = h * cos / sin;
        let alpha = c1(phi.abs()).copysign(phi);
        let sinc = if phi == 0.0 {
            1.0
        } else {
            fastmath::sin(phi) / phi
        };
        let gamma1 = alpha * h_cot_h - h * sinc;
        let gamma2 = (1.0 - sinc * h_cot_h) - alpha * h;
        let mapped = screw_map(a, self.translation, gamma1, gamma2);
        let translation = mapped.map(|t| t.map(|v| v * n));
        match translation {
            Some(t) if t.iter().all(|v| v.is_finite()) => {
                RigidTransform::from_components(t, rotation)
            }
            _ => Err(Error::Overflow {
                argument: "the translation of the power",
            }),
        }
    }

    /// Screw linear interpolation: `self · (self⁻¹ · other)ᵗ`, the motion
    /// along the one screw that takes `self` to `other`, at constant speed
    /// (angle and distance along the screw both linear in `t`). `t = 0`
    /// gives `self`, `t = 1` gives `other` (exactly); `t` outside [0, 1]
    /// extrapolates along the same screw. The relative rotation is taken
    /// the short way (angle in [0, π]).
    ///
    /// ```
    /// use rotations::{RigidTransform, Rotation};
    /// let a = RigidTransform::identity();
    /// let b = RigidTransform::from_components(
    ///     [0.0, 0.0, 2.0],
    ///     Rotation::from_rotation_vector([0.0, 0.0, std::f64::consts::FRAC_PI_2])?,
    /// )?;
    /// let mid = a.interpolate(&b, 0.5)?; // an eighth turn and half way up
    /// assert!((mid.translation()[2] - 1.0).abs() < 1e-15);
    /// assert!((mid.rotation().to_rotation_vector()[2] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn interpolate(&self, other: &RigidTransform, t: f64) -> Result<RigidTransform, Error> {
        finite(|| "t".to_owned(), t)?;
        if t == 0.0 {
            return Ok(*self);
        }
        if t == 1.0 {
            return Ok(*other);
        }
        // From the nearer end: a (a⁻¹b)ᵗ = b (b⁻¹a)¹⁻ᵗ on the same screw, and
        // the rounding grows with the part of the screw travelled.
        if t > 0.5 {
            other.screw_towards(self, 1.0 - t)
        } else {
            self.screw_towards(other, t)
        }
    }

    /// `self · (self⁻¹ · other)ᵗ`, `t` finite.
    fn screw_towards(&self, other: &RigidTransform, t: f64) -> Result<RigidTransform, Error> {
        // self⁻¹ other = (Rᵀ R_o, Rᵀ (t_o − t)): one rotation of the
        // difference (exact for nearby translations), not two.
        let inverse = self.rotation().inverse();
        let difference: [f64; 3] =
            std::array::from_fn(|k| other.translation[k] - self.translation[k]);
        if !difference.iter().all(|v| v.is_finite()) {
            return Err(Error::Overflow {
                argument: "the difference of the translations",
            });
        }
        let moved = super::rotate(&inverse.to_matrix(), difference, "the relative translation")?;
        let relative = RigidTransform::from_components(moved, inverse.compose(&other.rotation()))?;
        let log = relative.to_exp_coords()?;
        let scaled = log.map(|v| v * t);
        if !scaled.iter().all(|v| v.is_finite()) {
            return Err(Error::Overflow {
                argument: "t × the screw between the transforms",
            });
        }
        self.compose(&RigidTransform::from_exp_coords(scaled)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_meet_the_direct_forms() {
        let near = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
        let t = SERIES_LIMIT;
        assert!(near(series(t * t, &C2_SERIES), 1.0 - t.sin() / t));
        let h = 0.5 * t;
        assert!(near(series(t * t, &C3_SERIES), 1.0 - h / h.tan()));
        let t = 1e-4;
        assert!(near(c1(t), (0.5 * t).sin().powi(2) / (0.5 * t)));
        assert_eq!(c1(0.0), 0.0);
        assert_eq!(c2(0.0), 0.0);
        assert_eq!(c3(0.0), 0.0);
        assert_eq!(c1(5e-324), 0.0);
    }
}
