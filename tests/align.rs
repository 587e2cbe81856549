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

fn close(a: [f64; 3], b: [f64; 3], tolerance: f64) {
    for i in 0..3 {
        assert!((a[i] - b[i]).abs() <= tolerance, "{a:?} vs {b:?}");
    }
}

/// Issue 13: an infinite weight aligns its pair exactly and fits the rest
/// about it (scipy's `align_vectors` with a primary pair).
#[test]
fn an_infinite_weight_aligns_that_pair_exactly_and_fits_the_rest_about_it() {
    let inf = f64::INFINITY;
    // x onto y exactly (90° about z), then about y: z is turned towards (1, 0, 1), 45°.
    let a = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let b = [[0.0, 2.0, 0.0], [1.0, 0.0, 1.0]];
    let fit = Rotation::align_vectors(&a, &b, Some(&[inf, 1.0])).unwrap();
    let expected = Rotation::from_axis_angle([0.0, 1.0, 0.0], std::f64::consts::FRAC_PI_4)
        .unwrap()
        .compose(&Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap());
    assert!(
        fit.rotation.angle_to(&expected) < 4e-16,
        "{:e}",
        fit.rotation.angle_to(&expected)
    );
    close(
        fit.rotation.apply([1.0, 0.0, 0.0]).unwrap(),
        [0.0, 1.0, 0.0],
        3e-16,
    );
    let h = std::f64::consts::FRAC_1_SQRT_2;
    close(
        fit.rotation.apply([0.0, 0.0, 1.0]).unwrap(),
        [h, 0.0, h],
        3e-16,
    );
    // The RMS is over the other pair: |(1, 0, 1) − (1, 0, 1)/√2| = √2 − 1.
    assert!((fit.rms - (2f64.sqrt() - 1.0)).abs() < 1e-15, "{}", fit.rms);
    // The primary pair may be anywhere; the order of the others does not matter.
    let fit2 = Rotation::align_vectors(
        &[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
        &[[1.0, 0.0, 1.0], [0.0, 2.0, 0.0]],
        Some(&[1.0, inf]),
    )
    .unwrap();
    assert!(fit2.rotation.angle_to(&fit.rotation) < 4e-16);

    // The limit of ever larger finite weights, on a noisy fit.
    let truth = Rotation::from_rotation_vector([0.4, -1.1, 0.6]).unwrap();
    let a = [
        [1.0, 2.0, 3.0],
        [-1.0, 0.5, 0.2],
        [0.3, -0.7, 1.0],
        [2.0, 0.0, -1.0],
    ];
    let noise = [
        [0.0, 0.0, 0.0],
        [0.02, -0.01, 0.03],
        [-0.03, 0.02, 0.01],
        [0.01, 0.04, -0.02],
    ];
    let b: Vec<[f64; 3]> = a
        .iter()
        .zip(noise)
        .map(|(v, n)| {
            let r = truth.apply(*v).unwrap();
            std::array::from_fn(|k| r[k] + n[k])
        })
        .collect();
    let exact = Rotation::align_vectors(&a, &b, Some(&[1.0, inf, 2.0, 0.5])).unwrap();
    // The finite fits approach it like 1/w (until the finite q-method itself
    // runs out of precision, near w = 1e9): w · distance settles.
    let distance = |w: f64| {
        let fit = Rotation::align_vectors(&a, &b, Some(&[1.0, w, 2.0, 0.5])).unwrap();
        exact.rotation.angle_to(&fit.rotation)
    };
    let (d5, d6, d7) = (distance(1e5), distance(1e6), distance(1e7));
    assert!(d7 < d6 && d6 < d5 && d7 < 1e-8, "{d5:e} {d6:e} {d7:e}");
    assert!((d6 * 1e6 / (d7 * 1e7) - 1.0).abs() < 1e-2, "{d6:e} {d7:e}");
    assert!((d5 * 1e5 / (d6 * 1e6) - 1.0).abs() < 1e-2, "{d5:e} {d6:e}");
    close(unit(exact.rotation.apply(a[1]).unwrap()), unit(b[1]), 4e-16);
    // The weighted RMS of the other three pairs.
    let others = [0, 2, 3];
    let w = [1.0, 2.0, 0.5];
    let sum: f64 = others
        .iter()
        .zip(w)
        .map(|(i, w)| {
            let r = exact.rotation.apply(a[*i]).unwrap();
            w * (0..3).map(|k| (b[*i][k] - r[k]).powi(2)).sum::<f64>()
        })
        .sum();
    assert!(
        (exact.rms - (sum / 3.5).sqrt()).abs() < 1e-15,
        "{} vs {}",
        exact.rms,
        (sum / 3.5).sqrt()
    );

    // One pair, or others of weight 0: the shortest arc, RMS 0.
    let arc = Rotation::between([1.0, 2.0, 3.0], [-2.0, 0.5, 1.0]).unwrap();
    let one =
        Rotation::align_vectors(&[[1.0, 2.0, 3.0]], &[[-2.0, 0.5, 1.0]], Some(&[inf])).unwrap();
    assert_eq!(one.rotation.to_quaternion(), arc.to_quaternion());
    assert_eq!(one.rms, 0.0);
    let zero = Rotation::align_vectors(
        &[[1.0, 2.0, 3.0], [0.0, 1.0, 0.0]],
        &[[-2.0, 0.5, 1.0], [1.0, 0.0, 0.0]],
        Some(&[inf, 0.0]),
    )
    .unwrap();
    assert_eq!(zero.rotation.to_quaternion(), arc.to_quaternion());
    assert_eq!(zero.rms, 0.0);
    // Other pairs parallel to the primary one carry no information about the twist.
    let parallel = Rotation::align_vectors(
        &[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0]],
        &[[-2.0, 0.5, 1.0], [-4.0, 1.0, 2.0]],
        Some(&[inf, 1.0]),
    )
    .unwrap();
    assert!(parallel.rotation.angle_to(&arc) < 1e-15);
    // Opposite primary vectors: a half turn, then the fit about it.
    let flip = Rotation::align_vectors(
        &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        Some(&[inf, 1.0]),
    )
    .unwrap();
    close(
        flip.rotation.apply([1.0, 0.0, 0.0]).unwrap(),
        [-1.0, 0.0, 0.0],
        3e-16,
    );
    close(
        flip.rotation.apply([0.0, 1.0, 0.0]).unwrap(),
        [0.0, 0.0, 1.0],
        3e-16,
    );
    assert!(flip.rms < 1e-15);
    // Huge and tiny vectors: lengths do not matter.
    let scaled = Rotation::align_vectors(
        &[[1e300, 0.0, 0.0], [0.0, 0.0, 1e-300]],
        &[[0.0, 1e-300, 0.0], [1e300, 0.0, 1e300]],
        Some(&[inf, 1.0]),
    )
    .unwrap();
    assert!(scaled.rotation.angle_to(&expected) < 4e-16);
}

#[test]
fn infinite_weights_are_refused_when_they_cannot_be_honoured() {
    let inf = f64::INFINITY;
    let a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let e = Rotation::align_vectors(&a, &a, Some(&[1.0, inf, inf])).unwrap_err();
    assert_eq!(
        e,
        Error::TooManyInfiniteWeights {
            first: 1,
            second: 2
        }
    );
    assert_eq!(e.code(), "too-many-infinite-weights");
    assert_eq!(
        e.to_string(),
        "weights[1] and weights[2] are both Infinity; only one pair can be aligned exactly, \
         give the other pairs finite weights"
    );
    let e = Rotation::align_vectors(&a, &a, Some(&[inf, 1.0])).unwrap_err();
    assert!(matches!(e, Error::UnequalCounts { .. }), "{e:?}");
    let e = Rotation::align_vectors(&a, &a, Some(&[inf, f64::NAN, 1.0])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "weights[1] = NaN is outside [0, Infinity]; give a value in that range"
    );
    let e = Rotation::align_vectors(&a, &a, Some(&[inf, -1.0, 1.0])).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { .. }), "{e:?}");
    let e = Rotation::align_vectors(&a, &a, Some(&[-inf, 1.0, 1.0])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "weights[0] = -Infinity is outside [0, Infinity]; give a value in that range"
    );
    // The same without an infinite weight: Infinity is allowed, so NaN is out of range.
    let e = Rotation::align_vectors(&a, &a, Some(&[1.0, 1.0, f64::NAN])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "weights[2] = NaN is outside [0, Infinity]; give a value in that range"
    );
    assert_eq!(e.code(), "out-of-range");
    // A zero primary vector has no direction to align.
    let e = Rotation::align_vectors(
        &[[1.0, 0.0, 0.0], [0.0; 3]],
        &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        Some(&[1.0, inf]),
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "element 1: a has zero length; give a non-zero a (it is normalised)"
    );
}
