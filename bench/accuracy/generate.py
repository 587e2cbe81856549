#!/usr/bin/env python3
"""Write the benchmark's accuracy cases (``bench/out/cases.json``) with exact answers.

    bench/.venv/bin/python bench/accuracy/generate.py [--output bench/out/cases.json]

The case families and the exact arithmetic come from the crate's own fixture
generator, ``scripts/generate_accuracy_fixture.py`` (imported, not copied): mpmath
at 40 digits, truths computed from the exact binary value of the f64 inputs and
stored as double-doubles (``truth_hi + truth_lo``, ~32 significant digits, so the
truth itself is off by < 1e-31 rad).  This file only chooses what the benchmark
compares, with its own seed, so the cases differ from the committed fixture:

* quaternion -> matrix, matrix -> quaternion, matrix -> axis-angle,
  quaternion -> axis-angle: random rotations, angles 1e-12 from 0 and from pi
  (with a few others from 1e-15 to 1e-8 mixed in), and exactly pi;
* matrix -> Euler, quaternion -> Euler, Euler -> quaternion for the 12 intrinsic
  sequences (scipy's upper case names; every peer that has Euler angles names its
  sequences that way or as the equivalent roll-pitch-yaw): random, the middle
  angle 1e-10 from gimbal lock (both sides), and exactly at lock;
* slerp: random pairs, nearly equal and nearly opposite quaternions, with
  t in [0, 1] only (scipy's Slerp refuses extrapolation, and the others do not
  promise it), and without the fixture's pair whose dot product is exactly 0
  (a relative half turn: both directions are shortest paths, and the crate's
  choice, keeping the second quaternion as given, is a convention, not a truth).

Inputs keep the fixture's layouts: quaternions ``[w, x, y, z]``, matrices
row-major (9), Euler angles ``[a, b, c]`` in scipy's order for the sequence,
slerp ``[w0, x0, y0, z0, w1, x1, y1, z1, t]``.  Every adapter reorders these
(exactly: no arithmetic) into its library's own conventions.

Deterministic: ``random.Random(SEED)`` and mpmath only, so a rerun writes the
same file byte for byte.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import random
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SEED = 20260006  # issue 6
PER_OP = 30  # cases per operation in each of random / near 0 / near pi / exactly pi
EXTRA_RANDOM_EULER = 8  # per sequence and operation, on top of the fixture generator's 4

# Row order of the report: (operation, category) -> label.
OPERATIONS = {
    "quaternion_to_matrix": "quaternion → matrix",
    "matrix_to_quaternion": "matrix → quaternion",
    "matrix_to_axis_angle": "matrix → axis-angle",
    "quaternion_to_axis_angle": "quaternion → axis-angle",
    "matrix_to_euler": "matrix → Euler (12 intrinsic)",
    "quaternion_to_euler": "quaternion → Euler (12 intrinsic)",
    "euler_to_quaternion": "Euler (12 intrinsic) → quaternion",
    "slerp": "slerp (t ∈ [0, 1])",
}
CATEGORIES = {
    "random": "random",
    "near_zero": "angle 1e-12 from 0 (and some 1e-15 … 1e-8)",
    "near_pi": "angle 1e-12 from π (and some 1e-15 … 1e-8)",
    "exactly_pi": "exactly π",
    "euler_near_lock": "middle angle 1e-10 from lock",
    "euler_at_lock": "at gimbal lock",
    "slerp_random": "random pairs",
    "slerp_nearly_equal": "nearly equal",
    "slerp_nearly_opposite": "nearly opposite",
}


def load_fixture_module():
    path = ROOT / "scripts" / "generate_accuracy_fixture.py"
    spec = importlib.util.spec_from_file_location("generate_accuracy_fixture", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def generate():
    fx_mod = load_fixture_module()
    # Narrow the fixture generator to what the benchmark compares (its gen_*
    # functions read these module globals when they run).
    fx_mod.PER_OP = PER_OP
    fx_mod.SEQUENCES = tuple(s for s in fx_mod.SEQUENCES if s.isupper())
    fx_mod.CATEGORIES = tuple(fx_mod.CATEGORIES) + ("slerp_random",)
    fx_mod.self_check()

    rng = random.Random(SEED)
    fx = fx_mod.Fixture()
    fx_mod.gen_small_and_near_pi(fx, rng, "near_zero")
    fx_mod.gen_small_and_near_pi(fx, rng, "near_pi")
    fx_mod.gen_exactly_pi(fx, rng)
    fx_mod.gen_random(fx, rng)
    fx_mod.gen_euler(fx, rng)
    for seq in fx_mod.SEQUENCES:  # more random Euler cases than the fixture's 4 a sequence
        tait_bryan = fx_mod.is_tait_bryan(seq)
        for op in fx_mod.EULER_OPS:
            for _ in range(EXTRA_RANDOM_EULER):
                a, c = rng.uniform(-fx_mod.PI, fx_mod.PI), rng.uniform(-fx_mod.PI, fx_mod.PI)
                b = (rng.uniform(-fx_mod.HALF_PI, fx_mod.HALF_PI) if tait_bryan
                     else rng.uniform(0, fx_mod.PI))
                fx_mod.add_euler_case(fx, rng, "random", op, seq, (a, b, c), False)
    fx_mod.gen_slerp(fx, rng)
    for _ in range(6):  # random pairs, the control group of slerp
        q0, q1 = fx_mod.rand_quat(rng), fx_mod.rand_quat(rng)
        for t in (0.0, 0.25, 0.5, 0.75, 1.0, rng.random()):
            fx.add("slerp_random", "slerp", fx_mod.rounded(q0) + fx_mod.rounded(q1) + [t])

    cases = []
    for case in fx.cases:
        if case["operation"] not in OPERATIONS:
            continue
        if case["operation"] == "slerp":
            if not 0.0 <= case["input"][8] <= 1.0:
                continue
            x = [fx_mod.exact(v) for v in case["input"][:8]]
            if fx_mod.qdot(x[:4], x[4:]) == 0:  # two shortest paths: no answer is the right one
                continue
        case = dict(case)
        case["id"] = len(cases)
        cases.append(case)
    order = {(op, cat): i for i, (op, cat) in enumerate(
        (op, cat) for op in OPERATIONS for cat in CATEGORIES)}
    for case in cases:
        assert (case["operation"], case["category"]) in order, case
    return fx_mod, cases


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=ROOT / "bench" / "out" / "cases.json")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    fx_mod, cases = generate()
    doc = {
        "generator": "bench/accuracy/generate.py (families and exact arithmetic from "
                     "scripts/generate_accuracy_fixture.py)",
        "digits": fx_mod.DIGITS,
        "seed": SEED,
        "operations": OPERATIONS,
        "categories": CATEGORIES,
        "cases": cases,
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, allow_nan=False) + "\n", encoding="utf-8")
    counts = Counter(c["operation"] for c in cases)
    print(f"accuracy cases: {len(cases)} ({', '.join(f'{op} {n}' for op, n in counts.items())}) "
          f"in {time.perf_counter() - start:.1f} s -> {args.output}")


if __name__ == "__main__":
    sys.exit(main())
