// The entry point with the wasm embedded (gzip-compressed, base64), for tools that handle no
// assets: esbuild without a copy step, test runners, workers, SSR. It needs
// WebAssembly SIMD (every browser since 2023, Node ≥ 16.4).
// The declarations name Symbol.dispose (the no-op [Symbol.dispose]() methods): this
// brings its lib into every program that imports the package, whatever its "lib".
/// <reference lib="esnext.disposable" preserve="true" />
import initialize from "./rotations.js";
import { WASM_GZIP_BASE64 } from "./rotations_inline.js";
import { hasSimd, loadError, loaded } from "./load.js";
import { wasmModuleBytes } from "./wasm-bytes.js";

function decode(base64: string): Uint8Array<ArrayBuffer> {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

try {
  if (!hasSimd()) throw new Error("this engine has no WebAssembly SIMD, which the inline build needs; import \"rotations\" instead");
  loaded(await initialize({ module_or_path: await wasmModuleBytes(decode(WASM_GZIP_BASE64)) }));
} catch (cause) {
  throw loadError("the inline copy", cause);
}

export * from "./api.js";
export { init as default } from "./init.js";
