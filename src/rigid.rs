//! [`RigidTransform`]: a rotation and a translation together (SE(3)),
//! `x ↦ R x + t`, as scipy's `RigidTransform`.
//!
//! The 4×4 matrix, dual quaternion and exponential coordinates forms are in
//! the submodules (`dual_quaternion`, `screw`); this file holds the type,
//! its plain constructors and views, composition, inversion and application.

mod dual_quaternion;
mod screw;

use std::fmt;

use glam::DQuat;

use crate::error::{check_named_tolerance, finite, js_number, Error};
use crate::matrix::{Matrix3, MatrixLayout, MatrixOptions};
use crate::matrix4::{read_matrix4, Matrix4};
use crate::norm;
use crate::rotation::{canonical, Rotation};

/// The default translation tolerance of [`RigidTransform::equals`] (in the
/// translation's units); the rotation default is
/// [`DEFAULT_EQUALS_TOLERANCE`](crate::DEFAULT_EQUALS_TOLERANCE) (1e-12 rad).
pub const DEFAULT_TRANSLATION_TOLERANCE: f64 = 1e-12;

/// A proper rigid transform (an element of SE(3)): the map `x ↦ R x + t`,
/// first the rotation `R`, then the translation `t` — the 4×4 matrix
/// `[[R, t], [0, 1]]` acting on column vectors `(x, 1)`. As scipy's
/// `RigidTransform`, a pose in robotics and the model matrix in graphics.
///
/// Composition reads like matrix products: `a.compose(&b)` is `a · b`, `b`
/// acts first. The value is immutable; every constructor validates its input
/// (finite numbers; for the forms that can hold no rotation, a typed error)
/// and stores the canonical unit quaternion (`w ≥ 0`) and the translation,
/// so `==` compares exactly and `q`, `−q` make the same transform.
///
/// ```
/// use rotations::{QuaternionOrder, RigidTransform, Rotation};
/// // A quarter turn about z (exactly: the quaternion (0, 0, 1, 1) normalised),
/// // then a move by (1, 0, 0).
/// let quarter = Rotation::from_quaternion_array([0.0, 0.0, 1.0, 1.0], QuaternionOrder::Xyzw)?;
/// let tf = RigidTransform::from_components([1.0, 0.0, 0.0], quarter)?;
/// assert_eq!(tf.apply([1.0, 0.0, 0.0])?, [1.0, 1.0, 0.0]);
/// let back = tf.inverse()?.apply([1.0, 1.0, 0.0])?;
/// assert_eq!(back, [1.0, 0.0, 0.0]);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidTransform {
    /// Unit, canonical (`w ≥ 0`, no −0.0).
    rotation: DQuat,
    /// Finite.
    translation: [f64; 3],
}

impl Default for RigidTransform {
    fn default() -> Self {
        RigidTransform::identity()
    }
}

/// Checks that three numbers are finite, naming them `argument[i]`.
fn finite3(argument: &str, v: [f64; 3]) -> Result<[f64; 3], Error> {
    for (i, value) in v.iter().enumerate() {
        finite(|| format!("{argument}[{i}]"), *value)?;
    }
    Ok(v)
}

/// `a + b`, or the overflow error naming `what`.
fn add(a: [f64; 3], b: [f64; 3], what: &'static str) -> Result<[f64; 3], Error> {
    let sum: [f64; 3] = std::array::from_fn(|k| a[k] + b[k]);
    if sum.iter().all(|v| v.is_finite()) {
        Ok(sum)
    } else {
        Err(Error::Overflow { argument: what })
    }
}

/// `M v` for the rotation matrix `m` of the transform, `None` when it
/// overflows. By the matrix (not the quaternion), so that `apply` agrees with
/// the 4×4 matrix `to_matrix4` gives, bit for bit, and an exact matrix
/// (identity, quarter turns about the axes) moves points exactly. Huge and
/// tiny vectors are scaled by a power of two first (exact), so that no
/// intermediate overflows and tiny ones keep their relative accuracy.
fn rotate(m: &Matrix3, v: [f64; 3], what: &'static str) -> Result<[f64; 3], Error> {
    let largest = v[0].abs().max(v[1].abs()).max(v[2].abs());
    let scale = if largest > 1e300 {
        2f64.powi(-4)
    } else if largest < 1e-290 && largest > 0.0 {
        2f64.powi(600)
    } else {
        1.0
    };
    let v = v.map(|c| c * scale);
    let out: [f64; 3] =
        std::array::from_fn(|r| ((m[r][0] * v[0] + m[r][1] * v[1]) + m[r][2] * v[2]) / scale);
    if out.iter().all(|c| c.is_finite()) {
        Ok(out)
    } else {
        Err(Error::Overflow { argument: what })
    }
}

impl RigidTransform {
    /// The identity transform: no rotation, no translation.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// assert_eq!(RigidTransform::identity().apply([1.0, 2.0, 3.0])?, [1.0, 2.0, 3.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn identity() -> RigidTransform {
        RigidTransform {
            rotation: DQuat::IDENTITY,
            translation: [0.0; 3],
        }
    }

    /// The transform that only rotates (`t = 0`).
    ///
    /// ```
    /// use rotations::{RigidTransform, Rotation};
    /// let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3])?;
    /// let tf = RigidTransform::from_rotation(r);
    /// assert_eq!(tf.translation(), [0.0; 3]);
    /// assert!(tf.rotation().equals(&r, 0.0)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_rotation(rotation: Rotation) -> RigidTransform {
        RigidTransform {
            rotation: canonical(rotation.unit()),
            translation: [0.0; 3],
        }
    }

    /// The transform that only translates (`R = I`); the numbers must be finite.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// let tf = RigidTransform::from_translation([1.0, 2.0, 3.0])?;
    /// assert_eq!(tf.apply([1.0, 1.0, 1.0])?, [2.0, 3.0, 4.0]);
    /// assert!(RigidTransform::from_translation([f64::NAN, 0.0, 0.0]).is_err());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_translation(translation: [f64; 3]) -> Result<RigidTransform, Error> {
        Ok(RigidTransform {
            rotation: DQuat::IDENTITY,
            translation: finite3("translation", translation)?,
        })
    }

    /// The transform `x ↦ R x + t` of a translation `t` and a rotation `R`
    /// (scipy's `from_components(translation, rotation)`: the rotation acts
    /// first, then the translation).
    ///
    /// ```
    /// use rotations::{RigidTransform, Rotation};
    /// let half_turn = Rotation::from_rotation_vector([0.0, 0.0, std::f64::consts::PI])?;
    /// let tf = RigidTransform::from_components([1.0, 0.0, 0.0], half_turn)?;
    /// let p = tf.apply([1.0, 0.0, 0.0])?;
    /// assert!(p[0].abs() < 1e-15 && p[1].abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_components(
        translation: [f64; 3],
        rotation: Rotation,
    ) -> Result<RigidTransform, Error> {
        Ok(RigidTransform {
            rotation: canonical(rotation.unit()),
            translation: finite3("translation", translation)?,
        })
    }

    /// The transform of a 4×4 matrix given as rows: the rotation by the rules
    /// of [`Rotation::from_matrix4_rows`] (a scale is removed, a shear refused
    /// unless `options.orthonormalize`; a non-finite number, a last row other
    /// than exactly `(0, 0, 0, 1)`, a zero scale and a reflection refused),
    /// the translation the last column.
    ///
    /// ```
    /// use rotations::{MatrixOptions, RigidTransform};
    /// let m = [[0.0, -1.0, 0.0, 5.0], [1.0, 0.0, 0.0, 6.0], [0.0, 0.0, 1.0, 7.0], [0.0, 0.0, 0.0, 1.0]];
    /// let tf = RigidTransform::from_matrix4_rows(&m, MatrixOptions::default())?;
    /// assert_eq!(tf.translation(), [5.0, 6.0, 7.0]);
    /// assert_eq!(tf.to_matrix4_rows(), m);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix4_rows(m: &Matrix4, options: MatrixOptions) -> Result<RigidTransform, Error> {
        let rotation = Rotation::from_matrix4_rows(m, options)?;
        RigidTransform::from_components([m[0][3], m[1][3], m[2][3]], rotation)
    }

    /// [`RigidTransform::from_matrix4_rows`] of 16 flat numbers in `layout`
    /// (`ColumnMajor` is three.js `Matrix4.elements` and gl-matrix `mat4`).
    ///
    /// ```
    /// use rotations::{MatrixLayout, MatrixOptions, RigidTransform};
    /// // three.js: new Matrix4().makeRotationZ(Math.PI / 2).setPosition(1, 2, 3).elements
    /// let e = [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0, 1.0];
    /// let tf = RigidTransform::from_matrix4(&e, MatrixLayout::ColumnMajor, MatrixOptions::default())?;
    /// assert_eq!(tf.translation(), [1.0, 2.0, 3.0]);
    /// assert_eq!(tf.to_matrix4(MatrixLayout::ColumnMajor), e);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_matrix4(
        values: &[f64; 16],
        layout: MatrixLayout,
        options: MatrixOptions,
    ) -> Result<RigidTransform, Error> {
        let rotation = Rotation::from_matrix4(values, layout, options)?;
        let m = read_matrix4(values, layout);
        RigidTransform::from_components([m[0][3], m[1][3], m[2][3]], rotation)
    }

    /// The rotation `R`.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// assert_eq!(RigidTransform::identity().rotation().to_quaternion().w, 1.0);
    /// ```
    pub fn rotation(&self) -> Rotation {
        Rotation::from_unit(self.rotation)
    }

    /// The translation `t` (where the origin goes).
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// assert_eq!(RigidTransform::from_translation([1.0, 2.0, 3.0])?.translation(), [1.0, 2.0, 3.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn translation(&self) -> [f64; 3] {
        self.translation
    }

    /// The 4×4 matrix `[[R, t], [0, 1]]` as rows (last row exactly
    /// `(0, 0, 0, 1)`).
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// let m = RigidTransform::from_translation([1.0, 2.0, 3.0])?.to_matrix4_rows();
    /// assert_eq!(m[0], [1.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_matrix4_rows(&self) -> Matrix4 {
        self.rotation().to_matrix4_rows(self.translation)
    }

    /// The 4×4 matrix as 16 flat numbers in `layout` (`ColumnMajor` for
    /// three.js `Matrix4.fromArray`, gl-matrix `mat4` and WebGL).
    ///
    /// ```
    /// use rotations::{MatrixLayout, RigidTransform};
    /// let e = RigidTransform::from_translation([1.0, 2.0, 3.0])?.to_matrix4(MatrixLayout::ColumnMajor);
    /// assert_eq!(e[12..], [1.0, 2.0, 3.0, 1.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_matrix4(&self, layout: MatrixLayout) -> [f64; 16] {
        self.rotation().to_matrix4(layout, self.translation)
    }

    /// `self · other`: `other` acts first, then `self` (the 4×4 product
    /// `M_self M_other`): `R = R_self R_other`, `t = R_self t_other + t_self`.
    /// An error only when the translation overflows.
    ///
    /// ```
    /// use rotations::{QuaternionOrder, RigidTransform, Rotation};
    /// let quarter = Rotation::from_quaternion_array([0.0, 0.0, 1.0, 1.0], QuaternionOrder::Xyzw)?;
    /// let turn = RigidTransform::from_rotation(quarter);
    /// let shift = RigidTransform::from_translation([1.0, 0.0, 0.0])?;
    /// // Shift first, then turn: (1, 0, 0) ↦ (2, 0, 0) ↦ (0, 2, 0).
    /// assert_eq!(turn.compose(&shift)?.apply([1.0, 0.0, 0.0])?, [0.0, 2.0, 0.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn compose(&self, other: &RigidTransform) -> Result<RigidTransform, Error> {
        let r = self.rotation();
        let moved = rotate(
            &r.to_matrix(),
            other.translation,
            "the composed translation",
        )?;
        let translation = add(moved, self.translation, "the composed translation")?;
        Ok(RigidTransform {
            rotation: canonical(r.compose(&other.rotation()).unit()),
            translation,
        })
    }

    /// The inverse transform `x ↦ Rᵀ x − Rᵀ t`. An error only when `Rᵀ t`
    /// overflows (a translation whose components are near `f64::MAX`).
    ///
    /// ```
    /// use rotations::{RigidTransform, Rotation};
    /// let tf = RigidTransform::from_components([1.0, 2.0, 3.0], Rotation::from_rotation_vector([0.1, 0.2, 0.3])?)?;
    /// let round = tf.compose(&tf.inverse()?)?;
    /// assert!(round.equals(&RigidTransform::identity(), 1e-15, 1e-15)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn inverse(&self) -> Result<RigidTransform, Error> {
        let inverse = self.rotation().inverse();
        let back = rotate(
            &inverse.to_matrix(),
            self.translation,
            "the inverse's translation",
        )?;
        Ok(RigidTransform {
            rotation: canonical(inverse.unit()),
            translation: back.map(|v| 0.0 - v),
        })
    }

    /// Transforms a point: `R p + t`. The point must be finite; an error
    /// when the result overflows.
    ///
    /// ```
    /// use rotations::{QuaternionOrder, RigidTransform, Rotation};
    /// let quarter = Rotation::from_quaternion_array([0.0, 0.0, 1.0, 1.0], QuaternionOrder::Xyzw)?;
    /// let tf = RigidTransform::from_components([0.0, 0.0, 1.0], quarter)?;
    /// assert_eq!(tf.apply([1.0, 0.0, 0.0])?, [0.0, 1.0, 1.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn apply(&self, point: [f64; 3]) -> Result<[f64; 3], Error> {
        let point = finite3("point", point)?;
        let rotated = rotate(&self.rotation().to_matrix(), point, "the transformed point")?;
        add(rotated, self.translation, "the transformed point")
    }

    /// True when the rotations are within `rotation_tolerance` radians
    /// (geodesic angle, `q ≡ −q`) and the translations within
    /// `translation_tolerance` (Euclidean distance) of each other. Both
    /// tolerances must be finite and `>= 0`; good defaults are
    /// [`DEFAULT_EQUALS_TOLERANCE`](crate::DEFAULT_EQUALS_TOLERANCE) and
    /// [`DEFAULT_TRANSLATION_TOLERANCE`].
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// let a = RigidTransform::from_translation([1.0, 0.0, 0.0])?;
    /// let b = RigidTransform::from_translation([1.0, 1e-13, 0.0])?;
    /// assert!(a.equals(&b, 0.0, 1e-12)?);
    /// assert!(!a.equals(&b, 0.0, 0.0)?);
    /// assert!(a.equals(&b, -1.0, 0.0).is_err());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn equals(
        &self,
        other: &RigidTransform,
        rotation_tolerance: f64,
        translation_tolerance: f64,
    ) -> Result<bool, Error> {
        let rotation_tolerance = check_named_tolerance("rotationTolerance", rotation_tolerance)?;
        let translation_tolerance =
            check_named_tolerance("translationTolerance", translation_tolerance)?;
        let difference: [f64; 3] =
            std::array::from_fn(|k| self.translation[k] - other.translation[k]);
        // An overflowing difference is infinite: farther than any tolerance.
        let distance = norm::norm(&difference);
        Ok(
            self.rotation().angle_to(&other.rotation()) <= rotation_tolerance
                && distance <= translation_tolerance,
        )
    }
}

impl fmt::Display for RigidTransform {
    /// `RigidTransform(translation=[x, y, z], rotation=Rotation(w=…, x=…, y=…, z=…))`,
    /// numbers written as JavaScript prints them, the quaternion canonical.
    ///
    /// ```
    /// use rotations::RigidTransform;
    /// assert_eq!(
    ///     RigidTransform::from_translation([1.0, 2.5, -3.0])?.to_string(),
    ///     "RigidTransform(translation=[1, 2.5, -3], rotation=Rotation(w=1, x=0, y=0, z=0))"
    /// );
    /// # Ok::<(), rotations::Error>(())
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y, z] = self.translation;
        let q = self.rotation;
        write!(
            f,
            "RigidTransform(translation=[{}, {}, {}], rotation=Rotation(w={}, x={}, y={}, z={}))",
            js_number(x),
            js_number(y),
            js_number(z),
            js_number(q.w),
            js_number(q.x),
            js_number(q.y),
            js_number(q.z)
        )
    }
}
