"""Small functions of the site layer at their edges: the cache's entry format and counters,
the number formatter, the value evaluator's bounds and messages (issue 22: mutation testing
found each of these unchecked)."""

from __future__ import annotations

import logging

import pytest
from site_fixtures import SiteError, cache, text, values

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
