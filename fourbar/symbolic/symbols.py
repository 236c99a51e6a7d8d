"""Sympy symbols in the paper's notation, and the eight linear factors A1..D2 (Eq. 5).

Plain ASCII names are used for the symbols (``a1``, ``v1``, ``vd1`` for the dotted v_1,
``vdd1`` for the double-dotted v_1, ``th1``/``thd1``/``thdd1`` for theta_1 and its
derivatives); `LATEX_NAMES` maps each to the paper's LaTeX.
"""

from __future__ import annotations

import sympy as sp

a1, a2, a3, a4 = A_LEN = sp.symbols("a1:5", positive=True)
v1, v2, v3, v4 = V = sp.symbols("v1:5", real=True)
vd1, vd2, vd3, vd4 = VD = sp.symbols("vd1:5", real=True)
vdd1, vdd2, vdd3, vdd4 = VDD = sp.symbols("vdd1:5", real=True)
th1, th2, th3, th4 = TH = sp.symbols("th1:5", real=True)
thd1, thd2, thd3, thd4 = THD = sp.symbols("thd1:5", real=True)
thdd1, thdd2, thdd3, thdd4 = THDD = sp.symbols("thdd1:5", real=True)
k1, k2, k3, k4, k5 = K = sp.symbols("k1:6", real=True)
th2abs = sp.Symbol("th2abs", real=True)  # the paper's theta_2' of Eq. (3): absolute coupler angle
A1, A2, B1, B2, C1, C2, D1, D2 = FACTOR_SYMBOLS = sp.symbols("A1 A2 B1 B2 C1 C2 D1 D2")
A, B, C, D = PRODUCT_SYMBOLS = sp.symbols("A B C D")
t = sp.Symbol("t", real=True)
pm = sp.Symbol("pm")  # the +- of a quadratic's two roots (pm = +1 or -1)
ICV_NAMES = ("P12", "P13", "P14", "P23", "P24", "P34")
DIST: dict[tuple[str, str], sp.Symbol] = {
    (x, y): sp.Symbol(f"d_{x}{y}", real=True) for x in ICV_NAMES for y in ICV_NAMES if x != y
}
"""Directed distances d_XY between instant centres (Y minus X along their Aronhold-Kennedy line)."""
P13 = sp.Symbol("P13", real=True)  # x-coordinate of the instant centre P13 (Eqs. 22, 31)

FACTORS: dict[sp.Symbol, sp.Expr] = {
    A1: a1 - a2 - a3 + a4,
    A2: a1 + a2 - a3 + a4,
    B1: a1 - a2 + a3 + a4,
    B2: a1 + a2 + a3 + a4,
    C1: a1 - a2 + a3 - a4,
    C2: a1 + a2 + a3 - a4,
    D1: a1 + a2 - a3 - a4,
    D2: a1 - a2 - a3 - a4,
}
"""The linear factors of Eq. (5) in terms of the link lengths."""
PRODUCTS: dict[sp.Symbol, sp.Expr] = {A: A1 * A2, B: B1 * B2, C: C1 * C2, D: D1 * D2}
"""The products A = A1 A2, ..., D = D1 D2 of Eq. (5)."""


def _latex_names() -> dict[sp.Symbol, str]:
    names: dict[sp.Symbol, str] = {}
    for i in range(4):
        n = i + 1
        names[A_LEN[i]] = f"a_{{{n}}}"
        names[V[i]] = f"v_{{{n}}}"
        names[VD[i]] = rf"\dot{{v}}_{{{n}}}"
        names[VDD[i]] = rf"\ddot{{v}}_{{{n}}}"
        names[TH[i]] = rf"\theta_{{{n}}}"
        names[THD[i]] = rf"\dot{{\theta}}_{{{n}}}"
        names[THDD[i]] = rf"\ddot{{\theta}}_{{{n}}}"
    names[th2abs] = r"\varphi_{2}"
    for i, s in enumerate(K):
        names[s] = f"k_{{{i + 1}}}"
    for s in FACTOR_SYMBOLS:
        names[s] = f"{s.name[0]}_{{{s.name[1]}}}"
    for s in PRODUCT_SYMBOLS:
        names[s] = s.name
    for (x, y), s in DIST.items():
        names[s] = f"d_{{P_{{{x[1:]}}}P_{{{y[1:]}}}}}"
    names[P13] = "P_{13}"
    names[pm] = r"\pm"
    return names


LATEX_NAMES: dict[sp.Symbol, str] = _latex_names()
"""LaTeX for every symbol above (the paper's notation)."""

NAMESPACE: dict[str, sp.Basic] = {s.name: s for s in LATEX_NAMES}
"""Namespace for `sympy.sympify` of the strings stored in the cache and in
[`fourbar.paper.printed`][fourbar.paper.printed]."""
NAMESPACE["t"] = t


def expand_factors(expr: sp.Expr) -> sp.Expr:
    """Replace A..D and A1..D2 by their definitions in the link lengths (Eq. 5).

    ``xreplace`` (a plain tree walk: the keys are symbols, so it is what ``subs`` does here,
    without its per-node matching) and one expansion."""
    return sp.expand(sp.sympify(expr).xreplace(PRODUCTS).xreplace(FACTORS))


def half_angle(v: sp.Symbol) -> tuple[sp.Expr, sp.Expr]:
    """cos and sin of theta in terms of v = tan(theta/2) (tangent half-angle substitution)."""
    return (1 - v**2) / (1 + v**2), 2 * v / (1 + v**2)
