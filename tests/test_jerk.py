"""Issue 20: the jerk (third time derivative) of every joint, and the extremes of the output
jerk at constant input rate, checked against finite differences of the accelerations, against
implicit differentiation of Freudenstein's equation (another route), and against dense
sampling with refinement."""

from __future__ import annotations

import json
import math

import pytest
from beyond_strategies import branch_samples, classed_linkages, input_poses
from hypothesis import given, settings
from hypothesis import strategies as st

from fourbar import Linkage, analyze
from fourbar.cli import main
from fourbar.extrema import jerk4_extrema, output_derivatives
from fourbar.kinematics.extras import pose_extras


def _jerk_fd(lk, t, mode, driver, w, al, h=1e-3):
    """d/ds of alpha_i along the driver's motion theta_d(s) = t + w s + al s^2 / 2 (its jerk
    is 0) by the fourth-order central stencil, from analyze alone (the accelerations' route)."""
    out = []
    for s in (2 * h, h, -h, -2 * h):
        th = t + math.degrees(w * s + 0.5 * al * s * s)
        out.append(analyze(lk, th, driver, mode, w + al * s, al).alpha)
    return {i: (-out[0][i] + 8 * out[1][i] - 8 * out[2][i] + out[3][i]) / (12 * h)
            for i in range(1, 5)}


@settings(max_examples=150)
@given(input_poses(), st.floats(0.5, 3.0), st.floats(-2.0, 2.0))
def test_jerk_against_finite_differences_of_accelerations(p, w, al):
    lk, t, mode = p
    ex = pose_extras(lk, t, 1, mode, w, al)
    # a step well inside the distance to a rocker's toggle (where the derivatives grow)
    ends = [x for iv in (lk.range_of_motion(1) or []) for x in iv]
    dist = min([math.radians(abs(t - x)) for x in ends] + [1.0])
    fd = _jerk_fd(lk, t, mode, 1, w, al, h=min(1e-3, 0.02 * dist) / w)
    scale = max(abs(v) for v in fd.values()) + w**3
    for i in range(1, 5):
        assert ex.jerk[i] == pytest.approx(fd[i], abs=2e-6 * scale), i
    assert ex.jerk[1] == 0.0  # the driver's jerk is given: 0


@settings(max_examples=60)
@given(input_poses())
def test_output_jerk_against_freudenstein_at_constant_rate(p):
    """theta4''' at constant theta1' from the loop closure's Faa di Bruno recursion (the
    kernel) and from Freudenstein's equation by truncated Taylor series (extrema.py)."""
    lk, t, mode = p
    w = 2.0
    j = pose_extras(lk, t, 1, mode, w, 0.0).jerk[4]
    d = output_derivatives(lk, t, mode, w, 3)
    assert j == pytest.approx(d[2], rel=1e-8, abs=1e-9 * (abs(d[0]) ** 3 + w**3))


@pytest.mark.parametrize("driver", [2, 3, 4])
def test_jerk_of_other_drivers(driver):
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 45.0)
    t = st.theta[driver]
    ex = pose_extras(lk, t, driver, "minus" if driver in (1,) else _mode_of(lk, st, driver),
                     1.5, 0.3)
    fd = _jerk_fd(lk, t, ex.mode, driver, 1.5, 0.3, h=1e-4)
    for i in range(1, 5):
        assert ex.jerk[i] == pytest.approx(fd[i], rel=1e-5, abs=1e-6)


def _mode_of(lk, st, driver):
    """The mode in which driving ``driver`` at its angle reproduces the pose ``st``."""
    for mode in ("minus", "plus"):
        if abs(analyze(lk, st.theta[driver], driver, mode).theta[1] - st.theta[1]) < 1e-9:
            return mode
    raise AssertionError("no mode reproduces the pose")


def _jerk4(lk, t, mode, w):
    return pose_extras(lk, t, 1, mode, w, 0.0).jerk[4]


def _refine(f, a, b, kind):
    """Golden-section search for the max (or min) of f on [a, b]."""
    g = (math.sqrt(5) - 1) / 2
    sgn = -1.0 if kind == "max" else 1.0
    c, d = b - g * (b - a), a + g * (b - a)
    for _ in range(80):
        if sgn * f(c) < sgn * f(d):
            b, d = d, c
            c = b - g * (b - a)
        else:
            a, c = c, d
            d = a + g * (b - a)
    return 0.5 * (a + b)


@settings(max_examples=25)
@given(classed_linkages(), st.sampled_from(["minus", "plus"]))
def test_jerk_extremes_against_dense_sampling(lk, mode):
    """Every local extreme of the sampled output jerk (away from a rocker's toggles, where it
    diverges) is one that jerk4_extrema reports, at the refined theta1 and value; and every
    reported one is a sampled local extreme."""
    w = 1.5
    found = jerk4_extrema(lk, mode, w)
    sampled = []
    for seg in branch_samples(lk, 1500, 0.02):
        vals = [_jerk4(lk, t, mode, w) for t in seg]
        for k in range(1, len(seg) - 1):
            for kind, better in (("max", lambda x, y: x > y), ("min", lambda x, y: x < y)):
                if better(vals[k], vals[k - 1]) and not better(vals[k + 1], vals[k]) \
                        and vals[k] != vals[k + 1]:
                    t = _refine(lambda x: _jerk4(lk, x, mode, w), seg[k - 1], seg[k + 1], kind)
                    sampled.append((t, _jerk4(lk, t, mode, w), kind))
    for t, j, kind in sampled:
        hit = [e for e in found if abs(math.remainder(e.theta1 - t, 360.0)) < 1e-4]
        assert len(hit) == 1, (t, j, kind, found)
        assert hit[0].kind == kind
        assert hit[0].jerk4 == pytest.approx(j, rel=1e-7, abs=1e-9)
    lo_hi = lk.range_of_motion(1)
    for e in found:
        if lo_hi and any(min(abs(e.theta1 - lo), abs(e.theta1 - hi)) < 0.03 * (hi - lo)
                         for lo, hi in lo_hi):
            continue  # inside the band next to a toggle that the sampling leaves out
        assert any(abs(math.remainder(e.theta1 - t, 360.0)) < 1e-4 for t, _, _ in sampled), e


def test_table_linkage_jerk_extremes_are_roots_of_the_fourth_derivative():
    lk = Linkage(5, 6, 8, 2)
    for e in jerk4_extrema(lk, "minus", 10.0):
        d = output_derivatives(lk, e.theta1, "minus", 10.0, 5)
        assert d[2] == pytest.approx(e.jerk4, rel=1e-12)
        assert abs(d[3]) <= 1e-7 * max(abs(x) for x in d[:3]) * 10.0
        assert (d[4] < 0) == (e.kind == "max")


def test_parallelogram_branch_has_no_jerk():
    # on the parallelogram branch theta4 = theta1: at constant rate every jerk is 0
    lk = Linkage(2, 1, 2, 1)
    for t in (30.0, 90.0, 150.0):
        for mode in ("minus", "plus"):
            st = analyze(lk, t, 1, mode)
            if abs(st.theta[4] - t) < 1e-9:
                ex = pose_extras(lk, t, 1, mode, 3.0, 0.0)
                assert all(abs(ex.jerk[i]) < 1e-9 for i in range(1, 5))


def test_dead_centre_jerk_is_undefined_not_a_crash(capsys):
    lk = Linkage(7, 13, 8, 16)
    (lo, hi), = lk.range_of_motion(1)
    ex = pose_extras(lk, hi, 1, "minus")
    assert ex.singular == "dead-centre"
    assert ex.jerk[1] == 0.0 and all(math.isnan(ex.jerk[i]) for i in (2, 3, 4))
    assert main(["analyze", "7", "13", "8", "16", "--theta1", repr(hi), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["jerk"] == {"1": 0.0, "2": None, "3": None, "4": None}


def test_cli_jerk_json(capsys):
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "45", "--omega1", "10",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    want = output_derivatives(Linkage(5, 6, 8, 2), 45.0, "minus", 10.0, 3)[2]
    assert d["jerk"]["4"] == pytest.approx(want, rel=1e-10)
    assert d["jerk"]["1"] == 0.0
