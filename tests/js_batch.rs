//! wasm-bindgen tests (headless Node) of the batch exports
//! (`rotations::ffi::batch`) over numbers staged in the workspace as
//! batch.ts stages them: every format pair of convert with both element
//! types, the quaternion operations, and the in-place sequence helpers, each
//! the core's result exactly.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch::{self, ConvertOptions, Format};
use rotations::ffi::batch::*;
use rotations::ffi::codes::format_stride;
use rotations::sequence::{make_quaternions_continuous, unwrap_euler_angles};
use rotations::{AngleUnit, MatrixOptions, QuaternionOrder, Rotation};
use wasm_bindgen_test::wasm_bindgen_test;

fn samples() -> Vec<Rotation> {
    (0..5)
        .map(|i| {
            Rotation::from_rotation_vector([0.4 * i as f64 - 0.9, 0.3, -0.2 * i as f64]).unwrap()
        })
        .collect()
}

fn options(unit: AngleUnit) -> ConvertOptions {
    ConvertOptions {
        unit,
        ..ConvertOptions::default()
    }
}

fn encode(format: Format, rotations: &[Rotation], unit: AngleUnit) -> Vec<f64> {
    let mut out = vec![0.0; format.stride() * rotations.len()];
    for (r, chunk) in rotations.iter().zip(out.chunks_mut(format.stride())) {
        format
            .write(r, &options(unit), chunk)
            .expect("the test rotations have an encoding in every format");
    }
    out
}

fn decode(format: Format, values: &[f64], unit: AngleUnit) -> Vec<Rotation> {
    let options = ConvertOptions {
        unit,
        matrix: MatrixOptions {
            tolerance: 1e-5,
            ..Default::default()
        },
    };
    values
        .chunks(format.stride())
        .map(|c| format.read(c, &options).unwrap())
        .collect()
}

/// `convert` through the export, as batch.ts calls it.
fn convert<T: Number>(
    input: &[T],
    from: &str,
    to: &str,
    degrees: u32,
    orthonormalize: u32,
    tolerance: Option<f64>,
) -> Result<Vec<T>, Kept>
where
    T: 'static,
{
    let (from, to) = (format_code(from), format_code(to));
    let out_length = input.len() / format_stride(from) * format_stride(to);
    let a = stage(&[input], out_length);
    let run = if std::mem::size_of::<T>() == 4 {
        convert_f32
    } else {
        convert_f64
    };
    match run(
        a[0],
        input.len(),
        a[1],
        out_length,
        from,
        to,
        degrees,
        orthonormalize,
        tolerance,
    ) {
        0 => Ok(read(a[1], out_length)),
        _ => Err(kept()),
    }
}

#[wasm_bindgen_test]
fn every_format_pair_with_both_element_types() {
    let rotations = samples();
    for (unit, degrees) in [(AngleUnit::Radians, 0), (AngleUnit::Degrees, 1)] {
        for from_name in format_names() {
            let from = Format::parse(&from_name).unwrap();
            let input = encode(from, &rotations, unit);
            for to_name in format_names() {
                let to = Format::parse(&to_name).unwrap();
                let wide = convert(&input, &from_name, &to_name, degrees, 0, None).unwrap();
                assert_eq!(
                    wide,
                    batch::convert(&input, from, to, &options(unit)).unwrap(),
                    "{from_name} -> {to_name}"
                );
                for (got, want) in decode(to, &wide, unit).iter().zip(&rotations) {
                    assert!(got.angle_to(want) < 1e-14, "{from_name} -> {to_name}");
                }
                let narrow_input: Vec<f32> = input.iter().map(|v| *v as f32).collect();
                let narrow =
                    convert(&narrow_input, &from_name, &to_name, degrees, 0, None).unwrap();
                assert_eq!(
                    narrow,
                    batch::convert(&narrow_input, from, to, &options(unit)).unwrap(),
                    "{from_name} -> {to_name} f32"
                );
                let values: Vec<f64> = narrow.iter().map(|v| f64::from(*v)).collect();
                for (got, want) in decode(to, &values, unit).iter().zip(&rotations) {
                    assert!(got.angle_to(want) < 2e-6, "{from_name} -> {to_name} f32");
                }
            }
        }
    }
}

#[wasm_bindgen_test]
fn convert_matrix_options() {
    let drifted = [1.0f64, 0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let e = convert(&drifted, "matrix", "quaternion", 0, 0, None).unwrap_err();
    assert_eq!(
        e.message,
        "element 0: not orthogonal (max |RRᵀ - I| = 1.0e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation"
    );
    assert_eq!(
        convert(&drifted, "matrix", "quaternion", 0, 1, None)
            .unwrap()
            .len(),
        4
    );
    assert_eq!(
        convert(&drifted, "matrix", "quaternion", 0, 0, Some(0.1))
            .unwrap()
            .len(),
        4
    );
    assert_eq!(
        convert(&drifted, "matrix", "quaternion", 0, 0, Some(1e-3))
            .unwrap_err()
            .code,
        "not-orthogonal"
    );
    assert_eq!(
        convert(&drifted, "matrix", "quaternion", 0, 0, Some(-1.0))
            .unwrap_err()
            .code,
        "invalid-tolerance"
    );
    // An empty batch is fine.
    assert_eq!(
        convert::<f64>(&[], "matrix", "quaternion", 0, 0, None).unwrap(),
        Vec::<f64>::new()
    );
}

fn xyzw(rotations: &[Rotation]) -> Vec<f64> {
    rotations
        .iter()
        .flat_map(|r| r.to_quaternion_array(QuaternionOrder::Xyzw))
        .collect()
}

#[wasm_bindgen_test]
fn quaternion_operations_match_the_core_for_both_types() {
    let rotations = samples();
    let q = xyzw(&rotations);
    let first = &q[..4];
    let vectors: Vec<f64> = (0..15).map(|i| (i as f64 * 0.7).cos()).collect();

    let a = stage(&[&q[..], first], 20);
    done(compose_quaternions_f64(a[0], 20, a[1], 4, a[2], 20));
    let composed: Vec<f64> = read(a[2], 20);
    let a = stage(&[&q[..], &vectors[..]], 15);
    done(rotate_vectors_f64(a[0], 20, a[1], 15, a[2], 15));
    let rotated: Vec<f64> = read(a[2], 15);
    let a = stage(&[first, &q[..]], 20);
    done(slerp_quaternions_f64(a[0], 4, a[1], 20, 0.25, a[2], 20));
    let slerped: Vec<f64> = read(a[2], 20);
    for (i, r) in rotations.iter().enumerate() {
        close(
            &composed[4 * i..4 * i + 4],
            &r.compose(&rotations[0])
                .to_quaternion_array(QuaternionOrder::Xyzw),
            0.0,
        );
        close(
            &rotated[3 * i..3 * i + 3],
            &r.apply([vectors[3 * i], vectors[3 * i + 1], vectors[3 * i + 2]])
                .unwrap(),
            0.0,
        );
        close(
            &slerped[4 * i..4 * i + 4],
            &rotations[0]
                .slerp(r, 0.25)
                .unwrap()
                .to_quaternion_array(QuaternionOrder::Xyzw),
            0.0,
        );
    }
    assert_eq!(composed, batch::compose_quaternions(&q, first).unwrap());
    assert_eq!(rotated, batch::rotate_vectors(&q, &vectors).unwrap());
    assert_eq!(slerped, batch::slerp_quaternions(first, &q, 0.25).unwrap());

    let q32: Vec<f32> = q.iter().map(|v| *v as f32).collect();
    let v32: Vec<f32> = vectors.iter().map(|v| *v as f32).collect();
    let a = stage(&[&q32[..], &q32[..]], 20);
    done(compose_quaternions_f32(a[0], 20, a[1], 20, a[2], 20));
    assert_eq!(
        read::<f32>(a[2], 20),
        batch::compose_quaternions(&q32, &q32).unwrap()
    );
    let a = stage(&[&q32[..], &[1.0f32, 0.0, 0.0][..]], 15);
    done(rotate_vectors_f32(a[0], 20, a[1], 3, a[2], 15));
    assert_eq!(
        read::<f32>(a[2], 15),
        batch::rotate_vectors(&q32, &[1.0f32, 0.0, 0.0]).unwrap()
    );
    let a = stage(&[&q32[..], &v32[..]], 15);
    done(rotate_vectors_f32(a[0], 20, a[1], 15, a[2], 15));
    assert_eq!(
        read::<f32>(a[2], 15),
        batch::rotate_vectors(&q32, &v32).unwrap()
    );
    let a = stage(&[&q32[..], &q32[..]], 20);
    done(slerp_quaternions_f32(a[0], 20, a[1], 20, 0.5, a[2], 20));
    assert_eq!(
        read::<f32>(a[2], 20),
        batch::slerp_quaternions(&q32, &q32, 0.5).unwrap()
    );
    // One vector for all quaternions.
    let a = stage(&[&q[..], &[1.0f64, 0.0, 0.0][..]], 15);
    done(rotate_vectors_f64(a[0], 20, a[1], 3, a[2], 15));
    assert_eq!(read::<f64>(a[2], 15).len(), 15);
}

#[wasm_bindgen_test]
fn sequence_helpers_work_in_place_and_only_on_success() {
    let mut q = vec![0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, -0.1, -0.99];
    let a = stage(&[&q[..]], 0);
    done(continuous_quaternions_f64(a[0], 8));
    make_quaternions_continuous(&mut q).unwrap();
    assert_eq!(read::<f64>(a[0], 8), q);
    close(&q, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.1, 0.99], 0.0);
    let q32 = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    let a = stage(&[&q32[..]], 0);
    done(continuous_quaternions_f32(a[0], 8));
    assert_eq!(
        read::<f32>(a[0], 8),
        [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    );

    let mut u = vec![179.0f64, 0.0, 0.0, -179.0, 0.0, 0.0];
    let a = stage(&[&u[..]], 0);
    done(unwrap_euler_angles_f64(a[0], 6, 1));
    unwrap_euler_angles(&mut u, AngleUnit::Degrees).unwrap();
    assert_eq!(read::<f64>(a[0], 6), u);
    close(&u, &[179.0, 0.0, 0.0, 181.0, 0.0, 0.0], 0.0);
    let a = stage(&[&[3.0f32, 0.0, 0.0, -3.0, 0.0, 0.0][..]], 0);
    done(unwrap_euler_angles_f32(a[0], 6, 0));
    let unwrapped = read::<f32>(a[0], 6);
    assert!(
        (f64::from(unwrapped[3]) - (2.0 * std::f64::consts::PI - 3.0)).abs() < 1e-6,
        "{unwrapped:?}"
    );

    // A failure leaves the numbers as they were.
    let bad = [0.0f64, 0.0, 0.0, 1.0, f64::NAN, 0.0, 0.0, -1.0];
    let a = stage(&[&bad[..]], 0);
    let status = continuous_quaternions_f64(a[0], 8);
    assert_eq!(status, 1);
    assert_eq!(
        kept().message,
        "quaternions[4] is NaN; every number must be finite"
    );
    let after = read::<f64>(a[0], 8);
    assert_eq!(after[..4], bad[..4]);
    assert!(after[4].is_nan());
    assert_eq!(after[5..], bad[5..]);
    let a = stage(&[&[1.0f64, 2.0][..]], 0);
    assert_eq!(unwrap_euler_angles_f64(a[0], 2, 0), 1);
    assert_eq!(read::<f64>(a[0], 2), [1.0, 2.0]);
    assert_eq!(kept().code, "wrong-length");
}

#[wasm_bindgen_test]
fn shape_checks_give_the_kernels_errors_for_whole_calls() {
    let quaternion = format_code("quaternion");
    done(convert_shape(0, quaternion));
    done(convert_shape(40_000, quaternion));
    type_error(
        convert_shape(10, quaternion),
        "input has 10 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)",
        "wrong-length",
    );
    // The same error as the kernel on the whole array.
    let a = stage(&[&[0.0f64; 10][..]], 0);
    let status = convert_f64(a[0], 10, a[1], 0, quaternion, quaternion, 0, 0, None);
    type_error(
        status,
        "input has 10 numbers, not a multiple of 4 (format \"quaternion\" uses 4 per element)",
        "wrong-length",
    );

    done(quaternion_pairs_shape(400, 4, 0, 0.0));
    done(quaternion_pairs_shape(4, 400, 1, 0.5));
    type_error(
        quaternion_pairs_shape(8, 12, 0, 0.0),
        "a has 2 elements but b has 3; give the same number, or exactly one to use for all",
        "length-mismatch",
    );
    type_error(
        quaternion_pairs_shape(8, 6, 0, 0.0),
        "b has 6 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
        "wrong-length",
    );
    // Slerp's t is checked first, as by the kernel.
    range_error(
        quaternion_pairs_shape(8, 12, 1, f64::NAN),
        "t is NaN; every number must be finite",
        "non-finite",
    );
    // (t is not read for a product.)
    done(quaternion_pairs_shape(8, 8, 0, f64::NAN));

    done(rotation_shape(4, 3000));
    done(rotation_shape(4000, 3));
    type_error(
        rotation_shape(8, 9),
        "quaternions has 2 elements but vectors has 3; give the same number, or exactly one to use for all",
        "length-mismatch",
    );
    type_error(
        rotation_shape(8, 7),
        "vectors has 7 numbers, not a multiple of 3 (a vector (x,y,z) uses 3 per element)",
        "wrong-length",
    );
}

#[wasm_bindgen_test]
fn out_errors_name_the_option() {
    type_error(
        out_wrong_type(0, "an array of 4".to_owned()),
        "options.out must be a Float64Array or a Float32Array, got an array of 4",
        "wrong-type",
    );
    type_error(
        out_wrong_type(1, "a Float32Array".to_owned()),
        "options.out must be a Float64Array, like the input, got a Float32Array",
        "wrong-type",
    );
    type_error(
        out_wrong_type(2, "a Float64Array".to_owned()),
        "options.out must be a Float32Array, like the input, got a Float64Array",
        "wrong-type",
    );
    // An unknown code reads as the first.
    type_error(
        out_wrong_type(7, "null".to_owned()),
        "options.out must be a Float64Array or a Float32Array, got null",
        "wrong-type",
    );
    type_error(
        out_wrong_length(36.0, 35.0),
        "options.out needs 36 numbers, got 35",
        "wrong-length",
    );
    type_error(
        out_wrong_length(1.0, 0.0),
        "options.out needs 1 number, got 0",
        "wrong-length",
    );
}

#[wasm_bindgen_test]
fn a_chunks_error_is_numbered_in_the_whole_array() {
    use rotations::ffi::status::shift_error_index;
    let (quaternion, matrix) = (format_code("quaternion"), format_code("matrix"));
    // Element 3 of a chunk that starts at element 5000 of the whole array.
    let mut q = [0.0f64, 0.0, 0.0, 1.0].repeat(8);
    q[12..16].copy_from_slice(&[0.0; 4]);
    let a = stage(&[&q[..]], 72);
    let status = convert_f64(a[0], 32, a[1], 72, quaternion, matrix, 0, 0, None);
    assert_eq!(status, 1);
    assert_eq!(kept().index, Some(3));
    shift_error_index(5000);
    failed(
        1,
        "element 5003: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(5003),
    );
    // The elements before the bad one are written.
    assert_eq!(
        read::<f64>(a[1], 27),
        [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0].repeat(3)
    );
    // An error of no element stays as it is.
    assert_eq!(convert_shape(10, quaternion), 1);
    shift_error_index(5000);
    assert_eq!(kept().index, None);
    assert!(kept().message.starts_with("input has 10 numbers"));
    // f32 through the core's widened chunks: the same numbering.
    let mut q32 = [0.0f32, 0.0, 0.0, 1.0].repeat(600);
    q32[4 * 517..4 * 518].copy_from_slice(&[0.0; 4]);
    let a = stage(&[&q32[..]], 1800);
    let status = convert_f32(
        a[0],
        2400,
        a[1],
        1800,
        quaternion,
        format_code("euler-ZYX"),
        0,
        0,
        None,
    );
    assert_eq!((status, kept().index), (1, Some(517)));
    shift_error_index(40);
    assert_eq!(kept().index, Some(557));
    assert!(kept()
        .message
        .starts_with("element 557: quaternion has zero length"));
}
