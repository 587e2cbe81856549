// The 3D view: a small airplane (nose +x, left wing +y, fin +z) with its body
// axes, drawn with canvas 2D, and an arcball. The page's only own geometry is
// turning two mouse positions into an axis and an angle; the rotation itself
// is composed by the library.
import { Rotation } from "../pkg/index.js";
import { camera, mul, viewMatrix, projector, trackSize, begin, line, labelBeyond, AXIS_COLORS } from "./projection.js";

const N = [1.1, 0, 0], E = [-1.0, 0, 0.06];
const T = [0.25, 0, 0.16], B = [0.25, 0, -0.12], L = [0.25, 0.14, 0], R = [0.25, -0.14, 0];
const BODY = [200, 200, 205];
const FACES = [
  ...[[N, T, L], [N, L, B], [N, B, R], [N, R, T], [E, L, T], [E, B, L], [E, R, B], [E, T, R]]
    .map((pts) => ({ pts, rgb: BODY })),
  { pts: [[0.35, 0.1, 0], [-0.2, 1.0, 0], [-0.4, 1.0, 0], [-0.25, 0.1, 0]], rgb: [240, 160, 50] },
  { pts: [[0.35, -0.1, 0], [-0.2, -1.0, 0], [-0.4, -1.0, 0], [-0.25, -0.1, 0]], rgb: [110, 120, 140] },
  { pts: [[-0.55, 0, 0.08], [-0.9, 0, 0.55], [-1.05, 0, 0.55], [-0.95, 0, 0.06]], rgb: [90, 140, 230] },
  { pts: [[-0.7, 0.03, 0.04], [-0.95, 0.4, 0.04], [-1.05, 0.4, 0.04], [-0.98, 0.03, 0.04]], rgb: [240, 160, 50] },
  { pts: [[-0.7, -0.03, 0.04], [-0.95, -0.4, 0.04], [-1.05, -0.4, 0.04], [-0.98, -0.03, 0.04]], rgb: [110, 120, 140] },
];
/** The body axes' length, where their labels sit, and the pixels a label needs around that point. */
export const AXIS_LENGTH = 1.45, LABEL_AT = 1.6, LABEL_MARGIN = 12;

/** The world triad (lower left): its axes' length and the gap from an axis's end to its label, in pixels. */
export const TRIAD_LENGTH = 22, TRIAD_LABEL_GAP = 8;

/** The projection of the 3D view for a canvas of `w` × `h` CSS pixels: the axis labels fit. */
export function viewProjector(w, h) {
  return projector(w, h, LABEL_AT, LABEL_MARGIN);
}

const LIGHT = (() => { const l = [-0.3, 0.5, 0.8], n = Math.hypot(...l); return l.map((x) => x / n); })();

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

export class View3D {
  /**
   * getRotation() → the Rotation to show; onRotate(rotation) is given each new one (a view
   * without onRotate is not interactive); getGhosts() → [{ rotation, label }]: rotations
   * drawn faintly behind the body, each labelled at its nose.
   */
  constructor(canvas, { getRotation, onRotate, getGhosts = () => [] }) {
    this.canvas = canvas;
    this.getRotation = getRotation;
    this.onRotate = onRotate;
    this.getGhosts = getGhosts;
    this.drag = null;
    if (!onRotate) {
      trackSize(canvas, () => this.draw());
      return;
    }
    canvas.addEventListener("pointerdown", (e) => this.down(e));
    canvas.addEventListener("pointermove", (e) => this.move(e));
    canvas.addEventListener("pointerup", () => (this.drag = null));
    canvas.addEventListener("pointercancel", () => (this.drag = null));
    canvas.addEventListener("keydown", (e) => this.key(e));
    trackSize(canvas, () => this.draw());
  }

  draw() {
    const rotation = this.getRotation();
    if (!rotation) return;
    const [ctx, w, h] = begin(this.canvas);
    const project = viewProjector(w, h);
    const ghosts = this.getGhosts();
    for (const ghost of ghosts) drawGhost(ctx, project, ghost);
    // What is drawn, for tests and tools: the body's and the ghosts' quaternions (x, y, z, w).
    this.canvas.dataset.body = quaternionText(rotation);
    this.canvas.dataset.ghosts = ghosts.map((g) => `${g.label}:${quaternionText(g.rotation)}`).join(" ");
    const m = viewMatrix(rotation);
    const items = [];
    for (const face of FACES) {
      const v = face.pts.map((p) => mul(m, p));
      const n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
      const len = Math.hypot(...n) || 1;
      const shade = 0.45 + 0.55 * Math.abs(dot(n, LIGHT)) / len;
      const depth = v.reduce((s, p) => s + p[2], 0) / v.length;
      const color = `rgb(${face.rgb.map((c) => Math.round(c * shade)).join(",")})`;
      items.push({ depth, paint: () => polygon(ctx, v.map(project), color) });
    }
    // Body axes, cut in pieces so that the painter's sort interleaves them with the faces.
    for (const [i, name] of ["x", "y", "z"].entries()) {
      const tip = [0, 1, 2].map((k) => (k === i ? AXIS_LENGTH : 0));
      for (let s = 0; s < 6; s++) {
        const a = mul(m, tip.map((c) => (c * s) / 6)), b = mul(m, tip.map((c) => (c * (s + 1)) / 6));
        items.push({ depth: (a[2] + b[2]) / 2, paint: () => line(ctx, project(a), project(b), AXIS_COLORS[name], 3) });
      }
    }
    items.sort((p, q) => p.depth - q.depth).forEach((it) => it.paint());
    ctx.font = "bold 15px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (const [i, name] of ["x", "y", "z"].entries()) {
      const [x, y] = project(mul(m, [0, 1, 2].map((k) => (k === i ? LABEL_AT : 0))));
      ctx.fillStyle = AXIS_COLORS[name];
      ctx.fillText(name, x, y);
    }
    for (const ghost of ghosts) labelGhost(ctx, project, ghost);
    this.drawWorldTriad(ctx, h);
  }

  drawWorldTriad(ctx, h) {
    const c = camera().toMatrix();
    const origin = [34, h - 34];
    ctx.font = "11px system-ui, sans-serif";
    for (const [i, name] of ["X", "Y", "Z"].entries()) {
      const v = mul(c, [0, 1, 2].map((k) => (k === i ? TRIAD_LENGTH : 0)));
      const end = [origin[0] + v[0], origin[1] - v[1]];
      line(ctx, origin, end, "#888", 1.5);
      const [x, y] = labelBeyond(end, v, TRIAD_LABEL_GAP);
      ctx.fillStyle = "#666";
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText(name, x, y);
    }
  }

  /** Shoemake's mapping of a pointer position onto the unit sphere (view coordinates). */
  spherePoint(e) {
    const rect = this.canvas.getBoundingClientRect();
    const r = Math.min(rect.width, rect.height) / 2.2;
    const x = (e.clientX - rect.left - rect.width / 2) / r;
    const y = (rect.top + rect.height / 2 - e.clientY) / r;
    const d = x * x + y * y;
    return d <= 1 ? [x, y, Math.sqrt(1 - d)] : [x / Math.sqrt(d), y / Math.sqrt(d), 0];
  }

  down(e) {
    if (e.button !== 0 || !this.getRotation()) return;
    this.canvas.setPointerCapture(e.pointerId);
    this.canvas.focus();
    this.drag = { p0: this.spherePoint(e), r0: this.getRotation() };
  }

  move(e) {
    if (!this.drag) return;
    const p1 = this.spherePoint(e);
    const axis = cross(this.drag.p0, p1);
    const s = Math.hypot(...axis);
    if (s < 1e-9) return;
    this.turn(axis, Math.atan2(s, dot(this.drag.p0, p1)), this.drag.r0);
  }

  /** Rotate `start` by angle (radians) about an axis given in view coordinates. */
  turn(viewAxis, angle, start) {
    const step = Rotation.fromAxisAngle(camera().inverse().apply(viewAxis), angle);
    this.onRotate(step.compose(start));
  }

  key(e) {
    const axes = {
      ArrowLeft: [0, -1, 0], ArrowRight: [0, 1, 0], ArrowUp: [-1, 0, 0], ArrowDown: [1, 0, 0],
      PageUp: [0, 0, 1], PageDown: [0, 0, -1],
    };
    const axis = axes[e.key];
    if (!axis || !this.getRotation()) return;
    e.preventDefault();
    this.turn(axis, ((e.shiftKey ? 1 : 5) * Math.PI) / 180, this.getRotation());
  }
}

const quaternionText = (r) => Array.from(r.toQuaternionArray("xyzw"), (x) => Number(x.toPrecision(6))).join(",");

/** A ghost: the body's faces and axes, faint, painted before (behind) the body. */
function drawGhost(ctx, project, { rotation }) {
  const m = viewMatrix(rotation);
  const faces = FACES.map((face) => {
    const v = face.pts.map((p) => mul(m, p));
    return { v, depth: v.reduce((s, p) => s + p[2], 0) / v.length, rgb: face.rgb };
  }).sort((p, q) => p.depth - q.depth);
  ctx.save();
  ctx.globalAlpha = 0.22;
  for (const f of faces) polygon(ctx, f.v.map(project), `rgb(${f.rgb.join(",")})`);
  ctx.globalAlpha = 0.55;
  for (const [i, name] of ["x", "y", "z"].entries()) {
    const tip = mul(m, [0, 1, 2].map((k) => (k === i ? AXIS_LENGTH : 0)));
    line(ctx, project([0, 0, 0]), project(tip), AXIS_COLORS[name], 1.5);
  }
  ctx.restore();
}

/** A ghost's label beyond its nose, on a white halo so that it reads over any line. */
function labelGhost(ctx, project, { rotation, label }) {
  const [x, y] = project(mul(viewMatrix(rotation), [1.3, 0, 0]));
  ctx.font = "bold 14px system-ui, sans-serif";
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 4;
  ctx.strokeStyle = "rgba(255,255,255,0.9)";
  ctx.strokeText(label, x, y);
  ctx.fillStyle = "#333";
  ctx.fillText(label, x, y);
}

function polygon(ctx, pts, fill) {
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.closePath();
  ctx.fillStyle = fill;
  ctx.fill();
  ctx.strokeStyle = "rgba(0,0,0,0.35)";
  ctx.lineWidth = 0.8;
  ctx.stroke();
}
