// Post-processes the JS glue that wasm-bindgen (=0.2.130, pinned) writes, so
// that misuse of a class instance throws the library's errors instead of a
// plain `Error`:
//   - a non-instance passed where a Rotation is expected: `TypeError`
//     "compose: other must be a Rotation, got an object";
//   - a freed instance (as `this` or as an argument): `TypeError`
//     "toQuaternion: this Rotation was freed; ...";
//   - free() twice is a no-op;
//   - the wasm file loaded by default is the SIMD build where the engine
//     supports WebAssembly SIMD, the baseline build (rotations_nosimd_bg.wasm)
//     elsewhere.
// No math here, only argument checks. The script fails loudly if the glue
// does not look as expected, so a wasm-bindgen upgrade cannot skip it silently.
//
// usage: node scripts/patch-glue.mjs path/to/rotations.js
import { readFileSync, writeFileSync } from "node:fs";

const path = process.argv[2];
if (!path) {
  console.error("usage: node scripts/patch-glue.mjs <glue.js>");
  process.exit(2);
}
const source = readFileSync(path, "utf8");

const ASSERT_ORIGINAL = `function _assertClass(instance, klass) {
    if (!(instance instanceof klass)) {
        throw new Error(\`expected instance of \${klass.name}\`);
    }
}`;
const ASSERT_PATCHED = `function _describe(value) {
    if (value === null) return "null";
    if (Array.isArray(value)) return \`an array of \${value.length}\`;
    const type = typeof value;
    if (type === "object") {
        const name = value.constructor && value.constructor.name;
        return name && name !== "Object" ? \`a \${name}\` : "an object";
    }
    if (type === "undefined") return "undefined";
    return type === "number" ? \`the number \${value}\` : \`a \${type}\`;
}

function _typeError(message, code) {
    const error = new TypeError(message);
    error.code = code;
    return error;
}

function _assertClass(instance, klass, method, argument) {
    if (!(instance instanceof klass)) {
        throw _typeError(\`\${method}: \${argument} must be a \${klass.name}, got \${_describe(instance)}\`, "wrong-type");
    }
    if (!instance.__wbg_ptr) {
        throw _typeError(\`\${method}: \${argument} was freed; use a \${klass.name} only before calling free()\`, "freed");
    }
}

function _assertThis(self, klass, method) {
    if (!(self instanceof klass)) {
        throw _typeError(\`\${method}: called on \${_describe(self)}, not on a \${klass.name}\`, "wrong-type");
    }
    if (!self.__wbg_ptr) {
        throw _typeError(\`\${method}: this \${klass.name} was freed; use it only before calling free()\`, "freed");
    }
}`;

if (!source.includes(ASSERT_ORIGINAL)) {
  throw new Error(`${path}: _assertClass is not the one this script patches (wasm-bindgen changed?)`);
}

const lines = source.replace(ASSERT_ORIGINAL, ASSERT_PATCHED).split("\n");
const out = [];
let className = null;
let hasConstructor = false;
let method = null;
let patchedAsserts = 0;
let patchedMethods = 0;
for (const line of lines) {
  const classMatch = line.match(/^export class (\w+) \{$/);
  if (classMatch) {
    className = classMatch[1];
    hasConstructor = source.includes(`export class ${className} {`) &&
      new RegExp(`export class ${className} \\{[\\s\\S]*?\\n    constructor\\(`).test(
        source.slice(source.indexOf(`export class ${className} {`), source.indexOf("\n}\n", source.indexOf(`export class ${className} {`))),
      );
  }
  if (line === "}") className = null;
  const methodMatch = line.match(/^    (static )?(get )?(\w+)\(.*\) \{$/);
  const functionMatch = line.match(/^export function (\w+)\(.*\) \{$/);
  if (methodMatch) method = methodMatch[3];
  if (functionMatch) method = functionMatch[1];

  const call = line.match(/^(\s+)_assertClass\((\w+), (\w+)\);$/);
  if (call) {
    const where = className && method === "constructor" ? className : (className === "Rotation" || !className ? method : `${className}.${method}`);
    out.push(`${call[1]}_assertClass(${call[2]}, ${call[3]}, ${JSON.stringify(where)}, ${JSON.stringify(call[2])});`);
    patchedAsserts += 1;
    continue;
  }
  out.push(line);
  if (classMatch && !hasConstructor) {
    // No public constructor: `new Rotation()` would make an object with no
    // wasm behind it. Instances come from the library (Object.create).
    out.push(`    constructor() {`);
    out.push(`        throw _typeError(${JSON.stringify(`${className}: there is no constructor; make one with ${className}.identity() or a ${className}.from… function`)}, "wrong-type");`);
    out.push(`    }`);
  }
  if (className && methodMatch && !methodMatch[1]) {
    const name = methodMatch[3];
    if (name === "free") {
      // free() on a freed object is a no-op; on anything else, an error.
      const label = className === "Rotation" ? "free" : `${className}.free`;
      out.push(`        if (!(this instanceof ${className})) throw _typeError(${JSON.stringify(`${label}: called on something that is not a ${className}`)}, "wrong-type");`);
      out.push(`        if (!this.__wbg_ptr) return;`);
      patchedMethods += 1;
    } else if (name !== "constructor" && !name.startsWith("__")) {
      const label = className === "Rotation" ? name : `${className}.${name}`;
      out.push(`        _assertThis(this, ${className}, ${JSON.stringify(label)});`);
      patchedMethods += 1;
    }
  }
}
if (patchedAsserts === 0 || patchedMethods === 0) {
  throw new Error(`${path}: nothing patched (asserts ${patchedAsserts}, methods ${patchedMethods})`);
}
// Default wasm file: SIMD where supported.
const SIMD_CHOICE = `// The smallest module using a SIMD instruction: valid only where
// WebAssembly SIMD is supported.
function _wasmFile() {
    const probe = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 8, 1, 6, 0, 65, 0, 253, 15, 11]);
    return WebAssembly.validate(probe) ? 'rotations_bg.wasm' : 'rotations_nosimd_bg.wasm';
}
`;
let text = out.join("\n");
const defaultUrl = "new URL('rotations_bg.wasm', import.meta.url)";
const occurrences = text.split(defaultUrl).length - 1;
if (occurrences !== 1) {
  throw new Error(`${path}: expected one default wasm URL, found ${occurrences}`);
}
text = text.replace(defaultUrl, "new URL(_wasmFile(), import.meta.url)");
text = text.replace(ASSERT_PATCHED, SIMD_CHOICE + "\n" + ASSERT_PATCHED);
writeFileSync(path, text);
console.log(`patched ${path}: ${patchedAsserts} class checks, ${patchedMethods} methods`);
