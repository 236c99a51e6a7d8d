"""Mutation-killing tests for ``fourbar.algebraic`` (issue 22).

Independent routes only: poses from a circle intersection written here (not the package's
solver), rates by central finite differences of those poses, the conversions (Eqs. 13, 14, 41)
at hand-computed points, and exact special cases (a parallelogram, whose joints turn at
+-1 times the crank). Every pairing of Eqs. (5)-(10), both assembly branches, both signs of
the crank angle and of its rates.
"""

from __future__ import annotations

import cmath
import math
import warnings

import numpy as np
import pytest

from fourbar import FourbarError, Linkage
from fourbar import algebraic as alg

PAIRS = [(1, 4), (1, 2), (1, 3), (2, 3), (2, 4), (3, 4)]
LINKS = [(5.0, 6.0, 8.0, 2.0), (7.0, 13.0, 8.0, 16.0), (2.0, 4.0, 5.0, 6.0),
         (4.0, 2.0, 5.0, 5.0)]
CRANK = [45.0, -45.0, 120.0, -150.0, 10.0, -100.0]


def angles(a, t1: float, branch: int) -> np.ndarray | None:
    """theta1..theta4 (radians) from the circle intersection: P12 = a1 e^{i t1}, P34 = a4,
    P23 at a2 from P12 and a3 from P34, on the side ``branch`` (+-1) of P12 -> P34."""
    a1, a2, a3, a4 = a
    b = a1 * cmath.exp(1j * t1)
    d = abs(a4 - b)
    x = (a2 * a2 - a3 * a3 + d * d) / (2 * d)
    h2 = a2 * a2 - x * x
    if h2 <= 1e-6 * a2 * a2:
        return None
    u = (a4 - b) / d
    c = b + x * u + branch * math.sqrt(h2) * 1j * u
    th2 = cmath.phase(c - b) - t1
    th4 = cmath.phase(c - a4)
    th3 = th4 + math.pi - t1 - th2
    return np.array([t1, th2, th3, th4])


def wrap(x):
    return (np.asarray(x) + math.pi) % (2 * math.pi) - math.pi


def rates(a, t1: float, branch: int, h: float = 2e-3):
    """theta and its first and second derivatives in theta1: central differences with one
    Richardson step (error O(h^4))."""
    th = angles(a, t1, branch)
    pts = {k: angles(a, t1 + k * h / 2, branch) for k in (-2, -1, 1, 2)}
    if th is None or any(p is None for p in pts.values()):
        return None

    def first(k):
        return wrap(pts[k] - pts[-k]) / (k * h)

    def second(k):
        return (wrap(pts[k] - th) + wrap(pts[-k] - th)) / (k * h / 2) ** 2

    return th, (4 * first(1) - first(2)) / 3, (4 * second(1) - second(2)) / 3


def cases():
    for a in LINKS:
        for t in CRANK:
            for branch in (1, -1):
                r = rates(a, math.radians(t), branch)
                if r is None:
                    continue
                th, d1, d2 = r
                # keep away from dead centres and v = tan(theta/2) blowing up
                if np.min(np.abs(d1[1:])) < 1e-3 or np.max(np.abs(d1)) > 1e3:
                    continue
                if np.max(np.abs(np.tan(th / 2))) > 50:
                    continue
                yield a, th, d1, d2


CASES = list(cases())


def test_enough_cases():
    assert len(CASES) >= 30


@pytest.mark.parametrize("pair", PAIRS)
def test_io_residual_vanishes_on_the_motion(pair):
    i, j = pair
    for a, th, _, _ in CASES:
        lk = Linkage(*a)
        vi, vj = math.tan(th[i - 1] / 2), math.tan(th[j - 1] / 2)
        P, Q, R, S, T = alg.io_coefficients(lk, i, j)
        size = abs(P * vi**2 * vj**2) + abs(Q * vi**2) + abs(R * vj**2) + abs(S * vi * vj) \
            + abs(T)
        assert abs(float(alg.io_residual(lk, i, j, vi, vj))) <= 1e-11 * size
        # and it is not zero off the motion
        assert abs(float(alg.io_residual(lk, i, j, vi + 0.1, vj))) > 1e-6 * size


@pytest.mark.parametrize("pair", PAIRS)
def test_velocity_ratios_against_finite_differences(pair):
    i, j = pair
    for a, th, d1, _ in CASES:
        lk = Linkage(*a)
        want = d1[j - 1] / d1[i - 1]
        got = float(alg.theta_dot_ratio(lk, i, j, math.degrees(th[i - 1]),
                                        math.degrees(th[j - 1])))
        assert got == pytest.approx(want, rel=1e-6, abs=1e-10)
        vi, vj = math.tan(th[i - 1] / 2), math.tan(th[j - 1] / 2)
        # v' = theta' (1 + v^2) / 2 (Eq. 13)
        vwant = want * (1 + vj * vj) / (1 + vi * vi)
        assert float(alg.vdot_ratio(lk, i, j, vi, vj)) == pytest.approx(vwant, rel=1e-6,
                                                                         abs=1e-9)


@pytest.mark.parametrize("pair", PAIRS)
@pytest.mark.parametrize(("w1", "a1"), [(3.0, -7.0), (-2.0, 5.0), (1.5, 0.0)])
def test_accelerations_against_finite_differences(pair, w1, a1):
    i, j = pair
    for a, th, d1, d2 in CASES:
        lk = Linkage(*a)
        w = d1 * w1
        acc = d2 * w1 * w1 + d1 * a1
        wj, aj = alg.theta_ddot(lk, i, j, math.degrees(th[i - 1]), math.degrees(th[j - 1]),
                                w[i - 1], acc[i - 1])
        scale = 1 + abs(acc[j - 1]) + w[j - 1] ** 2
        assert float(wj) == pytest.approx(w[j - 1], rel=1e-6, abs=1e-8)
        assert float(aj) == pytest.approx(acc[j - 1], abs=1e-5 * scale)
        # the same through v'' (Eqs. 40, 42-46 and 41)
        v = np.tan(th / 2)
        vd = w * (1 + v * v) / 2
        vdd = (acc + w * w * v) * (1 + v * v) / 2
        got = alg.vddot(lk, i, j, v[i - 1], v[j - 1], vd[i - 1], vd[j - 1], vdd[i - 1])
        assert float(got) == pytest.approx(vdd[j - 1], abs=1e-5 * scale * (1 + v[j - 1] ** 2))
        back = alg.theta_ddot_from_v(got, v[j - 1], w[j - 1])
        assert float(back) == pytest.approx(acc[j - 1], abs=1e-5 * scale)


def test_parallelogram_exact():
    # a1 = a3, a2 = a4, open branch: theta4 = theta1, theta2 = -theta1, theta3 = 180 + theta1,
    # so theta2' = theta4'... exactly: ratios -1 or +1, and accelerations follow the crank's
    lk = Linkage(2.0, 5.0, 2.0, 5.0)
    sign = {2: -1.0, 3: 1.0, 4: 1.0, 1: 1.0}
    for t in (40.0, -40.0, 130.0, -130.0):
        th = {1: t, 2: -t, 3: 180.0 + t, 4: t}
        for i, j in PAIRS:
            want = sign[j] / sign[i]
            got = float(alg.theta_dot_ratio(lk, i, j, th[i], th[j]))
            assert got == pytest.approx(want, abs=1e-12)
            wj, aj = alg.theta_ddot(lk, i, j, th[i], th[j], 2.0 * sign[i], -3.0 * sign[i])
            assert float(wj) == pytest.approx(2.0 * sign[j], abs=1e-12)
            assert float(aj) == pytest.approx(-3.0 * sign[j], abs=1e-11)


def test_conversions_by_hand():
    # Eq. (13): v' = theta' (1 + v^2) / 2; Eq. (14) its inverse; Eq. (41)
    assert float(alg.vdot(2.0, 3.0)) == 10.0
    assert float(alg.vdot(-2.0, -3.0)) == -10.0
    assert float(alg.theta_dot_from_v(10.0, 3.0)) == 2.0
    assert float(alg.theta_dot_from_v(-5.0, 0.5)) == -8.0
    # 2 * 5 / (1 + 4) - 3^2 * 2 = 2 - 18
    assert float(alg.theta_ddot_from_v(5.0, 2.0, 3.0)) == -16.0
    assert float(alg.theta_ddot_from_v(5.0, -2.0, -3.0)) == 20.0
    np.testing.assert_array_equal(alg.vdot([1.0, 2.0], [0.0, 1.0]), [0.5, 2.0])


def test_singular_division_is_silent():
    # a zero denominator gives inf/nan without a warning (errstate), never an exception
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    P, Q, R, S, _ = alg.io_coefficients(lk, 1, 4)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = alg.vdot_ratio(lk, 1, 4, 0.0, 0.0)    # gj = (P*0 + R)*0 + 0.5 S*0 = 0
        assert not np.isfinite(r)
        vdd = alg.vddot(lk, 1, 4, 0.0, 0.0, 1.0, 1.0, 0.0)
        assert not np.isfinite(vdd)
        # theta_i = theta_j = 0: fj = -a2 sin 0 - a3 cos 0 sin 0 + S sin 0 cos 0 = 0
        assert not np.isfinite(alg.theta_dot_ratio(lk, 1, 4, 0.0, 0.0))
        wj, aj = alg.theta_ddot(lk, 1, 4, 0.0, 0.0, 1.0, 0.0)
        assert not np.isfinite(wj)


def test_pair_refused_with_the_pairings():
    for i, j in [(4, 1), (1, 1), (0, 5)]:
        with pytest.raises(FourbarError) as exc:
            alg.io_coefficients(Linkage(5, 6, 8, 2), i, j)
        assert str(exc.value) == (f"pairing ({i}, {j}) must be one of [(1, 2), (1, 3), "
                                  "(1, 4), (2, 3), (2, 4), (3, 4)] (i < j)")


def test_terms_value_and_label():
    lk = Linkage(2.0, 3.0, 5.0, 7.0)
    assert alg.LinkPair(-1, 1, 3).value(lk) == -80.0
    assert alg.LinkPair(+1, 2, 4).value(lk) == 168.0
    assert alg.LinkPair(+1, 2, 4).label == "+8a2a4"
    assert alg.LinkPair(-1, 2, 4).label == "-8a2a4"
    assert alg.Zero().value(lk) == 0.0 and alg.Zero().label == "0"
    # A1 = a1 - a2 - a3 + a4 = 1, B1 = a1 - a2 + a3 + a4 = 11
    assert alg.Factors(("A1", "B1")).value(lk) == 11.0
    assert alg.Factors(("A1", "B1")).label == "A1B1"
    assert alg.Factors(("A",)).label == "A"


def test_integer_inputs_are_floats():
    # Python ints (even beyond int64) are real numbers: the same float64 results as floats,
    # no integer overflow in v^2 and no object arrays
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    big = 2**70
    for i, j in PAIRS:
        r_int = alg.io_residual(lk, i, j, 3, big)
        r_flt = alg.io_residual(lk, i, j, 3.0, float(big))
        assert r_int.dtype == np.float64 and float(r_int) == float(r_flt)
        r_int = alg.io_residual(lk, i, j, big, 2)
        assert float(r_int) == float(alg.io_residual(lk, i, j, float(big), 2.0))
        # int64-sized ints squared overflow int64, and lists of ints make integer arrays
        for vi, vj in ((2**40, 3), (3, 2**40), ([2**70, 1], [2, 2**70]), ([3, 1], [2**40, 5])):
            got = alg.io_residual(lk, i, j, vi, vj)
            want = alg.io_residual(lk, i, j, np.array(vi, float), np.array(vj, float))
            assert got.dtype == np.float64
            np.testing.assert_array_equal(got, want)
        for f in (alg.vdot_ratio, alg.theta_dot_ratio):
            a_, b_ = f(lk, i, j, 3, 2), f(lk, i, j, 3.0, 2.0)
            assert a_.dtype == np.float64 and float(a_) == float(b_)
        assert float(alg.vdot_ratio(lk, i, j, 2**40, 3)) == float(
            alg.vdot_ratio(lk, i, j, 2.0**40, 3.0))
        assert float(alg.vdot_ratio(lk, i, j, 3, 2**40)) == float(
            alg.vdot_ratio(lk, i, j, 3.0, 2.0**40))
        got = alg.theta_ddot(lk, i, j, 30, 2**70, 2, 3)
        want = alg.theta_ddot(lk, i, j, 30.0, 2.0**70, 2.0, 3.0)
        assert [x.dtype for x in got] == [np.float64, np.float64]
        np.testing.assert_array_equal(got, want)
        got = alg.theta_ddot(lk, i, j, 2**70, 30, 2**70, 2**70)
        want = alg.theta_ddot(lk, i, j, 2.0**70, 30.0, 2.0**70, 2.0**70)
        np.testing.assert_array_equal(got, want)
        got = alg.vddot(lk, i, j, 2**40, 2**40, 2**70, 2**70, 2**70)
        want = alg.vddot(lk, i, j, 2.0**40, 2.0**40, 2.0**70, 2.0**70, 2.0**70)
        assert got.dtype == np.float64
        np.testing.assert_array_equal(got, want)
        got = alg.vddot(lk, i, j, 3, 2, 2**70, 5, 7)
        np.testing.assert_array_equal(got, alg.vddot(lk, i, j, 3.0, 2.0, 2.0**70, 5.0, 7.0))
    for f, args in ((alg.vdot, ([big, 1], [3, big])), (alg.theta_dot_from_v, ([big, 2], [1, 3])),
                    (alg.theta_ddot_from_v, ([big, 2], [3, 2**40], [big, 1]))):
        got, want = f(*args), f(*(np.array(x, float) for x in args))
        assert got.dtype == np.float64, (f, args)
        np.testing.assert_array_equal(got, want)
    for f, args in ((alg.vdot, (big, big)), (alg.vdot, (3, 2**40)),
                    (alg.theta_dot_from_v, (big, 3)), (alg.theta_dot_from_v, (3, 2**40)),
                    (alg.theta_ddot_from_v, (big, 3, 2)), (alg.theta_ddot_from_v, (3, 2**40, 2)),
                    (alg.theta_ddot_from_v, (3, 2, big))):
        got, want = f(*args), f(*(float(x) for x in args))
        assert got.dtype == np.float64 and float(got) == float(want), (f, args)


def test_division_by_zero_is_silent():
    # S = 0 for the pairing (1, 3): at v3 = 0, v1 = 1 the denominator (P v1^2 + R) v3 vanishes
    # while the numerator Q v1 does not: a division by zero, silently infinite
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isinf(alg.vdot_ratio(lk, 1, 3, 1.0, 0.0))
        assert np.isinf(alg.vddot(lk, 1, 3, 1.0, 0.0, 1.0, 0.0, 0.0))
        # the trigonometric form: fj = -a2 sin tj - a3 cos ti sin tj + S sin ti cos tj = 0 at
        # tj = 0 with S = 0, while fi = -a1 sin ti != 0 at ti = 90
        assert np.isinf(alg.theta_dot_ratio(lk, 1, 3, 90.0, 0.0))
        wj, aj = alg.theta_ddot(lk, 1, 3, 90.0, 0.0, 1.0, 0.0)
        assert np.isinf(wj)


def test_big_integer_angles_and_rates_give_float_results():
    """Python ints beyond int64 as angles or rates are real numbers: read as floats they give the
    same float64 results as the floats (kept as they are, numpy makes object arrays, which
    np.radians refuses and arithmetic keeps as objects)."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    big = 2**70
    for i, j in PAIRS:
        for ti, tj in ((big, 30), (40, big), ([big, 50], [30, 20]), ([40, 50], [big, 20])):
            got = alg.theta_dot_ratio(lk, i, j, ti, tj)
            want = alg.theta_dot_ratio(lk, i, j, np.asarray(ti, float), np.asarray(tj, float))
            assert got.dtype == np.float64
            np.testing.assert_array_equal(got, want)
        for w, a in ((big, 2), (3, big), ([big, 1], 2), (3, [big, 1])):
            got = alg.theta_ddot(lk, i, j, 40.0, 30.0, w, a)
            want = alg.theta_ddot(lk, i, j, 40.0, 30.0, np.asarray(w, float), np.asarray(a, float))
            for g, x in zip(got, want, strict=True):
                assert np.asarray(g).dtype == np.float64
                np.testing.assert_array_equal(g, x)


def test_zero_over_zero_is_silent():
    """The pairing (1, 3) has S = 0: at v3 = 0, v1 = 1 the coefficient of vddot3 vanishes, and with
    no motion (vdot1 = vdot3 = vddot1 = 0) so does the rest: 0/0, a silent nan."""
    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(alg.vddot(lk, 1, 3, 1.0, 0.0, 0.0, 0.0, 0.0))
