//! 4×4 transforms: the rotation of an affine 4×4 matrix `M = T·R·S` (as
//! three.js `Matrix4.compose` and glTF build it), with the translation
//! ignored and the scale removed, and the 4×4 matrix of a rotation and a
//! translation.
//!
//! The scale of `T·R·S` is the column norms of the upper 3×3 part: its
//! columns, normalised, are the columns of `R`. A matrix whose normalised
//! columns are not orthogonal has a shear, which no `T·R·S` has: it is
//! refused unless `orthonormalize` asks for the rotation factor of the polar
//! decomposition of the whole 3×3 part (the rotation nearest to it in the
//! Frobenius norm, `R` itself for `T·R·S`).

use crate::error::{check_tolerance, finite, Error};
use crate::matrix::{
    nearest_quaternion, quaternion_from_rotation_matrix, Matrix3, MatrixLayout, MatrixOptions,
};
use crate::norm;
use crate::rotation::Rotation;

/// A 4×4 matrix as four rows (`m[row][column]`; acts on column vectors
/// `(x, y, z, 1)`).
pub type Matrix4 = [[f64; 4]; 4];

/// Shear up to this (`max |cᵢ·cⱼ|` of the normalised columns) is rounding of
/// an exact `T·R·S`: the polar factor of the whole 3×3 part is then the
/// rotation of the normalised columns to rounding (as `matrix.rs` judges).
const ROUNDING_SHEAR: f64 = 32.0 * f64::EPSILON;

/// The index of `m[row][column]` among 16 flat numbers in `layout`.
#[inline]
fn index4(layout: MatrixLayout, row: usize, column: usize) -> usize {
    match layout {
        MatrixLayout::RowMajor => 4 * row + column,
        MatrixLayout::ColumnMajor => 4 * column + row,
    }
}

/// Reads 16 flat numbers in `layout` as rows.
pub fn read_matrix4(values: &[f64; 16], layout: MatrixLayout) -> Matrix4 {
    let mut m = [[0.0; 4]; 4];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = values[index4(layout, r, c)];
        }
    }
    m
}

/// Writes rows as 16 flat numbers in `layout`.
pub fn write_matrix4(m: &Matrix4, layout: MatrixLayout) -> [f64; 16] {
    let mut out = [0.0; 16];
    for (r, row) in m.iter().enumerate() {
        for (c, entry) in row.iter().enumerate() {
            out[index4(layout, r, c)] = *entry;
        }
    }
    out
}

/// The last row of an affine transform.
const AFFINE_ROW: [f64; 4] = [0.0, 0.0, 0.0, 1.0];

/// The error of a matrix whose last row is not [`AFFINE_ROW`], read in
/// `layout` (`None`: given as rows); it says whether the numbers look
/// transposed (the last column affine instead).
pub(crate) fn not_affine(m: &Matrix4, layout: Option<MatrixLayout>) -> Error {
    Error::NotAffine {
        row: m[3],
        layout,
        transposed: [m[0][3], m[1][3], m[2][3], m[3][3]] == AFFINE_ROW,
    }
}

fn determinant(m: &Matrix3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The cofactor matrix (`det · M⁻ᵀ`).
fn cofactors(m: &Matrix3) -> Matrix3 {
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
            let (c1, c2) = ((c + 1) % 3, (c + 2) % 3);
            *entry = m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1];
        }
    }
    out
}

fn frobenius(m: &Matrix3) -> f64 {
    norm::norm(&[
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    ])
}

/// Options that make [`Rotation::from_matrix_with`] return the nearest
/// rotation of an (almost) orthogonal matrix.
const NEAREST: MatrixOptions = MatrixOptions {
    orthonormalize: true,
    tolerance: f64::MAX,
};

/// `2^-k`, exactly.
fn pow2_negative(k: i32) -> f64 {
    f64::from_bits(((1023 - k) as u64) << 52)
}

/// The column norms of `a` relative to a power of two near its largest
/// entry (the largest about 1 to 2; never infinite, tiny ones may be 0).
fn relative_scales(a: &Matrix3) -> [f64; 3] {
    let largest = a.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    let k = largest.log2().floor() as i32;
    // Two steps, so that neither factor overflows for any exponent.
    let (h1, h2) = (k / 2, k - k / 2);
    let scale = |v: f64| v * pow2_negative(h1) * pow2_negative(h2);
    std::array::from_fn(|j| norm::norm(&[scale(a[0][j]), scale(a[1][j]), scale(a[2][j])]))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The rotation factor of the polar decomposition of `a` (finite, its unit
/// `columns` with a positive determinant), by Higham's scaled Newton
/// iteration `X ← (γX + (γX)⁻ᵀ)/2`, `γ = (|X⁻¹|/|X|)^½`, which converges in a
/// few steps even for scales 1e-6 and 1e6 on one matrix and keeps each
/// column's relative accuracy (the inverse is formed from cofactors, products
/// of the other columns). Near convergence the scaling stops and plain
/// Newton steps run until the matrix is orthogonal to rounding; then
/// Shepperd. Scales further apart than `f64` can invert (more than 2⁴⁰⁰
/// between the largest and the smallest column) are split at a gap of more
/// than 2²⁰⁰, across which the columns do not affect each other (by less
/// than 2⁻²⁰⁰ rad): see [`separated_polar_rotation`].
fn polar_rotation(a: &Matrix3, columns: &[[f64; 3]; 3]) -> Rotation {
    let s = relative_scales(a);
    let largest = s[0].max(s[1]).max(s[2]);
    let smallest = s[0].min(s[1]).min(s[2]);
    if smallest < largest * pow2_negative(400) {
        return separated_polar_rotation(a, columns, s);
    }
    let start: Matrix3 =
        std::array::from_fn(|r| std::array::from_fn(|c| columns[c][r] * (s[c] / largest)));
    let mut x = start;
    let mut plain_steps = 0;
    for _ in 0..60 {
        let det = determinant(&x);
        let inverse_transpose = cofactors(&x).map(|row| row.map(|v| v / det));
        let gamma = if plain_steps > 0 {
            1.0
        } else {
            (frobenius(&inverse_transpose) / frobenius(&x)).sqrt()
        };
        if !(det.is_finite() && det > 0.0 && gamma.is_finite() && gamma > 0.0) {
            break;
        }
        let mut next = [[0.0; 3]; 3];
        let mut change = 0.0_f64;
        for r in 0..3 {
            for c in 0..3 {
                next[r][c] = 0.5 * (gamma * x[r][c] + inverse_transpose[r][c] / gamma);
                change = change.max((next[r][c] - x[r][c]).abs());
            }
        }
        x = next;
        if plain_steps > 0 || change <= 1e-3 {
            plain_steps += 1;
        }
        if plain_steps > 0 && change <= 4.0 * f64::EPSILON || plain_steps > 6 {
            return Rotation::from_unit(quaternion_from_rotation_matrix(&x));
        }
    }
    Rotation::from_unit(nearest_quaternion(&start))
}

/// The polar factor of the matrix of unit `columns` times `scales` when one
/// scale is more than 2²⁰⁰ from the next: the larger side fixes its columns
/// first (to 2⁻²⁰⁰ rad), the rest is a plane rotation, solved exactly.
///
/// - The largest column apart: it is `r_k`; the other two columns, projected
///   on the plane ⊥ `r_k`, get the plane rotation θ that maximises
///   `s_a r_a·c_a + s_b r_b·c_b`: `θ = atan2(U₂ − V₁, U₁ + V₂)` with `U`, `V`
///   the scaled columns in a basis `e₁, e₂` (`e₁ × e₂ = r_k`).
/// - The smallest apart: the other two get the plane rotation of the same
///   formula in their own plane, and `r_k` is their cross product (on the
///   side of `c_k`, as det > 0).
fn separated_polar_rotation(m: &Matrix3, columns: &[[f64; 3]; 3], s: [f64; 3]) -> Rotation {
    // The indices by decreasing scale (by hand: a generic sort costs wasm size).
    let (mut max, mut mid, mut min) = (0, 1, 2);
    if s[mid] > s[max] {
        std::mem::swap(&mut max, &mut mid);
    }
    if s[min] > s[mid] {
        std::mem::swap(&mut mid, &mut min);
    }
    if s[mid] > s[max] {
        std::mem::swap(&mut max, &mut mid);
    }
    let largest_apart = s[mid] < s[max] * pow2_negative(200);
    let k = if largest_apart { max } else { min };
    let (a, b) = ((k + 1) % 3, (k + 2) % 3);
    let (e1, e2) = if largest_apart {
        let ck = columns[k];
        let d = dot3(columns[a], ck);
        let e1 = norm::normalize(std::array::from_fn(|i| columns[a][i] - d * ck[i]))
            .unwrap_or_else(|| any_perpendicular(ck));
        (e1, cross(ck, e1))
    } else {
        let e1 = columns[a];
        let d = dot3(columns[b], e1);
        let e2 = norm::normalize(std::array::from_fn(|i| columns[b][i] - d * e1[i]))
            .unwrap_or_else(|| any_perpendicular(e1));
        (e1, e2)
    };
    // The weights of the two, relative to each other (measured without the
    // third column, so that neither underflows against it): the larger 1.
    let pair = m.map(|row| {
        let mut row = row;
        row[k] = 0.0;
        row
    });
    let w = relative_scales(&pair);
    let larger = w[a].max(w[b]);
    let (wa, wb) = (w[a] / larger, w[b] / larger);
    let u = [wa * dot3(columns[a], e1), wa * dot3(columns[a], e2)];
    let v = [wb * dot3(columns[b], e1), wb * dot3(columns[b], e2)];
    let (sin, cos) = (u[1] - v[0]).atan2(u[0] + v[1]).sin_cos();
    let ra: [f64; 3] = std::array::from_fn(|i| cos * e1[i] + sin * e2[i]);
    let rb: [f64; 3] = std::array::from_fn(|i| cos * e2[i] - sin * e1[i]);
    let rk = if largest_apart {
        columns[k]
    } else {
        cross(ra, rb)
    };
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        r[i][k] = rk[i];
        r[i][a] = ra[i];
        r[i][b] = rb[i];
    }
    Rotation::from_unit(quaternion_from_rotation_matrix(&r))
}

/// A unit vector perpendicular to the unit vector `v`.
fn any_perpendicular(v: [f64; 3]) -> [f64; 3] {
    let axis = if v[0].abs() <= v[1].abs() && v[0].abs() <= v[2].abs() {
        [1.0, 0.0, 0.0]
    } else if v[1].abs() <= v[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    norm::normalize(cross(v, axis)).unwrap_or([0.0, 0.0, 1.0])
}

impl Rotation {
    /// The rotation of an affine 4×4 transform `M = T·R·S` given as rows,
    /// translation ignored, scale (the column norms of the 3×3 part)
    /// removed. Refused: a non-finite number, a last row other than exactly
    /// `(0, 0, 0, 1)`, a zero column, a reflection (the normalised columns'
    /// determinant ≤ 0), and a shear (normalised columns further than
    /// `options.tolerance` from orthogonal, `max |cᵢ·cⱼ|`) unless
    /// `options.orthonormalize`, which gives the rotation factor of the polar
    /// decomposition of the whole 3×3 part. The rounding of an exact `T·R·S`
    /// (`max |cᵢ·cⱼ| ≤ 32ε`) is no shear, even with tolerance 0.
    ///
    /// ```
    /// use rotations::{MatrixOptions, Rotation};
    /// // 90° about z, scale (2, 3, 4), translation (5, 6, 7).
    /// let m = [[0.0, -3.0, 0.0, 5.0], [2.0, 0.0, 0.0, 6.0], [0.0, 0.0, 4.0, 7.0], [0.0, 0.0, 0.0, 1.0]];
    /// let r = Rotation::from_matrix4_rows(&m, MatrixOptions::default())?;
    /// assert!((r.to_rotation_vector()[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix4_rows(m: &Matrix4, options: MatrixOptions) -> Result<Rotation, Error> {
        let tolerance = check_tolerance(options.tolerance)?;
        for (r, row) in m.iter().enumerate() {
            for (c, value) in row.iter().enumerate() {
                finite(|| format!("matrix[{r}][{c}]"), *value)?;
            }
        }
        if m[3] != AFFINE_ROW {
            return Err(not_affine(m, None));
        }
        let a: Matrix3 = [
            [m[0][0], m[0][1], m[0][2]],
            [m[1][0], m[1][1], m[1][2]],
            [m[2][0], m[2][1], m[2][2]],
        ];
        let mut columns = [[0.0; 3]; 3];
        for (j, column) in columns.iter_mut().enumerate() {
            let raw = [a[0][j], a[1][j], a[2][j]];
            *column = norm::normalize(raw).ok_or(Error::ZeroScale { column: j })?;
        }
        // Rows of the normalised matrix C (columns cⱼ).
        let normalised: Matrix3 = std::array::from_fn(|r| std::array::from_fn(|c| columns[c][r]));
        let det = determinant(&normalised);
        // (NaN, from columns that normalise to rounding, is refused too.)
        if det.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::ReflectedTransform { determinant: det });
        }
        let dot = |i: usize, j: usize| (0..3).map(|k| columns[i][k] * columns[j][k]).sum::<f64>();
        let shear = dot(0, 1).abs().max(dot(0, 2).abs()).max(dot(1, 2).abs());
        if shear <= ROUNDING_SHEAR {
            // T·R·S to rounding: R is the normalised columns (and the polar factor).
            return Rotation::from_matrix_with(&normalised, NEAREST);
        }
        if options.orthonormalize {
            return Ok(polar_rotation(&a, &columns));
        }
        if shear > tolerance {
            return Err(Error::Shear {
                error: shear,
                tolerance,
            });
        }
        Ok(polar_rotation(&normalised, &columns))
    }

    /// [`Rotation::from_matrix4_rows`] of 16 flat numbers in `layout`
    /// (`ColumnMajor` is three.js `Matrix4.elements` and gl-matrix `mat4`).
    ///
    /// ```
    /// use rotations::{MatrixLayout, MatrixOptions, Rotation};
    /// // three.js: new Matrix4().makeRotationZ(Math.PI / 2).setPosition(1, 2, 3).elements
    /// let elements = [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0, 1.0];
    /// let r = Rotation::from_matrix4(&elements, MatrixLayout::ColumnMajor, MatrixOptions::default())?;
    /// assert!((r.to_rotation_vector()[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix4(
        values: &[f64; 16],
        layout: MatrixLayout,
        options: MatrixOptions,
    ) -> Result<Rotation, Error> {
        let m = read_matrix4(values, layout);
        Rotation::from_matrix4_rows(&m, options).map_err(|e| match e {
            Error::NotAffine { .. } => not_affine(&m, Some(layout)),
            other => other,
        })
    }

    /// The 4×4 transform `T·R` as rows: the rotation matrix, the translation
    /// in the last column, last row `(0, 0, 0, 1)` (`v' = R v + t` for the
    /// column `(v, 1)`).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let m = Rotation::from_rotation_vector([0.0, 0.0, std::f64::consts::FRAC_PI_2])?
    ///     .to_matrix4_rows([5.0, 6.0, 7.0]);
    /// assert_eq!(m[0][3], 5.0);
    /// assert!((m[1][0] - 1.0).abs() < 1e-15); // x ↦ y
    /// assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_matrix4_rows(&self, translation: [f64; 3]) -> Matrix4 {
        let r = self.to_matrix();
        [
            [r[0][0], r[0][1], r[0][2], translation[0]],
            [r[1][0], r[1][1], r[1][2], translation[1]],
            [r[2][0], r[2][1], r[2][2], translation[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// The 4×4 transform `T·R` as 16 flat numbers in `layout`.
    ///
    /// ```
    /// use rotations::{MatrixLayout, Rotation};
    /// let m = Rotation::identity().to_matrix4(MatrixLayout::ColumnMajor, [1.0, 2.0, 3.0]);
    /// assert_eq!(m[12..], [1.0, 2.0, 3.0, 1.0]);
    /// ```
    pub fn to_matrix4(&self, layout: MatrixLayout, translation: [f64; 3]) -> [f64; 16] {
        write_matrix4(&self.to_matrix4_rows(translation), layout)
    }
}
