#!/usr/bin/env bash
# The packed-package test: `npm pack` the built pkg/, install the tarball into
# a fresh temporary folder, and there
#   - run tests/package/check.mjs with Node: `import ... from "rotations"` (ESM),
#     `require("rotations")` through createRequire, `import "rotations/inline"`,
#     `using` blocks (using.ts, compiled by the pinned tsc for Node 20);
#   - run tests/package/require.test.cjs: `require("rotations")` from a .cjs file;
#   - run tests/package/types.test.mjs: tsc --strict (the workspace's pinned
#     typescript) on usage.ts with Node and bundler resolution (must compile),
#     on mistakes.ts (must fail with exactly the errors its markers name), and
#     the public .d.ts graph (no `any`, no raw wasm exports reachable).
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
cp "$root"/tests/package/*.mjs "$root"/tests/package/*.cjs "$root"/tests/package/*.ts "$root"/tests/package/tsconfig.*.json .
"$root/node_modules/.bin/tsc" -p tsconfig.using.json
echo "node $(node --version), $("$root/node_modules/.bin/tsc" --version)"
ROTATIONS_TSC="$root/node_modules/.bin/tsc" node --test check.mjs require.test.cjs types.test.mjs
echo "package test: ESM import, require, rotations/inline, using, tsc --strict (usage, mistakes; node and bundler resolution), public types passed"
