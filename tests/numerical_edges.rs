//! Numerical edges against the committed high-precision fixture
//! `tests/fixtures/edges.json` (written by `scripts/generate_edge_fixture.py`,
//! mpmath at 60 digits, 420 for the subnormal and huge-angle cases): quaternions
//! of length 1e-300 … 1e300, matrices with 1e-12 noise, angles of 1e6 rad and
//! more, degrees up to 1e20, and subnormal components; each through the scalar
//! API and the batch kernels. Plus the inputs that must be refused, with the
//! error they get.
//!
//! The error of a case is the geodesic angle between the exact rotation of the
//! f64 inputs and the rotation the output represents (outputs other than a
//! quaternion are turned back into one, as in `tests/accuracy.rs`). Budgets:
//!
//! - 2e-15 rad, the accuracy fixture's budget, for scaled quaternions (the
//!   norm is scaled by powers of two, exactly, so the scale costs nothing),
//!   noisy matrices (the nearest rotation is well conditioned: the noise moves
//!   it, but the answer is the nearest rotation *of the matrix given*, to
//!   rounding) and every angle given exactly, however large (1e300 rad,
//!   1e20°: sin and cos of an exact f64 are correctly reduced; degrees are
//!   reduced modulo 360 exactly).
//! - 2e-15 rad + 2 ulp(|v|) for rotation vectors of length 1e6 and more: the
//!   angle is |v|, which f64 must round, so no method can do better than the
//!   ulp of the length (2.3e-10 rad at 1e6).
//! - 8ε·θ + 2e-322 rad for the subnormal cases (θ the exact angle, tiny): the
//!   rotation angle keeps its relative accuracy down to ~1e-300 and the
//!   absolute one of a few subnormal ulps (4.9e-324 each) below that.
//!
//! Run with `--nocapture` for the worst error per category and operation.

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::batch::{compose_quaternions, convert, ConvertOptions, Format};
use rotations::{
    AngleUnit, Error, EulerSequence, MatrixOptions, Quaternion, QuaternionOrder, Rotation,
};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    category: String,
    operation: String,
    input: Vec<f64>,
    sequence: Option<String>,
    degrees: Option<bool>,
    truth_hi: [f64; 4],
    truth_lo: [f64; 4],
}

fn wxyz(w: &[f64]) -> Rotation {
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
fn of_matrix(m: &[f64]) -> Rotation {
    Rotation::from_matrix_with(
        &matrix(m),
        MatrixOptions {
            orthonormalize: true,
            tolerance: 0.0,
        },
    )
    .unwrap()
}

fn of_euler(sequence: EulerSequence, angles: [f64; 3]) -> Rotation {
    Rotation::from_euler(sequence, angles).unwrap()
}

fn batch(case: &Case, from: &str, to: &str) -> Vec<f64> {
    let options = ConvertOptions {
        unit: if case.degrees == Some(true) {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        ..ConvertOptions::default()
    };
    convert(
        &case.input,
        Format::parse(from).unwrap(),
        Format::parse(to).unwrap(),
        &options,
    )
    .unwrap_or_else(|e| panic!("{} {:?}: {e}", case.operation, case.input))
}

/// Runs one case: the rotation its output represents.
fn run(case: &Case) -> Rotation {
    let x = &case.input;
    let sequence = || EulerSequence::parse(case.sequence.as_deref().unwrap()).unwrap();
    let euler_format = || format!("euler-{}", case.sequence.as_deref().unwrap());
    match case.operation.as_str() {
        "quaternion_to_matrix" => of_matrix(&rotations_flat(wxyz(x).to_matrix())),
        "quaternion_to_axis_angle" => {
            let a = wxyz(x).to_axis_angle();
            Rotation::from_axis_angle(a.axis, a.angle).unwrap()
        }
        "quaternion_to_rotation_vector" => {
            Rotation::from_rotation_vector(wxyz(x).to_rotation_vector()).unwrap()
        }
        "quaternion_to_euler" => {
            let e = wxyz(x).to_euler(sequence());
            of_euler(e.sequence, e.angles)
        }
        "matrix_to_quaternion" => {
            Rotation::from_matrix(&matrix(x)).unwrap_or_else(|e| panic!("{x:?}: {e}"))
        }
        "matrix_to_euler" => {
            let e = Rotation::from_matrix(&matrix(x))
                .unwrap()
                .to_euler(sequence());
            of_euler(e.sequence, e.angles)
        }
        "axis_angle_to_quaternion" => Rotation::from_axis_angle([x[0], x[1], x[2]], x[3]).unwrap(),
        "rotation_vector_to_quaternion" => {
            Rotation::from_rotation_vector([x[0], x[1], x[2]]).unwrap()
        }
        "euler_to_quaternion" => of_euler(sequence(), [x[0], x[1], x[2]]),
        "batch_quaternion_to_matrix" => of_matrix(&batch(case, "quaternion-wxyz", "matrix")),
        "batch_quaternion_to_euler" => {
            let a = batch(case, "quaternion-wxyz", &euler_format());
            of_euler(sequence(), [a[0], a[1], a[2]])
        }
        "batch_matrix_to_quaternion" => {
            let q = batch(case, "matrix", "quaternion");
            wxyz(&[q[3], q[0], q[1], q[2]])
        }
        "batch_axis_angle_to_quaternion"
        | "batch_rotation_vector_to_quaternion"
        | "batch_euler_to_quaternion" => {
            let from = match case.operation.as_str() {
                "batch_axis_angle_to_quaternion" => "axis-angle".to_owned(),
                "batch_rotation_vector_to_quaternion" => "rotation-vector".to_owned(),
                _ => euler_format(),
            };
            let q = batch(case, &from, "quaternion-wxyz");
            wxyz(&q)
        }
        "batch_compose" => {
            let xyzw = |q: &[f64]| [q[1], q[2], q[3], q[0]];
            let q = compose_quaternions(&xyzw(&x[0..4]), &xyzw(&x[4..8])).unwrap();
            wxyz(&[q[3], q[0], q[1], q[2]])
        }
        other => panic!("unknown operation {other}"),
    }
}

fn rotations_flat(m: [[f64; 3]; 3]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn ulp(x: f64) -> f64 {
    let x = x.abs();
    f64::from_bits(x.to_bits() + 1) - x
}

/// The budget of a case (module documentation).
fn budget(case: &Case) -> f64 {
    let x = &case.input;
    match case.category.as_str() {
        "subnormal" => {
            let [w, vx, vy, vz] = case.truth_hi;
            let theta = 2.0 * (vx.hypot(vy).hypot(vz)).atan2(w);
            8.0 * f64::EPSILON * theta + 2e-322
        }
        "huge_angle" if case.operation.contains("rotation_vector") => {
            2e-15 + 2.0 * ulp(x[0].hypot(x[1]).hypot(x[2]))
        }
        _ => 2e-15,
    }
}

#[test]
fn every_edge_case_is_within_its_budget() {
    let fixture: Fixture = read_fixture("edges.json");
    assert!(fixture.cases.len() > 300, "{} cases", fixture.cases.len());
    let mut worst: BTreeMap<(String, String), (f64, f64, usize)> = BTreeMap::new();
    let mut failures = Vec::new();
    for (index, case) in fixture.cases.iter().enumerate() {
        let rotation = run(case);
        let error = geodesic_error(&rotation, &case.truth_hi, &case.truth_lo);
        let allowed = budget(case);
        let entry = worst
            .entry((case.category.clone(), case.operation.clone()))
            .or_insert((0.0, 0.0, 0));
        // Worst as a share of the budget, and its error.
        if error / allowed > entry.1 {
            entry.0 = error;
            entry.1 = error / allowed;
        }
        entry.2 += 1;
        if !(error <= allowed) {
            failures.push(format!(
                "case {index} ({} {} {:?}): error {error:e} > {allowed:e} rad; input {:?}",
                case.category, case.operation, case.sequence, case.input
            ));
        }
    }
    println!(
        "{:<18} {:<38} {:>5} {:>12} {:>10}",
        "category", "operation", "cases", "worst (rad)", "of budget"
    );
    for ((category, operation), (error, share, count)) in &worst {
        println!(
            "{category:<18} {operation:<38} {count:>5} {error:>12.2e} {:>9.1}%",
            100.0 * share
        );
    }
    assert!(
        failures.is_empty(),
        "{} cases over budget:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// What must be refused at the edges, and how.
#[test]
fn edge_inputs_that_are_refused_get_a_clear_error() {
    // A matrix with noise beyond the default tolerance: refused, with the fix in the message;
    // accepted with orthonormalize, as the nearest rotation.
    let noisy = [[1.0, 1e-4, 0.0], [-2e-4, 1.0, 3e-4], [0.0, 0.0, 1.0]];
    let e = Rotation::from_matrix(&noisy).unwrap_err();
    assert!(matches!(e, Error::NotOrthogonal { .. }), "{e:?}");
    assert!(e.to_string().contains("orthonormalize: true"), "{e}");
    let cleaned = Rotation::from_matrix_with(
        &noisy,
        MatrixOptions {
            orthonormalize: true,
            ..MatrixOptions::default()
        },
    )
    .unwrap();
    assert!(cleaned.to_axis_angle().angle < 3e-4);
    // 1e-12 noise with tolerance 0 is refused too (the tolerance is honoured exactly).
    let slight = [[1.0, 1e-12, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        Rotation::from_matrix_with(
            &slight,
            MatrixOptions {
                tolerance: 0.0,
                ..MatrixOptions::default()
            }
        ),
        Err(Error::NotOrthogonal { .. })
    ));
    assert!(Rotation::from_matrix(&slight).is_ok());

    // Zero and non-finite inputs.
    for q in [[0.0; 4], [0.0, 0.0, 0.0, -0.0]] {
        assert!(matches!(
            Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw),
            Err(Error::ZeroLength { .. })
        ));
    }
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = Rotation::from_axis_angle([0.0, 0.0, 1.0], bad).unwrap_err();
        assert!(matches!(e, Error::NonFinite { .. }), "{e:?}");
        assert!(
            Rotation::from_quaternion_array([1.0, 0.0, 0.0, bad], QuaternionOrder::Wxyz).is_err()
        );
        assert!(
            Rotation::from_euler(EulerSequence::parse("ZYX").unwrap(), [0.0, bad, 0.0]).is_err()
        );
    }
    // A rotation vector whose length overflows f64 is an Overflow error, not a NaN rotation.
    let e = Rotation::from_rotation_vector([1.7e308, 1.7e308, 0.0]).unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    // Largest components that still work: f64::MAX everywhere normalises exactly.
    let big = Rotation::from_quaternion_array([f64::MAX; 4], QuaternionOrder::Xyzw).unwrap();
    assert_eq!(
        big.to_quaternion(),
        Quaternion {
            w: 0.5,
            x: 0.5,
            y: 0.5,
            z: 0.5
        }
    );
    let tiny =
        Rotation::from_quaternion_array([5e-324, 0.0, 0.0, 5e-324], QuaternionOrder::Xyzw).unwrap();
    let q = tiny.to_quaternion();
    assert!(
        (q.w - std::f64::consts::FRAC_1_SQRT_2).abs() <= 2.3e-16 && (q.x - q.w).abs() <= 2.3e-16,
        "{q:?}"
    );
    // Rotating a vector near f64::MAX: exact, or Overflow when the result cannot be represented.
    let turn = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    assert!(matches!(
        turn.apply([f64::MAX, f64::MAX, 0.0]),
        Err(Error::Overflow { .. })
    ));
    let v = turn.apply([1e308, 0.0, 0.0]).unwrap();
    assert!((v[0] - 1e308 * std::f64::consts::FRAC_1_SQRT_2).abs() <= 1e308 * 4e-16);
}
