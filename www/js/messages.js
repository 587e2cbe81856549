// The page's messages about refused input, in the page's words: the field's
// label ("2nd: about Y′", "R11"), not the API's argument names (angles[1],
// matrix[0][0]); what to click or tick on the page, not which option to pass.
// Every library error that reaches a panel is turned into one here; the
// library's own message is kept beside it (shown as "The library's message").
import { notFinite } from "./field-text.js";

const PANEL_WORDS = {
  quat: "quaternion", matrix: "matrix", axis: "axis and angle", rotvec: "rotation vector", euler: "Euler angles",
};

/** "1st: about Z" → "1st: about Z"; labels are used as they appear on the page, with quotes. */
const named = (label) => `${label}:`;

function more(n) {
  return n > 0 ? ` (and ${n} more field${n === 1 ? "" : "s"})` : "";
}

/** The library's argument names (angles[1], matrix[0][2], axis[0], angle, quaternion[3], vector[1]) → the page's labels. */
export function relabel(text, labels, columns = 3) {
  return text
    .replace(/\b[a-z]+\[(\d+)\]\[(\d+)\]/g, (m, i, j) => labels[Number(i) * columns + Number(j)] ?? m)
    .replace(/\b(?:angles|quaternion|vector|rotationVector|axis|values)\[(\d+)\]/g, (m, i) => labels[Number(i)] ?? m);
}

/** The library's message without its function name ("fromMatrix: "). */
function withoutFunction(message) {
  return message.replace(/^[A-Za-z.]+: /, "");
}

function wholeValueMessage(error, format, labels) {
  const message = String(error?.message ?? error);
  switch (error?.code) {
    case "zero-length":
      return format === "axis"
        ? "The axis is (0, 0, 0), which has no direction: give any non-zero axis (its length does not matter)."
        : "All four numbers are 0: a quaternion of length 0 is no rotation. Give any non-zero quaternion (it is normalised).";
    case "not-a-rotation": {
      const m = /det = (\S+) \(([^)]+)\)/.exec(message);
      if (m) {
        return `Not a rotation: det = ${m[1]} (${m[2]}); a rotation matrix has det = +1. ` +
          "Check the signs of the numbers, or click “Discard my edit”.";
      }
      break;
    }
    case "not-orthogonal": {
      const nearest = "Click “Use the nearest rotation” to replace it by the closest rotation, or fix the numbers.";
      const m = /max \|RRᵀ - I\| = (\S+) > tolerance (\S+)\)/.exec(message);
      if (m) return `Not quite a rotation: the rows are not orthonormal (max |RRᵀ − I| = ${m[1]}, more than the ${m[2]} allowed). ${nearest}`;
      const entry = /an entry is (\S+) /.exec(message);
      if (entry) return `Not a rotation: an entry is ${entry[1]}, but a rotation's entries lie between −1 and 1. ${nearest}`;
      break;
    }
  }
  // Anything else: the library's words with the page's labels and without the API's options.
  const text = relabel(withoutFunction(message), labels).replace(/;?\s*pass \{[^}]*\}[^;.]*/g, "");
  return `The ${PANEL_WORDS[format] ?? "values"} could not be used: ${text}`;
}

/**
 * The message for refused values in a row of fields.
 * fields: [{ label, text, read }] with read = readFieldText's result (ok, value | message);
 * error: the library's error when it was asked (null when the page refused the text itself);
 * format: the panel's format id (quat, matrix, axis, rotvec, euler; "vector" for a vector).
 * Returns { message, library, marked }: the page's message, the library's own message ("" when
 * the library was not asked) and the indices of the fields at fault (empty: the values as a whole).
 */
export function refusal({ fields, error = null, format }) {
  const library = error ? String(error.message ?? error) : "";
  const labels = fields.map((f) => f.label);
  const unread = fields.flatMap((f, i) => (f.read.ok ? [] : [i]));
  if (unread.length) {
    const f = fields[unread[0]];
    return { message: `${named(f.label)} ${f.read.message}${more(unread.length - 1)}`, library, marked: unread };
  }
  const infinite = fields.flatMap((f, i) => (Number.isFinite(f.read.value) ? [] : [i]));
  if (infinite.length) {
    const f = fields[infinite[0]];
    return { message: `${named(f.label)} ${notFinite(f.text, f.read.value)}${more(infinite.length - 1)}`, library, marked: infinite };
  }
  return { message: wholeValueMessage(error, format, labels), library, marked: [] };
}
