// Bad input of every kind (js/src/errors.ts and the readers of read.ts): a
// TypeError or RangeError whose message starts with the function's name,
// names the argument and says what to do, with a stable code and, for one
// element of a batch, its index; the module keeps working afterwards.
// Ported from tests/js_errors.rs, plus issue 11's item 8 (messages that do
// not contradict themselves, counts in words that agree).
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  Rotation,
  RotationSpline,
  Slerp,
  WasmArray,
  alignVectors,
  composeQuaternions,
  convert,
  rotateVectors,
  slerpQuaternions,
} from "../../../pkg/dist/node.js";
import { close, rangeError, typeError, typeErrorStarting } from "./common.mjs";

const I = () => Rotation.identity();

test("wrong types are TypeErrors", () => {
  const q = "quaternion must be an object {w, x, y, z} or an array of 4 numbers, got";
  typeError(() => Rotation.fromQuaternion("1,0,0,0"), `fromQuaternion: ${q} a string`);
  typeError(() => Rotation.fromQuaternion(null), `fromQuaternion: ${q} null`);
  typeError(() => Rotation.fromQuaternion(undefined), `fromQuaternion: ${q} undefined`);
  typeError(() => Rotation.fromQuaternion(42), `fromQuaternion: ${q} the number 42`);
  typeError(() => Rotation.fromQuaternion({ w: 1, x: 0, y: 0 }), "fromQuaternion: quaternion.z must be a number, got undefined");
  typeError(
    () => Rotation.fromQuaternion({ w: "1", x: 0, y: 0, z: 0 }),
    "fromQuaternion: quaternion.w must be a number, got a string",
  );
  typeError(() => Rotation.fromQuaternion([1, 0, null, 0]), "fromQuaternion: quaternion[2] must be a number, got null");
  typeError(() => Rotation.fromAxisAngle([0, 0, 1], "90"), "fromAxisAngle: angle must be a number, got a string");
  // Issue 11: {x, y, z} is a vector now (the old test expected "axis must be an
  // array of 3 numbers, got an object"); what is neither gets the new wording.
  assert.ok(Rotation.fromAxisAngle({ x: 0, y: 0, z: 1 }, 1).equals(Rotation.fromAxisAngle([0, 0, 1], 1), 0));
  const vector = "must be an array of 3 numbers or an object {x, y, z}, got";
  typeError(() => Rotation.fromAxisAngle("0,0,1", 1), `fromAxisAngle: axis ${vector} a string`);
  typeError(() => Rotation.fromRotationVector(null), `fromRotationVector: vector ${vector} null`);
  typeError(() => Rotation.fromEuler("ZYX", 0), `fromEuler: angles ${vector} the number 0`);
  typeError(() => I().apply(undefined), `apply: vector ${vector} undefined`);
  typeError(() => Rotation.between([1, 0, 0], new BigInt64Array(3)), `between: to ${vector} a BigInt64Array`);
  typeError(() => Rotation.fromAxisAngle({ x: 0, y: 0 }, 1), "fromAxisAngle: axis.z must be a number, got undefined");
  typeError(() => I().apply({ x: 1, y: "0", z: 0 }), "apply: vector.y must be a number, got a string");
  typeError(() => Rotation.fromEuler(42, [0, 0, 0]), "fromEuler: sequence must be a string, got the number 42");
  typeError(() => Rotation.fromEuler("ZYX", [0, 0, 0n]), "fromEuler: angles[2] must be a number, got a bigint");
  typeError(() => I().apply([1, 0, "0"]), "apply: vector[2] must be a number, got a string");
  typeError(() => I().slerp(I(), null), "slerp: t must be a number, got null");
  typeError(() => I().equals(I(), "tiny"), "equals: tolerance must be a number, got a string");
  typeError(() => I().compose({ w: 1, x: 0, y: 0, z: 0 }), "compose: other must be a Rotation, got an object");
  typeError(() => I().angleTo(new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0])), "angleTo: other must be a Rotation, got a Slerp");
  typeError(() => Rotation.prototype.inverse.call({}), "inverse: called on an object, not on a Rotation");
});

test("wrong shapes and lengths are TypeErrors", () => {
  typeError(() => Rotation.fromQuaternion([1, 0, 0]), "fromQuaternion: quaternion needs 4 numbers, got 3");
  typeError(() => Rotation.fromRotationVector([1, 0, 0, 0]), "fromRotationVector: vector needs 3 numbers, got 4");
  // Issue 11, item 8 (counts in words that agree): a nested matrix counts rows
  // (the old test expected "matrix needs 3 numbers, got 2").
  typeError(() => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0]]), "fromMatrix: matrix needs 3 rows, got 2");
  typeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1], [0, 0, 1]]),
    "fromMatrix: matrix[1] must be a row of 3 numbers, got an array of 2",
  );
  typeError(
    () => Rotation.fromMatrix([[1, 0, 0], "row", [0, 0, 1]]),
    "fromMatrix: matrix[1] must be an array of 3 numbers, got a string",
  );
  typeError(() => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0]), "fromMatrix: matrix needs 9 numbers, got 8");
  typeError(
    () => convert(new Float64Array(10), "quaternion", "matrix"),
    'convert: input has 10 numbers, not a multiple of 4 (format "quaternion" uses 4 per element)',
  );
  typeError(
    () => composeQuaternions(new Float64Array(8), new Float64Array(12)),
    "composeQuaternions: a has 2 elements but b has 3; give the same number, or exactly one to use for all",
  );
  typeErrorStarting(
    () => rotateVectors(new Float64Array([0, 0, 0, 1]), new Float64Array(4)),
    "rotateVectors: vectors has 4 numbers",
  );
});

test("bad numbers are RangeErrors", () => {
  rangeError(() => Rotation.fromQuaternion([NaN, 0, 0, 1]), "fromQuaternion: quaternion.x is NaN; every number must be finite");
  rangeError(
    () => Rotation.fromQuaternion([0, 0, 0, 0]),
    "fromQuaternion: quaternion has zero length; give a non-zero quaternion (it is normalised)",
  );
  rangeError(
    () => Rotation.fromAxisAngle([0, 0, 0], 1),
    "fromAxisAngle: axis has zero length; give a non-zero axis (it is normalised)",
  );
  rangeError(() => Rotation.fromAxisAngle([0, 0, 1], Infinity), "fromAxisAngle: angle is Infinity; every number must be finite");
  rangeError(
    () => Rotation.fromAxisAngle([0, 0, 1], -Infinity, { degrees: true }),
    "fromAxisAngle: angle is -Infinity; every number must be finite",
  );
  rangeError(() => Rotation.fromEuler("zyz", [0, NaN, 0]), "fromEuler: angles[1] is NaN; every number must be finite");
  rangeError(
    () => Rotation.fromRotationVector([1.7e308, 1.7e308, 0]),
    "fromRotationVector: rotation vector length overflows a 64-bit float (above 1.8e308); give smaller numbers",
  );
  rangeError(() => I().apply([NaN, 0, 0]), "apply: vector[0] is NaN; every number must be finite");
  rangeError(() => I().slerp(I(), NaN), "slerp: t is NaN; every number must be finite");
  rangeError(() => I().equals(I(), -1), "equals: tolerance is -1; give a finite number >= 0");
  rangeError(
    () => convert(new Float32Array([0, 0, 0, 1, 0, 0, 0, 0]), "quaternion", "matrix"),
    "convert: element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
  );
  rangeError(
    () => slerpQuaternions(new Float64Array([0, 0, 0, 1]), new Float64Array([0, 0, 0, 1]), Infinity),
    "slerpQuaternions: t is Infinity; every number must be finite",
  );
});

test("matrices that are not rotations", () => {
  rangeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]),
    "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
  );
  rangeError(
    () => Rotation.fromMatrix([[1, 0.031, 0], [0, 1, 0], [0, 0, 1]]),
    "fromMatrix: not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
  );
  rangeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]], { orthonormalize: true }),
    "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
  );
  rangeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { tolerance: -1 }),
    "fromMatrix: tolerance is -1; give a finite number >= 0",
  );
});

test("unknown names and options are TypeErrors", () => {
  typeError(
    () => Rotation.fromEuler("ZYY", [0, 0, 0]),
    'fromEuler: unknown sequence "ZYY" (an axis repeats in a row); use three axes like "ZYX" (intrinsic) or "zyx" (extrinsic), no axis twice in a row',
  );
  typeErrorStarting(() => I().toEuler("XYZW"), 'toEuler: unknown sequence "XYZW" (it needs exactly three letters)');
  typeErrorStarting(() => convert(new Float64Array(4), "quat", "matrix"), 'convert: unknown format "quat"; use "quaternion"');
  typeErrorStarting(() => convert(new Float64Array(4), "quaternion", "euler-ZZY"), 'convert: unknown sequence "ZZY"');
  typeError(
    () => Rotation.fromEuler("ZYX", [0, 0, 0], { degree: true }),
    'fromEuler: unknown option "degree"; the options here are degrees',
  );
  typeError(
    () => Rotation.fromEuler("ZYX", [0, 0, 0], { degrees: "yes" }),
    "fromEuler: options.degrees must be true or false, got a string",
  );
  typeError(
    () => Rotation.fromEuler("ZYX", [0, 0, 0], "degrees"),
    "fromEuler: options must be an object such as { degrees: true }, got a string",
  );
  typeError(
    () => Rotation.fromQuaternion([0, 0, 0, 1], { order: "zyxw" }),
    'fromQuaternion: order "zyxw" is not known; use "xyzw" (the default) or "wxyz"',
  );
  typeError(
    () => Rotation.fromQuaternion({ w: 1, x: 0, y: 0, z: 0 }, { order: "wxyz" }),
    'fromQuaternion: option "order" does not apply here: an object {w, x, y, z} names its components; order is for arrays',
  );
  typeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { layout: "column-major" }),
    'fromMatrix: option "layout" does not apply here: a nested matrix is always three rows; layout is for 9 flat numbers',
  );
  typeError(
    () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1], { layout: "columns" }),
    'fromMatrix: layout "columns" is not known; use "row-major" (the default) or "column-major"',
  );
  typeError(
    () => I().toQuaternionArray("abcd"),
    'toQuaternionArray: order "abcd" is not known; use "xyzw" (the default) or "wxyz"',
  );
  // A name refused once is refused again (names are cached only when known).
  typeError(
    () => I().toQuaternionArray("abcd"),
    'toQuaternionArray: order "abcd" is not known; use "xyzw" (the default) or "wxyz"',
  );
  // null and undefined options mean no options.
  Rotation.fromEuler("ZYX", [0, 0, 0], null);
  Rotation.fromEuler("ZYX", [0, 0, 0], undefined);
});

test("options of the wrong type, unknown options and values", () => {
  typeError(
    () => convert(new Float64Array(4), "quaternion", "matrix", { degree: true }),
    'convert: unknown option "degree"; the options here are degrees, orthonormalize, tolerance, out',
  );
  typeError(() => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1], { layout: 1 }), "fromMatrix: options.layout must be a string, got the number 1");
  typeError(() => Rotation.fromQuaternion([0, 0, 0, 1], { order: null }), "fromQuaternion: options.order must be a string, got null");
  typeError(() => Rotation.fromQuaternion([0, 0, 0, 1], 5), "fromQuaternion: options must be an object such as { degrees: true }, got the number 5");
  typeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { tolerance: "1" }),
    "fromMatrix: options.tolerance must be a number, got a string",
  );
  typeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { orthonormalize: 1 }),
    "fromMatrix: options.orthonormalize must be true or false, got the number 1",
  );
  typeError(() => I().toEuler("ZYX", { degrees: 1 }), "toEuler: options.degrees must be true or false, got the number 1");
  typeError(
    () => I().toMatrixArray("cols"),
    'toMatrixArray: layout "cols" is not known; use "row-major" (the default) or "column-major"',
  );
  typeError(() => I().toMatrixArray(3), "toMatrixArray: layout must be a string, got the number 3");
  typeError(() => convert(new Float64Array(4), 3, "matrix"), "convert: from must be a string, got the number 3");
  typeError(() => Rotation.random("1"), "random: seed must be a number, got a string");
  // Symbol keys are not options.
  assert.ok(Rotation.fromEuler("ZYX", [0, 0, 0], { [Symbol("x")]: 1 }).equals(I(), 0));
});

test("there is no public constructor; methods check their receiver", () => {
  typeError(
    () => new Rotation(),
    "Rotation: there is no constructor; make one with Rotation.identity() or a Rotation.from… function",
  );
  typeError(() => Rotation.prototype.toQuaternion.call(null), "toQuaternion: called on null, not on a Rotation");
  typeError(() => WasmArray.prototype.free.call({}), "WasmArray.free: called on something that is not a WasmArray");
  typeError(
    () => Object.getOwnPropertyDescriptor(WasmArray.prototype, "length").get.call(3),
    "WasmArray.length: called on the number 3, not on a WasmArray",
  );
});

test("typed arrays of other types are TypeErrors", () => {
  typeError(
    () => convert(new Int32Array(4), "quaternion", "matrix"),
    "convert: input must be a Float64Array or a Float32Array, got an Int32Array",
  );
  typeError(
    () => convert([0, 0, 0, 1], "quaternion", "matrix"),
    "convert: input must be a Float64Array or a Float32Array, got an array of 4",
  );
  typeError(
    () => composeQuaternions(new Float64Array(4), new Float32Array(4)),
    "composeQuaternions: b must be the same typed array type as the first argument, got a different type from a",
  );
  typeError(
    () => composeQuaternions(new Float64Array(4), [0, 0, 0, 1]),
    "composeQuaternions: b must be a Float64Array or a Float32Array, got an array of 4",
  );
  typeError(
    () => rotateVectors(new Float32Array(4), new Float64Array(3)),
    "rotateVectors: vectors must be the same typed array type as the first argument, got a different type from quaternions",
  );
  typeError(
    () => convert(new DataView(new ArrayBuffer(32)), "quaternion", "matrix"),
    "convert: input must be a Float64Array or a Float32Array, got a DataView",
  );
  // Integer typed arrays are fine where any numbers are: ArrayLike<number>.
  assert.ok(Rotation.fromQuaternion(new Int8Array([0, 0, 0, 1])).equals(I(), 0));
  typeError(
    () => Rotation.fromQuaternion(new BigInt64Array(4)),
    "fromQuaternion: quaternion must be an object {w, x, y, z} or an array of 4 numbers, got a BigInt64Array",
  );
});

test("a detached buffer reads as empty", () => {
  const b = new ArrayBuffer(32);
  const a = new Float64Array(b);
  structuredClone(b, { transfer: [b] });
  assert.equal(convert(a, "quaternion", "matrix").length, 0);
});

test("the module keeps working after errors", () => {
  for (let i = 0; i < 1000; i++) {
    assert.throws(() => Rotation.fromQuaternion([NaN, 0, 0, 0]), RangeError);
    assert.throws(() => convert(new Float64Array(3), "quaternion", "matrix"), TypeError);
  }
  const r = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  close(r.apply([1, 0, 0]), [0, 1, 0], 1e-15);
});

test("errors carry a code and the element index", () => {
  let e = rangeError(
    () => Rotation.fromMatrix([[1, 0.031, 0], [0, 1, 0], [0, 0, 1]]),
    "fromMatrix: not orthogonal (max |RRᵀ - I| = 3.1e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
  );
  assert.equal(e.code, "not-orthogonal");
  assert.equal(e.index, undefined);
  assert.ok(!("index" in e));
  e = rangeError(
    () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]),
    "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1",
  );
  assert.equal(e.code, "not-a-rotation");
  e = rangeError(
    () => convert(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0]), "quaternion", "matrix"),
    "convert: element 1: quaternion has zero length; give a non-zero quaternion (it is normalised)",
  );
  assert.equal(e.code, "zero-length");
  assert.equal(e.index, 1);
  e = typeErrorStarting(() => Rotation.fromEuler("ZYY", [0, 0, 0]), "fromEuler: unknown sequence");
  assert.equal(e.code, "unknown-sequence");
  // The codes of the errors made in JS.
  const codes = [
    [() => Rotation.fromQuaternion("q"), "wrong-type"],
    [() => Rotation.fromQuaternion([1, 0, 0]), "wrong-length"],
    [() => Rotation.fromEuler("ZYX", [0, 0, 0], { degree: true }), "unknown-option"],
    [() => Rotation.fromQuaternion({ w: 1, x: 0, y: 0, z: 0 }, { order: "wxyz" }), "inapplicable-option"],
    [() => Rotation.fromQuaternion([0, 0, 0, 1], { order: "zyxw" }), "unknown-option-value"],
    [() => convert(new Float64Array(4), "quat", "matrix"), "unknown-format"],
    [() => composeQuaternions(new Float64Array(8), new Float64Array(12)), "length-mismatch"],
    [() => new Slerp([0], [0, 0, 0, 1]), "too-few-keys"],
    [() => new Slerp([0, 0], [0, 0, 0, 1, 0, 0, 0, 1]), "not-increasing"],
    [() => Rotation.mean([]), "empty"],
    [() => Rotation.random(1.5), "not-whole-number"],
    [() => I().slerpLong(I(), 0.5), "undefined"],
    [() => I().slerp(I(), NaN), "non-finite"],
    [() => Rotation.fromRotationVector([1.7e308, 1.7e308, 0]), "overflow"],
    [() => I().equals(I(), -1), "invalid-tolerance"],
    [() => new WasmArray(-1), "out-of-range"],
  ];
  for (const [f, code] of codes) {
    let error;
    try {
      f();
    } catch (x) {
      error = x;
    }
    assert.ok(error instanceof TypeError || error instanceof RangeError, String(f));
    assert.equal(error.code, code, `${f}: ${error.message}`);
  }
});

test("a value whose reading throws is refused as unreadable", () => {
  const hostile = new Proxy([0, 0, 0, 1], {
    get(target, key) {
      if (key === "2") throw new Error("boom");
      return Reflect.get(target, key);
    },
  });
  const e = typeError(
    () => Rotation.fromQuaternion(hostile),
    "fromQuaternion: quaternion[2] could not be read (it threw: boom); pass plain numbers",
  );
  assert.equal(e.code, "unreadable");
  const getter = {
    x: 1,
    y: 0,
    get z() {
      throw new Error("no z");
    },
  };
  typeError(() => I().apply(getter), "apply: vector.z could not be read (it threw: no z); pass plain numbers");
});

test("issue 11, item 8: no message offers what the same call refuses", () => {
  // Operations that broadcast one element say so; those that do not, do not.
  const r = [I(), I()];
  for (const [f, message] of [
    [
      () => new Slerp([0, 1, 2], [0, 0, 0, 1, 0, 0, 0, 1]),
      "Slerp: times has 3 elements but rotations has 2; give both the same number of elements",
    ],
    [
      () => new Slerp([0, 1], [0, 0, 0, 1]),
      "Slerp: times has 2 elements but rotations has 1; give both the same number of elements",
    ],
    [
      () => new RotationSpline([0, 1, 2], r),
      "RotationSpline: times has 3 elements but rotations has 2; give both the same number of elements",
    ],
    [() => Rotation.mean(r, [1]), "mean: weights has 1 element but rotations has 2; give both the same number of elements"],
    [() => Rotation.mean(r, [1, 1, 1]), "mean: weights has 3 elements but rotations has 2; give both the same number of elements"],
    [
      () => alignVectors([[1, 0, 0]], [[0, 1, 0], [0, 0, 1]]),
      "alignVectors: a has 1 element but b has 2; give both the same number of elements",
    ],
  ]) {
    const e = typeError(f, message);
    assert.equal(e.code, "length-mismatch");
    assert.ok(!e.message.includes("exactly one"), e.message);
  }
  // The one-element side that the message offers is in fact accepted.
  const q = new Float64Array([0, 0, 0, 1, 0, 0, 1, 0]);
  const one = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  assert.equal(composeQuaternions(q, one).length, 8);
  assert.equal(composeQuaternions(one, q).length, 8);
  assert.equal(rotateVectors(one, new Float64Array(6)).length, 6);
  assert.equal(slerpQuaternions(q, one, 0.5).length, 8);
  typeError(
    () => rotateVectors(new Float64Array(8), new Float64Array(9)),
    "rotateVectors: quaternions has 2 elements but vectors has 3; give the same number, or exactly one to use for all",
  );
});

test("issue 11, item 8: counts agree with their nouns", () => {
  typeError(
    () => convert(new Float64Array(1), "quaternion", "matrix"),
    'convert: input has 1 number, not a multiple of 4 (format "quaternion" uses 4 per element)',
  );
  typeError(
    () => Rotation.mean([1]),
    "mean: rotations has 1 number, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
  );
  typeError(() => Rotation.fromQuaternion([1]), "fromQuaternion: quaternion needs 4 numbers, got 1");
  typeError(() => Rotation.fromMatrix([[1, 0, 0]]), "fromMatrix: matrix needs 3 rows, got 1");
  typeError(() => new Slerp([0], [0, 0, 0, 1]), "Slerp: 1 key is given; interpolation needs at least 2 keys");
  typeError(() => new Slerp([], []), "Slerp: 0 keys are given; interpolation needs at least 2 keys");
  typeError(
    () => composeQuaternions(new Float64Array(0), new Float64Array(8)),
    "composeQuaternions: a has 0 elements but b has 2; give the same number, or exactly one to use for all",
  );
});
