"""A sampled sweep of theta1 in both assembly modes as JSON (``fourbar-explorer/1``), every sample
from `fourbar.analyze` (the public API: no kinematics of its own).

The page's explorer no longer reads this file: it computes any linkage in the page with the
kernel generated from the package's derivations (`fourbar.content.jskernel`). The site
still writes the sweep next to each explorer as a data download of its linkage.

Format ``fourbar-explorer/1`` (all angles in degrees, lengths in the linkage's units)::

    {"format": "fourbar-explorer/1",
     "linkage": [a1, a2, a3, a4], "grashof": "drag-link", "full_turn": true,
     "ranges": [[lo, hi], ...],            # theta1's range(s) of motion
     "view": [xmin, ymin, xmax, ymax],     # a box holding the chain in every pose
     "ratios": ["4/1", "3/2", "1/2", "4/2", "3/1", "4/3"],   # "i/j" = thetadot_i/thetadot_j
     "kennedy": {"4/1": ["P13", "P14", "P34"], ...},         # the line each ratio is read on
     "modes": {"minus": MODE, "plus": MODE}}

    MODE = {"theta": [[t1, t2, t3, t4], ...],            # per sample; t1 as sampled
            "segments": [[first, last], ...],            # sample index ranges, one per range
            "P12": [[x, y], ...], "P23": [[x, y], ...],  # the moving R-pairs
            "P13": [[x, y] | null, ...], "P24": [...],   # secondary centres, null at infinity
            "axis": [[l0, l1, l2] | null, ...],          # collineation axis l0 x + l1 y + l2 = 0
            "ratio": {"4/1": [r | "inf" | "-inf" | "nan", ...], ...},
            "marks": [{"index": k, "kind": "ratio-min" | "ratio-max" | "unit-ratio",
                       "theta1": t}, ...]}

P14 = (0, 0) and P34 = (a4, 0) are fixed, so the six instant centres are P14, P34, P12, P23
(the R-pairs) and P13, P24. Samples are uniform in theta1 over each range, with the extreme
and unit-ratio poses of [`fourbar.extrema.extrema`][fourbar.extrema.extrema] inserted exactly (so
the explorer can jump to them). Ratios follow
[`fourbar.analyze`][fourbar.kinematics.state.analyze]'s contract: ``"inf"``/``"-inf"`` where the
denominator rate vanishes, ``"nan"`` where both do.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from fourbar import MODES, Linkage, OutOfRangeError, analyze
from fourbar.errors import FourbarError
from fourbar.extrema import extrema
from fourbar.kinematics import KENNEDY_LINES

FORMAT = "fourbar-explorer/1"
RATIOS = ((4, 1), (3, 2), (1, 2), (4, 2), (3, 1), (4, 3))
DIGITS = {"angle": 6, "xy": 4, "line": 6, "ratio": 7}
"""Decimals kept in the JSON: angles, coordinates, line coefficients, ratios."""


def _key(i: int, j: int) -> str:
    return f"{i}/{j}"


def _ranges(linkage: Linkage) -> tuple[list[tuple[float, float]], bool]:
    rom = linkage.range_of_motion(1)
    if rom is None:
        return [(-180.0, 180.0)], True
    return [(float(lo), float(hi)) for lo, hi in rom], False


def _samples(ranges, n: int, extra: list[float]) -> tuple[list[np.ndarray], list[int]]:
    """Uniform theta1 samples per range (n in all, split by width) with ``extra`` angles
    inserted; returns the sample arrays and, per extra angle, its range number (or -1)."""
    widths = [hi - lo for lo, hi in ranges]
    total = sum(widths)
    out = []
    for lo, hi in ranges:
        k = max(2, round(n * (hi - lo) / total))
        out.append(np.linspace(lo, hi, k))
    where = []
    for t in extra:
        placed = -1
        for r, (lo, hi) in enumerate(ranges):
            for tt in (t, t + 360.0, t - 360.0):
                if lo < tt < hi:
                    out[r] = np.unique(np.append(out[r], tt))
                    placed = r
                    break
            if placed >= 0:
                break
        where.append(placed)
    return out, where


def _ratio_value(r: float):
    """A ratio with analyze's contract for vanishing denominators, as JSON text-safe data."""
    if math.isnan(r):
        return "nan"
    if math.isinf(r):
        return "inf" if r > 0 else "-inf"
    return round(r, DIGITS["ratio"]) + 0.0


def _point(p) -> list | None:
    return None if p is None else [round(p[0], DIGITS["xy"]) + 0.0, round(p[1], DIGITS["xy"]) + 0.0]


def _axis(ax: dict | None) -> list | None:
    """The collineation axis as l0 x + l1 y + l2 = 0 (unit normal, l0 > 0 or l0 = 0 <= l1)."""
    if ax is None:
        return None
    (px, py), (dx, dy) = ax["point"], ax["direction"]
    l0, l1 = dy, -dx
    s = 1.0 if (l0 > 0 or (l0 == 0 and l1 >= 0)) else -1.0
    return [round(s * v, DIGITS["line"]) + 0.0 for v in (l0, l1, -(l0 * px + l1 * py))]


def _state(linkage: Linkage, t: float, mode: str, span: float):
    """analyze at theta1 = t; an end of a rocker's range that rounding puts a hair outside the
    range is pulled in by 1e-9 of the range."""
    try:
        return analyze(linkage, t, 1, mode)
    except OutOfRangeError:
        for nudge in (1e-9 * span, -1e-9 * span):
            try:
                return analyze(linkage, t + nudge, 1, mode)
            except OutOfRangeError:
                continue
        raise


def _mode(linkage: Linkage, mode: str, ranges, n: int, marks: list[dict]) -> dict:
    samples, where = _samples(ranges, n, [mk["theta1"] for mk in marks])
    segments, start, rows = [], 0, []
    for t in samples:
        span = float(t.max() - t.min()) or 1.0
        rows += [(float(x), _state(linkage, float(x), mode, span)) for x in t]
        segments.append([start, start + len(t) - 1])
        start += len(t)
    out = {
        "theta": [[round(t1, DIGITS["angle"]) + 0.0]
                  + [round(st.theta[i], DIGITS["angle"]) + 0.0 for i in (2, 3, 4)]
                  for t1, st in rows],
        "segments": segments,
        **{name: [_point(st.icv[name]) for _, st in rows] for name in ("P12", "P23", "P13", "P24")},
        "axis": [_axis(st.collineation) for _, st in rows],
        "ratio": {_key(i, j): [_ratio_value(st.ratios[(i, j)]) for _, st in rows]
                  for i, j in RATIOS},
    }
    t1 = np.array([r[0] for r in rows])
    placed = []
    for mk, r in zip(marks, where, strict=True):
        if r < 0:
            continue
        lo, hi = segments[r]
        seg = t1[lo : hi + 1]
        k = lo + int(np.argmin(np.abs(np.mod(seg - mk["theta1"] + 180.0, 360.0) - 180.0)))
        placed.append({"index": k, "kind": mk["kind"], "theta1": round(float(t1[k]), 6)})
    out["marks"] = sorted(placed, key=lambda d: d["index"])
    return out


def _view(linkage: Linkage, modes: dict) -> list[float]:
    pts = [(0.0, 0.0), (linkage.a4, 0.0)]
    for md in modes.values():
        pts += [tuple(p) for p in md["P12"] + md["P23"] if p is not None]
    xy = np.array(pts)
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    pad = 0.12 * float(max(hi - lo))
    return [round(float(v), 3) for v in (lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad)]


def data(linkage: Linkage, n: int = 721) -> dict:
    """The explorer's data for a linkage: ``n`` samples of theta1 over its range of motion
    (per mode; plus the extreme-ratio, unit-ratio poses inserted), in the format of this
    module's docstring.

    Examples
    --------
    >>> d = data(Linkage(5, 6, 8, 2), n=9)
    >>> d["format"], d["full_turn"], d["modes"]["minus"]["theta"][0][0]
    ('fourbar-explorer/1', True, -180.0)
    """
    if not isinstance(n, int) or n < 2:
        raise FourbarError(f"n must be an integer >= 2, got {n!r}")
    ranges, full = _ranges(linkage)
    ex = extrema(linkage)
    modes = {}
    for mode in MODES:
        em = next(e for e in ex["modes"] if e["mode"] == mode)
        marks = [{"theta1": e["theta1"], "kind": f"ratio-{e['kind']}"}
                 for e in em["ratio_extrema"]]
        marks += [{"theta1": u["theta1"], "kind": "unit-ratio"} for u in em["unit_ratio"]]
        modes[mode] = _mode(linkage, mode, ranges, n, marks)
    return {
        "format": FORMAT,
        "linkage": list(linkage.a),
        "grashof": linkage.grashof,
        "full_turn": full,
        "ranges": [[round(lo, 6), round(hi, 6)] for lo, hi in ranges],
        "view": _view(linkage, modes),
        "ratios": [_key(i, j) for i, j in RATIOS],
        "kennedy": {_key(*r): list(names) for names, r in KENNEDY_LINES.values()},
        "modes": modes,
    }


def to_json(d: dict) -> str:
    """Compact, deterministic JSON text (no NaN literals: they are strings in the data)."""
    return json.dumps(d, separators=(",", ":"), allow_nan=False, ensure_ascii=True)


def write(linkage: Linkage, path: str | Path, n: int = 721) -> Path:
    """Write the explorer's JSON for ``linkage`` to ``path`` (unchanged bytes are not
    rewritten). Returns the path."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    text = to_json(data(linkage, n)).encode("ascii")
    if not p.exists() or p.read_bytes() != text:
        tmp = p.with_name(p.name + ".tmp")
        tmp.write_bytes(text)
        tmp.replace(p)
    return p
