//! Helpers for recorded sequences of rotations.

use crate::angle::AngleUnit;
use crate::error::{finite, Error};
use crate::format::element_count;

/// Makes a sequence of x,y,z,w quaternions sign-continuous in place: each
/// quaternion is negated when its dot product with the previous (already
/// fixed) one is negative, so no neighbours jump between `q` and `−q`. The
/// rotations do not change; the first quaternion is kept as given.
///
/// ```
/// use rotations::sequence::make_quaternions_continuous;
/// let mut q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -0.1, -0.99];
/// make_quaternions_continuous(&mut q)?;
/// assert_eq!(q[4..], [0.0, 0.0, 0.1, 0.99]);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn make_quaternions_continuous(quaternions: &mut [f64]) -> Result<(), Error> {
    let n = element_count("quaternions", quaternions.len(), 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })?;
    for (i, value) in quaternions.iter().enumerate() {
        finite(|| format!("quaternions[{i}]"), *value)?;
    }
    for i in 1..n {
        let (before, rest) = quaternions.split_at_mut(4 * i);
        let previous = &before[4 * (i - 1)..];
        let current = &mut rest[..4];
        // The sign test on unit copies, so that tiny or huge quaternions do
        // not underflow or overflow the dot product.
        let unit = |q: &[f64]| crate::norm::normalize([q[0], q[1], q[2], q[3]]).unwrap_or([0.0; 4]);
        let (p, c) = (unit(previous), unit(current));
        let dot: f64 = p.iter().zip(c.iter()).map(|(a, b)| a * b).sum();
        if dot < 0.0 {
            current.iter_mut().for_each(|v| *v = -*v + 0.0);
        }
    }
    Ok(())
}

/// Unwraps a sequence of Euler angles (3 per frame) in place, each of the
/// three angles on its own, like `numpy.unwrap`: whenever an angle differs
/// from the previous frame's (already unwrapped) value by more than half a
/// turn, whole turns (2π, or 360 in degrees) are added or removed so that it
/// no longer jumps. The rotations do not change; the first frame is kept.
/// A jump of exactly half a turn is left alone.
///
/// ```
/// use rotations::{sequence::unwrap_euler_angles, AngleUnit};
/// let mut angles = [170.0, 10.0, 0.0, -175.0, 12.0, 0.0, -160.0, 14.0, 0.0];
/// unwrap_euler_angles(&mut angles, AngleUnit::Degrees)?;
/// assert_eq!(angles, [170.0, 10.0, 0.0, 185.0, 12.0, 0.0, 200.0, 14.0, 0.0]);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn unwrap_euler_angles(angles: &mut [f64], unit: AngleUnit) -> Result<(), Error> {
    let n = element_count("angles", angles.len(), 3, || {
        "Euler angles (3 per frame)".to_owned()
    })?;
    for (i, value) in angles.iter().enumerate() {
        finite(|| format!("angles[{i}]"), *value)?;
    }
    let turn = match unit {
        AngleUnit::Radians => std::f64::consts::TAU,
        AngleUnit::Degrees => 360.0,
    };
    for i in 1..n {
        for channel in 0..3 {
            let previous = angles[3 * (i - 1) + channel];
            let value = &mut angles[3 * i + channel];
            let jump = *value - previous;
            if jump.abs() > 0.5 * turn {
                *value -= turn * (jump / turn).round();
            }
            if !value.is_finite() {
                // Only for angles near ±1.8e308, where whole turns are meaningless.
                return Err(Error::Overflow {
                    argument: "unwrapped angle",
                }
                .at_index(i));
            }
        }
    }
    Ok(())
}
