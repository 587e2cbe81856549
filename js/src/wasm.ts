// The one place that touches wasm memory: the instance's exports once it is
// ready, the scratch area per-call results are read from, views of the
// heap for batch data, and the error a failed call left in the core.
import * as glue from "./rotations.js";
import { makeError } from "./errors.js";

export { glue };

/** What the entry points hand over once the module is instantiated. */
export interface Instance {
  memory: WebAssembly.Memory;
}

let memory: WebAssembly.Memory | undefined;
let scratchAddress = 0;
let scratchLength = 0;
let scratchView = new Float64Array(0);
let heap64View = new Float64Array(0);
let heap32View = new Float32Array(0);

/** Records the instance (idempotent: the glue instantiates once). */
export function bind(instance: Instance): void {
  if (memory !== undefined) return;
  memory = instance.memory;
  scratchAddress = glue.scratch_address();
  scratchLength = glue.scratch_length();
}

function buffer(): ArrayBuffer {
  if (memory === undefined) {
    throw makeError(false, "rotations: the WebAssembly module is not loaded yet; import the package's entry point", "not-loaded");
  }
  return memory.buffer as ArrayBuffer;
}

/** The scratch area: per-call results are read from here right after the call. */
export function scratch(): Float64Array {
  // A view of memory that has grown is detached and reads as empty.
  if (scratchView.length === 0) scratchView = new Float64Array(buffer(), scratchAddress, scratchLength);
  return scratchView;
}

/** All of wasm memory as f64. */
export function heap64(): Float64Array {
  if (heap64View.length === 0) heap64View = new Float64Array(buffer());
  return heap64View;
}

/** All of wasm memory as f32. */
export function heap32(): Float32Array {
  if (heap32View.length === 0) heap32View = new Float32Array(buffer());
  return heap32View;
}

/** True when `view` is a view of wasm memory (a `WasmArray`'s `array`). */
export function viewsWasmMemory(view: ArrayBufferView): boolean {
  return memory !== undefined && view.buffer === memory.buffer;
}

/** The error the last failed call left in the core, as the exception of `fn`. */
export function failure(fn: string): TypeError | RangeError {
  const index = glue.error_index();
  return makeError(
    glue.error_is_range() === 1,
    `${fn}: ${glue.error_message()}`,
    glue.error_code(),
    index >= 0 ? index : undefined,
  );
}

/** Copies `length` numbers at byte `address` out of wasm memory (the result buffer). */
export function resultNumbers(): Float64Array<ArrayBuffer> {
  const s = scratch();
  const address = s[0]!, length = s[1]!;
  const start = address / 8;
  return heap64().slice(start, start + length);
}
