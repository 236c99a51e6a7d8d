"""Extremes, found as roots of polynomials rather than by scanning a grid: the extreme velocity
ratios thetadot4/thetadot1 (Eq. 32, Table III), the poses where the ratio is 1 because the coupler
is parallel to the ground (Table II, Eqs. 33-38), and the extremes of thetaddot4 at constant
thetadot1 (Table IV).

Method. Along the motion the angles obey Freudenstein's equation (Eq. 1), written here as
F(t1, t4) = K + 2 a3 a4 cos t4 - 2 a1 a4 cos t1 - 2 a1 a3 cos(t4 - t1) = 0. Each condition is a
trigonometric polynomial g(t1, t4) of degree (p, q) (the numerator of dP13/dt1, of P13's
denominator, or of thetadddot4 once cleared of F4 = dF/dt4). Two sources of candidate roots:

1. The paper's elimination: substituting v = tan(t/2) turns both into polynomials; eliminating
   v4 leaves one polynomial in v1, the resultant

       R(v1) = (A v1^2 + C)^(2q) * prod over the two roots v4 of Eq. (5) of G(v1, v4),

   of degree at most 4(p + q). With z = e^{i t1}, R(v1) (z + 1)^D is a polynomial in z whose
   roots on the unit circle are the real critical t1; its coefficients come exactly from an FFT
   of samples of R on that circle (the two v4 roots by the quadratic formula).
2. The branch itself: g(t1, theta4(t1)) is analytic along each branch, so on short pieces it is
   a Chebyshev series of low degree (pieces are halved until the series has converged to
   rounding level); the real roots of each piece's series are the eigenvalues of a small
   colleague matrix (at most 31 x 31, so no BLAS thread contention), and a piece whose constant
   term outweighs the sum of the others has none. A rocker's branch is parametrised by
   t1 = centre - half cos(u), so the square-root behaviour at its toggles becomes analytic in u;
   every branch is cut at theta1 = 0 and 180 deg, where a change-point linkage's branches cross.
   This source is complete where the resultant is ill-conditioned (clustered roots, rocker
   inputs, linkages next to a change point).

Each candidate is polished by secant steps on g along its branch and kept only where g changes
sign across it (an extremum, not a tangency) by more than its rounding level; candidates closer
than 1e-6 rad are one root, or none if g does not change sign across them. The branch is
evaluated by a private form of the kernel's circle intersection that keeps its accuracy at
toggles and flat poses (`_Branch`). Orders of theta4 derivatives beyond the paper's two
(the jerk and on) come from [`output_derivatives`][fourbar.extrema.output_derivatives].

Special linkages (parallelograms, kites, rhombi) have branches on which the ratio is identically
constant (1 on a parallelogram branch, 0 on a kite's folded branch); these are reported as
such, with no extremes. Change-point poses themselves (flat, where the branches cross) are
left out with a note.

Known limit: when a link is shorter than about 1e-8 of the linkage's size, the ratio and
thetaddot4 vary at that relative level and double precision cannot place all their extremes (a
note says so). Above it, an extreme's theta1 is placed to about 16 eps size / shortest link
radians (1e-6 deg for a ground link of 1e-7 of the size; tests/test_extrema.py checks that
linkage against 50 digits).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import chebyshev as cheb

from fourbar.errors import FourbarError
from fourbar.kinematics.position import MODES, angles, mode_sign
from fourbar.linkage import REL_TOL, Linkage

Trig = Callable[[np.ndarray, np.ndarray], np.ndarray]

# ---------------------------------------------------------------------------------------------
# Typed results (dict-style read access kept for the transition from the JSON-shaped dicts)
# ---------------------------------------------------------------------------------------------


class _Record:
    """``rec["key"]`` and ``rec.get("key")`` read the field named like the JSON key."""

    _KEYS: tuple[str, ...] = ()

    def _value(self, key: str) -> object:
        return getattr(self, key)

    def __getitem__(self, key: str) -> object:
        if key not in self._KEYS:
            raise KeyError(key)
        return self._value(key)

    def get(self, key: str, default: object = None) -> object:
        return self[key] if key in self._KEYS else default

    def keys(self) -> tuple[str, ...]:
        return self._KEYS

    def __contains__(self, key: object) -> bool:
        return key in self._KEYS

    def to_dict(self) -> dict:
        """The JSON shape: plain dicts, lists, floats, strings and None."""
        def plain(x: object) -> object:
            if isinstance(x, _Record):
                return x.to_dict()
            if isinstance(x, tuple):
                return [plain(v) for v in x]
            return x

        return {k: plain(self._value(k)) for k in self._KEYS}


@dataclass(frozen=True)
class RatioExtremum(_Record):
    """An extreme of thetadot4/thetadot1 (Eq. 32): theta1 in degrees, P13's x-coordinate (None at
    infinity), kind "max" or "min"."""

    theta1: float
    ratio: float
    P13: float | None
    kind: str
    _KEYS = ("theta1", "ratio", "P13", "kind")


@dataclass(frozen=True)
class UnitRatio(_Record):
    """A pose with the coupler parallel to the ground, thetadot4/thetadot1 = 1 (Table II),
    degrees."""

    theta1: float
    theta4: float
    _KEYS = ("theta1", "theta4")


@dataclass(frozen=True)
class Alpha4Extremum(_Record):
    """An extreme of thetaddot4 at constant thetadot1 (Table IV): theta1 in degrees, omega4 in
    rad/s, alpha4 in rad/s^2, kind "max" or "min"."""

    theta1: float
    omega4: float
    alpha4: float
    kind: str
    _KEYS = ("theta1", "omega4", "alpha4", "kind")


@dataclass(frozen=True)
class TransmissionExtremum(_Record):
    """An extreme of the transmission angle mu (degrees in [0, 180]) over the motion, at
    theta1 (degrees); ``kind`` "max" or "min"; ``at`` says where: "crossing" (theta1 = 0 or
    180 deg, the input collinear with the ground: a root of d(cos mu)/d theta1, which is
    proportional to v1 / (1 + v1^2)), "dead-centre" (an end of a rocker input's range, the coupler
    and output collinear: mu = 0 or 180) or "change-point" (both at once: a flat pose where
    the modes cross)."""

    theta1: float
    transmission: float
    kind: str
    at: str
    _KEYS = ("theta1", "transmission", "kind", "at")


@dataclass(frozen=True)
class Jerk4Extremum(_Record):
    """An extreme of the output jerk (third time derivative of theta4) at constant input rate:
    a root of the fourth derivative. theta1 in degrees, omega4 rad/s, alpha4 rad/s^2, jerk4
    rad/s^3, kind "max" or "min"."""

    theta1: float
    omega4: float
    alpha4: float
    jerk4: float
    kind: str
    _KEYS = ("theta1", "omega4", "alpha4", "jerk4", "kind")


@dataclass(frozen=True)
class ConstantRatio(_Record):
    """A stretch theta1_from < theta1 < theta1_to (degrees) of one mode on which the mode runs
    on a special branch where thetadot4/thetadot1 is identically ``ratio``."""

    theta1_from: float
    theta1_to: float
    ratio: float
    branch: str
    _KEYS = ("theta1_from", "theta1_to", "ratio", "branch")


@dataclass(frozen=True)
class ModeExtrema(_Record):
    """The extremes of one assembly mode, each tuple sorted by theta1."""

    mode: str
    ratio_extrema: tuple[RatioExtremum, ...]
    unit_ratio: tuple[UnitRatio, ...]
    alpha4_extrema: tuple[Alpha4Extremum, ...]
    notes: tuple[str, ...]
    constant_ratio: tuple[ConstantRatio, ...] = ()
    transmission_extrema: tuple[TransmissionExtremum, ...] | None = None
    """issue 20's extremes: None when not asked for (``extrema(..., beyond=False)``), and then
    absent from the JSON shape
    """
    jerk4_extrema: tuple[Jerk4Extremum, ...] | None = None
    coupler_speed_extrema: tuple | None = None
    """the coupler point's speed extremes (`fourbar.coupler_extrema`), when a coupler point
    was given with ``beyond=True``; else None and absent from the JSON shape"""
    coupler_accel_extrema: tuple | None = None
    coupler_flags: tuple[str, ...] | None = None

    @property
    def _KEYS(self) -> tuple[str, ...]:  # type: ignore[override]
        base = ("mode", "ratio_extrema", "unit_ratio", "alpha4_extrema", "notes",
                "constant_ratio")
        return base + tuple(k for k in ("transmission_extrema", "jerk4_extrema",
                                        "coupler_speed_extrema", "coupler_accel_extrema",
                                        "coupler_flags")
                            if getattr(self, k) is not None)

    def _unique(self, items: tuple, kind: str, what: str):
        hits = [e for e in items if e.kind == kind]
        if len(hits) != 1:
            at = ", ".join(f"{e.theta1:.4f}" for e in hits) or "none"
            raise FourbarError(f"mode {self.mode} has {len(hits)} {what} {kind}ima (theta1 = "
                               f"{at} deg), not one: pick from the tuple instead")
        return hits[0]

    @property
    def ratio_max(self) -> RatioExtremum:
        return self._unique(self.ratio_extrema, "max", "ratio")

    @property
    def ratio_min(self) -> RatioExtremum:
        return self._unique(self.ratio_extrema, "min", "ratio")

    @property
    def alpha4_max(self) -> Alpha4Extremum:
        return self._unique(self.alpha4_extrema, "max", "theta4''")

    @property
    def alpha4_min(self) -> Alpha4Extremum:
        return self._unique(self.alpha4_extrema, "min", "theta4''")


@dataclass(frozen=True)
class Extrema(_Record):
    """What [`extrema`][fourbar.extrema.extrema] returns: per assembly mode, the extremes (Tables
    II-IV)."""

    linkage: Linkage
    omega1: float
    modes: tuple[ModeExtrema, ...]
    special: str | None = None
    _KEYS = ("linkage", "omega1", "modes", "special")

    def _value(self, key: str) -> object:
        return list(self.linkage.a) if key == "linkage" else getattr(self, key)

    def mode(self, name: object) -> ModeExtrema:
        """The results of one mode (``"minus"``/``"plus"`` or an alias)."""
        want = MODES[0] if mode_sign(name) < 0 else MODES[1]
        return next(m for m in self.modes if m.mode == want)


# ---------------------------------------------------------------------------------------------
# Freudenstein's equation and the conditions
# ---------------------------------------------------------------------------------------------


def _series_sincos(x: list[float]) -> tuple[list[float], list[float]]:
    """Taylor coefficients of sin and cos of a truncated series x (from ds = c dx, dc = -s dx)."""
    s, c = [math.sin(x[0])], [math.cos(x[0])]
    for k in range(1, len(x)):
        s.append(sum(j * x[j] * c[k - j] for j in range(1, k + 1)) / k)
        c.append(-sum(j * x[j] * s[k - j] for j in range(1, k + 1)) / k)
    return s, c


def _series_cos_np(x: list, k: int):
    """Coefficient k of the Taylor series of cos of a truncated series x (arrays)."""
    s, c = [np.sin(x[0])], [np.cos(x[0])]
    for n in range(1, k + 1):
        s.append(sum(j * x[j] * c[n - j] for j in range(1, n + 1)) / n)
        c.append(-sum(j * x[j] * s[n - j] for j in range(1, n + 1)) / n)
    return c[k]


class _Freudenstein:
    """Freudenstein's equation (Eq. 1 times 2 a1 a3) and its partials up to third order."""

    def __init__(self, lk: Linkage):
        a1, a2, a3, a4 = lk.a
        self.a = lk.a
        self.coefficients = lk.coefficients  # A..D of Eq. (5), defined once in Linkage
        self.K = a1 * a1 - a2 * a2 + a3 * a3 + a4 * a4
        self.p, self.q, self.r = 2 * a3 * a4, 2 * a1 * a4, 2 * a1 * a3

    def partials(self, t1, t4):
        p, q, r = self.p, self.q, self.r
        s1, c1, s4, c4 = np.sin(t1), np.cos(t1), np.sin(t4), np.cos(t4)
        sd, cd = np.sin(t4 - t1), np.cos(t4 - t1)
        return {
            "1": q * s1 - r * sd,
            "4": -p * s4 + r * sd,
            "11": q * c1 + r * cd,
            "14": -r * cd,
            "44": -p * c4 + r * cd,
            "111": -q * s1 + r * sd,
            "114": -r * sd,
            "144": r * sd,
            "444": p * s4 - r * sd,
        }

    def taylor(self, t1: float, t4: float, order: int) -> list[float]:
        """d^k theta4 / d theta1^k, k = 1..order, along the motion through (t1, t4): Eq. (1)
        held to every order of a truncated Taylor series (the implicit differentiation that
        gives Eqs. 15 and 39 at orders 1 and 2, continued; order 3 is the jerk)."""
        f4 = float(self.partials(t1, t4)["4"])
        x1 = [t1, 1.0] + [0.0] * (order - 1)  # theta1 = t1 + s
        x4 = [t4] + [0.0] * order
        for k in range(1, order + 1):
            s4, c4 = _series_sincos(x4)
            _, c1 = _series_sincos(x1)
            _, cd = _series_sincos([b - a for a, b in zip(x1, x4, strict=True)])
            # coefficient k of F with x4[k] = 0; F's coefficient k is linear in x4[k] with slope F4
            fk = self.p * c4[k] - self.q * c1[k] - self.r * cd[k]
            x4[k] = -fk / f4
        return [math.factorial(k) * x4[k] for k in range(1, order + 1)]

    def taylor_array(self, t1, t4, order: int) -> list:
        """`taylor` on arrays (real or complex: the resultant samples complex theta4)."""
        x1 = [t1, np.ones_like(t1)] + [np.zeros_like(t1)] * (order - 1)
        x4 = [np.asarray(t4)] + [np.zeros_like(t4)] * order
        f4 = self.partials(t1, t4)["4"]
        for k in range(1, order + 1):
            c4 = _series_cos_np(x4, k)
            c1 = _series_cos_np(x1, k)
            cd = _series_cos_np([b - a for a, b in zip(x1, x4, strict=True)], k)
            x4[k] = -(self.p * c4 - self.q * c1 - self.r * cd) / f4
        return [math.factorial(k) * x4[k] for k in range(1, order + 1)]

    # -- the conditions, as trigonometric polynomials in (t1, t4) ------------------------------

    def p13_parts(self, t1, t4):
        """P13's x-coordinate Xn/Xd (coupler line meets ground line) and their partials."""
        a1, _, a3, a4 = self.a
        s1, c1, s4, c4 = np.sin(t1), np.cos(t1), np.sin(t4), np.cos(t4)
        sd, cd = np.sin(t4 - t1), np.cos(t4 - t1)
        xn = a1 * a3 * sd - a1 * a4 * s1
        xd = a3 * s4 - a1 * s1
        return xn, xd, -a1 * a3 * cd - a1 * a4 * c1, a1 * a3 * cd, -a1 * c1, a3 * c4

    def g_p13(self, t1, t4):
        """Numerator of dP13/dtheta1 along the motion (Eq. 32), degree (3, 3)."""
        f = self.partials(t1, t4)
        xn, xd, xn1, xn4, xd1, xd4 = self.p13_parts(t1, t4)
        return (xn1 * f["4"] - xn4 * f["1"]) * xd - xn * (xd1 * f["4"] - xd4 * f["1"])

    def g_parallel(self, t1, t4):
        """a3 sin t4 - a1 sin t1: zero when the coupler is parallel to x0 (Eq. 36)."""
        return self.p13_parts(t1, t4)[1]

    def g_jerk(self, t1, t4):
        """thetadddot4 times -F4^5 (zero at the extremes of thetaddot4), degree (5, 5)."""
        f = self.partials(t1, t4)
        f1, f4 = f["1"], f["4"]
        # theta4''' F4^4 with d1 = -F1/F4 and d2 = -N/F4^3, N = F11 F4^2 - 2 F14 F1 F4 + F44 F1^2
        n = f["11"] * f4**2 - 2 * f["14"] * f1 * f4 + f["44"] * f1**2
        cubic = f["111"] * f4**3 - 3 * f["114"] * f1 * f4**2 + 3 * f["144"] * f1**2 * f4
        cubic = cubic - f["444"] * f1**3
        return cubic * f4 - 3 * (f["14"] * f4 - f["44"] * f1) * n

    def g_jerk4(self, t1, t4):
        """d^4 theta4 / d theta1^4 times F4^7, degree (7, 7): zero at the extremes of the
        output jerk at constant input rate. Each order of implicit differentiation of Eq. (1)
        divides by F4 twice more (d^k theta4 / d theta1^k = N_k / F4^(2k-1), N_1 = -F1), so
        the product is the trigonometric polynomial N_4."""
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return self.taylor_array(t1, t4, 4)[3] * self.partials(t1, t4)["4"] ** 7

    def resultant_angles(self, g: Trig, deg: tuple[int, int]) -> np.ndarray:
        """Real roots theta1 (radians) of R(v1) = Res_v4(Eq. 5, G), G = g (1+v1^2)^p (1+v4^2)^q.

        R has degree D <= 4(p + q) in v1. With v1 = tan(theta1/2) = -i (z - 1)/(z + 1) and
        z = e^{i theta1}, R(v1) (z + 1)^D is a polynomial of degree D in z whose roots on the
        unit circle are the real roots (a root at z = -1 is theta1 = 180 deg, where R drops
        degree). Roots on the unit circle are well conditioned, unlike roots spread along the
        real v1 axis; the coefficients come exactly from an FFT of samples on that circle.
        """
        a1, _, a3, _ = self.a
        A, B, C, D = (self.coefficients[k] for k in "ABCD")
        p, q = deg
        deg_r = 4 * (p + q)
        n = 1 << math.ceil(math.log2(deg_r + 1))
        h = 2 * math.pi / n
        # Offset the samples from theta1 = 180 deg (z = -1) and from the zeros of A v1^2 + C
        # (where a root v4 runs off to infinity) by as much as the grid allows.
        bad = [math.pi]
        if A != 0 and -C / A > 0:
            r = math.sqrt(-C / A)
            bad += [2 * math.atan(r), -2 * math.atan(r)]

        def clearance(frac: float) -> float:
            return min(abs(math.remainder(b - frac * h, h)) for b in bad)

        delta = h * max((0.5, 0.25, 0.75, 0.375, 0.625, 0.125, 0.875), key=clearance)
        t1 = delta + h * np.arange(n)
        z = np.exp(1j * t1)
        v1 = np.tan(t1 / 2)
        lead, mid, const = A * v1 * v1 + C, -8 * a1 * a3 * v1, B * v1 * v1 + D
        disc = np.sqrt((mid * mid - 4 * lead * const).astype(complex))
        res = lead ** (2 * q) * (1 + v1 * v1) ** (2 * p) * (z + 1) ** deg_r
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for sgn in (1.0, -1.0):
                v4 = (-mid + sgn * disc) / (2 * lead)
                res = res * g(t1, 2 * np.arctan(v4)) * (1 + v4 * v4) ** q
        if not np.all(np.isfinite(res)):
            # A = C = 0 (e.g. a rhombus): Eq. (5) is linear in v4 and the formula above does not
            # apply; the branch pieces supply the candidates instead.
            return np.array([])
        coef = np.fft.fft(res) / n * np.exp(-1j * delta * np.arange(n))  # coef[k]: z^k
        coef = coef[: deg_r + 1]  # the degree bound; the rest is rounding noise
        coef[np.abs(coef) < 1e-13 * np.max(np.abs(coef))] = 0.0
        nz = np.nonzero(coef)[0]
        if nz.size == 0:
            return np.array([])
        try:
            roots = np.roots(coef[: nz[-1] + 1][::-1])
        except np.linalg.LinAlgError:  # pragma: no cover - non-finite input is excluded above
            return np.array([])
        # generous: a candidate that is not a root on a real branch is rejected after polishing
        keep = np.abs(np.abs(roots) - 1.0) <= UNIT_CIRCLE_TOL
        return np.sort(np.angle(roots[keep]))


UNIT_CIRCLE_TOL = 2e-2
"""How far from the unit circle a root z of the resultant may lie and still be a candidate:
clustered roots (a double root split by rounding) sit up to about 1e-2 off the circle."""


@dataclass(frozen=True)
class _Condition:
    """One extremum condition: the trigonometric polynomial g (a method of _Freudenstein) and
    its degree (p, q) in (t1, t4)."""

    key: str
    g: str
    degree: tuple[int, int]


RATIO = _Condition("ratio", "g_p13", (3, 3))
UNIT = _Condition("unit", "g_parallel", (1, 1))
ALPHA4 = _Condition("alpha4", "g_jerk", (5, 5))
JERK4 = _Condition("jerk4", "g_jerk4", (7, 7))
CONDITIONS = (RATIO, UNIT, ALPHA4)

# ---------------------------------------------------------------------------------------------
# Branch pieces and their Chebyshev series
# ---------------------------------------------------------------------------------------------

_N = 32  # Chebyshev points per piece (first kind: a piece's ends are never evaluated)
_X = np.cos(np.pi * (np.arange(_N) + 0.5) / _N)
_DCT = (2.0 / _N) * np.cos(np.outer(np.arange(_N), np.pi * (np.arange(_N) + 0.5) / _N))
_DCT[0] *= 0.5
_SERIES_TOL = 1e-12  # a piece is resolved when its last coefficients are this small (relative)
_MIN_WIDTH = 1e-7  # radians of u: narrower pieces are taken as they are
_MAX_PIECES = 150
_CLUSTER = 1e-6  # radians of theta1: polished roots closer than this are one cluster


@dataclass(frozen=True)
class _Segment:
    """One smooth stretch of mode sigma's branch, parametrised by u in [u0, u1]: theta1 = u for
    a crank; theta1 = s (centre - half cos u) for a rocker interval, which makes the square
    root at its toggles (u = 0 and pi) analytic in u. ``kind`` says which closed form of the
    triangle's height is exact there ("crank", or the rocker interval "A" (-tmax, tmax), "B"
    (tmin, 2 pi - tmin), "C" tmin < |theta1| < tmax)."""

    sigma: int
    u0: float
    u1: float
    kind: str = "crank"
    centre: float = 0.0
    half: float = 0.0
    s: float = 1.0

    def t1(self, u):
        if self.kind == "crank":
            return u
        return self.s * (self.centre - self.half * np.cos(u))

    def u_of(self, t1: float) -> float | None:
        """The u of an angle theta1 (radians) on this segment, or None."""
        if self.kind == "crank":
            u = math.remainder(t1, 2 * math.pi)
            if u == -math.pi and self.u1 > 0:
                u = math.pi
        else:
            t = self.centre + math.remainder(self.s * t1 - self.centre, 2 * math.pi)
            x = (self.centre - t) / self.half
            if abs(x) > 1.0:
                return None
            u = math.acos(x)
        return u if self.u0 <= u <= self.u1 else None


class _Branch:
    """theta4 along a segment by the circle intersection of the kernel (P23 is the apex over the
    diagonal P12-P34), with the triangle's squared height 16 A^2 = (S^2 - d^2)(d^2 - T^2),
    S = a2 + a3, T = a2 - a3, written so that it keeps its relative accuracy where it vanishes:
    at a rocker's toggles (through the exact offsets theta1 - toggle = 2 half sin^2(u/2)) and at
    the flat poses theta1 = 0, 180 deg (through 1 -+ cos theta1 = 2 sin^2, 2 cos^2). A private
    kernel: the public one snaps nearly flat triangles to flat, which would put a kink into the
    otherwise analytic branch."""

    def __init__(self, lk: Linkage):
        a1, a2, a3, a4 = lk.a
        self.a = lk.a
        S, T, P = a2 + a3, a2 - a3, 2 * a1 * a4
        self.P = P
        # 1 - c and 1 + c of the cosine bounds c_S (outer toggle), c_T (inner), factored
        self.one_minus = {"S": (S - a1 + a4) * (S + a1 - a4) / P,
                          "T": (T - a1 + a4) * (T + a1 - a4) / P}
        self.one_plus = {"S": (a1 + a4 - S) * (a1 + a4 + S) / P,
                         "T": (a1 + a4 - T) * (a1 + a4 + T) / P}
        self.cS, self.cT = 1.0 - self.one_minus["S"], 1.0 - self.one_minus["T"]
        self.t_max = math.acos(max(-1.0, min(1.0, self.cS)))
        self.t_min = math.acos(max(-1.0, min(1.0, self.cT)))

    def factors(self, seg: _Segment, u: np.ndarray, t1: np.ndarray):
        """(cos t1 - c_S, c_T - cos t1): both >= 0 on the motion."""
        s2 = np.sin(0.5 * t1) ** 2
        c2 = np.cos(0.5 * t1) ** 2
        near0 = np.abs(np.remainder(t1 + math.pi, 2 * math.pi) - math.pi) <= 0.5 * math.pi
        fs = np.where(near0, self.one_minus["S"] - 2 * s2, 2 * c2 - self.one_plus["S"])
        ft = np.where(near0, 2 * s2 - self.one_minus["T"], self.one_plus["T"] - 2 * c2)
        if seg.kind != "crank":
            e_lo = 2 * seg.half * np.sin(0.5 * u) ** 2  # exact offsets from the two ends
            e_hi = 2 * seg.half * np.cos(0.5 * u) ** 2
            if seg.kind == "A":
                fs = 2 * np.sin(0.5 * e_lo) * np.sin(0.5 * e_hi)
            elif seg.kind == "B":
                ft = 2 * np.sin(0.5 * e_lo) * np.sin(0.5 * e_hi)
            else:  # |t1| = t_min + e_lo = t_max - e_hi
                at = np.abs(t1)
                ft = 2 * np.sin(0.5 * (at + self.t_min)) * np.sin(0.5 * e_lo)
                fs = 2 * np.sin(0.5 * (self.t_max + at)) * np.sin(0.5 * e_hi)
        return fs, ft

    def t4(self, seg: _Segment, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a1, a2, a3, a4 = self.a
        u = np.asarray(u, float)
        t1 = seg.t1(u)
        fs, ft = self.factors(seg, u, t1)
        h2 = np.maximum(self.P * self.P * fs * ft, 0.0)
        s2 = np.sin(0.5 * t1) ** 2
        dx = (a4 - a1) + 2 * a1 * s2  # D = P34 - P12, without cancellation at theta1 = 0
        dy = -a1 * np.sin(t1)
        d2 = (a1 - a4) ** 2 + 4 * a1 * a4 * s2
        with np.errstate(divide="ignore", invalid="ignore"):
            km1 = (a2 * a2 - a3 * a3 - d2) / (2 * d2)  # k - 1: P23 - P34 = (k - 1) D + g n
            g = -seg.sigma * np.sqrt(h2) / (2 * d2)
        return t1, np.arctan2(km1 * dy + g * dx, km1 * dx - g * dy)


_BOUND_TOL = 1e-12
"""How far inside [-1, 1] a cosine bound of theta1 must be to make the input a rocker (a
change-point linkage's bound is 1 or -1 up to rounding, and its input turns fully)."""


def _segments(lk: Linkage, sigma: int) -> list[_Segment]:
    """The segments of mode sigma's branch, cut at theta1 = 0 and 180 deg (the only possible
    flat poses, where a change-point linkage's branches cross)."""
    br = _Branch(lk)
    outer = br.one_plus["S"] > _BOUND_TOL  # |theta1| <= t_max < pi
    inner = br.one_minus["T"] > _BOUND_TOL  # |theta1| >= t_min > 0
    pi, h = math.pi, 0.5 * math.pi
    if not (outer or inner):
        return [_Segment(sigma, -pi, 0.0), _Segment(sigma, 0.0, pi)]
    if outer and inner:  # tmin < |theta1| < tmax: no flat pose inside
        half, centre = 0.5 * (br.t_max - br.t_min), 0.5 * (br.t_max + br.t_min)
        return [_Segment(sigma, 0.0, pi, "C", centre, half, s) for s in (1.0, -1.0)]
    if outer:  # (-tmax, tmax), cut at theta1 = 0 (u = pi/2)
        return [_Segment(sigma, a, b, "A", 0.0, br.t_max) for a, b in ((0.0, h), (h, pi))]
    return [_Segment(sigma, a, b, "B", pi, pi - br.t_min) for a, b in ((0.0, h), (h, pi))]


def _branch_values(lk: Linkage, fr: _Freudenstein, seg: _Segment, u: np.ndarray,
                   conds: tuple[_Condition, ...], br: _Branch | None = None) -> np.ndarray:
    """g of each condition along the segment at parameters u (shape (len(conds), len(u)))."""
    t1, t4 = (br or _Branch(lk)).t4(seg, u)
    return np.array([getattr(fr, c.g)(t1, t4) for c in conds])


def _noisy_values(lk: Linkage, fr: _Freudenstein, seg: _Segment, u: np.ndarray,
                  conds: tuple[_Condition, ...], br: _Branch) -> tuple[np.ndarray, np.ndarray]:
    """g of each condition at u, and the rounding level of each row: what an error of a few
    units in the last place of theta1 and theta4 does to g (from the partial slopes)."""
    t1, t4 = br.t4(seg, u)
    h = 1e-7
    vals, noise = [], []
    for c in conds:
        g = getattr(fr, c.g)
        v = g(t1, t4)
        slope = np.abs(g(t1, t4 + h) - v) + np.abs(g(t1 + h, t4) - v)
        vals.append(v)
        noise.append(np.max(slope) / h * 8 * np.finfo(float).eps * (1 + np.max(np.abs(t1))))
    return np.array(vals), np.array(noise)


def _pieces(values: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], u0: float,
            u1: float):
    """Adaptive Chebyshev pieces: [(a, b, coef)] with coef of shape (conditions, _N), halving a
    piece until every condition's series has decayed to _SERIES_TOL of its largest term, or to
    the rounding level of its samples (a branch on which g is nearly zero everywhere)."""
    stack, out = [(u0, u1)], []
    while stack:
        a, b = stack.pop()
        vals, noise = values(0.5 * (a + b) + 0.5 * (b - a) * _X)
        coef = vals @ _DCT.T
        big = np.max(np.abs(coef), axis=1)
        tail = np.max(np.abs(coef[:, -4:]), axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(big > 0, tail / big, 0.0)
        ok = (ratio <= _SERIES_TOL) | (tail <= 10 * noise)  # resolved, or at rounding level
        done = bool(np.all(ok)) or not np.all(np.isfinite(coef))
        if done or b - a < _MIN_WIDTH or len(out) + len(stack) > _MAX_PIECES:
            out.append((a, b, coef))
        else:
            m = 0.5 * (a + b)
            stack += [(m, b), (a, m)]
    return sorted(out, key=lambda p: p[0])


def _series_roots(c: np.ndarray, a: float, b: float) -> list[float]:
    """Real roots in [a, b] of a Chebyshev series on [a, b]."""
    if not np.all(np.isfinite(c)):
        return []
    if abs(c[0]) > np.sum(np.abs(c[1:])):  # |T_k| <= 1: the series cannot vanish on [-1, 1]
        return []
    big = np.max(np.abs(c))
    nz = np.nonzero(np.abs(c) > 1e-14 * big)[0]
    if nz.size == 0 or nz[-1] == 0:
        return []
    x = cheb.chebroots(c[: nz[-1] + 1])
    x = x[(np.abs(x.imag) <= 1e-6) & (np.abs(x.real) <= 1.0 + 1e-9)].real
    return list(0.5 * (a + b) + 0.5 * (b - a) * np.clip(x, -1.0, 1.0))


# ---------------------------------------------------------------------------------------------
# Special linkages
# ---------------------------------------------------------------------------------------------


def special(linkage: Linkage) -> str | None:
    """``"rhombus"``, ``"parallelogram"`` (a1 = a3, a2 = a4), ``"kite"`` (a1 = a2 and a3 = a4,
    or a1 = a4 and a2 = a3) or None; lengths equal to [`REL_TOL`][fourbar.linkage.REL_TOL] of the
    size, the tolerance of the change-point class to which all of them belong."""
    a1, a2, a3, a4 = linkage.a
    tol = REL_TOL * linkage.scale

    def eq(x: float, y: float) -> bool:
        return abs(x - y) <= tol

    para = eq(a1, a3) and eq(a2, a4)
    kite = (eq(a1, a2) and eq(a3, a4)) or (eq(a1, a4) and eq(a2, a3))
    if para and kite:
        return "rhombus"
    return "parallelogram" if para else "kite" if kite else None


def _constant_branch(lk: Linkage, seg: _Segment) -> ConstantRatio | None:
    """Whether a crank segment (0 < |theta1| < 180) runs on a branch with a constant ratio: the
    parallelogram branch (theta4 = theta1, ratio 1) of a1 = a3, a2 = a4, or the folded branch
    (P23 on P14, theta4 = 180 deg, ratio 0) of a1 = a2, a3 = a4. Decided at the segment's middle
    from the pose itself; both branches are exact solutions of Eq. (1) for such lengths."""
    kind = special(lk)
    if kind is None or seg.half != 0.0:
        return None
    a1, a2, a3, a4 = lk.a
    tol = REL_TOL * lk.scale
    t1 = 0.5 * (seg.u0 + seg.u1)
    t4 = float(angles(lk.a, np.array([t1]), 1, seg.sigma)[0, 3])
    lo, hi = math.degrees(seg.u0), math.degrees(seg.u1)
    def near(x: float) -> bool:
        return abs(math.remainder(x, 2 * math.pi)) < 1e-6

    if abs(a1 - a3) <= tol and abs(a2 - a4) <= tol and near(t4 - t1):
        return ConstantRatio(lo, hi, 1.0, "parallelogram")
    if abs(a1 - a2) <= tol and abs(a3 - a4) <= tol and near(t4 - math.pi):
        return ConstantRatio(lo, hi, 0.0, "folded")
    return None


# ---------------------------------------------------------------------------------------------
# Roots along a mode
# ---------------------------------------------------------------------------------------------


def _mode_roots(lk: Linkage, sigma: int, conds: tuple[_Condition, ...],
                fr: _Freudenstein | None = None):
    """{condition key: sorted (theta1, theta4) (radians, theta1 in (-pi, pi])} of the sign
    changes of g along mode sigma, and the constant-ratio stretches. ``lk`` has unit size;
    ``fr`` may be a subclass of `_Freudenstein` with more conditions (the coupler point's,
    `fourbar.coupler_extrema`)."""
    fr, br = fr or _Freudenstein(lk), _Branch(lk)
    segs, constant = [], []
    for seg in _segments(lk, sigma):
        c = _constant_branch(lk, seg)
        (constant if c else segs).append(c or seg)
    cands: list[tuple[int, _Segment, float]] = []
    for seg in segs:
        for a, b, coef in _pieces(lambda u, s=seg: _noisy_values(lk, fr, s, u, conds, br),
                                  seg.u0, seg.u1):
            for i in range(len(conds)):
                cands += [(i, seg, u) for u in _series_roots(coef[i], a, b)]
    if segs:
        for i, c in enumerate(conds):
            for t1 in fr.resultant_angles(getattr(fr, c.g), c.degree):
                cands += [(i, s, u) for s in segs if (u := s.u_of(float(t1))) is not None]
    return _accept(fr, br, conds, cands), constant


def _secant(fn: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, step: float) -> np.ndarray:
    """Secant iterations on a smooth function, for many starting points at once; a point keeps
    its start where the iterations end with a larger |fn| or wander off."""
    f_start = fn(x0)
    xa, fa = x0, f_start
    x, f = x0 + step, fn(x0 + step)
    for _ in range(12):
        with np.errstate(divide="ignore", invalid="ignore"):
            nxt = x - f * (x - xa) / (f - fa)
        nxt = np.where(np.isfinite(nxt) & (f != fa), nxt, x)
        if np.all(np.abs(nxt - x) <= 1e-15 * np.maximum(1.0, np.abs(x))):
            x, f = nxt, fn(nxt)
            break
        xa, fa, x, f = x, f, nxt, fn(nxt)
    ok = np.isfinite(f) & (np.abs(f) <= np.abs(f_start)) & (np.abs(x - x0) <= 1e3 * step)
    return np.where(ok, x, x0)


def _accept(fr: _Freudenstein, br: _Branch, conds: tuple[_Condition, ...],
            cands: list[tuple[int, _Segment, float]]) -> dict[str, list[tuple[float, float]]]:
    """Polish each candidate (condition index, segment, u) on its g along its segment and keep
    the sign changes, once each: {condition key: sorted (theta1, theta4)}. All candidates of a
    segment are polished together (one evaluation of the branch per step)."""
    gs = [getattr(fr, c.g) for c in conds]
    polished: list[list[tuple[float, float, _Segment, float]]] = [[] for _ in conds]
    for seg in dict.fromkeys(s for _, s, _ in cands):
        which = np.array([i for i, s, _ in cands if s is seg])

        def along(u: np.ndarray, seg: _Segment = seg, which: np.ndarray = which) -> np.ndarray:
            t1, t4 = br.t4(seg, u)
            return np.choose(which, [g(t1, t4) for g in gs])

        u = np.array([v for _, s, v in cands if s is seg])
        u = np.clip(_secant(along, u, 1e-7 * (seg.u1 - seg.u0)), seg.u0, seg.u1)
        for i, t, r, x in zip(which, seg.t1(u), along(u), u, strict=True):
            polished[i].append((float(t), abs(float(r)), seg, float(x)))
    # candidates that polish within _CLUSTER of each other are one root, or a pair of roots
    # closer than can be told apart: the cluster is kept (once) only if g changes sign across it
    # (condition, best member, cluster's u-span, gap in u to the next clusters: the gap bounds
    # steps taken in u below, and on a narrow rocker dtheta1/du is small, so a gap in theta1
    # would shrink those steps until a real root no longer stood out of the rounding level)
    distinct = []
    for i, found in enumerate(polished):
        found.sort(key=lambda p: (id(p[2]), p[0]))
        groups: list[list[tuple[float, float, _Segment, float]]] = []
        for p in found:
            if groups and p[2] is groups[-1][-1][2] and p[0] - groups[-1][-1][0] <= _CLUSTER:
                groups[-1].append(p)
            else:
                groups.append([p])
        for k, grp in enumerate(groups):
            near = [abs(groups[j][0][3] - grp[0][3]) for j in (k - 1, k + 1)
                    if 0 <= j < len(groups) and groups[j][0][2] is grp[0][2]]
            us = [p[3] for p in grp]
            distinct.append((i, min(grp, key=lambda p: p[1]), (min(us), max(us)),
                             min(near, default=np.inf)))
    roots: list[list[tuple[float, float]]] = [[] for _ in conds]
    for seg in dict.fromkeys(p[2] for _, p, _, _ in distinct):
        rows = [r for r in distinct if r[1][2] is seg]
        n = len(rows)
        which = np.tile(np.array([r[0] for r in rows]), 7)
        u = np.array([r[1][3] for r in rows])
        lo_u, hi_u = np.array([r[2][0] for r in rows]), np.array([r[2][1] for r in rows])
        gap = np.array([r[3] for r in rows])
        d, far, e = np.minimum(1e-7, 0.4 * gap), np.minimum(1e-4, 0.4 * gap), 1e-9
        # an extremum is a sign change of g (a tangency is not); tested in u, because theta1
        # folds back at a rocker's toggle. And a significant one: g a little way off the root
        # must stand out of g's rounding level (else the "root" is rounding noise on a branch
        # where g is nearly zero throughout), judged from g's slopes and from its wobble on a
        # 1e-9 stencil (where the true g is a straight line)
        t1, t4 = br.t4(seg, np.concatenate([lo_u - d, hi_u + d, u - far, u + far, u - e, u,
                                            u + e]))
        vals = np.choose(which, [g(t1, t4) for g in gs])
        h = 1e-7
        slope = (np.abs(np.choose(which, [g(t1, t4 + h) for g in gs]) - vals)
                 + np.abs(np.choose(which, [g(t1 + h, t4) for g in gs]) - vals))
        noise = slope / h * 8 * np.finfo(float).eps * (1 + np.abs(t1))
        lo, hi = vals[:n], vals[n: 2 * n]
        size = np.maximum(np.abs(vals[2 * n: 3 * n]), np.abs(vals[3 * n: 4 * n]))
        wobble = np.abs(vals[4 * n: 5 * n] - 2 * vals[5 * n: 6 * n] + vals[6 * n:])
        level = 1e3 * np.maximum(np.maximum.reduce([noise[k * n: (k + 1) * n] for k in range(7)]),
                                 wobble)
        keep = np.isfinite(lo) & np.isfinite(hi) & (lo * hi < 0) & (size > level)
        for k in np.nonzero(keep)[0]:
            x = math.remainder(float(t1[5 * n + k]), 2 * math.pi)
            roots[which[k]].append((x + 2 * math.pi if x <= -math.pi else x,
                                    float(t4[5 * n + k])))
    out = {}
    for c, found in zip(conds, roots, strict=True):
        found.sort()
        mine2: list[tuple[float, float]] = []
        for r in found:  # a root on a cut between two segments is found on both sides
            if all(abs(math.remainder(r[0] - q[0], 2 * math.pi)) > 1e-9 for q in mine2):
                mine2.append(r)
        out[c.key] = mine2
    return out


FLAT_TOL = 1e-6
"""On a change-point linkage, roots within this many radians of a flat pose (theta1 = 0 or 180
deg, where the chain folds flat) are that pose itself seen through rounding (every joint rate
vanishes there)."""


def flat_poses(lk: Linkage) -> tuple[float, ...]:
    """theta1 (radians: 0.0 and/or pi) at which the driver-1 chain of a change-point linkage lies
    flat on the ground line. The diagonal P12-P34 is |a4 - a1| at theta1 = 0 and a1 + a4 at
    180 deg; the pose is flat where it equals a2 + a3 or |a2 - a3|, to the classification's
    tolerance (that difference is the Grashof excess at the flat pose). Usually only one of the
    two is flat: Linkage(2, 4, 5, 1) folds at 0 but has a proper triangle (3, 4, 5) at 180."""
    a1, a2, a3, a4 = lk.a
    tol = 4 * REL_TOL * lk.scale  # a few roundings of the sums beyond grashof_class's
    out = []
    for t1, d in ((0.0, abs(a4 - a1)), (math.pi, a1 + a4)):
        if min(abs(d - (a2 + a3)), abs(d - abs(a2 - a3))) <= tol:
            out.append(t1)
    return tuple(out)


def _regular(lk: Linkage, roots: list[tuple[float, float]], what: str,
             notes: list[str]) -> list[tuple[float, float]]:
    """Drop flat change-point poses, where every joint rate vanishes, the ratio is 0/0 and the
    mode passes from one branch to the other: on a change-point linkage these are theta1 = 0
    and/or 180 deg exactly (all four joints on the ground line; `flat_poses`). A root at the
    other of the two, where the chain is a proper triangle, is a regular extreme."""
    if lk.grashof != "change-point":
        return roots
    flat = flat_poses(lk)
    keep = []
    for t1, t4 in roots:
        if any(abs(math.remainder(t1 - f, 2 * math.pi)) < FLAT_TOL for f in flat):
            notes.append(f"{what}: theta1 = {math.degrees(t1):.4f} is at (or next to) a change "
                         "point (flat pose, branches cross, ratio undefined); left out")
        else:
            keep.append((t1, t4))
    return keep


def _kind(d_next: float) -> str:
    """An extremum is a maximum where the next derivative is negative."""
    return "max" if d_next < 0 else "min"


@dataclass(frozen=True)
class _ModeResult:
    ratio: tuple[RatioExtremum, ...]
    unit: tuple[UnitRatio, ...]
    alpha4: tuple[Alpha4Extremum, ...]
    constant: tuple[ConstantRatio, ...]
    notes: tuple[str, ...]
    jerk4: tuple[Jerk4Extremum, ...] = ()


def _solve_mode(linkage: Linkage, sigma: int, omega1: float,
                conds: tuple[_Condition, ...] = CONDITIONS) -> _ModeResult:
    """All extremes of one mode for the conditions asked for."""
    size, lk = linkage.scale, Linkage(*linkage.unit)  # angles depend on ratios only
    fr = _Freudenstein(lk)
    notes: list[str] = []
    roots, constant = _mode_roots(lk, sigma, conds)
    w = float(omega1)
    ratio, unit, alpha4 = [], [], []
    for t1, t4 in _regular(lk, roots.get("ratio", []), "ratio", notes):
        d1, _, d3 = fr.taylor(t1, t4, 3)
        xn, xd, *_ = fr.p13_parts(t1, t4)
        ratio.append(RatioExtremum(math.degrees(t1), float(d1),
                                   float(xn / xd) * size if xd != 0 else None, _kind(d3)))
    for t1, t4 in _regular(lk, roots.get("unit", []), "unit", notes):
        unit.append(UnitRatio(math.degrees(t1), math.degrees(t4) % 360.0))
    for t1, t4 in _regular(lk, roots.get("alpha4", []), "alpha4", notes):
        d1, d2, _, d4 = fr.taylor(t1, t4, 4)
        alpha4.append(Alpha4Extremum(math.degrees(t1), d1 * w, d2 * w * w, _kind(d4)))
    jerk4 = []
    for t1, t4 in _regular(lk, roots.get("jerk4", []), "jerk4", notes):
        d1, d2, d3, _, d5 = fr.taylor(t1, t4, 5)
        jerk4.append(Jerk4Extremum(math.degrees(t1), d1 * w, d2 * w * w, d3 * w**3,
                                   _kind(d5 * w)))
    for c in constant:
        what = ("the parallelogram branch: theta4 = theta1" if c.branch == "parallelogram"
                else "the folded branch: P23 stays on P14, theta4 = 180")
        notes.append(f"for theta1 in ({c.theta1_from:g}, {c.theta1_to:g}) this mode runs on "
                     f"{what}, so thetadot4/thetadot1 = {c.ratio:g} identically and "
                     "thetaddot4 = 0: no extremes and no isolated unit-ratio poses there")
        other = (-180.0, 0.0) if c.theta1_from == 0.0 else (0.0, 180.0)
        if c.branch == "parallelogram" and len(constant) == 1:
            a1, a2 = lk.a[0], lk.a[1]
            notes.append(f"for theta1 in ({other[0]:g}, {other[1]:g}) this mode runs on the "
                         "anti-parallelogram branch: tan(theta4/2) = k tan(theta1/2) with "
                         f"k = (a1 + a2)/(a1 - a2) = {(a1 + a2) / (a1 - a2):.6g}")
        elif c.branch == "folded" and len(constant) == 1:
            notes.append(f"for theta1 in ({other[0]:g}, {other[1]:g}) this mode runs on the "
                         "kite branch: P23 is P14 mirrored in the line P12-P34")
    return _ModeResult(tuple(ratio), tuple(unit), tuple(alpha4), tuple(constant), tuple(notes),
                       tuple(jerk4))


def output_derivatives(linkage: Linkage, theta1: float, mode: object = "minus",
                       omega1: float = 1.0, order: int = 3) -> tuple[float, ...]:
    """Time derivatives of theta4 up to ``order`` at constant thetadot1 = omega1 (rad/s): order 1
    is omega4 (Eq. 15), 2 is alpha4 (Eq. 39), 3 the output jerk, and so on.

    Implicit differentiation of Freudenstein's equation (Eq. 1) carried to any order by
    truncated Taylor series: d^k theta4/dt^k = (d^k theta4/d theta1^k) omega1^k.

    Examples
    --------
    >>> lk = Linkage(5, 6, 8, 2)
    >>> [round(x, 4) for x in output_derivatives(lk, 12.368510, "minus", 10.0, 2)]
    [14.7804, -96.1559]
    """
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 1:
        raise FourbarError(f"order must be a positive integer, got {order!r}")
    lk = Linkage(*linkage.unit)
    sigma = mode_sign(mode)
    t1 = math.radians(float(theta1))
    try:
        t4 = float(angles(lk.a, np.array([t1]), 1, sigma)[0, 3])
    except FourbarError:
        raise FourbarError(f"theta1 = {theta1} is outside the range of motion of "
                           f"{linkage}") from None
    d = _Freudenstein(lk).taylor(t1, t4, int(order))
    w = float(omega1)
    return tuple(float(x) * w ** (k + 1) for k, x in enumerate(d))


def ratio_extrema(linkage: Linkage, mode: object = "minus", notes: list | None = None) -> list:
    """Extremes of thetadot4/thetadot1 in one assembly mode: the roots of dP13/dtheta1 (Eq. 32).

    Returns ``[{"theta1", "ratio", "P13", "kind"}]`` sorted by theta1 (degrees in (-180, 180]);
    ``P13`` is the x-coordinate of the centre on the ground line, ``kind`` "max" or "min".
    """
    r = _solve_mode(linkage, mode_sign(mode), 1.0, (RATIO,))
    if notes is not None:
        notes += r.notes
    return [e.to_dict() for e in r.ratio]


def unit_ratio_poses(linkage: Linkage, mode: object = "minus", notes: list | None = None) -> list:
    """Poses where the coupler is parallel to the ground line, so P13 is at infinity and
    thetadot4/thetadot1 = 1 (Table II, Eqs. 33-38): ``[{"theta1", "theta4"}]`` in degrees."""
    r = _solve_mode(linkage, mode_sign(mode), 1.0, (UNIT,))
    if notes is not None:
        notes += r.notes
    return [e.to_dict() for e in r.unit]


def alpha4_extrema(
    linkage: Linkage, mode: object = "minus", omega1: float = 1.0, notes: list | None = None
) -> list:
    """Extremes of thetaddot4 at constant thetadot1 = omega1 (Table IV): the roots of thetadddot4
    = 0.

    Returns ``[{"theta1", "omega4", "alpha4", "kind"}]`` (degrees, rad/s, rad/s^2).
    """
    r = _solve_mode(linkage, mode_sign(mode), _check_omega(omega1), (ALPHA4,))
    if notes is not None:
        notes += r.notes
    return [e.to_dict() for e in r.alpha4]


def _check_omega(omega1: object) -> float:
    w = float(omega1)  # type: ignore[arg-type]
    if not math.isfinite(w) or w == 0.0 or abs(w) > 1e100:
        raise FourbarError("omega1 must be a finite, non-zero rate of at most 1e100 rad/s "
                           "(at rest theta4'' is zero everywhere)")
    return w


def transmission_extrema(linkage: Linkage, mode: object = "minus") -> list:
    """Extremes of the transmission angle mu over the motion of one mode (Lecture 7).

    Along the motion cos mu = (a2^2 + a3^2 - d^2) / (2 a2 a3) with d^2 = a1^2 + a4^2 -
    2 a1 a4 cos theta1, so d(cos mu)/d theta1 = -(a1 a4 / (a2 a3)) sin theta1, which in the
    half-angle v1 = tan(theta1/2) is -(a1 a4 / (a2 a3)) 2 v1 / (1 + v1^2): its roots are
    v1 = 0 (theta1 = 0) and, where the numerator drops degree, v1 = infinity (theta1 = 180),
    exactly, in either mode (mu does not depend on the mode). The other extremes are the ends
    of a rocker input's range, where the coupler and output link fold (mu = 0 or 180 deg: d
    equals |a2 - a3| or a2 + a3).

    Returns ``[TransmissionExtremum]`` sorted by theta1 (degrees in (-180, 180]).

    Examples
    --------
    >>> [(e.theta1, round(e.transmission, 4), e.kind)
    ...  for e in transmission_extrema(Linkage(2, 4, 5, 6))]   # a crank-rocker
    [(0.0, 51.3178, 'min'), (180.0, 125.0996, 'max')]
    """
    sigma = mode_sign(mode)
    lk = Linkage(*linkage.unit)
    a1, a2, a3, a4 = lk.a
    tol = REL_TOL * lk.scale
    out = []
    rom = linkage.range_of_motion(1)
    spans = [(-180.0, 180.0)] if rom is None else rom

    def inside(t: float) -> bool:
        return any(lo <= t <= hi or lo <= t + 360.0 <= hi for lo, hi in spans)

    ends = set()
    if rom is not None:
        for lo, hi in rom:
            if (lo, hi) != (-180.0, 180.0):
                ends.update(x for x in (lo, hi) if x not in (-180.0, 180.0))
    for t1, d in ((0.0, abs(a1 - a4)), (180.0, a1 + a4)):
        if not inside(t1):
            continue
        cos_mu = (a2 * a2 + a3 * a3 - d * d) / (2 * a2 * a3)
        flat = abs(d - (a2 + a3)) <= tol or abs(d - abs(a2 - a3)) <= tol
        mu = 180.0 if abs(d - (a2 + a3)) <= tol else 0.0 if flat else math.degrees(
            math.acos(max(-1.0, min(1.0, cos_mu))))
        out.append(TransmissionExtremum(t1, mu, "min" if t1 == 0.0 else "max",
                                        "change-point" if flat else "crossing"))
    for t1 in sorted(ends):
        t = math.remainder(t1, 360.0)
        t = 180.0 if t == -180.0 else t
        if any(abs(e.theta1 - t) < 1e-9 for e in out):
            continue
        # the end of the range: the diagonal is a2 + a3 (mu = 180) or |a2 - a3| (mu = 0)
        d2 = (a1 - a4) ** 2 + 4 * a1 * a4 * math.sin(math.radians(t) / 2) ** 2
        big = abs(d2 - (a2 + a3) ** 2) < abs(d2 - (a2 - a3) ** 2)
        out.append(TransmissionExtremum(t, 180.0 if big else 0.0, "max" if big else "min",
                                        "dead-centre"))
    del sigma  # the same in both modes
    return sorted(out, key=lambda e: e.theta1)


def jerk4_extrema(linkage: Linkage, mode: object = "minus", omega1: float = 1.0,
                  notes: list | None = None) -> list:
    """Extremes of the output jerk (the third time derivative of theta4) at constant input
    rate omega1 (Lecture 9): the sign changes of d^4 theta4 / d theta1^4, found as the roots
    of its numerator N_4 (`_Freudenstein.g_jerk4`, degree (7, 7)) like the paper's
    extremes: the resultant in v1 and the branch's Chebyshev pieces, polished and certified
    by a sign change.

    Returns ``[Jerk4Extremum]`` sorted by theta1 (degrees in (-180, 180]).
    """
    r = _solve_mode(linkage, mode_sign(mode), _check_omega(omega1), (JERK4,))
    if notes is not None:
        notes += r.notes
    return list(r.jerk4)


def extrema(linkage: Linkage, omega1: float = 1.0, beyond: bool = False,
            coupler: tuple[float, float] | None = None) -> Extrema:
    """Extreme velocity ratios, unit-ratio poses and extremes of thetaddot4 at constant thetadot1,
    in both assembly modes ([`ratio_extrema`][fourbar.extrema.ratio_extrema],
    [`unit_ratio_poses`][fourbar.extrema.unit_ratio_poses],
    [`alpha4_extrema`][fourbar.extrema.alpha4_extrema]).

    Parameters
    ----------
    linkage : Linkage
    omega1 : float
        The constant input rate thetadot1 in rad/s (scales omega4 by omega1, alpha4 by omega1^2).
    beyond : bool
        Also the extremes of the transmission angle
        ([`transmission_extrema`][fourbar.extrema.transmission_extrema]) and of the output jerk
        ([`jerk4_extrema`][fourbar.extrema.jerk4_extrema]), as ``transmission_extrema`` and
        ``jerk4_extrema`` of each mode (issue 20; ``fourbar extrema`` asks for them).
    coupler : (u, v) or None
        With ``beyond``, a point in the coupler's frame (origin P12, x axis towards P23):
        each mode also gets ``coupler_speed_extrema``, ``coupler_accel_extrema`` and
        ``coupler_flags``, the certified extremes of its speed and acceleration magnitude
        ([`coupler_extrema`][fourbar.coupler_extrema.coupler_extrema]).

    Returns
    -------
    Extrema
        Typed: ``.modes`` (one [`ModeExtrema`][fourbar.extrema.ModeExtrema] per mode, also
        ``.mode("minus")``) with ``.ratio_extrema``, ``.unit_ratio``, ``.alpha4_extrema``,
        ``.constant_ratio`` and ``.notes``; ``.special`` names a parallelogram, kite or rhombus.
        ``.to_dict()`` is the JSON shape ``{"linkage", "omega1", "modes": [{"mode",
        "ratio_extrema", "unit_ratio", "alpha4_extrema", "notes", "constant_ratio"}, ...],
        "special"}``, and ``ex["modes"]`` style reads still work. Angles in degrees in
        (-180, 180].

    Examples
    --------
    >>> ex = extrema(Linkage(5, 6, 8, 2), omega1=10.0)
    >>> [round(e.theta1, 4) for e in ex.mode("minus").ratio_extrema]
    [-154.3136, -11.7026]
    >>> round(ex.mode("minus").alpha4_max.alpha4, 4)
    92.5833
    >>> round(ex["modes"][0]["ratio_extrema"][1]["ratio"], 4)
    1.7411
    """
    w = _check_omega(omega1)
    kind = special(linkage)
    if coupler is not None and beyond:
        from fourbar.coupler_extrema import check_point, coupler_extrema

        coupler = check_point(linkage, *coupler)
    modes = []
    for mode in MODES:
        r = _solve_mode(linkage, mode_sign(mode), w, CONDITIONS + ((JERK4,) if beyond else ()))
        notes: list[str] = []
        if kind is not None:
            notes.append(f"{kind}: special lengths, with branches on which thetadot4/thetadot1 is "
                         "constant (see constant_ratio) or given by a closed form")
        if min(linkage.a) < 1e-8 * linkage.scale:
            notes.append("a link shorter than 1e-8 of the linkage's size: the ratio and "
                         "thetaddot4 vary at about that relative level, below which double "
                         "precision cannot place their extremes (some may be missing or "
                         "spurious)")
        if linkage.grashof == "change-point":
            flat = " and ".join(f"{math.degrees(f):g}" for f in flat_poses(Linkage(*linkage.unit)))
            notes.append(f"change-point linkage: the two modes cross at the flat "
                         f"pose{'s' if ' and ' in flat else ''}, theta1 = {flat} deg, where each "
                         "mode passes to the other branch")
        more = (tuple(transmission_extrema(linkage, mode)), r.jerk4) if beyond else (None, None)
        if coupler is not None and beyond:
            ce = coupler_extrema(linkage, *coupler, mode, w)
            more += (ce.speed, ce.accel, ce.flags)
            notes += ce.notes
        modes.append(ModeExtrema(mode, r.ratio, r.unit, r.alpha4, tuple(notes) + r.notes,
                                 r.constant, *more))
    return Extrema(linkage, w, tuple(modes), kind)
