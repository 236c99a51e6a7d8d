"""A point fixed to the coupler: its position, velocity and acceleration in the ground frame.

The point has coordinates (u, v) in the coupler's frame: origin P12, x axis along the coupler
from P12 towards P23, y axis its left normal. With phi2 = theta1 + theta2 the absolute coupler
angle, e = (cos phi2, sin phi2) and n = (-sin phi2, cos phi2),

    P = P12 + u e + v n.

Rigid-body transport along the coupler: with r = P - P12 and the coupler's angular velocity
and acceleration phidot2 = thetadot1 + thetadot2, phiddot2 = thetaddot1 + thetaddot2 (a dot
per time derivative, as on the notation page),

    Pdot  = P12dot + phidot2 k x r,                     P12dot  = thetadot1 k x P12,
    Pddot = P12ddot + phiddot2 k x r - phidot2^2 r,     P12ddot = thetaddot1 k x P12
                                                                  - thetadot1^2 P12,

(k x (x, y) = (-y, x)), the joint rates coming from the one home
`fourbar.kinematics.rates.derivatives`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray


def coupler_frame(pts: tuple[float, float, float, float], a2: float):
    """The unit vectors e (P12 -> P23) and n (its left normal) of the coupler's frame."""
    bx, by, cx, cy = pts
    ex, ey = (cx - bx) / a2, (cy - by) / a2
    return (ex, ey), (-ey, ex)


def coupler_point(pts: tuple[float, float, float, float], a2: float, u: float, v: float):
    """Position (x, y) of the coupler point (u, v) from the joint points (P12, P23) of a pose;
    floats or numpy arrays alike."""
    bx, by = pts[0], pts[1]
    (ex, ey), (nx, ny) = coupler_frame(pts, a2)
    return bx + u * ex + v * nx, by + u * ey + v * ny


def coupler_rates(pts: tuple[float, float, float, float], a2: float, u: float, v: float,
                  omega: tuple[float, float], alpha: tuple[float, float]):
    """Velocity and acceleration ((vx, vy), (ax, ay)) of the coupler point (u, v).

    ``omega = (thetadot1, thetadot2)`` and ``alpha = (thetaddot1, thetaddot2)`` (rad/s,
    rad/s^2), the lengths of ``pts`` and ``a2`` in the same units as u, v (module docstring's
    equations).
    """
    bx, by = pts[0], pts[1]
    px, py = coupler_point(pts, a2, u, v)
    rx, ry = px - bx, py - by
    w1, w2 = omega
    al1, al2 = alpha
    wc, alc = w1 + w2, al1 + al2
    vx = -w1 * by - wc * ry
    vy = w1 * bx + wc * rx
    ax = -al1 * by - w1 * w1 * bx - alc * ry - wc * wc * rx
    ay = al1 * bx - w1 * w1 * by + alc * rx - wc * wc * ry
    return (vx, vy), (ax, ay)


def coupler_curve_points(a: tuple[float, float, float, float], th: NDArray, u: float,
                         v: float) -> tuple[NDArray, NDArray]:
    """The coupler point along a sweep: ``th`` holds theta1..theta4 (radians) on its last
    axis, as from `fourbar.kinematics.angles`; lengths in the units of ``a``."""
    a1 = a[0]
    t1, phi = th[..., 0], th[..., 0] + th[..., 1]
    c, s = np.cos(phi), np.sin(phi)
    return a1 * np.cos(t1) + u * c - v * s, a1 * np.sin(t1) + u * s + v * c


def finite_or_none(x: float) -> float | None:
    """A float for JSON, None where it is not finite (a singular pose)."""
    return x if math.isfinite(x) else None
