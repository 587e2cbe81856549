// Reading a whole pasted rotation: the numbers in a piece of text (a list, a numpy
// array, MATLAB output, a 4×4), and what their count says they are. Pure text work,
// no rotation math and no DOM: the paste box (paste-box.js) hands the numbers to the
// library. Nothing here evaluates the text (the page's CSP forbids eval anyway).

/** A paste the page cannot read; its message is for the page, in the page's words. */
export class PasteError extends Error {
  constructor(message) {
    super(message);
    this.name = "PasteError";
  }
}

/** The longest paste read (a 4×4 in numpy's long form is under 1 000 characters). */
export const MAX_PASTE_LENGTH = 4000;

// A decimal number: "1", "-0.5", "1.", ".5", "1e-3", "2.5E+04", with "−" (U+2212) read as "-".
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
// A call around the numbers: np.array(…), numpy.array(…), array(…), np.matrix(…), torch.tensor(…),
// and numpy 2's scalars np.float64(…).
const CALL = /\b(?:(?:np|numpy|jnp|torch)\s*\.\s*)?(?:array|asarray|matrix|mat|tensor|float64|float32|double)\s*\(/gi;
// numpy's and torch's keyword arguments: ", dtype=float64", ", dtype=np.float32", ", requires_grad=True".
const KEYWORD = /,?\s*\b(?:dtype|requires_grad|device)\s*=\s*[\w.'"]+/gi;
// A name before "=": MATLAB's "ans =", "R =", Python's "q = ".
const ASSIGNMENT = /^\s*[A-Za-z_]\w*\s*=\s*/;
// MATLAB's common scale factor line: "1.0e+03 *".
const SCALE = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)e[+-]?\d+)\s*\*\s*$/i;
// What may separate numbers: spaces, tabs, newlines, commas, semicolons and brackets.
const SEPARATORS = /[\s,;()[\]{}]+/;

/**
 * The numbers in pasted text, in reading order (rows one after the other):
 * separated by spaces, tabs, newlines, commas or semicolons, with any brackets,
 * a numpy or torch call (`array(…)`, `dtype=…`), MATLAB's `ans =` (or any
 * `name =`) and MATLAB's scale factor line (`1.0e+03 *`) around them.
 * Throws a PasteError for anything else.
 *
 * @example
 * pastedNumbers("array([[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]])"); // [1, 0, 0, 0, 1, 0, 0, 0, 1]
 * pastedNumbers("ans =\n\n   30   20   10\n"); // [30, 20, 10]
 */
export function pastedNumbers(text) {
  if (typeof text !== "string") throw new PasteError("Paste some numbers here.");
  if (text.length > MAX_PASTE_LENGTH) {
    throw new PasteError(`That is ${text.length} characters: paste at most ${MAX_PASTE_LENGTH}, one rotation.`);
  }
  const numbers = [];
  let scale = 1;
  const cleaned = text.replace(/\u2212/g, "-").replace(CALL, " ").replace(KEYWORD, " ");
  for (const rawLine of cleaned.split(/\r?\n|\r/)) {
    const factor = SCALE.exec(rawLine);
    if (factor) {
      scale = Number(factor[1]);
      continue;
    }
    const line = rawLine.replace(ASSIGNMENT, "");
    for (const token of line.split(SEPARATORS)) {
      if (token === "") continue;
      if (!NUMBER.test(token)) throw new PasteError(notANumber(token));
      const x = Number(token) * scale;
      if (!Number.isFinite(x)) throw new PasteError(`“${token}” is too large to be a number here.`);
      numbers.push(x);
    }
  }
  return numbers;
}

function notANumber(token) {
  const shown = token.length > 24 ? token.slice(0, 24) + "…" : token;
  if (/^[+-]?(?:nan|inf|infinity)$/i.test(token)) return `“${shown}” is not a finite number: a rotation needs finite numbers.`;
  return `“${shown}” is not a number. Paste only numbers, with spaces, commas, semicolons, new lines or brackets between them.`;
}

/** What a count of numbers can be: the page's format names, the first the one to use. */
const BY_COUNT = {
  3: ["euler", "rotvec"],
  4: ["quat"],
  9: ["matrix"],
  16: ["matrix4"],
};

/**
 * What `count` numbers can be: ["quat"] for 4, ["euler", "rotvec"] for 3 (ambiguous:
 * the page asks), ["matrix"] for 9, ["matrix4"] for 16. Throws a PasteError for any
 * other count, saying what each count means.
 *
 * @example
 * formatsForCount(3); // ["euler", "rotvec"]
 */
export function formatsForCount(count) {
  const formats = BY_COUNT[count];
  if (formats) return formats;
  const found = count === 0 ? "No numbers found" : `Found ${count} number${count === 1 ? "" : "s"}`;
  throw new PasteError(`${found}. A rotation is 3 numbers (Euler angles or a rotation vector), ` +
    "4 (a quaternion), 9 (a 3×3 matrix) or 16 (a 4×4 transform).");
}

/** The 9 numbers of a 3×3 matrix in row-major order, from `layout` ("row-major" or "column-major"). */
export function rowMajor3(numbers, layout) {
  if (layout !== "column-major") return numbers.slice();
  return [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => numbers[3 * j + i]));
}

const isLastRow = (a, b, c, d) => a === 0 && b === 0 && c === 0 && d === 1;

/**
 * How to read 16 numbers: the layout the user picked, unless only the other layout has
 * (0, 0, 0, 1) as its last row (a three.js `Matrix4.elements` pasted with rows picked);
 * with the translation that is ignored. `switched` says the layout was not the picked one.
 *
 * @example
 * matrix4Reading([1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1], "row-major"); // { layout: "row-major", switched: false, translation: [5, 6, 7] }
 */
export function matrix4Reading(n, picked) {
  const rowsOk = isLastRow(n[12], n[13], n[14], n[15]);
  const columnsOk = isLastRow(n[3], n[7], n[11], n[15]);
  let layout = picked === "column-major" ? "column-major" : "row-major";
  if (layout === "row-major" && !rowsOk && columnsOk) layout = "column-major";
  else if (layout === "column-major" && !columnsOk && rowsOk) layout = "row-major";
  const translation = layout === "row-major" ? [n[3], n[7], n[11]] : [n[12], n[13], n[14]];
  return { layout, switched: layout !== (picked === "column-major" ? "column-major" : "row-major"), translation };
}

// A named quaternion component: "w: 1", "x=0.5", "'y': 0", three.js's "_z: 0".
const NAMED = /(?<![\w.])["']?_?([wxyz])["']?\s*[:=]\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)(?![\w.])/gi;

/**
 * A quaternion written with named components, in any order: `{x: 0, y: 0, z: 0, w: 1}`,
 * three.js's console `Quaternion {isQuaternion: true, _x: 0, _y: 0, _z: 0, _w: 1}`,
 * `w=1, x=0, y=0, z=0`. Returns { w, x, y, z }, or null when the text is not one
 * (not each of w, x, y, z exactly once, or other numbers beside them).
 *
 * @example
 * namedQuaternion("{x: 0, y: 0, z: 0, w: 1}"); // { x: 0, y: 0, z: 0, w: 1 }
 */
export function namedQuaternion(text) {
  if (typeof text !== "string" || text.length > MAX_PASTE_LENGTH) return null;
  const cleaned = text.replace(/\u2212/g, "-");
  const found = {};
  for (const [, name, value] of cleaned.matchAll(NAMED)) {
    const key = name.toLowerCase();
    if (key in found) return null;
    found[key] = Number(value);
  }
  if (Object.keys(found).length !== 4) return null;
  if (/\d/.test(cleaned.replace(NAMED, ""))) return null;
  if (!Object.values(found).every(Number.isFinite)) return null;
  return found;
}

/**
 * Read a paste: its numbers and the formats their count allows (see formatsForCount);
 * a quaternion with named components (see namedQuaternion) comes with `named`.
 * Throws a PasteError with the page's message.
 *
 * @example
 * readPaste("0.5 0.5 0.5 0.5"); // { numbers: [0.5, 0.5, 0.5, 0.5], formats: ["quat"] }
 */
export function readPaste(text) {
  const named = namedQuaternion(text);
  if (named) return { numbers: [named.x, named.y, named.z, named.w], formats: ["quat"], named };
  const numbers = pastedNumbers(text);
  // "1,5 2,5": commas between digits and spaces between the groups are decimal commas,
  // which would be read as twice as many numbers.
  const decimalCommas = !/\d\.\d/.test(text) &&
    text.split(/\r?\n|\r/).some((line) => /\d,\d/.test(line) && /\d[ \t]+[+-]?\d/.test(line) && !/,\s/.test(line));
  if (decimalCommas) {
    throw new PasteError("A comma between digits separates two numbers here: write decimals with a point (1.5, not 1,5).");
  }
  return { numbers, formats: formatsForCount(numbers.length) };
}
