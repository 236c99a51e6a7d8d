"""Named values of lecture 08 (lectures/08-*.md); the contract is in ``fourbar.content.book``.

Coupler-point kinematics and coupler curves: the point (u, v) in the coupler's frame, its
velocity and acceleration (`fourbar.kinematics.coupler`), its implicit curve and singular
points (`fourbar.coupler_curve`). ``tex_*`` names hold display LaTeX printed by sympy.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import sympy as sp

from fourbar import Linkage, analyze
from fourbar.coupler_curve import coupler_curve, implicit_equation
from fourbar.coupler_extrema import ACCEL, SPEED, coupler_extrema
from fourbar.kinematics import pose_extras

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
OMEGA1 = 10.0
POINT = (3.0, 1.0)
"""The running coupler point of the page, in the coupler's frame."""
CLASS_CURVES = {
    "crank-rocker": ((2.0, 4.0, 5.0, 6.0), (2.0, 2.0)),
    "drag-link": (TABLE1_LENGTHS, (3.0, 1.0)),
    "rocker-crank": ((4.0, 6.0, 2.0, 5.0), (3.0, 2.0)),
    "double-rocker": ((6.0, 2.0, 5.0, 4.0), (1.0, -1.0)),
    "triple-rocker": ((7.0, 13.0, 8.0, 16.0), (5.0, 4.0)),
}
"""One coupler point per Grashof class (lengths, (u, v)), drawn in the figure."""
MIDPOINT = ((2.0, 4.0, 5.0, 6.0), (2.0, 0.0))
"""The crunode example: the midpoint of a crank-rocker's coupler."""


@functools.cache
def latex_blocks() -> dict[str, str]:
    """The coupler point's position, velocity and acceleration as complex numbers, and the
    elimination that gives its curve, printed from sympy."""
    t = sp.Symbol("t")
    a1, u, v = sp.symbols("a_1 u v", positive=True)
    th1 = sp.Function(r"\theta_{1}")(t)
    ph = sp.Function(r"\varphi_{2}")(t)
    P = a1 * sp.exp(sp.I * th1) + (u + sp.I * v) * sp.exp(sp.I * ph)
    vel = sp.diff(P, t)
    acc = sp.diff(P, t, 2)
    w1, al1, w2, al2 = sp.symbols(r"\dot{\theta}_{1} \ddot{\theta}_{1} \dot{\varphi}_{2} "
                                  r"\ddot{\varphi}_{2}")
    t1s, phs = sp.symbols(r"\theta_{1} \varphi_{2}")

    def named(e: sp.Expr) -> sp.Expr:
        e = e.subs({sp.Derivative(th1, (t, 2)): al1, sp.Derivative(ph, (t, 2)): al2})
        e = e.subs({sp.Derivative(th1, t): w1, sp.Derivative(ph, t): w2})
        return sp.collect(sp.expand(e.subs({th1: t1s, ph: phs})),
                          [sp.exp(sp.I * t1s), sp.exp(sp.I * phs)], sp.factor)

    vel_n, acc_n = named(vel), named(acc)
    # checks: the velocity is i phi2' (P - P24) + ... is not needed; rigid transport holds
    want_v = sp.I * w1 * a1 * sp.exp(sp.I * t1s) + sp.I * w2 * (u + sp.I * v) * sp.exp(sp.I * phs)
    if sp.simplify(vel_n - want_v) != 0:
        raise RuntimeError(f"coupler velocity came out as {vel_n}")
    p = sp.Symbol("P")
    c, s = sp.symbols("c s")
    pk, qk, rk = sp.symbols("p_k q_k r_k")
    D, Dc, Ds = sp.symbols("D D_c D_s")
    return {
        "tex_position": f"{sp.latex(p)} = {sp.latex(P.subs({th1: t1s, ph: phs}))}",
        "tex_velocity": rf"\dot{{P}} = {sp.latex(vel_n)}",
        "tex_acceleration": rf"\ddot{{P}} = {sp.latex(acc_n)}",
        "tex_linear": f"E_k = {sp.latex(pk * c + qk * s + rk)} = 0",
        "tex_curve": f"F(x, y) = {sp.latex(Dc**2)} + {sp.latex(Ds**2)} - {sp.latex(D**2)} = 0",
    }


def _point_values() -> dict[str, Any]:
    lk = Linkage(*TABLE1_LENGTHS)
    ex = pose_extras(lk, 45.0, omega=OMEGA1, coupler=POINT)
    st = analyze(lk, 45.0, omega=OMEGA1)
    cp = ex.coupler
    pole = st.icv["P24"]
    r = math.hypot(cp.xy[0] - pole[0], cp.xy[1] - pole[1])
    w2 = st.omega[1] + st.omega[2]
    dot = cp.v[0] * (cp.xy[0] - pole[0]) + cp.v[1] * (cp.xy[1] - pole[1])
    return {
        "u": POINT[0], "v": POINT[1], "omega1": OMEGA1,
        "cp_x": cp.xy[0], "cp_y": cp.xy[1], "cp_vx": cp.v[0], "cp_vy": cp.v[1],
        "cp_ax": cp.a[0], "cp_ay": cp.a[1], "cp_speed": math.hypot(*cp.v),
        "cp_acc": math.hypot(*cp.a),
        "p24_x": pole[0], "p24_y": pole[1], "cp_r24": r, "phidot2": w2,
        "cp_speed_from_pole": abs(w2) * r, "cp_dot_pole": abs(dot),
    }


def _curve_values() -> dict[str, Any]:
    out: dict[str, Any] = {}
    (lengths, uv) = MIDPOINT
    cc = coupler_curve(Linkage(*lengths), *uv)
    x, y = sp.symbols("x y")
    F = sum(k * x**i * y**j for i, j, k in cc.terms)
    out["mid_degree"] = cc.degree
    out["mid_terms"] = len(cc.terms)
    out["tex_mid_curve"] = "F(x, y) = " + sp.latex(sp.Poly(F, x, y).as_expr()) + " = 0"
    top = sp.factor(sum(k * x**i * y**j for i, j, k in cc.terms if i + j == 6))
    out["tex_mid_top"] = sp.latex(top)
    crunodes = [p for p in cc.singular if p.kind == "crunode"]
    acnodes = [p for p in cc.singular if p.kind == "acnode"]
    out["mid_crunodes"] = len(crunodes)
    out["mid_acnodes"] = len(acnodes)
    out["mid_crunode_list"] = ", ".join(f"({p.x:.4f}, {p.y:.4f})".replace("-", "−")
                                        for p in crunodes)
    out["mid_acnode_list"] = ", ".join(f"({p.x:.4f}, {p.y:.4f})".replace("-", "−")
                                       for p in acnodes)
    # the general elimination has degree 6 with symbolic lengths too
    a1, a2, a3, a4, u, v = sp.symbols("a_1 a_2 a_3 a_4 u v", positive=True)
    G, _ = implicit_equation(a1, a2, a3, a4, u, v)
    gx, gy = sp.symbols("x y", real=True)
    out["general_degree"] = int(sp.Poly(G, gx, gy).total_degree())
    # Exercise 8.2: the poses through P14 of the midpoint, exactly
    b1, b2, b3, b4, bu = (sp.Integer(int(t)) for t in (*lengths, uv[0]))
    cos_ = ((b2 - bu) ** 2 + b4**2 - b3**2) / (2 * b4 * (b2 - bu))
    out["ex82_cos"] = sp.latex(cos_)
    out["ex82_sin"] = sp.latex(sp.sqrt(1 - cos_**2))
    au, a2s, a3s, a4s = sp.symbols("u a_2 a_3 a_4")
    out["ex82_cos_formula"] = sp.latex(((a2s - au) ** 2 + a4s**2 - a3s**2)
                                       / (2 * a4s * (a2s - au)))
    hess = [abs(p.hessian) for p in cc.singular]
    for cls, (lengths, (u0, v0)) in CLASS_CURVES.items():
        key = cls.replace("-", "_")
        c = coupler_curve(Linkage(*lengths), u0, v0)
        out[f"curve_{key}_links"] = ", ".join(f"{t:g}" for t in lengths)
        out[f"curve_{key}_uv"] = f"({u0:g}, {v0:g})".replace("-", "−")
        out[f"curve_{key}_degree"] = c.degree
        for kind in ("crunode", "acnode", "cusp"):
            out[f"curve_{key}_{kind}s"] = sum(p.kind == kind for p in c.singular)
        out[f"curve_{key}_complex"] = c.complex_singular
        hess += [abs(p.hessian) for p in c.singular]
    out["other_hessian_min"] = min(hess)
    return out


def _cusp_values() -> dict[str, Any]:
    """A coupler point placed on P24 of one pose (rounded to 6 decimals): its curve's
    singular point there, and the relative Hessian (0 at a cusp)."""
    lk = Linkage(2.0, 4.0, 5.0, 6.0)
    st = analyze(lk, 60.0)
    b, c = complex(*st.icv["P12"]), complex(*st.icv["P23"])
    local = (complex(*st.icv["P24"]) - b) / ((c - b) / lk.a2)
    u, v = round(local.real, 6), round(local.imag, 6)
    cc = coupler_curve(lk, u, v)
    near = min(cc.singular, key=lambda p: math.hypot(p.x - st.icv["P24"][0],
                                                     p.y - st.icv["P24"][1]))
    ex = pose_extras(lk, 60.0, coupler=(u, v))
    return {"cusp_u": u, "cusp_v": v, "cusp_x": near.x, "cusp_y": near.y,
            "cusp_hessian": abs(near.hessian), "cusp_kind": near.kind,
            "cusp_speed": math.hypot(*ex.coupler.v)}


def _speed_extremes() -> dict[str, Any]:
    """The running point's speed and acceleration extremes over a cycle at constant omega1,
    mode minus: certified roots (`fourbar.coupler_extrema`), the resultant that eliminates the
    output's half-angle and the branch's Chebyshev pieces, kept where the derivative changes
    sign."""
    ce = coupler_extrema(Linkage(*TABLE1_LENGTHS), *POINT, "minus", OMEGA1)
    hi = max(ce.speed, key=lambda e: e.speed)
    lo = min(ce.speed, key=lambda e: e.speed)
    ahi = max(ce.accel, key=lambda e: e.accel)
    alo = min(ce.accel, key=lambda e: e.accel)
    return {"speed_max": hi.speed, "speed_max_theta1": hi.theta1,
            "speed_min": lo.speed, "speed_min_theta1": lo.theta1,
            "speed_count": len(ce.speed), "accel_count": len(ce.accel),
            "accel_max": ahi.accel, "accel_max_theta1": ahi.theta1,
            "accel_min": alo.accel, "accel_min_theta1": alo.theta1,
            "speed_degree": 4 * sum(SPEED.degree), "accel_degree": 4 * sum(ACCEL.degree)}


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    v: dict[str, Any] = dict(latex_blocks())
    for part in (_point_values(), _curve_values(), _cusp_values(), _speed_extremes()):
        v.update(part)
    return v
