"""The site's block cache cannot lie, the value evaluator is bounded, and a bad explorer pose
stops the build (issue 13, items 5 and 6); the directive registry is the one table of kinds.

The build tests use a one-lecture book in a temporary directory (a build takes a second or
two), each with a cache of its own.
"""

from __future__ import annotations

import logging
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from site_fixtures import ROOT, SiteError, cache, directives, providers, registry, text, values

MAGIC, BlockCache = cache.MAGIC, cache.BlockCache

# --- the cache (fast) --------------------------------------------------------------------


def _entries(cache: BlockCache) -> list[Path]:
    return sorted(cache.directory.rglob("*.txt"))


def _calls() -> tuple[list[int], object]:
    calls = [0]

    def compute() -> str:
        calls[0] += 1
        return "θ = 1.0657"

    return calls, compute


@pytest.mark.parametrize("damage", [
    lambda b: b.replace(b"1.0657", b"1.06"),    # the edit: another number
    lambda b: b[: len(b) // 2],                          # truncated
    lambda b: b"",                                       # empty
    lambda b: b.split(b"\n", 1)[1],                      # the old format: no header
    lambda b: b"\xff\xfe" + b,                           # not UTF-8
    lambda b: b.replace(MAGIC.encode(), b"fourbar-block/1"),  # another format version
])
def test_a_damaged_entry_is_recomputed_and_said_so(tmp_path, caplog, damage):
    cache = BlockCache(tmp_path, "salt")
    calls, compute = _calls()
    assert cache.get_or_compute("value x", compute) == "θ = 1.0657"
    assert cache.get_or_compute("value x", compute) == "θ = 1.0657" and calls == [1]
    (entry,) = _entries(cache)
    entry.write_bytes(damage(entry.read_bytes()))
    with caplog.at_level(logging.INFO, logger="mkdocs.plugins.fourbar_site"):
        assert cache.get_or_compute("value x", compute) == "θ = 1.0657"
    assert calls == [2] and cache.repaired == 1
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 1 and "'value x' was damaged" in lines[0] and "recomputed" in lines[0]
    assert cache.get_or_compute("value x", compute) == "θ = 1.0657" and calls == [2]  # rewritten


def test_an_entry_moved_to_another_key_is_not_served(tmp_path):
    """The hash covers the key: a sound entry copied over another key's entry is refused."""
    cache = BlockCache(tmp_path, "salt")
    cache.get_or_compute("a", lambda: "1.0")
    cache.get_or_compute("b", lambda: "2.0")
    a, b = (cache._path(k) for k in "ab")
    b.write_bytes(a.read_bytes())
    assert cache.get_or_compute("b", lambda: "2.0") == "2.0" and cache.repaired == 1


def test_a_disabled_cache_reads_and_writes_nothing(tmp_path):
    cache = BlockCache(tmp_path / "c", "salt", enabled=False)
    assert cache.get_or_compute("k", lambda: "x") == "x"
    assert not (tmp_path / "c").exists() and cache.misses == 1


# --- the evaluator's bounds (fast) ----------------------------------------------------------


@pytest.mark.parametrize("expr, message", [
    ("9**9**9", "9 ** 387420489 in '9**9**9' would be an integer of over 1024 bits"),
    ("2**1025", "would be an integer of over 1024 bits"),
    ("2**1000 * 2**1000", "would be an integer of over 1024 bits"),
    ("'ab' * 10**6", "would be a sequence of over 10000 items"),
    ("10**6 * [1]", "would be a sequence of over 10000 items"),
    ("2.0 ** 10000", "overflows"),
    ("f(**d)", "** unpacking is not allowed"),
])
def test_the_value_evaluator_is_bounded(expr, message):
    start = time.perf_counter()
    with pytest.raises(SiteError, match=r"^fourbar:value: ") as err:
        values.evaluate(expr, {"f": print, "d": {}})
    assert message in str(err.value) and "\n" not in str(err.value)
    assert time.perf_counter() - start < 5  # not a timing assert of the code: a hang guard


def test_values_within_the_bounds_are_exact():
    assert values.evaluate("2**1000", {}) == 2**1000
    assert values.evaluate("-2**2 + 3 * 'ab'.count('a')", {}) == -1
    assert values.evaluate("[1, 2, 3][1:]", {}) == [2, 3]
    assert values.evaluate("(1, 2)[-1] / 4", {}) == 0.5
    with pytest.raises(SiteError, match="not allowed"):
        values.evaluate("2 // 1", {})


def test_a_slow_value_is_stopped_with_a_clear_message():
    def slow() -> float:
        end = time.monotonic() + 30
        while time.monotonic() < end:
            pass
        return 1.0

    with pytest.raises(SiteError, match=r"ran over 0\.2 s; compute it in Python"):
        values.evaluate("slow()", {"slow": slow}, time_limit=0.2)


# --- one formatter, one escaper per format (fast) -------------------------------------------


def test_the_number_formatter():
    assert text.number(-0.5) == "-0.5000"  # a negative value keeps its sign
    assert text.number(-0.00004) == "0.0000"  # a negative zero does not
    assert text.number(-0.00004, ".1e") == "-4.0e-05"
    assert text.number(-1e-9, "g") == "-1e-09" and text.number(-0.0, "g") == "0"
    assert text.number(float("inf")) == "∞" and text.number(float("-inf")) == "-∞"
    assert text.number(2.5, ".0f") == "2"  # round half to even, as format() does
    with pytest.raises(SiteError, match="NaN"):
        text.number(float("nan"))
    with pytest.raises(SiteError, match="bad format"):
        text.number(1.0, "q")
    assert text.printed(45.0) == "45" and text.printed(0.70141) == "0.7014"
    assert text.printed(-154.31362) == "-154.3136"


def test_the_escapers():
    assert text.html("""a<b & "c" it's""") == "a&lt;b &amp; &quot;c&quot; it's"
    assert text.markdown("a*b_c|d<e> `x` #1 \\ [y]") == r"a\*b\_c\|d\<e\> \`x\` \#1 \\ [y]"


# --- the registry (fast) -------------------------------------------------------------------


def test_every_kind_has_a_parser_and_a_renderer():
    assert set(directives.KINDS) == set(registry.KINDS)
    for name, kind in registry.KINDS.items():
        assert directives.KINDS[name] is kind.block
        assert (kind.compute is None) != (kind.place is None), name  # exactly one renderer
        assert kind.pattern is not None or name == "value"


def test_the_registry_renders_through_the_cache(tmp_path):
    cache = BlockCache(tmp_path, "salt")
    ctx = registry.Context(page="lectures/01-x.md", cache=cache)
    d = directives.Directive("value", "example_grashof_margin fmt=.1f", "lectures/01-x.md", 1)
    assert registry.render_directive(d, ctx) == "1.0"
    assert registry.render_directive(d, ctx) == "1.0" and (cache.hits, cache.misses) == (1, 1)
    eq = directives.Directive("eq", "3", "lectures/01-x.md", 2)
    registry.render_directive(eq, ctx)
    with pytest.raises(SiteError, match="#eq-3 appears twice"):
        registry.render_directive(eq, ctx)
    plain = registry.Context(page="p.md", cache=cache, plain=True)
    assert registry.render_directive(directives.Directive("table", "2", "p.md", 1), plain) == (
        '<div id="table-2"></div>')


def test_an_explorer_pose_outside_the_range_of_motion_is_refused():
    # a triple-rocker: theta1 must lie within +-127.38 deg (cos = (a1^2+a4^2-(a2+a3)^2)/(2a1a4))
    with pytest.raises(SiteError, match=r"fourbar:explorer theta1=180 \(mode minus\): theta1 "
                                        r"outside the range of motion"):
        providers.explorer_pose((7.0, 13.0, 8.0, 16.0), 180.0, "minus")
    assert '"1": 90.0' in providers.explorer_pose((7.0, 13.0, 8.0, 16.0), 90.0, "plus")


# --- builds of a one-lecture book -----------------------------------------------------------

LECTURE = """\
# X

The class is <!-- fourbar:value Linkage(5, 6, 8, 2).grashof -->, the ratio
<!-- fourbar:value analyze(Linkage(5, 6, 8, 2), 45.0).ratios[4, 1] fmt=.4f --> and the margin
<!-- fourbar:value example_grashof_margin fmt=.2f -->.

<!-- fourbar:eq 3 -->

<!-- fourbar:table 1 -->

<!-- fourbar:figure fig1 -->

<!-- fourbar:explorer 5 6 8 2 theta1=45 -->
"""


def _book(tmp_path: Path, lecture: str = LECTURE) -> Path:
    (tmp_path / "docs").mkdir(exist_ok=True)
    (tmp_path / "lectures").mkdir(exist_ok=True)
    (tmp_path / "docs" / "index.md").write_text("# Home\n")
    (tmp_path / "lectures" / "01-x.md").write_text(lecture)
    hooks = ROOT / "scripts" / "site" / "hooks.py"
    (tmp_path / "mkdocs.yml").write_text(textwrap.dedent(f"""\
        site_name: t
        hooks: [{hooks}]
        nav: [index.md, lectures/01-x.md]
        """))
    return tmp_path


def _build(book: Path, dest: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "FOURBAR_SITE_CACHE_DIR": str(book / "cache"),
           "SOURCE_DATE_EPOCH": "1700000000", "NO_MKDOCS_2_WARNING": "1"}
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir",
                           str(book / dest)], cwd=book, capture_output=True, text=True,
                          timeout=300, check=False, env=env)


def _page(book: Path, dest: str) -> str:
    return (book / dest / "lectures" / "01-x" / "index.html").read_text(encoding="utf-8")


def _kind(body: str) -> str:
    if body.startswith('{"svg"'):
        return "figure"
    if '"fourbar-explorer/' in body[:200]:
        return "explorer"
    if body.startswith('{"1"'):
        return "explorer-pose"
    if 'class="fb-table"' in body:
        return "table"
    if 'class="arithmatex fb-eq"' in body:
        return "eq"
    return "value"


def test_every_kind_of_damaged_cache_entry_is_recomputed_by_the_build(tmp_path):
    """Corrupt each kind of cached block (a value changed to 1.06, a figure and the explorer's
    data truncated, a table cell and an equation edited): the next build says so, once per
    entry, and publishes exactly what a build from an empty cache does."""
    book = _book(tmp_path)
    first = _build(book, "site1")
    assert first.returncode == 0, first.stderr[-3000:]
    html = _page(book, "site1")
    # the numbers, from an independent route: 5 + 6 - (2 + 8); the ratio as Table I's P13
    assert "The class is drag-link" in html and "the margin\n1.00." in html
    entries = {}
    for path in sorted((book / "cache").rglob("*.txt")):
        body = path.read_text(encoding="utf-8").partition("\n")[2]
        entries.setdefault(_kind(body), []).append((path, body))
    assert set(entries) == {"value", "eq", "table", "figure", "explorer", "explorer-pose"}
    damaged = 0
    for kind, items in entries.items():
        for path, _body in items:
            raw = path.read_bytes()
            if kind == "value":
                header = raw.partition(b"\n")[0]
                path.write_bytes(header + b"\n1.06")
            elif kind in ("figure", "explorer"):
                path.write_bytes(raw[: len(raw) // 3])
            else:  # one character of the block edited (a digit of the table, TeX of the eq)
                header, _, block = raw.partition(b"\n")
                path.write_bytes(header + b"\n" + block.replace(b"5", b"6", 1))
            damaged += 1
    second = _build(book, "site2")
    assert second.returncode == 0, second.stderr[-3000:]
    said = [line for line in second.stderr.splitlines() if "was damaged" in line]
    assert len(said) == damaged, said
    assert all("recomputed" in line for line in said)
    assert _page(book, "site2") == html
    for rel in ("figures/fig1.svg", "assets/explorer/linkage-5-6-8-2.json"):
        assert (book / "site2" / rel).read_bytes() == (book / "site1" / rel).read_bytes()
    third = _build(book, "site3")  # repaired entries are served again
    assert "was damaged" not in third.stderr and "0 computed\n" in third.stderr + "\n"


def test_a_value_that_would_not_end_fails_the_build_fast(tmp_path):
    book = _book(tmp_path, "# X\n\nBig: <!-- fourbar:value 9**9**9 -->.\n")
    proc = _build(book, "site")
    assert proc.returncode != 0
    assert "lectures/01-x.md:3: fourbar:value: 9 ** 387420489" in proc.stderr


def test_an_explorer_outside_the_range_of_motion_fails_the_build(tmp_path):
    book = _book(tmp_path, "# X\n\n<!-- fourbar:explorer 7 13 8 16 theta1=180 -->\n")
    proc = _build(book, "site")
    assert proc.returncode != 0
    assert ("lectures/01-x.md:3: fourbar:explorer theta1=180 (mode minus): theta1 outside the "
            "range of motion") in proc.stderr
