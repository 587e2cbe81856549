// After a preset or a demo button: bring the panel it changed into view (smoothly,
// unless the visitor asked for reduced motion) and say in a status line what it set,
// including any switch of the angle units, the quaternion order or the Euler sequence,
// which would otherwise change silently far above the button.
import { FORMATS } from "./formats.js";
import { byId, say } from "./dom.js";

const UNIT_WORDS = { deg: "degrees", rad: "radians" };
const orderWords = (order) => order.split("").join(", ");

/** What a state loaded from a preset shows, in words. */
function shownWords(state) {
  if (state.from === "difference") return "the panels show A⁻¹·B of the SLERP card's A and B";
  if (state.from === "slerp") return "the panels show A.slerp(B, t) of the SLERP card";
  const parts = [`the ${FORMATS[state.from].title.toLowerCase()} panel holds its numbers`];
  if (state.a || state.b) parts.push("the SLERP card its A and B");
  if (state.vec) parts.push("“Rotate a vector” its vector");
  return parts.length === 1 ? parts[0] : `${parts.slice(0, -1).join(", ")} and ${parts.at(-1)}`;
}

/** The settings that changed from `before` to `after` ({ units, order, seq }), in words. */
export function switchWords(before, after) {
  const words = [];
  if (before.units !== after.units) {
    words.push(`Angles are now in ${UNIT_WORDS[after.units]} (they were in ${UNIT_WORDS[before.units]}).`);
  }
  if (before.order !== after.order) {
    words.push(`Quaternions are now in the order ${orderWords(after.order)} (it was ${orderWords(before.order)}).`);
  }
  if (before.seq !== after.seq) words.push(`The Euler sequence is now ${after.seq} (it was ${before.seq}).`);
  return words;
}

/** The status line's text for a preset loaded with settings `before` → `after`. */
export function presetMessage(preset, state, before, after) {
  return [`Loaded “${preset.title}”: ${shownWords(state)}.`, ...switchWords(before, after)].join(" ");
}

/**
 * Say what the preset set, in a status line just above the panel that holds its numbers
 * (the first panel when the SLERP card's A and B make the rotation), and scroll that line
 * to the top of the window, so that the line and the panel are in view.
 */
export function showPresetLoaded(preset, state, before, after) {
  const status = byId("preset-status");
  hideOnNextEdit(status);
  const panel = byId(FORMATS[state.from] ? `panel-${state.from}` : "panel-quat");
  panel.before(status);
  say(status, presetMessage(preset, state, before, after));
  const reduced = window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  status.scrollIntoView({ behavior: reduced ? "auto" : "smooth", block: "start" });
}

let hideListening = false;

/** The next edit or setting change by the visitor makes the status line stale: hide it then. */
function hideOnNextEdit(status) {
  if (hideListening) return;
  hideListening = true;
  const hide = () => {
    say(status, "");
    hideListening = false;
    for (const type of ["input", "change"]) document.removeEventListener(type, hide, true);
  };
  for (const type of ["input", "change"]) document.addEventListener(type, hide, true);
}
