#!/usr/bin/env bash
# Idempotent set-up of everything the build and the tests need. Each step
# checks first and installs only what is missing, so running it again is cheap.
#
#   scripts/setup.sh rust      the wasm32 target and wasm-bindgen-cli (matching Cargo.toml)
#   scripts/setup.sh node      the npm dev tools of package.json (npm ci)
#   scripts/setup.sh browser   Debian's chromium for the browser tests
#   scripts/setup.sh fuzz      cargo-fuzz (libFuzzer driver) for scripts/fuzz.sh
#   scripts/setup.sh python    the Python venv bench/.venv with bench/requirements.txt
#                              (mpmath, numpy, scipy: the benchmark's peers, and the
#                              browser tests' checks of the numpy and scipy snippets)
#   scripts/setup.sh all       all of the above (the default)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

# The CLI must match the wasm-bindgen crate exactly; read the pin from Cargo.toml.
WASM_BINDGEN_VERSION=$(sed -n 's/^wasm-bindgen = "=\([0-9.]*\)"/\1/p' Cargo.toml)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

setup_rust() {
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    echo "setup: adding the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown
  fi
  if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $WASM_BINDGEN_VERSION"; then
    echo "setup: installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (a few minutes, once)"
    cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --no-default-features --force
  fi
}

setup_node() {
  # Reinstall when node_modules is missing or older than the lock file.
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    echo "setup: installing npm dev tools (npm ci)"
    npm ci --no-audit --no-fund
  fi
}

setup_browser() {
  if [ ! -x /usr/bin/chromium ]; then
    echo "setup: installing Debian's chromium"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  fi
}

setup_python() {
  local venv=bench/.venv
  if [ ! -x "$venv/bin/python" ]; then
    echo "setup: creating the Python venv $venv"
    if ! python3 -m venv "$venv" 2>/dev/null; then
      # Debian's python3 keeps venv in a separate package.
      rm -rf "$venv"
      as_root apt-get update -qq
      as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
      python3 -m venv "$venv"
    fi
  fi
  # Reinstall when the requirements changed since the last install.
  local stamp="$venv/.requirements.installed"
  if ! cmp -s bench/requirements.txt "$stamp"; then
    echo "setup: installing bench/requirements.txt into $venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r bench/requirements.txt
    cp bench/requirements.txt "$stamp"
  fi
}

# cargo-fuzz, pinned; it runs on stable Rust with RUSTC_BOOTSTRAP=1 (scripts/fuzz.sh).
CARGO_FUZZ_VERSION=0.13.2

setup_fuzz() {
  if ! cargo fuzz --version 2>/dev/null | grep -qx "cargo-fuzz $CARGO_FUZZ_VERSION"; then
    echo "setup: installing cargo-fuzz $CARGO_FUZZ_VERSION (a minute, once)"
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked --force
  fi
}

case "${1:-all}" in
  rust) setup_rust ;;
  node) setup_node ;;
  browser) setup_browser ;;
  fuzz) setup_fuzz ;;
  python) setup_python ;;
  all) setup_rust; setup_node; setup_browser; setup_fuzz; setup_python ;;
  *) echo "usage: $0 [rust|node|browser|fuzz|python|all]" >&2; exit 2 ;;
esac
