// Swing-twist, look-at, rotation groups and reduce: reading the arguments and
// calling the core. Results are left in the scratch area (or copied from the
// result buffer) for rotation.ts to wrap as Rotations; this module does not
// import rotation.ts.
import { glue, failure, resultNumbers, scratch } from "./wasm.js";
import { wrongType } from "./errors.js";
import { readOptions, readVector, read, stringOption } from "./read.js";

const LOOK_AT_OPTIONS = ["forwardAxis", "upAxis"] as const;

/** Codes of body axis names per option (the message names the option). */
const bodyAxisCodes = [new Map<string, number>(), new Map<string, number>()] as const;

function bodyAxisCode(fn: string, name: unknown, up: 0 | 1): number {
  if (name === undefined) return up === 1 ? 2 : 5; // "+y", "-z"
  const codes = bodyAxisCodes[up];
  const known = codes.get(name as string);
  if (known !== undefined) return known;
  const code = glue.parse_body_axis(name as string, up);
  if (code < 0) throw failure(fn);
  codes.set(name as string, code);
  return code;
}

/**
 * Swing-twist of the held quaternion `q` (x, y, z, w) about `axis`: swing
 * x, y, z, w, twist x, y, z, w and the twist angle in the scratch area (read
 * it before the next call).
 */
export function swingTwistInto(fn: string, q: readonly number[], axis: unknown): Float64Array {
  readVector(fn, "axis", axis);
  if (glue.rotation_swing_twist(q[0]!, q[1]!, q[2]!, q[3]!, read[0]!, read[1]!, read[2]!) !== 0) throw failure(fn);
  return scratch();
}

/** The look-at rotation, written to the scratch area as x, y, z, w. */
export function lookAtInto(fn: string, forward: unknown, up: unknown, options: unknown): void {
  const o = readOptions(fn, options, LOOK_AT_OPTIONS, "forwardAxis, upAxis");
  const forwardAxis = bodyAxisCode(fn, stringOption(fn, o, "forwardAxis"), 0);
  const upAxis = bodyAxisCode(fn, stringOption(fn, o, "upAxis"), 1);
  readVector(fn, "forward", forward, 0);
  readVector(fn, "up", up, 3);
  const status = glue.rotation_look_at(read[0]!, read[1]!, read[2]!, read[3]!, read[4]!, read[5]!, forwardAxis, upAxis);
  if (status !== 0) throw failure(fn);
}

const groupCodes = new Map<string, number>();
const groupAxisCodes = new Map<string, number>();

/** The elements of a rotation group as x, y, z, w quaternions (4 numbers each). */
export function groupQuaternions(fn: string, group: unknown, axis: unknown): Float64Array<ArrayBuffer> {
  if (typeof group !== "string") throw wrongType(fn, "group", 'a string such as "O" or "D6"', group);
  let code = groupCodes.get(group);
  if (code === undefined) {
    code = glue.parse_group(group);
    if (code < 0) throw failure(fn);
    groupCodes.set(group, code);
  }
  let axisCode = 2;
  if (axis !== undefined) {
    if (typeof axis !== "string") throw wrongType(fn, "axis", 'a string "X", "Y" or "Z"', axis);
    const known = groupAxisCodes.get(axis);
    if (known !== undefined) {
      axisCode = known;
    } else {
      axisCode = glue.parse_group_axis(axis);
      if (axisCode < 0) throw failure(fn);
      groupAxisCodes.set(axis, axisCode);
    }
  }
  if (glue.rotation_group(code, axisCode) !== 0) throw failure(fn);
  return resultNumbers();
}

/**
 * `reduce` of the held quaternion `q` by flat x, y, z, w rotations (`undefined`:
 * that side is the identity); the result is written to the scratch area.
 */
export function reduceInto(fn: string, q: readonly number[], left: Float64Array | undefined, right: Float64Array | undefined): void {
  const none = new Float64Array(0);
  const status = glue.rotation_reduce(q[0]!, q[1]!, q[2]!, q[3]!, left ?? none, left === undefined ? 0 : 1, right ?? none, right === undefined ? 0 : 1);
  if (status !== 0) throw failure(fn);
}
