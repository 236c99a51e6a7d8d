"""Circuits vs assembly modes (issue 11, item 4): a motion driven by the output passes the
input's dead centre and changes the input's assembly mode there, continuously.

Independent checks: loop closure written here from the lengths and angles (not the package's
helper), the dead-centre angle from the law of cosines (d = a2 + a3), and the public ``sweep``
driven by the output, which must agree with the continuation pose by pose.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import FourbarError, Linkage, OutOfRangeError, solve, sweep
from fourbar.kinematics.circuits import follow_circuit

TRIPLE = (7.0, 13.0, 8.0, 16.0)  # the paper's Eq. (23) linkage, a non-Grashof triple-rocker


def _closure(a, theta_deg):
    """|P12 + a2 e^{i varphi2} - P23| with P23 from the output side (written independently)."""
    a1, a2, a3, a4 = a
    t1, t2, _, t4 = np.radians(np.asarray(theta_deg)).T
    x = a1 * np.cos(t1) + a2 * np.cos(t1 + t2) - a4 - a3 * np.cos(t4)
    y = a1 * np.sin(t1) + a2 * np.sin(t1 + t2) - a3 * np.sin(t4)
    return np.hypot(x, y)


def _dead_centre_theta1(a):
    """The input's dead centre: coupler and output in one line, d = |P12 P34| = a2 + a3."""
    a1, a2, a3, a4 = a
    return math.degrees(math.acos((a1**2 + a4**2 - (a2 + a3) ** 2) / (2 * a1 * a4)))


def _wrap(d):
    return (np.asarray(d) + 180.0) % 360.0 - 180.0


def test_dead_centre_angle_is_127_383():
    assert _dead_centre_theta1(TRIPLE) == pytest.approx(127.3832, abs=5e-5)


def test_output_driven_sweep_crosses_the_input_dead_centre_and_changes_mode():
    """The public sweep, driven by theta4, passes theta1 = 127.383 deg: theta1 rises to the
    dead centre and falls back, sin(theta3) changes sign, and every pose closes the loop."""
    lk = Linkage(*TRIPLE)
    th1_dc = _dead_centre_theta1(TRIPLE)
    # the output angle at the dead centre, from the straightened triangle P14 P23 P34
    at_dc = solve(lk, th1_dc - 1e-9, mode="minus").theta
    t4 = np.linspace(at_dc[3] - 10.0, at_dc[3] + 10.0, 2001)
    for mode4 in ("minus", "plus"):
        sw = sweep(lk, t4, driver=4, mode=mode4)
        if abs(_wrap(sw.theta[1000, 0] - th1_dc)) < 0.5:
            break
    th = sw.theta
    assert np.max(_closure(TRIPLE, th)) < 1e-12 * lk.scale
    assert np.max(np.abs(_wrap(np.diff(th, axis=0)))) < 0.1  # continuous: small steps only
    assert np.max(th[:, 0]) == pytest.approx(th1_dc, abs=1e-6)  # reaches, never passes, 127.383
    s3 = np.sin(np.radians(th[:, 2]))
    assert s3[0] * s3[-1] < 0  # the input's assembly mode differs on the two sides
    assert np.count_nonzero(np.diff(np.sign(s3))) == 1
    # driving the input instead, the sweep cannot go past its dead centre
    with pytest.raises(OutOfRangeError):
        sweep(lk, [th1_dc + 0.01])


def test_follow_circuit_through_the_input_dead_centre():
    lk = Linkage(*TRIPLE)
    c = follow_circuit(lk, 60.0, mode="minus", step=0.5)
    assert c.closed
    # continuity against loop closure, and no joint jumps
    assert np.max(_closure(TRIPLE, c.theta)) < 1e-12 * lk.scale
    assert c.max_step() <= 0.5 + 1e-12
    assert np.max(np.abs(_wrap(np.diff(c.theta, axis=0)))) <= 0.5 + 1e-12
    # the one circuit of a triple-rocker covers both input modes: two changes, at +-127.383
    changes = c.mode_changes()
    assert len(changes) == 2
    dc = _dead_centre_theta1(TRIPLE)
    got = sorted(_wrap(ch.theta[0]) for ch in changes)
    assert got == pytest.approx([-dc, dc], abs=1e-7)
    for ch in changes:
        assert ch.before != ch.after
        assert abs(math.sin(math.radians(ch.theta[2]))) < 1e-9  # theta3 = 0: stretched out
        # through the input's dead centre the output drives
        assert set(c.driver[ch.index - 1: ch.index + 2].tolist()) == {4}
    # the input swings exactly over its range; the output over its own
    (lo1, hi1), = lk.range_of_motion(1)
    assert np.max(_wrap(c.theta[:, 0])) == pytest.approx(hi1, abs=1e-3)
    assert np.min(_wrap(c.theta[:, 0])) == pytest.approx(lo1, abs=1e-3)
    (lo4, hi4), = lk.range_of_motion(4)
    assert np.min(c.theta[:, 3]) == pytest.approx(lo4, abs=1e-3)
    assert np.max(c.theta[:, 3]) == pytest.approx(hi4, abs=1e-3)


def test_follow_circuit_agrees_with_the_output_driven_sweep():
    """Each continuation pose driven by theta4 is the sweep's pose in one of theta4's modes."""
    lk = Linkage(*TRIPLE)
    c = follow_circuit(lk, 60.0, step=1.0)
    idx = np.nonzero(c.driver == 4)[0][5:40]
    for k in idx:
        both = [sweep(lk, [c.theta[k, 3]], driver=4, mode=m).theta[0] for m in ("minus", "plus")]
        assert min(np.max(np.abs(_wrap(b - c.theta[k]))) for b in both) < 1e-9


@pytest.mark.parametrize("a", [(5, 6, 8, 2), (2, 7, 6, 8)])
def test_a_crank_keeps_its_mode_all_the_way_round(a):
    """Where the input turns fully its triangle never degenerates: no mode change."""
    c = follow_circuit(Linkage(*a), 45.0, mode="plus")
    assert c.closed and c.mode_changes() == []
    assert set(c.input_mode) == {"plus"}
    assert np.max(_closure(a, c.theta)) < 1e-12 * sum(a)


@pytest.mark.parametrize("bad", [{"step": 0.0}, {"step": 11.0}, {"direction": 0},
                                 {"drivers": (5,)}, {"drivers": ()}])
def test_bad_arguments_are_refused(bad):
    with pytest.raises(FourbarError):
        follow_circuit(Linkage(*TRIPLE), 60.0, **bad)
