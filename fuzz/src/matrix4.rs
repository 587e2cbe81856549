//! The 4×4 transforms (`Rotation::from_matrix4*`, `to_matrix4*`) with an
//! independent oracle: when the constructor must fail, when it must succeed,
//! and what it must return (the rotation of an exact `T·R·S`, the nearest
//! rotation to the normalised columns or, with `orthonormalize`, to the whole
//! 3×3 part); the layouts agree and the translation is ignored. Called from
//! [`crate::rotation::run`] (one of its constructors) and from
//! [`crate::check::check_outputs`] (the `to_matrix4` round trip).

use rotations::{Error, MatrixLayout, MatrixOptions, Rotation};

use crate::check::*;
use crate::Input;

/// Rows of a 4×4 matrix.
type M4 = [[f64; 4]; 4];

fn flat4(m: &M4, layout: MatrixLayout) -> [f64; 16] {
    std::array::from_fn(|k| match layout {
        MatrixLayout::RowMajor => m[k / 4][k % 4],
        MatrixLayout::ColumnMajor => m[k % 4][k / 4],
    })
}

fn part3(m: &M4) -> M3 {
    std::array::from_fn(|r| std::array::from_fn(|c| m[r][c]))
}

/// The 3×3 part of `m` with unit columns (`None` when a column is zero or
/// not finite).
fn normalised_columns(a: &M3) -> Option<M3> {
    let columns: [[f64; 3]; 3] = [
        unit([a[0][0], a[1][0], a[2][0]])?,
        unit([a[0][1], a[1][1], a[2][1]])?,
        unit([a[0][2], a[1][2], a[2][2]])?,
    ];
    Some(std::array::from_fn(|r| {
        std::array::from_fn(|c| columns[c][r])
    }))
}

/// `max |cᵢ·cⱼ|` (i ≠ j) of the columns of `c`.
fn shear(c: &M3) -> f64 {
    let column = |j: usize| [c[0][j], c[1][j], c[2][j]];
    let d = |i: usize, j: usize| dot(column(i), column(j)).abs();
    d(0, 1).max(d(0, 2)).max(d(1, 2))
}

/// A 4×4 matrix from the fuzzer: 16 numbers as they come, the same with the
/// last row made `(0, 0, 0, 1)`, or an exact `T·R·S` of a fuzzed unit
/// quaternion, positive scales and a translation (then `Some(q)`).
fn matrix4(v: &[f64; 9], input: &mut Input) -> (M4, Option<Q>) {
    let mode = input.byte();
    let rest: [f64; 7] = input.numbers();
    let all: Vec<f64> = v.iter().chain(&rest).copied().collect();
    let mut m: M4 = std::array::from_fn(|r| std::array::from_fn(|c| all[4 * r + c]));
    match mode % 3 {
        0 => (m, None),
        1 => {
            m[3] = [0.0, 0.0, 0.0, 1.0];
            (m, None)
        }
        _ => {
            let Some(q) = unit([v[0], v[1], v[2], v[3]]) else {
                m[3] = [0.0, 0.0, 0.0, 1.0];
                return (m, None);
            };
            // Scales that keep every entry normal (no subnormal rounding).
            let s = [v[4], v[5], v[6]].map(|x| {
                let x = x.abs();
                if x.is_finite() && (1e-150..=1e150).contains(&x) {
                    x
                } else {
                    1.0
                }
            });
            let r = matrix_of(q);
            let mut out = [[0.0; 4]; 4];
            for i in 0..3 {
                for j in 0..3 {
                    out[i][j] = r[i][j] * s[j];
                }
                out[i][3] = [v[7], v[8], rest[0]][i];
            }
            out[3] = [0.0, 0.0, 0.0, 1.0];
            (out, Some(q))
        }
    }
}

/// `Rotation::from_matrix4` (fuzzed layout and options) of a fuzzed matrix,
/// checked against the oracle; returns its result for the common checks.
pub fn from_matrix4(
    v: &[f64; 9],
    input: &mut Input,
    layout: MatrixLayout,
    options: MatrixOptions,
) -> Result<Rotation, Error> {
    let (m, built) = matrix4(v, input);
    let values = flat4(&m, layout);
    let result = Rotation::from_matrix4(&values, layout, options);
    let rows = Rotation::from_matrix4_rows(&m, options);
    match (&result, &rows) {
        (Ok(a), Ok(b)) => assert_eq!(wxyz(a), wxyz(b), "from_matrix4: {layout:?} vs rows"),
        (Err(a), Err(b)) => assert_eq!(a.code(), b.code(), "from_matrix4: {layout:?} vs rows"),
        _ => panic!("from_matrix4: {layout:?} {result:?} vs rows {rows:?}; m = {m:?}"),
    }
    if let Err(e) = &result {
        check_error(e);
    }
    let all: Vec<f64> = m.iter().flatten().copied().collect();
    let tolerance_ok = options.tolerance.is_finite() && options.tolerance >= 0.0;
    let a = part3(&m);
    let must_fail = !tolerance_ok
        || !all_finite(&all)
        || m[3] != [0.0, 0.0, 0.0, 1.0]
        || normalised_columns(&a).is_none();
    if must_fail {
        assert!(
            result.is_err(),
            "from_matrix4 accepted {m:?} ({options:?}): {:?}",
            result.as_ref().map(wxyz)
        );
        return result;
    }
    // The translation is ignored: the same answer with any other.
    let mut moved = m;
    for row in moved.iter_mut().take(3) {
        row[3] = if row[3] == 0.0 { 1.5 } else { 0.0 };
    }
    let other = Rotation::from_matrix4_rows(&moved, options);
    match (&result, &other) {
        (Ok(a), Ok(b)) => assert_eq!(wxyz(a), wxyz(b), "from_matrix4: the translation counts"),
        (Err(a), Err(b)) => assert_eq!(a.code(), b.code(), "from_matrix4: the translation counts"),
        _ => panic!("from_matrix4: the translation decides: {result:?} vs {other:?}; m = {m:?}"),
    }
    let c = normalised_columns(&a).unwrap();
    let d = det(&c);
    if d < -1e-9 {
        assert!(result.is_err(), "from_matrix4 accepted a reflection {m:?}");
        return result;
    }
    if let Some(q) = built {
        // An exact T·R·S (to rounding): R, whatever the options.
        let r = result
            .as_ref()
            .unwrap_or_else(|e| panic!("from_matrix4 refused T·R·S {m:?} ({options:?}): {e}"));
        let error = geodesic(wxyz(r), q);
        assert!(
            error <= 2e-15,
            "from_matrix4: {error:e} rad from the R of T·R·S {m:?} (q = {q:?})"
        );
        return result;
    }
    if d <= 1e-9 {
        return result; // rounding decides the sign
    }
    let sheared = shear(&c);
    let within = sheared < options.tolerance * (1.0 - 1e-9);
    if options.orthonormalize || within {
        let r = result
            .as_ref()
            .unwrap_or_else(|e| panic!("from_matrix4 refused {m:?} ({options:?}): {e}"));
        // The nearest rotation to the whole part (orthonormalize) or to the
        // normalised columns; they agree when the shear is rounding.
        let target = if options.orthonormalize && sheared > 1e-12 {
            a
        } else {
            c
        };
        check_nearest4(r, &target);
    } else if sheared > options.tolerance * (1.0 + 1e-9) + 1e-14 {
        let e = result
            .as_ref()
            .expect_err("from_matrix4 accepted a shear beyond the tolerance");
        assert_eq!(e.code(), "not-orthogonal", "from_matrix4: {e}");
    }
    result
}

/// `r` maximises tr(Rᵀ M) among a few candidate rotations (scale-free).
fn check_nearest4(r: &Rotation, m: &M3) {
    let target = scaled(m);
    let found = matrix_of(wxyz(r));
    let score = trace_product(&found, &target);
    let mut candidates = vec![[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]];
    if let Some(g) = gram_schmidt(&target) {
        candidates.push(g);
    }
    // Gram-Schmidt of the transpose (the columns) too.
    let transpose: M3 = std::array::from_fn(|i| std::array::from_fn(|j| target[j][i]));
    if let Some(g) = gram_schmidt(&transpose) {
        candidates.push(std::array::from_fn(|i| std::array::from_fn(|j| g[j][i])));
    }
    for c in &candidates {
        let other = trace_product(c, &target);
        assert!(
            score >= other - 1e-12 * (1.0 + other.abs()),
            "from_matrix4: not the nearest rotation: tr(RᵀM) = {score:e} < {other:e} for {c:?}; M = {m:?}"
        );
    }
}

/// `to_matrix4` of a valid rotation: the rotation matrix, the translation in
/// the last column, the last row (0, 0, 0, 1), in both layouts, and back.
pub fn check_to_matrix4(r: &Rotation, what: &str) {
    let t = [1.5, -2.0, 1e6];
    let rows = r.to_matrix4_rows(t);
    let m = r.to_matrix();
    for i in 0..3 {
        assert_eq!(rows[i][..3], m[i], "{what}: to_matrix4 row {i}");
        assert_eq!(rows[i][3], t[i], "{what}: to_matrix4 translation");
    }
    assert_eq!(rows[3], [0.0, 0.0, 0.0, 1.0], "{what}: to_matrix4 last row");
    for layout in [MatrixLayout::RowMajor, MatrixLayout::ColumnMajor] {
        let values = r.to_matrix4(layout, t);
        assert_eq!(
            values,
            flat4(&rows, layout),
            "{what}: to_matrix4 {layout:?}"
        );
        let back = Rotation::from_matrix4(&values, layout, MatrixOptions::default())
            .unwrap_or_else(|e| panic!("{what}: from_matrix4(to_matrix4) {layout:?}: {e}"));
        let error = angle_between(r, &back);
        assert!(
            error <= ROUND_TRIP,
            "{what}: to_matrix4 round trip off by {error:e} rad"
        );
    }
}
