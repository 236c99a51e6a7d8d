"""Limit positions and circuits from the discriminant of the input-output equation (Lecture 7).

Eq. (5) is a quadratic in v4 = tan(theta4/2) for a given v1 = tan(theta1/2),

    (A v1^2 + C) v4^2 - 8 a1 a3 v1 v4 + (B v1^2 + D) = 0,

so the linkage assembles at theta1 exactly where its discriminant is not negative,

    Delta(v1) = 64 a1^2 a3^2 v1^2 - 4 (A v1^2 + C)(B v1^2 + D)
              = -4 [A B v1^4 + (A D + B C - 16 a1^2 a3^2) v1^2 + C D],

a biquadratic: its roots w = v1^2 >= 0 give the limit positions theta1 = +-2 atan(sqrt(w))
(the input's dead centres, where the two assembly modes of theta1 meet), and as v1 -> infinity
(theta1 = 180 deg) Delta / v1^4 -> -4 A B. Where Delta > 0 the two roots v4 are the two
assembly modes. The number of real circuits follows: if Delta > 0 for every theta1 the two
modes never meet and are two circuits (a crank input: crank-rocker, drag-link); otherwise each
interval of theta1 on which Delta > 0 carries one circuit, on which the motion passes from one
mode to the other at the interval's two ends (two intervals for a rocker-crank and a
double-rocker, one for a triple-rocker). A double root of Delta (Delta touches zero without
changing sign) is a change point, where two circuits cross.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fourbar.linkage import REL_TOL, Linkage


def discriminant_coefficients(linkage: Linkage) -> tuple[float, float, float]:
    """(c4, c2, c0) with Delta(v1) = -4 (c4 v1^4 + c2 v1^2 + c0), on unit lengths (sum 1)."""
    lk = Linkage(*linkage.unit)
    a1, _, a3, _ = lk.a
    k = lk.coefficients
    A, B, C, D = k["A"], k["B"], k["C"], k["D"]
    return A * B, A * D + B * C - 16 * a1 * a1 * a3 * a3, C * D


def discriminant(linkage: Linkage, theta1_deg: float) -> float:
    """Delta at theta1 (degrees) on unit lengths, divided by (1 + v1^2)^2 so that it stays
    finite at theta1 = 180 deg: Delta cos^4(theta1/2) = -4 (c4 s^4 + c2 s^2 c^2 + c0 c^4) with
    s, c = sin, cos of theta1/2."""
    c4, c2, c0 = discriminant_coefficients(linkage)
    h = math.radians(theta1_deg) / 2
    s, c = math.sin(h), math.cos(h)
    return -4 * (c4 * s**4 + c2 * s * s * c * c + c0 * c**4)


@dataclass(frozen=True)
class Limits:
    """What `limits` returns.

    Attributes
    ----------
    positions : tuple of float
        The limit positions theta1 (degrees in (-180, 180], sorted): roots of Delta.
    intervals : tuple of (float, float)
        The theta1 intervals (degrees, ``lo < hi``, ``hi`` may pass 180) on which Delta > 0;
        ``((-180, 180),)`` for a full turn.
    circuits : int
        The number of real circuits (module docstring).
    crossings : tuple of float
        theta1 of double roots (change points, where circuits cross).
    """

    positions: tuple[float, ...]
    intervals: tuple[tuple[float, float], ...]
    circuits: int
    crossings: tuple[float, ...]


def _roots(c4: float, c2: float, c0: float, tol: float) -> tuple[list[float], list[float]]:
    """The limit positions and the crossings (theta1 in degrees) from the roots w = v1^2 >= 0
    of c4 w^2 + c2 w + c0. A root w = 0 (c0 = 0) is a double root in v1 (Delta is even in v1)
    and a vanishing c4 a double root at v1 = infinity: both are crossings at theta1 = 0 or 180
    deg (flat change-point poses), as is a double root in w."""
    simple: list[float] = []
    crossings: list[float] = []
    if abs(c4) <= tol:
        crossings.append(180.0)
        ws = [(-c0 / c2, False)] if c2 != 0 else []
    else:
        disc = c2 * c2 - 4 * c4 * c0
        if disc < -tol * tol:
            ws = []
        elif abs(disc) <= tol * tol:
            ws = [(-c2 / (2 * c4), True)]
        else:
            q = -0.5 * (c2 + math.copysign(math.sqrt(disc), c2))  # no cancellation
            ws = [(w, False) for w in sorted({q / c4, c0 / q})] if q != 0 else [(0.0, True)]
    for w, double in ws:
        if w < -1e-10:
            continue
        if w <= 1e-10:
            crossings.append(0.0)
            continue
        t = 2 * math.degrees(math.atan(math.sqrt(w)))
        (crossings if double else simple).extend((-t, t))
    return sorted(set(simple)), sorted(set(crossings))


def limits(linkage: Linkage) -> Limits:
    """Limit positions, intervals of assembly and circuits from Delta (module docstring).

    A change-point linkage (crossings present) is counted as two circuits that cross there.

    Examples
    --------
    >>> lim = limits(Linkage(7, 13, 8, 16))      # a triple-rocker
    >>> [round(t, 4) for t in lim.positions], lim.circuits
    ([-127.3832, 127.3832], 1)
    >>> limits(Linkage(5, 6, 8, 2)).circuits     # a drag-link: two circuits, no limits
    2
    """
    c4, c2, c0 = discriminant_coefficients(linkage)
    tol = 64 * REL_TOL * max(abs(c4), abs(c2), abs(c0))
    positions, crossings = _roots(c4, c2, c0, tol)
    cuts = sorted(set(positions) | set(crossings))
    if not cuts:
        full = discriminant(linkage, 0.0) > 0
        return Limits((), ((-180.0, 180.0),) if full else (), 2 if full else 0, ())
    ring = cuts + [cuts[0] + 360.0]
    pieces = [[lo, hi] for lo, hi in zip(ring, ring[1:], strict=False)
              if hi > lo and discriminant(linkage, 0.5 * (lo + hi)) > 0]

    def crossing(t: float) -> bool:
        return any(abs(math.remainder(t - c, 360.0)) < 1e-9 for c in crossings)

    # a crossing does not end an interval: the pieces either side of it are joined
    merged: list[list[float]] = []
    for lo, hi in pieces:
        if merged and abs(merged[-1][1] - lo) < 1e-9 and crossing(lo):
            merged[-1][1] = hi
        else:
            merged.append([lo, hi])
    if len(merged) > 1 and abs(merged[-1][1] - 360.0 - merged[0][0]) < 1e-9 and crossing(
            merged[0][0]):
        last = merged.pop()
        merged[0][0] = last[0] - 360.0
    if len(merged) == 1 and merged[0][1] - merged[0][0] >= 360.0 - 1e-9:
        merged = [[-180.0, 180.0]]
    intervals = tuple(sorted((lo - 360.0, hi - 360.0) if lo >= 180.0 else (lo, hi)
                             for lo, hi in merged))
    full = intervals == ((-180.0, 180.0),)
    circuits = 2 if crossings or full else len(intervals)
    return Limits(tuple(positions), intervals, circuits, tuple(crossings))
