//! Interpolation between rotations.

use glam::DQuat;

use crate::error::{finite, Error};
use crate::norm;
use crate::rotation::{quaternion_angle, Rotation};

/// Spherical linear interpolation of two unit quaternions along the shorter
/// arc (`b` is negated when `a·b < 0`; at exactly 0 it is kept as given).
/// `Ω = 2·atan2(|a−b|, |a+b|)`; for t in [0, 1] the weights are
/// `sin((1−t)Ω)/sin Ω`, `sin(tΩ)/sin Ω` (or `1−t`, `t` at `Ω = 0`). Outside
/// [0, 1] it extrapolates as `a cos(tΩ) + u sin(tΩ)`, with `u` the unit
/// direction from `a` towards `b`, which keeps full accuracy for large |t|.
/// Fails only when `t·Ω` overflows.
pub(crate) fn slerp_unit(a: DQuat, b: DQuat, t: f64) -> Result<DQuat, Error> {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    let omega = quaternion_angle(a, b);
    let q = if (0.0..=1.0).contains(&t) || omega == 0.0 {
        let (wa, wb) = if omega == 0.0 {
            (1.0 - t, t)
        } else {
            let s = omega.sin();
            (((1.0 - t) * omega).sin() / s, (t * omega).sin() / s)
        };
        a * wa + b * wb
    } else {
        let angle = t * omega;
        if !angle.is_finite() {
            return Err(Error::Overflow {
                argument: "t × the angle between the rotations",
            });
        }
        let towards = b - a * a.dot(b);
        match norm::normalize(towards.to_array()) {
            Some(u) => {
                let (s, c) = angle.sin_cos();
                a * c + DQuat::from_array(u) * s
            }
            None => a,
        }
    };
    let [w, x, y, z] = norm::normalize([q.w, q.x, q.y, q.z]).unwrap_or([a.w, a.x, a.y, a.z]);
    Ok(DQuat::from_xyzw(x, y, z, w))
}

impl Rotation {
    /// Spherical linear interpolation: constant angular speed along the
    /// shortest path from `self` (t = 0) to `other` (t = 1). `t` must be
    /// finite; outside [0, 1] it extrapolates along the same great circle.
    /// When the two are exactly 180° apart the path is the one through the
    /// quaternions as stored.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::identity();
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, 1.0])?;
    /// let half = a.slerp(&b, 0.5)?;
    /// assert!((half.angle_to(&a) - 0.5).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn slerp(&self, other: &Rotation, t: f64) -> Result<Rotation, Error> {
        finite(|| "t".to_owned(), t)?;
        Ok(Rotation::from_unit(slerp_unit(
            self.unit(),
            other.unit(),
            t,
        )?))
    }
}

/// Piecewise slerp through keyframes at strictly increasing times, like
/// scipy's `Slerp`. Between two keys it is [`Rotation::slerp`]; a time
/// outside the keys is an error (scipy raises too).
///
/// ```
/// use rotations::{KeyframeSlerp, Rotation};
/// let keys = vec![Rotation::identity(), Rotation::from_rotation_vector([0.0, 0.0, 1.0])?];
/// let slerp = KeyframeSlerp::new(vec![0.0, 2.0], keys)?;
/// assert!((slerp.at(1.0)?.to_rotation_vector()[2] - 0.5).abs() < 1e-15);
/// assert!(slerp.at(3.0).is_err());
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct KeyframeSlerp {
    times: Vec<f64>,
    rotations: Vec<Rotation>,
}

impl KeyframeSlerp {
    /// Keyframes: one rotation per time. Needs at least two keys, finite and
    /// strictly increasing times, and as many rotations as times.
    pub fn new(times: Vec<f64>, rotations: Vec<Rotation>) -> Result<KeyframeSlerp, Error> {
        if times.len() != rotations.len() {
            return Err(Error::LengthMismatch {
                first: "times",
                first_count: times.len(),
                second: "rotations",
                second_count: rotations.len(),
            });
        }
        if times.len() < 2 {
            return Err(Error::TooFewKeys { count: times.len() });
        }
        for (i, t) in times.iter().enumerate() {
            finite(|| format!("times[{i}]"), *t)?;
            if i > 0 && *t <= times[i - 1] {
                return Err(Error::NotIncreasing { argument: "times", index: i, value: *t, previous: times[i - 1] });
            }
        }
        Ok(KeyframeSlerp { times, rotations })
    }

    /// The key times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The key rotations.
    pub fn rotations(&self) -> &[Rotation] {
        &self.rotations
    }

    /// The rotation at time `t`, which must lie within the key times.
    pub fn at(&self, t: f64) -> Result<Rotation, Error> {
        finite(|| "t".to_owned(), t)?;
        let (first, last) = (self.times[0], self.times[self.times.len() - 1]);
        if !(first..=last).contains(&t) {
            return Err(Error::OutOfRange { argument: "t", value: t, min: first, max: last });
        }
        // The segment [times[i], times[i + 1]] holding t.
        let i = self.times.partition_point(|&key| key <= t).clamp(1, self.times.len() - 1) - 1;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let mut u = (t - t0) / (t1 - t0);
        if !u.is_finite() {
            // The span overflowed (times near ±f64::MAX): halve everything.
            u = (0.5 * t - 0.5 * t0) / (0.5 * t1 - 0.5 * t0);
        }
        let u = u.clamp(0.0, 1.0);
        self.rotations[i].slerp(&self.rotations[i + 1], u)
    }
}
