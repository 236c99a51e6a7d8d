"""Every ``>>>`` example in lectures/ and docs/ runs (Sybil) and prints what the page says.

Examples are ``pycon`` fenced blocks (or ``python`` blocks that start with ``>>>``), also
indented inside admonitions and content tabs, and with options after the language such as
``title="..."`` (which Sybil's own Markdown parser would skip silently). One test per page runs
its examples in order in one namespace (so xdist never splits a page).

So that a block cannot be skipped silently, ``test_every_prompt_is_collected`` counts the
``>>>`` prompts in the Markdown independently of Sybil (a plain count of prompt lines, and a
count inside pycon/python fences that must agree with it) and checks that Sybil collected
exactly as many on every page. Adding an example therefore needs no edit here; the floor
``MIN_EXAMPLES`` makes sure that a mass skip (a parser that finds nothing) cannot pass.
"""

from __future__ import annotations

import doctest
import re
from pathlib import Path

import pytest
from sybil import Document, Region, Sybil
from sybil.evaluators.doctest import DocTestEvaluator
from sybil.parsers.abstract.doctest import DocTestStringParser
from sybil.parsers.markdown.lexers import RawFencedCodeBlockLexer

ROOT = Path(__file__).resolve().parents[1]
#: At least this many examples in the book overall, and on this many pages.
MIN_EXAMPLES = 20
MIN_PAGES = 3
OPTIONFLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
INFO = re.compile(r"(?P<language>pycon|python|py)(?:[ \t]+(?P<options>[^\n]*))?$\n", re.MULTILINE)
PROMPT = re.compile(r"^[ \t>]*>>>(?: |$)", re.MULTILINE)
FENCE_OPEN = re.compile(r"^(?P<prefix>[ \t]*)(?P<fence>`{3,}|~{3,})(?P<info>[^\n]*)$", re.MULTILINE)


class PyconParser:
    """Doctest examples of ``pycon``/``python`` fences, whatever follows the language."""

    def __init__(self) -> None:
        self.lexer = RawFencedCodeBlockLexer(info_pattern=INFO)
        self.doctest = DocTestStringParser(DocTestEvaluator(OPTIONFLAGS))

    def __call__(self, document: Document):
        for region in self.lexer(document):
            source = region.lexemes["source"]
            if not source.lstrip().startswith(">>>"):
                continue  # a plain code listing, not an interactive example
            for example in self.doctest(source, document.path):
                example.adjust(region, source)
                yield example


SYBIL = Sybil(parsers=[PyconParser()], path=str(ROOT), patterns=["lectures/**/*.md",
                                                                 "docs/**/*.md"])


def pages() -> list[Path]:
    return sorted([*(ROOT / "lectures").rglob("*.md"), *(ROOT / "docs").rglob("*.md")])


def examples(path: Path) -> list[Region]:
    return list(SYBIL.parse(path))


def prompts_in_fences(text: str) -> int:
    """``>>>`` prompts inside pycon/python fences, counted without Sybil."""
    count, lines, fence = 0, text.split("\n"), None
    for line in lines:
        m = FENCE_OPEN.match(line)
        if fence is None:
            if m and re.match(r"\s*(pycon|python|py)\b", m["info"]):
                fence = m["fence"]
            continue
        if m and m["fence"].startswith(fence) and not m["info"].strip():
            fence = None
            continue
        count += bool(PROMPT.match(line))
    return count


@pytest.mark.parametrize("page", [p for p in pages() if examples(p)],
                         ids=lambda p: p.relative_to(ROOT).as_posix())
def test_page_examples(page: Path) -> None:
    document = SYBIL.parse(page)
    for example in document:
        example.evaluate()


def test_every_prompt_is_collected() -> None:
    collected, counted = {}, {}
    for page in pages():
        rel = page.relative_to(ROOT).as_posix()
        text = page.read_text(encoding="utf-8")
        n_prompts = len(PROMPT.findall(text))
        assert prompts_in_fences(text) == n_prompts, f"{rel}: a >>> prompt outside a pycon fence"
        if n_prompts:
            counted[rel] = n_prompts
        n = len(examples(page))
        if n:
            collected[rel] = n
    assert collected == counted, "Sybil skipped some examples"
    assert sum(collected.values()) >= MIN_EXAMPLES, collected
    assert len(collected) >= MIN_PAGES, collected
    assert "lectures/index.md" in collected
