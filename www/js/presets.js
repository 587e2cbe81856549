// Presets: every worked example of the lecture (DESIGN.md) and two bad
// matrices. Each is a page state, like a link; values may be text such as
// "pi/2", which the fields read as typed.
const H = Math.SQRT1_2;

export const PRESETS = [
  {
    id: "difference",
    title: "Differencing k1 = (π/2, 0, 0), k2 = (0, π/2, 0)",
    text: "In radians: R1ᵀR2 = [[0,0,1],[−1,0,0],[0,−1,0]], 2π/3 rad (2.0944 rad) about (−1, 1, −1)/√3. " +
      "Subtracting the vectors gives |k2 − k1| = π/√2 = 2.2214 rad, which is wrong.",
    state: {
      units: "rad", seq: "ZYX", from: "difference",
      a: { format: "rotvec", values: ["pi/2", "0", "0"] },
      b: { format: "rotvec", values: ["0", "pi/2", "0"] }, t: 0,
    },
  },
  {
    id: "rotate-x",
    title: "Rotate (1, 0, 0) by q = (1/√2, (0, 1/√2, 0))",
    text: "The result is (0, 0, −1): see “Rotate a vector”. The quaternion is in the lecture's order w, x, y, z.",
    state: { units: "deg", order: "wxyz", from: "quat", r: [H, 0, H, 0], vec: [1, 0, 0] },
  },
  {
    id: "wrap",
    title: "(0, 0, 179°) and (0, 0, −179°) are 2° apart",
    text: "As rotation vectors they look 358° apart; the slider takes the short way through 180°.",
    state: {
      units: "deg", from: "rotvec", r: [0, 0, 179],
      a: { format: "rotvec", values: [0, 0, 179] }, b: { format: "rotvec", values: [0, 0, -179] }, t: 0,
    },
  },
  {
    id: "gimbal-zyx",
    title: "Gimbal lock: ZYX (0, 90°, 0) and (90°, 89°, 90°) are 1° apart",
    text: "Their angles differ by 90° but the rotations by 1°: at pitch 90° roll and yaw turn about the same axis.",
    state: {
      units: "deg", seq: "ZYX", from: "euler", r: [0, 90, 0],
      a: { format: "euler", values: [0, 90, 0] }, b: { format: "euler", values: [90, 89, 90] }, t: 0,
    },
  },
  {
    id: "gimbal-zyz",
    title: "The same numbers as ZYZ are far apart",
    text: "ZYZ locks at a middle angle of 0 or 180°, not 90°.",
    state: {
      units: "deg", seq: "ZYZ", from: "euler", r: [0, 90, 0],
      a: { format: "euler", values: [0, 90, 0] }, b: { format: "euler", values: [90, 89, 90] }, t: 0,
    },
  },
  {
    id: "negated",
    title: "q and −q are the same rotation",
    text: "(−½, −½, −½, −½) is read back as (½, ½, ½, ½): 120° about (1, 1, 1)/√3; A and B are 0° apart.",
    state: {
      units: "deg", order: "xyzw", from: "quat", r: [-0.5, -0.5, -0.5, -0.5],
      a: { format: "quat", values: [0.5, 0.5, 0.5, 0.5] }, b: { format: "quat", values: [-0.5, -0.5, -0.5, -0.5] }, t: 0,
    },
  },
  {
    id: "reflection",
    title: "A reflection matrix (refused)",
    text: "det = −1: no rotation; the library says so.",
    state: { units: "deg", from: "matrix", r: [1, 0, 0, 0, 1, 0, 0, 0, -1] },
  },
  {
    id: "drifted",
    title: "A drifted matrix (use the nearest rotation)",
    text: "Not orthogonal: the library refuses it and offers the nearest rotation.",
    state: { units: "deg", from: "matrix", r: [1, 0.1, 0, 0, 1, 0, 0, 0, 1] },
  },
];
