// Drawing helpers shared by the 3D and gimbal views: the fixed camera (a
// Rotation from the library), matrix-times-vector for projecting points, and
// a canvas that tracks its CSS size, and a line.
import { Rotation } from "../pkg/index.js";

let cameraRotation = null;

/**
 * World → view: the view's x is right, y up, z towards the viewer. World z is
 * up on the screen and world x points towards the viewer's lower left.
 */
export function camera() {
  if (!cameraRotation) {
    const tilt = Rotation.fromAxisAngle([1, 0, 0], -70, { degrees: true });
    const turn = Rotation.fromAxisAngle([0, 0, 1], -145, { degrees: true });
    cameraRotation = tilt.compose(turn);
  }
  return cameraRotation;
}

/** Row-major 3×3 (from toMatrix()) times a vector. */
export function mul(m, v) {
  return [0, 1, 2].map((i) => m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
}

/** The view matrix of a rotation: camera · rotation, as rows. */
export function viewMatrix(rotation) {
  return camera().compose(rotation).toMatrix();
}

/** The viewer's distance from the centre, in scene units. */
const DISTANCE = 6;

/**
 * How far from the centre (in scene units at the centre's scale) a point at
 * distance `r` can land on the screen: at most `r·D/√(D² − r²)` (the point
 * turned towards the viewer by z = r²/D), larger than `r` by the perspective.
 */
export function projectedReach(r) {
  return (r * DISTANCE) / Math.sqrt(DISTANCE * DISTANCE - r * r);
}

/**
 * Perspective projection of view coordinates onto the canvas (CSS pixels):
 * every point within `extent` of the centre lands at least `margin` pixels
 * inside the canvas (so a label of that size drawn there is not cut off).
 */
export function projector(width, height, extent, margin = 0) {
  const cx = width / 2, cy = height / 2;
  const scale = Math.max(1, Math.min(width, height) / 2 - margin) / projectedReach(extent);
  const distance = DISTANCE;
  return ([x, y, z]) => {
    const s = (scale * distance) / (distance - z);
    return [cx + x * s, cy - y * s, z];
  };
}

/** Keep a canvas's backing store at its CSS size × devicePixelRatio; calls draw on resize. */
export function trackSize(canvas, draw) {
  const resize = () => {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    draw();
  };
  new ResizeObserver(resize).observe(canvas);
  resize();
}

/** A 2D context scaled to CSS pixels, cleared; returns [ctx, width, height]. */
export function begin(canvas) {
  const ctx = canvas.getContext("2d");
  const ratio = canvas.width / Math.max(1, canvas.clientWidth);
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  const w = canvas.width / ratio, h = canvas.height / ratio;
  ctx.clearRect(0, 0, w, h);
  return [ctx, w, h];
}

/** A round-capped line from screen point `a` to `b`. */
export function line(ctx, a, b, color, width) {
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.lineCap = "round";
  ctx.stroke();
}

/** The body axes' colours: each has a contrast of at least 4.5:1 (WCAG AA for text) with the
 *  canvas background, as its label is text (the green was #2ca02c, 3.3:1; the red #d62728, 4.2:1). */
export const AXIS_COLORS = { x: "#c0191f", y: "#16751a", z: "#1f5fd6" };

/** Where a label goes for a line from a point towards screen direction `direction`
 *  (view x right, y up) ending at `end`: `gap` pixels beyond the end, along the line,
 *  so that a centred label never covers its own line. */
export function labelBeyond(end, direction, gap) {
  const length = Math.hypot(direction[0], direction[1]) || 1;
  return [end[0] + (gap * direction[0]) / length, end[1] - (gap * direction[1]) / length];
}
