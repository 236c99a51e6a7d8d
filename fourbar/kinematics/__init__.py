"""The kernel API: numeric kinematics on plain floats and numpy arrays, one function per idea.

Other layers (content, assignments, the site, extrema) call these names and no private ones;
lengths are passed as a tuple ``a = (a1, a2, a3, a4)`` (use :attr:`fourbar.Linkage.unit`, lengths
of sum 1, so that no product of lengths overflows), angles in radians.

=============================  =================================================================
concept                        its one home
=============================  =================================================================
joint points from the driver   :func:`joint_points` (arrays), :func:`pose_one` (one pose)
joint points from the angles   :func:`points_from_angles`
all four angles                :func:`angles` (arrays), :func:`pose_one` (one pose)
toggle / flat triangle         :func:`triangle_excess` (exact, scale-free: :data:`FLAT_TOL`)
velocity basis m               :func:`basis` (arrays), :func:`basis_one` (one pose)
rates, accelerations, jerk     :func:`derivatives` (any order, one pose), :func:`rates` (arrays)
instant centres                :func:`icv_homogeneous` (arrays), :func:`icv_one` (one pose)
Aronhold-Kennedy lines         :data:`KENNEDY_LINES`; d_XY :func:`signed_distance`,
                               :func:`kennedy_distances`; ratios :func:`ratios_from_centres`
collineation axis              :func:`collineation_axis`
Grashof class, k1..k5, A1..D2  :func:`fourbar.linkage.grashof_class`,
                               :func:`fourbar.linkage.freudenstein_k`,
                               :func:`fourbar.linkage.io_factors`
=============================  =================================================================

The independent oracle in :mod:`fourbar.paper` and the closed-form baseline in
``scripts/bench.py`` deliberately do not use these: they are the checks.
"""

from fourbar.kinematics.centres import (
    ICV_NAMES,
    KENNEDY_LINES,
    collineation_axis,
    icv_homogeneous,
    icv_one,
    kennedy_distances,
    line_direction,
    ratios_from_centres,
    signed_distance,
)
from fourbar.kinematics.position import (
    FLAT_TOL,
    MODES,
    angles,
    half_angle,
    joint_points,
    mode_name,
    mode_sign,
    points_from_angles,
    pose_one,
    triangle_excess,
    wrap360,
)
from fourbar.kinematics.rates import basis, basis_one, derivatives, rates

__all__ = [
    "FLAT_TOL",
    "ICV_NAMES",
    "KENNEDY_LINES",
    "MODES",
    "angles",
    "basis",
    "basis_one",
    "collineation_axis",
    "derivatives",
    "half_angle",
    "icv_homogeneous",
    "icv_one",
    "joint_points",
    "kennedy_distances",
    "line_direction",
    "mode_name",
    "mode_sign",
    "points_from_angles",
    "pose_one",
    "rates",
    "ratios_from_centres",
    "signed_distance",
    "triangle_excess",
    "wrap360",
]
