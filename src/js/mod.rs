//! The JavaScript layer (wasm-bindgen). It turns JS values into core types,
//! calls the core, and turns the results back into JS values; it never
//! computes a rotation itself. Errors become `TypeError` or `RangeError`
//! whose message starts with the JS function's name.

mod batch;
mod error;
mod rotation;
mod slerp;
mod types;
mod values;

pub use batch::{compose_quaternions, convert, rotate_vectors, slerp_quaternions};
pub use rotation::JsRotation;
pub use slerp::JsSlerp;
