//! The scratch area: where per-call results are written for JS to read
//! through one cached `Float64Array` view (renewed after memory growth).

use std::cell::UnsafeCell;

use wasm_bindgen::prelude::*;

/// Numbers the scratch area holds (the largest per-call result is a 4×4
/// matrix plus a few numbers).
pub const SCRATCH_LENGTH: usize = 32;

struct Scratch(UnsafeCell<[f64; SCRATCH_LENGTH]>);

// SAFETY: wasm32 without threads runs one call at a time; the area is only
// written by the export running now and read by JS after it returns.
unsafe impl Sync for Scratch {}

static SCRATCH: Scratch = Scratch(UnsafeCell::new([0.0; SCRATCH_LENGTH]));

/// Writes `values` at the start of the scratch area.
#[inline(always)]
pub fn write(values: &[f64]) {
    // SAFETY: see `Scratch`; no reference into the area outlives this call.
    let area = unsafe { &mut *SCRATCH.0.get() };
    area[..values.len()].copy_from_slice(values);
}

/// The byte address of the scratch area in wasm memory.
#[wasm_bindgen]
pub fn scratch_address() -> usize {
    SCRATCH.0.get() as usize
}

/// How many numbers the scratch area holds.
#[wasm_bindgen]
pub fn scratch_length() -> usize {
    SCRATCH_LENGTH
}
