// Batch functions over typed arrays. The elementwise ones stream: a chunk of
// each input is copied into the core's chunk block (a fixed, cache-sized part
// of wasm memory, so wasm memory never grows), the kernel runs on it, and the
// chunk's results are copied into `out` (or one new typed array of the
// input's element type). The sequence helpers, whose elements depend on the
// ones before, copy the whole array into the workspace instead.
import { glue, failure, heap32, heap64, viewsWasmMemory } from "./wasm.js";
import { describe, makeError } from "./errors.js";
import { booleanOption, detached, member, numberOption, readFloatArray, readNumber, readOptions } from "./read.js";
import { formatCode, strideOf } from "./names.js";
import type { AngleOptions, ArrayOf, ConvertOutOptions, FloatArray, Format, OutOption } from "./types.js";

const CONVERT_OPTIONS = ["degrees", "orthonormalize", "tolerance"] as const;
const CONVERT_OUT_OPTIONS = ["degrees", "orthonormalize", "tolerance", "out"] as const;
const OUT_OPTIONS = ["out"] as const;
const ANGLE_OUT_OPTIONS = ["degrees", "out"] as const;
const WASM32_BYTES = 4294967295;
/** Bytes at the start of the chunk block for the inputs of one element used for all (two of 4 numbers). */
const BROADCAST_BYTES = 64;

/** The options of `convert` and `convertInto` as the core's flags. */
export function convertOptions(fn: string, options: unknown): [degrees: number, orthonormalize: number, tolerance: number | undefined] {
  if (options === undefined) return [0, 0, undefined];
  return convertFlags(fn, readOptions(fn, options, CONVERT_OPTIONS, "degrees, orthonormalize, tolerance"));
}

function convertFlags(fn: string, o: object | undefined): [degrees: number, orthonormalize: number, tolerance: number | undefined] {
  return [
    booleanOption(fn, o, "degrees") === true ? 1 : 0,
    booleanOption(fn, o, "orthonormalize") === true ? 1 : 0,
    numberOption(fn, o, "tolerance"),
  ];
}

/** The `out` option: absent, or a Float64Array or Float32Array (checked against the result by `target`). */
export function outOption(fn: string, o: object | undefined): Float64Array | Float32Array | undefined {
  if (o === undefined) return undefined;
  const value = member(fn, "options", o, "out");
  if (value === undefined) return undefined;
  if (ArrayBuffer.isView(value) && (value instanceof Float64Array || value instanceof Float32Array)) return value;
  glue.out_wrong_type(0, describe(value));
  throw failure(fn);
}

/**
 * Where a result of `length` numbers goes: `out`, once it is checked to be of
 * the element type of `like` and of that length, or a new typed array.
 */
export function target(fn: string, out: Float64Array | Float32Array | undefined, like: FloatArray, length: number): Float64Array | Float32Array {
  const single = like instanceof Float32Array;
  if (out === undefined) return single ? new Float32Array(length) : new Float64Array(length);
  if (out instanceof Float32Array !== single) {
    glue.out_wrong_type(single ? 2 : 1, describe(out));
    throw failure(fn);
  }
  // A view of a detached buffer holds nothing, whatever its length reads.
  const actual = out.byteLength === 0 ? 0 : out.length;
  if (actual !== length) {
    glue.out_wrong_length(length, actual);
    throw failure(fn);
  }
  return out;
}

/**
 * `input` (of `inStride` numbers per element), or a copy of it when writing
 * `out` (`outStride` per element) chunk by chunk would overwrite numbers of it
 * not yet read: when they share bytes other than as the same elements.
 */
export function readable<T extends FloatArray>(input: T, inStride: number, out: FloatArray, outStride: number): T {
  if (input.buffer !== out.buffer || input.length === 0 || out.length === 0) return input;
  const a = input.byteOffset, b = out.byteOffset;
  const disjoint = a + input.byteLength <= b || b + out.byteLength <= a;
  return disjoint || (a === b && inStride === outStride) ? input : (input.slice() as T);
}

/** The chunk block's byte address and length (fixed for the module's life), once asked. */
let blockAddress = 0, blockBytes = 0;

/** The byte address of the chunk block. */
function block(): number {
  if (blockAddress === 0) {
    blockAddress = glue.chunk_block();
    blockBytes = glue.chunk_block_bytes();
  }
  return blockAddress;
}

/** Elements per chunk when each takes `bytes` bytes of the chunk block: a multiple of 8, at least 8. */
function chunkElements(bytes: number): number {
  block();
  return Math.max(8, Math.floor((blockBytes - BROADCAST_BYTES) / bytes / 8) * 8);
}

/**
 * Throws the error of a chunk whose first element is element `first` of the
 * whole array, after copying the results of the elements before the bad one
 * (at `at` in wasm memory, in numbers, `stride` each) into `out`.
 */
export function chunkFailure(fn: string, out: FloatArray, stride: number, at: number, first: number): never {
  const bad = glue.error_index();
  // (The heap view is fetched again: keeping the error may have grown wasm memory.)
  const heap = out instanceof Float32Array ? heap32() : heap64();
  if (bad > 0) out.set(heap.subarray(at, at + bad * stride), first * stride);
  glue.shift_error_index(first);
  throw failure(fn);
}

/** Two typed arrays of one element type (the second named after the first), as they are. */
export function sameType(
  fn: string,
  first: string,
  a: unknown,
  second: string,
  b: unknown,
): [Float64Array | Float32Array, Float64Array | Float32Array] {
  const ta = readFloatArray(fn, first, a), tb = readFloatArray(fn, second, b);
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
 * `"modified-rodrigues"` (3: axis · tan(θ/4), the |p| ≤ 1 set on output), `"rodrigues"`
 * (3: the Gibbs vector axis · tan(θ/2); a half turn has none, a `RangeError` with code
 * `"half-turn"` and the element's `index`), `"euler-<SEQ>"` for any of the 24 sequences,
 * and the transform formats (a rotation and a translation): `"matrix4"` (a 4×4 transform
 * T·R·S, 16 numbers row-major) and `"matrix4-column-major"` (three.js `Matrix4.elements`,
 * gl-matrix `mat4`), read as `Rotation.fromMatrix4` does (scale removed, a shear refused
 * unless `orthonormalize`) and written as [[R, t], [0, 0, 0, 1]]; `"dual-quaternion"` (8:
 * the real part x,y,z,w then the dual part, gl-matrix `quat2`; a zero real part is a
 * `RangeError`) and `"dual-quaternion-wxyz"`; `"exp-coords"` (6: the rotation vector, then
 * the translation part of the twist, as scipy; always radians); `"translation-quaternion"`
 * (7: x, y, z, qx, qy, qz, qw, a ROS pose). Between two transform formats the translation is
 * kept; a transform format to a rotation format drops it; a rotation format to a transform
 * format writes translation 0. A Float32Array gives a Float32Array, a
 * Float64Array a Float64Array. Options: `degrees` (angles in and out), `orthonormalize`
 * and `tolerance` (matrix input, as in `Rotation.fromMatrix`), and `out`: a typed array
 * of the input's element type and exactly the result's length to write into and return
 * (nothing is allocated then; it may be `input` itself when both formats have the same
 * stride). On a bad element `i` the error has `index` i, and `out` holds the results of
 * elements 0 … i−1 and is unchanged from element i on.
 *
 * @example
 * convert(new Float64Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true }); // Float64Array [0, 0, 0.7071…, 0.7071…]
 * const m = new Float32Array(9 * 2); // reused every frame: nothing allocated
 * convert(new Float32Array([0, 0, 0, 1, 0, 0, 1, 0]), "quaternion", "matrix-column-major", { out: m }); // m
 * convert(new Float64Array([1, 2, 3, 0, 0, 0, 1]), "translation-quaternion", "dual-quaternion"); // [0, 0, 0, 1, 0.5, 1, 1.5, 0]
 */
export function convert<T extends FloatArray>(input: T, from: Format, to: Format, options?: ConvertOutOptions<T>): ArrayOf<T> {
  const F = "convert";
  const fromCode = formatCode(F, "from", from);
  const toCode = formatCode(F, "to", to);
  const o = options === undefined ? undefined : readOptions(F, options, CONVERT_OUT_OPTIONS, "degrees, orthonormalize, tolerance, out");
  const [degrees, orthonormalize, tolerance] = convertFlags(F, o);
  const given = outOption(F, o);
  const values = readFloatArray(F, "input", input);
  if (glue.convert_shape(values.length, fromCode) !== 0) throw failure(F);
  const si = strideOf(fromCode), so = strideOf(toCode);
  const n = values.length / si;
  const out = target(F, given, values, n * so);
  const source = readable(values, si, out, so);
  const single = values instanceof Float32Array;
  const size = single ? 4 : 8;
  const heap = single ? heap32() : heap64();
  const chunk = chunkElements(size * (si + so));
  const inAt = (block() + BROADCAST_BYTES) / size, outAt = inAt + chunk * si;
  const run = single ? glue.convert_f32 : glue.convert_f64;
  // Once at least, so that an empty batch is checked as before (options, formats).
  let first = 0;
  do {
    const count = Math.min(chunk, n - first);
    if (count > 0) heap.set(source.subarray(first * si, (first + count) * si), inAt);
    if (run(inAt * size, count * si, outAt * size, count * so, fromCode, toCode, degrees, orthonormalize, tolerance) !== 0) {
      chunkFailure(F, out, so, outAt, first);
    }
    if (count > 0) out.set(heap.subarray(outAt, outAt + count * so), first * so);
    first += count;
  } while (first < n);
  return out as ArrayOf<T>;
}

const COMPOSE = 0, ROTATE = 1, SLERP = 2;

/**
 * Streams a two-input kernel: `a` (`sa` numbers per element, `na` elements)
 * and `b` (`sb`, `nb`) into `out` (`so` per element, `n` elements). A side of
 * one element is staged once and used for all.
 */
function pairs(
  fn: string,
  kind: number,
  a: FloatArray,
  sa: number,
  b: FloatArray,
  sb: number,
  out: FloatArray,
  so: number,
  t: number,
): void {
  const na = a.length / sa, nb = b.length / sb, n = out.length / so;
  const single = a instanceof Float32Array;
  const size = single ? 4 : 8;
  const heap = single ? heap32() : heap64();
  const base = block();
  const wideA = na !== 1, wideB = nb !== 1;
  const chunk = chunkElements(size * ((wideA ? sa : 0) + (wideB ? sb : 0) + so));
  const start = (base + BROADCAST_BYTES) / size;
  const aAt = wideA ? start : base / size;
  const bAt = wideB ? start + (wideA ? chunk * sa : 0) : base / size + 32 / size;
  const outAt = start + (wideA ? chunk * sa : 0) + (wideB ? chunk * sb : 0);
  const sourceA = wideA ? readable(a, sa, out, so) : a, sourceB = wideB ? readable(b, sb, out, so) : b;
  if (!wideA) heap.set(a, aAt);
  if (!wideB) heap.set(b, bAt);
  const slerp = single ? glue.slerp_quaternions_f32 : glue.slerp_quaternions_f64;
  const run =
    kind === ROTATE
      ? single ? glue.rotate_vectors_f32 : glue.rotate_vectors_f64
      : single ? glue.compose_quaternions_f32 : glue.compose_quaternions_f64;
  let first = 0;
  do {
    const count = Math.min(chunk, n - first);
    if (wideA && count > 0) heap.set(sourceA.subarray(first * sa, (first + count) * sa), aAt);
    if (wideB && count > 0) heap.set(sourceB.subarray(first * sb, (first + count) * sb), bAt);
    const aLength = wideA ? count * sa : a.length, bLength = wideB ? count * sb : b.length;
    const status =
      kind === SLERP
        ? slerp(aAt * size, aLength, bAt * size, bLength, t, outAt * size, count * so)
        : run(aAt * size, aLength, bAt * size, bLength, outAt * size, count * so);
    if (status !== 0) chunkFailure(fn, out, so, outAt, first);
    if (count > 0) out.set(heap.subarray(outAt, outAt + count * so), first * so);
    first += count;
  } while (first < n);
}

/**
 * Element-wise products `a[i] · b[i]` of x,y,z,w quaternions (4 numbers each); either
 * side may hold one quaternion used for all. Canonical output, the inputs' element type.
 * `{ out }`: write into a typed array of that type and 4 numbers per product, and return
 * it (it may be `a` or `b`); on a bad element it holds the products before it.
 *
 * @example
 * const q = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
 * composeQuaternions(q, q); // Float64Array [0, 0, 1, 0]: 90° + 90° about z
 * composeQuaternions(q, q, { out: q }); // q, now [0, 0, 1, 0]
 */
export function composeQuaternions<T extends FloatArray>(a: T, b: T, options?: OutOption<T>): ArrayOf<T> {
  const F = "composeQuaternions";
  const [qa, qb] = sameType(F, "a", a, "b", b);
  const given = options === undefined ? undefined : outOption(F, readOptions(F, options, OUT_OPTIONS, "out"));
  if (glue.quaternion_pairs_shape(qa.length, qb.length, 0, 0) !== 0) throw failure(F);
  const out = target(F, given, qa, 4 * pairedCount(qa.length / 4, qb.length / 4));
  pairs(F, COMPOSE, qa, 4, qb, 4, out, 4, 0);
  return out as ArrayOf<T>;
}

/**
 * Rotates vectors (x,y,z; 3 per vector) by x,y,z,w quaternions, element by element;
 * either side may hold one element used for all. `{ out }`: write into a typed array of
 * the inputs' type and 3 numbers per vector, and return it (it may be `vectors`).
 *
 * @example
 * rotateVectors(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]), new Float64Array([1, 0, 0])); // [0, 1, 0]
 * const v = new Float64Array([1, 0, 0, 0, 1, 0]);
 * rotateVectors(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]), v, { out: v }); // v, now [0, 1, 0, -1, 0, 0]
 */
export function rotateVectors<T extends FloatArray>(quaternions: T, vectors: T, options?: OutOption<T>): ArrayOf<T> {
  const F = "rotateVectors";
  const [q, v] = sameType(F, "quaternions", quaternions, "vectors", vectors);
  const given = options === undefined ? undefined : outOption(F, readOptions(F, options, OUT_OPTIONS, "out"));
  if (glue.rotation_shape(q.length, v.length) !== 0) throw failure(F);
  const out = target(F, given, q, 3 * pairedCount(q.length / 4, v.length / 3));
  pairs(F, ROTATE, q, 4, v, 3, out, 3, 0);
  return out as ArrayOf<T>;
}

/**
 * Slerps `a[i]` towards `b[i]` (x,y,z,w quaternions) by `t` along the shortest path;
 * either side may hold one quaternion used for all. `{ out }`: write into a typed array
 * of the inputs' type and 4 numbers per quaternion, and return it (it may be `a` or `b`).
 *
 * @example
 * slerpQuaternions(new Float64Array([0, 0, 0, 1]), new Float64Array([0, 0, 1, 0]), 0.5); // 90° about z
 * const halfway = new Float64Array(4);
 * slerpQuaternions(new Float64Array([0, 0, 0, 1]), new Float64Array([0, 0, 1, 0]), 0.5, { out: halfway }); // halfway
 */
export function slerpQuaternions<T extends FloatArray>(a: T, b: T, t: number, options?: OutOption<T>): ArrayOf<T> {
  const F = "slerpQuaternions";
  const time = readNumber(F, "t", t);
  const [qa, qb] = sameType(F, "a", a, "b", b);
  const given = options === undefined ? undefined : outOption(F, readOptions(F, options, OUT_OPTIONS, "out"));
  if (glue.quaternion_pairs_shape(qa.length, qb.length, 1, time) !== 0) throw failure(F);
  const out = target(F, given, qa, 4 * pairedCount(qa.length / 4, qb.length / 4));
  pairs(F, SLERP, qa, 4, qb, 4, out, 4, time);
  return out as ArrayOf<T>;
}

const CONTINUOUS = 0, UNWRAP = 1;

/**
 * Runs a sequence helper (in place in the core) on all of `values`, with the
 * result in `out` (of the same length). A view of wasm memory as `out` is
 * worked on where it is (the workspace could grow wasm memory and detach it);
 * anything else goes through the workspace.
 */
function sequence(fn: string, kind: number, values: FloatArray, out: FloatArray, degrees: number): void {
  const single = values instanceof Float32Array;
  const size = single ? 4 : 8;
  if (values.length > 0 && viewsWasmMemory(out)) {
    if (out !== values) out.set(values);
    if (runSequence(kind, single, out.byteOffset, values.length, degrees) !== 0) throw failure(fn);
    return;
  }
  // A view of wasm memory is copied first: the workspace may grow the memory.
  const source = detached(values);
  const bytes = Math.ceil((source.length * size) / 8) * 8;
  if (bytes > WASM32_BYTES) {
    glue.out_of_memory_error(bytes);
    throw failure(fn);
  }
  const base = glue.workspace(bytes);
  if (base === 0) throw failure(fn);
  const heap = single ? heap32() : heap64();
  const at = base / size;
  if (source.length > 0) heap.set(source, at);
  if (runSequence(kind, single, base, source.length, degrees) !== 0) throw failure(fn);
  // (The view is fetched again: the core's f32 buffer may have grown wasm memory.)
  if (source.length > 0) out.set((single ? heap32() : heap64()).subarray(at, at + source.length));
}

/** The status of a sequence helper's export on `length` numbers at byte `address`. */
function runSequence(kind: number, single: boolean, address: number, length: number, degrees: number): number {
  if (kind === CONTINUOUS) {
    return (single ? glue.continuous_quaternions_f32 : glue.continuous_quaternions_f64)(address, length);
  }
  return (single ? glue.unwrap_euler_angles_f32 : glue.unwrap_euler_angles_f64)(address, length, degrees);
}

/**
 * A copy of a sequence of x,y,z,w quaternions made sign-continuous: each is negated
 * when it points away from the previous one (dot < 0), so no neighbours jump between
 * `q` and `−q`. Same rotations, same element type. `{ out }`: write into a typed array
 * of that type and length instead, and return it (it may be `quaternions`: in place).
 * On an error `out` is unchanged, except a view of wasm memory (a `WasmArray`'s
 * `array`), which may then hold part of the result.
 *
 * @example
 * continuousQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99])); // [0, 0, 0, 1, 0, 0, 0.1, 0.99]
 * const track = new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99]);
 * continuousQuaternions(track, { out: track }); // track, now [0, 0, 0, 1, 0, 0, 0.1, 0.99]
 */
export function continuousQuaternions<T extends FloatArray>(quaternions: T, options?: OutOption<T>): ArrayOf<T> {
  const F = "continuousQuaternions";
  const values = readFloatArray(F, "quaternions", quaternions);
  const given = options === undefined ? undefined : outOption(F, readOptions(F, options, OUT_OPTIONS, "out"));
  const out = target(F, given, values, values.length);
  sequence(F, CONTINUOUS, values, out, 0);
  return out as ArrayOf<T>;
}

/**
 * A copy of a sequence of Euler angles (3 per frame) unwrapped like `numpy.unwrap`:
 * whole turns are added or removed so that no angle jumps by more than half a turn
 * between frames. Same rotations, same element type. `{ out }`: write into a typed
 * array of that type and length instead, and return it (it may be `angles`: in place).
 * On an error `out` is unchanged, except a view of wasm memory (a `WasmArray`'s
 * `array`), which may then hold part of the result.
 *
 * @example
 * unwrapEulerAngles(new Float64Array([179, 0, 0, -179, 0, 0]), { degrees: true }); // [179, 0, 0, 181, 0, 0]
 * const angles = new Float64Array([179, 0, 0, -179, 0, 0]);
 * unwrapEulerAngles(angles, { degrees: true, out: angles }); // angles, now [179, 0, 0, 181, 0, 0]
 */
export function unwrapEulerAngles<T extends FloatArray>(angles: T, options?: AngleOptions & OutOption<T>): ArrayOf<T> {
  const F = "unwrapEulerAngles";
  const o = options === undefined ? undefined : readOptions(F, options, ANGLE_OUT_OPTIONS, "degrees, out");
  const degrees = booleanOption(F, o, "degrees") === true ? 1 : 0;
  const given = outOption(F, o);
  const values = readFloatArray(F, "angles", angles);
  const out = target(F, given, values, values.length);
  sequence(F, UNWRAP, values, out, degrees);
  return out as ArrayOf<T>;
}
