"""Hypothesis strategies: random linkages of every Grashof class and poses on them."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st

from fourbar import Linkage

lengths = st.floats(min_value=0.5, max_value=20.0, allow_nan=False, allow_infinity=False)


@st.composite
def linkages(draw) -> Linkage:
    a = [draw(lengths) for _ in range(4)]
    longest = max(a)
    assume(longest < 0.95 * (sum(a) - longest))  # a closed, non-degenerate chain
    lk = Linkage(*a)
    assume(lk.grashof != "change-point")
    return lk


@st.composite
def poses(draw, driver: int | None = None):
    """(linkage, driver, angle in degrees, mode) well inside the driver's range of motion."""
    lk = draw(linkages())
    d = driver or draw(st.sampled_from([1, 2, 3, 4]))
    lo, hi = lk.cos_bounds(d)
    lo, hi = max(lo, -1.0), min(hi, 1.0)
    assume(hi - lo > 1e-3)
    c = draw(st.floats(min_value=lo, max_value=hi))
    # keep away from the toggles at the ends (where the rates blow up) by a small margin
    margin = 1e-3 * (hi - lo)
    assume(lo + margin < c < hi - margin)
    t = math.degrees(math.acos(c)) * draw(st.sampled_from([1, -1]))
    mode = draw(st.sampled_from(["minus", "plus"]))
    return lk, d, t, mode


def joint_points(lk: Linkage, theta_deg) -> tuple[np.ndarray, np.ndarray]:
    """P12 and P23 straight from the angle conventions (independent of fourbar's solver)."""
    t = np.radians(np.asarray(theta_deg))
    b = lk.a1 * np.exp(1j * t[..., 0])
    c = b + lk.a2 * np.exp(1j * (t[..., 0] + t[..., 1]))
    return b, c
