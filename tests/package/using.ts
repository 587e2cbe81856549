// `using` declarations as a TypeScript user writes them, compiled by the pinned
// tsc (scripts/test-package.sh) because Node 20 does not parse them, and run
// by check.mjs: a Rotation declared with `using` is still fine after its
// block (disposing one does nothing), while a WasmArray, a Slerp and a
// RotationSpline are freed when their block ends.
import { Rotation, RotationSpline, Slerp, WasmArray, rotateVectorsInto } from "rotations";

export function scoped(): { rotation: Rotation; array: WasmArray; slerp: Slerp; spline: RotationSpline; inside: number[] } {
  let rotation: Rotation, array: WasmArray, slerp: Slerp, spline: RotationSpline;
  const inside: number[] = [];
  {
    using r = Rotation.fromRotationVector([0, 0, Math.PI / 2]);
    using q = WasmArray.from(new Float64Array(r.toQuaternionArray()));
    using v = WasmArray.from(new Float64Array([1, 0, 0]));
    using out = new WasmArray(3);
    using s = new Slerp([0, 1], [Rotation.identity(), r]);
    using spl = new RotationSpline([0, 1], [Rotation.identity(), r]);
    rotateVectorsInto(q, v, out);
    inside.push(...out.array, ...s.at(1).apply([1, 0, 0]), ...spl.at(1).apply([1, 0, 0]), ...r.apply([1, 0, 0]));
    rotation = r;
    array = q;
    slerp = s;
    spline = spl;
  }
  return { rotation, array, slerp, spline, inside };
}
