// The SLERP card in the 3D views: while the card is in use (its A⁻¹·B or A.slerp(B, t)
// is in the panels, or the focus or the last edit is in the card), the main 3D view draws
// A and B (and the slerp point, when the body shows something else) as labelled ghosts;
// the card's own small view always shows A.slerp(B, t) between ghosts of A and B, next to
// the slider, so that Play and the slider are seen where they are used.
import { byId } from "./dom.js";

export class SlerpGhosts {
  /** card: the SLERP card; redraw() draws both views again when the card's use changes. */
  constructor(card, redraw) {
    this.card = card;
    this.redraw = redraw;
    this.slerp = null; // the SlerpPanel, once made
    this.touched = false;
    // Focus or an edit inside the card puts it in use; focus elsewhere ends that.
    for (const type of ["focusin", "input"]) {
      document.addEventListener(type, (e) => {
        const inside = card.contains(e.target);
        if (inside !== this.touched) {
          this.touched = inside;
          this.redraw();
        }
      });
    }
  }

  /** Whether the card is in use, with `sourceKind` the kind of the panels' source. */
  inUse(sourceKind) {
    return sourceKind === "slerp" || sourceKind === "difference" || this.touched;
  }

  /** Ghosts for the main view: A, B and, unless the body is the slerp point, A.slerp(B, t). */
  forMainView(sourceKind) {
    if (!this.slerp || !this.inUse(sourceKind)) return [];
    const ghosts = this.ab();
    if (sourceKind !== "slerp") ghosts.push({ rotation: this.slerp.compute("slerp"), label: "t" });
    return ghosts;
  }

  /** A and B as ghosts. */
  ab() {
    if (!this.slerp) return [];
    return [{ rotation: this.slerp.rot.a, label: "A" }, { rotation: this.slerp.rot.b, label: "B" }];
  }

  /** The card's own view shows the slerp point. */
  slerpPoint() {
    return this.slerp ? this.slerp.compute("slerp") : null;
  }

  /** Bring the card's view and slider into view (Play starts): smoothly, unless reduced motion is asked for. */
  reveal() {
    const box = byId("slerp-player");
    const r = box.getBoundingClientRect();
    if (r.top >= 0 && r.bottom <= window.innerHeight) return;
    const reduced = window.matchMedia("(prefers-reduced-motion: reduce)").matches;
    box.scrollIntoView({ behavior: reduced ? "auto" : "smooth", block: "nearest" });
  }
}
