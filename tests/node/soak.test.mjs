// Memory soak of the npm package's Node entry (pkg/dist/node.js), issue 11:
// a million Rotations made and used without any free() (a Rotation is a JS
// value holding no wasm memory), a million small batch calls (every batch
// function, the zero-copy WasmArray ones, keyframe sampling and refused
// input), and WasmArrays, Slerps and RotationSplines dropped without free()
// for the FinalizationRegistry to reclaim. Each phase runs in two halves; the
// wasm memory after the second half must equal the memory after the first:
// no leak per call.
//
//   make test-soak        (node --expose-gc; builds pkg/ first)
//   ROTATIONS_SOAK_COUNT=100000 node --expose-gc --test tests/node/soak.test.mjs
//
// How the memory is reached: the package keeps its wasm instance private (no
// `memory` export). The Node entry instantiates synchronously with
// `new WebAssembly.Instance(...)` (the glue's initSync) while it is imported,
// so this file wraps that constructor for the duration of the import and
// keeps the instance's `exports.memory`; and it checks that this is the very
// memory the API uses: the glue's own initSync(), called again, returns the
// exports it holds. (Instantiating rotations_bg.wasm a second time would
// measure a different instance from the one the calls use.)
import { test, before } from "node:test";
import assert from "node:assert/strict";

const COUNT = Number(process.env.ROTATIONS_SOAK_COUNT ?? 1_000_000);
const HALF = COUNT / 2;
let mod, memory;

const bytes = () => memory.buffer.byteLength;
const mib = (n) => `${n} B (${(n / 1048576).toFixed(2)} MiB)`;
const ticks = async (n = 3) => { for (let i = 0; i < n; i++) await new Promise((r) => setTimeout(r, 0)); };
/** Full GCs with turns of the event loop in between, so FinalizationRegistry callbacks run. */
async function collect(rounds = 4) {
  for (let i = 0; i < rounds; i++) {
    globalThis.gc();
    await ticks(3);
  }
}

before(async () => {
  assert.equal(typeof globalThis.gc, "function", "run node with --expose-gc");
  const dist = new URL("../../pkg/dist/", import.meta.url);
  const instances = [];
  const Original = WebAssembly.Instance;
  WebAssembly.Instance = function Instance(module, imports) {
    const instance = new Original(module, imports);
    instances.push(instance);
    return instance;
  };
  WebAssembly.Instance.prototype = Original.prototype;
  try {
    mod = await import(new URL("node.js", dist));
  } finally {
    WebAssembly.Instance = Original;
  }
  const memories = instances.map((i) => i.exports.memory).filter((m) => m instanceof WebAssembly.Memory);
  assert.equal(memories.length, 1, "the import created one wasm instance");
  memory = memories[0];
  const glue = await import(new URL("rotations.js", dist));
  assert.equal(glue.initSync().memory, memory, "the memory measured is the one the package's glue holds");
  console.log(`soak: ${COUNT} per phase; wasm memory at import ${mib(bytes())}`);
});

/**
 * Runs `step(i)` for i in [0, COUNT) in two halves (after `warmup` uncounted calls);
 * returns the memory before the first half and after each.
 */
async function halves(name, step, { chunk = 10_000, after = async () => {}, warmup = 0 } = {}) {
  for (let i = 0; i < warmup; i++) step(i);
  await collect();
  const start = bytes();
  const marks = [];
  const started = performance.now();
  for (let half = 0; half < 2; half++) {
    for (let i = half * HALF; i < (half + 1) * HALF; i += chunk) {
      for (let j = i; j < Math.min(i + chunk, (half + 1) * HALF); j++) step(j);
      await after();
    }
    await collect();
    marks.push(bytes());
  }
  const seconds = (performance.now() - started) / 1000;
  const heap = process.memoryUsage().heapUsed;
  console.log(`soak: ${name}: ${COUNT} in ${seconds.toFixed(1)} s (${Math.round(COUNT / seconds)}/s); wasm memory ${mib(start)} before, ${mib(marks[0])} after the first half, ${mib(marks[1])} after the second (JS heap ${mib(heap)})`);
  assert.equal(marks[1], marks[0], `${name}: wasm memory grew from ${marks[0]} to ${marks[1]} bytes in the second half`);
  return { start, marks };
}

test(`${COUNT} Rotations made and used without any free()`, async () => {
  const { Rotation } = mod;
  let sum = 0;
  const { start, marks } = await halves("Rotations, no free()", (i) => {
    const r = i % 4 === 0 ? Rotation.fromRotationVector([i * 1e-6, 0.5, -0.25])
      : i % 4 === 1 ? Rotation.fromQuaternion({ w: 1, x: i % 7, y: 0, z: 1 })
      : i % 4 === 2 ? Rotation.fromEuler("ZYX", [i % 360, 10, 20], { degrees: true })
      : Rotation.fromMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]);
    const c = r.compose(r).slerp(r.inverse(), 0.25);
    sum += c.toQuaternion().w + c.toEuler("zyx").angles[1] + c.apply([1, 2, 3])[0] + c.toMatrix()[0][0] + r.angleTo(c);
  }, { warmup: 1000 });
  assert.ok(Number.isFinite(sum));
  // A Rotation holds no wasm memory at all: after the warm-up (whose first sequence
  // name passed to the core is the allocator's first allocation, one page), not even
  // the first half grew it.
  assert.equal(marks[0], start, `wasm memory grew from ${start} to ${marks[0]} bytes while making Rotations`);
});

test(`${COUNT} small batch calls (every batch function, WasmArray, keyframe sampling, refused input)`, async () => {
  const { convert, composeQuaternions, rotateVectors, slerpQuaternions, continuousQuaternions, unwrapEulerAngles, randomQuaternions, alignVectors, angularVelocities,
    WasmArray, convertInto, composeQuaternionsInto, rotateVectorsInto, slerpQuaternionsInto, Slerp, RotationSpline, Rotation,
    transformPoints, transformPointsInto, RigidTransform } = mod;
  const q64 = new Float64Array([0, 0, 0, 1, 0, Math.SQRT1_2, 0, Math.SQRT1_2, 0.5, 0.5, 0.5, 0.5]);
  const q32 = Float32Array.from(q64);
  const v64 = new Float64Array([1, 2, 3, -1, 0, 4, 0, 0, 1]);
  const bad = new Float64Array([0, 0, 0, 0]);
  const formats = ["matrix", "matrix-column-major", "rotation-vector", "axis-angle", "euler-ZYX", "euler-zxz", "quaternion-wxyz",
    "modified-rodrigues", "rodrigues", "matrix4", "matrix4-column-major", "dual-quaternion", "dual-quaternion-wxyz", "exp-coords",
    "translation-quaternion"];
  const slerp = new Slerp([0, 1, 2], q64);
  const spline = new RotationSpline([0, 1, 2], q64);
  const times = new Float64Array([0, 0.5, 1.25, 2]);
  // The zero-copy API: one pair of buffers reused, and buffers created and freed.
  const input = WasmArray.from(q64);
  const input32 = WasmArray.from(q32);
  const output = new WasmArray(9 * 3);
  const quaternions = new WasmArray(12);
  const vectors = WasmArray.from(v64);
  const rotated = new WasmArray(9); // 3 quaternions × 3 vectors
  // Three 4×4 transforms (row-major: a translation, a scale, a rotation about z) for the points v64.
  const m4 = new Float64Array([1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1, 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1,
    0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const m4Wasm = WasmArray.from(m4), moved = new WasmArray(9);
  let refused = 0, checksum = 0;
  const refuse = (f) => { try { f(); } catch (e) { if (e instanceof TypeError || e instanceof RangeError) refused++; else throw e; } };
  const steps = {
    convert: (i) => { checksum += convert(q64, "quaternion", formats[i % formats.length])[0] + convert(q32, "quaternion", "euler-XYZ", { degrees: true })[1]; },
    composeQuaternions: () => { checksum += composeQuaternions(q64, q64)[3] + composeQuaternions(q32, q32.subarray(0, 4))[0]; },
    rotateVectors: () => { checksum += rotateVectors(q64, v64)[2]; },
    slerpQuaternions: (i) => { checksum += slerpQuaternions(q64, q64, (i % 10) / 10)[3]; },
    continuousQuaternions: () => { checksum += continuousQuaternions(q64)[3]; },
    unwrapEulerAngles: () => { checksum += unwrapEulerAngles(v64, { degrees: true })[0]; },
    randomQuaternions: (i) => { checksum += randomQuaternions(3, i)[0]; },
    alignVectors: () => { checksum += alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]]).rms; },
    angularVelocities: (i) => { checksum += angularVelocities(q64, times.subarray(0, 3), { frame: i % 2 ? "body" : "world" })[2]; },
    "Rotation.mean": () => { checksum += Rotation.mean(q64).w; },
    "Slerp.sample": () => { checksum += slerp.sample(times)[3]; },
    "RotationSpline.sample": () => { checksum += spline.sample(times)[3] + spline.angularVelocities(times)[0]; },
    convertInto: () => { convertInto(input, "quaternion", output, "matrix"); checksum += output.array[0]; },
    composeQuaternionsInto: () => { composeQuaternionsInto(input, input, quaternions); checksum += quaternions.array[3]; },
    rotateVectorsInto: () => { rotateVectorsInto(input, vectors, rotated); checksum += rotated.array[1]; },
    slerpQuaternionsInto: (i) => { slerpQuaternionsInto(input, input, (i % 10) / 10, quaternions); checksum += quaternions.array[0]; },
    transformPoints: (i) => { checksum += transformPoints(m4, v64)[i % 9] + transformPoints(Float32Array.from(m4.subarray(0, 16)), Float32Array.from(v64), { layout: "row-major" })[0]; },
    transformPointsInto: () => { transformPointsInto(m4Wasm, vectors, moved); checksum += moved.array[2]; },
    "WasmArray, freed": () => {
      const a = WasmArray.from(q64), m = new WasmArray(9 * 3);
      convertInto(a, "quaternion", m, "matrix");
      checksum += m.array[4];
      a.free();
      m.free();
    },
    "refused: zero quaternion": () => refuse(() => convert(bad, "quaternion", "matrix")),
    "refused: wrong stride": () => refuse(() => composeQuaternions(q64, v64)),
    "refused: mixed element types": () => refuse(() => convertInto(input32, "quaternion", output, "matrix")),
    "refused: unknown format": (i) => refuse(() => convert(q64, "quaternion", i % 2 ? "matrx" : "euler-ZZY")),
    "refused: freed WasmArray": () => { const w = new WasmArray(4); w.free(); refuse(() => convertInto(w, "quaternion", output, "matrix")); },
    "refused: same output as input": () => refuse(() => convertInto(input, "quaternion", input, "matrix")),
    "refused: a dual quaternion with a zero real part": () => refuse(() => convert(new Float64Array(8), "dual-quaternion", "translation-quaternion")),
    "refused: a projection as a 4×4 transform": () => refuse(() => transformPoints(m4.subarray(0, 16), v64, { layout: "column-major" })),
    "refused: angular velocities of times not increasing": () => refuse(() => angularVelocities(q64, [0, 1, 1])),
    "refused: keyframe outside the times": () => refuse(() => new Slerp([1, 0], q64.subarray(0, 8))),
    // Issue 15: RigidTransforms are JS values too (no free()); every constructor and operation.
    "RigidTransform: made and used": (i) => {
      const tf = RigidTransform.fromComponents([i % 5, 1, 2], Rotation.fromRotationVector([0.1, 0.2, (i % 10) / 10]));
      const m = RigidTransform.fromMatrix4(tf.toMatrix4({ layout: "column-major" }), { layout: "column-major" });
      const d = RigidTransform.fromDualQuaternion(tf.toDualQuaternion());
      const e = RigidTransform.fromExpCoords(tf.toExpCoords());
      const t = RigidTransform.fromTranslation({ x: 1, y: i % 3, z: 0 }).compose(RigidTransform.fromRotation(tf.rotation));
      checksum += tf.compose(m.inverse()).apply([1, 2, 3])[0] + d.interpolate(e, 0.3).pow(0.5).translation[1] + t.translation[2]
        + Number(tf.equals(RigidTransform.identity(), { translationTolerance: 1e-9 })) + tf.toComponents().translation[0] + tf.toString().length;
    },
    "refused: RigidTransform of a zero dual quaternion": () => refuse(() => RigidTransform.fromDualQuaternion([0, 0, 0, 0, 1, 0, 0, 0])),
  };
  // Every exported function is exercised here or in another phase.
  const elsewhere = new Set(["init", "initSync", "default", "Rotation", "WasmArray", "Slerp", "RotationSpline"]);
  const names = Object.keys(steps).map((k) => k.split(/[.,:]/)[0]);
  const missing = Object.keys(mod).filter((k) => typeof mod[k] === "function" && !elsewhere.has(k) && !names.includes(k));
  assert.deepEqual(missing, [], "exported functions the soak does not call (add them to a phase)");
  const list = Object.values(steps);
  await halves("batch", (i) => list[i % list.length](i));
  console.log(`soak: batch: ${list.length} kinds of call; ${refused} refused calls among them (each a TypeError or RangeError)`);
  assert.ok(Number.isFinite(checksum));
  assert.ok(refused >= (COUNT / list.length) * 7 - 7, `the error paths ran (${refused} refused)`);
  for (const w of [input, input32, output, quaternions, vectors, rotated, m4Wasm, moved, slerp, spline]) w.free();
});

for (const [name, make, count] of [
  ["WasmArrays", (m, i) => { const w = i % 2 ? new m.WasmArray(48) : m.WasmArray.from(new Float32Array(24)); w.array[0] = i; return w; }, COUNT],
  ["Slerps", (m, i) => { const s = new m.Slerp([0, 1, 2, 3], new Float64Array([0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8, 0, 0, 1, 0])); s.at(i % 3); return s; }, COUNT],
  ["RotationSplines", (m, i) => { const s = new m.RotationSpline([0, 1, 2, 3], new Float64Array([0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8, 0, 0, 1, 0])); s.at(i % 3); return s; }, COUNT],
]) {
  test(`${count} ${name} dropped without free(), reclaimed by the FinalizationRegistry`, async () => {
    let collected = 0;
    const registry = new FinalizationRegistry(() => { collected++; });
    let keep = null;
    const { start, marks } = await halves(`${name} dropped`, (i) => {
      const x = make(mod, i);
      if (i % 1000 === 0) registry.register(x, i); // a sample, to see that finalizers run
      keep = x; // the previous one is dropped here
    }, { chunk: 1000, after: collect.bind(null, 1) });
    keep = null;
    await collect();
    console.log(`soak: ${name} dropped: ${collected} of ${COUNT / 1000} sampled objects seen finalized; the first half grew the memory by ${marks[0] - start} B`);
    assert.ok(collected >= COUNT / 1000 / 2, `only ${collected} sampled ${name} were finalized`);
  });
}
