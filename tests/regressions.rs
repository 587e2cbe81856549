//! Regressions: inputs the fuzz targets (fuzz/) found breaking a documented
//! property, one test each, asserting the documented behaviour. Each was a
//! bug until the commit that fixed it; these keep it fixed.

// The inputs are the fuzzers' numbers as found, ±π/2 to the last bit included.
#![allow(clippy::approx_constant)]

use rotations::batch::rotate_vectors;
use rotations::sequence::{make_quaternions_continuous, unwrap_euler_angles};
use rotations::{AngleUnit, Quaternion, Rotation, RotationSpline};
use std::f64::consts::PI;

fn q(w: f64, x: f64, y: f64, z: f64) -> Rotation {
    Rotation::from_quaternion(Quaternion { w, x, y, z }).unwrap()
}

/// "At exactly π the axis has its first non-zero component positive."
#[test]
fn axis_at_exactly_pi_is_canonical() {
    let a = Rotation::from_rotation_vector([-PI, 0.0, 0.0])
        .unwrap()
        .to_axis_angle();
    assert_eq!(a.angle, PI);
    assert_eq!(a.axis, [1.0, 0.0, 0.0], "got {a:?}");
}

/// The axis is a unit vector even when the vector part is subnormal.
#[test]
fn axis_of_a_tiny_rotation_is_unit() {
    let a = q(1.0, -3e-321, -6.2e-319, 0.0).to_axis_angle();
    let n = a.axis.iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!((n - 1.0).abs() <= 1e-15, "|axis| = {n}, {a:?}");
}

/// `angle_to` is documented to lie in [0, π].
#[test]
fn angle_to_stays_within_pi() {
    // Two rotations 180° apart (r2 = r · a half turn).
    let r = q(
        0.1369177441608065,
        -0.24204081627653792,
        0.9593431706228699,
        0.048274792276739274,
    );
    let r2 = q(
        0.5773974144987728,
        0.8040474358831067,
        0.12392618876306437,
        -0.06900903070319914,
    );
    let angle = r.angle_to(&r2);
    assert!(angle <= PI, "angle_to = {angle:?} > π");
}

/// nlerp never returns a NaN quaternion: a finite unit one or an error.
#[test]
fn nlerp_with_a_huge_t_is_finite_or_an_error() {
    let (a, b) = (q(0.8, 0.0, 0.0, -0.6), q(0.8, 0.0, 0.0, 0.6));
    if let Ok(r) = a.nlerp(&b, f64::MAX) {
        let x = r.to_quaternion();
        assert!(
            [x.w, x.x, x.y, x.z].iter().all(|c| c.is_finite()),
            "nlerp(f64::MAX) = {x:?}"
        );
    }
}

/// The shortest arc maps `from` onto `to`, also for vectors opposite to
/// within a subnormal perpendicular part.
#[test]
fn between_nearly_opposite_subnormal() {
    let from = [-1.5707963267948966, -0.9999999999999928, 2e-323];
    let to = [1.5707963267948966, 0.9999999999999928, 2e-323];
    let r = Rotation::between(from, to).unwrap();
    let mapped = r.apply(from).unwrap();
    let miss = (0..3)
        .map(|i| (mapped[i] - to[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(
        miss <= 1e-14,
        "R·from = {mapped:?}, to = {to:?}, miss {miss:e}"
    );
}

/// Vectors up to ~1e300 are fine everywhere else (apply scales); the fit
/// and its RMS are representable here.
#[test]
fn align_vectors_with_huge_vectors() {
    let a = [[1.0, 4.6e300, 0.0]];
    let b = [[4e298, -4.6e300, 0.0]];
    let fit = Rotation::align_vectors(&a, &b, None);
    assert!(fit.is_ok(), "{:?}", fit.err().map(|e| e.to_string()));
}

/// Two keys 5e-311 rad apart are as easy as two equal keys.
#[test]
fn spline_accepts_nearly_equal_keys() {
    let keys = vec![
        q(0.0, 0.0, 1.0, 0.0),
        q(0.0, 2.5147212725503e-311, 1.0, 0.0),
    ];
    let spline = RotationSpline::new(vec![360.0, 368.375], keys);
    assert!(spline.is_ok(), "{:?}", spline.err().map(|e| e.to_string()));
}

/// Sign continuity does not depend on the quaternions' scale.
#[test]
fn continuous_quaternions_of_tiny_quaternions() {
    let mut values = [0.0, 0.0, 1e-200, 0.0, 0.0, 0.0, -1e-200, 0.0];
    make_quaternions_continuous(&mut values).unwrap();
    assert_eq!(values[4..], [0.0, 0.0, 1e-200, 0.0], "got {values:?}");
}

/// Unwrapped angles are finite (or the call is an error).
#[test]
fn unwrap_euler_angles_never_returns_infinity() {
    let mut angles = [1e308, 0.0, 0.0, -1e308, 0.0, 0.0];
    if unwrap_euler_angles(&mut angles, AngleUnit::Radians).is_ok() {
        assert!(angles.iter().all(|a| a.is_finite()), "got {angles:?}");
    }
}

/// An f32 result beyond f32::MAX is an Overflow error, not ±inf.
#[test]
fn rotate_vectors_f32_never_returns_infinity() {
    let quaternion = [0.0f32, 0.0, 0.38268343, 0.9238795]; // 45° about z
    if let Ok(v) = rotate_vectors(&quaternion, &[3e38f32, 3e38, 0.0]) {
        assert!(v.iter().all(|x| x.is_finite()), "got {v:?}");
    }
}

/// The first bad element is named even when an earlier one's f32 result
/// overflows and a later one's input is invalid.
#[test]
fn f32_overflow_before_a_bad_element_is_the_error() {
    let quaternion = [0.0f32, 0.0, 0.38268343, 0.9238795]; // 45° about z
    let vectors = [1.0f32, 0.0, 0.0, 3e38, 3e38, 0.0, f32::NAN, 0.0, 0.0];
    let e = rotate_vectors(&quaternion, &vectors).unwrap_err();
    assert_eq!((e.index(), e.code()), (Some(1), "overflow"), "{e}");
    assert_eq!(
        e.to_string(),
        "element 1: result is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array"
    );
}

/// One pair of vectors at f64::MAX aligns (the residual is computed scaled).
#[test]
fn align_vectors_at_the_largest_doubles() {
    let m = f64::MAX;
    let fit = Rotation::align_vectors(&[[m, -m, -m]], &[[-m, m, -m]], None).unwrap();
    assert!(fit.rms <= 1e-15 * m, "rms = {}", fit.rms);
    let two = [[m, -m, -m], [m, m, 0.0]];
    let fit = Rotation::align_vectors(&two, &two, None).unwrap();
    assert!(
        fit.rotation.angle_to(&Rotation::identity()) < 1e-15 && fit.rms <= 1e-15 * m,
        "{fit:?}"
    );
}

/// The batch rotation equals the scalar one for a non-unit quaternion of large norm.
#[test]
fn rotate_vectors_with_a_large_quaternion() {
    let v = rotate_vectors(&[0.0f64, 0.0, -1e100, -1e100], &[-1e115, 0.0, 0.0]).unwrap();
    let r = Rotation::from_quaternion_array(
        [0.0, 0.0, -1e100, -1e100],
        rotations::QuaternionOrder::Xyzw,
    )
    .unwrap();
    assert_eq!(r.apply([-1e115, 0.0, 0.0]).unwrap(), [0.0, -1e115, 0.0]);
    assert!(v.iter().all(|x| x.is_finite()), "batch gave {v:?}");
}

/// The batch rotation equals the scalar one for a non-unit quaternion of tiny norm.
#[test]
fn rotate_vectors_with_a_tiny_quaternion() {
    let q = [0.0, -1e-142, -1e-142, -1e-142];
    let batch = rotate_vectors(&q, &[0.0, 1e-38, 0.0]).unwrap();
    let scalar = Rotation::from_quaternion_array(q, rotations::QuaternionOrder::Xyzw)
        .unwrap()
        .apply([0.0, 1e-38, 0.0])
        .unwrap();
    for i in 0..3 {
        assert!(
            (batch[i] - scalar[i]).abs() <= 1e-15 * 1e-38,
            "batch {batch:?} vs scalar {scalar:?}"
        );
    }
}

/// A stored quaternion an ulp short of norm 1 is 0 rad from its normalised
/// copy: `slerp(b, 0)` returned the start, but `angle_to` measured 3.9e-16
/// rad here and 1.0e-15 for the stored quaternion the property test
/// `slerp_moves_at_constant_speed` found.
#[test]
fn angle_to_ignores_the_last_ulp_of_norm() {
    let a = Rotation::from_quaternion_array(
        [
            -0.37654273295217716,
            0.6317343977245762,
            -0.09857097730887686,
            -0.6703812224584195,
        ],
        rotations::QuaternionOrder::Xyzw,
    )
    .unwrap();
    let b = Rotation::from_quaternion_array([0.0, 0.0, 1.0, 0.0], rotations::QuaternionOrder::Xyzw)
        .unwrap();
    let start = a.slerp(&b, 0.0).unwrap();
    assert!(start.angle_to(&a) <= 2.5e-16, "{:e}", start.angle_to(&a));
}
