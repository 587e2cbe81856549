"""Exact quaternion algebra and f64 rounding shared by the fixture generators
(scripts/generate_accuracy_fixture.py, generate_edge_fixture.py,
generate_interpolation_fixture.py). Pure functions over mpmath numbers at the
caller's precision (this module sets none); quaternions are (w, x, y, z)
tuples, Hamilton convention, acting on column vectors."""

from __future__ import annotations

import math

from mpmath import mp, mpf
from mpmath.libmp import to_float


def f64(x) -> float:
    """Round an mpf to the nearest f64 (ties to even), checked. Subnormal
    results are rounded once, to a multiple of 2^-1074: mpmath's to_float
    rounds to 53 bits first and can then round again (2^-1075 · (1 + 1e-50)
    came back as 0)."""
    x = mpf(x)
    if x != 0 and abs(x) < mpf(2) ** -1022:
        r = math.ldexp(int(mp.nint(x * mpf(2) ** 1074)), -1074)
    else:
        r = to_float(x._mpf_, rnd="n")
    assert math.isfinite(r), x
    assert abs(x - mpf(r)) <= mpf(math.ulp(r)) / 2, (x, r)
    return r


def split_dd(c: mpf) -> tuple[float, float]:
    hi = f64(c)
    lo = f64(c - mpf(hi))
    return hi, lo


def qmul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    )


def qneg(q):
    return tuple(-c for c in q)


def qnorm(q):
    return mp.sqrt(sum(c * c for c in q))


def qnormalize(q):
    n = qnorm(q)
    assert n > 0
    return tuple(c / n for c in q)


def canonical(q):
    """w > 0; for w == 0 the first non-zero of x, y, z positive."""
    for c in q:
        if c > 0:
            return tuple(q)
        if c < 0:
            return qneg(q)
    raise AssertionError("zero quaternion")


def quat_to_matrix(q):
    """Rotation matrix (rows) of a unit quaternion, Hamilton, column vectors."""
    w, x, y, z = q
    return [
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ]
