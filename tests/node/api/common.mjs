// Helpers shared by the tests of the public JS API (tests/node/api/*.test.mjs).
import assert from "node:assert/strict";

/** Asserts that `f()` throws a TypeError with exactly this message; returns the error. */
export function typeError(f, message) {
  return thrown(f, TypeError, message);
}

/** Asserts that `f()` throws a RangeError with exactly this message; returns the error. */
export function rangeError(f, message) {
  return thrown(f, RangeError, message);
}

/** Asserts a TypeError whose message starts with `prefix`; returns the error. */
export function typeErrorStarting(f, prefix) {
  let error;
  try {
    f();
  } catch (e) {
    error = e;
  }
  assert.ok(error !== undefined, `expected TypeError ${JSON.stringify(prefix)}…, got no error`);
  assert.equal(error.constructor, TypeError, `not a TypeError: ${error.message}`);
  assert.ok(error.message.startsWith(prefix), `${JSON.stringify(error.message)} does not start with ${JSON.stringify(prefix)}`);
  return error;
}

function thrown(f, klass, message) {
  let error;
  try {
    f();
  } catch (e) {
    error = e;
  }
  assert.ok(error !== undefined, `expected ${klass.name} ${JSON.stringify(message)}, got no error`);
  assert.equal(error.constructor, klass, `not a ${klass.name}: ${error.constructor?.name} ${error.message}`);
  assert.equal(error.message, message);
  assert.equal(typeof error.code, "string", "every error has a code");
  return error;
}

/** Asserts |a[i] − b[i]| ≤ tolerance for every i (and equal lengths). */
export function close(a, b, tolerance) {
  const x = Array.from(a), y = Array.from(b);
  assert.equal(x.length, y.length, `${x} vs ${y}`);
  for (let i = 0; i < x.length; i++) {
    assert.ok(Math.abs(x[i] - y[i]) <= tolerance, `${x} vs ${y} (index ${i}, tolerance ${tolerance})`);
  }
}

/** The 12 axis sequences, intrinsic (upper case) then extrinsic (lower case): all 24. */
export const SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"].flatMap(
  (s) => [s, s.toLowerCase()],
);

/** True for a proper Euler sequence (first axis = third, e.g. ZYZ). */
export const isProper = (sequence) => sequence[0] === sequence[2];
