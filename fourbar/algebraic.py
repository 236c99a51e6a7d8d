"""The paper's algebraic route: the six IO equations in tangent half-angle parameters
(Eqs. 5-10), their first and second time derivatives (Eqs. 11-20, 40, 42-46) and the angle
conversions (Eqs. 13, 14, 41), evaluated numerically.

Every IO equation has the same biquadratic shape in its two parameters (v_i, v_j), i < j:

    P v_i^2 v_j^2 + Q v_i^2 + R v_j^2 + S v_i v_j + T = 0,

with (P, Q, R, S, T) products of the factors A1..D2 of Eq. (5) permuted per pairing
([`IO_TERMS`][fourbar.algebraic.IO_TERMS]). One set of functions serves all six pairings.

Because v = tan(theta/2) is infinite at theta = 180 deg, the angle-level functions
([`theta_dot_ratio`][fourbar.algebraic.theta_dot_ratio],
[`theta_ddot`][fourbar.algebraic.theta_ddot]) use the same equation multiplied through by
cos^2(theta_i/2) cos^2(theta_j/2), which is a trigonometric polynomial that stays exact there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fourbar.errors import FourbarError
from fourbar.linkage import Linkage


@dataclass(frozen=True)
class Factors:
    """A product of the named factors of Eq. (5) (``("A1", "B1")`` is A1 B1, ``("A",)`` is A)."""

    names: tuple[str, ...]

    def value(self, linkage: Linkage) -> float:
        f = linkage.coefficients
        return math.prod(f[n] for n in self.names)

    @property
    def label(self) -> str:
        return "".join(self.names)


@dataclass(frozen=True)
class LinkPair:
    """sign * 8 a_i a_j, the cross term S of Eqs. (5)-(10)."""

    sign: int
    i: int
    j: int

    def value(self, linkage: Linkage) -> float:
        return self.sign * 8.0 * linkage.a[self.i - 1] * linkage.a[self.j - 1]

    @property
    def label(self) -> str:
        return f"{'+' if self.sign > 0 else '-'}8a{self.i}a{self.j}"


@dataclass(frozen=True)
class Zero:
    """A coefficient that vanishes (S of Eqs. 7 and 9)."""

    def value(self, linkage: Linkage) -> float:
        return 0.0

    @property
    def label(self) -> str:
        return "0"


Term = Factors | LinkPair | Zero


IO_TERMS: dict[tuple[int, int], tuple[int, tuple[Term, Term, Term, Term, Term]]] = {
    (1, 4): (5, (
        Factors(("A",)), Factors(("B",)), Factors(("C",)),
        LinkPair(-1, 1, 3), Factors(("D",)))),
    (1, 2): (6, (
        Factors(("A1", "B1")), Factors(("A2", "B2")), Factors(("C1", "D2")),
        LinkPair(+1, 2, 4), Factors(("C2", "D1")))),
    (1, 3): (7, (
        Factors(("A2", "B1")), Factors(("A1", "B2")), Factors(("C1", "D1")),
        Zero(), Factors(("C2", "D2")))),
    (2, 3): (8, (
        Factors(("B1", "C1")), Factors(("A1", "D2")), Factors(("A2", "D1")),
        LinkPair(-1, 1, 3), Factors(("B2", "C2")))),
    (2, 4): (9, (
        Factors(("A1", "C1")), Factors(("B1", "D2")), Factors(("A2", "C2")),
        Zero(), Factors(("B2", "D1")))),
    (3, 4): (10, (
        Factors(("A2", "C1")), Factors(("B1", "D1")), Factors(("A1", "C2")),
        LinkPair(-1, 2, 4), Factors(("B2", "D2")))),
}
"""(i, j) -> (equation number, the terms P, Q, R, S, T as data). Eqs. (5)-(10) as printed; all
six were checked against loop closure (tests)."""

IO_EQUATIONS: dict[tuple[int, int], tuple[int, tuple[str, str, str, str, str]]] = {
    pair: (eq, tuple(t.label for t in terms))  # type: ignore[misc]
    for pair, (eq, terms) in IO_TERMS.items()
}
"""(i, j) -> (equation number, printed names of P, Q, R, S, T), e.g. "-8a1a3" for S of Eq. (5):
labels made from [`IO_TERMS`][fourbar.algebraic.IO_TERMS], for display only."""

VELOCITY_EQUATION = {(1, 4): 12, (1, 2): 16, (1, 3): 17, (2, 3): 18, (2, 4): 19, (3, 4): 20}
"""Equation numbers of the velocity ratio vdot_j/vdot_i (12, 16-20) and acceleration relation
(40, 42-46) for each pairing."""
ACCELERATION_EQUATION = {(1, 4): 40, (1, 2): 42, (1, 3): 43, (2, 3): 44, (2, 4): 45, (3, 4): 46}


def _pair(i: int, j: int) -> tuple[int, int]:
    if (i, j) not in IO_TERMS:
        raise FourbarError(f"pairing ({i}, {j}) must be one of {sorted(IO_TERMS)} (i < j)")
    return (i, j)


def io_coefficients(linkage: Linkage, i: int, j: int) -> tuple[float, float, float, float, float]:
    """(P, Q, R, S, T) of the v_i-v_j IO equation (Eqs. 5-10), from
    [`IO_TERMS`][fourbar.algebraic.IO_TERMS]."""
    _, terms = IO_TERMS[_pair(i, j)]
    return tuple(t.value(linkage) for t in terms)  # type: ignore[return-value]


def io_residual(linkage: Linkage, i: int, j: int, vi: ArrayLike, vj: ArrayLike) -> NDArray:
    """Left side of the v_i-v_j IO equation (Eqs. 5-10); zero on the linkage's motion."""
    P, Q, R, S, T = io_coefficients(linkage, i, j)
    vi, vj = np.asarray(vi, float), np.asarray(vj, float)
    return P * vi**2 * vj**2 + Q * vi**2 + R * vj**2 + S * vi * vj + T


def _partials(c: tuple, vi: NDArray, vj: NDArray) -> tuple[NDArray, NDArray]:
    """Half the partial derivatives of the IO equation: the brackets of Eq. (11)."""
    P, Q, R, S, _ = c
    return (P * vj**2 + Q) * vi + 0.5 * S * vj, (P * vi**2 + R) * vj + 0.5 * S * vi


def vdot_ratio(linkage: Linkage, i: int, j: int, vi: ArrayLike, vj: ArrayLike) -> NDArray:
    """vdot_j/vdot_i by implicit differentiation of the IO equation (Eqs. 12, 16-20).

    E.g. for (1, 4), Eq. (12): vdot4/vdot1 = -((A v4^2 + B) v1 - 4 a1 a3 v4) / ((A v1^2 + C) v4 -
    4 a1 a3 v1).
    """
    c = io_coefficients(linkage, i, j)
    gi, gj = _partials(c, np.asarray(vi, float), np.asarray(vj, float))
    with np.errstate(divide="ignore", invalid="ignore"):
        return -gi / gj


def vdot(theta_dot: ArrayLike, v: ArrayLike) -> NDArray:
    """vdot = thetadot (1 + v^2) / 2 (Eq. 13)."""
    v = np.asarray(v, float)
    return np.asarray(theta_dot, float) * (1.0 + v * v) / 2.0


def theta_dot_from_v(vd: ArrayLike, v: ArrayLike) -> NDArray:
    """thetadot = 2 vdot / (1 + v^2) (Eq. 14)."""
    v = np.asarray(v, float)
    return 2.0 * np.asarray(vd, float) / (1.0 + v * v)


def vddot(
    linkage: Linkage,
    i: int,
    j: int,
    vi: ArrayLike,
    vj: ArrayLike,
    vdi: ArrayLike,
    vdj: ArrayLike,
    vddi: ArrayLike,
) -> NDArray:
    """vddot_j from the second time derivative of the IO equation (Eqs. 40, 42-46).

    Eq. (40), for (1, 4): ((A v4^2+B) v1 - 4a1a3 v4) vddot1 + ((A v1^2+C) v4 - 4a1a3 v1) vddot4
    + (A v4^2+B) vdot1^2 + (A v1^2+C) vdot4^2 + (4 A v1 v4 - 8 a1a3) vdot1 vdot4 = 0.
    """
    c = io_coefficients(linkage, i, j)
    P, Q, R, S, _ = c
    vi, vj, vdi, vdj, vddi = (np.asarray(x, float) for x in (vi, vj, vdi, vdj, vddi))
    gi, gj = _partials(c, vi, vj)
    rest = (P * vj**2 + Q) * vdi**2 + (P * vi**2 + R) * vdj**2 + (4 * P * vi * vj + S) * vdi * vdj
    with np.errstate(divide="ignore", invalid="ignore"):
        return -(gi * vddi + rest) / gj


def theta_ddot_from_v(vdd: ArrayLike, v: ArrayLike, theta_dot: ArrayLike) -> NDArray:
    """thetaddot = 2 vddot / (1 + v^2) - thetadot^2 v (Eq. 41)."""
    v = np.asarray(v, float)
    return 2.0 * np.asarray(vdd, float) / (1.0 + v * v) - np.asarray(theta_dot, float) ** 2 * v


def _trig_form(c: tuple, ti: NDArray, tj: NDArray):
    """The IO equation times 4 cos^2(ti/2) cos^2(tj/2), as a0 + a1 cos ti + a2 cos tj
    + a3 cos ti cos tj + S sin ti sin tj, and its partial derivatives in ti, tj."""
    P, Q, R, S, T = c
    a1 = -P - Q + R + T
    a2 = -P + Q - R + T
    a3 = P - Q - R + T
    ci, si, cj, sj = np.cos(ti), np.sin(ti), np.cos(tj), np.sin(tj)
    fi = -a1 * si - a3 * si * cj + S * ci * sj
    fj = -a2 * sj - a3 * ci * sj + S * si * cj
    fii = -a1 * ci - a3 * ci * cj - S * si * sj
    fjj = -a2 * cj - a3 * ci * cj - S * si * sj
    fij = a3 * si * sj + S * ci * cj
    return fi, fj, fii, fij, fjj


def theta_dot_ratio(
    linkage: Linkage, i: int, j: int, theta_i: ArrayLike, theta_j: ArrayLike
) -> NDArray:
    """thetadot_j/thetadot_i from the v_i-v_j IO equation (Eqs. 15, 27, 28 and their kin), exact at
    180 deg. Angles in degrees.

    Eq. (15) is Eq. (12) times (1 + v1^2)/(1 + v4^2) (by Eqs. 13, 14); here the IO equation is
    first multiplied through by cos^2(theta_i/2) cos^2(theta_j/2), which leaves the ratio
    unchanged on the motion and removes the infinities.
    """
    c = io_coefficients(linkage, i, j)
    ti, tj = np.radians(np.asarray(theta_i, float)), np.radians(np.asarray(theta_j, float))
    fi, fj, *_ = _trig_form(c, ti, tj)
    with np.errstate(divide="ignore", invalid="ignore"):
        return -fi / fj


def theta_ddot(
    linkage: Linkage,
    i: int,
    j: int,
    theta_i: ArrayLike,
    theta_j: ArrayLike,
    omega_i: ArrayLike,
    alpha_i: ArrayLike,
) -> tuple[NDArray, NDArray]:
    """(thetadot_j, thetaddot_j) from thetadot_i, thetaddot_i through the v_i-v_j IO equation: Eqs.
    (40)-(46) with (41), in the form that is exact at 180 deg. Angles in degrees."""
    c = io_coefficients(linkage, i, j)
    ti, tj = np.radians(np.asarray(theta_i, float)), np.radians(np.asarray(theta_j, float))
    fi, fj, fii, fij, fjj = _trig_form(c, ti, tj)
    wi, ai = np.asarray(omega_i, float), np.asarray(alpha_i, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        wj = -fi * wi / fj
        aj = -(fii * wi**2 + 2 * fij * wi * wj + fjj * wj**2 + fi * ai) / fj
    return wj, aj
