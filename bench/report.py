#!/usr/bin/env python3
"""Write BENCHMARKS.md (and the Benchmarks section of README.md) from bench/out/*.json.

    bench/.venv/bin/python bench/report.py [--out bench/out] [--started EPOCH_SECONDS]

Reads accuracy.json (bench/accuracy/evaluate.py), speed-node.json
(bench/speed/node.mjs), speed-objects.json (bench/speed/objects.mjs: the object API
against three.js, per call), speed-native.json (bench/native) and sizes.json
(bench/size.mjs: what a browser downloads), writes BENCHMARKS.md at the repository
root, replaces the text between ``<!-- bench:begin -->`` and ``<!-- bench:end -->``
in README.md with the headline numbers, and prints a short summary. It judges the
targets of issues 6 and 11 (met / not met, with the measured ratio); it asserts
nothing and always exits 0 when the inputs exist.
"""

from __future__ import annotations

import argparse
import datetime as dt
import gzip
import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_format import fastest_peer, ns, number, ratio, sci, table  # noqa: E402
import report_batch  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COMMAND = "make bench"
ACCURACY_TARGET = 2e-15  # rad, issue 6
SPEEDUP_SMALL = 2.0  # batch API vs the fastest JS peer at N = 10,000
# The batch API the targets are judged on: the zero-copy one (WasmArray and
# the …Into functions), which is what a per-frame caller uses; the typed-array
# functions (convert & co., which copy in and out) have their own columns.
BATCH_COLUMN = "rotations WasmArray f64"
BATCH_COLUMN_F32 = "rotations WasmArray f32"
SPEEDUP_LARGE = 1.3  # ... at N = 1,000,000
FLOOR_FACTOR = 1.2  # ... or within this factor of the memory floor
NATIVE_FACTOR = 1.5  # wasm vs the native crate
OURS = ("rotations-object", "rotations-batch")
LIB_TITLES = {
    "rotations-object": "rotations (object API)",
    "rotations-batch": "rotations (batch API)",
    "scipy": "scipy",
    "glam": "glam",
    "nalgebra": "nalgebra",
    "three": "three.js",
    "gl-matrix": "gl-matrix",
}

# What each accuracy adapter calls (bench/accuracy/peers.mjs, peer_scipy.py, bench/native).
ADAPTERS = [
    ("quaternion → matrix", "`fromQuaternion().toMatrix()` / `convert(…, \"quaternion\", \"matrix\")`",
     "`from_quat().as_matrix()`", "`DMat3::from_quat`", "`to_rotation_matrix()`",
     "`Matrix4.makeRotationFromQuaternion`", "`mat3.fromQuat`"),
    ("matrix → quaternion", "`fromMatrix().toQuaternion()` / `convert`",
     "`from_matrix().as_quat()`", "`DQuat::from_mat3`", "`UnitQuaternion::from_rotation_matrix`",
     "`Quaternion.setFromRotationMatrix`", "`quat.fromMat3`"),
    ("matrix → axis-angle", "`toAxisAngle()` / `convert(…, \"axis-angle\")`",
     "`as_rotvec()`", "`from_mat3` + `to_axis_angle`¹", "`Rotation3::axis_angle()`",
     "`Vector4.setAxisAngleFromRotationMatrix`", "`quat.fromMat3` + `quat.getAxisAngle`¹"),
    ("quaternion → axis-angle", "`toAxisAngle()` / `convert`", "`as_rotvec()`",
     "`DQuat::to_axis_angle`", "`UnitQuaternion::axis_angle()`",
     "`Vector4.setAxisAngleFromQuaternion`", "`quat.getAxisAngle`"),
    ("matrix → Euler", "`toEuler(seq)` / `convert(…, \"euler-SEQ\")`", "`as_euler(seq)`",
     "`DMat3::to_euler(EulerRot)`", "`euler_angles()` (ZYX), `euler_angles_ordered` (other Tait-Bryan)²",
     "`Euler.setFromRotationMatrix` (6 Tait-Bryan)", "n/a"),
    ("quaternion → Euler", "`toEuler(seq)` / `convert`", "`as_euler(seq)`",
     "`DQuat::to_euler(EulerRot)`", "as above²", "`Euler.setFromQuaternion` (6 Tait-Bryan)", "n/a"),
    ("Euler → quaternion", "`fromEuler(seq, …)` / `convert`", "`from_euler(seq, …)`",
     "`DQuat::from_euler(EulerRot, …)`", "`from_euler_angles(roll, pitch, yaw)` (ZYX only)",
     "`Quaternion.setFromEuler` (6 Tait-Bryan)", "`quat.fromEuler` (degrees; 6 Tait-Bryan)³"),
    ("slerp", "`a.slerp(b, t)` / `slerpQuaternions`", "`Slerp([0, 1], …)([t])`", "`DQuat::slerp`",
     "`UnitQuaternion::slerp`", "`Quaternion.slerpQuaternions`", "`quat.slerp`"),
]


# ---------------------------------------------------------------------------
# formatting


# ---------------------------------------------------------------------------
# machine and versions


def run(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine():
    cpu, flags = "unknown", ""
    try:
        text = Path("/proc/cpuinfo").read_text()
        m = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
        cpu = m.group(1).strip() if m else platform.processor() or "unknown"
        f = re.search(r"^flags\s*:\s*(.+)$", text, re.M)
        have = set(f.group(1).split()) if f else set()
        flags = ", ".join(x for x in ("sse4_2", "avx", "avx2", "fma", "avx512f") if x in have)
    except OSError:
        pass
    mem = "unknown"
    try:
        m = re.search(r"MemTotal:\s+(\d+) kB", Path("/proc/meminfo").read_text())
        mem = f"{int(m.group(1)) / 1024 ** 2:.0f} GiB"
    except (OSError, AttributeError):
        pass
    return {"cpu": cpu, "flags": flags, "cores": os.cpu_count(), "memory": mem,
            "os": f"{platform.system()} {platform.release()}"}


def cargo_pin(name):
    """The exact version pinned in bench/native/Cargo.toml (`name = "=x.y.z"`)."""
    try:
        text = (ROOT / "bench" / "native" / "Cargo.toml").read_text()
        m = re.search(r'^' + re.escape(name) + r' = "=([^"]+)"', text, re.M)
        return m.group(1) if m else "unknown"
    except OSError:
        return "unknown"


def versions(acc):
    import mpmath
    import numpy
    import scipy

    libs = {lib["name"]: lib["version"] for lib in acc["libraries"]}
    return {
        "node": run(["node", "--version"]),
        "rustc": run(["rustc", "--version"]),
        "python": platform.python_version(),
        "rotations": libs.get("rotations-batch", "unknown"),
        "three": libs.get("three", "unknown"),
        "gl-matrix": libs.get("gl-matrix", "unknown"),
        "scipy": scipy.__version__,
        "numpy": numpy.__version__,
        "mpmath": mpmath.__version__,
        "glam": cargo_pin("glam"),
        "nalgebra": cargo_pin("nalgebra"),
    }


# ---------------------------------------------------------------------------
# bundle size


SIZE_TITLES = {
    "rotations": "rotations: main entry JS (esbuild, minified, every export kept) + SIMD wasm",
    "three": "three.js: a small app using `Quaternion`, `Euler`, `Matrix4`, `Vector3`, "
             "imported from `\"three\"` (esbuild, minified, tree-shaken)",
    "three (src/math modules)": "three.js: the same app importing `three/src/math/*.js` "
                                "(the least of three.js a bundler can ship)",
    "gl-matrix": "gl-matrix: the same app with `quat`, `mat3`, `mat4`, `vec3` (esbuild, minified, tree-shaken)",
}


def bundle(sizes):
    """[(what, raw bytes, gzip bytes)] from bench/size.mjs's document."""
    if not sizes:
        return []
    rows = []
    for r in sizes["rows"]:
        title = SIZE_TITLES.get(r["name"], r["name"])
        if r["name"] == "rotations" and "parts" in r:
            p = r["parts"]
            title += f" (JS {p['js']['raw']:,} B / {p['js']['gzip']:,} B gz, wasm {p['wasm']['raw']:,} B / {p['wasm']['gzip']:,} B gz)"
        rows.append((f"{title} {r.get('version', '')}".strip(), r["raw"], r["gzip"]))
    return rows


# ---------------------------------------------------------------------------
# sections


def accuracy_cell(cell):
    if cell is None:
        return "n/a"
    text = f"{sci(cell['median'])} / {sci(cell['max'])}"
    if cell["failures"]:
        text += f" **✗{cell['failures']}**"
    if cell.get("of_sequences") and cell["sequences"] < cell["of_sequences"]:
        text += f" ({cell['sequences']}/{cell['of_sequences']} seq)"
    return text


def accuracy_section(acc):
    libs = [lib["name"] for lib in acc["libraries"]]
    lines = []
    header = ["operation", "inputs", "cases"] + [LIB_TITLES.get(n, n) for n in libs]
    rows = []
    for r in acc["rows"]:
        rows.append([r["op_label"], r["cat_label"], r["cases"]] + [accuracy_cell(r["cells"].get(n)) for n in libs])
    lines.append(table(header, rows))
    lines.append("")
    lines.append("Each cell: median / maximum error in radians over the cases with a finite answer; "
                 f"**✗N**: N failures (an exception, a NaN, a non-rotation, or an answer more than "
                 f"{acc['wrong_threshold']:g} rad from the truth); n/a: the library has no such function; "
                 "(k/12 seq): the library has k of the 12 sequences, and the cell covers those.")
    lines.append("")
    lines.append("### Euler angles per sequence (maximum error over random, near-lock and at-lock cases)")
    op_titles = {"matrix_to_euler": "matrix → Euler", "quaternion_to_euler": "quaternion → Euler",
                 "euler_to_quaternion": "Euler → quaternion"}
    for op, seqs in acc["euler_by_sequence"].items():
        lines.append("")
        lines.append(f"**{op_titles.get(op, op)}**")
        lines.append("")
        rows = []
        for seq, cells in seqs.items():
            row = [f"`{seq}`"]
            for n in libs:
                c = cells.get(n)
                if c is None:
                    row.append("n/a")
                else:
                    row.append(sci(c["max"]) + (f" **✗{c['failures']}**" if c["failures"] else ""))
            rows.append(row)
        lines.append(table(["sequence"] + [LIB_TITLES.get(n, n) for n in libs], rows))
    lines.append("")
    lines.append("### What each adapter calls")
    lines.append("")
    lines.append(table(["operation", "rotations", "scipy", "glam", "nalgebra", "three.js", "gl-matrix"],
                       [list(a) for a in ADAPTERS]))
    lines.append("")
    lines.append("¹ No direct function: the quaternion first, as a user would. "
                 "² nalgebra's `euler_angles_ordered` asserts that the first axis is orthogonal to the "
                 "other two, so it cannot do the proper (ZYZ-like) sequences: n/a there. "
                 "³ gl-matrix's `fromEuler` takes degrees; the adapter multiplies by 180/π, as a user with "
                 "radians must. Quaternion inputs are unit to the last bit and are passed unnormalised "
                 "(nalgebra's `UnitQuaternion::from_quaternion` normalises). glam's and nalgebra's "
                 "panics are caught and counted as failures.")
    fails = acc["failure_examples"]
    if fails:
        lines.append("")
        lines.append("### Failures (up to 3 examples per cell)")
        lines.append("")
        rows = []
        for f in fails:
            inputs = ", ".join(repr(v) for v in f["input"])
            out = f["output"]
            if len(out) < 2:
                out_text = out[0]
            elif isinstance(out[1], list):  # JSON has no NaN: the adapters write null
                out_text = f"{out[0]} [{', '.join('NaN' if v is None else repr(v) for v in out[1])}]"
            else:
                out_text = f"{out[0]}: {out[1]}"
            rows.append([LIB_TITLES.get(f["library"], f["library"]), f["operation"] + (f" `{f['sequence']}`" if f["sequence"] else ""),
                         f["category"], f"`[{inputs}]`", f"`{out_text[:160]}`", f["failure"]])
        lines.append(table(["library", "operation", "family", "input", "output", "failure"], rows))
    return "\n".join(lines)


def load_note(speed, what):
    la = speed.get("loadavg") if speed else None
    if not la or not la.get("before") or not la.get("after"):
        return ""
    b, a = la["before"], la["after"]
    return (f"Load average (1 min) when the {what} run started: {b[0]:.2f}, when it ended: {a[0]:.2f}, "
            f"on {os.cpu_count()} cores; above about 1, other work shared the machine and the times "
            "are noisier than the medians suggest (ratios between two runs most of all).")


def node_section(speed_node, speed_native):
    cols = [c["name"] for c in speed_node["columns"]]
    peers = [c["name"] for c in speed_node["columns"] if c["group"] == "peer"]
    lines = []
    for size in speed_node["sizes"]:
        n = size["n"]
        lines.append("")
        lines.append(f"**N = {n:,}** (median of {size['reps']} reps, ns per element; lower is faster)")
        lines.append("")
        rows = []
        for op in speed_node["ops"]:
            cells = size["ops"][op["key"]]["ns"]
            best = fastest_peer(cells, peers)
            rows.append([op["label"]] + [ns(cells.get(c)) for c in cols]
                        + [f"{best[0]} {ns(best[1])}" if best else "–"])
        lines.append(table(["operation"] + cols + ["fastest JS peer (f64)"], rows))
    lines.append("")
    lines.append("`WasmArray`: the zero-copy batch API (inputs and outputs live in wasm memory; `convertInto` "
                 "& co. run the kernel and nothing else). `batch` (typed arrays): `convert` & co., whose "
                 "times include what their callers pay: copying the typed arrays into wasm memory and the "
                 "results back, and without `{ out }` allocating the result array. The object API creates a `Rotation` per "
                 "element and calls it. Plain JS, gl-matrix (float64: `setMatrixArrayType(Array)`) "
                 "and three.js loop over the same Float64Array inputs with scratch objects "
                 "(`fromArray`/`toArray` for three.js) into a preallocated Float64Array, each loop a top-level "
                 "function of its arrays, as a user would write it; plain JS f32 runs the same loops over "
                 "Float32Arrays into a Float32Array. Memory floor: see below.")
    return "\n".join(lines)


def objects_table(objects):
    rows = []
    for op in objects["ops"]:
        rows.append([op["label"], ns(op["rotations"]), ns(op["three"]), f"{op['ratio']:.2f}×",
                     f"≤ {op['target']:g}×", "met" if op["met"] else "**not met**"])
    return table(["operation", "rotations (ns/call)", "three.js (ns/call)", "ratio", "target", "status"], rows)


def objects_section(objects):
    lines = [objects_table(objects), ""]
    lines.append(table(["operation", "rotations", "three.js"],
                       [[op["label"], op["rotations_call"], op["three_call"]] for op in objects["ops"]
                        if op.get("rotations_call")]))
    lines.append("")
    lines.append(f"One Node {objects['node']} process loads both (three.js r{objects['three']}); {objects['inputs']:,} "
                 "random unit quaternions, rows, vectors and ZYX angles, cycled, with a new result object per "
                 "call that the loop keeps (as an app keeps what it computes: a result that escapes nowhere "
                 "would let V8 remove three.js's allocation altogether). Each rep times "
                 f"{objects['calls_per_batch'] * objects['batches_per_rep']:,} calls of one library then the "
                 "other (in alternating order), after a warm-up; CPU time of the process (user + system), not "
                 f"wall-clock time. The times are the medians of {objects['reps']} reps; the ratio is the median "
                 "of the reps' ratios (rotations over three.js: below 1, this package is faster). Targets "
                 "(issue 11): each ≤ 2× three.js's time, ≤ 1× for the Euler, matrix and slerp operations.")
    return "\n".join(lines)


def native_section(speed_native, speed_node):
    cols = speed_native["columns"]
    lines = []
    node_by_n = {s["n"]: s for s in speed_node["sizes"]} if speed_node else {}
    for size in speed_native["sizes"]:
        n = size["n"]
        node = node_by_n.get(n)
        lines.append("")
        lines.append(f"**N = {n:,}** (median of {size['reps']} reps, ns per element)")
        lines.append("")
        rows = []
        for key in speed_native["ops"]:
            entry = size["ops"][key]
            cells = entry["ns"]
            wasm64 = number(node["ops"][key]["ns"].get(BATCH_COLUMN)) if node else None
            wasm32 = number(node["ops"][key]["ns"].get(BATCH_COLUMN_F32)) if node else None
            rows.append([entry["label"]] + [ns(cells.get(c)) for c in cols] + [
                ratio(wasm64 / cells["rotations f64"]) if wasm64 else "–",
                ratio(wasm32 / cells["rotations f32"]) if wasm32 else "–",
            ])
        lines.append(table(["operation"] + cols + ["wasm f64 / native f64", "wasm f32 / native f32"], rows))
    lines.append("")
    lines.append("`rotations f64/f32`: the crate's batch kernels (`rotations::batch::convert_into`, "
                 "`compose_quaternions_into`, `rotate_vectors_into`, `slerp_quaternions_into`) into a "
                 "preallocated output. glam (`DQuat`/`DMat3`, and `Quat`/`Mat3` for f32) and nalgebra "
                 "(`UnitQuaternion::new_unchecked`, `Rotation3`) loop over the same flat slices. "
                 "memcpy: copying as many bytes as the f64 output has (the memory floor). "
                 "wasm / native: the Node zero-copy batch API's (WasmArray) time over the native "
                 "kernel's (below 1.5: within issue 6's target).")
    return "\n".join(lines)


def object_targets(objects):
    """[(target, measured, met)] for issue 11's per-call table."""
    if not objects:
        return []
    out = []
    for bound in sorted({op["target"] for op in objects["ops"]}):
        ops = [op for op in objects["ops"] if op["target"] == bound]
        out.append((f"object API vs three.js, ns per call, a new object per call: ≤ {bound:g}× for "
                    + ", ".join(op["label"] for op in ops),
                    "; ".join(f"{op['label']} {op['ratio']:.2f}×{'' if op['met'] else ' ✗'}" for op in ops),
                    all(op["met"] for op in ops)))
    return out


def targets(acc, speed_node, speed_native):
    """[(target, measured, met)] for issue 6."""
    out = []
    peers = [c["name"] for c in speed_node["columns"] if c["group"] == "peer"] if speed_node else []
    native_by_n = {s["n"]: s for s in speed_native["sizes"]} if speed_native else {}
    for size in (speed_node or {}).get("sizes", []):
        n = size["n"]
        small = n <= 100_000
        parts, met = [], True
        for op in speed_node["ops"]:
            cells = size["ops"][op["key"]]["ns"]
            best = fastest_peer(cells, peers)
            b64 = number(cells.get(BATCH_COLUMN))
            if not best or not b64:
                continue
            speedup = best[1] / b64
            ok = speedup >= (SPEEDUP_SMALL if small else SPEEDUP_LARGE)
            floor_note = ""
            if not small and not ok and n in native_by_n:
                native_op = native_by_n[n]["ops"].get(op["key"])  # (not every op is measured natively)
                floor = number(native_op["ns"].get("memcpy (output size)")) if native_op else None
                if floor and b64 <= FLOOR_FACTOR * floor:
                    ok, floor_note = True, f" (within {b64 / floor:.2f}× of the memory floor)"
            met = met and ok
            parts.append(f"{op['label']} {speedup:.2f}×{floor_note}")
        want = (f"≥ {SPEEDUP_SMALL:g}×" if small else
                f"≥ {SPEEDUP_LARGE:g}× (or ≤ {FLOOR_FACTOR:g}× the memory floor)")
        out.append((f"zero-copy batch API (WasmArray, f64) vs the fastest JS peer, every op, N = {n:,}: {want}",
                    "; ".join(parts), met))
    for size in (speed_native or {}).get("sizes", []):
        n = size["n"]
        node = next((s for s in speed_node["sizes"] if s["n"] == n), None) if speed_node else None
        if not node:
            continue
        parts, met = [], True
        for key in speed_native["ops"]:
            native = size["ops"][key]["ns"]["rotations f64"]
            wasm = number(node["ops"][key]["ns"].get(BATCH_COLUMN))
            if not wasm:
                continue
            r = wasm / native
            met = met and r <= NATIVE_FACTOR
            parts.append(f"{size['ops'][key]['label']} {r:.2f}×")
        out.append((f"wasm batch (WasmArray, f64) within {NATIVE_FACTOR:g}× of the native crate, N = {n:,}",
                    "; ".join(parts), met))
    if acc:
        worst, fails, where = 0.0, 0, ""
        for r in acc["rows"]:
            for lib in OURS:
                c = r["cells"].get(lib)
                if c is None:
                    continue
                fails += c["failures"]
                if c["max"] is not None and c["max"] > worst:
                    worst, where = c["max"], r["label"]
        out.append((f"accuracy: max ≤ {ACCURACY_TARGET:g} rad in every category, zero failures "
                    "(object and batch API)",
                    f"worst {sci(worst)} rad ({where}); {fails} failures",
                    worst <= ACCURACY_TARGET and fails == 0))
    return out


def readme_section(acc, speed_node, speed_native, bundle_rows, goals, date, objects=None, goals12=()):
    lines = [f"Measured by `{COMMAND}` on {date}; the full tables, the machine and the method are in "
             "[BENCHMARKS.md](BENCHMARKS.md) (rewritten, with this section, by every run).", ""]
    if objects:
        lines.append("The object API against three.js, ns per call in one Node process, a new object per call "
                     "(CPU time, medians):")
        lines.append("")
        lines.append(objects_table(objects))
        lines.append("")
    if bundle_rows:
        lines.append("What a browser downloads (bytes):")
        lines.append("")
        lines.append(table(["what", "raw", "gzip -9"], [[n, f"{r:,}", f"{g:,}"] for n, r, g in bundle_rows]))
        lines.append("")
    if goals12:
        lines.append("Issue 12's targets (the batch API against plain JavaScript):")
        lines.append("")
        lines.append(table(["target", "measured", "status"],
                           [[t, m, "met" if ok else "**not met**"] for t, m, ok in goals12]))
        lines.append("")
    lines.append("Issue 6's targets:")
    lines.append("")
    lines.append(table(["target", "measured", "status"],
                       [[t, m, "met" if ok else "**not met**"] for t, m, ok in goals]))
    if acc:
        lines.append("")
        lines.append("Worst error (rad) per operation, over every input family, and failures:")
        lines.append("")
        libs = [lib["name"] for lib in acc["libraries"]]
        ops = []
        for r in acc["rows"]:
            if r["op_label"] not in ops:
                ops.append(r["op_label"])
        rows = []
        for op in ops:
            row = [op]
            for lib in libs:
                cells = [r["cells"].get(lib) for r in acc["rows"] if r["op_label"] == op]
                cells = [c for c in cells if c is not None]
                if not cells:
                    row.append("n/a")
                    continue
                mx = max((c["max"] for c in cells if c["max"] is not None), default=None)
                f = sum(c["failures"] for c in cells)
                partial = [c for c in cells if c.get("of_sequences") and c["sequences"] < c["of_sequences"]]
                row.append(sci(mx) + (f" **✗{f}**" if f else "")
                           + (f" ({partial[0]['sequences']}/{partial[0]['of_sequences']} seq)" if partial else ""))
            rows.append(row)
        lines.append(table(["operation"] + [LIB_TITLES.get(n, n) for n in libs], rows))
    if speed_node:
        big = max(speed_node["sizes"], key=lambda s: s["n"]) if speed_node["sizes"] else None
        small = min(speed_node["sizes"], key=lambda s: s["n"]) if speed_node["sizes"] else None
        peers = [c["name"] for c in speed_node["columns"] if c["group"] == "peer"]
        lines.append("")
        lines.append("Node, ns per element (the zero-copy batch API, WasmArray f64, against the fastest JS peer):")
        lines.append("")
        rows = []
        for op in speed_node["ops"]:
            row = [op["label"]]
            for size in (small, big):
                cells = size["ops"][op["key"]]["ns"]
                best = fastest_peer(cells, peers)
                row += [ns(cells.get(BATCH_COLUMN)), f"{ns(best[1])} ({best[0]})" if best else "–"]
            rows.append(row)
        lines.append(table(["operation", f"batch, N = {small['n']:,}", "fastest peer",
                            f"batch, N = {big['n']:,}", "fastest peer"], rows))
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "out")
    parser.add_argument("--started", type=float, default=None, help="epoch seconds when the run started")
    parser.add_argument("--no-readme", action="store_true", help="leave README.md alone")
    args = parser.parse_args(argv)

    def load(name):
        p = args.out / name
        return json.loads(p.read_text(encoding="utf-8")) if p.exists() else None

    acc, speed_node, speed_native = load("accuracy.json"), load("speed-node.json"), load("speed-native.json")
    objects, sizes = load("speed-objects.json"), load("sizes.json")
    now = dt.datetime.now(dt.timezone.utc)
    date = now.strftime("%Y-%m-%d %H:%M UTC")
    elapsed = time.time() - args.started if args.started else None
    mach = machine()
    vers = versions(acc) if acc else {}
    bundle_rows = bundle(sizes)
    goals = targets(acc, speed_node, speed_native)
    goals11 = object_targets(objects)
    goals12 = report_batch.targets(speed_node) + [g for g in goals if g[0].startswith("accuracy")]

    doc = ["# Benchmarks", "",
           f"Written by `{COMMAND}` (bench/run.sh) on {date}"
           + (f", a run of {elapsed / 60:.1f} minutes" if elapsed else "")
           + ". Do not edit: run it again. Benchmarks measure; nothing here is asserted by a test.", "",
           "## Machine", "",
           table(["", ""], [
               ["CPU", f"{mach['cpu']} ({mach['flags']})" if mach["flags"] else mach["cpu"]],
               ["cores", mach["cores"]], ["memory", mach["memory"]], ["OS", mach["os"]],
               ["Node", vers.get("node", "?")], ["Rust", vers.get("rustc", "?")],
               ["Python", vers.get("python", "?")],
               ["libraries", ", ".join(f"{k} {vers[k]}" for k in
                                       ("rotations", "three", "gl-matrix", "scipy", "numpy", "glam", "nalgebra")
                                       if k in vers)],
               ["ground truth", f"mpmath {vers.get('mpmath', '?')}"],
           ]), "",
           "## Issue 12 targets", "",
           table(["target", "measured", "status"], [[t, m, "met" if ok else "**not met**"] for t, m, ok in goals12])
           if goals12 else "(no Node speed measurement: bench/out/speed-node.json is missing)", "",
           "## Issue 11 targets", "",
           table(["target", "measured", "status"], [[t, m, "met" if ok else "**not met**"] for t, m, ok in goals11])
           if goals11 else "(no per-call measurement: bench/out/speed-objects.json is missing)", "",
           "## Issue 6 targets", "",
           table(["target", "measured", "status"], [[t, m, "met" if ok else "**not met**"] for t, m, ok in goals]),
           ""]
    if objects:
        doc += ["## Object API vs three.js, per call", "",
                "bench/speed/objects.mjs.", "",
                load_note(objects, "per-call"), "",
                objects_section(objects), ""]
    if acc:
        doc += ["## Accuracy", "",
                f"{acc['cases']} cases (bench/accuracy/generate.py: random and adversarial inputs, exact answers "
                "from mpmath at 40 digits from the exact binary value of each f64 input). The error of a case is "
                "the geodesic angle between the truth and the rotation the library's output represents, evaluated "
                f"in mpmath at {acc['digits']} digits (bench/accuracy/evaluate.py): a quaternion exactly "
                "normalised, a matrix's nearest rotation (polar factor), axis-angle with the axis exactly "
                "normalised, Euler angles through the exact product of elementary rotations in the library's own "
                "convention. Nothing is converted back in f64, so the measurement adds nothing.", "",
                accuracy_section(acc), ""]
    if speed_node:
        doc += ["## Speed in Node", "",
                f"Node {speed_node['node']} (bench/speed/node.mjs), two processes: this package's columns, and "
                "the JS peers' in a child process that never loads it (a process that has grown wasm memory has "
                "detached an ArrayBuffer, and V8 then checks every typed-array access of optimised JS, which made "
                "the plain JS loops up to 2× slower). In each, every rep runs every column, in a "
                "rotating order, each long enough (≥ 30 ms) for the clock, after a warm-up of ≥ 50 ms per column; "
                "the table gives the median. Random unit quaternions, vectors in [−1, 1]³, ZYX angles "
                f"away from lock; slerp at t = 0.3. Before timing, every column's output on {speed_node['check']['n']:,} "
                "elements is checked against the batch API's (largest difference: "
                + sci(max((v for op in speed_node["check"]["max_deviation"].values() for k, v in op.items()
                           if isinstance(v, (int, float)) and "f32" not in k), default=0))
                + " for the f64 columns).", "",
                load_note(speed_node, "Node"), "",
                node_section(speed_node, speed_native), "",
                "### The batch API against plain JavaScript", "",
                report_batch.speedup_section(speed_node), "",
                "### The memory floor", "",
                report_batch.floor_section(speed_node), ""]
    if speed_native:
        doc += ["## Speed natively (Rust, release, LTO)", "",
                "bench/native: the same operations, interleaved and timed the same way "
                f"(glam {vers.get('glam', '?')}, nalgebra {vers.get('nalgebra', '?')}).", "",
                load_note(speed_native, "native"), "",
                native_section(speed_native, speed_node), ""]
    if bundle_rows:
        doc += ["## What a browser downloads", "",
                f"bench/size.mjs: each bundled by {sizes['bundler']} for browsers (ESM, minified), raw and "
                "gzip -9 bytes.", "",
                table(["what", "raw", "gzip -9"], [[n, f"{r:,} B", f"{g:,} B"] for n, r, g in bundle_rows]), ""]
    doc += ["## Reproduce", "",
            "```sh",
            COMMAND + "   # installs what it needs (scripts/setup.sh, bench/setup.sh), builds pkg/, runs everything",
            "```", "",
            "Quicker runs for development: `BENCH_SIZES=10000 BENCH_REPS_SMALL=5 bench/run.sh` "
            "(after `make pkg`). The intermediate results are in bench/out/*.json, every rep's time included "
            "(`samples`).", ""]
    (ROOT / "BENCHMARKS.md").write_text("\n".join(doc), encoding="utf-8")

    if not args.no_readme:
        readme = ROOT / "README.md"
        text = readme.read_text(encoding="utf-8")
        begin, end = "<!-- bench:begin -->", "<!-- bench:end -->"
        if begin in text and end in text:
            head, rest = text.split(begin, 1)
            _, tail = rest.split(end, 1)
            section = readme_section(acc, speed_node, speed_native, bundle_rows, goals, date, objects, goals12)
            readme.write_text(head + begin + "\n" + section + "\n" + end + tail, encoding="utf-8")

    # the short summary
    print()
    print(f"== make bench: {date}" + (f", {elapsed / 60:.1f} min" if elapsed else "") + " ==")
    for t, m, ok in goals12 + goals11 + goals:
        print(f"[{'met' if ok else 'NOT MET'}] {t}\n    {m}")
    if acc:
        for lib in [l["name"] for l in acc["libraries"]]:
            worst = max((r["cells"][lib]["max"] for r in acc["rows"]
                         if r["cells"].get(lib) and r["cells"][lib]["max"] is not None), default=None)
            fails = sum(r["cells"][lib]["failures"] for r in acc["rows"] if r["cells"].get(lib))
            print(f"accuracy {LIB_TITLES.get(lib, lib):24s} worst {sci(worst)} rad, {fails} failures")
    for name, raw, g in bundle_rows:
        print(f"bundle {name.split(':')[0]}: {g:,} B gzipped")
    print(f"wrote {ROOT / 'BENCHMARKS.md'}")


if __name__ == "__main__":
    sys.exit(main())
