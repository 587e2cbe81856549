# rotations: the two commands of the quick start are `make playground` and `make test`.
# Every target installs what it needs first (scripts/setup.sh, idempotent).

SHELL := /bin/bash
export PATH := $(HOME)/.cargo/bin:$(PATH)

.PHONY: test test-native test-wasm test-package pkg setup

## make test: every test layer: native Rust, wasm-bindgen tests in Node, the packed npm package
test: test-native test-wasm test-package

setup:
	scripts/setup.sh all

## Native cargo tests: unit, worked examples, properties, accuracy fixture, bad input, doc tests.
test-native:
	cargo test --release

## wasm-bindgen tests (tests/js_*.rs) in headless Node: the JS API as JS sees it.
test-wasm:
	scripts/setup.sh rust
	CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
		cargo test --target wasm32-unknown-unknown --test 'js_*'

## The npm package in pkg/: browser (web) and Node (ESM) builds, .d.ts, package.json.
pkg:
	scripts/build-pkg.sh

## npm pack the package, install the tarball in a fresh folder, import it from Node, tsc the .d.ts.
test-package: pkg
	scripts/test-package.sh
