// "Copy as code": the JS calls that reproduce the current conversion, with
// the library's answers as comments (full precision).
import { FORMATS } from "./formats.js";
import { exactNumber } from "./numbers.js";
import { davenportAxes } from "./davenport-axes.js";
import { poseCode } from "./pose-code.js";

function show(x) {
  if (typeof x === "number") return exactNumber(x);
  if (typeof x === "string") return JSON.stringify(x);
  if (typeof x === "boolean") return String(x);
  if (Array.isArray(x) || ArrayBuffer.isView(x)) return "[" + Array.from(x, show).join(", ") + "]";
  return "{ " + Object.entries(x).map(([k, v]) => `${k}: ${show(v)}`).join(", ") + " }";
}

/**
 * source: { kind, values, orthonormalize }; ab: { a: {format, values}, b: ..., t };
 * rotation: the current Rotation (for the answers); pose: the pose card's PosePanel.forCode()
 * (null while its translation is zero: no RigidTransform lines then).
 */
export function codeFor({ source, ctx, ab, rotation, pose = null }) {
  const lines = [`import { Rotation${pose ? ", RigidTransform" : ""} } from "rotations";`, ""];
  if (source.kind === "slerp" || source.kind === "difference" || source.kind === "composition") {
    lines.push(`const a = ${FORMATS[ab.a.format].code(ab.a.values, ctx)};`);
    lines.push(`const b = ${FORMATS[ab.b.format].code(ab.b.values, ctx)};`);
    lines.push(source.kind === "slerp" ? `const r = a.slerp(b, ${exactNumber(ab.t)});`
      : source.kind === "composition" ? "const r = a.compose(b); // a · b: b first, then a" : "const r = a.difference(b); // a⁻¹ · b");
  } else {
    const o = { orthonormalize: source.orthonormalize };
    lines.push(`const r = ${FORMATS[source.kind].code(source.values, ctx, o)};`);
  }
  lines.push("");
  const opt = ctx.units === "deg" ? "{ degrees: true }" : "";
  const deg = { degrees: ctx.units === "deg" };
  const calls = [
    ["r.toQuaternion()", rotation.toQuaternion()],
    ["r.toMatrix()", rotation.toMatrix()],
    [`r.toAxisAngle(${opt})`, rotation.toAxisAngle(deg)],
    [`r.toRotationVector(${opt})`, rotation.toRotationVector(deg)],
    [`r.toEuler(${JSON.stringify(ctx.seq)}${opt ? ", " + opt : ""})`, rotation.toEuler(ctx.seq, deg)],
    ["r.toModifiedRodrigues()", rotation.toModifiedRodrigues()],
  ];
  const { axes } = davenportAxes(ctx.dav);
  const order = ctx.davOrder ?? "intrinsic";
  calls.push([`r.toDavenport(${JSON.stringify(axes)}, ${JSON.stringify(order)}${opt ? ", " + opt : ""})`, rotation.toDavenport(axes, order, deg)]);
  const columns = ctx.layout === "column-major";
  if (columns) calls.push(['r.toMatrixArray("column-major")', rotation.toMatrixArray("column-major")]);
  calls.push([`r.toMatrix4(${columns ? '{ layout: "column-major" }' : ""})`, rotation.toMatrix4(columns ? { layout: "column-major" } : {})]);
  for (const [call, answer] of calls) lines.push(`${call}; // ${show(answer)}`);
  if (pose) lines.push("", ...poseCode(pose, ctx));
  return lines.join("\n") + "\n";
}
