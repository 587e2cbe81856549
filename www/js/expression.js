// The arithmetic a number field accepts, read by a small recursive-descent
// parser (no eval, no Function: the page's CSP forbids them, and a field must
// never run code). No rotation math here.
//
//   field      := sum [ "°" ]                 a degree sign only at the very end
//   sum        := product { ("+" | "-") product }
//   product    := unary { ("*" | "/") unary | implicit }   at most one "/" per product
//   implicit   := a following "pi", "π", "sqrt", "√" or "(" multiplies: 2pi, 3/4pi = ¾π, 2(1+1)
//   unary      := ("+" | "-") unary | primary
//   primary    := number | "pi" | "π" | "sqrt" "(" sum ")" | "√" primary | "(" sum ")"
//   number     := 12 | 1.5 | .5 | 1. | 1e-3
//
// "−" (U+2212) reads as "-", "×" and "·" as "*", "÷" as "/". Anything else is
// refused with a message in the page's words; `incomplete` says whether typing
// more could still make the text valid ("-", "1e", "1e-", "(1", "sqrt(", "p"),
// so that the page need not flash an error at each half-typed state.

export const MAX_EXPRESSION_LENGTH = 100;

const NAMES = ["pi", "sqrt"];

class Refusal extends Error {
  constructor(message, incomplete = false) {
    super(message);
    this.incomplete = incomplete;
  }
}

/** Tokens: { kind: "number" | "name" | "op", text, at } with at = index in the text. */
function tokenize(s) {
  const tokens = [];
  let i = 0;
  while (i < s.length) {
    const c = s[i];
    if (/\s/.test(c)) { i++; continue; }
    if (/[0-9.]/.test(c)) {
      const m = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/.exec(s.slice(i));
      if (!m) throw new Refusal(`“${s.slice(i)}” is not a number`, s.slice(i) === ".");
      const rest = s.slice(i + m[0].length);
      // "1e" and "1e-" are numbers not yet typed in full; "1e5e" or "1.5.2" are not numbers.
      if (!/[eE]/.test(m[0]) && /^[eE][+-]?$/.test(rest)) throw new Refusal(`“${m[0]}${rest}” needs the exponent's digits, as in 1e-3`, true);
      if (/^[eE][+-]?[^0-9a-zA-Z]/.test(rest) || /^\./.test(rest)) {
        throw new Refusal(`“${m[0]}${rest.slice(0, 2)}” is not a number`);
      }
      tokens.push({ kind: "number", text: m[0], at: i });
      i += m[0].length;
      continue;
    }
    if (/[a-zA-Z]/.test(c)) {
      const m = /^[a-zA-Z]+/.exec(s.slice(i));
      tokens.push({ kind: "name", text: m[0].toLowerCase(), at: i });
      i += m[0].length;
      continue;
    }
    if (c === "π") { tokens.push({ kind: "name", text: "pi", at: i }); i++; continue; }
    if (c === "√") { tokens.push({ kind: "name", text: "√", at: i }); i++; continue; }
    if ("+-*/()°".includes(c)) { tokens.push({ kind: "op", text: c, at: i }); i++; continue; }
    if (c === ",") {
      throw new Refusal(/^\s*[+-]?\d*,\d+\s*$/.test(s)
        ? `write decimals with a point: ${s.trim().replace(",", ".")}, not ${s.trim()}`
        : "a field takes one number: write decimals with a point (1.5), and no commas");
    }
    throw new Refusal(`“${c}” is not part of a number here`);
  }
  return tokens;
}

// A value is { v, a, b, linear }: v is the number; while the expression is a + b·π
// (b stored as b·180, so that pi/3 in degrees is exactly 60), `linear` holds and a, b180
// give its value in degrees when π means radians.
const num = (x) => ({ v: x, a: x, b180: 0, linear: true });
const PI = { v: Math.PI, a: 0, b180: 180, linear: true };

function add(x, y, sign) {
  return { v: x.v + sign * y.v, a: x.a + sign * y.a, b180: x.b180 + sign * y.b180, linear: x.linear && y.linear };
}
function mul(x, y) {
  const linear = x.linear && y.linear && (x.b180 === 0 || y.b180 === 0);
  return { v: x.v * y.v, a: x.a * y.a, b180: x.a * y.b180 + x.b180 * y.a, linear };
}
function div(x, y) {
  const linear = x.linear && y.linear && y.b180 === 0;
  return { v: x.v / y.v, a: x.a / y.a, b180: x.b180 / y.a, linear };
}

class Parser {
  constructor(tokens) {
    this.tokens = tokens;
    this.i = 0;
    this.usesPi = false;
  }
  peek() { return this.tokens[this.i]; }
  next() { return this.tokens[this.i++]; }
  atEnd() { return this.i >= this.tokens.length; }

  /** An operand was expected: the end of the text (more can be typed) or a wrong token. */
  expected(what) {
    const t = this.peek();
    if (!t) throw new Refusal(`${what} is missing at the end`, true);
    throw new Refusal(`${what} is expected before “${t.text}”`);
  }

  sum() {
    let x = this.product();
    for (let t = this.peek(); t && t.kind === "op" && (t.text === "+" || t.text === "-"); t = this.peek()) {
      this.next();
      x = add(x, this.product(), t.text === "+" ? 1 : -1);
    }
    return x;
  }

  product() {
    let x = this.unary();
    let divided = false;
    for (;;) {
      const t = this.peek();
      if (!t) return x;
      if (t.kind === "op" && (t.text === "*" || t.text === "/")) {
        this.next();
        const after = this.peek();
        if (after && after.kind === "op" && (after.text === "*" || after.text === "/")) {
          throw new Refusal(after.text === "*" ? "powers (**) are not supported; write pi*pi, not pi**2"
            : `“${t.text}${after.text}” is not an operator`);
        }
        if (t.text === "/") {
          if (divided) throw new Refusal("a/b/c is ambiguous: write (a/b)/c or a/(b*c)");
          divided = true;
          x = div(x, this.unary());
        } else {
          x = mul(x, this.unary());
        }
      } else if (t.kind === "name" || (t.kind === "op" && t.text === "(")) {
        x = mul(x, this.unary());
      } else if (t.kind === "number") {
        throw new Refusal(`two numbers in a row (“${t.text}”): a field takes one number; use * to multiply`);
      } else {
        return x;
      }
    }
  }

  unary() {
    const t = this.peek();
    if (t && t.kind === "op" && (t.text === "-" || t.text === "+")) {
      this.next();
      const x = this.unary();
      return t.text === "-" ? mul(num(-1), x) : x;
    }
    return this.primary();
  }

  primary() {
    const t = this.peek();
    if (!t || (t.kind === "op" && t.text !== "(")) return this.expected("a number");
    this.next();
    if (t.kind === "number") return num(Number(t.text));
    if (t.text === "(") {
      const x = this.sum();
      this.close();
      return x;
    }
    if (t.text === "pi") { this.usesPi = true; return PI; }
    if (t.text === "√") return this.root(this.primary());
    if (t.text === "sqrt") {
      const open = this.peek();
      if (!open) throw new Refusal("sqrt needs its number in parentheses, as in sqrt(2)", true);
      if (open.text !== "(") throw new Refusal("write sqrt(2) with parentheses, or √2");
      this.next();
      const x = this.sum();
      this.close();
      return this.root(x);
    }
    // A name being typed ("p", "sq") may still become pi or sqrt.
    const prefix = this.atEnd() && NAMES.some((n) => n.startsWith(t.text));
    throw new Refusal(`“${t.text}” is not a number (a field knows numbers, pi or π, and sqrt or √)`, prefix);
  }

  root(x) {
    if (x.v < 0) throw new Refusal("the square root of a negative number is not a real number");
    return { v: Math.sqrt(x.v), a: Math.sqrt(x.a), b180: 0, linear: x.linear && x.b180 === 0 };
  }

  close() {
    const t = this.peek();
    if (!t) throw new Refusal("a “)” is missing at the end", true);
    if (t.text !== ")") throw new Refusal(`a “)” is expected before “${t.text}”`);
    this.next();
  }
}

/**
 * Read a field's text.
 * Returns { ok: true, value, usesPi, degreeSign, piDegrees } (piDegrees: the value in degrees when
 * π stands for 180°, i.e. when the text is an angle in radians) or { ok: false, message, incomplete }.
 * A value may be ±Infinity or NaN ("1e999", "1/0", "0/0"): the caller decides what to say.
 */
export function evaluate(text) {
  if (typeof text !== "string") return { ok: false, message: "not text", incomplete: false };
  if (text.length > MAX_EXPRESSION_LENGTH) {
    return { ok: false, message: `too long (at most ${MAX_EXPRESSION_LENGTH} characters)`, incomplete: false };
  }
  const s = text.replace(/\u2212/g, "-").replace(/[×·⋅]/g, "*").replace(/÷/g, "/");
  if (s.trim() === "") return { ok: false, message: "this field is empty: type a number", incomplete: true };
  try {
    const tokens = tokenize(s);
    let degreeSign = false;
    const last = tokens[tokens.length - 1];
    if (last && last.text === "°") {
      degreeSign = true;
      tokens.pop();
      if (!tokens.length) throw new Refusal("a number is missing before “°”", false);
    }
    if (tokens.some((t) => t.text === "°")) throw new Refusal("the degree sign goes at the end, as in 45°");
    const parser = new Parser(tokens);
    const x = parser.sum();
    if (!parser.atEnd()) {
      const t = parser.peek();
      throw new Refusal(t.text === ")" ? "a “(” is missing for this “)”" : `“${t.text}” is not expected here`);
    }
    if (degreeSign && parser.usesPi) {
      throw new Refusal("use either π (radians) or ° (degrees), not both");
    }
    const piDegrees = x.linear ? x.a * (180 / Math.PI) + x.b180 : x.v * (180 / Math.PI);
    return { ok: true, value: x.v, usesPi: parser.usesPi, degreeSign, piDegrees };
  } catch (err) {
    if (!(err instanceof Refusal)) throw err;
    return { ok: false, message: err.message, incomplete: err.incomplete };
  }
}
