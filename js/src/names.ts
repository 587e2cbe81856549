// Names of sequences, formats, quaternion orders and matrix layouts, mapped
// to the core's small codes. The core parses each name once (so every rule
// and message about names lives there); the code is cached here.
import { glue, failure } from "./wasm.js";
import { wrongType } from "./errors.js";

type Parser = (name: string) => number;

function cache(parse: Parser): (fn: string, argument: string, name: unknown) => number {
  const codes = new Map<string, number>();
  return (fn, argument, name) => {
    if (typeof name !== "string") throw wrongType(fn, argument, "a string", name);
    const known = codes.get(name);
    if (known !== undefined) return known;
    const code = parse(name);
    if (code < 0) throw failure(fn);
    codes.set(name, code);
    return code;
  };
}

/** The code of an Euler sequence name (`"ZYX"`, `"zyz"`, …). */
export const sequenceCode = cache((name) => glue.parse_sequence(name));
/** The code of a batch format name (`"quaternion"`, `"euler-ZYX"`, …). */
export const formatCode = cache((name) => glue.parse_format(name));
/** The code of a quaternion order (`"xyzw"` 0, `"wxyz"` 1). */
export const orderCode = cache((name) => glue.parse_order(name));
/** The code of a matrix layout (`"row-major"` 0, `"column-major"` 1). */
export const layoutCode = cache((name) => glue.parse_layout(name));
/** The code of a Davenport order (`"intrinsic"` 0, `"extrinsic"` 1). */
export const davenportOrderCode = cache((name) => glue.parse_davenport_order(name));

const strides = new Map<number, number>();

/** Numbers per rotation of a format code. */
export function strideOf(code: number): number {
  let stride = strides.get(code);
  if (stride === undefined) {
    stride = glue.format_stride(code);
    strides.set(code, stride);
  }
  return stride;
}
