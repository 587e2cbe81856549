//! Axis-angle and rotation vectors: canonical forms and edge angles.

use rotations::{Quaternion, Rotation};
use std::f64::consts::PI;

#[test]
fn identity_has_axis_x_and_angle_zero() {
    let a = Rotation::identity().to_axis_angle();
    assert_eq!((a.axis, a.angle), ([1.0, 0.0, 0.0], 0.0));
    assert_eq!(Rotation::identity().to_rotation_vector(), [0.0, 0.0, 0.0]);
}

#[test]
fn tiny_angles_keep_every_digit() {
    for angle in [1e-8, 1e-12, 1e-200, 1e-300] {
        let r = Rotation::from_rotation_vector([0.0, angle, 0.0]).unwrap();
        let v = r.to_rotation_vector();
        assert_eq!(v, [0.0, angle, 0.0], "angle {angle:e}");
        let a = Rotation::from_axis_angle([0.0, 0.0, 3.0], angle)
            .unwrap()
            .to_axis_angle();
        assert_eq!(a.axis, [0.0, 0.0, 1.0]);
        assert!((a.angle - angle).abs() <= angle * 1e-15);
    }
    // The smallest subnormal angle has no representable half-angle: the
    // stored quaternion is the identity, 5e-324 rad away.
    let r = Rotation::from_rotation_vector([0.0, 5e-324, 0.0]).unwrap();
    assert!(r.to_axis_angle().angle <= 5e-324);
}

#[test]
fn angles_are_in_zero_to_pi() {
    let a = Rotation::from_axis_angle([0.0, 0.0, 1.0], -0.5)
        .unwrap()
        .to_axis_angle();
    assert_eq!(a.axis, [0.0, 0.0, -1.0]);
    assert!((a.angle - 0.5).abs() < 1e-16);
    let a = Rotation::from_axis_angle([1.0, 0.0, 0.0], 1.5 * PI)
        .unwrap()
        .to_axis_angle();
    assert_eq!(a.axis, [-1.0, 0.0, 0.0]);
    assert!((a.angle - 0.5 * PI).abs() < 1e-15);
}

#[test]
fn exact_half_turns_have_a_canonical_axis() {
    for (given, expected) in [
        ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0]),
        ([-1.0, 1.0, 0.0], [1.0, -1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]),
    ] {
        let r = Rotation::from_quaternion(Quaternion {
            w: 0.0,
            x: given[0],
            y: given[1],
            z: given[2],
        })
        .unwrap();
        let a = r.to_axis_angle();
        assert_eq!(a.angle, PI);
        let n: f64 = expected.iter().map(|v| v * v).sum();
        for (got, want) in a.axis.iter().zip(expected) {
            assert!((got - want / n.sqrt()).abs() <= 2.3e-16, "{:?}", a.axis);
        }
    }
}

#[test]
fn rotation_vectors_longer_than_pi_wrap() {
    let r = Rotation::from_rotation_vector([0.0, 0.0, 1.5 * PI]).unwrap();
    let v = r.to_rotation_vector();
    assert!((v[2] + 0.5 * PI).abs() < 1e-15);
}
