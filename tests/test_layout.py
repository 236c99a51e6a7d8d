"""The reader's view: every page of the book in Chromium at 1280, 768 and 390 px.

Measured by ``tests/reader_view.py`` (glyph rectangles, box widths, column positions): no
equation tag is drawn over its formula, no display, table or code block hides content unless it
is a deliberately scrollable region (focusable, named, with a visible cue), and every table
column is visible at 1280 px. The math arrives typeset (KaTeX HTML plus MathML for screen
readers) in the HTML itself: no page loads a typesetting script.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import reader_view as rv
from site_fixtures import BuiltSite, cold_site

pytestmark = [pytest.mark.slow, pytest.mark.browser]


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def measured(built_site: BuiltSite) -> dict[int, dict[str, dict]]:
    for exe in (rv.CHROMIUM, rv.CHROMEDRIVER):
        if not exe.exists():
            pytest.fail(f"{exe} is missing (scripts/system-deps.sh installs it)")
    return rv.report(built_site.path)


def _problems(per_page: dict[str, dict], keys: tuple[str, ...]) -> list[str]:
    return [f"{page} {k}: {item}" for page, v in per_page.items() for k in keys for item in v[k]]


def test_every_page_is_measured(measured):
    pages = measured[1280]
    assert len(pages) >= 15
    assert sum(v["tags"] for v in pages.values()) >= 44  # every numbered equation of the book
    assert sum(v["tables"] for v in pages.values()) >= 10


@pytest.mark.parametrize("width", rv.WIDTHS)
def test_no_tag_over_a_formula(measured, width):
    assert _problems(measured[width], ("overprinted",)) == []


@pytest.mark.parametrize("width", rv.WIDTHS)
def test_nothing_hidden_in_a_box(measured, width):
    """Wide content fits, or scrolls in a named, focusable region with a cue."""
    assert _problems(measured[width], ("hidden_overflow", "hidden_columns")) == []


@pytest.mark.parametrize("width", rv.WIDTHS)
def test_a_display_breaks_only_where_the_column_ends(measured, width):
    """A display that wraps between its pieces is as wide as its box: a row breaks only where
    the next piece does not fit (Material's min-content width on phones broke every piece)."""
    assert _problems(measured[width], ("crushed",)) == []


def test_every_table_column_shows_on_a_laptop(measured):
    assert _problems(measured[1280], ("hidden_columns", "scroll_columns")) == []


def test_math_is_typeset_in_the_html(built_site: BuiltSite):
    """KaTeX output with its MathML copy is in every page; no page runs KaTeX itself."""
    site: Path = built_site.path
    formulas = 0
    for page in rv.pages(site):
        text = page.read_text(encoding="utf-8")
        name = page.relative_to(site).as_posix()
        assert not re.search(r"<script[^>]+katex|auto-render", text), name
        katex = text.count('<span class="katex">')
        assert text.count('<span class="katex-mathml"><math') == katex, name
        formulas += katex
    assert formulas > 1000
