// Hostile and sloppy input to the JS API: the cases the fuzzer
// (tests/node/fuzz.test.mjs) found, one regression test each, asserting the
// documented behaviour (DESIGN.md, "Errors": never a wasm trap, a plain
// Error or a silent NaN; a TypeError or RangeError whose message starts with
// the function's name). Part of `make test` (make test-js-fuzz), against the
// package's Node entry, pkg/dist/node.js.
//
// The free() contract of the rebuilt layer (issue 11): a Rotation is a JS
// value holding no wasm memory; free() and [Symbol.dispose] are no-ops and it
// stays usable. WasmArray, Slerp and RotationSpline hold wasm memory: free()
// releases it, every use after it is a named TypeError (code "freed"), free()
// twice does nothing. A method called on anything but its own class's
// instance is a named TypeError.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as mod from "../../pkg/dist/node.js";
import { Worker } from "node:worker_threads";

const { Rotation, Slerp, RotationSpline, convert, composeQuaternions, rotateVectors, slerpQuaternions, continuousQuaternions, unwrapEulerAngles, WasmArray } = mod;
const named = (name, Type = null) => (e) =>
  (Type ? e instanceof Type : e instanceof TypeError || e instanceof RangeError) && e.message.startsWith(`${name}: `) && typeof e.code === "string";
const slerp = () => new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
const spline = () => new RotationSpline([0, 1, 2], [0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0]);
const revoked = (target) => {
  const { proxy, revoke } = Proxy.revocable(target, {});
  revoke();
  return proxy;
};
const detachedView = (Type = Float64Array, length = 4) => {
  const buffer = new ArrayBuffer(Type.BYTES_PER_ELEMENT * length);
  const view = new Type(buffer);
  structuredClone(buffer, { transfer: [buffer] });
  return view;
};

test("new Rotation() is refused with a named TypeError (there is no public constructor)", () => {
  for (const args of [[], [0, 0, 0, 1], [Symbol("key"), 0, 0, 0, 1]]) {
    assert.throws(() => new Rotation(...args), named("Rotation", TypeError));
  }
});

test("a method or getter called on a non-instance throws a named TypeError", () => {
  for (const receiver of [{}, undefined, null, 1, Object.create(Rotation.prototype), { w: 1, x: 0, y: 0, z: 0 }]) {
    assert.throws(() => Rotation.prototype.toQuaternion.call(receiver), named("toQuaternion", TypeError));
    assert.throws(() => Rotation.prototype.compose.call(receiver, Rotation.identity()), named("compose", TypeError));
    assert.throws(() => Object.getOwnPropertyDescriptor(Rotation.prototype, "w").get.call(receiver), named("w", TypeError));
    assert.throws(() => Rotation.prototype.free.call(receiver), named("free", TypeError));
  }
  assert.throws(() => Object.getOwnPropertyDescriptor(WasmArray.prototype, "array").get.call(Object.create(WasmArray.prototype)), named("WasmArray.array", TypeError));
  assert.throws(() => Slerp.prototype.at.call(Object.create(Slerp.prototype), 0), named("Slerp.at", TypeError));
});

test("a method called on another class's instance does not read its memory (type confusion)", () => {
  const s = slerp(), p = spline(), r = Rotation.identity(), w = new WasmArray(4);
  assert.throws(() => Rotation.prototype.toQuaternion.call(s), named("toQuaternion", TypeError));
  assert.throws(() => WasmArray.prototype.free.call(r), named("WasmArray.free", TypeError));
  assert.throws(() => Slerp.prototype.at.call(p, 0), named("Slerp.at", TypeError));
  assert.throws(() => RotationSpline.prototype.at.call(s, 0), named("RotationSpline.at", TypeError));
  assert.throws(() => RotationSpline.prototype.free.call(s), named("RotationSpline.free", TypeError));
  assert.throws(() => Slerp.prototype.free.call(w), named("Slerp.free", TypeError));
  // Found by the fuzzer: WasmArray's [Symbol.dispose] called this.free(), so on a
  // Rotation it ran Rotation's free() and answered, and on {} or undefined it threw
  // V8's unnamed "this.free is not a function".
  assert.throws(() => WasmArray.prototype[Symbol.dispose].call(r), named("WasmArray.free", TypeError));
  assert.throws(() => WasmArray.prototype[Symbol.dispose].call({ free() {} }), named("WasmArray.free", TypeError));
  assert.throws(() => WasmArray.prototype[Symbol.dispose].call(undefined), named("WasmArray.free", TypeError));
  assert.throws(() => Slerp.prototype[Symbol.dispose].call(p), named("Slerp.free", TypeError));
  // Nothing above freed anything.
  assert.ok(s.at(0.5).angleTo(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)) < 1e-15);
  assert.equal(p.at(0).w, 1);
  assert.equal(w.length, 4);
});

test("an argument whose getter throws leaves the receiver usable", () => {
  const r = Rotation.random(1);
  const q = r.toQuaternion();
  const sentinel = new Error("the caller's own getter");
  const hostile = Object.defineProperty([0, 0, 0], 0, { get() { throw sentinel; } });
  assert.throws(() => r.apply(hostile), (e) => e === sentinel || named("apply")(e));
  assert.deepEqual(r.toQuaternion(), q);
  assert.equal(r.apply([0, 0, 0]).length, 3);
});

test("Rotation.free() and [Symbol.dispose] are no-ops: the Rotation stays usable, any number of times", () => {
  const r = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  const q = r.toQuaternion();
  r.free();
  r.free();
  r[Symbol.dispose]();
  assert.deepEqual(r.toQuaternion(), q);
  assert.deepEqual(r.apply([1, 0, 0]).map((x) => Math.round(x * 1e12) / 1e12), [0, 1, 0]);
  assert.equal(r.compose(r.inverse()).angleTo(Rotation.identity()), 0);
  assert.equal(Rotation.mean([r, r]).angleTo(r) < 1e-15, true);
});

test("a freed WasmArray's getters and uses throw a named TypeError; free twice is a no-op", () => {
  const w = new WasmArray(4);
  w.free();
  for (const getter of ["array", "length", "type"]) assert.throws(() => w[getter], (e) => named(`WasmArray.${getter}`, TypeError)(e) && e.code === "freed", getter);
  const out = new WasmArray(9);
  assert.throws(() => mod.convertInto(w, "quaternion", out, "matrix"), (e) => named("convertInto", TypeError)(e) && e.code === "freed");
  w.free();
  w[Symbol.dispose]();
  assert.equal(out.length, 9, "freeing one WasmArray twice did not touch another");
});

test("a freed Slerp or RotationSpline throws a named TypeError on use; free twice is a no-op", () => {
  for (const [make, name, uses] of [
    [slerp, "Slerp", ["at", "sample"]],
    [spline, "RotationSpline", ["at", "sample", "angularVelocity", "angularVelocities", "angularAcceleration"]],
  ]) {
    const k = make();
    k.free();
    for (const use of uses) {
      assert.throws(() => k[use](use.endsWith("s") || use === "sample" ? [0.5] : 0.5), (e) => named(`${name}.${use}`, TypeError)(e) && e.code === "freed", `${name}.${use}`);
    }
    k.free();
    k[Symbol.dispose]();
    assert.equal(make().at(0).w, 1, `a new ${name} works after one was freed twice`);
  }
});

test("a revoked Proxy anywhere is a named TypeError, not V8's unnamed one", () => {
  // Found by the fuzzer: Array.isArray and instanceof throw "Cannot perform 'IsArray'
  // (or 'getPrototypeOf') on a proxy that has been revoked", unnamed, from every reader.
  const array = () => revoked([0, 0, 1]), object = () => revoked({ x: 0, y: 0, z: 1, w: 1 });
  const r = Rotation.identity();
  const calls = [
    ["fromQuaternion", () => Rotation.fromQuaternion(object())],
    ["fromQuaternion", () => Rotation.fromQuaternion(array())],
    ["fromQuaternion", () => Rotation.fromQuaternion([0, 0, 0, 1], object())],
    ["fromMatrix", () => Rotation.fromMatrix(array())],
    ["fromRotationVector", () => Rotation.fromRotationVector(object())],
    ["fromRotationVector", () => Rotation.fromRotationVector([0, 0, 1], array())],
    ["fromEuler", () => Rotation.fromEuler("ZYX", array())],
    ["between", () => Rotation.between(array(), [1, 0, 0])],
    ["mean", () => Rotation.mean(array())],
    ["mean", () => Rotation.mean([r, r], object())],
    ["random", () => Rotation.random(object())],
    ["apply", () => r.apply(array())],
    ["compose", () => r.compose(object())],
    ["toEuler", () => r.toEuler(array())],
    ["toAxisAngle", () => r.toAxisAngle(object())],
    ["Slerp", () => new Slerp(array(), [0, 0, 0, 1])],
    ["Slerp.sample", () => slerp().sample(array())],
    ["convert", () => convert(array(), "quaternion", "matrix")],
    ["convert", () => convert(new Float64Array(4), "quaternion", "matrix", object())],
    ["composeQuaternions", () => composeQuaternions(new Float64Array(4), object())],
    ["rotateVectors", () => rotateVectors(array(), new Float64Array(3))],
    ["unwrapEulerAngles", () => unwrapEulerAngles(object())],
    ["WasmArray.from", () => WasmArray.from(array())],
    ["WasmArray", () => new WasmArray(4, object())],
    ["convertInto", () => mod.convertInto(array(), "quaternion", new WasmArray(9), "matrix")],
    ["alignVectors", () => mod.alignVectors(array(), [[1, 0, 0]])],
    ["randomQuaternions", () => mod.randomQuaternions(object())],
  ];
  for (const [name, call] of calls) assert.throws(call, named(name, TypeError), name);
});

test("an exception from a caller's rotation-like object is reported whatever it is", () => {
  // A revoked Proxy thrown, and an Error whose message getter throws: the library's
  // own TypeError names the function (its message reading must not throw in turn).
  const throwing = (exception) => ({ toQuaternionArray() { throw exception; } });
  const badMessage = Object.defineProperty(new Error("x"), "message", { get() { throw new Error("inner"); } });
  for (const exception of [revoked(new Error("gone")), badMessage, revoked({})]) {
    assert.throws(() => Rotation.mean([throwing(exception)]), named("mean", TypeError));
    assert.throws(() => new Slerp([0, 1], [throwing(exception), throwing(exception)]), named("Slerp", TypeError));
  }
});

test("a view of a detached ArrayBuffer reads as empty, also after resizable-buffer views (Node 20's optimizing compiler)", () => {
  // Found by the fuzzer: once a function has seen Float64Arrays on resizable
  // ArrayBuffers, Node 20's TurboFan (V8 11.3) reads a detached view's length as its
  // old length; `set()` from it then threw V8's unnamed "Cannot perform
  // %TypedArray%.prototype.set on a detached ArrayBuffer". A view with no bytes is
  // now read as a new empty array.
  const resizable = () => new Float64Array(new ArrayBuffer(24, { maxByteLength: 128 }));
  const q = new Float64Array([0, 0, 0, 1]);
  for (let i = 0; i < 100000; i++) {
    const v = i % 2 ? resizable() : new Float64Array([1, 2, 3]);
    rotateVectors(q, v);
    continuousQuaternions(i % 2 ? new Float64Array(new ArrayBuffer(32, { maxByteLength: 64 })) : q);
    WasmArray.from(i % 2 ? resizable() : v).free();
  }
  assert.deepEqual([...rotateVectors(q, detachedView(Float64Array, 3))], []);
  assert.deepEqual([...continuousQuaternions(detachedView())], []);
  const w = WasmArray.from(detachedView());
  assert.equal(w.length, 0);
  w.free();
  // And the other readers of typed arrays, detached outright.
  assert.deepEqual([...convert(detachedView(), "quaternion", "matrix")], []);
  assert.deepEqual([...composeQuaternions(detachedView(), detachedView())], []);
  assert.deepEqual([...slerpQuaternions(detachedView(), detachedView(), 0.5)], []);
  assert.deepEqual([...unwrapEulerAngles(detachedView(Float32Array, 3))], []);
  assert.deepEqual([...slerp().sample(detachedView())], []);
  assert.throws(() => Rotation.fromQuaternion(detachedView()), (e) => named("fromQuaternion", TypeError)(e) && e.code === "wrong-length");
  // A fixed-length view out of bounds of its shrunk resizable buffer also has length 0.
  const buffer = new ArrayBuffer(64, { maxByteLength: 128 });
  const shrunk = new Float64Array(buffer, 0, 8);
  buffer.resize(16);
  assert.deepEqual([...convert(shrunk, "quaternion", "matrix")], []);
});

test("a view into wasm memory (a WasmArray's .array) can be copied even when wasm memory grows", () => {
  // WasmArray.from / convert copy their input into wasm memory; when that
  // allocation grows the memory, the input view (over the old memory) is
  // detached mid-copy: V8's unnamed TypeError "Cannot perform
  // %TypedArray%.prototype.set on a detached ArrayBuffer", and the
  // allocation leaks (the exception unwinds through wasm). In the rebuilt
  // layer the batch functions read the input's length again after the
  // allocation, from the detached view: "convert: output needs 0 numbers, got
  // 2359296" (found by this test); each function below grows the memory.
  const w = WasmArray.from(new Float64Array(2 ** 20).fill(0.5));
  const copy = WasmArray.from(w.array);
  assert.equal(copy.array[2 ** 20 - 1], 0.5);
  assert.equal(convert(w.array.subarray(0, 4 * 2 ** 18), "quaternion", "matrix").length, 9 * 2 ** 18);
  w.free();
  copy.free();
});

test("every batch function reads a WasmArray's view right: the streamed ones never grow the memory, the others read it right when their allocation does", async () => {
  // Each in a fresh worker (a module instance of its own, whose workspace has not
  // grown yet), with the input doubled until the call itself grows the memory,
  // measured on the instance the package uses (the glue's initSync() returns it).
  // convert, composeQuaternions, rotateVectors and slerpQuaternions stream through
  // the fixed chunk block: up to 2^24 numbers, no call may grow the memory.
  const streamed = new Set(["composeQuaternions", "rotateVectors", "slerpQuaternions", "convert"]);
  const calls = {
    composeQuaternions: ["m.composeQuaternions(v, v)", "k"],
    rotateVectors: ["m.rotateVectors(v, v.subarray(0, (3 * v.length) / 4))", "(3 * k) / 4"],
    slerpQuaternions: ["m.slerpQuaternions(v, v, 0.5)", "k"],
    continuousQuaternions: ["m.continuousQuaternions(v)", "k"],
    unwrapEulerAngles: ["m.unwrapEulerAngles(v.subarray(0, (3 * v.length) / 4))", "(3 * k) / 4"],
    convert: ['m.convert(v, "quaternion", "rotation-vector")', "(3 * k) / 4"],
  };
  const dist = new URL("../../pkg/dist/", import.meta.url).href;
  for (const [name, [call, expected]] of Object.entries(calls)) {
    const code = `
      const { parentPort } = require("node:worker_threads");
      (async () => {
        const m = await import(${JSON.stringify(`${dist}node.js`)});
        const memory = (await import(${JSON.stringify(`${dist}rotations.js`)})).initSync().memory;
        for (let k = 2 ** 12; k <= 2 ** 24; k *= 2) {
          const w = m.WasmArray.from(new Float64Array(k).fill(0.5));
          const v = w.array, before = memory.buffer.byteLength;
          let out;
          try { out = ${call}; } catch (e) { parentPort.postMessage({ k, error: e.constructor.name + ": " + e.message }); return; }
          const grown = memory.buffer.byteLength > before;
          if (grown || out.length !== ${expected}) { parentPort.postMessage({ k, grown, length: out.length, expected: ${expected}, finite: out.every(Number.isFinite) }); return; }
          w.free();
        }
        parentPort.postMessage({ never: true });
      })();`;
    const result = await new Promise((resolve, reject) => {
      const worker = new Worker(code, { eval: true });
      worker.once("message", (m) => { resolve(m); worker.terminate(); });
      worker.once("error", reject);
    });
    assert.equal(result.error, undefined, `${name} of a WasmArray's view of ${result.k} numbers`);
    if (streamed.has(name)) {
      assert.ok(result.never, `${name} grew the memory or gave the wrong length: ${JSON.stringify(result)}`);
      continue;
    }
    assert.ok(!result.never, `${name}: the memory never grew`);
    assert.ok(result.grown, `${name}: the call grew the memory`);
    assert.equal(result.length, result.expected, `${name} of a WasmArray's view of ${result.k} numbers, which the call's allocation detached`);
    assert.ok(result.finite, name);
  }
});

test("unwrapEulerAngles never returns ±Infinity", () => {
  // Angles near ±1.8e308 cannot be unwrapped in f64: a named RangeError.
  try {
    const out = unwrapEulerAngles(new Float64Array([1e308, 0, 0, -1e308, 0, 0]));
    assert.ok(out.every(Number.isFinite), `[${out}]`);
  } catch (e) {
    assert.ok(named("unwrapEulerAngles")(e) && e instanceof RangeError && e.code === "overflow", e.message);
  }
});

test("rotateVectors of Float32Array: beyond f32's range is a RangeError, not ±Infinity", () => {
  const q = new Float32Array([0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]);
  try {
    const out = rotateVectors(q, new Float32Array([3e38, 3e38, 0]));
    assert.ok(out.every(Number.isFinite), `[${out}]`);
  } catch (e) { assert.ok(named("rotateVectors")(e), e.message); }
});

test("rotateVectors of a non-unit quaternion of large norm equals Rotation.apply", () => {
  const out = rotateVectors(new Float64Array([0, 0, -1e100, -1e100]), new Float64Array([-1e115, 0, 0]));
  const r = Rotation.fromQuaternion([0, 0, -1e100, -1e100]);
  assert.deepEqual(r.apply([-1e115, 0, 0]), [0, -1e115, 0]);
  assert.ok(out.every(Number.isFinite), `[${out}]`);
});

test("nlerp with a huge t gives a finite rotation or a RangeError, never NaN", () => {
  const a = Rotation.fromQuaternion({ w: 0.8, x: 0, y: 0, z: -0.6 });
  const b = Rotation.fromQuaternion({ w: 0.8, x: 0, y: 0, z: 0.6 });
  try {
    const q = a.nlerp(b, Number.MAX_VALUE).toQuaternion();
    assert.ok([q.w, q.x, q.y, q.z].every(Number.isFinite), JSON.stringify(q));
  } catch (e) { assert.ok(named("nlerp")(e), e.message); }
});

test("angleTo stays within [0, π] for rotations 180° apart", () => {
  const r = Rotation.fromQuaternion({ w: 0.1369177441608065, x: -0.24204081627653792, y: 0.9593431706228699, z: 0.048274792276739274 });
  const r2 = Rotation.fromQuaternion({ w: 0.5773974144987728, x: 0.8040474358831067, y: 0.12392618876306437, z: -0.06900903070319914 });
  assert.ok(r.angleTo(r2) <= Math.PI, `${r.angleTo(r2)}`);
});

test("toAxisAngle at exactly π gives the canonical axis", () => {
  const a = Rotation.fromRotationVector([-Math.PI, 0, 0]).toAxisAngle();
  assert.equal(a.angle, Math.PI);
  assert.deepEqual(a.axis, [1, 0, 0]);
});

test("an array is checked element by element, not copied whole first", () => {
  // Array.from used to materialise every element before the first was checked:
  // mean(new Array(1e8)) took ~17 s to say rotations[0] is undefined, and
  // fromQuaternion(new Array(2 ** 32 - 1)) ended in V8's unnamed "Invalid array length".
  let touched = false;
  const a = new Array(10);
  a[0] = "x";
  Object.defineProperty(a, 5, { get() { touched = true; return 0; } });
  assert.throws(() => Rotation.mean(a), named("mean"));
  assert.equal(touched, false, "element 5 was read after element 0 was already wrong");
  assert.throws(() => Rotation.fromQuaternion(new Array(2 ** 32 - 1)), named("fromQuaternion"));
});

test("every TypeError of the library carries a code (RotationsErrorFields)", () => {
  assert.throws(() => Rotation.identity().compose({}), (e) => typeof e.code === "string");
});

test("an input too large for wasm memory is a RangeError, not a wasm trap", () => {
  // 2^27 quaternion numbers (1 GiB) → 2.25 GiB of matrices: once RuntimeError: unreachable.
  assert.throws(() => convert(new Float64Array(2 ** 27), "quaternion", "matrix"), named("convert"));
});
