"""The book's published numbers, read from the built HTML, against an independent computation.

Every numeric cell of Tables I, III and IV, wherever the book shows them, and the numbers of
the worked examples (Lectures 1, 3 and 6) are compared with the oracle of
``fourbar.paper.geometry``/``fourbar.paper.numbers`` (loop-closure geometry in mpmath, no
``fourbar`` core, no site code). A cell is right when it is the oracle's value rounded to the
decimals it shows, and it shows four decimals unless the value is an integer or infinite
(issue 22: a sign dropped, a digit lost or an angle wrapped wrongly changes the book).
"""

from __future__ import annotations

import functools
import html as _html
import math
import re
from pathlib import Path

import pytest
from site_fixtures import BuiltSite, cold_site

from fourbar.paper import geometry, numbers

A = (5, 6, 8, 2)
THETA1 = 45.0


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def pose() -> geometry.Pose:
    p = geometry.pose(A, THETA1, "minus")
    assert p is not None
    return p


@pytest.fixture(scope="module")
def pose10() -> geometry.Pose:
    """Table I's pose with the input at 10 rad/s (the acceleration lecture's example)."""
    p = geometry.pose(A, THETA1, "minus", omega1=10.0)
    assert p is not None
    return p


# --- reading the HTML --------------------------------------------------------------------

TABLE = re.compile(r'<div class="fb-table" id="table-(?P<n>[1-4])">(?P<body>.*?)</table>', re.S)
CELL = re.compile(r'<th scope="row">\\\((?P<label>.*?)\\\)</th>(?:<td class="fb-sep">=</td>)?'
                  r'<td class="fb-value[^"]*">(?P<text>[^<]*)')


_KATEX_START = re.compile(r'<span class="katex(?P<display>-display)?"[^>]*>')
_SPAN = re.compile(r"<span\b|</span>")
_TEX = re.compile(r'<annotation encoding="application/x-tex">(?P<tex>.*?)</annotation>', re.S)


def untypeset(html: str) -> str:
    """The page as its author wrote it: every formula KaTeX typeset at build time (HTML and
    MathML, the TeX kept in the MathML's annotation) put back as ``\\(TeX\\)`` or
    ``\\[TeX\\]``, so the tests read the numbers a formula shows from its source text."""
    out, pos = [], 0
    while (m := _KATEX_START.search(html, pos)) is not None:
        depth, end = 1, m.end()
        while depth:
            t = _SPAN.search(html, end)
            assert t is not None, "unbalanced span in typeset math"
            depth += 1 if t[0] == "<span" else -1
            end = t.end()
        tex = _TEX.search(html, m.end(), end)
        assert tex is not None, "typeset math without its TeX annotation"
        left, right = (r"\[", r"\]") if m["display"] else (r"\(", r"\)")
        out += [html[pos:m.start()], left, tex["tex"], right]
        pos = end
    return "".join(out) + html[pos:]


def table_cells(page: str, number: int) -> list[dict[str, str]]:
    """{label: cell text} of every occurrence of Table ``number`` in the HTML ``page``."""
    page = untypeset(page)
    return [{c["label"]: _html.unescape(c["text"]).strip() for c in CELL.finditer(m["body"])}
            for m in TABLE.finditer(page) if int(m["n"]) == number]


def tables(site: Path, number: int) -> list[tuple[str, dict[str, str]]]:
    """(page, {label: cell text}) of every occurrence of Table ``number`` in the site."""
    found = [(str(page.relative_to(site)), cells) for page in sorted(site.rglob("*.html"))
             for cells in table_cells(page.read_text(encoding="utf-8"), number)]
    assert found, f"Table {number} is on no page"
    return found


def shown(text: str) -> tuple[float, int]:
    """(value, decimals shown) of a cell's text such as ``-154.3136°`` or ``14.7804 rad/s``."""
    t = text.split()[0].removesuffix("°").replace("−", "-")
    if t in ("∞", "-∞"):
        return (math.inf if t == "∞" else -math.inf), 0
    assert re.fullmatch(r"-?[0-9]+(?:\.[0-9]+)?", t), text
    return float(t), len(t.partition(".")[2])


def assert_rounds_to(text: str, truth: float, angle: bool = False, what: str = "") -> None:
    """The cell ``text`` is ``truth`` rounded to the decimals it shows (four, unless the true
    value is an integer or infinite); angles compare modulo 360 degrees."""
    value, dec = shown(text)
    if math.isinf(truth):
        assert value == truth, (what, text, truth)
        return
    integral = abs(truth - round(truth)) < 1e-9
    assert dec == 4 or (integral and dec == 0), (what, text, "four decimals expected")
    err = value - truth
    if angle:
        err = (err + 180.0) % 360.0 - 180.0
    assert abs(err) <= 0.5 * 10.0**-dec + 1e-9, (what, text, truth)
    if not angle and value != 0:
        assert math.copysign(1, value) == math.copysign(1, truth), (what, text, truth)


def deg(rad: float) -> float:
    return math.degrees(float(rad))


# --- Tables I, III and IV ----------------------------------------------------------------


def check_table_1(found: list[tuple[str, dict[str, str]]], pose: geometry.Pose) -> None:
    """Every (where, cells) of Table I against the oracle's pose."""
    truth = {f"a_{i}": float(a) for i, a in enumerate(A, 1)}
    truth |= {f"\\theta_{i}": deg(pose.theta[i - 1]) for i in (1, 2, 3, 4)}
    for x, y in (("13", "14"), ("13", "12"), ("24", "12"), ("24", "23")):
        truth[f"d_{{P_{{{x}}}P_{{{y}}}}}"] = float(pose.dist[f"d_P{x}P{y}"])
    for page, cells in found:
        assert set(cells) == set(truth), page
        for label, text in cells.items():
            assert_rounds_to(text, truth[label], angle=label.startswith("\\theta"),
                             what=f"{page} Table I {label}")


@pytest.mark.slow
def test_table_1_cells_are_the_true_values(built_site, pose):
    check_table_1(tables(built_site.path, 1), pose)


def _match_rows(rows: list[dict[str, float]], theta1s: list[float]) -> list[dict[str, float]]:
    """The oracle rows in the order of the table's input angles (nearest modulo 360)."""
    out, free = [], list(rows)
    for t in theta1s:
        best = min(free, key=lambda r: abs((r["theta1"] - t + 180.0) % 360.0 - 180.0))
        free.remove(best)
        out.append(best)
    return out


@functools.cache  # computed once per process (mutation testing forks after the first run)
def table3_oracle() -> list[dict[str, float]]:
    oracle = numbers.table3("minus")
    rows = oracle["critical"] + oracle["infinite"]
    assert len(rows) == 4
    return rows


@functools.cache
def table4_oracle() -> list[dict[str, float]]:
    rows = [{"theta1": r["theta1"], "omega4": r["thetadot4"], "alpha4": r["thetaddot4"]}
            for r in numbers.table4("minus", omega1=10.0)]
    assert len(rows) == 2
    return rows


@pytest.mark.slow
def test_table_3_cells_are_the_true_values(built_site):
    check_table_3(tables(built_site.path, 3), table3_oracle())


@pytest.mark.slow
def test_table_4_cells_are_the_true_values(built_site):
    check_table_4(tables(built_site.path, 4), table4_oracle())


def check_table_3(found: list[tuple[str, dict[str, str]]], rows: list[dict[str, float]]) -> None:
    """Every (where, cells) of Table III against the oracle's rows."""
    for page, cells in found:
        assert len(cells) == 12, page
        t1 = [shown(cells[f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}"])[0] for j in (1, 2, 3, 4)]
        for j, row in enumerate(_match_rows(rows, t1), 1):
            where = f"{page} Table III row {j}"
            assert_rounds_to(cells[f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}"], row["theta1"],
                             angle=True, what=where)
            assert_rounds_to(cells[f"P_{{13_{j}}}"], row["P13"], what=where)
            ratio = cells[f"\\left(\\dot\\theta_4/\\dot\\theta_1\\right)_{j}"]
            assert_rounds_to(ratio, 1.0 if math.isinf(row["P13"]) else row["ratio"], what=where)


def check_table_4(found: list[tuple[str, dict[str, str]]], rows: list[dict[str, float]]) -> None:
    """Every (where, cells) of Table IV against the oracle's columns."""
    for page, cells in found:
        assert len(cells) == 6, page
        t1 = [shown(cells[f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}"])[0] for j in (1, 2)]
        for j, row in enumerate(_match_rows(rows, t1), 1):
            where = f"{page} Table IV column {j}"
            assert_rounds_to(cells[f"\\theta_{{1_{{\\mathrm{{crit}}_{j}}}}}"], row["theta1"],
                             angle=True, what=where)
            assert_rounds_to(cells[f"\\dot\\theta_{{4_{{\\mathrm{{crit}}_{j}}}}}"], row["omega4"],
                             what=where)
            assert_rounds_to(cells[f"\\ddot\\theta_{{4_{{\\max_{j}}}}}"], row["alpha4"],
                             what=where)


# --- the worked examples -------------------------------------------------------------------


CODE = re.compile(r"<(pre|code)\b.*?</\1>", re.S)


def _page_text(site: Path, lecture: str) -> str:
    """The page's HTML without its code blocks and spans (a snippet's printed output would
    show a number the prose got wrong), entities decoded."""
    page = untypeset((site / "lectures" / lecture / "index.html").read_text("utf-8"))
    return _html.unescape(CODE.sub(" ", page))


NUM = r"(?P<v>[-−]?[0-9]+(?:\.[0-9]+)?)"


def _found(text: str, context: str) -> list[float]:
    """Every number the regex ``context`` (with ``NUM`` where the number is) finds."""
    return [float(m["v"].replace("−", "-")) for m in re.finditer(context, text)]


def _check(site: Path, lecture: str, expected: list[tuple[str, str, float, int]],
           angle: bool = False) -> None:
    """For each (name, context regex, true value, decimals): some number the context finds
    on the page is the true value with that many decimals, its sign included."""
    text = _page_text(site, lecture)
    wrong = {}
    for name, context, truth, dec in expected:
        got = _found(text, context.replace("NUM", NUM))
        want = round(truth, dec)
        ok = [g for g in got if abs(((g - want + 180) % 360 - 180) if angle else g - want)
              <= 0.5 * 10.0**-dec + 1e-9]
        if not ok:
            wrong[name] = (f"{truth:.{dec}f}", got)
    assert not wrong, f"{lecture}: (true value, numbers found) {wrong}"


@pytest.mark.slow
def test_lecture_1_worked_example(built_site):
    plus = geometry.pose(A, THETA1, "plus")
    minus = geometry.pose(A, THETA1, "minus")
    assert plus is not None and minus is not None
    m, p = deg(minus.theta[3]), deg(plus.theta[3])
    _check(built_site.path, "01-the-planar-4r", [
        ("theta4 = psi - delta", r"\\theta_4 = \\psi - \\delta = NUM\^\\circ", m, 4),
        ("theta4 = psi + delta", r"\\theta_4 = \\psi \+ \\delta = NUM\^\\circ", p, 4),
        ("solve, mode minus", r"\\\(NUM\^\\circ\\\)</span> in mode\s+\"minus\"", m, 4),
        ("solve, mode plus", r"\\\(NUM\^\\circ\\\)</span> in mode \"plus\"", p, 4),
    ], angle=True)
    x, y = (float(c) for c in minus.points["P23"])
    _check(built_site.path, "01-the-planar-4r", [
        ("P23 x", r"a_3\\sin\\theta_4\) =\s*\(NUM,", x, 4),
        ("P23 y", r"a_3\\sin\\theta_4\) =\s*\([-−0-9.]+,\\\s*NUM\)", y, 4),
    ])


@pytest.mark.slow
def test_lecture_3_worked_example(built_site, pose):
    w = [float(x) for x in pose.omega]  # joint rates at thetadot1 = 1 rad/s
    expected = []
    for i, j in ((4, 1), (3, 2), (1, 2), (4, 2), (3, 1), (4, 3)):
        row = (rf"\\\(\\dot\\theta_{i}/\\dot\\theta_{j}\\\)</span></td>\s*"
               r"<td[^>]*>NUM</td>")
        expected.append((f"table row theta{i}'/theta{j}'", row, w[i - 1] / w[j - 1], 4))
    for i in (2, 3, 4):
        expected.append((f"theta{i}'", rf"\\dot\\theta_{i} = NUM\\\)", w[i - 1], 4))
    expected.append(("MA", r"\\text\{MA\} = \\dot\\theta_1/\\dot\\theta_4 = NUM", w[0] / w[3], 4))
    assert w[1] < 0 and -1 < w[1]  # theta2' = -0.25...: a sign a formatter could drop
    _check(built_site.path, "03-velocity", expected)


@pytest.mark.slow
def test_lecture_6_worked_example(built_site, pose10):
    _check(built_site.path, "06-acceleration", [
        ("v1", r"v_1 = NUM\\\)", math.tan(math.radians(THETA1) / 2), 6),
        ("v4", r"v_4 = NUM\\\)", math.tan(float(pose10.theta[3]) / 2), 6),
        ("theta4'", r"\\dot\\theta_4 = NUM\\\)</span> rad/s", float(pose10.omega[3]), 4),
        ("theta4''", r"\\ddot\\theta_4 = NUM\\\)</span> rad/s²", float(pose10.alpha[3]), 4),
        ("v1''", r"\\ddot v_1 = [^=]*= NUM\\\)", float(pose10.vddot(1)), 4),
    ])
