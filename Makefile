# rotations: the two commands of the quick start are `make playground` and `make test`.
# Every target installs what it needs first (scripts/setup.sh, idempotent).

SHELL := /bin/bash
export PATH := $(HOME)/.cargo/bin:$(PATH)

.PHONY: test test-native test-wasm test-js test-package test-apps test-docs docs pkg setup playground www-pkg \
	test-browser bench test-fuzz test-js-fuzz test-soak

## make test: every test layer (see README, "Tests").
test: test-native test-wasm test-js test-package test-apps test-docs test-browser test-fuzz test-js-fuzz test-soak

setup:
	scripts/setup.sh all

## Native cargo tests: unit, worked examples, properties, accuracy fixture, bad input, doc tests.
test-native:
	cargo test --release

## wasm-bindgen tests (tests/js_*.rs) in headless Node: the wasm export surface (src/ffi) as JS calls it.
## The runner writes CommonJS glue to TMPDIR: a folder of its own whose package.json says so, so
## that no package.json with "type": "module" above the system temp folder can break it.
test-wasm:
	scripts/setup.sh rust
	mkdir -p target/wasm-test-tmp
	echo '{ "type": "commonjs" }' > target/wasm-test-tmp/package.json
	TMPDIR=$(CURDIR)/target/wasm-test-tmp CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
		cargo test --target wasm32-unknown-unknown --test 'js_*'

## The npm package in pkg/: the wasm (SIMD and baseline), wasm-bindgen's glue, the TypeScript API compiled.
pkg:
	scripts/build-pkg.sh

## The JS API in Node (tests/node/api/*.test.mjs, one file per module of js/src), against pkg/dist.
test-js: pkg
	node --test tests/node/api/*.test.mjs

## npm pack the package, install the tarball in a fresh folder, import and require it from Node,
## tsc --strict a usage file (must compile) and a file of mistakes (must fail with those errors).
test-package: pkg
	scripts/test-package.sh

## Client apps built from the packed tarball with the README's code (Vite build and dev server,
## webpack 5, Rollup, esbuild, the inline entry, a script-tag page), each opened in Chromium.
test-apps: pkg
	scripts/setup.sh browser
	scripts/test-apps.sh

## typedoc HTML of the shipped types in target/docs; warnings fail it.
docs: pkg
	scripts/docs.sh

test-docs: docs

## The playground's copy of the browser build (www/pkg/, gitignored): the page imports only this.
www-pkg: pkg
	rm -rf www/pkg
	mkdir -p www/pkg
	cp -R pkg/dist/. www/pkg/

## make playground: build the package and serve www/ on http://127.0.0.1:8080 (Ctrl-C stops it).
playground: www-pkg
	node scripts/serve.mjs www --port 8080 --host 127.0.0.1

## The playground end to end in headless Chromium (playwright-core), plus the link codec and the
## static server; the tests start and stop their own server on a free port. Screenshots: test-output/.
test-browser: www-pkg
	scripts/setup.sh node
	scripts/setup.sh browser
	scripts/setup.sh python
	node --test --test-concurrency=1 www/tests/*.test.mjs

## make bench: accuracy (mpmath truth) and speed (Node and native) against scipy, three.js,
## gl-matrix, glam and nalgebra in one run; writes BENCHMARKS.md and README's Benchmarks section.
bench: pkg
	bench/run.sh

## cargo-fuzz (libFuzzer) smoke run of every fuzz/ target from its committed corpus, FUZZ_SECONDS
## (12) each; prints executions and coverage. Stable Rust with RUSTC_BOOTSTRAP=1 (scripts/fuzz.sh).
test-fuzz:
	scripts/fuzz.sh

## The JS fuzzer: every export of the package's Node entry (discovered, not listed) called with
## seeded random values of every JS type, 300,000 calls (ROTATIONS_FUZZ_CALLS, ROTATIONS_FUZZ_SEED).
test-js-fuzz: pkg
	node --test tests/node/fuzz.test.mjs
	node --expose-gc --test tests/node/hostile-input.test.mjs

## Memory soak: 1,000,000 Rotations with no free(), 1,000,000 batch calls, WasmArrays and keyframe
## tracks dropped for the collector; the wasm memory after the second half of each must equal the first.
test-soak: pkg
	node --expose-gc --test tests/node/soak.test.mjs
