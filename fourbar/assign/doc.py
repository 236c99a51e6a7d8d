"""A tiny document model written out as both Markdown and standalone HTML, so a sheet and the
solution key say the same thing in both formats. Text given to it is plain (escaped here)."""

from __future__ import annotations

import html
import re

_MD_SPECIAL = str.maketrans({c: "\\" + c for c in "\\`*_[]#|!"} | {"<": "&lt;", ">": "&gt;"})

CSS = """\
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
max-width:46rem;margin:2rem auto;padding:0 1rem;line-height:1.5;color:#222}
h1{font-size:1.5rem}h2{font-size:1.2rem;margin-top:2rem;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.5rem 0}td,th{border:1px solid #ccc;padding:.2rem .6rem;
text-align:left}code,pre{font-family:ui-monospace,"DejaVu Sans Mono",monospace;font-size:.9em}
pre{background:#f6f6f6;padding:.6rem;overflow-x:auto}.figure svg{max-width:100%;height:auto}
@media print{body{margin:0;max-width:none}h2{break-after:avoid}.student{break-before:page}}
"""


_MD_NEEDS = re.compile(r"[\\`*_\[\]#|!<>]")


def md_text(s: str) -> str:
    """Escape text for Markdown (names may hold any character)."""
    return s.translate(_MD_SPECIAL) if _MD_NEEDS.search(s) else s


class Doc:
    """Blocks appended in order; `markdown` and `html` render them."""

    def __init__(self, title: str):
        self.title = title
        self.blocks: list[tuple] = []

    def h(self, level: int, text: str, cls: str = "") -> Doc:
        self.blocks.append(("h", level, text, cls))
        return self

    def p(self, text: str) -> Doc:
        self.blocks.append(("p", text))
        return self

    def ol(self, items: list[str]) -> Doc:
        self.blocks.append(("ol", items))
        return self

    def table(self, header: list[str], rows: list[list[str]]) -> Doc:
        self.blocks.append(("table", header, rows))
        return self

    def pre(self, text: str) -> Doc:
        self.blocks.append(("pre", text))
        return self

    def raw(self, markup: str) -> Doc:
        """Trusted markup (an SVG figure) passed to both formats unchanged."""
        self.blocks.append(("raw", markup))
        return self

    def markdown(self) -> str:
        out: list[str] = []
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                out.append("#" * b[1] + " " + md_text(b[2]))
            elif kind == "p":
                out.append(md_text(b[1]))
            elif kind == "ol":
                out.append("\n".join(f"{i}. {md_text(t)}" for i, t in enumerate(b[1], 1)))
            elif kind == "table":
                rows = [b[1], ["---"] * len(b[1]), *b[2]]
                out.append("\n".join(
                    "| " + " | ".join(c if r is rows[1] else md_text(c) for c in r) + " |"
                    for r in rows))
            elif kind == "pre":
                fence = "```"
                while fence in b[1]:
                    fence += "`"
                out.append(f"{fence}text\n{b[1]}\n{fence}")
            elif kind == "raw":
                out.append(b[1].strip())
        return "\n\n".join(out) + "\n"

    def html_body(self) -> str:
        e = html.escape
        out: list[str] = []
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                cls = f' class="{b[3]}"' if b[3] else ""
                out.append(f"<h{b[1]}{cls}>{e(b[2])}</h{b[1]}>")
            elif kind == "p":
                out.append(f"<p>{e(b[1])}</p>")
            elif kind == "ol":
                out.append("<ol>\n" + "\n".join(f"<li>{e(t)}</li>" for t in b[1]) + "\n</ol>")
            elif kind == "table":
                head = "".join(f"<th>{e(c)}</th>" for c in b[1])
                body = "\n".join("<tr>" + "".join(f"<td>{e(c)}</td>" for c in r) + "</tr>"
                                 for r in b[2])
                out.append(f"<table>\n<tr>{head}</tr>\n{body}\n</table>")
            elif kind == "pre":
                out.append(f"<pre>{e(b[1])}</pre>")
            elif kind == "raw":
                out.append(b[1].strip())
        return "\n".join(out) + "\n"

    def html_head(self) -> str:
        """The standalone page up to and including ``<body>`` (for writing a page in parts)."""
        return (
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{html.escape(self.title)}</title>\n<style>\n{CSS}</style>\n</head>\n"
            "<body>\n"
        )

    HTML_TAIL = "</body>\n</html>\n"

    def html(self) -> str:
        return self.html_head() + self.html_body() + self.HTML_TAIL
