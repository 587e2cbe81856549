// Formulas the JS layer holds for the per-call operations of `Rotation`, so that
// the common case needs no call into the core: each is the core's own formula
// (src/rotation.rs, euler.rs, matrix.rs, interpolate.rs, fastmath.rs) with the
// same operations in the same order (Rust contracts no a·b + c into an FMA, and
// neither does JS), so the results have the same bits. Each returns false where
// the core would take its unusual path (non-finite or huge or tiny inputs, a
// half turn's canonical sign, a sum of squares that needs rescaling, …): the
// caller then asks the core, which also owns every error. Results go to `out`.
// tests/node/api/formulas.test.mjs checks every formula against the core, bit
// for bit, on the accuracy fixtures and on random and adversarial inputs.

/** Results of the last formula that returned true (x, y, z, w for a rotation). */
export const out: number[] = [0, 0, 0, 0, 0, 0, 0, 0, 0];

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
 * The canonical form (`canonical`, src/rotation.rs) of a quaternion whose w is
 * not 0, into out[0…4] as x, y, z, w: multiplied by the sign of w, +0 added.
 * False for w = 0 (the half-turn rule is the core's).
 */
function canonical(x: number, y: number, z: number, w: number): boolean {
  if (w === 0 || w !== w) return false;
  const s = w < 0 ? -1 : 1;
  out[0] = x * s + 0;
  out[1] = y * s + 0;
  out[2] = z * s + 0;
  out[3] = w * s + 0;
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

let sinOut = 0;
let cosOut = 0;

function round(y: number): number {
  return y + ROUNDING_MAGIC - ROUNDING_MAGIC;
}

/** `sin_cos_lanes`: sin and cos of x (|x| below the reduction limit) into sinOut, cosOut. */
function sinCos(x: number): void {
  const k = round(x * FRAC_2_PI);
  const r = x - k * P1 - k * P2 - k * P3;
  const z = r * r;
  const s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * (S6 + z * (S7 + z * S8)))))));
  const cp = C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * (C6 + z * (C7 + z * C8))))));
  const half = 0.5 * z;
  const w = 1 - half;
  const c = w + (1 - w - half + z * z * cp);
  const h = k * 0.5;
  const odd = round(h) !== h;
  const quarter = k * 0.25;
  const high = quarter - round(quarter - 0.375) > 0.375;
  let sn = odd ? c : s, cs = odd ? -s : c;
  if (high) (sn = -sn), (cs = -cs);
  sinOut = sn;
  cosOut = cs;
}

const ATAN_C1 = 0.2679491924311227, ATAN_C2 = 0.5773502691896257, ATAN_C3 = 1.0;
const ATAN_HI1 = 0.2617993877991494, ATAN_HI2 = 0.5235987755982988, ATAN_HI3 = Math.PI / 4;
const ATAN_LO1 = 1.8752499114174e-17, ATAN_LO2 = 3.2330503585443845e-17, ATAN_LO3 = 3.061616997868383e-17;
const SWITCH0 = 0.13165249758739586, SWITCH1 = 0.41421356237309503, SWITCH2 = 0.7673269879789604;
const FRAC_PI_2_LO = 6.123233995736766e-17;
const PI_LO = 1.2246467991473532e-16;

/** `atan_unit`: atan(z) for z in [0, 1]. */
function atanUnit(z: number): number {
  let c = 0, hi = 0, lo = 0;
  if (z > SWITCH2) (c = ATAN_C3), (hi = ATAN_HI3), (lo = ATAN_LO3);
  else if (z > SWITCH1) (c = ATAN_C2), (hi = ATAN_HI2), (lo = ATAN_LO2);
  else if (z > SWITCH0) (c = ATAN_C1), (hi = ATAN_HI1), (lo = ATAN_LO1);
  const t = (z - c) / (1 + z * c);
  const u = t * t;
  const series =
    -1 / 3 + u * (1 / 5 + u * (-1 / 7 + u * (1 / 9 + u * (-1 / 11 + u * (1 / 13 + u * (-1 / 15 + u * (1 / 17 + u * (-1 / 19))))))));
  return hi + (lo + (t + t * u * series));
}

let nearerOut = 0;

/** `first_quadrant_atan2_lanes` for finite y, x ≥ 0: atan2(y, x), and atan2(min, max) into nearerOut. */
function firstQuadrantAtan2(y: number, x: number): number {
  const swap = y > x;
  const zeros = x === 0 && y === 0;
  const z = zeros ? 0 : (swap ? x : y) / (swap ? y : x);
  const nearer = atanUnit(z);
  nearerOut = nearer;
  return swap ? FRAC_PI_2 - nearer + FRAC_PI_2_LO : nearer;
}

/** `atan2_lanes` for finite y and x. */
function atan2(y: number, x: number): number {
  let a = firstQuadrantAtan2(Math.abs(y), Math.abs(x));
  if (signBit(x)) a = PI - a + PI_LO;
  return signBit(y) ? -a : a;
}

// ---------------------------------------------------------------------------
// src/rotation.rs

/** `Rotation::from_quaternion` then canonical: false for the core's unusual quaternions. */
export function fromQuaternion(x: number, y: number, z: number, w: number): boolean {
  const n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > SAFE_MIN && n2 < SAFE_MAX)) return false;
  const s = 1 / Math.sqrt(n2);
  return canonical(x * s, y * s, z * s, w * s);
}

/** `a · b` (glam's product, renormalised, canonical). */
export function compose(
  ax: number, ay: number, az: number, aw: number,
  bx: number, by: number, bz: number, bw: number,
): boolean {
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  const w = aw * bw - ax * bx - ay * by - az * bz;
  const n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > SAFE_MIN && n2 < SAFE_MAX)) return false;
  const s = 1 / Math.sqrt(n2);
  return canonical(x * s, y * s, z * s, w * s);
}

/** `a⁻¹ · b`: the conjugate of a times b. */
export function difference(
  ax: number, ay: number, az: number, aw: number,
  bx: number, by: number, bz: number, bw: number,
): boolean {
  return compose(-ax, -ay, -az, aw, bx, by, bz, bw);
}

/** The inverse: the conjugate, canonical. */
export function inverse(x: number, y: number, z: number, w: number): boolean {
  return canonical(-x, -y, -z, w);
}

/** `R v` (`rotate_by_quaternion`) into out[0…3]; false for non-finite, huge or tiny vectors. */
export function apply(x: number, y: number, z: number, w: number, vx: number, vy: number, vz: number): boolean {
  const largest = Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz));
  // NaN fails both comparisons, as in the core.
  if (!(largest < 1e150 && (largest > 1e-150 || largest === 0))) return false;
  const s = 2 / (x * x + y * y + z * z + w * w);
  const uv0 = y * vz - z * vy, uv1 = z * vx - x * vz, uv2 = x * vy - y * vx;
  const uuv0 = y * uv2 - z * uv1, uuv1 = z * uv0 - x * uv2, uuv2 = x * uv1 - y * uv0;
  out[0] = vx + (uv0 * w + uuv0) * s + 0;
  out[1] = vy + (uv1 * w + uuv1) * s + 0;
  out[2] = vz + (uv2 * w + uuv2) * s + 0;
  return true;
}

/** The geodesic angle (`rotation_angle_between`, at most π); NaN where the core must decide. */
export function angleTo(
  ax: number, ay: number, az: number, aw: number,
  bx: number, by: number, bz: number, bw: number,
  degrees: number,
): number {
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const v0 = aw * bx - bw * ax - (ay * bz - az * by);
  const v1 = aw * by - bw * ay - (az * bx - ax * bz);
  const v2 = aw * bz - bw * az - (ax * by - ay * bx);
  const s = v0 * v0 + v1 * v1 + v2 * v2;
  let n: number;
  if (s > SAFE_MIN && s < SAFE_MAX) n = Math.sqrt(s);
  else if (v0 === 0 && v1 === 0 && v2 === 0) n = 0;
  else return NaN;
  const aw2 = Math.abs(w);
  if (!(aw2 < Infinity && n < Infinity)) return NaN;
  let angle = 2 * atan2(n, aw2);
  if (angle > PI) angle = PI;
  return degrees === 1 ? angle * DEGREES_PER_RADIAN : angle;
}

// ---------------------------------------------------------------------------
// src/matrix.rs

/** The rotation matrix (`matrix_lanes`) into out[0…9], rows, or columns for layout 1. */
export function toMatrix(x: number, y: number, z: number, w: number, layout: number): void {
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
    out[1] = m10, out[2] = m20, out[3] = m01, out[5] = m21, out[6] = m02, out[7] = m12;
  } else {
    out[1] = m01, out[2] = m02, out[3] = m10, out[5] = m12, out[6] = m20, out[7] = m21;
  }
}

/**
 * `Rotation::from_matrix_with` for a matrix (rows, out of `m`) that is a
 * rotation to rounding: finite, orthogonality error ≤ 32ε and ≤ `tolerance`,
 * det > 0 (normalised Shepperd). False for every other matrix.
 */
export function fromMatrix(m: ArrayLike<number>, tolerance: number): boolean {
  if (!(tolerance < Infinity && tolerance > -Infinity)) return false;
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
  if (!(sum - sum === 0 && error <= ROUNDING && error <= tolerance)) return false;
  const det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  if (!(det > 0)) return false;
  const trace = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  if (m00 <= trace && m11 <= trace && m22 <= trace) {
    w = 1 + trace, x = m21 - m12, y = m02 - m20, z = m10 - m01;
  } else if (m11 <= m00 && m22 <= m00) {
    w = m21 - m12, x = 1 + m00 - m11 - m22, y = m01 + m10, z = m02 + m20;
  } else if (m22 <= m11) {
    w = m02 - m20, x = m01 + m10, y = 1 - m00 + m11 - m22, z = m12 + m21;
  } else {
    w = m10 - m01, x = m02 + m20, y = m12 + m21, z = 1 - m00 - m11 + m22;
  }
  return fromQuaternion(x, y, z, w);
}

// ---------------------------------------------------------------------------
// src/euler.rs

/** Per sequence code (EulerSequence::ALL): the three axes (0 x, 1 y, 2 z) and 1 for intrinsic. */
const SEQUENCES = [
  [0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0],
  [0, 1, 0], [0, 2, 0], [1, 0, 1], [1, 2, 1], [2, 0, 2], [2, 1, 2],
];
const AXIS_A = new Int32Array(24), AXIS_B = new Int32Array(24), AXIS_C = new Int32Array(24);
for (let code = 0; code < 24; code++) {
  const axes = SEQUENCES[code % 12]!;
  AXIS_A[code] = axes[0]!;
  AXIS_B[code] = axes[1]!;
  AXIS_C[code] = axes[2]!;
}

/** The quaternion being built, w, x, y, z. */
const q: number[] = [1, 0, 0, 0];

/** `q · (cos + sin·e_axis)` in place (`times_elementary`). */
function timesElementary(axis: number, s: number, c: number): void {
  const i = 1 + axis, j = 1 + ((axis + 1) % 3), k = 1 + ((axis + 2) % 3);
  const w = q[0]!, vi = q[i]!, vj = q[j]!, vk = q[k]!;
  q[0] = w * c - vi * s;
  q[i] = w * s + vi * c;
  q[j] = vj * c + vk * s;
  q[k] = vk * c - vj * s;
}

/** `AngleUnit::to_radians` for a degrees flag. */
function radians(angle: number, degrees: number): number {
  return degrees === 1 && angle - angle === 0 ? (angle % 360) * RADIANS_PER_DEGREE : angle;
}

/** `Rotation::from_euler` (angles in the sequence's order), canonical; false for non-finite or huge angles. */
export function fromEuler(code: number, a: number, b: number, c: number, degrees: number): boolean {
  const ha = 0.5 * radians(a, degrees), hb = 0.5 * radians(b, degrees), hc = 0.5 * radians(c, degrees);
  // Non-finite angles (NaN included) and huge ones fail here, as they take other paths in the core.
  if (!(Math.abs(ha) < REDUCTION_LIMIT && Math.abs(hb) < REDUCTION_LIMIT && Math.abs(hc) < REDUCTION_LIMIT)) return false;
  const first = AXIS_A[code]!, second = AXIS_B[code]!, third = AXIS_C[code]!;
  sinCos(ha);
  const sa = sinOut, ca = cosOut;
  sinCos(hb);
  const sb = sinOut, cb = cosOut;
  sinCos(hc);
  const sc = sinOut, cc = cosOut;
  // elementary(first axis), then the other two; extrinsic: the third first.
  q[1] = 0, q[2] = 0, q[3] = 0;
  if (code < 12) {
    q[0] = ca, q[1 + first] = sa;
    timesElementary(second, sb, cb);
    timesElementary(third, sc, cc);
  } else {
    q[0] = cc, q[1 + third] = sc;
    timesElementary(second, sb, cb);
    timesElementary(first, sa, ca);
  }
  const w = q[0]!, x = q[1]!, y = q[2]!, z = q[3]!;
  const s = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
  return canonical(x * s, y * s, z * s, w * s);
}

function wrap(angle: number): number {
  return angle > PI ? angle - TAU : angle < -PI ? angle + TAU : angle;
}

/**
 * `intrinsic_angles`: the angles of `q = q_i(α) q_j(β) q_k(γ)`, α to out[o],
 * β to out[1], γ to out[o2]; the lock distance returned. `zeroFirst`: at lock
 * the first angle is 0 (else the third).
 */
function intrinsicAngles(
  x: number, y: number, z: number, w: number,
  i: number, j: number, k: number, zeroFirst: boolean, o: number, o2: number,
): number {
  const proper = i === k;
  const other = 3 - i - j;
  const sign = j === (i + 1) % 3 ? 1 : -1;
  const vi = i === 0 ? x : i === 1 ? y : z;
  const vj = j === 0 ? x : j === 1 ? y : z;
  const vk = k === 0 ? x : k === 1 ? y : z;
  let a: number, b: number, c: number, d: number;
  if (proper) {
    const vo = other === 0 ? x : other === 1 ? y : z;
    a = w, b = vi, c = vj, d = sign * vo;
  } else {
    a = w - vj, b = vi - sign * vk, c = w + vj, d = vi + sign * vk;
  }
  const outer = Math.sqrt(a * a + b * b);
  const inner = Math.sqrt(c * c + d * d);
  const halfMiddle = firstQuadrantAtan2(inner, outer);
  const middle0 = 2 * halfMiddle, distance = 2 * nearerOut;
  const p = atan2(b, a);
  const m = atan2(d, c);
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
  out[1] = (proper ? middle0 : middle0 - FRAC_PI_2) + 0;
  out[o2] = wrap(third) + 0;
  return distance;
}

/**
 * Euler angles of a held (unit, canonical) quaternion into out[0…5]: the three
 * angles in the sequence's order, the lock flag (1 or 0), the lock distance;
 * in degrees for `degrees` 1 (`rotation_to_euler`).
 */
export function toEuler(x: number, y: number, z: number, w: number, code: number, degrees: number): void {
  const a = AXIS_A[code]!, b = AXIS_B[code]!, c = AXIS_C[code]!;
  // Extrinsic "abc" with angles (α, β, γ) is intrinsic "CBA" with (γ, β, α).
  const distance = code < 12 ? intrinsicAngles(x, y, z, w, a, b, c, false, 0, 2) : intrinsicAngles(x, y, z, w, c, b, a, true, 2, 0);
  out[3] = distance <= LOCK ? 1 : 0;
  if (degrees === 1) {
    out[0] = out[0]! * DEGREES_PER_RADIAN;
    out[1] = out[1]! * DEGREES_PER_RADIAN;
    out[2] = out[2]! * DEGREES_PER_RADIAN;
    out[4] = distance * DEGREES_PER_RADIAN;
  } else {
    out[4] = distance;
  }
}

// ---------------------------------------------------------------------------
// src/interpolate.rs

/** Shortest-path slerp for t in [0, 1] (`shortest_slerp_lanes`), canonical; false elsewhere. */
export function slerp(
  ax: number, ay: number, az: number, aw: number,
  bx: number, by: number, bz: number, bw: number,
  t: number,
): boolean {
  if (!(t >= 0 && t <= 1)) return false;
  const dot = ax * bx + ay * by + az * bz + aw * bw;
  const f = dot < 0 ? -1 : 1;
  bx *= f, by *= f, bz *= f, bw *= f;
  const dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const difference = dx * dx + dy * dy + dz * dz + dw * dw;
  const sum = sx * sx + sy * sy + sz * sz + sw * sw;
  if (!(difference > SAFE_MIN && difference < SAFE_MAX && sum > SAFE_MIN && sum < SAFE_MAX)) return false;
  const d = Math.sqrt(difference), e = Math.sqrt(sum);
  const omega = 2 * firstQuadrantAtan2(d, e);
  const total = difference + sum;
  const sinOmega = (2 * d * e) / total;
  const cosOmega = (sum - difference) / total;
  sinCos(t * omega);
  const wb = sinOut / sinOmega;
  const wa = cosOut - cosOmega * wb;
  const w = aw * wa + bw * wb, x = ax * wa + bx * wb, y = ay * wa + by * wb, z = az * wa + bz * wb;
  return fromQuaternion(x, y, z, w);
}
