//! JS bindings of the sequence helpers.

use wasm_bindgen::prelude::*;

use super::batch::{typed, typed_in_place};
use super::error::OrThrow;
use super::values::Options;
use crate::sequence::{make_quaternions_continuous, unwrap_euler_angles};

/// A copy of a sequence of x,y,z,w quaternions made sign-continuous: each is
/// negated when it points away from the previous one (dot < 0), so no
/// neighbours jump between `q` and `−q`. Same rotations, same element type.
///
/// @example
/// continuousQuaternions(recorded); // ready for component-wise filtering or plotting
#[wasm_bindgen(js_name = continuousQuaternions, unchecked_return_type = "Float64Array | Float32Array")]
pub fn continuous_quaternions(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] quaternions: JsValue,
) -> Result<JsValue, JsValue> {
    const F: &str = "continuousQuaternions";
    typed_in_place(
        F,
        typed("quaternions", &quaternions).or_throw(F)?,
        make_quaternions_continuous,
    )
}

/// A copy of a sequence of Euler angles (3 per frame) unwrapped like
/// `numpy.unwrap`: whole turns are added or removed so that no angle jumps
/// by more than half a turn between frames. Same rotations, same element type.
///
/// @example
/// unwrapEulerAngles(new Float64Array([179, 0, 0, -179, 0, 0]), { degrees: true }); // [179, 0, 0, 181, 0, 0]
#[wasm_bindgen(js_name = unwrapEulerAngles, unchecked_return_type = "Float64Array | Float32Array")]
pub fn unwrap_euler_angles_js(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | Float32Array")] angles: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
        JsValue,
    >,
) -> Result<JsValue, JsValue> {
    const F: &str = "unwrapEulerAngles";
    let unit = Options::read(options, &["degrees"], "degrees")
        .and_then(|o| o.unit())
        .or_throw(F)?;
    typed_in_place(F, typed("angles", &angles).or_throw(F)?, |v| {
        unwrap_euler_angles(v, unit)
    })
}
