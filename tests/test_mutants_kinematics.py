"""Mutation-killing tests for the kernel ``fourbar.kinematics`` (issue 22).

Independent routes only: poses from a circle intersection written here, the assembly mode from
the far triangle's orientation (the package's definition, restated), rates by Richardson
finite differences of those poses (chain rule for each driver), the instant centres as line
intersections solved here in Cartesian form, and exact special cases (a parallelogram, an
isosceles trapezoid in its symmetric pose). Every driver, both modes, both signs of the angles
and of the rates.
"""

from __future__ import annotations

import cmath
import importlib
import math

import numpy as np
import pytest

from fourbar import FourbarError
from fourbar import kinematics as K
from fourbar.kinematics.rates import rates_from_points

LINKS = [(5.0, 6.0, 8.0, 2.0), (7.0, 13.0, 8.0, 16.0), (2.0, 4.0, 5.0, 6.0),
         (4.0, 2.0, 5.0, 5.0), (3.0, 7.0, 6.0, 8.0)]
CRANK = [45.0, -45.0, 120.0, -150.0, 10.0, -100.0, 170.0]


def points(a, t1: float, branch: int):
    """(b, c) complex joint points P12, P23 for crank angle t1, on side ``branch`` of P12->P34."""
    a1, a2, a3, a4 = a
    b = a1 * cmath.exp(1j * t1)
    d = abs(a4 - b)
    x = (a2 * a2 - a3 * a3 + d * d) / (2 * d)
    h2 = a2 * a2 - x * x
    if h2 <= 1e-6 * a2 * a2:
        return None
    u = (a4 - b) / d
    return b, b + x * u + branch * math.sqrt(h2) * 1j * u


def angles_of(a, b, c) -> np.ndarray:
    t1 = cmath.phase(b)
    th2 = cmath.phase(c - b) - t1
    th4 = cmath.phase(c - a[3])
    return np.mod(np.array([t1, th2, th4 + math.pi - t1 - th2, th4]), 2 * math.pi)


def sigma_of(a, b, c, driver: int) -> int:
    """The mode: the orientation of the triangle of the three joints other than the driver's
    ground pivot (P14 for drivers 1, 2; P34 for 3, 4 ... restated: the joint skipped is
    P14, P12, P23, P34 for drivers 1..4), negative for "minus"."""
    pts = [0j, b, c, complex(a[3], 0)]
    far = [p for k, p in enumerate(pts) if k != driver - 1]
    u, w = far[1] - far[0], far[2] - far[1]
    return -1 if u.real * w.imag - u.imag * w.real < 0 else 1


def wrap(x):
    return (np.asarray(x) + math.pi) % (2 * math.pi) - math.pi


def derivs(a, t1, branch):
    """theta(theta1) and its first three derivatives: central differences with one Richardson
    step each, at steps suited to each order (rounding grows as h^-n)."""
    f0 = angles_of(a, *points(a, t1, branch))

    def at(x):
        return wrap(angles_of(a, *points(a, t1 + x, branch)) - f0)

    def d1(h):
        return (at(h) - at(-h)) / (2 * h)

    def d2(h):
        return (at(h) + at(-h)) / (h * h)

    def d3(h):
        return (at(2 * h) - 2 * at(h) + 2 * at(-h) - at(-2 * h)) / (2 * h**3)

    def rich(d, h):
        return (4 * d(h / 2) - d(h)) / 3

    g3, g3_half = rich(d3, 2e-2), rich(d3, 1e-2)
    # the third derivative only where two step sizes agree (none near a toggle)
    smooth = np.max(np.abs(g3 - g3_half)) <= 1e-7 * (1 + np.max(np.abs(g3)))
    return f0, rich(d1, 2e-4), rich(d2, 2e-3), g3_half if smooth else g3 * np.nan


def cases():
    for a in LINKS:
        for t in CRANK:
            for branch in (1, -1):
                t1 = math.radians(t)
                if any(points(a, t1 + k * 1e-2, branch) is None for k in (-4, 4)):
                    continue
                b, c = points(a, t1, branch)
                f = derivs(a, t1, branch)
                if np.min(np.abs(f[1][1:])) < 1e-2 or np.max(np.abs(f[1])) > 50:
                    continue  # dead centres and near-toggles: handled by their own tests
                yield a, b, c, f


CASES = list(cases())


def test_enough_cases():
    assert len(CASES) >= 40


def driven(f, d: int, wd: float, ad: float, jd: float = 0.0):
    """Joint rates, accelerations and jerks when joint d turns at wd, ad, jd (chain rule on
    theta(theta1): theta_d' = f_d' w1, theta_d'' = f_d'' w1^2 + f_d' a1, ...)."""
    _, g1, g2, g3 = f[:4]
    w1 = wd / g1[d - 1]
    a1 = (ad - g2[d - 1] * w1**2) / g1[d - 1]
    j1 = (jd - g3[d - 1] * w1**3 - 3 * g2[d - 1] * w1 * a1) / g1[d - 1]
    return g1 * w1, g2 * w1**2 + g1 * a1, g3 * w1**3 + 3 * g2 * w1 * a1 + g1 * j1


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_angles_and_points_every_driver_and_mode(driver):
    for a, b, c, f in CASES:
        th = f[0]
        sigma = sigma_of(a, b, c, driver)
        got = K.angles(a, np.array([th[driver - 1]]), driver, sigma)[0]
        assert np.max(np.abs(wrap(got - th))) < 1e-9
        assert np.all((got >= 0) & (got < 2 * math.pi))
        bx, by, cx, cy = K.joint_points(a, np.array([th[driver - 1]]), driver, sigma)
        assert abs(complex(bx[0], by[0]) - b) < 1e-9 * sum(a)
        assert abs(complex(cx[0], cy[0]) - c) < 1e-9 * sum(a)
        one, pts, _, _ = K.pose_one(a, float(th[driver - 1]), driver, sigma)
        assert np.max(np.abs(wrap(np.array(one) - th))) < 1e-9
        assert abs(complex(pts[0], pts[1]) - b) < 1e-9 * sum(a)
        assert abs(complex(pts[2], pts[3]) - c) < 1e-9 * sum(a)
        # the other mode is the other pose (the mirror of the far triangle)
        other = K.angles(a, np.array([th[driver - 1]]), driver, -sigma)[0]
        assert np.max(np.abs(wrap(other - th))) > 1e-6


def test_points_from_angles():
    for a, b, c, f in CASES:
        for th in (f[0], list(map(float, f[0]))):
            bx, by, cx, cy = K.points_from_angles(a, th)
            assert abs(complex(float(bx), float(by)) - b) < 1e-12 * sum(a)
            assert abs(complex(float(cx), float(cy)) - c) < 1e-12 * sum(a)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
@pytest.mark.parametrize(("wd", "ad"), [(3.0, -7.0), (-2.0, 5.0), (1.5, 0.0)])
def test_rates_against_finite_differences(driver, wd, ad):
    for a, b, c, f in CASES:
        w, acc, _ = driven(f, driver, wd, ad)
        th = f[0][None, :]
        om, al, m = K.rates(a, th, driver, wd, ad)
        scale_w = 1 + np.max(np.abs(w))
        scale_a = 1 + np.max(np.abs(acc)) + scale_w**2
        assert np.allclose(om[0], w, rtol=0, atol=1e-7 * scale_w)
        assert np.allclose(al[0], acc, rtol=0, atol=1e-6 * scale_a)
        assert om[0, driver - 1] == pytest.approx(wd, rel=1e-12)
        assert al[0, driver - 1] == pytest.approx(ad, rel=1e-9, abs=1e-9 * scale_a)
        # the basis: theta_i' / theta_j' = m_i / m_j
        assert np.allclose(m[0] / m[0, driver - 1], w / wd, atol=1e-7 * scale_w)
        om2, al2, m2 = rates_from_points(a, np.array([b.real]), np.array([b.imag]),
                                         np.array([c.real]), np.array([c.imag]), driver, wd, ad)
        assert np.allclose(om2[0], w, rtol=0, atol=1e-7 * scale_w)
        assert np.allclose(al2[0], acc, rtol=0, atol=1e-6 * scale_a)
        assert np.allclose(m2[0] / m2[0, driver - 1], w / wd, atol=1e-7 * scale_w)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_derivatives_three_orders(driver):
    for a, b, c, f in CASES:
        wd, ad, jd = -2.5, 4.0, 30.0
        w, acc, jerk = driven(f, driver, wd, ad, jd)
        pts = (b.real, b.imag, c.real, c.imag)
        m = K.basis_one(a, list(f[0]))
        out = K.derivatives(a, pts, m, driver, (wd, ad, jd))
        assert len(out) == 3
        scale_w = 1 + np.max(np.abs(w))
        scale_a = 1 + np.max(np.abs(acc)) + scale_w**2
        scale_j = 1 + np.max(np.abs(np.nan_to_num(jerk))) + scale_w**3 + scale_a * scale_w
        assert np.allclose(out[0], w, rtol=0, atol=1e-7 * scale_w)
        assert np.allclose(out[1], acc, rtol=0, atol=1e-6 * scale_a)
        if np.all(np.isfinite(jerk)):
            assert np.allclose(out[2], jerk, rtol=0, atol=1e-6 * scale_j)
        assert out[0][driver - 1] == wd and out[1][driver - 1] == ad
        assert out[2][driver - 1] == jd
        assert len(K.derivatives(a, pts, m, driver, (wd,))) == 1
        two = K.derivatives(a, pts, m, driver, (wd, ad))
        assert len(two) == 2 and two[1] == out[1]
        # a fourth order exists and is finite
        four = K.derivatives(a, pts, m, driver, (wd, ad, jd, 0.0))
        assert len(four) == 4 and all(math.isfinite(x) for x in four[3])


def test_basis_is_the_cross_product_of_the_rows():
    # n = r1 x r2 with r1 = (-by, by - cy, cy), r2 = (bx, cx - bx, a4 - cx) (the rows of the
    # velocity loop closure), m = (n1, n2 - n1, n3 - n2, n3): the sine form must agree
    for a, b, c, f in CASES:
        r1 = np.array([-b.imag, b.imag - c.imag, c.imag])
        r2 = np.array([b.real, c.real - b.real, a[3] - c.real])
        n = np.cross(r1, r2)
        want = np.array([n[0], n[1] - n[0], n[2] - n[1], n[2]])
        scale = sum(a) ** 2
        assert np.allclose(K.basis(a, f[0][None, :])[0], want, atol=1e-12 * scale)
        assert np.allclose(K.basis_one(a, list(f[0])), want, atol=1e-12 * scale)


def meet(p, u, q, w):
    """Intersection of the lines p + s u and q + t w (complex numbers), or None if parallel."""
    den = u.real * w.imag - u.imag * w.real
    if abs(den) < 1e-14 * abs(u) * abs(w):
        return None
    s = ((q - p).real * w.imag - (q - p).imag * w.real) / den
    return p + s * u


def test_instant_centres_as_line_intersections():
    for a, b, c, f in CASES:
        a4 = complex(a[3], 0)
        p13 = meet(b, c - b, 0j, 1 + 0j)      # coupler line meets the ground line
        p24 = meet(0j, b, a4, c - a4)         # input line meets the output line
        arr = K.icv_homogeneous(a, f[0][None, :])
        one = K.icv_one(a, (b.real, b.imag, c.real, c.imag))
        want = {"P12": b, "P13": p13, "P14": 0j, "P23": c, "P24": p24, "P34": a4}
        assert set(arr) == set(one) == set(K.ICV_NAMES)
        for name, z in want.items():
            for X, Y, W in (arr[name][0], one[name]):
                if z is None:
                    assert W == 0.0
                else:
                    assert complex(X / W, Y / W) == pytest.approx(z, abs=1e-9 * (1 + abs(z)))


def test_ratios_from_centres_against_finite_differences():
    for a, _b, _c, f in CASES:
        g1 = f[1]
        r = K.ratios_from_centres(a, f[0][None, :])
        want = {(4, 1): g1[3] / g1[0], (1, 2): g1[0] / g1[1], (3, 2): g1[2] / g1[1],
                (4, 3): g1[3] / g1[2]}
        assert set(r) == set(want)
        for k, v in want.items():
            assert float(r[k][0]) == pytest.approx(v, rel=1e-7, abs=1e-9)


def oriented(z: complex) -> complex:
    """A unit direction with positive x (positive y when vertical)."""
    if z.real < 0 or (z.real == 0 and z.imag < 0):
        z = -z
    return z / abs(z)


def test_kennedy_distances_by_hand():
    for a, b, c, f in CASES:
        a4 = complex(a[3], 0)
        p13, p24 = meet(b, c - b, 0j, 1 + 0j), meet(0j, b, a4, c - a4)
        pts = {"P12": b, "P13": p13, "P14": 0j, "P23": c, "P24": p24, "P34": a4}
        got = K.kennedy_distances(a, f[0])
        assert set(got) == set(K.KENNEDY_LINES)
        for name, (names, _) in K.KENNEDY_LINES.items():
            u = oriented(pts[names[2]] - pts[names[1]])
            d = got[name]
            assert len(d) == 6
            for x in names:
                for y in names:
                    if x == y:
                        continue
                    if pts[x] is None or pts[y] is None:
                        assert d[x + y] is None
                        continue
                    want = ((pts[y] - pts[x]) * u.conjugate()).real
                    assert d[x + y] == pytest.approx(want, abs=1e-8 * (1 + abs(want)))
                    # and the one home of d_XY agrees
                    hx = (pts[x].real, pts[x].imag, 1.0)
                    hy = (pts[y].real, pts[y].imag, 1.0)
                    assert K.signed_distance(hx, hy, (u.real, u.imag)) == pytest.approx(
                        want, abs=1e-8 * (1 + abs(want)))


def test_line_direction_orientation():
    P = np.array
    # a line going left-down is flipped to right-up; a vertical one points up
    np.testing.assert_allclose(K.line_direction(P([3.0, 4.0, 1.0]), P([0.0, 0.0, 1.0])),
                               [0.6, 0.8], atol=1e-15)
    np.testing.assert_allclose(K.line_direction(P([0.0, 0.0, 1.0]), P([3.0, -4.0, 1.0])),
                               [0.6, -0.8], atol=1e-15)
    np.testing.assert_allclose(K.line_direction(P([2.0, 5.0, 1.0]), P([2.0, 1.0, 1.0])),
                               [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(K.line_direction(P([2.0, 1.0, 1.0]), P([2.0, 5.0, 1.0])),
                               [0.0, 1.0], atol=1e-15)


def test_collineation_axis_generic():
    for a, b, c, f in CASES:
        a4 = complex(a[3], 0)
        p13, p24 = meet(b, c - b, 0j, 1 + 0j), meet(0j, b, a4, c - a4)
        ax = K.collineation_axis(a, f[0])
        if p13 is None or p24 is None:
            continue
        u = oriented(p24 - p13)
        assert ax["point"] == pytest.approx([p13.real, p13.imag], abs=1e-8 * (1 + abs(p13)))
        assert ax["direction"] == pytest.approx([u.real, u.imag], abs=1e-8)


def test_trapezoid_centre_at_infinity_and_axis():
    # a1 = a3 = 5, a2 = 4, a4 = 10: at theta1 = atan2(4, 3) the pose is symmetric, P12 = (3, 4),
    # P23 = (7, 4): the coupler is parallel to the ground (P13 at infinity along x) and P24 is
    # on the axis of symmetry, x = 5, where y = 4 * 5 / 3
    a = (5.0, 4.0, 5.0, 10.0)
    t1 = math.atan2(4.0, 3.0)
    th = K.angles(a, np.array([t1]), 1, -1)[0]
    bx, by, cx, cy = K.points_from_angles(a, th)
    if abs(complex(cx, cy) - (7 + 4j)) > 1e-9:
        th = K.angles(a, np.array([t1]), 1, 1)[0]
    c = K.icv_homogeneous(a, th[None, :])
    assert c["P13"][0, 2] == 0.0
    X, Y, W = c["P24"][0]
    assert (X / W, Y / W) == pytest.approx((5.0, 20.0 / 3.0), abs=1e-12)
    one = K.icv_one(a, K.points_from_angles(a, list(map(float, th))))
    assert one["P13"][2] == 0.0
    ax = K.collineation_axis(a, th)
    assert ax["point"] == pytest.approx([5.0, 20.0 / 3.0], abs=1e-12)
    assert ax["direction"] == pytest.approx([1.0, 0.0], abs=1e-12)
    # distances on the line through P13 are unknown (None), the others are finite
    d = K.kennedy_distances(a, th)
    assert d["P13-P14-P34"]["P13P14"] is None and d["P13-P14-P34"]["P14P34"] == 10.0
    assert d["P13-P12-P23"]["P12P23"] == pytest.approx(4.0, abs=1e-12)
    # the ratio theta4'/theta1' with P13 at infinity: the far centre gives 1 (a1 = a3 move
    # together in this pose by symmetry: theta4' = theta1'... mirrored: see finite differences)
    r = K.ratios_from_centres(a, th[None, :])
    assert float(r[(4, 1)][0]) == pytest.approx(1.0, abs=1e-9)


def test_parallelogram_both_centres_at_infinity():
    a = (2.0, 5.0, 2.0, 5.0)
    for t in (40.0, -40.0, 130.0):
        t1 = math.radians(t)
        for sigma in (-1, 1):
            th = K.angles(a, np.array([t1]), 1, sigma)[0]
            if abs(wrap(th[3] - t1)) > 1e-9:
                continue  # the crossed (anti-parallelogram) branch
            c = K.icv_homogeneous(a, th[None, :])
            assert c["P13"][0, 2] == 0.0 and c["P24"][0, 2] == 0.0
            assert K.collineation_axis(a, th) is None
            om, al, _ = K.rates(a, th[None, :], 1, 2.0, -3.0)
            np.testing.assert_allclose(om[0], [2.0, -2.0, 2.0, 2.0], atol=1e-12)
            np.testing.assert_allclose(al[0], [-3.0, 3.0, -3.0, -3.0], atol=1e-11)


def test_dead_centre_gives_non_finite_rates():
    # driver 4 of (5, 6, 8, 2) can not pass theta1 = 0 and 180... use the input's dead
    # centre of the crank-rocker (2, 4, 5, 6): output rocker at its limit means theta4' = 0,
    # so driving joint 4 there divides by m_4 = 0
    a = (2.0, 4.0, 5.0, 6.0)
    # extended dead centre: P23 at distance a1 + a2 = 6 from P14 and a3 from P34
    x = (36.0 - 25.0 + 36.0) / 12.0
    c = complex(x, -math.sqrt(36.0 - x * x))
    b = c * 2.0 / 6.0
    th = angles_of(a, b, c)
    m = K.basis_one(a, list(th))
    assert abs(m[3]) < 1e-12  # theta4' = 0: the rocker at its limit
    om, al, _ = K.rates(a, th[None, :], 4, 1.0, 0.0)
    assert np.max(np.abs(om)) > 1e8  # 1 / m_4: the driver can not move the chain here


def test_small_helpers():
    np.testing.assert_array_equal(K.wrap360([0.0, 360.0, -90.0, 720.5, -1e-20, 359.5]),
                                  [0.0, 0.0, 270.0, 0.5, 0.0, 359.5])
    assert K.wrap360(np.array([10.0, 20.0])).tolist() == [10.0, 20.0]
    assert K.half_angle([0.0, 90.0, 180.0, 270.0, -90.0, 540.0]).tolist() == \
        [0.0, 1.0, math.inf, -1.0, -1.0, math.inf]
    assert K.half_angle([60.0])[0] == pytest.approx(math.tan(math.pi / 6), rel=1e-15)
    for m in ("minus", "-", "-1", -1, " Minus "):
        assert K.mode_sign(m) == -1
    for m in ("plus", "+", "+1", "1", 1, "PLUS"):
        assert K.mode_sign(m) == 1
    for bad in (True, 0, 2, "x", None):
        with pytest.raises(FourbarError) as exc:
            K.mode_sign(bad)
        assert str(exc.value) == f"unknown assembly mode {bad!r}: use 'minus' or 'plus'"
    assert K.mode_name(-1) == "minus" and K.mode_name(1) == "plus" and K.mode_name(0) == "plus"
    assert K.MODES == ("minus", "plus")


def test_triangle_excess_flat_and_open():
    # sides 3, 4, 5: f1 = (3 + 4)^2 - 25 = 24, f2 = 25 - 1 = 24, not flat, closes
    f1, f2, flat, out = K.triangle_excess(25.0, 3.0, 4.0, 12.0)
    assert (f1, f2, bool(flat), bool(out)) == (24.0, 24.0, False, False)
    # sides 7, 3, 4: flat (3 + 4 = 7) both ways of being flat
    assert bool(K.triangle_excess(49.0, 3.0, 4.0, 14.0)[2])
    assert bool(K.triangle_excess(1.0, 3.0, 4.0, 8.0)[2])
    # sides 8, 3, 4 cannot close; sides 0.5, 3, 4 cannot close either
    assert bool(K.triangle_excess(64.0, 3.0, 4.0, 15.0)[3])
    assert bool(K.triangle_excess(0.25, 3.0, 4.0, 7.5)[3])
    # just open by more than the tolerance, either way
    assert not bool(K.triangle_excess(49.0 - 1e-9, 3.0, 4.0, 14.0)[3])
    assert bool(K.triangle_excess(49.0 + 1e-9, 3.0, 4.0, 14.0)[3])
    # a kite's tall triangle on a short base is not flat: base 1e-6, sides 1, 1
    _, _, flat, out = K.triangle_excess(1e-12, 1.0, 1.0, 2.0)
    assert not bool(flat) and not bool(out)
    # just inside the tolerance is flat, just outside is not (scale 1: tol = 64 ulp)
    tol = K.FLAT_TOL
    d = 7.0 - 0.5 * tol
    assert bool(K.triangle_excess(d * d, 3.0, 4.0, 1.0)[2])
    d = 7.0 - 4 * tol
    assert not bool(K.triangle_excess(d * d, 3.0, 4.0, 1.0)[2])


def test_half_angle_of_any_real_number():
    # ints beyond int64 and int arrays are real angles too: the same values as floats
    assert K.half_angle([2**70]).tolist() == K.half_angle([float(2**70)]).tolist()
    assert K.half_angle([90, 180, -90]).tolist() == [1.0, math.inf, -1.0]


def test_loop_residual_by_hand():
    from fourbar import Linkage
    from fourbar.kinematics.circuits import loop_residual

    for a, _b, _c, f in CASES[:12]:
        th = np.degrees(f[0])
        assert float(loop_residual(Linkage(*a), th)) < 1e-12 * sum(a)
        # turning the coupler by delta moves P23 by 2 a2 sin(delta/2) and breaks the angle sum
        # by delta: the residual is their sum (the second in length units, times a3)
        for delta in (1.0, -2.0):
            bad = th.copy()
            bad[1] += delta
            d = math.radians(delta)
            want = 2 * a[1] * abs(math.sin(d / 2)) + a[2] * abs(d)
            assert float(loop_residual(Linkage(*a), bad)) == pytest.approx(want, rel=1e-9)
        # theta3 alone only breaks the angle sum
        bad = th.copy()
        bad[2] += 3.0
        assert float(loop_residual(Linkage(*a), bad)) == pytest.approx(
            a[2] * math.radians(3.0), rel=1e-9)


def test_sweep_with_array_rates():
    from fourbar import Linkage, analyze, sweep
    from fourbar.kinematics.state import _MAX_ACC, MAX_RATE

    lk = Linkage(5.0, 6.0, 8.0, 2.0)
    t = np.linspace(-170.0, 170.0, 40)
    w = np.linspace(-5.0, 5.0, 40)
    al = np.linspace(3.0, -3.0, 40)
    for omega, alpha in ((w, al), (w, 2.0), (np.array(2.5), al), (np.array(-1.5), np.array(4.0)),
                         (w[:5].tolist(), al[:5].tolist())):
        n = len(omega) if np.ndim(omega) else (len(alpha) if np.ndim(alpha) else 40)
        sw = sweep(lk, t[:n], 1, "plus", omega, alpha)
        ob = np.broadcast_to(np.asarray(omega, float), (n,))
        ab = np.broadcast_to(np.asarray(alpha, float), (n,))
        for k in range(n):
            st = analyze(lk, float(t[k]), 1, "plus", float(ob[k]), float(ab[k]))
            np.testing.assert_allclose(sw.omega[k], [st.omega[i] for i in range(1, 5)],
                                       rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(sw.alpha[k], [st.alpha[i] for i in range(1, 5)],
                                       rtol=1e-9, atol=1e-9)
    msg = f"|omega| must be at most {MAX_RATE:g} and |alpha| {_MAX_ACC:g}"
    for omega, alpha in ((np.array([1.0, 2 * MAX_RATE]), 0.0),
                         (np.array([1.0, 2.0]), np.array([0.0, -2 * _MAX_ACC]))):
        with pytest.raises(FourbarError) as exc:
            sweep(lk, [10.0, 20.0], 1, "minus", omega, alpha)
        assert str(exc.value) == msg
    # at the limits themselves: accepted
    sweep(lk, [10.0, 20.0], 1, "minus", np.array([MAX_RATE, -MAX_RATE]),
          np.array([_MAX_ACC, 0.0]))


# --- survivors of the 100-mutant sample (seed 22, 2026-12-15) -----------------------------------


def _closure(a, theta_deg) -> float:
    """Largest angle gap (degrees) between ``theta_deg`` and the nearer of the two poses of the
    mpmath loop-closure oracle at the same input angle."""
    from fourbar.paper import geometry

    p = geometry.pose(tuple(a), float(theta_deg[0]), "minus")
    q = geometry.pose(tuple(a), float(theta_deg[0]), "plus")
    # the oracle's two poses at this input: the residual to the nearer one
    def gap(r):
        return max(abs((float(theta_deg[i]) - math.degrees(float(r.theta[i])) + 180) % 360
                       - 180) for i in range(4))
    return min(gap(r) for r in (p, q) if r is not None)


def test_line_coordinate_of_arrays_is_that_of_each_point():
    p = np.array([[2.0, 3.0, 1.0], [4.0, -6.0, 2.0]])
    u = np.array([[0.6, 0.8], [0.0, 1.0]])
    got = K.centres.line_coordinate(p, u)
    assert got.tolist() == [2.0 * 0.6 + 3.0 * 0.8, -3.0]
    assert K.centres.line_coordinate((4.0, -6.0, 2.0), (0.0, 1.0)) == -3.0


def test_collineation_axis_of_coincident_or_unit_apart_centres():
    a = (5.0, 6.0, 8.0, 2.0)
    same = {"P13": (1.0, 2.0, 1.0), "P24": (2.0, 4.0, 2.0)}  # the same point
    assert K.centres.collineation_axis(a, None, c=same) is None
    apart = {"P13": (0.0, 0.0, 1.0), "P24": (-1.0, 0.0, 1.0)}  # one unit apart
    assert K.centres.collineation_axis(a, None, c=apart) == {"point": [0.0, 0.0],
                                                              "direction": [1.0, 0.0]}


def test_analyze_refuses_true_as_the_driving_joint():
    from fourbar import Linkage, analyze

    with pytest.raises(FourbarError, match="joint must be 1, 2, 3 or 4, got True"):
        analyze(Linkage(5, 6, 8, 2), 45.0, driver=True)
    assert analyze(Linkage(5, 6, 8, 2), 45.0, driver=np.int64(1)).theta[1] == 45.0


def test_sweep_names_the_bad_array_alpha():
    from fourbar import Linkage, sweep

    with pytest.raises(FourbarError, match=r"^alpha must be finite"):
        sweep(Linkage(5, 6, 8, 2), [10.0, 20.0], omega=[1.0, 1.0], alpha=[1.0, math.nan])


def test_sweep_through_a_kites_fold_names_the_index():
    from fourbar import Linkage, SingularPoseError, sweep

    with pytest.raises(SingularPoseError, match=r"^theta1 = 0 \(index 1\): two joints coincide"):
        sweep(Linkage(2, 5, 5, 2), [10.0, 0.0, -10.0])


def test_solve_out_of_range_gives_the_range():
    from fourbar import Linkage, OutOfRangeError, solve

    # a1 = 8 turns while B stays within a2 + a3 = 9 of P34 = (2, 0): |B - P34|^2 = 68 - 32 cos t
    lim = math.degrees(math.acos((68 - 81) / 32))
    with pytest.raises(OutOfRangeError) as err:
        solve(Linkage(8, 3, 6, 2), 150.0)
    lo, hi = -lim, lim
    assert f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}]" in str(err.value)


@pytest.mark.parametrize("a, driver, angles", [
    ((2.0, 5.0, 5.0, 2.0), 1, [0.001, 0.01, -0.01]),     # B next to P34: a short diagonal
    # C next to P14: a4 + a3 cos(theta4) written plainly loses all but 6 digits at 1e-6 deg
    # from 180 (C's base direction then wrong by 1e-7 deg); both kernels write it without
    # cancellation (_p_plus_qc) and agree to rounding
    ((5.0, 5.0, 2.0, 2.0), 4, [179.999, 179.99, 180.01, 179.9999, 179.999999, 180.000001]),
])
def test_sweep_near_a_short_diagonal_matches_the_oracle(a, driver, angles):
    """The array kernel's short-diagonal branches: the same angles as the scalar kernel (to
    1e-11 deg: both avoid the cancellation), and for driver 1 the mpmath loop-closure oracle's."""
    from fourbar import Linkage, analyze, sweep

    lk = Linkage(*a)
    # more angles than a small sweep (which solves each pose alone): the array kernel
    angles = [angles[k % len(angles)] for k in range(K.state.SMALL_SWEEP + 3)]
    got = sweep(lk, angles, driver=driver).theta
    for row, t in zip(got, angles, strict=True):
        one = analyze(lk, t, driver=driver)
        assert [((row[i - 1] - one.theta[i] + 180) % 360 - 180) for i in range(1, 5)] == (
            pytest.approx([0.0] * 4, abs=1e-11))
        if driver == 1:
            assert _closure(a, row) < 1e-9


@pytest.mark.parametrize("theta1", [90.0, 89.9999, 270.0, -90.0])
def test_a_parallelogram_has_p24_at_infinity(theta1):
    """a1 = a3, a2 = a4 in its parallelogram branch: links 1 and 3 stay parallel, so P24 (their
    lines' crossing) is at infinity (W = 0), even where they are vertical."""
    from fourbar import Linkage, analyze

    lk = Linkage(2.0, 5.0, 2.0, 5.0)
    for mode in ("minus", "plus"):
        st = analyze(lk, theta1, mode=mode)
        th = [math.radians(st.theta[i]) for i in range(1, 5)]
        c = K.centres.icv_homogeneous(lk.unit, np.array(th))
        d1 = (math.cos(th[0]), math.sin(th[0]))
        d3 = (math.cos(th[0] + th[1] + th[2]), math.sin(th[0] + th[1] + th[2]))
        if abs(d1[0] * d3[1] - d1[1] * d3[0]) < 1e-9:  # the parallelogram branch
            assert float(c["P24"][2]) == 0.0, (theta1, mode)


@pytest.mark.parametrize("s", [0.25, 0.5, 0.9])
def test_a_triangle_is_flat_when_its_sides_exceed_the_distance_by_at_most_the_tolerance(s):
    """Sides r1 + r2 = s, distance d: flat when s - d <= tol (FLAT_TOL x scale), i.e. when
    s^2 - d^2 <= tol (2 s - tol); not flat at twice the tolerance."""
    tol = K.position.FLAT_TOL
    for gap, flat in ((tol / 2, True), (2 * tol, False)):
        d = s - gap
        got = K.position._excess_one(d * d, s / 2, s / 2, 1.0)
        assert got[2] is flat and got[3] is False, (s, gap)


_LIMITS = importlib.import_module("fourbar.kinematics.limits")  # the module, not its function


@pytest.mark.parametrize("a, lo, hi, crossings, circuits", [
    # a rocker input about 0: |P12 - P34|^2 = 68 - 32 cos t may not pass (a2 + a3)^2 = 81
    # (non-Grashof, 2 + 8 > 3 + 6: one circuit)
    ((8.0, 3.0, 6.0, 2.0), -math.degrees(math.acos(-13 / 32)), math.degrees(math.acos(-13 / 32)),
     (), 1),
    # a rocker input about 180 deg: 52 - 48 cos t may not fall below (a2 - a3)^2 = 16; at 180
    # deg |P12 - P34| = a1 + a4 = 10 = a2 + a3, flat: a change point (3 + 7 = 4 + 6)
    ((4.0, 7.0, 3.0, 6.0), math.degrees(math.acos(0.75)), 360 - math.degrees(math.acos(0.75)),
     (180.0,), 2),
])
def test_limits_give_the_interval_the_triangle_inequality_allows(a, lo, hi, crossings,
                                                                 circuits):
    from fourbar import Linkage

    lim = _LIMITS.limits(Linkage(*a))
    assert len(lim.intervals) == 1 and lim.intervals[0] == pytest.approx((lo, hi), abs=1e-9)
    assert lim.circuits == circuits and lim.crossings == pytest.approx(crossings)
    assert sorted(lim.positions) == pytest.approx(sorted(((lo + 180) % 360 - 180,
                                                          (hi + 180) % 360 - 180)), abs=1e-9)


def test_a_root_w_within_1e_10_of_zero_is_a_crossing_at_zero_on_both_sides():
    # c4 = 0: one root w = -c0 / c2 (and a crossing at 180 deg, a double root at infinity)
    for c0 in (1e-10, -1e-10):
        assert _LIMITS._roots(0.0, 1.0, c0, 1e-12) == ([], [0.0, 180.0]), c0
    assert _LIMITS._roots(0.0, 1.0, 2e-10, 1e-12) == ([], [180.0])  # w < 0: no pose


@pytest.mark.parametrize("a", [(5.0, 6.0, 8.0, 2.0), (4.0, 7.0, 3.0, 6.0), (2.0, 7.0, 6.0, 8.0)])
def test_cos_transmission_is_the_cosine_of_the_joint_angle_form(a):
    from fourbar import Linkage, analyze

    lk = Linkage(*a)
    for t in (45.0, 100.0, 200.0, -60.0):
        try:
            st = analyze(lk, t)
        except FourbarError:
            continue
        mu = abs((st.theta[3] % 360.0) - 180.0)
        got = K.transmission.cos_transmission(a, math.radians(t))
        assert got == pytest.approx(math.cos(math.radians(mu)), abs=1e-12), (a, t)


@pytest.mark.parametrize("gap, parallel", [(1e-14, True), (-1e-14, True), (1e-9, False)])
def test_p24_is_at_infinity_when_links_1_and_3_are_parallel_within_the_tolerance(gap, parallel):
    """Near-vertical links 1 (P14 -> P12) and 3 (P34 -> P23) at an angle of about gap / 0.2 rad:
    their crossing P24 is at infinity (W = 0) when the sine of that angle is at most
    PARALLEL_TOL, whatever the links' direction."""
    a4 = 0.4
    pts = (0.0, 0.3, a4 + gap, 0.2)  # P12 = (0, 0.3), P23 = (a4 + gap, 0.2)
    a = (0.3, math.hypot(a4 + gap, -0.1), math.hypot(gap, 0.2), a4)
    sin = abs(0.3 * gap) / (0.3 * math.hypot(gap, 0.2))
    assert (sin <= K.centres.PARALLEL_TOL) is parallel
    w = K.centres.icv_one(a, pts)["P24"][2]
    assert (w == 0.0) is parallel


def test_p_plus_q_cos_of_arrays_is_that_of_each_angle():
    th = np.radians([0.0, 1e-3, 90.0, 179.999, 180.0, -60.0])
    c, s = np.cos(th), np.sin(th)
    got = K.position._p_plus_qc(0.3, -0.3, c, s)
    for k in range(len(th)):
        assert got[k] == K.position._p_plus_qc(0.3, -0.3, float(c[k]), float(s[k]))
        # 0.3 (1 - cos t) = 0.6 sin^2(t / 2), without the cancellation near t = 0
        assert got[k] == pytest.approx(0.6 * math.sin(th[k] / 2) ** 2, rel=1e-12, abs=1e-300)


# --- survivors of the seeded sample, helper kin (2026-12-24) ------------------------------------


def test_pose_one_out_of_range_says_the_chain_cannot_close():
    """(8, 3, 6, 2) at theta1 = 150 deg: |P12 - P34|^2 = 68 - 32 cos(150 deg) exceeds
    (a2 + a3)^2 = 81, so the scalar kernel refuses with the same message as the array one."""
    from fourbar import Linkage, OutOfRangeError

    a = Linkage(8, 3, 6, 2).unit
    t1 = math.radians(150.0)
    assert 68 - 32 * math.cos(t1) > 81
    msg = "the chain cannot close at this driving angle"
    for sigma in (-1, 1):
        with pytest.raises(OutOfRangeError) as one:
            K.pose_one(a, t1, 1, sigma)
        assert str(one.value) == msg
        with pytest.raises(OutOfRangeError) as arr:
            K.angles(a, np.array([0.0, t1]), 1, sigma)
        assert str(arr.value) == msg and arr.value.index == 1


@pytest.mark.parametrize("s", [2.0, 7.0, 30.0])
def test_a_triangle_just_past_flat_within_the_tolerance_still_closes(s):
    """Sides r1 + r2 = s > 1 and distance d = s + gap: the excess is -gap, so the triangle is
    flat and closes for gap = tol / 2 and cannot close for gap = 2 tol (tol = FLAT_TOL x scale);
    the scalar classification agrees with the array one."""
    tol = K.position.FLAT_TOL
    for gap, out in ((tol / 2, False), (2 * tol, True)):
        d = s + gap
        got = K.position._excess_one(d * d, 0.4 * s, 0.6 * s, 1.0)
        assert got[3] is out, (s, gap)
        assert got[2] is True  # flat either way: the excess is below tol in size
        arr = K.triangle_excess(np.array([d * d]), 0.4 * s, 0.6 * s, 1.0)
        assert bool(arr[3][0]) is out and bool(arr[2][0])


def _kite_pose_driver2(a, t2: float, sigma: int) -> list[float]:
    """Joint angles (radians, 30 digits) of the pose driven by theta2: P23 is w = a1 + a2
    e^{i theta2} in the frame of link 1, so |P23| = |w|; P23 meets the circle of a3 about P34,
    on the side whose triangle P14 -> P23 -> P34 turns as sigma; theta1 = arg P23 - arg w."""
    import mpmath as mp

    with mp.workdps(30):
        a1, a2, a3, a4 = (mp.mpf(x) for x in a)
        T = mp.mpf(t2)
        w = a1 + a2 * mp.expj(T)
        r = abs(w)
        x = (r * r - a3 * a3 + a4 * a4) / (2 * a4)  # P23 = (x, +- y)
        for y in (mp.sqrt(r * r - x * x), -mp.sqrt(r * r - x * x)):
            c = mp.mpc(x, y)
            turn = mp.im(mp.conj(c) * (a4 - c))  # P14 -> P23 then P23 -> P34
            if (turn > 0) == (sigma > 0):
                break
        t1 = mp.arg(c) - mp.arg(w)
        b = a1 * mp.expj(t1)
        th4 = mp.arg(c - a4)
        th = [t1, T, th4 + mp.pi - t1 - (mp.arg(c - b) - t1), th4]
        return [float(v % (2 * mp.pi)) for v in th]


@pytest.mark.parametrize("deg", [179.0, 179.999, 179.99999, 179.999999, 180.000001, 180.00001,
                                 181.0])
@pytest.mark.parametrize("mode", ["minus", "plus"])
def test_driver_2_near_a_short_diagonal_kernels_agree(deg, mode):
    """A kite (2, 2, 5, 5) driven by theta2 near 180 deg: P23 comes within 1e-9 of P14 (w = a1
    + a2 e^{i theta2} nearly cancels). The scalar kernel (analyze) and the array kernel (a long
    sweep) give the same angles to 1e-12 deg, and both match the circle intersection at 30
    digits to 1e-11 deg however near the fold (the apex's k takes a3^2 against a4^2 first,
    which are equal: r^2 - a3^2 + a4^2 taken in order lost r^2, 2e-7 deg at 1e-6 deg)."""
    from fourbar import Linkage, analyze, sweep

    lk = Linkage(2.0, 2.0, 5.0, 5.0)
    one = analyze(lk, deg, driver=2, mode=mode)
    one = np.array([one.theta[i] for i in range(1, 5)])
    rows = sweep(lk, [deg, 170.0] * K.state.SMALL_SWEEP, driver=2, mode=mode).theta
    for got in (rows[0], rows[-2]):
        gap = (got - one + 180.0) % 360.0 - 180.0
        assert np.max(np.abs(gap)) < 1e-12, (deg, mode, gap)
    want = np.degrees(_kite_pose_driver2(lk.unit, math.radians(deg), -1 if mode == "minus"
                                         else 1))
    for got in (one, rows[0]):
        gap = (got - want + 180.0) % 360.0 - 180.0
        assert np.max(np.abs(gap)) < 1e-11, (deg, mode, gap)


def _pose_taylor(a, t1: float, branch: int) -> np.ndarray:
    """d^n theta_i / d theta1^n for n = 0..4 (rows) at theta1, from the circle intersection in
    30 digits (mpmath's Taylor coefficients of each angle)."""
    import mpmath as mp

    def ang(x):
        a1, a2, a3, a4 = (mp.mpf(v) for v in a)
        b = a1 * mp.expj(x)
        d = abs(a4 - b)
        s = (a2 * a2 - a3 * a3 + d * d) / (2 * d)
        u = (a4 - b) / d
        c = b + s * u + branch * mp.sqrt(a2 * a2 - s * s) * 1j * u
        th2 = mp.arg(c - b) - x
        th4 = mp.arg(c - a4)
        return [x, th2, th4 + mp.pi - x - th2, th4]

    with mp.workdps(30):
        T = mp.mpf(t1)
        f0 = ang(T)
        rows = []
        for i in range(4):
            def fi(x, i=i):
                v = ang(x)[i] - f0[i]
                return v - 2 * mp.pi * mp.nint(v / (2 * mp.pi))  # no jump across +-pi
            rows.append([float(v * mp.factorial(n)) for n, v in enumerate(mp.taylor(fi, T, 4))])
    return np.array(rows).T


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_derivatives_fourth_order_by_the_chain_rule(driver):
    """Orders 1 to 4 against the chain rule (Faa di Bruno) on theta(theta1), theta1(t) with
    derivatives (1.5, -2, 3, -4) and theta's from the 30-digit circle intersection: the driver
    is given its own four derivatives, and every joint must come out as the chain rule says."""
    g1, g2, g3, g4 = 1.5, -2.0, 3.0, -4.0
    for a, b, c, f in CASES[::5]:
        t1 = cmath.phase(b)
        branch = 1 if abs(points(a, t1, 1)[1] - c) < 1e-9 else -1
        F = _pose_taylor(a, t1, branch)
        h = [F[1] * g1, F[2] * g1**2 + F[1] * g2,
             F[3] * g1**3 + 3 * F[2] * g1 * g2 + F[1] * g3,
             F[4] * g1**4 + 6 * F[3] * g1**2 * g2 + F[2] * (3 * g2**2 + 4 * g1 * g3) + F[1] * g4]
        d = driver - 1
        m = K.basis_one(a, list(f[0]))
        out = K.derivatives(a, (b.real, b.imag, c.real, c.imag), m, driver,
                            tuple(float(x[d]) for x in h))
        for n in range(4):
            scale = 1 + np.max(np.abs(h[n]))
            assert np.allclose(out[n], h[n], rtol=0, atol=1e-8 * scale), (a, driver, n)


def test_sweep_through_a_change_point_is_quiet():
    """(2, 4, 3, 3) at theta1 = 0: a1 + a2 = a3 + a4, all four joints on the ground line, every
    rate undetermined. The array kernel gives nan there without a RuntimeWarning and the
    scalar kernel's values (analyze) at the other angles."""
    import warnings

    from fourbar import Linkage, analyze, sweep

    lk = Linkage(2, 4, 3, 3)
    t = [0.0, 10.0, -25.0] * 11
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sw = sweep(lk, t, omega=2.0, alpha=-1.0)
    assert "change-point" in analyze(lk, 0.0).flags
    assert np.all(np.isnan(sw.omega[0])) and np.all(np.isnan(sw.alpha[0]))
    for k in (1, 2):
        st = analyze(lk, t[k], omega=2.0, alpha=-1.0)
        np.testing.assert_allclose(sw.omega[k], [st.omega[i] for i in range(1, 5)], atol=1e-12)
        np.testing.assert_allclose(sw.alpha[k], [st.alpha[i] for i in range(1, 5)], atol=1e-11)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_rates_from_points_of_a_2d_block_into_out(driver):
    """Joint points in a (2, 3) block written into given (2, 3, 4) arrays without a basis:
    each pose's rates and accelerations as the chain rule on the finite differences says."""
    a = LINKS[0]
    six = [x for x in CASES if x[0] == a][:6]
    assert len(six) == 6
    b = np.array([x[1] for x in six]).reshape(2, 3)
    c = np.array([x[2] for x in six]).reshape(2, 3)
    bx, by, cx, cy = b.real.copy(), b.imag.copy(), c.real.copy(), c.imag.copy()
    om, al = np.empty((2, 3, 4)), np.empty((2, 3, 4))
    got = rates_from_points(a, bx, by, cx, cy, driver, 3.0, -7.0, out=(om, al, None))
    assert got[0] is om and got[1] is al and got[2] is None
    for k, (_, _, _, f) in enumerate(six):
        w, acc, _ = driven(f, driver, 3.0, -7.0)
        scale_w = 1 + np.max(np.abs(w))
        scale_a = 1 + np.max(np.abs(acc)) + scale_w**2
        assert np.allclose(om[k // 3, k % 3], w, rtol=0, atol=1e-7 * scale_w)
        assert np.allclose(al[k // 3, k % 3], acc, rtol=0, atol=1e-6 * scale_a)


# --- survivors of the seeded sample, helper kin2 (2026-12-24) -----------------------------------


@pytest.mark.parametrize("scale", [8.0, 0.125])
def test_the_scalar_flat_tolerance_grows_with_the_size(scale):
    """Sides r1 = r2 = scale / 4 and distance d = s -+ gap (s = r1 + r2): the excess is +-gap.
    With tol = FLAT_TOL x scale, d = s - tol / 2 is flat and d = s - 2 tol is not; d = s + tol / 2
    still closes and d = s + 2 tol cannot. The scalar classification agrees with the array one."""
    tol = K.position.FLAT_TOL * scale
    s = scale / 2
    for gap, inside in ((tol / 2, True), (2 * tol, False)):
        for sign in (-1, 1):  # d below s (the excess is +gap) and above s (-gap)
            d = s + sign * gap
            flat = inside or sign > 0  # an excess of -gap is below tol too
            out = sign > 0 and not inside
            got = K.position._excess_one(d * d, s / 2, s / 2, scale)
            arr = K.triangle_excess(np.array([d * d]), s / 2, s / 2, scale)
            assert got[2] is flat and bool(arr[2][0]) is flat, (scale, gap, sign)
            assert got[3] is out and bool(arr[3][0]) is out, (scale, gap, sign)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_points_flags_a_change_point_as_a_fold(driver):
    """(2, 4, 3, 3) at theta1 = 0 lies flat on the ground line (a1 + a2 = a3 + a4): P12 = (2, 0),
    P23 = (6, 0), so theta2 = 0, theta3 = 180 deg, theta4 = 0. Both triangles about the diagonals
    are flat there: the array kernel's toggle and fold are both set at that angle, neither at an
    angle 0.3 rad on; the scalar kernel says the same."""
    a = (2.0, 4.0, 3.0, 3.0)
    th = [0.0, 0.0, math.pi, 0.0][driver - 1]
    for sigma in (-1, 1):
        bx, by, cx, cy, toggle, fold = K.position._points(a, np.array([th, th + 0.3]), driver,
                                                           sigma)
        assert np.allclose([bx[0], by[0], cx[0], cy[0]], [2.0, 0.0, 6.0, 0.0], atol=1e-12)
        assert toggle.tolist() == [True, False] and fold.tolist() == [True, False]
        _, _, one_toggle, one_fold = K.pose_one(a, th, driver, sigma)
        assert one_toggle is True and one_fold is True


def test_points_flags_a_plain_dead_centre_as_no_fold():
    """(2, 3, 3, 4) driven by theta4 = 90 deg: P23 = (4, 3), |P23| = 5 = a1 + a2, so the far
    triangle is flat (a toggle) while the driver's own triangle, sides 5, 3, 4, is a right
    triangle: no fold."""
    a = (2.0, 3.0, 3.0, 4.0)
    for sigma in (-1, 1):
        bx, by, cx, cy, toggle, fold = K.position._points(a, np.array([math.pi / 2, 2.0]), 4,
                                                           sigma)
        assert np.allclose([bx[0], by[0], cx[0], cy[0]], [1.6, 1.2, 4.0, 3.0], atol=1e-12)
        assert toggle.tolist() == [True, False] and fold.tolist() == [False, False]


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_short_sweep_with_a_scalar_omega_and_an_array_alpha(driver):
    """A sweep of three angles with omega a number and alpha an array (one per angle): each
    pose's rates and accelerations as the chain rule on the finite differences of the poses
    says."""
    from fourbar import Linkage, sweep

    a = LINKS[0]
    by_mode = {}
    for x in CASES:
        if x[0] == a:
            by_mode.setdefault(sigma_of(a, x[1], x[2], driver), []).append(x)
    sigma, picked = max(by_mode.items(), key=lambda kv: len(kv[1]))
    picked = picked[:3]
    assert len(picked) == 3
    alpha = np.array([-7.0, 2.0, 11.0])
    t = [math.degrees(x[3][0][driver - 1]) for x in picked]
    sw = sweep(Linkage(*a), t, driver, K.mode_name(sigma), 3.0, alpha)
    for k, (_, _, _, f) in enumerate(picked):
        w, acc, _ = driven(f, driver, 3.0, float(alpha[k]))
        assert np.max(np.abs(wrap(np.radians(sw.theta[k]) - f[0]))) < 1e-9
        scale_w = 1 + np.max(np.abs(w))
        scale_a = 1 + np.max(np.abs(acc)) + scale_w**2
        assert np.allclose(sw.omega[k], w, rtol=0, atol=1e-7 * scale_w)
        assert np.allclose(sw.alpha[k], acc, rtol=0, atol=1e-6 * scale_a)


@pytest.mark.parametrize("driver", [1, 2, 3, 4])
def test_block_rates_fill_every_column_of_a_given_output(driver):
    """The sweep's block kernel writes every column of the output it is given, whatever was in
    it (here nan): with alpha exactly 0.0 the driver's own acceleration has a zero numerator and
    is written as 0 / det, not left as found; all columns agree with the generic Cramer route
    (``rates_from_rows``, no output given) to rounding."""
    from fourbar.kinematics.rates import rates_from_rows

    a = (5.0, 6.0, 8.0, 2.0)
    th = np.radians(np.linspace(-170.0, 170.0, 9))
    bx, by, cx, cy = K.joint_points(a, th, 1, -1)
    om, al = np.full((th.size, 4), np.nan), np.full((th.size, 4), np.nan)
    rates_from_points(a, bx, by, cx, cy, driver, 2.5, 0.0, out=(om, al, None))
    r1, r2 = (-by, by - cy, cy), (bx, cx - bx, a[3] - cx)
    om_ref, al_ref, _ = rates_from_rows(r1, r2, driver, 2.5, 0.0)
    assert np.isfinite(al_ref).sum() >= 4 * 7  # at most two poses a dead centre of the driver
    assert (np.isfinite(om) == np.isfinite(om_ref)).all()
    assert (np.isfinite(al) == np.isfinite(al_ref)).all()
    np.testing.assert_allclose(om, om_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(al, al_ref, rtol=1e-11, atol=1e-11)
