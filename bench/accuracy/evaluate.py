#!/usr/bin/env python3
"""Score every library's accuracy outputs against the exact answers, in mpmath.

    bench/.venv/bin/python bench/accuracy/evaluate.py [out-dir]

Reads ``cases.json`` and every ``acc-<library>.json`` in the out dir (written by
the adapters: peers.mjs, peer_scipy.py, the native binary) and writes
``accuracy.json`` there.

The error of a case is the geodesic angle between the truth and the rotation
the library's output represents, computed at 50 digits, so that turning the
output into a rotation adds nothing measurable:

* a quaternion: its exact normalisation;
* a matrix: its orthogonal polar factor (the nearest rotation, Newton's
  iteration ``X <- (X + X^-T) / 2`` in exact cofactor form); ``det <= 0`` is a
  failure (not a rotation);
* axis-angle: the axis exactly normalised, the angle as given (a zero axis is
  the identity only with angle 0); a rotation vector: angle ``|v|``;
* Euler angles: the exact product of the three elementary rotations in the
  library's own convention (the adapter has already put the angles in scipy's
  order for the intrinsic sequence).

With ``D = T^T X`` (T the truth, X the output's rotation), the angle is
``atan2(|vee(D - D^T)| / 2, (tr D - 1) / 2)``, exact at every angle.  A case
fails if the library raised, returned a non-finite number or a non-rotation, or
is wrong by more than 1e-6 rad.  Medians and maxima are over the cases that
returned a finite rotation (so a wrong answer shows in the maximum as well as
in the failure count).
"""

from __future__ import annotations

import importlib.util
import json
import math
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

from mpmath import mp, mpf

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
DPS = 50
WRONG = 1e-6  # rad: an answer further than this from the truth is a failure
LIBRARIES = ["rotations-object", "rotations-batch", "scipy", "glam", "nalgebra", "three", "gl-matrix"]
EXAMPLES_PER_CELL = 3


def load_fixture_module():
    path = ROOT / "scripts" / "generate_accuracy_fixture.py"
    spec = importlib.util.spec_from_file_location("generate_accuracy_fixture", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


FX = load_fixture_module()  # quat_to_matrix, euler_matrix, matmul, transpose (mpmath, scipy conventions)
mp.dps = DPS


class Failure(Exception):
    pass


def finite(values):
    out = []
    for v in values:
        if v is None or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise Failure("NaN")
        out.append(mpf(v))
    return out


def unit_quaternion_matrix(q):
    n = mp.sqrt(sum(c * c for c in q))
    if n == 0:
        raise Failure("zero quaternion")
    return FX.quat_to_matrix([c / n for c in q])


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def cofactors(m):
    return [[(m[(i + 1) % 3][(j + 1) % 3] * m[(i + 2) % 3][(j + 2) % 3]
              - m[(i + 1) % 3][(j + 2) % 3] * m[(i + 2) % 3][(j + 1) % 3]) for j in range(3)]
            for i in range(3)]


def polar_rotation(m):
    """The orthogonal polar factor of m (its nearest rotation), for det(m) > 0."""
    d = det3(m)
    if not d > 0:
        raise Failure(f"not a rotation (det = {mp.nstr(d, 3)})")
    x = m
    for _ in range(200):
        d = det3(x)
        c = cofactors(x)  # x^-T = cofactors / det
        nxt = [[(x[i][j] + c[i][j] / d) / 2 for j in range(3)] for i in range(3)]
        change = max(abs(nxt[i][j] - x[i][j]) for i in range(3) for j in range(3))
        x = nxt
        if change < mpf(10) ** (-DPS + 5):
            return x
    raise Failure("polar iteration did not converge")


def axis_angle_matrix(axis, angle):
    n = mp.sqrt(sum(c * c for c in axis))
    if n == 0:
        if angle == 0:
            return [[mpf(int(i == j)) for j in range(3)] for i in range(3)]
        raise Failure("zero axis")
    h = angle / 2
    s = mp.sin(h)
    return FX.quat_to_matrix([mp.cos(h)] + [c / n * s for c in axis])


def output_matrix(result):
    kind = result[0]
    if kind == "error":
        raise Failure("exception: " + str(result[1])[:200])
    v = finite(result[1])
    if kind == "q_xyzw":
        return unit_quaternion_matrix([v[3], v[0], v[1], v[2]])
    if kind == "q_wxyz":
        return unit_quaternion_matrix(v)
    if kind == "m_row":
        return polar_rotation(FX.rows(v))
    if kind == "m_col":
        return polar_rotation(FX.transpose(FX.rows(v)))
    if kind == "aa":
        return axis_angle_matrix(v[:3], v[3])
    if kind == "rv":
        return axis_angle_matrix(v, mp.sqrt(sum(c * c for c in v)))
    if kind.startswith("eul:"):
        return FX.euler_matrix(kind[4:], v)
    raise AssertionError(f"unknown output kind {kind!r}")


def rotation_angle(t, x):
    d = FX.matmul(FX.transpose(t), x)
    s = mp.sqrt((d[2][1] - d[1][2]) ** 2 + (d[0][2] - d[2][0]) ** 2 + (d[1][0] - d[0][1]) ** 2) / 2
    c = (d[0][0] + d[1][1] + d[2][2] - 1) / 2
    return mp.atan2(s, c)


def truth_matrix(case):
    q = [mpf(h) + mpf(lo) for h, lo in zip(case["truth_hi"], case["truth_lo"])]
    return unit_quaternion_matrix(q)


def score(case, result, truth):
    """(error in rad or None, failure reason or None); (None, None) for n/a."""
    if result[0] == "n/a":
        return None, None
    try:
        err = float(rotation_angle(truth, output_matrix(result)))
    except Failure as f:
        return None, str(f)
    if err > WRONG:
        return err, f"wrong by {err:.3g} rad"
    return err, None


def summarise(entries):
    """entries: list of (error, failure) for the non-n/a cases of one cell."""
    errors = [e for e, _ in entries if e is not None]
    return {
        "n": len(entries),
        "failures": sum(1 for _, f in entries if f is not None),
        "median": statistics.median(errors) if errors else None,
        "max": max(errors) if errors else None,
    }


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    out_dir = Path(argv[0]) if argv else HERE.parent / "out"
    start = time.perf_counter()
    doc = json.loads((out_dir / "cases.json").read_text(encoding="utf-8"))
    cases = doc["cases"]
    libs = []
    for name in LIBRARIES:
        path = out_dir / f"acc-{name}.json"
        if path.exists():
            data = json.loads(path.read_text(encoding="utf-8"))
            assert len(data["results"]) == len(cases), (name, len(data["results"]))
            libs.append(data)
        else:
            print(f"evaluate: no results for {name} ({path.name} missing)", file=sys.stderr)

    truths = [truth_matrix(c) for c in cases]
    cells = defaultdict(list)  # (op, category, lib) -> [(err, failure)]
    by_seq = defaultdict(list)  # (op, seq, lib) -> [(err, failure)]
    coverage = defaultdict(set)  # (op, lib) -> sequences with answers
    sequences = defaultdict(set)  # op -> all sequences
    examples = defaultdict(list)
    worst = {}
    for lib in libs:
        name = lib["library"]
        for case, result, truth in zip(cases, lib["results"], truths):
            op, cat, seq = case["operation"], case["category"], case.get("sequence")
            if seq:
                sequences[op].add(seq)
            if result[0] == "n/a":
                continue
            err, fail = score(case, result, truth)
            cells[(op, cat, name)].append((err, fail))
            if seq:
                by_seq[(op, seq, name)].append((err, fail))
                coverage[(op, name)].add(seq)
            if err is not None and (worst.get((op, cat, name)) is None or err > worst[(op, cat, name)][0]):
                worst[(op, cat, name)] = (err, case["id"])
            if fail is not None and len(examples[(op, cat, name)]) < EXAMPLES_PER_CELL:
                examples[(op, cat, name)].append({
                    "library": name, "operation": op, "category": cat, "sequence": seq,
                    "case": case["id"], "input": case["input"], "output": result, "failure": fail,
                })

    rows = []
    for op, op_label in doc["operations"].items():
        for cat, cat_label in doc["categories"].items():
            n_cases = sum(1 for c in cases if c["operation"] == op and c["category"] == cat)
            if not n_cases:
                continue
            row = {"operation": op, "category": cat, "label": f"{op_label}: {cat_label}",
                   "op_label": op_label, "cat_label": cat_label, "cases": n_cases, "cells": {}}
            for lib in libs:
                name = lib["library"]
                entries = cells.get((op, cat, name), [])
                cell = summarise(entries) if entries else None
                if cell is not None:
                    cell["worst_case"] = worst.get((op, cat, name), (None, None))[1]
                    if sequences.get(op):
                        cell["sequences"] = len(coverage[(op, name)])
                        cell["of_sequences"] = len(sequences[op])
                row["cells"][name] = cell
            rows.append(row)

    euler = {}
    for op in sorted(sequences):
        euler[op] = {}
        for seq in sorted(sequences[op], key=lambda s: (len(set(s)) != 3, s)):
            euler[op][seq] = {lib["library"]: (summarise(by_seq[(op, seq, lib["library"])])
                                               if by_seq.get((op, seq, lib["library"])) else None)
                              for lib in libs}

    result = {
        "digits": DPS,
        "wrong_threshold": WRONG,
        "cases": len(cases),
        "libraries": [{"name": lib["library"], "version": lib["version"]} for lib in libs],
        "rows": rows,
        "euler_by_sequence": euler,
        "failure_examples": [e for key in examples for e in examples[key]],
    }
    (out_dir / "accuracy.json").write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    print(f"accuracy: scored {len(cases)} cases x {len(libs)} libraries in "
          f"{time.perf_counter() - start:.1f} s -> {out_dir / 'accuracy.json'}")


if __name__ == "__main__":
    sys.exit(main())
