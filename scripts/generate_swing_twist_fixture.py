#!/usr/bin/env python3
"""Write the swing-twist accuracy fixture ``tests/fixtures/swing_twist.json``.

    python3 scripts/generate_swing_twist_fixture.py      # needs mpmath

Deterministic (``random.Random(20261223)``, mpmath at 40 digits, the helpers of
``generate_accuracy_fixture.py``); the fixture is data: edit this script, never
the JSON.  Each case is an f64 quaternion ``[w, x, y, z]`` and an f64 axis (any
length) with the exact swing-twist decomposition of the rotation they denote:
``q`` normalised exactly and made canonical (w >= 0), ``n`` the exact unit
axis, ``t = v.n``; the twist is ``(w, t n)/sqrt(w^2 + t^2)`` (the identity when
``t`` is exactly 0), the swing ``q twist^-1``, the twist angle ``2 atan2(t, w)``
taken in (-pi, pi].  Swing and twist are stored as canonical double-double
quaternions (``*_hi``, ``*_lo``), the angle rounded to f64.

Categories: ``perpendicular`` (the rotation axis perpendicular to the axis;
exactly in f64 for coordinate-aligned axes, to rounding otherwise),
``parallel`` (the rotation axis along the axis, either sign, angles from 1e-12
to pi - 1e-12), ``near_perpendicular`` and ``near_parallel`` (1e-12 rad off),
``half_turn`` (w exactly 0, axis perpendicular, parallel or at random),
``extreme`` (axes of length 1e-314, 1e300 and subnormal; quaternions whose w
and v.n are subnormal) and ``random``.
"""
import json
import math
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402
from generate_accuracy_fixture import mp, mpf  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
OUTPUT = ROOT / "tests" / "fixtures" / "swing_twist.json"
SEED = 20261223


def exact_unit(v):
    return base.unit_vector([base.exact(c) for c in v])


def decompose(qf, af):
    """The exact (swing, twist, angle) of f64 quaternion qf (w, x, y, z) about f64 axis af."""
    q = base.qnormalize(tuple(base.exact(c) for c in qf))
    if q[0] < 0:
        q = base.qneg(q)
    n = exact_unit(af)
    w, v = q[0], q[1:]
    t = sum(a * b for a, b in zip(v, n))
    if t == 0:
        return q, (mpf(1), mpf(0), mpf(0), mpf(0)), mpf(0)
    m = mp.sqrt(w * w + t * t)
    twist = (w / m, t * n[0] / m, t * n[1] / m, t * n[2] / m)
    swing = base.qmul(q, base.qconj(twist))
    angle = 2 * mp.atan2(t, w)
    if angle <= -mp.pi:
        angle += 2 * mp.pi
    # self-checks: r = swing twist, swing perpendicular to n, twist along n
    product = base.qmul(swing, twist)
    assert base.angle_between(product, q) < mpf("1e-35")
    assert abs(sum(a * b for a, b in zip(swing[1:], n))) < mpf("1e-35")
    return swing, twist, angle


def f64_quat(q):
    return [base.f64(c) for c in base.clean(q)]


def axis_angle_input(axis, angle):
    return f64_quat(base.axis_angle_quat(exact_unit(axis), mpf(angle)))


def perpendicular_to(a, rng):
    """An exact unit vector perpendicular to a (via a random vector)."""
    n = exact_unit(a)
    r = base.rand_unit_vector(rng)
    c = (n[1] * r[2] - n[2] * r[1], n[2] * r[0] - n[0] * r[2], n[0] * r[1] - n[1] * r[0])
    return base.unit_vector(c)


def rotate_towards(n, p, delta):
    """Unit vector at angle delta from n towards p (both unit, perpendicular)."""
    return tuple(mp.cos(delta) * a + mp.sin(delta) * b for a, b in zip(n, p))


def cases():
    rng = random.Random(SEED)
    out = []

    def add(category, qf, af):
        swing, twist, angle = decompose(qf, af)
        sh, sl = zip(*(base.split_dd(c) for c in base.canonical(swing)))
        th, tl = zip(*(base.split_dd(c) for c in base.canonical(twist)))
        out.append({"category": category, "quaternion": qf, "axis": list(af),
                    "swing_hi": list(sh), "swing_lo": list(sl),
                    "twist_hi": list(th), "twist_lo": list(tl), "twist_angle": base.f64(angle)})

    axes = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, -3.0, 0.0], [1.0, 1.0, 0.0], [1.0, 2.0, 3.0], [-0.3, 0.1, 2e-7]]
    angles = [1e-12, 1e-6, 0.3, 1.0, 2.0, 3.0, base.PI - 1e-12, base.PI]
    # perpendicular: exactly in f64 for aligned axes
    for axis, perp in [([0.0, 0.0, 1.0], [1.0, 2.0, 0.0]), ([1.0, 0.0, 0.0], [0.0, -0.5, 0.7]),
                       ([0.0, 2.0, 0.0], [3.0, 0.0, 1.0]), ([1.0, 1.0, 0.0], [1.0, -1.0, 0.0]),
                       ([1.0, 1.0, 0.0], [1.0, -1.0, 5.0])]:
        for angle in angles:
            add("perpendicular", axis_angle_input(perp, angle), axis)
    for axis in axes:
        for _ in range(6):
            p = perpendicular_to(axis, rng)
            add("perpendicular", f64_quat(base.axis_angle_quat(p, mpf(rng.uniform(0, math.pi)))), axis)
    # parallel: the rotation axis along the axis (either sign)
    for axis in axes:
        for angle in angles + [rng.uniform(0, math.pi) for _ in range(4)]:
            sign = rng.choice([1.0, -1.0])
            add("parallel", axis_angle_input([sign * c for c in axis], angle), axis)
    # near perpendicular / near parallel: 1e-12 rad off
    for axis in axes:
        for _ in range(6):
            n = exact_unit(axis)
            p = perpendicular_to(axis, rng)
            angle = mpf(rng.uniform(0, math.pi))
            near_perp = rotate_towards(p, n, mpf("1e-12") * rng.choice([1, -1]))
            add("near_perpendicular", f64_quat(base.axis_angle_quat(near_perp, angle)), axis)
            near_par = rotate_towards(n, p, mpf("1e-12"))
            add("near_parallel", f64_quat(base.axis_angle_quat(near_par, angle)), axis)
    # half turns: w = 0 exactly
    for axis in axes:
        n = exact_unit(axis)
        for rot_axis in [n, perpendicular_to(axis, rng), base.rand_unit_vector(rng), base.rand_unit_vector(rng),
                         rotate_towards(perpendicular_to(axis, rng), n, mpf("1e-12"))]:
            add("half_turn", f64_quat(base.half_turn_quat(rot_axis)), axis)
    # random
    for _ in range(300):
        q = base.rand_quat(rng)
        axis = [base.f64(c * rng.choice([1e-3, 1.0, 1e3])) for c in base.rand_unit_vector(rng)]
        add("random", f64_quat(q), axis)
    # extreme: axes of any length (1e-314, subnormal, 1e300: the scaling of the axis) and
    # quaternions whose w and v.n are subnormal (|q| = 1 to far below an ulp, so the f64
    # input is its own normalisation): cases the fuzzer found
    for _ in range(4):
        q = base.rand_quat(rng)
        n = base.rand_unit_vector(rng)
        for scale in ["1e-314", "1e-300", "1e300"]:
            add("extreme", f64_quat(q), [base.f64(c * mpf(scale)) for c in n])
        for axis in [[5e-324, 0.0, 0.0], [5e-324, -1e-323, 0.0], [1e-310, 2e-310, -3e-310]]:
            add("extreme", f64_quat(q), axis)
    for qf in [[2.860996e-317, 5.0172468479752e-310, 1.0, 0.0], [5e-324, 1e-320, 0.0, 1.0],
               [1e-310, -3e-309, 0.0, 1.0], [0.0, 4e-320, 1.0, 0.0]]:
        for axis in [[1.0, 0.0, 0.0], [1.3530453843e-314, 0.0, 0.0], [-3.0, 0.0, 0.0], [1.0, 1e-300, 0.0]]:
            add("extreme", qf, axis)
    return out


def main():
    mp.dps = base.DIGITS
    data = {"generator": "scripts/generate_swing_twist_fixture.py", "digits": base.DIGITS, "seed": SEED,
            "cases": cases()}
    OUTPUT.write_text(json.dumps(data) + "\n", encoding="utf-8")
    assert json.loads(OUTPUT.read_text(encoding="utf-8")) == data
    print(f"{len(data['cases'])} cases -> {OUTPUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
