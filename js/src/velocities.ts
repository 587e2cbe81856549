// Angular velocities from recorded orientation samples: one per interval,
// from the exact log of each step (computed in the core).
import { glue, failure, resultNumbers } from "./wasm.js";
import { wrongType } from "./errors.js";
import { field, isArrayOfObjects, isNumberArray, isPlainObject, lengthOf, property, read, readFixed, readNumbers, readOptions, stringOption } from "./read.js";
import type { QuaternionLike } from "./types.js";

/**
 * The frame angular velocities are expressed in: `"world"` (the fixed frame, the
 * default) or `"body"` (the rotating body's own frame, as a gyroscope on it reads).
 *
 * @example
 * const frame: VelocityFrame = "body";
 */
export type VelocityFrame = "world" | "body";

/**
 * The options of `angularVelocities`.
 *
 * @example
 * angularVelocities([0, 0, 0, 1, 0, 0, 1, 0], [0, 1], { frame: "body" }); // [0, 0, π]
 */
export type AngularVelocityOptions = {
  /** `"world"` (default) or `"body"`: the frame of the velocities. @example ({ frame: "body" }) */
  frame?: VelocityFrame;
};

const QUATERNIONS_EXPECTED =
  "a Float64Array or an array of numbers (x, y, z, w per sample), or an array of Rotations, {x, y, z, w} objects or [x, y, z, w] arrays";
const QUATERNION_EXPECTED = "a Rotation, an object {x, y, z, w} or an array [x, y, z, w]";
const TIMES_EXPECTED = "a Float64Array or an array of numbers (one time per sample)";
const OPTIONS = ["frame"] as const;

/** Samples as flat x,y,z,w numbers, or as objects with x, y, z, w (Rotations, three.js Quaternions) or [x, y, z, w]s. */
function samplesOf(fn: string, value: unknown): Float64Array {
  if (isArrayOfObjects(fn, "quaternions", value)) {
    const count = lengthOf(fn, "quaternions", value);
    const flat = new Float64Array(4 * count);
    for (let i = 0; i < count; i++) {
      const argument = `quaternions[${i}]`;
      const item = property(fn, argument, value, i);
      if (isPlainObject(item)) {
        read[0] = field(fn, argument, item, "x");
        read[1] = field(fn, argument, item, "y");
        read[2] = field(fn, argument, item, "z");
        read[3] = field(fn, argument, item, "w");
      } else if (isNumberArray(item)) {
        readFixed(fn, argument, QUATERNION_EXPECTED, item, 4);
      } else {
        throw wrongType(fn, argument, QUATERNION_EXPECTED, item);
      }
      flat.set(read.subarray(0, 4), 4 * i);
    }
    return flat;
  }
  return readNumbers(fn, "quaternions", QUATERNIONS_EXPECTED, value);
}

/**
 * The angular velocity of each interval between recorded orientation samples, as
 * `[ωx, ωy, ωz]` triples (radians per unit of time, 3 numbers per interval, `N − 1`
 * intervals for `N` samples). Interval `i` has `log(Δᵢ) / (tᵢ₊₁ − tᵢ)`: the rotation
 * vector of the step between samples `i` and `i + 1`, exactly, divided by its
 * duration. `frame: "world"` (the default) takes the step in the fixed frame,
 * `Δᵢ = qᵢ₊₁ · qᵢ⁻¹` (`Ṙ Rᵀ = [ω]×`); `"body"` in the body's own frame,
 * `Δᵢ = qᵢ⁻¹ · qᵢ₊₁` (`Rᵀ Ṙ = [ω]×`, what a gyroscope on the body reads).
 *
 * `quaternions`: x,y,z,w per sample, flat (a Float64Array, a Float32Array or an array
 * of numbers) or as an array of `Rotation`s, `{x, y, z, w}` objects (a three.js
 * `Quaternion`) or `[x, y, z, w]` arrays. Any non-zero length, either sign: `q` and
 * `−q` are one orientation and each step is taken the short way (at most half a turn),
 * so a recorder's sign flips change nothing. `times`: one per sample, finite and
 * strictly increasing (a `RangeError` says which is not); at least 2 samples.
 *
 * @example
 * // 90° about z in 0.5 s, then back in 1 s: [0, 0, π] and [0, 0, −π/2] rad/s
 * angularVelocities([0, 0, 0, 1,  0, 0, Math.SQRT1_2, Math.SQRT1_2,  0, 0, 0, -1], [0, 0.5, 1.5]);
 * // a body turning about its own x axis while yawed 90° about z: the body frame sees x
 * angularVelocities([0, 0, Math.SQRT1_2, Math.SQRT1_2,  0.5, 0.5, 0.5, 0.5], [0, 1], { frame: "body" }); // [π/2, 0, 0]
 */
export function angularVelocities(
  quaternions: ArrayLike<number> | readonly QuaternionLike[] | readonly ArrayLike<number>[],
  times: ArrayLike<number>,
  options?: AngularVelocityOptions,
): Float64Array<ArrayBuffer> {
  const F = "angularVelocities";
  const o = readOptions(F, options, OPTIONS, "frame");
  const name = stringOption(F, o, "frame");
  let frame = 0;
  if (name !== undefined) {
    frame = glue.parse_velocity_frame(name as string);
    if (frame < 0) throw failure(F);
  }
  const q = samplesOf(F, quaternions);
  const t = readNumbers(F, "times", TIMES_EXPECTED, times);
  if (glue.angular_velocities_of(q, t, frame) !== 0) throw failure(F);
  return resultNumbers();
}
