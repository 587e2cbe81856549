//! The JS `RotationSpline` class: a C² spline through keyframes.

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::error::{to_js, OrThrow};
use super::rotation::{quaternions_xyzw, read_rotations, JsRotation};
use super::values::{number, numbers};
use crate::RotationSpline;

/// A rotation spline through keyframes with continuous angular velocity and
/// acceleration (C², like scipy's `RotationSpline`; natural: zero angular
/// acceleration at both ends). Times outside the keys throw a `RangeError`.
///
/// @example
/// const spline = new RotationSpline([0, 1, 3], [r0, r1, r2]);
/// spline.at(0.5); spline.angularVelocity(0.5); // rad per time unit, world frame
#[wasm_bindgen(js_name = RotationSpline)]
pub struct JsRotationSpline {
    inner: RotationSpline,
}

#[wasm_bindgen(js_class = RotationSpline)]
impl JsRotationSpline {
    /// Keyframes: `times` (at least 2, strictly increasing) and one rotation
    /// per time, as `Rotation` objects or flat x,y,z,w numbers.
    ///
    /// @example
    /// new RotationSpline([0, 1, 2], new Float64Array([0, 0, 0, 1, 0, 0, 0.5, 0.866, 0, 0.5, 0, 0.866]));
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] times: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Rotation[] | ArrayLike<number>")] rotations: JsValue,
    ) -> Result<JsRotationSpline, JsValue> {
        const F: &str = "RotationSpline";
        let times = numbers("times", "an array of numbers", &times).or_throw(F)?;
        let rotations = read_rotations(F, "rotations", &rotations)?;
        Ok(JsRotationSpline {
            inner: RotationSpline::new(times, rotations).or_throw(F)?,
        })
    }

    /// The rotation at time `t` (within the key times).
    ///
    /// @example
    /// spline.at(0.25);
    pub fn at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "RotationSpline.at";
        let t = number("t", &t).or_throw(F)?;
        self.inner.at(t).map(Into::into).or_throw(F)
    }

    /// The rotations at many times, as x,y,z,w quaternions (4 numbers per time).
    ///
    /// @example
    /// spline.sample(new Float64Array([0, 0.5, 1])); // Float64Array of 12
    pub fn sample(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | ArrayLike<number>")] times: JsValue,
    ) -> Result<Float64Array, JsValue> {
        const F: &str = "RotationSpline.sample";
        let times =
            numbers("times", "a Float64Array or an array of numbers", &times).or_throw(F)?;
        quaternions_xyzw(self.inner.sample(&times).or_throw(F)?.into_iter()).or_throw(F)
    }

    /// The angular velocity at time `t`, world frame (`Ṙ Rᵀ = [ω]×`), in
    /// radians per time unit.
    ///
    /// @example
    /// spline.angularVelocity(0.5); // [wx, wy, wz]
    #[wasm_bindgen(js_name = angularVelocity, unchecked_return_type = "Vec3")]
    pub fn angular_velocity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "RotationSpline.angularVelocity";
        let t = number("t", &t).or_throw(F)?;
        to_js(F, &self.inner.angular_velocity(t).or_throw(F)?)
    }

    /// The angular velocities at many times (3 numbers per time), world frame.
    ///
    /// @example
    /// spline.angularVelocities(new Float64Array([0, 0.5, 1])); // Float64Array of 9
    #[wasm_bindgen(js_name = angularVelocities)]
    pub fn angular_velocities(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | ArrayLike<number>")] times: JsValue,
    ) -> Result<Float64Array, JsValue> {
        const F: &str = "RotationSpline.angularVelocities";
        let times =
            numbers("times", "a Float64Array or an array of numbers", &times).or_throw(F)?;
        let velocities = self.inner.angular_velocities(&times).or_throw(F)?;
        Ok(Float64Array::from(velocities.as_flattened()))
    }

    /// The angular acceleration at time `t`, world frame, in radians per time unit squared.
    ///
    /// @example
    /// spline.angularAcceleration(0); // [0, 0, 0]: the spline is natural
    #[wasm_bindgen(js_name = angularAcceleration, unchecked_return_type = "Vec3")]
    pub fn angular_acceleration(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "RotationSpline.angularAcceleration";
        let t = number("t", &t).or_throw(F)?;
        to_js(F, &self.inner.angular_acceleration(t).or_throw(F)?)
    }
}
