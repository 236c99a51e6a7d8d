"""Mutation-killing tests for centres, circuits, extras and rates of ``fourbar.kinematics``
(issue 22, helper kinA).

Kills ``centres.x_collineation_axis__mutmut_79`` (a vertical axis keeps +y),
``centres.x_kennedy_ratio__mutmut_10`` (homogeneous q with W != 1),
``centres.x_kennedy_ratio__mutmut_31`` (a coincident p and r divide quietly),
``circuits.x_follow_circuit__mutmut_89`` (a closing pose exactly one step from the start),
``extras.x_pose_extras__mutmut_43`` / ``_59`` / ``_73`` / ``_166`` (the rate-bound and
out-of-range messages, the singular flag) and ``rates.x__dot__mutmut_21`` (a general
coefficient). ``centres.x_icv_one__mutmut_22`` is equivalent (hypot(0, x) == hypot(x)).

Independent facts only: poses built by hand from integer joint points, circle intersections of
``test_mutants_kinematics``, the law of cosines, the flat triangles of a toggle and a fold.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from test_mutants_kinematics import angles_of, points, sigma_of

from fourbar import FourbarError, Linkage
from fourbar.errors import OutOfRangeError
from fourbar.kinematics.centres import collineation_axis, icv_one, kennedy_ratio
from fourbar.kinematics.circuits import follow_circuit
from fourbar.kinematics.extras import pose_extras
from fourbar.kinematics.rates import _dot


def test_a_vertical_collineation_axis_points_up():
    """Joint points P12 = (1, 2), P23 = (-2, 8) with a4 = 6 (a1 = sqrt 5, a2 = sqrt 45,
    a3 = sqrt 128): the coupler line through (1, 2) and (-2, 8) meets the ground at (2, 0)
    (P13), the input line y = 2x meets the output line through (6, 0) and (-2, 8) at (2, 4)
    (P24). Both lie on x = 2, every coordinate exact in floats, so the axis is vertical: the
    documented orientation is positive y, direction (0, 1)."""
    a = (math.sqrt(5.0), math.sqrt(45.0), math.sqrt(128.0), 6.0)
    c = icv_one(a, (1.0, 2.0, -2.0, 8.0))
    assert c["P13"][0] / c["P13"][2] == 2.0 and c["P13"][1] == 0.0
    assert (c["P24"][0] / c["P24"][2], c["P24"][1] / c["P24"][2]) == (2.0, 4.0)
    axis = collineation_axis(a, None, c)
    assert axis["point"] == [2.0, 0.0]
    assert axis["direction"] == [0.0, 1.0]
    assert math.copysign(1.0, axis["direction"][0]) == 1.0  # +0.0, not a flipped -0.0


def test_kennedy_ratio_of_homogeneous_points_with_any_weight():
    """On the x axis, p at t = 1, q at t = 3 given as (6, 0, 2), r at t = 5: the ratio
    (t_q - t_p)/(t_r - t_p) is 2/4 = 1/2 whatever the (nonzero) weights of the homogeneous
    points; with r as (10, 0, 2) too, and with p at infinity it is 1."""
    u = np.array([1.0, 0.0])
    p, q, r = np.array([1.0, 0.0, 1.0]), np.array([6.0, 0.0, 2.0]), np.array([5.0, 0.0, 1.0])
    assert float(kennedy_ratio(p, q, r, u)) == 0.5
    assert float(kennedy_ratio(p, q, np.array([10.0, 0.0, 2.0]), u)) == 0.5
    assert float(kennedy_ratio(np.array([1.0, 0.0, 0.0]), q, r, u)) == 1.0


def test_kennedy_ratio_is_quietly_infinite_when_r_is_p():
    """p = r = (2, 0), q = (3, 0) on the x axis: (t_q - t_p)/(t_r - t_p) = 1/0, the infinite
    ratio of a dead centre (P13 on P34), returned as +inf with no RuntimeWarning even when
    numpy is set to warn on division by zero."""
    u = np.array([1.0, 0.0])
    p, q = np.array([2.0, 0.0, 1.0]), np.array([3.0, 0.0, 1.0])
    with warnings.catch_warnings(), np.errstate(divide="warn"):
        warnings.simplefilter("error")
        got = float(kennedy_ratio(p, q, p.copy(), u))
    assert got == math.inf


def test_a_crank_driven_drag_link_circuit_closes_without_a_repeated_pose():
    """The drag link (5, 6, 8, 2) driven by theta1 alone (direction 1) in steps of 4 deg from
    90 deg: every pose is the circle-intersection oracle's pose at its theta1 in the start's
    mode (a crank of a drag link keeps it), theta1 advances by a positive amount of at most
    4 deg each step and the motion comes back to the very first pose after one turn. Here the
    pose before the last lies exactly 4 deg (theta1 = 86) from the start: the closing pose
    replaces the solved one, so no step is a zero step."""
    a, step, t0 = (5.0, 6.0, 8.0, 2.0), 4.0, 90.0
    c = follow_circuit(Linkage(*a), t0, mode="minus", step=step, drivers=(1,))
    assert c.closed and np.array_equal(c.theta[-1], c.theta[0])
    branch = next(s for s in (-1, 1) if sigma_of(a, *points(a, math.radians(t0), s), 1) == -1)
    want = np.degrees([angles_of(a, *points(a, math.radians(t), branch)) for t in c.theta[:, 0]])
    assert np.abs((c.theta - want + 180.0) % 360.0 - 180.0).max() < 1e-9
    d1 = np.diff(c.theta[:, 0]) % 360.0
    assert d1.min() > 0.0 and d1.max() <= step
    assert d1.sum() == 360.0  # one turn, dyadic increments of 4 deg: exact
    assert c.theta[-2, 0] == t0 - step


def test_pose_extras_refuses_huge_rates_with_the_bound():
    """A driver rate above 1e100 rad/s (or acceleration above 1e200, jerk above 1e300) is
    refused with the sentence naming the bound and that it holds for the powers alike."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    msg = r"^the driver's rates must be at most 1e100 rad/s \(their powers alike\)$"
    for kw in ({"omega": 1e101}, {"alpha": -1e201}, {"jerk": 1e301}):
        with pytest.raises(FourbarError, match=msg):
            pose_extras(lk, 45.0, **kw)


@pytest.mark.parametrize("driver", [1, 4])
def test_pose_extras_out_of_range_names_the_driver_and_its_range(driver):
    """The triple-rocker (7, 13, 8, 16): theta1 reaches its dead centre when P12 is a2 + a3 = 21
    from P34, cos theta1 = (7^2 + 16^2 - 21^2)/(2 7 16); theta4 when P23 is a1 + a2 = 20 from
    P14, cos(180 - theta4) = (8^2 + 16^2 - 20^2)/(2 8 16). Beyond that the error names the joint
    and prints the range rounded inward to 4 decimals."""
    a = (7.0, 13.0, 8.0, 16.0)
    if driver == 1:
        end = math.degrees(math.acos((49 + 256 - 441) / 224))
        lo, hi = -end, end
    else:
        end = 180.0 - math.degrees(math.acos((64 + 256 - 400) / 256))
        lo, hi = end, 360.0 - end
    ends = f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}]"
    outside = 180.0 if driver == 1 else 0.0
    with pytest.raises(OutOfRangeError) as info:
        pose_extras(Linkage(*a), outside, driver=driver)
    assert str(info.value) == (f"theta{driver} outside the range of motion of "
                               f"Linkage(a1=7, a2=13, a3=8, a4=16): it must lie in {ends} deg")


def test_pose_extras_flags_a_dead_centre():
    """(2, 3, 3, 4) driven by theta4 = 90 deg: P23 = (4, 3) is 5 = a1 + a2 from P14, the
    far triangle is flat (input and coupler in line) while the driver's own (5, 3, 4) is not:
    a dead centre, not a change point. The other joints' jerks are undefined (nan), the
    driver's is the given one; the transmission angle is that of coupler (2.4, 1.8) and output
    (0, 3), acos(0.6)."""
    ex = pose_extras(Linkage(2.0, 3.0, 3.0, 4.0), 90.0, driver=4, jerk=2.5)
    assert ex.singular == "dead-centre"
    assert ex.jerk[4] == 2.5 and all(math.isnan(ex.jerk[i]) for i in (1, 2, 3))
    assert ex.transmission == pytest.approx(math.degrees(math.acos(0.6)), rel=1e-12)


def test_pose_extras_flags_a_change_point():
    """(2, 4, 3, 3) at theta1 = 0 lies flat on the ground line (a1 + a2 = a3 + a4 = 6):
    both diagonal triangles are flat, a change point; the coupler point's rates are nan."""
    ex = pose_extras(Linkage(2.0, 4.0, 3.0, 3.0), 0.0, coupler=(1.0, 1.0))
    assert ex.singular == "change-point"
    assert ex.coupler.xy == (3.0, 1.0)
    assert all(math.isnan(x) for x in (*ex.coupler.v, *ex.coupler.a))


def test_dot_with_general_coefficients():
    """_dot is sum(c * v): (2, 1, -1, 0.5) . (3, 5, 7, 4) = 6 + 5 - 7 + 2 = 6, and on arrays
    elementwise; an all-zero coefficient row gives 0.0."""
    assert _dot((2.0, 1.0, -1.0, 0.5), (3.0, 5.0, 7.0, 4.0)) == 6.0
    got = _dot((2.0, 1.0), (np.array([1.0, -3.0]), np.array([4.0, 0.5])))
    assert got.tolist() == [6.0, -5.5]
    assert _dot((0.0, -0.0), (np.array([1.0]), 2.0)) == 0.0
