//! Exports of swing-twist, look-at, rotation groups and reduce. Numbers in
//! and out; names (body axes, groups, group axes) are parsed once by their
//! `parse_…` export into small codes that JS caches.

use wasm_bindgen::prelude::*;

use super::fitting::rotations_of;
use super::memory::put_groups;
use super::rotation::{held, put_result};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::{
    group_axis, Axis, BodyAxis, LookAtAxes, QuaternionOrder, Rotation, RotationGroup,
    MAX_GROUP_ORDER,
};

/// Swing x, y, z, w, twist x, y, z, w and the twist angle (9 numbers) to the
/// scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_swing_twist(x: f64, y: f64, z: f64, w: f64, ax: f64, ay: f64, az: f64) -> u32 {
    match held(x, y, z, w).swing_twist([ax, ay, az]) {
        Ok(st) => {
            let s = st.swing.to_quaternion_array(QuaternionOrder::Xyzw);
            let t = st.twist.to_quaternion_array(QuaternionOrder::Xyzw);
            write(&[
                s[0],
                s[1],
                s[2],
                s[3],
                t[0],
                t[1],
                t[2],
                t[3],
                st.twist_angle,
            ]);
            DONE
        }
        Err(e) => fail(e),
    }
}

/// The code (0 = `"+x"` … 5 = `"-z"`) of a body axis name, or −1 (error kept);
/// `up` 1 names the option `upAxis` in the error, 0 `forwardAxis`.
#[wasm_bindgen]
pub fn parse_body_axis(name: &str, up: u32) -> i32 {
    let option = if up != 0 { "upAxis" } else { "forwardAxis" };
    match BodyAxis::parse(option, name) {
        Ok(a) => a as i32,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// The look-at rotation, body axes by code from [`parse_body_axis`].
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_look_at(
    fx: f64,
    fy: f64,
    fz: f64,
    ux: f64,
    uy: f64,
    uz: f64,
    forward_axis: u32,
    up_axis: u32,
) -> u32 {
    let axis = |code: u32| BodyAxis::ALL[code as usize % 6];
    let axes = LookAtAxes {
        forward: axis(forward_axis),
        up: axis(up_axis),
    };
    put_result(Rotation::look_at_with([fx, fy, fz], [ux, uy, uz], axes))
}

/// Codes of the group kinds; a group's code is `kind + 5·n` (n = 1 for I, O, T).
const KINDS: u32 = 5;

/// The group of a code from [`parse_group`].
fn group(code: f64) -> RotationGroup {
    let code = if code.is_finite() && code >= 0.0 {
        code as u64
    } else {
        0
    };
    let n = ((code / u64::from(KINDS)) as u32).clamp(1, MAX_GROUP_ORDER);
    match code % u64::from(KINDS) {
        0 => RotationGroup::Icosahedral,
        1 => RotationGroup::Octahedral,
        2 => RotationGroup::Tetrahedral,
        3 => RotationGroup::Dihedral(n),
        _ => RotationGroup::Cyclic(n),
    }
}

/// The code of a group name (`"I"`, `"O"`, `"T"`, `"D<n>"`, `"C<n>"`), or −1 (error kept).
#[wasm_bindgen]
pub fn parse_group(name: &str) -> f64 {
    match RotationGroup::parse(name) {
        Ok(g) => {
            let (kind, n) = match g {
                RotationGroup::Icosahedral => (0, 1),
                RotationGroup::Octahedral => (1, 1),
                RotationGroup::Tetrahedral => (2, 1),
                RotationGroup::Dihedral(n) => (3, n),
                RotationGroup::Cyclic(n) => (4, n),
            };
            f64::from(kind) + f64::from(KINDS) * f64::from(n)
        }
        Err(e) => {
            fail(e);
            -1.0
        }
    }
}

/// The code (0 = X, 1 = Y, 2 = Z) of a group axis name, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_group_axis(name: &str) -> i32 {
    match group_axis(name) {
        Ok(a) => a.index() as i32,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// The elements of a group (code from [`parse_group`]) about an axis code, as
/// x, y, z, w quaternions (4 numbers each) in the result buffer.
#[wasm_bindgen]
pub fn rotation_group(code: f64, axis: u32) -> u32 {
    let g = group(code);
    let axis = [Axis::X, Axis::Y, Axis::Z][axis as usize % 3];
    put_groups(
        g.len(),
        (0..g.len()).map(|i| {
            g.element(i, axis)
                .to_quaternion_array(QuaternionOrder::Xyzw)
        }),
    )
}

/// `reduce` of a held rotation by flat x, y, z, w rotations on the left and
/// right (`has_left`/`has_right` 0: that side is the identity).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_reduce(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    left: &[f64],
    has_left: u32,
    right: &[f64],
    has_right: u32,
) -> u32 {
    let result = (|| {
        let left = if has_left != 0 {
            Some(rotations_of("left", left)?)
        } else {
            None
        };
        let right = if has_right != 0 {
            Some(rotations_of("right", right)?)
        } else {
            None
        };
        held(x, y, z, w).reduce(left.as_deref(), right.as_deref())
    })();
    put_result(result)
}
