"""Instant centres of velocity (ICVs), the Aronhold-Kennedy lines, and the velocity ratios they
give (Freudenstein's theorem 1 and its generalisation, Eqs. 21, 24-26).

Points are kept in homogeneous coordinates ``(X, Y, W)`` so that a centre at infinity (P13 when
the coupler is parallel to the ground, P24 when a1 and a3 are parallel) is exact: ``W = 0``,
never a huge number. Lines through two points and the meet of two lines are cross products.

Directed distances: each Aronhold-Kennedy line is given the direction whose x-component is
positive (positive y if the line is vertical), and ``d_XY`` is the coordinate of Y minus that of
X along it. This reproduces the signs of the paper's Table I.

The ratios, derived by equating the velocity of the shared centre as a point of both bodies:

* line P13-P14-P34 (bodies 1, 3, ground):  thetadot4/thetadot1 = d_P13P14 / d_P13P34   (Eq. 21)
* line P12-P14-P24 (bodies 1, 2, ground):  thetadot1/thetadot2 = d_P24P12 / d_P14P24   (Eq. 24*)
* line P12-P13-P23 (bodies 1, 3, coupler): thetadot3/thetadot2 = d_P12P13 / d_P13P23   (Eq. 25*)
* line P23-P24-P34 (bodies 2, 3, ground):  thetadot4/thetadot3 = d_P24P23 / d_P24P34   (Eq. 26)

(*) The paper prints Eqs. (24) and (25) without the minus sign that these forms carry: with
d_P14P24 = d_P14P12 + d_P12P24, Eq. (24) reads thetadot1/thetadot2 = -d_P24P12/(d_P24P12 +
d_P12P14), and Eq. (25) reads thetadot3/thetadot2 = -d_P13P12/(d_P13P12 + d_P12P23). See the
verification page.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from fourbar.kinematics.position import points_from_angles

PARALLEL_TOL = 1e-12
"""A homogeneous point whose W, relative to the lines that meet there, is below this is at
infinity (the two lines are parallel to within about 1e-12 rad)."""

ICV_NAMES = ("P12", "P13", "P14", "P23", "P24", "P34")

KENNEDY_LINES = {
    "P13-P14-P34": (("P13", "P14", "P34"), (4, 1)),
    "P24-P12-P14": (("P24", "P12", "P14"), (1, 2)),
    "P13-P12-P23": (("P13", "P12", "P23"), (3, 2)),
    "P24-P23-P34": (("P24", "P23", "P34"), (4, 3)),
}
"""The four Aronhold-Kennedy lines: the three collinear centres, middle one second, and the
ratio (i, j) = thetadot_i/thetadot_j each gives."""


def _cross(p: NDArray, q: NDArray) -> NDArray:
    """Cross product on the last axis (np.cross has a large fixed cost for single points)."""
    p0, p1, p2 = p[..., 0], p[..., 1], p[..., 2]
    q0, q1, q2 = q[..., 0], q[..., 1], q[..., 2]
    return np.stack([p1 * q2 - p2 * q1, p2 * q0 - p0 * q2, p0 * q1 - p1 * q0], axis=-1)


def joints(a: tuple[float, float, float, float], th: NDArray) -> dict[str, NDArray]:
    """The four R-pair centres (primary ICVs) as homogeneous points, shape ``(..., 3)``, from
    [`points_from_angles`][fourbar.kinematics.position.points_from_angles]
    (the one home of the joint points)."""
    bx, by, cx, cy = points_from_angles(a, th)
    one = np.ones_like(bx)
    zero = np.zeros_like(bx)
    return {
        "P14": np.stack([zero, zero, one], -1),
        "P34": np.stack([a[3] * one, zero, one], -1),
        "P12": np.stack([bx, by, one], -1),
        "P23": np.stack([cx, cy, one], -1),
    }


def _cross3(p, q):
    """Cross product of two 3-tuples of floats."""
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def icv_one(a: tuple[float, float, float, float], pts) -> dict[str, tuple[float, float, float]]:
    """[`icv_homogeneous`][fourbar.kinematics.centres.icv_homogeneous] for one pose, in plain
    floats, from the joint points ``pts = (bx, by, cx, cy)`` of P12 and P23: `_meet`'s cross
    products written out with the zero entries of P14 = (0, 0, 1) and P34 = (a4, 0, 1) dropped (the
    same values, bit for bit, since x - 0 = x and 0 * y = 0)."""
    bx, by, cx, cy = pts
    a4 = a[3]
    # P13: the coupler line P12 x P23 = (by - cy, cx - bx, bx cy - by cx) meets the ground line
    # P14 x P34 = (0, a4, 0)
    l0, l1, l2 = by - cy, cx - bx, bx * cy - by * cx
    w13 = l0 * a4
    if abs(w13) <= PARALLEL_TOL * (math.hypot(l0, l1) * math.hypot(0.0, a4)):
        w13 = 0.0
    p13 = (-(l2 * a4), 0.0, w13)
    # P24: the input line P14 x P12 = (-by, bx, 0) meets the output line
    # P34 x P23 = (-cy, cx - a4, a4 cy)
    m1, m2 = cx - a4, a4 * cy
    w24 = -by * m1 - bx * -cy
    if abs(w24) <= PARALLEL_TOL * (math.hypot(-by, bx) * math.hypot(-cy, m1)):
        w24 = 0.0
    p24 = (bx * m2, -(-by * m2), w24)
    return {"P12": (bx, by, 1.0), "P13": p13, "P14": (0.0, 0.0, 1.0), "P23": (cx, cy, 1.0),
            "P24": p24, "P34": (a4, 0.0, 1.0)}


def _line_direction_one(p, q) -> tuple[float, float]:
    """[`line_direction`][fourbar.kinematics.centres.line_direction] for one pair of homogeneous
    3-tuples."""
    ln = _cross3(p, q)
    dx, dy = ln[1], -ln[0]
    if dx < 0 or (dx == 0 and dy < 0):
        dx, dy = -dx, -dy
    n = math.hypot(dx, dy)
    return (dx / n, dy / n)


def _meet(p: NDArray, q: NDArray, r: NDArray, s: NDArray) -> NDArray:
    """Intersection of line pq with line rs; W set to exactly 0 when they are parallel."""
    l1, l2 = _cross(p, q), _cross(r, s)
    x = _cross(l1, l2)
    norm = np.hypot(l1[..., 0], l1[..., 1]) * np.hypot(l2[..., 0], l2[..., 1])
    w = np.where(np.abs(x[..., 2]) <= PARALLEL_TOL * norm, 0.0, x[..., 2])
    return np.concatenate([x[..., :2], w[..., None]], axis=-1)


def icv_homogeneous(a: tuple[float, float, float, float], th: NDArray) -> dict[str, NDArray]:
    """All six ICVs as homogeneous points ``(X, Y, W)`` (W = 0 at infinity).

    P13 is where the coupler line P12-P23 meets the ground line P14-P34; P24 is where the input
    line P14-P12 meets the output line P34-P23 (Aronhold-Kennedy).
    """
    j = joints(a, th)
    j["P13"] = _meet(j["P12"], j["P23"], j["P14"], j["P34"])
    j["P24"] = _meet(j["P14"], j["P12"], j["P34"], j["P23"])
    return {k: j[k] for k in ICV_NAMES}


def line_direction(p: NDArray, q: NDArray) -> NDArray:
    """Unit direction of the line through homogeneous points p, q, oriented to positive x
    (positive y if vertical): the convention of the signed distances d_XY."""
    ln = _cross(p, q)  # (l0, l1, l2): l0 x + l1 y + l2 w = 0, direction (l1, -l0)
    dx, dy = ln[..., 1], -ln[..., 0]
    flip = (dx < 0) | ((dx == 0) & (dy < 0))
    dx, dy = np.where(flip, -dx, dx), np.where(flip, -dy, dy)
    n = np.hypot(dx, dy)
    return np.stack([dx / n, dy / n], axis=-1)


def line_coordinate(p, u):
    """The coordinate t = x u_x + y u_y of the finite homogeneous point p along the unit
    direction u (3-tuples of floats, or arrays ``(..., 3)`` and ``(..., 2)``)."""
    if isinstance(p, tuple):
        return p[0] / p[2] * u[0] + p[1] / p[2] * u[1]
    return p[..., 0] / p[..., 2] * u[..., 0] + p[..., 1] / p[..., 2] * u[..., 1]


def signed_distance(p, q, u):
    """The one home of d_PQ: the coordinate of Q minus that of P along the unit direction u
    (finite homogeneous points only; arrays or 3-tuples of floats)."""
    return line_coordinate(q, u) - line_coordinate(p, u)


def kennedy_ratio(p: NDArray, q: NDArray, r: NDArray, u: NDArray) -> NDArray:
    """(t_q - t_p) / (t_r - t_p) for points p, q, r on a line with coordinates t along u.

    Computed in homogeneous form, t = T / W, so that it stays exact when p is at infinity
    (W_p = 0 gives 1) and q, r are finite (the primary centres always are).
    """
    tp = p[..., 0] * u[..., 0] + p[..., 1] * u[..., 1]  # T_p; t_p = T_p / W_p
    tq = (q[..., 0] * u[..., 0] + q[..., 1] * u[..., 1]) / q[..., 2]
    tr = (r[..., 0] * u[..., 0] + r[..., 1] * u[..., 1]) / r[..., 2]
    wp = p[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        return (tq * wp - tp) / (tr * wp - tp)


def ratios_from_centres(a: tuple[float, float, float, float], th: NDArray) -> dict[tuple, NDArray]:
    """The four velocity ratios of the generalised theorem 1 (Eqs. 21, 24-26, corrected signs),
    from the positions of the instant centres alone.

    Returns ``{(4, 1): thetadot4/thetadot1, (1, 2): thetadot1/thetadot2,
    (3, 2): thetadot3/thetadot2, (4, 3): thetadot4/thetadot3}``.
    """
    c = icv_homogeneous(a, th)
    out = {}
    # Eq. 21: d_P13P14 / d_P13P34 ; Eq. 26: d_P24P23 / d_P24P34 (ratios with the far centre p).
    u = line_direction(c["P14"], c["P34"])
    out[(4, 1)] = kennedy_ratio(c["P13"], c["P14"], c["P34"], u)
    u = line_direction(c["P23"], c["P34"])
    out[(4, 3)] = kennedy_ratio(c["P24"], c["P23"], c["P34"], u)
    # Eq. 24*: d_P24P12 / d_P14P24 = -(t12 - t24)/(t14 - t24)
    u = line_direction(c["P14"], c["P12"])
    out[(1, 2)] = -kennedy_ratio(c["P24"], c["P12"], c["P14"], u)
    # Eq. 25*: d_P12P13 / d_P13P23 = -(t12 - t13)/(t23 - t13)
    u = line_direction(c["P12"], c["P23"])
    out[(3, 2)] = -kennedy_ratio(c["P13"], c["P12"], c["P23"], u)
    return out


def kennedy_distances(
    a: tuple[float, float, float, float], th: NDArray, c: dict[str, NDArray] | None = None
) -> dict[str, dict[str, float | None]]:
    """Signed distances d_XY between the three centres of each Aronhold-Kennedy line, for one
    pose (``th``: the four joint angles in radians). ``None`` where a centre is at infinity.

    Keys are the line names of [`KENNEDY_LINES`][fourbar.kinematics.centres.KENNEDY_LINES]; inner
    keys "XY" such as "P13P14". The direction of each line is that of
    [`line_direction`][fourbar.kinematics.centres.line_direction] through its two primary centres.
    """
    c = icv_homogeneous(a, th) if c is None else c  # reuse the caller's centres
    out: dict[str, dict[str, float | None]] = {}
    for name, (pts, _) in KENNEDY_LINES.items():
        _, q, r = pts  # the first is the secondary centre (may be at infinity); q, r: primary
        pt = {x: tuple(map(float, c[x])) for x in pts}
        u = _line_direction_one(pt[q], pt[r])
        # d_XY = t_Y - t_X (signed_distance) from each centre's coordinate, computed once
        t = {x: (line_coordinate(pt[x], u) if pt[x][2] != 0.0 else None) for x in pts}
        d: dict[str, float | None] = {}
        for x in pts:
            for y in pts:
                if x != y:
                    d[x + y] = None if t[x] is None or t[y] is None else t[y] - t[x]
        out[name] = d
    return out


def collineation_axis(
    a: tuple[float, float, float, float], th: NDArray, c: dict[str, NDArray] | None = None
) -> dict[str, list[float] | None] | None:
    """The collineation axis, the line through P13 and P24 (Freudenstein's theorem 2), for one
    pose: ``{"point": [x, y], "direction": [ux, uy]}`` with a finite point on it and a unit
    direction (positive x); when P13 or P24 is at infinity the axis runs through the finite one
    parallel to the direction of the other. ``None`` if both are at infinity or they coincide.
    """
    c = icv_homogeneous(a, th) if c is None else c  # reuse the caller's centres
    p, q = c["P13"], c["P24"]
    if p[2] == 0.0 and q[2] == 0.0:
        return None
    if p[2] == 0.0 or q[2] == 0.0:
        fin, inf = (q, p) if p[2] == 0.0 else (p, q)
        dx, dy = float(inf[0]), float(inf[1])
        point = [float(fin[0] / fin[2]), float(fin[1] / fin[2])]
    else:
        point = [float(p[0] / p[2]), float(p[1] / p[2])]
        dx, dy = float(q[0] / q[2]) - point[0], float(q[1] / q[2]) - point[1]
    n = float(np.hypot(dx, dy))
    if n == 0.0:
        return None
    if dx < 0 or (dx == 0 and dy < 0):
        dx, dy = -dx, -dy
    return {"point": point, "direction": [dx / n, dy / n]}
