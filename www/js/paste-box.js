// The paste box: one text box that takes a whole rotation (a list, a numpy array,
// MATLAB output, a 4×4), reads its numbers (paste.js), guesses the format from their
// count, asks when the count is ambiguous (3: Euler angles or a rotation vector), and
// fills the matching panel, which builds the rotation through the library as if the
// numbers had been typed there. A 4×4 is read by Rotation.fromMatrix4.
import { Rotation } from "../pkg/index.js";
import { readPaste, rowMajor3, matrix4Reading, PasteError } from "./paste.js";
import { formatTuple } from "./numbers.js";
import { byId, say } from "./dom.js";

const unitsWord = (ctx) => (ctx.units === "deg" ? "degrees" : "radians");
const orderWords = (order) => order.split("").join(", ");
const LAYOUT_WORDS = { "row-major": "row by row (row-major)", "column-major": "column by column (column-major)" };

export class PasteBox {
  /**
   * hooks: getCtx() → { units, order, seq }; fill(kind, values) → true when the panel
   * took the numbers (else it shows why).
   */
  constructor(hooks) {
    this.hooks = hooks;
    this.text = byId("paste-text");
    this.status = byId("paste-status");
    this.choices = byId("paste-choices");
    this.eulerButton = byId("paste-as-euler");
    this.rotvecButton = byId("paste-as-rotvec");
    this.orderButton = byId("paste-other-order");
    this.pending = null;
    this.text.addEventListener("input", () => this.read());
    for (const r of document.querySelectorAll("input[name=paste-layout]")) {
      r.addEventListener("change", () => { if (this.pending && this.pending.numbers.length >= 9) this.read(); });
    }
    this.eulerButton.addEventListener("click", () => this.apply("euler"));
    this.rotvecButton.addEventListener("click", () => this.apply("rotvec"));
    this.orderButton.addEventListener("click", () => {
      const ctx = this.hooks.getCtx();
      // The page's own quaternion-order switch, as if clicked.
      const radio = document.querySelector(`input[name=order][value=${ctx.order === "xyzw" ? "wxyz" : "xyzw"}]`);
      radio.checked = true;
      radio.dispatchEvent(new Event("change"));
      this.apply("quat");
    });
  }

  get layout() {
    return document.querySelector("input[name=paste-layout]:checked")?.value ?? "row-major";
  }

  /** Read the box: fill a panel, ask which format, or say what is wrong. */
  read() {
    this.choices.hidden = true;
    this.orderButton.hidden = true;
    this.pending = null;
    if (this.text.value.trim() === "") {
      this.tell("");
      return;
    }
    let paste;
    try {
      paste = readPaste(this.text.value);
    } catch (err) {
      if (!(err instanceof PasteError)) throw err;
      this.tell(err.message, true);
      return;
    }
    this.pending = paste;
    if (paste.formats.length === 1) {
      this.apply(paste.formats[0]);
    } else {
      const ctx = this.hooks.getCtx();
      this.eulerButton.textContent = `Euler angles (${ctx.seq}, ${unitsWord(ctx)})`;
      this.rotvecButton.textContent = `Rotation vector (${unitsWord(ctx)})`;
      this.choices.hidden = false;
      this.tell("3 numbers: Euler angles or a rotation vector? Pick one.");
    }
  }

  /** Put the pending numbers in the panel of `kind` and say how they were read. */
  apply(kind) {
    if (!this.pending) return;
    const { numbers } = this.pending;
    const ctx = this.hooks.getCtx();
    this.choices.hidden = true;
    this.orderButton.hidden = true;
    let how, values = numbers, panel = kind;
    if (kind === "quat" && this.pending.named) {
      how = "a quaternion by the names of its components (w, x, y, z)";
      values = ctx.order.split("").map((c) => this.pending.named[c]);
    } else if (kind === "quat") {
      how = `a quaternion in the page's quaternion order ${orderWords(ctx.order)}`;
      this.orderButton.textContent = `Read as ${orderWords(ctx.order === "xyzw" ? "wxyz" : "xyzw")} instead`;
      this.orderButton.hidden = false;
    } else if (kind === "euler") {
      how = `Euler angles, ${ctx.seq} in ${unitsWord(ctx)} (the sequence and units set above)`;
    } else if (kind === "rotvec") {
      how = `a rotation vector in ${unitsWord(ctx)}`;
    } else if (kind === "matrix") {
      how = `a 3×3 rotation matrix, ${LAYOUT_WORDS[this.layout]}`;
      values = rowMajor3(numbers, this.layout);
    } else {
      const reading = matrix4Reading(numbers, this.layout);
      let rotation;
      try {
        rotation = Rotation.fromMatrix4(numbers, { layout: reading.layout });
      } catch (err) {
        this.tell(`These 16 numbers, read ${LAYOUT_WORDS[reading.layout]}, are not a rotation with a ` +
          `translation and a scale: ${err.message}`, true);
        return;
      }
      how = `a 4×4 transform, ${LAYOUT_WORDS[reading.layout]}` +
        (reading.switched ? " (its last column, not its last row, is 0, 0, 0, 1)" : "") +
        `; its translation ${formatTuple(reading.translation)} is ignored and any scale removed`;
      values = rotation.toMatrix().flat();
      panel = "matrix";
    }
    this.pending.kind = kind;
    if (this.hooks.fill(panel, values)) {
      this.tell(`Read as ${how}.`);
    } else {
      this.tell(`Read as ${how}, but that is not a rotation: the panel says why.`, true);
    }
  }

  tell(message, isError = false) {
    say(this.status, message);
    this.status.classList.toggle("error", isError);
  }
}
