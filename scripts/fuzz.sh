#!/usr/bin/env bash
# cargo-fuzz (libFuzzer) smoke run of every target in fuzz/: each target
# starts from its committed corpus (fuzz/corpus/<target>/, read only) and
# fuzzes for a bounded time; new inputs go to fuzz/target/smoke-corpus/, so
# the work tree stays clean. Prints the executions and coverage per target and
# fails on the first crash, with the input that caused it.
#
#   scripts/fuzz.sh                 every target, FUZZ_SECONDS (default 12) each
#   scripts/fuzz.sh rotation parse  only these
#   FUZZ_SECONDS=600 scripts/fuzz.sh batch_f64   a longer local run
#   FUZZ_SEED=0 scripts/fuzz.sh                  a random libFuzzer seed (default: a fixed one,
#                                                so a crash in CI recurs on the same commit)
#
# Only stable Rust is installed; cargo-fuzz needs nightly-only rustc flags
# (-Zsanitizer=address, sancov passes), which stable accepts with
# RUSTC_BOOTSTRAP=1. The address sanitizer's runtime ships with stable.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh fuzz
export PATH="$HOME/.cargo/bin:$PATH"
export RUSTC_BOOTSTRAP=1

seconds=${FUZZ_SECONDS:-12}
seed=${FUZZ_SEED:-20261214}
if [ $# -gt 0 ]; then targets=("$@"); else mapfile -t targets < <(cd fuzz && cargo fuzz list); fi

echo "fuzz: building ${targets[*]} (release, debug assertions, address sanitizer)"
(cd fuzz && cargo fuzz build -O -a)

logs=fuzz/target/smoke-logs
rm -rf fuzz/target/smoke-corpus "$logs"
mkdir -p "$logs"
summary=()
for target in "${targets[@]}"; do
  work=fuzz/target/smoke-corpus/$target
  mkdir -p "$work" "fuzz/artifacts/$target" "fuzz/corpus/$target"
  echo "fuzz: $target for ${seconds}s"
  status=0
  (cd fuzz && cargo fuzz run -O -a "$target" "../$work" "corpus/$target" -- \
      -max_total_time="$seconds" -seed="$seed" -max_len=2048 -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="artifacts/$target/") >"$logs/$target.log" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target FAILED (exit $status):"
    grep -E -A4 "panicked at|ERROR: (libFuzzer|AddressSanitizer)|SUMMARY:" "$logs/$target.log" | grep -v '^ *[0-9]*: ' | head -n 30
    artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$logs/$target.log" | tail -n 1)
    if [ -n "$artifact" ]; then
      echo "fuzz: the input (fuzz/${artifact}), as hex:"
      od -An -tx1 -v "fuzz/$artifact" | head -n 20
      echo "fuzz: replay it with: (cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run -O -a $target $artifact)"
    fi
    exit 1
  fi
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$logs/$target.log" | tail -n 1)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/$target.log" | tail -n 1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done_line")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done_line")
  corp=$(sed -n 's/.* corp: \([0-9]*\)\/.*/\1/p' <<<"$done_line")
  speed=$(sed -n 's/.* exec\/s: \([0-9]*\).*/\1/p' <<<"$done_line")
  seeds=$(find "fuzz/corpus/$target" -type f | wc -l)
  summary+=("$(printf '%-12s %10s %8s %8s %6s → %-6s %8s' "$target" "$runs" "$cov" "$ft" "$seeds" "$corp" "$speed")")
done

echo
echo "fuzz: smoke run done (${seconds}s per target, libFuzzer's final stats)"
printf '%-12s %10s %8s %8s %15s %8s\n' target executions "cov" "ft" "corpus" "exec/s"
printf '%s\n' "${summary[@]}"
total=0
for target in "${targets[@]}"; do
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/$target.log" | tail -n 1)
  total=$((total + n))
done
echo "fuzz: ${#targets[@]} targets, $total executions, no crash"
