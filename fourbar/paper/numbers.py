"""True values of the paper's numeric claims (Tables I, III, IV and Eqs. 23, 29, 30, 39),
computed independently by loop-closure geometry in mpmath (30 digits) with root refinement.
No sympy, no fourbar core."""

from __future__ import annotations

import math
from typing import Any

import mpmath

from fourbar.paper.geometry import pose

DPS = 30
TABLE1_A = (5, 6, 8, 2)


def _mp_pose(a, t1, mode, **kw):
    with mpmath.workdps(max(DPS, mpmath.mp.dps)):
        return pose(a, t1, mode, high_precision=True, **kw)


def _deriv(f, t):
    """Central difference of an mpmath function at 50 digits (step 1e-15 deg)."""
    with mpmath.workdps(50):
        h = mpmath.mpf("1e-15")
        t = mpmath.mpf(t)
        return (f(t + h) - f(t - h)) / (2 * h)


def _scan(f, lo=-180.0, hi=180.0, step=0.05):
    """Grid values of a float function (None where undefined)."""
    n = round((hi - lo) / step)
    xs = [lo + k * step for k in range(n + 1)]
    return xs, [f(x) for x in xs]


def _sign_changes(xs, ys):
    out = []
    for k in range(len(xs) - 1):
        y0, y1 = ys[k], ys[k + 1]
        if y0 is None or y1 is None:
            continue
        if (y0 < 0) != (y1 < 0):
            out.append((xs[k], xs[k + 1]))
    return out


def _refine(g, bracket, iterations: int = 70):
    """Root of g (an mpmath function of degrees) inside a sign-change bracket, by bisection."""
    with mpmath.workdps(DPS):
        lo, hi = mpmath.mpf(bracket[0]) - 0.05, mpmath.mpf(bracket[1]) + 0.05
        glo = g(lo)
        if (glo < 0) == (g(hi) < 0):
            raise ArithmeticError(f"no sign change in {bracket}")
        for _ in range(iterations):
            mid = (lo + hi) / 2
            gm = g(mid)
            if (gm < 0) == (glo < 0):
                lo, glo = mid, gm
            else:
                hi = mid
        return (lo + hi) / 2


def _p13(t1, mode):
    p = _mp_pose(TABLE1_A, t1, mode)
    return p.icv["P13"][0]


def table3(mode: str = "minus") -> dict[str, Any]:
    """Critical input angles of P13 (finite extremes, and where P13 is at infinity), with P13
    and thetadot4/thetadot1 there, for the Table I linkage in one assembly mode."""
    def coupler_sin(t):
        p = pose(TABLE1_A, t, mode)
        return None if p is None else math.sin(p.theta[0] + p.theta[1])

    def dx13(t):
        p = pose(TABLE1_A, t, mode)
        q = pose(TABLE1_A, t + 1e-4, mode)
        if p is None or q is None or p.icv["P13"] is None or q.icv["P13"] is None:
            return None
        d = (q.icv["P13"][0] - p.icv["P13"][0]) / 1e-4
        return None if abs(d) > 1e6 else d

    xs, ys = _scan(coupler_sin)
    poles = []
    for br in _sign_changes(xs, ys):
        def g(t):
            p = _mp_pose(TABLE1_A, t, mode)
            return mpmath.sin(p.theta[0] + p.theta[1])
        t = _refine(g, br)
        p = _mp_pose(TABLE1_A, t, mode)
        poles.append({"theta1": float(t), "P13": math.inf, "ratio": float(p.omega[3] / p.omega[0]),
                      "coupler_deg": float(mpmath.degrees(p.theta[0] + p.theta[1])) % 360.0})
    xs, ys = _scan(dx13)
    crit = []
    for br in _sign_changes(xs, ys):
        if any(abs(br[0] - q["theta1"]) < 0.2 for q in poles):
            continue  # sign change through the pole, not an extremum
        def g(t):
            return _deriv(lambda s: _p13(s, mode), t)
        t = _refine(g, br)
        p = _mp_pose(TABLE1_A, t, mode)
        crit.append({"theta1": float(t), "P13": float(p.icv["P13"][0]),
                     "ratio": float(p.omega[3] / p.omega[0])})
    return {"critical": crit, "infinite": poles}


def table4(mode: str = "minus", omega1: float = 10.0) -> list[dict[str, float]]:
    """Extremes of thetaddot4 over a full turn of the input at constant thetadot1."""
    def acc(t):
        p = pose(TABLE1_A, t, mode, omega1=omega1)
        return None if p is None else p.alpha[3]

    def dacc(t):
        a0, a1 = acc(t), acc(t + 1e-4)
        return None if a0 is None or a1 is None else (a1 - a0) / 1e-4

    xs, ys = _scan(dacc)
    out = []
    for br in _sign_changes(xs, ys):
        def g(t):
            return _deriv(lambda s: _mp_pose(TABLE1_A, s, mode, omega1=omega1).alpha[3], t)
        t = _refine(g, br)
        p = _mp_pose(TABLE1_A, t, mode, omega1=omega1)
        out.append({"theta1": float(t), "thetadot4": float(p.omega[3]),
                    "thetaddot4": float(p.alpha[3])})
    return out


def max_abs_output_acceleration(a, omega1: float, mode: str) -> tuple[float, float]:
    """(theta1 deg, thetaddot4) where |thetaddot4| is largest on a 0.05 deg grid."""
    best = (0.0, 0.0)
    for k in range(7200):
        t = -180 + 0.05 * k
        p = pose(a, t, mode, omega1=omega1)
        if p is not None and abs(p.alpha[3]) > abs(best[1]):
            best = (t, p.alpha[3])
    return best


def table1_pose():
    """The Table I configuration (mode "minus") in mpmath."""
    return _mp_pose(TABLE1_A, 45, "minus")


def eq23_pose():
    """The Eq. (23) configuration a = (7, 13, 8, 16), theta1 = 60 deg (mode "minus")."""
    return _mp_pose((7, 13, 8, 16), 60, "minus")
