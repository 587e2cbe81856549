// Prints what a browser downloads from pkg/: the JS of the main entry bundled
// and minified as a bundler would (esbuild, every export kept), and the SIMD
// wasm; raw and gzip -9 bytes. The wasm ships gzip-compressed
// (rotations_bg.wasm.gz): its raw size is the module's, its gzip size the
// file's, which is what downloads whether or not the server compresses.
// Used by build-pkg.sh and make bench.
import { build } from "esbuild";
import { readFileSync } from "node:fs";
import { gunzipSync, gzipSync } from "node:zlib";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));
const gz = (bytes) => gzipSync(bytes, { level: 9 }).length;

/** An entry bundled and minified as a bundler ships it for browsers (esbuild, ESM): its bytes. */
export async function minified(entry, options = {}) {
  const result = await build({
    entryPoints: [entry],
    bundle: true,
    minify: true,
    format: "esm",
    platform: "browser",
    target: "es2022",
    write: false,
    logLevel: "silent",
    ...options,
  });
  return result.outputFiles[0].contents;
}

const js = await minified(`${root}pkg/dist/index.js`);
const wasmGz = readFileSync(`${root}pkg/dist/rotations_bg.wasm.gz`);
export const sizes = {
  js: { raw: js.length, gzip: gz(js) },
  wasm: { raw: gunzipSync(wasmGz).length, gzip: wasmGz.length },
};
sizes.total = { raw: sizes.js.raw + sizes.wasm.raw, gzip: sizes.js.gzip + sizes.wasm.gzip };
/** The bytes a browser downloads from a server that compresses nothing: the JS as it is, the .wasm.gz. */
sizes.uncompressedServer = sizes.js.raw + sizes.wasm.gzip;
if (process.argv[1] === fileURLToPath(import.meta.url)) {
  console.log(
    `pkg/ built; a browser downloads ${sizes.total.raw} B (${sizes.total.gzip} B gzipped): ` +
      `JS minified ${sizes.js.raw} B (${sizes.js.gzip} B gz), SIMD wasm ${sizes.wasm.raw} B ` +
      `(shipped as rotations_bg.wasm.gz, ${sizes.wasm.gzip} B); from a server that compresses nothing ${sizes.uncompressedServer} B`,
  );
}
