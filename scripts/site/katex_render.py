"""Typeset a page's math at build time with the vendored KaTeX run by Node.

Every ``\\( \\)`` and ``\\[ \\]`` in the text of a page (outside ``pre``, ``code``, ``script``,
``style``, ``textarea``; the places KaTeX's auto-render skipped too) is replaced by KaTeX's
``htmlAndMathml`` output: the visual rendering plus a MathML copy for screen readers. The
reader's browser runs no script for math.

One Node process serves the whole build (KaTeX is loaded once); each page's formulas go to it
in one batch; results are kept in memory and on disk, keyed by the KaTeX bundle's digest, the
display flag and the TeX, so a warm build starts no typesetting at all. Output is a pure
function of the TeX: the build stays byte-deterministic.
"""

from __future__ import annotations

import hashlib
import html
import json
import os
import re
import shutil
import subprocess
from collections.abc import Iterable
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCRIPT = HERE / "katex_node.js"

#: Elements whose text is never math (as auto-render's ignoredTags).
SKIP = {"pre", "code", "script", "style", "textarea", "noscript", "option", "title"}
TOKEN = re.compile(r"<!--.*?-->|<(/?)([a-zA-Z][a-zA-Z0-9-]*)\b[^>]*?(/?)>", re.S)
MATH = re.compile(r"\\\[(?P<d>.*?)\\\]|\\\((?P<i>.*?)\\\)", re.S)
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}


class KatexError(Exception):
    """A formula KaTeX cannot parse, or no Node to run KaTeX with."""


def node_binary() -> str:
    exe = os.environ.get("FOURBAR_NODE") or shutil.which("node") or shutil.which("nodejs")
    if not exe:
        raise KatexError("Node.js is needed to typeset the math at build time: run "
                         "scripts/system-deps.sh (Debian package nodejs)")
    return exe


class Katex:
    """A persistent ``node katex_node.js`` with an in-memory and on-disk cache."""

    def __init__(self, bundle: Path, cache_dir: Path | None) -> None:
        self.bundle = bundle
        self.digest = hashlib.sha256(bundle.read_bytes() + SCRIPT.read_bytes()).hexdigest()[:16]
        self.cache_file = None if cache_dir is None else cache_dir / f"katex-{self.digest}.json"
        self.memo: dict[str, str] = {}
        if self.cache_file is not None and self.cache_file.is_file():
            try:
                self.memo = json.loads(self.cache_file.read_text(encoding="utf-8"))
            except ValueError:
                self.memo = {}
        self.dirty = False
        self.proc: subprocess.Popen[str] | None = None
        self.rendered = 0

    @staticmethod
    def key(tex: str, display: bool) -> str:
        return ("D" if display else "I") + tex

    def _start(self) -> subprocess.Popen[str]:
        if self.proc is None or self.proc.poll() is not None:
            self.proc = subprocess.Popen(
                [node_binary(), str(SCRIPT), str(self.bundle)], stdin=subprocess.PIPE,
                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, encoding="utf-8")
        return self.proc

    def render_many(self, items: Iterable[tuple[str, bool]]) -> dict[str, str]:
        """HTML for every (tex, display); raises KatexError naming the first bad formula."""
        wanted = {self.key(t, d): (t, d) for t, d in items}
        todo = [k for k in sorted(wanted) if k not in self.memo]
        if todo:
            proc = self._start()
            assert proc.stdin is not None and proc.stdout is not None  # noqa: S101 - Popen pipes
            proc.stdin.write(json.dumps([list(wanted[k]) for k in todo]) + "\n")
            proc.stdin.flush()
            line = proc.stdout.readline()
            if not line:
                raise KatexError("the KaTeX process ended without an answer")
            for k, res in zip(todo, json.loads(line), strict=True):
                if "error" in res:
                    raise KatexError(f"KaTeX cannot typeset {wanted[k][0]!r}: {res['error']}")
                self.memo[k] = res["html"]
            self.rendered += len(todo)
            self.dirty = True
        return {k: self.memo[k] for k in wanted}

    def save(self) -> None:
        if self.dirty and self.cache_file is not None:
            self.cache_file.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.cache_file.with_suffix(".tmp")
            tmp.write_text(json.dumps(self.memo, sort_keys=True), encoding="utf-8")
            tmp.replace(self.cache_file)
            self.dirty = False

    def close(self) -> None:
        self.save()
        if self.proc is not None:
            if self.proc.stdin is not None:
                self.proc.stdin.close()
            self.proc.wait(timeout=30)
            self.proc = None


def _segments(page: str) -> list[tuple[int, int]]:
    """(start, end) of every stretch of text that may hold math."""
    out, depth, pos = [], 0, 0
    for m in TOKEN.finditer(page):
        if depth == 0 and m.start() > pos:
            out.append((pos, m.start()))
        pos = m.end()
        name = (m.group(2) or "").lower()
        if name in SKIP and not m.group(3) and name not in VOID:
            depth += -1 if m.group(1) else 1
            depth = max(depth, 0)
    if depth == 0 and pos < len(page):
        out.append((pos, len(page)))
    return out


def find_math(page: str) -> list[tuple[int, int, str, bool]]:
    """(start, end, tex, display) of every formula in the HTML ``page``."""
    found = []
    for a, b in _segments(page):
        for m in MATH.finditer(page, a, b):
            display = m.group("d") is not None
            tex = html.unescape(m.group("d") if display else m.group("i"))
            found.append((m.start(), m.end(), tex, display))
    return found


def typeset(page: str, katex: Katex) -> tuple[str, int]:
    """The page with every formula typeset, and how many formulas it had."""
    found = find_math(page)
    if not found:
        return page, 0
    done = katex.render_many((t, d) for _, _, t, d in found)
    parts, pos = [], 0
    for start, end, tex, display in found:
        html = done[Katex.key(tex, display)]
        punct = None if display else _TRAILING.match(page, end)
        if punct:
            # a typeset formula is an inline block: the browser may break the line between it
            # and the punctuation after it, even across a word joiner; keep them together
            html = f'<span class="fb-nobr">{html}{punct[0]}</span>'
            end = punct.end()
        parts += [page[pos:start], html]
        pos = end
    parts.append(page[pos:])
    return "".join(parts), len(found)


#: Punctuation that must stay on the line of the formula before it (after an optional word
#: joiner, U+2060, which the lectures put there for the same reason).
_TRAILING = re.compile("\u2060?[.,;:!?)\u2019]+")
