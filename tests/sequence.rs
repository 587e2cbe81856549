//! Sequence helpers: sign-continuous quaternions, unwrapped Euler angles.
#![cfg(not(target_arch = "wasm32"))]

use rotations::batch::{convert, ConvertOptions, Format};
use rotations::sequence::{make_quaternions_continuous, unwrap_euler_angles};
use rotations::{AngleUnit, Error, Rotation};

#[test]
fn quaternions_become_sign_continuous_without_changing_rotations() {
    let mut q: Vec<f64> = (0..50)
        .flat_map(|i| {
            let r = Rotation::from_rotation_vector([0.0, 0.0, 0.2 * i as f64]).unwrap();
            r.to_quaternion_array(rotations::QuaternionOrder::Xyzw) // canonical: flips sign past 180°
        })
        .collect();
    let original = q.clone();
    make_quaternions_continuous(&mut q).unwrap();
    for i in 1..50 {
        let dot: f64 = (0..4).map(|k| q[4 * i + k] * q[4 * (i - 1) + k]).sum();
        assert!(dot > 0.0, "flip between {} and {i}", i - 1);
        let a = Rotation::from_quaternion_array(
            [q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]],
            rotations::QuaternionOrder::Xyzw,
        )
        .unwrap();
        let b = Rotation::from_quaternion_array(
            [
                original[4 * i],
                original[4 * i + 1],
                original[4 * i + 2],
                original[4 * i + 3],
            ],
            rotations::QuaternionOrder::Xyzw,
        )
        .unwrap();
        assert_eq!(a.angle_to(&b), 0.0);
    }
    assert!(original != q, "the canonical sequence did flip somewhere");
}

#[test]
fn euler_angles_stop_jumping_by_whole_turns() {
    // A yaw that turns steadily through ±180°.
    let input: Vec<f64> = (0..40)
        .flat_map(|i| {
            Rotation::from_euler("ZYX".parse().unwrap(), [0.3 * i as f64, 0.2, -0.1])
                .unwrap()
                .to_euler("ZYX".parse().unwrap())
                .angles
        })
        .collect();
    let mut angles = input.clone();
    unwrap_euler_angles(&mut angles, AngleUnit::Radians).unwrap();
    for i in 0..40 {
        assert!(
            (angles[3 * i] - 0.3 * i as f64).abs() < 1e-12,
            "frame {i}: {}",
            angles[3 * i]
        );
    }
    // Same rotations.
    let options = ConvertOptions::default();
    let zyx = Format::parse("euler-ZYX").unwrap();
    let q = Format::parse("quaternion").unwrap();
    let a = convert(&input, zyx, q, &options).unwrap();
    let b = convert(&angles, zyx, q, &options).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-14);
    }
    let mut degrees = [179.0, 0.0, 0.0, -179.0, 0.0, 0.0, -180.0, 0.0, 0.0];
    unwrap_euler_angles(&mut degrees, AngleUnit::Degrees).unwrap();
    assert_eq!(degrees, [179.0, 0.0, 0.0, 181.0, 0.0, 0.0, 180.0, 0.0, 0.0]);
}

#[test]
fn bad_input_is_refused() {
    assert!(matches!(
        make_quaternions_continuous(&mut [0.0; 5]),
        Err(Error::NotMultiple { .. })
    ));
    assert!(matches!(
        unwrap_euler_angles(&mut [0.0, f64::NAN, 0.0], AngleUnit::Radians),
        Err(Error::NonFinite { .. })
    ));
    let mut empty: [f64; 0] = [];
    assert!(unwrap_euler_angles(&mut empty, AngleUnit::Radians).is_ok());
}
