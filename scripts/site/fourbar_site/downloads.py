"""What a student downloads from the book: each lecture's code as a script and a notebook, and
the package the site was built with as a wheel (issue 18).

The examples are found exactly as the test suite finds them (``tests/test_snippets.py``):
Sybil's fenced-code lexer with the same info pattern (``pycon``/``python``/``py`` fences, also
indented inside admonitions and tabs, options after the language allowed), only blocks that
start with ``>>>``, split into examples by Sybil's doctest parser. So the downloads contain the
same code the tests run, in the same order; prompts and expected output are dropped.

Everything here is deterministic: the same lecture gives the same bytes (notebook cell ids are
derived from a hash of the cell, not drawn at random), and the wheel is built with a fixed
``SOURCE_DATE_EPOCH`` from a clean copy of the sources.
"""

from __future__ import annotations

import doctest
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import nbformat
from sybil import Document
from sybil.evaluators.doctest import DocTestEvaluator
from sybil.parsers.abstract.doctest import DocTestStringParser
from sybil.parsers.markdown.lexers import RawFencedCodeBlockLexer

#: The fence info the tests accept (``tests/test_snippets.py``, ``INFO``).
INFO = re.compile(r"(?P<language>pycon|python|py)(?:[ \t]+(?P<options>[^\n]*))?$\n", re.MULTILINE)
HEADING = re.compile(r"^(?P<level>#{1,6})[ \t]+(?P<title>.+?)(?:[ \t]*\{[^}]*\})?[ \t]*$",
                     re.MULTILINE)
FENCE = re.compile(r"^[ \t]*(`{3,}|~{3,})", re.MULTILINE)
#: Instructor regions (``fourbar_site.directives``): their examples are not public.
INSTRUCTOR = re.compile(r"<!--\s*fourbar:instructor\s*-->.*?<!--\s*fourbar:end\b[^>]*-->",
                        re.DOTALL)
#: A fixed timestamp for the wheel's members when the build gives none (1 Jan 1980, the
#: earliest a zip file can hold).
DEFAULT_EPOCH = "315532800"
#: The files the wheel is built from (what ``pyproject.toml`` packages).
WHEEL_SOURCES = ("pyproject.toml", "README.md", "fourbar")


@dataclass(frozen=True)
class Block:
    """One fenced example block: the section it sits in and its examples, in order."""

    section: str
    examples: tuple[doctest.Example, ...]

    @property
    def code(self) -> str:
        """The block's code: every example's source, without prompts or output."""
        return "".join(example.source for example in self.examples)

    def cells(self) -> list[str]:
        """The block's code cut after every example that shows output, so that in a notebook
        (which displays the value of a cell's last expression only) each value the book
        prints is shown under its cell."""
        cells, current = [], ""
        for example in self.examples:
            current += example.source
            if example.want:
                cells.append(current.rstrip("\n"))
                current = ""
        if current:
            cells.append(current.rstrip("\n"))
        return cells


def title(markdown: str) -> str:
    """The page's first heading (the lecture title), or ``""``."""
    m = HEADING.search(_outside_fences(markdown))
    return m["title"].strip() if m else ""


def _outside_fences(markdown: str) -> str:
    """``markdown`` with every fenced block's lines blanked (same length, so positions hold),
    so that a ``# comment`` inside code is not taken for a heading."""
    out, fence = [], None
    for line in markdown.split("\n"):
        m = FENCE.match(line)
        inside = fence is not None
        if m and (fence is None or (m[1].startswith(fence) and not line.strip()[len(m[1]):])):
            fence = m[1] if fence is None else None
            inside = True
        out.append(" " * len(line) if inside else line)
    return "\n".join(out)


def blocks(markdown: str, path: str = "<lecture>") -> list[Block]:
    """Every public example block of a page, in order, with the heading it sits under."""
    document = Document(markdown, path)
    headings = [(m.start(), m["title"].strip())
                for m in HEADING.finditer(_outside_fences(markdown)) if len(m["level"]) > 1]
    hidden = [(m.start(), m.end()) for m in INSTRUCTOR.finditer(markdown)]
    parser = DocTestStringParser(DocTestEvaluator(doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE))
    found = []
    for region in RawFencedCodeBlockLexer(info_pattern=INFO)(document):
        source = region.lexemes["source"]
        if not source.lstrip().startswith(">>>"):
            continue  # a plain listing, not an interactive example (the tests skip it too)
        if any(a <= region.start < b for a, b in hidden):
            continue
        section = next((t for pos, t in reversed(headings) if pos < region.start), "")
        examples = tuple(r.parsed for r in parser(source, path))
        found.append(Block(section, examples))
    return found


def lecture_script(markdown: str, path: str = "<lecture>") -> str:
    """A runnable Python script of the page's examples, in the book's order.

    Each block becomes a ``# %%`` cell (the percent format editors run cell by cell) whose
    comment names the section. Bare expressions print only in a REPL or a notebook, as in the
    book; the script itself runs silently unless the book's code prints.
    """
    name = title(markdown) or path
    lines = [f'"""{name}: the code of every example, in the order of the book.',
             "",
             f"Generated from {path} by the book's build; needs the fourbar package",
             '(see "Run this book"). Run it with python, or cell by cell (# %%) in an editor.',
             '"""', ""]
    for block in blocks(markdown, path):
        lines.append(f"# %% {block.section}".rstrip())
        lines.append(block.code.rstrip("\n"))
        lines.append("")
    return "\n".join(lines)


def _cell_id(index: int, kind: str, source: str) -> str:
    """A cell id from the cell's place and content (nbformat 4.5 requires ids; random ones
    would make every build's notebook differ)."""
    return hashlib.sha256(f"{index}\0{kind}\0{source}".encode()).hexdigest()[:16]


def lecture_notebook(markdown: str, path: str = "<lecture>") -> str:
    """The page's examples as a Jupyter notebook (nbformat v4 JSON, no outputs): a Markdown
    cell per section, then each example block's code, cut after every example the book shows
    output for (``Block.cells``)."""
    nb = nbformat.v4.new_notebook()
    nb.metadata = {"kernelspec": {"display_name": "Python 3", "language": "python",
                                  "name": "python3"},
                   "language_info": {"name": "python"}}
    name = title(markdown) or path
    cells = [("markdown", f"# {name}\n\nThe code of every example of the lecture, in the order "
                          f"of the book (generated from `{path}`). Run the cells in order.")]
    section = None
    for block in blocks(markdown, path):
        if block.section and block.section != section:
            cells.append(("markdown", f"## {block.section}"))
        section = block.section
        cells.extend(("code", source) for source in block.cells())
    for index, (kind, source) in enumerate(cells):
        new = nbformat.v4.new_code_cell if kind == "code" else nbformat.v4.new_markdown_cell
        cell = new(source)
        cell.id = _cell_id(index, kind, source)
        nb.cells.append(cell)
    nbformat.validate(nb)
    return nbformat.writes(nb) + "\n"


def write_lecture_downloads(lectures: Path, out_dir: Path) -> list[Path]:
    """Write ``NAME.py`` and ``NAME.ipynb`` for every lecture page with examples under
    ``lectures`` into ``out_dir``; returns the files written."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for md in sorted(lectures.glob("*.md")):
        text = md.read_text(encoding="utf-8")
        rel = f"lectures/{md.name}"
        if not blocks(text, rel):
            continue
        stem = "lectures" if md.stem == "index" else md.stem
        for suffix, make in ((".py", lecture_script), (".ipynb", lecture_notebook)):
            dest = out_dir / f"{stem}{suffix}"
            dest.write_text(make(text, rel), encoding="utf-8")
            written.append(dest)
    return written


@dataclass(frozen=True)
class Wheel:
    path: Path
    sha256: str

    @property
    def name(self) -> str:
        return self.path.name


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def build_wheel(root: Path, out_dir: Path) -> Path:
    """Build the package's wheel from the sources at ``root`` into ``out_dir`` and write its
    ``sha256sum`` line next to it (``NAME.sha256``). Returns the wheel's path.

    Built from a clean copy of the packaged sources (no ``build/`` or ``*.egg-info`` left in
    the checkout, nothing stale picked up), without dependencies or build isolation (so no
    network), with ``SOURCE_DATE_EPOCH`` fixed so the same sources give the same bytes.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "SOURCE_DATE_EPOCH": os.environ.get("SOURCE_DATE_EPOCH", DEFAULT_EPOCH),
           "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
    with tempfile.TemporaryDirectory(prefix="fourbar-wheel-") as tmp:
        src, dist = Path(tmp) / "src", Path(tmp) / "dist"
        ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
        for name in WHEEL_SOURCES:
            if (root / name).is_dir():
                shutil.copytree(root / name, src / name, ignore=ignore)
            else:
                (src / name).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(root / name, src / name)
        proc = subprocess.run(
            [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
             "--no-index", "-q", "-w", str(dist), str(src)],
            env=env, capture_output=True, text=True, check=False, timeout=300)
        wheels = sorted(dist.glob("fourbar-*.whl"))
        if proc.returncode != 0 or len(wheels) != 1:
            raise RuntimeError(f"building the wheel failed:\n{proc.stdout}{proc.stderr}")
        dest = out_dir / wheels[0].name
        shutil.copyfile(wheels[0], dest)
    digest = sha256(dest)
    (out_dir / f"{dest.name}.sha256").write_text(f"{digest}  {dest.name}\n", encoding="ascii")
    return dest


#: Placeholders of ``docs/run.md`` filled by ``fill_run_page`` (invisible HTML comments until
#: the build fills them, so the page reads correctly without them).
PLACEHOLDER = re.compile(r"<!--\s*download:(?P<what>[a-z0-9-]+)\s*-->")


def fill_run_page(markdown: str, wheel: Wheel, version: str,
                  lectures: list[tuple[str, str]] = (), base: str = "../downloads/") -> str:
    """``docs/run.md`` with its ``<!-- download:... -->`` placeholders filled: ``wheel-link``
    (a link to the wheel), ``wheel-name``, ``wheel-sha256``, ``version`` and ``lectures`` (a
    table of each lecture's script and notebook; ``lectures`` holds ``(title, stem)`` pairs,
    the files being ``STEM.py`` and ``STEM.ipynb``). ``base`` is the downloads directory
    relative to the page. Links are raw HTML: the files are not pages of the book."""
    rows = "\n".join(
        f'| {name} | <a href="{base}{stem}.py" download><code>{stem}.py</code></a> '
        f'| <a href="{base}{stem}.ipynb" download><code>{stem}.ipynb</code></a> |'
        for name, stem in lectures)
    values = {
        "wheel-link": f'<a href="{base}{wheel.name}" download><code>{wheel.name}</code></a>',
        "wheel-name": wheel.name,
        "wheel-sha256": wheel.sha256,
        "version": version,
        "lectures": f"| Lecture | Script | Notebook |\n|---|---|---|\n{rows}" if rows else "",
    }

    def fill(m: re.Match[str]) -> str:
        if m["what"] not in values:
            raise ValueError(f"docs/run.md: unknown placeholder {m[0]!r}")
        return values[m["what"]]

    return PLACEHOLDER.sub(fill, markdown)


def lecture_list(lectures: Path) -> list[tuple[str, str]]:
    """``(title, stem)`` of every lecture with downloads, as ``write_lecture_downloads``
    names their files."""
    found = []
    for md in sorted(lectures.glob("*.md")):
        text = md.read_text(encoding="utf-8")
        if blocks(text, f"lectures/{md.name}"):
            found.append((title(text) or md.stem, "lectures" if md.stem == "index" else md.stem))
    return found
