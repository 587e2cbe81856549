// The JS fuzzer's worker (started by fuzz.test.mjs): imports the Node build
// of the package from pkg/ (the public API), discovers every export, and
// calls them with seeded random arguments. Each call must return a valid
// result (no NaN or ±Infinity anywhere, returned Rotations usable) or throw a
// TypeError or RangeError whose message starts with the function's name;
// never a WebAssembly.RuntimeError, a plain Error or a hang. Every 1000 calls
// a known conversion checks that the module still works.
//
// workerData: { seed, calls, progress (SharedArrayBuffer) }
// Posts { type: "done", report } at the end.
import { workerData, parentPort } from "node:worker_threads";
import { readFileSync } from "node:fs";
import { random, discover, signatures, Values, SENTINEL } from "./fuzz-values.mjs";

const { seed, calls } = workerData;
const progress = new Int32Array(workerData.progress, 0, 1);
const label = new Uint8Array(workerData.progress, 4);
const encoder = new TextEncoder();
const setLabel = (text) => {
  const { written } = encoder.encodeInto(text.slice(0, 1000), label.subarray(0, label.length - 4));
  label[written] = 0;
};

// Reach the module's wasm memory: the glue keeps its instance private, so
// note every instance created while the package is imported.
const instances = [];
const OriginalInstance = WebAssembly.Instance;
WebAssembly.Instance = function Instance(module, imports) {
  const instance = new OriginalInstance(module, imports);
  instances.push(instance);
  return instance;
};
WebAssembly.Instance.prototype = OriginalInstance.prototype;
const pkgUrl = new URL("../../pkg/node/index.js", import.meta.url);
const mod = await import(pkgUrl);
WebAssembly.Instance = OriginalInstance;
const memory = instances.map((i) => i.exports.memory).find((m) => m instanceof WebAssembly.Memory);
const memoryBytes = () => memory?.buffer.byteLength ?? NaN;
const startMemory = memoryBytes();

const dts = readFileSync(new URL("../../pkg/node/rotations.d.ts", import.meta.url), "utf8");
const sigs = signatures(dts);
const discovered = discover(mod);
const { skipped, classes } = discovered;
const targets = discovered.targets;
const { Rotation } = mod;
const rng = random(seed);

// --- the pool of live objects arguments are drawn from

const pool = { freed: {}, created: [] };
const free = (x) => { try { x?.free?.(); } catch { /* freed twice is a no-op; anything else is caught by the checks */ } };
function refill() {
  for (const name of classes.keys()) {
    pool[name] ??= [];
    pool.freed[name] ??= [];
  }
  const fresh = {
    Rotation: () => Rotation.random(rng.u32()),
    Slerp: () => new mod.Slerp([0, 1, 2.5], [0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8]),
    RotationSpline: () => new mod.RotationSpline([0, 1, 2.5, 3], [0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8, 0, 0, 1, 0]),
    WasmArray: () => {
      const values = Array.from({ length: 4 * (1 + rng.int(4)) }, () => rng.float() - 0.5);
      return mod.WasmArray.from(rng.chance(0.5) ? Float64Array.from(values) : Float32Array.from(values));
    },
  };
  for (const name of classes.keys()) {
    const make = fresh[name];
    if (!make) continue;
    while (pool[name].length < 6) pool[name].push(make());
    if (rng.chance(0.02)) {
      // Free one: it becomes a freed instance to pass around.
      const [old] = pool[name].splice(rng.int(pool[name].length), 1);
      try {
        old.free();
      } catch (e) {
        report.failures.push({ call: -1, target: `${name}.prototype.free (of a pool instance)`, what: `threw ${e?.constructor?.name}: ${e?.message}` });
      }
      pool.freed[name].push(old);
      if (pool.freed[name].length > 4) pool.freed[name].shift();
      pool[name].push(make());
    }
  }
}
refill();
// Pool bookkeeping only: an instance freed by a call (free(), [Symbol.dispose]
// or anything that consumes it) moves to the freed list. `__wbg_ptr` is
// wasm-bindgen's field; the checks themselves never look at it.
const isLive = (x) => x.__wbg_ptr !== 0;

function settle() {
  for (const name of classes.keys()) {
    for (const x of pool[name].filter((y) => !isLive(y))) {
      pool[name].splice(pool[name].indexOf(x), 1);
      pool.freed[name].push(x);
      if (pool.freed[name].length > 4) pool.freed[name].shift();
    }
  }
}
const inPool = (x) => [...classes.keys()].some((n) => pool[n].includes(x) || pool.freed[n].includes(x));
const values = new Values(rng, mod, classes, () => pool);

// --- checks

/** Problems in a returned value: non-finite numbers, unusable instances. Frees what it returns. */
function inspect(value, path, problems, depth = 0) {
  if (depth > 20) return;
  if (typeof value === "number") {
    if (!Number.isFinite(value)) problems.push(`${path} is ${value}`);
  } else if (ArrayBuffer.isView(value) && !(value instanceof DataView)) {
    const bad = Array.prototype.findIndex.call(value, (x) => !Number.isFinite(Number(x)));
    if (bad >= 0) problems.push(`${path}[${bad}] is ${value[bad]} (${value.constructor.name} of ${value.length})`);
  } else if (Array.isArray(value)) {
    value.forEach((x, i) => inspect(x, `${path}[${i}]`, problems, depth + 1));
  } else if (value instanceof Rotation) {
    try {
      const q = value.toQuaternion();
      const n = Math.hypot(q.w, q.x, q.y, q.z);
      if (![q.w, q.x, q.y, q.z].every(Number.isFinite) || Math.abs(n - 1) > 1e-12) problems.push(`${path} is a Rotation with quaternion ${JSON.stringify(q)} (|q| = ${n})`);
    } catch (e) {
      problems.push(`${path} is a Rotation whose toQuaternion() throws ${e?.constructor?.name}: ${e?.message}`);
    }
    if (!inPool(value)) free(value);
  } else if ([...classes.values()].some((C) => value instanceof C)) {
    // (A WasmArray holds the caller's numbers, whatever they are: not checked.)
    if (!inPool(value)) free(value);
  } else if (value && typeof value === "object" && !(value instanceof Promise)) {
    for (const [k, v] of Object.entries(value)) inspect(v, `${path}.${k}`, problems, depth + 1);
  } else if (typeof value === "function" || typeof value === "symbol" || typeof value === "bigint") {
    problems.push(`${path} is a ${typeof value}`);
  }
}

/** Why an exception is not an acceptable one, or null. */
function badException(e, target) {
  if (e === SENTINEL) return null; // the fuzzer's own hostile getter
  if (e instanceof WebAssembly.RuntimeError) return `a wasm trap: ${e.message}`;
  if (!(e instanceof TypeError || e instanceof RangeError)) return `${e?.constructor?.name ?? typeof e} (not TypeError/RangeError): ${e?.message ?? String(e)}`;
  const message = String(e.message);
  if (!target.prefixes.some((p) => message.startsWith(`${p}: `))) return `${e.constructor.name} without the function's name (${target.prefixes[0]}: …): ${message.slice(0, 200)}`;
  return null;
}

// --- the calls

const report = {
  seed, calls: 0, startMemory, skipped,
  targets: targets.map((t) => t.label),
  declared: [...sigs.keys()],
  outcomes: {}, failures: [], health: 0, growth: [],
};
refill();
const outcome = (label, kind) => {
  const o = (report.outcomes[label] ??= { ok: 0, TypeError: 0, RangeError: 0, sentinel: 0, bad: 0 });
  o[kind]++;
};
const seen = new Set();
function fail(index, target, argDescriptions, receiver, what) {
  const key = `${target.label}|${what.replace(/[-0-9.e+]+/g, "#").slice(0, 120)}`;
  if (seen.has(key) || report.failures.length >= 40) return;
  seen.add(key);
  report.failures.push({ call: index, target: target.label, receiver, args: argDescriptions, what });
}

function health(index) {
  report.health++;
  const r1 = Rotation.fromRotationVector([Math.PI / 2, 0, 0]);
  const r2 = Rotation.fromRotationVector([0, Math.PI / 2, 0]);
  const d = r1.difference(r2);
  const m = d.toMatrix().flat();
  const expected = [0, 0, 1, -1, 0, 0, 0, -1, 0];
  const q = mod.convert(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]), "quaternion", "matrix");
  const z90 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (const x of [r1, r2, d]) x.free();
  const ok = m.every((x, i) => Math.abs(x - expected[i]) <= 1e-15) && q.every((x, i) => Math.abs(x - z90[i]) <= 1e-15);
  if (!ok) throw new Error(`the module stopped working after call ${index}: R1ᵀR2 = [${m}], convert gave [${q}]`);
}

const weights = targets.map((t) => (t.kind === "getter" || t.kind === "setter" ? 0.3 : 1));
const totalWeight = weights.reduce((a, b) => a + b, 0);
function pickTarget() {
  let x = rng.float() * totalWeight;
  for (let i = 0; i < targets.length; i++) if ((x -= weights[i]) < 0) return targets[i];
  return targets[targets.length - 1];
}

const started = performance.now();
for (let index = 0; report.calls < calls; index++) {
  if (index % 50 === 0 || [...classes.keys()].some((n) => pool[n].length < 3)) refill();
  const target = pickTarget();
  const sig = sigs.get(target.kind === "method" || target.kind === "getter" ? `${target.owner}.prototype.${String(target.key)}` : target.label) ?? [];
  // Arguments: the declared count, sometimes fewer or more; each plausible
  // for its declared type (strings first, so formats shape the arrays) or hostile.
  const context = { label: target.label };
  const declared = sig.length || target.fn.length;
  const argc = rng.chance(0.8) ? declared : Math.max(0, declared + rng.pick([-2, -1, 1, 2]));
  const args = new Array(argc);
  const descriptions = new Array(argc);
  const order = [...Array(argc).keys()].sort((a, b) => (sig[b]?.type === "string") - (sig[a]?.type === "string"));
  for (const i of order) {
    const param = sig[i];
    const [v, d] = param && rng.chance(0.6) ? values.plausible(param, context) : values.hostile();
    args[i] = v;
    descriptions[i] = d;
  }
  // The receiver of a method or getter: a live instance, sometimes a freed
  // one, undefined, {}, a forged instance or another class's instance.
  let receiver, receiverText = null;
  if (target.kind === "method" || target.kind === "getter" || target.kind === "setter") {
    const roll = rng.float();
    if (roll < 0.92) [receiver, receiverText] = values.instance(target.owner, true);
    else if (roll < 0.98) [receiver, receiverText] = values.instance(target.owner, false);
    else [receiver, receiverText] = rng.pick([[undefined, "undefined"], [{}, "{}"], [Object.create(classes.get(target.owner).prototype), "a forged instance"], values.instance(rng.pick([...classes.keys()]))]);
    if (receiverText.startsWith("no ")) [receiver, receiverText] = values.instance(target.owner, true);
  }
  Atomics.store(progress, 0, index + 1);
  setLabel(`call ${index}: ${target.label}(${descriptions.join(", ")})${receiverText ? ` on ${receiverText}` : ""}`);
  const before = memoryBytes();
  let result, thrown = null, threw = false;
  try {
    if (target.kind === "new") result = Reflect.construct(target.fn, args);
    else if (target.kind === "function" || target.kind === "static") result = target.fn.apply(classes.get(target.owner), args);
    else result = target.fn.apply(receiver, args);
  } catch (e) {
    threw = true;
    thrown = e;
  }
  report.calls++;
  const grown = memoryBytes() - before;
  if (grown > 0) {
    report.growth.push({ bytes: grown, call: `${target.label}(${descriptions.join(", ")})` });
    report.growth.sort((a, b) => b.bytes - a.bytes);
    report.growth.length = Math.min(report.growth.length, 5);
  }
  settle();
  if (threw) {
    const bad = badException(thrown, target);
    if (bad) {
      outcome(target.label, "bad");
      fail(index, target, descriptions, receiverText, `threw ${bad}`);
    } else outcome(target.label, thrown === SENTINEL ? "sentinel" : thrown.constructor.name);
  } else {
    const problems = [];
    // A WasmArray's numbers are the caller's data; only what a call wrote
    // into an `output` WasmArray is a result.
    if (!(target.owner === "WasmArray" && target.kind === "getter")) inspect(result, "result", problems);
    sig.forEach((p, i) => {
      if (p.name === "output" && mod.WasmArray && args[i] instanceof mod.WasmArray && isLive(args[i])) inspect(args[i].array, "output.array", problems);
    });
    if (problems.length) {
      outcome(target.label, "bad");
      fail(index, target, descriptions, receiverText, `returned ${problems.slice(0, 3).join("; ")}`);
    } else outcome(target.label, "ok");
  }
  if (index % 1000 === 999) {
    try { health(index); } catch (e) { report.failures.push({ call: index, target: "health check", what: e.message }); break; }
    for (const w of pool.created.splice(0)) free(w);
  }
}
for (const w of pool.created.splice(0)) free(w);
try { health(report.calls); } catch (e) { report.failures.push({ call: report.calls, target: "health check", what: e.message }); }
report.seconds = (performance.now() - started) / 1000;
report.endMemory = memoryBytes();
parentPort.postMessage({ type: "done", report });
