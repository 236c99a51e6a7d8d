"""One record for a linkage in a pose with its rates (issue 10): ``State`` is what analyze
returns, what the figures draw (``content.draw.Config``), what an assignment variant holds and
what one pose of a sweep gives; the views agree with each other by independent routes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import Linkage, State, analyze, sweep
from fourbar.assign.work import Work
from fourbar.content import draw


@pytest.mark.parametrize("a,driver", [((5, 6, 8, 2), 1), ((7, 13, 8, 16), 1), ((5, 6, 8, 2), 4)])
def test_one_pose_of_a_sweep_is_the_record(a, driver):
    lk = Linkage(*a)
    rom = lk.range_of_motion(driver)  # None: the joint turns fully
    lo, hi = rom[0] if rom else (0.0, 360.0)
    t = np.linspace(lo, hi, 41)[1:-1]
    sw = sweep(lk, t, driver=driver, omega=10.0, alpha=-3.0)
    for k in (0, 7, 20):
        st = sw.state(k)
        assert isinstance(st, State) and st.mode == sw.mode and st.driver == driver
        for i in range(1, 5):
            d = (st.theta[i] - sw.theta[k, i - 1] + 180.0) % 360.0 - 180.0
            assert abs(d) < 1e-9
            assert st.omega[i] == pytest.approx(sw.omega[k, i - 1], rel=1e-9, abs=1e-9)
            assert st.alpha[i] == pytest.approx(sw.alpha[k, i - 1], rel=1e-9, abs=1e-9)
        # and the record carries what a sweep does not keep: the ratios, from the rates
        assert st.ratios[(4, 1)] == pytest.approx(st.omega[4] / st.omega[1], rel=1e-12)


def test_a_sweep_in_radians_gives_the_same_record():
    lk = Linkage(5, 6, 8, 2)
    deg = sweep(lk, [30.0, 45.0], omega=2.0).state(1)
    rad = sweep(lk, [30.0, 45.0], omega=2.0, degrees_out=False).state(1)
    assert rad.theta[1] == pytest.approx(45.0, abs=1e-12)
    assert rad.theta[4] == pytest.approx(deg.theta[4], abs=1e-12)


def test_homogeneous_centres_agree_with_the_cartesian_ones():
    """hom (from the given lengths) and icv (from unit lengths, scaled back) are two routes."""
    for a, t in [((5, 6, 8, 2), 45.0), ((7, 13, 8, 16), 100.0), ((2, 5, 4, 6), 10.0)]:
        st = analyze(Linkage(*a), t)
        assert list(st.hom) == ["P12", "P13", "P14", "P23", "P24", "P34"] or set(st.hom) == set(
            st.icv)
        for name, p in st.icv.items():
            q = st.point(name)
            if p is None:
                assert q is None
            else:
                scale = max(1.0, math.hypot(*p))
                assert math.hypot(q[0] - p[0], q[1] - p[1]) <= 1e-9 * scale


def test_p13_of_table_i_from_the_record():
    """Table I's P13 on the ground line for (5, 6, 8, 2) at 45 deg: d(P14, P13) = 32.4571."""
    st = analyze(Linkage(5, 6, 8, 2), 45.0)
    x, y = st.point("P13")
    assert round(x, 4) == 32.4571 and abs(y) < 1e-12


def test_the_figures_and_the_assignments_consume_the_record():
    lk = Linkage(5, 6, 8, 2)
    c = draw.config(lk, 45.0)
    assert draw.Config is State and isinstance(c, State)
    assert c.theta == analyze(lk, 45.0).theta
    w = Work({"links": (5, 6, 8, 2), "theta1": 45.0, "mode": "minus", "omega1": 10.0})
    assert isinstance(w.state, State) and w.state.omega[4] == pytest.approx(
        10.0 * w.state.ratios[(4, 1)], rel=1e-12)
