// Tiny DOM helpers. Text goes in through textContent only (never innerHTML).

/** el("button", { type: "button", class: "x" }, "text", child, ...) */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v === undefined || v === null) continue;
    if (k === "class") node.className = v;
    else node.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of children) node.append(typeof c === "string" ? document.createTextNode(c) : c);
  return node;
}

export function byId(id) {
  const node = document.getElementById(id);
  if (!node) throw new Error(`playground: missing element #${id}`);
  return node;
}

/** Show a message in an element (or hide it when the message is empty). */
export function say(node, message) {
  node.textContent = message || "";
  node.hidden = !message;
}
