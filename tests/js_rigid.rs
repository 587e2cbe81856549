//! wasm-bindgen tests (headless Node) of the `RigidTransform` exports
//! (`rotations::ffi::rigid`): a transform crosses as x, y, z, w, tx, ty, tz;
//! every export writes exactly the core's numbers to the scratch area, or
//! keeps the core's error.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::rigid::*;
use rotations::{MatrixLayout, MatrixOptions, QuaternionOrder, RigidTransform, Rotation};
use wasm_bindgen_test::wasm_bindgen_test;

fn sample() -> RigidTransform {
    let r = Rotation::from_rotation_vector([0.3, -1.1, 2.0]).unwrap();
    RigidTransform::from_components([1.5, -2.0, 0.25], r).unwrap()
}

fn other() -> RigidTransform {
    let r = Rotation::from_rotation_vector([-0.7, 0.2, 0.4]).unwrap();
    RigidTransform::from_components([-3.0, 0.5, 4.0], r).unwrap()
}

/// The seven numbers JS holds for `tf`.
fn seven(tf: &RigidTransform) -> [f64; 7] {
    let [x, y, z, w] = tf.rotation().to_quaternion_array(QuaternionOrder::Xyzw);
    let [tx, ty, tz] = tf.translation();
    [x, y, z, w, tx, ty, tz]
}

/// Asserts that `status` is FAILED with a RangeError of `code` whose
/// message starts with `start` (the JS layer prefixes its function name).
#[track_caller]
fn refused(status: u32, start: &str, code: &str) {
    assert_eq!(status, 1, "expected a failure: {start}");
    let e = kept();
    assert!(e.range, "{e:?}");
    assert_eq!(e.code, code, "{e:?}");
    assert!(e.message.starts_with(start), "{e:?}");
}

fn from16(m: &[f64; 16], layout: u32, orthonormalize: u32, tolerance: Option<f64>) -> u32 {
    rigid_from_matrix4(
        m[0],
        m[1],
        m[2],
        m[3],
        m[4],
        m[5],
        m[6],
        m[7],
        m[8],
        m[9],
        m[10],
        m[11],
        m[12],
        m[13],
        m[14],
        m[15],
        layout,
        orthonormalize,
        tolerance,
    )
}

#[wasm_bindgen_test]
fn constructors_write_the_core_transform() {
    done(rigid_from_translation(1.0, 2.0, 3.0));
    assert_eq!(
        scratch_n(7),
        seven(&RigidTransform::from_translation([1.0, 2.0, 3.0]).unwrap())
    );
    let s = seven(&sample());
    done(rigid_from_components(
        s[4], s[5], s[6], s[0], s[1], s[2], s[3],
    ));
    assert_eq!(scratch_n(7), s);
    for (layout, code) in [(MatrixLayout::RowMajor, 0), (MatrixLayout::ColumnMajor, 1)] {
        let m = sample().to_matrix4(layout);
        done(from16(&m, code, 0, None));
        let core = RigidTransform::from_matrix4(&m, layout, MatrixOptions::default()).unwrap();
        assert_eq!(scratch_n(7), seven(&core));
    }
    // The nested form (layout code 2) reads the 16 numbers as rows.
    let m = sample().to_matrix4(MatrixLayout::RowMajor);
    done(from16(&m, 2, 0, None));
    let rows = sample().to_matrix4_rows();
    let core = RigidTransform::from_matrix4_rows(&rows, MatrixOptions::default()).unwrap();
    assert_eq!(scratch_n(7), seven(&core));
    for (order, code) in [(QuaternionOrder::Xyzw, 0), (QuaternionOrder::Wxyz, 1)] {
        let d = sample().to_dual_quaternion(order);
        done(rigid_from_dual_quaternion(
            d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], code,
        ));
        let core = RigidTransform::from_dual_quaternion(d, order).unwrap();
        assert_eq!(scratch_n(7), seven(&core));
    }
    let v = [0.1, -0.2, 0.3, 1.0, 2.0, 3.0];
    done(rigid_from_exp_coords(v[0], v[1], v[2], v[3], v[4], v[5]));
    assert_eq!(
        scratch_n(7),
        seven(&RigidTransform::from_exp_coords(v).unwrap())
    );
}

#[wasm_bindgen_test]
fn views_write_the_core_numbers() {
    let tf = sample();
    let s = seven(&tf);
    for (layout, code) in [(MatrixLayout::RowMajor, 0), (MatrixLayout::ColumnMajor, 1)] {
        done(rigid_to_matrix4(
            s[0], s[1], s[2], s[3], s[4], s[5], s[6], code,
        ));
        assert_eq!(scratch_n(16), tf.to_matrix4(layout));
    }
    for (order, code) in [(QuaternionOrder::Xyzw, 0), (QuaternionOrder::Wxyz, 1)] {
        done(rigid_to_dual_quaternion(
            s[0], s[1], s[2], s[3], s[4], s[5], s[6], code,
        ));
        assert_eq!(scratch_n(8), tf.to_dual_quaternion(order));
    }
    done(rigid_to_exp_coords(
        s[0], s[1], s[2], s[3], s[4], s[5], s[6],
    ));
    assert_eq!(scratch_n(6), tf.to_exp_coords().unwrap());
}

#[wasm_bindgen_test]
fn operations_write_the_core_results() {
    let (a, b) = (sample(), other());
    let (p, q) = (seven(&a), seven(&b));
    done(rigid_compose(
        p[0], p[1], p[2], p[3], p[4], p[5], p[6], q[0], q[1], q[2], q[3], q[4], q[5], q[6],
    ));
    assert_eq!(scratch_n(7), seven(&a.compose(&b).unwrap()));
    done(rigid_inverse(p[0], p[1], p[2], p[3], p[4], p[5], p[6]));
    assert_eq!(scratch_n(7), seven(&a.inverse().unwrap()));
    done(rigid_apply(
        p[0], p[1], p[2], p[3], p[4], p[5], p[6], 1.0, -2.0, 3.0,
    ));
    assert_eq!(scratch_n(3), a.apply([1.0, -2.0, 3.0]).unwrap());
    done(rigid_pow(p[0], p[1], p[2], p[3], p[4], p[5], p[6], 0.3));
    assert_eq!(scratch_n(7), seven(&a.pow(0.3).unwrap()));
    for t in [0.0, 0.25, 0.75, 1.0, 1.5, -0.5] {
        done(rigid_interpolate(
            p[0], p[1], p[2], p[3], p[4], p[5], p[6], q[0], q[1], q[2], q[3], q[4], q[5], q[6], t,
        ));
        assert_eq!(scratch_n(7), seven(&a.interpolate(&b, t).unwrap()));
    }
}

#[wasm_bindgen_test]
fn equals_uses_the_defaults_and_both_tolerances() {
    let a = RigidTransform::from_translation([1.0, 0.0, 0.0]).unwrap();
    let b = RigidTransform::from_translation([1.0, 1e-9, 0.0]).unwrap();
    let (p, q) = (seven(&a), seven(&b));
    let equals = |r: Option<f64>, t: Option<f64>| {
        rigid_equals(
            p[0], p[1], p[2], p[3], p[4], p[5], p[6], q[0], q[1], q[2], q[3], q[4], q[5], q[6], r,
            t,
        )
    };
    assert_eq!(equals(None, None), 0);
    assert_eq!(equals(None, Some(1e-6)), 1);
    assert_eq!(equals(Some(0.0), Some(1e-6)), 1);
    assert_eq!(
        rigid_equals(
            p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[0], p[1], p[2], p[3], p[4], p[5], p[6],
            None, None
        ),
        1
    );
    assert_eq!(equals(Some(-1.0), None), 2);
    let e = kept();
    assert!(e.range && e.code == "invalid-tolerance", "{e:?}");
    assert!(
        e.message.starts_with("rotationTolerance is -1"),
        "{}",
        e.message
    );
    assert_eq!(equals(None, Some(f64::NAN)), 2);
    assert!(kept().message.starts_with("translationTolerance is NaN"));
}

#[wasm_bindgen_test]
fn bad_numbers_keep_the_core_errors() {
    refused(
        rigid_from_translation(1.0, f64::NAN, 0.0),
        "translation[1] is NaN",
        "non-finite",
    );
    refused(
        rigid_from_components(f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
        "translation[0] is Infinity",
        "non-finite",
    );
    let mut m = sample().to_matrix4(MatrixLayout::RowMajor);
    m[12] = 0.5;
    let status = from16(&m, 0, 0, None);
    assert_eq!(status, 1);
    let e = kept();
    assert!(
        e.range
            && e.message
                .starts_with("the last row of the 4×4 matrix is (0.5"),
        "{e:?}"
    );
    refused(
        rigid_from_dual_quaternion(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0),
        "the real part of the dual quaternion",
        "zero-length",
    );
    refused(
        rigid_from_exp_coords(0.0, 0.0, 0.0, 0.0, f64::NEG_INFINITY, 0.0),
        "exp coords[4] is -Infinity",
        "non-finite",
    );
    let p = seven(&sample());
    refused(
        rigid_apply(p[0], p[1], p[2], p[3], p[4], p[5], p[6], 0.0, 0.0, f64::NAN),
        "point[2] is NaN",
        "non-finite",
    );
    refused(
        rigid_pow(p[0], p[1], p[2], p[3], p[4], p[5], p[6], f64::INFINITY),
        "exponent is Infinity",
        "non-finite",
    );
    refused(
        rigid_interpolate(
            p[0],
            p[1],
            p[2],
            p[3],
            p[4],
            p[5],
            p[6],
            p[0],
            p[1],
            p[2],
            p[3],
            p[4],
            p[5],
            p[6],
            f64::NAN,
        ),
        "t is NaN",
        "non-finite",
    );
    // A translation that overflows when composed.
    let big = RigidTransform::from_translation([f64::MAX, 0.0, 0.0]).unwrap();
    let b = seven(&big);
    let status = rigid_compose(
        b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[0], b[1], b[2], b[3], b[4], b[5], b[6],
    );
    assert_eq!(status, 1);
    let e = kept();
    assert!(e.range && e.code == "overflow", "{e:?}");
}
