//! wasm-bindgen tests (headless Node) of the `transformPoints` exports
//! (`rotations::ffi::transform_points`) over numbers staged as
//! transform-points.ts stages them: both element types and layouts, one
//! matrix for all points, the shape check, and the errors JS sees (message,
//! code, class, element index).
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch;
use rotations::ffi::transform_points::*;
use rotations::{MatrixLayout, Rotation};
use wasm_bindgen_test::wasm_bindgen_test;

/// Five rigid transforms with a scale and a shear mixed in, row-major, and five points.
fn samples() -> (Vec<f64>, Vec<f64>) {
    let mut matrices = Vec::new();
    let mut points = Vec::new();
    for i in 0..5 {
        let t = i as f64;
        let r = Rotation::from_rotation_vector([0.4 * t - 0.9, 0.3, -0.2 * t]).unwrap();
        let mut m = r.to_matrix4(MatrixLayout::RowMajor, [t, -2.0 * t, 0.5]);
        m[0] *= 2.0; // a scale
        m[1] += 0.25; // a shear
        matrices.extend_from_slice(&m);
        points.extend_from_slice(&[t.cos() * 10.0, t.sin(), -t]);
    }
    (matrices, points)
}

fn transposed(matrices: &[f64]) -> Vec<f64> {
    matrices
        .chunks(16)
        .flat_map(|m| (0..16).map(move |k| m[4 * (k % 4) + k / 4]))
        .collect()
}

#[wasm_bindgen_test]
fn both_types_and_layouts_give_the_core_results() {
    let (m, p) = samples();
    let expected = batch::transform_points(&m, &p, MatrixLayout::RowMajor).unwrap();
    let a = stage(&[&m[..], &p[..]], 15);
    done(transform_points_f64(a[0], 80, a[1], 15, a[2], 15, 0));
    assert_eq!(read::<f64>(a[2], 15), expected);
    let columns = transposed(&m);
    let a = stage(&[&columns[..], &p[..]], 15);
    done(transform_points_f64(a[0], 80, a[1], 15, a[2], 15, 1));
    assert_eq!(read::<f64>(a[2], 15), expected);
    // Against the rotation and translation by hand, for the scale-free part.
    let r = Rotation::from_rotation_vector([-0.9, 0.3, 0.0]).unwrap();
    let one = r.to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
    let a = stage(&[&one[..], &[1.0f64, 0.0, 0.0][..]], 3);
    done(transform_points_f64(a[0], 16, a[1], 3, a[2], 3, 1));
    let moved = r.apply([1.0, 0.0, 0.0]).unwrap();
    close(&read::<f64>(a[2], 3), &[moved[0] + 1.0, moved[1] + 2.0, moved[2] + 3.0], 1e-15);

    let m32: Vec<f32> = m.iter().map(|v| *v as f32).collect();
    let p32: Vec<f32> = p.iter().map(|v| *v as f32).collect();
    let a = stage(&[&m32[..], &p32[..]], 15);
    done(transform_points_f32(a[0], 80, a[1], 15, a[2], 15, 0));
    assert_eq!(
        read::<f32>(a[2], 15),
        batch::transform_points(&m32, &p32, MatrixLayout::RowMajor).unwrap()
    );
}

#[wasm_bindgen_test]
fn one_matrix_is_used_for_all_points() {
    let (m, p) = samples();
    let a = stage(&[&m[..16], &p[..]], 15);
    done(transform_points_f64(a[0], 16, a[1], 15, a[2], 15, 0));
    let got = read::<f64>(a[2], 15);
    for (g, point) in got.chunks(3).zip(p.chunks(3)) {
        assert_eq!(g, batch::transform_points(&m[..16], point, MatrixLayout::RowMajor).unwrap());
    }
}

#[wasm_bindgen_test]
fn shapes_are_checked_before_streaming() {
    done(transform_points_shape(32, 6));
    done(transform_points_shape(16, 300));
    done(transform_points_shape(160, 3));
    done(transform_points_shape(0, 0));
    type_error(
        transform_points_shape(17, 3),
        "matrices4 has 17 numbers, not a multiple of 16 (a 4×4 matrix uses 16 per element)",
        "wrong-length",
    );
    type_error(
        transform_points_shape(16, 5),
        "points has 5 numbers, not a multiple of 3 (a point (x,y,z) uses 3 per element)",
        "wrong-length",
    );
    type_error(
        transform_points_shape(32, 9),
        "matrices4 has 2 elements but points has 3; give the same number, or exactly one to use for all",
        "length-mismatch",
    );
    let (m, p) = samples();
    let a = stage(&[&m[..], &p[..]], 15);
    type_error(
        transform_points_f64(a[0], 80, a[1], 15, a[2], 14, 0),
        "output needs 15 numbers, got 14",
        "wrong-length",
    );
}

#[wasm_bindgen_test]
fn bad_elements_are_range_errors_with_their_index() {
    let (m, p) = samples();
    let mut bad = m.clone();
    bad[16 * 3 + 12] = 0.5; // element 3's last row, row-major
    let a = stage(&[&bad[..], &p[..]], 15);
    failed(
        transform_points_f64(a[0], 80, a[1], 15, a[2], 15, 0),
        "element 3: the last row of the 4×4 matrix is (0.5, 0, 0, 1), not (0, 0, 0, 1): it is not an \
         affine transform (a projection has no rotation with scale); give a matrix whose last row is exactly 0, 0, 0, 1",
        "not-affine",
        true,
        Some(3),
    );
    let expected = batch::transform_points(&m[..48], &p[..9], MatrixLayout::RowMajor).unwrap();
    assert_eq!(read::<f64>(a[2], 9), expected, "the elements before the bad one are written");

    let mut bad = m.clone();
    bad[16 + 6] = f64::NAN; // element 1, matrix[1][2]
    let a = stage(&[&bad[..], &p[..]], 15);
    failed(
        transform_points_f64(a[0], 80, a[1], 15, a[2], 15, 0),
        "element 1: matrix[1][2] is NaN; every number must be finite",
        "non-finite",
        true,
        Some(1),
    );
    let mut bad = p.clone();
    bad[13] = f64::NEG_INFINITY;
    let a = stage(&[&m[..], &bad[..]], 15);
    failed(
        transform_points_f64(a[0], 80, a[1], 15, a[2], 15, 0),
        "element 4: point[1] is -Infinity; every number must be finite",
        "non-finite",
        true,
        Some(4),
    );
    let mut m32 = [0.0f32; 16];
    for k in [0, 5, 10, 15] {
        m32[k] = 1.0;
    }
    m32[3] = f32::MAX; // translation x, row-major
    let a = stage(&[&m32[..], &[f32::MAX, 0.0, 0.0][..]], 3);
    failed(
        transform_points_f32(a[0], 16, a[1], 3, a[2], 3, 0),
        "element 0: transformed point is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array",
        "overflow",
        true,
        Some(0),
    );
}
