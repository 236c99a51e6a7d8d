"""Mutation-killing tests for ``fourbar.extrema`` (issue 22, sample extB).

Kills: ``x__branch_values__mutmut_9`` (the branch's g evaluated without theta1),
``x__regular__mutmut_17`` (the flat pose at theta1 = -180 deg tested modulo 3 pi),
``x__solve_mode__mutmut_18`` / ``_29`` / ``_103`` (the ratio and alpha4 flat-pose notes: the
caller's list and the condition's name), ``x_alpha4_extrema__mutmut_3`` (the default input
rate) and ``x_extrema__mutmut_63`` / ``_69`` (the coupler extremes of ``extrema(...,
beyond=True, coupler=...)``: computed, in the right mode and at the right rate).

Independent routes: the kernel's loop closure (``fourbar.analyze``) for theta4, the ratio and
theta4''; Eq. (36) written out (a3 sin theta4 - a1 sin theta1); the flat pose checked as the
diagonal P12-P34 equal to |a2 - a3| or a2 + a3 (law of cosines); the coupler point's speed by a
central difference of its loop-closure position (``pose_extras(...).coupler.xy``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import Linkage, analyze
from fourbar import extrema as E
from fourbar.kinematics.extras import pose_extras


def wrap180(d: float) -> float:
    return (d + 180.0) % 360.0 - 180.0


def diagonal(a, t1_deg: float) -> float:
    """|P34 - P12| by the law of cosines (ground a4 from P14 to P34, crank a1 at theta1)."""
    a1, _, _, a4 = a
    t = math.radians(t1_deg)
    return math.sqrt(a1 * a1 + a4 * a4 - 2 * a1 * a4 * math.cos(t))


def is_flat(a, t1_deg: float) -> bool:
    """The coupler-output triangle (diagonal, a2, a3) is flat: the four joints are collinear."""
    d, a2, a3 = diagonal(a, t1_deg), a[1], a[2]
    return min(abs(d - (a2 + a3)), abs(d - abs(a2 - a3))) <= 1e-12 * max(a)


# --- _branch_values --------------------------------------------------------------------------


def test_branch_values_is_eq36_along_the_kernels_branch():
    """_branch_values(..., (UNIT,)) along every segment of both modes is Eq. (36),
    a3 sin theta4 - a1 sin theta1, with theta4 from the kernel's loop closure at the same
    theta1 (abs 1e-9 on a unit-size linkage: theta4 agrees to ~1e-11 rad)."""
    lk = Linkage(*Linkage(5.0, 6.0, 8.0, 2.0).unit)
    a1, _, a3, _ = lk.a
    fr = E._Freudenstein(lk)
    for sigma, mode in ((-1, "minus"), (1, "plus")):
        for seg in E._segments(lk, sigma):
            u = np.linspace(seg.u0, seg.u1, 7)[1:-1]
            vals = E._branch_values(lk, fr, seg, u, (E.UNIT, E.UNIT))
            assert vals.shape == (2, len(u))
            t1 = seg.t1(u)
            for k, x in enumerate(t1):
                t4 = math.radians(analyze(lk, math.degrees(x), mode=mode).theta[4])
                want = a3 * math.sin(t4) - a1 * math.sin(x)
                assert vals[0, k] == pytest.approx(want, abs=1e-9)
                assert vals[1, k] == vals[0, k]


# --- _regular and the flat-pose notes --------------------------------------------------------


def test_a_unit_root_at_minus_180_on_a_flat_pose_is_left_out():
    """Linkage(3, 4, 2, 3) is a change point (2 + 4 = 3 + 3) whose pose at theta1 = 180 deg is
    flat (diagonal a1 + a4 = 6 = a2 + a3): the coupler's parallel pose there is the flat pose
    itself. Mode plus finds it as theta1 = -180 deg (a hair above -pi); it is left out with the
    note naming it, in both modes, and _regular drops a root a few ulps above -pi as it drops
    one at +pi."""
    a = (3.0, 4.0, 2.0, 3.0)
    lk = Linkage(*a)
    assert lk.grashof == "change-point" and is_flat(a, 180.0)
    for mode in ("minus", "plus"):
        notes: list[str] = []
        got = E.unit_ratio_poses(lk, mode, notes)
        assert all(abs(wrap180(e["theta1"] - 180.0)) > 1e-4 for e in got)
        assert any(n.startswith("unit: theta1 = ") and "180.0000 is at (or next to) a change "
                   "point" in n for n in notes)
    for t1 in (-math.pi + 4 * 2.0**-52 * math.pi, math.pi, -math.pi + 1e-7):
        notes = []
        assert E._regular(lk, [(t1, math.pi), (1.0, 2.0)], "unit", notes) == [(1.0, 2.0)]
        assert len(notes) == 1 and notes[0].startswith("unit: theta1 = ")
    notes = []  # 1e-5 rad from the flat pose is kept: FLAT_TOL is 1e-6
    assert E._regular(lk, [(-math.pi + 1e-5, 0.0)], "unit", notes) == [(-math.pi + 1e-5, 0.0)]
    assert notes == []


def _flat_roots(monkeypatch, lk: Linkage, mode: str, t_ok: float):
    """Make _mode_roots report, for every condition, a root at the flat pose theta1 = 0 and
    a regular one at t_ok (radians), each with theta4 from the kernel's loop closure: the
    flat-pose roots a change-point linkage's resultant and branch pieces find next to theta1
    = 0 only at rounding level (whether they are found depends on the piece subdivision)."""
    flat = (0.0, math.radians(analyze(lk, 0.0, mode=mode).theta[4]))
    ok = (t_ok, math.radians(analyze(lk, math.degrees(t_ok), mode=mode).theta[4]))

    def fake(unit_lk, sigma, conds, fr=None):
        assert sigma == E.mode_sign(mode)
        return {c.key: [flat, ok] for c in conds}, []

    monkeypatch.setattr(E, "_mode_roots", fake)
    return ok


CP = (4.0, 3.0, 4.0, 5.0)
"""A change point (3 + 5 = 4 + 4), flat at theta1 = 0: diagonal |a1 - a4| = 1 = |a2 - a3|."""


def test_a_ratio_root_at_a_flat_pose_is_noted_in_the_callers_list_as_ratio(monkeypatch):
    """On the change point CP, a ratio root at the flat pose theta1 = 0 (thetadot4/thetadot1
    is 0/0 there) is left out and ratio_extrema appends one note, naming the condition
    "ratio", to the caller's list; the regular root is kept with the kernel's ratio there."""
    lk = Linkage(*CP)
    assert lk.grashof == "change-point" and is_flat(CP, 0.0) and E.special(lk) is None
    t_ok = _flat_roots(monkeypatch, lk, "plus", 0.5)[0]
    notes = ["kept"]
    got = E.ratio_extrema(lk, "plus", notes)
    assert notes[0] == "kept" and len(notes) == 2
    assert notes[1] == ("ratio: theta1 = 0.0000 is at (or next to) a change point (flat pose, "
                        "branches cross, ratio undefined); left out")
    (e,) = got
    assert e["theta1"] == pytest.approx(math.degrees(t_ok), rel=1e-15)
    st = analyze(lk, e["theta1"], 1, "plus")
    assert e["ratio"] == pytest.approx(st.ratios[(4, 1)], rel=1e-9)


@pytest.mark.parametrize("what", ["alpha4", "jerk4"])
def test_an_alpha4_or_jerk4_root_at_a_flat_pose_is_noted_by_its_name(monkeypatch, what):
    """On the change point CP, a theta4'' (or jerk) root at the flat pose theta1 = 0 is left
    out with a note naming its condition ("alpha4", "jerk4"); the regular root is kept with
    the kernel's omega4 = ratio at omega1 = 1."""
    lk = Linkage(*CP)
    assert is_flat(CP, 0.0)
    t_ok = _flat_roots(monkeypatch, lk, "minus", -0.7)[0]
    notes: list[str] = []
    fn = E.alpha4_extrema if what == "alpha4" else E.jerk4_extrema
    got = fn(lk, "minus", 1.0, notes)
    assert notes == [f"{what}: theta1 = 0.0000 is at (or next to) a change point (flat pose, "
                     "branches cross, ratio undefined); left out"]
    (e,) = got
    assert e["theta1"] == pytest.approx(math.degrees(t_ok), rel=1e-15)
    st = analyze(lk, e["theta1"], 1, "minus")
    assert e["omega4"] == pytest.approx(st.ratios[(4, 1)], rel=1e-9)


# --- alpha4_extrema's default rate -----------------------------------------------------------


def test_alpha4_extrema_defaults_to_a_unit_input_rate():
    """alpha4_extrema(lk) without omega1 is at thetadot1 = 1 rad/s: each extremum's omega4 is
    the kernel's velocity ratio there and its alpha4 the kernel's theta4'' at omega1 = 1,
    alpha1 = 0 (rel 1e-9; at omega1 = 2 they would be 2 and 4 times larger)."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    for mode in ("minus", "plus"):
        got = E.alpha4_extrema(lk, mode)
        assert got
        for e in got:
            st = analyze(lk, e["theta1"], 1, mode, 1.0, 0.0)
            assert e["omega4"] == pytest.approx(st.ratios[(4, 1)], rel=1e-9)
            assert e["alpha4"] == pytest.approx(st.alpha[4], rel=1e-9, abs=1e-12)


# --- extrema(..., beyond=True, coupler=...) --------------------------------------------------


def _speed(lk: Linkage, uv, mode: str, w: float, t_deg: float, h_deg: float = 1e-4) -> float:
    """|dP/dt| of the coupler point by a central difference of its loop-closure position
    (truncation ~ (h in rad)^2 ~ 3e-12 relative, rounding ~ 1e-16 / 1.7e-6 ~ 1e-10)."""
    def xy(t: float) -> np.ndarray:
        return np.array(pose_extras(lk, t, mode=mode, coupler=uv).coupler.xy, float)

    d = (xy(t_deg + h_deg) - xy(t_deg - h_deg)) / (2 * math.radians(h_deg))
    return abs(w) * float(np.hypot(*d))


def test_extrema_with_a_coupler_point_lists_its_speed_extremes_per_mode_at_the_rate():
    """extrema(lk, 3.0, beyond=True, coupler=(3, 1)) gives each mode the coupler point's speed
    extremes: at each listed theta1 the speed is 3 |dP/dtheta1| of that mode's loop-closure
    position (rel 1e-7), and it is a local max/min of the finite-difference speed (0.5 deg
    either side); the modes differ (the point's path is not symmetric)."""
    lk, uv, w = Linkage(5.0, 6.0, 8.0, 2.0), (3.0, 1.0), 3.0
    ex = E.extrema(lk, w, beyond=True, coupler=uv)
    seen = []
    for mode in ("minus", "plus"):
        m = ex.mode(mode)
        assert m.coupler_speed_extrema and m.coupler_accel_extrema is not None
        assert m.coupler_flags is not None
        assert "coupler_speed_extrema" in m.to_dict()
        for e in m.coupler_speed_extrema:
            s = _speed(lk, uv, mode, w, e.theta1)
            assert e.speed == pytest.approx(s, rel=1e-7)
            side = [_speed(lk, uv, mode, w, e.theta1 + d) for d in (-0.5, 0.5)]
            if e.kind == "max":
                assert all(x < e.speed for x in side)
            else:
                assert all(x > e.speed for x in side)
        seen.append([round(e.theta1, 6) for e in m.coupler_speed_extrema])
    assert seen[0] != seen[1]
