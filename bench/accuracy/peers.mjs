// Accuracy adapters in Node: this package's object API and batch API (pkg/dist/node.js),
// three.js and gl-matrix (float64 mode). Reads bench/out/cases.json, writes
// bench/out/acc-<library>.json with one result per case:
//
//   [kind, values]     the library's raw output; kind says how to read it:
//                      "q_xyzw", "q_wxyz", "m_row", "m_col" (3x3, 9 numbers),
//                      "aa" (axis x,y,z, angle), "rv" (rotation vector),
//                      "eul:SEQ" (angles in scipy's order for intrinsic SEQ)
//   ["error", message] an exception
//   ["n/a"]            the library has no function for this case
//
// Adapters only reorder numbers into the library's conventions (no arithmetic),
// except where the library's API itself needs it (gl-matrix's fromEuler takes
// degrees). bench/accuracy/evaluate.py turns every output into an exact rotation.
//
//   node bench/accuracy/peers.mjs [cases.json] [out-dir]

import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

import * as rotations from "../../pkg/dist/node.js";
import * as THREE from "three";
import { glMatrix, mat3, quat } from "gl-matrix";

glMatrix.setMatrixArrayType(Array); // float64: plain JS numbers, not Float32Array

const here = dirname(fileURLToPath(import.meta.url));
const casesPath = process.argv[2] ?? join(here, "..", "out", "cases.json");
const outDir = process.argv[3] ?? join(here, "..", "out");
const { cases } = JSON.parse(readFileSync(casesPath, "utf8"));
const versionOf = (name) =>
  JSON.parse(readFileSync(join(here, "..", "..", "node_modules", name, "package.json"), "utf8")).version;

const NA = ["n/a"];
const TAIT_BRYAN = new Set(["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]);

// Case inputs: quaternion [w, x, y, z]; matrix row-major 9; Euler [a, b, c] in the
// sequence's order; slerp [w0, x0, y0, z0, w1, x1, y1, z1, t].
const rows = (m) => [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
const xyzw = (q) => [q[1], q[2], q[3], q[0]];
const colMajor = (m) => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
const flatRows = (r) => [...r[0], ...r[1], ...r[2]];

// Euler angles keyed by axis letter <-> scipy's order [a, b, c] for a sequence.
const byAxis = (seq, angles) => {
  const o = { X: 0, Y: 0, Z: 0 };
  for (let k = 0; k < 3; k++) o[seq[k]] = angles[k];
  return o;
};
const inSequence = (seq, o) => [o[seq[0].toLowerCase()], o[seq[1].toLowerCase()], o[seq[2].toLowerCase()]];

// ---------------------------------------------------------------------------
// this package, object API: one Rotation per case (plain JS values: nothing to free)

function rotationsObject(c) {
  const { Rotation } = rotations;
  const i = c.input;
  switch (c.operation) {
    case "quaternion_to_matrix":
      return ["m_row", flatRows(Rotation.fromQuaternion({ w: i[0], x: i[1], y: i[2], z: i[3] }).toMatrix())];
    case "matrix_to_quaternion": {
      const q = Rotation.fromMatrix(rows(i)).toQuaternion();
      return ["q_wxyz", [q.w, q.x, q.y, q.z]];
    }
    case "matrix_to_axis_angle": {
      const a = Rotation.fromMatrix(rows(i)).toAxisAngle();
      return ["aa", [...a.axis, a.angle]];
    }
    case "quaternion_to_axis_angle": {
      const a = Rotation.fromQuaternion({ w: i[0], x: i[1], y: i[2], z: i[3] }).toAxisAngle();
      return ["aa", [...a.axis, a.angle]];
    }
    case "matrix_to_euler":
      return [`eul:${c.sequence}`, Rotation.fromMatrix(rows(i)).toEuler(c.sequence).angles];
    case "quaternion_to_euler":
      return [`eul:${c.sequence}`,
        Rotation.fromQuaternion({ w: i[0], x: i[1], y: i[2], z: i[3] }).toEuler(c.sequence).angles];
    case "euler_to_quaternion": {
      const q = Rotation.fromEuler(c.sequence, i).toQuaternion();
      return ["q_wxyz", [q.w, q.x, q.y, q.z]];
    }
    case "slerp": {
      const a = Rotation.fromQuaternion({ w: i[0], x: i[1], y: i[2], z: i[3] });
      const b = Rotation.fromQuaternion({ w: i[4], x: i[5], y: i[6], z: i[7] });
      const q = a.slerp(b, i[8]).toQuaternion();
      return ["q_wxyz", [q.w, q.x, q.y, q.z]];
    }
  }
  return NA;
}

// ---------------------------------------------------------------------------
// this package, batch API: every group of cases with the same operation (and
// sequence, or t for slerp) in one call; if the call throws, each case of the
// group again on its own, so an exception is charged to the case that caused it.

function rotationsBatchGroupKey(c) {
  if (c.operation === "slerp") return `slerp:${c.input[8]}`;
  return c.sequence ? `${c.operation}:${c.sequence}` : c.operation;
}

function rotationsBatchCall(group) {
  const { convert, slerpQuaternions } = rotations;
  const c0 = group[0];
  const pack = (f) => Float64Array.from(group.flatMap(f));
  const split = (out, stride, kind) =>
    group.map((_, k) => [kind, Array.from(out.subarray(stride * k, stride * (k + 1)))]);
  switch (c0.operation) {
    case "quaternion_to_matrix":
      return split(convert(pack((c) => xyzw(c.input)), "quaternion", "matrix"), 9, "m_row");
    case "matrix_to_quaternion":
      return split(convert(pack((c) => c.input), "matrix", "quaternion"), 4, "q_xyzw");
    case "matrix_to_axis_angle":
      return split(convert(pack((c) => c.input), "matrix", "axis-angle"), 4, "aa");
    case "quaternion_to_axis_angle":
      return split(convert(pack((c) => xyzw(c.input)), "quaternion", "axis-angle"), 4, "aa");
    case "matrix_to_euler":
      return split(convert(pack((c) => c.input), "matrix", `euler-${c0.sequence}`), 3, `eul:${c0.sequence}`);
    case "quaternion_to_euler":
      return split(convert(pack((c) => xyzw(c.input)), "quaternion", `euler-${c0.sequence}`), 3,
        `eul:${c0.sequence}`);
    case "euler_to_quaternion":
      return split(convert(pack((c) => c.input), `euler-${c0.sequence}`, "quaternion"), 4, "q_xyzw");
    case "slerp":
      return split(slerpQuaternions(pack((c) => xyzw(c.input.slice(0, 4))),
        pack((c) => xyzw(c.input.slice(4, 8))), c0.input[8]), 4, "q_xyzw");
  }
  return group.map(() => NA);
}

function rotationsBatch(all) {
  const groups = new Map();
  for (const c of all) {
    const key = rotationsBatchGroupKey(c);
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(c);
  }
  const results = new Array(all.length);
  for (const group of groups.values()) {
    let out;
    try {
      out = rotationsBatchCall(group);
    } catch {
      out = group.map((c) => {
        try {
          return rotationsBatchCall([c])[0];
        } catch (e) {
          return ["error", String(e?.message ?? e)];
        }
      });
    }
    group.forEach((c, k) => { results[c.id] = out[k]; });
  }
  return results;
}

// ---------------------------------------------------------------------------
// three.js: Quaternion (x, y, z, w), Matrix4 (column-major elements; set() takes
// rows), Euler orders are intrinsic ("ZYX": R = Rz(z) Ry(y) Rx(x)) and hold the
// angle of each axis in .x, .y, .z.

function threeMatrix4(m) {
  return new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
}

function three(c) {
  const i = c.input;
  const q = (k) => new THREE.Quaternion(i[k + 1], i[k + 2], i[k + 3], i[k]);
  const e3 = (m4) => { const e = m4.elements; return [e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]]; };
  switch (c.operation) {
    case "quaternion_to_matrix":
      return ["m_col", e3(new THREE.Matrix4().makeRotationFromQuaternion(q(0)))];
    case "matrix_to_quaternion":
      return ["q_xyzw", new THREE.Quaternion().setFromRotationMatrix(threeMatrix4(i)).toArray()];
    case "matrix_to_axis_angle":
      return ["aa", new THREE.Vector4().setAxisAngleFromRotationMatrix(threeMatrix4(i)).toArray()];
    case "quaternion_to_axis_angle":
      return ["aa", new THREE.Vector4().setAxisAngleFromQuaternion(q(0)).toArray()];
    case "matrix_to_euler":
    case "quaternion_to_euler": {
      if (!TAIT_BRYAN.has(c.sequence)) return NA; // three.js has the 6 Tait-Bryan orders only
      const e = c.operation === "matrix_to_euler"
        ? new THREE.Euler().setFromRotationMatrix(threeMatrix4(i), c.sequence)
        : new THREE.Euler().setFromQuaternion(q(0), c.sequence);
      return [`eul:${c.sequence}`, inSequence(c.sequence, e)];
    }
    case "euler_to_quaternion": {
      if (!TAIT_BRYAN.has(c.sequence)) return NA;
      const a = byAxis(c.sequence, i);
      const r = new THREE.Quaternion().setFromEuler(new THREE.Euler(a.X, a.Y, a.Z, c.sequence));
      return ["q_xyzw", r.toArray()];
    }
    case "slerp":
      return ["q_xyzw", new THREE.Quaternion().slerpQuaternions(q(0), q(4), i[8]).toArray()];
  }
  return NA;
}

// ---------------------------------------------------------------------------
// gl-matrix: quat is [x, y, z, w], mat3 is column-major; fromEuler(out, x°, y°, z°,
// order) takes degrees, and its lower-case orders are intrinsic ("zyx" is three.js's
// "ZYX"). No matrix -> axis-angle: quat.fromMat3 then quat.getAxisAngle, as a user
// would. No Euler output at all.

function glmatrix(c) {
  const i = c.input;
  switch (c.operation) {
    case "quaternion_to_matrix":
      return ["m_col", Array.from(mat3.fromQuat(mat3.create(), xyzw(i)))];
    case "matrix_to_quaternion":
      return ["q_xyzw", Array.from(quat.fromMat3(quat.create(), colMajor(i)))];
    case "matrix_to_axis_angle":
    case "quaternion_to_axis_angle": {
      const q = c.operation === "matrix_to_axis_angle" ? quat.fromMat3(quat.create(), colMajor(i)) : xyzw(i);
      const axis = [0, 0, 0];
      const angle = quat.getAxisAngle(axis, q);
      return ["aa", [...axis, angle]];
    }
    case "matrix_to_euler":
    case "quaternion_to_euler":
      return NA;
    case "euler_to_quaternion": {
      if (!TAIT_BRYAN.has(c.sequence)) return NA;
      const a = byAxis(c.sequence, i);
      const deg = 180 / Math.PI;
      return ["q_xyzw", Array.from(quat.fromEuler(quat.create(), a.X * deg, a.Y * deg, a.Z * deg,
        c.sequence.toLowerCase()))];
    }
    case "slerp":
      return ["q_xyzw", Array.from(quat.slerp(quat.create(), xyzw(i.slice(0, 4)), xyzw(i.slice(4, 8)), i[8]))];
  }
  return NA;
}

// ---------------------------------------------------------------------------

const perCase = (fn) => (all) => all.map((c) => {
  try {
    return fn(c);
  } catch (e) {
    return ["error", String(e?.message ?? e)];
  }
});

const rotationsVersion = JSON.parse(readFileSync(join(here, "..", "..", "pkg", "package.json"), "utf8")).version;
const libraries = [
  { name: "rotations-object", version: rotationsVersion, run: perCase(rotationsObject) },
  { name: "rotations-batch", version: rotationsVersion, run: rotationsBatch },
  { name: "three", version: versionOf("three"), run: perCase(three) },
  { name: "gl-matrix", version: versionOf("gl-matrix"), run: perCase(glmatrix) },
];

for (const lib of libraries) {
  const start = performance.now();
  const results = lib.run(cases);
  if (results.length !== cases.length) throw new Error(`${lib.name}: ${results.length} results`);
  const path = join(outDir, `acc-${lib.name}.json`);
  writeFileSync(path, JSON.stringify({ library: lib.name, version: lib.version, results }) + "\n");
  console.log(`accuracy adapter ${lib.name} ${lib.version}: ${cases.length} cases in ` +
    `${(performance.now() - start).toFixed(0)} ms -> ${path}`);
}
