//! Numbers one at a time (`f64`) or two at a time (`wide::f64x2`, which is
//! WebAssembly SIMD in the SIMD build, SSE2 or NEON natively). The core
//! formulas that the batch kernels run are written once, generic over
//! [`Real`]: the scalar API instantiates them with `f64`, the kernels with
//! `f64x2`, and since every lane does the same IEEE operations the two give
//! the same bits.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use wide::f64x2;

/// A number type of one or more lanes with the operations the formulas need.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A per-lane condition.
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;
    fn splat(value: f64) -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn lt(self, other: Self) -> Self::Mask;
    fn gt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    fn eq(self, other: Self) -> Self::Mask;
    /// Per lane: `if mask { a } else { b }`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// Per lane: the sign bit is set (−0.0 and NaN with the sign bit included).
    fn is_sign_negative(self) -> Self::Mask;
    fn max(self, other: Self) -> Self;
    /// `+1` or `−1` by the sign bit.
    #[inline(always)]
    fn sign(self) -> Self {
        Self::select(self.is_sign_negative(), Self::splat(-1.0), Self::splat(1.0))
    }
    /// Clears −0.0 (adds +0.0).
    #[inline(always)]
    fn positive_zero(self) -> Self {
        self + Self::splat(0.0)
    }
    /// Per lane: `value` where `mask`, +0 elsewhere (a bitwise and in lanes).
    #[inline(always)]
    fn keep(mask: Self::Mask, value: Self) -> Self {
        Self::select(mask, value, Self::splat(0.0))
    }
    /// The smaller of two numbers, for numbers that are not NaN and not
    /// zeros of different signs (where every definition of min agrees; one
    /// instruction in lanes).
    #[inline(always)]
    fn min_plain(self, other: Self) -> Self {
        Self::select(other.lt(self), other, self)
    }
    /// The larger of two numbers, under [`min_plain`](Real::min_plain)'s terms.
    #[inline(always)]
    fn max_plain(self, other: Self) -> Self {
        Self::select(self.lt(other), other, self)
    }
    /// Per lane: `-self` where `sign_of` has its sign bit set, else `self`
    /// (a bitwise and and xor in lanes).
    #[inline(always)]
    fn negated_by_sign_of(self, sign_of: Self) -> Self {
        Self::select(sign_of.is_sign_negative(), -self, self)
    }
}

impl Real for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn gt(self, other: Self) -> bool {
        self > other
    }
    #[inline(always)]
    fn le(self, other: Self) -> bool {
        self <= other
    }
    #[inline(always)]
    fn eq(self, other: Self) -> bool {
        self == other
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn is_sign_negative(self) -> bool {
        f64::is_sign_negative(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
}

impl Real for f64x2 {
    type Mask = f64x2;
    #[inline(always)]
    fn splat(value: f64) -> Self {
        f64x2::splat(value)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64x2::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64x2::abs(self)
    }
    #[inline(always)]
    fn lt(self, other: Self) -> Self {
        f64x2::simd_lt(self, other)
    }
    #[inline(always)]
    fn gt(self, other: Self) -> Self {
        f64x2::simd_gt(self, other)
    }
    #[inline(always)]
    fn le(self, other: Self) -> Self {
        f64x2::simd_le(self, other)
    }
    #[inline(always)]
    fn eq(self, other: Self) -> Self {
        f64x2::simd_eq(self, other)
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        mask.bitselect(a, b)
    }
    #[inline(always)]
    fn is_sign_negative(self) -> Self {
        f64x2::is_sign_negative(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        // f64::max semantics are not needed: inputs here are never NaN.
        Self::select(self.lt(other), other, self)
    }
    /// The sign bit copied onto 1.0: two bitwise operations.
    #[inline(always)]
    fn sign(self) -> Self {
        (self & f64x2::splat(-0.0)) | f64x2::splat(1.0)
    }
    #[inline(always)]
    fn keep(mask: Self, value: Self) -> Self {
        mask & value
    }
    #[inline(always)]
    fn min_plain(self, other: Self) -> Self {
        self.fast_min(other)
    }
    #[inline(always)]
    fn max_plain(self, other: Self) -> Self {
        self.fast_max(other)
    }
    #[inline(always)]
    fn negated_by_sign_of(self, sign_of: Self) -> Self {
        self ^ (sign_of & f64x2::splat(-0.0))
    }
}

/// Two lanes from two numbers.
#[inline(always)]
pub(crate) fn pair(a: f64, b: f64) -> f64x2 {
    f64x2::new([a, b])
}

/// The two lanes back.
#[inline(always)]
pub(crate) fn lanes(v: f64x2) -> [f64; 2] {
    v.to_array()
}

/// A quaternion of lanes, Hamilton product.
#[derive(Clone, Copy, Default)]
pub(crate) struct Quat<R> {
    pub w: R,
    pub x: R,
    pub y: R,
    pub z: R,
}

impl<R: Real> Quat<R> {
    /// `self · other` (Hamilton). Each vector component is grouped as
    /// `(w·v' + v·w') + (cross term)` and the scalar as `w·w' − (v·v')`: for
    /// `other` the conjugate of `self` (or `self` the conjugate of `other`)
    /// both groups cancel exactly, so `q · q⁻¹` has a vector part of exactly 0
    /// (and renormalises to exactly the identity). The same operations as
    /// glam's product, regrouped: no slower.
    #[inline(always)]
    pub(crate) fn mul(self, o: Quat<R>) -> Quat<R> {
        Quat {
            w: self.w * o.w - (self.x * o.x + self.y * o.y + self.z * o.z),
            x: (self.w * o.x + self.x * o.w) + (self.y * o.z - self.z * o.y),
            y: (self.w * o.y + self.y * o.w) + (self.z * o.x - self.x * o.z),
            z: (self.w * o.z + self.z * o.w) + (self.x * o.y - self.y * o.x),
        }
    }

    #[inline(always)]
    pub(crate) fn norm_squared(self) -> R {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w
    }

    #[inline(always)]
    pub(crate) fn scale(self, s: R) -> Quat<R> {
        Quat {
            w: self.w * s,
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }
}

/// Lane shuffles of two pairs `a`, `b`: what moves elements stored one after
/// another into lanes (and back) with whole-vector loads and stores. In the
/// SIMD build each is one shuffle instruction.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Shuffle {
    /// `(a₀, b₀)`.
    Low,
    /// `(a₁, b₁)`.
    High,
    /// `(a₀, b₁)`.
    Blend,
    /// `(a₁, b₀)`.
    Cross,
}

impl Shuffle {
    /// The shuffle that takes lane `from_a` of `a` and lane `from_b` of `b`.
    #[inline(always)]
    pub(crate) const fn of(from_a: usize, from_b: usize) -> Shuffle {
        match (from_a, from_b) {
            (0, 0) => Shuffle::Low,
            (1, 1) => Shuffle::High,
            (0, _) => Shuffle::Blend,
            _ => Shuffle::Cross,
        }
    }

    /// The two lanes chosen from `a` and `b`.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    pub(crate) fn apply(self, a: f64x2, b: f64x2) -> f64x2 {
        use core::arch::wasm32::{i64x2_shuffle, v128};
        // f64x2 is a transparent wrapper of v128.
        let (a, b): (v128, v128) = unsafe { (core::mem::transmute(a), core::mem::transmute(b)) };
        let v = match self {
            Shuffle::Low => i64x2_shuffle::<0, 2>(a, b),
            Shuffle::High => i64x2_shuffle::<1, 3>(a, b),
            Shuffle::Blend => i64x2_shuffle::<0, 3>(a, b),
            Shuffle::Cross => i64x2_shuffle::<1, 2>(a, b),
        };
        unsafe { core::mem::transmute::<v128, f64x2>(v) }
    }

    /// The two lanes chosen from `a` and `b`.
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    #[inline(always)]
    pub(crate) fn apply(self, a: f64x2, b: f64x2) -> f64x2 {
        let ([a0, a1], [b0, b1]) = (lanes(a), lanes(b));
        match self {
            Shuffle::Low => pair(a0, b0),
            Shuffle::High => pair(a1, b1),
            Shuffle::Blend => pair(a0, b1),
            Shuffle::Cross => pair(a1, b0),
        }
    }
}
