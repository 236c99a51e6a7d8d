"""Lectures 4-6: their named values against independent computations, and the statements that
issue 11 found false, checked so that the old text or the old numbers would fail."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from fourbar import Linkage, analyze, sweep
from fourbar.content.book import lecture05, page_values
from fourbar.paper.printed import EQ29, EQ30, TABLE3

ROOT = Path(__file__).resolve().parents[1]
PAGES = {4: "04-instant-centres", 5: "05-extreme-ratios", 6: "06-acceleration"}


def text(n: int) -> str:
    return (ROOT / "lectures" / f"{PAGES[n]}.md").read_text(encoding="utf-8")


def values(n: int):
    return page_values(PAGES[n])


# -- issue 10: the pages name their numbers -------------------------------------------------------

@pytest.mark.parametrize("n", sorted(PAGES))
def test_every_value_directive_is_a_name_of_the_page(n):
    found = re.findall(r"<!-- fourbar:value (.*?) -->", text(n), flags=re.S)
    assert found
    names = values(n)
    for args in found:
        expr = re.sub(r"\s+fmt=\S+\s*$", "", args).strip()
        assert re.fullmatch(r"[a-z][a-z0-9_]*", expr) and expr in names, expr


def test_extremes_are_picked_by_kind_not_by_position(monkeypatch):
    lk = Linkage(5, 6, 8, 2)
    before = {k: lecture05.ratio_extreme(lk, "minus", k)["theta1"] for k in ("min", "max")}
    original = lecture05._extrema.__wrapped__

    def reversed_lists(lengths, omega1):
        out = original(lengths, omega1)
        modes = [{**m, "ratio_extrema": m["ratio_extrema"][::-1],
                  "alpha4_extrema": m["alpha4_extrema"][::-1]} for m in out["modes"][::-1]]
        return {**out, "modes": modes}

    monkeypatch.setattr(lecture05, "_extrema", reversed_lists)
    after = {k: lecture05.ratio_extreme(lk, "minus", k)["theta1"] for k in ("min", "max")}
    assert after == before
    # Table III's printed angles (the angle column is right): min -154.3136, max -11.7026
    assert before["min"] == pytest.approx(TABLE3[0]["theta1"], abs=5e-5)
    assert before["max"] == pytest.approx(TABLE3[1]["theta1"], abs=5e-5)


# -- Lecture 4 ---------------------------------------------------------------------------------

def test_line_ratios_equal_the_loop_closure():
    v = values(4)
    for ij in ("41", "12", "32", "43"):
        assert v[f"line_ratio_{ij}"] == pytest.approx(v[f"ratio_{ij}"], rel=1e-10)
    assert v["loop_sum_41"] == pytest.approx(v["ratio_41"], rel=1e-10)


def test_absolute_distances_cannot_give_the_printed_ratios():
    """The paper words (24)-(26) with absolute values; those give quotients in [0, 1]."""
    v = values(4)
    for name, printed in (("41", EQ29[0]["value"]), ("43", EQ29[3]["value"])):
        assert 0 <= v[f"abs_line_ratio_{name}"] <= 1 < printed
        assert round(v[f"line_ratio_{name}"], 4) == printed  # signed distances give them


def test_eq30_value_is_eq25_on_the_printed_table_entry():
    v = values(4)
    assert round(v["eq29_from_printed_table"], 4) == EQ30[(3, 2)]
    assert round(v["ratio_32"], 4) != EQ30[(3, 2)]


def test_exercise_43_by_hand_matches_the_instant_centre():
    v = values(4)
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 120.0)
    assert v["ex43_p13_by_hand"] == pytest.approx(st.icv["P13"][0], rel=1e-12)
    assert v["ex43_ratio_by_hand"] == pytest.approx(st.ratios[4, 1], rel=1e-10)


def test_lecture4_toggle_and_dead_centre_are_told_apart():
    t = text(4)
    assert "drag-link has no dead centres" not in t
    assert "a *toggle*" in t and "a *dead centre* of the input" in t
    assert "it repeated the table's error" not in t


# -- Lecture 5 ---------------------------------------------------------------------------------

def test_eq32_roots_in_u_by_sturm_counting():
    """numpy.roots' count of the eliminant's roots in u = v1^2, checked by Sturm sequences."""
    v = values(5)
    u = sp.Symbol("u")
    coeffs = lecture05.eq32_polynomial((5, 6, 8, 2))
    poly = sp.Poly([sp.Rational(c) for c in coeffs], u)
    assert poly.degree() == v["eq32_degree_u"] == 6
    assert poly.count_roots(0, None) == v["eq32_u_positive"] == 2
    assert poly.count_roots(None, 0) == v["eq32_u_negative"] == 2
    assert poly.degree() - poly.count_roots() == 2 * v["eq32_u_complex_pairs"] == 2


def test_eq32_positive_roots_are_the_extremes_found_by_another_method():
    """The positive u give the critical angles that `extrema` finds by its own resultant in
    z = exp(i theta1): the mode-minus extremes and their mirror images."""
    v = values(5)
    from_u = sorted(math.degrees(2 * math.atan(s * math.sqrt(x)))
                    for x in (v["eq32_u_small"], v["eq32_u_large"]) for s in (1, -1))
    lk = Linkage(5, 6, 8, 2)
    from_extrema = sorted(lecture05.ratio_extreme(lk, m, k)["theta1"]
                          for m in ("minus", "plus") for k in ("min", "max"))
    assert from_u == pytest.approx(from_extrema, abs=1e-6)


def test_ratio_decreases_along_each_ray_not_across_infinity():
    """Section 5.7: r = P13/(P13 - a4) decreases with P13 on each ray of the ground line; the
    larger P13 of the two extremes gives the larger ratio."""
    lk = Linkage(5, 6, 8, 2)
    states = [analyze(lk, x) for x in np.linspace(-179.5, 179.5, 360)]
    p13 = np.array([st.icv["P13"][0] for st in states])
    r = np.array([st.ratios[4, 1] for st in states])
    for ray in (p13 > lk.a[3], p13 < 0):
        order = np.argsort(p13[ray])
        assert np.all(np.diff(r[ray][order]) < 0)
    v = values(5)
    assert v["ratio_max_p13"] > v["ratio_min_p13"] and v["ratio_max"] > v["ratio_min"]
    assert "The largest \\(P_{13}\\) gives the smallest ratio" not in text(5)


def test_lecture5_does_not_attack_a_claim_the_paper_does_not_make():
    t = text(5)
    assert "count of six fits" not in t
    assert "cannot be the whole story" not in t
    assert "each mode has <!-- fourbar:value eq32_real_per_mode fmt=d --> real" in t


def test_explorer_angle_in_the_explorers_range():
    v = values(5)
    assert v["ratio_max_theta1_slider"] == pytest.approx(v["ratio_max_theta1"] + 360.0)
    assert 0 <= v["ratio_max_theta1_slider"] < 360


# -- Lecture 6 ---------------------------------------------------------------------------------

def test_third_derivative_needs_the_fifth_power_of_F4():
    """sympy's own idiff (a route independent of lecture06's) on a generic curve F(x, y) = 0:
    d3y/dx3 has F_y^5 in its reduced denominator, not F_y^4."""
    from fourbar.content.book.lecture06 import jerk_clearing_power

    x, y = sp.symbols("x y")
    F = x**3 * y + y**4 + 2 * x * y**2 + x + 3
    d3 = sp.cancel(sp.together(sp.idiff(F, y, x, 3)))
    den, fy = sp.Poly(sp.denom(d3), x, y), sp.Poly(sp.diff(F, y), x, y)
    assert den.rem(fy**5).is_zero and not den.rem(fy**6).is_zero
    assert jerk_clearing_power() == 5
    assert "F_4^4" not in text(6)


def test_freudenstein_crank_rocker_value_is_the_toggle_acceleration_times_sin_theta3():
    v = values(6)
    lk = Linkage(2, 7, 6, 8)
    a1, a2, a3, _ = lk.a
    st = analyze(lk, v["eq39_toggle_theta1"], omega=10.0)
    b, c = np.array(st.icv["P12"]), np.array(st.icv["P23"])
    assert np.hypot(*c) == pytest.approx(a1 + a2, rel=1e-12)  # input and coupler in line
    assert np.linalg.norm(c - b) == pytest.approx(a2, rel=1e-12)
    assert abs(st.omega[4]) < 1e-9  # the output is at rest: a toggle
    formula = 10.0**2 * a1 * (a1 + a2) / (a2 * a3)  # Eq. (39), crank-rocker
    assert v["eq39_toggle_product"] == pytest.approx(formula, rel=1e-9)
    # the true largest output acceleration, by a dense sweep (independent of extrema)
    t = np.linspace(-180.0, 180.0, 36001)
    alpha4 = sweep(lk, t, omega=10.0).alpha[:, 3]
    assert v["eq39_crank_rocker_true"] == pytest.approx(alpha4.max(), rel=1e-5)
    assert alpha4.max() > formula


@pytest.mark.parametrize("n", sorted(PAGES))
def test_one_collapsed_source_aside_and_no_misprint_objectives(n):
    t = text(n)
    assert t.count('??? note "Checking the source') == 1
    assert "!!! warning" not in t
    objectives = t[t.index('!!! abstract "Learning objectives"'):].split("\n\n## ")[0]
    assert "misprint" not in objectives and "errata" not in objectives


@pytest.mark.parametrize("n", sorted(PAGES))
def test_no_prime_for_a_rate_or_a_theta1_derivative(n):
    prose = re.sub(r"```.*?```", "", text(n), flags=re.S)
    assert not re.search(r"theta\d'|\\theta'_|\bf'|f''", prose)


def test_lecture5_explorer_starts_at_the_named_maximum():
    """The explorer directive takes a number, not a name: keep it equal to the named value."""
    m = re.search(r"<!-- fourbar:explorer 5 6 8 2 theta1=(\S+) -->", text(5))
    assert m and float(m[1]) == round(values(5)["ratio_max_theta1"], 4)
