// The paste box in headless Chromium (issue 14, item 15): a whole rotation pasted into
// one box fills the panels, read the way its count and the page's settings say.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, open, fields, close } from "./browser.mjs";
import { Rotation } from "../../pkg/dist/node.js";

const H = Math.SQRT1_2;
let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const noProblems = (page) => assert.deepEqual(page.problems, [], "console errors, page errors or failed requests");
const text = (page, sel) => page.locator(sel).textContent();
const shown = (page, sel) => page.locator(sel).isVisible();
const paste = (page, value) => page.locator("#paste-text").fill(value);
const quat = (r) => Array.from(r.toQuaternionArray("xyzw"));

test("4 numbers are a quaternion in the page's order, which the box names; one click reads the other order", async () => {
  const page = await open(env);
  await paste(page, "0.5 0.5 0.5 0.5");
  const s = 1 / Math.sqrt(3);
  close(await fields(page, "panel-axis"), [s, s, s, 120]);
  close(await fields(page, "panel-quat"), [0.5, 0.5, 0.5, 0.5]);
  assert.equal(await text(page, "#paste-status"), "Read as a quaternion in the page's quaternion order x, y, z, w.");

  await paste(page, `[0, 0, ${H}, ${H}]`);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  assert.equal(await text(page, "#paste-other-order"), "Read as w, x, y, z instead");
  await page.locator("#paste-other-order").click();
  assert.equal(await page.locator("input[name=order][value=wxyz]").isChecked(), true, "the page's order switched");
  close(await fields(page, "panel-axis"), [0, H, H, 180]);
  close(await fields(page, "panel-quat"), [0, 0, H, H], 1e-9);
  assert.equal(await text(page, "#paste-status"), "Read as a quaternion in the page's quaternion order w, x, y, z.");
  // In w, x, y, z order a new paste is read that way.
  await paste(page, "0 1 0 0");
  close(await fields(page, "panel-axis"), [1, 0, 0, 180]);
  // Named components (three.js's console, a JSON object) are read by name, whatever the order.
  await paste(page, `Quaternion {isQuaternion: true, _x: 0, _y: 0, _z: ${H}, _w: ${H}}`);
  close(await fields(page, "panel-quat"), [H, 0, 0, H]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  assert.equal(await text(page, "#paste-status"), "Read as a quaternion by the names of its components (w, x, y, z).");
  assert.equal(await shown(page, "#paste-other-order"), false, "no other order to offer");
  noProblems(page);
  await page.close();
});

test("3 numbers ask: Euler angles in the current sequence and units, or a rotation vector", async () => {
  const page = await open(env);
  await paste(page, "30, 20, 10");
  assert.equal(await text(page, "#paste-status"), "3 numbers: Euler angles or a rotation vector? Pick one.");
  assert.ok(await shown(page, "#paste-choices"));
  assert.equal(await text(page, "#paste-as-euler"), "Euler angles (ZYX, degrees)");
  assert.equal(await text(page, "#paste-as-rotvec"), "Rotation vector (degrees)");
  await typeEulerFirst(page);
  await page.locator("#paste-as-euler").click();
  close(await fields(page, "panel-euler"), [30, 20, 10]);
  close(await fields(page, "panel-quat"), quat(Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true })), 1e-9);
  assert.equal(await text(page, "#paste-status"), "Read as Euler angles, ZYX in degrees (the sequence and units set above).");
  assert.equal(await shown(page, "#paste-choices"), false);

  await paste(page, "[0, 0, 90]");
  await page.locator("#paste-as-rotvec").click();
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  assert.equal(await text(page, "#paste-status"), "Read as a rotation vector in degrees.");

  // Radians and another sequence: the buttons say so, and the numbers are read that way.
  await page.locator("input[name=units][value=rad]").check();
  await page.selectOption("#seq", "ZYZ");
  await paste(page, "0\t1.5707963267948966\t0");
  assert.equal(await text(page, "#paste-as-euler"), "Euler angles (ZYZ, radians)");
  await page.locator("#paste-as-euler").click();
  close(await fields(page, "panel-quat"), [0, H, 0, H]);
  noProblems(page);
  await page.close();
});

async function typeEulerFirst(page) {
  // The panels start at ZYX (30, 20, 10): move them elsewhere so the paste is what sets them.
  await page.locator("#panel-axis .fields input").nth(3).fill("5");
}

test("9 numbers: numpy arrays (with or without np., dtype), MATLAB output, row-major unless column-major is picked", async () => {
  const page = await open(env);
  const z90 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
  for (const form of [
    "array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])",
    "np.array([[0., -1., 0.], [1., 0., 0.], [0., 0., 1.]], dtype=float32)",
    "ans =\n\n     0    -1     0\n     1     0     0\n     0     0     1\n",
    "[0 -1 0; 1 0 0; 0 0 1]",
    "6.123233995736766e-17 -1.0E+00 0\n1e0 6.123233995736766e-17 0\n0 0 1",
  ]) {
    await page.locator("#panel-axis .fields input").nth(3).fill("5");
    await paste(page, form);
    close(await fields(page, "panel-axis"), [0, 0, 1, 90], 1e-9);
    close(await fields(page, "panel-matrix"), z90, 1e-9);
    assert.equal(await text(page, "#paste-status"), "Read as a 3×3 rotation matrix, row by row (row-major).", form);
  }
  await page.locator("input[name=paste-layout][value=column-major]").check();
  close(await fields(page, "panel-axis"), [0, 0, -1, 90], 1e-9);
  assert.equal(await text(page, "#paste-status"), "Read as a 3×3 rotation matrix, column by column (column-major).");
  noProblems(page);
  await page.close();
});

test("16 numbers: a 4×4, its translation shown as ignored, its scale removed; three.js elements are read by columns", async () => {
  const page = await open(env);
  await paste(page, "0 -2 0 5\n2 0 0 6\n0 0 2 7\n0 0 0 1");
  close(await fields(page, "panel-axis"), [0, 0, 1, 90], 1e-9);
  close(await fields(page, "panel-matrix"), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-9);
  assert.equal(await text(page, "#paste-status"),
    "Read as a 4×4 transform, row by row (row-major); its translation (5, 6, 7) is ignored and any scale removed.");

  await page.locator("#panel-axis .fields input").nth(3).fill("5");
  await paste(page, "[0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]"); // three.js elements: −90° about z
  close(await fields(page, "panel-axis"), [0, 0, -1, 90], 1e-9);
  assert.equal(await text(page, "#paste-status"),
    "Read as a 4×4 transform, column by column (column-major) (its last column, not its last row, is 0, 0, 0, 1); " +
    "its translation (5, 6, 7) is ignored and any scale removed.");

  // A shear is refused by the library; the box says so and the panels keep their rotation.
  const before = await fields(page, "panel-quat");
  await paste(page, "1 1 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1");
  assert.match(await text(page, "#paste-status"), /^These 16 numbers, read row by row \(row-major\), are not a rotation with a translation and a scale: /);
  assert.equal(await page.locator("#paste-status").getAttribute("class"), "note error");
  close(await fields(page, "panel-quat"), before);
  noProblems(page);
  await page.close();
});

test("junk and other counts get the page's message and change nothing; a reflection is refused by its panel", async () => {
  const page = await open(env);
  const before = await fields(page, "panel-quat");
  await paste(page, "1 2 3 4 5");
  assert.equal(await text(page, "#paste-status"),
    "Found 5 numbers. A rotation is 3 numbers (Euler angles or a rotation vector), 4 (a quaternion), 9 (a 3×3 matrix) or 16 (a 4×4 transform).");
  await paste(page, "quaternion(0.5, 0.5, 0.5, 0.5)");
  assert.match(await text(page, "#paste-status"), /^“quaternion” is not a number\. /);
  await paste(page, "<img src=x onerror=alert(1)>");
  assert.match(await text(page, "#paste-status"), /is not a number/);
  close(await fields(page, "panel-quat"), before);
  assert.deepEqual(page.dialogs, []);

  await paste(page, "1 0 0\n0 1 0\n0 0 -1");
  assert.equal(await text(page, "#paste-status"), "Read as a 3×3 rotation matrix, row by row (row-major), but that is not a rotation: the panel says why.");
  assert.match(await text(page, "#matrix-error"), /reflection/);
  await paste(page, "");
  assert.equal(await shown(page, "#paste-status"), false);
  noProblems(page);
  await page.close();
});

test("a pasted rotation is in the link and the code like a typed one", async () => {
  const page = await open(env);
  await paste(page, "array([0., 0., 0.70710678, 0.70710678])");
  await page.waitForFunction(() => location.hash.includes("from=quat"));
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /r=0,0,0\.70710678,0\.70710678/);
  const again = await open(env, hash);
  close(await fields(again, "panel-axis"), [0, 0, 1, 90], 1e-6);
  noProblems(page);
  await page.close();
  await again.close();
});

test("the paste box and the new view modules evaluate nothing and write no HTML (strict CSP)", async () => {
  const { readFile } = await import("node:fs/promises");
  const { join } = await import("node:path");
  const { ROOT } = await import("./browser.mjs");
  const code = (source) => source.replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, "");
  for (const f of ["paste", "paste-box", "preset-status", "slerp-ghosts", "gimbal-colors"]) {
    const source = code(await readFile(join(ROOT, `www/js/${f}.js`), "utf8"));
    assert.doesNotMatch(source, /innerHTML|outerHTML|insertAdjacentHTML|document\.write|eval\(|new Function|setTimeout\(\s*["'`]/, f);
  }
  const html = await readFile(join(ROOT, "www/index.html"), "utf8");
  assert.match(html, /script-src 'self' 'wasm-unsafe-eval';/, "the CSP is unchanged");
});
