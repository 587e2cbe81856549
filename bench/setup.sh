#!/usr/bin/env bash
# Idempotent set-up of what `make bench` needs beyond scripts/setup.sh (which
# brings the Rust wasm target, wasm-bindgen-cli and the npm dev tools, three.js
# and gl-matrix among them): a Python venv in bench/.venv with
# bench/requirements.txt, and the release build of bench/native (glam,
# nalgebra and the crate itself). Each step only does what is missing or stale.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

scripts/setup.sh node

scripts/setup.sh python

# cargo decides itself whether anything (the crate's src/ included) changed.
echo "bench setup: cargo build --release (bench/native)"
cargo build --release --quiet --manifest-path bench/native/Cargo.toml
