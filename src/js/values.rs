//! Reading JavaScript arguments into Rust values, with errors that name the
//! argument and say what it should have been.

use js_sys::{Array, Float32Array, Float64Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use crate::Error;

/// How a JS value reads in a message: "a string", "undefined", "an array of 2", …
pub(crate) fn describe(value: &JsValue) -> String {
    if value.is_undefined() {
        return "undefined".to_owned();
    }
    if value.is_null() {
        return "null".to_owned();
    }
    if let Some(n) = value.as_f64() {
        return format!("the number {}", crate::error::js_number(n));
    }
    if value.as_bool().is_some() {
        return "a boolean".to_owned();
    }
    if value.is_string() {
        return "a string".to_owned();
    }
    if value.is_bigint() {
        return "a bigint".to_owned();
    }
    if value.is_symbol() {
        return "a symbol".to_owned();
    }
    if value.is_function() {
        return "a function".to_owned();
    }
    if Array::is_array(value) {
        return format!("an array of {}", Array::from(value).length());
    }
    if value.is_instance_of::<Float64Array>() {
        return "a Float64Array".to_owned();
    }
    if value.is_instance_of::<Float32Array>() {
        return "a Float32Array".to_owned();
    }
    if js_sys::ArrayBuffer::is_view(value) {
        let name = Reflect::get(value, &"constructor".into())
            .ok()
            .and_then(|c| Reflect::get(&c, &"name".into()).ok())
            .and_then(|n| n.as_string())
            .unwrap_or_else(|| "typed array".to_owned());
        let article = if name.starts_with(['A', 'E', 'I', 'O', 'U']) {
            "an"
        } else {
            "a"
        };
        return format!("{article} {name}");
    }
    "an object".to_owned()
}

fn wrong_type(argument: impl Into<String>, expected: &'static str, value: &JsValue) -> Error {
    Error::WrongType {
        argument: argument.into(),
        expected,
        actual: describe(value),
    }
}

/// A JS number (NaN and ±Infinity included; the core decides about those).
pub(crate) fn number(argument: &str, value: &JsValue) -> Result<f64, Error> {
    value
        .as_f64()
        .ok_or_else(|| wrong_type(argument, "a number", value))
}

/// A JS string.
pub(crate) fn string(argument: &str, value: &JsValue) -> Result<String, Error> {
    value
        .as_string()
        .ok_or_else(|| wrong_type(argument, "a string", value))
}

/// True for an array or a typed array of numbers (not BigInt64Array or DataView).
fn is_number_array(value: &JsValue) -> bool {
    Array::is_array(value)
        || (js_sys::ArrayBuffer::is_view(value)
            && !value.is_instance_of::<js_sys::DataView>()
            && !value.is_instance_of::<js_sys::BigInt64Array>()
            && !value.is_instance_of::<js_sys::BigUint64Array>())
}

/// The numbers of a typed array as `f64` (widened exactly). An empty view,
/// including one over a detached buffer, reads as no numbers.
pub(crate) fn typed_array_numbers(value: &JsValue) -> Vec<f64> {
    let length = Reflect::get(value, &"length".into())
        .ok()
        .and_then(|l| l.as_f64())
        .unwrap_or(0.0);
    if length == 0.0 {
        return Vec::new();
    }
    match value.dyn_ref::<Float64Array>() {
        Some(a) => a.to_vec(),
        None => Float64Array::new(value).to_vec(),
    }
}

/// The numbers of an array or any numeric typed array.
pub(crate) fn numbers(
    argument: &str,
    expected: &'static str,
    value: &JsValue,
) -> Result<Vec<f64>, Error> {
    if Array::is_array(value) {
        let array = Array::from(value);
        let mut out = Vec::with_capacity(array.length() as usize);
        for (i, item) in array.iter().enumerate() {
            out.push(
                item.as_f64()
                    .ok_or_else(|| wrong_type(format!("{argument}[{i}]"), "a number", &item))?,
            );
        }
        return Ok(out);
    }
    if is_number_array(value) {
        return Ok(typed_array_numbers(value));
    }
    Err(wrong_type(argument, expected, value))
}

/// Exactly `N` numbers from an array or typed array.
pub(crate) fn fixed_numbers<const N: usize>(
    argument: &'static str,
    expected: &'static str,
    value: &JsValue,
) -> Result<[f64; N], Error> {
    let values = numbers(argument, expected, value)?;
    values.try_into().map_err(|v: Vec<f64>| Error::WrongLength {
        argument,
        expected: N,
        actual: v.len(),
    })
}

/// True when `value` is an array or typed array (the flat forms).
pub(crate) fn is_array_like(value: &JsValue) -> bool {
    is_number_array(value)
}

/// True for a plain object (not null, not an array, not a typed array, not a function).
pub(crate) fn is_plain_object(value: &JsValue) -> bool {
    value.is_object()
        && !Array::is_array(value)
        && !js_sys::ArrayBuffer::is_view(value)
        && !value.is_function()
}

/// A named numeric field of an object: `quaternion.w` and so on.
pub(crate) fn field(object: &JsValue, argument: &str, name: &str) -> Result<f64, Error> {
    let value = Reflect::get(object, &JsValue::from_str(name)).unwrap_or(JsValue::UNDEFINED);
    number(&format!("{argument}.{name}"), &value)
}

/// A 3×3 matrix given as three rows of three numbers.
pub(crate) fn nested_matrix(
    argument: &'static str,
    value: &JsValue,
) -> Result<[[f64; 3]; 3], Error> {
    let rows = Array::from(value);
    if rows.length() != 3 {
        return Err(Error::WrongLength {
            argument,
            expected: 3,
            actual: rows.length() as usize,
        });
    }
    let mut m = [[0.0; 3]; 3];
    for (r, row_value) in rows.iter().enumerate() {
        let row = numbers(
            &format!("{argument}[{r}]"),
            "an array of 3 numbers",
            &row_value,
        )?;
        if row.len() != 3 {
            return Err(Error::WrongType {
                argument: format!("{argument}[{r}]"),
                expected: "a row of 3 numbers",
                actual: describe(&row_value),
            });
        }
        m[r].copy_from_slice(&row);
    }
    Ok(m)
}

/// An options object: `undefined`/`null` or an object whose keys are all known.
pub(crate) struct Options {
    object: Option<Object>,
}

impl Options {
    /// Reads the options argument, refusing unknown keys (typos like `degree`).
    pub(crate) fn read(
        value: Option<JsValue>,
        known: &'static [&'static str],
        listing: &'static str,
    ) -> Result<Options, Error> {
        let value = match value {
            None => return Ok(Options { object: None }),
            Some(v) if v.is_undefined() || v.is_null() => return Ok(Options { object: None }),
            Some(v) => v,
        };
        if !is_plain_object(&value) {
            return Err(wrong_type(
                "options",
                "an object such as { degrees: true }",
                &value,
            ));
        }
        let object: Object = value.unchecked_into();
        for key in Object::keys(&object).iter() {
            let name = key.as_string().unwrap_or_default();
            if !known.contains(&name.as_str()) {
                return Err(Error::UnknownOptionName {
                    name,
                    known: listing,
                });
            }
        }
        Ok(Options {
            object: Some(object),
        })
    }

    fn get(&self, name: &str) -> Option<JsValue> {
        let object = self.object.as_ref()?;
        let value = Reflect::get(object, &JsValue::from_str(name)).ok()?;
        (!value.is_undefined()).then_some(value)
    }

    /// A boolean option (absent: `None`).
    pub(crate) fn boolean(&self, name: &'static str) -> Result<Option<bool>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(v) => v
                .as_bool()
                .map(Some)
                .ok_or_else(|| wrong_type(format!("options.{name}"), "true or false", &v)),
        }
    }

    /// A string option (absent: `None`).
    pub(crate) fn string(&self, name: &'static str) -> Result<Option<String>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(v) => string(&format!("options.{name}"), &v).map(Some),
        }
    }

    /// A number option (absent: `None`).
    pub(crate) fn number(&self, name: &'static str) -> Result<Option<f64>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(v) => number(&format!("options.{name}"), &v).map(Some),
        }
    }

    /// The angle unit of the `degrees` option.
    pub(crate) fn unit(&self) -> Result<crate::AngleUnit, Error> {
        Ok(crate::AngleUnit::from_degrees_flag(
            self.boolean("degrees")?.unwrap_or(false),
        ))
    }
}
