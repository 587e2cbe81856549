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

const OPS = { q2m: 9, m2q: 4, qmul: 4, rotate: 3 };

// The plain loops of node.mjs (same text), for Float64Array or Float32Array data.
function plainQuaternionsToMatrices(q, o, n) {
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3], j = 9 * i;
    const x2 = x + x, y2 = y + y, z2 = z + z;
    const xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
    const wx = w * x2, wy = w * y2, wz = w * z2;
    o[j] = 1 - (yy + zz); o[j + 1] = xy - wz; o[j + 2] = xz + wy;
    o[j + 3] = xy + wz; o[j + 4] = 1 - (xx + zz); o[j + 5] = yz - wx;
    o[j + 6] = xz - wy; o[j + 7] = yz + wx; o[j + 8] = 1 - (xx + yy);
  }
  return o;
}
function plainMatricesToQuaternions(m, o, n) {
  for (let i = 0; i < n; i++) {
    const j = 9 * i;
    const m00 = m[j], m01 = m[j + 1], m02 = m[j + 2], m10 = m[j + 3], m11 = m[j + 4];
    const m12 = m[j + 5], m20 = m[j + 6], m21 = m[j + 7], m22 = m[j + 8];
    const tr = m00 + m11 + m22;
    let x, y, z, w;
    if (tr > 0) {
      const s = 0.5 / Math.sqrt(tr + 1);
      w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
    } else if (m00 > m11 && m00 > m22) {
      const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
      w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
    } else if (m11 > m22) {
      const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
      w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
    } else {
      const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
      w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
    }
    o[4 * i] = x; o[4 * i + 1] = y; o[4 * i + 2] = z; o[4 * i + 3] = w;
  }
  return o;
}
function plainCompose(q, q2, o, n) {
  for (let i = 0; i < n; i++) {
    const j = 4 * i;
    const ax = q[j], ay = q[j + 1], az = q[j + 2], aw = q[j + 3];
    const bx = q2[j], by = q2[j + 1], bz = q2[j + 2], bw = q2[j + 3];
    o[j] = aw * bx + ax * bw + ay * bz - az * by;
    o[j + 1] = aw * by - ax * bz + ay * bw + az * bx;
    o[j + 2] = aw * bz + ax * by - ay * bx + az * bw;
    o[j + 3] = aw * bw - ax * bx - ay * by - az * bz;
  }
  return o;
}
function plainRotate(q, v, o, n) {
  for (let i = 0; i < n; i++) {
    const x = q[4 * i], y = q[4 * i + 1], z = q[4 * i + 2], w = q[4 * i + 3];
    const vx = v[3 * i], vy = v[3 * i + 1], vz = v[3 * i + 2];
    const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
    o[3 * i] = vx + w * tx + (y * tz - z * ty);
    o[3 * i + 1] = vy + w * ty + (z * tx - x * tz);
    o[3 * i + 2] = vz + w * tz + (x * ty - y * tx);
  }
  return o;
}

const now = () => process.hrtime.bigint();
// ns per element of `f`: median (or fastest) of 9 reps of >= 20 ms each, after a warm-up.
function time(f, n, fastest) {
  const rep = () => { const t0 = now(); let k = 0; do { f(); k++; } while (Number(now() - t0) < 20e6); return Number(now() - t0) / k / n; };
  for (let w = 0; w < 3; w++) rep();
  const xs = Array.from({ length: 9 }, rep).sort((a, b) => a - b);
  return fastest ? xs[0] : xs[4];
}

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
    };
  } else {
    const L = await import(new URL(process.argv[5], `file://${process.cwd()}/`).href);
    const type = precision === "f64" ? "float64" : "float32";
    const put = (x) => L.WasmArray.from(x);
    const q = put(a.q), q2 = put(a.q2), m = put(a.m), v = put(a.v);
    const out = Object.fromEntries(Object.entries(OPS).map(([k, s]) => [k, new L.WasmArray(s * n, type)]));
    runs = {
      q2m: () => L.convertInto(q, "quaternion", out.q2m, "matrix"),
      m2q: () => L.convertInto(m, "matrix", out.m2q, "quaternion"),
      qmul: () => L.composeQuaternionsInto(q, q2, out.qmul),
      rotate: () => L.rotateVectorsInto(q, v, out.rotate),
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
