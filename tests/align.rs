//! Rotation::between and Rotation::align_vectors.
#![cfg(not(target_arch = "wasm32"))]

use rotations::{Error, RandomRotations, Rotation};

fn unit(v: [f64; 3]) -> [f64; 3] {
    let m = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let v = v.map(|x| x / m);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

#[test]
fn between_maps_one_direction_onto_the_other_by_the_smallest_angle() {
    for (a, b) in [
        ([1.0, 2.0, 3.0], [-2.0, 0.5, 1.0]),
        ([0.0, 0.0, 1.0], [0.0, 1e-9, 1.0]),
        ([1e200, 0.0, 0.0], [0.0, 1e-200, 0.0]),
    ] {
        let r = Rotation::between(a, b).unwrap();
        let mapped = unit(r.apply(a).unwrap());
        let target = unit(b);
        for i in 0..3 {
            assert!(
                (mapped[i] - target[i]).abs() < 1e-15,
                "{a:?} -> {b:?}: {mapped:?}"
            );
        }
        let cos = unit(a).iter().zip(unit(b)).map(|(x, y)| x * y).sum::<f64>();
        assert!((r.to_axis_angle().angle - cos.clamp(-1.0, 1.0).acos()).abs() < 1e-7);
    }
}

#[test]
fn nearly_opposite_vectors_keep_full_accuracy() {
    // b = −a turned by 1e-10 rad about z: the answer is 180° − 1e-10 about an axis ⟂ a.
    let a = [1.0, 0.0, 0.0];
    let b = [-(1e-10f64).cos(), -(1e-10f64).sin(), 0.0];
    let r = Rotation::between(a, b).unwrap();
    let mapped = r.apply(a).unwrap();
    for i in 0..3 {
        assert!((mapped[i] - b[i]).abs() < 1e-16, "{mapped:?} vs {b:?}");
    }
    // w = cos(θ/2) = sin(1e-10 / 2) carries the small distance from 180° to full relative precision.
    let w = r.to_quaternion().w;
    assert!((w - (0.5e-10f64).sin()).abs() < 1e-15 * w, "w = {w:e}");
}

#[test]
fn exactly_opposite_vectors_turn_half_way_about_a_documented_axis() {
    let r = Rotation::between([0.0, 2.0, 0.0], [0.0, -1.0, 0.0]).unwrap();
    let a = r.to_axis_angle();
    assert_eq!(a.angle, std::f64::consts::PI);
    // from × e_x (x is the least aligned axis of (0, 2, 0)) = (0, 0, −2) → canonical (0, 0, 1)
    assert_eq!(a.axis, [0.0, 0.0, 1.0]);
    assert!(
        Rotation::between([3.0, 0.0, 0.0], [1.0, 0.0, 0.0])
            .unwrap()
            .angle_to(&Rotation::identity())
            == 0.0
    );
}

#[test]
fn align_vectors_recovers_a_rotation_from_noisy_pairs() {
    let truth = Rotation::from_rotation_vector([0.3, -2.0, 0.5]).unwrap();
    let a: Vec<[f64; 3]> = RandomRotations::new(3)
        .take(20)
        .map(|r| r.to_rotation_vector())
        .collect();
    let b: Vec<[f64; 3]> = a.iter().map(|v| truth.apply(*v).unwrap()).collect();
    let fit = Rotation::align_vectors(&a, &b, None).unwrap();
    assert!(
        fit.rotation.angle_to(&truth) < 1e-14 && fit.rms < 1e-14,
        "{:?}",
        fit.rms
    );
    // Noise raises the residual, not the error much.
    let noisy: Vec<[f64; 3]> = b
        .iter()
        .enumerate()
        .map(|(i, v)| {
            [
                v[0] + 1e-3 * (i as f64).sin(),
                v[1],
                v[2] - 1e-3 * (i as f64).cos(),
            ]
        })
        .collect();
    let fit = Rotation::align_vectors(&a, &noisy, None).unwrap();
    assert!(fit.rotation.angle_to(&truth) < 2e-3 && fit.rms > 1e-4 && fit.rms < 2e-3);
    // A zero weight removes a pair.
    let mut spoiled = b.clone();
    spoiled[0] = [100.0, 0.0, 0.0];
    let mut weights = vec![1.0; 20];
    weights[0] = 0.0;
    let fit = Rotation::align_vectors(&a, &spoiled, Some(&weights)).unwrap();
    assert!(fit.rotation.angle_to(&truth) < 1e-14);
}

#[test]
fn one_pair_is_the_shortest_arc_and_reflections_give_the_best_rotation() {
    let fit = Rotation::align_vectors(&[[1.0, 0.0, 0.0]], &[[0.0, 1.0, 0.0]], None).unwrap();
    assert!(
        fit.rotation
            .angle_to(&Rotation::between([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap())
            == 0.0
    );
    assert!(fit.rms < 3e-16);
    // b is a mirror image of a: no rotation fits exactly, the best one still is a rotation.
    let a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let b = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    let fit = Rotation::align_vectors(&a, &b, None).unwrap();
    assert!(fit.rms > 0.5);
    assert!(fit.rotation.to_quaternion().w.is_finite());
}

#[test]
fn bad_input_is_refused() {
    assert!(matches!(
        Rotation::between([0.0; 3], [1.0, 0.0, 0.0]),
        Err(Error::ZeroLength { argument: "from" })
    ));
    assert!(matches!(
        Rotation::between([1.0, 0.0, 0.0], [0.0; 3]),
        Err(Error::ZeroLength { argument: "to" })
    ));
    assert!(matches!(
        Rotation::between([f64::NAN, 0.0, 0.0], [1.0, 0.0, 0.0]),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        Rotation::align_vectors(&[], &[], None),
        Err(Error::Empty { .. })
    ));
    assert!(matches!(
        Rotation::align_vectors(&[[1.0, 0.0, 0.0]], &[], None),
        Err(Error::UnequalCounts { .. })
    ));
    let e = Rotation::align_vectors(
        &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[1.0, 0.0, f64::INFINITY], [0.0, 1.0, 0.0]],
        None,
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "element 0: b[2] is Infinity; every number must be finite"
    );
    assert!(matches!(
        Rotation::align_vectors(
            &[[0.0; 3], [0.0; 3]],
            &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            None
        ),
        Err(Error::ZeroLength { .. })
    ));
}
