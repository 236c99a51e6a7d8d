"""Run every derivation (imports sympy): the cold path behind
[`fourbar.symbolic`][fourbar.symbolic]."""

from __future__ import annotations

from typing import Any

from fourbar.symbolic.acceleration import acceleration_equations
from fourbar.symbolic.centres import centre_equations
from fourbar.symbolic.parallel import parallel_equations
from fourbar.symbolic.position import position_equations
from fourbar.symbolic.record import Derived
from fourbar.symbolic.velocity import velocity_equations


def derive_all() -> list[Derived]:
    """Every derived equation, ordered by equation number (the coefficient block after Eq. 5's
    id-less neighbours)."""
    recs = (position_equations() + velocity_equations() + centre_equations()
            + parallel_equations() + acceleration_equations())
    return sorted(recs, key=lambda r: (r.number, r.id != f"eq{r.number}", r.id))


def derive_json() -> dict[str, dict[str, Any]]:
    """`derive_all` as a JSON-ready dict keyed by id."""
    return {r.id: r.to_json() for r in derive_all()}
