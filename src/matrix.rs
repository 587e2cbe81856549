//! Rotation matrices: SO(3) checks, matrix ↔ quaternion, the nearest rotation.
//!
//! Matrices act on column vectors (`v' = R v`) and are written as rows,
//! `m[row][column]`. Flat arrays say their layout ([`MatrixLayout`]).

use glam::DQuat;

use crate::eigen::dominant_eigenvector;
use crate::error::{check_tolerance, finite, Error};
use crate::lanes::{Quat, Real};
use crate::norm;
use crate::rotation::normalize_lanes;
use crate::rotation::Rotation;

/// A 3×3 matrix as three rows.
pub type Matrix3 = [[f64; 3]; 3];

/// The default orthogonality tolerance of [`MatrixOptions`]: `max |R Rᵀ − I| <= 1e-6`.
pub const DEFAULT_MATRIX_TOLERANCE: f64 = 1e-6;

/// How nine flat numbers are laid out. `RowMajor` is the default;
/// `ColumnMajor` is what WebGL, three.js (`elements`) and gl-matrix store.
///
/// ```
/// use rotations::MatrixLayout;
/// assert_eq!(MatrixLayout::parse("column-major").unwrap(), MatrixLayout::ColumnMajor);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MatrixLayout {
    /// `[m00, m01, m02, m10, …]`.
    #[default]
    RowMajor,
    /// `[m00, m10, m20, m01, …]`.
    ColumnMajor,
}

impl MatrixLayout {
    /// Parses `"row-major"` or `"column-major"`.
    pub fn parse(name: &str) -> Result<MatrixLayout, Error> {
        match name {
            "row-major" => Ok(MatrixLayout::RowMajor),
            "column-major" => Ok(MatrixLayout::ColumnMajor),
            _ => Err(Error::UnknownOption {
                option: "layout",
                value: name.to_owned(),
                allowed: "\"row-major\" (the default) or \"column-major\"",
            }),
        }
    }

    /// The name `parse` accepts.
    pub fn name(self) -> &'static str {
        match self {
            MatrixLayout::RowMajor => "row-major",
            MatrixLayout::ColumnMajor => "column-major",
        }
    }

    /// Reads nine numbers in this layout.
    pub fn read(self, values: &[f64; 9]) -> Matrix3 {
        let mut m = [[0.0; 3]; 3];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, entry) in row.iter_mut().enumerate() {
                *entry = values[self.index(r, c)];
            }
        }
        m
    }

    /// Writes a matrix as nine numbers in this layout.
    pub fn write(self, m: &Matrix3) -> [f64; 9] {
        let mut out = [0.0; 9];
        for (r, row) in m.iter().enumerate() {
            for (c, entry) in row.iter().enumerate() {
                out[self.index(r, c)] = *entry;
            }
        }
        out
    }

    fn index(self, row: usize, column: usize) -> usize {
        match self {
            MatrixLayout::RowMajor => 3 * row + column,
            MatrixLayout::ColumnMajor => 3 * column + row,
        }
    }
}

/// How [`Rotation::from_matrix_with`] treats a matrix that is not exactly in SO(3).
///
/// ```
/// use rotations::MatrixOptions;
/// let strict = MatrixOptions::default();
/// assert_eq!(strict.tolerance, 1e-6);
/// let cleaning = MatrixOptions { orthonormalize: true, ..MatrixOptions::default() };
/// assert!(cleaning.orthonormalize);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixOptions {
    /// Use the nearest rotation (Frobenius norm) instead of refusing a matrix
    /// beyond `tolerance`. Matrices with `det <= 0` are refused either way.
    pub orthonormalize: bool,
    /// Largest accepted `max |R Rᵀ − I|` (finite, `>= 0`).
    pub tolerance: f64,
}

impl Default for MatrixOptions {
    fn default() -> Self {
        MatrixOptions {
            orthonormalize: false,
            tolerance: DEFAULT_MATRIX_TOLERANCE,
        }
    }
}

/// How far a matrix is from SO(3).
///
/// ```
/// use rotations::matrix::{check_matrix, MatrixCheck};
/// let reflection = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
/// let check = check_matrix(&reflection)?;
/// assert_eq!(check, MatrixCheck { orthogonality_error: 0.0, determinant: -1.0 });
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixCheck {
    /// `max |R Rᵀ − I|` over the nine entries.
    pub orthogonality_error: f64,
    /// `det R`.
    pub determinant: f64,
}

fn determinant(m: &Matrix3) -> f64 {
    determinant_lanes(*m)
}

#[inline(always)]
fn determinant_lanes<R: Real>(m: [[R; 3]; 3]) -> R {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

fn check_finite(m: &Matrix3) -> Result<(), Error> {
    for (r, row) in m.iter().enumerate() {
        for (c, value) in row.iter().enumerate() {
            finite(|| format!("matrix[{r}][{c}]"), *value)?;
        }
    }
    Ok(())
}

/// Measures the orthogonality error and the determinant of a finite matrix.
/// Errors only for a non-finite entry.
pub fn check_matrix(m: &Matrix3) -> Result<MatrixCheck, Error> {
    check_finite(m)?;
    let mut orthogonality_error = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| m[i][k] * m[j][k]).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            orthogonality_error = orthogonality_error.max((dot - expected).abs());
        }
    }
    Ok(MatrixCheck {
        orthogonality_error,
        determinant: determinant(m),
    })
}

/// The largest absolute entry.
fn max_abs(m: &Matrix3) -> f64 {
    m.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// Normalised Shepperd: build the largest of 4w², 4x², 4y², 4z² from the
/// trace or a diagonal entry, take that column of `4 q qᵀ`, normalise.
/// Exact at θ = π; no small divisors. `m` must be (close to) a rotation.
pub(crate) fn quaternion_from_rotation_matrix(m: &Matrix3) -> DQuat {
    let column = shepperd_column_lanes(*m);
    let (q, plain) = normalize_lanes(column);
    let [w, x, y, z] = if plain {
        [q.w, q.x, q.y, q.z]
    } else {
        norm::normalize([column.w, column.x, column.y, column.z]).unwrap_or([1.0, 0.0, 0.0, 0.0])
    };
    DQuat::from_xyzw(x, y, z, w)
}

/// The chosen column of `4 q qᵀ` (Shepperd) per lane, not yet normalised:
/// all four candidates are formed and the one with the largest diagonal
/// term selected, branch-free.
#[inline(always)]
pub(crate) fn shepperd_column_lanes<R: Real>(m: [[R; 3]; 3]) -> Quat<R> {
    let one = R::splat(1.0);
    let trace = m[0][0] + m[1][1] + m[2][2];
    let by_trace = [
        one + trace,
        m[2][1] - m[1][2],
        m[0][2] - m[2][0],
        m[1][0] - m[0][1],
    ];
    let by_x = [
        m[2][1] - m[1][2],
        one + m[0][0] - m[1][1] - m[2][2],
        m[0][1] + m[1][0],
        m[0][2] + m[2][0],
    ];
    let by_y = [
        m[0][2] - m[2][0],
        m[0][1] + m[1][0],
        one - m[0][0] + m[1][1] - m[2][2],
        m[1][2] + m[2][1],
    ];
    let by_z = [
        m[1][0] - m[0][1],
        m[0][2] + m[2][0],
        m[1][2] + m[2][1],
        one - m[0][0] - m[1][1] + m[2][2],
    ];
    let use_trace = m[0][0].le(trace) & m[1][1].le(trace) & m[2][2].le(trace);
    let use_x = m[1][1].le(m[0][0]) & m[2][2].le(m[0][0]);
    let use_y = m[2][2].le(m[1][1]);
    let pick = |k: usize| {
        R::select(
            use_trace,
            by_trace[k],
            R::select(use_x, by_x[k], R::select(use_y, by_y[k], by_z[k])),
        )
    };
    Quat {
        w: pick(0),
        x: pick(1),
        y: pick(2),
        z: pick(3),
    }
}

/// Per lane: the matrix is a rotation to rounding (finite, orthogonality
/// error ≤ `rounding` and ≤ `tolerance`, `det > 0`): the plain case.
#[inline(always)]
pub(crate) fn plain_matrix_lanes<R: Real>(
    m: [[R; 3]; 3],
    tolerance: f64,
    rounding: f64,
) -> R::Mask {
    let dot = |a: [R; 3], b: [R; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let one = R::splat(1.0);
    let (r0, r1, r2) = (m[0], m[1], m[2]);
    let error = (dot(r0, r0) - one)
        .abs()
        .max((dot(r1, r1) - one).abs())
        .max((dot(r2, r2) - one).abs())
        .max(dot(r0, r1).abs())
        .max(dot(r0, r2).abs())
        .max(dot(r1, r2).abs());
    // max ignores NaN: test every entry's finiteness through the sum.
    let sum = r0[0] + r0[1] + r0[2] + r1[0] + r1[1] + r1[2] + r2[0] + r2[1] + r2[2];
    #[allow(clippy::eq_op)] // x − x is 0 exactly when x is finite
    let finite = (sum - sum).eq(R::splat(0.0));
    finite
        & error.le(R::splat(rounding))
        & error.le(R::splat(tolerance))
        & determinant_lanes(m).gt(R::splat(0.0))
}

/// The rotation nearest to `m` in the Frobenius norm (the solution of
/// Wahba's problem with `B = m`): the dominant eigenvector of the symmetric
/// 4×4 Davenport / Bar-Itzhack matrix. `m` must be finite and not zero; for
/// `det m <= 0` (a reflection-like fit) it is still the best proper rotation.
pub(crate) fn nearest_quaternion(m: &Matrix3) -> DQuat {
    // The answer does not change under positive scaling; scale to avoid overflow.
    let s = max_abs(m);
    let m = m.map(|row| row.map(|v| v / s));
    let k = [
        [
            m[0][0] + m[1][1] + m[2][2],
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
        ],
        [
            m[2][1] - m[1][2],
            m[0][0] - m[1][1] - m[2][2],
            m[0][1] + m[1][0],
            m[0][2] + m[2][0],
        ],
        [
            m[0][2] - m[2][0],
            m[0][1] + m[1][0],
            m[1][1] - m[0][0] - m[2][2],
            m[1][2] + m[2][1],
        ],
        [
            m[1][0] - m[0][1],
            m[0][2] + m[2][0],
            m[1][2] + m[2][1],
            m[2][2] - m[0][0] - m[1][1],
        ],
    ];
    let [w, x, y, z] = dominant_eigenvector(&k);
    let [w, x, y, z] = norm::normalize([w, x, y, z]).unwrap_or([1.0, 0.0, 0.0, 0.0]);
    DQuat::from_xyzw(x, y, z, w)
}

/// Orthogonality errors up to this are rounding of an exact rotation:
/// Shepperd alone is then exact to a few ulp.
const ROUNDING_ORTHOGONALITY_ERROR: f64 = 32.0 * f64::EPSILON;

/// Up to this orthogonality error, Newton's polar iteration converges in a
/// few steps (the error squares each step); beyond it the eigenvector
/// method is used.
const NEWTON_ORTHOGONALITY_ERROR: f64 = 1e-2;

/// One step of Newton's iteration for the orthogonal polar factor:
/// `(M + M⁻ᵀ) / 2`. `M⁻ᵀ` is the cofactor matrix over the determinant.
fn polar_newton_step(m: &Matrix3) -> Matrix3 {
    let cofactor = |r: usize, c: usize| {
        let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
        let (c1, c2) = ((c + 1) % 3, (c + 2) % 3);
        m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]
    };
    let det = determinant(m);
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = 0.5 * (m[r][c] + cofactor(r, c) / det);
        }
    }
    out
}

/// The quaternion of the rotation nearest to `m` (finite, `det > 0`), given
/// its orthogonality error: Shepperd directly for rounding-level errors,
/// after Newton polar steps for small errors, the eigenvector otherwise.
fn quaternion_of_nearest_rotation(m: &Matrix3, orthogonality_error: f64) -> DQuat {
    if orthogonality_error <= ROUNDING_ORTHOGONALITY_ERROR {
        return quaternion_from_rotation_matrix(m);
    }
    if orthogonality_error <= NEWTON_ORTHOGONALITY_ERROR {
        let mut polar = *m;
        for _ in 0..8 {
            polar = polar_newton_step(&polar);
            let error = check_matrix(&polar).map_or(f64::INFINITY, |c| c.orthogonality_error);
            if error <= ROUNDING_ORTHOGONALITY_ERROR {
                return quaternion_from_rotation_matrix(&polar);
            }
        }
    }
    nearest_quaternion(m)
}

/// The rotation matrix of any non-zero quaternion (not necessarily unit),
/// rows (`v' = R v`): `I + s·(…)` with `s = 2/|q|²`; no −0.0 entries.
#[inline]
pub(crate) fn matrix_of_quaternion(q: DQuat) -> Matrix3 {
    matrix_lanes(Quat {
        w: q.w,
        x: q.x,
        y: q.y,
        z: q.z,
    })
}

/// [`matrix_of_quaternion`] per lane.
#[inline(always)]
pub(crate) fn matrix_lanes<R: Real>(q: Quat<R>) -> [[R; 3]; 3] {
    let s = R::splat(2.0) / q.norm_squared();
    matrix_scaled_lanes(q, s)
}

/// [`matrix_lanes`] given its `s = 2/|q|²` (from
/// [`two_over_near_one`](crate::near_one::two_over_near_one) or the division).
#[inline(always)]
pub(crate) fn matrix_scaled_lanes<R: Real>(q: Quat<R>, s: R) -> [[R; 3]; 3] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    let one = R::splat(1.0);
    let (xx, yy, zz) = (x * x * s, y * y * s, z * z * s);
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    let m = [
        [one - (yy + zz), xy - wz, xz + wy],
        [xy + wz, one - (xx + zz), yz - wx],
        [xz - wy, yz + wx, one - (xx + yy)],
    ];
    m.map(|row| row.map(|v| v.positive_zero()))
}

/// The rotation of a matrix that is a rotation to rounding (orthogonality
/// error ≤ `rounding` — 32ε of the numbers' type — and ≤ `tolerance`,
/// `det > 0`): the fast path of
/// [`Rotation::from_matrix_with`], `None` for everything else (non-finite
/// entries included, as they fail the comparisons).
#[inline]
pub(crate) fn plain_rotation_of_matrix(
    m: &Matrix3,
    tolerance: f64,
    rounding: f64,
) -> Option<Rotation> {
    if tolerance.is_finite() && plain_matrix_lanes(*m, tolerance, rounding) {
        Some(Rotation::from_unit(quaternion_from_rotation_matrix(m)))
    } else {
        None
    }
}

/// The rotation matrix nearest to `m` (Frobenius norm): cleans a drifted
/// matrix back onto SO(3). Refuses non-finite entries and `det <= 0`.
///
/// ```
/// use rotations::matrix::{check_matrix, nearest_rotation_matrix};
/// let drifted = [[1.0, 1e-3, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let clean = nearest_rotation_matrix(&drifted)?;
/// assert!(check_matrix(&clean)?.orthogonality_error < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn nearest_rotation_matrix(m: &Matrix3) -> Result<Matrix3, Error> {
    let options = MatrixOptions {
        orthonormalize: true,
        tolerance: 0.0,
    };
    Ok(Rotation::from_matrix_with(m, options)?.to_matrix())
}

impl Rotation {
    /// The rotation of a rotation matrix (rows; `v' = R v`), checked with
    /// [`MatrixOptions::default`]: refused when `det <= 0` or
    /// `max |R Rᵀ − I| > 1e-6`.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_matrix(&[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])?;
    /// assert!((r.to_rotation_vector()[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix(m: &Matrix3) -> Result<Rotation, Error> {
        Rotation::from_matrix_with(m, MatrixOptions::default())
    }

    /// The rotation of a matrix, with a chosen tolerance, or the nearest
    /// rotation when `options.orthonormalize` is set. The answer is always
    /// the rotation nearest to `m` (Frobenius norm): normalised Shepperd for
    /// an exact rotation rounded to `f64`, Newton polar steps then Shepperd
    /// for slightly drifted matrices, the Davenport eigenvector beyond that.
    ///
    /// ```
    /// use rotations::{MatrixOptions, Rotation};
    /// let noisy = [[1.0, 0.01, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// assert!(Rotation::from_matrix(&noisy).is_err());
    /// let options = MatrixOptions { orthonormalize: true, ..MatrixOptions::default() };
    /// let r = Rotation::from_matrix_with(&noisy, options)?;
    /// assert!(r.to_axis_angle().angle < 0.01);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    #[inline]
    pub fn from_matrix_with(m: &Matrix3, options: MatrixOptions) -> Result<Rotation, Error> {
        Rotation::from_matrix_rounded(m, options, ROUNDING_ORTHOGONALITY_ERROR)
    }

    /// `from_matrix_with` for a matrix read from numbers whose own rounding
    /// leaves an orthogonality error up to `rounding` (32ε of `f32` for
    /// Float32 data): up to there Shepperd is used directly, since the answer
    /// is rounded to that precision anyway.
    #[inline]
    pub(crate) fn from_matrix_rounded(
        m: &Matrix3,
        options: MatrixOptions,
        rounding: f64,
    ) -> Result<Rotation, Error> {
        match plain_rotation_of_matrix(m, options.tolerance, rounding) {
            Some(r) => Ok(r),
            None => Rotation::from_unusual_matrix(m, options),
        }
    }

    /// `from_matrix_with` for everything but a rotation matrix to rounding.
    #[cold]
    #[inline(never)]
    fn from_unusual_matrix(m: &Matrix3, options: MatrixOptions) -> Result<Rotation, Error> {
        let tolerance = check_tolerance(options.tolerance)?;
        let check = check_matrix(m)?;
        // The sign of the determinant is scale-free; decide on a copy whose
        // rows are each scaled by their largest entry (positive factors), so
        // that huge or tiny matrices neither overflow nor underflow and one
        // huge entry does not flush the other rows to zero.
        let scaled_determinant = determinant(&m.map(|row| {
            let largest = row.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            if largest > 0.0 {
                row.map(|v| v / largest)
            } else {
                row
            }
        }));
        if scaled_determinant.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            // The determinant itself may overflow to NaN (∞ − ∞): report it
            // by the sign the scaled copy decided (−∞, or 0 when singular).
            let determinant = match check.determinant {
                d if !d.is_nan() => d,
                _ if scaled_determinant < 0.0 => f64::NEG_INFINITY,
                _ => 0.0,
            };
            return Err(Error::BadDeterminant { determinant });
        }
        let scale = max_abs(m);
        if !check.orthogonality_error.is_finite() {
            // R Rᵀ overflowed: entries near 1e154 and above. The nearest
            // rotation does not depend on a positive scale: fit m / scale.
            if !options.orthonormalize {
                return Err(Error::FarFromRotation { largest: scale });
            }
            let scaled = m.map(|row| row.map(|v| v / scale));
            let error = check_matrix(&scaled)?.orthogonality_error;
            return Ok(Rotation::from_unit(quaternion_of_nearest_rotation(
                &scaled, error,
            )));
        }
        if check.orthogonality_error > tolerance && !options.orthonormalize {
            return Err(Error::NotOrthogonal {
                error: check.orthogonality_error,
                tolerance,
            });
        }
        Ok(Rotation::from_unit(quaternion_of_nearest_rotation(
            m,
            check.orthogonality_error,
        )))
    }

    /// The rotation of nine flat numbers in the given layout.
    ///
    /// ```
    /// use rotations::{MatrixLayout, MatrixOptions, Rotation};
    /// let column_major = [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    /// let r = Rotation::from_matrix_array(&column_major, MatrixLayout::ColumnMajor, MatrixOptions::default())?;
    /// assert!((r.to_rotation_vector()[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix_array(
        values: &[f64; 9],
        layout: MatrixLayout,
        options: MatrixOptions,
    ) -> Result<Rotation, Error> {
        Rotation::from_matrix_with(&layout.read(values), options)
    }

    /// The rotation matrix, as rows (`v' = R v`).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let m = Rotation::identity().to_matrix();
    /// assert_eq!(m, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    /// ```
    #[inline]
    pub fn to_matrix(&self) -> Matrix3 {
        matrix_of_quaternion(self.unit())
    }

    /// The rotation matrix as nine flat numbers in the given layout.
    pub fn to_matrix_array(&self, layout: MatrixLayout) -> [f64; 9] {
        layout.write(&self.to_matrix())
    }
}
