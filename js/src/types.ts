// The public value types of the API, as literal types where a name is
// expected, so that a misspelt sequence or format does not compile.
//
// `Rotation`, `Slerp`, `RotationSpline` and `WasmArray` declare
// `[Symbol.dispose]`, which the standard lib declares in esnext.disposable: the
// reference (kept in types.d.ts, which every public .d.ts imports) brings it
// into a user's program whatever its `lib`, so the types check with ES2022.
/// <reference lib="esnext.disposable" preserve="true" />

/**
 * Three numbers x, y, z.
 *
 * @example
 * const v: Vec3 = [1, 0, 0];
 */
export type Vec3 = [number, number, number];

/**
 * A vector as input: 3 numbers (an array or typed array), or an object `{x, y, z}`
 * such as a three.js `Vector3`.
 *
 * @example
 * Rotation.fromRotationVector({ x: 0, y: 0, z: Math.PI / 2 });
 */
export type Vec3Like =
  | Vec3
  | ArrayLike<number>
  | {
      /** The x component. @example Rotation.identity().apply({ x: 1, y: 0, z: 0 }); // [1, 0, 0] */
      readonly x: number;
      /** The y component. @example Rotation.identity().apply({ x: 0, y: 1, z: 0 }); // [0, 1, 0] */
      readonly y: number;
      /** The z component. @example Rotation.identity().apply({ x: 0, y: 0, z: 1 }); // [0, 0, 1] */
      readonly z: number;
    };

/**
 * A quaternion, Hamilton convention (`ij = k`), `w` the scalar part.
 *
 * @example
 * const q: Quaternion = Rotation.identity().toQuaternion(); // { w: 1, x: 0, y: 0, z: 0 }
 */
export type Quaternion = {
  /** The scalar part, `cos(θ/2)`. @example Rotation.identity().toQuaternion().w; // 1 */
  w: number;
  /** The x part of the vector part, `axis.x · sin(θ/2)`. @example Rotation.identity().toQuaternion().x; // 0 */
  x: number;
  /** The y part of the vector part, `axis.y · sin(θ/2)`. @example Rotation.identity().toQuaternion().y; // 0 */
  y: number;
  /** The z part of the vector part, `axis.z · sin(θ/2)`. @example Rotation.identity().toQuaternion().z; // 0 */
  z: number;
};

/**
 * A quaternion as input: any object with numeric `w`, `x`, `y`, `z` (a three.js
 * `Quaternion`, a `Rotation`).
 *
 * @example
 * Rotation.fromQuaternion({ w: 1, x: 0, y: 0, z: 0 });
 */
export type QuaternionLike = {
  /** The scalar part. @example Rotation.fromQuaternion({ w: 1, x: 0, y: 0, z: 0 }).w; // 1 */
  readonly w: number;
  /** The x part of the vector part. @example Rotation.fromQuaternion({ w: 0, x: 1, y: 0, z: 0 }).x; // 1 */
  readonly x: number;
  /** The y part of the vector part. @example Rotation.fromQuaternion({ w: 0, x: 0, y: 1, z: 0 }).y; // 1 */
  readonly y: number;
  /** The z part of the vector part. @example Rotation.fromQuaternion({ w: 0, x: 0, y: 0, z: 1 }).z; // 1 */
  readonly z: number;
};

/**
 * A 3×3 matrix as three rows; it acts on column vectors (`v' = R v`).
 *
 * @example
 * const m: Matrix3 = Rotation.identity().toMatrix(); // [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
 */
export type Matrix3 = [Vec3, Vec3, Vec3];

/**
 * A unit axis and an angle about it (right-hand rule).
 *
 * @example
 * const a: AxisAngle = Rotation.fromRotationVector([0, 0, 1]).toAxisAngle(); // { axis: [0, 0, 1], angle: 1 }
 */
export type AxisAngle = {
  /** The unit axis; at angle 0 it is `[1, 0, 0]`. @example Rotation.identity().toAxisAngle().axis; // [1, 0, 0] */
  axis: Vec3;
  /** The angle in [0, π] (or [0, 180] in degrees). @example Rotation.identity().toAxisAngle().angle; // 0 */
  angle: number;
};

/**
 * The 12 intrinsic sequences (rotations about the moving axes), upper case.
 *
 * @example
 * const yawPitchRoll: IntrinsicSequence = "ZYX";
 */
export type IntrinsicSequence =
  | "XYZ" | "XZY" | "YXZ" | "YZX" | "ZXY" | "ZYX"
  | "XYX" | "XZX" | "YXY" | "YZY" | "ZXZ" | "ZYZ";

/**
 * The 12 extrinsic sequences (rotations about the fixed axes), lower case.
 *
 * @example
 * const fixedAxes: ExtrinsicSequence = "xyz"; // about fixed x, then y, then z
 */
export type ExtrinsicSequence =
  | "xyz" | "xzy" | "yxz" | "yzx" | "zxy" | "zyx"
  | "xyx" | "xzx" | "yxy" | "yzy" | "zxz" | "zyz";

/**
 * One of the 24 Euler sequences (scipy's names): upper case intrinsic (`"ZYX"` is
 * `Rz(a)·Ry(b)·Rx(c)`), lower case extrinsic (`"xyz"`: about fixed x, then y, then z).
 *
 * @example
 * const s: Sequence = "ZYX";
 */
export type Sequence = IntrinsicSequence | ExtrinsicSequence;

/**
 * Euler angles in a sequence, with the gimbal-lock flag and the distance of the middle
 * angle from the nearest singular value (same unit as the angles).
 *
 * @example
 * const e: Euler = Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true }).toEuler("ZYX"); // e.gimbalLock === true
 */
export type Euler = {
  /** The sequence the angles are for. @example Rotation.identity().toEuler("zyz").sequence; // "zyz" */
  sequence: Sequence;
  /** The three angles in the sequence's order. @example Rotation.identity().toEuler("ZYX").angles; // [0, 0, 0] */
  angles: Vec3;
  /**
   * True within 4ε of the singular middle angle; the third angle is then exactly 0.
   * @example Rotation.fromEuler("ZYX", [0, Math.PI / 2, 0]).toEuler("ZYX").gimbalLock; // true
   */
  gimbalLock: boolean;
  /**
   * How far the middle angle is from the nearest singular value (0 to π/2, or 90 in degrees).
   * @example Rotation.identity().toEuler("ZYX").lockDistance; // π/2
   */
  lockDistance: number;
};

/**
 * Quaternion component orders of flat arrays: `"xyzw"` (three.js, gl-matrix, glam) or `"wxyz"`.
 *
 * @example
 * Rotation.identity().toQuaternionArray("wxyz"); // [1, 0, 0, 0]
 */
export type QuaternionOrder = "xyzw" | "wxyz";

/**
 * Flat matrix layouts: `"row-major"` (the default) or `"column-major"` (WebGL, three.js, gl-matrix).
 *
 * @example
 * Rotation.identity().toMatrixArray("column-major"); // Float64Array [1, 0, 0, 0, 1, 0, 0, 0, 1]
 */
export type MatrixLayout = "row-major" | "column-major";

/**
 * The layout of one rotation in a flat batch array: `"quaternion"` (x,y,z,w; also
 * `"quaternion-xyzw"`), `"quaternion-wxyz"`, `"matrix"` (row-major 9; also
 * `"matrix-row-major"`), `"matrix-column-major"`, `"rotation-vector"` (3),
 * `"axis-angle"` (x,y,z,angle), `"modified-rodrigues"` (3: axis · tan(θ/4), |p| ≤ 1 out),
 * `"rodrigues"` (3: the Gibbs vector axis · tan(θ/2); a half turn is an error),
 * `"euler-"` with any of the 24 sequences, or a transform format (rotation and
 * translation): `"matrix4"` (a 4×4 transform T·R·S, 16 numbers row-major; also
 * `"matrix4-row-major"`) and `"matrix4-column-major"` (three.js `Matrix4.elements`,
 * gl-matrix `mat4`), read with the scale removed; `"dual-quaternion"` (8: the real part
 * x,y,z,w, then the dual part x,y,z,w, as gl-matrix `quat2`; also `"dual-quaternion-xyzw"`)
 * and `"dual-quaternion-wxyz"`; `"exp-coords"` (6: the rotation vector, then the
 * translation part of the twist, scipy's convention, always radians);
 * `"translation-quaternion"` (7: x, y, z, then qx, qy, qz, qw: a ROS pose). Between two
 * transform formats the translation is kept; to a rotation format it is dropped; from a
 * rotation format it is 0.
 *
 * @example
 * const f: Format = "euler-ZYX";
 * const pose: Format = "translation-quaternion";
 */
export type Format =
  | "quaternion" | "quaternion-xyzw" | "quaternion-wxyz"
  | "matrix" | "matrix-row-major" | "matrix-column-major"
  | "rotation-vector" | "axis-angle"
  | "modified-rodrigues" | "rodrigues"
  | `euler-${Sequence}`
  | "matrix4" | "matrix4-row-major" | "matrix4-column-major"
  | "dual-quaternion" | "dual-quaternion-xyzw" | "dual-quaternion-wxyz"
  | "exp-coords" | "translation-quaternion";

/**
 * The element types of `WasmArray`: `"float64"` (the default) or `"float32"`.
 *
 * @example
 * new WasmArray(4000, "float32"); // a WasmArray<"float32">, whose array is a Float32Array
 */
export type ElementType = "float64" | "float32";

/**
 * A Float64Array or a Float32Array: the typed arrays batch functions take.
 *
 * @example
 * const input: FloatArray = new Float32Array([0, 0, 0, 1]);
 * convert(input, "quaternion", "matrix"); // FloatArray: a Float32Array at run time
 */
export type FloatArray = Float64Array | Float32Array;

/**
 * The typed array of an element type, or the one a batch function returns for an
 * input array: `Float32Array` for `"float32"` and `Float32Array`, `Float64Array` for
 * `"float64"` and `Float64Array`. A union gives the union.
 *
 * @example
 * const matrices: ArrayOf<Float32Array> = convert(new Float32Array([0, 0, 0, 1]), "quaternion", "matrix"); // a Float32Array
 * const view: ArrayOf<"float32"> = new WasmArray(4, "float32").array; // a Float32Array
 */
export type ArrayOf<T extends ElementType | FloatArray> = T extends "float32" | Float32Array
  ? Float32Array<ArrayBuffer>
  : Float64Array<ArrayBuffer>;

/**
 * The order of Davenport angles: `"intrinsic"` (rotating axes, `R = R(n₀, α)·R(n₁, β)·R(n₂, γ)`)
 * or `"extrinsic"` (fixed axes, `n₀` first: `R = R(n₂, γ)·R(n₁, β)·R(n₀, α)`).
 *
 * @example
 * const order: DavenportOrder = "extrinsic";
 */
export type DavenportOrder = "intrinsic" | "extrinsic";

/**
 * Three rotation axes for Davenport angles, each of any non-zero length: the second
 * perpendicular to the first and to the third (within 1e-7 rad), the first and third at
 * any angle.
 *
 * @example
 * const axes: DavenportAxes = [[0, 0, 1], [0, 1, 0], [1, 0, 1]];
 */
export type DavenportAxes = readonly [Vec3Like, Vec3Like, Vec3Like];

/**
 * Davenport angles about three axes, with the gimbal-lock flag.
 *
 * @example
 * const d: Davenport = Rotation.identity().toDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 1]], "extrinsic");
 */
export type Davenport = {
  /**
   * The three angles, about the three axes in the order given.
   * @example Rotation.identity().toDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], "intrinsic").angles; // [0, 0, 0]
   */
  angles: Vec3;
  /**
   * True within 4ε of an end of the middle angle's range; the third angle is then exactly 0.
   * @example Rotation.fromEuler("ZYX", [0, Math.PI / 2, 0]).toDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], "intrinsic").gimbalLock; // true
   */
  gimbalLock: boolean;
};

/**
 * The `{ degrees }` option of functions that take or give angles.
 *
 * @example
 * Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
 */
export type AngleOptions = {
  /** Angles in degrees instead of radians, on input and output alike. @example ({ degrees: true }) */
  degrees?: boolean;
};

/**
 * How a matrix is read: its flat layout, and how far from orthogonal it may be.
 *
 * @example
 * Rotation.fromMatrix(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]), { layout: "column-major", orthonormalize: true });
 */
export type MatrixOptions = {
  /** The order of 9 flat numbers: `"row-major"` (default) or `"column-major"`. @example ({ layout: "column-major" }) */
  layout?: MatrixLayout;
  /** Take the nearest rotation of a matrix that is not quite orthogonal. @example ({ orthonormalize: true }) */
  orthonormalize?: boolean;
  /** How far `max |RRᵀ − I|` may be from 0 (default 1e-6). @example ({ tolerance: 1e-9 }) */
  tolerance?: number;
};

/**
 * How `Rotation.fromMatrix4` reads a 4×4 transform: its flat layout, and how far from
 * orthogonal its normalised columns may be (a shear).
 *
 * @example
 * const elements = Rotation.identity().toMatrix4({ layout: "column-major" }); // or a three.js Matrix4's .elements
 * Rotation.fromMatrix4(elements, { layout: "column-major", orthonormalize: true });
 */
export type Matrix4Options = {
  /** The order of 16 flat numbers: `"row-major"` (default) or `"column-major"` (three.js `elements`, gl-matrix). @example ({ layout: "column-major" }) */
  layout?: MatrixLayout;
  /** Take the rotation factor of the polar decomposition of a sheared 3×3 part instead of refusing it. @example ({ orthonormalize: true }) */
  orthonormalize?: boolean;
  /** How far `max |cᵢ·cⱼ|` of the normalised columns may be from 0 (default 1e-6). @example ({ tolerance: 1e-9 }) */
  tolerance?: number;
};

/**
 * The options of `toMatrix4`: the flat layout and the translation of the transform.
 *
 * @example
 * Rotation.identity().toMatrix4({ layout: "column-major", translation: [1, 2, 3] });
 */
export type ToMatrix4Options = {
  /** The order of the 16 numbers: `"row-major"` (default) or `"column-major"`. @example ({ layout: "column-major" }) */
  layout?: MatrixLayout;
  /** The translation in the last column (default 0): 3 numbers or `{x, y, z}`. @example ({ translation: [1, 2, 3] }) */
  translation?: Vec3Like;
};

/**
 * The options of `convert`: angles in degrees, and how matrix input is checked.
 *
 * @example
 * convert(new Float64Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true });
 */
export type ConvertOptions = AngleOptions & {
  /** Take the nearest rotation of matrices that are not quite orthogonal. @example ({ orthonormalize: true }) */
  orthonormalize?: boolean;
  /** How far `max |RRᵀ − I|` of a matrix may be from 0 (default 1e-6). @example ({ tolerance: 1e-9 }) */
  tolerance?: number;
};

/**
 * The typed array a batch function over `T` writes: a Float32Array for Float32Array
 * input, a Float64Array for Float64Array input (any buffer: the type of `out`).
 *
 * @example
 * const out: OutputArray<Float32Array> = new Float32Array(9); // room for one matrix
 */
export type OutputArray<T extends FloatArray> = T extends Float32Array ? Float32Array : Float64Array;

/**
 * The `{ out }` option of the batch functions over typed arrays: write the result into
 * `out` (the input's element type, exactly the result's length) and return it, so that
 * a call allocates nothing.
 *
 * @example
 * const m = new Float64Array(9);
 * convert(new Float64Array([0, 0, 0, 1]), "quaternion", "matrix", { out: m }); // m, the identity
 */
export type OutOption<T extends FloatArray> = {
  /**
   * The array to write the result into and return: the input's element type, exactly the
   * result's length. It may be the input itself (same layout); the result is then as if
   * every input were read first.
   * @example ({ out: new Float64Array(9) })
   */
  out?: OutputArray<T>;
};

/**
 * The options of `convert`: those of `convertInto` (`ConvertOptions`) and `out`.
 *
 * @example
 * convert(new Float64Array([0, 0, 90]), "euler-ZYX", "quaternion", { degrees: true, out: new Float64Array(4) });
 */
export interface ConvertOutOptions<T extends FloatArray> extends ConvertOptions, OutOption<T> {}

/**
 * A signed coordinate axis of a body, for `Rotation.lookAt`: `"-z"` is the three.js /
 * WebGL camera's forward, `"+z"` glTF's and Unity's, `"+y"` the usual up.
 *
 * @example
 * Rotation.lookAt([1, 0, 0], [0, 1, 0], { forwardAxis: "+z", upAxis: "+y" });
 */
export type BodyAxis = "+x" | "-x" | "+y" | "-y" | "+z" | "-z";

/**
 * The options of `Rotation.lookAt`: which body axes point forward and up.
 *
 * @example
 * Rotation.lookAt([0, 0, -1], [0, 1, 0], { forwardAxis: "-z", upAxis: "+y" }); // the identity
 */
export type LookAtOptions = {
  /** The body axis turned onto `forward` (default `"-z"`, the three.js camera). @example ({ forwardAxis: "+z" }) */
  forwardAxis?: BodyAxis;
  /** The body axis turned as close as possible to `up` (default `"+y"`); not along forwardAxis. @example ({ upAxis: "+y" }) */
  upAxis?: BodyAxis;
};

/**
 * A finite rotation group, scipy's names: `"I"` (icosahedral, 60), `"O"` (octahedral,
 * 24), `"T"` (tetrahedral, 12), `` `D${n}` `` (dihedral, 2n), `` `C${n}` `` (cyclic, n).
 *
 * @example
 * Rotation.rotationGroup("D6").length; // 12
 */
export type RotationGroupName = "I" | "O" | "T" | `D${number}` | `C${number}`;

/**
 * The cyclic axis of a `D<n>` or `C<n>` rotation group (lower case too, as scipy).
 *
 * @example
 * Rotation.rotationGroup("C4", "X");
 */
export type GroupAxis = "X" | "Y" | "Z" | "x" | "y" | "z";
