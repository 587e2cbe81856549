// angularVelocities (js/src/velocities.ts): one angular velocity per interval
// between recorded orientation samples, world or body frame.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Rotation, angularVelocities } from "../../../pkg/dist/node.js";
import { close, rangeError, typeError } from "./common.mjs";

const S = Math.SQRT1_2;

test("angularVelocities: one velocity per interval, the short way, world or body", () => {
  // 90° about z in 0.5 s, then back to the identity (given negated) in 1 s.
  const w = angularVelocities([0, 0, 0, 1, 0, 0, S, S, 0, 0, 0, -1], [0, 0.5, 1.5]);
  assert.ok(w instanceof Float64Array);
  assert.equal(w.length, 6);
  close(w, [0, 0, Math.PI, 0, 0, -Math.PI / 2], 1e-15);
  assert.deepEqual(Array.from(angularVelocities(new Float64Array([0, 0, 0, 1, 0, 0, S, S, 0, 0, 0, -1]), new Float64Array([0, 0.5, 1.5]))), Array.from(w));
  assert.deepEqual(Array.from(angularVelocities(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1]), [0, 1])), [0, 0, 0]);
  // Yawed 90° about z, then turned 90° about the body's own x axis in 1 s.
  const yaw = Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2);
  const turned = yaw.compose(Rotation.fromAxisAngle([1, 0, 0], Math.PI / 2));
  close(angularVelocities([yaw, turned], [0, 1], { frame: "body" }), [Math.PI / 2, 0, 0], 1e-15);
  close(angularVelocities([yaw, turned], [0, 1], { frame: "world" }), [0, Math.PI / 2, 0], 1e-15);
  close(angularVelocities([yaw, turned], [0, 1]), [0, Math.PI / 2, 0], 1e-15);
  close(angularVelocities([yaw, turned], [0, 1], {}), [0, Math.PI / 2, 0], 1e-15);
  // {x, y, z, w} objects (a three.js Quaternion) and [x, y, z, w] arrays.
  const objects = [yaw, turned].map((r) => ({ x: r.x, y: r.y, z: r.z, w: r.w }));
  assert.deepEqual(angularVelocities(objects, [0, 1]), angularVelocities([yaw, turned], [0, 1]));
  const arrays = [yaw, turned].map((r) => r.toQuaternionArray());
  assert.deepEqual(angularVelocities(arrays, [0, 1], { frame: "body" }), angularVelocities([yaw, turned], [0, 1], { frame: "body" }));
  // Sign flips and norms change nothing; equal samples give exactly 0.
  const q = turned.toQuaternionArray();
  assert.deepEqual(angularVelocities([...q, ...q.map((c) => -(2 ** -600) * c)], [0, 1]), new Float64Array([0, 0, 0]));
  // The step reproduces the next sample.
  const a = Rotation.random(1), b = Rotation.random(2);
  const v = angularVelocities([a, b], [0, 0.25]);
  const step = Rotation.fromRotationVector(Array.from(v, (c) => c * 0.25));
  assert.ok(step.compose(a).angleTo(b) < 2e-15);
});

test("angularVelocities: bad input gets typed errors", () => {
  const F = "angularVelocities";
  const q = [0, 0, 0, 1, 0, 0, S, S, 0, 0, 0, 1];
  let e = rangeError(() => angularVelocities(q, [0, 1, 1]), `${F}: times[2] = 1 is not after times[1] = 1; times must be strictly increasing`);
  assert.equal(e.code, "not-increasing");
  rangeError(() => angularVelocities(q, [0, 2, 1]), `${F}: times[2] = 1 is not after times[1] = 2; times must be strictly increasing`);
  rangeError(() => angularVelocities(q, [0, NaN, 1]), `${F}: times[1] is NaN; every number must be finite`);
  rangeError(() => angularVelocities([0, 0, 0, Infinity, 0, 0, 0, 1], [0, 1]), `${F}: quaternions[0].w is Infinity; every number must be finite`);
  e = rangeError(() => angularVelocities([0, 0, 0, 1, 0, 0, 0, 0], [0, 1]), `${F}: element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)`);
  assert.equal(e.index, 1);
  rangeError(() => angularVelocities(q.slice(0, 8), [-1e308, 1e308]), `${F}: time step overflows a 64-bit float (above 1.8e308); give smaller numbers`);
  e = typeError(() => angularVelocities(q, [0, 1]), `${F}: times has 2 elements but quaternions has 3; give both the same number of elements`);
  assert.equal(e.code, "length-mismatch");
  e = typeError(() => angularVelocities([0, 0, 0, 1], [0]), `${F}: 1 sample is given; angular velocities need at least 2 samples (one step)`);
  assert.equal(e.code, "too-few-samples");
  typeError(() => angularVelocities([], []), `${F}: 0 samples are given; angular velocities need at least 2 samples (one step)`);
  typeError(() => angularVelocities([0, 0, 0, 1, 0], [0, 1]), `${F}: quaternions has 5 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)`);
  typeError(
    () => angularVelocities("q", [0, 1]),
    `${F}: quaternions must be a Float64Array or an array of numbers (x, y, z, w per sample), or an array of Rotations, {x, y, z, w} objects or [x, y, z, w] arrays, got a string`,
  );
  typeError(() => angularVelocities([[0, 0, 0, 1], "x"], [0, 1]), `${F}: quaternions[1] must be a Rotation, an object {x, y, z, w} or an array [x, y, z, w], got a string`);
  typeError(() => angularVelocities([{ x: 0, y: 0, z: 0 }, [0, 0, 0, 1]], [0, 1]), `${F}: quaternions[0].w must be a number, got undefined`);
  typeError(() => angularVelocities([[0, 0, 0, 1], [0, 0, 1]], [0, 1]), `${F}: quaternions[1] needs 4 numbers, got 3`);
  typeError(() => angularVelocities(q, 3), `${F}: times must be a Float64Array or an array of numbers (one time per sample), got the number 3`);
  e = typeError(() => angularVelocities(q, [0, 1, 2], { frame: "space" }), `${F}: frame "space" is not known; use "world" (the default) or "body"`);
  typeError(() => angularVelocities(q, [0, 1, 2], { frame: 1 }), `${F}: options.frame must be a string, got the number 1`);
  typeError(() => angularVelocities(q, [0, 1, 2], { fram: "body" }), `${F}: unknown option "fram"; the options here are frame`);
});
