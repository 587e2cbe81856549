#!/usr/bin/env python3
"""Write the high-precision Davenport-angle fixture ``tests/fixtures/davenport.json``.

Run it from anywhere with

    python3 scripts/generate_davenport_fixture.py            # rewrites tests/fixtures/davenport.json
    python3 scripts/generate_davenport_fixture.py --output /tmp/davenport.json

It needs Python 3.11+ and ``mpmath`` and imports the helpers of
``scripts/generate_accuracy_fixture.py``.  Deterministic: every random choice comes
from ``random.Random(20261223)``, every computation is mpmath at 40 digits, so a
second run reproduces the committed file byte for byte.  The fixture is data:
edit this script, never the JSON.  ``tests/davenport_accuracy.rs`` reads it.

What the file holds
-------------------
``{"generator", "digits", "seed", "cases"}``; each case is a conversion of plain f64
inputs and the exact rotation they denote:

``category``
    the angles: ``random`` (middle angle anywhere in its range, more than 1e-6
    from its ends), ``near_lock`` (1e-10 to 1e-9 inside an end) or ``at_lock`` (the
    exact end: the f64 middle angle nearest it for ``davenport_to_quaternion``, the
    exact rotation rounded to f64 for ``quaternion_to_davenport``), or ``degrees``
    (the angles in degrees, ``"degrees": true``: in (−180, 180), whole multiples of
    45°, huge such as 1e20 or 720000.5, the middle one also at an end of its range
    plus whole turns; the truth uses the exact value times π/180).
``axes_family``
    ``coordinate`` (the Euler sequences' axes, scaled by a random integer),
    ``integer`` (small integer axes, the second exactly perpendicular to the first and
    third, those two at any angle, parallel and opposite included), ``random`` (unit
    axes at a random angle λ between the first and third, rounded to f64 and scaled),
    ``near_parallel`` (λ of 1e-9 to 1e-6), ``near_opposite`` (π − λ of 1e-9 to 1e-6) and
    ``scaled`` (random axes at any λ, each of length 1e-300 to 1e300).
``operation``
    ``davenport_to_quaternion`` (input: 3 angles, radians) or
    ``quaternion_to_davenport`` (input: a quaternion ``[w, x, y, z]``).
``order``
    ``"intrinsic"`` (R = R(n0, a) R(n1, b) R(n2, c)) or ``"extrinsic"``
    (R = R(n2, c) R(n1, b) R(n0, a)).
``axes``
    the three axes, 9 f64s, axis by axis, of any non-zero length.
``gimbal_lock``
    (``quaternion_to_davenport`` only) true exactly for the ``at_lock`` cases, whose
    exact middle angle is asserted to be within 2.5e-16 of an end of its range (and
    every other case more than 1e-13 from both ends).
``middle_range``
    (``quaternion_to_davenport`` only) the ends of the middle angle's range (below),
    in radians.
``truth_hi``, ``truth_lo``
    the exact rotation, a canonical unit quaternion ``[w, x, y, z]`` as a
    double-double: for ``davenport_to_quaternion`` the product of the three rotations
    about the exactly normalised f64 axes, for ``quaternion_to_davenport`` the exact
    normalisation of the input.

The range of the middle angle is scipy 1.17's: with λ = atan2(e3·(e1×e2), e3·e1) for
the extrinsic form (e1, e2, e3) (the given axes, or reversed for intrinsic; e1 and e3
first made exactly perpendicular to e2), it is [−λ, π − λ] for λ ≥ 0 and
[−(π − |λ|), |λ|] for λ < 0.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
from collections import Counter
from pathlib import Path

from mpmath import mp, mpf

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402
from exact_algebra import canonical, f64, qmul, qnorm, qnormalize, split_dd  # noqa: E402

DIGITS = 40
SEED = 20261223
mp.dps = DIGITS

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "davenport.json"
GENERATOR = "scripts/generate_davenport_fixture.py"

CATEGORIES = ("random", "near_lock", "at_lock", "degrees")
FAMILIES = ("coordinate", "integer", "random", "near_parallel", "near_opposite", "scaled")
OPERATIONS = ("davenport_to_quaternion", "quaternion_to_davenport")
ORDERS = ("intrinsic", "extrinsic")
PER_CELL = 12  # cases per (category, family, operation)
AT_LOCK_MAX = mpf("2.5e-16")
NOT_LOCK_MIN = mpf("1e-13")
UNIT_TOL = mpf("1e-35")


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(v):
    n = mp.sqrt(dot(v, v))
    assert n > 0
    return tuple(c / n for c in v)


def exact_axes(axes9):
    return [unit([base.exact(c) for c in axes9[3 * i:3 * i + 3]]) for i in range(3)]


def frame(axes9, order):
    """The solve frame of the extrinsic form: u1, u2, w, λ (u2 flipped when λ < 0)."""
    n = exact_axes(axes9)
    e1, e2, e3 = (n[0], n[1], n[2]) if order == "extrinsic" else (n[2], n[1], n[0])
    u2 = e2

    def perp(v):
        d = dot(v, u2)
        return unit(tuple(v[i] - d * u2[i] for i in range(3)))

    u1, u3 = perp(e1), perp(e3)
    w = cross(u1, u2)
    sin = dot(u3, w)
    if abs(sin) < mpf("1e-30"):
        # Parallel or opposite f64 axes (the integer family): λ is exactly 0 or
        # π, not ± the 40-digit rounding of the normalisation.
        sin = mpf(0)
    lam = mp.atan2(sin, dot(u3, u1))
    return u1, u2, w, lam


def middle_range(lam):
    if lam >= 0:
        return -lam, mp.pi - lam
    return -(mp.pi - abs(lam)), abs(lam)


def davenport_quat(axes9, order, angles):
    """The exact rotation of Davenport angles about the exactly normalised axes."""
    n = exact_axes(axes9)
    factors = [base.axis_angle_quat(n[i], mpf(angles[i])) for i in range(3)]
    sequence = factors if order == "intrinsic" else factors[::-1]
    q = (mpf(1), mpf(0), mpf(0), mpf(0))
    for f in sequence:
        q = qmul(q, f)
    return q


def lock_distance(q, axes9, order):
    """Distance of the exact middle angle of unit q from the nearer end of its range."""
    u1, u2, w, lam = frame(axes9, order)
    if lam < 0:
        u2, w, lam = tuple(-c for c in u2), tuple(-c for c in w), -lam
    turn = (mp.cos(lam / 2),) + tuple(mp.sin(lam / 2) * c for c in u2)
    t = qmul(turn, q)
    v = t[1:]
    a, b, c, d = t[0], dot(v, u1), dot(v, u2), dot(v, w)
    half = mp.atan2(mp.hypot(c, d), mp.hypot(a, b))
    return 2 * min(half, mp.pi / 2 - half)


# ---------------------------------------------------------------------------
# axis sets


def rint(rng, limit=9):
    return rng.randint(-limit, limit)


def integer_axes(rng):
    """Integer axes: e2 ⟂ e1 and e3 exactly; e3 = p e1 + s (e2 × e1), any λ."""
    while True:
        e2 = (rint(rng), rint(rng), rint(rng))
        u = (rint(rng), rint(rng), rint(rng))
        e1 = cross(u, e2)
        if dot(e1, e1) == 0 or dot(e2, e2) == 0:
            continue
        p, s = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1), (rint(rng, 3), rint(rng, 3))])
        e3 = tuple(p * e1[i] + s * cross(e2, e1)[i] for i in range(3))
        if dot(e3, e3) == 0:
            continue
        k = rng.choice([1, 1, 2, 3])
        return [float(c) for c in (*e1, *e2, *(k * c for c in e3))]


def coordinate_axes(rng):
    sequence = rng.choice(base.SEQUENCES).lower()
    idx = base.AXIS_INDEX
    axes = []
    for letter in sequence:
        v = [0.0, 0.0, 0.0]
        v[idx[letter]] = float(rng.choice([1, 1, 1, 2, 5, -1]))
        axes += v
    return axes


def real_axes(rng, lam, exponents=(-3, 3)):
    """Unit e1, e2 ⟂ e1, e3 at λ from e1 (about −e2 for the extrinsic form), rounded, scaled."""
    e2 = base.rand_unit_vector(rng)
    v = base.rand_unit_vector(rng)
    d = dot(v, e2)
    e1 = unit(tuple(v[i] - d * e2[i] for i in range(3)))
    w = cross(e1, e2)
    e3 = tuple(mp.cos(lam) * e1[i] + mp.sin(lam) * w[i] for i in range(3))
    scales = [mpf(10) ** rng.uniform(*exponents) for _ in range(3)]
    return [f64(c * scales[i]) for i, axis in enumerate((e1, e2, e3)) for c in axis]


def axes_for(rng, family):
    if family == "coordinate":
        return coordinate_axes(rng)
    if family == "integer":
        return integer_axes(rng)
    if family == "random":
        while True:
            lam = mpf(rng.uniform(-math.pi, math.pi))
            if abs(lam) > 1e-3 and abs(abs(lam) - mp.pi) > 1e-3:
                return real_axes(rng, lam)
    if family == "scaled":
        # Lengths from 1e-300 to 1e300 (each axis its own), any λ: the
        # normalisation must neither overflow nor underflow.
        lam = mpf(rng.uniform(-math.pi, math.pi))
        side = rng.choice([(-300, -150), (150, 300), (-300, 300)])
        return real_axes(rng, lam, side)
    small = mpf(10) ** rng.uniform(-9, -6) * rng.choice([1, -1])
    if family == "near_parallel":
        return real_axes(rng, small)
    return real_axes(rng, mp.pi - small if small > 0 else -mp.pi - small)


def check_axes(axes9):
    """The fixture's axes pass the core's check easily: |deviation| < 1e-12."""
    n = exact_axes(axes9)
    for a, b in ((0, 1), (1, 2)):
        assert abs(dot(n[a], n[b])) < mpf("1e-12"), axes9


# ---------------------------------------------------------------------------
# cases


def draw_angles(rng, category, lam):
    """(first, middle (exact), third); first and third f64 in (−π, π)."""
    low, high = middle_range(lam)
    first = rng.uniform(-math.pi, math.pi)
    third = rng.uniform(-math.pi, math.pi)
    if category == "random":
        margin = mpf("1e-6")
        middle = low + margin + (high - low - 2 * margin) * mpf(rng.random())
    elif category == "near_lock":
        offset = mpf(10) ** rng.uniform(-10, -9)
        middle = low + offset if rng.random() < 0.5 else high - offset
    else:
        middle = low if rng.random() < 0.5 else high
    return first, middle, third


SPECIAL_DEGREES = (1e20, -1e20, 720000.5, -3.6e9 + 0.25, 1e15 + 0.5, 7.2e17 + 90.0, -2.5e-300)


def degree_angles(rng, lam):
    """(first, middle, third) in degrees, each an f64 taken exactly: in (−180, 180),
    whole multiples of 45°, huge (reduced modulo 360 first) or subnormal-small; the middle in its
    range, at an end of it (the f64 nearest; exact for the coordinate axes), or at
    an end plus many whole turns."""

    def outer():
        r = rng.random()
        if r < 0.5:
            return rng.uniform(-180, 180)
        if r < 0.7:
            return float(45 * rng.randint(-8, 8))
        if r < 0.85:
            return rng.choice(SPECIAL_DEGREES)
        return rng.uniform(-1e12, 1e12)

    low, high = (x * 180 / mp.pi for x in middle_range(lam))
    r = rng.random()
    if r < 0.5:
        middle = f64(low + mpf("1e-4") + (high - low - mpf("2e-4")) * mpf(rng.random()))
    else:
        end = low if rng.random() < 0.5 else high
        turns = 0 if r < 0.8 else 360 * rng.choice([1, -1, 7, -1000, 10**6])
        middle = f64(end + turns)
    return outer(), middle, outer()


def make_case(rng, category, family, operation):
    order = rng.choice(ORDERS)
    axes9 = axes_for(rng, family)
    check_axes(axes9)
    lam = frame(axes9, order)[3]
    case = {"category": category, "axes_family": family, "operation": operation, "order": order,
            "axes": axes9}
    if category == "degrees":
        case["degrees"] = True
        degrees = degree_angles(rng, lam)
        exact = [mpf(a) * mp.pi / 180 for a in degrees]
        first, middle, third = exact
    else:
        first, middle, third = draw_angles(rng, category, lam)
    if operation == "davenport_to_quaternion":
        if category == "degrees":
            angles = list(degrees)
            q = davenport_quat(axes9, order, exact)
        else:
            angles = [first, f64(middle), third]
            q = davenport_quat(axes9, order, [mpf(a) for a in angles])
        case["input"] = angles
    else:
        exact_q = davenport_quat(axes9, order, [mpf(first), middle, mpf(third)])
        inputs = base.maybe_negate(rng, base.rounded(exact_q))
        q = qnormalize(tuple(base.exact(c) for c in inputs))
        d = lock_distance(q, axes9, order)
        if category == "degrees":
            if NOT_LOCK_MIN >= d >= AT_LOCK_MAX:
                return None  # neither clearly at lock nor clearly off it: draw again
            locked = d < AT_LOCK_MAX
        elif category == "at_lock":
            if d >= AT_LOCK_MAX:
                return None  # the rounding moved it too far: draw again
            locked = True
        else:
            assert d > NOT_LOCK_MIN, (category, family, d)
            locked = False
        case["gimbal_lock"] = locked
        case["middle_range"] = [f64(x) for x in middle_range(lam)]
        case["input"] = inputs
    q = canonical(base.clean(q))
    assert abs(qnorm(q) - 1) < UNIT_TOL
    hi, lo = zip(*(split_dd(c) for c in q))
    case["truth_hi"] = list(hi)
    case["truth_lo"] = list(lo)
    return case


def self_checks():
    # Coordinate axes are the Euler sequences.
    for seq in base.SEQUENCES:
        axes = []
        for letter in seq.lower():
            v = [0.0, 0.0, 0.0]
            v[base.AXIS_INDEX[letter]] = 1.0
            axes += v
        order = "intrinsic" if seq.isupper() else "extrinsic"
        angles = [mpf("0.3"), mpf("-0.7"), mpf("1.1")]
        q = davenport_quat(axes, order, angles)
        assert base.angle_between(q, base.euler_quat(seq, angles)) < UNIT_TOL
        # At the Euler lock the distance is 0.
        middle = mpf(0) if seq[0] == seq[2] else mp.pi / 2
        assert lock_distance(davenport_quat(axes, order, [angles[0], middle, angles[2]]), axes, order) < UNIT_TOL
    # scipy's documentation example: from_davenport([e1, e2, e3], 'extrinsic', [90, 45, 30], degrees=True)
    q = davenport_quat([2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0], "extrinsic", [mp.pi / 2, mp.pi / 4, mp.pi / 6])
    scipy = (0.560985526796931, 0.7010573846499778, 0.43045933457687935, -0.09229595564125723)
    assert max(abs(a - b) for a, b in zip(canonical(q), scipy)) < 1e-15


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args()
    self_checks()
    rng = random.Random(SEED)
    cases = []
    for category in CATEGORIES:
        for family in FAMILIES:
            for operation in OPERATIONS:
                made = 0
                while made < PER_CELL:
                    case = make_case(rng, category, family, operation)
                    if case is not None:
                        cases.append(case)
                        made += 1
    header = {"generator": GENERATOR, "digits": DIGITS, "seed": SEED}
    text = (json.dumps(header)[:-1] + ', "cases": [\n'
            + ",\n".join(json.dumps(c, allow_nan=False) for c in cases) + "\n]}\n")
    args.output.write_text(text, encoding="utf-8")
    counts = Counter((c["category"], c["operation"]) for c in cases)
    for key, n in sorted(counts.items()):
        print(f"{key[0]:<10} {key[1]:<26} {n}")
    locked = Counter((c["category"], c.get("gimbal_lock")) for c in cases if "gimbal_lock" in c)
    print("gimbal_lock:", dict(sorted(locked.items(), key=str)))
    print(f"{len(cases)} cases -> {args.output}")


if __name__ == "__main__":
    main()
