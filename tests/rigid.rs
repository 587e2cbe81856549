//! `RigidTransform` (issue 15): every constructor, view and operation, every
//! error, the examples of scipy's `RigidTransform` docs (with scipy 1.17.1's
//! full-precision outputs), the compose / inverse / apply identities, and
//! exact results where they are exact (the identity, pure translations,
//! quarter turns about the axes). Accuracy against mpmath is in
//! `tests/rigid_accuracy.rs`.

use rotations::{
    Error, ErrorClass, MatrixLayout, MatrixOptions, Quaternion, QuaternionOrder, RigidTransform,
    Rotation, DEFAULT_EQUALS_TOLERANCE, DEFAULT_TRANSLATION_TOLERANCE,
};

const XYZW: QuaternionOrder = QuaternionOrder::Xyzw;
const WXYZ: QuaternionOrder = QuaternionOrder::Wxyz;

fn close(actual: &[f64], expected: &[f64], tolerance: f64) {
    assert_eq!(actual.len(), expected.len());
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (a - e).abs() <= tolerance,
            "[{i}]: {a} vs {e} (tolerance {tolerance})\nactual {actual:?}\nexpected {expected:?}"
        );
    }
}

fn rotation_xyzw(q: [f64; 4]) -> Rotation {
    Rotation::from_quaternion_array(q, XYZW).unwrap()
}

fn transform(t: [f64; 3], q: [f64; 4]) -> RigidTransform {
    RigidTransform::from_components(t, rotation_xyzw(q)).unwrap()
}

/// The exact quarter turns (and half turns) about ±x, ±y, ±z: the quaternion
/// (0, 0, 1, 1) normalised and its kin, whose matrices are exactly 0 and ±1.
fn axis_turns() -> Vec<Rotation> {
    let mut out = Vec::new();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut q = [0.0, 0.0, 0.0, 1.0];
            q[axis] = sign;
            out.push(rotation_xyzw(q));
            let mut half = [0.0; 4];
            half[axis] = sign;
            out.push(rotation_xyzw(half));
        }
    }
    out
}

/// Deterministic pseudo-random numbers in [-1, 1) (xorshift).
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec3(&mut self, scale: f64) -> [f64; 3] {
        [
            self.next() * scale,
            self.next() * scale,
            self.next() * scale,
        ]
    }
    fn transform(&mut self) -> RigidTransform {
        let q = [self.next(), self.next(), self.next(), self.next()];
        transform(self.vec3(10.0), q)
    }
}

fn matrix_of(tf: &RigidTransform) -> [f64; 16] {
    tf.to_matrix4(MatrixLayout::RowMajor)
}

fn product4(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    std::array::from_fn(|k| (0..4).map(|j| a[4 * (k / 4) + j] * b[4 * j + k % 4]).sum())
}

// ---- construction and views -------------------------------------------------

#[test]
fn identity_is_exact_in_every_form() {
    let id = RigidTransform::identity();
    assert_eq!(id, RigidTransform::default());
    assert_eq!(id.translation(), [0.0; 3]);
    assert_eq!(
        id.rotation().to_quaternion(),
        Quaternion {
            w: 1.0,
            x: 0.0,
            y: 0.0,
            z: 0.0
        }
    );
    let mut eye = [0.0; 16];
    for k in 0..4 {
        eye[5 * k] = 1.0;
    }
    assert_eq!(id.to_matrix4(MatrixLayout::RowMajor), eye);
    assert_eq!(id.to_matrix4(MatrixLayout::ColumnMajor), eye);
    // scipy: Tf.identity().as_dual_quat() and as_dual_quat(scalar_first=True)
    assert_eq!(
        id.to_dual_quaternion(XYZW),
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        id.to_dual_quaternion(WXYZ),
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    );
    // scipy: Tf.identity().as_exp_coords()
    assert_eq!(id.to_exp_coords().unwrap(), [0.0; 6]);
    assert_eq!(RigidTransform::from_exp_coords([0.0; 6]).unwrap(), id);
    assert_eq!(id.apply([1.5, -2.0, 3e300]).unwrap(), [1.5, -2.0, 3e300]);
    assert_eq!(id.inverse().unwrap(), id);
    assert_eq!(id.compose(&id).unwrap(), id);
    assert_eq!(id.pow(0.37).unwrap(), id);
    assert_eq!(id.interpolate(&id, 0.5).unwrap(), id);
    assert_eq!(
        id.to_string(),
        "RigidTransform(translation=[0, 0, 0], rotation=Rotation(w=1, x=0, y=0, z=0))"
    );
}

#[test]
fn from_rotation_and_components_keep_what_they_are_given() {
    let r = Rotation::from_rotation_vector([0.1, -0.2, 0.3]).unwrap();
    let tf = RigidTransform::from_rotation(r);
    assert_eq!(tf.translation(), [0.0; 3]);
    assert_eq!(tf.rotation().to_quaternion(), r.to_quaternion());
    let tf = RigidTransform::from_components([1.0, 2.0, 3.0], r).unwrap();
    assert_eq!(tf.translation(), [1.0, 2.0, 3.0]);
    assert_eq!(tf.rotation().to_quaternion(), r.to_quaternion());
    // q and −q: the same transform, equal by ==.
    let a = transform([1.0, 2.0, 3.0], [0.2, -0.4, 0.1, -0.8]);
    let b = transform([1.0, 2.0, 3.0], [-0.2, 0.4, -0.1, 0.8]);
    assert_eq!(a, b);
    assert!(a.rotation().to_quaternion().w > 0.0);
}

#[test]
fn non_finite_translations_are_refused_by_name() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut t = [1.0, 2.0, 3.0];
            t[i] = bad;
            let e = RigidTransform::from_translation(t).unwrap_err();
            assert!(
                matches!(&e, Error::NonFinite { argument, .. } if *argument == format!("translation[{i}]")),
                "{e:?}"
            );
            assert_eq!(e.class(), ErrorClass::Range);
            assert_eq!(e.code(), "non-finite");
            let e = RigidTransform::from_components(t, Rotation::identity()).unwrap_err();
            assert!(
                e.to_string().starts_with(&format!("translation[{i}] is ")),
                "{e}"
            );
        }
    }
}

#[test]
fn pure_translations_are_exact() {
    // scipy docs: Tf.from_translation([1, 0, 0]) * Tf.from_translation([0, 1, 0])
    let a = RigidTransform::from_translation([1.0, 0.0, 0.0]).unwrap();
    let b = RigidTransform::from_translation([0.0, 1.0, 0.0]).unwrap();
    assert_eq!(a.compose(&b).unwrap().translation(), [1.0, 1.0, 0.0]);
    // scipy docs (apply): from_translation([1, 2, 3]).apply([1, 0, 0]) and inverse=True
    let tf = RigidTransform::from_translation([1.0, 2.0, 3.0]).unwrap();
    assert_eq!(tf.apply([1.0, 0.0, 0.0]).unwrap(), [2.0, 2.0, 3.0]);
    assert_eq!(tf.apply([0.0, 1.0, 0.0]).unwrap(), [1.0, 3.0, 3.0]);
    assert_eq!(
        tf.inverse().unwrap().apply([1.0, 0.0, 0.0]).unwrap(),
        [0.0, -2.0, -3.0]
    );
    assert_eq!(tf.inverse().unwrap().translation(), [-1.0, -2.0, -3.0]);
    // scipy docs (__pow__): tf ** 2, ** -2, ** 0, ** 1, ** 0.5 and (tf ** 0.5) ** 2
    assert_eq!(tf.pow(2.0).unwrap().translation(), [2.0, 4.0, 6.0]);
    assert_eq!(tf.pow(-2.0).unwrap().translation(), [-2.0, -4.0, -6.0]);
    assert_eq!(tf.pow(0.0).unwrap(), RigidTransform::identity());
    assert_eq!(tf.pow(1.0).unwrap(), tf);
    let half = tf.pow(0.5).unwrap();
    assert_eq!(half.translation(), [0.5, 1.0, 1.5]);
    assert_eq!(half.pow(2.0).unwrap(), tf);
    assert_eq!(half.compose(&half).unwrap(), tf);
    // scipy docs (from_exp_coords): zero rotation, the last three are the translation
    let tf = RigidTransform::from_exp_coords([0.0, 0.0, 0.0, 4.3, -2.0, 3.4]).unwrap();
    assert_eq!(tf.translation(), [4.3, -2.0, 3.4]);
    assert_eq!(tf.to_exp_coords().unwrap(), [0.0, 0.0, 0.0, 4.3, -2.0, 3.4]);
    // Dual quaternions of translations: ½ t exactly, and back.
    let dq = tf.to_dual_quaternion(XYZW);
    assert_eq!(dq, [0.0, 0.0, 0.0, 1.0, 2.15, -1.0, 1.7, 0.0]);
    assert_eq!(RigidTransform::from_dual_quaternion(dq, XYZW).unwrap(), tf);
    // Interpolation of translations is linear, exactly at these t.
    let a = RigidTransform::from_translation([0.0, 0.0, 0.0]).unwrap();
    let b = RigidTransform::from_translation([4.0, -8.0, 2.0]).unwrap();
    assert_eq!(
        a.interpolate(&b, 0.25).unwrap().translation(),
        [1.0, -2.0, 0.5]
    );
    assert_eq!(
        a.interpolate(&b, -0.5).unwrap().translation(),
        [-2.0, 4.0, -1.0]
    );
    assert_eq!(
        a.interpolate(&b, 1.5).unwrap().translation(),
        [6.0, -12.0, 3.0]
    );
}

#[test]
fn axis_turns_are_exact() {
    let turns = axis_turns();
    let t = [1.0, -2.0, 3.0];
    for r in &turns {
        let m3 = r.to_matrix();
        assert!(
            m3.iter().flatten().all(|v| [0.0, 1.0, -1.0].contains(v)),
            "{m3:?}"
        );
        let tf = RigidTransform::from_components(t, *r).unwrap();
        let p = [4.0, 5.0, -6.0];
        let expected: [f64; 3] =
            std::array::from_fn(|i| m3[i][0] * p[0] + m3[i][1] * p[1] + m3[i][2] * p[2] + t[i]);
        assert_eq!(tf.apply(p).unwrap(), expected);
        let inverse = tf.inverse().unwrap();
        assert_eq!(inverse.apply(expected).unwrap(), p);
        assert_eq!(tf.compose(&inverse).unwrap().translation(), [0.0; 3]);
        let m = tf.to_matrix4_rows();
        assert_eq!(
            RigidTransform::from_matrix4_rows(&m, MatrixOptions::default()).unwrap(),
            tf
        );
        for other in &turns {
            let tf2 = RigidTransform::from_components([0.5, 0.25, -1.0], *other).unwrap();
            let ab = tf.compose(&tf2).unwrap();
            assert_eq!(
                ab.to_matrix4(MatrixLayout::RowMajor),
                product4(&matrix_of(&tf), &matrix_of(&tf2))
            );
            assert_eq!(
                ab.apply(p).unwrap(),
                tf.apply(tf2.apply(p).unwrap()).unwrap()
            );
        }
    }
}

// ---- 4×4 matrices -----------------------------------------------------------

#[test]
fn matrix4_layouts_and_rows_agree() {
    let tf = transform([0.3, -1.2, 2.5], [0.2, -0.4, 0.1, -0.8]);
    let rows = tf.to_matrix4_rows();
    let row_major = tf.to_matrix4(MatrixLayout::RowMajor);
    let column_major = tf.to_matrix4(MatrixLayout::ColumnMajor);
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(row_major[4 * r + c], rows[r][c]);
            assert_eq!(column_major[4 * c + r], rows[r][c]);
        }
    }
    assert_eq!(rows[3], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!([rows[0][3], rows[1][3], rows[2][3]], [0.3, -1.2, 2.5]);
    // scipy: as_matrix of this transform
    let scipy = [
        0.6,
        0.0,
        0.8,
        0.3,
        -0.3764705882352941,
        0.8823529411764706,
        0.2823529411764706,
        -1.2,
        -0.7058823529411764,
        -0.47058823529411764,
        0.5294117647058824,
        2.5,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&row_major, &scipy, 2e-16);
    let o = MatrixOptions::default();
    let back = [
        RigidTransform::from_matrix4(&row_major, MatrixLayout::RowMajor, o).unwrap(),
        RigidTransform::from_matrix4(&column_major, MatrixLayout::ColumnMajor, o).unwrap(),
        RigidTransform::from_matrix4_rows(&rows, o).unwrap(),
    ];
    for b in back {
        assert_eq!(b.translation(), tf.translation());
        assert!(b.rotation().angle_to(&tf.rotation()) < 2e-16);
    }
}

#[test]
fn matrix4_scale_is_removed_and_shear_refused() {
    // 90° about z, scale (2, 3, 4), translation (5, 6, 7): T·R·S.
    let m = [
        [0.0, -3.0, 0.0, 5.0],
        [2.0, 0.0, 0.0, 6.0],
        [0.0, 0.0, 4.0, 7.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let tf = RigidTransform::from_matrix4_rows(&m, MatrixOptions::default()).unwrap();
    assert_eq!(tf.translation(), [5.0, 6.0, 7.0]);
    assert_eq!(
        tf.to_matrix4_rows(),
        [
            [0.0, -1.0, 0.0, 5.0],
            [1.0, 0.0, 0.0, 6.0],
            [0.0, 0.0, 1.0, 7.0],
            [0.0, 0.0, 0.0, 1.0]
        ]
    );
    let sheared = [
        [1.0, 0.5, 0.0, 1.0],
        [0.0, 1.0, 0.0, 2.0],
        [0.0, 0.0, 1.0, 3.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let e = RigidTransform::from_matrix4_rows(&sheared, MatrixOptions::default()).unwrap_err();
    assert!(matches!(e, Error::Shear { .. }), "{e:?}");
    assert_eq!(e.code(), "not-orthogonal");
    let clean = MatrixOptions {
        orthonormalize: true,
        ..MatrixOptions::default()
    };
    let tf = RigidTransform::from_matrix4_rows(&sheared, clean).unwrap();
    assert_eq!(tf.translation(), [1.0, 2.0, 3.0]);
    let expected = Rotation::from_matrix4_rows(&sheared, clean).unwrap();
    assert_eq!(tf.rotation().to_quaternion(), expected.to_quaternion());
}

#[test]
fn matrix4_errors_are_typed() {
    let o = MatrixOptions::default();
    let good = RigidTransform::from_translation([1.0, 2.0, 3.0])
        .unwrap()
        .to_matrix4(MatrixLayout::RowMajor);
    for k in 0..16 {
        for bad in [f64::NAN, f64::INFINITY] {
            let mut m = good;
            m[k] = bad;
            let e = RigidTransform::from_matrix4(&m, MatrixLayout::RowMajor, o).unwrap_err();
            assert!(
                matches!(&e, Error::NonFinite { argument, .. } if *argument == format!("matrix[{}][{}]", k / 4, k % 4)),
                "{e:?}"
            );
        }
    }
    // A last row other than exactly (0, 0, 0, 1): a projection, and rounding.
    for row in [
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0 + f64::EPSILON],
        [1e-300, 0.0, 0.0, 1.0],
    ] {
        let mut m = good;
        m[12..].copy_from_slice(&row);
        let e = RigidTransform::from_matrix4(&m, MatrixLayout::RowMajor, o).unwrap_err();
        assert!(
            matches!(
                e,
                Error::NotAffine {
                    transposed: false,
                    ..
                }
            ),
            "{e:?}"
        );
        assert_eq!((e.code(), e.class()), ("not-affine", ErrorClass::Range));
    }
    // Column-major numbers read as row-major: the message says so.
    let cm = RigidTransform::from_translation([1.0, 2.0, 3.0])
        .unwrap()
        .to_matrix4(MatrixLayout::ColumnMajor);
    let e = RigidTransform::from_matrix4(&cm, MatrixLayout::RowMajor, o).unwrap_err();
    assert!(
        matches!(
            e,
            Error::NotAffine {
                transposed: true,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("column-major"), "{e}");
    let e = RigidTransform::from_matrix4_rows(
        &[
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [1.0, 2.0, 3.0, 1.0],
        ],
        o,
    )
    .unwrap_err();
    assert!(e.to_string().contains("transposed"), "{e}");
    // A zero scale, a reflection.
    let mut m = good;
    m[5] = 0.0;
    let e = RigidTransform::from_matrix4(&m, MatrixLayout::RowMajor, o).unwrap_err();
    assert_eq!(e, Error::ZeroScale { column: 1 });
    let mut m = good;
    m[0] = -1.0;
    let e = RigidTransform::from_matrix4(&m, MatrixLayout::RowMajor, o).unwrap_err();
    assert!(matches!(e, Error::ReflectedTransform { .. }), "{e:?}");
    // A bad tolerance.
    let e = RigidTransform::from_matrix4(
        &good,
        MatrixLayout::RowMajor,
        MatrixOptions {
            orthonormalize: false,
            tolerance: -1.0,
        },
    )
    .unwrap_err();
    assert_eq!(e, Error::InvalidTolerance { value: -1.0 });
}

// ---- dual quaternions -------------------------------------------------------

#[test]
fn dual_quaternion_scipy_examples() {
    // scipy docs: Tf.from_dual_quat([...]).as_matrix() (scipy's full-precision output)
    let tf = RigidTransform::from_dual_quaternion(
        [
            0.0617101,
            -0.06483886,
            0.31432811,
            0.94508498,
            0.04985168,
            -0.26119618,
            0.1691491,
            -0.07743254,
        ],
        XYZW,
    )
    .unwrap();
    let scipy = [
        0.7939875218347582,
        -0.6021359795670528,
        -0.08376202768274874,
        0.24605262252031795,
        0.5861311293389356,
        0.7947794044873989,
        -0.15740393077213752,
        -0.4932832981653484,
        0.16135090452353765,
        0.07588122503941058,
        0.9839755714934975,
        0.342626764838568,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&tf), &scipy, 4e-16);
    // Not normalised, the dual part not orthogonal to the real part: scipy's
    // normalisation (both parts / |real|, the real component of the dual removed).
    let tf = RigidTransform::from_dual_quaternion([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], XYZW)
        .unwrap();
    let scipy = [
        0.1333333333333333,
        -0.6666666666666666,
        0.7333333333333332,
        0.5333333333333334,
        0.9333333333333332,
        0.33333333333333326,
        0.13333333333333336,
        1.0666666666666664,
        -0.33333333333333326,
        0.6666666666666665,
        0.6666666666666665,
        5.551115123125783e-17,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&tf), &scipy, 6e-16);
    // scalar_first=True
    let tf = RigidTransform::from_dual_quaternion([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], WXYZ)
        .unwrap();
    let scipy = [
        -0.6666666666666665,
        0.13333333333333336,
        0.7333333333333332,
        -0.5333333333333334,
        0.6666666666666665,
        -0.33333333333333326,
        0.6666666666666666,
        -2.220446049250313e-16,
        0.33333333333333326,
        0.9333333333333332,
        0.1333333333333333,
        -1.0666666666666667,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&tf), &scipy, 6e-16);
}

#[test]
fn dual_quaternion_is_canonical_and_round_trips() {
    let tf = transform([0.3, -1.2, 2.5], [0.2, -0.4, 0.1, -0.8]);
    // scipy as_dual_quat (its real part happens to have w > 0 here)
    let scipy = [
        -0.21693045781865616,
        0.4338609156373123,
        -0.10846522890932808,
        0.8677218312746247,
        -0.34708873250984984,
        -0.7755263867016958,
        1.019573151747684,
        0.428437654191846,
    ];
    let dq = tf.to_dual_quaternion(XYZW);
    close(&dq, &scipy, 3e-16);
    let wxyz = tf.to_dual_quaternion(WXYZ);
    assert_eq!(
        wxyz,
        [dq[3], dq[0], dq[1], dq[2], dq[7], dq[4], dq[5], dq[6]]
    );
    // −dq is the same transform; the output is canonical (real w ≥ 0) either way.
    let negated = dq.map(|v| -v);
    let back = RigidTransform::from_dual_quaternion(negated, XYZW).unwrap();
    close(&back.to_dual_quaternion(XYZW), &dq, 5e-16);
    assert!(back.equals(&tf, 2e-16, 1e-15).unwrap());
    // Real/dual orthogonality of the output: q_r · q_d = 0 to rounding.
    let dot: f64 = (0..4).map(|k| dq[k] * dq[k + 4]).sum();
    assert!(dot.abs() < 1e-15, "{dot}");
    // Scaling both parts changes nothing.
    let scaled = dq.map(|v| v * 1e-200);
    let back = RigidTransform::from_dual_quaternion(scaled, XYZW).unwrap();
    assert!(back.equals(&tf, 2e-16, 1e-15).unwrap());
    // Adding a multiple of the real part to the dual part changes nothing (scipy
    // projects it out).
    let mut skewed = dq;
    for k in 0..4 {
        skewed[k + 4] += 0.75 * dq[k];
    }
    let back = RigidTransform::from_dual_quaternion(skewed, XYZW).unwrap();
    assert!(back.equals(&tf, 0.0, 1e-15).unwrap());
    // gl-matrix quat2 layout: quat2.fromRotationTranslation(q, t) = [q, ½ t q].
    let mut numbers = Numbers(7);
    for _ in 0..200 {
        let tf = numbers.transform();
        let dq = tf.to_dual_quaternion(XYZW);
        assert!(dq[3] >= 0.0);
        let back = RigidTransform::from_dual_quaternion(dq, XYZW).unwrap();
        assert!(back.equals(&tf, 3e-16, 1e-14).unwrap());
    }
}

#[test]
fn dual_quaternion_errors_are_typed() {
    let e = RigidTransform::from_dual_quaternion([0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 0.0], XYZW)
        .unwrap_err();
    assert_eq!(e, Error::ZeroRealPart);
    assert_eq!((e.class(), e.code()), (ErrorClass::Range, "zero-length"));
    let message = e.to_string();
    assert!(
        message.contains("real part") && message.contains("give a non-zero real part"),
        "{message}"
    );
    for k in 0..8 {
        let mut dq = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        dq[k] = f64::NAN;
        let e = RigidTransform::from_dual_quaternion(dq, WXYZ).unwrap_err();
        assert_eq!(e.code(), "non-finite");
        assert!(
            e.to_string()
                .starts_with(&format!("dual quaternion[{k}] is NaN")),
            "{e}"
        );
    }
    // A tiny real part with a large dual part: the translation overflows.
    let e =
        RigidTransform::from_dual_quaternion([0.0, 0.0, 0.0, 1e-300, 1e10, 0.0, 0.0, 0.0], XYZW)
            .unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    assert_eq!(e.class(), ErrorClass::Range);
    // Subnormal but non-zero real parts are rotations.
    let tf =
        RigidTransform::from_dual_quaternion([0.0, 0.0, 5e-324, 5e-324, 0.0, 0.0, 0.0, 0.0], XYZW)
            .unwrap();
    let quarter = rotation_xyzw([0.0, 0.0, 1.0, 1.0]);
    assert_eq!(tf.rotation().to_quaternion(), quarter.to_quaternion());
}

// ---- exponential coordinates ------------------------------------------------

#[test]
fn exp_coords_scipy_examples() {
    // scipy docs: Tf.from_exp_coords([...]).as_matrix() (full precision)
    let tf = RigidTransform::from_exp_coords([
        -2.01041204,
        -0.52983629,
        0.65773501,
        0.10386614,
        0.05855009,
        0.54959179,
    ])
    .unwrap();
    let scipy = [
        0.7640662145778276,
        0.10504612744666897,
        -0.636528185431853,
        -0.1020996135341067,
        0.5995645382157112,
        -0.47987324930604974,
        0.6405029501217265,
        0.40158789016330154,
        -0.23817049408961263,
        -0.8710263920851722,
        -0.4296368699683463,
        0.19637635850828808,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&tf), &scipy, 4e-16);
    // scipy docs: the first three are a rotation vector.
    let rot = RigidTransform::from_exp_coords([0.5, 0.3, 0.1, 0.0, 0.0, 0.0]).unwrap();
    close(
        &rot.rotation().to_rotation_vector(),
        &[0.5, 0.3, 0.1],
        2e-16,
    );
    assert_eq!(rot.translation(), [0.0; 3]);
    // scipy docs: (tf_trans * tf_rot).as_exp_coords()
    let trans = RigidTransform::from_exp_coords([0.0, 0.0, 0.0, 4.3, -2.0, 3.4]).unwrap();
    let combined = trans.compose(&rot).unwrap().to_exp_coords().unwrap();
    let scipy = [
        0.49999999999999994,
        0.3,
        0.09999999999999999,
        3.64305882256605,
        -1.2587955860556868,
        4.461092645336813,
    ];
    close(&combined, &scipy, 2e-15);
    // scipy: as_exp_coords of a general transform
    let tf = transform([0.3, -1.2, 2.5], [0.2, -0.4, 0.1, -0.8]);
    let scipy = [
        -0.45406419481852794,
        0.9081283896370559,
        -0.22703209740926397,
        -0.6573802620080009,
        -1.7615243958795246,
        2.168662940497903,
    ];
    close(&tf.to_exp_coords().unwrap(), &scipy, 1e-15);
}

#[test]
fn exp_coords_screws() {
    let h = std::f64::consts::FRAC_PI_2;
    // A twist along the axis moves along it: a screw on the z axis.
    let tf = RigidTransform::from_exp_coords([0.0, 0.0, h, 0.0, 0.0, 3.0]).unwrap();
    assert_eq!(tf.translation(), [0.0, 0.0, 3.0]);
    // u ⊥ ω: the origin moves on the circle of the rotation about the point
    // ω × u / θ²: for a quarter turn, (2/π)(1, 1, 0) from (1, 0, 0).
    let tf = RigidTransform::from_exp_coords([0.0, 0.0, h, 1.0, 0.0, 0.0]).unwrap();
    close(&tf.translation(), &[1.0 / h, 1.0 / h, 0.0], 2e-16);
    // A half turn: V = I + (2/π) A + A².
    let pi = std::f64::consts::PI;
    let tf = RigidTransform::from_exp_coords([pi, 0.0, 0.0, 0.0, 1.0, 0.0]).unwrap();
    close(&tf.translation(), &[0.0, 0.0, 2.0 / pi], 2e-16);
    let log = tf.to_exp_coords().unwrap();
    close(&log, &[pi, 0.0, 0.0, 0.0, 1.0, 0.0], 4e-16);
}

#[test]
fn exp_coords_round_trip_at_every_angle() {
    let mut numbers = Numbers(11);
    for angle in [
        0.0,
        5e-324,
        1e-300,
        1e-12,
        1e-8,
        1e-4,
        0.5,
        1.0,
        1.999,
        2.0,
        2.5,
        3.0,
        std::f64::consts::PI - 1e-5,
        std::f64::consts::PI,
    ] {
        for _ in 0..20 {
            let axis = rotations_unit(numbers.vec3(1.0));
            let u = numbers.vec3(5.0);
            let v = [
                axis[0] * angle,
                axis[1] * angle,
                axis[2] * angle,
                u[0],
                u[1],
                u[2],
            ];
            let tf = RigidTransform::from_exp_coords(v).unwrap();
            let back = tf.to_exp_coords().unwrap();
            if angle > 3.0 {
                // At a half turn, (ω, u) and the log of the other axis (θ
                // rounded just above π) are both logarithms: compare transforms.
                let again = RigidTransform::from_exp_coords(back).unwrap();
                assert!(again.equals(&tf, 1e-15, 1e-14).unwrap(), "{v:?} {back:?}");
            } else {
                close(&back[3..], &v[3..], 4e-15);
                close(&back[..3], &v[..3], 2e-15);
            }
        }
    }
}

fn rotations_unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

#[test]
fn exp_coords_errors_are_typed() {
    for k in 0..6 {
        let mut v = [0.1; 6];
        v[k] = f64::INFINITY;
        let e = RigidTransform::from_exp_coords(v).unwrap_err();
        assert_eq!(
            e,
            Error::NonFinite {
                argument: format!("exp coords[{k}]"),
                value: f64::INFINITY
            }
        );
    }
    let e = RigidTransform::from_exp_coords([f64::MAX, f64::MAX, 0.0, 0.0, 0.0, 0.0]).unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    // A translation that V stretches beyond f64: a quarter turn with u at the limit.
    let e = RigidTransform::from_exp_coords([0.0, 0.0, 2.0, f64::MAX, f64::MAX, 0.0]).unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    assert!(e.to_string().contains("overflows"), "{e}");
    // The logarithm of a half turn with a huge translation overflows too (V⁻¹ stretches by π/2).
    let tf =
        RigidTransform::from_components([0.0, f64::MAX, 0.0], rotation_xyzw([1.0, 0.0, 0.0, 0.0]))
            .unwrap();
    let e = tf.to_exp_coords().unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
}

// ---- compose, inverse, apply ------------------------------------------------

#[test]
fn compose_and_apply_scipy_examples() {
    // scipy docs (__mul__): t1, r1 = [1, 2, 3], z 60°; t2, r2 = [0, 1, 0], x 30°
    let r1 = Rotation::from_axis_angle([0.0, 0.0, 1.0], 60f64.to_radians()).unwrap();
    let r2 = Rotation::from_axis_angle([1.0, 0.0, 0.0], 30f64.to_radians()).unwrap();
    let tf1 = RigidTransform::from_components([1.0, 2.0, 3.0], r1).unwrap();
    let tf2 = RigidTransform::from_components([0.0, 1.0, 0.0], r2).unwrap();
    let tf = tf1.compose(&tf2).unwrap();
    let scipy = [0.6339745962155617, 3.3660254037844384, 3.0];
    close(&tf.apply([1.0, 0.0, 0.0]).unwrap(), &scipy, 4.5e-16);
    close(
        &tf1.apply(tf2.apply([1.0, 0.0, 0.0]).unwrap()).unwrap(),
        &scipy,
        4.5e-16,
    );
    // scipy docs (apply): from_components([1, 2, 3], z 60°) and inverse=True
    close(
        &tf1.apply([1.0, 0.0, 0.0]).unwrap(),
        &[1.5, 2.8660254037844384, 3.0],
        4.5e-16,
    );
    let inverse = tf1.inverse().unwrap().apply([1.0, 0.0, 0.0]).unwrap();
    close(
        &inverse,
        &[-1.7320508075688767, -1.0, -2.999999999999999],
        1e-15,
    );
    // scipy: inv() of a general transform
    let g = transform([0.3, -1.2, 2.5], [0.2, -0.4, 0.1, -0.8]);
    let scipy = [
        0.6,
        -0.3764705882352941,
        -0.7058823529411764,
        1.1329411764705881,
        0.0,
        0.8823529411764706,
        -0.47058823529411764,
        2.235294117647059,
        0.8,
        0.2823529411764706,
        0.5294117647058824,
        -1.224705882352941,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&g.inverse().unwrap()), &scipy, 4.5e-16);
}

#[test]
fn compose_inverse_apply_identities() {
    let mut numbers = Numbers(3);
    let id = RigidTransform::identity();
    for _ in 0..300 {
        let (a, b, c) = (
            numbers.transform(),
            numbers.transform(),
            numbers.transform(),
        );
        let p = numbers.vec3(10.0);
        let ab = a.compose(&b).unwrap();
        // (a·b)·c = a·(b·c)
        let left = ab.compose(&c).unwrap();
        let right = a.compose(&b.compose(&c).unwrap()).unwrap();
        assert!(left.equals(&right, 1e-15, 1e-13).unwrap());
        // (a·b) p = a (b p); the matrix of a·b is the product of the matrices.
        close(
            &ab.apply(p).unwrap(),
            &a.apply(b.apply(p).unwrap()).unwrap(),
            1e-13,
        );
        close(
            &matrix_of(&ab),
            &product4(&matrix_of(&a), &matrix_of(&b)),
            1e-14,
        );
        // a·a⁻¹ = a⁻¹·a = I, (a⁻¹)⁻¹ = a, (a·b)⁻¹ = b⁻¹·a⁻¹, a⁻¹(a p) = p
        let inverse = a.inverse().unwrap();
        let round = a.compose(&inverse).unwrap();
        assert!(round.equals(&id, 1e-15, 3e-14).unwrap(), "{round:?}");
        assert!(inverse
            .compose(&a)
            .unwrap()
            .equals(&id, 1e-15, 3e-14)
            .unwrap());
        assert!(inverse.inverse().unwrap().equals(&a, 0.0, 3e-14).unwrap());
        let ab_inverse = b.inverse().unwrap().compose(&inverse).unwrap();
        assert!(ab
            .inverse()
            .unwrap()
            .equals(&ab_inverse, 1e-15, 1e-13)
            .unwrap());
        close(&inverse.apply(a.apply(p).unwrap()).unwrap(), &p, 1e-13);
        // identity is neutral: the translation exactly, the rotation as Rotation::compose
        assert_eq!(a.compose(&id).unwrap().translation(), a.translation());
        assert_eq!(id.compose(&a).unwrap().translation(), a.translation());
        let same = a.rotation().compose(&Rotation::identity()).to_quaternion();
        assert_eq!(a.compose(&id).unwrap().rotation().to_quaternion(), same);
        // apply agrees with the 4×4 matrix bit for bit
        let m = a.to_matrix4_rows();
        let by_matrix: [f64; 3] =
            std::array::from_fn(|r| ((m[r][0] * p[0] + m[r][1] * p[1]) + m[r][2] * p[2]) + m[r][3]);
        assert_eq!(a.apply(p).unwrap(), by_matrix);
        // the rotation of a transform: rotation-only compose matches Rotation::compose
        let ra = RigidTransform::from_rotation(a.rotation());
        let rb = RigidTransform::from_rotation(b.rotation());
        assert_eq!(
            ra.compose(&rb).unwrap().rotation().to_quaternion(),
            a.rotation().compose(&b.rotation()).to_quaternion()
        );
    }
}

#[test]
fn overflow_and_non_finite_points_are_typed() {
    let tf = RigidTransform::from_translation([f64::MAX, 0.0, 0.0]).unwrap();
    let e = tf.apply([f64::MAX, 0.0, 0.0]).unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            argument: "the transformed point"
        }
    );
    let e = tf.compose(&tf).unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            argument: "the composed translation"
        }
    );
    assert_eq!((e.class(), e.code()), (ErrorClass::Range, "overflow"));
    // Huge but representable: exact scaling, no spurious overflow.
    assert_eq!(tf.inverse().unwrap().translation(), [-f64::MAX, 0.0, 0.0]);
    let half_turn = RigidTransform::from_rotation(rotation_xyzw([0.0, 0.0, 1.0, 0.0]));
    assert_eq!(
        half_turn.apply([f64::MAX, -f64::MAX, 0.0]).unwrap(),
        [-f64::MAX, f64::MAX, 0.0]
    );
    // An inverse whose Rᵀ t exceeds f64::MAX: t along (1, 1, 0), rotated onto an axis.
    let eighth = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    let tf = RigidTransform::from_components([f64::MAX, f64::MAX, 0.0], eighth).unwrap();
    let e = tf.inverse().unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            argument: "the inverse's translation"
        }
    );
    for i in 0..3 {
        let mut p = [1.0; 3];
        p[i] = f64::NAN;
        let e = RigidTransform::identity().apply(p).unwrap_err();
        assert!(
            e.to_string().starts_with(&format!("point[{i}] is NaN")),
            "{e}"
        );
    }
    // Tiny points keep their relative accuracy.
    let r = RigidTransform::from_rotation(Rotation::from_rotation_vector([0.3, 0.2, 0.1]).unwrap());
    let tiny = r.apply([1e-310, 2e-310, 0.0]).unwrap();
    let normal = r.apply([1.0, 2.0, 0.0]).unwrap();
    for k in 0..3 {
        assert!(
            (tiny[k] / 1e-310 - normal[k]).abs() < 1e-13,
            "{tiny:?} {normal:?}"
        );
    }
}

// ---- pow and interpolate ----------------------------------------------------

#[test]
fn pow_scipy_examples_and_laws() {
    let g = transform([0.3, -1.2, 2.5], [0.2, -0.4, 0.1, -0.8]);
    // expm(n · logm(M)) in mpmath at 40 digits. (scipy 1.17.1's `g ** 0.3` is
    // 3e-8 away from it; `Tf.from_exp_coords(0.3 * g.as_exp_coords())` agrees
    // with it, and so does `g ** -2.5`.)
    let exact_03 = [
        0.9608882327649066,
        0.04860362233619711,
        0.2726380238149752,
        -0.12032461068921767,
        -0.08541469738099089,
        0.988496539048502,
        0.12481555095598955,
        -0.47659751212967555,
        -0.26343525505377674,
        -0.14322108847838644,
        0.9539861561940077,
        0.704259172859733,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&g.pow(0.3).unwrap()), &exact_03, 4e-16);
    let exact_m25 = [
        -0.5036040508089127,
        -0.8198868027987526,
        -0.2723391095771845,
        1.5096496608688403,
        -0.5952699509037536,
        0.5577635144679669,
        -0.5784060403206255,
        5.834760779972046,
        0.626128298002811,
        -0.12917233653062768,
        -0.7689459421281326,
        0.5697437981505052,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    close(&matrix_of(&g.pow(-2.5).unwrap()), &exact_m25, 4e-15);
    assert_eq!(g.pow(0.0).unwrap(), RigidTransform::identity());
    assert_eq!(g.pow(1.0).unwrap(), g);
    assert_eq!(g.pow(-1.0).unwrap(), g.inverse().unwrap());
    let mut numbers = Numbers(5);
    for _ in 0..100 {
        let a = numbers.transform();
        let (s, t) = (numbers.next() * 2.0, numbers.next() * 2.0);
        // aˢ aᵗ = aˢ⁺ᵗ, (aᵗ)⁻¹ = a⁻ᵗ, a² = a·a
        let lhs = a.pow(s).unwrap().compose(&a.pow(t).unwrap()).unwrap();
        let rhs = a.pow(s + t).unwrap();
        // (only while the angle (s + t)·θ stays in the log's principal range)
        if a.rotation().angle_to(&Rotation::identity()) * (s.abs() + t.abs()) < 3.0 {
            assert!(lhs.equals(&rhs, 1e-14, 1e-13).unwrap());
        }
        assert!(a
            .pow(t)
            .unwrap()
            .inverse()
            .unwrap()
            .equals(&a.pow(-t).unwrap(), 1e-15, 1e-13)
            .unwrap());
        let (square, product) = (a.pow(2.0).unwrap(), a.compose(&a).unwrap());
        // (the log's angle carries its rounding, doubled here: a few ε of 2θ)
        assert!(
            square.equals(&product, 2e-15, 1e-13).unwrap(),
            "{a:?} {square:?} {product:?}"
        );
    }
    let e = g.pow(f64::NAN).unwrap_err();
    assert!(
        matches!(&e, Error::NonFinite { argument, .. } if argument == "exponent"),
        "{e:?}"
    );
    // n·θ·(axial part of t) beyond f64: through the log (θ = 0) and directly.
    let e = RigidTransform::from_translation([10.0, 0.0, 0.0])
        .unwrap()
        .pow(1e308)
        .unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    let big = transform([100.0, 50.0, 20.0], [0.2, -0.4, 0.1, -0.8]);
    let e = big.pow(1e308).unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
    // A huge exponent whose result fits: the axial part of g's translation is small.
    let far = g.pow(1e308).unwrap();
    assert!(far.translation().iter().all(|v| v.is_finite()));
}

#[test]
fn interpolate_follows_the_screw() {
    let a = transform([1.0, 2.0, 3.0], [0.1, 0.2, 0.3, 0.9]);
    let b = transform([-2.0, 0.5, 4.0], [-0.3, 0.1, 0.5, 0.7]);
    assert_eq!(a.interpolate(&b, 0.0).unwrap(), a);
    assert_eq!(a.interpolate(&b, 1.0).unwrap(), b);
    // a · (a⁻¹ b)ᵗ, extrapolating outside [0, 1]
    let relative = a.inverse().unwrap().compose(&b).unwrap();
    for t in [-1.0, -0.3, 0.25, 0.5, 0.9, 2.0, 3.5] {
        let expected = a.compose(&relative.pow(t).unwrap()).unwrap();
        assert!(a
            .interpolate(&b, t)
            .unwrap()
            .equals(&expected, 1e-15, 1e-14)
            .unwrap());
    }
    assert!(a
        .interpolate(&b, 2.0)
        .unwrap()
        .equals(&b.compose(&relative).unwrap(), 1e-15, 1e-13)
        .unwrap());
    // Constant speed: equal steps in t are equal motions (the same relative transform).
    let steps: Vec<RigidTransform> = (0..=8)
        .map(|k| a.interpolate(&b, k as f64 / 8.0).unwrap())
        .collect();
    let first = steps[0].inverse().unwrap().compose(&steps[1]).unwrap();
    for w in steps.windows(2) {
        let step = w[0].inverse().unwrap().compose(&w[1]).unwrap();
        assert!(step.equals(&first, 1e-15, 1e-14).unwrap());
    }
    // A screw about z: half way is half the turn and half the rise (and the
    // rotation slerps).
    let b = RigidTransform::from_exp_coords([0.0, 0.0, 2.0, 0.0, 0.0, 6.0]).unwrap();
    let id = RigidTransform::identity();
    let mid = id.interpolate(&b, 0.5).unwrap();
    close(
        &mid.rotation().to_rotation_vector(),
        &[0.0, 0.0, 1.0],
        2e-16,
    );
    close(&mid.translation(), &[0.0, 0.0, 3.0], 1e-15);
    let slerped = Rotation::identity().slerp(&b.rotation(), 0.5).unwrap();
    assert!(mid.rotation().equals(&slerped, 2e-16).unwrap());
    for bad in [f64::NAN, f64::INFINITY] {
        let e = id.interpolate(&b, bad).unwrap_err();
        assert_eq!(e.code(), "non-finite");
        assert!(e.to_string().starts_with("t is "), "{e}");
    }
    let e = id.interpolate(&b, 1e308).unwrap_err();
    assert!(matches!(e, Error::Overflow { .. }), "{e:?}");
}

// ---- equals, errors, display ------------------------------------------------

#[test]
fn equals_uses_both_tolerances() {
    let a = transform([1.0, 2.0, 3.0], [0.1, 0.2, 0.3, 0.9]);
    let turned =
        RigidTransform::from_rotation(Rotation::from_rotation_vector([0.0, 0.0, 1e-9]).unwrap());
    let b = turned.compose(&a).unwrap();
    assert!(a.equals(&a, 0.0, 0.0).unwrap());
    assert!(!a.equals(&b, 1e-10, 1.0).unwrap());
    assert!(a.equals(&b, 2e-9, 1e-8).unwrap());
    assert!(!a.equals(&b, 2e-9, 1e-10).unwrap()); // the rotation moved the translation too
    let moved = RigidTransform::from_components([1.0, 2.0, 3.0 + 5e-13], a.rotation()).unwrap();
    assert!(a
        .equals(&moved, 0.0, DEFAULT_TRANSLATION_TOLERANCE)
        .unwrap());
    assert!(!a.equals(&moved, DEFAULT_EQUALS_TOLERANCE, 4e-13).unwrap());
    // Translations whose difference overflows are not equal (no error).
    let far = RigidTransform::from_translation([f64::MAX, 0.0, 0.0]).unwrap();
    let other = RigidTransform::from_translation([-f64::MAX, 0.0, 0.0]).unwrap();
    assert!(!far.equals(&other, 0.0, f64::MAX).unwrap());
    for (bad, name) in [(-1.0, "rotationTolerance"), (f64::NAN, "rotationTolerance")] {
        let e = a.equals(&a, bad, 0.0).unwrap_err();
        assert!(
            matches!(e, Error::InvalidNamedTolerance { argument, .. } if argument == name),
            "{e:?}"
        );
        assert_eq!(
            (e.class(), e.code()),
            (ErrorClass::Range, "invalid-tolerance")
        );
    }
    let e = a.equals(&a, 0.0, f64::INFINITY).unwrap_err();
    assert_eq!(
        e,
        Error::InvalidNamedTolerance {
            argument: "translationTolerance",
            value: f64::INFINITY
        }
    );
    assert_eq!(
        e.to_string(),
        "translationTolerance is Infinity; give a finite number >= 0"
    );
}

#[test]
fn display_writes_numbers_as_javascript_does() {
    let tf =
        RigidTransform::from_components([1.5, -2.0, 1e21], rotation_xyzw([1.0, 0.0, 0.0, 0.0]))
            .unwrap();
    assert_eq!(
        tf.to_string(),
        "RigidTransform(translation=[1.5, -2, 1e+21], rotation=Rotation(w=0, x=1, y=0, z=0))"
    );
}

#[test]
fn huge_translations_do_not_overflow_the_dual_quaternion() {
    let turn = Rotation::from_rotation_vector([0.3, -0.2, 0.9]).unwrap();
    let tf = RigidTransform::from_components([f64::MAX, -f64::MAX, f64::MAX], turn).unwrap();
    let dq = tf.to_dual_quaternion(XYZW);
    assert!(dq.iter().all(|v| v.is_finite()), "{dq:?}");
    // Reading it back doubles the dual part: within f64 here, or a typed overflow.
    match RigidTransform::from_dual_quaternion(dq, XYZW) {
        Ok(back) => assert!(back.translation().iter().all(|v| v.is_finite())),
        Err(e) => assert!(matches!(e, Error::Overflow { .. }), "{e:?}"),
    }
    let tf = RigidTransform::from_components([1e300, -2e300, 3e300], turn).unwrap();
    let back = RigidTransform::from_dual_quaternion(tf.to_dual_quaternion(WXYZ), WXYZ).unwrap();
    close(&back.translation(), &tf.translation(), 1e286);
}

#[test]
fn interpolation_is_the_same_screw_from_either_end() {
    let mut numbers = Numbers(13);
    for _ in 0..100 {
        let (a, b) = (numbers.transform(), numbers.transform());
        let t = numbers.next() * 2.0;
        let forward = a.interpolate(&b, t).unwrap();
        let backward = b.interpolate(&a, 1.0 - t).unwrap();
        // (unless the screw between them is a half turn, where the two ends
        // may pick different screws)
        if a.rotation().angle_to(&b.rotation()) < 3.0 {
            assert!(
                forward.equals(&backward, 1e-14, 1e-12).unwrap(),
                "{a:?} {b:?} {t}"
            );
        }
    }
}
