//! Per-call exports of the `RigidTransform` class. A transform crosses as
//! seven numbers: the x, y, z, w of its canonical unit quaternion, then its
//! translation x, y, z, which JS holds; new transforms are written to the
//! scratch area in the same form (other results: the numbers they are).

use wasm_bindgen::prelude::*;

use super::codes::{layout, order};
use super::matrix4::read_matrix4_export;
use super::rotation::held;
use super::scratch::write;
use super::status::{fail, DONE};
use crate::{
    Error, QuaternionOrder, RigidTransform, DEFAULT_EQUALS_TOLERANCE, DEFAULT_TRANSLATION_TOLERANCE,
};

/// A transform JS holds: its canonical unit quaternion (trusted as unit, as
/// [`held`]) and its translation (finite: JS only holds numbers this module
/// wrote, so the check cannot fail).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn transform(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    tx: f64,
    ty: f64,
    tz: f64,
) -> Result<RigidTransform, Error> {
    RigidTransform::from_components([tx, ty, tz], held(x, y, z, w))
}

/// Writes the seven numbers of a transform (x, y, z, w, tx, ty, tz) to the
/// scratch area, or keeps the error.
fn put_result(result: Result<RigidTransform, Error>) -> u32 {
    match result {
        Ok(tf) => {
            let [x, y, z, w] = tf.rotation().to_quaternion_array(QuaternionOrder::Xyzw);
            let [tx, ty, tz] = tf.translation();
            write(&[x, y, z, w, tx, ty, tz]);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// Writes `result`'s numbers to the scratch area, or keeps the error.
fn put_numbers<const N: usize>(result: Result<[f64; N], Error>) -> u32 {
    match result {
        Ok(values) => {
            write(&values);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// The transform that only translates (`translation` must be finite).
#[wasm_bindgen]
pub fn rigid_from_translation(tx: f64, ty: f64, tz: f64) -> u32 {
    put_result(RigidTransform::from_translation([tx, ty, tz]))
}

/// From a translation and a held rotation (x, y, z, w).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_from_components(tx: f64, ty: f64, tz: f64, x: f64, y: f64, z: f64, w: f64) -> u32 {
    put_result(transform(x, y, z, w, tx, ty, tz))
}

/// From a 4×4 transform: 16 numbers in the layout of `layout_code` (0
/// row-major, 1 column-major, 2 the four rows of a nested array), the
/// rotation by `Rotation.fromMatrix4`'s rules, the translation its last
/// column (no tolerance: the default, 1e-6).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_from_matrix4(
    m0: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    m8: f64,
    m9: f64,
    m10: f64,
    m11: f64,
    m12: f64,
    m13: f64,
    m14: f64,
    m15: f64,
    layout_code: u32,
    orthonormalize: u32,
    tolerance: Option<f64>,
) -> u32 {
    let values = [
        m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15,
    ];
    put_result(read_matrix4_export(
        &values,
        layout_code,
        orthonormalize,
        tolerance,
        RigidTransform::from_matrix4_rows,
        RigidTransform::from_matrix4,
    ))
}

/// From a dual quaternion: the real part, then the dual part, each four
/// numbers in the order of `order_code` (0 x,y,z,w as gl-matrix `quat2`, 1
/// w,x,y,z).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_from_dual_quaternion(
    r0: f64,
    r1: f64,
    r2: f64,
    r3: f64,
    d0: f64,
    d1: f64,
    d2: f64,
    d3: f64,
    order_code: u32,
) -> u32 {
    put_result(RigidTransform::from_dual_quaternion(
        [r0, r1, r2, r3, d0, d1, d2, d3],
        order(order_code),
    ))
}

/// From exponential coordinates: the rotation vector, then the translation
/// part of the twist.
#[wasm_bindgen]
pub fn rigid_from_exp_coords(v0: f64, v1: f64, v2: f64, v3: f64, v4: f64, v5: f64) -> u32 {
    put_result(RigidTransform::from_exp_coords([v0, v1, v2, v3, v4, v5]))
}

/// The 4×4 matrix of a held transform, 16 numbers in a layout code, to the
/// scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_to_matrix4(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    tx: f64,
    ty: f64,
    tz: f64,
    layout_code: u32,
) -> u32 {
    put_numbers(transform(x, y, z, w, tx, ty, tz).map(|tf| tf.to_matrix4(layout(layout_code))))
}

/// The canonical dual quaternion (real part's w ≥ 0) of a held transform,
/// 8 numbers in an order code, to the scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_to_dual_quaternion(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    tx: f64,
    ty: f64,
    tz: f64,
    order_code: u32,
) -> u32 {
    put_numbers(
        transform(x, y, z, w, tx, ty, tz).map(|tf| tf.to_dual_quaternion(order(order_code))),
    )
}

/// The exponential coordinates (the SE(3) logarithm) of a held transform,
/// 6 numbers, to the scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_to_exp_coords(x: f64, y: f64, z: f64, w: f64, tx: f64, ty: f64, tz: f64) -> u32 {
    put_numbers(transform(x, y, z, w, tx, ty, tz).and_then(|tf| tf.to_exp_coords()))
}

/// `a · b` (b acts first).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_compose(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    atx: f64,
    aty: f64,
    atz: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
) -> u32 {
    put_result(
        transform(ax, ay, az, aw, atx, aty, atz)
            .and_then(|a| transform(bx, by, bz, bw, btx, bty, btz).and_then(|b| a.compose(&b))),
    )
}

/// The inverse transform.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_inverse(x: f64, y: f64, z: f64, w: f64, tx: f64, ty: f64, tz: f64) -> u32 {
    put_result(transform(x, y, z, w, tx, ty, tz).and_then(|tf| tf.inverse()))
}

/// `R p + t` to the scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_apply(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    tx: f64,
    ty: f64,
    tz: f64,
    px: f64,
    py: f64,
    pz: f64,
) -> u32 {
    put_numbers(transform(x, y, z, w, tx, ty, tz).and_then(|tf| tf.apply([px, py, pz])))
}

/// The transform to the real power `n` (along its screw).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_pow(x: f64, y: f64, z: f64, w: f64, tx: f64, ty: f64, tz: f64, n: f64) -> u32 {
    put_result(transform(x, y, z, w, tx, ty, tz).and_then(|tf| tf.pow(n)))
}

/// Screw linear interpolation from `a` (t = 0) to `b` (t = 1).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_interpolate(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    atx: f64,
    aty: f64,
    atz: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
    t: f64,
) -> u32 {
    put_result(
        transform(ax, ay, az, aw, atx, aty, atz).and_then(|a| {
            transform(bx, by, bz, bw, btx, bty, btz).and_then(|b| a.interpolate(&b, t))
        }),
    )
}

/// 1 when `a` and `b` are within the tolerances, 0 when not, 2 for a bad
/// tolerance (error kept). No tolerance: the defaults, 1e-12 rad and 1e-12.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_equals(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    atx: f64,
    aty: f64,
    atz: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
    rotation_tolerance: Option<f64>,
    translation_tolerance: Option<f64>,
) -> u32 {
    let result = transform(ax, ay, az, aw, atx, aty, atz).and_then(|a| {
        transform(bx, by, bz, bw, btx, bty, btz).and_then(|b| {
            a.equals(
                &b,
                rotation_tolerance.unwrap_or(DEFAULT_EQUALS_TOLERANCE),
                translation_tolerance.unwrap_or(DEFAULT_TRANSLATION_TOLERANCE),
            )
        })
    });
    match result {
        Ok(equal) => u32::from(equal),
        Err(e) => {
            fail(e);
            2
        }
    }
}
