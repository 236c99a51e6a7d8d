"""The transmission angle: the angle at P23 between the coupler and the output link.

With d the diagonal P12-P34, the triangle P12 P23 P34 has sides a2, a3, d, and the law of
cosines gives the transmission angle mu in [0, 180] deg,

    cos mu = (a2^2 + a3^2 - d^2) / (2 a2 a3),    d^2 = a1^2 + a4^2 - 2 a1 a4 cos theta1,

so mu depends on theta1 alone (not on the assembly mode, which only mirrors that triangle).
In the joint angles it is mu = |theta3 - 180 deg| (theta3 is the direction of P23 -> P34 from
the extension of the coupler). mu = 0 or 180 deg: the coupler and the output link are
collinear, the input at a dead centre of its range (it cannot drive the chain there).
"""

from __future__ import annotations

import math

_DEG = 180.0 / math.pi
"""Degrees per radian."""


def transmission_from_points(a: tuple[float, float, float, float],
                             pts: tuple[float, float, float, float]) -> float:
    """Kernel: the transmission angle mu (degrees in [0, 180]) of one pose from its joint points
    (bx, by, cx, cy) of P12, P23: the angle between P23 -> P12 and P23 -> P34, by atan2 of the
    cross and dot products (accurate at 0 and 180 deg, where an arccos loses half its digits)."""
    bx, by, cx, cy = pts
    ux, uy = bx - cx, by - cy  # P23 -> P12
    wx, wy = a[3] - cx, -cy  # P23 -> P34
    return math.atan2(abs(ux * wy - uy * wx), ux * wx + uy * wy) * _DEG


def transmission_from_theta3(theta3_deg: float) -> float:
    """mu = |theta3 - 180| for theta3 in [0, 360) degrees (the joint-angle form)."""
    return abs((theta3_deg % 360.0) - 180.0)


def cos_transmission(a: tuple[float, float, float, float], theta1_rad: float) -> float:
    """cos mu from theta1 alone by the law of cosines (module docstring): the route that
    shows mu does not depend on the assembly mode."""
    a1, a2, a3, a4 = a
    d2 = (a1 - a4) ** 2 + 4.0 * a1 * a4 * math.sin(0.5 * theta1_rad) ** 2
    return (a2 * a2 + a3 * a3 - d2) / (2.0 * a2 * a3)
