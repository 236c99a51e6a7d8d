"""Position level: Freudenstein's equation (1)-(4) and the six algebraic IO equations (5)-(10).

Everything is derived from the loop closure of the 4R chain

    a1 e^{i theta1} + a2 e^{i(theta1+theta2)} + a3 e^{i(theta1+theta2+theta3)} - a4 = 0,
    theta4 = theta1 + theta2 + theta3 - pi,

with P14 = (0, 0), P34 = (a4, 0) and v_i = tan(theta_i / 2).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from fourbar.symbolic import render as L
from fourbar.symbolic.record import Derived
from fourbar.symbolic.symbols import (
    FACTORS,
    PRODUCTS,
    A,
    B,
    C,
    D,
    V,
    a1,
    a2,
    a3,
    a4,
    k1,
    k2,
    k3,
    k4,
    k5,
    th1,
    th2abs,
    th4,
)

IO_NUMBER: dict[tuple[int, int], int] = {(1, 4): 5, (1, 2): 6, (1, 3): 7, (2, 3): 8, (2, 4): 9,
                                         (3, 4): 10}
"""IO equation number for each pair (i, j) of joint angles."""


def exact_configuration() -> tuple[dict[sp.Symbol, sp.Rational], dict[sp.Symbol, sp.Rational]]:
    """An exact rational configuration used to pick the true factor of a resultant.

    P12 = (3, 4), P23 = (11, 10), P34 = (35, 0): a = (5, 10, 26, 35). All directions are
    Pythagorean, so every v_i = sin/(1 + cos) is rational.
    """
    lengths = {a1: sp.Integer(5), a2: sp.Integer(10), a3: sp.Integer(26), a4: sp.Integer(35)}
    d1 = (sp.Rational(3, 5), sp.Rational(4, 5))            # P14 -> P12
    d2 = (sp.Rational(8, 10), sp.Rational(6, 10))          # P12 -> P23
    d3 = (sp.Rational(24, 26), sp.Rational(-10, 26))       # P23 -> P34
    d4 = (-d3[0], -d3[1])                                  # P34 -> P23

    def rel(p, q):  # direction q relative to p
        return (q[0] * p[0] + q[1] * p[1], q[1] * p[0] - q[0] * p[1])

    def v(d):
        return sp.nsimplify(d[1] / (1 + d[0]))

    vals = [v(d1), v(rel(d1, d2)), v(rel(d2, d3)), v(d4)]
    return lengths, dict(zip(V, vals, strict=True))


def freudenstein() -> tuple[Derived, Derived]:
    """Eqs. (1) and (2): Freudenstein's equation from |P23 - P12| = a2."""
    c1, s1, c4, s4 = sp.symbols("c1 s1 c4 s4")
    e = ((a4 + a3 * c4 - a1 * c1) ** 2 + (a3 * s4 - a1 * s1) ** 2 - a2**2) / (2 * a1 * a3)
    e = sp.expand(sp.expand(e).subs({s1**2: 1 - c1**2, s4**2: 1 - c4**2}))
    p = sp.Poly(e, c1, s1, c4, s4)
    const = sp.factor(p.coeff_monomial(1))
    kk2 = p.coeff_monomial(c4)
    kk3 = -p.coeff_monomial(c1)
    cross = (p.coeff_monomial(c1 * c4), p.coeff_monomial(s1 * s4))
    if cross != (-1, -1) or len(p.terms()) != 5:
        raise RuntimeError("Freudenstein derivation: unexpected terms")
    steps = [
        "Loop closure: |a4 + a3 e^{i th4} - a1 e^{i th1}|^2 = a2^2; expand, sin^2 = 1 - cos^2, "
        "divide by 2 a1 a3.",
        f"Constant term k1 = {sp.sstr(const)}; cos th4 term k2 = {kk2}; "
        f"cos th1 term -k3 = {-kk3}; cos th1 cos th4 + sin th1 sin th4 = cos(th4 - th1).",
    ]
    d_lhs = L.add(k1, k2 * sp.cos(th4), -k3 * sp.cos(th1))
    d_rhs = sp.cos(L.add(th4, -th1), evaluate=False)
    eq1 = Derived(
        "eq1", 1, "Freudenstein's input-output equation",
        k1 + k2 * sp.cos(th4) - k3 * sp.cos(th1), sp.cos(th4 - th1),
        L.tagged(L.equation(d_lhs, d_rhs), 1), steps, display=(d_lhs, d_rhs, {}),
    )
    eq2 = Derived(
        "eq2", 2, "Freudenstein parameters k1, k2, k3",
        sp.Tuple(k1, k2, k3), sp.Tuple(const, kk2, kk3),
        L.tagged(rf"k_{{1}} = {L.tex(const)}, \quad k_{{2}} = {L.tex(kk2)}, \quad "
                 rf"k_{{3}} = {L.tex(kk3)}", 2),
        steps,
    )
    return eq1, eq2


def freudenstein_coupler() -> tuple[Derived, Derived]:
    """Eqs. (3) and (4): the theta1 - phi2 equation, phi2 = theta1 + theta2 the absolute coupler
    angle (the paper's theta'_2)."""
    c1, s1, cp, spp = sp.symbols("c1 s1 cp sp")
    # a3 e^{i th4} = a1 e^{i th1} + a2 e^{i phi2} - a4  ->  |.|^2 = a3^2
    e = ((a1 * c1 + a2 * cp - a4) ** 2 + (a1 * s1 + a2 * spp) ** 2 - a3**2) / (2 * a1 * a2)
    e = sp.expand(sp.expand(e).subs({s1**2: 1 - c1**2, spp**2: 1 - cp**2}))
    p = sp.Poly(e, c1, s1, cp, spp)
    # e = cos(th1 - phi2) - kcp cos phi2 - k4 cos th1 - k5
    kcp = -p.coeff_monomial(cp)
    kk4 = -p.coeff_monomial(c1)
    kk5 = sp.factor(-p.coeff_monomial(1))
    if (p.coeff_monomial(c1 * cp), p.coeff_monomial(s1 * spp)) != (1, 1):
        raise RuntimeError("Eq. (3) derivation: unexpected terms")
    if sp.simplify(kcp - a4 / a1) != 0:
        raise RuntimeError("Eq. (3) derivation: cos phi2 coefficient is not a4/a1")
    steps = [
        "Loop closure: |a1 e^{i th1} + a2 e^{i phi2} - a4| = a3; expand, divide by 2 a1 a2.",
        f"cos phi2 coefficient = {kcp} (this is k2 of Eq. 2, not k1); "
        f"cos th1 coefficient k4 = {kk4}; constant k5 = {sp.sstr(kk5)}.",
    ]
    d_lhs = L.add(k2 * sp.cos(th2abs), k4 * sp.cos(th1), k5)
    d_rhs = sp.cos(L.add(th1, -th2abs), evaluate=False)
    eq3 = Derived(
        "eq3", 3, "Freudenstein equation between theta1 and the absolute coupler angle",
        k2 * sp.cos(th2abs) + k4 * sp.cos(th1) + k5, sp.cos(th1 - th2abs),
        L.tagged(L.equation(d_lhs, d_rhs), 3), steps, display=(d_lhs, d_rhs, {}),
    )
    eq4 = Derived(
        "eq4", 4, "Freudenstein parameters k4, k5",
        sp.Tuple(k4, k5), sp.Tuple(kk4, kk5),
        L.tagged(rf"k_{{4}} = {L.tex(kk4)}, \quad k_{{5}} = {L.tex(kk5)}", 4),
        steps,
    )
    return eq3, eq4


def _cleared(terms_x: sp.Expr, terms_y: sp.Expr, length: sp.Expr, w: sp.Expr) -> sp.Expr:
    """Numerator of X^2 + Y^2 - length^2 where X = terms_x / w, Y = terms_y / w, divided by
    the factor (1 + v_i^2)(1 + v_j^2) that it always carries."""
    num = sp.expand(terms_x**2 + terms_y**2 - length**2 * w**2)
    q, r = sp.div(num, w, *V)
    if r != 0:
        raise RuntimeError("tangent half-angle: the numerator does not carry (1+v_i^2)(1+v_j^2)")
    return sp.expand(q)


@cache
def loop_polynomials() -> dict[tuple[int, int], sp.Expr]:
    """The IO polynomials, each from one distance constraint of the loop closure.

    Adjacent pairs: (1,4): |P23 - P12| = a2 in the ground frame; (1,2): |P23 - P34| = a3;
    (2,3): in the coupler frame |a1 e^{-i th2} + a2 + a3 e^{i th3}| = a4;
    (3,4): in the output-link frame |a2 e^{-i th3} + a3 + a4 e^{-i th4}| = a1.
    Opposite pairs, through a diagonal of the quadrilateral: (1,3): |P34 - P12| computed in the
    triangles P14 P12 P34 and P12 P23 P34; (2,4): |P23 - P14| in P14 P12 P23 and P14 P34 P23.
    Each cos/sin is written as (1 - v^2)/w, 2v/w with w = 1 + v^2 and denominators cleared.
    """
    v1, v2, v3, v4 = V
    w1, w2, w3, w4 = (1 + v**2 for v in V)
    c1, s1 = 1 - v1**2, 2 * v1
    c2, s2 = 1 - v2**2, 2 * v2
    c3, s3 = 1 - v3**2, 2 * v3
    c4, s4 = 1 - v4**2, 2 * v4
    out = {}
    out[(1, 4)] = _cleared(a4 * w1 * w4 + a3 * c4 * w1 - a1 * c1 * w4,
                           a3 * s4 * w1 - a1 * s1 * w4, a2, w1 * w4)
    # P23 = P12 + a2 e^{i(th1+th2)}, relative to P34
    out[(1, 2)] = _cleared(a1 * c1 * w2 + a2 * (c1 * c2 - s1 * s2) - a4 * w1 * w2,
                           a1 * s1 * w2 + a2 * (s1 * c2 + c1 * s2), a3, w1 * w2)
    out[(2, 3)] = _cleared(a1 * c2 * w3 + a2 * w2 * w3 + a3 * c3 * w2,
                           -a1 * s2 * w3 + a3 * s3 * w2, a4, w2 * w3)
    out[(3, 4)] = _cleared(a2 * c3 * w4 + a3 * w3 * w4 + a4 * c4 * w3,
                           -a2 * s3 * w4 - a4 * s4 * w3, a1, w3 * w4)
    # diagonals: a1^2 + a4^2 - 2 a1 a4 cos th1 = a2^2 + a3^2 + 2 a2 a3 cos th3, and
    # a1^2 + a2^2 + 2 a1 a2 cos th2 = a3^2 + a4^2 + 2 a3 a4 cos th4
    out[(1, 3)] = sp.expand((a1**2 + a4**2 - a2**2 - a3**2) * w1 * w3
                            - 2 * a1 * a4 * c1 * w3 - 2 * a2 * a3 * c3 * w1)
    out[(2, 4)] = sp.expand((a1**2 + a2**2 - a3**2 - a4**2) * w2 * w4
                            + 2 * a1 * a2 * c2 * w4 - 2 * a3 * a4 * c4 * w2)
    return out


def resultant_check(pair: tuple[int, int], lengths: tuple[int, int, int, int] = (3, 7, 9, 11)
                    ) -> str:
    """Eliminate the middle angle of an opposite pair by a resultant (at integer lengths, which
    keeps it fast) and check that the diagonal IO polynomial divides it exactly."""
    v1, v2, _, _ = V
    loops = loop_polynomials()
    subs = dict(zip((a1, a2, a3, a4), lengths, strict=True))
    f, g, x = {(1, 3): ((1, 2), (2, 3), v2), (2, 4): ((1, 2), (1, 4), v1)}[pair]
    res = sp.Poly(sp.resultant(loops[f].subs(subs), loops[g].subs(subs), x))
    io = sp.Poly(loops[pair].subs(subs), *res.gens)
    _, rem = sp.div(res, io)
    if not rem.is_zero:
        raise RuntimeError(f"resultant check failed for {pair}")
    return (f"Cross-check by elimination: at a = {lengths}, the resultant of the IO equations "
            f"{f} and {g} with respect to {x} (bidegree {res.degree_list()}) is divisible by "
            f"this polynomial (bidegree {io.degree_list()}).")


@cache
def io_polynomials() -> dict[tuple[int, int], tuple[sp.Expr, list[str]]]:
    """All six IO polynomials in the lengths (not yet in A1..D2 form), with derivation steps."""
    out: dict[tuple[int, int], tuple[sp.Expr, list[str]]] = {}
    for pair, p in loop_polynomials().items():
        steps = [f"Distance constraint for the joint pair {pair} (see loop_polynomials), "
                 "tangent half-angle substitution, denominators (1+v_i^2)(1+v_j^2) cleared."]
        if pair in ((1, 3), (2, 4)):
            steps.append(resultant_check(pair))
        lengths, vals = exact_configuration()
        if sp.expand(p.subs(lengths).subs(vals)) != 0:
            raise RuntimeError(f"IO polynomial {pair} fails at the exact configuration")
        steps.append("Vanishes exactly at the rational configuration a = (5, 10, 26, 35), "
                     "P12 = (3, 4), P23 = (11, 10).")
        out[pair] = (p, steps)
    return out


def _match_factor(f: sp.Expr) -> tuple[int, sp.Symbol] | None:
    fe = sp.expand(f)
    for sym, val in FACTORS.items():
        if sp.expand(fe - val) == 0:
            return 1, sym
        if sp.expand(fe + val) == 0:
            return -1, sym
    return None


def to_factored(coeff: sp.Expr) -> sp.Expr:
    """Rewrite a coefficient (polynomial in a1..a4) as a product of A1..D2 where possible."""
    num, factors = sp.factor_list(coeff)
    out = sp.Integer(num)
    for f, e in factors:
        m = _match_factor(f)
        if m is None:
            out *= f**e
        else:
            out *= (m[0] * m[1]) ** e
    return out


@cache
def io_factored() -> dict[tuple[int, int], sp.Expr]:
    """The six IO equations in A1..D2 form, content removed, first term positive.
    Eq. (5) uses the products A, B, C, D.

    Kept in the package cache beside the derivations (same key: the derivation sources), so
    that another process needing only these (a lecture's values while a cold build's
    derivations run beside it) reads them instead of deriving them again; the entry is
    checked by its hash and by parsing back to polynomials in the paper's symbols."""
    from fourbar.symbolic import derivation_key
    from fourbar.symbolic.cache import load, store

    key = derivation_key()
    got = load("io", key, validate=_valid_io)
    if got is not None:
        return _io_parse(got)
    out = _io_factored_derived()
    store("io", key, {f"{i},{j}": sp.sstr(e) for (i, j), e in sorted(out.items())})
    return out


_LOOP_ORDER = ((1, 4), (1, 2), (2, 3), (3, 4), (1, 3), (2, 4))


def _valid_io(data) -> bool:
    """The shape of a cached `io_factored` (a damaged entry is derived again)."""
    if not (isinstance(data, dict) and set(data) == {f"{i},{j}" for i, j in IO_NUMBER}
            and all(isinstance(v, str) for v in data.values())):
        return False
    try:
        _io_parse(data)
    except (sp.SympifyError, SyntaxError, TypeError, ValueError):
        return False
    return True


def _io_parse(data: dict[str, str]) -> dict[tuple[int, int], sp.Expr]:
    from fourbar.symbolic.symbols import NAMESPACE

    out = {}
    for k, text in data.items():
        i, j = (int(x) for x in k.split(","))
        e = sp.sympify(text, locals=dict(NAMESPACE))
        if not e.free_symbols <= set(NAMESPACE.values()):
            raise ValueError(f"IO polynomial {k} has unknown symbols")
        out[(i, j)] = e
    return {pair: out[pair] for pair in _LOOP_ORDER}  # the order loop_polynomials makes


def _io_factored_derived() -> dict[tuple[int, int], sp.Expr]:
    """`io_factored`, derived (see there)."""
    out = {}
    for pair, (p, _) in io_polynomials().items():
        gens = (V[pair[0] - 1], V[pair[1] - 1])
        poly = sp.Poly(p, *gens)
        content = sp.gcd_list([c for c in poly.coeffs()])
        expr = sp.Integer(0)
        for monom, c in poly.terms():
            expr += to_factored(sp.cancel(c / content)) * gens[0] ** monom[0] * gens[1] ** monom[1]
        expr *= L.leading_sign(expr, gens)
        if pair == (1, 4):
            expr = sp.expand(expr).subs({v: k for k, v in PRODUCTS.items()})
        out[pair] = sp.expand(expr)
    return out


def io_equations() -> list[Derived]:
    """Eqs. (5)-(10) as `Derived` records."""
    recs = []
    for pair, expr in sorted(io_factored().items(), key=lambda kv: IO_NUMBER[kv[0]]):
        n = IO_NUMBER[pair]
        gens = (V[pair[0] - 1], V[pair[1] - 1])
        steps = io_polynomials()[pair][1] + [
            "Coefficients factored over Q and each linear factor matched to one of A1..D2; "
            "common content removed; sign fixed so the v_i^2 v_j^2 term is positive."]
        recs.append(Derived(
            f"eq{n}", n, f"Algebraic IO equation v{pair[0]}-v{pair[1]}",
            expr, sp.Integer(0), L.tagged(L.break_sum(L.poly_terms(expr, gens)), n), steps))
    return recs


def coefficient_definitions() -> Derived:
    """The definitions of A..D and A1..D2 that accompany Eq. (5)."""
    rows = []
    for prod, (f1, f2) in zip((A, B, C, D), [(k1_, k2_) for k1_, k2_ in
                                           zip(list(FACTORS)[0::2], list(FACTORS)[1::2],
                                               strict=True)], strict=True):
        rows.append(rf"{prod.name} &= {L.tex(f1)} {L.tex(f2)} = "
                    rf"\left({L.tex(FACTORS[f1])}\right)\left({L.tex(FACTORS[f2])}\right)")
    body = r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"
    syms = list(FACTORS)
    return Derived(
        "coef", 5, "Coefficients A = A1 A2, ..., D = D1 D2 of the IO equations",
        sp.Tuple(*syms), sp.Tuple(*[FACTORS[s] for s in syms]), body,
        ["Each linear factor is read off the factored coefficients of the derived Eq. (5)."])


def position_equations() -> list[Derived]:
    """Eqs. (1)-(10) and the coefficient definitions."""
    eq1, eq2 = freudenstein()
    eq3, eq4 = freudenstein_coupler()
    return [eq1, eq2, eq3, eq4, coefficient_definitions(), *io_equations()]
