// Writes <in> gzip-compressed (zlib level 9) to <out>. Deterministic: node's
// gzip header holds no file name and a zero modification time.
// usage: node scripts/gzip-wasm.mjs <module.wasm> <module.wasm.gz>
import { readFileSync, writeFileSync } from "node:fs";
import { constants, gzipSync } from "node:zlib";

const [input, output] = process.argv.slice(2);
if (!input || !output) {
  console.error("usage: node scripts/gzip-wasm.mjs <module.wasm> <module.wasm.gz>");
  process.exit(2);
}
writeFileSync(output, gzipSync(readFileSync(input), { level: constants.Z_BEST_COMPRESSION, memLevel: 9 }));
