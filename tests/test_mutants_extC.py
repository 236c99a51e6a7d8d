"""Mutation-killing tests for ``fourbar.extrema`` (issue 22, helper extC).

Kills ``x_special__mutmut_6`` (the length tolerance is inclusive, like the Grashof class's),
``x_transmission_extrema__mutmut_121`` (a rocker range that runs through 180 deg has its
dead centres at -+t_min by the law of cosines), ``xǁ_Freudensteinǁresultant_angles__mutmut_114``
(a kite's degenerate Eq. (5) is handled without a floating-point warning) and
``xǁ_Freudensteinǁresultant_angles__mutmut_176`` (a resultant that underflows to zero at
every sample gives an empty, one-dimensional candidate list, and the coupler extremes of that
linkage are still computed).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from fourbar import Linkage
from fourbar import extrema as E
from fourbar.coupler_extrema import ACCEL, _CouplerFreudenstein, coupler_extrema
from fourbar.linkage import REL_TOL


def test_a_parallelogram_off_by_exactly_the_tolerance_is_still_one():
    """Lengths that differ by exactly REL_TOL times the size count as equal: the docstring puts
    the special linkages in the change-point class, whose test (grashof_class) is inclusive,
    and this linkage is a change-point linkage by it. The lengths are built so that a1 - a3 and
    REL_TOL * scale are the same double (every operation here is exact IEEE arithmetic)."""
    a1, a3 = 1.0 + 18000 * 2.0**-52, 1.0  # a1 - a3 is exact: 18000 ulps of 1
    b = 0.9984014443232831  # a2 = a4, chosen so that fl(REL_TOL * scale) == a1 - a3
    lk = Linkage(a1, b, a3, b)
    assert REL_TOL * lk.scale == a1 - a3  # the precondition: exactly on the boundary
    assert lk.grashof == "change-point"
    assert E.special(lk) == "parallelogram"
    # just past the boundary it is not special
    assert E.special(Linkage(a1 + 2.0**-52 * 2, b, a3, b)) is None


def test_a_rocker_through_180_has_its_dead_centres_at_minus_and_plus_t_min():
    """Linkage(4, 1, 9, 5): the diagonal d^2 = 41 - 40 cos theta1 must lie in [8, 10], so the
    input rocks through 180 deg over (t_min, 360 - t_min) with cos t_min = (41 - 64)/40 (law of
    cosines, d = |a2 - a3| = 8; d = a2 + a3 = 10 is out of reach). Its ends are dead centres
    with the coupler and output folded (mu = 0, a minimum), at theta1 = -t_min and +t_min in
    (-180, 180]; theta1 = 180 is the crossing with mu from the law of cosines at d = 9."""
    lk = Linkage(4.0, 1.0, 9.0, 5.0)
    t_min = math.degrees(math.acos((41.0 - 64.0) / 40.0))
    got = E.transmission_extrema(lk)
    assert [(e.kind, e.at) for e in got] == [("min", "dead-centre"), ("min", "dead-centre"),
                                             ("max", "crossing")]
    # acos at -0.575 is well conditioned: a few ulps of the angle
    assert got[0].theta1 == pytest.approx(-t_min, abs=1e-9)
    assert got[1].theta1 == pytest.approx(t_min, abs=1e-9)
    assert got[0].transmission == got[1].transmission == 0.0
    mu180 = math.degrees(math.acos((1.0 + 81.0 - 81.0) / (2 * 1.0 * 9.0)))
    assert got[2].theta1 == 180.0
    assert got[2].transmission == pytest.approx(mu180, rel=1e-12)


def test_a_kites_extremes_raise_no_floating_point_warning():
    """Kite (2, 2, 3, 3) has A = C = 0 in Eq. (5) (the leading coefficient A v1^2 + C of the
    quadratic in v4 vanishes identically), which the resultant's quadratic formula meets as 0/0;
    the module says the branch pieces take over there, silently. With warnings as errors the
    extremes still come out, and the kite's folded branch is reported."""
    lk = Linkage(2.0, 2.0, 3.0, 3.0)
    assert lk.coefficients["A"] == 0.0 and lk.coefficients["C"] == 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ex = E.extrema(lk)
    assert ex.special == "kite"
    assert any("folded branch" in n for n in ex.mode("minus").notes)


def test_a_resultant_that_underflows_everywhere_gives_no_candidates():
    """Linkage(1e-10, 1, 1, 2e-10) with the coupler point (0.3, 0.2): the acceleration
    condition's resultant (degree 80, products of many factors of the tiny links' size) is
    zero at every one of its 128 samples in double precision: it scales like the link to about
    the 36th power (3.7e-299 at a 1e-9 link), so about 1e-335 here, eleven orders below the
    smallest subnormal, whatever the platform's libm rounds. The zero polynomial has no
    isolated roots, so the candidate list is an empty one-dimensional array of angles, and the
    public coupler extremes of this crank-rocker are still computed in both modes."""
    lk = Linkage(1e-10, 1.0, 1.0, 2e-10)
    unit = Linkage(*lk.unit)
    fr = _CouplerFreudenstein(unit, 0.3 / lk.scale, 0.2 / lk.scale)
    cand = fr.resultant_angles(getattr(fr, ACCEL.g), ACCEL.degree)
    assert isinstance(cand, np.ndarray) and cand.shape == (0,)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # np.roots of the speed condition
        for mode in ("minus", "plus"):
            ce = coupler_extrema(lk, 0.3, 0.2, mode)
            assert ce.mode == mode
            assert all(-180.0 <= e.theta1 <= 180.0 for e in ce.accel)
