"""Number and table formatting shared by bench/report.py and bench/report_batch.py."""

from __future__ import annotations


def sci(x):
    if x is None:
        return "–"
    if x == 0:
        return "0"
    return f"{x:.1e}"


def ns(x):
    if x is None:
        return "n/a"
    if isinstance(x, dict):
        return "error"
    if x >= 100:
        return f"{x:,.0f}"
    return f"{x:.1f}" if x >= 10 else f"{x:.2f}"


def ratio(x):
    return "–" if x is None else f"{x:.2f}×"


def table(header, rows, align=None):
    align = align or ["---"] * len(header)
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join(align) + " |"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def number(x):
    return x if isinstance(x, (int, float)) else None


def fastest_peer(cells, peers):
    best = None
    for p in peers:
        v = number(cells.get(p))
        if v is not None and (best is None or v < best[1]):
            best = (p, v)
    return best
