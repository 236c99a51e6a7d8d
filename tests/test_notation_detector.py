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

* a Unicode prime (′ ″ ‴) after a Greek letter or one of the Latin letters that name an angle,
  a rate or a function of the input angle (:data:`RATE_LETTERS`), with or without a dot, a
  subscript or a closing bracket: ``θ₄′``, ``φ₂″``, ``f′``;
* an ASCII prime after a symbol name (``theta``, ``omega``, ``alpha``, ``phi``, ``psi``, ``th``,
  ``thetadot``) or one of those letters, with or without a digit or subscript: ``theta4'``,
  ``theta_4''``, ``theta_i'``, ``v1'``, ``th2'``, ``f'``, but not an apostrophe in a word
  (``Freudenstein's``, ``students'``) nor a quote around a word (``'crank-rocker'``);
* a prime in TeX math (after ``\\text{...}`` is removed) after a Greek letter command, one of
  those letters or a closing bracket, e.g. ``\\theta_4'``, ``\\dot\\theta'``, ``f''(x)``.

A prime on a length or a distance (``d'``, "another distance") marks no derivative and is not
flagged; nor is code (``<code>``, ``<pre>``: ``e['theta1']``), nor the paper's quoted
``\\theta'_2``.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

PAPER_QUOTE = ("\\theta'_2", "θ′₂", "theta'_2")
"""The paper's mark for the absolute coupler angle (Eqs. 3, 4), quoted where the book shows the
paper's printed form; the book's own symbol for it is phi_2."""

RATE_LETTERS = "vxyzfFgGhmnqtuw"
"""Latin letters that name (in the book) an angle parameter, a coordinate, a function of the
input angle, a basis component or a time: a prime after one of them reads as a derivative."""

_GREEK = "α-ωΑ-Ωϑϕ"
_SUB = r"(?:[\u0307\u0308]?(?:[₀-₉ᵢⱼₖ]+|_\{?[\w,]+\}?|\d+)?)"
_UNICODE = re.compile(rf"[{_GREEK}{RATE_LETTERS}]" + _SUB + r"[)\]}]?[′″‴]")
_ASCII = re.compile(
    r"(?<![\w'\"‘’`])(?:thetadot|thetaddot|theta|omega|alpha|varphi|phi|psi|th|"
    rf"[{RATE_LETTERS}{_GREEK}])(?:_?\{{?(?:\d+|[ijkdn])\}}?)?'+(?![\w'])")
_TEX_TEXT = re.compile(r"\\(?:text|mathrm|textrm|operatorname)\s*\{[^{}]*\}")
_TEX_GREEK = ("alpha|beta|gamma|delta|epsilon|varepsilon|zeta|eta|theta|vartheta|iota|kappa|"
              "lambda|mu|nu|xi|pi|rho|sigma|tau|upsilon|phi|varphi|chi|psi|omega")
_TEX_PRIME = re.compile(
    rf"(?:\\(?:{_TEX_GREEK})(?![A-Za-z])|(?<![A-Za-z\\])[{RATE_LETTERS}]|[}})\]])\s*"
    r"(?:_\{?[^{}\s']*\}?)?\s*'+(?:_\{?\w+\}?)?")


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


# -- the detector's own tests --------------------------------------------------------------------

import pytest  # noqa: E402


@pytest.mark.parametrize("bad", [
    "θ₄′/θ₁′", "θ₂″", "φ₂′", "θ̇₄′", "theta4'", "theta_4''", "theta_i'/theta_j'", "v1' = 2",
    "th2'", "f' = -F_1/F_4", "psi' = 0", "ω₂′", "(x13', 0)",
])
def test_flags_a_primed_rate(bad: str) -> None:
    assert primes(bad), bad


@pytest.mark.parametrize("bad", [
    r"\theta_4'", r"\dot\theta_4'", r"f''(\theta_1)", r"v_1'", r"\varphi'_2 + x'",
    r"\frac{d\theta_4}{dt}'",
])
def test_flags_a_prime_in_tex(bad: str) -> None:
    assert primes(bad, tex=True), bad


@pytest.mark.parametrize("ok", [
    "θ̇₄/θ̇₁ = 1.0657", "θ̈₄", "Freudenstein's theorem", "the students' sheets", "the paper's",
    "class 'crank-rocker'", "e['theta1']", "φ₂", "P₁₃", "thetadot4/thetadot1", "it’s", "d'",
    "Table I's pose", "Hayes et al.'s", "a1' = 3",
])
def test_leaves_prose_and_dots_alone(ok: str) -> None:
    assert primes(ok) == [], ok


@pytest.mark.parametrize("ok", [
    r"\dot\theta_4/\dot\theta_1", r"\ddot\theta_2", r"\lvert d'\rvert", r"\text{Kennedy's}",
    r"k_1 \cos \theta'_2 + k_4 \cos \theta_1", r"\mathrm{paper's}",
])
def test_leaves_dotted_tex_and_quotes_alone(ok: str) -> None:
    assert primes(ok, tex=True) == [], ok


def test_html_reader_skips_code_and_reads_math_sources() -> None:
    page = (
        '<p>The rate θ̇₄ (<code>theta4\'</code>) <img alt="theta1\' here" src="x.svg">'
        '<span class="katex"><math><semantics><mrow/><annotation encoding="application/x-tex">'
        "\\theta_2'</annotation></semantics></math><span class=\"katex-html\">θ′</span></span>"
        "</p><pre><code>f'</code></pre>"
        '<svg><g id="text_1"><!-- θ₄′ --><path d="M0 0"/></g></svg>'
    )
    assert sorted(html_primes(page)) == sorted(["theta1'", "\\theta_2'", "θ₄′"])


def test_js_strings() -> None:
    src = 'var a = "theta4\'/theta1\' " + x; // theta2\' in a comment\nvar b = \'θ̇₄\';'
    assert js_primes(src) == ["theta4'", "theta1'"]
