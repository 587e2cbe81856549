//! The C² rotation spline: passes through the keys, its angular velocity and
//! acceleration are the derivatives of the rotation it returns, and it
//! reduces to constant-speed rotation when the keys are evenly spaced on one axis.
#![cfg(not(target_arch = "wasm32"))]

use rotations::{Error, Rotation, RotationSpline};

fn spline() -> (Vec<f64>, Vec<Rotation>, RotationSpline) {
    let times = vec![-1.0, 0.2, 0.9, 2.5, 4.0];
    let rotations: Vec<Rotation> = [
        [0.1, 0.0, 0.0],
        [0.3, 1.2, -0.4],
        [2.0, -0.5, 1.0],
        [-1.0, 2.5, 0.3],
        [-1.1, 2.4, 0.5],
    ]
    .iter()
    .map(|v| Rotation::from_rotation_vector(*v).unwrap())
    .collect();
    let s = RotationSpline::new(times.clone(), rotations.clone()).unwrap();
    (times, rotations, s)
}

/// World angular velocity by central differences: Ṙ Rᵀ ≈ log(R(t+h) R(t−h)ᵀ)/(2h).
fn numeric_velocity(s: &RotationSpline, t: f64, h: f64) -> [f64; 3] {
    let after = s.at(t + h).unwrap();
    let before = s.at(t - h).unwrap();
    after
        .compose(&before.inverse())
        .to_rotation_vector()
        .map(|v| v / (2.0 * h))
}

#[test]
fn passes_through_every_key() {
    let (times, rotations, s) = spline();
    for (t, r) in times.iter().zip(&rotations) {
        assert!(s.at(*t).unwrap().angle_to(r) < 1e-15, "at {t}");
    }
}

#[test]
fn angular_velocity_is_the_derivative() {
    let (_, _, s) = spline();
    for t in [-0.9, -0.2, 0.5, 0.9001, 1.7, 3.3, 3.99] {
        let w = s.angular_velocity(t).unwrap();
        let n = numeric_velocity(&s, t, 1e-5);
        for i in 0..3 {
            assert!((w[i] - n[i]).abs() < 1e-7, "t {t}: {w:?} vs {n:?}");
        }
    }
}

#[test]
fn angular_acceleration_is_the_derivative_of_the_velocity() {
    let (_, _, s) = spline();
    for t in [-0.5, 0.5, 1.7, 3.3] {
        let a = s.angular_acceleration(t).unwrap();
        let (p, m) = (
            s.angular_velocity(t + 1e-5).unwrap(),
            s.angular_velocity(t - 1e-5).unwrap(),
        );
        for i in 0..3 {
            let numeric = (p[i] - m[i]) / 2e-5;
            assert!((a[i] - numeric).abs() < 1e-5, "t {t}: {a:?}");
        }
    }
    // Natural ends.
    for t in [-1.0, 4.0] {
        let a = s.angular_acceleration(t).unwrap();
        assert!(a.iter().all(|x| x.abs() < 1e-12), "at {t}: {a:?}");
    }
}

#[test]
fn evenly_spaced_keys_on_one_axis_give_constant_speed() {
    let times: Vec<f64> = (0..6).map(|i| i as f64 * 0.5).collect();
    let rotations: Vec<Rotation> = (0..6)
        .map(|i| Rotation::from_axis_angle([1.0, 2.0, 2.0], 0.4 * i as f64).unwrap())
        .collect();
    let s = RotationSpline::new(times, rotations).unwrap();
    for t in [0.1, 0.77, 1.3, 2.49] {
        let expected = Rotation::from_axis_angle([1.0, 2.0, 2.0], 0.8 * t).unwrap();
        assert!(s.at(t).unwrap().angle_to(&expected) < 1e-14, "t {t}");
        let w = s.angular_velocity(t).unwrap();
        for (got, want) in w.iter().zip([1.0, 2.0, 2.0].map(|c| 0.8 * c / 3.0)) {
            assert!((got - want).abs() < 1e-13, "{w:?}");
        }
    }
}

#[test]
fn the_time_unit_does_not_matter() {
    let (times, rotations, s) = spline();
    for scale in [1e-6, 1000.0, 1e200] {
        let scaled =
            RotationSpline::new(times.iter().map(|t| t * scale).collect(), rotations.clone())
                .unwrap();
        for t in [-0.3, 1.1, 3.7] {
            assert!(
                scaled.at(t * scale).unwrap().angle_to(&s.at(t).unwrap()) < 1e-13,
                "scale {scale:e}"
            );
            let (w, ws) = (
                s.angular_velocity(t).unwrap(),
                scaled.angular_velocity(t * scale).unwrap(),
            );
            for i in 0..3 {
                assert!(
                    (ws[i] * scale - w[i]).abs() < 1e-11 * w[i].abs().max(1.0),
                    "scale {scale:e}"
                );
            }
        }
    }
}

#[test]
fn nearly_equal_and_opposite_keys_are_handled() {
    let a = Rotation::from_rotation_vector([0.2, 0.1, 0.0]).unwrap();
    let near = a.compose(&Rotation::from_rotation_vector([1e-12, 0.0, 0.0]).unwrap());
    let half_turn =
        a.compose(&Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::PI).unwrap());
    let s = RotationSpline::new(vec![0.0, 1.0, 2.0], vec![a, near, half_turn]).unwrap();
    assert!(s.at(1.0).unwrap().angle_to(&near) < 1e-15);
    assert!(s.at(2.0).unwrap().angle_to(&half_turn) < 1e-15);
    assert!(s
        .angular_velocity(1.5)
        .unwrap()
        .iter()
        .all(|v| v.is_finite()));
}

#[test]
fn bad_keys_and_times_are_refused() {
    let r = Rotation::identity();
    assert_eq!(
        RotationSpline::new(vec![0.0], vec![r]).unwrap_err(),
        Error::TooFewKeys { count: 1 }
    );
    assert!(matches!(
        RotationSpline::new(vec![0.0, 0.0], vec![r, r]),
        Err(Error::NotIncreasing { index: 1, .. })
    ));
    assert!(matches!(
        RotationSpline::new(vec![0.0, f64::NAN], vec![r, r]),
        Err(Error::NonFinite { .. })
    ));
    let s = RotationSpline::new(vec![0.0, 1.0], vec![r, r]).unwrap();
    assert!(matches!(s.at(1.5), Err(Error::OutOfRange { .. })));
    assert!(matches!(
        s.angular_velocity(f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    // Times at the extremes of f64 still work.
    let s = RotationSpline::new(
        vec![-1e308, 1e308],
        vec![r, Rotation::from_rotation_vector([1.0, 0.0, 0.0]).unwrap()],
    )
    .unwrap();
    assert!(s.at(0.0).unwrap().angle_to(&r) > 0.4);
}

#[test]
fn sampling_many_times_equals_one_at_a_time() {
    let (_, _, s) = spline();
    let times = [-1.0, -0.3, 0.2, 1.7, 4.0];
    let rotations = s.sample(&times).unwrap();
    let velocities = s.angular_velocities(&times).unwrap();
    for (i, t) in times.iter().enumerate() {
        assert_eq!(
            rotations[i].to_quaternion(),
            s.at(*t).unwrap().to_quaternion()
        );
        assert_eq!(velocities[i], s.angular_velocity(*t).unwrap());
    }
    let error = s.sample(&[0.0, 5.0]).unwrap_err();
    assert!(matches!(error, Error::AtIndex { index: 1, .. }), "{error}");
    let error = s.angular_velocities(&[f64::NAN]).unwrap_err();
    assert!(matches!(error, Error::AtIndex { index: 0, .. }), "{error}");
}
