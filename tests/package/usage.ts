// Type-checked against the shipped .d.ts (tsc --noEmit), never run.
import init, {
  Rotation,
  Slerp,
  RotationSpline,
  convert,
  alignVectors,
  randomQuaternions,
  continuousQuaternions,
  unwrapEulerAngles,
  type Quaternion,
  type Matrix3,
  type Euler,
  type Vec3,
  type AxisAngle,
} from "rotations";

export async function main(): Promise<number> {
  await init();
  const r: Rotation = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  const q: Quaternion = r.toQuaternion();
  const m: Matrix3 = r.toMatrix();
  const e: Euler = r.toEuler("zyz");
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
  r.free();
  return w[0] + fit.rms + between.angleTo(random) + continuous.length + unwrapped.length + long.angleTo(r) + angle + v[0] + a.angle + (lock ? 1 : 0) + (same ? 1 : 0) + batch.length + samples.length + r.slerp(back, 0.5).toRotationVector()[0];
}

// @ts-expect-error: Rotation has no public constructor
new Rotation();
// @ts-expect-error: the order option only takes "xyzw" or "wxyz"
Rotation.fromQuaternion([0, 0, 0, 1], { order: "zyxw" });
