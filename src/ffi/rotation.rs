//! Per-call exports of the `Rotation` class. A rotation crosses as the four
//! numbers x, y, z, w of its canonical unit quaternion, which JS holds; new
//! rotations are written to the scratch area in the same form.

use glam::DQuat;
use wasm_bindgen::prelude::*;

use super::codes::{layout, sequence, unit};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::interpolate::SlerpPath;
use crate::{
    Error, MatrixOptions, Quaternion, QuaternionOrder, Rotation, DEFAULT_EQUALS_TOLERANCE,
    DEFAULT_MATRIX_TOLERANCE,
};

/// A rotation JS holds: its canonical unit quaternion, trusted as unit
/// (JS only ever holds quaternions this module wrote).
#[inline(always)]
pub fn held(x: f64, y: f64, z: f64, w: f64) -> Rotation {
    Rotation::from_unit(DQuat::from_xyzw(x, y, z, w))
}

/// Writes the canonical x, y, z, w of `rotation` to the scratch area.
#[inline(always)]
pub fn put(rotation: &Rotation) {
    write(&rotation.to_quaternion_array(QuaternionOrder::Xyzw));
}

/// [`put`] for a result, or the kept error.
#[inline(always)]
pub fn put_result(result: Result<Rotation, Error>) -> u32 {
    match result {
        Ok(r) => {
            put(&r);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// From a quaternion (any non-zero finite length; normalised).
#[wasm_bindgen]
pub fn rotation_from_quaternion(x: f64, y: f64, z: f64, w: f64) -> u32 {
    put_result(Rotation::from_quaternion(Quaternion { w, x, y, z }))
}

/// From a matrix given row by row (no tolerance: the default, 1e-6).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_from_matrix(
    m00: f64,
    m01: f64,
    m02: f64,
    m10: f64,
    m11: f64,
    m12: f64,
    m20: f64,
    m21: f64,
    m22: f64,
    orthonormalize: u32,
    tolerance: Option<f64>,
) -> u32 {
    let m = [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]];
    let options = MatrixOptions {
        orthonormalize: orthonormalize != 0,
        tolerance: tolerance.unwrap_or(DEFAULT_MATRIX_TOLERANCE),
    };
    put_result(Rotation::from_matrix_with(&m, options))
}

/// From an axis (any non-zero length) and an angle.
#[wasm_bindgen]
pub fn rotation_from_axis_angle(x: f64, y: f64, z: f64, angle: f64, degrees: u32) -> u32 {
    put_result(Rotation::from_axis_angle(
        [x, y, z],
        unit(degrees).to_radians(angle),
    ))
}

/// From a rotation vector (axis × angle).
#[wasm_bindgen]
pub fn rotation_from_rotation_vector(x: f64, y: f64, z: f64, degrees: u32) -> u32 {
    put_result(Rotation::from_rotation_vector(
        unit(degrees).rotation_vector_to_radians([x, y, z]),
    ))
}

/// From Euler angles in a sequence code.
#[wasm_bindgen]
pub fn rotation_from_euler(code: u32, a: f64, b: f64, c: f64, degrees: u32) -> u32 {
    let unit = unit(degrees);
    put_result(Rotation::from_euler(
        sequence(code),
        [a, b, c].map(|v| unit.to_radians(v)),
    ))
}

/// The shortest arc turning direction `f` onto direction `t`.
#[wasm_bindgen]
pub fn rotation_between(fx: f64, fy: f64, fz: f64, tx: f64, ty: f64, tz: f64) -> u32 {
    put_result(Rotation::between([fx, fy, fz], [tx, ty, tz]))
}

/// The rotation matrix, 9 numbers in a layout code, to the scratch area.
#[wasm_bindgen]
pub fn rotation_to_matrix(x: f64, y: f64, z: f64, w: f64, layout_code: u32) {
    write(&held(x, y, z, w).to_matrix_array(layout(layout_code)));
}

/// Axis x, y, z and angle to the scratch area.
#[wasm_bindgen]
pub fn rotation_to_axis_angle(x: f64, y: f64, z: f64, w: f64, degrees: u32) {
    let a = held(x, y, z, w).to_axis_angle();
    write(&[
        a.axis[0],
        a.axis[1],
        a.axis[2],
        unit(degrees).from_radians(a.angle),
    ]);
}

/// The rotation vector to the scratch area.
#[wasm_bindgen]
pub fn rotation_to_rotation_vector(x: f64, y: f64, z: f64, w: f64, degrees: u32) {
    let unit = unit(degrees);
    write(
        &held(x, y, z, w)
            .to_rotation_vector()
            .map(|v| unit.from_radians(v)),
    );
}

/// Three angles, the gimbal-lock flag (1 or 0) and the lock distance to the
/// scratch area.
#[wasm_bindgen]
pub fn rotation_to_euler(x: f64, y: f64, z: f64, w: f64, code: u32, degrees: u32) {
    let unit = unit(degrees);
    let e = held(x, y, z, w).to_euler(sequence(code));
    write(&[
        unit.from_radians(e.angles[0]),
        unit.from_radians(e.angles[1]),
        unit.from_radians(e.angles[2]),
        if e.gimbal_lock { 1.0 } else { 0.0 },
        unit.from_radians(e.lock_distance),
    ]);
}

/// The other Euler angle triple ([`crate::EulerSequence::other_angles`] of
/// `to_euler`'s angles, in the unit of `degrees`) and the gimbal-lock flag (1
/// or 0) to the scratch area.
#[wasm_bindgen]
pub fn rotation_to_euler_alternative(x: f64, y: f64, z: f64, w: f64, code: u32, degrees: u32) {
    let unit = unit(degrees);
    let sequence = sequence(code);
    let e = held(x, y, z, w).to_euler(sequence);
    let half_turn = match unit {
        crate::AngleUnit::Degrees => 180.0,
        crate::AngleUnit::Radians => std::f64::consts::PI,
    };
    let other = sequence.other_angles(e.angles.map(|a| unit.from_radians(a)), half_turn);
    write(&[
        other[0],
        other[1],
        other[2],
        if e.gimbal_lock { 1.0 } else { 0.0 },
    ]);
}

/// `a · b` (b acts first).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_compose(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) {
    put(&held(ax, ay, az, aw).compose(&held(bx, by, bz, bw)));
}

/// `a⁻¹ · b`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_difference(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) {
    put(&held(ax, ay, az, aw).difference(&held(bx, by, bz, bw)));
}

/// The inverse.
#[wasm_bindgen]
pub fn rotation_inverse(x: f64, y: f64, z: f64, w: f64) {
    put(&held(x, y, z, w).inverse());
}

/// `R v` to the scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_apply(x: f64, y: f64, z: f64, w: f64, vx: f64, vy: f64, vz: f64) -> u32 {
    match held(x, y, z, w).apply([vx, vy, vz]) {
        Ok(v) => {
            write(&v);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// `Rᵗ`.
#[wasm_bindgen]
pub fn rotation_pow(x: f64, y: f64, z: f64, w: f64, exponent: f64) -> u32 {
    put_result(held(x, y, z, w).pow(exponent))
}

/// The geodesic angle between `a` and `b` (radians, or degrees).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_angle_to(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    degrees: u32,
) -> f64 {
    unit(degrees).from_radians(held(ax, ay, az, aw).angle_to(&held(bx, by, bz, bw)))
}

/// Interpolation from `a` to `b` by `t`: `path` 0 slerp (shortest), 1 slerp
/// the long way, 2 nlerp.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_interpolate(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    t: f64,
    path: u32,
) -> u32 {
    let (a, b) = (held(ax, ay, az, aw), held(bx, by, bz, bw));
    put_result(match path {
        0 => a.slerp_along(&b, t, SlerpPath::Shortest),
        1 => a.slerp_along(&b, t, SlerpPath::Longest),
        _ => a.nlerp(&b, t),
    })
}

/// 1 when `a` and `b` are within `tolerance` rad, 0 when not, 2 for a bad
/// tolerance (error kept). No tolerance: the default, 1e-12.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_equals(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    tolerance: Option<f64>,
) -> u32 {
    let tolerance = tolerance.unwrap_or(DEFAULT_EQUALS_TOLERANCE);
    match held(ax, ay, az, aw).equals(&held(bx, by, bz, bw), tolerance) {
        Ok(equal) => u32::from(equal),
        Err(e) => {
            fail(e);
            2
        }
    }
}

/// A uniformly random rotation for a seed (a whole number in [0, 2⁵³)).
#[wasm_bindgen]
pub fn rotation_random(seed: f64) -> u32 {
    match super::numbers::seed_of(seed) {
        Ok(s) => {
            put(&Rotation::random(s));
            DONE
        }
        Err(e) => fail(e),
    }
}
