"""Issue 22: survivors of the site layer's mutation sample (``scripts/mutation.py site``).

Each test checks a function of ``scripts/site/fourbar_site`` against what its contract says,
with inputs built so that the mutated line makes a difference (a longer id that another id's
scoped name would collide with, a folded block whose summary is an answer, a vertical line
nearer the origin than 1, ...); numbers come from an independent route (loop closure), and
generated HTML is parsed (Beautiful Soup) and held to what its reader needs (practice.js's
selectors, MkDocs' page URLs, Python-Markdown's headings).
"""

from __future__ import annotations

import importlib
import json
import math
import os
import posixpath
import subprocess
import sys
from pathlib import Path

import pytest
from bs4 import BeautifulSoup
from site_fixtures import (
    ROOT,
    SiteError,
    cache,
    directives,
    pack,
    providers,
    registry,
    render,
    values,
)

# importing site_fixtures put the site layer on the path
downloads, practice_block, prefetch, tables = (
    importlib.import_module(f"fourbar_site.{m}")
    for m in ("downloads", "practice_block", "prefetch", "tables"))

# --- render ----------------------------------------------------------------------------------


def test_svg_ids_longest_first_even_when_shorter_sorts_after():
    """Prefix "a": scoping "b" first would make it "a-b", the name of the next id to scope."""
    svg = '<svg><g id="b"/><g id="a-b"/><use href="#b"/><use href="#a-b"/></svg>'
    out = render.scope_svg(svg, "a")
    assert out == ('<svg><g id="a-b"/><g id="a-a-b"/><use href="#a-b"/>'
                   '<use href="#a-a-b"/></svg>')


@pytest.mark.parametrize("item_id, title", [
    ("table1.theta2", "Table I, theta2"), ("table2.condition1", "Table II, condition1"),
    ("table3.P13_1", "Table III, P13_1"), ("table4.thetaddot4_2", "Table IV, thetaddot4_2"),
    ("eq29.3", "Eq. (29), item 3"), ("eq18", "Eq. (18)"), ("coef", "coef"),
])
def test_verify_titles_name_every_table_in_roman(item_id, title):
    assert render._verify_title(item_id) == title


def _verified(item_id: str) -> dict:
    return {"id": item_id, "verdict": "verified", "status": "verified", "severity": "",
            "printed": "p", "correct": "c", "evidence": f"evidence of {item_id}",
            "label": f"Eq. ({item_id[2:]})", "title": f"Eq. ({item_id[2:]})", "kind": "equation",
            "note": ""}


def test_verify_markdown_separates_each_section_by_blank_lines():
    md = render.verify_markdown([_verified("eq5"), _verified("eq6")])
    lines = md.split("\n")
    last = max(i for i, ln in enumerate(lines) if ln.startswith("## "))
    # heading, blank, meaning, blank, then the table (Markdown needs the blank lines)
    assert lines[last + 1] == "" and lines[last + 2] and lines[last + 3] == ""
    assert lines[last + 4].startswith('<div class="fb-verified"><table>')
    assert md.count("evidence of eq") == 2 and md.endswith("</table></div>\n")


def _soup(html: str) -> BeautifulSoup:
    """An HTML fragment parsed by Beautiful Soup (html.parser); its CSS selectors (soupsieve)
    match classes case-sensitively, as a browser does in a standards-mode page."""
    return BeautifulSoup(html, "html.parser")


def test_cli_markdown_puts_the_first_command_over_its_subcommands():
    """Rendered by Python-Markdown: one h2 (the first command), an h3 for each subcommand
    after it, and each help text in its own code block, stripped of its trailing blank lines."""
    import markdown

    helps = [("fourbar", "usage: fourbar [-h]\n\n"), ("fourbar analyze", "usage: a\n  -h\n"),
             ("fourbar extrema", "usage: e")]
    soup = _soup(markdown.markdown(render.cli_markdown(helps), extensions=["fenced_code"]))
    assert [h.name for h in soup.find_all(["h1", "h2", "h3", "h4", "h5", "h6"])] == [
        "h2", "h3", "h3"]
    codes = [(c.parent.name, c.get_text()) for c in soup.find_all("code")]
    want = []
    for level, (cmd, help_text) in zip(("h2", "h3", "h3"), helps, strict=True):
        want += [(level, cmd), ("pre", help_text.rstrip() + "\n")]
    assert codes == want


# --- downloads -------------------------------------------------------------------------------


def test_lecture_downloads_are_named_py_and_ipynb(tmp_path):
    lectures = tmp_path / "lectures"
    lectures.mkdir()
    (lectures / "01-a.md").write_text("# A\n\n```pycon\n>>> print(1 + 1)\n2\n```\n",
                                      encoding="utf-8")
    (lectures / "02-b.md").write_text("# B\n\nNo code.\n", encoding="utf-8")
    written = downloads.write_lecture_downloads(lectures, tmp_path / "out")
    assert [p.name for p in written] == ["01-a.py", "01-a.ipynb"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["01-a.ipynb", "01-a.py"]
    nb = json.loads((tmp_path / "out" / "01-a.ipynb").read_text(encoding="utf-8"))
    assert any("print(1 + 1)" in "".join(c["source"]) for c in nb["cells"])


def test_a_failed_wheel_build_says_what_pip_said(tmp_path):
    """A source tree pip cannot build: a RuntimeError whose text holds pip's own lines."""
    root = tmp_path / "root"
    (root / "fourbar").mkdir(parents=True)
    (root / "fourbar" / "__init__.py").write_text("", encoding="utf-8")
    (root / "README.md").write_text("x\n", encoding="utf-8")
    (root / "pyproject.toml").write_text("[project\nthis is not TOML\n", encoding="utf-8")
    with pytest.raises(RuntimeError) as err:
        downloads.build_wheel(root, tmp_path / "out")
    lines = str(err.value).splitlines()
    assert lines[0] == "building the wheel failed:" and len(lines) > 2
    assert not any(ln.startswith(("b'", 'b"')) for ln in lines)  # text, not bytes' repr
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


def test_a_wheel_build_without_a_wheel_is_an_error(tmp_path, monkeypatch):
    """pip exits 0 but leaves no wheel: an error, not an IndexError or a missing file."""
    root = tmp_path / "root"
    (root / "fourbar").mkdir(parents=True)
    (root / "README.md").write_text("x\n", encoding="utf-8")
    (root / "pyproject.toml").write_text("", encoding="utf-8")
    monkeypatch.setattr(downloads.subprocess, "run", lambda cmd, **kw: subprocess.CompletedProcess(
        cmd, 0, "pip said nothing", ""))
    with pytest.raises(RuntimeError, match="building the wheel failed:\npip said nothing"):
        downloads.build_wheel(root, tmp_path / "out")


# --- pack ------------------------------------------------------------------------------------


def test_appendices_are_the_notation_verification_and_bibliography_pages():
    for uri in ("notation.md", "reference/verification.md", "bibliography.md"):
        assert pack.is_appendix(uri), uri
    for uri in ("lectures/03-velocity.md", "index.md", "reference/api.md"):
        assert not pack.is_appendix(uri), uri


def test_pack_prefixes_each_id_of_an_aria_list():
    lec = pack.Lecture("lectures/03/", "03", "T",
                       '<svg aria-labelledby="t d" aria-describedby="d"><title id="t">x</title>'
                       '<desc id="d">y</desc></svg>')
    out = pack.rebase(lec, "print/", {})
    assert 'aria-labelledby="03--t 03--d"' in out and 'aria-describedby="03--d"' in out


ANSWER = ('<h2 id="e1">Exercise <em>one</em></h2><p>Q?</p>'
          '<details class="success"><summary>Answer</summary><p>42</p></details>'
          '<details class="note"><summary>Hint</summary><p>an open question</p></details>'
          '<details open class="x"><summary>Also</summary><p>open</p></details>'
          '<details><p>no summary</p></details>')


def test_folded_answers_become_links_and_other_blocks_open():
    body, answers = pack.extract_answers(ANSWER, "03", first=4)
    assert [(a.id, a.ref, a.exercise, a.html) for a in answers] == [
        ("answers-4", "03--answer-4-ref", "Exercise <em>one</em>", "<p>42</p>")]
    assert ('<p class="fb-answer-ref" id="03--answer-4-ref">Answer: '
            '<a href="#answers-4">Answers, 4</a></p>') in body
    assert '<details open class="note"><summary>Hint</summary>' in body
    assert '<details open class="x"><summary>Also</summary>' in body  # not opened twice
    assert "<details open><p>no summary</p></details>" in body
    assert "42" not in body and body.count("<details open") == 3
    # only the start tag says whether a block is open (not " open" in its text)
    assert '<details open class="note"><summary>Hint</summary><p>an open question' in body


def test_an_answer_under_an_admonition_title_is_named_by_it():
    html = ('<p class="admonition-title">Exercise 7: <em>x</em></p><h3 id="h">Later</h3>'
            '<p class="admonition-title">Exercise 8</p>'
            '<details><summary>Answers</summary><p>1</p></details>')
    _, answers = pack.extract_answers(html, "05")
    assert answers[0].exercise == "Exercise 8"


def test_assemble_numbers_the_answers_across_lectures():
    one = pack.Lecture("lectures/01/", "01", "One", ANSWER)
    two = pack.Lecture("lectures/02/", "02", "Two", '<h2 id="e">E</h2>' + ANSWER[ANSWER.index(
        "<details"):])
    whole = pack.assemble([one, two], "print/")
    assert '<section class="fb-pack-lecture" id="01"><h2 id="01--e1">' in whole
    assert 'id="01--answer-1-ref"' in whole and 'id="02--answer-2-ref"' in whole
    assert '<div class="fb-answer" id="answers-2"><p class="fb-answer-title">' in whole
    assert '<a href="#02--answer-2-ref">2. E</a>' in whole


# --- providers -------------------------------------------------------------------------------


def test_a_bad_page_value_keeps_its_message(monkeypatch):
    import fourbar.content.book as book

    def broken(stem):
        raise ValueError(f"{stem}: value 'x' is not a number")

    monkeypatch.setattr(book, "page_values", broken)
    with pytest.raises(SiteError, match=r"^03-velocity: value 'x' is not a number$"):
        providers.page_values("lectures/03-velocity.md")


def test_figure_names_use_hyphens_for_underscores():
    from fourbar.content import figures

    fn = next(f for f in figures.FIGURES if "_" in f.__name__)
    hyphen = fn.__name__.replace("_", "-")
    assert providers.figure(hyphen).svg.lstrip().startswith(("<svg", "<?xml"))


def test_missing_explorer_module_is_named(monkeypatch):
    monkeypatch.setitem(sys.modules, "fourbar.content.explorer", None)
    with pytest.raises(SiteError, match=r"^the linkage explorer needs fourbar.content.explorer"):
        providers.explorer_json((5, 6, 8, 2))


def test_explorer_pose_gives_all_four_angles_of_the_pose():
    """The four angles, as the mpmath loop-closure oracle finds them."""
    from fourbar.paper import geometry

    got = json.loads(providers.explorer_pose((5.0, 6.0, 8.0, 2.0), 45.0, "minus"))
    p = geometry.pose((5, 6, 8, 2), 45.0, "minus")
    assert sorted(got) == ["1", "2", "3", "4"]
    for i in range(1, 5):
        want = math.degrees(float(p.theta[i - 1]))
        assert (got[str(i)] - want + 180) % 360 - 180 == pytest.approx(0, abs=1e-9), i


def test_two_missing_subcommands_are_listed_with_commas():
    with pytest.raises(SiteError, match=r"^fourbar has no subcommand nope1, nope2$"):
        providers.cli_reference(["nope2", "nope1"])


def test_an_exercise_solution_follows_the_student_text():
    from fourbar.assign import book, sets

    name = sets.names()[0] if hasattr(sets, "names") else next(iter(sets.SETS))
    ex = providers.exercise(name, 3)
    student = book.exercise_markdown(name, solutions=False, figure=True, heading_level=3)
    full = book.exercise_markdown(name, solutions=True, figure=True, heading_level=3)
    assert ex.student == student.rstrip("\n")
    assert ex.solution == full.rstrip("\n")[len(ex.student):].strip("\n") and ex.solution
    assert not ex.solution.endswith("\n") and not ex.solution.startswith("\n")


# --- values ----------------------------------------------------------------------------------


def test_values_main_lists_each_long_expression(tmp_path, capsys):
    long_expr = "analyze(Linkage(5, 6, 8, 2), 45).omega[4] + " * 3
    page = tmp_path / "03-x.md"
    page.write_text(f"a <!-- fourbar:value {long_expr}1 --> b\n"
                    f"c <!-- fourbar:value {long_expr}2 --> d\n"
                    "short <!-- fourbar:value 1 + 1 --> e\n", encoding="utf-8")
    assert values.main([str(page)]) == 1
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert len(lines) == 2 and all(page.as_posix() in ln for ln in lines)
    assert err == f"2 value expressions over {values.MAX_LECTURE_EXPRESSION} characters\n"
    ok = tmp_path / "ok.md"
    ok.write_text("é <!-- fourbar:value 1 + 1 -->\n", encoding="utf-8")
    assert values.main([str(ok)]) == 0
    assert capsys.readouterr() == ("", f"0 value expressions over "
                                       f"{values.MAX_LECTURE_EXPRESSION} characters\n")


# --- tables ----------------------------------------------------------------------------------


def test_a_nearly_vertical_line_near_the_origin_follows_dy():
    """|dx| below 1e-12 of max(1, |coordinates|) is vertical: the sign of dy, not of dx."""
    assert tables.directed_distance((0.0, 0.0), (-4e-13, 0.1)) == pytest.approx(0.1)
    assert tables.directed_distance((0.0, 0.0), (4e-13, -0.1)) == pytest.approx(-0.1)
    assert tables.directed_distance((0.0, 0.0), (-2e-12, 0.1)) == pytest.approx(-0.1)


# --- cache -----------------------------------------------------------------------------------


def test_the_old_reader_says_absent(tmp_path):
    c = cache.BlockCache(tmp_path, "salt")
    assert c._read(tmp_path / "nothing.txt", "k") == (None, "absent")


# --- prefetch --------------------------------------------------------------------------------

def _book(tmp_path: Path, verify_in: str) -> Path:
    book = tmp_path / "book"
    for d in ("docs", "lectures", "other"):
        (book / d).mkdir(parents=True)
        (book / d / "p.md").write_text("# p\n", encoding="utf-8")
    (book / verify_in / "v.md").write_text("<!-- fourbar:verify -->\n", encoding="utf-8")
    return book


def test_prefetch_looks_only_where_it_is_told(tmp_path, monkeypatch):
    monkeypatch.setenv("FOURBAR_SITE_PREFETCH", "1")
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path / "cache"))  # the report is not cached
    monkeypatch.setattr(prefetch, "_CODE", "print('symbolic', flush=True)")
    book = _book(tmp_path, "docs")
    p = prefetch.start(book, [book / "other"])
    try:
        assert p.proc is None
    finally:
        p.close()


def test_prefetch_child_reports_its_stages(tmp_path, monkeypatch):
    monkeypatch.setenv("FOURBAR_SITE_PREFETCH", "1")
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(prefetch, "_CODE", "import sys\nprint(sys.argv[1], flush=True)\n"
                                           "print('symbolic', flush=True)\n"
                                           "print('report', flush=True)\n")
    book = _book(tmp_path, "lectures")
    p = prefetch.start(book)
    assert p.proc is not None
    p.wait("report")
    assert p.done == {str(book), "symbolic", "report"}
    p.close()


def test_the_prefetch_child_reads_nothing_from_the_builds_stdin(tmp_path, monkeypatch):
    """With text waiting on the build's own stdin (a pipe put on fd 0), the child reads end
    of file at once: it is given no stdin, so it can neither take the build's input nor wait
    on a terminal."""
    monkeypatch.setenv("FOURBAR_SITE_PREFETCH", "1")
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(prefetch, "_CODE", "import sys\n"
                                           "print('stdin=' + repr(sys.stdin.read()), flush=True)\n"
                                           "print('symbolic', flush=True)\n"
                                           "print('report', flush=True)\n")
    book = _book(tmp_path, "docs")
    read, write = os.pipe()
    os.write(write, b"typed at the build\n")
    os.close(write)
    saved = os.dup(0)
    try:
        os.dup2(read, 0)
        p = prefetch.start(book)
    finally:
        os.dup2(saved, 0)
        os.close(saved)
        os.close(read)
    assert p.proc is not None
    p.wait("report")
    p.close()
    assert p.done == {"stdin=''", "symbolic", "report"}


def test_an_exercise_whose_solution_is_only_blank_lines_is_refused(monkeypatch):
    from fourbar.assign import book

    monkeypatch.setattr(book, "exercise_markdown", lambda name, solutions, figure, heading_level:
                        "## Exercise\n\nQ?\n" + ("\n\n" if solutions else ""))
    with pytest.raises(SiteError, match="the instructor text does not extend the student text"):
        providers.exercise("velocity", 2)


def test_a_table_that_agrees_with_the_paper_says_so_in_one_paragraph():
    t = tables.Table(1, "C.", [[tables.Cell("d", "d", 1.25, "1.2500")]])
    lines = render.table_html(t).split("\n")
    assert lines[-2:] == ['<p class="fb-table-notes">Every value agrees with the paper.</p>',
                          "</div>"]


# --- practice_block --------------------------------------------------------------------------


def _site_url(page: str) -> str:
    """The page's URL under MkDocs' directory URLs, by MkDocs itself ("" for the home page)."""
    from mkdocs.structure.files import File

    url = File(page, "/nonexistent-docs", "/nonexistent-site", True).url
    return "" if url == "./" else url


@pytest.mark.parametrize("page", [
    "index.md", "lectures/index.md", "lectures/03-velocity.md", "instructors/practice.md",
    "reference/index.md", "a/b/index.md", "a/b/c.md",
])
def test_practice_prefix_climbs_from_the_page_url_to_the_site_root(page):
    """Against posixpath.relpath from the page's URL (MkDocs' own File.url) to the root: one
    "../" per folder of the URL, none on the home page."""
    rel = posixpath.relpath("/", "/" + _site_url(page))
    assert practice_block._prefix(page) == ("" if rel == "." else rel + "/")


def _practice_root(html: str):
    """The block's one root element (class "fbp")."""
    (root,) = _soup(html).select(".fbp")
    return root


def test_every_practice_block_has_what_the_page_script_looks_up():
    """Parsed with Beautiful Soup, for every set: the root .fbp carries the set name in data-set
    and is hidden until the script starts; each selector of practice.js (one .fbp-variant,
    .fbp-new button in the .fbp-load-form, .fbp-form, ...) finds exactly one element in it,
    and '[data-q="name"]' / '[data-feedback="name"]' find each question's box and its line."""
    from fourbar.content import practice

    for ps in practice.SETS:
        root = _practice_root(practice_block.html_block(ps.name, "lectures/03-velocity.md"))
        assert (root.name, root["data-set"], root["id"]) == ("div", ps.name,
                                                             f"practice-{ps.name}")
        assert root.has_attr("hidden")
        one = {}
        for cls in ("fbp-variant", "fbp-given", "fbp-status", "fbp-solution", "fbp-show",
                    "fbp-new", "fbp-load-form", "fbp-form"):
            found = root.select(f".{cls}")
            assert len(found) == 1, (ps.name, cls)
            one[cls] = found[0]
        for cls, tag, kind in (("fbp-new", "button", "button"), ("fbp-show", "button", "button"),
                               ("fbp-load-form", "form", None), ("fbp-form", "form", None)):
            assert one[cls].name == tag and one[cls].get("type") == kind
        assert one["fbp-load-form"].select(".fbp-new") == [one["fbp-new"]]
        assert one["fbp-load-form"].select(".fbp-variant") == [one["fbp-variant"]]
        assert one["fbp-new"].get_text() == "New problem"
        assert one["fbp-show"]["aria-expanded"] == "false"
        assert one["fbp-solution"].has_attr("hidden")
        for q in ps.questions:
            boxes = root.find_all(attrs={"data-q": q.name})
            lines = root.find_all(attrs={"data-feedback": q.name})
            assert len(boxes) == 1 and len(lines) == 1, (ps.name, q.name)
            box, line = boxes[0], lines[0]
            assert box.name == ("select" if q.kind == "choice" else "input"), (ps.name, q.name)
            assert "fbp-answer" in box["class"]
            assert one["fbp-form"] in box.parents
            assert box["aria-describedby"] == line["id"]
            if q.kind == "choice":
                values = [o["value"] for o in box.find_all("option", recursive=False)]
                assert values == ["", *practice.DRAWABLE]
        assert len(root.select(".fbp-answer")) == len(ps.questions)


def test_practice_ids_are_unique_prefixed_and_every_box_is_labelled():
    """All practice blocks on one page (each set's): no id twice on the page, each id under
    "fbp-<set>" or the anchor "practice-<set>", every label's for names an input or select, and
    every input and select (the variant box and the answers) has a label."""
    from fourbar.content import practice

    seen: set[str] = set()
    for ps in practice.SETS:
        soup = _soup(practice_block.html_block(ps.name, "lectures/01-the-planar-4r.md"))
        ids = [e["id"] for e in soup.find_all(id=True)]
        assert len(set(ids)) == len(ids) and not seen & set(ids), ps.name
        seen |= set(ids)
        assert all(i == f"practice-{ps.name}" or i.startswith(f"fbp-{ps.name}-") for i in ids)
        fors = [label["for"] for label in soup.find_all("label")]
        assert all(soup.find(id=f).name in ("input", "select") for f in fors), ps.name
        boxes = [e["id"] for e in soup.find_all(["input", "select"])]
        assert sorted(boxes) == sorted(fors) and len(boxes) == len(ps.questions) + 1, ps.name
        assert practice_block.anchor(ps.name) in ids


def test_practice_assets_resolve_from_the_page_to_the_book_files():
    """The stylesheet and the three scripts, joined to the page's URL (MkDocs' File.url),
    name files under docs/; the kernel comes before the sets and the sets before practice.js."""
    for page in ("lectures/03-velocity.md", "instructors/practice.md", "index.md"):
        soup = _soup(practice_block.html_block("velocity-ratios", page))
        refs = [e.get("href") or e.get("src") for e in soup.find_all(["link", "script"])]
        base = "/" + _site_url(page)
        resolved = [posixpath.normpath(posixpath.join(base, r)).lstrip("/") for r in refs]
        assert resolved == ["assets/practice/practice.css", "assets/explorer/fourbar-kernel.js",
                            "assets/practice/practice-sets.js", "assets/practice/practice.js"]
        assert all((ROOT / "docs" / r).is_file() for r in resolved), page
        assert all(not r.startswith("/") for r in refs)  # relative: the site may live in a folder


def _practice_ctx(root, page="lectures/03-velocity.md"):
    state = {} if root is None else {"root": root}
    return registry.Context(page=page, cache=None, state=state)


def test_place_checks_the_generated_sets_of_the_book_it_builds(tmp_path):
    """With the build's root in the state, a missing or stale practice-sets.js stops the
    build with practice.check's reason; the repository's current copy gives the block."""
    from fourbar.content import practice

    d = directives.Directive("practice", "jerk", "lectures/09-jerk.md", 198)
    with pytest.raises(SiteError, match="missing"):
        practice_block.place(d, _practice_ctx(tmp_path, d.page))
    target = tmp_path / practice.TARGET
    target.parent.mkdir(parents=True)
    target.write_text(practice.generate() + "// edited by hand\n", "utf-8")
    with pytest.raises(SiteError, match="stale"):
        practice_block.place(d, _practice_ctx(tmp_path, d.page))
    for root in (ROOT, None):  # current copy, or no root recorded (nothing to check)
        block = _practice_root(practice_block.place(d, _practice_ctx(root, d.page)))
        assert block["data-set"] == "jerk"


def test_place_refuses_a_set_that_does_not_exist():
    """An unknown set name is a SiteError naming it and listing the sets there are."""
    from fourbar.content import practice

    d = directives.Directive("practice", "no-such-set", "lectures/03-velocity.md", 1)
    with pytest.raises(SiteError) as err:
        practice_block.place(d, _practice_ctx(ROOT))
    msg = str(err.value)
    assert "'no-such-set'" in msg and all(ps.name in msg for ps in practice.SETS)
