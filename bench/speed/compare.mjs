// Two builds of the package in one process, interleaved: the batch functions' speed,
// new over old, median of 9 paired reps (each ≥ 20 ms). For a change's effect on the
// batch speed without the drift of separate runs on a shared machine. The "typed out"
// rows pass { out } (a preallocated result, as the plain JS loops have); a build
// without the option shows "-" there.
//   node bench/speed/compare.mjs <old entry .js> <new entry .js> [N]
// (an entry: pkg/dist/node.js of a build, or pkg/node/index.js of builds before issue 11)
const [oldEntry, newEntry, size] = process.argv.slice(2);
if (!oldEntry || !newEntry) { console.error("usage: node bench/speed/compare.mjs <old entry .js> <new entry .js> [N]"); process.exit(2); }
const A = await import(new URL(oldEntry, `file://${process.cwd()}/`).href);
const B = await import(new URL(newEntry, `file://${process.cwd()}/`).href);
const n = Number(size ?? 10000);
const q = B.randomQuaternions(n, 1), q2 = B.randomQuaternions(n, 2);
const m = B.convert(q, "quaternion", "matrix"), v = new Float64Array(3 * n).map((_, i) => Math.sin(i));
const e = new Float64Array(3 * n).map((_, i) => 0.7 * Math.sin(i * 1.3));
const ops = {
  q2m: [q, "quaternion", "matrix", 9], m2q: [m, "matrix", "quaternion", 4], e2q: [e, "euler-ZYX", "quaternion", 4], q2e: [q, "quaternion", "euler-ZYX", 3],
};
function setup(L, type) {
  const F = type === "f32" ? Float32Array : Float64Array;
  const W = (x) => L.WasmArray.from(F.from(x));
  const out = {}, outs = [];
  for (const [k, [inp, from, to, s]] of Object.entries(ops)) {
    const wi = W(inp), wo = new L.WasmArray(s * n, type === "f32" ? "float32" : "float64"), ti = F.from(inp);
    out[`${k} wasm ${type}`] = () => L.convertInto(wi, from, wo, to);
    out[`${k} typed ${type}`] = () => L.convert(ti, from, to);
    const to_ = new F(s * n);
    outs.push(to_);
    out[`${k} typed out ${type}`] = () => L.convert(ti, from, to, { out: to_ });
  }
  const wq = W(q), wq2 = W(q2), wv = W(v), o4 = new L.WasmArray(4 * n, type === "f32" ? "float32" : "float64"), o3 = new L.WasmArray(3 * n, type === "f32" ? "float32" : "float64");
  const tq = F.from(q), tq2 = F.from(q2), tv = F.from(v);
  const t4 = new F(4 * n), t3 = new F(3 * n);
  outs.push(t4, t3);
  out[`qmul wasm ${type}`] = () => L.composeQuaternionsInto(wq, wq2, o4);
  out[`qmul typed ${type}`] = () => L.composeQuaternions(tq, tq2);
  out[`qmul typed out ${type}`] = () => L.composeQuaternions(tq, tq2, { out: t4 });
  out[`rotate wasm ${type}`] = () => L.rotateVectorsInto(wq, wv, o3);
  out[`rotate typed ${type}`] = () => L.rotateVectors(tq, tv);
  out[`rotate typed out ${type}`] = () => L.rotateVectors(tq, tv, { out: t3 });
  out[`slerp wasm ${type}`] = () => L.slerpQuaternionsInto(wq, wq2, 0.3, o4);
  out[`slerp typed ${type}`] = () => L.slerpQuaternions(tq, tq2, 0.3);
  out[`slerp typed out ${type}`] = () => L.slerpQuaternions(tq, tq2, 0.3, { out: t4 });
  // A build without { out } refuses the option (or ignores it and allocates): no row.
  for (const k of Object.keys(out)) {
    if (!k.includes(" out ")) continue;
    let result;
    try { result = out[k](); } catch { result = undefined; }
    if (!outs.includes(result)) delete out[k];
  }
  return out;
}
const a = { ...setup(A, "f64"), ...setup(A, "f32") }, b = { ...setup(B, "f64"), ...setup(B, "f32") };
const time = (f) => { const t0 = process.hrtime.bigint(); let k = 0; do { f(); k++; } while (Number(process.hrtime.bigint() - t0) < 20e6); return Number(process.hrtime.bigint() - t0) / k / n; };
const keys = Object.keys(b);
for (const k of keys) { if (a[k]) time(a[k]); time(b[k]); }
const ratios = {}, ta = {}, tb = {};
for (let rep = 0; rep < 9; rep++) for (const k of keys) {
  // Alternate which build goes first.
  let x = NaN, y;
  if (rep % 2) { if (a[k]) x = time(a[k]); y = time(b[k]); } else { y = time(b[k]); if (a[k]) x = time(a[k]); }
  (ratios[k] ??= []).push(y / x); (ta[k] ??= []).push(x); (tb[k] ??= []).push(y);
}
const med = (xs) => xs.sort((p, q) => p - q)[xs.length >> 1];
const shown = (x) => (Number.isNaN(x) ? "-" : x.toFixed(2)).padStart(6);
for (const k of keys) console.log(k.padEnd(22), "old", shown(med(ta[k])), "new", shown(med(tb[k])), "new/old", a[k] ? med(ratios[k]).toFixed(3) : "-");
