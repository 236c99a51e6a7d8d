"""Named values of the overview page (lectures/index.md); the contract: ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.
"""

from __future__ import annotations

import functools
import math
from typing import Any

from fourbar import Linkage, analyze


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process): the running example
    a = (5, 6, 8, 2) at Table I's pose (theta1 = 45 deg, mode "minus")."""
    lk = Linkage(5, 6, 8, 2)
    st = analyze(lk, 45.0)
    s2, s3 = math.sin(math.radians(st.theta[2])), math.sin(math.radians(st.theta[3]))
    return {
        "grashof_5682": lk.grashof,
        "theta2_at_45": st.theta[2], "theta3_at_45": st.theta[3],
        "ratio41_at_45": st.ratios[4, 1],
        # the two sides of Eq. (21)'s loop-closure form: a1 sin(theta2) and a3 sin(theta3)
        "a1_sin_theta2_at_45": lk.a1 * s2, "a3_sin_theta3_at_45": lk.a3 * s3,
    }
