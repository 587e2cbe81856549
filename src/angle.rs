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
