//! wasm-bindgen tests (headless Node) of the angular velocity exports
//! (`rotations::ffi::velocities`): the frame names, and one velocity per
//! interval written to the result buffer, the core's result bit for bit.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::velocities::{angular_velocities_of, parse_velocity_frame};
use rotations::{angular_velocities, Rotation, VelocityFrame};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn frame_names_parse_to_codes() {
    assert_eq!(parse_velocity_frame("world"), 0);
    assert_eq!(parse_velocity_frame("body"), 1);
    assert_eq!(parse_velocity_frame("space"), -1);
    let k = kept();
    assert_eq!(
        k.message,
        "frame \"space\" is not known; use \"world\" (the default) or \"body\""
    );
    assert_eq!(k.code, "unknown-option-value");
    assert!(!k.range);
}

#[wasm_bindgen_test]
fn velocities_are_the_cores_in_both_frames() {
    let yaw = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
    let roll = Rotation::from_axis_angle([1.0, 0.0, 0.0], 0.3).unwrap();
    let rs = [
        yaw,
        yaw.compose(&roll),
        roll.compose(&yaw),
        Rotation::random(5),
    ];
    let mut flat: Vec<f64> = rs.iter().flat_map(xyzw).collect();
    // A sign flip on the way changes nothing.
    for c in &mut flat[4..8] {
        *c = -*c;
    }
    let times = [0.0, 0.5, 0.75, 2.0];
    for (code, frame) in [(0, VelocityFrame::World), (1, VelocityFrame::Body)] {
        done(angular_velocities_of(&flat, &times, code));
        let expected = angular_velocities(flat.as_chunks::<4>().0, &times, frame).unwrap();
        assert_eq!(result(), expected.as_flattened());
    }
    done(angular_velocities_of(&flat[..8], &times[..2], 1));
    close(&result(), &[0.6, 0.0, 0.0], 1e-15);
    done(angular_velocities_of(&flat[..8], &times[..2], 0));
    close(&result(), &[0.0, 0.6, 0.0], 1e-15);
}

#[wasm_bindgen_test]
fn bad_input_is_a_typed_error() {
    let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.1, 1.0, 0.0, 0.1, 0.0, 1.0];
    range_error(
        angular_velocities_of(&q, &[0.0, 1.0, 1.0], 0),
        "times[2] = 1 is not after times[1] = 1; times must be strictly increasing",
        "not-increasing",
    );
    range_error(
        angular_velocities_of(&q, &[0.0, f64::NAN, 1.0], 0),
        "times[1] is NaN; every number must be finite",
        "non-finite",
    );
    type_error(
        angular_velocities_of(&q, &[0.0, 1.0], 0),
        "times has 2 elements but quaternions has 3; give both the same number of elements",
        "length-mismatch",
    );
    type_error(
        angular_velocities_of(&q[..4], &[0.0], 0),
        "1 sample is given; angular velocities need at least 2 samples (one step)",
        "too-few-samples",
    );
    type_error(
        angular_velocities_of(&q[..5], &[0.0], 0),
        "quaternions has 5 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
        "wrong-length",
    );
    failed(
        angular_velocities_of(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0], &[0.0, 1.0], 0),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(1),
    );
    range_error(
        angular_velocities_of(&q[..8], &[-1e308, 1e308], 1),
        "time step overflows a 64-bit float (above 1.8e308); give smaller numbers",
        "overflow",
    );
}
