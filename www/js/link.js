// The page state in the URL hash, e.g.
//   #units=deg&order=xyzw&seq=ZYX&from=euler&r=90,0,0&a=rotvec:0,0,0&b=rotvec:0,0,90&t=0.5&vec=1,0,0
// (and tr=1,2,3: the pose card's translation, only when it is not zero)
// decodeLink reads a hash defensively: anything it does not recognise is an
// error (a LinkError with a readable reason), never a partial state, and no
// part of the hash is ever used as markup or code.
import { parseDecimal } from "./numbers.js";
import { isSequence } from "./sequences.js";
import { DAVENPORT_AXES_IDS, DAVENPORT_ORDERS, DEFAULT_DAVENPORT_AXES } from "./davenport-axes.js";
import { DEFAULT_DIGITS, MAX_DIGITS } from "./precision.js";

export const MAX_LINK_LENGTH = 4096;
const COUNTS = { quat: 4, matrix: 9, axis: 4, rotvec: 3, euler: 3, mrp: 3, davenport: 3, matrix4: 16 };
export const SOURCE_KINDS = [...Object.keys(COUNTS), "slerp", "difference", "composition"];
export const AB_FORMATS = ["rotvec", "quat", "euler", "axis"];
const KEYS = ["units", "order", "seq", "from", "r", "ortho", "a", "b", "t", "vec", "digits", "layout", "dav", "davorder", "tr"];
export const LAYOUTS = ["row-major", "column-major"];

export class LinkError extends Error {}

/** Quote untrusted text for a message: JSON escapes, at most 40 characters. */
function quote(text) {
  const s = String(text);
  return JSON.stringify(s.length > 40 ? s.slice(0, 40) + "…" : s);
}

function numbers(key, text, count) {
  const parts = text.split(",");
  if (parts.length !== count) {
    throw new LinkError(`${key} needs ${count} numbers separated by commas, got ${parts.length}`);
  }
  return parts.map((p, i) => {
    const x = parseDecimal(p);
    if (x === null) throw new LinkError(`${key}[${i}] is not a finite decimal number: ${quote(p)}`);
    return x;
  });
}

function oneOf(key, value, allowed) {
  if (!allowed.includes(value)) {
    throw new LinkError(`${key} must be one of ${allowed.join(", ")}; got ${quote(value)}`);
  }
  return value;
}

function rotationSpec(key, text) {
  const colon = text.indexOf(":");
  if (colon < 0) throw new LinkError(`${key} must look like rotvec:0,0,90; got ${quote(text)}`);
  const format = oneOf(`${key} format`, text.slice(0, colon), AB_FORMATS);
  return { format, values: numbers(key, text.slice(colon + 1), COUNTS[format]) };
}

/** Parse a location.hash; returns the fields present (defaults are the caller's). */
export function decodeLink(hash) {
  if (typeof hash !== "string") throw new LinkError("the link is not text");
  const body = hash.startsWith("#") ? hash.slice(1) : hash;
  if (body === "") return {};
  if (body.length > MAX_LINK_LENGTH) {
    throw new LinkError(`the link is too long (${body.length} characters; at most ${MAX_LINK_LENGTH})`);
  }
  const raw = new Map();
  for (const part of body.split("&")) {
    const eq = part.indexOf("=");
    if (eq < 0) throw new LinkError(`expected key=value, got ${quote(part)}`);
    let key, value;
    try {
      key = decodeURIComponent(part.slice(0, eq));
      value = decodeURIComponent(part.slice(eq + 1));
    } catch {
      throw new LinkError(`malformed percent-encoding in ${quote(part)}`);
    }
    if (!KEYS.includes(key)) throw new LinkError(`unknown key ${quote(key)} (known: ${KEYS.join(", ")})`);
    if (raw.has(key)) throw new LinkError(`key ${quote(key)} appears twice`);
    raw.set(key, value);
  }
  const out = {};
  if (raw.has("units")) out.units = oneOf("units", raw.get("units"), ["deg", "rad"]);
  if (raw.has("order")) out.order = oneOf("order", raw.get("order"), ["xyzw", "wxyz"]);
  if (raw.has("seq")) {
    const seq = raw.get("seq");
    if (!isSequence(seq)) throw new LinkError(`seq must be an Euler sequence such as ZYX or xyz; got ${quote(seq)}`);
    out.seq = seq;
  }
  if (raw.has("from")) out.from = oneOf("from", raw.get("from"), SOURCE_KINDS);
  if (raw.has("r")) {
    const count = COUNTS[out.from];
    if (!count) throw new LinkError(`r needs from=${Object.keys(COUNTS).join("|")}`);
    out.r = numbers("r", raw.get("r"), count);
  } else if (out.from && COUNTS[out.from]) {
    throw new LinkError(`from=${out.from} needs r=…`);
  }
  if (raw.has("ortho")) {
    out.ortho = oneOf("ortho", raw.get("ortho"), ["0", "1"]) === "1";
    if (out.ortho && out.from !== "matrix" && out.from !== "matrix4") throw new LinkError("ortho=1 needs from=matrix or from=matrix4");
  }
  if (raw.has("a")) out.a = rotationSpec("a", raw.get("a"));
  if (raw.has("b")) out.b = rotationSpec("b", raw.get("b"));
  if (raw.has("t")) {
    const [t] = numbers("t", raw.get("t"), 1);
    if (t < 0 || t > 1) throw new LinkError(`t must be in [0, 1]; got ${t}`);
    out.t = t;
  }
  if (raw.has("vec")) out.vec = numbers("vec", raw.get("vec"), 3);
  if (raw.has("tr")) out.translation = numbers("tr", raw.get("tr"), 3);
  if (raw.has("digits")) {
    const text = raw.get("digits");
    const n = /^[1-9][0-9]?$/.test(text) ? Number(text) : NaN;
    if (!(n <= MAX_DIGITS)) throw new LinkError(`digits must be a whole number from 1 to ${MAX_DIGITS}; got ${quote(text)}`);
    out.digits = n;
  }
  if (raw.has("layout")) out.layout = oneOf("layout", raw.get("layout"), LAYOUTS);
  if (raw.has("dav")) out.dav = oneOf("dav", raw.get("dav"), DAVENPORT_AXES_IDS);
  if (raw.has("davorder")) out.davOrder = oneOf("davorder", raw.get("davorder"), DAVENPORT_ORDERS);
  return out;
}

const join = (values) => values.map((x) => (Object.is(x, -0) ? "0" : String(x))).join(",");

/** The hash (without "#") for a full state; only digits, letters and .,:-+ appear in it. */
export function encodeLink(s) {
  const parts = [`units=${s.units}`, `order=${s.order}`, `seq=${s.seq}`, `from=${s.from}`];
  if (COUNTS[s.from]) parts.push(`r=${join(s.r)}`);
  if (s.ortho) parts.push("ortho=1");
  parts.push(`a=${s.a.format}:${join(s.a.values)}`, `b=${s.b.format}:${join(s.b.values)}`);
  parts.push(`t=${join([s.t])}`, `vec=${join(s.vec)}`);
  if (s.translation !== undefined && s.translation.some((x) => x !== 0)) parts.push(`tr=${join(s.translation)}`);
  // Display and Davenport settings: only where they differ from the defaults.
  if (s.digits !== undefined && s.digits !== DEFAULT_DIGITS) parts.push(`digits=${s.digits}`);
  if (s.layout !== undefined && s.layout !== LAYOUTS[0]) parts.push(`layout=${s.layout}`);
  if (s.dav !== undefined && s.dav !== DEFAULT_DAVENPORT_AXES) parts.push(`dav=${s.dav}`);
  if (s.davOrder !== undefined && s.davOrder !== DAVENPORT_ORDERS[0]) parts.push(`davorder=${s.davOrder}`);
  return parts.join("&");
}
