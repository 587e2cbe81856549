// Reading and writing numbers in the text fields. No rotation math here.
//
// A field accepts a number or a short expression ("0.5", "-1e-3", "pi/2",
// "sqrt(2)/2", "1/√2", "3/4pi", "45°"): expression.js reads it (no eval).
// Text that is not a number gives null here; field-text.js says why, in the
// page's words, and what π and ° mean in an angle field.
import { evaluate } from "./expression.js";
import { displayDigits, zeroBelow } from "./precision.js";

const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;

/** The number a field's text means (π as 3.14159…), or null when it is not a plain number
 *  (an angle with a degree sign is read by field-text.js, which knows the field's unit). */
export function parseNumber(text) {
  const r = evaluate(text);
  return r.ok && !r.degreeSign ? r.value : null;
}

/** A strict decimal number (for the URL hash): a finite number or null. */
export function parseDecimal(text) {
  if (typeof text !== "string" || text.length > 32 || !DECIMAL.test(text)) return null;
  const x = Number(text);
  return Number.isFinite(x) ? x : null;
}

/** Short display form: the digits setting's significant digits (9 by default), tiny values
 *  and -0 shown as 0. */
export function formatNumber(x) {
  if (typeof x !== "number") return String(x);
  if (!Number.isFinite(x)) return String(x);
  if (Math.abs(x) < zeroBelow()) return "0";
  return String(Number(x.toPrecision(displayDigits())));
}

/** Exact form (round-trips through Number()), used in links and code. */
export function exactNumber(x) {
  return Object.is(x, -0) ? "0" : String(x);
}

/** "(a, b, c)" with the short display form. */
export function formatTuple(values) {
  return "(" + Array.from(values, formatNumber).join(", ") + ")";
}
