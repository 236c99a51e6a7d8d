"""The site: strict build, links and anchors, other hosts, determinism, computed blocks.

The directive and renderer unit tests at the top are fast; everything that needs a build is
marked slow and shares one build per test run (``site_fixtures.built_site``).
"""

from __future__ import annotations

import datetime as dt
import filecmp
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from site_fixtures import (
    ROOT,
    SOURCE_DATE_EPOCH,
    BuiltSite,
    Cell,
    SiteError,
    Table,
    build_site,
    check_site,
    cold_site,
    directed_distance,
    directives,
    lecture_pages,
    render,
    shared_build,
    snapshot_book,
    values,
)


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)

# --- directives (fast) -------------------------------------------------------------------


def _echo(d: directives.Directive) -> str:
    return f"[{d.kind}|{d.args}]"


def test_block_directive_keeps_indentation_and_gets_blank_lines():
    text = "!!! note\n    <!-- fourbar:eq 18 -->\n    after"
    out = directives.expand(text, "p.md", _echo)
    assert out == "!!! note\n\n    [eq|18]\n\n    after"


def test_inline_values_are_replaced_in_place_even_in_math():
    text = r"\(x = <!-- fourbar:value a.b fmt=.2f -->^\circ\) and <!-- fourbar:value c -->."
    expected = r"\(x = [value|a.b fmt=.2f]^\circ\) and [value|c]."
    assert directives.expand(text, "p.md", _echo) == expected


def test_directives_in_code_are_left_alone():
    text = "```markdown\n<!-- fourbar:nonsense -->\n```\nsee `<!-- fourbar:eq 1 -->` here"
    assert directives.expand(text, "p.md", _echo) == text


REGION_TEXT = """\
!!! question "Exercise 1.1"
    Question.

    <!-- fourbar:instructor -->
    ??? example "Worked solution"
        Step <!-- fourbar:value x -->.
    <!-- fourbar:end -->

After <!-- fourbar:value y -->."""


def test_instructor_regions_are_dropped_unevaluated_from_the_public_edition():
    calls: list[str] = []

    def render(d: directives.Directive) -> str:
        calls.append(d.args)
        return f"[{d.args}]"

    out = directives.expand(REGION_TEXT, "p.md", render)
    assert out == '!!! question "Exercise 1.1"\n    Question.\n\n\nAfter [y].'
    assert calls == ["y"]  # the directive inside the region was never evaluated
    assert [d.args for d in directives.edition_directives(REGION_TEXT, "p.md", False)] == ["y"]


def test_instructor_regions_are_kept_and_marked_in_the_instructor_edition():
    out = directives.expand(REGION_TEXT, "p.md", _echo, instructor=True)
    assert out == (
        '!!! question "Exercise 1.1"\n    Question.\n\n'
        '\n    <div class="fb-solution fb-worked">\n\n'
        '    ??? example "Worked solution"\n        Step [value|x].\n'
        '\n    </div>\n\n\nAfter [value|y].')
    kinds = [d.kind for d in directives.edition_directives(REGION_TEXT, "p.md", True)]
    assert kinds == ["value", "value"]


def test_instructor_region_renders_as_a_solution_block():
    import markdown

    md = markdown.Markdown(extensions=["admonition", "pymdownx.details", "md_in_html"])
    text = directives.expand(REGION_TEXT, "p.md", _echo, instructor=True)
    html = md.convert(text)
    assert re.search(r'<div class="fb-solution fb-worked">', html), html
    assert "markdown=" not in html  # invalid HTML (the Nu Html Checker's error)
    assert html.index("fb-worked") < html.index("<summary>Worked solution</summary>")
    assert html.index('<div class="admonition question">') < html.index("fb-worked")
    assert "fourbar" not in markdown.markdown(directives.expand(REGION_TEXT, "p.md", _echo))


@pytest.mark.parametrize(
    "text, message",
    [
        ("a\n<!-- fourbar:instructor -->\nb", "p.md:2: fourbar:instructor is never closed"),
        ("a\n\n<!-- fourbar:end -->", "p.md:3: fourbar:end without a fourbar:instructor"),
        ("<!-- fourbar:instructor -->\n<!-- fourbar:instructor -->\n<!-- fourbar:end -->\n"
         "<!-- fourbar:end -->", "p.md:2: fourbar:instructor inside the instructor region "
         "opened at line 1"),
        ("<!-- fourbar:instructor -->\n<!-- fourbar:end solution -->",
         "p.md:2: fourbar:end takes nothing or 'instructor', got 'solution'"),
        ("<!-- fourbar:instructor now -->\n<!-- fourbar:end -->",
         "p.md:1: fourbar:instructor takes no arguments"),
        ("x <!-- fourbar:instructor -->\n<!-- fourbar:end -->",
         "p.md:1: fourbar:instructor must be alone on its line"),
    ],
)
def test_bad_instructor_regions_stop_the_build(text, message):
    for instructor in (False, True):
        with pytest.raises(SiteError) as exc:
            directives.expand(text, "p.md", _echo, instructor=instructor)
        assert str(exc.value).startswith(message), str(exc.value)


def test_instructor_region_end_may_name_the_region():
    text = "<!-- fourbar:instructor -->\nx\n<!-- fourbar:end instructor -->\ny"
    assert directives.expand(text, "p.md", _echo) == "y"
    fenced = "```markdown\n<!-- fourbar:instructor -->\n```\n"
    assert directives.expand(fenced, "p.md", _echo) == fenced  # documented, not a region


def test_table_numbers_accept_roman_numerals():
    out = directives.expand("<!-- fourbar:table III -->", "p.md", _echo)
    assert out.strip() == "[table|3]"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("<!-- fourbar:eqn 18 -->", "unknown fourbar directive 'eqn'"),
        ("<!-- fourbar:eq 18 19 -->", "bad arguments for fourbar:eq"),
        ("<!-- fourbar:table 5 -->", "bad arguments for fourbar:table"),
        ("text <!-- fourbar:eq 18 -->", "must be alone on its line"),
        ("<!-- fourbar eq 18 -->", "malformed fourbar directive"),
        ("<!-- fourbar:value -->", "needs an expression"),
        ("<!-- fourbar:explorer 5 6 8 -->", "bad arguments for fourbar:explorer"),
        ("<!-- fourbar:explorer 5 6 8 2 mode=up -->", "bad arguments for fourbar:explorer"),
        ("<!-- fourbar:explorer 5 6 8 2 theta1=4x -->", "bad arguments for fourbar:explorer"),
        ("<!-- fourbar:explorer 5 6 8 2 mode=plus mode=minus -->", "gives an option twice"),
        ("<!-- fourbar:exercise Velocity -->", "bad arguments for fourbar:exercise"),
        ("<!-- fourbar:exercise velocity level=9 -->", "bad arguments for fourbar:exercise"),
        ("<!-- fourbar:coursepack all -->", "bad arguments for fourbar:coursepack"),
        ("see <!-- fourbar:explorer 5 6 8 2 -->", "must be alone on its line"),
    ],
)
def test_bad_directives_name_page_and_line(text, message):
    with pytest.raises(SiteError, match=re.escape(message)) as exc:
        directives.expand("first line\n" + text, "lectures/x.md", _echo)
    assert str(exc.value).startswith("lectures/x.md:2: ")


def test_explorer_and_exercise_arguments():
    out = directives.expand("<!-- fourbar:explorer 5 6.5 8  2 mode=plus theta1=-30.5 -->",
                            "p.md", _echo)
    assert out.strip() == "[explorer|5 6.5 8 2 mode=plus theta1=-30.5]"
    ea = directives.explorer_args("5 6.5 8 2 mode=plus theta1=-30.5")
    assert ea == directives.ExplorerArgs((5.0, 6.5, 8.0, 2.0), -30.5, "plus")
    assert ea.stem == "linkage-5-6.5-8-2"
    assert directives.explorer_args("5 6 8 2") == directives.ExplorerArgs(
        (5.0, 6.0, 8.0, 2.0), None, "minus")
    assert directives.exercise_args("instant-centres") == ("instant-centres", 2)
    assert directives.exercise_args("velocity level=3") == ("velocity", 3)


def test_explorer_mount_point():
    out = render.explorer_html("../assets/explorer/linkage-5-6-8-2.json", (5.0, 6.0, 8.0, 2.0),
                               45.0, "minus")
    assert ('<div class="fourbar-explorer" data-src="../assets/explorer/linkage-5-6-8-2.json" '
            'data-theta1="45" data-mode="minus"') in out
    assert "fb-print-only" in out
    assert "data-theta1" not in render.explorer_html("x.json", (5, 6, 8, 2), None, "plus")


def test_inlined_svg_ids_are_scoped_and_metadata_dropped():
    svg = ('<svg xmlns="http://www.w3.org/2000/svg"><metadata><rdf:RDF xmlns:dc='
           '"http://purl.org/dc/elements/1.1/"/></metadata><clipPath id="p1"/><g id="p1x" '
           'clip-path="url(#p1)"><use xlink:href="#p1x"/></g></svg>')
    out = render.scope_svg(svg, "ex-a")
    assert "purl.org" not in out and "<metadata>" not in out
    assert 'id="ex-a-p1"' in out and 'url(#ex-a-p1)' in out and 'id="ex-a-p1x"' in out
    assert 'href="#ex-a-p1x"' in out


def test_exercise_block_hides_answers_and_adds_solution_only_when_given():
    student = "### Exercise: X\n\n<div class=\"figure\">\n<svg><g id=\"a\"/></svg></div>\n\n1. Q?"
    pub = render.exercise_markdown("x", student, [("Q?", "20.5445°")], None)
    assert '??? success "Answers"\n\n    1. 20.5445°' in pub
    assert 'id="ex-x-a"' in pub and "fb-solution" not in pub
    ins = render.exercise_markdown("x", student, [("Q?", "20.5445°")], "#### Solution\n\n1. Step")
    assert '<div class="fb-solution" markdown="1">' in ins and "1. Step" in ins


def test_course_pack_rebases_links_and_scopes_ids():
    from fourbar_site import pack

    assert pack.stem_of("lectures/03-velocity.md") == "03-velocity"
    assert pack.stem_of("lectures/index.md") == "lectures"
    lec = pack.Lecture(
        "lectures/04-instant-centres/", "04-instant-centres", "4. Instant centres",
        '<h1 id="t">T</h1><a href="#eq-21">a</a><a href="../03-velocity/#eq-18">b</a>'
        '<img src="../../figures/fig2.svg"><div data-src="../../assets/explorer/l.json"></div>'
        '<a href="../../reference/api/#x">c</a><a href="https://example.org/">d</a>'
        '<input id="__tabbed_1_1" name="__tabbed_1"><label for="__tabbed_1_1"></label>'
        '<svg><clipPath id="c"/><g clip-path="url(#c)"/></svg>')
    out = pack.rebase(lec, "print/", {"lectures/03-velocity/": "03-velocity",
                                      lec.url: lec.stem})
    assert 'id="04-instant-centres--t"' in out
    assert 'href="#04-instant-centres--eq-21"' in out
    assert 'href="#03-velocity--eq-18"' in out
    assert 'src="../figures/fig2.svg"' in out and 'data-src="../assets/explorer/l.json"' in out
    assert 'href="../reference/api/#x"' in out and 'href="https://example.org/"' in out
    assert 'name="04-instant-centres--__tabbed_1"' in out
    assert 'for="04-instant-centres--__tabbed_1_1"' in out
    assert "url(#04-instant-centres--c)" in out
    whole = pack.assemble([lec], "print/")
    assert '<section class="fb-pack-lecture" id="04-instant-centres">' in whole
    assert '<a href="#04-instant-centres">4. Instant centres</a>' in whole


def test_a_failing_computation_stops_with_its_location():
    def boom(d):
        raise ZeroDivisionError("division by zero")

    with pytest.raises(SiteError, match=r"^p\.md:1: fourbar:eq '3' failed: ZeroDivisionError"):
        directives.expand("<!-- fourbar:eq 3 -->", "p.md", boom)


# --- values (fast) -----------------------------------------------------------------------


def test_value_evaluator_allows_the_api_subset_only():
    names = {"f": lambda x, y=1: {"k": (x + y, 2)}}
    assert values.evaluate("f(2, y=3)['k'][0] * 2", names) == 10
    for bad in ("__import__('os')", "f.__class__", "[x for x in (1,)]", "open('x')", "lambda: 1"):
        with pytest.raises(SiteError):
            values.evaluate(bad, names)


def test_value_formatting():
    assert values.split_format("a.b[1, 2] fmt=.2f") == ("a.b[1, 2]", ".2f")
    assert values.split_format("a.b") == ("a.b", ".4f")
    assert values.format_value(1.0657, ".2f") == "1.07"
    assert values.format_value(-0.00001, ".4f") == "0.0000"
    assert values.format_value(float("inf"), ".4f") == "∞"
    assert values.format_value("drag-link", ".4f") == "drag-link"
    with pytest.raises(SiteError):
        values.format_value(float("nan"), ".4f")
    with pytest.raises(SiteError):
        values.format_value(None, ".4f")


def test_page_names_join_the_base_names_and_shadow_them():
    from fourbar_site import providers

    names = providers.value_namespace("lectures/01-the-planar-4r.md")
    assert "analyze" in names and "example_grashof" in names
    # 5 + 6 - (2 + 8): the paper's example is Grashof by a margin of one length unit
    assert values.evaluate("example_grashof_margin", names) == 1.0
    assert values.evaluate("-example_grashof_margin", names) == -1.0
    assert "example_grashof" not in providers.value_namespace("index.md")  # docs/: no names
    assert "example_grashof" not in providers.value_namespace()


def test_page_names_shadow_base_names(monkeypatch):
    from fourbar_site import providers

    monkeypatch.setattr(providers, "page_values", lambda page: {"analyze": 2.5})
    assert values.evaluate("analyze", providers.value_namespace("lectures/03-x.md")) == 2.5


def test_a_value_cache_key_names_its_page():
    a = directives.Directive("value", "x fmt=.2f", "lectures/03-velocity.md", 4)
    b = directives.Directive("value", "x fmt=.2f", "lectures/04-instant-centres.md", 4)
    assert a.key() != b.key() and "03-velocity" in a.key()
    eq = directives.Directive("eq", "18", "lectures/03-velocity.md", 4)
    assert eq.key() == directives.Directive("eq", "18", "other.md", 9).key()


def test_long_value_expressions_are_listed_with_page_line_and_module():
    short = "x" * values.MAX_LECTURE_EXPRESSION
    text = (f"a <!-- fourbar:value {short} fmt=.2f -->\n\n"
            f"b <!-- fourbar:value {short}y -->\n```\n<!-- fourbar:value {short}zz -->\n```\n")
    found = [str(e) for e in values.long_expressions(text, "lectures/03-velocity.md")]
    assert found == [
        "lectures/03-velocity.md:3: fourbar:value expression of 81 characters (limit 80): "
        "name it in fourbar/content/book/lecture03.py and write its name here"]
    assert "overview.py" in str(values.too_long(short + "y", "w", "lectures/index.md"))
    assert values.too_long(short, "w", "lectures/index.md") is None


def test_no_lecture_value_expression_is_over_80_characters():
    found = [str(err) for md in sorted((ROOT / "lectures").rglob("*.md"))
             for err in values.long_expressions(md.read_text(encoding="utf-8"),
                                                md.relative_to(ROOT).as_posix())]
    assert found == [], f"{len(found)} long expressions, first: {found[:3]}"


def test_format_value_keeps_every_sign_but_a_zero_s():
    """Issue 22: a formatter that rewrote ``-0.xxx`` would print wrong signs in the book."""
    assert values.format_value(-0.2532, ".4f") == "-0.2532"
    assert values.format_value(-0.99996, ".4f") == "-1.0000"
    assert values.format_value(-0.00005, ".4f") == "-0.0001"  # rounds away from zero: kept
    assert values.format_value(-0.000049, ".4f") == "0.0000"
    assert values.format_value(-3, ".4f") == "-3"  # integers exactly, whatever the spec
    assert values.format_value(float("-inf"), ".4f") == "-∞"
    import numpy as np

    assert values.format_value(np.float64(-0.5), ".2f") == "-0.50"
    assert values.format_value(np.array(-1.25), ".1f") == "-1.2"  # 0-d array; half to even
    with pytest.raises(SiteError, match="not a number or text"):
        values.format_value(np.array([1.0, 2.0]), ".4f")
    with pytest.raises(SiteError, match="computed True"):
        values.format_value(True, ".4f")


def test_table_cells_round_to_the_printed_decimals_or_four():
    """Issue 22: a cell without printed text (or with a non-numeric one) has 4 decimals."""
    assert render.cell_text(Cell("x", "x", 1.06574, None)) == ("1.0657", None)
    assert render.cell_text(Cell("x", "x", -3.14159, "∞")) == ("-3.1416", "∞")  # no digits
    assert render.cell_text(Cell("x", "x", 1.06574, "1.07")) == ("1.07", "1.07")
    assert render.cell_text(Cell("x", "x", -0.00004, "0.0000")) == ("0.0000", "0.0000")
    assert render.cell_text(Cell("x", "x", float("inf"), "∞")) == ("∞", "∞")
    # angles compare modulo 360, shown in the printed range: (-180, 180] if printed negative
    angle = {"unit": "°", "kind": "angle"}
    assert render.cell_text(Cell("t", "t", 205.6864, "-154.3136°", **angle))[0] == "-154.3136"
    assert render.cell_text(Cell("t", "t", -154.3136, "205.6864°", **angle))[0] == "205.6864"
    assert render.cell_text(Cell("t", "t", 540.0, "-1.0000°", **angle))[0] == "180.0000"
    assert render.cell_text(Cell("t", "t", 720.00001, "0.0000°", **angle))[0] == "0.0000"


@pytest.mark.parametrize("deg, wrapped", [
    (180.0, 180.0), (-180.0, 180.0), (540.0, 180.0), (-540.0, 180.0), (190.0, -170.0),
    (-190.0, 170.0), (0.0, 0.0), (360.0, 0.0), (-179.5, -179.5), (179.5, 179.5),
    (900.25, -179.75),
])
def test_wrap180_maps_into_minus_180_exclusive_to_180_inclusive(deg, wrapped):
    from fourbar_site.tables import _wrap180

    assert _wrap180(deg) == pytest.approx(wrapped, abs=1e-12)
    assert -180.0 < _wrap180(deg) <= 180.0


# --- renderers (fast) --------------------------------------------------------------------


def test_equation_block_has_tag_and_anchor():
    out = render.equation_html("18", r"\frac{a<b}{c} & d")
    assert 'id="eq-18"' in out and r"\tag{18}\]" in out
    assert r"\frac{a&lt;b}{c} &amp; d" in out  # escaped for HTML, unescaped by the browser
    assert render.equation_html("3", r"x = 1 \tag{3}") == render.equation_html("3", "x = 1")
    assert r"\tag" not in render.equation_html("coef", "A = A_1 A_2")
    with pytest.raises(SiteError):
        render.equation_html("3", r"x \tag{4}")
    with pytest.raises(SiteError):
        render.equation_html("3", r"x \label{a}")


def test_table_marks_cells_that_differ_from_the_paper():
    rows = [[Cell("a1", "a_1", 5.0, "5"), Cell("d", "d", -29.13681, "-29.1205")],
            [Cell("t", r"\theta_1", 205.6864, "-154.3136°", unit="°", kind="angle"),
             Cell("p", "P", float("inf"), "∞")]]
    out = render.table_html(Table(1, "Caption.", rows))
    assert out.count("fb-differs") == 1  # only d differs; the angle agrees mod 360
    assert "-29.1368" in out and "the paper prints -29.1205" in out
    assert "-154.3136°" in out and ">∞<" in out
    assert 'id="table-1-note-1"' in out and 'href="#table-1-note-1"' in out


def test_directed_distance_follows_the_positive_x_convention():
    # Table I's sign convention: d_P13P14 with P13 = (32.4571, 0), P14 = (0, 0) is negative.
    assert directed_distance((32.4571, 0.0), (0.0, 0.0)) == pytest.approx(-32.4571)
    assert directed_distance((0.0, 0.0), (3.0, 4.0)) == pytest.approx(5.0)
    assert directed_distance((0.0, 4.0), (0.0, 0.0)) == pytest.approx(-4.0)  # vertical: +y
    assert directed_distance(None, (0.0, 0.0)) == float("inf")


# --- the checker itself (fast) ------------------------------------------------------------


SVG_NS = "http://www.w3.org/2000/svg"
SVG_FILE = (
    '<?xml version="1.0"?>\n<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN"\n'
    '  "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">\n'
    f'<svg xmlns:xlink="http://www.w3.org/1999/xlink" xmlns="{SVG_NS}">BODY</svg>'
)


def _mini_site(tmp_path: Path, page: str, css: str = "", js: str = "", svg: str = "") -> Path:
    (tmp_path / "a").mkdir()
    (tmp_path / "index.html").write_text('<p id="top">home</p><a href="a/#x">a</a>')
    (tmp_path / "a" / "index.html").write_text(page)
    (tmp_path / "s.css").write_text(css)
    (tmp_path / "s.js").write_text(js)
    (tmp_path / "f.svg").write_text(SVG_FILE.replace("BODY", svg))
    (tmp_path / "d.json").write_text("{}")
    return tmp_path


def test_check_site_accepts_a_clean_site(tmp_path):
    site = _mini_site(tmp_path, '<h2 id="x">x</h2><a href="../#top">home</a>'
                      f'<svg xmlns="{SVG_NS}" xmlns:xlink="http://www.w3.org/1999/xlink"></svg>'
                      '<div data-src="../d.json"></div>',
                      css="/* https://fontawesome.com */ .a{background:url(data:,AA)}",
                      js=f'var ns = "{SVG_NS}"; document.createElementNS(\'{SVG_NS}\', "g");',
                      svg='<g id="a"><use xlink:href="#a"/></g>')
    assert check_site(site) == []


@pytest.mark.parametrize(
    ("page", "css", "js", "expected"),
    [
        ('<a href="../#nowhere">x</a><h2 id="x"></h2>', "", "", "missing anchor"),
        ('<a href="../missing/">x</a><h2 id="x"></h2>', "", "", "missing file"),
        ('<img src="https://cdn.example.com/i.png"><h2 id="x"></h2>', "", "", "another host"),
        ('<link href="//fonts.example.com/a.css"><h2 id="x"></h2>', "", "", "another host"),
        ('<a href="https://example.com/">x</a><h2 id="x"></h2>', "", "", "another host"),
        ('<h2 id="x"></h2>', "@import 'https://fonts.example.com/x.css';", "", "another host"),
        ('<h2 id="x"></h2>', ".a{background:url(missing.png)}", "", "missing file"),
        ('<h2 id="x"></h2>', "", 'fetch("https://api.example.com/x")', "another host"),
        ('<h2 id="x"></h2><script>fetch("https://t.example/x")</script>', "", "", "another host"),
        # the SVG namespace name is allowed as a namespace name only, never as a fetched URL
        ('<h2 id="x"></h2>', "", f'fetch("{SVG_NS}")', "another host"),
        ('<h2 id="x"></h2>', "", f'var u = "{SVG_NS}/icons.svg";', "another host"),
        (f'<img src="{SVG_NS}"><h2 id="x"></h2>', "", "", "another host"),
        (f'<div data-src="{SVG_NS}"></div><h2 id="x"></h2>', "", "", "another host"),
        ('<div data-src="../missing.json"></div><h2 id="x"></h2>', "", "", "missing file"),
        ('<svg xmlns:dc="http://purl.org/dc/elements/1.1/"></svg><h2 id="x"></h2>', "", "",
         "another host"),
        ('<h2 id="x" title="see https://example.org/"></h2>', "", "", ""),
    ],
)
def test_check_site_finds_each_kind_of_problem(tmp_path, page, css, js, expected):
    problems = check_site(_mini_site(tmp_path, page, css, js))
    if not expected:  # a URL inside ordinary text of an attribute is not a reference
        assert problems == []
        return
    assert len(problems) == 1 and expected in problems[0], problems


@pytest.mark.parametrize("body", [f'<image href="{SVG_NS}"/>', '<image href="https://e.org/i.png"/>',
                                  '<style>@import url(https://fonts.example.com/f.css);</style>'])
def test_check_site_svg_urls_outside_namespaces(tmp_path, body):
    problems = check_site(_mini_site(tmp_path, '<h2 id="x"></h2>', svg=body))
    assert len(problems) == 1 and "SVG names another host" in problems[0], problems


# --- a build that must fail (fast enough: about a second) --------------------------------


def test_a_bad_directive_fails_the_build_with_a_clear_message(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "lectures").mkdir()
    (tmp_path / "docs" / "index.md").write_text("# Home\n")
    (tmp_path / "lectures" / "x.md").write_text("# X\n\nText.\n\n<!-- fourbar:eqn 18 -->\n")
    hooks = ROOT / "scripts" / "site" / "hooks.py"
    (tmp_path / "mkdocs.yml").write_text(textwrap.dedent(f"""\
        site_name: t
        hooks: [{hooks}]
        nav: [index.md, lectures/x.md]
        """))
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode != 0
    assert "lectures/x.md:5: unknown fourbar directive 'eqn'" in proc.stderr


def test_a_lecture_writes_its_named_values(tmp_path):
    """A lecture page shows its module's named value; a docs page cannot see it."""
    (tmp_path / "docs").mkdir()
    (tmp_path / "lectures").mkdir()
    (tmp_path / "docs" / "index.md").write_text("# Home\n")
    (tmp_path / "lectures" / "01-x.md").write_text(
        "# X\n\nMargin <!-- fourbar:value example_grashof_margin fmt=.1f -->, "
        "class <!-- fourbar:value example_grashof -->.\n")
    hooks = ROOT / "scripts" / "site" / "hooks.py"
    (tmp_path / "mkdocs.yml").write_text(textwrap.dedent(f"""\
        site_name: t
        hooks: [{hooks}]
        nav: [index.md, lectures/01-x.md]
        """))
    env = {"FOURBAR_SITE_CACHE_DIR": str(tmp_path / "cache")}
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, check=False,
                          env={**__import__("os").environ, **env})
    assert proc.returncode == 0, proc.stderr[-2000:]
    html = (tmp_path / "site" / "lectures" / "01-x" / "index.html").read_text(encoding="utf-8")
    assert "Margin 1.0, class drag-link." in html
    (tmp_path / "docs" / "index.md").write_text("<!-- fourbar:value example_grashof -->\n")
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120, check=False,
                          env={**__import__("os").environ, **env})
    assert proc.returncode != 0 and "index.md:1: fourbar:value: unknown name" in proc.stderr


def test_a_key_file_among_the_sources_stops_the_build(tmp_path):
    """Issue 12.5: an assignment's answer key copied into docs/ is never published."""
    from assign_helpers import strong

    seed = tmp_path / "course.seed"
    seed.write_text(strong("site-key") + "\n", encoding="ascii")
    seed.chmod(0o600)
    out = tmp_path / "hw"
    gen = subprocess.run([sys.executable, "-m", "fourbar", "assignment", "--count", "1",
                          "--seed-file", str(seed), "--out", str(out), "--no-progress"],
                         capture_output=True, text=True, timeout=300, check=False)
    assert gen.returncode == 0, gen.stderr
    book = tmp_path / "book"
    (book / "docs" / "hw1").mkdir(parents=True)
    (book / "lectures").mkdir()
    (book / "docs" / "index.md").write_text("# Home\n")
    (book / "docs" / "hw1" / "answers.json").write_bytes(
        (out / "key" / "answers.json").read_bytes())
    hooks = ROOT / "scripts" / "site" / "hooks.py"
    (book / "mkdocs.yml").write_text(textwrap.dedent(f"""\
        site_name: t
        hooks: [{hooks}]
        nav: [index.md]
        """))
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict"], cwd=book,
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode != 0
    assert "private assignment files among the book's sources" in proc.stderr
    assert "answers.json" in proc.stderr
    assert not (book / "site" / "hw1" / "answers.json").exists()


# --- the built site (slow: one build per run) --------------------------------------------


@pytest.mark.slow
def test_strict_build_has_no_warnings(built_site):
    assert "WARNING" not in built_site.log
    assert "ERROR" not in built_site.log


@pytest.mark.slow
def test_links_anchors_and_no_other_host(built_site):
    assert check_site(built_site.path) == []


@pytest.mark.slow
def test_every_lecture_is_a_page_of_the_site(built_site):
    pages = lecture_pages(built_site.path)
    assert len(pages) >= 7
    for page in pages:
        assert page.is_file(), page


@pytest.mark.slow
def test_computed_blocks_are_in_the_pages(built_site):
    """Every directive of every lecture produced its block: anchors, tags, tables, figures."""
    for md, page in zip(sorted((ROOT / "lectures").rglob("*.md")), lecture_pages(built_site.path),
                        strict=True):
        html = page.read_text(encoding="utf-8")
        assert "fourbar:" not in html, f"{page}: an unexpanded directive"
        for _, _, d in directives.iter_directives(md.read_text(encoding="utf-8"), md.name):
            if d.kind == "eq":
                assert f'id="eq-{d.args}"' in html
                assert (f"\\tag{{{d.args}}}" in html) is d.args.isdigit()  # only numbers tagged
            elif d.kind == "table":
                assert f'id="table-{d.args}"' in html
            elif d.kind == "figure":
                m = re.search(
                    rf'<figure class="fb-figure" id="{d.args}">(?:<a [^>]*>)?<img src="([^"]+)" '
                    r'alt="([^"]+)"',
                    html,
                )
                assert m, f"{page}: figure {d.args}"
                assert (page.parent / m[1]).resolve().is_file()


@pytest.mark.slow
def test_lecture_pages_are_small(built_site):
    """Each lecture page with the files it links (styles, scripts, images, explorer data) is
    under 1 MB on the wire as a compressing host (GitHub Pages, any gzip-enabled server) sends
    it, and under 1.5 MB uncompressed (a plain ``python -m http.server``)."""
    import gzip

    site = built_site.path
    for page in lecture_pages(site):
        html = page.read_text(encoding="utf-8")
        refs = set(re.findall(r'(?:src|href)="([^"#?]+\.(?:css|js|svg|png|json))"', html))
        files = [page, *((page.parent / r).resolve() for r in sorted(refs))]
        raw = sum(f.stat().st_size for f in files)
        wire = sum(len(gzip.compress(f.read_bytes(), 6, mtime=0)) for f in files)
        assert wire < 1_000_000, f"{page}: {wire} bytes gzip-compressed"
        assert raw < 1_500_000, f"{page}: {raw} bytes uncompressed"


@pytest.mark.slow
def test_two_builds_are_byte_identical(tmp_path_factory):
    """A warm (cached) rebuild gives the same bytes as a cold build, sitemap included.

    All three builds read one private snapshot of the sources and write to directories (and a
    cache) of their own: the checkout may be edited while the tests run, and other workers'
    builds share nothing with these."""
    book = snapshot_book(tmp_path_factory.mktemp("book"))
    cache = tmp_path_factory.mktemp("cache")
    sites = [tmp_path_factory.mktemp(name) / "site" for name in ("cold", "warm1", "warm2")]
    logs = []
    for dest, env in zip(sites, ({"FOURBAR_SITE_CACHE": "0"}, {}, {}), strict=True):
        # the first warm build fills the cache, the second only reads it
        proc = build_site(dest, root=book, FOURBAR_SITE_CACHE_DIR=str(cache), **env)
        assert proc.returncode == 0, proc.stderr[-3000:]
        logs.append(proc.stderr)
    assert "0 computed" in logs[2]  # the second warm build computed nothing
    assert (sites[0] / "objects.inv").is_file() and (sites[0] / "sitemap.xml").is_file()
    for dest in sites[1:]:
        cmp = filecmp.dircmp(sites[0], dest)
        assert _differences(cmp) == [], dest


def _differences(cmp: filecmp.dircmp) -> list[str]:
    out = [*cmp.left_only, *cmp.right_only, *cmp.funny_files]
    _, mismatch, errors = filecmp.cmpfiles(cmp.left, cmp.right, cmp.common_files, shallow=False)
    out += mismatch + errors
    for sub in cmp.subdirs.values():
        out += _differences(sub)
    return out


@pytest.mark.slow
def test_sitemap_dates_come_from_source_date_epoch(tmp_path_factory):
    site = shared_build(tmp_path_factory, "site-url", SITE_URL="https://example.invalid/book/")
    sitemap = (site.path / "sitemap.xml").read_text(encoding="utf-8")
    dates = set(re.findall(r"<lastmod>([^<]+)</lastmod>", sitemap))
    expected = dt.datetime.fromtimestamp(int(SOURCE_DATE_EPOCH), dt.UTC).strftime("%Y-%m-%d")
    assert dates == {expected}


def test_verification_report_puts_printed_beside_correct():
    report = [
        {"id": "eq18", "kind": "equation", "status": "erratum", "printed": r"x = 1",
         "correct": r"x = 2 \tag{18}", "evidence": "derivation"},
        {"id": "table1.d_P13P12", "kind": "value", "status": "erratum", "printed": -29.1205,
         "correct": -29.1369, "evidence": "geometry"},
        {"id": "eq1", "kind": "equation", "status": "verified", "printed": "a", "correct": "a",
         "evidence": "equal"},
    ]
    out = render.verify_markdown(report)
    assert ("3 items checked: 2 errata, 0 damaged in the source text, 0 quoted claims, "
            "1 verified.") in out
    assert "### Eq. (18) {#eq-18}" in out and "### Table I, d\\_P13P12 {#table1-d_P13P12}" in out
    assert r"\[x = 2\]" in out and "-29.1205" in out and "-29.1369" in out
    assert '<tr id="eq-1">' in out
    erratum = out[out.index("<div class=\"fb-erratum\">"):]
    assert erratum.index("fb-printed") < erratum.index("fb-correct")  # printed first
    with pytest.raises(SiteError):
        render.verify_markdown([{"id": "eq2", "status": "maybe"}])


def test_verification_report_has_a_section_per_verdict_and_whole_equation_anchors():
    report = [
        {"id": "eq15", "verdict": "transcription", "status": "verified", "kind": "equation",
         "label": "Eq. (15): the ratio", "printed": "a", "correct": "b", "evidence": "dot"},
        {"id": "eq39", "verdict": "quoted", "status": "verified", "kind": "claim",
         "printed": "x", "correct": "y", "evidence": "z"},
        {"id": "eq29.1", "verdict": "transcription", "status": "verified", "printed": "p",
         "correct": "q", "evidence": "e"},
        {"id": "eq29.2", "verdict": "erratum", "status": "erratum", "printed": "p",
         "correct": "q", "evidence": "e"},
        {"id": "eq30.thd4_thd1", "verdict": "verified", "status": "verified", "evidence": "f"},
    ]
    out = render.verify_markdown(report)
    heads = [line for line in out.splitlines() if line.startswith("## ")]
    assert heads == ["## Errata", "## Damaged in the source text", "## Quoted claims",
                     "## Verified"]
    assert "### Eq. (15): the ratio {#eq-15}" in out  # the item's label, the equation's anchor
    assert out.count('<span id="eq-29"></span>') == 1 and out.count('id="eq-30"') == 1
    # the first part of Eq. (29) in page order carries the whole equation's anchor
    assert out.index('<span id="eq-29">') < out.index("{#eq29-1}") or (
        out.index('<span id="eq-29">') < out.index("{#eq29-2}"))
    assert out.index("## Damaged") < out.index("{#eq-15}") < out.index("## Quoted")


def test_a_printed_formula_is_math_even_when_the_correction_is_prose():
    report = [{"id": "eq39", "kind": "claim", "status": "erratum",
               "printed": r"\ddot{\theta}_{4} = \frac{a_1}{a_2}", "correct": "No such form holds.",
               "evidence": "counterexample"},
              {"id": "eq32", "kind": "claim", "status": "erratum", "printed": "Degree 6 in v1.",
               "correct": "Degree 12 in v1.", "evidence": "elimination"}]
    out = render.verify_markdown(report)
    assert r'<div class="arithmatex">\[\ddot{\theta}_{4} = \frac{a_1}{a_2}\]</div>' in out
    assert "<p>No such form holds.</p>" in out and "<p>Degree 6 in v1.</p>" in out


# --- figures, explorer, course pack (slow: the shared build) -------------------------------

PAPER_FIGURES = [f"fig{n}" for n in range(1, 9)]
FIGURE_TAG = re.compile(
    r'<figure class="fb-figure" id="(?P<id>[^"]+)">(?:<a class="fb-figure-open" href="(?P<href>'
    r'[^"]+)"[^>]*>)?<img src="(?P<src>[^"]+)" alt="(?P<alt>[^"]*)"')


@pytest.mark.slow
def test_all_eight_figures_of_the_paper_are_shown(built_site):
    """fig1..fig8 each appear on a lecture page as a loaded SVG with alt text."""
    shown: dict[str, list[str]] = {}
    for page in lecture_pages(built_site.path):
        for m in FIGURE_TAG.finditer(page.read_text(encoding="utf-8")):
            assert m["alt"].strip(), f"{page}: {m['id']} has no alt text"
            svg = (page.parent / m["src"]).resolve()
            assert svg.is_file() and svg.stat().st_size > 1000, svg
            assert svg.read_text(encoding="utf-8").lstrip().startswith(("<?xml", "<svg"))
            shown.setdefault(m["id"], []).append(page.parent.name)
    missing = [f for f in PAPER_FIGURES if f not in shown]
    assert missing == [], f"figures of the paper on no lecture page: {missing}"


@pytest.mark.slow
def test_explorer_data_is_generated_next_to_its_pages(built_site):
    import json

    from fourbar import Linkage, analyze

    pages = [p for p in sorted(built_site.path.rglob("*.html"))
             if 'class="fourbar-explorer"' in p.read_text(encoding="utf-8")]
    assert pages
    for page in pages:
        html = page.read_text(encoding="utf-8")
        assert "assets/explorer/explorer.js" in html and "assets/explorer/explorer.css" in html
        for m in re.finditer(r'data-src="([^"]+)"(?: data-theta1="([^"]+)")? data-mode="(\w+)"',
                             html):
            data = json.loads((page.parent / m[1]).resolve().read_text(encoding="utf-8"))
            assert data["format"] == "fourbar-explorer/1"
            assert Path(m[1]).name == "linkage-" + "-".join(f"{a:g}" for a in data["linkage"]) + (
                ".json")
            if m[2] is not None:  # a sample lies within a step of the directive's pose
                md = data["modes"][m[3]]
                k = min(range(len(md["theta"])),
                        key=lambda i: abs(md["theta"][i][0] - float(m[2])))
                t1 = md["theta"][k][0]
                assert abs(t1 - float(m[2])) <= 0.5
                want = analyze(Linkage(*data["linkage"]), t1, mode=m[3]).ratios[4, 1]
                assert md["ratio"]["4/1"][k] == pytest.approx(want, abs=1e-6)
    home = (built_site.path / "reference" / "index.html").read_text(encoding="utf-8")
    assert "explorer.js" not in home  # linked only where an explorer is


@pytest.mark.slow
def test_course_pack_holds_every_lecture_in_order(built_site):
    pack = (built_site.path / "print" / "index.html").read_text(encoding="utf-8")
    sections = re.findall(r'<section class="fb-pack-lecture" id="([^"]+)">', pack)
    sources = sorted((ROOT / "lectures").rglob("*.md"))
    assert len(sections) == len(sources) >= 7
    nav = re.findall(r"lectures/[\w./-]+\.md", (ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    from fourbar_site import pack as pack_module

    assert sections == [pack_module.stem_of(uri) for uri in nav]  # in navigation order
    for page in lecture_pages(built_site.path):
        html = page.read_text(encoding="utf-8")
        h1 = re.search(r"<h1[^>]*>(.*?)</h1>", html, re.DOTALL)
        assert h1, page
        title = re.sub(r"<[^>]+>", "", re.sub(r'<a class="headerlink".*?</a>', "", h1[1]))
        title = title.strip()
        assert title and title in pack, (page, title)
        for fig in re.findall(r'<figure class="fb-figure" id="([^"]+)"', html):
            assert re.search(rf'<figure class="fb-figure" id="[^"]+--{fig}"', pack), fig
    assert pack.count('class="arithmatex') >= sum(
        p.read_text(encoding="utf-8").count('class="arithmatex') for p in lecture_pages(
            built_site.path))
    css = (built_site.path / "assets" / "stylesheets" / "fourbar.css").read_text(encoding="utf-8")
    assert "@media print" in css and ".md-sidebar" in css and "break-before: page" in css


@pytest.mark.slow
@pytest.mark.browser
def test_course_pack_pdf(built_site, tmp_path):
    """scripts/course_pack.py prints the pack with headless Chromium to a non-empty PDF."""
    out = tmp_path / "pack.pdf"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "course_pack.py"), "--site",
                           str(built_site.path), "--out", str(out)],
                          capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, proc.stderr
    data = out.read_bytes()
    assert data.startswith(b"%PDF") and len(data) > 50_000
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    assert pages >= len(lecture_pages(built_site.path))  # each lecture starts a new page


def test_course_pack_script_bad_input(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "course_pack.py"), "--site",
                           str(tmp_path), "--out", str(tmp_path / "x.pdf")],
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "has no course pack" in proc.stderr
    assert not (tmp_path / "x.pdf").exists()


@pytest.mark.slow
def test_a_repository_link_only_when_the_build_is_given_one(tmp_path_factory, built_site):
    """REPO_URL gives the header a link to the repository and every page an edit button that
    names the file in the repository (lectures/ or docs/); without it there is neither. The
    theme's star and fork counts, fetched from the host's API, stay off (offline)."""
    site = shared_build(tmp_path_factory, "site-repo", REPO_URL="https://example.invalid/fourbar/",
                        REPO_NAME="fourbar")
    lecture = (site.path / "lectures" / "03-velocity" / "index.html").read_text(encoding="utf-8")
    home = (site.path / "index.html").read_text(encoding="utf-8")
    assert '<a href="https://example.invalid/fourbar/" title="Go to repository"' in lecture
    assert 'href="https://example.invalid/fourbar/edit/main/lectures/03-velocity.md"' in lecture
    assert 'href="https://example.invalid/fourbar/edit/main/docs/index.md"' in home
    assert 'md-source__repository">\n    fourbar' in home
    assert 'data-md-component="source"' not in home
    plain = (built_site.path / "index.html").read_text(encoding="utf-8")
    assert "md-source" not in plain and 'rel="edit"' not in plain
