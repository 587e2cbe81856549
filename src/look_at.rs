//! Look-at: the rotation that points a body axis along a direction and a
//! second body axis as close as possible to an "up" direction (a camera, a
//! character, a turret).

use crate::align::{cross, dot, power_of_two_scale};
use crate::error::Error;
use crate::matrix::quaternion_from_rotation_matrix;
use crate::norm;
use crate::rotation::Rotation;
use crate::swing_twist::unit_axis;

/// A signed coordinate axis of the body: `"+x"`, `"-x"`, `"+y"`, `"-y"`, `"+z"`, `"-z"`.
///
/// ```
/// use rotations::BodyAxis;
/// assert_eq!(BodyAxis::parse("forwardAxis", "-z")?, BodyAxis::MinusZ);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BodyAxis {
    /// `+x`.
    PlusX,
    /// `−x`.
    MinusX,
    /// `+y`.
    PlusY,
    /// `−y`.
    MinusY,
    /// `+z`.
    PlusZ,
    /// `−z`.
    MinusZ,
}

impl BodyAxis {
    /// All six, in the order of their codes (0 = `+x` … 5 = `−z`).
    pub const ALL: [BodyAxis; 6] = [
        BodyAxis::PlusX,
        BodyAxis::MinusX,
        BodyAxis::PlusY,
        BodyAxis::MinusY,
        BodyAxis::PlusZ,
        BodyAxis::MinusZ,
    ];

    /// Parses `"+x"`, `"-x"`, `"+y"`, `"-y"`, `"+z"` or `"-z"`; `option` names
    /// the option in the error (`"forwardAxis"`, `"upAxis"`).
    pub fn parse(option: &'static str, name: &str) -> Result<BodyAxis, Error> {
        BodyAxis::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| Error::UnknownOption {
                option,
                value: name.to_owned(),
                allowed: "\"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\"",
            })
    }

    /// The name `parse` accepts.
    pub fn name(self) -> &'static str {
        ["+x", "-x", "+y", "-y", "+z", "-z"][self as usize]
    }

    /// 0 for x, 1 for y, 2 for z.
    pub fn index(self) -> usize {
        self as usize / 2
    }

    /// +1 or −1.
    pub fn sign(self) -> f64 {
        if (self as usize).is_multiple_of(2) {
            1.0
        } else {
            -1.0
        }
    }

    /// The unit vector.
    pub fn vector(self) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.index()] = self.sign();
        v
    }
}

/// Which body axes [`Rotation::look_at_with`] points: `forward` onto the
/// forward direction, `up` as close as possible to the up direction. The
/// default is the three.js / WebGL camera: forward `−z`, up `+y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LookAtAxes {
    /// The body axis turned onto `forward` (default `−z`).
    pub forward: BodyAxis,
    /// The body axis turned as close as possible to `up` (default `+y`).
    pub up: BodyAxis,
}

impl Default for LookAtAxes {
    fn default() -> Self {
        LookAtAxes {
            forward: BodyAxis::MinusZ,
            up: BodyAxis::PlusY,
        }
    }
}

impl Rotation {
    /// [`Rotation::look_at_with`] for the three.js / WebGL camera: the body's
    /// `−z` onto `forward`, its `+y` as close as possible to `up`.
    ///
    /// ```
    /// use rotations::Rotation;
    /// // A camera looking along +x with +y up: its -z goes to +x.
    /// let r = Rotation::look_at([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])?;
    /// assert_eq!(r.apply([0.0, 0.0, -1.0])?, [1.0, 0.0, 0.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn look_at(forward: [f64; 3], up: [f64; 3]) -> Result<Rotation, Error> {
        Rotation::look_at_with(forward, up, LookAtAxes::default())
    }

    /// The rotation `R` turning the body axis `axes.forward` onto the
    /// direction of `forward` and the body axis `axes.up` as close as
    /// possible to `up` (onto the part of `up` perpendicular to `forward`).
    /// Lengths do not matter. The frame is built from cross products, each
    /// component to about an ulp (fused multiply-adds), and normalised:
    /// `F = forward/|forward|`, `S = (forward × up)/|forward × up|`, `U = S × F`;
    /// `R` maps the body axes `axes.forward`, `axes.up` and their cross
    /// product onto `F`, `U`, `S`, and the matrix is turned into a quaternion
    /// by the normalised Shepperd method. Axis-aligned input gives an exact
    /// answer.
    ///
    /// Errors: `axes.forward` and `axes.up` along the same coordinate axis
    /// ([`Error::SameAxis`]); a zero or non-finite `forward` or `up`;
    /// `forward` and `up` parallel or opposite, which leaves the roll about
    /// `forward` undefined ([`Error::ParallelDirections`], with the angle).
    ///
    /// ```
    /// use rotations::{BodyAxis, LookAtAxes, Rotation};
    /// // glTF / Unity: the body looks along +z.
    /// let axes = LookAtAxes { forward: BodyAxis::PlusZ, up: BodyAxis::PlusY };
    /// let r = Rotation::look_at_with([0.0, 0.0, -3.0], [0.0, 1.0, 0.0], axes)?;
    /// assert_eq!(r.apply([0.0, 0.0, 1.0])?, [0.0, 0.0, -1.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn look_at_with(
        forward: [f64; 3],
        up: [f64; 3],
        axes: LookAtAxes,
    ) -> Result<Rotation, Error> {
        if axes.forward.index() == axes.up.index() {
            return Err(Error::SameAxis {
                forward_axis: axes.forward.name(),
                up_axis: axes.up.name(),
            });
        }
        let f_unit = unit_axis("forward", forward)?;
        unit_axis("up", up)?;
        // Scaled by powers of two (exact) so that the cross product neither
        // overflows nor underflows; it is computed from the input itself, not
        // from the rounded unit forward, so its direction is right to an ulp
        // however small the angle between forward and up.
        let (sf, su) = (power_of_two_scale(forward), power_of_two_scale(up));
        let (f, u) = (forward.map(|x| x * sf), up.map(|x| x * su));
        let c = cross(f, u);
        if dot(c, c) == 0.0 {
            return Err(Error::ParallelDirections {
                angle: norm::norm(&c).atan2(dot(f, u)),
            });
        }
        let side = norm::normalize(c).ok_or(Error::ParallelDirections { angle: 0.0 })?;
        let up_unit =
            norm::normalize(cross(side, f_unit)).ok_or(Error::ParallelDirections { angle: 0.0 })?;
        // The body's third axis, forward × up: a signed coordinate axis.
        let (i, j) = (axes.forward.index(), axes.up.index());
        let k = 3 - i - j;
        let cyclic = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
        let side_sign = axes.forward.sign() * axes.up.sign() * cyclic;
        // R = F aᵀ + U bᵀ + S cᵀ for the signed body axes a, b, c: each column
        // of R is one of ±F, ±U, ±S (no arithmetic but signs).
        let mut m = [[0.0; 3]; 3];
        for row in 0..3 {
            m[row][i] = axes.forward.sign() * f_unit[row];
            m[row][j] = axes.up.sign() * up_unit[row];
            m[row][k] = side_sign * side[row];
        }
        Ok(Rotation::from_unit(quaternion_from_rotation_matrix(&m)))
    }
}
