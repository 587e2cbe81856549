//! Accuracy of Davenport angles against the committed high-precision
//! fixture (`tests/fixtures/davenport.json`, written by
//! `scripts/generate_davenport_fixture.py` with mpmath at 40 digits), both
//! directions: `Rotation::from_davenport` (angles → rotation) and
//! `Rotation::to_davenport` (rotation → angles, measured by turning the
//! angles back with `from_davenport`, as accuracy.rs does for Euler angles).
//!
//! Categories: middle angle anywhere in its range (`random`), 1e-10 to 1e-9
//! from an end (`near_lock`), at the end (`at_lock`: the lock flag must be
//! set and the third angle exactly 0), and angles in degrees (`degrees`:
//! as the JavaScript `{ degrees: true }` converts them, huge ones and exact
//! lock values such as 90° included). Axis families: the coordinate axes
//! scaled, integer axes with the first and third at any angle (parallel and
//! opposite included), random axes of lengths 1e-3 to 1e3 at any angle, the
//! first and third 1e-9 to 1e-6 from parallel and from opposite, and axes of
//! lengths 1e-300 to 1e300. Every case must be within 2e-15 rad
//! (geodesic). `--nocapture` prints the worst error per category, per axis
//! family and per operation.
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::{geodesic_error, read_fixture};

use std::collections::BTreeMap;
use std::f64::consts::PI;

use rotations::{AngleUnit, EulerKind, Quaternion, Rotation};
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
    axes_family: String,
    operation: String,
    order: String,
    axes: [f64; 9],
    #[serde(default)]
    degrees: bool,
    input: Vec<f64>,
    gimbal_lock: Option<bool>,
    middle_range: Option<[f64; 2]>,
    truth_hi: [f64; 4],
    truth_lo: [f64; 4],
}

impl Case {
    fn axes(&self) -> [[f64; 3]; 3] {
        let a = &self.axes;
        [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]]
    }

    fn order(&self) -> EulerKind {
        EulerKind::parse_order(&self.order).unwrap()
    }

    fn unit(&self) -> AngleUnit {
        AngleUnit::from_degrees_flag(self.degrees)
    }

    /// The rotation of angles in the case's unit, converted as the wasm
    /// export converts them.
    fn rotation_of(&self, angles: [f64; 3]) -> Rotation {
        let unit = self.unit();
        Rotation::from_davenport(
            self.axes(),
            self.order(),
            angles.map(|a| unit.to_radians(a)),
        )
        .unwrap()
    }
}

/// One case: the rotation the output stands for, and problems found in the
/// output besides its error.
fn run(case: &Case) -> (Rotation, Vec<String>) {
    let x = &case.input;
    let mut problems = Vec::new();
    let rotation = match case.operation.as_str() {
        "davenport_to_quaternion" => case.rotation_of([x[0], x[1], x[2]]),
        "quaternion_to_davenport" => {
            let q = Rotation::from_quaternion(Quaternion {
                w: x[0],
                x: x[1],
                y: x[2],
                z: x[3],
            })
            .unwrap();
            let d = q.to_davenport(case.axes(), case.order()).unwrap();
            let expected = case.gimbal_lock.unwrap();
            if d.gimbal_lock != expected {
                problems.push(format!(
                    "gimbal_lock {} (lock distance {:e}), expected {expected}",
                    d.gimbal_lock, d.lock_distance
                ));
            }
            if d.gimbal_lock && d.angles[2] != 0.0 {
                problems.push(format!(
                    "at lock the third angle is {:e}, not 0",
                    d.angles[2]
                ));
            }
            for i in [0, 2] {
                if d.angles[i].is_nan() || d.angles[i].abs() > PI {
                    problems.push(format!("angle {i} = {} is outside [-pi, pi]", d.angles[i]));
                }
            }
            // scipy 1.17's range for the middle angle (the fixture's, exact
            // to an ulp or so of λ).
            let [low, high] = case.middle_range.unwrap();
            let slack = 4.0 * f64::EPSILON;
            if !(d.angles[1] >= low - slack && d.angles[1] <= high + slack) {
                problems.push(format!(
                    "the middle angle {} is outside [{low}, {high}]",
                    d.angles[1]
                ));
            }
            // The angles as a JavaScript caller with { degrees } gets them.
            let unit = case.unit();
            let out = d.angles.map(|a| unit.from_radians(a));
            case.rotation_of(out)
        }
        other => panic!("unknown operation {other}"),
    };
    (rotation, problems)
}

#[test]
fn every_davenport_case_is_within_2e_15_radians() {
    let fixture: Fixture = read_fixture("davenport.json");
    assert!(fixture.digits >= 40);
    assert!(
        fixture.cases.len() >= 500,
        "the fixture has {} cases",
        fixture.cases.len()
    );
    let mut by_cell: BTreeMap<(String, String), (f64, usize)> = BTreeMap::new();
    let mut by_category: BTreeMap<String, (f64, usize)> = BTreeMap::new();
    let mut by_family: BTreeMap<String, (f64, usize)> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut locks = 0;
    for (index, case) in fixture.cases.iter().enumerate() {
        let (rotation, problems) = run(case);
        let error = geodesic_error(&rotation, &case.truth_hi, &case.truth_lo);
        for (map, key) in [
            (&mut by_category, case.category.clone()),
            (&mut by_family, case.axes_family.clone()),
        ] {
            let e = map.entry(key).or_insert((0.0, 0));
            e.0 = e.0.max(error);
            e.1 += 1;
        }
        let e = by_cell
            .entry((case.category.clone(), case.operation.clone()))
            .or_insert((0.0, 0));
        e.0 = e.0.max(error);
        e.1 += 1;
        locks += usize::from(case.gimbal_lock == Some(true));
        let describe = || {
            format!(
                "case {index} ({} {} {} {}, axes {:?}, input {:?})",
                case.category, case.axes_family, case.operation, case.order, case.axes, case.input
            )
        };
        if error.is_nan() || error > BUDGET {
            failures.push(format!("{}: error {error:e} rad", describe()));
        }
        for p in problems {
            failures.push(format!("{}: {p}", describe()));
        }
    }
    assert!(locks >= 50, "only {locks} cases at gimbal lock");
    println!(
        "{:<10} {:<26} {:>6} {:>12}",
        "category", "operation", "cases", "max error"
    );
    for ((category, operation), (error, count)) in &by_cell {
        println!("{category:<10} {operation:<26} {count:>6} {error:>12.3e}");
    }
    println!("\nworst per category:");
    for (category, (error, count)) in &by_category {
        println!("{category:<14} {count:>4} cases  {error:.3e} rad");
    }
    println!("\nworst per axis family:");
    for (family, (error, count)) in &by_family {
        println!("{family:<14} {count:>4} cases  {error:.3e} rad");
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
