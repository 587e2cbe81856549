// WasmArray and the …Into functions (js/src/wasm-array.ts). Ported from
// tests/js_wasm_array.rs.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  WasmArray,
  composeQuaternions,
  composeQuaternionsInto,
  convert,
  convertInto,
  rotateVectors,
  rotateVectorsInto,
  slerpQuaternions,
  slerpQuaternionsInto,
} from "../../../pkg/dist/node.js";
import { close, rangeError, typeError } from "./common.mjs";

test("views are zero-copy and the kernels fill them", () => {
  const numbers = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 0, 1]);
  const input = WasmArray.from(numbers);
  assert.equal(input.length, 8);
  assert.equal(input.type, "float64");
  const output = new WasmArray(18);
  convertInto(input, "quaternion", output, "matrix");
  close(output.array, convert(numbers, "quaternion", "matrix"), 0);
  // Writing through the view writes the wasm memory the kernels read.
  input.array[3] = -Math.SQRT1_2;
  convertInto(input, "quaternion", output, "matrix");
  assert.ok(Math.abs(output.array[1] - 1) < 1e-15, "a -90° turn about z now");
  const product = new WasmArray(8);
  composeQuaternionsInto(input, input, product);
  const halfway = new WasmArray(8);
  slerpQuaternionsInto(input, product, 0.5, halfway);
  const vectors = WasmArray.from(new Float64Array([1, 0, 0, 0, 1, 0]));
  const rotated = new WasmArray(6);
  rotateVectorsInto(input, vectors, rotated);
  assert.equal(rotated.array.length, 6);
  // The …Into results are the batch functions' results.
  const inputs = input.array.slice();
  close(product.array, composeQuaternions(inputs, inputs), 0);
  close(halfway.array, slerpQuaternions(inputs, product.array.slice(), 0.5), 0);
  close(rotated.array, rotateVectors(inputs, vectors.array.slice()), 0);
  const single = new WasmArray(4, "float32");
  assert.equal(single.type, "float32");
  assert.ok(single.array instanceof Float32Array);
  assert.equal(WasmArray.from(new Float32Array(4)).type, "float32");
  for (const a of [input, output, product, halfway, vectors, rotated, single]) a.free();
});

test("bad arrays are refused", () => {
  const a = new WasmArray(4);
  const b = new WasmArray(4, "float32");
  typeError(
    () => composeQuaternionsInto(a, a, a),
    "composeQuaternionsInto: output must be a different WasmArray from the inputs, got the same WasmArray as a",
  );
  typeError(
    () => convertInto(a, "quaternion", b, "quaternion-wxyz"),
    "convertInto: output must be a WasmArray of the same element type as the inputs, got a different element type",
  );
  typeError(() => convertInto(a, "quaternion", new WasmArray(5), "matrix"), "convertInto: output needs 9 numbers, got 5");
  rangeError(() => new WasmArray(-1), "WasmArray: length = -1 is outside [0, 268435456]; give a value in that range");
  rangeError(() => new WasmArray(1.5), "WasmArray: length is 1.5; give a whole number");
  typeError(
    () => new WasmArray(4, "int32"),
    'WasmArray: type "int32" is not known; use "float64" (the default) or "float32"',
  );
  typeError(
    () => WasmArray.from([1, 2]),
    "WasmArray.from: values must be a Float64Array or a Float32Array, got an array of 2",
  );
  rangeError(
    () => convertInto(a, "quaternion", new WasmArray(9), "matrix"),
    "convertInto: element 0: quaternion has zero length; give a non-zero quaternion (it is normalised)",
  );
});

test("free() gives the memory back; a freed WasmArray is refused, freeing twice does nothing", () => {
  const a = new WasmArray(4);
  const out = new WasmArray(9);
  a.array.set([0, 0, 0, 1]);
  a.free();
  a.free();
  const e = typeError(
    () => convertInto(a, "quaternion", out, "matrix"),
    "convertInto: input was freed; use a WasmArray only before calling free()",
  );
  assert.equal(e.code, "freed");
  typeError(() => a.array, "WasmArray.array: this WasmArray was freed; use it only before calling free()");
  typeError(
    () => convertInto({}, "quaternion", out, "matrix"),
    "convertInto: input must be a WasmArray, got an object",
  );
  const scoped = new WasmArray(4);
  scoped.array[3] = 1;
  convertInto(scoped, "quaternion", out, "matrix");
  scoped[Symbol.dispose]();
  typeError(() => scoped.length, "WasmArray.length: this WasmArray was freed; use it only before calling free()");
  close(out.array, [1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
  out.free();
});

test("WasmArray.from a detached buffer is an empty WasmArray", () => {
  const b = new ArrayBuffer(32);
  const a = new Float64Array(b);
  structuredClone(b, { transfer: [b] });
  const empty = WasmArray.from(a);
  assert.equal(empty.length, 0);
  assert.equal(empty.array.length, 0);
  empty.free();
});
