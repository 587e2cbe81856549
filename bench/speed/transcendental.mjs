// The zero-copy slerp, Euler → quaternion and quaternion → Euler kernels (WasmArray)
// against the plain JS loops of plain.mjs, f64 and f32: ns per element, each side in
// its own process (as in kernels.mjs, which covers the cheap kernels), the rounds
// alternating. Nothing here asserts a time.
//
//   node bench/speed/transcendental.mjs [--sizes 10000,1000000] [--rounds 3] [--fastest] ENTRY...
//   (ENTRY: a build's pkg/dist/node.js; default ./pkg/dist/node.js)
import { spawnSync } from "node:child_process";
import { makeData } from "./node.mjs";
import { T, plainSlerp, plainEulerToQuaternions, plainQuaternionsToEuler } from "./plain.mjs";
import { time } from "./timing.mjs";

const OPS = { slerp: 4, e2q: 4, q2e: 3 };

async function child(kind, precision, entry, n) {
  const a = makeData(n)[precision];
  const F = precision === "f64" ? Float64Array : Float32Array;
  let runs;
  if (kind === "plain") {
    const out = Object.fromEntries(Object.entries(OPS).map(([k, s]) => [k, new F(s * n)]));
    runs = {
      slerp: () => plainSlerp(a.q, a.q2, out.slerp, n),
      e2q: () => plainEulerToQuaternions(a.e, out.e2q, n),
      q2e: () => plainQuaternionsToEuler(a.q, out.q2e, n),
    };
  } else {
    const L = await import(new URL(entry, `file://${process.cwd()}/`).href);
    const type = precision === "f64" ? "float64" : "float32";
    const put = (x) => L.WasmArray.from(x);
    const q = put(a.q), q2 = put(a.q2), e = put(a.e);
    const out = Object.fromEntries(Object.entries(OPS).map(([k, s]) => [k, new L.WasmArray(s * n, type)]));
    runs = {
      slerp: () => L.slerpQuaternionsInto(q, q2, T, out.slerp),
      e2q: () => L.convertInto(e, "euler-ZYX", out.e2q, "quaternion"),
      q2e: () => L.convertInto(q, "quaternion", out.q2e, "euler-ZYX"),
    };
  }
  const only = process.env.TRANSCENDENTAL_OPS?.split(",");
  const result = {};
  const fastest = process.env.KERNELS_FASTEST === "1";
  for (const [k, f] of Object.entries(runs)) if (!only || only.includes(k)) result[k] = time(f, n, fastest);
  process.stdout.write(JSON.stringify(result));
}

if (process.argv[2] === "--child") {
  const [kind, precision, entry, n] = process.argv.slice(3);
  await child(kind, precision, entry, Number(n));
} else {
  const args = process.argv.slice(2);
  let sizes = [10000, 1000000], rounds = 3, plain = true;
  const entries = [];
  for (let i = 0; i < args.length; i++) {
    if (args[i] === "--sizes") sizes = args[++i].split(",").map(Number);
    else if (args[i] === "--rounds") rounds = Number(args[++i]);
    else if (args[i] === "--fastest") process.env.KERNELS_FASTEST = "1";
    else if (args[i] === "--ops") process.env.TRANSCENDENTAL_OPS = args[++i];
    else if (args[i] === "--no-plain") plain = false;
    else entries.push(args[i]);
  }
  if (!entries.length) entries.push("pkg/dist/node.js");
  const run = (argv) => {
    const r = spawnSync(process.execPath, [process.argv[1], "--child", ...argv], { encoding: "utf8", maxBuffer: 1 << 20 });
    if (r.status !== 0) throw new Error(r.stderr);
    return JSON.parse(r.stdout);
  };
  const ops = process.env.TRANSCENDENTAL_OPS?.split(",") ?? Object.keys(OPS);
  for (const n of sizes) {
    const columns = plain ? ["plain f64", "plain f32"] : [];
    for (const e of entries) columns.push(`${e} f64`, `${e} f32`);
    const samples = Object.fromEntries(columns.map((c) => [c, []]));
    for (let r = 0; r < rounds; r++) {
      const order = r % 2 ? [...columns].reverse() : columns;
      for (const c of order) {
        const precision = c.slice(-3);
        const argv = c.startsWith("plain") ? ["plain", precision, "-", String(n)] : ["wasm", precision, c.slice(0, -4), String(n)];
        samples[c].push(run(argv));
      }
    }
    const med = (xs) => xs.sort((p, q) => p - q)[xs.length >> 1];
    const statistic = process.env.KERNELS_FASTEST === "1" ? "fastest rep" : "median rep";
    console.log(`N = ${n} (ns/element, ${statistic}, median of ${rounds} processes; ratio = plain of the same type / wasm)`);
    for (const op of ops) {
      const ns = Object.fromEntries(columns.map((c) => [c, med(samples[c].map((s) => s[op]))]));
      const cells = columns.map((c) => {
        const p = ns[`plain ${c.slice(-3)}`];
        return `${c} ${ns[c].toFixed(2)}` + (c.startsWith("plain") || p === undefined ? "" : ` (${(p / ns[c]).toFixed(2)}x)`);
      });
      console.log(`  ${op.padEnd(6)} ${cells.join(" | ")}`);
    }
  }
}
