//! wasm-bindgen tests (headless Node) of status codes and the kept error:
//! a failing export returns 1 (or its documented failure value) and keeps
//! the core's error, whose message, code, class and index the TypeScript
//! layer fetches; a later failure replaces it; the module keeps working.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::batch::{
    compose_quaternions_f64, convert_f32, convert_f64, rotate_vectors_f64, slerp_quaternions_f64,
};
use rotations::ffi::codes::{parse_format, parse_layout, parse_order, parse_sequence};
use rotations::ffi::fitting::{random_quaternions, rotation_align_vectors, rotation_mean};
use rotations::ffi::keyframes::{SlerpTrack, SplineTrack};
use rotations::ffi::memory::{out_of_memory_error, wasm_array_allocate};
use rotations::ffi::rotation::*;
use rotations::ffi::status::{error_code, error_message, DONE, FAILED};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn status_codes_are_0_and_1() {
    assert_eq!((DONE, FAILED), (0, 1));
    assert_eq!(rotation_from_quaternion(0.0, 0.0, 0.0, 1.0), 0);
    assert_eq!(rotation_from_quaternion(0.0, 0.0, 0.0, 0.0), 1);
}

#[wasm_bindgen_test]
fn bad_numbers_keep_range_errors() {
    range_error(
        rotation_from_quaternion(f64::NAN, 0.0, 0.0, 1.0),
        "quaternion.x is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_from_quaternion(0.0, 0.0, 0.0, 0.0),
        "quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_from_axis_angle(0.0, 0.0, 0.0, 1.0, 0),
        "axis has zero length; give a non-zero axis (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_from_axis_angle(0.0, 0.0, 1.0, f64::INFINITY, 0),
        "angle is Infinity; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_from_axis_angle(0.0, 0.0, 1.0, f64::NEG_INFINITY, 1),
        "angle is -Infinity; every number must be finite",
        "non-finite",
    );
    let zyz = sequence_code("zyz");
    range_error(
        rotation_from_euler(zyz, 0.0, f64::NAN, 0.0, 0),
        "angles[1] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_from_rotation_vector(1.7e308, 1.7e308, 0.0, 0),
        "rotation vector length overflows a 64-bit float (above 1.8e308); give smaller numbers",
        "overflow",
    );
    range_error(
        rotation_apply(0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0, 0.0),
        "vector[0] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_interpolate(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, f64::NAN, 0),
        "t is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_interpolate(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 1),
        "the long path between two equal rotations has no direction; use slerp for the short one",
        "undefined",
    );
    range_error(
        rotation_pow(0.0, 0.0, 0.0, 1.0, f64::INFINITY),
        "exponent is Infinity; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_between(0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
        "from has zero length; give a non-zero from (it is normalised)",
        "zero-length",
    );
    range_error(
        rotation_random(1.5),
        "seed is 1.5; give a whole number",
        "not-whole-number",
    );
    range_error(
        rotation_random(-1.0),
        "seed = -1 is outside [0, 9007199254740991]; give a value in that range",
        "out-of-range",
    );
}

#[wasm_bindgen_test]
fn equals_reports_a_bad_tolerance_as_2() {
    let i = (0.0, 0.0, 0.0, 1.0);
    assert_eq!(
        rotation_equals(i.0, i.1, i.2, i.3, i.0, i.1, i.2, i.3, None),
        1
    );
    assert_eq!(
        rotation_equals(i.0, i.1, i.2, i.3, 0.0, 0.0, 1.0, 0.0, Some(0.1)),
        0
    );
    let status = rotation_equals(i.0, i.1, i.2, i.3, i.0, i.1, i.2, i.3, Some(-1.0));
    assert_eq!(status, 2);
    assert_eq!(
        kept(),
        Kept {
            message: "tolerance is -1; give a finite number >= 0".to_owned(),
            code: "invalid-tolerance".to_owned(),
            range: true,
            index: None
        }
    );
}

#[wasm_bindgen_test]
fn matrices_that_are_not_rotations() {
    let identity = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let from = |m: [f64; 9], orthonormalize: u32, tolerance: Option<f64>| {
        rotation_from_matrix(
            m[0],
            m[1],
            m[2],
            m[3],
            m[4],
            m[5],
            m[6],
            m[7],
            m[8],
            orthonormalize,
            tolerance,
        )
    };
    let mut reflection = identity;
    reflection[8] = -1.0;
    let mut drifted = identity;
    drifted[1] = 0.031;
    for orthonormalize in [0, 1] {
        range_error(
            from(reflection, orthonormalize, None),
            "not a rotation: det = -1.000 (a reflection); rotations have det = +1",
            "not-a-rotation",
        );
    }
    range_error(
        from(drifted, 0, None),
        "not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
        "not-orthogonal",
    );
    done(from(drifted, 0, Some(0.1)));
    done(from(drifted, 1, None));
    range_error(
        from(identity, 0, Some(-1.0)),
        "tolerance is -1; give a finite number >= 0",
        "invalid-tolerance",
    );
    range_error(
        from([0.0; 9], 1, None),
        "not a rotation: det = 0.000 (singular); rotations have det = +1",
        "not-a-rotation",
    );
}

#[wasm_bindgen_test]
fn unknown_names_keep_type_errors() {
    assert_eq!(parse_sequence("ZYY"), -1);
    assert_eq!(
        kept(),
        Kept {
            message: "unknown sequence \"ZYY\" (an axis repeats in a row); use three axes like \"ZYX\" (intrinsic) or \"zyx\" (extrinsic), no axis twice in a row".to_owned(),
            code: "unknown-sequence".to_owned(),
            range: false,
            index: None
        }
    );
    assert_eq!(parse_sequence("XYZW"), -1);
    assert!(
        error_message().starts_with("unknown sequence \"XYZW\" (it needs exactly three letters)")
    );
    assert_eq!(parse_format("quat"), -1);
    assert!(error_message().starts_with("unknown format \"quat\"; use \"quaternion\""));
    assert_eq!(error_code(), "unknown-format");
    assert_eq!(parse_format("euler-ZZY"), -1);
    assert!(error_message().starts_with("unknown sequence \"ZZY\""));
    assert_eq!(error_code(), "unknown-sequence");
    assert_eq!(parse_order("zyxw"), -1);
    assert_eq!(
        error_message(),
        "order \"zyxw\" is not known; use \"xyzw\" (the default) or \"wxyz\""
    );
    assert_eq!(error_code(), "unknown-option-value");
    assert_eq!(parse_layout("columns"), -1);
    assert_eq!(
        error_message(),
        "layout \"columns\" is not known; use \"row-major\" (the default) or \"column-major\""
    );
    // A huge name makes a short message.
    assert_eq!(parse_format(&"q".repeat(100_000)), -1);
    assert!(error_message().len() < 400, "{}", error_message().len());
}

#[wasm_bindgen_test]
fn batch_errors_carry_the_element_index() {
    let input = [0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    let (quaternion, matrix) = (format_code("quaternion"), format_code("matrix"));
    let a = stage(&[&input], 18);
    failed(
        convert_f64(a[0], 8, a[1], 18, quaternion, matrix, 0, 0, None),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(1),
    );
    let narrow: Vec<f32> = input.iter().map(|v| *v as f32).collect();
    let a = stage(&[&narrow], 18);
    failed(
        convert_f32(a[0], 8, a[1], 18, quaternion, matrix, 0, 0, None),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(1),
    );
    let drifted = [1.0f64, 0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let a = stage(&[&drifted], 4);
    failed(
        convert_f64(a[0], 9, a[1], 4, matrix, quaternion, 0, 0, None),
        "element 0: not orthogonal (max |RRᵀ - I| = 1.0e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
        "not-orthogonal",
        true,
        Some(0),
    );
    // A later success does not clear the kept error; a later failure replaces it.
    done(convert_f64(
        a[0], 9, a[1], 4, matrix, quaternion, 0, 1, None,
    ));
    assert_eq!(kept().index, Some(0));
    assert_eq!(parse_order("?"), -1);
    assert_eq!(
        kept(),
        Kept {
            message: "order \"?\" is not known; use \"xyzw\" (the default) or \"wxyz\"".to_owned(),
            code: "unknown-option-value".to_owned(),
            range: false,
            index: None
        }
    );
}

#[wasm_bindgen_test]
fn batch_lengths_keep_type_errors() {
    let (quaternion, matrix) = (format_code("quaternion"), format_code("matrix"));
    let ten = [0.0f64; 10];
    let a = stage(&[&ten], 18);
    type_error(
        convert_f64(a[0], 10, a[1], 18, quaternion, matrix, 0, 0, None),
        "input has 10 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)",
        "wrong-length",
    );
    let one = [1.0f64];
    let a = stage(&[&one], 9);
    type_error(
        convert_f64(a[0], 1, a[1], 9, quaternion, matrix, 0, 0, None),
        "input has 1 number, not a multiple of 4 (format \"quaternion\" uses 4 per element)",
        "wrong-length",
    );
    let q = [0.0f64, 0.0, 0.0, 1.0];
    let a = stage(&[&q], 5);
    type_error(
        convert_f64(a[0], 4, a[1], 5, quaternion, matrix, 0, 0, None),
        "output needs 9 numbers, got 5",
        "wrong-length",
    );
    let (eight, twelve) = ([0.0f64; 8], [0.0f64; 12]);
    let a = stage(&[&eight, &twelve], 12);
    type_error(
        compose_quaternions_f64(a[0], 8, a[1], 12, a[2], 12),
        "a has 2 elements but b has 3; give the same number, or exactly one to use for all",
        "length-mismatch",
    );
    let four = [0.0f64, 0.0, 0.0, 1.0];
    let a = stage(&[&four, &four], 3);
    let status = rotate_vectors_f64(a[0], 4, a[1], 4, a[2], 3);
    assert_eq!(status, FAILED);
    assert!(
        error_message().starts_with("vectors has 4 numbers"),
        "{}",
        error_message()
    );
    let a = stage(&[&four, &four], 4);
    range_error(
        slerp_quaternions_f64(a[0], 4, a[1], 4, f64::INFINITY, a[2], 4),
        "t is Infinity; every number must be finite",
        "non-finite",
    );
}

#[wasm_bindgen_test]
fn operations_that_do_not_broadcast_do_not_offer_it() {
    let two = [0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    assert!(SlerpTrack::create(&[0.0, 1.0, 2.0], &two).is_none());
    assert_eq!(
        kept(),
        Kept {
            message:
                "times has 3 elements but rotations has 2; give both the same number of elements"
                    .to_owned(),
            code: "length-mismatch".to_owned(),
            range: false,
            index: None
        }
    );
    assert!(SplineTrack::create(&[0.0], &two).is_none());
    assert_eq!(
        error_message(),
        "times has 1 element but rotations has 2; give both the same number of elements"
    );
    type_error(
        rotation_mean(&two, &[1.0], 1),
        "weights has 1 element but rotations has 2; give both the same number of elements",
        "length-mismatch",
    );
    type_error(
        rotation_align_vectors(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0], &[], 0),
        "a has 1 element but b has 2; give both the same number of elements",
        "length-mismatch",
    );
    type_error(
        rotation_align_vectors(
            &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            &[0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
            &[1.0],
            1,
        ),
        "weights has 1 element but a has 2; give both the same number of elements",
        "length-mismatch",
    );
}

#[wasm_bindgen_test]
fn allocation_errors() {
    assert_eq!(out_of_memory_error(4_000_000_000.0), 0);
    assert_eq!(
        kept(),
        Kept {
            message: "4000.0 MB could not be allocated; convert fewer rotations at a time"
                .to_owned(),
            code: "out-of-memory".to_owned(),
            range: true,
            index: None
        }
    );
    // Beyond wasm32's 4 GiB (what JS finds before any call): still its size.
    assert_eq!(out_of_memory_error(8_589_934_592.0), 0);
    assert_eq!(
        error_message(),
        "8589.9 MB could not be allocated; convert fewer rotations at a time"
    );
    assert_eq!(wasm_array_allocate(-1.0, 0), 0);
    assert_eq!(
        error_message(),
        "length = -1 is outside [0, 268435456]; give a value in that range"
    );
    assert_eq!(wasm_array_allocate(1.5, 1), 0);
    assert_eq!(error_message(), "length is 1.5; give a whole number");
    assert_eq!(wasm_array_allocate(f64::NAN, 0), 0);
    assert_eq!(error_code(), "out-of-range");
    range_error(
        random_quaternions(1.5, 1.0),
        "count is 1.5; give a whole number",
        "not-whole-number",
    );
    range_error(
        random_quaternions(-1.0, 1.0),
        "count = -1 is outside [0, 16777216]; give a value in that range",
        "out-of-range",
    );
}

#[wasm_bindgen_test]
fn the_module_keeps_working_after_errors() {
    let (quaternion, matrix) = (format_code("quaternion"), format_code("matrix"));
    for _ in 0..1000 {
        assert_eq!(rotation_from_quaternion(f64::NAN, 0.0, 0.0, 0.0), FAILED);
        let three = [0.0f64; 3];
        let a = stage(&[&three], 0);
        assert_eq!(
            convert_f64(a[0], 3, a[1], 0, quaternion, matrix, 0, 0, None),
            FAILED
        );
    }
    done(rotation_from_euler(sequence_code("ZYX"), 90.0, 0.0, 0.0, 1));
    let q = scratch_n(4);
    done(rotation_apply(q[0], q[1], q[2], q[3], 1.0, 0.0, 0.0));
    close(&scratch_n(3), &[0.0, 1.0, 0.0], 1e-15);
}
