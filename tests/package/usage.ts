// Type-checked against the shipped .d.ts (tsc --noEmit), never run.
import init, {
  Rotation,
  Slerp,
  RotationSpline,
  convert,
  alignVectors,
  angularVelocities,
  type VelocityFrame,
  type AngularVelocityOptions,
  randomQuaternions,
  continuousQuaternions,
  unwrapEulerAngles,
  type Quaternion,
  type Matrix3,
  type Euler,
  type Vec3,
  type AxisAngle,
  WasmArray,
  convertInto,
  composeQuaternions,
  rotateVectors,
  slerpQuaternions,
  type ArrayOf,
  type OutOption,
  type FloatArray,
  type Format,
  type QuaternionLike,
  type RotationsErrorFields,
  type Sequence,
  type Davenport,
  type DavenportAxes,
  type DavenportOrder,
  type Matrix4Options,
  type ToMatrix4Options,
} from "rotations";
import { Rotation as InlineRotation, convert as inlineConvert } from "rotations/inline";
import type { BodyAxis, GroupAxis, LookAtOptions, RotationGroupName } from "rotations";
import { transformPoints, transformPointsInto, type TransformPointsLayout, type TransformPointsOptions } from "rotations";

export async function main(): Promise<number> {
  await init();
  const r: Rotation = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  const q: Quaternion = r.toQuaternion();
  const m: Matrix3 = r.toMatrix();
  const e: Euler = r.toEuler("zyz");
  const other: Vec3 | null = r.toEulerAlternative("ZYX", { degrees: true });
  if (other !== null) other[0].toFixed();
  const v: Vec3 = r.apply([1, 0, 0]);
  const a: AxisAngle = r.toAxisAngle({ degrees: true });
  const lock: boolean = e.gimbalLock;
  const back = Rotation.fromMatrix(m, { orthonormalize: true, tolerance: 1e-9 });
  const flat = Rotation.fromMatrix(r.toMatrixArray("column-major"), { layout: "column-major" });
  const fromArray = Rotation.fromQuaternion([q.x, q.y, q.z, q.w], { order: "xyzw" });
  const angle: number = back.angleTo(flat.compose(fromArray.inverse()), { degrees: true });
  const same: boolean = r.equals(back) && r.equals(back, 1e-9);
  const batch: Float64Array | Float32Array = convert(new Float64Array(4), "quaternion", "euler-ZYX");
  const s = new Slerp([0, 1], [0, 0, 0, 1, 0, 0, 1, 0]);
  const samples: Float64Array = s.sample(new Float64Array([0, 0.5]));
  const spline = new RotationSpline([0, 1], [r, back]);
  const w: Vec3 = spline.angularVelocity(0.5);
  const mean: Rotation = Rotation.mean([r, back], [1, 2]);
  const fit: { rotation: Rotation; rms: number } = alignVectors([[1, 0, 0]], [[0, 1, 0]]);
  const between: Rotation = Rotation.between([1, 0, 0], [0, 1, 0]);
  const random: Rotation = Rotation.random(42);
  const qs: Float64Array = randomQuaternions(10, 1);
  const continuous = continuousQuaternions(qs);
  const unwrapped = unwrapEulerAngles(new Float64Array(3), { degrees: true });
  const long: Rotation = r.slerpLong(back, 0.5).nlerp(mean, 0.5).pow(2);
  // Davenport angles: any three axes (Vec3Like each), an order, the angles.
  const axes: DavenportAxes = [[0, 0, 1], { x: 0, y: 1, z: 0 }, new Float64Array([1, 0, 1])];
  const order: DavenportOrder = "extrinsic";
  const dav: Rotation = Rotation.fromDavenport(axes, order, [90, 45, 30], { degrees: true });
  const davAngles: Davenport = dav.toDavenport(axes, "intrinsic", { degrees: true });
  const davLock: boolean = davAngles.gimbalLock && davAngles.angles[0] > 0;
  r.free();

  // Element types: Float32Array in, Float32Array out (a WebGL upload takes it as is).
  const q32 = new Float32Array([0, 0, 0, 1]);
  const m32: Float32Array = convert(q32, "quaternion", "matrix-column-major");
  const m64: Float64Array = convert(qs, "quaternion", "matrix");
  const product32: Float32Array = composeQuaternions(q32, q32);
  const some: FloatArray = Math.random() < 0.5 ? q32 : qs;
  const either: FloatArray = convert(some, "quaternion", "rotation-vector");
  const named: ArrayOf<Float32Array> = convert(q32, "quaternion", "matrix");
  // { out }: a typed array of the input's element type, returned.
  const into32: Float32Array = convert(q32, "quaternion", "matrix-column-major", { out: new Float32Array(9) });
  const into64: Float64Array = composeQuaternions(qs, qs, { out: new Float64Array(40) });
  const inPlace: Float64Array = slerpQuaternions(qs, qs, 0.5, { out: qs });
  const options32: OutOption<Float32Array> = { out: new Float32Array(3) };
  rotateVectors(q32, new Float32Array(3), options32);
  continuousQuaternions(qs, { out: qs });
  unwrapEulerAngles(new Float64Array(3), { degrees: true, out: new Float64Array(3) });
  convert(some, "quaternion", "matrix", { degrees: false, out: undefined });
  const input = WasmArray.from(q32);
  const output = new WasmArray(9, "float32");
  convertInto(input, "quaternion", output, "matrix-column-major");
  const view: Float32Array = output.array;
  const wide: WasmArray<"float64"> = new WasmArray(9);
  const view64: Float64Array = wide.array;
  output.free();
  {
    using scoped = new WasmArray(4);
    scoped.array.set([0, 0, 0, 1]);
  }
  const gl = null as unknown as WebGL2RenderingContext;
  if (gl) gl.uniformMatrix3fv(null, false, m32);

  // Names as values: literal unions work with variables and templates.
  const sequence: Sequence = "zyz";
  const format: Format = `euler-${sequence}`;
  const fromTemplate = convert(qs, "quaternion", format);

  // 4×4 transforms (three.js Matrix4.elements, gl-matrix mat4): the rotation, scale removed.
  const options4: Matrix4Options = { layout: "column-major", orthonormalize: false, tolerance: 1e-9 };
  const fromFour: Rotation = Rotation.fromMatrix4(new Float32Array(16), options4);
  const fromRows: Rotation = Rotation.fromMatrix4([[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]]);
  const toOptions: ToMatrix4Options = { layout: "row-major", translation: [1, 2, 3] };
  const four: Float64Array = r.toMatrix4({ layout: "column-major", translation: { x: 1, y: 2, z: 3 } });
  const four32: Float32Array = convert(q32, "quaternion", "matrix4-column-major");
  const backFrom4: Float64Array = convert(four, "matrix4-column-major", "quaternion", { orthonormalize: true });
  const matrix4Extras = fromFour.angleTo(fromRows) + r.toMatrix4(toOptions)[3] + r.toMatrix4()[15] + four32.length + backFrom4.length;

  // three.js-style objects in, and a Rotation where a {x, y, z, w} is expected.
  const fromObject = Rotation.fromQuaternion({ x: 0, y: 0, z: 0, w: 1 }).apply({ x: 1, y: 0, z: 0 });
  const asQuaternion: QuaternionLike = r;
  const inline: Rotation = InlineRotation.fromEuler("XYZ", [1, 2, 3]).compose(r);
  const inlineBatch: Float64Array = inlineConvert(qs, "quaternion", "axis-angle");
  let code = "";
  try {
    Rotation.fromMatrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]]);
  } catch (error) {
    code = (error as RangeError & RotationsErrorFields).code;
  }
  const extras = m32.length + m64.length + product32.length + either.length + named.length + view.length + view64.length + fromTemplate.length + fromObject[0] + asQuaternion.w + inline.w + inlineBatch.length + code.length;

  return matrix4Extras + (davLock ? 1 : 0) + extras + w[0] + fit.rms + between.angleTo(random) + continuous.length + unwrapped.length + long.angleTo(r) + angle + v[0] + a.angle + (lock ? 1 : 0) + (same ? 1 : 0) + batch.length + samples.length + r.slerp(back, 0.5).toRotationVector()[0];
}

// Issue 13 (samples): angular velocities from recorded samples, and an infinite alignVectors weight.
export function velocities(): number {
  const r = Rotation.random(1), later = Rotation.random(2);
  const flat: Float64Array = angularVelocities(new Float64Array([0, 0, 0, 1, 0, 0, 1, 0]), [0, 1]);
  const frame: VelocityFrame = "body";
  const options: AngularVelocityOptions = { frame };
  const body: Float64Array = angularVelocities([r, later], new Float64Array([0, 0.5]), options);
  const objects = angularVelocities([{ x: 0, y: 0, z: 0, w: 1 }, { x: 0, y: 0, z: 1, w: 0 }], [0, 1], { frame: "world" });
  const arrays = angularVelocities([[0, 0, 0, 1], [0, 0, 1, 0]], [0, 1]);
  const fit = alignVectors([[1, 0, 0], [0, 0, 1]], [[0, 1, 0], [1, 0, 1]], [Infinity, 1]);
  return flat[0]! + body[0]! + objects.length + arrays.length + fit.rms;
}

// @ts-expect-error: Rotation has no public constructor
new Rotation();
// @ts-expect-error: the order option only takes "xyzw" or "wxyz"
Rotation.fromQuaternion([0, 0, 0, 1], { order: "zyxw" });

// Modified Rodrigues parameters and Rodrigues (Gibbs) vectors (issue 13): Vec3Like in, Vec3 out.
export function rodrigues(): number {
  const p: Vec3 = Rotation.fromModifiedRodrigues([0, 0, Math.tan(Math.PI / 8)]).toModifiedRodrigues();
  const g: Vec3 = Rotation.fromRodrigues({ x: 1, y: 0, z: 0 }).toRodrigues();
  const shadow: Rotation = Rotation.fromModifiedRodrigues(new Float32Array([0, 0, -2.414]));
  const formats: Format[] = ["modified-rodrigues", "rodrigues"];
  const mrp32: Float32Array = convert(new Float32Array(4), "quaternion", "modified-rodrigues");
  const gibbs64: Float64Array = convert(new Float64Array(3), "modified-rodrigues", "rodrigues", { out: new Float64Array(3) });
  return p[2] + g[0] + shadow.w + formats.length + mrp32.length + gibbs64.length;
}

// Issue 13: swing-twist, look-at, rotation groups and reduce.
export function geometry(): number {
  const r = Rotation.fromEuler("ZYX", [0.4, 0.2, 0.1]);
  const { swing, twist, twistAngle } = r.swingTwist([0, 0, 1]);
  const parts: Rotation = swing.compose(twist);
  const axis: BodyAxis = "-z";
  const camera: Rotation = Rotation.lookAt({ x: 1, y: 0, z: 0 }, [0, 1, 0], { forwardAxis: axis });
  const options: LookAtOptions = { forwardAxis: "+z", upAxis: "+y" };
  const gltf = Rotation.lookAt(new Float64Array([1, 0, 0]), { x: 0, y: 1, z: 0 }, options);
  const n = 6;
  const name: RotationGroupName = `D${n}`;
  const groupAxis: GroupAxis = "x";
  const cube: Rotation[] = Rotation.rotationGroup("O");
  const d6 = Rotation.rotationGroup(name, groupAxis);
  const reduced: Rotation = r.reduce(cube).reduce(undefined, d6).reduce(cube, new Float64Array([0, 0, 0, 1]));
  return twistAngle + parts.w + camera.w + gltf.w + cube.length + reduced.w;
}

// Issue 15: points moved by 4×4 transforms (three.js Matrix4.elements are column-major).
export function points(): number {
  const elements = new Float32Array(16);
  const moved32: Float32Array = transformPoints(elements, new Float32Array(6), { layout: "column-major" });
  const moved64: Float64Array = transformPoints(new Float64Array(16), new Float64Array(3), { out: new Float64Array(3) });
  const options: TransformPointsOptions<Float64Array> = { layout: "row-major", out: new Float64Array(3) };
  const inPlace = new Float64Array(3);
  const same: Float64Array = transformPoints(new Float64Array(16), inPlace, { ...options, out: inPlace });
  const layout: TransformPointsLayout = { layout: "column-major" };
  const output = new WasmArray(3, "float32");
  transformPointsInto(WasmArray.from(elements), WasmArray.from(new Float32Array(3)), output, layout);
  transformPointsInto(new WasmArray(16), new WasmArray(3), new WasmArray(3));
  return moved32[0]! + moved64[0]! + same[0]! + output.array[0]!;
}

// Issue 15: the transform formats of convert (a ROS pose, gl-matrix quat2, scipy exp coords).
export function transformFormats(): number {
  const formats: Format[] = ["dual-quaternion", "dual-quaternion-xyzw", "dual-quaternion-wxyz", "exp-coords", "translation-quaternion"];
  const pose = new Float64Array([1, 2, 3, 0, 0, 0, 1]);
  const dq: Float64Array = convert(pose, "translation-quaternion", "dual-quaternion");
  const twist: Float32Array = convert(new Float32Array(8), "dual-quaternion-wxyz", "exp-coords", { out: new Float32Array(6) });
  const elements: Float64Array = convert(dq, "dual-quaternion", "matrix4-column-major");
  convertInto(WasmArray.from(pose), "translation-quaternion", new WasmArray(16), "matrix4");
  return formats.length + dq[0]! + twist[0]! + elements[0]!;
}

// Issue 15: rigid transforms (x ↦ R x + t).
import {
  RigidTransform,
  type DualQuaternionOptions,
  type RigidComponents,
  type Matrix4LayoutOptions,
  type RigidEqualsOptions,
  type RigidTransformJSON,
} from "rotations";
import { RigidTransform as InlineRigidTransform } from "rotations/inline";

export function rigid(): number {
  const r = Rotation.fromEuler("ZYX", [0.4, 0.2, 0.1]);
  const pose: RigidTransform = RigidTransform.fromComponents({ x: 1, y: 2, z: 3 }, r);
  const fromMatrix = RigidTransform.fromMatrix4(pose.toMatrix4({ layout: "column-major" }), { layout: "column-major", orthonormalize: false, tolerance: 1e-9 });
  const fromRows = RigidTransform.fromMatrix4([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]);
  const order: DualQuaternionOptions = { order: "wxyz" };
  const dq: Float64Array = pose.toDualQuaternion(order);
  const fromDq = RigidTransform.fromDualQuaternion(dq, order);
  const log: Float64Array = pose.toExpCoords();
  const fromLog = RigidTransform.fromExpCoords(log);
  const layout: Matrix4LayoutOptions = { layout: "row-major" };
  const m: Float64Array = pose.toMatrix4(layout);
  const { translation, rotation }: RigidComponents = pose.toComponents();
  const t: Vec3 = pose.translation;
  const q: Rotation = pose.rotation;
  const p: Vec3 = pose.compose(fromMatrix.inverse()).apply(new Float32Array([1, 0, 0]));
  const mid: RigidTransform = pose.interpolate(RigidTransform.identity(), 0.5).pow(2);
  const tolerances: RigidEqualsOptions = { rotationTolerance: 1e-9, translationTolerance: 1e-6 };
  const same: boolean = pose.equals(fromDq, tolerances) && pose.equals(fromLog) && fromRows.equals(RigidTransform.fromTranslation([1, 2, 3]));
  const json: RigidTransformJSON = pose.toJSON();
  const text: string = pose.toString();
  const inline: InlineRigidTransform = InlineRigidTransform.fromRotation(r);
  return m[0]! + translation[0] + rotation.w + t[1] + q.w + p[2] + mid.translation[0] + Number(same) + json.rotation.w + text.length + inline.translation[0];
}
