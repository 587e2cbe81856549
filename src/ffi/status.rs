//! Status codes and the error of the last failed call.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use crate::{Error, ErrorClass};

/// Returned by an export that succeeded.
pub const DONE: u32 = 0;
/// Returned by an export that failed; the error waits in [`LAST`].
pub const FAILED: u32 = 1;

thread_local! {
    static LAST: RefCell<Option<Error>> = const { RefCell::new(None) };
}

/// Keeps `error` for the JS layer and returns [`FAILED`].
#[cold]
pub fn fail(error: Error) -> u32 {
    LAST.with(|last| *last.borrow_mut() = Some(error));
    FAILED
}

/// [`DONE`] or the stored error's [`FAILED`].
#[inline(always)]
pub fn status(result: Result<(), Error>) -> u32 {
    match result {
        Ok(()) => DONE,
        Err(e) => fail(e),
    }
}

fn with_last<T>(f: impl FnOnce(&Error) -> T, none: T) -> T {
    LAST.with(|last| last.borrow().as_ref().map_or(none, f))
}

/// The message of the last error (without the JS function's name).
#[wasm_bindgen]
pub fn error_message() -> String {
    with_last(|e| e.to_string(), String::new())
}

/// The stable code of the last error, e.g. `"not-orthogonal"`.
#[wasm_bindgen]
pub fn error_code() -> String {
    with_last(|e| e.code().to_owned(), String::new())
}

/// 1 when the last error is a `RangeError`, 0 for a `TypeError`.
#[wasm_bindgen]
pub fn error_is_range() -> u32 {
    with_last(|e| u32::from(e.class() == ErrorClass::Range), 0)
}

/// The batch element of the last error, or −1.
#[wasm_bindgen]
pub fn error_index() -> f64 {
    with_last(|e| e.index().map_or(-1.0, |i| i as f64), -1.0)
}

/// Numbers the last error's batch element from `first`: JS ran the batch on
/// a chunk whose first element is element `first` of the whole array, so
/// the chunk's element i is the array's element `first + i`.
#[wasm_bindgen]
pub fn shift_error_index(first: usize) {
    LAST.with(|last| {
        if let Some(Error::AtIndex { index, .. }) = last.borrow_mut().as_mut() {
            *index += first;
        }
    });
}
