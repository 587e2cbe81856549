//! wasm-bindgen tests (headless Node) of the 4×4 exports
//! (`rotations::ffi::matrix4`) and the batch formats "matrix4" (code 32) and
//! "matrix4-column-major" (33): numbers in, the core's numbers out, the
//! core's errors kept.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::batch::{self, ConvertOptions, Format};
use rotations::ffi::batch::{convert_f32, convert_f64};
use rotations::ffi::codes::{self, format_stride, parse_format};
use rotations::ffi::matrix4::{rotation_from_matrix4, rotation_to_matrix4};
use rotations::{MatrixLayout, MatrixOptions, QuaternionOrder, Rotation};
use wasm_bindgen_test::wasm_bindgen_test;

fn sample() -> Rotation {
    Rotation::from_rotation_vector([0.3, -1.1, 2.0]).unwrap()
}

fn from16(m: &[f64; 16], layout: u32, orthonormalize: u32, tolerance: Option<f64>) -> u32 {
    rotation_from_matrix4(
        m[0],
        m[1],
        m[2],
        m[3],
        m[4],
        m[5],
        m[6],
        m[7],
        m[8],
        m[9],
        m[10],
        m[11],
        m[12],
        m[13],
        m[14],
        m[15],
        layout,
        orthonormalize,
        tolerance,
    )
}

/// `sample()` as T·R·S with scale (2, 0.5, 1e6), translation (1, 2, 3), in `layout`.
fn scaled(layout: MatrixLayout) -> [f64; 16] {
    let r = sample().to_matrix();
    let s = [2.0, 0.5, 1e6];
    let rows: [[f64; 4]; 4] = [
        [r[0][0] * s[0], r[0][1] * s[1], r[0][2] * s[2], 1.0],
        [r[1][0] * s[0], r[1][1] * s[1], r[1][2] * s[2], 2.0],
        [r[2][0] * s[0], r[2][1] * s[1], r[2][2] * s[2], 3.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    std::array::from_fn(|k| match layout {
        MatrixLayout::RowMajor => rows[k / 4][k % 4],
        MatrixLayout::ColumnMajor => rows[k % 4][k / 4],
    })
}

#[wasm_bindgen_test]
fn from_matrix4_writes_the_core_rotation_for_both_layouts() {
    for (layout, code) in [(MatrixLayout::RowMajor, 0), (MatrixLayout::ColumnMajor, 1)] {
        let m = scaled(layout);
        done(from16(&m, code, 0, None));
        let core = Rotation::from_matrix4(&m, layout, MatrixOptions::default()).unwrap();
        assert_eq!(scratch_n(4), xyzw(&core));
        assert!(core.angle_to(&sample()) < 5e-16);
        done(from16(&m, code, 1, Some(0.0)));
        assert_eq!(scratch_n(4), xyzw(&core));
    }
}

#[wasm_bindgen_test]
fn from_matrix4_keeps_the_core_errors() {
    let mut m = scaled(MatrixLayout::RowMajor);
    m[1] += 0.3;
    let status = from16(&m, 0, 0, None);
    assert_eq!(status, 1);
    let e = kept();
    assert_eq!(
        (e.code.as_str(), e.range, e.index),
        ("not-orthogonal", true, None)
    );
    assert!(
        e.message.starts_with("the 3×3 part has a shear"),
        "{}",
        e.message
    );
    done(from16(&m, 0, 1, None));
    done(from16(&m, 0, 0, Some(1.0)));
    // The layout matters: row-major numbers read as columns put the translation in the last row.
    range_error(
        from16(&scaled(MatrixLayout::RowMajor), 1, 0, None),
        "the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column \
         is: the numbers look row-major; read them as row-major (the layout \"row-major\", the \
         format \"matrix4\")",
        "not-affine",
    );
    // Code 2, the rows of a nested array: the same rotation as row-major, and
    // a transposed matrix is called that (there is no layout to name).
    done(from16(&scaled(MatrixLayout::RowMajor), 2, 0, None));
    let core = Rotation::from_matrix4(
        &scaled(MatrixLayout::RowMajor),
        MatrixLayout::RowMajor,
        MatrixOptions::default(),
    )
    .unwrap();
    assert_eq!(scratch_n(4), xyzw(&core));
    range_error(
        from16(&scaled(MatrixLayout::ColumnMajor), 2, 0, None),
        "the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column \
         is: the rows look transposed (the translation in the last row); give the translation as \
         the last column",
        "not-affine",
    );
    let mut zero = scaled(MatrixLayout::RowMajor);
    for r in 0..3 {
        zero[4 * r + 2] = 0.0;
    }
    range_error(
        from16(&zero, 0, 1, None),
        "column 2 of the 3×3 part is zero (a zero scale), so the matrix has no rotation; give a \
         transform whose scales are all non-zero",
        "zero-scale",
    );
    let mut mirror = scaled(MatrixLayout::RowMajor);
    mirror[0] = -mirror[0];
    mirror[4] = -mirror[4];
    mirror[8] = -mirror[8];
    range_error(
        from16(&mirror, 0, 1, None),
        "not a rotation with scale: the normalised columns of the 3×3 part have det = -1.000 (a \
         reflection: a negative scale mirrors, which no rotation does); a rotation times positive \
         scales has det > 0",
        "not-a-rotation",
    );
    let mut nan = scaled(MatrixLayout::RowMajor);
    nan[14] = f64::NAN;
    range_error(
        from16(&nan, 0, 0, None),
        "matrix[3][2] is NaN; every number must be finite",
        "non-finite",
    );
    range_error(
        from16(&scaled(MatrixLayout::RowMajor), 0, 0, Some(-1.0)),
        "tolerance is -1; give a finite number >= 0",
        "invalid-tolerance",
    );
}

#[wasm_bindgen_test]
fn to_matrix4_writes_16_numbers_with_the_translation() {
    let r = sample();
    let [x, y, z, w] = r.to_quaternion_array(QuaternionOrder::Xyzw);
    for (layout, code) in [(MatrixLayout::RowMajor, 0), (MatrixLayout::ColumnMajor, 1)] {
        done(rotation_to_matrix4(x, y, z, w, 1.0, -2.0, 3.5, code));
        assert_eq!(
            scratch_n(16),
            r.to_matrix4(layout, [1.0, -2.0, 3.5]).to_vec()
        );
    }
    range_error(
        rotation_to_matrix4(x, y, z, w, 0.0, f64::INFINITY, 0.0, 0),
        "translation[1] is Infinity; every number must be finite",
        "non-finite",
    );
}

#[wasm_bindgen_test]
fn the_format_codes_are_32_and_33_with_stride_16() {
    assert_eq!(parse_format("matrix4"), 32);
    assert_eq!(parse_format("matrix4-row-major"), 32);
    assert_eq!(parse_format("matrix4-column-major"), 33);
    assert_eq!(codes::format(32), Format::Matrix4(MatrixLayout::RowMajor));
    assert_eq!(
        codes::format(33),
        Format::Matrix4(MatrixLayout::ColumnMajor)
    );
    assert_eq!((format_stride(32), format_stride(33)), (16, 16));
    assert_eq!(parse_format("matrix4-columns"), -1);
    let e = kept();
    assert_eq!(e.code, "unknown-format");
    assert!(
        e.message
            .contains("\"matrix4\" (4×4, row-major), \"matrix4-column-major\""),
        "{}",
        e.message
    );
}

/// `convert` through the export, as batch.ts calls it.
fn convert<T: Number>(
    input: &[T],
    from: &str,
    to: &str,
    orthonormalize: u32,
) -> Result<Vec<T>, Kept> {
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
        0,
        orthonormalize,
        None,
    ) {
        0 => Ok(read(a[1], out_length)),
        _ => Err(kept()),
    }
}

#[wasm_bindgen_test]
fn convert_matrix4_to_and_from_every_format_with_both_element_types() {
    let rotations: Vec<Rotation> = (0..5)
        .map(|i| {
            Rotation::from_rotation_vector([0.4 * i as f64 - 0.9, 0.3, -0.2 * i as f64]).unwrap()
        })
        .collect();
    let options = ConvertOptions::default();
    for m4 in ["matrix4", "matrix4-column-major"] {
        let layout = if m4 == "matrix4" {
            MatrixLayout::RowMajor
        } else {
            MatrixLayout::ColumnMajor
        };
        // Scaled and translated input.
        let input: Vec<f64> = rotations
            .iter()
            .flat_map(|r| {
                let m = r.to_matrix4_rows([1.0, 2.0, 3.0]);
                let s = [3.0, 1e-3, 40.0];
                let rows: [[f64; 4]; 4] = std::array::from_fn(|i| {
                    std::array::from_fn(|j| {
                        if i < 3 && j < 3 {
                            m[i][j] * s[j]
                        } else {
                            m[i][j]
                        }
                    })
                });
                let flat: [f64; 16] = std::array::from_fn(|k| match layout {
                    MatrixLayout::RowMajor => rows[k / 4][k % 4],
                    MatrixLayout::ColumnMajor => rows[k % 4][k / 4],
                });
                flat
            })
            .collect();
        let from = Format::parse(m4).unwrap();
        let mut names = format_names();
        names.extend(["matrix4".to_owned(), "matrix4-column-major".to_owned()]);
        for other in &names {
            let to = Format::parse(other).unwrap();
            let wide = convert(&input, m4, other, 0).unwrap();
            assert_eq!(
                wide,
                batch::convert(&input, from, to, &options).unwrap(),
                "{m4} -> {other}"
            );
            let narrow: Vec<f32> = input.iter().map(|v| *v as f32).collect();
            let got = convert(&narrow, m4, other, 0).unwrap();
            assert_eq!(
                got,
                batch::convert(&narrow, from, to, &options).unwrap(),
                "{m4} -> {other} f32"
            );
            // And back: every format into 4×4 (translation 0, last row 0 0 0 1).
            let encoded = batch::convert(&input, from, to, &options).unwrap();
            let back = convert(&encoded, other, m4, 0).unwrap();
            assert_eq!(
                back,
                batch::convert(&encoded, to, from, &options).unwrap(),
                "{other} -> {m4}"
            );
            for (chunk, want) in back.chunks(16).zip(&rotations) {
                let got = Rotation::from_matrix4(
                    &chunk.try_into().unwrap(),
                    layout,
                    MatrixOptions::default(),
                )
                .unwrap();
                assert!(got.angle_to(want) < 1e-14, "{other} -> {m4}");
                assert_eq!(
                    chunk[match layout {
                        MatrixLayout::RowMajor => 12,
                        MatrixLayout::ColumnMajor => 3,
                    }],
                    0.0
                );
                assert_eq!(chunk[15], 1.0);
            }
        }
    }
    // A bad element: its index, the elements before it written.
    let mut bad = sample()
        .to_matrix4(MatrixLayout::RowMajor, [0.0; 3])
        .repeat(3);
    bad[16 + 12] = 1.0;
    let e = convert(&bad, "matrix4", "quaternion", 0).unwrap_err();
    assert_eq!((e.code.as_str(), e.index), ("not-affine", Some(1)));
    let mut sheared = bad.clone();
    sheared[16 + 12] = 0.0;
    sheared[1] += 0.1;
    assert_eq!(
        convert(&sheared, "matrix4", "quaternion", 0)
            .unwrap_err()
            .code,
        "not-orthogonal"
    );
    assert!(convert(&sheared, "matrix4", "quaternion", 1).is_ok());
}
