// Fields wide enough for their numbers: a panel's fields say how many
// characters their longest shown number has (data-chars, in steps of 2), and the
// style sheet makes each field at least that wide, reflowing the grid (fewer
// columns; a matrix goes from its rows to one column) where they do not fit.

const MIN_CHARS = 6;
const MAX_CHARS = 30;

/** Mark host with the width its inputs' current values need. */
export function fitFields(host, inputs) {
  const longest = Math.max(0, ...inputs.map((input) => input.value.length));
  const chars = Math.min(MAX_CHARS, Math.max(MIN_CHARS, longest + (longest % 2)));
  host.dataset.chars = String(chars);
}
