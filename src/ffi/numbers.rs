//! JS numbers that must be whole: counts, lengths and seeds, checked with the
//! core's errors.

use crate::Error;

/// A JS number that must be a whole number in `[0, max]`.
pub fn whole_number(argument: &'static str, value: f64, max: f64) -> Result<f64, Error> {
    if value.is_finite() && value.fract() != 0.0 {
        return Err(Error::NotWholeNumber { argument, value });
    }
    if !(0.0..=max).contains(&value) {
        return Err(Error::OutOfRange {
            argument: argument.to_owned(),
            value,
            min: 0.0,
            max,
        });
    }
    Ok(value)
}

/// A seed: a whole number in [0, 2⁵³).
pub fn seed_of(seed: f64) -> Result<u64, Error> {
    Ok(whole_number("seed", seed, 9007199254740991.0)? as u64)
}
