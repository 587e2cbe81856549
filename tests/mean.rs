//! The mean rotation (Markley's eigenvector method).
#![cfg(not(target_arch = "wasm32"))]

use rotations::{Error, Quaternion, RandomRotations, Rotation};

#[test]
fn the_mean_of_rotations_about_one_axis_is_the_mean_angle() {
    let rs: Vec<Rotation> = [0.1, 0.2, 0.6]
        .iter()
        .map(|a| Rotation::from_rotation_vector([0.0, *a, 0.0]).unwrap())
        .collect();
    let m = Rotation::mean(&rs, None).unwrap();
    // Markley's mean maximises Σ cos²((θ − θᵢ)/2), i.e. Σ cos(θ − θᵢ): the circular mean.
    let (s, c) = [0.1f64, 0.2, 0.6]
        .iter()
        .fold((0.0, 0.0), |(s, c), a| (s + a.sin(), c + a.cos()));
    assert!((m.to_rotation_vector()[1] - s.atan2(c)).abs() < 1e-15);
    let w = Rotation::mean(&rs, Some(&[0.0, 1.0, 0.0])).unwrap();
    assert!(w.angle_to(&rs[1]) < 1e-15);
}

#[test]
fn signs_do_not_matter() {
    let q = Quaternion {
        w: 0.9,
        x: 0.1,
        y: -0.3,
        z: 0.2,
    };
    let a = Rotation::from_quaternion(q).unwrap();
    let b = Rotation::from_quaternion(Quaternion {
        w: -q.w,
        x: -q.x,
        y: -q.y,
        z: -q.z,
    })
    .unwrap();
    let c = Rotation::from_rotation_vector([0.1, 0.0, 0.0])
        .unwrap()
        .compose(&a);
    let m1 = Rotation::mean(&[a, c], None).unwrap();
    let m2 = Rotation::mean(&[b, c], None).unwrap();
    assert!(m1.angle_to(&m2) < 1e-15);
    assert!((m1.angle_to(&a) - 0.05).abs() < 1e-12);
}

#[test]
fn the_mean_of_symmetric_noise_is_the_centre() {
    let centre = Rotation::from_rotation_vector([0.4, -1.2, 2.0]).unwrap();
    let mut rs = Vec::new();
    for r in RandomRotations::new(5).take(50) {
        let small = r.pow(0.01).unwrap();
        rs.push(centre.compose(&small));
        rs.push(centre.compose(&small.inverse()));
    }
    assert!(Rotation::mean(&rs, None).unwrap().angle_to(&centre) < 1e-13);
}

#[test]
fn bad_input_is_refused() {
    let r = Rotation::identity();
    let e = Rotation::mean(&[], None).unwrap_err();
    assert_eq!(
        e.to_string(),
        "rotations is empty; give at least one rotation"
    );
    assert!(matches!(
        Rotation::mean(&[r, r], Some(&[1.0])),
        Err(Error::UnequalCounts { .. })
    ));
    let e = Rotation::mean(&[r, r], Some(&[1.0, -1.0])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "weights[1] = -1 is outside [0, Infinity]; give a value in that range"
    );
    let e = Rotation::mean(&[r, r], Some(&[0.0, 0.0])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the weights are all zero; give at least one positive weight"
    );
    assert!(matches!(
        Rotation::mean(&[r], Some(&[f64::NAN])),
        Err(Error::NonFinite { .. })
    ));
    // Huge weights do not overflow.
    assert!(
        Rotation::mean(&[r, r], Some(&[1e308, 1e308]))
            .unwrap()
            .angle_to(&r)
            == 0.0
    );
}
