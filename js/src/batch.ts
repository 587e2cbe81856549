// Batch functions over typed arrays: the numbers are copied into the core's
// workspace in wasm memory, converted there and copied out into a new typed
// array of the input's element type.
import { glue, failure, heap32, heap64 } from "./wasm.js";
import { makeError } from "./errors.js";
import { booleanOption, degreesFlag, detached, numberOption, readNumber, readOptions, readTyped } from "./read.js";
import { formatCode, strideOf } from "./names.js";
import type { AngleOptions, ArrayOf, ConvertOptions, FloatArray, Format } from "./types.js";

const CONVERT_OPTIONS = ["degrees", "orthonormalize", "tolerance"] as const;
const WASM32_BYTES = 4294967295;

/** The options of `convert` and `convertInto` as the core's flags. */
export function convertOptions(fn: string, options: unknown): [degrees: number, orthonormalize: number, tolerance: number | undefined] {
  if (options === undefined) return [0, 0, undefined];
  const o = readOptions(fn, options, CONVERT_OPTIONS, "degrees, orthonormalize, tolerance");
  return [
    booleanOption(fn, o, "degrees") === true ? 1 : 0,
    booleanOption(fn, o, "orthonormalize") === true ? 1 : 0,
    numberOption(fn, o, "tolerance"),
  ];
}

/** Byte addresses of the staged arrays and of the output, in that order. */
const addresses = [0, 0, 0];

/**
 * Copies `inputs` (all of one element type) into the workspace with room for
 * `outputLength` numbers after them; their byte addresses go to `addresses`.
 */
function stage(fn: string, inputs: readonly (Float64Array | Float32Array)[], outputLength: number): void {
  const size = inputs[0] instanceof Float32Array ? 4 : 8;
  // Views of wasm memory are copied out first: the workspace may grow the memory.
  const sources = inputs.map(detached);
  const aligned = (length: number): number => Math.ceil((length * size) / 8) * 8;
  let total = 0;
  for (let i = 0; i < sources.length; i++) {
    addresses[i] = total;
    total += aligned(sources[i]!.length);
  }
  addresses[sources.length] = total;
  total += aligned(outputLength);
  if (total > WASM32_BYTES) {
    glue.out_of_memory_error(total);
    throw failure(fn);
  }
  const base = glue.workspace(total);
  if (base === 0) throw failure(fn);
  for (let i = 0; i <= sources.length; i++) addresses[i]! += base;
  const heap = size === 4 ? heap32() : heap64();
  // A detached buffer reads as empty (length 0); `set` would throw on it.
  sources.forEach((source, i) => {
    if (source.length > 0) heap.set(source, addresses[i]! / size);
  });
}

/** The output the kernel wrote at the staged output address, as a new typed array. */
function output<T extends Float64Array | Float32Array>(like: T, index: number, length: number): T {
  const start = addresses[index]! / (like instanceof Float32Array ? 4 : 8);
  const heap = like instanceof Float32Array ? heap32() : heap64();
  return heap.slice(start, start + length) as T;
}

/** Two typed arrays of one element type (the second named after the first). */
function sameType(
  fn: string,
  first: string,
  a: unknown,
  second: string,
  b: unknown,
): [Float64Array | Float32Array, Float64Array | Float32Array] {
  const ta = readTyped(fn, first, a), tb = readTyped(fn, second, b);
  const single = ta instanceof Float32Array;
  if (single !== tb instanceof Float32Array) {
    throw makeError(
      false,
      `${fn}: ${second} must be the same typed array type as the first argument, got a different type from ${first}`,
      "wrong-type",
    );
  }
  return [ta, tb];
}

/** The element count of a pairwise batch: equal counts, or one side of one element. */
function pairedCount(a: number, b: number): number {
  return a === b || b === 1 ? a : a === 1 ? b : a;
}

/**
 * Converts N rotations between flat formats in one call: `"quaternion"` (x,y,z,w),
 * `"quaternion-wxyz"`, `"matrix"` (row-major 9), `"matrix-column-major"` (three.js
 * `Matrix3.elements`, WebGL), `"rotation-vector"` (3), `"axis-angle"` (x,y,z,angle),
 * `"euler-<SEQ>"` for any of the 24 sequences. A Float32Array gives a Float32Array, a
 * Float64Array a Float64Array. Options: `degrees` (angles in and out), `orthonormalize`
 * and `tolerance` (matrix input, as in `Rotation.fromMatrix`).
 *
 * @example
 * convert(new Float64Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true }); // Float64Array [0, 0, 0.7071…, 0.7071…]
 */
export function convert<T extends FloatArray>(input: T, from: Format, to: Format, options?: ConvertOptions): ArrayOf<T> {
  const F = "convert";
  const fromCode = formatCode(F, "from", from);
  const toCode = formatCode(F, "to", to);
  const [degrees, orthonormalize, tolerance] = convertOptions(F, options);
  const values = readTyped(F, "input", input);
  const outLength = Math.floor(values.length / strideOf(fromCode)) * strideOf(toCode);
  stage(F, [values], outLength);
  const run = values instanceof Float32Array ? glue.convert_f32 : glue.convert_f64;
  if (run(addresses[0]!, values.length, addresses[1]!, outLength, fromCode, toCode, degrees, orthonormalize, tolerance) !== 0) {
    throw failure(F);
  }
  return output(values, 1, outLength) as ArrayOf<T>;
}

/**
 * Element-wise products `a[i] · b[i]` of x,y,z,w quaternions (4 numbers each); either
 * side may hold one quaternion used for all. Canonical output, the inputs' element type.
 *
 * @example
 * const q = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
 * composeQuaternions(q, q); // Float64Array [0, 0, 1, 0]: 90° + 90° about z
 */
export function composeQuaternions<T extends FloatArray>(a: T, b: T): ArrayOf<T> {
  const F = "composeQuaternions";
  const [qa, qb] = sameType(F, "a", a, "b", b);
  const single = qa instanceof Float32Array;
  const outLength = 4 * pairedCount(Math.floor(qa.length / 4), Math.floor(qb.length / 4));
  stage(F, [qa, qb], outLength);
  const run = single ? glue.compose_quaternions_f32 : glue.compose_quaternions_f64;
  if (run(addresses[0]!, qa.length, addresses[1]!, qb.length, addresses[2]!, outLength) !== 0) throw failure(F);
  return output(qa, 2, outLength) as ArrayOf<T>;
}

/**
 * Rotates vectors (x,y,z; 3 per vector) by x,y,z,w quaternions, element by element;
 * either side may hold one element used for all.
 *
 * @example
 * rotateVectors(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]), new Float64Array([1, 0, 0])); // [0, 1, 0]
 */
export function rotateVectors<T extends FloatArray>(quaternions: T, vectors: T): ArrayOf<T> {
  const F = "rotateVectors";
  const [q, v] = sameType(F, "quaternions", quaternions, "vectors", vectors);
  const single = q instanceof Float32Array;
  const outLength = 3 * pairedCount(Math.floor(q.length / 4), Math.floor(v.length / 3));
  stage(F, [q, v], outLength);
  const run = single ? glue.rotate_vectors_f32 : glue.rotate_vectors_f64;
  if (run(addresses[0]!, q.length, addresses[1]!, v.length, addresses[2]!, outLength) !== 0) {
    throw failure(F);
  }
  return output(q, 2, outLength) as ArrayOf<T>;
}

/**
 * Slerps `a[i]` towards `b[i]` (x,y,z,w quaternions) by `t` along the shortest path;
 * either side may hold one quaternion used for all.
 *
 * @example
 * slerpQuaternions(new Float64Array([0, 0, 0, 1]), new Float64Array([0, 0, 1, 0]), 0.5); // 90° about z
 */
export function slerpQuaternions<T extends FloatArray>(a: T, b: T, t: number): ArrayOf<T> {
  const F = "slerpQuaternions";
  const time = readNumber(F, "t", t);
  const [qa, qb] = sameType(F, "a", a, "b", b);
  const single = qa instanceof Float32Array;
  const outLength = 4 * pairedCount(Math.floor(qa.length / 4), Math.floor(qb.length / 4));
  stage(F, [qa, qb], outLength);
  const run = single ? glue.slerp_quaternions_f32 : glue.slerp_quaternions_f64;
  if (run(addresses[0]!, qa.length, addresses[1]!, qb.length, time, addresses[2]!, outLength) !== 0) throw failure(F);
  return output(qa, 2, outLength) as ArrayOf<T>;
}

/**
 * A copy of a sequence of x,y,z,w quaternions made sign-continuous: each is negated
 * when it points away from the previous one (dot < 0), so no neighbours jump between
 * `q` and `−q`. Same rotations, same element type.
 *
 * @example
 * continuousQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99])); // [0, 0, 0, 1, 0, 0, 0.1, 0.99]
 */
export function continuousQuaternions<T extends FloatArray>(quaternions: T): ArrayOf<T> {
  const F = "continuousQuaternions";
  const values = readTyped(F, "quaternions", quaternions);
  stage(F, [values], 0);
  const run = values instanceof Float32Array ? glue.continuous_quaternions_f32 : glue.continuous_quaternions_f64;
  if (run(addresses[0]!, values.length) !== 0) throw failure(F);
  return output(values, 0, values.length) as ArrayOf<T>;
}

/**
 * A copy of a sequence of Euler angles (3 per frame) unwrapped like `numpy.unwrap`:
 * whole turns are added or removed so that no angle jumps by more than half a turn
 * between frames. Same rotations, same element type.
 *
 * @example
 * unwrapEulerAngles(new Float64Array([179, 0, 0, -179, 0, 0]), { degrees: true }); // [179, 0, 0, 181, 0, 0]
 */
export function unwrapEulerAngles<T extends FloatArray>(angles: T, options?: AngleOptions): ArrayOf<T> {
  const F = "unwrapEulerAngles";
  const degrees = degreesFlag(F, options);
  const values = readTyped(F, "angles", angles);
  stage(F, [values], 0);
  const run = values instanceof Float32Array ? glue.unwrap_euler_angles_f32 : glue.unwrap_euler_angles_f64;
  if (run(addresses[0]!, values.length, degrees) !== 0) throw failure(F);
  return output(values, 0, values.length) as ArrayOf<T>;
}
