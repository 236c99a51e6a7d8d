"""Certified extremes of a coupler point's speed and acceleration magnitude over a cycle at
constant input rate thetadot1 = omega1 (issue 20, Lecture 8), as roots of polynomials like the
paper's extremes (Eqs. 32 and 39, `fourbar.extrema`).

Method. The point at (u, v) in the coupler's frame (origin P12, x axis towards P23) is, with
w = (u + i v) / a2 and P23 = a4 + a3 e^{i t4},

    P(t1, t4) = a1 e^{i t1} (1 - w) + (a4 + a3 e^{i t4}) w,

a trigonometric polynomial of degree (1, 1) in (t1, t4), the sum of a function of t1 and one of
t4. Along the motion t4 = theta4(t1) obeys Freudenstein's equation F(t1, t4) = 0 (Eq. 1), and
the k-th derivative d^k theta4 / d theta1^k is N_k / F4^(2k-1) with N_k a trigonometric
polynomial (the implicit differentiation of Eqs. 15 and 39, continued by truncated Taylor
series, `fourbar.extrema._Freudenstein.taylor_array`). So P^(k) = d^k P / d theta1^k times
F4^(2k-1) is a trigonometric polynomial too, and at constant omega1 the point's velocity and
acceleration are omega1 P' and omega1^2 P''. The stationary points of

    |v|^2 = omega1^2 |P'|^2       are the sign changes of  g_v = (P' . P'') F4^4,   degree (6, 6),
    |a|^2 = omega1^4 |P''|^2      are the sign changes of  g_a = (P'' . P''') F4^8, degree (10, 10)

(F4^4 and F4^8 are positive off the dead centres, so the sign of g is that of the derivative).
With v1 = tan(t1/2), v4 = tan(t4/2) both are polynomials, and eliminating v4 against Eq. (5) by
the resultant leaves one polynomial in v1 of degree at most 4 (p + q), 48 and 80: its real
roots, together with the roots of each branch's Chebyshev pieces, are polished on the branch
and kept where g changes sign. All of this is the root machinery of `fourbar.extrema`
(resultant by FFT on the unit circle, adaptive Chebyshev pieces, secant polish, sign-change
certificate), given the two new conditions; nothing of it is repeated here.

Flags (``COUPLER_FLAG_DOC``), per mode, instead of a crash or NaN:

* ``"dead-centre"``: the input is a rocker; towards the ends of its range the output's rate at
  constant omega1 grows without bound, and so do the point's speed and acceleration (unless
  the point is P12). The extremes listed are the interior stationary points; the supremum of
  each is infinite.
* ``"constant"``: the point is P12 itself (speed a1 |omega1|, acceleration a1 omega1^2 at
  every pose), or the mode runs on a parallelogram or folded kite branch, where the coupler
  translates or turns with the input about a fixed point and the point's speed and
  acceleration are constant: no isolated extremes there.
* ``"change-point"``: a change-point linkage; the stationary points at the flat pose
  (theta1 = 0 or 180 deg, where the mode passes to the other branch) are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fourbar.errors import FourbarError
from fourbar.extrema import (
    _check_omega,
    _Condition,
    _Freudenstein,
    _kind,
    _mode_roots,
    _Record,
    _regular,
)
from fourbar.kinematics.position import MODES, mode_sign
from fourbar.linkage import REL_TOL, Linkage

MAX_REACH = 1e3
"""How far from P12 a coupler point may be, in units of the linkage's size (as
`fourbar.coupler_curve.MAX_REACH`)."""

COUPLER_FLAG_DOC = {
    "dead-centre": "the input is a rocker: towards the ends of its range (dead centres) the "
                   "point's speed and acceleration at constant thetadot1 grow without bound; "
                   "the extremes listed are the interior ones",
    "constant": "the point's speed and acceleration are constant on (part of) this mode (the "
                "point is P12, or a parallelogram or folded kite branch): no isolated extremes "
                "there",
    "change-point": "change-point linkage: stationary points at the flat pose (theta1 = 0 or "
                    "180 deg, where the mode passes to the other branch) are left out",
}
"""The coupler extremes' flags: flag -> sentence (``fourbar extrema --coupler U V --json``
lists them per mode as ``coupler_flags``)."""


@dataclass(frozen=True)
class CouplerSpeedExtremum(_Record):
    """A stationary point of the coupler point's speed |v| at constant thetadot1 = omega1:
    theta1 in degrees, speed in length units per second, kind "max" or "min"."""

    theta1: float
    speed: float
    kind: str
    _KEYS = ("theta1", "speed", "kind")


@dataclass(frozen=True)
class CouplerAccelExtremum(_Record):
    """A stationary point of the coupler point's acceleration magnitude |a| at constant
    thetadot1 = omega1: theta1 in degrees, accel in length units per second squared, kind
    "max" or "min"."""

    theta1: float
    accel: float
    kind: str
    _KEYS = ("theta1", "accel", "kind")


@dataclass(frozen=True)
class CouplerExtrema(_Record):
    """The coupler point's extremes in one mode, each tuple sorted by theta1."""

    mode: str
    speed: tuple[CouplerSpeedExtremum, ...]
    accel: tuple[CouplerAccelExtremum, ...]
    flags: tuple[str, ...]
    notes: tuple[str, ...]
    _KEYS = ("mode", "speed", "accel", "flags", "notes")


class _CouplerFreudenstein(_Freudenstein):
    """Freudenstein's equation with the coupler point's two conditions (unit-size linkage)."""

    def __init__(self, lk: Linkage, u: float, v: float):
        super().__init__(lk)
        a2 = lk.a[1]
        self.w = (u / a2, v / a2)

    def point_series(self, t1, t4, order: int) -> tuple[list, list]:
        """Taylor coefficients P_k = P^(k) / k! (k = 1..order) of the point's x and y along
        the motion through (t1, t4), in theta1 - t1 (arrays; complex t4 too, no conjugates)."""
        from fourbar.extrema import _series_cos_np

        a1, _, a3, a4 = self.a
        wx, wy = self.w
        d4 = self.taylor_array(t1, t4, order)
        x4 = [t4] + [d4[k - 1] / math.factorial(k) for k in range(1, order + 1)]
        one = np.ones_like(t1)
        x1 = [t1, one] + [0.0 * one] * (order - 1)
        half = math.pi / 2
        xs, ys = [], []
        for k in range(1, order + 1):
            c1 = _series_cos_np(x1, k)
            s1 = _series_cos_np([x1[0] - half, *x1[1:]], k)
            c4 = _series_cos_np(x4, k)
            s4 = _series_cos_np([x4[0] - half, *x4[1:]], k)
            xs.append(a1 * ((1 - wx) * c1 + wy * s1) + a3 * (wx * c4 - wy * s4))
            ys.append(a1 * ((1 - wx) * s1 - wy * c1) + a3 * (wx * s4 + wy * c4))
        return xs, ys

    def g_speed(self, t1, t4):
        """(P' . P'') F4^4, degree (6, 6): its sign is that of d|v|^2/d theta1."""
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            xs, ys = self.point_series(t1, t4, 2)
            return (xs[0] * xs[1] + ys[0] * ys[1]) * self.partials(t1, t4)["4"] ** 4

    def g_accel(self, t1, t4):
        """(P'' . P''') F4^8, degree (10, 10): its sign is that of d|a|^2/d theta1."""
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            xs, ys = self.point_series(t1, t4, 3)
            return (xs[1] * xs[2] + ys[1] * ys[2]) * self.partials(t1, t4)["4"] ** 8

    def derivatives(self, t1: float, t4: float, order: int) -> list[tuple[float, float]]:
        """P^(k) = d^k P / d theta1^k, k = 1..order, at one pose (x, y)."""
        xs, ys = self.point_series(np.array([t1]), np.array([t4]), order)
        return [(float(x[0]) * math.factorial(k), float(y[0]) * math.factorial(k))
                for k, (x, y) in enumerate(zip(xs, ys, strict=True), 1)]


SPEED = _Condition("coupler_speed", "g_speed", (6, 6))
ACCEL = _Condition("coupler_accel", "g_accel", (10, 10))


def _dot(p: tuple[float, float], q: tuple[float, float]) -> float:
    return p[0] * q[0] + p[1] * q[1]


def check_point(linkage: Linkage, u: object, v: object) -> tuple[float, float]:
    """(u, v) as floats, or a FourbarError: finite, within MAX_REACH sizes of P12."""
    out = []
    for name, t in (("u", u), ("v", v)):
        try:
            x = float(t)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            raise FourbarError(f"the coupler coordinate {name} must be a number") from None
        if not math.isfinite(x):
            raise FourbarError(f"the coupler coordinate {name} must be a finite number")
        if abs(x) > MAX_REACH * linkage.scale:
            raise FourbarError(f"the coupler coordinate {name} = {x:g} is more than "
                               f"{MAX_REACH:g} times the linkage's size from P12: give a point "
                               "nearer the coupler")
        out.append(x)
    return out[0], out[1]


def coupler_extrema(linkage: Linkage, u: float, v: float, mode: object = "minus",
                    omega1: float = 1.0) -> CouplerExtrema:
    """Extremes of the coupler point (u, v)'s speed and acceleration magnitude over the motion
    of one mode at constant thetadot1 = omega1 (the module docstring's method).

    Parameters
    ----------
    linkage : Linkage
    u, v : float
        The point in the coupler's frame (origin P12, x axis towards P23), linkage units.
    mode : str
        ``"minus"`` or ``"plus"``.
    omega1 : float
        The constant input rate in rad/s (speeds scale with |omega1|, accelerations with
        omega1^2; the poses do not depend on it).

    Returns
    -------
    CouplerExtrema
        ``.speed`` and ``.accel`` sorted by theta1 (degrees in (-180, 180]), ``.flags`` (see
        ``COUPLER_FLAG_DOC``) and ``.notes``.

    Examples
    --------
    >>> ce = coupler_extrema(Linkage(5, 6, 8, 2), 3.0, 1.0, "minus", 10.0)
    >>> [(round(e.theta1, 4), round(e.speed, 4), e.kind) for e in ce.speed]
    [(-142.4164, 55.1588, 'min'), (-10.7512, 99.4244, 'max')]
    """
    u, v = check_point(linkage, u, v)
    w = _check_omega(omega1)
    sigma = mode_sign(mode)
    name = MODES[0] if sigma < 0 else MODES[1]
    size, lk = linkage.scale, Linkage(*linkage.unit)
    flags: list[str] = []
    notes: list[str] = []
    if linkage.range_of_motion(1) is not None and linkage.grashof != "change-point":
        flags.append("dead-centre")
    if math.hypot(u, v) <= REL_TOL * size:
        flags.append("constant")
        notes.append(f"the point is P12: speed {linkage.a1 * abs(w):.6g} and acceleration "
                     f"{linkage.a1 * w * w:.6g} at every pose")
        return CouplerExtrema(name, (), (), tuple(flags), tuple(notes))
    if "dead-centre" in flags:
        notes.append("rocker input: towards the ends of theta1's range (dead centres) the "
                     "point's speed and acceleration grow without bound; the extremes are the "
                     "interior stationary points")
    fr = _CouplerFreudenstein(lk, u / size, v / size)
    roots, constant = _mode_roots(lk, sigma, (SPEED, ACCEL), fr)
    if constant:
        flags.append("constant")
        for c in constant:
            notes.append(f"for theta1 in ({c.theta1_from:g}, {c.theta1_to:g}) this mode runs on "
                         f"the {c.branch} branch: the point's speed and acceleration are "
                         "constant there")
    if linkage.grashof == "change-point":
        flags.append("change-point")
    speed, accel = [], []
    for t1, t4 in _regular(lk, roots.get(SPEED.key, []), "coupler speed", notes):
        p1, p2, p3 = fr.derivatives(t1, t4, 3)
        curv = _dot(p2, p2) + _dot(p1, p3)  # half of d^2 |P'|^2 / d theta1^2
        speed.append(CouplerSpeedExtremum(math.degrees(t1), abs(w) * size * math.hypot(*p1),
                                          _kind(curv)))
    for t1, t4 in _regular(lk, roots.get(ACCEL.key, []), "coupler accel", notes):
        _, p2, p3, p4 = fr.derivatives(t1, t4, 4)
        curv = _dot(p3, p3) + _dot(p2, p4)
        accel.append(CouplerAccelExtremum(math.degrees(t1), w * w * size * math.hypot(*p2),
                                          _kind(curv)))
    return CouplerExtrema(name, tuple(sorted(speed, key=lambda e: e.theta1)),
                          tuple(sorted(accel, key=lambda e: e.theta1)),
                          tuple(dict.fromkeys(flags)), tuple(notes))


__all__ = ["COUPLER_FLAG_DOC", "CouplerAccelExtremum", "CouplerExtrema", "CouplerSpeedExtremum",
           "coupler_extrema"]
