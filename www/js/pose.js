// The pose card: a translation t (three fields, read like the panels' fields:
// expressions, the page's error messages, "Discard my edit") and the page's
// rotation R make the rigid transform x ↦ R x + t
// (RigidTransform.fromComponents(t, rotation): the rotation acts first). The
// card shows its 4×4 matrix (in the page's matrix layout), its dual quaternion
// (real part, then dual part, each in the page's quaternion order), its
// exponential coordinates and where the vector of "Rotate a vector" goes, each
// with a Copy values button. No math here: every number is the library's.
import { RigidTransform } from "../pkg/index.js";
import { RotationInput } from "./rotation-input.js";
import { formatNumber, formatTuple } from "./numbers.js";
import { copyText, toClipboard, wirePanelCopy } from "./copy.js";
import { copyForm } from "./settings.js";
import { byId, el, say } from "./dom.js";

/** The translation's fields as a format of RotationInput (formats.js): three plain numbers
 *  (no angle, no setting changes their reading), checked by the library. */
export const TRANSLATION = {
  title: "Translation",
  count: 3,
  angles: [],
  labels: () => ["x", "y", "z"],
  build: (values) => RigidTransform.fromTranslation(values).translation,
  values: (translation) => Array.from(translation),
  reading: () => "translation",
};

/** A row of translation fields: RotationInput's field reading, errors and buttons, holding a
 *  translation [x, y, z] where a panel holds a Rotation. */
class TranslationInput extends RotationInput {
  get spec() {
    return TRANSLATION;
  }
}

const NO_VALUE = "Fix or discard the edit first: there is no value to copy.";

/** A table's rows of numbers (display form); rowHeads and columnHeads label them (or null). */
function tableRows(values, columns, rowHeads = null) {
  const rows = [];
  for (let i = 0; i * columns < values.length; i++) {
    const cells = Array.from(values.slice(i * columns, (i + 1) * columns), (x) => el("td", {}, formatNumber(x)));
    rows.push(el("tr", {}, ...(rowHeads ? [el("th", { scope: "row" }, rowHeads[i])] : []), ...cells));
  }
  return rows;
}

/** The library's message without its function name ("RigidTransform.apply: "). */
const withoutFunction = (message) => String(message).replace(/^[A-Za-z.]+: /, "");

export class PosePanel {
  /**
   * getCtx(): the page's settings; getRotation(): the page's Rotation; getPoint(): the vector
   * of "Rotate a vector" ([x, y, z], or null while it is in error); onChange(): the
   * translation changed (for the link).
   */
  constructor({ getCtx, getRotation, getPoint, onChange }) {
    this.getCtx = getCtx;
    this.getRotation = getRotation;
    this.getPoint = getPoint;
    /** The last good translation (the one the link and the code hold). */
    this.value = [0, 0, 0];
    let before = this.value;
    this.input = new TranslationInput(byId("panel-translation"), {
      format: "translation", idPrefix: "translation", getCtx,
      onChange: (translation) => { this.value = translation; this.update(); onChange(); },
      onRevert: () => { this.input.render(this.value, { force: true }); this.update(); },
      // While the fields are invalid the link keeps the translation from before the edit
      // (not a half-typed prefix such as the 1 of 1,5).
      onEditStart: () => { before = this.value; },
      onInvalid: () => { this.value = before; this.update(); onChange(); },
    });
    this.input.render(this.value);
    wirePanelCopy(this.input, "translation", getCtx);
    this.error = byId("pose-error");
    this.outputs = {
      matrix4: { what: "the 4×4 transform", values: (pose, ctx) => pose.toMatrix4({ layout: ctx.layout }), shape: (ctx) => ({ n: 4, layout: ctx.layout }) },
      dual: { what: "the dual quaternion", values: (pose, ctx) => pose.toDualQuaternion({ order: ctx.order }) },
      exp: { what: "the exponential coordinates", values: (pose) => pose.toExpCoords() },
    };
    for (const [id, output] of Object.entries(this.outputs)) {
      const status = byId(`pose-${id}-copied`);
      byId(`pose-${id}-copy`).addEventListener("click", () => {
        const values = !this.input.inError && output.last;
        if (!values) {
          status.textContent = NO_VALUE;
          return;
        }
        const ctx = this.getCtx();
        toClipboard(copyText(Array.from(values), copyForm(), output.shape ? output.shape(ctx) : null), status, "the values");
      });
    }
  }

  /** The transform shown (null while the translation fields are in error). */
  transform() {
    return this.input.inError ? null : RigidTransform.fromComponents(this.value, this.getRotation());
  }

  /** The translation of a link or preset (numbers or text, as typed); false if refused. */
  fill(values) {
    this.value = [0, 0, 0];
    this.input.clearError();
    const ok = this.input.fill(values);
    this.update();
    return ok;
  }

  /** What Copy as code adds: null while the last good translation is zero. */
  forCode() {
    if (this.value.every((x) => x === 0)) return null;
    return { translation: this.value, transform: RigidTransform.fromComponents(this.value, this.getRotation()), point: this.getPoint() };
  }

  /** Show the transform of the current rotation and translation (after any change). */
  update() {
    const ctx = this.getCtx();
    byId("pose-matrix4-lines").textContent = ctx.layout === "column-major" ? "columns" : "rows";
    const pose = this.transform();
    const problems = [];
    // How each table shows its numbers: the 4×4 a line of 4 in the layout's order; the dual
    // quaternion as two columns (real part, dual part), a line per letter of the order; the
    // exponential coordinates a line for ω and one for v.
    const tables = {
      matrix4: (values) => tableRows(values, 4),
      dual: (values) => tableRows([0, 1, 2, 3].flatMap((i) => [values[i], values[4 + i]]), 2, ctx.order.split("")),
      exp: (values) => tableRows(values, 3, ["ω (rad)", "v"]),
    };
    for (const [id, output] of Object.entries(this.outputs)) {
      let values = null;
      try {
        values = pose && output.values(pose, ctx);
      } catch (err) {
        problems.push(`${output.what}: ${withoutFunction(err.message ?? err)}`);
      }
      byId(`pose-${id}`).replaceChildren(...(values ? tables[id](values) : [el("tr", {}, el("td", {}, "—"))]));
      output.last = values;
    }
    const point = this.getPoint();
    let moved = null;
    try {
      moved = pose && point && pose.apply(point);
    } catch (err) {
      problems.push(`R v + t: ${withoutFunction(err.message ?? err)}`);
    }
    byId("pose-point").textContent = moved ? formatTuple(moved) : "—";
    say(this.error, problems.length ? `The pose could not be shown in full: ${problems.join("; ")}` : "");
  }
}
