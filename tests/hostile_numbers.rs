//! No panic is reachable from the public API with any `f64`: NaN, ±inf,
//! ±0, subnormals, 1e308. Every call returns `Ok` with finite numbers or a
//! typed `Err`.

#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rotations::batch::{
    compose_quaternions, convert, rotate_vectors, slerp_quaternions, ConvertOptions, Format,
};
use rotations::{AngleUnit, EulerSequence, MatrixOptions, Quaternion, Rotation};

/// Any f64, weighted towards the awkward ones.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => prop::num::f64::ANY,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::MAX),
        1 => Just(-1e308),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(f64::from_bits(1)),
        1 => Just(-f64::from_bits(12345)),
        2 => -2.0..2.0f64,
    ]
}

fn finite_rotation(r: &Rotation) -> bool {
    let q = r.to_quaternion();
    let norm = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
    [q.w, q.x, q.y, q.z].iter().all(|v| v.is_finite()) && (norm - 1.0).abs() < 1e-15
}

/// Every output of a valid rotation is finite.
fn all_outputs_finite(r: &Rotation) -> bool {
    let mut values: Vec<f64> = r.to_matrix().iter().flatten().copied().collect();
    let a = r.to_axis_angle();
    values.extend(a.axis);
    values.push(a.angle);
    values.extend(r.to_rotation_vector());
    for s in EulerSequence::ALL {
        values.extend(r.to_euler(s).angles);
    }
    finite_rotation(r) && values.iter().all(|v| v.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn constructors_never_panic(v in prop::array::uniform9(number())) {
        let results = [
            Rotation::from_quaternion(Quaternion { w: v[0], x: v[1], y: v[2], z: v[3] }),
            Rotation::from_axis_angle([v[0], v[1], v[2]], v[3]),
            Rotation::from_rotation_vector([v[0], v[1], v[2]]),
            Rotation::from_matrix(&[[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]),
            Rotation::from_matrix_with(
                &[[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]],
                MatrixOptions { orthonormalize: true, tolerance: 0.0 },
            ),
        ];
        for r in results.iter().flatten() {
            prop_assert!(all_outputs_finite(r));
        }
        for s in EulerSequence::ALL {
            if let Ok(r) = Rotation::from_euler(s, [v[0], v[1], v[2]]) {
                prop_assert!(all_outputs_finite(&r));
            }
        }
    }

    #[test]
    fn operations_never_panic(q in prop::array::uniform4(-1.0..1.0f64), v in prop::array::uniform3(number()), t in number()) {
        if let Ok(r) = Rotation::from_quaternion(Quaternion { w: q[0], x: q[1], y: q[2], z: q[3] }) {
            if let Ok(out) = r.apply(v) {
                prop_assert!(out.iter().all(|x| x.is_finite()));
            }
            if let Ok(s) = r.slerp(&r.inverse(), t) {
                prop_assert!(finite_rotation(&s));
            }
            let _ = r.equals(&r, t);
        }
    }

    #[test]
    fn batch_kernels_never_panic(values in prop::collection::vec(number(), 0..40), t in number(), degrees: bool) {
        let options = ConvertOptions { unit: if degrees { AngleUnit::Degrees } else { AngleUnit::Radians }, ..ConvertOptions::default() };
        let formats = ["quaternion", "quaternion-wxyz", "matrix", "matrix-column-major", "rotation-vector", "axis-angle", "euler-ZYX", "euler-zxz",
            "matrix4", "matrix4-column-major"];
        for from in formats {
            for to in formats {
                let (from, to) = (Format::parse(from).unwrap(), Format::parse(to).unwrap());
                if let Ok(out) = convert(&values, from, to, &options) {
                    prop_assert!(out.iter().all(|x| x.is_finite()));
                }
                let narrow: Vec<f32> = values.iter().map(|v| *v as f32).collect();
                if let Ok(out) = convert(&narrow, from, to, &options) {
                    prop_assert!(out.iter().all(|x| x.is_finite()));
                }
            }
        }
        let half = values.len() / 2;
        if let Ok(out) = compose_quaternions(&values[..half], &values[half..]) {
            prop_assert!(out.iter().all(|x| x.is_finite()));
        }
        if let Ok(out) = rotate_vectors(&values[..half], &values[half..]) {
            prop_assert!(out.iter().all(|x| x.is_finite()));
        }
        if let Ok(out) = slerp_quaternions(&values[..half], &values[half..], t) {
            prop_assert!(out.iter().all(|x| x.is_finite()));
        }
    }
}

#[test]
fn extreme_but_valid_inputs_give_the_right_rotation() {
    let x90 = Rotation::from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2).unwrap();
    // Quaternions of any magnitude are normalised exactly.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for scale in [1e-150, 1e150, 1e-300, 1e300, 5e-324 / h] {
        let r = Rotation::from_quaternion(Quaternion {
            w: h * scale,
            x: h * scale,
            y: 0.0,
            z: 0.0,
        })
        .unwrap();
        assert!(
            r.angle_to(&x90) < 1e-15,
            "scale {scale:e}: {:?}",
            r.to_quaternion()
        );
    }
    // Matrices of any positive scale are orthonormalised to the same rotation.
    let m = x90.to_matrix();
    for scale in [1e-200, 1e200, 1e308 / 2.0] {
        let scaled = m.map(|row| row.map(|v| v * scale));
        let r = Rotation::from_matrix_with(
            &scaled,
            MatrixOptions {
                orthonormalize: true,
                tolerance: 0.0,
            },
        )
        .unwrap();
        assert!(r.angle_to(&x90) < 1e-15, "scale {scale:e}");
    }
    // Huge vectors rotate without overflow.
    let v = x90.apply([0.0, 1e308, 0.0]).unwrap();
    assert!((v[2] / 1e308 - 1.0).abs() < 1e-15 && v[1].abs() < 1e293);
    let v = x90.apply([0.0, 5e-324, 0.0]).unwrap();
    assert_eq!(v[2], 5e-324);
    // Huge angles are reduced exactly.
    let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], 1e6).unwrap();
    let expected = 1e6 % std::f64::consts::TAU;
    assert!(r.to_axis_angle().angle - expected.min(std::f64::consts::TAU - expected) < 1e-9);
}
