"""Named values of lecture 06 (lectures/06-*.md); the contract is in ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

``*_45`` belong to the Table I pose (a = (5, 6, 8, 2), theta1 = 45 deg, mode "minus") at
thetadot1 = 10 rad/s; ``alpha4_min``/``alpha4_max`` are Table IV's extremes in mode "minus"
(picked by mode and kind, never by list position); ``*_20`` the same at 20 rad/s.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import sympy as sp

from fourbar import Linkage, analyze
from fourbar.content.book.lecture05 import alpha4_extreme, ratio_extreme
from fourbar.paper.printed import TABLE4

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
OMEGA1 = 10.0
ALPHA1 = 5.0
"""Exercise 6.1's input acceleration (rad/s^2)."""


def vdot(omega: float, v: float) -> float:
    """Eq. (13): vdot = thetadot (1 + v^2) / 2."""
    return omega * (1 + v**2) / 2


def vddot(alpha: float, omega: float, v: float) -> float:
    """Eq. (41) solved for vddot: vddot = thetaddot (1 + v^2)/2 + thetadot^2 v (1 + v^2)/2."""
    return alpha * (1 + v**2) / 2 + omega**2 * v * (1 + v**2) / 2


def template_residual(pqrs: tuple[float, float, float, float], v: tuple[float, float],
                      vd: tuple[float, float], vdd: tuple[float, float]) -> float:
    """Left side of Section 6.3's template (the halved second derivative of an IO equation
    P vi^2 vj^2 + Q vi^2 + R vj^2 + S vi vj + T = 0) at one state; zero on the motion."""
    p, q, r, s = pqrs
    (vi, vj), (di, dj), (ddi, ddj) = v, vd, vdd
    return ((p * vi * vj**2 + q * vi + s / 2 * vj) * ddi
            + (p * vi**2 * vj + r * vj + s / 2 * vi) * ddj
            + (p * vj**2 + q) * di**2 + (p * vi**2 + r) * dj**2
            + (4 * p * vi * vj + s) * di * dj)


@functools.cache
def jerk_clearing_power() -> int:
    """The power of F_4 that clears every denominator of d^3f/dtheta1^3 (Section 6.5), found by
    sympy.

    With theta4 = f(theta1) on F(theta1, theta4) = 0, df/dtheta1 = -F_1/F_4 and d^2f/dtheta1^2
    carries F_4^3 in its denominator; d^3f/dtheta1^3 is then a single fraction whose denominator
    is F_4^5 (not F_4^4)."""
    t1, t4 = sp.symbols("theta1 theta4")
    F = sp.Function("F")(t1, t4)
    fp = -sp.diff(F, t1) / sp.diff(F, t4)

    def total(e: sp.Expr) -> sp.Expr:
        return sp.diff(e, t1) + sp.diff(e, t4) * fp

    f3 = sp.together(total(total(fp)))
    den = sp.factor(sp.denom(f3))
    f4 = sp.diff(F, t4)
    power = sp.degree(den.subs(f4, sp.Symbol("F4")), sp.Symbol("F4"))
    return int(power)


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    lk = Linkage(*TABLE1_LENGTHS)
    a1, a2, a3, a4 = lk.a
    st = analyze(lk, 45.0, omega=OMEGA1)
    v1, v3, v4 = st.v[1], st.v[3], st.v[4]
    lo, hi = alpha4_extreme(lk, "minus", "min"), alpha4_extreme(lk, "minus", "max")
    plo, phi = alpha4_extreme(lk, "plus", "min"), alpha4_extreme(lk, "plus", "max")
    lo20 = alpha4_extreme(lk, "minus", "min", 2 * OMEGA1)
    hi20 = alpha4_extreme(lk, "minus", "max", 2 * OMEGA1)
    rmin, rmax = ratio_extreme(lk, "minus", "min"), ratio_extreme(lk, "minus", "max")
    v: dict[str, Any] = {
        "omega1": OMEGA1,
        # Section 6.4: one pose
        "v1_45": v1,
        "v3_45": v3,
        "v4_45": v4,
        "omega4_45": st.omega[4],
        "vdot1_45": vdot(OMEGA1, v1),
        "vdot3_45": vdot(st.omega[3], v3),
        "vdot4_45": vdot(st.omega[4], v4),
        "vddot1_45": vddot(0.0, OMEGA1, v1),
        "vddot3_45": vddot(st.alpha[3], st.omega[3], v3),
        "vddot4_45": vddot(st.alpha[4], st.omega[4], v4),
        "alpha4_45": st.alpha[4],
        "jerk_clearing_power": jerk_clearing_power(),
        # Table IV in mode "minus", and its mirror in mode "plus"
        "table4_theta1_1_printed": TABLE4["rows"][0]["theta1"],
        "table4_alpha4_1_printed": TABLE4["rows"][0]["thetaddot4"],
        "table4_theta1_2_printed": TABLE4["rows"][1]["theta1"],
        "table4_alpha4_2_printed": TABLE4["rows"][1]["thetaddot4"],
        "alpha4_min": lo["alpha4"],
        "alpha4_min_abs": abs(lo["alpha4"]),
        "alpha4_min_theta1": lo["theta1"],
        "alpha4_min_omega4": lo["omega4"],
        "alpha4_min_omega4_squared": lo["omega4"] ** 2,
        "alpha4_max": hi["alpha4"],
        "alpha4_max_abs": abs(hi["alpha4"]),
        "alpha4_max_theta1": hi["theta1"],
        "alpha4_max_omega4": hi["omega4"],
        "alpha4_max_omega4_squared": hi["omega4"] ** 2,
        "plus_alpha4_min_theta1": plo["theta1"],
        "plus_alpha4_max_theta1": phi["theta1"],
        "top_speed": rmax["ratio"] * OMEGA1,
        "ratio_max_theta1": rmax["theta1"],
        "ratio_min_theta1": rmin["theta1"],
        # Exercise 6.4: centripetal against tangential, and the full acceleration
        "alpha4_min_centripetal_share": lo["omega4"] ** 2 / abs(lo["alpha4"]),
        "alpha4_max_centripetal_share": hi["omega4"] ** 2 / abs(hi["alpha4"]),
        "alpha4_min_full": math.hypot(lo["alpha4"], lo["omega4"] ** 2),
        "alpha4_max_full": math.hypot(hi["alpha4"], hi["omega4"] ** 2),
        "alpha4_min_full_angle": math.degrees(math.atan2(abs(lo["alpha4"]), lo["omega4"] ** 2)),
        "alpha4_max_full_angle": math.degrees(math.atan2(abs(hi["alpha4"]), hi["omega4"] ** 2)),
        # Exercise 6.2: twice the speed
        "speed_factor": (2 * OMEGA1 / OMEGA1) ** 2,
        "alpha4_min_theta1_20": lo20["theta1"],
        "alpha4_max_theta1_20": hi20["theta1"],
        "alpha4_min_20": lo20["alpha4"],
        "alpha4_max_20": hi20["alpha4"],
        "alpha4_min_omega4_20": lo20["omega4"],
        "alpha4_min_times_4": 4 * lo["alpha4"],
        "alpha4_max_times_4": 4 * hi["alpha4"],
    }
    for part in (_exercise61(lk), _exercise63(lk, st), _freudenstein(lk, abs(lo["alpha4"]))):
        v.update(part)
    return v


def _exercise61(lk: Linkage) -> dict[str, Any]:
    """Exercise 6.1: an accelerating input,
    thetaddot4 = (d^2f/dtheta1^2) thetadot1^2 + (df/dtheta1) thetaddot1."""
    steady = analyze(lk, 45.0, omega=OMEGA1)
    ratio = analyze(lk, 45.0).ratios[4, 1]
    return {
        "ex61_alpha1": ALPHA1,
        "ratio_41_45": ratio,
        "ex61_f2": steady.alpha[4] / OMEGA1**2,
        "ex61_part_alpha1": ALPHA1 * ratio,
        "ex61_sum": steady.alpha[4] + ALPHA1 * ratio,
        "ex61_alpha4": analyze(lk, 45.0, omega=OMEGA1, alpha=ALPHA1).alpha[4],
        "ex61_vddot1_added": ALPHA1 * (1 + steady.v[1] ** 2) / 2,
    }


def _exercise63(lk: Linkage, st: Any) -> dict[str, Any]:
    """Exercise 6.3: the v3-v4 template (Eq. 10) at the Table I pose, right and printed signs."""
    c = lk.coefficients
    a2, a4 = lk.a[1], lk.a[3]
    p, q, r = c["A2"] * c["C1"], c["B1"] * c["D1"], c["A1"] * c["C2"]
    s = -8 * a2 * a4
    v = (st.v[3], st.v[4])
    vd = (vdot(st.omega[3], v[0]), vdot(st.omega[4], v[1]))
    vdd = (vddot(st.alpha[3], st.omega[3], v[0]), vddot(st.alpha[4], st.omega[4], v[1]))
    return {
        "ex63_p": p,
        "ex63_q": q,
        "ex63_r": r,
        "ex63_s": int(s),
        "ex63_s_printed": int(-s),
        "ex63_residual": abs(template_residual((p, q, r, s), v, vd, vdd)),
        "ex63_residual_printed": template_residual((p, q, r, -s), v, vd, vdd),
    }


def extended_toggle(lk: Linkage, mode: str = "minus") -> Any:
    """The pose with input and coupler stretched into one line (theta2 = 0, the output at rest),
    found by the law of cosines on the triangle P14 P23 P34; analyzed at ``OMEGA1``."""
    a1, a2, a3, a4 = lk.a
    x = ((a1 + a2) ** 2 - a3**2 + a4**2) / (2 * a4)  # P23, at a1 + a2 from P14, a3 from P34
    y = math.sqrt((a1 + a2) ** 2 - x * x)
    for sign in (1.0, -1.0):
        st = analyze(lk, math.degrees(math.atan2(sign * y, x)), mode=mode, omega=OMEGA1)
        if math.cos(math.radians(st.theta[2])) > 0.5:  # theta2 = 0: extended, not folded
            return st
    raise ValueError(f"no extended toggle of {lk} in mode {mode!r}")


def _freudenstein(lk: Linkage, alpha4_largest: float) -> dict[str, Any]:
    """Eq. (39): Freudenstein's two expressions beside the true extremes, and what the
    crank-rocker expression equals: |thetaddot4 sin theta3| at the extended toggle."""
    a1, a2, a3, a4 = lk.a
    cr = Linkage(2, 7, 6, 8)
    b1, b2, b3, _ = cr.a
    cr_max = alpha4_extreme(cr, "minus", "max")
    toggle = extended_toggle(cr)
    sin3 = abs(math.sin(math.radians(toggle.theta[3])))
    theta1 = toggle.theta[1]
    return {
        "eq39_toggle_theta1": theta1 - 360.0 if theta1 > 180.0 else theta1,
        "eq39_toggle_alpha4": toggle.alpha[4],
        "eq39_toggle_omega4": toggle.omega[4],
        "eq39_toggle_sin_theta3": sin3,
        "eq39_toggle_product": abs(toggle.alpha[4]) * sin3,
        "eq39_drag_link": OMEGA1**2 * a4 * (a2 + a4) / (a2 * a3),
        "eq39_drag_link_true": alpha4_largest,
        "eq39_crank_rocker": OMEGA1**2 * b1 * (b1 + b2) / (b2 * b3),
        "eq39_crank_rocker_true": cr_max["alpha4"],
        "eq39_crank_rocker_true_theta1": cr_max["theta1"],
        **_freudenstein_exact(),
    }


def _freudenstein_exact() -> dict[str, Any]:
    """Eq. (39) where it is exact: a crank-rocker built so that (a1 + a2)^2 + a3^2 = a4^2
    (the transmission angle is 90 deg at the extended rest pose), from the verification
    layer's rest-pose analysis (fourbar.paper.freudenstein)."""
    from fourbar.paper.freudenstein import eq39_analysis

    r = eq39_analysis((1, 7, 6, 10), omega1=OMEGA1)
    ext = next(p for p in r.rest_poses if p.kind == "extended")
    return {
        "eq39_exact_formula": r.crank_rocker_formula,
        "eq39_exact_rest_thetaddot4": abs(ext.thetaddot4),
        "eq39_exact_true_max": r.max_abs_thetaddot4,
        "eq39_exact_rest_theta1": ext.theta1,
    }
