// scripts/serve.mjs: MIME types, GET/HEAD only, no way out of the root.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { request } from "node:http";
import { mkdtemp, mkdir, writeFile, symlink, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { startServer } from "../../scripts/serve.mjs";

let dir, server, port;

before(async () => {
  dir = await mkdtemp(join(tmpdir(), "rotations-serve-"));
  await mkdir(join(dir, "root/sub"), { recursive: true });
  await writeFile(join(dir, "root/index.html"), "<!doctype html>");
  await writeFile(join(dir, "root/a.wasm"), Buffer.from([0, 97, 115, 109]));
  await writeFile(join(dir, "root/sub/m.js"), "export {}");
  await writeFile(join(dir, "root/s.css"), "");
  await writeFile(join(dir, "root/.secret"), "no");
  await writeFile(join(dir, "outside.txt"), "secret");
  await symlink(join(dir, "outside.txt"), join(dir, "root/link.txt"));
  ({ server } = await startServer({ root: join(dir, "root"), port: 0 }));
  port = server.address().port;
});

after(async () => {
  await new Promise((r) => server.close(r));
  await rm(dir, { recursive: true, force: true });
});

/** A raw request: the path is sent exactly as given (no URL normalisation). */
function get(path, method = "GET") {
  return new Promise((resolve, reject) => {
    const req = request({ host: "127.0.0.1", port, path, method }, (res) => {
      let body = "";
      res.on("data", (c) => (body += c));
      res.on("end", () => resolve({ status: res.statusCode, type: res.headers["content-type"], body, headers: res.headers }));
    });
    req.on("error", reject);
    req.end();
  });
}

test("files are served with their MIME types", async () => {
  assert.deepEqual([(await get("/")).status, (await get("/")).type], [200, "text/html; charset=utf-8"]);
  assert.equal((await get("/a.wasm")).type, "application/wasm");
  assert.equal((await get("/sub/m.js")).type, "text/javascript; charset=utf-8");
  assert.equal((await get("/s.css")).type, "text/css; charset=utf-8");
  assert.equal((await get("/sub/m.js?x=1#y")).status, 200);
  assert.equal((await get("/a.wasm")).headers["x-content-type-options"], "nosniff");
  const head = await get("/a.wasm", "HEAD");
  assert.equal(head.status, 200);
  assert.equal(head.body, "");
});

test("paths out of the root, dotfiles and odd methods are refused", async () => {
  for (const path of ["/../outside.txt", "/sub/../../outside.txt", "/%2e%2e/outside.txt", "/..%2foutside.txt",
    "/..%5coutside.txt", "/%2e%2e%2foutside.txt", "/sub/%2e%2e/%2e%2e/outside.txt", "/.secret", "/a%00.wasm",
    "/%E0%A4%A", "/link.txt"]) {
    const res = await get(path);
    assert.ok(res.status === 403 || res.status === 404, `${path} → ${res.status}`);
    assert.doesNotMatch(res.body, /secret/, path);
  }
  assert.equal((await get("/nope.js")).status, 404);
  assert.equal((await get("/", "POST")).status, 405);
  assert.equal((await get("/", "DELETE")).status, 405);
});
