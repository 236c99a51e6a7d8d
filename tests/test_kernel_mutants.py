"""Issue 22's kernel survivors, each killed by an independent check (both signs of the angle)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import FourbarError, Linkage, analyze, solve, sweep
from fourbar.kinematics.position import wrap360
from tests.strategies import joint_points


@pytest.mark.parametrize("t", [45.0, -45.0, 100.0, -100.0])
@pytest.mark.parametrize("mode", ["minus", "plus"])
def test_sweep_basis_against_the_loop_rows(t, mode):
    """Sweep.m (the array basis) against the null vector of the loop's rows built here from
    the joint points: theta_i'/theta_j' both ways."""
    lk = Linkage(5, 6, 8, 2)
    sw = sweep(lk, [t, t], mode=mode)
    b, c = joint_points(lk, sw.theta[0])
    r1 = np.array([-b.imag, b.imag - c.imag, c.imag])
    r2 = np.array([b.real, c.real - b.real, lk.a4 - c.real])
    n = np.cross(r1, r2)  # psi1', psi2', psi4' up to a factor
    rates = np.array([n[0], n[1] - n[0], n[2] - n[1], n[2]])
    for i in range(4):
        for j in range(4):
            if i != j:
                assert sw.ratio(i + 1, j + 1)[0] == pytest.approx(rates[i] / rates[j], rel=1e-9)


def test_collineation_axis_with_a_centre_at_infinity():
    """P12 = (0, 1), P23 = (2, 1): the coupler is parallel to the ground, P13 is at infinity,
    so the axis runs through the finite P24 along the ground line's direction."""
    lk = Linkage(1, 2, math.sqrt(2), 3)
    st_ = next(s for s in (analyze(lk, 90.0, mode=m) for m in ("minus", "plus"))
               if s.theta[2] == pytest.approx(270.0))
    assert st_.icv["P13"] is None and st_.icv["P24"] is not None
    ax = st_.collineation
    assert ax["point"] == pytest.approx(list(st_.icv["P24"]), abs=1e-9)
    assert ax["direction"] == pytest.approx([1.0, 0.0], abs=1e-9)


def test_sweep_checks_alpha_range():
    with pytest.raises(FourbarError, match="at most"):
        sweep(Linkage(5, 6, 8, 2), [45.0], alpha=1e250)
    with pytest.raises(FourbarError, match="at most"):
        sweep(Linkage(5, 6, 8, 2), [45.0], omega=1e150)


@pytest.mark.parametrize("joint", [True, False, np.True_, 0, 5, 1.5, "1"])
def test_joint_numbers_are_integers_1_to_4(joint):
    with pytest.raises(FourbarError):
        solve(Linkage(5, 6, 8, 2), 45.0, driver=joint)


def test_wrap360_never_returns_360():
    out = wrap360([-1e-20, 360.0, -360.0, 720.0 - 1e-13, 359.9])
    assert np.all((out >= 0.0) & (out < 360.0))
    assert out[0] == 0.0 and out[1] == 0.0 and out[2] == 0.0
    assert analyze(Linkage(5, 6, 8, 2), -1e-20).theta[1] == 0.0


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_every_output_against_geometry_both_signs(sign):
    """Angles by closure, rates by the instant-centre ratio of Eq. (21), both signs."""
    lk = Linkage(5, 6, 8, 2)
    st_ = analyze(lk, sign * 45.0, omega=10.0)
    b, c = joint_points(lk, [st_.theta[i] for i in range(1, 5)])
    assert abs(abs(c - lk.a4) - lk.a3) < 1e-12 * lk.scale
    x13 = st_.icv["P13"][0]
    assert st_.omega[4] / st_.omega[1] == pytest.approx((0 - x13) / (lk.a4 - x13), rel=1e-12)
    assert math.isfinite(st_.alpha[4])
