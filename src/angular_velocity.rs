//! Angular velocities from recorded orientation samples: one per interval,
//! from the exact log of each step.
//!
//! For samples `q_0 … q_{N−1}` at times `t_0 < … < t_{N−1}`, the velocity of
//! interval `i` is `log(Δ_i) / (t_{i+1} − t_i)`, the rotation vector of the
//! step divided by its duration, with the step `Δ_i = q_{i+1} · q_i⁻¹` in the
//! world (fixed) frame or `Δ_i = q_i⁻¹ · q_{i+1}` in the body frame. `q` and
//! `−q` are the same orientation, so each step is taken the short way (its
//! angle is in [0, π]): a recorder's sign flips between samples change nothing.
//!
//! Each step's vector part is computed in double-double arithmetic (exact
//! products, compensated sums) from the quaternions as given, which are never
//! rounded to unit norm first (the log does not depend on their norms): a step
//! of 1e-12 rad keeps its relative accuracy instead of drowning in the ε-sized
//! rounding of the samples' normalisation.

use crate::error::{finite, Error};
use crate::fastmath;
use crate::norm;

/// The frame angular velocities are expressed in.
///
/// ```
/// use rotations::VelocityFrame;
/// assert_eq!(VelocityFrame::parse("body")?, VelocityFrame::Body);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum VelocityFrame {
    /// The fixed (world, space) frame: `Ṙ Rᵀ = [ω]×`, steps `q_{i+1} · q_i⁻¹`.
    #[default]
    World,
    /// The rotating body's own frame: `Rᵀ Ṙ = [ω]×`, steps `q_i⁻¹ · q_{i+1}`
    /// (what a gyroscope on the body measures).
    Body,
}

impl VelocityFrame {
    /// Parses `"world"` or `"body"`; any other name is an
    /// [`Error::UnknownOption`] that lists both.
    ///
    /// ```
    /// use rotations::VelocityFrame;
    /// assert_eq!(VelocityFrame::parse("world")?, VelocityFrame::World);
    /// assert!(VelocityFrame::parse("space").is_err());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn parse(name: &str) -> Result<VelocityFrame, Error> {
        match name {
            "world" => Ok(VelocityFrame::World),
            "body" => Ok(VelocityFrame::Body),
            _ => Err(Error::UnknownOption {
                option: "frame",
                value: name.to_owned(),
                allowed: "\"world\" (the default) or \"body\"",
            }),
        }
    }

    /// The name [`parse`](Self::parse) accepts.
    ///
    /// ```
    /// use rotations::VelocityFrame;
    /// assert_eq!(VelocityFrame::Body.name(), "body");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            VelocityFrame::World => "world",
            VelocityFrame::Body => "body",
        }
    }
}

/// `a · b` exactly, as `hi + lo` (Dekker's product: no fused multiply-add
/// needed, so the wasm build is as exact as the native one). Inputs of
/// magnitude at most 2 (the scaled quaternion components).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let split = |x: f64| {
        let c = SPLIT * x;
        let hi = c - (c - x);
        (hi, x - hi)
    };
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// `Σ terms` as if in twice the precision (Ogita, Rump and Oishi's Sum2):
/// the sum of the rounded partial sums plus the sum of their exact errors.
#[inline]
fn compensated_sum(terms: &[f64]) -> f64 {
    let mut sum = 0.0;
    let mut error = 0.0;
    for &t in terms {
        let s = sum + t;
        let b = s - sum;
        error += (sum - (s - b)) + (t - b);
        sum = s;
    }
    sum + error
}

/// `Σ products` of pairs, each product exact, summed compensated.
#[inline]
fn dot_exactly<const N: usize>(pairs: [(f64, f64); N]) -> f64 {
    let mut terms = [0.0; 16];
    for (k, (a, b)) in pairs.into_iter().enumerate() {
        let (hi, lo) = two_product(a, b);
        terms[2 * k] = hi;
        terms[2 * k + 1] = lo;
    }
    compensated_sum(&terms[..2 * N])
}

/// Scales x,y,z,w by a power of two (exact) so that its largest component
/// lies in [1, 2); `None` for a zero quaternion.
fn scaled(q: [f64; 4]) -> Option<[f64; 4]> {
    let largest = q.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if largest == 0.0 {
        return None;
    }
    let exponent = largest.log2().floor() as i32;
    // Two factors: 2^-exponent alone is not representable for subnormal input.
    let half = exponent / 2;
    let (f1, f2) = (2f64.powi(-half), 2f64.powi(half - exponent));
    Some(q.map(|v| v * f1 * f2))
}

/// The rotation vector (radians) of the step from `a` to `b` (x,y,z,w,
/// scaled), the short way round.
fn step(a: [f64; 4], b: [f64; 4], frame: VelocityFrame) -> [f64; 3] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    // Δ = ā·b (body) or b·ā (world): the same scalar part and the same
    // a.w·b.v − b.w·a.v, the cross term a.v × b.v with opposite signs.
    let s = match frame {
        VelocityFrame::Body => -1.0,
        VelocityFrame::World => 1.0,
    };
    let w = dot_exactly([(aw, bw), (ax, bx), (ay, by), (az, bz)]);
    let v = [
        dot_exactly([(aw, bx), (-bw, ax), (s * ay, bz), (-s * az, by)]),
        dot_exactly([(aw, by), (-bw, ay), (s * az, bx), (-s * ax, bz)]),
        dot_exactly([(aw, bz), (-bw, az), (s * ax, by), (-s * ay, bx)]),
    ];
    // q and −q are one orientation: the step with w ≥ 0 is the short one.
    let (w, v) = if w < 0.0 { (-w, v.map(|c| -c)) } else { (w, v) };
    let length = norm::norm(&v);
    if length == 0.0 {
        return [0.0; 3];
    }
    let angle = 2.0 * fastmath::atan2(length, w);
    let k = angle / length;
    v.map(|c| c * k)
}

/// The angular velocity of each interval between orientation samples (see
/// the [module documentation](self)): `quaternions` are x,y,z,w (any
/// non-zero length, either sign), `times` strictly increasing, one per
/// sample; the result has one `[ωx, ωy, ωz]` (radians per unit of time) per
/// interval, `N − 1` in all.
///
/// ```
/// use rotations::{angular_velocities, Rotation, QuaternionOrder, VelocityFrame};
/// let q: Vec<[f64; 4]> = [0.0, 0.5, 1.5]
///     .iter()
///     .map(|&angle| Rotation::from_rotation_vector([0.0, 0.0, angle]).unwrap().to_quaternion_array(QuaternionOrder::Xyzw))
///     .collect();
/// let w = angular_velocities(&q, &[0.0, 1.0, 2.0], VelocityFrame::World)?;
/// assert!((w[0][2] - 0.5).abs() < 1e-15 && (w[1][2] - 1.0).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn angular_velocities(
    quaternions: &[[f64; 4]],
    times: &[f64],
    frame: VelocityFrame,
) -> Result<Vec<[f64; 3]>, Error> {
    if quaternions.len() != times.len() {
        return Err(Error::UnequalCounts {
            first: "times",
            first_count: times.len(),
            second: "quaternions",
            second_count: quaternions.len(),
        });
    }
    if quaternions.len() < 2 {
        return Err(Error::TooFewSamples {
            count: quaternions.len(),
        });
    }
    for (i, q) in quaternions.iter().enumerate() {
        for (k, value) in q.iter().enumerate() {
            let name = ["x", "y", "z", "w"][k];
            finite(|| format!("quaternions[{i}].{name}"), *value)?;
        }
    }
    for (i, t) in times.iter().enumerate() {
        finite(|| format!("times[{i}]"), *t)?;
    }
    for i in 1..times.len() {
        // `!(a > b)`: −0 after +0 is not after it either.
        if times[i] <= times[i - 1] {
            return Err(Error::NotIncreasing {
                argument: "times",
                index: i,
                value: times[i],
                previous: times[i - 1],
            });
        }
    }
    let units = quaternions
        .iter()
        .enumerate()
        .map(|(i, q)| {
            scaled(*q).ok_or_else(|| {
                Error::ZeroLength {
                    argument: "quaternion",
                }
                .at_index(i)
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let mut velocities = crate::allocation::reserved(units.len() - 1)?;
    for i in 0..units.len() - 1 {
        let dt = times[i + 1] - times[i];
        if !dt.is_finite() {
            return Err(Error::Overflow {
                argument: "time step",
            });
        }
        let v = step(units[i], units[i + 1], frame).map(|c| c / dt + 0.0);
        if !v.iter().all(|c| c.is_finite()) {
            return Err(Error::Overflow {
                argument: "angular velocity",
            }
            .at_index(i));
        }
        velocities.push(v);
    }
    Ok(velocities)
}
