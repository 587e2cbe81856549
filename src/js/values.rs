//! Reading JavaScript arguments into Rust values, with errors that name the
//! argument and say what it should have been.

use js_sys::{Array, Float32Array, Float64Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use crate::Error;

/// Reads property `key` of `value` without letting an exception escape
/// through wasm (a throwing getter or Proxy trap becomes an error).
fn get(
    argument: impl FnOnce() -> String,
    value: &JsValue,
    key: &JsValue,
) -> Result<JsValue, Error> {
    caught(argument, Reflect::get(value, key))
}

/// A caught JS exception as the error of `argument`.
fn caught<T>(argument: impl FnOnce() -> String, result: Result<T, JsValue>) -> Result<T, Error> {
    result.map_err(|e| Error::Unreadable {
        argument: argument(),
        message: exception_message(&e),
    })
}

/// The message of a caught JS exception.
fn exception_message(exception: &JsValue) -> String {
    exception
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| exception.as_string())
        .unwrap_or_else(|| "an exception".to_owned())
}

/// The `length` of an array or typed array (no user code runs for a real
/// array; a Proxy's trap is caught).
pub(crate) fn length_of(argument: &str, value: &JsValue) -> Result<usize, Error> {
    thread_local! {
        // Made once: building the key from Rust each time cost a string copy
        // across the boundary on every call.
        static LENGTH: JsValue = JsValue::from_str("length");
    }
    let length = LENGTH.with(|key| get(|| format!("{argument}.length"), value, key))?;
    Ok(length
        .as_f64()
        .filter(|n| n.is_finite() && *n >= 0.0)
        .map_or(0, |n| n as usize))
}

/// Element `index` of an array, read with the same care.
pub(crate) fn element(argument: &str, value: &JsValue, index: usize) -> Result<JsValue, Error> {
    // A number key (no key object to make and free).
    caught(
        || format!("{argument}[{index}]"),
        Reflect::get_f64(value, index as f64),
    )
}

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
        return match length_of("value", value) {
            Ok(n) => format!("an array of {n}"),
            Err(_) => "an array".to_owned(),
        };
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

/// A JS number that is a whole number in `[0, max]`.
pub(crate) fn whole_number(
    argument: &'static str,
    value: &JsValue,
    max: f64,
) -> Result<f64, Error> {
    let n = number(argument, value)?;
    if n.is_finite() && n.fract() != 0.0 {
        return Err(Error::NotWholeNumber { argument, value: n });
    }
    if !(0.0..=max).contains(&n) {
        return Err(Error::OutOfRange {
            argument: argument.to_owned(),
            value: n,
            min: 0.0,
            max,
        });
    }
    Ok(n)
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

/// A vector of `length` zeros, or an error instead of a trap when wasm
/// memory cannot hold it.
pub(crate) fn zeros<T: Copy + Default>(length: usize) -> Result<Vec<T>, Error> {
    crate::batch::buffer(length, 1)
}

/// True when a typed array is a view into this module's own wasm memory
/// (a `WasmArray`'s `array`): copying it must not allocate first, since an
/// allocation can grow the memory and detach the view.
fn is_view_of_wasm_memory(view: &JsValue) -> bool {
    let buffer = Reflect::get(view, &"buffer".into()).unwrap_or(JsValue::UNDEFINED);
    let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
    Object::is(&buffer, &memory.buffer())
}

/// A JS-owned copy of a typed array when it views wasm memory, else itself.
fn detached_from_wasm(view: &JsValue) -> JsValue {
    if is_view_of_wasm_memory(view) {
        Reflect::get(view, &"slice".into())
            .ok()
            .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
            .and_then(|f| f.call0(view).ok())
            .unwrap_or_else(|| view.clone())
    } else {
        view.clone()
    }
}

/// The numbers of a typed array of type `A`, copied by `copy`. An empty
/// view, including one over a detached buffer, reads as no numbers.
fn typed_numbers<A: JsCast, T: Copy + Default>(
    view: &JsValue,
    copy: impl FnOnce(&A, &mut [T]),
) -> Result<Vec<T>, Error> {
    let length = length_of("array", view)?;
    if length == 0 {
        return Ok(Vec::new());
    }
    // The JS-owned copy first: the allocation below can grow wasm memory,
    // which empties a view into it.
    let source: A = detached_from_wasm(view).unchecked_into();
    let mut out = zeros(length)?;
    copy(&source, &mut out);
    Ok(out)
}

/// The numbers of a Float64Array.
pub(crate) fn float64_numbers(view: &JsValue) -> Result<Vec<f64>, Error> {
    typed_numbers(view, Float64Array::copy_to)
}

/// The numbers of a Float32Array.
pub(crate) fn float32_numbers(view: &JsValue) -> Result<Vec<f32>, Error> {
    typed_numbers(view, Float32Array::copy_to)
}

/// The numbers of any numeric typed array as `f64` (widened exactly).
fn typed_array_numbers(value: &JsValue) -> Result<Vec<f64>, Error> {
    if value.is_instance_of::<Float64Array>() {
        return float64_numbers(value);
    }
    if length_of("array", value)? == 0 {
        return Ok(Vec::new());
    }
    float64_numbers(&Float64Array::new(value).into())
}

/// The numbers of an array or any numeric typed array.
pub(crate) fn numbers(
    argument: &str,
    expected: &'static str,
    value: &JsValue,
) -> Result<Vec<f64>, Error> {
    if !is_number_array(value) {
        return Err(wrong_type(argument, expected, value));
    }
    numbers_of_length(argument, value, length_of(argument, value)?)
}

/// The numbers of an array or typed array whose `length` has been read.
fn numbers_of_length(argument: &str, value: &JsValue, length: usize) -> Result<Vec<f64>, Error> {
    if Array::is_array(value) {
        array_numbers(argument, value, length)
    } else {
        typed_array_numbers(value)
    }
}

/// Exactly `N` numbers from an array or typed array (the length is checked
/// before any element is read).
pub(crate) fn fixed_numbers<const N: usize>(
    argument: &'static str,
    expected: &'static str,
    value: &JsValue,
) -> Result<[f64; N], Error> {
    if !is_number_array(value) {
        return Err(wrong_type(argument, expected, value));
    }
    let length = length_of(argument, value)?;
    if length != N {
        return Err(Error::WrongLength {
            argument,
            expected: N,
            actual: length,
        });
    }
    numbers_of_length(argument, value, length)?
        .try_into()
        .map_err(|v: Vec<f64>| Error::WrongLength {
            argument,
            expected: N,
            actual: v.len(),
        })
}

/// The first `length` elements of an array, each a number.
fn array_numbers(argument: &str, value: &JsValue, length: usize) -> Result<Vec<f64>, Error> {
    let mut out = Vec::new();
    for i in 0..length {
        let item = element(argument, value, i)?;
        // The first element that is not a number ends the read (a huge
        // sparse array fails at once, without being copied).
        let n = item
            .as_f64()
            .ok_or_else(|| wrong_type(format!("{argument}[{i}]"), "a number", &item))?;
        out.try_reserve(1)
            .map_err(|_| Error::OutOfMemory { bytes: (i + 1) * 8 })?;
        out.push(n);
    }
    Ok(out)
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

/// True when `value` is an array whose first element is an object (the
/// nested forms: rows of a matrix, `Rotation`s, `[x, y, z]` vectors).
pub(crate) fn is_array_of_objects(argument: &str, value: &JsValue) -> Result<bool, Error> {
    if !Array::is_array(value) || length_of(argument, value)? == 0 {
        return Ok(false);
    }
    Ok(element(argument, value, 0)?.is_object())
}

/// A named numeric field of an object: `quaternion.w` and so on.
pub(crate) fn field(object: &JsValue, argument: &str, name: &str) -> Result<f64, Error> {
    let value = get(
        || format!("{argument}.{name}"),
        object,
        &JsValue::from_str(name),
    )?;
    number(&format!("{argument}.{name}"), &value)
}

/// A 3×3 matrix given as three rows of three numbers.
pub(crate) fn nested_matrix(
    argument: &'static str,
    value: &JsValue,
) -> Result<[[f64; 3]; 3], Error> {
    let rows = length_of(argument, value)?;
    if rows != 3 {
        return Err(Error::WrongLength {
            argument,
            expected: 3,
            actual: rows,
        });
    }
    let mut m = [[0.0; 3]; 3];
    for (r, out) in m.iter_mut().enumerate() {
        let row_value = element(argument, value, r)?;
        let name = format!("{argument}[{r}]");
        if !is_number_array(&row_value) {
            return Err(wrong_type(name, "an array of 3 numbers", &row_value));
        }
        if length_of(&name, &row_value)? != 3 {
            return Err(Error::WrongType {
                argument: name,
                expected: "a row of 3 numbers",
                actual: describe(&row_value),
            });
        }
        out.copy_from_slice(&numbers_of_length(&name, &row_value, 3)?);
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
        let keys = caught(|| "options".to_owned(), Reflect::own_keys(&object))?;
        for key in keys.iter() {
            // Symbol keys are not options; skip them.
            let Some(name) = key.as_string() else {
                continue;
            };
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

    fn get(&self, name: &str) -> Result<Option<JsValue>, Error> {
        let Some(object) = self.object.as_ref() else {
            return Ok(None);
        };
        let value = get(
            || format!("options.{name}"),
            object,
            &JsValue::from_str(name),
        )?;
        Ok((!value.is_undefined()).then_some(value))
    }

    /// A boolean option (absent: `None`).
    pub(crate) fn boolean(&self, name: &'static str) -> Result<Option<bool>, Error> {
        match self.get(name)? {
            None => Ok(None),
            Some(v) => v
                .as_bool()
                .map(Some)
                .ok_or_else(|| wrong_type(format!("options.{name}"), "true or false", &v)),
        }
    }

    /// A string option (absent: `None`).
    pub(crate) fn string(&self, name: &'static str) -> Result<Option<String>, Error> {
        match self.get(name)? {
            None => Ok(None),
            Some(v) => string(&format!("options.{name}"), &v).map(Some),
        }
    }

    /// A number option (absent: `None`).
    pub(crate) fn number(&self, name: &'static str) -> Result<Option<f64>, Error> {
        match self.get(name)? {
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
