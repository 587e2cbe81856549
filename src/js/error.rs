//! Core errors as JavaScript exceptions.

use wasm_bindgen::JsValue;

use crate::{Error, ErrorClass};

/// The JS exception for `error` raised by the JS function `function`: a
/// `TypeError` or `RangeError` (DESIGN's rules) whose message is
/// `"<function>: <core message>"`.
pub(crate) fn js_error(function: &str, error: &Error) -> JsValue {
    let message = format!("{function}: {error}");
    match error.class() {
        ErrorClass::Type => js_sys::TypeError::new(&message).into(),
        ErrorClass::Range => js_sys::RangeError::new(&message).into(),
    }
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
