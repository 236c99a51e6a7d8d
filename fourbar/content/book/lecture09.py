"""Named values of lecture 09 (lectures/09-*.md); the contract is in ``fourbar.content.book``.

Jerk: the third time derivatives of every joint angle (the loop closure differentiated a third
time, `fourbar.kinematics.rates.derivatives` with order 3), the output jerk over a cycle
at constant input rate and its extremes as roots (`fourbar.extrema.jerk4_extrema`).
``tex_*`` names hold display LaTeX printed by sympy.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import sympy as sp

from fourbar import Linkage, analyze
from fourbar.extrema import jerk4_extrema, output_derivatives
from fourbar.kinematics import pose_extras

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
OMEGA1 = 10.0
ALPHA1 = 5.0
"""Exercise 9.1's input acceleration (rad/s^2)."""


@functools.cache
def clearing_power(order: int) -> int:
    """The power of F_4 in the denominator of d^k theta4 / d theta1^k (k = ``order``) on
    F(theta1, theta4) = 0, found by sympy: implicit differentiation repeated ``order`` times."""
    t1, t4 = sp.symbols("theta1 theta4")
    F = sp.Function("F")(t1, t4)
    fp = -sp.diff(F, t1) / sp.diff(F, t4)

    def total(e: sp.Expr) -> sp.Expr:
        return sp.diff(e, t1) + sp.diff(e, t4) * fp

    e = fp
    for _ in range(order - 1):
        e = sp.together(total(e))
    den = sp.factor(sp.denom(sp.together(e)))
    return int(sp.degree(den.subs(sp.diff(F, t4), sp.Symbol("F4")), sp.Symbol("F4")))


@functools.cache
def latex_blocks() -> dict[str, str]:
    """The chain rule for the output jerk, printed from sympy's third derivative of
    theta4 = f(theta1(t))."""
    t = sp.Symbol("t")
    th1 = sp.Function(r"\theta_{1}")(t)
    f = sp.Function("f")
    jerk = sp.diff(f(th1), t, 3)
    rho = [sp.Symbol(rf"\rho_{{{k}}}") for k in (1, 2, 3)]
    w, al, jk = sp.symbols(r"\dot{\theta}_{1} \ddot{\theta}_{1} \dddot{\theta}_{1}")
    e = jerk.doit()
    # name the derivatives of theta1 and of f by the page's symbols (rho_k = d^k f/d theta1^k)
    for k, sym in ((3, jk), (2, al), (1, w)):
        e = e.subs(sp.Derivative(th1, (t, k)), sym)
    for k in (3, 2, 1):
        e = e.replace(lambda x, k=k: isinstance(x, sp.Subs) and isinstance(x.expr, sp.Derivative)
                      and len(x.expr.variables) == k, lambda x, k=k: rho[k - 1])
        e = e.replace(lambda x, k=k: isinstance(x, sp.Derivative) and x.expr.func == f
                      and len(x.variables) == k, lambda x, k=k: rho[k - 1])
    want = rho[2] * w**3 + 3 * rho[1] * w * al + rho[0] * jk
    if sp.expand(e - want) != 0:
        raise RuntimeError(f"the chain rule came out as {e}")
    d = sp.Symbol(r"\dddot{\theta}_{4}")
    return {
        "tex_chain": f"{sp.latex(d)} = {sp.latex(want, order='rev-lex')}",
        "tex_constant": f"{sp.latex(d)} = {sp.latex(rho[2] * w**3)}",
    }


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    v: dict[str, Any] = dict(latex_blocks())
    lk = Linkage(*TABLE1_LENGTHS)
    ex = pose_extras(lk, 45.0, omega=OMEGA1)
    st = analyze(lk, 45.0, omega=OMEGA1)
    d = output_derivatives(lk, 45.0, "minus", OMEGA1, 3)
    v.update({
        "omega1": OMEGA1,
        "jerk2_45": ex.jerk[2], "jerk3_45": ex.jerk[3], "jerk4_45": ex.jerk[4],
        "alpha4_45": st.alpha[4], "omega4_45": st.omega[4],
        "jerk4_freudenstein_45": d[2],
        "rho3_45": d[2] / OMEGA1**3,
        "power_rho3": clearing_power(3), "power_rho4": clearing_power(4),
        # g has degree (7, 7) in (theta1, theta4): the resultant's degree bound 4 (p + q)
        "resultant_degree": 4 * (clearing_power(4) + clearing_power(4)),
        "omega1_squared": OMEGA1**2,
    })
    # finite difference of the accelerations along theta1(t) = 45 deg + omega t (theta1'' = 0)
    h = 1e-4
    v["fd_step"] = h
    fd = [analyze(lk, 45.0 + math.degrees(OMEGA1 * s), omega=OMEGA1).alpha[4] for s in (-h, h)]
    v["jerk4_fd_45"] = (fd[1] - fd[0]) / (2 * h)
    # Exercise 9.1: an accelerating input adds 3 rho2 omega alpha (+ rho1 jerk, here 0)
    exa = pose_extras(lk, 45.0, omega=OMEGA1, alpha=ALPHA1)
    rho2 = d[1] / OMEGA1**2
    v.update({"alpha1": ALPHA1, "rho2_45": rho2, "rho1_45": d[0] / OMEGA1,
              "ex91_added": 3 * rho2 * OMEGA1 * ALPHA1, "ex91_jerk4": exa.jerk[4],
              "ex91_sum": ex.jerk[4] + 3 * rho2 * OMEGA1 * ALPHA1})
    # the extremes of the output jerk, mode minus, at 10 and 20 rad/s
    for speed, tag in ((OMEGA1, ""), (2 * OMEGA1, "_20")):
        found = jerk4_extrema(lk, "minus", speed)
        hi = max(found, key=lambda e: e.jerk4)
        lo = min(found, key=lambda e: e.jerk4)
        v.update({f"jerk4_max{tag}": hi.jerk4, f"jerk4_max_theta1{tag}": hi.theta1,
                  f"jerk4_min{tag}": lo.jerk4, f"jerk4_min_theta1{tag}": lo.theta1,
                  f"jerk4_count{tag}": len(found)})
        if not tag:
            v["jerk4_min_alpha4"] = lo.alpha4
            v["jerk4_min_omega4"] = lo.omega4
    v["jerk_speed_factor"] = (2 * OMEGA1 / OMEGA1) ** 3
    v["jerk4_min_times_8"] = 8 * v["jerk4_min"]
    return v
