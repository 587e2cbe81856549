//! Tight loops for the batch conversions people run on large arrays:
//! quaternion ↔ matrix and quaternion ↔ Euler angles. Each element goes
//! through the scalar API (whose plain path is inlined and whose unusual
//! inputs go to a cold path), with fixed-size reads and writes and the
//! order and layout fixed per loop, so the loop body is straight-line code.
//! Results and errors are exactly those of [`batch::convert_into`](crate::batch::convert_into).
//!
//! Each loop exists once, for `f64` (each instance is kilobytes of wasm);
//! other element types reach them a chunk at a time through
//! `batch::chunked`, except quaternion → matrix and Euler angles →
//! quaternion, which also run on `f32` directly ([`convert_direct`]), and
//! slerp, which runs on either directly.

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
use crate::lanes::{lanes, pair, Quat, Real};
use crate::matrix::MatrixLayout;
use crate::matrix::{
    matrix_lanes, matrix_of_quaternion, plain_matrix_lanes, shepperd_column_lanes,
};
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
/// general path). Elements are numbered for errors.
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
        if !pair(source, target) {
            let [t0, t1] = target;
            single(2 * k, &source[0], t0)?;
            single(2 * k + 1, &source[1], t1)?;
        }
    }
    let base = 2 * in_pairs.len();
    for (j, (source, target)) in in_rest.iter().zip(out_rest.iter_mut()).enumerate() {
        single(base + j, source, target)?;
    }
    Ok(())
}

/// The two-input form of [`paired`], for kernels whose inputs may be one
/// element broadcast against many: with `zip` (inputs of the same length)
/// `pair` runs on two elements of each at a time and `single(i, target)` on
/// the remainder and on pairs it declines; otherwise `single` runs on all.
#[inline(always)]
fn paired_two<A, B, O>(
    (a, b, zip): (&[A], &[B], bool),
    output: &mut [O],
    mut pair: impl FnMut(&[A; 2], &[B; 2], &mut [O; 2]) -> bool,
    single: impl Fn(usize, &mut O) -> Result<(), Error>,
) -> Result<(), Error> {
    let mut done = 0;
    if zip {
        let (a_pairs, b_pairs) = (a.as_chunks::<2>().0, b.as_chunks::<2>().0);
        let (pairs, _) = output.as_chunks_mut::<2>();
        for (k, ((sa, sb), target)) in a_pairs
            .iter()
            .zip(b_pairs)
            .zip(pairs.iter_mut())
            .enumerate()
        {
            if !pair(sa, sb, target) {
                let [t0, t1] = target;
                single(2 * k, t0)?;
                single(2 * k + 1, t1)?;
            }
        }
        done = 2 * pairs.len();
    }
    for (i, target) in output.iter_mut().enumerate().skip(done) {
        single(i, target)?;
    }
    Ok(())
}

/// Pairs in a block of a staged kernel: the first stage's results for a
/// block wait on the stack (a few kilobytes) for the second.
const BLOCK: usize = 16;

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
        let blocks = a_pairs
            .chunks(BLOCK)
            .zip(b_pairs.chunks(BLOCK))
            .zip(pairs.chunks_mut(BLOCK));
        for (block, ((sa, sb), targets)) in blocks.enumerate() {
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
                    let k = block * BLOCK + j;
                    let [t0, t1] = target;
                    single(2 * k, t0)?;
                    single(2 * k + 1, t1)?;
                }
            }
        }
        done = 2 * pairs.len();
    }
    for (i, target) in output.iter_mut().enumerate().skip(done) {
        single(i, target)?;
    }
    Ok(())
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
    let blocks = in_pairs.chunks(BLOCK).zip(out_pairs.chunks_mut(BLOCK));
    for (block, (sources, targets)) in blocks.enumerate() {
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
                let k = block * BLOCK + j;
                let [t0, t1] = target;
                single(2 * k, &source[0], t0)?;
                single(2 * k + 1, &source[1], t1)?;
            }
        }
    }
    let base = 2 * in_pairs.len();
    for (j, (source, target)) in in_rest.iter().zip(out_rest.iter_mut()).enumerate() {
        single(base + j, source, target)?;
    }
    Ok(())
}

/// True when every lane of `mask` is set (the two sign bits: one
/// `bitmask` in WebAssembly, where `all_true` of 64-bit lanes is a dozen
/// instructions).
#[inline(always)]
fn every_lane(mask: f64x2) -> bool {
    mask.to_bitmask() == 0b11
}

/// [`quaternion_pair`] read as halves: two consecutive numbers of an
/// element at a time (one vector load each for `f64`), then regrouped by
/// component (shuffles), instead of a lane at a time.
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

/// Number `k` of elements `a` and `b` as lanes, read where they are: copying
/// the elements into arrays first made LLVM spill them to the stack and read
/// them back as vectors, which stalls store-to-load forwarding (about 40% of
/// the matrix → quaternion time in wasm).
#[inline(always)]
fn lanes_at<T: Element, const N: usize>(a: &[T; N], b: &[T; N], k: usize) -> f64x2 {
    pair(a[k].to_f64(), b[k].to_f64())
}

/// Two quaternions stored in `order` as lanes.
#[inline(always)]
fn quaternion_pair<T: Element>(a: &[T; 4], b: &[T; 4], order: QuaternionOrder) -> Quat<f64x2> {
    let [w, x, y, z] = match order {
        QuaternionOrder::Xyzw => [3, 0, 1, 2],
        QuaternionOrder::Wxyz => [0, 1, 2, 3],
    };
    Quat {
        w: lanes_at(a, b, w),
        x: lanes_at(a, b, x),
        y: lanes_at(a, b, y),
        z: lanes_at(a, b, z),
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

/// The plain-norm mask of two quaternions.
#[inline(always)]
fn plain_pair(q: Quat<f64x2>) -> bool {
    let n2 = q.norm_squared();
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
    paired(
        input,
        output,
        move |source, target| {
            let q = quaternion_pair(&source[0], &source[1], order);
            if !plain_pair(q) {
                return false;
            }
            let [t0, t1] = target;
            store_lanes(t0, t1, matrix_out(matrix_lanes(q), column_major));
            true
        },
        |i, source, target| {
            let q = order.read(load(source));
            let raw = DQuat::from_xyzw(q.x, q.y, q.z, q.w);
            // The plain case needs no normalisation: the matrix formula divides by |q|².
            let m = if plain_norm(raw) {
                matrix_of_quaternion(raw)
            } else {
                Rotation::from_quaternion(q)
                    .map_err(|e| e.at_index(i))?
                    .to_matrix()
            };
            store(target, matrix_out(m, column_major));
            Ok(())
        },
    )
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
    paired(
        input,
        output,
        move |source, target| {
            let at = |r: usize, c: usize| {
                let k = if column_major { 3 * c + r } else { 3 * r + c };
                lanes_at(&source[0], &source[1], k)
            };
            let m: [[f64x2; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| at(r, c)));
            if !(tolerance.is_finite() && f64x2::all(plain_matrix_lanes(m, tolerance, rounding))) {
                return false;
            }
            let (q, plain) = normalize_lanes(shepperd_column_lanes(m));
            if !f64x2::all(plain & !q.w.eq(f64x2::splat(0.0))) {
                return false;
            }
            store_canonical_pair(target, q, order);
            true
        },
        |i, source, target| {
            let m = matrix_in(load(source), column_major);
            let r = Rotation::from_matrix_rounded(&m, options.matrix, rounding)
                .map_err(|e| e.at_index(i))?;
            store(target, r.to_quaternion_array(order));
            Ok(())
        },
    )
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
            let angles = load(source).map(|a| unit.to_radians(a));
            let r = Rotation::from_euler(sequence, angles).map_err(|e| e.at_index(i))?;
            store(target, r.to_quaternion_array(order));
            Ok(())
        },
    )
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
/// is the product, one normalisation and the sign.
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
        let product = qa * qb;
        let r = if plain_norm(product) {
            Rotation::from_dquat(product).map_err(|e| e.at_index(i))?
        } else {
            let ra = Rotation::from_dquat(qa).map_err(|e| e.at_index(i))?;
            let rb = Rotation::from_dquat(qb).map_err(|e| e.at_index(i))?;
            ra.compose(&rb)
        };
        store(target, r.to_quaternion_array(QuaternionOrder::Xyzw));
        Ok(())
    };
    // Two elements at a time, in lanes; the same operations as `single`.
    let xyzw = QuaternionOrder::Xyzw;
    paired_two(
        (a, b, na == nb),
        output,
        |sa, sb, target| {
            let qa = quaternion_pair(&sa[0], &sa[1], xyzw);
            let qb = quaternion_pair(&sb[0], &sb[1], xyzw);
            let (unit, plain) = normalize_lanes(qa.mul(qb));
            let ok = f64x2::all(plain & !unit.w.eq(f64x2::splat(0.0)));
            if ok {
                store_canonical_pair(target, unit, xyzw);
            }
            ok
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
/// case rotates by the quaternion as given (the formula divides by |q|²).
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
        store(target, rotated);
        Ok(())
    };
    let xyzw = QuaternionOrder::Xyzw;
    paired_two(
        (q, v, nq == nv),
        output,
        |sq, sv, target| {
            let quaternion = quaternion_pair(&sq[0], &sq[1], xyzw);
            let vector = [0, 1, 2].map(|c| lanes_at(&sv[0], &sv[1], c));
            let ok = f64x2::all(rotates_plainly(quaternion.norm_squared(), vector));
            if ok {
                let [t0, t1] = target;
                let rotated = rotate_lanes(quaternion, vector).map(|x| x.positive_zero());
                store_lanes(t0, t1, rotated);
            }
            ok
        },
        single,
    )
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
/// widening a chunk at a time cost the most (about 1.4× its time), and
/// Euler angles → quaternion (1.08×); the other kernels exist once, for
/// `f64`, and get other data through [`chunked`](crate::batch) (quaternion
/// → Euler angles within 5% of its own `f32` instance, which would add
/// 2.1 KB gzipped). Lengths must have been checked.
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
