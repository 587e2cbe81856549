//! wasm-bindgen tests (headless Node) of the fitting and sampling exports
//! (`rotations::ffi::fitting`): the weighted mean, vector alignment and
//! random quaternions, each the core's result.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::fitting::{
    random_quaternions, rotation_align_vectors, rotation_mean, rotations_of,
};
use rotations::ffi::numbers::{seed_of, whole_number};
use rotations::ffi::rotation::rotation_random;
use rotations::{QuaternionOrder, RandomRotations, Rotation};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn mean_of_flat_quaternions_with_and_without_weights() {
    let rs = [
        Rotation::from_rotation_vector([0.0, 0.0, 0.1]).unwrap(),
        Rotation::from_rotation_vector([0.0, 0.0, 0.3]).unwrap(),
    ];
    let flat: Vec<f64> = rs.iter().flat_map(xyzw).collect();
    done(rotation_mean(&flat, &[], 0));
    close(&rotation_vector_of(&scratch_n(4)), &[0.0, 0.0, 0.2], 1e-15);
    assert_eq!(scratch_n(4), xyzw(&Rotation::mean(&rs, None).unwrap()));
    done(rotation_mean(&flat, &[1.0, 0.0], 1));
    close(&rotation_vector_of(&scratch_n(4)), &[0.0, 0.0, 0.1], 1e-15);
    // `weighted` 0 ignores the weights given.
    done(rotation_mean(&flat, &[1.0], 0));
    close(&rotation_vector_of(&scratch_n(4)), &[0.0, 0.0, 0.2], 1e-15);
    done(rotation_mean(
        &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0],
        &[],
        0,
    ));
    close(&scratch_n(4), &[0.0, 0.0, 0.0, 1.0], 0.0);
    type_error(
        rotation_mean(&[], &[], 0),
        "rotations is empty; give at least one rotation",
        "empty",
    );
    range_error(
        rotation_mean(&flat, &[1.0, -1.0], 1),
        "weights[1] = -1 is outside [0, Infinity]; give a value in that range",
        "out-of-range",
    );
    type_error(
        rotation_mean(&[1.0, 2.0], &[], 0),
        "rotations has 2 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
        "wrong-length",
    );
    failed(
        rotation_mean(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0], &[], 0),
        "element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
        "zero-length",
        true,
        Some(1),
    );
    assert_eq!(rotations_of("rotations", &flat).unwrap().len(), 2);
}

#[wasm_bindgen_test]
fn align_vectors_writes_the_rotation_and_the_residual() {
    done(rotation_align_vectors(
        &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        &[0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
        &[],
        0,
    ));
    let s = scratch_n(5);
    assert!(s[4] < 1e-15, "rms {}", s[4]);
    let r =
        Rotation::from_quaternion_array([s[0], s[1], s[2], s[3]], QuaternionOrder::Xyzw).unwrap();
    close(&r.apply([1.0, 0.0, 0.0]).unwrap(), &[0.0, 1.0, 0.0], 1e-15);
    let a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.4, 0.5]];
    let b = [[0.1, 0.9, 0.0], [-1.0, 0.0, 0.2], [0.0, 0.3, 0.6]];
    done(rotation_align_vectors(
        a.as_flattened(),
        b.as_flattened(),
        &[1.0, 2.0, 0.5],
        1,
    ));
    let fit = Rotation::align_vectors(&a, &b, Some(&[1.0, 2.0, 0.5])).unwrap();
    let s = scratch_n(5);
    assert_eq!(s[..4], xyzw(&fit.rotation));
    assert_eq!(s[4], fit.rms);
    type_error(
        rotation_align_vectors(&[1.0, 0.0, 0.0], &[0.0, 1.0], &[], 0),
        "b has 2 numbers, not a multiple of 3 (a vector (x,y,z) uses 3 per element)",
        "wrong-length",
    );
    type_error(
        rotation_align_vectors(&[], &[], &[], 0),
        "a is empty; give at least one pair of vectors",
        "empty",
    );
    failed(
        rotation_align_vectors(
            &[1.0, 0.0, 0.0, f64::NAN, 0.0, 0.0],
            &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            &[],
            0,
        ),
        "element 1: a[0] is NaN; every number must be finite",
        "non-finite",
        true,
        Some(1),
    );
}

#[wasm_bindgen_test]
fn random_quaternions_and_random_share_one_stream() {
    done(random_quaternions(3.0, 42.0));
    let many = result();
    assert_eq!(many.len(), 12);
    done(rotation_random(42.0));
    assert_eq!(scratch_n(4), many[..4]);
    let expected: Vec<f64> = RandomRotations::new(42)
        .take(3)
        .flat_map(|r| xyzw(&r))
        .collect();
    assert_eq!(many, expected);
    for q in many.chunks(4) {
        assert!((q.iter().map(|v| v * v).sum::<f64>().sqrt() - 1.0).abs() < 1e-15);
        assert!(q[3] >= 0.0);
    }
    assert_eq!(seed_of(9007199254740991.0).unwrap(), 9007199254740991);
    assert_eq!(
        seed_of(9007199254740992.0).unwrap_err().code(),
        "out-of-range"
    );
    assert_eq!(
        whole_number("count", 16777216.0, 16777216.0).unwrap(),
        16777216.0
    );
    assert_eq!(
        whole_number("count", f64::INFINITY, 16777216.0)
            .unwrap_err()
            .code(),
        "out-of-range"
    );
    assert_eq!(
        whole_number("count", 0.5, 16777216.0).unwrap_err().code(),
        "not-whole-number"
    );
}

/// Issue 13: one infinite weight aligns its pair exactly, the rest fitted
/// about it; two are refused.
#[wasm_bindgen_test]
fn an_infinite_weight_aligns_its_pair_exactly() {
    let a = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let b = [[0.0, 2.0, 0.0], [1.0, 0.0, 1.0]];
    let w = [f64::INFINITY, 1.0];
    done(rotation_align_vectors(a.as_flattened(), b.as_flattened(), &w, 1));
    let fit = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
    let s = scratch_n(5);
    assert_eq!(s[..4], xyzw(&fit.rotation));
    assert_eq!(s[4], fit.rms);
    close(&fit.rotation.apply([1.0, 0.0, 0.0]).unwrap(), &[0.0, 1.0, 0.0], 3e-16);
    range_error(
        rotation_align_vectors(a.as_flattened(), b.as_flattened(), &[f64::INFINITY; 2], 1),
        "weights[0] and weights[1] are both Infinity; only one pair can be aligned exactly, \
         give the other pairs finite weights",
        "too-many-infinite-weights",
    );
}
