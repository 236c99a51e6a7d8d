"""The directive syntax lecture writers use to ask for computed content.

A directive is an HTML comment whose text starts with ``fourbar:``::

    <!-- fourbar:eq 18 -->                     numbered equation (18) with anchor #eq-18
    <!-- fourbar:eq coef -->                   an unnumbered block of fourbar.symbolic (#eq-coef)
    <!-- fourbar:table 1 -->                   Table I in the paper's layout (anchor #table-1)
    <!-- fourbar:figure fig2 -->               a figure with alt text and caption (#fig2)
    <!-- fourbar:value analyze(Linkage(5, 6, 8, 2), 45).ratios[4, 1] fmt=.4f -->
    <!-- fourbar:cli -->                       the CLI reference (every subcommand's --help)
    <!-- fourbar:verify -->                    the verification and errata report
    <!-- fourbar:explorer 5 6 8 2 theta1=45 -->   the interactive linkage explorer (data: JSON)
    <!-- fourbar:exercise velocity -->         a problem set's exercise (answers hidden; worked
                                               solution in the instructor edition only)
    <!-- fourbar:coursepack -->                every lecture on one page (docs/print.md only)
    <!-- fourbar:instructor -->                start of a region kept in the instructor edition
    <!-- fourbar:end -->                       only (``<!-- fourbar:end instructor -->`` too)

Each kind's argument syntax and renderer live in one table, ``registry.KINDS``; this module
finds directives in a page, checks them with that table, and expands them.

HTML comments cannot collide with LaTeX braces or with Jinja, and a page that is read without
the hook shows nothing where a block goes (rather than half-rendered markup).

Rules (all checked; a violation stops the build with ``page:line: message``):

* ``eq``, ``table``, ``figure``, ``cli``, ``verify``, ``explorer``, ``exercise`` and
  ``coursepack`` are *block* directives: alone on their line
  (indentation is kept, so they work inside admonitions and content tabs).
* ``value`` is *inline*: it may sit anywhere in a line, also inside ``$...$`` math; it is
  replaced by plain text (the formatted number).
* ``instructor`` and ``end`` delimit an *instructor region* (both alone on their line): the
  public edition drops it with everything in it (its directives are never evaluated), the
  instructor edition keeps its content inside ``<div class="fb-solution fb-worked">``. An
  unmatched start or end and a region inside a region are errors.
* A directive is one line. Unknown kinds, bad arguments, ``<!-- fourbar`` without the colon and
  a computation that raises are errors, never silently rendered.
* Directives inside fenced code blocks and inline code spans are left alone (so the syntax
  can be documented).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from . import registry
from .errors import SiteError

#: Every directive kind and whether it is a block (True) or inline (False) directive (derived
#: from the one registry, ``registry.KINDS``, where each kind's parser and renderer live).
KINDS: dict[str, bool] = {name: k.block for name, k in registry.KINDS.items()}
#: The two directives that delimit an instructor region (not rendered by ``render``).
REGION = ("instructor", "end")
#: What an instructor region's start becomes in the instructor edition (and its end: ``</div>``).
WORKED_OPEN = '<div class="fb-solution fb-worked" markdown="1">'
#: The same inside an indented block (an exercise's admonition: every region today). There
#: ``md_in_html`` never sees the tag (Python-Markdown passes indented HTML through as inline
#: raw HTML, and the admonition parses the content as Markdown anyway), so a ``markdown``
#: attribute would reach the page, where it is invalid HTML.
WORKED_OPEN_NESTED = '<div class="fb-solution fb-worked">'

DIRECTIVE = re.compile(r"<!--\s*fourbar:(?P<kind>[A-Za-z0-9_-]*)(?P<args>.*?)-->")
LOOSE = re.compile(r"<!--\s*fourbar\b")
FENCE = re.compile(r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|~{3,})")
CODE_SPAN = re.compile(r"(?<!`)(`+)(?!`).+?(?<!`)\1(?!`)")
#: Each kind's argument pattern (``value`` takes an expression, not a pattern).
ARGS = {name: k.pattern for name, k in registry.KINDS.items() if k.pattern is not None}
ROMAN = registry.ROMAN
ExplorerArgs = registry.ExplorerArgs
explorer_args = registry.explorer_args
exercise_args = registry.exercise_args


@dataclass(frozen=True)
class Directive:
    """One parsed directive: its kind, its argument string and where it was written."""

    kind: str
    args: str
    page: str
    line: int

    def where(self) -> str:
        return f"{self.page}:{self.line}"

    def key(self) -> str:
        """Normalised text identifying what is computed (the cache key's variable part).

        A value's names are page-scoped (``fourbar.content.book``), so its key names the page
        stem (with its folder): the same expression on two pages may mean two numbers."""
        if self.kind == "value":
            return f"{self.kind} page={self.page.removesuffix('.md')} {self.args}"
        return f"{self.kind} {self.args}"


def _code_mask(lines: list[str]) -> list[bool]:
    """True for each line that is inside (or delimits) a fenced code block."""
    mask: list[bool] = []
    open_fence: tuple[int, str] | None = None
    for line in lines:
        m = FENCE.match(line)
        if open_fence is None:
            if m:
                open_fence = (len(m["indent"]), m["fence"])
                mask.append(True)
                continue
            mask.append(False)
        else:
            mask.append(True)
            ind, fence = open_fence
            if (
                m
                and m["fence"][0] == fence[0]
                and len(m["fence"]) >= len(fence)
                and not line[m.end():].strip()
            ):
                open_fence = None
    return mask


def _check_args(kind: str, args: str, where: str) -> str:
    return registry.parse(kind, args, where)


def iter_directives(text: str, page: str) -> Iterator[tuple[int, re.Match[str], Directive]]:
    """Yield (line index, match, directive) for every directive outside code fences."""
    lines = text.split("\n")
    for i, (line, in_code) in enumerate(zip(lines, _code_mask(lines), strict=True)):
        if in_code or "fourbar" not in line:
            continue
        spans = [c.span() for c in CODE_SPAN.finditer(line)]
        found = False
        for m in DIRECTIVE.finditer(line):
            found = True
            if any(a <= m.start() < b for a, b in spans):
                continue
            where = f"{page}:{i + 1}"
            kind = m["kind"]
            args = _check_args(kind, m["args"].strip(), where)
            d = Directive(kind, args, page, i + 1)
            if KINDS[kind] and line.strip() != m.group(0).strip():
                raise SiteError(f"{where}: fourbar:{kind} must be alone on its line")
            yield i, m, d
        loose = [x for x in LOOSE.finditer(line) if not any(a <= x.start() < b for a, b in spans)]
        if not found and loose:
            raise SiteError(
                f"{page}:{i + 1}: malformed fourbar directive (expected "
                "'<!-- fourbar:KIND ARGS -->' on one line)"
            )


def regions(found: list[tuple[int, re.Match[str], Directive]], page: str
            ) -> list[tuple[int, int]]:
    """(start, end) line indices of every instructor region among the directives ``found``
    (as ``iter_directives`` yields them), checked: no unmatched start or end, no nesting."""
    spans: list[tuple[int, int]] = []
    start: Directive | None = None
    start_i = -1
    for i, _, d in found:
        if d.kind == "instructor":
            if start is not None:
                raise SiteError(f"{d.where()}: fourbar:instructor inside the instructor region "
                                f"opened at line {start.line} (regions do not nest)")
            start, start_i = d, i
        elif d.kind == "end":
            if start is None:
                raise SiteError(f"{d.where()}: fourbar:end without a fourbar:instructor before it")
            spans.append((start_i, i))
            start = None
    if start is not None:
        raise SiteError(f"{start.where()}: fourbar:instructor is never closed "
                        "(expected '<!-- fourbar:end -->' on a line of its own)")
    return spans


def edition_directives(text: str, page: str, instructor: bool) -> list[Directive]:
    """The directives an edition renders: region markers left out, and (public edition)
    everything inside an instructor region too. Regions are checked as in ``expand``."""
    found = list(iter_directives(text, page))
    spans = regions(found, page)
    dropped = set() if instructor else {i for a, b in spans for i in range(a, b + 1)}
    return [d for i, _, d in found if d.kind not in REGION and i not in dropped]


def expand(text: str, page: str, render: Callable[[Directive], str],
           instructor: bool = False) -> str:
    """Replace every directive of ``text`` by ``render(directive)``.

    Instructor regions first: the public edition (``instructor`` false) drops each region with
    everything in it, unevaluated; the instructor edition keeps the content between
    ``WORKED_OPEN`` (``WORKED_OPEN_NESTED`` when indented) and ``</div>`` (indented like the
    markers, blank lines around).

    Block output is indented like the directive and surrounded by blank lines; inline output
    replaces the comment in place. Errors from ``render`` are re-raised with the location.
    """
    lines = text.split("\n")
    out: list[str | None] = list(lines)
    found = list(iter_directives(text, page))
    spans = regions(found, page)
    dropped = set() if instructor else {i for a, b in spans for i in range(a, b + 1)}
    by_line: dict[int, list[tuple[re.Match[str], Directive]]] = {}
    for i, m, d in found:
        if i not in dropped:
            by_line.setdefault(i, []).append((m, d))
    for i in dropped:
        out[i] = None
    for i, items in by_line.items():
        line = lines[i]
        indent = line[: len(line) - len(line.lstrip())]
        if items[0][1].kind in REGION:
            tag = (WORKED_OPEN_NESTED if indent else WORKED_OPEN) \
                if items[0][1].kind == "instructor" else "</div>"
            out[i] = f"\n{indent}{tag}\n"
            continue
        if KINDS[items[0][1].kind]:
            m, d = items[0]
            body = _call(render, d)
            block = [indent + b if b else b for b in body.split("\n")]
            out[i] = "\n".join(["", *block, ""])
            continue
        pieces, pos = [], 0
        for m, d in items:
            pieces.append(line[pos : m.start()])
            pieces.append(_call(render, d))
            pos = m.end()
        pieces.append(line[pos:])
        out[i] = "".join(pieces)
    return "\n".join(x for x in out if x is not None)


def _call(render: Callable[[Directive], str], d: Directive) -> str:
    try:
        return render(d)
    except SiteError as exc:
        msg = str(exc)
        raise SiteError(msg if msg.startswith(d.page) else f"{d.where()}: {msg}") from exc
    except Exception as exc:  # a failing computation must stop the build, with its location
        raise SiteError(
            f"{d.where()}: fourbar:{d.kind} {d.args!r} failed: {type(exc).__name__}: {exc}"
        ) from exc
