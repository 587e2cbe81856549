#!/usr/bin/env python3
"""Generate tests/fixtures/angular_velocity.json: angular velocities from orientation samples, exact.

Each case is a short sequence of orientation samples (x, y, z, w floats, as a
recorder would store them: not always of unit norm, signs flipping at will)
at increasing float times.  The truth is computed with mpmath at 40 digits
from the floats exactly as given: each quaternion normalised, each step
Δ = q_{i+1}·q_i⁻¹ (world) or q_i⁻¹·q_{i+1} (body) made w >= 0 (the short way),
its log 2·atan2(|v|, w)·v/|v| divided by the exact t_{i+1} − t_i, written as
a double-double (hi, lo) per component.  Deterministic (fixed seed): running
it again reproduces the committed file byte for byte.

Categories: "random" (steps up to 3 rad), "tiny_steps" (1e-12 rad and 1e-9),
"near_half_turn" (π − 1e-3 … π − 1e-12), "sign_flips" (samples negated at
random), "unnormalised" (samples scaled by 1e-150 … 1e150 and off unit norm).

Run: bench/.venv/bin/python scripts/generate_angular_velocity_fixture.py
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time
from pathlib import Path

from mpmath import mp, mpf

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402

SEED = 20261223
mp.dps = base.DIGITS
ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "angular_velocity.json"
SAMPLES = 6


def log_step(p, q, frame):
    """The rotation vector of the step from p to q (w, x, y, z unit mpf), short way."""
    d = base.qmul(base.qconj(p), q) if frame == "body" else base.qmul(q, base.qconj(p))
    if d[0] < 0:
        d = base.qneg(d)
    v = d[1:]
    length = mp.sqrt(sum(c * c for c in v))
    if length == 0:
        return (mpf(0),) * 3
    angle = 2 * mp.atan2(length, d[0])
    return tuple(c * angle / length for c in v)


def step_quat(rng, angle):
    n = base.rand_unit_vector(rng)
    return base.axis_angle_quat(n, angle)


def sequence(rng, category):
    """SAMPLES exact unit quaternions (w, x, y, z) and float times."""
    q = base.rand_quat(rng)
    quats = [q]
    for _ in range(SAMPLES - 1):
        if category == "tiny_steps":
            angle = mpf(rng.choice([1e-12, 1e-9, 3e-12]))
        elif category == "near_half_turn":
            angle = mp.pi - mpf(rng.choice([1e-3, 1e-6, 1e-8, 1e-10, 1e-12]))
        else:
            angle = mpf(rng.uniform(0.0, 3.0))
        d = step_quat(rng, angle)
        # World-frame steps and body-frame steps alternate: both frames see both.
        q = base.qmul(d, q) if rng.random() < 0.5 else base.qmul(q, d)
        quats.append(q)
    t = rng.uniform(-10.0, 10.0)
    times = [t]
    for _ in range(SAMPLES - 1):
        t = t + rng.choice([1e-3, 0.01, 0.1, 1.0, 2.5]) * rng.uniform(0.5, 1.5)
        times.append(t)
    return quats, times


def to_floats(rng, category, q):
    """x, y, z, w floats of q as a recorder stores it."""
    w, x, y, z = q
    if category == "sign_flips" and rng.random() < 0.5:
        w, x, y, z = -w, -x, -y, -z
    if category == "unnormalised":
        s = mpf(10) ** rng.randint(-150, 150) * mpf(rng.uniform(0.5, 2.0))
        w, x, y, z = (c * s for c in (w, x, y, z))
    return [base.f64(c) for c in (x, y, z, w)]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    start = time.perf_counter()
    rng = random.Random(SEED)
    cases = []
    for category in ("random", "tiny_steps", "near_half_turn", "sign_flips", "unnormalised"):
        for _ in range(40):
            quats, times = sequence(rng, category)
            flat = [c for q in quats for c in to_floats(rng, category, q)]
            given = [base.qnormalize(tuple(mpf(v) for v in (flat[4 * i + 3], flat[4 * i], flat[4 * i + 1], flat[4 * i + 2])))
                     for i in range(SAMPLES)]
            for frame in ("world", "body"):
                hi, lo = [], []
                for i in range(SAMPLES - 1):
                    dt = mpf(times[i + 1]) - mpf(times[i])
                    for c in log_step(given[i], given[i + 1], frame):
                        h, l = base.split_dd(c / dt)
                        hi.append(h)
                        lo.append(l)
                cases.append({"category": category, "frame": frame, "quaternions": flat, "times": times,
                              "hi": hi, "lo": lo})
    header = {"generator": "scripts/generate_angular_velocity_fixture.py", "digits": mp.dps, "seed": SEED}
    text = json.dumps(header)[:-1] + ', "cases": [\n' + ",\n".join(json.dumps(c, allow_nan=False) for c in cases) + "\n]}\n"
    args.output.write_text(text, encoding="utf-8")
    assert json.loads(args.output.read_text(encoding="utf-8"))["cases"] == cases
    print(f"{len(cases)} cases, {args.output.stat().st_size} bytes, {time.perf_counter() - start:.1f} s -> {args.output}")


if __name__ == "__main__":
    main()
