#!/usr/bin/env python3
"""Accuracy adapter for scipy's ``Rotation`` (see bench/accuracy/peers.mjs for the format).

    bench/.venv/bin/python bench/accuracy/peer_scipy.py [cases.json] [out-dir]

scipy quaternions are scalar-last (x, y, z, w) by default, matrices are row-major
nested arrays, Euler sequences are the same names as this benchmark's (upper case
intrinsic), and ``as_rotvec`` gives a rotation vector (scipy has no separate
axis-angle). Each group of cases with the same operation (and sequence) is one
vectorised call, as scipy is meant to be used; a group that raises is retried
case by case.
"""

from __future__ import annotations

import json
import sys
import time
import warnings
from collections import defaultdict
from pathlib import Path

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

HERE = Path(__file__).resolve().parent


def xyzw(q):
    return [q[1], q[2], q[3], q[0]]


def call(op, seq, inputs):
    """Results for a list of case inputs of one operation."""
    a = np.array(inputs, dtype=np.float64)
    if op == "quaternion_to_matrix":
        out = Rotation.from_quat(a[:, [1, 2, 3, 0]]).as_matrix()
        return [["m_row", m.reshape(9).tolist()] for m in out]
    if op == "matrix_to_quaternion":
        out = Rotation.from_matrix(a.reshape(-1, 3, 3)).as_quat()
        return [["q_xyzw", q.tolist()] for q in out]
    if op == "matrix_to_axis_angle":
        out = Rotation.from_matrix(a.reshape(-1, 3, 3)).as_rotvec()
        return [["rv", v.tolist()] for v in out]
    if op == "quaternion_to_axis_angle":
        out = Rotation.from_quat(a[:, [1, 2, 3, 0]]).as_rotvec()
        return [["rv", v.tolist()] for v in out]
    if op == "matrix_to_euler":
        out = Rotation.from_matrix(a.reshape(-1, 3, 3)).as_euler(seq)
        return [[f"eul:{seq}", e.tolist()] for e in out]
    if op == "quaternion_to_euler":
        out = Rotation.from_quat(a[:, [1, 2, 3, 0]]).as_euler(seq)
        return [[f"eul:{seq}", e.tolist()] for e in out]
    if op == "euler_to_quaternion":
        out = Rotation.from_euler(seq, a).as_quat()
        return [["q_xyzw", q.tolist()] for q in out]
    if op == "slerp":  # one Slerp per pair of keys: times [0, 1]
        results = []
        for row in a:
            keys = Rotation.from_quat([row[[1, 2, 3, 0]], row[[5, 6, 7, 4]]])
            results.append(["q_xyzw", Slerp([0.0, 1.0], keys)([row[8]]).as_quat()[0].tolist()])
        return results
    raise AssertionError(op)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    cases_path = Path(argv[0]) if argv else HERE.parent / "out" / "cases.json"
    out_dir = Path(argv[1]) if len(argv) > 1 else HERE.parent / "out"
    cases = json.loads(cases_path.read_text(encoding="utf-8"))["cases"]
    start = time.perf_counter()
    groups = defaultdict(list)
    for c in cases:
        groups[(c["operation"], c.get("sequence"))].append(c)
    results = [None] * len(cases)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "Gimbal lock detected": expected at lock
        for (op, seq), group in groups.items():
            try:
                out = call(op, seq, [c["input"] for c in group])
            except Exception:  # charge the exception to the case that raised it
                out = []
                for c in group:
                    try:
                        out.append(call(op, seq, [c["input"]])[0])
                    except Exception as e:  # noqa: BLE001 - any exception is a failure
                        out.append(["error", f"{type(e).__name__}: {e}"])
            for c, r in zip(group, out):
                results[c["id"]] = r
    path = out_dir / "acc-scipy.json"
    doc = {"library": "scipy", "version": scipy.__version__, "results": results}
    path.write_text(json.dumps(doc) + "\n", encoding="utf-8")
    print(f"accuracy adapter scipy {scipy.__version__} (numpy {np.__version__}): {len(cases)} cases "
          f"in {1000 * (time.perf_counter() - start):.0f} ms -> {path}")


if __name__ == "__main__":
    sys.exit(main())
