"""Hypothesis strategies for issue 20's tests: linkages of a chosen Grashof class (every class
but the measure-zero change point, whose exact cases are tested by name) and input poses well
inside the range of motion, in either mode."""

from __future__ import annotations

import math

from hypothesis import assume
from hypothesis import strategies as st

from fourbar import Linkage

#: The Grashof classes of full measure, and where each puts the shortest link (a1..a4).
CLASSES = {"crank-rocker": 0, "double-rocker": 1, "rocker-crank": 2, "drag-link": 3,
           "triple-rocker": None}

_len = st.floats(min_value=1.0, max_value=10.0, allow_nan=False, allow_infinity=False)


@st.composite
def classed_linkages(draw, cls: str | None = None) -> Linkage:
    """A linkage of class ``cls`` (drawn when None), clear of the change-point boundary."""
    cls = cls or draw(st.sampled_from(sorted(CLASSES)))
    a = sorted(draw(_len) for _ in range(4))
    s, p, q, long_ = a
    if cls == "triple-rocker":
        assume(s + long_ > 1.05 * (p + q) and long_ < 0.95 * (s + p + q))
        order = draw(st.permutations(a))
    else:
        assume(s + long_ < 0.95 * (p + q) and s < 0.95 * p)
        rest = draw(st.permutations(a[1:]))
        order = list(rest)
        order.insert(CLASSES[cls], s)
    lk = Linkage(*order)
    assert lk.grashof == cls, (order, lk.grashof, cls)
    return lk


@st.composite
def input_poses(draw, cls: str | None = None, margin: float = 0.05):
    """(linkage, theta1 in degrees, mode), theta1 at least ``margin`` of its interval away
    from the ends of a rocker input's range."""
    lk = draw(classed_linkages(cls))
    rom = lk.range_of_motion(1)
    frac = draw(st.floats(min_value=margin, max_value=1.0 - margin))
    if rom is None:
        t = -180.0 + 360.0 * frac
    else:
        lo, hi = draw(st.sampled_from(rom))
        t = lo + (hi - lo) * frac
    mode = draw(st.sampled_from(["minus", "plus"]))
    return lk, t, mode


def branch_samples(lk: Linkage, n: int, margin: float = 1e-3) -> list[list[float]]:
    """theta1 samples (degrees) along each interval of the input's range (the full turn for a
    crank), ``margin`` of the interval in from its ends."""
    rom = lk.range_of_motion(1) or [(-180.0, 180.0)]
    out = []
    for lo, hi in rom:
        if (lo, hi) == (-180.0, 180.0):
            out.append([lo + (hi - lo) * k / n for k in range(n + 1)])
        else:
            w = (hi - lo) * margin
            out.append([lo + w + (hi - lo - 2 * w) * k / n for k in range(n + 1)])
    return out


def angle_close(x: float, y: float, tol: float) -> bool:
    """Two angles in degrees within tol of each other modulo 360."""
    return abs(math.remainder(x - y, 360.0)) <= tol
