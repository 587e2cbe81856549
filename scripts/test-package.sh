#!/usr/bin/env bash
# The packed-package test: `npm pack` the built pkg/, install the tarball into
# a fresh temporary folder, run tests/package/check.mjs there with Node (ESM,
# `import ... from "rotations"`), and type-check tests/package/usage.ts against
# the shipped .d.ts with tsc (Node and bundler module resolution).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
[ -f pkg/package.json ] || scripts/build-pkg.sh
scripts/setup.sh node

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tarball=$(cd pkg && npm pack --silent --pack-destination "$work")
echo "packed $tarball ($(stat -c %s "$work/$tarball") bytes)"
cd "$work"
printf '{ "name": "rotations-package-test", "private": true, "type": "module" }\n' > package.json
npm install --no-audit --no-fund --silent "./$tarball"
cp "$root"/tests/package/check.mjs "$root"/tests/package/usage.ts "$root"/tests/package/tsconfig.*.json .
node --test check.mjs
"$root/node_modules/.bin/tsc" -p tsconfig.node.json
"$root/node_modules/.bin/tsc" -p tsconfig.bundler.json
echo "package test: node ESM import and tsc (node, bundler) passed"
