// The axes the Davenport panel offers: the three.js-friendly default x, y, z
// (three.js's Euler order "XYZ" is intrinsic x, y, z), the other basis-axis
// triples, and two with an oblique third axis, which only Davenport angles can
// express. The second axis is perpendicular to the first and to the third, as
// Davenport angles need. Names only, no math: the library does the rest.

const BASIS = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const XZ = [1, 0, 1]; // (x + z)/√2: the library normalises each axis

function triple(letters) {
  return { id: letters, names: letters.split(""), axes: letters.split("").map((c) => BASIS[c]) };
}

const LETTERS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

/** The offered axes: id (in the link), names (for labels), axes (for the library). */
export const DAVENPORT_AXES = [
  ...LETTERS.map(triple),
  { id: "zy-xz", names: ["z", "y", "(x+z)/√2"], axes: [BASIS.z, BASIS.y, XZ] },
  { id: "xy-xz", names: ["x", "y", "(x+z)/√2"], axes: [BASIS.x, BASIS.y, XZ] },
];
export const DAVENPORT_AXES_IDS = DAVENPORT_AXES.map((a) => a.id);
export const DEFAULT_DAVENPORT_AXES = "xyz";
export const DAVENPORT_ORDERS = ["intrinsic", "extrinsic"];

/** The entry for an id (the default for an unknown one). */
export function davenportAxes(id) {
  return DAVENPORT_AXES.find((a) => a.id === id) ?? DAVENPORT_AXES[0];
}
