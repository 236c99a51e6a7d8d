"""The kernel functions the assignments use beyond the public API ([`fourbar`][fourbar]), in one
place: every other module of [`fourbar.assign`][fourbar.assign] imports only [`fourbar`][fourbar],
its errors and this module, so a change of the kinematics' layout touches this file alone.

* [`angles`][fourbar.kinematics.position.angles] - joint angles (radians) from the driver's angle,
  vectorized (Eqs. 5-7);
* [`mode_sign`][fourbar.kinematics.position.mode_sign] - the sign sigma of an assembly-mode name;
* [`basis`][fourbar.kinematics.rates.basis] - the velocity basis m,
  thetadot_i/thetadot_j = m_i/m_j (Eq. 14);
* `icv` - the six instant centres as points, vectorized (Aronhold-Kennedy, Eq. 21);
* [`ratio_extrema`][fourbar.extrema.ratio_extrema] - the extremes of thetadot4/thetadot1 over a turn
  (Eq. 32);
* [`pose_extras`][fourbar.kinematics.extras.pose_extras] - transmission angle, jerk and coupler
  point of one pose (issue 20).

All take lengths scaled to unit sum ([`fourbar.Linkage.unit`][fourbar.linkage.Linkage.unit]) where
they take lengths, except [`ratio_extrema`][fourbar.extrema.ratio_extrema], which takes a
[`fourbar.Linkage`][fourbar.linkage.Linkage].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from fourbar.extrema import ratio_extrema
from fourbar.kinematics.centres import icv_homogeneous
from fourbar.kinematics.extras import pose_extras
from fourbar.kinematics.position import angles, mode_sign
from fourbar.kinematics.rates import basis


def icv(a: tuple[float, float, float, float], th: NDArray) -> dict[str, NDArray]:
    """The six instant centres as points ``(..., 2)`` from the homogeneous ones of the kernel;
    ``nan`` where a centre is at infinity."""
    out = {}
    for k, p in icv_homogeneous(a, th).items():
        w = p[..., 2:3]
        with np.errstate(divide="ignore", invalid="ignore"):
            out[k] = np.where(w == 0.0, np.nan, p[..., :2] / w)
    return out


__all__ = ["angles", "basis", "icv", "mode_sign", "pose_extras", "ratio_extrema"]
