"""Named values of lecture 01 (lectures/01-*.md); the contract is in ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.
"""

from __future__ import annotations

import functools
from typing import Any

from fourbar import Linkage

#: The paper's example linkage (a1, a2, a3, a4), the one Tables I, III and IV use.
EXAMPLE = (5.0, 6.0, 8.0, 2.0)


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process).

    ``example_grashof``: Grashof class of the paper's example (``Linkage.grashof``).
    ``example_grashof_margin``: p + q - (s + l) with s, l the shortest and longest links
    (positive for a Grashof linkage): the sum of all four links less twice s + l.
    """
    lk = Linkage(*EXAMPLE)
    return {
        "example_grashof": lk.grashof,
        "example_grashof_margin": lk.scale - 2 * (min(lk.a) + max(lk.a)),
    }
