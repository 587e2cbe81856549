//! `angular_velocities`: one angular velocity per interval between recorded
//! orientation samples, in the world or the body frame; bad input refused.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::{FRAC_PI_2, PI};

use rotations::{angular_velocities, Error, QuaternionOrder, Rotation, VelocityFrame};

fn xyzw(r: &Rotation) -> [f64; 4] {
    r.to_quaternion_array(QuaternionOrder::Xyzw)
}

fn close(a: [f64; 3], b: [f64; 3], tolerance: f64) {
    for k in 0..3 {
        assert!((a[k] - b[k]).abs() <= tolerance, "{a:?} vs {b:?}");
    }
}

#[test]
fn a_steady_turn_about_z_gives_its_rate_in_both_frames() {
    let times = [0.0, 0.1, 0.3, 0.35, 1.0];
    let rate = 2.5;
    let q: Vec<[f64; 4]> = times
        .iter()
        .map(|t| xyzw(&Rotation::from_rotation_vector([0.0, 0.0, rate * t]).unwrap()))
        .collect();
    for frame in [VelocityFrame::World, VelocityFrame::Body] {
        let w = angular_velocities(&q, &times, frame).unwrap();
        assert_eq!(w.len(), 4);
        for v in w {
            close(v, [0.0, 0.0, rate], 4e-15);
        }
    }
}

#[test]
fn world_and_body_frames_differ_by_the_orientation() {
    // Yawed 90° about z, then turned 90° about the body's own x axis in 1 s.
    let yaw = Rotation::from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2).unwrap();
    let roll = Rotation::from_axis_angle([1.0, 0.0, 0.0], FRAC_PI_2).unwrap();
    let q = [xyzw(&yaw), xyzw(&yaw.compose(&roll))];
    let body = angular_velocities(&q, &[0.0, 1.0], VelocityFrame::Body).unwrap();
    close(body[0], [FRAC_PI_2, 0.0, 0.0], 1e-15);
    // The world sees the body's x axis where the yaw put it: along y.
    let world = angular_velocities(&q, &[0.0, 1.0], VelocityFrame::World).unwrap();
    close(world[0], [0.0, FRAC_PI_2, 0.0], 1e-15);
    close(world[0], yaw.apply(body[0]).unwrap(), 1e-15);
    assert_eq!(VelocityFrame::default(), VelocityFrame::World);
    assert_eq!(VelocityFrame::parse("world").unwrap().name(), "world");
    assert_eq!(VelocityFrame::parse("body").unwrap().name(), "body");
}

#[test]
fn sign_flips_and_norms_change_nothing() {
    let rs: Vec<Rotation> = rotations::RandomRotations::new(7).take(20).collect();
    let times: Vec<f64> = (0..20).map(|i| i as f64 * 0.25 - 2.0).collect();
    let q: Vec<[f64; 4]> = rs.iter().map(xyzw).collect();
    // Every other sample negated, and scaled by powers of two (exact).
    let flipped: Vec<[f64; 4]> = q
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let s = if i % 2 == 0 { -1.0 } else { 1.0 } * 2f64.powi(i as i32 * 40 - 400);
            q.map(|c| c * s)
        })
        .collect();
    for frame in [VelocityFrame::World, VelocityFrame::Body] {
        let a = angular_velocities(&q, &times, frame).unwrap();
        let b = angular_velocities(&flipped, &times, frame).unwrap();
        assert_eq!(a, b);
        for (i, v) in a.iter().enumerate() {
            // At most half a turn per step, and the step reproduces the next sample.
            let step = Rotation::from_rotation_vector(v.map(|c| c * 0.25)).unwrap();
            assert!(step.to_axis_angle().angle <= PI);
            let next = match frame {
                VelocityFrame::World => step.compose(&rs[i]),
                VelocityFrame::Body => rs[i].compose(&step),
            };
            assert!(
                next.angle_to(&rs[i + 1]) < 2e-15,
                "{:e}",
                next.angle_to(&rs[i + 1])
            );
        }
    }
}

#[test]
fn equal_samples_give_exactly_zero_and_tiny_steps_keep_their_accuracy() {
    let q = xyzw(&Rotation::from_rotation_vector([0.3, -1.2, 0.7]).unwrap());
    let minus = q.map(|c| -c);
    let w = angular_velocities(
        &[q, q, minus, q],
        &[0.0, 1.0, 2.0, 3.0],
        VelocityFrame::World,
    )
    .unwrap();
    for v in &w {
        assert_eq!(*v, [0.0; 3]);
        assert!(v.iter().all(|c| c.is_sign_positive()), "no −0: {v:?}");
    }
    // 1e-13 rad about x from the identity in 1e-3 s.
    let tiny = [5e-14, 0.0, 0.0, 1.0];
    let w = angular_velocities(
        &[[0.0, 0.0, 0.0, 1.0], tiny],
        &[0.0, 1e-3],
        VelocityFrame::Body,
    )
    .unwrap();
    assert!((w[0][0] - 1e-10).abs() <= 2e-26, "{:e}", w[0][0]);
    // A half turn exactly: either sign, at π.
    let w = angular_velocities(
        &[[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0]],
        &[0.0, 2.0],
        VelocityFrame::World,
    )
    .unwrap();
    assert_eq!(w[0][2].abs(), PI / 2.0);
}

#[test]
fn bad_input_is_refused_with_typed_errors() {
    let q = [
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, 0.1, 1.0],
        [0.0, 0.1, 0.0, 1.0],
    ];
    let world = VelocityFrame::World;
    let message =
        |q: &[[f64; 4]], t: &[f64]| angular_velocities(q, t, world).unwrap_err().to_string();
    let e = angular_velocities(&q, &[0.0, 1.0, 1.0], world).unwrap_err();
    assert_eq!(e.code(), "not-increasing");
    assert_eq!(e.class(), rotations::ErrorClass::Range);
    assert_eq!(
        e.to_string(),
        "times[2] = 1 is not after times[1] = 1; times must be strictly increasing"
    );
    assert_eq!(
        message(&q, &[0.0, 2.0, 1.0]),
        "times[2] = 1 is not after times[1] = 2; times must be strictly increasing"
    );
    assert_eq!(
        message(&q[..2], &[0.0, -0.0]),
        "times[1] = 0 is not after times[0] = 0; times must be strictly increasing"
    );
    let e = angular_velocities(&q, &[0.0, 1.0], world).unwrap_err();
    assert_eq!(e.code(), "length-mismatch");
    assert_eq!(
        e.to_string(),
        "times has 2 elements but quaternions has 3; give both the same number of elements"
    );
    let e = angular_velocities(&q[..1], &[0.0], world).unwrap_err();
    assert_eq!(e, Error::TooFewSamples { count: 1 });
    assert_eq!(e.code(), "too-few-samples");
    assert_eq!(e.class(), rotations::ErrorClass::Type);
    assert_eq!(
        e.to_string(),
        "1 sample is given; angular velocities need at least 2 samples (one step)"
    );
    assert_eq!(
        message(&[], &[]),
        "0 samples are given; angular velocities need at least 2 samples (one step)"
    );
    assert_eq!(
        message(&q, &[0.0, f64::NAN, 2.0]),
        "times[1] is NaN; every number must be finite"
    );
    assert_eq!(
        message(&q, &[0.0, 1.0, f64::INFINITY]),
        "times[2] is Infinity; every number must be finite"
    );
    let mut bad = q;
    bad[1][3] = f64::NEG_INFINITY;
    assert_eq!(
        message(&bad, &[0.0, 1.0, 2.0]),
        "quaternions[1].w is -Infinity; every number must be finite"
    );
    let mut zero = q;
    zero[2] = [0.0; 4];
    let e = angular_velocities(&zero, &[0.0, 1.0, 2.0], world).unwrap_err();
    assert_eq!(e.code(), "zero-length");
    assert_eq!(
        e.to_string(),
        "element 2: quaternion has zero length; give a non-zero quaternion (it is normalised)"
    );
    // A duration that overflows, and a velocity that does.
    assert_eq!(
        message(&q[..2], &[-1e308, 1e308]),
        "time step overflows a 64-bit float (above 1.8e308); give smaller numbers"
    );
    let e = angular_velocities(&q[..2], &[0.0, 5e-324], world).unwrap_err();
    assert_eq!(e.code(), "overflow");
    assert!(
        e.to_string()
            .starts_with("element 0: angular velocity overflows"),
        "{e}"
    );
    let e = VelocityFrame::parse("space").unwrap_err();
    assert_eq!(e.code(), "unknown-option-value");
    assert_eq!(
        e.to_string(),
        "frame \"space\" is not known; use \"world\" (the default) or \"body\""
    );
    // Subnormal and huge samples are fine.
    let w = angular_velocities(
        &[[0.0, 0.0, 0.0, 5e-324], [1e308, 0.0, 0.0, 1e308]],
        &[0.0, 1.0],
        world,
    )
    .unwrap();
    close(w[0], [FRAC_PI_2, 0.0, 0.0], 1e-15);
}
