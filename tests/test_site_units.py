"""Small functions of the site layer at their edges: the cache's entry format and counters,
the number formatter, the value evaluator's bounds and messages (issue 22: mutation testing
found each of these unchecked)."""

from __future__ import annotations

import logging

import pytest
from site_fixtures import (
    Cell,
    SiteError,
    Table,
    cache,
    directives,
    pack,
    registry,
    render,
    text,
    values,
)

BlockCache = cache.BlockCache

# --- cache -------------------------------------------------------------------------------


def test_short_keys_in_messages():
    assert cache._short("k" * 60) == "k" * 60
    assert cache._short("k" * 61) == "k" * 59 + "…" and len(cache._short("k" * 99)) == 60


def test_salts_separate_caches_and_entries_sit_in_two_hex_folders(tmp_path):
    a, b = BlockCache(tmp_path, "salt a"), BlockCache(tmp_path, "salt b")
    a.get_or_compute("k", lambda: "from a")
    assert b.get_or_compute("k", lambda: "from b") == "from b" and b.misses == 1
    for entry in tmp_path.rglob("*.txt"):
        assert entry.parent.name == entry.name[:2] and len(entry.stem) == 64


def test_the_environment_switch(tmp_path, monkeypatch):
    monkeypatch.delenv("FOURBAR_SITE_CACHE", raising=False)
    assert BlockCache(tmp_path, "s").enabled
    monkeypatch.setenv("FOURBAR_SITE_CACHE", "0")
    assert not BlockCache(tmp_path, "s").enabled
    monkeypatch.setenv("FOURBAR_SITE_CACHE", "1")
    assert BlockCache(tmp_path, "s").enabled and not BlockCache(tmp_path, "s", False).enabled


def test_counters_count_every_event(tmp_path):
    c = BlockCache(tmp_path / "deep" / "er", "s")  # parents are created
    for _ in range(3):
        assert c.get_or_compute("k", lambda: "line 1\nline 2\n") == "line 1\nline 2\n"
    assert (c.hits, c.misses, c.repaired) == (2, 1, 0)
    for _ in range(2):
        (entry,) = (tmp_path / "deep" / "er").rglob("*.txt")
        entry.write_text("garbage")
        c.get_or_compute("k", lambda: "line 1\nline 2\n")
    assert (c.hits, c.misses, c.repaired) == (2, 3, 2)


@pytest.mark.parametrize("make", [
    lambda c, text: f"{cache.MAGIC}  sha256={c._hash('k', text)}\n{text}",  # two spaces
    lambda c, text: f"{cache.MAGIC} sha256={c._hash('k', '')}",  # no newline, empty text
    lambda c, text: f"{cache.MAGIC} md5={c._hash('k', text)}\n{text}",
    lambda c, text: f"{cache.MAGIC} sha256={c._hash('k', text)} x\n{text}",
])
def test_malformed_headers_are_not_served(tmp_path, make):
    c = BlockCache(tmp_path, "s")
    c.get_or_compute("k", lambda: "x")
    c._path("k").write_text(make(c, "x"), encoding="utf-8")
    assert c.get_or_compute("k", lambda: "x") == "x" and c.repaired == 1


def test_the_repair_line_names_entry_key_and_reason(tmp_path, caplog):
    c = BlockCache(tmp_path, "s")
    c.get_or_compute("value x", lambda: "1.0657")
    path = c._path("value x")
    path.write_bytes(b"\xff")
    with caplog.at_level(logging.INFO, logger="mkdocs.plugins.fourbar_site"):
        c.get_or_compute("value x", lambda: "1.0657")
    (line,) = [r.getMessage() for r in caplog.records]
    assert line == (f"fourbar site: cache entry {path.name[:12]} for 'value x' was damaged "
                    "(unreadable: UnicodeDecodeError): recomputed")


# --- text --------------------------------------------------------------------------------


def test_negative_zero_in_every_format():
    assert text.number(-0.00001, ".1%") == "0.0%" and text.number(-0.5, ".0%") == "-50%"
    assert text.number(-0.001, ".1e") == "-1.0e-03" and text.number(-1e-30, ".2e") == "-1.00e-30"
    assert text.number(-0.0001, ",.2f") == "0.00" and text.number(-1234.5, ",.1f") == "-1,234.5"
    assert text.printed(float("-inf")) == "-∞" and text.printed(-3.0) == "-3"


# --- values ------------------------------------------------------------------------------


@pytest.mark.parametrize("expr", [
    "3**700", "2**1000 * 2**24", "2**1024 * 2", "True * 2**1025 * 2", "'a' * 10001",
    "[0] * 5001 * 2", "1" * 400 + " ** 1",
])
def test_over_the_bounds(expr):
    with pytest.raises(SiteError, match="would be"):
        values.evaluate(expr, {})


@pytest.mark.parametrize("expr, value", [
    ("2**1024", 2**1024), ("2**1000 * 2**23", 2**1023), ("3**646", 3**646),
    ("True * 2**1024", 2**1024), ("1**100000", 1), ("(-1)**100001", -1), ("2**0", 1),
    ("len('a' * 10000)", 10000), ("len(5000 * [0, 1])", 10000), ("2**-2000", 2.0**-2000),
    ("+(-2)", -2), ("-(-2)", 2), ("+2.5", 2.5),
])
def test_within_the_bounds(expr, value):
    assert values.evaluate(expr, {"len": len}) == value


def test_bound_messages_name_the_expression():
    with pytest.raises(SiteError, match=r"^fourbar:value: \[1\] \* 1000000 in '10\*\*6 \* \[1\]'"):
        values.evaluate("10**6 * [1]", {})


@pytest.mark.parametrize("expr, message", [
    ("[x for x in (1,)]", "fourbar:value: ListComp is not allowed in '[x for x in (1,)]'"),
    ("f._x", "fourbar:value: private attribute '_x' in 'f._x'"),
    ("g", "fourbar:value: unknown name 'g' (known: f, len)"),
    ("1 +", "fourbar:value: not an expression: '1 +' (invalid syntax)"),
    ("9" * 5000, "fourbar:value: not an expression: '999"),
])
def test_evaluator_messages(expr, message):
    with pytest.raises(SiteError) as err:
        values.evaluate(expr, {"f": print, "len": len})
    assert str(err.value).startswith(message) and len(str(err.value)) < 250


def test_format_messages():
    with pytest.raises(SiteError, match=r"^fourbar:value: bad format 'q'"):
        values.format_value(1.5, "q")
    with pytest.raises(SiteError, match=r"^fourbar:value: computed a object, not a number"):
        values.format_value(object(), ".4f")
    with pytest.raises(SiteError, match=r"^fourbar:value: computed NaN"):
        values.format_value(float("nan"), ".4f")


def test_book_module_of_any_page():
    assert values.book_module("lectures/03-velocity.md") == "fourbar/content/book/lecture03.py"
    assert values.book_module("lectures/index.md") == "fourbar/content/book/overview.py"
    assert values.book_module("lectures/intro.md") == "fourbar/content/book/lectureNN.py"


def test_the_time_limit_message_names_the_expression():
    def slow():
        import time

        end = time.monotonic() + 30
        while time.monotonic() < end:
            pass

    with pytest.raises(SiteError, match=r"^fourbar:value: 'slow\(\)' ran over 0\.1 s"):
        values.evaluate("slow()", {"slow": slow}, time_limit=0.1)


# --- directives ----------------------------------------------------------------------------


def _echo(d) -> str:
    return f"[{d.kind}|{d.args}]"


def test_errors_from_a_renderer_get_the_location_once():
    def located(d):
        raise SiteError("p.md:9: already located")

    def plain(d):
        raise SiteError("boom")

    with pytest.raises(SiteError) as err:
        directives.expand("<!-- fourbar:eq 1 -->", "p.md", located)
    assert str(err.value) == "p.md:9: already located"
    with pytest.raises(SiteError) as err:
        directives.expand("x\n<!-- fourbar:eq 1 -->", "p.md", plain)
    assert str(err.value) == "p.md:2: boom"


def test_a_fence_line_and_its_info_string_are_code():
    text = "```text <!-- fourbar:eq 1 -->\n~~~\n<!-- fourbar:eq 2 -->\n```\n<!-- fourbar:eq 3 -->"
    assert [d.args for _, _, d in directives.iter_directives(text, "p.md")] == ["3"]


def test_code_spans_end_where_they_end():
    text = "`x`<!-- fourbar:value 1 --> and `<!-- fourbar:value 2 -->` <!-- fourbar:value 3 -->"
    assert directives.expand(text, "p.md", _echo) == (
        "`x`[value|1] and `<!-- fourbar:value 2 -->` [value|3]")
    with pytest.raises(SiteError, match="p.md:1: malformed"):
        directives.expand("`x`<!-- fourbar eq 1 -->", "p.md", _echo)


def test_public_edition_drops_exactly_the_region():
    text = ("<!-- fourbar:eq 1 -->\n<!-- fourbar:instructor -->\n<!-- fourbar:eq 2 -->\n"
            "<!-- fourbar:end -->\n<!-- fourbar:eq 3 -->")
    kept = [d.args for d in directives.edition_directives(text, "p.md", instructor=False)]
    assert kept == ["1", "3"]
    assert [d.args for d in directives.edition_directives(text, "p.md", True)] == ["1", "2", "3"]
    out = directives.expand(text, "p.md", _echo, instructor=True)
    assert "[eq|3]" in out and "[eq|2]" in out  # everything after a region marker is expanded
    with pytest.raises(SiteError, match=r"^p\.md:2: fourbar:instructor is never closed"):
        directives.edition_directives(text.replace("<!-- fourbar:end -->", ""), "p.md", False)


def test_a_block_keeps_its_blank_lines_empty():
    out = directives.expand("  <!-- fourbar:eq 1 -->", "p.md", lambda d: "a\n\nb")
    assert out == "\n  a\n\n  b\n"


def test_value_keys_name_the_page_without_its_suffix():
    d = directives.Directive("value", "x", "lectures/03-velocity.md", 1)
    assert d.key() == "value page=lectures/03-velocity x"


# --- registry ------------------------------------------------------------------------------


def test_registry_parsers():
    assert registry.parse("table", "3", "w") == "3" and registry.parse("table", "IV", "w") == "4"
    with pytest.raises(SiteError) as err:
        registry.parse("nope", "", "p.md:1")
    assert str(err.value) == ("p.md:1: unknown fourbar directive 'nope' (known: "
                              + ", ".join(sorted(registry.KINDS)) + ")")
    with pytest.raises(SiteError, match=r"^bad arguments for fourbar:exercise: 'Bad'"):
        registry.exercise_args("Bad")


def test_cache_keys_name_the_edition_only_where_it_matters(tmp_path):
    ctx = registry.Context(page="p.md", cache=cache.BlockCache(tmp_path, "s"),
                           edition="instructor")
    ex = directives.Directive("exercise", "velocity", "p.md", 1)
    eq = directives.Directive("eq", "1", "p.md", 1)
    assert registry.cache_key(ex, ctx) == "exercise velocity edition=instructor"
    assert registry.cache_key(eq, ctx) == "eq 1"


# --- the course pack -------------------------------------------------------------------------


def test_pack_stems_and_paths():
    assert pack.stem_of("lectures/03-velocity.md") == "03-velocity"
    assert pack.stem_of("lectures/part/03-x.md") == "part-03-x"
    assert pack.stem_of("lectures/index.md") == "lectures" and pack.stem_of("x.md") == "x"
    assert pack._site_path("lectures/03-velocity/", "../../figures/a.svg") == "figures/a.svg"
    assert pack._site_path("lectures/03.html", "b/c.svg") == "lectures/b/c.svg"
    assert pack._site_path("a/", "b/") == "a/b/"
    assert pack._relative("figures/a.svg", "print/") == "../figures/a.svg"
    assert pack._relative("figures/a.svg", "print/index.html") == "../figures/a.svg"
    assert pack._relative("", "print/") == "../"


def test_pack_rewrites_each_kind_of_reference():
    lec = pack.Lecture("lectures/03/", "03", "T", (
        '<a id="x" href="#x"></a><a href="#">top</a><input name="__tabbed_1" id="t">'
        '<input name="plain"><a href="../04/#eq-1">4</a><a href="../05/?q=1#f">5</a>'
        '<a href="https://e.org/">e</a><a href="">self</a><a href="../04/">4</a>'
        '<svg><path fill="url(#x)"/><path fill="url(#other)"/></svg>'))
    out = pack.rebase(lec, "print/", {"lectures/04/": "04"})
    assert 'id="03--x" href="#03--x"' in out and 'href="#"' in out
    assert 'name="03--__tabbed_1"' in out and 'name="plain"' in out
    assert 'href="#04--eq-1"' in out and 'href="../lectures/05/?q=1#f"' in out
    assert 'href="https://e.org/"' in out and 'href=""' in out and 'href="#04"' in out
    assert "url(#03--x)" in out and "url(#other)" in out


# --- render ----------------------------------------------------------------------------------

def test_cells_with_units_and_signs():
    deg = Cell("t", r"\theta_1", 45.0, "45°", unit="°", kind="angle")
    rad = Cell("w", r"\omega", -0.25, "-0.2500", unit="rad/s")
    tex = Cell("c", "C", "x < y", None, kind="tex")
    html = render.table_html(Table(9 - 8, "Cap & cap.", [[deg, rad, tex]], separator="="))
    assert '<td class="fb-value">45°</td>' in html
    assert '<td class="fb-value">-0.2500 rad/s</td>' in html
    assert '<td class="fb-value">\\(x &lt; y\\)</td>' in html
    assert html.count('<th scope="col"></th>') == 3 and html.count('class="fb-sep">=<') == 3
    assert "Table I.</span> Cap &amp; cap." in html
    assert '<p class="fb-table-notes">Every value agrees with the paper.</p>' in html
    plain = render.table_html(Table(4, "c", [[deg]]))
    assert '<th scope="col"></th>' not in plain and "fb-sep" not in plain and "Table IV." in plain
    assert "Table II." in render.table_html(Table(2, "c", [[deg]]))
    assert "Table III." in render.table_html(Table(3, "c", [[deg]]))


def test_tex_cells_differ_only_when_the_symbolic_side_says_so():
    agree = Cell("c", "C", "a", "b", kind="tex", agrees=True)
    unknown = Cell("c", "C", "a", "b", kind="tex", agrees=None)
    differ = Cell("c", "C", "a", "b", kind="tex", agrees=False)
    no_print = Cell("x", "x", 1.0, None)
    assert [render._differs(c) for c in (agree, unknown, differ, no_print)] == [
        False, False, True, False]
    html = render.table_html(Table(2, "c", [[differ]]))
    assert "the paper prints \\(b\\)</li>" in html
    assert render._printed_note(Cell("c", "C", "a", None, kind="tex")) == "\\(\\)"


def test_angle_cells_follow_the_printed_sign_at_zero_and_below():
    angle = {"unit": "°", "kind": "angle"}
    assert render.cell_text(Cell("t", "t", 350.0, "0°", **angle))[0] == "350"
    assert render.cell_text(Cell("t", "t", 350.0, "0.5000°", **angle))[0] == "350.0000"
    assert render.cell_text(Cell("t", "t", 350.0, "-0.5000°", **angle))[0] == "-10.0000"
    for bad, message in ((Cell("c", "C", "a", None, kind="tex"), "c: TeX cells"),
                         (Cell("x", "x", None, None), "x: nothing computed"),
                         (Cell("x", "x", float("nan"), None), "x: computed NaN")):
        with pytest.raises(SiteError, match=rf"^cell {message}"):
            render.cell_text(bad)


def test_equation_titles_and_errors():
    assert 'title="Link to equation (18)"' in render.equation_html("18", "x")
    assert 'title="Link to coef"' in render.equation_html("coef", "x")
    with pytest.raises(SiteError, match=r"^equation 3: its TeX carries \\tag\{4\}"):
        render.equation_html("3", r"x \tag{4}")
    with pytest.raises(SiteError, match=r"^equation 3: TeX must not carry another"):
        render.equation_html("3", r"x \label{y}")


def test_verification_titles_and_values():
    assert render._verify_title("eq30.thd3_thd2") == "Eq. (30), item thd3_thd2"
    assert render._verify_title("eq30") == "Eq. (30)"
    assert render._verify_title("table1.d_P13P12") == "Table I, d_P13P12"
    assert render._verify_value({"v": -1.25}, "v") == "<p>-1.2500</p>"
    assert render._verify_value({"v": float("inf")}, "v") == "<p>∞</p>"
    assert render._verify_value({"v": "x = 1", "kind": "equation"}, "v") == (
        '<div class="arithmatex">\\[x = 1\\]</div>')
    assert render._verify_value({"v": "a < b"}, "v") == "<p>a &lt; b</p>"
    report = [{"id": "eq1", "status": "erratum", "printed": "a", "correct": "b",
               "evidence": "E & e"}, {"id": "eq2", "status": "verified", "evidence": "F"},
              {"id": "eq3", "status": "verified"}]
    md = render.verify_markdown(report)
    assert '<p class="fb-evidence">E &amp; e</p>' in md and "<td>F</td>" in md
    assert '<tr id="eq-3"><td>Eq. (3)</td><td></td></tr>' in md
    with pytest.raises(SiteError, match=r"^verification items with an unknown verdict: eq9$"):
        render.verify_markdown([{"id": "eq9", "status": "odd"}])


def test_svg_ids_are_scoped_longest_first():
    svg = '<svg><g id="a"/><g id="ab"/><use href="#ab"/><path fill="url(#a)"/></svg>'
    out = render.scope_svg(svg, "p")
    assert 'id="p-a"' in out and 'id="p-ab"' in out and 'href="#p-ab"' in out
    assert "url(#p-a)" in out and "p-p-" not in out


def test_exercise_solution_svgs_are_scoped_apart():
    out = render.exercise_markdown("v", "S", [("q", "1")], 'W <svg><g id="k"/></svg>')
    assert out.startswith('<div class="fb-exercise" markdown="1" id="exercise-v">\n\nS\n')
    assert 'id="ex-v-s-k"' in out and out.count('class="fb-solution"') == 1


def test_explorer_mount_names_its_linkage():
    out = render.explorer_html("d.json", (5.0, 6.5, 8.0, 2.0), None, "minus")
    assert 'aria-label="Linkage explorer for a = 5, 6.5, 8, 2"' in out
    assert "linkage a = (5, 6.5, 8, 2)" in out and "data-theta1" not in out


def test_table_cells_print_the_minus_sign() -> None:
    """A negative number in a table cell reads with U+2212, as in the prose and the formulas;
    a hyphen inside a word or after the cell's first character is left alone."""
    from html_fixes import fix

    html = ('<td class="fb-value">-32.4571</td><td>-∞</td><td>a-1</td>'
            '<td> -0.5 rad/s</td><th>-1</th>')
    assert fix(html) == ('<td class="fb-value">\u221232.4571</td><td>\u2212∞</td><td>a-1</td>'
                         '<td> \u22120.5 rad/s</td><th>-1</th>')
    assert fix(fix(html)) == fix(html)  # idempotent
