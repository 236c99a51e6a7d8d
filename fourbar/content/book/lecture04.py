"""Named values of lecture 04 (lectures/04-*.md); the contract is in ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

Naming: ``d_xy_zw`` is the directed distance ``d_{P_{xy}P_{zw}}`` of Table I (the paper's
linkage a = (5, 6, 8, 2) at theta1 = 45 deg, mode "minus"); ``ratio_ij`` is the loop-closure
ratio thetadot_i/thetadot_j there and ``line_ratio_ij`` the same ratio read off an
Aronhold-Kennedy line (Eqs. 21, 24-26). ``eq23_*`` belong to the paper's second example,
a = (7, 13, 8, 16) at 60 deg; ``ex43_*`` to Exercise 4.3 (theta1 = 120 deg).
"""

from __future__ import annotations

import functools
import math
from typing import Any

from fourbar import Linkage, analyze
from fourbar.content.book.lecture05 import ratio_extreme
from fourbar.paper.printed import EQ29, EQ30, TABLE1

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
"""The paper's linkage and the Table I pose."""
TABLE1_THETA1 = 45.0


def _distances(kennedy: dict[str, dict[str, float]]) -> dict[str, float]:
    """Every directed distance of the four Aronhold-Kennedy lines, named ``d_xy_zw``."""
    out = {}
    for line in kennedy.values():
        for pair, d in line.items():  # pair such as "P13P14"
            out[f"d_{pair[1:3]}_{pair[4:6]}"] = d
    return out


def _crossing(st: Any) -> tuple[float, float]:
    """Numerator and denominator of P13 = (Bx Cy - By Cx)/(Cy - By) (Section 4.5)."""
    (bx, by), (cx, cy) = st.icv["P12"], st.icv["P23"]
    return bx * cy - by * cx, cy - by


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    lk = Linkage(*TABLE1_LENGTHS)
    a1, a2, a3, a4 = lk.a
    st = analyze(lk, TABLE1_THETA1)
    d = _distances(st.kennedy)
    p13 = st.icv["P13"][0]
    # the four line ratios (Eqs. 21, 24-26), each from the line's own distances
    line = {
        "line_ratio_41": d["d_13_14"] / d["d_13_34"],
        "line_ratio_12": -d["d_24_12"] / d["d_24_14"],
        "line_ratio_32": -d["d_13_12"] / d["d_13_23"],
        "line_ratio_43": d["d_24_23"] / d["d_24_34"],
    }
    line_ratio_31 = line["line_ratio_32"] / line["line_ratio_12"]
    v = {
        **d,
        **line,
        "p13_x": p13,
        "p12_x": st.icv["P12"][0],
        "p12_y": st.icv["P12"][1],
        "p24_x": st.icv["P24"][0],
        "p24_y": st.icv["P24"][1],
        **{f"ratio_{i}{j}": st.ratios[i, j]
           for i, j in ((4, 1), (1, 2), (3, 2), (3, 1), (4, 2), (4, 3))},
        # Exercise 4.1: the two ratios no line gives, from the other four
        "ratio_31_by_lines": st.ratios[3, 2] / st.ratios[1, 2],
        "ratio_42_by_lines": st.ratios[4, 1] * st.ratios[1, 2],
        "line_ratio_31": line_ratio_31,
        "line_ratio_42_via_1": line["line_ratio_41"] * line["line_ratio_12"],
        "line_ratio_42_via_3": line["line_ratio_43"] * line["line_ratio_32"],
        "loop_sum_41": 1 + 1 / line["line_ratio_12"] + line_ratio_31,
        # Exercise 4.2: omega_{2/1}/omega_{4/1} on the input line
        "input_line_quotient": d["d_24_14"] / d["d_24_12"],
        # the misprinted formulas evaluated at the Table I pose
        "eq24_printed": d["d_24_12"] / (d["d_24_12"] + d["d_12_14"]),
        "eq29_line2_printed": d["d_24_12"] / (d["d_24_12"] + d["d_14_12"]),
        "eq29_line1_printed_value": EQ29[0]["value"],
        "eq29_line2_printed_value": EQ29[1]["value"],
        "eq29_line4_printed_value": EQ29[3]["value"],
        "eq30_ratio_32_printed": EQ30[(3, 2)],
        # Eq. (29)'s d/(d + d') with absolute values, as the paper's text words it: in [0, 1]
        "abs_line_ratio_41": abs(d["d_13_14"]) / (abs(d["d_13_14"]) + abs(d["d_14_34"])),
        "abs_line_ratio_43": abs(d["d_24_23"]) / (abs(d["d_24_23"]) + abs(d["d_23_34"])),
        "eq22_printed": p13 / (p13 + a4),
        "table1_d_13_12_printed": TABLE1["d_P13P12"],
        "eq29_from_printed_table": -TABLE1["d_P13P12"] / (TABLE1["d_P13P12"] + a2),
    }
    for part in (_eq23(), _exercise43(), _exercise44()):
        v.update(part)
    return v


def _eq23() -> dict[str, Any]:
    """The paper's Eq. (23): a = (7, 13, 8, 16) at theta1 = 60 deg, mode "minus"."""
    lk = Linkage(7, 13, 8, 16)
    a4 = lk.a[3]
    st = analyze(lk, 60.0)
    ground = st.kennedy["P13-P14-P34"]
    p13 = st.icv["P13"][0]
    return {
        "eq23_grashof": lk.grashof,
        "eq23_a4": a4,
        "eq23_theta4": st.theta[4],
        "eq23_v1": st.v[1],
        "eq23_v4": st.v[4],
        "eq23_p13_x": p13,
        "eq23_d_13_14": ground["P13P14"],
        "eq23_line_ratio_41": ground["P13P14"] / ground["P13P34"],
        "eq23_ratio_41": st.ratios[4, 1],
        "eq23_eq22_printed": p13 / (p13 + a4),
    }


def _exercise43() -> dict[str, Any]:
    """Exercise 4.3: the same linkage at theta1 = 120 deg, P13 by hand (Section 4.5)."""
    lk = Linkage(*TABLE1_LENGTHS)
    a1, _, a3, a4 = lk.a
    theta1 = 120.0
    st = analyze(lk, theta1)
    num, den = _crossing(st)
    p13 = num / den
    return {
        "ex43_theta1": theta1,
        "ex43_theta4": st.theta[4],
        "ex43_bx": a1 * math.cos(math.radians(theta1)),
        "ex43_by": a1 * math.sin(math.radians(theta1)),
        "ex43_cx": a4 + a3 * math.cos(math.radians(st.theta[4])),
        "ex43_cy": a3 * math.sin(math.radians(st.theta[4])),
        "ex43_p13_num": num,
        "ex43_p13_den": den,
        "ex43_p13_by_hand": p13,
        "ex43_ratio_by_hand": p13 / (p13 - a4),
        "ex43_p13_x": st.icv["P13"][0],
        "ex43_ratio_from_p13": st.icv["P13"][0] / (st.icv["P13"][0] - a4),
        "ex43_ratio_41": st.ratios[4, 1],
    }


def _exercise44() -> dict[str, Any]:
    """Exercise 4.4: why the drag-link has no dead centre and no toggle (Lecture 1's terms)."""
    lk = Linkage(*TABLE1_LENGTHS)
    a1, a2, a3, a4 = (int(x) for x in lk.a)
    lo, hi = ratio_extreme(lk, "minus", "min"), ratio_extreme(lk, "minus", "max")
    return {
        "ex44_p14_p23_min": a3 - a4,
        "ex44_p14_p23_max": a3 + a4,
        "ex44_toggle_sum": a1 + a2,
        "ex44_toggle_difference": abs(a1 - a2),
        "ex44_p12_p34_min": a1 - a4,
        "ex44_p12_p34_max": a1 + a4,
        "ex44_dead_centre_sum": a2 + a3,
        "ex44_dead_centre_difference": abs(a2 - a3),
        "gap_low_p13": lo["P13"],
        "gap_high_p13": hi["P13"],
        "gap_low_theta1": lo["theta1"],
        "gap_high_theta1": hi["theta1"],
        "ratio_min": lo["ratio"],
        "ratio_max": hi["ratio"],
    }
