// The playground's pose card (issue 15): a translation t with the page's rotation R is
// RigidTransform.fromComponents(t, R); its 4×4 (in the matrix layout), dual quaternion (in
// the quaternion order), exponential coordinates and R v + t agree with the package in Node
// bit for bit; the translation goes into the link (tr=, read strictly), into Copy values and
// Copy as code (which runs in Node), and the card fits at phone and desktop widths.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFile } from "node:child_process";
import { promisify } from "node:util";
import { mkdtemp, mkdir, symlink, writeFile, rm } from "node:fs/promises";
import { join } from "node:path";
import { tmpdir } from "node:os";
import { launch, open, fields, texts, type, typeAll, close, ROOT } from "./browser.mjs";
import { decodeLink, encodeLink, LinkError } from "../js/link.js";
import { RigidTransform, Rotation } from "../../pkg/dist/node.js";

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
const shown = (page, sel) => page.locator(sel).isVisible();
const sameBits = (a, b) => a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));
const python = async (code) => (await promisify(execFile)(PYTHON, ["-c", code])).stdout;
/** The numbers of a pose table (tbody id), row by row. */
const cells = (page, id) => page.$$eval(`#${id} td`, (tds) => tds.map((t) => t.textContent));
const numbers = async (page, id) => (await cells(page, id)).map(Number);
/** "(a, b, c)" → [a, b, c] */
const tuple = (s) => s.replace(/^\(|\)$/g, "").split(", ").map(Number);
/** The dual quaternion table shows real and dual parts side by side, a row per letter. */
const dualFromTable = (flat) => [0, 2, 4, 6, 1, 3, 5, 7].map((i) => flat[i]);
const linkNow = (page) => page.evaluate(async () => { await new Promise((r) => setTimeout(r, 300)); return location.hash; });

async function copied(page, selector) {
  await page.evaluate(() => navigator.clipboard.writeText("(nothing yet)"));
  await page.locator(selector).click();
  await page.waitForFunction(async () => (await navigator.clipboard.readText()) !== "(nothing yet)");
  return page.evaluate(() => navigator.clipboard.readText());
}

const R = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
const T = [1.5, -2, 0.25];

test("the pose card shows RigidTransform.fromComponents(t, rotation): the 4×4, the dual quaternion, the exp coords and R v + t, bit for bit at 17 digits", async () => {
  const page = await open(env, `#from=euler&r=30,20,10&tr=${T}&vec=1,2,3&digits=17`);
  const pose = RigidTransform.fromComponents(T, R);
  assert.deepEqual(await texts(page, "panel-translation"), ["1.5", "-2", "0.25"]);
  assert.deepEqual(await page.$$eval("#panel-translation .label", (l) => l.map((e) => e.textContent)), ["x", "y", "z"]);
  assert.ok(sameBits(await numbers(page, "pose-matrix4"), pose.toMatrix4()), "the 4×4, row-major");
  assert.deepEqual((await cells(page, "pose-matrix4")).slice(12), ["0", "0", "0", "1"]);
  assert.ok(sameBits(dualFromTable(await numbers(page, "pose-dual")), pose.toDualQuaternion()), "the dual quaternion, x, y, z, w");
  assert.deepEqual(await page.$$eval("#pose-dual th[scope=row]", (l) => l.map((e) => e.textContent)), ["x", "y", "z", "w"]);
  assert.ok(sameBits(await numbers(page, "pose-exp"), pose.toExpCoords()), "the exp coords");
  assert.ok(sameBits(tuple(await text(page, "#pose-point")), pose.apply([1, 2, 3])), "R v + t");
  // The rotation is the page's: the 4×4's rotation part is the 4×4 panel's, the real part the quaternion.
  const panel4 = await fields(page, "panel-matrix4");
  close((await numbers(page, "pose-matrix4")).filter((_, i) => i % 4 !== 3), panel4.filter((_, i) => i % 4 !== 3), 1e-15);
  close(dualFromTable(await numbers(page, "pose-dual")).slice(0, 4), await fields(page, "panel-quat"), 1e-15);

  // The settings: column-major, w first, radians; the values follow (the library's, in that form).
  await page.locator("#layout").selectOption("column-major");
  assert.ok(sameBits(await numbers(page, "pose-matrix4"), pose.toMatrix4({ layout: "column-major" })));
  assert.equal(await text(page, "#pose-matrix4-lines"), "columns");
  await page.locator("input[name=order][value=wxyz]").check();
  assert.ok(sameBits(dualFromTable(await numbers(page, "pose-dual")), pose.toDualQuaternion({ order: "wxyz" })));
  assert.deepEqual(await page.$$eval("#pose-dual th[scope=row]", (l) => l.map((e) => e.textContent)), ["w", "x", "y", "z"]);
  await page.locator("input[name=units][value=rad]").check();
  assert.ok(sameBits(await numbers(page, "pose-exp"), pose.toExpCoords()), "exp coords are in radians whatever the unit");
  assert.deepEqual(await texts(page, "panel-translation"), ["1.5", "-2", "0.25"], "a translation has no unit");
  // The digits setting.
  await page.locator("#digits").selectOption("4");
  assert.deepEqual((await cells(page, "pose-matrix4")).slice(0, 4), Array.from(pose.toMatrix4({ layout: "column-major" }).slice(0, 4), (x) => String(Number(x.toPrecision(4)))));
  assert.equal(await text(page, "#pose-point"), `(${pose.apply([1, 2, 3]).map((x) => Number(x.toPrecision(4))).join(", ")})`);

  // The rotation changes in a panel: the pose follows; so does the vector of "Rotate a vector".
  await typeAll(page, "panel-euler", ["pi/2", 0, 0]);
  const turned = RigidTransform.fromComponents(T, Rotation.fromEuler("ZYX", [Math.PI / 2, 0, 0]));
  close(await numbers(page, "pose-matrix4"), Array.from(turned.toMatrix4({ layout: "column-major" })), 1e-3);
  for (const [i, x] of ["1", "0", "0"].entries()) await page.locator(`#vec-${i}`).fill(x);
  assert.equal(await text(page, "#pose-point"), "(1.5, -1, 0.25)");
  // A vector in error: no point beside it.
  await page.locator("#vec-0").fill("x");
  assert.equal(await text(page, "#pose-point"), "—");
  noProblems(page);
  await page.close();
});

test("the default page has a zero translation (no tr= in its link); typing one, with expressions, goes into the link and back", async () => {
  const page = await open(env, "#from=euler&r=30,20,10");
  assert.deepEqual(await texts(page, "panel-translation"), ["0", "0", "0"]);
  assert.doesNotMatch(await linkNow(page), /tr=/);
  close(await numbers(page, "pose-matrix4"), Array.from(R.toMatrix4()), 1e-9);
  await typeAll(page, "panel-translation", ["sqrt(2)/2", "1/4", "-3e-2"]);
  assert.deepEqual(await texts(page, "panel-translation"), ["sqrt(2)/2", "1/4", "-3e-2"], "the typed text stays");
  const link = await linkNow(page);
  assert.match(link, /&tr=0\.7071067811865476,0\.25,-0\.03(&|$)/);
  assert.deepEqual(decodeLink(link).translation, [Math.SQRT1_2, 0.25, -0.03]);
  const again = await open(env, link);
  close(await numbers(again, "pose-exp"), Array.from(RigidTransform.fromComponents([Math.SQRT1_2, 0.25, -0.03], R).toExpCoords()), 1e-8);
  close(await fields(again, "panel-quat"), Array.from(R.toQuaternionArray()), 1e-9); // the rotation comes back too
  // Back to zero: the link leaves tr= out.
  await typeAll(again, "panel-translation", [0, 0, 0]);
  assert.doesNotMatch(await linkNow(again), /tr=/);
  // A preset is a rotation: it starts from a zero translation.
  await typeAll(again, "panel-translation", [1, 2, 3]);
  await again.locator("#presets [data-preset]").first().click();
  assert.deepEqual(await texts(again, "panel-translation"), ["0", "0", "0"]);
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

test("a refused translation (1e400, text): the page's message, the library's beside it, no pose shown, the link keeps the last good one", async () => {
  const page = await open(env, "#from=euler&r=30,20,10&tr=1,2,3");
  await type(page, "panel-translation", 0, "1e400");
  await page.locator("#translation-0").blur();
  assert.equal(await text(page, "#translation-error"),
    "x: “1e400” is too large (numbers here stay within ±1.8e308): type a finite number");
  assert.match(await text(page, "#translation-library"), /^RigidTransform\.fromTranslation: translation\[0\] is Infinity; every number must be finite/);
  assert.deepEqual(await page.$$eval("#panel-translation input", (l) => l.map((e) => e.getAttribute("aria-invalid"))), ["true", "false", "false"]);
  assert.deepEqual(await cells(page, "pose-matrix4"), ["—"], "no result beside an error");
  assert.deepEqual(await cells(page, "pose-dual"), ["—"]);
  assert.equal(await text(page, "#pose-point"), "—");
  assert.ok(await shown(page, "#panel-translation [data-action=revert]"));
  await page.locator("#pose-matrix4-copy").click();
  assert.match(await text(page, "#pose-matrix4-copied"), /Fix or discard the edit first/);
  await page.locator("#panel-translation [data-action=copy]").click();
  assert.match(await text(page, "#translation-copied"), /Fix or discard the edit first/);
  assert.match(await linkNow(page), /&tr=1,2,3(&|$)/, "the link keeps the translation from before the edit");

  // Text: the expression reader's words, with the field's label (text is named before a number too large).
  await type(page, "panel-translation", 1, "abc");
  await page.locator("#translation-1").blur();
  assert.match(await text(page, "#translation-error"), /^y: /);
  await type(page, "panel-translation", 0, "1");
  assert.match(await text(page, "#translation-error"), /^y: /);
  assert.doesNotMatch(await text(page, "#translation-error"), /undefined|NaN|translation\[/);
  // A degree sign is for angle fields only.
  await type(page, "panel-translation", 1, "45°");
  assert.match(await text(page, "#translation-error"), /^y: a degree sign \(°\) goes in an angle field only/);
  // A setting changed meanwhile keeps the typed text.
  await page.locator("#layout").selectOption("column-major");
  assert.deepEqual(await texts(page, "panel-translation"), ["1", "45°", "3"]);
  // Discard my edit: the last good translation, and the pose again.
  await page.locator("#panel-translation [data-action=revert]").click();
  assert.deepEqual(await texts(page, "panel-translation"), ["1", "2", "3"]);
  assert.equal(await shown(page, "#translation-error"), false);
  close(await numbers(page, "pose-matrix4"), Array.from(RigidTransform.fromComponents([1, 2, 3], R).toMatrix4({ layout: "column-major" })), 1e-8);

  // Too large to transform a point: the card says so, in its own box.
  const huge = await open(env, "#from=euler&r=30,20,10&tr=1e308,1e308,1e308&vec=1e308,1e308,1e308");
  assert.equal(await text(huge, "#pose-point"), "—");
  assert.match(await text(huge, "#pose-error"), /^The pose could not be shown in full: R v \+ t: the transformed point overflows a 64-bit float/);
  assert.equal(await shown(huge, "#link-error"), false, "the link itself was fine");
  noProblems(page);
  noProblems(huge);
  await page.close();
  await huge.close();
});

test("links: tr= round trips exactly, is left out at zero, and is refused strictly (1e400, text, the wrong count)", async () => {
  const state = {
    units: "deg", order: "xyzw", seq: "ZYX", from: "euler", r: [30, 20, 10],
    a: { format: "rotvec", values: [0, 0, 0] }, b: { format: "rotvec", values: [60, -40, 90] }, t: 0, vec: [1, 0, 0],
    translation: [1.5, -2e-300, 0.1 + 0.2],
  };
  const hash = encodeLink(state);
  assert.match(hash, /&tr=1\.5,-2e-300,0\.30000000000000004$/);
  assert.match(hash, /^[A-Za-z0-9=&,.:+-]+$/);
  assert.deepEqual(decodeLink("#" + hash), state);
  for (const zero of [[0, 0, 0], [-0, 0, -0]]) assert.doesNotMatch(encodeLink({ ...state, translation: zero }), /tr=/);
  assert.doesNotMatch(encodeLink({ ...state, translation: undefined }), /tr=/);
  const refused = {
    "#tr=1e400,0,0": /^tr\[0\] is not a finite decimal number: "1e400"$/,
    "#tr=1,abc,3": /^tr\[1\] is not a finite decimal number: "abc"$/,
    "#tr=1,2,0x10": /tr\[2\]/, "#tr=1,2,Infinity": /tr\[2\]/, "#tr=1,2,pi": /tr\[2\]/,
    "#tr=1,2": /^tr needs 3 numbers separated by commas, got 2$/, "#tr=1,2,3,4": /tr needs 3 numbers/,
    "#tr=": /tr needs 3 numbers|tr\[0\]/, "#tr=1,2,3&tr=1,2,3": /appears twice/,
    "#tr=%3Cscript%3E,0,0": /tr\[0\] is not a finite decimal number: "<script>"/,
  };
  for (const [h, reason] of Object.entries(refused)) {
    assert.throws(() => decodeLink(h), (e) => e instanceof LinkError && reason.test(e.message), h);
  }
  // In the page: the banner, the default pose, and the page keeps working.
  const page = await open(env, "#from=euler&r=1,2,3&tr=1e400,0,0");
  assert.ok(await shown(page, "#link-error"));
  assert.equal(await text(page, "#link-error-text"),
    'This link could not be read: tr[0] is not a finite decimal number: "1e400". The page shows the default rotation instead.');
  assert.deepEqual(await texts(page, "panel-translation"), ["0", "0", "0"]);
  assert.doesNotMatch(await page.evaluate(() => location.hash), /tr=/, "the address bar shows what the page shows");
  await typeAll(page, "panel-translation", [4, 5, 6]);
  close((await numbers(page, "pose-matrix4")).filter((_, i) => i % 4 === 3), [4, 5, 6, 1], 0);
  noProblems(page);
  await page.close();
});

test("Copy values of the pose: the translation, the 4×4 (rows nested, or flat column-major), the dual quaternion and the exp coords at full precision; numpy reads them", async () => {
  const page = await open(env, `#from=euler&r=30,20,10&tr=${T}`);
  const pose = RigidTransform.fromComponents(T, R);
  assert.equal(await copied(page, "#panel-translation [data-action=copy]"), "[1.5, -2, 0.25]");
  const m = JSON.parse(await copied(page, "#pose-matrix4-copy"));
  assert.equal(m.length, 4);
  assert.ok(sameBits(m.flat(), pose.toMatrix4()), "rows, nested");
  assert.match(await text(page, "#pose-matrix4-copied"), /^Copied the values/);
  assert.ok(sameBits(JSON.parse(await copied(page, "#pose-dual-copy")), pose.toDualQuaternion()), "real part then dual part");
  assert.ok(sameBits(JSON.parse(await copied(page, "#pose-exp-copy")), pose.toExpCoords()));
  // The copied forms are the package's inputs: they give the same transform back.
  assert.ok(RigidTransform.fromDualQuaternion(JSON.parse(await copied(page, "#pose-dual-copy"))).equals(pose, { rotationTolerance: 1e-15, translationTolerance: 1e-15 }));
  assert.ok(RigidTransform.fromMatrix4(m).equals(pose, { rotationTolerance: 1e-15, translationTolerance: 0 }));

  await page.locator("#layout").selectOption("column-major");
  await page.locator("input[name=order][value=wxyz]").check();
  const col = JSON.parse(await copied(page, "#pose-matrix4-copy"));
  assert.ok(sameBits(col, pose.toMatrix4({ layout: "column-major" })), "column-major: flat, in the layout's order");
  assert.ok(sameBits(JSON.parse(await copied(page, "#pose-dual-copy")), pose.toDualQuaternion({ order: "wxyz" })));
  // numpy: the column-major 4×4 reshapes column by column into the same rows.
  await page.locator("#copy-form").selectOption("numpy");
  const numpy = await copied(page, "#pose-matrix4-copy");
  assert.match(numpy, /order="F"\)$/);
  const dual = await copied(page, "#pose-dual-copy");
  const out = JSON.parse(await python(`import numpy as np, json\nprint(json.dumps([${numpy}.tolist(), ${dual}.tolist()]))`));
  assert.ok(sameBits(out[0].flat(), pose.toMatrix4()));
  assert.ok(sameBits(out[1], pose.toDualQuaternion({ order: "wxyz" })));
  await page.locator("#copy-form").selectOption("plain");
  assert.equal((await copied(page, "#pose-exp-copy")).split(" ").length, 6);
  noProblems(page);
  await page.close();
});

test("Copy as code adds the RigidTransform lines when the translation is not zero, and they run in Node with the page's answers", async () => {
  const page = await open(env, `#from=euler&r=30,20,10&vec=1,2,3&layout=column-major&order=wxyz`);
  await page.locator("#copy-code").click();
  assert.doesNotMatch(await text(page, "#code"), /RigidTransform/, "no pose lines at zero translation");
  await typeAll(page, "panel-translation", ["3/2", "-2", "0.25"]);
  const code = await text(page, "#code");
  assert.match(code, /^import \{ Rotation, RigidTransform \} from "rotations";$/m);
  assert.match(code, /^const pose = RigidTransform\.fromComponents\(\[1\.5, -2, 0\.25\], r\);/m);
  assert.match(code, /^pose\.toMatrix4\(\{ layout: "column-major" \}\); \/\/ \[/m);
  assert.match(code, /^pose\.toDualQuaternion\(\{ order: "wxyz" \}\); \/\/ \[/m);
  assert.match(code, /^pose\.apply\(\[1, 2, 3\]\); \/\/ \[/m);
  const dir = await mkdtemp(join(tmpdir(), "rotations-pose-code-"));
  try {
    await mkdir(join(dir, "node_modules"));
    await symlink(join(ROOT, "pkg"), join(dir, "node_modules", "rotations"), "dir");
    const runnable = code.split("\n").map((l) => (l.startsWith("pose.")
      ? `console.log(JSON.stringify({ call: ${JSON.stringify(l.split(";")[0])}, value: Array.from(${l.split(";")[0]}), comment: ${JSON.stringify(l.split("// ")[1])} }));`
      : l)).join("\n");
    await writeFile(join(dir, "code.mjs"), runnable);
    const { stdout } = await promisify(execFile)(process.execPath, [join(dir, "code.mjs")], { cwd: dir });
    const lines = stdout.trim().split("\n").map((l) => JSON.parse(l));
    assert.equal(lines.length, 4);
    const pose = RigidTransform.fromComponents([1.5, -2, 0.25], R);
    const expected = [pose.toMatrix4({ layout: "column-major" }), pose.toDualQuaternion({ order: "wxyz" }), pose.toExpCoords(), pose.apply([1, 2, 3])];
    lines.forEach((line, i) => {
      assert.ok(sameBits(line.value, expected[i]), line.call);
      assert.ok(sameBits(JSON.parse(line.comment), expected[i]), `${line.call}: the comment is the answer`);
    });
    // The page shows the same numbers.
    assert.ok(sameBits(await numbers(page, "pose-exp"), lines[2].value.map((x) => Number(x.toPrecision(9)))));
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  noProblems(page);
  await page.close();
});

/** What cuts or spills in the pose card (as panels.test.mjs's phone-width pass measures the
 *  page): inputs narrower than their value, boxes narrower than their content (unless they
 *  scroll), table cells broken over lines, and sideways scrolling of the page. */
function poseLayoutFaults() {
  const faults = [];
  const card = document.getElementById("pose");
  const where = (e) => `${e.tagName.toLowerCase()}${e.id ? "#" + e.id : ""}${e.className ? "." + e.className : ""}`;
  for (const e of [card, ...card.querySelectorAll("*")]) {
    const style = getComputedStyle(e);
    if (style.display === "none" || style.display === "inline" || !e.getClientRects().length) continue;
    if (e.tagName === "INPUT") {
      if (e.scrollWidth > e.clientWidth) faults.push(`${where(e)}: "${e.value}" needs ${e.scrollWidth}px, has ${e.clientWidth}px`);
      continue;
    }
    if (["auto", "scroll"].includes(style.overflowX)) continue;
    if (e.scrollWidth > e.clientWidth + 1) faults.push(`${where(e)}: content ${e.scrollWidth}px wide in ${e.clientWidth}px`);
  }
  for (const td of card.querySelectorAll("td, th")) {
    const range = document.createRange();
    range.selectNodeContents(td);
    const lines = new Set([...range.getClientRects()].map((r) => Math.round(r.top)));
    if (lines.size > 1) faults.push(`cell "${td.textContent}" is broken over ${lines.size} lines`);
  }
  const sideways = document.documentElement.scrollWidth - innerWidth;
  if (sideways > 0) faults.push(`the page scrolls sideways by ${sideways}px`);
  const box = card.getBoundingClientRect();
  if (box.left < 0 || box.right > innerWidth) faults.push(`the card spans ${box.left}…${box.right} in ${innerWidth}px`);
  return faults;
}

test("the pose card fits at 320, 390, 768 and 1280 px, with 9 and 17 digits and a long translation; at 1280 px the tables fit without scrolling", async () => {
  for (const width of [320, 390, 768, 1280]) {
    for (const hash of ["#tr=1.5,-2,0.25", "#tr=-123456.78901234568,0.7071067811865476,-1e-300&digits=17&layout=column-major&order=wxyz&units=rad"]) {
      const page = await open(env, hash, { width, height: 800 });
      assert.deepEqual(await page.evaluate(poseLayoutFaults), [], `at ${width} px, ${hash}`);
      for (const id of ["panel-translation", "pose-matrix4-panel", "pose-dual-panel", "pose-exp-panel"]) {
        assert.ok(await shown(page, `#${id}`), id);
      }
      if (width === 1280 && !hash.includes("digits")) {
        const scrolls = await page.$$eval("#pose .matrix-box", (boxes) => boxes.filter((b) => b.scrollWidth > b.clientWidth).length);
        assert.equal(scrolls, 0, "9 digits fit on a wide screen");
        // Two parts a line: the translation beside the 4×4.
        const tops = await page.$$eval("#pose .pose-parts > *", (l) => l.map((e) => Math.round(e.getBoundingClientRect().top)));
        assert.equal(tops[0], tops[1]);
      }
      noProblems(page);
      await page.close();
    }
  }
});
