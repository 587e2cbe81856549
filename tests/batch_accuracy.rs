//! The batch kernels against the high-precision fixture
//! (`tests/fixtures/accuracy.json`): the tight loops for quaternion ↔
//! matrix, Euler ↔ quaternion and slerp, in f64, within the same 2e-15 rad
//! as the scalar API. Compose and rotate have no fixture; they are checked
//! against the scalar API in tests/batch.rs.
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::{geodesic_error, read_fixture};

use rotations::batch::{convert, slerp_quaternions, ConvertOptions, Format};
use rotations::{Quaternion, Rotation};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    operation: String,
    input: Vec<f64>,
    sequence: Option<String>,
    truth_hi: [f64; 4],
    truth_lo: [f64; 4],
}

/// wxyz → xyzw
fn xyzw(q: &[f64]) -> [f64; 4] {
    [q[1], q[2], q[3], q[0]]
}

#[test]
fn batch_kernels_are_as_exact_as_the_scalar_api() {
    let fixture: Fixture = read_fixture("accuracy.json");
    let options = ConvertOptions::default();
    let quaternion = Format::parse("quaternion").unwrap();
    let matrix = Format::parse("matrix").unwrap();
    let mut checked = 0;
    let mut worst = 0.0f64;
    for case in &fixture.cases {
        let x = &case.input;
        let out_quaternion = |q: &[f64]| {
            Rotation::from_quaternion(Quaternion {
                w: q[3],
                x: q[0],
                y: q[1],
                z: q[2],
            })
            .unwrap()
        };
        let rotation = match case.operation.as_str() {
            "quaternion_to_matrix" => {
                let m = convert(&xyzw(x), quaternion, matrix, &options).unwrap();
                Rotation::from_matrix_with(
                    &[[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]],
                    rotations::MatrixOptions {
                        orthonormalize: true,
                        tolerance: 0.0,
                    },
                )
                .unwrap()
            }
            "matrix_to_quaternion" => {
                out_quaternion(&convert(x, matrix, quaternion, &options).unwrap())
            }
            "euler_to_quaternion" => {
                let euler =
                    Format::parse(&format!("euler-{}", case.sequence.as_deref().unwrap())).unwrap();
                out_quaternion(&convert(x, euler, quaternion, &options).unwrap())
            }
            "quaternion_to_euler" => {
                let sequence = case.sequence.as_deref().unwrap();
                let euler = Format::parse(&format!("euler-{sequence}")).unwrap();
                let angles = convert(&xyzw(x), quaternion, euler, &options).unwrap();
                Rotation::from_euler(sequence.parse().unwrap(), [angles[0], angles[1], angles[2]])
                    .unwrap()
            }
            "slerp" => {
                out_quaternion(&slerp_quaternions(&xyzw(&x[0..4]), &xyzw(&x[4..8]), x[8]).unwrap())
            }
            _ => continue,
        };
        let error = geodesic_error(&rotation, &case.truth_hi, &case.truth_lo);
        assert!(
            error <= 2e-15,
            "{} {:?}: error {error:e}",
            case.operation,
            case.input
        );
        worst = worst.max(error);
        checked += 1;
    }
    assert!(checked > 1000, "{checked} cases");
    println!("{checked} cases through the batch kernels, worst {worst:.3e} rad");
}
