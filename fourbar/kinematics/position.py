"""Positions: all four joint angles from any one of them, in either assembly mode.

The chain closes by intersecting two circles. Which joint drives fixes the diagonal of the
quadrilateral opposite it; the triangle of the other three joints can be folded two ways about
that diagonal, and these are the two assembly modes. A mode is named by the orientation of that
triangle, its joints taken in loop order P14 -> P12 -> P23 -> P34:

* ``"minus"``: clockwise (the paper's Table I and Eq. (23) poses, whichever joint drives);
* ``"plus"``: counter-clockwise.

In angles: driving theta1 the mode is the sign of sin(theta3); driving theta2, of -sin(theta4);
driving theta3, of -sin(theta1); driving theta4, of sin(theta2). Along a sweep of the driver in
one mode that triangle never flips except at the ends of a rocker's range (a toggle, where both
modes meet), so a sweep never jumps branch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fourbar.errors import FourbarError, OutOfRangeError, SingularPoseError
from fourbar.linkage import REL_TOL, Linkage, _check_joint

MODES = ("minus", "plus")
_MODE_ALIASES = {"minus": -1, "-": -1, "-1": -1, "plus": 1, "+": 1, "+1": 1, "1": 1}
TWO_PI = 2.0 * np.pi


def mode_sign(mode: object) -> int:
    """The sign sigma = -1 (``"minus"``) or +1 (``"plus"``) of an assembly-mode name."""
    if isinstance(mode, (int, np.integer)) and not isinstance(mode, bool) and mode in (-1, 1):
        return int(mode)
    key = str(mode).strip().lower()
    if key not in _MODE_ALIASES:
        raise FourbarError(f"unknown assembly mode {mode!r}: use 'minus' or 'plus'")
    return _MODE_ALIASES[key]


def mode_name(sigma: int) -> str:
    """``"minus"`` for sigma < 0, ``"plus"`` otherwise."""
    return "minus" if sigma < 0 else "plus"


FLAT_TOL = 64 * 2.0**-52
"""Relative tolerance (of the linkage's size) on a triangle's *excess*, the sum of its two
shorter sides minus the longest: at or below it the triangle is flat (a toggle, exactly), and
below minus it the chain cannot close. It is first order in the lengths (64 units in the last
place of the size), so the decision is the same at every size and for every shape: a tall
triangle on a short base (a kite, a rhombus) is never mistaken for a flat one."""


def triangle_excess(d2, r1: float, r2, scale: float = 1.0):
    """Classify the triangle with sides ``sqrt(d2)``, ``r1``, ``r2`` (scalars or arrays) by its
    excess e = (sum of the two shorter sides) - (the longest), exactly and scale-free.

    Returns ``(f1, f2, flat, out)``: ``f1 = (r1 + r2)^2 - d^2`` and ``f2 = d^2 - (r1 - r2)^2``
    (Heron's formula is 16 A^2 = f1 f2), and whether the triangle is flat (``|e| <=``
    [`FLAT_TOL`][fourbar.kinematics.position.FLAT_TOL] ``* scale``) or cannot close
    (``e < -FLAT_TOL * scale``). The tests are on f1 = e (2s - e) and f2 = e (2t + e) themselves
    (s = r1 + r2, t = |r1 - r2|), which are monotonic in e, so no square root is taken and no area
    is compared with a fixed number.
    """
    s, t = r1 + r2, abs(r1 - r2)
    tol = FLAT_TOL * scale
    f1 = s * s - d2  # = (s - d)(s + d): the excess when d is the longest side
    f2 = d2 - t * t  # = (d - t)(d + t): the excess when r1 or r2 is the longest side
    flat = (f1 <= tol * (2.0 * s - tol)) | (f2 <= tol * (2.0 * t + tol))
    out = (f1 < -tol * (2.0 * s + tol)) | (f2 < -tol * np.maximum(2.0 * t - tol, 0.0))
    return f1, f2, flat, out


SHORT_BASE = 1e-4
"""Squared diagonal (relative to the size squared) below which the diagonal is recomputed
without cancellation (`_p_plus_qc`): a tall triangle on a short base amplifies the
base's rounding by height / base."""


def _p_plus_qc(p: float, q: float, c, s):
    """p + q cos(theta) without cancellation, from c = cos(theta), s = sin(theta): with
    1 - c = s^2 / (1 + c) for c > 0 and 1 + c = s^2 / (1 - c) otherwise (floats or arrays)."""
    if np.ndim(c) == 0:
        return (p + q) - q * (s * s) / (1.0 + c) if c > 0 else (p - q) + q * (s * s) / (1.0 - c)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(c > 0, (p + q) - q * (s * s) / (1.0 + c), (p - q) + q * (s * s) / (1.0 - c))


def _apex(px, py, r1, qx, qy, r2, side, scale, dx=None, d2=None, d2min=None):
    """Apex X of the triangle on base P->Q with |XP| = r1, |XQ| = r2, on the given side
    (+1: left of P->Q). Returns its x, y and whether the triangle is flat (a toggle).

    With d^2 = |Q - P|^2 and Heron's 16 A^2 = f1 f2
    ([`triangle_excess`][fourbar.kinematics.position.triangle_excess]), the apex is X = P + k (Q -
    P) + g n with k = (r1^2 - r2^2 + d^2) / (2 d^2), g = sqrt(16 A^2) / (2 d^2) and n the left
    normal of Q - P: one square root in all. A flat triangle (decided from the sides, not the area)
    has g = 0 exactly; its apex still lies within FLAT_TOL of both circles.
    """
    dx = qx - px if dx is None else dx  # the caller's accurate base, if it has one
    # Q on the x axis (qy the float 0) with the base's length given: dy = -py, and the
    # products with it below are taken with py and the sign folded into the sum (exactly the
    # same numbers: negation is exact), so no array is spent on it
    neg_py = d2 is not None and qy.__class__ is float and qy == 0.0 and np.ndim(py) > 0
    dy = None if neg_py else qy - py
    d2 = dx * dx + dy * dy if d2 is None else d2  # (or its squared length, if it has it)
    if (np.min(d2) if d2min is None else d2min) <= (REL_TOL * scale) ** 2:  # no temporary
        bad = np.flatnonzero(np.ravel(d2) <= (REL_TOL * scale) ** 2)
        err = SingularPoseError(
            "two joints coincide at this driving angle (the diagonal opposite the driver has "
            "zero length), so the links on it can turn freely about them: the pose is not "
            "determined"
        )
        err.index = int(bad[0]) if bad.size else 0
        raise err
    if np.ndim(r1) == 0 and np.ndim(r2) == 0:
        # scalar sides: two reductions decide whether any angle needs a closer look
        s, t = r1 + r2, abs(r1 - r2)
        tol = FLAT_TOL * scale
        f1 = s * s - d2
        f2 = d2 - t * t
        near = np.min(f1) <= tol * (2.0 * s - tol) or np.min(f2) <= tol * (2.0 * t + tol)
    else:
        near = True
    flat = False
    if near:
        f1, f2, flat, out = triangle_excess(d2, r1, r2, scale)
        if np.any(out):
            err = OutOfRangeError("the chain cannot close at this driving angle")
            err.index = int(np.flatnonzero(np.ravel(out))[0])
            raise err
        if not np.any(flat):
            flat = False
    h2 = f1 * f2  # 16 A^2
    if flat is not False:
        h2 = np.where(flat, 0.0, h2)
    inv = 0.5 / d2
    # r1^2 - r2^2 + d^2 with the two fixed squares taken together first: where the apex nears
    # P (a kite driven through its fold: r1 -> 0 while r2 = d) the sum is r1^2 and would be
    # lost against r2^2 if r1^2 - r2^2 came first
    k = (r1 * r1 + (d2 - r2 * r2) if np.ndim(r1) > np.ndim(d2) else r1 * r1 - r2 * r2 + d2) * inv
    if np.ndim(d2) == 0:  # one angle (numpy scalars): nothing to write in place
        g = np.sqrt(h2) * (side * inv)
        return px + k * dx - g * dy, py + k * dy + g * dx, flat
    g = np.sqrt(h2)
    g *= inv  # g of the docstring is side * this: the side picks the signs below (exactly)
    kx = k * dx
    kx += px
    if neg_py:  # k dy + py = py - k py; -+ g dy = +- g py
        ky = np.multiply(k, py, out=k)
        ky = np.subtract(py, ky, out=ky)
        if side > 0:
            kx += g * py
        else:
            kx -= g * py
    else:
        ky = np.multiply(k, dy, out=k)
        ky += py
        if side > 0:
            kx -= g * dy
        else:
            kx += g * dy
    if side > 0:
        ky += np.multiply(g, dx, out=g)
    else:
        ky -= np.multiply(g, dx, out=g)
    return kx, ky, flat


def _points(a, th, driver: int, sigma: int):
    """[`joint_points`][fourbar.kinematics.position.joint_points] and the two flatness decisions:
    ``(bx, by, cx, cy, toggle, fold)``.

    ``toggle``: the triangle of the three joints other than the driver's is flat (the driver at
    a dead centre); ``fold``: the driver's own triangle (its two links and the diagonal opposite
    it) is flat too, so all four joints are collinear (a change point)."""
    a1, a2, a3, a4 = a
    scale = a1 + a2 + a3 + a4
    zero = 0.0  # scalars broadcast: no arrays of zeros
    c, s = np.cos(th), np.sin(th)
    if driver == 1:
        bx, by = a1 * c, a1 * s
        dx = a4 - bx
        d2 = dx * dx + by * by
        d2min = np.min(d2)
        if d2min < SHORT_BASE * scale * scale:
            dx = _p_plus_qc(a4, -a1, c, s)
            d2 = dx * dx + by * by
            d2min = np.min(d2)
        cx, cy, toggle = _apex(bx, by, a2, a4, zero, a3, -sigma, scale, dx, d2, d2min)
        sides = (a1, a4)
    elif driver == 4:
        cx, cy = a4 + a3 * c, a3 * s
        if np.min(cx * cx + cy * cy) < SHORT_BASE * scale * scale:
            cx = _p_plus_qc(a4, a3, c, s)
        bx, by, toggle = _apex(zero, zero, a1, cx, cy, a2, -sigma, scale)
        d2, sides = None if toggle is False else cx * cx + cy * cy, (a3, a4)
    elif driver == 2:
        # P23 in the frame of link 1 is w = a1 + a2 e^{i t2}; |w| closes with a3 over the ground.
        wx, wy = a1 + a2 * c, a2 * s
        if np.min(wx * wx + wy * wy) < SHORT_BASE * scale * scale:
            wx = _p_plus_qc(a1, a2, c, s)
        r = np.hypot(wx, wy)
        cx, cy, toggle = _apex(zero, zero, r, a4, zero, a3, -sigma, scale)
        t1 = np.arctan2(cy, cx) - np.arctan2(wy, wx)
        bx, by = a1 * np.cos(t1), a1 * np.sin(t1)
        d2, sides = r * r, (a1, a2)
    elif driver == 3:
        # P34 seen from P12 in the coupler's frame is w = a2 + a3 e^{i t3}.
        wx, wy = a2 + a3 * c, a3 * s
        if np.min(wx * wx + wy * wy) < SHORT_BASE * scale * scale:
            wx = _p_plus_qc(a2, a3, c, s)
        r = np.hypot(wx, wy)
        bx, by, toggle = _apex(zero, zero, a1, a4, zero, r, -sigma, scale)
        phi = np.arctan2(-by, a4 - bx) - np.arctan2(wy, wx)
        cx, cy = bx + a2 * np.cos(phi), by + a2 * np.sin(phi)
        d2, sides = r * r, (a2, a3)
    else:  # pragma: no cover - guarded by solve()
        raise FourbarError(f"driver must be 1, 2, 3 or 4, got {driver!r}")
    fold = toggle if toggle is False else toggle & triangle_excess(d2, *sides, scale)[2]
    return bx, by, cx, cy, toggle, fold


def joint_points(
    a: tuple[float, float, float, float], th: NDArray, driver: int, sigma: int
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Kernel: the moving joints P12 = (bx, by) and P23 = (cx, cy) from the driver's angle.

    Raises [`OutOfRangeError`][fourbar.errors.OutOfRangeError] if any angle is outside the range of
    motion (its ``index`` attribute is the position of the first such angle in ``th``, flattened).
    """
    return _points(a, th, driver, sigma)[:4]


def points_from_angles(a: tuple[float, float, float, float], th):
    """The one home of the joint points from the four joint angles (radians, last axis of
    ``th``, or a sequence of four floats): ``(bx, by, cx, cy)`` of P12 and P23 with P14 = (0, 0)
    and P34 = (a4, 0) (the paper's conventions; Eq. 1's loop a1 + a2 = a4 + a3).

    Works on floats (``math``) and arrays (``numpy``) alike."""
    a1, a2 = a[0], a[1]
    if isinstance(th, (list, tuple)):
        t1, t12 = th[0], th[0] + th[1]
        bx, by = a1 * math.cos(t1), a1 * math.sin(t1)
        return bx, by, bx + a2 * math.cos(t12), by + a2 * math.sin(t12)
    t1, t12 = th[..., 0], th[..., 0] + th[..., 1]
    bx, by = a1 * np.cos(t1), a1 * np.sin(t1)
    return bx, by, bx + a2 * np.cos(t12), by + a2 * np.sin(t12)


def _apex_one(px, py, r1, qx, qy, r2, side, scale, dx=None):
    """`_apex` for one triangle, in plain floats (the same arithmetic, no arrays)."""
    dx = qx - px if dx is None else dx
    dy = qy - py
    d2 = dx * dx + dy * dy
    if d2 <= (REL_TOL * scale) ** 2:
        raise SingularPoseError(
            "two joints coincide at this driving angle (the diagonal opposite the driver has "
            "zero length), so the links on it can turn freely about them: the pose is not "
            "determined"
        )
    f1, f2, flat, out = _excess_one(d2, r1, r2, scale)
    if out:
        raise OutOfRangeError("the chain cannot close at this driving angle")
    inv = 0.5 / d2
    g = 0.0 if flat else math.sqrt(f1 * f2) * (side * inv)
    # -r2^2 against the larger of r1^2 and d^2 first, then the smaller added (see `_apex`)
    k = (r1 * r1 + (d2 - r2 * r2) if r1 * r1 < d2 else r1 * r1 - r2 * r2 + d2) * inv
    return px + k * dx - g * dy, py + k * dy + g * dx, flat


def _excess_one(d2: float, r1: float, r2: float, scale: float):
    """[`triangle_excess`][fourbar.kinematics.position.triangle_excess] for one triangle, in plain
    floats."""
    s, t = r1 + r2, abs(r1 - r2)
    tol = FLAT_TOL * scale
    f1, f2 = s * s - d2, d2 - t * t
    flat = f1 <= tol * (2.0 * s - tol) or f2 <= tol * (2.0 * t + tol)
    out = f1 < -tol * (2.0 * s + tol) or f2 < -tol * max(2.0 * t - tol, 0.0)
    return f1, f2, flat, out


def pose_one(a: tuple[float, float, float, float], th: float, driver: int, sigma: int):
    """The single-configuration path of [`angles`][fourbar.kinematics.position.angles]: plain floats
    and `math`, the same arithmetic as the array kernel (`_points`,
    [`angles_from_points`][fourbar.kinematics.position.angles_from_points]).

    Returns ``([t1, t2, t3, t4], (bx, by, cx, cy), toggle, fold)``: joint angles in radians in
    [0, 2 pi), the joint points, and the flatness decisions of `_points`.
    """
    a1, a2, a3, a4 = a
    scale = a1 + a2 + a3 + a4
    c, s = math.cos(th), math.sin(th)
    if driver == 1:
        bx, by = a1 * c, a1 * s
        dx = a4 - bx
        if dx * dx + by * by < SHORT_BASE * scale * scale:
            dx = _p_plus_qc(a4, -a1, c, s)
        cx, cy, toggle = _apex_one(bx, by, a2, a4, 0.0, a3, -sigma, scale, dx)
        d2, sides = dx * dx + by * by, (a1, a4)
    elif driver == 4:
        cx, cy = a4 + a3 * c, a3 * s
        if cx * cx + cy * cy < SHORT_BASE * scale * scale:
            cx = _p_plus_qc(a4, a3, c, s)
        bx, by, toggle = _apex_one(0.0, 0.0, a1, cx, cy, a2, -sigma, scale)
        d2, sides = cx * cx + cy * cy, (a3, a4)
    elif driver == 2:
        wx, wy = a1 + a2 * c, a2 * s
        if wx * wx + wy * wy < SHORT_BASE * scale * scale:
            wx = _p_plus_qc(a1, a2, c, s)
        r = math.hypot(wx, wy)
        cx, cy, toggle = _apex_one(0.0, 0.0, r, a4, 0.0, a3, -sigma, scale)
        t1 = math.atan2(cy, cx) - math.atan2(wy, wx)
        bx, by = a1 * math.cos(t1), a1 * math.sin(t1)
        d2, sides = r * r, (a1, a2)
    elif driver == 3:
        wx, wy = a2 + a3 * c, a3 * s
        if wx * wx + wy * wy < SHORT_BASE * scale * scale:
            wx = _p_plus_qc(a2, a3, c, s)
        r = math.hypot(wx, wy)
        bx, by, toggle = _apex_one(0.0, 0.0, a1, a4, 0.0, r, -sigma, scale)
        phi = math.atan2(-by, a4 - bx) - math.atan2(wy, wx)
        cx, cy = bx + a2 * math.cos(phi), by + a2 * math.sin(phi)
        d2, sides = r * r, (a2, a3)
    else:  # pragma: no cover - guarded by the callers
        raise FourbarError(f"driver must be 1, 2, 3 or 4, got {driver!r}")
    fold = toggle and _excess_one(d2, *sides, scale)[2]
    t1 = th if driver == 1 else math.atan2(by, bx)
    t4 = th if driver == 4 else math.atan2(cy, cx - a4)
    if driver == 2:  # as in angles_from_points
        phi = t1 + th
    elif driver == 3:
        phi = t4 - th + math.pi
    else:
        phi = math.atan2(cy - by, cx - bx)
    out = [t1, phi - t1, t4 - phi + math.pi, t4]
    out[driver - 1] = th
    out = [x - TWO_PI * math.floor(x * (1.0 / TWO_PI)) for x in out]
    return out, (bx, by, cx, cy), toggle, fold


def angles_from_points(
    a: tuple[float, float, float, float], th: NDArray, driver: int, bx: NDArray, by: NDArray,
    cx: NDArray, cy: NDArray, out: NDArray | None = None,
) -> NDArray:
    """Joint angles (radians in [0, 2 pi), shape ``th.shape + (4,)``) from the joint points,
    written into ``out`` if given."""
    # the driver's own angle is given: no arctan2 for it
    t1 = th if driver == 1 else np.arctan2(by, bx)
    t4 = th if driver == 4 else np.arctan2(cy, cx - a[3])
    # the coupler's direction from the given angle where it is one (a short coupler's points
    # are too close to give its direction to full precision)
    if driver == 2:
        phi = t1 + th
    elif driver == 3:
        phi = t4 - th + np.pi
    else:
        phi = np.arctan2(cy - by, cx - bx)
    if out is None:
        out = np.empty(np.shape(th) + (4,))
    # each angle reduced to [0, 2 pi) (x - 2 pi floor(x / 2 pi): np.mod's values, faster) in
    # contiguous scratch and written to its column once (strided passes are the slow ones); the
    # driver's column is the given angle exactly, not recomputed
    shape = np.shape(th)
    buf, tmp = np.empty(shape), np.empty(shape)
    for col in range(4):
        if col == driver - 1:
            _wrap_into(th, out[..., col], tmp, check=True)
            continue
        if col == 0:
            src = t1
        elif col == 3:
            src = t4
        elif col == 1:
            src = np.subtract(phi, t1, out=buf)
        else:
            src = np.subtract(t4, phi, out=buf)
            src += np.pi
        _wrap_into(src, out[..., col], tmp)
    return out


def _wrap_into(x, out: NDArray, tmp: NDArray, check: bool = False) -> None:
    """out = x - 2 pi floor(x / 2 pi), in [0, 2 pi), with ``tmp`` as scratch (same shape as
    ``x``). With ``check``, an ``x`` already in range (a given angle) is copied as it is."""
    if check and np.ndim(x) and 0.0 <= np.min(x) and np.max(x) < TWO_PI:
        out[...] = x
        return
    np.multiply(x, 1.0 / TWO_PI, out=tmp)
    np.floor(tmp, out=tmp)
    tmp *= TWO_PI
    np.subtract(x, tmp, out=out)


def angles(a: tuple[float, float, float, float], th: NDArray, driver: int, sigma: int) -> NDArray:
    """Kernel: joint angles (radians, shape ``th.shape + (4,)``) from the driver's angle ``th``.

    No validation beyond closure: the public [`solve`][fourbar.kinematics.position.solve] checks its
    inputs. Raises [`OutOfRangeError`][fourbar.errors.OutOfRangeError] if any angle is outside the
    range of motion.
    """
    return angles_from_points(a, th, driver, *joint_points(a, th, driver, sigma))


def half_angle(theta_deg: ArrayLike) -> NDArray:
    """v = tan(theta/2) of an angle in degrees, exactly infinite at theta = 180 deg (Eq. 5).

    Examples
    --------
    >>> half_angle([0.0, 90.0, 180.0, 270.0]).tolist()
    [0.0, 1.0, inf, -1.0]
    """
    t = np.mod(np.asarray(theta_deg, dtype=float), 360.0)
    with np.errstate(invalid="ignore"):
        v = np.tan(np.radians(t) / 2.0)
    v = np.where(t == 90.0, 1.0, np.where(t == 270.0, -1.0, v))  # exact at the quarter turns
    return np.where(t == 180.0, np.inf, v)


def wrap360(deg: ArrayLike) -> NDArray:
    """Degrees into [0, 360) (a plain mod can round a tiny negative angle up to 360), -0.0 as
    0.0. Angles already in range take two reductions and one pass (the + 0.0 that turns
    -0.0, which compares as in range, into 0.0) instead of three passes."""
    d = np.asarray(deg, dtype=float)
    if d.size and 0.0 <= np.min(d) and np.max(d) < 360.0:
        return d + 0.0
    d = np.mod(d, 360.0)
    return np.where(d >= 360.0, d - 360.0, d)


def to_degrees(theta_rad: NDArray) -> NDArray:
    """Radians to degrees in [0, 360)."""
    return wrap360(np.degrees(theta_rad))


@dataclass(frozen=True)
class Pose:
    """Joint angles of one or many configurations.

    Attributes
    ----------
    theta : ndarray, shape (..., 4)
        theta1..theta4 in degrees, in [0, 360).
    v : ndarray, shape (..., 4)
        Tangent half-angle parameters v_i = tan(theta_i/2); ``inf`` at 180 deg.
    mode : str
        ``"minus"`` or ``"plus"``.
    driver : int
        Which joint angle was given.
    """

    theta: NDArray
    v: NDArray
    mode: str
    driver: int
    linkage: Linkage

    @property
    def theta_rad(self) -> NDArray:
        return np.radians(self.theta)


def check_angles(theta_deg: ArrayLike, name: str = "theta") -> NDArray:
    """Driving angles as a float array (degrees); rejects non-numbers, NaN and infinities."""
    try:
        t = np.asarray(theta_deg, dtype=float)
    except (TypeError, ValueError):
        raise FourbarError(f"{name} must be a number or an array of numbers") from None
    if t.size and not (np.isfinite(np.min(t)) and np.isfinite(np.max(t))):  # NaN propagates
        raise FourbarError(f"{name} must be finite (got NaN or infinity)")
    return t


def solve(linkage: Linkage, theta: ArrayLike, driver: int = 1, mode: object = "minus") -> Pose:
    """All four joint angles from the driving joint's angle, in one assembly mode.

    Parameters
    ----------
    linkage : Linkage
    theta : float or array_like
        The driver's angle theta_driver in degrees (any real value; taken mod 360).
    driver : {1, 2, 3, 4}
        Which joint angle is given (the paper's six pairings let any of them drive).
    mode : {"minus", "plus"}
        Assembly mode: the orientation of the triangle of the three joints other than the
        driver's (``"minus"`` clockwise, ``"plus"`` counter-clockwise).

    Raises
    ------
    OutOfRangeError
        If an angle is outside the joint's range of motion; the message gives the range.
    SingularPoseError
        If the angle makes two joints coincide (e.g. a kite with a1 = a4 at theta1 = 0), where
        the pose is not determined.

    Examples
    --------
    >>> p = solve(Linkage(5, 6, 8, 2), 45.0)
    >>> [round(float(t), 4) for t in p.theta]       # Table I
    [45.0, 308.0304, 207.5141, 20.5445]
    """
    driver = _check_joint(driver)
    sigma = mode_sign(mode)
    t = wrap360(check_angles(theta))  # reduce first: radians of 1e12 deg lose digits
    try:
        th = angles(linkage.unit, np.radians(t), driver, sigma)
    except OutOfRangeError:
        rom = linkage.range_of_motion(driver)
        # rounded inward, so that the printed ends are themselves inside the range
        ranges = " or ".join(
            f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}]"
            for lo, hi in rom or []
        )
        raise OutOfRangeError(
            f"theta{driver} outside the range of motion of {linkage}: it must lie in {ranges} deg"
        ) from None
    deg = to_degrees(th)
    deg[..., driver - 1] = wrap360(t)  # the given angle exactly, without a radian trip
    return Pose(deg, half_angle(deg), mode_name(sigma), driver, linkage)
