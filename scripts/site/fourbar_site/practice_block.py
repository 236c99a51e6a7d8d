"""The ``<!-- fourbar:practice SET -->`` directive: a lecture's practice set in the page.

The block is static HTML (the variant box, one labelled answer box per question with its
tolerance, the feedback lines, the worked-solution toggle); ``docs/assets/practice/practice.js``
draws the variant and checks the answers in the page with the explorer's kernel. The sets are
defined once in `fourbar.content.practice`, which also writes their constants to
``docs/assets/practice/practice-sets.js``; a stale copy stops the build here.
"""

from __future__ import annotations

import posixpath
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from . import text
from .errors import SiteError

if TYPE_CHECKING:
    from .directives import Directive

PATTERN = re.compile(r"^(?P<set>[a-z][a-z0-9-]*)$")
SCRIPTS = ("assets/explorer/fourbar-kernel.js", "assets/practice/practice-sets.js",
           "assets/practice/practice.js")
STYLE = "assets/practice/practice.css"


def anchor(args: str) -> str:
    """The anchor the block claims on its page."""
    return f"practice-{args}"


def _prefix(page: str) -> str:
    """From the page's URL (directory URLs) back to the site's root: ``../../``."""
    stem = page[:-3] if page.endswith(".md") else page
    url = posixpath.dirname(stem) + "/" if posixpath.basename(stem) == "index" else stem + "/"
    return "../" * url.strip("/").count("/") + ("../" if url.strip("/") else "")


def html_block(name: str, page: str) -> str:
    """The practice block of set ``name`` on page ``page`` (its source path)."""
    from fourbar.content import practice

    ps = practice.BY_NAME.get(name)
    if ps is None:
        raise SiteError(f"fourbar:practice: no set {name!r} (sets: "
                        f"{', '.join(practice.BY_NAME)})")
    pre = _prefix(page)
    h = text.html
    uid = f"fbp-{name}"
    rows = []
    for q in ps.questions:
        qid = f"{uid}-{q.name}"
        rule = f'<span class="fbp-rule">({h(q.rule())})</span>'
        label = f'<label for="{qid}">{h(q.label)} {rule}</label>'
        if q.kind == "choice":
            opts = "".join(f'<option value="{h(k)}">{h(k)}</option>' for k in practice.DRAWABLE)
            box = (f'<select class="fbp-answer" id="{qid}" data-q="{h(q.name)}" '
                   f'aria-describedby="{qid}-fb"><option value="">Choose a class</option>'
                   f"{opts}</select>")
        else:
            box = (f'<input class="fbp-answer" id="{qid}" data-q="{h(q.name)}" type="text" '
                   f'autocomplete="off" spellcheck="false" aria-describedby="{qid}-fb">')
        rows.append(f'<div class="fbp-q">{label}{box}<p class="fbp-feedback" id="{qid}-fb" '
                    f'data-feedback="{h(q.name)}" aria-live="polite"></p></div>')
    scripts = "".join(f'<script src="{pre}{s}" defer></script>' for s in SCRIPTS)
    return "".join([
        f'<div class="fbp" id="practice-{h(name)}" data-set="{h(name)}" role="region" '
        f'aria-labelledby="{uid}-title" hidden>',
        f'<link rel="stylesheet" href="{pre}{STYLE}">',
        f'<p class="fbp-title" id="{uid}-title"><strong>Practice: {h(ps.title)}</strong></p>',
        f"<p>{h(ps.intro)} Each variant is drawn and checked in this page by the same kernel "
        "as the explorer (so it agrees with <code>fourbar analyze</code>); share a variant by "
        "its number. Angles are in degrees, rates in rad/s.</p>",
        '<form class="fbp-load-form">',
        f'<label for="{uid}-variant">Variant number</label> ',
        f'<input class="fbp-variant" id="{uid}-variant" type="text" inputmode="numeric" '
        'value="1" size="7" autocomplete="off"> ',
        '<button type="submit" class="fbp-button">Show this variant</button> ',
        '<button type="button" class="fbp-new fbp-button">New problem</button></form>',
        '<p class="fbp-given" aria-live="polite"></p>',
        '<form class="fbp-form">', *rows,
        '<button type="submit" class="fbp-button fbp-primary">Check answers</button>'
        "</form>",
        '<p class="fbp-status" role="status"></p>',
        '<button type="button" class="fbp-show fbp-button" aria-expanded="false">'
        "Show the worked solution</button>",
        '<div class="fbp-solution" hidden></div>',
        "</div>",
        f'<noscript><p>The practice set "{h(ps.title)}" needs JavaScript.</p></noscript>',
        f'<p class="fb-print-only">Practice set "{h(ps.title)}": fresh variants with instant '
        "checking are on this page of the web edition.</p>",
        scripts,
    ])


def place(d: Directive, ctx: Any) -> str:
    """The block (the generated constants checked first: a stale copy stops the build)."""
    from fourbar.content import practice

    root = ctx.state.get("root")
    if root is not None:
        reason = practice.check(Path(root))
        if reason:
            raise SiteError(reason)
    return html_block(d.args, ctx.page)
