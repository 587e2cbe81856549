//! Shared pieces of the fuzz targets (`fuzz_targets/*.rs` only call `run`):
//! turning bytes into numbers, an independent f64 reference for the simple
//! formulas, and the checks every output gets.
//!
//! Numbers come from the input bytes two ways: scalar targets read a tag byte
//! and then either a raw bit pattern (any NaN payload, subnormal, ±0, ±inf),
//! a value of [`SPECIAL`] (possibly nudged by a few ulp) or a small exact
//! number, so that valid rotations are common enough for the round-trip
//! checks; the batch targets reinterpret the whole input as `f64` / `f32`.
//!
//! Every check panics with a message naming the property and the values, so a
//! libFuzzer crash artifact is a self-explaining repro.

pub mod batch;
pub mod check;
pub mod davenport;
pub mod geometry;
pub mod interpolate;
pub mod matrix4;
pub mod parse;
pub mod rigid;
pub mod rotation;

/// Awkward values: signed zeros, NaNs with payloads, infinities, the extremes
/// of the range, subnormals, values near 0, π/2, π and 1.
pub const SPECIAL: [f64; 44] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f64::NAN,
    -f64::NAN,
    f64::from_bits(0x7ff8_dead_beef_0001), // quiet NaN with a payload
    f64::from_bits(0x7ff0_0000_0000_0001), // signalling NaN
    f64::from_bits(0xfff4_0000_0000_0000),
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    2.5e-323,
    1e-310,
    1e308,
    1.7e308,
    1e300,
    1e-300,
    1e150,
    1e-150,
    1e16,
    1e6,
    1e-6,
    1e-8,
    1e-12,
    1e-16,
    f64::EPSILON,
    1.0 + f64::EPSILON,
    1.0 - f64::EPSILON / 2.0,
    std::f64::consts::PI,
    std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_4,
    std::f64::consts::TAU,
    std::f64::consts::FRAC_1_SQRT_2,
    0.1,
    90.0,
    180.0,
    360.0,
    1e-5,
];

/// A cursor over the fuzzer's bytes; reads past the end give zeros.
pub struct Input<'a> {
    data: &'a [u8],
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Input<'a> {
        Input { data }
    }

    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// The bytes not read yet.
    pub fn rest(&self) -> &'a [u8] {
        self.data
    }

    pub fn byte(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    pub fn bool(&mut self) -> bool {
        self.byte() & 1 == 1
    }

    pub fn bytes<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        for b in out.iter_mut() {
            *b = self.byte();
        }
        out
    }

    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.bytes())
    }

    /// Eight bytes as an f64 bit pattern.
    pub fn f64_bits(&mut self) -> f64 {
        f64::from_le_bytes(self.bytes())
    }

    /// A number: raw bits, a special value (maybe nudged), or a small exact one.
    pub fn number(&mut self) -> f64 {
        let tag = self.byte();
        match tag % 8 {
            0 | 1 => self.f64_bits(),
            2 => SPECIAL[self.byte() as usize % SPECIAL.len()],
            3 => -SPECIAL[self.byte() as usize % SPECIAL.len()],
            4 => f64::from(self.byte() as i8) / 16.0,
            5 => f64::from(i16::from_le_bytes(self.bytes())) / 1024.0,
            6 => f64::from(f32::from_le_bytes(self.bytes())),
            _ => {
                let base = SPECIAL[self.byte() as usize % SPECIAL.len()];
                let steps = i64::from(self.byte() as i8);
                nudge(base, steps)
            }
        }
    }

    pub fn numbers<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.number())
    }
}

/// `x` moved by `steps` units in the last place (any bit pattern is a valid f64).
pub fn nudge(x: f64, steps: i64) -> f64 {
    if x.is_finite() {
        f64::from_bits((x.to_bits() as i64).wrapping_add(steps) as u64)
    } else {
        x
    }
}

/// Reinterprets bytes as f64 (little-endian, whole elements only).
pub fn as_f64s(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

/// Reinterprets bytes as f32 (little-endian, whole elements only).
pub fn as_f32s(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}
