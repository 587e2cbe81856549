//! Accuracy against the committed high-precision fixture
//! (`tests/fixtures/accuracy.json`, written by
//! `scripts/generate_accuracy_fixture.py` with mpmath at 40 digits).
//!
//! The error of a case is the geodesic angle between the exact rotation and
//! the rotation the output represents. Quaternion outputs are compared
//! directly (the truth is a double-double, so the measurement itself is
//! exact to a tiny fraction of an ulp); matrix, axis-angle, rotation-vector
//! and Euler outputs are first turned back into a quaternion in `f64`, which
//! adds at most a few 1e-17 rad. Every case must be within 2e-15 rad.
//! Run with `--nocapture` to see the worst error per category and operation.

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::{EulerSequence, MatrixOptions, Quaternion, Rotation};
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
    operation: String,
    input: Vec<f64>,
    sequence: Option<String>,
    gimbal_lock: Option<bool>,
    truth_hi: [f64; 4],
    truth_lo: [f64; 4],
}

fn quaternion(w: &[f64]) -> Rotation {
    Rotation::from_quaternion(Quaternion {
        w: w[0],
        x: w[1],
        y: w[2],
        z: w[3],
    })
    .unwrap()
}

fn matrix(m: &[f64]) -> [[f64; 3]; 3] {
    [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
}

/// The rotation a matrix output stands for: the nearest rotation to it.
fn rotation_of_matrix(m: &[[f64; 3]; 3]) -> Rotation {
    Rotation::from_matrix_with(
        m,
        MatrixOptions {
            orthonormalize: true,
            tolerance: 0.0,
        },
    )
    .unwrap()
}

/// Runs one case: the rotation the output represents, and the lock flag if any.
fn run(case: &Case) -> (Rotation, Option<bool>) {
    let x = &case.input;
    let sequence = || EulerSequence::parse(case.sequence.as_deref().unwrap()).unwrap();
    match case.operation.as_str() {
        "quaternion_to_matrix" => (rotation_of_matrix(&quaternion(x).to_matrix()), None),
        "quaternion_to_axis_angle" => {
            let a = quaternion(x).to_axis_angle();
            (Rotation::from_axis_angle(a.axis, a.angle).unwrap(), None)
        }
        "quaternion_to_rotation_vector" => (
            Rotation::from_rotation_vector(quaternion(x).to_rotation_vector()).unwrap(),
            None,
        ),
        "matrix_to_quaternion" => {
            let r = Rotation::from_matrix(&matrix(x)).unwrap();
            (
                quaternion(&{
                    let q = r.to_quaternion();
                    [q.w, q.x, q.y, q.z]
                }),
                None,
            )
        }
        "matrix_to_axis_angle" => {
            let a = Rotation::from_matrix(&matrix(x)).unwrap().to_axis_angle();
            (Rotation::from_axis_angle(a.axis, a.angle).unwrap(), None)
        }
        "axis_angle_to_quaternion" => (
            Rotation::from_axis_angle([x[0], x[1], x[2]], x[3]).unwrap(),
            None,
        ),
        "rotation_vector_to_quaternion" => (
            Rotation::from_rotation_vector([x[0], x[1], x[2]]).unwrap(),
            None,
        ),
        "euler_to_quaternion" => (
            Rotation::from_euler(sequence(), [x[0], x[1], x[2]]).unwrap(),
            None,
        ),
        "quaternion_to_euler" => {
            let e = quaternion(x).to_euler(sequence());
            (
                Rotation::from_euler(e.sequence, e.angles).unwrap(),
                Some(e.gimbal_lock),
            )
        }
        "matrix_to_euler" => {
            let e = Rotation::from_matrix(&matrix(x))
                .unwrap()
                .to_euler(sequence());
            (
                Rotation::from_euler(e.sequence, e.angles).unwrap(),
                Some(e.gimbal_lock),
            )
        }
        "slerp" => (
            quaternion(&x[0..4])
                .slerp(&quaternion(&x[4..8]), x[8])
                .unwrap(),
            None,
        ),
        other => panic!("unknown operation {other}"),
    }
}

#[test]
fn every_fixture_case_is_within_2e_15_radians() {
    let fixture: Fixture = read_fixture("accuracy.json");
    assert!(fixture.digits >= 40);
    assert!(
        fixture.cases.len() > 1000,
        "the fixture has {} cases",
        fixture.cases.len()
    );
    let mut worst: BTreeMap<(String, String), (f64, usize)> = BTreeMap::new();
    let mut failures = Vec::new();
    for (index, case) in fixture.cases.iter().enumerate() {
        let (rotation, lock) = run(case);
        let error = geodesic_error(&rotation, &case.truth_hi, &case.truth_lo);
        let entry = worst
            .entry((case.category.clone(), case.operation.clone()))
            .or_insert((0.0, 0));
        entry.0 = entry.0.max(error);
        entry.1 += 1;
        if error.is_nan() || error > BUDGET {
            failures.push(format!(
                "case {index} ({} {}): error {error:e} rad, input {:?}",
                case.category, case.operation, case.input
            ));
        }
        if let (Some(expected), Some(got)) = (case.gimbal_lock, lock) {
            if expected != got {
                failures.push(format!(
                    "case {index} ({} {} {:?}): gimbal_lock {got}, expected {expected}",
                    case.category, case.operation, case.sequence
                ));
            }
        }
    }
    let mut by_category: BTreeMap<&str, f64> = BTreeMap::new();
    println!(
        "{:<24} {:<32} {:>6} {:>12}",
        "category", "operation", "cases", "max error"
    );
    for ((category, operation), (error, count)) in &worst {
        println!("{category:<24} {operation:<32} {count:>6} {error:>12.3e}");
        let e = by_category.entry(category).or_insert(0.0);
        *e = e.max(*error);
    }
    println!("\nworst per category:");
    for (category, error) in &by_category {
        println!("{category:<24} {error:.3e} rad");
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
