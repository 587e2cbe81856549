// The errors the library throws: TypeError or RangeError whose message
// starts with the JS function's name, with a stable `code` and, for one
// element of a batch, its `index`. Messages about a number's value come from
// the Rust core (fetched by wasm.ts when a call fails); the messages here are
// about the shape of JS values, which only this layer sees.

/**
 * The extra fields of every error the library throws (a `TypeError` or `RangeError`).
 *
 * @example
 * try {
 *   Rotation.fromMatrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]]);
 * } catch (e) {
 *   const { code, index } = e as RangeError & RotationsErrorFields; // "not-orthogonal", undefined
 * }
 */
export interface RotationsErrorFields {
  /**
   * A stable name of the kind of error, e.g. `"not-orthogonal"`, `"not-a-rotation"`,
   * `"unknown-sequence"`, `"wrong-type"`.
   *
   * @example
   * try { Rotation.fromQuaternion([0, 0, 0, 0]); } catch (e) { (e as RotationsErrorFields).code; } // "zero-length"
   */
  code: string;
  /**
   * For an error in one element of a batch, that element's index (from 0).
   *
   * @example
   * try { convert(new Float64Array(8), "quaternion", "matrix"); } catch (e) { (e as RotationsErrorFields).index; } // 0
   */
  index?: number;
}

/** A TypeError or RangeError with the library's fields. */
export function makeError(
  range: boolean,
  message: string,
  code: string,
  index?: number,
): (TypeError | RangeError) & RotationsErrorFields {
  const error = (range ? new RangeError(message) : new TypeError(message)) as (TypeError | RangeError) &
    RotationsErrorFields;
  error.code = code;
  if (index !== undefined) error.index = index;
  return error;
}

/** `function: argument must be expected, got <what value is>` (code "wrong-type"). */
export function wrongType(fn: string, argument: string, expected: string, value: unknown): TypeError {
  return makeError(false, `${fn}: ${argument} must be ${expected}, got ${describe(value)}`, "wrong-type");
}

/** A count and its noun, singular for exactly 1: "1 number", "3 numbers", "0 rows". */
export function count(n: number, noun: string): string {
  return `${n} ${noun}${n === 1 ? "" : "s"}`;
}

/** `function: argument needs N numbers, got M` (code "wrong-length"); `noun` counts what is needed. */
export function wrongLength(fn: string, argument: string, expected: number, actual: number, noun = "number"): TypeError {
  return makeError(false, `${fn}: ${argument} needs ${count(expected, noun)}, got ${actual}`, "wrong-length");
}

/** Text cut to 60 characters, so that a huge argument cannot make a huge message. */
export function clip(text: string): string {
  const characters = Array.from(text.length > 240 ? text.slice(0, 240) : text);
  return characters.length > 60 ? `${characters.slice(0, 60).join("")}…` : text;
}

/** `Array.isArray`, false for a revoked Proxy (on which `Array.isArray` throws). */
export function isArray(value: unknown): value is unknown[] {
  try {
    return Array.isArray(value);
  } catch {
    return false;
  }
}

/** The message of a caught exception (a revoked Proxy or a throwing `message` getter included). */
export function exceptionMessage(exception: unknown): string {
  try {
    if (exception instanceof Error) return String(exception.message);
  } catch {
    return "an exception";
  }
  return typeof exception === "string" ? exception : "an exception";
}

/** A JS value whose reading threw (a getter, a Proxy trap): code "unreadable". */
export function unreadable(fn: string, argument: string, exception: unknown): TypeError {
  return makeError(
    false,
    `${fn}: ${argument} could not be read (it threw: ${clip(exceptionMessage(exception))}); pass plain numbers`,
    "unreadable",
  );
}

const VOWELS = new Set(["A", "E", "I", "O", "U"]);

/** How a JS value reads in a message: "a string", "undefined", "an array of 2", … */
export function describe(value: unknown): string {
  switch (typeof value) {
    case "undefined":
      return "undefined";
    case "number":
      return `the number ${String(value)}`;
    case "boolean":
      return "a boolean";
    case "string":
      return "a string";
    case "bigint":
      return "a bigint";
    case "symbol":
      return "a symbol";
    case "function":
      return "a function";
  }
  if (value === null) return "null";
  if (isArray(value)) {
    try {
      return `an array of ${(value as unknown[]).length}`;
    } catch {
      return "an array";
    }
  }
  if (ArrayBuffer.isView(value)) {
    if (value instanceof Float64Array) return "a Float64Array";
    if (value instanceof Float32Array) return "a Float32Array";
    let name = "typed array";
    try {
      const found = (value as { constructor?: { name?: unknown } }).constructor?.name;
      if (typeof found === "string") name = found;
    } catch {
      // a hostile constructor getter: keep the generic name
    }
    return `${VOWELS.has(name[0] ?? "") ? "an" : "a"} ${name}`;
  }
  return "an object";
}

/** Like `describe`, naming the class of an object ("a Slerp"), for class-typed arguments. */
export function describeInstance(value: unknown): string {
  if (typeof value === "object" && value !== null && !isArray(value)) {
    try {
      const name = (value as { constructor?: { name?: unknown } }).constructor?.name;
      if (typeof name === "string" && name !== "Object" && name !== "") return `a ${name}`;
    } catch {
      // fall back to the plain description
    }
    return "an object";
  }
  return describe(value);
}
