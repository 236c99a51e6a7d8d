"""Angular velocities and accelerations of every joint, from the loop-closure equation.

With absolute link angles psi1 = theta1, psi2 = theta1 + theta2 (the coupler's, phi2 on the
notation page), psi4 = theta4, the chain closes when
a1 e^{i psi1} + a2 e^{i psi2} - a3 e^{i psi4} = a4. Its time derivative is a linear system
J psidot = 0 with two real rows; the driver's rate adds a third row e_d. The null vector of J is
the cross product of its rows,

    (m1, n2, m4) = (a2 a3 sin(theta3), a1 a3 sin(theta4 - theta1), a1 a2 sin(theta2))

(the names of Lecture 3), so the joint rates (thetadot1, ..., thetadot4) are proportional to the
*velocity basis* m = (m1, n2 - m1, m4 - n2, m4). Every velocity ratio is m_i / m_j. The second
derivative is the same system with a right-hand side, solved by Cramer's rule; its determinant
is m_d, which vanishes exactly when the driving joint is at a dead centre.

This module is the loop-closure route. The paper's algebraic route (Eqs. 11-20, 40-46) lives in
[`fourbar.algebraic`][fourbar.algebraic] and the instant-centre route (Eqs. 21, 24-26) in
[`fourbar.kinematics.centres`][fourbar.kinematics.centres]; the tests hold the three against each
other.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

# e_d: the driver's joint rate as a combination of (psi1', psi2', psi4').
_E = {
    1: (1.0, 0.0, 0.0),
    2: (-1.0, 1.0, 0.0),
    3: (0.0, -1.0, 1.0),
    4: (0.0, 0.0, 1.0),
}


def basis(a: tuple[float, float, float, float], th: NDArray) -> NDArray:
    """Velocity basis m (shape ``th.shape``): thetadot_i / thetadot_j = m_i / m_j.

    ``th`` holds theta1..theta4 in radians on its last axis. Each joint's rate is proportional
    to the sine of the *opposite* joint's angle times the two links that meet there,

        m = (a2 a3 sin(theta3), a3 a4 sin(theta4), -a1 a4 sin(theta1), a1 a2 sin(theta2)),

    which is the cross-product form (m1, n2 - m1, m4 - n2, m4) of the module docstring with
    the loop closure used to remove the differences: every component is accurate relative to
    itself (no cancellation), and a joint is at rest exactly when the opposite angle is 0 or
    180 deg.
    """
    a1, a2, a3, a4 = a
    s = np.sin(th)
    out = np.empty(np.shape(th))
    out[..., 0] = (a2 * a3) * s[..., 2]
    out[..., 1] = (a3 * a4) * s[..., 3]
    out[..., 2] = (-a1 * a4) * s[..., 0]
    out[..., 3] = (a1 * a2) * s[..., 1]
    return out


def basis_one(a: tuple[float, float, float, float], th) -> list[float]:
    """[`basis`][fourbar.kinematics.rates.basis] for one pose (four floats, radians), in plain
    floats."""
    a1, a2, a3, a4 = a
    return [a2 * a3 * math.sin(th[2]), a3 * a4 * math.sin(th[3]), -a1 * a4 * math.sin(th[0]),
            a1 * a2 * math.sin(th[1])]


def derivatives(
    a: tuple[float, float, float, float],
    pts: tuple[float, float, float, float],
    m: list[float],
    driver: int,
    given: tuple[float, ...],
) -> list[list[float]]:
    """Joint-angle derivatives of every order the driver's are given for, one pose, floats.

    The loop closure z1 + z2 + z3 = a4 with z1 = a1 e^{i psi1}, z2 = a2 e^{i psi2},
    z3 = -a3 e^{i psi4} (module docstring) differentiated n times is, by Faa di Bruno's
    formula, sum_k z_k B_n(i psidot_k, ..., i psi_k^(n)) = 0 with B_n the complete Bell
    polynomial. Its only term in the unknown psi^(n) is i psi_k^(n); the rest, R_n, holds lower
    orders. So every order solves the same 3 x 3 system J psi^(n) = -sum z_k R_n,k,
    e_d . psi^(n) = given[n - 1], by Cramer's rule with determinant m_d: order 1 gives the
    rates (Eq. 21's ratios m_i / m_d), order 2 the accelerations, order 3 the jerk.

    Parameters
    ----------
    a : tuple of float
        The link lengths.
    pts : tuple of float
        ``(bx, by, cx, cy)``, the joint points P12 and P23 of the pose.
    m : list of float
        The velocity basis of the pose ([`basis_one`][fourbar.kinematics.rates.basis_one]).
    driver : int
        1..4.
    given : sequence of float
        The driver's time derivatives (rate, acceleration, ...); one output order each.

    Returns
    -------
    list
        ``[theta1^(n), ..., theta4^(n)]`` for n = 1..len(given). At a dead centre (m_d = 0)
        the division gives infinities: callers flag it first.
    """
    bx, by, cx, cy = pts
    d = driver - 1
    r1 = (-by, by - cy, cy)  # the rows of J: -y and x components of z1, z2, z3
    r2 = (bx, cx - bx, a[3] - cx)
    e0, e1, e2 = _E[driver]
    n = (r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2],
         r1[0] * r2[1] - r1[1] * r2[0])
    md = m[d]
    # order 1: the rates are the basis itself (each m_i exact, no differences)
    g = given[0]
    lam = g / md
    om = [lam * m[0], lam * m[1], lam * m[2], lam * m[3]]
    om[d] = g
    out = [om]
    if len(given) == 1:
        return out
    # Cramer's columns for the right-hand side: x = r2 x e, y = e x r1
    x = (r2[1] * e2 - r2[2] * e1, r2[2] * e0 - r2[0] * e2, r2[0] * e1 - r2[1] * e0)
    y = (e1 * r1[2] - e2 * r1[1], e2 * r1[0] - e0 * r1[2], e0 * r1[1] - e1 * r1[0])
    p1 = (lam * n[0], lam * n[1], lam * n[2])  # psi' = (psi1', psi2', psi4')
    # order 2: R_2 = (i psi')^2 = -psi'^2, so the right-hand side is sum z_k psi_k'^2 (the
    # centripetal terms), real part from r2 (x components), imaginary part from -r1
    k0, k1, k2 = p1[0] * p1[0], p1[1] * p1[1], p1[2] * p1[2]
    qr = k0 * r2[0] + k1 * r2[1] + k2 * r2[2]
    qi = -(k0 * r1[0] + k1 * r1[1] + k2 * r1[2])
    g = given[1]
    p2 = ((qr * x[0] + qi * y[0] + g * n[0]) / md, (qr * x[1] + qi * y[1] + g * n[1]) / md,
          (qr * x[2] + qi * y[2] + g * n[2]) / md)
    acc = [p2[0], p2[1] - p2[0], p2[2] - p2[1], p2[2]]
    acc[d] = g  # given exactly
    out.append(acc)
    if len(given) == 2:
        return out
    # order 3 and up: the general Faa di Bruno recursion on complex numbers
    z = (complex(bx, by), complex(cx - bx, cy - by), complex(a[3] - cx, -cy))
    xs = [tuple(1j * v for v in p1), tuple(1j * v for v in p2)]  # i psi^(j) per order j
    bell = [(1.0, 1.0, 1.0), xs[0], tuple(xs[0][k] * xs[0][k] + xs[1][k] for k in range(3))]
    for order in range(3, len(given) + 1):
        g = given[order - 1]
        rest = [sum(math.comb(order - 1, q) * bell[order - 1 - q][k] * xs[q][k]
                    for q in range(order - 1)) for k in range(3)]
        qc = -(z[0] * rest[0] + z[1] * rest[1] + z[2] * rest[2])
        pn = tuple((qc.real * x[k] + qc.imag * y[k] + g * n[k]) / md for k in range(3))
        th = [pn[0], pn[1] - pn[0], pn[2] - pn[1], pn[2]]
        th[d] = g
        out.append(th)
        xs.append(tuple(1j * v for v in pn))
        bell.append(tuple(rest[k] + xs[-1][k] for k in range(3)))
    return out


def _dot(coef: tuple[float, ...], vec: tuple) -> NDArray | float:
    """sum(c * v) over the pairs, skipping c == 0 and not multiplying by +-1 (e_d is made of
    0 and +-1, so most of the generic Cramer products vanish: they cost no array pass)."""
    acc = None
    for c, v in zip(coef, vec, strict=True):
        if c == 0.0 or (v.__class__ is float and v == 0.0):
            continue
        t = v if c == 1.0 else (-v if c == -1.0 else c * v)
        acc = t if acc is None else acc + t
    return 0.0 if acc is None else acc


def rates(
    a: tuple[float, float, float, float],
    th: NDArray,
    driver: int,
    omega: NDArray | float,
    alpha: NDArray | float,
) -> tuple[NDArray, NDArray, NDArray]:
    """Kernel: angular velocities and accelerations of the four joints.

    Parameters
    ----------
    a : tuple of float
        Link lengths (a1, a2, a3, a4).
    th : ndarray (..., 4)
        Joint angles in radians (from [`angles`][fourbar.kinematics.position.angles]).
    driver : int
        1..4, the joint whose rate ``omega`` (rad/s) and acceleration ``alpha`` (rad/s^2)
        are given.

    Returns
    -------
    omega, alpha, m : ndarrays (..., 4)
        Joint rates, joint accelerations and the velocity basis. Where m[driver] is 0 (the
        driver at a dead centre) omega and alpha are inf or nan: callers flag it.
    """
    a1, a2, a3, _ = a
    t1, t2, t4 = th[..., 0], th[..., 1], th[..., 3]
    p2 = t1 + t2
    r1 = (-a1 * np.sin(t1), -a2 * np.sin(p2), a3 * np.sin(t4))
    r2 = (a1 * np.cos(t1), a2 * np.cos(p2), -a3 * np.cos(t4))
    om, al, _ = rates_from_rows(r1, r2, driver, omega, alpha, None)
    return om, al, basis(a, th)  # the basis in its cancellation-free form, as analyze uses


def rates_from_points(
    a: tuple[float, float, float, float],
    bx: NDArray,
    by: NDArray,
    cx: NDArray,
    cy: NDArray,
    driver: int,
    omega: NDArray | float,
    alpha: NDArray | float,
    out: tuple[NDArray, NDArray, NDArray] | None = None,
) -> tuple[NDArray, NDArray, NDArray]:
    """[`rates`][fourbar.kinematics.rates.rates] from the joint points P12 = (bx, by), P23 = (cx,
    cy): the rows of J are the links' vectors themselves (r1 = -y components, r2 = x components), so
    no trigonometry."""
    a4 = a[3]
    if out is not None and out[2] is None and np.ndim(bx) == 1:
        _rates_block(a4, bx, by, cx, cy, driver, omega, alpha, out[0], out[1])
        return out
    r1 = (-by, by - cy, cy)
    r2 = (bx, cx - bx, a4 - cx)
    return rates_from_rows(r1, r2, driver, omega, alpha, out)


def _rates_block(a4: float, bx: NDArray, by: NDArray, cx: NDArray, cy: NDArray, driver: int,
                 omega: NDArray | float, alpha: NDArray | float, om: NDArray,
                 al: NDArray) -> None:
    """`rates_from_rows` on one block of a sweep, written into ``om`` and ``al``: the same
    Cramer solution with the rows r1 = (-by, u, cy), r2 = (bx, v, w) (u = by - cy, v = cx - bx,
    w = a4 - cx) and e_d's zeros and signs worked out per driver, in place, so that a block
    costs under 50 passes over its arrays instead of 60 (the speed of a long sweep is the
    number of passes, and the number of live temporaries, which must stay in cache). Agrees
    with `rates_from_rows` to rounding."""
    u, v, w = by - cy, cx - bx, a4 - cx
    t = np.empty_like(bx)
    n0 = u * w
    np.multiply(cy, v, out=t)
    n0 -= t  # r1_1 r2_2 - r1_2 r2_1
    n1 = cy * bx
    np.multiply(by, w, out=t)
    n1 += t  # r1_2 r2_0 - r1_0 r2_2
    n2 = by * v
    np.multiply(u, bx, out=t)
    n2 += t
    np.negative(n2, out=n2)  # r1_0 r2_1 - r1_1 r2_0
    # e_d . n: only the driver's combination is formed
    det = n0 if driver == 1 else n2 if driver == 4 else (n1 - n0 if driver == 2 else n2 - n1)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.divide(1.0, det)
        lam = inv * omega
        w1, w2, w4 = lam * n0, lam * n1, np.multiply(lam, n2, out=lam)
        # the rates are written now (their columns are not read again)
        om[:, 0] = w1
        np.subtract(w2, w1, out=om[:, 1])
        np.subtract(w4, w2, out=om[:, 2])
        om[:, 3] = w4
        # centripetal right-hand side: b1 = sum w_k^2 r2_k, c2 = sum w_k^2 r1_k (= -b2)
        k1, k2, k4 = np.square(w1, out=w1), np.square(w2, out=w2), np.square(w4, out=w4)
        b1 = k1 * bx
        np.multiply(k2, v, out=t)
        b1 += t
        np.multiply(k4, w, out=t)
        b1 += t
        c2 = np.multiply(k2, u, out=k2)
        np.multiply(k1, by, out=k1)
        c2 -= k1
        np.multiply(k4, cy, out=k4)
        c2 += k4
        # psi'' = (b1 (r2 x e) + c2 (r1 x e) + alpha n) / det, r x e worked out for each e_d
        q = _cramer(driver, b1, c2, bx, by, cx, cy, u, v, w, t)
        if not (alpha.__class__ is float and alpha == 0.0):
            for k, nk in enumerate((n0, n1, n2)):
                if q[k] is None:  # a zero numerator: alpha n_k alone
                    q[k] = alpha * nk
                else:
                    q[k] += alpha * nk
        # psi''_k = q_k / det; a numerator that is exactly zero still gives 0 * (1 / det)
        # (nan at a dead centre, as the generic solution does)
        cols = (0, 1, 2)
        for k in cols:
            if q[k] is not None:
                q[k] *= inv
        if q[0] is None:
            np.multiply(inv, 0.0, out=al[:, 0])
        else:
            al[:, 0] = q[0]
        if q[2] is None:
            np.multiply(inv, 0.0, out=al[:, 3])
        else:
            al[:, 3] = q[2]
    with np.errstate(invalid="ignore"):  # inf - inf at a dead centre: nan, flagged by callers
        np.subtract(al[:, 3] if q[2] is None else q[2], q[1], out=al[:, 2])
        np.subtract(q[1], al[:, 0] if q[0] is None else q[0], out=al[:, 1])


def _cramer(driver: int, b1, c2, bx, by, cx, cy, u, v, w, t) -> list[NDArray | None]:
    """The three numerators b1 (r2 x e)_k + c2 (r1 x e)_k of `_rates_block` (before the
    alpha n term and the division), for r1 = (-by, u, cy), r2 = (bx, v, w); ``t`` is scratch,
    and ``b1``, ``c2`` are reused for the results. None for a numerator that is zero."""
    if driver == 1:  # r x e = (0, r_2, -r_1)
        q1 = b1 * w
        np.multiply(c2, cy, out=t)
        q1 += t
        np.multiply(b1, v, out=b1)
        np.multiply(c2, u, out=c2)
        b1 += c2
        q2 = np.negative(b1, out=b1)
        return [None, q1, q2]
    if driver == 4:  # r x e = (r_1, -r_0, 0)
        q0 = b1 * v
        np.multiply(c2, u, out=t)
        q0 += t
        np.multiply(c2, by, out=c2)
        np.multiply(b1, bx, out=b1)
        q1 = np.subtract(c2, b1, out=c2)
        return [q0, q1, None]
    if driver == 2:  # r x e = (-r_2, -r_2, r_0 + r_1): r2_0 + r2_1 = cx, r1_0 + r1_1 = -cy
        q0 = b1 * w
        np.multiply(c2, cy, out=t)
        q0 += t
        np.negative(q0, out=q0)
        np.multiply(b1, cx, out=b1)
        np.multiply(c2, cy, out=c2)
        q2 = np.subtract(b1, c2, out=b1)
        return [q0, q0.copy(), q2]
    # driver 3: r x e = (r_1 + r_2, -r_0, -r_0): r2_1 + r2_2 = a4 - bx, r1_1 + r1_2 = by
    np.add(v, w, out=t)
    q0 = b1 * t
    np.multiply(c2, by, out=t)
    q0 += t
    np.multiply(c2, by, out=c2)
    np.multiply(b1, bx, out=b1)
    q1 = np.subtract(c2, b1, out=c2)
    return [q0, q1, q1.copy()]


def rates_from_rows(
    r1: tuple,
    r2: tuple,
    driver: int,
    omega: NDArray | float,
    alpha: NDArray | float,
    out: tuple[NDArray, NDArray, NDArray | None] | None = None,
) -> tuple[NDArray, NDArray, NDArray | None]:
    """[`rates`][fourbar.kinematics.rates.rates] from the two rows of J (d/dpsi of the loop's x and
    y): r1 = (-a1 sin psi1, -a2 sin psi2, a3 sin psi4), r2 = (a1 cos psi1, a2 cos psi2, -a3 cos
    psi4). Results are written into ``out = (omega, alpha, m)`` arrays of shape (..., 4) if given
    (``m`` may be None there: the basis is then not computed)."""
    n = (
        r1[1] * r2[2] - r1[2] * r2[1],
        r1[2] * r2[0] - r1[0] * r2[2],
        r1[0] * r2[1] - r1[1] * r2[0],
    )
    shape = np.shape(n[0]) + (4,)
    om, al, m = out if out is not None else (np.empty(shape), np.empty(shape), np.empty(shape))
    if m is not None:  # a caller that needs no basis passes None and saves four passes
        m[..., 0] = n[0]
        np.subtract(n[1], n[0], out=m[..., 1])
        np.subtract(n[2], n[1], out=m[..., 2])
        m[..., 3] = n[2]
    e = _E[driver]
    with np.errstate(divide="ignore", invalid="ignore"):
        det = np.asarray(_dot(e, n), dtype=float)  # an array, so 1/0 is inf, not an error
        inv = 1.0 / det
        lam = omega * inv
        w1, w2, w4 = lam * n[0], lam * n[1], lam * n[2]
        # J psi'' = b, the centripetal terms: b1 = sum w_k^2 r2_k, b2 = -sum w_k^2 r1_k.
        k1, k2, k4 = w1 * w1, w2 * w2, w4 * w4
        b1 = k1 * r2[0] + k2 * r2[1] + k4 * r2[2]
        c2 = k1 * r1[0] + k2 * r1[1] + k4 * r1[2]  # = -b2, its sign folded into y below
        # Cramer: psi'' = (b1 (r2 x e) + b2 (e x r1) + alpha n) / det, with -y = r1 x e
        x = (_dot((e[2], -e[1]), r2[1:]), _dot((-e[2], e[0]), r2[0::2]),
             _dot((e[1], -e[0]), r2[:2]))
        y = (_dot((e[2], -e[1]), r1[1:]), _dot((-e[2], e[0]), r1[0::2]),
             _dot((e[1], -e[0]), r1[:2]))
        q = [_dot((1.0, 1.0, 1.0), (_mul(b1, x[k]), _mul(c2, y[k]), _mul(alpha, n[k]))) * inv
             for k in range(3)]
    with np.errstate(invalid="ignore"):  # inf - inf at a dead centre: nan, flagged by callers
        om[..., 0] = w1
        np.subtract(w2, w1, out=om[..., 1])
        np.subtract(w4, w2, out=om[..., 2])
        om[..., 3] = w4
        al[..., 0] = q[0]
        al[..., 1] = q[1] - q[0]
        al[..., 2] = q[2] - q[1]
        al[..., 3] = q[2]
    return om, al, m


def _mul(u: NDArray | float, v: NDArray | float) -> NDArray | float:
    """u * v, or a scalar 0.0 when either is a float zero (no array pass). Callers pass
    Python floats for scalars (0-d arrays are converted by
    [`fourbar.sweep`][fourbar.kinematics.state.sweep])."""
    if (u.__class__ is float and u == 0.0) or (v.__class__ is float and v == 0.0):
        return 0.0
    return u * v
