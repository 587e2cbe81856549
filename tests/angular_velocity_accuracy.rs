//! Accuracy of `angular_velocities` against the committed high-precision
//! fixture (`tests/fixtures/angular_velocity.json`, written by
//! `scripts/generate_angular_velocity_fixture.py` with mpmath at 40 digits from the
//! samples' floats exactly as given): random steps, steps of 1e-12 rad,
//! steps π − 1e-3 … π − 1e-12, samples with flipped signs and samples of
//! norm 1e-150 … 1e150. The error of each interval is the relative error of
//! the velocity vector, `|ω − ω_true| / |ω_true|`, within 4ε; `--nocapture`
//! prints the worst per category and frame, with the worst error of the step
//! itself in radians, `|ω − ω_true| · (t_{i+1} − t_i)` (budget 2e-15 rad).
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::read_fixture;

use std::collections::BTreeMap;

use rotations::{angular_velocities, VelocityFrame};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    category: String,
    frame: String,
    quaternions: Vec<f64>,
    times: Vec<f64>,
    hi: Vec<f64>,
    lo: Vec<f64>,
}

const BUDGET: f64 = 4.0 * f64::EPSILON;
const STEP_BUDGET: f64 = 2e-15;

#[test]
fn angular_velocities_match_the_high_precision_reference() {
    let fixture: Fixture = read_fixture("angular_velocity.json");
    assert_eq!(fixture.cases.len(), 400);
    let mut worst: BTreeMap<(String, String), (f64, usize, f64, usize)> = BTreeMap::new();
    let mut failures = Vec::new();
    for (index, case) in fixture.cases.iter().enumerate() {
        let quaternions: Vec<[f64; 4]> = case
            .quaternions
            .chunks(4)
            .map(|q| [q[0], q[1], q[2], q[3]])
            .collect();
        let frame = VelocityFrame::parse(&case.frame).unwrap();
        let velocities = angular_velocities(&quaternions, &case.times, frame).unwrap();
        assert_eq!(velocities.len(), case.times.len() - 1);
        let entry = worst
            .entry((case.category.clone(), case.frame.clone()))
            .or_insert((0.0, 0, 0.0, 0));
        entry.3 += velocities.len();
        for (i, v) in velocities.iter().enumerate() {
            let difference: f64 = (0..3)
                .map(|k| ((v[k] - case.hi[3 * i + k]) - case.lo[3 * i + k]).powi(2))
                .sum::<f64>()
                .sqrt();
            let length: f64 = (0..3)
                .map(|k| case.hi[3 * i + k].powi(2))
                .sum::<f64>()
                .sqrt();
            let error = difference / length;
            if error > entry.0 {
                (entry.0, entry.1) = (error, index);
            }
            // The step's error in radians (the duration as the fixture has it: exact).
            let step_error = difference * (case.times[i + 1] - case.times[i]);
            entry.2 = entry.2.max(step_error);
            if error > BUDGET || step_error > STEP_BUDGET {
                failures.push(format!(
                    "case {index} ({}, {}) interval {i}: relative error {error:e}, {v:?} vs {:?}",
                    case.category,
                    case.frame,
                    &case.hi[3 * i..3 * i + 3]
                ));
            }
        }
    }
    for ((category, frame), (error, index, step_error, intervals)) in &worst {
        println!(
            "{category:>15} {frame:>5}: {intervals} intervals, worst relative error {error:.2e} ({:.2} ε, case {index}), \
             worst step error {step_error:.1e} rad",
            error / f64::EPSILON
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
