//! # rotations
//!
//! 3D rotations done exactly: rotation matrices (SO(3)), Euler angles in all
//! 24 sequences, axis-angle and rotation vectors, and quaternions — every
//! conversion between them with the numerically robust algorithm, plus
//! composition, inversion, differencing, geodesic distance and SLERP.
//!
//! Conventions: rotations are active and right-handed, matrices act on
//! column vectors (`v' = R v`), quaternions are Hamilton (`ij = k`) and come
//! out canonical (`w >= 0`), angles are radians, Euler sequences follow scipy
//! (upper case intrinsic, lower case extrinsic).
//!
//! ```
//! use rotations::{EulerSequence, Rotation};
//! use std::f64::consts::FRAC_PI_2;
//!
//! // The lecture's differencing example: R1ᵀ R2 for k1 = (π/2, 0, 0), k2 = (0, π/2, 0).
//! let r1 = Rotation::from_rotation_vector([FRAC_PI_2, 0.0, 0.0])?;
//! let r2 = Rotation::from_rotation_vector([0.0, FRAC_PI_2, 0.0])?;
//! let angle = r1.angle_to(&r2);
//! assert!((angle - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-15);
//!
//! let zyx = EulerSequence::parse("ZYX")?;
//! let euler = r1.difference(&r2).to_euler(zyx);
//! assert!(!euler.gimbal_lock);
//! # Ok::<(), rotations::Error>(())
//! ```
//!
//! Every fallible function returns [`Result<_, Error>`](Error); no function
//! panics, whatever `f64` it is given.

#![warn(missing_docs)]

mod align;
mod allocation;
mod angle;
mod angular_velocity;
mod axis_angle;
pub mod batch;
mod davenport;
mod eigen;
mod error;
mod euler;
mod fastmath;
mod format;
mod groups;
mod interpolate;
mod kernels;
mod lanes;
mod look_at;
pub mod matrix;
mod matrix4;
mod mean;
mod near_one;
mod norm;
mod number_text;
mod random;
mod rigid;
mod rodrigues;
mod rotation;
pub mod sequence;
mod spline;
mod swing_twist;
mod weights;

pub use align::Alignment;
pub use angle::AngleUnit;
pub use angular_velocity::{angular_velocities, VelocityFrame};
pub use axis_angle::AxisAngle;
pub use davenport::{DavenportAngles, DAVENPORT_TOLERANCE};
pub use error::{Error, ErrorClass};
pub use euler::{Axis, EulerAngles, EulerKind, EulerSequence, GIMBAL_LOCK_TOLERANCE};
pub use groups::{group_axis, RotationGroup, MAX_GROUP_ORDER, REDUCE_TIE_TOLERANCE};
pub use interpolate::{KeyframeSlerp, SlerpPath};
pub use look_at::{BodyAxis, LookAtAxes};
pub use matrix::{Matrix3, MatrixLayout, MatrixOptions, DEFAULT_MATRIX_TOLERANCE};
pub use matrix4::Matrix4;
pub use random::RandomRotations;
pub use rigid::{RigidTransform, DEFAULT_TRANSLATION_TOLERANCE};
pub use rotation::{Quaternion, QuaternionOrder, Rotation, DEFAULT_EQUALS_TOLERANCE};
pub use spline::RotationSpline;
pub use swing_twist::SwingTwist;

#[cfg(target_arch = "wasm32")]
pub mod ffi;
