#!/usr/bin/env python3
"""Write the numerical-edge fixture ``tests/fixtures/edges.json``.

    python3 scripts/generate_edge_fixture.py            # rewrites tests/fixtures/edges.json
    python3 scripts/generate_edge_fixture.py --output /tmp/edges.json

Needs Python 3.11+ and ``mpmath``, nothing else; deterministic (every random
choice from ``random.Random(20261214)``), so running it again reproduces the
committed file byte for byte. The fixture is data: edit this script, never
the JSON. It is read by ``tests/numerical_edges.rs``.

The inputs sit at the edges of f64, where a formula that is fine for ordinary
numbers overflows, underflows or loses its digits:

``scaled_quaternion``
    unit quaternions times 1e-300, 1e-150, 2^-1000, 1e150, 1e300 and 2^1000
    (and a scale that makes components subnormal): the rotation must not
    depend on the scale.
``noisy_matrix``
    rotation matrices (random, near 180°, near the identity) plus independent
    noise of 1e-12 (and 1e-9, 3e-7) in every entry: accepted by the default
    tolerance (1e-6) and turned into the *nearest* rotation of the matrix as
    given, not of the matrix before the noise.
``huge_angle``
    axis-angle and Euler angles of 1e6 rad (and 1e6 + 0.5, 1e10, 1e15, 1e300),
    rotation vectors of length ~1e6, and degrees up to 1e20 through the batch
    conversion (which reduces degrees exactly modulo 360).
``subnormal``
    quaternions, rotation vectors, axis-angles, Euler angles and matrices
    whose small components are subnormal (5e-324 to 2.2e-308) or tiny
    (1e-300): tiny rotations, whose angle must keep its relative accuracy
    down to the subnormal range.

Each case: ``category``, ``operation`` (what the Rust side computes; the
``batch_*`` ones go through ``rotations::batch::convert`` or
``compose_quaternions``), ``input`` (quaternions as ``[w, x, y, z]``, matrices
row-major, angles in radians unless ``degrees``), optional ``sequence`` and
``degrees``, and the exact rotation of the f64 inputs as a canonical unit
quaternion ``[w, x, y, z]`` in double-double (``truth_hi``, ``truth_lo``).

Truths are computed from the exact binary value of the inputs with mpmath at
60 digits, and at 420 digits for the ``subnormal`` and ``huge_angle``
categories (components near 1e-310 need absolute accuracy far below 1e-324;
1e300 rad needs 300 digits of π for its reduction). The script checks its
own truths: unit norm, the nearest rotation against the polar decomposition,
degrees against radians, and the large-angle cosines at two precisions.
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
from exact_algebra import canonical, f64, qmul, qnormalize, quat_to_matrix, split_dd  # noqa: E402

SEED = 20261214
ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "edges.json"
GENERATOR = "scripts/generate_edge_fixture.py"
NORMAL_DIGITS = 60
DEEP_DIGITS = 420  # subnormal and huge-angle cases

SEQUENCES = ("ZYX", "zyx", "XYZ", "ZYZ", "zxz", "YXY")


def elementary(axis, t):
    q = [mp.cos(t / 2), mpf(0), mpf(0), mpf(0)]
    q["xyz".index(axis.lower()) + 1] = mp.sin(t / 2)
    return tuple(q)


def euler_quat(seq, angles):
    qs = [elementary(a, t) for a, t in zip(seq, angles)]
    if seq.isupper():
        return qmul(qmul(qs[0], qs[1]), qs[2])
    return qmul(qmul(qs[2], qs[1]), qs[0])


def nearest_rotation(m9):
    """Unit quaternion of the rotation nearest (Frobenius) to the exact matrix, checked against the polar factor."""
    m = [[mpf(m9[3 * r + c]) for c in range(3)] for r in range(3)]
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    k = mp.matrix([[m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01],
                   [m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20],
                   [m02 - m20, m01 + m10, -m00 + m11 - m22, m12 + m21],
                   [m10 - m01, m02 + m20, m12 + m21, -m00 - m11 + m22]])
    evals, evecs = mp.eigsy(k)
    top = max(range(4), key=lambda i: evals[i])
    q = canonical(qnormalize(tuple(evecs[r, top] for r in range(4))))
    x = mp.matrix(m)
    for _ in range(200):
        nxt = (x + mp.inverse(x).T) / 2
        done = mp.mnorm(nxt - x, 1) < mpf(10) ** (-mp.dps + 5)
        x = nxt
        if done:
            break
    else:
        raise AssertionError("polar iteration did not converge")
    r = quat_to_matrix(q)
    gap = max(abs(x[a, b] - r[a][b]) for a in range(3) for b in range(3))
    assert gap < mpf(10) ** (-mp.dps + 10), gap
    return q


def unit(v):
    n = mp.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def rand_quat(rng):
    u1, u2, u3 = (mpf(rng.random()) for _ in range(3))
    a, b = mp.sqrt(1 - u1), mp.sqrt(u1)
    return (b * mp.cos(2 * mp.pi * u3), a * mp.sin(2 * mp.pi * u2), a * mp.cos(2 * mp.pi * u2), b * mp.sin(2 * mp.pi * u3))


def rand_axis(rng):
    return unit([mpf(rng.gauss(0, 1)) for _ in range(3)])


def truth(op, x, sequence=None, degrees=False):
    """The exact rotation of the f64 inputs ``x`` for an operation."""
    e = [mpf(v) for v in x]
    scale = mp.pi / 180 if degrees else 1
    if op in ("quaternion_to_matrix", "quaternion_to_axis_angle", "quaternion_to_rotation_vector",
              "quaternion_to_euler", "batch_quaternion_to_matrix", "batch_quaternion_to_euler"):
        return qnormalize(e)
    if op in ("matrix_to_quaternion", "matrix_to_euler", "batch_matrix_to_quaternion"):
        return nearest_rotation(x)
    if op in ("axis_angle_to_quaternion", "batch_axis_angle_to_quaternion"):
        n = unit(e[:3])
        t = e[3] * scale
        return (mp.cos(t / 2), *(c * mp.sin(t / 2) for c in n))
    if op in ("rotation_vector_to_quaternion", "batch_rotation_vector_to_quaternion"):
        v = [c * scale for c in e]
        t = mp.sqrt(sum(c * c for c in v))
        if t == 0:
            return (mpf(1), mpf(0), mpf(0), mpf(0))
        return (mp.cos(t / 2), *(c / t * mp.sin(t / 2) for c in v))
    if op in ("euler_to_quaternion", "batch_euler_to_quaternion"):
        return euler_quat(sequence, [c * scale for c in e])
    if op == "batch_compose":
        return qmul(qnormalize(e[:4]), qnormalize(e[4:]))
    raise AssertionError(op)


class Fixture:
    def __init__(self):
        self.cases = []

    def add(self, category, op, inputs, sequence=None, degrees=None):
        inputs = [float(v) for v in inputs]
        assert all(math.isfinite(v) for v in inputs), inputs
        deep = category in ("subnormal", "huge_angle")
        with mp.workdps(DEEP_DIGITS if deep else NORMAL_DIGITS):
            q = canonical(truth(op, inputs, sequence, bool(degrees)))
            assert abs(mp.sqrt(sum(c * c for c in q)) - 1) < mpf(10) ** (-mp.dps + 8)
            hi, lo = zip(*(split_dd(c) for c in q))
        case = {"category": category, "operation": op}
        if sequence is not None:
            case["sequence"] = sequence
        if degrees is not None:
            case["degrees"] = degrees
        case["input"] = inputs
        case["truth_hi"] = list(hi)
        case["truth_lo"] = list(lo)
        self.cases.append(case)


def gen_scaled_quaternion(fx, rng):
    scales = [mpf("1e-300"), mpf("1e-150"), mpf(2) ** -1000, mpf("1e150"), mpf("1e300"), mpf(2) ** 1000,
              mpf("1e-305")]
    ops = ["quaternion_to_matrix", "quaternion_to_axis_angle", "quaternion_to_rotation_vector",
           "quaternion_to_euler", "batch_quaternion_to_matrix", "batch_quaternion_to_euler"]
    with mp.workdps(NORMAL_DIGITS):
        for s in scales:
            for i, op in enumerate(ops * 2):
                q = rand_quat(rng)
                if i == 0:
                    q = (mpf(0), mpf(1), mpf(0), mpf(0))  # a half turn
                x = [f64(c * s) for c in q]
                seq = SEQUENCES[i % len(SEQUENCES)] if "euler" in op else None
                fx.add("scaled_quaternion", op, x, sequence=seq)
            for _ in range(2):
                a, b = rand_quat(rng), rand_quat(rng)
                fx.add("scaled_quaternion", "batch_compose", [f64(c * s) for c in a] + [f64(c) for c in b])


def gen_noisy_matrix(fx, rng):
    with mp.workdps(NORMAL_DIGITS):
        for noise in ("1e-12",) * 6 + ("1e-9", "3e-7"):
            amplitude = mpf(noise)
            for i, op in enumerate(["matrix_to_quaternion", "matrix_to_euler", "batch_matrix_to_quaternion"] * 2):
                if i % 3 == 0:
                    q = rand_quat(rng)
                elif i % 3 == 1:  # 1e-3 from a half turn
                    q = (mp.cos((mp.pi - mpf("1e-3")) / 2), *(c * mp.sin((mp.pi - mpf("1e-3")) / 2) for c in rand_axis(rng)))
                else:  # 1e-9 from the identity
                    q = (mp.cos(mpf("5e-10")), *(c * mp.sin(mpf("5e-10")) for c in rand_axis(rng)))
                m = [c for row in quat_to_matrix(q) for c in row]
                x = [f64(c + amplitude * (2 * mpf(rng.random()) - 1)) for c in m]
                seq = SEQUENCES[i % len(SEQUENCES)] if op == "matrix_to_euler" else None
                fx.add("noisy_matrix", op, x, sequence=seq)


def gen_huge_angle(fx, rng):
    with mp.workdps(NORMAL_DIGITS):
        for angle in [1e6, -1e6, 1e6 + 0.5, 999999.9999999999, 1e10, 1e15, 2.0 ** 60, 1e300]:
            for _ in range(2):
                n = [f64(c) for c in rand_axis(rng)]
                fx.add("huge_angle", "axis_angle_to_quaternion", n + [angle])
            for i in range(2):
                seq = SEQUENCES[(i + int(math.log10(abs(angle)))) % len(SEQUENCES)]
                fx.add("huge_angle", "euler_to_quaternion", [angle, f64(mpf(rng.random())), -angle / 3], sequence=seq)
        for length in ["1e6", "-1e6", "1e6", "3e7"]:
            for _ in range(3):
                v = [f64(c * mpf(length)) for c in rand_axis(rng)]
                fx.add("huge_angle", "rotation_vector_to_quaternion", v)
                fx.add("huge_angle", "batch_rotation_vector_to_quaternion", v, degrees=False)
        for degrees in [1e6, -1e6, 123456789.125, 1e15, 1e20, 3.6e21]:
            n = [f64(c) for c in rand_axis(rng)]
            fx.add("huge_angle", "batch_axis_angle_to_quaternion", n + [degrees], degrees=True)
            fx.add("huge_angle", "batch_euler_to_quaternion", [degrees, 30.0, -degrees], sequence="ZYX", degrees=True)
            fx.add("huge_angle", "batch_euler_to_quaternion", [degrees / 7, 90.0, degrees], sequence="zxz", degrees=True)


def gen_subnormal(fx, rng):
    tiny = [5e-324, 1e-323, 4.9e-322, 1e-320, 1e-315, 1e-310, 2.2250738585072014e-308, 1e-300]
    with mp.workdps(NORMAL_DIGITS):
        for i, t in enumerate(tiny):
            axis = [f64(c) for c in rand_axis(rng)]
            # quaternions (w, x, y, z) with subnormal vector parts
            for op in ["quaternion_to_rotation_vector", "quaternion_to_matrix", "quaternion_to_euler", "batch_quaternion_to_matrix"]:
                x = [1.0, t, -t * rng.choice([0, 1, 3]), t * rng.choice([0, 2])]
                seq = SEQUENCES[i % len(SEQUENCES)] if "euler" in op else None
                fx.add("subnormal", op, x, sequence=seq)
            fx.add("subnormal", "quaternion_to_rotation_vector", [-1.0, 0.0, 0.0, -t])
            fx.add("subnormal", "quaternion_to_rotation_vector", [t, 1.0, 0.0, 0.0])  # a half turn, w subnormal
            # rotation vectors, axis-angle and Euler angles that are subnormal
            fx.add("subnormal", "rotation_vector_to_quaternion", [t, -t, 0.0])
            fx.add("subnormal", "rotation_vector_to_quaternion", [f64(mpf(c) * mpf(t) * 7) for c in axis])
            fx.add("subnormal", "batch_rotation_vector_to_quaternion", [t, 0.0, t], degrees=False)
            fx.add("subnormal", "axis_angle_to_quaternion", axis + [t])
            fx.add("subnormal", "axis_angle_to_quaternion", [t, t, 0.0, 1.0])  # a subnormal axis
            fx.add("subnormal", "euler_to_quaternion", [t, -t, t], sequence=SEQUENCES[i % len(SEQUENCES)])
            # the identity with subnormal noise off the diagonal
            m = [1.0, t, 0.0, -t, 1.0, t, 0.0, -t, 1.0]
            fx.add("subnormal", "matrix_to_quaternion", m)


def self_check():
    with mp.workdps(NORMAL_DIGITS):
        # Degrees and radians give the same truth.
        a = truth("batch_euler_to_quaternion", [90.0, 0.0, 0.0], "ZYX", degrees=True)
        assert abs(a[0] - mp.cos(mp.pi / 4)) < mpf("1e-50") and abs(a[3] - mp.sin(mp.pi / 4)) < mpf("1e-50")
    # Large-angle cosines agree at two precisions (mpmath reduces exactly).
    for x in (1e15, 1e20 * math.pi / 360, 1e300):
        with mp.workdps(DEEP_DIGITS):
            c1 = mp.cos(mpf(x))
        with mp.workdps(DEEP_DIGITS + 200):
            c2 = mp.cos(mpf(x))
        assert abs(c1 - c2) < mpf("1e-380"), x
    # The nearest rotation of an exact rotation is itself.
    with mp.workdps(NORMAL_DIGITS):
        q = canonical(rand_quat(random.Random(1)))
        m = [c for row in quat_to_matrix(q) for c in row]
        got = nearest_rotation(m)
        assert max(abs(x - y) for x, y in zip(got, q)) < mpf("1e-50")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    self_check()
    rng = random.Random(SEED)
    fx = Fixture()
    gen_scaled_quaternion(fx, rng)
    gen_noisy_matrix(fx, rng)
    gen_huge_angle(fx, rng)
    gen_subnormal(fx, rng)
    header = {"generator": GENERATOR, "digits": [NORMAL_DIGITS, DEEP_DIGITS], "seed": SEED}
    text = json.dumps(header)[:-1] + ', "cases": [\n' + ",\n".join(json.dumps(c, allow_nan=False) for c in fx.cases) + "\n]}\n"
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(text, encoding="utf-8")
    assert json.loads(args.output.read_text(encoding="utf-8"))["cases"] == fx.cases
    counts = Counter(c["category"] for c in fx.cases)
    print(", ".join(f"{k} {v}" for k, v in counts.items()), f"-> {len(fx.cases)} cases, {args.output.stat().st_size} bytes")


if __name__ == "__main__":
    sys.exit(main())
