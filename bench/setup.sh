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

venv=bench/.venv
if [ ! -x "$venv/bin/python" ]; then
  echo "bench setup: creating the Python venv $venv"
  if ! python3 -m venv "$venv" 2>/dev/null; then
    # Debian's python3 keeps venv in a separate package.
    rm -rf "$venv"
    if [ "$(id -u)" -eq 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
    else sudo apt-get update -qq && sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null; fi
    python3 -m venv "$venv"
  fi
fi
# Reinstall when the requirements changed since the last install.
stamp="$venv/.requirements.installed"
if ! cmp -s bench/requirements.txt "$stamp"; then
  echo "bench setup: installing bench/requirements.txt into $venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r bench/requirements.txt
  cp bench/requirements.txt "$stamp"
fi

# cargo decides itself whether anything (the crate's src/ included) changed.
echo "bench setup: cargo build --release (bench/native)"
cargo build --release --quiet --manifest-path bench/native/Cargo.toml
