"""The coupler point's certified speed and acceleration extremes (`fourbar.coupler_extrema`)
against an independent route: dense sampling of |v| and |a| from `pose_extras` (the rigid-body
transport of `fourbar.kinematics.coupler`, with the joint rates of the loop closure), local
extremes of the samples refined by golden-section search; over every Grashof class, both
modes, the exact special linkages, and through the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from beyond_strategies import branch_samples, classed_linkages
from hypothesis import given, settings
from hypothesis import strategies as st

from fourbar import Linkage
from fourbar.cli import main
from fourbar.coupler_extrema import COUPLER_FLAG_DOC, coupler_extrema
from fourbar.errors import FourbarError
from fourbar.extrema import extrema
from fourbar.kinematics.extras import pose_extras

GOLD = (math.sqrt(5) - 1) / 2


def _magnitudes(lk: Linkage, uv, mode: str, w: float):
    def at(t: float) -> tuple[float, float]:
        try:
            cp = pose_extras(lk, t, mode=mode, omega=w, coupler=uv).coupler
        except FourbarError:  # a kite's undetermined pose (two joints coincide)
            return math.nan, math.nan
        return math.hypot(*cp.v), math.hypot(*cp.a)
    return at


def _golden(f, a: float, b: float, sign: float) -> float:
    """The extremum of f in [a, b] (sign 1 a maximum, -1 a minimum)."""
    c, d = b - GOLD * (b - a), a + GOLD * (b - a)
    fc, fd = sign * f(c), sign * f(d)
    for _ in range(70):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - GOLD * (b - a)
            fc = sign * f(c)
        else:
            a, c, fc = c, d, fd
            d = a + GOLD * (b - a)
            fd = sign * f(d)
    return 0.5 * (a + b)


def sampled_extrema(lk: Linkage, uv, mode: str, w: float = 1.0, n: int = 1500):
    """{"speed": [(theta1, value, kind)], "accel": [...]} from samples of each branch (a
    rocker's ends left out by 1e-3 of its range), each local extreme refined."""
    at = _magnitudes(lk, uv, mode, w)
    out: dict[str, list] = {"speed": [], "accel": []}
    full = lk.range_of_motion(1) is None
    for ts in branch_samples(lk, n):
        vals = np.array([at(t) for t in ts])
        for k, key in enumerate(("speed", "accel")):
            y = vals[:, k]
            if full:  # periodic: wrap the ends
                y = np.concatenate([y[-2:-1], y])
                tt = [ts[-2] - 360.0, *ts]
            else:
                tt = list(ts)
            for i in range(1, len(y) - 1):
                if (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0:  # (False next to a NaN)
                    sign = 1.0 if y[i] > y[i - 1] else -1.0
                    t = _golden(lambda x, k=k: at(x)[k], tt[i - 1], tt[i + 1], sign)
                    t = math.remainder(t, 360.0)
                    t = 180.0 if t == -180.0 else t
                    out[key].append((t, at(t)[k], "max" if sign > 0 else "min"))
    return out


def _close(x: float, y: float, tol: float) -> bool:
    return abs(math.remainder(x - y, 360.0)) <= tol


def compare(lk: Linkage, uv, mode: str, w: float = 1.0, n: int = 1500) -> None:
    """Each sampled extreme is a certified one (theta1 to 1e-4 deg, value to 1e-9 relative,
    the same kind); each certified one is a sampled one, or a genuine stationary point that the
    samples cannot resolve (checked by the magnitude on both sides)."""
    ce = coupler_extrema(lk, *uv, mode, w)
    got = {"speed": [(e.theta1, e.speed, e.kind) for e in ce.speed],
           "accel": [(e.theta1, e.accel, e.kind) for e in ce.accel]}
    want = sampled_extrema(lk, uv, mode, w, n)
    at = _magnitudes(lk, uv, mode, w)
    spacing = 360.0 / n
    for k, key in enumerate(("speed", "accel")):
        for t, val, kind in want[key]:
            hit = [g for g in got[key] if _close(g[0], t, 1e-4)]
            assert hit, (lk, uv, mode, key, t, got[key])
            assert hit[0][1] == pytest.approx(val, rel=1e-9)
            assert hit[0][2] == kind
        for t, val, kind in got[key]:
            if any(_close(t, s[0], 1e-4) for s in want[key]):
                continue
            # not seen by the samples: a close pair, or at the very ends of a rocker's range
            d = 1e-5
            lo, hi = at(t - d)[k], at(t + d)[k]
            assert (lo < val and hi < val) if kind == "max" else (lo > val and hi > val), (
                lk, uv, mode, key, t, val, lo, hi)
            near = [s for s in got[key] if s[0] != t and _close(s[0], t, 3 * spacing)]
            rom = lk.range_of_motion(1) or []
            at_end = any(min(abs(t - lo_), abs(t - hi_)) < 1e-3 * (hi_ - lo_) + spacing
                         for lo_, hi_ in rom)
            assert near or at_end, (lk, uv, mode, key, t, want[key])
        assert all(math.isfinite(g[1]) for g in got[key])


def test_table_i_point_against_sampling():
    """The running point (3, 1) of Lecture 8 on the Table I linkage at 10 rad/s."""
    lk = Linkage(5, 6, 8, 2)
    for mode in ("minus", "plus"):
        compare(lk, (3.0, 1.0), mode, 10.0)


@pytest.mark.parametrize(("lengths", "uv"), [
    ((2, 4, 5, 6), (2.0, 2.0)), ((7, 13, 8, 16), (5.0, 4.0)), ((6, 2, 5, 4), (1.0, -1.0)),
    ((4, 6, 2, 5), (3.0, 2.0)), ((2, 4, 5, 6), (4.0, 0.0)), ((2, 4, 5, 6), (-1.0, 3.0))])
def test_each_class_against_sampling(lengths, uv):
    lk = Linkage(*lengths)
    for mode in ("minus", "plus"):
        compare(lk, uv, mode, -3.0)


@settings(max_examples=30, deadline=None, derandomize=True)
@given(lk=classed_linkages(), mode=st.sampled_from(["minus", "plus"]),
       fu=st.floats(-1.0, 2.0), fv=st.floats(-1.0, 1.0), w=st.sampled_from([1.0, -2.5, 10.0]))
def test_property_every_class_and_mode(lk, mode, fu, fv, w):
    uv = (fu * lk.a2, fv * lk.a2)
    if math.hypot(*uv) < 0.05 * lk.a2:
        uv = (0.5 * lk.a2, 0.3 * lk.a2)
    compare(lk, uv, mode, w, n=1200)


def test_rocker_inputs_are_flagged_dead_centre():
    lk = Linkage(7, 13, 8, 16)  # triple-rocker: the speed is unbounded at the range's ends
    ce = coupler_extrema(lk, 5.0, 4.0, "minus")
    assert "dead-centre" in ce.flags
    lo, hi = lk.range_of_motion(1)[0]
    near_end = math.hypot(*pose_extras(lk, hi - 1e-6, coupler=(5.0, 4.0)).coupler.v)
    assert near_end > 10 * max(e.speed for e in ce.speed)
    crank = coupler_extrema(Linkage(2, 4, 5, 6), 2.0, 2.0, "minus")
    assert crank.flags == ()


@pytest.mark.parametrize(("lengths", "uv", "kind"), [
    ((3, 5, 3, 5), (1.0, 1.0), "parallelogram"), ((2, 2, 5, 5), (1.0, 1.0), "folded"),
    ((3, 3, 3, 3), (1.0, 0.5), None)])
def test_special_linkages_flag_constant_branches(lengths, uv, kind):
    """On a parallelogram branch the coupler translates (every point at speed a1 omega1); on a
    folded kite branch it turns with the input about P14: constant speed, flagged, and the
    other branch's extremes still checked against sampling."""
    lk = Linkage(*lengths)
    for mode in ("minus", "plus"):
        ce = coupler_extrema(lk, *uv, mode)
        assert {"constant", "change-point"} <= set(ce.flags)
        assert all(f in COUPLER_FLAG_DOC for f in ce.flags)
        # the constant stretch: the speed there is the same at several poses
        stretch = [n for n in ce.notes if "branch" in n]
        assert stretch
        lo, hi = (0.0, 180.0) if "(0, 180)" in stretch[0] else (-180.0, 0.0)
        speeds = [math.hypot(*pose_extras(lk, t, mode=mode, coupler=uv).coupler.v)
                  for t in np.linspace(lo + 10, hi - 10, 7)]
        assert max(speeds) - min(speeds) <= 1e-9 * max(speeds)
        assert all(not (lo < e.theta1 < hi) for e in ce.speed + ce.accel)
        if kind is not None:
            compare_other_branch(lk, uv, mode, (lo, hi))


def compare_other_branch(lk, uv, mode, constant):
    """The certified extremes off the constant stretch are the sampled ones there."""
    ce = coupler_extrema(lk, *uv, mode)
    at = _magnitudes(lk, uv, mode, 1.0)
    lo, hi = (-180.0, 0.0) if constant == (0.0, 180.0) else (0.0, 180.0)
    ts = np.linspace(lo + 0.05, hi - 0.05, 1200)
    for k, found in enumerate((ce.speed, ce.accel)):
        y = np.array([at(t)[k] for t in ts])
        idx = [i for i in range(1, len(y) - 1) if (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0]
        for i in idx:
            sign = 1.0 if y[i] > y[i - 1] else -1.0
            t = _golden(lambda x, k=k: at(x)[k], ts[i - 1], ts[i + 1], sign)
            assert any(_close(e.theta1, t, 1e-4) for e in found), (lk, mode, k, t, found)
        assert len(found) == len(idx)


def test_change_point_kite_and_a_general_change_point():
    for lengths in ((2, 5, 5, 2), (1, 3, 3, 5)):
        lk = Linkage(*lengths)
        for mode in ("minus", "plus"):
            ce = coupler_extrema(lk, 1.0, 1.0, mode)
            assert "change-point" in ce.flags
            compare(lk, (1.0, 1.0), mode)


def test_the_point_p12_has_constant_speed():
    lk = Linkage(2, 4, 5, 6)
    ce = coupler_extrema(lk, 0.0, 0.0, "plus", 3.0)
    assert ce.flags == ("constant",) and ce.speed == () and ce.accel == ()
    for t in (10.0, 100.0, -70.0):
        cp = pose_extras(lk, t, mode="plus", omega=3.0, coupler=(0.0, 0.0)).coupler
        assert math.hypot(*cp.v) == pytest.approx(6.0, rel=1e-12)
        assert math.hypot(*cp.a) == pytest.approx(18.0, rel=1e-12)


def test_extrema_beyond_and_the_json_shape(capsys):
    lk = Linkage(5, 6, 8, 2)
    plain = extrema(lk, 10.0, beyond=True).to_dict()
    assert "coupler_speed_extrema" not in plain["modes"][0]
    ex = extrema(lk, 10.0, beyond=True, coupler=(3.0, 1.0)).to_dict()
    for m in ex["modes"]:
        ce = coupler_extrema(lk, 3.0, 1.0, m["mode"], 10.0)
        assert m["coupler_speed_extrema"] == [e.to_dict() for e in ce.speed]
        assert m["coupler_accel_extrema"] == [e.to_dict() for e in ce.accel]
        assert m["coupler_flags"] == []
        assert {k: m[k] for k in plain["modes"][0]} .keys() == plain["modes"][0].keys()
    assert main(["extrema", "5", "6", "8", "2", "--omega1", "10", "--coupler", "3", "1",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["modes"] == json.loads(json.dumps(ex["modes"]))
    for m in out["modes"]:
        for e in m["coupler_speed_extrema"]:
            assert set(e) == {"theta1", "speed", "kind"}
        for e in m["coupler_accel_extrema"]:
            assert set(e) == {"theta1", "accel", "kind"}
    assert main(["extrema", "5", "6", "8", "2", "--coupler", "3", "1"]) == 0
    text = capsys.readouterr().out
    assert "coupler point (3, 1)" in text and "|v| =" in text and "|a| =" in text


@pytest.mark.parametrize("bad", [["3", "1e9"], ["nan", "1"], ["3"]])
def test_bad_coupler_is_one_line_exit_2(bad, capsys):
    try:
        code = main(["extrema", "5", "6", "8", "2", "--coupler", *bad, "--json"])
    except SystemExit as exc:  # argparse's refusal
        code = exc.code
    assert code == 2
    err = capsys.readouterr()
    assert err.out == "" and len(err.err.strip().splitlines()) == 1
    assert "Traceback" not in err.err


def test_library_refuses_bad_points():
    lk = Linkage(5, 6, 8, 2)
    with pytest.raises(FourbarError):
        coupler_extrema(lk, math.nan, 1.0)
    with pytest.raises(FourbarError):
        coupler_extrema(lk, 1.0, 1e9)
    with pytest.raises(FourbarError):
        coupler_extrema(lk, 1.0, 1.0, "minus", 0.0)
