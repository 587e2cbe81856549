// alignVectors and randomQuaternions (js/src/fitting.ts). Ported from the
// fitting parts of tests/js_interpolate.rs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Rotation, alignVectors, randomQuaternions } from "../../../pkg/dist/node.js";
import { close, rangeError, typeError } from "./common.mjs";

test("alignVectors returns the rotation and the residual", () => {
  const fit = alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]);
  assert.ok(fit.rms < 1e-15);
  assert.ok(fit.rotation instanceof Rotation);
  close(fit.rotation.apply([1, 0, 0]), [0, 1, 0], 1e-15);
  const flat = alignVectors(new Float64Array([1, 0, 0, 0, 1, 0]), [0, 1, 0, -1, 0, 0], [1, 2]);
  assert.ok(flat.rms < 1e-15);
  // Issue 11: vectors may be {x, y, z} objects.
  const objects = alignVectors([{ x: 1, y: 0, z: 0 }, { x: 0, y: 1, z: 0 }], [{ x: 0, y: 1, z: 0 }, { x: -1, y: 0, z: 0 }]);
  assert.ok(objects.rotation.equals(fit.rotation, 0));
  typeError(() => alignVectors([[1, 0, 0]], [[0, 1]]), "alignVectors: b needs 3 numbers, got 2");
  typeError(
    () => alignVectors("abc", [1, 0, 0]),
    "alignVectors: a must be an array of [x, y, z] or {x, y, z} vectors, or of numbers (3 per vector), got a string",
  );
  // The element that is not a vector is named (not the whole argument).
  typeError(
    () => alignVectors([[1, 0, 0], "x"], [[1, 0, 0], [0, 1, 0]]),
    "alignVectors: a[1] must be an array of 3 numbers or an object {x, y, z}, got a string",
  );
  typeError(() => alignVectors([{ x: 1, y: 0 }], [[1, 0, 0]]), "alignVectors: a[0].z must be a number, got undefined");
  typeError(() => alignVectors([[1, 0, 0]], [[0, 1, 0]], "w"), "alignVectors: weights must be an array of numbers, got a string");
  rangeError(
    () => alignVectors([[1, 0, 0], [0, NaN, 0]], [[1, 0, 0], [0, 1, 0]]),
    "alignVectors: element 1: a[1] is NaN; every number must be finite",
  );
  // Issue 11, item 8: alignVectors does not broadcast; "1 element", not "1 elements".
  const e = typeError(
    () => alignVectors([1, 0, 0], [0, 1, 0, 0, 0, 1]),
    "alignVectors: a has 1 element but b has 2; give both the same number of elements",
  );
  assert.equal(e.code, "length-mismatch");
  typeError(
    () => alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]], [1]),
    "alignVectors: weights has 1 element but a has 2; give both the same number of elements",
  );
});

test("randomQuaternions: seeded like Rotation.random, unit, canonical", () => {
  const many = randomQuaternions(3, 42);
  assert.ok(many instanceof Float64Array);
  assert.equal(many.length, 12);
  close(many.subarray(0, 4), Rotation.random(42).toQuaternionArray(), 0);
  close(randomQuaternions(3, 42), many, 0);
  for (let i = 0; i < 3; i++) {
    const [x, y, z, w] = many.subarray(4 * i, 4 * i + 4);
    assert.ok(Math.abs(Math.hypot(x, y, z, w) - 1) < 1e-15);
    assert.ok(w >= 0);
  }
  assert.equal(randomQuaternions(0, 1).length, 0);
  assert.equal(randomQuaternions(5).length, 20);
  rangeError(() => randomQuaternions(1.5, 1), "randomQuaternions: count is 1.5; give a whole number");
  rangeError(
    () => randomQuaternions(-1, 1),
    "randomQuaternions: count = -1 is outside [0, 16777216]; give a value in that range",
  );
  typeError(() => randomQuaternions("3", 1), "randomQuaternions: count must be a number, got a string");
});

test("issue 13: alignVectors with one pair is the shortest arc; an infinite weight aligns its pair exactly", () => {
  const arc = Rotation.between([1, 2, 3], [-2, 0.5, 1]);
  const one = alignVectors([[1, 2, 3]], [[-2, 0.5, 1]]);
  assert.deepEqual(one.rotation.toQuaternionArray(), arc.toQuaternionArray());
  assert.deepEqual(alignVectors([[1, 2, 3]], [[-2, 0.5, 1]], [Infinity]).rotation.toQuaternionArray(), arc.toQuaternionArray());
  // x onto y exactly, then z turned about y towards (1, 0, 1): 45°
  const fit = alignVectors([[1, 0, 0], [0, 0, 1]], [[0, 2, 0], [1, 0, 1]], [Infinity, 1]);
  close(fit.rotation.apply([1, 0, 0]), [0, 1, 0], 3e-16);
  close(fit.rotation.apply([0, 0, 1]), [Math.SQRT1_2, 0, Math.SQRT1_2], 3e-16);
  assert.ok(Math.abs(fit.rms - (Math.SQRT2 - 1)) < 1e-15);
  const e = rangeError(
    () => alignVectors([[1, 0, 0], [0, 0, 1]], [[0, 2, 0], [1, 0, 1]], [Infinity, Infinity]),
    "alignVectors: weights[0] and weights[1] are both Infinity; only one pair can be aligned exactly, give the other pairs finite weights",
  );
  assert.equal(e.code, "too-many-infinite-weights");
  rangeError(
    () => alignVectors([[1, 0, 0], [0, 0, 1]], [[0, 2, 0], [1, 0, 1]], [Infinity, NaN]),
    "alignVectors: weights[1] = NaN is outside [0, Infinity]; give a value in that range",
  );
});
