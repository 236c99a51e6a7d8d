"""Issue 22: survivors of the site layer's mutation sample, helper siteB.

Kills ``fourbar_site.pack.x_assemble__mutmut_36`` (the contents list keeps the lectures when
there are appendices), ``fourbar_site.practice_block.x_html_block__mutmut_60`` (the submit
button is labelled as the lectures' prose names it), ``fourbar_site.providers``
``x_cli_reference__mutmut_75`` (with no commands the reference starts with ``fourbar`` itself),
``x_extrema__mutmut_22`` and ``x_verify_status__mutmut_18`` (a missing attribute's error names
what needs it), ``x_verify_status__mutmut_21`` (an item is found by its ``id``) and
``fourbar_site.registry.x__explorer__mutmut_17`` (an explorer opening in a pose outside the
range of motion stops the build; the range comes from the law of cosines).
"""

from __future__ import annotations

import importlib
import math
import re
import textwrap

import pytest
from bs4 import BeautifulSoup
from site_fixtures import ROOT, SiteError, cache, directives, pack, providers, registry

# importing site_fixtures put the site layer on the path
practice_block = importlib.import_module("fourbar_site.practice_block")

# --- pack.assemble ---------------------------------------------------------------------------


def test_contents_list_every_lecture_then_the_appendices():
    """With appendices, the contents list still has every lecture, in order, before a nested
    "Appendices" list of the appendix pages and the answers appendix."""
    answer = '<h2 id="e">E</h2><details><summary>Answer</summary><p>42</p></details>'
    lectures = [pack.Lecture("lectures/01-a/", "01-a", "One", "<p>1</p>"),
                pack.Lecture("lectures/02-b/", "02-b", "Two", answer)]
    appendix = [pack.Lecture("notation/", "notation", "Notation", "<p>n</p>")]
    soup = BeautifulSoup(pack.assemble(lectures, "print/", appendix), "html.parser")
    nav = soup.find("nav", class_="fb-pack-contents")
    top = nav.ul.find_all("li", recursive=False)
    assert [li.a["href"] for li in top[:2]] == ["#01-a", "#02-b"]
    assert [li.a.get_text() for li in top[:2]] == ["One", "Two"]
    assert len(top) == 3 and "fb-pack-appendices" in top[2]["class"]
    assert [a["href"] for a in top[2].ul.find_all("a")] == ["#notation", "#answers"]
    # every link of the contents has its target on the page
    for a in nav.find_all("a"):
        assert soup.find(id=a["href"][1:]) is not None, a["href"]


# --- practice_block.html_block ---------------------------------------------------------------


def test_practice_buttons_are_labelled_as_the_lecture_says():
    """Lecture 3's prose tells the reader to press "New problem" and "Check answers" (quoted,
    exact case); the block of the set it embeds has buttons with exactly those labels, and the
    answers form is submitted by "Check answers"."""
    prose = (ROOT / "lectures" / "03-velocity.md").read_text(encoding="utf-8")
    name = re.search(r"<!-- fourbar:practice (\S+) -->", prose)[1]
    quoted = re.findall(r'"([^"]+)" (?:draws|says)', prose)
    assert quoted == ["New problem", "Check answers"]
    soup = BeautifulSoup(practice_block.html_block(name, "lectures/03-velocity.md"),
                         "html.parser")
    labels = [b.get_text() for b in soup.find_all("button")]
    assert set(quoted) <= set(labels)
    submit = soup.find("form", class_="fbp-form").find("button", type="submit")
    assert submit.get_text() == "Check answers"


# --- providers.cli_reference -----------------------------------------------------------------


def test_cli_reference_without_commands_starts_with_fourbar_itself(tmp_path, monkeypatch):
    """A stand-in CLI with subcommands "a" and "b": asked for no command in particular, the
    reference is the top-level help (argparse's "usage: fourbar") and then each subcommand's."""
    pkg = tmp_path / "fourbar"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("", encoding="utf-8")
    (pkg / "cli.py").write_text(textwrap.dedent("""\
        import argparse

        def build_parser():
            parser = argparse.ArgumentParser(prog="fourbar", description="Top level.")
            sub = parser.add_subparsers(dest="command")
            sub.add_parser("a", description="Command a.")
            sub.add_parser("b", description="Command b.")
            return parser
        """), encoding="utf-8")
    monkeypatch.setattr(providers, "ROOT", tmp_path)
    pairs = providers.cli_reference([])
    assert [cmd for cmd, _ in pairs] == ["fourbar", "fourbar a", "fourbar b"]
    assert pairs[0][1].startswith("usage: fourbar") and "Top level." in pairs[0][1]
    assert "Command a." in pairs[1][1] and "Command b." in pairs[2][1]


# --- providers: what a missing attribute is needed for ---------------------------------------


def test_a_missing_extrema_function_names_the_tables_that_need_it(monkeypatch):
    """fourbar.extrema without ``extrema``: the error names Tables III/IV as the paper does."""
    import fourbar.extrema
    from fourbar import Linkage

    monkeypatch.delattr(fourbar.extrema, "extrema")
    with pytest.raises(SiteError, match=r"^Tables III/IV needs fourbar\.extrema\.extrema, which "
                                        r"does not exist$"):
        providers.extrema(Linkage(5.0, 6.0, 8.0, 2.0))


def test_a_missing_verify_report_names_the_errata_marks(monkeypatch):
    """fourbar.paper.verify without ``report``: the errata marks are what needs it."""
    from fourbar.paper import verify

    monkeypatch.delattr(verify, "report")
    with pytest.raises(SiteError, match=r"^errata marks needs fourbar\.paper\.verify\.report, "
                                        r"which does not exist$"):
        providers.verify_status("eq18")


# --- providers.verify_status -----------------------------------------------------------------


def test_verify_status_is_the_status_of_the_item_with_that_id(monkeypatch):
    """A stand-in report of three items: each id gives its own item's status (not the first
    item's), and an id not in the report gives None."""
    from fourbar.paper import verify

    items = [{"id": "eq3", "status": "verified"}, {"id": "eq18", "status": "erratum"},
             {"id": "table1.theta2", "status": "verified"}]
    monkeypatch.setattr(verify, "report", lambda: [dict(i) for i in items])
    assert providers.verify_status("eq18") == "erratum"
    assert providers.verify_status("eq3") == "verified"
    assert providers.verify_status("table1.theta2") == "verified"
    assert providers.verify_status("eq99") is None


# --- registry._explorer ----------------------------------------------------------------------


def _explorer(args: str, tmp_path) -> str:
    links = args.split()[:4]
    stem = "linkage-" + "-".join(links)
    ctx = registry.Context(page="lectures/01-x.md", cache=cache.BlockCache(tmp_path, "salt"),
                           prepared={"explorer": {stem: f"assets/{stem}.json"}})
    norm = registry.parse("explorer", args, "lectures/01-x.md:1")
    return registry.render_directive(directives.Directive("explorer", norm, ctx.page, 1), ctx)


def test_an_explorer_opening_outside_the_range_of_motion_stops_the_build(tmp_path):
    """Triple-rocker (7, 13, 8, 16): the diagonal d^2 = a1^2 + a4^2 - 2 a1 a4 cos(theta1) closes
    only while d <= a2 + a3 (law of cosines), so |theta1| <= acos((a1^2+a4^2-(a2+a3)^2) /
    (2 a1 a4)) = 127.38 deg. An explorer opening half a degree inside renders; half a degree
    outside is an error naming the range of motion."""
    a1, a2, a3, a4 = 7.0, 13.0, 8.0, 16.0
    limit = math.degrees(math.acos((a1**2 + a4**2 - (a2 + a3) ** 2) / (2 * a1 * a4)))
    assert limit == pytest.approx(127.38, abs=5e-3)
    inside, outside = f"{limit - 0.5:.2f}", f"{limit + 0.5:.2f}"
    html = _explorer(f"7 13 8 16 theta1={inside}", tmp_path / "a")
    assert "linkage-7-13-8-16" in html
    with pytest.raises(SiteError, match=r"outside the range of motion"):
        _explorer(f"7 13 8 16 theta1={outside}", tmp_path / "b")
