// The SLERP panel: rotations A and B (each in a chosen format), the angle
// between them, their difference A⁻¹·B and composition A·B, and t with a slider and a play button.
import { Rotation } from "../pkg/index.js";
import { RotationInput } from "./rotation-input.js";
import { FORMATS } from "./formats.js";
import { formatNumber, formatTuple } from "./numbers.js";
import { byId, el, say } from "./dom.js";

const PLAY_SECONDS = 2.5; // one sweep from A to B

export class SlerpPanel {
  /** hooks: getCtx, getCurrent, onChange (A or B edited), onSlide (t moved), onShowDifference, onShowComposition */
  constructor(hooks) {
    this.hooks = hooks;
    this.rot = { a: Rotation.identity(), b: Rotation.identity() };
    this.values = { a: [0, 0, 0], b: [0, 0, 0] };
    // The numbers of A and B as typed (or loaded), with the settings they were read in.
    this.typed = { a: null, b: null };
    this.inputs = {};
    for (const which of ["a", "b"]) {
      const select = byId(`${which}-format`);
      const input = new RotationInput(byId(`rot-${which}`), {
        format: select.value, idPrefix: which, getCtx: hooks.getCtx,
        onChange: (rotation, values, options = {}) => {
          this.rot[which] = rotation;
          this.values[which] = values;
          // options.typed: the numbers as typed under other settings (changed during the edit).
          this.typed[which] = { format: input.format, ...(options.typed ?? { values, reading: FORMATS[input.format].reading(hooks.getCtx()) }) };
          this.update();
          hooks.onChange();
        },
        onRevert: () => this.rerender(which, true),
        // While the edit is invalid, the results show A or B from before it (not a half-typed prefix).
        onEditStart: () => { this.editStart = { which, rot: this.rot[which], values: this.values[which], typed: this.typed[which] }; },
        onInvalid: () => {
          const start = this.editStart;
          if (start?.which !== which || this.rot[which] === start.rot) return;
          this.rot[which] = start.rot;
          this.typed[which] = start.typed;
          this.values[which] = this.typedValues(which) ?? FORMATS[input.format].values(start.rot, hooks.getCtx());
          this.update();
          hooks.onChange();
        },
      });
      this.inputs[which] = input;
      select.addEventListener("change", () => {
        input.setFormat(select.value);
        this.rerender(which, true);
        this.update();
        hooks.onChange();
      });
      byId(`${which}-from-current`).addEventListener("click", () => {
        input.fill(FORMATS[input.format].values(hooks.getCurrent(), hooks.getCtx()));
      });
    }
    this.slider = byId("t");
    this.slider.addEventListener("input", () => this.slide(Number(this.slider.value)));
    this.playButton = byId("play");
    this.playButton.addEventListener("click", () => (this.playing ? this.stop() : this.play()));
    byId("show-difference").addEventListener("click", () => hooks.onShowDifference());
    byId("show-composition").addEventListener("click", () => hooks.onShowComposition());
    this.t = Number(this.slider.value);
    this.update();
  }

  /** The rotation a source kind stands for: "slerp" (A slerp B at t), "difference" (A⁻¹ B)
   *  or "composition" (A B). */
  compute(kind) {
    if (kind === "composition") return this.rot.a.compose(this.rot.b);
    return kind === "difference" ? this.rot.a.difference(this.rot.b) : this.rot.a.slerp(this.rot.b, this.t);
  }

  /** Show A or B again in the current units/order/sequence (unless an edit is pending). */
  rerender(which, force = false) {
    const input = this.inputs[which];
    input.relabel();
    if (input.render(this.rot[which], { force })) {
      // Back under the settings the numbers were typed in: the numbers as typed (a units
      // round trip must not turn 60 into 59.999999999999986); otherwise the new reading.
      const format = FORMATS[input.format], ctx = this.hooks.getCtx(), typed = this.typed[which];
      this.values[which] = typed && typed.format === input.format && typed.reading === format.reading(ctx)
        ? typed.values
        : format.values(this.rot[which], ctx);
    }
  }

  /** A's or B's numbers as typed, if they were typed in the current settings and format (else null). */
  typedValues(which) {
    const format = FORMATS[this.inputs[which].format], typed = this.typed[which];
    return typed && typed.format === this.inputs[which].format && typed.reading === format.reading(this.hooks.getCtx())
      ? typed.values : null;
  }

  ctxChanged() {
    this.rerender("a");
    this.rerender("b");
    this.update();
  }

  /**
   * Load A, B and t from a link or preset (values may be numbers or text like
   * "pi/2"); returns the library's message if it refuses A or B, else null.
   */
  load({ a, b, t }) {
    let problem = null;
    for (const [which, spec] of [["a", a], ["b", b]]) {
      byId(`${which}-format`).value = spec.format;
      this.inputs[which].setFormat(spec.format);
      this.rot[which] = Rotation.identity();
      if (!this.inputs[which].fill(spec.values) && !problem) {
        problem = `${which.toUpperCase()}: ${this.inputs[which].errorEl.textContent}`;
      }
    }
    this.setT(t);
    this.update();
    return problem;
  }

  state() {
    const spec = (w) => ({ format: this.inputs[w].format, values: this.values[w] });
    return { a: spec("a"), b: spec("b"), t: this.t };
  }

  setT(t) {
    this.t = t;
    this.slider.value = String(t);
    byId("t-value").textContent = formatNumber(t);
  }

  slide(t) {
    this.setT(t);
    this.hooks.onSlide();
  }

  play() {
    this.playing = true;
    this.playButton.textContent = "Pause";
    this.playButton.setAttribute("aria-pressed", "true");
    let last = null, direction = this.t >= 1 ? -1 : 1;
    const frame = (now) => {
      if (!this.playing) return;
      if (last !== null) {
        let t = this.t + (direction * (now - last)) / (1000 * PLAY_SECONDS);
        if (t >= 1) { t = 1; direction = -1; }
        if (t <= 0) { t = 0; direction = 1; }
        this.slide(Math.round(t * 1000) / 1000);
      }
      last = now;
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  stop() {
    this.playing = false;
    this.playButton.textContent = "Play";
    this.playButton.setAttribute("aria-pressed", "false");
  }

  /** The angle between A and B, their difference, and the wrong answer by subtraction. */
  update() {
    const ctx = this.hooks.getCtx();
    const degrees = ctx.units === "deg";
    const unit = degrees ? "°" : " rad";
    const { a, b } = this.rot;
    byId("ab-angle").textContent = formatNumber(a.angleTo(b, { degrees })) + unit;
    // The difference A⁻¹·B and the composition A·B (B acts first), as angle, axis and matrix.
    for (const [r, textId, matrixId] of [[a.difference(b), "ab-difference", "ab-matrix"], [a.compose(b), "ab-composition", "ab-compose-matrix"]]) {
      const { axis, angle } = r.toAxisAngle({ degrees });
      byId(textId).textContent = `${formatNumber(angle)}${unit} about ${formatTuple(axis)}`;
      const rows = r.toMatrix().map((row) => el("tr", {}, ...row.map((x) => el("td", {}, formatNumber(x)))));
      byId(matrixId).replaceChildren(...rows);
    }
    // The wrong answer by subtraction, where it is one: both as rotation vectors, and
    // |kB − kA| not the angle between them as shown (for A = identity it is the angle).
    const bothVectors = this.inputs.a.format === "rotvec" && this.inputs.b.format === "rotvec";
    const [ka, kb] = [this.values.a, this.values.b];
    const naive = bothVectors ? Math.hypot(kb[0] - ka[0], kb[1] - ka[1], kb[2] - ka[2]) : NaN;
    if (bothVectors && formatNumber(naive) !== formatNumber(a.angleTo(b, { degrees }))) {
      say(byId("ab-naive"), `Subtracting the rotation vectors instead would give |kB − kA| = ` +
        `${formatNumber(naive)}${unit}: not the angle between the rotations.`);
    } else {
      say(byId("ab-naive"), "");
    }
  }
}
