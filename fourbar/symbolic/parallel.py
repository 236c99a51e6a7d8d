"""The coupler parallel to the x0-axis: conditions (33)-(38) of Table II."""

from __future__ import annotations

import sympy as sp

from fourbar.symbolic import render as L
from fourbar.symbolic.position import io_factored, to_factored
from fourbar.symbolic.record import Derived
from fourbar.symbolic.symbols import TH, V, a1, a3, pm


def condition1() -> tuple[Derived, Derived]:
    """Eqs. (33), (34): theta1 + theta2 = 2 pi, i.e. v1 + v2 = 0."""
    th1, th2 = TH[0], TH[1]
    v2_of = sp.tan((2 * sp.pi - th1) / 2)
    ok = sp.simplify(v2_of + sp.tan(th1 / 2)) == 0
    if not ok:
        raise RuntimeError("Eq. (34) derivation failed")
    steps = ["Coupler direction theta1 + theta2 = 2 pi (parallel to +x0): "
             "v2 = tan(pi - theta1/2) = -tan(theta1/2) = -v1."]
    s33, s34 = L.add(th1, th2), L.add(V[0], V[1])
    return (
        Derived("eq33", 33, "Condition 1, angles", th1 + th2, 2 * sp.pi,
                L.tagged(L.equation(s33, 2 * sp.pi), 33), steps, display=(s33, 2 * sp.pi, {})),
        Derived("eq34", 34, "Condition 1, algebraic", V[0] + V[1], sp.Integer(0),
                L.tagged(L.equation(s34, 0), 34), steps, display=(s34, sp.Integer(0), {})),
    )


def _quadratic_roots(f: sp.Expr, x: sp.Symbol, y: sp.Symbol) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(-b/2, b^2/4 - a c, a) of the quadratic a x^2 + b x + c in x (coefficients in y)."""
    p = sp.Poly(f, x)
    qa, qb, qc = (p.coeff_monomial(x**k) for k in (2, 1, 0))
    return sp.expand(-qb / 2), sp.expand(qb**2 / 4 - qa * qc), sp.expand(qa)


def eq35() -> Derived:
    """Eq. (35): v2 from Eq. (6), with the discriminant in A1..D2 form."""
    from fourbar.symbolic.symbols import expand_factors

    v1, v2 = V[0], V[1]
    f6 = io_factored()[(1, 2)]
    half_b, disc, lead = _quadratic_roots(f6, v2, v1)
    # factor the discriminant over the lengths and write each factor in A1..D2
    num, facs = sp.factor_list(expand_factors(disc))
    parts = []
    out = sp.Integer(num)
    for fac, e in facs:
        pf = sp.Poly(fac, v1)
        g = sum(to_factored(c) * v1**m[0] for m, c in pf.terms())
        parts.append(g)
        out *= g**e
    # sanity: same polynomial
    if sp.expand(expand_factors(out) - expand_factors(disc)) != 0:
        raise RuntimeError("Eq. (35) discriminant factorisation failed")
    rhs = (half_b + pm * sp.sqrt(out)) / lead
    sign = "-" if num < 0 else ""
    rad = sign + "".join(rf"\left({L.poly(p_, (v1,))}\right)" for p_ in parts)
    body = (rf"v_{{2}} = \frac{{{L.poly(half_b, (v1,))} \pm \sqrt{{{rad}}}}}"
            rf"{{{L.poly(lead, (v1,))}}}")
    steps = ["Eq. (6) is quadratic in v2: a v2^2 + b v2 + c = 0 with a = A1 B1 v1^2 + C1 D2, "
             "b = 8 a2 a4 v1, c = A2 B2 v1^2 + C2 D1; v2 = (-b/2 +- sqrt(b^2/4 - a c))/a.",
             f"b^2/4 - a c factors as {sp.sstr(out)}."]
    return Derived("eq35", 35, "v2 from the v1-v2 IO equation", v2, rhs,
                   L.tagged(body, 35), steps)


def condition2() -> list[Derived]:
    """Eqs. (36)-(38): the coupler ends at equal height, and v4 in terms of v1."""
    v1, v4 = V[0], V[3]
    th1, th4 = TH[0], TH[3]
    e36 = a1 * sp.sin(th1) - a3 * sp.sin(th4)
    e37 = a1 * 2 * v1 / (1 + v1**2) - a3 * 2 * v4 / (1 + v4**2)
    poly = sp.expand(sp.numer(sp.together(e37)) / -2)  # a1 v1 v4^2 - a3 (1+v1^2) v4 + a1 v1
    half_b, disc, lead = _quadratic_roots(poly, v4, v1)
    disc4 = sp.expand(4 * disc)
    rhs = (2 * half_b + pm * sp.sqrt(disc4)) / (2 * lead)
    if sp.expand(disc4 - (a3**2 * (1 + v1**2) ** 2 - 4 * a1**2 * v1**2)) != 0:
        raise RuntimeError("Eq. (38) discriminant")
    # printed as the paper arranges it: a3 (1 + v1^2) +- sqrt(a3^2 (v1^4 + 2 v1^2 + 1) - ...)
    rad = L.add(a3**2 * L.add(v1**4, 2 * v1**2, 1), -4 * a1**2 * v1**2)
    if sp.expand(rad - disc4) != 0:
        raise RuntimeError("Eq. (38) display radicand")
    show38 = L.add(a3 * L.add(1, v1**2), pm * sp.sqrt(rad)) / (2 * a1 * v1)
    body = L.equation(v4, show38)
    steps36 = ["Coupler parallel to x0: P12 and P23 have equal y0: a1 sin th1 = a3 sin th4."]
    s36 = L.add(a1 * sp.sin(th1), -a3 * sp.sin(th4))
    s37 = L.add(2 * a1 * v1 / L.add(1, v1**2), -2 * a3 * v4 / L.add(1, v4**2))
    zero = sp.Integer(0)
    return [
        Derived("eq36", 36, "Condition 2, angles", e36, zero,
                L.tagged(L.equation(s36, zero), 36), steps36, display=(s36, zero, {})),
        Derived("eq37", 37, "Condition 2, algebraic", e37, zero,
                L.tagged(L.equation(s37, zero), 37), steps36 + ["sin th = 2v/(1 + v^2)."],
                display=(s37, zero, {})),
        Derived("eq38", 38, "Condition 2 solved for v4", v4, rhs, L.tagged(body, 38),
                steps36 + ["Clear denominators: a1 v1 v4^2 - a3 (1 + v1^2) v4 + a1 v1 = 0; "
                           "quadratic formula; discriminant a3^2 (1 + v1^2)^2 - 4 a1^2 v1^2."],
                display=(v4, show38, {})),
    ]


def parallel_equations() -> list[Derived]:
    """Eqs. (33)-(38)."""
    return [*condition1(), eq35(), *condition2()]
