//! Rotation::swing_twist: r = swing · twist, the twist about the axis, the swing perpendicular to it.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rotations::{Error, Quaternion, RandomRotations, Rotation};
use std::f64::consts::PI;

fn unit(v: [f64; 3]) -> [f64; 3] {
    let m = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let v = v.map(|x| x / m);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn vector(r: &Rotation) -> [f64; 3] {
    let q = r.to_quaternion();
    [q.x, q.y, q.z]
}

/// Checks every property of a decomposition of `r` about `axis`.
fn check(r: &Rotation, axis: [f64; 3]) {
    let st = r.swing_twist(axis).unwrap();
    let n = unit(axis);
    assert!(
        st.swing.compose(&st.twist).angle_to(r) < 1e-15,
        "{r:?} {axis:?}: r ≠ swing·twist"
    );
    // twist about n: its vector part is parallel to n, and its angle is twist_angle.
    let tv = vector(&st.twist);
    let along = dot(tv, n);
    for i in 0..3 {
        assert!(
            (tv[i] - along * n[i]).abs() < 5e-16,
            "{r:?} {axis:?}: twist off the axis"
        );
    }
    assert!(st.twist_angle > -PI && st.twist_angle <= PI);
    let expected = Rotation::from_axis_angle(axis, st.twist_angle).unwrap();
    assert!(
        expected.angle_to(&st.twist) < 1e-15,
        "{r:?} {axis:?}: twist_angle"
    );
    // swing about an axis perpendicular to n.
    assert!(
        dot(vector(&st.swing), n).abs() < 5e-16,
        "{r:?} {axis:?}: swing not ⟂"
    );
    // the swing leaves at most the angle between n and r n.
    let rn = r.apply(n).unwrap();
    let tilt = dot(rn, n).clamp(-1.0, 1.0).acos();
    assert!((st.swing.to_axis_angle().angle - tilt).abs() < 1e-7);
}

#[test]
fn random_rotations_about_random_and_coordinate_axes() {
    let axes = RandomRotations::new(9)
        .take(50)
        .map(|r| r.apply([1.0, 2.0, -0.5]).unwrap());
    for (r, axis) in RandomRotations::new(3).zip(axes) {
        check(&r, axis);
        for a in [
            [1.0, 0.0, 0.0],
            [0.0, -2.0, 0.0],
            [0.0, 0.0, 1e-200],
            [1e200, 1e200, 0.0],
        ] {
            check(&r, a);
        }
    }
}

#[test]
fn perpendicular_axis_gives_exactly_the_identity_twist() {
    for (axis, angle) in [
        ([1.0, 0.0, 0.0], 1.0),
        ([0.0, 1.0, 0.0], PI),
        ([3.0, 4.0, 0.0], 2.5),
        ([1.0, -1.0, 0.0], PI),
    ] {
        let r = Rotation::from_axis_angle(axis, angle).unwrap();
        let st = r.swing_twist([0.0, 0.0, 7.0]).unwrap();
        assert_eq!(
            st.twist.to_quaternion(),
            Quaternion {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0
            }
        );
        assert_eq!(st.twist_angle, 0.0);
        assert_eq!(st.swing.to_quaternion(), r.to_quaternion());
    }
    // The identity: both parts are the identity.
    let st = Rotation::identity().swing_twist([1.0, 2.0, 3.0]).unwrap();
    assert_eq!(st.twist_angle, 0.0);
    assert_eq!(st.swing.to_quaternion().w, 1.0);
    assert_eq!(st.twist.to_quaternion().w, 1.0);
}

#[test]
fn parallel_axis_gives_the_identity_swing() {
    for angle in [0.3, -2.0, PI - 1e-12, 1e-12] {
        let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], angle).unwrap();
        let st = r.swing_twist([0.0, 0.0, 2.0]).unwrap();
        assert_eq!(
            st.swing.to_quaternion(),
            Quaternion {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0
            }
        );
        assert!(
            (st.twist_angle - angle).abs() < 1e-15,
            "{angle}: {}",
            st.twist_angle
        );
        // about the opposite axis the angle changes sign
        let st = r.swing_twist([0.0, 0.0, -1.0]).unwrap();
        assert!((st.twist_angle + angle).abs() < 1e-15);
    }
}

#[test]
fn half_turns_are_exact() {
    // A half turn about the axis itself: twist angle +π from either side, swing identity.
    for axis in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]] {
        let r = Rotation::from_quaternion(Quaternion {
            w: 0.0,
            x: 0.0,
            y: 0.0,
            z: 1.0,
        })
        .unwrap();
        let st = r.swing_twist(axis).unwrap();
        assert_eq!(st.twist_angle, PI);
        assert_eq!(
            st.swing.to_quaternion(),
            Quaternion {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0
            }
        );
        assert_eq!(
            st.twist.to_quaternion(),
            Quaternion {
                w: 0.0,
                x: 0.0,
                y: 0.0,
                z: 1.0
            }
        );
    }
    // A half turn about an axis at 45° to z: swing a quarter... exact components.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let r = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: h,
        y: 0.0,
        z: h,
    })
    .unwrap();
    let st = r.swing_twist([0.0, 0.0, 1.0]).unwrap();
    assert_eq!(
        st.twist.to_quaternion(),
        Quaternion {
            w: 0.0,
            x: 0.0,
            y: 0.0,
            z: 1.0
        }
    );
    assert_eq!(st.twist_angle, PI);
    let s = st.swing.to_quaternion();
    assert_eq!((s.w, s.z), (h, 0.0));
    check(&r, [0.0, 0.0, 1.0]);
}

#[test]
fn bad_axes_are_refused() {
    let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3]).unwrap();
    assert_eq!(
        r.swing_twist([0.0, 0.0, 0.0]).unwrap_err(),
        Error::ZeroLength { argument: "axis" }
    );
    let e = r.swing_twist([0.0, f64::NAN, 1.0]).unwrap_err();
    assert_eq!(e.code(), "non-finite");
    assert!(e.to_string().starts_with("axis[1] is NaN"), "{e}");
    assert_eq!(
        r.swing_twist([f64::INFINITY, 0.0, 1.0]).unwrap_err().code(),
        "non-finite"
    );
}

#[test]
fn subnormal_w_and_twist_component_give_unit_parts() {
    // Found by the rotation fuzz target: w and v·n both subnormal, so |(w, v·n)| is
    // subnormal too and dividing by it left the twist 1.6e-15 off unit length.
    let q = Quaternion {
        w: 2.860996e-317,
        x: 5.0172468479752e-310,
        y: -0.99999999995,
        z: 9.9999999995e-6,
    };
    let r = Rotation::from_quaternion(q).unwrap();
    for axis in [
        [1.3530453843e-314, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [-3.0, 0.0, 0.0],
    ] {
        let st = r.swing_twist(axis).unwrap();
        for part in [st.swing, st.twist] {
            let p = part.to_quaternion();
            let n = (p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z).sqrt();
            assert!((n - 1.0).abs() <= 2.0 * f64::EPSILON, "{axis:?}: |q| = {n}");
        }
        // The twist about x is close to a half turn: w/x = 2.9e-317/5.0e-310 (w has
        // only 22 bits: normalising q rounds it to about 1e-7).
        let t = st.twist.to_quaternion();
        let expected = 2.860996e-317 / 5.0172468479752e-310;
        assert!((t.w / expected - 1.0).abs() < 1e-6, "{t:?}");
        check(&r, axis);
    }
}

proptest! {
    #[test]
    fn decomposition_holds(seed in 0u64..1_000_000, ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0) {
        prop_assume!(ax * ax + ay * ay + az * az > 1e-6);
        let r = RandomRotations::new(seed).next().unwrap();
        check(&r, [ax, ay, az]);
    }
}
