//! Exports of Davenport angles (`Rotation.fromDavenport`, `toDavenport`):
//! the three axes cross as 9 numbers (axis by axis), the order as a code
//! from [`parse_davenport_order`].

use wasm_bindgen::prelude::*;

use super::codes::unit;
use super::rotation::{held, put_result};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::{EulerKind, Rotation};

/// The order of a code from [`parse_davenport_order`].
#[inline(always)]
fn order(code: u32) -> EulerKind {
    if code == 1 {
        EulerKind::Extrinsic
    } else {
        EulerKind::Intrinsic
    }
}

/// 0 for `"intrinsic"`, 1 for `"extrinsic"`, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_davenport_order(name: &str) -> i32 {
    match EulerKind::parse_order(name) {
        Ok(EulerKind::Intrinsic) => 0,
        Ok(EulerKind::Extrinsic) => 1,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// From Davenport angles about three axes (any non-zero length) in an
/// order code; angles in degrees when `degrees` is 1 (reduced modulo 360).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_from_davenport(
    a0: f64,
    a1: f64,
    a2: f64,
    b0: f64,
    b1: f64,
    b2: f64,
    c0: f64,
    c1: f64,
    c2: f64,
    order_code: u32,
    first: f64,
    second: f64,
    third: f64,
    degrees: u32,
) -> u32 {
    let unit = unit(degrees);
    put_result(Rotation::from_davenport(
        [[a0, a1, a2], [b0, b1, b2], [c0, c1, c2]],
        order(order_code),
        [first, second, third].map(|v| unit.to_radians(v)),
    ))
}

/// The three Davenport angles and the gimbal-lock flag (1 or 0) to the
/// scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_to_davenport(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    a0: f64,
    a1: f64,
    a2: f64,
    b0: f64,
    b1: f64,
    b2: f64,
    c0: f64,
    c1: f64,
    c2: f64,
    order_code: u32,
    degrees: u32,
) -> u32 {
    let unit = unit(degrees);
    match held(x, y, z, w).to_davenport(
        [[a0, a1, a2], [b0, b1, b2], [c0, c1, c2]],
        order(order_code),
    ) {
        Ok(d) => {
            write(&[
                unit.from_radians(d.angles[0]),
                unit.from_radians(d.angles[1]),
                unit.from_radians(d.angles[2]),
                if d.gimbal_lock { 1.0 } else { 0.0 },
            ]);
            DONE
        }
        Err(e) => fail(e),
    }
}
