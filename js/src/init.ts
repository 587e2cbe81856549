// `init()` and `initSync()`: optional and idempotent. Every entry point has
// loaded the WebAssembly module before it finishes importing, so code
// written for the earlier `await init()` style keeps working.

/**
 * Resolves at once: the module is ready when the import finishes. Kept for code
 * written for earlier versions, which had to call it first.
 *
 * @example
 * import init, { Rotation } from "rotations";
 * await init(); // no effect
 */
export async function init(_options?: unknown): Promise<void> {}

/**
 * Does nothing: the module is ready when the import finishes. Kept for code written
 * for earlier versions.
 *
 * @example
 * initSync(); // no effect
 */
export function initSync(_options?: unknown): void {}
