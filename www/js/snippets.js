// Export snippets for other libraries, with the current rotation's numbers at
// full precision (shortest round-trip form). Conventions, checked against the
// libraries in www/tests/panels.test.mjs:
// - three.js: Quaternion(x, y, z, w); Euler(x, y, z, order) takes the angle about
//   each axis (radians) and its orders are intrinsic ("ZYX" = R = Rz Ry Rx, the same
//   as our "ZYX"). Extrinsic "xyz" is intrinsic "ZYX" with the same angle about
//   each axis. three.js has no proper Euler orders (ZYZ, …).
// - ROS tf2: setRPY(roll, pitch, yaw) turns about the fixed x, then y, then z:
//   our extrinsic "xyz", which is intrinsic "ZYX" (yaw, pitch, roll) reversed.
//   Quaternions are x, y, z, w.
// - scipy: Rotation.from_quat([x, y, z, w]) (scalar last, its default) and
//   from_euler with the same sequence names as this library.
import { exactNumber } from "./numbers.js";
import { isProper, isIntrinsic } from "./sequences.js";

const n = exactNumber;
const list = (values) => values.map(n).join(", ");

/** three.js order string and angles (radians, about x, y, z) for a sequence, or null. */
export function threeEuler(rotation, seq) {
  if (isProper(seq)) return null;
  const angles = rotation.toEuler(seq).angles;
  const order = isIntrinsic(seq) ? seq : seq.toUpperCase().split("").reverse().join("");
  const about = { X: 0, Y: 0, Z: 0 };
  seq.toUpperCase().split("").forEach((axis, i) => (about[axis] = angles[i]));
  return { order, x: about.X, y: about.Y, z: about.Z };
}

export function threeSnippet(rotation, seq) {
  const [x, y, z, w] = rotation.toQuaternionArray("xyzw");
  const lines = [
    'import * as THREE from "three";',
    "",
    `const q = new THREE.Quaternion(${list([x, y, z, w])}); // x, y, z, w`,
  ];
  const e = threeEuler(rotation, seq);
  if (e) {
    const note = isIntrinsic(seq)
      ? `radians about x, y, z; three.js orders are intrinsic, as ${seq} is`
      : `radians about x, y, z; three.js orders are intrinsic: extrinsic ${seq} is intrinsic ${e.order}`;
    lines.push(`const e = new THREE.Euler(${list([e.x, e.y, e.z])}, ${JSON.stringify(e.order)}); // ${note}`);
  } else {
    lines.push(`// three.js has no ${seq} Euler order (only the six Tait–Bryan orders XYZ, YXZ, ZXY, ZYX, YZX, XZY): use q.`);
  }
  return lines.join("\n") + "\n";
}

/** roll, pitch, yaw (radians): extrinsic x, y, z angles, i.e. intrinsic ZYX reversed. */
export function rollPitchYaw(rotation) {
  return rotation.toEuler("xyz").angles;
}

export function rosSnippet(rotation) {
  const [roll, pitch, yaw] = rollPitchYaw(rotation);
  const [x, y, z, w] = rotation.toQuaternionArray("xyzw");
  return [
    "// ROS (C++, tf2): roll about fixed x, then pitch about fixed y, then yaw about fixed z (radians),",
    "// i.e. intrinsic ZYX (yaw, pitch, roll)",
    "#include <tf2/LinearMath/Quaternion.h>",
    "tf2::Quaternion q;",
    `q.setRPY(${list([roll, pitch, yaw])});`,
    `// the same quaternion: q.setValue(${list([x, y, z, w])}); // x, y, z, w`,
    "",
    "# ROS (Python, tf_transformations / geometry_msgs)",
    `# quaternion_from_euler(${list([roll, pitch, yaw])})  # roll, pitch, yaw; axes="sxyz"`,
    `# Quaternion(x=${n(x)}, y=${n(y)}, z=${n(z)}, w=${n(w)})`,
  ].join("\n") + "\n";
}

export function scipySnippet(rotation, seq) {
  const [x, y, z, w] = rotation.toQuaternionArray("xyzw");
  const angles = rotation.toEuler(seq, { degrees: true }).angles;
  return [
    "import numpy as np",
    "from scipy.spatial.transform import Rotation",
    "",
    `r = Rotation.from_quat([${list([x, y, z, w])}])  # x, y, z, w (scalar last)`,
    `r_euler = Rotation.from_euler(${JSON.stringify(seq)}, [${list(angles)}], degrees=True)  # the same rotation`,
    `matrix = np.array([${rotation.toMatrix().map((row) => `[${list(row)}]`).join(", ")}])  # r.as_matrix()`,
  ].join("\n") + "\n";
}
