// Unit tests of the paste box's reader (www/js/paste.js): plain node:test, no browser.
import { test } from "node:test";
import assert from "node:assert/strict";
import { pastedNumbers, formatsForCount, readPaste, namedQuaternion, rowMajor3, matrix4Reading, PasteError, MAX_PASTE_LENGTH } from "../js/paste.js";

const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const refused = (text, pattern) => assert.throws(() => readPaste(text), (err) => {
  assert.ok(err instanceof PasteError, `${JSON.stringify(text)}: ${err}`);
  assert.match(err.message, pattern);
  return true;
});

test("plain lists: spaces, commas, tabs, newlines, semicolons", () => {
  assert.deepEqual(pastedNumbers("0.5 0.5 0.5 0.5"), [0.5, 0.5, 0.5, 0.5]);
  assert.deepEqual(pastedNumbers("30, 20, 10"), [30, 20, 10]);
  assert.deepEqual(pastedNumbers("30,20,10"), [30, 20, 10]);
  assert.deepEqual(pastedNumbers("1\t0\t0\n0\t1\t0\n0\t0\t1\n"), I3);
  assert.deepEqual(pastedNumbers("1 0 0; 0 1 0; 0 0 1"), I3);
  assert.deepEqual(pastedNumbers("  \r\n 1 ,\t2 ;\r\n3  "), [1, 2, 3]);
});

test("brackets: JSON and Python lists, nested rows, parentheses and braces", () => {
  assert.deepEqual(pastedNumbers("[0.5, 0.5, 0.5, 0.5]"), [0.5, 0.5, 0.5, 0.5]);
  assert.deepEqual(pastedNumbers("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"), I3);
  assert.deepEqual(pastedNumbers("(0.1, 0.2, 0.3)"), [0.1, 0.2, 0.3]);
  assert.deepEqual(pastedNumbers("{1, 0, 0, 0}"), [1, 0, 0, 0]);
});

test("numpy: array([[…]]) with or without np., with dtype, numpy 2 scalars", () => {
  assert.deepEqual(pastedNumbers("array([[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]])"), I3);
  assert.deepEqual(pastedNumbers("np.array([[1., 0., 0.],\n       [0., 1., 0.],\n       [0., 0., 1.]])"), I3);
  assert.deepEqual(pastedNumbers("numpy.array([0.5, 0.5, 0.5, 0.5])"), [0.5, 0.5, 0.5, 0.5]);
  assert.deepEqual(pastedNumbers("array([30, 20, 10], dtype=int32)"), [30, 20, 10]);
  assert.deepEqual(pastedNumbers("array([[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]], dtype=float32)"), I3);
  assert.deepEqual(pastedNumbers("np.array([1, 2, 3], dtype=np.float64)"), [1, 2, 3]);
  assert.deepEqual(pastedNumbers("[np.float64(0.5), np.float64(-0.5), np.float64(0.5), np.float64(0.5)]"), [0.5, -0.5, 0.5, 0.5]);
  assert.deepEqual(pastedNumbers("q = np.array([0., 0., 0.70710678, 0.70710678])"), [0, 0, 0.70710678, 0.70710678]);
  assert.deepEqual(pastedNumbers("tensor([0.5000, 0.5000, 0.5000, 0.5000])"), [0.5, 0.5, 0.5, 0.5]);
});

test("MATLAB: ans = and rows, [a b c; d e f; g h i], a scale factor line", () => {
  assert.deepEqual(pastedNumbers("ans =\n\n     1     0     0\n     0     1     0\n     0     0     1\n"), I3);
  assert.deepEqual(pastedNumbers("R =\n\n    1.0000         0         0\n         0    1.0000         0\n         0         0    1.0000\n"), I3);
  assert.deepEqual(pastedNumbers("[1 0 0; 0 1 0; 0 0 1]"), I3);
  assert.deepEqual(pastedNumbers("R = [1 0 0; 0 1 0; 0 0 1];"), I3);
  assert.deepEqual(pastedNumbers("ans =\n\n   1.0e+03 *\n\n    0.0300    0.0200    0.0100\n"), [30, 20, 10]);
  assert.deepEqual(pastedNumbers("ans =\n   30   20   10"), [30, 20, 10]);
});

test("numbers: scientific notation, signs, 1. and .5, the minus sign U+2212", () => {
  assert.deepEqual(pastedNumbers("1e-3 -2.5E+02 +3e0 6.123233995736766e-17"), [1e-3, -250, 3, 6.123233995736766e-17]);
  assert.deepEqual(pastedNumbers("1. .5 -0. −0.25"), [1, 0.5, -0, -0.25]);
  assert.deepEqual(pastedNumbers("[ 1.00000000e+00, -2.77555756e-17,  0.00000000e+00]"), [1, -2.77555756e-17, 0]);
});

test("the count says the format: 4 quaternion, 3 ambiguous, 9 matrix, 16 a 4×4", () => {
  assert.deepEqual(formatsForCount(4), ["quat"]);
  assert.deepEqual(formatsForCount(3), ["euler", "rotvec"]);
  assert.deepEqual(formatsForCount(9), ["matrix"]);
  assert.deepEqual(formatsForCount(16), ["matrix4"]);
  assert.deepEqual(readPaste("0.5 0.5 0.5 0.5"), { numbers: [0.5, 0.5, 0.5, 0.5], formats: ["quat"] });
  assert.deepEqual(readPaste("30, 20, 10").formats, ["euler", "rotvec"]);
  assert.deepEqual(readPaste("[1 0 0; 0 1 0; 0 0 1]").formats, ["matrix"]);
  assert.deepEqual(readPaste("1 0 0 5\n0 1 0 6\n0 0 1 7\n0 0 0 1").formats, ["matrix4"]);
});

test("any other count, junk, or too much text gets a message in the page's words", () => {
  refused("", /^No numbers found\. A rotation is 3 numbers \(Euler angles or a rotation vector\), 4 \(a quaternion\), 9 \(a 3×3 matrix\) or 16 \(a 4×4 transform\)\.$/);
  refused("[]", /^No numbers found/);
  refused("1 2", /^Found 2 numbers\. A rotation is 3 numbers/);
  refused("1", /^Found 1 number\. /);
  refused("1 2 3 4 5", /^Found 5 numbers/);
  refused("1 2 3 4 5 6 7 8 9 10 11 12", /^Found 12 numbers/);
  refused("hello world", /^“hello” is not a number\. Paste only numbers, with spaces, commas, semicolons, new lines or brackets between them\.$/);
  refused("0.5 0.5 abc 0.5", /^“abc” is not a number/);
  refused("pi/2 0 0", /^“pi\/2” is not a number/);
  refused("1 2 NaN", /^“NaN” is not a finite number/);
  refused("inf 0 0", /^“inf” is not a finite number/);
  refused("1e400 0 0", /^“1e400” is too large/);
  refused("alert(1)", /^“alert” is not a number/);
  refused("1,5 2,5", /^A comma between digits separates two numbers here: write decimals with a point \(1\.5, not 1,5\)\.$/);
  refused("0,5 0,5 0,5 0,5", /^A comma between digits/);
  // Commas with no spaces, or commas followed by spaces, separate numbers.
  assert.deepEqual(readPaste("1,0,0\n0,1,0\n0,0,1").numbers, I3);
  assert.deepEqual(readPaste("1, 0, 0, 0").numbers, [1, 0, 0, 0]);
  refused("x".repeat(MAX_PASTE_LENGTH + 1), /^That is 4001 characters: paste at most 4000, one rotation\.$/);
  const long = "“" + "a".repeat(24) + "…”";
  refused("a".repeat(100), new RegExp("^" + long));
});

test("a 3×3 in column-major order is transposed to rows", () => {
  const m = [1, 2, 3, 4, 5, 6, 7, 8, 9];
  assert.deepEqual(rowMajor3(m, "row-major"), m);
  assert.deepEqual(rowMajor3(m, "column-major"), [1, 4, 7, 2, 5, 8, 3, 6, 9]);
});

test("a 4×4: the picked layout, unless only the other one ends in (0, 0, 0, 1); the translation", () => {
  const rows = [0, -2, 0, 5, 2, 0, 0, 6, 0, 0, 2, 7, 0, 0, 0, 1];
  const columns = [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 5, 6, 7, 1]; // three.js Matrix4.elements
  assert.deepEqual(matrix4Reading(rows, "row-major"), { layout: "row-major", switched: false, translation: [5, 6, 7] });
  assert.deepEqual(matrix4Reading(columns, "column-major"), { layout: "column-major", switched: false, translation: [5, 6, 7] });
  assert.deepEqual(matrix4Reading(columns, "row-major"), { layout: "column-major", switched: true, translation: [5, 6, 7] });
  assert.deepEqual(matrix4Reading(rows, "column-major"), { layout: "row-major", switched: true, translation: [5, 6, 7] });
  // No translation: both layouts end in (0, 0, 0, 1); the picked one is used.
  const noTranslation = [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  assert.deepEqual(matrix4Reading(noTranslation, "column-major"), { layout: "column-major", switched: false, translation: [0, 0, 0] });
});

test("a quaternion with named components is read by its names, in any order", () => {
  const q = { x: 0, y: 0, z: 0.7071, w: 0.7071 };
  for (const form of [
    "{x: 0, y: 0, z: 0.7071, w: 0.7071}",
    '{"w": 0.7071, "x": 0, "y": 0, "z": 0.7071}',
    "Quaternion {isQuaternion: true, _x: 0, _y: 0, _z: 0.7071, _w: 0.7071}",
    "w=0.7071, x=0, y=0, z=0.7071",
    "Quaternion(w=0.7071, x=0.0, y=0.0, z=0.7071)",
    "W: 7.071e-1 X: 0 Y: 0 Z: 0.7071",
  ]) {
    const paste = readPaste(form);
    assert.deepEqual(paste.named, q, form);
    assert.deepEqual(paste.formats, ["quat"]);
    assert.deepEqual(paste.numbers, [0, 0, 0.7071, 0.7071]);
  }
  // Not a named quaternion: a name twice, one missing, other numbers beside them.
  assert.equal(namedQuaternion("{x: 0, y: 0, z: 1}"), null);
  assert.equal(namedQuaternion("{x: 0, x: 0, y: 0, z: 1}"), null);
  assert.equal(namedQuaternion("{x: 0, y: 0, z: 0, w: 1, t: 5}"), null);
  assert.equal(namedQuaternion("x: 0 y: 0 z: 0 w: 1 2"), null);
  assert.equal(namedQuaternion("0.5 0.5 0.5 0.5"), null);
  refused("{x: 0, y: 0, z: 0, w: 1, t: 5}", /^“x:” is not a number/);
});
