#!/usr/bin/env python3
"""Writes tests/fixtures/groups.json: scipy's rotation groups and reductions,
the reference for the order of Rotation.rotationGroup and for Rotation.reduce.

Run with a Python that has scipy (for reference checks only: nothing of scipy is
copied into the crate), e.g.  bench/.venv/bin/python
scripts/generate_groups_fixture.py.  Deterministic (fixed seed).
"""
import json
import os

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "tests", "fixtures", "groups.json")

NAMES = ["I", "O", "T"] + [f"D{n}" for n in (1, 2, 3, 4, 5, 6, 7, 12)] + [f"C{n}" for n in (1, 2, 3, 4, 5, 6, 7, 12)]


def quats(r):
    return [[float(v) for v in q] for q in np.atleast_2d(r.as_quat())]


def main():
    groups = []
    for name in NAMES:
        for axis in ["X", "Y", "Z"]:
            groups.append({"group": name, "axis": axis, "quaternions": quats(R.create_group(name, axis))})
    rng = np.random.default_rng(20261223)
    cases = []
    sides = [("O", None), (None, "D6"), ("T", "I"), ("C4", "C3"), ("I", None), ("D5", "O")]
    for left, right in sides:
        for axis in ["X", "Z"]:
            for _ in range(10):
                r = R.from_quat(rng.normal(size=4))
                lg = R.create_group(left, axis) if left else None
                rg = R.create_group(right, axis) if right else None
                reduced, li, ri = r.reduce(lg, rg, return_indices=True)
                cases.append({
                    "rotation": quats(r)[0],
                    "left": left, "right": right, "axis": axis,
                    "reduced": quats(reduced)[0],
                    "left_index": None if li is None else int(np.asarray(li).reshape(-1)[0]),
                    "right_index": None if ri is None else int(np.asarray(ri).reshape(-1)[0]),
                })
    with open(OUT, "w") as f:
        json.dump({"scipy": scipy.__version__, "order": "x y z w", "groups": groups, "reduce": cases}, f)
        f.write("\n")


if __name__ == "__main__":
    main()
