"""Symbolic derivations of the paper's equations (sympy), their LaTeX, and a disk cache.

Public API (cheap to import: sympy is imported only when a derivation has to run)::

    from fourbar import symbolic
    symbolic.equations()        # {"eq1": {...}, ...}: every derived equation as JSON data
    symbolic.latex("eq18")      # display LaTeX of one equation, with \\tag{18}
    symbolic.latex_all()        # {"eq1": "...", ...}
    symbolic.ids()              # the ids, in equation order
    symbolic.cache_dir()        # where the cache lives

Each record of [`equations`][fourbar.symbolic.equations] has ``id``, ``number``, ``title``,
``lhs``/``rhs`` (sympy strings in the names of `fourbar.symbolic.symbols`), ``latex``, ``steps``
(the derivation) and ``facts`` (extra results such as the degree of Eq. 32). Ids are ``"eqN"`` for
the paper's Eq. (N) and ``"coef"`` for the definitions of A..D2 printed with Eq. (5).

Every LaTeX string is printed from sympy expressions (`PaperPrinter` and the polynomial
printers of `fourbar.symbolic.render`); sums too wide for one line are broken into ``aligned``
lines at top-level terms. The disk cache lives in a private directory and each entry is checked
by its content hash: a damaged entry is recomputed, with one line on stderr that says so
(`fourbar.symbolic.cache`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fourbar.symbolic.cache import cache_dir, load, source_hash, store

_HERE = Path(__file__).resolve().parent
_MEMO: dict[str, Any] = {}

__all__ = ["cache_dir", "derivation_key", "equations", "ids", "latex", "latex_all"]


def derivation_key() -> str:
    """Hash of the derivation source files: the cache key."""
    return source_hash(sorted(_HERE.glob("*.py")))


_RECORD_KEYS = {"id", "number", "title", "lhs", "rhs", "latex", "steps", "facts"}


def _valid_equations(data: Any) -> bool:
    """The shape of a cached [`equations`][fourbar.symbolic.equations] result (a damaged entry is
    recomputed)."""
    return isinstance(data, dict) and bool(data) and all(
        isinstance(k, str) and isinstance(v, dict) and set(v) >= _RECORD_KEYS
        and v["id"] == k and isinstance(v["latex"], str) and isinstance(v["number"], int)
        for k, v in data.items())


def equations(refresh: bool = False) -> dict[str, dict[str, Any]]:
    """Every derived equation, keyed by id (see the module docstring).

    Parameters
    ----------
    refresh : bool
        Re-derive even if a cached result exists.
    """
    key = derivation_key()
    if not refresh:
        if _MEMO.get("key") == key:
            return _MEMO["equations"]
        data = load("symbolic", key, validate=_valid_equations)
        if data is not None:
            _MEMO.update(key=key, equations=data)
            return data
    from fourbar.symbolic.derive import derive_json

    data = derive_json()
    store("symbolic", key, data)
    _MEMO.update(key=key, equations=data)
    return data


def ids() -> list[str]:
    """Equation ids in the paper's order."""
    eqs = equations()
    return sorted(eqs, key=lambda k: (eqs[k]["number"], k != f"eq{eqs[k]['number']}", k))


def latex(eq_id: str) -> str:
    """Display LaTeX (with ``\\tag{N}``) of the derived equation ``eq_id``, e.g. ``"eq18"``.

    Raises
    ------
    KeyError
        If no derived equation has this id.
    """
    eqs = equations()
    if eq_id not in eqs:
        raise KeyError(f"no derived equation {eq_id!r}; known: {', '.join(ids())}")
    return eqs[eq_id]["latex"]


def latex_all() -> dict[str, str]:
    """{id: LaTeX} for every derived equation."""
    return {k: v["latex"] for k, v in equations().items()}
