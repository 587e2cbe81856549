// The Rotation class (js/src/rotation.ts): every static constructor and
// method, as a JS caller sees them. Ported from tests/js_rotation.rs and the
// Rotation parts of tests/js_interpolate.rs (the old Rust-side JS layer).
import { test } from "node:test";
import assert from "node:assert/strict";
import { Rotation, randomQuaternions } from "../../../pkg/dist/node.js";
import { close, isProper, rangeError, SEQUENCES, typeError, typeErrorStarting } from "./common.mjs";

const wxyz = (r) => {
  const q = r.toQuaternion();
  return [q.w, q.x, q.y, q.z];
};
const rv = (v) => Rotation.fromRotationVector(v);
const vectorOf = (r) => r.toRotationVector();

test("identity is w = 1", () => {
  close(wxyz(Rotation.identity()), [1, 0, 0, 0], 0);
});

test("fromQuaternion takes objects, arrays and typed arrays", () => {
  const h = Math.SQRT1_2;
  for (const [value, options] of [
    [{ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }, undefined],
    [[0, 0, Math.SQRT1_2, Math.SQRT1_2], undefined],
    [[0, 0, 1, 1], { order: "xyzw" }],
    [[1, 0, 0, 1], { order: "wxyz" }],
    [new Float64Array([0, 0, 2, 2]), undefined],
    [new Float32Array([0, 0, 1, 1]), undefined],
    [[0, 0, -1, -1], undefined],
  ]) {
    close(wxyz(Rotation.fromQuaternion(value, options)), [h, 0, 0, h], 2.3e-16);
  }
});

test("toQuaternion is canonical; toQuaternionArray orders; toJSON and toString", () => {
  const r = Rotation.fromQuaternion({ w: -0.5, x: 0.5, y: -0.5, z: 0.5 });
  close(wxyz(r), [0.5, -0.5, 0.5, -0.5], 0);
  close(r.toQuaternionArray(), [-0.5, 0.5, -0.5, 0.5], 0);
  close(r.toQuaternionArray("wxyz"), [0.5, -0.5, 0.5, -0.5], 0);
  assert.ok(Array.isArray(r.toQuaternionArray()));
  assert.equal(JSON.stringify(r.toJSON()), '{"w":0.5,"x":-0.5,"y":0.5,"z":-0.5}');
  assert.equal(JSON.stringify(r), '{"w":0.5,"x":-0.5,"y":0.5,"z":-0.5}');
  assert.equal(r.toString(), "Rotation(w=0.5, x=-0.5, y=0.5, z=-0.5)");
});

test("matrices: nested, flat, row- and column-major", () => {
  const rz90 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (const [value, options] of [
    [[[0, -1, 0], [1, 0, 0], [0, 0, 1]], undefined],
    [[0, -1, 0, 1, 0, 0, 0, 0, 1], undefined],
    [new Float64Array([0, -1, 0, 1, 0, 0, 0, 0, 1]), { layout: "row-major" }],
    [[0, 1, 0, -1, 0, 0, 0, 0, 1], { layout: "column-major" }],
    [[[0, -1.001, 0], [1, 0, 0], [0, 0, 1]], { orthonormalize: true }],
    [[[0, -1.0000001, 0], [1, 0, 0], [0, 0, 1]], { tolerance: 1e-6 }],
  ]) {
    const r = Rotation.fromMatrix(value, options);
    close(r.toMatrix().flat(), rz90, 1e-6);
    const flat = r.toMatrixArray();
    assert.ok(flat instanceof Float64Array);
    close(flat, rz90, 1e-6);
    close(r.toMatrixArray("column-major"), [0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-6);
  }
});

test("axis-angle and rotation vectors in radians and degrees", () => {
  const r = Rotation.fromAxisAngle([0, 0, 2], 90, { degrees: true });
  let a = r.toAxisAngle({ degrees: true });
  close(a.axis, [0, 0, 1], 1e-16);
  assert.ok(Math.abs(a.angle - 90) < 1e-12);
  a = r.toAxisAngle();
  assert.ok(Math.abs(a.angle - Math.PI / 2) < 1e-15);
  const v = Rotation.fromRotationVector([0, 180, 0], { degrees: true });
  close(v.toRotationVector(), [0, Math.PI, 0], 1e-15);
  close(v.toRotationVector({ degrees: true }), [0, 180, 0], 1e-12);
});

test("vectors may be {x, y, z} objects (a three.js Vector3)", () => {
  // Issue 11: vectors as arrays or {x, y, z} objects.
  const fromObject = Rotation.fromAxisAngle({ x: 0, y: 0, z: 1 }, 1);
  assert.ok(fromObject.equals(Rotation.fromAxisAngle([0, 0, 1], 1), 0));
  assert.ok(Rotation.fromRotationVector({ x: 0, y: 0.5, z: 0 }).equals(rv([0, 0.5, 0]), 0));
  close(Rotation.fromEuler("ZYX", { x: 90, y: 0, z: 0 }, { degrees: true }).toEuler("ZYX", { degrees: true }).angles, [90, 0, 0], 1e-12);
  close(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2).apply({ x: 1, y: 0, z: 0 }), [0, 1, 0], 1e-15);
  close(Rotation.between({ x: 1, y: 0, z: 0 }, { x: 0, y: 1, z: 0 }).apply([1, 0, 0]), [0, 1, 0], 3e-16);
});

test("Euler angles in all 24 sequences", () => {
  assert.equal(SEQUENCES.length, 24);
  for (const name of SEQUENCES) {
    const middle = isProper(name) ? 50 : -20;
    const r = Rotation.fromEuler(name, [30, middle, -70], { degrees: true });
    const e = r.toEuler(name, { degrees: true });
    assert.equal(e.sequence, name);
    assert.equal(e.gimbalLock, false);
    close(e.angles, [30, middle, -70], 1e-12);
  }
  const locked = Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true });
  assert.equal(locked.toEuler("ZYX").gimbalLock, true);
});

test("the lecture's examples through the JS API", () => {
  const r1 = rv([Math.PI / 2, 0, 0]);
  const r2 = rv([0, Math.PI / 2, 0]);
  close(r1.difference(r2).toMatrix().flat(), [0, 0, 1, -1, 0, 0, 0, -1, 0], 1e-15);
  assert.ok(Math.abs(r1.angleTo(r2, { degrees: true }) - 120) < 1e-12);

  const q = Rotation.fromQuaternion({ w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 });
  close(q.apply([1, 0, 0]), [0, 0, -1], 1e-15);

  const a = Rotation.fromRotationVector([0, 0, 179], { degrees: true });
  const b = Rotation.fromRotationVector([0, 0, -179], { degrees: true });
  assert.ok(Math.abs(a.angleTo(b, { degrees: true }) - 2) < 1e-12);

  const g1 = Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true });
  const g2 = Rotation.fromEuler("ZYX", [90, 89, 90], { degrees: true });
  assert.ok(Math.abs(g1.angleTo(g2, { degrees: true }) - 1) < 1e-12);

  const p = Rotation.fromQuaternion([0.5, 0.5, 0.5, 0.5]);
  const n = Rotation.fromQuaternion([-0.5, -0.5, -0.5, -0.5]);
  assert.ok(p.equals(n));
  assert.ok(p.equals(n, 0));
});

test("compose, inverse, slerp, equals", () => {
  const a = rv([0.3, 0, 0]);
  const b = rv([0.4, 0, 0]);
  const ab = a.compose(b);
  close(vectorOf(ab), [0.7, 0, 0], 1e-15);
  assert.ok(ab.compose(ab.inverse()).equals(Rotation.identity(), 1e-15));
  close(vectorOf(a.slerp(b, 0.5)), [0.35, 0, 0], 1e-15);
  close(vectorOf(a.slerp(b, 2)), [0.5, 0, 0], 1e-15);
  assert.ok(!a.equals(b));
  assert.ok(a.equals(b, 0.11));
  assert.ok(Math.abs(a.angleTo(b) - 0.1) < 1e-15);
});

test("slerpLong, nlerp and pow", () => {
  const a = Rotation.identity();
  const b = rv([0, 0, 0.5]);
  close(vectorOf(a.slerpLong(b, 0.5)), [0, 0, -(Math.PI - 0.25)], 1e-14);
  close(vectorOf(a.nlerp(b, 0.5)), [0, 0, 0.25], 1e-15);
  close(vectorOf(rv([0, 0.6, 0]).pow(0.5)), [0, 0.3, 0], 1e-16);
  rangeError(
    () => a.slerpLong(a, 0.5),
    "slerpLong: the long path between two equal rotations has no direction; use slerp for the short one",
  );
  typeError(() => a.nlerp(b, "half"), "nlerp: t must be a number, got a string");
  rangeError(() => b.pow(Infinity), "pow: exponent is Infinity; every number must be finite");
});

test("mean of Rotations and of flat quaternions, with weights", () => {
  const rotations = [rv([0, 0, 0.1]), rv([0, 0, 0.3])];
  close(vectorOf(Rotation.mean(rotations)), [0, 0, 0.2], 1e-15);
  close(vectorOf(Rotation.mean(rotations, [1, 0])), [0, 0, 0.1], 1e-15);
  // the caller's Rotation objects stay usable
  assert.ok(typeof rotations[0] === "object");
  close(vectorOf(rotations[0]), [0, 0, 0.1], 1e-16);
  close(vectorOf(Rotation.mean([0, 0, 0, 1, 0, 0, 0, -1])), [0, 0, 0], 0);
  typeError(() => Rotation.mean([]), "mean: rotations is empty; give at least one rotation");
  rangeError(
    () => Rotation.mean(rotations, [1, -1]),
    "mean: weights[1] = -1 is outside [0, Infinity]; give a value in that range",
  );
  typeError(
    () => Rotation.mean([1, 2]),
    "mean: rotations has 2 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
  );
});

test("random: seeded, unseeded, and the same stream as randomQuaternions", () => {
  const r1 = Rotation.random(42);
  const r2 = Rotation.random(42);
  assert.equal(r1.angleTo(r2), 0);
  assert.ok(Rotation.random().angleTo(r1) > 0);
  rangeError(() => Rotation.random(1.5), "random: seed is 1.5; give a whole number");
  rangeError(
    () => Rotation.random(-1),
    "random: seed = -1 is outside [0, 9007199254740991]; give a value in that range",
  );
  const many = randomQuaternions(3, 42);
  assert.equal(many.length, 12);
  close(many.subarray(0, 4), r1.toQuaternionArray(), 0);
});

test("between", () => {
  const b = Rotation.between([1, 0, 0], [0, 1, 0]);
  close(b.apply([1, 0, 0]), [0, 1, 0], 3e-16);
  rangeError(
    () => Rotation.between([0, 0, 0], [0, 1, 0]),
    "between: from has zero length; give a non-zero from (it is normalised)",
  );
});

test("free() and [Symbol.dispose] are no-ops: the rotation stays usable", () => {
  const r = rv([0, 0, 0.5]);
  r.free();
  r.free();
  r[Symbol.dispose]();
  close(vectorOf(r), [0, 0, 0.5], 1e-16);
});

test("issue 13: a.difference(a) and a.compose(a.inverse()) are exactly the identity", () => {
  const identity = [0, 0, 0, 1];
  for (let seed = 1; seed <= 2000; seed++) {
    const a = Rotation.random(seed);
    assert.deepEqual(a.difference(a).toQuaternionArray(), identity);
    assert.deepEqual(a.compose(a.inverse()).toQuaternionArray(), identity);
    assert.deepEqual(a.inverse().compose(a).toQuaternionArray(), identity);
    assert.equal(a.angleTo(a), 0);
  }
  // The reported case: (0, 2.8e-17, 0, 1) before.
  const a = Rotation.fromRotationVector([0.1, 0.2, 0.3]);
  assert.deepEqual(a.difference(a).toQuaternionArray(), identity);
});

test("issue 13: fromRotationVector in degrees reduces a long angle exactly", () => {
  // 162.175° before (1e20° converted unreduced); exactly −80° worth.
  const r = Rotation.fromRotationVector([0, 0, 1e20], { degrees: true });
  assert.ok(r.angleTo(Rotation.fromAxisAngle([0, 0, 1], -80, { degrees: true })) <= 2.5e-16);
  assert.ok(Math.abs(r.toRotationVector({ degrees: true })[2] + 80) < 1e-13);
  // 0.5000000000135° before.
  const half = Rotation.fromRotationVector([720000.5, 0, 0], { degrees: true });
  assert.ok(Math.abs(half.toRotationVector({ degrees: true })[0] - 0.5) < 1e-15);
  assert.deepEqual(half.toQuaternionArray(), Rotation.fromRotationVector([0.5, 0, 0], { degrees: true }).toQuaternionArray());
  assert.deepEqual(
    Rotation.fromRotationVector({ x: 0, y: -720000.5, z: 0 }, { degrees: true }).toQuaternionArray(),
    Rotation.fromRotationVector([0, -0.5, 0], { degrees: true }).toQuaternionArray(),
  );
  // length 5e5° = 1389 turns − 40°, about (0.6, 0.8, 0)
  const long = Rotation.fromRotationVector([3e5, 4e5, 0], { degrees: true });
  assert.ok(long.angleTo(Rotation.fromAxisAngle([0.6, 0.8, 0], -40, { degrees: true })) <= 4e-16);
});

test("issue 13: a matrix with an entry of 1e308 is not called singular", () => {
  const m = [[1e308, 0, 0], [0, 1, 0], [0, 0, 1]];
  const e = rangeError(
    () => Rotation.fromMatrix(m),
    "fromMatrix: not orthogonal: an entry is 1e+308 (a rotation's entries lie in [-1, 1]), so RRᵀ overflows and the matrix is far from every rotation; pass { orthonormalize: true } for the nearest rotation",
  );
  assert.equal(e.code, "not-orthogonal");
  rangeError(
    () => Rotation.fromMatrix(new Float64Array([1e308, 0, 0, 0, 1, 0, 0, 0, 1])),
    "fromMatrix: not orthogonal: an entry is 1e+308 (a rotation's entries lie in [-1, 1]), so RRᵀ overflows and the matrix is far from every rotation; pass { orthonormalize: true } for the nearest rotation",
  );
  // Its advice works.
  assert.ok(Rotation.fromMatrix(m, { orthonormalize: true }).angleTo(Rotation.identity()) < 1e-15);
  // A huge reflection is still a reflection.
  assert.throws(() => Rotation.fromMatrix([[1e308, 0, 0], [0, 1, 0], [0, 0, -1]]), { name: "RangeError", message: /^fromMatrix: not a rotation: det = .* \(a reflection\)/ });
});

test("toEulerAlternative: the other triple of the same rotation in every sequence, null at gimbal lock, bad input typed", () => {
  const zyx = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  close(zyx.toEulerAlternative("ZYX", { degrees: true }), [-150, 160, -170], 1e-12);
  for (const name of SEQUENCES) {
    for (let i = 0; i < 20; i++) {
      const a = [Math.sin(i * 0.7) * 3, Math.cos(i * 0.4) + (isProper(name) ? 1.6 : 0), Math.sin(i * 1.9) * 3];
      const r = Rotation.fromEuler(name, a);
      const other = r.toEulerAlternative(name);
      assert.ok(other !== null, name);
      assert.ok(Math.abs(other[0] - r.toEuler(name).angles[0]) > 1, `${name}: a different triple`);
      assert.ok(Rotation.fromEuler(name, other).angleTo(r) < 1e-14, `${name}: the same rotation`);
    }
  }
  assert.equal(Rotation.fromEuler("ZYX", [10, 90, 0], { degrees: true }).toEulerAlternative("ZYX"), null);
  assert.equal(Rotation.fromEuler("zyz", [10, 0, 5], { degrees: true }).toEulerAlternative("zyz"), null);
  typeErrorStarting(() => zyx.toEulerAlternative("ZZY"), "toEulerAlternative: unknown sequence");
  typeErrorStarting(() => zyx.toEulerAlternative("ZYX", { degrees: "yes" }), "toEulerAlternative: ");
});
