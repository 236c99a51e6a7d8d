"""The one content-addressed store behind both caches (issue 10): a corrupt entry is refused,
writes are atomic, entries are deterministic, and one call clears everything."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from fourbar import store as S
from fourbar.symbolic import cache as symcache


def _json_store(tmp_path, name="t"):
    return S.Store(tmp_path, S.JsonEnvelope(name, 2), lambda k: f"{name}-{k}.json",
                   pattern=f"{name}-*.json")


def _text_store(tmp_path, salt="s"):
    return S.Store(tmp_path, S.HeaderText("fourbar-block/2", salt), lambda k: f"{k}.txt",
                   pattern="*.txt")


def test_a_round_trip_and_the_hash_is_an_independent_sha256(tmp_path):
    st = _json_store(tmp_path)
    st.write("k", {"b": [1, 2.5], "a": "x"})
    assert st.read("k") == ({"a": "x", "b": [1, 2.5]}, None)
    env = json.loads(st.path("k").read_text())
    import hashlib
    canon = json.dumps(env["payload"], sort_keys=True, indent=1, ensure_ascii=True)
    assert env["sha256"] == hashlib.sha256(canon.encode()).hexdigest()


@pytest.mark.parametrize("make", [_json_store, _text_store])
@pytest.mark.parametrize("damage", [
    lambda b: b.replace(b"1.0657", b"1.0658"),
    lambda b: b[: len(b) // 2],
    lambda b: b"",
    lambda b: b"\xff" + b,
])
def test_a_corrupt_entry_is_refused_and_reported(tmp_path, make, damage):
    seen = []
    st = make(tmp_path)
    st.on_damaged = lambda path, key, why: seen.append((path.name, key, why))
    value = "θ = 1.0657" if make is _text_store else {"ratio": "1.0657"}
    st.write("k", value)
    path = st.path("k")
    path.write_bytes(damage(path.read_bytes()))
    got, why = st.read("k")
    assert got is None and why and seen == [(path.name, "k", why)]
    calls = []
    assert st.get_or_compute("k", lambda: calls.append(1) or value) == value
    assert calls == [1] and (st.hits, st.misses, st.repaired) == (0, 1, 1)
    assert st.get_or_compute("k", lambda: calls.append(1) or value) == value and calls == [1]


def test_an_entry_is_not_served_under_another_key_or_salt(tmp_path):
    a, b = _text_store(tmp_path, "salt a"), _text_store(tmp_path, "salt b")
    a.write("k", "from a")
    assert b.read("k")[1] == "content hash differs"
    a.write("j", "j")
    a.path("k").write_bytes(a.path("j").read_bytes())
    assert a.read("k")[1] == "content hash differs"


def test_a_symlinked_or_oversized_entry_is_refused_unread(tmp_path):
    st = _text_store(tmp_path)
    st.write("k", "x")
    target = tmp_path / "elsewhere"
    target.write_bytes(st.path("k").read_bytes())
    st.path("k").unlink()
    st.path("k").symlink_to(target)
    assert st.read("k") == (None, "not a regular file")
    st.path("k").unlink()
    st.write("k", "x" * 100)
    st.max_bytes = 10
    assert st.read("k") == (None, "too large")


def test_writes_are_atomic(tmp_path, monkeypatch):
    """A write that fails half-way leaves the old entry whole and no temporary file."""
    st = _text_store(tmp_path)
    st.write("k", "old")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(S.os, "replace", broken_replace)
    assert st.write("k", "new") is None
    monkeypatch.undo()
    assert st.read("k") == ("old", None)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["k.txt"]


def test_entries_are_deterministic(tmp_path):
    """Same key and value, same bytes (whatever the order of a dict's keys)."""
    a, b = _json_store(tmp_path / "a"), _json_store(tmp_path / "b")
    a.write("k", {"x": 1, "y": [1.5, "z"]})
    b.write("k", {"y": [1.5, "z"], "x": 1})
    assert a.path("k").read_bytes() == b.path("k").read_bytes()
    t1, t2 = _text_store(tmp_path / "c"), _text_store(tmp_path / "d")
    t1.write("k", "line\n")
    t2.write("k", "line\n")
    assert t1.path("k").read_bytes() == t2.path("k").read_bytes()


def test_unencodable_values_and_a_disabled_store_write_nothing(tmp_path):
    st = _json_store(tmp_path)
    assert st.write("k", {"x": float("nan")}) is None and not list(tmp_path.iterdir())
    off = _text_store(tmp_path / "off")
    off.enabled = False
    assert off.get_or_compute("k", lambda: "v") == "v" and not (tmp_path / "off").exists()


def test_clear_removes_only_the_stores_entries(tmp_path):
    st = _json_store(tmp_path, "a")
    other = _json_store(tmp_path, "b")
    st.write("1", [1])
    st.write("2", [2])
    other.write("1", [1])
    assert st.clear() == 2 and other.read("1") == ([1], None)


def test_clear_caches_is_the_one_place(tmp_path, monkeypatch):
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path / "pkg"))
    symcache.store("symbolic", "k", {"a": 1})
    book = tmp_path / "book"
    (book / ".cache" / "fourbar-site" / "ab").mkdir(parents=True)
    (book / ".cache" / "fourbar-site" / "ab" / "x.txt").write_text("x")
    removed = S.clear_caches(book)
    assert len(removed) == 2 and symcache.load("symbolic", "k") is None
    assert not (book / ".cache" / "fourbar-site").exists()


def test_both_caches_are_the_one_store():
    from site_fixtures import cache as sitecache

    assert issubclass(sitecache.BlockCache, sitecache.Store)
    assert sitecache.Store.__qualname__ == S.Store.__qualname__
    assert isinstance(symcache.store_for("symbolic"), S.Store)
    # the site layer loads fourbar/store.py by path (it must not import the package): the same
    # file in a checkout; only in a mutation run (mutmut's copy under build/mutation/<target>/
    # mutants/) is it the checkout's while the tests import the copy, the same text
    site_store, pkg_store = Path(sitecache._store.__file__), Path(S.__file__)
    assert site_store.parts[-2:] == ("fourbar", "store.py")
    if "mutants" in pkg_store.parts:
        assert site_store.read_bytes() == pkg_store.read_bytes()
    else:
        assert os.path.samefile(site_store, pkg_store)


# --- the cold build's prefetch child ---------------------------------------------------------


def _prefetch():
    import site_fixtures

    assert site_fixtures.ROOT.is_dir()  # importing it puts scripts/site on the path
    from fourbar_site import prefetch

    return prefetch


def test_prefetch_waits_for_each_stage_and_then_for_the_end():
    import subprocess
    import sys

    pf = _prefetch()
    child = subprocess.Popen([sys.executable, "-c", "print('symbolic', flush=True); "
                              "print('report', flush=True)"], stdout=subprocess.PIPE, text=True)
    p = pf.Prefetch(child)
    p.wait("symbolic")
    assert "symbolic" in p.done
    p.wait("report")
    assert p.done == {"symbolic", "report"}
    p.close()
    assert p.proc is None and child.returncode == 0
    p.wait("report")  # after the end: returns at once


def test_a_failed_prefetch_child_leaves_the_work_to_the_build():
    import subprocess
    import sys

    pf = _prefetch()
    child = subprocess.Popen([sys.executable, "-c", "raise SystemExit(3)"],
                             stdout=subprocess.PIPE, text=True)
    p = pf.Prefetch(child)
    p.wait("symbolic")  # the child ended without the stage: wait returns, nothing done
    assert p.done == set() and p.proc is None and child.returncode == 3


def test_no_prefetch_when_switched_off_or_when_the_report_is_cached(tmp_path, monkeypatch):
    pf = _prefetch()
    monkeypatch.setenv("FOURBAR_SITE_PREFETCH", "0")
    assert pf.start(tmp_path).proc is None
    monkeypatch.setenv("FOURBAR_SITE_PREFETCH", "1")
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path / "c"))
    from fourbar.paper.verify import report_key

    book = tmp_path / "book"
    (book / "docs").mkdir(parents=True)
    (book / "docs" / "index.md").write_text("# A book without the report\n")
    assert not pf.wanted([book / "docs"]) and pf.start(book).proc is None
    (book / "docs" / "v.md").write_text("<!-- fourbar:verify -->\n")
    assert pf.wanted([book / "docs"])
    symcache.store("report", report_key(), [{"id": "x"}])
    assert pf.start(book).proc is None  # the report is cached: nothing to do
