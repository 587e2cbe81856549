#!/usr/bin/env bash
# Client apps from the packed package (= make test-apps): npm pack pkg/, install
# the tarball next to the bundlers pinned in tests/apps/package.json (in
# target/apps/, installed again only when that lock changes), then
# tests/apps/apps.test.mjs writes each app from README.md's "Using it in a web
# app" section, builds it, serves it and opens it in headless Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
[ -f pkg/package.json ] || scripts/build-pkg.sh
scripts/setup.sh node
scripts/setup.sh browser

work=$root/target/apps
mkdir -p "$work"
if [ ! -d "$work/node_modules" ] || ! cmp -s tests/apps/package.json "$work/package.json" \
    || ! cmp -s tests/apps/package-lock.json "$work/package-lock.json"; then
  echo "test-apps: installing the bundlers (tests/apps/package-lock.json)"
  rm -rf "$work/node_modules"
  cp tests/apps/package.json tests/apps/package-lock.json "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
fi
# Everything but the install is laid anew: the apps, the tarball, Vite's dependency cache.
find "$work" -mindepth 1 -maxdepth 1 ! -name node_modules ! -name package.json ! -name package-lock.json -exec rm -rf {} +
rm -rf "$work/node_modules/.vite" "$work/node_modules/rotations"

tarball=$(cd pkg && npm pack --silent --pack-destination "$work")
echo "test-apps: packed $tarball ($(stat -c %s "$work/$tarball") bytes)"
(cd "$work" && npm install --no-save --no-audit --no-fund --loglevel=error "./$tarball")
if ! cmp -s tests/apps/package-lock.json "$work/package-lock.json"; then
  echo "test-apps: installing the tarball changed the lock" >&2
  exit 1
fi

ROTATIONS_APPS_WORK=$work node --test --test-concurrency=1 tests/apps/apps.test.mjs
