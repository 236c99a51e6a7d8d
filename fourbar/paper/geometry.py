"""Independent numerics by loop-closure geometry (no sympy, no fourbar core), in float or in
mpmath high precision.

P12 = a1 e^{i theta1}; P23 = an intersection of circle(P12, a2) and circle((a4, 0), a3); the
assembly mode picks the one with sign(sin theta3) = -1 ("minus") or +1 ("plus"). Rates come
from the differentiated loop closure solved as a 2x2 linear system; instant centres from line
intersections; directed distances along each Aronhold-Kennedy line oriented with positive x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import mpmath

MODES = ("minus", "plus")


class _Float:
    mpf = float
    pi = math.pi
    sqrt = staticmethod(math.sqrt)
    cos = staticmethod(math.cos)
    sin = staticmethod(math.sin)
    tan = staticmethod(math.tan)
    atan2 = staticmethod(math.atan2)


class _Mp:
    mpf = staticmethod(mpmath.mpf)
    pi = mpmath.pi
    sqrt = staticmethod(mpmath.sqrt)
    cos = staticmethod(mpmath.cos)
    sin = staticmethod(mpmath.sin)
    tan = staticmethod(mpmath.tan)
    atan2 = staticmethod(mpmath.atan2)


def backend(high_precision: bool):
    """The math backend: python floats, or mpmath (use with ``mpmath.workdps``)."""
    return _Mp if high_precision else _Float


@dataclass
class Pose:
    """A configuration with its rates. Angles in radians in [0, 2 pi); ``omega``/``alpha`` are
    the joint-angle rates thetadot_i, thetaddot_i (relative angles for joints 2, 3)."""

    a: tuple
    theta: list
    omega: list
    alpha: list
    points: dict
    icv: dict = field(default_factory=dict)
    _dist: dict | None = field(default=None, repr=False, compare=False)
    _dist_fn: Any = field(default=None, repr=False, compare=False)

    @property
    def dist(self) -> dict:
        """Directed distances d_XY along each Aronhold-Kennedy line (computed on first use, at
        the precision the pose was solved at: most poses of a scan never need them)."""
        if self._dist is None:
            self._dist = self._dist_fn() if self._dist_fn is not None else {}
            self._dist_fn = None
        return self._dist

    def v(self, i: int) -> Any:
        """v_i = tan(theta_i / 2)."""
        return _tan_half(self.theta[i - 1])

    def vdot(self, i: int) -> Any:
        """dv_i/dt = thetadot_i / (2 cos^2(theta_i/2))."""
        c = _cos(self.theta[i - 1] / 2)
        return self.omega[i - 1] / (2 * c * c)

    def vddot(self, i: int) -> Any:
        """d2v_i/dt2 = thetaddot_i / (2 cos^2) + thetadot_i^2 sin / (2 cos^3) (half angles)."""
        h = self.theta[i - 1] / 2
        c, s = _cos(h), _sin(h)
        w = self.omega[i - 1]
        return self.alpha[i - 1] / (2 * c * c) + w * w * s / (2 * c**3)


def _cos(x):
    return mpmath.cos(x) if isinstance(x, mpmath.mpf) else math.cos(x)


def _sin(x):
    return mpmath.sin(x) if isinstance(x, mpmath.mpf) else math.sin(x)


def _tan_half(x):
    return mpmath.tan(x / 2) if isinstance(x, mpmath.mpf) else math.tan(x / 2)


def _wrap(x, M):
    two_pi = 2 * M.pi
    return x - two_pi * math.floor(float(x / two_pi))


def _solve2(m11, m12, m21, m22, r1, r2):
    det = m11 * m22 - m12 * m21
    return (r1 * m22 - m12 * r2) / det, (m11 * r2 - r1 * m21) / det


def _intersect(p1, d1, q1, d2):
    """Intersection of p1 + s d1 and q1 + u d2 (points as (x, y)); None if parallel."""
    det = d1[0] * (-d2[1]) - (-d2[0]) * d1[1]
    if det == 0:
        return None
    rx, ry = q1[0] - p1[0], q1[1] - p1[1]
    s = (rx * (-d2[1]) - (-d2[0]) * ry) / det
    return (p1[0] + s * d1[0], p1[1] + s * d1[1])


def _directed(x, y, u):
    return (y[0] - x[0]) * u[0] + (y[1] - x[1]) * u[1]


def _unit_pos_x(p, q, M):
    dx, dy = q[0] - p[0], q[1] - p[1]
    n = M.sqrt(dx * dx + dy * dy)
    dx, dy = dx / n, dy / n
    if dx < 0 or (dx == 0 and dy < 0):
        dx, dy = -dx, -dy
    return (dx, dy)


AK_LINES = {
    "x0": (("P14", "P34"), ("P13", "P14", "P34")),
    "a1": (("P14", "P12"), ("P12", "P14", "P24")),
    "a2": (("P12", "P23"), ("P12", "P13", "P23")),
    "a3": (("P34", "P23"), ("P23", "P24", "P34")),
}
"""The four Aronhold-Kennedy lines, as (two points defining it, the three ICVs on it)."""


def pose(a, theta1_deg, mode: str = "minus", omega1=1.0, alpha1=0.0,
         high_precision: bool = False) -> Pose | None:
    """Solve the configuration driven by joint 1; None if it cannot be assembled or is a
    dead-centre pose (coupler and output link aligned, rates undefined).

    Parameters
    ----------
    a : sequence of 4 numbers
        a1 (input), a2 (coupler), a3 (output), a4 (ground).
    theta1_deg : float
        Input angle in degrees.
    mode : {"minus", "plus"}
        sign of sin(theta3).
    omega1, alpha1 : float
        thetadot1 (rad/s) and thetaddot1 (rad/s^2).
    high_precision : bool
        Compute with mpmath at the current ``mpmath.mp.dps``.
    """
    M = backend(high_precision)
    a1, a2, a3, a4 = (M.mpf(x) for x in a)
    t1 = M.mpf(theta1_deg) * M.pi / 180
    bx, by = a1 * M.cos(t1), a1 * M.sin(t1)
    dx, dy = a4 - bx, -by
    d = M.sqrt(dx * dx + dy * dy)
    if d == 0:
        return None
    x = (d * d + a2 * a2 - a3 * a3) / (2 * d)
    h2 = a2 * a2 - x * x
    if h2 < 0:
        return None
    h = M.sqrt(h2)
    ux, uy = dx / d, dy / d
    want = -1 if mode == "minus" else 1
    for sgn in (1, -1):
        cx = bx + ux * x - uy * sgn * h
        cy = by + uy * x + ux * sgn * h
        phi2 = M.atan2(cy - by, cx - bx)
        phi3 = M.atan2(-cy, a4 - cx)
        t3 = phi3 - phi2
        if (M.sin(t3) > 0) - (M.sin(t3) < 0) == want:
            break
    else:
        return None
    t4 = M.atan2(cy, cx - a4)
    th = [_wrap(t1, M), _wrap(phi2 - t1, M), _wrap(t3, M), _wrap(t4, M)]
    w1 = M.mpf(omega1)
    al1 = M.mpf(alpha1)
    # velocity loop: i a1 w1 e^{it1} + i a2 wc e^{i phi2} = i a3 w4 e^{i t4}
    c1, s1, cp, spp, c4, s4 = M.cos(t1), M.sin(t1), M.cos(phi2), M.sin(phi2), M.cos(t4), M.sin(t4)
    # singular (dead-centre) poses: the rate system has no unique solution
    if abs(a2 * a3 * (spp * c4 - cp * s4)) <= 1e-9 * a2 * a3:
        return None
    wc, w4 = _solve2(-a2 * spp, a3 * s4, a2 * cp, -a3 * c4, a1 * w1 * s1, -a1 * w1 * c1)
    # acceleration loop: a1 (i al1 - w1^2) e^{it1} + a2 (i alc - wc^2) e^{iphi2}
    #                    = a3 (i al4 - w4^2) e^{it4}
    rx = -(-a1 * al1 * s1 - a1 * w1**2 * c1) + (-a2 * wc**2 * cp) * -1 + (-a3 * w4**2 * c4)
    ry = -(a1 * al1 * c1 - a1 * w1**2 * s1) + (-a2 * wc**2 * spp) * -1 + (-a3 * w4**2 * s4)
    alc, al4 = _solve2(-a2 * spp, a3 * s4, a2 * cp, -a3 * c4, rx, ry)
    omega = [w1, wc - w1, w4 - wc, w4]
    alpha = [al1, alc - al1, al4 - alc, al4]
    pts = {"P14": (M.mpf(0), M.mpf(0)), "P34": (a4, M.mpf(0)), "P12": (bx, by),
           "P23": (cx, cy)}
    p = Pose((a1, a2, a3, a4), th, omega, alpha, pts)
    icv = dict(pts)
    icv["P13"] = _intersect(pts["P12"], (cx - bx, cy - by), pts["P14"], (M.mpf(1), M.mpf(0)))
    icv["P24"] = _intersect(pts["P14"], (bx, by), pts["P34"], (cx - a4, cy))
    p.icv = icv
    dps = mpmath.mp.dps

    def distances() -> dict:
        out = {}
        with mpmath.workdps(dps):
            for _, ((pa, pb), names) in AK_LINES.items():
                u = _unit_pos_x(pts[pa], pts[pb], M)
                for n1 in names:
                    for n2 in names:
                        if n1 != n2 and icv[n1] is not None and icv[n2] is not None:
                            out[f"d_{n1}{n2}"] = _directed(icv[n1], icv[n2], u)
        return out

    p._dist_fn = distances
    return p


def mode_of(p: Pose) -> str:
    """The assembly mode of a pose driven by joint 1 (sign of sin theta3)."""
    return "minus" if math.sin(float(p.theta[2])) < 0 else "plus"
