// The loader's handling of the shipped rotations_bg.wasm.gz (js/src/wasm-bytes.ts):
// gzip bytes are gunzipped, bytes a server already decoded (Content-Encoding: gzip)
// are used as they are, anything else is refused with a message that says what came.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { createServer } from "node:http";
import { gunzipSync } from "node:zlib";
import { fetchWasmModule, wasmBytesForm, wasmModuleBytes } from "../../../pkg/dist/wasm-bytes.js";

const GZ = readFileSync(new URL("../../../pkg/dist/rotations_bg.wasm.gz", import.meta.url));
const MODULE = gunzipSync(GZ);
const bytes = (buffer) => new Uint8Array(buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.length));

test("the shipped file is gzip and holds a valid WebAssembly module", () => {
  assert.equal(wasmBytesForm(bytes(GZ)), "gzip");
  assert.equal(wasmBytesForm(bytes(MODULE)), "wasm");
  assert.ok(WebAssembly.validate(MODULE));
  // Deterministic gzip: no file name flag, zero modification time.
  assert.equal(GZ[3] & 0x08, 0, "no FNAME in the gzip header");
  assert.equal(GZ.readUInt32LE(4), 0, "MTIME is 0");
});

test("wasmModuleBytes: gunzips the shipped bytes; already-decoded bytes pass as they are", async () => {
  assert.deepEqual(Buffer.from(await wasmModuleBytes(bytes(GZ))), MODULE);
  const decoded = bytes(MODULE);
  assert.equal(await wasmModuleBytes(decoded), decoded);
});

test("junk bytes are refused, naming what they start with", async () => {
  const html = new TextEncoder().encode("<!doctype html><title>Not found</title>");
  assert.throws(() => wasmBytesForm(html), {
    name: "Error",
    message: `the ${html.length} bytes received are neither gzip (1f 8b) nor WebAssembly (00 61 73 6d); they start with 3c 21 64 6f`,
  });
  await assert.rejects(wasmModuleBytes(html), /neither gzip \(1f 8b\) nor WebAssembly/);
  assert.throws(() => wasmBytesForm(new Uint8Array(0)), /the 0 bytes received are neither gzip .* they start with nothing$/);
  assert.throws(() => wasmBytesForm(new Uint8Array([0x1f])), /the 1 bytes received .* start with 1f$/);
  // A truncated gzip file starts right but fails to decompress.
  await assert.rejects(wasmModuleBytes(bytes(GZ.subarray(0, 1000))));
});

/** Serves one response for every request; resolves to { url, close }. */
function serve(respond) {
  return new Promise((resolvePromise) => {
    const server = createServer((req, res) => respond(res));
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      resolvePromise({ url: new URL(`http://127.0.0.1:${port}/rotations_bg.wasm.gz`), close: () => new Promise((r) => server.close(r)) });
    });
  });
}

test("fetchWasmModule: the .gz served as it is, and served with Content-Encoding: gzip (decoded by fetch), give the module", async () => {
  for (const headers of [
    { "Content-Type": "application/octet-stream" },
    { "Content-Type": "application/wasm", "Content-Encoding": "gzip" },
  ]) {
    const server = await serve((res) => { res.writeHead(200, headers); res.end(GZ); });
    try {
      assert.deepEqual(Buffer.from(await fetchWasmModule(server.url)), MODULE, JSON.stringify(headers));
    } finally {
      await server.close();
    }
  }
});

test("fetchWasmModule: an error status and an HTML page in place of the wasm are refused", async () => {
  let server = await serve((res) => { res.writeHead(404, { "Content-Type": "text/plain" }); res.end("gone"); });
  try {
    await assert.rejects(fetchWasmModule(server.url), { message: "HTTP 404 Not Found" });
  } finally {
    await server.close();
  }
  server = await serve((res) => { res.writeHead(200, { "Content-Type": "text/html" }); res.end("<!doctype html>"); });
  try {
    await assert.rejects(fetchWasmModule(server.url), /^Error: the 15 bytes received are neither gzip/);
  } finally {
    await server.close();
  }
});
