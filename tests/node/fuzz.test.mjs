// JS-side fuzzing of the npm package's Node entry (pkg/dist/node.js, the public API):
// every exported function, constructor, static and prototype method and
// accessor (symbol keys too) — discovered from the module itself, so what is
// added later is fuzzed too — called with seeded random values of every JS
// type, plausible ones shaped by the shipped declarations (pkg/dist/*.d.ts).
//
//   make test-js-fuzz                               (builds pkg/ first)
//   ROTATIONS_FUZZ_CALLS=1000000 ROTATIONS_FUZZ_SEED=7 node --test tests/node/fuzz.test.mjs
//   ROTATIONS_FUZZ_STACKS=1 …                      (failures print the exception's stack)
//
// The calls run in a worker thread; this thread watches its progress and
// fails the test, naming the call, if one call runs for 60 s (a hang).
import { test } from "node:test";
import assert from "node:assert/strict";
import { Worker } from "node:worker_threads";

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
  console.log(`fuzz: ${report.exported.length} exports, ${report.targets.length} targets discovered; declarations read from ${report.dtsFiles.join(", ")}`);
  console.log(`fuzz: skipped: ${report.skipped.join("; ") || "none"}`);
  console.log("fuzz: target                                       ok  TypeError RangeError sentinel bad");
  for (const [name, o] of rows) {
    console.log(`fuzz: ${name.padEnd(42)} ${String(o.ok).padStart(6)} ${String(o.TypeError).padStart(10)} ${String(o.RangeError).padStart(10)} ${String(o.sentinel).padStart(8)} ${String(o.bad).padStart(3)}`);
  }
  const f = report.afterFree;
  console.log(`fuzz: freed WasmArray/Slerp/RotationSpline refused ${f.freedRefused} calls (answered ${f.freedAnswered}); Rotations after free() answered ${f.noopFreedAnswered}; free() twice ${f.freeTwice} times; ${f.foreign} calls on foreign receivers refused`);
  console.log(`fuzz: wasm memory ${report.startMemory} → ${report.endMemory} bytes; ${report.health} health checks; pools at the end ${JSON.stringify(report.pools)}`);
  console.log(`fuzz: ${report.smallGrowth.calls} calls grew the wasm memory by less than 1 MiB each, ${report.smallGrowth.bytes} bytes in all`);
  for (const g of report.growth) console.log(`fuzz: wasm memory grew by ${g.bytes} bytes in ${g.call.slice(0, 160)}`);
  for (const failure of report.failures) {
    console.log(`fuzz: FAILURE at call ${failure.call}: ${failure.target}(${(failure.args ?? []).join(", ")})${failure.receiver ? ` on ${failure.receiver}` : ""}: ${failure.what}`);
  }
  assert.ok(report.memoryFound, "the package's wasm memory was found (the one instance the import created, the one the glue holds)");
  assert.equal(report.failures.length, 0, `${report.failures.length} kinds of failure (printed above)`);
  assert.ok(report.calls >= calls, `${report.calls} calls made`);
});

test("error messages count in words that agree (\"1 number\", \"2 numbers\")", () => {
  assert.ok(report, "the fuzz run finished");
  for (const w of report.wording) console.log(`fuzz: miscounted: ${w.target}: ${w.message}`);
  assert.deepEqual(report.wording.map((w) => w.message), [], "messages with a count that disagrees with its noun (DESIGN.md, Errors)");
});

test("every export was discovered and called, and each declared in the .d.ts", () => {
  assert.ok(report, "the fuzz run finished");
  const never = report.targets.filter((t) => !report.outcomes[t]);
  assert.deepEqual(never, [], "targets never called");
  // Every method and getter answered at least once on a live instance of its
  // class (a class the fuzzer cannot make instances of would be fuzzed only
  // with refused receivers).
  const method = (t) => /\.prototype[.[]/.test(t);
  assert.deepEqual(report.targets.filter((t) => method(t) && !report.onLive[t]), [], "methods that never answered on a live instance");
  // The shipped declarations and the module agree: every value export of
  // index.d.ts is exported, and every export is declared.
  assert.deepEqual(report.declaredExports.filter((n) => !report.exported.includes(n)).sort(), [], "declared in the .d.ts but not exported");
  assert.deepEqual(report.exported.filter((n) => !report.declaredExports.includes(n)).sort(), [], "exported but not declared in the .d.ts");
  // Every declared constructor, static, method and accessor is a discovered target.
  assert.deepEqual(report.declared.filter((l) => !report.targets.includes(l)), [], "declared members not discovered");
  const f = report.afterFree;
  assert.ok(f.freedRefused > 0 && f.noopFreedAnswered > 0 && f.freeTwice > 0 && f.foreign > 0, `the free() contract was exercised: ${JSON.stringify(f)}`);
  // No leak per call: the calls that grew the memory by less than 1 MiB each (large
  // requests, such as randomQuaternions(2 ** 24), grow it by what they ask) add up to
  // little; and the memory stays within wasm32's 4 GiB.
  const small = report.smallGrowth;
  assert.ok(small.bytes <= 32 * 1024 * 1024, `${small.calls} calls grew the wasm memory by ${small.bytes} bytes in all, each by less than 1 MiB (a leak?)`);
  assert.ok(report.endMemory < 4 * 1024 * 1024 * 1024, `wasm memory ${report.endMemory} bytes after the run`);
});
