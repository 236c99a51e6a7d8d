"""Named values of the book's pages: the numbers a lecture shows, computed once, in Python.

Contract (issue 10, "lectures name their numbers")
--------------------------------------------------
* One module per page: ``lectureNN.py`` for the lecture whose file name starts with the two
  digits ``NN`` (``lectures/03-velocity.md`` -> ``lecture03``), ``overview.py`` for
  ``lectures/index.md``. A page without a module has no named values.
* Each module defines ``values() -> dict[str, Any]``, decorated with ``functools.cache``: the
  page's named values, computed with the public API only (``from fourbar import Linkage,
  analyze, solve, sweep``; ``from fourbar.extrema import extrema``).
* Names are snake_case identifiers; each value is a number (int or float, numpy scalars too)
  or a string. Arithmetic lives here, where it is tested and linted, not in the prose.
* A page refers to a value by name: ``<!-- fourbar:value theta4_at_45 fmt=.4f -->``. In the
  site's evaluator the page's names are added to the base names (``Linkage``, ``analyze``, ...)
  and shadow them; a short expression over names stays allowed (``-x``, ``x.attr``, ``x[1]``).

Examples
--------
>>> page_values("01-the-planar-4r")["example_grashof"]
'drag-link'
>>> dict(page_values("99-no-such-page"))
{}
"""

from __future__ import annotations

import importlib
import numbers
import re
from collections.abc import Mapping
from pathlib import PurePosixPath
from types import MappingProxyType
from typing import Any

__all__ = ["module_name", "page_values"]

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_LECTURE = re.compile(r"^(?P<nn>[0-9]{2})(?:-|$)")


def module_name(stem: str) -> str | None:
    """The module holding the named values of page ``stem`` (or None: the page has none).

    ``stem`` is a page's file stem (``"03-velocity"``); a path such as
    ``"lectures/03-velocity.md"`` is reduced to its stem first.

    Examples
    --------
    >>> module_name("lectures/03-velocity.md"), module_name("index"), module_name("print")
    ('fourbar.content.book.lecture03', 'fourbar.content.book.overview', None)
    """
    name = PurePosixPath(stem).name
    name = name[:-3] if name.endswith(".md") else name
    if name == "index":
        return f"{__name__}.overview"
    m = _LECTURE.match(name)
    return f"{__name__}.lecture{m['nn']}" if m else None


def page_values(stem: str) -> Mapping[str, Any]:
    """The named values of page ``stem`` (read-only), checked against the contract above.

    Raises ``TypeError``/``ValueError`` naming the module when a name is not snake_case or a
    value is not a number or a string (a bool is not a number here).
    """
    modname = module_name(stem)
    if modname is None:
        return MappingProxyType({})
    try:
        module = importlib.import_module(modname)
    except ModuleNotFoundError as exc:
        if exc.name != modname:  # the module exists but one of its imports does not
            raise
        return MappingProxyType({})
    found = module.values()
    for name, value in found.items():
        if not isinstance(name, str) or not _NAME.match(name):
            raise ValueError(f"{modname}: value name {name!r} is not snake_case")
        if isinstance(value, bool) or not isinstance(value, numbers.Real | str):
            raise TypeError(f"{modname}: value {name!r} is a {type(value).__name__}, "
                            "not a number or a string")
    return MappingProxyType(found)
