//! `WasmArray`: a typed array living in wasm memory, for batch work without
//! copies, and the `…Into` batch functions that read and write such arrays.

use std::cell::RefCell;

use js_sys::{Float32Array, Float64Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::batch::convert_options;
use super::error::OrThrow;
use super::values::{
    describe, float32_numbers, float64_numbers, number, string, whole_number, zeros,
};
use crate::batch::{self, Format};
use crate::Error;

enum Data {
    F64(Vec<f64>),
    F32(Vec<f32>),
}

/// A Float64Array or Float32Array whose numbers live in wasm memory, so the
/// `…Into` functions (`convertInto`, `composeQuaternionsInto`,
/// `rotateVectorsInto`, `slerpQuaternionsInto`) read and write it with no
/// copying. Fill `array`, call, read `array`.
///
/// `array` is a view into wasm memory: get it again after creating another
/// `WasmArray` or calling anything else of this library (wasm memory may
/// grow, which empties old views), and never use it after `free()`.
///
/// @example
/// const q = new WasmArray(4 * n), m = new WasmArray(9 * n);
/// q.array.set(myQuaternions);
/// convertInto(q, "quaternion", m, "matrix");
/// const matrices = m.array; // 9 numbers per rotation
#[wasm_bindgen(js_name = WasmArray)]
pub struct JsWasmArray {
    data: RefCell<Data>,
}

fn length_of(function: &str, length: &JsValue) -> Result<usize, JsValue> {
    Ok(whole_number("length", length, 268435456.0).or_throw(function)? as usize)
}

#[wasm_bindgen(js_class = WasmArray)]
impl JsWasmArray {
    /// `length` zeros of element type `"float64"` (the default) or `"float32"`.
    ///
    /// @example
    /// new WasmArray(4000, "float32");
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "number")] length: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "\"float64\" | \"float32\"")]
        element_type: Option<JsValue>,
    ) -> Result<JsWasmArray, JsValue> {
        const F: &str = "WasmArray";
        let n = length_of(F, &length)?;
        let single = match element_type {
            Some(v) if !v.is_undefined() => match string("type", &v).or_throw(F)?.as_str() {
                "float64" => false,
                "float32" => true,
                other => {
                    return Err(Error::UnknownOption {
                        option: "type",
                        value: other.to_owned(),
                        allowed: "\"float64\" (the default) or \"float32\"",
                    })
                    .or_throw(F)
                }
            },
            _ => false,
        };
        let data = if single {
            Data::F32(zeros(n).or_throw(F)?)
        } else {
            Data::F64(zeros(n).or_throw(F)?)
        };
        Ok(JsWasmArray {
            data: RefCell::new(data),
        })
    }

    /// A `WasmArray` holding a copy of a Float64Array or Float32Array (same element type).
    ///
    /// @example
    /// const q = WasmArray.from(new Float64Array([0, 0, 0, 1]));
    pub fn from(
        #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] values: JsValue,
    ) -> Result<JsWasmArray, JsValue> {
        const F: &str = "WasmArray.from";
        let data = if values.is_instance_of::<Float64Array>() {
            Data::F64(float64_numbers(&values).or_throw(F)?)
        } else if values.is_instance_of::<Float32Array>() {
            Data::F32(float32_numbers(&values).or_throw(F)?)
        } else {
            return Err(Error::WrongType {
                argument: "values".to_owned(),
                expected: "a Float64Array or a Float32Array",
                actual: describe(&values),
            })
            .or_throw(F);
        };
        Ok(JsWasmArray {
            data: RefCell::new(data),
        })
    }

    /// How many numbers it holds.
    ///
    /// @example
    /// new WasmArray(12).length; // 12
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> usize {
        match &*self.data.borrow() {
            Data::F64(v) => v.len(),
            Data::F32(v) => v.len(),
        }
    }

    /// `"float64"` or `"float32"`.
    ///
    /// @example
    /// new WasmArray(4, "float32").type; // "float32"
    #[wasm_bindgen(getter, js_name = type, unchecked_return_type = "\"float64\" | \"float32\"")]
    pub fn element_type(&self) -> String {
        match &*self.data.borrow() {
            Data::F64(_) => "float64".to_owned(),
            Data::F32(_) => "float32".to_owned(),
        }
    }

    /// A Float64Array or Float32Array view of the numbers in wasm memory: no
    /// copy. Get it again after any other call into the library; never use it
    /// after `free()`.
    ///
    /// @example
    /// buffer.array.set(values); // write in place
    #[wasm_bindgen(getter, unchecked_return_type = "Float64Array | Float32Array")]
    pub fn array(&self) -> JsValue {
        match &*self.data.borrow() {
            // SAFETY: the view aliases this object's vector, which never
            // reallocates; the documented contract is that a view is not used
            // after free() or after wasm memory grows (which detaches it).
            Data::F64(v) => unsafe { Float64Array::view(v) }.into(),
            Data::F32(v) => unsafe { Float32Array::view(v) }.into(),
        }
    }
}

/// Runs a kernel over `inputs` into `output`, which must be a different
/// `WasmArray` of the same element type.
fn with_arrays(
    function: &str,
    inputs: &[(&str, &JsWasmArray)],
    output: &JsWasmArray,
    f64_kernel: impl FnOnce(&[&[f64]], &mut [f64]) -> Result<(), Error>,
    f32_kernel: impl FnOnce(&[&[f32]], &mut [f32]) -> Result<(), Error>,
) -> Result<(), JsValue> {
    for (name, input) in inputs {
        if std::ptr::eq(*input, output) {
            return Err(Error::WrongType {
                argument: "output".to_owned(),
                expected: "a different WasmArray from the inputs",
                actual: format!("the same WasmArray as {name}"),
            })
            .or_throw(function);
        }
    }
    let borrowed: Vec<_> = inputs.iter().map(|(_, a)| a.data.borrow()).collect();
    let mut out = output.data.borrow_mut();
    let mismatch = || {
        Err(Error::WrongType {
            argument: "output".to_owned(),
            expected: "a WasmArray of the same element type as the inputs",
            actual: "a different element type".to_owned(),
        })
        .or_throw(function)
    };
    match &mut *out {
        Data::F64(o) => {
            let mut slices = Vec::with_capacity(borrowed.len());
            for b in &borrowed {
                match &**b {
                    Data::F64(v) => slices.push(v.as_slice()),
                    Data::F32(_) => return mismatch(),
                }
            }
            f64_kernel(&slices, o).or_throw(function)
        }
        Data::F32(o) => {
            let mut slices = Vec::with_capacity(borrowed.len());
            for b in &borrowed {
                match &**b {
                    Data::F32(v) => slices.push(v.as_slice()),
                    Data::F64(_) => return mismatch(),
                }
            }
            f32_kernel(&slices, o).or_throw(function)
        }
    }
}

/// Like `convert`, reading `input` and writing `output` in wasm memory (no
/// copies, no allocation). `output` must hold exactly N × the `to` format's
/// numbers and have the input's element type.
///
/// @example
/// convertInto(quaternions, "quaternion", matrices, "matrix-column-major");
#[wasm_bindgen(js_name = convertInto)]
pub fn convert_into(
    input: &JsWasmArray,
    #[wasm_bindgen(unchecked_param_type = "string")] from: JsValue,
    output: &JsWasmArray,
    #[wasm_bindgen(unchecked_param_type = "string")] to: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "{ degrees?: boolean; orthonormalize?: boolean; tolerance?: number }"
    )]
    options: Option<JsValue>,
) -> Result<(), JsValue> {
    const F: &str = "convertInto";
    let from = Format::parse(&string("from", &from).or_throw(F)?).or_throw(F)?;
    let to = Format::parse(&string("to", &to).or_throw(F)?).or_throw(F)?;
    let options = convert_options(F, options)?;
    with_arrays(
        F,
        &[("input", input)],
        output,
        |i, o| batch::convert_into(i[0], from, to, &options, o),
        |i, o| batch::convert_into(i[0], from, to, &options, o),
    )
}

/// Like `composeQuaternions`, into `output` (4 numbers per product).
///
/// @example
/// composeQuaternionsInto(a, b, product);
#[wasm_bindgen(js_name = composeQuaternionsInto)]
pub fn compose_quaternions_into(
    a: &JsWasmArray,
    b: &JsWasmArray,
    output: &JsWasmArray,
) -> Result<(), JsValue> {
    with_arrays(
        "composeQuaternionsInto",
        &[("a", a), ("b", b)],
        output,
        |i, o| batch::compose_quaternions_into(i[0], i[1], o),
        |i, o| batch::compose_quaternions_into(i[0], i[1], o),
    )
}

/// Like `rotateVectors`, into `output` (3 numbers per vector).
///
/// @example
/// rotateVectorsInto(quaternions, vectors, rotated);
#[wasm_bindgen(js_name = rotateVectorsInto)]
pub fn rotate_vectors_into(
    quaternions: &JsWasmArray,
    vectors: &JsWasmArray,
    output: &JsWasmArray,
) -> Result<(), JsValue> {
    with_arrays(
        "rotateVectorsInto",
        &[("quaternions", quaternions), ("vectors", vectors)],
        output,
        |i, o| batch::rotate_vectors_into(i[0], i[1], o),
        |i, o| batch::rotate_vectors_into(i[0], i[1], o),
    )
}

/// Like `slerpQuaternions`, into `output` (4 numbers per element).
///
/// @example
/// slerpQuaternionsInto(from, to, 0.5, halfway);
#[wasm_bindgen(js_name = slerpQuaternionsInto)]
pub fn slerp_quaternions_into(
    a: &JsWasmArray,
    b: &JsWasmArray,
    #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    output: &JsWasmArray,
) -> Result<(), JsValue> {
    const F: &str = "slerpQuaternionsInto";
    let t = number("t", &t).or_throw(F)?;
    with_arrays(
        F,
        &[("a", a), ("b", b)],
        output,
        |i, o| batch::slerp_quaternions_into(i[0], i[1], t, o),
        |i, o| batch::slerp_quaternions_into(i[0], i[1], t, o),
    )
}
