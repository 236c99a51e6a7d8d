"""What Freudenstein's "maximum output acceleration" formulas (the paper's Eq. 39) really equal.

The paper quotes (from Freudenstein 1956), for a constant input speed thetadot1,

    thetaddot4_max = thetadot1^2 a1 (a1 + a2) / (a2 a3)     (crank-rocker)
    thetaddot4_max = thetadot1^2 a4 (a2 + a4) / (a2 a3)     (drag-link)

and itself says the conditions are not right in general. Derivation (acceleration loop closure):
at a rest pose of the output (thetadot4 = 0) the input link and the coupler are collinear,
theta2 = 0 (extended) or pi (folded); P23 is at rest, so a1 thetadot1 + a2 cos(theta2)
(thetadot1 + thetadot2) = 0, and the component of the acceleration loop along the input link
gives, with thetaddot1 = 0,

    thetaddot4 = -thetadot1^2 a1 (a1 + a2 cos theta2) / (a2 a3 sin theta3).

At the extended pose this is thetadot1^2 a1 (a1 + a2) / (a2 a3 |sin theta3|) in size: the
crank-rocker formula is exactly the output acceleration at the extended limit position when the
transmission angle there is 90 deg, i.e. (a1 + a2)^2 + a3^2 = a4^2; otherwise it is smaller by
the factor |sin theta3|, and neither value is the maximum over a turn in general. A drag-link's
output never rests (thetadot4 never vanishes), so the second formula is the value of no such
pose. Everything here is computed by loop-closure geometry in mpmath (no sympy, no fourbar core).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mpmath

from fourbar.paper.geometry import pose
from fourbar.paper.numbers import DPS, _deriv, _refine, _scan, _sign_changes


@dataclass(frozen=True)
class RestPose:
    """A pose with the output at rest (input link and coupler collinear), Eq. (39)'s setting.

    Attributes
    ----------
    kind : str
        ``"extended"`` (theta2 = 0) or ``"folded"`` (theta2 = 180 deg).
    theta1, theta3 : float
        Input angle and theta3 there (deg).
    thetaddot4 : float
        Output angular acceleration by loop closure (rad/s^2).
    closed_form : float
        -thetadot1^2 a1 (a1 + a2 cos theta2) / (a2 a3 sin theta3), the derived formula.
    """

    kind: str
    theta1: float
    theta3: float
    thetaddot4: float
    closed_form: float


@dataclass(frozen=True)
class Eq39Analysis:
    """Freudenstein's two expressions beside the true output accelerations of one linkage.

    Attributes
    ----------
    a : tuple of float
        Link lengths (a1 input, a2 coupler, a3 output, a4 ground).
    omega1 : float
        Constant input speed thetadot1 (rad/s).
    mode : str
        Assembly mode ("minus" or "plus").
    crank_rocker_formula, drag_link_formula : float
        thetadot1^2 a1 (a1 + a2)/(a2 a3) and thetadot1^2 a4 (a2 + a4)/(a2 a3).
    exact_condition : float
        (a1 + a2)^2 + a3^2 - a4^2: zero exactly when the crank-rocker formula equals
        |thetaddot4| at the extended rest pose.
    rest_poses : list of RestPose
        The output's rest poses in this mode (empty when the output never rests).
    max_abs_thetaddot4 : float
        The true largest |thetaddot4| over the input's range (refined extremes).
    theta1_at_max : float
        Where it occurs (deg).
    min_abs_ratio : float
        The smallest |thetadot4/thetadot1| on a 0.05 deg grid (0 at a rest pose).
    """

    a: tuple
    omega1: float
    mode: str
    crank_rocker_formula: float
    drag_link_formula: float
    exact_condition: float
    rest_poses: list = field(default_factory=list)
    max_abs_thetaddot4: float = math.nan
    theta1_at_max: float = math.nan
    min_abs_ratio: float = math.nan


def formulas(a, omega1: float) -> tuple[float, float]:
    """Eq. (39)'s two expressions, (crank-rocker, drag-link), for lengths ``a``."""
    a1, a2, a3, a4 = (float(x) for x in a)
    w2 = float(omega1) ** 2
    return w2 * a1 * (a1 + a2) / (a2 * a3), w2 * a4 * (a2 + a4) / (a2 * a3)


def rest_poses(a, omega1: float = 10.0, mode: str = "minus") -> list[RestPose]:
    """The poses where the input link and the coupler are collinear (thetadot4 = 0), with
    thetaddot4 from the acceleration loop closure and from the closed form of Eq. (39)'s
    derivation (see the module docstring)."""
    a1, a2, a3, a4 = (float(x) for x in a)
    out = []
    for kind, reach in (("extended", a1 + a2), ("folded", abs(a2 - a1))):
        if reach == 0:
            continue
        c = (reach**2 + a4**2 - a3**2) / (2 * reach * a4)
        if abs(c) > 1:
            continue
        # the direction of P23 seen from P14 is +-acos(c); the input link points the same way,
        # or the opposite way for a folded pose with a2 > a1
        for t1 in (math.degrees(math.acos(c)), -math.degrees(math.acos(c))):
            if kind == "folded" and a2 > a1:
                t1 = (t1 + 360.0) % 360.0 - 180.0
            with mpmath.workdps(DPS):
                p = pose(a, t1, mode, omega1=omega1, high_precision=True)
            if p is None:
                continue
            th2 = float(p.theta[1])
            want = 0.0 if kind == "extended" else math.pi
            if abs(math.remainder(th2 - want, 2 * math.pi)) > 1e-6:
                continue
            th3 = float(p.theta[2])
            closed = -omega1**2 * a1 * (a1 + a2 * math.cos(th2)) / (a2 * a3 * math.sin(th3))
            out.append(RestPose(kind, t1, math.degrees(th3), float(p.alpha[3]), closed))
    return sorted(out, key=lambda r: (r.kind, r.theta1))


def acceleration_extremes(a, omega1: float = 10.0, mode: str = "minus") -> list[tuple]:
    """Refined local extremes (theta1 deg, thetaddot4) of thetaddot4(theta1) at constant
    thetadot1, over the input's range of motion (bisection on the derivative, 30 digits)."""
    def acc(t):
        p = pose(a, t, mode, omega1=omega1)
        return None if p is None else p.alpha[3]

    def dacc(t):
        a0, a1_ = acc(t), acc(t + 1e-4)
        return None if a0 is None or a1_ is None else (a1_ - a0) / 1e-4

    xs, ys = _scan(dacc)
    out = []
    for br in _sign_changes(xs, ys):
        def g(t):
            return _deriv(lambda s: pose(a, s, mode, omega1=omega1,
                                         high_precision=True).alpha[3], t)
        try:
            t = _refine(g, br)
        except (ArithmeticError, AttributeError, TypeError):
            continue  # bracket at the edge of the range of motion
        with mpmath.workdps(DPS):
            p = pose(a, t, mode, omega1=omega1, high_precision=True)
        if p is not None:
            out.append((float(t), float(p.alpha[3])))
    return out


def eq39_analysis(a, omega1: float = 10.0, mode: str = "minus") -> Eq39Analysis:
    """Freudenstein's Eq. (39) expressions beside the true output acceleration of linkage
    ``a`` at constant input speed ``omega1`` (rad/s) in assembly ``mode``.

    Examples
    --------
    >>> r = eq39_analysis((5, 6, 8, 2))
    >>> round(r.drag_link_formula, 4), round(r.max_abs_thetaddot4, 4)
    (33.3333, 96.1559)
    """
    cr, dl = formulas(a, omega1)
    a1, a2, a3, a4 = (float(x) for x in a)
    ext = acceleration_extremes(a, omega1, mode)
    xs, ratios = _scan(lambda t: (lambda p: None if p is None else abs(p.omega[3] / p.omega[0]))(
        pose(a, t, mode, omega1=omega1)))
    finite = [r for r in ratios if r is not None]
    best = max(ext, key=lambda e: abs(e[1])) if ext else (math.nan, math.nan)
    return Eq39Analysis(
        a=tuple(a), omega1=float(omega1), mode=mode, crank_rocker_formula=cr,
        drag_link_formula=dl, exact_condition=(a1 + a2) ** 2 + a3**2 - a4**2,
        rest_poses=rest_poses(a, omega1, mode), max_abs_thetaddot4=abs(best[1]),
        theta1_at_max=best[0], min_abs_ratio=min(finite) if finite else math.nan)


__all__ = ["Eq39Analysis", "RestPose", "acceleration_extremes", "eq39_analysis", "formulas",
           "rest_poses"]
