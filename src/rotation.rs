//! [`Rotation`], the one core type, and its quaternion form.

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};
use std::ops::Mul;

use crate::angle::positive_zero;
use crate::error::{check_tolerance, finite, Error};
use crate::lanes::{Quat, Real};
use crate::norm;

/// A quaternion with named components, Hamilton convention (`ij = k`), `w` the scalar part.
///
/// ```
/// use rotations::Quaternion;
/// let q = Quaternion { w: 1.0, x: 0.0, y: 0.0, z: 0.0 };
/// assert_eq!(q.w, 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// Scalar part, `cos(θ/2)`.
    pub w: f64,
    /// Vector part along x, `axis.x · sin(θ/2)`.
    pub x: f64,
    /// Vector part along y.
    pub y: f64,
    /// Vector part along z.
    pub z: f64,
}

/// The order of a flat quaternion array. `Xyzw` (three.js, gl-matrix, glam,
/// scipy) is the default; `Wxyz` is the lecture's `(q0, q)`.
///
/// ```
/// use rotations::QuaternionOrder;
/// assert_eq!(QuaternionOrder::parse("wxyz").unwrap(), QuaternionOrder::Wxyz);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum QuaternionOrder {
    /// `[x, y, z, w]`.
    #[default]
    Xyzw,
    /// `[w, x, y, z]`.
    Wxyz,
}

impl QuaternionOrder {
    /// Parses `"xyzw"` or `"wxyz"`.
    pub fn parse(name: &str) -> Result<QuaternionOrder, Error> {
        match name {
            "xyzw" => Ok(QuaternionOrder::Xyzw),
            "wxyz" => Ok(QuaternionOrder::Wxyz),
            _ => Err(Error::UnknownOption {
                option: "order",
                value: name.to_owned(),
                allowed: "\"xyzw\" (the default) or \"wxyz\"",
            }),
        }
    }

    /// The name `parse` accepts.
    pub fn name(self) -> &'static str {
        match self {
            QuaternionOrder::Xyzw => "xyzw",
            QuaternionOrder::Wxyz => "wxyz",
        }
    }

    /// Reads four numbers in this order.
    pub fn read(self, values: [f64; 4]) -> Quaternion {
        let [a, b, c, d] = values;
        match self {
            QuaternionOrder::Xyzw => Quaternion {
                w: d,
                x: a,
                y: b,
                z: c,
            },
            QuaternionOrder::Wxyz => Quaternion {
                w: a,
                x: b,
                y: c,
                z: d,
            },
        }
    }

    /// Writes a quaternion as four numbers in this order.
    pub fn write(self, q: Quaternion) -> [f64; 4] {
        match self {
            QuaternionOrder::Xyzw => [q.x, q.y, q.z, q.w],
            QuaternionOrder::Wxyz => [q.w, q.x, q.y, q.z],
        }
    }
}

/// The default tolerance of [`Rotation::equals`], in radians.
pub const DEFAULT_EQUALS_TOLERANCE: f64 = 1e-12;

/// A rotation in 3D: active, right-handed, acting on column vectors (`v' = R v`).
///
/// Stored as a unit quaternion (`glam::DQuat`); every constructor validates
/// its input and returns a [`Result`]. Outputs are canonical (`w >= 0`).
///
/// ```
/// use rotations::{Rotation, EulerSequence};
/// use std::f64::consts::FRAC_PI_2;
/// let r = Rotation::from_rotation_vector([0.0, 0.0, FRAC_PI_2])?;
/// let v = r.apply([1.0, 0.0, 0.0])?;
/// assert!((v[1] - 1.0).abs() < 1e-15);
/// let euler = r.to_euler(EulerSequence::parse("ZYX")?);
/// assert!((euler.angles[0] - FRAC_PI_2).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Rotation {
    /// Unit norm (to rounding); either sign.
    quaternion: DQuat,
}

impl Default for Rotation {
    fn default() -> Self {
        Rotation::IDENTITY
    }
}

/// Negates `q` when needed so that `w > 0`, or for `w == 0` the first
/// non-zero of x, y, z is positive. No component is −0.0 afterwards.
#[inline]
pub(crate) fn canonical(q: DQuat) -> DQuat {
    if q.w != 0.0 {
        let c = canonical_lanes(Quat {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        });
        DQuat::from_xyzw(c.x, c.y, c.z, c.w)
    } else {
        canonical_half_turn(q)
    }
}

/// `canonical` for lanes whose `w` is not zero: multiply by the sign of `w`
/// (branch-free), adding 0.0 to clear −0.0.
#[inline(always)]
pub(crate) fn canonical_lanes<R: Real>(q: Quat<R>) -> Quat<R> {
    let s = q.w.sign();
    Quat {
        w: (q.w * s).positive_zero(),
        x: (q.x * s).positive_zero(),
        y: (q.y * s).positive_zero(),
        z: (q.z * s).positive_zero(),
    }
}

/// `q / |q|` per lane, and per lane whether `|q|²` needed no rescaling (the
/// plain case: finite, in (1e-290, 1e290)); other lanes must take the
/// general path. One division and a multiply per component.
#[inline(always)]
pub(crate) fn normalize_lanes<R: Real>(q: Quat<R>) -> (Quat<R>, R::Mask) {
    let n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    let plain = n2.gt(R::splat(1e-290)) & n2.lt(R::splat(1e290));
    (q.scale(R::splat(1.0) / n2.sqrt()), plain)
}

/// `canonical` for w = 0: the first non-zero of x, y, z decides.
#[cold]
#[inline(never)]
fn canonical_half_turn(q: DQuat) -> DQuat {
    let flip = if q.x != 0.0 {
        q.x < 0.0
    } else if q.y != 0.0 {
        q.y < 0.0
    } else {
        q.z < 0.0
    };
    let q = if flip { -q } else { q };
    DQuat::from_xyzw(
        positive_zero(q.x),
        positive_zero(q.y),
        positive_zero(q.z),
        positive_zero(q.w),
    )
}

impl Rotation {
    /// The identity rotation.
    pub const IDENTITY: Rotation = Rotation {
        quaternion: DQuat::IDENTITY,
    };

    /// The identity rotation.
    ///
    /// ```
    /// use rotations::Rotation;
    /// assert_eq!(Rotation::identity().to_quaternion().w, 1.0);
    /// ```
    pub fn identity() -> Rotation {
        Rotation::IDENTITY
    }

    /// Wraps a quaternion already known to have unit norm (crate use only).
    pub(crate) fn from_unit(quaternion: DQuat) -> Rotation {
        Rotation { quaternion }
    }

    /// The stored unit quaternion, either sign (crate use only).
    pub(crate) fn unit(&self) -> DQuat {
        self.quaternion
    }

    /// The rotation of a quaternion `{w, x, y, z}` (Hamilton). Any non-zero
    /// finite quaternion is accepted and normalised; `q` and `−q` give the same rotation.
    ///
    /// ```
    /// use rotations::{Quaternion, Rotation};
    /// let r = Rotation::from_quaternion(Quaternion { w: 2.0, x: 0.0, y: 0.0, z: 0.0 })?;
    /// assert_eq!(r.to_quaternion(), Quaternion { w: 1.0, x: 0.0, y: 0.0, z: 0.0 });
    /// # Ok::<(), rotations::Error>(())
    /// ```
    #[inline]
    pub fn from_quaternion(q: Quaternion) -> Result<Rotation, Error> {
        let (unit, plain) = normalize_lanes(Quat {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        });
        if plain {
            Ok(Rotation {
                quaternion: DQuat::from_xyzw(unit.x, unit.y, unit.z, unit.w),
            })
        } else {
            Rotation::from_unusual_quaternion(q)
        }
    }

    /// `from_quaternion` for non-finite, zero, tiny or huge quaternions.
    #[cold]
    #[inline(never)]
    fn from_unusual_quaternion(q: Quaternion) -> Result<Rotation, Error> {
        let names = [
            "quaternion.w",
            "quaternion.x",
            "quaternion.y",
            "quaternion.z",
        ];
        let values = [q.w, q.x, q.y, q.z];
        for (name, value) in names.iter().zip(values) {
            finite(|| (*name).to_owned(), value)?;
        }
        let [w, x, y, z] = norm::normalize(values).ok_or_else(|| Error::ZeroLength {
            argument: "quaternion",
        })?;
        Ok(Rotation {
            quaternion: DQuat::from_xyzw(x, y, z, w),
        })
    }

    /// The rotation of four numbers in the given order (`Xyzw` or `Wxyz`).
    ///
    /// ```
    /// use rotations::{QuaternionOrder, Rotation};
    /// let a = Rotation::from_quaternion_array([0.0, 0.0, 0.0, 1.0], QuaternionOrder::Xyzw)?;
    /// let b = Rotation::from_quaternion_array([1.0, 0.0, 0.0, 0.0], QuaternionOrder::Wxyz)?;
    /// assert!(a.equals(&b, 0.0)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_quaternion_array(
        values: [f64; 4],
        order: QuaternionOrder,
    ) -> Result<Rotation, Error> {
        Rotation::from_quaternion(order.read(values))
    }

    /// The rotation of a glam quaternion (normalised; must be finite and non-zero).
    pub fn from_dquat(q: DQuat) -> Result<Rotation, Error> {
        Rotation::from_quaternion(Quaternion {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        })
    }

    /// The canonical unit quaternion: `w >= 0`, and for `w == 0` the first
    /// non-zero of x, y, z positive.
    ///
    /// ```
    /// use rotations::{Quaternion, Rotation};
    /// let r = Rotation::from_quaternion(Quaternion { w: -1.0, x: 0.0, y: 0.0, z: 0.0 })?;
    /// assert_eq!(r.to_quaternion(), Quaternion { w: 1.0, x: 0.0, y: 0.0, z: 0.0 });
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_quaternion(&self) -> Quaternion {
        let q = canonical(self.quaternion);
        Quaternion {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        }
    }

    /// The canonical unit quaternion as four numbers in the given order.
    pub fn to_quaternion_array(&self, order: QuaternionOrder) -> [f64; 4] {
        order.write(self.to_quaternion())
    }

    /// The canonical unit quaternion as a glam `DQuat`.
    pub fn to_dquat(&self) -> DQuat {
        canonical(self.quaternion)
    }

    /// `self · other`: `other` acts first, then `self` (like matrix products `R1 R2`).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::from_rotation_vector([0.3, 0.0, 0.0])?;
    /// let b = Rotation::from_rotation_vector([0.4, 0.0, 0.0])?;
    /// assert!((a.compose(&b).angle_to(&Rotation::identity()) - 0.7).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn compose(&self, other: &Rotation) -> Rotation {
        Rotation {
            quaternion: renormalize(product(self.quaternion, other.quaternion)),
        }
    }

    /// The inverse rotation (the conjugate quaternion, the transposed matrix).
    ///
    /// ```
    /// use rotations::Rotation;
    /// let r = Rotation::from_rotation_vector([0.1, 0.2, 0.3])?;
    /// assert!(r.compose(&r.inverse()).equals(&Rotation::identity(), 1e-15)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn inverse(&self) -> Rotation {
        Rotation {
            quaternion: self.quaternion.conjugate(),
        }
    }

    /// `self⁻¹ · other`: the rotation from `self` to `other`, expressed in
    /// `self`'s frame (the lecture's `¹R₂ = ᴮR₁ᵀ ᴮR₂`).
    ///
    /// ```
    /// use rotations::Rotation;
    /// use std::f64::consts::FRAC_PI_2;
    /// let r1 = Rotation::from_rotation_vector([FRAC_PI_2, 0.0, 0.0])?;
    /// let r2 = Rotation::from_rotation_vector([0.0, FRAC_PI_2, 0.0])?;
    /// let d = r1.difference(&r2).to_axis_angle();
    /// assert!((d.angle - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn difference(&self, other: &Rotation) -> Rotation {
        self.inverse().compose(other)
    }

    /// Rotates a vector: `R v`. The vector must be finite; the result is
    /// exact to rounding for every magnitude up to `f64::MAX`.
    ///
    /// ```
    /// use rotations::{Quaternion, Rotation};
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// let r = Rotation::from_quaternion(Quaternion { w: h, x: 0.0, y: h, z: 0.0 })?;
    /// let v = r.apply([1.0, 0.0, 0.0])?;
    /// assert!(v[0].abs() < 1e-15 && (v[2] + 1.0).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    #[inline]
    pub fn apply(&self, vector: [f64; 3]) -> Result<[f64; 3], Error> {
        let largest = vector[0].abs().max(vector[1].abs()).max(vector[2].abs());
        // The plain case: finite (NaN fails the comparisons) and far from
        // overflow and underflow.
        if largest < 1e150
            && (largest > 1e-150 || largest == 0.0)
            && vector.iter().all(|v| v.is_finite())
        {
            return Ok(
                rotate_by_quaternion(self.quaternion, DVec3::from_array(vector))
                    .to_array()
                    .map(positive_zero),
            );
        }
        self.apply_unusual(vector)
    }

    /// `apply` for non-finite, huge or tiny vectors.
    #[cold]
    #[inline(never)]
    fn apply_unusual(&self, vector: [f64; 3]) -> Result<[f64; 3], Error> {
        for (i, value) in vector.iter().enumerate() {
            finite(|| format!("vector[{i}]"), *value)?;
        }
        let largest = vector.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        // Scale huge and tiny vectors by a power of two (exact) so that no
        // intermediate overflows or loses bits to underflow.
        let scale = if largest > 1e150 {
            2f64.powi(-600)
        } else if largest < 1e-150 && largest > 0.0 {
            2f64.powi(600)
        } else {
            1.0
        };
        let v = DVec3::from_array(vector) * scale;
        let rotated = rotate_by_quaternion(self.quaternion, v) / scale;
        let out = rotated.to_array().map(positive_zero);
        if out.iter().all(|x| x.is_finite()) {
            Ok(out)
        } else {
            Err(Error::Overflow {
                argument: "rotated vector",
            })
        }
    }

    /// The geodesic angle between two rotations, in [0, π] radians: the angle
    /// of `self⁻¹ · other`, `2·atan2(|vec(ā b)|, |(ā b).w|)`: exact near 0 and
    /// near π, and blind to the stored quaternions' last-ulp norm.
    ///
    /// ```
    /// use rotations::Rotation;
    /// let a = Rotation::from_rotation_vector([0.0, 0.0, 179f64.to_radians()])?;
    /// let b = Rotation::from_rotation_vector([0.0, 0.0, -179f64.to_radians()])?;
    /// assert!((a.angle_to(&b).to_degrees() - 2.0).abs() < 1e-12);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn angle_to(&self, other: &Rotation) -> f64 {
        // Rotations 180° apart can round an ulp above π: the range is [0, π].
        rotation_angle_between(self.quaternion, other.quaternion).min(std::f64::consts::PI)
    }

    /// True when the two rotations are within `tolerance` radians of each
    /// other (geodesic angle); `q` and `−q` are equal. The tolerance must be
    /// finite and `>= 0`; [`DEFAULT_EQUALS_TOLERANCE`] is a good default.
    ///
    /// ```
    /// use rotations::{Quaternion, Rotation};
    /// let a = Rotation::from_quaternion(Quaternion { w: 0.0, x: 1.0, y: 0.0, z: 0.0 })?;
    /// let b = Rotation::from_quaternion(Quaternion { w: 0.0, x: -1.0, y: 0.0, z: 0.0 })?;
    /// assert!(a.equals(&b, 0.0)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn equals(&self, other: &Rotation, tolerance: f64) -> Result<bool, Error> {
        let tolerance = check_tolerance(tolerance)?;
        Ok(self.angle_to(other) <= tolerance)
    }
}

impl Mul for Rotation {
    type Output = Rotation;
    /// `a * b` is [`a.compose(&b)`](Rotation::compose).
    fn mul(self, rhs: Rotation) -> Rotation {
        self.compose(&rhs)
    }
}

/// The rotation angle between the rotations of two quaternions, in [0, π]:
/// `2·atan2(|vec(ā b)|, |(ā b).w|)`. Both parts scale with |a|·|b|, so the
/// angle does not depend on the quaternions' norms (a unit quaternion an ulp
/// short of norm 1 is still 0 rad from its normalised copy) nor on their signs.
pub(crate) fn rotation_angle_between(a: DQuat, b: DQuat) -> f64 {
    let w = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    let vector = [
        a.w * b.x - b.w * a.x - (a.y * b.z - a.z * b.y),
        a.w * b.y - b.w * a.y - (a.z * b.x - a.x * b.z),
        a.w * b.z - b.w * a.z - (a.x * b.y - a.y * b.x),
    ];
    2.0 * crate::fastmath::atan2(norm::norm(&vector), w.abs())
}

/// `R v` for the rotation of any non-zero quaternion `q` (not necessarily
/// unit): `v + s·(w (u × v) + u × (u × v))` with `s = 2/|q|²`.
#[inline]
pub(crate) fn rotate_by_quaternion(q: DQuat, v: DVec3) -> DVec3 {
    let [x, y, z] = rotate_lanes(
        Quat {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        },
        [v.x, v.y, v.z],
    );
    DVec3::new(x, y, z)
}

/// [`rotate_by_quaternion`] per lane.
#[inline(always)]
pub(crate) fn rotate_lanes<R: Real>(q: Quat<R>, v: [R; 3]) -> [R; 3] {
    let cross = |a: [R; 3], b: [R; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let u = [q.x, q.y, q.z];
    let s = R::splat(2.0) / (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    let uv = cross(u, v);
    let uuv = cross(u, uv);
    // Written out rather than with array `map`, which LLVM does not inline
    // in the batch kernel at the package build's inline threshold.
    let component = |k: usize| v[k] + (uv[k] * q.w + uuv[k]) * s;
    [component(0), component(1), component(2)]
}

/// `a · b` (Hamilton) with the grouping of [`Quat::mul`]: `q · q⁻¹` and
/// `q⁻¹ · q` have a vector part of exactly 0. Every product of rotations in
/// the crate (compose, difference, the batch kernels, the JS layer's copy in
/// `js/src/formulas.ts`) uses this grouping, so their bits agree.
#[inline(always)]
pub(crate) fn product(a: DQuat, b: DQuat) -> DQuat {
    let p = Quat {
        w: a.w,
        x: a.x,
        y: a.y,
        z: a.z,
    }
    .mul(Quat {
        w: b.w,
        x: b.x,
        y: b.y,
        z: b.z,
    });
    DQuat::from_xyzw(p.x, p.y, p.z, p.w)
}

/// Restores unit norm after a product (rounding drift only, never zero).
pub(crate) fn renormalize(q: DQuat) -> DQuat {
    let (unit, plain) = normalize_lanes(Quat {
        w: q.w,
        x: q.x,
        y: q.y,
        z: q.z,
    });
    if plain {
        DQuat::from_xyzw(unit.x, unit.y, unit.z, unit.w)
    } else {
        q
    }
}
