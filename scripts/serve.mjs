// A tiny static file server for the playground (no dependencies).
//
//   node scripts/serve.mjs [root=www] [--port 8080] [--host 127.0.0.1]
//
// GET/HEAD only; serves files under root with their MIME type (.wasm as
// application/wasm, .gz as application/gzip with no Content-Encoding: the
// package's rotations_bg.wasm.gz is gunzipped by its loader); refuses paths that leave root (.., encoded slashes,
// symlinks out of root) and dotfiles. Also importable: startServer({ root, port }).
import { createServer } from "node:http";
import { createReadStream } from "node:fs";
import { realpath, stat } from "node:fs/promises";
import { extname, join, resolve, sep } from "node:path";
import { pathToFileURL } from "node:url";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".gz": "application/gzip",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ico": "image/x-icon",
  ".txt": "text/plain; charset=utf-8",
  ".ts": "text/plain; charset=utf-8",
  ".map": "application/json; charset=utf-8",
};

function send(res, status, text, headers = {}) {
  res.writeHead(status, { "Content-Type": "text/plain; charset=utf-8", ...headers });
  res.end(text + "\n");
}

/** Resolve a request path to a file inside root, or null when it must be refused. */
async function locate(root, urlPath) {
  let path;
  try {
    path = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (path.includes("\0") || path.includes("\\")) return null;
  const parts = path.split("/").filter((p) => p !== "");
  if (parts.some((p) => p === ".." || p.startsWith("."))) return null;
  let file = resolve(root, ...parts);
  if (file !== root && !file.startsWith(root + sep)) return null;
  let info;
  try {
    file = await realpath(file);
    if (file !== root && !file.startsWith(root + sep)) return null;
    info = await stat(file);
    if (info.isDirectory()) {
      file = join(file, "index.html");
      info = await stat(file);
    }
  } catch {
    return undefined;
  }
  return info.isFile() ? { file, size: info.size } : undefined;
}

export function handler(rootDir) {
  const rootPromise = realpath(resolve(rootDir));
  return async (req, res) => {
    const root = await rootPromise;
    if (req.method !== "GET" && req.method !== "HEAD") {
      return send(res, 405, "method not allowed", { Allow: "GET, HEAD" });
    }
    let url;
    try {
      url = new URL(req.url, "http://localhost");
    } catch {
      return send(res, 400, "bad request");
    }
    const found = await locate(root, url.pathname);
    if (found === null) return send(res, 403, "forbidden");
    if (found === undefined) return send(res, 404, "not found");
    res.writeHead(200, {
      "Content-Type": TYPES[extname(found.file).toLowerCase()] || "application/octet-stream",
      "Content-Length": found.size,
      "Cache-Control": "no-store",
      "X-Content-Type-Options": "nosniff",
      "Referrer-Policy": "no-referrer",
    });
    if (req.method === "HEAD") return res.end();
    createReadStream(found.file).on("error", () => res.destroy()).pipe(res);
  };
}

/** Start serving root on host:port (port 0 picks a free one); resolves to { server, url }. */
export function startServer({ root = "www", port = 8080, host = "127.0.0.1" } = {}) {
  const server = createServer(handler(root));
  return new Promise((resolvePromise, reject) => {
    server.once("error", reject);
    server.listen(port, host, () => {
      const { port: actual } = server.address();
      resolvePromise({ server, url: `http://${host}:${actual}/` });
    });
  });
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const args = process.argv.slice(2);
  const option = (name, fallback) => {
    const i = args.indexOf(name);
    if (i < 0) return fallback;
    const value = args[i + 1];
    args.splice(i, 2);
    return value;
  };
  const port = Number(option("--port", "8080"));
  const host = option("--host", "127.0.0.1");
  const root = args[0] || "www";
  startServer({ root, port, host }).then(
    ({ url }) => console.log(`serving ${resolve(root)} on ${url} (Ctrl-C to stop)`),
    (err) => {
      console.error(`serve: cannot listen on ${host}:${port}: ${err.message}`);
      process.exit(1);
    },
  );
}
