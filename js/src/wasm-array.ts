// `WasmArray`: numbers kept in wasm memory, and the `…Into` batch functions
// that read and write them in place with no copies.
import { glue, failure, heap32, heap64 } from "./wasm.js";
import { clip, describeInstance, makeError, wrongType } from "./errors.js";
import { detached, readNumber, readTyped } from "./read.js";
import { convertOptions } from "./batch.js";
import { formatCode } from "./names.js";
import type { ArrayOf, ConvertOptions, ElementType, FloatArray, Format } from "./types.js";

export type { ArrayOf };

/** Blocks of collected WasmArrays that were never freed go back to the core. */
const blocks = new FinalizationRegistry<[number, number]>(([address, bytes]) => glue.release(address, bytes));

let blockOf: (array: WasmArray<ElementType>, fn: string, argument: string) => [address: number, length: number, single: boolean];
let live: <A extends WasmArray<ElementType>>(self: A, fn: string) => A;

/**
 * A Float64Array or Float32Array whose numbers live in wasm memory, so that
 * `convertInto`, `composeQuaternionsInto`, `rotateVectorsInto` and
 * `slerpQuaternionsInto` read and write it with no copying: fill `array`, call, read
 * `array`. Its memory goes back when the object is collected, or at once with `free()`.
 *
 * `array` is a view into wasm memory: get it again after creating another `WasmArray`
 * or calling anything else of this library (wasm memory may grow, which empties old
 * views), and never use it after `free()`.
 *
 * @example
 * const n = 1000;
 * const q = new WasmArray(4 * n), m = new WasmArray(9 * n);
 * q.array.set(randomQuaternions(n, 1));
 * convertInto(q, "quaternion", m, "matrix");
 * m.array; // 9 numbers per rotation
 */
export class WasmArray<T extends ElementType = "float64"> {
  #address = 0;
  #length: number;
  #type: T;
  #live = true;

  static {
    blockOf = (array, fn, argument) => {
      if (typeof array !== "object" || array === null || !(#live in array)) {
        throw makeError(false, `${fn}: ${argument} must be a WasmArray, got ${describeInstance(array)}`, "wrong-type");
      }
      if (!array.#live) {
        throw makeError(false, `${fn}: ${argument} was freed; use a WasmArray only before calling free()`, "freed");
      }
      return [array.#address, array.#length, array.#type === "float32"];
    };
    live = (self, fn) => {
      if (typeof self !== "object" || self === null || !(#live in self)) {
        throw makeError(false, `${fn}: called on ${describeInstance(self)}, not on a WasmArray`, "wrong-type");
      }
      if (!self.#live) throw makeError(false, `${fn}: this WasmArray was freed; use it only before calling free()`, "freed");
      return self;
    };
  }

  /**
   * `length` zeros of element type `"float64"` (the default) or `"float32"`. The type
   * may be left out only for `"float64"`, so that a `WasmArray<"float32">` is never
   * made of float64 numbers.
   *
   * @example
   * new WasmArray(4000, "float32"); // WasmArray<"float32">
   * new WasmArray(4000); // WasmArray<"float64">
   */
  constructor(length: number, ...type: [T] extends ["float64"] ? [type?: T] : [type: T]);
  constructor(length: number, type?: T) {
    const F = "WasmArray";
    const n = readNumber(F, "length", length);
    let single = false;
    if (type !== undefined) {
      if (typeof type !== "string") throw wrongType(F, "type", "a string", type);
      if (type !== "float64" && type !== "float32") {
        throw makeError(false, `${F}: type "${clip(String(type))}" is not known; use "float64" (the default) or "float32"`, "unknown-option-value");
      }
      single = type === "float32";
    }
    const address = glue.wasm_array_allocate(n, single ? 1 : 0);
    if (address === 0) throw failure(F);
    this.#address = address;
    this.#length = n;
    this.#type = (single ? "float32" : "float64") as T;
    blocks.register(this, [address, n * (single ? 4 : 8)], this);
  }

  /**
   * A `WasmArray` holding a copy of a Float64Array or Float32Array (same element type).
   *
   * @example
   * const q = WasmArray.from(new Float64Array([0, 0, 0, 1]));
   */
  static from<A extends FloatArray>(values: A): WasmArray<A extends Float32Array ? "float32" : "float64"> {
    const F = "WasmArray.from";
    // A view of wasm memory is copied first: the allocation may grow the memory.
    const source = detached(readTyped(F, "values", values));
    let array: WasmArray<"float64"> | WasmArray<"float32">;
    try {
      array = source instanceof Float32Array ? new WasmArray(source.length, "float32") : new WasmArray<"float64">(source.length);
    } catch (error) {
      throw makeError(error instanceof RangeError, String((error as Error).message).replace(/^WasmArray:/, `${F}:`), (error as { code: string }).code);
    }
    // A detached buffer reads as empty (length 0); `set` would throw on it.
    if (source.length > 0) array.array.set(source);
    return array as WasmArray<A extends Float32Array ? "float32" : "float64">;
  }

  /**
   * How many numbers it holds.
   *
   * @example
   * new WasmArray(12).length; // 12
   */
  get length(): number {
    return live(this, "WasmArray.length").#length;
  }

  /**
   * `"float64"` or `"float32"`.
   *
   * @example
   * new WasmArray(4, "float32").type; // "float32"
   */
  get type(): T {
    return live(this, "WasmArray.type").#type;
  }

  /**
   * A Float64Array (or Float32Array) view of the numbers in wasm memory: no copy. Get
   * it again after any other call into the library; never use it after `free()`.
   *
   * @example
   * const buffer = new WasmArray(4);
   * buffer.array.set([0, 0, 0, 1]); // write in place
   */
  get array(): ArrayOf<T> {
    const self = live(this, "WasmArray.array");
    if (self.#type === "float32") {
      const start = self.#address / 4;
      return heap32().subarray(start, start + self.#length) as ArrayOf<T>;
    }
    const start = self.#address / 8;
    return heap64().subarray(start, start + self.#length) as ArrayOf<T>;
  }

  /**
   * Gives its wasm memory back now (otherwise that happens when it is collected).
   * Calling it again does nothing; any other use afterwards throws a `TypeError`.
   *
   * @example
   * const scratch = new WasmArray(4 * 1000);
   * scratch.free();
   */
  free(): void {
    if (typeof this !== "object" || this === null || !(#live in this)) {
      throw makeError(false, "WasmArray.free: called on something that is not a WasmArray", "wrong-type");
    }
    if (!this.#live) return;
    this.#live = false;
    blocks.unregister(this);
    glue.release(this.#address, this.#length * (this.#type === "float32" ? 4 : 8));
  }

  /**
   * The same as `free()`, for `using buffer = new WasmArray(n)`.
   *
   * @example
   * { using buffer = new WasmArray(16); } // freed here
   */
  [Symbol.dispose](): void {
    // Not `this.free()`: called on another class's instance, that would run its free().
    WasmArray.prototype.free.call(this);
  }
}

/** The blocks of the inputs and the output of an `…Into` call, checked. */
export function checkedBlocks(fn: string, inputs: [string, unknown][], output: unknown): [number, number, boolean][] {
  const all = inputs.map(([name, value]) => blockOf(value as WasmArray<ElementType>, fn, name));
  const out = blockOf(output as WasmArray<ElementType>, fn, "output");
  for (const [name, value] of inputs) {
    if (value === output) {
      throw makeError(false, `${fn}: output must be a different WasmArray from the inputs, got the same WasmArray as ${name}`, "wrong-type");
    }
  }
  if (all.some((block) => block[2] !== out[2])) {
    throw makeError(false, `${fn}: output must be a WasmArray of the same element type as the inputs, got a different element type`, "wrong-type");
  }
  return [...all, out];
}

/**
 * Like `convert`, reading `input` and writing `output` in wasm memory (no copies, no
 * allocation). `output` must hold exactly N × the `to` format's numbers and have the
 * input's element type.
 *
 * @example
 * const quaternions = WasmArray.from(new Float64Array([0, 0, 0, 1])), matrices = new WasmArray(9);
 * convertInto(quaternions, "quaternion", matrices, "matrix-column-major");
 */
export function convertInto<T extends ElementType>(input: WasmArray<T>, from: Format, output: WasmArray<NoInfer<T>>, to: Format, options?: ConvertOptions): void {
  const F = "convertInto";
  blockOf(input, F, "input");
  blockOf(output, F, "output");
  const fromCode = formatCode(F, "from", from);
  const toCode = formatCode(F, "to", to);
  const [degrees, orthonormalize, tolerance] = convertOptions(F, options);
  const [[a, na, single], [o, no]] = checkedBlocks(F, [["input", input]], output) as [[number, number, boolean], [number, number, boolean]];
  const run = single ? glue.convert_f32 : glue.convert_f64;
  if (run(a, na, o, no, fromCode, toCode, degrees, orthonormalize, tolerance) !== 0) throw failure(F);
}

/**
 * Like `composeQuaternions`, into `output` (4 numbers per product).
 *
 * @example
 * const a = WasmArray.from(new Float64Array([0, 0, 0, 1])), product = new WasmArray(4);
 * composeQuaternionsInto(a, a, product);
 */
export function composeQuaternionsInto<T extends ElementType>(a: WasmArray<T>, b: WasmArray<NoInfer<T>>, output: WasmArray<NoInfer<T>>): void {
  const F = "composeQuaternionsInto";
  const [[pa, na, single], [pb, nb], [o, no]] = checkedBlocks(F, [["a", a], ["b", b]], output) as [number, number, boolean][] as [[number, number, boolean], [number, number, boolean], [number, number, boolean]];
  const run = single ? glue.compose_quaternions_f32 : glue.compose_quaternions_f64;
  if (run(pa, na, pb, nb, o, no) !== 0) throw failure(F);
}

/**
 * Like `rotateVectors`, into `output` (3 numbers per vector).
 *
 * @example
 * const q = WasmArray.from(new Float64Array([0, 0, 0, 1])), v = WasmArray.from(new Float64Array([1, 2, 3]));
 * const rotated = new WasmArray(3);
 * rotateVectorsInto(q, v, rotated);
 */
export function rotateVectorsInto<T extends ElementType>(quaternions: WasmArray<T>, vectors: WasmArray<NoInfer<T>>, output: WasmArray<NoInfer<T>>): void {
  const F = "rotateVectorsInto";
  const [[pq, nq, single], [pv, nv], [o, no]] = checkedBlocks(F, [["quaternions", quaternions], ["vectors", vectors]], output) as [[number, number, boolean], [number, number, boolean], [number, number, boolean]];
  const run = single ? glue.rotate_vectors_f32 : glue.rotate_vectors_f64;
  if (run(pq, nq, pv, nv, o, no) !== 0) throw failure(F);
}

/**
 * Like `slerpQuaternions`, into `output` (4 numbers per element).
 *
 * @example
 * const from = WasmArray.from(new Float64Array([0, 0, 0, 1])), to = WasmArray.from(new Float64Array([0, 0, 1, 0]));
 * const halfway = new WasmArray(4);
 * slerpQuaternionsInto(from, to, 0.5, halfway);
 */
export function slerpQuaternionsInto<T extends ElementType>(a: WasmArray<T>, b: WasmArray<NoInfer<T>>, t: number, output: WasmArray<NoInfer<T>>): void {
  const F = "slerpQuaternionsInto";
  blockOf(a, F, "a");
  blockOf(b, F, "b");
  blockOf(output, F, "output");
  const time = readNumber(F, "t", t);
  const [[pa, na, single], [pb, nb], [o, no]] = checkedBlocks(F, [["a", a], ["b", b]], output) as [[number, number, boolean], [number, number, boolean], [number, number, boolean]];
  const run = single ? glue.slerp_quaternions_f32 : glue.slerp_quaternions_f64;
  if (run(pa, na, pb, nb, time, o, no) !== 0) throw failure(F);
}
