// The batch functions over typed arrays (js/src/batch.ts): every format pair
// of convert with both element types, the quaternion operations, and the
// sequence helpers. Ported from tests/js_batch.rs and the batch parts of
// tests/js_interpolate.rs.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  Rotation,
  composeQuaternions,
  continuousQuaternions,
  convert,
  rotateVectors,
  slerpQuaternions,
  unwrapEulerAngles,
} from "../../../pkg/dist/node.js";
import { close, rangeError, SEQUENCES, typeError } from "./common.mjs";

const FORMATS = [
  "quaternion",
  "quaternion-wxyz",
  "matrix",
  "matrix-column-major",
  "rotation-vector",
  "axis-angle",
  ...SEQUENCES.map((s) => `euler-${s}`),
];

const samples = () =>
  [0, 1, 2, 3, 4].map((i) => Rotation.fromRotationVector([0.4 * i - 0.9, 0.3, -0.2 * i]));

/** One rotation in a format, written by the per-rotation API (not by convert). */
function encodeOne(format, r, degrees) {
  const o = { degrees };
  switch (format) {
    case "quaternion":
      return r.toQuaternionArray();
    case "quaternion-wxyz":
      return r.toQuaternionArray("wxyz");
    case "matrix":
      return Array.from(r.toMatrixArray());
    case "matrix-column-major":
      return Array.from(r.toMatrixArray("column-major"));
    case "rotation-vector":
      return r.toRotationVector(o);
    case "axis-angle": {
      const { axis, angle } = r.toAxisAngle(o);
      return [...axis, angle];
    }
    default:
      return r.toEuler(format.slice("euler-".length), o).angles;
  }
}

/** One rotation read from its numbers in a format, by the per-rotation API. */
function decodeOne(format, v, degrees) {
  const o = { degrees };
  const m = { tolerance: 1e-5 };
  switch (format) {
    case "quaternion":
      return Rotation.fromQuaternion(v);
    case "quaternion-wxyz":
      return Rotation.fromQuaternion(v, { order: "wxyz" });
    case "matrix":
      return Rotation.fromMatrix(v, m);
    case "matrix-column-major":
      return Rotation.fromMatrix(v, { ...m, layout: "column-major" });
    case "rotation-vector":
      return Rotation.fromRotationVector(v, o);
    case "axis-angle":
      return Rotation.fromAxisAngle(v.slice(0, 3), v[3], o);
    default:
      return Rotation.fromEuler(format.slice("euler-".length), v, o);
  }
}

const strideOf = (format) => encodeOne(format, Rotation.identity(), false).length;

function decode(format, values, degrees) {
  const stride = strideOf(format);
  assert.equal(values.length % stride, 0);
  const out = [];
  for (let i = 0; i < values.length; i += stride) out.push(decodeOne(format, Array.from(values.subarray(i, i + stride)), degrees));
  return out;
}

test("every format pair with both element types, radians and degrees", () => {
  const rotations = samples();
  assert.equal(FORMATS.length, 30);
  for (const degrees of [false, true]) {
    const options = degrees ? { degrees: true } : undefined;
    for (const from of FORMATS) {
      const input = rotations.flatMap((r) => encodeOne(from, r, degrees));
      for (const to of FORMATS) {
        const wide = convert(new Float64Array(input), from, to, options);
        assert.ok(wide instanceof Float64Array, `${from} -> ${to}`);
        assert.equal(wide.length, strideOf(to) * rotations.length, `${from} -> ${to}`);
        decode(to, wide, degrees).forEach((got, i) => {
          assert.ok(got.angleTo(rotations[i]) < 1e-14, `${from} -> ${to}: ${got.angleTo(rotations[i])}`);
        });
        const narrow = convert(new Float32Array(input), from, to, options);
        assert.ok(narrow instanceof Float32Array, `${from} -> ${to} f32`);
        decode(to, Float64Array.from(narrow), degrees).forEach((got, i) => {
          assert.ok(got.angleTo(rotations[i]) < 2e-6, `${from} -> ${to} f32: ${got.angleTo(rotations[i])}`);
        });
      }
    }
  }
});

test("convert: matrix options", () => {
  const drifted = new Float64Array([1, 0.01, 0, 0, 1, 0, 0, 0, 1]);
  rangeError(
    () => convert(drifted, "matrix", "quaternion"),
    "convert: element 0: not orthogonal (max |RRᵀ - I| = 1.0e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
  );
  assert.equal(convert(drifted, "matrix", "quaternion", { orthonormalize: true }).length, 4);
  assert.equal(convert(drifted, "matrix", "quaternion", { tolerance: 0.1 }).length, 4);
});

test("quaternion operations match the per-rotation API exactly, for both types", () => {
  const rotations = samples();
  const q = rotations.flatMap((r) => r.toQuaternionArray());
  const vectors = Array.from({ length: 15 }, (_, i) => Math.cos(i * 0.7));
  const a = new Float64Array(q);
  const first = new Float64Array(q.slice(0, 4));
  const composed = composeQuaternions(a, first);
  const rotated = rotateVectors(a, new Float64Array(vectors));
  const slerped = slerpQuaternions(first, a, 0.25);
  rotations.forEach((r, i) => {
    close(composed.subarray(4 * i, 4 * i + 4), r.compose(rotations[0]).toQuaternionArray(), 0);
    close(rotated.subarray(3 * i, 3 * i + 3), r.apply(vectors.slice(3 * i, 3 * i + 3)), 0);
    close(slerped.subarray(4 * i, 4 * i + 4), rotations[0].slerp(r, 0.25).toQuaternionArray(), 0);
  });
  const a32 = new Float32Array(q);
  for (const result of [
    composeQuaternions(a32, a32),
    rotateVectors(a32, new Float32Array([1, 0, 0])),
    slerpQuaternions(a32, a32, 0.5),
  ]) {
    assert.ok(result instanceof Float32Array);
  }
  assert.equal(rotateVectors(a, new Float64Array([1, 0, 0])).length, 15);
});

test("the inputs are not changed, and the output is a new array", () => {
  const input = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  const copy = input.slice();
  const out = convert(input, "quaternion", "quaternion");
  assert.notEqual(out, input);
  close(input, copy, 0);
  close(out, copy, 1e-16);
});

test("sequence helpers keep the element type", () => {
  const q = continuousQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99]));
  assert.ok(q instanceof Float64Array);
  close(q, [0, 0, 0, 1, 0, 0, 0.1, 0.99], 0);
  const q32 = continuousQuaternions(new Float32Array([0, 0, 0, 1, 0, 0, 0, -1]));
  assert.ok(q32 instanceof Float32Array);
  const u = unwrapEulerAngles(new Float64Array([179, 0, 0, -179, 0, 0]), { degrees: true });
  assert.ok(u instanceof Float64Array);
  close(u, [179, 0, 0, 181, 0, 0], 0);
  typeError(
    () => unwrapEulerAngles([1, 2, 3]),
    "unwrapEulerAngles: angles must be a Float64Array or a Float32Array, got an array of 3",
  );
  rangeError(
    () => continuousQuaternions(new Float64Array([NaN, 0, 0, 1])),
    "continuousQuaternions: quaternions[0] is NaN; every number must be finite",
  );
});
