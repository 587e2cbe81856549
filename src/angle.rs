//! Angle units and wrapping.

/// The unit of angles on input and output. Radians unless asked otherwise.
///
/// ```
/// use rotations::AngleUnit;
/// assert_eq!(AngleUnit::Degrees.to_radians(180.0), std::f64::consts::PI);
/// assert_eq!(AngleUnit::Degrees.from_radians(std::f64::consts::FRAC_PI_2), 90.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum AngleUnit {
    /// Radians (the default).
    #[default]
    Radians,
    /// Degrees.
    Degrees,
}

impl AngleUnit {
    /// `Degrees` when `degrees` is true, else `Radians` (the JavaScript `{ degrees }` option).
    pub fn from_degrees_flag(degrees: bool) -> AngleUnit {
        if degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        }
    }

    /// Converts an angle in this unit to radians. Degrees are first reduced
    /// exactly modulo 360, so huge degree angles lose no accuracy.
    pub fn to_radians(self, angle: f64) -> f64 {
        match self {
            AngleUnit::Radians => angle,
            AngleUnit::Degrees if angle.is_finite() => (angle % 360.0).to_radians(),
            AngleUnit::Degrees => angle,
        }
    }

    /// Converts a length in this unit to radians without reduction (for the
    /// components of a rotation vector, whose direction must be kept).
    pub fn to_radians_unreduced(self, value: f64) -> f64 {
        match self {
            AngleUnit::Radians => value,
            AngleUnit::Degrees => value.to_radians(),
        }
    }

    /// Converts a rotation vector in this unit to radians. In degrees its
    /// length is first reduced exactly modulo 360 (like [`to_radians`](Self::to_radians)
    /// does for an angle) and the direction kept, so a long vector loses no
    /// accuracy: (0, 0, 1e20)° is 280° (−80°) about z, (0, 0, 720000.5)° is
    /// exactly 0.5°. The reduced length lies in (−180°, 180°] (a negative one
    /// turns the other way about the same direction). Vectors shorter than
    /// 360°, and non-finite ones (left to the constructor to refuse), are
    /// converted component by component.
    ///
    /// ```
    /// use rotations::AngleUnit;
    /// assert_eq!(AngleUnit::Degrees.rotation_vector_to_radians([0.0, 0.0, 720000.5]), [0.0, 0.0, 0.5f64.to_radians()]);
    /// assert_eq!(AngleUnit::Degrees.rotation_vector_to_radians([0.0, 0.0, 1e20]), [0.0, 0.0, (-80f64).to_radians()]);
    /// ```
    pub fn rotation_vector_to_radians(self, vector: [f64; 3]) -> [f64; 3] {
        match self {
            AngleUnit::Radians => vector,
            AngleUnit::Degrees => {
                let length = if vector.iter().all(|v| v.is_finite()) {
                    crate::norm::norm(&vector)
                } else {
                    f64::NAN
                };
                if !(length.is_finite() && length >= 360.0) {
                    return vector.map(f64::to_radians);
                }
                // `%` and the turn subtracted are exact; the result in
                // (−180°, 180°] is the shortest angle to convert (its radians
                // rounded the least); v / length is the unit direction to an ulp.
                let reduced = length % 360.0;
                let reduced = if reduced > 180.0 {
                    reduced - 360.0
                } else {
                    reduced
                };
                vector.map(|v| (v / length * reduced).to_radians())
            }
        }
    }

    /// Converts an angle in radians to this unit.
    pub fn from_radians(self, angle: f64) -> f64 {
        match self {
            AngleUnit::Radians => angle,
            AngleUnit::Degrees => angle.to_degrees(),
        }
    }
}

/// Turns −0.0 into +0.0 and leaves every other value alone.
#[inline]
pub(crate) fn positive_zero(value: f64) -> f64 {
    value + 0.0
}
