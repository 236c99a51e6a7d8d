"""Kites, rhombi, parallelograms, anti-parallelograms, change points and extreme length ratios
(issue 13): every returned pose closes, every flag is true, rates agree with finite
differences, and the single-configuration path agrees with the array kernel.

Every check here is independent of fourbar's solver: closure and collinearity straight from
the angle conventions, central finite differences of positions, closed forms of the kite.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st

from fourbar import FourbarError, Linkage, SingularPoseError, analyze, sweep
from fourbar.cli import main
from fourbar.linkage import MIN_RELATIVE_LENGTH
from tests.strategies import poses

CLOSE = 1e-9  # closure residual allowed, relative to the linkage's size

ratio = st.floats(min_value=1e-3, max_value=1e3)
tiny = st.floats(min_value=MIN_RELATIVE_LENGTH * 10, max_value=1e-6)


@st.composite
def special_linkages(draw) -> Linkage:
    """Linkages of the special families, at any overall size."""
    kind = draw(st.sampled_from(
        ["kite14", "kite12", "rhombus", "parallelogram", "change-point", "extreme", "any"]))
    x, y = draw(ratio), draw(ratio)
    if kind == "kite14":  # a1 = a4, a2 = a3
        a = (x, y, y, x)
    elif kind == "kite12":  # a1 = a2, a3 = a4
        a = (x, x, y, y)
    elif kind == "rhombus":
        a = (x, x, x, x)
    elif kind == "parallelogram":  # a1 = a3, a2 = a4 (both modes: the anti-parallelogram)
        a = (x, y, x, y)
    elif kind == "change-point":  # s + l = p + q
        s_, p_ = sorted((x, y))
        l_ = p_ + draw(st.floats(min_value=0.0, max_value=1.0)) * s_ * 0.999
        q_ = s_ + l_ - p_
        a = tuple(draw(st.permutations([s_, l_, p_, q_])))
    elif kind == "extreme":  # one link as short as the package allows
        e = draw(tiny)
        rest = [1.0, draw(st.floats(0.5, 1.0)), draw(st.floats(0.5, 1.0))]
        a = tuple(draw(st.permutations([e * 3.0] + rest)))
    else:
        a = tuple(draw(ratio) for _ in range(4))
    size = draw(st.sampled_from([1e-100, 1.0, 7.0, 1e100]))
    try:
        return Linkage(*(v * size for v in a))
    except FourbarError:
        assume(False)


@st.composite
def special_poses(draw):
    """(linkage, driver, angle, mode) anywhere in the range: ends of the range, tiny angles
    next to coincident joints, and the bulk."""
    lk = draw(special_linkages())
    d = draw(st.sampled_from([1, 2, 3, 4]))
    rom = lk.range_of_motion(d) or [(-180.0, 180.0)]
    lo, hi = draw(st.sampled_from(rom))
    where = draw(st.sampled_from(["end", "near0", "bulk"]))
    if where == "end":
        t = draw(st.sampled_from([lo, hi]))
    elif where == "near0":
        t = draw(st.sampled_from([1e-4, -1e-4, 1e-7, 180 + 1e-4, 180 - 1e-4, 30.0]))
        assume(any(lo <= u <= hi for lo, hi in rom for u in (t, t - 360.0, t + 360.0)))
    else:
        t = draw(st.floats(min_value=lo, max_value=hi))
    return lk, d, t, draw(st.sampled_from(["minus", "plus"]))


def points(lk: Linkage, th: dict[int, float]):
    """P14, P12, P23, P34 straight from the angle conventions (complex numbers)."""
    t1, t12 = math.radians(th[1]), math.radians(th[1] + th[2])
    b = lk.a1 * complex(math.cos(t1), math.sin(t1))
    c = b + lk.a2 * complex(math.cos(t12), math.sin(t12))
    return [0j, b, c, complex(lk.a4, 0.0)]


def closure(lk: Linkage, th: dict[int, float]) -> float:
    """|P23 - (P34 + a3 e^{i theta4})| over the size, and the angle sum, both ~0 if closed."""
    p = points(lk, th)
    t4 = math.radians(th[4])
    c4 = p[3] + lk.a3 * complex(math.cos(t4), math.sin(t4))
    loop = abs(math.remainder(th[1] + th[2] + th[3] - th[4] - 180.0, 360.0))
    return max(abs(p[2] - c4) / lk.scale, math.radians(loop))


def flatness(u: complex, v: complex) -> float:
    """|sin| of the angle between two vectors: 0 when they are collinear (or one is 0)."""
    if abs(u) == 0 or abs(v) == 0:
        return 0.0
    return abs(u.real * v.imag - u.imag * v.real) / (abs(u) * abs(v))


def excesses(lk: Linkage, d: int, t: float) -> tuple[float, float]:
    """From the driver's angle alone, relative to the size: the excess (two shorter sides minus
    the longest) of the triangle opposite the driver, and of the driver's own triangle (its two
    links and the diagonal opposite it). A toggle is a flat opposite triangle."""
    a1, a2, a3, a4 = lk.unit
    e = complex(math.cos(math.radians(t)), math.sin(math.radians(t)))
    diag, far, own = {
        1: (abs(a1 * e - a4), (a2, a3), (a1, a4)),
        2: (abs(a1 + a2 * e), (a3, a4), (a1, a2)),
        3: (abs(a2 + a3 * e), (a1, a4), (a2, a3)),
        4: (abs(a4 + a3 * e), (a1, a2), (a3, a4)),
    }[d]

    def ex(r, s):
        return min(r + s - diag, diag - abs(r - s))

    return ex(*far), ex(*own)


def at(lk, t, d, mode, omega, alpha):
    try:
        return analyze(lk, t, d, mode, omega, alpha)
    except SingularPoseError:
        return None


@example(pose=(Linkage(1, 1e6, 1e6, 1), 1, 30.0, "minus"))
@example(pose=(Linkage(1, 2, 2, 1), 1, 1e-4, "minus"))
@example(pose=(Linkage(1, 1, 1, 1), 1, 1e-4, "plus"))
@example(pose=(Linkage(3, 3, 3, 3), 2, 1e-320, "minus"))
@given(special_poses())
def test_every_pose_closes_and_every_flag_is_true(pose):
    lk, d, t, mode = pose
    st_ = at(lk, t, d, mode, 1.0, 0.0)
    if st_ is None:  # two joints coincide: the documented error, nothing returned
        return
    # known limit: a link of relative length L gets its direction from point differences, to
    # about eps / L, so linkages with a link near MIN_RELATIVE_LENGTH close less tightly
    assert closure(lk, st_.theta) <= CLOSE + 1e-15 / min(lk.unit)
    p = points(Linkage(*lk.unit), st_.theta)
    far = [q for k, q in enumerate(p) if k != d - 1]  # the joints other than the driver's
    e_far, e_own = excesses(lk, d, st_.theta[d])
    if "dead-centre" in st_.flags or "change-point" in st_.flags:
        # the driver really is at the end of its range: the opposite triangle is flat to the
        # rounding of its angle, and the returned pose is the flat one
        assert abs(e_far) <= 1e-12
        # a link's direction comes from its joints' coordinates, which carry rounding of the
        # size: a link of relative length L has its direction to about eps / L (known limit)
        short = 1e-15 / min(lk.unit)
        assert flatness(far[1] - far[0], far[2] - far[1]) <= 1e-9 + short
    if "change-point" in st_.flags:  # the driver's own triangle is flat too
        assert abs(e_own) <= 1e-12
    if "P13-at-infinity" in st_.flags:
        assert flatness(p[2] - p[1], p[3] - p[0]) <= 1e-9
    if "P24-at-infinity" in st_.flags:
        assert flatness(p[1] - p[0], p[2] - p[3]) <= 1e-9
    if not ({"dead-centre", "change-point"} & set(st_.flags)):
        assert all(math.isfinite(st_.omega[i]) for i in range(1, 5)), st_.flags
        assert all(math.isfinite(st_.alpha[i]) for i in range(1, 5)), st_.flags
        assert e_far > -1e-13  # unflagged: inside the range


@example(pose=(Linkage(1, 1e6, 1e6, 1), 1, 30.0, "minus"), omega=1.0)
@example(pose=(Linkage(1, 1, 1, 1), 1, 1e-4, "plus"), omega=1.0)
@given(special_poses(), st.floats(-20, 20).filter(lambda w: abs(w) > 1e-3))
def test_rates_agree_with_finite_differences(pose, omega):
    lk, d, t, mode = pose
    st_ = at(lk, t, d, mode, omega, 0.0)
    assume(st_ is not None and not ({"dead-centre", "change-point"} & set(st_.flags)))
    om = np.array([st_.omega[i] for i in range(1, 5)])
    fastest = max(1.0, float(np.max(np.abs(om))))
    assume(fastest < 1e4)  # near a toggle the positions are too curved for differences
    ds = 1e-6 / fastest
    # next to coincident joints (a short diagonal) the angles carry rounding of relative size
    # eps / diagonal, and a step may cross the coincidence (a branch point): those poses have their
    # own exact tests below
    e = complex(math.cos(math.radians(t)), math.sin(math.radians(t)))
    a1, a2, a3, a4 = lk.unit
    diag = {1: abs(a1 * e - a4), 2: abs(a1 + a2 * e), 3: abs(a2 + a3 * e), 4: abs(a4 + a3 * e)}[d]
    # a link of relative length L has its direction to ~eps / L: over a step of 1e-6 that
    # is noise of eps / (L 1e-6) in the differences, so short links are checked elsewhere
    if diag < 1e-3 or min(lk.unit) < 1e-4:
        return
    # next to a change point's fold the two branches cross, and a mode (an orientation) does
    # not say which one a step follows: a known limit, flagged at the fold itself
    e_far, e_own = excesses(lk, d, t)
    if abs(e_far) < 1e-3 and abs(e_own) < 1e-3:
        return
    pp, pm = (at(lk, t + math.degrees(omega * s), d, mode, omega, 0.0) for s in (ds, -ds))
    assume(pp is not None and pm is not None)
    assume(not ({"dead-centre", "change-point"} & (set(pp.flags) | set(pm.flags))))
    dth = [math.remainder(pp.theta[i] - pm.theta[i], 360.0) for i in range(1, 5)]
    vel = np.radians(dth) / (2 * ds)
    assert np.allclose(om, vel, rtol=1e-5, atol=1e-5 * fastest)
    acc = np.array([pp.omega[i] - pm.omega[i] for i in range(1, 5)]) / (2 * ds)
    al = np.array([st_.alpha[i] for i in range(1, 5)])
    scale_a = max(1.0, float(np.max(np.abs(al))), fastest**2)
    assert np.allclose(al, acc, rtol=1e-4, atol=1e-4 * scale_a)


def kite_theta4(a2: float, t1: float) -> float:
    """theta4 (deg) of the convex kite (1, a2, a2, 1) at theta1 = t1 deg: P23 lies on the
    bisector of P12 and P34 at R from P14, with R = cos(t1/2) + sqrt(a2^2 - sin(t1/2)^2)."""
    h = math.radians(t1) / 2
    r = math.cos(h) + math.sqrt(a2 * a2 - math.sin(h) ** 2)
    return math.degrees(math.atan2(r * math.sin(h), r * math.cos(h) - 1.0))


@pytest.mark.parametrize("a2, t1", [(1e6, 30.0), (2.0, 1e-4)])
def test_kites_give_their_closed_form(a2, t1, capsys):
    """Issue 13: `analyze 1 1000000 1000000 1 --theta1 30` and `analyze 1 2 2 1 --theta1
    0.0001` (mode minus): theta4 and omega4 from the kite's closed form and its derivative."""
    args = ["analyze", "1", f"{a2:g}", f"{a2:g}", "1", "--theta1", f"{t1:g}", "--json"]
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["flags"] == []
    ref = kite_theta4(a2, t1)
    assert out["theta"]["4"] == pytest.approx(ref, rel=1e-9, abs=1e-12)
    h = 1e-6 if t1 > 1 else 1e-5
    w4 = (kite_theta4(a2, t1 + h) - kite_theta4(a2, t1 - h)) / (2 * h)
    assert out["omega"]["4"] == pytest.approx(w4, rel=1e-6)
    if a2 == 1e6:
        assert out["theta"]["4"] == pytest.approx(15.000015, abs=1e-6)
        assert out["omega"]["4"] == pytest.approx(0.5, abs=1e-6)
    else:
        assert out["theta"]["4"] == pytest.approx(7.5e-5, rel=1e-4)


def test_folded_rhombus_is_exact(capsys):
    """`analyze 1 1 1 1 --theta1 0.0001 --mode plus`: the rhombus's other branch has P23 on
    P14 for every theta1 (the triangle P12-P23-P34 is isosceles on the short base P12-P34,
    apex at the origin), so the output and coupler do not turn relative to link 1's fold:
    theta4 = 180, theta4' = 0, theta2' = 0 and theta3' = -theta1'. Not a huge rate."""
    assert main(["analyze", "1", "1", "1", "1", "--theta1", "0.0001", "--mode", "plus",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["theta"]["4"] == pytest.approx(180.0, abs=1e-9)
    assert out["omega"]["2"] == pytest.approx(0.0, abs=1e-9)
    assert out["omega"]["4"] == pytest.approx(0.0, abs=1e-9)
    assert out["omega"]["3"] == pytest.approx(-1.0, abs=1e-9)
    assert all(abs(out["alpha"][k]) < 1e-6 for k in "1234")


def test_range_end_is_not_extended():
    """Issue 13.7: a dead centre is not snapped beyond the true limit: 1e-9 deg past the end
    of a rocker's range is out of range (FLAT_TOL is first order in the lengths)."""
    lk = Linkage(7, 13, 8, 16)
    (lo, hi), = lk.range_of_motion(1)
    assert "dead-centre" in analyze(lk, hi).flags
    with pytest.raises(FourbarError, match="range of motion"):
        analyze(lk, hi + 1e-9)


def _agree(x, y, tol=1e-13):
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    scale = max(1.0, float(np.max(np.abs(y))))
    return np.allclose(x, y, rtol=tol, atol=tol * scale, equal_nan=True)


@given(poses(), st.floats(-20, 20), st.floats(-50, 50))
def test_single_configuration_path_matches_the_array_kernel(pose, omega, alpha):
    """Issue 21: analyze's scalar path and sweep's array kernel give the same angles and rates
    to 1e-13 over random linkages of every class, every driver, both modes (well-conditioned
    poses: next to coincident joints the two routes differ by their own rounding)."""
    lk, d, t, mode = pose
    st_ = at(lk, t, d, mode, omega, alpha)
    assume(st_ is not None and not st_.flags)
    om = np.array([st_.omega[i] for i in range(1, 5)])
    assume(np.max(np.abs(om)) < 1e3 * max(1.0, abs(omega)))  # well conditioned
    big = sweep(lk, np.full(300, t), d, mode, omega, alpha)
    th = np.array([st_.theta[i] for i in range(1, 5)])
    dth = np.remainder(big.theta[0] - th + 180.0, 360.0) - 180.0
    assert np.max(np.abs(dth)) <= 1e-11
    assert _agree(big.omega[0], om)
    assert _agree(big.alpha[0], [st_.alpha[i] for i in range(1, 5)], 1e-11)
    small = sweep(lk, [t], d, mode, omega, alpha)
    assert np.array_equal(small.theta[0] % 360.0, big.theta[0] % 360.0) or \
        np.max(np.abs(np.remainder(small.theta[0] - big.theta[0] + 180, 360) - 180)) <= 1e-11
    assert _agree(small.omega[0], om)


@given(poses(), st.floats(-10, 10), st.floats(-20, 20), st.floats(-50, 50))
def test_third_order_is_the_derivative_of_the_second(pose, omega, alpha, jerk):
    """Issue 10: derivative order is a parameter; order 3 (jerk) from the same kernel matches
    central differences of the accelerations along t(s) = t + w s + al s^2/2 + j s^3/6."""
    from fourbar.kinematics import basis_one, derivatives, mode_sign, pose_one

    lk, d, t, mode = pose
    a = lk.unit
    th, pts, toggle, _ = pose_one(a, math.radians(t), d, mode_sign(mode))
    assume(not toggle)
    w1, a1, j1 = derivatives(a, pts, basis_one(a, th), d, (omega, alpha, jerk))
    fastest = max(1.0, max(abs(x) for x in w1))
    assume(fastest < 1e3)
    ds = 1e-5 / fastest

    def acc(s):
        tt = t + math.degrees(omega * s + alpha * s * s / 2 + jerk * s**3 / 6)
        return analyze(lk, tt, d, mode, omega + alpha * s + jerk * s * s / 2, alpha + jerk * s)

    pp, pm = acc(ds), acc(-ds)
    fd = [(pp.alpha[i] - pm.alpha[i]) / (2 * ds) for i in range(1, 5)]
    scale = max(1.0, max(abs(x) for x in j1), fastest**3)
    assert np.allclose(j1, fd, rtol=1e-4, atol=1e-4 * scale)
    assert j1[d - 1] == jerk
