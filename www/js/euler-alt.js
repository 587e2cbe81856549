// The other Euler solution, under the Euler panel. Away from gimbal lock every
// rotation has two angle triples (ZYX: (30, 20, 10) and (−150, 160, −170)); the
// library gives the other (r.toEulerAlternative). At gimbal lock there are
// infinitely many solutions, and the page says which combination is fixed.
import { Rotation } from "../pkg/index.js";
import { formatTuple } from "./numbers.js";

/** The sentence under the Euler panel for a rotation, sequence and unit. */
export function otherSolutionText(rotation, seq, degrees) {
  const unit = degrees ? "°" : " rad";
  const h = degrees ? 180 : Math.PI;
  const { angles } = rotation.toEuler(seq, { degrees });
  const other = rotation.toEulerAlternative(seq, { degrees });
  if (other === null) {
    // Which combination of the first and third angles is fixed: the library tells,
    // by turning them in opposite directions (the sum kept) and seeing if the rotation stays.
    const d = h / 6;
    const turned = Rotation.fromEuler(seq, [angles[0] + d, angles[1], angles[2] - d], { degrees });
    const kept = turned.equals(rotation, 1e-9) ? "sum" : "difference";
    return `No single other solution: at gimbal lock infinitely many angle triples give this rotation ` +
      `(only the ${kept} of the first and third angles is fixed).`;
  }
  return `The other solution: ${formatTuple(other)}${unit} gives the same rotation.`;
}
