//! Every `Rotation` constructor, with an oracle for when it must succeed and
//! what it must return; then every conversion (with round trips) and every
//! operation on the result.

use rotations::matrix::{check_matrix, nearest_rotation_matrix};
use rotations::{
    Error, EulerSequence, MatrixLayout, MatrixOptions, Quaternion, QuaternionOrder, Rotation,
    DEFAULT_MATRIX_TOLERANCE,
};
use std::f64::consts::PI;

use crate::check::*;
use crate::Input;

fn matrix(v: &[f64; 9]) -> M3 {
    [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]
}

/// What a constructor must give, by an independent computation: `Some(q)`
/// for a rotation `q` (to `tolerance` rad), `None` when it must fail, or
/// no opinion (`Unknown`) when the input is on a boundary rounding decides.
enum Expect {
    Rotation(Q, f64),
    Fail,
    Unknown,
}

fn expect_quaternion(q: Q) -> Expect {
    match unit(q) {
        Some(u) => Expect::Rotation(u, 1e-15),
        None => Expect::Fail,
    }
}

fn expect_axis_angle(axis: [f64; 3], angle: f64) -> Expect {
    if !angle.is_finite() {
        return Expect::Fail;
    }
    match unit(axis) {
        Some(n) => {
            let (s, c) = (0.5 * angle).sin_cos();
            Expect::Rotation([c, n[0] * s, n[1] * s, n[2] * s], 1e-15)
        }
        None => Expect::Fail,
    }
}

fn expect_rotation_vector(v: [f64; 3]) -> Expect {
    if !all_finite(&v) {
        return Expect::Fail;
    }
    let theta = norm(&v);
    if !theta.is_finite() {
        return Expect::Fail; // |v| overflows: a typed Overflow error
    }
    match unit(v) {
        None => Expect::Rotation([1.0, 0.0, 0.0, 0.0], 0.0),
        Some(n) => {
            let (s, c) = (0.5 * theta).sin_cos();
            // θ = |v| is itself rounded: the rotation cannot be better
            // than a few ulp of θ (for |v| = 1e6, ~5e-10 rad).
            Expect::Rotation(
                [c, n[0] * s, n[1] * s, n[2] * s],
                1e-15 + 4.0 * theta * f64::EPSILON,
            )
        }
    }
}

/// `from_modified_rodrigues`: the rotation by 4·atan(|p|) about p̂ (any
/// finite p; |p| beyond `f64::MAX` is a rotation by less than 1e-307).
fn expect_modified_rodrigues(p: [f64; 3]) -> Expect {
    if !all_finite(&p) {
        return Expect::Fail;
    }
    match unit(p) {
        None => Expect::Rotation([1.0, 0.0, 0.0, 0.0], 0.0),
        Some(n) => {
            let half = 2.0 * norm(&p).atan(); // θ/2; atan(∞) = π/2
            let (s, c) = half.sin_cos();
            Expect::Rotation([c, n[0] * s, n[1] * s, n[2] * s], 4e-15)
        }
    }
}

/// `from_rodrigues`: the rotation by 2·atan(|g|) about ĝ (any finite g).
fn expect_rodrigues(g: [f64; 3]) -> Expect {
    if !all_finite(&g) {
        return Expect::Fail;
    }
    match unit(g) {
        None => Expect::Rotation([1.0, 0.0, 0.0, 0.0], 0.0),
        Some(n) => {
            let (s, c) = norm(&g).atan().sin_cos();
            Expect::Rotation([c, n[0] * s, n[1] * s, n[2] * s], 2e-15)
        }
    }
}

fn expect_euler(sequence: EulerSequence, angles: [f64; 3]) -> Expect {
    if !all_finite(&angles) {
        return Expect::Fail;
    }
    Expect::Rotation(euler_reference(sequence, angles), 1e-15)
}

/// Strict checks of `from_matrix` (`orthonormalize` off): success exactly
/// when the matrix is finite, det > 0 and within the tolerance.
fn matrix_expectation(m: &M3, options: MatrixOptions) -> Expect {
    let values = flat(m);
    if !all_finite(&values) {
        return Expect::Fail;
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return Expect::Fail;
    }
    let d = det(&scaled(m));
    if d < -1e-9 || max_abs(&values) == 0.0 {
        return Expect::Fail;
    }
    if d < 1e-9 {
        return Expect::Unknown; // rounding decides the sign
    }
    if options.orthonormalize {
        return Expect::Unknown; // checked by optimality below
    }
    let orth = orthogonality_error(m);
    if orth > options.tolerance * (1.0 + 1e-9) + 1e-300 && orth.is_finite() {
        Expect::Fail
    } else if orth < options.tolerance * (1.0 - 1e-9) {
        Expect::Unknown // must succeed; the result is checked below
    } else {
        Expect::Unknown
    }
}

/// The result of `from_matrix*` on an accepted matrix is the nearest rotation:
/// it maximises tr(Rᵀ M) (scale-free, so M is scaled first).
fn check_nearest(r: &Rotation, m: &M3, what: &str) {
    let target = scaled(m);
    let found = matrix_of(wxyz(r));
    let score = trace_product(&found, &target);
    let mut candidates = vec![[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]];
    if let Some(g) = gram_schmidt(&target) {
        candidates.push(g);
    }
    for c in &candidates {
        let other = trace_product(c, &target);
        assert!(
            score >= other - 1e-12 * (1.0 + other.abs()),
            "{what}: not the nearest rotation: tr(RᵀM) = {score:e} < {other:e} for {c:?}; M = {m:?}"
        );
    }
}

pub fn run(data: &[u8]) {
    let mut input = Input::new(data);
    let op = input.byte();
    let v: [f64; 9] = input.numbers();
    let sequence = EulerSequence::ALL[input.byte() as usize % 24];
    let layout = if input.bool() {
        MatrixLayout::ColumnMajor
    } else {
        MatrixLayout::RowMajor
    };
    let options = MatrixOptions {
        orthonormalize: input.bool(),
        tolerance: match input.byte() % 4 {
            0 => DEFAULT_MATRIX_TOLERANCE,
            1 => input.number(),
            2 => 0.0,
            _ => 1e-12,
        },
    };
    let q4 = [v[0], v[1], v[2], v[3]];
    let m = matrix(&v);

    let (what, result, expect): (&str, Result<Rotation, Error>, Expect) = match op % 15 {
        0 => (
            "from_quaternion",
            Rotation::from_quaternion(Quaternion {
                w: v[0],
                x: v[1],
                y: v[2],
                z: v[3],
            }),
            expect_quaternion(q4),
        ),
        1 => (
            "from_quaternion_array(xyzw)",
            Rotation::from_quaternion_array(q4, QuaternionOrder::Xyzw),
            expect_quaternion([v[3], v[0], v[1], v[2]]),
        ),
        2 => (
            "from_quaternion_array(wxyz)",
            Rotation::from_quaternion_array(q4, QuaternionOrder::Wxyz),
            expect_quaternion(q4),
        ),
        3 => (
            "from_matrix",
            Rotation::from_matrix(&m),
            matrix_expectation(&m, MatrixOptions::default()),
        ),
        4 => (
            "from_matrix_with",
            Rotation::from_matrix_with(&m, options),
            matrix_expectation(&m, options),
        ),
        5 => (
            "from_matrix_array",
            Rotation::from_matrix_array(&v, layout, options),
            matrix_expectation(&layout.read(&v), options),
        ),
        6 => (
            "from_axis_angle",
            Rotation::from_axis_angle([v[0], v[1], v[2]], v[3]),
            expect_axis_angle([v[0], v[1], v[2]], v[3]),
        ),
        7 => (
            "from_rotation_vector",
            Rotation::from_rotation_vector([v[0], v[1], v[2]]),
            expect_rotation_vector([v[0], v[1], v[2]]),
        ),
        8 => (
            "from_euler",
            Rotation::from_euler(sequence, [v[0], v[1], v[2]]),
            expect_euler(sequence, [v[0], v[1], v[2]]),
        ),
        9 => {
            let (from, to) = ([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
            let result = Rotation::between(from, to);
            let expect = match (unit(from), unit(to)) {
                (Some(_), Some(_)) => Expect::Unknown, // checked below
                _ => Expect::Fail,
            };
            if let Ok(r) = &result {
                let (f, t) = (unit(from).unwrap(), unit(to).unwrap());
                let mapped = r.apply(f).expect("apply of a unit vector");
                let miss = norm(&[mapped[0] - t[0], mapped[1] - t[1], mapped[2] - t[2]]);
                assert!(
                    miss <= 2e-15,
                    "between: R·from̂ misses tô by {miss:e}; from {from:?}, to {to:?}"
                );
                // The shortest arc: the rotation angle is the angle between the vectors.
                let c = [
                    f[1] * t[2] - f[2] * t[1],
                    f[2] * t[0] - f[0] * t[2],
                    f[0] * t[1] - f[1] * t[0],
                ];
                let angle = norm(&c).atan2(dot(f, t));
                let got = r.to_axis_angle().angle;
                assert!(
                    (got - angle).abs() <= 1e-14,
                    "between: angle {got} vs {angle}; from {from:?}, to {to:?}"
                );
            }
            ("between", result, expect)
        }
        10 => {
            let seed = v[0].to_bits();
            let r = Rotation::random(seed);
            assert_eq!(
                wxyz(&r),
                wxyz(&Rotation::random(seed)),
                "random({seed}) is not deterministic"
            );
            ("random", Ok(r), Expect::Unknown)
        }
        12 => (
            "from_modified_rodrigues",
            Rotation::from_modified_rodrigues([v[0], v[1], v[2]]),
            expect_modified_rodrigues([v[0], v[1], v[2]]),
        ),
        13 => (
            "from_rodrigues",
            Rotation::from_rodrigues([v[0], v[1], v[2]]),
            expect_rodrigues([v[0], v[1], v[2]]),
        ),
        11 => {
            let q = glam::DQuat::from_xyzw(v[1], v[2], v[3], v[0]);
            ("from_dquat", Rotation::from_dquat(q), expect_quaternion(q4))
        }
        // 4×4 transforms: checked against their own oracle there.
        _ => (
            "from_matrix4",
            crate::matrix4::from_matrix4(&v, &mut input, layout, options),
            Expect::Unknown,
        ),
    };

    match (&result, &expect) {
        (Ok(r), Expect::Rotation(truth, tolerance)) => {
            let error = geodesic(wxyz(r), *truth);
            assert!(
                error <= *tolerance,
                "{what}: {error:e} rad from the reference {truth:?}; input {v:?}"
            );
        }
        (Ok(r), Expect::Fail) => panic!("{what}: accepted {v:?} (should fail), gave {:?}", wxyz(r)),
        (Err(e), Expect::Rotation(..)) => panic!("{what}: refused valid input {v:?}: {e}"),
        _ => {}
    }
    if let Err(e) = &result {
        check_error(e);
        assert_eq!(e.index(), None, "{what}: a scalar error has no batch index");
    }
    // The matrix constructors: a strictly accepted matrix must be accepted,
    // and the answer is the nearest rotation.
    if (3..=5).contains(&(op % 15)) {
        let (m, options) = match op % 15 {
            3 => (m, MatrixOptions::default()),
            4 => (m, options),
            _ => (layout.read(&v), options),
        };
        let finite = all_finite(&flat(&m));
        let tolerance_ok = options.tolerance.is_finite() && options.tolerance >= 0.0;
        let clearly_positive = finite && det(&scaled(&m)) > 1e-9;
        if clearly_positive && tolerance_ok {
            let strict_ok = orthogonality_error(&m) < options.tolerance * (1.0 - 1e-9);
            if options.orthonormalize || strict_ok {
                let r = result
                    .as_ref()
                    .unwrap_or_else(|e| panic!("{what}: refused {m:?} ({options:?}): {e}"));
                check_nearest(r, &m, what);
            }
        }
        if finite {
            let c = check_matrix(&m).expect("check_matrix of a finite matrix");
            let own = orthogonality_error(&m);
            if own.is_finite() && c.orthogonality_error.is_finite() {
                assert!(
                    (c.orthogonality_error - own).abs() <= 1e-12 * (1.0 + own),
                    "check_matrix: orthogonality {} vs {own}",
                    c.orthogonality_error
                );
            }
            match nearest_rotation_matrix(&m) {
                Ok(n) => {
                    assert!(
                        orthogonality_error(&n) <= 1e-14 && (det(&n) - 1.0).abs() <= 1e-14,
                        "nearest_rotation_matrix: {n:?} of {m:?}"
                    );
                }
                Err(e) => {
                    check_error(&e);
                    assert!(
                        !clearly_positive,
                        "nearest_rotation_matrix refused {m:?} (det > 0): {e}"
                    );
                }
            }
        } else {
            assert!(
                check_matrix(&m).is_err(),
                "check_matrix accepted a non-finite matrix"
            );
        }
    }

    let Ok(r) = result else { return };
    check_outputs(&r, what);
    crate::matrix4::check_to_matrix4(&r, what);
    crate::davenport::coordinate_agreement(&r);
    operations(&r, &mut input);
}

/// Operations on a valid rotation with a second one and fuzzed numbers.
fn operations(r: &Rotation, input: &mut Input) {
    let other: [f64; 4] = input.numbers();
    let r2 = Rotation::from_quaternion_array(other, QuaternionOrder::Wxyz)
        .unwrap_or_else(|_| Rotation::random(other[0].to_bits()));
    let t = input.number();
    let vector: [f64; 3] = input.numbers();
    let q1 = wxyz(r);
    let q2 = wxyz(&r2);
    let ctx = format!("r = {q1:?}, r2 = {q2:?}, t = {t:e}, v = {vector:?}");
    let angle = r.angle_to(&r2);
    let own = geodesic(q1, q2);

    // angle_to: in [0, π], symmetric, equal to the reference.
    assert!((0.0..=PI).contains(&angle), "angle_to {angle} ({ctx})");
    assert!(
        (angle - r2.angle_to(r)).abs() <= 1e-15,
        "angle_to is not symmetric"
    );
    assert!(
        (angle - own).abs() <= 2e-15,
        "angle_to {angle} vs reference {own}; {q1:?} {q2:?}"
    );

    // compose, inverse, difference.
    let c = r.compose(&r2);
    check_unit(&c, &format!("compose ({ctx})"));
    assert!(
        geodesic(wxyz(&c), qmul(q1, q2)) <= 1e-15,
        "compose vs the Hamilton product"
    );
    assert_eq!(wxyz(&(*r * r2)), wxyz(&c), "a * b is a.compose(b)");
    let product = matmul(&r.to_matrix(), &r2.to_matrix());
    let composed = c.to_matrix();
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (product[i][j] - composed[i][j]).abs() <= 2e-15,
                "compose vs the matrix product"
            );
        }
    }
    let inverse = r.inverse();
    check_unit(&inverse, &format!("inverse ({ctx})"));
    assert!(
        geodesic(wxyz(&r.compose(&inverse)), [1.0, 0.0, 0.0, 0.0]) <= 2e-15,
        "r · r⁻¹ is not the identity"
    );
    let d = r.difference(&r2);
    check_unit(&d, &format!("difference ({ctx})"));
    assert!(
        geodesic(wxyz(&d), qmul(conj(q1), q2)) <= 1e-15,
        "difference vs r⁻¹ · r2"
    );
    assert!(
        (d.to_axis_angle().angle - angle).abs() <= 1e-14,
        "angle of the difference vs angle_to"
    );

    // equals with a fuzzed tolerance.
    match r.equals(&r2, t) {
        Ok(equal) => {
            assert!(t.is_finite() && t >= 0.0, "equals accepted tolerance {t}");
            assert_eq!(equal, angle <= t, "equals({t}) with angle {angle}");
        }
        Err(e) => {
            check_error(&e);
            assert!(
                !(t.is_finite() && t >= 0.0),
                "equals refused tolerance {t}: {e}"
            );
        }
    }
    assert!(
        r.equals(r, 0.0).unwrap(),
        "a rotation equals itself at tolerance 0"
    );

    // apply: finite and the norm kept, equal to the matrix product.
    match r.apply(vector) {
        Ok(out) => {
            assert!(all_finite(&out), "apply gave {out:?}");
            let k = exponent_scale(&vector);
            let s = vector.map(|x| ldexp(x, k));
            let reference = matvec(&matrix_of(q1), s);
            let got = out.map(|x| ldexp(x, k));
            let size = norm(&s);
            for i in 0..3 {
                // Subnormal outputs lose bits to underflow: one ulp of 5e-324, scaled.
                let slack = if k > 0 { ldexp(1e-323, k) } else { 0.0 };
                assert!(
                    (got[i] - reference[i]).abs() <= 2e-15 * size + slack,
                    "apply({vector:?}) = {out:?}, reference (scaled) {reference:?}"
                );
            }
        }
        Err(e) => {
            check_error(&e);
            let fits = all_finite(&vector) && norm(&vector) < 1e308;
            assert!(!fits, "apply refused {vector:?}: {e}");
        }
    }

    // slerp: on the shortest arc for t in [0, 1].
    match r.slerp(&r2, t) {
        Ok(s) => {
            check_unit(&s, &format!("slerp ({ctx})"));
            if (0.0..=1.0).contains(&t) {
                let from_start = angle_between(r, &s);
                let to_end = angle_between(&s, &r2);
                assert!(
                    (from_start - t * angle).abs() <= 1e-13,
                    "slerp({t}): {from_start} from the start, expected {}",
                    t * angle
                );
                assert!(
                    (to_end - (1.0 - t) * angle).abs() <= 1e-13,
                    "slerp({t}): {to_end} from the end"
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(!(0.0..=1.0).contains(&t), "slerp refused t = {t}: {e}");
        }
    }
    // slerp_long: the other arc, of length 2π − angle.
    match r.slerp_long(&r2, t) {
        Ok(s) => {
            check_unit(&s, &format!("slerp_long ({ctx})"));
            if (0.0..=1.0).contains(&t) && angle > 1e-6 {
                let travelled = t * (2.0 * PI - angle);
                let expected = travelled.min(2.0 * PI - travelled);
                let from_start = angle_between(r, &s);
                // The long path's direction is u = b − a(a·b) normalised: its
                // rounding grows as ε / angle for nearly equal rotations.
                let allowed = 1e-12 + 8.0 * f64::EPSILON / angle;
                assert!(
                    (from_start - expected).abs() <= allowed,
                    "slerp_long({t}): {from_start} from the start, expected {expected} ({ctx})"
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(
                !((0.0..=1.0).contains(&t) && angle > 1e-6),
                "slerp_long refused t = {t} for angle {angle}: {e}"
            );
        }
    }
    // nlerp: must work on [0, 1], and stays on the arc.
    match r.nlerp(&r2, t) {
        Ok(s) => {
            check_unit(&s, &format!("nlerp ({ctx})"));
            if (0.0..=1.0).contains(&t) {
                assert!(
                    angle_between(r, &s) <= angle + 1e-15,
                    "nlerp({t}) left the arc"
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(!(0.0..=1.0).contains(&t), "nlerp refused t = {t}: {e}");
        }
    }
    // pow: exact at 0, 1 and −1; the angle scales.
    match r.pow(t) {
        Ok(p) => {
            check_unit(&p, &format!("pow ({ctx})"));
            let theta = r.to_axis_angle().angle;
            if t.abs() <= 1e3 {
                let turned = (t * theta).abs() % (2.0 * PI);
                let expected = turned.min(2.0 * PI - turned);
                let got = p.to_axis_angle().angle;
                assert!(
                    (got - expected).abs() <= 1e-12,
                    "pow({t}) angle {got}, expected {expected} (θ = {theta})"
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(!(t.is_finite() && t.abs() <= 1e3), "pow refused {t}: {e}");
        }
    }
    assert!(
        angle_between(&r.pow(0.0).unwrap(), &Rotation::identity()) == 0.0,
        "pow(0)"
    );
    assert!(angle_between(&r.pow(1.0).unwrap(), r) <= 1e-15, "pow(1)");
    assert!(
        angle_between(&r.pow(-1.0).unwrap(), &inverse) <= 1e-15,
        "pow(-1)"
    );

    let _ = EulerSequence::ALL; // (sequence conversions are in check_outputs)

    // Swing-twist about the fuzzed vector, look-at and reduce (issue 13).
    crate::geometry::operations(r, &r2, vector, input);
}
