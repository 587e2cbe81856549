// Client apps built from the packed package with the README's code, one test
// per folder of tests/apps/. Run by scripts/test-apps.sh (make test-apps),
// which packs pkg/ and installs the tarball next to the bundlers pinned in
// tests/apps/package.json in the work folder ROTATIONS_APPS_WORK. This file
// writes each app from README.md's "Using it in a web app" section (read by
// readme.mjs), runs its commands, serves it (scripts/serve.mjs, or the README's
// dev server command), opens it in headless Chromium and checks:
//   - the page logs the README's yaw (the known conversion), exactly;
//   - no console error or warning, no page error, no failed request;
//   - the SIMD wasm (gzip-compressed, rotations_bg.wasm.gz) was emitted where
//     the bundler puts assets, byte for byte the package's, and that file is
//     what the page fetched (as the gzip file, with no Content-Encoding, or
//     with Content-Encoding: gzip; the loader takes either); with WebAssembly SIMD reported missing, the page
//     fetches the emitted fallback instead and logs the same (while the
//     package ships a fallback; the README names it exactly then);
//   - the build printed no warning.
// A last test checks that every file and command of the section is run by
// some app, and that its `npm install` lines name only pinned packages.
//
// A folder's app.json:
//   about     what the app is (the test's name)
//   section   the README "### " heading it takes its code from
//   files     README files it uses: the section's own, else the intro's
//   run       README commands of the section, run in order (exactly as written)
//   extra     the test's own commands after them (with the folder's other files)
//   append    { "readme file": "folder file" }: test checks appended to a README file
//   prints    the run commands print the README's yaw (Node)
//   page      open it in Chromium: { root } serves that folder at "/" (default: the
//             work folder, the app at /<app>/); { server } is a README command that
//             starts a dev server instead; { tagFrom } takes the page's script tag
//             from another section. Without a README index.html the page is made
//             from the section's `<script …></script>` code span.
//   emitted   globs of the emitted { simd, fallback } wasm (.wasm.gz), or "none"
//   fetched   else: the URL path ends the page must fetch { simd, fallback } at
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, readFileSync, readdirSync, rmSync, symlinkSync, writeFileSync } from "node:fs";
import { createServer } from "node:net";
import { dirname, join, relative, sep } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { startServer } from "../../scripts/serve.mjs";
import { commandOf, readWebApp } from "./readme.mjs";

const HERE = dirname(fileURLToPath(import.meta.url));
const ROOT = join(HERE, "..", "..");
const WORK = process.env.ROTATIONS_APPS_WORK;
if (!WORK) throw new Error("ROTATIONS_APPS_WORK is not set: run scripts/test-apps.sh (make test-apps)");
const PACKAGE = join(WORK, "node_modules", "rotations");
const CHROMIUM_ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--no-first-run",
];
// The commands never reach a registry: npx runs what tests/apps/package.json installed, or fails.
const COMMAND_ENV = {
  ...process.env,
  PATH: `${join(WORK, "node_modules", ".bin")}:${process.env.PATH}`,
  npm_config_offline: "true",
  npm_config_yes: "false",
  npm_config_update_notifier: "false",
  NO_COLOR: "1",
};

const readme = readWebApp(join(ROOT, "README.md"));
const APPS = readdirSync(HERE)
  .filter((name) => existsSync(join(HERE, name, "app.json")))
  .sort();

// The known conversion: the intro's main.js ends with the line it prints, as a comment.
const intro = readme.intro.files.get("main.js");
assert.ok(intro, "README web-app intro has a main.js block");
const EXPECTED = /^\/\/ (\{.*\})$/m.exec(intro)?.[1];
assert.ok(EXPECTED, "README's main.js ends with the line it prints, as a // comment");

/** The README's yaw is right: 90° about z, and x goes to y. */
function checkYaw(line) {
  const { quaternion: q, x } = JSON.parse(line);
  const s = Math.SQRT1_2;
  for (const [got, want] of [[q.w, s], [q.x, 0], [q.y, 0], [q.z, s], [x[0], 0], [x[1], 1], [x[2], 0]]) {
    assert.ok(Math.abs(got - want) <= 2 ** -52, `yaw: ${line}`);
  }
}
checkYaw(EXPECTED);

function section(title) {
  const found = readme.sections.get(title);
  assert.ok(found, `README web-app section has a "### ${title}" heading (sections: ${[...readme.sections.keys()].join(" | ")})`);
  return found;
}

/** A README file for an app: its section's own, else the intro's. */
function readmeFile(sec, name) {
  const text = sec.files.get(name) ?? readme.intro.files.get(name);
  assert.ok(text !== undefined, `README section "${sec.title}" (or its intro) has a file block "${name}"`);
  return text;
}

function readmeCommand(sec, command) {
  const line = sec.commands.find((l) => commandOf(l) === command);
  assert.ok(line, `README section "${sec.title}" has the command \`${command}\` (it has: ${sec.commands.map(commandOf).join(" | ")})`);
  return line;
}

/** Runs a shell command in dir; resolves to { code, stdout, stderr }. */
function run(command, dir) {
  return new Promise((resolvePromise, reject) => {
    const child = spawn("bash", ["-c", command], { cwd: dir, env: COMMAND_ENV, stdio: ["ignore", "pipe", "pipe"] });
    let stdout = "";
    let stderr = "";
    child.stdout.on("data", (d) => (stdout += d));
    child.stderr.on("data", (d) => (stderr += d));
    child.on("error", reject);
    child.on("close", (code) => resolvePromise({ code, stdout, stderr }));
  });
}

function freePort() {
  return new Promise((resolvePromise, reject) => {
    const server = createServer();
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolvePromise(port));
    });
  });
}

/** Starts a dev server command (its own process group) and resolves once it prints its URL. */
function startDevServer(command, dir) {
  return freePort().then((port) => new Promise((resolvePromise, reject) => {
    const child = spawn("bash", ["-c", `exec ${command} --port ${port} --strictPort --host 127.0.0.1`], {
      cwd: dir, env: COMMAND_ENV, stdio: ["ignore", "pipe", "pipe"], detached: true,
    });
    let output = "";
    let exited = false;
    const gone = new Promise((r) => child.once("exit", () => { exited = true; r(); }));
    /** Ends the server's process group (bash exec'd npx, and the node it started) and waits. */
    const stop = async () => {
      if (!exited) {
        try { process.kill(-child.pid, "SIGTERM"); } catch {}
      }
      await gone;
    };
    const timer = setTimeout(() => { stop(); reject(new Error(`${command} printed no URL in 60 s:\n${output}`)); }, 60_000);
    const onData = (d) => {
      output += d;
      const m = new RegExp(`http://127\\.0\\.0\\.1:${port}/`).exec(output);
      if (m) {
        clearTimeout(timer);
        resolvePromise({ url: m[0], stop, output: () => output });
      }
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.on("error", (e) => { clearTimeout(timer); reject(e); });
    child.on("exit", (code) => { clearTimeout(timer); reject(new Error(`${command} exited (${code}):\n${output}`)); });
  }));
}

function walk(dir) {
  if (!existsSync(dir)) return [];
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    return e.isDirectory() ? walk(path) : [path];
  });
}

/** The files matching a simple glob (`*` within one path segment) under base. */
function glob(base, pattern) {
  const re = new RegExp("^" + pattern.split("*").map((p) => p.replace(/[.+?^${}()|[\]\\]/g, "\\$&")).join("[^/]*") + "$");
  const top = pattern.split("/")[0];
  return walk(join(base, top)).filter((f) => re.test(relative(base, f).split(sep).join("/")));
}

const WASM = {
  simd: readFileSync(join(PACKAGE, "dist", "rotations_bg.wasm.gz")),
  fallback: existsSync(join(PACKAGE, "dist", "rotations_nosimd_bg.wasm.gz"))
    ? readFileSync(join(PACKAGE, "dist", "rotations_nosimd_bg.wasm.gz"))
    : null,
};

test("the README's web-app section names the no-SIMD fallback exactly when the package ships one", () => {
  const markdown = readFileSync(join(ROOT, "README.md"), "utf8");
  const text = markdown.slice(markdown.indexOf("<!-- web-app:begin -->"), markdown.indexOf("<!-- web-app:end -->"));
  assert.equal(text.includes("rotations_nosimd_bg.wasm.gz"), WASM.fallback !== null);
});

/** The one file of the glob whose bytes are the package's wasm of that kind. */
function emittedFile(dir, pattern, kind) {
  const candidates = glob(dir, pattern);
  const same = candidates.filter((f) => readFileSync(f).equals(WASM[kind]));
  assert.equal(same.length, 1, `${kind} wasm: one file matching ${pattern} with the package's bytes (found ${candidates.map((f) => relative(dir, f)).join(", ") || "none"})`);
  return same[0];
}

let browser;
before(async () => {
  browser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: CHROMIUM_ARGS });
});
after(async () => {
  await browser?.close();
});

/**
 * Opens url in a fresh context; resolves to { line, logs, problems, wasm } once
 * the page has logged a line and the network is idle. noSimd: WebAssembly.validate
 * answers false, as on an engine without SIMD.
 */
async function openPage(url, { noSimd = false } = {}) {
  const context = await browser.newContext();
  try {
    if (noSimd) await context.addInitScript(() => { WebAssembly.validate = () => false; });
    const page = await context.newPage();
    const problems = [];
    const logs = [];
    const wasm = [];
    let logged;
    const line = new Promise((r) => (logged = r));
    page.on("console", (m) => {
      const where = m.location()?.url ?? "";
      if ((m.type() === "error" || m.type() === "warning") && !where.endsWith("/favicon.ico")) {
        problems.push(`console ${m.type()}: ${m.text()} (${where})`);
      }
      if (m.type() === "log") {
        logs.push(m.text());
        logged(m.text());
      }
    });
    page.on("pageerror", (e) => {
      problems.push(`page error: ${e.message}`);
      logged(null); // an app that failed to load logs nothing: stop waiting
    });
    page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText ?? ""}`));
    page.on("response", (r) => {
      const path = new URL(r.url()).pathname;
      const headers = r.headers();
      if (path.endsWith(".wasm") || path.endsWith(".gz")) wasm.push({ path, status: r.status(), type: headers["content-type"], encoding: headers["content-encoding"] });
      else if (r.status() >= 400 && !path.endsWith("/favicon.ico")) problems.push(`HTTP ${r.status()}: ${r.url()}`);
    });
    await page.goto(url, { waitUntil: "load" });
    let timer;
    const timeout = new Promise((r) => (timer = setTimeout(() => r(null), 30_000)));
    const first = await Promise.race([line, timeout]);
    clearTimeout(timer);
    await page.waitForLoadState("networkidle");
    assert.ok(first !== null, `the page logged nothing (in 30 s, or before a page error); problems: ${problems.join("; ") || "none"}`);
    return { line: first, logs, problems, wasm };
  } finally {
    await context.close();
  }
}

/** The page's log and problems, and that it fetched exactly the one wasm at path. */
function checkPage(result, wasmPath, what) {
  assert.deepEqual(result.problems, [], `${what}: no console error or warning, page error or failed request`);
  assert.deepEqual(result.logs, [EXPECTED], `${what}: the page logs the README's yaw`);
  checkYaw(result.line);
  if (wasmPath === null) {
    assert.deepEqual(result.wasm, [], `${what}: no .wasm fetched (the inline entry)`);
  } else {
    assert.equal(result.wasm.length, 1, `${what}: one .wasm fetched (${JSON.stringify(result.wasm)})`);
    const [got] = result.wasm;
    assert.ok(typeof wasmPath === "string" ? got.path === wasmPath : wasmPath.test(got.path), `${what}: fetched ${got.path}, expected ${wasmPath}`);
    assert.equal(got.status, 200, `${what}: ${got.path} status`);
    // The gzip file as it is, or decoded by the browser (Content-Encoding: gzip): never wasm sent as something else.
    assert.ok(got.encoding === "gzip" || /^application\/(x-)?gzip$/.test(got.type ?? ""),
      `${what}: ${got.path} sent as the gzip file (content type ${got.type}, encoding ${got.encoding})`);
  }
}

/** A page for apps whose README section gives no index.html: the section's script tag. */
function harnessPage(name, sec, spec) {
  const tags = (spec.page.tagFrom ? section(spec.page.tagFrom) : sec).tags;
  assert.equal(tags.length, 1, `README section "${spec.page.tagFrom ?? sec.title}" names one script tag in its text (found ${tags.length})`);
  return `<!doctype html>\n<meta charset="utf-8">\n<title>rotations: ${name}</title>\n${tags[0]}\n`;
}

// What each app takes from the README (for the last test: nothing there goes untested).
const used = { files: new Set(), commands: new Set() };
const SPECS = new Map(APPS.map((name) => [name, JSON.parse(readFileSync(join(HERE, name, "app.json"), "utf8"))]));
for (const spec of SPECS.values()) {
  const sec = readme.sections.get(spec.section);
  if (!sec) continue; // that app's own test fails
  for (const file of spec.files) used.files.add(`${sec.files.has(file) ? sec.title : ""}\0${file}`);
  for (const command of [...(spec.run ?? []), ...(spec.page?.server ? [spec.page.server] : [])]) used.commands.add(`${sec.title}\0${command}`);
}

for (const name of APPS) {
  const spec = SPECS.get(name);
  test(`${name}: ${spec.about}`, { timeout: 240_000 }, async () => {
    const sec = section(spec.section);
    const dir = join(WORK, name);
    rmSync(dir, { recursive: true, force: true });
    mkdirSync(dir, { recursive: true });
    symlinkSync(join("..", "node_modules"), join(dir, "node_modules"));
    // Test-only files of the folder (checks, scripts), then the README's files over them.
    for (const file of readdirSync(join(HERE, name))) if (file !== "app.json") copyFileSync(join(HERE, name, file), join(dir, file));
    for (const file of spec.files) {
      let text = readmeFile(sec, file);
      const appended = spec.append?.[file];
      if (appended) text += readFileSync(join(HERE, name, appended), "utf8");
      mkdirSync(dirname(join(dir, file)), { recursive: true });
      writeFileSync(join(dir, file), text);
    }
    if (spec.page && !spec.files.includes("index.html")) writeFileSync(join(dir, "index.html"), harnessPage(name, sec, spec));

    // The README's commands, then the test's own; a build prints no warning.
    const commands = [
      ...(spec.run ?? []).map((c) => readmeCommand(sec, c)),
      ...(spec.extra ?? []),
    ];
    for (const command of commands) {
      const { code, stdout, stderr } = await run(command, dir);
      const output = stdout + stderr;
      assert.equal(code, 0, `\`${command}\` exited ${code}:\n${output}`);
      assert.doesNotMatch(output, /warn/i, `\`${command}\` printed a warning:\n${output}`);
      if (spec.prints && (spec.run ?? []).includes(commandOf(command))) {
        assert.equal(stderr, "", `\`${command}\`: stderr`);
        assert.equal(stdout, EXPECTED + "\n", `\`${command}\` prints the README's yaw`);
      } else if (/^node /.test(commandOf(command))) {
        assert.equal(stderr, "", `\`${command}\`: stderr`);
      }
    }
    if (!spec.page) return;

    // Where the wasm went.
    let expected;
    if (spec.emitted === "none") {
      assert.deepEqual(walk(dir).filter((f) => (f.endsWith(".wasm") || f.endsWith(".gz")) && !f.includes(`${sep}node_modules${sep}`)).map((f) => relative(dir, f)), [], "no .wasm file in the app");
      expected = { simd: null };
    } else if (spec.emitted) {
      const base = join(dir, spec.page.root ?? "");
      const urlPath = (file) => "/" + relative(spec.page.root ? base : WORK, file).split(sep).join("/");
      expected = {
        simd: urlPath(emittedFile(dir, spec.emitted.simd, "simd")),
        fallback: WASM.fallback && urlPath(emittedFile(dir, spec.emitted.fallback, "fallback")),
      };
    } else {
      // Served from the installed package (dev server, script tag).
      const endsWith = (suffix) => new RegExp(suffix.replace(/[.+?^${}()|[\]\\]/g, "\\$&") + "$");
      expected = { simd: endsWith(spec.fetched.simd), fallback: WASM.fallback && endsWith(spec.fetched.fallback) };
    }

    // Serve it and open it.
    let url;
    let stop;
    if (spec.page.server) {
      readmeCommand(sec, spec.page.server);
      const dev = await startDevServer(spec.page.server, dir);
      url = dev.url;
      stop = async () => {
        await dev.stop();
        assert.doesNotMatch(dev.output(), /warn|error/i, `\`${spec.page.server}\` printed:\n${dev.output()}`);
      };
    } else {
      const root = spec.page.root ? join(dir, spec.page.root) : WORK;
      const { server, url: base } = await startServer({ root, port: 0 });
      url = spec.page.root ? base : `${base}${name}/`;
      stop = () => new Promise((r) => server.close(r));
    }
    try {
      checkPage(await openPage(url), expected.simd, "with SIMD");
      if (expected.fallback) checkPage(await openPage(url, { noSimd: true }), expected.fallback, "without SIMD");
    } finally {
      await stop();
    }
  });
}

test("every file and command of the README's web-app section is run by an app; its npm installs name pinned packages", () => {
  const pinned = JSON.parse(readFileSync(join(HERE, "package.json"), "utf8")).devDependencies;
  const all = [["", readme.intro], ...readme.sections].map(([title, sec]) => [title, sec]);
  for (const [title, sec] of all) {
    for (const file of sec.files.keys()) assert.ok(used.files.has(`${title}\0${file}`), `README "${title || "intro"}": ${file} is used by no app`);
    for (const line of sec.commands) {
      const command = commandOf(line);
      const install = /^npm install(?: --save-dev)? (.+)$/.exec(command);
      if (install) {
        for (const name of install[1].split(/\s+/)) {
          assert.ok(name === "rotations" || name in pinned, `README "${title}": \`${command}\` installs ${name}, which tests/apps/package.json does not pin`);
        }
        continue;
      }
      assert.ok(used.commands.has(`${title}\0${command}`), `README "${title}": \`${command}\` is run by no app`);
    }
  }
});
