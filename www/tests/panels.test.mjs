// The playground's panels at any width, its precision and copying, and its added panels,
// views and export snippets (issue 14, items 4, 16 and 18), in headless Chromium.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFile } from "node:child_process";
import { promisify } from "node:util";
import * as THREE from "three";
import { join } from "node:path";
import { launch, open, fields, texts, type, typeAll, close, ROOT } from "./browser.mjs";
import { decodeLink, encodeLink, LinkError } from "../js/link.js";
import { copyText } from "../js/copy.js";
import { Rotation } from "../../pkg/dist/node.js";

// The venv of scripts/setup.sh python (make test-browser makes it): numpy and scipy.
const PYTHON = join(ROOT, "bench", ".venv", "bin", "python");
let env;

before(async () => {
  env = await launch();
  await env.context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(env.url).origin });
});
after(async () => { await env?.close(); });

const noProblems = (page) => assert.deepEqual(page.problems, [], "console errors, page errors or failed requests");
const text = (page, sel) => page.locator(sel).textContent();
const clipboard = (page) => page.evaluate(() => navigator.clipboard.readText());
const sameBits = (a, b) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
const python = async (code) => (await promisify(execFile)(PYTHON, ["-c", code])).stdout;
const ALL_PANELS = ["quat", "matrix", "axis", "rotvec", "euler", "mrp", "davenport", "matrix4"].map((k) => `panel-${k}`);

/** Put the page's clipboard text in after a click, waiting for the copy to land. */
async function copied(page, selector) {
  await page.evaluate(() => navigator.clipboard.writeText("(nothing yet)"));
  await page.locator(selector).click();
  await page.waitForFunction(async () => (await navigator.clipboard.readText()) !== "(nothing yet)");
  return clipboard(page);
}

// --- item 4: no number broken or cut, at phone and tablet widths

/** Everything on the page that cuts or spills text: inputs whose value is wider than the
 *  input, boxes whose content is wider than the box (unless the box scrolls: its scrollbar is
 *  the sign), table cells whose number wraps onto a second line, and sideways page scrolling. */
function layoutFaults() {
  const faults = [];
  const where = (e) => `${e.tagName.toLowerCase()}${e.id ? "#" + e.id : ""}${e.className ? "." + e.className : ""}` +
    ` in ${e.closest("[id]")?.id}`;
  for (const e of document.querySelectorAll("body *")) {
    const style = getComputedStyle(e);
    if (style.display === "none" || style.display === "inline" || e.tagName === "CANVAS" || !e.getClientRects().length) continue;
    if (e.tagName === "INPUT" && e.type === "text") {
      if (e.scrollWidth > e.clientWidth) faults.push(`${where(e)}: "${e.value}" needs ${e.scrollWidth}px, has ${e.clientWidth}px`);
      continue;
    }
    if (["auto", "scroll"].includes(style.overflowX)) continue;
    if (e.scrollWidth > e.clientWidth + 1) faults.push(`${where(e)}: content ${e.scrollWidth}px wide in ${e.clientWidth}px`);
  }
  for (const td of document.querySelectorAll("td")) {
    const range = document.createRange();
    range.selectNodeContents(td);
    const lines = new Set([...range.getClientRects()].map((r) => Math.round(r.top)));
    if (lines.size > 1) faults.push(`td "${td.textContent}" in ${td.closest("[id]")?.id} is broken over ${lines.size} lines`);
  }
  const sideways = document.documentElement.scrollWidth - innerWidth;
  if (sideways > 0) faults.push(`the page scrolls sideways by ${sideways}px`);
  return faults;
}

test("at 320, 390 and 768 px no number is broken across lines or cut off: matrix fields and tables fit or reflow (issue 14, item 4)", async () => {
  // The state: B = 60, −40, 90 (A⁻¹·B has −0.0413002351), the default ZYX (30, 20, 10).
  const faults = {};
  for (const width of [320, 390, 768, 800]) {
    const page = await open(env, "", { width, height: 800 });
    const found = await page.evaluate(layoutFaults);
    if (found.length) faults[width] = found;
    // The numbers the issue saw cut and broken are shown whole.
    assert.ok((await texts(page, "panel-matrix")).includes("0.378522306"));
    assert.ok((await page.$$eval("#ab-matrix td", (tds) => tds.map((t) => t.textContent))).includes("-0.0413002351"));
    noProblems(page);
    await page.close();
  }
  assert.deepEqual(faults, {});
});

test("phone-width pass: at 320, 390 and 768 px, with 9 and 17 digits and in every format, no text overflows its box and no value its input (issue 14, item 4)", async () => {
  const states = [
    "", "#digits=17", "#digits=17&layout=column-major&units=rad",
    "#from=euler&r=0.001,-0.00001234,179.99&seq=zxz&digits=12&a=quat:0.1,0.2,0.3,0.9&b=axis:1,2,3,-170",
  ];
  for (const width of [320, 390, 768]) {
    for (const hash of states) {
      const page = await open(env, hash, { width, height: 800 });
      // The cards with results, the code box and the notes shown too.
      if (await page.locator("#copy-three").count()) await page.locator("#copy-three").click();
      const faults = await page.evaluate(layoutFaults);
      assert.deepEqual(faults, [], `at ${width} px, ${hash || "the default state"}`);
      for (const id of [...ALL_PANELS, "pose", "panel-translation"]) assert.ok(await page.locator(`#${id}`).isVisible(), id);
      noProblems(page);
      await page.close();
    }
  }
});

test("a matrix keeps its rows where they fit: 3 (or 4) fields a line on a wide screen and at 390 px", async () => {
  for (const [width, panel, perLine] of [[1280, "panel-matrix", 3], [1280, "panel-matrix4", 4], [390, "panel-matrix", 3], [390, "panel-matrix4", 1]]) {
    const page = await open(env, "", { width, height: 800 });
    const tops = await page.$$eval(`#${panel} .fields input`, (els) => els.map((e) => Math.round(e.getBoundingClientRect().top)));
    const first = tops.filter((t) => t === tops[0]).length;
    assert.equal(first, perLine, `${panel} at ${width} px: ${tops.join(" ")}`);
    await page.close();
  }
});

// --- item 16: digits and full-precision copies

test("the digits setting: every output follows it, 1 to 17 significant digits, and the link keeps it (issue 14, item 16)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10&a=rotvec:0,0,0&b=rotvec:60,-40,90");
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  const q = r.toQuaternionArray();
  assert.deepEqual(await texts(page, "panel-quat"), q.map((x) => String(Number(x.toPrecision(9)))), "9 by default");
  await page.locator("#digits").selectOption("17");
  assert.deepEqual((await texts(page, "panel-quat")).map(Number), q, "17 digits: every bit");
  assert.deepEqual((await texts(page, "panel-matrix")).map(Number), r.toMatrix().flat());
  assert.deepEqual((await texts(page, "panel-mrp")).map(Number), r.toModifiedRodrigues());
  const d = Rotation.fromRotationVector([0, 0, 0]).difference(Rotation.fromRotationVector([60, -40, 90], { degrees: true }));
  const cells = await page.$$eval("#ab-matrix td", (tds) => tds.map((t) => Number(t.textContent)));
  assert.deepEqual(cells, d.toMatrix().flat(), "the A⁻¹·B table too");
  assert.match(await text(page, "#ab-angle"), new RegExp(`^${String(d.toAxisAngle({ degrees: true }).angle).replace(".", "\\.")}°$`));
  await page.waitForFunction(() => location.hash.includes("digits=17"));

  await page.locator("#digits").selectOption("4");
  assert.deepEqual(await texts(page, "panel-quat"), ["0.03813", "0.1893", "0.2393", "0.9515"]);
  assert.equal(await text(page, "#ab-angle"), "115.3°");
  assert.match(await text(page, "#euler-alt"), /\(-150, 160, -170\)°/);
  assert.equal(await text(page, "#vec-out"), "(0.8138, 0.4698, -0.342)");
  const demo = Rotation.fromEuler("ZYX", [0, 90, 0], { degrees: true }).angleTo(Rotation.fromEuler("ZYX", [90, 89, 90], { degrees: true }), { degrees: true });
  assert.equal(await text(page, "#demo-zyx"), `${Number(demo.toPrecision(4))}°`, "the gimbal-lock card too");
  // A preset keeps the chosen digits.
  await page.locator("#presets [data-preset]").first().click();
  assert.equal(await page.locator("#digits").inputValue(), "4");
  assert.ok((await texts(page, "panel-quat")).every((t) => t.replace(/^-?0?\.?0*/, "").replace(".", "").length <= 4));
  await page.goto(env.url + "#from=euler&r=30,20,10&a=rotvec:0,0,0&b=rotvec:60,-40,90&digits=4");
  await page.waitForSelector("html[data-ready=true]");
  // Typing keeps working at any setting: the typed text stays, the others follow.
  await type(page, "panel-euler", 0, "45");
  assert.deepEqual(await texts(page, "panel-euler"), ["45", "20", "10"]);
  const link = await page.evaluate(async () => { await new Promise((r) => setTimeout(r, 300)); return location.hash; });
  assert.match(link, /digits=4/);
  const again = await open(env, link);
  assert.equal(await again.locator("#digits").inputValue(), "4");
  assert.equal((await texts(again, "panel-quat"))[0].replace(/^-/, "").length <= 7, true);
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

test("the copy button of every panel copies its values at full precision as JSON, numpy or plain text (issue 14, item 16)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  const q = r.toQuaternionArray();
  // JSON: every number its shortest round-trip form; JSON.parse gives the bits back.
  const json = await copied(page, "#panel-quat [data-action=copy]");
  assert.equal(json, `[${q.join(", ")}]`);
  assert.ok(sameBits(JSON.parse(json), q));
  assert.match(await text(page, "#quat-copied"), /^Copied/);
  const matrixJson = JSON.parse(await copied(page, "#panel-matrix [data-action=copy]"));
  assert.ok(sameBits(matrixJson.flat(), r.toMatrix().flat()) && matrixJson.length === 3, "rows, nested");
  const expected = {
    "panel-axis": [...r.toAxisAngle({ degrees: true }).axis, r.toAxisAngle({ degrees: true }).angle],
    "panel-rotvec": r.toRotationVector({ degrees: true }),
    "panel-euler": r.toEuler("ZYX", { degrees: true }).angles.map((x, i) => [30, 20, 10][i]), // the typed source
    "panel-mrp": r.toModifiedRodrigues(),
    "panel-davenport": r.toDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "intrinsic", { degrees: true }).angles,
    "panel-matrix4": Array.from(r.toMatrix4()),
  };
  for (const [id, values] of Object.entries(expected)) {
    const got = JSON.parse(await copied(page, `#${id} [data-action=copy]`));
    assert.ok(sameBits(got.flat(), values), `${id}: ${JSON.stringify(got)}`);
  }

  // numpy: evaluated by numpy, the same bits.
  await page.locator("#copy-form").selectOption("numpy");
  const numpyQ = await copied(page, "#panel-quat [data-action=copy]");
  assert.equal(numpyQ, `np.array([${q.join(", ")}])`);
  const numpyM = await copied(page, "#panel-matrix [data-action=copy]");
  assert.match(numpyM, /^np\.array\(\[\[/);
  const fromNumpy = JSON.parse(await python(`import numpy as np, json\nprint(json.dumps([${numpyQ}.tolist(), ${numpyM}.tolist()]))`));
  assert.ok(sameBits(fromNumpy[0], q));
  assert.ok(sameBits(fromNumpy[1].flat(), r.toMatrix().flat()));

  // plain: space-separated (a matrix a row a line).
  await page.locator("#copy-form").selectOption("plain");
  const plain = await copied(page, "#panel-quat [data-action=copy]");
  assert.equal(plain, q.join(" "));
  const plainM = await copied(page, "#panel-matrix [data-action=copy]");
  assert.equal(plainM.split("\n").length, 3);
  assert.ok(sameBits(plainM.split(/\s+/).map(Number), r.toMatrix().flat()));

  // Pasting the copied quaternion back: the page holds exactly those bits (link, copy again).
  const other = await open(env);
  await typeAll(other, "panel-quat", plain.split(" "));
  await other.waitForFunction(() => location.hash.includes("from=quat"));
  const hash = decodeLink(await other.evaluate(() => location.hash));
  assert.ok(sameBits(hash.r, q), `the link's quaternion ${hash.r} is the copied one`);
  assert.equal(await copied(other, "#panel-quat [data-action=copy]"), json);
  // …and it is the same rotation.
  assert.ok(Rotation.fromQuaternion(hash.r).equals(r, 1e-15));

  // A panel with an edit in error has nothing to copy, and says so.
  await type(page, "panel-quat", 0, "abc");
  await page.locator("#panel-quat [data-action=copy]").click();
  assert.match(await text(page, "#quat-copied"), /Fix or discard the edit first/);
  noProblems(page);
  noProblems(other);
  await page.close();
  await other.close();
});

test("copy forms: the numpy form of a column-major matrix reshapes column by column", async () => {
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  const col = Array.from(r.toMatrixArray("column-major"));
  assert.equal(copyText(col, "json", { n: 3, layout: "column-major" }), `[${col.join(", ")}]`);
  assert.equal(copyText(col, "plain", { n: 3, layout: "column-major" }), col.join(" "));
  const numpy = copyText(col, "numpy", { n: 3, layout: "column-major" });
  const rows = JSON.parse(await python(`import numpy as np, json\nprint(json.dumps(${numpy}.tolist()))`));
  assert.ok(sameBits(rows.flat(), r.toMatrix().flat()), "numpy's rows are the matrix's rows");
  assert.throws(() => copyText(col, "csv"), TypeError);
});

// --- item 18a: the other Euler solution

test("the other Euler solution under the Euler panel; at gimbal lock it says there is none (issue 14, item 18a)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  assert.equal(await text(page, "#euler-alt"), "The other solution: (-150, 160, -170)° gives the same rotation.");
  // For every sequence (Tait–Bryan and proper, intrinsic and extrinsic) the shown triple is
  // another solution: the same rotation by the library, other angles.
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  for (const seq of ["XYZ", "YXZ", "zyx", "ZYZ", "XYX", "zxz", "yzy"]) {
    await page.locator("#seq").selectOption(seq);
    const shown = await text(page, "#euler-alt");
    const m = /^The other solution: \(([^)]*)\)° gives the same rotation\.$/.exec(shown);
    assert.ok(m, `${seq}: ${shown}`);
    const other = m[1].split(", ").map(Number);
    assert.ok(Rotation.fromEuler(seq, other, { degrees: true }).equals(r, 1e-7), `${seq}: ${other}`);
    const first = r.toEuler(seq, { degrees: true }).angles;
    assert.ok(Math.abs(other[1] - first[1]) > 1, `${seq}: a different middle angle (${other} vs ${first})`);
  }
  // Radians follow the units.
  await page.locator("#seq").selectOption("ZYX");
  await page.locator("input[name=units][value=rad]").check();
  assert.match(await text(page, "#euler-alt"), /^The other solution: \(-2\.61799388, 2\.7925268, -2\.96705973\) rad/);
  // Gimbal lock: none, and which combination of the first and third angles is fixed.
  for (const [seq, angles, kept] of [["ZYX", [0, 90, 0], "difference"], ["ZYX", [10, -90, 0], "sum"], ["ZYZ", [40, 0, 0], "sum"], ["ZYZ", [40, 180, 0], "difference"]]) {
    const locked = await open(env, `#from=euler&seq=${seq}&r=${angles}`);
    const shown = await text(locked, "#euler-alt");
    assert.match(shown, new RegExp(`^No single other solution: at gimbal lock infinitely many .*only the ${kept} of the first and third angles is fixed`), `${seq} ${angles}`);
    // The library agrees: turning the two angles so that the combination is kept keeps the rotation.
    const [a, b, c] = angles, d = 25;
    const same = kept === "sum" ? [a + d, b, c - d] : [a + d, b, c + d];
    assert.ok(Rotation.fromEuler(seq, same, { degrees: true }).equals(Rotation.fromEuler(seq, angles, { degrees: true }), 1e-12));
    noProblems(locked);
    await locked.close();
  }
  noProblems(page);
  await page.close();
});

// --- item 18b: the matrix layout

test("the matrix layout: column-major fields, labels, editing, link, code and copy (issue 14, item 18b)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  await page.locator("#layout").selectOption("column-major");
  close(await fields(page, "panel-matrix"), Array.from(r.toMatrixArray("column-major")), 1e-9);
  close(await fields(page, "panel-matrix4"), Array.from(r.toMatrix4({ layout: "column-major" })), 1e-9);
  assert.deepEqual(await page.$$eval("#panel-matrix .label", (l) => l.map((e) => e.textContent)),
    ["R11", "R21", "R31", "R12", "R22", "R32", "R13", "R23", "R33"]);
  assert.equal(await text(page, "#matrix-lines"), "columns");
  // Typing a column-major array (three.js Matrix3.elements): 90° about z.
  await typeAll(page, "panel-matrix", [0, 1, 0, -1, 0, 0, 0, 0, 1]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  await page.waitForFunction(() => location.hash.includes("layout=column-major") && location.hash.includes("from=matrix"));
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /Rotation\.fromMatrix\(\[0, 1, 0, -1, 0, 0, 0, 0, 1\], \{ layout: "column-major" \}\)/);
  const json = JSON.parse(await copied(page, "#panel-matrix [data-action=copy]"));
  assert.deepEqual(json, [0, 1, 0, -1, 0, 0, 0, 0, 1], "column-major copies flat, in the layout's order");
  // The link reproduces it; back to row-major, the same rotation shows as rows.
  const again = await open(env, await page.evaluate(() => location.hash));
  close(await fields(again, "panel-axis"), [0, 0, 1, 90]);
  assert.deepEqual(await texts(again, "panel-matrix"), ["0", "1", "0", "-1", "0", "0", "0", "0", "1"]);
  await again.locator("#layout").selectOption("row-major");
  assert.deepEqual(await texts(again, "panel-matrix"), ["0", "-1", "0", "1", "0", "0", "0", "0", "1"]);
  // A matrix edit in error keeps each number with its entry when the layout changes.
  await type(again, "panel-matrix", 1, "x");
  await again.locator("#layout").selectOption("column-major");
  assert.deepEqual(await texts(again, "panel-matrix"), ["0", "1", "0", "x", "0", "0", "0", "0", "1"]);
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

// --- item 18c: modified Rodrigues, Davenport and 4×4 panels

test("the modified Rodrigues, Davenport and 4×4 panels show the library's values and are editable (issue 14, item 18c)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  close(await fields(page, "panel-mrp"), r.toModifiedRodrigues(), 1e-9);
  close(await fields(page, "panel-davenport"), r.toDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "intrinsic", { degrees: true }).angles, 1e-7);
  close(await fields(page, "panel-matrix4"), Array.from(r.toMatrix4()), 1e-9);
  // The three.js-friendly default: x, y, z intrinsic (three.js's "XYZ").
  assert.equal(await page.locator("#dav-axes").inputValue(), "xyz");
  assert.equal(await page.locator("#dav-order").inputValue(), "intrinsic");

  // Modified Rodrigues: tan(90°/4) about z.
  await typeAll(page, "panel-mrp", [0, 0, Math.tan(Math.PI / 8)]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90], 1e-9);
  // Davenport about z, y and the oblique (x+z)/√2, extrinsic.
  await page.locator("#dav-axes").selectOption("zy-xz");
  await page.locator("#dav-order").selectOption("extrinsic");
  assert.deepEqual(await page.$$eval("#panel-davenport .label", (l) => l.map((e) => e.textContent)),
    ["1st: about z (°)", "2nd: about y (°)", "3rd: about (x+z)/√2 (°)"]);
  await typeAll(page, "panel-davenport", [90, 45, 30]);
  const dav = Rotation.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 1]], "extrinsic", [90, 45, 30], { degrees: true });
  close(await fields(page, "panel-quat"), dav.toQuaternionArray(), 1e-9);
  await page.waitForFunction(() => location.hash.includes("from=davenport") && location.hash.includes("dav=zy-xz"));
  const link = await page.evaluate(() => location.hash);
  assert.match(link, /davorder=extrinsic/);
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /Rotation\.fromDavenport\(\[\[0,0,1\],\[0,1,0\],\[1,0,1\]\], "extrinsic", \[90, 45, 30\], \{ degrees: true \}\)/);
  const again = await open(env, link);
  close(await fields(again, "panel-quat"), dav.toQuaternionArray(), 1e-9);
  assert.deepEqual(await texts(again, "panel-davenport"), ["90", "45", "30"]);

  // 4×4: a translation typed in is ignored (the rotation part is read), a shear is refused
  // with the nearest rotation offered.
  await typeAll(page, "panel-matrix4", [0, -1, 0, 5, 1, 0, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90], 1e-9);
  await typeAll(page, "panel-matrix4", [1, 0.1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assert.ok(await page.locator("#matrix4-error").isVisible());
  assert.ok(await page.locator("#panel-matrix4 [data-action=nearest]").isVisible());
  await page.locator("#panel-matrix4 [data-action=nearest]").click();
  assert.equal(await page.locator("#matrix4-error").isVisible(), false);
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

test("links with the new state are read strictly: digits, layout, Davenport axes and order, new formats", () => {
  const state = {
    units: "deg", order: "xyzw", seq: "ZYX", from: "matrix4", ortho: true, r: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    a: { format: "rotvec", values: [0, 0, 0] }, b: { format: "quat", values: [0, 0, 0, 1] }, t: 0, vec: [1, 0, 0],
    digits: 17, layout: "column-major", dav: "zy-xz", davOrder: "extrinsic",
  };
  assert.deepEqual(decodeLink(encodeLink(state)), state);
  // Defaults are left out of the link.
  const plain = encodeLink({ ...state, digits: 9, layout: "row-major", dav: "xyz", davOrder: "intrinsic" });
  assert.doesNotMatch(plain, /digits|layout|dav/);
  assert.deepEqual(decodeLink("#from=mrp&r=0,0,0.5").r, [0, 0, 0.5]);
  assert.deepEqual(decodeLink("#from=davenport&r=1,2,3").from, "davenport");
  const refused = {
    "#digits=18": /digits must be a whole number from 1 to 17/, "#digits=0": /digits/, "#digits=09": /digits/,
    "#digits=1e1": /digits/, "#digits=9.0": /digits/, "#digits=%209": /digits/, "#digits=-1": /digits/,
    "#layout=columns": /layout must be one of row-major, column-major/, "#layout=__proto__": /layout/,
    "#dav=xyz%3Cscript%3E": /dav must be one of/, "#dav=constructor": /dav must be one of/,
    "#davorder=Intrinsic": /davorder must be one of intrinsic, extrinsic/,
    "#from=matrix4&r=1,0,0,0,1,0,0,0,1": /needs 16 numbers/, "#from=mrp&r=1,2": /needs 3 numbers/,
    "#from=davenport": /needs r=/, "#from=mrp&r=0,0,0&ortho=1": /ortho=1 needs from=matrix/,
  };
  for (const [hash, reason] of Object.entries(refused)) {
    assert.throws(() => decodeLink(hash), (e) => e instanceof LinkError && reason.test(e.message), hash);
  }
});

test("a refused setting in a link shows the banner and the page keeps working", async () => {
  const page = await open(env, "#digits=99&from=euler&r=1,2,3");
  assert.ok(await page.locator("#link-error").isVisible());
  assert.match(await text(page, "#link-error-text"), /digits must be a whole number from 1 to 17/);
  await typeAll(page, "panel-euler", [90, 0, 0]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  noProblems(page);
  await page.close();
});

// --- item 18d: the composition A·B

test("the SLERP card shows the composition A·B next to A⁻¹·B (issue 14, item 18d)", async () => {
  const page = await open(env, "#a=rotvec:90,0,0&b=rotvec:0,0,90");
  const a = Rotation.fromRotationVector([90, 0, 0], { degrees: true });
  const b = Rotation.fromRotationVector([0, 0, 90], { degrees: true });
  for (const [r, textId, tbody] of [[a.compose(b), "ab-composition", "ab-compose-matrix"], [a.difference(b), "ab-difference", "ab-matrix"]]) {
    const { angle } = r.toAxisAngle({ degrees: true });
    assert.match(await text(page, `#${textId}`), new RegExp(`^${String(Number(angle.toPrecision(9))).replace(".", "\\.")}° about`));
    close(await page.$$eval(`#${tbody} td`, (tds) => tds.map((t) => Number(t.textContent))), r.toMatrix().flat(), 1e-8);
  }
  // The order is A·B (B acts first), not B·A: x̂ goes to ẑ.
  close(a.compose(b).apply([1, 0, 0]), [0, 0, 1], 1e-15);
  assert.notDeepEqual(await page.$$eval("#ab-compose-matrix td", (tds) => tds.map((t) => t.textContent)),
    b.compose(a).toMatrix().flat().map((x) => String(Number(x.toPrecision(9)))));
  // "Show A·B in the panels": the panels, the link and the code follow.
  await page.locator("#show-composition").click();
  close(await fields(page, "panel-quat"), a.compose(b).toQuaternionArray(), 1e-9);
  await page.waitForFunction(() => location.hash.includes("from=composition"));
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /const r = a\.compose\(b\);/);
  const again = await open(env, await page.evaluate(() => location.hash));
  close(await fields(again, "panel-quat"), a.compose(b).toQuaternionArray(), 1e-9);
  noProblems(again);
  await again.close();
  // It follows edits of A.
  await typeAll(page, "rot-a", [0, 0, 0]);
  close(await page.$$eval("#ab-compose-matrix td", (tds) => tds.map((t) => Number(t.textContent))), b.toMatrix().flat(), 1e-8);
  noProblems(page);
  await page.close();
});

// --- item 18e: Copy link

test("Copy link copies the address bar's link, up to date, which reproduces the page (issue 14, item 18e)", async () => {
  const page = await open(env);
  await typeAll(page, "panel-euler", [12, 34, 56]);
  await page.locator("#digits").selectOption("12");
  // At once, before the address bar's 200 ms update: the link is written first.
  const link = await copied(page, "#copy-link");
  assert.equal(link, await page.evaluate(() => location.href));
  assert.match(link, /from=euler&r=12,34,56/);
  assert.match(link, /digits=12/);
  assert.match(await text(page, "#copy-status"), /^Copied the link/);
  const again = await open(env, new URL(link).hash);
  assert.deepEqual(await texts(again, "panel-euler"), ["12", "34", "56"]);
  assert.deepEqual(await fields(again, "panel-quat"), await fields(page, "panel-quat"));
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

// --- item 18f: export snippets

/** Run a three.js snippet with the real three package; returns its q and e. */
function runThree(snippet) {
  const body = snippet.replace(/^import .*$/m, "").replace(/^const (\w+) =/gm, "out.$1 =");
  const out = {};
  new Function("THREE", "out", body)(THREE, out);
  return out;
}

test("three.js snippet: Quaternion(x, y, z, w) and Euler with three.js's (intrinsic) order, checked with three 0.187 (issue 14, item 18f)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  const TAIT_BRYAN = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"];
  for (const seq of [...TAIT_BRYAN, ...TAIT_BRYAN.map((s) => s.toLowerCase()), "ZYZ", "xyx"]) {
    await page.locator("#seq").selectOption(seq);
    const snippet = await copied(page, "#copy-three");
    assert.equal(await text(page, "#code"), snippet, "the box shows what was copied");
    const { q: tq, e } = runThree(snippet);
    const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
    assert.ok(sameBits([tq.x, tq.y, tq.z, tq.w], r.toQuaternionArray()), `${seq}: the quaternion, bit for bit`);
    if (seq[0].toLowerCase() === seq[2].toLowerCase()) {
      assert.equal(e, undefined);
      assert.match(snippet, new RegExp(`three\\.js has no ${seq} Euler order`));
      continue;
    }
    // three.js turns its Euler into the page's rotation.
    const fromEuler = new THREE.Quaternion().setFromEuler(e);
    assert.ok(r.equals(Rotation.fromQuaternion([fromEuler.x, fromEuler.y, fromEuler.z, fromEuler.w]), 1e-14), `${seq}: ${snippet}`);
    const intrinsic = seq === seq.toUpperCase();
    assert.equal(e.order, intrinsic ? seq : seq.toUpperCase().split("").reverse().join(""));
    assert.match(snippet, intrinsic ? /three\.js orders are intrinsic/ : new RegExp(`extrinsic ${seq} is intrinsic ${e.order}`));
  }
  noProblems(page);
  await page.close();
});

/** tf2's Quaternion::setRPY (LinearMath/Quaternion.h), as written there. */
function tf2SetRPY(roll, pitch, yaw) {
  const [hy, hp, hr] = [yaw / 2, pitch / 2, roll / 2];
  const [cy, sy, cp, sp, cr, sr] = [Math.cos(hy), Math.sin(hy), Math.cos(hp), Math.sin(hp), Math.cos(hr), Math.sin(hr)];
  return [sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy];
}

test("ROS snippet: setRPY(roll, pitch, yaw) = extrinsic xyz = intrinsic ZYX reversed, and the x, y, z, w quaternion (issue 14, item 18f)", async () => {
  for (const angles of [[30, 20, 10], [-120, 45, 170], [0, 89, 0]]) {
    const page = await open(env, `#from=euler&r=${angles}`);
    const snippet = await copied(page, "#copy-ros");
    const r = Rotation.fromEuler("ZYX", angles, { degrees: true });
    const rpy = /q\.setRPY\(([^)]*)\);/.exec(snippet)[1].split(", ").map(Number);
    // The library: extrinsic xyz angles are the intrinsic ZYX ones reversed.
    assert.ok(sameBits(rpy, r.toEuler("xyz").angles));
    close(rpy, r.toEuler("ZYX").angles.slice().reverse(), 1e-13);
    close([rpy[0], rpy[1], rpy[2]], angles.slice().reverse().map((x) => (x * Math.PI) / 180), 1e-13);
    // tf2's formula turns these into the page's quaternion (or its negative: the same rotation).
    const q = r.toQuaternionArray();
    const tf2 = tf2SetRPY(...rpy);
    close(tf2[3] < 0 ? tf2.map((x) => -x) : tf2, q, 1e-15);
    const setValue = /q\.setValue\(([^)]*)\)/.exec(snippet)[1].split(", ").map(Number);
    assert.ok(sameBits(setValue, q));
    noProblems(page);
    await page.close();
  }
});

test("numpy/scipy snippet: Rotation.from_quat([x, y, z, w]) and from_euler, run by scipy 1.17 (issue 14, item 18f)", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  for (const seq of ["ZYX", "xyz", "ZYZ"]) {
    await page.locator("#seq").selectOption(seq);
    const snippet = await copied(page, "#copy-scipy");
    assert.match(snippet, /Rotation\.from_quat\(\[/);
    assert.match(snippet, new RegExp(`Rotation\\.from_euler\\("${seq}", \\[`));
    const out = JSON.parse(await python(snippet + "\nimport json\nprint(json.dumps([r.as_quat().tolist(), r_euler.as_quat(canonical=True).tolist(), matrix.tolist(), r.as_matrix().tolist()]))"));
    const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
    close(out[0], r.toQuaternionArray(), 1e-15);
    close(out[1], r.toQuaternionArray(), 1e-14);
    assert.ok(sameBits(out[2].flat(), r.toMatrix().flat()));
    close(out[3].flat(), r.toMatrix().flat(), 1e-15);
  }
  noProblems(page);
  await page.close();
});

test("Copy as code shows the new representations too, and runs in Node with the page's answers (issue 14, item 18c)", async () => {
  const { mkdtemp, mkdir, symlink, writeFile, rm } = await import("node:fs/promises");
  const { join } = await import("node:path");
  const { tmpdir } = await import("node:os");
  const { ROOT } = await import("./browser.mjs");
  const page = await open(env, "#from=euler&r=30,20,10&dav=zy-xz&davorder=extrinsic&layout=column-major");
  await page.locator("#copy-code").click();
  const code = await text(page, "#code");
  assert.match(code, /^r\.toModifiedRodrigues\(\); \/\/ \[/m);
  assert.match(code, /^r\.toDavenport\(\[\[0,0,1\],\[0,1,0\],\[1,0,1\]\], "extrinsic", \{ degrees: true \}\); \/\/ \{ angles: \[/m);
  assert.match(code, /^r\.toMatrix4\(\{ layout: "column-major" \}\); \/\/ \[/m);
  const dir = await mkdtemp(join(tmpdir(), "rotations-code-"));
  try {
    await mkdir(join(dir, "node_modules"));
    await symlink(join(ROOT, "pkg"), join(dir, "node_modules", "rotations"), "dir");
    const runnable = code.split("\n").map((l) => (l.startsWith("r.") ? `console.log(JSON.stringify(Array.from(Object.values(${l.split(";")[0]}))));` : l)).join("\n");
    await writeFile(join(dir, "code.mjs"), runnable);
    const { stdout } = await promisify(execFile)(process.execPath, [join(dir, "code.mjs")], { cwd: dir });
    const lines = stdout.trim().split("\n").map((l) => JSON.parse(l));
    const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
    assert.ok(sameBits(lines[5], r.toModifiedRodrigues()));
    assert.ok(sameBits(lines[6][0], r.toDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 1]], "extrinsic", { degrees: true }).angles));
    assert.ok(sameBits(lines[7], Array.from(r.toMatrixArray("column-major"))));
    assert.ok(sameBits(lines[8], Array.from(r.toMatrix4({ layout: "column-major" }))));
    // The page's fields show the same numbers.
    close(await fields(page, "panel-davenport"), lines[6][0], 1e-6);
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  noProblems(page);
  await page.close();
});
