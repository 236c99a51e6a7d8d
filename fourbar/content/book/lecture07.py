"""Named values of lecture 07 (lectures/07-*.md); the contract is in ``fourbar.content.book``.

Transmission angle, mechanical advantage, limit positions and circuits. Every display equation
of the page whose name starts with ``tex_`` is printed here by sympy from the expression it
shows; the derivations are checked by sympy when the values are computed (a wrong step raises).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import sympy as sp

from fourbar import Linkage, analyze
from fourbar.extrema import transmission_extrema
from fourbar.kinematics import discriminant_coefficients, limits, pose_extras

TABLE1_LENGTHS = (5.0, 6.0, 8.0, 2.0)
CRANK_ROCKER = (2.0, 4.0, 5.0, 6.0)
"""The crank-rocker of the worked example, and the linkages of the circuits table (one per Grashof
class, the paper's drag-link and Eq. (23)'s triple-rocker among them).
"""
TRIPLE_ROCKER = (7.0, 13.0, 8.0, 16.0)
CLASS_EXAMPLES = {
    "crank-rocker": CRANK_ROCKER,
    "drag-link": TABLE1_LENGTHS,
    "rocker-crank": (4.0, 6.0, 2.0, 5.0),
    "double-rocker": (6.0, 2.0, 5.0, 4.0),
    "triple-rocker": TRIPLE_ROCKER,
}

a1, a2, a3, a4 = sp.symbols("a_1 a_2 a_3 a_4", positive=True)
t1, mu, v1, v4, w = sp.symbols(r"theta_1 mu v_1 v_4 w", real=True)
A, B, C, D = sp.symbols("A B C D", real=True)


@functools.cache
def derivations() -> dict[str, sp.Expr]:
    """The page's symbolic results, each checked by sympy before it is printed."""
    d2 = sp.simplify(sp.expand_complex(sp.expand(
        (a1 * sp.cos(t1) - a4) ** 2 + (a1 * sp.sin(t1)) ** 2)))
    cos_mu = (a2**2 + a3**2 - d2) / (2 * a2 * a3)
    dcos = sp.simplify(sp.diff(cos_mu, t1))
    if sp.simplify(dcos + a1 * a4 * sp.sin(t1) / (a2 * a3)) != 0:
        raise RuntimeError(f"d cos(mu)/d theta1 came out as {dcos}")
    dcos_v = sp.simplify(dcos.subs(sp.sin(t1), 2 * v1 / (1 + v1**2)))
    # Eq. (5) as a quadratic in v4, and its discriminant in v1
    io = A * v1**2 * v4**2 + B * v1**2 + C * v4**2 - 8 * a1 * a3 * v1 * v4 + D
    disc = sp.expand(sp.discriminant(sp.Poly(io, v4).as_expr(), v4))
    inner = sp.expand(-disc / 4)
    want = A * B * v1**4 + (A * D + B * C - 16 * a1**2 * a3**2) * v1**2 + C * D
    if sp.expand(inner - want) != 0:
        raise RuntimeError(f"the discriminant came out as {disc}")
    return {"d2": d2, "cos_mu": cos_mu, "dcos": dcos, "dcos_v": dcos_v, "disc": disc,
            "disc_inner": want}


def _tex(lhs: str, rhs: sp.Expr | str) -> str:
    return f"{lhs} = {rhs if isinstance(rhs, str) else sp.latex(rhs)}"


def _poly_tex(expr: sp.Expr, var: sp.Symbol) -> str:
    """A polynomial in ``var`` printed by sympy term by term, highest power first, each
    coefficient in parentheses when it is a sum."""
    parts = []
    for (k,), coef in sp.Poly(expr, var).terms():
        c = sp.latex(coef, order="lex")
        c = f"\\left({c}\\right)" if isinstance(coef, sp.Add) else c
        mono = "" if k == 0 else sp.latex(var**k)
        parts.append(f"{c} {mono}".strip())
    return " + ".join(parts).replace("+ -", "- ")


@functools.cache
def latex_blocks() -> dict[str, str]:
    """Display LaTeX of the page's equations, printed from `derivations`."""
    d = derivations()
    th2, th3 = sp.symbols(r"\theta_2 \theta_3")
    ma = a3 * sp.sin(th3) / (a1 * sp.sin(th2))
    x13 = sp.Symbol("x_{13}")
    return {
        "tex_diagonal": _tex("d^{2}", d["d2"]),
        "tex_cos_mu": _tex(r"\cos\mu", d["cos_mu"]),
        "tex_dcos_mu": _tex(r"\frac{d\cos\mu}{d\theta_{1}}", d["dcos"]),
        "tex_dcos_mu_v": _tex(r"\frac{d\cos\mu}{d\theta_{1}}", d["dcos_v"]),
        "tex_ma": _tex(r"\mathrm{MA} = \frac{\dot{\theta}_{1}}{\dot{\theta}_{4}}", ma),
        "tex_ma_centres": _tex(r"\mathrm{MA}", sp.latex(sp.together(1 - a4 / x13),
                                                           order="old")),
        "tex_discriminant": _tex(r"\Delta(v_{1})",
                                 rf"-4\left[{_poly_tex(d['disc_inner'], v1)}\right]"),
        "tex_mu_theta3": r"\mu = \left|\theta_{3} - 180^\circ\right| "
                         r"\quad (\theta_{3} \in [0^\circ, 360^\circ))",
    }


def _deg180(t: float) -> float:
    """Degrees into (-180, 180]."""
    x = math.remainder(t, 360.0)
    return 180.0 if x == -180.0 else x


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    v: dict[str, Any] = dict(latex_blocks())
    lk = Linkage(*TABLE1_LENGTHS)
    st = analyze(lk, 45.0)
    x13 = st.icv["P13"][0]
    v.update({
        "mu_45": pose_extras(lk, 45.0).transmission,
        "theta3_45": st.theta[3],
        "ratio41_45": st.ratios[4, 1],
        "ma_45": 1.0 / st.ratios[4, 1],
        "x13_45": x13,
        "ma_centres_45": (x13 - lk.a4) / x13,
        "ma_sines_45": lk.a3 * math.sin(math.radians(st.theta[3]))
        / (lk.a1 * math.sin(math.radians(st.theta[2]))),
        "mu_plus_45": pose_extras(lk, 45.0, mode="plus").transmission,
    })
    for key, lengths in (("drag", TABLE1_LENGTHS), ("cr", CRANK_ROCKER)):
        ex = transmission_extrema(Linkage(*lengths))
        lo = min(ex, key=lambda e: e.transmission)
        hi = max(ex, key=lambda e: e.transmission)
        v.update({f"{key}_mu_min": lo.transmission, f"{key}_mu_min_theta1": lo.theta1,
                  f"{key}_mu_max": hi.transmission, f"{key}_mu_max_theta1": hi.theta1})
    # the crank-rocker's closed forms: d = a4 - a1 at theta1 = 0, a4 + a1 at 180
    b1, b2, b3, b4 = (sp.Integer(int(x)) for x in CRANK_ROCKER)
    cos_lo = (b2**2 + b3**2 - (b4 - b1) ** 2) / (2 * b2 * b3)
    cos_hi = (b2**2 + b3**2 - (b4 + b1) ** 2) / (2 * b2 * b3)
    v.update({"cr_d_min": float(b4 - b1), "cr_d_max": float(b4 + b1),
              "cr_cos_mu_min": sp.latex(cos_lo), "cr_cos_mu_max": sp.latex(cos_hi),
              "cr_mu_min_closed": math.degrees(math.acos(float(cos_lo))),
              "cr_mu_max_closed": math.degrees(math.acos(float(cos_hi)))})
    v.update(_toggles(Linkage(*CRANK_ROCKER)))
    v.update(_limits(Linkage(*TRIPLE_ROCKER)))
    for cls, lengths in CLASS_EXAMPLES.items():
        key = cls.replace("-", "_")
        lim = limits(Linkage(*lengths))
        v[f"circuits_{key}"] = lim.circuits
        v[f"intervals_{key}"] = len(lim.intervals)
        v[f"links_{key}"] = ", ".join(f"{x:g}" for x in lengths)
        v[f"range_{key}"] = _range_text(lim.intervals)
    return v


def _range_text(intervals: tuple[tuple[float, float], ...]) -> str:
    if intervals == ((-180.0, 180.0),):
        return "full turn"
    return " and ".join(f"[{lo:.2f}°, {hi:.2f}°]".replace("-", "−") for lo, hi in intervals)


def _toggles(lk: Linkage) -> dict[str, Any]:
    """The crank-rocker's two toggle poses (input and coupler collinear, the output at rest):
    P23 at a1 + a2 (extended) or a2 - a1 (folded) from P14, by the law of cosines in the
    triangle P14 P23 P34; analyzed for their ratio and transmission angle."""
    b1, b2, b3, b4 = lk.a
    out = {}
    for key, r in (("ext", b1 + b2), ("fold", b2 - b1)):
        c = (r * r + b4 * b4 - b3 * b3) / (2 * r * b4)  # angle of P23 at P14
        phi = math.degrees(math.acos(c))
        # mode minus: P23 below the line P14-P12 seen from P12 -> the lower intersection
        for sign in (1.0, -1.0):
            theta1 = sign * phi if key == "ext" else _deg180(sign * phi + 180.0)
            st = analyze(lk, theta1)
            if abs(math.sin(math.radians(st.theta[2]))) < 1e-9:
                break
        else:  # pragma: no cover - the geometry guarantees one of the two
            raise RuntimeError("no toggle pose found")
        out[f"toggle_{key}_theta1"] = _deg180(st.theta[1])
        out[f"toggle_{key}_theta4"] = st.theta[4]
        out[f"toggle_{key}_ratio"] = st.ratios[4, 1]
        out[f"toggle_{key}_mu"] = pose_extras(lk, st.theta[1]).transmission
    out["toggle_swing"] = abs(_deg180(out["toggle_ext_theta4"] - out["toggle_fold_theta4"]))
    return out


def _limits(lk: Linkage) -> dict[str, Any]:
    """The triple-rocker's limit positions from the discriminant, beside range_of_motion."""
    c4, c2, c0 = discriminant_coefficients(lk)
    lim = limits(lk)
    (lo, hi), = lk.range_of_motion(1)
    wr = [r for r in sp.Poly([c4, c2, c0], w).nroots() if abs(sp.im(r)) < 1e-12]
    wpos = max(float(sp.re(r)) for r in wr)
    return {
        "tr_c4": c4, "tr_c2": c2, "tr_c0": c0,
        "tr_w": wpos,
        "tr_v1": math.sqrt(wpos),
        "tr_limit": max(lim.positions),
        "tr_range_hi": hi,
        "tr_mu_at_limit": pose_extras(lk, hi).transmission,
        "tr_circuits": lim.circuits,
        "tr_disc_at_0": -4 * c0,
    }
