"""An SVG's accessible name and description, written into the file itself.

Plain string work (no plotting library), shared by the book's figures
(`fourbar.content.style.svg_text`) and the problem sets' sketches
(`fourbar.assign.figure`): the root gets ``role="img"``, its first children are a
``<title>`` (the name) and a ``<desc>`` (the description, carrying the figure's numbers), and
``aria-labelledby`` / ``aria-describedby`` point at them, as the SVG Accessibility API
Mappings define the name and description of a graphic (and screen readers read them whether
the SVG is inline or opened by itself).
"""

from __future__ import annotations

import html
import re

__all__ = ["label_svg"]

_ROOT = re.compile(r"(<svg\b[^>]*?)\s*>")
_OLD = re.compile(r'\s(?:role|aria-label|aria-labelledby|aria-describedby)="[^"]*"')


def label_svg(svg: str, svg_id: str, title: str, desc: str) -> str:
    """The SVG whose root has (or gets) id ``svg_id``, with ``role="img"``, a first-child
    ``<title>`` and ``<desc>`` (ids ``svg_id-title`` and ``svg_id-desc``) and the ARIA
    attributes pointing at them (the SVG Accessibility API Mappings' name and description)."""
    t, d = html.escape(title, quote=False), html.escape(desc, quote=False)
    attrs = (f'role="img" aria-labelledby="{svg_id}-title" aria-describedby="{svg_id}-desc"')

    def root(m: re.Match[str]) -> str:
        tag = m.group(1)
        tag = _OLD.sub("", tag)
        if f'id="{svg_id}"' not in tag:
            tag = tag.replace("<svg ", f'<svg id="{svg_id}" ', 1)
        tag = tag.replace(f'id="{svg_id}"', f'id="{svg_id}" {attrs}', 1)
        return (f'{tag}>\n <title id="{svg_id}-title">{t}</title>\n'
                f' <desc id="{svg_id}-desc">{d}</desc>')

    return _ROOT.sub(root, svg, count=1)
