//! Wasm memory that JS reads and writes: the workspace that typed-array
//! arguments are copied into (grown when needed, never shrunk, so steady use
//! allocates nothing), blocks owned by `WasmArray`s, and the result buffer
//! for outputs whose size only the core knows.

use std::alloc::{alloc_zeroed, dealloc, Layout};
use std::cell::RefCell;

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

fn out_of_memory(bytes: usize) -> Error {
    Error::OutOfMemory { bytes }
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
/// owns nothing.
#[wasm_bindgen]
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
    fail(out_of_memory(bytes as usize));
    0
}

/// A zeroed block for a `WasmArray` of `length` numbers (a whole number in
/// [0, 2²⁸]) of 8 bytes (`single` 0) or 4 bytes (`single` 1), or 0 (error kept).
#[wasm_bindgen]
pub fn wasm_array_allocate(length: f64, single: u32) -> usize {
    match super::fitting::whole_number("length", length, 268435456.0) {
        Ok(n) => allocate(n as usize * if single != 0 { 4 } else { 8 }),
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// The global allocator of the wasm build: a small one in place of std's
/// dlmalloc, which is about 8 KB of wasm, over a tenth of the binary's code
/// after the kernels. Power-of-two size classes (16 B to 32 KiB) on free
/// lists, and larger blocks in 4 KiB granules on an address-ordered free
/// list whose neighbours merge; new memory comes from a bump pointer that
/// `memory.grow` extends. Freed memory is reused, so steady use (the
/// workspace, WasmArrays made and released) keeps memory flat. wasm32
/// without threads runs one call at a time, so nothing here is shared.
mod heap {
    use std::alloc::{GlobalAlloc, Layout};
    use std::cell::UnsafeCell;
    use std::ptr::null_mut;

    const PAGE: usize = 65536;
    /// Every block is aligned to this (and larger alignments to themselves).
    const MIN: usize = 16;
    /// Small blocks: classes 16 B << k for k < CLASSES.
    const CLASSES: usize = 12;
    const SMALL_MAX: usize = MIN << (CLASSES - 1);
    /// Large blocks are whole granules.
    const GRANULE: usize = 4096;

    struct State {
        /// Next free address of the bump region, and its end.
        top: usize,
        end: usize,
        /// Memory at or above this address has never been handed out (zero).
        fresh: usize,
        /// Heads of the small free lists (each free block holds the next).
        small: [usize; CLASSES],
        /// The first free large block: each holds its size and the next
        /// (higher) free block.
        large: usize,
    }

    struct Heap(UnsafeCell<State>);

    // SAFETY: wasm32 without threads: one call at a time.
    unsafe impl Sync for Heap {}

    #[global_allocator]
    static HEAP: Heap = Heap(UnsafeCell::new(State {
        top: 0,
        end: 0,
        fresh: 0,
        small: [0; CLASSES],
        large: 0,
    }));

    /// The block size of a layout and, for small blocks, its class.
    fn block(layout: Layout) -> (usize, Option<usize>) {
        let size = layout.size().max(layout.align()).max(MIN);
        if size <= SMALL_MAX && layout.align() <= MIN {
            let rounded = size.next_power_of_two();
            (
                rounded,
                Some(rounded.trailing_zeros() as usize - MIN.trailing_zeros() as usize),
            )
        } else {
            (size.div_ceil(GRANULE).saturating_mul(GRANULE), None)
        }
    }

    unsafe fn read(address: usize, word: usize) -> usize {
        *(address as *const usize).add(word)
    }

    unsafe fn write(address: usize, word: usize, value: usize) {
        *(address as *mut usize).add(word) = value;
    }

    impl State {
        /// `size` bytes from the bump region aligned to `align`, growing memory.
        unsafe fn bump(&mut self, size: usize, align: usize) -> usize {
            let start = self.top.next_multiple_of(align);
            let Some(stop) = start.checked_add(size) else {
                return 0;
            };
            if stop > self.end {
                let pages = (stop - self.end).div_ceil(PAGE);
                let old = core::arch::wasm32::memory_grow(0, pages);
                if old == usize::MAX {
                    return 0;
                }
                let base = old * PAGE;
                if base != self.end {
                    // Not contiguous (first use): start over at the new pages.
                    self.top = base;
                    self.end = base + pages * PAGE;
                    self.fresh = self.fresh.max(base);
                    return self.bump(size, align);
                }
                self.end += pages * PAGE;
            }
            self.top = stop;
            start
        }

        /// A free large block of `size` bytes (first fit, split), if any.
        unsafe fn take_large(&mut self, size: usize) -> usize {
            let (mut previous, mut current) = (0, self.large);
            while current != 0 {
                let (length, next) = (read(current, 0), read(current, 1));
                if length >= size {
                    let rest = if length > size {
                        let rest = current + size;
                        write(rest, 0, length - size);
                        write(rest, 1, next);
                        rest
                    } else {
                        next
                    };
                    if previous == 0 {
                        self.large = rest;
                    } else {
                        write(previous, 1, rest);
                    }
                    return current;
                }
                previous = current;
                current = next;
            }
            0
        }

        /// Frees a large block, merging it with free neighbours; a free
        /// block that ends at the bump pointer goes back to the bump region.
        unsafe fn free_large(&mut self, address: usize, size: usize) {
            let (mut previous, mut next) = (0, self.large);
            while next != 0 && next < address {
                previous = next;
                next = read(next, 1);
            }
            let (mut start, mut length) = (address, size);
            if next != 0 && address + size == next {
                length += read(next, 0);
                next = read(next, 1);
            }
            if previous != 0 && previous + read(previous, 0) == address {
                start = previous;
                length += read(previous, 0);
                previous = self.before(previous);
            }
            if start + length == self.top {
                self.top = start;
                self.link(previous, next);
                return;
            }
            write(start, 0, length);
            write(start, 1, next);
            self.link(previous, start);
        }

        /// The free large block before `block` (0 if it is the first).
        unsafe fn before(&self, block: usize) -> usize {
            let (mut previous, mut current) = (0, self.large);
            while current != 0 && current != block {
                previous = current;
                current = read(current, 1);
            }
            previous
        }

        unsafe fn link(&mut self, previous: usize, next: usize) {
            if previous == 0 {
                self.large = next;
            } else {
                write(previous, 1, next);
            }
        }

        unsafe fn allocate(&mut self, layout: Layout) -> usize {
            let (size, class) = block(layout);
            let align = layout.align().max(MIN);
            match class {
                Some(k) => {
                    let head = self.small[k];
                    if head != 0 {
                        self.small[k] = read(head, 0);
                        return head;
                    }
                    self.bump(size, align)
                }
                None => {
                    // Free large blocks are MIN-aligned (all sizes are
                    // multiples of it); rarer alignments get new memory.
                    if align == MIN {
                        let reused = self.take_large(size);
                        if reused != 0 {
                            return reused;
                        }
                    }
                    self.bump(size, align)
                }
            }
        }

        unsafe fn release(&mut self, address: usize, layout: Layout) {
            match block(layout) {
                (_, Some(k)) => {
                    write(address, 0, self.small[k]);
                    self.small[k] = address;
                }
                (size, None) => self.free_large(address, size),
            }
        }
    }

    // Out of line: inlined into every allocation site it would cost more
    // than it saves.
    unsafe impl GlobalAlloc for Heap {
        #[inline(never)]
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            let state = &mut *self.0.get();
            let address = state.allocate(layout);
            state.fresh = state.fresh.max(address + block(layout).0);
            address as *mut u8
        }

        #[inline(never)]
        unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
            let state = &mut *self.0.get();
            let fresh = state.fresh;
            let address = state.allocate(layout);
            if address == 0 {
                return null_mut();
            }
            // Memory never handed out is still zero (as memory.grow made it).
            if address < fresh {
                let dirty = (fresh - address).min(layout.size());
                std::ptr::write_bytes(address as *mut u8, 0, dirty);
            }
            state.fresh = fresh.max(address + block(layout).0);
            address as *mut u8
        }

        #[inline(never)]
        unsafe fn dealloc(&self, address: *mut u8, layout: Layout) {
            (*self.0.get()).release(address as usize, layout);
        }

        #[inline(never)]
        unsafe fn realloc(&self, address: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            let new_layout = Layout::from_size_align_unchecked(new_size, layout.align());
            if block(layout) == block(new_layout) {
                return address;
            }
            let new = self.alloc(new_layout);
            if !new.is_null() {
                std::ptr::copy_nonoverlapping(address, new, layout.size().min(new_size));
                self.dealloc(address, layout);
            }
            new
        }
    }
}
