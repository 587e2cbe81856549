// Speed in Node: ns per element for each operation and column, the median of the
// reps after a warm-up, columns interleaved (every rep runs every column, in a
// rotating order). Two processes: this package's columns, and the JS peers' in a
// child process that never loads the package (see `rotations` below). Nothing
// here asserts a time.
//
//   node bench/speed/node.mjs OUT.json [--reps-small 11] [--reps-large 7] [--sizes 10000,1000000]
//   (--group peer or --group rotations measures one side only; --ops tpoints,rotate
//   measures those operations only)
//
// Adding a column is one adapter: a function (op, data) -> a closure that
// processes all N elements of `data` once (or null: "n/a"), pushed onto COLUMNS.
// `data` holds the inputs as Float64Array and Float32Array (see makeData) and
// preallocated Float64Array outputs, one per output stride (data.out[9] etc.).
// A future zero-copy buffer API of this package, for instance, is an adapter that
// allocates its buffers once here and whose closure only runs the kernel.

import { spawnSync } from "node:child_process";
import { readFileSync, rmSync, writeFileSync } from "node:fs";
import { loadavg, tmpdir } from "node:os";
import { join } from "node:path";
import * as THREE from "three";
import { glMatrix, mat3, mat4, quat, vec3 } from "gl-matrix";
import { splitmix } from "./random.mjs";
import * as plain64 from "./plain.mjs?f64";
import * as plain32 from "./plain.mjs?f32";

glMatrix.setMatrixArrayType(Array); // float64

// This package, loaded only in the process that measures it (see main): a
// process that has grown wasm memory has detached an ArrayBuffer, and V8 then
// checks every typed-array access of optimised JS for detachment, which made
// the plain JS loops up to 2x slower (quaternion -> matrix 3.6 -> 7.0 ns).
let rotations = null;

export const OPS = [
  { key: "q2m", in: 4, label: "quaternion → matrix", out: 9 },
  { key: "m2q", in: 9, label: "matrix → quaternion", out: 4 },
  { key: "qmul", in: 8, label: "quaternion · quaternion", out: 4 },
  { key: "rotate", in: 7, label: "rotate a vector", out: 3 },
  { key: "slerp", in: 8, label: "slerp", out: 4 },
  { key: "e2q", in: 3, label: "Euler ZYX → quaternion", out: 4 },
  { key: "q2e", in: 4, label: "quaternion → Euler ZYX", out: 3 },
  { key: "tpoints", in: 19, label: "transform a point (4×4)", out: 3 },
];
const T = plain64.T; // slerp parameter

// ---------------------------------------------------------------------------
// data: N random rotations (deterministic), in every layout a column may want


export function makeData(n) {
  const rnd = splitmix(0x5eed0006);
  const q = new Float64Array(4 * n), q2 = new Float64Array(4 * n);
  const m = new Float64Array(9 * n), mc = new Float64Array(9 * n);
  const v = new Float64Array(3 * n), e = new Float64Array(3 * n), eDeg = new Float64Array(3 * n);
  const unit = (out, j) => { // Shoemake: uniform unit quaternion, x, y, z, w
    const u1 = rnd(), u2 = rnd(), u3 = rnd(), a = Math.sqrt(1 - u1), b = Math.sqrt(u1), tau = 2 * Math.PI;
    out[j] = a * Math.sin(tau * u2); out[j + 1] = a * Math.cos(tau * u2);
    out[j + 2] = b * Math.sin(tau * u3); out[j + 3] = b * Math.cos(tau * u3);
  };
  for (let i = 0; i < n; i++) {
    unit(q, 4 * i);
    unit(q2, 4 * i);
    const [x, y, z, w] = q.subarray(4 * i, 4 * i + 4);
    const r = [
      1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ];
    for (let k = 0; k < 9; k++) {
      m[9 * i + k] = r[k];
      mc[9 * i + 3 * (k % 3) + Math.floor(k / 3)] = r[k];
    }
    for (let k = 0; k < 3; k++) v[3 * i + k] = 2 * rnd() - 1;
    // ZYX angles (a, b, c): R = Rz(a) Ry(b) Rx(c)
    e[3 * i] = (2 * rnd() - 1) * Math.PI;
    e[3 * i + 1] = (rnd() - 0.5) * Math.PI;
    e[3 * i + 2] = (2 * rnd() - 1) * Math.PI;
    // gl-matrix's fromEuler takes degrees, x, y, z: give it its native input
    eDeg[3 * i] = (e[3 * i + 2] * 180) / Math.PI;
    eDeg[3 * i + 1] = (e[3 * i + 1] * 180) / Math.PI;
    eDeg[3 * i + 2] = (e[3 * i] * 180) / Math.PI;
  }
  // Affine 4×4 transforms T·R·S, column-major (three.js Matrix4.elements, gl-matrix
  // mat4): the rotations of q, scales in [0.5, 2], translations in [-10, 10]; from a
  // stream of their own, so the other data stay as they were.
  const rnd4 = splitmix(0x5eed0015);
  const m4 = new Float64Array(16 * n);
  for (let i = 0; i < n; i++) {
    const s = [0.5 + 1.5 * rnd4(), 0.5 + 1.5 * rnd4(), 0.5 + 1.5 * rnd4()];
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m4[16 * i + 4 * c + r] = m[9 * i + 3 * r + c] * s[c];
    for (let r = 0; r < 3; r++) m4[16 * i + 12 + r] = 20 * rnd4() - 10;
    m4[16 * i + 15] = 1;
  }
  const f64 = { q, q2, m, mc, v, e, m4 };
  const f32 = Object.fromEntries(Object.entries(f64).map(([k, a]) => [k, Float32Array.from(a)]));
  const out = { 3: new Float64Array(3 * n), 4: new Float64Array(4 * n), 9: new Float64Array(9 * n) };
  const out32 = { 3: new Float32Array(3 * n), 4: new Float32Array(4 * n), 9: new Float32Array(9 * n) };
  return { n, f64, f32, eDeg, out, out32 };
}

// ---------------------------------------------------------------------------
// columns (adapters)

let sink; // keeps results alive, so no call can be optimised away

// This package's batch API: one call for all N elements (the copies across the
// wasm boundary included: that is the API). Without `out` the call allocates its
// result; with `out` (preallocated here, once) it allocates nothing.
const batch = (precision, withOut) => (op, d) => {
  const a = d[precision];
  const { convert, composeQuaternions, rotateVectors, slerpQuaternions, transformPoints } = rotations;
  const into = withOut ? { out: (precision === "f64" ? d.out : d.out32)[OPS.find((o) => o.key === op).out] } : undefined;
  switch (op) {
    case "q2m": return () => (sink = convert(a.q, "quaternion", "matrix", into));
    case "m2q": return () => (sink = convert(a.m, "matrix", "quaternion", into));
    case "qmul": return () => (sink = composeQuaternions(a.q, a.q2, into));
    case "rotate": return () => (sink = rotateVectors(a.q, a.v, into));
    case "slerp": return () => (sink = slerpQuaternions(a.q, a.q2, T, into));
    case "e2q": return () => (sink = convert(a.e, "euler-ZYX", "quaternion", into));
    case "q2e": return () => (sink = convert(a.q, "quaternion", "euler-ZYX", into));
    case "tpoints": return () => (sink = transformPoints(a.m4, a.v, { layout: "column-major", ...into }));
  }
  return null;
};

// This package's zero-copy API: inputs and outputs live in wasm memory
// (WasmArray), filled once here; the timed closure only runs the kernel.
const wasmArrays = (precision) => (op, d) => {
  const { WasmArray, convertInto, composeQuaternionsInto, rotateVectorsInto, slerpQuaternionsInto, transformPointsInto } = rotations;
  const type = precision === "f64" ? "float64" : "float32";
  const a = d[precision];
  const put = (values) => WasmArray.from(values);
  const out = new WasmArray(d.n * OPS.find((o) => o.key === op).out, type);
  const q = put(a.q), q2 = put(a.q2), m = put(a.m), v = put(a.v), e = put(a.e), m4 = put(a.m4);
  const run = {
    q2m: () => convertInto(q, "quaternion", out, "matrix"),
    m2q: () => convertInto(m, "matrix", out, "quaternion"),
    qmul: () => composeQuaternionsInto(q, q2, out),
    rotate: () => rotateVectorsInto(q, v, out),
    slerp: () => slerpQuaternionsInto(q, q2, T, out),
    e2q: () => convertInto(e, "euler-ZYX", out, "quaternion"),
    q2e: () => convertInto(q, "quaternion", out, "euler-ZYX"),
    tpoints: () => transformPointsInto(m4, v, out, { layout: "column-major" }),
  }[op];
  return () => { run(); return (sink = out.array); };
};

// This package's object API, per element: a Rotation made from the flat input
// and the call (nothing to free: a Rotation is a plain JS value). The per-call
// comparison with three.js, a new object per call, is bench/speed/objects.mjs.
function objectApi(op, d) {
  const { Rotation } = rotations;
  const { q, q2, m, v, e } = d.f64;
  const n = d.n;
  const out = d.out[OPS.find((o) => o.key === op).out];
  const quatAt = (a, i) => Rotation.fromQuaternion([a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]]);
  switch (op) {
    case "q2m": return () => {
      for (let i = 0; i < n; i++) out.set(quatAt(q, i).toMatrixArray(), 9 * i);
      return out;
    };
    case "m2q": return () => {
      for (let i = 0; i < n; i++) out.set(Rotation.fromMatrix(m.subarray(9 * i, 9 * i + 9)).toQuaternionArray(), 4 * i);
      return out;
    };
    case "qmul": return () => {
      for (let i = 0; i < n; i++) out.set(quatAt(q, i).compose(quatAt(q2, i)).toQuaternionArray(), 4 * i);
      return out;
    };
    case "rotate": return () => {
      for (let i = 0; i < n; i++) out.set(quatAt(q, i).apply([v[3 * i], v[3 * i + 1], v[3 * i + 2]]), 3 * i);
      return out;
    };
    case "slerp": return () => {
      for (let i = 0; i < n; i++) out.set(quatAt(q, i).slerp(quatAt(q2, i), T).toQuaternionArray(), 4 * i);
      return out;
    };
    case "e2q": return () => {
      for (let i = 0; i < n; i++) {
        out.set(Rotation.fromEuler("ZYX", [e[3 * i], e[3 * i + 1], e[3 * i + 2]]).toQuaternionArray(), 4 * i);
      }
      return out;
    };
    case "q2e": return () => {
      for (let i = 0; i < n; i++) out.set(quatAt(q, i).toEuler("ZYX").angles, 3 * i);
      return out;
    };
  }
  return null;
}

// The plain loops of one precision (a module instance of plain.mjs per array
// type), over d.f64 or d.f32 into the preallocated outputs of that type.
const plainLoops = { f64: plain64, f32: plain32 };
const plainJs = (precision) => (op, d) => {
  const p = plainLoops[precision];
  const { q, q2, m, v, e, m4 } = d[precision];
  const out = precision === "f64" ? d.out : d.out32;
  const n = d.n;
  switch (op) {
    case "q2m": { const o = out[9]; return () => p.plainQuaternionsToMatrices(q, o, n); }
    case "m2q": { const o = out[4]; return () => p.plainMatricesToQuaternions(m, o, n); }
    case "qmul": { const o = out[4]; return () => p.plainCompose(q, q2, o, n); }
    case "rotate": { const o = out[3]; return () => p.plainRotate(q, v, o, n); }
    case "slerp": { const o = out[4]; return () => p.plainSlerp(q, q2, o, n); }
    case "e2q": { const o = out[4]; return () => p.plainEulerToQuaternions(e, o, n); }
    case "q2e": { const o = out[3]; return () => p.plainQuaternionsToEuler(q, o, n); }
    case "tpoints": { const o = out[3]; return () => p.plainTransformPoints(m4, v, o, n); }
  }
  return null;
};

// gl-matrix (float64 mode): scratch objects filled from the flat arrays, the
// library call, the result copied out. It has no quaternion -> Euler. Top-level
// loops of their arrays, like the plain JS ones.
const gl = {
  qa: quat.create(), qb: quat.create(), qo: quat.create(), m3: mat3.create(), m4: mat4.create(),
  va: vec3.create(), vo: vec3.create(),
};
function glLoad4(dst, src, j) { dst[0] = src[j]; dst[1] = src[j + 1]; dst[2] = src[j + 2]; dst[3] = src[j + 3]; }
function glStore(o, src, j, k) { for (let c = 0; c < k; c++) o[j + c] = src[c]; }
function glQuaternionsToMatrices(q, o, n) {
  const { qa, m3 } = gl;
  for (let i = 0; i < n; i++) { glLoad4(qa, q, 4 * i); mat3.fromQuat(m3, qa); glStore(o, m3, 9 * i, 9); }
  return o;
}
function glMatricesToQuaternions(mc, o, n) {
  const { qo, m3 } = gl;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 9; c++) m3[c] = mc[9 * i + c];
    quat.fromMat3(qo, m3); glStore(o, qo, 4 * i, 4);
  }
  return o;
}
function glCompose(q, q2, o, n) {
  const { qa, qb, qo } = gl;
  for (let i = 0; i < n; i++) { glLoad4(qa, q, 4 * i); glLoad4(qb, q2, 4 * i); quat.multiply(qo, qa, qb); glStore(o, qo, 4 * i, 4); }
  return o;
}
function glRotate(q, v, o, n) {
  const { qa, va, vo } = gl;
  for (let i = 0; i < n; i++) {
    glLoad4(qa, q, 4 * i); va[0] = v[3 * i]; va[1] = v[3 * i + 1]; va[2] = v[3 * i + 2];
    vec3.transformQuat(vo, va, qa); glStore(o, vo, 3 * i, 3);
  }
  return o;
}
function glSlerp(q, q2, o, n) {
  const { qa, qb, qo } = gl;
  for (let i = 0; i < n; i++) { glLoad4(qa, q, 4 * i); glLoad4(qb, q2, 4 * i); quat.slerp(qo, qa, qb, T); glStore(o, qo, 4 * i, 4); }
  return o;
}
function glEulerToQuaternions(deg, o, n) {
  const { qo } = gl;
  for (let i = 0; i < n; i++) { quat.fromEuler(qo, deg[3 * i], deg[3 * i + 1], deg[3 * i + 2], "zyx"); glStore(o, qo, 4 * i, 4); }
  return o;
}
function glTransformPoints(m4, v, o, n) {
  const { m4: m, va, vo } = gl;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 16; c++) m[c] = m4[16 * i + c];
    va[0] = v[3 * i]; va[1] = v[3 * i + 1]; va[2] = v[3 * i + 2];
    vec3.transformMat4(vo, va, m); glStore(o, vo, 3 * i, 3);
  }
  return o;
}
function glMatrixColumn(op, d) {
  const { q, q2, mc, v, m4 } = d.f64;
  const n = d.n;
  switch (op) {
    case "q2m": { const o = d.out[9]; return () => glQuaternionsToMatrices(q, o, n); }
    case "m2q": { const o = d.out[4]; return () => glMatricesToQuaternions(mc, o, n); }
    case "qmul": { const o = d.out[4]; return () => glCompose(q, q2, o, n); }
    case "rotate": { const o = d.out[3]; return () => glRotate(q, v, o, n); }
    case "slerp": { const o = d.out[4]; return () => glSlerp(q, q2, o, n); }
    case "e2q": { const o = d.out[4], deg = d.eDeg; return () => glEulerToQuaternions(deg, o, n); }
    case "tpoints": { const o = d.out[3]; return () => glTransformPoints(m4, v, o, n); }
  }
  return null;
}

// three.js: scratch objects with fromArray/toArray on the flat arrays (its own
// idiom for buffers); matrices through Matrix4 and Matrix3 (column-major).
const three = {
  qa: new THREE.Quaternion(), qb: new THREE.Quaternion(), qo: new THREE.Quaternion(),
  m4: new THREE.Matrix4(), m3: new THREE.Matrix3(), va: new THREE.Vector3(), eu: new THREE.Euler(),
};
function threeQuaternionsToMatrices(q, o, n) {
  const { qa, m4, m3 } = three;
  for (let i = 0; i < n; i++) m3.setFromMatrix4(m4.makeRotationFromQuaternion(qa.fromArray(q, 4 * i))).toArray(o, 9 * i);
  return o;
}
function threeMatricesToQuaternions(mc, o, n) {
  const { qo, m4, m3 } = three;
  for (let i = 0; i < n; i++) qo.setFromRotationMatrix(m4.setFromMatrix3(m3.fromArray(mc, 9 * i))).toArray(o, 4 * i);
  return o;
}
function threeCompose(q, q2, o, n) {
  const { qa, qb, qo } = three;
  for (let i = 0; i < n; i++) qo.multiplyQuaternions(qa.fromArray(q, 4 * i), qb.fromArray(q2, 4 * i)).toArray(o, 4 * i);
  return o;
}
function threeRotate(q, v, o, n) {
  const { qa, va } = three;
  for (let i = 0; i < n; i++) va.fromArray(v, 3 * i).applyQuaternion(qa.fromArray(q, 4 * i)).toArray(o, 3 * i);
  return o;
}
function threeSlerp(q, q2, o, n) {
  const { qa, qb, qo } = three;
  for (let i = 0; i < n; i++) qo.slerpQuaternions(qa.fromArray(q, 4 * i), qb.fromArray(q2, 4 * i), T).toArray(o, 4 * i);
  return o;
}
function threeEulerToQuaternions(e, o, n) {
  const { qo, eu } = three;
  for (let i = 0; i < n; i++) {
    eu.set(e[3 * i + 2], e[3 * i + 1], e[3 * i], "ZYX"); // three's Euler holds x, y, z
    qo.setFromEuler(eu).toArray(o, 4 * i);
  }
  return o;
}
function threeQuaternionsToEuler(q, o, n) {
  const { qa, eu } = three;
  for (let i = 0; i < n; i++) {
    eu.setFromQuaternion(qa.fromArray(q, 4 * i), "ZYX");
    o[3 * i] = eu.z; o[3 * i + 1] = eu.y; o[3 * i + 2] = eu.x;
  }
  return o;
}
function threeTransformPoints(m4, v, o, n) {
  const { m4: m, va } = three;
  for (let i = 0; i < n; i++) va.fromArray(v, 3 * i).applyMatrix4(m.fromArray(m4, 16 * i)).toArray(o, 3 * i);
  return o;
}
function threeColumn(op, d) {
  const { q, q2, mc, v, e, m4 } = d.f64;
  const n = d.n;
  switch (op) {
    case "q2m": { const o = d.out[9]; return () => threeQuaternionsToMatrices(q, o, n); }
    case "m2q": { const o = d.out[4]; return () => threeMatricesToQuaternions(mc, o, n); }
    case "qmul": { const o = d.out[4]; return () => threeCompose(q, q2, o, n); }
    case "rotate": { const o = d.out[3]; return () => threeRotate(q, v, o, n); }
    case "slerp": { const o = d.out[4]; return () => threeSlerp(q, q2, o, n); }
    case "e2q": { const o = d.out[4]; return () => threeEulerToQuaternions(e, o, n); }
    case "q2e": { const o = d.out[3]; return () => threeQuaternionsToEuler(q, o, n); }
    case "tpoints": { const o = d.out[3]; return () => threeTransformPoints(m4, v, o, n); }
  }
  return null;
}

// The memory floor of an op: a copy (`TypedArray.prototype.set`, a memmove) that
// reads and writes as many bytes in total as the op does, (in + out) / 2 numbers
// per element, between two preallocated arrays of the op's element type. No loop
// over the same data can be faster than moving its bytes.
const floors = new Map();
const memoryFloor = (precision) => (op, d) => {
  const spec = OPS.find((o) => o.key === op);
  const size = precision === "f64" ? 8 : 4;
  const bytes = Math.round(((spec.in + spec.out) * size * d.n) / 2);
  const key = `${precision} ${bytes}`;
  if (!floors.has(key)) {
    const src = new Uint8Array(bytes).map((_, i) => (i * 2654435761) >>> 24);
    floors.set(key, [src, new Uint8Array(bytes)]);
  }
  const [src, dst] = floors.get(key);
  return () => { dst.set(src); return (sink = dst); };
};

export const COLUMNS = [
  { name: "rotations batch f64", group: "rotations", make: batch("f64", false) },
  { name: "rotations batch f32", group: "rotations", make: batch("f32", false) },
  { name: "rotations batch f64 { out }", group: "rotations", make: batch("f64", true) },
  { name: "rotations batch f32 { out }", group: "rotations", make: batch("f32", true) },
  { name: "rotations WasmArray f64", group: "rotations", make: wasmArrays("f64") },
  { name: "rotations WasmArray f32", group: "rotations", make: wasmArrays("f32") },
  { name: "rotations object API", group: "rotations", make: objectApi },
  { name: "plain JS", group: "peer", make: plainJs("f64") },
  { name: "plain JS f32", group: "peer-f32", make: plainJs("f32") },
  { name: "gl-matrix", group: "peer", make: glMatrixColumn, layouts: { q2m: "column-major" } },
  { name: "three.js", group: "peer", make: threeColumn, layouts: { q2m: "column-major" } },
  { name: "memory floor f64", group: "floor", make: memoryFloor("f64"), check: false },
  { name: "memory floor f32", group: "floor", make: memoryFloor("f32"), check: false },
];

// ---------------------------------------------------------------------------
// a check that every column computes the same thing (adapter mistakes give O(1)
// differences; f32 and formula differences stay far below CHECK_TOLERANCE)

const CHECK_N = 1000;
const CHECK_TOLERANCE = 1e-4;

function deviation(op, ref, out, layout) {
  let worst = 0;
  const n = ref.length / OPS.find((o) => o.key === op).out;
  for (let i = 0; i < n; i++) {
    let d = 0;
    if (op === "q2m") {
      for (let k = 0; k < 9; k++) {
        const kk = layout === "column-major" ? 3 * (k % 3) + Math.floor(k / 3) : k;
        d = Math.max(d, Math.abs(ref[9 * i + k] - out[9 * i + kk]));
      }
    } else if (op === "rotate" || op === "q2e" || op === "tpoints") {
      for (let k = 0; k < 3; k++) {
        const x = Math.abs(ref[3 * i + k] - out[3 * i + k]);
        d = Math.max(d, op === "q2e" ? Math.min(x, Math.abs(2 * Math.PI - x)) : x);
      }
    } else { // quaternions: q and -q are the same rotation
      let plus = 0, minus = 0;
      for (let k = 0; k < 4; k++) {
        plus = Math.max(plus, Math.abs(ref[4 * i + k] - out[4 * i + k]));
        minus = Math.max(minus, Math.abs(ref[4 * i + k] + out[4 * i + k]));
      }
      d = Math.min(plus, minus);
    }
    if (!(d <= worst)) worst = Number.isNaN(d) ? NaN : d;
    if (Number.isNaN(worst)) break;
  }
  return worst;
}

function check(log) {
  const d = makeData(CHECK_N);
  const result = {};
  for (const op of OPS) {
    let ref = null;
    result[op.key] = {};
    for (const c of COLUMNS) {
      if (c.check === false) continue;
      let out;
      try {
        const run = c.make(op.key, d);
        if (!run) continue;
        out = Float64Array.from(run());
      } catch (e) {
        result[op.key][c.name] = { error: String(e?.message ?? e) };
        continue;
      }
      if (!ref) ref = out;
      const dev = deviation(op.key, ref, out, c.layouts?.[op.key]);
      result[op.key][c.name] = dev;
      if (!(dev <= CHECK_TOLERANCE)) {
        log(`WARNING: ${c.name} ${op.label} differs from ${COLUMNS[0].name} by ${dev}`);
      }
    }
  }
  return result;
}

// ---------------------------------------------------------------------------
// the measuring loop

const MIN_REP_NS = 30e6; // each rep runs a column long enough for the clock: >= 30 ms
const WARMUP_NS = 50e6; // and the warm-up at least this long (JIT tiers)

const now = () => process.hrtime.bigint();
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

function measure(n, reps, log, columns) {
  const d = makeData(n);
  const ops = {};
  for (const op of OPS) {
    const runs = columns.map((c) => {
      try {
        return c.make(op.key, d);
      } catch (e) {
        return { error: String(e?.message ?? e) };
      }
    });
    const calls = runs.map(() => 1);
    const errors = runs.map((r) => (r && r.error) || null);
    // warm-up: at least WARMUP_NS per column (and once), then calls per rep
    runs.forEach((run, c) => {
      if (typeof run !== "function") return;
      try {
        let spent = 0n, k = 0, last = 0n;
        while (k < 1 || spent < BigInt(WARMUP_NS)) {
          const t0 = now(); run(); last = now() - t0; spent += last; k++;
        }
        calls[c] = Math.max(1, Math.ceil(MIN_REP_NS / Math.max(1, Number(last))));
      } catch (e) {
        errors[c] = String(e?.message ?? e);
      }
    });
    const times = runs.map(() => []);
    for (let rep = 0; rep < reps; rep++) {
      for (let j = 0; j < runs.length; j++) {
        const c = (j + rep) % runs.length; // rotate the order, so no column always goes first
        if (typeof runs[c] !== "function" || errors[c]) continue;
        const t0 = now();
        for (let k = 0; k < calls[c]; k++) runs[c]();
        times[c].push(Number(now() - t0) / (calls[c] * n));
      }
    }
    const ns = {};
    columns.forEach((c, k) => {
      ns[c.name] = errors[k] ? { error: errors[k] } : typeof runs[k] === "function" ? median(times[k]) : null;
    });
    const samples = Object.fromEntries(columns.map((c, k) => [c.name, times[k]]));
    ops[op.key] = { label: op.label, ns, samples };
    log(`node N=${n} ${op.label}: ` + columns.map((c) => {
      const x = ns[c.name];
      return `${c.name} ${x === null ? "n/a" : typeof x === "number" ? x.toFixed(1) : "error"}`;
    }).join(", "));
  }
  return { n, reps, ops };
}

// `main` measures this package's columns (after the agreement check) and runs
// the JS peers' columns in a child process that never loads it; the two
// results are merged into one document.
async function main() {
  const args = process.argv.slice(2);
  const outPath = args[0];
  if (!outPath) throw new Error("usage: node bench/speed/node.mjs OUT.json [--reps-small R] [--reps-large R] [--sizes N,N]");
  const opt = (name, dflt) => {
    const k = args.indexOf(name);
    return k >= 0 ? args[k + 1] : dflt;
  };
  const repsSmall = Number(opt("--reps-small", "11"));
  const repsLarge = Number(opt("--reps-large", "7"));
  const sizes = opt("--sizes", "10000,1000000").split(",").map(Number);
  const group = opt("--group", "all"); // all, rotations or peer
  const only = opt("--ops", null); // e.g. tpoints,rotate: measure these ops only
  if (only) {
    const keep = new Set(only.split(","));
    for (let k = OPS.length - 1; k >= 0; k--) if (!keep.has(OPS[k].key)) OPS.splice(k, 1);
  }
  const log = (s) => console.error(s);
  const measureAll = (columns) =>
    sizes.map((n) => measure(n, n <= 100000 ? repsSmall : repsLarge, log, columns));
  if (group === "peer") {
    const results = measureAll(COLUMNS.filter((c) => c.group !== "rotations"));
    writeFileSync(outPath, JSON.stringify({ loadavg: loadavg(), sizes: results }) + "\n");
    return;
  }
  const loadBefore = loadavg();
  let peers = null;
  if (group === "all") {
    const peerPath = join(tmpdir(), `rotations-bench-peers-${process.pid}.json`);
    const child = spawnSync(process.execPath, [process.argv[1], peerPath, ...args.slice(1), "--group", "peer"], {
      stdio: ["ignore", "inherit", "inherit"],
    });
    if (child.status !== 0) throw new Error(`the JS peers' process failed (${child.status ?? child.signal})`);
    peers = JSON.parse(readFileSync(peerPath, "utf8"));
    rmSync(peerPath);
  }
  rotations = await import("../../pkg/dist/node.js");
  const agreement = check(log);
  const results = measureAll(COLUMNS.filter((c) => c.group === "rotations"));
  if (peers) {
    results.forEach((size, k) => {
      for (const [key, op] of Object.entries(size.ops)) {
        const other = peers.sizes[k].ops[key];
        Object.assign(op.ns, other.ns);
        Object.assign(op.samples, other.samples);
      }
    });
  }
  const doc = {
    node: process.version,
    loadavg: { before: loadBefore, after: loadavg() }, // 1, 5, 15 minutes: other work on the machine
    columns: COLUMNS.map((c) => ({ name: c.name, group: c.group })),
    ops: OPS,
    check: { n: CHECK_N, tolerance: CHECK_TOLERANCE, reference: COLUMNS[0].name, max_deviation: agreement },
    sizes: results,
  };
  writeFileSync(outPath, JSON.stringify(doc, null, 1) + "\n");
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
