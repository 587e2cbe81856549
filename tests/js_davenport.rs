//! wasm-bindgen tests (headless Node) of the Davenport exports
//! (`rotations::ffi::davenport`): axes as 9 numbers, an order code, the
//! angles (or the rotation) in the scratch area, the numbers the core computes.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::davenport::*;
use rotations::{EulerKind, EulerSequence, QuaternionOrder, Rotation};
use std::f64::consts::FRAC_PI_2;
use wasm_bindgen_test::wasm_bindgen_test;

const AXES: [[f64; 3]; 3] = [[0.0, 0.0, 2.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]];

fn from(axes: [[f64; 3]; 3], order: u32, angles: [f64; 3], degrees: u32) -> u32 {
    let [a, b, c] = axes;
    rotation_from_davenport(
        a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], order, angles[0], angles[1],
        angles[2], degrees,
    )
}

fn to(q: [f64; 4], axes: [[f64; 3]; 3], order: u32, degrees: u32) -> u32 {
    let [a, b, c] = axes;
    rotation_to_davenport(
        q[0], q[1], q[2], q[3], a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], order,
        degrees,
    )
}

#[wasm_bindgen_test]
fn order_codes() {
    assert_eq!(parse_davenport_order("intrinsic"), 0);
    assert_eq!(parse_davenport_order("extrinsic"), 1);
    assert_eq!(parse_davenport_order("e"), -1);
    assert_eq!(
        kept(),
        Kept {
            message: "order \"e\" is not known; use \"intrinsic\" (rotating axes) or \"extrinsic\" (fixed axes)"
                .to_owned(),
            code: "unknown-option-value".to_owned(),
            range: false,
            index: None,
        }
    );
}

#[wasm_bindgen_test]
fn from_davenport_writes_the_core_rotation() {
    for (code, order) in [(0, EulerKind::Intrinsic), (1, EulerKind::Extrinsic)] {
        let angles = [0.3, -0.2, 1.1];
        done(from(AXES, code, angles, 0));
        let expected = Rotation::from_davenport(AXES, order, angles)
            .unwrap()
            .to_quaternion_array(QuaternionOrder::Xyzw);
        assert_eq!(scratch_n(4), expected.to_vec());
        // Degrees: reduced modulo 360 first, as fromEuler.
        done(from(
            AXES,
            code,
            [
                0.3f64.to_degrees() + 720.0,
                -0.2f64.to_degrees(),
                1.1f64.to_degrees() - 360.0,
            ],
            1,
        ));
        close(&scratch_n(4), &expected, 1e-15);
    }
}

#[wasm_bindgen_test]
fn to_davenport_writes_angles_and_the_lock_flag() {
    let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3]).unwrap();
    let q = r.to_quaternion_array(QuaternionOrder::Xyzw);
    for (code, order) in [(0, EulerKind::Intrinsic), (1, EulerKind::Extrinsic)] {
        let d = r.to_davenport(AXES, order).unwrap();
        done(to(q, AXES, code, 0));
        assert_eq!(
            scratch_n(4),
            vec![d.angles[0], d.angles[1], d.angles[2], 0.0]
        );
        done(to(q, AXES, code, 1));
        assert_eq!(
            scratch_n(4),
            vec![
                d.angles[0].to_degrees(),
                d.angles[1].to_degrees(),
                d.angles[2].to_degrees(),
                0.0
            ]
        );
    }
    // Coordinate axes: toEuler's numbers; at lock the flag is 1 and the third angle 0.
    let zyx = EulerSequence::parse("ZYX").unwrap();
    let locked = Rotation::from_euler(zyx, [0.4, FRAC_PI_2, -0.9]).unwrap();
    let axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]];
    done(to(
        locked.to_quaternion_array(QuaternionOrder::Xyzw),
        axes,
        0,
        0,
    ));
    let e = locked.to_euler(zyx);
    assert!(e.gimbal_lock);
    assert_eq!(scratch_n(4), vec![e.angles[0], e.angles[1], 0.0, 1.0]);
}

#[wasm_bindgen_test]
fn bad_axes_and_angles_keep_their_errors() {
    let zero = [[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
    range_error(
        from(zero, 0, [0.0; 3], 0),
        "axes[1] has zero length; give a non-zero axes[1] (it is normalised)",
        "zero-length",
    );
    range_error(
        to([0.0, 0.0, 0.0, 1.0], zero, 1, 0),
        "axes[1] has zero length; give a non-zero axes[1] (it is normalised)",
        "zero-length",
    );
    let tilted = [[1.0, 0.0, 0.0], [0.001, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(from(tilted, 0, [0.0; 3], 0), 1);
    let k = kept();
    assert!(k.range && k.code == "not-orthogonal", "{k:?}");
    assert!(
        k.message.starts_with(
            "axes[0] and axes[1] are not perpendicular: the angle between them is 90° − 1.0e-3 rad"
        ),
        "{}",
        k.message
    );
    range_error(
        from(AXES, 1, [0.0, f64::NAN, 0.0], 1),
        "angles[1] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        to(
            [0.0, 0.0, 0.0, 1.0],
            [[0.0, f64::INFINITY, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            0,
            0,
        ),
        "axes[0][1] is Infinity; every number must be finite",
        "non-finite",
    );
}
