// Hostile and sloppy input to the JS API: the cases the fuzzer
// (tests/node/fuzz.test.mjs) found, one regression test each, asserting the
// documented behaviour (DESIGN.md, "Errors": never a wasm trap, a plain
// Error or a silent NaN). Part of `make test` (make test-js-fuzz).
import { test } from "node:test";
import assert from "node:assert/strict";
import * as mod from "../../pkg/node/index.js";

const { Rotation, Slerp, convert, rotateVectors, unwrapEulerAngles, WasmArray } = mod;
const named = (name) => (e) => (e instanceof TypeError || e instanceof RangeError) && e.message.startsWith(`${name}: `);

test("new Rotation() is refused (there is no public constructor)", () => {
  let r;
  try { r = new Rotation(); } catch (e) { assert.ok(e instanceof TypeError, e.message); return; }
  // If it is allowed, the object must be usable or refused with a named TypeError.
  assert.throws(() => r.toQuaternion(), named("toQuaternion"));
});

test("a method called on a non-instance throws a named TypeError", () => {
  assert.throws(() => Rotation.prototype.toQuaternion.call({}), named("toQuaternion"));
  assert.throws(() => Rotation.prototype.toQuaternion.call(undefined), named("toQuaternion"));
});

test("a method called on another class's instance does not read its memory (type confusion)", () => {
  const slerp = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  assert.throws(() => Rotation.prototype.toQuaternion.call(slerp), named("toQuaternion"));
  const r = Rotation.identity();
  // Today this frees a Rotation's allocation as a WasmArray: a wasm trap or heap corruption.
  assert.throws(() => WasmArray.prototype.free.call(r), TypeError);
});

test("an argument whose getter throws does not leave the receiver borrowed", () => {
  const r = Rotation.random(1);
  const sentinel = new Error("the caller's own getter");
  const hostile = Object.defineProperty([0, 0, 0], 0, { get() { throw sentinel; } });
  assert.throws(() => r.apply(hostile), (e) => e === sentinel || named("apply")(e));
  // Today: Error "attempted to take ownership of Rust value while it was borrowed"; the memory leaks.
  r.free();
});

test("a freed WasmArray's getters throw a named TypeError", () => {
  const w = new WasmArray(4);
  w.free();
  for (const getter of ["array", "length", "type"]) assert.throws(() => w[getter], named(`WasmArray.${getter}`), getter);
});

test("a view into wasm memory (a WasmArray's .array) can be copied even when wasm memory grows", () => {
  // WasmArray.from / convert copy their input into wasm memory; when that
  // allocation grows the memory, the input view (over the old memory) is
  // detached mid-copy: V8's unnamed TypeError "Cannot perform
  // %TypedArray%.prototype.set on a detached ArrayBuffer", and the
  // allocation leaks (the exception unwinds through wasm).
  const w = WasmArray.from(new Float64Array(2 ** 20).fill(0.5));
  const copy = WasmArray.from(w.array);
  assert.equal(copy.array[2 ** 20 - 1], 0.5);
  assert.equal(convert(w.array.subarray(0, 4 * 2 ** 18), "quaternion", "matrix").length, 9 * 2 ** 18);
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
  // Today Array.from materialises every element before the first is checked:
  // mean(new Array(1e8)) takes ~17 s to say rotations[0] is undefined, and
  // fromQuaternion(new Array(2 ** 32 - 1)) ends in V8's unnamed "Invalid array length".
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
  // 2^27 quaternion numbers (1 GiB) → 2.25 GiB of matrices: today RuntimeError: unreachable.
  assert.throws(() => convert(new Float64Array(2 ** 27), "quaternion", "matrix"), named("convert"));
});
