"""The planar 4R linkage: link lengths, validation, Grashof class, Freudenstein's k's, A1..D2.

Link numbering follows the paper: ``a1`` input (pivot P14 at the origin), ``a2`` coupler,
``a3`` output (pivot P34 at ``(a4, 0)``), ``a4`` ground.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from fourbar.errors import FourbarError

REL_TOL = 1e-12
"""Relative tolerance, scaled by the sum of the link lengths, under which two length sums
(Grashof) or a triangle's height (toggle poses) count as equal / zero."""

MIN_RELATIVE_LENGTH = 1e-12
"""The shortest link may be no shorter than this fraction of the sum of the lengths. Angles and
rates depend only on the ratios of the lengths, so the kernels work on lengths scaled to a
sum of 1 ([`Linkage.unit`][fourbar.linkage.Linkage.unit]): any overall size from 1e-300 to 1e300
gives the same angles."""

GRASHOF_CLASSES = (
    "crank-rocker",
    "drag-link",
    "rocker-crank",
    "double-rocker",
    "triple-rocker",
    "change-point",
)
"""The six Grashof classes, as [`grashof_class`][fourbar.linkage.grashof_class] and
[`Linkage.grashof`][fourbar.linkage.Linkage.grashof] name them (the notation page's table)."""

# For a joint angle theta_j the diagonal opposite it has d^2 = p^2 + q^2 + 2 sgn p q cos(theta_j),
# where p, q are the links meeting at the joint, and it must close with the other two links.
# joint: (index of p, index of q, sgn, indices of the two far links), 0-based link indices.
_DIAGONALS = {
    1: (0, 3, -1.0, (1, 2)),  # |P12 - P34|^2 = a1^2 + a4^2 - 2 a1 a4 cos t1
    2: (0, 1, +1.0, (2, 3)),  # |P14 - P23|^2 = a1^2 + a2^2 + 2 a1 a2 cos t2
    3: (1, 2, +1.0, (0, 3)),  # |P12 - P34|^2 = a2^2 + a3^2 + 2 a2 a3 cos t3
    4: (2, 3, +1.0, (0, 1)),  # |P14 - P23|^2 = a3^2 + a4^2 + 2 a3 a4 cos t4
}


def _as_length(name: str, value: object) -> float:
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise FourbarError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise FourbarError(f"{name} must be finite, got {value!r}")
    if x <= 0.0:
        raise FourbarError(f"{name} must be positive, got {value!r}")
    return x


def grashof_class(a: tuple[float, float, float, float]) -> str:
    """The one home of the Grashof class of link lengths ``a = (a1, a2, a3, a4)``: one of
    [`GRASHOF_CLASSES`][fourbar.linkage.GRASHOF_CLASSES].

    With ``s`` the shortest and ``l`` the longest link and ``p, q`` the others: ``s + l < p + q``
    is Grashof, and the shortest link names the class (input: crank-rocker, ground: drag-link,
    output: rocker-crank, coupler: double-rocker); ``s + l > p + q`` is a non-Grashof
    triple-rocker; equality (within [`REL_TOL`][fourbar.linkage.REL_TOL] of the sum) is a
    change-point linkage.

    Examples
    --------
    >>> grashof_class((5, 6, 8, 2))
    'drag-link'
    """
    a = tuple(float(x) for x in a)
    s, l = min(a), max(a)
    excess = (s + l) - (sum(a) - s - l)
    if abs(excess) <= REL_TOL * sum(a):
        return "change-point"
    if excess > 0:
        return "triple-rocker"
    return ("crank-rocker", "double-rocker", "rocker-crank", "drag-link")[a.index(s)]


def freudenstein_k(a: tuple[float, float, float, float]) -> dict[str, float]:
    """Freudenstein's parameters k1..k5 of link lengths ``a`` (Eqs. 2 and 4)."""
    a1, a2, a3, a4 = a
    return {
        "k1": (a1**2 - a2**2 + a3**2 + a4**2) / (2 * a1 * a3),
        "k2": a4 / a1,
        "k3": a4 / a3,
        "k4": a4 / a2,
        "k5": (a3**2 - a1**2 - a2**2 - a4**2) / (2 * a1 * a2),
    }


def io_factors(a: tuple[float, float, float, float]) -> dict[str, float]:
    """The one home of the factors A1..D2 and products A, B, C, D of the algebraic IO
    equations (Eq. 5) of link lengths ``a``.

    Examples
    --------
    >>> io_factors((5.0, 6.0, 8.0, 2.0))["A"]   # A = A1 A2 = (a1 - a2 - a3 + a4)(a1 + a2 - a3 + a4)
    -35.0
    """
    a1, a2, a3, a4 = a
    f = {
        "A1": a1 - a2 - a3 + a4,
        "A2": a1 + a2 - a3 + a4,
        "B1": a1 - a2 + a3 + a4,
        "B2": a1 + a2 + a3 + a4,
        "C1": a1 - a2 + a3 - a4,
        "C2": a1 + a2 + a3 - a4,
        "D1": a1 + a2 - a3 - a4,
        "D2": a1 - a2 - a3 - a4,
    }
    for p in "ABCD":
        f[p] = f[p + "1"] * f[p + "2"]
    return f


@dataclass(frozen=True)
class Linkage:
    """A planar 4R linkage with link lengths ``a1`` (input), ``a2`` (coupler), ``a3`` (output)
    and ``a4`` (ground).

    Raises
    ------
    FourbarError
        If a length is not a finite positive number, or if no closed chain exists (the longest
        link is at least as long as the other three together).

    Examples
    --------
    >>> lk = Linkage(5, 6, 8, 2)
    >>> lk.grashof
    'drag-link'
    >>> lk.coefficients["A"]       # A = A1 A2 = (a1 - a2 - a3 + a4)(a1 + a2 - a3 + a4)
    -35.0
    """

    a1: float
    a2: float
    a3: float
    a4: float

    def __post_init__(self) -> None:
        raw = (self.a1, self.a2, self.a3, self.a4)
        vals = [_as_length(f"a{i + 1}", v) for i, v in enumerate(raw)]
        for i, v in enumerate(vals):
            object.__setattr__(self, f"a{i + 1}", v)
        total = sum(vals)
        if not math.isfinite(total):
            raise FourbarError("link lengths too large: their sum overflows a float")
        if min(vals) < MIN_RELATIVE_LENGTH * total:
            raise FourbarError(
                f"a link shorter than {MIN_RELATIVE_LENGTH:g} of the linkage's size "
                f"({min(vals):g} of {total:g}) cannot be computed in double precision"
            )
        longest = max(vals)
        rest = total - longest
        if longest >= rest * (1.0 - REL_TOL):
            raise FourbarError(
                f"no closed chain: the longest link ({longest:g}) must be shorter than the other "
                f"three together ({rest:g})"
            )

    @property
    def a(self) -> tuple[float, float, float, float]:
        """The link lengths ``(a1, a2, a3, a4)``."""
        return (self.a1, self.a2, self.a3, self.a4)

    @cached_property
    def scale(self) -> float:
        """Sum of the link lengths, the length scale of every tolerance."""
        return self.a1 + self.a2 + self.a3 + self.a4

    @cached_property
    def unit(self) -> tuple[float, float, float, float]:
        """The lengths divided by [`scale`][fourbar.linkage.Linkage.scale] (sum 1): what the numeric
        kernels work on, so that no product of lengths can overflow or underflow."""
        s = self.scale
        return (self.a1 / s, self.a2 / s, self.a3 / s, self.a4 / s)

    @cached_property
    def grashof(self) -> str:
        """Grashof class: one of [`GRASHOF_CLASSES`][fourbar.linkage.GRASHOF_CLASSES].

        With ``s`` the shortest and ``l`` the longest link and ``p, q`` the others:
        ``s + l < p + q`` is Grashof, and the shortest link names the class (input: crank-rocker,
        ground: drag-link, output: rocker-crank, coupler: double-rocker); ``s + l > p + q`` is a
        non-Grashof triple-rocker; equality (within [`REL_TOL`][fourbar.linkage.REL_TOL]) is a
        change-point linkage, which can fold into a flat pose where both assembly modes meet.
        """
        return grashof_class(self.a)

    @property
    def k(self) -> dict[str, float]:
        """Freudenstein's parameters k1..k5 (Eqs. 2 and 4)."""
        return freudenstein_k(self.a)

    @property
    def coefficients(self) -> dict[str, float]:
        """The factors A1..D2 and products A, B, C, D of the algebraic IO equations (Eq. 5)."""
        return io_factors(self.a)

    def cos_bounds(self, joint: int = 1) -> tuple[float, float]:
        """Bounds ``(lo, hi)`` on cos(theta_joint) for which the chain closes.

        The diagonal opposite the joint must satisfy ``|r - s| <= d <= r + s`` for the two far
        links ``r, s``; with ``d^2 = p^2 + q^2 + 2 sgn p q cos(theta)`` that bounds the cosine.
        Values outside [-1, 1] mean no bound on that side.
        """
        ip, iq, sgn, (ir, is_) = _DIAGONALS[_check_joint(joint)]
        a = self.a
        p, q, r, s = a[ip], a[iq], a[ir], a[is_]
        c_lo = ((r - s) ** 2 - p * p - q * q) / (2 * sgn * p * q)
        c_hi = ((r + s) ** 2 - p * p - q * q) / (2 * sgn * p * q)
        return (min(c_lo, c_hi), max(c_lo, c_hi))

    def range_of_motion(self, joint: int = 1) -> list[tuple[float, float]] | None:
        """The range of the joint angle theta_joint over which the chain closes, in degrees.

        Returns ``None`` when the joint turns fully, otherwise a list of closed intervals
        ``(lo, hi)`` in degrees with ``lo`` in [-180, 180) and ``lo < hi``; an interval may extend
        past 180 (e.g. ``(150, 210)``) so it is contiguous.

        Examples
        --------
        >>> Linkage(2, 4, 5, 6).range_of_motion(1) is None    # crank-rocker: the crank turns
        True
        >>> [tuple(round(x, 4) for x in iv) for iv in Linkage(7, 13, 8, 16).range_of_motion(1)]
        [(-127.3832, 127.3832)]
        """
        lo, hi = self.cos_bounds(joint)
        tol = REL_TOL * 10
        if lo <= -1.0 - tol and hi >= 1.0 + tol:
            return None
        if lo > 1.0 + tol or hi < -1.0 - tol:
            raise FourbarError(f"joint {joint} has no position at which the chain closes")
        # the ends from the triangle of the joint's two links and the extreme diagonals, by
        # half-angle formulas: acos of the cosine bounds loses digits near 0 and 180 deg
        ip, iq, sgn, (ir, is_) = _DIAGONALS[_check_joint(joint)]
        a = self.a
        p, q, r, s = a[ip], a[iq], a[ir], a[is_]
        i_lo, i_hi = interior_angle(abs(r - s), p, q), interior_angle(r + s, p, q)
        if sgn < 0:  # theta is the interior angle itself
            t_min, t_max = math.degrees(i_lo), math.degrees(i_hi)
        else:  # theta is its supplement
            t_min, t_max = 180.0 - math.degrees(i_hi), 180.0 - math.degrees(i_lo)
        if t_min <= 0.0 and t_max >= 180.0:
            return [(-180.0, 180.0)]
        if t_min <= 0.0:
            return [(-t_max, t_max)]
        if t_max >= 180.0:
            return [(t_min, 360.0 - t_min)]
        return [(-t_max, -t_min), (t_min, t_max)]

    def __str__(self) -> str:
        return f"Linkage(a1={self.a1:g}, a2={self.a2:g}, a3={self.a3:g}, a4={self.a4:g})"


def interior_angle(d: float, p: float, q: float) -> float:
    """The angle (radians, [0, pi]) between sides p and q of the triangle whose third side is
    d, by the half-angle form tan(t/2) = sqrt((d^2 - (p - q)^2) / ((p + q)^2 - d^2)) (the law of
    cosines without its cancellation near 0 and pi); 0 or pi beyond the triangle's limits."""
    u = (d - (p - q)) * (d + (p - q))
    v = ((p + q) - d) * ((p + q) + d)
    if u <= 0.0:
        return 0.0
    if v <= 0.0:
        return math.pi
    return 2.0 * math.atan2(math.sqrt(u), math.sqrt(v))


def _check_joint(joint: object) -> int:
    """A joint number 1..4 (any number equal to one), never a bool (``True == 1``)."""
    if isinstance(joint, (bool, np.bool_)) or joint not in (1, 2, 3, 4):
        raise FourbarError(f"joint must be 1, 2, 3 or 4, got {joint!r}")
    return int(joint)  # type: ignore[call-overload]
