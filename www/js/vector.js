// "Rotate a vector": v' = R v through rotation.apply(v).
import { parseNumber, formatTuple, invalidFields } from "./numbers.js";
import { byId, say } from "./dom.js";

export class VectorPanel {
  constructor({ getRotation, onChange }) {
    this.inputs = [0, 1, 2].map((i) => byId(`vec-${i}`));
    this.output = byId("vec-out");
    this.error = byId("vec-error");
    this.getRotation = getRotation;
    this.value = [1, 0, 0];
    this.inputs.forEach((input) => input.addEventListener("input", () => { this.update(); onChange(); }));
  }

  fill(values) {
    values.forEach((x, i) => (this.inputs[i].value = String(x)));
    this.update();
  }

  update() {
    const typed = this.inputs.map((input) => {
      const x = parseNumber(input.value);
      return x === null ? input.value : x;
    });
    try {
      const out = this.getRotation().apply(typed);
      this.value = typed;
      this.output.textContent = formatTuple(out);
      say(this.error, "");
      this.inputs.forEach((input) => input.removeAttribute("aria-invalid"));
    } catch (err) {
      say(this.error, err.message);
      // No result beside an error: the last good one would read as the answer.
      this.output.textContent = "—";
      const marked = invalidFields(typed);
      this.inputs.forEach((input, i) => input.setAttribute("aria-invalid", String(marked.length ? marked.includes(i) : true)));
    }
  }
}
