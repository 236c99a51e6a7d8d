"""One problem instance (a *variant*): the given values and everything computed from them once.

A `Work` holds a variant's parameters (``links``, ``theta1``, ``mode``, ``omega1``,
``alpha1``), the [`Linkage`][fourbar.linkage.Linkage], the analysed
[`State`][fourbar.kinematics.state.State] at the given pose and, computed only when a question asks
for it, the extreme velocity ratios of the variant's assembly mode. Question answers and worked
steps read from it, so a variant is solved once. The pose itself is the package's one record,
`Work.state` (a [`State`][fourbar.kinematics.state.State]); `Work` adds only the givens and the
variant's own derived quantities.
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from fourbar import Linkage, analyze
from fourbar.assign.kernel import basis, ratio_extrema


def fmt(x: float, digits: int = 4) -> str:
    """A number as shown to a person: fixed decimals, no negative zero."""
    s = f"{x:.{digits}f}"
    return s[1:] if s.startswith("-") and float(s) == 0.0 else s


def fmt_len(x: float) -> str:
    """A 'nice' length or angle given in a problem: ``5``, ``6.5``."""
    return f"{x:g}"


class Work:
    """A variant's givens and the quantities derived from them (computed once, lazily)."""

    def __init__(self, params: dict):
        self.params = params
        self.linkage = Linkage(*params["links"])
        self.theta1 = float(params["theta1"])
        self.mode = params["mode"]
        self.omega1 = float(params.get("omega1", 1.0))
        self.alpha1 = float(params.get("alpha1", 0.0))

    @cached_property
    def state(self):
        """The analysed pose ([`fourbar.analyze`][fourbar.kinematics.state.analyze]) at theta1 with
        the given rates."""
        return analyze(self.linkage, self.theta1, 1, self.mode, self.omega1, self.alpha1)

    @cached_property
    def m(self) -> tuple[float, float, float]:
        """(m1, n2, m4) = (a2 a3 sin t3, a1 a3 sin(t4 - t1), a1 a2 sin t2), Lecture 3's names:
        the velocity basis (thetadot1, thetadot2, thetadot3, thetadot4) ~ (m1, n2 - m1, m4 - n2,
        m4) (Eq. 14), from the kernel
        [`fourbar.kinematics.rates.basis`][fourbar.kinematics.rates.basis] on the given lengths."""
        th = np.radians([self.state.theta[i] for i in (1, 2, 3, 4)])
        m = basis(self.linkage.a, th)
        return (float(m[0]), float(m[0] + m[1]), float(m[3]))

    @cached_property
    def ratio_extrema(self) -> list[dict]:
        """Extremes of thetadot4/thetadot1 over a full turn of a1 in this variant's mode (Eq. 32):
        ``[{"theta1": deg in [0, 360), "ratio": r, "P13": x}]`` sorted by theta1."""
        out = [{"theta1": e["theta1"] % 360.0, "ratio": e["ratio"],
                "P13": e["P13"] if e["P13"] is not None else math.inf}
               for e in ratio_extrema(self.linkage, self.mode)]
        return sorted(out, key=lambda e: e["theta1"])

    def extreme(self, which: str) -> dict:
        """The global maximum (``which="max"``) or minimum of thetadot4/thetadot1."""
        pick = max if which == "max" else min
        return pick(self.ratio_extrema, key=lambda e: e["ratio"])

    @cached_property
    def points(self) -> dict[str, tuple[float, float]]:
        """Joint positions P14, P12 (B), P23 (C), P34 of the given pose: the primary instant
        centres of [`fourbar.analyze`][fourbar.kinematics.state.analyze]."""
        icv = self.state.icv
        return {k: (float(icv[k][0]), float(icv[k][1])) for k in ("P14", "P12", "P23", "P34")}
