//! wasm-bindgen tests (headless Node) of the modified Rodrigues and
//! Rodrigues (Gibbs) exports (`rotations::ffi::rodrigues`) and of the batch
//! formats `"modified-rodrigues"` (code 6) and `"rodrigues"` (code 7).
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch::{self, ConvertOptions, Format};
use rotations::ffi::batch::{convert_f32, convert_f64};
use rotations::ffi::codes::{format_stride, parse_format};
use rotations::ffi::rodrigues::*;
use rotations::{AngleUnit, QuaternionOrder, Rotation};
use std::f64::consts::PI;
use wasm_bindgen_test::wasm_bindgen_test;

fn xyzw(r: &Rotation) -> [f64; 4] {
    r.to_quaternion_array(QuaternionOrder::Xyzw)
}

#[wasm_bindgen_test]
fn the_formats_have_their_reserved_codes() {
    assert_eq!(parse_format("modified-rodrigues"), 6);
    assert_eq!(parse_format("rodrigues"), 7);
    assert_eq!((format_stride(6), format_stride(7)), (3, 3));
}

#[wasm_bindgen_test]
fn modified_rodrigues_round_trip_as_the_core() {
    let t = (PI / 8.0).tan();
    done(rotation_from_modified_rodrigues(0.0, 0.0, t));
    let core = Rotation::from_modified_rodrigues([0.0, 0.0, t]).unwrap();
    assert_eq!(scratch_n(4), xyzw(&core));
    close(
        &scratch_n(4),
        &[0.0, 0.0, (PI / 4.0).sin(), (PI / 4.0).cos()],
        2.3e-16,
    );
    // the shadow set
    done(rotation_from_modified_rodrigues(0.0, 0.0, -1.0 / t));
    close(&scratch_n(4), &xyzw(&core), 2.3e-16);
    let q = xyzw(&core);
    rotation_to_modified_rodrigues(q[0], q[1], q[2], q[3]);
    assert_eq!(scratch_n(3), core.to_modified_rodrigues());
    close(&scratch_n(3), &[0.0, 0.0, t], 1e-16);
    // huge shadow: no overflow
    done(rotation_from_modified_rodrigues(f64::MAX, 0.0, 0.0));
    assert_eq!(scratch_n(4), [-2.0 / f64::MAX, 0.0, 0.0, 1.0]);
    done(rotation_from_modified_rodrigues(
        f64::MAX,
        f64::MAX,
        -f64::MAX,
    ));
    let x = 2.0 / 3.0 / f64::MAX; // 2p/|p|²
    close(&scratch_n(4), &[-x, -x, x, 1.0], 1e-323);
}

#[wasm_bindgen_test]
fn rodrigues_round_trip_as_the_core() {
    done(rotation_from_rodrigues(1.0, 0.0, 0.0));
    let core = Rotation::from_rodrigues([1.0, 0.0, 0.0]).unwrap();
    assert_eq!(scratch_n(4), xyzw(&core));
    let q = xyzw(&core);
    done(rotation_to_rodrigues(q[0], q[1], q[2], q[3]));
    close(&scratch_n(3), &[1.0, 0.0, 0.0], 2.3e-16);
    done(rotation_from_rodrigues(0.0, 1e300, 0.0));
    close(&scratch_n(4), &[0.0, 1.0, 0.0, 1e-300], 1e-315);
}

#[wasm_bindgen_test]
fn errors_are_kept_with_class_and_code() {
    range_error(
        rotation_to_rodrigues(0.0, 1.0, 0.0, 0.0),
        "a half turn (180°) has no finite Rodrigues vector (axis·tan(θ/2) is infinite); \
         use a rotation vector or modified Rodrigues parameters",
        "half-turn",
    );
    assert_eq!(rotation_to_rodrigues(0.0, 0.0, 1.0, 1e-310), 1);
    assert_eq!(kept().code, "half-turn");
    assert!(kept()
        .message
        .starts_with("a rotation 2.0e-310 rad from a half turn"));
    range_error(
        rotation_from_modified_rodrigues(0.0, f64::NAN, 0.0),
        "modified Rodrigues parameters[1] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        rotation_from_rodrigues(0.0, 0.0, f64::INFINITY),
        "Rodrigues vector[2] is Infinity; every number must be finite",
        "non-finite",
    );
}

#[wasm_bindgen_test]
fn batch_rodrigues_of_a_half_turn_names_the_element() {
    let q = [
        0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.6, 0.8, 1.0, 0.0, 0.0, 0.0,
    ];
    let a = stage(&[&q[..]], 9);
    let status = convert_f64(a[0], 12, a[1], 9, 0, 7, 0, 0, None);
    failed(
        status,
        "element 2: a half turn (180°) has no finite Rodrigues vector (axis·tan(θ/2) is infinite); \
         use a rotation vector or modified Rodrigues parameters",
        "half-turn",
        true,
        Some(2),
    );
    let a = stage(&[&q[..]], 9);
    done(convert_f64(a[0], 12, a[1], 9, 0, 6, 0, 0, None));
    let p: Vec<f64> = read(a[1], 9);
    close(
        &p,
        &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0 / 3.0, 1.0, 0.0, 0.0],
        1e-16,
    );
    // and back, from MRP to Gibbs for the first two
    let b = stage(&[&p[..6]], 6);
    done(convert_f64(b[0], 6, b[1], 6, 6, 7, 0, 0, None));
    close(
        &read::<f64>(b[1], 6),
        &[0.0, 0.0, 0.0, 0.0, 0.0, 0.75],
        2.3e-16,
    );
}

/// `convert` through the export, as batch.ts calls it (no matrix options).
fn convert_through_export<T: Number + 'static>(
    input: &[T],
    from: u32,
    to: u32,
    degrees: u32,
) -> Vec<T> {
    let out_length = input.len() / format_stride(from) * format_stride(to);
    let a = stage(&[input], out_length);
    let run = if std::mem::size_of::<T>() == 4 {
        convert_f32
    } else {
        convert_f64
    };
    done(run(
        a[0],
        input.len(),
        a[1],
        out_length,
        from,
        to,
        degrees,
        0,
        None,
    ));
    read(a[1], out_length)
}

#[wasm_bindgen_test]
fn every_format_pair_with_a_new_format_is_the_core_for_both_element_types() {
    let mut names = format_names();
    names.extend(["modified-rodrigues".to_owned(), "rodrigues".to_owned()]);
    let rotations: Vec<Rotation> = (0..5)
        .map(|i| {
            let t = f64::from(i);
            Rotation::from_rotation_vector([0.4 * t - 0.9, 0.3, -0.2 * t]).unwrap()
        })
        .collect();
    for (unit, degrees) in [(AngleUnit::Radians, 0), (AngleUnit::Degrees, 1)] {
        let options = ConvertOptions {
            unit,
            ..ConvertOptions::default()
        };
        for from_name in &names {
            let from = Format::parse(from_name).unwrap();
            let mut input = vec![0.0; from.stride() * rotations.len()];
            for (r, chunk) in rotations.iter().zip(input.chunks_mut(from.stride())) {
                from.write(r, &options, chunk).unwrap();
            }
            for to_name in &names {
                if !from_name.ends_with("rodrigues") && !to_name.ends_with("rodrigues") {
                    continue;
                }
                let to = Format::parse(to_name).unwrap();
                let (f, t) = (format_code(from_name), format_code(to_name));
                let wide = convert_through_export(&input, f, t, degrees);
                assert_eq!(
                    wide,
                    batch::convert(&input, from, to, &options).unwrap(),
                    "{from_name} -> {to_name}"
                );
                for (got, want) in wide.chunks(to.stride()).zip(&rotations) {
                    let got = to.read(got, &options).unwrap();
                    assert!(got.angle_to(want) < 1e-14, "{from_name} -> {to_name}");
                }
                let narrow_input: Vec<f32> = input.iter().map(|v| *v as f32).collect();
                let narrow = convert_through_export(&narrow_input, f, t, degrees);
                assert_eq!(
                    narrow,
                    batch::convert(&narrow_input, from, to, &options).unwrap(),
                    "{from_name} -> {to_name} f32"
                );
            }
        }
    }
}
