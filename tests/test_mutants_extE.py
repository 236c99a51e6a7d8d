"""Mutation-killing tests for ``fourbar.extrema`` (issue 22, helper extE).

Kills ``x__secant__mutmut_34`` (the secant stops once every step has fallen to the rounding
level: on an affine function that is after the exact step and one confirming step),
``x__secant__mutmut_62`` (a root 1000.5 steps from the start is not taken),
``x__solve_mode__mutmut_197`` and ``x__solve_mode__mutmut_208`` (a parallelogram's other half
runs on the anti-parallelogram branch, tan(theta4/2) = k tan(theta1/2) with
k = (a1 + a2)/(a1 - a2), checked against the loop-closure kernel) and ``x_extrema__mutmut_39``
(the full text of the tiny-link note).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import Linkage, analyze
from fourbar import extrema as E


def test_secant_stops_after_the_step_that_solves_an_affine_function():
    """f(x) = x - 5 from 0 with step 1: f(0) = -5, f(1) = -4, and the first secant step
    1 - (-4)(1 - 0)/(-4 + 5) = 5 is exact, so f(5) = 0 and the next step is 0. The iteration
    must stop there: f is evaluated at the start, at start + step, at 5, and once more at the
    (unmoved) point that ended the iteration, four evaluations for one point, not the twelve
    iterations of the cap."""
    calls = []

    def f(x):
        calls.append(np.array(x, copy=True))
        return x - 5.0

    got = E._secant(f, np.zeros(1), 1.0)
    assert got.tolist() == [5.0]
    assert len(calls) == 4
    assert [c.tolist() for c in calls] == [[0.0], [1.0], [5.0], [5.0]]


def test_secant_does_not_take_a_root_just_beyond_1e3_steps():
    """f(x) = x - 1000.5 from 0 with step 1: the first secant step is 1 - (-999.5)(1)/(1) =
    1000.5 exactly (all values are exact binary fractions), an exact zero of f, but it is
    1000.5 steps from the start, past the 1e3 steps a point may wander: the point keeps its
    start. The same f with the root at 1000 steps (1000.0) is taken, so the limit is 1e3."""
    got = E._secant(lambda x: x - 1000.5, np.zeros(1), 1.0)
    assert got.tolist() == [0.0]
    got = E._secant(lambda x: x - 1000.0, np.zeros(1), 1.0)
    assert got.tolist() == [1000.0]


@pytest.mark.parametrize("mode", ["minus", "plus"])
def test_a_parallelograms_other_half_is_the_anti_parallelogram_branch(mode):
    """Parallelogram a1 = a3 = 2, a2 = a4 = 5: on the half of theta1 where a mode is not on the
    parallelogram branch (theta4 = theta1), it runs on the anti-parallelogram branch, where
    Freudenstein's equation factors to tan(theta4/2) = k tan(theta1/2) with
    k = (a1 + a2)/(a1 - a2) = 7/(-3). The note says so with k to 6 digits, and the kernel's
    pose (loop closure, not Freudenstein) obeys the closed form there (tan(theta1/2) is of
    order 1 at the sampled angles, so relative rounding of ~1e-15 per angle gives ~1e-14)."""
    lk = Linkage(2, 5, 2, 5)
    m = E.extrema(lk).mode(mode)
    (c,) = m.constant_ratio
    assert c.branch == "parallelogram"
    lo, hi = (-180.0, 0.0) if c.theta1_from == 0.0 else (0.0, 180.0)
    k = (2.0 + 5.0) / (2.0 - 5.0)
    note = (f"for theta1 in ({lo:g}, {hi:g}) this mode runs on the anti-parallelogram branch: "
            f"tan(theta4/2) = k tan(theta1/2) with k = (a1 + a2)/(a1 - a2) = -2.33333")
    assert note in m.notes
    assert f"{k:.6g}" == "-2.33333"
    for t1 in np.linspace(lo, hi, 7)[1:-1]:
        st = analyze(lk, float(t1), mode=mode)
        lhs = math.tan(math.radians(st.theta[4]) / 2)
        assert lhs == pytest.approx(k * math.tan(math.radians(t1) / 2), rel=1e-9)


def test_the_tiny_link_note_is_exact():
    """A link of 1e-9 in a linkage of size ~5: the note names the two quantities that vary only
    at that relative level (the ratio and thetaddot4) and what double precision then cannot
    do, word for word."""
    tiny = E.extrema(Linkage(1e-9, 5.0, 5.0, 1.0))
    assert ("a link shorter than 1e-8 of the linkage's size: the ratio and thetaddot4 vary at "
            "about that relative level, below which double precision cannot place their "
            "extremes (some may be missing or spurious)") in tiny.mode("minus").notes
