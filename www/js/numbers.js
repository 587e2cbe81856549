// Reading and writing numbers in the text fields. No rotation math here.
//
// A field accepts a decimal number ("0.5", "-1e-3", "+.25"), a multiple or
// fraction of π ("pi/2", "-π/4", "2pi/3", "3*pi"), with "−" (U+2212) read as
// "-". Anything else is not a number: parseNumber returns null and the caller
// hands the raw text to the library, whose message says what is wrong.
import { displayDigits, zeroBelow } from "./precision.js";

const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
const PI = /^([+-]?(?:\d+\.?\d*|\.\d+)?)\s*\*?\s*(?:pi|π)(?:\s*\/\s*((?:\d+\.?\d*|\.\d+)))?$/i;
const FRACTION = /^([+-]?(?:\d+\.?\d*|\.\d+))\s*\/\s*((?:\d+\.?\d*|\.\d+))$/;

/** The number a field's text means, or null when it is not a number. */
export function parseNumber(text) {
  if (typeof text !== "string" || text.length > 64) return null;
  const s = text.trim().replace(/\u2212/g, "-");
  if (DECIMAL.test(s)) return Number(s);
  let m = PI.exec(s);
  if (m) {
    const factor = m[1] === "" || m[1] === "+" ? 1 : m[1] === "-" ? -1 : Number(m[1]);
    const divisor = m[2] === undefined ? 1 : Number(m[2]);
    return (factor * Math.PI) / divisor;
  }
  m = FRACTION.exec(s);
  if (m) return Number(m[1]) / Number(m[2]);
  return null;
}

/** The fields that hold no finite number (text, or a number such as 1e400, 1/0, 0/0 that
 *  overflows or is undefined): the ones to mark when the library refuses the values. */
export function invalidFields(values) {
  return values.flatMap((v, i) => (typeof v === "number" && Number.isFinite(v) ? [] : [i]));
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
