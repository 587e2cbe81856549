//! Davenport angles: Euler angles about any three axes (scipy's
//! `from_davenport` / `as_davenport`).
//!
//! Three axes `n₀, n₁, n₂` of any non-zero length (they are normalised) and
//! an order: intrinsic, `R = R(n₀, α) R(n₁, β) R(n₂, γ)` (each rotation about
//! the axis as already moved by the ones before it), or extrinsic,
//! `R = R(n₂, γ) R(n₁, β) R(n₀, α)` (fixed axes, `n₀` first). The second axis
//! must be perpendicular to the first and to the third (within
//! [`DAVENPORT_TOLERANCE`]); the first and third may make any angle λ. With
//! the coordinate axes these are the Euler angles of [`crate::EulerSequence`]
//! (`[z, y, x]` intrinsic is `"ZYX"`, extrinsic `"zyx"`), with the same bits.
//!
//! Angles out: the first and third in [−π, π]; the middle one in
//! [−λ, π − λ] for λ = the angle from the first to the third axis, signed
//! about the second axis (`atan2(n₂·(n₀×n₁), n₂·n₀)` for extrinsic, the
//! first and third swapped for intrinsic), when λ ≥ 0, and in
//! [−(π − |λ|), |λ|] when λ < 0 — the ranges scipy 1.17 returns. At gimbal
//! lock (the middle angle within [`GIMBAL_LOCK_TOLERANCE`] of an end of its
//! range) the third angle is exactly 0 and the first carries the rotation.
//!
//! The method is Bernardes & Viollet (2022) for arbitrary axes: turn the
//! third axis onto the first by the rotation λ about the second, which makes
//! the sequence a proper one in the frame (first, second, first × second),
//! then atan2 only. The turn is applied as an unnormalised quaternion
//! (`(1 + cos λ, sin λ)` or `(sin λ, 1 − cos λ)`, whichever has no
//! cancellation): atan2 does not see the scale, and for the coordinate axes
//! the turn is `(2, 0)` or `(1, ±1)`, exact, so the terms are those of
//! [`Rotation::to_euler`].

use std::f64::consts::PI;

use glam::DQuat;

use crate::error::{finite, Error};
use crate::euler::{EulerKind, GIMBAL_LOCK_TOLERANCE};
use crate::fastmath;
use crate::lanes::{Quat, Real};
use crate::rotation::{normalize_lanes, Rotation};

/// How far (radians) consecutive Davenport axes may be from perpendicular:
/// scipy's 1e-7. The angles found are exact for the first and third axes
/// made exactly perpendicular to the second (their components along it
/// removed), so an axis set that uses this allowance represents a rotation
/// only to about its deviation.
pub const DAVENPORT_TOLERANCE: f64 = 1e-7;

/// Davenport angles of a rotation about three axes, with the gimbal-lock flag.
///
/// ```
/// use rotations::{EulerKind, Rotation};
/// // A non-orthogonal first/third pair: z, then y, then (1, 0, 1).
/// let axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];
/// let r = Rotation::from_davenport(axes, EulerKind::Extrinsic, [0.3, -0.2, 1.1])?;
/// let d = r.to_davenport(axes, EulerKind::Extrinsic)?;
/// assert!(!d.gimbal_lock);
/// assert!((d.angles[0] - 0.3).abs() < 1e-15 && (d.angles[2] - 1.1).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAngles {
    /// The three angles in radians, about the three axes in the order given.
    pub angles: [f64; 3],
    /// True when the middle angle is within [`GIMBAL_LOCK_TOLERANCE`] of an
    /// end of its range; the third angle is then exactly 0.
    pub gimbal_lock: bool,
    /// How far the middle angle is from the nearer end of its range, in
    /// radians (0 to π/2), with full relative accuracy close to lock.
    pub lock_distance: f64,
}

impl EulerKind {
    /// The order of Davenport angles by name: `"intrinsic"` or `"extrinsic"`.
    ///
    /// ```
    /// use rotations::EulerKind;
    /// assert_eq!(EulerKind::parse_order("extrinsic")?, EulerKind::Extrinsic);
    /// assert!(EulerKind::parse_order("e").is_err());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn parse_order(text: &str) -> Result<EulerKind, Error> {
        match text {
            "intrinsic" => Ok(EulerKind::Intrinsic),
            "extrinsic" => Ok(EulerKind::Extrinsic),
            _ => Err(Error::UnknownOption {
                option: "order",
                value: text.to_owned(),
                allowed: "\"intrinsic\" (rotating axes) or \"extrinsic\" (fixed axes)",
            }),
        }
    }
}

const AXIS_NAMES: [&str; 3] = ["axes[0]", "axes[1]", "axes[2]"];

type Vec3 = [f64; 3];

#[inline(always)]
fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `v / |v|` for a finite non-zero `v`, scaled by a power of two first when
/// its components are huge or tiny; a vector along a coordinate axis comes
/// out exactly ±1 there (√(x²) = |x| exactly).
fn unit(v: Vec3) -> Option<Vec3> {
    let largest = v[0].abs().max(v[1].abs()).max(v[2].abs());
    if largest == 0.0 {
        return None;
    }
    let scale = if largest < 2f64.powi(-500) {
        2f64.powi(600)
    } else if largest > 2f64.powi(500) {
        2f64.powi(-600)
    } else {
        1.0
    };
    let s = v.map(|c| c * scale);
    let n = dot(s, s).sqrt();
    Some(s.map(|c| c / n))
}

/// The unit axes of an axis set, checked: finite, non-zero, the second
/// perpendicular to the first and to the third.
fn unit_axes(axes: [[f64; 3]; 3]) -> Result<[Vec3; 3], Error> {
    let mut units = [[0.0; 3]; 3];
    for (i, axis) in axes.iter().enumerate() {
        for (j, value) in axis.iter().enumerate() {
            finite(|| format!("axes[{i}][{j}]"), *value)?;
        }
        units[i] = unit(*axis).ok_or(Error::ZeroLength {
            argument: AXIS_NAMES[i],
        })?;
    }
    for (first, second) in [(0, 1), (1, 2)] {
        let (a, b) = (units[first], units[second]);
        let c = cross(a, b);
        // The signed angle from 90°: positive when the axes are closer than 90°.
        let deviation = dot(a, b).atan2(dot(c, c).sqrt());
        if deviation.abs() > DAVENPORT_TOLERANCE {
            return Err(Error::AxesNotPerpendicular {
                first,
                second,
                deviation,
                tolerance: DAVENPORT_TOLERANCE,
            });
        }
    }
    Ok(units)
}

/// `v` without its component along the unit vector `along`, normalised
/// (unchanged when it has none).
fn perpendicular(v: Vec3, along: Vec3) -> Vec3 {
    let d = dot(v, along);
    if d == 0.0 {
        return v;
    }
    let p = [
        v[0] - d * along[0],
        v[1] - d * along[1],
        v[2] - d * along[2],
    ];
    // |p| ≥ cos(1e-7): never zero.
    unit(p).unwrap_or(v)
}

/// The solve of a checked axis set as the extrinsic sequence (e₁, e₂, e₃)
/// (the given order, or reversed for intrinsic): the frame u₁ = e₁,
/// u₂ = ±e₂, w = u₁ × u₂ in which λ ∈ [0, π], and the unnormalised turn
/// `(s0, s1·u₂)` by λ about u₂ that takes e₃ onto e₁.
struct Solver {
    u1: Vec3,
    u2: Vec3,
    w: Vec3,
    s0: f64,
    s1: f64,
    lambda: f64,
    /// u₂ = −e₂ (λ was negative): the middle angle changes sign.
    flipped: bool,
    /// Intrinsic: the angles come out in the reverse order.
    reversed: bool,
}

impl Solver {
    fn new(units: [Vec3; 3], order: EulerKind) -> Solver {
        let reversed = order == EulerKind::Intrinsic;
        let (e1, e2, e3) = if reversed {
            (units[2], units[1], units[0])
        } else {
            (units[0], units[1], units[2])
        };
        let mut u2 = e2;
        let u1 = perpendicular(e1, u2);
        let u3 = perpendicular(e3, u2);
        let mut w = cross(u1, u2);
        let cos = dot(u3, u1);
        // u₃·w as (u₃ × u₁)·u₂: exactly 0 for a third axis equal or opposite
        // to the first, so that λ is then exactly 0 or π (never ∓ a rounding);
        // `+ 0.0` makes a −0 +0, else atan2(−0, −1) would give λ = −π and
        // the middle angle the range [0, π] (scipy's is [−π, 0] there).
        let mut sin = dot(cross(u3, u1), u2) + 0.0;
        // scipy's choice: for λ < 0 solve about −e₂ with |λ|, then negate
        // the middle angle.
        let flipped = sin < 0.0;
        if flipped {
            u2 = u2.map(|c| -c);
            w = w.map(|c| -c);
            sin = -sin;
        }
        let lambda = fastmath::atan2(sin, cos);
        // ∝ (cos λ/2, sin λ/2), from the form without cancellation.
        let (s0, s1) = if cos >= 0.0 {
            (1.0 + cos, sin)
        } else {
            (sin, 1.0 - cos)
        };
        Solver {
            u1,
            u2,
            w,
            s0,
            s1,
            lambda,
            flipped,
            reversed,
        }
    }

    /// The angles (in the given order) and the lock distance of unit `q`.
    fn angles(&self, q: DQuat) -> ([f64; 3], f64) {
        let v = [q.x, q.y, q.z];
        let (v1, v2, v3) = (dot(v, self.u1), dot(v, self.u2), dot(v, self.w));
        let (s0, s1, w0) = (self.s0, self.s1, q.w);
        // (s0, s1·u₂) ⊗ q in the frame (u₁, u₂, w): a proper sequence about
        // u₁, u₂, u₁ with (a, b) = cos(β'/2)(cos σ, sin σ), (c, d) =
        // sin(β'/2)(cos δ, sin δ), σ = (θ₁+θ₃)/2, δ = (θ₃−θ₁)/2, β' = θ₂ + λ,
        // all times the turn's length.
        let a = s0 * w0 - s1 * v2;
        let b = s0 * v1 + s1 * v3;
        let c = s0 * v2 + s1 * w0;
        let d = s0 * v3 - s1 * v1;
        let outer = (a * a + b * b).sqrt();
        let inner = (c * c + d * d).sqrt();
        let (half, half_distance) = fastmath::first_quadrant_atan2_lanes(inner, outer);
        let p = fastmath::atan2_lanes(b, a);
        let m = fastmath::atan2_lanes(d, c);
        let distance = 2.0 * half_distance;
        let lock = distance <= GIMBAL_LOCK_TOLERANCE;
        let near_zero = inner <= outer; // β' near 0, else near π
        let middle = if self.flipped {
            // −(β' − λ) = 2·(π/2 − β'/2) − (π − λ), from the complement's own atan.
            let (complement, _) = fastmath::first_quadrant_atan2_lanes(outer, inner);
            2.0 * complement - (PI - self.lambda)
        } else {
            2.0 * half - self.lambda
        };
        // θ₁ about e₁ (acts first), θ₃ about e₃; at lock the one of them
        // that comes last in the given order is 0.
        let (theta1, theta3) = match (lock, self.reversed) {
            (false, _) => (p - m, p + m),
            (true, false) => (if near_zero { 2.0 * p } else { -2.0 * m }, 0.0),
            (true, true) => (0.0, if near_zero { 2.0 * p } else { 2.0 * m }),
        };
        let (theta1, theta3) = (wrap(theta1).positive_zero(), wrap(theta3).positive_zero());
        let middle = middle.positive_zero();
        let angles = if self.reversed {
            [theta3, middle, theta1]
        } else {
            [theta1, middle, theta3]
        };
        (angles, distance)
    }
}

/// An angle in [−2π, 2π] into [−π, π].
#[inline(always)]
fn wrap(angle: f64) -> f64 {
    if angle > PI {
        angle - std::f64::consts::TAU
    } else if angle < -PI {
        angle + std::f64::consts::TAU
    } else {
        angle
    }
}

/// `p ⊗ q` (Hamilton), summed so that a factor about a coordinate axis
/// gives the bits of the Euler product.
#[inline(always)]
fn multiply(p: Quat<f64>, q: Quat<f64>) -> Quat<f64> {
    let (pv, qv) = ([p.x, p.y, p.z], [q.x, q.y, q.z]);
    let c = cross(pv, qv);
    Quat {
        w: p.w * q.w - dot(pv, qv),
        x: (p.w * q.x + q.w * p.x) + c[0],
        y: (p.w * q.y + q.w * p.y) + c[1],
        z: (p.w * q.z + q.w * p.z) + c[2],
    }
}

impl Rotation {
    /// The rotation of Davenport angles (radians) about three axes of any
    /// non-zero length: intrinsic `R(n₀, α) R(n₁, β) R(n₂, γ)`, extrinsic
    /// `R(n₂, γ) R(n₁, β) R(n₀, α)`. The second axis must be perpendicular
    /// to the first and to the third within [`DAVENPORT_TOLERANCE`] (the
    /// axes are used as given, normalised); any finite angles are accepted.
    ///
    /// ```
    /// use rotations::{EulerKind, EulerSequence, Rotation};
    /// let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    /// let d = Rotation::from_davenport([z, y, x], EulerKind::Intrinsic, [0.1, 0.2, 0.3])?;
    /// let e = Rotation::from_euler(EulerSequence::parse("ZYX")?, [0.1, 0.2, 0.3])?;
    /// assert_eq!(d.to_quaternion(), e.to_quaternion()); // the same bits
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_davenport(
        axes: [[f64; 3]; 3],
        order: EulerKind,
        angles: [f64; 3],
    ) -> Result<Rotation, Error> {
        let units = unit_axes(axes)?;
        for (i, value) in angles.iter().enumerate() {
            finite(|| format!("angles[{i}]"), *value)?;
        }
        let factor = |i: usize| {
            let (s, c) = fastmath::sin_cos(0.5 * angles[i]);
            let n = units[i];
            Quat {
                w: c,
                x: s * n[0],
                y: s * n[1],
                z: s * n[2],
            }
        };
        let q = match order {
            EulerKind::Intrinsic => multiply(multiply(factor(0), factor(1)), factor(2)),
            EulerKind::Extrinsic => multiply(multiply(factor(2), factor(1)), factor(0)),
        };
        let q = normalize_lanes(q).0;
        Ok(Rotation::from_unit(DQuat::from_xyzw(q.x, q.y, q.z, q.w)))
    }

    /// Davenport angles about three axes (any non-zero length; the second
    /// perpendicular to the first and the third within
    /// [`DAVENPORT_TOLERANCE`]), in the order given: the first and third in
    /// [−π, π], the middle in [−λ, π − λ] (λ ≥ 0) or [−(π − |λ|), |λ|]
    /// (λ < 0), λ the signed angle from the first to the third axis of the
    /// extrinsic form (see the module notes; scipy's ranges). At gimbal lock
    /// the third angle is exactly 0 and the first carries the rotation.
    ///
    /// ```
    /// use rotations::{EulerKind, Rotation};
    /// let axes = [[0.0, 0.0, 2.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];
    /// let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3])?;
    /// let d = r.to_davenport(axes, EulerKind::Intrinsic)?;
    /// let back = Rotation::from_davenport(axes, EulerKind::Intrinsic, d.angles)?;
    /// assert!(back.angle_to(&r) < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_davenport(
        &self,
        axes: [[f64; 3]; 3],
        order: EulerKind,
    ) -> Result<DavenportAngles, Error> {
        let solver = Solver::new(unit_axes(axes)?, order);
        let (angles, lock_distance) = solver.angles(self.unit());
        Ok(DavenportAngles {
            angles,
            gimbal_lock: lock_distance <= GIMBAL_LOCK_TOLERANCE,
            lock_distance,
        })
    }
}
