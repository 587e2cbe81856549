// End-to-end tests of the playground in headless Chromium.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdir, readdir, readFile, writeFile, mkdtemp, rm, symlink } from "node:fs/promises";
import { execFile } from "node:child_process";
import { promisify } from "node:util";
import { join } from "node:path";
import { tmpdir } from "node:os";
import { launch, open, fields, texts, type, typeAll, close, ROOT } from "./browser.mjs";
import { Rotation } from "../../pkg/dist/node.js";

const H = Math.SQRT1_2;
const OUT = join(ROOT, "test-output");
let env;

before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const noProblems = (page) => assert.deepEqual(page.problems, [], "console errors, page errors or failed requests");
const shown = (page, sel) => page.locator(sel).isVisible();
const text = (page, sel) => page.locator(sel).textContent();
const pixels = (page, id) => page.$eval(`#${id}`, (c) => c.toDataURL());

test("the page loads its wasm with no console errors and shows every panel", async () => {
  const page = await env.context.newPage();
  const wasm = page.waitForResponse((r) => r.url().endsWith("rotations_bg.wasm.gz"));
  page.on("console", (m) => { if (["error", "warning"].includes(m.type())) assert.fail(m.text()); });
  await page.goto(env.url);
  await page.waitForSelector("html[data-ready=true]");
  // The gzip file as it is: no Content-Encoding (the package gunzips it).
  assert.equal((await wasm).headers()["content-type"], "application/gzip");
  assert.equal((await wasm).headers()["content-encoding"], undefined);
  for (const id of ["panel-quat", "panel-matrix", "panel-axis", "panel-rotvec", "panel-euler"]) {
    assert.ok(await shown(page, `#${id}`), id);
  }
  // The default state: ZYX (30°, 20°, 10°), shown in the other panels as the library converts it.
  const r = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true });
  close(await fields(page, "panel-quat"), Array.from(r.toQuaternionArray("xyzw")), 1e-8);
  close(await fields(page, "panel-matrix"), r.toMatrix().flat(), 1e-8);
  assert.equal(await page.locator("#seq option").count(), 24);
  assert.equal(await page.locator("[style]").count(), 0, "no style attributes (CSP)");
  await page.close();
});

test("without WebAssembly SIMD the page loads the baseline wasm, under the same CSP", async () => {
  const page = await env.context.newPage();
  // The package picks its wasm with WebAssembly.validate(a SIMD probe).
  await page.addInitScript(() => { WebAssembly.validate = () => false; });
  const problems = [];
  page.on("console", (m) => { if (["error", "warning"].includes(m.type())) problems.push(m.text()); });
  page.on("pageerror", (e) => problems.push(e.message));
  const wasm = [];
  page.on("response", (r) => { if (r.url().endsWith(".wasm.gz")) wasm.push([r.url().split("/").pop(), r.headers()["content-type"]]); });
  await page.goto(env.url + "#units=deg&seq=ZYX&from=euler&r=90,0,0");
  await page.waitForSelector("html[data-ready=true]");
  assert.deepEqual(wasm, [["rotations_nosimd_bg.wasm.gz", "application/gzip"]]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  assert.deepEqual(problems, []);
  await page.close();
});

test("a wasm that cannot be loaded shows the package's message on the page", async () => {
  const page = await env.context.newPage();
  await page.route(/rotations_bg\.wasm\.gz$/, (route) => route.fulfill({ status: 404, contentType: "text/plain", body: "gone" }));
  await page.goto(env.url);
  await page.waitForSelector("#fatal:not([hidden])");
  assert.match(await text(page, "#fatal"),
    /^The rotations library could not be loaded: rotations: could not load the WebAssembly module from http:\/\/127\.0\.0\.1:\d+\/pkg\/rotations_bg\.wasm\.gz \(.*404/);
  assert.equal(await shown(page, "#loading"), false);
  assert.equal(await page.evaluate(() => document.documentElement.dataset.ready), undefined, "the page did not start");
  await page.close();
});

test("editing Euler angles updates every other panel", async () => {
  const page = await open(env);
  await typeAll(page, "panel-euler", [90, 0, 0]);
  const [x, y, z, w] = await fields(page, "panel-quat");
  close([w, z, x, y], [0.7071, 0.7071, 0, 0], 1e-4);
  close(await fields(page, "panel-matrix"), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90]);
  close(await fields(page, "panel-rotvec"), [0, 0, 90]);
  close(await fields(page, "panel-euler"), [90, 0, 0]);
  noProblems(page);
  await page.close();
});

test("editing the quaternion (w, x, y, z order) updates the others; x̂ goes to −ẑ", async () => {
  const page = await open(env);
  await page.locator("input[name=order][value=wxyz]").check();
  assert.deepEqual(await page.$$eval("#panel-quat .label", (l) => l.map((e) => e.textContent)), ["w", "x", "y", "z"]);
  await typeAll(page, "panel-quat", [H, 0, H, 0]);
  close(await fields(page, "panel-matrix"), [0, 0, 1, 0, 1, 0, -1, 0, 0]);
  close(await fields(page, "panel-axis"), [0, 1, 0, 90]);
  close(await fields(page, "panel-rotvec"), [0, 90, 0]);
  close(await fields(page, "panel-euler"), [0, 90, 0]);
  assert.match(await text(page, "#lock-status"), /^Gimbal lock/);
  assert.equal(await text(page, "#vec-out"), "(0, 0, -1)");
  // An unnormalised, negated quaternion: the library normalises and makes w ≥ 0; the note says so.
  await typeAll(page, "panel-quat", [0, 0, 0, -2]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 180]);
  assert.deepEqual(await texts(page, "panel-quat"), ["0", "0", "0", "-2"]);
  assert.match(await text(page, "#quat-note"), /reads this back as \(0, 0, 0, 1\)/);
  noProblems(page);
  await page.close();
});

test("editing the matrix, the axis-angle and the rotation vector update the others", async () => {
  const page = await open(env, "#from=quat&r=0,0,0,1");
  await typeAll(page, "panel-matrix", [1, 0, 0, 0, 0, -1, 0, 1, 0]);
  close(await fields(page, "panel-rotvec"), [90, 0, 0]);
  close(await fields(page, "panel-euler"), [0, 0, 90]);
  close(await fields(page, "panel-quat"), [H, 0, 0, H]);

  await typeAll(page, "panel-axis", [1, 1, 1, 120]);
  close(await fields(page, "panel-quat"), [0.5, 0.5, 0.5, 0.5]);
  close(await fields(page, "panel-matrix"), [0, 0, 1, 1, 0, 0, 0, 1, 0]);

  await page.locator("input[name=units][value=rad]").check();
  await typeAll(page, "panel-rotvec", [0, "pi/2", 0]);
  close(await fields(page, "panel-quat"), [0, H, 0, H]);
  close(await fields(page, "panel-euler"), [0, Math.PI / 2, 0]);
  close(await fields(page, "panel-axis"), [0, 1, 0, Math.PI / 2]);
  assert.match(await page.locator("#panel-axis .label").nth(3).textContent(), /angle \(rad\)/);
  noProblems(page);
  await page.close();
});

test("the sequence picker shows the same rotation in another sequence", async () => {
  const page = await open(env);
  await typeAll(page, "panel-euler", [10, 20, 30]);
  const before = await fields(page, "panel-quat");
  // Intrinsic ZYX (a, b, c) is extrinsic xyz (c, b, a).
  await page.selectOption("#seq", "xyz");
  close(await fields(page, "panel-euler"), [30, 20, 10]);
  assert.match(await page.locator("#panel-euler .label").first().textContent(), /about fixed x/);
  await page.selectOption("#seq", "ZYX");
  await typeAll(page, "panel-euler", [10, 20, 30]);
  await page.selectOption("#seq", "XZY");
  close(await fields(page, "panel-euler"), Array.from(Rotation.fromEuler("ZYX", [10, 20, 30], { degrees: true })
    .toEuler("XZY", { degrees: true }).angles), 1e-6);
  close(await fields(page, "panel-quat"), before, 1e-9);
  noProblems(page);
  await page.close();
});

test("a reflection matrix shows the page's message (the library's beside it) and keeps what was typed", async () => {
  const page = await open(env, "#from=quat&r=0,0,0,1");
  const quatBefore = await texts(page, "panel-quat");
  await type(page, "panel-matrix", 8, "-1");
  assert.equal(await text(page, "#matrix-error"),
    "Not a rotation: det = -1.000 (a reflection); a rotation matrix has det = +1. Check the signs of the numbers, or click “Discard my edit”.");
  assert.equal(await text(page, "#matrix-library"),
    "fromMatrix: not a rotation: det = -1.000 (a reflection); rotations have det = +1");
  assert.equal(await page.locator("#panel-matrix .fields input").nth(8).inputValue(), "-1");
  assert.equal(await shown(page, "#panel-matrix [data-action=nearest]"), false, "no nearest rotation for det < 0");
  assert.deepEqual(await texts(page, "panel-quat"), quatBefore, "other panels keep their last good values");
  // Editing another panel does not throw the typed matrix away.
  await type(page, "panel-euler", 0, "45");
  assert.equal(await page.locator("#panel-matrix .fields input").nth(8).inputValue(), "-1");
  assert.ok(await shown(page, "#matrix-error"));
  close(await fields(page, "panel-rotvec"), [0, 0, 45]);
  // Discarding the edit shows the current rotation.
  await page.locator("#panel-matrix [data-action=revert]").click();
  assert.equal(await shown(page, "#matrix-error"), false);
  close(await fields(page, "panel-matrix"), Rotation.fromEuler("ZYX", [45, 0, 0], { degrees: true }).toMatrix().flat());
  noProblems(page);
  await page.close();
});

test("a non-orthogonal matrix offers the nearest rotation, which the button applies", async () => {
  const page = await open(env, "#from=quat&r=0,0,0,1");
  await type(page, "panel-matrix", 1, "0.1");
  assert.equal(await text(page, "#matrix-error"), "Not quite a rotation: the rows are not orthonormal (max |RRᵀ − I| = 1.0e-1, " +
    "more than the 1e-6 allowed). Click “Use the nearest rotation” to replace it by the closest rotation, or fix the numbers.");
  const message = await text(page, "#matrix-library");
  assert.match(message, /^fromMatrix: not orthogonal \(max \|RRᵀ - I\| = 1\.0e-1 > tolerance 1e-6\); pass \{ orthonormalize: true \}/);
  assert.equal(await page.locator("#panel-matrix .fields input").nth(1).inputValue(), "0.1");
  close(await fields(page, "panel-quat"), [0, 0, 0, 1]);
  await page.locator("#panel-matrix [data-action=nearest]").click();
  const nearest = Rotation.fromMatrix([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]], { orthonormalize: true });
  close(await fields(page, "panel-matrix"), nearest.toMatrix().flat(), 1e-8);
  close(await fields(page, "panel-quat"), Array.from(nearest.toQuaternionArray("xyzw")), 1e-8);
  assert.equal(await shown(page, "#matrix-error"), false);
  assert.match(await text(page, "#matrix-note"), /nearest rotation/);
  // The link records the typed matrix and the choice; opening it does the same again.
  await page.waitForFunction(() => location.hash.includes("ortho=1"));
  const again = await open(env, await page.evaluate(() => location.hash));
  close(await fields(again, "panel-matrix"), nearest.toMatrix().flat(), 1e-8);
  await again.locator("#copy-code").click();
  assert.match(await text(again, "#code"), /Rotation\.fromMatrix\(\[\[1, 0\.1, 0\], \[0, 1, 0\], \[0, 0, 1\]\], \{ orthonormalize: true \}\)/);
  noProblems(again);
  await again.close();
  noProblems(page);
  await page.close();
});

test("one bad field marks that field only; the vector panel marks its bad field and drops its old result (issue 14, item 5)", async () => {
  const page = await open(env);
  const invalid = (id) => page.$$eval(`#${id} .fields input`, (els) => els.map((e) => e.getAttribute("aria-invalid") === "true"));
  for (const bad of ["1e400", "1/0", "0/0"]) {
    await typeAll(page, "panel-euler", [30, 20, 10]);
    await type(page, "panel-euler", 1, bad);
    assert.match(await text(page, "#euler-error"), /^2nd: about Y′ \(°\): “/, bad);
    assert.match(await text(page, "#euler-library"), /^fromEuler: /, bad);
    assert.deepEqual(await invalid("panel-euler"), [false, true, false], `${bad}: only the bad field is marked`);
  }
  await typeAll(page, "panel-euler", [30, 20, 10]);
  // A refusal of the values as a whole still marks every field.
  await typeAll(page, "panel-quat", [0, 0, 0, 0]);
  assert.deepEqual(await invalid("panel-quat"), [true, true, true, true]);
  await typeAll(page, "panel-quat", [0, 0, 0, 1]);

  const vector = () => page.$$eval("#vec-0, #vec-1, #vec-2", (els) => els.map((e) => e.getAttribute("aria-invalid") === "true"));
  const good = await text(page, "#vec-out");
  await page.locator("#vec-1").fill("0/0");
  assert.notEqual(await text(page, "#vec-error"), "");
  assert.deepEqual(await vector(), [false, true, false], "0/0 marks its field");
  await page.locator("#vec-1").fill("abc");
  assert.deepEqual(await vector(), [false, true, false]);
  assert.notEqual(await text(page, "#vec-out"), good, "the old result stays next to the error");
  await page.locator("#vec-1").fill("0");
  assert.equal(await text(page, "#vec-out"), good);
  noProblems(page);
  await page.close();
});

test("text that is not a number shows the page's message and stays in the field", async () => {
  const page = await open(env);
  const others = await texts(page, "panel-matrix");
  await type(page, "panel-euler", 1, "abc");
  assert.equal(await text(page, "#euler-error"),
    "2nd: about Y′ (°): “abc” is not a number (a field knows numbers, pi or π, and sqrt or √)");
  assert.equal(await page.locator("#panel-euler .fields input").nth(1).inputValue(), "abc");
  assert.equal(await page.locator("#panel-euler .fields input").nth(1).getAttribute("aria-invalid"), "true");
  assert.deepEqual(await texts(page, "panel-matrix"), others);
  await type(page, "panel-quat", 3, "");
  await page.locator("#panel-quat .fields input").nth(3).blur();
  assert.equal(await text(page, "#quat-error"), "w: this field is empty: type a number");
  await type(page, "panel-axis", 0, "1e999");
  assert.equal(await text(page, "#axis-error"), "axis x: “1e999” is too large (numbers here stay within ±1.8e308): type a finite number");
  assert.equal(await text(page, "#axis-library"), "fromAxisAngle: axis[0] is Infinity; every number must be finite");
  // Units switch: the edits in progress stay.
  await page.locator("input[name=units][value=rad]").check();
  assert.equal(await page.locator("#panel-euler .fields input").nth(1).inputValue(), "abc");
  assert.equal(await page.locator("#panel-axis .fields input").nth(0).inputValue(), "1e999");
  // Fixing the text clears the error.
  await type(page, "panel-euler", 1, "0");
  assert.equal(await shown(page, "#euler-error"), false);
  noProblems(page);
  await page.close();
});

test("a degrees → radians → degrees round trip keeps the typed numbers in the link and the code (issue 14, item 6)", async () => {
  const page = await open(env, "#units=deg&seq=ZYX&from=euler&r=30,20,10");
  for (const units of ["rad", "deg"]) {
    await page.locator(`input[name=units][value=${units}]`).check();
    await page.waitForFunction((u) => location.hash.includes(`units=${u}`), units);
  }
  await page.selectOption("#seq", "XYZ");
  await page.waitForFunction(() => location.hash.includes("seq=XYZ"));
  await page.selectOption("#seq", "ZYX");
  await page.waitForFunction(() => location.hash.includes("seq=ZYX"));
  const link = decodeURIComponent(await page.evaluate(() => location.hash));
  assert.match(link, /(^|[#&])r=30,20,10(&|$)/, `the link after the round trip: ${link}`);
  assert.doesNotMatch(link, /\d\.\d{9}/, `A and B keep their numbers too: ${link}`);
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /Rotation\.fromEuler\("ZYX", \[30, 20, 10\], \{ degrees: true \}\)/);
  noProblems(page);
  await page.close();
});

test("the URL hash round-trips the state", async () => {
  const page = await open(env, "#units=deg&seq=ZYX&from=euler&r=90,0,0");
  const [x, y, z, w] = await fields(page, "panel-quat");
  close([w, z, x, y], [0.7071, 0.7071, 0, 0], 1e-4);
  assert.deepEqual(await texts(page, "panel-euler"), ["90", "0", "0"]);

  await page.locator("input[name=units][value=rad]").check();
  await page.locator("input[name=order][value=wxyz]").check();
  await page.selectOption("#seq", "zxz");
  await typeAll(page, "panel-axis", [1, 2, 3, "2pi/3"]);
  await page.selectOption("#b-format", "quat");
  await typeAll(page, "rot-b", [0.5, 0.5, 0.5, 0.5]);
  await page.locator("#t").fill("0.25");
  await type(page, "panel-euler", 0, "1");
  await page.locator("#vec-1").fill("2");
  await page.waitForFunction(() => location.hash.includes("from=euler") && location.hash.includes("seq=zxz"));
  const link = await page.evaluate(() => location.hash);
  const panels = ["panel-quat", "panel-matrix", "panel-axis", "panel-rotvec", "panel-euler", "rot-a", "rot-b"];
  const state = {};
  for (const id of panels) state[id] = await texts(page, id);

  const again = await open(env, link);
  for (const id of panels) assert.deepEqual(await texts(again, id), state[id], id);
  assert.equal(await again.locator("#t").inputValue(), "0.25");
  assert.equal(await again.locator("#vec-1").inputValue(), "2");
  assert.equal(await again.locator("#seq").inputValue(), "zxz");
  assert.ok(await again.locator("input[name=units][value=rad]").isChecked());
  assert.ok(await again.locator("input[name=order][value=wxyz]").isChecked());
  assert.equal(await shown(again, "#link-error"), false);
  // Editing the address bar's hash loads the new state.
  await again.evaluate(() => { location.hash = "#units=deg&seq=ZYX&from=rotvec&r=0,0,45"; });
  await again.waitForFunction(() => document.getElementById("rotvec-2").value === "45");
  close(await fields(again, "panel-axis"), [0, 0, 1, 45]);
  noProblems(page);
  noProblems(again);
  await page.close();
  await again.close();
});

test("hostile or malformed hashes show an error and run no script", async () => {
  const hostile = [
    "#<img src=x onerror=alert(1)>",
    "#javascript:alert(document.domain)",
    "#units=<script>alert(1)</script>",
    "#seq=%3Csvg%20onload%3Dalert(1)%3E",
    "#" + "units=deg&".repeat(20000),
    "#units=%E0%A4%A",
    '#{"units":"deg","from":"euler"}',
    "#from=euler&r=1,2",
    "#from=euler&r=1,2,alert(1)",
    "#__proto__=1",
    "#units=deg&units=rad",
    "#a=rotvec:1,2",
    "#t=2",
  ];
  for (const hash of hostile) {
    const page = await open(env, hash);
    assert.ok(await shown(page, "#link-error"), `error shown for ${hash.slice(0, 40)}`);
    assert.match(await text(page, "#link-error-text"), /^This link could not be read: /);
    // The refused link does not stay in the address bar: it shows the page's state, a link
    // that loads without an error (issue 14, item 7).
    const shownLink = await page.evaluate(() => location.hash);
    assert.notEqual(decodeURI(shownLink), hash, `the refused link ${hash.slice(0, 40)} left in the address bar`);
    if (hash === hostile[0]) {
      const again = await open(env, shownLink);
      assert.equal(await shown(again, "#link-error"), false, `the replaced link ${shownLink} loads`);
      close(await fields(again, "panel-euler"), [30, 20, 10]);
      await again.close();
    }
    assert.deepEqual(page.dialogs, [], "no dialog");
    assert.equal(await page.locator("img, svg, iframe, object, embed").count(), 0, "no injected element");
    assert.equal(await page.locator("script").count(), 1, "no injected script");
    // The page still works: the default rotation is shown and editable.
    close(await fields(page, "panel-euler"), [30, 20, 10]);
    noProblems(page);
    await page.close();
  }
  const page = await open(env, "#<img src=x onerror=alert(1)>");
  assert.match(await text(page, "#link-error-text"), /unknown key "<img src"/, "shown as text");
  await page.close();

  // A well-formed link whose rotation the library refuses: its message, inline and in the banner.
  const refused = await open(env, "#from=matrix&r=1,0,0,0,1,0,0,0,-1");
  assert.match(await text(refused, "#link-error-text"), /^The link's rotation was refused: Not a rotation: det = -1\.000 \(a reflection\)/);
  assert.match(await text(refused, "#matrix-error"), /det = -1\.000 \(a reflection\)/);
  assert.ok(!(await refused.evaluate(() => location.hash)).includes("0,0,-1"), "the refused link left in the address bar");
  noProblems(refused);
  await refused.close();
  const zeroA = await open(env, "#a=quat:0,0,0,0");
  assert.match(await text(zeroA, "#link-error-text"), /^The link's rotation was refused: A: All four numbers are 0: a quaternion of length 0 is no rotation/);
  assert.deepEqual(await texts(zeroA, "rot-a"), ["0", "0", "0", "0"]);
  noProblems(zeroA);
  await zeroA.close();
});

test("the 3D view's axis labels lie inside the canvas, and the world triad's labels off their lines (issue 14, item 3)", async () => {
  for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
    const page = await open(env, "", viewport);
    const result = await page.evaluate(async () => {
      const view = await import("./js/view3d.js");
      const projection = await import("./js/projection.js");
      const canvas = document.getElementById("view");
      const w = canvas.clientWidth, h = canvas.clientHeight;
      const project = view.viewProjector(w, h);
      // Every direction a label can point to (a label sits at LABEL_AT along its axis, turned anyhow).
      let worst = Infinity;
      for (let i = 0; i < 4000; i++) {
        const z = 1 - (2 * (i + 0.5)) / 4000, r = Math.sqrt(1 - z * z), phi = i * 2.399963229728653;
        const [x, y] = project([r * Math.cos(phi), r * Math.sin(phi), z].map((c) => c * view.LABEL_AT));
        worst = Math.min(worst, x, y, w - x, h - y);
      }
      // The triad: each label's centre away from every triad line (a 11 px label is ~4 px from its centre).
      const c = projection.camera().toMatrix();
      const origin = [34, h - 34];
      const ends = [0, 1, 2].map((i) => projection.mul(c, [0, 1, 2].map((k) => (k === i ? view.TRIAD_LENGTH : 0))));
      const segment = (p, a, b) => {
        const d = [b[0] - a[0], b[1] - a[1]], t = Math.max(0, Math.min(1, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0] ** 2 + d[1] ** 2 || 1)));
        return Math.hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1]);
      };
      let nearest = Infinity;
      for (const v of ends) {
        const end = [origin[0] + v[0], origin[1] - v[1]];
        const at = projection.labelBeyond(end, v, view.TRIAD_LABEL_GAP);
        for (const u of ends) nearest = Math.min(nearest, segment(at, origin, [origin[0] + u[0], origin[1] - u[1]]));
      }
      return { worst, margin: view.LABEL_MARGIN, nearest, w, h };
    });
    assert.ok(result.worst >= result.margin, `${viewport.width}×${viewport.height}: a label point ${result.worst.toFixed(1)} px from the canvas edge (canvas ${result.w}×${result.h}), needs ${result.margin}`);
    assert.ok(result.nearest >= 5, `a world-triad label ${result.nearest.toFixed(1)} px from a triad line`);
    noProblems(page);
    await page.close();
  }
});

test("the 3D view has a role, and its axis labels' colours have 4.5:1 contrast with its background (issue 14, item 14)", async () => {
  const page = await open(env);
  const result = await page.evaluate(async () => {
    const { AXIS_COLORS } = await import("./js/projection.js");
    const canvas = document.getElementById("view");
    const rgb = (text) => [...text.matchAll(/rgba?\((\d+), (\d+), (\d+)/g)].map((m) => m.slice(1, 4).map(Number));
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    const luminance = (c) => c.map((v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; })
      .reduce((sum, v, i) => sum + v * [0.2126, 0.7152, 0.0722][i], 0);
    // The canvas is painted on its CSS background, a gradient (its colour is transparent).
    const backgrounds = rgb(getComputedStyle(canvas).backgroundImage);
    const contrast = (a, b) => { const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };
    const worst = Object.fromEntries(Object.entries(AXIS_COLORS).map(([k, v]) => [k, Math.min(...backgrounds.map((b) => contrast(hex(v), b)))]));
    return { role: canvas.getAttribute("role"), worst, backgrounds: backgrounds.length };
  });
  assert.equal(result.role, "application");
  assert.ok(result.backgrounds >= 2, "the canvas background's colours were read");
  for (const [axis, ratio] of Object.entries(result.worst)) assert.ok(ratio >= 4.5, `${axis} label contrast ${ratio.toFixed(2)}:1`);
  noProblems(page);
  await page.close();
});

test("the slider, play and the SLERP panel move the view", async () => {
  const page = await open(env, "#units=deg&a=rotvec:0,0,0&b=rotvec:0,0,90&t=0");
  const before = await pixels(page, "view");
  await page.locator("#t").fill("0.5");
  assert.notEqual(await pixels(page, "view"), before, "the 3D view changed");
  const expected = Rotation.identity().slerp(Rotation.fromRotationVector([0, 0, 90], { degrees: true }), 0.5);
  close(await fields(page, "panel-quat"), Array.from(expected.toQuaternionArray("xyzw")), 1e-8);
  close(await fields(page, "panel-axis"), [0, 0, 1, 45]);
  assert.equal(await text(page, "#ab-angle"), "90°");

  await page.locator("#play").click();
  assert.equal(await page.locator("#play").getAttribute("aria-pressed"), "true");
  await page.waitForFunction(() => document.getElementById("t-value").textContent !== "0.5");
  await page.locator("#play").click();
  assert.equal(await page.locator("#play").getAttribute("aria-pressed"), "false");
  noProblems(page);
  await page.close();
});

test("the subtraction note shows only where |kB − kA| is not the angle, and follows A's format (issue 14, item 2)", async () => {
  // A = identity: |kB − kA| is the angle itself, so nothing is wrong to point out.
  for (const hash of ["#units=deg&a=rotvec:0,0,0&b=rotvec:0,0,180", "#units=deg&a=rotvec:0,0,0&b=rotvec:10,20,30"]) {
    const page = await open(env, hash);
    assert.equal(await text(page, "#ab-naive"), "", hash);
    await page.close();
  }
  const page = await open(env, "#units=deg&a=rotvec:0,0,10&b=rotvec:0,0,350");
  assert.match(await text(page, "#ab-naive"), /= 340°/);
  await page.selectOption("#a-format", "quat");
  assert.equal(await text(page, "#ab-naive"), "", "stale after A's format changed");
  await page.selectOption("#a-format", "rotvec");
  assert.match(await text(page, "#ab-naive"), /= 340°/);
  noProblems(page);
  await page.close();
});

test("presets reproduce every worked example of the lecture", async () => {
  const page = await open(env);
  const preset = (id) => page.locator(`#presets [data-preset=${id}]`).click();

  await preset("difference");
  assert.equal(await text(page, "#ab-angle"), "2.0943951 rad");
  close(await fields(page, "panel-matrix"), [0, 0, 1, -1, 0, 0, 0, -1, 0]);
  const s = 1 / Math.sqrt(3);
  close(await fields(page, "panel-axis"), [-s, s, -s, (2 * Math.PI) / 3]);
  assert.match(await text(page, "#ab-naive"), /\|kB − kA\| = 2\.22144147 rad/);
  assert.deepEqual(await texts(page, "rot-a"), ["pi/2", "0", "0"]);

  await preset("rotate-x");
  assert.equal(await text(page, "#vec-out"), "(0, 0, -1)");

  await preset("wrap");
  assert.equal(await text(page, "#ab-angle"), "2°");
  assert.match(await text(page, "#ab-naive"), /= 358°/);

  await preset("gimbal-zyx");
  assert.equal(await text(page, "#ab-angle"), "1°");
  assert.match(await text(page, "#lock-status"), /^Gimbal lock/);
  assert.equal(await text(page, "#demo-zyx"), "1°");

  await preset("gimbal-zyz");
  assert.equal(await page.locator("#seq").inputValue(), "ZYZ");
  const far = Rotation.fromEuler("ZYZ", [0, 90, 0], { degrees: true })
    .angleTo(Rotation.fromEuler("ZYZ", [90, 89, 90], { degrees: true }), { degrees: true });
  assert.ok(far > 100);
  close([Number((await text(page, "#ab-angle")).replace("°", ""))], [far], 1e-6);

  await preset("negated");
  assert.equal(await text(page, "#ab-angle"), "0°");
  assert.match(await text(page, "#quat-note"), /reads this back as \(0\.5, 0\.5, 0\.5, 0\.5\)/);

  await preset("reflection");
  assert.match(await text(page, "#matrix-error"), /a reflection/);
  await preset("drifted");
  assert.ok(await shown(page, "#panel-matrix [data-action=nearest]"));
  noProblems(page);
  await page.close();
});

test("dragging the view (arcball) and the arrow keys rotate the body through the library", async () => {
  const page = await open(env, "#units=deg&from=quat&r=0,0,0,1");
  const box = await page.locator("#view").boundingBox();
  const before = await pixels(page, "view");
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 30, { steps: 5 });
  await page.mouse.up();
  assert.notEqual(await pixels(page, "view"), before);
  const [, , , angle] = await fields(page, "panel-axis");
  assert.ok(angle > 5 && angle < 90, `dragged by ${angle}°`);
  const q = await fields(page, "panel-quat");
  close([Math.hypot(...q)], [1], 1e-6);

  // From the identity, one arrow key press is 5° about the screen's vertical axis.
  await open(env, "#units=deg&from=quat&r=0,0,0,1").then(async (p2) => {
    await p2.locator("#view").focus();
    await p2.keyboard.press("ArrowRight");
    close([(await fields(p2, "panel-axis"))[3]], [5], 1e-9);
    await p2.keyboard.press("Shift+ArrowLeft");
    close([(await fields(p2, "panel-axis"))[3]], [4], 1e-9);
    noProblems(p2);
    await p2.close();
  });
  noProblems(page);
  await page.close();
});

/**
 * Run copied code as a user would: a module in a folder whose node_modules/rotations is
 * the built package (pkg/, resolved through its exports to dist/node.js), each `r.…;`
 * line printed as JSON. Returns the printed values.
 */
async function runCopiedCode(code) {
  const dir = await mkdtemp(join(tmpdir(), "rotations-code-"));
  try {
    await mkdir(join(dir, "node_modules"));
    await symlink(join(ROOT, "pkg"), join(dir, "node_modules", "rotations"), "dir");
    const file = join(dir, "code.mjs");
    const runnable = code.split("\n").map((l) => (l.startsWith("r.") ? `console.log(JSON.stringify(${l.split(";")[0]}));` : l)).join("\n");
    await writeFile(file, runnable);
    const { stdout } = await promisify(execFile)(process.execPath, [file], { cwd: dir });
    return stdout.trim().split("\n").map((l) => JSON.parse(l));
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
}

test("copy as code shows JS that reproduces the conversion", async () => {
  const page = await open(env, "#units=deg&seq=ZYX&from=euler&r=90,0,0");
  await page.locator("#copy-code").click();
  const code = await text(page, "#code");
  assert.match(code, /^import \{ Rotation \} from "rotations";\n/);
  assert.match(code, /const r = Rotation\.fromEuler\("ZYX", \[90, 0, 0\], \{ degrees: true \}\);/);
  // The package is ready on import and its rotations own no memory: no init(), no free().
  assert.doesNotMatch(code, /\binit\b|free\(|initSync/);
  // Run it, unchanged, in Node against the built package.
  const [quaternion, matrix, axisAngle, , euler] = await runCopiedCode(code);
  close([quaternion.w, quaternion.z], [H, H], 1e-15);
  close(matrix.flat(), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-15);
  close([axisAngle.angle], [90], 1e-12);
  close(euler.angles, [90, 0, 0], 1e-12);
  // The code follows the slerp source too, and its answers are the page's.
  await page.locator("#t").fill("0.5");
  const slerpCode = await text(page, "#code");
  assert.match(slerpCode, /const r = a\.slerp\(b, 0\.5\);/);
  assert.doesNotMatch(slerpCode, /\binit\b|free\(/);
  const [q] = await runCopiedCode(slerpCode);
  const [x, y, z, w] = await fields(page, "panel-quat");
  close([q.x, q.y, q.z, q.w], [x, y, z, w], 1e-8);
  noProblems(page);
  await page.close();
});

test("keyboard and screen-reader basics: every control is labelled and reachable", async () => {
  const page = await open(env);
  const unlabelled = await page.$$eval("input, select, canvas[tabindex], button", (els) =>
    els.filter((e) => {
      if (e.tagName === "BUTTON") return !e.textContent.trim();
      if (e.tagName === "CANVAS") return !e.getAttribute("aria-label");
      return !(e.labels && e.labels.length) && !e.getAttribute("aria-label");
    }).map((e) => e.outerHTML.slice(0, 80)));
  assert.deepEqual(unlabelled, []);
  // Tab from the top reaches the first quaternion field, then the 3D view.
  const order = [];
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press("Tab");
    order.push(await page.evaluate(() => document.activeElement.id || document.activeElement.name));
  }
  assert.ok(order.includes("quat-0") && order.includes("euler-2") && order.includes("view"), order.join(" "));
  assert.ok(order.indexOf("quat-0") < order.indexOf("matrix-0"));
  noProblems(page);
  await page.close();
});

test("no inline script or style; the CSP allows only wasm-unsafe-eval", async () => {
  const html = await readFile(join(ROOT, "www/index.html"), "utf8");
  const csp = /http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)[1];
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'|\*|https?:|data:/);
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(csp, /default-src 'none'/);
  assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)/, "every script has a src");
  assert.doesNotMatch(html, /\sstyle=|<style|\son[a-z]+=/i, "no inline styles or handlers");
  const js = await Promise.all(["main", "dom", "rotation-input", "slerp", "vector", "lock", "view3d", "gimbal"].map((f) =>
    readFile(join(ROOT, `www/js/${f}.js`), "utf8")));
  const code = (source) => source.replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, "");
  for (const source of js) assert.doesNotMatch(code(source), /innerHTML|outerHTML|insertAdjacentHTML|document\.write|eval\(|new Function/);
});

test("the page imports the package's browser entry only, and neither inits nor frees", async () => {
  const dir = join(ROOT, "www/js");
  const files = (await readdir(dir)).filter((f) => f.endsWith(".js"));
  const strip = (source) => source.replace(/\/\*[\s\S]*?\*\//g, "").replace(/\/\/.*$/gm, "");
  let importers = 0;
  for (const file of files) {
    const code = strip(await readFile(join(dir, file), "utf8"));
    for (const [, from] of code.matchAll(/^import\b[^;]*?\bfrom\s+"([^"]+)"/gm)) {
      assert.ok(from.startsWith("./") || from === "../pkg/index.js", `${file} imports ${from}`);
      if (from === "../pkg/index.js") importers++;
    }
    assert.doesNotMatch(code, /\.free\(\)|\binit(Sync)?\(|Symbol\.dispose/, `${file}: init() or free()`);
  }
  assert.ok(importers >= 5, `${importers} modules import the package`);
});

test("readable at phone width; screenshots saved under test-output/", async () => {
  await mkdir(OUT, { recursive: true });
  const desktop = await open(env, "#units=deg&seq=ZYX&from=euler&r=30,20,10&a=rotvec:0,0,0&b=rotvec:60,-40,90&t=0.4");
  await desktop.screenshot({ path: join(OUT, "playground.png"), fullPage: true });
  noProblems(desktop);
  await desktop.close();

  const phone = await open(env, "", { width: 375, height: 740 });
  const overflow = await phone.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `no horizontal scrolling (overflow ${overflow}px)`);
  const canvasWidth = await phone.$eval("#view", (c) => c.getBoundingClientRect().width);
  assert.ok(canvasWidth > 250 && canvasWidth <= 375);
  await phone.screenshot({ path: join(OUT, "playground-phone.png"), fullPage: true });
  noProblems(phone);
  await phone.close();
  const png = await readFile(join(OUT, "playground.png"));
  assert.equal(png.subarray(1, 4).toString(), "PNG");
});
