// Memory soak of the npm package's Node build (pkg/node): a million Rotation
// objects created and freed, a million more dropped without free() for the
// FinalizationRegistry to collect, and a million small batch conversions
// (every batch function, the zero-copy WasmArray ones, and refused input).
// Each phase runs in two halves; the wasm memory after the second half must
// equal the memory after the first: no leak per call.
//
//   make test-soak        (node --expose-gc; builds pkg/ first)
//   ROTATIONS_SOAK_COUNT=100000 node --expose-gc --test tests/node/soak.test.mjs
//
// How the memory is reached: the glue keeps its wasm instance private (no
// `memory` export, no `__wasm` handle). The Node glue instantiates with
// `new WebAssembly.Instance(...)` while it is imported, so this file wraps
// that constructor for the duration of the import and keeps the instance's
// `exports.memory`: the very memory the public API uses, with the package
// unchanged. (The other choice, instantiating rotations_bg.wasm a second
// time, would measure a different instance from the one the calls use.)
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
  const instances = [];
  const Original = WebAssembly.Instance;
  WebAssembly.Instance = function Instance(module, imports) {
    const instance = new Original(module, imports);
    instances.push(instance);
    return instance;
  };
  WebAssembly.Instance.prototype = Original.prototype;
  try {
    mod = await import(new URL("../../pkg/node/index.js", import.meta.url));
  } finally {
    WebAssembly.Instance = Original;
  }
  memory = instances.map((i) => i.exports.memory).find((m) => m instanceof WebAssembly.Memory);
  assert.ok(memory, "the package's wasm memory was found");
  console.log(`soak: ${COUNT} per phase; wasm memory at import ${mib(bytes())}`);
});

/** Runs `step(i)` for i in [0, COUNT) in two halves; returns the memory after each. */
async function halves(name, step, { chunk = 10_000, after = async () => {} } = {}) {
  const start = bytes();
  const marks = [];
  for (let half = 0; half < 2; half++) {
    for (let i = half * HALF; i < (half + 1) * HALF; i += chunk) {
      for (let j = i; j < Math.min(i + chunk, (half + 1) * HALF); j++) step(j);
      await after();
    }
    await collect();
    marks.push(bytes());
  }
  const heap = process.memoryUsage().heapUsed;
  console.log(`soak: ${name}: wasm memory ${mib(start)} before, ${mib(marks[0])} after the first half, ${mib(marks[1])} after the second (JS heap ${mib(heap)})`);
  assert.equal(marks[1], marks[0], `${name}: wasm memory grew from ${marks[0]} to ${marks[1]} bytes in the second half`);
  return marks;
}

test(`${COUNT} Rotations created and freed`, async () => {
  const { Rotation } = mod;
  let sum = 0;
  await halves("create + free", (i) => {
    const r = i % 3 === 0 ? Rotation.fromRotationVector([i * 1e-6, 0.5, -0.25])
      : i % 3 === 1 ? Rotation.fromQuaternion({ w: 1, x: i % 7, y: 0, z: 1 })
      : Rotation.fromEuler("ZYX", [i % 360, 10, 20], { degrees: true });
    const c = r.compose(r);
    sum += c.toQuaternion().w;
    c.free();
    r.free();
  });
  assert.ok(Number.isFinite(sum));
});

test(`${COUNT} Rotations dropped without free(), collected by the FinalizationRegistry`, async () => {
  const { Rotation } = mod;
  const registry = new FinalizationRegistry(() => { collected++; });
  let collected = 0;
  let keep = null;
  await halves("dropped, finalized", (i) => {
    const r = Rotation.random(i);
    if (i % 1000 === 0) registry.register(r, i); // a sample, to see that finalizers run
    keep = r.inverse(); // the previous one is dropped here
  }, { after: collect.bind(null, 1) });
  keep = null;
  await collect();
  console.log(`soak: dropped, finalized: ${collected} of ${COUNT / 1000} sampled Rotations seen finalized`);
  assert.ok(collected >= COUNT / 1000 / 2, `only ${collected} sampled Rotations were finalized`);
});

test(`${COUNT} small batch conversions (every batch function, WasmArray, refused input)`, async () => {
  const { convert, composeQuaternions, rotateVectors, slerpQuaternions, continuousQuaternions, unwrapEulerAngles, randomQuaternions, WasmArray } = mod;
  const q64 = new Float64Array([0, 0, 0, 1, 0, Math.SQRT1_2, 0, Math.SQRT1_2, 0.5, 0.5, 0.5, 0.5]);
  const q32 = Float32Array.from(q64);
  const v64 = new Float64Array([1, 2, 3, -1, 0, 4, 0, 0, 1]);
  const bad = new Float64Array([0, 0, 0, 0]);
  const formats = ["matrix", "matrix-column-major", "rotation-vector", "axis-angle", "euler-ZYX", "euler-zxz", "quaternion-wxyz"];
  let refused = 0, checksum = 0;
  const steps = [
    (i) => { checksum += convert(q64, "quaternion", formats[i % formats.length])[0]; },
    () => { checksum += convert(q32, "quaternion", "euler-XYZ", { degrees: true })[1]; },
    () => { checksum += composeQuaternions(q64, q64)[3]; },
    () => { checksum += rotateVectors(q64, v64)[2]; },
    (i) => { checksum += slerpQuaternions(q64, q64, (i % 10) / 10)[3]; },
    () => { checksum += continuousQuaternions(q64)[3] + unwrapEulerAngles(v64)[0]; },
    (i) => { checksum += randomQuaternions(3, i)[0]; },
    () => { try { convert(bad, "quaternion", "matrix"); } catch (e) { if (e instanceof RangeError) refused++; else throw e; } },
    () => { try { composeQuaternions(q64, v64); } catch (e) { if (e instanceof TypeError) refused++; else throw e; } },
  ];
  if (WasmArray && mod.convertInto) {
    // The zero-copy API: buffers created and freed, and one pair reused.
    const input = WasmArray.from(q64);
    const output = new WasmArray(9 * 3);
    steps.push(() => { mod.convertInto(input, "quaternion", output, "matrix"); checksum += output.array[0]; });
    steps.push(() => {
      const a = WasmArray.from(q64), m = new WasmArray(9 * 3);
      mod.convertInto(a, "quaternion", m, "matrix");
      checksum += m.array[4];
      a.free();
      m.free();
    });
    steps.push(() => { try { mod.convertInto(input, "quaternion", input, "matrix"); } catch (e) { if (e instanceof TypeError || e instanceof RangeError) refused++; else throw e; } });
  }
  await halves("batch", (i) => steps[i % steps.length](i));
  console.log(`soak: batch: ${refused} refused calls among them (each a TypeError or RangeError)`);
  assert.ok(Number.isFinite(checksum));
  assert.ok(refused > COUNT / steps.length, "the error path ran");
});
