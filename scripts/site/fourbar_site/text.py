"""The site's one number formatter and its one escaper per output format (issue 10).

Every number the site prints (an inline value, a table cell, a printed number of the paper, a
value in the verification report) goes through ``number``; every piece of text put into HTML
(text node, attribute or TeX) goes through ``html``, and into Markdown through ``markdown``.
"""

from __future__ import annotations

import html as _html
import math
import re

from .errors import SiteError

#: How infinity prints (a centre at infinity, a pole of the velocity ratio).
INFINITY = "∞"


def number(x: float, spec: str = ".4f") -> str:
    """``x`` formatted with the format ``spec``; infinity as ``∞``/``-∞``, never ``-0``.

    A value that rounds to zero prints without its sign (``-0.00001`` -> ``0.0000``), so the
    book never shows a negative zero; every other value keeps its sign.

    >>> number(-0.5), number(-0.00001), number(2.0, ".0f"), number(float("-inf"))
    ('-0.5000', '0.0000', '2', '-∞')
    """
    x = float(x)
    if math.isnan(x):
        raise SiteError("computed NaN")
    if math.isinf(x):
        return INFINITY if x > 0 else "-" + INFINITY
    try:
        text = format(x, spec)
    except ValueError as exc:
        raise SiteError(f"bad format {spec!r}: {exc}") from exc
    if text.startswith("-") and _is_zero(text[1:]):
        return text[1:]
    return text


def _is_zero(text: str) -> bool:
    """True for the text of a zero (``0``, ``0.000``, ``0e+00``, ``0.0%``)."""
    digits = re.sub(r"[eE][+-]?[0-9]+$", "", text.rstrip("%"))
    return bool(digits) and set(digits) <= set("0.,_")


def decimals(x: float, dec: int) -> str:
    """``x`` with ``dec`` decimals (``number`` with ``.{dec}f``)."""
    return number(x, f".{dec}f")


def printed(x: float) -> str:
    """A number as the paper prints it: an integral value bare (5, 45), any other with four
    decimals, infinity as ``∞``.

    >>> printed(5.0), printed(-154.31362), printed(float("inf"))
    ('5', '-154.3136', '∞')
    """
    x = float(x)
    if math.isinf(x):
        return number(x)
    return number(x, ".0f" if x == int(x) else ".4f")


def html(s: str) -> str:
    """Text for HTML: ``& < > "`` escaped, so it is safe in a text node and in a
    double-quoted attribute (the site writes no other kind) alike; TeX included, since the
    browser gives KaTeX the unescaped text. An apostrophe stays as it is, so the search index
    and the page's text read "Table I's", not an entity."""
    return _html.escape(s, quote=False).replace('"', "&quot;")


def markdown(s: str) -> str:
    """Text for a line of Markdown, taken literally (not ``[ ]``: ``\\[`` starts math)."""
    return re.sub(r"([\\`*_#|!<>])", r"\\\1", s)
