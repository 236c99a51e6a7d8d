"""Angular velocities and accelerations of every joint, from the loop-closure equation.

With absolute link angles psi1 = theta1, psi2 = theta1 + theta2 (coupler), psi4 = theta4, the
chain closes when a1 e^{i psi1} + a2 e^{i psi2} - a3 e^{i psi4} = a4. Its time derivative is a
linear system J psi' = 0 with two real rows; the driver's rate adds a third row e_d. The null
vector of J is the cross product of its rows,

    n = (a2 a3 sin(theta3), a1 a3 sin(theta4 - theta1), a1 a2 sin(theta2)),

so the joint rates (theta1', ..., theta4') are proportional to the *velocity basis*
m = (n1, n2 - n1, n3 - n2, n3). Every velocity ratio is m_i / m_j. The second derivative is
the same system with a right-hand side, solved by Cramer's rule; its determinant is m_d, which
vanishes exactly when the driving joint is at a dead centre.

This module is the loop-closure route. The paper's algebraic route (Eqs. 11-20, 40-46) lives in
:mod:`fourbar.algebraic` and the instant-centre route (Eqs. 21, 24-26) in
:mod:`fourbar.kinematics.centres`; the tests hold the three against each other.
"""

from __future__ import annotations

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
    """Velocity basis m (shape ``th.shape``): theta_i' / theta_j' = m_i / m_j.

    ``th`` holds theta1..theta4 in radians on its last axis.
    """
    a1, a2, a3, _ = a
    t1, t2, t3, t4 = np.moveaxis(th, -1, 0)
    n1 = a2 * a3 * np.sin(t3)
    n2 = a1 * a3 * np.sin(t4 - t1)
    n3 = a1 * a2 * np.sin(t2)
    return np.stack([n1, n2 - n1, n3 - n2, n3], axis=-1)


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
    a : link lengths (a1, a2, a3, a4)
    th : ndarray (..., 4), joint angles in radians (from :func:`position.angles`)
    driver : 1..4, the joint whose rate ``omega`` (rad/s) and acceleration ``alpha`` (rad/s^2)
        are given.

    Returns
    -------
    omega, alpha, m : ndarrays (..., 4)
        Joint rates theta_i', theta_i'' and the velocity basis. Where m[driver] is 0 (the
        driver at a dead centre) omega and alpha are inf or nan: callers flag it.
    """
    a1, a2, a3, _ = a
    t1, t2, t3, t4 = np.moveaxis(th, -1, 0)
    p2 = t1 + t2
    c1, s1 = np.cos(t1), np.sin(t1)
    c2, s2 = np.cos(p2), np.sin(p2)
    c4, s4 = np.cos(t4), np.sin(t4)
    # Rows of J (d/dpsi of the loop's x and y) and their cross product n.
    r1 = (-a1 * s1, -a2 * s2, a3 * s4)
    r2 = (a1 * c1, a2 * c2, -a3 * c4)
    n = (
        r1[1] * r2[2] - r1[2] * r2[1],
        r1[2] * r2[0] - r1[0] * r2[2],
        r1[0] * r2[1] - r1[1] * r2[0],
    )
    m = np.stack([n[0], n[1] - n[0], n[2] - n[1], n[2]], axis=-1)
    e = _E[driver]
    det = e[0] * n[0] + e[1] * n[1] + e[2] * n[2]
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = omega / det
        w1, w2, w4 = lam * n[0], lam * n[1], lam * n[2]
        # J psi'' = b, with b the centripetal terms of the loop's second derivative.
        b1 = a1 * w1 * w1 * c1 + a2 * w2 * w2 * c2 - a3 * w4 * w4 * c4
        b2 = a1 * w1 * w1 * s1 + a2 * w2 * w2 * s2 - a3 * w4 * w4 * s4
        # Cramer: psi'' = (b1 (r2 x e) + b2 (e x r1) + alpha n) / det
        x = (
            r2[1] * e[2] - r2[2] * e[1],
            r2[2] * e[0] - r2[0] * e[2],
            r2[0] * e[1] - r2[1] * e[0],
        )
        y = (
            e[1] * r1[2] - e[2] * r1[1],
            e[2] * r1[0] - e[0] * r1[2],
            e[0] * r1[1] - e[1] * r1[0],
        )
        q1 = (b1 * x[0] + b2 * y[0] + alpha * n[0]) / det
        q2 = (b1 * x[1] + b2 * y[1] + alpha * n[1]) / det
        q4 = (b1 * x[2] + b2 * y[2] + alpha * n[2]) / det
    om = np.stack([w1, w2 - w1, w4 - w2, w4], axis=-1)
    al = np.stack([q1, q2 - q1, q4 - q2, q4], axis=-1)
    return om, al, m
