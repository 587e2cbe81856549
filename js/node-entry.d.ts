export * from "./rotations.js";

/** No-op in Node (the module is ready on import); resolves at once. */
export default function init(moduleOrPath?: unknown): Promise<void>;

/** No-op in Node (the module is ready on import). */
export function initSync(module?: unknown): void;
