//! Issue 13's fixes: exact `a · a⁻¹`, rotation vectors in degrees reduced
//! exactly, and the message for a huge matrix.

use rotations::batch::Format;
use rotations::{
    AngleUnit, Error, MatrixOptions, Quaternion, QuaternionOrder, Rotation, RotationSpline,
};

fn identity_exactly(r: &Rotation) {
    assert_eq!(
        r.to_quaternion(),
        Quaternion {
            w: 1.0,
            x: 0.0,
            y: 0.0,
            z: 0.0
        },
        "{r:?}"
    );
}

/// (0, 2.8e-17, 0, 1) before: glam's product does not cancel.
#[test]
fn difference_of_a_rotation_with_itself_is_exactly_the_identity() {
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..10_000 {
        let a = Rotation::from_quaternion(Quaternion {
            w: next(),
            x: next(),
            y: next(),
            z: next(),
        })
        .unwrap();
        identity_exactly(&a.difference(&a));
        identity_exactly(&a.compose(&a.inverse()));
        identity_exactly(&a.inverse().compose(&a));
        assert_eq!(a.angle_to(&a), 0.0);
    }
}

#[test]
fn the_reported_case_is_exact() {
    let a = Rotation::from_rotation_vector([0.1, 0.2, 0.3]).unwrap();
    identity_exactly(&a.difference(&a));
    identity_exactly(&a.compose(&a.inverse()));
}

#[test]
fn batch_compose_with_the_inverse_is_exactly_the_identity() {
    let a = Rotation::from_rotation_vector([0.1, 0.2, 0.3]).unwrap();
    let q = a.to_quaternion_array(QuaternionOrder::Xyzw);
    let qi = a.inverse().to_quaternion_array(QuaternionOrder::Xyzw);
    let many: Vec<f64> = (0..7).flat_map(|_| q).collect();
    let inverses: Vec<f64> = (0..7).flat_map(|_| qi).collect();
    let out = rotations::batch::compose_quaternions(&many, &inverses).unwrap();
    for chunk in out.chunks(4) {
        assert_eq!(chunk, [0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
fn a_spline_through_equal_keys_does_not_move() {
    let a = Rotation::from_rotation_vector([0.3, -1.2, 0.7]).unwrap();
    let spline = RotationSpline::new(vec![0.0, 1.0, 2.5, 3.0], vec![a, a, a, a]).unwrap();
    for t in [0.0, 0.25, 1.0, 1.7, 3.0] {
        assert_eq!(spline.angular_velocity(t).unwrap(), [0.0; 3], "t = {t}");
        assert_eq!(spline.angular_acceleration(t).unwrap(), [0.0; 3], "t = {t}");
        assert_eq!(spline.at(t).unwrap().angle_to(&a), 0.0, "t = {t}");
    }
}

fn degrees_vector(v: [f64; 3]) -> Rotation {
    Rotation::from_rotation_vector(AngleUnit::Degrees.rotation_vector_to_radians(v)).unwrap()
}

/// 162.175° before (1e20° converted to radians unreduced).
#[test]
fn a_long_rotation_vector_in_degrees_is_reduced_exactly() {
    let r = degrees_vector([0.0, 0.0, 1e20]);
    let expected = Rotation::from_axis_angle([0.0, 0.0, 1.0], (-80f64).to_radians()).unwrap();
    assert_eq!(
        AngleUnit::Degrees.rotation_vector_to_radians([0.0, 0.0, 1e20]),
        [0.0, 0.0, (-80f64).to_radians()]
    );
    assert!(
        r.angle_to(&expected) <= 2.5e-16,
        "{:e}",
        r.angle_to(&expected)
    );
    let v = r.to_rotation_vector();
    assert!((v[2].to_degrees() + 80.0).abs() < 1e-13, "{v:?}");
    // 0.5000000000135° before.
    assert_eq!(
        AngleUnit::Degrees.rotation_vector_to_radians([720000.5, 0.0, 0.0]),
        [0.5f64.to_radians(), 0.0, 0.0]
    );
    let r = degrees_vector([720000.5, 0.0, 0.0]);
    assert!((r.to_rotation_vector()[0].to_degrees() - 0.5).abs() < 1e-15);
    // The direction is kept.
    assert_eq!(
        AngleUnit::Degrees.rotation_vector_to_radians([0.0, -720000.5, 0.0]),
        [0.0, -(0.5f64.to_radians()), 0.0]
    );
    let r = degrees_vector([3e5, 4e5, 0.0]); // length 5e5 = 1389·360 − 40
    let expected = Rotation::from_axis_angle([0.6, 0.8, 0.0], (-40f64).to_radians()).unwrap();
    assert!(
        r.angle_to(&expected) <= 4e-16,
        "{:e}",
        r.angle_to(&expected)
    );
    // Short vectors are converted as before.
    assert_eq!(
        AngleUnit::Degrees.rotation_vector_to_radians([90.0, -45.0, 1.0]),
        [90f64.to_radians(), (-45f64).to_radians(), 1f64.to_radians()]
    );
    assert_eq!(
        AngleUnit::Radians.rotation_vector_to_radians([1e20, 0.0, 0.0]),
        [1e20, 0.0, 0.0]
    );
}

#[test]
fn batch_rotation_vectors_in_degrees_are_reduced_too() {
    let options = rotations::batch::ConvertOptions {
        unit: AngleUnit::Degrees,
        ..Default::default()
    };
    let out = rotations::batch::convert(
        &[0.0f64, 0.0, 1e20, 720000.5, 0.0, 0.0],
        Format::parse("rotation-vector").unwrap(),
        Format::parse("rotation-vector").unwrap(),
        &options,
    )
    .unwrap();
    assert!((out[2] + 80.0).abs() < 1e-13, "{out:?}");
    assert_eq!(out[3], 0.5);
}

/// "det = 8.137976813493737e+307 (singular)" before.
#[test]
fn a_huge_matrix_is_not_called_singular() {
    let m = [[1e308, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let e = Rotation::from_matrix(&m).unwrap_err();
    assert!(matches!(e, Error::FarFromRotation { .. }), "{e:?}");
    assert_eq!(e.code(), "not-orthogonal");
    assert_eq!(
        e.to_string(),
        "not orthogonal: an entry is 1e+308 (a rotation's entries lie in [-1, 1]), so RRᵀ overflows \
         and the matrix is far from every rotation; pass { orthonormalize: true } for the nearest rotation"
    );
    assert!(!e.to_string().contains("singular"));
    // The message's advice works: the nearest rotation of diag(1e308, 1, 1) is the identity.
    let options = MatrixOptions {
        orthonormalize: true,
        ..MatrixOptions::default()
    };
    let r = Rotation::from_matrix_with(&m, options).unwrap();
    assert!(r.angle_to(&Rotation::identity()) < 1e-15);
    // Entries of 1e308 everywhere in a proper arrangement.
    let m = [[1e308, -1e308, 0.0], [1e308, 1e308, 0.0], [0.0, 0.0, 1e308]];
    let e = Rotation::from_matrix(&m).unwrap_err();
    assert!(matches!(e, Error::FarFromRotation { .. }), "{e:?}");
    let r = Rotation::from_matrix_with(&m, options).unwrap();
    let expected = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    assert!(r.angle_to(&expected) < 1e-15, "{:e}", r.angle_to(&expected));
    // A huge reflection is still a reflection, a huge singular matrix still singular.
    let m = [[1e308, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    assert!(Rotation::from_matrix(&m)
        .unwrap_err()
        .to_string()
        .contains("(a reflection)"));
    let m = [[1e308, 0.0, 0.0], [1e308, 0.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(Rotation::from_matrix(&m)
        .unwrap_err()
        .to_string()
        .contains("(singular)"));
    // Moderately large entries: the orthogonality error is measured.
    let m = [[1e100, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        Rotation::from_matrix(&m).unwrap_err(),
        Error::NotOrthogonal { .. }
    ));
}

/// Huge matrices whose determinant overflows are still named by its sign.
#[test]
fn a_huge_singular_or_reflected_matrix_is_named_correctly() {
    let message = |m: [[f64; 3]; 3]| Rotation::from_matrix(&m).unwrap_err().to_string();
    let singular = message([[1e308, 1e308, 0.0], [1e308, 1e308, 0.0], [0.0, 0.0, 1e308]]);
    assert!(
        singular.ends_with("(singular); rotations have det = +1"),
        "{singular}"
    );
    let reflection = message([[1e200, 0.0, 0.0], [0.0, 1e200, 0.0], [0.0, 0.0, -1e200]]);
    assert!(
        reflection.ends_with("(a reflection); rotations have det = +1"),
        "{reflection}"
    );
    let nan = message([
        [1e308, 1e308, 1e308],
        [1e308, -1e308, 0.0],
        [1e308, 0.0, -1e308],
    ]);
    assert!(!nan.contains("NaN"), "{nan}");
    // Not singular and not huge: a nearly singular matrix is named so.
    let near = message([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1e-300]]);
    assert!(
        near.contains("not orthogonal") || near.contains("nearly singular"),
        "{near}"
    );
}

/// The batch path names a huge matrix the same way (Float64 and Float32).
#[test]
fn a_huge_matrix_in_a_batch_is_not_called_singular() {
    let m = [1e308f64, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let e = rotations::batch::convert(
        &m,
        Format::parse("matrix").unwrap(),
        Format::parse("quaternion").unwrap(),
        &Default::default(),
    )
    .unwrap_err();
    assert!(!e.to_string().contains("singular"), "{e}");
    assert!(e.to_string().contains("far from every rotation"), "{e}");
    let m32 = [3e38f32, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let e = rotations::batch::convert(
        &m32,
        Format::parse("matrix").unwrap(),
        Format::parse("quaternion").unwrap(),
        &Default::default(),
    )
    .unwrap_err();
    assert!(!e.to_string().contains("singular"), "{e}");
}
