"""Mutation-killing tests for ``fourbar.extrema`` (issue 22, helper extD).

Kills ``_Freudenstein.g_jerk4`` mutmut_13 (N_4 = theta4'''' F4^7 against mpmath's implicit
differentiation of Freudenstein's equation), ``_Freudenstein.resultant_angles`` mutmut_8
(every candidate is a root of the unit-ratio condition on some, possibly complex, solution of
Eq. 1) and mutmut_166 (a unit-size linkage with short links, whose resultant coefficients are
small, still gives the alpha4 extremes that a scan of the loop-closure kernel finds), and
``_Segment.u_of`` mutmut_16 and mutmut_37 (the ends of a segment, theta1 = 0, +-180 deg and a
rocker's toggle, map to the segment's closed interval of u).
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest

from fourbar import Linkage, analyze
from fourbar import extrema as E
from tests.test_mutants_extrema import alpha4, scan


def unit_linkage(*a: float) -> Linkage:
    """The unit-size linkage that ``_solve_mode`` hands to ``_Freudenstein``."""
    return Linkage(*Linkage(*a).unit)


def freudenstein(a, t1, t4):
    """Eq. (1) times 2 a1 a3 written out here: p cos t4 - q cos t1 - r cos(t4 - t1) + K."""
    a1, a2, a3, a4 = a
    k = a1 * a1 - a2 * a2 + a3 * a3 + a4 * a4
    return (2 * a3 * a4 * mp.cos(t4) - 2 * a1 * a4 * mp.cos(t1)
            - 2 * a1 * a3 * mp.cos(t4 - t1) + k)


def test_g_jerk4_is_the_fourth_derivative_of_theta4_times_f4_to_the_seventh():
    """N_4 = (d^4 theta4 / d theta1^4) F4^7: theta4(theta1) is solved from Eq. (1) by mpmath
    at 40 digits (started from the kernel's theta4), differentiated four times by mpmath, and
    F4 = dF/dtheta4 is mpmath's derivative of Eq. (1). The float recursion loses a few digits
    at most (its terms are O(1) for these poses and the values are not near zero), so 1e-9
    relative is a safe margin; dividing by F4^7 instead changes the value by F4^-14 (F4 is
    below 1 on a unit-size linkage)."""
    a = (5.0, 6.0, 8.0, 2.0)
    lk = unit_linkage(*a)
    ua = [mp.mpf(x) for x in lk.a]
    fr = E._Freudenstein(lk)
    with mp.workdps(40):
        for t_deg in (30.0, 100.0, -140.0):
            for mode in ("minus", "plus"):
                t4k = math.radians(analyze(Linkage(*a), t_deg, 1, mode).theta[4])
                t1 = mp.mpf(math.radians(t_deg))

                def theta4(t, t4k=t4k):
                    return mp.findroot(lambda x: freudenstein(ua, t, x), mp.mpf(t4k))

                t4 = theta4(t1)
                d4 = mp.diff(theta4, t1, 4)
                f4 = mp.diff(lambda x, t1=t1: freudenstein(ua, t1, x), t4)
                want = float(d4 * f4**7)
                got = float(fr.g_jerk4(float(t1), float(t4)))
                assert abs(d4) > 1e-2 and abs(f4) > 1e-2  # away from a zero and a toggle
                assert got == pytest.approx(want, rel=1e-9)


def unit_condition_residual(a, t1: float) -> float:
    """min over both (complex) solutions t4 of Eq. (1) at theta1 = t1 of
    |a3 sin t4 - a1 sin t1| / (a1 + a3): Eq. (1) in v4 = tan(t4/2) is the quadratic
    (S - P) v4^2 + 2 Q v4 + (S + P) = 0, P = p - r cos t1, Q = -r sin t1, S = K - q cos t1."""
    a1, a2, a3, a4 = a
    k = a1 * a1 - a2 * a2 + a3 * a3 + a4 * a4
    p, q, r = 2 * a3 * a4, 2 * a1 * a4, 2 * a1 * a3
    pp, qq, ss = p - r * math.cos(t1), -r * math.sin(t1), k - q * math.cos(t1)
    out = []
    for v in np.roots([ss - pp, 2 * qq, ss + pp]):
        s4 = 2 * v / (1 + v * v)
        out.append(abs(a3 * s4 - a1 * math.sin(t1)) / (a1 + a3))
    return min(out)


@pytest.mark.parametrize("a", [(5.0, 6.0, 8.0, 2.0), (7.0, 13.0, 8.0, 16.0)])
def test_every_unit_condition_candidate_is_a_root_of_the_condition(a):
    """The resultant's real roots are the theta1 at which some solution theta4 of Eq. (1)
    (real or complex) makes the coupler parallel to the ground, a3 sin t4 = a1 sin t1 (Eq. 36):
    checked here with the quadratic of Eq. (1) in tan(t4/2) solved afresh. The degree bound
    4 (p + q) = 8 holds, and the candidates are simple roots on the unit circle, accurate to
    about 1e-13, so a residual of 1e-8 is generous. A resultant padded with (z + 1)^2 (degree
    bound 5 (p + q)) has two more candidates next to 180 deg, where a3 sin t4 is not 0."""
    lk = unit_linkage(*a)
    fr = E._Freudenstein(lk)
    cand = fr.resultant_angles(fr.g_parallel, E.UNIT.degree)
    assert 0 < len(cand) <= 4 * sum(E.UNIT.degree)
    for t1 in cand:
        assert unit_condition_residual(lk.a, float(t1)) < 1e-8


def test_a_short_link_unit_linkage_still_gives_its_alpha4_candidates():
    """Linkage (1, 10, 10, 2) at unit size (lengths 1/23 .. 10/23, the input _solve_mode uses)
    has jerk-condition resultant coefficients of about 2e-7: the cut of rounding noise is
    relative to the largest of them, so the condition keeps its candidates. Each extremum of
    theta4'' (alpha4 at constant omega1, where the jerk and so g_jerk vanish) found by a scan of
    the loop-closure kernel in both modes is a candidate within 1e-4 rad (the scan is good to
    about 1e-6 rad, a simple resultant root to far less); a cut of 1e-13 / max would zero every
    coefficient and leave none."""
    a = (1.0, 10.0, 10.0, 2.0)
    lk = unit_linkage(*a)
    fr = E._Freudenstein(lk)
    cand = fr.resultant_angles(fr.g_jerk, E.ALPHA4.degree)
    found = 0
    for mode in ("minus", "plus"):
        for t_deg, _ in scan(lambda t, mode=mode: alpha4(Linkage(*a), t, mode, 1.0),
                             -180.0, 180.0, n=200):
            t1 = math.radians(t_deg)
            assert len(cand) and np.min(np.abs(np.angle(np.exp(1j * (cand - t1))))) < 1e-4
            found += 1
    assert found >= 2


def test_a_crank_segment_through_180_deg_takes_minus_180_as_its_end_u_pi():
    """theta1 = -180 deg is the pose theta1 = 180 deg: on the crank segment [0, pi] it is the end
    u = pi (and the segment [-pi, 0] keeps it as u = -pi), and t1(u) maps back to it."""
    up, down = E._Segment(-1, 0.0, math.pi), E._Segment(-1, -math.pi, 0.0)
    assert up.u_of(-math.pi) == math.pi
    assert math.cos(up.t1(up.u_of(-math.pi))) == -1.0
    assert up.u_of(math.pi) == math.pi
    assert down.u_of(-math.pi) == -math.pi


def test_a_segments_ends_belong_to_it():
    """A segment covers the closed interval [u0, u1]: theta1 = 0 is u = 0 on the crank segment
    [0, pi] and theta1 = -180 deg is u = -pi on [-pi, 0]; a rocker's (type A, |theta1| <= t_max)
    toggle theta1 = -t_max is u = 0 exactly (cos u = 1) on its first segment [0, pi/2]."""
    up, down = E._Segment(-1, 0.0, math.pi), E._Segment(-1, -math.pi, 0.0)
    assert up.u_of(0.0) == 0.0
    assert down.u_of(-math.pi) == -math.pi
    assert down.u_of(0.0) == 0.0
    lk = unit_linkage(6.0, 3.0, 5.0, 4.0)
    first = E._segments(lk, -1)[0]
    assert (first.kind, first.u0, first.u1) == ("A", 0.0, 0.5 * math.pi)
    assert first.u_of(-first.half) == 0.0
    assert first.u_of(first.half) is None  # that toggle is u = pi, on the second segment
