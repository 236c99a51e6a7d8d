"""The computation core against the paper's worked numbers and independent routes.

Printed values come from Hayes et al. (2021): Table I, Eqs. (23), (30); tolerances match the
printed digits (4 decimals -> 5e-5). Everything else is held against an independent route:
loop-closure geometry, central finite differences, instant centres, the algebraic equations.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from fourbar import (
    FourbarError,
    Linkage,
    OutOfRangeError,
    SingularPoseError,
    analyze,
    solve,
    sweep,
)
from fourbar import algebraic as alg
from fourbar.kinematics.centres import ratios_from_centres
from fourbar.kinematics.state import PAIRS
from tests.strategies import joint_points, poses

PRINTED = 5e-5  # the paper prints 4 decimals

# Data from Hayes et al. (2021), Table I and Eq. (30): a = (5, 6, 8, 2), theta1 = 45 deg.
TABLE1_THETA = {1: 45.0, 2: 308.0304, 3: 207.5141, 4: 20.5445}
EQ30 = {(4, 1): 1.0657, (1, 2): -3.9492, (4, 2): -4.2085, (3, 1): 0.3189, (4, 3): 3.3419}


def test_table1_angles_and_eq30_ratios():
    st_ = analyze(Linkage(5, 6, 8, 2), 45.0)
    for i, t in TABLE1_THETA.items():
        assert st_.theta[i] == pytest.approx(t, abs=PRINTED)
    for k, r in EQ30.items():
        assert st_.ratios[k] == pytest.approx(r, abs=PRINTED)


def test_eq30_theta3_over_theta2_is_misprinted():
    # The paper prints -1.2595; loop closure and the instant centres agree on -1.2593.
    st_ = analyze(Linkage(5, 6, 8, 2), 45.0)
    th = np.radians([st_.theta[i] for i in range(1, 5)])
    icv_route = float(ratios_from_centres((5, 6, 8, 2), th)[(3, 2)])
    assert st_.ratios[(3, 2)] == pytest.approx(icv_route, rel=1e-12)
    assert st_.ratios[(3, 2)] == pytest.approx(-1.2593, abs=PRINTED)
    assert abs(st_.ratios[(3, 2)] - (-1.2595)) > 1.5e-4


def test_table1_signed_distances():
    # d_P13P14 = -32.4571 (Table I), and d_P14P34 = a4 = 2 give Eq. (21)'s 1.0657.
    st_ = analyze(Linkage(5, 6, 8, 2), 45.0)
    x13 = st_.icv["P13"][0]
    assert 0.0 - x13 == pytest.approx(-32.4571, abs=PRINTED)
    p12, p24 = np.array(st_.icv["P12"]), np.array(st_.icv["P24"])
    assert np.hypot(*(p12 - p24)) == pytest.approx(6.6954, abs=PRINTED)  # d_P24P12


def test_eq23():
    # Eq. (23): a = (7, 13, 8, 16), theta1 = 60 deg, theta4 = 87.4498 deg, ratio 0.6974.
    st_ = analyze(Linkage(7, 13, 8, 16), 60.0)
    assert st_.theta[4] == pytest.approx(87.4498, abs=PRINTED)
    assert st_.ratios[(4, 1)] == pytest.approx(0.6974, abs=PRINTED)


def test_every_driver_reaches_table1_pose_in_mode_minus():
    lk = Linkage(5, 6, 8, 2)
    for d in range(1, 5):
        p = solve(lk, TABLE1_THETA[d], driver=d, mode="minus")
        for i in range(4):
            assert p.theta[i] == pytest.approx(TABLE1_THETA[i + 1], abs=2e-4)


@given(poses())
def test_loop_closure(pose):
    lk, d, t, mode = pose
    th = solve(lk, t, d, mode).theta
    b, c = joint_points(lk, th)
    s = lk.scale
    assert abs(abs(b) - lk.a1) <= 1e-12 * s
    assert abs(abs(c - b) - lk.a2) <= 1e-12 * s
    assert abs(abs(c - lk.a4) - lk.a3) <= 1e-9 * s
    # theta4 is the direction of a3 at P34, theta1+theta2+theta3 = theta4 + 180 (mod 360)
    assert math.remainder(math.atan2(c.imag, c.real - lk.a4) - math.radians(th[3]), 2 * math.pi) \
        == pytest.approx(0.0, abs=1e-8)
    loop = math.remainder(th[0] + th[1] + th[2] - th[3] - 180.0, 360.0)
    assert loop == pytest.approx(0, abs=1e-9)


@given(poses())
def test_mode_is_the_far_triangle_orientation(pose):
    lk, d, t, mode = pose
    th = solve(lk, t, d, mode).theta
    b, c = joint_points(lk, th)
    pts = [0j, b, c, complex(lk.a4, 0)]
    far = [p for k, p in enumerate(pts) if k != {1: 0, 2: 1, 3: 2, 4: 3}[d]]
    u, w = far[1] - far[0], far[2] - far[1]
    orient = u.real * w.imag - u.imag * w.real
    assert (orient < 0) == (mode == "minus")


@example(pose=(Linkage(19.375, 0.5, 14.5390625, 19.375), 4, 114.13749118292405, "minus"),
         omega=1.0, alpha=0.0)  # joints 240 times faster than the driver: found by CI
@given(poses(), st.floats(-20, 20), st.floats(-50, 50))
def test_rates_against_finite_differences(pose, omega, alpha):
    """theta' from central differences of positions, theta'' from central differences of
    theta', along the driver's motion t(s) = t + omega s + alpha s^2 / 2."""
    lk, d, t, mode = pose
    st_ = analyze(lk, t, d, mode, omega, alpha)
    assert not st_.flags or set(st_.flags) <= {"P13-at-infinity", "P24-at-infinity"}
    # the step keeps every joint's angle change near 1e-6 rad, however fast it turns
    fastest = max(1.0, abs(omega), max(abs(st_.omega[i]) for i in range(1, 5)))
    ds = 1e-6 / fastest

    def at(s: float):
        return analyze(lk, t + math.degrees(omega * s + 0.5 * alpha * s * s), d, mode,
                       omega + alpha * s, alpha)

    pp, pm = at(ds), at(-ds)
    om = np.array([st_.omega[i] for i in range(1, 5)])
    al = np.array([st_.alpha[i] for i in range(1, 5)])
    dth = np.array([math.remainder(pp.theta[i] - pm.theta[i], 360.0) for i in range(1, 5)])
    vel = np.radians(dth) / (2 * ds)
    acc = np.array([pp.omega[i] - pm.omega[i] for i in range(1, 5)]) / (2 * ds)
    scale_w = max(1.0, float(np.max(np.abs(om))))
    scale_a = max(1.0, float(np.max(np.abs(al))), scale_w**2)
    assert np.allclose(om, vel, rtol=1e-6, atol=1e-6 * scale_w)
    assert np.allclose(al, acc, rtol=1e-5, atol=1e-5 * scale_a)


@given(poses())
def test_three_velocity_routes_agree(pose):
    """Loop closure (the core), instant centres (Eqs. 21, 24-26) and the algebraic IO
    equations (Eqs. 12, 15-20 via Eqs. 13-14) give the same ratios."""
    lk, d, t, mode = pose
    st_ = analyze(lk, t, d, mode)
    th = np.array([st_.theta[i] for i in range(1, 5)])
    for (i, j), r in ratios_from_centres(lk.a, np.radians(th)).items():
        ref = st_.ratios[(i, j)]
        assert float(r) == pytest.approx(ref, rel=1e-7, abs=1e-9 * (1 + abs(ref)))
    for (i, j) in alg.IO_EQUATIONS:
        ref = st_.ratios[(j, i)]
        got = float(alg.theta_dot_ratio(lk, i, j, th[i - 1], th[j - 1]))
        assert got == pytest.approx(ref, rel=1e-7, abs=1e-9)
        vi, vj = st_.v[i], st_.v[j]
        if max(abs(vi), abs(vj)) < 1e3:
            # Eq. (12)/(16)-(20) for v', then Eq. (14) back to angular rates
            vr = float(alg.vdot_ratio(lk, i, j, vi, vj))
            assert vr * (1 + vi**2) / (1 + vj**2) == pytest.approx(ref, rel=1e-6, abs=1e-8)


@given(poses(driver=1), st.floats(-20, 20), st.floats(-50, 50))
def test_accelerations_algebraic_route(pose, omega, alpha):
    """Eqs. (40), (42)-(46) with (13) and (41) against loop closure."""
    lk, _, t, mode = pose
    st_ = analyze(lk, t, 1, mode, omega, alpha)
    th = [st_.theta[i] for i in range(1, 5)]
    v = [st_.v[i] for i in range(1, 5)]
    om = [st_.omega[i] for i in range(1, 5)]
    al = [st_.alpha[i] for i in range(1, 5)]
    scale = 1 + max(abs(x) for x in al) + max(abs(x) for x in om) ** 2
    for (i, j) in alg.IO_EQUATIONS:
        wj, aj = alg.theta_ddot(lk, i, j, th[i - 1], th[j - 1], om[i - 1], al[i - 1])
        assert float(wj) == pytest.approx(om[j - 1], abs=1e-8 * scale)
        assert float(aj) == pytest.approx(al[j - 1], abs=1e-7 * scale)
        if max(abs(v[i - 1]), abs(v[j - 1])) < 100:
            vdi, vdj = alg.vdot(om[i - 1], v[i - 1]), alg.vdot(om[j - 1], v[j - 1])
            vddi = (al[i - 1] + om[i - 1] ** 2 * v[i - 1]) * (1 + v[i - 1] ** 2) / 2  # Eq. 41
            vddj = alg.vddot(lk, i, j, v[i - 1], v[j - 1], vdi, vdj, vddi)
            aj2 = float(alg.theta_ddot_from_v(vddj, v[j - 1], om[j - 1]))
            assert aj2 == pytest.approx(al[j - 1], abs=1e-5 * scale)


@given(poses())
def test_io_equations_hold(pose):
    lk, d, t, mode = pose
    v = solve(lk, t, d, mode).v
    for (i, j) in alg.IO_EQUATIONS:
        vi, vj = v[i - 1], v[j - 1]
        if max(abs(vi), abs(vj)) < 1e3:
            P, Q, R, S, T = alg.io_coefficients(lk, i, j)
            size = abs(P * vi**2 * vj**2) + abs(Q * vi**2) + abs(R * vj**2) + abs(S * vi * vj)
            assert abs(float(alg.io_residual(lk, i, j, vi, vj))) <= 1e-9 * (size + abs(T))


def test_theta1_180_is_exact():
    lk = Linkage(5, 6, 8, 2)
    st_ = analyze(lk, 180.0, omega=10.0)
    assert st_.v[1] == math.inf
    assert not st_.flags
    # theta3' is proportional to sin(theta1) (it is -a1 a4 sin(theta1) in the velocity basis),
    # so joint 3 is momentarily at rest: ratios over theta3' are infinite, all others finite.
    for (_, j), r in st_.ratios.items():
        assert math.isinf(r) if j == 3 else math.isfinite(r)
    assert abs(st_.ratios[(3, 1)]) < 1e-12
    # the ratio at 180 equals the limit from both sides (finite differences of positions)
    near = [analyze(lk, 180.0 + e).ratios[(4, 1)] for e in (-1e-6, 1e-6)]
    assert st_.ratios[(4, 1)] == pytest.approx(np.mean(near), abs=1e-6)
    # and the algebraic route in its exact (trigonometric) form agrees there
    assert float(alg.theta_dot_ratio(lk, 1, 4, 180.0, st_.theta[4])) == pytest.approx(
        st_.ratios[(4, 1)], rel=1e-12
    )


def test_grashof_classes():
    assert Linkage(2, 4, 5, 6).grashof == "crank-rocker"
    assert Linkage(5, 6, 8, 2).grashof == "drag-link"
    assert Linkage(5, 4, 2, 6).grashof == "rocker-crank"
    assert Linkage(4, 2, 5, 5).grashof == "double-rocker"
    assert Linkage(7, 13, 8, 16).grashof == "triple-rocker"
    assert Linkage(3, 7, 4, 6).grashof == "change-point"


@pytest.mark.parametrize(
    "a", [(0, 1, 1, 1), (-1, 2, 2, 2), (1, 2, 3, 6), (1, 1, 1, 3), (math.nan, 1, 1, 1),
          (math.inf, 1, 1, 1), ("x", 1, 1, 1)]
)
def test_invalid_linkages(a):
    with pytest.raises(FourbarError):
        Linkage(*a)


def test_range_of_motion_and_errors():
    lk = Linkage(7, 13, 8, 16)  # triple-rocker: theta1 limited
    (lo, hi), = lk.range_of_motion(1)
    # at the limit the far triangle is flat: |P12 - P34| = a2 + a3
    b = 7 * np.exp(1j * math.radians(hi))
    assert abs(b - 16) == pytest.approx(13 + 8, rel=1e-12)
    st_ = analyze(lk, hi)
    assert "dead-centre" in st_.flags  # the input stops here: theta1' must be 0
    assert st_.omega[1] == 1.0 and math.isinf(st_.omega[4])  # theta1' is 0 times theta4'
    assert abs(st_.ratios[(1, 4)]) < 1e-12  # the input is at rest: only rounding remains
    with pytest.raises(OutOfRangeError, match="range of motion"):
        analyze(lk, hi + 0.01)
    with pytest.raises(FourbarError):
        analyze(lk, 10.0, mode="sideways")
    with pytest.raises(FourbarError):
        analyze(lk, math.nan)
    assert Linkage(2, 4, 5, 6).range_of_motion(1) is None


def test_change_point_pose_is_flagged():
    lk = Linkage(3, 7, 4, 6)  # s + l = p + q: folds flat at theta1 = 0
    st_ = analyze(lk, 0.0)
    assert "change-point" in st_.flags
    assert all(math.isnan(r) for r in st_.ratios.values())


def test_p13_at_infinity_gives_unit_ratio():
    from fourbar.extrema import extrema

    lk = Linkage(5, 6, 8, 2)
    for e in extrema(lk)["modes"][0]["unit_ratio"]:
        st_ = analyze(lk, e["theta1"])
        assert st_.ratios[(4, 1)] == pytest.approx(1.0, abs=1e-9)


def test_sweep_matches_analyze_and_never_jumps_branch():
    lk = Linkage(5, 6, 8, 2)
    t = np.linspace(0.0, 360.0, 3601)
    for mode in ("minus", "plus"):
        sw = sweep(lk, t, mode=mode, omega=10.0)
        jumps = np.abs(np.remainder(np.diff(sw.theta[:, 3]) + 180, 360) - 180)
        assert jumps.max() < 1.0  # 0.1 deg steps of the input
        for k in (0, 450, 1800, 3000):
            st_ = analyze(lk, t[k], mode=mode, omega=10.0)
            assert np.allclose(sw.theta[k], [st_.theta[i] for i in range(1, 5)], atol=1e-9)
            assert np.allclose(sw.alpha[k], [st_.alpha[i] for i in range(1, 5)], rtol=1e-9)


def test_ratio_table_is_consistent():
    st_ = analyze(Linkage(5, 6, 8, 2), 45.0)
    for i, j in PAIRS:
        assert st_.ratios[(i, j)] * st_.ratios[(j, i)] == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize("a, driver", [((7, 13, 8, 16), 1), ((2, 7, 6, 8), 4), ((4, 2, 5, 5), 1)])
def test_range_ends_are_exact_dead_centres(a, driver):
    """At either end of a rocker's range the far triangle is flat: the driver is at a dead
    centre, the rates it drives are infinite (never huge finite numbers)."""
    lk = Linkage(*a)
    for lo, hi in lk.range_of_motion(driver):
        for end in (lo, hi):
            st_ = analyze(lk, end, driver=driver, omega=2.0)
            assert "dead-centre" in st_.flags
            for i in range(1, 5):
                if i != driver:
                    assert not math.isfinite(st_.omega[i])
                    assert math.isinf(st_.ratios[(i, driver)]) or math.isnan(
                        st_.ratios[(i, driver)])


@pytest.mark.parametrize("size", [1e-200, 1e-20, 1.0, 1e20, 1e200])
def test_angles_and_rates_do_not_depend_on_the_size(size):
    """Only the ratios of the lengths matter: Table I at any overall size; centres scale."""
    st_ = analyze(Linkage(5 * size, 6 * size, 8 * size, 2 * size), 45.0, omega=10.0)
    for i, t in TABLE1_THETA.items():
        assert st_.theta[i] == pytest.approx(t, abs=PRINTED)
    assert st_.ratios[(4, 1)] == pytest.approx(1.0657, abs=PRINTED)
    assert st_.icv["P13"][0] / size == pytest.approx(32.4571, abs=PRINTED)


def test_coincident_joints_are_a_clear_error():
    # a kite with a1 = a4 at theta1 = 0 puts P12 on P34: the coupler turns freely about it
    with pytest.raises(SingularPoseError, match="coincide"):
        analyze(Linkage(2, 5, 5, 2), 0.0)


def test_large_angles_are_reduced_before_conversion():
    a = analyze(Linkage(5, 6, 8, 2), 1e12)  # 1e12 deg = 280 deg (mod 360)
    b = analyze(Linkage(5, 6, 8, 2), 280.0)
    assert a.theta == pytest.approx(b.theta, abs=1e-9)


def test_rates_beyond_the_float_range_are_rejected():
    with pytest.raises(FourbarError, match="at most"):
        analyze(Linkage(5, 6, 8, 2), 45.0, omega=1e200)
