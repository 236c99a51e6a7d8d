"""Deterministic LaTeX rendering of the derived equations in the paper's notation.

Polynomials are printed term by term in one fixed order (see `monomial_key`), so the
same expression always gives the same bytes, whatever the hash seed.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter

from fourbar.symbolic.symbols import LATEX_NAMES, VD, VDD, pm

MAX_WIDTH = 60
"""Widest line of a display, in rendered characters (see `width`); longer sums are
broken into ``aligned`` lines at top-level + and - (issue 14)."""


def tex(expr: sp.Expr) -> str:
    """sympy's LaTeX of ``expr`` with the paper's symbol names."""
    return sp.latex(sp.sympify(expr), symbol_names=LATEX_NAMES)


class PaperPrinter(LatexPrinter):
    """sympy's LaTeX printer in the paper's notation and term order.

    Sums built by `add` keep their order, so ``1 + v_i^2`` is not turned into
    ``v_i^2 + 1``; other sums and products use sympy's order; ``cos theta`` of a bare symbol is
    printed without parentheses; a term carrying the symbol ``pm`` gets a leading ``\\pm``."""

    def __init__(self, settings: dict | None = None) -> None:
        base = {"symbol_names": LATEX_NAMES, "order": "none"}
        base.update(settings or {})
        super().__init__(base)

    def _print_Mul(self, expr, **kw):  # noqa: N802 (sympy's printer protocol)
        order = self._settings["order"]
        self._settings["order"] = None
        try:
            return super()._print_Mul(expr, **kw)
        finally:
            self._settings["order"] = order

    def _trig(self, name: str, expr) -> str:
        (arg,) = expr.args
        if arg.is_Symbol:
            return rf"\{name}{self._print(arg)}"
        return rf"\{name}\left({self._print(arg)}\right)"

    def _print_cos(self, expr, **kw):  # noqa: N802
        return self._trig("cos", expr)

    def _print_sin(self, expr, **kw):  # noqa: N802
        return self._trig("sin", expr)

    def _print_Derivative(self, expr, **kw):  # noqa: N802
        """d f / d x of an undefined function as the paper writes it: a partial derivative
        of the function's name, without its argument list."""
        f = expr.expr
        name = f.func.__name__ if isinstance(f, sp.core.function.AppliedUndef) else self._print(f)
        (var, n), = expr.variable_count
        power = "" if n == 1 else f"^{{{n}}}"
        return rf"\frac{{\partial{power} {name}}}{{\partial {self._print(var)}{power}}}"

    def _print_Add(self, expr, order=None):  # noqa: N802
        out = ""
        # a sum built by add() keeps its order; any other is put in sympy's reading order
        args = list(expr.args) if isinstance(expr, OrderedAdd) else expr.as_ordered_terms()
        for i, term in enumerate(args):
            if pm in term.free_symbols and term.is_Mul:
                body = self._print(sp.Mul(*[f for f in term.args if f != pm]))
                out += rf" \pm {body}"
                continue
            if term.could_extract_minus_sign():
                body, sign = self._print(-term), "-"
            else:
                body, sign = self._print(term), "+"
            if term.is_Add:
                body = rf"\left({body}\right)"
            out += (("- " if sign == "-" else "") + body) if i == 0 else f" {sign} {body}"
        return out.strip()


def ptex(expr: sp.Expr) -> str:
    """LaTeX of ``expr`` by `PaperPrinter`."""
    return PaperPrinter().doprint(expr)


class OrderedAdd(sp.Add):
    """A sum whose terms print in the order given (its value is the plain sum)."""


def add(*terms: sp.Expr) -> sp.Expr:
    """A sum that keeps its terms in this order when printed (value unchanged)."""
    return OrderedAdd(*[sp.sympify(t) for t in terms], evaluate=False)


def equation(lhs: sp.Expr, rhs: sp.Expr) -> str:
    """``lhs = rhs`` printed by `PaperPrinter`."""
    return f"{ptex(lhs)} = {ptex(rhs)}"


_WORD_WIDTH = {"cos": 3.0, "sin": 3.0, "tan": 3.0, "quad": 1.0, "qquad": 2.0, ",": 0.2,
               ";": 0.3, "!": 0.0, "left": 0.0, "right": 0.0, "pm": 2.0, "partial": 1.0,
               "displaystyle": 0.0}
"""Glyph widths (in em-ish characters) of TeX control words that are not one glyph wide."""


def _group(t: str, i: int) -> tuple[str, int]:
    """The braced group (or single character/command) starting at ``t[i]``; (text, next i)."""
    while i < len(t) and t[i] == " ":
        i += 1
    if i >= len(t):
        return "", i
    if t[i] == "{":
        depth, j = 0, i
        while j < len(t):
            depth += {"{": 1, "}": -1}.get(t[j], 0)
            if depth == 0:
                return t[i + 1:j], j + 1
            j += 1
        raise ValueError(f"unbalanced braces in {t!r}")
    if t[i] == "\\":
        j = i + 1
        while j < len(t) and t[j].isalpha():
            j += 1
        return t[i:max(j, i + 2)], max(j, i + 2)
    return t[i], i + 1


def _width(t: str, scale: float) -> float:
    total, i = 0.0, 0
    while i < len(t):
        c = t[i]
        if c == "\\":
            j = i + 1
            while j < len(t) and t[j].isalpha():
                j += 1
            word = t[i + 1:j] if j > i + 1 else t[i + 1:i + 2]
            i = j if j > i + 1 else i + 2
            if word == "frac":
                a, i = _group(t, i)
                b, i = _group(t, i)
                inner = scale if scale == 1.0 else scale * 0.8
                total += max(_width(a, inner), _width(b, inner)) + 0.4 * scale
            elif word in ("dot", "ddot", "text", "mathrm", "operatorname"):
                a, i = _group(t, i)
                total += _width(a, scale)
            elif word == "sqrt":
                a, i = _group(t, i)
                total += _width(a, scale) + scale
            elif word in ("begin", "end", "tag"):
                _, i = _group(t, i)
            elif word in ("left", "right"):
                total += 0.4 * scale
                i += 1 if i < len(t) and t[i] != "\\" else 0
            else:
                total += _WORD_WIDTH.get(word, 1.0) * scale
        elif c in "_^":
            a, i = _group(t, i + 1)
            total += _width(a, scale * 0.7)
        elif c == "{":
            a, i = _group(t, i)
            total += _width(a, scale)
        elif c in "+-=":
            total += 2.0 * scale
            i += 1
        elif c in " &}":
            i += 1
        else:
            total += scale
            i += 1
    return total


def width(line: str) -> int:
    """Rough rendered width of one display line, in character widths: a glyph counts 1, a
    sub- or superscript 0.7, a fraction its wider part, + - = with their spaces 2."""
    return round(_width(line, 1.0))


def break_sum(terms: list[tuple[int, str]], lhs: str = "", rhs: str = "0",
              limit: int = MAX_WIDTH) -> str:
    """``lhs = sum of terms = rhs`` on one line if it fits in ``limit``, else an ``aligned``
    block broken before top-level + and - signs, continuation lines indented."""
    one = (f"{lhs} = " if lhs else "") + _join(terms) + (f" = {rhs}" if rhs != "" else "")
    if width(one) <= limit:
        return one
    lines, cur = [], []
    for t in terms:
        trial = _join(cur + [t]) if not lines else _join([(1, "")] + cur + [t])
        if cur and width(trial) > limit - 4:
            lines.append(cur)
            cur = []
        cur.append(t)
    lines.append(cur)
    out = []
    for k, ln in enumerate(lines):
        body = _join(ln) if k == 0 else _join([(1, "")] + ln).lstrip()
        if k == 0:
            out.append((f"{lhs} &= " if lhs else "& ") + body)
        else:
            out.append(r"&\quad " + body)
    if rhs != "":
        out[-1] += f" = {rhs}"
    return r"\begin{aligned}" + r" \\ ".join(out) + r"\end{aligned}"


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
    return _join(poly_terms(expr, gens))


def poly_terms(expr: sp.Expr, gens: tuple[sp.Symbol, ...]) -> list[tuple[int, str]]:
    """The (sign, LaTeX) terms of `poly`."""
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
    return terms


def grouped(expr: sp.Expr, outer: tuple[sp.Symbol, ...], inner: tuple[sp.Symbol, ...]) -> str:
    """A polynomial in the rates ``outer`` whose coefficients are polynomials in ``inner``:
    each coefficient is printed with `poly`, bracketed when it has several terms."""
    return _join(grouped_terms(expr, outer, inner))


def grouped_terms(expr: sp.Expr, outer: tuple[sp.Symbol, ...], inner: tuple[sp.Symbol, ...]
                  ) -> list[tuple[int, str]]:
    """The (sign, LaTeX) terms of `grouped`."""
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
    return terms


def leading_sign(expr: sp.Expr, gens: tuple[sp.Symbol, ...]) -> int:
    """Sign of the numeric factor of the first term in `poly` order."""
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


__all__ = ["MAX_WIDTH", "PaperPrinter", "VD", "add", "break_sum", "equation", "grouped",
           "grouped_terms", "leading_sign", "monomial_key", "poly", "poly_terms", "ptex", "ratio",
           "tagged", "tex", "width"]
