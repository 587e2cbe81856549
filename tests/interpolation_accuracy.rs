//! Accuracy of keyframe slerp and the C² spline against the committed
//! high-precision fixture (`tests/fixtures/interpolation.json`, written by
//! `scripts/generate_interpolation_fixture.py` with mpmath at 60 digits):
//! random keys, nearly equal keys, keys nearly and exactly 180° apart (the
//! tie-break of `Rotation::to_rotation_vector`). Keyframe slerp within
//! 2e-15 rad of the truth (geodesic). The spline within 4e-15 rad: its rates
//! come from a linear solve, and in the fixture's fastest case (2.6 rad
//! between keys 0.08 apart, angular speeds near 30 rad per time unit) a
//! one-ulp relative error of the rates is already ~1e-15 rad of rotation.
//! Spline angular velocities within 2e-15 of the truth relative to the
//! largest rate of the case. `--nocapture` prints the worst cases.
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

use rotations::{KeyframeSlerp, Quaternion, Rotation, RotationSpline};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    kind: String,
    category: String,
    times: Vec<f64>,
    keys: Vec<[f64; 4]>,
    t: Vec<f64>,
    truth_hi: Vec<[f64; 4]>,
    truth_lo: Vec<[f64; 4]>,
    velocity: Option<Vec<[f64; 3]>>,
}

#[test]
fn keyframe_slerp_and_the_spline_match_the_high_precision_reference() {
    let fixture: Fixture = read_fixture("interpolation.json");
    let mut worst: BTreeMap<(String, String), (f64, f64)> = BTreeMap::new();
    let mut failures = Vec::new();
    for (index, case) in fixture.cases.iter().enumerate() {
        let keys: Vec<Rotation> = case
            .keys
            .iter()
            .map(|q| {
                Rotation::from_quaternion(Quaternion {
                    w: q[0],
                    x: q[1],
                    y: q[2],
                    z: q[3],
                })
                .unwrap()
            })
            .collect();
        let entry = worst
            .entry((case.kind.clone(), case.category.clone()))
            .or_insert((0.0, 0.0));
        match case.kind.as_str() {
            "slerp_keys" => {
                let slerp = KeyframeSlerp::new(case.times.clone(), keys).unwrap();
                for (j, t) in case.t.iter().enumerate() {
                    let error = geodesic_error(
                        &slerp.at(*t).unwrap(),
                        &case.truth_hi[j],
                        &case.truth_lo[j],
                    );
                    entry.0 = entry.0.max(error);
                    if error.is_nan() || error > 2e-15 {
                        failures.push(format!(
                            "case {index} ({}) t = {t}: error {error:e}",
                            case.category
                        ));
                    }
                }
            }
            "spline" => {
                let spline = RotationSpline::new(case.times.clone(), keys).unwrap();
                let velocities = case.velocity.as_ref().unwrap();
                let scale = velocities
                    .iter()
                    .flatten()
                    .fold(0.0_f64, |m, v| m.max(v.abs()))
                    .max(1e-300);
                for (j, t) in case.t.iter().enumerate() {
                    let error = geodesic_error(
                        &spline.at(*t).unwrap(),
                        &case.truth_hi[j],
                        &case.truth_lo[j],
                    );
                    let w = spline.angular_velocity(*t).unwrap();
                    let velocity_error = (0..3)
                        .map(|i| (w[i] - velocities[j][i]).abs())
                        .fold(0.0, f64::max)
                        / scale;
                    entry.0 = entry.0.max(error);
                    entry.1 = entry.1.max(velocity_error);
                    if error.is_nan() || error > 4e-15 {
                        failures.push(format!(
                            "case {index} ({}) spline t = {t}: error {error:e}",
                            case.category
                        ));
                    }
                    if velocity_error.is_nan() || velocity_error > 2e-15 {
                        failures.push(format!(
                            "case {index} ({}) spline t = {t}: velocity error {velocity_error:e}",
                            case.category
                        ));
                    }
                }
            }
            other => panic!("unknown kind {other}"),
        }
    }
    println!(
        "{:<12} {:<24} {:>14} {:>22}",
        "kind", "category", "max error rad", "max velocity error"
    );
    for ((kind, category), (error, velocity)) in &worst {
        println!("{kind:<12} {category:<24} {error:>14.3e} {velocity:>22.3e}");
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
