"""Lectures 1-3 and the overview: their named values against independent computations, and
the statements issue 11 found false, checked against the text (each fails on the old text).
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

from fourbar import Linkage, analyze, sweep
from fourbar.content.book import page_values

ROOT = Path(__file__).resolve().parents[1]
PAGES = ["index.md", "01-the-planar-4r.md", "02-algebraic-io-equations.md", "03-velocity.md"]


def _text(name: str) -> str:
    return (ROOT / "lectures" / name).read_text(encoding="utf-8")


@pytest.mark.parametrize("name", PAGES)
def test_every_value_directive_is_a_name(name):
    """Issue 10: the pages name their numbers; no arithmetic in the prose."""
    sys.path.insert(0, str(ROOT / "scripts" / "site"))
    from fourbar_site.directives import iter_directives
    from fourbar_site.values import split_format

    stem = name.removesuffix(".md")
    names = page_values(stem)
    exprs = [split_format(d.args)[0] for _, _, d in iter_directives(_text(name), name)
             if d.kind == "value"]
    assert exprs
    for e in exprs:
        assert re.fullmatch(r"[a-z][a-z0-9_]*", e) and e in names, e


def test_lecture1_circuit_values_match_the_law_of_cosines():
    v = page_values("01-the-planar-4r")
    a1, a2, a3, a4 = 7.0, 13.0, 8.0, 16.0
    dc = math.degrees(math.acos((a1**2 + a4**2 - (a2 + a3) ** 2) / (2 * a1 * a4)))
    assert v["circuit_theta1_at_change"] == pytest.approx(dc, abs=1e-7)
    assert f"{v['circuit_theta1_at_change']:.3f}" == "127.383"
    # at the input's dead centre P23 lies on the ray P14 -> P12 at distance a2 + a3 from P34...
    # no: coupler and output in one line, so P23 is on segment P12-P34 at a3 from P34
    p12 = np.array([a1 * math.cos(math.radians(dc)), a1 * math.sin(math.radians(dc))])
    p34 = np.array([a4, 0.0])
    p23 = p34 + a3 * (p12 - p34) / np.linalg.norm(p12 - p34)
    t4 = math.degrees(math.atan2(p23[1], p23[0] - a4)) % 360.0
    assert v["circuit_theta4_at_change"] == pytest.approx(t4, abs=1e-6)
    assert v["circuit_mode_changes"] == 2
    assert {v["circuit_mode_before"], v["circuit_mode_after"]} == {"minus", "plus"}


def test_lecture1_no_longer_says_a_motion_keeps_its_mode():
    text = _text("01-the-planar-4r.md")
    assert "stays on the one it started on" not in text
    assert "is the continuous motion, never a patchwork" not in text
    assert "circuit" in text and "fourbar:figure circuit" in text


def test_lecture1_angle_sum_is_540_which_is_180_mod_360():
    v = page_values("01-the-planar-4r")
    assert v["angle_sum_at_45"] == pytest.approx(540.0, abs=1e-9)


def test_lecture2_v2_v3_curve_stays_finite():
    """Issue 11, item 6: theta2 and theta3 of the drag-link never reach 180 deg."""
    v = page_values("02-algebraic-io-equations")
    lk = Linkage(5, 6, 8, 2)
    t1 = np.linspace(-180.0, 180.0, 36001)
    for mode in ("minus", "plus"):
        th = sweep(lk, t1, mode=mode).theta
        for j in (2, 3):
            col = th[:, j - 1]
            assert np.min(col) == pytest.approx(v[f"theta{j}_{mode}_min"], abs=1e-3)
            assert np.max(col) == pytest.approx(v[f"theta{j}_{mode}_max"], abs=1e-3)
            assert not (np.min(col) <= 180.0 <= np.max(col))
    assert [round(v[k], 1) for k in ("theta2_minus_min", "theta2_minus_max",
                                     "theta3_minus_min", "theta3_minus_max")] == [
        245.4, 310.5, 198.6, 237.9]
    assert "every one of them is a closed loop that passes through\ninfinity" not in _text(
        "02-algebraic-io-equations.md")


def test_lecture2_residual_bounds_hold():
    v = page_values("02-algebraic-io-equations")
    assert all(v[f"eq{n}_bound_exp_at_45"] == -12 for n in range(5, 11))
    # the Table I residual of Eq. (5), recomputed from the factors a1 +- a2 +- a3 +- a4
    a1, a2, a3, a4 = 5.0, 6.0, 8.0, 2.0
    st = analyze(Linkage(a1, a2, a3, a4), 45.0)
    A = (a1 - a2 - a3 + a4) * (a1 + a2 - a3 + a4)
    B = (a1 - a2 + a3 + a4) * (a1 + a2 + a3 + a4)
    C = (a1 - a2 + a3 - a4) * (a1 + a2 + a3 - a4)
    D = (a1 + a2 - a3 - a4) * (a1 - a2 - a3 - a4)
    v1, v4 = st.v[1], st.v[4]
    r = A * v1**2 * v4**2 + B * v1**2 + C * v4**2 - 8 * a1 * a3 * v1 * v4 + D
    assert abs(r) < 1e-12 * 30 and v["eq5_residual_at_45"] == pytest.approx(r, abs=1e-12)


def test_lecture3_eq30_repeats_table1s_distance():
    """Issue 11, item 6: Eq. (30)'s printed -1.2595 is Eq. (29) with Table I's printed
    d_P13P12; the true distance gives the true ratio (loop closure)."""
    v = page_values("03-velocity")
    st = analyze(Linkage(5, 6, 8, 2), 45.0)
    assert f"{v['eq29_ratio32_printed_distance']:.4f}" == f"{v['eq30_ratio32_printed']:.4f}"
    assert v["eq29_ratio32_true_distance"] == pytest.approx(st.ratios[3, 2], rel=1e-12)
    text = _text("03-velocity.md")
    assert "seems to\n    have travelled" not in text and "repeats" in text


def test_lecture3_basis_matches_the_loop_closure_rates():
    v = page_values("03-velocity")
    st = analyze(Linkage(5, 6, 8, 2), 45.0, omega=10.0)
    assert v["omega2_basis_w10"] == pytest.approx(st.omega[2], rel=1e-12)
    assert v["omega3_basis_w10"] == pytest.approx(st.omega[3], rel=1e-12)
    assert v["rate_sum_basis_w10"] == pytest.approx(st.omega[4], rel=1e-12)


@pytest.mark.parametrize("name", PAGES[1:])
def test_one_notation(name):
    """Issue 15: no prime on an angle or a rate, numbered sections, one aside per lecture."""
    text = _text(name)
    assert "\\theta_2'" not in text and "\\theta'_2" not in text
    assert not re.search(r"\\theta_\d'", text)
    heads = re.findall(r"^## (.*)$", text, flags=re.M)
    n = name[1]
    numbered = [h for h in heads if h != "Exercises"]
    assert all(re.match(rf"{n}\.\d+ ", h) for h in numbered), numbered
    assert heads.count("Exercises") == 1
    assert text.count('??? note "Checking the source') == 1
    assert "!!! warning" not in text
    assert "misprint" not in text.split("## ")[0].lower()  # no misprint hunting as an objective


def test_circuit_figure_marks_the_dead_centres():
    from fourbar.content import figures

    fig = figures.circuit()
    a1, a2, a3, a4 = 7.0, 13.0, 8.0, 16.0
    dc = math.degrees(math.acos((a1**2 + a4**2 - (a2 + a3) ** 2) / (2 * a1 * a4)))
    assert f"±{dc:.4f}°" in fig.caption
    assert figures.circuit in figures.FIGURES
    assert fig.svg == figures.circuit().svg  # deterministic
