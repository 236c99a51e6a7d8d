"""Deterministic LaTeX rendering of the derived equations in the paper's notation.

Polynomials are printed term by term in one fixed order (see :func:`monomial_key`), so the
same expression always gives the same bytes, whatever the hash seed.
"""

from __future__ import annotations

import sympy as sp

from fourbar.symbolic.symbols import LATEX_NAMES, VD, VDD


def tex(expr: sp.Expr) -> str:
    """sympy's LaTeX of ``expr`` with the paper's symbol names."""
    return sp.latex(sp.sympify(expr), symbol_names=LATEX_NAMES)


def _weight(gen: sp.Symbol) -> int:
    if gen in VDD:
        return 2
    return 1


def monomial_key(monom: tuple[int, ...], gens: tuple[sp.Symbol, ...]) -> tuple:
    """Sort key: higher (derivative-weighted) degree first, pure powers before mixed terms,
    then exponents of the generators in the given order, largest first."""
    weight = sum(e * _weight(g) for e, g in zip(monom, gens, strict=True))
    distinct = sum(1 for e in monom if e)
    return (-weight, distinct, tuple(-e for e in monom))


def _monomial_tex(monom: tuple[int, ...], gens: tuple[sp.Symbol, ...]) -> str:
    parts = []
    for e, g in zip(monom, gens, strict=True):
        if e == 1:
            parts.append(LATEX_NAMES[g])
        elif e > 1:
            parts.append(f"{LATEX_NAMES[g]}^{{{e}}}")
    return " ".join(parts)


def _signed_coeff(coeff: sp.Expr) -> tuple[int, str, bool]:
    """Split a coefficient into (sign, LaTeX of its magnitude, is_one)."""
    coeff = sp.sympify(coeff)
    if coeff.is_Add:
        return 1, rf"\left({tex(coeff)}\right)", False
    num, rest = coeff.as_coeff_Mul()
    sign = -1 if num < 0 else 1
    mag = -coeff if sign < 0 else coeff
    if mag == 1:
        return sign, "1", True
    return sign, tex(mag), False


def _join(terms: list[tuple[int, str]]) -> str:
    out = ""
    for i, (sign, body) in enumerate(terms):
        if i == 0:
            out = ("-" if sign < 0 else "") + body
        else:
            out += (" - " if sign < 0 else " + ") + body
    return out or "0"


def poly(expr: sp.Expr, gens: tuple[sp.Symbol, ...]) -> str:
    """A polynomial in ``gens`` (coefficients in the lengths and A1..D2), one term per monomial."""
    p = sp.Poly(sp.expand(expr), *gens)
    terms = []
    for monom, coeff in sorted(p.terms(), key=lambda mc: monomial_key(mc[0], gens)):
        sign, ctex, one = _signed_coeff(sp.factor(coeff) if coeff.is_Add else coeff)
        mtex = _monomial_tex(monom, gens)
        if not mtex:
            body = ctex
        elif one:
            body = mtex
        else:
            body = f"{ctex} {mtex}"
        terms.append((sign, body))
    return _join(terms)


def grouped(expr: sp.Expr, outer: tuple[sp.Symbol, ...], inner: tuple[sp.Symbol, ...]) -> str:
    """A polynomial in the rates ``outer`` whose coefficients are polynomials in ``inner``:
    each coefficient is printed with :func:`poly`, bracketed when it has several terms."""
    p = sp.Poly(sp.expand(expr), *outer)
    terms = []
    for monom, coeff in sorted(p.terms(), key=lambda mc: monomial_key(mc[0], outer)):
        cp = sp.Poly(coeff, *inner)
        mtex = _monomial_tex(monom, outer)
        if len(cp.terms()) == 1:
            (cm, cc), = cp.terms()
            sign, ctex, one = _signed_coeff(cc)
            inner_m = _monomial_tex(cm, inner)
            pieces = [x for x in ((None if one else ctex), inner_m, mtex) if x]
            terms.append((sign, " ".join(pieces) or "1"))
        else:
            lead = sorted(cp.terms(), key=lambda mc: monomial_key(mc[0], inner))[0][1]
            sign = -1 if sp.sympify(lead).as_coeff_Mul()[0] < 0 else 1
            body = poly(sign * coeff, inner)
            terms.append((sign, rf"\left({body}\right) {mtex}"))
    return _join(terms)


def leading_sign(expr: sp.Expr, gens: tuple[sp.Symbol, ...]) -> int:
    """Sign of the numeric factor of the first term in :func:`poly` order."""
    p = sp.Poly(sp.expand(expr), *gens)
    monom, coeff = sorted(p.terms(), key=lambda mc: monomial_key(mc[0], gens))[0]
    return -1 if sp.sympify(coeff).as_coeff_Mul()[0] < 0 else 1


def ratio(num: sp.Expr, den: sp.Expr, gens: tuple[sp.Symbol, ...],
          num_extra: str = "", den_extra: str = "") -> str:
    """``num/den`` as a fraction of two polynomials, the overall sign pulled out front, so
    that both printed polynomials start with a positive term. ``*_extra`` are LaTeX factors
    appended to numerator and denominator (e.g. ``(1 + v_1^2)``)."""
    sn, sd = leading_sign(num, gens), leading_sign(den, gens)
    ntex, dtex = poly(sn * num, gens), poly(sd * den, gens)
    if num_extra:
        ntex = rf"\left({ntex}\right){num_extra}"
    if den_extra:
        dtex = rf"\left({dtex}\right){den_extra}"
    sign = "-" if sn * sd < 0 else ""
    return rf"{sign}\frac{{{ntex}}}{{{dtex}}}"


def tagged(body: str, number: int | str) -> str:
    """Append the paper's equation number."""
    return rf"{body} \tag{{{number}}}"


__all__ = ["tex", "poly", "grouped", "ratio", "tagged", "leading_sign", "monomial_key", "VD"]
