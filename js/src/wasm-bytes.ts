// The wasm files ship gzip-compressed (rotations_bg.wasm.gz): every file of the
// package stays far below bundlers' asset-size hints (webpack's 244 KiB), and the
// download is small where servers do not compress wasm. This module tells the two
// forms a loader can receive apart and decompresses the first.

/** What a loader received: the gzip file as shipped, or a module already decoded. */
export type WasmBytesForm = "gzip" | "wasm";

/**
 * The form of the fetched or read bytes, by their first bytes: `1f 8b` is the gzip
 * file as the package ships it; `00 61 73 6d` ("\0asm") is a module that a server
 * or dev tool already decoded (a `Content-Encoding: gzip` response). Throws on
 * anything else (an HTML error page, a truncated file).
 *
 * @example
 * wasmBytesForm(new Uint8Array([0x1f, 0x8b, 8, 0])); // "gzip"
 */
export function wasmBytesForm(bytes: Uint8Array): WasmBytesForm {
  if (bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b) return "gzip";
  if (bytes.length >= 4 && bytes[0] === 0 && bytes[1] === 0x61 && bytes[2] === 0x73 && bytes[3] === 0x6d) return "wasm";
  const head = Array.from(bytes.subarray(0, 4), (b) => b.toString(16).padStart(2, "0")).join(" ");
  throw new Error(
    `the ${bytes.length} bytes received are neither gzip (1f 8b) nor WebAssembly (00 61 73 6d); they start with ${head || "nothing"}`,
  );
}

/**
 * The WebAssembly module's bytes from what was fetched: gunzipped with
 * DecompressionStream("gzip") (browsers since 2023, Node ≥ 18), or as they are
 * when already decoded.
 *
 * @example
 * const module = await wasmModuleBytes(new Uint8Array(await (await fetch(url)).arrayBuffer()));
 */
export async function wasmModuleBytes(bytes: Uint8Array<ArrayBuffer>): Promise<Uint8Array<ArrayBuffer>> {
  if (wasmBytesForm(bytes) === "wasm") return bytes;
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/**
 * The bytes of a fetched wasm file (the package's .wasm.gz), decompressed; throws
 * on a failed response.
 *
 * @example
 * const module = await fetchWasmModule(new URL("./rotations_bg.wasm.gz", import.meta.url));
 */
export async function fetchWasmModule(url: URL): Promise<Uint8Array<ArrayBuffer>> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`.trimEnd());
  return wasmModuleBytes(new Uint8Array(await response.arrayBuffer()));
}
