// Rigid transforms (js/src/rigid.ts): every method of RigidTransform, against
// three.js (Matrix4.compose/decompose, Vector3.applyMatrix4, Object3D), gl-matrix
// (quat2, mat4) and a ROS pose (position + orientation x, y, z, w) as an app would
// use them; every bad input with its class, code and message start.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Matrix4, Object3D, Quaternion, Vector3 } from "three";
import { mat4, quat2 } from "gl-matrix";
import { RigidTransform, Rotation } from "../../../pkg/dist/node.js";
import { close } from "./common.mjs";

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
const typeFails = (f, code, prefix) => fails(f, TypeError, code, prefix);
const rangeFails = (f, code, prefix) => fails(f, RangeError, code, prefix);

const R = Rotation.fromRotationVector([0.3, -1.1, 2.0]);
const T = [1.5, -2, 0.25];
const sample = RigidTransform.fromComponents(T, R);
const other = RigidTransform.fromComponents([-3, 0.5, 4], Rotation.fromRotationVector([-0.7, 0.2, 0.4]));

/** The 4×4 row-major product a · b. */
function product(a, b) {
  const out = new Array(16).fill(0);
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) for (let k = 0; k < 4; k++) out[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return out;
}

test("identity, fromRotation, fromTranslation, fromComponents; the rotation and translation views", () => {
  const id = RigidTransform.identity();
  assert.deepEqual(id.translation, [0, 0, 0]);
  assert.deepEqual(id.rotation.toQuaternionArray(), [0, 0, 0, 1]);
  assert.deepEqual(id.apply([1, 2, 3]), [1, 2, 3]);
  const turn = RigidTransform.fromRotation(R);
  assert.deepEqual(turn.translation, [0, 0, 0]);
  assert.ok(turn.rotation.equals(R, 0));
  // (By the rotation matrix, as the 4×4 matrix does: the quaternion formula of
  // Rotation.apply can differ in the last bit.)
  close(turn.apply([1, 2, 3]), R.apply([1, 2, 3]), 1e-15);
  const shift = RigidTransform.fromTranslation({ x: 1, y: 2, z: 3 });
  assert.deepEqual(shift.translation, [1, 2, 3]);
  assert.deepEqual(RigidTransform.fromTranslation(new Float64Array([1, 2, 3])).translation, [1, 2, 3]);
  assert.deepEqual(shift.apply([1, 1, 1]), [2, 3, 4]);
  assert.deepEqual(sample.translation, T);
  assert.ok(sample.rotation.equals(R, 0));
  assert.ok(sample.rotation instanceof Rotation);
  // The views are copies: changing one changes nothing.
  const t = sample.translation;
  t[0] = 99;
  assert.deepEqual(sample.translation, T);
  const { translation, rotation } = sample.toComponents();
  assert.deepEqual(translation, T);
  assert.ok(rotation.equals(R, 0));
  // Composition of the components: R first, then t.
  close(sample.apply([1, 0, 0]), R.apply([1, 0, 0]).map((v, k) => v + T[k]), 1e-15);
  // q and −q give the same transform, stored canonically.
  const q = R.toQuaternionArray();
  const negated = RigidTransform.fromComponents(T, Rotation.fromQuaternion(q.map((v) => -v)));
  assert.ok(negated.equals(sample, { rotationTolerance: 1e-15, translationTolerance: 0 }));
  assert.ok(negated.toJSON().rotation.w > 0, "canonical: w ≥ 0");
});

test("three.js Matrix4.compose(position, quaternion, scale 1) ↔ fromMatrix4 / toMatrix4 (column-major), decompose", () => {
  const q = R.toQuaternion();
  const m = new Matrix4().compose(new Vector3(...T), new Quaternion(q.x, q.y, q.z, q.w), new Vector3(1, 1, 1));
  const tf = RigidTransform.fromMatrix4(m.elements, { layout: "column-major" });
  assert.ok(tf.rotation.angleTo(R) < 5e-16, `${tf.rotation.angleTo(R)}`);
  assert.deepEqual(tf.translation, T);
  // A scale is removed, as Rotation.fromMatrix4 does.
  const scaled = new Matrix4().compose(new Vector3(...T), new Quaternion(q.x, q.y, q.z, q.w), new Vector3(2, 0.5, 3));
  const unscaled = RigidTransform.fromMatrix4(scaled.elements, { layout: "column-major" });
  assert.ok(unscaled.rotation.angleTo(R) < 5e-16);
  assert.deepEqual(unscaled.translation, T);
  // toMatrix4 column-major is what three.js composes, to rounding; decompose reads it back.
  const e = sample.toMatrix4({ layout: "column-major" });
  assert.ok(e instanceof Float64Array && e.length === 16);
  close(e, m.elements, 4e-16);
  const [p, dq, ds] = [new Vector3(), new Quaternion(), new Vector3()];
  new Matrix4().fromArray(e).decompose(p, dq, ds);
  close([p.x, p.y, p.z], T, 0);
  close([ds.x, ds.y, ds.z], [1, 1, 1], 4e-16);
  assert.ok(Rotation.fromQuaternion(dq).angleTo(R) < 1e-15);
  // Row-major (the default), rows, and the two layouts are transposes.
  const rowMajor = sample.toMatrix4();
  assert.deepEqual(Array.from(rowMajor), Array.from({ length: 16 }, (_, k) => e[4 * (k % 4) + Math.floor(k / 4)]));
  assert.deepEqual(Array.from(rowMajor.slice(12)), [0, 0, 0, 1]);
  const rows = [0, 1, 2, 3].map((r) => Array.from(rowMajor.slice(4 * r, 4 * r + 4)));
  assert.deepEqual(RigidTransform.fromMatrix4(rows).toJSON(), RigidTransform.fromMatrix4(rowMajor).toJSON());
  assert.deepEqual(RigidTransform.fromMatrix4(rowMajor, { layout: "row-major" }).translation, T);
  assert.ok(RigidTransform.fromMatrix4(rowMajor).equals(sample, { rotationTolerance: 5e-16, translationTolerance: 0 }));
});

test("apply agrees with three.js Vector3.applyMatrix4 and with Object3D.localToWorld", () => {
  const m = new Matrix4().fromArray(sample.toMatrix4({ layout: "column-major" }));
  for (const point of [[1, 0, 0], [0.5, -7, 3], [1e6, 2e-6, -3]]) {
    const v = new Vector3(...point).applyMatrix4(m);
    close(sample.apply(point), [v.x, v.y, v.z], 4e-16 * Math.max(1, ...point.map(Math.abs)));
    // A three.js Vector3 is a point too.
    assert.deepEqual(sample.apply(new Vector3(...point)), sample.apply(point));
  }
  // An Object3D's position and quaternion are a transform's components.
  const object = new Object3D();
  object.position.set(...T);
  object.quaternion.copy(R);
  object.updateMatrixWorld();
  const tf = RigidTransform.fromComponents(object.position, Rotation.fromQuaternion(object.quaternion));
  const world = object.localToWorld(new Vector3(1, 2, 3));
  close(tf.apply([1, 2, 3]), [world.x, world.y, world.z], 1e-15);
  // And back: the transform sets an Object3D.
  const target = new Object3D();
  target.position.set(...tf.translation);
  target.quaternion.copy(tf.rotation);
  target.updateMatrixWorld();
  close(target.matrixWorld.elements, tf.toMatrix4({ layout: "column-major" }), 1e-15);
});

test("gl-matrix quat2.fromRotationTranslation / getTranslation ↔ fromDualQuaternion / toDualQuaternion, mat4", () => {
  const q = R.toQuaternionArray();
  const dq = quat2.fromRotationTranslation(new Float64Array(8), q, T);
  const tf = RigidTransform.fromDualQuaternion(dq);
  assert.ok(tf.rotation.angleTo(R) < 5e-16);
  close(tf.translation, T, 4e-16 * 2);
  const out = sample.toDualQuaternion();
  assert.ok(out instanceof Float64Array && out.length === 8);
  close(out, dq, 4e-16);
  assert.ok(out[3] >= 0, "the real part's w ≥ 0");
  const t = quat2.getTranslation(new Float64Array(3), out);
  close(t, T, 1e-15);
  // gl-matrix's default Float32Array storage: as close as f32 allows.
  const single = quat2.fromRotationTranslation(quat2.create(), q, T);
  assert.ok(RigidTransform.fromDualQuaternion(single).rotation.angleTo(R) < 3e-7);
  // "wxyz": each part w first.
  const wxyz = sample.toDualQuaternion({ order: "wxyz" });
  assert.deepEqual(Array.from(wxyz), [out[3], out[0], out[1], out[2], out[7], out[4], out[5], out[6]]);
  assert.deepEqual(RigidTransform.fromDualQuaternion(wxyz, { order: "wxyz" }).toJSON(), RigidTransform.fromDualQuaternion(out).toJSON());
  assert.deepEqual(RigidTransform.fromDualQuaternion(out, { order: "xyzw" }).toJSON(), RigidTransform.fromDualQuaternion(out).toJSON());
  // A dual quaternion that is not unit is normalised (any non-zero scale).
  const twice = Array.from(out, (v) => 2 * v);
  assert.ok(RigidTransform.fromDualQuaternion(twice).equals(sample, { rotationTolerance: 1e-15, translationTolerance: 1e-15 }));
  // The sign does not matter: −dq is the same transform.
  assert.ok(RigidTransform.fromDualQuaternion(Array.from(out, (v) => -v)).equals(sample, { rotationTolerance: 1e-15, translationTolerance: 1e-15 }));
  // gl-matrix mat4.fromRotationTranslation: the column-major 4×4.
  const m = mat4.fromRotationTranslation(new Float64Array(16), q, T);
  close(sample.toMatrix4({ layout: "column-major" }), m, 4e-16);
  assert.ok(RigidTransform.fromMatrix4(m, { layout: "column-major" }).equals(sample, { rotationTolerance: 5e-16, translationTolerance: 0 }));
  // mat4.multiply(a, b) is compose: a · b.
  const ab = mat4.multiply(new Float64Array(16), sample.toMatrix4({ layout: "column-major" }), other.toMatrix4({ layout: "column-major" }));
  close(sample.compose(other).toMatrix4({ layout: "column-major" }), ab, 2e-15);
});

test("a ROS pose (position + orientation x, y, z, w) round trips", () => {
  const pose = { position: { x: 1.5, y: -2, z: 0.25 }, orientation: { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 } };
  const tf = RigidTransform.fromComponents(pose.position, Rotation.fromQuaternion(pose.orientation));
  const [x, y, z] = tf.translation;
  const [qx, qy, qz, qw] = tf.rotation.toQuaternionArray();
  assert.deepEqual({ position: { x, y, z }, orientation: { x: qx, y: qy, z: qz, w: qw } }, pose);
  // The 7 numbers of a "translation-quaternion" (x, y, z, qx, qy, qz, qw) as arrays.
  const flat = [1.5, -2, 0.25, 0, 0, Math.SQRT1_2, Math.SQRT1_2];
  const fromFlat = RigidTransform.fromComponents(flat.slice(0, 3), Rotation.fromQuaternion(flat.slice(3)));
  assert.deepEqual([...fromFlat.translation, ...fromFlat.rotation.toQuaternionArray()], flat);
  close(tf.apply([1, 0, 0]), [1.5, -1, 0.25], 1e-15);
});

test("fromExpCoords / toExpCoords: the SE(3) exponential and logarithm", () => {
  assert.deepEqual(RigidTransform.fromExpCoords([0, 0, 0, 1, 2, 3]).translation, [1, 2, 3]);
  assert.deepEqual(Array.from(RigidTransform.fromTranslation([1, 2, 3]).toExpCoords()), [0, 0, 0, 1, 2, 3]);
  const log = sample.toExpCoords();
  assert.ok(log instanceof Float64Array && log.length === 6);
  close(log.slice(0, 3), R.toRotationVector(), 1e-15);
  assert.ok(RigidTransform.fromExpCoords(log).equals(sample, { rotationTolerance: 1e-15, translationTolerance: 4e-15 }));
  // A screw about z by π/2 with pitch: the rotation vector, then V⁻¹ t.
  const screw = RigidTransform.fromExpCoords(new Float64Array([0, 0, Math.PI / 2, 0, 0, 1]));
  close(screw.translation, [0, 0, 1], 1e-16);
  close(screw.rotation.toRotationVector(), [0, 0, Math.PI / 2], 1e-15);
  // Near zero rotation: accurate, not 0/0.
  const tiny = RigidTransform.fromExpCoords([1e-12, 0, 0, 0, 1, 0]);
  close(tiny.translation, [0, 1, 5e-13], 1e-28);
  close(tiny.toExpCoords(), [1e-12, 0, 0, 0, 1, 0], 1e-27);
});

test("compose (other acts first), inverse, apply against the 4×4 matrix products", () => {
  const ab = sample.compose(other);
  close(ab.toMatrix4(), product(Array.from(sample.toMatrix4()), Array.from(other.toMatrix4())), 2e-15);
  close(ab.apply([1, 2, 3]), sample.apply(other.apply([1, 2, 3])), 4e-15);
  const inv = sample.inverse();
  assert.ok(sample.compose(inv).equals(RigidTransform.identity(), { rotationTolerance: 1e-15, translationTolerance: 1e-15 }));
  assert.ok(inv.compose(sample).equals(RigidTransform.identity(), { rotationTolerance: 1e-15, translationTolerance: 1e-15 }));
  close(inv.apply(sample.apply([4, 5, 6])), [4, 5, 6], 4e-15);
  assert.deepEqual(RigidTransform.fromTranslation([1, 2, 3]).inverse().translation, [-1, -2, -3]);
  // Composition reads like matrix products: turn · shift moves first.
  const turn = RigidTransform.fromRotation(Rotation.fromQuaternion([0, 0, 1, 1]));
  assert.deepEqual(turn.compose(RigidTransform.fromTranslation([1, 0, 0])).apply([1, 0, 0]), [0, 2, 0]);
  assert.deepEqual(RigidTransform.fromTranslation([1, 0, 0]).compose(turn).apply([1, 0, 0]), [1, 1, 0]);
});

test("pow and interpolate: along the screw; t outside [0, 1] extrapolates", () => {
  assert.deepEqual(RigidTransform.fromTranslation([2, 4, 6]).pow(0.5).translation, [1, 2, 3]);
  assert.ok(sample.pow(1).equals(sample, { rotationTolerance: 0, translationTolerance: 0 }));
  assert.ok(sample.pow(0).equals(RigidTransform.identity(), { rotationTolerance: 0, translationTolerance: 0 }));
  assert.ok(sample.pow(-1).equals(sample.inverse(), { rotationTolerance: 0, translationTolerance: 0 }));
  const half = sample.pow(0.5);
  assert.ok(half.compose(half).equals(sample, { rotationTolerance: 2e-15, translationTolerance: 4e-15 }));
  assert.ok(sample.pow(2).equals(sample.compose(sample), { rotationTolerance: 2e-15, translationTolerance: 8e-15 }));
  // The screw interpolation: half the turn, half the rise, about the screw axis.
  const a = RigidTransform.identity();
  const b = RigidTransform.fromComponents([0, 0, 2], Rotation.fromRotationVector([0, 0, Math.PI / 2]));
  const mid = a.interpolate(b, 0.5);
  close(mid.translation, [0, 0, 1], 1e-15);
  close(mid.rotation.toRotationVector(), [0, 0, Math.PI / 4], 1e-15);
  assert.ok(sample.interpolate(other, 0).equals(sample, { rotationTolerance: 1e-15, translationTolerance: 4e-15 }));
  assert.ok(sample.interpolate(other, 1).equals(other, { rotationTolerance: 1e-15, translationTolerance: 4e-15 }));
  // this · (this⁻¹ · other)ᵗ, extrapolating too.
  for (const t of [0.25, 0.7, 1.5, -0.5]) {
    const expected = sample.compose(sample.inverse().compose(other).pow(t));
    assert.ok(sample.interpolate(other, t).equals(expected, { rotationTolerance: 4e-15, translationTolerance: 2e-14 }), `t = ${t}`);
  }
});

test("equals: documented defaults 1e-12 rad and 1e-12, both tolerances, q ≡ −q", () => {
  const a = RigidTransform.fromTranslation([1, 0, 0]);
  assert.equal(a.equals(RigidTransform.fromTranslation([1, 1e-13, 0])), true);
  assert.equal(a.equals(RigidTransform.fromTranslation([1, 1e-9, 0])), false);
  assert.equal(a.equals(RigidTransform.fromTranslation([1, 1e-9, 0]), { translationTolerance: 1e-6 }), true);
  const turned = RigidTransform.fromComponents([1, 0, 0], Rotation.fromRotationVector([1e-9, 0, 0]));
  assert.equal(a.equals(turned), false);
  assert.equal(a.equals(turned, { rotationTolerance: 1e-8 }), true);
  assert.equal(a.equals(turned, { rotationTolerance: 1e-8, translationTolerance: 0 }), true);
  assert.equal(a.equals(a, undefined), true);
  assert.equal(a.equals(a, {}), true);
});

test("toJSON and toString", () => {
  const tf = RigidTransform.fromTranslation([1, 2.5, -3]);
  assert.equal(String(tf), "RigidTransform(translation=[1, 2.5, -3], rotation=Rotation(w=1, x=0, y=0, z=0))");
  assert.equal(JSON.stringify(tf), '{"translation":[1,2.5,-3],"rotation":{"w":1,"x":0,"y":0,"z":0}}');
  const json = JSON.parse(JSON.stringify(sample));
  const back = RigidTransform.fromComponents(json.translation, Rotation.fromQuaternion(json.rotation));
  assert.ok(back.equals(sample, { rotationTolerance: 1e-15, translationTolerance: 0 }));
  assert.ok(String(sample).startsWith("RigidTransform(translation=[1.5, -2, 0.25], rotation=Rotation(w="));
});

test("no constructor; methods called on other values", () => {
  typeFails(() => new RigidTransform(), "wrong-type", "RigidTransform: there is no constructor");
  const apply = RigidTransform.prototype.apply;
  typeFails(() => apply.call({}, [1, 2, 3]), "wrong-type", "RigidTransform.apply: called on an object, not on a RigidTransform");
  typeFails(() => RigidTransform.prototype.toMatrix4.call(R), "wrong-type", "RigidTransform.toMatrix4: called on a Rotation");
  const getter = Object.getOwnPropertyDescriptor(RigidTransform.prototype, "translation").get;
  typeFails(() => getter.call(undefined), "wrong-type", "translation: called on undefined");
  const rotationGetter = Object.getOwnPropertyDescriptor(RigidTransform.prototype, "rotation").get;
  typeFails(() => rotationGetter.call(5), "wrong-type", "rotation: called on");
});

test("bad input: types and lengths are TypeErrors naming the argument", () => {
  typeFails(() => RigidTransform.fromRotation([0, 0, 0, 1]), "wrong-type", "RigidTransform.fromRotation: rotation must be a Rotation, got");
  typeFails(() => RigidTransform.fromTranslation("1, 2, 3"), "wrong-type", "RigidTransform.fromTranslation: translation must be an array of 3 numbers or an object {x, y, z}, got");
  typeFails(() => RigidTransform.fromTranslation([1, 2]), "wrong-length", "RigidTransform.fromTranslation: translation needs 3 numbers, got 2");
  typeFails(() => RigidTransform.fromTranslation({ x: 1, y: 2 }), "wrong-type", "RigidTransform.fromTranslation: translation.z must be a number, got undefined");
  typeFails(() => RigidTransform.fromComponents([1, 2, 3], R.toQuaternion()), "wrong-type", "RigidTransform.fromComponents: rotation must be a Rotation, got");
  typeFails(() => RigidTransform.fromComponents([1, 2, "3"], R), "wrong-type", "RigidTransform.fromComponents: translation[2] must be a number");
  typeFails(() => RigidTransform.fromMatrix4(new Array(15).fill(0)), "wrong-length", "RigidTransform.fromMatrix4: matrix needs 16 numbers, got 15");
  typeFails(() => RigidTransform.fromMatrix4([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), "wrong-length", "RigidTransform.fromMatrix4: matrix needs 4 rows, got 3");
  typeFails(() => RigidTransform.fromMatrix4(null), "wrong-type", "RigidTransform.fromMatrix4: matrix must be four rows of 4 numbers or an array of 16 numbers");
  typeFails(() => RigidTransform.fromMatrix4(sample.toMatrix4(), { layout: "columns" }), "unknown-option-value", "RigidTransform.fromMatrix4: layout \"columns\" is not known");
  typeFails(() => RigidTransform.fromMatrix4(sample.toMatrix4(), { order: "xyzw" }), "unknown-option", "RigidTransform.fromMatrix4: unknown option \"order\"");
  typeFails(
    () => RigidTransform.fromMatrix4([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], { layout: "column-major" }),
    "inapplicable-option",
    "RigidTransform.fromMatrix4: option \"layout\" does not apply here",
  );
  typeFails(() => RigidTransform.fromMatrix4(sample.toMatrix4(), { orthonormalize: 1 }), "wrong-type", "RigidTransform.fromMatrix4: options.orthonormalize must be true or false");
  typeFails(() => RigidTransform.fromDualQuaternion([0, 0, 0, 1]), "wrong-length", "RigidTransform.fromDualQuaternion: dualQuaternion needs 8 numbers, got 4");
  typeFails(() => RigidTransform.fromDualQuaternion({ w: 1 }), "wrong-type", "RigidTransform.fromDualQuaternion: dualQuaternion must be an array of 8 numbers");
  typeFails(() => RigidTransform.fromDualQuaternion(new Array(8).fill(0), { order: "zyxw" }), "unknown-option-value", "RigidTransform.fromDualQuaternion: order \"zyxw\" is not known");
  typeFails(() => RigidTransform.fromDualQuaternion(new Array(8).fill(0), { layout: "row-major" }), "unknown-option", "RigidTransform.fromDualQuaternion: unknown option \"layout\"");
  typeFails(() => RigidTransform.fromExpCoords([0, 0, 0]), "wrong-length", "RigidTransform.fromExpCoords: expCoords needs 6 numbers, got 3");
  typeFails(() => RigidTransform.fromExpCoords(7), "wrong-type", "RigidTransform.fromExpCoords: expCoords must be an array of 6 numbers");
  typeFails(() => sample.toMatrix4({ layout: "rows" }), "unknown-option-value", "RigidTransform.toMatrix4: layout \"rows\" is not known");
  typeFails(() => sample.toMatrix4({ translation: [1, 2, 3] }), "unknown-option", "RigidTransform.toMatrix4: unknown option \"translation\"");
  typeFails(() => sample.toMatrix4("column-major"), "wrong-type", "RigidTransform.toMatrix4: options must be an object");
  typeFails(() => sample.toDualQuaternion({ order: 1 }), "wrong-type", "RigidTransform.toDualQuaternion: options.order must be a string");
  typeFails(() => sample.compose(R), "wrong-type", "RigidTransform.compose: other must be a RigidTransform, got a Rotation");
  typeFails(() => sample.interpolate(undefined, 0.5), "wrong-type", "RigidTransform.interpolate: other must be a RigidTransform, got undefined");
  typeFails(() => sample.interpolate(other, "0.5"), "wrong-type", "RigidTransform.interpolate: t must be a number");
  typeFails(() => sample.equals(sample.toMatrix4()), "wrong-type", "RigidTransform.equals: other must be a RigidTransform");
  typeFails(() => sample.equals(other, 1e-6), "wrong-type", "RigidTransform.equals: options must be an object");
  typeFails(() => sample.equals(other, { tolerance: 1e-6 }), "unknown-option", "RigidTransform.equals: unknown option \"tolerance\"; the options here are rotationTolerance, translationTolerance");
  typeFails(() => sample.equals(other, { rotationTolerance: "1" }), "wrong-type", "RigidTransform.equals: options.rotationTolerance must be a number");
  typeFails(() => sample.apply([1, 2]), "wrong-length", "RigidTransform.apply: point needs 3 numbers, got 2");
  typeFails(() => sample.apply({ x: 1, y: 2, z: null }), "wrong-type", "RigidTransform.apply: point.z must be a number, got null");
  typeFails(() => sample.pow(null), "wrong-type", "RigidTransform.pow: exponent must be a number, got null");
  // A throwing getter is named.
  const hostile = { x: 1, y: 2, get z() { throw new Error("no z"); } };
  typeFails(() => sample.apply(hostile), "unreadable", "RigidTransform.apply: point.z could not be read");
});

test("bad input: values are RangeErrors from the core", () => {
  rangeFails(() => RigidTransform.fromTranslation([1, NaN, 3]), "non-finite", "RigidTransform.fromTranslation: translation[1] is NaN; every number must be finite");
  rangeFails(() => RigidTransform.fromComponents({ x: Infinity, y: 0, z: 0 }, R), "non-finite", "RigidTransform.fromComponents: translation[0] is Infinity");
  const m = Array.from(sample.toMatrix4());
  rangeFails(() => RigidTransform.fromMatrix4(m.map((v, k) => (k === 5 ? NaN : v))), "non-finite", "RigidTransform.fromMatrix4: matrix");
  rangeFails(() => RigidTransform.fromMatrix4(m.map((v, k) => (k === 14 ? 0.5 : v))), "not-affine", "RigidTransform.fromMatrix4: the last row of the 4×4 matrix is (0, 0, 0.5, 1), not (0, 0, 0, 1)");
  // A column-major matrix read as row-major: the message says so.
  const e = Array.from(sample.toMatrix4({ layout: "column-major" }));
  const transposed = fails(() => RigidTransform.fromMatrix4(e), RangeError, "not-affine", "RigidTransform.fromMatrix4: the last row of the 4×4 matrix is");
  assert.ok(transposed.message.includes("column-major"), transposed.message);
  const sheared = [1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  rangeFails(() => RigidTransform.fromMatrix4(sheared), "not-orthogonal", "RigidTransform.fromMatrix4: the 3×3 part has a shear");
  // orthonormalize: the nearest rotation instead; a loose tolerance accepts it as it is.
  assert.ok(RigidTransform.fromMatrix4(sheared, { orthonormalize: true }) instanceof RigidTransform);
  assert.ok(RigidTransform.fromMatrix4(sheared, { tolerance: 0.5 }) instanceof RigidTransform);
  rangeFails(() => RigidTransform.fromMatrix4([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), "not-a-rotation", "RigidTransform.fromMatrix4: not a rotation with scale");
  rangeFails(() => RigidTransform.fromMatrix4([0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), "zero-scale", "RigidTransform.fromMatrix4: column 0 of the 3×3 part is zero");
  rangeFails(() => RigidTransform.fromMatrix4(sheared, { tolerance: -1 }), "invalid-tolerance", "RigidTransform.fromMatrix4: tolerance is -1");
  rangeFails(() => RigidTransform.fromDualQuaternion([0, 0, 0, 0, 1, 2, 3, 0]), "zero-length", "RigidTransform.fromDualQuaternion: the real part of the dual quaternion (its first 4 numbers, the rotation) is zero");
  rangeFails(() => RigidTransform.fromDualQuaternion([0, 0, 0, 1, NaN, 0, 0, 0]), "non-finite", "RigidTransform.fromDualQuaternion: dual quaternion[4] is NaN");
  rangeFails(() => RigidTransform.fromExpCoords([0, 0, Infinity, 0, 0, 0]), "non-finite", "RigidTransform.fromExpCoords: exp coords[2] is Infinity");
  rangeFails(() => sample.apply([0, -Infinity, 0]), "non-finite", "RigidTransform.apply: point[1] is -Infinity");
  rangeFails(() => RigidTransform.fromTranslation([1e308, 0, 0]).apply([1e308, 0, 0]), "overflow", "RigidTransform.apply: the transformed point overflows");
  const far = RigidTransform.fromTranslation([1.7e308, 0, 0]);
  rangeFails(() => far.compose(far), "overflow", "RigidTransform.compose: the composed translation overflows");
  rangeFails(() => sample.pow(NaN), "non-finite", "RigidTransform.pow: exponent is NaN");
  rangeFails(() => sample.interpolate(other, Infinity), "non-finite", "RigidTransform.interpolate: t is Infinity");
  rangeFails(() => sample.equals(other, { rotationTolerance: -1 }), "invalid-tolerance", "RigidTransform.equals: rotationTolerance is -1; give a finite number >= 0");
  rangeFails(() => sample.equals(other, { translationTolerance: NaN }), "invalid-tolerance", "RigidTransform.equals: translationTolerance is NaN; give a finite number >= 0");
});

test("values are immutable plain JS objects: frozen state, no free()", () => {
  assert.equal(typeof sample.free, "undefined");
  assert.throws(() => {
    "use strict";
    sample.translation = [0, 0, 0];
  }, TypeError);
  assert.deepEqual(sample.translation, T);
  assert.equal(sample.rotation, sample.rotation, "the same Rotation each time");
});
