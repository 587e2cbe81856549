"""The batch API against plain JavaScript and the memory floor (issue 12), for bench/report.py.

Reads the speed-node.json document of bench/speed/node.mjs and the figures from before
issue 12 (bench/before-issue-12.json); returns the tables for BENCHMARKS.md and the
targets as (target, measured, met).
"""

from __future__ import annotations

import json
from pathlib import Path

from report_format import fastest_peer, ns, number, ratio, table

BEFORE = Path(__file__).resolve().parent / "before-issue-12.json"

# The ops whose targets are higher: the transcendental ones.
TRANSCENDENTAL = ("slerp", "e2q", "q2e")
TYPED_TARGET = (0.5, 1.0)  # typed-array path (copies included): every op, transcendental ops
ZERO_COPY_TARGET = (1.0, 2.0)  # zero-copy path (WasmArray)
# "No op slower than before": the ratio new / before that counts as not slower. Two
# runs of an unchanged build differ by up to about this much on this shared machine.
NOISE = 1.05

# The paths of this package, per element type, and the peer each is measured against:
# the f64 paths against the fastest JS peer over Float64Arrays, the f32 paths against
# the plain loop over Float32Arrays.
PATHS = {
    "f64": {"zero-copy": "rotations WasmArray f64", "typed { out }": "rotations batch f64 { out }",
            "typed": "rotations batch f64", "floor": "memory floor f64"},
    "f32": {"zero-copy": "rotations WasmArray f32", "typed { out }": "rotations batch f32 { out }",
            "typed": "rotations batch f32", "floor": "memory floor f32"},
}
F32_PEER = "plain JS f32"


def _peers(speed):
    return [c["name"] for c in speed["columns"] if c["group"] == "peer"]


def _peer(speed, cells, precision):
    """(name, ns) of the peer the `precision` paths are judged against."""
    if precision == "f32":
        v = number(cells.get(F32_PEER))
        return (F32_PEER, v) if v else None
    return fastest_peer(cells, _peers(speed))


def speedup_section(speed):
    """Per N: each path's speed-up over its peer (above 1: this package is faster)."""
    lines = []
    for size in speed["sizes"]:
        rows = []
        for op in speed["ops"]:
            cells = size["ops"][op["key"]]["ns"]
            row = [op["label"]]
            for precision in ("f64", "f32"):
                best = _peer(speed, cells, precision)
                row.append(f"{best[0]} {ns(best[1])}" if best else "–")
                for path in ("zero-copy", "typed { out }", "typed"):
                    t = number(cells.get(PATHS[precision][path]))
                    row.append(ratio(best[1] / t) if best and t else "–")
            rows.append(row)
        lines += ["", f"**N = {size['n']:,}**: speed-up over the JS peer (its time over this package's)", "",
                  table(["operation", "f64 peer (ns)", "WasmArray f64", "convert & co. f64 `{ out }`",
                         "convert & co. f64", "f32 peer (ns)", "WasmArray f32", "convert & co. f32 `{ out }`",
                         "convert & co. f32"], rows)]
    lines += ["", "The f64 paths are measured against the fastest JS peer over Float64Arrays (plain JS, "
              "gl-matrix, three.js), the f32 paths against the plain loop over Float32Arrays "
              "(bench/speed/plain.mjs, a second module instance, so that V8 specialises it on Float32Array). "
              "`convert & co.`: the typed-array functions, copies into and out of wasm memory included; "
              "`{ out }`: writing into a preallocated typed array, so that the call allocates nothing."]
    return "\n".join(lines).lstrip("\n")


def floor_section(speed):
    """Per N: the memory floor of each op and how far each path is from it."""
    lines = []
    for size in speed["sizes"]:
        rows = []
        for op in speed["ops"]:
            cells = size["ops"][op["key"]]["ns"]
            row = [op["label"], f"{(op['in'] + op['out']) * 8} / {(op['in'] + op['out']) * 4}"]
            for precision in ("f64", "f32"):
                floor = number(cells.get(PATHS[precision]["floor"]))
                size_bytes = (op["in"] + op["out"]) * (8 if precision == "f64" else 4)
                row.append(f"{ns(floor)} ({size_bytes / floor:.0f} GB/s)" if floor else "–")
                peer = F32_PEER if precision == "f32" else "plain JS"
                for name in (PATHS[precision]["zero-copy"], PATHS[precision]["typed { out }"], peer):
                    t = number(cells.get(name))
                    row.append(ratio(t / floor) if t and floor else "–")
            rows.append(row)
        lines += ["", f"**N = {size['n']:,}**: the memory floor (ns per element) and each path's time over it", "",
                  table(["operation", "bytes in + out per element (f64 / f32)", "floor f64", "WasmArray f64",
                         "convert f64 `{ out }`", "plain JS f64", "floor f32", "WasmArray f32",
                         "convert f32 `{ out }`", "plain JS f32"], rows)]
    lines += ["", "The memory floor of an op: a copy (`TypedArray.prototype.set`) that reads and writes as many "
              "bytes in total as the op does ((in + out) / 2 numbers per element, between two preallocated "
              "arrays): no loop over the same data can move its bytes faster. In brackets, the bandwidth "
              "that copy reached (bytes read + written per ns). At N = 10,000 the data fit in the caches; at "
              "N = 1,000,000 they do not."]
    return "\n".join(lines).lstrip("\n")


def _judge(speed, precision, path, bounds):
    """[(target, measured, met)] for one path and element type, one row per N."""
    out = []
    every, transcendental = bounds
    for size in speed["sizes"]:
        parts, met = [], True
        for op in speed["ops"]:
            cells = size["ops"][op["key"]]["ns"]
            best = _peer(speed, cells, precision)
            t = number(cells.get(PATHS[precision][path]))
            if not best or not t:
                parts.append(f"{op['label']} not measured ✗")
                met = False
                continue
            want = transcendental if op["key"] in TRANSCENDENTAL else every
            ok = best[1] / t >= want
            met = met and ok
            parts.append(f"{op['label']} {best[1] / t:.2f}×{'' if ok else ' ✗'}")
        what = {"zero-copy": "zero-copy (WasmArray)", "typed { out }": "typed-array path with `{ out }` "
                "(copies included)"}[path]
        peer = "the plain JS loop over Float32Arrays" if precision == "f32" else "the fastest JS peer"
        out.append((f"{what}, {precision}, vs {peer}, N = {size['n']:,}: ≥ {every:g}× every op, "
                    f"≥ {transcendental:g}× slerp and the Euler conversions", "; ".join(parts), met))
    return out


def _not_slower(speed):
    """[(target, measured, met)]: no path slower than before issue 12."""
    if not BEFORE.exists():
        return []
    before = json.loads(BEFORE.read_text(encoding="utf-8"))
    out = []
    names = ("rotations WasmArray f64", "rotations WasmArray f32", "rotations batch f64", "rotations batch f32")
    for size in speed["sizes"]:
        old = before["sizes"].get(str(size["n"]))
        if not old:
            continue
        parts, met = [], True
        for op in speed["ops"]:
            worst = None
            for name in names:
                t, b = number(size["ops"][op["key"]]["ns"].get(name)), old.get(op["key"], {}).get(name)
                if t and b and (worst is None or t / b > worst[0]):
                    worst = (t / b, name)
            if worst:
                ok = worst[0] <= NOISE
                met = met and ok
                parts.append(f"{op['label']} {worst[0]:.2f}× ({worst[1].removeprefix('rotations ')})"
                             + ("" if ok else " ✗"))
        out.append((f"no op slower than before issue 12 (BENCHMARKS.md of 2026-12-17 07:00), N = {size['n']:,}: "
                    f"the slowest of the WasmArray and typed-array paths (f64, f32) at most {NOISE:g}× its time "
                    "then (the run-to-run noise of this machine)", "; ".join(parts), met))
    return out


def targets(speed):
    """[(target, measured, met)] for issue 12's speed targets."""
    if not speed:
        return []
    out = []
    for path, bounds in (("typed { out }", TYPED_TARGET), ("zero-copy", ZERO_COPY_TARGET)):
        for precision in ("f64", "f32"):
            out += _judge(speed, precision, path, bounds)
    return out + _not_slower(speed)
