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
//! bad element; only then does the cold [`diagnose`] say what is wrong.

use crate::error::{finite, Error};
use crate::format::{element_count, Element};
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

/// The index of `m[row][column]` among 16 numbers.
#[inline(always)]
const fn at<const COLUMN_MAJOR: bool>(row: usize, column: usize) -> usize {
    if COLUMN_MAJOR {
        4 * column + row
    } else {
        4 * row + column
    }
}

/// `M[0..3][0..3]·p + M[0..3][3]`, in three.js's order of operations.
#[inline(always)]
fn affine<const COLUMN_MAJOR: bool>(m: &[f64; 16], p: [f64; 3]) -> [f64; 3] {
    let row = |r: usize| {
        m[at::<COLUMN_MAJOR>(r, 0)] * p[0]
            + m[at::<COLUMN_MAJOR>(r, 1)] * p[1]
            + m[at::<COLUMN_MAJOR>(r, 2)] * p[2]
            + m[at::<COLUMN_MAJOR>(r, 3)]
    };
    [row(0), row(1), row(2)]
}

/// Whether the last row is exactly `(0, 0, 0, 1)` (NaN is not), without branches.
#[inline(always)]
fn affine_row<const COLUMN_MAJOR: bool>(m: &[f64; 16]) -> bool {
    (m[at::<COLUMN_MAJOR>(3, 0)] == 0.0)
        & (m[at::<COLUMN_MAJOR>(3, 1)] == 0.0)
        & (m[at::<COLUMN_MAJOR>(3, 2)] == 0.0)
        & (m[at::<COLUMN_MAJOR>(3, 3)] == 1.0)
}

#[inline(always)]
fn widen<T: Element, const N: usize>(values: &[T; N]) -> [f64; N] {
    values.map(|v| v.to_f64())
}

/// The result rounded to `T`, and whether all of it is finite.
#[inline(always)]
fn narrow<T: Element>(values: [f64; 3]) -> ([T; 3], bool) {
    let out = values.map(T::from_f64);
    let finite = out[0].is_finite() & out[1].is_finite() & out[2].is_finite();
    (out, finite)
}

/// The element-wise loop: `matrices[i]` on `points[i]` (of equal counts).
#[inline(never)]
fn each<T: Element, const COLUMN_MAJOR: bool>(
    matrices: &[[T; 16]],
    points: &[[T; 3]],
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    let elements = matrices.iter().zip(points).zip(output.iter_mut());
    for (i, ((m, p), target)) in elements.enumerate() {
        let (m, p) = (widen(m), widen(p));
        let (out, finite) = narrow::<T>(affine::<COLUMN_MAJOR>(&m, p));
        if !(finite & affine_row::<COLUMN_MAJOR>(&m)) {
            return Err(diagnose::<T>(&m, p, COLUMN_MAJOR).at_index(i));
        }
        *target = out;
    }
    Ok(())
}

/// One matrix for every point: it is checked once (its error is element
/// 0's), then only the results are.
#[inline(never)]
fn one_matrix<T: Element, const COLUMN_MAJOR: bool>(
    matrix: &[T; 16],
    points: &[[T; 3]],
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    let m = widen(matrix);
    if !(affine_row::<COLUMN_MAJOR>(&m) && m.iter().all(|v| v.is_finite())) {
        return Err(diagnose::<T>(&m, [0.0; 3], COLUMN_MAJOR).at_index(0));
    }
    for (i, (p, target)) in points.iter().zip(output.iter_mut()).enumerate() {
        let p = widen(p);
        let (out, finite) = narrow::<T>(affine::<COLUMN_MAJOR>(&m, p));
        if !finite {
            return Err(diagnose::<T>(&m, p, COLUMN_MAJOR).at_index(i));
        }
        *target = out;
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
