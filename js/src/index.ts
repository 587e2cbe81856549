// The entry point for browsers and bundlers: the wasm is a separate file,
// gzip-compressed, found through literal `new URL("…", import.meta.url)`
// expressions (so Vite, webpack and Rollup plugins emit it), fetched,
// decompressed and loaded before the import finishes.
// The declarations name Symbol.dispose (the no-op [Symbol.dispose]() methods): this
// brings its lib into every program that imports the package, whatever its "lib".
/// <reference lib="esnext.disposable" preserve="true" />
import initialize from "./rotations.js";
import { hasSimd, loadError, loaded } from "./load.js";
import { fetchWasmModule } from "./wasm-bytes.js";

const url = hasSimd()
  ? new URL("./rotations_bg.wasm.gz", import.meta.url)
  : new URL("./rotations_nosimd_bg.wasm.gz", import.meta.url);
try {
  loaded(await initialize({ module_or_path: await fetchWasmModule(url) }));
} catch (cause) {
  throw loadError(String(url), cause);
}

export * from "./api.js";
export { init as default } from "./init.js";
