//! wasm-bindgen tests (headless Node) of the swing-twist, look-at, rotation
//! group and reduce exports (`rotations::ffi::geometry`): each writes the
//! core's result, names parse to the codes JS caches, bad input is a kept
//! typed error and never a trap.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::geometry::{
    parse_body_axis, parse_group, parse_group_axis, rotation_group, rotation_look_at,
    rotation_reduce, rotation_swing_twist,
};
use rotations::{Axis, BodyAxis, LookAtAxes, QuaternionOrder, Rotation, RotationGroup};
use wasm_bindgen_test::wasm_bindgen_test;

fn rotation(q: &[f64]) -> Rotation {
    Rotation::from_quaternion_array([q[0], q[1], q[2], q[3]], QuaternionOrder::Xyzw).unwrap()
}

#[wasm_bindgen_test]
fn swing_twist_writes_swing_twist_and_angle() {
    let r = Rotation::from_rotation_vector([0.3, -0.2, 0.9]).unwrap();
    let q = xyzw(&r);
    done(rotation_swing_twist(q[0], q[1], q[2], q[3], 0.0, 0.0, 2.0));
    let s = scratch_n(9);
    let st = r.swing_twist([0.0, 0.0, 2.0]).unwrap();
    assert_eq!(s[..4], xyzw(&st.swing));
    assert_eq!(s[4..8], xyzw(&st.twist));
    assert_eq!(s[8], st.twist_angle);
    assert!(rotation(&s[..4]).compose(&rotation(&s[4..8])).angle_to(&r) < 1e-15);
    // A rotation about a perpendicular axis: the twist is exactly the identity.
    let perpendicular = Rotation::from_axis_angle([1.0, 1.0, 0.0], 2.5).unwrap();
    let p = xyzw(&perpendicular);
    done(rotation_swing_twist(p[0], p[1], p[2], p[3], 0.0, 0.0, -1.0));
    let s = scratch_n(9);
    assert_eq!(s[..4], p);
    assert_eq!(s[4..9], [0.0, 0.0, 0.0, 1.0, 0.0]);
    // A half turn about the axis itself: the swing is the identity, the twist angle +π.
    done(rotation_swing_twist(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -3.0));
    let s = scratch_n(9);
    assert_eq!(s[..4], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(s[8], std::f64::consts::PI);
    range_error(
        rotation_swing_twist(q[0], q[1], q[2], q[3], 0.0, 0.0, 0.0),
        "axis has zero length; give a non-zero axis (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_swing_twist(q[0], q[1], q[2], q[3], 1.0, f64::NAN, 0.0),
        "axis[1] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_swing_twist(q[0], q[1], q[2], q[3], f64::INFINITY, 0.0, 0.0),
        "axis[0] is Infinity; every number must be finite",
        "non-finite",
    );
}

#[wasm_bindgen_test]
fn body_axis_names_parse_to_their_codes() {
    for (code, axis) in BodyAxis::ALL.iter().enumerate() {
        assert_eq!(parse_body_axis(axis.name(), 0), code as i32);
        assert_eq!(parse_body_axis(axis.name(), 1), code as i32);
    }
    assert_eq!(parse_body_axis("z", 0), -1);
    let e = kept();
    assert_eq!(
        e.message,
        "forwardAxis \"z\" is not known; use \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\""
    );
    assert_eq!((e.code.as_str(), e.range), ("unknown-option-value", false));
    assert_eq!(parse_body_axis("+Y", 1), -1);
    assert_eq!(
        kept().message,
        "upAxis \"+Y\" is not known; use \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\""
    );
}

#[wasm_bindgen_test]
fn look_at_writes_the_core_rotation() {
    let code = |name: &str| parse_body_axis(name, 0) as u32;
    // The three.js camera default: -z forward, +y up.
    done(rotation_look_at(
        1.0,
        -2.0,
        0.5,
        0.1,
        1.0,
        0.0,
        code("-z"),
        code("+y"),
    ));
    let expected = Rotation::look_at([1.0, -2.0, 0.5], [0.1, 1.0, 0.0]).unwrap();
    assert_eq!(scratch_n(4), xyzw(&expected));
    // glTF / Unity: +z forward.
    done(rotation_look_at(
        0.0,
        0.0,
        -3.0,
        0.0,
        1.0,
        0.0,
        code("+z"),
        code("+y"),
    ));
    let r = rotation(&scratch_n(4));
    assert_eq!(r.apply([0.0, 0.0, 1.0]).unwrap(), [0.0, 0.0, -1.0]);
    assert_eq!(r.apply([0.0, 1.0, 0.0]).unwrap(), [0.0, 1.0, 0.0]);
    let axes = LookAtAxes {
        forward: BodyAxis::PlusX,
        up: BodyAxis::MinusZ,
    };
    done(rotation_look_at(
        0.2,
        0.3,
        0.4,
        -1.0,
        0.0,
        0.0,
        code("+x"),
        code("-z"),
    ));
    let expected = Rotation::look_at_with([0.2, 0.3, 0.4], [-1.0, 0.0, 0.0], axes).unwrap();
    assert_eq!(scratch_n(4), xyzw(&expected));
    range_error(
        rotation_look_at(0.0, 0.0, -1.0, 0.0, 0.0, 2.0, code("-z"), code("+y")),
        "forward and up are opposite (the angle between them is 3.141592653589793 rad); \
         give an up direction that is not along forward",
        "parallel",
    );
    range_error(
        rotation_look_at(1.0, 1.0, 0.0, 2.0, 2.0, 0.0, code("-z"), code("+y")),
        "forward and up are parallel (the angle between them is 0 rad); \
         give an up direction that is not along forward",
        "parallel",
    );
    range_error(
        rotation_look_at(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, code("-z"), code("+y")),
        "forward has zero length; give a non-zero forward (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_look_at(0.0, 0.0, -1.0, 0.0, 0.0, 0.0, code("-z"), code("+y")),
        "up has zero length; give a non-zero up (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_look_at(0.0, 0.0, -1.0, 0.0, f64::NAN, 0.0, code("-z"), code("+y")),
        "up[1] is NaN; every number must be finite",
        "non-finite",
    );
    type_error(
        rotation_look_at(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, code("-z"), code("+z")),
        "forwardAxis \"-z\" and upAxis \"+z\" lie along the same axis; \
         give two different axes, such as \"-z\" and \"+y\"",
        "same-axis",
    );
    // Codes out of range (JS only passes parsed ones) wrap: no trap.
    done(rotation_look_at(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, u32::MAX, 7));
}

#[wasm_bindgen_test]
fn groups_parse_and_write_their_elements() {
    for (name, axis, len) in [
        ("I", Axis::Z, 60),
        ("O", Axis::Z, 24),
        ("T", Axis::Z, 12),
        ("D6", Axis::X, 12),
        ("C5", Axis::Y, 5),
        ("D1", Axis::Z, 2),
        ("C1", Axis::Z, 1),
    ] {
        let code = parse_group(name);
        assert!(code >= 0.0, "{name}: {:?}", kept());
        done(rotation_group(code, axis.index() as u32));
        let numbers = result();
        assert_eq!(numbers.len(), 4 * len, "{name}");
        let group = RotationGroup::parse(name).unwrap();
        let expected: Vec<f64> = Rotation::rotation_group(group, axis)
            .unwrap()
            .iter()
            .flat_map(xyzw)
            .collect();
        assert_eq!(numbers, expected, "{name}");
    }
    // The largest n keeps its code exactly (an f64 carries it).
    let code = parse_group("C16777216");
    assert_eq!(code, 4.0 + 5.0 * 16_777_216.0);
    for (name, axis) in [("X", 0), ("x", 0), ("Y", 1), ("y", 1), ("Z", 2), ("z", 2)] {
        assert_eq!(parse_group_axis(name), axis);
    }
    assert_eq!(parse_group_axis("W"), -1);
    let e = kept();
    assert_eq!(
        e.message,
        "axis \"W\" is not known; use \"X\", \"Y\" or \"Z\" (the default; lower case too)"
    );
    assert!(!e.range);
    assert_eq!(parse_group("Q"), -1.0);
    assert_eq!(
        kept(),
        Kept {
            message: "unknown group \"Q\"; use \"I\", \"O\", \"T\", \"D<n>\" or \"C<n>\" with a whole n >= 1, such as \"D6\"".to_owned(),
            code: "unknown-group".to_owned(),
            range: false,
            index: None,
        }
    );
    for name in ["D0", "C1.5", "D16777217", "C-3"] {
        assert_eq!(parse_group(name), -1.0, "{name}");
        let e = kept();
        assert_eq!(
            e.message,
            format!(
                "group \"{name}\": n must be a whole number from 1 to 16777216, such as \"D6\""
            )
        );
        assert!(e.range);
    }
    // Codes JS never makes (negative, NaN, huge) still give a group, not a trap.
    for code in [-1.0, f64::NAN, f64::INFINITY, 1e300] {
        done(rotation_group(code, 9));
    }
}

#[wasm_bindgen_test]
fn reduce_by_sides_or_the_identity() {
    let cube = Rotation::rotation_group(RotationGroup::Octahedral, Axis::Z).unwrap();
    let flat: Vec<f64> = cube.iter().flat_map(xyzw).collect();
    let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], 1.7).unwrap();
    let q = xyzw(&r);
    done(rotation_reduce(q[0], q[1], q[2], q[3], &flat, 1, &[], 0));
    assert_eq!(scratch_n(4), xyzw(&r.reduce(Some(&cube), None).unwrap()));
    close(
        &[rotation(&scratch_n(4)).to_axis_angle().angle],
        &[1.7 - std::f64::consts::FRAC_PI_2],
        1e-15,
    );
    done(rotation_reduce(q[0], q[1], q[2], q[3], &flat, 1, &flat, 1));
    assert_eq!(
        scratch_n(4),
        xyzw(&r.reduce(Some(&cube), Some(&cube)).unwrap())
    );
    done(rotation_reduce(q[0], q[1], q[2], q[3], &[], 0, &flat, 1));
    assert_eq!(scratch_n(4), xyzw(&r.reduce(None, Some(&cube)).unwrap()));
    // Neither side: the rotation itself.
    done(rotation_reduce(q[0], q[1], q[2], q[3], &[], 0, &[], 0));
    assert_eq!(scratch_n(4), q);
    // Sides given in any length, normalised.
    done(rotation_reduce(
        q[0],
        q[1],
        q[2],
        q[3],
        &[0.0, 0.0, 0.0, -3.0],
        1,
        &[],
        0,
    ));
    assert_eq!(scratch_n(4), q);
    type_error(
        rotation_reduce(q[0], q[1], q[2], q[3], &[], 1, &[], 0),
        "left is empty; give at least one rotation, or leave it out for the identity",
        "empty",
    );
    type_error(
        rotation_reduce(q[0], q[1], q[2], q[3], &[], 0, &[], 1),
        "right is empty; give at least one rotation, or leave it out for the identity",
        "empty",
    );
    type_error(
        rotation_reduce(q[0], q[1], q[2], q[3], &[1.0, 2.0, 3.0], 1, &[], 0),
        "left has 3 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
        "wrong-length",
    );
    failed(
        rotation_reduce(
            q[0],
            q[1],
            q[2],
            q[3],
            &[],
            0,
            &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            1,
        ),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(1),
    );
}
