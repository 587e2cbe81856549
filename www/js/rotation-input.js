// One editable representation: a row of number fields in one format, its
// inline error (in the page's words, messages.js; the library's own message
// beside it, folded), a note when the library reads the input back
// differently, a note under a field that reads π or ° as an angle unit, and
// the "discard edit" / "nearest rotation" buttons.
// A field in error keeps what was typed until the user fixes or discards it,
// and keeps the reading it was typed in (degrees or radians, the Euler
// sequence) even if those settings change meanwhile: the numbers typed keep
// their meaning. A half-typed field ("-", "1e", "1e-", "(") shows no error
// while it is being typed; the error shows when the field loses focus or
// typing pauses, so the layout does not jump at each keystroke.
import { FORMATS } from "./formats.js";
import { formatNumber, formatTuple } from "./numbers.js";
import { readFieldText } from "./field-text.js";
import { refusal } from "./messages.js";
import { el, say } from "./dom.js";
import { fitFields } from "./fit.js";

/** How long a half-typed field may stay so before its error shows. */
export const PAUSE_MS = 1500;

// The exact number behind a field's short display text: untouched fields
// keep full precision.
const exact = new WeakMap();

function setField(input, x) {
  const text = formatNumber(x);
  input.value = text;
  exact.set(input, { text, value: x });
}

/** A field's reading: readFieldText's result, or the exact number behind an untouched field. */
function readField(input, options) {
  const e = exact.get(input);
  if (e && e.text === input.value) return { ok: true, value: e.value, note: "" };
  return readFieldText(input.value, options);
}

/** The settings that a reading depends on, in words: "degrees", "radians, ZYX" (the sequence
 *  where it differs from the other reading's). */
function describeReading(spec, ctx, other) {
  const parts = [];
  if (spec.angles.length) parts.push(ctx.units === "deg" ? "degrees" : "radians");
  if (ctx.seq !== other.seq && spec.labels({ ...ctx, seq: "ZYX" }).join() !== spec.labels({ ...ctx, seq: "XYZ" }).join()) {
    parts.push(ctx.seq);
  }
  return parts.join(", ");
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
   * Rotation: an immutable value; values in the current settings; options.typed =
   * { values, reading } when the numbers were typed under other settings).
   * onRevert() asks for the current value. onEditStart() is called when a field gains
   * focus, onInvalid() when typing makes the fields invalid (so that the page can show
   * the rotation from before the edit, not a half-typed prefix of it).
   */
  constructor(root, { format, getCtx, onChange, onRevert, idPrefix, onEditStart, onInvalid }) {
    this.root = root;
    this.fieldsHost = root.querySelector(".fields");
    this.errorEl = root.querySelector(".error");
    this.noteEl = root.querySelector(".note");
    this.revertBtn = root.querySelector("[data-action=revert]");
    this.nearestBtn = root.querySelector("[data-action=nearest]");
    this.getCtx = getCtx;
    this.onChange = onChange;
    this.idPrefix = idPrefix;
    this.onEditStart = onEditStart;
    this.onInvalid = onInvalid;
    this.inError = false;
    this.pin = null;
    this.pending = null;
    // The library's own message, folded under the page's.
    this.libraryText = el("code", { id: `${idPrefix}-library` });
    this.libraryEl = el("details", { class: "library", hidden: true },
      el("summary", {}, "The library's message"), this.libraryText);
    this.errorEl.after(this.libraryEl);
    this.fieldsHost.addEventListener("input", () => {
      this.typing = true;
      try { this.edited(); } finally { this.typing = false; }
    });
    this.fieldsHost.addEventListener("focusin", () => { if (!this.inError) this.onEditStart?.(); });
    this.fieldsHost.addEventListener("focusout", () => { if (this.pending) this.reveal(); });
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
    this.fieldNotes = [];
    for (let i = 0; i < this.spec.count; i++) {
      const id = `${this.idPrefix}-${i}`;
      const span = el("span", { class: "label" });
      const note = el("small", { class: "field-note", id: `${id}-note`, hidden: true });
      const input = el("input", {
        id, type: "text", autocomplete: "off", spellcheck: "false",
        "aria-describedby": `${this.errorEl.id} ${this.noteEl.id} ${id}-note`,
      });
      this.fieldsHost.append(el("label", { class: "field", for: id }, span, input, note));
      this.inputs.push(input);
      this.labelSpans.push(span);
      this.fieldNotes.push(note);
    }
    this.clearError();
    this.relabel();
  }

  /** The settings the fields are read in: the page's, or those an unfixed edit was typed in. */
  readingCtx() {
    const live = this.getCtx();
    return this.pin ? { ...live, units: this.pin.units, seq: this.pin.seq } : live;
  }

  /** True when an unfixed edit is read in other settings than the page's. */
  pinnedElsewhere() {
    return !!this.pin && this.spec.reading(this.readingCtx()) !== this.spec.reading(this.getCtx());
  }

  relabel() {
    const ctx = this.readingCtx();
    if (this.pinNote && this.noteEl.textContent === this.pinNote) say(this.noteEl, "");
    this.pinNote = "";
    if (this.pinnedElsewhere()) {
      const live = this.getCtx();
      this.pinNote = `Your edit is still read as typed, in ${describeReading(this.spec, ctx, live)}; ` +
        `once it is valid, this panel shows ${describeReading(this.spec, live, ctx)} like the rest of the page.`;
      say(this.noteEl, this.pinNote);
    }
    const unit = ctx.units === "deg" ? "°" : "rad";
    this.spec.labels(ctx).forEach((text, i) => {
      this.labelSpans[i].textContent = this.spec.angles.includes(i) ? `${text} (${unit})` : text;
    });
  }

  /** Show a rotation, unless the user has an unfixed edit here (force overrides). */
  render(rotation, { force = false } = {}) {
    if (this.inError && !force) return false;
    this.clearError();
    this.relabel();
    const values = this.spec.values(rotation, this.getCtx());
    values.forEach((x, i) => setField(this.inputs[i], x));
    this.fieldNotes.forEach((note) => say(note, ""));
    fitFields(this.fieldsHost, this.inputs);
    say(this.noteEl, "");
    return true;
  }

  /** Each field's label, text and reading (under the settings the fields are read in). */
  read(ctx = this.readingCtx()) {
    return this.inputs.map((input, i) => ({
      label: this.labelSpans[i].textContent,
      text: input.value,
      read: readField(input, { angle: this.spec.angles.includes(i), units: ctx.units }),
    }));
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
    const ctx = this.readingCtx();
    const fields = this.read(ctx);
    fields.forEach((f, i) => say(this.fieldNotes[i], f.read.ok ? f.read.note : ""));
    if (fields.some((f) => !f.read.ok)) return this.refuse(refusal({ fields, format: this.format }), fields);
    const values = fields.map((f) => f.read.value);
    let rotation;
    try {
      rotation = this.spec.build(values, ctx, options);
    } catch (err) {
      return this.refuse(refusal({ fields, error: err, format: this.format }), fields, err);
    }
    const elsewhere = this.pinnedElsewhere();
    this.clearError();
    if (elsewhere) {
      // Typed under other settings: read as typed, then shown in the page's settings.
      const live = this.getCtx();
      const shownValues = this.spec.values(rotation, live);
      this.relabel();
      shownValues.forEach((x, i) => setField(this.inputs[i], x));
      this.fieldNotes.forEach((note) => say(note, ""));
      say(this.noteEl, `Read as typed, in ${describeReading(this.spec, ctx, live)}; shown now in ` +
        `${describeReading(this.spec, live, ctx)} like the rest of the page.`);
      this.onChange(rotation, shownValues, { ...options, typed: { values, reading: this.spec.reading(ctx) } });
      return true;
    }
    const back = this.spec.values(rotation, ctx);
    if (options.orthonormalize) {
      back.forEach((x, i) => setField(this.inputs[i], x));
      this.fieldNotes.forEach((note) => say(note, ""));
      say(this.noteEl, "Replaced by the nearest rotation (the code below calls Rotation.fromMatrix(m, { orthonormalize: true })).");
    } else {
      say(this.noteEl, same(values, back) ? "" :
        `The library reads this back as ${formatTuple(back)}: the same rotation.`);
    }
    this.onChange(rotation, values, options);
    return true;
  }

  /**
   * The fields were refused (r: messages.js refusal). A half-typed field that has the focus
   * shows no error yet (it shows on blur or after a pause); anything else shows at once.
   */
  refuse(r, fields, err = null) {
    if (!this.inError) this.pin = { units: this.getCtx().units, seq: this.getCtx().seq };
    this.inError = true;
    clearTimeout(this.pendingTimer);
    this.pending = { r, err };
    // An error box already shown follows what is typed at once; only a new one waits.
    const halfTyped = this.errorEl.hidden && fields.some((f, i) => !f.read.ok && f.read.incomplete && this.inputs[i] === document.activeElement) &&
      fields.every((f) => f.read.ok || f.read.incomplete);
    if (halfTyped) {
      // Nothing moves: no error box, no marked fields, the notes as they were.
      this.inputs.forEach((input) => input.removeAttribute("aria-invalid"));
      this.pendingTimer = setTimeout(() => this.reveal(), PAUSE_MS);
    } else {
      this.reveal();
    }
    if (this.typing) this.onInvalid?.();
    return false;
  }

  /** Show the refusal kept by refuse(). */
  reveal() {
    clearTimeout(this.pendingTimer);
    const { r, err } = this.pending ?? {};
    this.pending = null;
    if (!r || !this.inError) return;
    say(this.errorEl, r.message);
    this.libraryText.textContent = r.library;
    this.libraryEl.hidden = !r.library;
    if (!this.pinnedElsewhere()) say(this.noteEl, "");
    // The fields at fault where some hold no finite number; otherwise the values as a
    // whole were refused (a zero quaternion, a reflection) and every field is marked.
    this.inputs.forEach((input, i) =>
      input.setAttribute("aria-invalid", String(r.marked.length ? r.marked.includes(i) : true)));
    if (this.revertBtn) this.revertBtn.hidden = false;
    // The library marks a matrix with a nearest rotation as "not-orthogonal"
    // (a reflection or a singular matrix is "not-a-rotation").
    if (this.nearestBtn) this.nearestBtn.hidden = !((this.format === "matrix" || this.format === "matrix4") && err?.code === "not-orthogonal");
  }

  clearError() {
    this.inError = false;
    this.pin = null;
    this.pending = null;
    clearTimeout(this.pendingTimer);
    say(this.errorEl, "");
    this.libraryEl.hidden = true;
    this.inputs.forEach((input) => input.removeAttribute("aria-invalid"));
    if (this.revertBtn) this.revertBtn.hidden = true;
    if (this.nearestBtn) this.nearestBtn.hidden = true;
  }

  useNearest() {
    this.edited({ orthonormalize: true });
    this.inputs[0]?.focus();
  }
}
