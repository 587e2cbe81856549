//! Accuracy of the 4×4 transforms against the committed high-precision
//! fixture (`tests/fixtures/matrix4.json`, written by
//! `scripts/generate_matrix4_fixture.py` with mpmath at 40 digits): affine
//! `T·R·S` with scales 1e-6 … 1e6 (uniform and per axis), with translation,
//! near π, near 0, slightly and strongly sheared, read by
//! `Rotation::from_matrix4` (both layouts) and by the batch formats
//! `"matrix4"` and `"matrix4-column-major"` (f64); and quaternions written by
//! `to_matrix4` / the batch format. Error: the geodesic angle to the exact
//! rotation; budget 2e-15 rad. `--nocapture` prints the worst per category.

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::batch::{convert, ConvertOptions, Format};
use rotations::{MatrixLayout, MatrixOptions, Quaternion, QuaternionOrder, Rotation};
use serde::Deserialize;

const BUDGET: f64 = 2e-15;

#[derive(Deserialize)]
struct Fixture {
    digits: u32,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    category: String,
    input: Vec<f64>,
    orthonormalize: bool,
    truth_hi: [f64; 4],
    truth_lo: [f64; 4],
}

fn options(case: &Case) -> MatrixOptions {
    MatrixOptions {
        orthonormalize: case.orthonormalize,
        ..MatrixOptions::default()
    }
}

fn transpose(m: &[f64]) -> [f64; 16] {
    std::array::from_fn(|k| m[4 * (k % 4) + k / 4])
}

fn from_xyzw(q: &[f64]) -> Rotation {
    Rotation::from_quaternion_array([q[0], q[1], q[2], q[3]], QuaternionOrder::Xyzw).unwrap()
}

/// The rotation a 4×4 output stands for: the nearest rotation to its 3×3 part.
fn rotation_of_output(m: &[f64; 16], layout: MatrixLayout) -> Rotation {
    let clean = MatrixOptions {
        orthonormalize: true,
        tolerance: 0.0,
    };
    let rows = match layout {
        MatrixLayout::RowMajor => *m,
        MatrixLayout::ColumnMajor => transpose(m),
    };
    assert_eq!([rows[3], rows[7], rows[11]], [0.0; 3]);
    assert_eq!(rows[12..], [0.0, 0.0, 0.0, 1.0]);
    let m3 = [
        [rows[0], rows[1], rows[2]],
        [rows[4], rows[5], rows[6]],
        [rows[8], rows[9], rows[10]],
    ];
    Rotation::from_matrix_with(&m3, clean).unwrap()
}

#[test]
fn matrix4_accuracy() {
    let fixture: Fixture = read_fixture("matrix4.json");
    assert_eq!(fixture.digits, 40);
    assert!(fixture.cases.len() >= 1000);
    let mut worst: BTreeMap<(String, &str), (f64, usize)> = BTreeMap::new();
    let mut record = |case: &Case, api: &'static str, error: f64| {
        assert!(
            error <= BUDGET,
            "{} via {api}: {error:e} rad > {BUDGET:e}, input {:?}",
            case.category,
            case.input
        );
        let entry = worst
            .entry((case.category.clone(), api))
            .or_insert((0.0, 0));
        entry.0 = entry.0.max(error);
        entry.1 += 1;
    };
    let xyzw = Format::parse("quaternion").unwrap();
    let rows_format = Format::parse("matrix4").unwrap();
    let columns_format = Format::parse("matrix4-column-major").unwrap();
    for case in &fixture.cases {
        let (hi, lo) = (&case.truth_hi, &case.truth_lo);
        if case.category == "to_matrix4" {
            let q = &case.input;
            let r = Rotation::from_quaternion(Quaternion {
                w: q[0],
                x: q[1],
                y: q[2],
                z: q[3],
            })
            .unwrap();
            for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
                let m = r.to_matrix4(layout, [0.0; 3]);
                record(
                    case,
                    "object",
                    geodesic_error(&rotation_of_output(&m, layout), hi, lo),
                );
            }
            let flat = [q[1], q[2], q[3], q[0]];
            for (format, layout) in [
                (rows_format, MatrixLayout::RowMajor),
                (columns_format, MatrixLayout::ColumnMajor),
            ] {
                let out = convert(&flat, xyzw, format, &ConvertOptions::default()).unwrap();
                let m: [f64; 16] = out.try_into().unwrap();
                record(
                    case,
                    "batch",
                    geodesic_error(&rotation_of_output(&m, layout), hi, lo),
                );
            }
            continue;
        }
        let rows: [f64; 16] = case.input.clone().try_into().unwrap();
        let columns = transpose(&rows);
        let o = options(case);
        let a = Rotation::from_matrix4(&rows, MatrixLayout::RowMajor, o).unwrap();
        let b = Rotation::from_matrix4(&columns, MatrixLayout::ColumnMajor, o).unwrap();
        assert_eq!(a.to_quaternion(), b.to_quaternion());
        record(case, "object", geodesic_error(&a, hi, lo));
        let batch_options = ConvertOptions {
            matrix: o,
            ..ConvertOptions::default()
        };
        for (format, input) in [(rows_format, &rows), (columns_format, &columns)] {
            let q = convert(&input[..], format, xyzw, &batch_options).unwrap();
            record(case, "batch", geodesic_error(&from_xyzw(&q), hi, lo));
        }
    }
    // The batch over a whole category at once (the loops, not only one element).
    let mut by_category: BTreeMap<(&str, bool), Vec<&Case>> = BTreeMap::new();
    for case in fixture.cases.iter().filter(|c| c.category != "to_matrix4") {
        by_category
            .entry((&case.category, case.orthonormalize))
            .or_default()
            .push(case);
    }
    for ((_, orthonormalize), cases) in &by_category {
        let flat: Vec<f64> = cases.iter().flat_map(|c| c.input.iter().copied()).collect();
        let o = ConvertOptions {
            matrix: MatrixOptions {
                orthonormalize: *orthonormalize,
                ..MatrixOptions::default()
            },
            ..ConvertOptions::default()
        };
        let q = convert(&flat, rows_format, xyzw, &o).unwrap();
        for (case, q) in cases.iter().zip(q.chunks_exact(4)) {
            record(
                case,
                "batch",
                geodesic_error(&from_xyzw(q), &case.truth_hi, &case.truth_lo),
            );
        }
    }
    println!(
        "{:<18} {:<8} {:>6} {:>12}",
        "category", "api", "cases", "worst (rad)"
    );
    for ((category, api), (error, count)) in &worst {
        println!("{category:<18} {api:<8} {count:>6} {error:>12.3e}");
    }
}
