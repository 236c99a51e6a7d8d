"""Find a time derivative written with a prime in what a reader sees (issue 15).

The book writes a rate with a dot (θ̇₄, ``\\dot\\theta_4``, ASCII ``thetadot4``) and an
acceleration with two (θ̈₄); a prime marks neither a rate nor an angle (the notation page). The one
prime a reader may meet is the paper's own mark for the absolute coupler angle, ``\\theta'_2``,
where the book quotes a printed equation of the paper: :data:`PAPER_QUOTE`.

What counts as "seen": the text of a built HTML page outside code (``<code>``, ``<pre>``,
``<script>``, ``<style>``) plus its ``alt``, ``title`` and ``aria-label`` attributes; the TeX
source of every typeset formula (KaTeX keeps it in an ``<annotation>``); the strings of an SVG
figure (its title, aria-label and the text matplotlib records in a comment per glyph group);
the string literals of a JavaScript file; and plain text (the CLI's help and output, a sheet).

The detector (:func:`primes`) flags

* a Unicode prime (′ ″ ‴) after a letter, with or without a dot, a subscript or a closing
  bracket: ``θ₄′``, ``φ₂″``, ``f′``;
* an ASCII prime after a symbol name (``theta``, ``omega``, ``alpha``, ``phi``, ``psi``, ``th``,
  ``thetadot``) or a single letter, with or without a digit or subscript: ``theta4'``,
  ``theta_4''``, ``v1'``, ``th2'``, ``f'``, but not an apostrophe in a word (``Freudenstein's``,
  ``students'``) nor a quote around a word (``'crank-rocker'``);
* any prime in TeX math (after ``\\text{...}`` is removed), e.g. ``\\theta_4'``, ``f''(x)``.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

#: The paper's mark for the absolute coupler angle (Eqs. 3, 4), quoted where the book shows the
#: paper's printed form; the book's own symbol for it is phi_2.
PAPER_QUOTE = ("\\theta'_2", "θ′₂", "theta'_2")

_SUB = r"(?:[\u0307\u0308]?(?:[₀-₉ᵢⱼₖ]+|_\{?[\w,]+\}?|\d+)?)"
_UNICODE = re.compile(r"[A-Za-zα-ωΑ-Ωϑϕ][\u0307\u0308]?" + _SUB + r"[)\]}]?[′″‴]")
_ASCII = re.compile(
    r"(?<![\w'\"‘’`])(?:thetadot|thetaddot|theta|omega|alpha|varphi|phi|psi|th|[A-Za-z])"
    r"(?:_?\{?\d+\}?)?'+(?![\w'])")
_TEX_TEXT = re.compile(r"\\(?:text|mathrm|textrm|operatorname)\s*\{[^{}]*\}")
_TEX_PRIME = re.compile(r"(?:\\[A-Za-z]+|[A-Za-z0-9}\])])\s*(?:_\{?[^{}\s']*\}?)?\s*'+")


def primes(text: str, tex: bool = False) -> list[str]:
    """The primed symbols in ``text`` (TeX source if ``tex``), quotes of the paper excepted."""
    if tex:
        src = _TEX_TEXT.sub("", text)
        found = [m.group(0).replace(" ", "") for m in _TEX_PRIME.finditer(src)]
    else:
        found = [m.group(0) for m in _UNICODE.finditer(text)]
        found += [m.group(0) for m in _ASCII.finditer(text)]
    return [f for f in found if f not in PAPER_QUOTE]


_VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
         "track", "wbr", "param"}
_CODE = {"code", "pre", "script", "style", "kbd", "samp", "textarea"}
_SEEN_ATTRS = ("alt", "title", "aria-label", "placeholder")


class _Reader(HTMLParser):
    """Collects the prose, the attributes a reader meets, TeX sources and SVG strings."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.hidden_at: int | None = None  # depth of the code/math element being skipped
        self.in_annotation = False
        self.in_svg_text = 0
        self.text: list[str] = []
        self.tex: list[str] = []
        self.svg: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        for name in _SEEN_ATTRS:
            if a.get(name) and self.hidden_at is None:
                self.text.append(a[name] or "")
        if tag == "annotation" and a.get("encoding") == "application/x-tex":
            self.in_annotation = True
        if tag in _VOID:
            return
        self.stack.append(tag)
        classes = (a.get("class") or "").split()
        if self.hidden_at is None and (tag in _CODE or "katex" in classes
                                       or "doc-signature" in classes):
            self.hidden_at = len(self.stack)
        if tag == "g" and (a.get("id") or "").startswith("text_"):
            self.in_svg_text += 1

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        for name in _SEEN_ATTRS:
            if a.get(name) and self.hidden_at is None:
                self.text.append(a[name] or "")

    def handle_endtag(self, tag: str) -> None:
        if tag == "annotation":
            self.in_annotation = False
        if tag in _VOID or tag not in self.stack:
            return
        while self.stack:
            top = self.stack.pop()
            if self.hidden_at is not None and len(self.stack) < self.hidden_at:
                self.hidden_at = None
            if top == "g" and self.in_svg_text:
                self.in_svg_text -= 1
            if top == tag:
                break

    def handle_data(self, data: str) -> None:
        if self.in_annotation:
            self.tex.append(data)
        elif self.hidden_at is None:
            self.text.append(data)

    def handle_comment(self, data: str) -> None:
        if self.in_svg_text:  # matplotlib writes each text's string in a comment
            self.svg.append(data.strip())


def html_primes(html: str) -> list[str]:
    """Primed symbols a reader meets in an HTML page (or an SVG file)."""
    r = _Reader()
    r.feed(html)
    r.close()
    out = []
    for t in r.text:
        out += primes(t)
    for t in r.tex:
        out += primes(t, tex=True)
    for t in r.svg:
        out += primes(t)
    return out


_JS_STRING = re.compile(r'"((?:[^"\\\n]|\\.)*)"|\'((?:[^\'\\\n]|\\.)*)\'')


def js_primes(source: str) -> list[str]:
    """Primed symbols in the string literals of a JavaScript file (its labels and messages)."""
    src = re.sub(r"/\*.*?\*/|(?<![:\\])//[^\n]*", "", source, flags=re.S)
    out = []
    for m in _JS_STRING.finditer(src):
        s = (m.group(1) if m.group(1) is not None else m.group(2)).replace("\\'", "'")
        out += primes(s)
    return out
