// Modified Rodrigues parameters and Rodrigues (Gibbs) vectors as a JS caller
// sees them: Rotation.fromModifiedRodrigues / toModifiedRodrigues,
// fromRodrigues / toRodrigues (js/src/rotation.ts), and the batch formats
// "modified-rodrigues" and "rodrigues" of convert (js/src/batch.ts).
// Reference values are scipy's (Rotation.as_mrp / from_mrp, scipy 1.17).
import { test } from "node:test";
import assert from "node:assert/strict";
import { Rotation, convert } from "../../../pkg/dist/node.js";
import { close, rangeError, SEQUENCES, typeErrorStarting } from "./common.mjs";

const xyzw = (r) => {
  const q = r.toQuaternion();
  return [q.x, q.y, q.z, q.w];
};

const HALF_TURN_MESSAGE =
  "a half turn (180°) has no finite Rodrigues vector (axis·tan(θ/2) is infinite); use a rotation vector or modified Rodrigues parameters";

test("toModifiedRodrigues matches scipy's as_mrp (the |p| <= 1 set)", () => {
  // scipy: Rotation.from_rotvec(v).as_mrp()
  close(Rotation.fromRotationVector([0.3, -0.4, 1.2]).toModifiedRodrigues(), [0.07775717449070178, -0.10367623265426906, 0.31102869796280713], 1e-16);
  close(Rotation.fromRotationVector([2.0, -1.5, 1.0]).toModifiedRodrigues(), [0.5922841743887042, -0.4442131307915281, 0.2961420871943521], 2e-16);
  close(Rotation.fromRotationVector([0, 0, Math.PI / 2]).toModifiedRodrigues(), [0, 0, Math.tan(Math.PI / 8)], 1e-16);
  // −q is the same rotation, and the same parameters.
  close(Rotation.fromQuaternion({ w: -0.8, x: 0, y: -0.6, z: 0 }).toModifiedRodrigues(), [0, 1 / 3, 0], 1e-16);
  // A half turn: |p| = 1.
  assert.deepEqual(Rotation.fromQuaternion({ w: 0, x: 0, y: -1, z: 0 }).toModifiedRodrigues(), [0, 1, 0]);
  assert.deepEqual(Rotation.identity().toModifiedRodrigues(), [0, 0, 0]);
});

test("fromModifiedRodrigues matches scipy's from_mrp, shadow set included", () => {
  // scipy: Rotation.from_mrp([0.5, -2, 1.5]).as_quat(canonical=True), a shadow set (|p| > 1)
  close(xyzw(Rotation.fromModifiedRodrigues([0.5, -2, 1.5])), [-0.13333333333333333, 0.5333333333333333, -0.4, 0.7333333333333333], 2.3e-16);
  close(Rotation.fromModifiedRodrigues([0.5, -2, 1.5]).toModifiedRodrigues(), [-0.07692307692307691, 0.30769230769230765, -0.23076923076923078], 1e-16);
  const t = Math.tan(Math.PI / 8);
  const r = Rotation.fromModifiedRodrigues([0, 0, t]);
  close(r.toRotationVector(), [0, 0, Math.PI / 2], 3e-16);
  assert.ok(Rotation.fromModifiedRodrigues({ x: 0, y: 0, z: -1 / t }).angleTo(r) < 1e-15);
  // Huge shadow sets of tiny rotations do not overflow (scipy gives NaN here).
  const tiny = Rotation.fromModifiedRodrigues([0, -4e300, 0]).toRotationVector();
  close(tiny, [0, 1e-300, 0], 1e-315);
  // |p| = 2.9e308 is beyond the largest double: still the rotation by 4/|p| about (−1, −1, 1)/√3.
  const x = 2 / 3 / 1.7e308; // 2p/|p|²
  close(xyzw(Rotation.fromModifiedRodrigues([1.7e308, 1.7e308, -1.7e308])), [-x, -x, x, 1], 1e-323);
  // Float arrays and typed arrays are vectors too.
  close(xyzw(Rotation.fromModifiedRodrigues(new Float32Array([0, 0, 1]))), [0, 0, 1, 0], 0);
});

test("Rodrigues vectors are axis · tan(θ/2), round trips included", () => {
  close(Rotation.fromRotationVector([0, 0, Math.PI / 2]).toRodrigues(), [0, 0, 1], 2.3e-16);
  close(Rotation.fromRodrigues([1, 0, 0]).toRotationVector(), [Math.PI / 2, 0, 0], 3e-16);
  const r = Rotation.fromRotationVector([2.0, -1.5, 1.0]);
  const g = r.toRodrigues();
  const t = Math.tan(Math.hypot(2.0, -1.5, 1.0) / 2) / Math.hypot(2.0, -1.5, 1.0);
  close(g, [2.0 * t, -1.5 * t, 1.0 * t], 1e-15);
  assert.ok(Rotation.fromRodrigues(g).angleTo(r) < 1e-15);
  // Huge g: close to a half turn, exactly.
  close(xyzw(Rotation.fromRodrigues([0, 1e300, 0])), [0, 1, 0, 1e-300], 1e-315);
  close(Rotation.fromRodrigues([0, 1e300, 0]).toRodrigues(), [0, 1e300, 0], 1e285);
});

test("a half turn has no Rodrigues vector: RangeError, code half-turn", () => {
  const half = Rotation.fromQuaternion({ w: 0, x: 1, y: 0, z: 0 });
  const e = rangeError(() => half.toRodrigues(), `toRodrigues: ${HALF_TURN_MESSAGE}`);
  assert.equal(e.code, "half-turn");
  // So close to a half turn that g overflows: refused too, never Infinity.
  const near = Rotation.fromQuaternion({ w: 1e-310, x: 0, y: 0, z: 1 });
  let error;
  try {
    near.toRodrigues();
  } catch (x) {
    error = x;
  }
  assert.ok(error instanceof RangeError);
  assert.equal(error.code, "half-turn");
  assert.ok(error.message.startsWith("toRodrigues: a rotation 2.0e-310 rad from a half turn"), error.message);
  // The modified parameters and the rotation vector of a half turn are fine.
  assert.deepEqual(half.toModifiedRodrigues(), [1, 0, 0]);
});

test("bad input: class, code and message prefix", () => {
  let e = rangeError(() => Rotation.fromModifiedRodrigues([0, NaN, 0]), "fromModifiedRodrigues: modified Rodrigues parameters[1] is NaN; every number must be finite");
  assert.equal(e.code, "non-finite");
  e = rangeError(() => Rotation.fromRodrigues([0, 0, -Infinity]), "fromRodrigues: Rodrigues vector[2] is -Infinity; every number must be finite");
  assert.equal(e.code, "non-finite");
  e = typeErrorStarting(() => Rotation.fromModifiedRodrigues([1, 2]), "fromModifiedRodrigues: p ");
  assert.equal(e.code, "wrong-length");
  e = typeErrorStarting(() => Rotation.fromRodrigues("1,2,3"), "fromRodrigues: g ");
  assert.equal(e.code, "wrong-type");
  typeErrorStarting(() => Rotation.prototype.toRodrigues.call({}), "toRodrigues: ");
  typeErrorStarting(() => Rotation.prototype.toModifiedRodrigues.call(null), "toModifiedRodrigues: ");
});

test("convert with the new formats, Float64Array and Float32Array, { out }", () => {
  const h = Math.SQRT1_2;
  const q = new Float64Array([0, 0, 0, 1, 0, 0, h, h, 0.6, 0, 0, 0.8]);
  const p = convert(q, "quaternion", "modified-rodrigues");
  assert.ok(p instanceof Float64Array);
  close(Array.from(p), [0, 0, 0, 0, 0, Math.tan(Math.PI / 8), 1 / 3, 0, 0], 1e-16);
  const g = convert(p, "modified-rodrigues", "rodrigues");
  close(Array.from(g), [0, 0, 0, 0, 0, 1, 0.75, 0, 0], 3e-16);
  const out = new Float64Array(12);
  assert.equal(convert(g, "rodrigues", "quaternion", { out }), out);
  close(Array.from(out), Array.from(q), 2.3e-16);
  // f32 in, f32 out
  const p32 = convert(new Float32Array(q), "quaternion", "modified-rodrigues");
  assert.ok(p32 instanceof Float32Array);
  close(Array.from(p32), Array.from(p), 1e-7);
  const out32 = new Float32Array(9);
  assert.equal(convert(p32, "modified-rodrigues", "rodrigues", { out: out32 }), out32);
  close(Array.from(out32), Array.from(g), 3e-7);
  // degrees does not apply to these dimensionless formats: same numbers
  close(Array.from(convert(q, "quaternion", "modified-rodrigues", { degrees: true })), Array.from(p), 0);
});

test("convert to rodrigues: a half turn is a RangeError at its index", () => {
  const q = new Float64Array([0, 0, 0, 1, 0, 0, 0.6, 0.8, 0, 1, 0, 0, 0, 0, 0, 1]);
  const out = new Float64Array(12).fill(7);
  const e = rangeError(() => convert(q, "quaternion", "rodrigues", { out }), `convert: element 2: ${HALF_TURN_MESSAGE}`);
  assert.equal(e.code, "half-turn");
  assert.equal(e.index, 2);
  close(Array.from(out.subarray(0, 6)), [0, 0, 0, 0, 0, 0.75], 2.3e-16);
  assert.deepEqual(Array.from(out.subarray(6)), [7, 7, 7, 7, 7, 7]);
  const e32 = rangeError(() => convert(new Float32Array(q), "quaternion", "rodrigues"), `convert: element 2: ${HALF_TURN_MESSAGE}`);
  assert.equal(e32.index, 2);
  // Bad batch input of the new formats is named by element.
  const bad = rangeError(
    () => convert(new Float64Array([0, 0, 0, Infinity, 0, 0]), "modified-rodrigues", "quaternion"),
    "convert: element 1: modified Rodrigues parameters[0] is Infinity; every number must be finite",
  );
  assert.equal(bad.index, 1);
  typeErrorStarting(() => convert(new Float64Array(4), "rodrigues", "quaternion"), "convert: input has 4 numbers, not a multiple of 3");
});

test("every format pair with a new format agrees with the object API, Float64Array and Float32Array", () => {
  const formats = [
    "quaternion", "quaternion-wxyz", "matrix", "matrix-column-major", "rotation-vector", "axis-angle",
    "modified-rodrigues", "rodrigues", ...SEQUENCES.map((s) => `euler-${s}`),
  ];
  /** One rotation in a format, by the object API. */
  const encode = (format, r) => {
    switch (format) {
      case "quaternion": return r.toQuaternionArray();
      case "quaternion-wxyz": return r.toQuaternionArray("wxyz");
      case "matrix": return Array.from(r.toMatrixArray());
      case "matrix-column-major": return Array.from(r.toMatrixArray("column-major"));
      case "rotation-vector": return r.toRotationVector();
      case "axis-angle": { const { axis, angle } = r.toAxisAngle(); return [...axis, angle]; }
      case "modified-rodrigues": return r.toModifiedRodrigues();
      case "rodrigues": return r.toRodrigues();
      default: return r.toEuler(format.slice("euler-".length)).angles;
    }
  };
  const rotations = [0, 1, 2, 3, 4, 5].map((i) => Rotation.fromRotationVector([0.5 * i - 1.2, 0.3, -0.45 * i]));
  for (const from of formats) {
    const input = rotations.flatMap((r) => encode(from, r));
    for (const to of formats) {
      if (![from, to].some((f) => f.endsWith("rodrigues"))) continue;
      const want = rotations.flatMap((r) => encode(to, r));
      const got = convert(new Float64Array(input), from, to);
      assert.ok(got instanceof Float64Array);
      close(Array.from(got), want, 1e-14);
      const got32 = convert(new Float32Array(input), from, to);
      assert.ok(got32 instanceof Float32Array);
      close(Array.from(got32), want, 3e-6);
    }
  }
});

test("convert to rodrigues in Float32Array: a Gibbs vector beyond 3.4e38 is a RangeError of its element", () => {
  // x = 1, w = 1e-39: |g| = 1e39.
  const q = new Float32Array([0, 0, 0, 1, 1, 0, 0, 1e-39]);
  const e = rangeError(() => convert(q, "quaternion", "rodrigues"), "convert: element 1: result is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array");
  assert.equal(e.code, "overflow");
  assert.equal(e.index, 1);
  const g = convert(new Float64Array(q), "quaternion", "rodrigues");
  assert.equal(g[3], 1 / Math.fround(1e-39));
});
