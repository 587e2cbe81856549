// The links of the package's README (pkg/README.md, the copy npm ships) must
// work inside the npm package: a relative link must name a file the packed
// tarball contains (`npm pack --dry-run`), an anchor must name a heading.
// Absolute http(s) links are not fetched (no network in the tests).
// usage: node docs/check-readme-links.mjs pkg
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { join, normalize } from "node:path";

const dir = process.argv[2] ?? "pkg";
const readme = readFileSync(join(dir, "README.md"), "utf8");
const [packed] = JSON.parse(execFileSync("npm", ["pack", "--dry-run", "--json", "--silent"], { cwd: dir, encoding: "utf8" }));
const files = new Set(packed.files.map((file) => file.path));

// GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens, repeats numbered.
const anchors = new Set();
const seen = new Map();
let fenced = false;
for (const line of readme.split("\n")) {
  if (/^\s*(```|~~~)/.test(line)) fenced = !fenced;
  const heading = !fenced && line.match(/^#{1,6}\s+(.*?)\s*#*\s*$/);
  if (!heading) continue;
  const slug = heading[1].toLowerCase().replace(/<[^>]*>/g, "").replace(/[^\p{L}\p{N}\s_-]/gu, "").replace(/\s/g, "-");
  const n = seen.get(slug) ?? 0;
  seen.set(slug, n + 1);
  anchors.add(n === 0 ? slug : `${slug}-${n}`);
}

// Links outside code: [text](target), [label]: target, <a href>, <img src>.
const prose = readme.replace(/^\s*(```|~~~)[\s\S]*?^\s*\1/gm, "").replace(/`[^`\n]*`/g, "");
const targets = [
  ...[...prose.matchAll(/\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)].map((m) => m[1]),
  ...[...prose.matchAll(/^\s*\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)/gm)].map((m) => m[1]),
  ...[...prose.matchAll(/<(?:a|img)\s[^>]*(?:href|src)="([^"]+)"/g)].map((m) => m[1]),
];
const broken = [];
for (const target of targets) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(target)) continue; // http:, https:, mailto:
  const [path, anchor] = target.split("#");
  if (path === "") {
    if (!anchors.has(decodeURIComponent(anchor ?? "").toLowerCase())) broken.push(`${target} (no such heading)`);
    continue;
  }
  const file = normalize(decodeURIComponent(path)).replace(/^\.\//, "");
  if (!files.has(file)) broken.push(`${target} (the package has no ${file})`);
}
if (broken.length > 0) {
  console.error(`check-readme-links: ${broken.length} of ${targets.length} links of ${join(dir, "README.md")} are broken inside the npm package:\n  ${broken.join("\n  ")}`);
  process.exit(1);
}
console.log(`check-readme-links: all ${targets.length} links of ${join(dir, "README.md")} work inside the package (${files.size} files)`);
