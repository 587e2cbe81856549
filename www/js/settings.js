// The display settings (significant digits, matrix layout, copy form) and the
// Davenport panel's axes and order: their controls, kept in step with ctx.
import { DAVENPORT_AXES } from "./davenport-axes.js";
import { MAX_DIGITS } from "./precision.js";
import { byId, el } from "./dom.js";

/** Fill the selects whose options are generated (digits 1…17, the Davenport axes). */
export function buildSettingsControls() {
  const digits = byId("digits");
  for (let d = 1; d <= MAX_DIGITS; d++) digits.append(el("option", { value: String(d) }, String(d)));
  byId("dav-axes").append(...DAVENPORT_AXES.map((a) => el("option", { value: a.id }, a.names.join(", "))));
}

/** Show ctx's settings in their controls (after a link or preset is loaded). */
export function syncSettingsControls(ctx) {
  byId("digits").value = String(ctx.digits);
  byId("layout").value = ctx.layout;
  byId("dav-axes").value = ctx.dav;
  byId("dav-order").value = ctx.davOrder;
  const lines = ctx.layout === "column-major" ? "columns" : "rows";
  byId("matrix-lines").textContent = lines;
  byId("matrix4-lines").textContent = lines;
}

/** The copy form chosen: "json", "numpy" or "plain". */
export function copyForm() {
  return byId("copy-form").value;
}

/** Call onChange(key, value) when digits, layout, Davenport axes or order is changed. */
export function onSettingsChange(onChange) {
  byId("digits").addEventListener("change", (e) => onChange("digits", Number(e.target.value)));
  byId("layout").addEventListener("change", (e) => onChange("layout", e.target.value));
  byId("dav-axes").addEventListener("change", (e) => onChange("dav", e.target.value));
  byId("dav-order").addEventListener("change", (e) => onChange("davOrder", e.target.value));
}
