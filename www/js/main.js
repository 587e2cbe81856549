// The playground: wires the panels, views, SLERP panel, presets, link and code
// together. All rotation math is done by the rotations package, which is
// ready when its import finishes (startup.js reports a failure to load it).
import { started } from "./startup.js";
import { Rotation } from "../pkg/index.js";
import { FORMATS } from "./formats.js";
import { RotationInput } from "./rotation-input.js";
import { INTRINSIC, EXTRINSIC } from "./sequences.js";
import { decodeLink, encodeLink, LinkError } from "./link.js";
import { View3D } from "./view3d.js";
import { GimbalView } from "./gimbal.js";
import { SlerpPanel } from "./slerp.js";
import { VectorPanel } from "./vector.js";
import { PosePanel } from "./pose.js";
import { showLock, showLockDemo } from "./lock.js";
import { PRESETS } from "./presets.js";
import { codeFor } from "./code.js";
import { PasteBox } from "./paste-box.js";
import { showPresetLoaded } from "./preset-status.js";
import { SlerpGhosts } from "./slerp-ghosts.js";
import { byId, el, say } from "./dom.js";
import { DEFAULT_DIGITS, setDisplayDigits } from "./precision.js";
import { buildSettingsControls, syncSettingsControls, onSettingsChange } from "./settings.js";
import { toClipboard, wirePanelCopy } from "./copy.js";
import { otherSolutionText } from "./euler-alt.js";
import { threeSnippet, rosSnippet, scipySnippet } from "./snippets.js";

const PANEL_KINDS = ["quat", "matrix", "axis", "rotvec", "euler", "mrp", "davenport", "matrix4"];
/** Display and Davenport settings a link or preset may leave out. */
const SETTINGS_DEFAULTS = { digits: DEFAULT_DIGITS, layout: "row-major", dav: "xyz", davOrder: "intrinsic" };

/** The state a page without a link (or with a partial one) starts from. */
function defaults(units) {
  const deg = units !== "rad";
  return {
    units: deg ? "deg" : "rad", order: "xyzw", seq: "ZYX", from: "euler", ortho: false,
    r: deg ? [30, 20, 10] : ["pi/6", "pi/9", "pi/18"],
    a: { format: "rotvec", values: [0, 0, 0] },
    b: { format: "rotvec", values: deg ? [60, -40, 90] : ["pi/3", "-2pi/9", "pi/2"] },
    t: 0, vec: [1, 0, 0], translation: [0, 0, 0], ...SETTINGS_DEFAULTS,
  };
}

function start() {
  started();

  const ctx = { units: "deg", order: "xyzw", seq: "ZYX", ...SETTINGS_DEFAULTS };
  buildSettingsControls();
  const app = { current: Rotation.identity(), source: { kind: "quat", values: [0, 0, 0, 1] }, loading: false };

  // --- the five representation panels
  const panels = {};
  for (const kind of PANEL_KINDS) {
    const panel = new RotationInput(byId(`panel-${kind}`), {
      format: kind, idPrefix: kind, getCtx: () => ctx,
      onChange: (rotation, values, options) => {
        const orthonormalize = !!options.orthonormalize;
        // Numbers typed under other settings (units or sequence changed during the edit).
        const typed = options.typed && { source: { kind, values: options.typed.values, orthonormalize }, reading: options.typed.reading };
        setCurrent(rotation, { kind, values, orthonormalize }, panel, typed);
      },
      onRevert: () => panel.render(app.current, { force: true }),
      // While a field's edit is invalid, the page shows the rotation from before the edit
      // (not a half-typed prefix such as the 1 of 1,5).
      onEditStart: () => {
        editStart = { panel, rotation: app.current, source: app.source, typed: app.typed, reading: FORMATS[app.source.kind]?.reading(ctx) };
      },
      onInvalid: () => { if (editStart?.panel === panel && app.current !== editStart.rotation) restore(editStart); },
    });
    panels[kind] = panel;
    wirePanelCopy(panel, kind, () => ctx);
  }
  // A whole pasted rotation fills the panel of its format, as if typed there.
  new PasteBox({ getCtx: () => ctx, fill: (kind, values) => panels[kind].fill(values) });

  let editStart = null;
  /** Back to the state from before an edit (its panel keeps what is typed). */
  function restore(s) {
    const format = FORMATS[s.source.kind];
    // Settings changed since: the same rotation in the new reading (as ctxChanged does).
    const source = format && format.reading(ctx) !== s.reading
      ? { kind: s.source.kind, values: format.values(s.rotation, ctx) } : s.source;
    setCurrent(s.rotation, source, s.panel, s.typed);
  }

  /** Make `rotation` the current one; every panel but `except` shows it. */
  function setCurrent(rotation, source, except = null, typed = null) {
    app.current = rotation;
    app.source = source;
    // The numbers as typed (or loaded), with the settings they were read in.
    if (typed) app.typed = typed;
    else if (FORMATS[source.kind]) app.typed = { source, reading: FORMATS[source.kind].reading(ctx) };
    if (source.kind !== "slerp") slerp.stop();
    for (const panel of Object.values(panels)) if (panel !== except) panel.render(rotation);
    refresh();
  }

  const ghosts = new SlerpGhosts(byId("slerp"), () => { view.draw(); slerpView.draw(); });
  const view = new View3D(byId("view"), {
    getRotation: () => app.current,
    onRotate: (rotation) => setCurrent(rotation, { kind: "quat", values: FORMATS.quat.values(rotation, ctx) }),
    getGhosts: () => ghosts.forMainView(app.source.kind),
  });
  const slerpView = new View3D(byId("slerp-view"), { getRotation: () => ghosts.slerpPoint(), getGhosts: () => ghosts.ab() });
  const gimbal = new GimbalView(byId("gimbal"), byId("gimbal-legend"));
  // The pose card's translation or point changed: the code box and the link follow.
  const poseChanged = () => { if (!byId("code").hidden) showCode(); scheduleLink(); };
  const vector = new VectorPanel({ getRotation: () => app.current, onChange: () => { pose.update(); poseChanged(); } });
  const pose = new PosePanel({
    getCtx: () => ctx, getRotation: () => app.current, onChange: poseChanged,
    getPoint: () => (byId("vec-error").hidden ? vector.value : null),
  });
  const slerp = new SlerpPanel({
    getCtx: () => ctx,
    getCurrent: () => app.current,
    onChange: () => {
      if (["slerp", "difference", "composition"].includes(app.source.kind)) {
        setCurrent(slerp.compute(app.source.kind), { kind: app.source.kind });
      } else {
        refresh(); // the views show the new A or B
      }
    },
    onSlide: () => setCurrent(slerp.compute("slerp"), { kind: "slerp" }),
    onShowDifference: () => setCurrent(slerp.compute("difference"), { kind: "difference" }),
    onShowComposition: () => setCurrent(slerp.compute("composition"), { kind: "composition" }),
  });
  ghosts.slerp = slerp;
  byId("play").addEventListener("click", () => { if (slerp.playing) ghosts.reveal(); });

  function refresh() {
    view.draw();
    slerpView.draw();
    showLock(app.current, ctx.seq, ctx.units);
    say(byId("euler-alt"), otherSolutionText(app.current, ctx.seq, ctx.units === "deg"));
    gimbal.show(ctx.seq, app.current.toEuler(ctx.seq).angles);
    vector.update();
    pose.update();
    if (!byId("code").hidden) showCode();
    scheduleLink();
  }

  // --- units, quaternion order, Euler sequence
  const seqSelect = byId("seq");
  for (const [label, list] of [["intrinsic (moving axes)", INTRINSIC], ["extrinsic (fixed axes)", EXTRINSIC]]) {
    seqSelect.append(el("optgroup", { label }, ...list.map((s) => el("option", { value: s }, s))));
  }

  function syncControls() {
    for (const r of document.querySelectorAll("input[name=units]")) r.checked = r.value === ctx.units;
    for (const r of document.querySelectorAll("input[name=order]")) r.checked = r.value === ctx.order;
    seqSelect.value = ctx.seq;
    syncSettingsControls(ctx);
  }

  /** Units, order or sequence changed: show the same rotations the new way. */
  function ctxChanged() {
    for (const panel of Object.values(panels)) {
      panel.relabel();
      panel.render(app.current);
    }
    const format = FORMATS[app.source.kind];
    if (format) {
      // Back under the settings the source was typed in: its numbers as typed (a degrees →
      // radians → degrees round trip must not turn 30 into 30.000000000000004); otherwise
      // the same rotation in the new reading.
      const typed = app.typed;
      app.source = typed && typed.source.kind === app.source.kind && typed.reading === format.reading(ctx)
        ? typed.source
        : { kind: app.source.kind, values: format.values(app.current, ctx) };
    }
    slerp.ctxChanged();
    refresh();
  }

  document.querySelectorAll("input[name=units]").forEach((r) =>
    r.addEventListener("change", () => { ctx.units = r.value; ctxChanged(); }));
  document.querySelectorAll("input[name=order]").forEach((r) =>
    r.addEventListener("change", () => {
      const before = ctx.order;
      ctx.order = r.value;
      // A quaternion edit in progress keeps each number with its letter.
      const perm = ctx.order.split("").map((c) => before.indexOf(c));
      for (const input of [panels.quat, slerp.inputs.a, slerp.inputs.b]) {
        if (input.format === "quat" && input.inError) input.reorder(perm);
      }
      ctxChanged();
    }));
  seqSelect.addEventListener("change", () => { ctx.seq = seqSelect.value; ctxChanged(); });
  onSettingsChange((key, value) => {
    if (key === "layout" && value !== ctx.layout) {
      // A matrix edit in progress keeps each number with its entry (a transpose).
      for (const [input, n] of [[panels.matrix, 3], [panels.matrix4, 4]]) {
        if (input.inError) input.reorder(Array.from({ length: n * n }, (_, i) => (i % n) * n + Math.floor(i / n)));
      }
    }
    ctx[key] = value;
    if (key === "digits") {
      setDisplayDigits(value);
      showLockDemo();
    }
    syncSettingsControls(ctx);
    ctxChanged();
  });

  // --- state in the URL hash
  let linkTimer = null;
  function scheduleLink() {
    if (app.loading) return;
    clearTimeout(linkTimer);
    linkTimer = setTimeout(writeLink, 200);
  }

  function linkState() {
    const ab = slerp.state();
    const { kind, values, orthonormalize } = app.source;
    return { ...ctx, from: kind, r: values, ortho: !!orthonormalize, a: ab.a, b: ab.b, t: ab.t, vec: vector.value, translation: pose.value };
  }

  /** The address bar shows the page's state (replaced, so Back does not step through edits). */
  function replaceLink() {
    history.replaceState(null, "", "#" + encodeLink(linkState()));
  }

  function writeLink() {
    replaceLink();
    say(byId("link-error-text"), "");
    byId("link-error").hidden = true;
  }

  /** A link that was refused: its reason in the banner, and the address bar shows what the
   *  page shows instead (a refused link left there would be copied and shared as if it worked). */
  function showLinkError(message) {
    byId("link-error-text").textContent = message;
    byId("link-error").hidden = false;
    replaceLink();
  }
  byId("link-error-close").addEventListener("click", () => (byId("link-error").hidden = true));

  /** Load a whole state (link or preset); returns the library's message if its rotation is refused. */
  function applyState(s) {
    app.loading = true;
    slerp.stop();
    Object.assign(ctx, { units: s.units, order: s.order, seq: s.seq, digits: s.digits, layout: s.layout, dav: s.dav, davOrder: s.davOrder });
    setDisplayDigits(ctx.digits);
    showLockDemo();
    syncControls();
    for (const panel of Object.values(panels)) {
      panel.relabel();
      panel.clearError();
    }
    let problem = slerp.load(s);
    vector.fill(s.vec);
    pose.fill(s.translation);
    if (FORMATS[s.from]) {
      setCurrent(Rotation.identity(), { kind: "quat", values: ctx.order === "xyzw" ? [0, 0, 0, 1] : [1, 0, 0, 0] });
      const panel = panels[s.from];
      if (!panel.fill(s.r, { orthonormalize: !!s.ortho })) problem = panel.errorEl.textContent;
    } else {
      setCurrent(slerp.compute(s.from), { kind: s.from });
    }
    app.loading = false;
    return problem;
  }

  function loadLink() {
    let parsed;
    try {
      parsed = decodeLink(location.hash);
    } catch (err) {
      if (!(err instanceof LinkError)) throw err;
      applyState(defaults("deg"));
      showLinkError(`This link could not be read: ${err.message}. The page shows the default rotation instead.`);
      return;
    }
    const base = defaults(parsed.units);
    if (parsed.from) delete base.r;
    const problem = applyState({ ...base, ...parsed });
    if (problem) {
      showLinkError(`The link's rotation was refused: ${problem}`);
    } else {
      byId("link-error").hidden = true;
      writeLink();
    }
  }
  window.addEventListener("hashchange", loadLink);

  // --- presets
  function loadPreset(id) {
    const preset = PRESETS.find((p) => p.id === id);
    const base = defaults(preset.state.units);
    const before = { ...ctx };
    // A preset keeps the display settings (digits, layout, Davenport axes) the visitor chose.
    const kept = { digits: ctx.digits, layout: ctx.layout, dav: ctx.dav, davOrder: ctx.davOrder };
    applyState({ ...base, ...kept, ...preset.state });
    byId("link-error").hidden = true;
    writeLink();
    showPresetLoaded(preset, preset.state, before, ctx);
  }
  byId("presets").append(...PRESETS.map((p) =>
    el("li", {}, el("button", { type: "button", "data-preset": p.id }, p.title), " ", el("span", { class: "hint" }, p.text))));
  document.querySelectorAll("[data-preset]").forEach((b) =>
    b.addEventListener("click", () => loadPreset(b.dataset.preset)));

  // --- copy as code
  // The code box shows the JS (Copy as code) or a snippet for another library, and follows edits.
  const CODE = {
    js: ["JavaScript that reproduces the current conversion", () => codeFor({ source: app.source, ctx, ab: slerp.state(), rotation: app.current, pose: pose.forCode() })],
    three: ["three.js code for the current rotation", () => threeSnippet(app.current, ctx.seq)],
    ros: ["ROS (tf2) code for the current rotation", () => rosSnippet(app.current)],
    scipy: ["numpy and scipy code for the current rotation", () => scipySnippet(app.current, ctx.seq)],
  };
  app.codeKind = "js";
  function showCode(kind = app.codeKind) {
    app.codeKind = kind;
    const pre = byId("code");
    pre.textContent = CODE[kind][1]();
    pre.setAttribute("aria-label", CODE[kind][0]);
    pre.hidden = false;
    return pre.textContent;
  }
  byId("copy-code").addEventListener("click", async () => {
    const code = showCode("js");
    const status = byId("copy-status");
    try {
      await navigator.clipboard.writeText(code);
      status.textContent = "Copied to the clipboard.";
    } catch {
      status.textContent = "The clipboard is not available here: copy the code from the box below.";
    }
  });
  // Snippets for other libraries: shown in the code box and copied.
  for (const [kind, what] of [["three", "the three.js snippet"], ["ros", "the ROS snippet"], ["scipy", "the numpy / scipy snippet"]]) {
    byId(`copy-${kind}`).addEventListener("click", () => toClipboard(showCode(kind), byId("copy-status"), what));
  }
  byId("copy-link").addEventListener("click", () => {
    clearTimeout(linkTimer);
    writeLink();
    toClipboard(location.href, byId("copy-status"), "the link");
  });

  showLockDemo();
  loadLink();
  document.documentElement.dataset.ready = "true";
}

start();
