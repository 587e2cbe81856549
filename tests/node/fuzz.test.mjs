// JS-side fuzzing of the npm package's Node build (pkg/node, the public API):
// every exported function, constructor, static and prototype method and
// getter — discovered from the module itself, so functions added later are
// fuzzed too — called with seeded random values of every JS type.
//
//   make test-js-fuzz                               (builds pkg/ first)
//   ROTATIONS_FUZZ_CALLS=1000000 ROTATIONS_FUZZ_SEED=7 node --test tests/node/fuzz.test.mjs
//
// The calls run in a worker thread; this thread watches its progress and
// fails the test, naming the call, if one call runs for 60 s (a hang).
import { test } from "node:test";
import assert from "node:assert/strict";
import { Worker } from "node:worker_threads";
import { readFileSync } from "node:fs";

const seed = Number(process.env.ROTATIONS_FUZZ_SEED ?? 20261214);
const calls = Number(process.env.ROTATIONS_FUZZ_CALLS ?? 300000);
const HANG_SECONDS = 60;

function runWorker() {
  const progress = new SharedArrayBuffer(4 + 4096);
  const counter = new Int32Array(progress, 0, 1);
  const label = new Uint8Array(progress, 4);
  const worker = new Worker(new URL("./fuzz-worker.mjs", import.meta.url), { workerData: { seed, calls, progress } });
  return new Promise((resolve, reject) => {
    let last = -1, still = 0;
    const watchdog = setInterval(() => {
      const now = Atomics.load(counter, 0);
      still = now === last ? still + 1 : 0;
      last = now;
      if (still >= HANG_SECONDS) {
        clearInterval(watchdog);
        const end = label.indexOf(0);
        const call = new TextDecoder().decode(label.slice(0, end < 0 ? undefined : end));
        worker.terminate();
        reject(new Error(`a call has run for ${HANG_SECONDS} s (a hang): ${call}`));
      }
    }, 1000);
    worker.on("message", (m) => { if (m.type === "done") { clearInterval(watchdog); resolve(m.report); } });
    worker.on("error", (e) => { clearInterval(watchdog); reject(e); });
    worker.on("exit", (code) => { clearInterval(watchdog); if (code !== 0) reject(new Error(`the fuzz worker exited with ${code}`)); });
  });
}

let report;

test(`${calls} seeded random calls (seed ${seed}): valid results or TypeError/RangeError naming the function`, { timeout: 30 * 60 * 1000 }, async () => {
  report = await runWorker();
  const rows = Object.entries(report.outcomes).sort(([a], [b]) => a.localeCompare(b));
  console.log(`fuzz: ${report.calls} calls in ${report.seconds.toFixed(1)} s (${Math.round(report.calls / report.seconds)} calls/s), seed ${seed}`);
  console.log(`fuzz: ${report.targets.length} targets; skipped: ${report.skipped.join("; ") || "none"}`);
  console.log("fuzz: target                                   ok  TypeError RangeError sentinel bad");
  for (const [name, o] of rows) {
    console.log(`fuzz: ${name.padEnd(38)} ${String(o.ok).padStart(6)} ${String(o.TypeError).padStart(10)} ${String(o.RangeError).padStart(10)} ${String(o.sentinel).padStart(8)} ${String(o.bad).padStart(3)}`);
  }
  console.log(`fuzz: wasm memory ${report.startMemory} → ${report.endMemory} bytes; ${report.health} health checks`);
  for (const g of report.growth) console.log(`fuzz: wasm memory grew by ${g.bytes} bytes in ${g.call.slice(0, 160)}`);
  for (const f of report.failures) {
    console.log(`fuzz: FAILURE at call ${f.call}: ${f.target}(${(f.args ?? []).join(", ")})${f.receiver ? ` on ${f.receiver}` : ""}: ${f.what}`);
  }
  assert.equal(report.failures.length, 0, `${report.failures.length} kinds of failure (printed above)`);
  assert.ok(report.calls >= calls, `${report.calls} calls made`);
});

test("every export was discovered and called, including each declared in the .d.ts", () => {
  assert.ok(report, "the fuzz run finished");
  const never = report.targets.filter((t) => !report.outcomes[t]);
  assert.deepEqual(never, [], "targets never called");
  const dts = readFileSync(new URL("../../pkg/node/rotations.d.ts", import.meta.url), "utf8");
  const exported = [...dts.matchAll(/^export (?:function|class) (\w+)/gm)].map((m) => m[1]);
  const discovered = new Set(report.targets.map((t) => t.replace(/^new /, "").split(".")[0]));
  assert.deepEqual(exported.filter((name) => !discovered.has(name)), [], "declared in the .d.ts but not discovered");
  const declaredMethods = report.declared.filter((label) => !report.targets.includes(label) && !report.targets.includes(label.replace(".prototype.", ".prototype.")));
  assert.deepEqual(declaredMethods.filter((l) => !report.targets.some((t) => t === l || t.startsWith(`${l} `))), [], "declared methods not discovered");
  assert.ok(report.endMemory < 1024 * 1024 * 1024, `wasm memory ${report.endMemory} bytes after the run`);
});
