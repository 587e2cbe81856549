//! Helpers shared by the wasm-bindgen tests (tests/js_*.rs).
#![allow(dead_code)]

use wasm_bindgen::{JsCast, JsValue};

/// A JS value written as JS source, e.g. `js("{ w: 1, x: 0, y: 0, z: 0 }")`.
pub fn js(code: &str) -> JsValue {
    js_sys::eval(&format!("({code})")).unwrap_or_else(|e| panic!("eval {code}: {e:?}"))
}

/// Optional-argument form of `js`.
pub fn opt(code: &str) -> Option<JsValue> {
    Some(js(code))
}

/// The message of a thrown JS error.
pub fn message(error: &JsValue) -> String {
    error
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|| format!("{error:?}"))
}

/// Asserts a `TypeError` with exactly this message.
#[track_caller]
pub fn type_error<T>(result: Result<T, JsValue>, expected: &str) {
    match result {
        Ok(_) => panic!("expected TypeError {expected:?}, got Ok"),
        Err(e) => {
            assert!(
                e.is_instance_of::<js_sys::TypeError>(),
                "not a TypeError: {}",
                message(&e)
            );
            assert_eq!(message(&e), expected);
        }
    }
}

/// Asserts a `RangeError` with exactly this message.
#[track_caller]
pub fn range_error<T>(result: Result<T, JsValue>, expected: &str) {
    match result {
        Ok(_) => panic!("expected RangeError {expected:?}, got Ok"),
        Err(e) => {
            assert!(
                e.is_instance_of::<js_sys::RangeError>(),
                "not a RangeError: {}",
                message(&e)
            );
            assert_eq!(message(&e), expected);
        }
    }
}

/// Asserts a `TypeError` whose message starts with `prefix`.
#[track_caller]
pub fn type_error_starting<T>(result: Result<T, JsValue>, prefix: &str) {
    match result {
        Ok(_) => panic!("expected TypeError {prefix:?}…, got Ok"),
        Err(e) => {
            assert!(
                e.is_instance_of::<js_sys::TypeError>(),
                "not a TypeError: {}",
                message(&e)
            );
            assert!(
                message(&e).starts_with(prefix),
                "{:?} does not start with {prefix:?}",
                message(&e)
            );
        }
    }
}

/// The numbers of a JS array or typed array.
pub fn numbers(value: &JsValue) -> Vec<f64> {
    if js_sys::Array::is_array(value) {
        js_sys::Array::from(value)
            .iter()
            .map(|v| v.as_f64().expect("a number"))
            .collect()
    } else {
        js_sys::Float64Array::new(value).to_vec()
    }
}

/// A numeric property of a JS object.
pub fn get(value: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(value, &JsValue::from_str(key)).expect("a property")
}

#[track_caller]
pub fn close(a: &[f64], b: &[f64], tolerance: f64) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tolerance, "{a:?} vs {b:?}");
    }
}
