"""Issue 20: the implicit coupler curve and its singular points, checked by evaluating the
polynomial at coupler points traced by the linkage (to 1e-9 relative), by a Groebner-basis
elimination (another route to the same polynomial), and by the poses through each singular
point (two real poses: a crunode; complex ones: an acnode; one double pose: a cusp)."""

from __future__ import annotations

import json
import math

import pytest
import sympy as sp
from beyond_strategies import CLASSES, branch_samples, classed_linkages
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import joint_points

from fourbar import Linkage, analyze
from fourbar.cli import main
from fourbar.coupler_curve import coupler_curve

# coupler coordinates on a coarse grid of short decimals: exact rationals stay small
grid = st.integers(-12, 12).map(lambda k: k / 2)


def _traced(lk, u, v, n=60):
    """Coupler points of both modes along the input's range, from the angle conventions."""
    out = []
    for mode in ("minus", "plus"):
        for seg in branch_samples(lk, n, 1e-3):
            for t in seg:
                s = analyze(lk, t, 1, mode)
                b, c = joint_points(lk, [s.theta[i] for i in range(1, 5)])
                z = b + (c - b) / lk.a2 * complex(u, v)
                out.append((float(z.real), float(z.imag)))
    return out


def _shortish(lk: Linkage) -> Linkage:
    """The linkage with lengths rounded to one decimal (exact rationals of small height)."""
    return Linkage(*(round(x, 1) for x in lk.a))


@settings(max_examples=20)
@given(classed_linkages(), grid, grid)
def test_traced_points_lie_on_the_implicit_curve(lk, u, v):
    lk = _shortish(lk)
    if lk.grashof not in CLASSES or (v == 0 and u in (0.0, lk.a2)):
        return
    cc = coupler_curve(lk, u, v)
    assert cc.degree == 6
    for x, y in _traced(lk, u, v):
        val, scale = cc.evaluate(x, y)
        assert abs(val) <= 1e-9 * scale, (x, y, val, scale)


@pytest.mark.parametrize("lengths, uv", [((2, 4, 5, 6), (2, 1)), ((5, 6, 8, 2), (3, 1)),
                                         ((7, 13, 8, 16), (5, 4)), ((6, 2, 5, 4), (1, -1)),
                                         ((4, 6, 2, 5), (3, 2))])
def test_tricircular_sextic(lengths, uv):
    """The highest form is c (x^2 + y^2)^3, in every Grashof class."""
    cc = coupler_curve(Linkage(*lengths), *uv)
    top = {(i, j): c for i, j, c in cc.terms if i + j == 6}
    c = top[(6, 0)]
    assert top == {(6, 0): c, (4, 2): 3 * c, (2, 4): 3 * c, (0, 6): c}


def test_groebner_elimination_gives_the_same_polynomial():
    """Eliminate (c, s) from the two circle conditions and c^2 + s^2 = 1 by a lex Groebner
    basis: its element free of c and s is F up to a constant."""
    a1, a2, a3, a4, u, v = (sp.Integer(k) for k in (2, 4, 5, 6, 2, 1))
    x, y, c, s = sp.symbols("x y c s")

    def rot(wx, wy):
        return wx * c - wy * s, wx * s + wy * c

    r1 = rot(u, v)
    r2 = rot(u - a2, v)
    e1 = (x - r1[0]) ** 2 + (y - r1[1]) ** 2 - a1**2
    e2 = (x - a4 - r2[0]) ** 2 + (y - r2[1]) ** 2 - a3**2
    gb = sp.groebner([e1, e2, c**2 + s**2 - 1], c, s, x, y, order="lex")
    free = [g for g in gb.exprs if not g.has(c) and not g.has(s)]
    assert len(free) == 1
    cc = coupler_curve(Linkage(2, 4, 5, 6), 2, 1)
    X, Y = sp.symbols("x y")
    F = sum(k * X**i * Y**j for i, j, k in cc.terms)
    ratio = sp.cancel(sp.expand(free[0].subs({x: X, y: Y})) / F)
    assert ratio.is_number and ratio != 0


def _poses_through(lk: Linkage, x: float, y: float, u: float, v: float):
    """The coupler angles phi putting the point (u, v) at (x, y) with P12 on its circle: the
    line p c + q s + r = 0 of E1 (linear in c = cos phi, s = sin phi) met with the unit
    circle. Returns the line's distance from the origin (1: tangent) and the line of E2."""
    def line(px, py, wx, wy, rad):
        # |P - R w|^2 - rad^2 = |P|^2 + |w|^2 - rad^2 - 2 (px (wx c - wy s) + py (wx s + wy c))
        return (-2 * (px * wx + py * wy), -2 * (py * wx - px * wy),
                px * px + py * py + wx * wx + wy * wy - rad * rad)
    l1 = line(x, y, u, v, lk.a1)
    l2 = line(x - lk.a4, y, u - lk.a2, v, lk.a3)
    return l1, l2


@pytest.mark.parametrize("lengths, uv", [((2, 4, 5, 6), (2, 0)), ((7, 13, 8, 16), (5, 4)),
                                         ((2, 5, 4, 6), (3, 2)), ((5, 6, 8, 2), (3, 1)),
                                         ((4, 6, 2, 5), (3, 2)), ((6, 2, 5, 4), (1, -1))])
def test_singular_points_by_the_poses_through_them(lengths, uv):
    """At a double point both circle conditions are the same line in (c, s) (D = Dc = Ds = 0):
    every phi that puts P12 on its circle puts P23 on its circle too. The line cuts the unit
    circle twice (two real poses: a crunode), misses it (an acnode) or touches it (a cusp)."""
    lk = Linkage(*lengths)
    cc = coupler_curve(lk, *uv)
    assert cc.singular
    assert len(cc.singular) + cc.complex_singular == 3  # a general coupler curve's three
    for p in cc.singular:
        l1, l2 = _poses_through(lk, p.x, p.y, *uv)
        n1 = math.hypot(*l1)
        cross = [l1[0] * l2[1] - l1[1] * l2[0], l1[0] * l2[2] - l1[2] * l2[0],
                 l1[1] * l2[2] - l1[2] * l2[1]]
        assert max(map(abs, cross)) <= 1e-9 * (n1 + 1) * math.hypot(*l2)  # the same line
        # (at P14 with |(u, v)| = a1 every phi puts P12 on its circle: E1 vanishes, use E2)
        line = l1 if math.hypot(l1[0], l1[1]) >= math.hypot(l2[0], l2[1]) else l2
        dist = abs(line[2]) / math.hypot(line[0], line[1])
        want = "crunode" if dist < 1 - 1e-9 else "acnode" if dist > 1 + 1e-9 else "cusp"
        assert p.kind == want


def test_a_cusp_at_the_coupler_pole():
    """Put the coupler point on P24 (the coupler's instant centre) of one pose: the curve has
    a cusp there (within the rounding of the point's decimal coordinates)."""
    lk = Linkage(2, 4, 5, 6)
    s = analyze(lk, 60.0)
    b, c = complex(*s.icv["P12"]), complex(*s.icv["P23"])
    local = (complex(*s.icv["P24"]) - b) / ((c - b) / lk.a2)
    u, v = round(local.real, 6), round(local.imag, 6)
    cc = coupler_curve(lk, u, v)
    near = [p for p in cc.singular
            if math.hypot(p.x - s.icv["P24"][0], p.y - s.icv["P24"][1]) < 1e-3]
    assert len(near) == 1
    assert abs(near[0].hessian) < 1e-4  # a cusp, or a loop or isolated point as small


@pytest.mark.parametrize("uv, circle", [((0, 0), (0, 2)), ((4, 0), (6, 5))])
def test_a_joint_traces_its_circle(uv, circle):
    cc = coupler_curve(Linkage(2, 4, 5, 6), *uv)
    cx, r = circle
    assert cc.degree == 2 and cc.singular == ()
    assert sorted(cc.terms) == sorted([(2, 0, 1), (0, 2, 1), (1, 0, -2 * cx),
                                       (0, 0, cx * cx - r * r)] if cx else
                                      [(2, 0, 1), (0, 2, 1), (0, 0, -r * r)])


def test_parallelogram_curve_splits():
    """A parallelogram's coupler point translates on a circle (radius a1) on its parallelogram
    branch: that circle is a factor of F."""
    cc = coupler_curve(Linkage(2, 1, 2, 1), 0.5, 0.5)
    factors = [sp.sympify(f) for f, _ in cc.factors]
    x, y = sp.symbols("x y")
    # the point's circle: centre (u, v) rotated with the coupler's fixed direction phi = 0
    circle = sp.expand((x - sp.Rational(1, 2)) ** 2 + (y - sp.Rational(1, 2)) ** 2 - 4)
    assert any(sp.cancel(f / circle).is_number for f in
               (sp.sympify(str(f)).subs({sp.Symbol("x"): x, sp.Symbol("y"): y})
                for f in factors))


def test_cli_curve_json(capsys):
    assert main(["curve", "2", "4", "5", "6", "--coupler", "2", "0", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"linkage", "coupler", "degree", "terms", "factors", "singular_points",
                      "complex_singular_points"}
    assert d["degree"] == 6
    # the midpoint of the coupler passes through P14 = (0, 0) in two poses (see above)
    assert {"x": 0.0, "y": 0.0, "kind": "crunode"}.items() <= d["singular_points"][0].items()
    assert main(["curve", "2", "4", "5", "6", "--coupler", "2", "0"]) == 0
    out = capsys.readouterr().out
    assert "degree 6" in out and "crunode" in out


@pytest.mark.parametrize("args", [["2", "4", "5", "6"], ["2", "4", "5", "6", "--coupler", "1"],
                                  ["2", "4", "5", "x", "--coupler", "1", "1"],
                                  ["1", "1", "1", "9", "--coupler", "1", "1"],
                                  ["2", "4", "5", "6", "--coupler", "inf", "1"],
                                  ["2", "4", "5", "6", "--coupler", "1e300", "1"]])
def test_cli_curve_bad_input(args, capsys):
    try:
        code = main(["curve", *args])
    except SystemExit as e:
        code = e.code
    assert code == 2
    err = capsys.readouterr()
    assert err.out == "" and err.err.count("\n") == 1 and "Traceback" not in err.err
