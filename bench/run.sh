#!/usr/bin/env bash
# `make bench` after `make pkg`: accuracy and speed side by side, one run, then
# BENCHMARKS.md, the Benchmarks section of README.md and a short summary.
#
#   bench/run.sh                       the full run (what `make bench` does)
#   BENCH_SIZES=10000 BENCH_REPS_SMALL=5 bench/run.sh     a quicker look while developing
#
# Environment: BENCH_SIZES (default 10000,1000000), BENCH_REPS_SMALL (reps at
# N <= 100,000, default 11), BENCH_REPS_LARGE (default 7), BENCH_NO_README=1 to
# leave README.md alone. Intermediate results go to bench/out/ (not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
started=$(date +%s)
[ -f pkg/dist/node.js ] || { echo "bench: pkg/ is not built; run make bench (or make pkg) first" >&2; exit 1; }

bench/setup.sh

out=bench/out
py=bench/.venv/bin/python
native=bench/native/target/release/rotations-bench-native
sizes=${BENCH_SIZES:-10000,1000000}
reps_small=${BENCH_REPS_SMALL:-11}
reps_large=${BENCH_REPS_LARGE:-7}
mkdir -p "$out"
rm -f "$out"/*.json

step() { echo; echo "== bench: $* =="; }

step "accuracy: cases with exact answers (mpmath)"
"$py" bench/accuracy/generate.py --output "$out/cases.json"
step "accuracy: the libraries' outputs"
node bench/accuracy/peers.mjs "$out/cases.json" "$out"
"$py" bench/accuracy/peer_scipy.py "$out/cases.json" "$out"
"$native" accuracy "$out/cases.json" "$out"
step "accuracy: errors against the truth (mpmath)"
"$py" bench/accuracy/evaluate.py "$out"

step "speed in Node (N = $sizes)"
node bench/speed/node.mjs "$out/speed-node.json" --sizes "$sizes" --reps-small "$reps_small" --reps-large "$reps_large"
step "the object API against three.js, per call (one process)"
node bench/speed/objects.mjs "$out/speed-objects.json"
step "what a browser downloads"
node bench/size.mjs "$out/sizes.json"
step "speed natively (N = $sizes)"
"$native" speed "$out/speed-native.json" --sizes "$sizes" --reps-small "$reps_small" --reps-large "$reps_large"

step "report"
readme_flag=()
[ "${BENCH_NO_README:-}" = 1 ] && readme_flag=(--no-readme)
"$py" bench/report.py --out "$out" --started "$started" "${readme_flag[@]}"
