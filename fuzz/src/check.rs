//! An independent f64 reference for the simple formulas (quaternion products,
//! matrices, norms without overflow) and the checks every rotation gets.

use rotations::{Error, EulerKind, EulerSequence, MatrixLayout, QuaternionOrder, Rotation};
use std::f64::consts::{FRAC_PI_2, PI};

/// A quaternion as `[w, x, y, z]`.
pub type Q = [f64; 4];
pub type M3 = [[f64; 3]; 3];

/// Round trips through another representation must come back this close (rad).
/// The accuracy fixture shows ~1e-15; this leaves room without hiding a real error.
pub const ROUND_TRIP: f64 = 1e-13;

pub fn wxyz(r: &Rotation) -> Q {
    let q = r.to_quaternion();
    [q.w, q.x, q.y, q.z]
}

pub fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `x · 2^k`, exact unless the result is subnormal, for any `k`.
pub fn ldexp(mut x: f64, mut k: i32) -> f64 {
    while k > 500 {
        x *= 2f64.powi(500);
        k -= 500;
    }
    while k < -500 {
        x *= 2f64.powi(-500);
        k += 500;
    }
    x * 2f64.powi(k)
}

/// The `k` that brings the largest |component| of `v` into [1, 2) (0 for zero or non-finite).
pub fn exponent_scale(v: &[f64]) -> i32 {
    let m = max_abs(v);
    if m == 0.0 || !m.is_finite() {
        0
    } else {
        -(m.log2().floor() as i32)
    }
}

fn plain_norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// `|v|` without overflow or underflow (inf only if the true norm exceeds f64::MAX).
pub fn norm(v: &[f64]) -> f64 {
    let k = exponent_scale(v);
    let scaled: Vec<f64> = v.iter().map(|x| ldexp(*x, k)).collect();
    ldexp(plain_norm(&scaled), -k)
}

/// The unit vector along `v`; `None` for zero or non-finite `v`.
pub fn unit<const N: usize>(v: [f64; N]) -> Option<[f64; N]> {
    if !all_finite(&v) {
        return None;
    }
    let k = exponent_scale(&v);
    let s = v.map(|x| ldexp(x, k));
    let n = plain_norm(&s);
    if n == 0.0 {
        None
    } else {
        Some(s.map(|x| x / n))
    }
}

pub fn dot<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    a.iter().zip(&b).map(|(x, y)| x * y).sum()
}

/// The geodesic angle between the rotations of two non-zero quaternions, in [0, π].
pub fn geodesic(a: Q, b: Q) -> f64 {
    let a = unit(a).expect("geodesic: a is a non-zero quaternion");
    let mut b = unit(b).expect("geodesic: b is a non-zero quaternion");
    if dot(a, b) < 0.0 {
        b = b.map(|x| -x);
    }
    let d: Vec<f64> = (0..4).map(|i| a[i] - b[i]).collect();
    let s: Vec<f64> = (0..4).map(|i| a[i] + b[i]).collect();
    4.0 * plain_norm(&d).atan2(plain_norm(&s))
}

pub fn angle_between(a: &Rotation, b: &Rotation) -> f64 {
    geodesic(wxyz(a), wxyz(b))
}

/// Hamilton product.
pub fn qmul(a: Q, b: Q) -> Q {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

pub fn conj(q: Q) -> Q {
    [q[0], -q[1], -q[2], -q[3]]
}

/// The rotation matrix of a (nearly) unit quaternion, `2/|q|²` folding in its norm.
pub fn matrix_of(q: Q) -> M3 {
    let [w, x, y, z] = q;
    let s = 2.0 / dot(q, q);
    [
        [
            1.0 - s * (y * y + z * z),
            s * (x * y - w * z),
            s * (x * z + w * y),
        ],
        [
            s * (x * y + w * z),
            1.0 - s * (x * x + z * z),
            s * (y * z - w * x),
        ],
        [
            s * (x * z - w * y),
            s * (y * z + w * x),
            1.0 - s * (x * x + y * y),
        ],
    ]
}

pub fn matmul(a: &M3, b: &M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

pub fn matvec(m: &M3, v: [f64; 3]) -> [f64; 3] {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

pub fn flat(m: &M3) -> [f64; 9] {
    let mut out = [0.0; 9];
    for (i, row) in m.iter().enumerate() {
        out[3 * i..3 * i + 3].copy_from_slice(row);
    }
    out
}

pub fn det(m: &M3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// `max |M Mᵀ − I|`.
pub fn orthogonality_error(m: &M3) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            let e = dot(m[i], m[j]) - if i == j { 1.0 } else { 0.0 };
            worst = worst.max(e.abs());
        }
    }
    worst
}

/// `m` scaled by a power of two so that its largest |entry| is in [1, 2).
pub fn scaled(m: &M3) -> M3 {
    let k = exponent_scale(&flat(m));
    m.map(|row| row.map(|x| ldexp(x, k)))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A rotation built from the first two rows of `m` (Gram-Schmidt), or `None`.
pub fn gram_schmidt(m: &M3) -> Option<M3> {
    let r0 = unit(m[0])?;
    let d = dot(m[1], r0);
    let r1 = unit([
        m[1][0] - d * r0[0],
        m[1][1] - d * r0[1],
        m[1][2] - d * r0[2],
    ])?;
    Some([r0, r1, cross(r0, r1)])
}

/// `tr(Rᵀ M)`: the nearest rotation to `M` maximises it.
pub fn trace_product(r: &M3, m: &M3) -> f64 {
    (0..3)
        .map(|i| (0..3).map(|j| r[i][j] * m[i][j]).sum::<f64>())
        .sum()
}

pub fn elementary(axis: usize, angle: f64) -> Q {
    let (s, c) = (0.5 * angle).sin_cos();
    let mut q = [c, 0.0, 0.0, 0.0];
    q[1 + axis] = s;
    q
}

/// The reference quaternion of Euler angles (scipy's conventions).
pub fn euler_reference(sequence: EulerSequence, angles: [f64; 3]) -> Q {
    let axes = sequence.axes();
    let q = axes
        .map(|a| a.index())
        .iter()
        .zip(angles)
        .map(|(i, a)| elementary(*i, a))
        .collect::<Vec<_>>();
    match sequence.kind() {
        EulerKind::Intrinsic => qmul(qmul(q[0], q[1]), q[2]),
        EulerKind::Extrinsic => qmul(qmul(q[2], q[1]), q[0]),
    }
}

/// No panic in any of an error's accessors, and a message.
pub fn check_error(e: &Error) {
    let message = e.to_string();
    assert!(!message.is_empty(), "empty message for {e:?}");
    assert!(!e.code().is_empty(), "empty code for {e:?}");
    let _ = e.class();
    let _ = e.index();
}

fn canonical(q: Q) -> bool {
    let first = q.iter().copied().find(|c| *c != 0.0).unwrap_or(0.0);
    first > 0.0 && q.iter().all(|c| !(c.is_sign_negative() && *c == 0.0))
}

/// A rotation's quaternion is finite, unit and canonical.
pub fn check_unit(r: &Rotation, what: &str) {
    let q = wxyz(r);
    assert!(all_finite(&q), "{what}: non-finite quaternion {q:?}");
    let n = plain_norm(&q);
    assert!((n - 1.0).abs() <= 1e-15, "{what}: |q| = {n:e}, q = {q:?}");
    assert!(
        canonical(q),
        "{what}: not canonical (w >= 0, first non-zero positive, no -0): {q:?}"
    );
    let d = r.to_dquat();
    assert_eq!(
        [d.w, d.x, d.y, d.z],
        q,
        "{what}: to_dquat differs from to_quaternion"
    );
    let xyzw = r.to_quaternion_array(QuaternionOrder::Xyzw);
    assert_eq!(xyzw, [q[1], q[2], q[3], q[0]], "{what}: xyzw array");
    let w_first = r.to_quaternion_array(QuaternionOrder::Wxyz);
    assert_eq!(w_first, q, "{what}: wxyz array");
}

/// Every output of a valid rotation: finite, in range, and the round trip
/// back to a rotation within [`ROUND_TRIP`] rad.
pub fn check_outputs(r: &Rotation, what: &str) {
    check_unit(r, what);
    let q = wxyz(r);

    // Quaternion.
    let back = Rotation::from_quaternion(r.to_quaternion())
        .unwrap_or_else(|e| panic!("{what}: from_quaternion(to_quaternion) failed: {e}"));
    assert!(
        angle_between(r, &back) <= 1e-15,
        "{what}: quaternion round trip"
    );

    // Matrix.
    let m = r.to_matrix();
    assert!(
        all_finite(&flat(&m)) && max_abs(&flat(&m)) <= 1.0 + 1e-15,
        "{what}: matrix {m:?}"
    );
    let reference = matrix_of(q);
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (m[i][j] - reference[i][j]).abs() <= 1e-15,
                "{what}: matrix entry ({i},{j}) {m:?} vs {reference:?}"
            );
        }
    }
    let orth = orthogonality_error(&m);
    assert!(
        orth <= 1e-14 && (det(&m) - 1.0).abs() <= 1e-14,
        "{what}: matrix off SO(3): {orth:e}, det {}",
        det(&m)
    );
    let back = Rotation::from_matrix(&m)
        .unwrap_or_else(|e| panic!("{what}: from_matrix(to_matrix) failed: {e}; m = {m:?}"));
    let error = angle_between(r, &back);
    assert!(
        error <= ROUND_TRIP,
        "{what}: matrix round trip off by {error:e} rad; q = {q:?}"
    );
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let array = r.to_matrix_array(layout);
        let back = Rotation::from_matrix_array(&array, layout, Default::default())
            .unwrap_or_else(|e| panic!("{what}: from_matrix_array({layout:?}) failed: {e}"));
        assert!(
            angle_between(r, &back) <= ROUND_TRIP,
            "{what}: {layout:?} round trip"
        );
        assert_eq!(
            layout.read(&array),
            m,
            "{what}: {layout:?} layout read/write"
        );
    }

    // Axis-angle.
    let a = r.to_axis_angle();
    assert!(
        all_finite(&a.axis) && a.angle.is_finite(),
        "{what}: axis-angle {a:?}"
    );
    assert!(
        (0.0..=PI).contains(&a.angle),
        "{what}: angle {} outside [0, π]",
        a.angle
    );
    assert!(
        (plain_norm(&a.axis) - 1.0).abs() <= 1e-15,
        "{what}: axis not unit (|axis| − 1 = {:e}): {a:?}, q = {q:?}",
        plain_norm(&a.axis) - 1.0
    );
    if a.angle == 0.0 {
        assert_eq!(a.axis, [1.0, 0.0, 0.0], "{what}: the axis at angle 0");
    }
    if a.angle == PI {
        // At exactly π (or an angle that rounds to π) the axis is canonical.
        let first = a.axis.iter().copied().find(|c| *c != 0.0).unwrap();
        assert!(
            first > 0.0,
            "{what}: the axis at exactly π is not canonical: {a:?}, q = {q:?}"
        );
    }
    let back = Rotation::from_axis_angle(a.axis, a.angle)
        .unwrap_or_else(|e| panic!("{what}: from_axis_angle(to_axis_angle) failed: {e}"));
    let error = angle_between(r, &back);
    assert!(
        error <= ROUND_TRIP,
        "{what}: axis-angle round trip off by {error:e}; {a:?}"
    );

    // Rotation vector.
    let v = r.to_rotation_vector();
    assert!(
        all_finite(&v) && plain_norm(&v) <= PI * (1.0 + 1e-15),
        "{what}: rotation vector {v:?}"
    );
    let back = Rotation::from_rotation_vector(v)
        .unwrap_or_else(|e| panic!("{what}: from_rotation_vector(to_rotation_vector) failed: {e}"));
    let error = angle_between(r, &back);
    assert!(
        error <= ROUND_TRIP,
        "{what}: rotation-vector round trip off by {error:e}; {v:?}"
    );

    // Modified Rodrigues parameters: the |p| <= 1 set.
    let p = r.to_modified_rodrigues();
    assert!(
        all_finite(&p) && plain_norm(&p) <= 1.0 + 4.0 * f64::EPSILON,
        "{what}: modified Rodrigues parameters {p:?}"
    );
    let back = Rotation::from_modified_rodrigues(p).unwrap_or_else(|e| {
        panic!("{what}: from_modified_rodrigues(to_modified_rodrigues) failed: {e}")
    });
    let error = angle_between(r, &back);
    assert!(
        error <= ROUND_TRIP,
        "{what}: modified Rodrigues round trip off by {error:e}; {p:?}"
    );

    // Rodrigues (Gibbs) vector: none only where v/w overflows (w = 0 included).
    let overflows = q[0] == 0.0 || plain_norm(&[q[1], q[2], q[3]]) / q[0] > 1e308;
    match r.to_rodrigues() {
        Ok(g) => {
            assert!(all_finite(&g), "{what}: Rodrigues vector {g:?}");
            let back = Rotation::from_rodrigues(g)
                .unwrap_or_else(|e| panic!("{what}: from_rodrigues(to_rodrigues) failed: {e}"));
            let error = angle_between(r, &back);
            assert!(
                error <= ROUND_TRIP,
                "{what}: Rodrigues round trip off by {error:e}; {g:?}"
            );
        }
        Err(e) => {
            check_error(&e);
            assert_eq!(e.code(), "half-turn", "{what}: {e}");
            assert!(overflows, "{what}: to_rodrigues refused q = {q:?}: {e}");
        }
    }

    // Euler angles, all 24 sequences.
    for sequence in EulerSequence::ALL {
        let e = r.to_euler(sequence);
        let [first, middle, third] = e.angles;
        assert_eq!(e.sequence, sequence);
        assert!(
            all_finite(&e.angles),
            "{what}: {sequence} angles {:?}",
            e.angles
        );
        assert!(
            (-PI..=PI).contains(&first) && (-PI..=PI).contains(&third),
            "{what}: {sequence} outer angles {:?}",
            e.angles
        );
        let (range, distance) = if sequence.is_proper() {
            ((0.0..=PI), middle.min(PI - middle))
        } else {
            ((-FRAC_PI_2..=FRAC_PI_2), FRAC_PI_2 - middle.abs())
        };
        assert!(
            range.contains(&middle),
            "{what}: {sequence} middle angle {middle}"
        );
        assert!(
            (0.0..=FRAC_PI_2).contains(&e.lock_distance),
            "{what}: {sequence} lock distance {}",
            e.lock_distance
        );
        assert!(
            (e.lock_distance - distance).abs() <= 1e-14,
            "{what}: {sequence} lock distance {} vs middle angle {middle}",
            e.lock_distance
        );
        assert_eq!(
            e.gimbal_lock,
            e.lock_distance <= rotations::GIMBAL_LOCK_TOLERANCE,
            "{what}: {sequence} lock flag"
        );
        if e.gimbal_lock {
            assert_eq!(
                third, 0.0,
                "{what}: {sequence} at lock the third angle is 0: {:?}",
                e.angles
            );
        }
        let back = Rotation::from_euler(sequence, e.angles)
            .unwrap_or_else(|err| panic!("{what}: from_euler({sequence}, to_euler) failed: {err}"));
        let error = angle_between(r, &back);
        assert!(
            error <= ROUND_TRIP,
            "{what}: {sequence} round trip off by {error:e}; angles {:?}, q = {q:?}",
            e.angles
        );
    }
}
