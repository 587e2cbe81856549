//! Axis-angle and rotation vectors: the exponential and logarithm maps.

use glam::DQuat;
use serde::{Deserialize, Serialize};

use crate::error::{finite, Error};
use crate::fastmath;
use crate::norm;
use crate::rotation::{canonical, Rotation};

/// A unit axis and an angle in radians (the angle is in [0, π] on output).
///
/// ```
/// use rotations::{AxisAngle, Rotation};
/// let AxisAngle { axis, angle } = Rotation::from_axis_angle([0.0, 0.0, 2.0], 0.5)?.to_axis_angle();
/// assert_eq!(axis, [0.0, 0.0, 1.0]);
/// assert!((angle - 0.5).abs() < 1e-16);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisAngle {
    /// Unit rotation axis (right-hand rule).
    pub axis: [f64; 3],
    /// Angle about the axis.
    pub angle: f64,
}

/// `sin(θ/2)/θ`, the factor of the exponential map, exact for every θ >= 0.
fn half_sinc(theta: f64) -> f64 {
    if theta < 1e-5 {
        // Taylor series; the next term (θ⁴/3840) is below 1e-23 here.
        0.5 - theta * theta / 48.0
    } else {
        fastmath::sin(0.5 * theta) / theta
    }
}

/// The axis with its first non-zero component made positive.
fn canonical_axis(axis: [f64; 3]) -> [f64; 3] {
    let first = axis.iter().copied().find(|c| *c != 0.0).unwrap_or(1.0);
    if first < 0.0 {
        axis.map(|c| -c + 0.0)
    } else {
        axis
    }
}

impl Rotation {
    /// The rotation by `angle` radians about `axis` (right-hand rule). The axis
    /// need not be unit length but must be non-zero and finite; any finite
    /// angle is accepted (it is taken modulo 2π).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_axis_angle([0.0, 1.0, 0.0], std::f64::consts::FRAC_PI_2)?;
    /// let v = r.apply([1.0, 0.0, 0.0])?;
    /// assert!((v[2] + 1.0).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_axis_angle(axis: [f64; 3], angle: f64) -> Result<Rotation, Error> {
        for (i, value) in axis.iter().enumerate() {
            finite(|| format!("axis[{i}]"), *value)?;
        }
        finite(|| "angle".to_owned(), angle)?;
        let [x, y, z] =
            norm::normalize(axis).ok_or_else(|| Error::ZeroLength { argument: "axis" })?;
        let (s, c) = fastmath::sin_cos(0.5 * angle);
        Ok(Rotation::from_unit(DQuat::from_xyzw(
            x * s,
            y * s,
            z * s,
            c,
        )))
    }

    /// The rotation of a rotation vector `θ·axis` (the exponential map):
    /// its direction is the axis, its length the angle in radians.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_rotation_vector([0.0, 0.0, 1e-12])?;
    /// assert!((r.to_axis_angle().angle - 1e-12).abs() < 1e-28);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_rotation_vector(vector: [f64; 3]) -> Result<Rotation, Error> {
        for (i, value) in vector.iter().enumerate() {
            finite(|| format!("rotation vector[{i}]"), *value)?;
        }
        let theta = norm::norm(&vector);
        if !theta.is_finite() {
            return Err(Error::Overflow {
                argument: "rotation vector length",
            });
        }
        if theta > 1e300 {
            // sin(θ/2)/θ would underflow; go through the unit axis instead.
            return Rotation::from_axis_angle(vector, theta);
        }
        let k = half_sinc(theta);
        let [x, y, z] = vector.map(|v| v * k);
        let q = DQuat::from_xyzw(x, y, z, fastmath::cos(0.5 * theta));
        // |q| = 1 to rounding except when k·v underflowed (subnormal input);
        // renormalising is exact to one ulp either way.
        let [w, x, y, z] = norm::normalize([q.w, q.x, q.y, q.z]).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        Ok(Rotation::from_unit(DQuat::from_xyzw(x, y, z, w)))
    }

    /// Axis and angle, the angle in [0, π] (`2·atan2(|v|, w)`, exact near 0
    /// and π). At exactly π the axis is canonical (first non-zero component
    /// positive); at angle 0 the axis is (1, 0, 0).
    ///
    /// ```
    /// use rotations::{Quaternion, Rotation};
    /// // Exactly 180° about −y (w = 0) is reported about +y.
    /// let half_turn = Quaternion { w: 0.0, x: 0.0, y: -1.0, z: 0.0 };
    /// let a = Rotation::from_quaternion(half_turn)?.to_axis_angle();
    /// assert_eq!((a.axis, a.angle), ([0.0, 1.0, 0.0], std::f64::consts::PI));
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_axis_angle(&self) -> AxisAngle {
        let q = canonical(self.unit());
        let v = [q.x, q.y, q.z];
        let s = norm::norm(&v);
        if s == 0.0 {
            return AxisAngle {
                axis: [1.0, 0.0, 0.0],
                angle: 0.0,
            };
        }
        // Normalise with rescaling, so subnormal vector parts give unit axes.
        let axis = norm::normalize(v).unwrap_or([1.0, 0.0, 0.0]);
        let angle = 2.0 * fastmath::atan2(s, q.w);
        // An angle that rounds to π is reported with the canonical axis of
        // an exact half turn (first non-zero component positive); the two
        // differ by less than 2.5e-16 rad.
        let axis = if angle >= std::f64::consts::PI {
            canonical_axis(axis)
        } else {
            axis
        };
        AxisAngle { axis, angle }
    }

    /// The rotation vector `θ·axis` (the logarithm map), θ in [0, π].
    ///
    /// ```
    /// use rotations::Rotation;
    /// let v = Rotation::from_rotation_vector([0.1, -0.2, 0.3])?.to_rotation_vector();
    /// assert!((v[1] + 0.2).abs() < 1e-16);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_rotation_vector(&self) -> [f64; 3] {
        let q = canonical(self.unit());
        let v = [q.x, q.y, q.z];
        let s = norm::norm(&v);
        if s == 0.0 {
            return [0.0; 3];
        }
        let k = 2.0 * fastmath::atan2(s, q.w) / s;
        v.map(|c| c * k)
    }
}
