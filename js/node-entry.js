// Node entry of the rotations package: the wasm module is instantiated
// synchronously on import, so nothing needs initialising. `init` and
// `initSync` exist so that code shared with the browser build may call them.
export * from "./rotations.js";

/** No-op in Node (the module is ready on import); resolves at once. */
export default async function init() {}

/** No-op in Node (the module is ready on import). */
export function initSync() {}
