//! Accuracy of `RigidTransform` against the committed high-precision fixture
//! (`tests/fixtures/rigid.json`, written by `scripts/generate_rigid_fixture.py`
//! with mpmath at 40 digits, more where the exp/log coefficients cancel):
//! exp coords both ways (near zero rotation: 1e-8, 1e-12, 1e-300 rad; near
//! π), dual quaternions both ways (scipy's normalisation of non-unit,
//! non-orthogonal input), 4×4 matrices, compose / inverse / apply, pow,
//! screw interpolation against the exact screw motion, and the round trip
//! matrix → dual quaternion → exp coords → transform.
//!
//! Errors: the rotation as the geodesic angle to the exact rotation (rad,
//! budget 2e-15); a rotation vector (`to_exp_coords`) as `|ω − ω_exact|`
//! (rad, same budget); a translation (or a point, or the `u` of exp coords,
//! or twice the dual part) as `max |xᵢ − exactᵢ|` in ulps of the case's
//! `scale` — the largest absolute translation-like coordinate among the
//! inputs and the exact result — budget 4 ulp. `--nocapture` prints the
//! worst per category and operation.

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::{MatrixLayout, MatrixOptions, QuaternionOrder, RigidTransform, Rotation};
use serde::Deserialize;

const ROTATION_BUDGET: f64 = 2e-15;
const TRANSLATION_BUDGET_ULPS: f64 = 4.0;

#[derive(Deserialize)]
struct Fixture {
    digits: u32,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    category: String,
    operation: String,
    input: Vec<f64>,
    parameter: f64,
    rotation_hi: [f64; 4],
    rotation_lo: [f64; 4],
    translation_hi: [f64; 3],
    translation_lo: [f64; 3],
    scale: f64,
    vector_hi: Option<[f64; 3]>,
    vector_lo: Option<[f64; 3]>,
    dual_hi: Option<[f64; 4]>,
    dual_lo: Option<[f64; 4]>,
}

/// The transform of 7 numbers `qx, qy, qz, qw, tx, ty, tz`.
fn transform(x: &[f64]) -> RigidTransform {
    let q =
        Rotation::from_quaternion_array([x[0], x[1], x[2], x[3]], QuaternionOrder::Xyzw).unwrap();
    RigidTransform::from_components([x[4], x[5], x[6]], q).unwrap()
}

/// The spacing of f64 at `scale` (> 0).
fn ulp(scale: f64) -> f64 {
    let s = scale.abs();
    f64::from_bits(s.to_bits() + 1) - s
}

/// `max |xᵢ − (hiᵢ + loᵢ)|`, in `unit`s.
fn distance<const N: usize>(x: &[f64; N], hi: &[f64; N], lo: &[f64; N], unit: f64) -> f64 {
    (0..N).fold(0.0_f64, |m, i| m.max(((x[i] - hi[i]) - lo[i]).abs() / unit))
}

/// `|x − (hi + lo)|` (Euclidean).
fn euclidean(x: &[f64; 3], hi: &[f64; 3], lo: &[f64; 3]) -> f64 {
    (0..3)
        .map(|i| ((x[i] - hi[i]) - lo[i]).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[derive(Default)]
struct Worst {
    rotation: f64,
    translation_ulps: f64,
    count: usize,
}

#[test]
fn rigid_accuracy() {
    let fixture: Fixture = read_fixture("rigid.json");
    assert_eq!(fixture.digits, 40);
    assert!(fixture.cases.len() >= 1500);
    let mut worst: BTreeMap<(String, String), Worst> = BTreeMap::new();
    let mut failures = Vec::new();
    for case in &fixture.cases {
        let (rh, rl) = (&case.rotation_hi, &case.rotation_lo);
        let (th, tl) = (&case.translation_hi, &case.translation_lo);
        let unit = ulp(case.scale);
        let x = &case.input;
        let of = |tf: &RigidTransform| {
            (
                geodesic_error(&tf.rotation(), rh, rl),
                distance(&tf.translation(), th, tl, unit),
            )
        };
        let (rotation, translation) = match case.operation.as_str() {
            "from_exp_coords" => {
                of(&RigidTransform::from_exp_coords(x[..6].try_into().unwrap()).unwrap())
            }
            "to_exp_coords" => {
                let v = transform(x).to_exp_coords().unwrap();
                let omega: [f64; 3] = v[..3].try_into().unwrap();
                let u: [f64; 3] = v[3..].try_into().unwrap();
                let (vh, vl) = (case.vector_hi.unwrap(), case.vector_lo.unwrap());
                (euclidean(&omega, &vh, &vl), distance(&u, th, tl, unit))
            }
            "from_dual_quaternion" => {
                let dq: [f64; 8] = x[..8].try_into().unwrap();
                let a = RigidTransform::from_dual_quaternion(dq, QuaternionOrder::Xyzw).unwrap();
                let wxyz = [x[3], x[0], x[1], x[2], x[7], x[4], x[5], x[6]];
                let b = RigidTransform::from_dual_quaternion(wxyz, QuaternionOrder::Wxyz).unwrap();
                assert_eq!(a, b);
                of(&a)
            }
            "to_dual_quaternion" => {
                let tf = transform(x);
                let dq = tf.to_dual_quaternion(QuaternionOrder::Xyzw);
                let wxyz = tf.to_dual_quaternion(QuaternionOrder::Wxyz);
                assert_eq!(
                    wxyz,
                    [dq[3], dq[0], dq[1], dq[2], dq[7], dq[4], dq[5], dq[6]]
                );
                assert!(dq[3] >= 0.0);
                let real = Rotation::from_quaternion_array(
                    [dq[0], dq[1], dq[2], dq[3]],
                    QuaternionOrder::Xyzw,
                )
                .unwrap();
                let dual: [f64; 4] = dq[4..].try_into().unwrap();
                let twice = dual.map(|v| 2.0 * v);
                let (dh, dl) = (case.dual_hi.unwrap(), case.dual_lo.unwrap());
                let (dh, dl) = (dh.map(|v| 2.0 * v), dl.map(|v| 2.0 * v));
                (
                    geodesic_error(&real, rh, rl),
                    distance(&twice, &dh, &dl, unit),
                )
            }
            "from_matrix4" => {
                let m: [f64; 16] = x[..16].try_into().unwrap();
                let o = MatrixOptions::default();
                let a = RigidTransform::from_matrix4(&m, MatrixLayout::RowMajor, o).unwrap();
                let columns: [f64; 16] = std::array::from_fn(|k| m[4 * (k % 4) + k / 4]);
                let b =
                    RigidTransform::from_matrix4(&columns, MatrixLayout::ColumnMajor, o).unwrap();
                assert_eq!(a, b);
                of(&a)
            }
            "compose" => of(&transform(&x[..7]).compose(&transform(&x[7..])).unwrap()),
            "inverse" => of(&transform(x).inverse().unwrap()),
            "apply" => {
                let p = transform(x).apply([x[7], x[8], x[9]]).unwrap();
                (0.0, distance(&p, th, tl, unit))
            }
            "pow" => of(&transform(x).pow(case.parameter).unwrap()),
            "interpolate" => of(&transform(&x[..7])
                .interpolate(&transform(&x[7..]), case.parameter)
                .unwrap()),
            "round_trip" => {
                let start = transform(x);
                let m = RigidTransform::from_matrix4(
                    &start.to_matrix4(MatrixLayout::ColumnMajor),
                    MatrixLayout::ColumnMajor,
                    MatrixOptions::default(),
                )
                .unwrap();
                let dq = m.to_dual_quaternion(QuaternionOrder::Wxyz);
                let d = RigidTransform::from_dual_quaternion(dq, QuaternionOrder::Wxyz).unwrap();
                let e = RigidTransform::from_exp_coords(d.to_exp_coords().unwrap()).unwrap();
                of(&e)
            }
            other => panic!("unknown operation {other}"),
        };
        if rotation > ROTATION_BUDGET || translation > TRANSLATION_BUDGET_ULPS {
            failures.push(format!(
                "{} {} (parameter {}): rotation {rotation:e} rad, translation {translation} ulp of {:e}, input {:?}",
                case.category, case.operation, case.parameter, case.scale, case.input
            ));
        }
        let w = worst
            .entry((case.operation.clone(), case.category.clone()))
            .or_default();
        w.rotation = w.rotation.max(rotation);
        w.translation_ulps = w.translation_ulps.max(translation);
        w.count += 1;
    }
    println!(
        "{:<22} {:<10} {:>6} {:>14} {:>18}",
        "operation", "category", "cases", "rotation (rad)", "translation (ulp)"
    );
    for ((operation, category), w) in &worst {
        println!(
            "{operation:<22} {category:<10} {:>6} {:>14.3e} {:>18.2}",
            w.count, w.rotation, w.translation_ulps
        );
    }
    assert!(
        failures.is_empty(),
        "{} cases over budget:\n{}",
        failures.len(),
        failures
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
