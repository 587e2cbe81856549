// The field expression parser (www/js/expression.js) and what a field's text means in an
// angle field (www/js/field-text.js): plain node:test, no browser (issue 14, items 8 and 17).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { evaluate, MAX_EXPRESSION_LENGTH } from "../js/expression.js";
import { readFieldText } from "../js/field-text.js";
import { parseNumber } from "../js/numbers.js";
import { ROOT } from "./browser.mjs";

const value = (text) => {
  const r = evaluate(text);
  assert.ok(r.ok, `${text}: ${r.message}`);
  return r.value;
};

test("the issue's expressions: square roots, π with implicit multiplication, parentheses, a degree sign", () => {
  const cases = {
    "sqrt(2)/2": Math.SQRT2 / 2,
    "1/√2": 1 / Math.SQRT2,
    "√2/2": Math.SQRT2 / 2,
    "√(2)": Math.SQRT2,
    "pi*2": Math.PI * 2,
    "2pi": 2 * Math.PI,
    "2 π": 2 * Math.PI,
    "3/4pi": (3 / 4) * Math.PI,
    "-pi/4": -Math.PI / 4,
    "−π/4": -Math.PI / 4,
    "(1+2)/3": 1,
    "2(1+1)": 4,
    "-(0.5)": -0.5,
    "1 - -1": 2,
    "2×3": 6,
    "6÷4": 1.5,
    "3·pi": 3 * Math.PI,
    "sqrt(3)/2": Math.sqrt(3) / 2,
    "45°": 45,
    "-45 °": -45,
    "(30+15)°": 45,
    "1.": 1,
    "+.25": 0.25,
    "1e-3": 1e-3,
    "1E3": 1000,
  };
  for (const [text, expected] of Object.entries(cases)) assert.equal(value(text), expected, text);
  assert.deepEqual([evaluate("45°").degreeSign, evaluate("45").degreeSign], [true, false]);
  assert.deepEqual([evaluate("pi/2").usesPi, evaluate("sqrt(2)").usesPi], [true, false]);
});

test("the old forms read as before (decimals, multiples and fractions of π)", () => {
  assert.equal(parseNumber("pi/2"), Math.PI / 2);
  assert.equal(parseNumber("2pi/3"), (2 * Math.PI) / 3);
  assert.equal(parseNumber("3*pi"), 3 * Math.PI);
  assert.equal(parseNumber("1/3"), 1 / 3);
  assert.equal(parseNumber(" -1e-3 "), -1e-3);
  assert.equal(parseNumber("1e999"), Infinity);
  assert.ok(Number.isNaN(parseNumber("0/0")));
  assert.equal(parseNumber("45°"), null, "a degree sign needs a field that knows its unit");
});

test("π as an angle in degree mode is exactly the degrees it stands for", () => {
  const degrees = { "pi/2": 90, "pi/3": 60, "2pi/3": 120, "pi/6": 30, "5pi/6": 150, "7pi/12": 105, "3/4pi": 135,
    "-pi/4": -45, "2pi": 360, "pi/9": 20, "pi/18": 10, "pi/180": 1, "π": 180, "(pi)/2": 90, "pi/2 + pi/4": 135 };
  for (const [text, expected] of Object.entries(degrees)) assert.equal(evaluate(text).piDegrees, expected, text);
  // A radian number beside π: converted as a whole.
  assert.ok(Math.abs(evaluate("pi/2 + 1").piDegrees - (90 + 180 / Math.PI)) < 1e-12);
  assert.ok(Math.abs(evaluate("sqrt(pi)").piDegrees - (Math.sqrt(Math.PI) * 180) / Math.PI) < 1e-12);
});

test("refused text gets a clear message; half-typed text is marked incomplete", () => {
  const incomplete = ["", " ", "-", "+", "1e", "1e-", "1E+", ".", "(", "(1", "(1+", "1+", "2*", "1/", "sqrt", "sqrt(", "sqrt(2", "√", "p", "s", "sq", "sqr", "2p"];
  for (const text of incomplete) {
    const r = evaluate(text);
    assert.equal(r.ok, false, text);
    assert.equal(r.incomplete, true, `${text} can still become valid: ${r.message}`);
  }
  const refused = {
    "1,5": /write decimals with a point: 1\.5, not 1,5/,
    "-0,25": /with a point: -0\.25/,
    "1, 2, 3": /one number/,
    "abc": /“abc” is not a number/,
    "Infinity": /“infinity” is not a number/,
    "NaN": /not a number/,
    "0x10": /not a number/,
    "alert(1)": /“alert” is not a number/,
    "2**3": /powers/,
    "1/2/3": /ambiguous: write \(a\/b\)\/c or a\/\(b\*c\)/,
    "1 2": /two numbers in a row/,
    "1.5.2": /not a number/,
    "sqrt 2": /sqrt\(2\)/,
    "sqrt(-1)": /square root of a negative/,
    "2)": /“\(” is missing/,
    "45°°": /degree sign goes at the end/,
    "°": /number is missing before “°”/,
    "pi/4°": /either π \(radians\) or ° \(degrees\), not both/,
    "1;2": /“;” is not part of a number/,
    "x": /“x” is not a number/,
    "1e5e": /not a number/,
  };
  for (const [text, reason] of Object.entries(refused)) {
    const r = evaluate(text);
    assert.equal(r.ok, false, text);
    assert.equal(r.incomplete, false, `${text} cannot become valid by typing more`);
    assert.match(r.message, reason, text);
  }
  const long = evaluate("1+".repeat(MAX_EXPRESSION_LENGTH));
  assert.match(long.message, /too long/);
  // Deep nesting within the length limit does not overflow the stack.
  assert.equal(value("(".repeat(49) + "1" + ")".repeat(49)), 1);
});

test("in an angle field π means radians and ° degrees, whatever the page's unit", () => {
  const deg = { angle: true, units: "deg" }, rad = { angle: true, units: "rad" };
  assert.deepEqual(readFieldText("pi/2", deg), { ok: true, value: 90, note: "π/2 read as radians = 90°" });
  assert.deepEqual(readFieldText("3/4pi", deg), { ok: true, value: 135, note: "3/4π read as radians = 135°" });
  assert.deepEqual(readFieldText("45°", deg), { ok: true, value: 45, note: "" });
  assert.deepEqual(readFieldText("30", deg), { ok: true, value: 30, note: "" });
  assert.deepEqual(readFieldText("pi/2", rad), { ok: true, value: Math.PI / 2, note: "" });
  assert.deepEqual(readFieldText("45°", rad), { ok: true, value: Math.PI / 4, note: "45° = 0.785398163 rad" });
  // Not an angle (a quaternion, a matrix, an axis): π is a number, ° is refused.
  assert.deepEqual(readFieldText("pi/4", { angle: false, units: "deg" }), { ok: true, value: Math.PI / 4, note: "" });
  const r = readFieldText("45°", { angle: false, units: "rad" });
  assert.equal(r.ok, false);
  assert.match(r.message, /degree sign \(°\) goes in an angle field only/);
});

test("the parser runs no code: no eval, no Function, no dynamic import", async () => {
  for (const file of ["expression.js", "field-text.js", "messages.js", "numbers.js"]) {
    const source = (await readFile(join(ROOT, "www/js", file), "utf8")).replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, "");
    assert.doesNotMatch(source, /\beval\s*\(|\bFunction\s*\(|\bimport\s*\(|setTimeout\s*\(\s*["'`]/, file);
  }
});
