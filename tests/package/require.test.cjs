// CommonJS: `require("rotations")` from a .cjs file, on every Node version the
// package's `engines` names (^20.19.0 || >=22.12.0: require() of an ES module
// with no top-level await). Node resolves the "node" condition, dist/node.js.
const { test } = require("node:test");
const assert = require("node:assert/strict");

test("require(\"rotations\") works from CommonJS, with no init call", () => {
  const rotations = require("rotations");
  const { Rotation, convert, WasmArray, convertInto } = rotations;
  const r = Rotation.fromEuler("ZYX", [90, 0, 0], { degrees: true });
  const v = r.apply([1, 0, 0]);
  assert.ok(Math.abs(v[0]) < 1e-15 && Math.abs(v[1] - 1) < 1e-15 && Math.abs(v[2]) < 1e-15, `${v}`);
  const q = convert(new Float32Array([90, 0, 0]), "euler-ZYX", "quaternion", { degrees: true }); // 90° about z
  assert.ok(q instanceof Float32Array);
  assert.deepEqual(Array.from(q), Array.from(new Float32Array([0, 0, Math.SQRT1_2, Math.SQRT1_2])));
  const input = WasmArray.from(new Float64Array([0, 0, 0, 1]));
  const output = new WasmArray(9);
  convertInto(input, "quaternion", output, "matrix");
  assert.deepEqual(Array.from(output.array), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.equal(typeof rotations.default, "function");
  assert.equal(rotations.default, rotations.init);
  assert.throws(() => Rotation.fromEuler("ZZY", [0, 0, 0]), { name: "TypeError", code: "unknown-sequence" });
});

test("the engines range is the one require() of ES modules needs", () => {
  const { engines } = require("rotations/package.json");
  assert.equal(engines.node, "^20.19.0 || >=22.12.0");
  const [major, minor] = process.versions.node.split(".").map(Number);
  assert.ok((major === 20 && minor >= 19) || (major === 22 && minor >= 12) || major > 22, `this Node ${process.version} is outside engines`);
});
