// Playground security: the Content-Security-Policy (statically and as
// Chromium enforces it), no markup or code built from strings anywhere in
// www/js, and a seeded fuzz of hostile URL hashes (random and crafted: script
// tags, event handlers, javascript: URLs, huge strings, broken
// percent-encoding, prototype-pollution keys, deeply nested JSON). Every hash
// must be refused with the link codec's own message (or accepted exactly when
// the codec accepts it), open no dialog, add no element, pollute no
// prototype, and leave the page working.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, readdir } from "node:fs/promises";
import { join } from "node:path";
import { launch, open, fields, typeAll, close, ROOT } from "./browser.mjs";
import { decodeLink, LinkError, MAX_LINK_LENGTH } from "../js/link.js";

const HANDLER = "on(?:abort|auxclick|blur|change|click|close|contextmenu|copy|cut|dblclick|drag\\w*|drop|error|focus\\w*|hashchange|input|invalid|key\\w+|load\\w*|message\\w*|mouse\\w+|paste|pointer\\w+|popstate|reset|resize|scroll|select|submit|toggle|touch\\w+|transition\\w+|animation\\w+|unload|beforeunload|wheel)";
const stripComments = (source) => source.replace(/\/\*[\s\S]*?\*\//g, "").replace(/(^|[^:"'`\\])\/\/.*$/gm, "$1");

test("the CSP allows scripts only from the page's origin, plus wasm compilation: no 'unsafe-inline' or 'unsafe-eval'", async () => {
  const html = await readFile(join(ROOT, "www/index.html"), "utf8");
  const metas = [...html.matchAll(/<meta http-equiv="Content-Security-Policy" content="([^"]+)"/g)];
  assert.equal(metas.length, 1, "one CSP meta tag");
  const directives = Object.fromEntries(metas[0][1].split(";").map((d) => d.trim().split(/\s+/)).filter((d) => d[0]).map(([k, ...v]) => [k, v]));
  assert.deepEqual(directives["default-src"], ["'none'"]);
  assert.deepEqual(directives["script-src"], ["'self'", "'wasm-unsafe-eval'"]);
  for (const [name, sources] of Object.entries(directives)) {
    for (const bad of ["'unsafe-inline'", "'unsafe-eval'", "'unsafe-hashes'", "'strict-dynamic'", "*", "data:", "blob:", "http:", "https:", "filesystem:"]) {
      assert.ok(!sources.includes(bad), `${name} allows ${bad}`);
    }
    assert.ok(sources.every((s) => !/^'(nonce|sha\d+)-/.test(s)), `${name} has a nonce or hash`);
  }
  assert.deepEqual(directives["base-uri"], ["'none'"]);
  assert.deepEqual(directives["form-action"], ["'none'"]);
  assert.deepEqual(directives["require-trusted-types-for"], ["'script'"]);
  assert.deepEqual(directives["trusted-types"], ["'none'"]);
  // Nothing inline that the policy would have to allow.
  assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)/i, "an inline script");
  assert.doesNotMatch(html, /\son[a-z]+\s*=|\sstyle\s*=|<style|javascript:/i, "inline handlers, styles or javascript: URLs");
});

test("no www/js module builds markup or code from strings", async () => {
  const dir = join(ROOT, "www/js");
  const files = (await readdir(dir, { recursive: true })).filter((f) => f.endsWith(".js"));
  assert.ok(files.length >= 10, `${files.length} modules`);
  const forbidden = [
    [/\.innerHTML\b/, "innerHTML"], [/\.outerHTML\b/, "outerHTML"], [/insertAdjacentHTML/, "insertAdjacentHTML"],
    [/document\.write(ln)?\s*\(/, "document.write"], [/(^|[^.\w])eval\s*\(/, "eval("], [/new\s+Function\b|(^|[^.\w])Function\s*\(/, "Function constructor"],
    [/set(Timeout|Interval)\s*\(\s*["'`]/, "setTimeout with a string"], [/createContextualFragment|parseFromString|\.srcdoc\b/, "HTML parsing"],
    [/javascript:/i, "a javascript: URL"], [new RegExp(`\\.${HANDLER}\\s*=(?!=)`), "an on… handler property"], [/import\s*\(/, "a dynamic import"],
    [/setAttribute\(\s*["']on/i, "an on… attribute"], [new RegExp(`[{,]\\s*["']?${HANDLER}["']?\\s*:`), "an on… key in el() attributes"],
    [/location\s*(\.href)?\s*=(?!=)|location\.(assign|replace)\s*\(|window\.open\s*\(/, "navigation from script"],
  ];
  for (const file of files) {
    const code = stripComments(await readFile(join(dir, file), "utf8"));
    for (const [pattern, what] of forbidden) assert.doesNotMatch(code, pattern, `${file}: ${what}`);
  }
  // The one attribute writer (dom.js el) is only ever called with literal attribute names.
  const dom = await readFile(join(dir, "dom.js"), "utf8");
  assert.match(dom, /node\.setAttribute\(k, /);
  for (const file of files) {
    const code = stripComments(await readFile(join(dir, file), "utf8"));
    for (const m of code.matchAll(/\bel\(\s*[^,)]+,\s*\{([^}]*)\}/g)) {
      assert.doesNotMatch(m[1], /\[/, `${file}: el() with a computed attribute name: ${m[0].slice(0, 60)}`);
    }
  }
});

// --- in Chromium

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test("Chromium enforces the policy: no eval, no inline script, no HTML sink, no data: image", async () => {
  const page = await open(env);
  // Code run by page.evaluate itself is exempt from the eval check (DevTools'
  // Runtime.evaluate), so the probes run from a timer callback, as page code.
  await page.evaluate(() => new Promise((resolve) => {
    const out = (window.__probe = { violations: [] });
    document.addEventListener("securitypolicyviolation", (e) => out.violations.push(e.violatedDirective));
    setTimeout(() => {
      try { eval("window.__evaluated = 1"); out.eval = "ran"; } catch (e) { out.eval = e.name; }
      try { new Function("window.__evaluated = 2")(); out.fn = "ran"; } catch (e) { out.fn = e.name; }
      try { document.body.insertAdjacentHTML("beforeend", "<img src=x onerror=window.__img=1>"); out.html = "inserted"; } catch (e) { out.html = e.name; }
      try { document.body.innerHTML += "<img src=x onerror=window.__img=1>"; out.innerHTML = "assigned"; } catch (e) { out.innerHTML = e.name; }
      try {
        const s = document.createElement("script");
        s.textContent = "window.__inline = 1";
        document.head.append(s);
        out.script = "appended";
      } catch (e) { out.script = e.name; }
      try { setTimeout("window.__timeout = 1", 0); out.timeout = "scheduled"; } catch (e) { out.timeout = e.name; }
      const img = new Image();
      img.onerror = img.onload = () => setTimeout(resolve, 20);
      img.src = "data:image/gif;base64,R0lGODlhAQABAAAAACw=";
    }, 0);
  }));
  const probe = await page.evaluate(() => ({ ...window.__probe, ran: [window.__evaluated, window.__img, window.__inline, window.__timeout] }));
  assert.deepEqual(probe.ran, [undefined, undefined, undefined, undefined], JSON.stringify(probe));
  assert.equal(probe.eval, "EvalError", JSON.stringify(probe));
  assert.equal(probe.fn, "EvalError");
  assert.equal(probe.html, "TypeError", "Trusted Types refuse a string of HTML");
  assert.equal(probe.innerHTML, "TypeError");
  assert.equal(probe.script, "TypeError", "Trusted Types refuse script text");
  assert.equal(probe.timeout, "TypeError");
  assert.ok(probe.violations.includes("img-src"), `violations: ${probe.violations}`);
  // eval and script text are stopped by Trusted Types before script-src is consulted.
  assert.ok(probe.violations.includes("require-trusted-types-for"), `violations: ${probe.violations}`);
  assert.deepEqual(page.dialogs, []);
  await page.close();
});

/** sfc32-like seeded generator (the same stream every run). */
function random(seed) {
  let a = 0x9e3779b9 ^ seed, b = 0x243f6a88, c = 0xb7e15162 ^ (seed * 31), d = 1;
  const next = () => {
    const t = (((a + b) >>> 0) + d) >>> 0;
    d = (d + 1) >>> 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) >>> 0;
    c = ((c << 21) | (c >>> 11)) >>> 0;
    c = (c + t) >>> 0;
    return t / 4294967296;
  };
  for (let i = 0; i < 20; i++) next();
  return { float: next, int: (n) => Math.floor(next() * n), pick: (l) => l[Math.floor(next() * l.length)] };
}

const VALID = "units=deg&order=xyzw&seq=ZYX&from=euler&r=30,20,10&a=rotvec:0,0,0&b=rotvec:0,0,90&t=0.5&vec=1,0,0";
const CRAFTED = [
  "<script>alert(1)</script>", "%3Cscript%3Ealert(1)%3C/script%3E", "units=<script>alert(1)</script>",
  "seq=%3Csvg%20onload%3Dalert(1)%3E", "units=deg\" onmouseover=\"alert(1)", "'><img src=x onerror=alert(1)>",
  "from=euler&r=1,2,3&a=rotvec:<img/src/onerror=alert(1)>", "javascript:alert(document.domain)",
  "units=javascript:alert(1)", "data:text/html,<script>alert(1)</script>", "vbscript:msgbox(1)",
  "__proto__=1", "__proto__[polluted]=1", "constructor=1", "constructor.prototype.polluted=1", "prototype=1",
  "toString=1", "hasOwnProperty=1", "units=__proto__", "from=__proto__", "a=__proto__:1,2,3", "seq=constructor",
  "%", "%%", "%G0", "%E0%A4%A", "units=%C0%AF", "units=%ED%A0%80", "units=%FF%FE", "%00=1", "units=deg%00",
  "units=deg%23units=rad", "units=deg#units=rad", "&&&", "=", "==", "units", "units==deg", "=deg",
  "units=deg&&order=xyzw", "units=deg&", "&units=deg", "units=deg&units=rad",
  "from=euler&r=1e999,0,0", "from=euler&r=0x10,0,0", "from=euler&r=Infinity,0,0", "from=euler&r=NaN,0,0",
  "from=euler&r=1_000,0,0", "from=euler&r=" + "9".repeat(400) + ",0,0", "t=-0", "t=1e-400",
  "from=matrix&r=1,0,0,0,1,0,0,0,-1", "a=quat:0,0,0,0", "from=quat&r=0,0,0,0",
  '{"units":"deg","from":"euler"}', "[".repeat(5000) + "]".repeat(5000), '{"a":'.repeat(3000) + "1" + "}".repeat(3000),
  "units=" + "%7B".repeat(3000), "x".repeat(MAX_LINK_LENGTH), "units=deg&" + "x".repeat(MAX_LINK_LENGTH),
  "units=deg&".repeat(100000), "\u202eunits=deg", "units=d\u200beg", "ｕｎｉｔｓ=deg", "units=DEG", "UNITS=deg",
  // The pose card's translation (issue 15): refused like any number, accepted when finite.
  "tr=1e400,0,0", "tr=<script>,0,0", "tr=__proto__", "tr=1,2", "tr=NaN,0,0", "tr=1,2,3&tr=1,2,3",
  "from=euler&r=1,2,3&tr=1,2,3", "from=euler&r=1,2,3&tr=1e308,1e308,1e308&vec=1e308,1e308,1e308",
];

/** Random hashes: junk over a hostile alphabet, and a valid link mutated. */
function randomHashes(rng, count) {
  const alphabet = "abcdefghijklmnopqrstuvwxyzAZXY0123456789=&,:.-+%<>\"'`/\\;(){}[]#? \t\u00e9\u2212\u0000";
  const words = ["units", "order", "seq", "from", "r", "ortho", "a", "b", "t", "vec", "deg", "rad", "xyzw", "wxyz", "ZYX", "euler", "matrix",
    "quat", "rotvec", "axis", "slerp", "difference", "__proto__", "constructor", "<script>", "onerror=", "javascript:", "%3C", "%", "1e308", "NaN"];
  const out = [];
  for (let i = 0; i < count; i++) {
    let s = "";
    switch (rng.int(3)) {
      case 0: { const n = rng.pick([1, 5, 20, 100, 1000]); for (let j = 0; j < n; j++) s += alphabet[rng.int(alphabet.length)]; break; }
      case 1: { const n = 1 + rng.int(8); for (let j = 0; j < n; j++) s += rng.pick(words) + rng.pick(["=", "&", ",", ":", ""]) + rng.pick(words); break; }
      default: {
        const chars = [...VALID];
        for (let j = 0, n = 1 + rng.int(4); j < n; j++) {
          const at = rng.int(chars.length);
          const r = rng.int(3);
          if (r === 0) chars.splice(at, 1);
          else if (r === 1) chars.splice(at, 0, alphabet[rng.int(alphabet.length)]);
          else chars[at] = rng.pick(["%", "<", "&", "=", ",", "9", "-", "e", "x"]);
        }
        s = chars.join("");
      }
    }
    out.push(s);
  }
  return out;
}

test("hostile URL hashes (crafted and 300 random): refused with the codec's message, no script, no new element, the page still works", { timeout: 10 * 60 * 1000 }, async () => {
  const page = await open(env);
  const baseline = await page.evaluate(() => ({
    elements: document.getElementsByTagName("*").length,
    protoKeys: Object.getOwnPropertyNames(Object.prototype).length,
    globals: Object.keys(window).length,
  }));
  const hashes = [...CRAFTED, ...randomHashes(random(20261214), 300)];
  let refused = 0, accepted = 0;
  for (const [i, raw] of hashes.entries()) {
    // Reset without an event, then set: the page handles exactly one hashchange.
    const seen = await page.evaluate((h) => new Promise((resolve) => {
      history.replaceState(null, "", location.pathname);
      const target = "#" + h;
      addEventListener("hashchange", () => setTimeout(resolve, 0, seenHash), { once: true });
      location.hash = target;
      const seenHash = location.hash;
      if (seenHash === "" || seenHash === "#") { removeEventListener("hashchange", resolve); resolve(seenHash); }
    }), raw);
    if (seen === "" || seen === "#") continue;
    let expected = null;
    try { decodeLink(seen); } catch (e) { assert.ok(e instanceof LinkError, `${e}`); expected = e.message; }
    const state = await page.evaluate(() => ({
      banner: !document.getElementById("link-error").hidden,
      text: document.getElementById("link-error-text").textContent,
      elements: document.getElementsByTagName("*").length,
      dangerous: document.querySelectorAll("img, svg, iframe, object, embed, frame, base, form, link:not([rel=stylesheet]):not([rel=icon]), meta:not([charset]):not([name=viewport]):not([http-equiv]):not([name=referrer]), script:not([src])").length,
      scripts: document.scripts.length,
      handlers: [...document.querySelectorAll("*")].filter((el) => [...el.attributes].some((a) => /^on/i.test(a.name))).length,
      protoKeys: Object.getOwnPropertyNames(Object.prototype).length,
      polluted: ({}).polluted ?? Object.prototype.polluted ?? null,
      globals: Object.keys(window).length,
    }));
    const label = `hash ${i} ${JSON.stringify(raw.slice(0, 60))}`;
    if (expected !== null) {
      refused++;
      assert.ok(state.banner, `${label}: the error is shown`);
      assert.equal(state.text, `This link could not be read: ${expected}. The page shows the default rotation instead.`, label);
      assert.equal(state.elements, baseline.elements, `${label}: elements added or removed`);
    } else {
      accepted++;
      assert.ok(!state.banner || state.text.startsWith("The link's rotation was refused: "), `${label}: ${state.text}`);
      // An accepted link may change the layout (e.g. A as a quaternion has four
      // fields): exactly as a fresh load of the same link does.
      const fresh = await open(env, seen);
      const elements = await fresh.evaluate(() => document.getElementsByTagName("*").length);
      await fresh.close();
      assert.equal(state.elements, elements, `${label}: elements differ from a fresh load of the same link`);
    }
    assert.equal(state.dangerous, 0, `${label}: an injected element`);
    assert.equal(state.scripts, 1, `${label}: a new script`);
    assert.equal(state.handlers, 0, `${label}: an on… attribute`);
    assert.equal(state.protoKeys, baseline.protoKeys, `${label}: Object.prototype changed`);
    assert.equal(state.polluted, null, `${label}: prototype polluted`);
    assert.equal(state.globals, baseline.globals, `${label}: new globals`);
    assert.deepEqual(page.dialogs, [], `${label}: a dialog opened`);
    assert.deepEqual(page.problems, [], `${label}: console or page errors`);
  }
  console.log(`hash fuzz: ${hashes.length} hashes, ${refused} refused with the codec's message, ${accepted} accepted`);
  assert.ok(refused > 250, `${refused} refused`);
  // The page still works: the last refused hash left the default rotation, and typing converts.
  await page.evaluate(() => { location.hash = "#from=euler&r=bad"; });
  await page.waitForFunction(() => !document.getElementById("link-error").hidden);
  close(await fields(page, "panel-euler"), [30, 20, 10]);
  await typeAll(page, "panel-euler", [0, 90, 0]);
  await page.waitForFunction(() => [...document.querySelectorAll("#panel-quat .fields input")].some((e) => Math.abs(Number(e.value) - Math.SQRT1_2) < 1e-6));
  await page.close();

  // A few of the crafted ones as fresh page loads too (the hash present at start-up).
  for (const raw of ["<script>alert(1)</script>", "javascript:alert(1)", "__proto__[polluted]=1", '{"a":'.repeat(3000), "%E0%A4%A", "x".repeat(MAX_LINK_LENGTH + 1)]) {
    const fresh = await open(env, "#" + raw);
    const state = await fresh.evaluate(() => ({ banner: !document.getElementById("link-error").hidden, text: document.getElementById("link-error-text").textContent, polluted: ({}).polluted ?? null }));
    assert.ok(state.banner && state.text.startsWith("This link could not be read: "), `${raw.slice(0, 30)}: ${state.text}`);
    assert.equal(state.polluted, null);
    assert.deepEqual(fresh.dialogs, []);
    assert.deepEqual(fresh.problems, []);
    close(await fields(fresh, "panel-euler"), [30, 20, 10]);
    await fresh.close();
  }
});
