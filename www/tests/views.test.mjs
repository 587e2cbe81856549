// What a visitor sees after a preset, during a SLERP, and in the gimbal (issue 14,
// items 9, 10 and 14), in headless Chromium at desktop and phone sizes.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, open, fields, close } from "./browser.mjs";
import { PRESETS } from "../js/presets.js";
import { Rotation } from "../../pkg/dist/node.js";

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const noProblems = (page) => assert.deepEqual(page.problems, [], "console errors, page errors or failed requests");
const text = (page, sel) => page.locator(sel).textContent();
const DESKTOP = { width: 1280, height: 800 }, PHONE = { width: 390, height: 844 };

/** Whether an element's box lies (at least `part` of its height) inside the viewport. */
const inView = (page, sel, part = 1) => page.$eval(sel, (e, part) => {
  const r = e.getBoundingClientRect();
  const visible = Math.min(r.bottom, innerHeight) - Math.max(r.top, 0);
  return r.height > 0 && visible >= part * Math.min(r.height, innerHeight) - 1;
}, part);

// --- item 9: presets and demo buttons
test("each preset's text speaks in the units the preset sets (issue 14, item 9)", () => {
  for (const p of PRESETS) {
    const words = `${p.title} ${p.text}`;
    if (p.state.units === "rad") {
      assert.doesNotMatch(words, /°/, `${p.id} sets radians but speaks in degrees`);
      assert.match(p.text, /\brad\b|radians/, `${p.id} sets radians: its text says so`);
    } else {
      assert.doesNotMatch(words, /\brad\b|radians/, `${p.id} sets degrees but speaks in radians`);
    }
  }
});

test("a preset brings the panels into view and says what it set, with any switch of units, order or sequence (issue 14, item 9)", async () => {
  const page = await open(env, "", DESKTOP);
  await page.emulateMedia({ reducedMotion: "reduce" });
  const click = async (sel) => {
    await page.locator(sel).scrollIntoViewIfNeeded();
    assert.equal(await inView(page, "#panels", 0.3), false, "the panels are out of view before the click");
    await page.locator(sel).click();
  };
  await click("#presets [data-preset=difference]");
  // Reduced motion: the jump is immediate. The status line is just above the first panel.
  assert.ok(await inView(page, "#preset-status"), "the status line is in view");
  assert.ok(await inView(page, "#panel-quat"), "the first panel is in view");
  assert.ok(await inView(page, "#view", 0.5), "most of the 3D view is in view");
  assert.equal(await page.locator("#preset-status").getAttribute("role"), "status");
  assert.equal(await text(page, "#preset-status"),
    `Loaded “${PRESETS[0].title}”: the panels show A⁻¹·B of the SLERP card's A and B. ` +
    "Angles are now in radians (they were in degrees).");

  await click("#presets [data-preset=rotate-x]");
  assert.ok(await inView(page, "#preset-status"));
  assert.ok(await inView(page, "#panel-quat"));
  assert.match(await text(page, "#preset-status"),
    /^Loaded “Rotate \(1, 0, 0\) by q = .*”: the quaternion panel holds its numbers and “Rotate a vector” its vector\. Angles are now in degrees \(they were in radians\)\. Quaternions are now in the order w, x, y, z \(it was x, y, z, w\)\.$/);

  // The demo buttons of the gimbal-lock card do the same; a sequence switch is named.
  await click("#lock-demo [data-preset=gimbal-zyz]");
  assert.ok(await inView(page, "#preset-status"));
  assert.ok(await inView(page, "#panel-euler"));
  assert.match(await text(page, "#preset-status"),
    /the euler angles panel holds its numbers and the SLERP card its A and B\. Quaternions are now in the order x, y, z, w \(it was w, x, y, z\)\. The Euler sequence is now ZYZ \(it was ZYX\)\.$/);
  // Nothing switched: nothing is said about settings.
  await click("#presets [data-preset=gimbal-zyz]");
  assert.match(await text(page, "#preset-status"), /its A and B\.$/);
  // The next edit makes the line stale: it goes.
  await page.locator("#panel-euler .fields input").nth(0).fill("5");
  assert.equal(await page.locator("#preset-status").isVisible(), false);
  await click("#presets [data-preset=negated]");
  assert.equal(await page.locator("#preset-status").isVisible(), true);
  await page.locator("input[name=units][value=rad]").check();
  assert.equal(await page.locator("#preset-status").isVisible(), false, "a switch of units hides it too");
  noProblems(page);
  await page.close();
});

test("without reduced motion the panels scroll into view smoothly, at phone width too (issue 14, item 9)", async () => {
  for (const viewport of [DESKTOP, PHONE]) {
    const page = await open(env, "", viewport);
    await page.emulateMedia({ reducedMotion: "no-preference" });
    await page.locator("#presets [data-preset=wrap]").scrollIntoViewIfNeeded();
    await page.locator("#presets [data-preset=wrap]").click();
    await page.waitForFunction(() => {
      const r = document.getElementById("preset-status").getBoundingClientRect();
      const panel = document.getElementById("panel-rotvec").getBoundingClientRect();
      return r.top >= -1 && panel.bottom <= innerHeight;
    });
    assert.match(await text(page, "#preset-status"), /^Loaded “\(0, 0, 179°\) and \(0, 0, −179°\) are 2° apart”/);
    noProblems(page);
    await page.close();
  }
});

// --- item 10: the SLERP card in the 3D views
const pixels = (page, id) => page.$eval(`#${id}`, (c) => c.toDataURL());
const quatText = (r) => Array.from(r.toQuaternionArray("xyzw"), (x) => Number(x.toPrecision(6))).join(",");
const ghostsOf = (page, id) => page.$eval(`#${id}`, (c) => c.dataset.ghosts);
const bodyOf = (page, id) => page.$eval(`#${id}`, (c) => c.dataset.body);
const deg = { degrees: true };

test("Play and the slider show A.slerp(B, t) in a view next to the slider, in view at 1280×800 and 390×844 (issue 14, item 10)", async () => {
  const A = Rotation.identity(), B = Rotation.fromRotationVector([0, 0, 90], deg);
  for (const viewport of [DESKTOP, PHONE]) {
    const page = await open(env, "#units=deg&a=rotvec:0,0,0&b=rotvec:0,0,90&t=0", viewport);
    await page.emulateMedia({ reducedMotion: "reduce" });
    assert.equal(await ghostsOf(page, "slerp-view"), `A:${quatText(A)} B:${quatText(B)}`);
    assert.equal(await bodyOf(page, "slerp-view"), quatText(A));
    // The slider: the card's view follows t, and it sits next to the slider.
    const before = await pixels(page, "slerp-view");
    await page.locator("#t").fill("0.5");
    assert.equal(await bodyOf(page, "slerp-view"), quatText(A.slerp(B, 0.5)));
    assert.notEqual(await pixels(page, "slerp-view"), before, "the card's view changed");
    assert.ok(await inView(page, "#slerp-view"), `${viewport.width}: the card's view is in view while the slider is used`);
    // Play with the Play button at the very top of the window: the view is brought into view.
    await page.$eval("#play", (b) => b.scrollIntoView({ block: "start" }));
    await page.locator("#play").click();
    await page.waitForFunction(() => document.getElementById("t-value").textContent !== "0.5");
    assert.ok(await inView(page, "#slerp-view"), `${viewport.width}: the card's view is in view during Play`);
    const t = Number(await page.locator("#t").inputValue());
    await page.locator("#play").click();
    const shown = (await bodyOf(page, "slerp-view")).split(",").map(Number);
    const tNow = Number(await page.locator("#t").inputValue());
    close(shown, Array.from(A.slerp(B, tNow).toQuaternionArray("xyzw")), 1e-5);
    assert.ok(t !== 0.5 || tNow !== 0.5, "t moved");
    noProblems(page);
    await page.close();
  }
});

test("editing A or B draws them (and the slerp point) as ghosts in the 3D view; leaving the card removes them (issue 14, item 10)", async () => {
  const page = await open(env, "#units=deg&seq=ZYX&from=euler&r=30,20,10&a=rotvec:0,0,0&b=rotvec:0,0,90&t=0.5", DESKTOP);
  assert.equal(await ghostsOf(page, "view"), "", "no ghosts before the card is used");
  const before = await pixels(page, "view");
  await page.locator("#rot-b .fields input").nth(2).fill("120");
  const A = Rotation.identity(), B = Rotation.fromRotationVector([0, 0, 120], deg);
  assert.equal(await ghostsOf(page, "view"), `A:${quatText(A)} B:${quatText(B)} t:${quatText(A.slerp(B, 0.5))}`);
  assert.equal(await bodyOf(page, "view"), quatText(Rotation.fromEuler("ZYX", [30, 20, 10], deg)), "the body is still the panels' rotation");
  assert.notEqual(await pixels(page, "view"), before, "the ghosts are drawn");
  assert.equal(await ghostsOf(page, "slerp-view"), `A:${quatText(A)} B:${quatText(B)}`, "the card's view follows B");

  // The slider makes the body the slerp point: A and B stay as ghosts.
  await page.locator("#t").fill("0.25");
  assert.equal(await ghostsOf(page, "view"), `A:${quatText(A)} B:${quatText(B)}`);
  assert.equal(await bodyOf(page, "view"), quatText(A.slerp(B, 0.25)));

  // An edit in the panels ends the card's use: no ghosts.
  await page.locator("#panel-euler .fields input").nth(0).focus();
  await page.locator("#panel-euler .fields input").nth(0).fill("40");
  assert.equal(await ghostsOf(page, "view"), "");
  // The difference shown in the panels puts the card in use again.
  await page.locator("#show-difference").click();
  assert.match(await ghostsOf(page, "view"), /^A:\S+ B:\S+ t:\S+$/);
  noProblems(page);
  await page.close();
});

// --- item 14: what "the lecture" is; the gimbal's rings in symmetric sequences
test("the page says what the lecture is where it first mentions it, and no heading leans on it (issue 14, item 14)", async () => {
  const page = await open(env);
  const body = await page.evaluate(() => document.body.innerText);
  const first = body.search(/lecture/i);
  assert.ok(first >= 0);
  const sentence = body.slice(body.lastIndexOf(".", first) + 1, body.indexOf(".", first + 40) + 1);
  assert.match(sentence, /the lecture “Four different ways to represent rotation”, a course lecture on 3D rotations/);
  const headings = await page.$$eval("h1, h2, h3, legend", (els) => els.map((e) => e.textContent));
  for (const h of headings) assert.doesNotMatch(h, /lecture/i, h);
  noProblems(page);
  await page.close();
});

test("in symmetric sequences (ZYZ, XYX, …) each gimbal ring has its own colour with 3:1 contrast, and a legend tells them apart (issue 14, item 14)", async () => {
  const page = await open(env, "#units=deg&seq=ZYZ&from=euler&r=30,40,50");
  const look = () => page.evaluate(() => {
    const canvas = document.getElementById("gimbal");
    // A copy, read once (reading the page's canvas again and again makes Chromium warn).
    const copy = document.createElement("canvas");
    [copy.width, copy.height] = [canvas.width, canvas.height];
    const context = copy.getContext("2d", { willReadFrequently: true });
    context.drawImage(canvas, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    const counts = {};
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] !== 255) continue;
      const hex = "#" + [0, 1, 2].map((k) => data[i + k].toString(16).padStart(2, "0")).join("");
      counts[hex] = (counts[hex] || 0) + 1;
    }
    return { rings: canvas.dataset.rings, counts, legend: document.getElementById("gimbal-legend").textContent };
  });
  for (const [seq, expected] of [
    ["ZYZ", "Rings: outer Z (blue), middle Y (green), inner Z (orange, dashed)."],
    ["ZXZ", "Rings: outer Z (blue), middle X (red), inner Z (orange, dashed)."],
    ["XYX", "Rings: outer X (red), middle Y (green), inner X (purple, dashed)."],
    ["YZY", "Rings: outer Y (green), middle Z (blue), inner Y (orange, dashed)."],
    ["zyz", "Rings: outer Z (blue), middle Y (green), inner Z (orange, dashed)."],
    ["ZYX", "Rings: outer Z (blue), middle Y (green), inner X (red)."],
  ]) {
    await page.selectOption("#seq", seq);
    const { rings, counts, legend } = await look();
    assert.equal(legend, expected, seq);
    const colors = rings.split(" ").map((r) => r.split(":")[1]);
    assert.equal(new Set(colors).size, 3, `${seq}: three ring colours (${rings})`);
    // Each ring's colour is painted (solid pixels of the 5 px line), and the legend's swatches.
    for (const c of colors) assert.ok((counts[c] || 0) > 40, `${seq}: ${c} painted ${counts[c] || 0} px`);
  }
  // Every ring colour has at least 3:1 contrast with the canvas background.
  const worst = await page.evaluate(async () => {
    const { AXIS_COLORS } = await import("./js/projection.js");
    const { SECOND_AXIS_COLORS } = await import("./js/gimbal-colors.js");
    const canvas = document.getElementById("gimbal");
    const rgb = (text) => [...text.matchAll(/rgba?\((\d+), (\d+), (\d+)/g)].map((m) => m.slice(1, 4).map(Number));
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    const luminance = (c) => c.map((v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; })
      .reduce((sum, v, i) => sum + v * [0.2126, 0.7152, 0.0722][i], 0);
    const backgrounds = rgb(getComputedStyle(canvas).backgroundImage);
    const ratio = (a, b) => { const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };
    if (backgrounds.length < 2) return { error: "no background read" };
    return Object.fromEntries([...Object.values(AXIS_COLORS), ...Object.values(SECOND_AXIS_COLORS)]
      .map((c) => [c, Math.min(...backgrounds.map((b) => ratio(hex(c), b)))]));
  });
  assert.equal(worst.error, undefined);
  for (const [c, r] of Object.entries(worst)) assert.ok(r >= 3, `${c}: ${r.toFixed(2)}:1`);
  const described = await page.$eval("#gimbal", (c) => c.getAttribute("aria-describedby"));
  assert.match(described, /gimbal-legend/);
  noProblems(page);
  await page.close();
});
