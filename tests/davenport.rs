//! Davenport angles (Euler angles about any three axes): agreement with the
//! Euler angles for the coordinate axes, round trips with non-orthogonal
//! first/third axes, scipy 1.17's values and ranges, gimbal lock, errors.

use rotations::{
    Error, ErrorClass, EulerKind, EulerSequence, Quaternion, QuaternionOrder, Rotation,
    DAVENPORT_TOLERANCE, GIMBAL_LOCK_TOLERANCE,
};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const X: [f64; 3] = [1.0, 0.0, 0.0];
const Y: [f64; 3] = [0.0, 1.0, 0.0];
const Z: [f64; 3] = [0.0, 0.0, 1.0];
const ORDERS: [EulerKind; 2] = [EulerKind::Intrinsic, EulerKind::Extrinsic];

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn angle(&mut self) -> f64 {
        (2.0 * self.next() - 1.0) * PI
    }
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let v = [0; 3].map(|_| 2.0 * self.next() - 1.0);
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                return v.map(|c| c / n);
            }
        }
    }
    fn rotation(&mut self) -> Rotation {
        let q = [0; 4].map(|_| 2.0 * self.next() - 1.0);
        Rotation::from_quaternion(Quaternion {
            w: q[0],
            x: q[1],
            y: q[2],
            z: q[3],
        })
        .unwrap()
    }
}

fn coordinate(axis: rotations::Axis) -> [f64; 3] {
    [X, Y, Z][axis.index()]
}

/// The Davenport axes and order of an Euler sequence.
fn davenport_of(s: EulerSequence) -> ([[f64; 3]; 3], EulerKind) {
    (s.axes().map(coordinate), s.kind())
}

/// Distance in units of the last place of the larger of |a|, |b| and 1
/// (angles are computed to absolute accuracy), ±2π apart counted as equal
/// (−π and π are one angle).
fn ulps(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    let d = d.min((d - TAU).abs());
    d / (f64::EPSILON * a.abs().max(b.abs()).max(1.0))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalized(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

/// An axis set with the second axis perpendicular to the first and the third
/// and the angle `lambda` from the first to the third (about −second, as
/// in the module notes for extrinsic order).
fn axis_set(first: [f64; 3], second_hint: [f64; 3], lambda: f64) -> [[f64; 3]; 3] {
    let u2 = normalized(cross(first, second_hint));
    let w = cross(first, u2);
    let third = [0, 1, 2].map(|i| lambda.cos() * first[i] + lambda.sin() * w[i]);
    [first, u2, third]
}

/// The signed λ of an axis set in an order: atan2(e₃·(e₁×e₂), e₃·e₁) for
/// the extrinsic form (e₁, e₂, e₃).
fn lambda_of(axes: [[f64; 3]; 3], order: EulerKind) -> f64 {
    let (e1, e2, e3) = match order {
        EulerKind::Extrinsic => (axes[0], axes[1], axes[2]),
        EulerKind::Intrinsic => (axes[2], axes[1], axes[0]),
    };
    let n = |v: [f64; 3]| normalized(v);
    let (e1, e2, e3) = (n(e1), n(e2), n(e3));
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // e₃·(e₁×e₂) as (e₃×e₁)·e₂: exactly 0 when e₃ = ±e₁.
    dot(cross(e3, e1), e2).atan2(dot(e3, e1))
}

// ---------------------------------------------------------------------------
// Coordinate axes: the Euler angles, all 24 sequences, both directions.

#[test]
fn from_davenport_with_coordinate_axes_is_from_euler_for_all_24() {
    let mut random = Random(0x5EED_0001);
    for s in EulerSequence::ALL {
        let (axes, order) = davenport_of(s);
        let mut angle_sets = vec![[0.0; 3], [PI, PI, PI], [-PI, 0.5, PI]];
        for _ in 0..200 {
            angle_sets.push([random.angle(), random.angle(), random.angle()]);
        }
        for middle in s.singular_middle_angles() {
            angle_sets.push([random.angle(), middle, random.angle()]);
            angle_sets.push([random.angle(), middle + 1e-10, random.angle()]);
            angle_sets.push([random.angle(), middle - 1e-10, random.angle()]);
        }
        angle_sets.push([1e300, -7e12, 3.5]);
        for angles in angle_sets {
            let d = Rotation::from_davenport(axes, order, angles).unwrap();
            let e = Rotation::from_euler(s, angles).unwrap();
            let (dq, eq) = (
                d.to_quaternion_array(QuaternionOrder::Xyzw),
                e.to_quaternion_array(QuaternionOrder::Xyzw),
            );
            for i in 0..4 {
                assert!(
                    (dq[i] - eq[i]).abs() <= f64::EPSILON,
                    "{s} {angles:?}: {dq:?} vs {eq:?}"
                );
            }
        }
    }
}

#[test]
fn to_davenport_with_coordinate_axes_is_to_euler_for_all_24() {
    let mut random = Random(0x5EED_0002);
    let mut worst: f64 = 0.0;
    for s in EulerSequence::ALL {
        let (axes, order) = davenport_of(s);
        let mut rotations = vec![Rotation::identity()];
        for _ in 0..300 {
            rotations.push(random.rotation());
        }
        for middle in s.singular_middle_angles() {
            for offset in [0.0, 1e-10, -1e-10, 1e-15, 4e-16, 1e-14, 1e-6] {
                for _ in 0..10 {
                    let angles = [random.angle(), middle + offset, random.angle()];
                    rotations.push(Rotation::from_euler(s, angles).unwrap());
                }
            }
        }
        for r in rotations {
            let d = r.to_davenport(axes, order).unwrap();
            let e = r.to_euler(s);
            assert_eq!(d.gimbal_lock, e.gimbal_lock, "{s} {r:?}");
            for i in 0..3 {
                let u = ulps(d.angles[i], e.angles[i]);
                worst = worst.max(u);
                assert!(
                    u <= 4.0,
                    "{s} {r:?}: {:?} vs {:?} ({u} ulp)",
                    d.angles,
                    e.angles
                );
            }
            assert!(
                (d.lock_distance - e.lock_distance).abs() <= 4.0 * f64::EPSILON,
                "{s}"
            );
            if e.gimbal_lock {
                assert_eq!(d.angles[2], 0.0);
            }
        }
    }
    println!("worst Davenport vs Euler: {worst} ulp");
}

#[test]
fn scaled_and_negated_coordinate_axes_still_work() {
    // Lengths are normalised away; a negated axis negates its angle.
    let r = Rotation::from_rotation_vector([0.3, -0.4, 1.2]).unwrap();
    let e = r.to_euler(EulerSequence::parse("ZYX").unwrap());
    for scale in [1e-300, 3.0, 49.0, 1e300, f64::MAX] {
        let axes = [Z, Y, X].map(|a| a.map(|c| c * scale));
        let d = r.to_davenport(axes, EulerKind::Intrinsic).unwrap();
        for i in 0..3 {
            assert!(ulps(d.angles[i], e.angles[i]) <= 2.0, "{scale}: {d:?}");
        }
        let back = Rotation::from_davenport(axes, EulerKind::Intrinsic, d.angles).unwrap();
        assert!(back.angle_to(&r) < 1e-15);
    }
    let negated = [[0.0, 0.0, -1.0], Y, X];
    let d = Rotation::from_davenport(negated, EulerKind::Intrinsic, [0.25, 0.5, -0.75]).unwrap();
    let e =
        Rotation::from_euler(EulerSequence::parse("ZYX").unwrap(), [-0.25, 0.5, -0.75]).unwrap();
    assert!(d.angle_to(&e) < 1e-15);
}

// ---------------------------------------------------------------------------
// Arbitrary axes.

/// Axis sets for the round trips: random first axes, λ across (−π, π],
/// including 0 (first = third), ±π/2 (perpendicular) and π (opposite).
fn axis_sets(random: &mut Random) -> Vec<[[f64; 3]; 3]> {
    let mut sets = vec![
        [Z, Y, [1.0, 0.0, 1.0]],
        [[2.0, 0.0, 0.0], Y, [1.0, 0.0, 1.0]],
        [[1.0, 2.0, 2.0], [2.0, 1.0, -2.0], [-2.0, 2.0, -1.0]],
        [X, Y, [1.0, 0.0, -1.0]],
        [X, Y, [-1.0, 0.0, 0.0]],
        [X, Y, X],
    ];
    for lambda in [
        0.0,
        1e-9,
        -1e-9,
        0.3,
        -0.3,
        FRAC_PI_2,
        -FRAC_PI_2,
        2.5,
        -2.5,
        PI - 1e-9,
        PI,
    ] {
        for _ in 0..4 {
            sets.push(axis_set(random.unit(), random.unit(), lambda));
        }
    }
    for _ in 0..40 {
        sets.push(axis_set(random.unit(), random.unit(), random.angle()));
    }
    sets
}

#[test]
fn round_trips_with_any_angle_between_the_first_and_third_axes() {
    let mut random = Random(0x5EED_0003);
    let mut worst: f64 = 0.0;
    for axes in axis_sets(&mut random) {
        for order in ORDERS {
            for _ in 0..50 {
                let r = random.rotation();
                let d = r.to_davenport(axes, order).unwrap();
                let back = Rotation::from_davenport(axes, order, d.angles).unwrap();
                let error = back.angle_to(&r);
                worst = worst.max(error);
                assert!(error < 2e-15, "{axes:?} {order:?}: {error:e}");
            }
        }
    }
    println!("worst round trip: {worst:e} rad");
}

#[test]
fn angles_in_range_come_back_and_the_ranges_are_scipys() {
    let mut random = Random(0x5EED_0004);
    for axes in axis_sets(&mut random) {
        for order in ORDERS {
            let lambda = lambda_of(axes, order);
            // scipy 1.17: [−λ, π − λ] for λ ≥ 0, [−(π − |λ|), |λ|] for λ < 0.
            let (low, high) = if lambda >= 0.0 {
                (-lambda, PI - lambda)
            } else {
                (-(PI - lambda.abs()), lambda.abs())
            };
            for _ in 0..50 {
                let d = random.rotation().to_davenport(axes, order).unwrap();
                let slack = 4.0 * f64::EPSILON;
                assert!(
                    d.angles[1] >= low - slack && d.angles[1] <= high + slack,
                    "{axes:?} {order:?} λ = {lambda}: middle {}",
                    d.angles[1]
                );
                assert!(d.angles[0].abs() <= PI && d.angles[2].abs() <= PI);
                // Angles strictly inside the ranges come back.
                let inside = [
                    random.angle() * 0.999,
                    low + (high - low) * (0.01 + 0.98 * random.next()),
                    random.angle() * 0.999,
                ];
                let r = Rotation::from_davenport(axes, order, inside).unwrap();
                let again = r.to_davenport(axes, order).unwrap();
                for i in 0..3 {
                    assert!(
                        (again.angles[i] - inside[i]).abs() < 1e-12,
                        "{axes:?} {order:?}: {inside:?} -> {:?}",
                        again.angles
                    );
                }
            }
        }
    }
}

#[test]
fn intrinsic_is_extrinsic_with_the_axes_and_angles_reversed() {
    let mut random = Random(0x5EED_0005);
    for axes in axis_sets(&mut random) {
        let angles = [random.angle(), random.angle(), random.angle()];
        let reversed_axes = [axes[2], axes[1], axes[0]];
        let reversed_angles = [angles[2], angles[1], angles[0]];
        let a = Rotation::from_davenport(axes, EulerKind::Intrinsic, angles).unwrap();
        let b =
            Rotation::from_davenport(reversed_axes, EulerKind::Extrinsic, reversed_angles).unwrap();
        assert!(a.angle_to(&b) < 1e-15);
        // And the product of the three axis-angle rotations.
        let f = |i: usize| Rotation::from_axis_angle(axes[i], angles[i]).unwrap();
        assert!(a.angle_to(&f(0).compose(&f(1)).compose(&f(2))) < 2e-15);
        let e = Rotation::from_davenport(axes, EulerKind::Extrinsic, angles).unwrap();
        assert!(e.angle_to(&f(2).compose(&f(1)).compose(&f(0))) < 2e-15);
    }
}

#[test]
fn gimbal_lock_sets_the_third_angle_to_zero_with_the_tight_threshold() {
    let mut random = Random(0x5EED_0006);
    for axes in axis_sets(&mut random) {
        for order in ORDERS {
            let lambda = lambda_of(axes, order);
            let ends = if lambda >= 0.0 {
                [-lambda, PI - lambda]
            } else {
                [-(PI - lambda.abs()), lambda.abs()]
            };
            for end in ends {
                let angles = [random.angle(), end, random.angle()];
                let r = Rotation::from_davenport(axes, order, angles).unwrap();
                let d = r.to_davenport(axes, order).unwrap();
                assert!(d.gimbal_lock, "{axes:?} {order:?} at {end}: {d:?}");
                assert!(d.lock_distance <= GIMBAL_LOCK_TOLERANCE);
                assert_eq!(d.angles[2], 0.0);
                let back = Rotation::from_davenport(axes, order, d.angles).unwrap();
                assert!(back.angle_to(&r) < 2e-15, "{axes:?} {order:?}");
                // 1e-10 from lock is not lock, and its distance is measured.
                let inside = if end == ends[0] { 1e-10 } else { -1e-10 };
                let near =
                    Rotation::from_davenport(axes, order, [angles[0], end + inside, angles[2]])
                        .unwrap()
                        .to_davenport(axes, order)
                        .unwrap();
                assert!(!near.gimbal_lock);
                assert!((near.lock_distance - 1e-10).abs() < 1e-15, "{near:?}");
            }
        }
    }
}

// ---------------------------------------------------------------------------
// scipy 1.17.1's values (run of bench/.venv/bin/python:
// Rotation.from_davenport(axes, order, angles).as_quat() and
// Rotation.from_rotvec(v).as_davenport(axes, order)).

const SCIPY_AXES: [([[f64; 3]; 3], EulerKind); 6] = [
    ([Z, Y, [1.0, 0.0, 1.0]], EulerKind::Extrinsic),
    ([Z, Y, [1.0, 0.0, 1.0]], EulerKind::Intrinsic),
    ([[2.0, 0.0, 0.0], Y, [1.0, 0.0, 1.0]], EulerKind::Extrinsic),
    (
        [[1.0, 2.0, 2.0], [2.0, 1.0, -2.0], [-2.0, 2.0, -1.0]],
        EulerKind::Intrinsic,
    ),
    ([X, Y, [1.0, 0.0, -1.0]], EulerKind::Extrinsic),
    ([X, Y, [1.0, 0.0, -1.0]], EulerKind::Intrinsic),
];

#[test]
fn from_davenport_matches_scipy() {
    let angles = [
        [0.3, -0.2, 1.1],
        [0.3, -0.2, 1.1],
        [FRAC_PI_2, PI / 4.0, PI / 6.0],
        [-2.5, 0.7, 3.0],
        [0.4, 0.5, 0.6],
        [0.4, 0.5, 0.6],
    ];
    // x, y, z, w
    let scipy = [
        [
            0.38738474801938116,
            -0.14462446596200568,
            0.45389934706256707,
            0.7892985516161426,
        ],
        [
            0.33985488688713306,
            -0.03471294515977475,
            0.5268666973584549,
            0.7782706152180376,
        ],
        [
            0.7010573846499778,
            0.43045933457687935,
            -0.09229595564125723,
            0.560985526796931,
        ],
        [
            0.43121160033155703,
            0.5104477038660378,
            -0.658862804457761,
            0.3455423306332256,
        ],
        [
            0.43299610024424673,
            0.2016894013234769,
            -0.19472048520638255,
            0.8566911317435489,
        ],
        [
            0.33165994934334364,
            0.28213782377288826,
            -0.20214404223320534,
            0.8772329864909832,
        ],
    ];
    for (i, (axes, order)) in SCIPY_AXES.iter().enumerate() {
        let q = Rotation::from_davenport(*axes, *order, angles[i])
            .unwrap()
            .to_quaternion_array(QuaternionOrder::Xyzw);
        for j in 0..4 {
            assert!((q[j] - scipy[i][j]).abs() < 1e-15, "{i}: {q:?}");
        }
    }
}

#[test]
fn to_davenport_matches_scipy() {
    let vectors = [
        [0.1, 0.2, 0.3],
        [1.0, -2.0, 0.5],
        [-0.3, 0.2, -2.9],
        [2.0, 1.0, -1.5],
    ];
    let scipy: [[[f64; 3]; 4]; 6] = [
        [
            [
                0.20348342614031648,
                0.20869046184894702,
                0.12509295160682307,
            ],
            [1.0306189976129345, -1.6528457761610262, 1.6614914267869838],
            [-3.082567114485655, 0.20951014918755306, 0.20690861187525877],
            [-2.426012811998943, -1.5089757965035182, 1.2696151569677139],
        ],
        [
            [
                0.20218382644902808,
                0.18862867114727044,
                0.15455735920029787,
            ],
            [-2.218411067604462, 0.6196722450527663, 3.129598243671065],
            [-2.70861073888456, -0.1719307776810367, -0.27536718586687114],
            [
                -2.4048397903302554,
                1.8828684029616998,
                -0.15608524413672087,
            ],
        ],
        [
            [
                -0.13069962510881325,
                0.2220529680488592,
                0.36644582230254963,
            ],
            [-2.5127886327027205, 0.4463083922282052, -2.6219422424955066],
            [0.03828473908577723, 1.360155822816869, -2.864341787316844],
            [2.502823048710289, 1.3865751662873858, 0.3497232575600653],
        ],
        [
            [
                0.3661037936498043,
                -0.07122230912406158,
                -0.020534186871294546,
            ],
            [-0.4968391427402331, 0.3547196157207593, -2.157619136191443],
            [-2.2791655166055698, -0.4528761509246664, 1.7279666401779048],
            [2.9533090648420304, 0.4283056419408173, -2.8518176490055316],
        ],
        [
            [0.49244397602290285, 0.12433457273526505, -0.516006470971091],
            [1.672954953647288, -1.7443107492679055, 0.9531981931304983],
            [-0.4439700153013866, -1.7249125240278658, 2.741764558291543],
            [
                -1.2114897423236068,
                0.10092325538358915,
                -2.6782894466599827,
            ],
        ],
        [
            [
                0.3105646727721083,
                0.24666315500377745,
                -0.33618842825413553,
            ],
            [3.016196946068121, 0.6760991554843974, -2.212538633682431],
            [-0.14930542890232856, 1.7615074541520457, 2.7727946229245175],
            [1.0029497821049946, 0.2069033749286352, 1.9858499577080084],
        ],
    ];
    for (i, (axes, order)) in SCIPY_AXES.iter().enumerate() {
        for (j, v) in vectors.iter().enumerate() {
            let d = Rotation::from_rotation_vector(*v)
                .unwrap()
                .to_davenport(*axes, *order)
                .unwrap();
            for k in 0..3 {
                assert!(
                    (d.angles[k] - scipy[i][j][k]).abs() < 1e-14,
                    "{i} {j}: {:?} vs {:?}",
                    d.angles,
                    scipy[i][j]
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Errors.

fn both_errors(axes: [[f64; 3]; 3]) -> (Error, Error) {
    let from = Rotation::from_davenport(axes, EulerKind::Intrinsic, [0.1, 0.2, 0.3]).unwrap_err();
    let to = Rotation::identity()
        .to_davenport(axes, EulerKind::Extrinsic)
        .unwrap_err();
    (from, to)
}

#[test]
fn a_zero_axis_is_a_range_error_naming_it() {
    for i in 0..3 {
        let mut axes = [Z, Y, X];
        axes[i] = [0.0, -0.0, 0.0];
        let (from, to) = both_errors(axes);
        assert_eq!(from, to);
        assert_eq!(from.class(), ErrorClass::Range);
        assert_eq!(from.code(), "zero-length");
        assert!(
            from.to_string()
                .starts_with(&format!("axes[{i}] has zero length")),
            "{from}"
        );
    }
}

#[test]
fn non_finite_axes_and_angles_are_refused() {
    let (from, _) = both_errors([Z, [0.0, f64::NAN, 0.0], X]);
    assert_eq!(from.code(), "non-finite");
    assert!(from.to_string().starts_with("axes[1][1] is NaN"), "{from}");
    let e = Rotation::from_davenport([Z, Y, X], EulerKind::Extrinsic, [0.0, f64::INFINITY, 0.0])
        .unwrap_err();
    assert_eq!(e.class(), ErrorClass::Range);
    assert!(e.to_string().starts_with("angles[1] is Infinity"), "{e}");
}

#[test]
fn consecutive_axes_must_be_perpendicular_either_way() {
    // 90° − δ and 90° + δ between the first and second axes, and between the
    // second and third: refused beyond the tolerance, accepted within it.
    for (first, second) in [(0usize, 1usize), (1, 2)] {
        for delta in [1e-3_f64, -1e-3, 2e-7, -2e-7, 0.5, -1.2] {
            let mut axes = [X, Y, Z];
            // Tilt axes[second] towards (δ > 0) or away from axes[first].
            let (a, b) = (axes[first], axes[second]);
            axes[second] = [0, 1, 2].map(|i| delta.cos() * b[i] + delta.sin() * a[i]);
            let (from, to) = both_errors(axes);
            assert_eq!(from, to);
            assert_eq!(from.class(), ErrorClass::Range);
            assert_eq!(from.code(), "not-orthogonal");
            let message = from.to_string();
            assert!(
                message.starts_with(&format!(
                    "axes[{first}] and axes[{second}] are not perpendicular: the angle between them is 90° {} ",
                    if delta > 0.0 { "−" } else { "+" }
                )),
                "{message}"
            );
            assert!(message.contains("tolerance 1e-7 rad"), "{message}");
            match from {
                Error::AxesNotPerpendicular {
                    deviation,
                    tolerance,
                    ..
                } => {
                    assert!((deviation - delta).abs() < 1e-12, "{deviation} vs {delta}");
                    assert_eq!(tolerance, DAVENPORT_TOLERANCE);
                }
                other => panic!("{other:?}"),
            }
        }
        for delta in [5e-8_f64, -5e-8, 1e-12] {
            let mut axes = [X, Y, Z];
            let (a, b) = (axes[first], axes[second]);
            axes[second] = [0, 1, 2].map(|i| delta.cos() * b[i] + delta.sin() * a[i]);
            let r = Rotation::from_rotation_vector([0.3, 0.2, -0.1]).unwrap();
            let d = r.to_davenport(axes, EulerKind::Intrinsic).unwrap();
            // Exact for the axes made perpendicular: within the deviation.
            let back = Rotation::from_davenport(axes, EulerKind::Intrinsic, d.angles).unwrap();
            assert!(back.angle_to(&r) < 2.0 * delta.abs() + 1e-15);
        }
    }
    // The first and third may make any angle, parallel and opposite included.
    for third in [X, [-1.0, 0.0, 0.0], [1.0, 0.0, 1e-300], [3.0, 0.0, -4.0]] {
        Rotation::identity()
            .to_davenport([X, Y, third], EulerKind::Intrinsic)
            .unwrap();
    }
}

#[test]
fn order_names_are_intrinsic_and_extrinsic() {
    assert_eq!(
        EulerKind::parse_order("intrinsic").unwrap(),
        EulerKind::Intrinsic
    );
    assert_eq!(
        EulerKind::parse_order("extrinsic").unwrap(),
        EulerKind::Extrinsic
    );
    for bad in ["e", "i", "Intrinsic", "", "extrinsic "] {
        let e = EulerKind::parse_order(bad).unwrap_err();
        assert_eq!(e.class(), ErrorClass::Type);
        assert_eq!(e.code(), "unknown-option-value");
        assert!(
            e.to_string()
                .starts_with(&format!("order \"{bad}\" is not known; use \"intrinsic\"")),
            "{e}"
        );
    }
}

#[test]
fn opposite_first_and_third_axes_give_the_middle_angle_in_minus_pi_to_zero() {
    // The unit third axis is the first negated only up to rounding here, so
    // the sine of λ comes out −0: λ must still be π, and the middle angle in
    // scipy's [−π, 0] (it came out as π + 1.25e-10 before the fix).
    let axes = [[68.0, 34.0, 0.0], [-4.0, 8.0, -2.0], [-204.0, -102.0, 0.0]];
    let q = Rotation::from_quaternion(rotations::Quaternion {
        w: -4.822150334070279e-11,
        x: -0.4117123090814636,
        y: 0.8234246182521171,
        z: 0.39046750518726225,
    })
    .unwrap();
    for order in ORDERS {
        let d = q.to_davenport(axes, order).unwrap();
        assert!(
            (-PI..=0.0).contains(&d.angles[1]),
            "{order:?}: middle {}",
            d.angles[1]
        );
        assert!((d.angles[1] + PI - 1.2516e-10).abs() < 1e-13, "{d:?}");
        let back = Rotation::from_davenport(axes, order, d.angles).unwrap();
        assert!(back.angle_to(&q) < 1e-15);
    }
    // scipy: as_davenport([x, y, −x], order, from_davenport(…, [0.3, −3, 0.2]))
    // gives [0.3, −3, 0.2] back.
    let (x, y) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    for order in ORDERS {
        let axes = [x, y, [-1.0, 0.0, 0.0]];
        let r = Rotation::from_davenport(axes, order, [0.3, -3.0, 0.2]).unwrap();
        let d = r.to_davenport(axes, order).unwrap();
        for (got, want) in d.angles.iter().zip([0.3, -3.0, 0.2]) {
            assert!((got - want).abs() < 1e-14, "{order:?}: {:?}", d.angles);
        }
    }
}
