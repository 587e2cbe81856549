// The object API against three.js, per call: ns per call in one Node process, a
// new result object per call as an app makes (three.js: `new THREE.Quaternion()
// .multiplyQuaternions(a, b)` and so on; this package: `a.compose(b)`), over the
// same 1,024 inputs cycled. Columns interleaved: every rep times every column of
// an op, in a rotating order; the times are the medians of the reps, and the
// ratio is the median of the reps' ratios (each rep times both libraries back to
// back, so a change in the machine's load between reps cancels). CPU time of the
// process, not wall-clock time. Nothing here asserts a time.
//
//   node bench/speed/objects.mjs [OUT.json] [--reps 21] [--only op,op]
//   (or imported: measureObjects({ reps }) -> the same document)

import { writeFileSync } from "node:fs";
import { loadavg } from "node:os";
import * as THREE from "three";
import { splitmix } from "./random.mjs";

export const OBJECT_OPS = [
  { key: "e2q", label: "Euler ZYX → quaternion", target: 1,
    rotations: "`Rotation.fromEuler(\"ZYX\", [z, y, x])`",
    three: "`new Quaternion().setFromEuler(new Euler(x, y, z, \"ZYX\"))`" },
  { key: "q2e", label: "quaternion → Euler ZYX", target: 1,
    rotations: "`r.toEuler(\"ZYX\")`", three: "`new Euler().setFromQuaternion(q, \"ZYX\")`" },
  { key: "q2m", label: "quaternion → matrix", target: 1,
    rotations: "`r.toMatrix()` (three rows)", three: "`new Matrix4().makeRotationFromQuaternion(q)`" },
  { key: "m2q", label: "matrix (rows) → quaternion", target: 1,
    rotations: "`Rotation.fromMatrix(rows)`", three: "`new Quaternion().setFromRotationMatrix(m4)`" },
  { key: "compose", label: "compose", target: 2,
    rotations: "`a.compose(b)`", three: "`new Quaternion().multiplyQuaternions(a, b)`" },
  { key: "apply", label: "rotate a vector", target: 2,
    rotations: "`r.apply(v)` (v an array or a `Vector3`)", three: "`v.clone().applyQuaternion(q)`" },
  { key: "slerp", label: "slerp", target: 1,
    rotations: "`a.slerp(b, 0.3)`", three: "`new Quaternion().slerpQuaternions(a, b, 0.3)`" },
  { key: "angle", label: "angle between", target: 2,
    rotations: "`a.angleTo(b)`", three: "`a.angleTo(b)`" },
  { key: "inverse", label: "inverse", target: 2,
    rotations: "`r.inverse()`", three: "`q.clone().invert()`" },
];

const COUNT = 1024; // inputs, cycled (a power of two: i & MASK)
const MASK = COUNT - 1;
const T = 0.3;
const CALLS = 2048; // calls per timed batch: COUNT·2, each input twice


/** The inputs both libraries start from, each in its own objects. */
function inputs(Rotation) {
  const rnd = splitmix(0x0b1ec7);
  const unit = () => {
    const u1 = rnd(), u2 = rnd(), u3 = rnd(), a = Math.sqrt(1 - u1), b = Math.sqrt(u1), tau = 2 * Math.PI;
    return [a * Math.sin(tau * u2), a * Math.cos(tau * u2), b * Math.sin(tau * u3), b * Math.cos(tau * u3)];
  };
  const d = { r: [], r2: [], rows: [], v: [], angles: [], tq: [], tq2: [], tm: [], tv: [], te: [] };
  for (let i = 0; i < COUNT; i++) {
    const a = Rotation.fromQuaternion(unit()), b = Rotation.fromQuaternion(unit());
    d.r.push(a);
    d.r2.push(b);
    d.rows.push(a.toMatrix());
    d.v.push([2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1]);
    // ZYX angles [z, y, x]: R = Rz(z) Ry(y) Rx(x)
    d.angles.push([(2 * rnd() - 1) * Math.PI, (rnd() - 0.5) * Math.PI, (2 * rnd() - 1) * Math.PI]);
    const tq = new THREE.Quaternion(a.x, a.y, a.z, a.w);
    d.tq.push(tq);
    d.tq2.push(new THREE.Quaternion(b.x, b.y, b.z, b.w));
    d.tm.push(new THREE.Matrix4().makeRotationFromQuaternion(tq));
    const v = d.v[i];
    d.tv.push(new THREE.Vector3(v[0], v[1], v[2]));
    const e = d.angles[i];
    d.te.push([e[2], e[1], e[0]]); // three.js Euler(x, y, z)
  }
  return d;
}

let sink = 0; // every call's result is read, so none can be optimised away
// ... and kept, as an app keeps what it computes: a result that does not escape
// would let V8 remove the allocation altogether (three.js's `new Quaternion()`
// then costs nothing, which no app sees).
const keep = new Array(COUNT).fill(null);

// One function per op and library, each running CALLS calls from `start`. They
// are separate top-level functions so that V8 optimises each on its own.
const ROTATIONS = {
  e2q(d, Rotation, start) {
    const { angles } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = Rotation.fromEuler("ZYX", angles[i & MASK]); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  q2e(d, Rotation, start) {
    const { r } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].toEuler("ZYX"); keep[i & MASK] = o; s += o.angles[0]; }
    return s;
  },
  q2m(d, Rotation, start) {
    const { r } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].toMatrix(); keep[i & MASK] = o; s += o[0][0]; }
    return s;
  },
  m2q(d, Rotation, start) {
    const { rows } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = Rotation.fromMatrix(rows[i & MASK]); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  compose(d, Rotation, start) {
    const { r, r2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].compose(r2[i & MASK]); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  apply(d, Rotation, start) {
    const { r, v } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].apply(v[i & MASK]); keep[i & MASK] = o; s += o[0]; }
    return s;
  },
  slerp(d, Rotation, start) {
    const { r, r2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].slerp(r2[i & MASK], T); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  angle(d, Rotation, start) {
    const { r, r2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) s += r[i & MASK].angleTo(r2[i & MASK]);
    return s;
  },
  inverse(d, Rotation, start) {
    const { r } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = r[i & MASK].inverse(); keep[i & MASK] = o; s += o.w; }
    return s;
  },
};

const THREE_JS = {
  e2q(d, start) {
    const { te } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) {
      const e = te[i & MASK];
      { const o = new THREE.Quaternion().setFromEuler(new THREE.Euler(e[0], e[1], e[2], "ZYX")); keep[i & MASK] = o; s += o.w; }
    }
    return s;
  },
  q2e(d, start) {
    const { tq } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = new THREE.Euler().setFromQuaternion(tq[i & MASK], "ZYX"); keep[i & MASK] = o; s += o.z; }
    return s;
  },
  q2m(d, start) {
    const { tq } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = new THREE.Matrix4().makeRotationFromQuaternion(tq[i & MASK]); keep[i & MASK] = o; s += o.elements[0]; }
    return s;
  },
  m2q(d, start) {
    const { tm } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = new THREE.Quaternion().setFromRotationMatrix(tm[i & MASK]); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  compose(d, start) {
    const { tq, tq2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = new THREE.Quaternion().multiplyQuaternions(tq[i & MASK], tq2[i & MASK]); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  apply(d, start) {
    const { tq, tv } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = tv[i & MASK].clone().applyQuaternion(tq[i & MASK]); keep[i & MASK] = o; s += o.x; }
    return s;
  },
  slerp(d, start) {
    const { tq, tq2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = new THREE.Quaternion().slerpQuaternions(tq[i & MASK], tq2[i & MASK], T); keep[i & MASK] = o; s += o.w; }
    return s;
  },
  angle(d, start) {
    const { tq, tq2 } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) s += tq[i & MASK].angleTo(tq2[i & MASK]);
    return s;
  },
  inverse(d, start) {
    const { tq } = d;
    let s = 0;
    for (let i = start; i < start + CALLS; i++) { const o = tq[i & MASK].clone().invert(); keep[i & MASK] = o; s += o.w; }
    return s;
  },
};

// CPU time of this process (user + system), not wall-clock time: on a shared
// machine the time other processes take the CPU is not the code's cost.
const now = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) * 1000; // ns
};
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

const BATCHES_PER_REP = 20; // one rep: 20 × 2,048 calls (about 1-10 ms per column)
const WARMUP_BATCHES = 400;

/** ns per call of each op for both libraries: medians over `reps` interleaved reps. */
export function measureObjects(Rotation, { reps = 61, only = null, log = () => {} } = {}) {
  const d = inputs(Rotation);
  const ops = [];
  for (const op of OBJECT_OPS) {
    if (only && !only.includes(op.key)) continue;
    const ours = ROTATIONS[op.key], theirs = THREE_JS[op.key];
    const columns = [(start) => ours(d, Rotation, start), (start) => theirs(d, start)];
    for (const run of columns) for (let b = 0; b < WARMUP_BATCHES; b++) sink += run(b * CALLS);
    const times = [[], []];
    for (let rep = 0; rep < reps; rep++) {
      for (let j = 0; j < 2; j++) {
        const c = (j + rep) % 2;
        const t0 = now();
        for (let b = 0; b < BATCHES_PER_REP; b++) sink += columns[c](b * CALLS);
        times[c].push((now() - t0) / (BATCHES_PER_REP * CALLS));
      }
    }
    const [r, t] = times.map(median);
    const ratio = median(times[0].map((x, k) => x / times[1][k]));
    const row = { key: op.key, label: op.label, target: op.target, rotations: r, three: t, ratio,
      met: ratio <= op.target, rotations_call: op.rotations, three_call: op.three,
      samples: { rotations: times[0], three: times[1] } };
    ops.push(row);
    log(`object API ${op.label}: rotations ${r.toFixed(1)} ns, three.js ${t.toFixed(1)} ns, ` +
      `ratio ${ratio.toFixed(2)} (target ≤ ${op.target}×: ${row.met ? "met" : "not met"})`);
  }
  if (!Number.isFinite(sink)) log("(sink is not finite)");
  return { node: process.version, three: THREE.REVISION, reps, calls_per_batch: CALLS,
    batches_per_rep: BATCHES_PER_REP, inputs: COUNT, ops };
}

async function main() {
  const args = process.argv.slice(2);
  const opt = (name, dflt) => {
    const k = args.indexOf(name);
    return k >= 0 ? args[k + 1] : dflt;
  };
  const outPath = args[0] && !args[0].startsWith("--") ? args[0] : null;
  const reps = Number(opt("--reps", "61"));
  const only = opt("--only", null)?.split(",") ?? null;
  const { Rotation } = await import("../../pkg/dist/node.js");
  const loadBefore = loadavg();
  const doc = measureObjects(Rotation, { reps, only, log: (s) => console.error(s) });
  doc.loadavg = { before: loadBefore, after: loadavg() };
  if (outPath) writeFileSync(outPath, JSON.stringify(doc, null, 1) + "\n");
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
