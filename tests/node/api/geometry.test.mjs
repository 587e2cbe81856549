// Swing-twist, look-at, rotation groups and reduce (js/src/geometry.ts and
// their thin methods in js/src/rotation.ts): each the core's result, look-at
// as three.js points a camera (and a glTF/Unity object), groups and reduce
// as scipy, bad input a typed error.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import * as THREE from "three";
import { Rotation } from "../../../pkg/dist/node.js";
import { close, rangeError, typeError } from "./common.mjs";

const fixture = (name) => JSON.parse(readFileSync(new URL(`../../fixtures/${name}`, import.meta.url), "utf8"));

/** A deterministic stream of numbers in [0, 1) (a small LCG: the tests need no quality). */
function stream(seed) {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 4294967296;
  };
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const unit = (v) => {
  const n = Math.hypot(...v);
  return v.map((x) => x / n);
};

test("swingTwist: r = swing · twist, twist about the axis, swing perpendicular to it", () => {
  const next = stream(13);
  for (let i = 0; i < 200; i++) {
    const r = Rotation.random(i);
    const axis = [next() - 0.5, next() - 0.5, next() - 0.5].map((x) => x * 10 ** Math.floor(6 * next() - 3));
    const { swing, twist, twistAngle } = r.swingTwist(axis);
    assert.ok(swing instanceof Rotation && twist instanceof Rotation);
    assert.ok(swing.compose(twist).angleTo(r) < 2e-15, `case ${i}`);
    const n = unit(axis);
    const t = twist.toQuaternion(), s = swing.toQuaternion();
    assert.ok(Math.abs(dot([s.x, s.y, s.z], n)) < 5e-16, `case ${i}: swing not perpendicular`);
    const along = dot([t.x, t.y, t.z], n);
    close([t.x, t.y, t.z], n.map((c) => along * c), 5e-16);
    assert.ok(twistAngle >= -Math.PI && twistAngle <= Math.PI); // −f64(π) is inside (−π, π]
    assert.ok(Rotation.fromAxisAngle(axis, twistAngle).angleTo(twist) < 2e-15, `case ${i}: twistAngle`);
  }
  // The axis may be an {x, y, z} object (a three.js Vector3) or a typed array.
  const r = Rotation.fromEuler("ZYX", [40, 20, 0], { degrees: true });
  const a = r.swingTwist([0, 0, 1]);
  const b = r.swingTwist(new THREE.Vector3(0, 0, 1));
  const c = r.swingTwist(new Float64Array([0, 0, 3]));
  assert.ok(b.swing.equals(a.swing, 0) && b.twist.equals(a.twist, 0));
  assert.equal(b.twistAngle, a.twistAngle);
  // (Another length rounds t = v·a/|a| differently, in the last bit at most.)
  assert.ok(c.swing.equals(a.swing, 1e-15) && c.twist.equals(a.twist, 1e-15));
  assert.ok(Math.abs(c.twistAngle - a.twistAngle) < 1e-15);
  assert.ok(Math.abs(a.twistAngle - (40 * Math.PI) / 180) < 1e-6);
  assert.ok(a.swing.compose(a.twist).equals(r, 1e-15));
});

test("swingTwist: exact at perpendicular and parallel axes and at half turns", () => {
  // The rotation's axis perpendicular to the axis: the twist is exactly the identity.
  for (const [axis, about, angle] of [
    [[0, 0, 1], [1, 2, 0], 0.7],
    [[1, 0, 0], [0, -0.5, 0.7], Math.PI],
    [[0, -4, 0], [3, 0, 1], 3],
    [[1, 1, 0], [1, -1, 5], 1e-12],
  ]) {
    const r = Rotation.fromAxisAngle(about, angle);
    const { swing, twist, twistAngle } = r.swingTwist(axis);
    assert.deepEqual(twist.toQuaternionArray(), [0, 0, 0, 1]);
    assert.equal(twistAngle, 0);
    assert.ok(Object.is(twistAngle, 0), "+0, not -0");
    assert.deepEqual(swing.toQuaternionArray(), r.toQuaternionArray());
  }
  // About the axis itself: the swing is the identity, the twist the rotation, its angle signed.
  const r = Rotation.fromRotationVector([0, 0, 0.3]);
  const up = r.swingTwist([0, 0, 1]);
  assert.deepEqual(up.swing.toQuaternionArray(), [0, 0, 0, 1]);
  assert.ok(up.twist.equals(r, 0));
  assert.ok(Math.abs(up.twistAngle - 0.3) < 1e-16);
  const down = r.swingTwist([0, 0, -1]);
  assert.deepEqual(down.swing.toQuaternionArray(), [0, 0, 0, 1]);
  assert.ok(Math.abs(down.twistAngle + 0.3) < 1e-16);
  // An exact half turn (w = 0) about the axis: twist angle +π from either direction.
  const half = Rotation.fromQuaternion({ w: 0, x: 0, y: 1, z: 0 });
  for (const axis of [[0, 1, 0], [0, -2, 0]]) {
    const st = half.swingTwist(axis);
    assert.equal(st.twistAngle, Math.PI);
    assert.deepEqual(st.swing.toQuaternionArray(), [0, 0, 0, 1]);
    assert.ok(st.twist.equals(half, 0));
  }
  // fromAxisAngle(…, π) has w = cos(π/2) ≈ 6.1e-17, not 0: just under a half turn, so
  // about −y its twist angle is −f64(π) (inside (−π, π]: f64(π) is below π).
  const almost = Rotation.fromAxisAngle([0, 1, 0], Math.PI);
  assert.equal(almost.swingTwist([0, 1, 0]).twistAngle, Math.PI);
  assert.equal(almost.swingTwist([0, -2, 0]).twistAngle, -Math.PI);
  // The identity: both parts the identity.
  const id = Rotation.identity().swingTwist([1, 2, 3]);
  assert.deepEqual([id.swing.toQuaternionArray(), id.twist.toQuaternionArray(), id.twistAngle], [[0, 0, 0, 1], [0, 0, 0, 1], 0]);
});

test("swingTwist: axes of any length, subnormal parts (cases the fuzzer found)", () => {
  // w and v·n both subnormal: the twist is still a unit quaternion; an axis of 1e-314
  // gives the same decomposition as the unit axis (v·a does not underflow).
  const r = Rotation.fromQuaternion({ w: 2.860996e-317, x: 5.0172468479752e-310, y: -0.99999999995, z: 9.9999999995e-6 });
  const unitAxis = r.swingTwist([1, 0, 0]);
  for (const axis of [[1.3530453843e-314, 0, 0], [5e-324, 0, 0], [1e308, 0, 0], [-3, 0, 0]]) {
    const st = r.swingTwist(axis);
    for (const part of [st.swing, st.twist]) {
      const { w, x, y, z } = part.toQuaternion();
      assert.ok(Math.abs(Math.hypot(w, x, y, z) - 1) <= 4.5e-16, `${axis}: ${[w, x, y, z]}`);
    }
    const sign = Math.sign(axis[0]);
    assert.ok(st.twist.angleTo(unitAxis.twist) <= 1e-15, `${axis}`);
    assert.ok(Math.abs(st.twistAngle - sign * unitAxis.twistAngle) <= 1e-15, `${axis}: ${st.twistAngle}`);
    assert.ok(st.swing.compose(st.twist).angleTo(r) <= 2e-15);
  }
  // The twist about x: w/x of the input (w has only 22 bits).
  assert.ok(Math.abs(unitAxis.twist.w / (2.860996e-317 / 5.0172468479752e-310) - 1) < 1e-6);
});

test("swingTwist: the accuracy fixture, within 2e-15 rad through the JS API", () => {
  // The fixture's exact answers (double-double, rounded to f64 here: that rounding is
  // below 1.2e-16 rad) against the object API at every category.
  const { cases } = fixture("swing_twist.json");
  const worst = {};
  for (const c of cases) {
    const [w, x, y, z] = c.quaternion;
    const st = Rotation.fromQuaternion({ w, x, y, z }).swingTwist(c.axis);
    const exact = (hi, lo) => Rotation.fromQuaternion({ w: hi[0] + lo[0], x: hi[1] + lo[1], y: hi[2] + lo[2], z: hi[3] + lo[3] });
    const errors = [
      st.swing.angleTo(exact(c.swing_hi, c.swing_lo)),
      st.twist.angleTo(exact(c.twist_hi, c.twist_lo)),
      Math.abs(st.twistAngle - c.twist_angle),
    ];
    worst[c.category] = Math.max(worst[c.category] ?? 0, ...errors);
    assert.ok(Math.max(...errors) <= 2e-15, `${c.category} ${c.quaternion} ${c.axis}: ${errors}`);
  }
  for (const category of ["perpendicular", "parallel", "near_perpendicular", "near_parallel", "half_turn", "extreme", "random"]) {
    assert.ok(category in worst, category);
  }
});

test("swingTwist: bad input", () => {
  const r = Rotation.fromRotationVector([0.1, 0.2, 0.3]);
  rangeError(() => r.swingTwist([0, 0, 0]), "swingTwist: axis has zero length; give a non-zero axis (it is normalised)");
  rangeError(() => r.swingTwist([0, NaN, 1]), "swingTwist: axis[1] is NaN; every number must be finite");
  rangeError(() => r.swingTwist({ x: Infinity, y: 0, z: 0 }), "swingTwist: axis[0] is Infinity; every number must be finite");
  typeError(() => r.swingTwist([0, 1]), "swingTwist: axis needs 3 numbers, got 2");
  typeError(() => r.swingTwist("z"), "swingTwist: axis must be an array of 3 numbers or an object {x, y, z}, got a string");
  typeError(() => r.swingTwist(), "swingTwist: axis must be an array of 3 numbers or an object {x, y, z}, got undefined");
  typeError(() => r.swingTwist({ x: 1, y: 0 }), "swingTwist: axis.z must be a number, got undefined");
  typeError(() => Rotation.prototype.swingTwist.call({}, [0, 0, 1]), "swingTwist: called on an object, not on a Rotation");
});

/** three.js's camera (−z forward) pointed from `eye` at `target`, its quaternion as a Rotation. */
function threeCamera(eye, target, up) {
  const camera = new THREE.PerspectiveCamera();
  camera.up.set(...up);
  camera.position.set(...eye);
  camera.lookAt(...target);
  return Rotation.fromQuaternion(camera.quaternion);
}

/** three.js's Object3D (a mesh: +z forward, as glTF) pointed from `eye` at `target`. */
function threeObject(eye, target, up) {
  const object = new THREE.Object3D();
  object.up.set(...up);
  object.position.set(...eye);
  object.lookAt(...target);
  return Rotation.fromQuaternion(object.quaternion);
}

test("lookAt: the three.js camera (Object3D.lookAt, Matrix4.lookAt) and a glTF / Unity object", () => {
  const next = stream(7);
  const random = () => [4 * next() - 2, 4 * next() - 2, 4 * next() - 2];
  let worstCamera = 0, worstObject = 0, worstMatrix = 0;
  for (let i = 0; i < 300; i++) {
    const eye = random(), target = random();
    const up = i % 3 === 0 ? [0, 1, 0] : random();
    const forward = target.map((t, k) => t - eye[k]);
    // Well-conditioned cases: forward and up at least 0.1 rad from parallel.
    const sine = Math.hypot(...new THREE.Vector3(...forward).cross(new THREE.Vector3(...up)).toArray()) / Math.hypot(...forward) / Math.hypot(...up);
    if (sine < 0.1) continue;
    const camera = Rotation.lookAt(forward, up);
    worstCamera = Math.max(worstCamera, camera.angleTo(threeCamera(eye, target, up)));
    const m = new THREE.Matrix4().lookAt(new THREE.Vector3(...eye), new THREE.Vector3(...target), new THREE.Vector3(...up));
    worstMatrix = Math.max(worstMatrix, camera.angleTo(Rotation.fromQuaternion(new THREE.Quaternion().setFromRotationMatrix(m))));
    // Object3D.lookAt for anything but a camera or light turns its +z towards the target.
    const object = Rotation.lookAt(forward, up, { forwardAxis: "+z" });
    worstObject = Math.max(worstObject, object.angleTo(threeObject(eye, target, up)));
    // And the frame itself: the forward axis onto forward, the up axis leaning towards up.
    close(camera.apply([0, 0, -1]), unit(forward), 1e-15);
    close(object.apply([0, 0, 1]), unit(forward), 1e-15);
    assert.ok(dot(camera.apply([0, 1, 0]), up) > 0);
    assert.ok(Math.abs(dot(camera.apply([0, 1, 0]), forward)) < 1e-15 * Math.hypot(...forward));
  }
  // three.js builds the same frame in f64 (measured: 5.1e-16 rad at worst); the budget.
  assert.ok(worstCamera < 2e-15, `camera ${worstCamera}`);
  assert.ok(worstMatrix < 2e-15, `Matrix4.lookAt ${worstMatrix}`);
  assert.ok(worstObject < 2e-15, `Object3D ${worstObject}`);
});

test("lookAt: README's three.js camera and glTF / Unity examples", () => {
  // A camera at `eye` looking at `target`: the quaternion three.js's camera.lookAt sets.
  const eye = [0, 2, 5], target = [0, 0, 0];
  const r = Rotation.lookAt([target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]], [0, 1, 0]);
  const camera = new THREE.PerspectiveCamera();
  camera.quaternion.copy(r); // a Rotation has x, y, z, w: three.js copies it as a quaternion
  const reference = new THREE.PerspectiveCamera();
  reference.position.set(...eye);
  reference.lookAt(...target);
  assert.ok(Rotation.fromQuaternion(camera.quaternion).angleTo(Rotation.fromQuaternion(reference.quaternion)) < 1e-15);
  // Vector3 arguments (three.js's camera.up is one).
  const fromVectors = Rotation.lookAt(new THREE.Vector3(0, -2, -5), reference.up);
  assert.ok(fromVectors.equals(r, 0));
  // A glTF / Unity object looks along +z: exact for axis-aligned input.
  const gltf = Rotation.lookAt([1, 0, 0], [0, 1, 0], { forwardAxis: "+z" });
  assert.deepEqual(gltf.apply([0, 0, 1]), [1, 0, 0]);
  assert.deepEqual(gltf.apply([0, 1, 0]), [0, 1, 0]);
  // The defaults are the three.js camera: -z forward, +y up (identity for the default view).
  assert.deepEqual(Rotation.lookAt([0, 0, -1], [0, 1, 0]).toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.lookAt([0, 0, -7], [0, 3, 0], { forwardAxis: "-z", upAxis: "+y" }).toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.lookAt([0, 0, 1], [0, 1, 0], { forwardAxis: "+z" }).toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.lookAt([1, 0, 0], [0, 0, 1], { forwardAxis: "+x", upAxis: "+z" }).toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.lookAt([0, 0, -1], [0, 1, 0], {}).toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(Rotation.lookAt([0, 0, -1], [0, 1, 0], null).toQuaternionArray(), [0, 0, 0, 1]);
  // Every pair of body axes on different letters: forward axis onto forward exactly.
  const names = ["+x", "-x", "+y", "-y", "+z", "-z"];
  const vector = (name) => [0, 1, 2].map((k) => (k === "xyz".indexOf(name[1]) ? (name[0] === "+" ? 1 : -1) : 0));
  for (const forwardAxis of names) {
    for (const upAxis of names) {
      if (forwardAxis[1] === upAxis[1]) continue;
      const q = Rotation.lookAt([0.3, -0.4, 1.2], [0, 1, 0.2], { forwardAxis, upAxis });
      close(q.apply(vector(forwardAxis)), unit([0.3, -0.4, 1.2]), 1e-15);
      assert.ok(dot(q.apply(vector(upAxis)), [0, 1, 0.2]) > 0);
    }
  }
});

test("lookAt: bad input", () => {
  const F = "lookAt: ";
  rangeError(
    () => Rotation.lookAt([0, 1, 0], [0, 2, 0]),
    `${F}forward and up are parallel (the angle between them is 0 rad); give an up direction that is not along forward`,
  );
  rangeError(
    () => Rotation.lookAt([0, -1, 0], [0, 2, 0]),
    `${F}forward and up are opposite (the angle between them is 3.141592653589793 rad); give an up direction that is not along forward`,
  );
  rangeError(() => Rotation.lookAt([0, 0, 0], [0, 1, 0]), `${F}forward has zero length; give a non-zero forward (it is normalised)`);
  rangeError(() => Rotation.lookAt([0, 0, -1], [0, 0, 0]), `${F}up has zero length; give a non-zero up (it is normalised)`);
  rangeError(() => Rotation.lookAt([0, NaN, -1], [0, 1, 0]), `${F}forward[1] is NaN; every number must be finite`);
  rangeError(() => Rotation.lookAt([0, 0, -1], [0, 1, -Infinity]), `${F}up[2] is -Infinity; every number must be finite`);
  typeError(() => Rotation.lookAt([0, 0], [0, 1, 0]), `${F}forward needs 3 numbers, got 2`);
  typeError(() => Rotation.lookAt([0, 0, -1]), `${F}up must be an array of 3 numbers or an object {x, y, z}, got undefined`);
  typeError(() => Rotation.lookAt([0, 0, -1], "up"), `${F}up must be an array of 3 numbers or an object {x, y, z}, got a string`);
  typeError(
    () => Rotation.lookAt([0, 0, -1], [0, 1, 0], { forwardAxis: "z" }),
    `${F}forwardAxis "z" is not known; use "+x", "-x", "+y", "-y", "+z" or "-z"`,
  );
  typeError(
    () => Rotation.lookAt([0, 0, -1], [0, 1, 0], { upAxis: "Y" }),
    `${F}upAxis "Y" is not known; use "+x", "-x", "+y", "-y", "+z" or "-z"`,
  );
  typeError(
    () => Rotation.lookAt([0, 0, -1], [0, 1, 0], { upAxis: "+z" }),
    `${F}forwardAxis "-z" and upAxis "+z" lie along the same axis; give two different axes, such as "-z" and "+y"`,
  );
  typeError(
    () => Rotation.lookAt([0, 0, -1], [0, 1, 0], { forwardAxis: "+y" }),
    `${F}forwardAxis "+y" and upAxis "+y" lie along the same axis; give two different axes, such as "-z" and "+y"`,
  );
  typeError(() => Rotation.lookAt([0, 0, -1], [0, 1, 0], { forwardAxis: 3 }), `${F}options.forwardAxis must be a string, got the number 3`);
  typeError(
    () => Rotation.lookAt([0, 0, -1], [0, 1, 0], { forward: "+z" }),
    `${F}unknown option "forward"; the options here are forwardAxis, upAxis`,
  );
  typeError(() => Rotation.lookAt([0, 0, -1], [0, 1, 0], "+z"), `${F}options must be an object such as { degrees: true }, got a string`);
  // A cached name is still checked against the other axis.
  Rotation.lookAt([1, 0, 0], [0, 1, 0], { forwardAxis: "+z" });
  typeError(
    () => Rotation.lookAt([1, 0, 0], [0, 1, 0], { forwardAxis: "+z", upAxis: "-z" }),
    `${F}forwardAxis "+z" and upAxis "-z" lie along the same axis; give two different axes, such as "-z" and "+y"`,
  );
});

test("rotationGroup: scipy's create_group, element by element, as Rotations", () => {
  const { groups } = fixture("groups.json");
  for (const { group, axis, quaternions } of groups) {
    const ours = Rotation.rotationGroup(group, axis);
    assert.ok(Array.isArray(ours));
    assert.equal(ours.length, quaternions.length, group);
    for (let i = 0; i < ours.length; i++) {
      assert.ok(ours[i] instanceof Rotation);
      const [x, y, z, w] = quaternions[i];
      // scipy does not make w ≥ 0; q and −q are one rotation.
      assert.ok(ours[i].angleTo(Rotation.fromQuaternion({ w, x, y, z })) < 1e-15, `${group} ${axis} ${i}`);
    }
    // Lower-case axis names too, as scipy.
    const lower = Rotation.rotationGroup(group, axis.toLowerCase());
    assert.ok(lower.every((r, i) => r.equals(ours[i], 0)));
  }
  // The default axis is Z; I, O, T ignore it.
  const d6 = Rotation.rotationGroup("D6");
  assert.ok(d6.every((r, i) => r.equals(Rotation.rotationGroup("D6", "Z")[i], 0)));
  assert.equal(Rotation.rotationGroup("I").length, 60);
  assert.equal(Rotation.rotationGroup("O", "X").length, 24);
  assert.equal(Rotation.rotationGroup("T").length, 12);
  assert.equal(Rotation.rotationGroup("C1").length, 1);
  assert.equal(Rotation.rotationGroup("D100").length, 200);
  // README's example: C4 about x, element 1 is a quarter turn.
  const { axis, angle } = Rotation.rotationGroup("C4", "X")[1].toAxisAngle();
  assert.deepEqual(axis, [1, 0, 0]);
  assert.ok(Math.abs(angle - Math.PI / 2) < 1e-16);
  // Exact components where they are 0, ±½, ±1.
  assert.deepEqual(Rotation.rotationGroup("T")[4].toQuaternionArray().map(Math.abs), [0.5, 0.5, 0.5, 0.5]);
});

test("rotationGroup: bad input", () => {
  const F = "rotationGroup: ";
  typeError(() => Rotation.rotationGroup("Q"), `${F}unknown group "Q"; use "I", "O", "T", "D<n>" or "C<n>" with a whole n >= 1, such as "D6"`);
  typeError(() => Rotation.rotationGroup("d6"), `${F}unknown group "d6"; use "I", "O", "T", "D<n>" or "C<n>" with a whole n >= 1, such as "D6"`);
  typeError(() => Rotation.rotationGroup(""), `${F}unknown group ""; use "I", "O", "T", "D<n>" or "C<n>" with a whole n >= 1, such as "D6"`);
  for (const name of ["D0", "C1.5", "C-3", "D16777217"]) {
    rangeError(() => Rotation.rotationGroup(name), `${F}group "${name}": n must be a whole number from 1 to 16777216, such as "D6"`);
  }
  typeError(() => Rotation.rotationGroup(6), `${F}group must be a string such as "O" or "D6", got the number 6`);
  typeError(() => Rotation.rotationGroup(), `${F}group must be a string such as "O" or "D6", got undefined`);
  typeError(() => Rotation.rotationGroup("D6", 2), `${F}axis must be a string "X", "Y" or "Z", got the number 2`);
  typeError(() => Rotation.rotationGroup("D6", "W"), `${F}axis "W" is not known; use "X", "Y" or "Z" (the default; lower case too)`);
  // The axis is checked for I, O, T too (it is ignored, not unread).
  typeError(() => Rotation.rotationGroup("O", "+z"), `${F}axis "+z" is not known; use "X", "Y" or "Z" (the default; lower case too)`);
  // A cached name stays good, a bad one stays bad.
  assert.equal(Rotation.rotationGroup("D6").length, 12);
  rangeError(() => Rotation.rotationGroup("D0"), `${F}group "D0": n must be a whole number from 1 to 16777216, such as "D6"`);
});

test("reduce: scipy's reduce, by Rotations or flat numbers", () => {
  const cube = Rotation.rotationGroup("O");
  // README's example: 100° about z reduced by the cube's symmetry is 10°.
  const r = Rotation.fromAxisAngle([0, 0, 1], 100, { degrees: true });
  const reduced = r.reduce(cube);
  assert.ok(reduced instanceof Rotation);
  assert.ok(Math.abs(reduced.toAxisAngle({ degrees: true }).angle - 10) < 1e-12);
  // Flat x, y, z, w numbers, as an array or a typed array.
  const flat = cube.flatMap((q) => q.toQuaternionArray());
  assert.ok(r.reduce(flat).equals(reduced, 0));
  assert.ok(r.reduce(new Float64Array(flat)).equals(reduced, 0));
  // A side left out (undefined or null) is the identity alone.
  assert.ok(r.reduce().equals(r, 0));
  assert.ok(r.reduce(undefined, undefined).equals(r, 0));
  assert.ok(r.reduce(null, cube).equals(r.reduce(undefined, cube), 0));
  // scipy's cases: left, right or both, about X, Y, Z.
  const { reduce } = fixture("groups.json");
  for (const c of reduce) {
    const left = c.left === null ? undefined : Rotation.rotationGroup(c.left, c.axis);
    const right = c.right === null ? undefined : Rotation.rotationGroup(c.right, c.axis);
    const [x, y, z, w] = c.rotation;
    const ours = Rotation.fromQuaternion({ w, x, y, z }).reduce(left, right);
    const [rx, ry, rz, rw] = c.reduced;
    const theirs = Rotation.fromQuaternion({ w: rw, x: rx, y: ry, z: rz });
    const size = (q) => q.angleTo(Rotation.identity());
    assert.ok(Math.abs(size(ours) - size(theirs)) < 1e-14, `${c.left} ${c.right} ${c.axis}`);
    // The result is one of the candidates left[i] · r · right[j] (to the last bit: the
    // core normalises the sides it is given again).
    const ls = left ?? [Rotation.identity()], rs = right ?? [Rotation.identity()];
    const base = Rotation.fromQuaternion({ w, x, y, z });
    assert.ok(ls.some((a) => rs.some((b) => a.compose(base).compose(b).equals(ours, 1e-15))));
  }
  // Ties go to the first candidate: π/4 about z by C4 stays itself (not −π/4).
  const eighth = Rotation.fromAxisAngle([0, 0, 1], Math.PI / 4);
  assert.ok(eighth.reduce(Rotation.rotationGroup("C4")).equals(eighth, 0));
});

test("reduce: bad input", () => {
  const F = "reduce: ";
  const r = Rotation.fromRotationVector([0.1, 0.2, 0.3]);
  typeError(() => r.reduce([]), `${F}left is empty; give at least one rotation, or leave it out for the identity`);
  typeError(() => r.reduce(undefined, new Float64Array(0)), `${F}right is empty; give at least one rotation, or leave it out for the identity`);
  typeError(() => r.reduce([1, 2, 3]), `${F}left has 3 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)`);
  typeError(() => r.reduce("O"), `${F}left must be an array of Rotation objects or of numbers (x,y,z,w per rotation), got a string`);
  typeError(
    () => r.reduce(undefined, Rotation.rotationGroup("O")[0]),
    `${F}right must be an array of Rotation objects or of numbers (x,y,z,w per rotation), got an object`,
  );
  rangeError(
    () => r.reduce(undefined, [0, 0, 0, 1, 0, 0, 0, 0]),
    `${F}element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)`,
  );
  typeError(() => Rotation.prototype.reduce.call(null), `${F}called on null, not on a Rotation`);
});
