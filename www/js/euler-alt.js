// The other Euler solution. Away from gimbal lock every rotation has exactly two
// angle triples in the library's ranges' neighbourhood: (a, b, c) and, with a
// half turn h (180° or π), (a ± h, ±h − b, c ± h) for Tait–Bryan sequences
// (ZYX: (30, 20, 10) and (−150, 160, −170)) or (a ± h, −b, c ± h) for proper
// ones (ZYZ). Only angle bookkeeping here: the library checks that the pair
// gives the same rotation before it is shown. At gimbal lock there are
// infinitely many solutions, and the page says which combination is fixed.
import { Rotation } from "../pkg/index.js";
import { isProper } from "./sequences.js";
import { formatTuple } from "./numbers.js";

/** a shifted by a half turn into (−h, h]. */
const flip = (a, h) => (a > 0 ? a - h : a + h);

/** The other triple for angles (a, b, c) of a sequence (h: a half turn in their unit). */
export function otherAngles(seq, [a, b, c], h) {
  const middle = isProper(seq) ? -b : (b >= 0 ? h : -h) - b;
  return [flip(a, h), middle, flip(c, h)];
}

/** The sentence under the Euler panel for a rotation, sequence and unit. */
export function otherSolutionText(rotation, seq, degrees) {
  const unit = degrees ? "°" : " rad";
  const h = degrees ? 180 : Math.PI;
  const { angles, gimbalLock } = rotation.toEuler(seq, { degrees });
  if (gimbalLock) {
    // Which combination of the first and third angles is fixed: the library tells,
    // by turning them in opposite directions (the sum kept) and seeing if the rotation stays.
    const d = h / 6;
    const turned = Rotation.fromEuler(seq, [angles[0] + d, angles[1], angles[2] - d], { degrees });
    const kept = turned.equals(rotation, 1e-9) ? "sum" : "difference";
    return `No single other solution: at gimbal lock infinitely many angle triples give this rotation ` +
      `(only the ${kept} of the first and third angles is fixed).`;
  }
  const other = otherAngles(seq, angles, h);
  if (!Rotation.fromEuler(seq, other, { degrees }).equals(rotation, 1e-9)) return "";
  return `The other solution: ${formatTuple(other)}${unit} gives the same rotation.`;
}
