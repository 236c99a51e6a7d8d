"""Follow one circuit (branch) of a linkage's motion, through the dead centres of any driver.

An *assembly mode* belongs to a pose and a driver: the orientation of the triangle of the
three joints other than the driver's ([`fourbar.kinematics.position`][fourbar.kinematics.position]).
A *circuit* belongs to a motion: the set of poses the linkage reaches without being taken apart, a
closed curve in the space of joint angles. The two do not coincide. Where the driving joint reaches
a dead centre (the end of its range, rate zero), the motion goes on (another joint keeps turning)
while the driver reverses, and the pose passes from one of the driver's assembly modes to the other.
A sweep of one driver in one mode therefore stops at the driver's dead centre; the circuit
continues.

[`follow_circuit`][fourbar.kinematics.circuits.follow_circuit] traces the circuit by continuation
with the public [`solve`][fourbar.kinematics.position.solve] and
[`analyze`][fourbar.kinematics.state.analyze]: at every step it drives the allowed joint that turns
fastest (so never a joint at its dead centre), advances that joint's angle by at most ``step``
degrees, and keeps of its two assembly modes the pose nearest the linear prediction. No joint moves
more than ``step`` degrees per step, which is the continuity the tests check against loop closure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from fourbar.errors import FourbarError
from fourbar.kinematics.position import solve
from fourbar.kinematics.state import analyze
from fourbar.linkage import Linkage

__all__ = ["Circuit", "ModeChange", "follow_circuit", "loop_residual"]

_MODES = ("minus", "plus")


def _wrap(d: NDArray | float) -> NDArray | float:
    """An angle difference in degrees reduced to (-180, 180]."""
    return 180.0 - np.mod(180.0 - np.asarray(d, dtype=float), 360.0)


def _distance(p: NDArray, q: NDArray) -> float:
    """Largest joint-angle difference between two poses (degrees, modulo 360)."""
    return float(np.max(np.abs(_wrap(np.asarray(p) - np.asarray(q)))))


def loop_residual(linkage: Linkage, theta: NDArray) -> NDArray:
    """Loop-closure error |a1 e^{i t1} + a2 e^{i (t1 + t2)} - a4 - a3 e^{i t4}| per pose.

    The closure written with the absolute coupler angle varphi_2 = theta1 + theta2 (Lecture 1),
    plus the angle-sum identity theta1 + theta2 + theta3 = theta4 + 180 (mod 360) as a second
    residual folded in (in length units: times a3). ``theta`` has shape (..., 4), degrees.
    """
    a1, a2, a3, a4 = linkage.a
    t = np.radians(np.asarray(theta, dtype=float))
    z = (a1 * np.exp(1j * t[..., 0]) + a2 * np.exp(1j * (t[..., 0] + t[..., 1]))
         - a4 - a3 * np.exp(1j * t[..., 3]))
    s = np.radians(_wrap(np.degrees(t[..., 0] + t[..., 1] + t[..., 2] - t[..., 3]) - 180.0))
    return np.abs(z) + a3 * np.abs(s)


@dataclass(frozen=True)
class ModeChange:
    """Where the circuit passes from one input assembly mode (driver theta1) to the other.

    Attributes
    ----------
    index : int
        The mode changes between ``Circuit.theta[index]`` and ``Circuit.theta[index + 1]``.
    theta : ndarray, shape (4,)
        The pose at the change, found by bisection to sin(theta3) = 0: the input's dead centre
        (the coupler and output in one line), degrees in [0, 360).
    before, after : str
        The input's assembly mode on either side.
    """

    index: int
    theta: NDArray
    before: str
    after: str


@dataclass(frozen=True)
class Circuit:
    """One circuit of a linkage's motion, as a closed sequence of poses.

    Attributes
    ----------
    linkage : Linkage
    theta : ndarray, shape (n, 4)
        theta1..theta4 in degrees ([0, 360)), in the order of the motion; the last pose is the
        first again when ``closed``.
    driver : ndarray of int, shape (n,)
        The joint driven to reach each pose (the first: the starting driver).
    closed : bool
        Whether the motion came back to its first pose (always, unless ``max_steps`` ran out).
    """

    linkage: Linkage
    theta: NDArray
    driver: NDArray
    closed: bool

    @property
    def input_mode(self) -> tuple[str, ...]:
        """The input's assembly mode (driver theta1, sign of sin theta3) of every pose; a pose
        at the dead centre itself (sin theta3 = 0) takes the mode of the pose before it."""
        s = np.sin(np.radians(self.theta[:, 2]))
        out: list[str] = []
        for x in s:
            out.append("plus" if x > 0 else "minus" if x < 0 else (out[-1] if out else "minus"))
        return tuple(out)

    def mode_changes(self) -> list[ModeChange]:
        """Every change of the input's assembly mode along the circuit, in order."""
        modes = self.input_mode
        return [ModeChange(k, self._refine(k), modes[k], modes[k + 1])
                for k in range(len(modes) - 1) if modes[k] != modes[k + 1]]

    def max_loop_residual(self) -> float:
        """Largest loop-closure error over the poses, relative to the link-length sum."""
        return float(np.max(loop_residual(self.linkage, self.theta)) / self.linkage.scale)

    def max_step(self) -> float:
        """Largest change of any joint angle between consecutive poses (degrees)."""
        d = np.abs(_wrap(np.diff(self.theta, axis=0)))
        return float(np.max(d)) if d.size else 0.0

    def _refine(self, k: int) -> NDArray:
        """Bisect the step k -> k + 1 (driven by one joint, one of its modes) to sin theta3 = 0."""
        j = int(self.driver[k + 1])
        p, q = self.theta[k], self.theta[k + 1]
        mode = _mode_of(self.linkage, q, j)
        lo, hi = float(p[j - 1]), float(p[j - 1] + _wrap(q[j - 1] - p[j - 1]))
        s_lo = math.sin(math.radians(p[2]))
        best = q
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            try:
                best = solve(self.linkage, mid, driver=j, mode=mode).theta
            except FourbarError:  # at the very edge of j's range: keep the last pose found
                break
            if math.sin(math.radians(best[2])) * s_lo > 0:
                lo = mid
            else:
                hi = mid
        return np.asarray(best, dtype=float)


def _mode_of(lk: Linkage, pose: NDArray, driver: int) -> str:
    """Which of the driver's two assembly modes gives ``pose`` (the nearer solution)."""
    dist = {}
    for m in _MODES:
        try:
            dist[m] = _distance(solve(lk, float(pose[driver - 1]), driver=driver, mode=m).theta,
                                pose)
        except FourbarError:
            dist[m] = math.inf
    return min(dist, key=dist.__getitem__)


def _tangent(lk: Linkage, pose: NDArray, driver: int) -> NDArray:
    """Joint rates (thetadot1 .. thetadot4) for a unit rate of ``driver``, at ``pose``."""
    st = analyze(lk, float(pose[driver - 1]), driver=driver, mode=_mode_of(lk, pose, driver))
    return np.array([st.omega[i] for i in range(1, 5)], dtype=float)


def _fastest(lk: Linkage, pose: NDArray, drivers: tuple[int, ...],
             prev: int) -> tuple[int, NDArray] | None:
    """The allowed joint turning fastest at ``pose`` and the rates for a unit rate of it;
    None at a change point, where every rate vanishes and the motion may branch."""
    for d in (prev, *(j for j in (4, 1, 2, 3) if j != prev)):
        try:
            t = _tangent(lk, pose, d)
        except FourbarError:
            continue
        if np.all(np.isfinite(t)):  # d is not at its dead centre, nor the pose a change point
            j = max(drivers, key=lambda i: abs(t[i - 1]))
            if t[j - 1] != 0.0:
                return j, t / t[j - 1]
    return None


def _advance(lk: Linkage, pose: NDArray, j: int, sign: float, t: NDArray,
             step: float) -> NDArray:
    """The next pose: joint j turned by up to ``step`` degrees, in the mode nearest the linear
    prediction; the increment is halved until no joint moves more than ``step``."""
    h = step
    for _ in range(8):
        guess = pose + sign * h * t
        best, best_d = None, math.inf
        for m in _MODES:
            try:
                cand = np.asarray(solve(lk, pose[j - 1] + sign * h, driver=j, mode=m).theta,
                                  dtype=float)
            except FourbarError:
                continue
            d = _distance(cand, guess)
            if d < best_d:
                best, best_d = cand, d
        if best is None:  # cannot happen while j turns fastest; kept as a clear failure
            raise FourbarError(f"circuit lost at theta{j} = {pose[j - 1] + sign * h:.6f} deg")
        if _distance(best, pose) <= step:
            return best
        h /= 2
    return best


def follow_circuit(
    linkage: Linkage,
    theta: float,
    mode: str = "minus",
    driver: int = 1,
    step: float = 1.0,
    direction: int = 1,
    drivers: tuple[int, ...] = (1, 4),
    max_steps: int = 100_000,
) -> Circuit:
    """Trace the circuit through the pose ``solve(linkage, theta, driver, mode)``.

    Parameters
    ----------
    linkage : Linkage
    theta : float
        The starting angle of ``driver`` (degrees).
    mode : {"minus", "plus"}
        The starting pose's assembly mode for ``driver``.
    driver : {1, 2, 3, 4}
        The joint whose angle ``theta`` is.
    step : float
        The largest change of any joint angle per step (degrees), 0 < step <= 10.
    direction : {1, -1}
        Start with the fastest joint's angle increasing (1) or decreasing (-1).
    drivers : tuple of int
        The joints allowed to drive (default the input and the output, the two a motor on
        the ground can turn; any of 1..4); at each step the fastest of them drives, so a joint
        at its dead centre never does. At a change point (a flat fold, where every rate
        vanishes and two circuits meet) the motion goes straight on, with the tangent it had.
    max_steps : int
        Give up after this many steps (``Circuit.closed`` is then False).

    Returns
    -------
    Circuit
        The poses in the order of the motion, closed (last = first) when it came back.

    Examples
    --------
    The triple-rocker of Eq. (23), driven by its output, passes the input's dead centre:

    >>> c = follow_circuit(Linkage(7, 13, 8, 16), 60.0)
    >>> c.closed, [round(float(m.theta[0]), 3) for m in c.mode_changes()]
    (True, [127.383, 232.617])
    """
    if not (0.0 < step <= 10.0):
        raise FourbarError(f"step must lie in (0, 10] degrees, got {step!r}")
    if direction not in (1, -1):
        raise FourbarError(f"direction must be 1 or -1, got {direction!r}")
    if not drivers or any(j not in (1, 2, 3, 4) for j in drivers):
        raise FourbarError(f"drivers must be joints among 1..4, got {drivers!r}")
    start = np.asarray(solve(linkage, theta, driver=driver, mode=mode).theta, dtype=float)
    poses, used = [start], [driver]
    pose, sign = start, float(direction)
    found = _fastest(linkage, pose, drivers, driver)
    if found is None:
        raise FourbarError("the starting pose is a change point: the motion branches there")
    j, t = found
    closed = False
    for n in range(max_steps):
        best = _advance(linkage, pose, j, sign, t, step)
        poses.append(best)
        used.append(j)
        if n > 2 and _distance(best, start) < 0.75 * step:
            if _distance(pose, start) <= step:
                poses[-1] = start
            else:
                poses.append(start)
                used.append(j)
            closed = True
            break
        pose = best
        found = _fastest(linkage, pose, drivers, j)
        if found is not None:  # at a change point: straight on, with the last tangent
            # keep the direction of travel: the new tangent must point the way the old one did
            sign = math.copysign(1.0, float(np.dot(sign * t, found[1])))
            j, t = found
    return Circuit(linkage, np.array(poses), np.array(used, dtype=int), closed)
