"""The paper's Tables I-IV as cells: (label, computed, printed), laid out as the paper prints them.

Each builder returns a ``Table``: a caption and rows of ``Cell`` s. A cell carries the TeX label,
the value ``fourbar`` computes, and the text the paper prints (from ``fourbar.paper.printed``,
looked up by the cell's key, e.g. ``TABLES[1]["d_P13P12"]``). ``render.table_html`` compares the
two at the printed precision and marks every cell where the paper prints something else.

Printed keys per table:

* 1: ``a1 a2 a3 a4 theta1 theta2 theta3 theta4 d_P13P14 d_P13P12 d_P24P12 d_P24P23``
* 2: ``condition1 condition2`` (TeX; see ``providers.table2_conditions``)
* 3: ``theta1_crit1..4 P13_1..4 ratio41_1..4``
* 4: ``theta1_crit1 theta1_crit2 omega4_crit1 omega4_crit2 alpha4_max1 alpha4_max2``
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from . import providers
from .errors import SiteError

#: The paper's example linkage (Tables I, III, IV) and configuration (Table I).
EXAMPLE = (5.0, 6.0, 8.0, 2.0)
EXAMPLE_THETA1 = 45.0
EXAMPLE_OMEGA1 = 10.0
#: The assembly mode of the paper's examples (sin theta3 < 0 at Table I's configuration).
EXAMPLE_MODE = "minus"


@dataclass(frozen=True)
class Cell:
    """One labelled entry. ``kind``: "number", "angle" (degrees, compared mod 360) or "tex"."""

    key: str
    label: str
    computed: float | str | None
    printed: str | None
    unit: str = ""
    kind: str = "number"
    agrees: bool | None = None  # only for kind "tex": decided by the symbolic side


@dataclass(frozen=True)
class Table:
    number: int
    caption: str
    rows: list[list[Cell]]
    separator: str = ""  # a column printed between label and value (Table IV prints "=")
    notes: list[str] = field(default_factory=list)


def directed_distance(x: Sequence[float] | None, y: Sequence[float] | None) -> float:
    """d_XY: the signed coordinate of Y minus that of X along their Aronhold-Kennedy line.

    The line is directed so that its direction has a positive x-component (positive y if the
    line is vertical), the convention that reproduces the signs of the paper's Table I.
    Infinite if either centre is at infinity.
    """
    if x is None or y is None:
        return math.inf
    dx, dy = y[0] - x[0], y[1] - x[1]
    length = math.hypot(dx, dy)
    scale = max(1.0, abs(x[0]), abs(x[1]), abs(y[0]), abs(y[1]))
    if abs(dx) > 1e-12 * scale:
        return math.copysign(length, dx)
    return math.copysign(length, dy)


def _cell(printed: dict[str, str], key: str, label: str, computed: Any, **kw: Any) -> Cell:
    return Cell(key, label, computed, printed.get(key), **kw)


def table_1() -> Table:
    p = providers.printed_table(1)
    lk = providers.core("Linkage")(*EXAMPLE)
    st = providers.core("analyze")(lk, EXAMPLE_THETA1, mode=EXAMPLE_MODE)
    a, th, icv = lk.a, st.theta, st.icv

    def d(x: str, y: str) -> Cell:
        sub = f"d_{{P_{{{x[1:]}}}P_{{{y[1:]}}}}}"
        return _cell(p, f"d_{x}{y}", sub, directed_distance(icv[x], icv[y]))

    def ang(i: int) -> Cell:
        return _cell(p, f"theta{i}", f"\\theta_{i}", th[i], unit="°", kind="angle")

    def link(i: int) -> Cell:
        return _cell(p, f"a{i}", f"a_{i}", a[i - 1])

    rows = [
        [link(1), d("P13", "P14")], [link(2), d("P13", "P12")],
        [link(3), d("P24", "P12")], [link(4), d("P24", "P23")],
        [ang(1), ang(3)], [ang(2), ang(4)],
    ]
    return Table(1, "Configuration parameters of a closed 4R chain.", rows)


def table_2() -> Table:
    p = providers.printed_table(2)
    rows = []
    for i, (label, derived, printed_tex, agrees) in enumerate(providers.table2_conditions(), 1):
        key = f"condition{i}"
        rows.append([Cell(key, label, derived, p.get(key, printed_tex), kind="tex", agrees=agrees)])
    return Table(2, "Conditions for the coupler being parallel to the x0-axis.", rows)


def _nearest(candidates: list[dict[str, Any]], printed_deg: str | None, used: set[int]) -> int:
    """Index of the unused candidate whose theta1 is nearest the printed angle (mod 360).

    This only puts the computed rows in the paper's row order; the printed angle never
    changes a computed value."""
    free = [i for i in range(len(candidates)) if i not in used]
    if not free:
        raise SiteError("fourbar.extrema returned fewer configurations than the paper lists")
    if printed_deg is None:
        return free[0]
    target = _parse_number(printed_deg)
    return min(free, key=lambda i: abs(_wrap180(candidates[i]["theta1"] - target)))


def _in_mode(ext: dict[str, Any], key: str) -> list[dict[str, Any]]:
    """The entries ``key`` of the paper's assembly mode, by input angle."""
    for m in ext["modes"]:
        if m["mode"] == EXAMPLE_MODE:
            return sorted(m.get(key, []), key=lambda it: it["theta1"])
    raise SiteError(f"fourbar.extrema returned no mode {EXAMPLE_MODE!r}")


def table_3() -> Table:
    p = providers.printed_table(3)
    lk = providers.core("Linkage")(*EXAMPLE)
    ext = providers.extrema(lk, omega1=EXAMPLE_OMEGA1)
    finite, unit = _in_mode(ext, "ratio_extrema"), _in_mode(ext, "unit_ratio")
    rows, used_f, used_u = [], set(), set()
    for j in (1, 2, 3, 4):
        key = f"theta1_crit{j}"
        if j <= 2:
            i = _nearest(finite, p.get(key), used_f)
            used_f.add(i)
            item = finite[i]
            p13 = math.inf if item.get("P13") is None else item["P13"]
            ratio = item["ratio"]
        else:
            i = _nearest(unit, p.get(key), used_u)
            used_u.add(i)
            item, p13, ratio = unit[i], math.inf, 1.0
        rows.append([
            _cell(p, key, f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}", item["theta1"],
                  unit="°", kind="angle"),
            _cell(p, f"P13_{j}", f"P_{{13_{j}}}", p13),
            _cell(p, f"ratio41_{j}", f"\\left(\\dot\\theta_4/\\dot\\theta_1\\right)_{j}", ratio),
        ])
    return Table(3, "Results for the extrema example.", rows)


def table_4() -> Table:
    p = providers.printed_table(4)
    lk = providers.core("Linkage")(*EXAMPLE)
    ext = providers.extrema(lk, omega1=EXAMPLE_OMEGA1)
    cands, used = _in_mode(ext, "alpha4_extrema"), set()
    cols = []
    for j in (1, 2):
        i = _nearest(cands, p.get(f"theta1_crit{j}"), used)
        used.add(i)
        cols.append(cands[i])
    rows = [
        [_cell(p, f"theta1_crit{j}", f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}", c["theta1"],
               unit="°", kind="angle") for j, c in zip((1, 2), cols, strict=True)],
        [_cell(p, f"omega4_crit{j}", f"\\dot\\theta_{{4_{{\\mathrm{{crit}}_{j}}}}}", c["omega4"],
               unit="rad/s") for j, c in zip((1, 2), cols, strict=True)],
        [_cell(p, f"alpha4_max{j}", f"\\ddot\\theta_{{4_{{\\max_{j}}}}}", c["alpha4"],
               unit="rad/s²") for j, c in zip((1, 2), cols, strict=True)],
    ]
    caption = f"Maximum output angular acceleration for θ̇₁ = {EXAMPLE_OMEGA1:g} rad/s."
    return Table(4, caption, rows)


BUILDERS: dict[int, Callable[[], Table]] = {1: table_1, 2: table_2, 3: table_3, 4: table_4}


def build(number: int) -> Table:
    try:
        builder = BUILDERS[number]
    except KeyError:
        raise SiteError(f"there is no Table {number} (tables: 1-4)") from None
    return builder()


def _wrap180(deg: float) -> float:
    """An angle in (-180, 180]."""
    w = math.fmod(deg, 360.0)
    if w > 180.0:
        w -= 360.0
    elif w <= -180.0:
        w += 360.0
    return w


def _parse_number(text: str) -> float:
    t = text.strip().replace("−", "-").replace("°", "").split()[0]
    if t in ("∞", "inf", "+∞"):
        return math.inf
    if t in ("-∞", "-inf"):
        return -math.inf
    return float(t)


def decimals(text: str) -> int:
    t = text.strip().replace("°", "").split()[0]
    return len(t.split(".")[1]) if "." in t else 0
