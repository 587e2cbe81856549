// The URL-hash codec and the number parser (pure modules, tested in Node).
import { test } from "node:test";
import assert from "node:assert/strict";
import { decodeLink, encodeLink, LinkError, MAX_LINK_LENGTH } from "../js/link.js";
import { parseNumber, formatNumber } from "../js/numbers.js";
import { SEQUENCES } from "../js/sequences.js";

const full = {
  units: "rad", order: "wxyz", seq: "zxz", from: "matrix", ortho: true,
  r: [1, 0.1, -0, 0, 1, 0, 0, 0, 1e-300],
  a: { format: "euler", values: [0.1, -2.5e-17, 3] }, b: { format: "quat", values: [0.5, 0.5, 0.5, -0.5] },
  t: 0.125, vec: [1, 2, 3],
};

test("encode then decode gives the state back, exactly", () => {
  const hash = encodeLink(full);
  assert.match(hash, /^[A-Za-z0-9=&,.:+-]+$/);
  assert.deepEqual(decodeLink("#" + hash), { ...full, r: [1, 0.1, 0, 0, 1, 0, 0, 0, 1e-300] });
  const slerp = { ...full, from: "slerp", ortho: false };
  const back = decodeLink(encodeLink(slerp));
  assert.equal(back.from, "slerp");
  assert.equal(back.r, undefined);
});

test("an empty hash means the defaults; percent-encoded values are read", () => {
  assert.deepEqual(decodeLink(""), {});
  assert.deepEqual(decodeLink("#"), {});
  assert.deepEqual(decodeLink("#units=%64eg"), { units: "deg" });
});

test("anything unexpected is a LinkError with a reason", () => {
  const cases = {
    "#<img src=x onerror=alert(1)>": /unknown key "<img src"/,
    "#javascript:alert(1)": /expected key=value/,
    "#units=%E0%A4%A": /malformed percent-encoding/,
    '#{"units":"deg"}': /expected key=value/,
    "#__proto__=1": /unknown key "__proto__"/,
    "#constructor=1": /unknown key/,
    "#units=deg&units=deg": /appears twice/,
    "#units=DEG": /units must be one of deg, rad/,
    "#seq=ZZX": /seq must be an Euler sequence/,
    "#from=euler": /needs r=/,
    "#r=1,2,3": /r needs from=/,
    "#from=euler&r=1,2": /needs 3 numbers/,
    "#from=euler&r=1,2,0x10": /r\[2\] is not a finite decimal number: "0x10"/,
    "#from=euler&r=1,2,1e999": /r\[2\] is not a finite decimal/,
    "#from=euler&r=1,2,NaN": /r\[2\]/,
    "#from=euler&r=1,2,": /r\[2\]/,
    "#from=slerp&r=1,2,3": /r needs from=/,
    "#from=euler&r=1,2,3&ortho=1": /ortho=1 needs from=matrix/,
    "#a=rotvec": /a must look like rotvec:0,0,90/,
    "#a=matrix:1,0,0,0,1,0,0,0,1": /a format must be one of/,
    "#a=quat:1,2,3": /needs 4 numbers/,
    "#t=-0.5": /t must be in \[0, 1\]/,
    "#vec=1,2,3,4": /vec needs 3 numbers/,
    "#tr=1e400,0,0": /tr\[0\] is not a finite decimal number: "1e400"/,
    "#tr=0,abc,0": /tr\[1\] is not a finite decimal number: "abc"/,
    "#tr=1,2": /tr needs 3 numbers/,
  };
  for (const [hash, reason] of Object.entries(cases)) {
    assert.throws(() => decodeLink(hash), (e) => e instanceof LinkError && reason.test(e.message), hash);
  }
  assert.throws(() => decodeLink("#" + "x".repeat(MAX_LINK_LENGTH + 1)), /too long/);
  const quoted = (() => { try { decodeLink("#" + "k".repeat(500) + "=1"); } catch (e) { return e.message; } })();
  assert.ok(quoted.length < 200, "long offending text is cut short in the message");
});

test("every one of the 24 sequences is accepted", () => {
  assert.equal(SEQUENCES.length, 24);
  assert.equal(new Set(SEQUENCES).size, 24);
  for (const seq of SEQUENCES) assert.equal(decodeLink(`#seq=${seq}`).seq, seq);
});

test("fields read decimals and multiples of π, and nothing else", () => {
  assert.equal(parseNumber("0.5"), 0.5);
  assert.equal(parseNumber(" -1e-3 "), -1e-3);
  assert.equal(parseNumber("\u22122"), -2);
  assert.equal(parseNumber("pi/2"), Math.PI / 2);
  assert.equal(parseNumber("-π/4"), -Math.PI / 4);
  assert.equal(parseNumber("2pi/3"), (2 * Math.PI) / 3);
  assert.equal(parseNumber("3*pi"), 3 * Math.PI);
  assert.equal(parseNumber("1/3"), 1 / 3);
  for (const bad of ["", " ", "abc", "0x10", "1,5", "Infinity", "NaN", "1e", "pi/0x2", "alert(1)", "2**3", "1/2/3"]) {
    assert.equal(parseNumber(bad), null, bad);
  }
  assert.equal(parseNumber("1e999"), Infinity, "a number too large is Infinity; the library refuses it");
  assert.equal(formatNumber(-0), "0");
  assert.equal(formatNumber(1.2246467991473532e-16), "0");
  assert.equal(formatNumber(0.7071067811865476), "0.707106781");
  assert.equal(formatNumber(89.99990000000001), "89.9999");
});
