//! Wasm memory that JS reads and writes: the chunk block that typed-array
//! batches stream through, the workspace that whole typed arrays are copied
//! into (grown when needed, never shrunk, so steady use allocates nothing),
//! blocks owned by `WasmArray`s, and the result buffer for outputs whose size
//! only the core knows.

use std::alloc::{alloc_zeroed, dealloc, Layout};
use std::cell::{RefCell, UnsafeCell};

use wasm_bindgen::prelude::*;

use super::scratch::write;
use super::status::{fail, DONE};
use crate::Error;

/// Every block here is aligned for `f64`.
const ALIGN: usize = 8;

thread_local! {
    static WORKSPACE: RefCell<Vec<u64>> = const { RefCell::new(Vec::new()) };
    static RESULT: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

/// Bytes of the chunk block: small enough to stay in the first-level cache
/// with the kernel's data, large enough that a call per chunk costs little.
pub const CHUNK_BLOCK_BYTES: usize = 65536;

/// The chunk block: a fixed part of the module's static memory, so using it
/// never grows wasm memory (views of wasm memory JS holds stay valid).
#[repr(C, align(8))]
struct ChunkBlock(UnsafeCell<[u8; CHUNK_BLOCK_BYTES]>);

// SAFETY: wasm32 without atomics runs one thread; JS is its only user.
unsafe impl Sync for ChunkBlock {}

static CHUNK_BLOCK: ChunkBlock = ChunkBlock(UnsafeCell::new([0; CHUNK_BLOCK_BYTES]));

/// The address of the chunk block (8-aligned, [`CHUNK_BLOCK_BYTES`] long),
/// through which batch.ts streams typed arrays a chunk at a time.
#[wasm_bindgen]
pub fn chunk_block() -> usize {
    CHUNK_BLOCK.0.get() as usize
}

/// The length in bytes of the [`chunk_block`].
#[wasm_bindgen]
pub fn chunk_block_bytes() -> usize {
    CHUNK_BLOCK_BYTES
}

fn out_of_memory(bytes: usize) -> Error {
    Error::OutOfMemory {
        bytes: bytes as u64,
    }
}

/// The address of a workspace of at least `bytes` bytes (its old contents
/// are not kept), or 0 when memory cannot hold it (error kept). The
/// address stays valid until the next call of `workspace`.
#[wasm_bindgen]
pub fn workspace(bytes: usize) -> usize {
    WORKSPACE.with(|w| {
        let mut w = w.borrow_mut();
        let words = bytes.div_ceil(ALIGN).max(1);
        if w.len() < words {
            w.clear();
            if w.try_reserve_exact(words).is_err() {
                fail(out_of_memory(bytes));
                return 0;
            }
            w.resize(words, 0);
        }
        w.as_mut_ptr() as usize
    })
}

/// A zeroed block of `bytes` bytes for a `WasmArray`, or 0 when memory
/// cannot hold it (error kept). An empty block has a non-zero address and
/// owns nothing. (JS reaches it through [`wasm_array_allocate`].)
pub fn allocate(bytes: usize) -> usize {
    if bytes == 0 {
        return ALIGN;
    }
    let Ok(layout) = Layout::from_size_align(bytes, ALIGN) else {
        fail(out_of_memory(bytes));
        return 0;
    };
    // SAFETY: the layout has a non-zero size.
    let address = unsafe { alloc_zeroed(layout) } as usize;
    if address == 0 {
        fail(out_of_memory(bytes));
    }
    address
}

/// Frees a block from [`allocate`] (of the same size). JS calls it once per
/// block.
#[wasm_bindgen]
pub fn release(address: usize, bytes: usize) {
    if bytes == 0 || address == 0 {
        return;
    }
    if let Ok(layout) = Layout::from_size_align(bytes, ALIGN) {
        // SAFETY: `address` came from `allocate(bytes)` and is freed once.
        unsafe { dealloc(address as *mut u8, layout) };
    }
}

/// Numbers of a block JS filled, read-only.
///
/// # Safety
/// `address` must be an 8-aligned block (or the empty block) of at least
/// `length` values of `T`, written by JS, not written while the slice lives.
pub unsafe fn numbers<'a, T>(address: usize, length: usize) -> &'a [T] {
    std::slice::from_raw_parts(address as *const T, length)
}

/// Numbers of a block for the core to write.
///
/// # Safety
/// As [`numbers`], and no other slice of the block may live meanwhile.
pub unsafe fn numbers_mut<'a, T>(address: usize, length: usize) -> &'a mut [T] {
    std::slice::from_raw_parts_mut(address as *mut T, length)
}

/// Keeps `count` groups of `N` numbers from `groups` in the result buffer
/// and writes its address and length (in numbers) to the scratch area (JS
/// copies them out before its next call). Groups are copied whole, with no
/// flattening iterator: that machinery cost about 1 KB of wasm per caller.
pub fn put_groups<const N: usize>(count: usize, groups: impl Iterator<Item = [f64; N]>) -> u32 {
    RESULT.with(|r| {
        let mut r = r.borrow_mut();
        r.clear();
        let length = count.saturating_mul(N);
        if r.try_reserve(length).is_err() {
            return fail(out_of_memory(length.saturating_mul(8)));
        }
        for group in groups.take(count) {
            r.extend_from_slice(&group);
        }
        write(&[r.as_ptr() as usize as f64, r.len() as f64]);
        DONE
    })
}

/// Keeps the error of an allocation of `bytes` that cannot be made (more
/// than wasm32's 4 GiB, found by JS before any call) and returns 0.
#[wasm_bindgen]
pub fn out_of_memory_error(bytes: f64) -> usize {
    // (f64 → u64 keeps every whole number of bytes JS can name.)
    fail(Error::OutOfMemory {
        bytes: bytes as u64,
    });
    0
}

/// A zeroed block for a `WasmArray` of `length` numbers (a whole number in
/// [0, 2²⁸]) of 8 bytes (`single` 0) or 4 bytes (`single` 1), or 0 (error kept).
#[wasm_bindgen]
pub fn wasm_array_allocate(length: f64, single: u32) -> usize {
    match super::numbers::whole_number("length", length, 268435456.0) {
        Ok(n) => allocate(n as usize * if single != 0 { 4 } else { 8 }),
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// The global allocator of the wasm build: talc, a well-kept allocator made
/// for WebAssembly, in place of std's dlmalloc (about 8 KB of wasm, over a
/// tenth of the binary's code after the kernels).
#[cfg(all(target_family = "wasm", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
