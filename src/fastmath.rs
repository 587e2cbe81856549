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

/// Cody-Waite split of π/2 (33, 33 and 53 significant bits).
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487959506e-21;
const FRAC_2_PI: f64 = 0.6366197723675814;
/// 1.5·2⁵²: adding and subtracting it rounds to an integer.
const ROUNDING_MAGIC: f64 = 6755399441055744.0;
/// Below this |x| the reduction is exact enough (|k| < 2¹⁹).
const REDUCTION_LIMIT: f64 = 823_549.6;

/// sin(r) for |r| ≤ π/4: r + r³·S(r²), Taylor to r¹⁷.
#[inline(always)]
fn sin_kernel(r: f64) -> f64 {
    let z = r * r;
    let s = -1.0 / 6.0
        + z * (1.0 / 120.0
            + z * (-1.0 / 5040.0
                + z * (1.0 / 362880.0
                    + z * (-1.0 / 39916800.0
                        + z * (1.0 / 6227020800.0
                            + z * (-1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0)))))));
    r + r * z * s
}

/// cos(r) for |r| ≤ π/4: 1 − r²/2 + r⁴·C(r²), Taylor to r¹⁸, with the
/// rounding error of 1 − r²/2 carried separately.
#[inline(always)]
fn cos_kernel(r: f64) -> f64 {
    let z = r * r;
    let c = 1.0 / 24.0
        + z * (-1.0 / 720.0
            + z * (1.0 / 40320.0
                + z * (-1.0 / 3628800.0
                    + z * (1.0 / 479001600.0
                        + z * (-1.0 / 87178291200.0
                            + z * (1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0)))))));
    let half = 0.5 * z;
    let w = 1.0 - half;
    w + (((1.0 - w) - half) + z * z * c)
}

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < REDUCTION_LIMIT) {
        return slow_sin_cos(x);
    }
    // Round to the nearest integer, ties to even, by adding and removing
    // 1.5·2⁵² (exact for |x·2/π| < 2⁵¹; no call to rint on targets without
    // a rounding instruction).
    let k = (x * FRAC_2_PI + ROUNDING_MAGIC) - ROUNDING_MAGIC;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let (s, c) = (sin_kernel(r), cos_kernel(r));
    // Quadrant k mod 4: (s, c), (c, −s), (−s, −c), (−c, s).
    let quadrant = (k as i64) & 3;
    let (s, c) = if quadrant & 1 == 1 { (c, -s) } else { (s, c) };
    if quadrant & 2 == 2 {
        (-s, -c)
    } else {
        (s, c)
    }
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
    0.7853981633974483,
];
const ATAN_LO: [f64; 4] = [
    0.0,
    1.8752499114174e-17,
    3.2330503585443845e-17,
    3.061616997868383e-17,
];
/// Switch points tan((2j+1)π/24).
const ATAN_SWITCH: [f64; 3] = [0.13165249758739586, 0.41421356237309503, 0.7673269879789604];
const FRAC_PI_2_HI: f64 = 1.5707963267948966;
const FRAC_PI_2_LO: f64 = 6.123233995736766e-17;
const PI_HI: f64 = 3.141592653589793;
const PI_LO: f64 = 1.2246467991473532e-16;

/// atan(z) for z in [0, 1].
#[inline(always)]
fn atan_unit(z: f64) -> f64 {
    let j = usize::from(z > ATAN_SWITCH[0])
        + usize::from(z > ATAN_SWITCH[1])
        + usize::from(z > ATAN_SWITCH[2]);
    let c = ATAN_C[j];
    let t = (z - c) / (1.0 + z * c);
    let u = t * t;
    let series = -1.0 / 3.0
        + u * (1.0 / 5.0
            + u * (-1.0 / 7.0
                + u * (1.0 / 9.0
                    + u * (-1.0 / 11.0
                        + u * (1.0 / 13.0
                            + u * (-1.0 / 15.0 + u * (1.0 / 17.0 + u * (-1.0 / 19.0))))))));
    ATAN_HI[j] + (ATAN_LO[j] + (t + t * u * series))
}

/// `atan2(y, x)` in (−π, π], the angle of the point (x, y).
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    // Zeros (signed), infinities and NaN go to the platform's atan2.
    if !(ax < f64::INFINITY && ay < f64::INFINITY) || (ax == 0.0 && ay == 0.0) {
        return slow_atan2(y, x);
    }
    let swap = ay > ax;
    let z = if swap { ax / ay } else { ay / ax };
    let a = atan_unit(z);
    let a = if swap {
        (FRAC_PI_2_HI - a) + FRAC_PI_2_LO
    } else {
        a
    };
    let a = if x.is_sign_negative() {
        (PI_HI - a) + PI_LO
    } else {
        a
    };
    if y.is_sign_negative() {
        -a
    } else {
        a
    }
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
