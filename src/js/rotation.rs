//! The JS `Rotation` class.

use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::error::{to_js, OrThrow};
use super::values::{
    element, field, fixed_numbers, is_array_like, is_array_of_objects, is_plain_object, length_of,
    nested_matrix, number, string, Options,
};
use crate::{
    AngleUnit, Error, EulerSequence, MatrixLayout, MatrixOptions, Quaternion, QuaternionOrder,
    Rotation, DEFAULT_EQUALS_TOLERANCE, DEFAULT_MATRIX_TOLERANCE,
};

/// A 3D rotation: active, right-handed, acting on column vectors (`v' = R v`),
/// stored as a unit quaternion. Create one with a static `from…` method;
/// every conversion is exact to a few ulp, including near 0°, 180° and gimbal lock.
///
/// @example
/// const r = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
/// r.apply([1, 0, 0]); // [0, 1, 0] (to rounding)
#[wasm_bindgen(js_name = Rotation)]
#[derive(Clone, Copy)]
pub struct JsRotation {
    inner: Rotation,
}

impl JsRotation {
    /// The core rotation.
    pub fn rotation(&self) -> Rotation {
        self.inner
    }
}

impl From<Rotation> for JsRotation {
    fn from(inner: Rotation) -> Self {
        JsRotation { inner }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct EulerResult {
    sequence: String,
    angles: [f64; 3],
    gimbal_lock: bool,
    lock_distance: f64,
}

#[derive(Serialize)]
struct AxisAngleResult {
    axis: [f64; 3],
    angle: f64,
}

const QUATERNION_EXPECTED: &str = "an object {w, x, y, z} or an array of 4 numbers";

fn read_quaternion(
    function: &str,
    value: &JsValue,
    options: Option<JsValue>,
) -> Result<Rotation, JsValue> {
    let options = Options::read(options, &["order"], "order").or_throw(function)?;
    let order = match options.string("order").or_throw(function)? {
        Some(name) => Some(QuaternionOrder::parse(&name).or_throw(function)?),
        None => None,
    };
    if is_array_like(value) {
        let values =
            fixed_numbers::<4>("quaternion", QUATERNION_EXPECTED, value).or_throw(function)?;
        return Rotation::from_quaternion_array(values, order.unwrap_or_default())
            .or_throw(function);
    }
    if is_plain_object(value) {
        if order.is_some() {
            return Err(Error::InapplicableOption {
                name: "order",
                reason: "an object {w, x, y, z} names its components; order is for arrays",
            })
            .or_throw(function);
        }
        let read = |name| field(value, "quaternion", name);
        let q = (|| {
            Ok::<_, Error>(Quaternion {
                w: read("w")?,
                x: read("x")?,
                y: read("y")?,
                z: read("z")?,
            })
        })()
        .or_throw(function)?;
        return Rotation::from_quaternion(q).or_throw(function);
    }
    Err(Error::WrongType {
        argument: "quaternion".to_owned(),
        expected: QUATERNION_EXPECTED,
        actual: super::values::describe(value),
    })
    .or_throw(function)
}

fn read_vec3(function: &str, argument: &'static str, value: &JsValue) -> Result<[f64; 3], JsValue> {
    fixed_numbers::<3>(argument, "an array of 3 numbers", value).or_throw(function)
}

fn unit_of(function: &str, options: Option<JsValue>) -> Result<AngleUnit, JsValue> {
    Options::read(options, &["degrees"], "degrees")
        .and_then(|o| o.unit())
        .or_throw(function)
}

#[wasm_bindgen(js_class = Rotation)]
impl JsRotation {
    /// The identity rotation (no rotation at all).
    ///
    /// @example
    /// Rotation.identity().toQuaternion(); // { w: 1, x: 0, y: 0, z: 0 }
    pub fn identity() -> JsRotation {
        Rotation::IDENTITY.into()
    }

    /// From a quaternion (Hamilton, `ij = k`): an object `{w, x, y, z}`, or an
    /// array of 4 numbers in `order` (default `"xyzw"` as in three.js and
    /// gl-matrix; `"wxyz"` is the lecture's `(q0, q)`). Any non-zero
    /// quaternion is normalised; `q` and `-q` are the same rotation.
    ///
    /// @example
    /// Rotation.fromQuaternion([0, 0, Math.SQRT1_2, Math.SQRT1_2]); // 90° about z
    #[wasm_bindgen(js_name = fromQuaternion)]
    pub fn from_quaternion(
        #[wasm_bindgen(unchecked_param_type = "Quaternion | ArrayLike<number>")]
        quaternion: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "{ order?: \"xyzw\" | \"wxyz\" }")] options: Option<JsValue>,
    ) -> Result<JsRotation, JsValue> {
        read_quaternion("fromQuaternion", &quaternion, options).map(Into::into)
    }

    /// From a rotation matrix (acts on column vectors, `v' = R v`): three rows,
    /// or 9 numbers in `layout` (`"row-major"` default, `"column-major"` for
    /// WebGL/three.js/gl-matrix). Refused when det ≤ 0 or when
    /// `max |RRᵀ − I|` exceeds `tolerance` (default 1e-6), unless
    /// `orthonormalize: true` asks for the nearest rotation.
    ///
    /// @example
    /// Rotation.fromMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]); // 90° about z
    #[wasm_bindgen(js_name = fromMatrix)]
    pub fn from_matrix(
        #[wasm_bindgen(unchecked_param_type = "Matrix3 | ArrayLike<number>")] matrix: JsValue,
        #[wasm_bindgen(
            unchecked_optional_param_type = "{ layout?: \"row-major\" | \"column-major\"; orthonormalize?: boolean; tolerance?: number }"
        )]
        options: Option<JsValue>,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "fromMatrix";
        let options = Options::read(
            options,
            &["layout", "orthonormalize", "tolerance"],
            "layout, orthonormalize, tolerance",
        )
        .or_throw(F)?;
        let matrix_options = MatrixOptions {
            orthonormalize: options
                .boolean("orthonormalize")
                .or_throw(F)?
                .unwrap_or(false),
            tolerance: options
                .number("tolerance")
                .or_throw(F)?
                .unwrap_or(DEFAULT_MATRIX_TOLERANCE),
        };
        let layout = match options.string("layout").or_throw(F)? {
            Some(name) => Some(MatrixLayout::parse(&name).or_throw(F)?),
            None => None,
        };
        let is_nested = is_array_of_objects("matrix", &matrix).or_throw(F)?;
        let m = if is_nested {
            if layout.is_some() {
                return Err(Error::InapplicableOption {
                    name: "layout",
                    reason: "a nested matrix is always three rows; layout is for 9 flat numbers",
                })
                .or_throw(F);
            }
            nested_matrix("matrix", &matrix).or_throw(F)?
        } else {
            let flat = fixed_numbers::<9>(
                "matrix",
                "three rows of 3 numbers or an array of 9 numbers",
                &matrix,
            )
            .or_throw(F)?;
            layout.unwrap_or_default().read(&flat)
        };
        Rotation::from_matrix_with(&m, matrix_options)
            .map(Into::into)
            .or_throw(F)
    }

    /// From an axis (any non-zero length; normalised) and an angle about it
    /// (right-hand rule), radians unless `{ degrees: true }`.
    ///
    /// @example
    /// Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true });
    #[wasm_bindgen(js_name = fromAxisAngle)]
    pub fn from_axis_angle(
        #[wasm_bindgen(unchecked_param_type = "Vec3")] axis: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] angle: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "fromAxisAngle";
        let unit = unit_of(F, options)?;
        let axis = read_vec3(F, "axis", &axis)?;
        let angle = number("angle", &angle).or_throw(F)?;
        Rotation::from_axis_angle(axis, unit.to_radians(angle))
            .map(Into::into)
            .or_throw(F)
    }

    /// From a rotation vector `θ·axis` (the exponential map): direction = axis,
    /// length = angle, radians unless `{ degrees: true }`.
    ///
    /// @example
    /// Rotation.fromRotationVector([Math.PI / 2, 0, 0]);
    #[wasm_bindgen(js_name = fromRotationVector)]
    pub fn from_rotation_vector(
        #[wasm_bindgen(unchecked_param_type = "Vec3")] vector: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "fromRotationVector";
        let unit = unit_of(F, options)?;
        let v = read_vec3(F, "vector", &vector)?.map(|c| unit.to_radians_unreduced(c));
        Rotation::from_rotation_vector(v)
            .map(Into::into)
            .or_throw(F)
    }

    /// From Euler angles in any of the 24 sequences (scipy's convention):
    /// upper case intrinsic (`"ZYX"`: `Rz(a)·Ry(b)·Rx(c)`, roll-pitch-yaw),
    /// lower case extrinsic (`"xyz"`: about fixed x, then y, then z).
    /// Radians unless `{ degrees: true }`.
    ///
    /// @example
    /// Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
    #[wasm_bindgen(js_name = fromEuler)]
    pub fn from_euler(
        #[wasm_bindgen(unchecked_param_type = "string")] sequence: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Vec3")] angles: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "fromEuler";
        let unit = unit_of(F, options)?;
        let sequence =
            EulerSequence::parse(&string("sequence", &sequence).or_throw(F)?).or_throw(F)?;
        let angles = read_vec3(F, "angles", &angles)?.map(|a| unit.to_radians(a));
        Rotation::from_euler(sequence, angles)
            .map(Into::into)
            .or_throw(F)
    }

    /// The canonical unit quaternion `{w, x, y, z}`: `w ≥ 0` (for `w = 0` the
    /// first non-zero of x, y, z is positive).
    ///
    /// @example
    /// Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true }).toQuaternion(); // { w: 0.7071…, x: 0, y: 0, z: 0.7071… }
    #[wasm_bindgen(js_name = toQuaternion, unchecked_return_type = "Quaternion")]
    pub fn to_quaternion(&self) -> Result<JsValue, JsValue> {
        to_js("toQuaternion", &self.inner.to_quaternion())
    }

    /// The canonical unit quaternion as an array of 4 numbers in `order`
    /// (`"xyzw"` default, for three.js `Quaternion.fromArray` and gl-matrix).
    ///
    /// @example
    /// Rotation.identity().toQuaternionArray("wxyz"); // [1, 0, 0, 0]
    #[wasm_bindgen(js_name = toQuaternionArray, unchecked_return_type = "[number, number, number, number]")]
    pub fn to_quaternion_array(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "\"xyzw\" | \"wxyz\"")] order: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "toQuaternionArray";
        let order = match order {
            Some(v) if !v.is_undefined() => {
                QuaternionOrder::parse(&string("order", &v).or_throw(F)?).or_throw(F)?
            }
            _ => QuaternionOrder::Xyzw,
        };
        to_js(F, &self.inner.to_quaternion_array(order))
    }

    /// The rotation matrix as three rows (`v' = R v`).
    ///
    /// @example
    /// Rotation.identity().toMatrix(); // [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    #[wasm_bindgen(js_name = toMatrix, unchecked_return_type = "Matrix3")]
    pub fn to_matrix(&self) -> Result<JsValue, JsValue> {
        to_js("toMatrix", &self.inner.to_matrix())
    }

    /// The rotation matrix as 9 numbers in `layout` (`"row-major"` default;
    /// `"column-major"` for three.js `Matrix3.fromArray`, WebGL and gl-matrix).
    ///
    /// @example
    /// Rotation.identity().toMatrixArray("column-major"); // Float64Array [1, 0, 0, 0, 1, 0, 0, 0, 1]
    #[wasm_bindgen(js_name = toMatrixArray)]
    pub fn to_matrix_array(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "\"row-major\" | \"column-major\"")] layout: Option<JsValue>,
    ) -> Result<js_sys::Float64Array, JsValue> {
        const F: &str = "toMatrixArray";
        let layout = match layout {
            Some(v) if !v.is_undefined() => {
                MatrixLayout::parse(&string("layout", &v).or_throw(F)?).or_throw(F)?
            }
            _ => MatrixLayout::RowMajor,
        };
        Ok(js_sys::Float64Array::from(
            &self.inner.to_matrix_array(layout)[..],
        ))
    }

    /// Axis and angle: the angle in [0, π] (or [0, 180] with `{ degrees: true }`);
    /// at exactly π the axis has its first non-zero component positive; at 0 the axis is [1, 0, 0].
    ///
    /// @example
    /// Rotation.fromRotationVector([0, 0, 1]).toAxisAngle(); // { axis: [0, 0, 1], angle: 1 }
    #[wasm_bindgen(js_name = toAxisAngle, unchecked_return_type = "AxisAngle")]
    pub fn to_axis_angle(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "toAxisAngle";
        let unit = unit_of(F, options)?;
        let a = self.inner.to_axis_angle();
        to_js(
            F,
            &AxisAngleResult {
                axis: a.axis,
                angle: unit.from_radians(a.angle),
            },
        )
    }

    /// The rotation vector `θ·axis` (the logarithm map), θ in [0, π]; radians
    /// unless `{ degrees: true }`.
    ///
    /// @example
    /// Rotation.fromAxisAngle([0, 1, 0], 0.5).toRotationVector(); // [0, 0.5, 0]
    #[wasm_bindgen(js_name = toRotationVector, unchecked_return_type = "Vec3")]
    pub fn to_rotation_vector(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "toRotationVector";
        let unit = unit_of(F, options)?;
        to_js(
            F,
            &self
                .inner
                .to_rotation_vector()
                .map(|v| unit.from_radians(v)),
        )
    }

    /// Euler angles in a sequence (`"ZYX"`, `"zyz"`, any of 24). First and third
    /// angle in [−π, π], the middle in [−π/2, π/2] (Tait-Bryan) or [0, π]
    /// (proper). `gimbalLock` is true within 4ε of the singular middle angle;
    /// the third angle is then exactly 0 and the first carries the rotation.
    /// `lockDistance` is how far the middle angle is from the nearest singular
    /// value (0 to π/2, or degrees), exact near lock: a "near lock" measure.
    ///
    /// @example
    /// Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true }).toEuler("ZYX").gimbalLock; // true
    #[wasm_bindgen(js_name = toEuler, unchecked_return_type = "Euler")]
    pub fn to_euler(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] sequence: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "toEuler";
        let unit = unit_of(F, options)?;
        let sequence =
            EulerSequence::parse(&string("sequence", &sequence).or_throw(F)?).or_throw(F)?;
        let e = self.inner.to_euler(sequence);
        to_js(
            F,
            &EulerResult {
                sequence: sequence.to_string(),
                angles: e.angles.map(|a| unit.from_radians(a)),
                gimbal_lock: e.gimbal_lock,
                lock_distance: unit.from_radians(e.lock_distance),
            },
        )
    }

    /// `this · other`: `other` acts first, then `this` (like `R1 R2`).
    ///
    /// @example
    /// a.compose(b).apply(v); // same as a.apply(b.apply(v))
    pub fn compose(&self, other: &JsRotation) -> JsRotation {
        self.inner.compose(&other.inner).into()
    }

    /// The inverse rotation (transposed matrix, conjugate quaternion).
    ///
    /// @example
    /// r.compose(r.inverse()).equals(Rotation.identity()); // true
    pub fn inverse(&self) -> JsRotation {
        self.inner.inverse().into()
    }

    /// Rotates a vector: `R v`.
    ///
    /// @example
    /// Rotation.fromQuaternion({ w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 }).apply([1, 0, 0]); // [0, 0, -1]
    #[wasm_bindgen(unchecked_return_type = "Vec3")]
    pub fn apply(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Vec3")] vector: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "apply";
        let v = read_vec3(F, "vector", &vector)?;
        to_js(F, &self.inner.apply(v).or_throw(F)?)
    }

    /// `this⁻¹ · other`: the rotation from `this` to `other` in `this`'s frame
    /// (the lecture's `¹R₂ = ᴮR₁ᵀ ᴮR₂`).
    ///
    /// @example
    /// r1.difference(r2).toAxisAngle({ degrees: true }).angle; // 120 for the lecture's k1, k2
    pub fn difference(&self, other: &JsRotation) -> JsRotation {
        self.inner.difference(&other.inner).into()
    }

    /// The geodesic angle between two rotations, in [0, π] (or degrees), exact near 0 and π.
    ///
    /// @example
    /// Rotation.fromRotationVector([0, 0, 179], { degrees: true })
    ///   .angleTo(Rotation.fromRotationVector([0, 0, -179], { degrees: true }), { degrees: true }); // 2
    #[wasm_bindgen(js_name = angleTo)]
    pub fn angle_to(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_optional_param_type = "{ degrees?: boolean }")] options: Option<
            JsValue,
        >,
    ) -> Result<f64, JsValue> {
        let unit = unit_of("angleTo", options)?;
        Ok(unit.from_radians(self.inner.angle_to(&other.inner)))
    }

    /// Spherical linear interpolation along the shortest path: `t = 0` gives
    /// `this`, `t = 1` gives `other`, constant angular speed; `t` outside
    /// [0, 1] extrapolates.
    ///
    /// @example
    /// Rotation.identity().slerp(Rotation.fromRotationVector([0, 0, 1]), 0.5).toRotationVector(); // [0, 0, 0.5]
    pub fn slerp(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "slerp";
        let t = number("t", &t).or_throw(F)?;
        self.inner
            .slerp(&other.inner, t)
            .map(Into::into)
            .or_throw(F)
    }

    /// Slerp along the longer arc (the other way round). For rotations exactly
    /// 180° apart it takes the arc `slerp` does not; between equal rotations
    /// it throws a `RangeError` (the long way has no direction).
    ///
    /// @example
    /// Rotation.identity().slerpLong(Rotation.fromRotationVector([0, 0, 0.5]), 0.5); // 180° − 0.25 rad about −z
    #[wasm_bindgen(js_name = slerpLong)]
    pub fn slerp_long(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "slerpLong";
        let t = number("t", &t).or_throw(F)?;
        self.inner
            .slerp_long(&other.inner, t)
            .map(Into::into)
            .or_throw(F)
    }

    /// Normalised linear interpolation of the quaternions (shortest path): on
    /// the same arc as `slerp` and cheaper, but not constant-speed.
    ///
    /// @example
    /// a.nlerp(b, 0.5); // the same midpoint as a.slerp(b, 0.5)
    pub fn nlerp(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "nlerp";
        let t = number("t", &t).or_throw(F)?;
        self.inner
            .nlerp(&other.inner, t)
            .map(Into::into)
            .or_throw(F)
    }

    /// The fractional power `Rᵗ`: the same axis, `exponent` times the angle
    /// (the angle taken in [0, π]); `pow(-1)` is the inverse.
    ///
    /// @example
    /// Rotation.fromRotationVector([0, 0.6, 0]).pow(0.5).toRotationVector(); // [0, 0.3, 0]
    pub fn pow(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] exponent: JsValue,
    ) -> Result<JsRotation, JsValue> {
        const F: &str = "pow";
        let exponent = number("exponent", &exponent).or_throw(F)?;
        self.inner.pow(exponent).map(Into::into).or_throw(F)
    }

    /// True when the geodesic angle between the two is at most `tolerance`
    /// radians (default 1e-12); `q` and `-q` are equal.
    ///
    /// @example
    /// Rotation.fromQuaternion([0, 0, 0, 1]).equals(Rotation.fromQuaternion([0, 0, 0, -1])); // true
    pub fn equals(
        &self,
        other: &JsRotation,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] tolerance: Option<JsValue>,
    ) -> Result<bool, JsValue> {
        const F: &str = "equals";
        let tolerance = match tolerance {
            Some(v) if !v.is_undefined() => number("tolerance", &v).or_throw(F)?,
            _ => DEFAULT_EQUALS_TOLERANCE,
        };
        self.inner.equals(&other.inner, tolerance).or_throw(F)
    }

    /// The canonical quaternion `{w, x, y, z}`, so `JSON.stringify(rotation)` works.
    ///
    /// @example
    /// JSON.stringify(Rotation.identity()); // '{"w":1,"x":0,"y":0,"z":0}'
    #[wasm_bindgen(js_name = toJSON, unchecked_return_type = "Quaternion")]
    pub fn to_json(&self) -> Result<JsValue, JsValue> {
        to_js("toJSON", &self.inner.to_quaternion())
    }

    /// A readable form of the canonical quaternion.
    ///
    /// @example
    /// String(Rotation.identity()); // "Rotation(w=1, x=0, y=0, z=0)"
    #[wasm_bindgen(js_name = toString)]
    pub fn to_string_js(&self) -> String {
        let q = self.inner.to_quaternion();
        let n = crate::number_text::shortest;
        format!(
            "Rotation(w={}, x={}, y={}, z={})",
            n(q.w),
            n(q.x),
            n(q.y),
            n(q.z)
        )
    }
}

const ROTATIONS_EXPECTED: &str =
    "an array of Rotation objects or of numbers (x,y,z,w per rotation)";

/// Rotations as flat x,y,z,w quaternions (4 numbers each, canonical sign),
/// in one allocation: running out of memory is an error, not a trap.
pub(crate) fn quaternions_xyzw(
    rotations: impl Iterator<Item = Rotation>,
) -> Result<js_sys::Float64Array, Error> {
    let mut flat = crate::batch::reserved::<f64>(rotations.size_hint().0.saturating_mul(4))?;
    for r in rotations {
        flat.extend_from_slice(&r.to_quaternion_array(QuaternionOrder::Xyzw));
    }
    Ok(js_sys::Float64Array::from(&flat[..]))
}

/// Reads rotations given as an array of `Rotation` objects (each read through
/// its public `toQuaternionArray()`, so the caller's objects stay usable) or
/// as flat x,y,z,w numbers.
pub(crate) fn read_rotations(
    function: &str,
    argument: &'static str,
    value: &JsValue,
) -> Result<Vec<Rotation>, JsValue> {
    if is_array_of_objects(argument, value).or_throw(function)? {
        let length = length_of(argument, value).or_throw(function)?;
        return (0..length)
            .map(|i| {
                let item = element(argument, value, i).or_throw(function)?;
                read_rotation_object(function, argument, i, &item)
            })
            .collect();
    }
    let flat = super::values::numbers(argument, ROTATIONS_EXPECTED, value).or_throw(function)?;
    let count = crate::batch::element_count(argument, flat.len(), 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })
    .or_throw(function)?;
    (0..count)
        .map(|i| {
            let q = [
                flat[4 * i],
                flat[4 * i + 1],
                flat[4 * i + 2],
                flat[4 * i + 3],
            ];
            Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw).map_err(|e| e.at_index(i))
        })
        .collect::<Result<Vec<_>, Error>>()
        .or_throw(function)
}

fn read_rotation_object(
    function: &str,
    argument: &str,
    index: usize,
    item: &JsValue,
) -> Result<Rotation, JsValue> {
    let not_a_rotation = |actual: String| {
        Err(Error::WrongType {
            argument: format!("{argument}[{index}]"),
            expected: "a Rotation",
            actual,
        })
        .or_throw(function)
    };
    let method = js_sys::Reflect::get(item, &JsValue::from_str("toQuaternionArray"))
        .unwrap_or(JsValue::UNDEFINED);
    let Some(method) = method.dyn_ref::<js_sys::Function>() else {
        return not_a_rotation(super::values::describe(item));
    };
    match method.call0(item) {
        Ok(q) => {
            let values =
                fixed_numbers::<4>("quaternion", QUATERNION_EXPECTED, &q).or_throw(function)?;
            Rotation::from_quaternion_array(values, QuaternionOrder::Xyzw).or_throw(function)
        }
        Err(e) => {
            let message = e
                .dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
                .unwrap_or_default();
            not_a_rotation(format!("one that cannot be read ({message})"))
        }
    }
}
