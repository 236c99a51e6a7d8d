"""Mutation-killing tests for ``fourbar.extrema.transmission_extrema`` (issue 22, helper extF).

Kills ``x_transmission_extrema__mutmut_133`` (two dead centres 0.8 deg apart, on either side
of theta1 = 0, are both reported: only an end that coincides with an extreme already found is
dropped) and ``x_transmission_extrema__mutmut_143`` (a dead centre where the coupler and output
fold, d = |a2 - a3|, is a minimum mu = 0 even when a1 a4 is large next to a2 a3).
"""

from __future__ import annotations

import math

import pytest
from test_mutants_extrema import toggles

from fourbar import Linkage
from fourbar import extrema as E


@pytest.mark.parametrize("lengths", [
    # d(0) = 1 just short of |a2 - a3| = 1.0005: the folded dead centres sit at +-0.405 deg,
    # 0.81 deg apart across theta1 = 0 (which the input never reaches)
    (4.0, 3.0, 4.0005, 5.0),
    # a1 = a4 = 7, a2 a3 = 11 is small next to a1 a4 = 49: folds at d = 10, extended at d = 12
    (7.0, 1.0, 11.0, 7.0),
])
def test_a_two_range_rockers_four_ends_are_dead_centres_by_the_law_of_cosines(lengths):
    """A double rocker whose input has two ranges (-t_max, -t_min) and (t_min, t_max) (neither
    0 nor 180 deg is reached): mu has exactly four extremes, the dead centres at -+t_min where
    the coupler and output fold (d = |a2 - a3|, mu = 0, a minimum) and at -+t_max where they
    are stretched out (d = a2 + a3, mu = 180, a maximum). The ends come from the half-angle
    law of cosines, well conditioned here (sin(t/2) is not small next to its error)."""
    lk = Linkage(*lengths)
    t_min, t_max = (math.degrees(t) for t in toggles(lk.a))
    assert 0.0 < t_min < t_max < 180.0  # the precondition: two ranges
    got = E.transmission_extrema(lk)
    assert [(e.transmission, e.kind, e.at) for e in got] == [
        (180.0, "max", "dead-centre"), (0.0, "min", "dead-centre"),
        (0.0, "min", "dead-centre"), (180.0, "max", "dead-centre")]
    want = [-t_max, -t_min, t_min, t_max]
    for e, w in zip(got, want, strict=True):
        assert e.theta1 == pytest.approx(w, abs=1e-9)
    assert got == E.transmission_extrema(lk, "plus")  # mu does not depend on the mode
