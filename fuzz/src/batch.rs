//! The batch kernels (`rotations::batch::*`, `rotations::sequence::*`,
//! `transform_points` included) fed
//! the fuzzer's bytes reinterpreted as `f64` or `f32`, against the scalar API
//! element by element: the same success or failure (and the index of the
//! first bad element), the same rotations, the output conventions, and no
//! non-finite number out.

use rotations::batch::{self, ConvertOptions, Element, Format};
use rotations::sequence::{make_quaternions_continuous, unwrap_euler_angles};
use rotations::{
    AngleUnit, Error, EulerSequence, MatrixLayout, MatrixOptions, QuaternionOrder, Rotation,
    DEFAULT_MATRIX_TOLERANCE,
};
use std::f64::consts::PI;

use crate::check::*;
use crate::Input;

/// Every format: 8 named ones, the 24 Euler sequences, the two 4×4 ones
/// and the other transform formats.
pub fn formats() -> Vec<Format> {
    let mut all = vec![
        Format::Quaternion(QuaternionOrder::Xyzw),
        Format::Quaternion(QuaternionOrder::Wxyz),
        Format::Matrix(MatrixLayout::RowMajor),
        Format::Matrix(MatrixLayout::ColumnMajor),
        Format::RotationVector,
        Format::AxisAngle,
        Format::ModifiedRodrigues,
        Format::Rodrigues,
    ];
    all.extend(EulerSequence::ALL.map(Format::Euler));
    all.extend([
        Format::Matrix4(MatrixLayout::RowMajor),
        Format::Matrix4(MatrixLayout::ColumnMajor),
        Format::DualQuaternion(QuaternionOrder::Xyzw),
        Format::DualQuaternion(QuaternionOrder::Wxyz),
        Format::ExpCoords,
        Format::TranslationQuaternion,
    ]);
    all
}

/// The indices of a 4×4 matrix's last row among its 16 numbers.
fn last_row(layout: MatrixLayout) -> [usize; 4] {
    match layout {
        MatrixLayout::RowMajor => [12, 13, 14, 15],
        MatrixLayout::ColumnMajor => [3, 7, 11, 15],
    }
}

/// The element type under test, with how closely its outputs can match.
pub trait Number: Element + std::fmt::Debug + PartialEq {
    /// Rotation error allowed between a batch output and the scalar result (rad).
    const ANGLE: f64;
    /// Relative error allowed per rotated vector component.
    const RELATIVE: f64;
    const MAX: f64;
    fn decode(bytes: &[u8]) -> Vec<Self>;
}

impl Number for f64 {
    const ANGLE: f64 = 1e-14;
    const RELATIVE: f64 = 2e-15;
    const MAX: f64 = f64::MAX;
    fn decode(bytes: &[u8]) -> Vec<f64> {
        crate::as_f64s(bytes)
    }
}

impl Number for f32 {
    // One rounding to f32 of each output number (≈ 6e-8 relative), seen
    // through up to three Euler angles of up to 180°.
    const ANGLE: f64 = 2e-6;
    const RELATIVE: f64 = 2e-7;
    const MAX: f64 = f32::MAX as f64;
    fn decode(bytes: &[u8]) -> Vec<f32> {
        crate::as_f32s(bytes)
    }
}

fn widen<T: Element>(values: &[T]) -> Vec<f64> {
    values.iter().map(|v| v.to_f64()).collect()
}

/// Options for reading an output back: matrices rounded to f32 are accepted.
fn read_back(options: &ConvertOptions) -> ConvertOptions {
    ConvertOptions {
        unit: options.unit,
        matrix: MatrixOptions {
            orthonormalize: true,
            tolerance: 0.0,
        },
    }
}

/// The output conventions of one element in `format`.
fn check_convention(
    format: Format,
    values: &[f64],
    options: &ConvertOptions,
    slack: f64,
    what: &str,
) {
    assert!(all_finite(values), "{what}: non-finite output {values:?}");
    let half_turn = match options.unit {
        AngleUnit::Radians => PI,
        AngleUnit::Degrees => 180.0,
    } * (1.0 + slack);
    match format {
        Format::Quaternion(order) => {
            let w = match order {
                QuaternionOrder::Xyzw => values[3],
                QuaternionOrder::Wxyz => values[0],
            };
            assert!(
                w >= 0.0,
                "{what}: quaternion not canonical (w < 0): {values:?}"
            );
        }
        Format::Matrix(_) => {
            assert!(
                max_abs(values) <= 1.0 + slack,
                "{what}: matrix entry beyond 1: {values:?}"
            );
        }
        Format::RotationVector => {
            assert!(
                norm(values) <= half_turn,
                "{what}: rotation vector longer than a half turn: {values:?}"
            );
        }
        Format::AxisAngle => {
            assert!(
                (0.0..=half_turn).contains(&values[3]),
                "{what}: angle outside [0, π]: {values:?}"
            );
        }
        Format::Euler(sequence) => {
            assert!(
                values.iter().all(|a| a.abs() <= half_turn),
                "{what}: {sequence} angle outside [-π, π]: {values:?}"
            );
        }
        Format::ModifiedRodrigues => {
            assert!(
                norm(values) <= 1.0 + slack,
                "{what}: modified Rodrigues parameters longer than 1: {values:?}"
            );
        }
        Format::Rodrigues => {} // any finite vector
        Format::Matrix4(layout) => {
            let last = last_row(layout).map(|k| values[k]);
            assert_eq!(last, [0.0, 0.0, 0.0, 1.0], "{what}: 4×4 last row");
            let translation = match layout {
                MatrixLayout::RowMajor => [values[3], values[7], values[11]],
                MatrixLayout::ColumnMajor => [values[12], values[13], values[14]],
            };
            assert_eq!(translation, [0.0; 3], "{what}: 4×4 translation");
            assert!(
                max_abs(values) <= 1.0 + slack,
                "{what}: 4×4 entry beyond 1: {values:?}"
            );
        }
        // From a rotation format: translation 0.
        Format::DualQuaternion(order) => {
            let w = match order {
                QuaternionOrder::Xyzw => values[3],
                QuaternionOrder::Wxyz => values[0],
            };
            assert!(w >= 0.0, "{what}: real part not canonical: {values:?}");
            assert_eq!(values[4..], [0.0; 4], "{what}: dual part of no translation");
        }
        Format::ExpCoords => {
            assert!(
                norm(&values[..3]) <= PI * (1.0 + slack),
                "{what}: rotation vector longer than a half turn: {values:?}"
            );
            assert_eq!(values[3..], [0.0; 3], "{what}: exp coords of no translation");
        }
        Format::TranslationQuaternion => {
            assert_eq!(values[..3], [0.0; 3], "{what}: translation");
            assert!(values[6] >= 0.0, "{what}: quaternion not canonical: {values:?}");
        }
    }
}

/// What the scalar API says about element `i`.
type Scalar = Result<Rotation, Error>;

fn first_failure(results: &[Scalar]) -> Option<(usize, &Error)> {
    results
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().err().map(|e| (i, e)))
}

/// A batch error must be the scalar error of the first bad element.
fn check_batch_error(e: &Error, expected: Option<(usize, &Error)>, what: &str) {
    check_error(e);
    let (index, scalar) = expected
        .unwrap_or_else(|| panic!("{what}: the batch failed ({e}) but every element is valid"));
    assert_eq!(
        e.index(),
        Some(index),
        "{what}: error {e} names element {:?}, the first bad one is {index} ({scalar})",
        e.index()
    );
    assert_eq!(
        e.code(),
        scalar.code(),
        "{what}: error {e} vs the scalar error {scalar}"
    );
}

pub fn run<T: Number>(data: &[u8]) {
    let mut input = Input::new(data);
    let op = input.byte();
    let formats = formats();
    let from = formats[input.byte() as usize % formats.len()];
    let to = formats[input.byte() as usize % formats.len()];
    let options = ConvertOptions {
        unit: if input.bool() {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        matrix: MatrixOptions {
            orthonormalize: input.bool(),
            tolerance: match input.byte() % 4 {
                0 => DEFAULT_MATRIX_TOLERANCE,
                1 => f64::from_bits(input.u64()),
                2 => 0.0,
                _ => 1e-3,
            },
        },
    };
    let t = match input.byte() % 4 {
        0 => f64::from_bits(input.u64()),
        1 => f64::from(input.byte()) / 255.0,
        2 => crate::SPECIAL[input.byte() as usize % crate::SPECIAL.len()],
        _ => 0.5,
    };
    let split = input.byte();
    let mut values: Vec<T> = T::decode(input.rest());
    // Half the time 4×4 input gets the affine last row (0, 0, 0, 1), which
    // raw bytes almost never give.
    if let (true, Format::Matrix4(layout)) = (op >= 128, from) {
        for chunk in values.chunks_exact_mut(16) {
            for (k, v) in last_row(layout).into_iter().zip([0.0, 0.0, 0.0, 1.0]) {
                chunk[k] = T::from_f64(v);
            }
        }
    }
    let cut = if values.is_empty() {
        0
    } else {
        split as usize % (values.len() + 1)
    };
    let (a, b) = values.split_at(cut);

    match op % 8 {
        0 => convert::<T>(&values, from, to, &options, None),
        1 => convert::<T>(&values, from, to, &options, Some(split as usize % 5)),
        2 => pairwise::<T>(
            a,
            b,
            4,
            "compose_quaternions",
            |ra, rb, _| Ok(wxyz(&ra.compose(rb))),
            |a, b| batch::compose_quaternions(a, b),
        ),
        3 => rotate::<T>(a, b),
        4 if !t.is_finite() => {
            let e = batch::slerp_quaternions(a, b, t)
                .expect_err("slerp_quaternions with a non-finite t");
            check_error(&e);
            assert_eq!(e.index(), None, "a bad t is not an element's error");
        }
        4 => pairwise::<T>(
            a,
            b,
            4,
            "slerp_quaternions",
            |ra, rb, _| ra.slerp(rb, t).map(|r| wxyz(&r)),
            |a, b| batch::slerp_quaternions(a, b, t),
        ),
        5 => continuous(&widen(&values)),
        6 => unwrap(&widen(&values), options.unit),
        _ => {
            let layout = if (op / 8) % 2 == 0 {
                MatrixLayout::RowMajor
            } else {
                MatrixLayout::ColumnMajor
            };
            let mut matrices = a.to_vec();
            if op >= 128 {
                for chunk in matrices.chunks_exact_mut(16) {
                    for (k, v) in last_row(layout).into_iter().zip([0.0, 0.0, 0.0, 1.0]) {
                        chunk[k] = T::from_f64(v);
                    }
                }
            }
            transform_points::<T>(&matrices, b, layout)
        }
    }
}

fn convert<T: Number>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    wrong_output: Option<usize>,
) {
    let what = format!("convert {} → {}", from.name(), to.name());
    let (si, so) = (from.stride(), to.stride());
    let wide = widen(input);
    if input.len() % si != 0 {
        let e = batch::convert(input, from, to, options).expect_err(&what);
        check_error(&e);
        return;
    }
    let n = input.len() / si;
    if from.is_transform() && to.is_transform() {
        return convert_transforms::<T>(input, from, to, options, &what);
    }
    // Each element read, then written (only "rodrigues" can fail to write:
    // a half turn), and its numbers within T's range.
    let scalar: Vec<Scalar> = wide
        .chunks(si)
        .map(|c| {
            let r = from.read(c, options)?;
            let mut written = [0.0; 16];
            to.write(&r, options, &mut written[..so])?;
            if written[..so].iter().any(|v| !T::from_f64(*v).is_finite()) {
                return Err(Error::Float32Overflow { argument: "result" });
            }
            Ok(r)
        })
        .collect();
    let result = match wrong_output {
        None => batch::convert(input, from, to, options),
        Some(extra) => {
            // convert_into with an output of the right or a wrong length.
            let len = if extra == 0 { n * so } else { n * so + extra };
            let mut out = vec![T::from_f64(0.0); len];
            let r = batch::convert_into(input, from, to, options, &mut out);
            if len != n * so {
                let e = r.expect_err("convert_into accepted an output of the wrong length");
                check_error(&e);
                return;
            }
            r.map(|()| out)
        }
    };
    match result {
        Ok(out) => {
            assert!(
                first_failure(&scalar).is_none(),
                "{what}: accepted element {:?}",
                first_failure(&scalar)
            );
            assert_eq!(out.len(), n * so, "{what}: output length");
            let back_options = read_back(options);
            for (i, (chunk, truth)) in out.chunks(so).zip(&scalar).enumerate() {
                let truth = truth.as_ref().unwrap();
                let values = widen(chunk);
                let label = format!("{what}, element {i}");
                check_convention(to, &values, options, 4.0 * T::ANGLE, &label);
                let got = to.read(&values, &back_options).unwrap_or_else(|e| {
                    panic!("{label}: the output {values:?} does not read back: {e}")
                });
                let error = angle_between(&got, truth);
                assert!(
                    error <= T::ANGLE,
                    "{label}: {error:e} rad from the scalar result; input {:?}, output {values:?}",
                    &wide[i * si..(i + 1) * si]
                );
            }
        }
        Err(e) => check_batch_error(&e, first_failure(&scalar), &what),
    }
}

/// Element counts of a pairwise operation: equal, or one side a single element.
fn paired(na: usize, nb: usize) -> Option<usize> {
    if na == nb || nb == 1 {
        Some(na)
    } else if na == 1 {
        Some(nb)
    } else {
        None
    }
}

fn quaternions_of(values: &[f64]) -> Vec<Scalar> {
    values
        .chunks(4)
        .map(|c| Rotation::from_quaternion_array([c[0], c[1], c[2], c[3]], QuaternionOrder::Xyzw))
        .collect()
}

/// A kernel over two x,y,z,w quaternion arrays against its scalar form.
fn pairwise<T: Number>(
    a: &[T],
    b: &[T],
    _stride: usize,
    what: &str,
    scalar_op: impl Fn(&Rotation, &Rotation, usize) -> Result<Q, Error>,
    kernel: impl Fn(&[T], &[T]) -> Result<Vec<T>, Error>,
) {
    let result = kernel(a, b);
    if a.len() % 4 != 0 || b.len() % 4 != 0 {
        check_error(&result.expect_err(what));
        return;
    }
    let (qa, qb) = (quaternions_of(&widen(a)), quaternions_of(&widen(b)));
    let Some(n) = paired(qa.len(), qb.len()) else {
        check_error(&result.expect_err(what));
        return;
    };
    let pick = |side: &[Scalar], i: usize| side[if side.len() == 1 { 0 } else { i }].clone();
    let scalar: Vec<Result<Q, Error>> = (0..n)
        .map(|i| {
            let ra = pick(&qa, i)?;
            let rb = pick(&qb, i)?;
            scalar_op(&ra, &rb, i)
        })
        .collect();
    let first = scalar
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().err().map(|e| (i, e)));
    match result {
        Ok(out) => {
            assert!(first.is_none(), "{what}: accepted a bad element {first:?}");
            assert_eq!(out.len(), 4 * n);
            for (i, (chunk, truth)) in out.chunks(4).zip(&scalar).enumerate() {
                let v = widen(chunk);
                let label = format!("{what}, element {i}");
                assert!(all_finite(&v), "{label}: non-finite output {v:?}");
                assert!(v[3] >= 0.0, "{label}: not canonical (w < 0): {v:?}");
                let got = [v[3], v[0], v[1], v[2]];
                let error = geodesic(got, *truth.as_ref().unwrap());
                assert!(
                    error <= T::ANGLE,
                    "{label}: {error:e} rad from the scalar result"
                );
            }
        }
        Err(e) => check_batch_error(&e, first, what),
    }
}

fn rotate<T: Number>(q: &[T], v: &[T]) {
    let what = "rotate_vectors";
    let result = batch::rotate_vectors(q, v);
    if q.len() % 4 != 0 || v.len() % 3 != 0 {
        check_error(&result.expect_err(what));
        return;
    }
    let rotations = quaternions_of(&widen(q));
    let vectors: Vec<[f64; 3]> = widen(v).chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    let Some(n) = paired(rotations.len(), vectors.len()) else {
        check_error(&result.expect_err(what));
        return;
    };
    let scalar: Vec<Result<[f64; 3], Error>> = (0..n)
        .map(|i| {
            let r = rotations[if rotations.len() == 1 { 0 } else { i }].clone()?;
            let rotated = r.apply(vectors[if vectors.len() == 1 { 0 } else { i }])?;
            // A result beyond the range of T (f32) is an Overflow error of that element.
            if rotated
                .iter()
                .any(|x| T::from_f64(*x).to_f64().is_infinite())
            {
                return Err(Error::Overflow { argument: "result" });
            }
            Ok(rotated)
        })
        .collect();
    let first = scalar
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().err().map(|e| (i, e)));
    match result {
        Ok(out) => {
            assert!(first.is_none(), "{what}: accepted a bad element {first:?}");
            for (i, (chunk, truth)) in out.chunks(3).zip(&scalar).enumerate() {
                let got = widen(chunk);
                let truth = truth.as_ref().unwrap();
                let label = format!("{what}, element {i}");
                assert!(
                    all_finite(&got),
                    "{label}: non-finite output {got:?} for {truth:?}"
                );
                let size = norm(truth);
                for k in 0..3 {
                    let slack = T::RELATIVE * size + 2.0 * f64::from(f32::from_bits(1));
                    assert!(
                        (got[k] - truth[k]).abs() <= slack,
                        "{label}: {got:?} vs the scalar {truth:?}"
                    );
                }
            }
        }
        Err(e) => check_batch_error(&e, first, what),
    }
}

/// `make_quaternions_continuous`: the same rotations, no sign flips between neighbours.
fn continuous(values: &[f64]) {
    let mut out = values.to_vec();
    match make_quaternions_continuous(&mut out) {
        Ok(()) => {
            assert!(
                values.len() % 4 == 0 && all_finite(values),
                "accepted {values:?}"
            );
            for (i, (before, after)) in values.chunks(4).zip(out.chunks(4)).enumerate() {
                let same = before == after;
                let negated = before.iter().zip(after).all(|(x, y)| *y == -*x);
                assert!(
                    same || negated,
                    "quaternion {i} changed beyond a sign: {before:?} → {after:?}"
                );
                if i == 0 {
                    assert!(same, "the first quaternion changed");
                }
            }
            for (i, pair) in out.chunks(4).collect::<Vec<_>>().windows(2).enumerate() {
                let (Some(p), Some(c)) = (
                    unit([pair[0][0], pair[0][1], pair[0][2], pair[0][3]]),
                    unit([pair[1][0], pair[1][1], pair[1][2], pair[1][3]]),
                ) else {
                    continue;
                };
                let d = dot(p, c);
                assert!(
                    d >= -1e-12,
                    "quaternions {i} and {} still flip sign (unit dot {d:e}): {pair:?}",
                    i + 1
                );
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(
                values.len() % 4 != 0 || !all_finite(values),
                "refused {values:?}: {e}"
            );
        }
    }
}

/// `unwrap_euler_angles`: whole turns added, no jumps over half a turn, finite.
fn unwrap(values: &[f64], unit: AngleUnit) {
    let turn = match unit {
        AngleUnit::Radians => 2.0 * PI,
        AngleUnit::Degrees => 360.0,
    };
    let mut out = values.to_vec();
    match unwrap_euler_angles(&mut out, unit) {
        Ok(()) => {
            assert!(
                values.len() % 3 == 0 && all_finite(values),
                "accepted {values:?}"
            );
            assert_eq!(
                out[..values.len().min(3)],
                values[..values.len().min(3)],
                "the first frame changed"
            );
            assert!(
                all_finite(&out),
                "unwrap_euler_angles gave {out:?} for {values:?}"
            );
            if max_abs(values) < 1e12 {
                for (i, (a, b)) in values.iter().zip(&out).enumerate() {
                    let turns = (b - a) / turn;
                    let rounding = 1e-9 + 8.0 * f64::EPSILON * (a.abs() + b.abs()) / turn;
                    assert!(
                        (turns - turns.round()).abs() <= rounding,
                        "angle {i} moved by {turns} turns"
                    );
                }
                for w in out.chunks(3).collect::<Vec<_>>().windows(2) {
                    for k in 0..3 {
                        assert!(
                            (w[1][k] - w[0][k]).abs() <= 0.5 * turn * (1.0 + 1e-9),
                            "a jump is left: {w:?}"
                        );
                    }
                }
            }
        }
        Err(e) => {
            check_error(&e);
            // Refused: a wrong length or a non-finite angle, or (documented on
            // unwrap_euler_angles) a jump between frames beyond f64 — only possible
            // when an angle is above half of f64::MAX, where whole turns are meaningless.
            assert!(
                values.len() % 3 != 0
                    || !all_finite(values)
                    || (max_abs(values) > 0.5 * f64::MAX
                        && e.to_string().contains("unwrapped angle overflows")),
                "refused {values:?}: {e}"
            );
        }
    }
}

/// What one element of `transform_points` must give: its result in `f64`
/// (three.js's order of operations), or the code of its error.
fn transformed_point(m: &[f64], p: &[f64], layout: MatrixLayout, max: f64) -> Result<[f64; 3], &'static str> {
    let at = |r: usize, c: usize| match layout {
        MatrixLayout::RowMajor => m[4 * r + c],
        MatrixLayout::ColumnMajor => m[4 * c + r],
    };
    if !all_finite(m) {
        return Err("non-finite");
    }
    if [at(3, 0), at(3, 1), at(3, 2), at(3, 3)] != [0.0, 0.0, 0.0, 1.0] {
        return Err("not-affine");
    }
    if !all_finite(p) {
        return Err("non-finite");
    }
    let out: [f64; 3] =
        std::array::from_fn(|r| at(r, 0) * p[0] + at(r, 1) * p[1] + at(r, 2) * p[2] + at(r, 3));
    // (Rounded to T: beyond T's range is an overflow.)
    if out.iter().any(|v| !(v.abs() <= max) || !v.is_finite()) {
        return Err("overflow");
    }
    Ok(out)
}

/// `transform_points` against the element-wise formula: the same results
/// to the bit (rounded once to T), the first bad element's error.
fn transform_points<T: Number>(m: &[T], p: &[T], layout: MatrixLayout) {
    let what = format!("transform_points ({layout:?})");
    let result = batch::transform_points(m, p, layout);
    if m.len() % 16 != 0 || p.len() % 3 != 0 {
        let e = result.expect_err(&what);
        check_error(&e);
        assert_eq!(e.code(), "wrong-length", "{what}: {e}");
        return;
    }
    let (wm, wp) = (widen(m), widen(p));
    let (nm, np) = (m.len() / 16, p.len() / 3);
    let Some(n) = paired(nm, np) else {
        let e = result.expect_err(&what);
        assert_eq!(e.code(), "length-mismatch", "{what}: {e}");
        return;
    };
    let pick = |values: &'_ [f64], count: usize, stride: usize, i: usize| {
        let k = if count == 1 { 0 } else { i };
        values[k * stride..(k + 1) * stride].to_vec()
    };
    // One matrix for all: its own error is element 0's, points or not.
    let single_matrix_error = if nm == 1 && np != 1 {
        transformed_point(&wm, &[0.0; 3], layout, f64::MAX).err().filter(|c| *c != "overflow")
    } else {
        None
    };
    let scalar: Vec<Result<[f64; 3], &'static str>> = (0..n)
        .map(|i| {
            let r = transformed_point(&pick(&wm, nm, 16, i), &pick(&wp, np, 3, i), layout, f64::MAX)?;
            if r.iter().any(|v| !T::from_f64(*v).is_finite()) {
                return Err("overflow");
            }
            Ok(r)
        })
        .collect();
    let first = match single_matrix_error {
        Some(code) => Some((0, code)),
        None => scalar.iter().enumerate().find_map(|(i, r)| r.err().map(|c| (i, c))),
    };
    match result {
        Ok(out) => {
            assert!(first.is_none(), "{what}: accepted a bad element {first:?}");
            assert_eq!(out.len(), 3 * n, "{what}: output length");
            for (i, (chunk, truth)) in out.chunks(3).zip(&scalar).enumerate() {
                let truth = truth.unwrap().map(T::from_f64);
                assert_eq!(chunk, &truth[..], "{what}, element {i}: not the formula's result");
            }
        }
        Err(e) => {
            check_error(&e);
            let (index, code) = first.unwrap_or_else(|| panic!("{what}: refused valid input: {e}"));
            assert_eq!(e.index(), Some(index), "{what}: {e} names the wrong element (first bad: {index}, {code})");
            assert_eq!(e.code(), code, "{what}: {e}");
        }
    }
}

/// `convert` between two transform formats: each element is the object
/// API's (`Format::read_transform`, then `write_transform`), rounded once to
/// T, translation kept; a bad element is the first the object API refuses.
fn convert_transforms<T: Number>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    what: &str,
) {
    let (si, so) = (from.stride(), to.stride());
    let wide = widen(input);
    let scalar: Vec<Result<Vec<T>, Error>> = wide
        .chunks(si)
        .map(|c| {
            let tf = from.read_transform(c, options)?;
            let mut written = vec![0.0; so];
            to.write_transform(&tf, options, &mut written)?;
            let narrow: Vec<T> = written.iter().map(|v| T::from_f64(*v)).collect();
            if narrow.iter().any(|v| !v.is_finite()) {
                return Err(Error::Float32Overflow { argument: "result" });
            }
            Ok(narrow)
        })
        .collect();
    let first = scalar
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().err().map(|e| (i, e)));
    match batch::convert(input, from, to, options) {
        Ok(out) => {
            assert!(first.is_none(), "{what}: accepted element {first:?}");
            assert_eq!(out.len(), scalar.len() * so, "{what}: output length");
            for (i, (chunk, truth)) in out.chunks(so).zip(&scalar).enumerate() {
                let truth = truth.as_ref().unwrap();
                assert_eq!(chunk, &truth[..], "{what}, element {i}: not the object API's numbers");
                assert!(all_finite(&widen(chunk)), "{what}, element {i}: non-finite output");
            }
        }
        Err(e) => check_batch_error(&e, first, what),
    }
}
