"""Parallelograms, kites and rhombi: every branch against its own closed form (issue 13.2).

Closed forms, derived by hand from Freudenstein's equation (Eq. 1), not from the package:

* a1 = a3 = a, a2 = a4 = b. Eq. (1) factors as
  sin((t4 - t1)/2) [a sin((t4 - t1)/2) - b sin((t4 + t1)/2)] = 0: the parallelogram branch
  t4 = t1 (ratio 1), and the anti-parallelogram tan(t4/2) = k tan(t1/2), k = (a + b)/(a - b),
  whose ratio r = 2k / ((1 + k^2) + (1 - k^2) cos t1) is monotone between the flat poses (no
  interior extremes), equals 1 at tan^2(t1/2) = 1/k, and whose theta4'' = r'(t1) omega1^2 turns
  where (1 - k^2) c^2 - (1 + k^2) c - 2 (1 - k^2) = 0, c = cos t1.
* a1 = a2 = a, a3 = a4 = b (a kite). The folded branch keeps P23 on P14 (t4 = 180 deg, ratio 0);
  on the other branch P23 is P14 mirrored in the line P12-P34, so t4 = 2 beta - 180 deg with
  beta the direction of P12 - P34: r = 2a (a - b c) / (a^2 + b^2 - 2ab c), monotone in c (no
  interior extremes, never 1), and theta4'' turns where 2ab c^2 + (a^2 + b^2) c - 4ab = 0.
* a rhombus is both: every branch has a constant ratio.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import FourbarError, Linkage, sweep
from fourbar.extrema import extrema, special

OMEGA = 3.0


def _roots_in(c_roots, half):
    """theta1 (degrees) = +-acos(c) for the real roots |c| < 1, on the half (lo, hi)."""
    out = []
    for c in c_roots:
        if abs(c.imag) < 1e-12 and abs(c.real) < 1:
            for t in (math.degrees(math.acos(c.real)), -math.degrees(math.acos(c.real))):
                if half[0] < t < half[1]:
                    out.append(t)
    return sorted(out)


def _other_half(ranges):
    (lo, hi), = ranges
    return (-180.0, 0.0) if lo == 0.0 else (0.0, 180.0)


PARALLELOGRAMS = [(2, 1), (1, 2), (3, 1.3), (1, 5), (4, 3.5)]


@pytest.mark.parametrize("a,b", PARALLELOGRAMS)
def test_parallelogram_branches(a, b):
    lk = Linkage(a, b, a, b)
    ex = extrema(lk, omega1=OMEGA)
    assert ex.special == "parallelogram" and ex.to_dict()["special"] == "parallelogram"
    k = (a + b) / (a - b)
    for m in ex.modes:
        # one half of each mode is the parallelogram branch: theta4 = theta1 there (the sweep)
        (c,) = m.constant_ratio
        assert (c.ratio, c.branch) == (1.0, "parallelogram")
        assert (c.theta1_from, c.theta1_to) in ((0.0, 180.0), (-180.0, 0.0))
        t = np.linspace(c.theta1_from + 1, c.theta1_to - 1, 7)
        sw = sweep(lk, t, mode=m.mode)
        assert np.allclose(sw.theta[:, 3], t % 360, atol=1e-9)
        assert np.allclose(sw.ratio(4, 1), 1.0, atol=1e-12)
        anti = _other_half([(c.theta1_from, c.theta1_to)])
        # the other half is the anti-parallelogram: tan(t4/2) = k tan(t1/2)
        t = np.linspace(anti[0] + 1, anti[1] - 1, 7)
        t4 = np.radians(sweep(lk, t, mode=m.mode).theta[:, 3])
        assert np.allclose(np.tan(t4 / 2), k * np.tan(np.radians(t) / 2), rtol=1e-9)
        assert m.ratio_extrema == ()  # monotone between the flat poses
        units = sorted(math.degrees(s * 2 * math.atan(1 / math.sqrt(k))) for s in (1, -1)
                       if k > 0)
        units = [x for x in units if anti[0] < x < anti[1]]
        assert [round(e.theta1, 9) for e in m.unit_ratio] == [round(x, 9) for x in units]
        turns = _roots_in(np.roots([1 - k * k, -(1 + k * k), -2 * (1 - k * k)]), anti)
        assert [e.theta1 for e in m.alpha4_extrema] == pytest.approx(turns, abs=1e-9)
        for e in m.alpha4_extrema:
            c1, s1 = math.cos(math.radians(e.theta1)), math.sin(math.radians(e.theta1))
            den = (1 + k * k) + (1 - k * k) * c1
            assert e.omega4 == pytest.approx(2 * k / den * OMEGA, rel=1e-10)
            assert e.alpha4 == pytest.approx(2 * k * (1 - k * k) * s1 / den**2 * OMEGA**2,
                                             rel=1e-9)
        assert any("parallelogram branch" in n for n in m.notes)


KITES = [(1, 3), (3, 1), (2, 2.5), (5, 1.5)]


@pytest.mark.parametrize("a,b", KITES)
def test_kite_branches(a, b):
    lk = Linkage(a, a, b, b)
    ex = extrema(lk, omega1=OMEGA)
    assert ex.special == "kite"
    for m in ex.modes:
        (c,) = m.constant_ratio
        assert (c.ratio, c.branch) == (0.0, "folded")
        t = np.linspace(c.theta1_from + 1, c.theta1_to - 1, 7)
        sw = sweep(lk, t, mode=m.mode)
        assert np.allclose(sw.theta[:, 3], 180.0, atol=1e-9)  # P23 stays on P14
        kite = _other_half([(c.theta1_from, c.theta1_to)])
        t = np.linspace(kite[0] + 1, kite[1] - 1, 7)
        tr = np.radians(t)
        beta = np.arctan2(a * np.sin(tr), a * np.cos(tr) - b)
        t4 = np.radians(sweep(lk, t, mode=m.mode).theta[:, 3])
        assert np.allclose(np.cos(t4), np.cos(2 * beta - math.pi), atol=1e-9)
        assert m.ratio_extrema == () and m.unit_ratio == ()
        turns = _roots_in(np.roots([2 * a * b, a * a + b * b, -4 * a * b]), kite)
        assert [e.theta1 for e in m.alpha4_extrema] == pytest.approx(turns, abs=1e-9)
        for e in m.alpha4_extrema:
            c1, s1 = math.cos(math.radians(e.theta1)), math.sin(math.radians(e.theta1))
            den = a * a + b * b - 2 * a * b * c1
            assert e.omega4 == pytest.approx(2 * a * (a - b * c1) / den * OMEGA, rel=1e-10)
            assert e.alpha4 == pytest.approx(
                -s1 * 2 * a * b * (a * a - b * b) / den**2 * OMEGA**2, rel=1e-9)


@pytest.mark.parametrize("size", [1.0, 2.5, 1e-6])
def test_rhombus_has_no_extremes(size):
    ex = extrema(Linkage(size, size, size, size), omega1=OMEGA)
    assert ex.special == "rhombus"
    for m in ex.modes:
        assert m.ratio_extrema == () and m.unit_ratio == () and m.alpha4_extrema == ()
        got = sorted((c.theta1_from, c.theta1_to, c.ratio, c.branch) for c in m.constant_ratio)
        halves = {(0.0, 180.0), (-180.0, 0.0)}
        assert {g[:2] for g in got} == halves
        assert {g[2:] for g in got} == {(1.0, "parallelogram"), (0.0, "folded")}
        with pytest.raises(FourbarError, match="0 ratio max"):
            _ = m.ratio_max


def test_kite_with_the_input_as_long_as_the_ground_has_no_constant_branch():
    # a1 = a4, a2 = a3: its folded branch keeps theta1 = 0 fixed, so along theta1 no stretch
    # has a constant ratio; the mode jumps at theta1 = 0 (P12 on P34, singular).
    ex = extrema(Linkage(1, 3, 3, 1))
    assert ex.special == "kite"
    assert all(m.constant_ratio == () for m in ex.modes)


def test_parallelogram_json_shape():
    d = extrema(Linkage(2, 1, 2, 1)).to_dict()
    assert d["special"] == "parallelogram"
    assert list(d["modes"][0]) == ["mode", "ratio_extrema", "unit_ratio", "alpha4_extrema",
                                   "notes", "constant_ratio"]
    assert d["modes"][0]["constant_ratio"][0]["ratio"] == 1.0


@pytest.mark.parametrize("lengths", [(2, 1, 2, 1), (1, 1, 3, 3), (1, 3, 3, 1), (2, 2, 2, 2),
                                     (5, 6, 8, 2), (2, 1, 2, 1.001)])
def test_special_is_exact_lengths_only(lengths):
    want = {(2, 1, 2, 1): "parallelogram", (1, 1, 3, 3): "kite", (1, 3, 3, 1): "kite",
            (2, 2, 2, 2): "rhombus"}.get(lengths)
    assert special(Linkage(*lengths)) == want


@pytest.mark.parametrize("lengths,ratio,kind", [
    # at theta1 = 180 deg the chain is the right triangle (d, a2, a3) = (3, 4, 5) or (4, 3, 5)
    # with its right angle at P12: P23 straight above or below P12, so P13 = P12 = (-a1, 0) and
    # thetadot4/thetadot1 = x13 / (x13 - a4) (Kennedy: P13 on the ground line)
    ((2, 4, 5, 1), 2 / 3, "min"),
    ((1, 3, 5, 3), 1 / 4, "max"),
])
def test_a_change_points_crossing_that_is_not_flat_keeps_its_extreme(lengths, ratio, kind):
    """A change-point linkage folds flat at theta1 = 0 or at 180 deg, usually not both: these
    fold at 0 and pass 180 as a proper triangle, where the ratio has a regular extreme (it was
    dropped as a 'change point' when both 0 and 180 were taken as flat)."""
    lk = Linkage(*lengths)
    a1, a4 = lengths[0], lengths[3]
    for m in extrema(lk).modes:
        at = [e for e in m.ratio_extrema if abs(abs(e.theta1) - 180.0) < 1e-6]
        assert len(at) == 1, m.ratio_extrema
        assert at[0].ratio == pytest.approx(ratio, rel=1e-9)
        assert at[0].ratio == pytest.approx(-a1 / (-a1 - a4), rel=1e-9)
        assert at[0].P13 == pytest.approx(-a1, rel=1e-9) and at[0].kind == kind
        assert not any("180.0000 is at (or next to) a change point" in n for n in m.notes)
        assert any("flat pose, theta1 = 0 deg" in n for n in m.notes)
        # the neighbours 1 deg either side are on the right side of the extreme
        sw = sweep(lk, [179.0, -179.0], mode=m.mode)
        side = sw.omega[:, 3] / sw.omega[:, 0]
        assert np.all((side - ratio) * (1 if kind == "min" else -1) > 0)
