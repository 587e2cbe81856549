#!/usr/bin/env bash
# make docs: typedoc HTML of the shipped types (pkg/dist/index.d.ts, the API
# of "rotations" and "rotations/inline" alike) into target/docs, with the
# package's README (pkg/README.md) as its front page. Fails on any typedoc
# warning, on any public item or field without a summary and an @example
# (docs/check-docs.mjs), and on any README link that does not work inside the
# npm package (docs/check-readme-links.mjs).
#
# typedoc 0.28 needs typescript <= 6.0 while the workspace compiles with
# typescript 7, so typedoc has its own folder, docs/, with its own lock file
# (typedoc and typescript pinned exactly), installed here when missing or stale.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f pkg/package.json ] || scripts/build-pkg.sh

if [ ! -x docs/node_modules/.bin/typedoc ] || [ docs/package-lock.json -nt docs/node_modules/.package-lock.json ]; then
  echo "docs: installing typedoc (npm ci in docs/)"
  (cd docs && npm ci --no-audit --no-fund)
fi

rm -rf target/docs target/typedoc.json
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
(cd docs && node_modules/.bin/typedoc --options typedoc.json --logLevel Warn) >"$log" 2>&1 || status=$?
cat "$log"
# Each warning and error once (typedoc's closing "Found N errors and M warnings" line aside).
warnings=$(grep -v 'Found [0-9]* errors\? and' "$log" | grep -c '\[warning\]' || true)
errors=$(grep -v 'Found [0-9]* errors\? and' "$log" | grep -c '\[error\]' || true)
if [ "$status" -ne 0 ] || [ "$warnings" -ne 0 ] || [ "$errors" -ne 0 ]; then
  echo "docs: typedoc failed (exit $status, $warnings warnings, $errors errors); warnings count as failures" >&2
  exit 1
fi
[ -f target/docs/index.html ] && [ -f target/typedoc.json ] || { echo "docs: typedoc wrote no target/docs/index.html" >&2; exit 1; }
node docs/check-docs.mjs target/typedoc.json pkg
node docs/check-readme-links.mjs pkg
echo "docs: target/docs/index.html ($(docs/node_modules/.bin/typedoc --version | grep -m1 TypeDoc), 0 warnings)"
