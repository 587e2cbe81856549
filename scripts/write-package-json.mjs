// Prints pkg/package.json for the given version.
// usage: node scripts/write-package-json.mjs 0.1.0
const version = process.argv[2];
if (!version) {
  console.error("usage: node scripts/write-package-json.mjs <version>");
  process.exit(2);
}
const pkg = {
  name: "rotations",
  version,
  description:
    "3D rotations done exactly (WebAssembly): SO(3) matrices, all 24 Euler sequences, axis-angle, rotation vectors, quaternions, slerp, gimbal lock",
  license: "MIT",
  type: "module",
  main: "./dist/node.js",
  module: "./dist/index.js",
  types: "./dist/index.d.ts",
  exports: {
    ".": {
      types: "./dist/index.d.ts",
      node: "./dist/node.js",
      default: "./dist/index.js",
    },
    "./inline": {
      types: "./dist/inline.d.ts",
      default: "./dist/inline.js",
    },
    "./rotations_bg.wasm.gz": "./dist/rotations_bg.wasm.gz",
    "./rotations_nosimd_bg.wasm.gz": "./dist/rotations_nosimd_bg.wasm.gz",
    "./package.json": "./package.json",
  },
  files: ["dist/", "README.md", "BENCHMARKS.md", "LICENSE"],
  sideEffects: ["./dist/index.js", "./dist/node.js", "./dist/inline.js"],
  keywords: ["rotation", "quaternion", "euler", "euler-angles", "so3", "slerp", "gimbal-lock", "wasm", "3d", "three"],
  // require() of an ES module: Node 20.19 and 22.12 on.
  engines: { node: "^20.19.0 || >=22.12.0" },
};
console.log(JSON.stringify(pkg, null, 2));
