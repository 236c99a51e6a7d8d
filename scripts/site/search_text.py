"""The search index without TeX, with every numbered equation, and without the answers.

Material's search plugin indexes each page in ``on_page_context``, from the page's HTML before
the hook typesets the math (``on_post_page``): its text holds the TeX source (``\\(k_1\\)``,
``\\[ ... \\tag{22} \\]``), never KaTeX's output. Its parser skips an element marked
``data-search-exclude`` (and removes the attribute from the page afterwards). So the hook

1. marks every folded answer (``??? success "Answer"``, ``"Answers"``, ``"Worked solution"``)
   ``data-search-exclude`` before the plugin reads the page (``exclude_answers``), so no
   answer is in the index;
2. keeps each numbered equation it sees (``collect_equations``), and
3. after the plugin has written ``search/search_index.json`` (``rewrite_index``) replaces the
   TeX of every entry by readable text (``plain``: ``\\dot\\theta_4/\\dot\\theta_1`` ->
   ``θ̇₄/θ̇₁``) and adds one entry per numbered equation at its anchor: title ``Eq. (22)`` (and
   the symbols it is the first equation to use, ``k_1 (k1)``), text the formula in words and
   its symbols as a reader types them (``k_1 (k1)``), so that "Eq. (22)", "eq 22", "(22)",
   "k_1" and "k1" find it. The search separator of ``mkdocs.yml`` splits at brackets and at a
   full stop not followed by a digit, so "Eq. (22)" is the two terms "eq" and "22".
"""

from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass
from pathlib import Path

ANSWER_SUMMARIES = ("Answer", "Answers", "Worked solution")
_DETAILS_OPEN = re.compile(r"<details\b(?P<attrs>[^>]*)>(?P<gap>\s*)<summary>(?P<s>.*?)</summary>",
                           re.DOTALL)
_DISPLAY = re.compile(
    r'<div class="arithmatex fb-eq" id="(?P<id>eq-(?P<n>\d+))">(?P<body>.*?)</div>', re.DOTALL)
_HEADING = re.compile(r"<h(?P<l>[1-6])\b[^>]*>(?P<t>.*?)</h(?P=l)>", re.DOTALL)
_MATH = re.compile(r"\\\((?P<i>.*?)\\\)|\\\[(?P<d>.*?)\\\]", re.DOTALL)

GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "varepsilon": "ε",
    "zeta": "ζ", "eta": "η", "theta": "θ", "vartheta": "ϑ", "iota": "ι", "kappa": "κ",
    "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π", "rho": "ρ", "sigma": "σ",
    "tau": "τ", "upsilon": "υ", "phi": "ϕ", "varphi": "φ", "chi": "χ", "psi": "ψ",
    "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ", "Xi": "Ξ",
    "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω",
}
SYMBOLS = {
    "cdot": "·", "times": "×", "pm": "±", "mp": "∓", "le": "≤", "leq": "≤", "ge": "≥",
    "geq": "≥", "ne": "≠", "neq": "≠", "approx": "≈", "equiv": "≡", "to": "→",
    "rightarrow": "→", "Rightarrow": "⇒", "iff": "⇔", "infty": "∞", "partial": "∂",
    "sum": "Σ", "prod": "Π", "ast": "∗", "circ": "°", "prime": "′", "ldots": "…",
    "dots": "…", "cdots": "…", "lvert": "|", "rvert": "|", "vert": "|", "lVert": "‖",
    "rVert": "‖", "mid": "|", "{": "{", "}": "}", "%": "%", "&": "&", "#": "#", "_": "_",
    "in": "∈", "sqrt": "√", "degree": "°", "lbrace": "{", "rbrace": "}", "langle": "⟨",
    "rangle": "⟩", "quad": " ", "qquad": " ", ",": " ", ";": " ", ":": " ", "!": "",
    " ": " ", "\\": " ", "neg": "¬", "forall": "∀", "exists": "∃", "cup": "∪", "cap": "∩",
    "subset": "⊂", "emptyset": "∅", "perp": "⊥", "parallel": "∥", "angle": "∠",
}
#: Commands that are only layout: dropped, their argument (if any) kept.
LAYOUT = {"left", "right", "bigl", "bigr", "Bigl", "Bigr", "big", "Big", "biggl", "biggr",
          "displaystyle", "textstyle", "scriptstyle", "nonumber", "notag", "limits",
          "mathrm", "text", "textrm", "textit", "textbf", "mathit", "mathbf", "boldsymbol",
          "operatorname", "mathsf", "mathtt", "mathcal", "mathbb", "mbox", "hbox", "rm",
          "phantom", "strut", "middle"}
FUNCTIONS = {"sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "atan2",
             "sinh", "cosh", "tanh", "ln", "log", "exp", "max", "min", "sgn", "det", "lim"}
ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "dddot": "\u20db", "hat": "\u0302",
           "bar": "\u0304", "overline": "\u0305", "tilde": "\u0303", "vec": "\u20d7",
           "widehat": "\u0302", "widetilde": "\u0303"}
SUB = dict(zip("0123456789+-=()aehijklmnoprstuvx",
               "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ", strict=True))
SUP = dict(zip("0123456789+-=()ni", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ", strict=True))
_SYMBOL = re.compile(r"(?P<base>\\[A-Za-z]+|[A-Za-z])\s*_\s*(?:\{(?P<b>[A-Za-z0-9]+)\}|"
                     r"(?P<c>[A-Za-z0-9]))")


def _group(tex: str, i: int) -> tuple[str, int]:
    """The argument starting at ``tex[i]`` (``{...}``, a command or one character) and the
    index after it."""
    while i < len(tex) and tex[i] == " ":
        i += 1
    if i >= len(tex):
        return "", i
    if tex[i] == "{":
        depth, j = 0, i
        while j < len(tex):
            depth += {"{": 1, "}": -1}.get(tex[j], 0)
            if depth == 0:
                return tex[i + 1:j], j + 1
            j += 1 + (tex[j] == "\\")
        return tex[i + 1:], len(tex)
    if tex[i] == "\\":
        m = re.compile(r"\\(?:[A-Za-z]+|.)").match(tex, i)
        return (m.group(0), m.end()) if m else ("", i + 1)
    return tex[i], i + 1


def _script(body: str, table: dict[str, str], mark: str) -> str:
    """A subscript or superscript: Unicode small characters where they all exist, else
    ``_(...)`` / ``^(...)``."""
    text = plain(body).replace(" ", "")
    if text and all(c in table for c in text):
        return "".join(table[c] for c in text)
    if mark == "^" and text == "°":
        return "°"
    return f"{mark}{text}" if len(text) == 1 else f"{mark}({text})"


def _wrap(text: str) -> str:
    return text if re.fullmatch(r"[\w\u0300-\u036f\u2070-\u209f.]+", text) else f"({text})"


def plain(tex: str) -> str:
    """Readable text of a TeX formula, without a backslash: Greek letters and operators as
    Unicode, accents as combining marks, fractions as ``a/b``, scripts as small characters."""
    out: list[str] = []
    i = 0
    while i < len(tex):
        ch = tex[i]
        if ch == "\\":
            m = re.compile(r"\\(?:[A-Za-z]+|.)").match(tex, i)
            name = m.group(0)[1:] if m else ""
            i = m.end() if m else i + 1
            if name in ("tag", "label"):
                _, i = _group(tex, i)
            elif name in ("begin", "end"):
                _, i = _group(tex, i)
                if tex[i:i + 1] == "{":  # \begin{array}{cc}
                    _, i = _group(tex, i)
            elif name in ("frac", "dfrac", "tfrac", "cfrac"):
                a, i = _group(tex, i)
                b, i = _group(tex, i)
                out.append(f"{_wrap(plain(a))}/{_wrap(plain(b))}")
            elif name == "sqrt":
                a, i = _group(tex, i)
                out.append(f"√{_wrap(plain(a))}")
            elif name in ACCENTS:
                a, i = _group(tex, i)
                inner = plain(a)
                out.append(inner + ACCENTS[name] if len(inner) == 1 else
                           f"{ACCENTS[name].strip()}({inner})")
            elif name in GREEK:
                out.append(GREEK[name])
            elif name in SYMBOLS:
                out.append(SYMBOLS[name])
            elif name in FUNCTIONS:
                out.append(f" {name} ")
            elif name in LAYOUT:
                if name in ("left", "right", "bigl", "bigr", "Bigl", "Bigr", "big", "Big",
                            "biggl", "biggr", "middle") and tex[i:i + 1] == ".":
                    i += 1
                elif name in ("phantom",):
                    _, i = _group(tex, i)
            else:
                out.append(name)  # an unknown command: its name, never the backslash
        elif ch in "_^":
            body, i = _group(tex, i + 1)
            out.append(_script(body, SUB if ch == "_" else SUP, ch))
        elif ch in "{}":
            i += 1
        elif ch == "&":
            i += 1
        elif ch == "~":
            out.append(" ")
            i += 1
        else:
            out.append(ch)
            i += 1
    text = "".join(out)
    text = re.sub(r"\s+", " ", text)
    text = re.sub(r"\s*([=<>≤≥≈±+−,;])\s*", lambda m: f" {m[1]} " if m[1] not in ",;" else
                  f"{m[1]} ", text)
    return re.sub(r"\s+", " ", text).replace("( ", "(").replace(" )", ")").strip()


def symbols(tex: str) -> list[str]:
    """The subscripted symbols of a formula as a reader types them (``k_1``, ``theta_4``,
    ``P_13``), in order of first appearance."""
    seen: list[str] = []
    for m in _SYMBOL.finditer(tex):
        base = m["base"].lstrip("\\")
        if len(base) > 1 and base not in GREEK:
            continue
        name = f"{base}_{m['b'] or m['c']}"
        if name not in seen:
            seen.append(name)
    return seen


def text_of(fragment: str) -> str:
    """An HTML fragment's text with its math made readable (no tags, no TeX)."""
    fragment = re.sub(r'<a class="headerlink".*?</a>', "", fragment, flags=re.DOTALL)
    fragment = html.unescape(re.sub(r"<[^>]+>", "", fragment))
    return " ".join(_MATH.sub(lambda m: plain(m["i"] if m["i"] is not None else m["d"]),
                              fragment).split())


def exclude_answers(page_html: str) -> str:
    """Every folded answer marked ``data-search-exclude`` (Material's parser skips it)."""
    def mark(m: re.Match[str]) -> str:
        if text_of(m["s"]) not in ANSWER_SUMMARIES or "data-search-exclude" in m["attrs"]:
            return m.group(0)
        return (f'<details{m["attrs"]} data-search-exclude="answer">{m["gap"]}'
                f'<summary>{m["s"]}</summary>')
    return _DETAILS_OPEN.sub(mark, page_html)


@dataclass(frozen=True)
class Equation:
    """A numbered display as the search sees it: where it is, its number, TeX and section."""

    src_uri: str
    location: str
    number: int
    tex: str
    section: str


def collect_equations(page_html: str, src_uri: str, url: str) -> list[Equation]:
    """The numbered equations (``<div class="arithmatex fb-eq" id="eq-N">``) of a page."""
    found = []
    for m in _DISPLAY.finditer(page_html):
        heads = list(_HEADING.finditer(page_html, 0, m.start()))
        math = _MATH.search(m["body"])
        if math is None:
            continue
        tex = html.unescape(math["d"] if math["d"] is not None else math["i"])
        found.append(Equation(src_uri, f"{url}#{m['id']}", int(m["n"]), tex,
                              text_of(heads[-1]["t"]) if heads else ""))
    return found


def _order(eq: Equation) -> tuple[int, str, int]:
    """Book order: the lectures (an index page after its chapters), then the other pages."""
    lecture = eq.src_uri.startswith("lectures/")
    return (0 if lecture else 1, eq.src_uri.replace("index.md", "~"), eq.number)


def equation_entries(equations: list[Equation]) -> list[dict[str, str]]:
    """One search entry per equation number, at the equation's first place in book order,
    titled with the number and the symbols that this equation is the first to use."""
    first: dict[int, Equation] = {}
    for eq in sorted(equations, key=_order):
        first.setdefault(eq.number, eq)
    introduced: set[str] = set()
    entries = []
    for eq in sorted(first.values(), key=_order):
        names = symbols(eq.tex)
        new = [s for s in names if s not in introduced]
        introduced.update(names)
        title = f"Eq. ({eq.number})" + (": first use of " + ", ".join(
            f"{s} ({s.replace('_', '')})" for s in new) if new else "")
        typed = ", ".join(f"{s} ({s.replace('_', '')})" for s in names)
        # one paragraph: Material's previews show only the blocks that hold a search term
        words = f"Equation {eq.number} (eq {eq.number}) in {eq.section}: {plain(eq.tex)}."
        words += f" Symbols: {typed}." if typed else ""
        body = f"<p>{html.escape(words, quote=False)}</p>"
        entries.append({"location": eq.location, "title": title, "text": body})
    return entries


_TEX_BLOCK = re.compile(r"<pre>(?:(?!</pre>).)*?\\[A-Za-z]{2,}.*?</pre>", re.DOTALL)


def clean_entry(entry: dict) -> dict:
    """An index entry with the TeX of its title and text made readable, and without the code
    blocks that hold TeX source (the API reference's data of printed equations: a preview
    of them would be raw TeX, and the equations have their own entries)."""
    if "text" in entry:
        entry["text"] = _TEX_BLOCK.sub("", entry["text"])
    for key in ("title", "text"):
        if key in entry:
            entry[key] = _MATH.sub(
                lambda m: html.escape(plain(html.unescape(
                    m["i"] if m["i"] is not None else m["d"])), quote=False), entry[key])
    return entry


def rewrite_index(site_dir: Path, equations: list[Equation]) -> int:
    """Rewrite ``search/search_index.json`` in place (same separators as the plugin's own):
    readable math, plus the equation entries. Returns the number of entries added."""
    path = site_dir / "search" / "search_index.json"
    if not path.is_file():
        return 0
    data = json.loads(path.read_text(encoding="utf-8"))
    data["docs"] = [clean_entry(e) for e in data["docs"]]
    extra = equation_entries(equations)
    data["docs"].extend(extra)
    path.write_text(json.dumps(data, separators=(",", ":"), ensure_ascii=False),
                    encoding="utf-8")
    return len(extra)
