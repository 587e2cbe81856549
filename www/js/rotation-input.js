// One editable representation: a row of number fields in one format, its
// inline error (the library's message), a note when the library reads the
// input back differently, and the "discard edit" / "nearest rotation" buttons.
// A field in error keeps what was typed until the user fixes or discards it.
import { FORMATS } from "./formats.js";
import { parseNumber, formatNumber, formatTuple, invalidFields } from "./numbers.js";
import { el, say } from "./dom.js";
import { fitFields } from "./fit.js";

// The exact number behind a field's short display text: untouched fields
// keep full precision.
const exact = new WeakMap();

function setField(input, x) {
  const text = formatNumber(x);
  input.value = text;
  exact.set(input, { text, value: x });
}

function readField(input) {
  const e = exact.get(input);
  if (e && e.text === input.value) return e.value;
  const x = parseNumber(input.value);
  return x === null ? input.value : x;
}

function same(a, b) {
  return a.length === b.length &&
    a.every((x, i) => Math.abs(x - b[i]) <= 1e-9 * Math.max(1, Math.abs(x)));
}

export class RotationInput {
  /**
   * root holds .fields, .error, .note and optional buttons
   * [data-action=revert] and [data-action=nearest].
   * onChange(rotation, values, options) is called with each good edit (a
   * Rotation: an immutable value). onRevert() asks for the current value.
   */
  constructor(root, { format, getCtx, onChange, onRevert, idPrefix }) {
    this.root = root;
    this.fieldsHost = root.querySelector(".fields");
    this.errorEl = root.querySelector(".error");
    this.noteEl = root.querySelector(".note");
    this.revertBtn = root.querySelector("[data-action=revert]");
    this.nearestBtn = root.querySelector("[data-action=nearest]");
    this.getCtx = getCtx;
    this.onChange = onChange;
    this.idPrefix = idPrefix;
    this.inError = false;
    this.fieldsHost.addEventListener("input", () => this.edited());
    this.revertBtn?.addEventListener("click", () => {
      this.clearError();
      onRevert();
      this.inputs[0]?.focus();
    });
    this.nearestBtn?.addEventListener("click", () => this.useNearest());
    this.setFormat(format);
  }

  get spec() {
    return FORMATS[this.format];
  }

  /** Rebuild the fields for a format (values are filled by render). */
  setFormat(format) {
    this.format = format;
    this.fieldsHost.replaceChildren();
    this.fieldsHost.dataset.format = format;
    this.inputs = [];
    this.labelSpans = [];
    for (let i = 0; i < this.spec.count; i++) {
      const id = `${this.idPrefix}-${i}`;
      const span = el("span", { class: "label" });
      const input = el("input", {
        id, type: "text", autocomplete: "off", spellcheck: "false",
        "aria-describedby": `${this.errorEl.id} ${this.noteEl.id}`,
      });
      this.fieldsHost.append(el("label", { class: "field", for: id }, span, input));
      this.inputs.push(input);
      this.labelSpans.push(span);
    }
    this.relabel();
    this.clearError();
  }

  relabel() {
    const ctx = this.getCtx();
    const unit = ctx.units === "deg" ? "°" : "rad";
    this.spec.labels(ctx).forEach((text, i) => {
      this.labelSpans[i].textContent = this.spec.angles.includes(i) ? `${text} (${unit})` : text;
    });
  }

  /** Show a rotation, unless the user has an unfixed edit here (force overrides). */
  render(rotation, { force = false } = {}) {
    if (this.inError && !force) return false;
    const values = this.spec.values(rotation, this.getCtx());
    values.forEach((x, i) => setField(this.inputs[i], x));
    fitFields(this.fieldsHost, this.inputs);
    this.clearError();
    say(this.noteEl, "");
    return true;
  }

  /** Field values: numbers, or the raw text where it is not a number. */
  read() {
    const values = this.inputs.map(readField);
    const bad = values.flatMap((v, i) => (typeof v === "number" ? [] : [i]));
    return { values, bad };
  }

  /** Fill the fields with given text (a link or preset), then read them. */
  fill(values, options = {}) {
    values.forEach((x, i) => {
      if (this.inputs[i]) {
        if (typeof x === "number") setField(this.inputs[i], x);
        else this.inputs[i].value = String(x);
      }
    });
    fitFields(this.fieldsHost, this.inputs);
    return this.edited(options);
  }

  /** Move the typed text between fields: field i gets what field perm[i] held. */
  reorder(perm) {
    const texts = this.inputs.map((input) => input.value);
    const exacts = this.inputs.map((input) => exact.get(input));
    this.inputs.forEach((input, i) => {
      input.value = texts[perm[i]];
      if (exacts[perm[i]]) exact.set(input, exacts[perm[i]]);
      else exact.delete(input);
    });
  }

  /** Try the typed values; report success to onChange or show the error. */
  edited(options = {}) {
    const { values, bad } = this.read();
    const ctx = this.getCtx();
    let rotation;
    try {
      rotation = this.spec.build(values, ctx, options);
    } catch (err) {
      this.showError(err, bad, values);
      return false;
    }
    if (bad.length) {
      // The library took it anyway (it should not): still refuse the text.
      this.showError(new TypeError(`"${values[bad[0]]}" is not a number`), bad, values);
      return false;
    }
    this.clearError();
    const back = this.spec.values(rotation, ctx);
    if (options.orthonormalize) {
      back.forEach((x, i) => setField(this.inputs[i], x));
      say(this.noteEl, "Replaced by the nearest rotation (Rotation.fromMatrix(m, { orthonormalize: true })).");
    } else {
      say(this.noteEl, same(values, back) ? "" :
        `The library reads this back as ${formatTuple(back)}: the same rotation.`);
    }
    this.onChange(rotation, values, options);
    return true;
  }

  showError(err, bad, values) {
    this.inError = true;
    const message = err instanceof Error ? err.message : String(err);
    const notNumbers = bad.map((i) => `"${values[i]}"`).join(", ");
    say(this.errorEl, bad.length ? `${message} (not a number: ${notNumbers})` : message);
    say(this.noteEl, "");
    // The fields at fault where some hold no finite number; otherwise the values as a
    // whole were refused (a zero quaternion, a reflection) and every field is marked.
    const marked = invalidFields(values);
    this.inputs.forEach((input, i) =>
      input.setAttribute("aria-invalid", String(marked.length ? marked.includes(i) : true)));
    if (this.revertBtn) this.revertBtn.hidden = false;
    // The library marks a matrix with a nearest rotation as "not-orthogonal"
    // (a reflection or a singular matrix is "not-a-rotation").
    if (this.nearestBtn) this.nearestBtn.hidden = !((this.format === "matrix" || this.format === "matrix4") && !bad.length && err.code === "not-orthogonal");
  }

  clearError() {
    this.inError = false;
    say(this.errorEl, "");
    this.inputs.forEach((input) => input.removeAttribute("aria-invalid"));
    if (this.revertBtn) this.revertBtn.hidden = true;
    if (this.nearestBtn) this.nearestBtn.hidden = true;
  }

  useNearest() {
    this.edited({ orthonormalize: true });
    this.inputs[0]?.focus();
  }
}
