//! Batch conversion and operations over typed arrays.

use js_sys::{Float32Array, Float64Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::error::OrThrow;
use super::values::{describe, float32_numbers, float64_numbers, number, string, Options};
use crate::batch::{self, ConvertOptions, Format};
use crate::{Error, MatrixOptions, DEFAULT_MATRIX_TOLERANCE};

/// A typed array argument, copied into Rust.
pub(crate) enum Numbers {
    F64(Vec<f64>),
    F32(Vec<f32>),
}

const TYPED_EXPECTED: &str = "a Float64Array or a Float32Array";

pub(crate) fn typed(argument: &str, value: &JsValue) -> Result<Numbers, Error> {
    if value.is_instance_of::<Float64Array>() {
        Ok(Numbers::F64(float64_numbers(value)?))
    } else if value.is_instance_of::<Float32Array>() {
        Ok(Numbers::F32(float32_numbers(value)?))
    } else {
        Err(Error::WrongType {
            argument: argument.to_owned(),
            expected: TYPED_EXPECTED,
            actual: describe(value),
        })
    }
}

/// Runs an in-place `f64` kernel on a typed array's numbers (f32 widened and
/// rounded back) and returns a new typed array of the input's element type.
pub(crate) fn typed_in_place(
    function: &str,
    input: Numbers,
    kernel: impl FnOnce(&mut [f64]) -> Result<(), Error>,
) -> Result<JsValue, JsValue> {
    Ok(match input {
        Numbers::F64(mut v) => {
            kernel(&mut v).or_throw(function)?;
            Float64Array::from(&v[..]).into()
        }
        Numbers::F32(v) => {
            let mut wide: Vec<f64> = v.iter().map(|x| f64::from(*x)).collect();
            kernel(&mut wide).or_throw(function)?;
            let narrow: Vec<f32> = wide.iter().map(|x| *x as f32).collect();
            Float32Array::from(&narrow[..]).into()
        }
    })
}

/// Runs a kernel on either element type and returns a typed array of that type.
fn typed_kernel(
    function: &str,
    input: Numbers,
    f64_kernel: impl FnOnce(&[f64]) -> Result<Vec<f64>, Error>,
    f32_kernel: impl FnOnce(&[f32]) -> Result<Vec<f32>, Error>,
) -> Result<JsValue, JsValue> {
    Ok(match input {
        Numbers::F64(v) => Float64Array::from(&f64_kernel(&v).or_throw(function)?[..]).into(),
        Numbers::F32(v) => Float32Array::from(&f32_kernel(&v).or_throw(function)?[..]).into(),
    })
}

/// Runs a two-array kernel on matching element types and returns a typed array of that type.
fn pairwise(
    function: &str,
    (first, a): (&str, &JsValue),
    (second, b): (&str, &JsValue),
    f64_kernel: impl FnOnce(&[f64], &[f64]) -> Result<Vec<f64>, Error>,
    f32_kernel: impl FnOnce(&[f32], &[f32]) -> Result<Vec<f32>, Error>,
) -> Result<JsValue, JsValue> {
    match (
        typed(first, a).or_throw(function)?,
        typed(second, b).or_throw(function)?,
    ) {
        (Numbers::F64(a), Numbers::F64(b)) => {
            Ok(Float64Array::from(&f64_kernel(&a, &b).or_throw(function)?[..]).into())
        }
        (Numbers::F32(a), Numbers::F32(b)) => {
            Ok(Float32Array::from(&f32_kernel(&a, &b).or_throw(function)?[..]).into())
        }
        _ => Err(Error::WrongType {
            argument: second.to_owned(),
            expected: "the same typed array type as the first argument",
            actual: format!("a different type from {first}"),
        })
        .or_throw(function),
    }
}

/// Converts N rotations between flat formats in one call. Formats:
/// `"quaternion"` (x,y,z,w), `"quaternion-wxyz"`, `"matrix"` (row-major 9),
/// `"matrix-column-major"`, `"rotation-vector"` (3), `"axis-angle"`
/// (x,y,z,angle), `"euler-<SEQ>"` for any of the 24 sequences. The output has
/// the input's element type. Options: `degrees` (angles in and out),
/// `orthonormalize` and `tolerance` (matrix input, as in `fromMatrix`).
///
/// @example
/// convert(new Float64Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true }); // Float64Array [0, 0, 0.7071…, 0.7071…]
#[wasm_bindgen(unchecked_return_type = "Float64Array | Float32Array")]
pub fn convert(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] input: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] from: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] to: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "{ degrees?: boolean; orthonormalize?: boolean; tolerance?: number }"
    )]
    options: Option<JsValue>,
) -> Result<JsValue, JsValue> {
    const F: &str = "convert";
    let from = Format::parse(&string("from", &from).or_throw(F)?).or_throw(F)?;
    let to = Format::parse(&string("to", &to).or_throw(F)?).or_throw(F)?;
    let options = convert_options(F, options)?;
    typed_kernel(
        F,
        typed("input", &input).or_throw(F)?,
        |v| batch::convert(v, from, to, &options),
        |v| batch::convert(v, from, to, &options),
    )
}

/// Element-wise products `a[i] · b[i]` of x,y,z,w quaternions (4 numbers each);
/// either side may hold one quaternion used for all. Canonical output, the
/// input's element type.
///
/// @example
/// composeQuaternions(a, b); // Float64Array, 4 numbers per product
#[wasm_bindgen(js_name = composeQuaternions, unchecked_return_type = "Float64Array | Float32Array")]
pub fn compose_quaternions(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] b: JsValue,
) -> Result<JsValue, JsValue> {
    pairwise(
        "composeQuaternions",
        ("a", &a),
        ("b", &b),
        batch::compose_quaternions,
        batch::compose_quaternions,
    )
}

/// Rotates vectors (x,y,z; 3 per vector) by x,y,z,w quaternions, element by
/// element; either side may hold one element used for all.
///
/// @example
/// rotateVectors(quaternions, new Float64Array([1, 0, 0])); // every quaternion applied to x̂
#[wasm_bindgen(js_name = rotateVectors, unchecked_return_type = "Float64Array | Float32Array")]
pub fn rotate_vectors(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] quaternions: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] vectors: JsValue,
) -> Result<JsValue, JsValue> {
    pairwise(
        "rotateVectors",
        ("quaternions", &quaternions),
        ("vectors", &vectors),
        batch::rotate_vectors,
        batch::rotate_vectors,
    )
}

/// Slerps `a[i]` towards `b[i]` (x,y,z,w quaternions) by `t` along the shortest
/// path; either side may hold one quaternion used for all.
///
/// @example
/// slerpQuaternions(from, to, 0.5); // halfway, 4 numbers per element
#[wasm_bindgen(js_name = slerpQuaternions, unchecked_return_type = "Float64Array | Float32Array")]
pub fn slerp_quaternions(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] b: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
) -> Result<JsValue, JsValue> {
    const F: &str = "slerpQuaternions";
    let t = number("t", &t).or_throw(F)?;
    pairwise(
        F,
        ("a", &a),
        ("b", &b),
        |a, b| batch::slerp_quaternions(a, b, t),
        |a, b| batch::slerp_quaternions(a, b, t),
    )
}

/// The options of `convert` and `convertInto`.
pub(crate) fn convert_options(
    function: &str,
    options: Option<JsValue>,
) -> Result<ConvertOptions, JsValue> {
    let options = Options::read(
        options,
        &["degrees", "orthonormalize", "tolerance"],
        "degrees, orthonormalize, tolerance",
    )
    .or_throw(function)?;
    Ok(ConvertOptions {
        unit: options.unit().or_throw(function)?,
        matrix: MatrixOptions {
            orthonormalize: options
                .boolean("orthonormalize")
                .or_throw(function)?
                .unwrap_or(false),
            tolerance: options
                .number("tolerance")
                .or_throw(function)?
                .unwrap_or(DEFAULT_MATRIX_TOLERANCE),
        },
    })
}
