"""Issue 22: site-layer survivors of the seeded mutation sample (helper siteC).

Kills ``fourbar_site.render.x_explorer_html__mutmut_17`` (the explorer's ``data-a`` list),
``fourbar_site.render.x_scope_svg__mutmut_32`` (``aria-labelledby`` left pointing at an
unscoped id), ``fourbar_site.render.x_table_html__mutmut_33`` and ``__mutmut_85`` (stray text
in the header row and between the notes), ``fourbar_site.tables.x__in_mode__mutmut_17`` (the
error naming the missing mode) and ``fourbar_site.tables.x_table_4__mutmut_13`` (Table IV
computed at an input rate other than the one its caption states).

Generated HTML is parsed with Beautiful Soup and held to what its reader needs (explorer.js
splits ``data-a`` on commas; an ARIA reference must name an id of the document); Table IV's
rates are checked against Richardson finite differences of a circle-intersection pose.
"""

from __future__ import annotations

import importlib
import math

import pytest
from bs4 import BeautifulSoup, NavigableString
from site_fixtures import SiteError, render
from test_mutants_kinematics import derivs, points, sigma_of

tables = importlib.import_module("fourbar_site.tables")


def _soup(html: str) -> BeautifulSoup:
    return BeautifulSoup(html, "html.parser")


# --- render.explorer_html --------------------------------------------------------------------


def test_explorer_data_a_is_the_comma_separated_link_lengths():
    """explorer.js reads ``data-a`` as ``split(",").map(Number)``: every piece must be a number
    and together they must be the four link lengths, in order."""
    links = (5.0, 6.5, 8.0, 2.0)
    root = _soup(render.explorer_html("d.json", links, 45.0, "minus")).select_one(
        "div.fourbar-explorer")
    pieces = root["data-a"].split(",")
    assert [float(p) for p in pieces] == list(links)


# --- render.scope_svg ------------------------------------------------------------------------


def test_scoped_svg_aria_references_name_ids_of_the_svg():
    """After scoping, ``aria-labelledby`` and ``aria-describedby`` (as fourbar.content.svg_a11y
    writes them: one id each) must still name the title's and desc's (now prefixed) ids."""
    svg = ('<svg role="img" aria-labelledby="f-title" aria-describedby="f-desc">'
           '<title id="f-title">T</title><desc id="f-desc">D</desc></svg>')
    root = _soup(render.scope_svg(svg, "ex-q")).svg
    ids = {t["id"] for t in root.find_all(id=True)}
    assert ids == {"ex-q-f-title", "ex-q-f-desc"}
    assert root["aria-labelledby"] == "ex-q-f-title"
    assert root["aria-describedby"] == "ex-q-f-desc"


# --- render.table_html -----------------------------------------------------------------------


def _two_differing() -> tables.Table:
    """A Table-IV-like layout (separator "="), two cells per row, both differing from print."""
    row = [tables.Cell("x1", "x_1", 1.0, "2.0000"), tables.Cell("x2", "x_2", 3.0, "4.0000")]
    return tables.Table(4, "C.", [row], separator="=")


def _only_tags(tag) -> bool:
    return all(not (isinstance(ch, NavigableString) and ch.strip()) for ch in tag.children)


def test_table_header_row_holds_only_header_cells_matching_the_body():
    """With a separator column the header has, per pair, Parameter, an empty cell and Value:
    as many header cells as body cells, and no text outside them."""
    soup = _soup(render.table_html(_two_differing()))
    head = soup.select_one("thead tr")
    body = soup.select_one("tbody tr")
    assert _only_tags(head)
    assert [th.get_text() for th in head.find_all("th")] == ["Parameter", "", "Value"] * 2
    assert len(head.find_all("th")) == len(body.find_all(["th", "td"]))


def test_table_notes_list_holds_only_its_items():
    """Two cells differ: the notes list has exactly two items, quoting the printed 2.0000 and
    4.0000, with no text between them (an ``<ol>`` may only contain ``<li>``)."""
    ol = _soup(render.table_html(_two_differing())).select_one("ol.fb-table-notes")
    assert _only_tags(ol)
    items = ol.find_all("li", recursive=False)
    assert [li["id"] for li in items] == ["table-4-note-1", "table-4-note-2"]
    assert ol.get_text() == "".join(li.get_text() for li in items)
    assert "2.0000" in items[0].get_text() and "4.0000" in items[1].get_text()


# --- tables._in_mode / table_4 ---------------------------------------------------------------


def test_missing_mode_error_names_the_mode():
    """Extrema without the paper's mode: the error names the mode that is missing."""
    ext = {"modes": [{"mode": "plus", "alpha4_extrema": []}]}
    with pytest.raises(SiteError, match="no mode 'minus'"):
        tables._in_mode(ext, "alpha4_extrema")


def test_table_4_is_computed_at_the_input_rate_of_its_caption(monkeypatch):
    """With the example's input rate set to 4 rad/s, Table IV's caption says 4 and its
    omega4 = theta4'(theta1) * 4, alpha4 = theta4''(theta1) * 16 (constant input rate), the
    derivatives by Richardson differences of the circle-intersection pose in mode "minus".
    The difference derivatives are good to ~1e-9 relative here (measured; far from dead
    centres), so 1e-6 relative is a safe margin; the mutant's default 10 rad/s is off by 2.5x."""
    omega1 = 4.0
    monkeypatch.setattr(tables, "EXAMPLE_OMEGA1", omega1)
    t = tables.table_4()
    assert "= 4 rad/s" in t.caption
    a = tables.EXAMPLE
    cols = [{c.key[:-1]: c.computed for c in (r[j] for r in t.rows)} for j in (0, 1)]
    for col in cols:
        t1 = math.radians(col["theta1_crit"])
        branch = next(s for s in (1, -1) if sigma_of(a, *points(a, t1, s), 1) == -1)
        _, d1, d2, _ = derivs(a, t1, branch)
        assert col["omega4_crit"] == pytest.approx(d1[3] * omega1, rel=1e-6)
        assert col["alpha4_max"] == pytest.approx(d2[3] * omega1**2, rel=1e-6)
