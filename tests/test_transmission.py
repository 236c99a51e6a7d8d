"""Issue 20: the transmission angle of a pose and its extremes over the motion, checked against
routes that share no code with fourbar's: the triangle P12 P23 P34 from the angle conventions,
the law of cosines on theta1 alone, and dense sampling with refinement."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from beyond_strategies import branch_samples, classed_linkages, input_poses
from hypothesis import given, settings
from strategies import joint_points

from fourbar import Linkage, analyze
from fourbar.cli import main
from fourbar.extrema import extrema, transmission_extrema
from fourbar.kinematics.extras import pose_extras


def _mu_geometry(lk: Linkage, st) -> float:
    """The angle at P23 between P23 -> P12 and P23 -> P34, from the pose's joint angles."""
    b, c = joint_points(lk, [st.theta[i] for i in range(1, 5)])
    u, w = b - c, lk.a4 - c
    return math.degrees(abs(np.angle(u / w)))


def _mu_law_of_cosines(lk: Linkage, theta1_deg: float) -> float:
    """mu from theta1 alone: the diagonal d = |P12 - P34| and the triangle (a2, a3, d)."""
    d2 = abs(lk.a1 * np.exp(1j * math.radians(theta1_deg)) - lk.a4) ** 2
    c = (lk.a2**2 + lk.a3**2 - d2) / (2 * lk.a2 * lk.a3)
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def test_table_one_pose():
    # Table I: theta3 = 207.5141 deg, so the angle at P23 is 207.5141 - 180 = 27.5141 deg
    assert round(pose_extras(Linkage(5, 6, 8, 2), 45.0).transmission, 4) == 27.5141


@settings(max_examples=120)
@given(input_poses())
def test_transmission_against_the_triangle_and_the_law_of_cosines(p):
    lk, t, mode = p
    mu = pose_extras(lk, t, 1, mode).transmission
    assert 0.0 <= mu <= 180.0
    assert mu == pytest.approx(_mu_geometry(lk, analyze(lk, t, 1, mode)), abs=1e-9)
    assert mu == pytest.approx(_mu_law_of_cosines(lk, t), abs=1e-7)  # acos: half the digits
    other = "plus" if mode == "minus" else "minus"
    assert mu == pytest.approx(pose_extras(lk, t, 1, other).transmission, abs=1e-9)


@settings(max_examples=40)
@given(classed_linkages())
def test_extremes_against_dense_sampling(lk):
    """Every reported extreme is the sampled extreme near it, and the sampled global max and
    min over the motion are among the reported ones (the ends of a rocker's range included)."""
    found = transmission_extrema(lk)
    assert found == transmission_extrema(lk, "plus")
    samples = [(t, _mu_law_of_cosines(lk, t)) for seg in branch_samples(lk, 2000, 0.0)
               for t in seg]
    values = [m for _, m in samples]
    reported = [e.transmission for e in found]
    # (at a dead centre mu ~ sqrt of the distance to the range's end: the end's last-digit
    # rounding moves the sampled mu by ~1e-6 deg, hence 1e-5)
    assert max(reported) == pytest.approx(max(values), abs=1e-5)
    assert min(reported) == pytest.approx(min(values), abs=1e-5)
    for e in found:
        assert e.transmission == pytest.approx(_mu_law_of_cosines(lk, e.theta1), abs=1e-5)
        # a local extreme: every sample within 5 deg of it is on the right side
        near = [m for t, m in samples if abs(math.remainder(t - e.theta1, 360.0)) < 5.0]
        if e.kind == "max":
            assert max(near) <= e.transmission + 1e-9
        else:
            assert min(near) >= e.transmission - 1e-9
        assert e.at in ("crossing", "dead-centre", "change-point")


def test_rocker_ends_are_dead_centres():
    lk = Linkage(7, 13, 8, 16)  # triple rocker, the paper's Eq. (23) linkage
    (lo, hi), = lk.range_of_motion(1)
    found = {round(e.theta1, 6): e for e in transmission_extrema(lk)}
    for end in (lo, hi):
        e = found[round(end, 6)]
        assert (e.transmission, e.kind, e.at) == (180.0, "max", "dead-centre")
        # at the end of its range the input is at a dead centre: coupler and output collinear
        st = analyze(lk, end)
        assert "dead-centre" in st.flags
        assert pose_extras(lk, end).transmission == pytest.approx(180.0, abs=1e-5)


@pytest.mark.parametrize("lengths, want", [
    # parallelogram a1 = a3, a2 = a4: flat at theta1 = 0 (d = a4 - a1 = a3 - a2) and 180
    ((2, 1, 2, 1), [(0.0, 0.0, "change-point"), (180.0, 180.0, "change-point")]),
    # rhombus: P12 on P34 at theta1 = 0 (mu = 0 as a limit) and flat at 180
    ((1, 1, 1, 1), [(0.0, 0.0, "change-point"), (180.0, 180.0, "change-point")]),
    # kite a1 = a2, a3 = a4: at theta1 = 0, d = a4 - a1 = a3 - a2 (flat); at 180 mu from
    # cos mu = (1 + 9 - 16) / 6 = -1, flat too
    ((1, 1, 3, 3), [(0.0, 0.0, "change-point"), (180.0, 180.0, "change-point")]),
])
def test_special_linkages_exactly(lengths, want):
    got = [(e.theta1, e.transmission, e.at) for e in transmission_extrema(Linkage(*lengths))]
    assert got == want


def test_crank_rocker_closed_form():
    # a = (2, 4, 5, 6): d = 4 at theta1 = 0, d = 8 at 180: cos mu = 25/40 and -23/40
    got = transmission_extrema(Linkage(2, 4, 5, 6))
    assert [e.theta1 for e in got] == [0.0, 180.0]
    assert got[0].transmission == pytest.approx(math.degrees(math.acos(25 / 40)), abs=1e-12)
    assert got[1].transmission == pytest.approx(math.degrees(math.acos(-23 / 40)), abs=1e-12)


def test_cli_analyze_adds_transmission_and_keeps_the_old_keys(capsys):
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "45", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    old = {"linkage", "grashof", "driver", "mode", "theta", "v", "ratios", "icv", "kennedy",
           "collineation_axis", "omega", "alpha", "flags"}
    assert set(d) == old | {"transmission", "jerk"}
    assert round(d["transmission"], 4) == 27.5141


def test_cli_extrema_adds_per_mode_keys(capsys):
    assert main(["extrema", "2", "4", "5", "6", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for m in d["modes"]:
        assert list(m)[:6] == ["mode", "ratio_extrema", "unit_ratio", "alpha4_extrema",
                               "notes", "constant_ratio"]
        assert [e["theta1"] for e in m["transmission_extrema"]] == [0.0, 180.0]
        assert set(m["jerk4_extrema"][0]) >= {"theta1", "jerk4"}
    # the library's default shape is unchanged
    assert "transmission_extrema" not in extrema(Linkage(2, 4, 5, 6)).to_dict()["modes"][0]


def test_cli_help_writes_rates_with_dots(capsys):
    for cmd in ("analyze", "extrema", "curve"):
        with pytest.raises(SystemExit):
            main([cmd, "--help"])
        out = capsys.readouterr().out
        assert "theta1'" not in out and "theta4'" not in out and "theta_i'" not in out
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "45"]) == 0
    out = capsys.readouterr().out
    assert "transmission angle mu = 27.5141 deg" in out
    assert "theta_i'" not in out and "theta1'" not in out


# -- limit positions and circuits from the IO discriminant (Lecture 7) ------------------------

from fourbar.kinematics.circuits import follow_circuit  # noqa: E402
from fourbar.kinematics.limits import discriminant, limits  # noqa: E402


@settings(max_examples=60)
@given(classed_linkages())
def test_limits_match_the_range_of_motion_and_the_grashof_count(lk):
    """The roots of the discriminant are the ends of the range of motion (Lecture 1's triangle
    inequality, another route), the sign of Delta says whether the chain closes (by solving
    the pose), and a Grashof linkage has two circuits, a non-Grashof one one."""
    lim = limits(lk)
    rom = lk.range_of_motion(1)
    ends = sorted(x for iv in (rom or []) for x in iv if abs(x) != 180.0)
    assert [round(t, 6) for t in lim.positions] == [round(math.remainder(t, 360.0), 6)
                                                    for t in sorted(ends, key=lambda x:
                                                                    math.remainder(x, 360.0))]
    assert lim.circuits == (1 if lk.grashof == "triple-rocker" else 2)
    for t in np.linspace(-179.0, 179.0, 37):
        closes = True
        try:
            analyze(lk, float(t))
        except Exception:  # noqa: BLE001 - out of range
            closes = False
        d = discriminant(lk, float(t))
        if abs(d) > 1e-9:
            assert closes == (d > 0), (t, d)


def test_a_triple_rockers_one_circuit_passes_both_modes():
    """follow_circuit (continuation, no discriminant) from a mode-minus pose reaches the
    mode-plus pose at the same input angle: one circuit."""
    lk = Linkage(7, 13, 8, 16)
    assert limits(lk).circuits == 1
    path = follow_circuit(lk, 60.0, step=0.5)
    assert set(path.input_mode) == {"minus", "plus"}


@pytest.mark.parametrize("lengths, crossings", [((2, 1, 2, 1), (0.0, 180.0)),
                                                ((4, 1, 3, 6), (0.0,)),
                                                ((3, 5, 4, 2), (0.0,))])
def test_change_points_are_crossings(lengths, crossings):
    lim = limits(Linkage(*lengths))
    assert lim.crossings == crossings and lim.circuits == 2
