//! Helpers shared by the wasm-bindgen tests (tests/js_*.rs) of the wasm
//! export surface (`rotations::ffi`): the scratch area, the kept error, the
//! result buffer, and blocks of wasm memory written and read as JS does.
#![allow(dead_code)]

use rotations::ffi::codes::{parse_format, parse_sequence};
use rotations::ffi::memory::workspace;
use rotations::ffi::scratch::{scratch_address, scratch_length};
use rotations::ffi::status::{
    error_code, error_index, error_is_range, error_message, DONE, FAILED,
};
use rotations::EulerSequence;

/// The scratch area as JS's cached `Float64Array` sees it.
pub fn scratch() -> Vec<f64> {
    // SAFETY: the scratch area is `scratch_length()` f64s at `scratch_address()`.
    unsafe { std::slice::from_raw_parts(scratch_address() as *const f64, scratch_length()) }
        .to_vec()
}

/// The first `n` numbers of the scratch area.
pub fn scratch_n(n: usize) -> Vec<f64> {
    scratch()[..n].to_vec()
}

/// The numbers of the result buffer (address and length in scratch[0..2]).
pub fn result() -> Vec<f64> {
    let s = scratch();
    let (address, length) = (s[0] as usize, s[1] as usize);
    assert_eq!(address % 8, 0, "the result buffer is aligned for f64");
    // SAFETY: the core wrote `length` f64s at `address`, kept until the next call.
    unsafe { std::slice::from_raw_parts(address as *const f64, length) }.to_vec()
}

/// The error the last failed call kept, as the TypeScript layer fetches it.
#[derive(Debug, PartialEq)]
pub struct Kept {
    pub message: String,
    pub code: String,
    pub range: bool,
    pub index: Option<usize>,
}

/// The kept error now.
pub fn kept() -> Kept {
    let index = error_index();
    Kept {
        message: error_message(),
        code: error_code(),
        range: match error_is_range() {
            0 => false,
            1 => true,
            other => panic!("error_is_range() is {other}"),
        },
        index: if index < 0.0 {
            assert_eq!(index, -1.0);
            None
        } else {
            Some(index as usize)
        },
    }
}

/// Asserts that `status` is FAILED and the kept error is a TypeError with
/// this message and code, and no index.
#[track_caller]
pub fn type_error(status: u32, message: &str, code: &str) {
    failed(status, message, code, false, None);
}

/// As [`type_error`], for a RangeError.
#[track_caller]
pub fn range_error(status: u32, message: &str, code: &str) {
    failed(status, message, code, true, None);
}

/// Asserts that `status` is FAILED and the kept error is exactly this.
#[track_caller]
pub fn failed(status: u32, message: &str, code: &str, range: bool, index: Option<usize>) {
    assert_eq!(status, FAILED, "expected a failure: {message}");
    assert_eq!(
        kept(),
        Kept {
            message: message.to_owned(),
            code: code.to_owned(),
            range,
            index,
        }
    );
}

/// Asserts that `status` is DONE.
#[track_caller]
pub fn done(status: u32) {
    assert_eq!(status, DONE, "failed: {:?}", kept());
}

#[track_caller]
pub fn close(a: &[f64], b: &[f64], tolerance: f64) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tolerance, "{a:?} vs {b:?}");
    }
}

/// The code of a sequence name (which must parse).
pub fn sequence_code(name: &str) -> u32 {
    let code = parse_sequence(name);
    assert!(code >= 0, "{name}: {:?}", kept());
    code as u32
}

/// The code of a format name (which must parse).
pub fn format_code(name: &str) -> u32 {
    let code = parse_format(name);
    assert!(code >= 0, "{name}: {:?}", kept());
    code as u32
}

/// Every batch format name: the six plain ones and `euler-<SEQ>` for all 24.
pub fn format_names() -> Vec<String> {
    let mut names: Vec<String> = [
        "quaternion",
        "quaternion-wxyz",
        "matrix",
        "matrix-column-major",
        "rotation-vector",
        "axis-angle",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    names.extend(EulerSequence::ALL.iter().map(|s| format!("euler-{s}")));
    names
}

/// Numbers of one element type that JS copies into wasm memory.
pub trait Number: Copy + Default + std::fmt::Debug {
    fn wide(self) -> f64;
}
impl Number for f64 {
    fn wide(self) -> f64 {
        self
    }
}
impl Number for f32 {
    fn wide(self) -> f64 {
        f64::from(self)
    }
}

/// A staged batch as batch.ts lays it out in the workspace: each input
/// (8-byte aligned) and then room for the output; the byte addresses.
pub fn stage<T: Number>(inputs: &[&[T]], output_length: usize) -> Vec<usize> {
    let size = std::mem::size_of::<T>();
    let aligned = |n: usize| (n * size).div_ceil(8) * 8;
    let mut offsets = Vec::new();
    let mut total = 0;
    for input in inputs {
        offsets.push(total);
        total += aligned(input.len());
    }
    offsets.push(total);
    total += aligned(output_length);
    let base = workspace(total);
    assert_ne!(base, 0, "{:?}", kept());
    assert_eq!(base % 8, 0);
    for (input, offset) in inputs.iter().zip(&offsets) {
        write(base + offset, input);
    }
    offsets.iter().map(|o| base + o).collect()
}

/// Writes `values` at byte `address` of wasm memory.
pub fn write<T: Number>(address: usize, values: &[T]) {
    // SAFETY: tests write only blocks they got from the core.
    unsafe { std::slice::from_raw_parts_mut(address as *mut T, values.len()) }
        .copy_from_slice(values);
}

/// `length` numbers at byte `address` of wasm memory.
pub fn read<T: Number>(address: usize, length: usize) -> Vec<T> {
    // SAFETY: tests read only blocks they got from the core.
    unsafe { std::slice::from_raw_parts(address as *const T, length) }.to_vec()
}

/// The canonical x, y, z, w of a core rotation.
pub fn xyzw(r: &rotations::Rotation) -> [f64; 4] {
    r.to_quaternion_array(rotations::QuaternionOrder::Xyzw)
}

/// The rotation vector of 4 numbers x, y, z, w.
pub fn rotation_vector_of(q: &[f64]) -> [f64; 3] {
    rotations::Rotation::from_quaternion_array(
        [q[0], q[1], q[2], q[3]],
        rotations::QuaternionOrder::Xyzw,
    )
    .unwrap()
    .to_rotation_vector()
}
