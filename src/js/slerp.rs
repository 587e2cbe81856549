//! The JS `Slerp` class: keyframe interpolation.

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::error::OrThrow;
use super::rotation::{quaternions_xyzw, read_rotations, JsRotation};
use super::values::{number, numbers};
use crate::KeyframeSlerp;

/// Piecewise slerp through keyframes at strictly increasing times, like
/// scipy's `Slerp`. Times outside the keys throw a `RangeError` (as scipy raises).
///
/// @example
/// const s = new Slerp([0, 1], [0, 0, 0, 1,  0, 0, 1, 0]); // x,y,z,w per key
/// s.at(0.5).toAxisAngle({ degrees: true }).angle; // 90
#[wasm_bindgen(js_name = Slerp)]
pub struct JsSlerp {
    inner: KeyframeSlerp,
}

#[wasm_bindgen(js_class = Slerp)]
impl JsSlerp {
    /// Keyframes: `times` (at least 2, strictly increasing) and one x,y,z,w
    /// quaternion per time, flat (4 numbers per key), or an array of `Rotation`s.
    ///
    /// @example
    /// new Slerp([0, 2], [0, 0, 0, 1, 1, 0, 0, 0]);
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] times: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number> | Rotation[]")]
        quaternions: JsValue,
    ) -> Result<JsSlerp, JsValue> {
        const F: &str = "Slerp";
        let times = numbers("times", "an array of numbers", &times).or_throw(F)?;
        let rotations = read_rotations(F, "quaternions", &quaternions)?;
        Ok(JsSlerp {
            inner: KeyframeSlerp::new(times, rotations).or_throw(F)?,
        })
    }

    /// The rotation at time `t` (within the key times).
    ///
    /// @example
    /// slerp.at(0.25);
    pub fn at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "Slerp.at";
        let t = number("t", &t).or_throw(F)?;
        self.inner.at(t).map(Into::into).or_throw(F)
    }

    /// The rotations at many times, as x,y,z,w quaternions (4 numbers per time).
    ///
    /// @example
    /// slerp.sample(new Float64Array([0, 0.5, 1])); // Float64Array of 12
    pub fn sample(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | ArrayLike<number>")] times: JsValue,
    ) -> Result<Float64Array, JsValue> {
        const F: &str = "Slerp.sample";
        let times =
            numbers("times", "a Float64Array or an array of numbers", &times).or_throw(F)?;
        quaternions_xyzw(self.inner.sample(&times).or_throw(F)?.into_iter()).or_throw(F)
    }
}
