//! wasm-bindgen tests (headless Node): every class of bad input from JS gets
//! a TypeError or RangeError naming the function and the argument, and the
//! module keeps working afterwards.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::js::{
    compose_quaternions, convert, rotate_vectors, slerp_quaternions, JsRotation as Rotation,
};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn wrong_types_are_type_errors() {
    let q = "quaternion must be an object {w, x, y, z} or an array of 4 numbers, got";
    type_error(
        Rotation::from_quaternion(js("'1,0,0,0'"), None),
        &format!("fromQuaternion: {q} a string"),
    );
    type_error(
        Rotation::from_quaternion(js("null"), None),
        &format!("fromQuaternion: {q} null"),
    );
    type_error(
        Rotation::from_quaternion(JsValue::UNDEFINED, None),
        &format!("fromQuaternion: {q} undefined"),
    );
    type_error(
        Rotation::from_quaternion(js("42"), None),
        &format!("fromQuaternion: {q} the number 42"),
    );
    type_error(
        Rotation::from_quaternion(js("{ w: 1, x: 0, y: 0 }"), None),
        "fromQuaternion: quaternion.z must be a number, got undefined",
    );
    type_error(
        Rotation::from_quaternion(js("{ w: '1', x: 0, y: 0, z: 0 }"), None),
        "fromQuaternion: quaternion.w must be a number, got a string",
    );
    type_error(
        Rotation::from_quaternion(js("[1, 0, null, 0]"), None),
        "fromQuaternion: quaternion[2] must be a number, got null",
    );
    type_error(
        Rotation::from_axis_angle(js("[0, 0, 1]"), js("'90'"), None),
        "fromAxisAngle: angle must be a number, got a string",
    );
    type_error(
        Rotation::from_axis_angle(js("{ x: 0, y: 0, z: 1 }"), js("1"), None),
        "fromAxisAngle: axis must be an array of 3 numbers, got an object",
    );
    type_error(
        Rotation::from_euler(js("42"), js("[0, 0, 0]"), None),
        "fromEuler: sequence must be a string, got the number 42",
    );
    type_error(
        Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0n]"), None),
        "fromEuler: angles[2] must be a number, got a bigint",
    );
    type_error(
        Rotation::identity().apply(js("[1, 0, '0']")),
        "apply: vector[2] must be a number, got a string",
    );
    type_error(
        Rotation::identity().slerp(&Rotation::identity(), js("null")),
        "slerp: t must be a number, got null",
    );
    type_error(
        Rotation::identity().equals(&Rotation::identity(), opt("'tiny'")),
        "equals: tolerance must be a number, got a string",
    );
}

#[wasm_bindgen_test]
fn wrong_shapes_and_lengths_are_type_errors() {
    type_error(
        Rotation::from_quaternion(js("[1, 0, 0]"), None),
        "fromQuaternion: quaternion needs 4 numbers, got 3",
    );
    type_error(
        Rotation::from_rotation_vector(js("[1, 0, 0, 0]"), None),
        "fromRotationVector: vector needs 3 numbers, got 4",
    );
    type_error(
        Rotation::from_matrix(js("[[1, 0, 0], [0, 1, 0]]"), None),
        "fromMatrix: matrix needs 3 numbers, got 2",
    );
    type_error(
        Rotation::from_matrix(js("[[1, 0, 0], [0, 1], [0, 0, 1]]"), None),
        "fromMatrix: matrix[1] must be a row of 3 numbers, got an array of 2",
    );
    type_error(
        Rotation::from_matrix(js("[[1, 0, 0], 'row', [0, 0, 1]]"), None),
        "fromMatrix: matrix[1] must be an array of 3 numbers, got a string",
    );
    type_error(
        Rotation::from_matrix(js("[1, 0, 0, 0, 1, 0, 0, 0]"), None),
        "fromMatrix: matrix needs 9 numbers, got 8",
    );
    type_error(
        convert(js("new Float64Array(10)"), js("'quaternion'"), js("'matrix'"), None),
        "convert: input has 10 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)",
    );
    type_error(
        compose_quaternions(js("new Float64Array(8)"), js("new Float64Array(12)")),
        "composeQuaternions: a has 2 elements but b has 3; give the same number, or exactly one to use for all",
    );
    type_error_starting(
        rotate_vectors(
            js("new Float64Array([0, 0, 0, 1])"),
            js("new Float64Array(4)"),
        ),
        "rotateVectors: vectors has 4 numbers",
    );
}

#[wasm_bindgen_test]
fn bad_numbers_are_range_errors() {
    range_error(
        Rotation::from_quaternion(js("[NaN, 0, 0, 1]"), None),
        "fromQuaternion: quaternion.x is NaN; every number must be finite",
    );
    range_error(
        Rotation::from_quaternion(js("[0, 0, 0, 0]"), None),
        "fromQuaternion: quaternion has zero length; give a non-zero quaternion (it is normalised)",
    );
    range_error(
        Rotation::from_axis_angle(js("[0, 0, 0]"), js("1"), None),
        "fromAxisAngle: axis has zero length; give a non-zero axis (it is normalised)",
    );
    range_error(
        Rotation::from_axis_angle(js("[0, 0, 1]"), js("Infinity"), None),
        "fromAxisAngle: angle is Infinity; every number must be finite",
    );
    range_error(
        Rotation::from_axis_angle(js("[0, 0, 1]"), js("-Infinity"), opt("{ degrees: true }")),
        "fromAxisAngle: angle is -Infinity; every number must be finite",
    );
    range_error(
        Rotation::from_euler(js("'zyz'"), js("[0, NaN, 0]"), None),
        "fromEuler: angles[1] is NaN; every number must be finite",
    );
    range_error(Rotation::from_rotation_vector(js("[1.7e308, 1.7e308, 0]"), None), "fromRotationVector: rotation vector length overflows a 64-bit float (above 1.8e308); give smaller numbers");
    range_error(
        Rotation::identity().apply(js("[NaN, 0, 0]")),
        "apply: vector[0] is NaN; every number must be finite",
    );
    range_error(
        Rotation::identity().slerp(&Rotation::identity(), js("NaN")),
        "slerp: t is NaN; every number must be finite",
    );
    range_error(
        Rotation::identity().equals(&Rotation::identity(), opt("-1")),
        "equals: tolerance is -1; give a finite number >= 0",
    );
    range_error(
        convert(js("new Float32Array([0, 0, 0, 1, 0, 0, 0, 0])"), js("'quaternion'"), js("'matrix'"), None),
        "convert: element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
    );
    range_error(
        slerp_quaternions(
            js("new Float64Array([0, 0, 0, 1])"),
            js("new Float64Array([0, 0, 0, 1])"),
            js("Infinity"),
        ),
        "slerpQuaternions: t is Infinity; every number must be finite",
    );
}

#[wasm_bindgen_test]
fn matrices_that_are_not_rotations() {
    range_error(
        Rotation::from_matrix(js("[[1, 0, 0], [0, 1, 0], [0, 0, -1]]"), None),
        "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
    );
    range_error(
        Rotation::from_matrix(js("[[1, 0.031, 0], [0, 1, 0], [0, 0, 1]]"), None),
        "fromMatrix: not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
    );
    range_error(
        Rotation::from_matrix(
            js("[[1, 0, 0], [0, 1, 0], [0, 0, -1]]"),
            opt("{ orthonormalize: true }"),
        ),
        "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
    );
    range_error(
        Rotation::from_matrix(
            js("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"),
            opt("{ tolerance: -1 }"),
        ),
        "fromMatrix: tolerance is -1; give a finite number >= 0",
    );
}

#[wasm_bindgen_test]
fn unknown_names_and_options_are_type_errors() {
    type_error(
        Rotation::from_euler(js("'ZYY'"), js("[0, 0, 0]"), None),
        "fromEuler: unknown sequence \"ZYY\" (an axis repeats in a row); use three axes like \"ZYX\" (intrinsic) or \"zyx\" (extrinsic), no axis twice in a row",
    );
    type_error_starting(
        Rotation::identity().to_euler(js("'XYZW'"), None),
        "toEuler: unknown sequence \"XYZW\" (it needs exactly three letters)",
    );
    type_error_starting(
        convert(
            js("new Float64Array(4)"),
            js("'quat'"),
            js("'matrix'"),
            None,
        ),
        "convert: unknown format \"quat\"; use \"quaternion\"",
    );
    type_error_starting(
        convert(
            js("new Float64Array(4)"),
            js("'quaternion'"),
            js("'euler-ZZY'"),
            None,
        ),
        "convert: unknown sequence \"ZZY\"",
    );
    type_error(
        Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0]"), opt("{ degree: true }")),
        "fromEuler: unknown option \"degree\"; the options here are degrees",
    );
    type_error(
        Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0]"), opt("{ degrees: 'yes' }")),
        "fromEuler: options.degrees must be true or false, got a string",
    );
    type_error(
        Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0]"), opt("'degrees'")),
        "fromEuler: options must be an object such as { degrees: true }, got a string",
    );
    type_error(
        Rotation::from_quaternion(js("[0, 0, 0, 1]"), opt("{ order: 'zyxw' }")),
        "fromQuaternion: order \"zyxw\" is not known; use \"xyzw\" (the default) or \"wxyz\"",
    );
    type_error(
        Rotation::from_quaternion(js("{ w: 1, x: 0, y: 0, z: 0 }"), opt("{ order: 'wxyz' }")),
        "fromQuaternion: option \"order\" does not apply here: an object {w, x, y, z} names its components; order is for arrays",
    );
    type_error(
        Rotation::from_matrix(js("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"), opt("{ layout: 'column-major' }")),
        "fromMatrix: option \"layout\" does not apply here: a nested matrix is always three rows; layout is for 9 flat numbers",
    );
    type_error(Rotation::from_matrix(js("[1, 0, 0, 0, 1, 0, 0, 0, 1]"), opt("{ layout: 'columns' }")), "fromMatrix: layout \"columns\" is not known; use \"row-major\" (the default) or \"column-major\"");
    type_error(
        Rotation::identity().to_quaternion_array(opt("'abcd'")),
        "toQuaternionArray: order \"abcd\" is not known; use \"xyzw\" (the default) or \"wxyz\"",
    );
    // null and undefined options mean no options.
    assert!(Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0]"), opt("null")).is_ok());
    assert!(Rotation::from_euler(js("'ZYX'"), js("[0, 0, 0]"), Some(JsValue::UNDEFINED)).is_ok());
}

#[wasm_bindgen_test]
fn typed_arrays_of_other_types_are_type_errors() {
    type_error(
        convert(
            js("new Int32Array(4)"),
            js("'quaternion'"),
            js("'matrix'"),
            None,
        ),
        "convert: input must be a Float64Array or a Float32Array, got an Int32Array",
    );
    type_error(
        convert(js("[0, 0, 0, 1]"), js("'quaternion'"), js("'matrix'"), None),
        "convert: input must be a Float64Array or a Float32Array, got an array of 4",
    );
    type_error(
        compose_quaternions(js("new Float64Array(4)"), js("new Float32Array(4)")),
        "composeQuaternions: b must be the same typed array type as the first argument, got a different type from a",
    );
    type_error(
        convert(
            js("new DataView(new ArrayBuffer(32))"),
            js("'quaternion'"),
            js("'matrix'"),
            None,
        ),
        "convert: input must be a Float64Array or a Float32Array, got a DataView",
    );
    // Integer typed arrays are fine where any numbers are: ArrayLike<number>.
    assert!(Rotation::from_quaternion(js("new Int8Array([0, 0, 0, 1])"), None).is_ok());
    type_error(Rotation::from_quaternion(js("new BigInt64Array(4)"), None), "fromQuaternion: quaternion must be an object {w, x, y, z} or an array of 4 numbers, got a BigInt64Array");
}

#[wasm_bindgen_test]
fn a_detached_buffer_reads_as_empty() {
    let buffer = js("(() => { const b = new ArrayBuffer(32); const a = new Float64Array(b); structuredClone(b, { transfer: [b] }); return a; })()");
    let out = convert(buffer, js("'quaternion'"), js("'matrix'"), None).unwrap();
    assert_eq!(numbers(&out).len(), 0);
}

#[wasm_bindgen_test]
fn the_module_keeps_working_after_errors() {
    for _ in 0..1000 {
        let _ = Rotation::from_quaternion(js("[NaN, 0, 0, 0]"), None);
        let _ = convert(
            js("new Float64Array(3)"),
            js("'quaternion'"),
            js("'matrix'"),
            None,
        );
    }
    let r = Rotation::from_euler(js("'ZYX'"), js("[90, 0, 0]"), opt("{ degrees: true }")).unwrap();
    close(
        &numbers(&r.apply(js("[1, 0, 0]")).unwrap()),
        &[0.0, 1.0, 0.0],
        1e-15,
    );
}

#[wasm_bindgen_test]
fn errors_carry_a_code_and_the_element_index() {
    let e = Rotation::from_matrix(js("[[1, 0.031, 0], [0, 1, 0], [0, 0, 1]]"), None)
        .err()
        .unwrap();
    assert_eq!(
        get(&e, "code").as_string().as_deref(),
        Some("not-orthogonal")
    );
    assert!(get(&e, "index").is_undefined());
    let e = Rotation::from_matrix(js("[[1, 0, 0], [0, 1, 0], [0, 0, -1]]"), None)
        .err()
        .unwrap();
    assert_eq!(
        get(&e, "code").as_string().as_deref(),
        Some("not-a-rotation")
    );
    let e = convert(
        js("new Float64Array([0, 0, 0, 1, 0, 0, 0, 0])"),
        js("'quaternion'"),
        js("'matrix'"),
        None,
    )
    .err()
    .unwrap();
    assert_eq!(get(&e, "code").as_string().as_deref(), Some("zero-length"));
    assert_eq!(get(&e, "index").as_f64(), Some(1.0));
    let e = Rotation::from_euler(js("'ZYY'"), js("[0, 0, 0]"), None)
        .err()
        .unwrap();
    assert_eq!(
        get(&e, "code").as_string().as_deref(),
        Some("unknown-sequence")
    );
}
