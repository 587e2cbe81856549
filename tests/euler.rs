//! Euler angles: conventions of all 24 sequences, ranges, gimbal lock.

use rotations::{EulerKind, EulerSequence, Rotation, GIMBAL_LOCK_TOLERANCE};
use std::f64::consts::{FRAC_PI_2, PI};

fn elementary(axis: usize, angle: f64) -> Rotation {
    let mut v = [0.0; 3];
    v[axis] = angle;
    Rotation::from_rotation_vector(v).unwrap()
}

#[test]
fn intrinsic_is_the_product_in_order_and_extrinsic_in_reverse() {
    let angles = [0.3, -0.7, 1.1];
    for s in EulerSequence::ALL {
        let [a, b, c] = s.axes().map(|axis| axis.index());
        let (ra, rb, rc) = (
            elementary(a, angles[0]),
            elementary(b, angles[1]),
            elementary(c, angles[2]),
        );
        let expected = match s.kind() {
            EulerKind::Intrinsic => ra.compose(&rb).compose(&rc),
            EulerKind::Extrinsic => rc.compose(&rb).compose(&ra),
        };
        let r = Rotation::from_euler(s, angles).unwrap();
        assert!(r.angle_to(&expected) < 1e-15, "{s}");
    }
}

#[test]
fn zyx_is_roll_pitch_yaw_and_matches_the_lecture_matrix() {
    // R = Rz(yaw) Ry(pitch) Rx(roll); the first row is (cψcθ, cψsθsφ − sψcφ, cψsθcφ + sψsφ).
    let (yaw, pitch, roll) = (0.4_f64, -0.3_f64, 1.2_f64);
    let m = Rotation::from_euler(EulerSequence::parse("ZYX").unwrap(), [yaw, pitch, roll])
        .unwrap()
        .to_matrix();
    let expected = [
        yaw.cos() * pitch.cos(),
        yaw.cos() * pitch.sin() * roll.sin() - yaw.sin() * roll.cos(),
        yaw.cos() * pitch.sin() * roll.cos() + yaw.sin() * roll.sin(),
    ];
    for j in 0..3 {
        assert!((m[0][j] - expected[j]).abs() < 1e-15);
    }
    assert!((m[2][0] + pitch.sin()).abs() < 1e-15);
}

#[test]
fn at_lock_the_third_angle_is_zero_and_the_first_carries_the_rotation() {
    for s in EulerSequence::ALL {
        for middle in s.singular_middle_angles() {
            let r = Rotation::from_euler(s, [0.4, middle, -0.9]).unwrap();
            let e = r.to_euler(s);
            assert!(e.gimbal_lock, "{s} at {middle}");
            assert_eq!(e.angles[2], 0.0, "{s}");
            assert!(
                Rotation::from_euler(s, e.angles).unwrap().angle_to(&r) < 1e-15,
                "{s} {:?}",
                e.angles
            );
        }
    }
}

#[test]
fn the_lock_flag_is_tight() {
    for s in EulerSequence::ALL {
        for middle in s.singular_middle_angles() {
            let away = if middle > 0.0 {
                middle - 1e-10
            } else {
                middle + 1e-10
            };
            let e = Rotation::from_euler(s, [0.4, away, -0.9])
                .unwrap()
                .to_euler(s);
            assert!(!e.gimbal_lock, "{s} at {away}");
            assert!(
                (e.angles[0] - 0.4).abs() < 1e-5 && (e.angles[2] + 0.9).abs() < 1e-5,
                "{s} {:?}",
                e.angles
            );
        }
    }
    assert_eq!(GIMBAL_LOCK_TOLERANCE, 4.0 * f64::EPSILON);
}

#[test]
fn degrees_at_lock_are_detected() {
    let zyx = EulerSequence::parse("ZYX").unwrap();
    for yaw in [-180.0, -90.0, 0.0, 45.0, 180.0] {
        let r = Rotation::from_euler(zyx, [yaw, 90.0, 10.0].map(|d: f64| d.to_radians())).unwrap();
        assert!(r.to_euler(zyx).gimbal_lock, "yaw {yaw}");
        let r = Rotation::from_euler(zyx, [yaw, -90.0, 10.0].map(|d: f64| d.to_radians())).unwrap();
        assert!(r.to_euler(zyx).gimbal_lock, "yaw {yaw}");
    }
}

#[test]
fn ranges_hold_at_the_edges() {
    for s in EulerSequence::ALL {
        for angles in [[PI, 0.5, -PI], [-PI, -0.5, PI], [3.0, 1.0, -3.0]] {
            let e = Rotation::from_euler(s, angles).unwrap().to_euler(s);
            assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
            if s.is_proper() {
                assert!((0.0..=PI).contains(&e.angles[1]));
            } else {
                assert!(e.angles[1].abs() <= FRAC_PI_2);
            }
        }
    }
}

#[test]
fn display_and_parse() {
    let s: EulerSequence = "zyz".parse().unwrap();
    assert_eq!(s.to_string(), "zyz");
    assert_eq!(s.kind(), EulerKind::Extrinsic);
    assert!(EulerSequence::ALL.iter().filter(|s| s.is_proper()).count() == 12);
}

#[test]
fn lock_distance_measures_how_near_lock_is() {
    for s in EulerSequence::ALL {
        for middle in s.singular_middle_angles() {
            for away in [1e-10, 1e-3, 0.5] {
                let m = if middle > 0.0 {
                    middle - away
                } else {
                    middle + away
                };
                let e = Rotation::from_euler(s, [0.4, m, -0.9]).unwrap().to_euler(s);
                assert!(
                    (e.lock_distance - away).abs() <= 1e-15 + 1e-6 * away,
                    "{s} {m}: {}",
                    e.lock_distance
                );
            }
        }
        // Halfway between the singular values the distance is largest.
        let halfway = if s.is_proper() { FRAC_PI_2 } else { 0.0 };
        let e = Rotation::from_euler(s, [0.4, halfway, -0.9])
            .unwrap()
            .to_euler(s);
        assert!((e.lock_distance - FRAC_PI_2).abs() < 1e-15, "{s}");
    }
}

#[test]
fn the_other_angles_give_the_same_rotation_in_every_sequence() {
    // Deterministic angles away from lock, in radians and in degrees.
    for (k, s) in EulerSequence::ALL.into_iter().enumerate() {
        for i in 0..40 {
            let t = (k * 40 + i) as f64;
            let a = [
                (t * 0.731).sin() * 3.0,
                (t * 0.377).cos() * 1.3 + if s.is_proper() { 1.6 } else { 0.0 },
                (t * 1.913).sin() * 3.0,
            ];
            let r = Rotation::from_euler(s, a).unwrap();
            let e = r.to_euler(s);
            assert!(!e.gimbal_lock);
            let other = s.other_angles(e.angles, PI);
            assert!(other.iter().all(|x| x.abs() <= PI), "{s}: {other:?}");
            assert!(
                (other[0] - e.angles[0]).abs() > 1.0,
                "{s}: a different triple"
            );
            let back = Rotation::from_euler(s, other).unwrap();
            assert!(
                back.angle_to(&r) < 4e-15,
                "{s} {a:?}: {}",
                back.angle_to(&r)
            );
            let degrees = s.other_angles(e.angles.map(f64::to_degrees), 180.0);
            let back = Rotation::from_euler(s, degrees.map(f64::to_radians)).unwrap();
            assert!(back.angle_to(&r) < 4e-15, "{s} degrees");
        }
    }
}
