// scripts/serve.mjs and the package's gzip-compressed wasm (rotations_bg.wasm.gz):
// served byte for byte as application/gzip, with no Content-Encoding (a browser
// would decode it then; the package's loader gunzips it itself).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { request } from "node:http";
import { mkdtemp, writeFile, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { startServer } from "../../scripts/serve.mjs";

const GZ = gzipSync(Buffer.from([0, 97, 115, 109, 1, 0, 0, 0]));
let dir, server, port;

before(async () => {
  dir = await mkdtemp(join(tmpdir(), "rotations-serve-gz-"));
  await writeFile(join(dir, "m_bg.wasm.gz"), GZ);
  ({ server } = await startServer({ root: dir, port: 0 }));
  port = server.address().port;
});

after(async () => {
  await new Promise((r) => server.close(r));
  await rm(dir, { recursive: true, force: true });
});

test(".wasm.gz is served as it is: application/gzip, no Content-Encoding, the file's bytes", async () => {
  const res = await new Promise((resolve, reject) => {
    const req = request({ host: "127.0.0.1", port, path: "/m_bg.wasm.gz", headers: { "Accept-Encoding": "gzip" } }, (r) => {
      const chunks = [];
      r.on("data", (c) => chunks.push(c));
      r.on("end", () => resolve({ status: r.statusCode, headers: r.headers, body: Buffer.concat(chunks) }));
    });
    req.on("error", reject);
    req.end();
  });
  assert.equal(res.status, 200);
  assert.equal(res.headers["content-type"], "application/gzip");
  assert.equal(res.headers["content-encoding"], undefined);
  assert.deepEqual(res.body, GZ);
});
