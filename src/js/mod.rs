//! The JavaScript layer (wasm-bindgen). It turns JS values into core types,
//! calls the core, and turns the results back into JS values; it never
//! computes a rotation itself. Errors become `TypeError` or `RangeError`
//! whose message starts with the JS function's name.

mod batch;
mod error;
mod fitting;
mod rotation;
mod sequence;
mod slerp;
mod spline;
mod types;
mod values;
mod wasm_array;

pub use batch::{compose_quaternions, convert, rotate_vectors, slerp_quaternions};
pub use fitting::{align_vectors, random_quaternions};
pub use rotation::JsRotation;
pub use sequence::{continuous_quaternions, unwrap_euler_angles_js};
pub use slerp::JsSlerp;
pub use spline::JsRotationSpline;
pub use wasm_array::{
    compose_quaternions_into, convert_into, rotate_vectors_into, slerp_quaternions_into,
    JsWasmArray,
};
