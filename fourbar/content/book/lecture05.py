"""Named values of lecture 05 (lectures/05-*.md); the contract is in ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.

The accessors below pick an extreme by assembly mode and kind (``"min"``/``"max"``), never by
its position in ``extrema()``'s lists, so a re-sort of those lists cannot change the book.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from fourbar import Linkage, analyze
from fourbar.extrema import extrema
from fourbar.paper.printed import EQ32, TABLE3

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
OMEGA1 = 10.0
"""Table IV's input speed (rad/s); the positions of all extremes do not depend on it."""


@functools.cache
def _extrema(lengths: tuple[float, ...], omega1: float) -> dict[str, Any]:
    return extrema(Linkage(*lengths), omega1=omega1)


def _mode(lk: Linkage, mode: str, omega1: float) -> dict[str, Any]:
    """The entry of ``extrema(lk)["modes"]`` whose ``"mode"`` is ``mode``."""
    (found,) = [m for m in _extrema(tuple(lk.a), omega1)["modes"] if m["mode"] == mode]
    return found


def _extreme(entries: list[dict[str, Any]], kind: str, key: str) -> dict[str, Any]:
    """The global extreme of ``kind`` among ``entries`` (the largest max, the smallest min)."""
    of_kind = [e for e in entries if e["kind"] == kind]
    if kind == "max":
        return max(of_kind, key=lambda e: e[key])
    if kind == "min":
        return min(of_kind, key=lambda e: e[key])
    raise ValueError(f"kind must be 'min' or 'max', not {kind!r}")


def ratio_extreme(lk: Linkage, mode: str, kind: str) -> dict[str, Any]:
    """The extreme of thetadot4/thetadot1 of ``kind`` in assembly mode ``mode`` (Eq. 32)."""
    return _extreme(_mode(lk, mode, OMEGA1)["ratio_extrema"], kind, "ratio")


def alpha4_extreme(lk: Linkage, mode: str, kind: str, omega1: float = OMEGA1) -> dict[str, Any]:
    """The extreme of the output's angular acceleration of ``kind`` at constant ``omega1``."""
    return _extreme(_mode(lk, mode, omega1)["alpha4_extrema"], kind, "alpha4")


def unit_ratio_pose(lk: Linkage, mode: str, shape: str) -> dict[str, Any]:
    """The unit-ratio pose (coupler parallel to the ground) of ``mode``: ``shape`` is
    ``"convex"`` (coupler along +x0, theta1 + theta2 = 0) or ``"crossed"`` (along -x0)."""
    poses = _mode(lk, mode, OMEGA1)["unit_ratio"]

    def along_x(p: dict[str, Any]) -> float:
        th = analyze(lk, p["theta1"], mode=mode).theta
        return math.cos(math.radians(th[1] + th[2]))

    sign = {"convex": 1.0, "crossed": -1.0}[shape]
    (found,) = [p for p in poses if along_x(p) * sign > 0]
    return found


def _coefficient_ratio(lk: Linkage, num: tuple[str, str], den: tuple[str, str]) -> float:
    """-num0*num1/(den0*den1) of the coefficients A1..D2 (the closed forms of Section 5.5)."""
    c = lk.coefficients
    return -c[num[0]] * c[num[1]] / (c[den[0]] * c[den[1]])


def _convex_cos(a: tuple[float, ...]) -> float:
    """cos(theta1) of the convex unit-ratio pose (Exercise 5.2): coupler along +x0."""
    a1, a2, a3, a4 = a
    return (a3**2 - a1**2 - (a2 - a4) ** 2) / (2 * a1 * (a2 - a4))


def _crossed_cos(a: tuple[float, ...]) -> float:
    """cos(theta1) of the crossed unit-ratio pose (Exercise 5.2): coupler along -x0."""
    a1, a2, a3, a4 = a
    return ((a2 + a4) ** 2 + a1**2 - a3**2) / (2 * a1 * (a2 + a4))


@functools.cache
def eq32_polynomial(lengths: tuple[int, int, int, int]) -> tuple[float, ...]:
    """Eq. (32) for integer ``lengths`` as coefficients in u = v1^2, highest power first.

    Built from the package's own Eq. (31) (``p13_rational``) and Eq. (5) (``io_factored``),
    exactly as ``fourbar.symbolic.centres.critical_equation`` builds it: dP13/dv1 = 0 along
    F = 0 cleared of denominators, v4 eliminated by the resultant, the factor (1 + v1^2)^2
    (no real root, no critical point) divided out. The result is even in v1 (Section 5.6).
    """
    import sympy as sp

    from fourbar.symbolic.centres import p13_rational
    from fourbar.symbolic.position import io_factored
    from fourbar.symbolic.symbols import V, a1, a2, a3, a4, expand_factors

    v1, v4 = V[0], V[3]
    n, d = p13_rational()
    f = expand_factors(io_factored()[(1, 4)])
    g = ((sp.diff(n, v1) * d - n * sp.diff(d, v1)) * sp.diff(f, v4)
         - (sp.diff(n, v4) * d - n * sp.diff(d, v4)) * sp.diff(f, v1))
    sub = dict(zip((a1, a2, a3, a4), lengths, strict=True))
    res = sp.Poly(sp.resultant(sp.expand(g.subs(sub)), sp.expand(f.subs(sub)), v4), v1)
    crit, rem = sp.div(res, sp.Poly((1 + v1**2) ** 2, v1))
    if not rem.is_zero or any(m[0] % 2 for m in crit.monoms()):
        raise ArithmeticError(f"Eq. (32) for {lengths}: not (1 + v1^2)^2 times an even polynomial")
    by_power = dict(crit.terms())
    return tuple(float(by_power.get((k,), 0)) for k in range(crit.degree(), -1, -2))


def eq32_roots_in_u(lk: Linkage) -> np.ndarray:
    """Roots in u = v1^2 of Eq. (32) (``eq32_polynomial``), by ``numpy.roots``."""
    return np.roots(eq32_polynomial(tuple(int(x) for x in lk.a)))


def _eq32_counts(lk: Linkage) -> dict[str, Any]:
    """How many roots of each kind Eq. (32)'s eliminant has, in u = v1^2 and in v1."""
    roots = eq32_roots_in_u(lk)
    tol = 1e-9 * max(1.0, float(np.max(np.abs(roots))))
    real = roots[np.abs(roots.imag) <= tol].real
    positive = int(np.sum(real > 0))
    negative = int(np.sum(real < 0))
    pairs = (len(roots) - len(real)) // 2
    complex_u = roots[np.abs(roots.imag) > tol][0]
    return {
        "eq32_degree_u": len(roots),
        "eq32_degree_v1": 2 * len(roots),
        "eq32_u_positive": positive,
        "eq32_u_negative": negative,
        "eq32_u_complex_pairs": pairs,
        "eq32_real_v1": 2 * positive,
        "eq32_nonreal_v1": 2 * len(roots) - 2 * positive,
        "eq32_real_per_mode": positive,
        "eq32_per_mode": len(roots),
        "eq32_nonreal_pairs_per_mode": (len(roots) - positive) // 2,
        "eq32_u_small": float(np.min(real[real > 0])),
        "eq32_u_large": float(np.max(real[real > 0])),
        "eq32_u_neg_small": float(np.max(real[real < 0])),
        "eq32_u_neg_large": float(np.min(real[real < 0])),
        "eq32_u_complex_re": float(complex_u.real),
        "eq32_u_complex_im": float(abs(complex_u.imag)),
        "eq32_paper_degree": EQ32["degree"],
        "eq32_paper_real": EQ32["real_roots"],
        "eq32_paper_pairs": EQ32["complex_pairs"],
    }


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    lk = Linkage(*TABLE1_LENGTHS)
    a4 = lk.a[3]
    lo, hi = ratio_extreme(lk, "minus", "min"), ratio_extreme(lk, "minus", "max")
    plo, phi = ratio_extreme(lk, "plus", "min"), ratio_extreme(lk, "plus", "max")
    convex = unit_ratio_pose(lk, "minus", "convex")
    crossed = unit_ratio_pose(lk, "minus", "crossed")
    crossed_plus = unit_ratio_pose(lk, "plus", "crossed")
    at_convex = analyze(lk, convex["theta1"]).theta
    printed_p13 = TABLE3[0]["P13"]
    v: dict[str, Any] = {
        "grashof": lk.grashof,
        "a4": a4,
        "ratio_min": lo["ratio"],
        "ratio_max": hi["ratio"],
        "ratio_min_theta1": lo["theta1"],
        "ratio_max_theta1": hi["theta1"],
        # the explorer's slider runs over [0, 360)
        "ratio_max_theta1_slider": hi["theta1"] % 360.0,
        "ratio_min_p13": lo["P13"],
        "ratio_max_p13": hi["P13"],
        "ratio_min_p13_minus_a4": lo["P13"] - a4,
        "ratio_min_from_p13": lo["P13"] / (lo["P13"] - a4),
        "ratio_max_from_p13": hi["P13"] / (hi["P13"] - a4),
        "plus_ratio_min_theta1": plo["theta1"],
        "plus_ratio_max_theta1": phi["theta1"],
        "ratio_min_v1": math.tan(math.radians(lo["theta1"]) / 2),
        "ratio_max_v1": math.tan(math.radians(hi["theta1"]) / 2),
        "ratio_min_v1_squared": math.tan(math.radians(lo["theta1"]) / 2) ** 2,
        "ratio_max_v1_squared": math.tan(math.radians(hi["theta1"]) / 2) ** 2,
        "critical_count": sum(len(_mode(lk, m, OMEGA1)["ratio_extrema"])
                              for m in ("minus", "plus")),
        # Section 5.5 closed forms and Exercise 5.2
        "convex_v1_squared": _coefficient_ratio(lk, ("C2", "D1"), ("A1", "B1")),
        "crossed_v1_squared": _coefficient_ratio(lk, ("C1", "D2"), ("A2", "B2")),
        "convex_theta1": convex["theta1"],
        "crossed_theta1": crossed["theta1"],
        "crossed_plus_theta1": crossed_plus["theta1"],
        "convex_cos_theta1": _convex_cos(tuple(lk.a)),
        "crossed_cos_theta1": _crossed_cos(tuple(lk.a)),
        "convex_theta1_by_hand": math.degrees(math.acos(_convex_cos(tuple(lk.a)))),
        "crossed_theta1_by_hand": math.degrees(math.acos(_crossed_cos(tuple(lk.a)))),
        "convex_coupler_cos": math.cos(math.radians(at_convex[1] + at_convex[2])),
        "convex_v1_squared_by_tan": math.tan(math.radians(convex["theta1"]) / 2) ** 2,
        "crossed_v1_squared_by_tan": math.tan(math.acos(_crossed_cos(tuple(lk.a))) / 2) ** 2,
        # Exercise 5.1: the paper's misprinted P13_1
        "table3_p13_printed": printed_p13,
        "table3_p13_printed_minus_a4": printed_p13 - a4,
        "table3_ratio_printed": TABLE3[0]["ratio"],
        "ratio_from_printed_p13": printed_p13 / (printed_p13 - a4),
        "p13_at_ratio_min_theta1": analyze(lk, lo["theta1"]).icv["P13"][0],
        "drdp_at_ratio_min": -a4 / (lo["P13"] - a4) ** 2,
        "printed_p13_error": abs(printed_p13 - lo["P13"]),
        "printed_p13_ratio_shift": abs(printed_p13 - lo["P13"]) * a4 / (lo["P13"] - a4) ** 2,
    }
    v.update(_eq32_counts(lk))
    v.update(_crank_rocker())
    return v


def _crank_rocker() -> dict[str, Any]:
    """Exercise 5.3: the crank-rocker a = (3, 7, 9, 11), mode "minus"."""
    lk = Linkage(3, 7, 9, 11)
    a = tuple(lk.a)
    a1, a2, a3, a4 = (int(x) for x in a)
    lo, hi = ratio_extreme(lk, "minus", "min"), ratio_extreme(lk, "minus", "max")
    return {
        "cr_grashof": lk.grashof,
        "cr_s_plus_l": a1 + a4,
        "cr_p_plus_q": a2 + a3,
        "cr_ratio_min": lo["ratio"],
        "cr_ratio_max": hi["ratio"],
        "cr_ratio_min_theta1": lo["theta1"],
        "cr_ratio_max_theta1": hi["theta1"],
        "cr_ratio_min_p13": lo["P13"],
        "cr_ratio_max_p13": hi["P13"],
        "cr_ratio_min_from_p13": lo["P13"] / (lo["P13"] - a4),
        "cr_ratio_max_from_p13": hi["P13"] / (hi["P13"] - a4),
        "cr_unit_ratio_count": len(_mode(lk, "minus", OMEGA1)["unit_ratio"]),
        "cr_convex_cos_theta1": _convex_cos(a),
        "cr_crossed_cos_theta1": _crossed_cos(a),
    }
