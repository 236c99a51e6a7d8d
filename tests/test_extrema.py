"""Extremes found as polynomial roots, against the paper's Tables III-IV and a dense grid."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings

from fourbar import Linkage, sweep
from fourbar.extrema import extrema
from tests.strategies import linkages

PRINTED = 5e-5


def _by_mode(ex, mode):
    return next(m for m in ex["modes"] if m["mode"] == mode)


def test_table3_ratio_extrema():
    # Data from Hayes et al. (2021), Table III, a = (5, 6, 8, 2): mode "minus".
    m = _by_mode(extrema(Linkage(5, 6, 8, 2)), "minus")
    got = {round(e["theta1"], 4): e for e in m["ratio_extrema"]}
    assert set(got) == {-154.3136, -11.7026}
    assert got[-154.3136]["ratio"] == pytest.approx(0.7014, abs=PRINTED)
    assert got[-11.7026]["ratio"] == pytest.approx(1.7411, abs=PRINTED)
    assert got[-11.7026]["P13"] == pytest.approx(4.6987, abs=PRINTED)
    # The paper prints P13 = -4.6987 at -154.3136 deg; the coupler line meets x0 at -4.6977.
    assert got[-154.3136]["P13"] == pytest.approx(-4.6977, abs=PRINTED)
    units = sorted(round(e["theta1"], 4) for e in m["unit_ratio"])
    assert units == [-71.79, 54.9004]


def test_table4_alpha4_extrema():
    # Table IV, theta1' = 10 rad/s: theta1 = 12.3685 and -39.4289 deg, theta4' = 14.7804 and
    # 14.3701 rad/s, |theta4''| = 96.1559 and 92.5833 rad/s^2. In mode "minus" the signs of
    # theta4'' are the opposite of the printed ones (see the verification report).
    m = _by_mode(extrema(Linkage(5, 6, 8, 2), omega1=10.0), "minus")
    got = {round(e["theta1"], 4): e for e in m["alpha4_extrema"]}
    assert set(got) == {12.3685, -39.4289}
    assert got[12.3685]["omega4"] == pytest.approx(14.7804, abs=PRINTED)
    assert got[-39.4289]["omega4"] == pytest.approx(14.3701, abs=PRINTED)
    assert got[12.3685]["alpha4"] == pytest.approx(-96.1559, abs=PRINTED)
    assert got[-39.4289]["alpha4"] == pytest.approx(92.5833, abs=PRINTED)


def _grid_extrema(y: np.ndarray, t: np.ndarray, periodic: bool) -> list[float]:
    """Where the sampled y turns (the slope changes sign), on a periodic or an open grid."""
    dy = np.diff(np.concatenate([y, y[:1]])) if periodic else np.diff(y)
    turn = np.sign(dy) != np.sign(np.roll(dy, 1)) if periodic else np.r_[
        False, np.sign(dy[1:]) != np.sign(dy[:-1])]
    return list(t[np.nonzero(turn)[0]])


def _grid(lk):
    """A fine grid of theta1 over the input's range: periodic for a crank, the open range
    (its ends left out, where the rates blow up) for a rocker."""
    rom = lk.range_of_motion(1)
    if rom is None:
        return [(np.linspace(-180.0, 180.0, 72000, endpoint=False), True)]
    out = []
    for lo, hi in rom:
        pad = 1e-3 * (hi - lo)
        out.append((np.linspace(lo + pad, hi - pad, 40001), False))
    return out


@settings(max_examples=40)
@example(Linkage(7.375, 7.4375, 7.375, 7.25))  # a drag-link 2e-3 from change point: ratio 63
@example(Linkage(7, 11, 11, 8))  # clustered theta4'' extremes near theta1 = 0
@example(Linkage(7, 13, 8, 16))  # the paper's triple-rocker (Eq. 23)
@given(linkages())
def test_extrema_match_a_dense_grid(lk):
    """Every extremum a fine grid sees is found by the polynomial route, and vice versa, for
    crank and rocker inputs."""
    ex = extrema(lk, omega1=1.0)
    for m in ex["modes"]:
        for t, periodic in _grid(lk):
            sw = sweep(lk, t, mode=m["mode"])
            lo, hi = t[0], t[-1]
            for key, series in (("ratio_extrema", sw.ratio(4, 1)),
                                ("alpha4_extrema", sw.alpha[:, 3])):
                grid = _grid_extrema(series, t, periodic)
                found = [e["theta1"] for e in m[key]]
                if not periodic:  # only what lies inside this stretch of the range
                    found = [f for f in found if lo + 0.05 < f < hi - 0.05
                             or lo + 0.05 < f + 360 < hi - 0.05]
                    grid = [g for g in grid if lo + 0.05 < g < hi - 0.05]
                for g in grid:
                    gap = min((abs(((g - f) + 180) % 360 - 180) for f in found), default=999)
                    assert gap < 0.02, (key, g, found)
                assert len(found) == len(grid), (key, grid, found)
