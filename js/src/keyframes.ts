// Keyframe interpolation: `Slerp` (piecewise slerp) and `RotationSpline` (C²).
// The keys live in the core behind a handle each object owns; it goes back
// when the object is collected, or at once with `free()`.
import { glue, failure, resultNumbers, scratch } from "./wasm.js";
import { describeInstance, makeError } from "./errors.js";
import { readNumber, readNumbers } from "./read.js";
import { fromScratch, quaternionsOf, type Rotation } from "./rotation.js";
import type { Vec3 } from "./types.js";

const TIMES_EXPECTED = "a Float64Array or an array of numbers";

interface Track {
  at(t: number): number;
  sample(times: Float64Array): number;
  free(): void;
}

/** The live track of `self`, or the library's TypeError. */
function trackOf<T extends Track>(self: unknown, klass: string, fn: string, tracks: WeakMap<object, T | null>): T {
  const track = typeof self === "object" && self !== null ? tracks.get(self) : undefined;
  if (track === undefined) throw makeError(false, `${fn}: called on ${describeInstance(self)}, not on a ${klass}`, "wrong-type");
  if (track === null) throw makeError(false, `${fn}: this ${klass} was freed; use it only before calling free()`, "freed");
  return track;
}

function at(track: Track, fn: string, t: unknown): Rotation {
  const time = readNumber(fn, "t", t);
  if (track.at(time) !== 0) throw failure(fn);
  return fromScratch();
}

function sample(track: Track, fn: string, times: unknown): Float64Array<ArrayBuffer> {
  const values = readNumbers(fn, "times", TIMES_EXPECTED, times);
  if (track.sample(values) !== 0) throw failure(fn);
  return resultNumbers();
}

function release<T extends Track>(self: object, klass: string, tracks: WeakMap<object, T | null>): void {
  const track = tracks.get(self);
  if (track === undefined) throw makeError(false, `${klass}.free: called on something that is not a ${klass}`, "wrong-type");
  if (track === null) return;
  tracks.set(self, null);
  track.free();
}

const slerps = new WeakMap<object, glue.SlerpTrack | null>();

/**
 * Piecewise slerp through keyframes at strictly increasing times, like scipy's
 * `Slerp`. Times outside the keys throw a `RangeError` (as scipy raises).
 *
 * @example
 * const s = new Slerp([0, 1], [0, 0, 0, 1,  0, 0, 1, 0]); // x,y,z,w per key
 * s.at(0.5).toAxisAngle({ degrees: true }).angle; // 90
 */
export class Slerp {
  /**
   * Keyframes: `times` (at least 2, strictly increasing) and one x,y,z,w quaternion
   * per time, flat (4 numbers per key), or an array of `Rotation`s.
   *
   * @example
   * new Slerp([0, 2], [0, 0, 0, 1, 1, 0, 0, 0]);
   */
  constructor(times: ArrayLike<number>, quaternions: ArrayLike<number> | readonly Rotation[]) {
    const F = "Slerp";
    const t = readNumbers(F, "times", "an array of numbers", times);
    const q = quaternionsOf(F, "quaternions", quaternions);
    const track = glue.SlerpTrack.create(t, q);
    if (track === undefined) throw failure(F);
    slerps.set(this, track);
  }

  /**
   * The rotation at time `t` (within the key times).
   *
   * @example
   * new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).at(0.25); // 45° about z
   */
  at(t: number): Rotation {
    return at(trackOf(this, "Slerp", "Slerp.at", slerps), "Slerp.at", t);
  }

  /**
   * The rotations at many times, as x,y,z,w quaternions (4 numbers per time).
   *
   * @example
   * new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).sample(new Float64Array([0, 0.5, 1])); // Float64Array of 12
   */
  sample(times: Float64Array | ArrayLike<number>): Float64Array<ArrayBuffer> {
    return sample(trackOf(this, "Slerp", "Slerp.sample", slerps), "Slerp.sample", times);
  }

  /**
   * Gives the keys' wasm memory back now (otherwise that happens when the object is
   * collected). Calling it again does nothing; any other use afterwards throws.
   *
   * @example
   * new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).free();
   */
  free(): void {
    release(this, "Slerp", slerps);
  }

  /**
   * The same as `free()`, for `using s = new Slerp(…)`.
   *
   * @example
   * { using s = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]); s.at(0.5); }
   */
  [Symbol.dispose](): void {
    release(this, "Slerp", slerps);
  }
}

const splines = new WeakMap<object, glue.SplineTrack | null>();

function vector(fn: string, status: number): Vec3 {
  if (status !== 0) throw failure(fn);
  const s = scratch();
  return [s[0]!, s[1]!, s[2]!];
}

/**
 * A rotation spline through keyframes with continuous angular velocity and
 * acceleration (C², like scipy's `RotationSpline`; natural: zero angular acceleration
 * at both ends). Times outside the keys throw a `RangeError`.
 *
 * @example
 * const spline = new RotationSpline([0, 1, 3], [Rotation.identity(), Rotation.fromRotationVector([0, 0, 1]), Rotation.fromRotationVector([1, 0, 0])]);
 * spline.at(0.5); spline.angularVelocity(0.5); // rad per time unit, world frame
 */
export class RotationSpline {
  /**
   * Keyframes: `times` (at least 2, strictly increasing) and one rotation per time, as
   * `Rotation` objects or flat x,y,z,w numbers.
   *
   * @example
   * new RotationSpline([0, 1, 2], new Float64Array([0, 0, 0, 1, 0, 0, 0.5, 0.866, 0, 0.5, 0, 0.866]));
   */
  constructor(times: ArrayLike<number>, rotations: readonly Rotation[] | ArrayLike<number>) {
    const F = "RotationSpline";
    const t = readNumbers(F, "times", "an array of numbers", times);
    const q = quaternionsOf(F, "rotations", rotations);
    const track = glue.SplineTrack.create(t, q);
    if (track === undefined) throw failure(F);
    splines.set(this, track);
  }

  /**
   * The rotation at time `t` (within the key times).
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).at(0.25);
   */
  at(t: number): Rotation {
    return at(trackOf(this, "RotationSpline", "RotationSpline.at", splines), "RotationSpline.at", t);
  }

  /**
   * The rotations at many times, as x,y,z,w quaternions (4 numbers per time).
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).sample(new Float64Array([0, 0.5, 1])); // Float64Array of 12
   */
  sample(times: Float64Array | ArrayLike<number>): Float64Array<ArrayBuffer> {
    return sample(trackOf(this, "RotationSpline", "RotationSpline.sample", splines), "RotationSpline.sample", times);
  }

  /**
   * The angular velocity at time `t`, world frame (`Ṙ Rᵀ = [ω]×`), in radians per time unit.
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).angularVelocity(0.5); // [wx, wy, wz]
   */
  angularVelocity(t: number): Vec3 {
    const F = "RotationSpline.angularVelocity";
    const track = trackOf(this, "RotationSpline", F, splines);
    return vector(F, track.angular_velocity(readNumber(F, "t", t)));
  }

  /**
   * The angular velocities at many times (3 numbers per time), world frame.
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).angularVelocities(new Float64Array([0, 0.5, 1])); // Float64Array of 9
   */
  angularVelocities(times: Float64Array | ArrayLike<number>): Float64Array<ArrayBuffer> {
    const F = "RotationSpline.angularVelocities";
    const track = trackOf(this, "RotationSpline", F, splines);
    const values = readNumbers(F, "times", TIMES_EXPECTED, times);
    if (track.angular_velocities(values) !== 0) throw failure(F);
    return resultNumbers();
  }

  /**
   * The angular acceleration at time `t`, world frame, in radians per time unit squared.
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).angularAcceleration(0); // [0, 0, 0]: the spline is natural
   */
  angularAcceleration(t: number): Vec3 {
    const F = "RotationSpline.angularAcceleration";
    const track = trackOf(this, "RotationSpline", F, splines);
    return vector(F, track.angular_acceleration(readNumber(F, "t", t)));
  }

  /**
   * Gives the spline's wasm memory back now (otherwise that happens when the object is
   * collected). Calling it again does nothing; any other use afterwards throws.
   *
   * @example
   * new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]).free();
   */
  free(): void {
    release(this, "RotationSpline", splines);
  }

  /**
   * The same as `free()`, for `using spline = new RotationSpline(…)`.
   *
   * @example
   * { using spline = new RotationSpline([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]); spline.at(0.5); }
   */
  [Symbol.dispose](): void {
    release(this, "RotationSpline", splines);
  }
}
