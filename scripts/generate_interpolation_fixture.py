#!/usr/bin/env python3
"""Write the high-precision interpolation fixture ``tests/fixtures/interpolation.json``.

    python3 scripts/generate_interpolation_fixture.py     # rewrites the fixture

Needs Python 3.11+ and mpmath (``pip install mpmath``). Deterministic (seed
20261214), computed at 60 decimal digits. It reuses the exact quaternion
algebra of ``generate_accuracy_fixture.py`` (same folder).

Two kinds of case, each with f64 inputs and the exact answers:

``slerp_keys``  keyframe slerp (``KeyframeSlerp::at``): piecewise slerp between
    the two keys around t, u = (t - t_i)/(t_{i+1} - t_i), shortest path (the
    later key negated when the dot product is < 0; kept at exactly 0).
``spline``      the C² rotation spline of ``src/spline.rs``: on segment i,
    R(t) = R_i exp(theta_i(tau)) with theta_i the Hermite cubic from 0 to
    rho_i = log(R_i^-1 R_{i+1}) whose end rates are the body angular
    velocities at the keys, these chosen so that the angular acceleration is
    continuous and zero at both ends. The nonlinear system is solved as the
    Rust code does (Newton's method with backtracking from omega = 0), here
    on the full 3(n+1)-square system by LU at 60 digits, to a residual below 1e-45.
    ``velocity`` holds the exact world-frame angular velocity at each t.

Fields: ``kind``, ``category``, ``times``, ``keys`` ([w, x, y, z] per key,
any sign, not necessarily unit), ``t`` (evaluation times), ``truth_hi`` /
``truth_lo`` (per t, the exact rotation as a canonical unit quaternion
[w, x, y, z], double-double), and for splines ``velocity`` (per t, three f64
roundings of the exact angular velocity).
"""

import argparse
import json
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import generate_accuracy_fixture as acc  # noqa: E402  (shared exact algebra)
from mpmath import mp, mpf, matrix  # noqa: E402

mp.dps = 60
SEED = 20261214
ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "tests" / "fixtures" / "interpolation.json"


# --- vectors -----------------------------------------------------------------

def vadd(a, b):
    return tuple(x + y for x, y in zip(a, b))


def vsub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def vscale(a, s):
    return tuple(x * s for x in a)


def vdot(a, b):
    return sum(x * y for x, y in zip(a, b))


def vcross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def vnorm(a):
    return mp.sqrt(vdot(a, a))


# --- SO(3) calculus, closed forms at 60 digits ----------------------------------

def log_map(q):
    """Rotation vector of a unit quaternion, canonical sign (angle in [0, pi])."""
    q = acc.canonical(q)
    s = vnorm(q[1:])
    if s == 0:
        return (mpf(0),) * 3
    theta = 2 * mp.atan2(s, q[0])
    return vscale(q[1:], theta / s)


def exp_map(v):
    theta = vnorm(v)
    if theta == 0:
        return (mpf(1), mpf(0), mpf(0), mpf(0))
    k = mp.sin(theta / 2) / theta
    return (mp.cos(theta / 2),) + vscale(v, k)


def coefficients(theta):
    """a, b, c, a'/theta, b'/theta of the right Jacobian and its inverse."""
    if theta < mpf("1e-12"):
        return (mpf(1) / 2, mpf(1) / 6, mpf(1) / 12, -mpf(1) / 12, -mpf(1) / 60)
    t = theta
    a = (1 - mp.cos(t)) / t**2
    b = (t - mp.sin(t)) / t**3
    c = (1 - (t / 2) / mp.tan(t / 2)) / t**2
    ap = mp.sin(t) / t**3 - 2 * (1 - mp.cos(t)) / t**4
    bp = (1 - mp.cos(t)) / t**4 - 3 * (t - mp.sin(t)) / t**5
    return a, b, c, ap, bp


def jac(theta, v):
    a, b, _, _, _ = coefficients(vnorm(theta))
    tv = vcross(theta, v)
    return vadd(vsub(v, vscale(tv, a)), vscale(vcross(theta, tv), b))


def jac_inv(theta, v):
    _, _, c, _, _ = coefficients(vnorm(theta))
    tv = vcross(theta, v)
    return vadd(vadd(v, vscale(tv, mpf(1) / 2)), vscale(vcross(theta, tv), c))


def rate_term(theta, v):
    _, b, _, ap, bp = coefficients(vnorm(theta))
    tv = vcross(theta, v)
    first = vscale(vadd(vscale(tv, -ap), vscale(vcross(theta, tv), bp)), vdot(theta, v))
    return vadd(first, vscale(vcross(v, tv), b))


def rotate(q, v):
    p = acc.qmul(acc.qmul(q, (mpf(0),) + tuple(v)), acc.qconj(q))
    return p[1:]


# --- the spline ----------------------------------------------------------------

def spline(times, keys):
    """The exact spline: Newton's method with backtracking from omega = 0, as
    in src/spline.rs, on the full 3(n+1)-square system at 60 digits."""
    n = len(times) - 1
    dt = [times[i + 1] - times[i] for i in range(n)]
    rho = [log_map(acc.qmul(acc.qconj(keys[i]), keys[i + 1])) for i in range(n)]
    size = 3 * (n + 1)
    zero = (mpf(0),) * 3

    def residual(omega):
        out = []
        for k in range(n + 1):
            f = zero
            if k > 0:
                f = vadd(f, vscale(jac(rho[k - 1], omega[k - 1]), 2 / dt[k - 1]))
                f = vadd(f, vscale(omega[k], 4 / dt[k - 1]))
                f = vsub(f, vscale(rho[k - 1], 6 / dt[k - 1] ** 2))
                f = vadd(f, rate_term(rho[k - 1], jac_inv(rho[k - 1], omega[k])))
            if k < n:
                f = vadd(f, vscale(jac_inv(rho[k], omega[k + 1]), 2 / dt[k]))
                f = vadd(f, vscale(omega[k], 4 / dt[k]))
                f = vsub(f, vscale(rho[k], 6 / dt[k] ** 2))
            out.append(f)
        return out

    def jacobian_matrix(omega):
        A = matrix(size, size)

        def put(row_block, col_block, linear_map):
            for j in range(3):
                e = tuple(mpf(1) if m == j else mpf(0) for m in range(3))
                col = linear_map(e)
                for i in range(3):
                    A[3 * row_block + i, 3 * col_block + j] += col[i]

        for k in range(n + 1):
            if k > 0:
                put(k, k - 1, lambda v, k=k: vscale(jac(rho[k - 1], v), 2 / dt[k - 1]))
                put(k, k, lambda v, k=k: vscale(v, 4 / dt[k - 1]))
                vk = jac_inv(rho[k - 1], omega[k])

                def dn(e, k=k, vk=vk):
                    u = jac_inv(rho[k - 1], e)
                    f = lambda x: rate_term(rho[k - 1], x)  # noqa: E731
                    return vsub(vsub(f(vadd(vk, u)), f(vk)), f(u))

                put(k, k, dn)
            if k < n:
                put(k, k + 1, lambda v, k=k: vscale(jac_inv(rho[k], v), 2 / dt[k]))
                put(k, k, lambda v, k=k: vscale(v, 4 / dt[k]))
        return A

    def largest(vs):
        return max(max(abs(c) for c in v) for v in vs)

    omega = [zero for _ in range(n + 1)]
    res = residual(omega)
    for _ in range(200):
        b = matrix(size, 1)
        for k in range(n + 1):
            for i in range(3):
                b[3 * k + i] = -res[k][i]
        x = mp.lu_solve(jacobian_matrix(omega), b)
        step = [tuple(x[3 * k + i] for i in range(3)) for k in range(n + 1)]
        full = [vadd(w, d) for w, d in zip(omega, step)]
        if largest(step) <= mpf("1e-50") * max(largest(full), mpf(1)):
            omega = full
            break
        lam = mpf(1)
        while True:
            trial = [vadd(w, vscale(d, lam)) for w, d in zip(omega, step)]
            trial_res = residual(trial)
            if largest(trial_res) < largest(res) or lam < mpf(1) / 1024:
                omega, res = trial, trial_res
                break
            lam /= 2
    else:
        raise AssertionError("spline Newton iteration did not converge")
    assert largest(residual(omega)) < mpf("1e-45")
    segments = []
    for i in range(n):
        d = dt[i]
        end_rate = jac_inv(rho[i], omega[i + 1])
        a = vsub(rho[i], vscale(omega[i], d))
        b = vsub(end_rate, omega[i])
        c2 = vscale(vsub(vscale(a, 3 / d), b), 1 / d)
        c3 = vscale(vsub(b, vscale(a, 2 / d)), 1 / d**2)
        segments.append((omega[i], c2, c3))
    return segments


def segment_of(times, t):
    for i in range(len(times) - 1):
        if t < times[i + 1]:
            return i
    return len(times) - 2


def spline_at(times, keys, segments, t):
    i = segment_of(times, t)
    c1, c2, c3 = segments[i]
    tau = t - times[i]
    theta = vadd(vadd(vscale(c1, tau), vscale(c2, tau**2)), vscale(c3, tau**3))
    rate = vadd(vadd(c1, vscale(c2, 2 * tau)), vscale(c3, 3 * tau**2))
    q = acc.qmul(keys[i], exp_map(theta))
    return q, rotate(q, jac(theta, rate))


def keyframe_slerp_at(times, keys, t):
    i = segment_of(times, t)
    u = (t - times[i]) / (times[i + 1] - times[i])
    return acc.slerp_exact(keys[i], keys[i + 1], u)


# --- cases ---------------------------------------------------------------------

def rand_quat(rng):
    return acc.rand_quat(rng)


def turn(q, axis, angle):
    return acc.qmul(q, acc.axis_angle_quat(acc.unit_vector(axis), mpf(angle)))


def key_sets(rng):
    """(category, times, exact keys) with adversarial neighbours."""
    sets = []
    for _ in range(6):
        n = rng.randint(3, 6)
        times = sorted(rng.uniform(-5, 5) for _ in range(n))
        sets.append(("random", times, [rand_quat(rng) for _ in range(n)]))
    for gap in ["1e-12", "1e-10", "1e-9"]:
        q0 = rand_quat(rng)
        axis = (mpf(rng.gauss(0, 1)), mpf(rng.gauss(0, 1)), mpf(rng.gauss(0, 1)))
        keys = [q0, turn(q0, axis, gap), turn(turn(q0, axis, gap), (mpf(1), mpf(0), mpf(0)), "0.7")]
        sets.append(("keys_nearly_equal", [0.0, 1.0, 2.5], keys))
    for gap in ["1e-12", "1e-9"]:
        q0 = rand_quat(rng)
        axis = (mpf(rng.gauss(0, 1)), mpf(rng.gauss(0, 1)), mpf(rng.gauss(0, 1)))
        keys = [q0, turn(q0, axis, mp.pi - mpf(gap)), turn(q0, (mpf(0), mpf(1), mpf(0)), "0.3")]
        sets.append(("keys_nearly_180_apart", [0.0, 1.0, 2.0], keys))
    # Exactly 180° apart with exactly representable quaternions (the tie-break).
    one, zero, h = mpf(1), mpf(0), mpf(1) / 2
    sets.append(("keys_180_apart", [0.0, 1.0, 3.0], [(one, zero, zero, zero), (zero, zero, zero, one), (h, h, h, h)]))
    sets.append(("keys_180_apart", [0.0, 2.0], [(h, h, -h, h), (h, -h, -h, -h)]))
    return sets


def rounded_keys(rng, keys):
    out = []
    for q in keys:
        q = [acc.f64(c) for c in acc.qnormalize(q)]
        if rng.random() < 0.3:
            q = [-c + 0.0 for c in q]
        out.append(q)
    return out


def case(kind, category, times, keys_f64, ts, rotations, velocities=None):
    hi, lo = [], []
    for q in rotations:
        q = acc.canonical(acc.clean(acc.qnormalize(q)))
        pairs = [acc.split_dd(c) for c in q]
        hi.append([p[0] for p in pairs])
        lo.append([p[1] for p in pairs])
    c = {"kind": kind, "category": category, "times": times, "keys": keys_f64, "t": ts, "truth_hi": hi, "truth_lo": lo}
    if velocities is not None:
        c["velocity"] = [[acc.f64(x) for x in v] for v in velocities]
    return c


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    start = time.perf_counter()
    rng = random.Random(SEED)
    cases = []
    for category, times, keys in key_sets(rng):
        keys_f64 = rounded_keys(rng, keys)
        exact_keys = [acc.qnormalize(tuple(mpf(c) for c in q)) for q in keys_f64]
        exact_times = [mpf(t) for t in times]
        ts = sorted({times[0], times[-1]} | {times[i] for i in range(len(times))}
                    | {rng.uniform(times[0], times[-1]) for _ in range(8)})
        ts += [times[1] - 1e-9, times[1] + 1e-9] if len(times) > 2 else []
        ts = sorted(ts)
        slerped = [keyframe_slerp_at(exact_times, exact_keys, mpf(t)) for t in ts]
        cases.append(case("slerp_keys", category, times, keys_f64, ts, slerped))
        segments = spline(exact_times, exact_keys)
        evaluated = [spline_at(exact_times, exact_keys, segments, mpf(t)) for t in ts]
        cases.append(case("spline", category, times, keys_f64, ts, [e[0] for e in evaluated], [e[1] for e in evaluated]))
    header = {"generator": "scripts/generate_interpolation_fixture.py", "digits": mp.dps, "seed": SEED}
    text = json.dumps(header)[:-1] + ', "cases": [\n' + ",\n".join(json.dumps(c, allow_nan=False) for c in cases) + "\n]}\n"
    args.output.write_text(text, encoding="utf-8")
    assert json.loads(args.output.read_text(encoding="utf-8"))["cases"] == cases
    evaluations = sum(len(c["t"]) for c in cases)
    print(f"{len(cases)} cases, {evaluations} evaluations, {args.output.stat().st_size} bytes, "
          f"{time.perf_counter() - start:.1f} s -> {args.output}")


if __name__ == "__main__":
    main()
