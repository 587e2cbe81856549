// The five representations: field labels, how to build a Rotation from the
// field values, how to read the values back, and the JS call that does it.
// Every conversion is a call into the rotations package.
import { Rotation } from "../pkg/index.js";
import { angleLabels } from "./sequences.js";
import { exactNumber } from "./numbers.js";

const deg = (ctx) => ctx.units === "deg";
const unitOption = (ctx) => (deg(ctx) ? ", { degrees: true }" : "");
const list = (values) => "[" + values.map(lit).join(", ") + "]";
const lit = (x) => (typeof x === "number" ? exactNumber(x) : JSON.stringify(String(x)));

// Each format: its fields (`count`, `labels`), how its numbers become a Rotation (`build`)
// and back (`values`), its code, and `reading`: the settings its numbers are read in (the
// quaternion order, the angle unit, the sequence), so that numbers typed under one reading
// are kept, not recomputed, when the settings come back to it.
export const FORMATS = {
  quat: {
    title: "Quaternion",
    count: 4,
    angles: [],
    labels: (ctx) => ctx.order.split(""),
    build: (v, ctx) => Rotation.fromQuaternion(v, { order: ctx.order }),
    values: (r, ctx) => Array.from(r.toQuaternionArray(ctx.order)),
    reading: (ctx) => ctx.order,
    code: (v, ctx) =>
      `Rotation.fromQuaternion(${list(v)}${ctx.order === "wxyz" ? ', { order: "wxyz" }' : ""})`,
  },
  matrix: {
    title: "Rotation matrix",
    count: 9,
    angles: [],
    labels: () => [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => `R${ij}`),
    build: (v, ctx, o = {}) =>
      Rotation.fromMatrix([v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)],
        o.orthonormalize ? { orthonormalize: true } : undefined),
    values: (r) => r.toMatrix().flat(),
    reading: () => "",
    code: (v, ctx, o = {}) =>
      `Rotation.fromMatrix([${list(v.slice(0, 3))}, ${list(v.slice(3, 6))}, ${list(v.slice(6, 9))}]` +
      `${o.orthonormalize ? ", { orthonormalize: true }" : ""})`,
  },
  axis: {
    title: "Axis and angle",
    count: 4,
    angles: [3],
    labels: () => ["axis x", "axis y", "axis z", "angle"],
    build: (v, ctx) => Rotation.fromAxisAngle(v.slice(0, 3), v[3], { degrees: deg(ctx) }),
    values: (r, ctx) => {
      const { axis, angle } = r.toAxisAngle({ degrees: deg(ctx) });
      return [...axis, angle];
    },
    reading: (ctx) => ctx.units,
    code: (v, ctx) => `Rotation.fromAxisAngle(${list(v.slice(0, 3))}, ${lit(v[3])}${unitOption(ctx)})`,
  },
  rotvec: {
    title: "Rotation vector",
    count: 3,
    angles: [0, 1, 2],
    labels: () => ["x", "y", "z"],
    build: (v, ctx) => Rotation.fromRotationVector(v, { degrees: deg(ctx) }),
    values: (r, ctx) => Array.from(r.toRotationVector({ degrees: deg(ctx) })),
    reading: (ctx) => ctx.units,
    code: (v, ctx) => `Rotation.fromRotationVector(${list(v)}${unitOption(ctx)})`,
  },
  euler: {
    title: "Euler angles",
    count: 3,
    angles: [0, 1, 2],
    labels: (ctx) => angleLabels(ctx.seq),
    build: (v, ctx) => Rotation.fromEuler(ctx.seq, v, { degrees: deg(ctx) }),
    values: (r, ctx) => Array.from(r.toEuler(ctx.seq, { degrees: deg(ctx) }).angles),
    reading: (ctx) => `${ctx.units} ${ctx.seq}`,
    code: (v, ctx) => `Rotation.fromEuler(${JSON.stringify(ctx.seq)}, ${list(v)}${unitOption(ctx)})`,
  },
};

export const FORMAT_IDS = Object.keys(FORMATS);
