// The formulas the JS layer holds (js/src/formulas.ts) against the core, bit for
// bit: every fixture case of tests/fixtures/accuracy.json and edges.json, then
// seeded random and adversarial inputs. The core is called through the raw
// wasm-bindgen exports (pkg/dist/rotations.js) and read from the scratch area;
// where a formula declines (returns false or NaN), the core's path is the only
// one, so only formulas that answer are compared. The tests also check that the
// formulas do answer for ordinary inputs, so that none of this is vacuous.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { Rotation } from "../../../pkg/dist/node.js";
import * as glue from "../../../pkg/dist/rotations.js";
import { scratch } from "../../../pkg/dist/wasm.js";
import * as F from "../../../pkg/dist/formulas.js";

const fixture = (name) => JSON.parse(readFileSync(new URL(`../../fixtures/${name}.json`, import.meta.url), "utf8")).cases;
const CASES = [...fixture("accuracy"), ...fixture("edges")];

const SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
const ALL_SEQUENCES = [...SEQUENCES, ...SEQUENCES.map((s) => s.toLowerCase())];
const code = (sequence) => glue.parse_sequence(sequence);

// ---------------------------------------------------------------------------
// the core's answers

const core = {
  fromQuaternion: (x, y, z, w) => (glue.rotation_from_quaternion(x, y, z, w) === 0 ? [...scratch().subarray(0, 4)] : null),
  compose: (a, b) => (glue.rotation_compose(...a, ...b), [...scratch().subarray(0, 4)]),
  difference: (a, b) => (glue.rotation_difference(...a, ...b), [...scratch().subarray(0, 4)]),
  inverse: (a) => (glue.rotation_inverse(...a), [...scratch().subarray(0, 4)]),
  apply: (a, v) => (glue.rotation_apply(...a, ...v) === 0 ? [...scratch().subarray(0, 3)] : null),
  angleTo: (a, b, degrees) => glue.rotation_angle_to(...a, ...b, degrees),
  toMatrix: (a, layout) => (glue.rotation_to_matrix(...a, layout), [...scratch().subarray(0, 9)]),
  fromMatrix: (m, tolerance) =>
    glue.rotation_from_matrix(...m, 0, tolerance) === 0 ? [...scratch().subarray(0, 4)] : null,
  fromEuler: (c, angles, degrees) =>
    glue.rotation_from_euler(c, ...angles, degrees) === 0 ? [...scratch().subarray(0, 4)] : null,
  toEuler: (a, c, degrees) => (glue.rotation_to_euler(...a, c, degrees), [...scratch().subarray(0, 5)]),
  slerp: (a, b, t) => (glue.rotation_interpolate(...a, ...b, t, 0) === 0 ? [...scratch().subarray(0, 4)] : null),
};

/** A rotation as JS holds it: the core's canonical quaternion of 4 numbers, or null. */
const held = (x, y, z, w) => core.fromQuaternion(x, y, z, w);

// ---------------------------------------------------------------------------
// comparison

const bits = (x) => {
  const b = new Float64Array([x]);
  return new BigUint64Array(b.buffer)[0].toString(16);
};
const show = (xs) => `[${xs.map((x) => `${x} (${bits(x)})`).join(", ")}]`;

class Tally {
  constructor() { this.answered = 0; this.declined = 0; }
}
const tallies = new Map();
function tally(name) {
  if (!tallies.has(name)) tallies.set(name, new Tally());
  return tallies.get(name);
}

/** An array of doubles, as a `Rotation` holds its quaternion (and as the formulas return). */
const doubles = (values) => {
  const a = [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5].slice(0, values.length);
  values.forEach((v, k) => (a[k] = v));
  return a;
};

/**
 * The formula's answer (an array, or true for one in F.out; null, false: it
 * declined) must have the core's bits in its first n numbers.
 */
function same(name, answer, expected, n, context) {
  const t = tally(name);
  if (answer === null || answer === false) { t.declined++; return; }
  t.answered++;
  const got = (answer === true ? F.out : answer.flat()).slice(0, n);
  assert.ok(expected !== null, `${name}(${context}): the formula answered ${show(got)} where the core fails`);
  for (let k = 0; k < n; k++) {
    if (!Object.is(got[k], expected[k])) {
      assert.fail(`${name}(${context}): component ${k}: formula ${show(got)}, core ${show(expected)}`);
    }
  }
}

function checkRotation(a) {
  const q = doubles(a);
  same("inverse", F.inverse(q), core.inverse(a), 4, a);
  same("toMatrix", (F.toMatrix(q, 0), true), core.toMatrix(a, 0), 9, a);
  same("toMatrix column-major", (F.toMatrix(q, 1), true), core.toMatrix(a, 1), 9, a);
  same("toRows", F.toRows(q), core.toMatrix(a, 0), 9, a);
  for (const s of ALL_SEQUENCES) {
    for (const degrees of [0, 1]) {
      same(`toEuler`, (F.toEuler(q, code(s), degrees), true), core.toEuler(a, code(s), degrees), 5, `${a} ${s} ${degrees}`);
    }
  }
}

function checkPair(a, b) {
  const qa = doubles(a), qb = doubles(b);
  same("compose", F.compose(qa, qb), core.compose(a, b), 4, [a, b]);
  same("difference", F.difference(qa, qb), core.difference(a, b), 4, [a, b]);
  for (const degrees of [0, 1]) {
    same("angleTo", F.angleTo(qa, qb, degrees), [core.angleTo(a, b, degrees)], 1, [a, b, degrees]);
  }
}

function checkSlerp(a, b, t) {
  same("slerp", F.slerp(doubles(a), doubles(b), t), core.slerp(a, b, t), 4, [a, b, t]);
}

function checkApply(a, v) {
  same("apply", F.apply(doubles(a), new Float64Array(v)), core.apply(a, v), 3, [a, v]);
}

function checkFromQuaternion(x, y, z, w) {
  const q = doubles([x, y, z, w]);
  same("fromQuaternion", F.fromQuaternion(q) ? q : null, core.fromQuaternion(x, y, z, w), 4, [x, y, z, w]);
}

const TOLERANCES = [undefined, 0, 1e-15, 1e-3, -1, NaN, Infinity];
function checkMatrix(m) {
  for (const tolerance of TOLERANCES) {
    same("fromMatrix", F.fromMatrix(new Float64Array(m), tolerance ?? F.DEFAULT_TOLERANCE), core.fromMatrix(m, tolerance), 4, [m, tolerance]);
  }
}

function checkEuler(c, angles) {
  for (const degrees of [0, 1]) {
    same("fromEuler", F.fromEuler(c, new Float64Array(angles), degrees), core.fromEuler(c, angles, degrees), 4, [c, angles, degrees]);
  }
}

// ---------------------------------------------------------------------------
// inputs

function splitmix(seed) {
  let s = BigInt(seed);
  const mask = (1n << 64n) - 1n;
  return () => {
    s = (s + 0x9e3779b97f4a7c15n) & mask;
    let z = s;
    z = ((z ^ (z >> 30n)) * 0xbf58476d1ce4e5b9n) & mask;
    z = ((z ^ (z >> 27n)) * 0x94d049bb133111ebn) & mask;
    z ^= z >> 31n;
    return Number(z >> 11n) / 2 ** 53;
  };
}
const rnd = splitmix(20261217);
const uniform = (lo, hi) => lo + (hi - lo) * rnd();
const pick = (xs) => xs[Math.floor(rnd() * xs.length)];
function randomUnit() {
  const u1 = rnd(), u2 = rnd(), u3 = rnd(), a = Math.sqrt(1 - u1), b = Math.sqrt(u1), tau = 2 * Math.PI;
  return [a * Math.sin(tau * u2), a * Math.cos(tau * u2), b * Math.sin(tau * u3), b * Math.cos(tau * u3)];
}
/** A number a little off `x`: ulps away, or a small relative change. */
function nudge(x) {
  const k = Math.floor(uniform(-4, 5));
  if (rnd() < 0.5) return x + k * Number.EPSILON * (Math.abs(x) || 1);
  return x * (1 + k * 1e-9);
}

const SPECIAL = [0, -0, 1, -1, 0.5, -0.5, Math.SQRT1_2, -Math.SQRT1_2, 1e-300, -1e-300, 5e-324, -5e-324, 1e-160, 1e160,
  1e300, -1e300, Number.MAX_VALUE, Number.MIN_VALUE, Infinity, -Infinity, NaN, Math.PI, -Math.PI, Math.PI / 2,
  2 ** 52, 823549.6 * 2, 1e6, -1e6, 1e-9];

/** Held rotations from every fixture case's numbers (the 4-number inputs, and each slerp end). */
function fixtureRotations() {
  const out = [];
  for (const c of CASES) {
    const x = c.input;
    const quads = x.length === 4 ? [x] : x.length === 9 && c.operation === "slerp" ? [x.slice(0, 4), x.slice(4, 8)] : x.length === 8 ? [x.slice(0, 4), x.slice(4, 8)] : [];
    for (const [w, qx, qy, qz] of quads) {
      const h = held(qx, qy, qz, w);
      if (h) out.push(h);
    }
    if (Array.isArray(c.truth_hi)) {
      const [w, qx, qy, qz] = c.truth_hi;
      const h = held(qx, qy, qz, w);
      if (h) out.push(h);
    }
  }
  return out;
}

/** Half turns (w = 0), axis rotations, near-identity, near-opposite: the held forms. */
function adversarialRotations() {
  const raw = [
    [0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-1, 0, 0, 0], [0, -1, 0, 0],
    [Math.SQRT1_2, 0, 0, Math.SQRT1_2], [0, Math.SQRT1_2, 0, Math.SQRT1_2], [0, 0, Math.SQRT1_2, Math.SQRT1_2],
    [Math.SQRT1_2, Math.SQRT1_2, 0, 0], [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, 0.5], [1e-17, 0, 0, 1],
    [1e-160, 0, 0, 1], [5e-324, 0, 0, 1], [1, 0, 0, 1e-17], [1, 0, 0, 5e-324], [1, 1e-17, 0, 0], [0, 1e-300, 1, 0],
    [0.6, 0.8, 0, 0], [0, 0, 0.6, 0.8],
  ];
  return raw.map((q) => held(...q)).filter(Boolean);
}

// ---------------------------------------------------------------------------
// tests

test("every formula has the core's bits on every fixture case", () => {
  const rotations = fixtureRotations();
  assert.ok(rotations.length > 2000);
  for (const r of rotations) checkRotation(r);
  for (let i = 0; i < rotations.length; i++) {
    const a = rotations[i], b = rotations[(i + 1) % rotations.length];
    checkPair(a, b);
    checkPair(a, a);
    checkSlerp(a, b, 0.3);
  }
  for (const c of CASES) {
    const x = c.input;
    if (x.length === 4) {
      const [w, qx, qy, qz] = x;
      checkFromQuaternion(qx, qy, qz, w);
      checkFromQuaternion(w, qx, qy, qz);
    }
    if (x.length === 9 && c.operation === "slerp") {
      const a = held(x[1], x[2], x[3], x[0]), b = held(x[5], x[6], x[7], x[4]);
      if (a && b) for (const t of [x[8], 0, 1, 0.5, 1e-300, 1 - 2 ** -53]) checkSlerp(a, b, t);
    } else if (x.length === 9) {
      checkMatrix(x);
    }
    if (x.length === 3) {
      const sequences = c.sequence ? [c.sequence, ...ALL_SEQUENCES] : ALL_SEQUENCES;
      for (const s of sequences) checkEuler(code(s), x);
      for (const r of rotations.slice(0, 8)) checkApply(r, x);
    }
  }
});

test("every formula has the core's bits on random inputs", () => {
  const rotations = [];
  for (let i = 0; i < 3000; i++) {
    const h = held(...randomUnit());
    rotations.push(h);
    checkRotation(h);
  }
  for (let i = 0; i < rotations.length; i++) {
    const a = rotations[i], b = rotations[(i * 7 + 1) % rotations.length];
    checkPair(a, b);
    checkSlerp(a, b, rnd());
    checkSlerp(a, b, pick([0, 1, -0.5, 1.5, 1e6]));
    checkApply(a, [uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)]);
    checkApply(a, [uniform(-1, 1) * 1e149, uniform(-1, 1) * 1e-149, 0]);
    const q = randomUnit().map((c) => c * 10 ** uniform(-100, 100));
    checkFromQuaternion(...q);
    const m = core.toMatrix(a, 0);
    checkMatrix(m);
    checkMatrix(m.map(nudge));
    const angles = [uniform(-4, 4), uniform(-2, 2), uniform(-4, 4)];
    checkEuler(Math.floor(rnd() * 24), angles);
    checkEuler(Math.floor(rnd() * 24), angles.map((x) => x * 1e4));
    checkEuler(Math.floor(rnd() * 24), [uniform(-720, 720), uniform(-100, 100), uniform(-1e7, 1e7)]);
  }
});

test("every formula has the core's bits on adversarial inputs", () => {
  const rotations = adversarialRotations();
  // nearly equal and nearly opposite pairs, and rotations at and near gimbal lock
  for (let i = 0; i < 400; i++) {
    const a = held(...randomUnit());
    const close = held(...a.map((c) => c + uniform(-1, 1) * 10 ** uniform(-17, -6)));
    const opposite = held(...a.map((c, k) => (k === 3 ? -c : -c) + uniform(-1, 1) * 10 ** uniform(-17, -6)));
    rotations.push(a, close, opposite);
    checkPair(a, close);
    checkSlerp(a, close, rnd());
    checkSlerp(a, opposite, rnd());
    const s = pick(ALL_SEQUENCES);
    const lock = s[0].toLowerCase() === s[2].toLowerCase() ? pick([0, Math.PI]) : pick([Math.PI / 2, -Math.PI / 2]);
    const angles = [uniform(-3, 3), nudge(lock), uniform(-3, 3)];
    checkEuler(code(s), angles);
    const e = core.fromEuler(code(s), angles, 0);
    if (e) checkRotation(e);
  }
  for (const r of rotations) checkRotation(r);
  for (const a of rotations) {
    for (const b of rotations.slice(0, 24)) {
      checkPair(a, b);
      for (const t of [0, 1, 0.5, -0, 1e-300, 5e-324, 1 - 2 ** -53, -1e-300, 1 + 2 ** -52, NaN, Infinity]) checkSlerp(a, b, t);
    }
    for (let k = 0; k < 30; k++) checkApply(a, [pick(SPECIAL), pick(SPECIAL), pick(SPECIAL)]);
  }
  for (let k = 0; k < 3000; k++) {
    checkFromQuaternion(pick(SPECIAL), pick(SPECIAL), pick(SPECIAL), pick(SPECIAL));
    checkEuler(Math.floor(rnd() * 24), [pick(SPECIAL), pick(SPECIAL), pick(SPECIAL)]);
    const m = core.toMatrix(pick(rotations), 0);
    m[Math.floor(rnd() * 9)] = pick(SPECIAL);
    checkMatrix(m);
  }
  for (const r of rotations) {
    const m = core.toMatrix(r, 0);
    checkMatrix(m);
    checkMatrix(m.map((x) => -x)); // det < 0
    checkMatrix(m.map((x) => x * (1 + 1e-15)));
    checkMatrix(m.map((x) => x * (1 + 4e-15)));
    checkMatrix([m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]);
  }
});

test("the formulas answer for ordinary inputs (the fast paths are taken)", () => {
  for (const name of ["inverse", "toMatrix", "toRows", "toEuler", "compose", "difference", "angleTo", "slerp", "apply",
    "fromQuaternion", "fromMatrix", "fromEuler"]) {
    const t = tallies.get(name);
    assert.ok(t && t.answered > 1000, `${name}: answered ${t?.answered}, declined ${t?.declined}`);
  }
  // and for plain random unit inputs, always
  for (let i = 0; i < 1000; i++) {
    const a = held(...randomUnit()), b = held(...randomUnit());
    const qa = doubles(a), qb = doubles(b);
    assert.ok(F.compose(qa, qb) && F.inverse(qa) && F.slerp(qa, qb, rnd()) && F.apply(qa, [1, 2, 3]) && F.angleTo(qa, qb, 0));
    assert.ok(F.fromMatrix(core.toMatrix(a, 0), 1e-6) && F.fromEuler(Math.floor(rnd() * 24), [uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)], 0));
  }
});

test("the Rotation methods give the core's bits (formula or core, the caller cannot tell)", () => {
  for (let i = 0; i < 500; i++) {
    const qa = randomUnit(), qb = randomUnit();
    const a = Rotation.fromQuaternion(qa), b = Rotation.fromQuaternion(qb);
    const ha = held(...qa), hb = held(...qb);
    assert.deepEqual(a.toQuaternionArray(), ha);
    assert.deepEqual(a.compose(b).toQuaternionArray(), core.compose(ha, hb));
    assert.deepEqual(a.difference(b).toQuaternionArray(), core.difference(ha, hb));
    assert.deepEqual(a.inverse().toQuaternionArray(), core.inverse(ha));
    assert.deepEqual(a.slerp(b, 0.25).toQuaternionArray(), core.slerp(ha, hb, 0.25));
    assert.ok(Object.is(a.angleTo(b), core.angleTo(ha, hb, 0)));
    assert.ok(Object.is(a.angleTo(b, { degrees: true }), core.angleTo(ha, hb, 1)));
    assert.deepEqual(a.apply([1, -2, 3]), core.apply(ha, [1, -2, 3]));
    assert.deepEqual(a.apply({ x: 1, y: -2, z: 3 }), core.apply(ha, [1, -2, 3]));
    const m = core.toMatrix(ha, 0);
    assert.deepEqual(a.toMatrix(), [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)]);
    assert.deepEqual([...a.toMatrixArray("column-major")], core.toMatrix(ha, 1));
    assert.deepEqual(Rotation.fromMatrix([m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)]).toQuaternionArray(), core.fromMatrix(m));
    assert.deepEqual(Rotation.fromMatrix(m).toQuaternionArray(), core.fromMatrix(m));
    const angles = [uniform(-4, 4), uniform(-2, 2), uniform(-4, 4)];
    const s = pick(ALL_SEQUENCES);
    assert.deepEqual(Rotation.fromEuler(s, angles).toQuaternionArray(), core.fromEuler(code(s), angles, 0));
    assert.deepEqual(Rotation.fromEuler(s, angles, { degrees: true }).toQuaternionArray(), core.fromEuler(code(s), angles, 1));
    const e = core.toEuler(ha, code(s), 0);
    assert.deepEqual(a.toEuler(s), { sequence: s, angles: e.slice(0, 3), gimbalLock: e[3] === 1, lockDistance: e[4] });
  }
});

test("issue 13: a · a⁻¹ is exactly the identity, in the formulas and in the core alike", () => {
  const identity = [0, 0, 0, 1];
  for (let i = 0; i < 2000; i++) {
    const a = held(...randomUnit());
    const qa = doubles(a);
    const inverse = F.inverse(qa);
    assert.deepEqual([...F.difference(qa, qa)], identity);
    assert.deepEqual([...F.compose(qa, inverse)], identity);
    assert.deepEqual([...F.compose(inverse, qa)], identity);
    assert.deepEqual(core.difference(a, a), identity);
    assert.deepEqual(core.compose(a, core.inverse(a)), identity);
    checkPair(a, a);
    checkPair(a, core.inverse(a));
  }
});
