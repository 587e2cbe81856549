// "Rotate a vector": v' = R v through rotation.apply(v).
import { formatTuple } from "./numbers.js";
import { readFieldText } from "./field-text.js";
import { refusal } from "./messages.js";
import { byId, say } from "./dom.js";

const LABELS = ["v x", "v y", "v z"];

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
    const fields = this.inputs.map((input, i) => ({ label: LABELS[i], text: input.value, read: readFieldText(input.value) }));
    let problem = null;
    if (fields.some((f) => !f.read.ok)) {
      problem = refusal({ fields, format: "vector" });
    } else {
      const typed = fields.map((f) => f.read.value);
      try {
        const out = this.getRotation().apply(typed);
        this.value = typed;
        this.output.textContent = formatTuple(out);
        say(this.error, "");
        this.inputs.forEach((input) => input.removeAttribute("aria-invalid"));
        return;
      } catch (err) {
        problem = refusal({ fields, error: err, format: "vector" });
      }
    }
    say(this.error, problem.message);
    // No result beside an error: the last good one would read as the answer.
    this.output.textContent = "—";
    this.inputs.forEach((input, i) =>
      input.setAttribute("aria-invalid", String(problem.marked.length ? problem.marked.includes(i) : true)));
  }
}
