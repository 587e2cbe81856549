// Prints pkg/package.json for the given version.
// usage: node scripts/write-package-json.mjs 0.1.0
const version = process.argv[2];
if (!version) {
  console.error("usage: node scripts/write-package-json.mjs <version>");
  process.exit(2);
}
const browser = { types: "./web/rotations.d.ts", default: "./web/rotations.js" };
const pkg = {
  name: "rotations",
  version,
  description:
    "3D rotations done exactly (WebAssembly): SO(3) matrices, all 24 Euler sequences, axis-angle, rotation vectors, quaternions, slerp, gimbal lock",
  license: "MIT",
  type: "module",
  main: "./node/index.js",
  module: "./web/rotations.js",
  browser: "./web/rotations.js",
  types: "./web/rotations.d.ts",
  exports: {
    ".": {
      node: { types: "./node/index.d.ts", default: "./node/index.js" },
      browser,
      default: browser,
    },
    "./rotations_bg.wasm": "./web/rotations_bg.wasm",
    "./rotations_nosimd_bg.wasm": "./web/rotations_nosimd_bg.wasm",
    "./package.json": "./package.json",
  },
  files: ["web/", "node/", "README.md", "LICENSE"],
  sideEffects: false,
  keywords: ["rotation", "quaternion", "euler", "euler-angles", "so3", "slerp", "gimbal-lock", "wasm", "3d"],
  engines: { node: ">=18" },
};
console.log(JSON.stringify(pkg, null, 2));
