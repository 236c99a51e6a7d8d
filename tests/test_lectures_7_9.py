"""Lectures 7-9 (issue 20): their named values against independent computations, and the
pages' conventions (every number by name, no prime for a rate)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from fourbar import Linkage, analyze
from fourbar.content.book import page_values

ROOT = Path(__file__).resolve().parents[1]
PAGES = {7: "07-transmission", 8: "08-coupler-curves", 9: "09-jerk"}


def text(n: int) -> str:
    return (ROOT / "lectures" / f"{PAGES[n]}.md").read_text(encoding="utf-8")


def values(n: int):
    return page_values(PAGES[n])


@pytest.mark.parametrize("n", sorted(PAGES))
def test_every_value_directive_is_a_name_of_the_page(n):
    found = re.findall(r"<!-- fourbar:value (.*?) -->", text(n), flags=re.S)
    assert len(found) > 20
    names = values(n)
    for args in found:
        expr = re.sub(r"\s+fmt=\S+\s*$", "", args).strip()
        assert re.fullmatch(r"[a-z][a-z0-9_]*", expr) and expr in names, expr


@pytest.mark.parametrize("n", sorted(PAGES))
def test_no_prime_for_a_rate(n):
    prose = re.sub(r"```.*?```", "", text(n), flags=re.S)
    assert not re.search(r"theta\d'|\\theta'_|\bf'|f''|θ[₀-₉]?′", prose)


@pytest.mark.parametrize("n", sorted(PAGES))
def test_each_page_has_exercises_a_problem_set_and_a_figure(n):
    t = text(n)
    assert t.count('!!! question "Exercise') >= 2
    assert t.count("<!-- fourbar:instructor -->") == t.count('!!! question "Exercise')
    assert re.search(r"<!-- fourbar:exercise [a-z-]+ level=[34] -->", t)
    assert "<!-- fourbar:figure " in t


def test_display_equations_are_printed_by_sympy():
    """Every display block of the three pages is a named tex_ value (no hand-typed LaTeX)."""
    for n in PAGES:
        blocks = re.findall(r"\$\$\n(.*?)\n\$\$", text(n), flags=re.S)
        assert blocks
        for b in blocks:
            assert re.fullmatch(r"<!-- fourbar:value tex_[a-z0-9_]+ -->", b.strip()), b


# -- Lecture 7 -----------------------------------------------------------------------------------

def test_lecture7_mechanical_advantage_three_ways():
    v = values(7)
    assert v["ma_45"] == pytest.approx(v["ma_centres_45"], rel=1e-12)
    assert v["ma_45"] == pytest.approx(v["ma_sines_45"], rel=1e-12)
    assert v["mu_45"] == pytest.approx(abs(v["theta3_45"] - 180.0), abs=1e-12)
    assert v["mu_45"] == v["mu_plus_45"]


def test_lecture7_closed_forms_and_toggles():
    v = values(7)
    assert v["cr_mu_min"] == pytest.approx(v["cr_mu_min_closed"], abs=1e-12)
    assert v["cr_mu_max"] == pytest.approx(v["cr_mu_max_closed"], abs=1e-12)
    lk = Linkage(2, 4, 5, 6)
    for key in ("ext", "fold"):
        st = analyze(lk, v[f"toggle_{key}_theta1"])
        assert abs(math.sin(math.radians(st.theta[2]))) < 1e-9  # input and coupler in line
        assert abs(st.omega[4]) < 1e-9
    # the rocker's swing between its toggles, from the output's range by another route:
    # the triangle P14 P23 P34 with |P14 P23| = a2 + a1 and a2 - a1
    a1, a2, a3, a4 = lk.a
    ang = [math.degrees(math.acos((a3**2 + a4**2 - r**2) / (2 * a3 * a4)))
           for r in (a1 + a2, a2 - a1)]
    assert v["toggle_swing"] == pytest.approx(abs(ang[0] - ang[1]), abs=1e-9)


def test_lecture7_limits_and_circuits():
    v = values(7)
    (_, hi), = Linkage(7, 13, 8, 16).range_of_motion(1)
    assert v["tr_limit"] == pytest.approx(hi, abs=1e-9)
    assert v["tr_mu_at_limit"] == pytest.approx(180.0, abs=1e-5)
    # 2 tan^-1(sqrt w) is the limit
    assert 2 * math.degrees(math.atan(v["tr_v1"])) == pytest.approx(hi, abs=1e-9)
    for cls in ("crank_rocker", "drag_link", "rocker_crank", "double_rocker"):
        assert v[f"circuits_{cls}"] == 2
    assert v["circuits_triple_rocker"] == 1


# -- Lecture 8 -----------------------------------------------------------------------------------

def test_lecture8_velocity_by_the_coupler_pole():
    v = values(8)
    assert v["cp_speed"] == pytest.approx(v["cp_speed_from_pole"], rel=1e-12)
    assert v["cp_dot_pole"] <= 1e-9 * v["cp_speed"] * v["cp_r24"]
    assert v["general_degree"] == 6 and v["mid_degree"] == 6


def test_lecture8_cusp_and_crossing():
    v = values(8)
    assert v["cusp_hessian"] < 1e-6 < v["other_hessian_min"]
    assert v["cusp_speed"] < 1e-5
    # Exercise 8.2: cos(phi2) from the printed fraction puts P23 at a3 from P34
    c = float(sp.sympify(v["ex82_cos"].replace("\\frac{5}{8}", "5/8")))
    p23 = 2.0 * np.array([c, math.sqrt(1 - c * c)])
    assert math.dist(p23, (6.0, 0.0)) == pytest.approx(5.0, abs=1e-12)


def test_lecture8_speed_extremes_against_a_finer_sampling():
    from fourbar.kinematics.extras import pose_extras

    v = values(8)
    lk = Linkage(5, 6, 8, 2)
    s = [math.hypot(*pose_extras(lk, t / 20, omega=10.0, coupler=(3.0, 1.0)).coupler.v)
         for t in range(-3600, 3601)]
    assert max(s) <= v["speed_max"] + 1e-9 and max(s) == pytest.approx(v["speed_max"], rel=1e-6)
    assert min(s) >= v["speed_min"] - 1e-9 and min(s) == pytest.approx(v["speed_min"], rel=1e-6)


# -- Lecture 9 -----------------------------------------------------------------------------------

def test_lecture9_jerk_three_ways():
    v = values(9)
    assert v["jerk4_45"] == pytest.approx(v["jerk4_freudenstein_45"], rel=1e-10)
    assert v["jerk4_45"] == pytest.approx(v["jerk4_fd_45"], rel=1e-6)
    assert v["ex91_sum"] == pytest.approx(v["ex91_jerk4"], rel=1e-10)
    assert (v["power_rho3"], v["power_rho4"]) == (5, 7)
    assert v["jerk4_min_20"] == pytest.approx(8 * v["jerk4_min"], rel=1e-10)
    assert v["jerk4_min_theta1_20"] == pytest.approx(v["jerk4_min_theta1"], abs=1e-9)
