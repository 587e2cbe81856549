// Test harness: serves www/ on a free port and drives Debian's Chromium with
// playwright-core (a fresh profile in a temporary folder). Each page records
// console errors and warnings, page errors, failed requests and dialogs.
import { chromium } from "playwright-core";
import { mkdtemp, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../scripts/serve.mjs";

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
];

export async function launch() {
  const { server, url } = await startServer({ root: join(ROOT, "www"), port: 0 });
  const profile = await mkdtemp(join(tmpdir(), "rotations-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium", headless: true, args: ARGS,
    viewport: { width: 1200, height: 900 },
  });
  return {
    url,
    context,
    async close() {
      await context.close();
      await new Promise((r) => server.close(r));
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** Open the playground (with an optional hash) and wait until it is ready. */
export async function open(env, hash = "", viewport) {
  const page = await env.context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  page.problems = [];
  page.dialogs = [];
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") page.problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on("pageerror", (e) => page.problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => page.problems.push(`request failed: ${r.url()}`));
  page.on("dialog", (d) => { page.dialogs.push(d.message()); d.dismiss().catch(() => {}); });
  await page.goto(env.url + hash);
  await page.waitForSelector("html[data-ready=true]");
  return page;
}

/** The numbers shown in a panel's fields (panel-quat, rot-a, ...). */
export async function fields(page, id) {
  const texts = await page.$$eval(`#${id} .fields input`, (els) => els.map((e) => e.value));
  return texts.map(Number);
}

export async function texts(page, id) {
  return page.$$eval(`#${id} .fields input`, (els) => els.map((e) => e.value));
}

/** Type into field i of a panel (fires input events as a user would). */
export async function type(page, id, i, text) {
  await page.locator(`#${id} .fields input`).nth(i).fill(String(text));
}

export async function typeAll(page, id, values) {
  for (const [i, v] of values.entries()) await type(page, id, i, v);
}

export function close(actual, expected, tol = 1e-6) {
  const ok = actual.length === expected.length && actual.every((x, i) => Math.abs(x - expected[i]) <= tol);
  if (!ok) throw new Error(`expected ≈ [${expected.join(", ")}], got [${actual.join(", ")}]`);
}
