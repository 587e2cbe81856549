// The `Rotation` class: an immutable JS value holding its canonical unit
// quaternion. Every operation is one call into the core with plain numbers,
// the result read back from the scratch area; the per-call operations first
// try the core's formula held in JS (formulas.ts, the same bits), which
// declines wherever the core takes an unusual path (and owns the errors).
import { glue, failure, scratch } from "./wasm.js";
import * as formulas from "./formulas.js";
import * as geometry from "./geometry.js";
import { out } from "./formulas.js";
import { clip, describeInstance, exceptionMessage, isArray, makeError, wrongLength, wrongType } from "./errors.js";
import {
  booleanOption,
  degreesFlag,
  element,
  isArrayOfObjects,
  isNumberArray,
  isPlainObject,
  field,
  lengthOf,
  numberOption,
  property,
  read,
  readFixed,
  readNumber,
  readNumbers,
  readOptions,
  readVector,
  stringOption,
} from "./read.js";
import { layoutCode, orderCode, sequenceCode } from "./names.js";
import * as davenport from "./davenport.js";
import { matrix4Of, rotationFromMatrix4 } from "./matrix4.js";
import type {
  AngleOptions,
  AxisAngle,
  Davenport,
  DavenportAxes,
  DavenportOrder,
  Euler,
  GroupAxis,
  LookAtOptions,
  MatrixLayout,
  MatrixOptions,
  Matrix3,
  Matrix4Options,
  ToMatrix4Options,
  Quaternion,
  QuaternionLike,
  QuaternionOrder,
  RotationGroupName,
  Sequence,
  Vec3,
  Vec3Like,
} from "./types.js";

const QUATERNION_EXPECTED = "an object {w, x, y, z} or an array of 4 numbers";
const MATRIX_EXPECTED = "three rows of 3 numbers or an array of 9 numbers";
const ROTATIONS_EXPECTED = "an array of Rotation objects or of numbers (x,y,z,w per rotation)";
const ORDER = ["order"] as const;
const MATRIX_OPTIONS = ["layout", "orthonormalize", "tolerance"] as const;

/** The last sequence name and its code: an app converts with one sequence, mostly. */
let lastSequence: unknown = "ZYX";
let lastSequenceCode = -1;

/** `sequenceCode`, remembering the last name. */
function sequenceOf(fn: string, sequence: unknown): number {
  if (sequence === lastSequence && lastSequenceCode >= 0) return lastSequenceCode;
  const code = sequenceCode(fn, "sequence", sequence);
  lastSequence = sequence;
  lastSequenceCode = code;
  return code;
}

/** Only this module may call the constructor. */
const KEY: unique symbol = Symbol("Rotation");

let make: (x: number, y: number, z: number, w: number) => Rotation;
let brand: (value: unknown) => value is Rotation;
let parts: (r: Rotation, at: number) => void;
/** The x, y, z, w array a rotation holds (never handed out: a `Rotation` is immutable). */
let held: (r: Rotation) => number[];

/** The rotation the core just wrote to the scratch area. */
export function fromScratch(): Rotation {
  const s = scratch();
  return make(s[0]!, s[1]!, s[2]!, s[3]!);
}

/** The rotation of a formula's new array. */
let fromArray: (q: number[]) => Rotation;

/** A rotation from the canonical x, y, z, w numbers the core wrote (crate use only). */
export function rotationOf(x: number, y: number, z: number, w: number): Rotation {
  return make(x, y, z, w);
}

/** True for a `Rotation` (crate use: classes that hold rotations, which this module does not import). */
export function isRotation(value: unknown): value is Rotation {
  return brand(value);
}

/** The canonical x, y, z, w a rotation holds, to read, never to change (crate use). */
export function quaternionOf(r: Rotation): readonly number[] {
  return held(r);
}

/** `value` as a `Rotation` argument, or the library's TypeError. */
function rotationArgument(fn: string, argument: string, value: unknown): Rotation {
  if (brand(value)) return value;
  throw makeError(false, `${fn}: ${argument} must be a Rotation, got ${describeInstance(value)}`, "wrong-type");
}

function receiver(fn: string, value: unknown): Rotation {
  if (brand(value)) return value;
  throw makeError(false, `${fn}: called on ${describeInstance(value)}, not on a Rotation`, "wrong-type");
}

/** The x, y, z, w numbers of rotations given as `Rotation`s or flat numbers (4 each). */
export function quaternionsOf(fn: string, argument: string, value: unknown): Float64Array {
  if (isArrayOfObjects(fn, argument, value)) {
    const count = lengthOf(fn, argument, value);
    const flat = new Float64Array(4 * count);
    for (let i = 0; i < count; i++) {
      const item = element(fn, argument, value, i);
      if (brand(item)) {
        parts(item, 0);
      } else {
        readRotationLike(fn, `${argument}[${i}]`, item);
      }
      flat.set(read.subarray(0, 4), 4 * i);
    }
    return flat;
  }
  return readNumbers(fn, argument, ROTATIONS_EXPECTED, value);
}

/** An object that is not a `Rotation` but has a `toQuaternionArray()`, read through it. */
function readRotationLike(fn: string, argument: string, item: unknown): void {
  const method = typeof item === "object" && item !== null ? property(fn, argument, item, "toQuaternionArray") : undefined;
  if (typeof method !== "function") {
    throw makeError(false, `${fn}: ${argument} must be a Rotation, got ${describeInstance(item)}`, "wrong-type");
  }
  let q: unknown;
  try {
    q = (method as () => unknown).call(item);
  } catch (exception) {
    throw makeError(false, `${fn}: ${argument} must be a Rotation, got one that cannot be read (${clip(exceptionMessage(exception))})`, "wrong-type");
  }
  readFixed(fn, "quaternion", QUATERNION_EXPECTED, q, 4);
  if (glue.rotation_from_quaternion(read[0]!, read[1]!, read[2]!, read[3]!) !== 0) throw failure(fn);
  const s = scratch();
  read.set(s.subarray(0, 4));
}

/**
 * A 3D rotation: active, right-handed, acting on column vectors (`v' = R v`). An
 * immutable value holding its canonical unit quaternion (Hamilton, `w ≥ 0`); nothing
 * to free. Make one with a static `from…` method; every conversion is exact to a few
 * ulp, including near 0°, 180° and gimbal lock. Its `x`, `y`, `z`, `w` getters let it
 * stand in for a three.js `Quaternion` (`object.quaternion.copy(rotation)`).
 *
 * @example
 * const r = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
 * r.apply([1, 0, 0]); // [0, 1, 0] (to rounding)
 */
export class Rotation {
  // The canonical unit quaternion x, y, z, w: an array of 4 doubles (stored
  // unboxed, which 4 number fields would not be), never handed out.
  readonly #q: number[];

  static {
    make = (x, y, z, w) => {
      const q = formulas.quaternion();
      (q[0] = x), (q[1] = y), (q[2] = z), (q[3] = w);
      return new Rotation(KEY, q);
    };
    brand = (value): value is Rotation => typeof value === "object" && value !== null && #q in value;
    parts = (r, at) => {
      const q = r.#q;
      read[at] = q[0]!;
      read[at + 1] = q[1]!;
      read[at + 2] = q[2]!;
      read[at + 3] = q[3]!;
    };
    held = (r) => r.#q;
    fromArray = (q) => new Rotation(KEY, q);
  }

  /** There is no public constructor: use `Rotation.identity()` or a `Rotation.from…` function. */
  private constructor(key: symbol, q: number[]) {
    if (key !== KEY) {
      throw makeError(
        false,
        "Rotation: there is no constructor; make one with Rotation.identity() or a Rotation.from… function",
        "wrong-type",
      );
    }
    this.#q = q;
  }

  /**
   * The x component of the canonical unit quaternion.
   *
   * @example
   * Rotation.fromAxisAngle([1, 0, 0], Math.PI).x; // 1
   */
  get x(): number {
    return receiver("x", this).#q[0]!;
  }

  /**
   * The y component of the canonical unit quaternion.
   *
   * @example
   * Rotation.fromAxisAngle([0, 1, 0], Math.PI).y; // 1
   */
  get y(): number {
    return receiver("y", this).#q[1]!;
  }

  /**
   * The z component of the canonical unit quaternion.
   *
   * @example
   * Rotation.fromAxisAngle([0, 0, 1], Math.PI).z; // 1
   */
  get z(): number {
    return receiver("z", this).#q[2]!;
  }

  /**
   * The scalar part w of the canonical unit quaternion (`w ≥ 0`).
   *
   * @example
   * Rotation.identity().w; // 1
   */
  get w(): number {
    return receiver("w", this).#q[3]!;
  }

  /**
   * The identity rotation (no rotation at all).
   *
   * @example
   * Rotation.identity().toQuaternion(); // { w: 1, x: 0, y: 0, z: 0 }
   */
  static identity(): Rotation {
    return make(0, 0, 0, 1);
  }

  /**
   * From a quaternion (Hamilton, `ij = k`): an object `{w, x, y, z}` (a three.js
   * `Quaternion` too), or 4 numbers in `order` (default `"xyzw"` as in three.js and
   * gl-matrix; `"wxyz"` is the lecture's `(q0, q)`). Any non-zero quaternion is
   * normalised; `q` and `-q` are the same rotation.
   *
   * @example
   * Rotation.fromQuaternion([0, 0, Math.SQRT1_2, Math.SQRT1_2]); // 90° about z
   * Rotation.fromQuaternion({ w: 1, x: 0, y: 0, z: 0 }, undefined); // the identity
   */
  static fromQuaternion(
    quaternion: QuaternionLike | ArrayLike<number>,
    options?: {
      /**
       * The order of 4 flat numbers: `"xyzw"` (the default) or `"wxyz"`; objects `{w, x, y, z}` need none.
       * @example Rotation.fromQuaternion([1, 0, 0, 0], { order: "wxyz" }); // the identity
       */
      order?: QuaternionOrder;
    },
  ): Rotation {
    const F = "fromQuaternion";
    let order = -1;
    if (options !== undefined) {
      const o = readOptions(F, options, ORDER, "order");
      const name = stringOption(F, o, "order");
      if (name !== undefined) order = orderCode(F, "options.order", name);
    }
    let x: number, y: number, z: number, w: number;
    if (isNumberArray(quaternion)) {
      readFixed(F, "quaternion", QUATERNION_EXPECTED, quaternion, 4);
      if (order === 1) (w = read[0]!), (x = read[1]!), (y = read[2]!), (z = read[3]!);
      else (x = read[0]!), (y = read[1]!), (z = read[2]!), (w = read[3]!);
    } else if (isPlainObject(quaternion)) {
      if (order >= 0) {
        throw makeError(
          false,
          `${F}: option "order" does not apply here: an object {w, x, y, z} names its components; order is for arrays`,
          "inapplicable-option",
        );
      }
      w = field(F, "quaternion", quaternion, "w");
      x = field(F, "quaternion", quaternion, "x");
      y = field(F, "quaternion", quaternion, "y");
      z = field(F, "quaternion", quaternion, "z");
    } else {
      throw wrongType(F, "quaternion", QUATERNION_EXPECTED, quaternion);
    }
    const q = formulas.quaternion();
    (q[0] = x), (q[1] = y), (q[2] = z), (q[3] = w);
    if (formulas.fromQuaternion(q)) return new Rotation(KEY, q);
    if (glue.rotation_from_quaternion(x, y, z, w) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From a rotation matrix (acts on column vectors, `v' = R v`): three rows, or 9
   * numbers in `layout` (`"row-major"` default; `"column-major"` for WebGL, three.js
   * `Matrix3.elements` and gl-matrix). Refused when det ≤ 0 or when `max |RRᵀ − I|`
   * exceeds `tolerance` (default 1e-6), unless `orthonormalize: true` asks for the
   * nearest rotation.
   *
   * @example
   * Rotation.fromMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]); // 90° about z
   */
  static fromMatrix(matrix: Matrix3 | ArrayLike<number> | readonly (readonly number[])[], options?: MatrixOptions): Rotation {
    if (options === undefined && plainRows(matrix, ROWS)) {
      const q = formulas.fromMatrix(ROWS, formulas.DEFAULT_TOLERANCE);
      if (q !== null) return new Rotation(KEY, q);
    }
    return fromMatrixRead(matrix, options);
  }

  /**
   * From a 4×4 affine transform `M = T·R·S` (three.js `Matrix4.compose`, glTF, gl-matrix
   * `mat4.fromRotationTranslationScale`): four rows, or 16 numbers in `layout`
   * (`"row-major"` default; `"column-major"` is three.js `Matrix4.elements` and gl-matrix
   * `mat4`). The translation is ignored and the scale, the column norms of the upper
   * 3×3 part, removed. The normalised columns must be orthogonal within `tolerance`
   * (default 1e-6), else it is a shear (a RangeError) unless `orthonormalize: true`
   * asks for the rotation factor of the polar decomposition of the 3×3 part. Refused
   * (RangeError) as well: a reflection (negative scale, det ≤ 0), a zero column, a
   * non-finite number and a last row other than exactly (0, 0, 0, 1).
   *
   * @example
   * // three.js: Rotation.fromMatrix4(new Matrix4().compose(position, quaternion, scale).elements, { layout: "column-major" })
   * const elements = [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 5, 6, 7, 1]; // column-major: 90° about z, scale 2, translation (5, 6, 7)
   * Rotation.fromMatrix4(elements, { layout: "column-major" }); // 90° about z, scale removed
   * Rotation.fromMatrix4([[0, -2, 0, 5], [2, 0, 0, 6], [0, 0, 2, 7], [0, 0, 0, 1]]); // the same, as rows
   */
  static fromMatrix4(matrix: ArrayLike<number> | readonly (readonly number[])[], options?: Matrix4Options): Rotation {
    rotationFromMatrix4("fromMatrix4", matrix, options);
    return fromScratch();
  }

  /**
   * From an axis (any non-zero length; normalised) and an angle about it (right-hand
   * rule), radians unless `{ degrees: true }`.
   *
   * @example
   * Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true });
   */
  static fromAxisAngle(axis: Vec3Like, angle: number, options?: AngleOptions): Rotation {
    const F = "fromAxisAngle";
    const degrees = degreesFlag(F, options);
    readVector(F, "axis", axis);
    const a = readNumber(F, "angle", angle);
    if (glue.rotation_from_axis_angle(read[0]!, read[1]!, read[2]!, a, degrees) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From a rotation vector `θ·axis` (the exponential map): direction = axis, length =
   * angle, radians unless `{ degrees: true }` (a length in degrees is first reduced
   * exactly modulo 360°, so `[0, 0, 720000.5]` is exactly 0.5° about z).
   *
   * @example
   * Rotation.fromRotationVector([Math.PI / 2, 0, 0]);
   * Rotation.fromRotationVector([0, 0, 1e20], { degrees: true }); // −80° about z
   */
  static fromRotationVector(vector: Vec3Like, options?: AngleOptions): Rotation {
    const F = "fromRotationVector";
    const degrees = degreesFlag(F, options);
    readVector(F, "vector", vector);
    if (glue.rotation_from_rotation_vector(read[0]!, read[1]!, read[2]!, degrees) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From modified Rodrigues parameters (MRP) `p = axis · tan(θ/4)` (scipy's `from_mrp`).
   * Any finite length: `|p| <= 1` is a rotation by at most π (`|p| = 1` a half turn), and
   * the shadow set `−p/|p|²` (`|p| > 1`, huge for tiny rotations) is the same rotation.
   * Accurate to a few ulp near `|p| = 1` and for huge `p`.
   *
   * @example
   * Rotation.fromModifiedRodrigues([0, 0, Math.tan(Math.PI / 8)]).toRotationVector(); // [0, 0, π/2]
   * Rotation.fromModifiedRodrigues([0, 0, -1 / Math.tan(Math.PI / 8)]); // its shadow set: the same rotation
   */
  static fromModifiedRodrigues(p: Vec3Like): Rotation {
    const F = "fromModifiedRodrigues";
    readVector(F, "p", p);
    if (glue.rotation_from_modified_rodrigues(read[0]!, read[1]!, read[2]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From a Rodrigues (Gibbs) vector `g = axis · tan(θ/2)`: the quaternion `(1, g)`
   * normalised. Any finite length (huge `g` is a rotation close to a half turn; a half
   * turn itself has no finite Gibbs vector).
   *
   * @example
   * Rotation.fromRodrigues([1, 0, 0]).toRotationVector(); // [π/2, 0, 0]: tan(45°) about x
   */
  static fromRodrigues(g: Vec3Like): Rotation {
    const F = "fromRodrigues";
    readVector(F, "g", g);
    if (glue.rotation_from_rodrigues(read[0]!, read[1]!, read[2]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From Euler angles in any of the 24 sequences (scipy's convention): upper case
   * intrinsic (`"ZYX"`: `Rz(a)·Ry(b)·Rx(c)`, yaw-pitch-roll), lower case extrinsic
   * (`"xyz"`: about fixed x, then y, then z). Angles in the sequence's order, radians
   * unless `{ degrees: true }`. three.js `new Euler(x, y, z, "ZYX")` is
   * `Rotation.fromEuler("ZYX", [z, y, x])`: three.js lists the angles by axis, this
   * library in the order the sequence names them.
   *
   * @example
   * Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
   */
  static fromEuler(sequence: Sequence, angles: Vec3Like, options?: AngleOptions): Rotation {
    const F = "fromEuler";
    const degrees = options === undefined ? 0 : degreesFlag(F, options);
    const code = sequenceOf(F, sequence);
    readVector(F, "angles", angles);
    const q = formulas.fromEuler(code, read, degrees);
    if (q !== null) return new Rotation(KEY, q);
    if (glue.rotation_from_euler(code, read[0]!, read[1]!, read[2]!, degrees) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From Davenport angles: Euler angles about any three axes (scipy's `from_davenport`).
   * The axes may have any non-zero length (they are normalised); the second must be
   * perpendicular to the first and to the third within 1e-7 rad, the first and third
   * may make any angle. `"intrinsic"`: `R = R(n₀, a)·R(n₁, b)·R(n₂, c)` (each axis
   * moved by the rotations before it); `"extrinsic"`: `R = R(n₂, c)·R(n₁, b)·R(n₀, a)`
   * (fixed axes, `n₀` first). With the coordinate axes this is `fromEuler`
   * (`[z, y, x]` intrinsic is `"ZYX"`). Radians unless `{ degrees: true }`.
   *
   * @example
   * Rotation.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 1]], "extrinsic", [90, 45, 30], { degrees: true });
   */
  static fromDavenport(
    axes: DavenportAxes,
    order: DavenportOrder,
    angles: Vec3Like,
    options?: AngleOptions,
  ): Rotation {
    davenport.fromDavenport("fromDavenport", axes, order, angles, options);
    return fromScratch();
  }

  /**
   * The shortest-arc rotation turning the direction of `from` onto the direction of
   * `to`. Exact even for nearly opposite vectors; for exactly opposite ones it turns
   * 180° about `from × eₖ` (`eₖ` the coordinate axis least aligned with `from`).
   *
   * @example
   * Rotation.between([1, 0, 0], [0, 1, 0]).apply([1, 0, 0]); // [0, 1, 0]
   */
  static between(from: Vec3Like, to: Vec3Like): Rotation {
    const F = "between";
    readVector(F, "from", from, 0);
    readVector(F, "to", to, 3);
    if (glue.rotation_between(read[0]!, read[1]!, read[2]!, read[3]!, read[4]!, read[5]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * The weighted mean rotation (Markley's method: the unit quaternion maximising
   * `Σ wᵢ (q·qᵢ)²`); signs of the quaternions do not matter. `rotations`: an array of
   * `Rotation`s or flat x,y,z,w numbers; `weights` (default all 1) finite, ≥ 0, not all zero.
   *
   * @example
   * Rotation.mean([Rotation.identity(), Rotation.fromRotationVector([0, 0, 0.2])]); // 0.1 rad about z
   * Rotation.mean(new Float64Array([0, 0, 0, 1, 0, 0, 0.1, 0.995]), [2, 1]);
   */
  static mean(rotations: readonly Rotation[] | ArrayLike<number>, weights?: ArrayLike<number>): Rotation {
    const F = "mean";
    const flat = quaternionsOf(F, "rotations", rotations);
    const w = weights === undefined || weights === null ? undefined : readNumbers(F, "weights", "an array of numbers", weights);
    if (glue.rotation_mean(flat, w ?? new Float64Array(0), w === undefined ? 0 : 1) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * A rotation uniformly distributed over SO(3). With a `seed` (a whole number in
   * [0, 2⁵³)) the result is the same on every platform; without one the seed comes
   * from `Math.random()`.
   *
   * @example
   * Rotation.random(42); // always the same rotation
   */
  static random(seed?: number): Rotation {
    const F = "random";
    const s = seed === undefined ? Math.floor(Math.random() * 9007199254740992) : readNumber(F, "seed", seed);
    if (glue.rotation_random(s) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * The rotation that points a body the way `forward` goes: it turns the body's
   * `forwardAxis` (default `"-z"`, the three.js / WebGL camera) onto the direction of
   * `forward`, and its `upAxis` (default `"+y"`) as close as possible to `up` (onto the
   * part of `up` perpendicular to `forward`). Lengths do not matter. For glTF and Unity,
   * whose objects look along `+z`, pass `{ forwardAxis: "+z" }`. The frame is built from
   * cross products and normalised (exact for axis-aligned input), then converted like
   * `fromMatrix`. Throws a `RangeError` when `forward` and `up` are parallel or opposite
   * (the roll is then undefined; the message gives the angle between them) or either is
   * zero, and a `TypeError` for an unknown axis name or two axes along the same letter.
   *
   * @example
   * // A three.js camera at `eye` looking at `target`:
   * const eye = [0, 2, 5], target = [0, 0, 0];
   * const r = Rotation.lookAt([target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]], [0, 1, 0]);
   * r.apply([0, 0, -1]); // [0, -0.371…, -0.928…]: the camera's -z towards the target
   * // three.js: camera.quaternion.copy(r) sets what camera.lookAt(...target) would
   * // A glTF / Unity object (looks along +z):
   * Rotation.lookAt([1, 0, 0], [0, 1, 0], { forwardAxis: "+z" }).apply([0, 0, 1]); // [1, 0, 0]
   */
  static lookAt(forward: Vec3Like, up: Vec3Like, options?: LookAtOptions): Rotation {
    geometry.lookAtInto("lookAt", forward, up, options);
    return fromScratch();
  }

  /**
   * The elements of a finite rotation group, as scipy's `Rotation.create_group`, in
   * scipy's order: `"I"` (60 rotations of the icosahedron), `"O"` (24, the cube), `"T"`
   * (12, the tetrahedron), `` `D${n}` `` (2n: the n turns by 2πk/n about `axis`, then n
   * half turns about axes perpendicular to it), `` `C${n}` `` (n turns by 2πk/n about
   * `axis`); `axis` `"X"`, `"Y"` or `"Z"` (default `"Z"`; ignored by I, O, T). n is a
   * whole number from 1 to 16777216. Components are exact where they are 0, ±½, ±1 and
   * rounded once where irrational (√½, √3/2, (√5 ± 1)/4). An unknown name is a
   * `TypeError`; `"D0"`, `"C1.5"` are `RangeError`s.
   *
   * @example
   * Rotation.rotationGroup("O").length; // 24
   * Rotation.rotationGroup("C4", "X")[1].toAxisAngle(); // { axis: [1, 0, 0], angle: π/2 }
   */
  static rotationGroup(group: RotationGroupName, axis?: GroupAxis): Rotation[] {
    const q = geometry.groupQuaternions("rotationGroup", group, axis);
    const out: Rotation[] = new Array<Rotation>(q.length / 4);
    for (let i = 0; i < out.length; i++) out[i] = make(q[4 * i]!, q[4 * i + 1]!, q[4 * i + 2]!, q[4 * i + 3]!);
    return out;
  }

  /**
   * The canonical unit quaternion `{w, x, y, z}`: `w ≥ 0` (for `w = 0` the first
   * non-zero of x, y, z is positive).
   *
   * @example
   * Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true }).toQuaternion(); // { w: 0.7071…, x: 0, y: 0, z: 0.7071… }
   */
  toQuaternion(): Quaternion {
    const r = receiver("toQuaternion", this);
    return { w: r.#q[3]!, x: r.#q[0]!, y: r.#q[1]!, z: r.#q[2]! };
  }

  /**
   * The canonical unit quaternion as 4 numbers in `order` (`"xyzw"` default, for
   * three.js `Quaternion.fromArray` and gl-matrix; `"wxyz"` for the lecture's `(q0, q)`).
   *
   * @example
   * Rotation.identity().toQuaternionArray("wxyz"); // [1, 0, 0, 0]
   */
  toQuaternionArray(order?: QuaternionOrder): [number, number, number, number] {
    const F = "toQuaternionArray";
    const r = receiver(F, this);
    const code = order === undefined ? 0 : orderCode(F, "order", order);
    return code === 1 ? [r.#q[3]!, r.#q[0]!, r.#q[1]!, r.#q[2]!] : [r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!];
  }

  /**
   * The rotation matrix as three rows (`v' = R v`).
   *
   * @example
   * Rotation.identity().toMatrix(); // [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
   */
  toMatrix(): Matrix3 {
    const r = receiver("toMatrix", this);
    return formulas.toRows(r.#q) as Matrix3;
  }

  /**
   * The rotation matrix as 9 numbers in `layout` (`"row-major"` default;
   * `"column-major"` for three.js `Matrix3.fromArray`, WebGL and gl-matrix).
   *
   * @example
   * Rotation.identity().toMatrixArray("column-major"); // Float64Array [1, 0, 0, 0, 1, 0, 0, 0, 1]
   */
  toMatrixArray(layout?: MatrixLayout): Float64Array<ArrayBuffer> {
    const F = "toMatrixArray";
    const r = receiver(F, this);
    const code = layout === undefined ? 0 : layoutCode(F, "layout", layout);
    formulas.toMatrix(r.#q, code);
    const m = new Float64Array(9);
    for (let k = 0; k < 9; k++) m[k] = out[k]!;
    return m;
  }

  /**
   * The 4×4 transform `T·R` (`v' = R v + t` for `(v, 1)`): the rotation matrix, the
   * `translation` (default 0) in the last column, last row (0, 0, 0, 1); 16 numbers in
   * `layout` (`"row-major"` default; `"column-major"` for three.js `Matrix4.fromArray`,
   * WebGL and gl-matrix `mat4`).
   *
   * @example
   * const r = Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true });
   * r.toMatrix4({ layout: "column-major", translation: [1, 2, 3] }); // three.js: new Matrix4().fromArray(…); gl-matrix mat4
   * Rotation.identity().toMatrix4({ translation: [1, 2, 3] }); // Float64Array [1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]
   */
  toMatrix4(options?: ToMatrix4Options): Float64Array<ArrayBuffer> {
    const F = "toMatrix4";
    return matrix4Of(F, held(receiver(F, this)), options);
  }

  /**
   * Axis and angle: the angle in [0, π] (or [0, 180] with `{ degrees: true }`); at
   * exactly π the axis has its first non-zero component positive; at 0 the axis is [1, 0, 0].
   *
   * @example
   * Rotation.fromRotationVector([0, 0, 1]).toAxisAngle(); // { axis: [0, 0, 1], angle: 1 }
   */
  toAxisAngle(options?: AngleOptions): AxisAngle {
    const F = "toAxisAngle";
    const r = receiver(F, this);
    glue.rotation_to_axis_angle(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!, degreesFlag(F, options));
    const s = scratch();
    return { axis: [s[0]!, s[1]!, s[2]!], angle: s[3]! };
  }

  /**
   * The rotation vector `θ·axis` (the logarithm map), θ in [0, π]; radians unless
   * `{ degrees: true }`.
   *
   * @example
   * Rotation.fromAxisAngle([0, 1, 0], 0.5).toRotationVector(); // [0, 0.5, 0]
   */
  toRotationVector(options?: AngleOptions): Vec3 {
    const F = "toRotationVector";
    const r = receiver(F, this);
    glue.rotation_to_rotation_vector(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!, degreesFlag(F, options));
    const s = scratch();
    return [s[0]!, s[1]!, s[2]!];
  }

  /**
   * The modified Rodrigues parameters (MRP) `p = axis · tan(θ/4)`, the set with
   * `|p| <= 1` (scipy's `as_mrp`): `v / (1 + w)` of the canonical quaternion. At exactly a
   * half turn `|p| = 1`.
   *
   * @example
   * Rotation.fromRotationVector([0, 0, Math.PI / 2]).toModifiedRodrigues(); // [0, 0, 0.41421356…] (tan(π/8))
   */
  toModifiedRodrigues(): Vec3 {
    const F = "toModifiedRodrigues";
    const r = receiver(F, this);
    glue.rotation_to_modified_rodrigues(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!);
    const s = scratch();
    return [s[0]!, s[1]!, s[2]!];
  }

  /**
   * The Rodrigues (Gibbs) vector `g = axis · tan(θ/2)` (`v / w` of the canonical
   * quaternion). A half turn has none: a `RangeError` (code `"half-turn"`), also for a
   * rotation so close to a half turn that `g` would overflow; use `toModifiedRodrigues`
   * or `toRotationVector` there.
   *
   * @example
   * Rotation.fromRotationVector([0, 0, Math.PI / 2]).toRodrigues(); // [0, 0, 1] (tan(45°))
   */
  toRodrigues(): Vec3 {
    const F = "toRodrigues";
    const r = receiver(F, this);
    if (glue.rotation_to_rodrigues(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!) !== 0) throw failure(F);
    const s = scratch();
    return [s[0]!, s[1]!, s[2]!];
  }

  /**
   * Euler angles in a sequence (`"ZYX"`, `"zyz"`, any of 24), in the sequence's order.
   * First and third angle in [−π, π], the middle in [−π/2, π/2] (Tait-Bryan) or [0, π]
   * (proper). `gimbalLock` is true within 4ε of the singular middle angle; the third
   * angle is then exactly 0 and the first carries the rotation. `lockDistance` is how
   * far the middle angle is from the nearest singular value (0 to π/2, or degrees).
   * For three.js: `toEuler("ZYX")` gives `[z, y, x]` of `new Euler(x, y, z, "ZYX")`.
   *
   * @example
   * Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true }).toEuler("ZYX").gimbalLock; // true
   */
  toEuler(sequence: Sequence, options?: AngleOptions): Euler {
    const F = "toEuler";
    const r = receiver(F, this);
    const degrees = options === undefined ? 0 : degreesFlag(F, options);
    const code = sequenceOf(F, sequence);
    formulas.toEuler(r.#q, code, degrees);
    return { sequence, angles: [out[0]!, out[1]!, out[2]!], gimbalLock: out[3] === 1, lockDistance: out[4]! };
  }

  /**
   * The other Euler angle triple of the same rotation. Away from gimbal lock every
   * rotation has two triples with the first and third angles in [−π, π]; `toEuler`
   * gives one, this the other: the first and third a half turn away, the middle
   * `±π − b` (Tait-Bryan) or `−b` (proper). `null` at gimbal lock (`toEuler`'s
   * `gimbalLock`), where infinitely many triples give the rotation.
   *
   * @example
   * Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true })
   *   .toEulerAlternative("ZYX", { degrees: true }); // [-150, 160, -170] (to rounding)
   */
  toEulerAlternative(sequence: Sequence, options?: AngleOptions): Vec3 | null {
    const F = "toEulerAlternative";
    const r = receiver(F, this);
    const degrees = options === undefined ? 0 : degreesFlag(F, options);
    const code = sequenceOf(F, sequence);
    glue.rotation_to_euler_alternative(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!, code, degrees);
    const s = scratch();
    return s[3] === 1 ? null : [s[0]!, s[1]!, s[2]!];
  }

  /**
   * Davenport angles about three axes (scipy's `as_davenport`), in the order given:
   * axes and order as in `fromDavenport`. The first and third angles lie in [−π, π];
   * the middle one in [−λ, π − λ] when λ ≥ 0 and in [−(π − |λ|), |λ|] when λ < 0 (the
   * ranges scipy 1.17 returns), λ being the angle from the first to the third axis of
   * the extrinsic form, signed about the second (`atan2(n₂·(n₀×n₁), n₂·n₀)` for
   * `"extrinsic"`, `n₀` and `n₂` swapped for `"intrinsic"`). `gimbalLock` is true within
   * 4ε of an end of that range (as `toEuler`): the third angle is then exactly 0 and the
   * first carries the rotation. With the coordinate axes these are `toEuler`'s angles.
   *
   * @example
   * Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true })
   *   .toDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], "intrinsic", { degrees: true }).angles; // [30, 20, 10]
   */
  toDavenport(axes: DavenportAxes, order: DavenportOrder, options?: AngleOptions): Davenport {
    const F = "toDavenport";
    const r = receiver(F, this);
    return davenport.toDavenport(F, r.#q, axes, order, options);
  }

  /**
   * `this · other`: `other` acts first, then `this` (like `R1 R2`).
   *
   * @example
   * const a = Rotation.fromRotationVector([0.3, 0, 0]), b = Rotation.fromRotationVector([0, 0.2, 0]);
   * a.compose(b).apply([1, 2, 3]); // a.apply(b.apply([1, 2, 3]))
   */
  compose(other: Rotation): Rotation {
    const F = "compose";
    const a = receiver(F, this), b = rotationArgument(F, "other", other);
    const q = formulas.compose(a.#q, b.#q);
    return q !== null ? new Rotation(KEY, q) : corePair(glue.rotation_compose, a.#q, b.#q);
  }

  /**
   * The inverse rotation (transposed matrix, conjugate quaternion).
   *
   * @example
   * const r = Rotation.random(1);
   * r.compose(r.inverse()).equals(Rotation.identity()); // true
   */
  inverse(): Rotation {
    const r = receiver("inverse", this);
    const q = formulas.inverse(r.#q);
    return q !== null ? new Rotation(KEY, q) : coreInverse(r.#q);
  }

  /**
   * Rotates a vector: `R v`. The vector is 3 numbers or an object `{x, y, z}` (a
   * three.js `Vector3`); the result is an array `[x, y, z]`.
   *
   * @example
   * Rotation.fromQuaternion({ w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 }).apply([1, 0, 0]); // [0, 0, -1]
   */
  apply(vector: Vec3Like): Vec3 {
    const F = "apply";
    const r = receiver(F, this);
    readVector(F, "vector", vector);
    const v = formulas.apply(r.#q, read);
    return v !== null ? (v as Vec3) : coreApply(F, r.#q);
  }

  /**
   * `this⁻¹ · other`: the rotation from `this` to `other` in `this`'s frame (the
   * lecture's `¹R₂ = ᴮR₁ᵀ ᴮR₂`).
   *
   * @example
   * const r1 = Rotation.fromRotationVector([Math.PI / 2, 0, 0]), r2 = Rotation.fromRotationVector([0, Math.PI / 2, 0]);
   * r1.difference(r2).toAxisAngle({ degrees: true }).angle; // 120
   */
  difference(other: Rotation): Rotation {
    const F = "difference";
    const a = receiver(F, this), b = rotationArgument(F, "other", other);
    const q = formulas.difference(a.#q, b.#q);
    return q !== null ? new Rotation(KEY, q) : corePair(glue.rotation_difference, a.#q, b.#q);
  }

  /**
   * The geodesic angle between two rotations, in [0, π] (or degrees), exact near 0 and π.
   *
   * @example
   * Rotation.fromRotationVector([0, 0, 179], { degrees: true })
   *   .angleTo(Rotation.fromRotationVector([0, 0, -179], { degrees: true }), { degrees: true }); // 2
   */
  angleTo(other: Rotation, options?: AngleOptions): number {
    const F = "angleTo";
    const a = receiver(F, this), b = rotationArgument(F, "other", other);
    const degrees = options === undefined ? 0 : degreesFlag(F, options);
    if (formulas.angleTo(a.#q, b.#q, degrees)) return out[0]!;
    return coreAngle(a.#q, b.#q, degrees);
  }

  /**
   * Spherical linear interpolation along the shortest path: `t = 0` gives `this`,
   * `t = 1` gives `other`, constant angular speed; `t` outside [0, 1] extrapolates.
   *
   * @example
   * Rotation.identity().slerp(Rotation.fromRotationVector([0, 0, 1]), 0.5).toRotationVector(); // [0, 0, 0.5]
   */
  slerp(other: Rotation, t: number): Rotation {
    // The common case first (formulas.slerp), with interpolate's checks in its order.
    if (brand(this) && brand(other) && typeof t === "number") {
      const q = formulas.slerp(this.#q, other.#q, t);
      if (q !== null) return new Rotation(KEY, q);
    }
    return interpolate("slerp", this, other, t, 0);
  }

  /**
   * Slerp along the longer arc (the other way round). For rotations exactly 180° apart
   * it takes the arc `slerp` does not; between equal rotations it throws a
   * `RangeError` (the long way has no direction).
   *
   * @example
   * Rotation.identity().slerpLong(Rotation.fromRotationVector([0, 0, 0.5]), 0.5); // 180° − 0.25 rad about −z
   */
  slerpLong(other: Rotation, t: number): Rotation {
    return interpolate("slerpLong", this, other, t, 1);
  }

  /**
   * Normalised linear interpolation of the quaternions (shortest path): on the same
   * arc as `slerp` and cheaper, but not constant-speed.
   *
   * @example
   * const a = Rotation.identity(), b = Rotation.fromRotationVector([0, 0, 1]);
   * a.nlerp(b, 0.5); // the same midpoint as a.slerp(b, 0.5)
   */
  nlerp(other: Rotation, t: number): Rotation {
    return interpolate("nlerp", this, other, t, 2);
  }

  /**
   * The fractional power `Rᵗ`: the same axis, `exponent` times the angle (the angle
   * taken in [0, π]); `pow(-1)` is the inverse.
   *
   * @example
   * Rotation.fromRotationVector([0, 0.6, 0]).pow(0.5).toRotationVector(); // [0, 0.3, 0]
   */
  pow(exponent: number): Rotation {
    const F = "pow";
    const r = receiver(F, this);
    const e = readNumber(F, "exponent", exponent);
    if (glue.rotation_pow(r.#q[0]!, r.#q[1]!, r.#q[2]!, r.#q[3]!, e) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * Splits this rotation into `swing · twist` (so `r = swing.compose(twist)`): `twist`
   * turns about `axis` (any non-zero length) and acts first, `swing` turns about an axis
   * perpendicular to `axis`. `twistAngle` is the twist's angle about `axis` as given, in
   * (−π, π] with the right-hand rule (a half twist is +π). When the rotation's axis is
   * perpendicular to `axis` the twist is exactly the identity (`twistAngle` 0) — that
   * includes a half turn about a perpendicular axis, where no twist direction exists —
   * and for a rotation about `axis` itself the swing is the identity (exactly so for a
   * coordinate axis, to rounding otherwise). Throws a `RangeError` for a zero or
   * non-finite `axis`. Use it to limit a joint's roll, or to split a head turn into
   * looking around and tilting.
   *
   * @example
   * const r = Rotation.fromEuler("ZYX", [40, 20, 0], { degrees: true });
   * const { swing, twist, twistAngle } = r.swingTwist([0, 0, 1]);
   * swing.compose(twist).equals(r); // true; twist is about z, swing about an axis in the xy-plane
   */
  swingTwist(axis: Vec3Like): {
    /**
     * The rotation about an axis perpendicular to `axis` (acts second).
     * @example Rotation.fromRotationVector([0.3, 0, 0]).swingTwist([0, 0, 1]).swing; // the rotation itself
     */
    swing: Rotation;
    /**
     * The rotation about `axis` (acts first).
     * @example Rotation.fromRotationVector([0, 0, 0.3]).swingTwist([0, 0, 1]).twist; // the rotation itself
     */
    twist: Rotation;
    /**
     * The twist's angle about `axis` as given, in (−π, π] radians.
     * @example Rotation.fromRotationVector([0, 0, 0.3]).swingTwist([0, 0, -1]).twistAngle; // -0.3
     */
    twistAngle: number;
  } {
    const F = "swingTwist";
    const r = receiver(F, this);
    const s = geometry.swingTwistInto(F, r.#q, axis);
    return { swing: make(s[0]!, s[1]!, s[2]!, s[3]!), twist: make(s[4]!, s[5]!, s[6]!, s[7]!), twistAngle: s[8]! };
  }

  /**
   * scipy's `reduce`: the rotation of smallest angle among `left[i] · this · right[j]`,
   * for instance this rotation's representative modulo a crystal's symmetry
   * (`Rotation.rotationGroup("O")`). `left` and `right` are arrays of `Rotation`s (or
   * flat x,y,z,w numbers); a side left out is the identity alone. Ties — angles within
   * 4ε (8.9e-16 rad) of the smallest — go to the first candidate, `i` slowest, then `j`
   * (scipy's `argmax` takes the first too, but decides by the last bit of its rounding).
   *
   * @example
   * const cube = Rotation.rotationGroup("O");
   * Rotation.fromAxisAngle([0, 0, 1], 100, { degrees: true }).reduce(cube).toAxisAngle({ degrees: true }).angle; // ≈ 10
   */
  reduce(left?: readonly Rotation[] | ArrayLike<number>, right?: readonly Rotation[] | ArrayLike<number>): Rotation {
    const F = "reduce";
    const r = receiver(F, this);
    const l = left === undefined || left === null ? undefined : quaternionsOf(F, "left", left);
    const q = right === undefined || right === null ? undefined : quaternionsOf(F, "right", right);
    geometry.reduceInto(F, r.#q, l, q);
    return fromScratch();
  }

  /**
   * True when the geodesic angle between the two is at most `tolerance` radians
   * (default 1e-12); `q` and `-q` are equal.
   *
   * @example
   * Rotation.fromQuaternion([0, 0, 0, 1]).equals(Rotation.fromQuaternion([0, 0, 0, -1])); // true
   */
  equals(other: Rotation, tolerance?: number): boolean {
    const F = "equals";
    const a = receiver(F, this), b = rotationArgument(F, "other", other);
    const t = tolerance === undefined ? undefined : readNumber(F, "tolerance", tolerance);
    const result = glue.rotation_equals(a.#q[0]!, a.#q[1]!, a.#q[2]!, a.#q[3]!, b.#q[0]!, b.#q[1]!, b.#q[2]!, b.#q[3]!, t);
    if (result === 2) throw failure(F);
    return result === 1;
  }

  /**
   * The canonical quaternion `{w, x, y, z}`, so `JSON.stringify(rotation)` works.
   *
   * @example
   * JSON.stringify(Rotation.identity()); // '{"w":1,"x":0,"y":0,"z":0}'
   */
  toJSON(): Quaternion {
    const r = receiver("toJSON", this);
    return { w: r.#q[3]!, x: r.#q[0]!, y: r.#q[1]!, z: r.#q[2]! };
  }

  /**
   * A readable form of the canonical quaternion.
   *
   * @example
   * String(Rotation.identity()); // "Rotation(w=1, x=0, y=0, z=0)"
   */
  toString(): string {
    const r = receiver("toString", this);
    return `Rotation(w=${String(r.#q[3]!)}, x=${String(r.#q[0]!)}, y=${String(r.#q[1]!)}, z=${String(r.#q[2]!)})`;
  }

  /**
   * Does nothing: a `Rotation` is a plain JS value that owns no wasm memory. Kept so
   * that code written for earlier versions, which had to free rotations, still runs.
   *
   * @example
   * Rotation.identity().free(); // no effect
   */
  free(): void {
    receiver("free", this);
  }

  /**
   * Does nothing, like `free()`: `using r = Rotation.identity()` is allowed and needless.
   *
   * @example
   * Rotation.identity()[Symbol.dispose](); // no effect
   */
  [Symbol.dispose](): void {
    receiver("free", this);
  }
}

/** `Rotation.fromMatrix` with every check and option, and the core's path. */
function fromMatrixRead(matrix: unknown, options: MatrixOptions | undefined): Rotation {
  const F = "fromMatrix";
  let orthonormalize = 0, tolerance: number | undefined, layout = -1;
  if (options !== undefined) {
    const o = readOptions(F, options, MATRIX_OPTIONS, "layout, orthonormalize, tolerance");
    orthonormalize = booleanOption(F, o, "orthonormalize") === true ? 1 : 0;
    tolerance = numberOption(F, o, "tolerance");
    const layoutName = stringOption(F, o, "layout");
    if (layoutName !== undefined) layout = layoutCode(F, "options.layout", layoutName);
  }
  if (layout < 0 && plainRows(matrix, read)) {
    // three rows of three numbers, read
  } else if (isArrayOfObjects(F, "matrix", matrix)) {
    if (layout >= 0) {
      throw makeError(
        false,
        `${F}: option "layout" does not apply here: a nested matrix is always three rows; layout is for 9 flat numbers`,
        "inapplicable-option",
      );
    }
    readRows(F, "matrix", matrix);
  } else {
    readFixed(F, "matrix", MATRIX_EXPECTED, matrix, 9);
    if (layout === 1) transposeRead();
  }
  for (let k = 0; k < 9; k++) ROWS[k] = read[k]!;
  const q = formulas.fromMatrix(ROWS, tolerance ?? formulas.DEFAULT_TOLERANCE);
  if (q !== null) return fromArray(q);
  const status = glue.rotation_from_matrix(
    read[0]!, read[1]!, read[2]!, read[3]!, read[4]!, read[5]!, read[6]!, read[7]!, read[8]!,
    orthonormalize,
    tolerance,
  );
  if (status !== 0) throw failure(F);
  return fromScratch();
}

// The core's paths of the per-call methods, out of line: the methods stay small
// enough for V8 to inline them with their formula.

/** `a · b` or `a⁻¹ · b` by the core. */
function corePair(
  op: (ax: number, ay: number, az: number, aw: number, bx: number, by: number, bz: number, bw: number) => void,
  a: number[],
  b: number[],
): Rotation {
  op(a[0]!, a[1]!, a[2]!, a[3]!, b[0]!, b[1]!, b[2]!, b[3]!);
  return fromScratch();
}

/** The inverse by the core. */
function coreInverse(a: number[]): Rotation {
  glue.rotation_inverse(a[0]!, a[1]!, a[2]!, a[3]!);
  return fromScratch();
}

/** `R v` by the core, v in read[0…3] (its error for a bad vector). */
function coreApply(fn: string, a: number[]): Vec3 {
  if (glue.rotation_apply(a[0]!, a[1]!, a[2]!, a[3]!, read[0]!, read[1]!, read[2]!) !== 0) throw failure(fn);
  const s = scratch();
  return [s[0]!, s[1]!, s[2]!];
}

/** The core's angle between two held quaternions. */
function coreAngle(a: number[], b: number[], degrees: number): number {
  return glue.rotation_angle_to(a[0]!, a[1]!, a[2]!, a[3]!, b[0]!, b[1]!, b[2]!, b[3]!, degrees);
}

/** Slerp, slerpLong and nlerp: one core call, `path` 0, 1 or 2. */
function interpolate(fn: string, self: unknown, other: unknown, t: unknown, path: number): Rotation {
  const a = receiver(fn, self), b = rotationArgument(fn, "other", other);
  const time = readNumber(fn, "t", t);
  if (path === 0) {
    const q = formulas.slerp(held(a), held(b), time);
    if (q !== null) return fromArray(q);
  }
  parts(a, 0);
  parts(b, 4);
  const status = glue.rotation_interpolate(read[0]!, read[1]!, read[2]!, read[3]!, read[4]!, read[5]!, read[6]!, read[7]!, time, path);
  if (status !== 0) throw failure(fn);
  return fromScratch();
}

/** The common matrix argument's 9 numbers, rows (an array of doubles, not a typed array). */
const ROWS: number[] = [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5];

/** Three rows of three numbers into `read[0…9]`. */
function readRows(fn: string, argument: string, value: unknown[]): void {
  const rows = lengthOf(fn, argument, value);
  if (rows !== 3) throw wrongLength(fn, argument, 3, rows, "row");
  for (let r = 0; r < 3; r++) {
    const row = element(fn, argument, value, r);
    if (!isNumberArray(row)) throw wrongType(fn, `${argument}[${r}]`, "an array of 3 numbers", row);
    if (lengthOf(fn, argument, row, r) !== 3) throw wrongType(fn, `${argument}[${r}]`, "a row of 3 numbers", row);
    readFixed(fn, argument, "an array of 3 numbers", row, 3, 3 * r, r);
  }
}

/**
 * The common case of a matrix argument: three plain arrays of three numbers,
 * read into `target[0…9]`. False for anything else (and for a Proxy that
 * throws), which the full readers then read with their checks and messages.
 */
function plainRows(value: unknown, target: { [k: number]: number }): boolean {
  if (!isArray(value)) return false;
  try {
    if (value.length !== 3) return false;
    for (let r = 0; r < 3; r++) {
      const row: unknown = value[r];
      if (!isArray(row) || row.length !== 3) return false;
      const a: unknown = row[0], b: unknown = row[1], c: unknown = row[2];
      if (typeof a !== "number" || typeof b !== "number" || typeof c !== "number") return false;
      target[3 * r] = a;
      target[3 * r + 1] = b;
      target[3 * r + 2] = c;
    }
    return true;
  } catch {
    return false;
  }
}

/** `read[0…9]` from column-major to row-major order. */
function transposeRead(): void {
  let t = read[1]!;
  read[1] = read[3]!;
  read[3] = t;
  t = read[2]!;
  read[2] = read[6]!;
  read[6] = t;
  t = read[5]!;
  read[5] = read[7]!;
  read[7] = t;
}
