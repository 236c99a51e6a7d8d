"""Every kind of computed block rendered in-process through the registry, and checked.

The tables are compared cell by cell with the mpmath loop-closure oracle (the checks of
``test_published``, here on the block the site would publish, without a build), the
verification report with its own items, the figures, explorer data, exercises and CLI help
with what they must contain. Fast enough for the default run and for mutation testing.
"""

from __future__ import annotations

import json

import pytest
from site_fixtures import SiteError, cache, directives, providers, registry, render, values
from test_published import (
    check_table_1,
    check_table_3,
    check_table_4,
    table3_oracle,
    table4_oracle,
    table_cells,
)

from fourbar.paper import geometry


@pytest.fixture
def ctx(tmp_path) -> registry.Context:
    return registry.Context(page="lectures/06-x.md", cache=cache.BlockCache(tmp_path, "salt"))


def _render(ctx: registry.Context, kind: str, args: str) -> str:
    d = directives.Directive(kind, registry.parse(kind, args, "p.md:1"), ctx.page, 1)
    return registry.render_directive(d, ctx)


def test_table_1_block_is_the_true_configuration(ctx):
    html = _render(ctx, "table", "I")
    pose = geometry.pose((5, 6, 8, 2), 45.0, "minus")
    assert pose is not None
    (cells,) = table_cells(html, 1)
    check_table_1([("table 1 block", cells)], pose)
    # the paper misprints d_P13P12 (Table I): exactly that cell is marked, with its note
    assert html.count("fb-differs") == 1 and "the paper prints -29.1205" in html


def test_table_3_and_4_blocks_are_the_true_extrema(ctx):
    check_table_3([("table 3 block", c) for c in table_cells(_render(ctx, "table", "3"), 3)],
                  table3_oracle())
    t4 = _render(ctx, "table", "IV")
    check_table_4([("table 4 block", c) for c in table_cells(t4, 4)], table4_oracle())
    assert t4.count("fb-differs") == 2  # the two signs the paper prints the other way round
    assert 'class="fb-sep"' not in t4 and '<th scope="col"></th>' not in t4  # no empty column


def test_table_2_block_shows_both_conditions(ctx):
    html = _render(ctx, "table", "2")
    assert html.count('<th scope="row">\\(\\text{Condition ') == 2 and 'id="table-2"' in html


def test_equation_blocks(ctx):
    html = _render(ctx, "eq", "18")
    assert html.startswith('<div class="arithmatex fb-eq" id="eq-18">')
    assert html.endswith("\\tag{18}\\]</div>") and html.count("\\tag") == 1
    with pytest.raises(SiteError, match="no equation 'eq999'"):
        _render(ctx, "eq", "999")


def test_verification_block_counts_its_items(ctx):
    report = providers.verify_report()
    def verdict(it):
        return it.get("verdict", it["status"])

    shown = [it for it in report if verdict(it) != "verified"]
    verified = [it for it in report if verdict(it) == "verified"]
    errata = [it for it in report if verdict(it) == "erratum"]
    md = _render(ctx, "verify", "")
    assert md.startswith(f"{len(report)} items checked: {len(errata)} errata, ")
    assert md.splitlines()[0].endswith(f", {len(verified)} verified.")
    assert md.count('<div class="fb-erratum">') == len(shown)
    assert md.count("<tr id=") == len(verified)
    for it in shown:
        assert f"{{#{render._verify_anchor(it['id'])}}}" in md


def test_figure_data_through_the_cache(tmp_path):
    c = cache.BlockCache(tmp_path, "salt")
    data = registry.figure_data("fig1", c)
    assert data["svg"].lstrip().startswith(("<?xml", "<svg")) and data["alt"].strip()
    assert data["caption"].startswith("Fig. 1. ")
    assert registry.figure_data("fig1", c) == data and (c.hits, c.misses) == (1, 1)
    with pytest.raises(SiteError, match="names 0 figure functions"):
        registry.figure_data("fig99", c)


def test_figure_and_explorer_blocks_use_the_prepared_files(ctx):
    class File:
        def __init__(self, url: str) -> None:
            self.url = url

    ctx.prepared = {"figure": {"fig1": (File("../figures/fig1.svg"), "Alt <a>", "Cap")},
                    "explorer": {"linkage-5-6-8-2": File("../explorer/linkage-5-6-8-2.json")}}
    ctx.url = lambda f: f.url
    fig = _render(ctx, "figure", "fig1")
    assert fig == ('<figure class="fb-figure" id="fig1"><a class="fb-figure-open" '
                   'href="../figures/fig1.svg" title="Open the figure full size">'
                   '<img src="../figures/fig1.svg" alt="Alt &lt;a&gt;"></a>'
                   '<figcaption>Cap</figcaption></figure>')
    ex = _render(ctx, "explorer", "5 6 8 2 mode=plus theta1=45")
    assert 'data-src="../explorer/linkage-5-6-8-2.json" data-theta1="45"' in ex
    assert 'data-mode="plus"' in ex and "a = (5, 6, 8, 2)" in ex
    with pytest.raises(SiteError, match="was not prepared"):
        _render(ctx, "figure", "fig2")


def test_explorer_data(tmp_path):
    data = json.loads(registry.explorer_data((5.0, 6.0, 8.0, 2.0),
                                             cache.BlockCache(tmp_path, "s")))
    assert data["format"] == "fourbar-explorer/1" and data["linkage"] == [5, 6, 8, 2]
    assert data["grashof"] == "drag-link" and set(data["modes"]) == {"minus", "plus"}


def test_exercise_block_by_edition(tmp_path):
    public = registry.Context(page="p.md", cache=cache.BlockCache(tmp_path, "s"))
    teacher = registry.Context(page="p.md", cache=public.cache, edition="instructor")
    student = _render(public, "exercise", "velocity")
    worked = _render(teacher, "exercise", "velocity level=3")
    assert 'id="exercise-velocity"' in student and '??? success "Answers"' in student
    assert 'class="fb-solution"' not in student and 'class="fb-solution"' in worked
    ex = providers.exercise("velocity", 2)
    for i, (_, answer) in enumerate(ex.answers, 1):
        assert f"    {i}. {render._md_escape(answer)}" in student


def test_cli_block_shows_the_help(ctx):
    md = _render(ctx, "cli", "analyze")
    assert md.startswith("## `fourbar analyze`\n\n````text\nusage: fourbar analyze")
    with pytest.raises(SiteError, match="no subcommand nosuch"):
        _render(ctx, "cli", "nosuch")


def test_value_blocks_and_their_errors(ctx):
    assert _render(ctx, "value", "analyze(Linkage(5, 6, 8, 2), 45.0).omega[2] fmt=.4f") == (
        values.format_value(float(geometry.pose((5, 6, 8, 2), 45.0).omega[1]), ".4f"))
    with pytest.raises(SiteError, match="unknown name 'nosuch'"):
        _render(ctx, "value", "nosuch")


def test_coursepack_is_claimed_once(ctx):
    assert _render(ctx, "coursepack", "") == '<div class="fb-pack" id="fb-pack"></div>'
    other = registry.Context(page="other.md", cache=ctx.cache, state=ctx.state)
    with pytest.raises(SiteError, match=r"a second course pack \(the first is lectures/06-x"):
        _render(other, "coursepack", "")
