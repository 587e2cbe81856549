//! Slerp: endpoints, shortest path, the 180° tie-break, extrapolation.

use rotations::{Quaternion, Rotation};

fn about_z(angle: f64) -> Rotation {
    Rotation::from_rotation_vector([0.0, 0.0, angle]).unwrap()
}

#[test]
fn slerp_takes_the_shortest_path() {
    let a = about_z(170f64.to_radians());
    let b = about_z(-170f64.to_radians());
    let mid = a.slerp(&b, 0.5).unwrap();
    assert!(mid.angle_to(&about_z(std::f64::consts::PI)) < 1e-15);
    assert!((a.angle_to(&mid).to_degrees() - 10.0).abs() < 1e-12);
}

#[test]
fn slerp_of_a_quaternion_and_its_negation_stays_put() {
    let q = Quaternion {
        w: 0.5,
        x: 0.5,
        y: 0.5,
        z: 0.5,
    };
    let a = Rotation::from_quaternion(q).unwrap();
    let b = Rotation::from_quaternion(Quaternion {
        w: -0.5,
        x: -0.5,
        y: -0.5,
        z: -0.5,
    })
    .unwrap();
    for t in [0.0, 0.3, 1.0, 2.0] {
        assert_eq!(a.slerp(&b, t).unwrap().angle_to(&a), 0.0);
    }
}

#[test]
fn rotations_exactly_180_degrees_apart_keep_the_given_signs() {
    // dot = 0: both arcs are equally short; the stored signs decide.
    let a = Rotation::identity();
    let b = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: 0.0,
        y: 0.0,
        z: 1.0,
    })
    .unwrap();
    let mid = a.slerp(&b, 0.5).unwrap();
    assert!(mid.angle_to(&about_z(std::f64::consts::FRAC_PI_2)) < 1e-15);
}

#[test]
fn extrapolation_continues_along_the_great_circle() {
    let a = about_z(0.0);
    let b = about_z(0.2);
    for (t, expected) in [
        (1.5, 0.3),
        (-0.5, -0.1),
        (10.0, 2.0),
        (1e6, (0.2e6_f64).rem_euclid(std::f64::consts::TAU)),
    ] {
        let r = a.slerp(&b, t).unwrap();
        assert!(r.angle_to(&about_z(expected)) < 1e-9, "t = {t}");
    }
}

#[test]
fn the_long_path_goes_the_other_way_round() {
    let a = about_z(0.0);
    let b = about_z(0.5);
    let mid = a.slerp_long(&b, 0.5).unwrap();
    assert!(mid.angle_to(&about_z(0.25 + std::f64::consts::PI)) < 1e-14);
    assert!(a.slerp_long(&b, 1.0).unwrap().angle_to(&b) < 1e-15);
    assert!(a.slerp_long(&b, 0.0).unwrap().angle_to(&a) < 1e-15);
    // 180° apart: slerp_long takes the arc slerp does not.
    let c = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: 0.0,
        y: 0.0,
        z: 1.0,
    })
    .unwrap();
    let short = a.slerp(&c, 0.5).unwrap();
    let long = a.slerp_long(&c, 0.5).unwrap();
    assert!((short.angle_to(&long) - std::f64::consts::PI).abs() < 1e-14);
    // Between equal rotations the long way has no direction.
    assert!(matches!(
        a.slerp_long(&a, 0.5),
        Err(rotations::Error::Undefined { .. })
    ));
}

#[test]
fn nlerp_is_on_the_arc_but_not_constant_speed() {
    let a = about_z(0.0);
    let b = about_z(1.0);
    for t in [0.0, 0.5, 1.0] {
        assert!((a.nlerp(&b, t).unwrap().angle_to(&a) - t).abs() < 1e-15);
    }
    let quarter = a.nlerp(&b, 0.25).unwrap();
    assert!(
        quarter.angle_to(&about_z(quarter.angle_to(&a))) < 1e-15,
        "on the arc"
    );
    assert!(
        (quarter.angle_to(&a) - 0.25).abs() > 1e-3,
        "not constant speed"
    );
}

#[test]
fn pow_scales_the_angle() {
    let r = Rotation::from_axis_angle([1.0, -1.0, 2.0], 1.2).unwrap();
    assert!(r.pow(1.0).unwrap().angle_to(&r) < 1e-15);
    assert!(r.pow(0.0).unwrap().angle_to(&Rotation::identity()) == 0.0);
    assert!(r.pow(-1.0).unwrap().angle_to(&r.inverse()) < 1e-15);
    let half = r.pow(0.5).unwrap();
    assert!(half.compose(&half).angle_to(&r) < 1e-15);
    assert!(
        Rotation::identity()
            .slerp(&r, 0.3)
            .unwrap()
            .angle_to(&r.pow(0.3).unwrap())
            < 1e-15
    );
    assert!(matches!(
        r.pow(f64::NAN),
        Err(rotations::Error::NonFinite { .. })
    ));
    assert!(matches!(
        r.pow(f64::MAX),
        Err(rotations::Error::Overflow { .. })
    ));
}

#[test]
fn keyframe_sampling_equals_one_at_a_time() {
    let keys = vec![
        Rotation::identity(),
        Rotation::from_rotation_vector([0.0, 0.0, 1.0]).unwrap(),
        Rotation::from_rotation_vector([1.0, 0.0, 1.0]).unwrap(),
    ];
    let slerp = rotations::KeyframeSlerp::new(vec![0.0, 1.0, 3.0], keys).unwrap();
    let times = [0.0, 0.5, 1.0, 2.2, 3.0];
    let frames = slerp.sample(&times).unwrap();
    for (frame, t) in frames.iter().zip(times) {
        assert_eq!(frame.to_quaternion(), slerp.at(t).unwrap().to_quaternion());
    }
    let error = slerp.sample(&[0.0, 1.0, -1.0]).unwrap_err();
    assert!(
        matches!(error, rotations::Error::AtIndex { index: 2, .. }),
        "{error}"
    );
}
