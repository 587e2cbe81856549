// 4×4 transforms (js/src/matrix4.ts): Rotation.fromMatrix4 and r.toMatrix4, the
// batch formats "matrix4" and "matrix4-column-major", against three.js Matrix4 and
// gl-matrix mat4 as an app would use them; bad input with its class, code and message.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Matrix4, Quaternion, Vector3 } from "three";
import { mat4, quat } from "gl-matrix";
import { Rotation, convert } from "../../../pkg/dist/node.js";
import { close } from "./common.mjs";

const F = "fromMatrix4";
const sample = Rotation.fromRotationVector([0.3, -1.1, 2.0]);

/** Asserts an error of `klass` with `code` whose message starts with `prefix`. */
function fails(f, klass, code, prefix) {
  let error;
  try {
    f();
  } catch (e) {
    error = e;
  }
  assert.ok(error !== undefined, `expected ${klass.name} ${prefix}…, got no error`);
  assert.equal(error.constructor, klass, `${error.constructor?.name}: ${error.message}`);
  assert.equal(error.code, code, error.message);
  assert.ok(error.message.startsWith(prefix), `${JSON.stringify(error.message)} does not start with ${JSON.stringify(prefix)}`);
  return error;
}

const transpose = (m) => Array.from({ length: 16 }, (_, k) => m[4 * (k % 4) + Math.floor(k / 4)]);
const rows = (m) => [0, 1, 2, 3].map((r) => Array.from(m.slice(4 * r, 4 * r + 4)));

test("three.js Matrix4.compose(T, R, S) → fromMatrix4(elements, column-major) gives back R", () => {
  const q = sample.toQuaternion();
  const quaternion = new Quaternion(q.x, q.y, q.z, q.w);
  for (const s of [[1, 1, 1], [2, 2, 2], [0.5, 3, 7.25], [1e-6, 1, 1e6], [1e6, 1e6, 1e6]]) {
    const m = new Matrix4().compose(new Vector3(1, -2, 30), quaternion, new Vector3(...s));
    const r = Rotation.fromMatrix4(m.elements, { layout: "column-major" });
    assert.ok(r.angleTo(sample) < 5e-16, `${s}: ${r.angleTo(sample)}`);
    // Rows and row-major numbers: the same rotation.
    const rowMajor = transpose(m.elements);
    assert.deepEqual(Rotation.fromMatrix4(rowMajor).toQuaternion(), r.toQuaternion());
    assert.deepEqual(Rotation.fromMatrix4(rows(rowMajor)).toQuaternion(), r.toQuaternion());
    assert.deepEqual(Rotation.fromMatrix4(new Float32Array(rowMajor)).angleTo(r) < 1e-6, true);
    // And three.js's own decompose agrees.
    const [p, dq, ds] = [new Vector3(), new Quaternion(), new Vector3()];
    m.decompose(p, dq, ds);
    assert.ok(Rotation.fromQuaternion(dq).angleTo(r) < 1e-12);
  }
});

test("gl-matrix mat4.fromRotationTranslationScale → fromMatrix4(out, column-major)", () => {
  const q = sample.toQuaternionArray(); // x, y, z, w: gl-matrix's quat
  // Float64 storage (gl-matrix's mat4.create() is a Float32Array: the rotation is then as close as f32 allows).
  const out = mat4.fromRotationTranslationScale(new Float64Array(16), q, [4, 5, 6], [3, 0.25, 8]);
  const r = Rotation.fromMatrix4(out, { layout: "column-major" });
  assert.ok(r.angleTo(sample) < 5e-16, `${r.angleTo(sample)}`);
  const single = mat4.fromRotationTranslationScale(mat4.create(), quat.fromValues(...q), [4, 5, 6], [3, 0.25, 8]);
  assert.ok(single instanceof Float32Array);
  assert.ok(Rotation.fromMatrix4(single, { layout: "column-major" }).angleTo(sample) < 3e-7);
  // toMatrix4 column-major is what mat4.fromRotationTranslation makes.
  const expected = mat4.fromRotationTranslation(new Float64Array(16), q, [4, 5, 6]);
  close(sample.toMatrix4({ layout: "column-major", translation: [4, 5, 6] }), expected, 3e-16);
});

test("toMatrix4: rotation matrix, translation in the last column, last row 0 0 0 1", () => {
  const m = Rotation.identity().toMatrix4({ translation: [1, 2, 3] });
  assert.ok(m instanceof Float64Array);
  assert.deepEqual(Array.from(m), [1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]);
  const r3 = sample.toMatrix();
  const c = sample.toMatrix4({ layout: "column-major", translation: { x: -1, y: 0.5, z: 9 } });
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) assert.equal(c[4 * j + i], r3[i][j]);
  assert.deepEqual(Array.from(c.slice(12)), [-1, 0.5, 9, 1]);
  assert.deepEqual(Array.from(sample.toMatrix4()), transpose(sample.toMatrix4({ layout: "column-major" })));
  assert.deepEqual(Array.from(sample.toMatrix4().slice(12)), [0, 0, 0, 1]);
  // three.js reads it back.
  const m3 = new Matrix4().fromArray(c);
  const q = new Quaternion().setFromRotationMatrix(m3);
  assert.ok(Rotation.fromQuaternion(q).angleTo(sample) < 1e-15);
  // The result is a new array each time, not a view of wasm memory.
  const a = sample.toMatrix4(), b = sample.toMatrix4();
  a[0] = 42;
  assert.notEqual(b[0], 42);
});

test("shear: refused with its measure, orthonormalize gives the polar factor", () => {
  const m = Array.from(Rotation.identity().toMatrix4());
  m[1] = 0.1;
  const e = fails(() => Rotation.fromMatrix4(m), RangeError, "not-orthogonal", `${F}: the 3×3 part has a shear`);
  assert.ok(e.message.endsWith("(max |cᵢ·cⱼ| = 1.0e-1 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation"), e.message);
  const r = Rotation.fromMatrix4(m, { orthonormalize: true });
  close(r.toRotationVector(), [0, 0, -Math.atan(0.05)], 1e-17);
  assert.ok(r.angleTo(Rotation.fromMatrix([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]], { orthonormalize: true })) < 1e-16);
  assert.ok(Rotation.fromMatrix4(m, { tolerance: 0.2 }) instanceof Rotation);
});

test("reflection, zero column, bad last row, non-finite numbers", () => {
  const m = Array.from(sample.toMatrix4({ translation: [1, 2, 3] }));
  const mirrored = m.slice();
  for (const k of [2, 6, 10]) mirrored[k] = -mirrored[k];
  for (const options of [undefined, { orthonormalize: true }]) {
    const e = fails(() => Rotation.fromMatrix4(mirrored, options), RangeError, "not-a-rotation",
      `${F}: not a rotation with scale: the normalised columns of the 3×3 part have det = -1.000 (a reflection`);
    assert.ok(!e.message.includes("orthonormalize"), e.message);
  }
  const zero = m.slice();
  zero[1] = zero[5] = zero[9] = 0;
  fails(() => Rotation.fromMatrix4(zero), RangeError, "zero-scale", `${F}: column 1 of the 3×3 part is zero (a zero scale)`);
  for (const [k, v] of [[12, 1e-9], [15, 2], [14, -1]]) {
    const bad = m.slice();
    bad[k] = v;
    fails(() => Rotation.fromMatrix4(bad), RangeError, "not-affine", `${F}: the last row of the 4×4 matrix is (`);
  }
  // three.js elements read as rows: the translation lands in the last row, and the message says what to do.
  const t = new Matrix4().makeTranslation(1, 2, 3).elements;
  const e = fails(() => Rotation.fromMatrix4(t), RangeError, "not-affine", `${F}: the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1)`);
  assert.ok(e.message.endsWith(", but its last column is: the numbers look column-major (as three.js Matrix4.elements and gl-matrix mat4 are); read them as column-major (the layout \"column-major\", the format \"matrix4-column-major\")"), e.message);
  // Nested rows have no layout: the message says to transpose.
  const nested = rows(t);
  const n = fails(() => Rotation.fromMatrix4(nested), RangeError, "not-affine", `${F}: the last row of the 4×4 matrix is (1, 2, 3, 1), not (0, 0, 0, 1), but its last column is`);
  assert.ok(n.message.endsWith("the rows look transposed (the translation in the last row); give the translation as the last column"), n.message);
  // A projective last row: no layout hint.
  const p = Array.from(Rotation.identity().toMatrix4({ translation: [1, 2, 3] }));
  p[14] = 0.5;
  fails(() => Rotation.fromMatrix4(p), RangeError, "not-affine", `${F}: the last row of the 4×4 matrix is (0, 0, 0.5, 1), not (0, 0, 0, 1): it is not an affine transform (a projection has no rotation with scale); give a matrix whose last row is exactly 0, 0, 0, 1`);
  for (const v of [NaN, Infinity, -Infinity]) {
    const bad = m.slice();
    bad[7] = v;
    fails(() => Rotation.fromMatrix4(bad), RangeError, "non-finite", `${F}: matrix[1][3] is ${v}; every number must be finite`);
  }
  fails(() => sample.toMatrix4({ translation: [0, NaN, 0] }), RangeError, "non-finite", "toMatrix4: translation[1] is NaN");
});

test("wrong types, lengths and options", () => {
  fails(() => Rotation.fromMatrix4(new Matrix4()), TypeError, "wrong-type", `${F}: matrix must be four rows of 4 numbers or an array of 16 numbers (a three.js Matrix4: pass its .elements`);
  fails(() => Rotation.fromMatrix4(new Array(9).fill(0)), TypeError, "wrong-length", `${F}: matrix needs 16 numbers, got 9`);
  fails(() => Rotation.fromMatrix4([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), TypeError, "wrong-length", `${F}: matrix needs 4 rows, got 3`);
  fails(() => Rotation.fromMatrix4([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1], [0, 0, 0, 1]]), TypeError, "wrong-length", `${F}: matrix[2] needs 4 numbers, got 3`);
  fails(() => Rotation.fromMatrix4(rows(Array.from(sample.toMatrix4())), { layout: "column-major" }), TypeError, "inapplicable-option", `${F}: option "layout" does not apply here`);
  fails(() => Rotation.fromMatrix4(sample.toMatrix4(), { layout: "columns" }), TypeError, "unknown-option-value", `${F}: layout "columns" is not known`);
  fails(() => Rotation.fromMatrix4(sample.toMatrix4(), { orthonormalise: true }), TypeError, "unknown-option", `${F}: unknown option "orthonormalise"; the options here are layout, orthonormalize, tolerance`);
  fails(() => Rotation.fromMatrix4(sample.toMatrix4(), { tolerance: -1 }), RangeError, "invalid-tolerance", `${F}: tolerance is -1`);
  fails(() => sample.toMatrix4({ translation: [1, 2] }), TypeError, "wrong-length", "toMatrix4: options.translation needs 3 numbers, got 2");
  fails(() => sample.toMatrix4({ offset: [1, 2, 3] }), TypeError, "unknown-option", 'toMatrix4: unknown option "offset"; the options here are layout, translation');
  fails(() => sample.toMatrix4({ layout: 1 }), TypeError, "wrong-type", "toMatrix4: options.layout must be a string");
  fails(() => Rotation.prototype.toMatrix4.call({}), TypeError, "wrong-type", "toMatrix4: ");
});

test("batch formats matrix4 and matrix4-column-major", () => {
  const q = sample.toQuaternion();
  const quaternion = new Quaternion(q.x, q.y, q.z, q.w);
  const a = new Matrix4().compose(new Vector3(1, 2, 3), quaternion, new Vector3(2, 3, 4)).elements;
  const b = new Matrix4().elements;
  const input = new Float64Array([...a, ...b]);
  const out = convert(input, "matrix4-column-major", "quaternion");
  assert.equal(out.length, 8);
  assert.ok(Rotation.fromQuaternion(out.subarray(0, 4)).angleTo(sample) < 5e-16);
  assert.deepEqual(Array.from(out.subarray(4)), [0, 0, 0, 1]);
  // Out: translation 0, last row (0, 0, 0, 1), as toMatrix4.
  const m = convert(out, "quaternion", "matrix4");
  assert.equal(m.length, 32);
  assert.deepEqual(Array.from(m.subarray(0, 16)), Array.from(Rotation.fromQuaternion(out.subarray(0, 4)).toMatrix4()));
  const columns = convert(out, "quaternion", "matrix4-column-major");
  assert.deepEqual(Array.from(columns.subarray(0, 16)), transpose(m.subarray(0, 16)));
  // Float32 in, Float32 out; 16 to 16; into { out }.
  const single = convert(new Float32Array(input), "matrix4-column-major", "matrix4");
  assert.ok(single instanceof Float32Array && single.length === 32);
  const target = new Float64Array(32);
  assert.equal(convert(input, "matrix4-column-major", "matrix4-column-major", { out: target }), target);
  assert.deepEqual(Array.from(target.subarray(28)), [0, 0, 0, 1]);
  // Many, across chunks.
  const many = new Float64Array(16 * 5000);
  for (let i = 0; i < 5000; i++) many.set(a, 16 * i);
  const qs = convert(many, "matrix4-column-major", "quaternion");
  assert.ok(Rotation.fromQuaternion(qs.subarray(4 * 4999)).angleTo(sample) < 5e-16);
  // Errors name the element; options reach the reader.
  const bad = input.slice();
  bad[16 + 3] = 1;
  const e = fails(() => convert(bad, "matrix4-column-major", "quaternion"), RangeError, "not-affine", "convert: element 1: the last row");
  assert.equal(e.index, 1);
  const sheared = input.slice();
  sheared[4] += 0.01;
  fails(() => convert(sheared, "matrix4-column-major", "quaternion"), RangeError, "not-orthogonal", "convert: element 0: the 3×3 part has a shear");
  assert.equal(convert(sheared, "matrix4-column-major", "quaternion", { orthonormalize: true }).length, 8);
  fails(() => convert(new Float64Array(15), "matrix4", "quaternion"), TypeError, "wrong-length", 'convert: input has 15 numbers, not a multiple of 16 (format "matrix4" uses 16 per element)');
});
