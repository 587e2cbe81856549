// Shared by the entry points: the SIMD check and the error of a module that
// could not be loaded.
import { bind, type Instance } from "./wasm.js";

/** The smallest module that uses a SIMD instruction: valid only where WebAssembly SIMD is. */
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 8, 1, 6, 0, 65, 0, 253, 15, 11,
]);

/** True where the engine runs WebAssembly SIMD (every browser since 2023, Node ≥ 16.4). */
export function hasSimd(): boolean {
  return WebAssembly.validate(SIMD_PROBE);
}

/** Records a loaded instance. */
export function loaded(instance: Instance): void {
  bind(instance);
}

/** The error of a module that could not be fetched or instantiated. */
export function loadError(where: string, cause: unknown): Error {
  const reason = cause instanceof Error ? cause.message : String(cause);
  return new Error(
    `rotations: could not load the WebAssembly module from ${where} (${reason}). ` +
      "It ships as rotations_bg.wasm.gz (and rotations_nosimd_bg.wasm.gz, gzip-compressed) next to the package's dist/index.js; " +
      'a bundler that does not emit new URL("…", import.meta.url) assets (esbuild; Rollup without ' +
      "@web/rollup-plugin-import-meta-assets) needs those files copied next to the bundle, or import " +
      '"rotations/inline", which embeds the wasm (README: "Using it in a web app").',
    { cause },
  );
}
