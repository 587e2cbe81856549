// The gimbal view: three nested rings for the chosen Euler sequence. Ring k
// turns about its own axis (a diameter) and carries the bearings of ring k+1;
// the frames are built by the library (fromAxisAngle and compose). At gimbal
// lock the middle ring lies in the outer ring's plane, and the inner ring's
// axis lines up with the outer ring's.
import { Rotation } from "../pkg/index.js";
import { mul, viewMatrix, projector, trackSize, begin, line } from "./projection.js";
import { axisVector, isIntrinsic } from "./sequences.js";
import { ringStyles, legendText } from "./gimbal-colors.js";

const RADII = [1.0, 0.8, 0.6];
const STEPS = 48;

/** Letters and angles from the outer ring inwards (extrinsic "xyz" = intrinsic "ZYX" reversed). */
function ringOrder(seq, angles) {
  return isIntrinsic(seq)
    ? { letters: seq.split(""), angles: [...angles] }
    : { letters: seq.toUpperCase().split("").reverse(), angles: [...angles].reverse() };
}

export class GimbalView {
  /** legend: the element that says the rings' colours in words. */
  constructor(canvas, legend) {
    this.canvas = canvas;
    this.legend = legend;
    this.state = null;
    trackSize(canvas, () => this.draw());
  }

  /** seq as chosen; angles in radians as the library returned them. */
  show(seq, angles) {
    this.state = { seq, angles };
    this.draw();
  }

  draw() {
    if (!this.state) return;
    const { letters, angles } = ringOrder(this.state.seq, this.state.angles);
    const [ctx, w, h] = begin(this.canvas);
    const project = projector(w, h, 1.25);
    const rings = ringStyles(letters);
    // The rings' colours, for the legend, for tests and tools.
    this.canvas.dataset.rings = rings.map((r) => `${r.letter}:${r.color}${r.dashed ? ":dashed" : ""}`).join(" ");
    if (this.legend) this.legend.textContent = legendText(rings);
    const frames = [];
    let frame = Rotation.identity();
    for (let k = 0; k < 3; k++) {
      frame = frame.compose(Rotation.fromAxisAngle(axisVector(letters[k]), angles[k]));
      frames.push(viewMatrix(frame));
    }
    const items = [];
    for (let k = 0; k < 3; k++) {
      const m = frames[k];
      const u = axisVector(letters[k]);
      // The ring's plane holds its own axis and the next ring's bearing axis.
      const other = k < 2 ? letters[k + 1] : ["X", "Y", "Z"].find((c) => c !== letters[2] && c !== letters[1]);
      const v = axisVector(other);
      const r = RADII[k];
      const { color, dashed } = rings[k];
      for (let s = 0; s < STEPS; s++) {
        if (dashed && s % 2) continue;
        const a0 = (2 * Math.PI * s) / STEPS, a1 = (2 * Math.PI * (s + 1)) / STEPS;
        const p = mul(m, u.map((c, i) => r * (c * Math.cos(a0) + v[i] * Math.sin(a0))));
        const q = mul(m, u.map((c, i) => r * (c * Math.cos(a1) + v[i] * Math.sin(a1))));
        items.push({ depth: (p[2] + q[2]) / 2, paint: () => line(ctx, project(p), project(q), color, 5) });
      }
      for (const sign of [1, -1]) {
        const pin = mul(m, u.map((c) => sign * c * (r + 0.08)));
        const base = mul(m, u.map((c) => sign * c * (r - 0.02)));
        items.push({ depth: pin[2], paint: () => line(ctx, project(base), project(pin), "#444", 3) });
      }
    }
    items.sort((p, q) => p.depth - q.depth).forEach((it) => it.paint());
    drawLegend(ctx, rings, h);
  }
}

/** Along the bottom: a swatch of each ring's line and its place and axis ("outer Z"). */
function drawLegend(ctx, rings, h) {
  ctx.font = "12px system-ui, sans-serif";
  ctx.textBaseline = "middle";
  ctx.textAlign = "left";
  let x = 8;
  const y = h - 10;
  for (const ring of rings) {
    if (ring.dashed) {
      line(ctx, [x, y], [x + 5, y], ring.color, 4);
      line(ctx, [x + 11, y], [x + 16, y], ring.color, 4);
    } else {
      line(ctx, [x, y], [x + 16, y], ring.color, 4);
    }
    const label = `${ring.position} ${ring.letter}`;
    ctx.fillStyle = "#444";
    ctx.fillText(label, x + 22, y);
    x += 30 + ctx.measureText(label).width;
  }
}
