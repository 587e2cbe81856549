// Start-up failures. The rotations package loads its WebAssembly while it is
// imported (top-level await), so when the wasm cannot be fetched or compiled
// the import of every module that uses the package fails and main.js never
// runs. main.js imports this module first: it is evaluated before the
// package, and its listener sees that failure (reported to the window as an
// error) and shows it on the page.
import { byId, say } from "./dom.js";

function show(error) {
  byId("loading").hidden = true;
  say(byId("fatal"), `The rotations library could not be loaded: ${error instanceof Error ? error.message : String(error)}`);
}

const onError = (event) => show(event.error ?? event.message);
const onRejection = (event) => show(event.reason);
addEventListener("error", onError);
addEventListener("unhandledrejection", onRejection);

/** Every module is loaded: from now on errors are the page's own, not start-up failures. */
export function started() {
  removeEventListener("error", onError);
  removeEventListener("unhandledrejection", onRejection);
  byId("loading").hidden = true;
}
