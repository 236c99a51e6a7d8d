"""Named values of lecture 01 (lectures/01-the-planar-4r.md); the contract is in
``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

Naming: a linkage is tagged by its lengths run together (``5682`` is a = (5, 6, 8, 2),
``713816`` is (7, 13, 8, 16)); ``_at_45`` is the pose theta1 = 45 deg, mode "minus", unless the
name says ``plus``.
"""

from __future__ import annotations

import functools
import math
from typing import Any

from fourbar import Linkage, analyze
from fourbar.kinematics import follow_circuit

EXAMPLE = (5.0, 6.0, 8.0, 2.0)
"""The paper's example linkage (a1, a2, a3, a4), the one Tables I, III and IV use."""
GRASHOF_TABLE = {
    "2768": (2, 7, 6, 8), "5682": (5, 6, 8, 2), "6728": (6, 7, 2, 8),
    "6278": (6, 2, 7, 8), "713816": (7, 13, 8, 16), "3564": (3, 5, 6, 4),
}
"""The six linkages of the Grashof table, by tag."""


def grashof_sums(lk: Linkage) -> tuple[float, float]:
    """``(s + l, p + q)``: shortest plus longest link, and the other two (Grashof's criterion)."""
    s_l = min(lk.a) + max(lk.a)
    return s_l, lk.scale - min(lk.a) - max(lk.a)


def freudenstein_steps(lk: Linkage, theta1: float) -> dict[str, float]:
    """Eq. (1) solved for theta4 by hand: alpha cos(theta4) + beta sin(theta4) = gamma.

    Returns alpha, beta, gamma, rho = |(alpha, beta)|, gamma/rho, psi = atan2(beta, alpha) and
    delta = acos(gamma/rho) (degrees), and the two solutions psi - delta and psi + delta.
    """
    k = lk.k
    c1, s1 = math.cos(math.radians(theta1)), math.sin(math.radians(theta1))
    alpha, beta, gamma = c1 - k["k2"], s1, k["k1"] - k["k3"] * c1
    rho = math.sqrt(alpha**2 + beta**2)
    psi = math.degrees(math.atan2(beta, alpha))
    delta = math.degrees(math.acos(gamma / rho))
    return {"alpha": alpha, "beta": beta, "gamma": gamma, "rho": rho,
            "gamma_over_rho": gamma / rho, "psi": psi, "delta": delta,
            "theta4_minus_formula": psi - delta, "theta4_plus_formula": psi + delta}


def _cos_from_v(v: float) -> float:
    """cos(theta) from v = tan(theta/2) (Lecture 2's rational form)."""
    return (1 - v**2) / (1 + v**2)


def _eq1_sides(lk: Linkage, theta1: float, theta4: float) -> tuple[float, float]:
    """Both sides of Eq. (1), k1 + k2 cos(theta4) - k3 cos(theta1) = cos(theta4 - theta1)."""
    k = lk.k
    lhs = k["k1"] + k["k2"] * math.cos(math.radians(theta4)) - k["k3"] * math.cos(
        math.radians(theta1))
    return lhs, math.cos(math.radians(theta4 - theta1))


def _diagonal_cos(d: float, p: float, q: float) -> float:
    """cos of the angle opposite a diagonal d between sides p, q: (d^2 - p^2 - q^2)/(2pq)."""
    return (d**2 - p**2 - q**2) / (2 * p * q)


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process).

    ``example_grashof``: Grashof class of the paper's example (``Linkage.grashof``).
    ``example_grashof_margin``: p + q - (s + l) with s, l the shortest and longest links
    (positive for a Grashof linkage): the sum of all four links less twice s + l.
    """
    out: dict[str, Any] = {}
    lk = Linkage(*EXAMPLE)
    out["example_grashof"] = lk.grashof
    out["example_grashof_margin"] = lk.scale - 2 * (min(lk.a) + max(lk.a))
    out.update(_grashof_table())
    out.update(_ranges())
    out.update(_worked_example())
    out.update(_exercises())
    out.update(_circuit())
    out.update(_special())
    return out


def _grashof_table() -> dict[str, Any]:
    """Section 1.4's table: s + l, p + q and the class of six linkages."""
    out: dict[str, Any] = {}
    for tag, a in GRASHOF_TABLE.items():
        lk = Linkage(*a)
        out[f"sl_{tag}"], out[f"pq_{tag}"] = grashof_sums(lk)
        out[f"grashof_{tag}"] = lk.grashof
    out["s_2768"], out["l_2768"] = min(Linkage(2, 7, 6, 8).a), max(Linkage(2, 7, 6, 8).a)
    return out


def _ranges() -> dict[str, Any]:
    """Ranges of motion of the rockers (Section 1.4.1 and Exercises 1.1, 1.2, 1.5)."""
    out: dict[str, Any] = {}
    tr, rc, cr, dr = (Linkage(7, 13, 8, 16), Linkage(6, 7, 2, 8), Linkage(2, 7, 6, 8),
                      Linkage(6, 2, 7, 8))
    out["cos1_lower_713816"], out["cos1_upper_713816"] = tr.cos_bounds(1)
    out["theta1_limit_713816"] = tr.range_of_motion(1)[0][1]
    out["cos1_lower_6728"], out["cos1_upper_6728"] = rc.cos_bounds(1)
    out["theta1_min_6728"], out["theta1_max_6728"] = rc.range_of_motion(1)[1]
    out["theta1_min_6278"], out["theta1_max_6278"] = dr.range_of_motion(1)[1]
    out["theta4_min_6278"], out["theta4_max_6278"] = dr.range_of_motion(4)[1]
    out["cos4_lower_2768"], out["cos4_upper_2768"] = cr.cos_bounds(4)
    lo4, hi4 = cr.range_of_motion(4)[1]
    out["theta4_min_2768"], out["theta4_max_2768"] = lo4, hi4
    out["swing4_2768"] = hi4 - lo4
    # Exercise 1.2 by hand: the diagonal P14P23 between a2 - a1 and a1 + a2
    a1, a2, a3, a4 = cr.a
    out["d_min_2768"], out["d_max_2768"] = a2 - a1, a1 + a2
    c_min, c_max = _diagonal_cos(a2 - a1, a3, a4), _diagonal_cos(a1 + a2, a3, a4)
    out["cos4_at_d_min_2768"], out["cos4_at_d_max_2768"] = c_min, c_max
    t_at_max, t_at_min = math.degrees(math.acos(c_max)), math.degrees(math.acos(c_min))
    out["theta4_at_d_max_2768"], out["theta4_at_d_min_2768"] = t_at_max, t_at_min
    out["swing4_closed_form_2768"] = t_at_min - t_at_max
    # Exercise 1.5: the diagonal P12P34 of the drag-link, and theta3 at its two ends
    ex = Linkage(*EXAMPLE)
    a1, a2, a3, a4 = ex.a
    out["theta3_min_plus_5682"], out["theta3_max_plus_5682"] = ex.range_of_motion(3)[1]
    out["a2_plus_a3_5682"], out["a2_minus_a3_5682"] = a2 + a3, abs(a2 - a3)
    out["d_min_5682"], out["d_max_5682"] = a1 - a4, a1 + a4
    for end, d in (("min", a1 - a4), ("max", a1 + a4)):
        c3 = _diagonal_cos(d, a2, a3)
        out[f"cos3_at_d_{end}_5682"] = c3
        out[f"theta3_at_d_{end}_5682"] = math.degrees(math.acos(c3))
    out["theta3_plus_at_0"] = analyze(ex, 0.0, mode="plus").theta[3]
    out["theta3_plus_at_180"] = analyze(ex, 180.0, mode="plus").theta[3]
    return out


def _worked_example() -> dict[str, Any]:
    """Section 1.6: the paper's linkage at theta1 = 45 deg, by Freudenstein's route."""
    lk = Linkage(*EXAMPLE)
    out: dict[str, Any] = {f"{n}_5682": k for n, k in lk.k.items()}
    out["cos_45"] = math.cos(math.radians(45.0))
    out.update({f"{n}_45": x for n, x in freudenstein_steps(lk, 45.0).items()})
    st, plus = analyze(lk, 45.0), analyze(lk, 45.0, mode="plus")
    out["theta4_at_45"], out["theta4_plus_at_45"] = st.theta[4], plus.theta[4]
    (out["p23_x_at_45"], out["p23_y_at_45"]) = st.icv["P23"]
    (out["p12_x_at_45"], out["p12_y_at_45"]) = st.icv["P12"]
    phi2 = st.theta[1] + st.theta[2]  # the absolute coupler angle varphi_2
    out["phi2_at_45"] = phi2
    out["theta2_at_45"], out["theta3_at_45"] = st.theta[2], st.theta[3]
    out["angle_sum_at_45"] = st.theta[1] + st.theta[2] + st.theta[3] - st.theta[4]
    out["mode_at_45"] = st.mode
    out["theta2_plus_at_45"], out["theta3_plus_at_45"] = plus.theta[2], plus.theta[3]
    # Exercise 1.4: Eq. (3) at Table I's pose, corrected (k2) and as printed (k1)
    k, t1 = lk.k, st.theta[1]
    a1, a2, a3, a4 = lk.a
    out["k5_numerator_5682"], out["k5_denominator_5682"] = a3**2 - a1**2 - a2**2 - a4**2, \
        2 * a1 * a2
    out["eq3_lhs_at_45"] = math.cos(math.radians(t1 - phi2))
    rest = k["k4"] * math.cos(math.radians(t1)) + k["k5"]
    out["eq3_rhs_at_45"] = k["k2"] * math.cos(math.radians(phi2)) + rest
    out["eq3_printed_rhs_at_45"] = k["k1"] * math.cos(math.radians(phi2)) + rest
    out["eq3_printed_error_at_45"] = (k["k1"] - k["k2"]) * math.cos(math.radians(phi2))
    return out


def _exercises() -> dict[str, Any]:
    """Exercise 1.3: Eq. (23)'s pose of the triple-rocker at theta1 = 60 deg."""
    lk = Linkage(7, 13, 8, 16)
    a1, a2, a3, a4 = lk.a
    out: dict[str, Any] = {f"{n}_713816": lk.k[n] for n in ("k1", "k2", "k3")}
    st = analyze(lk, 60.0)
    out["theta4_713816_at_60"] = st.theta[4]
    out["theta3_713816_at_60"] = st.theta[3]
    out["theta4_plus_713816_at_60"] = analyze(lk, 60.0, mode="plus").theta[4]
    # both sides of Eq. (1) from the half-angle parameters the package returns
    k = lk.k
    out["eq1_lhs_713816_at_60"] = (k["k1"] + k["k2"] * _cos_from_v(st.v[4])
                                   - k["k3"] * _cos_from_v(st.v[1]))
    v1, v4 = st.v[1], st.v[4]
    out["eq1_rhs_713816_at_60"] = ((1 - v4**2) * (1 - v1**2) + 4 * v4 * v1) / (
        (1 + v4**2) * (1 + v1**2))
    out["k1_numerator_713816"] = a1**2 - a2**2 + a3**2 + a4**2
    out["k1_denominator_713816"] = 2 * a1 * a3
    steps = freudenstein_steps(lk, 60.0)
    out.update({f"{n}_713816_at_60": x for n, x in steps.items()})
    lhs, rhs = _eq1_sides(lk, 60.0, steps["theta4_minus_formula"])
    out["eq1_lhs_formula_713816_at_60"], out["eq1_rhs_formula_713816_at_60"] = lhs, rhs
    return out


def _circuit() -> dict[str, Any]:
    """Section 1.3.1: the triple-rocker driven by its output through the input's dead centre."""
    lk = Linkage(7, 13, 8, 16)
    path = follow_circuit(lk, 60.0)
    (lo, hi), = lk.range_of_motion(4)  # the circuit covers the output's whole range
    crossing = path.mode_changes()[0]
    return {
        "circuit_theta1_dead_centre": lk.range_of_motion(1)[0][1],
        "circuit_theta4_min": lo, "circuit_theta4_max": hi,
        "circuit_mode_changes": len(path.mode_changes()),
        "circuit_theta4_at_change": crossing.theta[3],
        "circuit_theta1_at_change": crossing.theta[0],
        "circuit_mode_before": crossing.before, "circuit_mode_after": crossing.after,
        "circuit_theta3_at_change": abs(math.remainder(float(crossing.theta[2]), 360.0)),
        # Exercise 1.6 by hand: the input's dead centre has d = |P12 P34| = a2 + a3
        "a2_plus_a3_713816": lk.a2 + lk.a3,
        "dc_numerator_713816": lk.a1**2 + lk.a4**2 - (lk.a2 + lk.a3) ** 2,
        "two_a1a4_713816": 2 * lk.a1 * lk.a4,
        "circuit_loop_bound_exp": _checked_bound(path.max_loop_residual(), -12),
    }


def _checked_bound(x: float, exponent: int) -> int:
    """``exponent`` after checking 0 <= x < 10**exponent: the page prints the bound, not the
    rounding noise (whose digits depend on the machine), and the build stops if it fails."""
    if not 0.0 <= x < 10.0**exponent:
        raise ValueError(f"{x!r} is not below 10^{exponent}")
    return exponent


def _special() -> dict[str, Any]:
    """Section 1.4's special change-point linkages: what ``extrema`` says of them.

    ``special_<tag>``: the name ``extrema`` gives the lengths (parallelogram, kite, rhombus);
    ``para_branch_ratio``: the constant ratio on the parallelogram's own branch;
    ``para_ratio_extrema``: how many ratio extremes it reports there (none: the ratio is flat);
    ``rhombus_folded_ratio``: the ratio on the rhombus's folded branch (P23 on P14).
    """
    from fourbar.extrema import extrema

    out: dict[str, Any] = {}
    for tag, a in (("2121", (2, 1, 2, 1)), ("1221", (1, 2, 2, 1)), ("1111", (1, 1, 1, 1))):
        out[f"special_{tag}"] = extrema(Linkage(*a)).special
    para = extrema(Linkage(2, 1, 2, 1)).mode("minus")
    (branch,) = [c for c in para.constant_ratio if c.branch == "parallelogram"]
    out["para_branch_ratio"] = branch.ratio
    out["para_branch_from"] = branch.theta1_from
    out["para_branch_to"] = branch.theta1_to
    out["para_ratio_extrema"] = len(para.ratio_extrema)
    rh = extrema(Linkage(1, 1, 1, 1)).mode("minus")
    (folded,) = [c for c in rh.constant_ratio if c.branch == "folded"]
    out["rhombus_folded_ratio"] = folded.ratio
    return out
