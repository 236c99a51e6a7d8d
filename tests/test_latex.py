"""The LaTeX of every derived equation: printed from sympy expressions (issue 10), KaTeX-safe,
and broken into aligned lines so no display line is too wide (issue 14)."""

from __future__ import annotations

import random
import re

import pytest
import sympy as sp

from fourbar import symbolic
from fourbar.symbolic import render as L
from fourbar.symbolic.symbols import expand_factors, pm

#: Control words a display may use (all in KaTeX); anything else fails the test.
KATEX_WORDS = {"frac", "dot", "ddot", "theta", "varphi", "left", "right", "tag", "begin", "end",
               "quad",
               "cos", "sin", "sqrt", "pm", "pi", "partial", "iff", "text"}
#: The widest display line allowed, in the rendered characters of render.width.
LIMIT = 70


def _lines(tex: str) -> list[str]:
    return tex.split(r"\\")


@pytest.mark.parametrize("eq_id", symbolic.ids())
def test_latex_is_katex_safe(eq_id):
    tex = symbolic.latex(eq_id)
    assert r"\label" not in tex and r"\eqref" not in tex
    depth = 0
    for c in tex:
        depth += {"{": 1, "}": -1}.get(c, 0)
        assert depth >= 0, eq_id
    assert depth == 0, eq_id
    words = set(re.findall(r"\\([A-Za-z]+)", tex))
    assert words <= KATEX_WORDS, (eq_id, words - KATEX_WORDS)
    assert tex.count(r"\begin{aligned}") == tex.count(r"\end{aligned}") <= 1
    if r"\\" in tex:  # a line break only inside aligned
        assert r"\begin{aligned}" in tex
    if eq_id != "coef":
        number = symbolic.equations()[eq_id]["number"]
        assert tex.count(r"\tag{") == 1 and tex.endswith(rf"\tag{{{number}}}")


@pytest.mark.parametrize("eq_id", symbolic.ids())
def test_display_lines_are_bounded(eq_id):
    widths = [L.width(line) for line in _lines(symbolic.latex(eq_id))]
    assert max(widths) <= LIMIT, (eq_id, widths)


def test_long_equations_are_broken():
    for eq_id in ("eq32", "eq40", "eq42", "eq43", "eq44", "eq45", "eq46", "eq22"):
        tex = symbolic.latex(eq_id)
        assert tex.startswith(r"\begin{aligned}") and len(_lines(tex)) >= 2, eq_id
    # Eq. (22) flattened: no fraction inside a fraction's numerator or denominator
    tex22 = symbolic.latex("eq22")
    assert r"\frac{P_{13}}{P_{13} - a_{4}}" in tex22


def test_width_estimate():
    assert L.width("a + b") == 4
    assert L.width(r"\frac{a + b}{c}") == L.width("a + b") or L.width(r"\frac{a+b}{c}") <= 5
    assert L.width(r"v_{1}^{2}") < L.width("v12")


def test_break_sum():
    terms = [(1, f"x_{{{k}}}") for k in range(40)]
    out = L.break_sum(terms)
    assert out.startswith(r"\begin{aligned}") and out.endswith(r"= 0\end{aligned}")
    assert all(L.width(line) <= L.MAX_WIDTH for line in out.split(r"\\"))
    assert L.break_sum(terms[:3]) == "x_{0} + x_{1} + x_{2} = 0"


@pytest.fixture(scope="module")
def records():
    from fourbar.symbolic.derive import derive_all

    return {r.id: r for r in derive_all()}


def _key(z: complex) -> tuple[float, float]:
    return (round(z.real, 12), z.imag)


def _value(e, pt):
    return complex(sp.N(expand_factors(e).doit().subs(pt), 30))


def test_displays_equal_the_derived_expressions(records):
    """The expression each display was printed from equals the derived equation (tested on
    the expressions, at random rational points and both branches of +-)."""
    rng = random.Random(5)
    shown = [r for r in records.values() if r.display is not None]
    assert {r.id for r in shown} >= {"eq1", "eq3", "eq13", "eq14", "eq22", "eq33", "eq34",
                                     "eq36", "eq37", "eq38", "eq41"}
    for r in shown:
        dl, dr, where = r.display
        dl, dr = dl.subs(where), dr.subs(where)
        syms = sorted((dl.free_symbols | dr.free_symbols | r.lhs.free_symbols
                       | r.rhs.free_symbols) - {pm}, key=lambda s: s.name)
        for _ in range(3):
            pt = {s: sp.Rational(rng.randint(11, 97), rng.randint(7, 13)) for s in syms}
            signs = (1, -1) if pm in dr.free_symbols | r.rhs.free_symbols else (1,)
            for a, b in ((dl, r.lhs), (dr, r.rhs)):
                # the two roots of a +- as a set
                va = sorted((_value(a, {**pt, pm: s}) for s in signs), key=_key)
                vb = sorted((_value(b, {**pt, pm: s}) for s in signs), key=_key)
                for x, y in zip(va, vb, strict=True):
                    assert abs(x - y) <= 1e-20 * (1 + abs(y)), (r.id, a, b)


def test_printer_keeps_the_paper_order():
    from fourbar.symbolic.symbols import k1, k2, k3, th1, th4, v1

    assert L.ptex(L.add(1, v1**2)) == "1 + v_{1}^{2}"
    assert L.equation(L.add(k1, k2 * sp.cos(th4), -k3 * sp.cos(th1)),
                      sp.cos(L.add(th4, -th1), evaluate=False)) == (
        r"k_{1} + k_{2} \cos\theta_{4} - k_{3} \cos\theta_{1} = "
        r"\cos\left(\theta_{4} - \theta_{1}\right)")
    assert L.ptex(L.add(v1, pm * sp.sqrt(v1 + 2))) == r"v_{1} \pm \sqrt{v_{1} + 2}"
