//! wasm-bindgen tests (headless Node) of wasm memory as JS uses it
//! (`rotations::ffi::memory`): the workspace typed arrays are copied into,
//! the blocks of `WasmArray`s (allocate, release, wasm_array_allocate), and
//! the result buffer for outputs whose size only the core knows.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::fitting::random_quaternions;
use rotations::ffi::memory::{
    allocate, chunk_block, chunk_block_bytes, put_groups, release, wasm_array_allocate, workspace,
};
use rotations::ffi::status::error_code;
use rotations::{QuaternionOrder, RandomRotations};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn the_workspace_is_aligned_reused_and_grown() {
    let small = workspace(64);
    assert_ne!(small, 0);
    assert_eq!(small % 8, 0);
    assert_eq!(workspace(0) % 8, 0);
    assert_eq!(
        workspace(8),
        workspace(64),
        "a smaller request reuses the workspace"
    );
    let big = workspace(1 << 20);
    assert_ne!(big, 0);
    assert_eq!(big % 8, 0);
    // All of it is usable.
    write(big, &vec![1.5f64; 1 << 17]);
    assert_eq!(read::<f64>(big + (1 << 20) - 8, 1), [1.5]);
    assert_eq!(workspace(64), big, "never shrunk");
    // More than wasm32 can hold: 0, with the error kept.
    assert_eq!(workspace(usize::MAX), 0);
    assert_eq!(error_code(), "out-of-memory");
    assert_ne!(workspace(64), 0, "still usable afterwards");
}

#[wasm_bindgen_test]
fn blocks_are_zeroed_aligned_disjoint_and_released() {
    assert_eq!(allocate(0), 8, "an empty block owns nothing");
    release(8, 0);
    release(0, 64);
    let a = allocate(80);
    let b = allocate(80);
    assert!(a != 0 && b != 0);
    assert_eq!((a % 8, b % 8), (0, 0));
    assert!(a + 80 <= b || b + 80 <= a, "disjoint");
    assert_eq!(read::<f64>(a, 10), [0.0; 10]);
    write(a, &[7.0f64; 10]);
    assert_eq!(read::<f64>(b, 10), [0.0; 10]);
    release(a, 80);
    let c = allocate(80);
    assert_eq!(read::<f64>(c, 10), [0.0; 10], "zeroed again after reuse");
    release(b, 80);
    release(c, 80);
    assert_eq!(allocate(0x8000_0000), 0);
    let e = kept();
    assert_eq!((e.code.as_str(), e.range), ("out-of-memory", true));
}

#[wasm_bindgen_test]
fn wasm_array_blocks() {
    let f64s = wasm_array_allocate(12.0, 0);
    assert!(f64s != 0 && f64s % 8 == 0);
    assert_eq!(read::<f64>(f64s, 12), [0.0; 12]);
    let f32s = wasm_array_allocate(12.0, 1);
    assert!(f32s != 0 && f32s % 8 == 0);
    assert_eq!(read::<f32>(f32s, 12), [0.0f32; 12]);
    release(f64s, 96);
    release(f32s, 48);
    assert_eq!(wasm_array_allocate(0.0, 0), 8);
    assert_eq!(wasm_array_allocate(268435457.0, 0), 0);
    assert_eq!(
        kept(),
        Kept {
            message: "length = 268435457 is outside [0, 268435456]; give a value in that range"
                .to_owned(),
            code: "out-of-range".to_owned(),
            range: true,
            index: None
        }
    );
    assert_eq!(wasm_array_allocate(2.5, 0), 0);
    assert_eq!(
        kept(),
        Kept {
            message: "length is 2.5; give a whole number".to_owned(),
            code: "not-whole-number".to_owned(),
            range: true,
            index: None
        }
    );
}

#[wasm_bindgen_test]
fn the_result_buffer_holds_variable_size_results() {
    done(random_quaternions(3.0, 42.0));
    let first = result();
    assert_eq!(first.len(), 12);
    let expected: Vec<f64> = RandomRotations::new(42)
        .take(3)
        .flat_map(|r| r.to_quaternion_array(QuaternionOrder::Xyzw))
        .collect();
    assert_eq!(first, expected);
    done(random_quaternions(0.0, 1.0));
    assert_eq!(result(), Vec::<f64>::new());
    done(put_groups(5, (0..100).map(|i| [f64::from(i)])));
    assert_eq!(
        result(),
        [0.0, 1.0, 2.0, 3.0, 4.0],
        "exactly `count` groups"
    );
    done(put_groups(
        2,
        [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]].into_iter(),
    ));
    assert_eq!(
        result(),
        [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        "groups copied whole, in order"
    );
    done(random_quaternions(1000.0, 7.0));
    let many = result();
    assert_eq!(many.len(), 4000);
    assert_eq!(
        &many[..4],
        RandomRotations::new(7)
            .next()
            .unwrap()
            .to_quaternion_array(QuaternionOrder::Xyzw)
    );
}

#[wasm_bindgen_test]
fn the_chunk_block_is_fixed_aligned_and_apart() {
    let (block, bytes) = (chunk_block(), chunk_block_bytes());
    assert_ne!(block, 0);
    assert_eq!(block % 8, 0);
    assert!(
        bytes >= 16384,
        "room for chunks of hundreds of elements: {bytes}"
    );
    // All of it is usable, and it is the same block on every call.
    write(block, &vec![2.5f64; bytes / 8]);
    assert_eq!(read::<f64>(block + bytes - 8, 1), [2.5]);
    assert_eq!(chunk_block(), block);
    // It is static memory: apart from the workspace and allocated blocks,
    // which can grow without moving it.
    let w = workspace(1 << 20);
    let b = allocate(1 << 16);
    assert!(w + (1 << 20) <= block || block + bytes <= w);
    assert!(b + (1 << 16) <= block || block + bytes <= b);
    assert_eq!(chunk_block(), block);
    assert_eq!(read::<f64>(block, 1), [2.5]);
    release(b, 1 << 16);
}
