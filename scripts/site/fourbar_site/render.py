"""HTML/Markdown for computed blocks. Pure functions of their inputs (deterministic output).

Math is written with the ``\\( \\)`` and ``\\[ \\]`` delimiters that pymdownx.arithmatex
(generic mode) emits, so the vendored KaTeX auto-render typesets computed blocks and prose alike.
"""

from __future__ import annotations

import math
import re

from . import text
from .errors import SiteError
from .tables import Cell, Table, _parse_number, _wrap180, decimals

_tex = text.html  # TeX in an HTML text node


TAG = re.compile(r"\s*\\tag\{(?P<n>[^}]*)\}\s*$")


def equation_html(eq: str, tex: str) -> str:
    """A display equation with the anchor ``eq-<eq>``, numbered ``(eq)`` if ``eq`` is a number.

    The TeX may end with its own ``\\tag{eq}`` (``fourbar.symbolic.latex`` writes one); any
    other ``\\tag`` or a ``\\label`` is an error. Unnumbered blocks (``eq coef``) get no tag.
    """
    body = tex.strip()
    m = TAG.search(body)
    if m:
        if m["n"] != eq:
            raise SiteError(f"equation {eq}: its TeX carries \\tag{{{m['n']}}}")
        body = body[: m.start()]
    if "\\tag" in body or "\\label" in body:
        raise SiteError(f"equation {eq}: TeX must not carry another \\tag or a \\label")
    tag = f" \\tag{{{eq}}}" if eq.isdigit() else ""
    title = f"Link to equation ({eq})" if eq.isdigit() else f"Link to {eq}"
    return (
        f'<div class="arithmatex fb-eq" id="eq-{eq}">'
        f'<a class="fb-eq-link" href="#eq-{eq}" title="{title}"></a>'
        f"\\[{_tex(body)}{tag}\\]</div>"
    )


_fmt = text.decimals


def cell_text(cell: Cell) -> tuple[str, str | None]:
    """(computed text, printed text or None) at the printed precision, ready to compare."""
    if cell.kind == "tex":
        raise SiteError(f"cell {cell.key}: TeX cells have no numeric text")
    if cell.computed is None:
        raise SiteError(f"cell {cell.key}: nothing computed")
    x = float(cell.computed)
    if math.isnan(x):
        raise SiteError(f"cell {cell.key}: computed NaN")
    printed = cell.printed
    dec = 4 if printed is None or not any(c.isdigit() for c in printed) else decimals(printed)
    pval = None if printed is None else _parse_number(printed)
    if cell.kind == "angle":
        x = x % 360.0
        if pval is not None and pval < 0:
            x = _wrap180(x)
    computed = _fmt(x, dec)
    shown_printed = None if pval is None else _fmt(pval, dec)
    return computed, shown_printed


def _value_td(cell: Cell, note: int | None, table: int) -> str:
    unit = cell.unit
    if cell.kind == "tex":
        body = f"\\({_tex(str(cell.computed))}\\)"
    else:
        body = text.html(cell_text(cell)[0]) + (text.html(unit) if unit == "°" else "")
        if unit and unit != "°":
            body += f" {text.html(unit)}"
    if note is None:
        return f'<td class="fb-value">{body}</td>'
    ref = f"table-{table}-note-{note}"
    return (
        f'<td class="fb-value fb-differs">{body}<sup class="fb-note-ref">'
        f'<a href="#{ref}" title="The paper prints something else">{note}</a></sup></td>'
    )


def _differs(cell: Cell) -> bool:
    if cell.printed is None:
        return False
    if cell.kind == "tex":
        return cell.agrees is False
    computed, printed = cell_text(cell)
    return computed != printed


def _printed_note(cell: Cell) -> str:
    if cell.kind == "tex":
        return f"\\({_tex(cell.printed or '')}\\)"
    p = (cell.printed or "").strip()
    return text.html(p)


def table_html(table: Table) -> str:
    """The table in the paper's layout; cells where the paper prints something else are marked.

    Each marked cell gets a numbered note below the table quoting the printed text.
    """
    n = table.number
    roman = {1: "I", 2: "II", 3: "III", 4: "IV"}[n]
    lines = [f'<div class="fb-table" id="table-{n}">', "<table>"]
    lines.append(
        f'<caption><span class="fb-table-no">Table {roman}.</span> '
        f"{text.html(table.caption)}</caption>"
    )
    notes: list[str] = []
    width = max(len(r) for r in table.rows)
    head = "".join(
        '<th scope="col">Parameter</th>'
        + ('<th scope="col"></th>' if table.separator else "")
        + '<th scope="col">Value</th>'
        for _ in range(width)
    )
    lines.append(f"<thead><tr>{head}</tr></thead>")
    lines.append("<tbody>")
    for row in table.rows:
        tds = []
        for cell in row:
            note = None
            if _differs(cell):
                notes.append(
                    f'<li id="table-{n}-note-{len(notes) + 1}">\\({_tex(cell.label)}\\): '
                    f"the paper prints {_printed_note(cell)}</li>"
                )
                note = len(notes)
            tds.append(f'<th scope="row">\\({_tex(cell.label)}\\)</th>')
            if table.separator:
                tds.append(f'<td class="fb-sep">{text.html(table.separator)}</td>')
            tds.append(_value_td(cell, note, n))
        lines.append("<tr>" + "".join(tds) + "</tr>")
    lines.append("</tbody>")
    lines.append("</table>")
    if notes:
        lines.append('<ol class="fb-table-notes">' + "".join(notes) + "</ol>")
    else:
        lines.append('<p class="fb-table-notes">Every value agrees with the paper.</p>')
    lines.append("</div>")
    return "\n".join(lines)


def figure_html(name: str, src: str, alt: str, caption: str) -> str:
    """A figure with alt text and caption; ``src`` is relative to the page."""
    return (
        f'<figure class="fb-figure" id="{text.html(name)}">'
        # a tap or click opens the drawing at its full size (a phone shows it at half size)
        f'<a class="fb-figure-open" href="{text.html(src)}" title="Open the figure full size">'
        f'<img src="{text.html(src)}" alt="{text.html(alt)}"></a>'
        f"<figcaption>{text.html(caption)}</figcaption></figure>"
    )


def cli_markdown(helps: list[tuple[str, str]]) -> str:
    """Markdown for (command line, help text) pairs, one section each."""
    parts = []
    for i, (cmd, help_text) in enumerate(helps):
        level = "##" if i == 0 else "###"
        parts.append(f"{level} `{cmd}`\n\n````text\n{help_text.rstrip()}\n````\n")
    return "\n".join(parts)


def _verify_anchor(item_id: str) -> str:
    m = re.fullmatch(r"eq(\d+)", item_id)
    return f"eq-{m[1]}" if m else re.sub(r"[^A-Za-z0-9_-]", "-", item_id)


def _verify_title(item_id: str) -> str:
    m = re.fullmatch(r"eq(\d+)(?:\.(.+))?", item_id)
    if m:
        return f"Eq. ({m[1]})" + (f", item {m[2]}" if m[2] else "")
    m = re.fullmatch(r"table(\d)\.(.+)", item_id)
    if m:
        roman = {"1": "I", "2": "II", "3": "III", "4": "IV"}[m[1]]
        return f"Table {roman}, {m[2]}"
    return item_id


#: A TeX control word (``\\ddot``, ``\\frac``): a string carrying one is a formula, not prose.
TEX_COMMAND = re.compile(r"\\[A-Za-z]+")


def _verify_value(item: dict, key: str) -> str:
    """One side of an erratum: display math for an equation and for any other TeX (a claim's
    printed formula, say, whatever the other side is), else a paragraph of text."""
    value = item.get(key)
    if isinstance(value, str) and (item.get("kind") == "equation" or TEX_COMMAND.search(value)):
        tex = TAG.sub("", value.strip())
        return f'<div class="arithmatex">\\[{_tex(tex)}\\]</div>'
    if isinstance(value, float):
        return f"<p>{text.html(_fmt(value, 4) if math.isfinite(value) else _fmt(value, 0))}</p>"
    return f"<p>{text.html(str(value))}</p>"


#: The report's verdicts in the order the page shows them: (verdict, heading, what it means).
VERDICTS = (
    ("erratum", "Errata",
     "The paper's printed formula or number is wrong: printed beside the correct form."),
    ("transcription", "Damaged in the source text",
     "The source text we have (a text conversion of the paper) is damaged here; the formula "
     "repaired as the damage pattern says is right. Check the published PDF."),
    ("quoted", "Quoted claims",
     "The paper quotes another author's claim and says itself that it does not hold in "
     "general; we derive what it does equal."),
    ("verified", "Verified", "Printed as derived and as computed."),
)


def _verdict(item: dict) -> str:
    return str(item.get("verdict") or item.get("status"))


def _verify_heading(item: dict) -> str:
    return str(item.get("label") or _verify_title(item["id"]))


def verify_markdown(report: list[dict]) -> str:
    """The verification report: a section per verdict (errata, source-text damage, quoted
    claims: printed beside correct), then a table of everything verified. Anchors: ``eq-N``
    for equation N (also before the first part of an equation reported in parts, such as
    Eq. (29)'s lines), else the item id."""
    known = {v for v, _, _ in VERDICTS}
    other = [it for it in report if _verdict(it) not in known]
    if other:
        raise SiteError(f"verification items with an unknown verdict: {other[0].get('id')}")
    groups = {v: [it for it in report if _verdict(it) == v] for v, _, _ in VERDICTS}
    whole = {it["id"] for it in report}
    emitted: set[str] = set()

    def whole_anchor(item_id: str) -> str:
        m = re.fullmatch(r"eq(\d+)\..+", item_id)
        if not m or f"eq{m[1]}" in whole or m[1] in emitted:
            return ""
        emitted.add(m[1])
        return f'<span id="eq-{m[1]}"></span>'

    counts = ", ".join(f"{len(groups[v])} {head.lower()}" for v, head, _ in VERDICTS)
    out = [f"{len(report)} items checked: {counts}.", ""]
    for verdict, heading, meaning in VERDICTS[:-1]:
        out += [f"## {heading}", "", meaning, ""]
        for it in groups[verdict]:
            anchor = _verify_anchor(it["id"])
            out.append(f"### {text.markdown(_verify_heading(it))} {{#{anchor}}}")
            out.append("")
            out.append(
                f'<div class="fb-erratum">{whole_anchor(it["id"])}<div class="fb-printed">'
                f"<p><strong>Printed</strong></p>{_verify_value(it, 'printed')}</div>"
                '<div class="fb-correct"><p><strong>Correct</strong></p>'
                f"{_verify_value(it, 'correct')}</div>"
                f'<p class="fb-evidence">{text.html(str(it.get("evidence", "")))}</p></div>'
            )
            out.append("")
    verdict, heading, meaning = VERDICTS[-1]
    out += [f"## {heading}", "", meaning, ""]
    rows = "".join(
        f'<tr id="{_verify_anchor(it["id"])}"><td>{whole_anchor(it["id"])}'
        f"{text.html(_verify_heading(it))}</td>"
        f'<td>{text.html(str(it.get("evidence", "")))}</td></tr>'
        for it in groups[verdict]
    )
    out.append(f'<div class="fb-verified"><table><thead><tr><th>Item</th><th>Evidence</th></tr>'
               f"</thead><tbody>{rows}</tbody></table></div>")
    return "\n".join(out) + "\n"


def explorer_html(src: str, links: tuple[float, ...], theta1: float | None, mode: str,
                  coupler: tuple[float, float] | None = None) -> str:
    """The explorer's mount point (``docs/assets/explorer/explorer.js`` fills it in); ``src``
    is the URL of its JSON data relative to the page; ``coupler`` a coupler point (u, v) it
    shows with its curve. A print-only line replaces it on paper."""
    lengths = ", ".join(f"{a:g}" for a in links)
    attrs = f' data-theta1="{theta1:g}"' if theta1 is not None else ""
    if coupler is not None:
        attrs += f' data-coupler="{coupler[0]:g},{coupler[1]:g}"'
    return (
        f'<div class="fb-explorer">'
        f'<div class="fourbar-explorer" data-src="{text.html(src)}"{attrs} '
        f'data-mode="{text.html(mode)}" data-a="{",".join(f"{a:g}" for a in links)}" '
        f'role="region" aria-label="Linkage explorer for a = {lengths}">'
        "<noscript><p>The linkage explorer needs JavaScript.</p></noscript></div>"
        f'<p class="fb-print-only">An interactive explorer of the linkage a = ({lengths}) is on '
        "this page of the web edition.</p></div>"
    )


_SVG_ID = re.compile(r'\bid="([^"]+)"')
_METADATA = re.compile(r"\s*<metadata>.*?</metadata>", re.DOTALL)


def scope_svg(svg: str, prefix: str) -> str:
    """An SVG made safe to inline in a page: its ids (and references to them) get ``prefix``
    so that two figures on one page cannot clash, and its ``<metadata>`` (which names the
    drawing program's web site) is dropped."""
    svg = _METADATA.sub("", svg)
    for name in sorted(set(_SVG_ID.findall(svg)), key=len, reverse=True):
        new = f"{prefix}-{name}"
        svg = svg.replace(f'id="{name}"', f'id="{new}"').replace(f"url(#{name})", f"url(#{new})")
        svg = svg.replace(f'href="#{name}"', f'href="#{new}"')
        for aria in ("aria-labelledby", "aria-describedby"):  # the title's and desc's ids
            svg = svg.replace(f'{aria}="{name}"', f'{aria}="{new}"')
    return svg


_INLINE_SVG = re.compile(r"<svg\b.*?</svg>", re.DOTALL)


def exercise_markdown(name: str, student: str, answers: list[tuple[str, str]],
                      solution: str | None) -> str:
    """An exercise: the student text with each final answer behind a click, plus (instructor
    edition, ``solution`` given) the worked solution in a ``fb-solution`` block."""
    body = _INLINE_SVG.sub(lambda m: scope_svg(m.group(0), f"ex-{name}"), student)
    out = [f'<div class="fb-exercise" markdown="1" id="exercise-{text.html(name)}">', "",
           body, ""]
    out.append('??? success "Answers"')
    out.append("")
    for i, (_prompt, value) in enumerate(answers, 1):
        out.append(f"    {i}. {_md_escape(value)}")
    out.append("")
    if solution is not None:
        out += ['<div class="fb-solution" markdown="1">', "",
                _INLINE_SVG.sub(lambda m: scope_svg(m.group(0), f"ex-{name}-s"), solution),
                "", "</div>", ""]
    out.append("</div>")
    return "\n".join(out)


_md_escape = text.markdown
