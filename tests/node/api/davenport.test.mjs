// Davenport angles (js/src/davenport.ts, Rotation.fromDavenport / toDavenport):
// values against scipy 1.17.1 and toEuler, degrees, ranges, gimbal lock and bad input.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { Rotation } from "../../../pkg/dist/node.js";
import { close, rangeError, SEQUENCES, typeError } from "./common.mjs";

const X = [1, 0, 0], Y = [0, 1, 0], Z = [0, 0, 1];
const xyzw = (r) => r.toQuaternionArray();
const coordinate = { x: X, y: Y, z: Z };
/** The Davenport axes and order of an Euler sequence. */
const davenportOf = (sequence) => [
  [...sequence.toLowerCase()].map((c) => coordinate[c]),
  sequence === sequence.toUpperCase() ? "intrinsic" : "extrinsic",
];

test("fromDavenport matches scipy's from_davenport", () => {
  // Rotation.from_davenport(axes, order, angles).as_quat() in scipy 1.17.1.
  const cases = [
    [[Z, Y, [1, 0, 1]], "extrinsic", [0.3, -0.2, 1.1],
      [0.38738474801938116, -0.14462446596200568, 0.45389934706256707, 0.7892985516161426]],
    [[Z, Y, [1, 0, 1]], "intrinsic", [0.3, -0.2, 1.1],
      [0.33985488688713306, -0.03471294515977475, 0.5268666973584549, 0.7782706152180376]],
    [[[2, 0, 0], Y, [1, 0, 1]], "extrinsic", [Math.PI / 2, Math.PI / 4, Math.PI / 6],
      [0.7010573846499778, 0.43045933457687935, -0.09229595564125723, 0.560985526796931]],
    [[[1, 2, 2], [2, 1, -2], [-2, 2, -1]], "intrinsic", [-2.5, 0.7, 3.0],
      [0.43121160033155703, 0.5104477038660378, -0.658862804457761, 0.3455423306332256]],
  ];
  for (const [axes, order, angles, scipy] of cases) {
    close(xyzw(Rotation.fromDavenport(axes, order, angles)), scipy, 1e-15);
  }
});

test("toDavenport matches scipy's as_davenport, ranges included", () => {
  // Rotation.from_rotvec(v).as_davenport(axes, order) in scipy 1.17.1; λ = −π/4 here, so
  // the middle angle lies in [−3π/4, π/4] for extrinsic (scipy's documented range is wrong).
  const axes = [Z, Y, [1, 0, 1]];
  const cases = [
    ["extrinsic", [1.0, -2.0, 0.5], [1.0306189976129345, -1.6528457761610262, 1.6614914267869838]],
    ["extrinsic", [2.0, 1.0, -1.5], [-2.426012811998943, -1.5089757965035182, 1.2696151569677139]],
    ["intrinsic", [1.0, -2.0, 0.5], [-2.218411067604462, 0.6196722450527663, 3.129598243671065]],
    ["intrinsic", [2.0, 1.0, -1.5], [-2.4048397903302554, 1.8828684029616998, -0.15608524413672087]],
  ];
  for (const [order, vector, scipy] of cases) {
    const d = Rotation.fromRotationVector(vector).toDavenport(axes, order);
    assert.deepEqual(Object.keys(d), ["angles", "gimbalLock"]);
    close(d.angles, scipy, 1e-14);
    assert.equal(d.gimbalLock, false);
  }
});

test("with the coordinate axes it is fromEuler and toEuler, all 24 sequences", () => {
  for (const sequence of SEQUENCES) {
    const [axes, order] = davenportOf(sequence);
    for (const angles of [[0.3, -0.7, 1.1], [-2.9, 0.2, 3.0], [0.5, sequence[0] === sequence[2] ? 0 : Math.PI / 2, -0.25]]) {
      const r = Rotation.fromEuler(sequence, angles);
      assert.deepEqual(xyzw(Rotation.fromDavenport(axes, order, angles)), xyzw(r), sequence);
      const d = r.toDavenport(axes, order);
      const e = r.toEuler(sequence);
      assert.deepEqual(d.angles, e.angles, sequence);
      assert.equal(d.gimbalLock, e.gimbalLock, sequence);
    }
  }
  // Vec3Like axes: three.js-style objects and typed arrays.
  const r = Rotation.fromDavenport([{ x: 0, y: 0, z: 1 }, new Float64Array(Y), [1, 0, 0]], "intrinsic", { x: 0.1, y: 0.2, z: 0.3 });
  assert.ok(r.equals(Rotation.fromEuler("ZYX", [0.1, 0.2, 0.3]), 0));
});

test("degrees in and out, reduced like fromEuler", () => {
  const axes = [Z, Y, [1, 0, 1]];
  const radians = Rotation.fromDavenport(axes, "extrinsic", [0.5, -0.25, 1]);
  const degrees = Rotation.fromDavenport(axes, "extrinsic", [0.5 * 180 / Math.PI + 720, -0.25 * 180 / Math.PI, 180 / Math.PI - 360], { degrees: true });
  assert.ok(degrees.angleTo(radians) < 1e-15);
  const d = radians.toDavenport(axes, "extrinsic", { degrees: true });
  close(d.angles, [0.5, -0.25, 1].map((a) => (a * 180) / Math.PI), 1e-12);
  // scipy's documentation example: from_davenport([e1, e2, e3], 'extrinsic', [90, 45, 30], degrees=True).
  close(xyzw(Rotation.fromDavenport([[2, 0, 0], Y, [1, 0, 1]], "extrinsic", [90, 45, 30], { degrees: true })),
    [0.7010573846499778, 0.43045933457687935, -0.09229595564125723, 0.560985526796931], 1e-15);
});

test("round trips with non-orthogonal first and third axes; lock sets the third angle to 0", () => {
  for (const third of [[1, 0, 1], [1, 0, -1], [-1, 0, 0.2], [3, 0, 0.001], X]) {
    const axes = [X, Y, third];
    for (const order of ["intrinsic", "extrinsic"]) {
      for (const v of [[0.1, 0.2, 0.3], [1, -2, 0.5], [-0.3, 0.2, -2.9]]) {
        const r = Rotation.fromRotationVector(v);
        const d = r.toDavenport(axes, order);
        assert.ok(Rotation.fromDavenport(axes, order, d.angles).angleTo(r) < 2e-15, `${third} ${order}`);
      }
    }
  }
  // At lock: λ = −π/4 for extrinsic [x, y, (1, 0, −1)], so the middle angle lies in
  // [−3π/4, π/4] and π/4 is an end.
  const axes = [X, Y, [1, 0, -1]];
  const r = Rotation.fromDavenport(axes, "extrinsic", [0.4, Math.PI / 4, 0.9]);
  const d = r.toDavenport(axes, "extrinsic");
  assert.equal(d.gimbalLock, true);
  assert.equal(d.angles[2], 0);
  assert.ok(Rotation.fromDavenport(axes, "extrinsic", d.angles).angleTo(r) < 2e-15);
  assert.equal(Rotation.fromDavenport(axes, "extrinsic", [0.4, Math.PI / 4 - 1e-10, 0.9]).toDavenport(axes, "extrinsic").gimbalLock, false);
});

test("bad input: classes, codes and messages", () => {
  const F = "fromDavenport: ";
  const axes = [Z, Y, X];
  let e = typeError(() => Rotation.fromDavenport(axes, "e", [0, 0, 0]),
    `${F}order "e" is not known; use "intrinsic" (rotating axes) or "extrinsic" (fixed axes)`);
  assert.equal(e.code, "unknown-option-value");
  e = typeError(() => Rotation.fromDavenport(axes, 1, [0, 0, 0]), `${F}order must be a string, got the number 1`);
  assert.equal(e.code, "wrong-type");
  e = typeError(() => Rotation.fromDavenport(Z, "intrinsic", [0, 0, 0]), `${F}axes[0] must be an array of 3 numbers or an object {x, y, z}, got the number 0`);
  assert.equal(e.code, "wrong-type");
  e = typeError(() => Rotation.fromDavenport([Z, Y], "intrinsic", [0, 0, 0]), `${F}axes needs 3 axes, got 2`);
  assert.equal(e.code, "wrong-length");
  e = typeError(() => Rotation.fromDavenport("zyx", "intrinsic", [0, 0, 0]),
    `${F}axes must be an array of 3 axes, each [x, y, z] or {x, y, z}, got a string`);
  assert.equal(e.code, "wrong-type");
  e = typeError(() => Rotation.fromDavenport([Z, [0, 1], X], "intrinsic", [0, 0, 0]), `${F}axes[1] needs 3 numbers, got 2`);
  assert.equal(e.code, "wrong-length");
  e = typeError(() => Rotation.fromDavenport(axes, "intrinsic", [0, 0]), `${F}angles needs 3 numbers, got 2`);
  e = typeError(() => Rotation.fromDavenport(axes, "intrinsic", [0, 0, 0], { degree: true }),
    `${F}unknown option "degree"; the options here are degrees`);
  assert.equal(e.code, "unknown-option");
  e = rangeError(() => Rotation.fromDavenport([Z, [0, 0, 0], X], "intrinsic", [0, 0, 0]),
    `${F}axes[1] has zero length; give a non-zero axes[1] (it is normalised)`);
  assert.equal(e.code, "zero-length");
  e = rangeError(() => Rotation.fromDavenport(axes, "intrinsic", [0, NaN, 0]), `${F}angles[1] is NaN; every number must be finite`);
  assert.equal(e.code, "non-finite");
  e = rangeError(() => Rotation.fromDavenport([Z, [0, 1, 0.001], X], "intrinsic", [0, 0, 0]),
    `${F}axes[0] and axes[1] are not perpendicular: the angle between them is 90° − 1.0e-3 rad ` +
    "(more than the tolerance 1e-7 rad); give a second axis perpendicular to the first and to the third " +
    "(the first and third may make any angle)");
  assert.equal(e.code, "not-orthogonal");
  // Either sign of the deviation is refused, and the second pair is checked too.
  e = rangeError(() => Rotation.identity().toDavenport([Z, Y, [1, -0.001, 0]], "extrinsic"),
    "toDavenport: axes[1] and axes[2] are not perpendicular: the angle between them is 90° + 1.0e-3 rad " +
    "(more than the tolerance 1e-7 rad); give a second axis perpendicular to the first and to the third " +
    "(the first and third may make any angle)");
  assert.equal(e.code, "not-orthogonal");
  typeError(() => Rotation.identity().toDavenport(axes, "fixed"),
    'toDavenport: order "fixed" is not known; use "intrinsic" (rotating axes) or "extrinsic" (fixed axes)');
  typeError(() => Rotation.prototype.toDavenport.call({}, axes, "intrinsic"), "toDavenport: called on an object, not on a Rotation");
});

test("opposite first and third axes: λ = π and the middle angle in [−π, 0], as scipy", () => {
  // The unit third axis is the first negated only to rounding: the sine of λ is −0.
  const axes = [[68, 34, 0], [-4, 8, -2], [-204, -102, 0]];
  const r = Rotation.fromQuaternion({ w: -4.822150334070279e-11, x: -0.4117123090814636, y: 0.8234246182521171, z: 0.39046750518726225 });
  for (const order of ["intrinsic", "extrinsic"]) {
    const d = r.toDavenport(axes, order);
    assert.ok(d.angles[1] >= -Math.PI && d.angles[1] <= 0, `${order}: ${d.angles}`);
    assert.ok(Rotation.fromDavenport(axes, order, d.angles).angleTo(r) < 1e-15);
  }
  // scipy 1.17.1: as_davenport([x, y, −x], order) of from_davenport(…, [0.3, −3, 0.2]) is [0.3, −3, 0.2].
  for (const order of ["intrinsic", "extrinsic"]) {
    const axes = [X, Y, [-1, 0, 0]];
    close(Rotation.fromDavenport(axes, order, [0.3, -3, 0.2]).toDavenport(axes, order).angles, [0.3, -3, 0.2], 1e-14);
  }
});

test("every case of the mpmath fixture through the JS API is within 2e-15 rad", () => {
  // tests/fixtures/davenport.json (scripts/generate_davenport_fixture.py): both directions,
  // near and at lock, degrees, non-orthogonal first/third axes, lengths 1e-300 … 1e300.
  const url = new URL("../../fixtures/davenport.json", import.meta.url);
  const cases = JSON.parse(readFileSync(url, "utf8")).cases;
  assert.ok(cases.length >= 500);
  /** The geodesic angle from a rotation to the double-double truth [w, x, y, z]. */
  const error = (r, hi, lo) => {
    let o = [r.w, r.x, r.y, r.z];
    if (o.reduce((s, c, i) => s + c * hi[i], 0) < 0) o = o.map((c) => -c);
    const difference = Math.hypot(...o.map((c, i) => (c - hi[i]) - lo[i]));
    const sum = Math.hypot(...o.map((c, i) => (c + hi[i]) + lo[i]));
    return 4 * Math.atan2(difference, sum);
  };
  let worst = 0;
  for (const [index, c] of cases.entries()) {
    const axes = [c.axes.slice(0, 3), c.axes.slice(3, 6), c.axes.slice(6, 9)];
    const options = { degrees: c.degrees === true };
    let r;
    if (c.operation === "davenport_to_quaternion") {
      r = Rotation.fromDavenport(axes, c.order, c.input, options);
    } else {
      const [w, x, y, z] = c.input;
      const d = Rotation.fromQuaternion({ w, x, y, z }).toDavenport(axes, c.order, options);
      assert.equal(d.gimbalLock, c.gimbal_lock, `case ${index}`);
      if (d.gimbalLock) assert.equal(d.angles[2], 0, `case ${index}`);
      r = Rotation.fromDavenport(axes, c.order, d.angles, options);
    }
    const e = error(r, c.truth_hi, c.truth_lo);
    worst = Math.max(worst, e);
    assert.ok(e <= 2e-15, `case ${index} (${c.category} ${c.axes_family} ${c.operation}): ${e} rad`);
  }
  assert.ok(worst > 0);
});
