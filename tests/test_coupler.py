"""Issue 20: a point fixed to the coupler, its position, velocity and acceleration, checked
against the angle conventions' geometry (complex numbers, no fourbar kernel), finite
differences of its position in time, and the output link's own rotation about P34."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from beyond_strategies import input_poses
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import joint_points

from fourbar import Linkage, analyze
from fourbar.cli import main
from fourbar.kinematics.extras import pose_extras

coords = st.floats(min_value=-8.0, max_value=8.0, allow_nan=False)


def _point(lk, theta, u, v) -> complex:
    """P12 + (u + i v) e^{i phi2}, from the four joint angles (degrees)."""
    b, c = joint_points(lk, theta)
    return complex(b + (c - b) / lk.a2 * complex(u, v))


def _xy(lk, t, mode, u, v) -> complex:
    st_ = analyze(lk, t, 1, mode)
    return _point(lk, [st_.theta[i] for i in range(1, 5)], u, v)


@settings(max_examples=120)
@given(input_poses(), coords, coords, st.floats(0.5, 3.0), st.floats(-2.0, 2.0))
def test_coupler_point_against_geometry_and_finite_differences(p, u, v, w, al):
    lk, t, mode = p
    ex = pose_extras(lk, t, 1, mode, w, al, coupler=(u, v))
    cp = ex.coupler
    z = _xy(lk, t, mode, u, v)
    size = lk.scale + abs(u) + abs(v)
    assert cp.xy == pytest.approx((z.real, z.imag), abs=1e-12 * size)
    # rigid: the point keeps its distances to both coupler joints
    b, c = joint_points(lk, [analyze(lk, t, 1, mode).theta[i] for i in range(1, 5)])
    assert abs(z - complex(b)) == pytest.approx(math.hypot(u, v), abs=1e-12 * size)
    assert abs(z - complex(c)) == pytest.approx(math.hypot(u - lk.a2, v), abs=1e-12 * size)
    # the time path theta1(s) = t + w s + al s^2 / 2, a step well inside any toggle distance
    ends = [x for iv in (lk.range_of_motion(1) or []) for x in iv]
    dist = min([math.radians(abs(t - x)) for x in ends] + [1.0])
    h = min(1e-3, 0.02 * dist) / w
    zs = [_xy(lk, t + math.degrees(w * s + 0.5 * al * s * s), mode, u, v)
          for s in (2 * h, h, 0.0, -h, -2 * h)]
    vel = (-zs[0] + 8 * zs[1] - 8 * zs[3] + zs[4]) / (12 * h)
    acc = (-zs[0] + 16 * zs[1] - 30 * zs[2] + 16 * zs[3] - zs[4]) / (12 * h * h)
    vs = abs(vel) + w * size
    assert cp.v == pytest.approx((vel.real, vel.imag), abs=1e-6 * vs)
    as_ = abs(acc) + (w * w + abs(al)) * size
    assert cp.a == pytest.approx((acc.real, acc.imag), abs=1e-4 * as_)


@settings(max_examples=100)
@given(input_poses(), st.floats(0.5, 3.0), st.floats(-2.0, 2.0))
def test_point_on_P23_moves_with_the_output_link(p, w, al):
    """The coupler point at P23 (u = a2, v = 0) is also a point of the output link: its
    velocity is theta4' k x (P23 - P34) and its acceleration theta4'' k x r - theta4'^2 r."""
    lk, t, mode = p
    cp = pose_extras(lk, t, 1, mode, w, al, coupler=(lk.a2, 0.0)).coupler
    s = analyze(lk, t, 1, mode, w, al)
    r = complex(*s.icv["P23"]) - lk.a4
    vel = 1j * s.omega[4] * r
    acc = 1j * s.alpha[4] * r - s.omega[4] ** 2 * r
    scale = lk.scale * (abs(s.omega[4]) + abs(s.omega[2]) + w) ** 2 + lk.scale * abs(al)
    assert cp.xy == pytest.approx(s.icv["P23"], abs=1e-12 * lk.scale)
    assert cp.v == pytest.approx((vel.real, vel.imag), abs=1e-9 * scale)
    assert cp.a == pytest.approx((acc.real, acc.imag), abs=1e-9 * scale)


@settings(max_examples=100)
@given(input_poses())
def test_point_on_the_coupler_pole_is_at_rest(p):
    """P24 (where the lines of a1 and a3 meet) is the coupler's instant centre: the coupler
    point placed on it has zero velocity (its curve has a cusp there)."""
    lk, t, mode = p
    s = analyze(lk, t, 1, mode, 1.0, 0.0)
    pole = s.icv["P24"]
    if pole is None or abs(complex(*pole)) > 20 * lk.scale:
        return
    b, c = complex(*s.icv["P12"]), complex(*s.icv["P23"])
    local = (complex(*pole) - b) / ((c - b) / lk.a2)
    cp = pose_extras(lk, t, 1, mode, coupler=(local.real, local.imag)).coupler
    assert math.hypot(*cp.v) <= 1e-9 * (lk.scale + abs(local)) * (1 + abs(s.omega[2]))


def test_cli_coupler_json_and_old_keys(capsys):
    args = ["analyze", "5", "6", "8", "2", "--theta1", "45", "--json"]
    assert main(args) == 0
    plain = json.loads(capsys.readouterr().out)
    assert main(args + ["--coupler", "3", "-1"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == set(plain) | {"coupler"}
    assert {k: d[k] for k in plain} == plain
    assert set(d["coupler"]) == {"uv", "xy", "v", "a"}
    z = _point(Linkage(5, 6, 8, 2), [d["theta"][str(i)] for i in range(1, 5)], 3.0, -1.0)
    assert d["coupler"]["xy"] == pytest.approx([z.real, z.imag], abs=1e-12)


@pytest.mark.parametrize("bad", [["--coupler", "3"], ["--coupler", "3", "x"],
                                 ["--coupler", "nan", "1"], ["--coupler", "1e999", "0"]])
def test_cli_bad_coupler_is_one_line_exit_2(bad, capsys):
    with pytest.raises(SystemExit) as e:
        main(["analyze", "5", "6", "8", "2", "--theta1", "45"] + bad)
    assert e.value.code == 2
    err = capsys.readouterr()
    assert err.out == "" and err.err.count("\n") == 1 and "Traceback" not in err.err


def test_dead_centre_coupler_rates_are_null(capsys):
    lk = Linkage(7, 13, 8, 16)
    (_, hi), = lk.range_of_motion(1)
    assert main(["analyze", "7", "13", "8", "16", "--theta1", repr(hi), "--coupler", "5", "4",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["coupler"]["v"] == [None, None] and d["coupler"]["a"] == [None, None]
    assert all(np.isfinite(d["coupler"]["xy"]))
