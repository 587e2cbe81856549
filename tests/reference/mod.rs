//! Helpers shared by the high-precision reference tests (accuracy,
//! batch_accuracy, interpolation_accuracy, numerical_edges).
#![allow(dead_code)]

use rotations::Rotation;
use serde::de::DeserializeOwned;

/// A committed fixture of `tests/fixtures/`, e.g. `read_fixture("accuracy.json")`.
pub fn read_fixture<T: DeserializeOwned>(name: &str) -> T {
    let path = format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The geodesic angle (rad) between `r` and the true rotation, a unit
/// quaternion w,x,y,z given as a double-double `hi + lo` (the fixtures'
/// 40-digit answers): `4·atan2(|q − t|, |q + t|)` after aligning signs, with
/// the `lo` part folded in so the truth itself adds no rounding.
pub fn geodesic_error(r: &Rotation, hi: &[f64; 4], lo: &[f64; 4]) -> f64 {
    let q = r.to_quaternion();
    let mut o = [q.w, q.x, q.y, q.z];
    if (0..4).map(|i| o[i] * hi[i]).sum::<f64>() < 0.0 {
        o = o.map(|v| -v);
    }
    let difference = (0..4)
        .map(|i| ((o[i] - hi[i]) - lo[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    let sum = (0..4)
        .map(|i| ((o[i] + hi[i]) + lo[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    4.0 * difference.atan2(sum)
}
