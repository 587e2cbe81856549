//! 4×4 transforms: `Rotation::from_matrix4` (M = T·R·S, scale removed,
//! translation ignored) and `to_matrix4`, both layouts, bad input.

use rotations::batch::{convert, ConvertOptions, Format};
use rotations::{Error, ErrorClass, MatrixLayout, MatrixOptions, Quaternion, Rotation};

const STRICT: MatrixOptions = MatrixOptions {
    orthonormalize: false,
    tolerance: rotations::DEFAULT_MATRIX_TOLERANCE,
};
const CLEAN: MatrixOptions = MatrixOptions {
    orthonormalize: true,
    tolerance: rotations::DEFAULT_MATRIX_TOLERANCE,
};

/// three.js `Matrix4.compose(position, quaternion, scale)`, term for term:
/// its `elements` (column-major).
fn compose(p: [f64; 3], q: Quaternion, s: [f64; 3]) -> [f64; 16] {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let (x2, y2, z2) = (x + x, y + y, z + z);
    let (xx, xy, xz) = (x * x2, x * y2, x * z2);
    let (yy, yz, zz) = (y * y2, y * z2, z * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    let [sx, sy, sz] = s;
    [
        (1.0 - (yy + zz)) * sx,
        (xy + wz) * sx,
        (xz - wy) * sx,
        0.0,
        (xy - wz) * sy,
        (1.0 - (xx + zz)) * sy,
        (yz + wx) * sy,
        0.0,
        (xz + wy) * sz,
        (yz - wx) * sz,
        (1.0 - (xx + yy)) * sz,
        0.0,
        p[0],
        p[1],
        p[2],
        1.0,
    ]
}

fn transpose(m: &[f64; 16]) -> [f64; 16] {
    std::array::from_fn(|k| m[4 * (k % 4) + k / 4])
}

fn sample() -> Rotation {
    Rotation::from_rotation_vector([0.3, -1.1, 2.0]).unwrap()
}

fn assert_close(a: &Rotation, b: &Rotation, budget: f64) {
    let angle = a.angle_to(b);
    assert!(angle <= budget, "{a:?} vs {b:?}: {angle:e} rad");
}

#[test]
fn three_js_compose_gives_back_its_quaternion_in_both_layouts() {
    let r = sample();
    let q = r.to_quaternion();
    for s in [
        [1.0, 1.0, 1.0],
        [2.0, 2.0, 2.0],
        [0.5, 3.0, 7.25],
        [1e-6, 1.0, 1e6],
    ] {
        let elements = compose([1.0, -2.0, 30.0], q, s);
        let a = Rotation::from_matrix4(&elements, MatrixLayout::ColumnMajor, STRICT).unwrap();
        let b =
            Rotation::from_matrix4(&transpose(&elements), MatrixLayout::RowMajor, STRICT).unwrap();
        assert_eq!(a.to_quaternion(), b.to_quaternion());
        assert_close(&a, &r, 4e-16);
        let c = Rotation::from_matrix4(&elements, MatrixLayout::ColumnMajor, CLEAN).unwrap();
        assert_close(&c, &r, 4e-16);
    }
}

#[test]
fn rows_and_flat_numbers_agree() {
    let r = sample();
    let m = r.to_matrix4_rows([4.0, 5.0, 6.0]);
    assert_eq!(
        r.to_matrix4(MatrixLayout::RowMajor, [4.0, 5.0, 6.0]),
        std::array::from_fn(|k| m[k / 4][k % 4])
    );
    assert_eq!(
        Rotation::from_matrix4_rows(&m, STRICT)
            .unwrap()
            .to_quaternion(),
        Rotation::from_matrix4(
            &r.to_matrix4(MatrixLayout::RowMajor, [4.0, 5.0, 6.0]),
            MatrixLayout::RowMajor,
            STRICT
        )
        .unwrap()
        .to_quaternion()
    );
}

#[test]
fn to_matrix4_is_the_rotation_matrix_with_the_translation() {
    let r = sample();
    let m3 = r.to_matrix();
    let m = r.to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(m[4 * j + i], m3[i][j]);
        }
        assert_eq!(m[4 * i + 3], 0.0);
    }
    assert_eq!(m[12..], [1.0, 2.0, 3.0, 1.0]);
    let back = Rotation::from_matrix4(&m, MatrixLayout::ColumnMajor, STRICT).unwrap();
    assert_close(&back, &r, 3e-16);
    let rows = r.to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
    assert_eq!(rows[12..], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(
        rows,
        transpose(&r.to_matrix4(MatrixLayout::ColumnMajor, [0.0; 3]))
    );
}

#[test]
fn a_shear_is_refused_then_orthonormalized_to_the_polar_factor() {
    // x' = x + 0.1 y: a shear of the identity.
    let mut m = Rotation::identity().to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
    m[1] = 0.1;
    let e = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, STRICT).unwrap_err();
    assert_eq!(e.code(), "not-orthogonal");
    assert_eq!(e.class(), ErrorClass::Range);
    let text = e.to_string();
    assert!(text.starts_with("the 3×3 part has a shear"), "{text}");
    assert!(
        text.contains("(max |cᵢ·cⱼ| = 1.0e-1 > tolerance 1e-6)"),
        "{text}"
    );
    assert!(
        text.ends_with("pass { orthonormalize: true } for the nearest rotation"),
        "{text}"
    );
    // A tolerance above the shear accepts it (the rotation of the normalised columns).
    let loose = MatrixOptions {
        orthonormalize: false,
        tolerance: 0.2,
    };
    assert!(Rotation::from_matrix4(&m, MatrixLayout::RowMajor, loose).is_ok());
    // The polar factor of [[1, 0.1], [0, 1]] turns by atan(0.05) about -z.
    let r = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, CLEAN).unwrap();
    let v = r.to_rotation_vector();
    assert!(v[0] == 0.0 && v[1] == 0.0, "{v:?}");
    assert!((v[2] + 0.05f64.atan()).abs() < 1e-16, "{v:?}");
    // The same as the nearest rotation of the 3×3 part, which fromMatrix gives.
    let m3 = [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert_close(&r, &Rotation::from_matrix_with(&m3, CLEAN).unwrap(), 1e-16);
}

#[test]
fn orthonormalize_is_the_polar_factor_of_the_whole_part_under_any_scale() {
    // A sheared, scaled matrix: B = R · S · (I + shear); the polar factor of
    // the whole part (fromMatrix's nearest rotation of it) is what it gives.
    let r = sample().to_matrix();
    let shear = [[1.0, 0.2, -0.1], [0.05, 1.0, 0.3], [0.0, -0.2, 1.0]];
    let b: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).map(|k| r[i][k] * shear[k][j]).sum())
    });
    let expected = Rotation::from_matrix_with(&b, CLEAN).unwrap();
    for scale in [1e-6, 1.0, 3.0, 1e6] {
        let rows = [
            [b[0][0] * scale, b[0][1] * scale, b[0][2] * scale, 1.0],
            [b[1][0] * scale, b[1][1] * scale, b[1][2] * scale, 2.0],
            [b[2][0] * scale, b[2][1] * scale, b[2][2] * scale, 3.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let got = Rotation::from_matrix4_rows(&rows, CLEAN).unwrap();
        assert_close(&got, &expected, 1e-15);
    }
}

#[test]
fn reflections_and_coplanar_columns_are_refused_even_with_orthonormalize() {
    for options in [STRICT, CLEAN] {
        let mut m = Rotation::identity().to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
        m[10] = -2.0; // scale (1, 1, -2)
        let e = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, options).unwrap_err();
        assert_eq!(e, Error::ReflectedTransform { determinant: -1.0 });
        assert_eq!(e.code(), "not-a-rotation");
        assert_eq!(e.class(), ErrorClass::Range);
        let text = e.to_string();
        assert!(text.starts_with("not a rotation with scale: the normalised columns of the 3×3 part have det = -1.000 (a reflection"), "{text}");
        assert!(!text.contains("orthonormalize"), "{text}");
        // Coplanar columns: the third is the first.
        let rows = [
            [1.0, 0.0, 1.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let e = Rotation::from_matrix4_rows(&rows, options).unwrap_err();
        assert_eq!(e.code(), "not-a-rotation");
        assert!(
            e.to_string()
                .contains("(singular: its columns are coplanar)"),
            "{e}"
        );
    }
}

#[test]
fn a_zero_column_is_refused() {
    for column in 0..3 {
        let mut m = sample().to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
        for r in 0..3 {
            m[4 * column + r] = 0.0;
        }
        let e = Rotation::from_matrix4(&m, MatrixLayout::ColumnMajor, CLEAN).unwrap_err();
        assert_eq!(e, Error::ZeroScale { column });
        assert_eq!(e.code(), "zero-scale");
        assert_eq!(e.class(), ErrorClass::Range);
        assert!(
            e.to_string().starts_with(&format!(
                "column {column} of the 3×3 part is zero (a zero scale)"
            )),
            "{e}"
        );
    }
}

#[test]
fn a_last_row_other_than_0_0_0_1_is_refused() {
    let good = sample().to_matrix4(MatrixLayout::RowMajor, [1.0, 2.0, 3.0]);
    for (k, value) in [
        (12, 1e-300),
        (13, -0.5),
        (14, 1.0),
        (15, 2.0),
        (15, 1.0 + f64::EPSILON),
    ] {
        let mut m = good;
        m[k] = value;
        let e = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, CLEAN).unwrap_err();
        assert_eq!(e.code(), "not-affine");
        assert_eq!(e.class(), ErrorClass::Range);
        assert!(
            e.to_string()
                .starts_with("the last row of the 4×4 matrix is ("),
            "{e}"
        );
        assert!(e.to_string().contains("not (0, 0, 0, 1)"), "{e}");
    }
    // A projective last row: not affine, nothing about the layout.
    let mut projective = good;
    projective[14] = 0.5;
    let e = Rotation::from_matrix4(&projective, MatrixLayout::RowMajor, STRICT).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the last row of the 4×4 matrix is (0, 0, 0.5, 1), not (0, 0, 0, 1): it is not an affine \
         transform (a projection has no rotation with scale); give a matrix whose last row is \
         exactly 0, 0, 0, 1"
    );
    // The usual mistake, both ways: numbers of one layout read in the other
    // put the translation in the last row, and the message names the layout
    // they look like.
    let e = Rotation::from_matrix4(&good, MatrixLayout::ColumnMajor, STRICT).unwrap_err();
    assert_eq!(
        e,
        Error::NotAffine {
            row: [1.0, 2.0, 3.0, 1.0],
            layout: Some(MatrixLayout::ColumnMajor),
            transposed: true,
        }
    );
    assert_eq!(
        e.to_string(),
        "the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column is: \
         the numbers look row-major; read them as row-major (the layout \"row-major\", the format \
         \"matrix4\")"
    );
    let elements = sample().to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
    let e = Rotation::from_matrix4(&elements, MatrixLayout::RowMajor, STRICT).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column is: \
         the numbers look column-major (as three.js Matrix4.elements and gl-matrix mat4 are); read \
         them as column-major (the layout \"column-major\", the format \"matrix4-column-major\")"
    );
    // Rows: transposed.
    let rows = sample().to_matrix4_rows([1.0, 2.0, 3.0]);
    let transposed: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| rows[j][i]));
    let e = Rotation::from_matrix4_rows(&transposed, STRICT).unwrap_err();
    assert!(
        e.to_string().ends_with(
            ", but its last column is: the rows look transposed (the translation in the last \
             row); give the translation as the last column"
        ),
        "{e}"
    );
    // -0.0 is 0.
    let mut m = good;
    m[12] = -0.0;
    assert!(Rotation::from_matrix4(&m, MatrixLayout::RowMajor, STRICT).is_ok());
}

#[test]
fn non_finite_numbers_and_tolerances_are_refused() {
    let good = sample().to_matrix4(MatrixLayout::RowMajor, [1.0, 2.0, 3.0]);
    for k in 0..16 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut m = good;
            m[k] = bad;
            let e = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, CLEAN).unwrap_err();
            assert_eq!(e.code(), "non-finite", "{k}");
            assert!(
                e.to_string()
                    .starts_with(&format!("matrix[{}][{}] is ", k / 4, k % 4)),
                "{e}"
            );
        }
    }
    for tolerance in [-1.0, f64::NAN, f64::INFINITY] {
        let options = MatrixOptions {
            orthonormalize: false,
            tolerance,
        };
        let e = Rotation::from_matrix4(&good, MatrixLayout::RowMajor, options).unwrap_err();
        assert_eq!(e.code(), "invalid-tolerance");
    }
}

#[test]
fn huge_and_tiny_scales_are_exact() {
    let r = sample();
    let q = r.to_quaternion();
    for s in [1e-300, 1e-200, 1e-6, 1e6, 1e200, 1e300, f64::MIN_POSITIVE] {
        for scales in [[s, s, s], [s, 1.0, 1.0], [1.0, s, 1.0]] {
            let elements = compose([0.0; 3], q, scales);
            for options in [STRICT, CLEAN] {
                let got = Rotation::from_matrix4(&elements, MatrixLayout::ColumnMajor, options)
                    .unwrap_or_else(|e| panic!("{scales:?}: {e}"));
                assert_close(&got, &r, 5e-16);
            }
        }
    }
    // Per-axis scales 1e-6 … 1e6 apart, sheared slightly: the polar factor is finite and close.
    let mut m = compose([0.0; 3], q, [1e-6, 1.0, 1e6]);
    m[4] += 1e-9;
    let got = Rotation::from_matrix4(&m, MatrixLayout::ColumnMajor, CLEAN).unwrap();
    assert!(got.angle_to(&r) < 1e-8);
}

#[test]
fn the_batch_formats_read_and_write_16_numbers() {
    let rows = Format::parse("matrix4").unwrap();
    let columns = Format::parse("matrix4-column-major").unwrap();
    assert_eq!(Format::parse("matrix4-row-major").unwrap(), rows);
    assert_eq!((rows.stride(), columns.stride()), (16, 16));
    assert_eq!(rows.name(), "matrix4");
    assert_eq!(columns.name(), "matrix4-column-major");
    let r = sample();
    let q = r.to_quaternion();
    let mut elements = compose([1.0, 2.0, 3.0], q, [2.0, 3.0, 4.0]).to_vec();
    elements.extend(compose(
        [0.0; 3],
        Rotation::identity().to_quaternion(),
        [1.0; 3],
    ));
    let options = ConvertOptions::default();
    let quaternions = convert(
        &elements,
        columns,
        Format::parse("quaternion").unwrap(),
        &options,
    )
    .unwrap();
    let got = Rotation::from_quaternion_array(
        [
            quaternions[0],
            quaternions[1],
            quaternions[2],
            quaternions[3],
        ],
        rotations::QuaternionOrder::Xyzw,
    )
    .unwrap();
    assert_close(&got, &r, 4e-16);
    assert_eq!(quaternions[4..], [0.0, 0.0, 0.0, 1.0]);
    // Out: translation 0 and last row (0, 0, 0, 1), the same as to_matrix4.
    let out = convert(
        &quaternions,
        Format::parse("quaternion").unwrap(),
        rows,
        &options,
    )
    .unwrap();
    assert_eq!(out.len(), 32);
    let back = Rotation::from_quaternion_array(
        [
            quaternions[0],
            quaternions[1],
            quaternions[2],
            quaternions[3],
        ],
        rotations::QuaternionOrder::Xyzw,
    )
    .unwrap();
    assert_eq!(out[..16], back.to_matrix4(MatrixLayout::RowMajor, [0.0; 3]));
    // 4×4 to 4×4 (16 in, 16 out), f32 too.
    let same = convert(&elements, columns, columns, &options).unwrap();
    assert_eq!(same[12..16], [1.0, 2.0, 3.0, 1.0]);
    let single: Vec<f32> = elements.iter().map(|v| *v as f32).collect();
    let same32 = convert(&single, columns, rows, &options).unwrap();
    assert_eq!(same32.len(), 32);
    // A bad element names its index.
    let mut bad = elements.clone();
    bad[16 + 15] = 0.0;
    let e = convert(&bad, columns, rows, &options).unwrap_err();
    assert_eq!(e.index(), Some(1));
    assert_eq!(e.code(), "not-affine");
    assert!(e.to_string().starts_with("element 1: the last row"), "{e}");
    // Options reach the reader.
    let mut sheared = elements.clone();
    sheared[4] += 0.01;
    assert_eq!(
        convert(&sheared, columns, rows, &options)
            .unwrap_err()
            .code(),
        "not-orthogonal"
    );
    let clean = ConvertOptions {
        matrix: CLEAN,
        ..ConvertOptions::default()
    };
    assert!(convert(&sheared, columns, rows, &clean).is_ok());
}

#[test]
fn tolerance_zero_accepts_the_rounding_of_t_r_s_and_nothing_more() {
    // three.js compose rounds each entry: its normalised columns are
    // orthogonal only to a few ε, which is no shear.
    let r = sample();
    let exact = MatrixOptions {
        orthonormalize: false,
        tolerance: 0.0,
    };
    for s in [[1.0, 1.0, 1.0], [2.0, 0.5, 1e6], [1e-6, 3.0, 7.25]] {
        let m = compose([1.0, 2.0, 3.0], r.to_quaternion(), s);
        let got = Rotation::from_matrix4(&m, MatrixLayout::ColumnMajor, exact).unwrap();
        assert_close(&got, &r, 5e-16);
    }
    // A real shear of 1e-12 is beyond tolerance 0 (and within the default);
    // the tolerance is written as fromMatrix writes it.
    let mut m = Rotation::identity().to_matrix4(MatrixLayout::RowMajor, [0.0; 3]);
    m[1] = 1e-12;
    let e = Rotation::from_matrix4(&m, MatrixLayout::RowMajor, exact).unwrap_err();
    assert_eq!(e.code(), "not-orthogonal");
    assert!(
        e.to_string()
            .contains("(max |cᵢ·cⱼ| = 1.0e-12 > tolerance 0e+0)"),
        "{e}"
    );
    assert!(Rotation::from_matrix4(&m, MatrixLayout::RowMajor, STRICT).is_ok());
}

#[test]
fn orthonormalize_with_scales_beyond_what_f64_can_invert() {
    // Columns c0 ⊥ span(c1, c2), c1 and c2 sheared by 1e-3: the polar
    // factor is block-diagonal, so c0's scale does not change it, whether it
    // is 1, 1e300 or 1e-300 (more than 2⁴⁰⁰ from the others: the split
    // path), and with it 1e300 times the largest entry of the others.
    let r = sample().to_matrix();
    let column = |j: usize| [r[0][j], r[1][j], r[2][j]];
    let (c0, c1) = (column(0), column(1));
    let c2: [f64; 3] = std::array::from_fn(|i| column(2)[i] + 1e-3 * c1[i]);
    let build = |s: [f64; 3]| -> [[f64; 4]; 4] {
        std::array::from_fn(|i| {
            if i == 3 {
                [0.0, 0.0, 0.0, 1.0]
            } else {
                [c0[i] * s[0], c1[i] * s[1], c2[i] * s[2], 7.0]
            }
        })
    };
    let m3 = |m: [[f64; 4]; 4]| -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| m[i][j]))
    };
    for (s1, s2) in [(1.0, 2.0), (3.0, 1e-3), (1e-200, 1e-200), (1.0, 1e-250)] {
        // (The 2×2 block's own polar factor does not change with its common scale.)
        let w = f64::max(s1, s2);
        let expected =
            Rotation::from_matrix_with(&m3(build([1.0, s1 / w, s2 / w])), CLEAN).unwrap();
        for s0 in [1.0, 1e300, 1e-300, 1.7e308, 5e-324] {
            let got = Rotation::from_matrix4_rows(&build([s0, s1, s2]), CLEAN).unwrap();
            assert_close(&got, &expected, 2e-15);
        }
    }
    // The polar factor of one huge and two small sheared columns, column
    // order and orientation kept: the huge one is kept exactly.
    let got = Rotation::from_matrix4_rows(&build([1e300, 1.0, 1e-300]), CLEAN).unwrap();
    let kept = got.to_matrix();
    for i in 0..3 {
        assert!((kept[i][0] - c0[i]).abs() <= 2e-16, "{kept:?}");
        assert!((kept[i][1] - c1[i]).abs() <= 2e-16, "{kept:?}"); // then c1 (c2 weighs nothing)
    }
}
