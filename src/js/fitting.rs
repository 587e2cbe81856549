//! JS bindings of the mean, random rotations, shortest arcs and vector alignment.

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::error::OrThrow;
use super::rotation::{quaternions_xyzw, read_rotations, JsRotation};
use super::values::{
    element, fixed_numbers, is_array_of_objects, length_of, numbers, whole_number,
};
use crate::{Error, RandomRotations, Rotation};

/// Reads vectors given as an array of `[x, y, z]` or as flat numbers (3 per vector).
fn read_vectors(
    function: &str,
    argument: &'static str,
    value: &JsValue,
) -> Result<Vec<[f64; 3]>, JsValue> {
    if is_array_of_objects(argument, value).or_throw(function)? {
        let length = length_of(argument, value).or_throw(function)?;
        return (0..length)
            .map(|i| {
                let v = element(argument, value, i)?;
                fixed_numbers::<3>(
                    argument,
                    "an array of [x, y, z] or of numbers (3 per vector)",
                    &v,
                )
            })
            .collect::<Result<Vec<_>, Error>>()
            .or_throw(function);
    }
    let flat = numbers(
        argument,
        "an array of [x, y, z] or of numbers (3 per vector)",
        value,
    )
    .or_throw(function)?;
    let count =
        crate::batch::element_count(argument, flat.len(), 3, || "a vector (x,y,z)".to_owned())
            .or_throw(function)?;
    Ok((0..count)
        .map(|i| [flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]])
        .collect())
}

fn read_weights(function: &str, weights: Option<JsValue>) -> Result<Option<Vec<f64>>, JsValue> {
    match weights {
        Some(w) if !w.is_undefined() && !w.is_null() => Ok(Some(
            numbers("weights", "an array of numbers", &w).or_throw(function)?,
        )),
        _ => Ok(None),
    }
}

/// A seed from JS: a whole number in [0, 2⁵³), or `Math.random()` when absent.
fn read_seed(function: &str, seed: Option<JsValue>) -> Result<u64, JsValue> {
    match seed {
        Some(s) if !s.is_undefined() => {
            let value = whole_number("seed", &s, 9007199254740991.0).or_throw(function)?;
            Ok(value as u64)
        }
        _ => Ok((js_sys::Math::random() * 9007199254740992.0) as u64),
    }
}

#[wasm_bindgen(js_class = Rotation)]
impl JsRotation {
    /// The weighted mean rotation (Markley's method: the unit quaternion
    /// maximising `Σ wᵢ (q·qᵢ)²`); signs of the quaternions do not matter.
    /// `rotations`: an array of `Rotation`s or flat x,y,z,w numbers; `weights`
    /// (default all 1) finite, ≥ 0, not all zero.
    ///
    /// @example
    /// Rotation.mean([a, b, c]);
    /// Rotation.mean(new Float64Array([0, 0, 0, 1, 0, 0, 0.1, 0.995]), [2, 1]);
    pub fn mean(
        #[wasm_bindgen(unchecked_param_type = "Rotation[] | ArrayLike<number>")] rotations: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] weights: Option<
            JsValue,
        >,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "mean";
        let rotations = read_rotations(F, "rotations", &rotations)?;
        let weights = read_weights(F, weights)?;
        Rotation::mean(&rotations, weights.as_deref())
            .map(Into::into)
            .or_throw(F)
    }

    /// A rotation uniformly distributed over SO(3). With a `seed` (a whole
    /// number in [0, 2⁵³)) the result is the same on every platform;
    /// without one the seed comes from `Math.random()`.
    ///
    /// @example
    /// Rotation.random(42); // always the same rotation
    pub fn random(
        #[wasm_bindgen(unchecked_optional_param_type = "number")] seed: Option<JsValue>,
    ) -> Result<JsRotation, JsValue> {
        Ok(Rotation::random(read_seed("random", seed)?).into())
    }

    /// The shortest-arc rotation turning the direction of `from` onto the
    /// direction of `to`. Exact even for nearly opposite vectors; for exactly
    /// opposite ones it turns 180° about `from × eₖ` (`eₖ` the coordinate axis
    /// least aligned with `from`).
    ///
    /// @example
    /// Rotation.between([1, 0, 0], [0, 1, 0]).apply([1, 0, 0]); // [0, 1, 0]
    pub fn between(
        #[wasm_bindgen(unchecked_param_type = "Vec3")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Vec3")] to: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "between";
        let from = fixed_numbers::<3>("from", "an array of 3 numbers", &from).or_throw(F)?;
        let to = fixed_numbers::<3>("to", "an array of 3 numbers", &to).or_throw(F)?;
        Rotation::between(from, to).map(Into::into).or_throw(F)
    }
}

/// The rotation `R` that best maps vectors `a[i]` onto `b[i]`:
/// `min Σ wᵢ |bᵢ − R aᵢ|²` (Wahba / Kabsch, Davenport's q-method; always a
/// proper rotation), and its weighted RMS residual. Vectors as `[x, y, z]`
/// arrays or flat numbers; `weights` default to 1.
///
/// @example
/// const { rotation, rms } = alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]); // 90° about z, rms 0
#[wasm_bindgen(js_name = alignVectors, unchecked_return_type = "{ rotation: Rotation; rms: number }")]
pub fn align_vectors(
    #[wasm_bindgen(unchecked_param_type = "Vec3[] | ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Vec3[] | ArrayLike<number>")] b: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] weights: Option<JsValue>,
) -> Result<JsValue, JsValue> {
    const F: &str = "alignVectors";
    let a = read_vectors(F, "a", &a)?;
    let b = read_vectors(F, "b", &b)?;
    let weights = read_weights(F, weights)?;
    let fit = Rotation::align_vectors(&a, &b, weights.as_deref()).or_throw(F)?;
    let result = Object::new();
    let set = |key: &str, value: JsValue| {
        Reflect::set(&result, &JsValue::from_str(key), &value).map(|_| ())
    };
    set("rotation", JsRotation::from(fit.rotation).into())?;
    set("rms", JsValue::from_f64(fit.rms))?;
    Ok(result.into())
}

/// `count` rotations uniformly distributed over SO(3), as x,y,z,w quaternions
/// (4 numbers each). The same `seed` gives the same rotations as repeated
/// `Rotation.random` would from one stream; without a seed, `Math.random()` seeds it.
///
/// @example
/// randomQuaternions(1000, 7); // Float64Array of 4000
#[wasm_bindgen(js_name = randomQuaternions)]
pub fn random_quaternions(
    #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] seed: Option<JsValue>,
) -> Result<Float64Array, JsValue> {
    const F: &str = "randomQuaternions";
    let n = whole_number("count", &count, 16777216.0).or_throw(F)?;
    let seed = read_seed(F, seed)?;
    quaternions_xyzw(RandomRotations::new(seed).take(n as usize)).or_throw(F)
}
