// The zero-copy batch kernels (WasmArray) against the plain JS loops, f64 and f32:
// ns per element, each side in its own process (the plain loops never share a
// process with the package: see `rotations` in node.mjs), the rounds alternating.
// Nothing here asserts a time.
//
//   node bench/speed/kernels.mjs [--sizes 10000,1000000] [--rounds 3] [--fastest] ENTRY...
//   (ENTRY: a build's pkg/dist/node.js; default ./pkg/dist/node.js. --fastest: each
//   process reports its fastest rep instead of the median, for a busy machine)
import { spawnSync } from "node:child_process";
import { makeData } from "./node.mjs";
import { plainQuaternionsToMatrices, plainMatricesToQuaternions, plainCompose, plainRotate, plainTransformPoints } from "./plain.mjs";
import { time } from "./timing.mjs";

const OPS = { q2m: 9, m2q: 4, qmul: 4, rotate: 3, tpoints: 3 };

async function child(kind, n) {
  const d = makeData(n);
  const precision = kind === "wasm" ? process.argv[4] : kind;
  const a = d[precision];
  const F = precision === "f64" ? Float64Array : Float32Array;
  let runs;
  if (kind !== "wasm") {
    const out = Object.fromEntries(Object.entries(OPS).map(([k, s]) => [k, new F(s * n)]));
    runs = {
      q2m: () => plainQuaternionsToMatrices(a.q, out.q2m, n),
      m2q: () => plainMatricesToQuaternions(a.m, out.m2q, n),
      qmul: () => plainCompose(a.q, a.q2, out.qmul, n),
      rotate: () => plainRotate(a.q, a.v, out.rotate, n),
      tpoints: () => plainTransformPoints(a.m4, a.v, out.tpoints, n),
    };
  } else {
    const L = await import(new URL(process.argv[5], `file://${process.cwd()}/`).href);
    const type = precision === "f64" ? "float64" : "float32";
    const put = (x) => L.WasmArray.from(x);
    const q = put(a.q), q2 = put(a.q2), m = put(a.m), v = put(a.v), m4 = put(a.m4);
    const out = Object.fromEntries(Object.entries(OPS).map(([k, s]) => [k, new L.WasmArray(s * n, type)]));
    runs = {
      q2m: () => L.convertInto(q, "quaternion", out.q2m, "matrix"),
      m2q: () => L.convertInto(m, "matrix", out.m2q, "quaternion"),
      qmul: () => L.composeQuaternionsInto(q, q2, out.qmul),
      rotate: () => L.rotateVectorsInto(q, v, out.rotate),
      tpoints: () => L.transformPointsInto(m4, v, out.tpoints, { layout: "column-major" }),
    };
  }
  const result = {};
  const fastest = process.env.KERNELS_FASTEST === "1";
  for (const [k, f] of Object.entries(runs)) result[k] = time(f, n, fastest);
  process.stdout.write(JSON.stringify(result));
}

if (process.argv[2] === "--child") {
  await child(process.argv[3] === "wasm" ? "wasm" : process.argv[3], Number(process.argv[process.argv[3] === "wasm" ? 6 : 4]));
} else {
  const args = process.argv.slice(2);
  let sizes = [10000, 1000000], rounds = 3;
  const entries = [];
  for (let i = 0; i < args.length; i++) {
    if (args[i] === "--sizes") sizes = args[++i].split(",").map(Number);
    else if (args[i] === "--rounds") rounds = Number(args[++i]);
    else if (args[i] === "--fastest") process.env.KERNELS_FASTEST = "1";
    else entries.push(args[i]);
  }
  if (!entries.length) entries.push("pkg/dist/node.js");
  const run = (argv) => {
    const r = spawnSync(process.execPath, [process.argv[1], "--child", ...argv], { encoding: "utf8", maxBuffer: 1 << 20 });
    if (r.status !== 0) throw new Error(r.stderr);
    return JSON.parse(r.stdout);
  };
  for (const n of sizes) {
    const columns = ["plain f64", "plain f32"];
    for (const e of entries) columns.push(`${e} f64`, `${e} f32`);
    const samples = Object.fromEntries(columns.map((c) => [c, []]));
    for (let r = 0; r < rounds; r++) {
      const order = r % 2 ? [...columns].reverse() : columns;
      for (const c of order) {
        const precision = c.slice(-3);
        const argv = c.startsWith("plain") ? [precision, String(n)] : ["wasm", precision, c.slice(0, -4), String(n)];
        samples[c].push(run(argv));
      }
    }
    const med = (xs) => xs.sort((p, q) => p - q)[xs.length >> 1];
    const statistic = process.env.KERNELS_FASTEST === "1" ? "fastest rep" : "median rep";
    console.log(`N = ${n} (ns/element, ${statistic}, median of ${rounds} processes; ratio = plain of the same type / wasm)`);
    for (const op of Object.keys(OPS)) {
      const ns = Object.fromEntries(columns.map((c) => [c, med(samples[c].map((s) => s[op]))]));
      const cells = columns.map((c) => {
        const plain = ns[`plain ${c.slice(-3)}`];
        return `${c} ${ns[c].toFixed(2)}` + (c.startsWith("plain") ? "" : ` (${(plain / ns[c]).toFixed(2)}x)`);
      });
      console.log(`  ${op.padEnd(7)} ${cells.join(" | ")}`);
    }
  }
}
