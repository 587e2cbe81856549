//! Swing-twist accuracy against the committed high-precision fixture
//! (`tests/fixtures/swing_twist.json`, written by
//! `scripts/generate_swing_twist_fixture.py` with mpmath at 40 digits).
//!
//! The error of a case is the geodesic angle between the exact swing (twist)
//! and the computed one, and the absolute error of the twist angle; every one
//! must be within 2e-15 rad. Run with `--nocapture` to see the worst per category.
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;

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
    quaternion: [f64; 4],
    axis: [f64; 3],
    swing_hi: [f64; 4],
    swing_lo: [f64; 4],
    twist_hi: [f64; 4],
    twist_lo: [f64; 4],
    twist_angle: f64,
}

#[test]
fn swing_and_twist_within_budget() {
    let fixture: Fixture = read_fixture("swing_twist.json");
    assert_eq!(fixture.digits, 40);
    let mut worst: BTreeMap<String, [f64; 3]> = BTreeMap::new();
    let mut failures = Vec::new();
    for c in &fixture.cases {
        let [w, x, y, z] = c.quaternion;
        let r = Rotation::from_quaternion(Quaternion { w, x, y, z }).unwrap();
        let st = r.swing_twist(c.axis).unwrap();
        let errors = [
            geodesic_error(&st.swing, &c.swing_hi, &c.swing_lo),
            geodesic_error(&st.twist, &c.twist_hi, &c.twist_lo),
            (st.twist_angle - c.twist_angle).abs(),
        ];
        let entry = worst.entry(c.category.clone()).or_insert([0.0; 3]);
        for k in 0..3 {
            entry[k] = entry[k].max(errors[k]);
        }
        if errors.iter().any(|e| *e > BUDGET) {
            failures.push(format!("{} {:?} {:?}: {errors:?}", c.category, c.quaternion, c.axis));
        }
    }
    println!("swing-twist: worst geodesic error (rad) per category, {} cases", fixture.cases.len());
    println!("{:20} {:>10} {:>10} {:>12}", "category", "swing", "twist", "twist angle");
    for (category, [s, t, a]) in &worst {
        println!("{category:20} {s:10.2e} {t:10.2e} {a:12.2e}");
    }
    assert!(failures.is_empty(), "{} over budget:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn exact_cases_are_exact() {
    // Aligned perpendicular axes give exactly the identity twist; exact zeros stay zeros.
    let fixture: Fixture = read_fixture("swing_twist.json");
    for c in fixture.cases.iter().filter(|c| c.category == "perpendicular" && c.twist_hi == [1.0, 0.0, 0.0, 0.0]) {
        let [w, x, y, z] = c.quaternion;
        let r = Rotation::from_quaternion(Quaternion { w, x, y, z }).unwrap();
        let st = r.swing_twist(c.axis).unwrap();
        assert_eq!(st.twist.to_quaternion(), Quaternion { w: 1.0, x: 0.0, y: 0.0, z: 0.0 });
        assert_eq!(st.twist_angle, 0.0);
        assert_eq!(st.swing.to_quaternion(), r.to_quaternion());
    }
}
