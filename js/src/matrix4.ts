// 4×4 transforms (three.js `Matrix4`, gl-matrix `mat4`, glTF): reading the 16
// numbers or 4 rows of `Rotation.fromMatrix4` and the options of
// `toMatrix4`. The core removes the scale, checks the matrix and computes;
// this module only reads arguments and calls it. (It does not import
// rotation.ts: `Rotation` wraps what the core writes to the scratch area.)
import { glue, failure, scratch } from "./wasm.js";
import { makeError, wrongLength, wrongType } from "./errors.js";
import {
  booleanOption,
  element,
  isArrayOfObjects,
  isNumberArray,
  lengthOf,
  member,
  numberOption,
  read,
  readFixed,
  readOptions,
  readVector,
  stringOption,
} from "./read.js";
import { layoutCode } from "./names.js";

const MATRIX4_EXPECTED =
  "four rows of 4 numbers or an array of 16 numbers (a three.js Matrix4: pass its .elements with { layout: \"column-major\" })";
/** The layout code of `rotation_from_matrix4` for the four rows of a nested array. */
const ROWS = 2;
const FROM_OPTIONS = ["layout", "orthonormalize", "tolerance"] as const;
const TO_OPTIONS = ["layout", "translation"] as const;

/** Four rows of four numbers into `read[0…16]`. */
function readRows4(fn: string, argument: string, value: unknown[]): void {
  const rows = lengthOf(fn, argument, value);
  if (rows !== 4) throw wrongLength(fn, argument, 4, rows, "row");
  for (let r = 0; r < 4; r++) {
    const row = element(fn, argument, value, r);
    if (!isNumberArray(row)) throw wrongType(fn, `${argument}[${r}]`, "an array of 4 numbers", row);
    readFixed(fn, argument, "an array of 4 numbers", row, 4, 4 * r, r);
  }
}

/** What `readMatrix4` read besides the 16 numbers: the layout code, orthonormalize (1 or 0), the tolerance. */
export type Matrix4Read = [layout: number, orthonormalize: number, tolerance: number | undefined];

/**
 * Reads the matrix and options of a `fromMatrix4`: the 16 numbers into
 * `read[0…16]` (four rows: row-major, with the layout code `ROWS`).
 */
export function readMatrix4(fn: string, matrix: unknown, options: unknown): Matrix4Read {
  let orthonormalize = 0, tolerance: number | undefined, layout = -1;
  if (options !== undefined) {
    const o = readOptions(fn, options, FROM_OPTIONS, "layout, orthonormalize, tolerance");
    orthonormalize = booleanOption(fn, o, "orthonormalize") === true ? 1 : 0;
    tolerance = numberOption(fn, o, "tolerance");
    const name = stringOption(fn, o, "layout");
    if (name !== undefined) layout = layoutCode(fn, "options.layout", name);
  }
  if (isArrayOfObjects(fn, "matrix", matrix)) {
    if (layout >= 0) {
      throw makeError(
        false,
        `${fn}: option "layout" does not apply here: a nested matrix is always four rows; layout is for 16 flat numbers`,
        "inapplicable-option",
      );
    }
    readRows4(fn, "matrix", matrix);
    layout = ROWS;
  } else {
    readFixed(fn, "matrix", MATRIX4_EXPECTED, matrix, 16);
    if (layout < 0) layout = 0;
  }
  return [layout, orthonormalize, tolerance];
}

/**
 * Reads the matrix and options of `fromMatrix4` and has the core write the
 * rotation (x, y, z, w) to the scratch area; throws the core's error.
 */
export function rotationFromMatrix4(fn: string, matrix: unknown, options: unknown): void {
  const [layout, orthonormalize, tolerance] = readMatrix4(fn, matrix, options);
  const m = read;
  const status = glue.rotation_from_matrix4(
    m[0]!, m[1]!, m[2]!, m[3]!, m[4]!, m[5]!, m[6]!, m[7]!,
    m[8]!, m[9]!, m[10]!, m[11]!, m[12]!, m[13]!, m[14]!, m[15]!,
    layout,
    orthonormalize,
    tolerance,
  );
  if (status !== 0) throw failure(fn);
}

/** The 16 numbers of `toMatrix4` for the held quaternion `q` (x, y, z, w) and its options. */
export function matrix4Of(fn: string, q: readonly number[], options: unknown): Float64Array<ArrayBuffer> {
  let layout = 0;
  read[0] = 0;
  read[1] = 0;
  read[2] = 0;
  if (options !== undefined) {
    const o = readOptions(fn, options, TO_OPTIONS, "layout, translation");
    const name = stringOption(fn, o, "layout");
    if (name !== undefined) layout = layoutCode(fn, "options.layout", name);
    const translation = o === undefined ? undefined : member(fn, "options", o, "translation");
    if (translation !== undefined) readVector(fn, "options.translation", translation);
  }
  const status = glue.rotation_to_matrix4(q[0]!, q[1]!, q[2]!, q[3]!, read[0]!, read[1]!, read[2]!, layout);
  if (status !== 0) throw failure(fn);
  return scratch().slice(0, 16);
}
