"""Velocity level: Eqs. (11)-(20), (27), (28) by implicit differentiation of the IO equations.

With F_ij(v_i, v_j) = 0 the IO equation of the pair, d/dt F_ij = F_vi vdot_i + F_vj vdot_j = 0
gives every velocity-parameter ratio vdot_j / vdot_i = -F_vi / F_vj, and with
thetadot = 2 vdot / (1 + v^2) (Eq. 14) the angular-velocity ratios.
"""

from __future__ import annotations

import sympy as sp

from fourbar.symbolic import render as L
from fourbar.symbolic.position import io_factored
from fourbar.symbolic.record import Derived
from fourbar.symbolic.symbols import LATEX_NAMES, THD, VD, V, t

RATIO_NUMBER: dict[tuple[int, int], int] = {(1, 4): 12, (1, 2): 16, (1, 3): 17, (2, 3): 18,
                                            (2, 4): 19, (3, 4): 20}
"""Equation number of the velocity-parameter ratio vdot_j / vdot_i for each pair (i, j)."""
THETA_RATIO_NUMBER: dict[tuple[int, int], int] = {(1, 4): 15, (1, 3): 27, (2, 4): 28}
"""Equation number of the angular-velocity ratio thetadot_j / thetadot_i."""


def half_gradient(pair: tuple[int, int]) -> tuple[sp.Expr, sp.Expr]:
    """(F_vi / 2, F_vj / 2) of the IO equation of ``pair`` (the factor 2 is common)."""
    f = io_factored()[pair]
    vi, vj = V[pair[0] - 1], V[pair[1] - 1]
    return sp.expand(sp.diff(f, vi) / 2), sp.expand(sp.diff(f, vj) / 2)


def rate_relation(pair: tuple[int, int]) -> sp.Expr:
    """(1/2) dF/dt = (F_vi vdot_i + F_vj vdot_j) / 2 for the IO equation of ``pair``."""
    gi, gj = half_gradient(pair)
    return sp.expand(gi * VD[pair[0] - 1] + gj * VD[pair[1] - 1])


def tangent_rates() -> tuple[Derived, Derived]:
    """Eqs. (13) and (14): vdot = thetadot (1 + v^2) / 2 and its inverse."""
    th = sp.Function("theta")(t)
    vdot = sp.diff(sp.tan(th / 2), t)
    vi, thdi, vdi = sp.symbols("v_i thetadot_i vdot_i", real=True)
    expr = sp.simplify(vdot.subs(sp.Derivative(th, t), thdi))
    expr = sp.expand(sp.expand_trig(expr).rewrite(sp.tan)).subs(sp.tan(th / 2), vi)
    expr = sp.factor(expr)
    target = thdi * (1 + vi**2) / 2
    if sp.simplify(expr - target) != 0:
        raise RuntimeError(f"Eq. (13) derivation gave {expr}")
    inv = sp.solve(sp.Eq(vdi, target), thdi)[0]
    steps = ["d/dt tan(theta/2) = thetadot / (2 cos^2(theta/2)) "
             "= thetadot (1 + tan^2(theta/2)) / 2."]
    show13 = thdi * L.add(1, vi**2) / 2
    show14 = 2 * vdi / L.add(1, vi**2)
    eq13 = Derived("eq13", 13, "Rate of the tangent half-angle parameter",
                   vdi, target, L.tagged(L.equation(vdi, show13), 13), steps,
                   display=(vdi, show13, {}))
    eq14 = Derived("eq14", 14, "Angular velocity from the parameter rate", thdi, inv,
                   L.tagged(L.equation(thdi, show14), 14),
                   steps + ["Solve Eq. (13) for thetadot_i."], display=(thdi, show14, {}))
    return eq13, eq14


def velocity_equations() -> list[Derived]:
    """Eqs. (11)-(20), (27), (28)."""
    out: list[Derived] = []
    v1, v4 = V[0], V[3]
    rel = rate_relation((1, 4))
    out.append(Derived(
        "eq11", 11, "First time derivative of the v1-v4 IO equation", rel, sp.Integer(0),
        L.tagged(L.break_sum(L.grouped_terms(rel, (VD[0], VD[3]), (v1, v4))), 11),
        ["d/dt of Eq. (5) by the chain rule, divided by 2."]))
    out.extend(tangent_rates())
    for pair, n in sorted(RATIO_NUMBER.items(), key=lambda kv: kv[1]):
        i, j = pair
        gi, gj = half_gradient(pair)
        gens = (V[i - 1], V[j - 1])
        lhs = VD[j - 1] / VD[i - 1]
        out.append(Derived(
            f"eq{n}", n, f"Velocity-parameter ratio vdot{j}/vdot{i}", lhs, -gi / gj,
            L.tagged(rf"\frac{{{LATEX_NAMES[VD[j - 1]]}}}{{{LATEX_NAMES[VD[i - 1]]}}} = "
                     + L.ratio(-gi, gj, gens), n),
            [f"Implicit differentiation of the IO equation v{i}-v{j}: "
             f"vdot{j}/vdot{i} = -F_v{i}/F_v{j}."]))
        if pair in THETA_RATIO_NUMBER:
            m = THETA_RATIO_NUMBER[pair]
            vi, vj = gens
            wi = rf"\left({L.ptex(L.add(1, vi**2))}\right)"
            wj = rf"\left({L.ptex(L.add(1, vj**2))}\right)"
            out.append(Derived(
                f"eq{m}", m, f"Angular-velocity ratio thetadot{j}/thetadot{i}",
                THD[j - 1] / THD[i - 1], -gi * (1 + vi**2) / (gj * (1 + vj**2)),
                L.tagged(rf"\frac{{{LATEX_NAMES[THD[j - 1]]}}}{{{LATEX_NAMES[THD[i - 1]]}}} = "
                         + L.ratio(-gi, gj, gens, wi, wj), m),
                [f"Eq. ({n}) with thetadot = 2 vdot / (1 + v^2) (Eq. 14)."]))
    return sorted(out, key=lambda r: r.number)
