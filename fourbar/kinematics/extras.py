"""Beyond the paper, for one pose: the transmission angle, the jerk of every joint and a point
fixed to the coupler with its velocity and acceleration (issue 20; Lectures 7-9).

The pose and its rates come from the kernel (`pose_one`,
`derivatives` with one more given order: the driver's jerk), so
these numbers agree with `fourbar.analyze` to rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fourbar.errors import FourbarError, OutOfRangeError
from fourbar.kinematics.coupler import coupler_point, coupler_rates
from fourbar.kinematics.position import mode_name, mode_sign, pose_one
from fourbar.kinematics.rates import basis_one, derivatives
from fourbar.kinematics.transmission import transmission_from_points
from fourbar.linkage import Linkage, _check_joint


@dataclass(frozen=True)
class CouplerPoint:
    """A coupler point (u, v) in one pose: position ``xy``, velocity ``v`` and acceleration
    ``a``, each (x, y) in the ground frame (lengths of the linkage; nan where undefined)."""

    uv: tuple[float, float]
    xy: tuple[float, float]
    v: tuple[float, float]
    a: tuple[float, float]


@dataclass(frozen=True)
class PoseExtras:
    """What `pose_extras` returns.

    Attributes
    ----------
    transmission : float
        The transmission angle mu in degrees, [0, 180].
    jerk : dict[int, float]
        Third time derivatives of theta1..theta4 (rad/s^3) for the driver's given jerk; nan
        at a dead centre or change point (as the accelerations there).
    coupler : CouplerPoint or None
        The coupler point, when one was asked for.
    singular : str or None
        ``"dead-centre"`` or ``"change-point"`` when the pose is one (rates undefined).
    """

    mode: str
    driver: int
    transmission: float
    jerk: dict[int, float]
    coupler: CouplerPoint | None
    singular: str | None


def pose_extras(linkage: Linkage, theta: float, driver: int = 1, mode: object = "minus",
                omega: float = 1.0, alpha: float = 0.0, jerk: float = 0.0,
                coupler: tuple[float, float] | None = None) -> PoseExtras:
    """Transmission angle, jerk and coupler point of one configuration.

    Parameters
    ----------
    linkage, theta, driver, mode, omega, alpha
        As for `fourbar.analyze` (theta in degrees).
    jerk : float
        The driver's third derivative thetadddot_d in rad/s^3 (default 0: constant acceleration).
    coupler : (u, v) or None
        A point in the coupler's frame (origin P12, x axis towards P23), in linkage units.

    Examples
    --------
    >>> ex = pose_extras(Linkage(5, 6, 8, 2), 45.0, coupler=(3.0, 1.0))
    >>> round(ex.transmission, 4)      # |theta3 - 180| of Table I's pose
    27.5141
    """
    driver = _check_joint(driver)
    sigma = mode_sign(mode)
    vals = []
    for name, x in (("theta", theta), ("omega", omega), ("alpha", alpha), ("jerk", jerk)):
        try:
            f = float(x)
        except (TypeError, ValueError):
            raise FourbarError(f"{name} must be a number, got {x!r}") from None
        if not math.isfinite(f):
            raise FourbarError(f"{name} must be finite, got {x!r}")
        vals.append(f)
    t, w, al, j = vals
    if abs(w) > 1e100 or abs(al) > 1e200 or abs(j) > 1e300:
        raise FourbarError("the driver's rates must be at most 1e100 rad/s (their powers "
                           "alike)")
    unit, size = linkage.unit, linkage.scale
    try:
        th, pts, toggle, fold = pose_one(unit, math.radians(t % 360.0), driver, sigma)
    except OutOfRangeError:
        from fourbar.kinematics.state import range_message

        raise OutOfRangeError(range_message(linkage, driver)) from None
    d = driver - 1
    nan = math.nan
    singular = "change-point" if fold else "dead-centre" if toggle else None
    if singular:
        om, acc, jk = [nan] * 4, [nan] * 4, [nan] * 4
        om[d], acc[d], jk[d] = w, al, j
    else:
        om, acc, jk = derivatives(unit, pts, basis_one(unit, th), driver, (w, al, j))
    mu = transmission_from_points(unit, pts)
    cp = None
    if coupler is not None:
        u, v = (float(c) for c in coupler)
        if not (math.isfinite(u) and math.isfinite(v)):
            raise FourbarError("the coupler point's coordinates must be finite numbers")
        spts = tuple(p * size for p in pts)
        a2 = linkage.a[1]
        xy = coupler_point(spts, a2, u, v)
        vel, acl = coupler_rates(spts, a2, u, v, (om[0], om[1]), (acc[0], acc[1]))
        if singular:
            vel, acl = (nan, nan), (nan, nan)
        cp = CouplerPoint((u, v), (xy[0] + 0.0, xy[1] + 0.0), vel, acl)
    return PoseExtras(mode_name(sigma), driver, mu, {i + 1: jk[i] for i in range(4)}, cp,
                      singular)
