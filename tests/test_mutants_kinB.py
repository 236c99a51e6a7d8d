"""Tests that kill surviving mutants of fourbar/kinematics/limits.py and
fourbar/kinematics/state.py (issue 22, helper kinB).

Killed here:

- ``fourbar.kinematics.limits.x_limits__mutmut_146`` (a full turn reported as [-181, 180]),
- ``fourbar.kinematics.limits.x_limits__mutmut_10`` (the root tolerance without c4),
- ``fourbar.kinematics.limits.x_limits__mutmut_157`` (an interval written from 180, not -180),
- ``fourbar.kinematics.state.x__ratio_table__mutmut_31`` (a joint at rest given m_i / m_j),
- ``fourbar.kinematics.state.x_analyze__mutmut_122`` (joint 2's rest test scaled by a3 / a4),
- ``fourbar.kinematics.state.x_analyze__mutmut_213`` (P12's x keeps a negative zero),
- ``fourbar.kinematics.state.x_range_message__mutmut_7`` (two ranges joined by " OR "),
- and ``fourbar.kinematics.state.x_analyze__mutmut_227`` (P23's x keeps a negative zero; listed
  as equivalent in MUTATION.md, which missed that cx * size underflows to -0.0 for a tiny
  linkage).

The others of that list are equivalent (``/work/wt/notes-kinB.toml`` says why).
"""

from __future__ import annotations

import importlib
import math

import numpy as np
import pytest
from test_mutants_extrema import feasible

from fourbar import Linkage
from fourbar.errors import OutOfRangeError
from fourbar.kinematics.state import analyze

L = importlib.import_module("fourbar.kinematics.limits")  # the module, not its function


@pytest.mark.parametrize("a", [(2.0, 5.0, 2.0, 5.0), (2.0, 5.0, 5.0, 2.0), (2.0, 3.0, 4.0, 5.0)])
def test_a_change_point_crank_input_turns_the_full_circle(a):
    """Change-point linkages (s + l = p + q) whose input a1 is the shortest link: the loop closes
    at every theta1 (checked by the triangle inequality on a 1-degree grid), so the one interval
    of assembly is the documented full turn ((-180, 180),), even though Delta touches zero at
    the flat poses (the crossings at 0 or 180 deg)."""
    assert np.all(feasible(a, np.radians(np.arange(-180, 181))))
    lim = L.limits(Linkage(*a))
    assert lim.crossings  # Delta touches zero: the pieces were joined across a crossing
    assert lim.intervals == ((-180.0, 180.0),)
    assert lim.circuits == 2


def test_the_root_tolerance_is_symmetric_under_theta1_to_180_minus_theta1(monkeypatch):
    """Delta's biquadratic c4 w^2 + c2 w + c0 in w = tan^2(theta1/2) and the reversed one
    c0 w^2 + c2 w + c4 have reciprocal roots (w -> 1/w is theta1 -> 180 - theta1), and Delta's
    sign at theta1 in one is its sign at 180 - theta1 in the other (sin and cos of theta1/2
    swap). So the limits of the two are mirror images, as long as the root tolerance is
    symmetric in the three coefficients. Here w = 1e-4 (theta1 = 1.146 deg) is a double root
    with c0 perturbed by 4 ulp (the rounding of coefficients computed from lengths): disc =
    c2^2 - 4 c4 c0 is about -4e-8 * 9e-16, far below (64e-12 * max|c|)^2 = 4e-21 with c4 = 1
    the largest coefficient, so it is one double root (a crossing) in both orientations."""
    w = 1e-4
    coeffs = (1.0, -2 * w, w * w * (1 + 4 * 2.0**-52))
    t = 2 * math.degrees(math.atan(math.sqrt(w)))  # the reversed one's root 1/w: 180 - t
    results = []
    for c in (coeffs, coeffs[::-1]):
        monkeypatch.setattr(L, "discriminant_coefficients", lambda _lk, c=c: c)
        results.append(L.limits(Linkage(2.0, 4.0, 5.0, 6.0)))
    direct, mirrored = results
    assert direct.positions == mirrored.positions == ()
    assert direct.circuits == mirrored.circuits
    assert direct.crossings == pytest.approx((-t, t), rel=1e-9)
    assert mirrored.crossings == pytest.approx((t - 180, 180 - t), rel=1e-9)


def test_every_interval_starts_below_180_even_when_one_side_of_180_is_a_rounding_call(
        monkeypatch):
    """The documented form of an interval: lo < hi with lo in [-180, 180) (only hi may pass
    180). Delta = -4 (c4 w^2 + c2 w + c0) with |c4| under the root tolerance has its cut at 180
    deg (a double root at infinity) and the simple roots of c2 w + c0 at +-t1; c4 is chosen so
    that Delta's ignored root sits at the midpoint of [t1, 180], where Delta's sign (the same at
    the mirrored midpoint of [180, 360 - t1] in exact arithmetic) is decided by rounding: a
    scan of c4 over 401 floats 1e-14 apart meets poses where only the piece after 180 counts,
    and that interval must still be written from -180, not from 180."""
    lk = Linkage(2.0, 4.0, 5.0, 6.0)
    one_sided = 0
    for wr in (1e5, 1e6):
        c0, c2 = 1.0, -1.0 / wr
        t1 = 2 * math.degrees(math.atan(math.sqrt(wr)))
        wm = math.tan(math.radians(0.5 * (t1 + 180.0)) / 2) ** 2
        c4 = -(c2 * wm + c0) / wm**2  # Delta(midpoint) = 0
        assert abs(c4) <= 64e-12  # treated as 0: a crossing at 180
        for k in range(-200, 201):
            c = (c4 * (1 + k * 1e-14), c2, c0)
            monkeypatch.setattr(L, "discriminant_coefficients", lambda _lk, c=c: c)
            lim = L.limits(lk)
            assert lim.crossings == (180.0,)
            assert lim.positions == pytest.approx((-t1, t1), rel=1e-12)
            for lo, hi in lim.intervals:
                assert -180.0 <= lo < 180.0 and lo < hi, (wr, k, lim.intervals)
            one_sided += lim.intervals in (((-180.0, -lim.positions[1]),),)
    assert one_sided  # the scan met the rounding-decided side


CRANK_ROCKER = (2.0, 4.0, 5.0, 6.0)


def test_a_joint_at_rest_has_ratios_of_exactly_zero():
    """The crank-rocker (2, 4, 5, 6) has its rocker at rest where link 1 and the coupler are in
    line: |P23| = a1 + a2 = 6, so cos theta1 = (36 + 36 - 25) / 72 (law of cosines). There
    thetadot4 = 0 (flagged exactly 0.0), so thetadot4 / thetadot_j is 0 for every moving joint j:
    exactly 0.0, as omega[4] / omega[j] is, also at the float next to that angle, where the
    sine behind m4 is 3e-18 (rounding) and not itself zero."""
    lk = Linkage(*CRANK_ROCKER)
    ext = math.degrees(math.acos(47 / 72))
    for t in (ext, math.nextafter(ext, 0.0)):
        st = analyze(lk, t, 1, "minus")
        assert st.omega[4] == 0.0
        for j in (1, 2, 3):
            assert st.omega[j] != 0.0
            assert st.ratios[(4, j)] == 0.0 == st.omega[4] / st.omega[j], (t, j)


def test_joint_2_moves_slowly_but_is_not_at_rest_just_off_theta4_180():
    """Driven by theta4, the drag-link (5, 6, 8, 2) has joint 2 at rest at theta4 = 180 deg
    (output and ground in line; the angle opposite joint 2). 5e-12 deg (8.7e-14 rad) away the
    sine behind m2 is 8.7e-14, 50 times REST_TOL = 1.8e-15, so joint 2 moves: thetadot2 /
    thetadot4 is the slope there (central differences 1e-3 deg either side) times the offset,
    to 2e-2 (the offset is resolved to 0.6% by the float 180 - 5e-12 and its radians)."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    assert analyze(lk, 180.0, 4).omega[2] == 0.0
    h = 1e-3
    slope = (analyze(lk, 180.0 + h, 4).ratios[(2, 4)]
             - analyze(lk, 180.0 - h, 4).ratios[(2, 4)]) / (2 * h)
    for t in (180.0 - 5e-12, 180.0 + 5e-12):
        st = analyze(lk, t, 4)
        assert st.ratios[(2, 4)] != 0.0 and st.omega[2] != 0.0
        assert st.ratios[(2, 4)] == pytest.approx(slope * (t - 180.0), rel=2e-2)
        assert math.isfinite(st.ratios[(4, 2)])


def test_p12_of_a_tiny_linkage_has_no_negative_zero():
    """Lengths (2, 4, 5, 6) * 2^-1030 (exact, subnormal): at theta1 = 270 deg P12 is
    (a1 cos 270, a1 sin 270) = (-1.8e-16 a1, -a1); the x coordinate, 1e-325, underflows to zero
    and must print as 0.0, not -0.0, as every centre coordinate does; |P12| = a1."""
    a = tuple(x * 2.0**-1030 for x in CRANK_ROCKER)
    st = analyze(Linkage(*a), 270.0)
    x, y = st.icv["P12"]
    assert x == 0.0 and math.copysign(1.0, x) == 1.0 and repr(x) == "0.0"
    assert y == pytest.approx(-a[0], rel=1e-12)


def test_the_out_of_range_message_joins_two_ranges_with_or():
    """Driven by theta2, the drag-link (5, 6, 8, 2) closes where the diagonal |P14 P23|^2 =
    25 + 36 + 60 cos theta2 lies in [(8 - 2)^2, (8 + 2)^2] (law of cosines): cos theta2 in
    [-25/60, 39/60], two ranges [-t2, -t1] and [t1, t2] with t1 = acos(39/60), t2 = acos(-25/60).
    At theta2 = 0 the message gives both, rounded inward to 4 places, joined by ' or '."""
    t1, t2 = math.degrees(math.acos(39 / 60)), math.degrees(math.acos(-25 / 60))

    def rng(lo, hi):
        return f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}]"

    with pytest.raises(OutOfRangeError) as err:
        analyze(Linkage(5.0, 6.0, 8.0, 2.0), 0.0, 2)
    assert str(err.value).endswith(f"it must lie in {rng(-t2, -t1)} or {rng(t1, t2)} deg")


def test_p23_of_a_tiny_linkage_has_no_negative_zero():
    """Lengths (5, 6, 8, 2) * 2^-1030 (exact, subnormal), driven by theta4 = 104.47751218593 deg,
    next to acos(-a4 / a3) = acos(-1/4) where P23 = (a4 + a3 cos theta4, a3 sin theta4) lies on
    the y axis: its x coordinate (under 1e-323 in magnitude, law of cosines) underflows to zero
    and must not print as -0.0; its height is a3 sin theta4."""
    a = tuple(x * 2.0**-1030 for x in (5.0, 6.0, 8.0, 2.0))
    t = 104.47751218593
    st = analyze(Linkage(*a), t, 4, "minus")
    x, y = st.icv["P23"]
    assert abs(x) < 1e-322 and repr(x) != "-0.0"
    assert y == pytest.approx(a[2] * math.sin(math.radians(t)), rel=1e-9)
