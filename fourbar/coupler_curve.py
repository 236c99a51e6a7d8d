"""The coupler curve as an algebraic curve: its implicit equation, degree and real singular
points, exactly (sympy, rational arithmetic; Lecture 8).

Derivation. Let P = (x, y) be the coupler point at (u, v) in the coupler's frame (origin P12,
x axis towards P23) and phi the coupler's absolute angle, c = cos phi, s = sin phi, R(phi) the
rotation. Then P12 = P - R (u, v) lies on the circle of radius a1 about P14 = (0, 0), and
P23 = P - R (u - a2, v) on the circle of radius a3 about P34 = (a4, 0):

    E1: |P - R (u, v)|^2 - a1^2 = 0,        E2: |P - P34 - R (u - a2, v)|^2 - a3^2 = 0.

Because |R w|^2 = |w|^2, both are *linear* in (c, s): E_k = p_k c + q_k s + r_k with p, q, r
polynomials in x, y. Eliminating c and s with c^2 + s^2 = 1 (the resultant of the two linear
forms and the circle; here Cramer's rule, c = Dc/D, s = Ds/D) leaves

    F(x, y) = Dc^2 + Ds^2 - D^2 = 0,

of degree 6 in general (D is quadratic, Dc and Ds cubic), the classical tricircular sextic of
Roberts and Chebyshev: its highest form is a multiple of (x^2 + y^2)^3. Its singular points
F = F_x = F_y = 0 in the finite plane (three for a general 4R coupler curve, real or complex)
are found exactly: their x coordinates are the common roots of the resultants Res_y(F, F_x)
and Res_y(F, F_y) (the gcd of two integer polynomials), their y coordinates likewise with x
and y exchanged, each isolated by sympy's real root isolation (certified intervals, refined to
50 digits) and paired where F, F_x and F_y vanish at that precision. The Hessian
H = F_xx F_yy - F_xy^2 tells a crunode (H < 0: two real branches cross), an acnode (H > 0: an
isolated real point) and a cusp (H = 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from fourbar.errors import FourbarError
from fourbar.linkage import Linkage

DIGITS = 50
"""Digits of the singular points' refinement."""
MAX_REACH = 1e3
"""How far from P12 a coupler point may be, in units of the linkage's size (the sum of its
lengths): exact arithmetic on a point a billion sizes away only produces huge integers.
"""


def exact(x: float):
    """A float as the exact rational of its shortest decimal form (0.3 -> 3/10)."""
    import sympy as sp

    if not math.isfinite(float(x)):
        raise FourbarError(f"{x!r} is not a finite number")
    return sp.Rational(repr(float(x)))


def implicit_equation(a1, a2, a3, a4, u, v):
    """F(x, y) of the module docstring as a sympy expression (any sympy numbers or symbols),
    with the intermediate D, Dc, Ds: ``(F, (D, Dc, Ds))``."""
    import sympy as sp

    x, y, c, s = sp.symbols("x y c s", real=True)

    def linear(px, py, wx, wy, r):
        # |P - R w|^2 - r^2 = |P|^2 + |w|^2 - r^2 - 2 P . (R w), linear in (c, s)
        dot = px * (wx * c - wy * s) + py * (wx * s + wy * c)
        return sp.expand(px**2 + py**2 + wx**2 + wy**2 - r**2 - 2 * dot)

    e1 = sp.Poly(linear(x, y, u, v, a1), c, s)
    e2 = sp.Poly(linear(x - a4, y, u - a2, v, a3), c, s)
    p1, q1, r1 = (e1.coeff_monomial(m) for m in (c, s, 1))
    p2, q2, r2 = (e2.coeff_monomial(m) for m in (c, s, 1))
    d = sp.expand(p1 * q2 - p2 * q1)
    dc = sp.expand(-r1 * q2 + r2 * q1)
    ds = sp.expand(-p1 * r2 + p2 * r1)
    return sp.expand(dc**2 + ds**2 - d**2), (d, dc, ds)


@dataclass(frozen=True)
class SingularPoint:
    """A real singular point (x, y) of the coupler curve, ``kind`` "crunode", "acnode" or
    "cusp"; ``hessian`` is F_xx F_yy - F_xy^2 there, relative to the second partials squared."""

    x: float
    y: float
    kind: str
    hessian: float


@dataclass(frozen=True)
class CouplerCurve:
    """What `coupler_curve` returns.

    Attributes
    ----------
    linkage, uv : the linkage and the coupler point (u, v)
    degree : int
        Total degree of F (6 for a general 4R coupler curve).
    terms : tuple of (i, j, int)
        F = sum c_ij x^i y^j with integer c_ij, primitive, the x^6 coefficient positive.
    factors : tuple of (str, int)
        The factorisation of F over the rationals (more than one factor: a degenerate curve,
        e.g. a circle when the point is a joint).
    singular : tuple of SingularPoint
        The real singular points in the finite plane, sorted by x then y.
    complex_singular : int
        How many singular points in the finite plane are not real.
    """

    linkage: Linkage
    uv: tuple[float, float]
    degree: int
    terms: tuple[tuple[int, int, int], ...]
    factors: tuple[tuple[str, int], ...]
    singular: tuple[SingularPoint, ...]
    complex_singular: int

    def evaluate(self, x: float, y: float) -> tuple[float, float]:
        """F(x, y) and the sum of the absolute values of its terms (the scale against which
        a residual is small), in floats, with F normalised by its largest coefficient."""
        big = max(abs(c) for _, _, c in self.terms)
        val = scale = 0.0
        for i, j, c in self.terms:
            t = (c / big) * x**i * y**j
            val += t
            scale += abs(t)
        return val, scale

    def to_dict(self) -> dict:
        """The JSON shape of ``fourbar curve --json``."""
        big = max(abs(c) for _, _, c in self.terms)
        return {
            "linkage": list(self.linkage.a),
            "coupler": list(self.uv),
            "degree": self.degree,
            "terms": [{"x": i, "y": j, "coefficient": str(c), "value": c / big}
                      for i, j, c in self.terms],
            "factors": [{"factor": f, "multiplicity": m} for f, m in self.factors],
            "singular_points": [{"x": p.x, "y": p.y, "kind": p.kind, "hessian": p.hessian}
                                for p in self.singular],
            "complex_singular_points": self.complex_singular,
        }


def _real_roots(poly) -> list:
    """Real roots of an integer polynomial, isolated exactly and refined to DIGITS digits."""
    import sympy as sp

    if poly.degree() <= 0:
        return []
    return [sp.Float(r.evalf(DIGITS + 10), DIGITS + 10) for r in sp.real_roots(poly)]


def _coordinate_roots(F, x, y):
    """The squarefree gcd of Res_y(F, F_x) and Res_y(F, F_y) as a polynomial in x (None if a
    resultant vanishes identically: F has a factor free of y or a repeated factor)."""
    import sympy as sp

    r1 = sp.Poly(sp.resultant(F, sp.diff(F, x), y), x)
    r2 = sp.Poly(sp.resultant(F, sp.diff(F, y), y), x)
    if r1.is_zero or r2.is_zero:
        return None
    g = sp.gcd(r1, r2)
    return sp.sqf_part(g) if g.degree() > 0 else g


def _singular_points(F, x, y) -> tuple[list[SingularPoint], int]:
    """Real singular points of F = 0 and the number of non-real ones (module docstring)."""
    import sympy as sp

    gx = _coordinate_roots(F, x, y)
    gy = _coordinate_roots(F, y, x)
    if gx is None or gy is None:
        raise FourbarError("the coupler curve is degenerate here (a repeated component or a "
                           "line): its singular points are not isolated")
    xs, ys = _real_roots(gx), _real_roots(gy)
    fx, fy = sp.diff(F, x), sp.diff(F, y)
    fxx, fyy, fxy = sp.diff(fx, x), sp.diff(fy, y), sp.diff(fx, y)
    funcs = [sp.lambdify((x, y), e, "mpmath") for e in (F, fx, fy, fxx, fyy, fxy)]
    poly = sp.Poly(F, x, y)
    import mpmath

    out = []
    with mpmath.workdps(DIGITS + 10):
        for x0 in xs:
            for y0 in ys:
                xm, ym = mpmath.mpf(str(x0)), mpmath.mpf(str(y0))
                size = sum(abs(c) * max(1, abs(xm), abs(ym)) ** sum(m)
                           for m, c in zip(poly.monoms(), poly.coeffs(), strict=True))
                f, gx_, gy_ = (abs(fn(xm, ym)) for fn in funcs[:3])
                if max(f, gx_, gy_) > size * mpmath.mpf(10) ** (-DIGITS + 5):
                    continue
                hxx, hyy, hxy = (fn(xm, ym) for fn in funcs[3:])
                h = hxx * hyy - hxy * hxy
                norm = hxx * hxx + hyy * hyy + 2 * hxy * hxy
                rel = h / norm if norm else mpmath.mpf(0)
                kind = ("cusp" if abs(rel) <= mpmath.mpf(10) ** (-DIGITS // 2)
                        else "crunode" if rel < 0 else "acnode")
                out.append(SingularPoint(float(xm), float(ym), kind, float(rel)))
    # every finite singular point has its x among the roots of gx: the others are complex
    n_all = gx.degree() if gx.degree() > 0 else 0
    return sorted(out, key=lambda p: (p.x, p.y)), max(n_all - len({p.x for p in out}), 0)


@lru_cache(maxsize=64)
def _curve(a: tuple[float, float, float, float], u: float, v: float) -> tuple:
    import sympy as sp

    x, y = sp.symbols("x y", real=True)
    exact_a = [exact(t) for t in a]
    a1, a2, _, a4 = exact_a
    uu, vv = exact(u), exact(v)
    if vv == 0 and uu in (0, a2):
        # a joint: P12 turns on its circle about P14, P23 on its circle about P34 (the
        # elimination degenerates: D vanishes identically and F is that circle squared)
        cx, r = (0, a1) if uu == 0 else (a4, exact_a[2])
        F = sp.expand((x - cx) ** 2 + y**2 - r**2)
    else:
        F, _ = implicit_equation(*exact_a, uu, vv)
        F = F.subs({sp.Symbol("x", real=True): x, sp.Symbol("y", real=True): y})
    poly = sp.Poly(F, x, y)
    _, poly = poly.primitive()
    if poly.LC() < 0:
        poly = -poly
    fl = sp.factor_list(poly.as_expr())
    factors = tuple((sp.sstr(f), int(m)) for f, m in fl[1])
    points, n_complex = ([], 0) if poly.total_degree() <= 2 else _singular_points(
        poly.as_expr(), x, y)
    terms = tuple(sorted(((int(i), int(j), int(c)) for (i, j), c in
                          zip(poly.monoms(), poly.coeffs(), strict=True)),
                         key=lambda t: (-(t[0] + t[1]), -t[0])))
    return poly.total_degree(), terms, factors, tuple(points), n_complex


def coupler_curve(linkage: Linkage, u: float, v: float) -> CouplerCurve:
    """The implicit coupler curve F(x, y) = 0 of the point (u, v) and its singular points.

    Lengths are taken as the exact rationals of their decimal forms (`exact`), so the
    polynomial and its singular points are those of exactly the linkage typed.

    Examples
    --------
    >>> cc = coupler_curve(Linkage(2, 5, 4, 6), 3.0, 2.0)
    >>> cc.degree
    6
    >>> [(round(p.x, 4), round(p.y, 4), p.kind) for p in cc.singular]
    [(6.0133, -1.1294, 'acnode')]
    """
    for name, t in (("u", u), ("v", v)):
        if not math.isfinite(float(t)):
            raise FourbarError(f"the coupler coordinate {name} must be a finite number")
        if abs(float(t)) > MAX_REACH * linkage.scale:
            raise FourbarError(f"the coupler coordinate {name} = {float(t):g} is more than "
                               f"{MAX_REACH:g} times the linkage's size from P12: give a point "
                               "nearer the coupler")
    deg, terms, factors, points, n_complex = _curve(tuple(float(t) for t in linkage.a),
                                                    float(u), float(v))
    return CouplerCurve(linkage, (float(u), float(v)), deg, terms, factors, points, n_complex)
