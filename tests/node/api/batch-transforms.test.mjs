// The transform formats of convert and convertInto: "matrix4", "matrix4-column-major",
// "dual-quaternion" (gl-matrix quat2), "dual-quaternion-wxyz", "exp-coords" (scipy) and
// "translation-quaternion" (a ROS pose) — against three.js Matrix4.compose/decompose and
// gl-matrix quat2, the translation kept between them, dropped to rotation formats, 0 from
// them; both element types, { out }, across chunks, and bad input typed.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as THREE from "three";
import { glMatrix, quat2 } from "gl-matrix";
import { Rotation, WasmArray, convert, convertInto } from "../../../pkg/dist/node.js";
import { close, rangeError, typeError, typeErrorStarting } from "./common.mjs";

glMatrix.setMatrixArrayType(Array); // float64

const TRANSFORMS = ["matrix4", "matrix4-column-major", "dual-quaternion", "dual-quaternion-wxyz", "exp-coords", "translation-quaternion"];
const STRIDE = { "matrix4": 16, "matrix4-column-major": 16, "dual-quaternion": 8, "dual-quaternion-wxyz": 8, "exp-coords": 6, "translation-quaternion": 7 };

/** `n` poses x, y, z, qx, qy, qz, qw (canonical: qw ≥ 0), deterministic. */
function poses(n) {
  const out = new Float64Array(7 * n);
  for (let i = 0; i < n; i++) {
    const q = Rotation.fromRotationVector([Math.sin(i) * 2, 0.3 * Math.cos(3 * i), (i % 7) * 0.4 - 1.2]).toQuaternionArray();
    out.set([10 * Math.sin(0.7 * i), -3 + (i % 5), 100 * Math.cos(i), ...q], 7 * i);
  }
  return out;
}

test("translation-quaternion → matrix4-column-major is three.js Matrix4.compose, and back is decompose", () => {
  const p = poses(40);
  const m = convert(p, "translation-quaternion", "matrix4-column-major");
  assert.equal(m.length, 16 * 40);
  const three = new THREE.Matrix4(), position = new THREE.Vector3(), quaternion = new THREE.Quaternion(), scale = new THREE.Vector3();
  for (let i = 0; i < 40; i++) {
    const e = p.subarray(7 * i, 7 * i + 7);
    three.compose(new THREE.Vector3(e[0], e[1], e[2]), new THREE.Quaternion(e[3], e[4], e[5], e[6]), new THREE.Vector3(1, 1, 1));
    close(m.subarray(16 * i, 16 * i + 16), three.elements, 1e-15);
    // With a scale (T·R·S): the scale is removed, position and quaternion are decompose's.
    three.compose(new THREE.Vector3(e[0], e[1], e[2]), new THREE.Quaternion(e[3], e[4], e[5], e[6]), new THREE.Vector3(2, 0.5, 3));
    const back = convert(new Float64Array(three.elements), "matrix4-column-major", "translation-quaternion");
    three.decompose(position, quaternion, scale);
    assert.deepEqual(Array.from(back.subarray(0, 3)), [position.x, position.y, position.z]);
    const sign = quaternion.w < 0 ? -1 : 1;
    close(back.subarray(3), [quaternion.x, quaternion.y, quaternion.z, quaternion.w].map((v) => sign * v), 1e-15);
  }
});

test("dual-quaternion is gl-matrix quat2 (real part x,y,z,w, then the dual part)", () => {
  const p = poses(40);
  const dq = convert(p, "translation-quaternion", "dual-quaternion");
  const wxyz = convert(p, "translation-quaternion", "dual-quaternion-wxyz");
  for (let i = 0; i < 40; i++) {
    const e = p.subarray(7 * i, 7 * i + 7);
    const gl = quat2.fromRotationTranslation(quat2.create(), [e[3], e[4], e[5], e[6]], [e[0], e[1], e[2]]);
    const mine = dq.subarray(8 * i, 8 * i + 8);
    close(mine, gl, 1e-13);
    assert.deepEqual(Array.from(wxyz.subarray(8 * i, 8 * i + 8)), [mine[3], mine[0], mine[1], mine[2], mine[7], mine[4], mine[5], mine[6]]);
    // And back: gl-matrix's dual quaternion reads as the pose.
    const t = quat2.getTranslation([0, 0, 0], gl);
    const pose = convert(new Float64Array(gl), "dual-quaternion", "translation-quaternion");
    close(pose.subarray(0, 3), t, 1e-12);
    close(pose.subarray(3), e.subarray(3), 1e-15);
  }
  // quat2.fromRotationTranslation([0, 0, 0, 1], [2, 4, 6]) is [0, 0, 0, 1, 1, 2, 3, 0].
  assert.deepEqual(Array.from(convert(new Float64Array([2, 4, 6, 0, 0, 0, 1]), "translation-quaternion", "dual-quaternion")), [0, 0, 0, 1, 1, 2, 3, 0]);
});

test("between transform formats the translation is kept, across chunks", () => {
  const n = 3000; // more than one chunk for every pair of strides
  const p = poses(n);
  for (const from of TRANSFORMS) {
    const input = convert(p, "translation-quaternion", from);
    assert.equal(input.length, STRIDE[from] * n);
    for (const to of TRANSFORMS) {
      const out = convert(input, from, to);
      assert.equal(out.length, STRIDE[to] * n, `${from} → ${to}`);
      const back = convert(out, to, "translation-quaternion");
      for (const i of [0, 1, 1234, n - 1]) {
        const a = back.subarray(7 * i, 7 * i + 7), b = p.subarray(7 * i, 7 * i + 7);
        close(a.subarray(0, 3), b.subarray(0, 3), 1e-12);
        assert.ok(Rotation.fromQuaternion(a.subarray(3)).angleTo(Rotation.fromQuaternion(b.subarray(3))) < 4e-15, `${from} → ${to}, element ${i}`);
      }
    }
  }
  // matrix4 → matrix4 keeps the translation (and removes the scale).
  const m = new Float64Array([2, 0, 0, 5, 0, 3, 0, 6, 0, 0, 4, 7, 0, 0, 0, 1]);
  assert.deepEqual(Array.from(convert(m, "matrix4", "matrix4")), [1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]);
  // exp coords: a quarter turn about z with u = (1, 0, 0) ends at (2/π)(1, 1, 0).
  const screw = convert(new Float64Array([0, 0, Math.PI / 2, 1, 0, 0]), "exp-coords", "translation-quaternion");
  close(screw.subarray(0, 3), [2 / Math.PI, 2 / Math.PI, 0], 2e-16);
  close(convert(screw, "translation-quaternion", "exp-coords"), [0, 0, Math.PI / 2, 1, 0, 0], 4e-16);
});

test("to a rotation format the translation is dropped; from one it is 0", () => {
  const p = poses(10);
  for (const from of TRANSFORMS) {
    const q = convert(convert(p, "translation-quaternion", from), from, "quaternion");
    for (let i = 0; i < 10; i++) {
      assert.ok(Rotation.fromQuaternion(q.subarray(4 * i, 4 * i + 4)).angleTo(Rotation.fromQuaternion(p.subarray(7 * i + 3, 7 * i + 7))) < 4e-15, from);
    }
  }
  const r = Rotation.fromRotationVector([0.1, -0.2, 0.3]);
  const q = new Float64Array(r.toQuaternionArray());
  assert.deepEqual(Array.from(convert(q, "quaternion", "translation-quaternion")), [0, 0, 0, ...q]);
  assert.deepEqual(Array.from(convert(q, "quaternion", "dual-quaternion")), [...q, 0, 0, 0, 0]);
  const e = convert(q, "quaternion", "exp-coords");
  close(e.subarray(0, 3), r.toRotationVector(), 1e-16);
  assert.deepEqual(Array.from(e.subarray(3)), [0, 0, 0]);
  assert.deepEqual(Array.from(convert(q, "quaternion", "matrix4")), Array.from(r.toMatrix4()));
  // degrees applies to the rotation format's angles, never to exp coords (radians).
  const v = convert(new Float64Array([0, 0, Math.PI / 2, 1, 2, 3]), "exp-coords", "rotation-vector", { degrees: true });
  close(v, [0, 0, 90], 1e-13);
});

test("Float32Array in, Float32Array out; { out }; convertInto", () => {
  const p = poses(500);
  const p32 = Float32Array.from(p);
  const dq32 = convert(p32, "translation-quaternion", "dual-quaternion");
  assert.ok(dq32 instanceof Float32Array);
  assert.deepEqual(dq32, Float32Array.from(convert(Float64Array.from(p32), "translation-quaternion", "dual-quaternion")));
  const out = new Float64Array(6 * 500);
  assert.equal(convert(p, "translation-quaternion", "exp-coords", { out }), out);
  assert.deepEqual(out, convert(p, "translation-quaternion", "exp-coords"));
  const input = WasmArray.from(p), output = new WasmArray(16 * 500);
  convertInto(input, "translation-quaternion", output, "matrix4-column-major");
  assert.deepEqual(output.array, convert(p, "translation-quaternion", "matrix4-column-major"));
  input.free();
  output.free();
});

test("bad transforms are typed errors naming the element", () => {
  const p = poses(600);
  const dq = convert(p, "translation-quaternion", "dual-quaternion");
  dq.fill(0, 8 * 450, 8 * 450 + 4);
  const out = new Float64Array(7 * 600).fill(-7);
  const e = rangeError(
    () => convert(dq, "dual-quaternion", "translation-quaternion", { out }),
    "convert: element 450: the real part of the dual quaternion (its first 4 numbers, the rotation) is zero, so it holds no rotation; " +
      "give a non-zero real part (it is normalised), such as 0, 0, 0, 1 (x, y, z, w) for no rotation",
  );
  assert.equal(e.code, "zero-length");
  assert.equal(e.index, 450);
  close(out.subarray(0, 7 * 450), p.subarray(0, 7 * 450), 1e-12);
  assert.ok(out.subarray(7 * 450).every((v) => v === -7));
  const bad = p.slice();
  bad[7 * 3 + 1] = NaN;
  const f = rangeError(() => convert(bad, "translation-quaternion", "matrix4"), "convert: element 3: translation[1] is NaN; every number must be finite");
  assert.equal(f.code, "non-finite");
  const zero = p.slice();
  zero.fill(0, 7 * 2 + 3, 7 * 2 + 7);
  assert.equal(rangeError(() => convert(zero, "translation-quaternion", "quaternion"), "convert: element 2: quaternion has zero length; give a non-zero quaternion (it is normalised)").index, 2);
  const exp = convert(p, "translation-quaternion", "exp-coords");
  exp[6 * 5 + 4] = Infinity;
  assert.equal(rangeError(() => convert(exp, "exp-coords", "quaternion"), "convert: element 5: exp coords[4] is Infinity; every number must be finite").index, 5);
  typeError(() => convert(new Float64Array(9), "dual-quaternion", "matrix4"), 'convert: input has 9 numbers, not a multiple of 8 (format "dual-quaternion" uses 8 per element)');
  typeError(() => convert(new Float64Array(6), "translation-quaternion", "matrix4"), 'convert: input has 6 numbers, not a multiple of 7 (format "translation-quaternion" uses 7 per element)');
  typeError(() => convert(p, "translation-quaternion", "exp-coords", { out: new Float64Array(7 * 600) }), "convert: options.out needs 3600 numbers, got 4200");
  const u = typeErrorStarting(() => convert(p, "translation-quaternion", "pose"), 'convert: unknown format "pose"; use "quaternion"');
  assert.ok(u.message.includes('"dual-quaternion"') && u.message.includes('"exp-coords"') && u.message.includes('"translation-quaternion"'), u.message);
  assert.equal(u.code, "unknown-format");
});
