#!/usr/bin/env bash
# Builds the npm package into pkg/:
#   pkg/dist/index.js     browser and bundler entry (wasm found by literal new URL, top-level await)
#   pkg/dist/node.js      Node entry (wasm read and instantiated synchronously: require works)
#   pkg/dist/inline.js    the wasm embedded, gzip-compressed, as base64 (rotations/inline)
#   pkg/dist/*.js, *.d.ts the TypeScript API (js/src) compiled with the pinned tsc
#   pkg/dist/rotations.js wasm-bindgen's glue, as generated (nothing edits it)
#   pkg/dist/rotations_bg.wasm.gz, rotations_nosimd_bg.wasm.gz (the wasm gzip-compressed:
#                         every file far below bundlers' asset-size hints; the entries gunzip them)
# plus package.json, README.md and LICENSE.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh rust
scripts/setup.sh node
export PATH="$HOME/.cargo/bin:$PATH"

# Two builds of the same code: one with WebAssembly SIMD (+simd128, every
# current browser and Node >= 16.4) and one without, for older engines; the
# entry points pick at load time. Their JS glue must be identical (checked).
# LLVM's inline threshold 75 (-O3's is 250; -Os's is 75): 11 KB less wasm (4.6%),
# the kernels unchanged (their helpers are #[inline(always)]); the same bits.
inline="-C llvm-args=-inline-threshold=75"
RUSTFLAGS="${RUSTFLAGS:-} $inline" \
  cargo build --release --lib --target wasm32-unknown-unknown --target-dir target/wasm-pkg
RUSTFLAGS="${RUSTFLAGS:-} $inline -C target-feature=+simd128" \
  cargo build --release --lib --target wasm32-unknown-unknown --target-dir target/simd
baseline=target/wasm-pkg/wasm32-unknown-unknown/release/rotations.wasm
simd=target/simd/wasm32-unknown-unknown/release/rotations.wasm
version=$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)

rm -rf pkg target/glue target/glue-baseline
# --omit-default-module-path: the glue's own fallback `new URL('rotations_bg.wasm',
# import.meta.url)` would name a file the package does not ship (it ships the .gz,
# and the entries always pass the bytes), which bundlers then fail to resolve.
wasm-bindgen --target web --omit-default-module-path --out-dir target/glue --out-name rotations "$simd"
wasm-bindgen --target web --omit-default-module-path --out-dir target/glue-baseline --out-name rotations "$baseline"
if ! cmp -s target/glue/rotations.js target/glue-baseline/rotations.js; then
  echo "build-pkg: the SIMD and baseline builds need different JS glue; cannot ship both" >&2
  exit 1
fi
mkdir -p pkg/dist
# -Oz: 1.8 KB (0.26 KB gzipped) smaller than -O3 and the same batch speed
# (measured: every WasmArray column within 2%).
node_modules/.bin/wasm-opt -Oz target/glue/rotations_bg.wasm -o target/glue/rotations_opt.wasm
node_modules/.bin/wasm-opt -Oz target/glue-baseline/rotations_bg.wasm -o target/glue/rotations_nosimd_opt.wasm
# Shipped gzip-compressed (257 KB of SIMD wasm is over webpack's 244 KiB asset hint).
node scripts/gzip-wasm.mjs target/glue/rotations_opt.wasm pkg/dist/rotations_bg.wasm.gz
node scripts/gzip-wasm.mjs target/glue/rotations_nosimd_opt.wasm pkg/dist/rotations_nosimd_bg.wasm.gz
cp target/glue/rotations.js target/glue/rotations.d.ts pkg/dist/

# The inline entry's copy of the SIMD wasm (the .gz, base64).
node scripts/write-inline-wasm.mjs pkg/dist/rotations_bg.wasm.gz target/glue/rotations_inline

node_modules/.bin/tsc -p js/tsconfig.json
cp target/glue/rotations_inline.js target/glue/rotations_inline.d.ts pkg/dist/
cp README.md LICENSE BENCHMARKS.md pkg/
node scripts/write-package-json.mjs "$version" > pkg/package.json

node scripts/bundle-size.mjs
