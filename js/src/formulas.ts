// Formulas the JS layer holds for the per-call operations of `Rotation`, so that
// the common case needs no call into the core: each is the core's own formula
// (src/rotation.rs, euler.rs, matrix.rs, interpolate.rs, fastmath.rs) with the
// same operations in the same order (Rust contracts no a·b + c into an FMA, and
// neither does JS), so the results have the same bits. Each returns false where
// the core would take its unusual path (non-finite or huge or tiny inputs, a
// half turn's canonical sign, a sum of squares that needs rescaling, …): the
// caller then asks the core, which also owns every error.
// tests/node/api/formulas.test.mjs checks every formula against the core, bit
// for bit, on the accuracy fixtures and on random and adversarial inputs.
//
// A rotation is an array of 4 doubles, x, y, z, w (what a `Rotation` holds);
// formulas take arrays and return new ones (or null: ask the core), and the
// helpers that take numbers (firstQuadrant, atan2) are called from one place
// per formula, for V8 to inline: between functions it does not inline, V8
// passes fractional numbers as heap objects, an allocation each, which would
// cost more than the arithmetic.

/** Results that are not a new array (angleTo's angle, toEuler's five numbers). */
export const out: number[] = [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5];

/** A new array for a result quaternion, of doubles from the start (one elements kind for all). */
export function quaternion(): number[] {
  return [0.5, 0.5, 0.5, 0.5];
}

const PI = Math.PI;
const TAU = 2 * Math.PI;
const FRAC_PI_2 = Math.PI / 2;
const DEGREES_PER_RADIAN = 180 / Math.PI; // Rust's f64::to_degrees factor
const RADIANS_PER_DEGREE = Math.PI / 180; // and f64::to_radians'
/** Squared norms the core uses without rescaling: (1e-290, 1e290). */
const SAFE_MIN = 1e-290;
const SAFE_MAX = 1e290;
/** GIMBAL_LOCK_TOLERANCE (src/euler.rs). */
const LOCK = 4 * Number.EPSILON;
/** ROUNDING_ORTHOGONALITY_ERROR (src/matrix.rs). */
const ROUNDING = 32 * Number.EPSILON;
/** DEFAULT_MATRIX_TOLERANCE. */
export const DEFAULT_TOLERANCE = 1e-6;

/** The sign bit of a number (true for −0). */
function signBit(x: number): boolean {
  return x < 0 || (x === 0 && 1 / x < 0);
}

/**
 * q (x, y, z, w) divided by its norm (`normalize_lanes`) and made canonical
 * (`canonical`: times the sign of w, +0 added), in place. False where the core
 * goes another way: `checked` and a squared norm outside (1e-290, 1e290), or
 * w = 0 (the half-turn rule is the core's).
 */
function finish(q: number[], checked: boolean): boolean {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  const n2 = w * w + x * x + y * y + z * z;
  if (checked && !(n2 > SAFE_MIN && n2 < SAFE_MAX)) return false;
  const s = 1 / Math.sqrt(n2);
  const uw = w * s;
  if (uw === 0 || uw !== uw) return false;
  const sign = uw < 0 ? -1 : 1;
  q[0] = x * s * sign + 0;
  q[1] = y * s * sign + 0;
  q[2] = z * s * sign + 0;
  q[3] = uw * sign + 0;
  return true;
}

// ---------------------------------------------------------------------------
// src/fastmath.rs

const P1 = 1.5707963267341256;
const P2 = 6.077100506303966e-11;
const P3 = 2.0222662487959506e-21;
const FRAC_2_PI = 0.636619772367581343075535053490057448;
const ROUNDING_MAGIC = 6755399441055744.0;
const REDUCTION_LIMIT = 823_549.6;

const S1 = -1 / 6, S2 = 1 / 120, S3 = -1 / 5040, S4 = 1 / 362880, S5 = -1 / 39916800;
const S6 = 1 / 6227020800, S7 = -1 / 1307674368000, S8 = 1 / 355687428096000;
const C1 = 1 / 24, C2 = -1 / 720, C3 = 1 / 40320, C4 = -1 / 3628800, C5 = 1 / 479001600;
const C6 = -1 / 87178291200, C7 = 1 / 20922789888000, C8 = -1 / 6402373705728000;

/** s, c, −s, −c of one sinCos, for the quadrant to pick from. */
const TURN: number[] = [0.5, 0.5, 0.5, 0.5];

/** sinCos(n): the arguments at ANGLE[0…n], results at SIN[k] and COS[k]. */
const ANGLE: number[] = [0.5, 0.5, 0.5];
const SIN: number[] = [0.5, 0.5, 0.5];
const COS: number[] = [0.5, 0.5, 0.5];

/** `sin_cos_lanes` of ANGLE[0…n] (each below the reduction limit). */
function sinCos(n: number): void {
  for (let slot = 0; slot < n; slot++) {
    const x = ANGLE[slot]!;
    const k = x * FRAC_2_PI + ROUNDING_MAGIC - ROUNDING_MAGIC;
    const r = x - k * P1 - k * P2 - k * P3;
    const z = r * r;
    const s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * (S6 + z * (S7 + z * S8)))))));
    const cp = C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * (C6 + z * (C7 + z * C8))))));
    const half = 0.5 * z;
    const w = 1 - half;
    const c = w + (1 - w - half + z * z * cp);
    // The quadrant k mod 4 (k is a whole number, |k| < 2²⁰) picks (s, c), (c, −s),
    // (−s, −c) or (−c, s): the core's selects, here by index (no branch to mispredict).
    const quadrant = (k | 0) & 3;
    (TURN[0] = s), (TURN[1] = c), (TURN[2] = -s), (TURN[3] = -c);
    SIN[slot] = TURN[quadrant]!;
    COS[slot] = TURN[(quadrant + 1) & 3]!;
  }
}

/** The breakpoints c = tan(jπ/12) and atan(c) as hi + lo. */
const ATAN_C = [0.5, 0.2679491924311227, 0.5773502691896257, 1.0];
const ATAN_HI = [0.5, 0.2617993877991494, 0.5235987755982988, Math.PI / 4];
const ATAN_LO = [0.5, 1.8752499114174e-17, 3.2330503585443845e-17, 3.061616997868383e-17];
(ATAN_C[0] = 0), (ATAN_HI[0] = 0), (ATAN_LO[0] = 0); // (arrays of doubles: the 0.5s above)
const SWITCH0 = 0.13165249758739586, SWITCH1 = 0.41421356237309503, SWITCH2 = 0.7673269879789604;
const FRAC_PI_2_LO = 6.123233995736766e-17;
const PI_LO = 1.2246467991473532e-16;
const A3 = -1 / 3, A5 = 1 / 5, A7 = -1 / 7, A9 = 1 / 9, A11 = -1 / 11, A13 = 1 / 13, A15 = -1 / 15;
const A17 = 1 / 17, A19 = -1 / 19;

/** The angle from the nearer axis of the last firstQuadrant (its `atan_unit`). */
const NEARER: number[] = [0.5];
/** toEuler's three atan2s: arguments at Y[k], X[k], results at ATAN[k]. */
const Y: number[] = [0.5, 0.5, 0.5];
const X: number[] = [0.5, 0.5, 0.5];
const ATAN: number[] = [0.5, 0.5, 0.5];

/**
 * `first_quadrant_atan2_lanes`: atan2(y, x) for finite y, x ≥ +0, and the
 * angle from the nearer axis (atan2(min, max)) to NEARER[0].
 */
function firstQuadrant(y: number, x: number): number {
  const swap = y > x;
  const z = x === 0 && y === 0 ? 0 : swap ? x / y : y / x;
  // atan_unit: the breakpoint nearest z (the core's selects, by index)
  const j = (z > SWITCH0 ? 1 : 0) + (z > SWITCH1 ? 1 : 0) + (z > SWITCH2 ? 1 : 0);
  const c = ATAN_C[j]!;
  const t = (z - c) / (1 + z * c);
  const u = t * t;
  const series = A3 + u * (A5 + u * (A7 + u * (A9 + u * (A11 + u * (A13 + u * (A15 + u * (A17 + u * A19)))))));
  const nearer = ATAN_HI[j]! + (ATAN_LO[j]! + (t + t * u * series));
  NEARER[0] = nearer;
  return swap ? FRAC_PI_2 - nearer + FRAC_PI_2_LO : nearer;
}

/** `atan2_lanes` for finite y and x. */
function atan2(y: number, x: number): number {
  let a = firstQuadrant(Math.abs(y), Math.abs(x));
  if (signBit(x)) a = PI - a + PI_LO;
  return signBit(y) ? -a : a;
}

// ---------------------------------------------------------------------------
// src/rotation.rs

/** `Rotation::from_quaternion` of q (any x, y, z, w), in place, canonical; false for the core's unusual quaternions. */
export function fromQuaternion(q: number[]): boolean {
  return finish(q, true);
}

/**
 * `a · b` (the core's `product`, renormalised, canonical), with a's vector part
 * times `sign` first: 1 for compose, −1 (the conjugate: exact) for difference.
 */
function product(a: number[], b: number[], sign: number): number[] | null {
  const ax = a[0]! * sign, ay = a[1]! * sign, az = a[2]! * sign, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  const q = quaternion();
  // The core's grouping (`Quat::mul`, src/lanes.rs): (w·v' + v·w') + cross, and
  // w·w' − v·v', so that a · a⁻¹ has a vector part of exactly 0.
  q[0] = aw * bx + ax * bw + (ay * bz - az * by);
  q[1] = aw * by + ay * bw + (az * bx - ax * bz);
  q[2] = aw * bz + az * bw + (ax * by - ay * bx);
  q[3] = aw * bw - (ax * bx + ay * by + az * bz);
  return finish(q, true) ? q : null;
}

/** `a · b`. */
export function compose(a: number[], b: number[]): number[] | null {
  return product(a, b, 1);
}

/** `a⁻¹ · b`: the conjugate of a times b. */
export function difference(a: number[], b: number[]): number[] | null {
  return product(a, b, -1);
}

/** The inverse: the conjugate, canonical. */
export function inverse(a: number[]): number[] | null {
  const w = a[3]!;
  if (w === 0 || w !== w) return null;
  const s = w < 0 ? -1 : 1;
  const q = quaternion();
  q[0] = -a[0]! * s + 0;
  q[1] = -a[1]! * s + 0;
  q[2] = -a[2]! * s + 0;
  q[3] = w * s + 0;
  return q;
}

/** `R v` (`rotate_by_quaternion`), v at v[0…3]: a new [x, y, z]; null for non-finite, huge or tiny vectors. */
export function apply(a: number[], v: ArrayLike<number>): number[] | null {
  const vx = v[0]!, vy = v[1]!, vz = v[2]!;
  const largest = Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz));
  // NaN fails both comparisons, as in the core.
  if (!(largest < 1e150 && (largest > 1e-150 || largest === 0))) return null;
  const x = a[0]!, y = a[1]!, z = a[2]!, w = a[3]!;
  const s = 2 / (x * x + y * y + z * z + w * w);
  const uv0 = y * vz - z * vy, uv1 = z * vx - x * vz, uv2 = x * vy - y * vx;
  const uuv0 = y * uv2 - z * uv1, uuv1 = z * uv0 - x * uv2, uuv2 = x * uv1 - y * uv0;
  const r = [0.5, 0.5, 0.5];
  r[0] = vx + (uv0 * w + uuv0) * s + 0;
  r[1] = vy + (uv1 * w + uuv1) * s + 0;
  r[2] = vz + (uv2 * w + uuv2) * s + 0;
  return r;
}

/** The geodesic angle (`rotation_angle_between`, at most π; degrees for 1) to out[0]; false: ask the core. */
export function angleTo(a: number[], b: number[], degrees: number): boolean {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const v0 = aw * bx - bw * ax - (ay * bz - az * by);
  const v1 = aw * by - bw * ay - (az * bx - ax * bz);
  const v2 = aw * bz - bw * az - (ax * by - ay * bx);
  const s = v0 * v0 + v1 * v1 + v2 * v2;
  let n: number;
  if (s > SAFE_MIN && s < SAFE_MAX) n = Math.sqrt(s);
  else if (v0 === 0 && v1 === 0 && v2 === 0) n = 0;
  else return false; // norm::norm rescales
  const aw2 = Math.abs(w);
  if (!(aw2 < Infinity && n < Infinity)) return false;
  let angle = 2 * firstQuadrant(n, aw2); // atan2 of two numbers ≥ +0

  if (angle > PI) angle = PI;
  out[0] = degrees === 1 ? angle * DEGREES_PER_RADIAN : angle;
  return true;
}

// ---------------------------------------------------------------------------
// src/matrix.rs

/** The rotation matrix (`matrix_lanes`) into out[0…9]: rows, or columns for layout 1. */
export function toMatrix(a: number[], layout: number): void {
  const x = a[0]!, y = a[1]!, z = a[2]!, w = a[3]!;
  const s = 2 / (x * x + y * y + z * z + w * w);
  const xx = x * x * s, yy = y * y * s, zz = z * z * s;
  const xy = x * y * s, xz = x * z * s, yz = y * z * s;
  const wx = w * x * s, wy = w * y * s, wz = w * z * s;
  out[0] = 1 - (yy + zz) + 0;
  out[4] = 1 - (xx + zz) + 0;
  out[8] = 1 - (xx + yy) + 0;
  const m01 = xy - wz + 0, m02 = xz + wy + 0, m10 = xy + wz + 0;
  const m12 = yz - wx + 0, m20 = xz - wy + 0, m21 = yz + wx + 0;
  if (layout === 1) {
    (out[1] = m10), (out[2] = m20), (out[3] = m01), (out[5] = m21), (out[6] = m02), (out[7] = m12);
  } else {
    (out[1] = m01), (out[2] = m02), (out[3] = m10), (out[5] = m12), (out[6] = m20), (out[7] = m21);
  }
}

/** The rotation matrix as three new rows (`matrix_lanes`). */
export function toRows(a: number[]): number[][] {
  const x = a[0]!, y = a[1]!, z = a[2]!, w = a[3]!;
  const s = 2 / (x * x + y * y + z * z + w * w);
  const xx = x * x * s, yy = y * y * s, zz = z * z * s;
  const xy = x * y * s, xz = x * z * s, yz = y * z * s;
  const wx = w * x * s, wy = w * y * s, wz = w * z * s;
  const r0 = [0.5, 0.5, 0.5], r1 = [0.5, 0.5, 0.5], r2 = [0.5, 0.5, 0.5];
  (r0[0] = 1 - (yy + zz) + 0), (r0[1] = xy - wz + 0), (r0[2] = xz + wy + 0);
  (r1[0] = xy + wz + 0), (r1[1] = 1 - (xx + zz) + 0), (r1[2] = yz - wx + 0);
  (r2[0] = xz - wy + 0), (r2[1] = yz + wx + 0), (r2[2] = 1 - (xx + yy) + 0);
  return [r0, r1, r2];
}

/**
 * `Rotation::from_matrix_with` for a matrix (rows, m[0…9]) that is a rotation
 * to rounding: finite, orthogonality error ≤ 32ε and ≤ `tolerance`, det > 0
 * (normalised Shepperd). False for every other matrix.
 */
export function fromMatrix(m: ArrayLike<number>, tolerance: number): number[] | null {
  if (!(tolerance < Infinity && tolerance > -Infinity)) return null;
  const m00 = m[0]!, m01 = m[1]!, m02 = m[2]!, m10 = m[3]!, m11 = m[4]!, m12 = m[5]!;
  const m20 = m[6]!, m21 = m[7]!, m22 = m[8]!;
  let error = Math.abs(m00 * m00 + m01 * m01 + m02 * m02 - 1);
  let e = Math.abs(m10 * m10 + m11 * m11 + m12 * m12 - 1);
  if (e > error) error = e;
  e = Math.abs(m20 * m20 + m21 * m21 + m22 * m22 - 1);
  if (e > error) error = e;
  e = Math.abs(m00 * m10 + m01 * m11 + m02 * m12);
  if (e > error) error = e;
  e = Math.abs(m00 * m20 + m01 * m21 + m02 * m22);
  if (e > error) error = e;
  e = Math.abs(m10 * m20 + m11 * m21 + m12 * m22);
  if (e > error) error = e;
  const sum = m00 + m01 + m02 + m10 + m11 + m12 + m20 + m21 + m22;
  if (!(sum - sum === 0 && error <= ROUNDING && error <= tolerance)) return null;
  const det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  if (!(det > 0)) return null;
  // Shepperd: the column of 4 q qᵀ with the largest diagonal entry.
  const trace = m00 + m11 + m22;
  const q = quaternion();
  if (m00 <= trace && m11 <= trace && m22 <= trace) {
    (q[3] = 1 + trace), (q[0] = m21 - m12), (q[1] = m02 - m20), (q[2] = m10 - m01);
  } else if (m11 <= m00 && m22 <= m00) {
    (q[3] = m21 - m12), (q[0] = 1 + m00 - m11 - m22), (q[1] = m01 + m10), (q[2] = m02 + m20);
  } else if (m22 <= m11) {
    (q[3] = m02 - m20), (q[0] = m01 + m10), (q[1] = 1 - m00 + m11 - m22), (q[2] = m12 + m21);
  } else {
    (q[3] = m10 - m01), (q[0] = m02 + m20), (q[1] = m12 + m21), (q[2] = 1 - m00 - m11 + m22);
  }
  return finish(q, true) ? q : null;
}

// ---------------------------------------------------------------------------
// src/euler.rs

/** Per sequence code (EulerSequence::ALL): the three axes (0 x, 1 y, 2 z); codes 12… are extrinsic. */
const SEQUENCES = [
  [0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0],
  [0, 1, 0], [0, 2, 0], [1, 0, 1], [1, 2, 1], [2, 0, 2], [2, 1, 2],
];
const AXIS_A: number[] = [], AXIS_B: number[] = [], AXIS_C: number[] = [];
for (let code = 0; code < 24; code++) {
  const axes = SEQUENCES[code % 12]!;
  AXIS_A.push(axes[0]!);
  AXIS_B.push(axes[1]!);
  AXIS_C.push(axes[2]!);
}
/** Per axis, the next axis and the one after it, cyclically (no `%` on the way). */
const NEXT = [1, 2, 0];

/**
 * `Rotation::from_euler` of the angles[0…3] (in the sequence's order; degrees
 * for `degrees` 1), canonical; null for non-finite or huge angles.
 */
export function fromEuler(code: number, angles: ArrayLike<number>, degrees: number): number[] | null {
  for (let k = 0; k < 3; k++) {
    const angle = angles[k]!;
    // AngleUnit::to_radians: degrees are reduced modulo 360 first
    const radians = degrees === 1 && angle - angle === 0 ? (angle % 360) * RADIANS_PER_DEGREE : angle;
    const half = 0.5 * radians;
    // Non-finite angles (NaN included) and huge ones take other paths in the core.
    if (!(Math.abs(half) < REDUCTION_LIMIT)) return null;
    ANGLE[k] = half;
  }
  sinCos(3);
  // euler_quaternion_lanes: elementary(first axis) times the other two (the
  // extrinsic order: the third first), each `times_elementary`:
  // w' = w c − v_i s, v_i' = w s + v_i c, v_j' = v_j c + v_k s, v_k' = v_k c − v_j s
  // with (i, j, k) the axis and the two after it, cyclically.
  const intrinsic = code < 12;
  const a0 = intrinsic ? AXIS_A[code]! : AXIS_C[code]!, a1 = AXIS_B[code]!, a2 = intrinsic ? AXIS_C[code]! : AXIS_A[code]!;
  const f0 = intrinsic ? 0 : 2, f2 = intrinsic ? 2 : 0;
  const s0 = SIN[f0]!, c0 = COS[f0]!;
  let w = c0, x = 0, y = 0, z = 0;
  if (a0 === 0) x = s0;
  else if (a0 === 1) y = s0;
  else z = s0;
  for (let step = 0; step < 2; step++) {
    const axis = step === 0 ? a1 : a2, slot = step === 0 ? 1 : f2;
    const s = SIN[slot]!, c = COS[slot]!;
    let nw: number, nx: number, ny: number, nz: number;
    if (axis === 0) {
      (nw = w * c - x * s), (nx = w * s + x * c), (ny = y * c + z * s), (nz = z * c - y * s);
    } else if (axis === 1) {
      (nw = w * c - y * s), (ny = w * s + y * c), (nz = z * c + x * s), (nx = x * c - z * s);
    } else {
      (nw = w * c - z * s), (nz = w * s + z * c), (nx = x * c + y * s), (ny = y * c - x * s);
    }
    (w = nw), (x = nx), (y = ny), (z = nz);
  }
  const q = quaternion();
  (q[0] = x), (q[1] = y), (q[2] = z), (q[3] = w);
  return finish(q, false) ? q : null;
}

function wrap(angle: number): number {
  return angle > PI ? angle - TAU : angle < -PI ? angle + TAU : angle;
}

/**
 * `intrinsic_angles` of the quaternion q: the angles of `q = q_i(α) q_j(β) q_k(γ)`,
 * α to out[o], β to out[1], γ to out[o2]; the lock distance to out[4].
 * `zeroFirst`: at lock the first angle is 0 (else the third).
 */
function intrinsicAngles(q: number[], i: number, j: number, k: number, zeroFirst: boolean, o: number, o2: number): void {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  const proper = i === k;
  const other = 3 - i - j;
  const sign = j === NEXT[i]! ? 1 : -1;
  const vi = i === 0 ? x : i === 1 ? y : z;
  const vj = j === 0 ? x : j === 1 ? y : z;
  const vk = k === 0 ? x : k === 1 ? y : z;
  let a: number, b: number, c: number, d: number;
  if (proper) {
    const vo = other === 0 ? x : other === 1 ? y : z;
    (a = w), (b = vi), (c = vj), (d = sign * vo);
  } else {
    (a = w - vj), (b = vi - sign * vk), (c = w + vj), (d = vi + sign * vk);
  }
  const outer = Math.sqrt(a * a + b * b);
  const inner = Math.sqrt(c * c + d * d);
  // The three atan2s in one loop: one copy of atan2 for V8 to inline, no
  // number passed to a call (the first, of two numbers ≥ +0, is
  // first_quadrant_atan2's angle).
  (Y[0] = inner), (X[0] = outer), (Y[1] = b), (X[1] = a), (Y[2] = d), (X[2] = c);
  let distance = 0;
  for (let slot = 0; slot < 3; slot++) {
    ATAN[slot] = atan2(Y[slot]!, X[slot]!);
    if (slot === 0) distance = 2 * NEARER[0]!;
  }
  const middle = 2 * ATAN[0]!, p = ATAN[1]!, m = ATAN[2]!;
  const nearZeroMiddle = inner <= outer;
  let first: number, third: number;
  if (distance <= LOCK) {
    if (!zeroFirst) {
      first = nearZeroMiddle ? 2 * p : 2 * m;
      third = 0;
    } else {
      first = 0;
      if (proper) third = nearZeroMiddle ? 2 * p : -2 * m;
      else third = nearZeroMiddle ? -2 * sign * p : 2 * sign * m;
    }
  } else {
    first = p + m;
    third = proper ? p - m : sign * (m - p);
  }
  out[o] = wrap(first) + 0;
  out[1] = (proper ? middle : middle - FRAC_PI_2) + 0;
  out[o2] = wrap(third) + 0;
  out[4] = distance;
}

/**
 * Euler angles of a held (unit, canonical) quaternion into out[0…5]: the three
 * angles in the sequence's order, the lock flag (1 or 0), the lock distance;
 * in degrees for `degrees` 1 (`rotation_to_euler`).
 */
export function toEuler(q: number[], code: number, degrees: number): void {
  const a = AXIS_A[code]!, b = AXIS_B[code]!, c = AXIS_C[code]!;
  // Extrinsic "abc" with angles (α, β, γ) is intrinsic "CBA" with (γ, β, α).
  if (code < 12) intrinsicAngles(q, a, b, c, false, 0, 2);
  else intrinsicAngles(q, c, b, a, true, 2, 0);
  const distance = out[4]!;
  out[3] = distance <= LOCK ? 1 : 0;
  if (degrees === 1) {
    out[0] = out[0]! * DEGREES_PER_RADIAN;
    out[1] = out[1]! * DEGREES_PER_RADIAN;
    out[2] = out[2]! * DEGREES_PER_RADIAN;
    out[4] = distance * DEGREES_PER_RADIAN;
  }
}

// ---------------------------------------------------------------------------
// src/interpolate.rs

/** Shortest-path slerp (`shortest_slerp_lanes`) from a to b by t in [0, 1], canonical; null elsewhere. */
export function slerp(a: number[], b: number[], t: number): number[] | null {
  if (!(t >= 0 && t <= 1)) return null;
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  let bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  const dot = ax * bx + ay * by + az * bz + aw * bw;
  const f = dot < 0 ? -1 : 1;
  (bx *= f), (by *= f), (bz *= f), (bw *= f);
  const dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const difference = dx * dx + dy * dy + dz * dz + dw * dw;
  const sum = sx * sx + sy * sy + sz * sz + sw * sw;
  if (!(difference > SAFE_MIN && difference < SAFE_MAX && sum > SAFE_MIN && sum < SAFE_MAX)) return null;
  const d = Math.sqrt(difference), e = Math.sqrt(sum);
  const omega = 2 * firstQuadrant(d, e);
  // The weights times S = 2|a − b||a + b| = T sin Ω (C = T cos Ω, T = |a − b|² + |a + b|²):
  // the normalisation removes the scale.
  const s = 2 * d * e, c = sum - difference, total = difference + sum;
  ANGLE[0] = t * omega;
  sinCos(1);
  const wa = s * COS[0]! - c * SIN[0]!;
  const wb = total * SIN[0]!;
  const q = quaternion();
  q[3] = aw * wa + bw * wb;
  q[0] = ax * wa + bx * wb;
  q[1] = ay * wa + by * wb;
  q[2] = az * wa + bz * wb;
  return finish(q, true) ? q : null;
}
