"""Independent checks for the equations that the symbolic comparison cannot test by itself:
the rate identities (13), (14), (41) by numerical differentiation of positions only, and the
parallel-coupler conditions (33), (34), (36), (37) at poses found from the coupler's direction.

Everything here uses loop-closure positions of `fourbar.paper.geometry.pose` in mpmath
(30 digits); no rate formula, no sympy, no fourbar core.
"""

from __future__ import annotations

import math

import mpmath

from fourbar.paper.geometry import pose
from fourbar.paper.numbers import _refine, _scan, _sign_changes

DPS = 30


def _angles_along(a, theta1_deg, mode, omega1, alpha1):
    """theta_i(t) (radians, unwrapped near t = 0) of the motion theta1(t) = theta1 + omega1 t
    + alpha1 t^2 / 2, from positions only."""
    base = pose(a, theta1_deg, mode, high_precision=True)

    def theta(i):
        def f(t):
            t1 = mpmath.mpf(theta1_deg) + mpmath.degrees(omega1 * t + alpha1 * t * t / 2)
            p = pose(a, t1, mode, high_precision=True)
            d = p.theta[i] - base.theta[i]
            return base.theta[i] + d - 2 * mpmath.pi * mpmath.nint(d / (2 * mpmath.pi))
        return f
    return base, [theta(i) for i in range(4)]


def rate_identities(a, theta1_deg: float, mode: str, omega1: float, alpha1: float) -> float:
    """Largest relative residual of Eqs. (13), (14), (41) for i = 1..4 at one pose, with
    theta_i, v_i = tan(theta_i/2) and their first two time derivatives all obtained by
    numerical differentiation (mpmath.diff) of loop-closure positions along the motion."""
    with mpmath.workdps(DPS):
        w, al = mpmath.mpf(omega1), mpmath.mpf(alpha1)
        _, fs = _angles_along(a, theta1_deg, mode, w, al)
        worst = mpmath.mpf(0)
        for f in fs:
            th, thd, thdd = (mpmath.diff(f, 0, n) for n in (0, 1, 2))
            def vf(t, f=f):
                return mpmath.tan(f(t) / 2)
            v, vd, vdd = (mpmath.diff(vf, 0, n) for n in (0, 1, 2))
            res = [
                (vd - thd * (1 + v * v) / 2) / (abs(vd) + 1),                 # Eq. (13)
                (thd - 2 * vd / (1 + v * v)) / (abs(thd) + 1),                # Eq. (14)
                (thdd - (2 * vdd / (1 + v * v) - thd**2 * v)) / (abs(thdd) + 1),  # Eq. (41)
            ]
            worst = max([worst] + [abs(r) for r in res])
            _ = th
        return float(worst)


def parallel_coupler_poses(a, mode: str) -> list:
    """Poses where the coupler is parallel to x0, found as the roots of sin(theta1 + theta2)
    over the input's range (the coupler's direction angle, not the joint heights)."""
    def g_float(t):
        p = pose(a, t, mode)
        return None if p is None else math.sin(p.theta[0] + p.theta[1])

    def g(t):
        p = pose(a, t, mode, high_precision=True)
        return mpmath.sin(p.theta[0] + p.theta[1])

    xs, ys = _scan(g_float)
    out = []
    for br in _sign_changes(xs, ys):
        try:
            t = _refine(g, br)
        except (ArithmeticError, AttributeError, TypeError):
            continue
        with mpmath.workdps(DPS):
            p = pose(a, t, mode, high_precision=True)
        if p is not None:
            out.append(p)
    return out


def parallel_conditions(lengths=((5, 6, 8, 2), (7, 13, 8, 16), (4, 5, 3.5, 2), (6, 4, 5, 3))
                        ) -> dict:
    """Eqs. (33), (34), (36), (37) at every parallel-coupler pose of ``lengths`` (both modes).

    Returns counts and worst residuals: ``plus_x`` poses (coupler pointing along +x0, where
    Eqs. 33 and 34 must hold), ``minus_x`` poses (pointing along -x0, where theta1 + theta2 =
    pi and Eq. 34 fails), the worst residual of (36), (37) over all, and, as a control, the
    smallest |Eq. 36| over generic poses of the same linkages (it must not vanish there)."""
    res: dict = {"plus_x": 0, "minus_x": 0, "eq33": 0.0, "eq34": 0.0, "eq36": 0.0, "eq37": 0.0,
                 "eq34_on_minus_x": math.inf, "control36": math.inf, "linkages": []}
    with mpmath.workdps(DPS):
        for a in lengths:
            for mode in ("minus", "plus"):
                poses = parallel_coupler_poses(a, mode)
                res["linkages"].append((tuple(a), mode, len(poses)))
                for p in poses:
                    a1, _, a3, _ = p.a
                    th1, th4 = p.theta[0], p.theta[3]
                    v1, v2, v4 = (mpmath.tan(p.theta[k] / 2) for k in (0, 1, 3))
                    scale = a1 + a3
                    r36 = abs(a1 * mpmath.sin(th1) - a3 * mpmath.sin(th4)) / scale
                    r37 = abs(a1 * 2 * v1 / (1 + v1**2) - a3 * 2 * v4 / (1 + v4**2)) / scale
                    res["eq36"] = max(res["eq36"], float(r36))
                    res["eq37"] = max(res["eq37"], float(r37))
                    s = p.theta[0] + p.theta[1]
                    if mpmath.cos(s) > 0:
                        res["plus_x"] += 1
                        r33 = abs(s - 2 * mpmath.pi * mpmath.nint(s / (2 * mpmath.pi)))
                        res["eq33"] = max(res["eq33"], float(r33))
                        res["eq34"] = max(res["eq34"], float(abs(v1 + v2) / (1 + abs(v1))))
                    else:
                        res["minus_x"] += 1
                        res["eq34_on_minus_x"] = min(res["eq34_on_minus_x"],
                                                     float(abs(v1 + v2) / (1 + abs(v1))))
                for t in (-150, -100, -30, 20, 70, 130):
                    p = pose(a, t, mode, high_precision=True)
                    if p is not None and abs(mpmath.sin(p.theta[0] + p.theta[1])) > 0.05:
                        a1, _, a3, _ = p.a
                        c = abs(a1 * mpmath.sin(p.theta[0]) - a3 * mpmath.sin(p.theta[3]))
                        res["control36"] = min(res["control36"], float(c / (a1 + a3)))
    return res


__all__ = ["parallel_conditions", "parallel_coupler_poses", "rate_identities"]
