// Gimbal lock made visible: the indicator for the chosen sequence and the
// lecture's demonstration (computed by the library when the page loads).
import { Rotation } from "../pkg/index.js";
import { isProper } from "./sequences.js";
import { formatNumber } from "./numbers.js";
import { byId } from "./dom.js";

const NEAR_DEGREES = 3;

/**
 * Update the indicator for a rotation and sequence, in the page's units ("deg" or "rad"); the
 * library says whether and how near it is locked. Gimbal lock is a property of the angles, not
 * an input error: it is shown as a notice (class "locked"), never in the error style.
 */
export function showLock(rotation, seq, units = "deg") {
  const degrees = units !== "rad";
  // The library measures how far the middle angle is from its singular value.
  const { gimbalLock, lockDistance: distance } = rotation.toEuler(seq, { degrees });
  const singular = isProper(seq) ? (degrees ? "0° or 180°" : "0 or π rad") : (degrees ? "±90°" : "±π/2 rad");
  const unit = degrees ? "°" : " rad";
  const status = byId("lock-status");
  status.classList.remove("locked", "near", "free");
  if (gimbalLock) {
    status.classList.add("locked");
    status.textContent = `Gimbal lock: ${seq}'s middle angle is ${singular}, so the first and third axes ` +
      "line up and only their combined turn is fixed; the library returns the third angle as 0.";
  } else if (distance < (degrees ? NEAR_DEGREES : (NEAR_DEGREES * Math.PI) / 180)) {
    status.classList.add("near");
    status.textContent = `Near gimbal lock: the middle angle is ${formatNumber(distance)}${unit} from ${singular}; ` +
      "small rotations swing the first and third angles widely.";
  } else {
    status.classList.add("free");
    status.textContent = `No gimbal lock (the middle angle is ${formatNumber(distance)}${unit} from ${singular}).`;
  }
}

/** The lecture's numbers: ZYX (0, 90°, 0) vs (90°, 89°, 90°), and the same in ZYZ. */
export function showLockDemo() {
  for (const seq of ["ZYX", "ZYZ"]) {
    const p = Rotation.fromEuler(seq, [0, 90, 0], { degrees: true });
    const q = Rotation.fromEuler(seq, [90, 89, 90], { degrees: true });
    byId(`demo-${seq.toLowerCase()}`).textContent = formatNumber(p.angleTo(q, { degrees: true })) + "°";
  }
}
