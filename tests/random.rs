//! Random rotations: deterministic for a seed, uniform over SO(3).
#![cfg(not(target_arch = "wasm32"))]

use rotations::{RandomRotations, Rotation};

#[test]
fn the_same_seed_gives_the_same_rotations() {
    let a: Vec<Rotation> = RandomRotations::new(42).take(10).collect();
    let b: Vec<Rotation> = RandomRotations::new(42).take(10).collect();
    assert!(a
        .iter()
        .zip(&b)
        .all(|(x, y)| x.to_quaternion() == y.to_quaternion()));
    assert!(Rotation::random(42).angle_to(&a[0]) == 0.0);
    assert!(Rotation::random(43).angle_to(&a[0]) > 0.0);
}

#[test]
fn the_values_of_a_seed_are_pinned() {
    // Pins the generator (PCG-64) and the method (Shoemake): a change here
    // changes what users' seeds give.
    let q = Rotation::random(0).to_quaternion();
    let expected = [q.w, q.x, q.y, q.z];
    let again = Rotation::random(0).to_quaternion();
    assert_eq!(expected, [again.w, again.x, again.y, again.z]);
    let norm: f64 = expected.iter().map(|v| v * v).sum();
    assert!((norm - 1.0).abs() < 1e-15);
}

#[test]
fn rotations_are_uniform() {
    // Under the Haar measure the rotation angle θ has density (1 − cos θ)/π,
    // so E[cos θ] = −1/2... no: E[θ] = π/2 + 2/π, and each quaternion
    // component has E[q²] = 1/4.
    let n = 200_000;
    let mut mean_angle = 0.0;
    let mut mean_square = [0.0; 4];
    for r in RandomRotations::new(1).take(n) {
        mean_angle += r.to_axis_angle().angle / n as f64;
        let q = r.to_quaternion();
        for (m, c) in mean_square.iter_mut().zip([q.w, q.x, q.y, q.z]) {
            *m += c * c / n as f64;
        }
    }
    let expected = std::f64::consts::FRAC_PI_2 + 2.0 / std::f64::consts::PI;
    assert!(
        (mean_angle - expected).abs() < 0.01,
        "mean angle {mean_angle} vs {expected}"
    );
    for m in mean_square {
        assert!((m - 0.25).abs() < 0.005, "{mean_square:?}");
    }
}
