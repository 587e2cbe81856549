// The `RigidTransform` class: an immutable JS value holding a rotation (its
// canonical unit quaternion, as a `Rotation`) and a translation. Every
// operation is one call into the core with plain numbers (src/ffi/rigid.rs),
// the result read back from the scratch area: x, y, z, w, tx, ty, tz for a
// transform. This module checks the shapes of JS arguments and builds JS
// values; it computes nothing itself. (rotation.ts does not import it.)
import { glue, failure, scratch } from "./wasm.js";
import { describeInstance, makeError } from "./errors.js";
import { read, readFixed, readNumber, readOptions, readVector, numberOption, stringOption } from "./read.js";
import { layoutCode, orderCode } from "./names.js";
import { readMatrix4 } from "./matrix4.js";
import { Rotation, isRotation, quaternionOf, rotationOf } from "./rotation.js";
import type { Matrix4Options, MatrixLayout, Quaternion, QuaternionOrder, Vec3, Vec3Like } from "./types.js";

/**
 * The option of `RigidTransform.toMatrix4`: the order of the 16 numbers.
 *
 * @example
 * RigidTransform.fromTranslation([1, 2, 3]).toMatrix4({ layout: "column-major" }); // three.js Matrix4.fromArray, gl-matrix mat4
 */
export type Matrix4LayoutOptions = {
  /** `"row-major"` (the default) or `"column-major"` (three.js `Matrix4.elements`, gl-matrix `mat4`, WebGL). @example ({ layout: "column-major" }) */
  layout?: MatrixLayout;
};

/**
 * The option of `RigidTransform.fromDualQuaternion` and `toDualQuaternion`: the
 * order of each 4-number part.
 *
 * @example
 * RigidTransform.identity().toDualQuaternion({ order: "wxyz" }); // Float64Array [1, 0, 0, 0, 0, 0, 0, 0]
 */
export type DualQuaternionOptions = {
  /** `"xyzw"` (the default: gl-matrix `quat2`'s layout) or `"wxyz"`. @example ({ order: "wxyz" }) */
  order?: QuaternionOrder;
};

/**
 * The tolerances of `RigidTransform.equals`.
 *
 * @example
 * const a = RigidTransform.identity(), b = RigidTransform.fromTranslation([0, 0, 1e-9]);
 * a.equals(b, { rotationTolerance: 1e-9, translationTolerance: 1e-6 }); // true
 */
export type RigidEqualsOptions = {
  /** The largest geodesic angle between the rotations, in radians (default 1e-12). @example ({ rotationTolerance: 1e-9 }) */
  rotationTolerance?: number;
  /** The largest distance between the translations, in their units (default 1e-12). @example ({ translationTolerance: 1e-6 }) */
  translationTolerance?: number;
};

/**
 * The JSON form of a `RigidTransform`: the translation and the canonical quaternion.
 *
 * @example
 * JSON.stringify(RigidTransform.fromTranslation([1, 2, 3])); // '{"translation":[1,2,3],"rotation":{"w":1,"x":0,"y":0,"z":0}}'
 */
export type RigidTransformJSON = {
  /** Where the origin goes: `t`. @example [1, 2, 3] */
  translation: Vec3;
  /** The rotation's canonical unit quaternion (`w ≥ 0`). @example ({ w: 1, x: 0, y: 0, z: 0 }) */
  rotation: Quaternion;
};

/**
 * The parts of a `RigidTransform`, as `toComponents` gives them and `fromComponents` takes them.
 *
 * @example
 * const { translation, rotation } = RigidTransform.fromTranslation([1, 2, 3]).toComponents();
 */
export type RigidComponents = {
  /** Where the origin goes: `t`. @example [1, 2, 3] */
  translation: Vec3;
  /** The rotation `R`, which acts first. @example Rotation.identity() */
  rotation: Rotation;
};

const DUAL_QUATERNION_EXPECTED = "an array of 8 numbers (the real part, then the dual part)";
const EXP_COORDS_EXPECTED = "an array of 6 numbers (the rotation vector, then the translation part)";
const ORDER = ["order"] as const;
const LAYOUT = ["layout"] as const;
const TOLERANCES = ["rotationTolerance", "translationTolerance"] as const;

/** Only this module may call the constructor. */
const KEY: unique symbol = Symbol("RigidTransform");

let make: (rotation: Rotation, tx: number, ty: number, tz: number) => RigidTransform;
let brand: (value: unknown) => value is RigidTransform;
/** The seven numbers a transform holds, x, y, z, w, tx, ty, tz (never handed out). */
let numbers: (tf: RigidTransform) => readonly number[];

/** The transform the core just wrote to the scratch area (x, y, z, w, tx, ty, tz). */
function fromScratch(): RigidTransform {
  const s = scratch();
  return make(rotationOf(s[0]!, s[1]!, s[2]!, s[3]!), s[4]!, s[5]!, s[6]!);
}

/** `value` as the `RigidTransform` a method was called on, or the library's TypeError. */
function receiver(fn: string, value: unknown): readonly number[] {
  if (brand(value)) return numbers(value);
  throw makeError(false, `${fn}: called on ${describeInstance(value)}, not on a RigidTransform`, "wrong-type");
}

/** `value` as a `RigidTransform` argument, or the library's TypeError. */
function transformArgument(fn: string, argument: string, value: unknown): readonly number[] {
  if (brand(value)) return numbers(value);
  throw makeError(false, `${fn}: ${argument} must be a RigidTransform, got ${describeInstance(value)}`, "wrong-type");
}

/** `value` as a `Rotation` argument, or the library's TypeError. */
function rotationArgument(fn: string, argument: string, value: unknown): Rotation {
  if (isRotation(value)) return value;
  throw makeError(false, `${fn}: ${argument} must be a Rotation, got ${describeInstance(value)}`, "wrong-type");
}

/** The order code of `{ order }` options (0 for `"xyzw"`, the default). */
function orderOption(fn: string, options: unknown): number {
  if (options === undefined) return 0;
  const name = stringOption(fn, readOptions(fn, options, ORDER, "order"), "order");
  return name === undefined ? 0 : orderCode(fn, "options.order", name);
}

/** The first `count` numbers of the scratch area, as a new Float64Array. */
function scratchNumbers(count: number): Float64Array<ArrayBuffer> {
  return scratch().slice(0, count);
}

/**
 * A proper rigid transform, an element of SE(3) (scipy's `RigidTransform`): the map
 * `x ↦ R x + t`, first the rotation `R`, then the translation `t` — the 4×4 matrix
 * `[[R, t], [0, 1]]` acting on column vectors `(x, 1)`. A pose in robotics (ROS
 * `position` + `orientation`), a model matrix in graphics (three.js `Object3D`
 * without scale). An immutable value: nothing to free. `a.compose(b)` is `a · b`,
 * `b` acting first, as matrix products read.
 *
 * @example
 * const pose = RigidTransform.fromComponents([1, 2, 3], Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true }));
 * pose.apply([1, 0, 0]); // [1, 3, 3] (to rounding): rotated, then moved
 * pose.toMatrix4({ layout: "column-major" }); // three.js new Matrix4().fromArray(…)
 */
export class RigidTransform {
  // The rotation, then its quaternion x, y, z, w and the translation x, y, z
  // in one array of 7 doubles (the numbers every call passes to the core).
  readonly #rotation: Rotation;
  readonly #n: number[];

  static {
    make = (rotation, tx, ty, tz) => {
      const q = quaternionOf(rotation);
      return new RigidTransform(KEY, rotation, [q[0]!, q[1]!, q[2]!, q[3]!, tx, ty, tz]);
    };
    brand = (value): value is RigidTransform => typeof value === "object" && value !== null && #n in value;
    numbers = (tf) => tf.#n;
  }

  /** There is no public constructor: use `RigidTransform.identity()` or a `RigidTransform.from…` function. */
  private constructor(key: symbol, rotation: Rotation, n: number[]) {
    if (key !== KEY) {
      throw makeError(
        false,
        "RigidTransform: there is no constructor; make one with RigidTransform.identity() or a RigidTransform.from… function",
        "wrong-type",
      );
    }
    this.#rotation = rotation;
    this.#n = n;
  }

  /**
   * The identity transform: no rotation, no translation.
   *
   * @example
   * RigidTransform.identity().apply([1, 2, 3]); // [1, 2, 3]
   */
  static identity(): RigidTransform {
    return make(Rotation.identity(), 0, 0, 0);
  }

  /**
   * The transform that only rotates (`t = 0`).
   *
   * @example
   * RigidTransform.fromRotation(Rotation.fromRotationVector([0, 0, Math.PI / 2])).apply([1, 0, 0]); // [0, 1, 0] (to rounding)
   */
  static fromRotation(rotation: Rotation): RigidTransform {
    return make(rotationArgument("RigidTransform.fromRotation", "rotation", rotation), 0, 0, 0);
  }

  /**
   * The transform that only translates (`R = I`): 3 finite numbers or `{x, y, z}` (a
   * three.js `Vector3`, a ROS `position`).
   *
   * @example
   * RigidTransform.fromTranslation({ x: 1, y: 2, z: 3 }).apply([1, 1, 1]); // [2, 3, 4]
   */
  static fromTranslation(translation: Vec3Like): RigidTransform {
    const F = "RigidTransform.fromTranslation";
    readVector(F, "translation", translation);
    if (glue.rigid_from_translation(read[0]!, read[1]!, read[2]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * The transform `x ↦ R x + t` of a translation `t` (3 finite numbers or `{x, y, z}`)
   * and a rotation `R`: the rotation acts first (scipy's `from_components`). A ROS
   * pose is `fromComponents(position, Rotation.fromQuaternion(orientation))`; a
   * three.js object's is `fromComponents(object.position, Rotation.fromQuaternion(object.quaternion))`.
   *
   * @example
   * RigidTransform.fromComponents([1, 0, 0], Rotation.fromRotationVector([0, 0, Math.PI])).apply([1, 0, 0]); // [0, 0, 0] (to rounding)
   */
  static fromComponents(translation: Vec3Like, rotation: Rotation): RigidTransform {
    const F = "RigidTransform.fromComponents";
    readVector(F, "translation", translation);
    const r = rotationArgument(F, "rotation", rotation);
    const q = quaternionOf(r);
    if (glue.rigid_from_components(read[0]!, read[1]!, read[2]!, q[0]!, q[1]!, q[2]!, q[3]!) !== 0) throw failure(F);
    return make(r, scratch()[4]!, scratch()[5]!, scratch()[6]!);
  }

  /**
   * From a 4×4 transform `[[R·S, t], [0, 0, 0, 1]]`: four rows of 4 numbers, or 16 flat
   * numbers in `layout` (default `"row-major"`; `"column-major"` for three.js
   * `Matrix4.elements` and gl-matrix `mat4`). The rotation is read by the rules of
   * `Rotation.fromMatrix4` (a positive scale removed; a shear refused unless
   * `orthonormalize`; a last row other than exactly 0, 0, 0, 1, a zero scale, a
   * reflection and non-finite numbers are errors), the translation is the last column.
   *
   * @example
   * // three.js: RigidTransform.fromMatrix4(object.matrixWorld.elements, { layout: "column-major" })
   * RigidTransform.fromMatrix4([[0, -1, 0, 5], [1, 0, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]]).translation; // [5, 6, 7]
   */
  static fromMatrix4(matrix: ArrayLike<number> | readonly (readonly number[])[], options?: Matrix4Options): RigidTransform {
    const F = "RigidTransform.fromMatrix4";
    const [layout, orthonormalize, tolerance] = readMatrix4(F, matrix, options);
    const m = read;
    const status = glue.rigid_from_matrix4(
      m[0]!, m[1]!, m[2]!, m[3]!, m[4]!, m[5]!, m[6]!, m[7]!,
      m[8]!, m[9]!, m[10]!, m[11]!, m[12]!, m[13]!, m[14]!, m[15]!,
      layout,
      orthonormalize,
      tolerance,
    );
    if (status !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * From a unit dual quaternion `q_r + ε q_d`: 8 numbers, the real part (the rotation)
   * then the dual part (`½ t q_r`), each in `order` (default `"xyzw"`: gl-matrix `quat2`).
   * It is normalised and the parts' orthogonality restored as scipy does; a zero real
   * part is a `RangeError` (scipy returns the identity for it).
   *
   * @example
   * // gl-matrix: RigidTransform.fromDualQuaternion(quat2.fromRotationTranslation(quat2.create(), q, t))
   * RigidTransform.fromDualQuaternion([0, 0, 0, 1, 0.5, 1, 1.5, 0]).translation; // [1, 2, 3]
   */
  static fromDualQuaternion(dualQuaternion: ArrayLike<number>, options?: DualQuaternionOptions): RigidTransform {
    const F = "RigidTransform.fromDualQuaternion";
    const order = orderOption(F, options);
    readFixed(F, "dualQuaternion", DUAL_QUATERNION_EXPECTED, dualQuaternion, 8);
    const d = read;
    if (glue.rigid_from_dual_quaternion(d[0]!, d[1]!, d[2]!, d[3]!, d[4]!, d[5]!, d[6]!, d[7]!, order) !== 0) {
      throw failure(F);
    }
    return fromScratch();
  }

  /**
   * From exponential coordinates (a twist): 6 numbers, the rotation vector `ω` (axis ×
   * angle, radians), then the translation part `v`; the transform is the exact SE(3)
   * exponential `exp([ω, v])` (accurate near zero rotation too). With `ω = 0` it is the
   * translation `v`.
   *
   * @example
   * RigidTransform.fromExpCoords([0, 0, 0, 1, 2, 3]).translation; // [1, 2, 3]
   */
  static fromExpCoords(expCoords: ArrayLike<number>): RigidTransform {
    const F = "RigidTransform.fromExpCoords";
    readFixed(F, "expCoords", EXP_COORDS_EXPECTED, expCoords, 6);
    const v = read;
    if (glue.rigid_from_exp_coords(v[0]!, v[1]!, v[2]!, v[3]!, v[4]!, v[5]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * The rotation `R` (a `Rotation`; a three.js `Quaternion` can `copy` it, a ROS
   * `orientation` is its `toQuaternionArray()` in x, y, z, w).
   *
   * @example
   * RigidTransform.fromRotation(Rotation.fromRotationVector([0, 0, 1])).rotation.toRotationVector(); // [0, 0, 1]
   */
  get rotation(): Rotation {
    receiver("rotation", this);
    return (this as RigidTransform).#rotation;
  }

  /**
   * The translation `t` as `[x, y, z]` (where the origin goes; a ROS `position`, a
   * three.js `Object3D.position`).
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).translation; // [1, 2, 3]
   */
  get translation(): Vec3 {
    const n = receiver("translation", this);
    return [n[4]!, n[5]!, n[6]!];
  }

  /**
   * The 4×4 matrix `[[R, t], [0, 0, 0, 1]]` as 16 numbers in `layout` (default
   * `"row-major"`; `"column-major"` for three.js `Matrix4.fromArray`, gl-matrix `mat4`
   * and WebGL). The last row is exactly 0, 0, 0, 1.
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).toMatrix4(); // Float64Array [1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]
   */
  toMatrix4(options?: Matrix4LayoutOptions): Float64Array<ArrayBuffer> {
    const F = "RigidTransform.toMatrix4";
    const n = receiver(F, this);
    let layout = 0;
    if (options !== undefined) {
      const name = stringOption(F, readOptions(F, options, LAYOUT, "layout"), "layout");
      if (name !== undefined) layout = layoutCode(F, "options.layout", name);
    }
    if (glue.rigid_to_matrix4(n[0]!, n[1]!, n[2]!, n[3]!, n[4]!, n[5]!, n[6]!, layout) !== 0) throw failure(F);
    return scratchNumbers(16);
  }

  /**
   * The translation and the rotation (`fromComponents`' arguments).
   *
   * @example
   * const { translation, rotation } = RigidTransform.fromTranslation([1, 2, 3]).toComponents(); // [1, 2, 3], the identity
   */
  toComponents(): RigidComponents {
    const n = receiver("RigidTransform.toComponents", this);
    return { translation: [n[4]!, n[5]!, n[6]!], rotation: (this as RigidTransform).#rotation };
  }

  /**
   * The unit dual quaternion `q_r + ε ½ t q_r`: 8 numbers, the real part then the dual
   * part, each in `order` (default `"xyzw"`: gl-matrix `quat2`). Canonical like
   * `toQuaternionArray`: the real part's w ≥ 0 (scipy's `as_dual_quat` does not fix
   * the sign).
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).toDualQuaternion(); // Float64Array [0, 0, 0, 1, 0.5, 1, 1.5, 0]
   */
  toDualQuaternion(options?: DualQuaternionOptions): Float64Array<ArrayBuffer> {
    const F = "RigidTransform.toDualQuaternion";
    const n = receiver(F, this);
    const order = orderOption(F, options);
    if (glue.rigid_to_dual_quaternion(n[0]!, n[1]!, n[2]!, n[3]!, n[4]!, n[5]!, n[6]!, order) !== 0) throw failure(F);
    return scratchNumbers(8);
  }

  /**
   * The exponential coordinates (the SE(3) logarithm): 6 numbers, the rotation vector
   * (angle in [0, π]) then the translation part of the twist; `fromExpCoords` of them
   * gives this transform back. Accurate near zero rotation and near a half turn.
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).toExpCoords(); // Float64Array [0, 0, 0, 1, 2, 3]
   */
  toExpCoords(): Float64Array<ArrayBuffer> {
    const F = "RigidTransform.toExpCoords";
    const n = receiver(F, this);
    if (glue.rigid_to_exp_coords(n[0]!, n[1]!, n[2]!, n[3]!, n[4]!, n[5]!, n[6]!) !== 0) throw failure(F);
    return scratchNumbers(6);
  }

  /**
   * `this · other`: `other` acts first, then `this` (the 4×4 product `M_this M_other`):
   * `R = R_this R_other`, `t = R_this t_other + t_this`. A `RangeError` only when the
   * translation overflows.
   *
   * @example
   * const turn = RigidTransform.fromRotation(Rotation.fromRotationVector([0, 0, Math.PI / 2]));
   * turn.compose(RigidTransform.fromTranslation([1, 0, 0])).apply([1, 0, 0]); // [0, 2, 0] (to rounding): moved, then turned
   */
  compose(other: RigidTransform): RigidTransform {
    const F = "RigidTransform.compose";
    const a = receiver(F, this), b = transformArgument(F, "other", other);
    const status = glue.rigid_compose(
      a[0]!, a[1]!, a[2]!, a[3]!, a[4]!, a[5]!, a[6]!,
      b[0]!, b[1]!, b[2]!, b[3]!, b[4]!, b[5]!, b[6]!,
    );
    if (status !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * The inverse transform `x ↦ Rᵀ x − Rᵀ t` (so `tf.compose(tf.inverse())` is the
   * identity to rounding).
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).inverse().translation; // [-1, -2, -3]
   */
  inverse(): RigidTransform {
    const F = "RigidTransform.inverse";
    const n = receiver(F, this);
    if (glue.rigid_inverse(n[0]!, n[1]!, n[2]!, n[3]!, n[4]!, n[5]!, n[6]!) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * Transforms a point: `R p + t`. The point is 3 finite numbers or `{x, y, z}` (a
   * three.js `Vector3`); the result is `[x, y, z]`, the same as three.js
   * `point.applyMatrix4(matrix)` with this transform's matrix, to rounding.
   *
   * @example
   * RigidTransform.fromTranslation([1, 2, 3]).apply({ x: 1, y: 1, z: 1 }); // [2, 3, 4]
   */
  apply(point: Vec3Like): Vec3 {
    const F = "RigidTransform.apply";
    const n = receiver(F, this);
    readVector(F, "point", point);
    if (glue.rigid_apply(n[0]!, n[1]!, n[2]!, n[3]!, n[4]!, n[5]!, n[6]!, read[0]!, read[1]!, read[2]!) !== 0) {
      throw failure(F);
    }
    const s = scratch();
    return [s[0]!, s[1]!, s[2]!];
  }

  /**
   * The real power `Tⁿ`: `n` times along this transform's screw (via the SE(3)
   * logarithm: `fromExpCoords(n · toExpCoords())`); `pow(-1)` is the inverse, `pow(0.5)`
   * the half-way transform that applied twice gives this one.
   *
   * @example
   * RigidTransform.fromTranslation([2, 4, 6]).pow(0.5).translation; // [1, 2, 3]
   */
  pow(exponent: number): RigidTransform {
    const F = "RigidTransform.pow";
    const a = receiver(F, this);
    const e = readNumber(F, "exponent", exponent);
    if (glue.rigid_pow(a[0]!, a[1]!, a[2]!, a[3]!, a[4]!, a[5]!, a[6]!, e) !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * Screw linear interpolation from `this` (`t = 0`) to `other` (`t = 1`): constant speed
   * along the screw motion between them, `this · (this⁻¹ · other)ᵗ`; `t` outside [0, 1]
   * extrapolates.
   *
   * @example
   * const a = RigidTransform.identity();
   * const b = RigidTransform.fromComponents([0, 0, 2], Rotation.fromRotationVector([0, 0, Math.PI / 2]));
   * a.interpolate(b, 0.5).translation; // [0, 0, 1]: half the turn, half the rise
   */
  interpolate(other: RigidTransform, t: number): RigidTransform {
    const F = "RigidTransform.interpolate";
    const a = receiver(F, this), b = transformArgument(F, "other", other);
    const time = readNumber(F, "t", t);
    const status = glue.rigid_interpolate(
      a[0]!, a[1]!, a[2]!, a[3]!, a[4]!, a[5]!, a[6]!,
      b[0]!, b[1]!, b[2]!, b[3]!, b[4]!, b[5]!, b[6]!,
      time,
    );
    if (status !== 0) throw failure(F);
    return fromScratch();
  }

  /**
   * True when the rotations are within `rotationTolerance` radians (geodesic angle,
   * default 1e-12; `q` and `-q` are equal) and the translations within
   * `translationTolerance` (Euclidean distance, default 1e-12) of each other. A
   * tolerance must be a finite number ≥ 0.
   *
   * @example
   * const a = RigidTransform.fromTranslation([1, 0, 0]), b = RigidTransform.fromTranslation([1, 1e-9, 0]);
   * a.equals(b); // false
   * a.equals(b, { translationTolerance: 1e-6 }); // true
   */
  equals(other: RigidTransform, options?: RigidEqualsOptions): boolean {
    const F = "RigidTransform.equals";
    const a = receiver(F, this), b = transformArgument(F, "other", other);
    let rotationTolerance: number | undefined, translationTolerance: number | undefined;
    if (options !== undefined) {
      const o = readOptions(F, options, TOLERANCES, "rotationTolerance, translationTolerance");
      rotationTolerance = numberOption(F, o, "rotationTolerance");
      translationTolerance = numberOption(F, o, "translationTolerance");
    }
    const result = glue.rigid_equals(
      a[0]!, a[1]!, a[2]!, a[3]!, a[4]!, a[5]!, a[6]!,
      b[0]!, b[1]!, b[2]!, b[3]!, b[4]!, b[5]!, b[6]!,
      rotationTolerance,
      translationTolerance,
    );
    if (result === 2) throw failure(F);
    return result === 1;
  }

  /**
   * The translation and the canonical quaternion, so `JSON.stringify(transform)` works.
   *
   * @example
   * JSON.stringify(RigidTransform.fromTranslation([1, 2, 3])); // '{"translation":[1,2,3],"rotation":{"w":1,"x":0,"y":0,"z":0}}'
   */
  toJSON(): RigidTransformJSON {
    const n = receiver("RigidTransform.toJSON", this);
    return { translation: [n[4]!, n[5]!, n[6]!], rotation: { w: n[3]!, x: n[0]!, y: n[1]!, z: n[2]! } };
  }

  /**
   * A readable form: the translation and the canonical quaternion.
   *
   * @example
   * String(RigidTransform.fromTranslation([1, 2.5, -3])); // "RigidTransform(translation=[1, 2.5, -3], rotation=Rotation(w=1, x=0, y=0, z=0))"
   */
  toString(): string {
    const n = receiver("RigidTransform.toString", this);
    return `RigidTransform(translation=[${String(n[4]!)}, ${String(n[5]!)}, ${String(n[6]!)}], rotation=${String(
      (this as RigidTransform).#rotation,
    )})`;
  }
}
