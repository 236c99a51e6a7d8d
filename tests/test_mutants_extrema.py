"""Mutation-killing tests for ``fourbar.extrema`` (issue 22).

Independent routes: the extremes are located here by a dense scan of the loop-closure kernel
(``fourbar.analyze``, not Freudenstein's equation) refined by golden-section search; the
unit-ratio poses are checked as coupler-parallel poses (theta1 + theta2 = 0 or 180 deg) with
ratio 1; theta4'' and the jerk by finite differences of the kernel's rates; the mirror
symmetry (mode plus at -theta1 is mode minus at theta1) is exact. Plus every refusal message
and the record accessors.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import FourbarError, Linkage, analyze
from fourbar import extrema as E

LINKS = [(5.0, 6.0, 8.0, 2.0), (2.0, 4.0, 5.0, 6.0), (7.0, 13.0, 8.0, 16.0),
         (3.0, 7.0, 6.0, 8.0)]


def ratio(lk, t1, mode):
    return analyze(lk, t1, 1, mode).ratios[(4, 1)]


def alpha4(lk, t1, mode, w):
    return analyze(lk, t1, 1, mode, w, 0.0).alpha[4]


def scan(f, lo, hi, n=400):
    """Interior extremes of f on [lo, hi] (degrees): a scan, then golden-section refinement."""
    xs = np.linspace(lo, hi, n)
    ys = []
    for x in xs:
        try:
            ys.append(f(x))
        except FourbarError:
            ys.append(math.nan)
    ys = np.array(ys)
    out = []
    g = (math.sqrt(5) - 1) / 2
    for k in range(1, n - 1):
        y0, y1, y2 = ys[k - 1], ys[k], ys[k + 1]
        if not np.all(np.isfinite([y0, y1, y2])):
            continue
        for sign, kind in ((1, "max"), (-1, "min")):
            if sign * y1 > sign * y0 and sign * y1 >= sign * y2:
                a, b = xs[k - 1], xs[k + 1]
                for _ in range(40):
                    c, d = b - g * (b - a), a + g * (b - a)
                    if sign * f(c) > sign * f(d):
                        b = d
                    else:
                        a = c
                out.append(((a + b) / 2, kind))
    return out


def motion_range(lk):
    r = lk.range_of_motion(1)
    if r is None:
        return [(-180.0, 180.0)]
    return r


def wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


@pytest.mark.parametrize("a", LINKS)
def test_ratio_extrema_against_a_scan(a):
    lk = Linkage(*a)
    for mode in ("minus", "plus"):
        got = E.ratio_extrema(lk, mode)
        want = []
        for lo, hi in motion_range(lk):
            want += scan(lambda t, m=mode: ratio(lk, t, m), lo + 1e-6, hi - 1e-6)
        assert len(got) == len(want), (mode, got, want)
        for g, (t, kind) in zip(sorted(got, key=lambda e: e["theta1"]),
                                sorted(want, key=lambda w: wrap180(w[0])), strict=True):
            assert abs(wrap180(g["theta1"] - t)) < 1e-5
            assert g["kind"] == kind
            assert g["ratio"] == pytest.approx(ratio(lk, t, mode), rel=1e-9, abs=1e-12)
            st = analyze(lk, g["theta1"], 1, mode)
            p13 = st.icv["P13"]
            assert g["P13"] == pytest.approx(p13[0], rel=1e-9, abs=1e-9)
            assert -180.0 < g["theta1"] <= 180.0


@pytest.mark.parametrize("a", LINKS)
@pytest.mark.parametrize("w", [10.0, -3.0])
def test_alpha4_extrema_against_a_scan(a, w):
    lk = Linkage(*a)
    for mode in ("minus", "plus"):
        got = E.alpha4_extrema(lk, mode, w)
        want = []
        for lo, hi in motion_range(lk):
            want += scan(lambda t, m=mode: alpha4(lk, t, m, w), lo + 1e-6, hi - 1e-6)
        assert len(got) == len(want), (mode, got, want)
        for g, (t, kind) in zip(sorted(got, key=lambda e: e["theta1"]),
                                sorted(want, key=lambda x: wrap180(x[0])), strict=True):
            assert abs(wrap180(g["theta1"] - t)) < 1e-4
            assert g["kind"] == kind
            st = analyze(lk, g["theta1"], 1, mode, w, 0.0)
            assert g["omega4"] == pytest.approx(st.omega[4], rel=1e-9)
            assert g["alpha4"] == pytest.approx(st.alpha[4], rel=1e-9)


@pytest.mark.parametrize("a", LINKS)
def test_unit_ratio_poses_are_coupler_parallel(a):
    lk = Linkage(*a)
    for mode in ("minus", "plus"):
        got = E.unit_ratio_poses(lk, mode)
        for g in got:
            st = analyze(lk, g["theta1"], 1, mode)
            # the coupler's direction theta1 + theta2 is 0 or 180 deg
            assert abs(math.sin(math.radians(st.theta[1] + st.theta[2]))) < 1e-9
            assert st.ratios[(4, 1)] == pytest.approx(1.0, abs=1e-8)
            assert abs(wrap180(g["theta4"] - st.theta[4])) < 1e-8
        # and there is no other: the scan of sin(theta1 + theta2) finds as many sign changes
        count = 0
        for lo, hi in motion_range(lk):
            xs = np.linspace(lo + 1e-6, hi - 1e-6, 721)
            s = [math.sin(math.radians(sum(analyze(lk, x, 1, mode).theta[k] for k in (1, 2))))
                 for x in xs]
            count += sum(1 for p, q in zip(s, s[1:], strict=False) if p * q < 0)
        assert len(got) == count


@pytest.mark.parametrize("a", LINKS)
def test_modes_are_mirror_images(a):
    ex = E.extrema(Linkage(*a), omega1=2.0)
    m, p = ex.mode("minus"), ex.mode("plus")
    assert sorted(wrap180(-e.theta1) for e in m.ratio_extrema) == pytest.approx(
        sorted(wrap180(e.theta1) for e in p.ratio_extrema), abs=1e-7)
    assert sorted(e.ratio for e in m.ratio_extrema) == pytest.approx(
        sorted(e.ratio for e in p.ratio_extrema), rel=1e-9)
    # theta4'' flips sign with the mirror (theta4 -> -theta4 at -theta1, same omega1)
    assert sorted(e.alpha4 for e in m.alpha4_extrema) == pytest.approx(
        sorted(-e.alpha4 for e in p.alpha4_extrema), rel=1e-8)
    assert ex.omega1 == 2.0 and ex.linkage == Linkage(*a)


def test_output_derivatives_against_the_kernel():
    lk = Linkage(5, 6, 8, 2)
    for mode in ("minus", "plus"):
        for t in (12.36851, -60.0, 150.0):
            w = -4.0
            d = E.output_derivatives(lk, t, mode, w, 3)
            st = analyze(lk, t, 1, mode, w, 0.0)
            assert len(d) == 3
            assert d[0] == pytest.approx(st.omega[4], rel=1e-9)
            assert d[1] == pytest.approx(st.alpha[4], rel=1e-9)
            # the jerk: d(theta4'')/dt = d(alpha4)/dtheta1 * omega1, by central differences
            h = 1e-4
            da = (alpha4(lk, t + math.degrees(h), mode, w)
                  - alpha4(lk, t - math.degrees(h), mode, w)) / (2 * h)
            assert d[2] == pytest.approx(da * w, rel=1e-6, abs=1e-7 * abs(w) ** 3 * 100)
            assert E.output_derivatives(lk, t, mode, w, 1) == pytest.approx(d[:1], rel=1e-12)


def test_refusals():
    lk = Linkage(5, 6, 8, 2)
    for bad in (0, -1, 1.5, True, "2"):
        with pytest.raises(FourbarError) as exc:
            E.output_derivatives(lk, 10.0, "minus", 1.0, bad)
        assert str(exc.value) == f"order must be a positive integer, got {bad!r}"
    for w in (0.0, math.inf, math.nan, 2e100, -2e100):
        with pytest.raises(FourbarError) as exc:
            E.extrema(lk, w)
        assert str(exc.value) == ("omega1 must be a finite, non-zero rate of at most 1e100 "
                                  "rad/s (at rest theta4'' is zero everywhere)")
        with pytest.raises(FourbarError):
            E.alpha4_extrema(lk, "minus", w)
    assert E.extrema(lk, 1e100).omega1 == 1e100
    crank_rocker = Linkage(2, 4, 5, 6)
    rocker = Linkage(4, 2, 5, 5)  # input cannot turn fully
    if rocker.range_of_motion(1) is not None:
        lo, hi = rocker.range_of_motion(1)[0]
        outside = hi + 1.0 if hi + 1.0 < 180 else lo - 1.0
        with pytest.raises(FourbarError) as exc:
            E.output_derivatives(rocker, outside)
        assert str(exc.value) == (f"theta1 = {outside} is outside the range of motion of "
                                  f"{rocker}")
    assert len(E.output_derivatives(crank_rocker, 33.0, order=5)) == 5


def test_records_and_unique_extremes():
    ex = E.extrema(Linkage(5, 6, 8, 2), omega1=10.0)
    m = ex.mode("-")
    assert m is ex.mode("minus") and m.mode == "minus" and ex.mode("plus").mode == "plus"
    assert ex.mode(1).mode == "plus" and ex.mode(-1).mode == "minus"
    assert m.ratio_max.ratio == max(e.ratio for e in m.ratio_extrema)
    assert m.ratio_min.ratio == min(e.ratio for e in m.ratio_extrema)
    assert m.alpha4_max.alpha4 == max(e.alpha4 for e in m.alpha4_extrema)
    assert m.alpha4_min.alpha4 == min(e.alpha4 for e in m.alpha4_extrema)
    r = m.ratio_extrema[0]
    assert r["theta1"] == r.theta1 and r.get("kind") == r.kind and r.get("nope", 7) == 7
    assert r.keys() == ("theta1", "ratio", "P13", "kind")
    assert "P13" in r and "x" not in r
    with pytest.raises(KeyError):
        _ = r["theta4"]
    d = ex.to_dict()
    assert d["linkage"] == [5.0, 6.0, 8.0, 2.0] and d["omega1"] == 10.0
    assert d["special"] is None
    assert [x["mode"] for x in d["modes"]] == ["minus", "plus"]
    assert d["modes"][0]["ratio_extrema"][0] == {"theta1": r.theta1, "ratio": r.ratio,
                                                 "P13": r.P13, "kind": r.kind}
    assert isinstance(d["modes"][0]["notes"], list)
    assert ex["modes"][0]["ratio_extrema"][1]["ratio"] == m.ratio_extrema[1].ratio
    # a mode with two maxima refuses to pick one
    two = E.ModeExtrema("plus", (E.RatioExtremum(1.0, 2.0, None, "max"),
                                 E.RatioExtremum(3.0, 4.0, 5.0, "max")), (), (), ())
    with pytest.raises(FourbarError) as exc:
        _ = two.ratio_max
    assert str(exc.value) == ("mode plus has 2 ratio maxima (theta1 = 1.0000, 3.0000 deg), "
                              "not one: pick from the tuple instead")
    with pytest.raises(FourbarError) as exc:
        _ = two.ratio_min
    assert str(exc.value) == ("mode plus has 0 ratio minima (theta1 = none deg), not one: "
                              "pick from the tuple instead")
    with pytest.raises(FourbarError) as exc:
        _ = two.alpha4_max
    assert "theta4'' maxima" in str(exc.value)


def test_special_linkages_named():
    assert E.special(Linkage(2, 5, 2, 5)) == "parallelogram"
    assert E.special(Linkage(5, 6, 8, 2)) is None
    ex = E.extrema(Linkage(2, 5, 2, 5))
    assert ex.special == "parallelogram"
    assert any(n.startswith("parallelogram: special lengths") for n in ex.mode("minus").notes)
    # a tiny link is flagged
    tiny = E.extrema(Linkage(1e-9, 5.0, 5.0, 1.0))
    assert any("shorter than 1e-8" in n for n in tiny.mode("minus").notes)


def test_secant_keeps_the_start_of_a_point_that_wanders_off():
    # f(x) = x - r is solved exactly by one secant step; a root within 1e3 steps of the start
    # is taken, one farther away is not (the point keeps its start), and so is a start whose
    # |f| grows
    step = 0.01
    got = E._secant(lambda x: x - np.array([5.0, 100.0, 9.0]), np.zeros(3), step)
    np.testing.assert_allclose(got, [5.0, 0.0, 9.0], atol=1e-12)
    got = E._secant(lambda x: np.exp(-x * x), np.array([0.5]), step)  # no root: |f| shrinks
    assert abs(got[0] - 0.5) <= 1e3 * step


# --- survivors of the 100-mutant sample (seed 22, 2026-12-15) -----------------------------------


def test_secant_takes_a_root_exactly_1e3_steps_away():
    # f(x) = x - 1000 from 0 with step 1: the first secant step lands on 1000 exactly
    got = E._secant(lambda x: x - 1000.0, np.zeros(1), 1.0)
    assert got.tolist() == [1000.0]


def test_jerk4_extremes_carry_the_output_rate_of_their_pose():
    lk = Linkage(5, 6, 8, 2)
    found = E.jerk4_extrema(lk, "minus", omega1=2.0)
    assert found
    for e in found:
        st = analyze(lk, e["theta1"], omega=2.0)
        assert e["omega4"] == pytest.approx(st.omega[4], rel=1e-9, abs=1e-12)
        assert e["alpha4"] == pytest.approx(st.alpha[4], rel=1e-7, abs=1e-9)


def test_the_tiny_link_note_says_what_may_be_wrong():
    tiny = E.extrema(Linkage(1e-9, 5.0, 5.0, 1.0))
    note = next(n for n in tiny.mode("minus").notes if "shorter than 1e-8" in n)
    assert note.endswith("cannot place their extremes (some may be missing or spurious)")


def test_a_kites_folded_branch_is_named_and_is_folded():
    """Kite a1 = a2, a3 = a4: on theta1 in (-180, 0) mode minus runs on the branch where P23
    stays on P14; the note says so, and the solver's pose there has theta4 = 180."""
    lk = Linkage(2, 2, 5, 5)
    notes = E.extrema(lk).mode("minus").notes
    assert ("for theta1 in (-180, 0) this mode runs on the folded branch: P23 stays on P14, "
            "theta4 = 180, so thetadot4/thetadot1 = 0 identically") in " ".join(notes)
    assert ("for theta1 in (0, 180) this mode runs on the kite branch: P23 is P14 mirrored in "
            "the line P12-P34") in notes
    st = analyze(lk, -90.0, mode="minus")
    assert st.theta[4] == pytest.approx(180.0, abs=1e-9)
    assert analyze(lk, 90.0, mode="minus").theta[4] != pytest.approx(180.0, abs=1e-3)


@pytest.mark.parametrize("a", [(8.0, 3.0, 6.0, 2.0), (4.0, 7.0, 3.0, 6.0), (6.0, 2.0, 5.0, 8.0)])
def test_a_rocker_inputs_ratio_extremes_are_extremes_of_the_solved_motion(a):
    """On a rocker input's interval (the u-parametrised segments), each reported extreme of
    thetadot4/thetadot1 is where the solver's ratio is stationary: larger (max) or smaller
    (min) than at theta1 -+ 1e-3 deg, with the value the solver gives."""
    lk = Linkage(*a)
    checked = 0
    for mode in ("minus", "plus"):
        for e in E.extrema(lk).mode(mode).ratio_extrema:
            e = e if isinstance(e, dict) else e.to_dict()
            t = e["theta1"]

            def r(x, mode=mode):
                return analyze(lk, x, mode=mode).omega[4]

            try:
                left, mid, right = r(t - 1e-3), r(t), r(t + 1e-3)
            except FourbarError:
                continue  # at a toggle: one side is outside the range
            assert mid == pytest.approx(e["ratio"], rel=1e-9, abs=1e-12), (a, mode, t)
            sign = 1 if e["kind"] == "max" else -1
            assert sign * (mid - left) >= -1e-12 and sign * (mid - right) >= -1e-12, (a, mode, t)
            checked += 1
    assert checked or a != (8.0, 3.0, 6.0, 2.0)  # that rocker has interior extremes


# Every class of input motion: a crank (Table I's), a rocker over (-tmax, tmax), a rocker over
# (tmin, 360 - tmin), and one over tmin < |theta1| < tmax (two intervals, one per side).
CLASSES = {"crank": (2.0, 6.0, 8.0, 5.0), "outer": (6.0, 3.0, 4.0, 3.0),
           "inner": (2.0, 6.0, 2.0, 3.0), "both": (4.0, 6.0, 2.0, 6.0)}


def feasible(a, t1: np.ndarray, tol: float = 0.0) -> np.ndarray:
    """Whether the joints close at crank angle t1: |P34 - P12| between |a2 - a3| and a2 + a3
    (the law of cosines; the package's branch is not used), squared lengths to ``tol``."""
    a1, a2, a3, a4 = a
    d2 = a1 * a1 + a4 * a4 - 2 * a1 * a4 * np.cos(t1)
    return ((a2 - a3) ** 2 - tol <= d2) & (d2 <= (a2 + a3) ** 2 + tol)


def toggles(a) -> tuple[float, float]:
    """(tmin, tmax), radians in [0, pi]: the input angles where the diagonal |P12 P34| is
    |a2 - a3| and a2 + a3, by the half-angle law of cosines d^2 = (a1 - a4)^2 +
    4 a1 a4 sin^2(theta1 / 2) (no cancellation near 0); ValueError where d never gets there."""
    a1, a2, a3, a4 = a

    def at(d: float) -> float:
        return 2.0 * math.asin(math.sqrt((d - abs(a1 - a4)) * (d + abs(a1 - a4))
                                         / (4.0 * a1 * a4)))

    return at(abs(a2 - a3)), at(a2 + a3)


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_segments_cover_the_motion_and_only_it(name):
    """The segments along which extremes are sought, mapped to theta1, cover every pose of
    the motion (to a grid step) and no pose outside it."""
    lk = Linkage(*Linkage(*CLASSES[name]).unit)
    grid = np.linspace(-math.pi, math.pi, 3601)
    want = feasible(lk.a, grid)
    assert want.any() and (name == "crank") == want.all()
    for sigma in (1, -1):
        segs = E._segments(lk, sigma)
        ts = np.concatenate([s.t1(np.linspace(s.u0, s.u1, 20001)) for s in segs])
        assert feasible(lk.a, ts, 1e-12).all()  # the ends are the toggles, to rounding
        gap = np.abs(np.remainder(grid[want, None] - ts[None, ::20] + math.pi, 2 * math.pi)
                     - math.pi).min(axis=1)
        assert gap.max() < 2 * math.pi / 3600, (name, sigma)


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_a_segments_parameter_and_angle_map_both_ways(name):
    """u_of inverts t1 on each segment: u -> theta1 -> u, and an angle not on it gives None."""
    lk = Linkage(*Linkage(*CLASSES[name]).unit)
    for sigma in (1, -1):
        for seg in E._segments(lk, sigma):
            for u in np.linspace(seg.u0, seg.u1, 41)[1:-1]:
                t = float(seg.t1(u))
                assert seg.u_of(t) == pytest.approx(u, abs=1e-9), (name, seg, u)
                assert seg.u_of(t + 2 * math.pi) == pytest.approx(u, abs=1e-9)
            if seg.kind != "crank":
                outside = [x for x in np.linspace(-math.pi, math.pi, 721)
                           if not feasible(lk.a, np.array([x]))[0]]
                assert outside and all(seg.u_of(float(x)) is None for x in outside)


# --- survivors of the second sample (open-extrema.md) -------------------------------------------


def test_a_parallelograms_constant_branch_is_named_and_is_the_parallelogram():
    """Parallelogram a1 = a3, a2 = a4: the note of the constant stretch names the parallelogram
    branch (theta4 = theta1), and the kernel's pose there does have theta4 = theta1."""
    lk = Linkage(2, 5, 2, 5)
    for mode in ("minus", "plus"):
        m = E.extrema(lk).mode(mode)
        (c,) = m.constant_ratio
        assert ((f"for theta1 in ({c.theta1_from:g}, {c.theta1_to:g}) this mode runs on the "
                 "parallelogram branch: theta4 = theta1, so thetadot4/thetadot1 = 1 identically")
                in " ".join(m.notes))
        assert not any("folded branch" in n for n in m.notes)
        mid = 0.5 * (c.theta1_from + c.theta1_to)
        st = analyze(lk, mid, mode=mode)
        assert wrap180(st.theta[4] - mid) == pytest.approx(0.0, abs=1e-9)
        assert st.ratios[(4, 1)] == pytest.approx(1.0, abs=1e-9)


def test_the_change_point_note_is_exact():
    """a1 + a2 = a3 + a4 (2 + 4 = 3 + 3) is a change point: at theta1 = 0 the four joints lie
    on the ground line (the kernel's pose is flat; at 180 deg the chain is the triangle 5, 4, 3),
    and each mode's note says so in words; a parallelogram folds flat at both."""
    lk = Linkage(2, 4, 3, 3)
    st = analyze(lk, 0.0, mode="minus")
    assert math.sin(math.radians(st.theta[4])) == pytest.approx(0.0, abs=1e-9)
    st = analyze(lk, 180.0, mode="minus")
    assert abs(math.sin(math.radians(st.theta[4]))) > 0.5
    want = ("change-point linkage: the two modes cross at the flat pose, theta1 = 0 deg, where "
            "each mode passes to the other branch")
    for m in E.extrema(lk).modes:
        assert want in m.notes
    both = ("change-point linkage: the two modes cross at the flat poses, theta1 = 0 and 180 "
            "deg, where each mode passes to the other branch")
    for m in E.extrema(Linkage(2, 1, 2, 1)).modes:
        assert both in m.notes


def test_ratio_extrema_appends_its_notes_to_a_given_list():
    """ratio_extrema(..., notes=list) extends the caller's list with the mode's notes (here a
    kite's folded-branch stretch), the same notes extrema() gives that mode."""
    lk = Linkage(2, 2, 5, 5)
    notes = ["kept"]
    got = E.ratio_extrema(lk, "minus", notes)
    assert notes[0] == "kept"
    assert any("folded branch: P23 stays on P14" in n for n in notes[1:])
    assert set(notes[1:]) <= set(E.extrema(lk).mode("minus").notes)
    assert isinstance(got, list)
    notes = []
    E.unit_ratio_poses(Linkage(2, 4, 3, 3), "minus", notes)
    E.alpha4_extrema(Linkage(2, 4, 3, 3), "minus", 1.0, notes)
    assert any("change point" in n for n in notes)


def test_transmission_extremes_are_min_at_0_and_max_at_180_by_the_law_of_cosines():
    """A crank-rocker's transmission angle: cos mu = (a2^2 + a3^2 - d^2)/(2 a2 a3) with the
    diagonal d shortest at theta1 = 0 (mu smallest, "min") and longest at 180 (mu largest)."""
    a1, a2, a3, a4 = 2.0, 4.0, 5.0, 6.0
    got = E.transmission_extrema(Linkage(a1, a2, a3, a4))

    def mu(t):
        d2 = a1 * a1 + a4 * a4 - 2 * a1 * a4 * math.cos(math.radians(t))
        return math.degrees(math.acos((a2 * a2 + a3 * a3 - d2) / (2 * a2 * a3)))

    assert [(e.theta1, e.kind, e.at) for e in got] == [(0.0, "min", "crossing"),
                                                      (180.0, "max", "crossing")]
    for e in got:
        assert e.transmission == pytest.approx(mu(e.theta1), rel=1e-12)
        near = [mu(e.theta1 - 1.0), mu(e.theta1 + 1.0)]
        assert all(x > e.transmission for x in near) == (e.kind == "min")


@pytest.mark.parametrize("a", [(2.0, 6.0, 8.0, 5.0), (6.0, 3.0, 4.0, 3.0), (2.0, 6.0, 2.0, 3.0)])
def test_the_branch_bounds_are_the_law_of_cosines_at_any_size(a):
    """_Branch on lengths of any size (not only unit size): 1 - c and 1 + c of the toggle
    cosines c_S, c_T are the law of cosines' (a1^2 + a4^2 - (a2 -+ a3)^2)/(2 a1 a4), and its
    theta4 along each segment is the kernel's."""
    lk = Linkage(*a)
    a1, a2, a3, a4 = a
    br = E._Branch(lk)
    for key, side in (("S", a2 + a3), ("T", a2 - a3)):
        c = (a1 * a1 + a4 * a4 - side * side) / (2 * a1 * a4)
        assert br.one_minus[key] == pytest.approx(1 - c, rel=1e-12, abs=1e-14)
        assert br.one_plus[key] == pytest.approx(1 + c, rel=1e-12, abs=1e-14)
    for sigma, mode in ((-1, "minus"), (1, "plus")):
        for seg in E._segments(lk, sigma):
            u = np.linspace(seg.u0, seg.u1, 9)[1:-1]
            t1, t4 = br.t4(seg, u)
            for x, y in zip(t1, t4, strict=True):
                st = analyze(lk, math.degrees(x), mode=mode)
                assert wrap180(math.degrees(y) - st.theta[4]) == pytest.approx(0.0, abs=1e-9)


def test_the_branch_factors_are_the_same_a_turn_later_next_to_a_flat_pose():
    """c_T - cos theta1 on a crank segment next to theta1 = 0, where it is below 1e-9 (a
    linkage 1e-13 from a change point): 2 sin^2(theta1/2) - (1 - c_T), the same a full turn
    later (theta1 + 360 deg) to 1e-8 relative: the accurate form is picked by the wrapped
    angle."""
    lk = Linkage(*Linkage(2.0, 4.0, 3.0 + 1e-13, 3.0).unit)
    br = E._Branch(lk)
    seg = E._Segment(-1, 0.0, math.pi)
    t = np.array([-1e-5, 2e-5])
    fs0, ft0 = br.factors(seg, t, t)
    fs1, ft1 = br.factors(seg, t + 2 * math.pi, t + 2 * math.pi)
    want = 2 * np.sin(0.5 * t) ** 2 - br.one_minus["T"]
    assert np.all(np.abs(want) < 1e-9)
    np.testing.assert_allclose(ft0, want, rtol=1e-12)
    np.testing.assert_allclose(ft1, want, rtol=1e-8)
    np.testing.assert_allclose(fs1, fs0, rtol=1e-12)
