//! Core errors as JavaScript exceptions.

use wasm_bindgen::JsValue;

use crate::{Error, ErrorClass};

/// The JS exception for `error` raised by the JS function `function`: a
/// `TypeError` or `RangeError` (DESIGN's rules) whose message is
/// `"<function>: <core message>"`, with `code` (e.g. `"not-orthogonal"`) and,
/// for an error in one batch element, `index`.
pub(crate) fn js_error(function: &str, error: &Error) -> JsValue {
    let message = format!("{function}: {error}");
    let exception: JsValue = match error.class() {
        ErrorClass::Type => js_sys::TypeError::new(&message).into(),
        ErrorClass::Range => js_sys::RangeError::new(&message).into(),
    };
    let _ = js_sys::Reflect::set(
        &exception,
        &JsValue::from_str("code"),
        &JsValue::from_str(error.code()),
    );
    if let Some(index) = error.index() {
        let _ = js_sys::Reflect::set(
            &exception,
            &JsValue::from_str("index"),
            &JsValue::from_f64(index as f64),
        );
    }
    exception
}

/// `?`-friendly conversion of core results for a named JS function.
pub(crate) trait OrThrow<T> {
    /// Turns an `Err` into the JS exception of `function`.
    fn or_throw(self, function: &str) -> Result<T, JsValue>;
}

impl<T> OrThrow<T> for Result<T, Error> {
    fn or_throw(self, function: &str) -> Result<T, JsValue> {
        self.map_err(|e| js_error(function, &e))
    }
}

/// Serialises a plain Rust value (struct, array) into a JS object or array.
pub(crate) fn to_js<T: serde::Serialize>(function: &str, value: &T) -> Result<JsValue, JsValue> {
    serde_wasm_bindgen::to_value(value).map_err(|e| {
        js_sys::TypeError::new(&format!("{function}: cannot build the result: {e}")).into()
    })
}
