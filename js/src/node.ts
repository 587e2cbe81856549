// The entry point for Node: the wasm (gzip-compressed) is read, gunzipped and
// instantiated synchronously,
// so the module graph has no top-level await and `require("rotations")`
// works (Node ≥ 20.19 and ≥ 22.12 load ES modules from require).
// The declarations name Symbol.dispose (the no-op [Symbol.dispose]() methods): this
// brings its lib into every program that imports the package, whatever its "lib".
/// <reference lib="esnext.disposable" preserve="true" />
import { readFileSync } from "node:fs";
import { gunzipSync } from "node:zlib";
import { initSync as initializeSync } from "./rotations.js";
import { hasSimd, loadError, loaded } from "./load.js";
import { wasmBytesForm } from "./wasm-bytes.js";

const url = hasSimd()
  ? new URL("./rotations_bg.wasm.gz", import.meta.url)
  : new URL("./rotations_nosimd_bg.wasm.gz", import.meta.url);
try {
  const bytes = readFileSync(url);
  loaded(initializeSync({ module: wasmBytesForm(bytes) === "gzip" ? gunzipSync(bytes) : bytes }));
} catch (cause) {
  throw loadError(String(url), cause);
}

export * from "./api.js";
export { init as default } from "./init.js";
