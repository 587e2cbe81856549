//! wasm-bindgen tests (headless Node) of `WasmArray` and the `…Into` functions.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::js::{
    compose_quaternions_into, convert, convert_into, rotate_vectors_into, slerp_quaternions_into,
    JsWasmArray as WasmArray,
};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn views_are_zero_copy_and_kernels_fill_them() {
    let input = WasmArray::from(js(
        "new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 0, 1])",
    ))
    .unwrap();
    assert_eq!(input.length(), 8);
    assert_eq!(input.element_type(), "float64");
    let output = WasmArray::new(js("18"), None).unwrap();
    convert_into(&input, js("'quaternion'"), &output, js("'matrix'"), None).unwrap();
    let expected = convert(
        js("new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 0, 1])"),
        js("'quaternion'"),
        js("'matrix'"),
        None,
    )
    .unwrap();
    close(&numbers(&output.array()), &numbers(&expected), 0.0);
    // Writing through the view writes the wasm memory the kernels read.
    let view = input.array();
    js_sys::Reflect::set(
        &view,
        &JsValue::from_f64(3.0),
        &JsValue::from_f64(-Math_SQRT1_2()),
    )
    .unwrap();
    convert_into(&input, js("'quaternion'"), &output, js("'matrix'"), None).unwrap();
    assert!(
        (numbers(&output.array())[1] - 1.0).abs() < 1e-15,
        "a -90° turn about z now"
    );
    let product = WasmArray::new(js("8"), None).unwrap();
    compose_quaternions_into(&input, &input, &product).unwrap();
    let halfway = WasmArray::new(js("8"), None).unwrap();
    slerp_quaternions_into(&input, &product, js("0.5"), &halfway).unwrap();
    let vectors = WasmArray::from(js("new Float64Array([1, 0, 0, 0, 1, 0])")).unwrap();
    let rotated = WasmArray::new(js("6"), None).unwrap();
    rotate_vectors_into(&input, &vectors, &rotated).unwrap();
    assert_eq!(numbers(&rotated.array()).len(), 6);
    let single = WasmArray::new(js("4"), opt("'float32'")).unwrap();
    assert_eq!(single.element_type(), "float32");
    assert!(single.array().is_instance_of::<js_sys::Float32Array>());
}

#[allow(non_snake_case)]
fn Math_SQRT1_2() -> f64 {
    std::f64::consts::FRAC_1_SQRT_2
}

#[wasm_bindgen_test]
fn bad_arrays_are_refused() {
    let a = WasmArray::new(js("4"), None).unwrap();
    let b = WasmArray::new(js("4"), opt("'float32'")).unwrap();
    type_error(
        compose_quaternions_into(&a, &a, &a),
        "composeQuaternionsInto: output must be a different WasmArray from the inputs, got the same WasmArray as a",
    );
    type_error(
        convert_into(&a, js("'quaternion'"), &b, js("'quaternion-wxyz'"), None),
        "convertInto: output must be a WasmArray of the same element type as the inputs, got a different element type",
    );
    type_error(
        convert_into(
            &a,
            js("'quaternion'"),
            &WasmArray::new(js("5"), None).unwrap(),
            js("'matrix'"),
            None,
        ),
        "convertInto: output needs 9 numbers, got 5",
    );
    range_error(
        WasmArray::new(js("-1"), None),
        "WasmArray: length = -1 is outside [0, 268435456]; give a value in that range",
    );
    range_error(
        WasmArray::new(js("1.5"), None),
        "WasmArray: length is 1.5; give a whole number",
    );
    type_error(
        WasmArray::new(js("4"), opt("'int32'")),
        "WasmArray: type \"int32\" is not known; use \"float64\" (the default) or \"float32\"",
    );
    type_error(
        WasmArray::from(js("[1, 2]")),
        "WasmArray.from: values must be a Float64Array or a Float32Array, got an array of 2",
    );
    range_error(
        convert_into(&a, js("'quaternion'"), &WasmArray::new(js("9"), None).unwrap(), js("'matrix'"), None),
        "convertInto: element 0: quaternion has zero length; give a non-zero quaternion (it is normalised)",
    );
}
