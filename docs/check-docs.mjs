// Every public item of the typedoc model (target/typedoc.json, written by
// scripts/docs.sh from the shipped .d.ts) has a summary and an @example:
// classes, constructors, methods (free and [Symbol.dispose] included),
// accessors, functions, interfaces, type aliases and every field of an object
// type (Quaternion, AxisAngle, Euler, the options, …), each overload
// signature separately. Then every example is compiled against the built
// package with the workspace's pinned tsc (--strict) and run in Node, each in
// its own function: an example that does not compile or throws fails.
// usage: node docs/check-docs.mjs target/typedoc.json pkg
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const KIND = {
  Project: 1, Module: 2, Variable: 32, Function: 64, Class: 128, Interface: 256, Constructor: 512,
  Property: 1024, Method: 2048, CallSignature: 4096, ConstructorSignature: 16384, Accessor: 262144,
  GetSignature: 524288, SetSignature: 1048576, TypeAlias: 2097152, Reference: 4194304,
};
const kindName = Object.fromEntries(Object.entries(KIND).map(([name, value]) => [value, name]));

const modelPath = resolve(process.argv[2] ?? "target/typedoc.json");
const pkg = resolve(process.argv[3] ?? "pkg");
const workspace = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const project = JSON.parse(readFileSync(modelPath, "utf8"));
const missing = [];
const checked = new Map();
const examples = []; // [where, code]

const text = (parts) => (parts ?? []).map((part) => part.text).join("").trim();

function check(what, comment) {
  checked.set(what, (checked.get(what) ?? 0) + 1);
  const problems = [];
  if (!comment || text(comment.summary) === "") problems.push("no summary");
  const example = comment?.blockTags?.find((tag) => tag.tag === "@example");
  if (!example || text(example.content) === "") problems.push("no @example");
  if (problems.length > 0) missing.push(`${what}: ${problems.join(", ")}`);
  for (const tag of comment?.blockTags ?? []) {
    if (tag.tag === "@example") examples.push([what, text(tag.content).replace(/^```\w*\n?/, "").replace(/\n?```$/, "")]);
  }
}

// The fields of object types anywhere in a type (unions, intersections, arrays, …).
function fieldsOfType(type, path) {
  if (!type || typeof type !== "object") return;
  if (type.type === "reflection") {
    for (const child of type.declaration.children ?? []) visit(child, path);
    return;
  }
  for (const inner of [...(type.types ?? []), type.elementType, type.target, type.checkType, type.trueType, type.falseType]) {
    if (inner && typeof inner === "object") fieldsOfType(inner, path);
  }
}

function visit(reflection, path) {
  const name = path ? `${path}.${reflection.name}` : reflection.name;
  const kind = kindName[reflection.kind] ?? String(reflection.kind);
  switch (reflection.kind) {
    case KIND.Reference: // `export { init as default }`: documented where it points
      return;
    case KIND.Function:
    case KIND.Method:
    case KIND.Constructor:
      reflection.signatures.forEach((signature, i) => {
        check(`${kind} ${name}${reflection.signatures.length > 1 ? ` (signature ${i + 1})` : ""}`, signature.comment);
        // Inline object types of the parameters (options) and of the result.
        for (const parameter of signature.parameters ?? []) fieldsOfType(parameter.type, `${name}(${parameter.name})`);
        fieldsOfType(signature.type, `${name}()`);
      });
      return;
    case KIND.Accessor:
      for (const signature of [reflection.getSignature, reflection.setSignature]) {
        if (signature) check(`${kind} ${name}`, signature.comment ?? reflection.comment);
      }
      return;
    default:
      check(`${kind} ${name}`, reflection.comment);
  }
  for (const child of reflection.children ?? []) visit(child, name);
  fieldsOfType(reflection.type, name);
}

for (const child of project.children ?? []) visit(child, "");

const total = [...checked.values()].reduce((a, b) => a + b, 0);
if (total < 100) {
  console.error(`check-docs: only ${total} items found in the typedoc model: the walk no longer matches it`);
  process.exit(1);
}
for (const required of ["Method Rotation.free", "Method Rotation.[dispose]", "Property Quaternion.w", "Property AxisAngle.axis", "Property Euler.gimbalLock"]) {
  if (!checked.has(required)) {
    console.error(`check-docs: ${required} is not in the typedoc model`);
    process.exit(1);
  }
}
if (missing.length > 0) {
  console.error(`check-docs: ${missing.length} of ${total} public items lack a summary or an @example:\n  ${missing.join("\n  ")}`);
  process.exit(1);
}
console.log(`check-docs: all ${total} public items (${checked.size} names) have a summary and an @example`);

// The examples, each in its own function of one TypeScript file, importing
// every public name from the package (a node_modules link to pkg/).
const dir = join(workspace, "target", "examples");
rmSync(dir, { recursive: true, force: true });
mkdirSync(join(dir, "node_modules"), { recursive: true });
symlinkSync(pkg, join(dir, "node_modules", "rotations"), "dir");
writeFileSync(join(dir, "package.json"), '{ "private": true, "type": "module" }\n');
const names = (project.children ?? []).map((child) => child.name).filter((name) => name !== "default" && name !== "init");
let source = `// Generated by docs/check-docs.mjs from the @example blocks of the shipped types.\n`;
source += `import init, { ${names.join(", ")} } from "rotations";\nvoid init;\n`;
source += `export const examples: [string, () => unknown][] = [];\n`;
examples.forEach(([where, code]) => {
  // An example's own `import … from "rotations"` line is the one above.
  const body = code.split("\n").filter((line) => !/^import .* from "rotations";$/.test(line.trim())).join("\n");
  source += `examples.push([${JSON.stringify(where)}, async () => {\n${body}\n}]);\n`;
});
writeFileSync(join(dir, "examples.ts"), source);
writeFileSync(join(dir, "tsconfig.json"), JSON.stringify({
  compilerOptions: { target: "ES2022", module: "NodeNext", moduleResolution: "NodeNext", strict: true, skipLibCheck: false, types: [], outDir: "." },
  files: ["examples.ts"],
}, null, 2));
const tsc = join(workspace, "node_modules", ".bin", "tsc");
try {
  execFileSync(tsc, ["-p", dir, "--pretty", "false"], { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
} catch (error) {
  console.error(`check-docs: the examples do not compile (${join(dir, "examples.ts")}):\n${error.stdout}${error.stderr}`);
  process.exit(1);
}
const failed = [];
const { examples: compiled } = await import(pathToFileURL(join(dir, "examples.js")).href);
for (const [where, run] of compiled) {
  try {
    await run();
  } catch (error) {
    failed.push(`${where}: ${error?.name}: ${error?.message}`);
  }
}
if (failed.length > 0) {
  console.error(`check-docs: ${failed.length} of ${compiled.length} examples throw:\n  ${failed.join("\n  ")}`);
  process.exit(1);
}
console.log(`check-docs: all ${compiled.length} examples compile under tsc --strict and run`);
