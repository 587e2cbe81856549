
// ---- test-only checks, appended to the README's three-interop.js by tests/apps/apps.test.mjs ----
// They hold the README's three.js claims to three.js itself (the version pinned
// in tests/apps/package.json).
import assert from "node:assert/strict";

const near = (a, b, tolerance, what) => {
  assert.equal(a.length, b.length, what);
  for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= tolerance, `${what}: [${[...a]}] vs [${[...b]}]`);
};

// Euler: three.js's order "ABC" with angles x, y, z is fromEuler("ABC", [the A angle, the B angle, the C angle]).
const angles = { x: 0.7, y: -0.4, z: 1.9 };
for (const order of ["XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"]) {
  const three = new Quaternion().setFromEuler(new Euler(angles.x, angles.y, angles.z, order));
  const ours = Rotation.fromEuler(order, [...order].map((axis) => angles[axis.toLowerCase()]));
  assert.ok(ours.equals(Rotation.fromQuaternion(three), 1e-12), `three.js order ${order}`);
}
near(back.toArray().slice(0, 3), euler.toArray().slice(0, 3), 1e-12, "Euler angles back to three.js");
assert.equal(back.order, "ZYX");

// Quaternions: copy() reads the getters; fromQuaternion reads a THREE.Quaternion.
near(object.quaternion.toArray(), [rotation.x, rotation.y, rotation.z, rotation.w], 0, "quaternion.copy(rotation)");
near(object.quaternion.toArray(), new Quaternion().setFromEuler(euler).toArray(), 1e-12, "the same rotation as three.js's");
assert.ok(fromThree.equals(rotation, 0));
near(asThree.toArray(), object.quaternion.toArray(), 0, "new Quaternion().copy(rotation)");
near(new Vector3(0, 1, 0).applyQuaternion(rotation).toArray(), rotation.apply([0, 1, 0]), 1e-12, "applyQuaternion(rotation)");
// ... and why the README says to copy first for methods that read _x: they get NaN from a Rotation.
assert.ok(new Matrix4().makeRotationFromQuaternion(rotation).elements.some(Number.isNaN));

// Matrices: column-major both ways.
near(matrix4.elements, new Matrix4().makeRotationFromEuler(euler).elements, 1e-12, "Matrix4");
assert.ok(fromMatrix4.equals(rotation, 1e-12));
near(matrix3.elements, new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromEuler(euler)).elements, 1e-12, "Matrix3");

// Vectors: apply takes a Vector3 and gives a plain [x, y, z].
assert.ok(Array.isArray(rotation.apply(new Vector3(1, 0, 0))) && rotation.apply(new Vector3(1, 0, 0)).length === 3);
near(v.toArray(), new Vector3(1, 0, 0).applyEuler(euler).toArray(), 1e-12, "rotation.apply(vector3)");

// Batch: Float32Array in and out, each 9 numbers one Matrix3.
assert.ok(matrices instanceof Float32Array && matrices.length === 18);
near(matrices.subarray(0, 9), matrix3.elements, 1e-6, "convert(…, \"matrix-column-major\") as Matrix3");
near(second.elements, new Matrix3().elements, 0, "the identity's Matrix3");

// The methods the README says take a Rotation as it is, and one it says does not.
const o = new Object3D();
o.setRotationFromQuaternion(rotation);
near(o.quaternion.toArray(), object.quaternion.toArray(), 0, "setRotationFromQuaternion(rotation)");
assert.ok(new Quaternion().multiply(rotation).toArray().some(Number.isNaN));
assert.ok(new Euler().setFromQuaternion(rotation).toArray().slice(0, 3).some(Number.isNaN));
