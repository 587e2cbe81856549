//! Tight loops for the batch conversions people run on large arrays:
//! quaternion ↔ matrix and quaternion ↔ Euler angles. Each element goes
//! through the scalar API (whose plain path is inlined and whose unusual
//! inputs go to a cold path), with fixed-size reads and writes and the
//! order and layout fixed per loop, so the loop body is straight-line code.
//! Results and errors are exactly those of [`batch::convert_into`](crate::batch::convert_into).

use glam::{DQuat, DVec3};

use wide::f64x2;

use crate::batch::{ConvertOptions, Element, Format};
use crate::error::Error;
use crate::euler::{euler_angles_lanes, euler_quaternion_lanes, EulerSequence};
use crate::fastmath::{sin_cos_applies, sin_cos_lanes};
use crate::interpolate::{shortest_slerp_lanes, slerp_unit, SlerpPath};
use crate::lanes::{lanes, pair, Quat, Real};
use crate::matrix::MatrixLayout;
use crate::matrix::{
    matrix_lanes, matrix_of_quaternion, plain_matrix_lanes, shepperd_column_lanes,
};
use crate::rotation::Quaternion;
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

/// Two quaternions as lanes.
#[inline(always)]
fn quaternion_pair(a: Quaternion, b: Quaternion) -> Quat<f64x2> {
    Quat {
        w: pair(a.w, b.w),
        x: pair(a.x, b.x),
        y: pair(a.y, b.y),
        z: pair(a.z, b.z),
    }
}

/// The plain-norm mask of two quaternions.
#[inline(always)]
fn plain_pair(q: Quat<f64x2>) -> bool {
    let n2 = q.norm_squared();
    f64x2::all(n2.gt(f64x2::splat(1e-290)) & n2.lt(f64x2::splat(1e290)))
}

/// Lane `l` of a matrix of lanes.
#[inline(always)]
fn matrix_lane(m: [[f64x2; 3]; 3], l: usize) -> [[f64; 3]; 3] {
    m.map(|row| row.map(|v| lanes(v)[l]))
}

#[inline(always)]
fn matrix_out(m: [[f64; 3]; 3], column_major: bool) -> [f64; 9] {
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
fn store_canonical_pair<T: Element>(target: &mut [[T; 4]], q: Quat<f64x2>, order: QuaternionOrder) {
    let c = canonical_lanes(q);
    let [w, x, y, z] = [c.w, c.x, c.y, c.z].map(lanes);
    for l in 0..2 {
        store(
            &mut target[l],
            order.write(Quaternion {
                w: w[l],
                x: x[l],
                y: y[l],
                z: z[l],
            }),
        );
    }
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
        |source, target| {
            let q = quaternion_pair(order.read(load(&source[0])), order.read(load(&source[1])));
            if !plain_pair(q) {
                return false;
            }
            let m = matrix_lanes(q);
            store(&mut target[0], matrix_out(matrix_lane(m, 0), column_major));
            store(&mut target[1], matrix_out(matrix_lane(m, 1), column_major));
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
        |source, target| {
            let (ma, mb) = (
                matrix_in(load(&source[0]), column_major),
                matrix_in(load(&source[1]), column_major),
            );
            let m: [[f64x2; 3]; 3] =
                std::array::from_fn(|r| std::array::from_fn(|c| pair(ma[r][c], mb[r][c])));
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
        |source, target| {
            let (a, b) = (
                load(&source[0]).map(|x| unit.to_radians(x)),
                load(&source[1]).map(|x| unit.to_radians(x)),
            );
            let angles = [0, 1, 2].map(|k| pair(a[k], b[k]));
            let halves = angles.map(|x| x * f64x2::splat(0.5));
            if !halves.iter().all(|h| f64x2::all(sin_cos_applies(*h))) {
                return false; // non-finite or huge: the scalar path names or reduces them
            }
            let q = euler_quaternion_lanes(sequence, halves.map(sin_cos_lanes));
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
    paired(
        input,
        output,
        |source, target| {
            let q = quaternion_pair(order.read(load(&source[0])), order.read(load(&source[1])));
            let (q, plain) = normalize_lanes(q);
            if !f64x2::all(plain) {
                return false;
            }
            let (angles, _) = euler_angles_lanes(q, sequence);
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
/// plain case multiplies the quaternions as given and normalises once.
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
        let product = if plain_norm(qa) && plain_norm(qb) {
            Rotation::from_dquat(qa * qb).ok()
        } else {
            None
        };
        let r = match product {
            Some(r) => r,
            None => {
                let ra = Rotation::from_dquat(qa).map_err(|e| e.at_index(i))?;
                let rb = Rotation::from_dquat(qb).map_err(|e| e.at_index(i))?;
                ra.compose(&rb)
            }
        };
        store(target, r.to_quaternion_array(QuaternionOrder::Xyzw));
        Ok(())
    };
    let mut done = 0;
    if na == nb {
        // Two elements at a time, in lanes; the same operations as `single`.
        let (pairs, _) = output.as_chunks_mut::<2>();
        for (k, target) in pairs.iter_mut().enumerate() {
            let (i, j) = (2 * k, 2 * k + 1);
            let read = |v: &[T; 4]| QuaternionOrder::Xyzw.read(load(v));
            let qa = quaternion_pair(read(&a[i]), read(&a[j]));
            let qb = quaternion_pair(read(&b[i]), read(&b[j]));
            let (unit, plain) = normalize_lanes(qa.mul(qb));
            let ok = plain_pair(qa)
                && plain_pair(qb)
                && f64x2::all(plain)
                && f64x2::all(!unit.w.eq(f64x2::splat(0.0)));
            if ok {
                store_canonical_pair(target, unit, QuaternionOrder::Xyzw);
            } else {
                let [t0, t1] = target;
                single(i, t0)?;
                single(j, t1)?;
            }
        }
        done = 2 * pairs.len();
    }
    for (i, target) in output.iter_mut().enumerate().skip(done) {
        single(i, target)?;
    }
    Ok(())
}

/// The range of |q|² and |v| in which vectors are rotated straight from the
/// quaternion as given.
const ROTATE_MIN: f64 = 1e-100;
const ROTATE_MAX: f64 = 1e100;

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
        let largest = vector[0].abs().max(vector[1].abs()).max(vector[2].abs());
        // Plain: |q|² and |v| moderate, so the products |q|²·|v| of the
        // formula from the quaternion as given neither overflow nor underflow.
        let n2 = raw.length_squared();
        let rotated = if n2 > ROTATE_MIN
            && n2 < ROTATE_MAX
            && largest < ROTATE_MAX
            && (largest > ROTATE_MIN || largest == 0.0)
            && vector.iter().all(|x| x.is_finite())
        {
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
    let mut done = 0;
    if nq == nv {
        let (pairs, _) = output.as_chunks_mut::<2>();
        for (k, target) in pairs.iter_mut().enumerate() {
            let (i, j) = (2 * k, 2 * k + 1);
            let read = |v: &[T; 4]| QuaternionOrder::Xyzw.read(load(v));
            let quaternion = quaternion_pair(read(&q[i]), read(&q[j]));
            let (vi, vj) = (load(&v[i]), load(&v[j]));
            let vector = [0, 1, 2].map(|c| pair(vi[c], vj[c]));
            // Plain: finite (x − x = 0), far from overflow and underflow.
            let largest = vector[0].abs().max(vector[1].abs()).max(vector[2].abs());
            let zero = f64x2::splat(0.0);
            let finite = (vector[0] - vector[0]).eq(zero)
                & (vector[1] - vector[1]).eq(zero)
                & (vector[2] - vector[2]).eq(zero);
            let in_range = largest.lt(f64x2::splat(ROTATE_MAX))
                & (largest.gt(f64x2::splat(ROTATE_MIN)) | largest.eq(zero));
            let n2 = quaternion.norm_squared();
            let moderate = n2.gt(f64x2::splat(ROTATE_MIN)) & n2.lt(f64x2::splat(ROTATE_MAX));
            if f64x2::all(moderate & finite & in_range) {
                let rotated = rotate_lanes(quaternion, vector).map(|x| lanes(x.positive_zero()));
                store(
                    &mut target[0],
                    [rotated[0][0], rotated[1][0], rotated[2][0]],
                );
                store(
                    &mut target[1],
                    [rotated[0][1], rotated[1][1], rotated[2][1]],
                );
            } else {
                let [t0, t1] = target;
                single(i, t0)?;
                single(j, t1)?;
            }
        }
        done = 2 * pairs.len();
    }
    for (i, target) in output.iter_mut().enumerate().skip(done) {
        single(i, target)?;
    }
    Ok(())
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
    let mut done = 0;
    if na == nb && (0.0..=1.0).contains(&t) {
        let (pairs, _) = output.as_chunks_mut::<2>();
        for (k, target) in pairs.iter_mut().enumerate() {
            let (i, j) = (2 * k, 2 * k + 1);
            let read = |v: &[T; 4]| QuaternionOrder::Xyzw.read(load(v));
            let (qa, plain_a) = normalize_lanes(quaternion_pair(read(&a[i]), read(&a[j])));
            let (qb, plain_b) = normalize_lanes(quaternion_pair(read(&b[i]), read(&b[j])));
            let (q, plain) = shortest_slerp_lanes(qa, qb, t);
            if f64x2::all(plain_a & plain_b & plain & !q.w.eq(f64x2::splat(0.0))) {
                store_canonical_pair(target, q, QuaternionOrder::Xyzw);
            } else {
                let [t0, t1] = target;
                single(i, t0)?;
                single(j, t1)?;
            }
        }
        done = 2 * pairs.len();
    }
    for (i, target) in output.iter_mut().enumerate().skip(done) {
        single(i, target)?;
    }
    Ok(())
}

/// Runs the tight loop for `from → to` if there is one. Lengths must have
/// been checked (whole elements, output of the right size).
pub(crate) fn convert_fast<T: Element>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [T],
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
