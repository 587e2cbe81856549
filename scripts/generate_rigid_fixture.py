#!/usr/bin/env python3
"""Write the rigid-transform accuracy fixture ``tests/fixtures/rigid.json``.

    python3 scripts/generate_rigid_fixture.py            # rewrites tests/fixtures/rigid.json
    python3 scripts/generate_rigid_fixture.py --output /tmp/rigid.json

Needs Python 3.11+ and ``mpmath``.  Deterministic: every random choice comes
from ``random.Random(SEED)``, every truth is computed by mpmath at 40 digits
(more where a formula cancels: the exp/log coefficients near zero rotation
are evaluated at ``40 + 2·log10(1/θ)`` digits), so running it again
reproduces the committed file byte for byte.  The fixture is data: edit this
script, never the JSON.

Conventions (those of ``RigidTransform``, scipy's ``RigidTransform``):
``x -> R x + t``; quaternions Hamilton; a transform in ``input`` is 7
numbers ``qx, qy, qz, qw, tx, ty, tz`` (the quaternion not necessarily
unit: the transform is that of the normalised quaternion); exponential
coordinates ``(ω, u)``: ``R = exp([ω]x)``, ``t = V(ω) u``; dual quaternions
``[real xyzw, dual xyzw]``, dual ``= ½ t q``.

Each case: ``category``, ``operation``, ``input`` (f64), ``parameter`` (the
exponent of ``pow``, the ``t`` of ``interpolate``, else 0), and the exact
answer as double-doubles (``*_hi`` + ``*_lo``):

``rotation``     the unit quaternion ``[w, x, y, z]`` (canonical) of the result;
``translation``  its translation, or the transformed point (``apply``), or the
                 translation part ``u`` of the exp coords (``to_exp_coords``);
``vector``       ``to_exp_coords``: the rotation vector ``ω``;
                 ``to_dual_quaternion``: unused (the rotation is the real part);
``dual``         ``to_dual_quaternion``: the dual part ``[x, y, z, w]``;
``scale``        the translation scale the error is measured in (in ulps of
                 it): the largest absolute translation-like coordinate among
                 the inputs, the exact result and the exact exp coords the
                 operation goes through: translations and points; the ``u``
                 of exp coords (``from_exp_coords``, ``to_exp_coords``,
                 ``round_trip``); twice the dual part over the real part's
                 norm (``from_dual_quaternion``); the twist ``n·u`` of
                 ``pow``.

Operations: ``from_exp_coords`` (6), ``to_exp_coords`` (7), ``from_dual_quaternion``
(8, not normalised, the dual part not orthogonal: scipy's normalisation),
``to_dual_quaternion`` (7), ``from_matrix4`` (16 row-major, a rigid 4x4
rounded), ``compose`` (7 + 7: a·b), ``inverse`` (7), ``apply`` (7 + point),
``pow`` (7, parameter n), ``interpolate`` (7 + 7, parameter t: a·(a⁻¹b)ᵗ),
``round_trip`` (7: to_matrix4 → from_matrix4 → to_dual_quaternion →
from_dual_quaternion → to_exp_coords → from_exp_coords; the truth is the input).

Categories: ``random`` (angles anywhere, translations 1e-3 … 1e3 per
coordinate), ``near_zero`` (angles 1e-8, 1e-12, 1e-300 and log-uniform
1e-16 … 1e-2), ``near_pi`` (π − 1e-12 … π − 1e-2; for ``from_exp_coords``
also the rounded π itself), ``exactly_pi`` (half turns: the quaternion
``(0, axis)``, whose w stays exactly 0 when rounded; the log takes the
canonical axis, first non-zero component positive; ``from_exp_coords`` at
the rounded π; ``interpolate`` between transforms a near-π screw apart, as at
exactly π the rounding of the end may turn the screw the other way).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as base  # noqa: E402
from generate_accuracy_fixture import log_uniform, random_axis  # noqa: E402
from exact_algebra import canonical, f64, qmul, qnormalize, quat_to_matrix, split_dd  # noqa: E402
from mpmath import mp, mpf  # noqa: E402

SEED = 20261224
DIGITS = base.DIGITS
ROOT = base.ROOT
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "rigid.json"
GENERATOR = "scripts/generate_rigid_fixture.py"
PER_KIND = 60
CATEGORIES = ("random", "near_zero", "near_pi", "exactly_pi")
OPERATIONS = ("from_exp_coords", "to_exp_coords", "from_dual_quaternion", "to_dual_quaternion",
              "from_matrix4", "compose", "inverse", "apply", "pow", "interpolate", "round_trip")
ZERO_ANGLES = (mpf("1e-8"), mpf("1e-12"), mpf("1e-300"))


# ---------------------------------------------------------------------------
# exact SE(3) algebra: a transform is (q, t), q a unit quaternion (w, x, y, z)
# tuple of mpf, t a 3-tuple of mpf


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def rotate(q, v):
    p = qmul(qmul(q, (mpf(0), v[0], v[1], v[2])), (q[0], -q[1], -q[2], -q[3]))
    return (p[1], p[2], p[3])


def compose(a, b):
    qa, ta = a
    qb, tb = b
    moved = rotate(qa, tb)
    return qnormalize(qmul(qa, qb)), tuple(moved[k] + ta[k] for k in range(3))


def inverse(a):
    q, t = a
    qi = (q[0], -q[1], -q[2], -q[3])
    back = rotate(qi, t)
    return qi, tuple(-c for c in back)


def digits_for(theta):
    """Working digits that keep 40 digits in the cancelling coefficients at angle theta."""
    if theta == 0:
        return DIGITS
    return DIGITS + 10 + max(0, 2 * int(mp.ceil(-mp.log10(theta))))


def exp_se3(omega, u):
    theta = mp.sqrt(sum(c * c for c in omega))
    if theta == 0:
        return (mpf(1), mpf(0), mpf(0), mpf(0)), tuple(u)
    with mp.workdps(digits_for(theta)):
        h = theta / 2
        s = mp.sin(h) / theta
        q = (mp.cos(h), omega[0] * s, omega[1] * s, omega[2] * s)
        k1 = (1 - mp.cos(theta)) / theta ** 2
        k2 = (theta - mp.sin(theta)) / theta ** 3
        wu = cross(omega, u)
        wwu = cross(omega, wu)
        t = tuple(u[k] + k1 * wu[k] + k2 * wwu[k] for k in range(3))
    return tuple(+c for c in qnormalize(q)), tuple(+c for c in t)


def log_se3(a):
    """(omega, u): the rotation vector of the canonical quaternion (angle in [0, pi]) and V^-1 t."""
    q, t = a
    q = canonical(q)
    v = q[1:]
    s = mp.sqrt(sum(c * c for c in v))
    if s == 0:
        return (mpf(0),) * 3, tuple(t)
    theta = 2 * mp.atan2(s, q[0])
    with mp.workdps(digits_for(theta)):
        omega = tuple(c * theta / s for c in v)
        h = theta / 2
        k = (1 - h * mp.cos(h) / mp.sin(h)) / theta ** 2
        wt = cross(omega, t)
        wwt = cross(omega, wt)
        u = tuple(t[i] - wt[i] / 2 + k * wwt[i] for i in range(3))
    return tuple(+c for c in omega), tuple(+c for c in u)


def pow_se3(a, n):
    omega, u = log_se3(a)
    return exp_se3(tuple(n * c for c in omega), tuple(n * c for c in u))


def dual_of(a):
    q, t = a
    q = canonical(q)
    return q, tuple(c / 2 for c in qmul((mpf(0), t[0], t[1], t[2]), q))


def from_dual(real, dual):
    """scipy's from_dual_quat, exactly: both parts / |real|, the real component of the dual removed."""
    n = mp.sqrt(sum(c * c for c in real))
    r = tuple(c / n for c in real)
    d = tuple(c / n for c in dual)
    dot = sum(x * y for x, y in zip(r, d))
    d = tuple(d[k] - dot * r[k] for k in range(4))
    p = qmul(d, (r[0], -r[1], -r[2], -r[3]))
    return r, (2 * p[1], 2 * p[2], 2 * p[3])


# ---------------------------------------------------------------------------
# random inputs


def random_translation(rng):
    return [rng.choice([-1.0, 1.0]) * log_uniform(rng, -3, 3) for _ in range(3)]


def angle_for(rng, category, k):
    if category == "random":
        return mpf(rng.uniform(0, math.pi))
    if category == "near_zero":
        if k % 4 < 3:
            return ZERO_ANGLES[k % 4]
        return mpf(log_uniform(rng, -16, -2))
    return mp.pi - mpf(log_uniform(rng, -12, -2))


def random_transform(rng, category, k):
    """7 f64 (q xyzw rounded, maybe scaled and negated; t) and the exact transform they stand for."""
    if category == "exactly_pi":
        q = base.half_turn_quat(random_axis(rng))  # w = 0 exactly, also after rounding
    else:
        q = base.axis_angle_quat(random_axis(rng), angle_for(rng, category, k))
    scale = rng.choice([1.0, 1.0, -1.0, 3.0, 1e-3])
    qf = [f64(c * scale) for c in (q[1], q[2], q[3], q[0])]
    t = random_translation(rng)
    exact_q = qnormalize(tuple(mpf(c) for c in (qf[3], qf[0], qf[1], qf[2])))
    return qf + t, (exact_q, tuple(mpf(c) for c in t))


def rounded_exp_coords(rng, category, k):
    if category == "exactly_pi" or (category == "near_pi" and k % 5 == 0):
        theta = mpf(math.pi)  # the rounded pi itself
    else:
        theta = angle_for(rng, category, k)
    axis = random_axis(rng)
    omega = [f64(c * theta) for c in axis]
    u = random_translation(rng)
    return omega + u


# ---------------------------------------------------------------------------
# cases


def dd(values):
    hi, lo = zip(*(split_dd(mpf(c)) for c in values))
    return list(hi), list(lo)


def largest(*groups):
    return max(abs(float(c)) for g in groups for c in g)


def case(category, operation, inputs, result, scale, parameter=0.0, vector=None, dual=None):
    q, t = result
    rh, rl = dd(canonical(q))
    th, tl = dd(t)
    out = {"category": category, "operation": operation, "input": inputs, "parameter": parameter,
           "rotation_hi": rh, "rotation_lo": rl, "translation_hi": th, "translation_lo": tl,
           "scale": scale}
    if vector is not None:
        out["vector_hi"], out["vector_lo"] = dd(vector)
    if dual is not None:
        out["dual_hi"], out["dual_lo"] = dd(dual)
    return out


def generate(rng):
    cases = []
    for category in CATEGORIES:
        for k in range(PER_KIND):
            v = rounded_exp_coords(rng, category, k)
            r = exp_se3(tuple(map(mpf, v[:3])), tuple(map(mpf, v[3:])))
            cases.append(case(category, "from_exp_coords", v, r, largest(v[3:], r[1])))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            omega, u = log_se3(a)
            cases.append(case(category, "to_exp_coords", x, (a[0], u), largest(x[4:], u), vector=omega))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            real, dual = dual_of(a)
            # Scaled, the dual part nudged off orthogonal by a multiple of the real part.
            s = rng.choice([1.0, 1.0, -2.0, 1e-5, 1e5])
            skew = rng.choice([0.0, 0.0, 0.3, -1e-3])
            dual = tuple(dual[i] + skew * real[i] for i in range(4))
            numbers = [f64(c * s) for c in (real[1], real[2], real[3], real[0],
                                            dual[1], dual[2], dual[3], dual[0])]
            r_in = tuple(mpf(numbers[i]) for i in (3, 0, 1, 2))
            d_in = tuple(mpf(numbers[i]) for i in (7, 4, 5, 6))
            result = from_dual(r_in, d_in)
            norm = mp.sqrt(sum(c * c for c in r_in))
            twice_dual = [2 * c / norm for c in d_in]
            cases.append(case(category, "from_dual_quaternion", numbers, result,
                              largest(result[1], twice_dual)))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            real, dual = dual_of(a)
            cases.append(case(category, "to_dual_quaternion", x, a, largest(x[4:]),
                              dual=(dual[1], dual[2], dual[3], dual[0])))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            m = quat_to_matrix(a[0])
            t = x[4:]
            m16 = [f64(m[0][0]), f64(m[0][1]), f64(m[0][2]), t[0], f64(m[1][0]), f64(m[1][1]),
                   f64(m[1][2]), t[1], f64(m[2][0]), f64(m[2][1]), f64(m[2][2]), t[2],
                   0.0, 0.0, 0.0, 1.0]
            # The truth: the rotation nearest to the rounded matrix's normalised columns.
            q = m4.truth_of(m16, False)
            cases.append(case(category, "from_matrix4", m16, (q, tuple(map(mpf, t))), largest(t)))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            y, b = random_transform(rng, "random", k)
            r = compose(a, b)
            cases.append(case(category, "compose", x + y, r, largest(x[4:], y[4:], r[1])))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            r = inverse(a)
            cases.append(case(category, "inverse", x, r, largest(x[4:], r[1])))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            p = random_translation(rng)
            moved = rotate(a[0], tuple(map(mpf, p)))
            out = tuple(moved[i] + a[1][i] for i in range(3))
            cases.append(case(category, "apply", x + p, (a[0], out), largest(x[4:], p, out)))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            n = rng.choice([0.5, 2.0, -0.5, 1.0 / 3.0, 3.0, -2.5]) if k % 2 else rng.uniform(-3, 3)
            r = pow_se3(a, mpf(n))
            twist = [n * c for c in log_se3(a)[1]]
            cases.append(case(category, "pow", x, r, largest(x[4:], r[1], twist), parameter=n))
        for k in range(PER_KIND):
            # b = a · c with c of this category's angle: the screw between them has it.
            x, a = random_transform(rng, "random", k)
            # (at exactly π the rounding of b may turn the screw the other way: near π instead)
            z, c = random_transform(rng, "near_pi" if category == "exactly_pi" else category, k)
            b_exact = compose(a, c)
            b = [f64(v) for v in (b_exact[0][1], b_exact[0][2], b_exact[0][3], b_exact[0][0])]
            b += [f64(v) for v in b_exact[1]]
            b_in = (qnormalize(tuple(mpf(b[i]) for i in (3, 0, 1, 2))), tuple(map(mpf, b[4:])))
            t = rng.uniform(-0.5, 1.5)
            relative = compose(inverse(a), b_in)
            r = compose(a, pow_se3(relative, mpf(t)))
            cases.append(case(category, "interpolate", x + b, r, largest(x[4:], b[4:], r[1]),
                              parameter=t))
        for k in range(PER_KIND):
            x, a = random_transform(rng, category, k)
            cases.append(case(category, "round_trip", x, a, largest(x[4:], log_se3(a)[1])))
    return cases


def self_check():
    """exp and log invert each other; the dual round trip; pow(2) = a·a."""
    rng = random.Random(1)
    for category in CATEGORIES:
        for k in range(4):
            _, a = random_transform(rng, category, k)
            omega, u = log_se3(a)
            q, t = exp_se3(omega, u)
            assert base.angle_between(q, a[0]) < mpf("1e-35")
            assert max(abs(t[i] - a[1][i]) for i in range(3)) < mpf("1e-33")
            real, dual = dual_of(a)
            q, t = from_dual(real, dual)
            assert max(abs(t[i] - a[1][i]) for i in range(3)) < mpf("1e-33")
            q, t = pow_se3(a, mpf(2))
            q2, t2 = compose(a, a)
            assert base.angle_between(q, q2) < mpf("1e-33")
            assert max(abs(t[i] - t2[i]) for i in range(3)) < mpf("1e-30")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    mp.dps = DIGITS
    self_check()
    cases = generate(random.Random(SEED))
    header = {"generator": GENERATOR, "digits": DIGITS, "seed": SEED}
    head = json.dumps(header)[:-1] + ', "cases": [\n'
    body = ",\n".join(json.dumps(c, allow_nan=False) for c in cases)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(head + body + "\n]}\n", encoding="utf-8")
    assert json.loads(args.output.read_text(encoding="utf-8"))["cases"] == cases
    counts = Counter((c["category"], c["operation"]) for c in cases)
    print(", ".join(f"{c} {sum(n for (cat, _), n in counts.items() if cat == c)}" for c in CATEGORIES),
          f"({len(cases)} cases) -> {args.output}")


import generate_matrix4_fixture as m4  # noqa: E402

if __name__ == "__main__":
    main()
