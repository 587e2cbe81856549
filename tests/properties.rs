//! Property tests (proptest): round trips through every representation,
//! composition against matrix products, inverse, q ≡ −q, extrinsic versus
//! intrinsic sequences, for all 24 sequences.

#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rotations::{
    AxisAngle, EulerKind, EulerSequence, Matrix3, MatrixLayout, MatrixOptions, Quaternion,
    QuaternionOrder, Rotation,
};
use std::f64::consts::{FRAC_PI_2, PI};

const ROUND_TRIP: f64 = 1e-14;

/// Uniform-ish random rotations: a normalised Gaussian-like 4-vector.
fn rotation() -> impl Strategy<Value = Rotation> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("non-zero", |(w, x, y, z)| {
            w * w + x * x + y * y + z * z > 1e-6
        })
        .prop_map(|(w, x, y, z)| Rotation::from_quaternion(Quaternion { w, x, y, z }).unwrap())
}

fn sequence() -> impl Strategy<Value = EulerSequence> {
    (0..24usize).prop_map(|i| EulerSequence::ALL[i])
}

fn matrix_product(a: &Matrix3, b: &Matrix3) -> Matrix3 {
    let mut m = [[0.0; 3]; 3];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = (0..3).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    m
}

fn max_difference(a: &Matrix3, b: &Matrix3) -> f64 {
    (0..9)
        .map(|i| (a[i / 3][i % 3] - b[i / 3][i % 3]).abs())
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn quaternion_round_trip(r in rotation()) {
        for order in [QuaternionOrder::Xyzw, QuaternionOrder::Wxyz] {
            let back = Rotation::from_quaternion_array(r.to_quaternion_array(order), order).unwrap();
            prop_assert!(r.angle_to(&back) <= ROUND_TRIP);
        }
        let q = r.to_quaternion();
        prop_assert!(q.w >= 0.0);
    }

    #[test]
    fn matrix_round_trip(r in rotation()) {
        for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
            let flat = r.to_matrix_array(layout);
            let back = Rotation::from_matrix_array(&flat, layout, MatrixOptions::default()).unwrap();
            prop_assert!(r.angle_to(&back) <= ROUND_TRIP);
        }
    }

    #[test]
    fn axis_angle_and_rotation_vector_round_trip(r in rotation()) {
        let AxisAngle { axis, angle } = r.to_axis_angle();
        prop_assert!((0.0..=PI).contains(&angle));
        prop_assert!(r.angle_to(&Rotation::from_axis_angle(axis, angle).unwrap()) <= ROUND_TRIP);
        let v = r.to_rotation_vector();
        prop_assert!(r.angle_to(&Rotation::from_rotation_vector(v).unwrap()) <= ROUND_TRIP);
    }

    #[test]
    fn euler_round_trip_in_every_sequence(r in rotation()) {
        for sequence in EulerSequence::ALL {
            let e = r.to_euler(sequence);
            let [a, b, c] = e.angles;
            prop_assert!((-PI..=PI).contains(&a) && (-PI..=PI).contains(&c));
            if sequence.is_proper() {
                prop_assert!((0.0..=PI).contains(&b));
            } else {
                prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&b));
            }
            let back = Rotation::from_euler(sequence, e.angles).unwrap();
            prop_assert!(r.angle_to(&back) <= ROUND_TRIP, "{} {:?}", sequence, e.angles);
        }
    }

    #[test]
    fn euler_angles_in_range_round_trip_exactly(s in sequence(), a in -PI..PI, b in 0.01..(PI - 0.01), c in -PI..PI) {
        let middle = if s.is_proper() { b } else { b - FRAC_PI_2 };
        let e = Rotation::from_euler(s, [a, middle, c]).unwrap().to_euler(s);
        for (got, want) in e.angles.iter().zip([a, middle, c]) {
            prop_assert!((got - want).abs() <= 1e-12, "{} {:?} vs {:?}", s, e.angles, [a, middle, c]);
        }
    }

    #[test]
    fn every_representation_to_every_other(r in rotation(), s in sequence()) {
        // quaternion → matrix → axis-angle → rotation vector → euler → quaternion
        let m = Rotation::from_matrix(&r.to_matrix()).unwrap();
        let aa = m.to_axis_angle();
        let v = Rotation::from_axis_angle(aa.axis, aa.angle).unwrap().to_rotation_vector();
        let e = Rotation::from_rotation_vector(v).unwrap().to_euler(s);
        let back = Rotation::from_quaternion(Rotation::from_euler(s, e.angles).unwrap().to_quaternion()).unwrap();
        prop_assert!(r.angle_to(&back) <= ROUND_TRIP);
    }

    #[test]
    fn compose_is_the_matrix_product(a in rotation(), b in rotation()) {
        let product = matrix_product(&a.to_matrix(), &b.to_matrix());
        let d = max_difference(&a.compose(&b).to_matrix(), &product);
        prop_assert!(d <= 2e-15, "difference {:e}", d); // both sides round: about 9 ε
        prop_assert!((a * b).angle_to(&a.compose(&b)) == 0.0);
    }

    #[test]
    fn apply_is_the_matrix_vector_product(r in rotation(), v in prop::array::uniform3(-10.0..10.0f64)) {
        let m = r.to_matrix();
        let rotated = r.apply(v).unwrap();
        for i in 0..3 {
            let expected: f64 = (0..3).map(|k| m[i][k] * v[k]).sum();
            prop_assert!((rotated[i] - expected).abs() <= 1e-14);
        }
    }

    #[test]
    fn inverse_is_the_transpose(r in rotation()) {
        let m = r.to_matrix();
        let inv = r.inverse().to_matrix();
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((inv[i][j] - m[j][i]).abs() <= 1e-16);
            }
        }
        prop_assert!(r.compose(&r.inverse()).angle_to(&Rotation::identity()) <= 1e-15);
        prop_assert!(r.difference(&r).angle_to(&Rotation::identity()) <= 1e-15);
    }

    #[test]
    fn negated_quaternion_is_the_same_rotation(r in rotation()) {
        let q = r.to_quaternion();
        let p = Rotation::from_quaternion(q).unwrap();
        let n = Rotation::from_quaternion(Quaternion { w: -q.w, x: -q.x, y: -q.y, z: -q.z }).unwrap();
        // Bit for bit the same rotation, whichever sign it was given with.
        prop_assert_eq!(n.to_quaternion(), p.to_quaternion());
        prop_assert_eq!(n.to_matrix(), p.to_matrix());
        prop_assert_eq!(p.angle_to(&n), 0.0);
    }

    #[test]
    fn extrinsic_equals_intrinsic_reversed(a in -PI..PI, b in -PI..PI, c in -PI..PI) {
        for intrinsic in EulerSequence::ALL.iter().filter(|s| s.kind() == EulerKind::Intrinsic) {
            let [x, y, z] = intrinsic.axes();
            let text: String = [z, y, x].iter().map(|axis| ['x', 'y', 'z'][axis.index()]).collect();
            let extrinsic = EulerSequence::parse(&text).unwrap();
            let ri = Rotation::from_euler(*intrinsic, [a, b, c]).unwrap();
            let re = Rotation::from_euler(extrinsic, [c, b, a]).unwrap();
            prop_assert!(ri.angle_to(&re) <= 1e-15, "{} vs {}", intrinsic, extrinsic);
            // The conversion back agrees too (away from lock).
            let ei = ri.to_euler(*intrinsic).angles;
            let ee = re.to_euler(extrinsic).angles;
            if !ri.to_euler(*intrinsic).gimbal_lock {
                prop_assert!((ei[0] - ee[2]).abs() <= 1e-12 && (ei[2] - ee[0]).abs() <= 1e-12);
            }
        }
    }

    #[test]
    fn angle_to_is_symmetric_and_a_metric(a in rotation(), b in rotation(), c in rotation()) {
        let ab = a.angle_to(&b);
        prop_assert!((0.0..=PI).contains(&ab));
        prop_assert!((ab - b.angle_to(&a)).abs() <= 1e-15);
        prop_assert!(a.angle_to(&c) <= ab + b.angle_to(&c) + 1e-14);
        prop_assert!((a.difference(&b).to_axis_angle().angle - ab).abs() <= 1e-14);
    }

    #[test]
    fn slerp_moves_at_constant_speed(a in rotation(), b in rotation(), t in 0.0..1.0f64) {
        let total = a.angle_to(&b);
        let s = a.slerp(&b, t).unwrap();
        prop_assert!((a.angle_to(&s) - t * total).abs() <= 1e-13);
        prop_assert!((s.angle_to(&b) - (1.0 - t) * total).abs() <= 1e-13);
        prop_assert!(a.slerp(&b, 0.0).unwrap().angle_to(&a) <= 1e-15);
        prop_assert!(a.slerp(&b, 1.0).unwrap().angle_to(&b) <= 1e-15);
    }
}
