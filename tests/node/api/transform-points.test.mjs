// transformPoints and transformPointsInto (js/src/transform-points.ts): points moved
// by affine 4×4 matrices, against three.js Vector3.applyMatrix4 and gl-matrix
// vec3.transformMat4 (to the bit), both layouts and element types, one matrix (or
// point) for all, { out } (in place too), streaming across chunks, and every bad
// input a typed error.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as THREE from "three";
import { vec3 } from "gl-matrix";
import { Rotation, WasmArray, transformPoints, transformPointsInto } from "../../../pkg/dist/node.js";
import { rangeError, typeError } from "./common.mjs";

/** A deterministic generator in [0, 1). */
function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `n` three.js matrices (T·R·S from compose, every third one sheared) and `n` points, column-major. */
function data(n, seed = 1) {
  const r = random(seed);
  const matrices = new Float64Array(16 * n), points = new Float64Array(3 * n);
  const m = new THREE.Matrix4(), q = new THREE.Quaternion(), shear = new THREE.Matrix4();
  for (let i = 0; i < n; i++) {
    q.set(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5).normalize();
    m.compose(new THREE.Vector3(20 * r() - 10, 20 * r() - 10, 20 * r() - 10), q, new THREE.Vector3(0.5 + r(), 0.5 + r(), 0.5 + r()));
    if (i % 3 === 0) m.multiply(shear.makeShear(r(), 0, 0, r(), 0, 0));
    matrices.set(m.elements, 16 * i);
    points.set([200 * r() - 100, 200 * r() - 100, 200 * r() - 100], 3 * i);
  }
  return { matrices, points };
}

/** Column-major 4×4s as row-major. */
function transposed(matrices) {
  const out = new matrices.constructor(matrices.length);
  for (let i = 0; i < matrices.length / 16; i++) {
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) out[16 * i + 4 * r + c] = matrices[16 * i + 4 * c + r];
  }
  return out;
}

/** More points than one chunk of the core's chunk block holds. */
const N = 1000;

test("transformPoints gives three.js Vector3.applyMatrix4's results to the bit", () => {
  const { matrices, points } = data(N);
  const got = transformPoints(matrices, points, { layout: "column-major" });
  assert.ok(got instanceof Float64Array);
  assert.equal(got.length, 3 * N);
  const m = new THREE.Matrix4(), v = new THREE.Vector3();
  for (let i = 0; i < N; i++) {
    v.fromArray(points, 3 * i).applyMatrix4(m.fromArray(matrices, 16 * i));
    assert.deepEqual([got[3 * i], got[3 * i + 1], got[3 * i + 2]], [v.x, v.y, v.z], `element ${i}`);
  }
  // Row-major (the default, as the format "matrix4"): the same numbers transposed.
  assert.deepEqual(transformPoints(transposed(matrices), points), got);
  assert.deepEqual(transformPoints(transposed(matrices), points, { layout: "row-major" }), got);
});

test("transformPoints gives gl-matrix vec3.transformMat4's results to the bit", () => {
  const { matrices, points } = data(300, 2);
  const got = transformPoints(matrices, points, { layout: "column-major" });
  const m = new Float64Array(16), out = new Float64Array(3); // (mat4.create() would be a Float32Array)
  for (let i = 0; i < 300; i++) {
    for (let k = 0; k < 16; k++) m[k] = matrices[16 * i + k];
    vec3.transformMat4(out, points.subarray(3 * i, 3 * i + 3), m);
    assert.deepEqual([got[3 * i], got[3 * i + 1], got[3 * i + 2]], Array.from(out), `element ${i}`);
  }
});

test("a rigid transform moves points as its rotation then its translation", () => {
  const r = Rotation.fromRotationVector([0.3, -1.2, 2]);
  const m = r.toMatrix4({ translation: [1.5, -2, 30] });
  const moved = transformPoints(m, new Float64Array([1, 2, 3]));
  const rotated = r.apply([1, 2, 3]);
  [1.5, -2, 30].forEach((t, k) => assert.ok(Math.abs(moved[k] - (rotated[k] + t)) < 1e-13));
});

test("Float32Array in gives Float32Array out: the 64-bit result rounded once", () => {
  const { matrices, points } = data(N, 3);
  const m32 = Float32Array.from(matrices), p32 = Float32Array.from(points);
  const got = transformPoints(m32, p32, { layout: "column-major" });
  assert.ok(got instanceof Float32Array);
  const wide = transformPoints(Float64Array.from(m32), Float64Array.from(p32), { layout: "column-major" });
  assert.deepEqual(got, Float32Array.from(wide));
  assert.deepEqual(transformPoints(transposed(m32), p32), got);
});

test("one matrix for all points, or one point for all matrices, across chunks", () => {
  const { matrices, points } = data(N, 4);
  const one = matrices.slice(0, 16);
  const all = transformPoints(one, points, { layout: "column-major" });
  const each = transformPoints(new Float64Array(16 * N).map((_, k) => one[k % 16]), points, { layout: "column-major" });
  assert.deepEqual(all, each);
  const point = points.slice(0, 3);
  const byEach = transformPoints(matrices, point, { layout: "column-major" });
  assert.deepEqual(byEach, transformPoints(matrices, new Float64Array(3 * N).map((_, k) => point[k % 3]), { layout: "column-major" }));
  for (const F of [Float64Array, Float32Array]) {
    assert.deepEqual(transformPoints(F.from(one), new F(0), { layout: "column-major" }), new F(0));
    assert.deepEqual(transformPoints(new F(0), new F(0)), new F(0));
  }
});

test("{ out } writes into the array given and returns it, in place too", () => {
  const { matrices, points } = data(N, 5);
  const expected = transformPoints(matrices, points, { layout: "column-major" });
  const out = new Float64Array(3 * N);
  assert.equal(transformPoints(matrices, points, { layout: "column-major", out }), out);
  assert.deepEqual(out, expected);
  const inPlace = points.slice();
  assert.equal(transformPoints(matrices, inPlace, { layout: "column-major", out: inPlace }), inPlace);
  assert.deepEqual(inPlace, expected);
  // out overlapping the matrices' buffer: the matrices are read as they were.
  const buffer = new Float64Array(16 * N + 3 * N);
  buffer.set(matrices);
  const view = buffer.subarray(0, 16 * N), target = buffer.subarray(8 * N, 8 * N + 3 * N);
  transformPoints(view, points, { layout: "column-major", out: target });
  assert.deepEqual(target, expected);
  const out32 = new Float32Array(3 * N);
  assert.equal(transformPoints(Float32Array.from(matrices), Float32Array.from(points), { layout: "column-major", out: out32 }), out32);
});

test("transformPointsInto works in wasm memory with the same results", () => {
  const { matrices, points } = data(N, 6);
  for (const F of [Float64Array, Float32Array]) {
    const m = F.from(matrices), p = F.from(points);
    const expected = transformPoints(m, p, { layout: "column-major" });
    const wm = WasmArray.from(m), wp = WasmArray.from(p), out = new WasmArray(3 * N, F === Float32Array ? "float32" : "float64");
    transformPointsInto(wm, wp, out, { layout: "column-major" });
    assert.deepEqual(out.array, expected);
    const rows = WasmArray.from(transposed(m));
    transformPointsInto(rows, wp, out);
    assert.deepEqual(out.array, expected);
    const one = WasmArray.from(m.slice(0, 16)), few = new WasmArray(3 * N, F === Float32Array ? "float32" : "float64");
    transformPointsInto(one, wp, few, { layout: "column-major" });
    assert.deepEqual(few.array, transformPoints(m.slice(0, 16), p, { layout: "column-major" }));
    for (const w of [wm, wp, out, rows, one, few]) w.free();
  }
});

test("a last row other than (0, 0, 0, 1) is a RangeError with the element's index, after the elements before it", () => {
  const { matrices, points } = data(N, 7);
  const bad = matrices.slice();
  bad[16 * 500 + 3] = 1e-9; // element 500's m30, column-major
  const out = new Float64Array(3 * N).fill(-7);
  const error = rangeError(
    () => transformPoints(bad, points, { layout: "column-major", out }),
    "transformPoints: element 500: the last row of the 4×4 matrix is (1e-9, 0, 0, 1), not (0, 0, 0, 1): it is not an affine " +
      "transform (a projection has no rotation with scale); give a matrix whose last row is exactly 0, 0, 0, 1",
  );
  assert.equal(error.code, "not-affine");
  assert.equal(error.index, 500);
  assert.deepEqual(out.subarray(0, 1500), transformPoints(matrices.subarray(0, 16 * 500), points.subarray(0, 1500), { layout: "column-major" }));
  assert.ok(out.subarray(1500).every((v) => v === -7), "unchanged from the bad element on");
  // three.js elements read as row-major: named as the layout mistake it is.
  const elements = new Float64Array(new THREE.Matrix4().setPosition(1, 2, 3).elements);
  const e = rangeError(() => transformPoints(elements, new Float64Array(3)),
    "transformPoints: element 0: the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column is: the numbers " +
      "look column-major (as three.js Matrix4.elements and gl-matrix mat4 are); read them as column-major (the layout \"column-major\", " +
      "the format \"matrix4-column-major\")");
  assert.equal(e.index, 0);
  const w = WasmArray.from(bad), wp = WasmArray.from(points), wo = new WasmArray(3 * N);
  const into = rangeError(() => transformPointsInto(w, wp, wo, { layout: "column-major" }), error.message.replace("transformPoints:", "transformPointsInto:"));
  assert.equal(into.index, 500);
});

test("non-finite numbers and results beyond the type are RangeErrors naming the element", () => {
  const { matrices, points } = data(20, 8);
  for (const value of [NaN, Infinity, -Infinity]) {
    const bad = matrices.slice();
    bad[16 * 7 + 13] = value; // m[1][3], column-major
    const e = rangeError(() => transformPoints(bad, points, { layout: "column-major" }), `transformPoints: element 7: matrix[1][3] is ${value}; every number must be finite`);
    assert.equal(e.code, "non-finite");
    assert.equal(e.index, 7);
    const p = points.slice();
    p[3 * 11 + 2] = value;
    const f = rangeError(() => transformPoints(matrices, Float64Array.from(p), { layout: "column-major" }), `transformPoints: element 11: point[2] is ${value}; every number must be finite`);
    assert.equal(f.index, 11);
    rangeError(() => transformPoints(Float32Array.from(matrices), Float32Array.from(p), { layout: "column-major" }), `transformPoints: element 11: point[2] is ${value}; every number must be finite`);
  }
  const big = new Float64Array([1e300, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const e = rangeError(() => transformPoints(big, new Float64Array([1, 0, 0, 1e10, 0, 0])), "transformPoints: element 1: transformed point overflows a 64-bit float (above 1.8e308); give smaller numbers");
  assert.equal(e.code, "overflow");
  rangeError(
    () => transformPoints(Float32Array.from([2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), new Float32Array([3e38, 0, 0])),
    "transformPoints: element 0: transformed point is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array",
  );
});

test("wrong types, lengths and options are TypeErrors naming the argument", () => {
  const m = new Float64Array(Rotation.identity().toMatrix4()), p = new Float64Array(3);
  typeError(() => transformPoints([1], p), "transformPoints: matrices4 must be a Float64Array or a Float32Array, got an array of 1");
  typeError(() => transformPoints(new Int8Array(16), p), "transformPoints: matrices4 must be a Float64Array or a Float32Array, got an Int8Array");
  typeError(() => transformPoints(m, null), "transformPoints: points must be a Float64Array or a Float32Array, got null");
  typeError(() => transformPoints(m, new Float32Array(3)), "transformPoints: points must be the same typed array type as the first argument, got a different type from matrices4");
  typeError(() => transformPoints(new Float64Array(15), p), "transformPoints: matrices4 has 15 numbers, not a multiple of 16 (a 4×4 matrix uses 16 per element)");
  typeError(() => transformPoints(m, new Float64Array(4)), "transformPoints: points has 4 numbers, not a multiple of 3 (a point (x,y,z) uses 3 per element)");
  const e = typeError(() => transformPoints(new Float64Array(32), new Float64Array(9)), "transformPoints: matrices4 has 2 elements but points has 3; give the same number, or exactly one to use for all");
  assert.equal(e.code, "length-mismatch");
  typeError(() => transformPoints(m, p, { layout: 1 }), "transformPoints: options.layout must be a string, got the number 1");
  typeError(() => transformPoints(m, p, { layout: "col" }), "transformPoints: layout \"col\" is not known; use \"row-major\" (the default) or \"column-major\"");
  typeError(() => transformPoints(m, p, { layuot: "row-major" }), "transformPoints: unknown option \"layuot\"; the options here are layout, out");
  typeError(() => transformPoints(m, p, { out: [0, 0, 0] }), "transformPoints: options.out must be a Float64Array or a Float32Array, got an array of 3");
  typeError(() => transformPoints(m, p, { out: new Float32Array(3) }), "transformPoints: options.out must be a Float64Array, like the input, got a Float32Array");
  typeError(() => transformPoints(m, p, { out: new Float64Array(6) }), "transformPoints: options.out needs 3 numbers, got 6");

  const wm = WasmArray.from(m), wp = WasmArray.from(p);
  typeError(() => transformPointsInto(m, wp, new WasmArray(3)), "transformPointsInto: matrices4 must be a WasmArray, got a Float64Array");
  typeError(() => transformPointsInto(wm, wp, wp), "transformPointsInto: output must be a different WasmArray from the inputs, got the same WasmArray as points");
  typeError(() => transformPointsInto(wm, WasmArray.from(new Float32Array(3)), new WasmArray(3)), "transformPointsInto: output must be a WasmArray of the same element type as the inputs, got a different element type");
  typeError(() => transformPointsInto(wm, wp, new WasmArray(4)), "transformPointsInto: output needs 3 numbers, got 4");
  typeError(() => transformPointsInto(wm, wp, new WasmArray(3), { layout: "diagonal" }), "transformPointsInto: layout \"diagonal\" is not known; use \"row-major\" (the default) or \"column-major\"");
  typeError(() => transformPointsInto(wm, wp, new WasmArray(3), { out: new Float64Array(3) }), "transformPointsInto: unknown option \"out\"; the options here are layout");
  typeError(() => transformPointsInto(wm, new WasmArray(32), new WasmArray(3)), "transformPointsInto: points has 32 numbers, not a multiple of 3 (a point (x,y,z) uses 3 per element)");
  const freed = WasmArray.from(m);
  freed.free();
  const f = typeError(() => transformPointsInto(freed, wp, new WasmArray(3)), "transformPointsInto: matrices4 was freed; use a WasmArray only before calling free()");
  assert.equal(f.code, "freed");
});
