// Copying values at full precision: a panel's numbers as a JSON array, a numpy
// array or plain text (space-separated), each number in its shortest form that
// reads back to the same bits (JavaScript's String(x), Python's repr(x)).
import { exactNumber } from "./numbers.js";
import { copyForm } from "./settings.js";
import { byId } from "./dom.js";

export const COPY_FORMS = ["json", "numpy", "plain"];

const joined = (values) => values.map(exactNumber).join(", ");
const bracket = (values) => `[${joined(values)}]`;

/**
 * The text for values in a form. shape: { n, layout } for an n×n matrix whose flat
 * values are in that layout ("row-major": rows nested as rows; "column-major": kept flat,
 * as three.js `elements` and gl-matrix hold them, and numpy reshapes them column by column).
 */
export function copyText(values, form, shape = null) {
  if (!COPY_FORMS.includes(form)) throw new TypeError(`copyText: form must be one of ${COPY_FORMS.join(", ")}; got ${form}`);
  const rows = shape && shape.layout !== "column-major"
    ? Array.from({ length: shape.n }, (_, i) => values.slice(i * shape.n, (i + 1) * shape.n))
    : null;
  if (form === "plain") {
    return rows ? rows.map((row) => row.map(exactNumber).join(" ")).join("\n") : values.map(exactNumber).join(" ");
  }
  const array = rows ? `[${rows.map(bracket).join(", ")}]` : bracket(values);
  if (form === "json") return array;
  if (shape && !rows) return `np.array(${array}).reshape(${shape.n}, ${shape.n}, order="F")`;
  return `np.array(${array})`;
}

/** Put text on the clipboard and say so in status; where the clipboard is refused, say
 *  where to copy it from instead. */
export async function toClipboard(text, status, what) {
  try {
    await navigator.clipboard.writeText(text);
    status.textContent = `Copied ${what}.`;
    return true;
  } catch {
    status.textContent = `The clipboard is not available here: ${what} is ${text}`;
    return false;
  }
}

/** A panel's Copy values button: its numbers (the exact values behind the fields, as typed
 *  where typed) in the chosen form; nothing while an edit is in error. */
export function wirePanelCopy(panel, kind, getCtx) {
  const status = byId(`${kind}-copied`);
  panel.root.querySelector("[data-action=copy]").addEventListener("click", () => {
    const fields = panel.read();
    const values = fields.map((f) => (f.read.ok ? f.read.value : NaN));
    if (panel.inError || !values.every(Number.isFinite)) {
      status.textContent = "Fix or discard the edit first: there is no value to copy.";
      return;
    }
    const n = { matrix: 3, matrix4: 4 }[kind];
    toClipboard(copyText(values, copyForm(), n ? { n, layout: getCtx().layout } : null), status, "the values");
  });
}
