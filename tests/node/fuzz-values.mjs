// Seeded random values for the JS fuzzer (fuzz-worker.mjs): a deterministic
// generator, the discovery of every export (functions, classes' constructors,
// static methods and accessors, prototype methods and accessors, symbol keys
// too), the declarations of the shipped .d.ts (pkg/dist/index.d.ts and every
// module it re-exports, so arguments can be plausible for their declared
// types as often as hostile), and values of every JS type. Each value comes
// with a short description, which is what failure reports print (printing
// the value itself could run a hostile getter).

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
const WELL_KNOWN = new Map(Object.getOwnPropertyNames(Symbol).filter((k) => typeof Symbol[k] === "symbol").map((k) => [Symbol[k], `Symbol.${k}`]));
/** A property key as the .d.ts writes it: `name`, or `[Symbol.dispose]` for a well-known symbol. */
const keyText = (key) => (typeof key === "symbol" ? `[${WELL_KNOWN.get(key) ?? key.description}]` : key);
/** `Class.prototype.name` or `Class.prototype[Symbol.dispose]`. */
export const memberLabel = (owner, where, text) => `${owner}${where === "static" ? "" : ".prototype"}${text.startsWith("[") ? "" : "."}${text}`;

/**
 * Every callable the module exports: functions, and for each class its
 * constructor, static methods and accessors, prototype methods and accessors
 * (symbol keys too). Names starting with "__" would be wasm-bindgen's
 * internals; they are listed as skipped (the new layer has none).
 *
 * `prefixes` are the names an error message of that target may start with:
 * the function's own name, or Class.name. `[Symbol.dispose]` is free() by
 * another name, so its messages may name free.
 */
export function discover(mod) {
  const targets = [];
  const skipped = [];
  const classes = new Map();
  const exports = Object.keys(mod).sort();
  for (const name of exports) {
    const value = mod[name];
    if (typeof value !== "function") {
      skipped.push(`${name} (not a function)`);
      continue;
    }
    if (!isClass(value)) {
      targets.push({ kind: "function", owner: null, key: name, fn: value, label: name, prefixes: [name, value.name].filter(Boolean) });
      continue;
    }
    classes.set(name, value);
    targets.push({ kind: "new", owner: name, key: "constructor", fn: value, label: `new ${name}`, prefixes: [name] });
    const members = (object, where) => {
      for (const key of Reflect.ownKeys(object)) {
        if (where === "static" && ["length", "name", "prototype"].includes(key)) continue;
        if (where === "prototype" && key === "constructor") continue;
        const text = keyText(key);
        const label = memberLabel(name, where, text);
        if (typeof key === "string" && key.startsWith("__")) { skipped.push(`${label} (internal)`); continue; }
        const d = Object.getOwnPropertyDescriptor(object, key);
        const own = key === Symbol.dispose ? "free" : text;
        const prefixes = [own, `${name}.${own}`, text, `${name}.${text}`];
        const kind = where === "static" ? "static" : "method";
        if (typeof d.value === "function") targets.push({ kind, owner: name, key, fn: d.value, label, prefixes });
        else if (!d.get && !d.set) skipped.push(`${label} (not a function)`);
        if (d.get) targets.push({ kind: where === "static" ? "static getter" : "getter", owner: name, key, fn: d.get, label: `${label} (get)`, prefixes });
        if (d.set) targets.push({ kind: where === "static" ? "static setter" : "setter", owner: name, key, fn: d.set, label: `${label} (set)`, prefixes });
      }
    };
    members(value, "static");
    members(value.prototype, "prototype");
  }
  return { targets, skipped, classes, exports };
}

// --- the .d.ts declarations

/** Splits on `sep` at the top level (outside (), [], {}, <>, quotes and template literals). */
export function splitTop(text, sep) {
  const parts = [];
  let depth = 0, quote = null, start = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quote) { if (c === quote) quote = null; continue; }
    if (c === '"' || c === "'" || c === "`") quote = c;
    else if ("([{<".includes(c)) depth++;
    else if (")]}>".includes(c) && !(c === ">" && text[i - 1] === "=")) depth--;
    else if (text.startsWith(sep, i) && depth === 0) { parts.push(text.slice(start, i).trim()); start = i + sep.length; i += sep.length - 1; }
  }
  const last = text.slice(start).trim();
  if (last) parts.push(last);
  return parts;
}

/** The index just after the bracket that closes the one at `open`. */
function closing(text, open) {
  const pairs = { "(": ")", "[": "]", "{": "}", "<": ">" };
  let depth = 0, quote = null;
  for (let i = open; i < text.length; i++) {
    const c = text[i];
    if (quote) { if (c === quote) quote = null; continue; }
    if (c === '"' || c === "'" || c === "`") quote = c;
    else if (c in pairs) depth++;
    else if (")]}>".includes(c) && !(c === ">" && text[i - 1] === "=")) { depth--; if (depth === 0) return i + 1; }
  }
  throw new Error(`unbalanced ${text[open]} in declaration: ${text.slice(open, open + 120)}`);
}

const stripComments = (text) => text.replace(/\/\*[\s\S]*?\*\//g, "").replace(/^\s*\/\/.*$/gm, "");

/** Top-level statements: up to a `;`, or up to the `}` closing a class/interface body. */
function statements(text) {
  const out = [];
  let depth = 0, quote = null, start = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quote) { if (c === quote) quote = null; continue; }
    if (c === '"' || c === "'" || c === "`") quote = c;
    else if ("([{".includes(c)) depth++;
    else if (")]}".includes(c)) {
      depth--;
      if (c === "}" && depth === 0 && /^\s*(export\s+)?(declare\s+)?(abstract\s+)?(class|interface|namespace|enum)\b/.test(text.slice(start, i))) {
        out.push(text.slice(start, i + 1).trim());
        start = i + 1;
      }
    } else if (c === ";" && depth === 0) { out.push(text.slice(start, i).trim()); start = i + 1; }
  }
  if (text.slice(start).trim()) out.push(text.slice(start).trim());
  return out.filter(Boolean);
}

/** `(a: T, b?: U)` → [{ name, optional, rest, type }]. */
function params(list) {
  return splitTop(list, ",").map((p) => {
    const colon = splitTop(p, ":")[0].length;
    const head = p.slice(0, colon).trim();
    const type = colon < p.length ? p.slice(colon + 1).trim() : "unknown";
    const rest = head.startsWith("...");
    const name = head.replace(/^\.\.\./, "");
    return { name: name.replace(/\?$/, ""), optional: name.endsWith("?") || rest, rest, type };
  });
}

/** `<T extends A = B, U>` → { T: "A", U: "unknown" }. */
function generics(text) {
  const out = {};
  if (!text) return out;
  for (const g of splitTop(text.slice(1, -1), ",")) {
    const m = /^(\w+)(?:\s+extends\s+([\s\S]+?))?(?:\s*=\s*([\s\S]+))?$/.exec(g.trim());
    if (m) out[m[1]] = (m[2] ?? m[3] ?? "unknown").trim();
  }
  return out;
}

/** One member or function declaration: name, generics, parameters (or null for a property). */
function callable(text) {
  let i = 0;
  const modifiers = [];
  for (;;) {
    const m = /^(public|private|protected|static|readonly|abstract|declare|get|set|async)\s+(?=[\w#[$])/.exec(text.slice(i));
    if (!m) break;
    modifiers.push(m[1]);
    i += m[0].length;
  }
  let name;
  if (text[i] === "[") {
    const end = closing(text, i);
    name = text.slice(i, end);
    i = end;
  } else {
    const m = /^[#\w$]+/.exec(text.slice(i));
    if (!m) return null;
    name = m[0];
    i += name.length;
  }
  if (text[i] === "?") i++;
  while (text[i] === " ") i++;
  let gen = "";
  if (text[i] === "<") { const end = closing(text, i); gen = text.slice(i, end); i = end; }
  if (text[i] !== "(") return { modifiers, name, generics: generics(gen), params: null, returns: text.slice(i).replace(/^\s*:\s*/, "") };
  const end = closing(text, i);
  return { modifiers, name, generics: generics(gen), params: params(text.slice(i + 1, end - 1)), returns: text.slice(end).replace(/^\s*:\s*/, "").trim() };
}

/**
 * The public declarations reachable from a .d.ts entry (`export * from`,
 * `export { … } from`, declarations, `import type` for the aliases used):
 *
 * - `exports`: name → { kind: "function" | "class" | "const", file, as } of every
 *   value export (type-only exports excluded);
 * - `signatures`: label → list of overloads (each a list of parameters), labels
 *   as the fuzzer's targets: `name`, `new Class`, `Class.static`,
 *   `Class.prototype.method`, `Class.prototype.x (get)`;
 * - `aliases`: type name → { generics, type } for every `type` (and the class
 *   names, as themselves); `classGenerics`: Class → { T: constraint }.
 *
 * `read(file)` returns a .d.ts file's text (file names relative to the entry).
 */
export function declarations(read, entry = "index.d.ts") {
  const files = new Map();
  const parse = (file) => {
    if (files.has(file)) return files.get(file);
    const info = { exports: new Map(), reexports: [], stars: [], imports: [], functions: new Map(), classes: new Map(), consts: new Set() };
    files.set(file, info);
    const dir = file.includes("/") ? file.slice(0, file.lastIndexOf("/") + 1) : "";
    const target = (spec) => dir + spec.replace(/^\.\//, "").replace(/\.js$/, ".d.ts");
    for (const s of statements(stripComments(read(file)))) {
      let m;
      if ((m = /^export\s+\*\s+from\s+["']([^"']+)["']$/.exec(s))) { info.stars.push(target(m[1])); continue; }
      if ((m = /^export\s+(type\s+)?\{([\s\S]*)\}\s+from\s+["']([^"']+)["']$/.exec(s))) {
        for (const item of splitTop(m[2], ",")) {
          const [, typeOnly, local, as] = /^(type\s+)?(\w+)(?:\s+as\s+(\w+))?$/.exec(item.trim());
          info.reexports.push({ name: as ?? local, local, file: target(m[3]), typeOnly: Boolean(m[1] || typeOnly) });
        }
        continue;
      }
      if ((m = /^import\s+(?:type\s+)?\{[\s\S]*\}\s+from\s+["']([^"']+)["']$/.exec(s))) { info.imports.push(target(m[1])); continue; }
      if ((m = /^export\s+(?:declare\s+)?function\s+([\s\S]*)$/.exec(s))) {
        const c = callable(m[1]);
        if (!info.functions.has(c.name)) info.functions.set(c.name, []);
        info.functions.get(c.name).push(c);
        info.exports.set(c.name, "function");
        continue;
      }
      if ((m = /^export\s+(?:declare\s+)?(?:abstract\s+)?class\s+(\w+)\s*(<[\s\S]*?>)?[^{]*\{([\s\S]*)\}$/.exec(s))) {
        const members = statements(m[3]).map(callable).filter(Boolean);
        info.classes.set(m[1], { generics: generics(m[2]), members });
        info.exports.set(m[1], "class");
        continue;
      }
      if ((m = /^export\s+(?:declare\s+)?(?:const|let|var)\s+(\w+)/.exec(s))) { info.exports.set(m[1], "const"); info.consts.add(m[1]); continue; }
      if ((m = /^export\s+(?:declare\s+)?type\s+(\w+)\s*(<[\s\S]*?>)?\s*=\s*([\s\S]*)$/.exec(s))) {
        info.aliases ??= new Map();
        info.aliases.set(m[1], { generics: generics(m[2]), type: m[3].trim() });
        continue;
      }
      if ((m = /^(?:export\s+)?(?:declare\s+)?type\s+(\w+)\s*(<[\s\S]*?>)?\s*=\s*([\s\S]*)$/.exec(s))) {
        info.aliases ??= new Map();
        info.aliases.set(m[1], { generics: generics(m[2]), type: m[3].trim() });
      }
    }
    for (const f of [...info.stars, ...info.imports, ...info.reexports.map((r) => r.file)]) parse(f);
    return info;
  };
  parse(entry);

  // Value exports of the entry, resolved through re-exports to their declaring file.
  const exports = new Map();
  const resolve = (file, name, seen = new Set()) => {
    const key = `${file}#${name}`;
    if (seen.has(key)) return null;
    seen.add(key);
    const info = files.get(file);
    if (info.exports.has(name)) return { kind: info.exports.get(name), file, local: name };
    for (const r of info.reexports) if (r.name === name && !r.typeOnly) return resolve(r.file, r.local, seen);
    for (const star of info.stars) { const found = resolve(star, name, seen); if (found) return found; }
    return null;
  };
  const names = (file, seen = new Set()) => {
    if (seen.has(file)) return [];
    seen.add(file);
    const info = files.get(file);
    return [...info.exports.keys(), ...info.reexports.filter((r) => !r.typeOnly).map((r) => r.name), ...info.stars.flatMap((s) => names(s, seen))];
  };
  for (const name of new Set(names(entry))) {
    const found = resolve(entry, name);
    if (found) exports.set(name, found);
  }

  const aliases = new Map();
  for (const info of files.values()) for (const [k, v] of info.aliases ?? []) aliases.set(k, v);
  const signatures = new Map();
  const classGenerics = new Map();
  const add = (label, c) => { if (!signatures.has(label)) signatures.set(label, []); signatures.get(label).push(c.params); };
  for (const [name, { kind, file, local }] of exports) {
    const info = files.get(file);
    if (kind === "function") for (const c of info.functions.get(local)) add(name, { ...c, params: c.params.map((p) => ({ ...p, generics: c.generics })) });
    if (kind !== "class") continue;
    const klass = info.classes.get(local);
    classGenerics.set(name, klass.generics);
    for (const m of klass.members) {
      if (m.name.startsWith("#") || m.params === null) continue;
      const isStatic = m.modifiers.includes("static");
      const label = memberLabel(name, isStatic ? "static" : "prototype", m.name);
      const withGenerics = (c) => ({ ...c, params: c.params.map((p) => ({ ...p, generics: { ...klass.generics, ...c.generics } })) });
      if (m.name === "constructor") add(`new ${name}`, withGenerics(m));
      else if (m.modifiers.includes("get")) add(`${label} (get)`, withGenerics(m));
      else if (m.modifiers.includes("set")) add(`${label} (set)`, withGenerics(m));
      else add(label, withGenerics(m));
    }
  }
  return { exports, signatures, aliases, classGenerics, files: [...files.keys()] };
}

// --- values

const AXES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
const SEQUENCES = [...AXES, ...AXES.map((s) => s.toLowerCase())];
export const FORMATS = ["quaternion", "quaternion-xyzw", "quaternion-wxyz", "matrix", "matrix-row-major", "matrix-column-major",
  "rotation-vector", "axis-angle", "modified-rodrigues", "rodrigues", ...SEQUENCES.map((s) => `euler-${s}`),
  "matrix4", "matrix4-row-major", "matrix4-column-major", "dual-quaternion", "dual-quaternion-xyzw", "dual-quaternion-wxyz",
  "exp-coords", "translation-quaternion"];
const WORDS = [...SEQUENCES, ...FORMATS, "xyzw", "wxyz", "row-major", "column-major", "float64", "float32",
  "", " ", "ZYY", "XYZW", "euler-", "euler-ZYXX", "quat", "matrix ", "Quaternion", "__proto__", "constructor", "toString",
  "NaN", "1e308", "\u0000", "\uD800", "é", "ＺＹＸ", "zYx", "<script>", "%00", "a".repeat(300),
  "modified-rodrigues", "rodrigues", "matrix4", "matrix4-column-major", "dual-quaternion", "exp-coords", "translation-quaternion",
  "intrinsic", "extrinsic", "+z", "-z", "+y", "I", "O", "T", "D3", "C4", "D0", "C-1", "world", "body"];

const SPECIAL = [0, -0, 1, -1, 0.5, 2, NaN, Infinity, -Infinity, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE,
  -Number.MIN_VALUE, 2.2250738585072014e-308, 1e308, 1e-308, 1e-150, 1e150, 1e300, 1e-300, 1e16, 1e6, 1e-6, 1e-12,
  Number.EPSILON, 1 + Number.EPSILON, Math.PI, Math.PI / 2, -Math.PI, 2 * Math.PI, Math.SQRT1_2, 90, 180, 360, 720,
  2 ** 31, 2 ** 32, 2 ** 53, 16777216, 16777217, 0.1, 3, 4, 9];

export function unitQuaternion(rng) {
  const q = [rng.float() - 0.5, rng.float() - 0.5, rng.float() - 0.5, rng.float() - 0.5];
  const n = Math.hypot(...q) || 1;
  return q.map((x) => x / n);
}

export function matrixOf([x, y, z, w]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** Numbers per element of a batch format (unknown formats: 3). */
export function strideOf(format) {
  if (/^matrix4/.test(format)) return 16;
  if (/^quaternion/.test(format) || format === "axis-angle") return 4;
  if (/^matrix/.test(format)) return 9;
  if (/^dual-quaternion/.test(format)) return 8;
  if (format === "translation-quaternion") return 7;
  if (format === "exp-coords") return 6;
  return 3;
}

/** Plausible numbers for one element of a format (x,y,z,w quaternions, matrices, angles). */
function element(rng, format) {
  const q = unitQuaternion(rng);
  if (format.startsWith("quaternion")) return rng.chance(0.1) ? q.map((x) => x * rng.pick([1e-150, 1e150, 0])) : q;
  if (format.startsWith("matrix")) {
    let m = matrixOf(q);
    if (format.startsWith("matrix4")) {
      const t = rng.chance(0.5) ? [0, 0, 0] : [rng.float() * 10, -rng.float(), rng.float() * 1e3];
      m = [[...m[0], t[0]], [...m[1], t[1]], [...m[2], t[2]], [0, 0, 0, 1]];
      if (format === "matrix4-column-major") m = [0, 1, 2, 3].map((c) => m.map((row) => row[c]));
    }
    m = m.flat();
    return rng.chance(0.2) ? m.map((x) => x + (rng.float() - 0.5) * rng.pick([1e-12, 1e-3, 1])) : m;
  }
  if (format === "axis-angle") return [q[0], q[1], q[2], (rng.float() - 0.5) * rng.pick([1, 10, 720, 1e6])];
  const t = () => (rng.float() - 0.5) * rng.pick([1, 100, 1e6]);
  if (format.startsWith("dual-quaternion")) {
    // Real part, then the dual part ½·t·q (in the format's order), sometimes not quite unit.
    const [x, y, z, w] = q, [tx, ty, tz] = [t(), t(), t()];
    const dual = [0.5 * (tx * w + ty * z - tz * y), 0.5 * (ty * w + tz * x - tx * z), 0.5 * (tz * w + tx * y - ty * x), -0.5 * (tx * x + ty * y + tz * z)];
    const k = rng.chance(0.2) ? rng.pick([2, 1e-3, 0]) : 1;
    const real = format.endsWith("wxyz") ? [w, x, y, z] : q, dualOrdered = format.endsWith("wxyz") ? [dual[3], dual[0], dual[1], dual[2]] : dual;
    return [...real.map((v) => v * k), ...dualOrdered];
  }
  if (format === "translation-quaternion") return [t(), t(), t(), ...q];
  if (format === "exp-coords") return [...q.slice(0, 3).map((v) => v * rng.pick([1, 3, 1e-9])), t(), t(), t()];
  return Array.from({ length: strideOf(format) }, () => (rng.float() - 0.5) * rng.pick([0.1, 7, 360, 1e6]));
}

/** An unbalanced-free type text with outer parentheses and `readonly` removed. */
function bare(type) {
  let t = type.trim();
  for (;;) {
    if (t.startsWith("readonly ")) { t = t.slice(9).trim(); continue; }
    if (t.startsWith("(") && closing(t, 0) === t.length) { t = t.slice(1, -1).trim(); continue; }
    return t;
  }
}

export class Values {
  /**
   * `pool()` returns the objects to draw from: { Rotation: [...], Slerp: [...], ... }
   * plus `freed` instances of each class and `created` (WasmArrays made for one call,
   * freed after it). `decl` is the result of declarations().
   */
  constructor(rng, mod, classes, pool, decl) {
    Object.assign(this, { rng, mod, classes, pool, decl });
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
    switch (rng.int(24)) {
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
          [{ x: w, y: 0, z: 0 }, "{x, y, z}"], [new (class Vector3 { constructor() { this.x = w; this.y = 1; this.z = 0; } })(), "a Vector3-like class instance"],
          [{ [Symbol("degrees")]: true }, "an options object with a symbol key"],
        ]);
      }
      case 8: return rng.pick([
        [{ get w() { throw SENTINEL; }, x: 0, y: 0, z: 0 }, "a quaternion whose w getter throws"],
        [new Proxy({}, { get() { throw SENTINEL; }, has() { throw SENTINEL; }, ownKeys() { throw SENTINEL; }, getOwnPropertyDescriptor() { throw SENTINEL; }, getPrototypeOf() { throw SENTINEL; } }), "a Proxy that throws"],
        [new Proxy([1, 0, 0], { get(t, k) { if (k === "length") return 3; throw SENTINEL; } }), "an array Proxy that throws on elements"],
        [Object.defineProperty([0, 0, 0, 1], 0, { get() { throw SENTINEL; } }), "an array whose element getter throws"],
        [Object.freeze([0, 0, 1]), "a frozen array"],
        revoked(rng.chance(0.5) ? [0, 0, 1] : { x: 0, y: 0, z: 1 }),
        [{ toQuaternionArray() { return [0, 0, 0, 1]; } }, "a rotation-like object (toQuaternionArray)"],
        [{ toQuaternionArray() { throw SENTINEL; } }, "a rotation-like object whose toQuaternionArray throws"],
        [{ toQuaternionArray: () => ({ length: 4, 0: NaN }) }, "a rotation-like object returning junk"],
        [{ get x() { throw SENTINEL; }, y: 0, z: 0 }, "a vector whose x getter throws"],
        [{ get w() { throw revoked({})[0]; }, x: 0, y: 0, z: 0 }, "a quaternion whose w getter throws a revoked Proxy"],
        [{ toQuaternionArray() { throw revoked(new Error("x"))[0]; } }, "a rotation-like object whose toQuaternionArray throws a revoked Proxy"],
        [{ toQuaternionArray() { throw Object.defineProperty(new Error("x"), "message", { get() { throw SENTINEL; } }); } }, "a rotation-like object whose exception's message throws"],
      ]);
      case 9: case 10: {
        const n = rng.pick([0, 1, 2, 3, 4, 5, 8, 9, 10, 12, 16]);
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
        [[{ x: 1, y: 0, z: 0 }, { x: 0, y: 1, z: 0 }], "an array of {x, y, z}"],
        [[{ w: 1, x: 0, y: 0, z: 0 }], "an array of {w, x, y, z}"],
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
        for (let i = 0; i < n; i++) a.push(rng.chance(0.9) ? rng.pick(rotations) : rng.pick([...(pool.freed.Rotation ?? []), 1, null, {}]));
        return [a, `array of ${n} Rotations (some maybe freed or not Rotations)`];
      }
      case 19: return this.flat(rng.pick(FORMATS), rng.pick([Float64Array, Float32Array, Array]));
      case 20: return this.options(["degrees", "order", "layout", "orthonormalize", "tolerance"]);
      case 21: {
        const arrays = pool.WasmArray ?? [];
        if (arrays.length && rng.chance(0.5)) return [rng.pick(arrays).array, "a view into wasm memory (a WasmArray's .array)"];
        return this.typed();
      }
      case 22: {
        // A value of another class's shape: an instance's getters copied into a plain object.
        const r = rng.pick(pool.Rotation ?? [undefined]);
        if (r) return [{ w: r.w, x: r.x, y: r.y, z: r.z }, "a Rotation's {w, x, y, z} as a plain object"];
        return this.number();
      }
      default: return rng.pick([[globalThis, "globalThis"], [this.mod, "the module namespace"], [this.classes.get("Rotation") ?? {}, "the Rotation class"]]);
    }
  }

  /** An options object with some of `keys` (plausible values for `types[key]` when given). */
  options(keys, types = {}, context = {}) {
    const rng = this.rng;
    const o = {};
    for (const key of keys) {
      if (!rng.chance(0.5)) continue;
      if (!rng.chance(0.8)) o[key] = this.hostile(2)[0];
      // `out` of the batch functions: a typed array of either element type, of a length
      // that is sometimes the result's (its declared type is a conditional one).
      else if (key === "out") o[key] = this.plausibleOption(key);
      else if (types[key]) o[key] = this.typeValue(types[key], { name: key }, context)[0];
      else o[key] = this.plausibleOption(key);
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
      case "rotationTolerance": case "translationTolerance": return rng.pick([0, 1e-12, 1e-6, 1, -1, NaN, Infinity]);
      case "out": return new (rng.pick([Float64Array, Float32Array]))(rng.pick([0, 3, 4, 6, 8, 9, 12, 16, 18, 20, 27, 36]));
      default: return this.number()[0];
    }
  }

  /** The string literals a type stands for (through aliases, unions and template literals), or null. */
  literals(type, generics = {}, seen = 0) {
    if (seen > 20) return null;
    const t = bare(type);
    const alternatives = splitTop(t, "|");
    if (alternatives.length > 1) {
      const all = alternatives.map((a) => this.literals(a, generics, seen + 1));
      return all.every(Boolean) ? all.flat() : null;
    }
    let m;
    if ((m = /^"([^"]*)"$/.exec(t)) || (m = /^'([^']*)'$/.exec(t))) return [m[1]];
    if ((m = /^`([^`]*)`$/.exec(t))) {
      let out = [""];
      for (const part of m[1].split(/(\$\{[^}]*\})/)) {
        if (!part) continue;
        const inner = /^\$\{([^}]*)\}$/.exec(part);
        const options = inner ? this.literals(inner[1], generics, seen + 1) : [part];
        if (!options) return null;
        out = out.flatMap((prefix) => options.map((o) => prefix + o));
      }
      return out;
    }
    if (generics[t]) return this.literals(generics[t], generics, seen + 1);
    const alias = this.decl?.aliases.get(t);
    if (alias) return this.literals(alias.type, generics, seen + 1);
    return null;
  }

  /** For a (resolved) fixed-size tuple of numbers, nested or not: its shape, e.g. [3] or [3, 3]; else null. */
  tupleShape(type, generics = {}, seen = 0) {
    if (seen > 20) return null;
    const t = this.resolve(type, generics);
    if (!t.startsWith("[") || closing(t, 0) !== t.length) return null;
    const items = splitTop(t.slice(1, -1), ",").map((x) => x.replace(/^\w+\s*:\s*/, ""));
    if (items.every((x) => bare(x) === "number")) return [items.length];
    const inner = items.map((x) => this.tupleShape(x, generics, seen + 1));
    if (inner.every((s) => s && s.join() === inner[0].join())) return [items.length, ...inner[0]];
    return null;
  }

  /** An alias or generic name replaced by what it stands for (once per level). */
  resolve(type, generics = {}) {
    let t = bare(type);
    for (let i = 0; i < 20; i++) {
      const m = /^(\w+)(<[\s\S]*>)?$/.exec(t);
      if (!m) return t;
      if (generics[m[1]]) { t = bare(generics[m[1]]); continue; }
      const alias = this.decl?.aliases.get(m[1]);
      if (!alias) return t;
      t = bare(alias.type);
    }
    return t;
  }

  /** A plausible value for a parameter of the .d.ts, by its declared type and name. */
  plausible(param, context) {
    return this.typeValue(param.type, param, context, param.generics ?? {});
  }

  typeValue(type, param, context, generics = {}, depth = 0) {
    const rng = this.rng;
    const name = param.name ?? "";
    if (depth > 12) return this.hostile();
    const t = bare(type);
    const alternatives = splitTop(t, "|");
    if (alternatives.length > 1) {
      // Literal unions as one list, so each literal is equally likely.
      const lits = this.literals(t, generics);
      if (lits) return this.literal(lits, name, context);
      // A fixed-size tuple among the alternatives fixes how many flat numbers an ArrayLike gets.
      const shape = alternatives.map((a) => this.tupleShape(a, generics)).find(Boolean);
      const choice = rng.pick(alternatives);
      if (shape && /^ArrayLike<number>$|^Float(64|32)Array/.test(bare(choice))) {
        const n = shape.reduce((a, b) => a * b, 1);
        return this.fixedArray(n, name, bare(choice).startsWith("Float32") ? Float32Array : rng.pick([Array, Float64Array]));
      }
      if (shape && /\[\]$/.test(bare(choice)) && rng.chance(0.7)) {
        const tuple = alternatives.find((a) => this.tupleShape(a, generics));
        return this.typeValue(tuple, param, context, generics, depth + 1);
      }
      return this.typeValue(choice, param, context, generics, depth + 1);
    }
    const lits = this.literals(t, generics);
    if (lits) return this.literal(lits, name, context);
    if (t.includes("&") && splitTop(t, "&").length > 1) {
      // An intersection of option objects: the union of their keys.
      const types = {};
      for (const part of splitTop(t, "&")) {
        for (const [k, v] of Object.entries(this.objectKeys(this.resolve(part, generics)))) types[k.replace(/\?$/, "")] = v;
      }
      return this.options(Object.keys(types), types, context);
    }
    if (t.startsWith("{")) {
      const keys = this.objectKeys(t);
      const required = Object.keys(keys).filter((k) => !k.endsWith("?"));
      const plain = Object.fromEntries(Object.entries(keys).map(([k, v]) => [k.replace(/\?$/, ""), v]));
      if (required.length === 0) return this.options(Object.keys(plain), plain, context);
      // An object of required fields: {x, y, z} and {w, x, y, z} get a vector or a unit quaternion.
      const names = Object.keys(plain).sort().join();
      if (names === "x,y,z") { const [x, y, z] = this.vector(name); return [{ x, y, z }, "an {x, y, z}"]; }
      if (names === "w,x,y,z") {
        if (rng.chance(0.2) && this.pool().Rotation?.length) return this.instance("Rotation");
        const [x, y, z, w] = unitQuaternion(rng);
        return [{ w, x, y, z }, "a {w, x, y, z}"];
      }
      const o = {};
      for (const [k, v] of Object.entries(plain)) if (!keys[`${k}?`] || rng.chance(0.5)) o[k] = this.typeValue(v, { name: k }, context, generics, depth + 1)[0];
      return [o, `an object {${Object.keys(o).join(", ")}}`];
    }
    const shape = this.tupleShape(t, generics);
    if (shape) return this.tuple(shape, name);
    if (t.startsWith("[") && name === "axes" && rng.chance(0.7)) return this.davenportAxes();
    if (t.startsWith("[")) {
      const items = splitTop(t.slice(1, -1), ",");
      const values = items.map((x) => this.typeValue(x.replace(/^\w+\??\s*:\s*/, ""), param, context, generics, depth + 1));
      return [values.map((v) => v[0]), `[${values.map((v) => v[1]).join(", ")}]`];
    }
    if (/\[\]$/.test(t)) {
      const item = t.slice(0, -2);
      const n = /rotations|keys/.test(name) ? (context.keys ??= rng.pick([1, 2, 3, 4])) : /^[ab]$|vectors|points/.test(name) ? (context.pairs ??= rng.pick([1, 2, 3, 5])) : rng.pick([0, 1, 2, 3, 5]);
      const values = Array.from({ length: n }, () => this.typeValue(item, param, context, generics, depth + 1));
      return [values.map((v) => v[0]), `${n} × ${values[0]?.[1] ?? item}`];
    }
    const m = /^(\w+)(?:<([\s\S]*)>)?$/.exec(t);
    const head = m?.[1] ?? t;
    switch (head) {
      case "number": return this.plausibleNumber(name);
      case "boolean": return [rng.chance(0.5), "a boolean"];
      case "string":
        if (/sequence/.test(name)) return [rng.pick(SEQUENCES), "a sequence"];
        if (/^(from|to)$/.test(name)) return this.literal(FORMATS, name, context);
        return this.string();
      case "true": return [true, "true"];
      case "false": return [false, "false"];
      case "null": return [null, "null"];
      case "undefined": case "void": return [undefined, "undefined"];
      case "unknown": case "any": return rng.chance(0.5) ? [undefined, "undefined"] : this.hostile();
      case "ArrayLike": case "Float64Array": case "Float32Array": case "Array": case "ReadonlyArray": {
        const Type = head === "Float32Array" ? Float32Array : head === "Float64Array" ? Float64Array : rng.pick([Array, Float64Array]);
        return this.plausibleArray(name, Type, context);
      }
      case "WasmArray": {
        const WasmArray = this.classes.get("WasmArray");
        if (!WasmArray) return this.hostile();
        const element = m[2] ? this.literals(m[2], generics)?.[0] : undefined;
        const kind = element ?? (context.element ??= rng.pick(["float64", "float32"]));
        const [values, description] = this.plausibleArray(name, kind === "float32" ? Float32Array : Float64Array, context);
        const w = WasmArray.from(values);
        this.pool().created.push(w);
        return [w, `WasmArray.from(${description})`];
      }
      default:
        if (this.classes.has(head)) return this.instance(head, rng.chance(0.97));
        if (generics[head]) return this.typeValue(generics[head], param, context, generics, depth + 1);
        if (this.decl?.aliases.has(head)) return this.typeValue(this.decl.aliases.get(head).type, param, context, generics, depth + 1);
        return this.hostile();
    }
  }

  /** `{ a?: T; b: U }` → { "a?": "T", b: "U" }. */
  objectKeys(t) {
    const out = {};
    if (!t.startsWith("{")) return out;
    for (const member of splitTop(t.slice(1, -1), ";").flatMap((x) => splitTop(x, ","))) {
      const m = /^(?:readonly\s+)?(\w+)(\??)\s*:\s*([\s\S]+)$/.exec(member.trim());
      if (m) out[`${m[1]}${m[2]}`] = m[3].trim();
    }
    return out;
  }

  /** One of the literals; a format named `from`/`to` is remembered so arrays fit it. */
  literal(list, name, context) {
    const s = this.rng.pick(list);
    if (/^(from|to)$/.test(name)) context[name] = s;
    if (/element|type/.test(name) && /^float(32|64)$/.test(s)) context.element ??= s;
    return [s, JSON.stringify(s)];
  }

  plausibleNumber(name) {
    const rng = this.rng;
    if (/count/.test(name)) return [rng.pick([0, 1, 2, 10, 1000]), "a small count"];
    if (/^t$|exponent|^n$/.test(name)) return [rng.chance(0.8) ? rng.float() * 1.4 - 0.2 : this.number()[0], "t"];
    if (/seed/.test(name)) return [rng.u32(), "a seed"];
    if (/length/.test(name)) return [rng.pick([0, 1, 3, 4, 9, 12, 36]), "a length"];
    if (/tolerance/.test(name)) return [rng.pick([0, 1e-12, 1e-6]), "a tolerance"];
    if (/angle/.test(name)) return [(rng.float() - 0.5) * rng.pick([1, 7, 720]), "an angle"];
    return this.number();
  }

  vector(name) {
    const rng = this.rng;
    if (/axis|forward|up|from|to/.test(name) && rng.chance(0.5)) return unitQuaternion(rng).slice(0, 3);
    return element(rng, "rotation-vector");
  }

  /** Three Davenport axes that are accepted (the second ⟂ the first and the third): the rows
   *  of a random rotation matrix, or coordinate axes of a Tait-Bryan or proper Euler
   *  sequence, each scaled by a random positive length. */
  davenportAxes() {
    const rng = this.rng;
    const scale = (v) => { const s = rng.pick([1, 1e-3, 2.5, 1e3]); return v.map((c) => c * s); };
    if (rng.chance(0.5)) return [matrixOf(unitQuaternion(rng)).map(scale), "perpendicular axes (rotation rows)"];
    const unit = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    const i = rng.pick([0, 1, 2]), j = rng.pick([0, 1, 2].filter((k) => k !== i));
    const k = rng.chance(0.5) ? i : 3 - i - j;
    return [[unit[i], unit[j], unit[k]].map(scale), "coordinate axes of an Euler sequence"];
  }

  /** A value for a tuple shape: [3] a vector, [4] a unit quaternion, [3, 3] matrix rows (or orthonormal axes). */
  tuple(shape, name) {
    const rng = this.rng;
    const key = shape.join();
    if (key === "3") return [this.vector(name), "a Vec3"];
    if (key === "4") return [unitQuaternion(rng), "4 quaternion numbers"];
    if (key === "3,3") return [matrixOf(unitQuaternion(rng)), "a rotation matrix (rows)"];
    const n = shape.reduce((a, b) => a * b, 1);
    const flat = Array.from({ length: n }, () => rng.float() - 0.5);
    const nest = (values, dims) => (dims.length === 1 ? values : Array.from({ length: dims[0] }, (_, i) => nest(values.slice(i * (values.length / dims[0]), (i + 1) * (values.length / dims[0])), dims.slice(1))));
    return [nest(flat, shape), `a tuple [${key}]`];
  }

  /** `n` flat numbers for a parameter of a fixed size (an ArrayLike standing for a tuple). */
  fixedArray(n, name, Type) {
    const rng = this.rng;
    let values;
    if (n === 4) values = unitQuaternion(rng);
    else if (n === 9) values = matrixOf(unitQuaternion(rng)).flat();
    else if (n === 3) values = this.vector(name);
    else values = Array.from({ length: n }, () => rng.float() - 0.5);
    return [Type === Array ? values : Type.from(values), `${Type.name}(${n}) for a tuple of ${n}`];
  }

  /** Flat numbers shaped by the parameter's name. */
  plausibleArray(name, Type, context) {
    const rng = this.rng;
    const make = (values, text) => [Type === Array ? values : Type.from(values), text];
    if (/times/.test(name)) {
      const n = context.keys ?? (context.keys = rng.pick([2, 2, 3, 4, 6]));
      let t = (rng.float() - 0.5) * 10;
      return make(Array.from({ length: n }, () => (t += rng.float() * 2 + 1e-3)), `${n} increasing times`);
    }
    if (/quaternions|rotations/.test(name) || (/^[ab]$/.test(name) && context.label !== "alignVectors")) {
      const n = context.keys ?? context.count ?? (context.count = rng.pick([1, 1, 2, 3, 8]));
      return make(Array.from({ length: n }, () => element(rng, "quaternion")).flat(), `${n} quaternions`);
    }
    if (/vectors|angles|points|^[ab]$/.test(name)) {
      const n = (context.pairs ??= context.count ?? (context.count = rng.pick([1, 2, 3, 8])));
      return make(Array.from({ length: n }, () => element(rng, "rotation-vector")).flat(), `${n} vectors`);
    }
    if (/weights/.test(name)) {
      const n = context.keys ?? context.pairs ?? context.count ?? 2;
      return make(Array.from({ length: n }, () => rng.float() * 3), `${n} weights`);
    }
    if (/input|output|values/.test(name)) {
      const guess = /rotateVectors/.test(context.label) ? "rotation-vector" : /Quaternions/.test(context.label) ? "quaternion" : rng.pick(FORMATS);
      const format = name === "output" ? context.to ?? guess : context.from ?? guess;
      const n = context.count ?? (context.count = rng.pick([0, 1, 2, 5]));
      return make(Array.from({ length: n }, () => element(rng, format)).flat(), `${n} plausible ${format}`);
    }
    if (/matrices4/.test(name)) {
      // transformPoints: as many 4×4 transforms as points (or one for all), with a translation.
      const n = rng.chance(0.3) ? 1 : (context.pairs ??= context.count ?? (context.count = rng.pick([1, 2, 3, 8])));
      const one = () => {
        const m = element(rng, "matrix4");
        for (const k of [3, 7, 11]) m[k] = (rng.float() - 0.5) * rng.pick([1, 100, 1e6]);
        return m;
      };
      return make(Array.from({ length: n }, one).flat(), `${n} 4×4 transforms (row-major)`);
    }
    // Issue 15: RigidTransform's 8 dual-quaternion numbers, 6 exp coords, 16 numbers of a 4×4.
    if (/dualQuaternion/.test(name)) {
      const real = unitQuaternion(rng), t = element(rng, "rotation-vector");
      // The dual part ½ t q_r (x, y, z, w), from t as a pure quaternion.
      const [x, y, z, w] = real;
      const dual = [0.5 * (t[0] * w + t[1] * z - t[2] * y), 0.5 * (t[1] * w + t[2] * x - t[0] * z), 0.5 * (t[2] * w + t[0] * y - t[1] * x), -0.5 * (t[0] * x + t[1] * y + t[2] * z)];
      return make([...real, ...dual], "8 dual-quaternion numbers");
    }
    if (/expCoords/.test(name)) return make([...element(rng, "rotation-vector"), ...element(rng, "rotation-vector")], "6 exp coords");
    if (/matrix/.test(name) && /fromMatrix4/.test(context.label ?? "")) {
      const m = matrixOf(unitQuaternion(rng)), t = element(rng, "rotation-vector");
      return make([...m[0], t[0], ...m[1], t[1], ...m[2], t[2], 0, 0, 0, 1], "16 numbers of a rigid 4×4 (row-major)");
    }
    if (/matrix|matrices/.test(name)) return make(matrixOf(unitQuaternion(rng)).flat(), "9 matrix numbers");
    if (/quaternion/.test(name)) return make(unitQuaternion(rng), "4 quaternion numbers");
    return this.typed(0, Type === Array ? Float64Array : Type);
  }
}

function deep(n) {
  let a = [0, 0, 1];
  for (let i = 0; i < n; i++) a = [a];
  return a;
}

function revoked(target) {
  const { proxy, revoke } = Proxy.revocable(target, {});
  revoke();
  return [proxy, `a revoked Proxy of ${Array.isArray(target) ? "an array" : "an object"}`];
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
