#!/usr/bin/env python3
"""Writes tests/fixtures/rodrigues.json: modified Rodrigues parameters and Rodrigues (Gibbs) vectors, both directions, with their exact rotations.

mpmath at 40 digits, seed 20261223: running it again reproduces the committed
file byte for byte. Operations (``input`` is what the f64 code is given):

``modified_rodrigues_to_quaternion``  input p (3): the rotation of
    ``(1 − |p|², 2p)`` normalised (axis · tan(θ/4); any length, |p| > 1 is
    the shadow set).
``quaternion_to_modified_rodrigues``  input w, x, y, z (4, not necessarily
    unit): the rotation of the normalised quaternion; the output must be
    the |p| <= 1 set.
``rodrigues_to_quaternion``  input g (3): the rotation of ``(1, g)`` normalised.
``quaternion_to_rodrigues``  input w, x, y, z (4, w != 0).

``truth_hi``/``truth_lo``: the exact canonical unit quaternion [w, x, y, z] as
a double-double, as in scripts/generate_accuracy_fixture.py (whose helpers
this script imports). Unlike that script, nothing is snapped to zero: tiny
rotations (|p| down to 1e-300) keep their exact tiny components.

Categories (adversarial cases of each direction):
  mrp_random, mrp_inside_unit (|p| = 1 − δ, δ from 1e-3 to 1 ulp),
  mrp_outside_unit (|p| = 1 + δ, the shadow side), mrp_half_turn (|p| = 1 to
  rounding, θ = π), mrp_tiny (θ from 1e-8 to 1e-300), mrp_huge_shadow (|p|
  from 1e8 to 1e300: the shadow sets of tiny rotations), mrp_from_quaternion
  (random, w < 0, w = 1e-8 … 0, tiny angles), gibbs_random, gibbs_near_pi
  (|g| from 1e4 to 1e300), gibbs_tiny, gibbs_from_quaternion (random, w =
  1e-8, 1e-15, 1e-100, 1e-300, tiny angles).

Run: python3 scripts/generate_rodrigues_fixture.py (needs mpmath).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402  (shared exact algebra)
from mpmath import mp, mpf  # noqa: E402

DIGITS = 40
SEED = 20261223
mp.dps = DIGITS

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "rodrigues.json"
GENERATOR = "scripts/generate_rodrigues_fixture.py"

CATEGORIES = (
    "mrp_random", "mrp_inside_unit", "mrp_outside_unit", "mrp_half_turn", "mrp_tiny",
    "mrp_huge_shadow", "mrp_from_quaternion",
    "gibbs_random", "gibbs_near_pi", "gibbs_tiny", "gibbs_from_quaternion",
)
INPUT_LEN = {
    "modified_rodrigues_to_quaternion": 3,
    "quaternion_to_modified_rodrigues": 4,
    "rodrigues_to_quaternion": 3,
    "quaternion_to_rodrigues": 4,
}


def truth_of(operation, inputs):
    e = [base.exact(v) for v in inputs]
    if operation == "modified_rodrigues_to_quaternion":
        n2 = sum(c * c for c in e)
        # (1 − n2, 2p) / (1 + n2); for huge p divide by n2 first (same direction).
        if n2 > 1:
            return base.qnormalize((1 / n2 - 1, *(2 * c / n2 for c in e)))
        return base.qnormalize((1 - n2, *(2 * c for c in e)))
    if operation == "rodrigues_to_quaternion":
        return base.qnormalize((mpf(1), *e))
    return base.qnormalize(tuple(e))


class Fixture:
    def __init__(self):
        self.cases = []

    def add(self, category, operation, inputs, intended=None, intended_tol=mpf("1e-12")):
        assert category in CATEGORIES, category
        inputs = [float(v) for v in inputs]
        assert len(inputs) == INPUT_LEN[operation], (operation, inputs)
        assert all(math.isfinite(v) for v in inputs), inputs
        q = base.canonical(truth_of(operation, inputs))
        assert abs(base.qnorm(q) - 1) < mpf("1e-35"), q
        if operation == "quaternion_to_rodrigues":
            assert q[0] > 0
        if intended is not None:
            err = base.angle_between(q, base.qnormalize(intended))
            assert err < intended_tol, (category, operation, inputs, err)
        hi, lo = zip(*(base.split_dd(c) for c in q))
        self.cases.append({
            "category": category, "operation": operation, "input": inputs,
            "truth_hi": list(hi), "truth_lo": list(lo),
        })


def axis_quat(n, theta):
    h = theta / 2
    return (mp.cos(h), *(c * mp.sin(h) for c in n))


def f64v(v):
    return [base.f64(c) for c in v]


def add_quaternion_inputs(fx, category, operation, q):
    """A quaternion input, both signs (the core must pick w >= 0 itself)."""
    v = f64v(q)
    fx.add(category, operation, v)
    fx.add(category, operation, [-c for c in v])


def gen_mrp(fx, rng):
    to_q = "modified_rodrigues_to_quaternion"
    for _ in range(200):
        n = base.rand_unit_vector(rng)
        theta = mpf(rng.uniform(0, math.pi))
        p = [c * mp.tan(theta / 4) for c in n]
        fx.add("mrp_random", to_q, f64v(p), axis_quat(n, theta))
        # its shadow, and a random length either side
        n2 = sum(c * c for c in p)
        fx.add("mrp_outside_unit" if n2 < 1 else "mrp_random", to_q, f64v([-c / n2 for c in p]))
        r = mpf(10) ** rng.uniform(-3, 3)
        fx.add("mrp_random", to_q, f64v([c * r for c in n]))
    deltas = [mpf(10) ** -k for k in range(3, 17)] + [mpf(2) ** -52, mpf(2) ** -53, mpf(3) * mpf(2) ** -53]
    for delta in deltas:
        for axis in list(base.SPECIAL_AXES) + [base.rand_unit_vector(rng) for _ in range(6)]:
            inside = f64v([c * (1 - delta) for c in axis])
            outside = f64v([c * (1 + delta) for c in axis])
            if sum(base.exact(c) ** 2 for c in inside) < 1:
                fx.add("mrp_inside_unit", to_q, inside)
            if sum(base.exact(c) ** 2 for c in outside) > 1:
                fx.add("mrp_outside_unit", to_q, outside)
    for axis in list(base.SPECIAL_AXES) + [base.rand_unit_vector(rng) for _ in range(30)]:
        p = f64v(axis)  # |p| = 1 to rounding: within an ulp of a half turn
        fx.add("mrp_half_turn", to_q, p, axis_quat(axis, mp.pi), mpf("1e-15"))
        fx.add("mrp_half_turn", to_q, [-c for c in p], axis_quat(axis, mp.pi), mpf("1e-15"))
    for k in [8, 10, 12, 15, 20, 50, 100, 150, 200, 250, 300]:
        for _ in range(4):
            n = base.rand_unit_vector(rng)
            theta = mpf(10) ** -k * mpf(rng.uniform(1, 10))
            t = mp.tan(theta / 4)
            fx.add("mrp_tiny", to_q, f64v([c * t for c in n]), axis_quat(n, theta), theta * mpf("1e-10"))
            fx.add("mrp_huge_shadow", to_q, f64v([-c / t for c in n]), axis_quat(n, theta), theta * mpf("1e-10"))
    for big in [1.7e308, 1e308, 2.0 ** 100, 2.0 ** 100 * (1 + 2.0 ** -52), 2.0 ** 99]:
        for axis in base.SPECIAL_AXES[:6]:
            fx.add("mrp_huge_shadow", to_q, f64v([c * big for c in axis]))
        fx.add("mrp_huge_shadow", to_q, [big / 2, -big / 3, big / 4])
    for signs in [(1, 1, 1), (1, -1, 1), (-1, -1, -1)]:  # |p| beyond the largest f64
        fx.add("mrp_huge_shadow", to_q, [s * 1.7e308 for s in signs])
        fx.add("mrp_huge_shadow", to_q, [signs[0] * 1.7e308, signs[1] * 1.5e308, 0.0])

    from_q = "quaternion_to_modified_rodrigues"
    for _ in range(100):
        add_quaternion_inputs(fx, "mrp_from_quaternion", from_q, base.rand_quat(rng))
    for w in [mpf("1e-3"), mpf("1e-8"), mpf("1e-12"), mpf("1e-15"), mpf("1e-100"), mpf(0)]:
        for _ in range(6):
            n = base.rand_unit_vector(rng)
            s = mp.sqrt(1 - w * w)
            add_quaternion_inputs(fx, "mrp_from_quaternion", from_q, (w, *(c * s for c in n)))
    for k in [8, 12, 100, 300]:
        for _ in range(3):
            n = base.rand_unit_vector(rng)
            add_quaternion_inputs(fx, "mrp_from_quaternion", from_q, axis_quat(n, mpf(10) ** -k * 3))


def gen_gibbs(fx, rng):
    to_q = "rodrigues_to_quaternion"
    for _ in range(200):
        n = base.rand_unit_vector(rng)
        theta = mpf(rng.uniform(0, math.pi))
        fx.add("gibbs_random", to_q, f64v([c * mp.tan(theta / 2) for c in n]), axis_quat(n, theta))
    for k in [4, 8, 12, 15, 16, 20, 50, 100, 154, 155, 200, 300]:
        for _ in range(4):
            n = base.rand_unit_vector(rng)
            g = mpf(10) ** k * mpf(rng.uniform(1, 1.7))
            fx.add("gibbs_near_pi", to_q, f64v([c * g for c in n]))
    for axis in base.SPECIAL_AXES[:6]:
        fx.add("gibbs_near_pi", to_q, f64v([c * mpf(1.7e308) for c in axis]))
    fx.add("gibbs_near_pi", to_q, [1.7e308, -1.7e308, 1.7e308])
    for k in [8, 12, 15, 20, 100, 200, 300]:
        for _ in range(4):
            n = base.rand_unit_vector(rng)
            theta = mpf(10) ** -k * mpf(rng.uniform(1, 10))
            fx.add("gibbs_tiny", to_q, f64v([c * mp.tan(theta / 2) for c in n]), axis_quat(n, theta), theta * mpf("1e-10"))

    from_q = "quaternion_to_rodrigues"
    for _ in range(100):
        q = base.rand_quat(rng)
        if abs(q[0]) > mpf("1e-6"):
            add_quaternion_inputs(fx, "gibbs_from_quaternion", from_q, q)
    for w in [mpf("1e-3"), mpf("1e-8"), mpf("1e-12"), mpf("1e-15"), mpf("1e-100"), mpf("1e-300")]:
        for _ in range(6):
            n = base.rand_unit_vector(rng)
            s = mp.sqrt(1 - w * w)
            add_quaternion_inputs(fx, "gibbs_from_quaternion", from_q, (w, *(c * s for c in n)))
    for k in [8, 12, 100, 300]:
        for _ in range(3):
            n = base.rand_unit_vector(rng)
            add_quaternion_inputs(fx, "gibbs_from_quaternion", from_q, axis_quat(n, mpf(10) ** -k * 3))


def write(path: Path, cases):
    header = {"generator": GENERATOR, "digits": DIGITS, "seed": SEED}
    head = json.dumps(header)[:-1] + ', "cases": [\n'
    body = ",\n".join(json.dumps(c, allow_nan=False) for c in cases)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(head + body + "\n]}\n", encoding="utf-8")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT,
                        help=f"where to write (default: {DEFAULT_OUTPUT.relative_to(ROOT)})")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    rng = random.Random(SEED)
    fx = Fixture()
    gen_mrp(fx, rng)
    gen_gibbs(fx, rng)
    write(args.output, fx.cases)
    data = json.loads(args.output.read_text(encoding="utf-8"))
    assert data["cases"] == fx.cases
    counts = Counter((c["category"], c["operation"]) for c in fx.cases)
    for (category, operation), n in sorted(counts.items()):
        print(f"{category:22s} {operation:34s} {n:5d}")
    print(f"{len(fx.cases)} cases, {args.output.stat().st_size} bytes, "
          f"{time.perf_counter() - start:.1f} s -> {args.output}")


if __name__ == "__main__":
    sys.exit(main())
