"""Named values of lecture 02 (lectures/02-algebraic-io-equations.md); the contract is in
``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

Naming: ``5682`` is a = (5, 6, 8, 2), ``713816`` is (7, 13, 8, 16); ``factor_a1_5682`` is the
factor A1 of Eq. (5)'s coefficients, ``coef_a_5682`` the product A = A1 A2; ``_at_45`` is
Table I's pose (theta1 = 45 deg, mode "minus").
"""

from __future__ import annotations

import functools
import math
from typing import Any

from fourbar import Linkage, analyze, solve

IO_TABLE = {
    5: ((1, 4), ("A1", "A2"), ("B1", "B2"), ("C1", "C2"), (-1, 1, 3), ("D1", "D2")),
    6: ((1, 2), ("A1", "B1"), ("A2", "B2"), ("C1", "D2"), (1, 2, 4), ("C2", "D1")),
    7: ((1, 3), ("A2", "B1"), ("A1", "B2"), ("C1", "D1"), (0, 1, 1), ("C2", "D2")),
    8: ((2, 3), ("B1", "C1"), ("A1", "D2"), ("A2", "D1"), (-1, 1, 3), ("B2", "C2")),
    9: ((2, 4), ("A1", "C1"), ("B1", "D2"), ("A2", "C2"), (0, 1, 1), ("B2", "D1")),
    10: ((3, 4), ("A2", "C1"), ("B1", "D1"), ("A1", "C2"), (-1, 2, 4), ("B2", "D2")),
}
"""The six IO equations as the page's table prints them: (i, j) -> (P, Q, R, (sign, p, q), T),
each of P, Q, R, T a product of two factor names, the cross term sign * 8 a_p a_q."""
BOUND_EXPONENT = -12
"""The residual bound the page prints, as a power of ten of the largest term."""


def io_terms(lk: Linkage, eq: int, v: dict[int, float]) -> list[float]:
    """The five terms P v_i^2 v_j^2, Q v_i^2, R v_j^2, S v_i v_j, T of IO equation ``eq``
    (Eqs. 5-10) at the half-angle parameters ``v`` (keyed by joint)."""
    (i, j), p, q, r, (sign, ip, iq), t = IO_TABLE[eq]
    c, a = lk.coefficients, lk.a
    vi, vj = v[i], v[j]
    cross = sign * 8 * a[ip - 1] * a[iq - 1] * vi * vj if sign else 0.0
    return [c[p[0]] * c[p[1]] * vi**2 * vj**2, c[q[0]] * c[q[1]] * vi**2,
            c[r[0]] * c[r[1]] * vj**2, cross, c[t[0]] * c[t[1]]]


def checked_exponent(terms: list[float], exponent: int = BOUND_EXPONENT) -> int:
    """``exponent``, after checking |sum(terms)| < 10**exponent * max|term| / 2.

    The page prints "residual / largest term < 10^exponent"; a failing bound raises, so the
    build stops instead of printing a false claim.
    """
    largest = max(abs(x) for x in terms)
    if not abs(sum(terms)) < 0.5 * 10.0**exponent * largest:
        raise ValueError(f"IO residual {sum(terms)!r} not below 10^{exponent} of {largest!r}")
    return exponent


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    out: dict[str, Any] = {"tan_pi_half_e16": math.tan(math.pi / 2) / 1e16}
    out.update(_table_i_pose())
    out.update(_parameters())
    out.update(_through_180())
    out.update(_exercise_2_3_and_2_4())
    out.update(_triple_rocker())
    out.update(_io_curve_ranges())
    return out


def _factors(lk: Linkage, tag: str) -> dict[str, float]:
    c = lk.coefficients
    out = {f"factor_{n.lower()}_{tag}": c[n] for n in
           ("A1", "A2", "B1", "B2", "C1", "C2", "D1", "D2")}
    out.update({f"coef_{n.lower()}_{tag}": c[n] for n in "ABCD"})
    out[f"eight_a1a3_{tag}"] = 8 * lk.a1 * lk.a3
    return out


def _table_i_pose() -> dict[str, Any]:
    """Section 2.5: all six equations at Table I's pose."""
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 45.0)
    out: dict[str, Any] = {f"v{i}_at_45": st.v[i] for i in range(1, 5)}
    out.update(_factors(lk, "5682"))
    t5 = io_terms(lk, 5, st.v)
    for name, x in zip(("a", "b", "c", "cross", "d"), t5, strict=True):
        out[f"eq5_term_{name}_at_45"] = x
    out["eq5_residual_at_45"] = sum(t5)
    for eq in IO_TABLE:
        terms = io_terms(lk, eq, st.v)
        out[f"eq{eq}_largest_at_45"] = max(abs(x) for x in terms)
        out[f"eq{eq}_bound_exp_at_45"] = checked_exponent(terms)
    return out


def _parameters() -> dict[str, Any]:
    """Exercise 2.1: half-angle parameters of 90, 180 and 270 deg, and the inverse."""
    lk = Linkage(5, 6, 8, 2)
    r = math.sqrt(2) - 1
    return {
        "v_at_90": float(solve(lk, 90.0).v[0]), "v_at_180": float(solve(lk, 180.0).v[0]),
        "v_at_270": float(solve(lk, 270.0).v[0]),
        "tan_45": math.tan(math.radians(90.0) / 2), "tan_pi_half": math.tan(math.pi / 2),
        "tan_135": math.tan(math.radians(270.0) / 2),
        "tan_minus_45": math.tan(math.radians(-90.0) / 2),
        "theta_of_sqrt2_minus_1": math.degrees(2 * math.atan2(r, 1)), "sqrt2_minus_1": r,
        "cos_from_sqrt2_minus_1": (1 - r**2) / (1 + r**2),
        "sin_from_sqrt2_minus_1": 2 * r / (1 + r**2),
    }


def _through_180() -> dict[str, Any]:
    """Exercise 2.2: at theta1 = 180 deg Eq. (5) reduces to A v4^2 + B = 0."""
    lk = Linkage(5, 6, 8, 2)
    c = lk.coefficients
    v4_sq = -c["B"] / c["A"]
    theta4 = math.degrees(2 * math.atan2(math.sqrt(v4_sq), 1))
    a1, _, a3, a4 = lk.a
    p23 = (a4 + a3 * math.cos(math.radians(theta4)), a3 * math.sin(math.radians(theta4)))
    st = analyze(lk, 180.0)
    return {
        "v4_squared_at_180": v4_sq, "v4_root_at_180": math.sqrt(v4_sq),
        "theta4_at_180": st.theta[4],
        "theta4_plus_at_180": analyze(lk, 180.0, mode="plus").theta[4],
        "theta4_root_at_180": theta4, "theta4_root_plus_at_180": 360 - theta4,
        "p23_x_at_180": p23[0], "p23_y_at_180": p23[1],
        # (P23 - P12) x (P34 - P12) with P12 = (-a1, 0), P34 = (a4, 0): -(a1 + a4) a3 sin(theta4)
        "double_area_at_180": -(a1 + a4) * p23[1], "mode_at_180": st.mode,
    }


def _exercise_2_3_and_2_4() -> dict[str, Any]:
    """Exercise 2.3 (Eq. 9 from the diagonal P14P23) and 2.4 (the mirror pose)."""
    lk = Linkage(5, 6, 8, 2)
    c = lk.coefficients
    a1, a2, a3, a4 = lk.a
    n = a1**2 + a2**2 - a3**2 - a4**2
    st = analyze(lk, 45.0)
    mirror = solve(lk, -45.0, mode="plus")  # the mirror image of theta1 = 45 deg
    t9 = io_terms(lk, 9, st.v)
    cross = -8 * a1 * a3 * st.v[1] * st.v[4]
    return {
        "coef_a1c1_5682": c["A1"] * c["C1"], "coef_b1d2_5682": c["B1"] * c["D2"],
        "coef_a2c2_5682": c["A2"] * c["C2"], "coef_b2d1_5682": c["B2"] * c["D1"],
        "n_5682": n, "two_a1a2_5682": 2 * a1 * a2, "two_a3a4_5682": 2 * a3 * a4,
        "eq9_p_5682": n - 2 * a1 * a2 + 2 * a3 * a4, "eq9_q_5682": n - 2 * a1 * a2 - 2 * a3 * a4,
        "eq9_r_5682": n + 2 * a1 * a2 + 2 * a3 * a4, "eq9_t_5682": n + 2 * a1 * a2 - 2 * a3 * a4,
        "eq9_term_p_at_45": t9[0], "eq9_term_q_at_45": t9[1], "eq9_term_r_at_45": t9[2],
        "mirror_theta2_at_45": 360 - st.theta[2], "mirror_theta4_at_45": 360 - st.theta[4],
        "theta2_mirror_m45": float(mirror.theta[1]), "theta4_mirror_m45": float(mirror.theta[3]),
        "v4_mirror_m45": float(mirror.v[3]),
        "eq5_cross_flipped_at_45": -cross, "eq5_flip_residual_at_45": -2 * cross,
    }


def _triple_rocker() -> dict[str, Any]:
    """Exercise 2.5: Eq. (5) for the triple-rocker at theta1 = 60 deg, as a quadratic in v4."""
    lk = Linkage(7, 13, 8, 16)
    c = lk.coefficients
    out = _factors(lk, "713816")
    st = analyze(lk, 60.0)
    out["v1_713816_at_60"], out["v4_713816_at_60"] = st.v[1], st.v[4]
    out["theta4_713816_at_60"] = st.theta[4]
    out["theta4_plus_713816_at_60"] = analyze(lk, 60.0, mode="plus").theta[4]
    out["eq5_residual_713816_at_60"] = sum(io_terms(lk, 5, st.v))
    v1 = math.tan(math.radians(30.0))
    qa, qb, qc = c["A"] * v1**2 + c["C"], -8 * lk.a1 * lk.a3 * v1, c["B"] * v1**2 + c["D"]
    disc = qb**2 - 4 * qa * qc
    lo, hi = (-qb - math.sqrt(disc)) / (2 * qa), (-qb + math.sqrt(disc)) / (2 * qa)
    out.update({"tan_30": v1, "quad_a_713816": qa, "quad_b_713816": qb, "quad_c_713816": qc,
                "discriminant_713816": disc, "v4_root_minus_713816": lo,
                "v4_root_plus_713816": hi,
                "theta4_root_minus_713816": math.degrees(2 * math.atan2(lo, 1)),
                "theta4_root_plus_713816": 360 + math.degrees(2 * math.atan2(hi, 1))})
    terms = io_terms(lk, 5, {1: v1, 4: lo})
    for name, x in zip(("a", "b", "c", "cross"), terms, strict=False):
        out[f"eq5_term_{name}_713816"] = x
    out["eq5_bound_exp_713816"] = checked_exponent(terms)
    return out


def _io_curve_ranges() -> dict[str, Any]:
    """Section 2.4: the ranges of theta2 and theta3 of the drag-link over a full turn of the
    input (``Linkage.range_of_motion``), in degrees [0, 360) for each assembly mode: neither
    angle reaches 180 deg, so the v2-v3 curve of Eq. (8) stays finite. The interval of a mode
    is the one holding that mode's pose at theta1 = 45 deg."""
    lk = Linkage(5, 6, 8, 2)
    out: dict[str, Any] = {}
    for mode in ("minus", "plus"):
        at45 = analyze(lk, 45.0, mode=mode).theta
        for j in (2, 3):
            for lo, hi in lk.range_of_motion(j):
                lo360, hi360 = (lo + 360.0, hi + 360.0) if hi < 0 else (lo, hi)
                if lo360 <= at45[j] <= hi360:
                    out[f"theta{j}_{mode}_min"], out[f"theta{j}_{mode}_max"] = lo360, hi360
    return out
