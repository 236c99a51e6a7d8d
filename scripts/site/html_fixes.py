r"""Small, exact rewrites of the built HTML that make it valid (Nu Html Checker) and accessible
(axe-core) where the theme's templates or KaTeX's output are the cause.

Each rewrite leaves what a browser renders unchanged:

* Material's checkbox toggles carry ``autocomplete="off"``, allowed only on text-like inputs:
  dropped from checkboxes.
* Material's navigation labels carry ``tabindex=""`` (not an integer): dropped.
* KaTeX's MathML gives a tagged equation's cells ``width="50%"`` (not an attribute of ``mtd``
  in HTML's MathML): dropped. Its HTML writes ``height:-0.2486em`` on some boxes: a negative
  height is invalid CSS that every browser ignores; dropped.
* KaTeX writes ``\overset`` under a subscript (``\dddot\theta_4``) as
  ``<mi><mover><mo><mi>θ</mi></mo>...</mover></mi>`` (an ``mi`` may hold only text): written
  ``<mover><mi>θ</mi>...</mover>``, the same formula.
* KaTeX writes an operator name in a subscript (``\ddot\theta_{4_\max}``) as two script
  children, ``<msub><mn>4</mn><mi>max</mi><mo>&#x2061;</mo></msub>`` (an ``msub`` takes
  exactly two): the name and its function-application operator are grouped in an ``mrow``.
* The explorer's ``<div aria-label>`` gets ``role="group"`` (an ``aria-label`` needs a role).
* Material's table-of-contents title is a ``<label for="__toc">`` even on a page without the
  ``__toc`` toggle: the dangling ``for`` is dropped there.
* Inside an inline ``<svg>`` an id must be an XML name, which cannot start with a digit (the
  course pack prefixes ids with a lecture's slug, ``03-velocity--``): such ids, and the
  ``url(#..)``, ``href="#.."`` and ``aria-labelledby``/``aria-describedby`` references to them
  within the same drawing, get ``fb-``.
* A table header cell with no content becomes a data cell (an empty ``th`` names nothing).
* Material names a navigation section's ``<nav>`` by the label that opens it, which holds only
  an icon when the section has an index page (the text is in the link beside it): unnamed,
  the sections' landmarks cannot be told apart (axe: landmark-unique). The ``<nav>`` is named
  by its own title label instead (the section's name, first child of the ``<nav>``).
* A table cell whose text starts with a hyphen-minus before a number (``-32.4571``) gets the
  minus sign U+2212, the sign the prose and the formulas print (one notation, issue 15).
"""

from __future__ import annotations

import re

_CHECKBOX_AUTOCOMPLETE = re.compile(r'(<input\b[^>]*type="checkbox"[^>]*?)\s+autocomplete="off"')
_EMPTY_TABINDEX = re.compile(r'(<label\b[^>]*?)\s+tabindex=""')
_MTD_WIDTH = re.compile(r'<mtd width="[^"]*">')
_NEG_HEIGHT = re.compile(r'(style="[^"]*?)height:-[0-9.]+em;?')
_MOVER_IN_MI = re.compile(r"<mi><mover><mo><mi>([^<]*)</mi></mo>(.*?)</mover></mi>", re.S)
_FN_IN_MSUB = re.compile("<msub>(<m[a-z]+>[^<]*</m[a-z]+>)(<mi>[^<]*</mi><mo>\u2061</mo>)</msub>")
_EXPLORER = re.compile(r'<div class="fourbar-explorer"(?![^>]*\srole=)')
_EMPTY_TH = re.compile(r"<th(\s[^>]*)?>(\s*)</th>")
_NAV_LABEL = re.compile(r'(<nav class="md-nav" data-md-level="\d+" aria-labelledby=")'
                        r'(__nav_[\d_]+?)_label("[^>]*>\s*<label class="md-nav__title" for="\2")>')


_TD_MINUS = re.compile(r"(<td\b[^>]*>\s*)-(?=[0-9.∞])")


_SVG = re.compile(r"<svg\b.*?</svg>", re.S)
_SVG_ID = re.compile(r'(\sid="|url\(#|href="#|aria-labelledby="|aria-describedby=")(?=\d)')


def _svg_ids(m: re.Match[str]) -> str:
    return _SVG_ID.sub(r"\1fb-", m.group(0))


def fix(html: str) -> str:
    """The page with the rewrites above applied (idempotent)."""
    html = _CHECKBOX_AUTOCOMPLETE.sub(r"\1", html)
    html = _EMPTY_TABINDEX.sub(r"\1", html)
    html = _MTD_WIDTH.sub("<mtd>", html)
    html = _NEG_HEIGHT.sub(r"\1", html)
    html = _MOVER_IN_MI.sub(r"<mover><mi>\1</mi>\2</mover>", html)
    html = _FN_IN_MSUB.sub(r"<msub>\1<mrow>\2</mrow></msub>", html)
    if 'id="__toc"' not in html:
        html = html.replace('<label class="md-nav__title" for="__toc">',
                            '<label class="md-nav__title">')
    html = _SVG.sub(_svg_ids, html)
    html = _NAV_LABEL.sub(r'\1\2_title\3 id="\2_title">', html)
    html = _EXPLORER.sub('<div class="fourbar-explorer" role="group"', html)
    html = _TD_MINUS.sub("\\1\u2212", html)
    return _EMPTY_TH.sub(lambda m: f"<td{m.group(1) or ''}>{m.group(2)}</td>", html)
