#!/usr/bin/env python3
"""Write the high-precision accuracy fixture ``tests/fixtures/accuracy.json``.

Run it from anywhere with

    python3 scripts/generate_accuracy_fixture.py            # rewrites tests/fixtures/accuracy.json
    python3 scripts/generate_accuracy_fixture.py --output /tmp/accuracy.json

It needs Python 3.11+ and ``mpmath`` (``pip install mpmath``), nothing else.  The
output is deterministic: every random choice comes from
``random.Random(20261213)`` and every computation is done by mpmath at 40 decimal
digits (``mp.dps = 40``), so running it again reproduces the committed file byte
for byte.  The fixture is data: edit this script, never the JSON.

What the file holds
-------------------
One JSON object ``{"generator", "digits", "seed", "cases"}``.  Each case is a
conversion (or a SLERP) applied to plain f64 inputs, together with the exact
rotation those inputs denote:

``category``
    ``near_zero``, ``near_pi``, ``exactly_pi``, ``random``, ``euler_near_lock``,
    ``euler_at_lock``, ``slerp_nearly_equal``, ``slerp_nearly_opposite`` or
    ``unit_norm_ulps`` -- which adversarial family the input comes from.
``operation``
    what the Rust side must compute: ``quaternion_to_matrix``,
    ``quaternion_to_axis_angle``, ``quaternion_to_rotation_vector``,
    ``matrix_to_quaternion``, ``matrix_to_axis_angle``,
    ``axis_angle_to_quaternion``, ``rotation_vector_to_quaternion``,
    ``euler_to_quaternion``, ``quaternion_to_euler``, ``matrix_to_euler`` or
    ``slerp``.
``input``
    the f64 inputs: a quaternion ``[w, x, y, z]``, a row-major 3x3 matrix (9
    numbers), ``[ax, ay, az, angle]``, a rotation vector ``[vx, vy, vz]``, Euler
    angles ``[a, b, c]`` (radians), or ``[w0, x0, y0, z0, w1, x1, y1, z1, t]``.
``sequence``
    (Euler operations only) one of the 24 scipy sequences, e.g. ``"ZYX"``.
``gimbal_lock``
    (``quaternion_to_euler`` / ``matrix_to_euler`` only) true exactly for the
    ``euler_at_lock`` cases, whose exact middle angle is asserted to lie within
    1e-15 of the singular value.
``truth_hi``, ``truth_lo``
    the exact rotation as a canonical unit quaternion ``[w, x, y, z]`` (w > 0;
    if w == 0 the first non-zero of x, y, z is positive), stored as a
    double-double: ``hi`` is each component rounded to the nearest f64 and
    ``lo`` is ``exact - hi`` rounded to the nearest f64.

The truth is computed from the exact binary value of the f64 inputs
(``mpmath.mpf(float)`` is exact), never from the value they were rounded from:

* quaternion input: its exact normalisation;
* matrix input: the rotation nearest (Frobenius) to the given f64 matrix, i.e. the
  dominant eigenvector of the symmetric 4x4 Davenport/Bar-Itzhack matrix
  (``mpmath.eigsy``), cross-checked against a Newton polar decomposition;
* axis-angle input: ``(cos(angle/2), n sin(angle/2))`` with the axis normalised
  exactly; rotation vector: ``theta = |v|``, ``(cos(theta/2), v/theta sin(theta/2))``;
* Euler input: the product of the three elementary quaternions;
* SLERP: the slerp of the exactly normalised inputs (flip q1 when dot < 0,
  strictly; result q0 at Omega = 0; t outside [0, 1] extrapolates).

At 40 digits each component is obtained with an absolute error of about 1e-41, so
a component below 1e-38 cannot be told from round-off of an exact zero (the w of
the half turn nearest to a symmetric matrix, a term that cancels exactly in an
Euler product).  Such components are written as exact zeros, in the truths and in
the exact rotations and matrices the inputs are rounded from; this moves a
rotation by less than 1e-38 rad and keeps round-off from choosing a sign.  (The
generator asserts that no truth component lies between 1e-38 and 1e-37, so the
cut is never ambiguous.)

Conventions: Hamilton quaternions (ij = k), active rotations ``v' = q v q*``,
matrices act on column vectors.  Euler sequences follow scipy: upper case is
intrinsic (``"ZYX"``, angles (a, b, c): ``q = qz(a) qy(b) qx(c)``), lower case is
extrinsic (``"xyz"``, angles (a, b, c): ``q = qz(c) qy(b) qx(a)``), with the
elementary ``qx(t) = (cos t/2, sin t/2, 0, 0)`` and so on.

Floats are written with ``repr`` (shortest round trip), so a correct parser
(serde_json with ``float_roundtrip``) reads back exactly the same f64 values.

The script checks itself as it goes (assertions): Hamilton's ij = k, the
elementary matrices, the lecture's worked examples, every Euler truth against the
product of elementary matrices, every matrix truth against the polar
decomposition and the optimality condition, every SLERP truth against
``q0 (q0* q1)^t``, unit norm of every truth to 1e-35, and the gimbal-lock labels.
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

from mpmath import mp, mpf

sys.path.insert(0, str(Path(__file__).resolve().parent))
from exact_algebra import canonical, f64, qmul, qneg, qnorm, qnormalize, quat_to_matrix, split_dd  # noqa: E402,F401

DIGITS = 40
SEED = 20261213
mp.dps = DIGITS

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "accuracy.json"
GENERATOR = "scripts/generate_accuracy_fixture.py"

UNIT_TOL = mpf("1e-35")  # every truth has | |q| - 1 | below this
CHECK_TOL = mpf("1e-34")  # agreement of two independent exact computations
# At 40 digits the components of a unit quaternion (and the entries of a rotation
# matrix) are computed with an absolute error of ~1e-41, so a value below TINY is
# indistinguishable from round-off of an exact zero (e.g. the w of the nearest
# rotation to a symmetric matrix, which is exactly a half turn, or a component that
# cancels exactly in an Euler product).  Such values are set to exactly 0, in the
# truths and in the exact rotations the inputs are rounded from; that moves a
# rotation by less than 1e-38 rad and keeps round-off from choosing signs.
TINY = mpf("1e-38")
AT_LOCK_MAX = mpf("1e-15")  # |middle angle - singular value| for euler_at_lock
NOT_LOCK_MIN = mpf("1e-13")  # ... and the least distance for every other Euler case

CATEGORIES = (
    "near_zero",
    "near_pi",
    "exactly_pi",
    "random",
    "euler_near_lock",
    "euler_at_lock",
    "slerp_nearly_equal",
    "slerp_nearly_opposite",
    "unit_norm_ulps",
)
INPUT_LEN = {
    "quaternion_to_matrix": 4,
    "quaternion_to_axis_angle": 4,
    "quaternion_to_rotation_vector": 4,
    "matrix_to_quaternion": 9,
    "matrix_to_axis_angle": 9,
    "axis_angle_to_quaternion": 4,
    "rotation_vector_to_quaternion": 3,
    "euler_to_quaternion": 3,
    "quaternion_to_euler": 4,
    "matrix_to_euler": 9,
    "slerp": 9,
}
EULER_OPS = ("euler_to_quaternion", "quaternion_to_euler", "matrix_to_euler")
EULER_OUTPUT_OPS = ("quaternion_to_euler", "matrix_to_euler")
PLAIN_OPS = (
    "quaternion_to_matrix",
    "quaternion_to_axis_angle",
    "quaternion_to_rotation_vector",
    "matrix_to_quaternion",
    "matrix_to_axis_angle",
    "axis_angle_to_quaternion",
    "rotation_vector_to_quaternion",
)

TAIT_BRYAN = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx")
PROPER = ("xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
SEQUENCES = tuple(s for base in TAIT_BRYAN + PROPER for s in (base.upper(), base))
AXIS_INDEX = {"x": 0, "y": 1, "z": 2}

PI = math.pi  # float(pi): the f64 just below pi
HALF_PI = math.pi / 2  # float(pi/2), exact halving of float(pi)


# ---------------------------------------------------------------------------
# f64 <-> exact


def exact(x: float) -> mpf:
    """The exact value of an f64."""
    assert isinstance(x, float) and math.isfinite(x), x
    return mpf(x)


def clean(values):
    """Set the components below TINY (round-off level at 40 digits) to exactly 0."""
    return tuple(mpf(0) if abs(c) < TINY else c for c in values)


# ---------------------------------------------------------------------------
# exact quaternion and matrix algebra (tuples of mpf)


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def qdot(p, q):
    return sum(a * b for a, b in zip(p, q))


def angle_between(p, q):
    """Geodesic angle in SO(3) between the rotations of unit quaternions p and q."""
    if qdot(p, q) < 0:
        q = qneg(q)
    a = qnorm(tuple(x - y for x, y in zip(p, q)))
    b = qnorm(tuple(x + y for x, y in zip(p, q)))
    return 4 * mp.atan2(a, b)  # the angle on S^3 is 2 atan2(a, b); in SO(3) twice that


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def max_abs_diff(a, b):
    return max(abs(a[i][j] - b[i][j]) for i in range(3) for j in range(3))


def rows(m9):
    return [[m9[3 * i + j] for j in range(3)] for i in range(3)]


def elem_quat(axis: str, t):
    h = mpf(t) / 2
    q = [mp.cos(h), mpf(0), mpf(0), mpf(0)]
    q[1 + AXIS_INDEX[axis]] = mp.sin(h)
    return tuple(q)


def elem_matrix(axis: str, t):
    c, s = mp.cos(t), mp.sin(t)
    one, zero = mpf(1), mpf(0)
    if axis == "x":
        return [[one, zero, zero], [zero, c, -s], [zero, s, c]]
    if axis == "y":
        return [[c, zero, s], [zero, one, zero], [-s, zero, c]]
    return [[c, -s, zero], [s, c, zero], [zero, zero, one]]


def euler_factors(seq: str, angles):
    """(axis, angle) pairs, left to right in the product, for a scipy sequence."""
    s = seq.lower()
    a, b, c = angles
    if seq.isupper():  # intrinsic: R = R_s0(a) R_s1(b) R_s2(c)
        return [(s[0], a), (s[1], b), (s[2], c)]
    return [(s[2], c), (s[1], b), (s[0], a)]  # extrinsic: R = R_s2(c) R_s1(b) R_s0(a)


def euler_quat(seq: str, angles):
    q = (mpf(1), mpf(0), mpf(0), mpf(0))
    for axis, t in euler_factors(seq, angles):
        q = qmul(q, elem_quat(axis, t))
    return q


def euler_matrix(seq: str, angles):
    m = [[mpf(int(i == j)) for j in range(3)] for i in range(3)]
    for axis, t in euler_factors(seq, angles):
        m = matmul(m, elem_matrix(axis, t))
    return m


def axis_angle_quat(n, theta):
    """Quaternion of rotation by theta about the unit vector n."""
    h = mpf(theta) / 2
    s = mp.sin(h)
    return (mp.cos(h), n[0] * s, n[1] * s, n[2] * s)


def half_turn_quat(n):
    """The exact rotation by pi about unit n: (0, n) (cos(pi/2) computed is not 0)."""
    return (mpf(0), n[0], n[1], n[2])


def unit_vector(v):
    n = mp.sqrt(sum(c * c for c in v))
    assert n > 0
    return tuple(mpf(c) / n for c in v)


def lock_distance(q, seq: str):
    """Distance of the exact middle Euler angle of q from its singular value(s).

    With L the left-most and R the right-most factor's axis in the product,
    e_L . (M e_R) is sin(b) (Tait-Bryan, singular at b = +-pi/2) or cos(b)
    (proper, singular at b = 0, pi), so the distance is the angle between M e_R
    and the line through e_L: atan2(|e_L x M e_R|, |e_L . M e_R|).
    """
    factors = euler_factors(seq, (0, 0, 0))
    i, j = AXIS_INDEX[factors[0][0]], AXIS_INDEX[factors[2][0]]
    m = quat_to_matrix(q)
    u = [m[r][j] for r in range(3)]
    others = [u[r] for r in range(3) if r != i]
    return mp.atan2(mp.hypot(others[0], others[1]), abs(u[i]))


# ---------------------------------------------------------------------------
# truths from f64 inputs


def nearest_rotation(m9):
    """Unit quaternion of the rotation nearest (Frobenius) to the exact f64 matrix."""
    m = rows([exact(v) for v in m9])
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    # tr(R(q)^T M) = q^T K q for unit q = (w, x, y, z).
    k = mp.matrix(
        [
            [m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01],
            [m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20],
            [m02 - m20, m01 + m10, -m00 + m11 - m22, m12 + m21],
            [m10 - m01, m02 + m20, m12 + m21, -m00 - m11 + m22],
        ]
    )
    evals, evecs = mp.eigsy(k)
    order = sorted(range(4), key=lambda i: evals[i])
    top, second = order[3], order[2]
    assert evals[top] - evals[second] > 1, "dominant eigenvalue not well separated"
    q = tuple(evecs[r, top] for r in range(4))
    q = canonical(qnormalize(clean(q)))

    r = quat_to_matrix(q)
    # Optimality: R^T M is symmetric (stationary point of tr(R^T M) on SO(3)).
    s = matmul(transpose(r), m)
    assert max(abs(s[a][b] - s[b][a]) for a in range(3) for b in range(3)) < UNIT_TOL
    # Cross-check with the orthogonal polar factor, by Newton's iteration.
    x = mp.matrix(m)
    for _ in range(100):
        nxt = (x + mp.inverse(x).T) / 2
        done = mp.mnorm(nxt - x, 1) < mpf("1e-38")
        x = nxt
        if done:
            break
    else:
        raise AssertionError("polar iteration did not converge")
    polar = [[x[a, b] for b in range(3)] for a in range(3)]
    assert max_abs_diff(polar, r) < CHECK_TOL, max_abs_diff(polar, r)
    return q


def slerp_exact(q0, q1, t):
    q0 = qnormalize(q0)
    q1 = qnormalize(q1)
    if qdot(q0, q1) < 0:  # strictly: at dot == 0, keep q1
        q1 = qneg(q1)
    a = qnorm(tuple(x - y for x, y in zip(q0, q1)))
    b = qnorm(tuple(x + y for x, y in zip(q0, q1)))
    omega = 2 * mp.atan2(a, b)
    if omega == 0:
        return q0
    s = mp.sin(omega)
    w0 = mp.sin((1 - t) * omega) / s
    w1 = mp.sin(t * omega) / s
    result = tuple(w0 * x + w1 * y for x, y in zip(q0, q1))

    # Independent check: q0 (q0* q1)^t through the axis-angle of the relative rotation.
    rel = qmul(qconj(q0), q1)
    vnorm = mp.sqrt(rel[1] ** 2 + rel[2] ** 2 + rel[3] ** 2)
    theta = 2 * mp.atan2(vnorm, rel[0])
    n = tuple(c / vnorm for c in rel[1:])
    other = qmul(q0, axis_angle_quat(n, t * theta))
    assert max(abs(x - y) for x, y in zip(result, other)) < CHECK_TOL
    return result


def truth_of(operation: str, inputs: list[float], sequence: str | None):
    e = [exact(v) for v in inputs]
    if operation.startswith("quaternion_to_"):
        return qnormalize(tuple(e))
    if operation.startswith("matrix_to_"):
        return nearest_rotation(inputs)
    if operation == "axis_angle_to_quaternion":
        return axis_angle_quat(unit_vector(e[:3]), e[3])
    if operation == "rotation_vector_to_quaternion":
        theta = mp.sqrt(sum(c * c for c in e))
        if theta == 0:
            return (mpf(1), mpf(0), mpf(0), mpf(0))
        s = mp.sin(theta / 2) / theta
        return (mp.cos(theta / 2), e[0] * s, e[1] * s, e[2] * s)
    if operation == "euler_to_quaternion":
        q = euler_quat(sequence, e)
        assert max_abs_diff(quat_to_matrix(q), euler_matrix(sequence, e)) < UNIT_TOL
        return q
    if operation == "slerp":
        return slerp_exact(tuple(e[0:4]), tuple(e[4:8]), e[8])
    raise AssertionError(operation)


# ---------------------------------------------------------------------------
# the fixture


class Fixture:
    def __init__(self):
        self.cases = []

    def add(self, category, operation, inputs, sequence=None, gimbal_lock=None, intended=None,
            intended_tol=mpf("1e-14")):
        """Append a case; the truth is computed from the f64 inputs.

        ``intended`` is the exact rotation the inputs were rounded from; the truth
        must be within ``intended_tol`` rad of it (catches generator mistakes).
        """
        assert category in CATEGORIES, category
        assert len(inputs) == INPUT_LEN[operation], (operation, inputs)
        inputs = [float(v) for v in inputs]
        for v in inputs:
            assert math.isfinite(v)
        if operation in EULER_OPS:
            assert sequence in SEQUENCES, sequence
        else:
            assert sequence is None
        if operation in EULER_OUTPUT_OPS:
            assert isinstance(gimbal_lock, bool)
            assert gimbal_lock == (category == "euler_at_lock")
        else:
            assert gimbal_lock is None

        q = canonical(clean(truth_of(operation, inputs, sequence)))
        for c in q:  # nothing close to the snapping threshold: the snap is unambiguous
            assert c == 0 or abs(c) > 10 * TINY, (category, operation, inputs, c)
        assert abs(qnorm(q) - 1) < UNIT_TOL, qnorm(q)
        if intended is not None:
            err = angle_between(q, qnormalize(intended))
            assert err < intended_tol, (category, operation, inputs, err)
        if operation in EULER_OUTPUT_OPS:
            d = lock_distance(q, sequence)
            if gimbal_lock:
                assert d < AT_LOCK_MAX, (sequence, inputs, d)
            else:
                assert d > NOT_LOCK_MIN, (sequence, inputs, d)

        hi, lo = zip(*(split_dd(c) for c in q))
        case = {"category": category, "operation": operation}
        if sequence is not None:
            case["sequence"] = sequence
        if gimbal_lock is not None:
            case["gimbal_lock"] = gimbal_lock
        case["input"] = inputs
        case["truth_hi"] = list(hi)
        case["truth_lo"] = list(lo)
        self.cases.append(case)


# ---------------------------------------------------------------------------
# random draws (all from one seeded generator)

SPECIAL_AXES = [
    unit_vector(v)
    for v in [
        (1, 0, 0),
        (0, 1, 0),
        (0, 0, 1),
        (-1, 0, 0),
        (0, -1, 0),
        (0, 0, -1),
        (1, 1, 0),
        (1, -1, 0),
        (0, 1, -1),
        (-1, 0, 1),
        (1, 1, 1),
        (1, -1, 1),
        (-1, -1, -1),
        (-2, 1, 3),
    ]
]


def log_uniform(rng, lo, hi):
    """10 to a power uniform in [lo, hi] (a float): magnitudes spread evenly over decades."""
    return 10 ** rng.uniform(lo, hi)


def random_axis(rng):
    """A uniformly random unit axis in mpmath numbers (away from the zero vector)."""
    while True:
        v = [mpf(rng.gauss(0, 1)) for _ in range(3)]
        n = mp.sqrt(sum(c * c for c in v))
        if n > mpf("1e-3"):
            return tuple(c / n for c in v)


def rand_unit_vector(rng):
    while True:
        v = [rng.gauss(0.0, 1.0) for _ in range(3)]
        if sum(c * c for c in v) > 1e-6:
            return unit_vector([mpf(c) for c in v])


def rand_quat(rng):
    """Uniformly distributed unit quaternion (Shoemake), exact."""
    u1, u2, u3 = (mpf(rng.random()) for _ in range(3))
    a, b = mp.sqrt(1 - u1), mp.sqrt(u1)
    return (b * mp.cos(2 * mp.pi * u3), a * mp.sin(2 * mp.pi * u2),
            a * mp.cos(2 * mp.pi * u2), b * mp.sin(2 * mp.pi * u3))


def to_axis_angle(q):
    """(unit axis, angle in [0, pi]) of an exact unit quaternion (not the identity)."""
    if q[0] < 0:
        q = qneg(q)
    v = q[1:]
    vn = mp.sqrt(sum(c * c for c in v))
    return tuple(c / vn for c in v), 2 * mp.atan2(vn, q[0])


def rounded(values):
    """f64 inputs from exact values (round-off-level values become exact zeros)."""
    return [f64(v) for v in clean(values)]


def maybe_negate(rng, values, p=0.3):
    return [-v for v in values] if rng.random() < p else values


def quat_inputs(rng, q):
    return maybe_negate(rng, rounded(q))


def matrix_inputs(q):
    return rounded([c for row in quat_to_matrix(clean(q)) for c in row])


# ---------------------------------------------------------------------------
# categories

SMALL_ANGLES = ["1e-12"] * 10 + [
    "1e-15", "3e-15", "1e-14", "1e-13", "5e-13", "2e-12", "1e-11", "1e-10", "1e-9", "1e-8",
]
PER_OP = 20


def axis_for(rng, i, offset):
    if i % 2 == 0 and i < 16:
        return SPECIAL_AXES[(i // 2 + offset) % len(SPECIAL_AXES)]
    return rand_unit_vector(rng)


def gen_small_and_near_pi(fx, rng, category):
    for op_index, op in enumerate(PLAIN_OPS):
        for i in range(PER_OP):
            n = axis_for(rng, i, 3 * op_index)
            delta = mpf(SMALL_ANGLES[(7 * i + op_index) % len(SMALL_ANGLES)])
            theta = delta if category == "near_zero" else mp.pi - delta
            q = axis_angle_quat(n, theta)
            if op.startswith("quaternion_to_"):
                fx.add(category, op, quat_inputs(rng, q), intended=q)
            elif op.startswith("matrix_to_"):
                fx.add(category, op, matrix_inputs(q), intended=q)
            elif op == "axis_angle_to_quaternion":
                axis, angle = n, theta
                r = rng.random()
                if r < 0.25:  # the same rotation as (-n, -theta)
                    axis, angle = tuple(-c for c in n), -theta
                elif r < 0.4 and category == "near_pi":  # pi + delta: w < 0
                    angle = mp.pi + delta
                if rng.random() < 0.3:  # a non-unit axis
                    s = mpf(rng.uniform(0.25, 4.0))
                    axis = tuple(c * s for c in axis)
                inputs = rounded(axis) + [f64(angle)]
                fx.add(category, op, inputs, intended=axis_angle_quat(unit_vector(axis), angle))
            else:  # rotation_vector_to_quaternion
                angle = theta
                if category == "near_pi" and rng.random() < 0.3:
                    angle = mp.pi + delta
                v = tuple(c * angle for c in n)
                fx.add(category, op, rounded(v), intended=axis_angle_quat(n, angle))


def gen_exactly_pi(fx, rng):
    category = "exactly_pi"
    for op_index, op in enumerate(PLAIN_OPS):
        for i in range(PER_OP):
            if i < len(SPECIAL_AXES):
                n = SPECIAL_AXES[(i + op_index) % len(SPECIAL_AXES)]
            else:
                n = rand_unit_vector(rng)
            q = half_turn_quat(n)
            if op.startswith("quaternion_to_"):
                fx.add(category, op, quat_inputs(rng, q), intended=q)
            elif op.startswith("matrix_to_"):
                m = [[2 * n[a] * n[b] - (1 if a == b else 0) for b in range(3)] for a in range(3)]
                assert max_abs_diff(m, quat_to_matrix(q)) < UNIT_TOL
                fx.add(category, op, rounded([c for row in m for c in row]), intended=q)
            elif op == "axis_angle_to_quaternion":
                angle = -PI if rng.random() < 0.25 else PI
                axis = n
                if rng.random() < 0.25:
                    s = mpf(rng.uniform(0.25, 4.0))
                    axis = tuple(c * s for c in axis)
                fx.add(category, op, rounded(axis) + [angle], intended=q)
            else:
                fx.add(category, op, rounded([c * mp.pi for c in n]), intended=q)


def gen_random(fx, rng):
    category = "random"
    for op in PLAIN_OPS:
        for _ in range(PER_OP):
            q = rand_quat(rng)
            if op.startswith("quaternion_to_"):
                fx.add(category, op, quat_inputs(rng, q), intended=q)
            elif op.startswith("matrix_to_"):
                fx.add(category, op, matrix_inputs(q), intended=q)
            else:
                n, theta = to_axis_angle(q)
                r = rng.random()
                if r < 0.15:
                    theta = theta - 2 * mp.pi  # |angle| in [pi, 2pi], same rotation
                elif r < 0.3:
                    n, theta = tuple(-c for c in n), -theta
                if op == "axis_angle_to_quaternion":
                    axis = n
                    if rng.random() < 0.25:
                        s = mpf(rng.uniform(0.25, 4.0))
                        axis = tuple(c * s for c in axis)
                    fx.add(category, op, rounded(axis) + [f64(theta)], intended=q)
                else:
                    fx.add(category, op, rounded([c * theta for c in n]), intended=q)


def is_tait_bryan(seq):
    return len(set(seq.lower())) == 3


def lock_values(seq):
    """(f64 lock value, exact lock value) pairs of the middle angle."""
    if is_tait_bryan(seq):
        return [(HALF_PI, mp.pi / 2), (-HALF_PI, -mp.pi / 2)]
    return [(0.0, mpf(0)), (PI, mp.pi)]


PI_MINUS_1E12 = f64(mp.pi - mpf("1e-12"))
PI_MINUS_1E9 = f64(mp.pi - mpf("1e-9"))
SPECIAL_OUTER = [
    (PI, PI),
    (-PI, PI),
    (PI, -PI),
    (-PI, -PI),
    (0.0, 0.0),
    (PI, 0.0),
    (0.0, -PI),
    (PI_MINUS_1E12, PI_MINUS_1E12),
    (-PI_MINUS_1E12, PI_MINUS_1E12),
    (PI_MINUS_1E9, -PI_MINUS_1E9),
    (PI_MINUS_1E12, 0.5),
    (1.0, -PI_MINUS_1E12),
    (PI, 2.0),
    (-2.0, -PI),
    (PI_MINUS_1E9, PI),
]


class OuterAngles:
    """First and third Euler angles: random, equal, opposite, or special (near +-pi)."""

    def __init__(self, rng):
        self.rng = rng
        self.special = 0

    def draw(self, kind):
        rng = self.rng
        if kind == "random":
            return rng.uniform(-PI, PI), rng.uniform(-PI, PI)
        if kind == "equal":
            a = rng.uniform(-PI, PI)
            return a, a
        if kind == "opposite":
            a = rng.uniform(-PI, PI)
            return a, -a
        if kind == "near_pi":
            a = rng.choice([PI_MINUS_1E12, PI_MINUS_1E9, PI])
            return rng.choice([a, -a]), rng.uniform(-PI, PI)
        assert kind == "special"
        pair = SPECIAL_OUTER[self.special % len(SPECIAL_OUTER)]
        self.special += 1
        return pair


def add_euler_case(fx, rng, category, op, seq, angles, gimbal_lock):
    e = [exact(v) for v in angles]
    q = euler_quat(seq, e)
    if op == "euler_to_quaternion":
        fx.add(category, op, list(angles), sequence=seq, intended=q, intended_tol=UNIT_TOL)
    elif op == "quaternion_to_euler":
        fx.add(category, op, quat_inputs(rng, q), sequence=seq, gimbal_lock=gimbal_lock,
               intended=q)
    else:
        fx.add(category, op, matrix_inputs(q), sequence=seq, gimbal_lock=gimbal_lock, intended=q)


def gen_euler(fx, rng):
    outer = OuterAngles(rng)
    offset = mpf("1e-10")
    for seq in SEQUENCES:
        for op in EULER_OPS:
            # middle angle exactly at the f64 lock value
            for lock, lock_exact in lock_values(seq):
                if op == "euler_to_quaternion":
                    assert abs(exact(lock) - lock_exact) < AT_LOCK_MAX
                for kind in ("random", "random", "equal", "opposite", "special", "near_pi"):
                    a, c = outer.draw(kind)
                    add_euler_case(fx, rng, "euler_at_lock", op, seq, (a, lock, c), True)
            # middle angle 1e-10 away from the lock, on both sides
            for _, lock_exact in lock_values(seq):
                for side in (1, -1):
                    b = f64(lock_exact + side * offset)
                    for kind in ("random", "special", "equal"):
                        if kind == "equal" and side < 0:
                            kind = "opposite"
                        a, c = outer.draw(kind)
                        add_euler_case(fx, rng, "euler_near_lock", op, seq, (a, b, c), False)
                        if op == "euler_to_quaternion":
                            d = lock_distance(euler_quat(seq, [exact(a), exact(b), exact(c)]), seq)
                            assert abs(d / offset - 1) < mpf("1e-5"), d
            # control group: random angles
            for k in range(4):
                if op == "euler_to_quaternion" and k == 3:  # outside the canonical ranges
                    angles = tuple(rng.uniform(-2 * PI, 2 * PI) for _ in range(3))
                else:
                    a, c = rng.uniform(-PI, PI), rng.uniform(-PI, PI)
                    b = rng.uniform(-HALF_PI, HALF_PI) if is_tait_bryan(seq) else rng.uniform(0, PI)
                    angles = (a, b, c)
                add_euler_case(fx, rng, "random", op, seq, angles, False)


SLERP_TS = [0.0, 0.25, 0.5, 0.75, 1.0, -0.5, 1.5]


def gen_slerp(fx, rng):
    def ts():
        return SLERP_TS + [rng.random()]

    def add_pair(category, q0, q1):
        for t in ts():
            fx.add(category, "slerp", list(q0) + list(q1) + [t])

    identity = (mpf(1), mpf(0), mpf(0), mpf(0))

    # q1 = q0 rotated by a tiny angle; q1 == q0 exactly (Omega = 0); near the identity.
    for delta in ("1e-12", "1e-11", "1e-10", "1e-9"):
        q0 = rand_quat(rng)
        q1 = qmul(q0, axis_angle_quat(rand_unit_vector(rng), mpf(delta)))
        add_pair("slerp_nearly_equal", rounded(q0), rounded(q1))
    q0 = rounded(rand_quat(rng))
    add_pair("slerp_nearly_equal", q0, list(q0))
    add_pair("slerp_nearly_equal", rounded(identity),
             rounded(axis_angle_quat(rand_unit_vector(rng), mpf("1e-12"))))

    # q1 = -(q0 rotated by a tiny angle): the flip makes them nearly equal.
    for delta in ("1e-12", "1e-10", "1e-9"):
        q0 = rand_quat(rng)
        q1 = qneg(qmul(q0, axis_angle_quat(rand_unit_vector(rng), mpf(delta))))
        add_pair("slerp_nearly_opposite", rounded(q0), rounded(q1))
    q0 = rounded(rand_quat(rng))
    add_pair("slerp_nearly_opposite", q0, [-v for v in q0])
    # q1 a rotation ~180 degrees away from q0: dot = +-1e-12, the flip decision matters.
    for sign in (1, -1):
        q0 = rand_quat(rng)
        rel = axis_angle_quat(rand_unit_vector(rng), mp.pi - sign * mpf("2e-12"))
        q1 = rounded(qmul(q0, rel))
        q0 = rounded(q0)
        d = qdot([exact(v) for v in q0], [exact(v) for v in q1])
        assert abs(d - sign * mpf("1e-12")) < mpf("1e-14"), d
        add_pair("slerp_nearly_opposite", q0, q1)
    # dot exactly 0 (exact in f64 too): q1 is kept as given.
    add_pair("slerp_nearly_opposite", [0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5])


def gen_unit_norm(fx, rng):
    category = "unit_norm_ulps"
    quat_ops = ("quaternion_to_matrix", "quaternion_to_axis_angle", "quaternion_to_rotation_vector")
    ulp_above, ulp_below = mpf(2) ** -52, mpf(2) ** -53
    for k in (1, 2, 3, 4, 5, 6, 7, 8):
        for sign in (1, -1):
            ulp = ulp_above if sign > 0 else ulp_below
            target = 1 + sign * k * ulp
            while True:  # draw until the rounded quaternion's norm is within 0.25 ulp of target
                q = rand_quat(rng)
                cand = rounded(c * target for c in q)
                norm = qnorm([exact(v) for v in cand])
                if abs(norm - target) < ulp / 4:
                    break
            cand = maybe_negate(rng, cand)
            for op in quat_ops:
                fx.add(category, op, cand, intended=q)
            if k % 2 == 0:
                seq = rng.choice(SEQUENCES)
                fx.add(category, "quaternion_to_euler", cand, sequence=seq, gimbal_lock=False,
                       intended=q)
    # exactly 1 ulp off, along the axes (identity and half turns)
    one_up, one_down = 1.0 + 2.0**-52, 1.0 - 2.0**-53
    specials = [
        [one_up, 0.0, 0.0, 0.0],
        [-one_down, 0.0, 0.0, 0.0],
        [0.0, 0.0, one_up, 0.0],
        [-0.0, -one_down, 0.0, 0.0],
        [0.0, 0.0, 0.0, -one_up],
        [one_down, 1e-12, 0.0, 0.0],
    ]
    for i, q in enumerate(specials):
        fx.add(category, quat_ops[i % 3], q)
    # norms far from 1
    for scale in ("1e-3", "1e3", "1e-6", "1e6"):
        q = rand_quat(rng)
        cand = maybe_negate(rng, rounded(c * mpf(scale) for c in q))
        for op in quat_ops:
            fx.add(category, op, cand, intended=q)


# ---------------------------------------------------------------------------
# self-checks of the conventions


def self_check():
    one, zero = mpf(1), mpf(0)
    i, j, k = (zero, one, zero, zero), (zero, zero, one, zero), (zero, zero, zero, one)
    assert qmul(i, j) == k and qmul(j, k) == i and qmul(k, i) == j  # Hamilton
    t = mpf("0.7")
    for axis in "xyz":
        assert max_abs_diff(quat_to_matrix(elem_quat(axis, t)), elem_matrix(axis, t)) < UNIT_TOL
    # R v == q v q* for a random rotation
    rng = random.Random(1)
    q = rand_quat(rng)
    v = [mpf("0.3"), mpf("-1.2"), mpf("2.5")]
    qv = qmul(qmul(q, (zero, *v)), qconj(q))
    assert max(abs(a - b) for a, b in zip(matvec(quat_to_matrix(q), v), qv[1:])) < UNIT_TOL
    # Lecture: rotating (1, 0, 0) by (1/sqrt2, (0, 1/sqrt2, 0)) gives (0, 0, -1).
    s = 1 / mp.sqrt(2)
    out = matvec(quat_to_matrix((s, zero, s, zero)), [one, zero, zero])
    assert max(abs(a - b) for a, b in zip(out, [0, 0, -1])) < UNIT_TOL
    # Lecture: rotation vectors k1 = (pi/2, 0, 0), k2 = (0, pi/2, 0): R1^T R2.
    r1 = quat_to_matrix(truth_of("rotation_vector_to_quaternion", [HALF_PI, 0.0, 0.0], None))
    r2 = quat_to_matrix(truth_of("rotation_vector_to_quaternion", [0.0, HALF_PI, 0.0], None))
    expect = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    assert max_abs_diff(matmul(transpose(r1), r2), expect) < mpf("1e-15")
    rel = qmul(qconj(axis_angle_quat((one, zero, zero), mp.pi / 2)),
               axis_angle_quat((zero, one, zero), mp.pi / 2))
    axis, angle = to_axis_angle(rel)
    assert abs(angle - 2 * mp.pi / 3) < UNIT_TOL
    assert max(abs(a - b) for a, b in zip(axis, unit_vector([-1, 1, -1]))) < UNIT_TOL
    # scipy: "ZYX" (a, b, c) is Rz(a) Ry(b) Rx(c); "xyz" (a, b, c) is Rz(c) Ry(b) Rx(a).
    a, b, c = mpf("0.3"), mpf("-1.1"), mpf("2.9")
    zyx = matmul(matmul(elem_matrix("z", a), elem_matrix("y", b)), elem_matrix("x", c))
    assert max_abs_diff(quat_to_matrix(euler_quat("ZYX", (a, b, c))), zyx) < UNIT_TOL
    xyz = matmul(matmul(elem_matrix("x", c), elem_matrix("y", b)), elem_matrix("z", a))
    assert max_abs_diff(quat_to_matrix(euler_quat("zyx", (a, b, c))), xyz) < UNIT_TOL
    assert max_abs_diff(quat_to_matrix(euler_quat("xyz", (c, b, a))), zyx) < UNIT_TOL
    # Lecture: ZYX (0, 90deg, 0) and (90deg, 89deg, 90deg) are 1 degree apart; ZYZ not.
    deg = mp.pi / 180
    p = euler_quat("ZYX", (0, 90 * deg, 0))
    r = euler_quat("ZYX", (90 * deg, 89 * deg, 90 * deg))
    assert abs(angle_between(p, r) - deg) < UNIT_TOL
    assert angle_between(euler_quat("ZYZ", (0, 90 * deg, 0)),
                         euler_quat("ZYZ", (90 * deg, 89 * deg, 90 * deg))) > 1
    # Lock distance: 0 at the exact lock, the offset next to it, for every sequence.
    for seq in SEQUENCES:
        for _, lock in lock_values(seq):
            assert lock_distance(euler_quat(seq, (a, lock, c)), seq) < mpf("1e-38")
            d = lock_distance(euler_quat(seq, (a, lock + mpf("1e-10"), c)), seq)
            assert abs(d - mpf("1e-10")) < mpf("1e-38")
        # the middle angle itself, far from the lock
        mid = mpf("0.4") if is_tait_bryan(seq) else mpf("1.9")
        want = (mp.pi / 2 - abs(mid)) if is_tait_bryan(seq) else min(mid, mp.pi - mid)
        assert abs(lock_distance(euler_quat(seq, (a, mid, c)), seq) - want) < UNIT_TOL
    # Nearest rotation of an exact rotation is itself; of a scaled one too.
    q = canonical(rand_quat(rng))
    m = [c for row in quat_to_matrix(q) for c in row]
    assert angle_between(nearest_rotation(rounded(m)), q) < mpf("1e-15")
    assert angle_between(nearest_rotation(rounded([2 * c for c in m])), q) < mpf("1e-15")
    # Double-double split.
    hi, lo = split_dd(mp.pi)
    assert hi == PI and abs(mpf(hi) + mpf(lo) - mp.pi) < mpf("1e-32")


# ---------------------------------------------------------------------------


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
    self_check()
    rng = random.Random(SEED)
    fx = Fixture()
    gen_small_and_near_pi(fx, rng, "near_zero")
    gen_small_and_near_pi(fx, rng, "near_pi")
    gen_exactly_pi(fx, rng)
    gen_random(fx, rng)
    gen_euler(fx, rng)
    gen_slerp(fx, rng)
    gen_unit_norm(fx, rng)
    write(args.output, fx.cases)

    # Read back: every float parses to the same f64.
    data = json.loads(args.output.read_text(encoding="utf-8"))
    assert data["cases"] == fx.cases

    counts = Counter((c["category"], c["operation"]) for c in fx.cases)
    for category in CATEGORIES:
        ops = {op: n for (cat, op), n in sorted(counts.items()) if cat == category}
        print(f"{category:22s} {sum(ops.values()):5d}  " + ", ".join(f"{op} {n}" for op, n in ops.items()))
    print(f"{len(fx.cases)} cases, {args.output.stat().st_size} bytes, "
          f"{time.perf_counter() - start:.1f} s -> {args.output}")


if __name__ == "__main__":
    sys.exit(main())
