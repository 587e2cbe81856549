// `transformPoints` and `transformPointsInto`: points moved by affine 4×4
// matrices, element by element. The core checks and computes; this module
// reads the arguments and streams typed arrays through the core's chunk
// block (as batch.ts does), or hands WasmArray blocks over as they are.
import { glue, failure, heap32, heap64 } from "./wasm.js";
import { chunkFailure, outOption, readable, sameType, target } from "./batch.js";
import { readOptions, stringOption } from "./read.js";
import { layoutCode } from "./names.js";
import { checkedBlocks } from "./wasm-array.js";
import type { WasmArray } from "./wasm-array.js";
import type { ArrayOf, ElementType, FloatArray, MatrixLayout, OutOption } from "./types.js";

const OPTIONS = ["layout", "out"] as const;
const INTO_OPTIONS = ["layout"] as const;
/** Bytes at the start of the chunk block for a matrix and a point used for all (16 + 3 numbers of 8 bytes, rounded up). */
const STAGED_BYTES = 160;

/**
 * How `transformPointsInto` reads its matrices: the layout of each matrix's 16 numbers.
 *
 * @example
 * const options: TransformPointsLayout = { layout: "column-major" }; // three.js Matrix4.elements, gl-matrix mat4
 */
export type TransformPointsLayout = {
  /**
   * The order of each matrix's 16 numbers: `"row-major"` (default, as the format
   * `"matrix4"`) or `"column-major"` (three.js `Matrix4.elements`, gl-matrix `mat4`).
   * @example ({ layout: "column-major" })
   */
  layout?: MatrixLayout;
};

/**
 * The options of `transformPoints`: the matrices' layout, and `out` to write into.
 *
 * @example
 * const options: TransformPointsOptions<Float32Array> = { layout: "column-major", out: new Float32Array(3) };
 */
export interface TransformPointsOptions<T extends FloatArray> extends TransformPointsLayout, OutOption<T> {}

/** The layout code of the `layout` option (0 row-major, the default; 1 column-major). */
function layoutOf(fn: string, o: object | undefined): number {
  const name = stringOption(fn, o, "layout");
  return name === undefined ? 0 : layoutCode(fn, "options.layout", name);
}

/** The chunk block's byte address and length (fixed for the module's life), once asked. */
let blockAddress = 0, blockBytes = 0;

/**
 * Streams `points` through the chunk block with `matrices` into `out` (3
 * numbers per result): a side of one element is staged once, at the start
 * of the block, and used for all.
 */
function stream(fn: string, matrices: FloatArray, points: FloatArray, out: FloatArray, layout: number): void {
  if (blockAddress === 0) {
    blockAddress = glue.chunk_block();
    blockBytes = glue.chunk_block_bytes();
  }
  const nm = matrices.length / 16, np = points.length / 3, n = out.length / 3;
  const single = matrices instanceof Float32Array;
  const size = single ? 4 : 8;
  const heap = single ? heap32() : heap64();
  const wideM = nm !== 1, wideP = np !== 1;
  const perElement = (wideM ? 16 : 0) + (wideP ? 3 : 0) + 3;
  const chunk = Math.max(8, Math.floor((blockBytes - STAGED_BYTES) / (size * perElement) / 8) * 8);
  const base = blockAddress / size, start = base + STAGED_BYTES / size;
  const mAt = wideM ? start : base;
  const pAt = wideP ? start + (wideM ? chunk * 16 : 0) : base + 16;
  const outAt = start + (wideM ? chunk * 16 : 0) + (wideP ? chunk * 3 : 0);
  const sourceM = wideM ? readable(matrices, 16, out, 3) : matrices;
  const sourceP = wideP ? readable(points, 3, out, 3) : points;
  if (!wideM) heap.set(matrices, mAt);
  if (!wideP) heap.set(points, pAt);
  const run = single ? glue.transform_points_f32 : glue.transform_points_f64;
  // Once at least, so that an empty batch is checked too (a bad single matrix).
  let first = 0;
  do {
    const count = Math.min(chunk, n - first);
    if (wideM && count > 0) heap.set(sourceM.subarray(first * 16, (first + count) * 16), mAt);
    if (wideP && count > 0) heap.set(sourceP.subarray(first * 3, (first + count) * 3), pAt);
    const mLength = wideM ? count * 16 : matrices.length, pLength = wideP ? count * 3 : points.length;
    if (run(mAt * size, mLength, pAt * size, pLength, outAt * size, count * 3, layout) !== 0) {
      chunkFailure(fn, out, 3, outAt, first);
    }
    if (count > 0) out.set(heap.subarray(outAt, outAt + count * 3), first * 3);
    first += count;
  } while (first < n);
}

/**
 * Moves points (x,y,z; 3 numbers each) by affine 4×4 matrices (16 numbers each),
 * element by element: `p ↦ M[0..3][0..3]·p + M[0..3][3]`, the matrix applied as given
 * (a scale or shear in it too), like three.js `Vector3.applyMatrix4` and gl-matrix
 * `vec3.transformMat4` for an affine matrix (their results to the bit, for Float64Array).
 * `matrices4` may hold one matrix for all points (or `points` one point for all matrices).
 * A Float32Array gives a Float32Array (computed in 64-bit, rounded once), a Float64Array
 * a Float64Array. Options: `layout`, `"row-major"` (default, as the format `"matrix4"`)
 * or `"column-major"` (three.js `Matrix4.elements`, gl-matrix `mat4`), and `out`: a typed
 * array of the inputs' type and 3 numbers per point to write into and return (it may be
 * `points`: in place). A last row other than exactly (0, 0, 0, 1) (a projection), a
 * non-finite number and a result beyond the element type's range are `RangeError`s with
 * the element's `index`; `out` then holds the results before it.
 *
 * @example
 * const m = new Float64Array([1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1]); // translate by (10, 20, 30)
 * transformPoints(m, new Float64Array([1, 2, 3, 4, 5, 6])); // Float64Array [11, 22, 33, 14, 25, 36]
 * const points = new Float32Array([1, 0, 0]);
 * const elements = new Float32Array([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]); // three.js: makeRotationZ(π/2).setPosition(5, 0, 0)
 * transformPoints(elements, points, { layout: "column-major", out: points }); // points, now [5, 1, 0]
 */
export function transformPoints<T extends FloatArray>(matrices4: T, points: T, options?: TransformPointsOptions<T>): ArrayOf<T> {
  const F = "transformPoints";
  const [m, p] = sameType(F, "matrices4", matrices4, "points", points);
  const o = options === undefined ? undefined : readOptions(F, options, OPTIONS, "layout, out");
  const layout = layoutOf(F, o);
  const given = outOption(F, o);
  if (glue.transform_points_shape(m.length, p.length) !== 0) throw failure(F);
  const nm = m.length / 16, np = p.length / 3;
  const out = target(F, given, m, 3 * (nm === np || nm === 1 ? np : nm));
  stream(F, m, p, out, layout);
  return out as ArrayOf<T>;
}

/**
 * Like `transformPoints`, reading `matrices4` and `points` and writing `output` (3
 * numbers per point) in wasm memory: no copies, no allocation. All three have one
 * element type; `output` is a different `WasmArray` from the inputs.
 *
 * @example
 * const m = WasmArray.from(new Float64Array([1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1]));
 * const points = WasmArray.from(new Float64Array([1, 2, 3])), moved = new WasmArray(3);
 * transformPointsInto(m, points, moved); // moved.array: [11, 22, 33]
 */
export function transformPointsInto<T extends ElementType>(
  matrices4: WasmArray<T>,
  points: WasmArray<NoInfer<T>>,
  output: WasmArray<NoInfer<T>>,
  options?: TransformPointsLayout,
): void {
  const F = "transformPointsInto";
  const [[pm, nm, single], [pp, np], [po, no]] = checkedBlocks(F, [["matrices4", matrices4], ["points", points]], output) as [
    [number, number, boolean],
    [number, number, boolean],
    [number, number, boolean],
  ];
  const layout = layoutOf(F, options === undefined ? undefined : readOptions(F, options, INTO_OPTIONS, "layout"));
  const run = single ? glue.transform_points_f32 : glue.transform_points_f64;
  if (run(pm, nm, pp, np, po, no, layout) !== 0) throw failure(F);
}
