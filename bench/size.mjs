// What a browser downloads, in bytes (raw and gzip -9), for this package and the
// JS peers, each as a bundler ships it (esbuild, minified, ESM, for browsers):
//   rotations  scripts/bundle-size.mjs's measurement: the main entry's JS bundled
//              with every export kept, plus the SIMD wasm it fetches
//   three.js   a small app using Quaternion, Euler, Matrix4 and Vector3 (what the
//              per-call table uses), tree-shaken: imported from "three" (what apps
//              write; esbuild keeps much of the flat build/three.module.js), and from
//              three's own modules "three/src/math/….js" (the least three.js can be)
//   gl-matrix  the same app with quat, mat3, mat4 and vec3, tree-shaken
//
//   node bench/size.mjs [OUT.json]
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { gzipSync } from "node:zlib";
import { fileURLToPath } from "node:url";
import { minified, sizes as ours } from "../scripts/bundle-size.mjs";

const root = fileURLToPath(new URL("..", import.meta.url));
const work = `${root}bench/out/size-apps/`;
mkdirSync(work, { recursive: true });
const version = (name) => JSON.parse(readFileSync(`${root}node_modules/${name}/package.json`, "utf8")).version;

/** The three.js app after its imports: every operation of the per-call table. */
const THREE_APP = `
const q = new Quaternion().setFromEuler(new Euler(0.1, 0.2, 0.3, "ZYX"));
const e = new Euler().setFromQuaternion(q, "ZYX");
const m = new Matrix4().makeRotationFromQuaternion(q);
const p = new Quaternion().setFromRotationMatrix(m);
const c = new Quaternion().multiplyQuaternions(q, p);
const v = new Vector3(1, 2, 3).applyQuaternion(c);
const s = new Quaternion().slerpQuaternions(q, c, 0.3);
document.body.textContent = [e.x, v.x, s.w, q.angleTo(p), q.clone().invert().w].join(" ");
`;

const APPS = {
  three: `
import { Euler, Matrix4, Quaternion, Vector3 } from "three";
${THREE_APP}`,
  "three (src/math modules)": `
import { Euler } from "three/src/math/Euler.js";
import { Matrix4 } from "three/src/math/Matrix4.js";
import { Quaternion } from "three/src/math/Quaternion.js";
import { Vector3 } from "three/src/math/Vector3.js";
${THREE_APP}`,
  "gl-matrix": `
import { mat3, mat4, quat, vec3 } from "gl-matrix";
const q = quat.fromEuler(quat.create(), 10, 20, 30, "zyx");
const m = mat4.fromQuat(mat4.create(), q);
const p = quat.fromMat3(quat.create(), mat3.fromMat4(mat3.create(), m));
const c = quat.multiply(quat.create(), q, p);
const v = vec3.transformQuat(vec3.create(), [1, 2, 3], c);
const s = quat.slerp(quat.create(), q, c, 0.3);
document.body.textContent = [v[0], s[3], quat.getAngle(q, p), quat.invert(quat.create(), q)[3]].join(" ");
`,
};

async function bundle(name, source) {
  const entry = `${work}${name.replace(/[^a-z-]+/g, "-")}.js`;
  writeFileSync(entry, source);
  const js = await minified(entry, { nodePaths: [`${root}node_modules`] });
  return { raw: js.length, gzip: gzipSync(js, { level: 9 }).length };
}

export async function measureSizes() {
  const rows = [
    {
      name: "rotations",
      what: "main entry JS (esbuild, minified, every export kept) + SIMD wasm",
      version: JSON.parse(readFileSync(`${root}pkg/package.json`, "utf8")).version,
      raw: ours.total.raw,
      gzip: ours.total.gzip,
      parts: { js: ours.js, wasm: ours.wasm },
    },
  ];
  for (const [name, source] of Object.entries(APPS)) {
    const size = await bundle(name, source);
    rows.push({
      name,
      what: "a small app using the per-call table's operations, tree-shaken (esbuild, minified)",
      version: version(name.split(" ")[0]),
      ...size,
    });
  }
  return { bundler: `esbuild ${version("esbuild")}`, rows };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const doc = await measureSizes();
  for (const r of doc.rows) console.error(`${r.name}: ${r.raw} B, ${r.gzip} B gzipped (${r.what})`);
  if (process.argv[2]) writeFileSync(process.argv[2], JSON.stringify(doc, null, 1) + "\n");
}
