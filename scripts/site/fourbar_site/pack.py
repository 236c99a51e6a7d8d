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

The pack is the book on paper (``scripts/book_pdf.py`` prints it), so it also has

* appendices after the lectures (``APPENDICES``: notation, verification and errata,
  bibliography), each a ``<section class="fb-pack-appendix">``;
* every folded answer (and, in the instructor edition, worked solution) taken out of the body
  into a last appendix, "Answers", each with a link back to its exercise; the exercise keeps a
  link to its answer. Other folded blocks ("Checking the source") are printed open.
"""

from __future__ import annotations

import html
import posixpath
import re
from dataclasses import dataclass
from urllib.parse import urlsplit

from . import text

PLACEHOLDER = '<div class="fb-pack" id="fb-pack"></div>'
#: Pages printed after the lectures, in this order (source paths).
APPENDICES = ("notation.md", "reference/verification.md", "bibliography.md")
#: Summaries of the folded blocks that go to the answers appendix.
ANSWER_SUMMARIES = ("Answer", "Answers", "Worked solution")
ANSWERS_ID = "answers"
_DETAILS = re.compile(r"<(/?)details\b[^>]*>")
_SUMMARY = re.compile(r"\A\s*<summary>(?P<text>.*?)</summary>", re.DOTALL)
_TITLE = re.compile(
    r'<p class="admonition-title">(?P<a>.*?)</p>|<h(?P<l>[1-6])\b[^>]*>(?P<h>.*?)</h(?P=l)>',
    re.DOTALL)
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
    # two lectures may embed the same explorer: on one page their regions need distinct names
    out = out.replace('aria-label="Linkage explorer for',
                      f'aria-label="{text.html(lecture.title)}: linkage explorer for')
    return _URL_REF.sub(
        lambda m: f"url(#{prefix}{m['id']})" if m["id"] in ids else m.group(0), out)


def is_appendix(src_uri: str) -> bool:
    """Whether the page at ``src_uri`` is printed as an appendix of the pack."""
    return src_uri in APPENDICES


@dataclass(frozen=True)
class Answer:
    """A folded answer taken out of the body: its appendix anchor, the anchor of the link left
    in the body, the exercise it answers and the answer's HTML (the folded block's content)."""

    id: str
    ref: str
    exercise: str
    html: str


def _plain(fragment: str) -> str:
    """Visible text of an HTML fragment (typeset math excluded: only its TeX is there yet)."""
    fragment = re.sub(r'<a class="headerlink".*?</a>', "", fragment, flags=re.DOTALL)
    return " ".join(html.unescape(re.sub(r"<[^>]+>", "", fragment)).split())


def _title_html(fragment: str) -> str:
    """An exercise title's HTML (its math kept) without ids and links, to sit inside a link."""
    fragment = re.sub(r'<a class="headerlink".*?</a>', "", fragment, flags=re.DOTALL)
    fragment = re.sub(r"</?a\b[^>]*>", "", fragment)
    return re.sub(r'\sid="[^"]*"', "", fragment).strip()


def _blocks(body: str) -> list[tuple[int, int]]:
    """Spans of the outermost ``<details>`` elements of ``body``."""
    spans, depth, start = [], 0, 0
    for m in _DETAILS.finditer(body):
        if not m[1]:
            depth += 1
            start = m.start() if depth == 1 else start
        elif depth:
            depth -= 1
            if depth == 0:
                spans.append((start, m.end()))
    return spans


def extract_answers(body: str, stem: str, first: int = 1) -> tuple[str, list[Answer]]:
    """``body`` with every folded answer replaced by a link to the answers appendix, and the
    answers (numbered from ``first``). Other folded blocks are opened (paper cannot unfold)."""
    out, answers, pos = [], [], 0
    for start, end in _blocks(body):
        block = body[start:end]
        inner = block[block.index(">") + 1:block.rindex("</details>")]
        summary = _SUMMARY.match(inner)
        title = _plain(summary["text"]) if summary else ""
        out.append(body[pos:start])
        pos = end
        if title not in ANSWER_SUMMARIES:
            out.append(block.replace("<details", "<details open", 1)
                       if " open" not in block[:block.index(">")] else block)
            continue
        n = first + len(answers)
        heads = list(_TITLE.finditer(body, 0, start))
        exercise = _title_html(heads[-1]["a"] or heads[-1]["h"]) if heads else f"Exercise {n}"
        ref = f"{stem}--answer-{n}-ref"
        content = inner[summary.end():] if summary else inner
        answers.append(Answer(f"{ANSWERS_ID}-{n}", ref, exercise, content))
        out.append(f'<p class="fb-answer-ref" id="{ref}">{text.html(title)}: '
                   f'<a href="#{ANSWERS_ID}-{n}">Answers, {n}</a></p>')
    out.append(body[pos:])
    return "".join(out), answers


def answers_appendix(groups: list[tuple[Lecture, list[Answer]]]) -> str:
    """The last appendix: every answer under its lecture's title, each linking back."""
    parts = [f'<section class="fb-pack-appendix fb-pack-answers" id="{ANSWERS_ID}">',
             f'<h1 id="{ANSWERS_ID}-title">Answers</h1>',
             "<p>The answers of every exercise, in the order of the lectures. Each number links "
             "back to its exercise.</p>"]
    for lec, answers in groups:
        if not answers:
            continue
        parts.append(f'<h2 id="{ANSWERS_ID}-{lec.stem}">{text.html(lec.title)}</h2>')
        for a in answers:
            parts.append(
                f'<div class="fb-answer" id="{a.id}"><p class="fb-answer-title">'
                f'<a href="#{a.ref}">{a.id.rsplit("-", 1)[1]}. {a.exercise}</a></p>'
                f"{a.html}</div>")
    parts.append("</section>")
    return "\n".join(parts)


def assemble(lectures: list[Lecture], pack_url: str,
             appendices: list[Lecture] | None = None) -> str:
    """The pack's HTML: a contents list, each lecture in its own section, then the appendices
    and the answers appendix."""
    appendices = appendices or []
    in_pack = {lec.url: lec.stem for lec in [*lectures, *appendices]}
    groups: list[tuple[Lecture, list[Answer]]] = []
    bodies: list[str] = []
    for lec in [*lectures, *appendices]:
        body, answers = extract_answers(rebase(lec, pack_url, in_pack), lec.stem,
                                        1 + sum(len(g[1]) for g in groups))
        groups.append((lec, answers))
        bodies.append(body)
    items = [(lec.stem, lec.title) for lec in lectures]
    extra = [(lec.stem, lec.title) for lec in appendices]
    if any(g[1] for g in groups):
        extra.append((ANSWERS_ID, "Answers"))
    toc = "".join(f'<li><a href="#{stem}">{text.html(title)}</a></li>' for stem, title in items)
    if extra:
        toc += '<li class="fb-pack-appendices">Appendices<ul>' + "".join(
            f'<li><a href="#{stem}">{text.html(title)}</a></li>' for stem, title in extra
        ) + "</ul></li>"
    parts = [f'<nav class="fb-pack-contents" aria-label="Contents"><ul>{toc}</ul></nav>']
    for i, lec in enumerate([*lectures, *appendices]):
        kind = "fb-pack-lecture" if i < len(lectures) else "fb-pack-appendix"
        parts.append(f'<section class="{kind}" id="{lec.stem}">{bodies[i]}</section>')
    if any(g[1] for g in groups):
        parts.append(answers_appendix(groups))
    return '<div class="fb-pack" id="fb-pack">' + "\n".join(parts) + "</div>"
