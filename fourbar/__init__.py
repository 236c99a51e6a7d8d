"""fourbar: velocity and acceleration kinematics of planar 4R linkages.

The package behind the course textbook on Hayes et al. (2021), *Algebraic Differential
Kinematics of Planar 4R Linkages*. Degrees at every interface a person sees, radians inside.

Examples
--------
>>> from fourbar import Linkage, analyze
>>> st = analyze(Linkage(5, 6, 8, 2), 45.0)
>>> round(st.theta[4], 4), round(st.ratios[4, 1], 4)
(20.5445, 1.0657)
"""

from fourbar.errors import FourbarError, OutOfRangeError, SingularPoseError
from fourbar.kinematics.position import MODES, Pose, solve
from fourbar.kinematics.state import FLAG_DOC, PAIRS, State, Sweep, analyze, sweep
from fourbar.linkage import (
    GRASHOF_CLASSES,
    MIN_RELATIVE_LENGTH,
    Linkage,
    freudenstein_k,
    grashof_class,
    io_factors,
)

__version__ = "0.1.0"

__all__ = [
    "FLAG_DOC",
    "GRASHOF_CLASSES",
    "MIN_RELATIVE_LENGTH",
    "MODES",
    "PAIRS",
    "FourbarError",
    "Linkage",
    "OutOfRangeError",
    "Pose",
    "SingularPoseError",
    "State",
    "Sweep",
    "analyze",
    "freudenstein_k",
    "grashof_class",
    "io_factors",
    "solve",
    "sweep",
]
"""The public API. Numeric kernels on plain arrays are in `fourbar.kinematics` (its
docstring names the one home of each concept); everything else is internal."""
