// Fitting and sampling: the rotation that best aligns two sets of vectors,
// and uniformly random quaternions.
import { glue, failure, resultNumbers, scratch } from "./wasm.js";
import { field, isArrayOfObjects, isNumberArray, isPlainObject, lengthOf, property, read, readFixed, readNumber, readNumbers } from "./read.js";
import { wrongType } from "./errors.js";
import { rotationOf, type Rotation } from "./rotation.js";
import type { Vec3Like } from "./types.js";

const VECTORS_EXPECTED = "an array of [x, y, z] or {x, y, z} vectors, or of numbers (3 per vector)";
const VECTOR_EXPECTED = "an array of 3 numbers or an object {x, y, z}";

/** Vectors as `[x, y, z]`s, `{x, y, z}`s or flat numbers (3 per vector), flat. */
function vectorsOf(fn: string, argument: string, value: unknown): Float64Array {
  if (isArrayOfObjects(fn, argument, value)) {
    const count = lengthOf(fn, argument, value);
    const flat = new Float64Array(3 * count);
    for (let i = 0; i < count; i++) {
      const item = property(fn, `${argument}[${i}]`, value, i);
      if (isPlainObject(item)) {
        read[0] = field(fn, `${argument}[${i}]`, item, "x");
        read[1] = field(fn, `${argument}[${i}]`, item, "y");
        read[2] = field(fn, `${argument}[${i}]`, item, "z");
      } else if (isNumberArray(item)) {
        readFixed(fn, argument, VECTOR_EXPECTED, item, 3);
      } else {
        throw wrongType(fn, `${argument}[${i}]`, VECTOR_EXPECTED, item);
      }
      flat.set(read.subarray(0, 3), 3 * i);
    }
    return flat;
  }
  return readNumbers(fn, argument, VECTORS_EXPECTED, value);
}

function weightsOf(fn: string, weights: unknown): Float64Array | undefined {
  return weights === undefined || weights === null ? undefined : readNumbers(fn, "weights", "an array of numbers", weights);
}

/**
 * The rotation `R` that best maps vectors `a[i]` onto `b[i]`: `min Σ wᵢ |bᵢ − R aᵢ|²`
 * (Wahba / Kabsch, Davenport's q-method; always a proper rotation), and its weighted
 * RMS residual. Vectors as `[x, y, z]` arrays, `{x, y, z}` objects or flat numbers;
 * `weights` (finite, non-negative) default to 1. A single pair gives the shortest-arc
 * rotation between its directions. One weight may be `Infinity` (scipy's
 * `align_vectors`): that pair is aligned exactly and the rotation about it is fitted
 * to the other pairs; `rms` is then over the other pairs. Two infinite weights are a
 * `RangeError`.
 *
 * @example
 * const { rotation, rms } = alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]); // 90° about z, rms 0
 * // the first pair exactly (x onto y), the second as well as the first allows
 * alignVectors([[1, 0, 0], [0, 0, 1]], [[0, 1, 0], [1, 0, 1]], [Infinity, 1]).rotation.apply([1, 0, 0]); // [0, 1, 0]
 */
export function alignVectors(
  a: readonly Vec3Like[] | ArrayLike<number>,
  b: readonly Vec3Like[] | ArrayLike<number>,
  weights?: ArrayLike<number>,
): {
  /**
   * The best rotation `R` (always proper, det = +1).
   * @example alignVectors([[1, 0, 0]], [[0, 1, 0]]).rotation.apply([1, 0, 0]); // [0, 1, 0]
   */
  rotation: Rotation;
  /**
   * The weighted RMS residual `√(Σ wᵢ |bᵢ − R aᵢ|² / Σ wᵢ)`, 0 for an exact fit (with one
   * infinite weight: over the other pairs, 0 when there are none).
   * @example alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]).rms; // 0 (to rounding)
   */
  rms: number;
} {
  const F = "alignVectors";
  const va = vectorsOf(F, "a", a);
  const vb = vectorsOf(F, "b", b);
  const w = weightsOf(F, weights);
  if (glue.rotation_align_vectors(va, vb, w ?? new Float64Array(0), w === undefined ? 0 : 1) !== 0) throw failure(F);
  const s = scratch();
  return { rotation: rotationOf(s[0]!, s[1]!, s[2]!, s[3]!), rms: s[4]! };
}

/**
 * `count` rotations uniformly distributed over SO(3), as x,y,z,w quaternions (4
 * numbers each). The same `seed` gives the same rotations as repeated `Rotation.random`
 * would from one stream; without a seed, `Math.random()` seeds it.
 *
 * @example
 * randomQuaternions(1000, 7); // Float64Array of 4000
 */
export function randomQuaternions(count: number, seed?: number): Float64Array<ArrayBuffer> {
  const F = "randomQuaternions";
  const n = readNumber(F, "count", count);
  const s = seed === undefined ? Math.floor(Math.random() * 9007199254740992) : readNumber(F, "seed", seed);
  if (glue.random_quaternions(n, s) !== 0) throw failure(F);
  return resultNumbers();
}

