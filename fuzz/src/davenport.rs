//! Davenport angles: `Rotation::from_davenport` and `to_davenport` about
//! fuzzed axes (raw numbers, coordinate axes scaled, or built perpendicular
//! with any angle λ between the first and third and any lengths), with an
//! oracle for acceptance (finite, non-zero, consecutive axes perpendicular
//! within `DAVENPORT_TOLERANCE`), an independent reference product, the
//! ranges, the lock flag and the round trip; with the coordinate axes
//! `from_euler`'s bits and `to_euler`'s angles. [`coordinate_agreement`] is
//! also run on every rotation of the `rotation` target.

use rotations::{EulerKind, EulerSequence, Rotation, DAVENPORT_TOLERANCE, GIMBAL_LOCK_TOLERANCE};
use std::f64::consts::PI;

use crate::check::*;
use crate::Input;

type V3 = [f64; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The angle by which unit `a` and `b` miss being perpendicular.
fn deviation(a: V3, b: V3) -> f64 {
    dot(a, b).atan2(norm(&cross(a, b))).abs()
}

/// The coordinate axes of an Euler sequence as Davenport axes (unit).
fn sequence_axes(sequence: EulerSequence) -> [V3; 3] {
    sequence.axes().map(|a| {
        let mut v = [0.0; 3];
        v[a.index()] = 1.0;
        v
    })
}

/// With the coordinate axes of each of the 24 sequences, `to_davenport` is
/// `to_euler` (to rounding; see below), lock flag included; and
/// `from_davenport` of those angles is `from_euler` of them, bit for bit.
pub fn coordinate_agreement(r: &Rotation) {
    for sequence in EulerSequence::ALL {
        let axes = sequence_axes(sequence);
        let e = r.to_euler(sequence);
        let d = r
            .to_davenport(axes, sequence.kind())
            .unwrap_or_else(|err| panic!("to_davenport({sequence:?} axes) refused: {err}"));
        // The same angles. (The native tests check the same bits; in this
        // build, at exact half turns such as q = (0, 0, 0, 1), the two give
        // −π and π − 1 ulp, or ∓2.2e-16, for an outer angle: the same rotation.)
        let same = |a: f64, b: f64| {
            let gap = (a - b).abs();
            gap <= 4e-15 || (gap - 2.0 * PI).abs() <= 4e-15
        };
        assert!(
            (0..3).all(|i| same(d.angles[i], e.angles[i])),
            "to_davenport vs to_euler {sequence:?}: {:?} vs {:?}; q = {:?}",
            d.angles,
            e.angles,
            wxyz(r)
        );
        assert_eq!(
            d.gimbal_lock, e.gimbal_lock,
            "lock flag vs to_euler {sequence:?}"
        );
        let from = Rotation::from_davenport(axes, sequence.kind(), e.angles).unwrap();
        let euler = Rotation::from_euler(sequence, e.angles).unwrap();
        assert_eq!(
            wxyz(&from),
            wxyz(&euler),
            "from_davenport vs from_euler {sequence:?}"
        );
    }
}

/// The reference rotation of Davenport angles about unit axes.
fn reference(units: [V3; 3], order: EulerKind, angles: V3) -> Q {
    let f = |i: usize| {
        let (s, c) = (0.5 * angles[i]).sin_cos();
        let n = units[i];
        [c, s * n[0], s * n[1], s * n[2]]
    };
    match order {
        EulerKind::Intrinsic => qmul(qmul(f(0), f(1)), f(2)),
        EulerKind::Extrinsic => qmul(qmul(f(2), f(1)), f(0)),
    }
}

/// λ for the extrinsic form (the given axes, or reversed for intrinsic):
/// the signed angle from the first to the third about the second.
fn lambda(units: [V3; 3], order: EulerKind) -> f64 {
    let (e1, e2, e3) = match order {
        EulerKind::Extrinsic => (units[0], units[1], units[2]),
        EulerKind::Intrinsic => (units[2], units[1], units[0]),
    };
    dot(cross(e1, e2), e3).atan2(dot(e1, e3))
}

pub fn run(data: &[u8]) {
    let mut input = Input::new(data);
    let mode = input.byte();
    let order = if input.bool() {
        EulerKind::Extrinsic
    } else {
        EulerKind::Intrinsic
    };
    let sequence = EulerSequence::ALL[input.byte() as usize % 24];
    let angles: V3 = input.numbers();
    let axes: [V3; 3] = match mode % 3 {
        0 => {
            let v: [f64; 9] = input.numbers();
            [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]
        }
        1 => {
            // The coordinate axes of a sequence, each times a fuzzed length.
            let scales: V3 = input.numbers();
            let base = sequence_axes(sequence);
            std::array::from_fn(|i| base[i].map(|c| c * scales[i]))
        }
        _ => {
            // e2 ⟂ e1, e3 = cos λ e1 + sin λ (e1 × e2): perpendicular to a few ulp.
            let (first, hint): (V3, V3) = (input.numbers(), input.numbers());
            let turn = input.number();
            let scales: V3 = input.numbers();
            let (Some(e1), Some(e2)) = (unit(first), unit(cross(first, hint))) else {
                return;
            };
            // Once more against e1: the cross product of nearly parallel
            // vectors is rounded far from perpendicular.
            let along = dot(e2, e1);
            let Some(e2) = unit([0, 1, 2].map(|i| e2[i] - along * e1[i])) else {
                return;
            };
            let w = cross(e1, e2);
            let (s, c) = if turn.is_finite() {
                turn.sin_cos()
            } else {
                (0.0, 1.0)
            };
            let e3 = [0, 1, 2].map(|i| c * e1[i] + s * w[i]);
            let built = [e1, e2, e3];
            std::array::from_fn(|i| built[i].map(|x| x * scales[i]))
        }
    };
    let flat: Vec<f64> = axes.iter().flatten().copied().collect();

    // The oracle: when it must be accepted, refused, or rounding decides.
    let units = [unit(axes[0]), unit(axes[1]), unit(axes[2])];
    let axes_ok: Option<bool> = if !all_finite(&flat) || units.iter().any(Option::is_none) {
        Some(false)
    } else {
        let u = units.map(Option::unwrap);
        let d = deviation(u[0], u[1]).max(deviation(u[1], u[2]));
        if d > DAVENPORT_TOLERANCE * (1.0 + 1e-6) {
            Some(false)
        } else if d < DAVENPORT_TOLERANCE * (1.0 - 1e-6) {
            Some(true)
        } else {
            None
        }
    };

    let result = Rotation::from_davenport(axes, order, angles);
    match &result {
        Ok(r) => {
            assert_ne!(
                axes_ok,
                Some(false),
                "from_davenport accepted axes {axes:?}"
            );
            assert!(
                all_finite(&angles),
                "from_davenport accepted angles {angles:?}"
            );
            check_unit(r, "from_davenport");
            let u = units.map(Option::unwrap);
            let truth = reference(u, order, angles);
            let error = geodesic(wxyz(r), truth);
            assert!(
                error <= 4e-15,
                "from_davenport: {error:e} rad from the reference; axes {axes:?}, {order:?}, angles {angles:?}"
            );
        }
        Err(e) => {
            check_error(e);
            assert_eq!(e.index(), None, "a scalar error has no batch index");
            assert!(
                axes_ok != Some(true) || !all_finite(&angles),
                "from_davenport refused axes {axes:?}, angles {angles:?}: {e}"
            );
        }
    }
    if mode % 3 == 1 && scales_positive(&axes, sequence) && all_finite(&angles) {
        // Positive multiples of the coordinate axes: the Euler bits.
        let euler = Rotation::from_euler(sequence, angles).unwrap();
        let d = Rotation::from_davenport(axes, sequence.kind(), angles).unwrap();
        assert_eq!(
            wxyz(&d),
            wxyz(&euler),
            "from_davenport vs from_euler {sequence:?}"
        );
    }

    // to_davenport of that rotation (or of a fuzzed one) about the same axes.
    let r = match result {
        Ok(r) => r,
        Err(_) => Rotation::random(input.u64()),
    };
    match r.to_davenport(axes, order) {
        Ok(d) => {
            assert_ne!(axes_ok, Some(false), "to_davenport accepted axes {axes:?}");
            let u = units.map(Option::unwrap);
            let ctx = format!("axes {axes:?}, {order:?}, q = {:?}: {d:?}", wxyz(&r));
            assert!(
                all_finite(&d.angles),
                "to_davenport: non-finite angles ({ctx})"
            );
            assert!(
                d.angles[0].abs() <= PI && d.angles[2].abs() <= PI,
                "to_davenport: first or third angle outside [-π, π] ({ctx})"
            );
            assert!(
                (0.0..=PI / 2.0).contains(&d.lock_distance),
                "to_davenport: lock distance ({ctx})"
            );
            assert_eq!(
                d.gimbal_lock,
                d.lock_distance <= GIMBAL_LOCK_TOLERANCE,
                "lock flag ({ctx})"
            );
            if d.gimbal_lock {
                assert_eq!(
                    d.angles[2], 0.0,
                    "to_davenport: third angle at lock ({ctx})"
                );
            }
            // scipy's range for the middle angle; near λ = 0 and ±π the sign
            // of λ is a rounding, and either range, [−π, 0] or [0, π], fits.
            let l = lambda(u, order);
            let slack = 1e-12 + 4.0 * deviation(u[0], u[1]).max(deviation(u[1], u[2]));
            let (low, high) = if l >= 0.0 {
                (-l, PI - l)
            } else {
                (-(PI + l), -l)
            };
            let inside = d.angles[1] >= low - slack && d.angles[1] <= high + slack;
            let either = (l.abs() < 1e-9 || PI - l.abs() < 1e-9) && d.angles[1].abs() <= PI + slack;
            assert!(
                inside || either,
                "middle angle outside [{low}, {high}] (λ = {l}; {ctx})"
            );
            // The round trip: exact for the axes made perpendicular, so
            // off by about the deviation the tolerance lets through.
            let back = Rotation::from_davenport(axes, order, d.angles).unwrap();
            let allowed = ROUND_TRIP + 8.0 * (deviation(u[0], u[1]) + deviation(u[1], u[2]));
            let error = angle_between(&r, &back);
            assert!(
                error <= allowed,
                "to_davenport round trip off by {error:e} rad ({ctx})"
            );
        }
        Err(e) => {
            check_error(&e);
            assert_ne!(
                axes_ok,
                Some(true),
                "to_davenport refused axes {axes:?}: {e}"
            );
        }
    }
}

/// Mode 1's axes are positive multiples of the sequence's axes.
fn scales_positive(axes: &[V3; 3], sequence: EulerSequence) -> bool {
    let base = sequence_axes(sequence);
    (0..3).all(|i| {
        let k = dot(axes[i], base[i]);
        k.is_finite() && k > 0.0
    })
}
