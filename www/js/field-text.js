// What a field's text means in its field: a number, or an angle in the page's
// unit. In an angle field π means radians, also in degree mode (pi/2 is 90°,
// and a note next to the field says so); a degree sign means degrees, also in
// radian mode (45° is π/4). Elsewhere (a quaternion, a matrix, an axis) π is
// just 3.14159… and a degree sign is refused. No rotation math here.
import { evaluate } from "./expression.js";
import { formatNumber } from "./numbers.js";

/** How typed text is shown in a note: trimmed, "pi" written π. */
function shown(text) {
  return text.trim().replace(/pi/gi, "π");
}

/**
 * Read a field's text. options: { angle: is this an angle field, units: "deg" | "rad" }.
 * Returns { ok: true, value, note } (note: "" or how π or ° was read) or
 * { ok: false, message, incomplete } (message in the page's words, without the field's label).
 */
export function readFieldText(text, { angle = false, units = "deg" } = {}) {
  const r = evaluate(text);
  if (!r.ok) return r;
  if (r.degreeSign && !angle) {
    return { ok: false, message: "a degree sign (°) goes in an angle field only; this field is not an angle", incomplete: false };
  }
  if (angle && units === "deg" && r.usesPi) {
    return { ok: true, value: r.piDegrees, note: `${shown(text)} read as radians = ${formatNumber(r.piDegrees)}°` };
  }
  if (angle && units === "rad" && r.degreeSign) {
    const value = (r.value * Math.PI) / 180;
    return { ok: true, value, note: `${shown(text)} = ${formatNumber(value)} rad` };
  }
  return { ok: true, value: r.value, note: "" };
}

/** What is wrong with a number that is not finite ("1e999", "1/0", "0/0"), in the page's words. */
export function notFinite(text, value) {
  const t = `“${text.trim()}”`;
  if (Number.isNaN(value)) return `${t} has no value (it works out to 0/0): type a number`;
  const huge = (text.match(/(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?/gi) || []).some((n) => !Number.isFinite(Number(n)));
  return !huge && text.includes("/")
    ? `${t} divides by zero: type a finite number`
    : `${t} is too large (numbers here stay within ±1.8e308): type a finite number`;
}
