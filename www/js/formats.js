// The representations: field labels, how to build a Rotation from the
// field values, how to read the values back, and the JS call that does it.
// Every conversion is a call into the rotations package.
import { Rotation } from "../pkg/index.js";
import { angleLabels } from "./sequences.js";
import { exactNumber } from "./numbers.js";
import { davenportAxes } from "./davenport-axes.js";

const deg = (ctx) => ctx.units === "deg";
const unitOption = (ctx) => (deg(ctx) ? ", { degrees: true }" : "");
const list = (values) => "[" + values.map(lit).join(", ") + "]";
const lit = (x) => (typeof x === "number" ? exactNumber(x) : JSON.stringify(String(x)));
// Matrices: the flat order of their numbers (ctx.layout, row-major unless set).
const columnMajor = (ctx) => ctx.layout === "column-major";
const layoutOption = (ctx) => (columnMajor(ctx) ? ', { layout: "column-major" }' : "");
const entryLabels = (prefix, n, ctx) => {
  const out = [];
  for (let a = 1; a <= n; a++) for (let b = 1; b <= n; b++) out.push(columnMajor(ctx) ? `${prefix}${b}${a}` : `${prefix}${a}${b}`);
  return out;
};
const matrixOptions = (ctx, o) => {
  const options = {};
  if (columnMajor(ctx)) options.layout = "column-major";
  if (o.orthonormalize) options.orthonormalize = true;
  return Object.keys(options).length ? options : undefined;
};
const davenport = (ctx) => davenportAxes(ctx.dav);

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
    labels: (ctx) => entryLabels("R", 3, ctx),
    build: (v, ctx, o = {}) => columnMajor(ctx)
      ? Rotation.fromMatrix(v, matrixOptions(ctx, o))
      : Rotation.fromMatrix([v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)], matrixOptions(ctx, o)),
    values: (r, ctx) => Array.from(r.toMatrixArray(columnMajor(ctx) ? "column-major" : "row-major")),
    reading: (ctx) => (columnMajor(ctx) ? "column-major" : "row-major"),
    code: (v, ctx, o = {}) => columnMajor(ctx)
      ? `Rotation.fromMatrix(${list(v)}, { layout: "column-major"${o.orthonormalize ? ", orthonormalize: true" : ""} })`
      : `Rotation.fromMatrix([${list(v.slice(0, 3))}, ${list(v.slice(3, 6))}, ${list(v.slice(6, 9))}]` +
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
  mrp: {
    title: "Modified Rodrigues parameters",
    count: 3,
    angles: [],
    labels: () => ["p x", "p y", "p z"],
    build: (v) => Rotation.fromModifiedRodrigues(v),
    values: (r) => Array.from(r.toModifiedRodrigues()),
    reading: () => "",
    code: (v) => `Rotation.fromModifiedRodrigues(${list(v)})`,
  },
  davenport: {
    title: "Davenport angles",
    count: 3,
    angles: [0, 1, 2],
    labels: (ctx) => {
      const { names } = davenport(ctx);
      const primes = ctx.davOrder === "extrinsic" ? ["", "", ""] : ["", "′", "″"];
      return names.map((n, i) => `${["1st", "2nd", "3rd"][i]}: about ${n}${n.length === 1 ? primes[i] : ""}`);
    },
    build: (v, ctx) => Rotation.fromDavenport(davenport(ctx).axes, ctx.davOrder ?? "intrinsic", v, { degrees: deg(ctx) }),
    values: (r, ctx) => Array.from(r.toDavenport(davenport(ctx).axes, ctx.davOrder ?? "intrinsic", { degrees: deg(ctx) }).angles),
    reading: (ctx) => `${ctx.units} ${davenport(ctx).id} ${ctx.davOrder}`,
    code: (v, ctx) => `Rotation.fromDavenport(${JSON.stringify(davenport(ctx).axes)}, ` +
      `${JSON.stringify(ctx.davOrder ?? "intrinsic")}, ${list(v)}${unitOption(ctx)})`,
  },
  matrix4: {
    title: "4×4 matrix",
    count: 16,
    angles: [],
    labels: (ctx) => entryLabels("M", 4, ctx),
    build: (v, ctx, o = {}) => Rotation.fromMatrix4(v, matrixOptions(ctx, o)),
    values: (r, ctx) => Array.from(r.toMatrix4(columnMajor(ctx) ? { layout: "column-major" } : {})),
    reading: (ctx) => (columnMajor(ctx) ? "column-major" : "row-major"),
    code: (v, ctx, o = {}) => `Rotation.fromMatrix4(${list(v)}` +
      (o.orthonormalize ? `, { ${columnMajor(ctx) ? 'layout: "column-major", ' : ""}orthonormalize: true })` : `${layoutOption(ctx)})`),
  },
};

export const FORMAT_IDS = Object.keys(FORMATS);
