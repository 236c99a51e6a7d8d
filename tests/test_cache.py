"""The symbolic and verification caches cannot lie (issues 12.6, 13.5): entries live in a
private per-user directory, are verified by content hash, and a damaged entry is recomputed
with one line on stderr that says so."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from fourbar import symbolic
from fourbar.symbolic import cache

TRUE_EQ18 = symbolic.equations()["eq18"]["latex"]


@pytest.fixture
def private(tmp_path, monkeypatch):
    """A fresh private cache dir; derivations replaced by the known-good result (the real
    cold derivation is exercised by tests/test_symbolic.py), counted."""
    d = tmp_path / "cache"
    monkeypatch.setenv("FOURBAR_CACHE", str(d))
    monkeypatch.setattr(symbolic, "_MEMO", {})
    calls = []

    def derive_json():
        calls.append(1)
        return json.loads(json.dumps(GOOD))

    import fourbar.symbolic.derive as derive

    monkeypatch.setattr(derive, "derive_json", derive_json)
    return d, calls


GOOD = symbolic.equations()


def _entry(tmp: Path, name: str) -> Path:
    (path,) = tmp.glob(f"{name}-*.json")
    return path


def _corruptions():
    """(name, function from the entry's text to a damaged text)."""
    def flip_payload(text):  # a changed number in the payload: hash mismatch
        env = json.loads(text)
        env["payload"]["eq18"]["latex"] = env["payload"]["eq18"]["latex"].replace("4", "5")
        return json.dumps(env)

    def truncated(text):
        return text[: len(text) // 2]

    def rehashed_wrong_shape(text):  # a consistent hash, but not the shape of the data
        env = json.loads(text)
        env["payload"] = {"eq18": {"latex": "1.06"}}
        env["sha256"] = cache.content_hash(env["payload"])
        return json.dumps(env)

    def old_format(text):  # the pre-envelope layout: the bare payload
        return json.dumps(json.loads(text)["payload"])

    def other_key(text):  # an entry copied from another key
        env = json.loads(text)
        env["key"] = "0" * 24
        return json.dumps(env)

    return [("flip", flip_payload), ("truncated", truncated), ("shape", rehashed_wrong_shape),
            ("old", old_format), ("key", other_key), ("empty", lambda _: "")]


@pytest.mark.parametrize("name,damage", _corruptions(), ids=[c[0] for c in _corruptions()])
def test_damaged_symbolic_entry_is_recomputed(private, capsys, monkeypatch, name, damage):
    d, calls = private
    assert symbolic.latex("eq18") == TRUE_EQ18 and len(calls) == 1
    assert capsys.readouterr().err == ""
    path = _entry(d, "symbolic")
    path.write_text(damage(path.read_text()))
    monkeypatch.setattr(symbolic, "_MEMO", {})
    assert symbolic.latex("eq18") == TRUE_EQ18 and len(calls) == 2  # recomputed, right
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "damaged" in lines[0] and "recomputing" in lines[0], lines
    monkeypatch.setattr(symbolic, "_MEMO", {})
    assert symbolic.latex("eq18") == TRUE_EQ18 and len(calls) == 2  # repaired on disk
    assert capsys.readouterr().err == ""


def test_entry_that_is_a_symlink(private, capsys, monkeypatch):
    d, calls = private
    symbolic.equations()
    path = _entry(d, "symbolic")
    target = d.parent / "elsewhere.json"
    target.write_text(path.read_text())
    path.unlink()
    path.symlink_to(target)
    monkeypatch.setattr(symbolic, "_MEMO", {})
    assert symbolic.latex("eq18") == TRUE_EQ18 and len(calls) == 2
    assert "not a regular file" in capsys.readouterr().err


def test_cold_derivation_in_a_fresh_process(tmp_path):
    """One real end-to-end run: a damaged entry, a fresh interpreter, the true LaTeX."""
    env = dict(os.environ, FOURBAR_CACHE=str(tmp_path))
    d = tmp_path
    code = "import fourbar.symbolic as s; print(s.latex('eq18'))"
    from fourbar.symbolic import cache as c

    c_env = {"format": c.FORMAT, "name": "symbolic", "key": symbolic.derivation_key(),
             "sha256": "0" * 64, "payload": GOOD}
    (d / f"symbolic-{symbolic.derivation_key()}.json").write_text(json.dumps(c_env))
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == TRUE_EQ18
    assert len(out.stderr.strip().splitlines()) == 1 and "content hash" in out.stderr


def test_cache_dir_is_private(tmp_path, monkeypatch):
    d = tmp_path / "new"
    monkeypatch.setenv("FOURBAR_CACHE", str(d))
    got = cache.cache_dir()
    assert got == d and stat.S_IMODE(d.stat().st_mode) == 0o700


def test_shared_or_foreign_dirs_are_refused(tmp_path, monkeypatch):
    """Issue 12.6: a group/other-writable directory, or a symlink, is never used; the old
    predictable $TMPDIR/fourbar-cache is not even looked at."""
    shared = tmp_path / "shared"
    shared.mkdir()
    shared.chmod(0o777)
    link = tmp_path / "link"
    link.symlink_to(shared)
    monkeypatch.setattr(cache.tempfile, "gettempdir", lambda: str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    for bad in (shared, link):
        monkeypatch.setenv("FOURBAR_CACHE", str(bad))
        got = cache.cache_dir()
        assert got != bad and got.name == f"fourbar-cache-{os.getuid()}"
        assert stat.S_IMODE(got.stat().st_mode) == 0o700
    # the per-user temp fallback itself planted world-writable: no cache at all
    got.chmod(0o777)
    with pytest.raises(OSError):
        cache.cache_dir()
    assert cache.load("symbolic", "x") is None  # and load/store degrade to a miss
    cache.store("symbolic", "x", {"a": 1})


def _fake_report(evidence: str) -> list[dict]:
    from fourbar.paper.verify import report

    return [dict(it, evidence=evidence) for it in report()]


def test_planted_report_is_not_printed(tmp_path, monkeypatch):
    """Issue 12.6: a report planted in the predictable $TMPDIR/fourbar-cache (the old fallback)
    or in a world-writable cache dir is not returned as the result."""
    import fourbar.paper.verify as V

    planted = _fake_report("PLANTED")
    recomputed = _fake_report("RECOMPUTED")
    key = V.report_key()
    tmp = tmp_path / "tmp"
    old = tmp / "fourbar-cache"
    shared = tmp_path / "shared"
    for dd in (old, shared):
        dd.mkdir(parents=True)
        env = {"format": cache.FORMAT, "name": "report", "key": key,
               "sha256": cache.content_hash(planted), "payload": planted}
        (dd / f"report-{key}.json").write_text(json.dumps(env))
    shared.chmod(0o777)
    monkeypatch.setattr(cache.tempfile, "gettempdir", lambda: str(tmp))
    monkeypatch.setenv("FOURBAR_CACHE", str(shared))
    monkeypatch.setattr(V, "_build", lambda: recomputed)
    got = V.report()
    assert {it["evidence"] for it in got} == {"RECOMPUTED"}


def test_damaged_report_entry_is_recomputed(tmp_path, monkeypatch, capsys):
    """The verification report's entry: one changed number is caught by its hash, a wrong
    shape with a consistent hash by the schema check (issue 12.9)."""
    import fourbar.paper.verify as V

    good = _fake_report("GOOD")
    monkeypatch.setenv("FOURBAR_CACHE", str(tmp_path))
    calls = []
    monkeypatch.setattr(V, "_build", lambda: calls.append(1) or json.loads(json.dumps(good)))
    assert V.report() == good and len(calls) == 1
    path = _entry(tmp_path, "report")
    for how in ("number", "shape"):
        data = json.loads(path.read_text())
        for it in data["payload"]:
            if it["id"] == "eq30.thd3_thd2":
                it["correct"] = 1.06
                if how == "shape":
                    it["verdict"] = "bogus"
        if how == "shape":
            data["sha256"] = cache.content_hash(data["payload"])
        path.write_text(json.dumps(data))
        got = V.report()
        assert got == good and [it["correct"] for it in got if it["id"] == "eq30.thd3_thd2"][
            0] == pytest.approx(-1.2593, abs=1e-4)
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "damaged" in err[0], err
    assert len(calls) == 3
