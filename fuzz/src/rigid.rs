//! Rigid transforms (`RigidTransform`, issue 15): every constructor with
//! hostile numbers (raw bit patterns, the specials, huge and tiny), with an
//! oracle for when it must fail and, for every transform it gives, the checks
//! of [`check_transform`]: a finite translation and a unit canonical
//! rotation, every output finite, and the round trips through the 4×4
//! matrix, the dual quaternion and the exp coords back within tolerance;
//! then compose / inverse / apply / pow / interpolate / equals with fuzzed
//! arguments (no panic, every `Ok` a valid transform, every `Err` a message).

use rotations::{MatrixLayout, MatrixOptions, QuaternionOrder, RigidTransform, Rotation};

use crate::check::*;
use crate::Input;

type V3 = [f64; 3];

fn finite3(v: V3) -> bool {
    all_finite(&v)
}

/// A rotation from the fuzzer: a fuzzed quaternion, or the identity when it
/// is refused.
fn rotation(input: &mut Input) -> Rotation {
    let q: [f64; 4] = input.numbers();
    Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw).unwrap_or_default()
}

fn order(input: &mut Input) -> QuaternionOrder {
    if input.bool() {
        QuaternionOrder::Xyzw
    } else {
        QuaternionOrder::Wxyz
    }
}

fn layout(input: &mut Input) -> MatrixLayout {
    if input.bool() {
        MatrixLayout::RowMajor
    } else {
        MatrixLayout::ColumnMajor
    }
}

/// `|a − b|∞` within `relative` of the larger translation, or `absolute`.
fn near(a: V3, b: V3, relative: f64, absolute: f64) -> bool {
    let scale = max_abs(&a).max(max_abs(&b));
    (0..3).all(|k| (a[k] - b[k]).abs() <= relative * scale + absolute)
}

/// The checks every transform gets.
pub fn check_transform(tf: &RigidTransform, what: &str) {
    let t = tf.translation();
    assert!(finite3(t), "{what}: non-finite translation {t:?}");
    let r = tf.rotation();
    check_unit(&r, what);
    let _ = tf.to_string();
    let copy = *tf;
    assert_eq!(copy, *tf);

    // 4×4: finite, affine, the parts as given; read back within rounding.
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let m = tf.to_matrix4(layout);
        assert!(all_finite(&m), "{what}: to_matrix4 {m:?}");
        let back = RigidTransform::from_matrix4(&m, layout, MatrixOptions::default())
            .unwrap_or_else(|e| panic!("{what}: from_matrix4(to_matrix4) refused: {e}"));
        assert_eq!(back.translation(), t, "{what}: 4×4 translation");
        assert!(
            angle_between(&back.rotation(), &r) <= 1e-15,
            "{what}: 4×4 round trip"
        );
    }
    let rows = tf.to_matrix4_rows();
    assert_eq!(rows[3], [0.0, 0.0, 0.0, 1.0], "{what}: last row");

    // Dual quaternion: finite, canonical real part; back within rounding
    // (or an overflow, for translations near f64::MAX).
    let dq = tf.to_dual_quaternion(QuaternionOrder::Xyzw);
    assert!(all_finite(&dq), "{what}: to_dual_quaternion {dq:?}");
    assert!(dq[3] >= 0.0, "{what}: real part w < 0: {dq:?}");
    let wxyz = tf.to_dual_quaternion(QuaternionOrder::Wxyz);
    assert_eq!(
        wxyz,
        [dq[3], dq[0], dq[1], dq[2], dq[7], dq[4], dq[5], dq[6]]
    );
    match RigidTransform::from_dual_quaternion(dq, QuaternionOrder::Xyzw) {
        Ok(back) => {
            check_basic(&back, what);
            assert!(
                angle_between(&back.rotation(), &r) <= 1e-15,
                "{what}: dual quaternion rotation round trip"
            );
            assert!(
                near(back.translation(), t, 1e-14, 1e-300),
                "{what}: dual quaternion translation {:?} vs {t:?}",
                back.translation()
            );
        }
        Err(e) => {
            check_error(&e);
            assert!(
                max_abs(&t) > 1e307,
                "{what}: from_dual_quaternion(to_dual_quaternion) refused: {e}"
            );
        }
    }

    // Exp coords: the log (or an overflow for huge translations), finite,
    // and its exponential within tolerance.
    match tf.to_exp_coords() {
        Ok(v) => {
            assert!(all_finite(&v), "{what}: to_exp_coords {v:?}");
            assert!(
                norm(&v[..3]) <= std::f64::consts::PI + 1e-15,
                "{what}: angle > π: {v:?}"
            );
            match RigidTransform::from_exp_coords(v) {
                Ok(back) => {
                    check_basic(&back, what);
                    assert!(
                        angle_between(&back.rotation(), &r) <= ROUND_TRIP,
                        "{what}: exp coords rotation round trip"
                    );
                    assert!(
                        near(back.translation(), t, 1e-13, 1e-300),
                        "{what}: exp coords translation {:?} vs {t:?} (log {v:?})",
                        back.translation()
                    );
                }
                Err(e) => {
                    check_error(&e);
                    assert!(
                        max_abs(&t) > 1e307,
                        "{what}: from_exp_coords(to_exp_coords) refused: {e}"
                    );
                }
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(max_abs(&t) > 1e307, "{what}: to_exp_coords refused: {e}");
        }
    }

    // Inverse: a · a⁻¹ is the identity (or an overflow for huge translations).
    match tf.inverse() {
        Ok(inverse) => {
            check_basic(&inverse, what);
            if let Ok(round) = tf.compose(&inverse) {
                assert!(
                    angle_between(&round.rotation(), &Rotation::identity()) <= 1e-15,
                    "{what}: a·a⁻¹ rotation"
                );
                let scale = max_abs(&t);
                assert!(
                    max_abs(&round.translation()) <= 1e-14 * scale + 1e-300,
                    "{what}: a·a⁻¹ translation {:?} (t = {t:?})",
                    round.translation()
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(max_abs(&t) > 1e307, "{what}: inverse refused: {e}");
        }
    }
}

/// A valid transform: finite translation, unit canonical rotation.
fn check_basic(tf: &RigidTransform, what: &str) {
    assert!(finite3(tf.translation()), "{what}: non-finite translation");
    check_unit(&tf.rotation(), what);
}

/// One constructor, chosen and fed by the fuzzer.
fn construct(input: &mut Input) -> Option<RigidTransform> {
    let what;
    let result = match input.byte() % 7 {
        0 => {
            what = "from_translation";
            let t: V3 = input.numbers();
            let out = RigidTransform::from_translation(t);
            assert_eq!(out.is_ok(), finite3(t), "{what}({t:?}): {out:?}");
            if let Ok(tf) = &out {
                assert_eq!(tf.translation(), t);
            }
            out
        }
        1 => {
            what = "from_components";
            let t: V3 = input.numbers();
            let r = rotation(input);
            let out = RigidTransform::from_components(t, r);
            assert_eq!(out.is_ok(), finite3(t), "{what}({t:?}): {out:?}");
            if let Ok(tf) = &out {
                assert_eq!(tf.rotation().to_quaternion(), r.to_quaternion());
            }
            out
        }
        2 => {
            what = "from_rotation";
            let r = rotation(input);
            Ok(RigidTransform::from_rotation(r))
        }
        3 => {
            what = "from_matrix4";
            let mut m: [f64; 16] = std::array::from_fn(|_| input.number());
            if input.bool() {
                // A rigid (or scaled) matrix more often than not.
                let l = layout(input);
                let r = rotation(input);
                let t: V3 = [m[0], m[1], m[2]];
                let s = [m[3], m[4], m[5]].map(|x| if x.is_finite() && x > 0.0 { x } else { 1.0 });
                let rows = r.to_matrix4_rows(t);
                m = std::array::from_fn(|k| {
                    let (i, j) = match l {
                        MatrixLayout::RowMajor => (k / 4, k % 4),
                        MatrixLayout::ColumnMajor => (k % 4, k / 4),
                    };
                    if i < 3 && j < 3 {
                        rows[i][j] * s[j]
                    } else {
                        rows[i][j]
                    }
                });
                let options = MatrixOptions {
                    orthonormalize: input.bool(),
                    ..MatrixOptions::default()
                };
                let out = RigidTransform::from_matrix4(&m, l, options);
                if let Ok(tf) = &out {
                    let tm = read_translation(&m, l);
                    assert_eq!(tf.translation(), tm, "{what}: translation");
                }
                out
            } else {
                let l = layout(input);
                let options = MatrixOptions {
                    orthonormalize: input.bool(),
                    tolerance: input.number(),
                };
                let out = RigidTransform::from_matrix4(&m, l, options);
                if !all_finite(&m) {
                    assert!(out.is_err(), "{what}: accepted non-finite {m:?}");
                }
                let last: Vec<f64> = (0..4).map(|c| m[index(l, 3, c)]).collect();
                if last != [0.0, 0.0, 0.0, 1.0] {
                    assert!(out.is_err(), "{what}: accepted last row {last:?}");
                }
                if let Ok(tf) = &out {
                    assert_eq!(tf.translation(), read_translation(&m, l));
                    let reference = Rotation::from_matrix4(&m, l, options).unwrap();
                    assert_eq!(tf.rotation().to_quaternion(), reference.to_quaternion());
                }
                out
            }
        }
        4 => {
            what = "from_dual_quaternion";
            let o = order(input);
            let mut dq: [f64; 8] = std::array::from_fn(|_| input.number());
            if input.bool() {
                // A dual quaternion of a transform, scaled and skewed.
                let r = rotation(input);
                let t: V3 = [dq[0], dq[1], dq[2]].map(|x| if x.is_finite() { x } else { 0.0 });
                if let Ok(tf) = RigidTransform::from_components(t, r) {
                    let exact = tf.to_dual_quaternion(o);
                    let (s, skew) = (dq[3], dq[4]);
                    dq = exact;
                    if s.is_finite() && s != 0.0 {
                        dq = dq.map(|v| v * s);
                    }
                    if skew.is_finite() {
                        for k in 0..4 {
                            dq[k + 4] += skew * dq[k];
                        }
                    }
                }
            }
            let out = RigidTransform::from_dual_quaternion(dq, o);
            let real = [dq[0], dq[1], dq[2], dq[3]];
            if !all_finite(&dq) || real == [0.0; 4] {
                assert!(out.is_err(), "{what}: accepted {dq:?}");
            }
            out
        }
        _ => {
            what = "from_exp_coords";
            let v: [f64; 6] = std::array::from_fn(|_| input.number());
            let out = RigidTransform::from_exp_coords(v);
            if !all_finite(&v) {
                assert!(out.is_err(), "{what}: accepted {v:?}");
            }
            if let Ok(tf) = &out {
                // ω = 0: the translation is u; otherwise the rotation of ω.
                if v[..3] == [0.0; 3] {
                    assert_eq!(tf.translation(), [v[3], v[4], v[5]]);
                }
                if let Ok(r) = Rotation::from_rotation_vector([v[0], v[1], v[2]]) {
                    assert!(
                        angle_between(&tf.rotation(), &r) <= 1e-15,
                        "{what}: rotation"
                    );
                }
            }
            out
        }
    };
    match result {
        Ok(tf) => {
            check_transform(&tf, what);
            Some(tf)
        }
        Err(e) => {
            check_error(&e);
            None
        }
    }
}

fn index(layout: MatrixLayout, row: usize, column: usize) -> usize {
    match layout {
        MatrixLayout::RowMajor => 4 * row + column,
        MatrixLayout::ColumnMajor => 4 * column + row,
    }
}

fn read_translation(m: &[f64; 16], layout: MatrixLayout) -> V3 {
    [
        m[index(layout, 0, 3)],
        m[index(layout, 1, 3)],
        m[index(layout, 2, 3)],
    ]
}

/// Constructors, then the operations on what they gave.
pub fn run(data: &[u8]) {
    let mut input = Input::new(data);
    let Some(a) = construct(&mut input) else {
        return;
    };
    let b = construct(&mut input).unwrap_or_default();
    let point: V3 = input.numbers();
    let n = input.number();
    let (rotation_tolerance, translation_tolerance) = (input.number(), input.number());
    match a.apply(point) {
        Ok(p) => {
            assert!(finite3(p), "apply: {p:?}");
            let m = a.to_matrix4_rows();
            let reference: V3 = std::array::from_fn(|r| {
                ((m[r][0] * point[0] + m[r][1] * point[1]) + m[r][2] * point[2]) + m[r][3]
            });
            if all_finite(&reference) && max_abs(&point) < 1e300 && max_abs(&point) > 1e-290 {
                assert_eq!(p, reference, "apply vs the 4×4 matrix");
            }
        }
        Err(e) => {
            check_error(&e);
            if finite3(point) {
                let big = max_abs(&point).max(max_abs(&a.translation()));
                assert!(big > 1e307, "apply refused {point:?}: {e}");
            }
        }
    }
    match a.compose(&b) {
        Ok(ab) => check_basic(&ab, "compose"),
        Err(e) => check_error(&e),
    }
    match a.pow(n) {
        Ok(p) => {
            check_basic(&p, "pow");
            if n == 0.0 {
                assert_eq!(p, RigidTransform::identity());
            }
            if n == 1.0 {
                assert_eq!(p, a);
            }
        }
        Err(e) => {
            check_error(&e);
        }
    }
    match a.interpolate(&b, n) {
        Ok(p) => {
            check_basic(&p, "interpolate");
            if n == 0.0 {
                assert_eq!(p, a);
            }
            if n == 1.0 {
                assert_eq!(p, b);
            }
        }
        Err(e) => check_error(&e),
    }
    let valid = |x: f64| x.is_finite() && x >= 0.0;
    match a.equals(&b, rotation_tolerance, translation_tolerance) {
        Ok(_) => assert!(valid(rotation_tolerance) && valid(translation_tolerance)),
        Err(e) => {
            check_error(&e);
            assert!(!(valid(rotation_tolerance) && valid(translation_tolerance)));
        }
    }
    if valid(rotation_tolerance) && valid(translation_tolerance) {
        assert!(a
            .equals(&a, rotation_tolerance, translation_tolerance)
            .unwrap());
    }
}
