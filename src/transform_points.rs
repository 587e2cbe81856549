//! Points moved by 4×4 affine transforms, element by element: the loop of
//! [`batch::transform_points`](crate::batch::transform_points).
//!
//! A point `p` becomes `M[0..3][0..3]·p + M[0..3][3]`: the matrix is applied
//! as given (its scale and shear too), like three.js `Vector3.applyMatrix4`
//! and gl-matrix `vec3.transformMat4` for an affine matrix, in the same order
//! of operations (`((m₀₀x + m₀₁y) + m₀₂z) + m₀₃`), so the `f64` results are
//! theirs to the bit. A last row other than exactly `(0, 0, 0, 1)` (which
//! would make it a projection), a non-finite number and a result beyond the
//! element type's range are errors of the element ([`Error::AtIndex`]).
//!
//! Each element is checked after it is computed, without branches: any
//! non-finite entry of the 3×4 part or of the point makes the result
//! non-finite, so one test of the result and one of the last row find every
//! bad element; only then does the cold [`diagnose`] say what is wrong. The
//! arithmetic runs in pairs of lanes (`f64x2`, one SIMD instruction each in
//! the wasm build): a matrix's columns as `(m₀ⱼ, m₁ⱼ)`, `(m₂ⱼ, m₃ⱼ)`, loaded
//! two numbers at a time (row-major input transposed by shuffles), so that
//! one element takes 6 multiplications and 6 additions of pairs.

use wide::f64x2;

use crate::error::{finite, Error};
use crate::format::{element_count, Element};
use crate::kernels::{store_two_numbers, two_numbers};
use crate::lanes::{lanes, Real, Shuffle};
use crate::matrix::MatrixLayout;
use crate::matrix4::{not_affine, read_matrix4};

/// The element counts `(nm, np, n)` of `matrices` (16 numbers each) and
/// `points` (3 each): equal, or one side of one element used for all.
pub(crate) fn transform_points_counts(
    matrices: usize,
    points: usize,
) -> Result<(usize, usize, usize), Error> {
    let nm = element_count("matrices4", matrices, 16, || {
        "a 4×4 matrix".to_owned()
    })?;
    let np = element_count("points", points, 3, || "a point (x,y,z)".to_owned())?;
    let n = if nm == np || nm == 1 {
        np
    } else if np == 1 {
        nm
    } else {
        return Err(Error::LengthMismatch {
            first: "matrices4",
            first_count: nm,
            second: "points",
            second_count: np,
        });
    };
    Ok((nm, np, n))
}

/// Moves points (x,y,z; 3 numbers each) by affine 4×4 matrices (16 numbers
/// each, in `layout`: `RowMajor` like the format `"matrix4"`, `ColumnMajor`
/// like three.js `Matrix4.elements` and gl-matrix `mat4`) into `output`
/// (which must hold exactly 3 numbers per result), element by element:
/// `p ↦ M[0..3][0..3]·p + M[0..3][3]`, scale and shear applied as given.
/// `matrices` may hold one matrix for all points (or `points` one point for
/// all matrices). On a bad element `i` (a last row other than exactly
/// `(0, 0, 0, 1)`, a non-finite number, a result beyond `T`'s range) the
/// error is an [`Error::AtIndex`] of `i`, the results before it are written
/// and the rest of `output` is unchanged.
///
/// ```
/// use rotations::batch::transform_points_into;
/// use rotations::MatrixLayout;
/// // three.js: new Matrix4().makeRotationZ(Math.PI / 2).setPosition(1, 2, 3).elements
/// let m = [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0, 1.0];
/// let mut out = [0.0f64; 6];
/// transform_points_into(&m, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0], MatrixLayout::ColumnMajor, &mut out)?;
/// assert_eq!(out, [1.0, 3.0, 3.0, 1.0, 2.0, 4.0]);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn transform_points_into<T: Element>(
    matrices: &[T],
    points: &[T],
    layout: MatrixLayout,
    output: &mut [T],
) -> Result<(), Error> {
    let (_, _, n) = transform_points_counts(matrices.len(), points.len())?;
    if output.len() != 3 * n {
        return Err(Error::WrongLength {
            argument: "output",
            expected: 3 * n,
            actual: output.len(),
        });
    }
    transform_points_loop(
        matrices.as_chunks().0,
        points.as_chunks().0,
        layout,
        output.as_chunks_mut().0,
    )
}

/// [`transform_points_into`] into a new array (3 numbers per result).
///
/// ```
/// use rotations::batch::transform_points;
/// use rotations::MatrixLayout;
/// // Row-major ("matrix4"): scale 2 along x, then translate by (0, 0, 5).
/// let m = [2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 1.0];
/// let moved = transform_points(&m, &[1.0f32, 1.0, 1.0], MatrixLayout::RowMajor)?;
/// assert_eq!(moved, vec![2.0f32, 1.0, 6.0]);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn transform_points<T: Element>(
    matrices: &[T],
    points: &[T],
    layout: MatrixLayout,
) -> Result<Vec<T>, Error> {
    let (_, _, n) = transform_points_counts(matrices.len(), points.len())?;
    let mut output = crate::allocation::buffer(n, 3)?;
    transform_points_into(matrices, points, layout, &mut output)?;
    Ok(output)
}

/// The loop of [`transform_points_into`] over whole elements (counts checked).
pub(crate) fn transform_points_loop<T: Element>(
    matrices: &[[T; 16]],
    points: &[[T; 3]],
    layout: MatrixLayout,
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    match layout {
        MatrixLayout::RowMajor => dispatch::<T, false>(matrices, points, output),
        MatrixLayout::ColumnMajor => dispatch::<T, true>(matrices, points, output),
    }
}

fn dispatch<T: Element, const COLUMN_MAJOR: bool>(
    matrices: &[[T; 16]],
    points: &[[T; 3]],
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    match (matrices.len(), points.len()) {
        (nm, np) if nm == np => each::<T, COLUMN_MAJOR>(matrices, points, output),
        (1, _) => one_matrix::<T, COLUMN_MAJOR>(&matrices[0], points, output),
        // One point for every matrix (rare): the element-wise loop, one
        // element at a time, so that it needs no instance of its own.
        (_, 1) => {
            for (i, (m, target)) in matrices.iter().zip(output.iter_mut()).enumerate() {
                each::<T, COLUMN_MAJOR>(
                    std::slice::from_ref(m),
                    points,
                    std::slice::from_mut(target),
                )
                .map_err(|e| match e {
                    Error::AtIndex { error, .. } => Error::AtIndex { index: i, error },
                    other => other,
                })?;
            }
            Ok(())
        }
        // (Excluded by `transform_points_counts`.)
        _ => Err(Error::LengthMismatch {
            first: "matrices4",
            first_count: matrices.len(),
            second: "points",
            second_count: points.len(),
        }),
    }
}

/// The last row's exact value, as two pairs: `(m₃₀, m₃₁)` and `(m₃₂, m₃₃)`.
const LAST_ROW: ([f64; 2], [f64; 2]) = ([0.0, 0.0], [0.0, 1.0]);

/// Above this, an `f64` rounds to an infinite `f32` (2¹²⁸ − 2¹⁰³, halfway
/// between `f32::MAX` and 2¹²⁸, rounds to even: up).
const F32_LIMIT: f64 = 3.4028235677973366e38;

/// The largest magnitude a result of `T` may have (exclusive).
#[inline(always)]
fn limit<T: Element>() -> f64 {
    if std::mem::size_of::<T>() == 4 {
        F32_LIMIT
    } else {
        f64::INFINITY
    }
}

/// A matrix as its columns, each as two pairs of lanes `(m₀ⱼ, m₁ⱼ)` and
/// `(m₂ⱼ, m₃ⱼ)`: loaded two numbers at a time (vector loads), row-major
/// numbers transposed by shuffles.
#[inline(always)]
fn columns<T: Element, const COLUMN_MAJOR: bool>(m: &[T; 16]) -> [(f64x2, f64x2); 4] {
    let q = |k: usize| two_numbers(&m[2 * k..2 * k + 2]);
    if COLUMN_MAJOR {
        [(q(0), q(1)), (q(2), q(3)), (q(4), q(5)), (q(6), q(7))]
    } else {
        // Rows r as (m_r0, m_r1), (m_r2, m_r3).
        let (r0a, r0b, r1a, r1b) = (q(0), q(1), q(2), q(3));
        let (r2a, r2b, r3a, r3b) = (q(4), q(5), q(6), q(7));
        let (low, high) = (Shuffle::Low, Shuffle::High);
        [
            (low.apply(r0a, r1a), low.apply(r2a, r3a)),
            (high.apply(r0a, r1a), high.apply(r2a, r3a)),
            (low.apply(r0b, r1b), low.apply(r2b, r3b)),
            (high.apply(r0b, r1b), high.apply(r2b, r3b)),
        ]
    }
}

/// `M·(x, y, z, 1)` as `((x', y'), (z', w'))`, in three.js's order of
/// operations per row: `((m₀x + m₁y) + m₂z) + m₃`.
#[inline(always)]
fn affine(c: &[(f64x2, f64x2); 4], p: [f64; 3]) -> (f64x2, f64x2) {
    let (x, y, z) = (f64x2::splat(p[0]), f64x2::splat(p[1]), f64x2::splat(p[2]));
    (
        c[0].0 * x + c[1].0 * y + c[2].0 * z + c[3].0,
        c[0].1 * x + c[1].1 * y + c[2].1 * z + c[3].1,
    )
}

/// Per lane: the last row is exactly `(0, 0, 0, 1)` (NaN is not).
#[inline(always)]
fn affine_row(c: &[(f64x2, f64x2); 4]) -> f64x2 {
    let high = Shuffle::High;
    let (first, second) = (high.apply(c[0].1, c[1].1), high.apply(c[2].1, c[3].1));
    first.eq(f64x2::new(LAST_ROW.0)) & second.eq(f64x2::new(LAST_ROW.1))
}

/// Per lane: `(x', y')` and `z'` below `limit` in magnitude (NaN is not).
#[inline(always)]
fn in_range(result: (f64x2, f64x2), limit: f64) -> f64x2 {
    let bound = f64x2::splat(limit);
    let z = Shuffle::Low.apply(result.1, result.1);
    result.0.abs().lt(bound) & z.abs().lt(bound)
}

/// True when both lanes of `mask` are set.
#[inline(always)]
fn every_lane(mask: f64x2) -> bool {
    mask.to_bitmask() == 0b11
}

/// Writes `(x', y')` and `z'` to `target` (rounded to `T`).
#[inline(always)]
fn store<T: Element>(target: &mut [T; 3], result: (f64x2, f64x2)) {
    store_two_numbers(result.0, &mut target[..2]);
    target[2] = T::from_f64(lanes(result.1)[0]);
}

#[inline(always)]
fn point<T: Element>(p: &[T; 3]) -> [f64; 3] {
    [p[0].to_f64(), p[1].to_f64(), p[2].to_f64()]
}

#[inline(always)]
fn matrix<T: Element>(m: &[T; 16]) -> [f64; 16] {
    std::array::from_fn(|k| m[k].to_f64())
}

/// The element-wise loop: `matrices[i]` on `points[i]` (of equal counts).
#[inline(never)]
fn each<T: Element, const COLUMN_MAJOR: bool>(
    matrices: &[[T; 16]],
    points: &[[T; 3]],
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    let bound = limit::<T>();
    let elements = matrices.iter().zip(points).zip(output.iter_mut());
    for (i, ((m, p), target)) in elements.enumerate() {
        let c = columns::<T, COLUMN_MAJOR>(m);
        let result = affine(&c, point(p));
        if !every_lane(affine_row(&c) & in_range(result, bound)) {
            return Err(diagnose::<T>(&matrix(m), point(p), COLUMN_MAJOR).at_index(i));
        }
        store(target, result);
    }
    Ok(())
}

/// One matrix for every point: it is checked once (its error is element
/// 0's), then only the results are.
#[inline(never)]
fn one_matrix<T: Element, const COLUMN_MAJOR: bool>(
    m: &[T; 16],
    points: &[[T; 3]],
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    let bound = limit::<T>();
    let c = columns::<T, COLUMN_MAJOR>(m);
    if !(every_lane(affine_row(&c)) && matrix(m).iter().all(|v| v.is_finite())) {
        return Err(diagnose::<T>(&matrix(m), [0.0; 3], COLUMN_MAJOR).at_index(0));
    }
    for (i, (p, target)) in points.iter().zip(output.iter_mut()).enumerate() {
        let result = affine(&c, point(p));
        if !every_lane(in_range(result, bound)) {
            return Err(diagnose::<T>(&matrix(m), point(p), COLUMN_MAJOR).at_index(i));
        }
        store(target, result);
    }
    Ok(())
}

/// What is wrong with an element the loops refused: a non-finite entry (by
/// row and column), a last row that is not `(0, 0, 0, 1)`, a non-finite
/// coordinate, or a result beyond `T`'s range.
#[cold]
#[inline(never)]
fn diagnose<T: Element>(m: &[f64; 16], p: [f64; 3], column_major: bool) -> Error {
    let layout = if column_major {
        MatrixLayout::ColumnMajor
    } else {
        MatrixLayout::RowMajor
    };
    let rows = read_matrix4(m, layout);
    for (r, row) in rows.iter().enumerate() {
        for (c, value) in row.iter().enumerate() {
            if let Err(e) = finite(|| format!("matrix[{r}][{c}]"), *value) {
                return e;
            }
        }
    }
    if rows[3] != [0.0, 0.0, 0.0, 1.0] {
        return not_affine(&rows, Some(layout));
    }
    for (k, value) in p.iter().enumerate() {
        if let Err(e) = finite(|| format!("point[{k}]"), *value) {
            return e;
        }
    }
    if std::mem::size_of::<T>() == 4 {
        Error::Float32Overflow {
            argument: "transformed point",
        }
    } else {
        Error::Overflow {
            argument: "transformed point",
        }
    }
}
