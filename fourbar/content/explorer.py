"""The interactive explorer's data: a sampled sweep of theta1 in both assembly modes, shipped as
JSON so that the page's script only draws and interpolates (one implementation of the
kinematics: this package).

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

from fourbar import Linkage
from fourbar.errors import FourbarError
from fourbar.extrema import extrema
from fourbar.kinematics.centres import KENNEDY_LINES, icv_homogeneous
from fourbar.kinematics.position import MODES, angles, mode_sign, to_degrees, wrap360
from fourbar.kinematics.rates import rates
from fourbar.linkage import REL_TOL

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


def _solve(linkage: Linkage, t_deg: np.ndarray, sigma: int) -> np.ndarray:
    """Joint angles in radians; an end of a rocker's range that rounding puts a hair outside
    the range is pulled in by 1e-9 of the range before solving."""
    try:
        return angles(linkage.a, np.radians(t_deg), 1, sigma)
    except FourbarError:
        pass
    t = t_deg.copy()
    span = float(t.max() - t.min()) or 1.0
    t[0] += 1e-9 * span
    t[-1] -= 1e-9 * span
    th = angles(linkage.a, np.radians(t), 1, sigma)
    th[:, 0] = np.radians(t_deg)
    return th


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


def _ratio_values(m: np.ndarray, scale: float) -> dict[str, list]:
    """The six ratios with analyze's contract for vanishing denominators."""
    tol = REL_TOL * scale * scale
    out = {}
    for i, j in RATIOS:
        mi, mj = m[:, i - 1], m[:, j - 1]
        vals = []
        for a, b in zip(mi.tolist(), mj.tolist(), strict=True):
            if abs(b) <= tol:
                if abs(a) <= tol:
                    vals.append("nan")
                else:
                    vals.append("inf" if math.copysign(1.0, a * (b or 1.0)) > 0 else "-inf")
            else:
                vals.append(round(a / b, DIGITS["ratio"]) + 0.0)
        out[_key(i, j)] = vals
    return out


def _points(h: np.ndarray, nd: int) -> list:
    w = h[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        xy = np.round(h[:, :2] / w[:, None], nd) + 0.0
    return [None if wk == 0.0 else p for wk, p in zip(w.tolist(), xy.tolist(), strict=True)]


def _axis(p13: np.ndarray, p24: np.ndarray) -> list:
    ln = np.cross(p13, p24)
    nrm = np.hypot(ln[:, 0], ln[:, 1])
    out = []
    for row, n in zip(ln.tolist(), nrm.tolist(), strict=True):
        if not n > 1e-12 * max(1.0, abs(row[2])):
            out.append(None)
            continue
        s = 1.0 if (row[0] > 0 or (row[0] == 0 and row[1] >= 0)) else -1.0
        out.append([round(s * v / n, DIGITS["line"]) + 0.0 for v in row])
    return out


def _mode(linkage: Linkage, mode: str, ranges, n: int, marks: list[dict]) -> dict:
    sigma = mode_sign(mode)
    samples, where = _samples(ranges, n, [mk["theta1"] for mk in marks])
    thetas, segments, start = [], [], 0
    for t in samples:
        thetas.append(_solve(linkage, t, sigma))
        segments.append([start, start + len(t) - 1])
        start += len(t)
    t1 = np.concatenate(samples)
    # the same degree round trip as fourbar.analyze, so every number is analyze's, bit for bit
    deg = to_degrees(np.concatenate(thetas))
    deg[:, 0] = wrap360(t1)
    th = np.radians(deg)
    hom = icv_homogeneous(linkage.a, th)
    with np.errstate(divide="ignore", invalid="ignore"):  # rates are unused; m is finite
        m = rates(linkage.a, th, 1, 1.0, 0.0)[2]
    deg[:, 0] = t1
    out = {
        "theta": (np.round(deg, DIGITS["angle"]) + 0.0).tolist(),
        "segments": segments,
        "P12": _points(hom["P12"], DIGITS["xy"]),
        "P23": _points(hom["P23"], DIGITS["xy"]),
        "P13": _points(hom["P13"], DIGITS["xy"]),
        "P24": _points(hom["P24"], DIGITS["xy"]),
        "axis": _axis(hom["P13"], hom["P24"]),
        "ratio": _ratio_values(m, linkage.scale),
    }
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
