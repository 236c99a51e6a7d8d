"""Named values of lecture 03 (lectures/03-velocity.md); the contract is in
``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

Naming: ``5682`` is a = (5, 6, 8, 2), ``713816`` is (7, 13, 8, 16); ``_at_45`` is Table I's
pose (theta1 = 45 deg, mode "minus"); ``ratio41`` is theta4-dot / theta1-dot; ``_w10`` means the
input driven at 10 rad/s. The velocity basis is the lecture's m1 = a2 a3 sin(theta3),
n2 = a1 a3 sin(theta4 - theta1), m4 = a1 a2 sin(theta2).
"""

from __future__ import annotations

import functools
import math
from typing import Any

from fourbar import Linkage, analyze


def eq12_brackets(lk: Linkage, v1: float, v4: float) -> tuple[float, float]:
    """The two brackets of Eq. (12): (A v4^2 + B) v1 - 4 a1 a3 v4 and (A v1^2 + C) v4 - 4 a1 a3 v1,
    so that v4-dot / v1-dot = -first / second."""
    c, k = lk.coefficients, 4 * lk.a1 * lk.a3
    return (c["A"] * v4**2 + c["B"]) * v1 - k * v4, (c["A"] * v1**2 + c["C"]) * v4 - k * v1


def eq18_brackets(lk: Linkage, v2: float, v3: float, printed: bool = False) -> tuple[float, float]:
    """The brackets of Eq. (18), v3-dot / v2-dot = -first / second, with the corrected cross
    coefficient 4 a1 a3 (or, ``printed=True``, the paper's misprinted 4 a2 a4)."""
    c = lk.coefficients
    k = 4 * lk.a2 * lk.a4 if printed else 4 * lk.a1 * lk.a3
    return ((c["B1"] * c["C1"] * v3**2 + c["A1"] * c["D2"]) * v2 - k * v3,
            (c["B1"] * c["C1"] * v2**2 + c["A2"] * c["D1"]) * v3 - k * v2)


def basis_m1_n2_m4(lk: Linkage, theta: dict[int, float]) -> tuple[float, float, float]:
    """The lecture's velocity basis (m1, n2, m4): the joint rates are proportional to
    (m1, n2 - m1, m4 - n2, m4)."""
    a1, a2, a3, _ = lk.a
    s = {i: math.sin(math.radians(t)) for i, t in theta.items()}
    return (a2 * a3 * s[3], a1 * a3 * math.sin(math.radians(theta[4] - theta[1])),
            a1 * a2 * s[2])


def _driver_range(theta: float) -> float:
    """A driver angle in (-180, 180] degrees (the notation page's range for driver angles)."""
    return 180.0 - (180.0 - theta) % 360.0


def _to_theta(vdot: float, vi: float, vj: float) -> float:
    """Eq. (14): theta_j-dot / theta_i-dot = (v_j-dot / v_i-dot) (1 + v_i^2) / (1 + v_j^2)."""
    return vdot * (1 + vi**2) / (1 + vj**2)


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    out: dict[str, Any] = {}
    out.update(_table_i())
    out.update(_dead_centre())
    out.update(_triple_rocker())
    out.update(_rates_w10())
    out.update(_rocker_stops())
    return out


def _table_i() -> dict[str, Any]:
    """Sections 3.3-3.5 and Exercises 3.1, 3.5: the ratios at Table I's pose."""
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 45.0)
    v, c = st.v, lk.coefficients
    out: dict[str, Any] = {f"v{i}_at_45": v[i] for i in range(1, 5)}
    out.update({f"coef_{n.lower()}_5682": c[n] for n in "ABC"})
    out["four_a1a3_5682"], out["four_a2a4_5682"] = 4 * lk.a1 * lk.a3, 4 * lk.a2 * lk.a4
    num, den = eq12_brackets(lk, v[1], v[4])
    out["eq12_num_at_45"], out["eq12_den_at_45"] = num, den
    out["vdot41_at_45"] = -num / den
    out["eq15_ratio41_at_45"] = _to_theta(-num / den, v[1], v[4])
    # Eq. (17): opposite joints 1 and 3, no cross term
    v31 = -((c["A2"] * c["B1"] * v[3]**2 + c["A1"] * c["B2"]) * v[1]) / (
        (c["A2"] * c["B1"] * v[1]**2 + c["C1"] * c["D1"]) * v[3])
    out["eq17_ratio31_at_45"] = _to_theta(v31, v[1], v[3])
    for i in (2, 3, 4):
        out[f"omega{i}_at_45"] = st.omega[i]
    for i, j in ((4, 1), (1, 4), (3, 2), (1, 2), (4, 2), (3, 1), (4, 3)):
        out[f"ratio{i}{j}_at_45"] = st.ratios[i, j]
    out["rate_sum_at_45"] = st.omega[1] + st.omega[2] + st.omega[3]
    out["torque_input_100"] = 100 * st.ratios[4, 1]
    out["theta2_at_45"], out["theta3_at_45"] = st.theta[2], st.theta[3]
    s2, s3 = math.sin(math.radians(st.theta[2])), math.sin(math.radians(st.theta[3]))
    out["sin_theta2_at_45"], out["sin_theta3_at_45"] = s2, s3
    loop = lk.a1 * s2 / (lk.a3 * s3)
    out["loop_ratio41_at_45"], out["torque_input_loop_100"] = loop, 100 * loop
    out["ma_loop_at_45"] = 1 / loop
    # Eq. (18), corrected and as printed (Exercise 3.5 and the aside)
    out.update({f"coef_{n.lower()}_5682": c[n[:2]] * c[n[2:]] for n in ("B1C1", "A1D2", "A2D1")})
    for tag, printed in (("", False), ("_printed", True)):
        n18, d18 = eq18_brackets(lk, v[2], v[3], printed)
        out[f"eq18{tag}_num_at_45"], out[f"eq18{tag}_den_at_45"] = n18, d18
        out[f"eq18{tag}_vdot32_at_45"] = -n18 / d18
        out[f"eq18{tag}_ratio32_at_45"] = _to_theta(-n18 / d18, v[2], v[3])
    out["eq14_factor_23_at_45"] = (1 + v[2]**2) / (1 + v[3]**2)
    m1, n2, m4 = basis_m1_n2_m4(lk, st.theta)
    out["m1_at_45"], out["n2_at_45"], out["m4_at_45"] = m1, n2, m4
    out["loop_ratio32_at_45"] = (m4 - n2) / (n2 - m1)
    out.update(_eq30_source(st))
    return out


def _eq30_source(st: Any) -> dict[str, Any]:
    """Where Eq. (30)'s printed -1.2595 comes from: Eq. (29)'s instant-centre formula
    theta3-dot / theta2-dot = -d / (d + d_P12P23), d = d_P13P12, evaluated with Table I's printed
    distance (the paper's numbers as transcribed) and with the true one."""
    from fourbar.paper.printed import EQ30, TABLE1

    line = st.kennedy["P13-P12-P23"]
    d_true, d_printed, d_12_23 = line["P13P12"], TABLE1["d_P13P12"], line["P12P23"]
    return {
        "table1_d13_12_printed": d_printed, "d13_12_at_45": d_true,
        "eq29_ratio32_printed_distance": -d_printed / (d_printed + d_12_23),
        "eq29_ratio32_true_distance": -d_true / (d_true + d_12_23),
        "eq30_ratio32_printed": float(EQ30[3, 2]),
    }


def _dead_centre() -> dict[str, Any]:
    """Section 3.4: the triple-rocker at the end of its input range."""
    lk = Linkage(7, 13, 8, 16)
    end = lk.range_of_motion(1)[0][1]
    st = analyze(lk, end)
    return {"theta1_limit_713816": end, "dead_centre_flag_713816": st.flags[0],
            "theta3_dead_centre_713816": st.theta[3],
            "abs_ratio41_dead_centre_713816": abs(st.ratios[4, 1])}


def _triple_rocker() -> dict[str, Any]:
    """Exercise 3.2: Eq. (23)'s pose, by loop closure and by Eqs. (12) and (15)."""
    lk = Linkage(7, 13, 8, 16)
    st = analyze(lk, 60.0)
    c = lk.coefficients
    out: dict[str, Any] = {
        "theta2_713816_at_60": st.theta[2], "theta3_713816_at_60": st.theta[3],
        "ratio41_713816_at_60": st.ratios[4, 1], "ratio14_713816_at_60": st.ratios[1, 4],
        "v1_713816_at_60": st.v[1], "v4_713816_at_60": st.v[4],
        "four_a1a3_713816": 4 * lk.a1 * lk.a3,
    }
    out.update({f"coef_{n.lower()}_713816": c[n] for n in "ABC"})
    s2, s3 = math.sin(math.radians(st.theta[2])), math.sin(math.radians(st.theta[3]))
    out["sin_theta2_713816_at_60"], out["sin_theta3_713816_at_60"] = s2, s3
    loop = lk.a1 * s2 / (lk.a3 * s3)
    out["loop_ratio41_713816_at_60"], out["ma_loop_713816_at_60"] = loop, 1 / loop
    num, den = eq12_brackets(lk, st.v[1], st.v[4])
    out["eq12_num_713816_at_60"], out["eq12_den_713816_at_60"] = num, den
    out["vdot41_713816_at_60"] = -num / den
    out["eq15_ratio41_713816_at_60"] = _to_theta(-num / den, st.v[1], st.v[4])
    return out


def _rates_w10() -> dict[str, Any]:
    """Exercise 3.3: absolute angular velocities at Table I's pose, input at 10 rad/s."""
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 45.0, omega=10.0)
    m1, n2, m4 = basis_m1_n2_m4(lk, st.theta)
    w2, w3 = 10 * (n2 - m1) / m1, 10 * (m4 - n2) / m1
    return {
        "coupler_rate_at_45_w10": st.omega[1] + st.omega[2], "omega2_at_45_w10": st.omega[2],
        "omega4_at_45_w10": st.omega[4], "rate_scale_w10": 10 / m1,
        "omega2_basis_w10": w2, "omega3_basis_w10": w3, "omega4_basis_w10": 10 * m4 / m1,
        "coupler_rate_basis_w10": 10 * n2 / m1, "rate_sum_basis_w10": 10 + w2 + w3,
    }


def _rocker_stops() -> dict[str, Any]:
    """Exercise 3.4: where the rocker of the crank-rocker (2, 7, 6, 8) stops."""
    lk = Linkage(2, 7, 6, 8)
    a1, a2, a3, a4 = lk.a
    lo, hi = lk.range_of_motion(4)[1]
    out: dict[str, Any] = {
        "theta4_min_2768": lo, "theta4_max_2768": hi, "swing4_2768": hi - lo,
        "theta1_at_theta4_min_2768": analyze(lk, lo, driver=4).theta[1],
        "theta1_at_theta4_max_2768": _driver_range(analyze(lk, hi, driver=4).theta[1]),
        "e_stretched_2768": a1 + a2, "e_folded_2768": a2 - a1,
    }
    th1 = {}
    for name, e in (("stretched", a1 + a2), ("folded", a2 - a1)):
        c4 = (e**2 - a3**2 - a4**2) / (2 * a3 * a4)
        t4 = math.degrees(math.acos(c4))
        x, y = a4 + a3 * math.cos(math.radians(t4)), a3 * math.sin(math.radians(t4))
        # stretched: the crank points at P23; folded: away from it (a half turn back, so that
        # the driver angle stays in (-180, 180], the book's range for driver angles)
        th1[name] = math.degrees(math.atan2(y, x)) - (180 if name == "folded" else 0)
        out.update({f"cos4_{name}_2768": c4, f"theta4_{name}_2768": t4,
                    f"p23_x_{name}_2768": x, f"p23_y_{name}_2768": y,
                    f"theta1_{name}_2768": th1[name]})
    out["swing4_closed_form_2768"] = out["theta4_folded_2768"] - out["theta4_stretched_2768"]
    forward = (th1["folded"] - th1["stretched"]) % 360.0  # counter-clockwise, stretched -> folded
    out["crank_turn_forward_2768"] = forward
    out["crank_turn_return_2768"] = 360 - forward
    return out
