// Davenport angles (Euler angles about any three axes): reading the axes, the
// order and the angles, and calling the core. The rotation comes back in the
// scratch area for rotation.ts to wrap (this module does not import it).
import { glue, failure, scratch } from "./wasm.js";
import { isArray, makeError, wrongType } from "./errors.js";
import { degreesFlag, element, lengthOf, read, readVector } from "./read.js";
import { davenportOrderCode } from "./names.js";
import type { Davenport } from "./types.js";

const AXES_EXPECTED = "an array of 3 axes, each [x, y, z] or {x, y, z}";
const AXIS_NAMES = ["axes[0]", "axes[1]", "axes[2]"] as const;

/** The three axes into `read[0…9]`. */
function readAxes(fn: string, axes: unknown): void {
  if (!isArray(axes)) throw wrongType(fn, "axes", AXES_EXPECTED, axes);
  const length = lengthOf(fn, "axes", axes);
  if (length !== 3) {
    throw makeError(false, `${fn}: axes needs 3 axes, got ${length}`, "wrong-length");
  }
  for (let i = 0; i < 3; i++) readVector(fn, AXIS_NAMES[i]!, element(fn, "axes", axes, i), 3 * i);
}

/**
 * Reads the arguments of `fromDavenport` and writes the rotation to the
 * scratch area (canonical x, y, z, w); throws the library's error.
 */
export function fromDavenport(fn: string, axes: unknown, order: unknown, angles: unknown, options: unknown): void {
  const degrees = degreesFlag(fn, options);
  const code = davenportOrderCode(fn, "order", order);
  readAxes(fn, axes);
  readVector(fn, "angles", angles, 9);
  const r = read;
  const status = glue.rotation_from_davenport(
    r[0]!, r[1]!, r[2]!, r[3]!, r[4]!, r[5]!, r[6]!, r[7]!, r[8]!,
    code, r[9]!, r[10]!, r[11]!, degrees,
  );
  if (status !== 0) throw failure(fn);
}

/** The Davenport angles of the rotation with canonical quaternion `q` (x, y, z, w). */
export function toDavenport(fn: string, q: ArrayLike<number>, axes: unknown, order: unknown, options: unknown): Davenport {
  const degrees = degreesFlag(fn, options);
  const code = davenportOrderCode(fn, "order", order);
  readAxes(fn, axes);
  const r = read;
  const status = glue.rotation_to_davenport(
    q[0]!, q[1]!, q[2]!, q[3]!,
    r[0]!, r[1]!, r[2]!, r[3]!, r[4]!, r[5]!, r[6]!, r[7]!, r[8]!,
    code, degrees,
  );
  if (status !== 0) throw failure(fn);
  const s = scratch();
  return { angles: [s[0]!, s[1]!, s[2]!], gimbalLock: s[3] === 1 };
}
