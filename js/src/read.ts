// Reading JS arguments: numbers, vectors, quaternions, matrices, typed
// arrays and options objects, with errors that name the argument and say
// what it should have been. No arithmetic on the numbers read: they go to
// the core as they are.
import { clip, isArray, makeError, unreadable, wrongLength, wrongType } from "./errors.js";
import { viewsWasmMemory } from "./wasm.js";

/** Numbers read by the fixed-size readers below, for the caller to pass on. */
export const read = new Float64Array(16);

/** `value[key]`, with a throwing getter or Proxy trap as an "unreadable" error. */
export function property(fn: string, argument: string, value: object, key: PropertyKey): unknown {
  try {
    return (value as Record<PropertyKey, unknown>)[key];
  } catch (exception) {
    throw unreadable(fn, argument, exception);
  }
}

/** A JS number (NaN and ±Infinity included: the core decides about those). */
export function readNumber(fn: string, argument: string, value: unknown): number {
  if (typeof value !== "number") throw wrongType(fn, argument, "a number", value);
  return value;
}

/** True for an array or a typed array of numbers (not BigInt64Array or DataView). */
export function isNumberArray(value: unknown): value is ArrayLike<unknown> {
  return (
    isArray(value) ||
    (ArrayBuffer.isView(value) &&
      !(value instanceof DataView) &&
      !(value instanceof BigInt64Array) &&
      !(value instanceof BigUint64Array))
  );
}

/** True for an object that is not an array, typed array or function. */
export function isPlainObject(value: unknown): value is object {
  return typeof value === "object" && value !== null && !isArray(value) && !ArrayBuffer.isView(value);
}

/** The number of elements of an array or typed array; 0 for a typed array with no bytes (see `readTyped`). */
function countOf(fn: string, argument: string, value: ArrayLike<unknown>, row?: number): number {
  return ArrayBuffer.isView(value) && value.byteLength === 0 ? 0 : lengthOf(fn, argument, value, row);
}

// The readers below name what they read (`matrix[1]`, `quaternion.w`,
// `options.degrees`) only when they throw: a message is built for bad input,
// never on the way of good input.

/** `argument`, or `argument[row]` for one row of a nested argument. */
function nameOf(argument: string, row: number | undefined): string {
  return row === undefined ? argument : `${argument}[${row}]`;
}

/**
 * The `length` of an array or typed array (a Proxy's trap is caught); `row`:
 * the value is that row of `argument`.
 */
export function lengthOf(fn: string, argument: string, value: ArrayLike<unknown>, row?: number): number {
  let length: unknown;
  try {
    length = value.length;
  } catch (exception) {
    throw unreadable(fn, `${nameOf(argument, row)}.length`, exception);
  }
  return typeof length === "number" && Number.isFinite(length) && length >= 0 ? Math.floor(length) : 0;
}

/** Element `i` of an array, named `argument[i]` (or `argument[row][i]`) if reading it throws. */
export function element(fn: string, argument: string, value: ArrayLike<unknown>, i: number, row?: number): unknown {
  try {
    return value[i];
  } catch (exception) {
    throw unreadable(fn, `${nameOf(argument, row)}[${i}]`, exception);
  }
}

/** Field `key` of an object, named `argument.key` if reading it throws. */
export function member(fn: string, argument: string, value: object, key: string): unknown {
  try {
    return (value as Record<string, unknown>)[key];
  } catch (exception) {
    throw unreadable(fn, `${argument}.${key}`, exception);
  }
}

/** Element `i` of an array that must be a number. */
function arrayNumber(fn: string, argument: string, value: ArrayLike<unknown>, i: number, row?: number): number {
  const item = element(fn, argument, value, i, row);
  if (typeof item !== "number") throw wrongType(fn, `${nameOf(argument, row)}[${i}]`, "a number", item);
  return item;
}

/**
 * Exactly `count` numbers of an array or typed array into `read[at…]`; the
 * length is checked before any element is read. `row`: the value is that row
 * of `argument` (named `argument[row]`).
 */
export function readFixed(
  fn: string,
  argument: string,
  expected: string,
  value: unknown,
  count: number,
  at = 0,
  row?: number,
): void {
  if (!isNumberArray(value)) throw wrongType(fn, nameOf(argument, row), expected, value);
  const length = countOf(fn, argument, value, row);
  if (length !== count) throw wrongLength(fn, nameOf(argument, row), count, length);
  if (isArray(value)) {
    for (let i = 0; i < count; i++) read[at + i] = arrayNumber(fn, argument, value, i, row);
  } else {
    for (let i = 0; i < count; i++) read[at + i] = Number((value as ArrayLike<number>)[i]);
  }
}

/** A named numeric field of an object: `quaternion.w` and so on. */
export function field(fn: string, argument: string, object: object, name: string): number {
  const value = member(fn, argument, object, name);
  if (typeof value !== "number") throw wrongType(fn, `${argument}.${name}`, "a number", value);
  return value;
}

const VECTOR_EXPECTED = "an array of 3 numbers or an object {x, y, z}";

/** A vector: 3 numbers, or an object `{x, y, z}` (a three.js `Vector3`), into `read[at…]`. */
export function readVector(fn: string, argument: string, value: unknown, at = 0): void {
  if (isArray(value)) {
    // The common case: three numbers in a plain array (anything else, and a
    // Proxy that throws, is read again below with the full checks).
    let x: unknown, y: unknown, z: unknown;
    try {
      if (value.length === 3) (x = value[0]), (y = value[1]), (z = value[2]);
    } catch {
      x = undefined;
    }
    if (typeof x === "number" && typeof y === "number" && typeof z === "number") {
      read[at] = x;
      read[at + 1] = y;
      read[at + 2] = z;
      return;
    }
  }
  if (isPlainObject(value)) {
    read[at] = field(fn, argument, value, "x");
    read[at + 1] = field(fn, argument, value, "y");
    read[at + 2] = field(fn, argument, value, "z");
    return;
  }
  readFixed(fn, argument, VECTOR_EXPECTED, value, 3, at);
}

/** A JS-owned copy of a view of wasm memory (its buffer may be detached by the next allocation). */
export function detached<T extends Float64Array | Float32Array>(view: T): T {
  return viewsWasmMemory(view) ? (view.slice() as T) : view;
}

/** The numbers of an array or any numeric typed array, as a Float64Array copy. */
export function readNumbers(fn: string, argument: string, expected: string, value: unknown): Float64Array {
  if (!isNumberArray(value)) throw wrongType(fn, argument, expected, value);
  const length = countOf(fn, argument, value);
  if (!isArray(value)) {
    if (length === 0) return new Float64Array(0);
    return value instanceof Float64Array ? value.slice() : Float64Array.from(value as ArrayLike<number>);
  }
  // Element by element: the first element that is not a number ends the
  // read (a huge sparse array fails at once, without being copied).
  const numbers: number[] = [];
  for (let i = 0; i < length; i++) numbers.push(arrayNumber(fn, argument, value, i));
  return Float64Array.from(numbers);
}

/** True when `value` is an array whose first element is an object (rows, `Rotation`s, `[x, y, z]`s). */
export function isArrayOfObjects(fn: string, argument: string, value: unknown): value is unknown[] {
  if (!isArray(value) || lengthOf(fn, argument, value) === 0) return false;
  const first = element(fn, argument, value, 0);
  return typeof first === "object" && first !== null;
}

/** A Float64Array or Float32Array argument (a JS-owned copy if it is a view of wasm memory). */
export function readTyped(fn: string, argument: string, value: unknown): Float64Array | Float32Array {
  // (ArrayBuffer.isView first: `instanceof` throws on a revoked Proxy.)
  if (ArrayBuffer.isView(value) && (value instanceof Float64Array || value instanceof Float32Array)) {
    // No bytes: a view of a detached ArrayBuffer (or out of bounds of a shrunk resizable
    // one). Its length is 0, but Node 20's optimizing compiler (V8 11.3) can read a detached
    // view's old length, and copying from it then throws: a new empty array stands in.
    if (value.byteLength === 0) return value instanceof Float32Array ? new Float32Array(0) : new Float64Array(0);
    // A view of wasm memory is copied now: the next allocation may grow the memory and
    // detach it, and its length (read again after the allocation) would then be 0.
    return detached(value);
  }
  throw wrongType(fn, argument, "a Float64Array or a Float32Array", value);
}

/**
 * A Float64Array or Float32Array argument as it is (a view of wasm memory
 * included: for callers that allocate nothing in wasm memory while they use it).
 */
export function readFloatArray(fn: string, argument: string, value: unknown): Float64Array | Float32Array {
  if (ArrayBuffer.isView(value) && (value instanceof Float64Array || value instanceof Float32Array)) {
    // No bytes (a detached buffer): an empty array stands in, as in `readTyped`.
    if (value.byteLength === 0) return value instanceof Float32Array ? new Float32Array(0) : new Float64Array(0);
    return value;
  }
  throw wrongType(fn, argument, "a Float64Array or a Float32Array", value);
}

/**
 * An options object: `undefined`/`null` (no options) or an object whose keys
 * are all in `known` (typos like `degree` are refused).
 */
export function readOptions(
  fn: string,
  options: unknown,
  known: readonly string[],
  listing: string,
): object | undefined {
  if (options === undefined || options === null) return undefined;
  if (!isPlainObject(options)) {
    throw wrongType(fn, "options", "an object such as { degrees: true }", options);
  }
  let keys: (string | symbol)[];
  try {
    keys = Reflect.ownKeys(options);
  } catch (exception) {
    throw unreadable(fn, "options", exception);
  }
  for (const key of keys) {
    // Symbol keys are not options.
    if (typeof key === "string" && !known.includes(key)) {
      throw makeError(
        false,
        `${fn}: unknown option "${clip(key)}"; the options here are ${listing}`,
        "unknown-option",
      );
    }
  }
  return options;
}

/** One option's value (`undefined` when absent). */
function option(fn: string, options: object | undefined, name: string): unknown {
  return options === undefined ? undefined : member(fn, "options", options, name);
}

/** A boolean option. */
export function booleanOption(fn: string, options: object | undefined, name: string): boolean | undefined {
  const value = option(fn, options, name);
  if (value === undefined || typeof value === "boolean") return value;
  throw wrongType(fn, `options.${name}`, "true or false", value);
}

/** A number option. */
export function numberOption(fn: string, options: object | undefined, name: string): number | undefined {
  const value = option(fn, options, name);
  if (value === undefined || typeof value === "number") return value;
  throw wrongType(fn, `options.${name}`, "a number", value);
}

/** A string option, left to the core to parse. */
export function stringOption(fn: string, options: object | undefined, name: string): unknown {
  const value = option(fn, options, name);
  if (value === undefined) return undefined;
  if (typeof value !== "string") throw wrongType(fn, `options.${name}`, "a string", value);
  return value;
}

const DEGREES = ["degrees"] as const;

/** The `{ degrees }` option as the core's flag (1 = degrees). */
export function degreesFlag(fn: string, options: unknown): number {
  if (options === undefined) return 0;
  const o = readOptions(fn, options, DEGREES, "degrees");
  return booleanOption(fn, o, "degrees") === true ? 1 : 0;
}
