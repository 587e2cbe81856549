# rotations: the two commands of the quick start are `make playground` and `make test`.
# Every target installs what it needs first (scripts/setup.sh, idempotent).

SHELL := /bin/bash
export PATH := $(HOME)/.cargo/bin:$(PATH)

.PHONY: test test-native test-wasm-build setup

## make test: every test layer (native Rust)
test: test-native test-wasm-build

setup:
	scripts/setup.sh all

## Native cargo tests: unit, worked examples, properties, accuracy fixture, bad input, doc tests.
test-native:
	cargo test --release

## The crate builds for wasm32-unknown-unknown.
test-wasm-build:
	scripts/setup.sh rust
	cargo build --release --target wasm32-unknown-unknown
