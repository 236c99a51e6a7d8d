"""Acceleration level: Eqs. (40)-(46) as second time derivatives of the IO equations, and (41).
"""

from __future__ import annotations

import sympy as sp

from fourbar.symbolic import render as L
from fourbar.symbolic.record import Derived
from fourbar.symbolic.symbols import VD, VDD, V, t
from fourbar.symbolic.velocity import rate_relation

ACCEL_NUMBER: dict[tuple[int, int], int] = {(1, 4): 40, (1, 2): 42, (1, 3): 43, (2, 3): 44,
                                            (2, 4): 45, (3, 4): 46}
"""Equation number of the second time derivative of each IO equation."""


def time_derivative(expr: sp.Expr, pair: tuple[int, int]) -> sp.Expr:
    """d/dt of an expression in v_i, v_j, vdot_i, vdot_j (chain rule)."""
    out = sp.Integer(0)
    for k in pair:
        out += sp.diff(expr, V[k - 1]) * VD[k - 1] + sp.diff(expr, VD[k - 1]) * VDD[k - 1]
    return sp.expand(out)


def angular_acceleration() -> Derived:
    """Eq. (41): thetaddot from vddot, by differentiating vdot = thetadot (1 + v^2) / 2."""
    th = sp.Function("theta")(t)
    v = sp.tan(th / 2)
    thd = sp.diff(th, t)
    vd = thd * (1 + v**2) / 2
    vdd = sp.diff(vd, t)
    vi, thdi, thddi, vddi = sp.symbols("v_i thetadot_i thetaddot_i vddot_i", real=True)
    vdd_s = sp.expand(vdd.subs(sp.Derivative(th, (t, 2)), thddi).subs(sp.Derivative(th, t), thdi))
    vdd_s = sp.expand(vdd_s.rewrite(sp.tan)).subs(sp.tan(th / 2), vi)
    sol = sp.solve(sp.Eq(vddi, vdd_s), thddi)[0]
    target = 2 * vddi / (1 + vi**2) - thdi**2 * vi
    if sp.simplify(sol - target) != 0:
        raise RuntimeError(f"Eq. (41) derivation gave {sol}")
    show = L.add(2 * vddi / L.add(1, vi**2), -thdi**2 * vi)
    return Derived(
        "eq41", 41, "Angular acceleration from the parameter acceleration", thddi, target,
        L.tagged(L.equation(thddi, show), 41), display=(thddi, show, {}), steps=
        ["vddot = d/dt[thetadot (1 + v^2)/2] = thetaddot (1 + v^2)/2 + thetadot^2 v (1 + v^2)/2;"
         " solve for thetaddot."])


def acceleration_equations() -> list[Derived]:
    """Eqs. (40)-(46)."""
    out = [angular_acceleration()]
    for pair, n in ACCEL_NUMBER.items():
        i, j = pair
        expr = time_derivative(rate_relation(pair), pair)
        outer = (VDD[i - 1], VDD[j - 1], VD[i - 1], VD[j - 1])
        out.append(Derived(
            f"eq{n}", n, f"Second time derivative of the v{i}-v{j} IO equation",
            expr, sp.Integer(0),
            L.tagged(L.break_sum(L.grouped_terms(expr, outer, (V[i - 1], V[j - 1]))), n),
            [f"d/dt of the velocity relation of the pair ({i}, {j}) (half of dF/dt) by the "
             "chain rule."]))
    return sorted(out, key=lambda r: r.number)
