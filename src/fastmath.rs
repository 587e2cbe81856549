//! `sin`, `cos` and `atan2` as short polynomials that the compiler inlines
//! into the conversion loops (and vectorises with SIMD): sin and cos within
//! one ulp of the platform's, atan2 within two (the reduced argument's
//! rounding shows when `atan(c) + atan(t)` cancels). Every conversion of the crate uses these, so the scalar API and
//! the batch kernels compute the same bits. The constants come from
//! `scripts/fastmath_constants.py` (mpmath); the polynomials are Taylor
//! series cut where the next term is below 1e-19 relative.
//!
//! `sin_cos` reduces by multiples of π/2 with a three-part Cody-Waite split
//! (exact for |x| < 2¹⁹·π/2) and hands larger arguments to the platform's
//! `sin`/`cos`. `atan2` reduces to `atan` on [−tan(π/24), tan(π/24)] with
//! `atan(z) = atan(c) + atan((z − c)/(1 + z c))` for four breakpoints `c`.

use crate::lanes::Real;

/// Cody-Waite split of π/2 (33, 33 and 53 significant bits).
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487959506e-21;
const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: adding and subtracting it rounds to an integer.
const ROUNDING_MAGIC: f64 = 6755399441055744.0;
/// Below this |x| the reduction is exact enough (|k| < 2¹⁹).
const REDUCTION_LIMIT: f64 = 823_549.6;

/// sin(r) for |r| ≤ π/4: r + r³·S(r²), Taylor to r¹⁷.
#[inline(always)]
fn sin_kernel<R: Real>(r: R) -> R {
    let k = R::splat;
    let z = r * r;
    let s = k(-1.0 / 6.0)
        + z * (k(1.0 / 120.0)
            + z * (k(-1.0 / 5040.0)
                + z * (k(1.0 / 362880.0)
                    + z * (k(-1.0 / 39916800.0)
                        + z * (k(1.0 / 6227020800.0)
                            + z * (k(-1.0 / 1307674368000.0) + z * k(1.0 / 355687428096000.0)))))));
    r + r * z * s
}

/// cos(r) for |r| ≤ π/4: 1 − r²/2 + r⁴·C(r²), Taylor to r¹⁸, with the
/// rounding error of 1 − r²/2 carried separately.
#[inline(always)]
fn cos_kernel<R: Real>(r: R) -> R {
    let k = R::splat;
    let z = r * r;
    let c = k(1.0 / 24.0)
        + z * (k(-1.0 / 720.0)
            + z * (k(1.0 / 40320.0)
                + z * (k(-1.0 / 3628800.0)
                    + z * (k(1.0 / 479001600.0)
                        + z * (k(-1.0 / 87178291200.0)
                            + z * (k(1.0 / 20922789888000.0)
                                + z * k(-1.0 / 6402373705728000.0)))))));
    let half = k(0.5) * z;
    let w = k(1.0) - half;
    w + (((k(1.0) - w) - half) + z * z * c)
}

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < REDUCTION_LIMIT) {
        return slow_sin_cos(x);
    }
    sin_cos_lanes(x)
}

/// True per lane when [`sin_cos_lanes`] applies (|x| below the reduction limit).
#[inline(always)]
pub(crate) fn sin_cos_applies<R: Real>(x: R) -> R::Mask {
    x.abs().lt(R::splat(REDUCTION_LIMIT))
}

/// Rounds to the nearest integer, ties to even, by adding and removing
/// 1.5·2⁵² (exact for |y| < 2⁵¹; no call to rint on targets without a
/// rounding instruction).
#[inline(always)]
fn round_to_integer<R: Real>(y: R) -> R {
    (y + R::splat(ROUNDING_MAGIC)) - R::splat(ROUNDING_MAGIC)
}

/// `(sin x, cos x)` per lane, for |x| below the reduction limit. Branch-free:
/// the quadrant's swaps and signs are selects.
#[inline(always)]
pub(crate) fn sin_cos_lanes<R: Real>(x: R) -> (R, R) {
    let k = round_to_integer(x * R::splat(FRAC_2_PI));
    let r = ((x - k * R::splat(P1)) - k * R::splat(P2)) - k * R::splat(P3);
    let (s, c) = (sin_kernel(r), cos_kernel(r));
    // Quadrant k mod 4 from exact float arithmetic on the integer k: odd when
    // k/2 is not an integer; ≥ 2 when k/4 − floor(k/4) ≥ 1/2, with
    // floor(k/4) = round(k/4 − 3/8) (k/4 is a multiple of 1/4, so no ties).
    let half = k * R::splat(0.5);
    let odd = !round_to_integer(half).eq(half);
    let quarter = k * R::splat(0.25);
    let high = (quarter - round_to_integer(quarter - R::splat(0.375))).gt(R::splat(0.375));
    // (s, c), (c, −s), (−s, −c), (−c, s)
    let (s, c) = (R::select(odd, c, s), R::select(odd, -s, c));
    (R::select(high, -s, s), R::select(high, -c, c))
}

/// [`sin_cos_lanes`] for `x` in [−0, π/2] (beyond by rounding is fine: up
/// to just below 3π/4), with its bits: there the quadrant `k` is 0 or 1, so
/// one select pair replaces the quadrant arithmetic.
#[inline(always)]
pub(crate) fn sin_cos_first_quadrant_lanes<R: Real>(x: R) -> (R, R) {
    let k = round_to_integer(x * R::splat(FRAC_2_PI));
    let r = ((x - k * R::splat(P1)) - k * R::splat(P2)) - k * R::splat(P3);
    let (s, c) = (sin_kernel(r), cos_kernel(r));
    let odd = k.gt(R::splat(0.5));
    (R::select(odd, c, s), R::select(odd, -s, c))
}

#[cold]
#[inline(never)]
fn slow_sin_cos(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// `sin x`.
#[inline(always)]
pub(crate) fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// `cos x`.
#[inline(always)]
pub(crate) fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

/// Breakpoints c_j = f64(tan(jπ/12)) and atan(c_j) as hi + lo.
const ATAN_C: [f64; 4] = [0.0, 0.2679491924311227, 0.5773502691896257, 1.0];
const ATAN_HI: [f64; 4] = [
    0.0,
    0.2617993877991494,
    0.5235987755982988,
    std::f64::consts::FRAC_PI_4,
];
const ATAN_LO: [f64; 4] = [
    0.0,
    1.8752499114174e-17,
    3.2330503585443845e-17,
    3.061616997868383e-17,
];
/// Switch points tan((2j+1)π/24).
const ATAN_SWITCH: [f64; 3] = [0.13165249758739586, 0.41421356237309503, 0.7673269879789604];
const FRAC_PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const FRAC_PI_2_LO: f64 = 6.123233995736766e-17;
const PI_HI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.2246467991473532e-16;

/// atan(z) for z in [0, 1], per lane.
#[inline(always)]
fn atan_unit<R: Real>(z: R) -> R {
    let k = R::splat;
    // The breakpoint nearest z, branch-free: one of three one-hot masks
    // keeps its entry (a bitwise and in lanes), the others give +0 (entry 0
    // of every table is 0), and adding zeros is exact.
    let above = ATAN_SWITCH.map(|s| z.gt(k(s)));
    let one_hot = [above[0] & !above[1], above[1] & !above[2], above[2]];
    let pick = |table: [f64; 4]| {
        R::keep(one_hot[0], k(table[1]))
            + R::keep(one_hot[1], k(table[2]))
            + R::keep(one_hot[2], k(table[3]))
    };
    let c = pick(ATAN_C);
    let t = (z - c) / (k(1.0) + z * c);
    let u = t * t;
    let series = k(-1.0 / 3.0)
        + u * (k(1.0 / 5.0)
            + u * (k(-1.0 / 7.0)
                + u * (k(1.0 / 9.0)
                    + u * (k(-1.0 / 11.0)
                        + u * (k(1.0 / 13.0)
                            + u * (k(-1.0 / 15.0) + u * (k(1.0 / 17.0) + u * k(-1.0 / 19.0))))))));
    pick(ATAN_HI) + (pick(ATAN_LO) + (t + t * u * series))
}

/// `atan2(y, x)` in (−π, π], the angle of the point (x, y).
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    if !(x.abs() < f64::INFINITY && y.abs() < f64::INFINITY) {
        return slow_atan2(y, x);
    }
    atan2_lanes(y, x)
}

/// `atan2(y, x)` per lane for finite x and y (signed zeros included, with
/// IEEE's results: atan2(±0, +0) = ±0, atan2(±0, −0) = ±π).
#[inline(always)]
pub(crate) fn atan2_lanes<R: Real>(y: R, x: R) -> R {
    let k = R::splat;
    let (a, _) = first_quadrant_atan2_lanes(y.abs(), x.abs());
    let a = R::select(x.is_sign_negative(), (k(PI_HI) - a) + k(PI_LO), a);
    a.negated_by_sign_of(y)
}

/// For finite `y, x >= +0` (zeros positive): `(atan2(y, x), atan2(min, max))`, the angle and
/// its distance from the nearer axis, from one `atan` (what
/// [`atan2_lanes`] computes on the way, with the same bits).
#[inline(always)]
pub(crate) fn first_quadrant_atan2_lanes<R: Real>(y: R, x: R) -> (R, R) {
    let k = R::splat;
    let swap = y.gt(x);
    let zeros = x.eq(k(0.0)) & y.eq(k(0.0));
    // min / max, or +0 / 1 for two zeros (both +0 here, neither NaN: the
    // plain min and max apply, and max + 1 = 1).
    let z = y.min_plain(x) / (y.max_plain(x) + R::keep(zeros, k(1.0)));
    let nearer = atan_unit(z);
    let angle = R::select(swap, (k(FRAC_PI_2_HI) - nearer) + k(FRAC_PI_2_LO), nearer);
    (angle, nearer)
}

#[cold]
#[inline(never)]
fn slow_atan2(y: f64, x: f64) -> f64 {
    y.atan2(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of `b` (its binade's spacing).
    fn ulps(a: f64, b: f64) -> f64 {
        let spacing = if b == 0.0 {
            f64::from_bits(1)
        } else {
            f64::from_bits(b.abs().to_bits() + 1) - b.abs()
        };
        (a - b).abs() / spacing
    }

    #[test]
    fn first_quadrant_sin_cos_has_the_general_bits() {
        let mut xs = vec![
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            1e-300,
            std::f64::consts::FRAC_PI_4,
        ];
        for edge in [
            std::f64::consts::FRAC_PI_4,
            std::f64::consts::FRAC_PI_2,
            0.75 * std::f64::consts::PI,
        ] {
            let mut x = edge;
            for _ in 0..64 {
                xs.push(x);
                xs.push(f64::from_bits(
                    edge.to_bits() - (x.to_bits() - edge.to_bits()) - 1,
                ));
                x = f64::from_bits(x.to_bits() + 1);
            }
        }
        xs.extend((0..100_000).map(|i| i as f64 * (0.75 * std::f64::consts::PI / 100_000.0)));
        for x in xs.into_iter().filter(|&x| x < 0.75 * std::f64::consts::PI) {
            let (s, c) = sin_cos_first_quadrant_lanes(x);
            let (es, ec) = sin_cos_lanes(x);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (es.to_bits(), ec.to_bits()),
                "at {x:e}"
            );
        }
    }

    #[test]
    fn special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(atan2(-0.0, -1.0), -std::f64::consts::PI);
        assert_eq!(atan2(1.0, 1.0), std::f64::consts::FRAC_PI_4);
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert!(sin_cos(f64::INFINITY).0.is_nan());
        let (s, c) = sin_cos(1e300);
        assert_eq!((s, c), 1e300f64.sin_cos());
    }

    #[test]
    fn within_an_ulp_of_the_platform_and_two_for_atan2() {
        // A deterministic sweep: small, moderate and large arguments.
        let mut state = 0x2545f4914f6cdd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = (0.0f64, 0.0f64, 0.0f64);
        let mut worst_at = (0.0, 0.0);
        for i in 0..200_000 {
            let scale = [1e-8, 0.1, 1.0, 4.0, 100.0, 1e5][i % 6];
            let x = (2.0 * next() - 1.0) * scale;
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            // Near a zero of sin or cos the error is absolute: measure it in
            // ulps of max(|value|, ulp of x · 1e-3)-sized values.
            let floor = x.abs() * f64::EPSILON;
            worst.0 = worst
                .0
                .max(ulps(s, es).min((s - es).abs() / floor.max(1e-300)));
            worst.1 = worst
                .1
                .max(ulps(c, ec).min((c - ec).abs() / floor.max(1e-300)));
            let y = (2.0 * next() - 1.0) * scale;
            let e = ulps(atan2(y, x), y.atan2(x));
            if e > worst.2 {
                worst.2 = e;
                worst_at = (y, x);
            }
        }
        assert!(
            worst.0 <= 1.0 && worst.1 <= 1.0 && worst.2 <= 2.0,
            "sin {} cos {} atan2 {} ulps (atan2 at {:?})",
            worst.0,
            worst.1,
            worst.2,
            worst_at
        );
    }
}
