"""Mutation-killing tests for ``fourbar.kinematics.state`` and ``fourbar.kinematics.transmission``
(issue 22).

Independent routes only: joint points from a circle intersection written here (the assembly
mode from the far triangle's orientation), rates and accelerations by central differences of
those poses, the transmission angle by the law of cosines on the triangle P12 P23 P34, ranges
of motion by the triangle inequality, and, at a dead centre (where the sign of an infinite rate
is set by the rounding of m_d), the identity thetadot_i = thetadot_d (thetadot_i/thetadot_d)
between the rates and the separately built ratio table.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_mutants_kinematics import angles_of, points, sigma_of, wrap

from fourbar import FourbarError, Linkage
from fourbar.errors import OutOfRangeError
from fourbar.kinematics.position import pose_one
from fourbar.kinematics.rates import basis_one
from fourbar.kinematics.state import analyze, sweep
from fourbar.kinematics.transmission import transmission_from_theta3

CRANK_ROCKER = (2.0, 4.0, 5.0, 6.0)


def mode_of(a, t1: float, branch: int, driver: int = 1) -> str:
    return "minus" if sigma_of(a, *points(a, t1, branch), driver) < 0 else "plus"


def fd(a, t1: float, branch: int, h: float = 1e-4):
    """theta(theta1), d theta/d theta1 and d2 theta/d theta1^2 by central differences."""
    f0 = angles_of(a, *points(a, t1, branch))
    up = wrap(angles_of(a, *points(a, t1 + h, branch)) - f0)
    dn = wrap(angles_of(a, *points(a, t1 - h, branch)) - f0)
    return f0, (up - dn) / (2 * h), (up + dn) / (h * h)


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("branch", [1, -1])
def test_joint_3_moves_slowly_but_is_not_at_rest_just_off_theta1_180(side, branch):
    """thetadot3/thetadot1 is sin theta1 times a function of the diagonal P12-P34, which is
    stationary at theta1 = 180: 2.9e-11 deg away the ratio is the finite-difference ratio at
    1e-3 rad scaled by the sines (tiny, but not the zero of a joint at rest)."""
    a = CRANK_ROCKER
    eps, h = 5e-13, 1e-3
    t = 180.0 - side * math.degrees(eps)
    mode = mode_of(a, math.pi, branch)
    ref = fd(a, math.pi - side * h, branch, 1e-5)[1]
    expected = ref[2] / ref[0] * math.sin(eps) / math.sin(h)
    st = analyze(Linkage(*a), t, 1, mode, 2.0)
    assert st.ratios[(3, 1)] != 0.0
    assert st.ratios[(3, 1)] == pytest.approx(expected, rel=1e-2)
    assert st.omega[3] == pytest.approx(2.0 * expected, rel=1e-2)
    assert math.isfinite(st.ratios[(1, 3)])
    assert st.ratios[(1, 3)] == pytest.approx(1.0 / expected, rel=1e-2)


@pytest.mark.parametrize("w", [1.0, -2.0])
def test_dead_centre_rates_agree_with_the_ratio_table(w):
    """At the rocker's dead centre (cos theta4 = ((a1 + a2)^2 - a3^2 - a4^2) / (2 a3 a4)) the
    infinite rates obey thetadot_i = thetadot4 (thetadot_i/thetadot4), signs included, whichever
    sign the rounding gives m_4. Which signs occur in the band scanned depends on the platform's
    libm (with glibc both do); the agreement must hold for each."""
    a = CRANK_ROCKER
    a1, a2, a3, a4 = a
    end = math.degrees(math.acos(((a1 + a2) ** 2 - a3 * a3 - a4 * a4) / (2 * a3 * a4)))
    lk = Linkage(*a)
    signs = set()
    for k in range(-60, 20):
        t = end + k * 1e-13
        try:
            st = analyze(lk, t, 4, "minus", w)
        except OutOfRangeError:
            continue
        if "dead-centre" not in st.flags:
            continue
        th = pose_one(lk.unit, math.radians(t), 4, -1)[0]
        signs.add(math.copysign(1.0, basis_one(lk.unit, th)[3]))
        assert st.omega[4] == w
        for i in (1, 2, 3):
            r = st.ratios[(i, 4)]
            assert math.isinf(r)
            assert st.omega[i] == w * r
    assert signs  # the band holds dead-centre poses


@pytest.mark.parametrize("branch", [1, -1])
@pytest.mark.parametrize("t", [45.0, 160.0, 290.0])
def test_primary_instant_centres_are_the_joints(t, branch):
    """P12, P23 are the moving joints (from the circle intersection here), P14 the origin and
    P34 the ground pivot (a4, 0), in the linkage's own units."""
    a = (10.0, 24.0, 30.0, 36.0)
    t1 = math.radians(t)
    b, c = points(a, t1, branch)
    st = analyze(Linkage(*a), t, 1, mode_of(a, t1, branch))
    assert st.icv["P14"] == (0.0, 0.0)
    assert st.icv["P34"] == (36.0, 0.0)
    assert st.icv["P12"] == pytest.approx((b.real, b.imag), abs=1e-12)
    assert st.icv["P23"] == pytest.approx((c.real, c.imag), abs=1e-12)


@pytest.mark.parametrize("alpha", [2, np.float32(-3.0)])
def test_alpha_of_other_number_types_gives_the_finite_difference_accelerations(alpha):
    """An int or numpy alpha is read as its value: thetaddot_i = f_i'' omega^2 + f_i' alpha with
    f the joint angles as functions of theta1, by central differences."""
    a = (5.0, 6.0, 8.0, 2.0)
    for branch in (1, -1):
        t1 = math.radians(45.0)
        _, f1, f2 = fd(a, t1, branch, 1e-4)
        st = analyze(Linkage(*a), 45.0, 1, mode_of(a, t1, branch), 1.5, alpha)
        want = f2 * 1.5**2 + f1 * float(alpha)
        got = [st.alpha[i] for i in range(1, 5)]
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5)


def test_alpha_beyond_the_square_of_max_rate_is_refused():
    """|alpha| up to MAX_RATE^2 = 1e200 is accepted; beyond it is a FourbarError naming alpha."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    with pytest.raises(FourbarError, match=r"\|alpha\| must be at most 1e\+200"):
        analyze(lk, 45.0, alpha=1e201)
    with pytest.raises(FourbarError, match=r"\|alpha\| must be at most 1e\+200"):
        analyze(lk, 45.0, alpha=-10**201)


@pytest.mark.parametrize("angles", [[120.0, 130.0, 7.25, 140.0],
                                    [120.0 + k for k in range(39)] + [7.25]])
def test_sweep_out_of_range_names_the_angle_and_its_index(angles):
    """theta4 = 7.25 puts P23 at a distance from P14 above a1 + a2 (triangle inequality), so the
    chain cannot close: the error names that angle and its index, and gives the range (ends where
    that distance is a1 + a2 or a2 - a1, by the law of cosines, rounded inward)."""
    a1, a2, a3, a4 = CRANK_ROCKER
    t = math.radians(7.25)
    assert math.hypot(a4 + a3 * math.cos(t), a3 * math.sin(t)) > a1 + a2
    k = len(angles) - 1 if len(angles) > 4 else 2
    with pytest.raises(OutOfRangeError) as exc:
        sweep(Linkage(*CRANK_ROCKER), np.array(angles), driver=4)
    msg = str(exc.value)
    assert msg.startswith(f"theta4 = 7.25 (index {k}) outside the range of motion")
    lo, hi = (math.degrees(math.acos((r * r - a3 * a3 - a4 * a4) / (2 * a3 * a4)))
              for r in (a1 + a2, a2 - a1))
    assert msg.endswith(f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}] deg")


@pytest.mark.parametrize("degrees_out", [True, False])
@pytest.mark.parametrize("n", [3, 40])
def test_sweep_state_is_the_pose_at_that_angle(degrees_out, n):
    """Sweep.state(k) is the configuration at the k-th driver angle, rate and acceleration:
    its angles those of the circle-intersection pose, its rates omega_k f' by central
    differences, in degrees whatever the sweep kept."""
    a = (5.0, 6.0, 8.0, 2.0)
    lk = Linkage(*a)
    ts = np.linspace(10.0, 350.0, n)
    ws = np.linspace(-2.0, 3.0, n)
    sw = sweep(lk, ts, 1, "minus", ws, 0.0, degrees_out=degrees_out)
    for k in (0, n // 2, n - 1):
        st = sw.state(k)
        t1 = math.radians(ts[k])
        branch = 1 if mode_of(a, t1, 1) == "minus" else -1
        f0, f1, _ = fd(a, t1, branch)
        assert st.driver == 1 and st.mode == "minus"
        got = np.radians([st.theta[i] for i in range(1, 5)])
        assert np.max(np.abs(wrap(got - f0))) < 1e-9
        np.testing.assert_allclose([st.omega[i] for i in range(1, 5)], ws[k] * f1,
                                   rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("branch", [1, -1])
@pytest.mark.parametrize("t", [30.0, 100.0, 200.0, 315.0])
def test_transmission_from_theta3_is_the_law_of_cosines_angle(t, branch):
    """mu from the joint-angle form |theta3 - 180| equals the angle at P23 of the triangle
    P12 P23 P34 by the law of cosines (sides a2, a3 and the diagonal d), in both modes."""
    a = (2.0, 4.0, 5.0, 6.0)
    a1, a2, a3, a4 = a
    t1 = math.radians(t)
    st = analyze(Linkage(*a), t, 1, mode_of(a, t1, branch))
    d2 = a1 * a1 + a4 * a4 - 2 * a1 * a4 * math.cos(t1)
    mu = math.degrees(math.acos((a2 * a2 + a3 * a3 - d2) / (2 * a2 * a3)))
    assert transmission_from_theta3(st.theta[3]) == pytest.approx(mu, abs=1e-9)
    th3 = math.degrees(angles_of(a, *points(a, t1, branch))[2])
    assert transmission_from_theta3(th3) == pytest.approx(mu, abs=1e-9)


@pytest.mark.parametrize("mode", ["minus", "plus"])
def test_p23_on_the_ground_line_has_a_positive_zero_height(mode):
    """Driven by theta4 = -0.0 (a negated zero), P23 is (a4 + a3 cos 0, a3 sin 0) = (10, 0) and
    P12 closes the chain (|P12| = a1, |P23 - P12| = a2): the centres' coordinates carry no
    negative zero, so P23's height prints as 0.0, not -0.0."""
    a1, a2, a3, a4 = a = (5.0, 6.0, 8.0, 2.0)
    st = analyze(Linkage(*a), -0.0, 4, mode)
    x, y = st.icv["P23"]
    assert (x, y) == (a4 + a3, 0.0)
    assert math.copysign(1.0, y) == 1.0 and repr(y) == "0.0"
    bx, by = st.icv["P12"]
    assert math.hypot(bx, by) == pytest.approx(a1, rel=1e-12)
    assert math.hypot(x - bx, y - by) == pytest.approx(a2, rel=1e-12)


@pytest.mark.parametrize("kind", [list, tuple, np.array])
def test_short_sweep_of_plain_angles_gives_the_finite_difference_accelerations(kind):
    """A sweep of three angles (a list, a tuple or an array: the short single-configuration
    paths) with scalar rates keeps its mode and driver, has the circle-intersection angles,
    thetadot_i = omega f_i' and thetaddot_i = f_i'' omega^2 + f_i' alpha by central differences."""
    a = (5.0, 6.0, 8.0, 2.0)
    ts = [45.0, 160.0, 290.0]
    w, al = 1.5, 2.0
    sw = sweep(Linkage(*a), kind(ts), 1, "minus", w, al)
    assert sw.mode == "minus" and sw.driver == 1 and sw.degrees is True
    assert sw.theta.shape == sw.omega.shape == sw.alpha.shape == (3, 4)
    for k, t in enumerate(ts):
        t1 = math.radians(t)
        branch = 1 if mode_of(a, t1, 1) == "minus" else -1
        f0, f1, f2 = fd(a, t1, branch, 1e-4)
        assert np.max(np.abs(wrap(np.radians(sw.theta[k]) - f0))) < 1e-9
        np.testing.assert_allclose(sw.omega[k], w * f1, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(sw.alpha[k], f2 * w * w + f1 * al, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize(("kw", "message"), [
    ({"omega": math.inf}, r"^omega must be finite, got inf$"),
    ({"omega": -1e101}, r"^\|omega\| must be at most 1e\+100, got -1e\+101$"),
    ({"alpha": math.nan}, r"^alpha must be finite, got nan$"),
    ({"alpha": 10**201}, r"^\|alpha\| must be at most 1e\+200, got 10{201}$"),
])
def test_sweep_names_the_bad_scalar_rate(kw, message):
    """A plain-number omega or alpha that is not finite or beyond its limit (MAX_RATE = 1e100,
    its square for alpha) is refused by sweep with a message naming the argument as given."""
    with pytest.raises(FourbarError, match=message):
        sweep(Linkage(5.0, 6.0, 8.0, 2.0), [45.0, 90.0], **kw)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_a_driver_given_as_minus_zero_is_zero(driver):
    """-0.0 is the angle 0 (in [0, 360)): the driver's angle and its half-angle tangent come
    back as +0.0, so no table prints "-0.0000" for a driver typed as -0; a sweep too, by the
    single-configuration path (3 angles) and the array kernel (40)."""
    # 0 in range: theta1, theta4 of Table I's linkage; theta2, theta3 of (4, 3, 2, 6), where
    # |P23| = 7 and |P34 - P12| = 5 close with the remaining sides
    lk = Linkage(*((5.0, 6.0, 8.0, 2.0) if driver in (1, 4) else (4.0, 3.0, 2.0, 6.0)))
    st = analyze(lk, -0.0, driver)
    assert math.copysign(1.0, st.theta[driver]) == 1.0 and st.theta[driver] == 0.0
    assert math.copysign(1.0, st.v[driver]) == 1.0 and st.v[driver] == 0.0
    for n in (3, 40):
        col = sweep(lk, [-0.0] * n, driver).theta[:, driver - 1]
        assert np.all(col == 0.0) and not np.any(np.signbit(col)), n


@pytest.mark.parametrize("theta", [45.0, np.float64(45.0), 45])
def test_sweep_of_one_plain_angle_is_the_pose_there(theta):
    """A single number (not a list) is a sweep of one angle: shape (1, 4), the pose of the
    circle intersection at 45 deg, rates by central differences."""
    a = (5.0, 6.0, 8.0, 2.0)
    t1 = math.radians(45.0)
    sw = sweep(Linkage(*a), theta, omega=2.0)
    assert sw.theta.shape == sw.omega.shape == (1, 4)
    branch = next(b for b in (1, -1) if mode_of(a, t1, b) == "minus")
    f0, f1, _ = fd(a, t1, branch)
    assert wrap(np.radians(sw.theta[0]) - f0) == pytest.approx([0.0] * 4, abs=1e-12)
    assert sw.omega[0] == pytest.approx(2.0 * f1, rel=1e-7, abs=1e-7)


def test_a_one_element_rate_array_is_broadcast_over_a_short_list():
    """omega given as an array of one element applies to every angle of a short list (numpy
    broadcasting), as a plain number would."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    got = sweep(lk, [10.0, 20.0, 30.0], omega=np.array([2.0]), alpha=np.array([0.5]))
    want = sweep(lk, [10.0, 20.0, 30.0], omega=2.0, alpha=0.5)
    assert got.omega[:, 0] == pytest.approx([2.0] * 3, rel=1e-15)
    assert got.alpha[:, 0] == pytest.approx([0.5] * 3, rel=1e-15)
    np.testing.assert_allclose(got.omega, want.omega, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(got.alpha, want.alpha, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("a, t1, name", [
    # an isosceles trapezoid (a1 = a3 = 5, a2 = 4, a4 = 10) at theta1 = atan2(4, 3): P12 = (3, 4),
    # P23 = (7, 4), the coupler parallel to the ground line, so P13 is at infinity
    ((5.0, 4.0, 5.0, 10.0), math.degrees(math.atan2(4.0, 3.0)), "P13"),
    # a parallelogram (a1 = a3, a2 = a4) in its parallelogram branch: links 1 and 3 parallel
    ((2.0, 5.0, 2.0, 5.0), 60.0, "P24"),
])
def test_a_centre_at_infinity_is_flagged_by_name(a, t1, name):
    """A centre at infinity has no coordinates (None) and is named in the flags
    ("P13-at-infinity"); every flag is a string."""
    from fourbar import analyze as public_analyze

    found = []
    for mode in ("minus", "plus"):
        st = public_analyze(Linkage(*a), t1, 1, mode)
        assert all(isinstance(f, str) for f in st.flags)
        if f"{name}-at-infinity" in st.flags:
            assert st.icv[name] is None
            found.append(mode)
    assert found  # one assembly mode is the parallel one


def test_the_output_moves_slowly_but_is_not_at_rest_just_off_its_dead_position():
    """The crank-rocker (2, 4, 5, 6) has its rocker at rest where link 1 and the coupler are in
    line (theta2 = 0, |P23| = a1 + a2 = 6, so cos theta1 = (36 + 36 - 25)/72 by the law of
    cosines). 1e-12 deg past it thetadot4/thetadot1 is tiny but not zero: the slope there (by
    central differences 1e-3 deg either side) times the offset."""
    lk = Linkage(*CRANK_ROCKER)
    ext = math.degrees(math.acos(47 / 72))
    h = 1e-3
    slope = (analyze(lk, ext + h, 1, "minus").ratios[(4, 1)]
             - analyze(lk, ext - h, 1, "minus").ratios[(4, 1)]) / (2 * h)
    for dd in (1e-12, -5e-12):
        st = analyze(lk, ext + dd, 1, "minus")
        assert st.ratios[(4, 1)] != 0.0
        assert st.ratios[(4, 1)] == pytest.approx(slope * dd, rel=2e-2)


def test_a_long_sweep_keeps_the_shape_of_its_angles():
    """40 angles given as a 5 x 8 array (more than SMALL_SWEEP: the array kernel): every
    output has shape (5, 8, 4), each entry that of the same angle in a flat sweep."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    t = np.linspace(0.0, 350.0, 40)
    grid = sweep(lk, t.reshape(5, 8), omega=2.0, alpha=1.0)
    flat = sweep(lk, t, omega=2.0, alpha=1.0)
    for got, want in ((grid.theta, flat.theta), (grid.omega, flat.omega),
                      (grid.alpha, flat.alpha)):
        assert got.shape == (5, 8, 4)
        np.testing.assert_array_equal(got.reshape(40, 4), want)
