"""Mutation-killing tests for ``fourbar.kinematics.position`` (issue 22, helper kinC).

Kills these survivors of the seeded sample:

* ``x__points__mutmut_79`` and ``x_pose_one__mutmut_68``: the short-base threshold for driver 4
  is relative to the size squared (the docstring of SHORT_BASE); at a size of 2e7 a diagonal of
  length 1 must still be recomputed without cancellation, checked against P12 from a
  30-digit circle intersection;
* ``x__apex_one__mutmut_17``: the scalar kernel's message for two coincident joints (a kite
  with a1 = a4 at theta1 = 0, where |P12 - P34| = 0 by hand);
* ``x__points__mutmut_244``: a driving joint other than 1..4 given to the array kernel is
  named in the error;
* ``x_check_angles__mutmut_2``: ``solve``'s refusal of a non-finite or non-numeric angle names
  the parameter as ``solve``'s signature spells it.

The other survivors in the list are equivalent (see /work/wt/notes-kinC.toml).
"""

from __future__ import annotations

import inspect
import math

import mpmath as mp
import numpy as np
import pytest
from test_mutants_kinematics import sigma_of

from fourbar import FourbarError, Linkage, SingularPoseError, analyze, solve
from fourbar import kinematics as K

# a kite whose ground and output links are 1e7 times its input and coupler: size 2e7 + 2
BIG = (1.0, 1.0, 1e7, 1e7)
# theta4 = pi -+ delta puts P23 at distance 2e7 sin(delta / 2) ~ 0.5 .. 1.7 from P14
DELTAS = [0.5e-7, 0.8e-7, 1e-7, 1.3e-7, 1.7e-7]


def _p12_oracle(a, t4: float, sigma: int) -> complex:
    """P12 driven by theta4, at 30 digits: P23 = a4 + a3 e^{i theta4} (the float t4 taken
    exactly), P12 the intersection of |X| = a1 and |X - P23| = a2 on the side whose triangle
    P14 -> P12 -> P23 turns as sigma (the mode's definition, `sigma_of`)."""
    a1, a2, a3, a4 = a
    with mp.workdps(30):
        c = mp.mpf(a4) + mp.mpf(a3) * mp.expj(mp.mpf(t4))
        d = abs(c)
        x = (mp.mpf(a1) ** 2 - mp.mpf(a2) ** 2 + d * d) / (2 * d)
        h = mp.sqrt(mp.mpf(a1) ** 2 - x * x)
        cands = [complex((x + 1j * y) * c / d) for y in (h, -h)]
        c23 = complex(c)
    pick = [b for b in cands if sigma_of(a, b, c23, 4) == sigma]
    assert len(pick) == 1  # the two intersections are >= 0.9 apart: no rounding ambiguity
    return pick[0]


@pytest.mark.parametrize("sigma", [-1, 1])
def test_driver_4_short_diagonal_is_exact_at_any_size(sigma):
    """(1, 1, 1e7, 1e7) driven by theta4 within 1.7e-7 rad of 180 deg: the diagonal P14-P23
    has length 0.5..1.7, far below the size 2e7 (squared ratio < 1e-14 < SHORT_BASE), so it
    must be computed without cancellation: a4 + a3 cos(theta4) written plainly loses the
    rounding of cos (1e-16) times a3 = 1e7, 1e-9 in P23 and so in P12. With the diagonal
    recomputed, P23 is good to a few ulps and the triangle (sides 1, 1, 0.5..1.7) is well
    conditioned, so P12 matches the 30-digit circle intersection to 1e-12 (lengths ~1), in
    the array kernel and the scalar one."""
    thetas = [math.pi + sgn * dl for dl in DELTAS for sgn in (-1, 1)]
    want = [_p12_oracle(BIG, t, sigma) for t in thetas]
    bx, by, _, _ = K.joint_points(BIG, np.array(thetas), 4, sigma)
    for k, w in enumerate(want):
        assert abs(complex(bx[k], by[k]) - w) < 1e-12, (thetas[k], complex(bx[k], by[k]), w)
    for t, w in zip(thetas, want, strict=True):
        _, (pbx, pby, _, _), toggle, _ = K.pose_one(BIG, t, 4, sigma)
        assert not toggle
        assert abs(complex(pbx, pby) - w) < 1e-12, (t, complex(pbx, pby), w)


def test_the_scalar_kernel_names_two_coincident_joints():
    """The kite (2, 5, 5, 2) at theta1 = 0: P12 = (a1, 0) = (a4, 0) = P34, so the diagonal
    opposite the driver has zero length and the pose is not determined. The single-pose path
    (analyze, pose_one) says so in the words of the array kernel's error (sweep)."""
    lk = Linkage(2, 5, 5, 2)
    a = lk.unit
    assert a[0] * math.cos(0.0) == a[3]  # the two joints coincide exactly
    text = (r"two joints coincide at this driving angle \(the diagonal opposite the driver has "
            r"zero length\), so the links on it can turn freely about them: the pose is not "
            r"determined")
    with pytest.raises(SingularPoseError, match=f"^{text}$"):
        K.pose_one(a, 0.0, 1, -1)
    with pytest.raises(SingularPoseError, match=f"^{text}$"):
        analyze(lk, 0.0)
    with pytest.raises(SingularPoseError, match=f"^{text}$"):
        K.joint_points(a, np.array([0.0]), 1, -1)


@pytest.mark.parametrize("driver", [0, 5])
def test_the_kernels_name_a_bad_driver(driver):
    """The kernels take drivers 1..4 only (the docstring of solve); another number given to
    them directly is refused with a message naming it."""
    a = Linkage(5, 6, 8, 2).unit
    msg = f"^driver must be 1, 2, 3 or 4, got {driver}$"
    with pytest.raises(FourbarError, match=msg):
        K.joint_points(a, np.array([0.5, 1.0]), driver, -1)
    with pytest.raises(FourbarError, match=msg):
        K.pose_one(a, 0.5, driver, -1)


@pytest.mark.parametrize("theta, what", [
    (math.nan, r"must be finite \(got NaN or infinity\)"),
    ([10.0, math.inf], r"must be finite \(got NaN or infinity\)"),
    ("forty", r"must be a number or an array of numbers"),
])
def test_solve_names_its_bad_angle_by_its_parameter(theta, what):
    """solve's driving angle is its parameter ``theta`` (its signature): a NaN, an infinity or
    a non-number there is refused with a message that names ``theta``, as spelled."""
    assert list(inspect.signature(solve).parameters)[1] == "theta"
    with pytest.raises(FourbarError, match=f"^theta {what}$"):
        solve(Linkage(5, 6, 8, 2), theta)
