// Seeded random values for the JS fuzzer (fuzz-worker.mjs): a deterministic
// generator, the discovery of every export (functions, classes' constructors,
// static methods, prototype methods and getters), the signatures of the
// shipped .d.ts (so arguments can be plausible as often as hostile), and
// values of every JS type. Each value comes with a short description, which
// is what failure reports print (printing the value itself could run a
// hostile getter).

/** sfc32, seeded through splitmix32: the same seed gives the same stream everywhere. */
export function random(seed) {
  let s = seed >>> 0;
  const split = () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return (z ^ (z >>> 16)) >>> 0;
  };
  let a = split(), b = split(), c = split(), d = split();
  const next32 = () => {
    const t = (((a + b) >>> 0) + d) >>> 0;
    d = (d + 1) >>> 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) >>> 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) >>> 0;
    return t;
  };
  const rng = {
    u32: next32,
    float: () => next32() / 4294967296,
    int: (n) => Math.floor(rng.float() * n),
    chance: (p) => rng.float() < p,
    pick: (list) => list[rng.int(list.length)],
    /** Any f64 bit pattern (NaN payloads, subnormals, ±0, ±inf). */
    bits: () => {
      const view = new DataView(new ArrayBuffer(8));
      view.setUint32(0, next32());
      view.setUint32(4, next32());
      return view.getFloat64(0);
    },
  };
  return rng;
}

export const SENTINEL = new Error("fuzz sentinel: thrown by the fuzzer's own hostile getter");

const isClass = (f) => /^class\b/.test(Function.prototype.toString.call(f));

/**
 * Every callable the module exports: functions, and for each class its
 * constructor, static methods, prototype methods (symbol keys too) and
 * getters. Names starting with "__" are wasm-bindgen's internals (`__wrap`
 * takes a raw pointer) and are listed as skipped.
 */
export function discover(mod) {
  const targets = [];
  const skipped = [];
  const classes = new Map();
  for (const name of Object.keys(mod).sort()) {
    const value = mod[name];
    if (typeof value !== "function") {
      skipped.push(`${name} (not a function)`);
      continue;
    }
    if (!isClass(value)) {
      targets.push({ kind: "function", owner: null, key: name, fn: value, label: name, prefixes: [name] });
      continue;
    }
    classes.set(name, value);
    targets.push({ kind: "new", owner: name, key: "constructor", fn: value, label: `new ${name}`, prefixes: [name] });
    for (const key of Object.getOwnPropertyNames(value)) {
      if (["length", "name", "prototype"].includes(key)) continue;
      const d = Object.getOwnPropertyDescriptor(value, key);
      if (typeof d.value !== "function") continue;
      if (key.startsWith("__")) { skipped.push(`${name}.${key} (wasm-bindgen internal)`); continue; }
      targets.push({ kind: "static", owner: name, key, fn: d.value, label: `${name}.${key}`, prefixes: [key, `${name}.${key}`] });
    }
    for (const key of Reflect.ownKeys(value.prototype)) {
      if (key === "constructor") continue;
      const text = typeof key === "symbol" ? `[${key.description}]` : key;
      if (typeof key === "string" && key.startsWith("__")) { skipped.push(`${name}.prototype.${key} (wasm-bindgen internal)`); continue; }
      const d = Object.getOwnPropertyDescriptor(value.prototype, key);
      const prefixes = typeof key === "symbol" ? ["free", `${name}.free`] : [key, `${name}.${text}`];
      if (typeof d.value === "function") {
        targets.push({ kind: "method", owner: name, key, fn: d.value, label: `${name}.prototype.${text}`, prefixes });
      }
      if (d.get) targets.push({ kind: "getter", owner: name, key, fn: d.get, label: `${name}.prototype.${text} (get)`, prefixes });
      if (d.set) targets.push({ kind: "setter", owner: name, key, fn: d.set, label: `${name}.prototype.${text} (set)`, prefixes });
    }
  }
  return { targets, skipped, classes };
}

// --- the .d.ts signatures

/** Splits on `sep` at the top level (outside (), [], {}, <> and quotes). */
function splitTop(text, sep) {
  const parts = [];
  let depth = 0, quote = null, start = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quote) { if (c === quote) quote = null; continue; }
    if (c === '"' || c === "'") quote = c;
    else if ("([{<".includes(c)) depth++;
    else if (")]}>".includes(c) && !(c === ">" && text[i - 1] === "=")) depth--;
    else if (c === sep && depth === 0) { parts.push(text.slice(start, i).trim()); start = i + 1; }
  }
  const last = text.slice(start).trim();
  if (last) parts.push(last);
  return parts;
}

function params(list) {
  return splitTop(list, ",").map((p) => {
    const colon = p.indexOf(":");
    const name = (colon < 0 ? p : p.slice(0, colon)).trim();
    return { name: name.replace(/\?$/, ""), optional: name.endsWith("?"), type: colon < 0 ? "any" : p.slice(colon + 1).trim() };
  });
}

/** Parameter lists by target label, read from the shipped rotations.d.ts. */
export function signatures(dts) {
  const out = new Map();
  let owner = null;
  for (const raw of dts.split("\n")) {
    const line = raw.replace(/\s+$/, "");
    let m;
    if ((m = /^export class (\w+)/.exec(line))) { owner = m[1]; continue; }
    if (line === "}") { owner = null; continue; }
    if ((m = /^export function (\w+)\((.*)\):/.exec(line))) { out.set(m[1], params(m[2])); continue; }
    if (!owner) continue;
    if ((m = /^ {4}constructor\((.*)\);/.exec(line))) { out.set(`new ${owner}`, params(m[1])); continue; }
    if ((m = /^ {4}static (\w+)\((.*)\):/.exec(line))) { out.set(`${owner}.${m[1]}`, params(m[2])); continue; }
    if ((m = /^ {4}(\w+)\((.*)\):/.exec(line))) { out.set(`${owner}.prototype.${m[1]}`, params(m[2])); continue; }
  }
  return out;
}

// --- values

const SEQUENCES = [];
for (const kind of ["upper", "lower"]) {
  for (const axes of ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]) {
    SEQUENCES.push(kind === "upper" ? axes : axes.toLowerCase());
  }
}
export const FORMATS = ["quaternion", "quaternion-xyzw", "quaternion-wxyz", "matrix", "matrix-row-major", "matrix-column-major",
  "rotation-vector", "axis-angle", ...SEQUENCES.map((s) => `euler-${s}`)];
const STRIDE = (format) => (format.startsWith("quaternion") || format === "axis-angle" ? 4 : format.startsWith("matrix") ? 9 : 3);
const WORDS = [...SEQUENCES, ...FORMATS, "xyzw", "wxyz", "row-major", "column-major", "float64", "float32",
  "", " ", "ZYY", "XYZW", "euler-", "euler-ZYXX", "quat", "matrix ", "Quaternion", "__proto__", "constructor", "toString",
  "NaN", "1e308", "\u0000", "\uD800", "é", "ＺＹＸ", "zYx", "<script>", "%00", "a".repeat(300)];

const SPECIAL = [0, -0, 1, -1, 0.5, 2, NaN, Infinity, -Infinity, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE,
  -Number.MIN_VALUE, 2.2250738585072014e-308, 1e308, 1e-308, 1e-150, 1e150, 1e300, 1e-300, 1e16, 1e6, 1e-6, 1e-12,
  Number.EPSILON, 1 + Number.EPSILON, Math.PI, Math.PI / 2, -Math.PI, 2 * Math.PI, Math.SQRT1_2, 90, 180, 360, 720,
  2 ** 31, 2 ** 32, 2 ** 53, 16777216, 16777217, 0.1, 3, 4, 9];

function unitQuaternion(rng) {
  const q = [rng.float() - 0.5, rng.float() - 0.5, rng.float() - 0.5, rng.float() - 0.5];
  const n = Math.hypot(...q) || 1;
  return q.map((x) => x / n);
}

function matrixOf([x, y, z, w]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** Plausible numbers for one element of a format (x,y,z,w quaternions, matrices, angles). */
function element(rng, format) {
  const q = unitQuaternion(rng);
  if (format.startsWith("quaternion")) return rng.chance(0.1) ? q.map((x) => x * rng.pick([1e-150, 1e150, 0])) : q;
  if (format.startsWith("matrix")) {
    const m = matrixOf(q).flat();
    return rng.chance(0.2) ? m.map((x) => x + (rng.float() - 0.5) * rng.pick([1e-12, 1e-3, 1])) : m;
  }
  if (format === "axis-angle") return [q[0], q[1], q[2], (rng.float() - 0.5) * rng.pick([1, 10, 720, 1e6])];
  return [0, 0, 0].map(() => (rng.float() - 0.5) * rng.pick([0.1, 7, 360, 1e6]));
}

export class Values {
  /**
   * `pool()` returns the live objects to draw from: { Rotation: [...],
   * Slerp: [...], ... } plus `freed` instances of each class.
   */
  constructor(rng, mod, classes, pool) {
    Object.assign(this, { rng, mod, classes, pool });
  }

  number() {
    const rng = this.rng;
    switch (rng.int(6)) {
      case 0: return [rng.bits(), "raw f64 bits"];
      case 1: { const x = rng.pick(SPECIAL); return [rng.chance(0.3) ? -x : x, "special number"]; }
      case 2: return [rng.float(), "number in [0, 1)"];
      case 3: return [rng.int(21) - 10, "small integer"];
      case 4: return [(rng.float() - 0.5) * 720, "angle in degrees"];
      default: return [(rng.float() - 0.5) * 2 ** rng.int(80), "number of random scale"];
    }
  }

  string() {
    const rng = this.rng;
    if (rng.chance(0.7)) { const s = rng.pick(WORDS); return [s, `string ${JSON.stringify(s.slice(0, 20))}`]; }
    const n = rng.pick([0, 1, 3, 8, 40, 1000]);
    let s = "";
    for (let i = 0; i < n; i++) s += String.fromCharCode(rng.chance(0.8) ? 32 + rng.int(95) : rng.int(0x10000));
    return [s, `random string of ${n}`];
  }

  /** A Float64Array/Float32Array (or another view) of random length and content. */
  typed(stride = 0, kind = null) {
    const rng = this.rng;
    const Type = kind ?? (rng.chance(0.5) ? Float64Array : Float32Array);
    const count = stride ? rng.pick([0, 1, 1, 2, 3, 7, 16]) : 0;
    const length = stride ? count * stride + (rng.chance(0.1) ? rng.int(3) + 1 : 0) : rng.pick([0, 1, 3, 4, 8, 9, 12, 16, 27, 33, 100]);
    const a = new Type(length);
    const mode = rng.int(3);
    for (let i = 0; i < length; i++) a[i] = mode === 0 ? rng.bits() : mode === 1 ? rng.pick(SPECIAL) : rng.float() * 2 - 1;
    return [a, `${Type.name}(${length}) of ${["raw bits", "specials", "numbers in [-1, 1)"][mode]}`];
  }

  /** Flat numbers of `count` plausible elements of a format. */
  flat(format, Type = Float64Array) {
    const rng = this.rng;
    const count = rng.pick([0, 1, 1, 2, 3, 5, 12]);
    const values = [];
    for (let i = 0; i < count; i++) values.push(...element(rng, format));
    return [Type === Array ? values : Type.from(values), `${Type.name}(${values.length}) of ${count} plausible ${format}`];
  }

  instance(name, live = true) {
    const pool = this.pool();
    const list = live ? pool[name] : pool.freed[name];
    if (!list || list.length === 0) return [undefined, `no ${live ? "live" : "freed"} ${name}`];
    return [this.rng.pick(list), `${live ? "a live" : "a freed"} ${name}`];
  }

  /** A value of any JS type, mostly wrong for whatever it is passed to. */
  hostile(depth = 0) {
    const rng = this.rng;
    const pool = this.pool();
    switch (rng.int(23)) {
      case 0: case 1: return this.number();
      case 2: return this.string();
      case 3: return rng.pick([[null, "null"], [undefined, "undefined"], [true, "true"], [false, "false"]]);
      case 4: return rng.pick([[0n, "0n"], [2n ** 64n, "2n ** 64n"], [-1n, "-1n"]]);
      case 5: return rng.pick([[Symbol("fuzz"), "a symbol"], [Symbol.iterator, "Symbol.iterator"]]);
      case 6: return rng.pick([[() => 1, "an arrow function"], [class Fuzz {}, "a class"], [Math.sin, "Math.sin"]]);
      case 7: {
        const w = this.number()[0];
        return rng.pick([
          [{}, "{}"], [Object.create(null), "Object.create(null)"], [{ w, x: 0, y: 0 }, "{w,x,y} (no z)"],
          [{ w: "1", x: 0, y: 0, z: 0 }, "{w: '1', …}"], [{ x: 0, y: 0, z: 0, w: 1, extra: 2 }, "quaternion with an extra key"],
          [{ axis: [0, 0, 1], angle: w }, "{axis, angle}"], [{ degrees: "yes" }, "{degrees: 'yes'}"], [{ degree: true }, "{degree: true} (a typo)"],
          [{ order: "wxyz", layout: 3 }, "{order, layout: 3}"], [{ tolerance: w }, "{tolerance}"], [{ __proto__: { degrees: true } }, "inherited degrees"],
          [{ valueOf: () => 1, toString: () => "ZYX" }, "valueOf/toString object"], [{ [Symbol.toPrimitive]: () => { throw SENTINEL; } }, "toPrimitive throws"],
          [new Date(0), "a Date"], [/x/, "a RegExp"], [new Map(), "a Map"], [Promise.resolve(1), "a Promise"], [new Error("x"), "an Error"],
        ]);
      }
      case 8: return rng.pick([
        [{ get w() { throw SENTINEL; }, x: 0, y: 0, z: 0 }, "a quaternion whose w getter throws"],
        [new Proxy({}, { get() { throw SENTINEL; }, has() { throw SENTINEL; }, ownKeys() { throw SENTINEL; }, getOwnPropertyDescriptor() { throw SENTINEL; } }), "a Proxy that throws"],
        [new Proxy([1, 0, 0], { get(t, k) { if (k === "length") return 3; throw SENTINEL; } }), "an array Proxy that throws on elements"],
        [Object.defineProperty([0, 0, 0, 1], 0, { get() { throw SENTINEL; } }), "an array whose element getter throws"],
        [Object.freeze([0, 0, 1]), "a frozen array"],
      ]);
      case 9: case 10: {
        const n = rng.pick([0, 1, 2, 3, 4, 5, 8, 9, 10, 12]);
        const a = [];
        for (let i = 0; i < n; i++) a.push(depth < 2 && rng.chance(0.2) ? this.hostile(depth + 1)[0] : this.number()[0]);
        return [a, `array of ${n} (mostly numbers)`];
      }
      case 11: return rng.pick([
        [[[1, 0, 0], [0, 1]], "ragged matrix"], [[[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]], "4 rows"],
        [[[[1]]], "nested array"], [[[0, 0, 1]], "one Vec3 in an array"], [[["1", "0", "0"]], "strings in rows"],
        [new Array(rng.pick([3, 4, 9, 1000])), "sparse array"], [[1, , 3], "array with a hole"],
        [{ length: rng.pick([3, 4, -1, NaN, 1e9, 2 ** 32]), 0: 1, 1: 0, 2: 0 }, "array-like object"],
        [deep(rng.pick([10, 1000])), "deeply nested arrays"],
      ]);
      case 12: case 13: return this.typed();
      case 14: {
        const Type = rng.pick([Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array, Int32Array, Uint32Array, BigInt64Array, BigUint64Array]);
        const a = new Type(rng.pick([0, 3, 4, 9]));
        return [a, `${Type.name}(${a.length})`];
      }
      case 15: return rng.pick([
        [new DataView(new ArrayBuffer(32)), "a DataView"], [new ArrayBuffer(32), "an ArrayBuffer"],
        [new Float64Array(new SharedArrayBuffer(32)), "a Float64Array on a SharedArrayBuffer"],
        [new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).subarray(rng.int(4), 8), "a Float64Array subarray (offset)"],
        [new Float32Array([0, 0, 0, 1, 0, 0, 0, 1]).subarray(1, 5), "a Float32Array subarray (offset)"],
        detached(rng), shrunk(), tracking(),
      ]);
      case 16: case 17: return this.instance(rng.pick([...this.classes.keys()]), rng.chance(0.8));
      case 18: {
        const rotations = pool.Rotation ?? [];
        const n = rng.pick([0, 1, 2, 3, 5]);
        const a = [];
        for (let i = 0; i < n; i++) a.push(rng.chance(0.9) ? rng.pick(rotations) : rng.pick([...(pool.freed.Rotation ?? []), 1, null]));
        return [a, `array of ${n} Rotations (some maybe freed or not Rotations)`];
      }
      case 19: return this.flat(rng.pick(FORMATS), rng.pick([Float64Array, Float32Array, Array]));
      case 20: return this.options();
      case 21: {
        const arrays = pool.WasmArray ?? [];
        if (arrays.length && rng.chance(0.5)) return [rng.pick(arrays).array, "a view into wasm memory (a WasmArray's .array)"];
        return this.typed();
      }
      default: return rng.pick([[globalThis, "globalThis"], [this.mod, "the module namespace"], [this.classes.get("Rotation") ?? {}, "the Rotation class"]]);
    }
  }

  options(keys = ["degrees", "order", "layout", "orthonormalize", "tolerance"]) {
    const rng = this.rng;
    const o = {};
    for (const key of keys) {
      if (!rng.chance(0.5)) continue;
      o[key] = rng.chance(0.8) ? this.plausibleOption(key) : this.hostile(2)[0];
    }
    if (rng.chance(0.05)) o.degree = true;
    return [o, `options {${Object.keys(o).join(", ")}}`];
  }

  plausibleOption(key) {
    const rng = this.rng;
    switch (key) {
      case "degrees": case "orthonormalize": return rng.chance(0.5);
      case "order": return rng.pick(["xyzw", "wxyz"]);
      case "layout": return rng.pick(["row-major", "column-major"]);
      case "tolerance": return rng.pick([0, 1e-12, 1e-6, 1e-3, 1, -1, NaN]);
      default: return this.number()[0];
    }
  }

  /** A plausible value for a parameter of the .d.ts, by its type and name. */
  plausible(param, context) {
    const rng = this.rng;
    const { name } = param;
    const alternatives = splitTop(param.type, "|");
    const type = rng.pick(alternatives);
    const literal = /^"([^"]*)"$/.exec(type);
    if (literal) return [literal[1], `"${literal[1]}"`];
    if (type.startsWith("{")) {
      const keys = [...type.matchAll(/(\w+)\?:/g)].map((m) => m[1]);
      return keys.length ? this.options(keys) : this.hostile();
    }
    switch (type) {
      case "number":
        if (/count/.test(name)) return [rng.pick([0, 1, 2, 10, 1000]), "a small count"];
        if (/^t$|exponent/.test(name)) return [rng.chance(0.8) ? rng.float() * 1.4 - 0.2 : this.number()[0], "t"];
        if (/seed/.test(name)) return [rng.u32(), "a seed"];
        if (/length/.test(name)) return [rng.pick([0, 1, 3, 4, 9, 12, 36]), "a length"];
        if (/tolerance/.test(name)) return [rng.pick([0, 1e-12, 1e-6]), "a tolerance"];
        return this.number();
      case "boolean": return [rng.chance(0.5), "a boolean"];
      case "string":
        if (/sequence/.test(name)) return [rng.pick(SEQUENCES), "a sequence"];
        if (/^(from|to)$/.test(name)) { const f = rng.pick(FORMATS); context[name] = f; return [f, `format ${f}`]; }
        return this.string();
      case "Vec3": case "[number, number, number]":
        return [element(rng, "rotation-vector"), "a Vec3"];
      case "Vec3[]": {
        const n = context.pairs ?? (context.pairs = rng.pick([1, 2, 3, 5]));
        return [Array.from({ length: n }, () => element(rng, "rotation-vector")), `${n} Vec3`];
      }
      case "Quaternion": { const [x, y, z, w] = unitQuaternion(rng); return [{ w, x, y, z }, "a {w,x,y,z}"]; }
      case "Matrix3": return [matrixOf(unitQuaternion(rng)), "a rotation matrix (rows)"];
      case "Rotation": return this.instance("Rotation");
      case "Rotation[]": {
        const n = context.keys ?? (context.keys = rng.pick([1, 2, 3, 4]));
        return [Array.from({ length: n }, () => this.instance("Rotation")[0]), `${n} Rotations`];
      }
      case "ArrayLike<number>": case "Float64Array": case "Float32Array": {
        const Type = type === "Float32Array" ? Float32Array : type === "Float64Array" ? Float64Array : rng.pick([Array, Float64Array]);
        return this.plausibleArray(name, Type, context);
      }
      case "WasmArray": {
        const WasmArray = this.classes.get("WasmArray");
        if (!WasmArray) return this.hostile();
        const [values, description] = this.plausibleArray(name, rng.pick([Float64Array, Float32Array]), context);
        const w = WasmArray.from(values);
        this.pool().created.push(w);
        return [w, `WasmArray.from(${description})`];
      }
      default: return this.hostile();
    }
  }

  /** Flat numbers shaped by the parameter's name. */
  plausibleArray(name, Type, context) {
    const rng = this.rng;
    if (/times/.test(name)) {
      const n = context.keys ?? (context.keys = rng.pick([2, 2, 3, 4, 6]));
      let t = (rng.float() - 0.5) * 10;
      const times = Array.from({ length: n }, () => (t += rng.float() * 2 + 1e-3));
      return [Type === Array ? times : Type.from(times), `${n} increasing times`];
    }
    if (/quaternions|rotations/.test(name) || /^[ab]$/.test(name) && context.label !== "alignVectors") {
      const n = context.keys ?? context.count ?? (context.count = rng.pick([1, 1, 2, 3, 8]));
      const values = Array.from({ length: n }, () => element(rng, "quaternion")).flat();
      return [Type === Array ? values : Type.from(values), `${n} quaternions`];
    }
    if (/vectors|angles|^[ab]$/.test(name)) {
      const n = context.pairs ?? context.count ?? (context.count = rng.pick([1, 2, 3, 8]));
      const values = Array.from({ length: n }, () => element(rng, "rotation-vector")).flat();
      return [Type === Array ? values : Type.from(values), `${n} vectors`];
    }
    if (/weights/.test(name)) {
      const n = context.keys ?? context.pairs ?? 2;
      return [Array.from({ length: n }, () => rng.float() * 3), `${n} weights`];
    }
    if (/input|output|values/.test(name)) {
      const format = name === "output" ? context.to ?? rng.pick(FORMATS) : context.from ?? rng.pick(FORMATS);
      const n = context.count ?? (context.count = rng.pick([0, 1, 2, 5]));
      const values = Array.from({ length: n }, () => element(rng, format)).flat();
      return [Type === Array ? values : Type.from(values), `${n} plausible ${format}`];
    }
    if (/matrix/.test(name)) return [Type.from(matrixOf(unitQuaternion(rng)).flat()), "9 matrix numbers"];
    if (/quaternion/.test(name)) return [Type.from(unitQuaternion(rng)), "4 quaternion numbers"];
    return this.typed(0, Type === Array ? Float64Array : Type);
  }
}

function deep(n) {
  let a = [0, 0, 1];
  for (let i = 0; i < n; i++) a = [a];
  return a;
}

function detached(rng) {
  const buffer = new ArrayBuffer(8 * rng.pick([4, 9]));
  const view = new Float64Array(buffer);
  structuredClone(buffer, { transfer: [buffer] });
  return [view, "a Float64Array over a detached ArrayBuffer"];
}

function shrunk() {
  const buffer = new ArrayBuffer(64, { maxByteLength: 128 });
  const view = new Float64Array(buffer, 0, 8);
  buffer.resize(16);
  return [view, "a fixed-length Float64Array out of bounds of its shrunk resizable buffer"];
}

function tracking() {
  const buffer = new ArrayBuffer(32, { maxByteLength: 128 });
  const view = new Float64Array(buffer);
  view.set([0, 0, 0, 1]);
  return [view, "a length-tracking Float64Array on a resizable buffer"];
}

export { STRIDE, unitQuaternion, matrixOf, splitTop };
