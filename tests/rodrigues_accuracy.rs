//! Accuracy of modified Rodrigues parameters and Rodrigues (Gibbs) vectors
//! against the committed high-precision fixture (`tests/fixtures/rodrigues.json`,
//! written by `scripts/generate_rodrigues_fixture.py` with mpmath at 40 digits),
//! through the object API (`Rotation`) and the batch API (`batch::convert`).
//!
//! The error of a case is the geodesic angle between the exact rotation and
//! the rotation the output represents: a quaternion output directly, MRP and
//! Gibbs outputs turned back into a rotation by the crate's own (accurate)
//! inverse. Every case must be within 2e-15 rad; MRP outputs must have
//! |p| <= 1. Run with `--nocapture` to see the worst error per category.

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::batch::{convert, ConvertOptions, Format};
use rotations::{Quaternion, Rotation};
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

fn three(x: &[f64]) -> [f64; 3] {
    [x[0], x[1], x[2]]
}

/// The formats of an operation's input and output.
fn formats(operation: &str) -> (Format, Format) {
    let f = |name| Format::parse(name).unwrap();
    match operation {
        "modified_rodrigues_to_quaternion" => (f("modified-rodrigues"), f("quaternion-wxyz")),
        "quaternion_to_modified_rodrigues" => (f("quaternion-wxyz"), f("modified-rodrigues")),
        "rodrigues_to_quaternion" => (f("rodrigues"), f("quaternion-wxyz")),
        "quaternion_to_rodrigues" => (f("quaternion-wxyz"), f("rodrigues")),
        other => panic!("unknown operation {other}"),
    }
}

/// The output of one case through the object API, as the numbers of its output format.
fn object_output(case: &Case) -> Vec<f64> {
    let x = &case.input;
    match case.operation.as_str() {
        "modified_rodrigues_to_quaternion" => {
            let q = Rotation::from_modified_rodrigues(three(x))
                .unwrap()
                .to_quaternion();
            vec![q.w, q.x, q.y, q.z]
        }
        "quaternion_to_modified_rodrigues" => quaternion(x).to_modified_rodrigues().to_vec(),
        "rodrigues_to_quaternion" => {
            let q = Rotation::from_rodrigues(three(x)).unwrap().to_quaternion();
            vec![q.w, q.x, q.y, q.z]
        }
        "quaternion_to_rodrigues" => quaternion(x).to_rodrigues().unwrap().to_vec(),
        other => panic!("unknown operation {other}"),
    }
}

/// The rotation an output stands for.
fn represented(operation: &str, output: &[f64]) -> Rotation {
    match operation {
        "quaternion_to_modified_rodrigues" => {
            Rotation::from_modified_rodrigues(three(output)).unwrap()
        }
        "quaternion_to_rodrigues" => Rotation::from_rodrigues(three(output)).unwrap(),
        _ => quaternion(output),
    }
}

#[derive(Default)]
struct Worst {
    by_case: BTreeMap<(String, String), (f64, usize)>,
    failures: Vec<String>,
}

impl Worst {
    fn record(&mut self, api: &str, index: usize, case: &Case, output: &[f64]) {
        let error = geodesic_error(
            &represented(&case.operation, output),
            &case.truth_hi,
            &case.truth_lo,
        );
        let entry = self
            .by_case
            .entry((case.category.clone(), case.operation.clone()))
            .or_insert((0.0, 0));
        entry.0 = entry.0.max(error);
        entry.1 += 1;
        if error.is_nan() || error > BUDGET {
            self.failures.push(format!(
                "{api} case {index} ({} {}): error {error:e} rad, input {:?}, output {output:?}",
                case.category, case.operation, case.input
            ));
        }
        if case.operation == "quaternion_to_modified_rodrigues" {
            let n = output.iter().map(|v| v * v).sum::<f64>().sqrt();
            if n > 1.0 + 2.0 * f64::EPSILON {
                self.failures.push(format!(
                    "{api} case {index}: |p| = {n} > 1, output {output:?}"
                ));
            }
        }
    }

    fn print(&self, api: &str) {
        println!("\n{api} API");
        println!(
            "{:<24} {:<34} {:>6} {:>12}",
            "category", "operation", "cases", "max error"
        );
        let mut by_category: BTreeMap<&str, f64> = BTreeMap::new();
        for ((category, operation), (error, count)) in &self.by_case {
            println!("{category:<24} {operation:<34} {count:>6} {error:>12.3e}");
            let e = by_category.entry(category).or_insert(0.0);
            *e = e.max(*error);
        }
        println!("worst per category ({api}):");
        for (category, error) in &by_category {
            println!("  {category:<24} {error:.3e} rad");
        }
    }
}

fn fixture() -> Fixture {
    let fixture: Fixture = read_fixture("rodrigues.json");
    assert!(fixture.digits >= 40);
    assert!(fixture.cases.len() > 2000, "{} cases", fixture.cases.len());
    fixture
}

#[test]
fn object_api_is_within_2e_15_radians() {
    let fixture = fixture();
    let mut worst = Worst::default();
    for (index, case) in fixture.cases.iter().enumerate() {
        worst.record("object", index, case, &object_output(case));
    }
    worst.print("object");
    assert!(
        worst.failures.is_empty(),
        "{} failures:\n{}",
        worst.failures.len(),
        worst.failures.join("\n")
    );
}

#[test]
fn batch_api_is_within_2e_15_radians_and_equals_the_object_api() {
    let fixture = fixture();
    let mut worst = Worst::default();
    let mut by_operation: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (index, case) in fixture.cases.iter().enumerate() {
        by_operation.entry(&case.operation).or_default().push(index);
    }
    let options = ConvertOptions::default();
    for (operation, indices) in by_operation {
        let (from, to) = formats(operation);
        let input: Vec<f64> = indices
            .iter()
            .flat_map(|&i| fixture.cases[i].input.clone())
            .collect();
        let output = convert(&input, from, to, &options).unwrap();
        for (k, &i) in indices.iter().enumerate() {
            let case = &fixture.cases[i];
            let got = &output[k * to.stride()..(k + 1) * to.stride()];
            let object = object_output(case);
            assert!(
                got.iter()
                    .zip(&object)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "case {i}: batch {got:?} != object {object:?}"
            );
            worst.record("batch", i, case, got);
        }
    }
    worst.print("batch");
    assert!(
        worst.failures.is_empty(),
        "{} failures:\n{}",
        worst.failures.len(),
        worst.failures.join("\n")
    );
}
