//! `batch::transform_points`: points moved by affine 4×4 matrices, element
//! by element — bit-identical to three.js's order of operations, both
//! layouts, both element types, one matrix (or one point) for all, and every
//! bad input a typed error of its element.

use rotations::batch::{transform_points, transform_points_into};
use rotations::{Error, MatrixLayout, Rotation};

/// A deterministic generator in [0, 1) (splitmix64).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// `n` general affine matrices as rows (any 3×4 part: shear and scale too)
/// and `n` points.
fn data(n: usize, seed: u64) -> (Vec<[[f64; 4]; 4]>, Vec<f64>) {
    let mut r = Random(seed);
    let matrices = (0..n)
        .map(|_| {
            let mut m = [[0.0; 4]; 4];
            for row in m.iter_mut().take(3) {
                for v in row.iter_mut() {
                    *v = r.between(-5.0, 5.0);
                }
            }
            m[3] = [0.0, 0.0, 0.0, 1.0];
            m
        })
        .collect();
    let points = (0..3 * n).map(|_| r.between(-100.0, 100.0)).collect();
    (matrices, points)
}

fn flat(matrices: &[[[f64; 4]; 4]], layout: MatrixLayout) -> Vec<f64> {
    let mut out = Vec::with_capacity(16 * matrices.len());
    for m in matrices {
        for k in 0..16 {
            out.push(match layout {
                MatrixLayout::RowMajor => m[k / 4][k % 4],
                MatrixLayout::ColumnMajor => m[k % 4][k / 4],
            });
        }
    }
    out
}

/// three.js `Vector3.applyMatrix4` for an affine matrix (w = 1): each row
/// `((m0·x + m1·y) + m2·z) + m3`, then `· (1 / 1)`.
fn three_js(m: &[[f64; 4]; 4], p: &[f64]) -> [f64; 3] {
    let w = 1.0 / (((m[3][0] * p[0] + m[3][1] * p[1]) + m[3][2] * p[2]) + m[3][3]);
    std::array::from_fn(|r| (((m[r][0] * p[0] + m[r][1] * p[1]) + m[r][2] * p[2]) + m[r][3]) * w)
}

fn inner(error: &Error) -> (usize, &Error) {
    match error {
        Error::AtIndex { index, error } => (*index, error),
        other => panic!("not an error of an element: {other:?}"),
    }
}

#[test]
fn both_layouts_give_three_js_results_to_the_bit() {
    for n in [0, 1, 2, 3, 7, 64, 1001] {
        let (matrices, points) = data(n, 7 + n as u64);
        let expected: Vec<f64> = matrices
            .iter()
            .zip(points.chunks(3))
            .flat_map(|(m, p)| three_js(m, p))
            .collect();
        for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
            let got = transform_points(&flat(&matrices, layout), &points, layout).unwrap();
            assert_eq!(got.len(), 3 * n);
            for (k, (g, e)) in got.iter().zip(&expected).enumerate() {
                assert_eq!(g.to_bits(), e.to_bits(), "n = {n}, {layout:?}, number {k}");
            }
        }
    }
}

#[test]
fn f32_is_the_f64_result_rounded_once() {
    let (matrices, points) = data(333, 99);
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let m32: Vec<f32> = flat(&matrices, layout).iter().map(|&v| v as f32).collect();
        let p32: Vec<f32> = points.iter().map(|&v| v as f32).collect();
        let wide_m: Vec<f64> = m32.iter().map(|&v| f64::from(v)).collect();
        let wide_p: Vec<f64> = p32.iter().map(|&v| f64::from(v)).collect();
        let expected: Vec<f32> = transform_points(&wide_m, &wide_p, layout)
            .unwrap()
            .iter()
            .map(|&v| v as f32)
            .collect();
        let got = transform_points(&m32, &p32, layout).unwrap();
        assert_eq!(got, expected);
    }
}

#[test]
fn a_rigid_matrix_moves_points_as_rotation_and_translation() {
    let r = Rotation::from_rotation_vector([0.3, -1.2, 2.0]).unwrap();
    let t = [1.5, -2.0, 30.0];
    let (_, points) = data(50, 3);
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let m = r.to_matrix4(layout, t);
        let got = transform_points(&m, &points, layout).unwrap();
        for (g, p) in got.chunks(3).zip(points.chunks(3)) {
            let rotated = r.apply([p[0], p[1], p[2]]).unwrap();
            for k in 0..3 {
                let want = rotated[k] + t[k];
                assert!((g[k] - want).abs() <= 1e-13 * (1.0 + want.abs()), "{g:?}");
            }
        }
    }
}

#[test]
fn one_matrix_for_all_points_and_one_point_for_all_matrices() {
    let (matrices, points) = data(21, 5);
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let all = flat(&matrices, layout);
        let one = &all[..16];
        let got = transform_points(one, &points, layout).unwrap();
        let each: Vec<f64> = points
            .chunks(3)
            .flat_map(|p| transform_points(one, p, layout).unwrap())
            .collect();
        assert_eq!(got, each);
        let got = transform_points(&all, &points[..3], layout).unwrap();
        let each: Vec<f64> = all
            .chunks(16)
            .flat_map(|m| transform_points(m, &points[..3], layout).unwrap())
            .collect();
        assert_eq!(got, each);
        assert_eq!(got.len(), 3 * 21);
    }
}

#[test]
fn shapes_are_checked_and_name_the_argument() {
    let m = Rotation::identity().to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
    let e = transform_points(&m[..15], &[0.0; 3], MatrixLayout::RowMajor).unwrap_err();
    assert!(matches!(e, Error::NotMultiple { argument: "matrices4", stride: 16, actual: 15, .. }), "{e:?}");
    let e = transform_points(&m, &[0.0; 4], MatrixLayout::RowMajor).unwrap_err();
    assert!(matches!(e, Error::NotMultiple { argument: "points", stride: 3, actual: 4, .. }), "{e:?}");
    let two = [m, m].concat();
    let e = transform_points(&two, &[0.0; 9], MatrixLayout::RowMajor).unwrap_err();
    assert_eq!(
        e,
        Error::LengthMismatch { first: "matrices4", first_count: 2, second: "points", second_count: 3 }
    );
    assert!(e.to_string().starts_with("matrices4 has 2 elements but points has 3"), "{e}");
    let mut out = [0.0; 5];
    let e = transform_points_into(&two, &[0.0; 6], MatrixLayout::RowMajor, &mut out).unwrap_err();
    assert_eq!(e, Error::WrongLength { argument: "output", expected: 6, actual: 5 });
    assert_eq!(e.class(), rotations::ErrorClass::Type);
}

/// Runs into an output of sentinels, returning the error and the output.
fn failing(matrices: &[f64], points: &[f64], layout: MatrixLayout) -> (Error, Vec<f64>) {
    let n = (points.len() / 3).max(matrices.len() / 16);
    let mut out = vec![-7.0; 3 * n];
    let e = transform_points_into(matrices, points, layout, &mut out).unwrap_err();
    (e, out)
}

#[test]
fn a_last_row_other_than_0001_is_an_error_of_its_element() {
    let (matrices, points) = data(9, 11);
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        for (entry, value) in [(0, 1e-300), (1, -0.5), (2, 2.0), (3, 0.0), (3, 1.0 + f64::EPSILON)] {
            let mut bad = matrices.clone();
            bad[5][3][entry] = value;
            let (e, out) = failing(&flat(&bad, layout), &points, layout);
            let (index, error) = inner(&e);
            assert_eq!(index, 5);
            assert!(matches!(error, Error::NotAffine { layout: Some(l), .. } if *l == layout), "{error:?}");
            assert_eq!(e.code(), "not-affine");
            assert_eq!(e.class(), rotations::ErrorClass::Range);
            let good = transform_points(&flat(&matrices[..5], layout), &points[..15], layout).unwrap();
            assert_eq!(out[..15], good[..], "the elements before are written");
            assert!(out[15..].iter().all(|&v| v == -7.0), "the rest is unchanged");
        }
        // -0.0 is 0: the last row (−0, −0, −0, 1) is affine.
        let mut signed = matrices.clone();
        signed[2][3] = [-0.0, -0.0, -0.0, 1.0];
        assert!(transform_points(&flat(&signed, layout), &points, layout).is_ok());
    }
    // Transposed numbers are named as such.
    let m = Rotation::identity().to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
    let e = transform_points(&m, &[0.0; 3], MatrixLayout::RowMajor).unwrap_err();
    assert!(matches!(inner(&e).1, Error::NotAffine { transposed: true, .. }), "{e:?}");
    assert!(e.to_string().contains("column-major"), "{e}");
}

#[test]
fn non_finite_numbers_are_errors_naming_element_and_entry() {
    let (matrices, points) = data(6, 13);
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for (r, c) in [(0, 0), (1, 3), (2, 2), (3, 1)] {
                let mut bad = matrices.clone();
                bad[4][r][c] = value;
                let (e, _) = failing(&flat(&bad, layout), &points, layout);
                let (index, error) = inner(&e);
                assert_eq!(index, 4);
                let argument = format!("matrix[{r}][{c}]");
                assert!(
                    matches!(error, Error::NonFinite { argument: a, .. } if *a == argument),
                    "{error:?}"
                );
            }
            for k in 0..3 {
                let mut bad = points.clone();
                bad[3 * 2 + k] = value;
                let (e, out) = failing(&flat(&matrices, layout), &bad, layout);
                let (index, error) = inner(&e);
                assert_eq!(index, 2);
                let argument = format!("point[{k}]");
                assert!(
                    matches!(error, Error::NonFinite { argument: a, .. } if *a == argument),
                    "{error:?}"
                );
                assert!(out[6..].iter().all(|&v| v == -7.0));
            }
        }
    }
}

#[test]
fn a_bad_single_matrix_is_element_0_and_a_bad_point_its_own() {
    let (matrices, points) = data(4, 17);
    let mut one = flat(&matrices[..1], MatrixLayout::RowMajor);
    one[13] = 0.25; // last row
    let (e, out) = failing(&one, &points, MatrixLayout::RowMajor);
    assert_eq!(inner(&e).0, 0);
    assert!(out.iter().all(|&v| v == -7.0));
    // Even with no points: the matrix was given.
    assert!(transform_points(&one, &[], MatrixLayout::RowMajor).is_err());
    let one = flat(&matrices[..1], MatrixLayout::RowMajor);
    let mut bad = points.clone();
    bad[10] = f64::NAN;
    let (e, _) = failing(&one, &bad, MatrixLayout::RowMajor);
    assert_eq!(inner(&e).0, 3);
    // One point for all matrices: the bad matrix's own index.
    let mut all = flat(&matrices, MatrixLayout::RowMajor);
    all[16 * 2 + 5] = f64::INFINITY;
    let (e, out) = failing(&all, &points[..3], MatrixLayout::RowMajor);
    assert_eq!(inner(&e).0, 2);
    assert!(matches!(inner(&e).1, Error::NonFinite { .. }));
    assert!(out[..6].iter().all(|&v| v != -7.0) && out[6..].iter().all(|&v| v == -7.0));
}

#[test]
fn results_beyond_the_type_are_overflow_errors() {
    let mut m = Rotation::identity().to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
    m[0] = 1e300;
    let e = transform_points(&m, &[1.0, 0.0, 0.0, 1e10, 0.0, 0.0], MatrixLayout::RowMajor).unwrap_err();
    assert_eq!(inner(&e).0, 1);
    assert!(matches!(inner(&e).1, Error::Overflow { argument: "transformed point" }), "{e:?}");
    // inf − inf from finite numbers is not a silent NaN either.
    let m = [1e308, 1e308, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let e = transform_points(&m, &[10.0, -10.0, 0.0], MatrixLayout::RowMajor).unwrap_err();
    assert!(matches!(inner(&e).1, Error::Overflow { .. }), "{e:?}");
    // f32: beyond 3.4e38 after rounding; the largest f32 itself is fine.
    let mut m32 = [0.0f32; 16];
    for k in [0, 5, 10, 15] {
        m32[k] = 1.0;
    }
    let ok = transform_points(&m32, &[f32::MAX, -f32::MAX, 1.0], MatrixLayout::RowMajor).unwrap();
    assert_eq!(ok, vec![f32::MAX, -f32::MAX, 1.0]);
    m32[0] = 2.0;
    let e = transform_points(&m32, &[1.0, 0.0, 0.0, f32::MAX, 0.0, 0.0], MatrixLayout::RowMajor).unwrap_err();
    assert_eq!(inner(&e).0, 1);
    assert!(matches!(inner(&e).1, Error::Float32Overflow { .. }), "{e:?}");
    assert_eq!(e.code(), "overflow");
}

#[test]
fn output_may_start_where_the_points_are_read() {
    // In place (the JS `{ out: points }`): each element is read before it is written.
    let (matrices, points) = data(10, 23);
    let m = flat(&matrices, MatrixLayout::ColumnMajor);
    let expected = transform_points(&m, &points, MatrixLayout::ColumnMajor).unwrap();
    let mut buffer = points.clone();
    let copy = buffer.clone();
    transform_points_into(&m, &copy, MatrixLayout::ColumnMajor, &mut buffer).unwrap();
    assert_eq!(buffer, expected);
}
