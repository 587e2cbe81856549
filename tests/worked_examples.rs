//! The lecture's worked examples (DESIGN.md), one test each.

use rotations::{EulerSequence, Quaternion, Rotation};
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

const TIGHT: f64 = 4.0 * f64::EPSILON;

#[test]
fn differencing_two_rotation_vectors_gives_the_lecture_matrix_and_axis() {
    let r1 = Rotation::from_rotation_vector([FRAC_PI_2, 0.0, 0.0]).unwrap();
    let r2 = Rotation::from_rotation_vector([0.0, FRAC_PI_2, 0.0]).unwrap();
    let d = r1.difference(&r2);
    let expected = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
    let m = d.to_matrix();
    for r in 0..3 {
        for c in 0..3 {
            assert!((m[r][c] - expected[r][c]).abs() <= TIGHT, "R1ᵀR2 = {m:?}");
        }
    }
    let axis_angle = d.to_axis_angle();
    assert!((axis_angle.angle - 2.0 * PI / 3.0).abs() <= TIGHT);
    let s = 1.0 / 3f64.sqrt();
    for (a, e) in axis_angle.axis.iter().zip([-s, s, -s]) {
        assert!((a - e).abs() <= TIGHT, "axis {:?}", axis_angle.axis);
    }
    assert!((r1.angle_to(&r2) - 2.0 * PI / 3.0).abs() <= TIGHT);
}

#[test]
fn subtracting_rotation_vectors_is_wrong() {
    // |k2 − k1| = π/√2 = 127.28°, not the true 120°.
    let wrong = (FRAC_PI_2 * FRAC_PI_2 * 2.0).sqrt().to_degrees();
    assert!((wrong - 127.279).abs() < 1e-3);
    let r1 = Rotation::from_rotation_vector([FRAC_PI_2, 0.0, 0.0]).unwrap();
    let r2 = Rotation::from_rotation_vector([0.0, FRAC_PI_2, 0.0]).unwrap();
    assert!((r1.angle_to(&r2).to_degrees() - 120.0).abs() < 1e-12);
}

#[test]
fn rotating_x_by_a_quarter_turn_about_y_gives_minus_z() {
    let q = Quaternion {
        w: FRAC_1_SQRT_2,
        x: 0.0,
        y: FRAC_1_SQRT_2,
        z: 0.0,
    };
    let v = Rotation::from_quaternion(q)
        .unwrap()
        .apply([1.0, 0.0, 0.0])
        .unwrap();
    assert!(
        v[0].abs() <= TIGHT && v[1].abs() <= TIGHT && (v[2] + 1.0).abs() <= TIGHT,
        "{v:?}"
    );
}

#[test]
fn rotation_vectors_179_and_minus_179_degrees_are_2_degrees_apart() {
    let a = Rotation::from_rotation_vector([0.0, 0.0, 179f64.to_radians()]).unwrap();
    let b = Rotation::from_rotation_vector([0.0, 0.0, (-179f64).to_radians()]).unwrap();
    assert!((a.angle_to(&b).to_degrees() - 2.0).abs() < 1e-12);
}

#[test]
fn zyx_gimbal_lock_makes_far_apart_angles_1_degree_apart() {
    let zyx = EulerSequence::parse("ZYX").unwrap();
    let deg = |a: [f64; 3]| a.map(f64::to_radians);
    let a = Rotation::from_euler(zyx, deg([0.0, 90.0, 0.0])).unwrap();
    let b = Rotation::from_euler(zyx, deg([90.0, 89.0, 90.0])).unwrap();
    assert!((a.angle_to(&b).to_degrees() - 1.0).abs() < 1e-12);
    assert!(a.to_euler(zyx).gimbal_lock);
    assert!(!b.to_euler(zyx).gimbal_lock);
}

#[test]
fn the_same_numbers_in_zyz_are_far_apart() {
    let zyz = EulerSequence::parse("ZYZ").unwrap();
    let deg = |a: [f64; 3]| a.map(f64::to_radians);
    let a = Rotation::from_euler(zyz, deg([0.0, 90.0, 0.0])).unwrap();
    let b = Rotation::from_euler(zyz, deg([90.0, 89.0, 90.0])).unwrap();
    assert!(a.angle_to(&b).to_degrees() > 90.0);
    assert!(!a.to_euler(zyz).gimbal_lock);
    // ZYZ locks at θ = 0 and 180°.
    assert!(
        Rotation::from_euler(zyz, deg([30.0, 0.0, 0.0]))
            .unwrap()
            .to_euler(zyz)
            .gimbal_lock
    );
    assert!(
        Rotation::from_euler(zyz, deg([30.0, 180.0, 0.0]))
            .unwrap()
            .to_euler(zyz)
            .gimbal_lock
    );
}

#[test]
fn a_quaternion_and_its_negation_are_the_same_rotation() {
    let q = Quaternion {
        w: 0.5,
        x: -0.5,
        y: 0.5,
        z: 0.5,
    };
    let n = Quaternion {
        w: -0.5,
        x: 0.5,
        y: -0.5,
        z: -0.5,
    };
    let a = Rotation::from_quaternion(q).unwrap();
    let b = Rotation::from_quaternion(n).unwrap();
    assert_eq!(a.angle_to(&b), 0.0);
    assert!(a.equals(&b, 0.0).unwrap());
    assert_eq!(a.to_quaternion(), b.to_quaternion());
    assert_eq!(a.to_matrix(), b.to_matrix());
}
