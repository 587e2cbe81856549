// What typing into the playground's fields does (issue 14, items 1, 8, 11, 12, 13, 17), in
// headless Chromium.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, open, fields, texts, type, typeAll, close } from "./browser.mjs";
import { Rotation } from "../../pkg/dist/node.js";

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const noProblems = (page) => assert.deepEqual(page.problems, [], "console errors, page errors or failed requests");
const shown = (page, sel) => page.locator(sel).isVisible();
const text = (page, sel) => page.locator(sel).textContent();
const link = async (page) => decodeURIComponent(await page.evaluate(() => location.hash));
const quat = (seq, angles, degrees = true) => Array.from(Rotation.fromEuler(seq, angles, { degrees }).toQuaternionArray("xyzw"));
const field = (page, id, i) => page.locator(`#${id} .fields input`).nth(i);
/** Wait until the link has caught up with the page (it is written 200 ms after a change). */
const linkMatches = (page, re) => page.waitForFunction((source) => new RegExp(source).test(decodeURIComponent(location.hash)), re.source);

test("a pending edit keeps its meaning when the units or the sequence change (issue 14, item 1)", async () => {
  // The repro: ZYX (30, 2O, 10) in degrees, switch to radians, fix the typo.
  let page = await open(env);
  await typeAll(page, "panel-euler", [30, "2O", 10]);
  assert.ok(await shown(page, "#euler-error"));
  await page.locator("input[name=units][value=rad]").check();
  await type(page, "panel-euler", 1, "20");
  close(await fields(page, "panel-quat"), quat("ZYX", [30, 20, 10]), 1e-8);
  // Once valid, the panel shows the page's unit, with a note.
  close(await fields(page, "panel-euler"), [Math.PI / 6, Math.PI / 9, Math.PI / 18], 1e-8);
  assert.match(await page.locator("#panel-euler .label").nth(0).textContent(), /\(rad\)$/);
  assert.match(await text(page, "#euler-note"), /Read as typed, in degrees; shown now in radians/);
  await linkMatches(page, /units=rad.*from=euler&r=0\.52359877/);
  // Back to degrees: the numbers as typed.
  await page.locator("input[name=units][value=deg]").check();
  await linkMatches(page, /units=deg.*from=euler&r=30,20,10&/);
  noProblems(page);
  await page.close();

  // The same with the sequence switched: still ZYX (30°, 20°, 10°), shown as XYZ afterwards.
  page = await open(env);
  await typeAll(page, "panel-euler", [30, "2O", 10]);
  await page.selectOption("#seq", "XYZ");
  await type(page, "panel-euler", 1, "20");
  close(await fields(page, "panel-quat"), quat("ZYX", [30, 20, 10]), 1e-8);
  const xyz = Array.from(Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true }).toEuler("XYZ", { degrees: true }).angles);
  close(await fields(page, "panel-euler"), xyz, 1e-6);
  assert.match(await page.locator("#panel-euler .label").nth(0).textContent(), /about X/);
  await page.selectOption("#seq", "ZYX");
  await linkMatches(page, /seq=ZYX&from=euler&r=30,20,10&/);
  // While the edit is pending, its labels and a note say how it is read.
  await type(page, "panel-euler", 1, "2O");
  await page.selectOption("#seq", "XYZ");
  assert.match(await text(page, "#euler-note"), /still read as typed, in degrees, ZYX; once it is valid, this panel shows degrees, XYZ/);
  assert.match(await page.locator("#panel-euler .label").nth(0).textContent(), /about Z/);
  await page.locator("input[name=units][value=rad]").check();
  assert.match(await text(page, "#euler-note"), /still read as typed, in degrees, ZYX; once it is valid, this panel shows radians, XYZ/);
  assert.match(await page.locator("#panel-euler .label").nth(0).textContent(), /\(°\)$/, "the pending edit's labels keep its unit");
  // Back to the reading it was typed in: no note.
  await page.locator("input[name=units][value=deg]").check();
  await page.selectOption("#seq", "ZYX");
  assert.equal(await shown(page, "#euler-note"), false);
  noProblems(page);
  await page.close();

  // Rotation B (in the SLERP panel) too.
  page = await open(env, "#units=deg&a=rotvec:0,0,0&b=rotvec:0,0,0");
  await page.selectOption("#b-format", "euler");
  await typeAll(page, "rot-b", [30, "2O", 10]);
  await page.locator("input[name=units][value=rad]").check();
  await type(page, "rot-b", 1, "20");
  const angle = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true }).angleTo(Rotation.identity());
  close([Number((await text(page, "#ab-angle")).replace(" rad", ""))], [angle], 1e-8);
  await page.locator("input[name=units][value=deg]").check();
  await linkMatches(page, /b=euler:30,20,10&/);
  noProblems(page);
  await page.close();
});

test("π in an angle field in degree mode is read as radians, shown converted with a note; the link and the code agree (issue 14, item 8)", async () => {
  const page = await open(env);
  await type(page, "panel-euler", 0, "pi/2");
  close(await fields(page, "panel-quat"), quat("ZYX", [90, 20, 10]), 1e-8);
  assert.ok(await shown(page, "#euler-0-note"), "the note next to the field is visible");
  assert.equal(await text(page, "#euler-0-note"), "π/2 read as radians = 90°");
  assert.equal(await field(page, "panel-euler", 0).inputValue(), "pi/2", "the typed text stays");
  close(await fields(page, "panel-quat"), quat("ZYX", [90, 20, 10]), 1e-8);
  await linkMatches(page, /from=euler&r=90,20,10&/);
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /Rotation\.fromEuler\("ZYX", \[90, 20, 10\], \{ degrees: true \}\)/);
  // The note goes when the field no longer uses π.
  await type(page, "panel-euler", 0, "45");
  assert.equal(await shown(page, "#euler-0-note"), false);
  // A degree sign in radian mode is degrees, converted likewise.
  await page.locator("input[name=units][value=rad]").check();
  await typeAll(page, "panel-axis", [0, 0, 1, "45°"]);
  assert.equal(await text(page, "#axis-3-note"), "45° = 0.785398163 rad");
  close(await fields(page, "panel-rotvec"), [0, 0, Math.PI / 4], 1e-8);
  await linkMatches(page, /units=rad.*from=axis&r=0,0,1,0\.7853981633974483&/);
  // In a field that is not an angle, π is a number and a degree sign is refused.
  await typeAll(page, "panel-quat", [0, 0, 0, 1]);
  await type(page, "panel-quat", 2, "45°");
  assert.match(await text(page, "#quat-error"), /^z: a degree sign \(°\) goes in an angle field only/);
  assert.match(await text(page, "#input-hint"), /in degrees, pi\/2 is read as 90°/);
  noProblems(page);
  await page.close();
});

test("half-typed numbers neither flash the error box nor move the layout; 1,5 keeps the rotation from before (issue 14, item 11)", async () => {
  const page = await open(env);
  const before = await fields(page, "panel-quat");
  const box = async () => {
    // The panels' column: every panel's box and the hint below them.
    // A hidden box has no position (its rect is all zeros, so r.y + scrollY would be the scroll).
    return page.$$eval("#panels > *", (els) => els.map((e) => {
      if (e.getClientRects().length === 0) return "hidden";
      const r = e.getBoundingClientRect();
      return [r.y + window.scrollY, r.height];
    }));
  };
  const layout = await box();
  const input = field(page, "panel-euler", 1);
  for (const half of ["-", "1e", "1e-", "(", "sqrt(", "", "."]) {
    await input.fill(half);
    assert.equal(await shown(page, "#euler-error"), false, `no error box for “${half}” while it is being typed`);
    assert.equal(await input.getAttribute("aria-invalid"), null, `“${half}” is not marked invalid yet`);
    assert.deepEqual(await box(), layout, `the layout moved for “${half}”`);
    close(await fields(page, "panel-quat"), before, 1e-12);
  }
  // Complete: no error; half-typed again, then the field loses focus: the error shows.
  await input.fill("1e-3");
  assert.equal(await shown(page, "#euler-error"), false);
  await input.fill("1e-");
  await input.blur();
  assert.ok(await shown(page, "#euler-error"), "the error shows once the field loses focus");
  assert.match(await text(page, "#euler-error"), /^2nd: about Y′ \(°\): “1e-” needs the exponent's digits/);
  assert.equal(await input.getAttribute("aria-invalid"), "true");
  // An error box already shown follows what is typed (it does not vanish and come back).
  await input.fill("-");
  assert.ok(await shown(page, "#euler-error"));
  assert.match(await text(page, "#euler-error"), /a number is missing at the end/);
  // Left half-typed with the focus on it: the error shows after a pause.
  await input.fill("5");
  assert.equal(await shown(page, "#euler-error"), false);
  await input.fill("-");
  assert.equal(await shown(page, "#euler-error"), false);
  await page.waitForSelector("#euler-error:not([hidden])");
  assert.match(await text(page, "#euler-error"), /a number is missing at the end/);

  // "1,5" typed key by key: "1" is a good value on the way, but it is not what the page keeps.
  await typeAll(page, "panel-euler", [30, 20, 10]);
  const good = await fields(page, "panel-quat");
  await input.fill("");
  await input.pressSequentially("1,5");
  assert.ok(await shown(page, "#euler-error"), "1,5 cannot become a number: its error shows at once");
  assert.match(await text(page, "#euler-error"), /write decimals with a point: 1\.5, not 1,5/);
  close(await fields(page, "panel-quat"), good, 1e-12);
  close(await fields(page, "panel-axis"), (() => {
    const { axis, angle } = Rotation.fromEuler("ZYX", [30, 20, 10], { degrees: true }).toAxisAngle({ degrees: true });
    return [...axis, angle];
  })(), 1e-6);
  await linkMatches(page, /from=euler&r=30,20,10&/);
  noProblems(page);
  await page.close();

  // The same for A in the SLERP panel: the angle between A and B stays the one from before the edit.
  const ab = await open(env, "#units=deg&a=rotvec:0,0,0&b=rotvec:0,0,90");
  assert.equal(await text(ab, "#ab-angle"), "90°");
  const a2 = field(ab, "rot-a", 2);
  await a2.fill("");
  await a2.pressSequentially("1,5");
  assert.match(await text(ab, "#a-error"), /write decimals with a point/);
  assert.equal(await text(ab, "#ab-angle"), "90°");
  await ab.waitForFunction(() => decodeURIComponent(location.hash).includes("a=rotvec:0,0,0&"));
  noProblems(ab);
  await ab.close();
});

test("gimbal lock is a notice, not styled as an input error, and speaks the page's units (issue 14, item 12)", async () => {
  const page = await open(env, "#units=deg&seq=ZYX&from=euler&r=0,90,0");
  assert.match(await text(page, "#lock-status"), /^Gimbal lock: ZYX's middle angle is ±90°/);
  await type(page, "panel-matrix", 0, "abc");
  const style = (sel) => page.$eval(sel, (e) => {
    const s = getComputedStyle(e);
    return { color: s.color, background: s.backgroundColor };
  });
  const lock = await style("#lock-status");
  const error = await style("#matrix-error");
  assert.notEqual(lock.background, error.background, "gimbal lock has the error box's background");
  assert.notEqual(lock.color, error.color, "gimbal lock has the error box's colour");
  const [r, g, b] = lock.color.match(/\d+/g).map(Number);
  assert.ok(!(r > g + 40 && r > b + 40), `gimbal lock is not red (${lock.color})`);
  await page.locator("#panel-matrix [data-action=revert]").click();

  await page.locator("input[name=units][value=rad]").check();
  const locked = await text(page, "#lock-status");
  assert.match(locked, /^Gimbal lock: ZYX's middle angle is ±π\/2 rad/);
  assert.doesNotMatch(locked, /°/);
  await type(page, "panel-euler", 1, "1.55");
  const near = await text(page, "#lock-status");
  assert.match(near, /^Near gimbal lock: the middle angle is 0\.0207963268 rad from ±π\/2 rad/);
  assert.doesNotMatch(near, /°/);
  await type(page, "panel-euler", 1, "1");
  assert.match(await text(page, "#lock-status"), /^No gimbal lock \(the middle angle is 0\.570796327 rad from ±π\/2 rad\)/);
  await page.selectOption("#seq", "ZYZ");
  assert.match(await text(page, "#lock-status"), /from 0 or π rad\)/);
  noProblems(page);
  await page.close();
});

test("messages are in the page's words: the field's label, what to click; the library's message beside them (issue 14, item 13)", async () => {
  const page = await open(env);
  const API = /must be a number|got a string|\b[a-z]+\[\d+\]|\{ *orthonormalize|\bpass \{/;
  const check = async (sel, expected) => {
    const message = await text(page, sel);
    assert.doesNotMatch(message, API, message);
    assert.match(message, expected);
    return message;
  };
  await type(page, "panel-euler", 0, "abc");
  await check("#euler-error", /^1st: about Z \(°\): “abc” is not a number/);
  await type(page, "panel-euler", 0, "1,5");
  await check("#euler-error", /^1st: about Z \(°\): write decimals with a point: 1\.5, not 1,5$/);
  await page.locator("#panel-euler [data-action=revert]").click();

  await type(page, "panel-matrix", 0, "x");
  await check("#matrix-error", /^R11: “x” is not a number/);
  await page.locator("#panel-matrix [data-action=revert]").click();
  await type(page, "panel-matrix", 1, "0.1");
  await check("#matrix-error", /Click “Use the nearest rotation”/);
  assert.equal(await page.locator("#panel-matrix [data-action=nearest]").textContent(), "Use the nearest rotation",
    "the message names the button on the page");
  assert.ok(await shown(page, "#panel-matrix [data-action=nearest]"));
  // The library's own message stays available, folded under the page's.
  assert.match(await text(page, "#matrix-library"), /^fromMatrix: not orthogonal .*orthonormalize: true/);
  assert.equal(await shown(page, "#matrix-library"), false, "folded");
  await page.locator("#panel-matrix details.library summary").click();
  assert.ok(await shown(page, "#matrix-library"));
  await page.locator("#panel-matrix [data-action=revert]").click();

  await typeAll(page, "panel-quat", [0, 0, 0, 0]);
  await check("#quat-error", /^All four numbers are 0/);
  await typeAll(page, "panel-axis", [0, 0, 0, 30]);
  await check("#axis-error", /^The axis is \(0, 0, 0\), which has no direction/);
  await type(page, "panel-axis", 0, "1/0");
  await check("#axis-error", /^axis x: “1\/0” divides by zero/);
  await page.locator("#vec-1").fill("abc");
  await check("#vec-error", /^v y: “abc” is not a number/);
  await page.locator("#vec-1").fill("0/0");
  await check("#vec-error", /^v y: “0\/0” has no value/);
  await page.locator("#vec-1").fill("0");

  // A link whose rotation is refused: the banner in the page's words too.
  const refused = await open(env, "#from=matrix&r=1,0,0.1,0,1,0,0,0,1");
  const banner = await text(refused, "#link-error-text");
  assert.doesNotMatch(banner, API, banner);
  assert.match(banner, /^The link's rotation was refused: Not quite a rotation/);
  noProblems(refused);
  await refused.close();
  noProblems(page);
  await page.close();
});

test("fields take richer expressions; the link keeps their exact values; other text is refused clearly (issue 14, item 17)", async () => {
  const page = await open(env);
  await typeAll(page, "panel-quat", [0, 0, "sqrt(2)/2", "1/√2"]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 90], 1e-12);
  assert.equal(await shown(page, "#quat-error"), false);
  await linkMatches(page, /from=quat&r=0,0,0\.7071067811865476,0\.7071067811865475&/);
  const hash = await page.evaluate(() => location.hash);
  await page.locator("#copy-code").click();
  assert.match(await text(page, "#code"), /Rotation\.fromQuaternion\(\[0, 0, 0\.7071067811865476, 0\.7071067811865475\]\)/);

  await typeAll(page, "panel-euler", ["45°", "-pi/4", "(10+20)"]);
  close(await fields(page, "panel-quat"), quat("ZYX", [45, -45, 30]), 1e-8);
  await typeAll(page, "panel-rotvec", [0, 0, "3/4pi"]);
  close(await fields(page, "panel-axis"), [0, 0, 1, 135], 1e-12);
  await typeAll(page, "panel-rotvec", ["√2/2", "pi*2", "2pi"]);
  assert.equal(await shown(page, "#rotvec-error"), false);
  await linkMatches(page, /from=rotvec&r=0\.7071067811865476,360,360&/);
  for (const [bad, reason] of [["2**3", /powers/], ["1/2/3", /ambiguous/], ["alert(1)", /“alert” is not a number/], ["sqrt(-1)", /negative/]]) {
    await type(page, "panel-rotvec", 0, bad);
    assert.match(await text(page, "#rotvec-error"), reason, bad);
    assert.equal(await field(page, "panel-rotvec", 0).inputValue(), bad);
  }
  // The link made from the expressions opens with their exact values.
  const again = await open(env, hash);
  assert.deepEqual(await texts(again, "panel-quat"), ["0", "0", "0.707106781", "0.707106781"]);
  assert.equal(await shown(again, "#link-error"), false);
  noProblems(again);
  await again.close();
  noProblems(page);
  await page.close();
});
