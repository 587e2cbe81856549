// The batch functions over typed arrays (js/src/batch.ts): every format pair
// of convert with both element types, the quaternion operations, and the
// sequence helpers. Ported from tests/js_batch.rs and the batch parts of
// tests/js_interpolate.rs.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  Rotation,
  WasmArray,
  composeQuaternions,
  composeQuaternionsInto,
  continuousQuaternions,
  convert,
  convertInto,
  randomQuaternions,
  rotateVectors,
  rotateVectorsInto,
  slerpQuaternions,
  slerpQuaternionsInto,
  unwrapEulerAngles,
} from "../../../pkg/dist/node.js";
import { close, rangeError, SEQUENCES, typeError } from "./common.mjs";

const FORMATS = [
  "quaternion",
  "quaternion-wxyz",
  "matrix",
  "matrix-column-major",
  "rotation-vector",
  "axis-angle",
  ...SEQUENCES.map((s) => `euler-${s}`),
];

const samples = () =>
  [0, 1, 2, 3, 4].map((i) => Rotation.fromRotationVector([0.4 * i - 0.9, 0.3, -0.2 * i]));

/** One rotation in a format, written by the per-rotation API (not by convert). */
function encodeOne(format, r, degrees) {
  const o = { degrees };
  switch (format) {
    case "quaternion":
      return r.toQuaternionArray();
    case "quaternion-wxyz":
      return r.toQuaternionArray("wxyz");
    case "matrix":
      return Array.from(r.toMatrixArray());
    case "matrix-column-major":
      return Array.from(r.toMatrixArray("column-major"));
    case "rotation-vector":
      return r.toRotationVector(o);
    case "axis-angle": {
      const { axis, angle } = r.toAxisAngle(o);
      return [...axis, angle];
    }
    default:
      return r.toEuler(format.slice("euler-".length), o).angles;
  }
}

/** One rotation read from its numbers in a format, by the per-rotation API. */
function decodeOne(format, v, degrees) {
  const o = { degrees };
  const m = { tolerance: 1e-5 };
  switch (format) {
    case "quaternion":
      return Rotation.fromQuaternion(v);
    case "quaternion-wxyz":
      return Rotation.fromQuaternion(v, { order: "wxyz" });
    case "matrix":
      return Rotation.fromMatrix(v, m);
    case "matrix-column-major":
      return Rotation.fromMatrix(v, { ...m, layout: "column-major" });
    case "rotation-vector":
      return Rotation.fromRotationVector(v, o);
    case "axis-angle":
      return Rotation.fromAxisAngle(v.slice(0, 3), v[3], o);
    default:
      return Rotation.fromEuler(format.slice("euler-".length), v, o);
  }
}

const strideOf = (format) => encodeOne(format, Rotation.identity(), false).length;

function decode(format, values, degrees) {
  const stride = strideOf(format);
  assert.equal(values.length % stride, 0);
  const out = [];
  for (let i = 0; i < values.length; i += stride) out.push(decodeOne(format, Array.from(values.subarray(i, i + stride)), degrees));
  return out;
}

test("every format pair with both element types, radians and degrees", () => {
  const rotations = samples();
  assert.equal(FORMATS.length, 30);
  for (const degrees of [false, true]) {
    const options = degrees ? { degrees: true } : undefined;
    for (const from of FORMATS) {
      const input = rotations.flatMap((r) => encodeOne(from, r, degrees));
      for (const to of FORMATS) {
        const wide = convert(new Float64Array(input), from, to, options);
        assert.ok(wide instanceof Float64Array, `${from} -> ${to}`);
        assert.equal(wide.length, strideOf(to) * rotations.length, `${from} -> ${to}`);
        decode(to, wide, degrees).forEach((got, i) => {
          assert.ok(got.angleTo(rotations[i]) < 1e-14, `${from} -> ${to}: ${got.angleTo(rotations[i])}`);
        });
        const narrow = convert(new Float32Array(input), from, to, options);
        assert.ok(narrow instanceof Float32Array, `${from} -> ${to} f32`);
        decode(to, Float64Array.from(narrow), degrees).forEach((got, i) => {
          assert.ok(got.angleTo(rotations[i]) < 2e-6, `${from} -> ${to} f32: ${got.angleTo(rotations[i])}`);
        });
      }
    }
  }
});

test("convert: matrix options", () => {
  const drifted = new Float64Array([1, 0.01, 0, 0, 1, 0, 0, 0, 1]);
  rangeError(
    () => convert(drifted, "matrix", "quaternion"),
    "convert: element 0: not orthogonal (max |RRᵀ - I| = 1.0e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
  );
  assert.equal(convert(drifted, "matrix", "quaternion", { orthonormalize: true }).length, 4);
  assert.equal(convert(drifted, "matrix", "quaternion", { tolerance: 0.1 }).length, 4);
});

test("quaternion operations match the per-rotation API exactly, for both types", () => {
  const rotations = samples();
  const q = rotations.flatMap((r) => r.toQuaternionArray());
  const vectors = Array.from({ length: 15 }, (_, i) => Math.cos(i * 0.7));
  const a = new Float64Array(q);
  const first = new Float64Array(q.slice(0, 4));
  const composed = composeQuaternions(a, first);
  const rotated = rotateVectors(a, new Float64Array(vectors));
  const slerped = slerpQuaternions(first, a, 0.25);
  rotations.forEach((r, i) => {
    close(composed.subarray(4 * i, 4 * i + 4), r.compose(rotations[0]).toQuaternionArray(), 0);
    close(rotated.subarray(3 * i, 3 * i + 3), r.apply(vectors.slice(3 * i, 3 * i + 3)), 0);
    close(slerped.subarray(4 * i, 4 * i + 4), rotations[0].slerp(r, 0.25).toQuaternionArray(), 0);
  });
  const a32 = new Float32Array(q);
  for (const result of [
    composeQuaternions(a32, a32),
    rotateVectors(a32, new Float32Array([1, 0, 0])),
    slerpQuaternions(a32, a32, 0.5),
  ]) {
    assert.ok(result instanceof Float32Array);
  }
  assert.equal(rotateVectors(a, new Float64Array([1, 0, 0])).length, 15);
});

test("the inputs are not changed, and the output is a new array", () => {
  const input = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  const copy = input.slice();
  const out = convert(input, "quaternion", "quaternion");
  assert.notEqual(out, input);
  close(input, copy, 0);
  close(out, copy, 1e-16);
});

test("sequence helpers keep the element type", () => {
  const q = continuousQuaternions(new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99]));
  assert.ok(q instanceof Float64Array);
  close(q, [0, 0, 0, 1, 0, 0, 0.1, 0.99], 0);
  const q32 = continuousQuaternions(new Float32Array([0, 0, 0, 1, 0, 0, 0, -1]));
  assert.ok(q32 instanceof Float32Array);
  const u = unwrapEulerAngles(new Float64Array([179, 0, 0, -179, 0, 0]), { degrees: true });
  assert.ok(u instanceof Float64Array);
  close(u, [179, 0, 0, 181, 0, 0], 0);
  typeError(
    () => unwrapEulerAngles([1, 2, 3]),
    "unwrapEulerAngles: angles must be a Float64Array or a Float32Array, got an array of 3",
  );
  rangeError(
    () => continuousQuaternions(new Float64Array([NaN, 0, 0, 1])),
    "continuousQuaternions: quaternions[0] is NaN; every number must be finite",
  );
});

// ---- { out } and streaming: arrays longer than several chunks of the chunk
// block (a few hundred to a few thousand elements each), of lengths that are no
// multiple of a chunk. The reference is the WasmArray path, which runs the
// kernel on the whole array at once.

const LONG = 10007;

/** Asserts that two typed arrays hold the same bits (−0 and 0 apart). */
function same(actual, expected, what) {
  assert.equal(actual.constructor, expected.constructor, what);
  assert.equal(actual.length, expected.length, what);
  for (let i = 0; i < actual.length; i++) {
    if (!Object.is(actual[i], expected[i])) assert.fail(`${what}: [${i}] ${actual[i]} vs ${expected[i]}`);
  }
}

/** `values` into a WasmArray of its element type. */
const wasm = (values) => WasmArray.from(values);
const typeOf = (values) => (values instanceof Float32Array ? "float32" : "float64");

/** n rotations in `format`, of element type F (deterministic). */
function rotationsIn(format, n, F, seed = 3) {
  return F.from(convert(randomQuaternions(n, seed), "quaternion", format));
}

test("convert with { out}: every format pair, both types, several chunks: out returned, the whole-array kernel's bits", () => {
  for (const F of [Float64Array, Float32Array]) {
    for (const from of FORMATS) {
      const input = rotationsIn(from, LONG, F);
      const source = wasm(input);
      for (const to of FORMATS) {
        const what = `${from} -> ${to} ${F.name}`;
        const whole = new WasmArray(strideOf(to) * LONG, typeOf(input));
        convertInto(source, from, whole, to);
        const out = new F(strideOf(to) * LONG).fill(7);
        assert.equal(convert(input, from, to, { out }), out, what);
        same(out, whole.array, what);
        same(convert(input, from, to), whole.array, `${what} (no out)`);
        whole.free();
      }
      source.free();
    }
  }
});

test("convert with { out }: degrees and matrix options, short and empty arrays", () => {
  for (const F of [Float64Array, Float32Array]) {
    for (const n of [0, 1, 2, 3, 7]) {
      const e = F.from({ length: 3 * n }, (_, i) => 40 * Math.sin(i + 1));
      const out = new F(4 * n);
      assert.equal(convert(e, "euler-ZYX", "quaternion", { degrees: true, out }), out);
      same(out, convert(e, "euler-ZYX", "quaternion", { degrees: true }), `${n} ${F.name}`);
      const drifted = F.from({ length: 9 * n }, (_, i) => [1, 0.01, 0, 0, 1, 0, 0, 0, 1][i % 9]);
      const q = new F(4 * n);
      assert.equal(convert(drifted, "matrix", "quaternion", { orthonormalize: true, out: q }), q);
      same(q, convert(drifted, "matrix", "quaternion", { orthonormalize: true }), `orthonormalize ${n} ${F.name}`);
    }
  }
});

test("quaternion operations with { out }: both types, broadcast either side, several chunks", () => {
  for (const F of [Float64Array, Float32Array]) {
    const type = F === Float32Array ? "float32" : "float64";
    const a = F.from(randomQuaternions(LONG, 1)), b = F.from(randomQuaternions(LONG, 2));
    const one = F.from(randomQuaternions(1, 5));
    const v = F.from({ length: 3 * LONG }, (_, i) => Math.sin(i));
    const v1 = F.from([0.3, -1, 2]);
    for (const [x, y] of [[a, b], [one, b], [a, one], [one, one]]) {
      const n = Math.max(x.length, y.length) / 4;
      const what = `${F.name} ${x.length / 4}, ${y.length / 4}`;
      for (const [call, into] of [
        [(o) => composeQuaternions(x, y, o), (w) => composeQuaternionsInto(wasm(x), wasm(y), w)],
        [(o) => slerpQuaternions(x, y, 0.3, o), (w) => slerpQuaternionsInto(wasm(x), wasm(y), 0.3, w)],
      ]) {
        const whole = new WasmArray(4 * n, type);
        into(whole);
        const out = new F(4 * n).fill(7);
        assert.equal(call({ out }), out, what);
        same(out, whole.array, what);
        same(call(), whole.array, `${what} (no out)`);
      }
    }
    for (const [q, w] of [[a, v], [one, v], [a, v1], [one, v1]]) {
      const n = Math.max(q.length / 4, w.length / 3);
      const whole = new WasmArray(3 * n, type);
      rotateVectorsInto(wasm(q), wasm(w), whole);
      const out = new F(3 * n).fill(7);
      assert.equal(rotateVectors(q, w, { out }), out);
      same(out, whole.array, `rotate ${F.name} ${q.length / 4}, ${w.length / 3}`);
      same(rotateVectors(q, w), whole.array, `rotate ${F.name} (no out)`);
    }
  }
});

test("sequence helpers with { out }: the result without out, in place too", () => {
  for (const F of [Float64Array, Float32Array]) {
    const q = F.from(randomQuaternions(LONG, 4)).map((x, i) => ((i >> 2) % 3 === 0 ? -x : x));
    const expected = continuousQuaternions(q);
    const out = new F(q.length);
    assert.equal(continuousQuaternions(q, { out }), out);
    same(out, expected, `continuous ${F.name}`);
    const copy = q.slice();
    assert.equal(continuousQuaternions(copy, { out: copy }), copy);
    same(copy, expected, `continuous in place ${F.name}`);

    const angles = F.from({ length: 3 * LONG }, (_, i) => ((i * 37) % 360) - 180);
    const unwrapped = unwrapEulerAngles(angles, { degrees: true });
    const u = new F(angles.length);
    assert.equal(unwrapEulerAngles(angles, { degrees: true, out: u }), u);
    same(u, unwrapped, `unwrap ${F.name}`);
    assert.equal(unwrapEulerAngles(angles, { out: angles, degrees: true }), angles);
    same(angles, unwrapped, `unwrap in place ${F.name}`);
  }
});

test("out may be an input: the same array, or overlapping bytes of it", () => {
  for (const F of [Float64Array, Float32Array]) {
    const q = F.from(randomQuaternions(LONG, 6)), q2 = F.from(randomQuaternions(LONG, 7));
    // The same array, for formats of one stride.
    for (const [from, to] of [["quaternion", "quaternion"], ["quaternion", "quaternion-wxyz"], ["quaternion", "axis-angle"]]) {
      const expected = convert(q, from, to);
      const inPlace = q.slice();
      assert.equal(convert(inPlace, from, to, { out: inPlace }), inPlace);
      same(inPlace, expected, `${from} -> ${to} in place ${F.name}`);
    }
    const product = composeQuaternions(q, q2);
    const a = q.slice();
    assert.equal(composeQuaternions(a, q2, { out: a }), a);
    same(a, product, `a · b into a ${F.name}`);
    const b = q2.slice();
    assert.equal(composeQuaternions(q, b, { out: b }), b);
    same(b, product, `a · b into b ${F.name}`);
    const slerped = slerpQuaternions(q, q2, 0.7);
    const s = q2.slice();
    same(slerpQuaternions(q, s, 0.7, { out: s }), slerped, `slerp into b ${F.name}`);
    const v = F.from({ length: 3 * LONG }, (_, i) => Math.cos(i));
    const rotated = rotateVectors(q, v);
    const w = v.slice();
    same(rotateVectors(q, w, { out: w }), rotated, `rotate in place ${F.name}`);
    // Overlapping bytes: out starts inside the input, or the input inside out, and
    // strides differ: the result is as if the input had been read first.
    const matrices = convert(q, "quaternion", "matrix");
    for (const shift of [0, 4, 36, -36]) {
      const buffer = new F(13 * LONG + 72);
      const inAt = 36 + Math.max(0, shift), outAt = 36 + Math.max(0, -shift);
      const input = buffer.subarray(inAt, inAt + 4 * LONG);
      input.set(q);
      const out = buffer.subarray(outAt, outAt + 9 * LONG);
      assert.equal(convert(input, "quaternion", "matrix", { out }), out);
      same(out, matrices, `quaternion -> matrix, out shifted by ${shift} ${F.name}`);
    }
    const buffer = new F(4 * LONG + 8);
    buffer.set(q, 8);
    const shifted = buffer.subarray(4, 4 + 4 * LONG);
    same(composeQuaternions(buffer.subarray(8), q2, { out: shifted }), product, `a · b into a shifted view of a ${F.name}`);
  }
});

test("wrong out: type, element type, length (TypeError naming out, nothing written)", () => {
  const q = new Float64Array([0, 0, 0, 1, 0, 0, 1, 0]);
  const q32 = Float32Array.from(q);
  for (const [bad, got] of [
    [[0, 0, 0, 0, 0, 0, 0, 0, 0], "an array of 9"],
    [new Int32Array(18), "an Int32Array"],
    [null, "null"],
    [18, "the number 18"],
    [new WasmArray(18), "an object"],
  ]) {
    const error = typeError(
      () => convert(q, "quaternion", "matrix", { out: bad }),
      `convert: options.out must be a Float64Array or a Float32Array, got ${got}`,
    );
    assert.equal(error.code, "wrong-type");
    assert.equal(error.index, undefined);
    typeError(
      () => composeQuaternions(q, q, { out: bad }),
      `composeQuaternions: options.out must be a Float64Array or a Float32Array, got ${got}`,
    );
  }
  const wrongType = typeError(
    () => convert(q, "quaternion", "matrix", { out: new Float32Array(18) }),
    "convert: options.out must be a Float64Array, like the input, got a Float32Array",
  );
  assert.equal(wrongType.code, "wrong-type");
  typeError(
    () => rotateVectors(q32, new Float32Array(3), { out: new Float64Array(6) }),
    "rotateVectors: options.out must be a Float32Array, like the input, got a Float64Array",
  );
  const out = new Float64Array(17).fill(7);
  const wrongLength = typeError(() => convert(q, "quaternion", "matrix", { out }), "convert: options.out needs 18 numbers, got 17");
  assert.equal(wrongLength.code, "wrong-length");
  assert.ok(out.every((x) => x === 7), "nothing written");
  typeError(() => convert(q, "quaternion", "matrix", { out: new Float64Array(19) }), "convert: options.out needs 18 numbers, got 19");
  typeError(() => composeQuaternions(q, q.subarray(0, 4), { out: new Float64Array(4) }), "composeQuaternions: options.out needs 8 numbers, got 4");
  typeError(() => slerpQuaternions(q, q, 0.5, { out: new Float64Array(9) }), "slerpQuaternions: options.out needs 8 numbers, got 9");
  typeError(() => rotateVectors(q, new Float64Array(3), { out: new Float64Array(3) }), "rotateVectors: options.out needs 6 numbers, got 3");
  typeError(() => continuousQuaternions(q, { out: new Float64Array(4) }), "continuousQuaternions: options.out needs 8 numbers, got 4");
  typeError(() => unwrapEulerAngles(new Float64Array(6), { out: new Float64Array(3) }), "unwrapEulerAngles: options.out needs 6 numbers, got 3");
  typeError(
    () => unwrapEulerAngles(new Float32Array(6), { out: new Float64Array(6) }),
    "unwrapEulerAngles: options.out must be a Float32Array, like the input, got a Float64Array",
  );
  // The shape of the inputs is checked before out.
  typeError(
    () => convert(new Float64Array(5), "quaternion", "matrix", { out: new Float64Array(1) }),
    'convert: input has 5 numbers, not a multiple of 4 (format "quaternion" uses 4 per element)',
  );
  typeError(
    () => composeQuaternions(q, new Float64Array(12), { out: new Float64Array(1) }),
    "composeQuaternions: a has 2 elements but b has 3; give the same number, or exactly one to use for all",
  );
  rangeError(() => slerpQuaternions(q, new Float64Array(12), NaN), "slerpQuaternions: t is NaN; every number must be finite");
  typeError(
    () => composeQuaternions(q, q, { out: new Float64Array(8), into: 1 }),
    'composeQuaternions: unknown option "into"; the options here are out',
  );
  // No out: as before.
  assert.equal(convert(q, "quaternion", "matrix", {}).length, 18);
  assert.equal(convert(q, "quaternion", "matrix", { out: undefined }).length, 18);
});

test("a bad element in a later chunk: its index in the whole array; out holds the elements before it", () => {
  for (const F of [Float64Array, Float32Array]) {
    const q = F.from(randomQuaternions(LONG, 8));
    q.fill(0, 4 * 5000, 4 * 5001);
    const good = F.from(randomQuaternions(LONG, 8));
    const expected = convert(good, "quaternion", "matrix");
    const out = new F(9 * LONG).fill(7);
    const error = rangeError(
      () => convert(q, "quaternion", "matrix", { out }),
      "convert: element 5000: quaternion has zero length; give a non-zero quaternion (it is normalised)",
    );
    assert.equal(error.code, "zero-length");
    assert.equal(error.index, 5000);
    same(out.subarray(0, 9 * 5000), expected.subarray(0, 9 * 5000), `written before ${F.name}`);
    assert.ok(out.subarray(9 * 5000).every((x) => x === 7), `unchanged from the bad element on ${F.name}`);
    for (const to of ["euler-ZYX", "rotation-vector", "quaternion-wxyz"]) {
      assert.equal(rangeError(() => convert(q, "quaternion", to), `convert: element 5000: quaternion has zero length; give a non-zero quaternion (it is normalised)`).index, 5000);
    }
    const q2 = F.from(randomQuaternions(LONG, 9));
    for (const [name, call] of [
      ["composeQuaternions", (o) => composeQuaternions(q2, q, o)],
      ["slerpQuaternions", (o) => slerpQuaternions(q, q2, 0.5, o)],
      ["rotateVectors", (o) => rotateVectors(q, new F(3 * LONG).fill(1), o)],
    ]) {
      const e = assert.throws(() => call(), (e) => e instanceof RangeError && e.index === 5000 && e.code === "zero-length" && e.message.startsWith(`${name}: element 5000: `));
      assert.equal(e, undefined);
    }
    const m = convert(good, "quaternion", "matrix");
    m[9 * 7777] = NaN;
    const nan = rangeError(() => convert(m, "matrix", "euler-XYZ"), "convert: element 7777: matrix[0][0] is NaN; every number must be finite");
    assert.equal(nan.index, 7777);
  }
});

test("views of wasm memory (a WasmArray's array) as input and out; wasm memory does not grow", () => {
  for (const type of ["float64", "float32"]) {
    const F = type === "float32" ? Float32Array : Float64Array;
    const q = F.from(randomQuaternions(LONG, 10)), q2 = F.from(randomQuaternions(LONG, 11));
    const input = WasmArray.from(q), other = WasmArray.from(q2);
    const matrices = new WasmArray(9 * LONG, type), four = new WasmArray(4 * LONG, type), three = new WasmArray(3 * LONG, type);
    const vectors = WasmArray.from(F.from({ length: 3 * LONG }, (_, i) => Math.sin(i)));
    // Views taken now must stay usable through every call below (a grown memory would empty them).
    const [vq, vq2, vm, v4, v3, vv] = [input.array, other.array, matrices.array, four.array, three.array, vectors.array];
    const bytes = vm.buffer.byteLength;
    for (let round = 0; round < 3; round++) {
      assert.equal(convert(vq, "quaternion", "matrix", { out: vm }), vm);
      same(vm, convert(q, "quaternion", "matrix"), `wasm in, wasm out ${type}`);
      same(convert(vm, "matrix", "euler-ZYX"), convert(convert(q, "quaternion", "matrix"), "matrix", "euler-ZYX"), `wasm in ${type}`);
      assert.equal(convert(q, "quaternion", "quaternion-wxyz", { out: v4 }), v4);
      same(v4, convert(q, "quaternion", "quaternion-wxyz"), `wasm out ${type}`);
      same(composeQuaternions(vq, vq2, { out: v4 }), composeQuaternions(q, q2), `compose, wasm ${type}`);
      same(slerpQuaternions(vq, vq2, 0.4, { out: v4 }), slerpQuaternions(q, q2, 0.4), `slerp, wasm ${type}`);
      same(rotateVectors(vq, vv, { out: v3 }), rotateVectors(q, F.from({ length: 3 * LONG }, (_, i) => Math.sin(i))), `rotate, wasm ${type}`);
      // In place in wasm memory.
      v4.set(q);
      same(convert(v4, "quaternion", "quaternion-wxyz", { out: v4 }), convert(q, "quaternion", "quaternion-wxyz"), `in place, wasm ${type}`);
      v4.set(q);
      same(continuousQuaternions(v4, { out: v4 }), continuousQuaternions(q), `continuous in place, wasm ${type}`);
      same(continuousQuaternions(vq), continuousQuaternions(q), `continuous, wasm in ${type}`);
      v3.set(vv);
      same(unwrapEulerAngles(vv, { out: v3 }), unwrapEulerAngles(F.from({ length: 3 * LONG }, (_, i) => Math.sin(i))), `unwrap, wasm ${type}`);
      // Refused calls leave the memory as it was too.
      assert.throws(() => convert(vq, "quaternion", "matrix", { out: v4 }), { code: "wrong-length" });
      vq.set([0, 0, 0, 0], 4 * 9000);
      assert.throws(() => convert(vq, "quaternion", "matrix", { out: vm }), { code: "zero-length", index: 9000 });
      vq.set(q);
      for (const view of [vq, vq2, vm, v4, v3, vv]) assert.ok(view.byteLength > 0, `a view was emptied (${type}, round ${round})`);
      assert.equal(vm.buffer.byteLength, bytes, "wasm memory did not grow");
    }
    for (const a of [input, other, matrices, four, three, vectors]) a.free();
  }
});

test("issue 13: batch rotation vectors in degrees are reduced exactly", () => {
  const out = convert(new Float64Array([0, 0, 1e20, 720000.5, 0, 0]), "rotation-vector", "rotation-vector", { degrees: true });
  assert.ok(Math.abs(out[2] + 80) < 1e-13, `${out}`);
  assert.equal(out[3], 0.5);
  const q = convert(new Float64Array([0, 0, 1e20]), "rotation-vector", "quaternion", { degrees: true });
  assert.deepEqual([...q], Rotation.fromRotationVector([0, 0, 1e20], { degrees: true }).toQuaternionArray());
  // compose with the inverse: exactly the identity in the batch kernels too
  const a = Rotation.fromRotationVector([0.1, 0.2, 0.3]);
  const many = new Float64Array(Array.from({ length: 9 }, () => a.toQuaternionArray()).flat());
  const inverses = new Float64Array(Array.from({ length: 9 }, () => a.inverse().toQuaternionArray()).flat());
  const product = composeQuaternions(many, inverses);
  for (let i = 0; i < 9; i++) assert.deepEqual([...product.subarray(4 * i, 4 * i + 4)], [0, 0, 0, 1]);
});
