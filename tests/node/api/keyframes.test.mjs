// Slerp and RotationSpline (js/src/keyframes.ts). Ported from
// tests/js_slerp.rs and the RotationSpline parts of tests/js_interpolate.rs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Rotation, RotationSpline, Slerp } from "../../../pkg/dist/node.js";
import { close, rangeError, typeError } from "./common.mjs";

const rv = (v) => Rotation.fromRotationVector(v);

test("Slerp: keyframes interpolate piecewise", () => {
  // identity at t=0, 90° about z at t=1, 90° about z then 90° about x at t=3
  const slerp = new Slerp([0, 1, 3], [0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2, 0.5, 0.5, 0.5, 0.5]);
  assert.ok(Math.abs(slerp.at(0.5).toAxisAngle({ degrees: true }).angle - 45) < 1e-12);
  close(slerp.at(3).toQuaternionArray(), [0.5, 0.5, 0.5, 0.5], 1e-15);
  const samples = slerp.sample(new Float64Array([0, 1, 2, 3]));
  assert.ok(samples instanceof Float64Array);
  assert.equal(samples.length, 16);
  close(samples.subarray(0, 4), [0, 0, 0, 1], 1e-16);
  close(samples.subarray(12, 16), [0.5, 0.5, 0.5, 0.5], 1e-15);
  assert.equal(slerp.sample([0.25, 0.75]).length, 8);
  // Rotation objects as keys give the same track.
  const keys = [Rotation.identity(), Rotation.fromQuaternion([0, 0, Math.SQRT1_2, Math.SQRT1_2])];
  close(new Slerp([0, 1], keys).at(0.5).toQuaternionArray(), slerp.at(0.5).toQuaternionArray(), 0);
});

test("Slerp: bad keyframes and times are refused", () => {
  typeError(() => new Slerp([0], [0, 0, 0, 1]), "Slerp: 1 key is given; interpolation needs at least 2 keys");
  rangeError(
    () => new Slerp([0, 0], [0, 0, 0, 1, 0, 0, 0, 1]),
    "Slerp: times[1] = 0 is not after times[0] = 0; times must be strictly increasing",
  );
  rangeError(() => new Slerp([0, NaN], [0, 0, 0, 1, 0, 0, 0, 1]), "Slerp: times[1] is NaN; every number must be finite");
  typeError(
    () => new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 0]),
    "Slerp: quaternions has 7 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
  );
  // Issue 11, item 8: Slerp does not broadcast, so the message no longer offers "exactly one to use for all".
  const mismatch = typeError(
    () => new Slerp([0, 1, 2], [0, 0, 0, 1, 0, 0, 0, 1]),
    "Slerp: times has 3 elements but rotations has 2; give both the same number of elements",
  );
  assert.equal(mismatch.code, "length-mismatch");
  rangeError(
    () => new Slerp([0, 1], [0, 0, 0, 0, 0, 0, 0, 1]),
    "Slerp: element 0: quaternion has zero length; give a non-zero quaternion (it is normalised)",
  );
  typeError(
    () => new Slerp("0, 1", [0, 0, 0, 1, 0, 0, 0, 1]),
    "Slerp: times must be an array of numbers, got a string",
  );
  const slerp = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  rangeError(() => slerp.at(1.5), "Slerp.at: t = 1.5 is outside [0, 1]; give a value in that range");
  typeError(() => slerp.at("0.5"), "Slerp.at: t must be a number, got a string");
  const e = rangeError(
    () => slerp.sample([0, 2]),
    "Slerp.sample: element 1: t = 2 is outside [0, 1]; give a value in that range",
  );
  assert.equal(e.index, 1);
});

test("RotationSpline through Rotation objects and flat quaternions", () => {
  const spline = new RotationSpline([0, 1, 3], [rv([0, 0, 0]), rv([0, 0, 1]), rv([0.5, 0, 1])]);
  close(spline.at(1).toRotationVector(), [0, 0, 1], 1e-15);
  const w = spline.angularVelocity(0.5);
  assert.equal(w.length, 3);
  assert.ok(w[2] > 0.5);
  close(spline.angularAcceleration(0), [0, 0, 0], 1e-12);
  assert.equal(spline.sample(new Float64Array([0, 1.5, 3])).length, 12);
  assert.equal(spline.angularVelocities([0, 1.5, 3]).length, 9);
  const flat = new RotationSpline([0, 1], new Float64Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]));
  close(flat.at(0.5).toRotationVector(), [0, 0, Math.PI / 4], 1e-15);
  rangeError(() => flat.at(2), "RotationSpline.at: t = 2 is outside [0, 1]; give a value in that range");
  typeError(
    () => new RotationSpline([0], [0, 0, 0, 1]),
    "RotationSpline: 1 key is given; interpolation needs at least 2 keys",
  );
  typeError(
    () => new RotationSpline([0, 1], [{}, {}]),
    "RotationSpline: rotations[0] must be a Rotation, got an object",
  );
  // Issue 11, item 8: no broadcasting here either.
  typeError(
    () => new RotationSpline([0, 1], [rv([0, 0, 0]), rv([0, 0, 1]), rv([0, 0, 2])]),
    "RotationSpline: times has 2 elements but rotations has 3; give both the same number of elements",
  );
});

test("free() releases a track; a freed track is refused; freeing twice does nothing", () => {
  const slerp = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  slerp.free();
  slerp.free();
  const e = typeError(() => slerp.at(0.5), "Slerp.at: this Slerp was freed; use it only before calling free()");
  assert.equal(e.code, "freed");
  const spline = new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  spline[Symbol.dispose]();
  typeError(
    () => spline.angularVelocity(0.5),
    "RotationSpline.angularVelocity: this RotationSpline was freed; use it only before calling free()",
  );
  typeError(() => Slerp.prototype.at.call(spline, 0.5), "Slerp.at: called on a RotationSpline, not on a Slerp");
});

test("issue 13: a spline through equal keys does not move (angular velocity exactly 0)", () => {
  const a = rv([0.3, -1.2, 0.7]);
  const spline = new RotationSpline([0, 1, 2.5, 3], [a, a, a, a]);
  for (const t of [0, 0.25, 1, 1.7, 3]) {
    assert.deepEqual(spline.angularVelocity(t), [0, 0, 0]);
    assert.deepEqual(spline.angularAcceleration(t), [0, 0, 0]);
    assert.equal(spline.at(t).angleTo(a), 0);
  }
});
