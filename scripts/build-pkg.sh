#!/usr/bin/env bash
# Builds the npm package into pkg/: a browser build (wasm-bindgen --target web,
# call `await init()` first) and a Node build (ESM, ready on import), the
# TypeScript declarations, package.json, README and LICENSE.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh rust
scripts/setup.sh node
export PATH="$HOME/.cargo/bin:$PATH"

# Two builds of the same code: one with WebAssembly SIMD (+simd128, every
# current browser and Node >= 16.4) and one without; the glue picks at load
# time. Their JS glue must be identical (checked below).
cargo build --release --lib --target wasm32-unknown-unknown
RUSTFLAGS="${RUSTFLAGS:-} -C target-feature=+simd128" \
  cargo build --release --lib --target wasm32-unknown-unknown --target-dir target/simd
baseline=target/wasm32-unknown-unknown/release/rotations.wasm
simd=target/simd/wasm32-unknown-unknown/release/rotations.wasm
version=$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)

rm -rf pkg target/pkg-baseline
for target in web node; do
  case $target in
    web) flag=web ;;
    node) flag=experimental-nodejs-module ;;
  esac
  wasm-bindgen --target "$flag" --out-dir "pkg/$target" --out-name rotations "$simd"
  wasm-bindgen --target "$flag" --out-dir "target/pkg-baseline/$target" --out-name rotations "$baseline"
  if ! cmp -s "pkg/$target/rotations.js" "target/pkg-baseline/$target/rotations.js"; then
    echo "build-pkg: the SIMD and baseline builds need different JS glue; cannot ship both" >&2
    exit 1
  fi
  node_modules/.bin/wasm-opt -O3 "pkg/$target/rotations_bg.wasm" -o "pkg/$target/rotations_bg.wasm"
  node_modules/.bin/wasm-opt -O3 "target/pkg-baseline/$target/rotations_bg.wasm" -o "pkg/$target/rotations_nosimd_bg.wasm"
  node scripts/patch-glue.mjs "pkg/$target/rotations.js"
  # The classes declare [Symbol.dispose]; make the declarations type-check
  # under any "lib" setting, not only esnext.
  { echo '/// <reference lib="esnext.disposable" />'; cat "pkg/$target/rotations.d.ts"; } > "pkg/$target/rotations.d.ts.new"
  mv "pkg/$target/rotations.d.ts.new" "pkg/$target/rotations.d.ts"
  rm -f "pkg/$target/package.json" "pkg/$target/.gitignore"
done
cp js/node-entry.js pkg/node/index.js
cp js/node-entry.d.ts pkg/node/index.d.ts
cp README.md LICENSE pkg/
node scripts/write-package-json.mjs "$version" > pkg/package.json

raw=$(( $(stat -c %s pkg/web/rotations_bg.wasm) + $(stat -c %s pkg/web/rotations.js) ))
gz=$(( $(gzip -9c pkg/web/rotations_bg.wasm | wc -c) + $(gzip -9c pkg/web/rotations.js | wc -c) ))
gz_nosimd=$(( $(gzip -9c pkg/web/rotations_nosimd_bg.wasm | wc -c) + $(gzip -9c pkg/web/rotations.js | wc -c) ))
echo "pkg/ built: rotations $version; browser wasm (SIMD) + glue: $raw bytes raw, $gz bytes gzipped (without SIMD: $gz_nosimd gzipped)"
