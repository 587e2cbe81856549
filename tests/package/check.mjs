// The packed-package test: run from a fresh folder where the `npm pack`
// tarball of pkg/ is installed, importing "rotations" exactly as a user would
// (Node picks the package's "node" entry, dist/node.js), and
// "rotations/inline". Covers what only the shipped package shows: class
// checks, free() (a no-op on Rotation, a release on WasmArray, Slerp and
// RotationSpline), Symbol.dispose, the no-op init/initSync, require() of the
// same module, the SIMD and baseline builds, and the conversions.
import { test } from "node:test";
import assert from "node:assert/strict";
import { cpSync, readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import * as rotations from "rotations";
import init, {
  initSync,
  Rotation,
  Slerp,
  RotationSpline,
  convert,
  composeQuaternions,
  rotateVectors,
  slerpQuaternions,
  alignVectors,
  randomQuaternions,
  continuousQuaternions,
  unwrapEulerAngles,
  WasmArray,
  convertInto,
  composeQuaternionsInto,
  rotateVectorsInto,
  slerpQuaternionsInto,
} from "rotations";

const close = (a, b, tolerance = 1e-15) => {
  assert.equal(a.length, b.length);
  a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= tolerance, `${a} vs ${b}`));
};

test("init() and initSync() are idempotent no-ops: the module is ready on import", async () => {
  // Ready before any init call (this is the first test to run).
  assert.deepEqual(Rotation.fromRotationVector([0, 0, 1]).toRotationVector(), [0, 0, 1]);
  assert.equal(await init(), undefined);
  assert.equal(await init(), undefined);
  // Whatever code written for the old API passes, nothing is loaded again.
  assert.equal(await init({ module_or_path: "nowhere.wasm" }), undefined);
  assert.equal(initSync(), undefined);
  assert.equal(initSync({ module: new Uint8Array(8) }), undefined);
  assert.equal(init, rotations.init);
  assert.equal(initSync, rotations.initSync);
  close(Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true }).apply([1, 0, 0]), [0, 1, 0]);
});

test("require(\"rotations\") gives the same module as import", () => {
  const required = createRequire(import.meta.url)("rotations");
  assert.equal(required.Rotation, Rotation);
  assert.equal(required.convert, convert);
  assert.equal(required.default, init);
  assert.deepEqual(Object.keys(required).filter((key) => key !== "__esModule").sort(), Object.keys(rotations).sort());
});

test("rotations/inline: the same API, ready on import, its rotations work with the main entry's", async () => {
  const inline = await import("rotations/inline");
  assert.deepEqual(Object.keys(inline).sort(), Object.keys(rotations).sort());
  await inline.default();
  const a = inline.Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  const b = Rotation.fromEuler("ZYX", [0, 0, 90], { degrees: true });
  assert.ok(a.compose(b).equals(Rotation.fromEuler("ZYX", [90, 0, 90], { degrees: true }), 1e-15));
  close(b.compose(a).apply([1, 2, 3]), b.apply(a.apply([1, 2, 3])), 1e-15);
  assert.ok(new Slerp([0, 1], [a, b]).at(1).equals(b, 1e-15));
  assert.ok(a.equals(Rotation.fromQuaternion(a.toQuaternion()), 0));
  const q = randomQuaternions(100, 5);
  assert.deepEqual(Array.from(inline.convert(q, "quaternion", "euler-ZYX")), Array.from(convert(q, "quaternion", "euler-ZYX")));
});

test("the lecture's worked examples", () => {
  const r1 = Rotation.fromRotationVector([Math.PI / 2, 0, 0]);
  const r2 = Rotation.fromRotationVector([0, Math.PI / 2, 0]);
  close(r1.difference(r2).toMatrix().flat(), [0, 0, 1, -1, 0, 0, 0, -1, 0]);
  assert.ok(Math.abs(r1.angleTo(r2, { degrees: true }) - 120) < 1e-12);
  const axis = r1.difference(r2).toAxisAngle().axis;
  close(axis, [-1, 1, -1].map((c) => c / Math.sqrt(3)));

  const q = Rotation.fromQuaternion({ w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 });
  close(q.apply([1, 0, 0]), [0, 0, -1]);

  const a = Rotation.fromRotationVector([0, 0, 179], { degrees: true });
  const b = Rotation.fromRotationVector([0, 0, -179], { degrees: true });
  assert.ok(Math.abs(a.angleTo(b, { degrees: true }) - 2) < 1e-12);

  const g1 = Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true });
  const g2 = Rotation.fromEuler("ZYX", [90, 89, 90], { degrees: true });
  assert.ok(Math.abs(g1.angleTo(g2, { degrees: true }) - 1) < 1e-12);
  assert.equal(g1.toEuler("ZYX").gimbalLock, true);
  assert.equal(g2.toEuler("ZYX").gimbalLock, false);

  assert.ok(Rotation.fromQuaternion([1, 2, 3, 4]).equals(Rotation.fromQuaternion([-1, -2, -3, -4])));
});

test("results are plain JS values", () => {
  const r = Rotation.fromEuler("zyz", [10, 20, 30], { degrees: true });
  const q = r.toQuaternion();
  assert.deepEqual(Object.keys(q), ["w", "x", "y", "z"]);
  assert.ok(Array.isArray(r.toMatrix()) && Array.isArray(r.toMatrix()[0]));
  assert.ok(Array.isArray(r.toRotationVector()));
  const e = r.toEuler("zyz", { degrees: true });
  assert.equal(e.sequence, "zyz");
  close(e.angles, [10, 20, 30], 1e-12);
  assert.equal(JSON.stringify(Rotation.identity()), '{"w":1,"x":0,"y":0,"z":0}');
  assert.ok(r.toMatrixArray("column-major") instanceof Float64Array);
});

test("batch conversion keeps the element type", () => {
  const q64 = convert(new Float64Array([90, 0, 0, 0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true });
  assert.ok(q64 instanceof Float64Array);
  close(Array.from(q64), [0, 0, Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-15);
  const q32 = convert(new Float32Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true });
  assert.ok(q32 instanceof Float32Array);
  const m = convert(q64, "quaternion", "matrix-column-major");
  assert.equal(m.length, 18);
  const back = convert(m, "matrix-column-major", "euler-ZYX", { degrees: true });
  close(Array.from(back), [90, 0, 0, 0, 0, 90], 1e-12);
  assert.equal(composeQuaternions(q64, q64).length, 8);
  close(Array.from(rotateVectors(q64.subarray(0, 4), new Float64Array([1, 0, 0]))), [0, 1, 0]);
  assert.equal(slerpQuaternions(q64, q64, 0.5).length, 8);
});

test("keyframe slerp", () => {
  const s = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  assert.ok(Math.abs(s.at(0.5).toAxisAngle({ degrees: true }).angle - 90) < 1e-12);
  assert.equal(s.sample(new Float64Array([0, 0.5, 1])).length, 12);
  assert.throws(() => s.at(2), { name: "RangeError", message: "Slerp.at: t = 2 is outside [0, 1]; give a value in that range" });
});

test("a non-Rotation where a Rotation is expected is a TypeError", () => {
  const r = Rotation.identity();
  for (const [value, description] of [
    [{}, "an object"],
    [null, "null"],
    [undefined, "undefined"],
    [[0, 0, 0, 1], "an array of 4"],
    ["identity", "a string"],
    [new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 0, 1]), "a Slerp"],
  ]) {
    assert.throws(() => r.compose(value), { name: "TypeError", message: `compose: other must be a Rotation, got ${description}` });
  }
  assert.throws(() => r.angleTo(42), { name: "TypeError", message: "angleTo: other must be a Rotation, got the number 42" });
});

test("Rotation.free() and [Symbol.dispose]() are no-ops: the rotation stays usable", () => {
  const r = Rotation.fromEuler("XYZ", [1, 2, 3]);
  const before = r.toQuaternion();
  const other = Rotation.identity();
  assert.equal(r.free(), undefined);
  r.free();
  assert.deepEqual(r.toQuaternion(), before);
  assert.ok(other.compose(r).equals(r, 1e-15));
  assert.equal(typeof Symbol.dispose, "symbol");
  const scoped = Rotation.identity();
  assert.equal(typeof scoped[Symbol.dispose], "function");
  scoped[Symbol.dispose]();
  scoped[Symbol.dispose]();
  assert.ok(scoped.inverse().equals(Rotation.identity(), 0));
});

test("WasmArray, Slerp and RotationSpline free() releases; later use is a TypeError named after the call", () => {
  const s = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 0, 1]);
  s.free();
  s.free(); // twice is harmless
  assert.throws(() => s.at(0), { name: "TypeError", code: "freed", message: "Slerp.at: this Slerp was freed; use it only before calling free()" });
  assert.throws(() => s.sample([0]), { name: "TypeError", message: "Slerp.sample: this Slerp was freed; use it only before calling free()" });
  const disposed = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 0, 1]);
  disposed[Symbol.dispose]();
  assert.throws(() => disposed.at(0), { name: "TypeError", code: "freed" });

  const spline = new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  spline.free();
  spline.free();
  assert.throws(() => spline.at(0.5), { name: "TypeError", code: "freed", message: "RotationSpline.at: this RotationSpline was freed; use it only before calling free()" });
  assert.throws(() => spline.angularVelocity(0.5), { name: "TypeError", message: /^RotationSpline\.angularVelocity: this RotationSpline was freed/ });
  const disposedSpline = new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  disposedSpline[Symbol.dispose]();
  assert.throws(() => disposedSpline.sample([0]), { name: "TypeError", code: "freed" });

  const array = WasmArray.from(new Float64Array([0, 0, 0, 1]));
  const matrices = new WasmArray(9);
  array.free();
  array.free();
  assert.throws(() => array.array, { name: "TypeError", code: "freed", message: "WasmArray.array: this WasmArray was freed; use it only before calling free()" });
  assert.throws(() => array.length, { name: "TypeError", message: /^WasmArray\.length: this WasmArray was freed/ });
  assert.throws(() => convertInto(array, "quaternion", matrices, "matrix"), {
    name: "TypeError",
    code: "freed",
    message: "convertInto: input was freed; use a WasmArray only before calling free()",
  });
  matrices[Symbol.dispose]();
  assert.throws(() => matrices.type, { name: "TypeError", code: "freed" });
});

test("using blocks (compiled by tsc): rotations stay, WasmArrays and keyframe tracks are freed at the end of the block", async () => {
  // Node 20 does not parse `using` yet; using.ts is compiled by the pinned tsc
  // (scripts/test-package.sh), as a TypeScript user's code would be.
  const { scoped } = await import("./using.js");
  const { rotation, array, slerp, spline, inside } = scoped();
  close(inside, [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0], 3e-16);
  assert.ok(rotation.equals(Rotation.fromRotationVector([0, 0, Math.PI / 2]), 1e-15));
  assert.throws(() => array.array, { name: "TypeError", code: "freed" });
  assert.throws(() => slerp.at(0), { name: "TypeError", code: "freed" });
  assert.throws(() => spline.at(0), { name: "TypeError", code: "freed" });
});

test("bad input throws TypeError or RangeError named after the function", () => {
  assert.throws(() => Rotation.fromEuler("ZYY", [0, 0, 0]), { name: "TypeError", message: /^fromEuler: unknown sequence "ZYY"/ });
  assert.throws(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]), {
    name: "RangeError",
    message: "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
  });
  assert.throws(() => Rotation.fromMatrix([[1, 0.031, 0], [0, 1, 0], [0, 0, 1]]), {
    name: "RangeError",
    message: "fromMatrix: not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
  });
  assert.throws(() => Rotation.fromQuaternion("1,0,0,0"), { name: "TypeError", code: "wrong-type" });
  assert.throws(() => Rotation.fromMatrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]]), { name: "RangeError", code: "not-orthogonal" });
  assert.throws(() => convert(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0]), "quaternion", "matrix"), { code: "zero-length", index: 1 });
  assert.ok(Math.abs(Rotation.fromEuler("ZYX", [0, 89, 0], { degrees: true }).toEuler("ZYX", { degrees: true }).lockDistance - 1) < 1e-12);
  assert.throws(() => convert(new Float64Array(3), "quaternion", "matrix"), { name: "TypeError" });
  assert.throws(() => Rotation.fromAxisAngle([0, 0, 1], NaN), { name: "RangeError", message: "fromAxisAngle: angle is NaN; every number must be finite" });
  // and the module still works
  close(Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true }).apply([1, 0, 0]), [0, 1, 0]);
});

test("interpolation: slerp variants, pow, keyframes from Rotation objects, the C² spline", () => {
  const a = Rotation.identity();
  const b = Rotation.fromRotationVector([0, 0, 0.5]);
  close(a.slerpLong(b, 0.5).toRotationVector(), [0, 0, -(Math.PI - 0.25)], 1e-14);
  close(a.nlerp(b, 0.5).toRotationVector(), [0, 0, 0.25]);
  close(Rotation.fromRotationVector([0, 0.6, 0]).pow(0.5).toRotationVector(), [0, 0.3, 0], 1e-16);
  const keys = [a, b, Rotation.fromRotationVector([0.5, 0, 0.5])];
  const s = new Slerp([0, 1, 2], keys);
  close(s.at(0.5).toRotationVector(), [0, 0, 0.25]);
  const spline = new RotationSpline([0, 1, 2], keys);
  close(spline.at(1).toRotationVector(), [0, 0, 0.5]);
  assert.equal(spline.angularVelocity(0.5).length, 3);
  assert.equal(spline.sample(new Float64Array([0, 1, 2])).length, 12);
  assert.equal(spline.angularVelocities([0, 2]).length, 6);
  close(spline.angularAcceleration(0), [0, 0, 0], 1e-12);
  // the key objects are still usable
  close(keys[1].toRotationVector(), [0, 0, 0.5]);
  assert.throws(() => spline.at(3), { name: "RangeError", message: "RotationSpline.at: t = 3 is outside [0, 2]; give a value in that range" });
});

test("fitting: mean, random, between, alignVectors", () => {
  const m = Rotation.mean([Rotation.fromRotationVector([0, 0, 0.1]), Rotation.fromRotationVector([0, 0, 0.3])]);
  close(m.toRotationVector(), [0, 0, 0.2]);
  assert.equal(Rotation.random(7).angleTo(Rotation.random(7)), 0);
  close(Array.from(randomQuaternions(2, 7).subarray(0, 4)), Rotation.random(7).toQuaternionArray(), 0);
  close(Rotation.between([1, 0, 0], [0, 0, 5]).apply([1, 0, 0]), [0, 0, 1], 3e-16);
  const truth = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  const a = [[1, 0, 0], [0, 1, 0], [0.3, 0.4, 0.5]];
  const fit = alignVectors(a, a.map((v) => truth.apply(v)));
  assert.ok(fit.rotation instanceof Rotation);
  assert.ok(fit.rotation.angleTo(truth) < 1e-14 && fit.rms < 1e-14);
});

test("sequences: sign-continuous quaternions and unwrapped Euler angles", () => {
  close(Array.from(continuousQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99]))), [0, 0, 0, 1, 0, 0, 0.1, 0.99], 0);
  const unwrapped = unwrapEulerAngles(new Float32Array([179, 0, 0, -179, 0, 0]), { degrees: true });
  assert.ok(unwrapped instanceof Float32Array);
  close(Array.from(unwrapped), [179, 0, 0, 181, 0, 0], 0);
});

test("the SIMD and baseline wasm builds compute the same bits", async () => {
  // The Node entry loaded the SIMD build (this Node supports it). A second copy
  // of the package's dist/, whose rotations_bg.wasm.gz is the baseline build,
  // loads that one through the same entry; compare.
  const dist = dirname(fileURLToPath(import.meta.resolve("rotations")));
  const copy = fileURLToPath(new URL("./baseline/", import.meta.url));
  cpSync(dist, join(copy, "dist"), { recursive: true });
  writeFileSync(join(copy, "package.json"), '{ "type": "module" }\n');
  cpSync(join(dist, "rotations_nosimd_bg.wasm.gz"), join(copy, "dist", "rotations_bg.wasm.gz"));
  assert.notDeepEqual(readFileSync(join(copy, "dist", "rotations_bg.wasm.gz")), readFileSync(join(dist, "rotations_bg.wasm.gz")));
  const web = await import(new URL("./baseline/dist/node.js", import.meta.url));
  assert.notEqual(web.convert, convert);
  const q = randomQuaternions(2000, 11);
  for (const to of ["matrix", "euler-ZYX", "euler-zxz", "rotation-vector", "axis-angle"]) {
    assert.deepEqual(Array.from(web.convert(q, "quaternion", to)), Array.from(convert(q, "quaternion", to)), to);
  }
  const e = convert(q, "quaternion", "euler-XYZ");
  assert.deepEqual(Array.from(web.convert(e, "euler-XYZ", "quaternion")), Array.from(convert(e, "euler-XYZ", "quaternion")));
  const m = convert(q, "quaternion", "matrix");
  assert.deepEqual(Array.from(web.convert(m, "matrix", "quaternion")), Array.from(convert(m, "matrix", "quaternion")));
  assert.deepEqual(Array.from(web.composeQuaternions(q, q.slice().reverse())), Array.from(composeQuaternions(q, q.slice().reverse())));
  assert.deepEqual(Array.from(web.slerpQuaternions(q, q.slice().reverse(), 0.3)), Array.from(slerpQuaternions(q, q.slice().reverse(), 0.3)));
});

test("WasmArray: zero-copy batch work in wasm memory", () => {
  const n = 100;
  const q = randomQuaternions(n, 3);
  const input = WasmArray.from(q);
  const output = new WasmArray(9 * n);
  assert.equal(input.type, "float64");
  assert.equal(output.length, 9 * n);
  convertInto(input, "quaternion", output, "matrix");
  assert.deepEqual(Array.from(output.array), Array.from(convert(q, "quaternion", "matrix")));
  const q32 = new WasmArray(4 * n, "float32");
  q32.array.set(q);
  const m32 = new WasmArray(9 * n, "float32");
  convertInto(q32, "quaternion", m32, "matrix");
  assert.ok(m32.array instanceof Float32Array);
  const product = new WasmArray(4 * n);
  composeQuaternionsInto(input, input, product);
  const rotated = new WasmArray(3);
  rotateVectorsInto(WasmArray.from(new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2])), WasmArray.from(new Float64Array([1, 0, 0])), rotated);
  close(Array.from(rotated.array), [0, 1, 0], 3e-16);
  slerpQuaternionsInto(input, input, 0.5, product);
  assert.throws(() => convertInto(input, "quaternion", input, "quaternion-wxyz"), { name: "TypeError", message: "convertInto: output must be a different WasmArray from the inputs, got the same WasmArray as input" });
  assert.throws(() => convertInto(input, "quaternion", m32, "matrix"), { name: "TypeError", code: "wrong-type" });
  assert.throws(() => convertInto(input, "quaternion", new WasmArray(5), "matrix"), { name: "TypeError", message: "convertInto: output needs 900 numbers, got 5" });
  assert.throws(() => convertInto(q, "quaternion", output, "matrix"), { name: "TypeError", message: /^convertInto: input must be a WasmArray/ });
  for (const a of [input, output, q32, m32, product, rotated]) a.free();
});

test("every exported class, function, method, getter, type and field of the .d.ts has JSDoc with an @example", () => {
  // The installed package's declarations: the names its entry's api.d.ts
  // re-exports, looked up in the files they come from (following re-exports).
  // Internal exports of those files (helpers the entry does not re-export)
  // are not API.
  const root = dirname(createRequire(import.meta.url).resolve("rotations/package.json"));
  const dist = join(root, "dist");
  assert.match(readFileSync(join(dist, "index.d.ts"), "utf8"), /export \* from "\.\/api\.js"/);
  const missing = [];
  let declarations = 0;

  // Names a file takes from others: `export { A } from "./x.js"`, or `import { A } from "./x.js"` + `export { A }`.
  const sources = (text) => {
    const from = new Map();
    for (const [, names, file] of text.matchAll(/(?:export|import) (?:type )?\{([^}]*)\} from "\.\/([\w-]+)\.js"/g)) {
      for (const name of names.split(",").map((n) => n.replace(/^type /, "").trim()).filter(Boolean)) from.set(name, file);
    }
    return from;
  };

  const check = (file, names) => {
    const text = readFileSync(join(dist, `${file}.d.ts`), "utf8");
    let doc = null;
    let inComment = false;
    let depth = 0; // braces open at the start of the line
    let inPublic = false; // inside the body of a public declaration
    const found = new Set();
    for (const line of text.split("\n")) {
      const trimmed = line.trim();
      if (!inComment && trimmed.startsWith("/**")) { inComment = true; doc = ""; }
      if (inComment) {
        doc += trimmed + "\n";
        if (trimmed.endsWith("*/")) inComment = false;
        continue;
      }
      const opens = (trimmed.match(/[{]/g) ?? []).length - (trimmed.match(/[}]/g) ?? []).length;
      const top = depth === 0 ? trimmed.match(/^export (?:declare )?(?:function|class|type|interface|const) (\w+)/) : null;
      if (top) {
        inPublic = names.has(top[1]);
        if (inPublic) {
          found.add(top[1]);
          declarations++;
          if (!doc || !doc.includes("@example")) missing.push(`${file}: ${top[1]}`);
        }
      } else if (depth > 0 && inPublic && trimmed !== "" && !/^[})|]/.test(trimmed) && !/^(#private;|private constructor\(\);)$/.test(trimmed)) {
        // A member of a class or interface, or a field of an object type (an option too).
        const member = trimmed.match(/^(?:static |readonly |get |set )*(\[Symbol\.\w+\]|\w+)\??\s*[(:<]/);
        if (member) {
          declarations++;
          if (!doc || !doc.includes("@example")) missing.push(`${file}: ${member[1]} in "${trimmed.slice(0, 50)}"`);
        }
      }
      if (trimmed !== "") doc = null;
      depth += opens;
      if (depth === 0 && !top) inPublic = false;
    }
    // Names this file only passes on.
    const from = sources(text);
    const onward = new Map();
    for (const name of names) {
      if (found.has(name)) continue;
      const next = from.get(name);
      assert.ok(next, `${name} is neither declared in nor re-exported by ${file}.d.ts`);
      onward.set(next, (onward.get(next) ?? new Set()).add(name));
    }
    for (const [next, more] of onward) check(next, more);
  };

  const api = readFileSync(join(dist, "api.d.ts"), "utf8");
  const byFile = new Map();
  for (const [name, file] of sources(api)) byFile.set(file, (byFile.get(file) ?? new Set()).add(name));
  assert.ok(byFile.size >= 8, `api.d.ts re-exports from only ${byFile.size} files`);
  for (const [file, names] of byFile) check(file, names);
  assert.ok(declarations > 100, `only ${declarations} declarations found: the parser no longer matches the .d.ts`);
  assert.deepEqual(missing, [], `without an @example: ${missing.join(", ")}`);
});

test("modified Rodrigues parameters and Rodrigues vectors from the packed package (issue 13)", () => {
  const t = Math.tan(Math.PI / 8);
  const r = Rotation.fromModifiedRodrigues([0, 0, t]);
  close(r.toRotationVector(), [0, 0, Math.PI / 2], 3e-16);
  close(r.toModifiedRodrigues(), [0, 0, t], 1e-16);
  close(r.toRodrigues(), [0, 0, 1], 3e-16);
  assert.ok(Rotation.fromRodrigues([0, 0, 1]).equals(r, 1e-15));
  const half = Rotation.fromQuaternion({ w: 0, x: 1, y: 0, z: 0 });
  assert.throws(() => half.toRodrigues(), (e) => e instanceof RangeError && e.code === "half-turn" && e.message.startsWith("toRodrigues: a half turn"));
  const p32 = convert(new Float32Array([0, 0, 0, 1]), "quaternion", "modified-rodrigues");
  assert.ok(p32 instanceof Float32Array);
  assert.deepEqual(Array.from(convert(new Float64Array([0, 0, t]), "modified-rodrigues", "rodrigues")).map((v) => Math.round(v * 1e12) / 1e12), [0, 0, 1]);
});
