"""Extremes found as polynomial roots, against the paper's Tables III-IV and a dense grid."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from fourbar import FourbarError, Linkage, analyze, sweep
from fourbar.extrema import (
    Alpha4Extremum,
    Extrema,
    ModeExtrema,
    RatioExtremum,
    UnitRatio,
    extrema,
    output_derivatives,
    unit_ratio_poses,
)
from tests.strategies import linkages, poses

PRINTED = 5e-5


def _by_mode(ex, mode):
    return next(m for m in ex["modes"] if m["mode"] == mode)


def test_table3_ratio_extrema():
    # Data from Hayes et al. (2021), Table III, a = (5, 6, 8, 2): mode "minus".
    m = _by_mode(extrema(Linkage(5, 6, 8, 2)), "minus")
    got = {round(e["theta1"], 4): e for e in m["ratio_extrema"]}
    assert set(got) == {-154.3136, -11.7026}
    assert got[-154.3136]["ratio"] == pytest.approx(0.7014, abs=PRINTED)
    assert got[-11.7026]["ratio"] == pytest.approx(1.7411, abs=PRINTED)
    assert got[-11.7026]["P13"] == pytest.approx(4.6987, abs=PRINTED)
    # The paper prints P13 = -4.6987 at -154.3136 deg; the coupler line meets x0 at -4.6977.
    assert got[-154.3136]["P13"] == pytest.approx(-4.6977, abs=PRINTED)
    units = sorted(round(e["theta1"], 4) for e in m["unit_ratio"])
    assert units == [-71.79, 54.9004]


def test_table4_alpha4_extrema():
    # Table IV, theta1' = 10 rad/s: theta1 = 12.3685 and -39.4289 deg, theta4' = 14.7804 and
    # 14.3701 rad/s, |theta4''| = 96.1559 and 92.5833 rad/s^2. In mode "minus" the signs of
    # theta4'' are the opposite of the printed ones (see the verification report).
    m = _by_mode(extrema(Linkage(5, 6, 8, 2), omega1=10.0), "minus")
    got = {round(e["theta1"], 4): e for e in m["alpha4_extrema"]}
    assert set(got) == {12.3685, -39.4289}
    assert got[12.3685]["omega4"] == pytest.approx(14.7804, abs=PRINTED)
    assert got[-39.4289]["omega4"] == pytest.approx(14.3701, abs=PRINTED)
    assert got[12.3685]["alpha4"] == pytest.approx(-96.1559, abs=PRINTED)
    assert got[-39.4289]["alpha4"] == pytest.approx(92.5833, abs=PRINTED)


def _grid_extrema(y: np.ndarray, t: np.ndarray, periodic: bool) -> list[float]:
    """Where the sampled y turns (the slope changes sign), on a periodic or an open grid."""
    dy = np.diff(np.concatenate([y, y[:1]])) if periodic else np.diff(y)
    turn = np.sign(dy) != np.sign(np.roll(dy, 1)) if periodic else np.r_[
        False, np.sign(dy[1:]) != np.sign(dy[:-1])]
    return list(t[np.nonzero(turn)[0]])


def _grid(lk):
    """A fine grid of theta1 over the input's range: periodic for a crank, the open range
    (its ends left out, where the rates blow up) for a rocker."""
    rom = lk.range_of_motion(1)
    if rom is None:
        return [(np.linspace(-180.0, 180.0, 72000, endpoint=False), True)]
    out = []
    for lo, hi in rom:
        pad = 1e-3 * (hi - lo)
        out.append((np.linspace(lo + pad, hi - pad, 40001), False))
    return out


@settings(max_examples=40)
@example(Linkage(7.375, 7.4375, 7.375, 7.25))  # a drag-link 2e-3 from change point: ratio 63
@example(Linkage(7, 11, 11, 8))  # clustered theta4'' extremes near theta1 = 0
@example(Linkage(7, 13, 8, 16))  # the paper's triple-rocker (Eq. 23)
@given(linkages())
def test_extrema_match_a_dense_grid(lk):
    """Every extremum a fine grid sees is found by the polynomial route, and vice versa, for
    crank and rocker inputs."""
    ex = extrema(lk, omega1=1.0)
    for m in ex["modes"]:
        for t, periodic in _grid(lk):
            sw = sweep(lk, t, mode=m["mode"])
            lo, hi = t[0], t[-1]
            for key, series in (("ratio_extrema", sw.ratio(4, 1)),
                                ("alpha4_extrema", sw.alpha[:, 3])):
                grid = _grid_extrema(series, t, periodic)
                found = [e["theta1"] for e in m[key]]
                if not periodic:  # only what lies inside this stretch of the range
                    found = [f for f in found if lo + 0.05 < f < hi - 0.05
                             or lo + 0.05 < f + 360 < hi - 0.05]
                    grid = [g for g in grid if lo + 0.05 < g < hi - 0.05]
                for g in grid:
                    gap = min((abs(((g - f) + 180) % 360 - 180) for f in found), default=999)
                    assert gap < 0.02, (key, g, found)
                assert len(found) == len(grid), (key, grid, found)


# -- typed results ----------------------------------------------------------------------------


def test_typed_results_name_the_paper_extremes():
    # Tables III and IV, mode "minus", theta1' = 10 rad/s (signs of theta4'' as in the report)
    ex = extrema(Linkage(5, 6, 8, 2), omega1=10.0)
    assert isinstance(ex, Extrema) and ex.omega1 == 10.0 and ex.special is None
    m = ex.mode("minus")
    assert m is ex.modes[0] and ex.mode("-") is m and ex.mode("plus") is ex.modes[1]
    assert isinstance(m, ModeExtrema)
    assert round(m.ratio_max.theta1, 4) == -11.7026 and round(m.ratio_max.ratio, 4) == 1.7411
    assert round(m.ratio_min.theta1, 4) == -154.3136 and round(m.ratio_min.ratio, 4) == 0.7014
    assert round(m.alpha4_max.theta1, 4) == -39.4289
    assert round(m.alpha4_max.alpha4, 4) == 92.5833
    assert round(m.alpha4_min.theta1, 4) == 12.3685
    assert round(m.alpha4_min.alpha4, 4) == -96.1559
    assert all(isinstance(e, RatioExtremum) for e in m.ratio_extrema)
    assert all(isinstance(e, Alpha4Extremum) for e in m.alpha4_extrema)
    assert all(isinstance(e, UnitRatio) for e in m.unit_ratio)
    assert sorted(round(u.theta1, 4) for u in m.unit_ratio) == [-71.79, 54.9004]


def test_dict_style_reads_give_the_same_numbers():
    ex = extrema(Linkage(5, 6, 8, 2), omega1=10.0)
    d = ex.to_dict()
    json.dumps(d, allow_nan=False)  # plain JSON types only
    assert list(d) == ["linkage", "omega1", "modes", "special"]
    assert d["linkage"] == [5.0, 6.0, 8.0, 2.0] and ex["linkage"] == d["linkage"]
    for k, m in enumerate(ex.modes):
        for key in ("ratio_extrema", "unit_ratio", "alpha4_extrema"):
            for i, e in enumerate(getattr(m, key)):
                for f in e.keys():
                    assert ex["modes"][k][key][i][f] == d["modes"][k][key][i][f] == getattr(e, f)
        assert ex["modes"][k].get("notes") == m.notes and ex["modes"][k].get("nope", 7) == 7
    assert ex["modes"][0]["alpha4_extrema"][1]["theta1"] == ex.modes[0].alpha4_extrema[1].theta1
    with pytest.raises(KeyError):
        ex["nope"]


def test_unique_extremum_properties_refuse_when_not_one():
    m = extrema(Linkage(7, 9, 10, 9)).mode("minus")  # a crank-rocker with 4 theta4'' extremes
    assert len(m.alpha4_extrema) == 4
    with pytest.raises(FourbarError, match="2 theta4'' maxima"):
        _ = m.alpha4_max


@pytest.mark.parametrize("w", [1e-300, 1e100, -1e100])
def test_omega1_limits(w):
    ex = extrema(Linkage(5, 6, 8, 2), omega1=w)
    assert ex.omega1 == w


@pytest.mark.parametrize("w", [0.0, 1.0000001e100, math.inf, math.nan])
def test_omega1_refused(w):
    with pytest.raises(FourbarError, match="omega1"):
        extrema(Linkage(5, 6, 8, 2), omega1=w)


# -- derivatives of any order -----------------------------------------------------------------


@settings(max_examples=30)
@given(poses(driver=1), st.floats(min_value=-50, max_value=50).filter(lambda w: abs(w) > 0.1))
def test_output_derivatives_orders_1_2_agree_with_analyze(pose, w):
    lk, _, t, mode = pose
    st_ = analyze(lk, t, mode=mode, omega=w)
    om, al = output_derivatives(lk, t, mode, omega1=w, order=2)
    assert om == pytest.approx(st_.omega[4], rel=1e-8, abs=1e-9 * abs(w))
    assert al == pytest.approx(st_.alpha[4], rel=1e-7, abs=1e-8 * w * w)


@settings(max_examples=30)
@given(poses(driver=1))
def test_output_jerk_is_the_slope_of_alpha4(pose):
    # order 3 against a central difference of the loop-closure route's alpha4 (omega1 = 1)
    lk, _, t, mode = pose
    h = 1e-4
    try:
        a_lo, a_hi = (sweep(lk, [t - h, t + h], mode=mode).alpha[:, 3])
    except FourbarError:
        return  # the step left the range of motion
    jerk = (a_hi - a_lo) / math.radians(2 * h)
    d = output_derivatives(lk, t, mode, order=4)
    assert len(d) == 4
    assert d[2] == pytest.approx(jerk, rel=1e-5, abs=1e-6 * (1 + abs(d[3])))


@pytest.mark.parametrize("order", [0, -1, 1.5, True, "2"])
def test_output_derivatives_order_must_be_a_positive_integer(order):
    with pytest.raises(FourbarError, match="order"):
        output_derivatives(Linkage(5, 6, 8, 2), 45.0, order=order)


def test_output_derivatives_outside_the_range():
    with pytest.raises(FourbarError, match="range"):
        output_derivatives(Linkage(7, 13, 8, 16), 170.0)


# -- the paper's elimination as a candidate source --------------------------------------------


@pytest.mark.parametrize("lengths", [
    # found by a search for resultants whose clustered roots sit 2e-3..2e-2 off the unit circle
    (18.07782552035885, 12.14975870780784, 9.991098361592236, 14.654343041746255),
    (19.885508083815918, 11.625443689680486, 9.79994482618875, 16.045306127476174),
    (5, 6, 8, 2), (7, 13, 8, 16), (7, 9, 10, 9),
])
def test_resultant_candidates_include_every_extremum(lengths):
    """The resultant (Eq. 32's elimination) has a candidate next to every root found, both
    modes: its unit-circle tolerance keeps clustered roots that rounding pushed off the circle.

    How far rounding moves a clustered root depends on the platform's LAPACK kernels: on the
    second linkage the nearest candidate to theta1 = -3.42 deg is 2e-4 rad away on some
    machines and 1.65e-3 rad on an AMD EPYC (OpenBLAS's Zen kernels), so "next to" is 1e-2 rad,
    the scale of UNIT_CIRCLE_TOL; the next candidate is 0.118 rad away."""
    from fourbar.extrema import CONDITIONS, _Freudenstein, _mode_roots

    lk = Linkage(*Linkage(*lengths).unit)
    fr = _Freudenstein(lk)
    for sigma in (-1, 1):
        roots, _ = _mode_roots(lk, sigma, CONDITIONS)
        for c in CONDITIONS:
            cand = fr.resultant_angles(getattr(fr, c.g), c.degree)
            for t, _ in roots[c.key]:
                assert min(abs(math.remainder(t - x, 2 * math.pi)) for x in cand) < 1e-2


def _conditioning_deg(lk: Linkage) -> float:
    """The precision (degrees) to which double rounding resolves an extremum's theta1: the
    conditions are sums of O(1) terms whose difference is of the order of the shortest link
    (relative to the size), so a root moves by about eps * size / shortest radians."""
    return math.degrees(16 * np.finfo(float).eps * lk.scale / min(lk.a))


def _same_poses(a, b, tol=1e-7):
    """Two lists of (theta1 in degrees, kind) hold the same poses, to tol deg (mod 360)."""
    a, b = sorted(a), sorted(b)
    assert len(a) == len(b), (a, b)
    for (x, kx), (y, ky) in zip(a, b, strict=True):
        assert abs((x - y + 180.0) % 360.0 - 180.0) < tol and kx == ky, (a, b)


@settings(max_examples=25)
@example(Linkage(1, 1, 1, 1e-7))  # a tiny ground link: the output nearly follows the input
@example(Linkage(54.66490386673748, 1.382459786168905, 54.685664224754206, 1.4032201441856258))
@given(linkages())
def test_modes_are_mirror_images(lk):
    """Mirroring the linkage in the ground line maps mode minus at theta1 onto mode plus at
    -theta1, the ratio onto itself and theta4'' onto -theta4'' (so a maximum onto a minimum).
    To 1e-7 deg, or to the conditioning of a linkage with a very short link (each mode's root
    is computed on its own: on the tiny ground link of 1e-7 they are 3e-7 deg apart on an AMD
    EPYC, 1.0e-6 deg allowed)."""
    minus, plus = extrema(lk).modes
    flip = {"max": "min", "min": "max"}
    tol = max(1e-7, _conditioning_deg(lk))
    _same_poses([(-e.theta1 % 360.0, e.kind) for e in plus.ratio_extrema],
                [(e.theta1 % 360.0, e.kind) for e in minus.ratio_extrema], tol)
    _same_poses([(-e.theta1 % 360.0, e.kind) for e in plus.alpha4_extrema],
                [(e.theta1 % 360.0, flip[e.kind]) for e in minus.alpha4_extrema], tol)
    _same_poses([(-e.theta1 % 360.0, "") for e in plus.unit_ratio],
                [(e.theta1 % 360.0, "") for e in minus.unit_ratio], tol)


def test_a_tiny_ground_links_alpha4_extremes_against_50_digits():
    """Linkage (1, 1, 1, 1e-7): theta1 of each mode's theta4'' extremes against a 50-digit
    route (theta4 by circle intersection, its third derivative by mpmath, the root by
    findroot), to the conditioning bound of _conditioning_deg (about 1e-6 deg here; the
    package is within 3.3e-7 deg)."""
    import mpmath as mp  # sympy's dependency: always installed

    lk = Linkage(1, 1, 1, 1e-7)
    with mp.workdps(50):
        a4 = mp.mpf("1e-7")

        def theta4(t1, s):  # P23 at distance 1 from P12 = e^{i t1} and from P34 = (a4, 0)
            p, q = mp.expj(t1), mp.mpc(a4, 0)
            d = abs(p - q)
            x = d / 2
            return mp.arg((p - q) / d * (x + s * 1j * mp.sqrt(1 - x * x)))

        for mode, s in zip(extrema(lk).modes, (-1, 1), strict=True):  # minus, then plus
            assert len(mode.alpha4_extrema) == 2
            for e in mode.alpha4_extrema:
                root = mp.findroot(lambda t, s=s: mp.diff(lambda u: theta4(u, s), t, 3),
                                   mp.radians(e.theta1))
                err = abs(math.remainder(float(mp.degrees(root)) - e.theta1, 360.0))
                assert err < _conditioning_deg(lk), (e.theta1, err)


@pytest.mark.parametrize("shortest,noted", [(2e-8, True), (1e-7, False)])
def test_a_note_flags_links_too_short_to_resolve_theta4_extremes(shortest, noted):
    notes = extrema(Linkage(1, 1, 1, shortest)).modes[0].notes
    assert any("shorter than 1e-8" in n for n in notes) == noted


def test_a_narrow_rockers_unit_ratio_poses_are_all_found():
    """A rocker whose input swings through a narrow range (coupler 1e-5 of the ground's
    length) has its coupler parallel to the ground twice per mode, at theta1 = -123.40754 and
    123.40800 deg in mode minus (mirrored in plus; 50 digits: -2.1538678900, 2.1538758957 rad).
    Each is checked by the pose itself: the absolute coupler angle theta1 + theta2 is 0 or 180
    deg and the ratio is 1. (The significance test measured the gap to the next root in theta1
    but stepped in the rocker's parameter u, and dropped both.)"""
    lk = Linkage(6.023563525486276, 1.1106017598662075e-05, 8.946192490325931,
                 4.082818084193061)
    want = {"minus": (-2.1538678900, 2.1538758957), "plus": (-2.1538758957, 2.1538678900)}
    for mode, truth in want.items():
        poses = sorted(math.radians(p["theta1"]) for p in unit_ratio_poses(lk, mode))
        assert poses == pytest.approx(truth, abs=1e-9)
        for t in poses:
            st = analyze(lk, math.degrees(t), mode=mode)
            phi2 = math.radians(st.theta[1] + st.theta[2])
            assert abs(math.sin(phi2)) < 1e-6
            assert st.ratios[(4, 1)] == pytest.approx(1.0, abs=1e-6)
