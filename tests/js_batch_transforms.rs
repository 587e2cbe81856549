//! wasm-bindgen tests (headless Node) of the transform formats through the
//! batch exports: their codes (34–37) and strides, and `convert` over numbers
//! staged as batch.ts stages them, both element types, the core's result
//! exactly, and an element's error as JS sees it.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch::{self, ConvertOptions, Format};
use rotations::ffi::batch::{convert_f32, convert_f64};
use rotations::ffi::codes::{self, format_stride, parse_format};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn the_transform_formats_have_their_codes_and_strides() {
    for (name, code, stride) in [
        ("matrix4", 32, 16),
        ("matrix4-column-major", 33, 16),
        ("dual-quaternion", 34, 8),
        ("dual-quaternion-xyzw", 34, 8),
        ("dual-quaternion-wxyz", 35, 8),
        ("exp-coords", 36, 6),
        ("translation-quaternion", 37, 7),
    ] {
        assert_eq!(parse_format(name), code, "{name}");
        assert_eq!(codes::format(code as u32), Format::parse(name).unwrap());
        assert_eq!(format_stride(code as u32), stride, "{name}");
    }
}

#[wasm_bindgen_test]
fn convert_between_transform_formats_is_the_cores() {
    // Three poses x, y, z, qx, qy, qz, qw.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let poses = [
        1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0, //
        -4.0, 0.5, 10.0, 0.0, 0.0, h, h, //
        0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5,
    ];
    let (from, to) = (format_code("translation-quaternion"), format_code("dual-quaternion"));
    let a = stage(&[&poses[..]], 24);
    done(convert_f64(a[0], 21, a[1], 24, from, to, 0, 0, None));
    let expected = batch::convert(
        &poses,
        Format::parse("translation-quaternion").unwrap(),
        Format::parse("dual-quaternion").unwrap(),
        &ConvertOptions::default(),
    )
    .unwrap();
    assert_eq!(read::<f64>(a[1], 24), expected);
    assert_eq!(expected[..8], [0.0, 0.0, 0.0, 1.0, 0.5, 1.0, 1.5, 0.0]);

    let single: Vec<f32> = poses.iter().map(|v| *v as f32).collect();
    let (to, back) = (format_code("exp-coords"), format_code("matrix4-column-major"));
    let a = stage(&[&single[..]], 18);
    done(convert_f32(a[0], 21, a[1], 18, from, to, 0, 0, None));
    let exp: Vec<f32> = read(a[1], 18);
    assert_eq!(
        exp,
        batch::convert(
            &single,
            Format::parse("translation-quaternion").unwrap(),
            Format::parse("exp-coords").unwrap(),
            &ConvertOptions::default()
        )
        .unwrap()
    );
    let b = stage(&[&exp[..]], 48);
    done(convert_f32(b[0], 18, b[1], 48, to, back, 0, 0, None));
    let m: Vec<f32> = read(b[1], 48);
    assert_eq!(m[12..16], [1.0, 2.0, 3.0, 1.0], "the translation is kept");
}

#[wasm_bindgen_test]
fn a_zero_real_part_is_a_range_error_of_its_element() {
    let mut dq = [0.0f64; 16];
    dq[3] = 1.0; // element 0: the identity; element 1: all zeros
    let a = stage(&[&dq[..]], 14);
    let (from, to) = (format_code("dual-quaternion"), format_code("translation-quaternion"));
    failed(
        convert_f64(a[0], 16, a[1], 14, from, to, 0, 0, None),
        "element 1: the real part of the dual quaternion (its first 4 numbers, the rotation) is zero, \
         so it holds no rotation; give a non-zero real part (it is normalised), such as 0, 0, 0, 1 \
         (x, y, z, w) for no rotation",
        "zero-length",
        true,
        Some(1),
    );
    assert_eq!(read::<f64>(a[1], 7), [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
}
