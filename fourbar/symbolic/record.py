"""The record one derivation produces: the equation, its LaTeX and the derivation steps."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp


@dataclass
class Derived:
    """One derived equation ``lhs = rhs`` of the paper.

    Attributes
    ----------
    id : str
        Stable identifier ``"eqN"`` (the site's anchor).
    number : int
        The paper's equation number.
    title : str
        Short description.
    lhs, rhs : sympy.Expr
        The derived equation in the paper's symbols (A1..D2 kept as symbols; see
        `fourbar.symbolic.symbols.FACTORS`).
    latex : str
        Display LaTeX with ``\\tag{N}``.
    steps : list of str
        Human-readable derivation steps (the evidence of the report).
    facts : dict
        JSON-serialisable extra results (degrees, root counts, ...).
    display : tuple or None
        ``(lhs, rhs, where)``: the sympy expressions the LaTeX was printed from (``where`` maps
        a symbol of a flattened display, such as P13 in Eq. 22, to its expression); None when
        the LaTeX was printed from ``lhs`` and ``rhs`` themselves. Tests check that it equals
        the derived equation.
    """

    id: str
    number: int
    title: str
    lhs: sp.Expr
    rhs: sp.Expr
    latex: str
    steps: list[str] = field(default_factory=list)
    facts: dict[str, Any] = field(default_factory=dict)
    display: tuple | None = None

    def to_json(self) -> dict[str, Any]:
        """Serialise (the sympy parts as ``sympy.sstr`` strings, parsed back by sympify)."""
        return {
            "id": self.id,
            "number": self.number,
            "title": self.title,
            "lhs": sp.sstr(self.lhs),
            "rhs": sp.sstr(self.rhs),
            "latex": self.latex,
            "steps": list(self.steps),
            "facts": self.facts,
        }
