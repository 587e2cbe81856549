#!/usr/bin/env python3
"""Write the 4x4-transform accuracy fixture ``tests/fixtures/matrix4.json``.

    python3 scripts/generate_matrix4_fixture.py            # rewrites tests/fixtures/matrix4.json
    python3 scripts/generate_matrix4_fixture.py --output /tmp/matrix4.json

Needs Python 3.11+ and ``mpmath``.  Deterministic: every random choice comes
from ``random.Random(SEED)``, every truth is computed by mpmath (40 digits,
60 for the polar factors of ill-conditioned matrices), so running it again
reproduces the committed file byte for byte.  The fixture is data: edit this
script, never the JSON.

Each case is one affine 4x4 transform ``M = T.R.S`` (or a sheared one), its
16 numbers rounded to f64, row-major, in ``input``:

``category``
    ``uniform_scale`` (one scale 1e-6 ... 1e6), ``per_axis_scale`` (three
    scales 1e-6 ... 1e6 each), ``near_pi`` and ``near_zero`` (angle 1e-12 ...
    1e-2 from pi or from 0, per-axis scales), ``exactly_pi`` (a half turn about
    a random axis, rounded), ``small_shear`` (a shear 1e-12 ... 1e-7 below the
    default tolerance, read without ``orthonormalize``), ``sheared``
    (shear 1e-4 ... 0.3, read with ``orthonormalize``), and
    ``to_matrix4`` (a quaternion in ``input`` instead, written as a 4x4 matrix).
``orthonormalize``
    the option to read it with (the default tolerance either way).
``truth_hi``, ``truth_lo``
    the exact answer, a unit quaternion ``[w, x, y, z]`` (canonical sign) as
    a double-double: without ``orthonormalize`` the rotation nearest to the
    exactly normalised columns of the (rounded) 3x3 part; with it the
    rotation factor of the polar decomposition of the whole 3x3 part; for
    ``to_matrix4`` the normalised input quaternion.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402
from generate_accuracy_fixture import log_uniform, random_axis  # noqa: E402
from exact_algebra import canonical, f64, qnormalize, quat_to_matrix, split_dd  # noqa: E402
from mpmath import mp, mpf  # noqa: E402

SEED = 20261223
DIGITS = base.DIGITS
ROOT = base.ROOT
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "matrix4.json"
GENERATOR = "scripts/generate_matrix4_fixture.py"
PER_CATEGORY = 200
CATEGORIES = ("uniform_scale", "per_axis_scale", "near_pi", "near_zero", "exactly_pi",
              "small_shear", "sheared", "to_matrix4")


def random_quaternion(rng):
    q = tuple(mpf(rng.gauss(0, 1)) for _ in range(4))
    return qnormalize(q)


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def polar(a):
    """The orthogonal polar factor of a 3x3 (mpf rows, det > 0): scaled Newton at 60 digits."""
    with mp.workdps(60):
        x = mp.matrix(a)
        for _ in range(200):
            inv_t = mp.inverse(x).T
            gamma = mp.sqrt(mp.mnorm(inv_t, "f") / mp.mnorm(x, "f"))
            nxt = (gamma * x + inv_t / gamma) / 2
            done = mp.mnorm(nxt - x, 1) < mpf("1e-55")
            x = nxt
            if done:
                break
        else:
            raise AssertionError("polar iteration did not converge")
        r = [[x[i, j] for j in range(3)] for i in range(3)]
        rtr = matmul([[r[j][i] for j in range(3)] for i in range(3)], r)
        assert max(abs(rtr[i][j] - (1 if i == j else 0)) for i in range(3) for j in range(3)) < mpf("1e-50")
        # Optimality: R^T A symmetric positive definite (stationary point, det R = +1).
        s = matmul([[r[j][i] for j in range(3)] for i in range(3)], a)
        assert max(abs(s[i][j] - s[j][i]) for i in range(3) for j in range(3)) < mpf("1e-45") * max(
            abs(v) for row in a for v in row)
        assert mp.det(mp.matrix(r)) > 0
        return r


def quaternion_of_rotation(r):
    """Unit quaternion (w, x, y, z), canonical, of an exact rotation matrix (Shepperd)."""
    with mp.workdps(60):
        t = r[0][0] + r[1][1] + r[2][2]
        cands = [1 + t, 1 + r[0][0] - r[1][1] - r[2][2], 1 - r[0][0] + r[1][1] - r[2][2],
                 1 - r[0][0] - r[1][1] + r[2][2]]
        k = max(range(4), key=lambda i: cands[i])
        cols = [
            (1 + t, r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]),
            (r[2][1] - r[1][2], cands[1], r[0][1] + r[1][0], r[0][2] + r[2][0]),
            (r[0][2] - r[2][0], r[0][1] + r[1][0], cands[2], r[1][2] + r[2][1]),
            (r[1][0] - r[0][1], r[0][2] + r[2][0], r[1][2] + r[2][1], cands[3]),
        ]
        q = canonical(qnormalize(base.clean(cols[k])))
        back = quat_to_matrix(q)
        assert max(abs(back[i][j] - r[i][j]) for i in range(3) for j in range(3)) < mpf("1e-45")
    return tuple(+c for c in q)


def exact_rows(m16):
    return [[mpf(m16[4 * i + j]) for j in range(3)] for i in range(3)]


def normalised_columns(a):
    out = [[mpf(0)] * 3 for _ in range(3)]
    with mp.workdps(60):
        for j in range(3):
            n = mp.sqrt(sum(a[i][j] ** 2 for i in range(3)))
            for i in range(3):
                out[i][j] = a[i][j] / n
    return out


def truth_of(m16, orthonormalize):
    a = exact_rows(m16)
    if orthonormalize:
        return quaternion_of_rotation(polar(a))
    return quaternion_of_rotation(polar(normalised_columns(a)))


def shear_of(m16):
    c = normalised_columns(exact_rows(m16))
    dot = lambda i, j: abs(sum(c[k][i] * c[k][j] for k in range(3)))  # noqa: E731
    return max(dot(0, 1), dot(0, 2), dot(1, 2))


def transform(rotation_rows, scales, translation, shear=None):
    """16 f64, row-major, of T . R . (I + shear) . S."""
    b = rotation_rows if shear is None else matmul(rotation_rows, shear)
    b = [[b[i][j] * scales[j] for j in range(3)] for i in range(3)]
    m = [f64(b[i][j]) for i in range(3) for j in range(3)]
    return [m[0], m[1], m[2], translation[0], m[3], m[4], m[5], translation[1],
            m[6], m[7], m[8], translation[2], 0.0, 0.0, 0.0, 1.0]


def random_translation(rng):
    return [rng.choice([-1, 1]) * log_uniform(rng, -3, 3) for _ in range(3)]


def per_axis(rng):
    return [mpf(log_uniform(rng, -6, 6)) for _ in range(3)]


def case(category, m16, orthonormalize):
    q = truth_of(m16, orthonormalize)
    hi, lo = zip(*(split_dd(c) for c in q))
    return {"category": category, "input": m16, "orthonormalize": orthonormalize,
            "truth_hi": list(hi), "truth_lo": list(lo)}


def generate(rng):
    cases = []
    for _ in range(PER_CATEGORY):
        s = mpf(log_uniform(rng, -6, 6))
        m = transform(quat_to_matrix(random_quaternion(rng)), [s, s, s], random_translation(rng))
        cases.append(case("uniform_scale", m, rng.random() < 0.5))
    for _ in range(PER_CATEGORY):
        m = transform(quat_to_matrix(random_quaternion(rng)), per_axis(rng), random_translation(rng))
        cases.append(case("per_axis_scale", m, rng.random() < 0.5))
    for category in ("near_pi", "near_zero"):
        for _ in range(PER_CATEGORY):
            d = mpf(log_uniform(rng, -12, -2))
            angle = mp.pi - d if category == "near_pi" else d
            q = base.axis_angle_quat(random_axis(rng), angle)
            m = transform(quat_to_matrix(q), per_axis(rng), random_translation(rng))
            cases.append(case(category, m, rng.random() < 0.5))
    for _ in range(PER_CATEGORY // 4):
        n = random_axis(rng)
        m = transform(quat_to_matrix((mpf(0), n[0], n[1], n[2])), per_axis(rng), random_translation(rng))
        cases.append(case("exactly_pi", m, rng.random() < 0.5))
    for _ in range(PER_CATEGORY):
        while True:
            size = log_uniform(rng, -12, -7)
            shear = [[(1 if i == j else 0) + mpf(rng.uniform(-size, size)) for j in range(3)] for i in range(3)]
            m = transform(quat_to_matrix(random_quaternion(rng)), per_axis(rng), random_translation(rng), shear)
            if shear_of(m) < mpf("1e-6"):
                break
        cases.append(case("small_shear", m, False))
    for _ in range(PER_CATEGORY):
        size = log_uniform(rng, -4, -0.5)
        shear = [[(1 if i == j else 0) + mpf(rng.uniform(-size, size)) for j in range(3)] for i in range(3)]
        s = [mpf(log_uniform(rng, -2, 2))] * 3 if rng.random() < 0.5 else per_axis(rng)
        m = transform(quat_to_matrix(random_quaternion(rng)), s, random_translation(rng), shear)
        cases.append(case("sheared", m, True))
    for k in range(PER_CATEGORY):
        kind = k % 3
        if kind == 0:
            q = random_quaternion(rng)
        else:
            d = mpf(log_uniform(rng, -12, -2))
            q = base.axis_angle_quat(random_axis(rng), mp.pi - d if kind == 1 else d)
        qf = [f64(c) for c in q]
        truth = canonical(qnormalize(tuple(mpf(c) for c in qf)))
        hi, lo = zip(*(split_dd(c) for c in truth))
        cases.append({"category": "to_matrix4", "input": qf, "orthonormalize": False,
                      "truth_hi": list(hi), "truth_lo": list(lo)})
    return cases


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    mp.dps = DIGITS
    cases = generate(random.Random(SEED))
    header = {"generator": GENERATOR, "digits": DIGITS, "seed": SEED}
    head = json.dumps(header)[:-1] + ', "cases": [\n'
    body = ",\n".join(json.dumps(c, allow_nan=False) for c in cases)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(head + body + "\n]}\n", encoding="utf-8")
    assert json.loads(args.output.read_text(encoding="utf-8"))["cases"] == cases
    counts = Counter(c["category"] for c in cases)
    print(", ".join(f"{c} {counts[c]}" for c in CATEGORIES), f"-> {args.output}")


if __name__ == "__main__":
    main()
