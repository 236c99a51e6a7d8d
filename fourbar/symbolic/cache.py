"""On-disk cache of JSON results, keyed on a hash of the code that produced them.

The directory is ``$FOURBAR_CACHE`` if set, else ``$XDG_CACHE_HOME/fourbar`` or
``~/.cache/fourbar``; if that is not usable, a per-user ``fourbar-cache-<uid>`` folder in the
system temp dir. A directory is used only if it is private: created with mode 0700, a real
directory (not a symlink), owned by the current user and writable by nobody else, so another
user cannot plant a result there (issue 12.6).

Each entry is an envelope ``{"format", "name", "key", "sha256", "payload"}``: on load the
SHA-256 of the canonical JSON of the payload, the name and the key must match, and an optional
``validate`` callback must accept the payload. A damaged entry is reported with one line on
stderr and ``None`` is returned, so the caller recomputes (and overwrites it). Writes are
atomic (temporary file, then `os.replace`). No sympy import here.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

FORMAT = 2
"""Version of the envelope format; entries of another format are recomputed."""
MAX_BYTES = 64 * 1024 * 1024
"""Entries larger than this are refused unread (bounded reads)."""


def _private(d: Path) -> bool:
    """True if ``d`` is a real directory owned by us and not writable by group or others."""
    try:
        st = os.lstat(d)
    except OSError:
        return False
    if not stat.S_ISDIR(st.st_mode):
        return False  # a symlink or a file
    if hasattr(os, "getuid") and st.st_uid != os.getuid():
        return False
    return not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _candidates() -> list[Path]:
    env = os.environ.get("FOURBAR_CACHE")
    if env:
        out = [Path(env)]
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        base = Path(xdg) if xdg else Path.home() / ".cache"
        out = [base / "fourbar"]
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    out.append(Path(tempfile.gettempdir()) / f"fourbar-cache-{uid}")
    return out


def cache_dir() -> Path:
    """The private, writable cache directory (created with mode 0700 if needed).

    Raises
    ------
    OSError
        If no candidate directory is private and writable.
    """
    for c in _candidates():
        try:
            if not c.exists() and not c.is_symlink():
                c.parent.mkdir(parents=True, exist_ok=True)
                c.mkdir(mode=0o700)
            if not _private(c):
                continue
            probe = c / f".probe-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return c
        except OSError:
            continue
    raise OSError("no private writable cache directory")


def source_hash(paths: list[Path], extra: str = "") -> str:
    """SHA-256 of the given files' bytes (in sorted path order) and ``extra``."""
    h = hashlib.sha256(extra.encode())
    for p in sorted(paths, key=lambda q: q.name):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:24]


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, indent=1, ensure_ascii=True, allow_nan=False)


def content_hash(value: Any) -> str:
    """SHA-256 of the canonical JSON of ``value`` (the check stored with every entry)."""
    return hashlib.sha256(_canonical(value).encode()).hexdigest()


def _damaged(path: Path, why: str) -> None:
    print(f"fourbar: cache entry {path.name} is damaged ({why}); recomputing", file=sys.stderr)


def entry_path(name: str, key: str) -> Path:
    """Where the entry ``name``/``key`` lives (the directory is created if needed)."""
    return cache_dir() / f"{name}-{key}.json"


def load(name: str, key: str, validate: Callable[[Any], bool] | None = None) -> Any | None:
    """The cached value stored under ``name`` for ``key``, or None if absent or damaged.

    A present but damaged entry (not JSON, wrong envelope, hash mismatch, rejected by
    ``validate``) prints one line on stderr saying so.
    """
    try:
        path = entry_path(name, key)
    except OSError:
        return None
    try:
        st = os.lstat(path)
    except OSError:
        return None  # absent: a plain miss
    if not stat.S_ISREG(st.st_mode):
        _damaged(path, "not a regular file")
        return None
    if st.st_size > MAX_BYTES:
        _damaged(path, "too large")
        return None
    try:
        with path.open(encoding="utf-8") as fh:
            env = json.load(fh)
    except (OSError, ValueError, RecursionError):
        _damaged(path, "not valid JSON")
        return None
    if not isinstance(env, dict) or set(env) != {"format", "name", "key", "sha256", "payload"}:
        _damaged(path, "unexpected layout")
        return None
    if env["format"] != FORMAT or env["name"] != name or env["key"] != key:
        _damaged(path, "written for another entry")
        return None
    try:
        ok = env["sha256"] == content_hash(env["payload"])
    except (ValueError, TypeError):
        ok = False
    if not ok:
        _damaged(path, "content hash mismatch")
        return None
    if validate is not None and not validate(env["payload"]):
        _damaged(path, "payload of the wrong shape")
        return None
    return env["payload"]


def store(name: str, key: str, value: Any) -> None:
    """Store ``value`` (JSON) atomically with its content hash; silently skip when the cache
    is unusable."""
    try:
        d = cache_dir()
    except OSError:
        return
    try:
        env = {"format": FORMAT, "name": name, "key": key, "sha256": content_hash(value),
               "payload": value}
        data = _canonical(env)
    except (TypeError, ValueError):
        return  # not JSON-serialisable (NaN, say): not cached
    try:
        fd, tmp = tempfile.mkstemp(dir=d, prefix=f".{name}-", suffix=".tmp")
    except OSError:
        return
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(data)
        os.replace(tmp, d / f"{name}-{key}.json")
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
