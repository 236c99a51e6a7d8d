"""The printable course pack: every lecture's rendered HTML on one page.

The hook keeps each lecture page's HTML (after Markdown, so computed blocks, figures and math
are in it) and, when the course-pack page is rendered, puts them into it in navigation order.
Each lecture becomes a ``<section id="STEM">`` and everything that refers to a place is
rewritten for the new page:

* ``id``, ``for`` and radio ``name`` values get the prefix ``STEM--`` (two lectures may both
  have ``#eq-1`` or a first content tab), and so do in-page links, ``url(#...)`` and the ids
  that ``aria-labelledby`` and ``aria-describedby`` list;
* a link to another lecture in the pack becomes a link into the pack (``#STEM--eq-18``);
* every other relative URL (figures, the explorer's data, other pages) is rebased from the
  lecture's URL to the pack's.
"""

from __future__ import annotations

import html
import posixpath
import re
from dataclasses import dataclass
from urllib.parse import urlsplit

from . import text

PLACEHOLDER = '<div class="fb-pack" id="fb-pack"></div>'
_ATTR = re.compile(
    r'(?P<pre>\s(?P<name>xlink:href|href|src|data-src|id|for|name|aria-labelledby'
    r'|aria-describedby)=")(?P<value>[^"]*)"')
_URL_REF = re.compile(r"url\(#(?P<id>[^)]+)\)")


@dataclass(frozen=True)
class Lecture:
    """One lecture as rendered: its site URL (``lectures/03-velocity/``), stem, title, HTML."""

    url: str
    stem: str
    title: str
    html: str


def stem_of(src_uri: str) -> str:
    """Section id of a lecture source: ``lectures/03-velocity.md`` -> ``03-velocity``,
    ``lectures/index.md`` -> ``lectures``."""
    path = posixpath.splitext(src_uri)[0]
    if posixpath.basename(path) == "index":
        path = posixpath.dirname(path) or "index"
    return path.split("/", 1)[-1].replace("/", "-") if "/" in path else path


def _site_path(base_url: str, url: str) -> str:
    """The site path that ``url`` (relative to the page at ``base_url``) names."""
    base = base_url if base_url.endswith("/") else posixpath.dirname(base_url) + "/"
    joined = posixpath.normpath(posixpath.join("/" + base, url))
    if url.endswith("/") and not joined.endswith("/"):
        joined += "/"
    return joined.lstrip("/")


def _relative(target: str, page_url: str) -> str:
    """``target`` (a site path) relative to the page at ``page_url``."""
    start = "/" + (page_url if page_url.endswith("/") else posixpath.dirname(page_url))
    rel = posixpath.relpath("/" + target, start) if target else posixpath.relpath("/", start)
    return rel + ("/" if target.endswith("/") or not target else "")


def rebase(lecture: Lecture, pack_url: str, in_pack: dict[str, str]) -> str:
    """The lecture's HTML rewritten for the pack page at ``pack_url``; ``in_pack`` maps the URL
    of every lecture in the pack to its stem."""
    prefix = f"{lecture.stem}--"
    ids = set(re.findall(r'\sid="([^"]+)"', lecture.html))

    def attr(m: re.Match[str]) -> str:
        name, value = m["name"], html.unescape(m["value"])
        if name in ("id", "for"):
            new = prefix + value
        elif name.startswith("aria-"):  # a list of ids (an SVG's title and desc)
            new = " ".join(prefix + v for v in value.split())
        elif name == "name":
            new = prefix + value if value.startswith("__") else value  # content-tab radios
        elif value.startswith("#"):
            new = "#" + prefix + value[1:] if len(value) > 1 else value
        elif urlsplit(value).scheme or value.startswith("//") or not value:
            new = value
        else:
            parts = urlsplit(value)
            target = _site_path(lecture.url, parts.path) if parts.path else lecture.url
            if target in in_pack:
                stem = in_pack[target]
                new = f"#{stem}--{parts.fragment}" if parts.fragment else f"#{stem}"
            else:
                new = _relative(target, pack_url) + (f"?{parts.query}" if parts.query else "")
                new += f"#{parts.fragment}" if parts.fragment else ""
        return f'{m["pre"]}{text.html(new)}"'

    out = _ATTR.sub(attr, lecture.html)
    return _URL_REF.sub(
        lambda m: f"url(#{prefix}{m['id']})" if m["id"] in ids else m.group(0), out)


def assemble(lectures: list[Lecture], pack_url: str) -> str:
    """The pack's HTML: a contents list, then each lecture in its own section."""
    in_pack = {lec.url: lec.stem for lec in lectures}
    items = "".join(f'<li><a href="#{lec.stem}">{text.html(lec.title)}</a></li>'
                    for lec in lectures)
    parts = [f'<nav class="fb-pack-contents"><ol>{items}</ol></nav>']
    for lec in lectures:
        parts.append(f'<section class="fb-pack-lecture" id="{lec.stem}">'
                     f"{rebase(lec, pack_url, in_pack)}</section>")
    return '<div class="fb-pack" id="fb-pack">' + "\n".join(parts) + "</div>"
