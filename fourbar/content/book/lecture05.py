"""Named values of lecture 05 (lectures/05-*.md); the contract is in ``fourbar.content.book``.

Names are snake_case; each value is a number or a string. The page writes
``<!-- fourbar:value NAME [fmt=SPEC] -->``; arithmetic lives here, tested and linted.
"""

from __future__ import annotations

import functools
from typing import Any


@functools.cache
def values() -> dict[str, Any]:
    """Every named value of the page (computed once per process)."""
    return {}
