"""The kernel API: numeric kinematics on plain floats and numpy arrays, one function per idea.

Other layers (content, assignments, the site, extrema) call these names and no private ones;
lengths are passed as a tuple ``a = (a1, a2, a3, a4)`` (use
[`fourbar.Linkage.unit`][fourbar.linkage.Linkage.unit], lengths of sum 1, so that no product of
lengths overflows), angles in radians.

| concept | its one home |
|---|---|
| joint points from the driver | `joint_points` (arrays), `pose_one` (one pose) |
| joint points from the angles | `points_from_angles` |
| all four angles | `angles` (arrays), `pose_one` (one pose) |
| toggle / flat triangle | `triangle_excess` (exact, scale-free: `FLAT_TOL`) |
| velocity basis m | `basis` (arrays), `basis_one` (one pose) |
| rates, accelerations, jerk | `derivatives` (any order, one pose), `rates` (arrays) |
| instant centres | `icv_homogeneous` (arrays), `icv_one` (one pose) |
| Aronhold-Kennedy lines | `KENNEDY_LINES`; d_XY: `signed_distance`, `kennedy_distances` |
| ratios from the centres | `ratios_from_centres` |
| collineation axis | `collineation_axis` |
| Grashof class, k1..k5, A1..D2 | `fourbar.linkage.grashof_class`, `freudenstein_k`, `io_factors` |
| following one circuit | `follow_circuit` |
| transmission, jerk, coupler point | `pose_extras`; a traced curve: `coupler_curve_points` |
| limit positions (the IO discriminant) | `limits`, `discriminant_coefficients` |
| flags and bounds | `FLAG_DOC`, `PAIRS`, `MAX_RATE`, `REST_TOL`, `PARALLEL_TOL`, `SHORT_BASE` |

The independent oracle in `fourbar.paper` and the closed-form baseline in
``scripts/bench.py`` deliberately do not use these: they are the checks.
"""

from fourbar.kinematics.centres import (
    ICV_NAMES,
    KENNEDY_LINES,
    PARALLEL_TOL,
    collineation_axis,
    icv_homogeneous,
    icv_one,
    kennedy_distances,
    line_direction,
    ratios_from_centres,
    signed_distance,
)
from fourbar.kinematics.circuits import follow_circuit
from fourbar.kinematics.coupler import coupler_curve_points
from fourbar.kinematics.extras import pose_extras
from fourbar.kinematics.limits import discriminant_coefficients, limits
from fourbar.kinematics.position import (
    FLAT_TOL,
    MODES,
    SHORT_BASE,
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
from fourbar.kinematics.state import FLAG_DOC, MAX_RATE, PAIRS, REST_TOL  # noqa: I001

__all__ = [
    "FLAG_DOC",
    "FLAT_TOL",
    "ICV_NAMES",
    "KENNEDY_LINES",
    "MAX_RATE",
    "MODES",
    "PAIRS",
    "PARALLEL_TOL",
    "REST_TOL",
    "SHORT_BASE",
    "coupler_curve_points",
    "discriminant_coefficients",
    "follow_circuit",
    "limits",
    "pose_extras",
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
