//! Tight loops for the batch conversions people run on large arrays:
//! quaternion ↔ matrix and quaternion ↔ Euler angles. Each element goes
//! through the scalar API (whose plain path is inlined and whose unusual
//! inputs go to a cold path), with fixed-size reads and writes and the
//! order and layout fixed per loop, so the loop body is straight-line code.
//! Results and errors are exactly those of [`batch::convert_into`](crate::batch::convert_into).
//!
//! Each conversion loop exists once, for `f64` (each instance is kilobytes
//! of wasm); other element types reach them a chunk at a time through
//! `batch::chunked`, except quaternion ↔ matrix and Euler angles →
//! quaternion, which also run on `f32` directly ([`convert_direct`]), as do
//! the product, the rotation of vectors and slerp.

use glam::{DQuat, DVec3};

use wide::f64x2;

use crate::angle::AngleUnit;
use crate::error::Error;
use crate::euler::{
    euler_atans_lanes, euler_combined_lanes, euler_quaternion_lanes, euler_terms_lanes,
    EulerSequence, EulerSolver,
};
use crate::fastmath::{sin_cos_applies, sin_cos_lanes};
use crate::format::{ConvertOptions, Element, Format};
use crate::interpolate::{
    slerp_angle_lanes, slerp_ends_lanes, slerp_point_lanes, slerp_unit, slerp_weights_lanes,
    SlerpPath,
};
use crate::lanes::{lanes, pair, Quat, Real, Shuffle};
use crate::matrix::MatrixLayout;
use crate::matrix::{
    matrix_of_quaternion, matrix_scaled_lanes, plain_matrix_lanes, shepperd_column_lanes,
};
use crate::near_one::{inverse_sqrt_near_one, near_one, two_over_near_one, NearOneConstants};
use crate::rotation::{canonical_lanes, normalize_lanes, rotate_by_quaternion, rotate_lanes};
use crate::rotation::{QuaternionOrder, Rotation};

#[inline(always)]
fn load<T: Element, const N: usize>(source: &[T; N]) -> [f64; N] {
    source.map(|v| v.to_f64())
}

#[inline(always)]
fn store<T: Element, const N: usize>(target: &mut [T; N], values: [f64; N]) {
    for (t, v) in target.iter_mut().zip(values) {
        *t = T::from_f64(v);
    }
}

/// Runs `pair` on two elements at a time and `single` on the remainder and
/// on any pair that `pair` declines (it returns false when a lane needs the
/// general path). Elements are numbered for errors. Every [`BLOCK`] pairs,
/// the input of the next block is [`touch`]ed.
#[inline(always)]
fn paired<I, O>(
    input: &[I],
    output: &mut [O],
    mut pair: impl FnMut(&[I; 2], &mut [O; 2]) -> bool,
    mut single: impl FnMut(usize, &I, &mut O) -> Result<(), Error>,
) -> Result<(), Error> {
    let (in_pairs, in_rest) = input.as_chunks::<2>();
    let (out_pairs, out_rest) = output.as_chunks_mut::<2>();
    for (k, (source, target)) in in_pairs.iter().zip(out_pairs.iter_mut()).enumerate() {
        if k % BLOCK == 0 {
            let ahead = (k + AHEAD * BLOCK).min(in_pairs.len());
            touch(&in_pairs[ahead..(ahead + BLOCK).min(in_pairs.len())]);
        }
        if !pair(source, target) {
            singles(&mut single, 2 * k, source, target)?;
        }
    }
    singles(&mut single, 2 * in_pairs.len(), in_rest, out_rest)
}

/// Runs `single` on each element of `sources` and `targets`, numbered from
/// `base`: the general path of the pair loops, out of line, so that each
/// kernel has one copy of it (not one per place it is called from).
#[inline(never)]
fn singles<I, O>(
    single: &mut impl FnMut(usize, &I, &mut O) -> Result<(), Error>,
    base: usize,
    sources: &[I],
    targets: &mut [O],
) -> Result<(), Error> {
    for (j, (source, target)) in sources.iter().zip(targets.iter_mut()).enumerate() {
        single(base + j, source, target)?;
    }
    Ok(())
}

/// [`singles`] of the two-input kernels, whose `single` reads its own
/// inputs: each element of `targets`, numbered from `base`.
#[inline(never)]
fn singles_from<O>(
    single: &impl Fn(usize, &mut O) -> Result<(), Error>,
    base: usize,
    targets: &mut [O],
) -> Result<(), Error> {
    for (j, target) in targets.iter_mut().enumerate() {
        single(base + j, target)?;
    }
    Ok(())
}

/// Pairs in a block of a staged kernel: the first stage's results for a
/// block wait on the stack (a few kilobytes) for the second.
const BLOCK: usize = 16;

/// Reads one byte per 64-byte cache line of `values` (volatile reads, which
/// the compilers keep), so that the lines are on their way from memory
/// before a later stage needs them: one cheap load per line, all at once,
/// so the misses overlap instead of each stalling the long dependency
/// chains of the block in flight.
#[inline(always)]
fn touch<T>(values: &[T]) {
    let bytes = std::mem::size_of_val(values);
    let base = values.as_ptr().cast::<u8>();
    let mut offset = 0;
    while offset < bytes {
        // SAFETY: `offset` is within `values`, which is initialised memory.
        unsafe { core::ptr::read_volatile(base.add(offset)) };
        offset += 64;
    }
}

/// How many blocks ahead [`touch`] reads.
const AHEAD: usize = 1;

/// Inputs larger than this many bytes are taken to come from memory rather
/// than the caches: the short pair loops [`touch`] their input ahead only
/// then (at N = 1,000,000 it made the product and the rotation of vectors
/// 10–30% faster; at N = 10,000, where the data are in cache, 5–15% slower).
const FAR_BYTES: usize = 4 << 20;

#[inline(always)]
fn far_from_cache(bytes: usize) -> bool {
    bytes > FAR_BYTES
}

/// [`paired_two`] in stages over blocks of pairs: `first` runs on each
/// pair of a block, giving what the last stage needs (`P`) and what the
/// middle ones work on (`Q`); then `middle.0` on each `Q` and `middle.1`
/// on each result; then `last` on each pair's `P` and `V` in order,
/// returning false where a lane needs the general path, whose elements
/// `single` then does, in order. A pair's operations are the same as in one
/// pass; split, each loop body is short enough for the processor to overlap
/// the long dependency chains (polynomials, divisions, square roots) of
/// several pairs, and few values stay live across a loop body (no spills).
/// (Values by reference: copying a stage's value whole became a
/// `memory.copy` call.)
#[inline(always)]
#[allow(clippy::type_complexity)]
fn staged_two<A, B, O, P, Q, U, V>(
    (a, b, zip): (&[A], &[B], bool),
    output: &mut [O],
    first: impl Fn(&[A; 2], &[B; 2]) -> (P, Q),
    middle: (impl Fn(&Q) -> U, impl Fn(&U) -> V),
    mut last: impl FnMut(&P, &V, &mut [O; 2]) -> bool,
    single: impl Fn(usize, &mut O) -> Result<(), Error>,
) -> Result<(), Error>
where
    P: Copy + Default,
    Q: Copy + Default,
    U: Copy + Default,
    V: Copy + Default,
{
    let mut done = 0;
    if zip {
        let (a_pairs, b_pairs) = (a.as_chunks::<2>().0, b.as_chunks::<2>().0);
        let (pairs, _) = output.as_chunks_mut::<2>();
        let mut carried = [P::default(); BLOCK];
        let mut inner = [Q::default(); BLOCK];
        let mut between = [U::default(); BLOCK];
        let mut outer = [V::default(); BLOCK];
        let count = pairs.len();
        for block in 0..count.div_ceil(BLOCK) {
            let (start, end) = (block * BLOCK, (block * BLOCK + BLOCK).min(count));
            let ahead = ((block + AHEAD) * BLOCK).min(count);
            let ahead_end = (ahead + BLOCK).min(count);
            touch(&a_pairs[ahead..ahead_end]);
            touch(&b_pairs[ahead..ahead_end]);
            let (sa, sb, targets) = (
                &a_pairs[start..end],
                &b_pairs[start..end],
                &mut pairs[start..end],
            );
            let stage = carried.iter_mut().zip(inner.iter_mut());
            for ((p, q), (pa, pb)) in stage.zip(sa.iter().zip(sb)) {
                (*p, *q) = first(pa, pb);
            }
            for (u, q) in between.iter_mut().zip(&inner[..sa.len()]) {
                *u = (middle.0)(q);
            }
            for (v, u) in outer.iter_mut().zip(&between[..sa.len()]) {
                *v = (middle.1)(u);
            }
            let stage = carried.iter().zip(&outer);
            for (j, ((p, v), target)) in stage.zip(targets.iter_mut()).enumerate() {
                if !last(p, v, target) {
                    singles_from(&single, 2 * (block * BLOCK + j), target)?;
                }
            }
        }
        done = 2 * pairs.len();
    }
    singles_from(&single, done, output.get_mut(done..).unwrap_or(&mut []))
}

/// The one-input form of [`staged_two`]: `first` runs on each pair of a
/// block, `middle.0` and `middle.1` on the results, `last` on each pair's
/// `P` and `V` in order (false: `single` does the pair's elements).
#[inline(always)]
#[allow(clippy::type_complexity)]
fn staged<I, O, P, Q, U, V>(
    input: &[I],
    output: &mut [O],
    first: impl Fn(&[I; 2]) -> (P, Q),
    middle: (impl Fn(&Q) -> U, impl Fn(&U) -> V),
    mut last: impl FnMut(&P, &V, &mut [O; 2]) -> bool,
    mut single: impl FnMut(usize, &I, &mut O) -> Result<(), Error>,
) -> Result<(), Error>
where
    P: Copy + Default,
    Q: Copy + Default,
    U: Copy + Default,
    V: Copy + Default,
{
    let (in_pairs, in_rest) = input.as_chunks::<2>();
    let (out_pairs, out_rest) = output.as_chunks_mut::<2>();
    let mut carried = [P::default(); BLOCK];
    let mut inner = [Q::default(); BLOCK];
    let mut between = [U::default(); BLOCK];
    let mut outer = [V::default(); BLOCK];
    let count = in_pairs.len();
    for block in 0..count.div_ceil(BLOCK) {
        let (start, end) = (block * BLOCK, (block * BLOCK + BLOCK).min(count));
        let ahead = ((block + AHEAD) * BLOCK).min(count);
        let ahead_end = (ahead + BLOCK).min(count);
        touch(&in_pairs[ahead..ahead_end]);
        let (sources, targets) = (&in_pairs[start..end], &mut out_pairs[start..end]);
        let stage = carried.iter_mut().zip(inner.iter_mut());
        for ((p, q), source) in stage.zip(sources) {
            (*p, *q) = first(source);
        }
        for (u, q) in between.iter_mut().zip(&inner[..sources.len()]) {
            *u = (middle.0)(q);
        }
        for (v, u) in outer.iter_mut().zip(&between[..sources.len()]) {
            *v = (middle.1)(u);
        }
        let stage = carried.iter().zip(&outer).zip(sources);
        for (j, (((p, v), source), target)) in stage.zip(targets.iter_mut()).enumerate() {
            if !last(p, v, target) {
                singles(&mut single, 2 * (block * BLOCK + j), source, target)?;
            }
        }
    }
    singles(&mut single, 2 * in_pairs.len(), in_rest, out_rest)
}

/// True when every lane of `mask` is set (the two sign bits: one
/// `bitmask` in WebAssembly, where `all_true` of 64-bit lanes is a dozen
/// instructions).
#[inline(always)]
fn every_lane(mask: f64x2) -> bool {
    mask.to_bitmask() == 0b11
}

/// Number `k` of elements `a` and `b` as lanes, read where they are: copying
/// the elements into arrays first made LLVM spill them to the stack and read
/// them back as vectors, which stalls store-to-load forwarding (about 40% of
/// the matrix → quaternion time in wasm).
#[inline(always)]
fn lanes_at<T: Element, const N: usize>(a: &[T; N], b: &[T; N], k: usize) -> f64x2 {
    pair(a[k].to_f64(), b[k].to_f64())
}

/// Two quaternions stored in `order` as lanes, read as halves: two
/// consecutive numbers of an element at a time (one vector load each for
/// `f64`), then regrouped by component (shuffles), instead of a lane at a
/// time.
#[inline(always)]
fn quaternion_pair_by_halves<T: Element>(
    a: &[T; 4],
    b: &[T; 4],
    order: QuaternionOrder,
) -> Quat<f64x2> {
    let half = |s: &[T; 4], k: usize| lanes(pair(s[k].to_f64(), s[k + 1].to_f64()));
    let ([a0, a1], [a2, a3]) = (half(a, 0), half(a, 2));
    let ([b0, b1], [b2, b3]) = (half(b, 0), half(b, 2));
    let v = [pair(a0, b0), pair(a1, b1), pair(a2, b2), pair(a3, b3)];
    match order {
        QuaternionOrder::Xyzw => Quat {
            w: v[3],
            x: v[0],
            y: v[1],
            z: v[2],
        },
        QuaternionOrder::Wxyz => Quat {
            w: v[0],
            x: v[1],
            y: v[2],
            z: v[3],
        },
    }
}

/// Stores lane 0 of each number in `a` and lane 1 in `b`.
#[inline(always)]
fn store_lanes<T: Element, const N: usize>(a: &mut [T; N], b: &mut [T; N], values: [f64x2; N]) {
    for (k, v) in values.into_iter().enumerate() {
        let [va, vb] = lanes(v);
        a[k] = T::from_f64(va);
        b[k] = T::from_f64(vb);
    }
}

/// True when both squared norms need no rescaling (the plain case).
#[inline(always)]
fn plain_squared_norms(n2: f64x2) -> bool {
    f64x2::all(n2.gt(f64x2::splat(1e-290)) & n2.lt(f64x2::splat(1e290)))
}

/// A matrix's nine numbers in storage order.
#[inline(always)]
fn matrix_out<R: Copy>(m: [[R; 3]; 3], column_major: bool) -> [R; 9] {
    if column_major {
        [
            m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2],
        ]
    } else {
        [
            m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
        ]
    }
}

/// Stores two lanes of quaternions in canonical sign, in `order`.
#[inline(always)]
fn store_canonical_pair<T: Element>(
    target: &mut [[T; 4]; 2],
    q: Quat<f64x2>,
    order: QuaternionOrder,
) {
    let c = canonical_lanes(q);
    let [t0, t1] = target;
    let values = match order {
        QuaternionOrder::Xyzw => [c.x, c.y, c.z, c.w],
        QuaternionOrder::Wxyz => [c.w, c.x, c.y, c.z],
    };
    store_lanes(t0, t1, values);
}

/// Two consecutive elements of `N` numbers each as `N` lanes (number `k` of
/// the first in lane 0, of the second in lane 1), read as `N` whole pairs of
/// consecutive numbers (one vector load each) and `N` shuffles, instead of
/// `2N` single loads into lanes.
#[inline(always)]
fn load_pair<T: Element, const N: usize>(source: &[[T; N]; 2]) -> [f64x2; N] {
    let flat = source.as_flattened();
    let chunk = |j: usize| two_numbers(&flat[2 * j..2 * j + 2]);
    std::array::from_fn(|k| Shuffle::of(k % 2, (N + k) % 2).apply(chunk(k / 2), chunk((N + k) / 2)))
}

/// Two consecutive numbers as lanes (`f32` widened by one vector
/// instruction in the SIMD build, not one number at a time).
#[inline(always)]
pub(crate) fn two_numbers<T: Element>(values: &[T]) -> f64x2 {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    if std::mem::size_of::<T>() == 4 {
        use core::arch::wasm32::{f64x2_promote_low_f32x4, v128, v128_load64_zero};
        assert!(values.len() == 2);
        // SAFETY: `Element` is sealed: a 4-byte one is f32, and there are two
        // of them to read; f64x2 is a transparent wrapper of v128.
        return unsafe {
            let v = v128_load64_zero(values.as_ptr().cast::<u64>());
            core::mem::transmute::<v128, f64x2>(f64x2_promote_low_f32x4(v))
        };
    }
    pair(values[0].to_f64(), values[1].to_f64())
}

/// Stores the two lanes of `v` as two consecutive numbers ([`two_numbers`] backwards).
#[inline(always)]
pub(crate) fn store_two_numbers<T: Element>(v: f64x2, target: &mut [T]) {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    if std::mem::size_of::<T>() == 4 {
        use core::arch::wasm32::{f32x4_demote_f64x2_zero, v128, v128_store64_lane};
        assert!(target.len() == 2);
        // SAFETY: as in `two_numbers`; two f32 are written.
        unsafe {
            let narrow = opaque(f32x4_demote_f64x2_zero(
                core::mem::transmute::<f64x2, v128>(v),
            ));
            v128_store64_lane::<0>(narrow, target.as_mut_ptr().cast::<u64>());
        }
        return;
    }
    let [a, b] = lanes(v);
    target[0] = T::from_f64(a);
    target[1] = T::from_f64(b);
}

/// Stores lane 0 of each number in `values` as the first element and lane 1
/// as the second: `N` shuffles into pairs of consecutive numbers, each
/// stored whole ([`load_pair`] backwards).
#[inline(always)]
fn store_pair<T: Element, const N: usize>(target: &mut [[T; N]; 2], values: [f64x2; N]) {
    let flat = target.as_flattened_mut();
    let chunk = |j: usize| {
        let (i0, i1) = (2 * j, 2 * j + 1);
        Shuffle::of(i0 / N, i1 / N).apply(values[i0 % N], values[i1 % N])
    };
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    if std::mem::size_of::<T>() == 4 {
        // f32: four numbers (two chunks narrowed) per vector store.
        let mut j = 0;
        while j + 1 < N {
            store_four_numbers(chunk(j), chunk(j + 1), &mut flat[2 * j..2 * j + 4]);
            j += 2;
        }
        if j < N {
            store_two_numbers(chunk(j), &mut flat[2 * j..2 * j + 2]);
        }
        return;
    }
    for j in 0..N {
        store_two_numbers(chunk(j), &mut flat[2 * j..2 * j + 2]);
    }
}

/// `v` unchanged, by an instruction LLVM does not see through (the rounding
/// average of each byte with itself, one instruction in engines): without
/// it LLVM merges the narrowings and the shuffles after them into one wide
/// conversion that it then does a number at a time.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn opaque(v: core::arch::wasm32::v128) -> core::arch::wasm32::v128 {
    core::arch::wasm32::u8x16_avgr(v, v)
}

/// Stores the lanes of `a` then `b` as four consecutive `f32` (one vector store).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn store_four_numbers<T: Element>(a: f64x2, b: f64x2, target: &mut [T]) {
    use core::arch::wasm32::{f32x4_demote_f64x2_zero, i64x2_shuffle, v128, v128_store};
    assert!(std::mem::size_of::<T>() == 4 && target.len() == 4);
    // SAFETY: as in `two_numbers`; four f32 are written.
    unsafe {
        let narrow = |v: f64x2| {
            opaque(f32x4_demote_f64x2_zero(
                core::mem::transmute::<f64x2, v128>(v),
            ))
        };
        let four = i64x2_shuffle::<0, 2>(narrow(a), narrow(b));
        v128_store(target.as_mut_ptr().cast::<v128>(), four);
    }
}

/// Four numbers in `order` as a quaternion.
#[inline(always)]
fn ordered<R: Copy>(v: [R; 4], order: QuaternionOrder) -> Quat<R> {
    match order {
        QuaternionOrder::Xyzw => Quat {
            x: v[0],
            y: v[1],
            z: v[2],
            w: v[3],
        },
        QuaternionOrder::Wxyz => Quat {
            w: v[0],
            x: v[1],
            y: v[2],
            z: v[3],
        },
    }
}

/// A quaternion's four numbers in `order`.
#[inline(always)]
fn in_order<R: Copy>(q: Quat<R>, order: QuaternionOrder) -> [R; 4] {
    match order {
        QuaternionOrder::Xyzw => [q.x, q.y, q.z, q.w],
        QuaternionOrder::Wxyz => [q.w, q.x, q.y, q.z],
    }
}

/// Runs `pair` on the pairs in order while it accepts them; the number it
/// accepted. A function of its own (one instance per kernel) so that the
/// loop has no calls in it: the declined pairs go to `single` in the caller.
#[inline(never)]
fn accepted_pairs<I, O>(
    input: &[[I; 2]],
    output: &mut [[O; 2]],
    far: bool,
    pair: &mut impl FnMut(&[I; 2], &mut [O; 2]) -> bool,
) -> usize {
    let n = input.len();
    for (k, (source, target)) in input.iter().zip(output.iter_mut()).enumerate() {
        if far && k % BLOCK == 0 {
            let ahead = (k + AHEAD * BLOCK).min(n);
            touch(&input[ahead..(ahead + BLOCK).min(n)]);
        }
        if !pair(source, target) {
            return k;
        }
    }
    input.len()
}

/// [`paired`] with the loop over the pairs free of calls ([`accepted_pairs`]).
#[inline(always)]
fn paired_apart<I, O>(
    input: &[I],
    output: &mut [O],
    mut pair: impl FnMut(&[I; 2], &mut [O; 2]) -> bool,
    mut single: impl FnMut(usize, &I, &mut O) -> Result<(), Error>,
) -> Result<(), Error> {
    let (in_pairs, in_rest) = input.as_chunks::<2>();
    let (out_pairs, out_rest) = output.as_chunks_mut::<2>();
    let far = far_from_cache(std::mem::size_of_val(input));
    let mut k = 0;
    while k < in_pairs.len() {
        k += accepted_pairs(&in_pairs[k..], &mut out_pairs[k..], far, &mut pair);
        if let (Some(source), Some(target)) = (in_pairs.get(k), out_pairs.get_mut(k)) {
            singles(&mut single, 2 * k, source, target)?;
            k += 1;
        }
    }
    singles(&mut single, 2 * in_pairs.len(), in_rest, out_rest)
}

/// [`accepted_pairs`] of two inputs.
#[inline(never)]
fn accepted_pairs_two<A, B, O>(
    a: &[[A; 2]],
    b: &[[B; 2]],
    output: &mut [[O; 2]],
    far: bool,
    pair: &mut impl FnMut(&[A; 2], &[B; 2], &mut [O; 2]) -> bool,
) -> usize {
    let n = output.len();
    for (k, ((sa, sb), target)) in a.iter().zip(b).zip(output.iter_mut()).enumerate() {
        if far && k % BLOCK == 0 {
            let ahead = (k + AHEAD * BLOCK).min(n);
            let end = (ahead + BLOCK).min(n);
            touch(&a[ahead..end]);
            touch(&b[ahead..end]);
        }
        if !pair(sa, sb, target) {
            return k;
        }
    }
    n
}

/// [`paired_two`] with the loop over the pairs free of calls ([`accepted_pairs_two`]).
#[inline(always)]
fn paired_two_apart<A, B, O>(
    (a, b, zip): (&[A], &[B], bool),
    output: &mut [O],
    mut pair: impl FnMut(&[A; 2], &[B; 2], &mut [O; 2]) -> bool,
    single: impl Fn(usize, &mut O) -> Result<(), Error>,
) -> Result<(), Error> {
    let mut done = 0;
    if zip {
        let (a_pairs, b_pairs) = (a.as_chunks::<2>().0, b.as_chunks::<2>().0);
        let (pairs, _) = output.as_chunks_mut::<2>();
        let n = pairs.len().min(a_pairs.len()).min(b_pairs.len());
        let far = far_from_cache(std::mem::size_of_val(a) + std::mem::size_of_val(b));
        let mut k = 0;
        while k < n {
            k += accepted_pairs_two(
                &a_pairs[k..n],
                &b_pairs[k..n],
                &mut pairs[k..n],
                far,
                &mut pair,
            );
            if let Some(target) = pairs.get_mut(k).filter(|_| k < n) {
                singles_from(&single, 2 * k, target)?;
                k += 1;
            }
        }
        done = 2 * n;
    }
    singles_from(&single, done, output.get_mut(done..).unwrap_or(&mut []))
}

/// [`NearOneConstants`] hidden from the optimiser (`black_box`, once per
/// call): values made before the loop, which the engine keeps in registers,
/// instead of vector constants it builds again (a few instructions each) on
/// every pass. The same numbers, so the same bits.
#[inline(always)]
fn loop_constants() -> NearOneConstants<f64x2> {
    std::hint::black_box(NearOneConstants::new())
}

#[inline(always)]
fn matrix_in(v: [f64; 9], column_major: bool) -> [[f64; 3]; 3] {
    if column_major {
        [[v[0], v[3], v[6]], [v[1], v[4], v[7]], [v[2], v[5], v[8]]]
    } else {
        [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]
    }
}

fn quaternions_to_matrices<T: Element>(
    input: &[[T; 4]],
    output: &mut [[T; 9]],
    order: QuaternionOrder,
    column_major: bool,
) -> Result<(), Error> {
    let k = loop_constants();
    paired_apart(
        input,
        output,
        move |source, target| {
            let q = ordered(load_pair(source), order);
            let n2 = q.norm_squared();
            // Unit quaternions: 2/|q|² without the division (the same bits).
            let s = if f64x2::all(near_one(n2, &k)) {
                two_over_near_one(n2, &k)
            } else if plain_squared_norms(n2) {
                f64x2::splat(2.0) / n2
            } else {
                return false;
            };
            store_pair(target, matrix_out(matrix_scaled_lanes(q, s), column_major));
            true
        },
        |i, source, target| {
            store(
                target,
                quaternion_matrix(load(source), order, column_major, i)?,
            );
            Ok(())
        },
    )
}

/// The general path of [`quaternions_to_matrices`] for element `i`: one
/// function for every element type (it runs only for the elements the pair
/// loop declines, so sharing it costs no speed).
#[inline(never)]
fn quaternion_matrix(
    values: [f64; 4],
    order: QuaternionOrder,
    column_major: bool,
    i: usize,
) -> Result<[f64; 9], Error> {
    let q = order.read(values);
    let raw = DQuat::from_xyzw(q.x, q.y, q.z, q.w);
    // The plain case needs no normalisation: the matrix formula divides by |q|².
    let m = if plain_norm(raw) {
        matrix_of_quaternion(raw)
    } else {
        Rotation::from_quaternion(q)
            .map_err(|e| e.at_index(i))?
            .to_matrix()
    };
    Ok(matrix_out(m, column_major))
}

fn matrices_to_quaternions<T: Element>(
    input: &[[T; 9]],
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [[T; 4]],
    column_major: bool,
    order: QuaternionOrder,
) -> Result<(), Error> {
    let tolerance = options.matrix.tolerance;
    paired_apart(
        input,
        output,
        move |source, target| {
            let v = load_pair(source);
            let m: [[f64x2; 3]; 3] = std::array::from_fn(|r| {
                std::array::from_fn(|c| v[if column_major { 3 * c + r } else { 3 * r + c }])
            });
            if !(tolerance.is_finite() && f64x2::all(plain_matrix_lanes(m, tolerance, rounding))) {
                return false;
            }
            let (q, plain) = normalize_lanes(shepperd_column_lanes(m));
            if !f64x2::all(plain & !q.w.eq(f64x2::splat(0.0))) {
                return false;
            }
            store_pair(target, in_order(canonical_lanes(q), order));
            true
        },
        single_matrix(options, rounding, column_major, order),
    )
}

/// One matrix → quaternion by the scalar API.
#[inline(always)]
fn single_matrix<T: Element>(
    options: &ConvertOptions,
    rounding: f64,
    column_major: bool,
    order: QuaternionOrder,
) -> impl Fn(usize, &[T; 9], &mut [T; 4]) -> Result<(), Error> + '_ {
    move |i, source, target| {
        let q = matrix_quaternion(load(source), options, rounding, column_major, order, i)?;
        store(target, q);
        Ok(())
    }
}

/// The general path of [`single_matrix`] for element `i`, one function for
/// every element type (as [`quaternion_matrix`]).
#[inline(never)]
fn matrix_quaternion(
    values: [f64; 9],
    options: &ConvertOptions,
    rounding: f64,
    column_major: bool,
    order: QuaternionOrder,
    i: usize,
) -> Result<[f64; 4], Error> {
    let m = matrix_in(values, column_major);
    let r =
        Rotation::from_matrix_rounded(&m, options.matrix, rounding).map_err(|e| e.at_index(i))?;
    Ok(r.to_quaternion_array(order))
}

fn eulers_to_quaternions<T: Element>(
    input: &[[T; 3]],
    sequence: EulerSequence,
    options: &ConvertOptions,
    output: &mut [[T; 4]],
    order: QuaternionOrder,
) -> Result<(), Error> {
    let unit = options.unit;
    paired(
        input,
        output,
        move |source, target| {
            // Written out rather than with array `map`, which LLVM stopped
            // inlining here once the kernel had an f32 instance as well.
            let half_angle = |k: usize| {
                let given = lanes_at(&source[0], &source[1], k);
                let radians = if unit == AngleUnit::Radians {
                    given
                } else {
                    let [a, b] = lanes(given);
                    pair(unit.to_radians(a), unit.to_radians(b))
                };
                radians * f64x2::splat(0.5)
            };
            let halves = [half_angle(0), half_angle(1), half_angle(2)];
            let applies = sin_cos_applies(halves[0])
                & sin_cos_applies(halves[1])
                & sin_cos_applies(halves[2]);
            if !f64x2::all(applies) {
                return false; // non-finite or huge: the scalar path names or reduces them
            }
            let sin_cos = [
                sin_cos_lanes(halves[0]),
                sin_cos_lanes(halves[1]),
                sin_cos_lanes(halves[2]),
            ];
            let q = euler_quaternion_lanes(sequence, sin_cos);
            if !f64x2::all(!q.w.eq(f64x2::splat(0.0))) {
                return false;
            }
            store_canonical_pair(target, q, order);
            true
        },
        |i, source, target| {
            store(
                target,
                euler_quaternion(load(source), unit, sequence, order, i)?,
            );
            Ok(())
        },
    )
}

/// The general path of [`eulers_to_quaternions`] for element `i`, one
/// function for every element type (as [`quaternion_matrix`]).
#[inline(never)]
fn euler_quaternion(
    angles: [f64; 3],
    unit: AngleUnit,
    sequence: EulerSequence,
    order: QuaternionOrder,
    i: usize,
) -> Result<[f64; 4], Error> {
    let angles = angles.map(|a| unit.to_radians(a));
    let r = Rotation::from_euler(sequence, angles).map_err(|e| e.at_index(i))?;
    Ok(r.to_quaternion_array(order))
}

fn quaternions_to_eulers<T: Element>(
    input: &[[T; 4]],
    sequence: EulerSequence,
    options: &ConvertOptions,
    output: &mut [[T; 3]],
    order: QuaternionOrder,
) -> Result<(), Error> {
    let unit = options.unit;
    let solver = EulerSolver::new(sequence);
    staged(
        input,
        output,
        move |source| {
            let (q, plain) =
                normalize_lanes(quaternion_pair_by_halves(&source[0], &source[1], order));
            (plain, euler_terms_lanes(q, solver))
        },
        (
            |terms| euler_atans_lanes(*terms),
            move |atans| euler_combined_lanes(*atans, solver).0,
        ),
        move |plain, angles, target| {
            if !every_lane(*plain) {
                return false;
            }
            let angles = angles.map(lanes);
            for l in 0..2 {
                store(
                    &mut target[l],
                    [0, 1, 2].map(|k| unit.from_radians(angles[k][l])),
                );
            }
            true
        },
        |i, source, target| {
            let r =
                Rotation::from_quaternion(order.read(load(source))).map_err(|e| e.at_index(i))?;
            store(
                target,
                r.to_euler(sequence).angles.map(|a| unit.from_radians(a)),
            );
            Ok(())
        },
    )
}

/// The rotation of x,y,z,w quaternion `i` (errors name the element).
#[inline(always)]
fn quaternion_element<T: Element>(values: &[T; 4], i: usize) -> Result<Rotation, Error> {
    Rotation::from_quaternion(QuaternionOrder::Xyzw.read(load(values))).map_err(|e| e.at_index(i))
}

/// True when `|q|²` is finite and needs no rescaling (the plain case).
#[inline(always)]
fn plain_norm(q: DQuat) -> bool {
    let n2 = q.length_squared();
    n2 > 1e-290 && n2 < 1e290
}

#[inline(always)]
fn raw_quaternion<T: Element>(values: &[T; 4]) -> DQuat {
    let [x, y, z, w] = load(values);
    DQuat::from_xyzw(x, y, z, w)
}

/// `a[i] · b[i]`, either side broadcast when it holds one quaternion. The
/// plain case multiplies the quaternions as given and normalises once: the
/// product's squared norm in (1e-290, 1e290) is the only test (a zero,
/// non-finite or extreme input makes the product fail it), so the loop body
/// is the product, one normalisation and the sign. A product of unit
/// quaternions (squared norm [`near_one`]) is normalised without the square
/// root and the division, to the same bits.
pub(crate) fn compose_loop<T: Element>(
    a: &[[T; 4]],
    na: usize,
    b: &[[T; 4]],
    nb: usize,
    output: &mut [[T; 4]],
) -> Result<(), Error> {
    let single = |i: usize, target: &mut [T; 4]| -> Result<(), Error> {
        let (qa, qb) = (
            raw_quaternion(&a[if na == 1 { 0 } else { i }]),
            raw_quaternion(&b[if nb == 1 { 0 } else { i }]),
        );
        let product = crate::rotation::product(qa, qb);
        let r = if plain_norm(product) {
            Rotation::from_dquat(product).map_err(|e| e.at_index(i))?
        } else {
            let ra = Rotation::from_dquat(qa).map_err(|e| e.at_index(i))?;
            let rb = Rotation::from_dquat(qb).map_err(|e| e.at_index(i))?;
            ra.compose(&rb)
        };
        // (to_quaternion_array written out: this is the loop of a broadcast
        // product, where its call cost 15%.)
        let c = crate::rotation::canonical(r.unit());
        store(target, [c.x, c.y, c.z, c.w]);
        Ok(())
    };
    // Two elements at a time, in lanes; the same operations as `single`.
    const XYZW: QuaternionOrder = QuaternionOrder::Xyzw;
    let (k, sign_bit) = std::hint::black_box((NearOneConstants::new(), f64x2::splat(-0.0)));
    paired_two_apart(
        (a, b, na == nb),
        output,
        move |sa, sb, target| {
            let p = ordered(load_pair(sa), XYZW).mul(ordered(load_pair(sb), XYZW));
            let zero = f64x2::splat(0.0);
            // normalize_lanes' |p|², then canonical_lanes of p / |p|.
            let n2 = p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z;
            let inverse = if f64x2::all(near_one(n2, &k) & !p.w.eq(zero)) {
                inverse_sqrt_near_one(n2, &k)
            } else {
                let (unit, plain) = normalize_lanes(p);
                if !f64x2::all(plain & !unit.w.eq(zero)) {
                    return false;
                }
                f64x2::splat(1.0) / n2.sqrt()
            };
            // (p·s)·sign(w) is p·(s with w's sign): the same bits.
            let signed = inverse ^ (p.w & sign_bit);
            let c = p.scale(signed);
            let c = Quat {
                w: c.w + zero,
                x: c.x + zero,
                y: c.y + zero,
                z: c.z + zero,
            };
            store_pair(target, in_order(c, XYZW));
            true
        },
        single,
    )
}

/// The range of |q|² and |v|² in which vectors are rotated straight from
/// the quaternion as given.
const ROTATE_MIN: f64 = 1e-100;
const ROTATE_MAX: f64 = 1e100;

/// Per lane: |q|² and |v|² moderate (or v = 0), so the products |q|²·|v| of
/// the formula from the quaternion as given neither overflow nor underflow.
/// A NaN or infinite component fails the comparisons.
#[inline(always)]
fn rotates_plainly<R: Real>(norm_squared: R, v: [R; 3]) -> R::Mask {
    let (low, high, zero) = (R::splat(ROTATE_MIN), R::splat(ROTATE_MAX), R::splat(0.0));
    let vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let is_zero = v[0].eq(zero) & v[1].eq(zero) & v[2].eq(zero);
    norm_squared.gt(low) & norm_squared.lt(high) & ((vv.gt(low) & vv.lt(high)) | is_zero)
}

/// `q[i] v[i]`, either side broadcast when it holds one element. The plain
/// case rotates by the quaternion as given (the formula divides by |q|²; the
/// division-free 2/|q|² of [`two_over_near_one`] measured no faster here). A
/// result beyond `T`'s range is an [`Error::Float32Overflow`] of its element
/// (and is not written).
pub(crate) fn rotate_loop<T: Element>(
    q: &[[T; 4]],
    nq: usize,
    v: &[[T; 3]],
    nv: usize,
    output: &mut [[T; 3]],
) -> Result<(), Error> {
    let single = |i: usize, target: &mut [T; 3]| -> Result<(), Error> {
        let raw = raw_quaternion(&q[if nq == 1 { 0 } else { i }]);
        let vector = load(&v[if nv == 1 { 0 } else { i }]);
        let rotated = if rotates_plainly(raw.length_squared(), vector) {
            rotate_by_quaternion(raw, DVec3::from_array(vector))
                .to_array()
                .map(|x| x + 0.0)
        } else {
            let r = Rotation::from_dquat(raw).map_err(|e| e.at_index(i))?;
            r.apply(vector).map_err(|e| e.at_index(i))?
        };
        let narrow = rotated.map(T::from_f64);
        if !narrow.iter().all(|x| x.is_finite()) {
            return Err(Error::Float32Overflow { argument: "result" }.at_index(i));
        }
        *target = narrow;
        Ok(())
    };
    const XYZW: QuaternionOrder = QuaternionOrder::Xyzw;
    paired_two_apart(
        (q, v, nq == nv),
        output,
        |sq, sv, target| {
            let quaternion = ordered(load_pair(sq), XYZW);
            let vector = load_pair(sv);
            // |v| < 1e38 as well: no component of the result beyond f32's range.
            let small = vector_norms_below(vector, ROTATE_NARROW_MAX);
            if !f64x2::all(rotates_plainly(quaternion.norm_squared(), vector) & small) {
                return false;
            }
            let rotated = rotate_lanes(quaternion, vector).map(|x| x.positive_zero());
            store_pair(target, rotated);
            true
        },
        single,
    )
}

/// The bound on |v|² of [`rotate_loop`]'s pairs: rotated, no component
/// reaches `f32::MAX` (3.4e38).
const ROTATE_NARROW_MAX: f64 = 1e76;

/// Per lane: |v|² below `max`, and |v|² above [`ROTATE_MIN`] or v = 0 (NaN fails).
#[inline(always)]
fn vector_norms_below(v: [f64x2; 3], max: f64) -> f64x2 {
    let (low, zero) = (f64x2::splat(ROTATE_MIN), f64x2::splat(0.0));
    let vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let is_zero = v[0].eq(zero) & v[1].eq(zero) & v[2].eq(zero);
    vv.lt(f64x2::splat(max)) & (vv.gt(low) | is_zero)
}

/// Shortest-path slerp of `a[i]` towards `b[i]` by `t` (finite).
pub(crate) fn slerp_loop<T: Element>(
    a: &[[T; 4]],
    na: usize,
    b: &[[T; 4]],
    nb: usize,
    t: f64,
    output: &mut [[T; 4]],
) -> Result<(), Error> {
    let single = |i: usize, target: &mut [T; 4]| -> Result<(), Error> {
        let ra = quaternion_element(&a[if na == 1 { 0 } else { i }], i)?;
        let rb = quaternion_element(&b[if nb == 1 { 0 } else { i }], i)?;
        let q =
            slerp_unit(ra.unit(), rb.unit(), t, SlerpPath::Shortest).map_err(|e| e.at_index(i))?;
        store(
            target,
            Rotation::from_unit(q).to_quaternion_array(QuaternionOrder::Xyzw),
        );
        Ok(())
    };
    let xyzw = QuaternionOrder::Xyzw;
    staged_two(
        (a, b, na == nb && (0.0..=1.0).contains(&t)),
        output,
        |sa, sb| {
            let (qa, plain_a) = normalize_lanes(quaternion_pair_by_halves(&sa[0], &sa[1], xyzw));
            let (qb, plain_b) = normalize_lanes(quaternion_pair_by_halves(&sb[0], &sb[1], xyzw));
            let (qa, qb, distances, in_range) = slerp_ends_lanes(qa, qb);
            ((qa, qb, plain_a & plain_b & in_range), distances)
        },
        (
            |distances| slerp_angle_lanes(*distances, t),
            |angle| slerp_weights_lanes(*angle),
        ),
        |&(qa, qb, plain_inputs), weights, target| {
            let (q, plain) = slerp_point_lanes(qa, qb, *weights, plain_inputs);
            let ok = every_lane(plain & !q.w.eq(f64x2::splat(0.0)));
            if ok {
                store_canonical_pair(target, q, xyzw);
            }
            ok
        },
        single,
    )
}

/// Runs the tight loop for `from → to` on `T` data directly, if there is
/// one: quaternion → matrix, whose nine numbers out per four in make
/// widening a chunk at a time cost the most (about 1.4× its time), Euler
/// angles → quaternion (1.08×) and matrix → quaternion (f32 numbers read
/// and written two or four at a time: faster than widening chunks); the
/// other conversions exist once, for `f64`, and get other data through
/// [`chunked`](crate::batch) (quaternion → Euler angles within 5% of its
/// own `f32` instance, which would add 2.1 KB gzipped). Lengths must have
/// been checked.
pub(crate) fn convert_direct<T: Element>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    output: &mut [T],
) -> Option<Result<(), Error>> {
    match (from, to) {
        (Format::Quaternion(order), Format::Matrix(layout)) => Some(quaternions_to_matrices(
            input.as_chunks().0,
            output.as_chunks_mut().0,
            order,
            layout == MatrixLayout::ColumnMajor,
        )),
        (Format::Matrix(layout), Format::Quaternion(order)) => Some(matrices_to_quaternions(
            input.as_chunks().0,
            options,
            T::MATRIX_ROUNDING,
            output.as_chunks_mut().0,
            layout == MatrixLayout::ColumnMajor,
            order,
        )),
        (Format::Euler(sequence), Format::Quaternion(order)) => Some(eulers_to_quaternions(
            input.as_chunks().0,
            sequence,
            options,
            output.as_chunks_mut().0,
            order,
        )),
        _ => None,
    }
}

/// Runs the tight loop for `from → to` if there is one. Lengths must have
/// been checked (whole elements, output of the right size).
pub(crate) fn convert_fast(
    input: &[f64],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [f64],
) -> Option<Result<(), Error>> {
    let column_major = |layout| layout == MatrixLayout::ColumnMajor;
    Some(match (from, to) {
        (Format::Quaternion(order), Format::Matrix(layout)) => quaternions_to_matrices(
            input.as_chunks().0,
            output.as_chunks_mut().0,
            order,
            column_major(layout),
        ),
        (Format::Matrix(layout), Format::Quaternion(order)) => matrices_to_quaternions(
            input.as_chunks().0,
            options,
            rounding,
            output.as_chunks_mut().0,
            column_major(layout),
            order,
        ),
        (Format::Euler(sequence), Format::Quaternion(order)) => eulers_to_quaternions(
            input.as_chunks().0,
            sequence,
            options,
            output.as_chunks_mut().0,
            order,
        ),
        (Format::Quaternion(order), Format::Euler(sequence)) => quaternions_to_eulers(
            input.as_chunks().0,
            sequence,
            options,
            output.as_chunks_mut().0,
            order,
        ),
        _ => return None,
    })
}
