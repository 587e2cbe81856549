// The shipped types under `tsc --strict`, in the folder where the packed
// tarball is installed (scripts/test-package.sh): usage.ts compiles with Node
// and bundler resolution; mistakes.ts fails with exactly the errors its
// markers name; the .d.ts a user's program loads declare no `any` and do not
// reach the raw wasm exports (wasm-bindgen's glue, InitOutput).
// ROTATIONS_TSC is the pinned tsc of the workspace.
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { basename, dirname, join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const tscPath = process.env.ROTATIONS_TSC;

function tsc(...args) {
  assert.ok(tscPath, "ROTATIONS_TSC must name the workspace's tsc");
  const run = spawnSync(tscPath, ["--pretty", "false", ...args], { cwd: here, encoding: "utf8" });
  assert.equal(run.error, undefined);
  return { status: run.status, output: run.stdout + run.stderr };
}

/** tsc's diagnostics, one per error with its continuation lines: { file, line, code, message }. */
function diagnostics(output) {
  const found = [];
  for (const line of output.split("\n")) {
    const head = line.match(/^(.+?)\((\d+),(\d+)\): error (TS\d+): (.*)$/);
    if (head) found.push({ file: head[1], line: Number(head[2]), code: head[4], message: head[5] });
    else if (line.startsWith(" ") && found.length > 0) found[found.length - 1].message += "\n" + line.trim();
    else if (line.trim() !== "") found.push({ file: "", line: 0, code: "", message: line });
  }
  return found;
}

for (const resolution of ["node", "bundler"]) {
  test(`usage.ts and using.ts compile under --strict (${resolution} resolution)`, () => {
    const { status, output } = tsc("-p", `tsconfig.${resolution}.json`);
    assert.equal(output, "");
    assert.equal(status, 0);
  });

  test(`mistakes.ts fails with exactly the errors its markers name (${resolution} resolution)`, () => {
    const source = readFileSync(join(here, "mistakes.ts"), "utf8").split("\n");
    const expected = [];
    source.forEach((text, i) => {
      const marker = text.match(/\/\/ error (TS\d+): (.*)$/);
      if (marker) expected.push({ line: i + 1, code: marker[1], part: marker[2].trim() });
    });
    assert.ok(expected.length >= 25, `only ${expected.length} markers`);
    const { status, output } = tsc("-p", `tsconfig.mistakes.${resolution}.json`);
    assert.notEqual(status, 0, "mistakes.ts compiled");
    const actual = diagnostics(output);
    const unexpected = actual.filter((d) => d.file !== "mistakes.ts" || !expected.some((e) => e.line === d.line && e.code === d.code));
    assert.deepEqual(unexpected, [], "tsc reported errors no marker names");
    for (const e of expected) {
      const hits = actual.filter((d) => d.line === e.line && d.code === e.code);
      assert.equal(hits.length, 1, `line ${e.line}: expected one ${e.code} (${e.part}), got ${JSON.stringify(actual.filter((d) => d.line === e.line))}`);
      assert.ok(hits[0].message.includes(e.part), `line ${e.line}: ${e.code} says "${hits[0].message}", expected it to include "${e.part}"`);
    }
  });
}

test("the public declarations (from index.d.ts and inline.d.ts) declare no `any` and do not reach the raw wasm exports", () => {
  const { status, output } = tsc("-p", "tsconfig.public.json", "--listFilesOnly");
  assert.equal(status, 0, output);
  const files = output.split("\n").map((line) => line.trim()).filter((line) => line !== "");
  const root = resolve(here, "node_modules", "rotations");
  const ours = files.map((file) => resolve(here, file)).filter((file) => file.startsWith(root + "/"));
  const names = ours.map((file) => relative(root, file)).sort();
  // The entry points and the API's modules are there...
  for (const name of ["dist/index.d.ts", "dist/inline.d.ts", "dist/api.d.ts", "dist/rotation.d.ts", "dist/types.d.ts", "dist/batch.d.ts", "dist/wasm-array.d.ts", "dist/keyframes.d.ts"]) {
    assert.ok(names.includes(name), `${name} is not loaded: ${names.join(", ")}`);
  }
  // ...and wasm-bindgen's glue, the module that holds its exports and the loader are not.
  for (const name of ["dist/rotations.d.ts", "dist/wasm.d.ts", "dist/load.d.ts", "dist/rotations_inline.d.ts"]) {
    assert.ok(!names.includes(name), `${name} is reachable from the public types`);
  }
  for (const file of ours) {
    const code = readFileSync(file, "utf8")
      .replace(/\/\*[\s\S]*?\*\//g, "") // doc comments
      .replace(/\/\/.*$/gm, "") // line comments and /// directives
      .replace(/"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*'/g, '""'); // string literal types, import paths
    assert.doesNotMatch(code, /\bany\b/, `${basename(file)} declares \`any\``);
    assert.doesNotMatch(code, /InitOutput|InitInput|SyncInitInput|__wbg|wasm_bindgen/, `${basename(file)} names wasm-bindgen's types`);
  }
});
