// The gimbal's ring colours and their legend. A ring takes its axis's colour; in a
// symmetric sequence (ZYZ, XYX, …) the inner ring turns about the same axis as the
// outer one, so it takes a second colour of its own and is drawn dashed, and the
// legend names each ring. Every colour has at least 3:1 contrast with the canvas
// background (#eef1f6 at its darkest): purple 6.2:1, orange 4.3:1.
import { AXIS_COLORS } from "./projection.js";

/** The second colour of an axis, for a ring about an axis that an outer ring already uses. */
export const SECOND_AXIS_COLORS = { x: "#8e24aa", y: "#b35900", z: "#b35900" };

/** Colour names, for the legend in words. */
export const COLOR_NAMES = {
  [AXIS_COLORS.x]: "red", [AXIS_COLORS.y]: "green", [AXIS_COLORS.z]: "blue",
  [SECOND_AXIS_COLORS.x]: "purple", [SECOND_AXIS_COLORS.y]: "orange",
};

const POSITIONS = ["outer", "middle", "inner"];

/**
 * The three rings from the outer one inwards, for their axis letters ("ZYZ"):
 * [{ letter, color, dashed, position }]; a ring about an axis used by an outer ring is
 * dashed in that axis's second colour.
 *
 * @example
 * ringStyles(["Z", "Y", "Z"]).map((r) => r.color); // ["#1f5fd6", "#16751a", "#b35900"]
 */
export function ringStyles(letters) {
  return letters.map((letter, k) => {
    const axis = letter.toLowerCase();
    const repeated = letters.slice(0, k).includes(letter);
    return { letter, color: repeated ? SECOND_AXIS_COLORS[axis] : AXIS_COLORS[axis], dashed: repeated, position: POSITIONS[k] };
  });
}

/** The legend in words: "Rings from outer to inner: Z (blue), Y (green), Z (orange, dashed)." */
export function legendText(rings) {
  const parts = rings.map((r) => `${r.position} ${r.letter} (${COLOR_NAMES[r.color]}${r.dashed ? ", dashed" : ""})`);
  return `Rings: ${parts.join(", ")}.`;
}
