// Copy as code, the pose part: the RigidTransform calls that reproduce the pose
// card (RigidTransform.fromComponents(t, r) of the code's rotation r), with the
// library's answers as comments at full precision. No math here: the answers
// are the given transform's.
import { exactNumber } from "./numbers.js";

const list = (values) => "[" + Array.from(values, exactNumber).join(", ") + "]";

/** The answer of call() as a comment, or the library's error where it refuses. */
function answer(call) {
  try {
    return list(call());
  } catch (err) {
    return `${err.constructor?.name ?? "Error"}: ${err.message ?? err}`;
  }
}

/**
 * The lines for a pose: { translation, transform (the RigidTransform), point (the vector of
 * "Rotate a vector", or null) } under the page's settings ctx ({ layout, order }).
 */
export function poseCode({ translation, transform, point }, ctx) {
  const layout = ctx.layout === "column-major" ? '{ layout: "column-major" }' : "";
  const order = ctx.order === "wxyz" ? '{ order: "wxyz" }' : "";
  const lines = [
    `const pose = RigidTransform.fromComponents(${list(translation)}, r); // x ↦ R x + t: r acts first`,
    `pose.toMatrix4(${layout}); // ${answer(() => transform.toMatrix4(layout ? { layout: "column-major" } : {}))}`,
    `pose.toDualQuaternion(${order}); // ${answer(() => transform.toDualQuaternion(order ? { order: "wxyz" } : {}))}`,
    `pose.toExpCoords(); // ${answer(() => transform.toExpCoords())}`,
  ];
  if (point) lines.push(`pose.apply(${list(point)}); // ${answer(() => transform.apply(point))}`);
  return lines;
}
