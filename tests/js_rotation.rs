//! wasm-bindgen tests (headless Node) of the per-call `Rotation` exports
//! (`rotations::ffi::rotation`): numbers in, the canonical x, y, z, w (or
//! the result) in the scratch area, the same numbers the core computes.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::rotation::*;
use rotations::ffi::scratch::{scratch_address, scratch_length, SCRATCH_LENGTH};
use rotations::{EulerSequence, MatrixLayout, Quaternion, QuaternionOrder, Rotation};
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};
use wasm_bindgen_test::wasm_bindgen_test;

/// The rotation in the scratch area (x, y, z, w), as JS holds it.
fn written() -> [f64; 4] {
    let s = scratch();
    [s[0], s[1], s[2], s[3]]
}

/// x, y, z, w of a core rotation.
fn xyzw(r: &Rotation) -> [f64; 4] {
    r.to_quaternion_array(QuaternionOrder::Xyzw)
}

fn from_rotation_vector(v: [f64; 3]) -> [f64; 4] {
    done(rotation_from_rotation_vector(v[0], v[1], v[2], 0));
    written()
}

#[wasm_bindgen_test]
fn the_scratch_area_is_aligned_and_large_enough() {
    assert_eq!(scratch_address() % 8, 0);
    assert_eq!(scratch_length(), SCRATCH_LENGTH);
    assert!(SCRATCH_LENGTH >= 16 + 5, "a 4×4 matrix and a few numbers");
}

#[wasm_bindgen_test]
fn from_quaternion_writes_the_canonical_unit_quaternion() {
    let h = FRAC_1_SQRT_2;
    for q in [
        [0.0, 0.0, h, h],
        [0.0, 0.0, 2.0, 2.0],
        [0.0, 0.0, -1.0, -1.0],
    ] {
        done(rotation_from_quaternion(q[0], q[1], q[2], q[3]));
        close(&written(), &[0.0, 0.0, h, h], 2.3e-16);
    }
    done(rotation_from_quaternion(0.5, -0.5, 0.5, -0.5));
    assert_eq!(written(), [-0.5, 0.5, -0.5, 0.5]);
    // w = 0: the first non-zero of x, y, z is positive.
    done(rotation_from_quaternion(0.0, -1.0, 0.0, 0.0));
    assert_eq!(written(), [0.0, 1.0, 0.0, 0.0]);
    let core = Rotation::from_quaternion(Quaternion {
        w: 0.9,
        x: 0.1,
        y: -0.3,
        z: 0.2,
    })
    .unwrap();
    done(rotation_from_quaternion(0.1, -0.3, 0.2, 0.9));
    assert_eq!(written(), xyzw(&core));
}

#[wasm_bindgen_test]
fn matrices_in_and_out() {
    let rz90 = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let m = rz90;
    done(rotation_from_matrix(
        m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], 0, None,
    ));
    let q = written();
    close(&q, &[0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2], 2.3e-16);
    rotation_to_matrix(q[0], q[1], q[2], q[3], 0);
    close(&scratch_n(9), &rz90, 1e-16);
    rotation_to_matrix(q[0], q[1], q[2], q[3], 1);
    close(
        &scratch_n(9),
        &[0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        1e-16,
    );
    let r = Rotation::from_rotation_vector([0.3, -0.2, 0.9]).unwrap();
    let q = xyzw(&r);
    rotation_to_matrix(q[0], q[1], q[2], q[3], 0);
    assert_eq!(scratch_n(9), r.to_matrix_array(MatrixLayout::RowMajor));
    rotation_to_matrix(q[0], q[1], q[2], q[3], 1);
    assert_eq!(scratch_n(9), r.to_matrix_array(MatrixLayout::ColumnMajor));
    // Options: orthonormalize and tolerance.
    done(rotation_from_matrix(
        0.0, -1.001, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1, None,
    ));
    close(&written(), &[0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2], 1e-6);
    done(rotation_from_matrix(
        0.0,
        -1.0000001,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0,
        Some(1e-6),
    ));
    close(&written(), &[0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2], 1e-6);
}

#[wasm_bindgen_test]
fn axis_angle_and_rotation_vectors_in_radians_and_degrees() {
    done(rotation_from_axis_angle(0.0, 0.0, 2.0, 90.0, 1));
    let q = written();
    rotation_to_axis_angle(q[0], q[1], q[2], q[3], 1);
    let a = scratch_n(4);
    close(&a[..3], &[0.0, 0.0, 1.0], 1e-16);
    assert!((a[3] - 90.0).abs() < 1e-12);
    rotation_to_axis_angle(q[0], q[1], q[2], q[3], 0);
    assert!((scratch()[3] - FRAC_PI_2).abs() < 1e-15);
    done(rotation_from_rotation_vector(0.0, 180.0, 0.0, 1));
    let v = written();
    rotation_to_rotation_vector(v[0], v[1], v[2], v[3], 0);
    close(&scratch_n(3), &[0.0, PI, 0.0], 1e-15);
    rotation_to_rotation_vector(v[0], v[1], v[2], v[3], 1);
    close(&scratch_n(3), &[0.0, 180.0, 0.0], 1e-12);
    // At angle 0 the axis is (1, 0, 0).
    rotation_to_axis_angle(0.0, 0.0, 0.0, 1.0, 0);
    assert_eq!(scratch_n(4), [1.0, 0.0, 0.0, 0.0]);
}

#[wasm_bindgen_test]
fn euler_angles_in_all_24_sequence_codes() {
    for sequence in EulerSequence::ALL {
        let name = sequence.to_string();
        let code = sequence_code(&name);
        let middle = if sequence.is_proper() { 50.0 } else { -20.0 };
        done(rotation_from_euler(code, 30.0, middle, -70.0, 1));
        let q = written();
        let core = Rotation::from_euler(
            sequence,
            [
                30f64.to_radians(),
                (middle as f64).to_radians(),
                (-70f64).to_radians(),
            ],
        )
        .unwrap();
        assert!(
            Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw)
                .unwrap()
                .angle_to(&core)
                < 1e-15,
            "{name}"
        );
        rotation_to_euler(q[0], q[1], q[2], q[3], code, 1);
        let e = scratch_n(5);
        close(&e[..3], &[30.0, middle, -70.0], 1e-12);
        assert_eq!(e[3], 0.0, "{name}: no gimbal lock");
        assert!(e[4] > 1.0, "{name}: lock distance {} degrees", e[4]);
        rotation_to_euler(q[0], q[1], q[2], q[3], code, 0);
        // What JS holds is taken as unit, as the export takes it.
        let core = held(q[0], q[1], q[2], q[3]).to_euler(sequence);
        assert_eq!(
            scratch_n(5),
            [
                core.angles[0],
                core.angles[1],
                core.angles[2],
                0.0,
                core.lock_distance
            ]
        );
    }
    let zyx = sequence_code("ZYX");
    done(rotation_from_euler(zyx, 0.0, 90.0, 0.0, 1));
    let q = written();
    rotation_to_euler(q[0], q[1], q[2], q[3], zyx, 0);
    assert_eq!(scratch()[3], 1.0, "gimbal lock");
    assert_eq!(scratch()[2], 0.0, "the third angle is exactly 0 at lock");
}

#[wasm_bindgen_test]
fn the_lecture_examples_through_the_exports() {
    let r1 = from_rotation_vector([FRAC_PI_2, 0.0, 0.0]);
    let r2 = from_rotation_vector([0.0, FRAC_PI_2, 0.0]);
    rotation_difference(r1[0], r1[1], r1[2], r1[3], r2[0], r2[1], r2[2], r2[3]);
    let d = written();
    rotation_to_matrix(d[0], d[1], d[2], d[3], 0);
    close(
        &scratch_n(9),
        &[0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0],
        1e-15,
    );
    let angle = rotation_angle_to(r1[0], r1[1], r1[2], r1[3], r2[0], r2[1], r2[2], r2[3], 1);
    assert!((angle - 120.0).abs() < 1e-12);

    done(rotation_from_quaternion(
        0.0,
        FRAC_1_SQRT_2,
        0.0,
        FRAC_1_SQRT_2,
    ));
    let q = written();
    done(rotation_apply(q[0], q[1], q[2], q[3], 1.0, 0.0, 0.0));
    close(&scratch_n(3), &[0.0, 0.0, -1.0], 1e-15);

    done(rotation_from_rotation_vector(0.0, 0.0, 179.0, 1));
    let a = written();
    done(rotation_from_rotation_vector(0.0, 0.0, -179.0, 1));
    let b = written();
    let angle = rotation_angle_to(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 1);
    assert!((angle - 2.0).abs() < 1e-12);

    let zyx = sequence_code("ZYX");
    done(rotation_from_euler(zyx, 0.0, 90.0, 0.0, 1));
    let g1 = written();
    done(rotation_from_euler(zyx, 90.0, 89.0, 90.0, 1));
    let g2 = written();
    let angle = rotation_angle_to(g1[0], g1[1], g1[2], g1[3], g2[0], g2[1], g2[2], g2[3], 1);
    assert!((angle - 1.0).abs() < 1e-12);

    done(rotation_from_quaternion(0.5, 0.5, 0.5, 0.5));
    let p = written();
    done(rotation_from_quaternion(-0.5, -0.5, -0.5, -0.5));
    let n = written();
    assert_eq!(p, n, "q and -q hold the same canonical quaternion");
    assert_eq!(
        rotation_equals(p[0], p[1], p[2], p[3], n[0], n[1], n[2], n[3], Some(0.0)),
        1
    );
}

#[wasm_bindgen_test]
fn compose_inverse_interpolate_pow_equals_match_the_core() {
    let (ra, rb) = (
        Rotation::from_rotation_vector([0.3, 0.1, -0.2]).unwrap(),
        Rotation::from_rotation_vector([-0.4, 0.5, 0.2]).unwrap(),
    );
    let (a, b) = (xyzw(&ra), xyzw(&rb));
    rotation_compose(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    assert_eq!(written(), xyzw(&ra.compose(&rb)));
    rotation_difference(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    assert_eq!(written(), xyzw(&ra.difference(&rb)));
    rotation_inverse(a[0], a[1], a[2], a[3]);
    assert_eq!(written(), xyzw(&ra.inverse()));
    done(rotation_apply(a[0], a[1], a[2], a[3], 1.0, 2.0, 3.0));
    assert_eq!(scratch_n(3), ra.apply([1.0, 2.0, 3.0]).unwrap());
    done(rotation_pow(a[0], a[1], a[2], a[3], 0.5));
    assert_eq!(written(), xyzw(&ra.pow(0.5).unwrap()));
    for (path, expected) in [
        (0, ra.slerp(&rb, 0.25).unwrap()),
        (
            1,
            ra.slerp_along(&rb, 0.25, rotations::SlerpPath::Longest)
                .unwrap(),
        ),
        (2, ra.nlerp(&rb, 0.25).unwrap()),
    ] {
        done(rotation_interpolate(
            a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 0.25, path,
        ));
        assert_eq!(written(), xyzw(&expected), "path {path}");
    }
    assert_eq!(
        rotation_angle_to(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], 0),
        ra.angle_to(&rb)
    );
    assert_eq!(
        rotation_equals(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], None),
        0
    );
    assert_eq!(
        rotation_equals(a[0], a[1], a[2], a[3], a[0], a[1], a[2], a[3], None),
        1
    );
    let angle = ra.angle_to(&rb);
    assert_eq!(
        rotation_equals(
            a[0],
            a[1],
            a[2],
            a[3],
            b[0],
            b[1],
            b[2],
            b[3],
            Some(angle * 1.001)
        ),
        1
    );

    let x3 = from_rotation_vector([0.3, 0.0, 0.0]);
    let x4 = from_rotation_vector([0.4, 0.0, 0.0]);
    done(rotation_interpolate(
        x3[0], x3[1], x3[2], x3[3], x4[0], x4[1], x4[2], x4[3], 2.0, 0,
    ));
    let beyond = written();
    rotation_to_rotation_vector(beyond[0], beyond[1], beyond[2], beyond[3], 0);
    close(&scratch_n(3), &[0.5, 0.0, 0.0], 1e-15);
    done(rotation_interpolate(
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        (0.25f64).sin(),
        (0.25f64).cos(),
        0.5,
        1,
    ));
    let long = written();
    rotation_to_rotation_vector(long[0], long[1], long[2], long[3], 0);
    close(&scratch_n(3), &[0.0, 0.0, -(PI - 0.25)], 1e-14);
}

#[wasm_bindgen_test]
fn between_and_random() {
    done(rotation_between(1.0, 0.0, 0.0, 0.0, 1.0, 0.0));
    let q = written();
    done(rotation_apply(q[0], q[1], q[2], q[3], 1.0, 0.0, 0.0));
    close(&scratch_n(3), &[0.0, 1.0, 0.0], 3e-16);
    done(rotation_random(42.0));
    let r1 = written();
    assert_eq!(r1, xyzw(&Rotation::random(42)));
    done(rotation_random(42.0));
    assert_eq!(written(), r1);
    done(rotation_random(9007199254740991.0));
    assert_ne!(written(), r1);
}
