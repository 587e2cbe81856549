// The JS fuzzer's worker (started by fuzz.test.mjs): imports the package's
// Node entry (pkg/dist/node.js, the public API), discovers every export, and
// calls them with seeded random arguments, plausible for the types the
// shipped .d.ts declare (pkg/dist/index.d.ts and what it re-exports) or
// hostile. Each call must return a valid result (no NaN or ±Infinity
// anywhere, returned Rotations usable unit quaternions) or throw a TypeError
// or RangeError whose message starts with the function's name and which
// carries a `code`; never a WebAssembly.RuntimeError, a plain Error or a hang.
// Every 1000 calls a known conversion checks that the module still works.
//
// The free() contract (DESIGN.md, issue 11): a Rotation holds no wasm memory,
// its free() and [Symbol.dispose] are no-ops and it stays usable after them.
// WasmArray, Slerp and RotationSpline hold wasm memory: after free() every
// method and getter throws a named TypeError with code "freed", and free()
// again does nothing. A method called on anything but its own class's
// instance (undefined, {}, a forged Object.create(prototype), another class's
// instance) throws a named TypeError.
//
// workerData: { seed, calls, progress (SharedArrayBuffer) }
// Posts { type: "done", report } at the end.
import { workerData, parentPort } from "node:worker_threads";
import { readFileSync } from "node:fs";
import { random, discover, declarations, Values, SENTINEL } from "./fuzz-values.mjs";

const { seed, calls } = workerData;
/** ROTATIONS_FUZZ_STACKS=1: failures print the exception's stack. */
const STACKS = Boolean(process.env.ROTATIONS_FUZZ_STACKS);
const progress = new Int32Array(workerData.progress, 0, 1);
const label = new Uint8Array(workerData.progress, 4);
const encoder = new TextEncoder();
const setLabel = (text) => {
  const { written } = encoder.encodeInto(text.slice(0, 1000), label.subarray(0, label.length - 4));
  label[written] = 0;
};

// Reach the module's wasm memory: the entry keeps its instance private, and
// instantiates synchronously with `new WebAssembly.Instance` (initSync) while
// it is imported; note every instance created meanwhile.
const instances = [];
const OriginalInstance = WebAssembly.Instance;
WebAssembly.Instance = function Instance(module, imports) {
  const instance = new OriginalInstance(module, imports);
  instances.push(instance);
  return instance;
};
WebAssembly.Instance.prototype = OriginalInstance.prototype;
const dist = new URL("../../pkg/dist/", import.meta.url);
let mod;
try {
  mod = await import(new URL("node.js", dist));
} finally {
  WebAssembly.Instance = OriginalInstance;
}
const memories = instances.map((i) => i.exports.memory).filter((m) => m instanceof WebAssembly.Memory);
// The glue's initSync() hands back the exports it already holds: the same memory, or the wrapper missed it.
const glue = await import(new URL("rotations.js", dist));
const memory = memories.length === 1 && glue.initSync().memory === memories[0] ? memories[0] : undefined;
const memoryBytes = () => memory?.buffer.byteLength ?? NaN;
const startMemory = memoryBytes();

const decl = declarations((file) => readFileSync(new URL(file, dist), "utf8"));
const discovered = discover(mod);
const { skipped, classes } = discovered;
const targets = discovered.targets;
const { Rotation } = mod;
const rng = random(seed);

/** The classes whose instances hold wasm memory (free() releases it); any other class's free() is a no-op. */
const HOLDS_MEMORY = new Set(["WasmArray", "Slerp", "RotationSpline"]);

// --- the pool of objects arguments and receivers are drawn from

const pool = { freed: {}, created: [] };
for (const name of classes.keys()) {
  pool[name] = [];
  pool.freed[name] = [];
}
const freedSet = new WeakSet();
const inPool = (x) => [...classes.keys()].some((n) => pool[n].includes(x) || pool.freed[n].includes(x));
const classOf = (x) => {
  if (typeof x !== "object" || x === null) return null;
  try {
    for (const [name, C] of classes) if (x instanceof C) return name;
  } catch { /* a revoked Proxy */ }
  return null;
};
const fresh = {
  Rotation: () => Rotation.random(rng.u32()),
  RigidTransform: () => mod.RigidTransform.fromComponents(Array.from({ length: 3 }, () => (rng.float() - 0.5) * 10), Rotation.random(rng.u32())),
  Slerp: () => new mod.Slerp([0, 1, 2.5], [0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8]),
  RotationSpline: () => new mod.RotationSpline([0, 1, 2.5, 3], [0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8, 0, 0, 1, 0]),
  WasmArray: () => {
    const values = Array.from({ length: 4 * (1 + rng.int(4)) }, () => rng.float() - 0.5);
    return mod.WasmArray.from(rng.chance(0.5) ? Float64Array.from(values) : Float32Array.from(values));
  },
};
/** Drops an object the fuzzer no longer needs: freed at once, or left to the FinalizationRegistry. */
function drop(x) {
  if (rng.chance(0.5)) return;
  try { x.free(); } catch (e) { report.failures.push({ call: -1, target: `${classOf(x)}.prototype.free (of an unused instance)`, what: `threw ${e?.constructor?.name}: ${e?.message}` }); }
}
function markFreed(name, x) {
  freedSet.add(x);
  const i = pool[name].indexOf(x);
  if (i >= 0) pool[name].splice(i, 1);
  if (!pool.freed[name].includes(x)) pool.freed[name].push(x);
  if (pool.freed[name].length > 4) pool.freed[name].shift();
}
/** Keeps an instance a call returned, as later arguments and receivers. */
function harvest(x) {
  const name = classOf(x);
  if (!name || inPool(x) || freedSet.has(x)) return;
  if (pool[name].length < 10) { pool[name].push(x); return; }
  if (rng.chance(0.1)) {
    const [old] = pool[name].splice(rng.int(pool[name].length), 1, x);
    if (HOLDS_MEMORY.has(name)) drop(old);
  } else if (HOLDS_MEMORY.has(name)) drop(x);
}
function refill() {
  for (const name of classes.keys()) {
    const make = fresh[name];
    if (!make) continue;
    while (pool[name].length < 6) pool[name].push(make());
    // (A class without free(), such as RigidTransform, a plain JS value: none to free.)
    if (rng.chance(0.02) && typeof classes.get(name).prototype.free === "function") {
      // Free one: it becomes a freed instance to pass around.
      const old = pool[name][rng.int(pool[name].length)];
      try {
        old.free();
      } catch (e) {
        report.failures.push({ call: -1, target: `${name}.prototype.free (of a pool instance)`, what: `threw ${e?.constructor?.name}: ${e?.message}` });
      }
      markFreed(name, old);
      pool[name].push(make());
    }
  }
}
const values = new Values(rng, mod, classes, () => pool, decl);

// --- checks

/** Problems in a returned value: non-finite numbers, unusable Rotations. Keeps returned instances. */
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
      else if (!(q.w >= 0)) problems.push(`${path} is a Rotation whose quaternion is not canonical (w = ${q.w} < 0)`);
      else if (value.w !== q.w || value.x !== q.x || value.y !== q.y || value.z !== q.z) problems.push(`${path} is a Rotation whose getters disagree with toQuaternion()`);
    } catch (e) {
      problems.push(`${path} is a Rotation whose toQuaternion() throws ${e?.constructor?.name}: ${e?.message}`);
    }
    harvest(value);
  } else if (mod.RigidTransform && value instanceof mod.RigidTransform) {
    // A transform: a finite translation and a usable rotation (checked as above).
    try {
      inspect(value.translation, `${path}.translation`, problems, depth + 1);
      inspect(value.rotation, `${path}.rotation`, problems, depth + 1);
    } catch (e) {
      problems.push(`${path} is a RigidTransform whose translation or rotation throws ${e?.constructor?.name}: ${e?.message}`);
    }
    harvest(value);
  } else if (classOf(value)) {
    // (A WasmArray holds the caller's numbers, whatever they are: not checked.)
    harvest(value);
  } else if (value && typeof value === "object" && !(value instanceof Promise)) {
    for (const [k, v] of Object.entries(value)) inspect(v, `${path}.${k}`, problems, depth + 1);
  } else if (typeof value === "function" || typeof value === "symbol" || typeof value === "bigint") {
    problems.push(`${path} is a ${typeof value}`);
  }
}

const PLURAL = /\b1 (elements|numbers|rotations|quaternions|vectors|keyframes|keys|times|rows|values|weights|items|entries|angles)\b/;

/** Why an exception is not an acceptable one, or null. */
function badException(e, target) {
  if (e === SENTINEL) return null; // the fuzzer's own hostile getter
  if (e instanceof WebAssembly.RuntimeError) return `a wasm trap: ${e.message}`;
  if (!(e instanceof TypeError || e instanceof RangeError)) return `${e?.constructor?.name ?? typeof e} (not TypeError/RangeError): ${e?.message ?? String(e)}`;
  const message = String(e.message);
  if (!target.prefixes.some((p) => message.startsWith(`${p}: `))) return `${e.constructor.name} without the function's name (${target.prefixes[0]}: …): ${message.slice(0, 200)}`;
  if (typeof e.code !== "string" || e.code === "") return `${e.constructor.name} without a code: ${message.slice(0, 200)}`;
  if (e.index !== undefined && !(Number.isInteger(e.index) && e.index >= 0)) return `${e.constructor.name} with index ${e.index}: ${message.slice(0, 200)}`;
  if (message.includes("[object ")) return `${e.constructor.name} whose message prints an object: ${message.slice(0, 200)}`;
  return null;
}

/** A message that counts in words that disagree ("1 numbers"), kept apart: DESIGN.md "Errors", issue 11 item 8. */
function miscount(e, target) {
  if (e === SENTINEL || !(e instanceof Error)) return;
  const message = String(e.message);
  const m = PLURAL.exec(message);
  if (!m) return;
  const key = `${target.label}|${message.replace(/\d+/g, "#").slice(0, 100)}`;
  if (seenWording.has(key)) return;
  seenWording.add(key);
  if (report.wording.length < 40) report.wording.push({ target: target.label, message: message.slice(0, 240) });
}
const seenWording = new Set();

// --- the calls

const report = {
  seed, calls: 0, startMemory, skipped,
  memoryFound: memory !== undefined,
  targets: targets.map((t) => t.label),
  exported: discovered.exports,
  declaredExports: [...decl.exports.keys()],
  declared: [...decl.signatures.keys()],
  dtsFiles: decl.files,
  outcomes: {}, onLive: {}, failures: [], wording: [], health: 0, growth: [], smallGrowth: { bytes: 0, calls: 0 },
  afterFree: { freedAnswered: 0, freedRefused: 0, noopFreedAnswered: 0, freeTwice: 0, foreign: 0 },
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
  const m = r1.difference(r2).toMatrix().flat();
  const expected = [0, 0, 1, -1, 0, 0, 0, -1, 0];
  const q = mod.convert(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]), "quaternion", "matrix");
  const z90 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  const ok = m.every((x, i) => Math.abs(x - expected[i]) <= 1e-15) && q.every((x, i) => Math.abs(x - z90[i]) <= 1e-15);
  if (!ok) throw new Error(`the module stopped working after call ${index}: R1ᵀR2 = [${m}], convert gave [${q}]`);
}

/**
 * Growth of the wasm memory in one call below this is counted as small: a call
 * asked for a large buffer (randomQuaternions(2 ** 24), new WasmArray(1e8)) grows it
 * by what it asked for, and memory never shrinks; a leak shows as small growths
 * adding up.
 */
const SMALL_GROWTH = 1 << 20;

const weights = targets.map((t) => (/getter|setter/.test(t.kind) ? 0.3 : 1));
const totalWeight = weights.reduce((a, b) => a + b, 0);
function pickTarget() {
  let x = rng.float() * totalWeight;
  for (let i = 0; i < targets.length; i++) if ((x -= weights[i]) < 0) return targets[i];
  return targets[targets.length - 1];
}
const isString = (p) => Boolean(values.literals(p.type, p.generics ?? {})) || p.type.trim() === "string";
const isFree = (target) => target.kind === "method" && (target.key === "free" || target.key === Symbol.dispose);
const onInstance = (target) => ["method", "getter", "setter"].includes(target.kind);

const started = performance.now();
for (let index = 0; report.calls < calls; index++) {
  if (index % 50 === 0 || [...classes.keys()].some((n) => fresh[n] && pool[n].length < 3)) refill();
  const target = pickTarget();
  const overloads = decl.signatures.get(target.label) ?? [[]];
  const sig = rng.pick(overloads);
  // Arguments: the declared count, sometimes fewer or more; each plausible
  // for its declared type (strings first, so formats shape the arrays) or hostile.
  const context = { label: target.label };
  const declared = sig.length || target.fn.length;
  const argc = rng.chance(0.8) ? declared : Math.max(0, declared + rng.pick([-2, -1, 1, 2]));
  const args = new Array(argc);
  const descriptions = new Array(argc);
  const order = [...Array(argc).keys()].sort((a, b) => (sig[b] ? isString(sig[b]) : 0) - (sig[a] ? isString(sig[a]) : 0));
  for (const i of order) {
    const param = sig[i];
    const [v, d] = param && rng.chance(0.6) ? values.plausible(param, context) : values.hostile();
    args[i] = v;
    descriptions[i] = d;
  }
  // The receiver of a method or getter: an instance of its class (sometimes a
  // freed one), or a foreign one: undefined, {}, a forged instance, another
  // class's instance. Statics are sometimes called detached (this undefined).
  let receiver, receiverText = null, receiverKind = null;
  if (onInstance(target)) {
    const roll = rng.float();
    if (roll < 0.9) [receiver, receiverText] = values.instance(target.owner, true);
    else if (roll < 0.97) [receiver, receiverText] = values.instance(target.owner, false);
    else {
      const others = [...classes.keys()].filter((n) => n !== target.owner);
      [receiver, receiverText] = rng.pick([[undefined, "undefined"], [{}, "{}"], [Object.create(classes.get(target.owner).prototype), "a forged instance"],
        ...(others.length ? [values.instance(rng.pick(others))] : [])]);
      receiverKind = "foreign";
    }
    if (receiverText.startsWith("no ")) [receiver, receiverText] = values.instance(target.owner, true);
    if (receiverText.startsWith("no ")) { receiverText = `${receiverText} (so undefined)`; receiverKind = "foreign"; }
    receiverKind ??= freedSet.has(receiver) ? "freed" : "live";
  } else if (target.kind.startsWith("static")) {
    receiver = rng.chance(0.9) ? classes.get(target.owner) : undefined;
    if (receiver === undefined) receiverText = "this undefined (a detached static)";
  }
  Atomics.store(progress, 0, index + 1);
  setLabel(`call ${index}: ${target.label}(${descriptions.join(", ")})${receiverText ? ` on ${receiverText}` : ""}`);
  const before = memoryBytes();
  let result, thrown = null, threw = false;
  try {
    if (target.kind === "new") result = Reflect.construct(target.fn, args);
    else result = target.fn.apply(receiver, args);
  } catch (e) {
    threw = true;
    thrown = e;
  }
  report.calls++;
  const grown = memoryBytes() - before;
  if (grown > 0 && grown < SMALL_GROWTH) {
    report.smallGrowth.bytes += grown;
    report.smallGrowth.calls++;
  }
  if (grown > 0) {
    report.growth.push({ bytes: grown, call: `${target.label}(${descriptions.join(", ")})` });
    report.growth.sort((a, b) => b.bytes - a.bytes);
    report.growth.length = Math.min(report.growth.length, 5);
  }
  const freedArgument = args.some((a) => freedSet.has(a) && HOLDS_MEMORY.has(classOf(a)));
  const holds = HOLDS_MEMORY.has(target.owner);
  const say = (what) => { outcome(target.label, "bad"); fail(index, target, descriptions, receiverText, what); };
  if (threw) {
    miscount(thrown, target);
    const bad = badException(thrown, target);
    if (bad) say(`threw ${bad}${STACKS ? `\n${thrown?.stack}` : ""}`);
    else if (receiverKind === "freed" && isFree(target)) say(`free() of an already freed ${target.owner} threw ${thrown.constructor.name}: ${thrown.message} (free twice must be a no-op)`);
    else if (receiverKind === "live" && thrown.code === "freed" && !freedArgument) say(`a live ${target.owner} (never freed) was refused as freed: ${thrown.message}`);
    else if (receiverKind === "freed" && holds && !isFree(target) && !(thrown instanceof TypeError && thrown.code === "freed")) say(`a freed ${target.owner} threw ${thrown.constructor.name} (code ${thrown.code}), not the TypeError with code "freed": ${thrown.message}`);
    else if (receiverKind === "freed" && !holds && thrown.code === "freed") say(`a ${target.owner} was refused as freed after its free(), which must be a no-op: ${thrown.message}`);
    else if (receiverKind === "foreign" && !(thrown instanceof TypeError)) say(`on a foreign receiver threw ${thrown.constructor.name} (a TypeError is documented): ${thrown.message}`);
    else {
      outcome(target.label, thrown === SENTINEL ? "sentinel" : thrown.constructor.name);
      if (receiverKind === "freed" && holds) report.afterFree.freedRefused++;
      if (receiverKind === "foreign") report.afterFree.foreign++;
    }
  } else if (receiverKind === "foreign") {
    say("answered on a foreign receiver (a named TypeError is documented)");
  } else if (receiverKind === "freed" && holds && !isFree(target)) {
    say(`a freed ${target.owner} answered (use after free; a named TypeError with code "freed" is documented)`);
    report.afterFree.freedAnswered++;
  } else {
    const problems = [];
    // A WasmArray's numbers are the caller's data; only what a call wrote
    // into an `output` WasmArray is a result.
    if (!(target.owner === "WasmArray" && target.kind === "getter")) inspect(result, "result", problems);
    sig.forEach((p, i) => {
      if (p.name === "output" && classOf(args[i]) === "WasmArray" && !freedSet.has(args[i])) inspect(args[i].array, "output.array", problems);
    });
    sig.forEach((p, i) => {
      const name = classOf(args[i]);
      if (name && HOLDS_MEMORY.has(name) && freedSet.has(args[i]) && new RegExp(`\\b${name}\\b`).test(p.type)) problems.push(`a freed ${name} was accepted as ${p.name}`);
    });
    if (problems.length) say(`returned ${problems.slice(0, 3).join("; ")}`);
    else {
      outcome(target.label, "ok");
      if (onInstance(target) && receiverKind === "live") report.onLive[target.label] = (report.onLive[target.label] ?? 0) + 1;
      if (receiverKind === "freed" && !holds) report.afterFree.noopFreedAnswered++;
      if (receiverKind === "freed" && isFree(target)) report.afterFree.freeTwice++;
      if (isFree(target) && receiverKind === "live") markFreed(target.owner, receiver);
    }
  }
  if (index % 1000 === 999) {
    try { health(index); } catch (e) { report.failures.push({ call: index, target: "health check", what: e.message }); break; }
    for (const w of pool.created.splice(0)) drop(w);
  }
}
for (const w of pool.created.splice(0)) drop(w);
try { health(report.calls); } catch (e) { report.failures.push({ call: report.calls, target: "health check", what: e.message }); }
report.seconds = (performance.now() - started) / 1000;
report.endMemory = memoryBytes();
report.pools = Object.fromEntries([...classes.keys()].map((n) => [n, pool[n].length]));
parentPort.postMessage({ type: "done", report });
