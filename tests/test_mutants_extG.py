"""Mutation-killing tests for ``fourbar.extrema._segments`` (issue 22, helper extG).

Kills ``fourbar.extrema.x__segments__mutmut_54`` (the label "C" of a rocker over
tmin < |theta1| < tmax replaced by another string). The motion class of each linkage and the
toggle angles are worked out here from the law of cosines on a grid of crank angles, without
the package's branch.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_mutants_extrema import CLASSES, feasible, toggles

from fourbar import Linkage
from fourbar import extrema as E

# The labels of _Segment's docstring: "crank", or the rocker interval "A" (-tmax, tmax),
# "B" (tmin, 2 pi - tmin), "C" tmin < |theta1| < tmax.
LABELS = {(True, True): "crank", (True, False): "A", (False, True): "B", (False, False): "C"}


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_segments_carry_the_documented_label_of_the_motion_class(name):
    """Each segment's kind is the docstring's label of the input's motion class, the class read
    off the law of cosines: whether theta1 = 0 and theta1 = 180 deg are poses. For the class
    "C" (neither is a pose) the segments also span exactly tmin < |theta1| < tmax, the toggles
    again by the law of cosines (well conditioned: the cosines are 0.1 or more inside +-1)."""
    lk = Linkage(*Linkage(*CLASSES[name]).unit)
    at0, at180 = (bool(feasible(lk.a, np.array([t]))[0]) for t in (0.0, math.pi))
    want = LABELS[(at0, at180)]
    assert want == {"crank": "crank", "outer": "A", "inner": "B", "both": "C"}[name]
    for sigma in (1, -1):
        segs = E._segments(lk, sigma)
        assert [s.kind for s in segs] == [want, want], (name, sigma)
        if want == "C":
            t_min, t_max = toggles(lk.a)
            for seg in segs:
                ends = sorted(abs(float(seg.t1(u))) for u in (seg.u0, seg.u1))
                assert ends == pytest.approx([t_min, t_max], abs=1e-12), (sigma, seg)
            assert sorted(s.s for s in segs) == [-1.0, 1.0]  # one interval on each side
