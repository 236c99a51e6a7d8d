"""Mutation-killing tests for ``fourbar.extrema`` (issue 22, helper extA).

Kills ``x__secant__mutmut_13`` (no invalid-value warning from a 0/0 secant step),
``x__secant__mutmut_31`` (a secant step that overflows is not taken), ``x__accept__mutmut_100``
(the unit-ratio poses of the two modes are mirror images on a narrow rocker),
``x__series_roots__mutmut_20`` (an identically zero series has no isolated roots and does not
crash) and ``x__noisy_values__mutmut_37`` (the rounding level covers an error of four units in
the last place of theta1 and theta4, measured with ``np.spacing`` and central differences).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from fourbar import Linkage
from fourbar import extrema as E


def test_secant_from_a_root_onto_a_root_is_silent_and_stays_on_a_root():
    """f(x) = x (x - 1/2) from x0 = 0 with step 1/2: both the start and the first step are
    exact zeros of f, so the secant quotient is 0/0. No RuntimeWarning may escape (a caller
    running with warnings as errors must not fail), and the point stays on a zero of f; the
    second start 1/4 is an ordinary one (the secant iteration of a quadratic converges to
    one of its two roots 0 and 1/2)."""
    def f(x):
        return x * (x - 0.5)

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = E._secant(f, np.array([0.0, 0.25]), 0.5)
    assert got[0] in (0.0, 0.5)
    assert min(abs(got[1]), abs(got[1] - 0.5)) <= 1e-15


def test_secant_does_not_take_a_step_that_overflows():
    """f(x) = 1e308 (x - 10) / (1 + |x - 10|) from 0 with step 4: f(4) = -1e308 * 6/7 has a
    smaller magnitude than f(0) = -1e308 * 10/11, but the secant step f(4) * 4 / (f(4) - f(0))
    overflows (|f(4)| * 4 > 1.8e308). A step that is not finite is not taken: the point stays
    at its last finite iterate, 4, which reduced |f| and is within 1e3 steps of the start."""
    def f(x):
        return (x - 10.0) / (1.0 + np.abs(x - 10.0)) * 1e308

    with np.errstate(over="ignore", invalid="ignore"):
        assert abs(f(np.array([4.0]))[0]) * 4.0 == np.inf
        got = E._secant(f, np.array([0.0]), 4.0)
    assert got.tolist() == [4.0]


def test_an_identically_zero_series_has_no_isolated_roots():
    """A Chebyshev series with all coefficients zero (g vanishing at every sample of a piece)
    vanishes everywhere: it has no isolated sign change to report, and asking must not raise.
    A nonzero series of the same length still gives its root: T_1 - T_0/2 = x - 1/2 is zero at
    x = 1/2, i.e. at 0.75 + 0.25 * 1/2 = 0.875 on [0.5, 1]."""
    assert E._series_roots(np.zeros(32), 0.0, 1.0) == []
    c = np.zeros(32)
    c[0], c[1] = -0.5, 1.0
    assert E._series_roots(c, 0.5, 1.0) == pytest.approx([0.875], abs=1e-12)


def test_the_rounding_level_covers_four_ulps_of_both_angles_near_180_deg():
    """_noisy_values' rounding level of each condition, on a crank segment at theta1 in
    [2.6, 3.1] rad, is at least what an error of four units in the last place of theta1 and of
    theta4 does to g there: |dg/dtheta1| 4 ulp(theta1) + |dg/dtheta4| 4 ulp(theta4), with the
    partial derivatives by central differences (h = 1e-5; g is a trigonometric polynomial, so
    their relative error is about h^2) and ulp = np.spacing. Near 180 deg ulp(theta1) is
    8 eps, four times its size below 1 rad, so the level must grow with |theta1|."""
    lk = Linkage(*Linkage(2.0, 6.0, 8.0, 5.0).unit)  # a crank: theta1 turns fully
    fr, br = E._Freudenstein(lk), E._Branch(lk)
    conds = E.CONDITIONS + (E.JERK4,)
    for sigma in (-1, 1):
        seg = next(s for s in E._segments(lk, sigma) if s.u0 <= 2.6 and 3.1 <= s.u1)
        assert seg.kind == "crank"
        u = np.linspace(2.6, 3.1, 32)
        _, noise = E._noisy_values(lk, fr, seg, u, conds, br)
        t1, t4 = br.t4(seg, u)
        assert np.allclose(t1, u, rtol=0, atol=0)
        for c, level in zip(conds, noise, strict=True):
            g, h = getattr(fr, c.g), 1e-5
            g1 = (g(t1 + h, t4) - g(t1 - h, t4)) / (2 * h)
            g4 = (g(t1, t4 + h) - g(t1, t4 - h)) / (2 * h)
            need = np.abs(g1) * 4 * np.spacing(np.abs(t1)) + np.abs(g4) * 4 * np.spacing(
                np.abs(t4))
            assert level >= np.max(need), (sigma, c.key, level, np.max(need))


def test_a_narrow_rockers_unit_ratio_poses_are_mirror_images_between_the_modes():
    """Mode plus at -theta1 is mode minus at theta1 mirrored in the ground line (exact: the
    plus triangle is the minus one reflected), so the unit-ratio poses of the two modes are
    mirror images, whatever the solver finds. The mirror reverses the order of the candidates
    along a segment, so the clustering must treat a candidate's neighbours on both sides
    alike. Checked on a double-rocker with a short coupler (a2 = 1.1e-5, input range 9.7e-6
    rad wide), where a segment holds candidates a few 1e-6 rad apart."""
    lk = Linkage(6.023563525486276, 1.1106017598662075e-05, 8.946192490325931,
                 4.082818084193061)
    minus = E.unit_ratio_poses(lk, "minus")
    plus = E.unit_ratio_poses(lk, "plus")
    assert len(minus) == len(plus)
    for m, p in zip(sorted(minus, key=lambda e: e["theta1"]),
                    sorted(plus, key=lambda e: -e["theta1"]), strict=True):
        assert m["theta1"] == pytest.approx(-p["theta1"], abs=1e-9)
        assert m["theta4"] == pytest.approx(360.0 - p["theta4"], abs=1e-7)
