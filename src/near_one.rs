//! `2/n2` and `1/√n2` without division or square root for squared norms
//! `n2` within a few ulp of 1 (unit quaternions and their products), bit for
//! bit what the division and the square root give: the batch kernels' plain
//! case skips that work and the results do not change. The tests below check
//! every `n2` of the range.

use crate::lanes::Real;

/// How far from 1 a squared norm `n2` may be for [`two_over_near_one`] and
/// [`inverse_sqrt_near_one`]: `|n2 − 1| <= 2⁻³⁴`. Unit quaternions and
/// their products are within a few ulp of 1.
pub(crate) const NEAR_ONE: f64 = 1.0 / (1u64 << 34) as f64;

/// The numbers [`near_one`], [`two_over_near_one`] and
/// [`inverse_sqrt_near_one`] work with, as values: a kernel can make them
/// once before its loop with `core::hint::black_box`, so that the engine
/// keeps them in registers instead of building each vector constant again on
/// every pass (the same operations, the same bits).
#[derive(Clone, Copy)]
pub(crate) struct NearOneConstants<R> {
    one: R,
    near: R,
    two: R,
    two_and_more: R,
    half: R,
    below_half_ulp: R,
    one_and_half: R,
    two_and_half: R,
}

impl<R: Real> NearOneConstants<R> {
    /// The constants, each in every lane.
    #[inline(always)]
    pub(crate) fn new() -> Self {
        NearOneConstants {
            one: R::splat(1.0),
            near: R::splat(NEAR_ONE),
            two: R::splat(2.0),
            two_and_more: R::splat(2.0 + 1.0 / (1u64 << 20) as f64),
            half: R::splat(0.5),
            below_half_ulp: R::splat(1.0 / (1u64 << 53) as f64 - 1.0 / (1u128 << 72) as f64),
            one_and_half: R::splat(1.5),
            two_and_half: R::splat(2.5),
        }
    }
}

/// Per lane: `|n2 − 1| <= NEAR_ONE` (false for NaN).
#[inline(always)]
pub(crate) fn near_one<R: Real>(n2: R, k: &NearOneConstants<R>) -> R::Mask {
    (n2 - k.one).abs().le(k.near)
}

/// `2 / n2` for `n2` [`near_one`], bit for bit (the tests of this module check
/// every such `n2`), with no division: `1 − n2` is exact there, and
/// `2 + (2 + 2⁻²⁰)(1 − n2)` is `2/n2 = 2 + 2(1 − n2) + 2(1 − n2)² + …`
/// rounded once, the `2⁻²⁰` standing in for the positive square term at
/// the ties of `n2 < 1`.
#[inline(always)]
pub(crate) fn two_over_near_one<R: Real>(n2: R, k: &NearOneConstants<R>) -> R {
    k.two + k.two_and_more * (k.one - n2)
}

/// `1 / √n2` (the square root rounded, then the quotient) for `n2`
/// [`near_one`], bit for bit (the tests of this module check every such
/// `n2`), with no square root or division. With `t = n2 − 1` (exact, a
/// multiple of 2⁻⁵³), the two roundings make it `1 − ⌊t/2⌋` with `⌊·⌋` down
/// to a multiple of 2⁻⁵²: `t/2 − (2⁻⁵³ − 2⁻⁷²)` (exact) added to 1.5 rounds
/// to `1.5 + ⌊t/2⌋`, and 2.5 minus that is exact.
#[inline(always)]
pub(crate) fn inverse_sqrt_near_one<R: Real>(n2: R, k: &NearOneConstants<R>) -> R {
    let t = n2 - k.one;
    k.two_and_half - ((t * k.half - k.below_half_ulp) + k.one_and_half)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every `n2` with `|n2 − 1| <= NEAR_ONE` (2¹⁸ above 1, 2¹⁹ below), and
    /// that the range ends where it should.
    fn each_near_one(mut check: impl FnMut(f64)) {
        let mut count = 0;
        for k in 0..=(1u64 << 19) {
            for n2 in [
                1.0 + k as f64 * f64::EPSILON,
                1.0 - k as f64 * f64::EPSILON / 2.0,
            ] {
                if near_one(n2, &NearOneConstants::new()) {
                    check(n2);
                    count += 1;
                }
            }
        }
        assert_eq!(count, (1 << 18) + 1 + (1 << 19) + 1);
        assert!(
            !near_one(1.0 + (NEAR_ONE + f64::EPSILON), &NearOneConstants::new())
                && !near_one(f64::NAN, &NearOneConstants::new())
        );
    }

    #[test]
    fn two_over_near_one_is_the_division() {
        each_near_one(|n2| {
            assert_eq!(
                two_over_near_one(n2, &NearOneConstants::new()).to_bits(),
                (2.0 / n2).to_bits(),
                "{n2}"
            )
        });
    }

    #[test]
    fn inverse_sqrt_near_one_is_the_square_root_and_the_division() {
        each_near_one(|n2| {
            assert_eq!(
                inverse_sqrt_near_one(n2, &NearOneConstants::new()).to_bits(),
                (1.0 / n2.sqrt()).to_bits(),
                "{n2}"
            )
        });
    }
}
