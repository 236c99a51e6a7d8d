"""On-disk cache of JSON results, keyed on a hash of the code that produced them.

A thin layer over the project's one store, `fourbar.store` (its ``JsonEnvelope``
entries in the package's private cache directory); what stays here is only what
is particular to these entries: one file ``<name>-<key>.json`` per result, and the line on
stderr that reports a damaged one.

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

import sys
import tempfile  # noqa: F401 - kept importable as cache.tempfile (tests patch gettempdir)
from collections.abc import Callable
from pathlib import Path
from typing import Any

from fourbar.store import (
    MAX_BYTES,
    JsonEnvelope,
    Store,
    files_digest,
    json_hash,
    user_cache_dir,
)
from fourbar.store import canonical_json as _canonical  # noqa: F401 - the old private name
from fourbar.store import is_private as _private  # noqa: F401 - the old private name
from fourbar.store import user_cache_candidates as _candidates  # noqa: F401

__all__ = ["FORMAT", "MAX_BYTES", "cache_dir", "content_hash", "entry_path", "load",
           "source_hash", "store", "store_for"]

FORMAT = 2
"""Version of the envelope format; entries of another format are recomputed."""


def cache_dir() -> Path:
    """The private, writable cache directory (created with mode 0700 if needed).

    Raises
    ------
    OSError
        If no candidate directory is private and writable.
    """
    return user_cache_dir()


def source_hash(paths: list[Path], extra: str = "") -> str:
    """SHA-256 of the given files' bytes (in sorted path order) and ``extra``."""
    return files_digest(paths, extra)


def content_hash(value: Any) -> str:
    """SHA-256 of the canonical JSON of ``value`` (the check stored with every entry)."""
    return json_hash(value)


def _damaged(path: Path, why: str) -> None:
    print(f"fourbar: cache entry {path.name} is damaged ({why}); recomputing", file=sys.stderr)


def store_for(name: str) -> Store:
    """The store of the results called ``name`` (``"symbolic"``, ``"report"``, ...)."""
    return Store(cache_dir, JsonEnvelope(name, FORMAT), lambda key: f"{name}-{key}.json",
                 pattern=f"{name}-*.json", on_damaged=lambda path, _key, why: _damaged(path, why))


def entry_path(name: str, key: str) -> Path:
    """Where the entry ``name``/``key`` lives (the directory is created if needed)."""
    return store_for(name).path(key)


def load(name: str, key: str, validate: Callable[[Any], bool] | None = None) -> Any | None:
    """The cached value stored under ``name`` for ``key``, or None if absent or damaged.

    A present but damaged entry (not JSON, wrong envelope, hash mismatch, rejected by
    ``validate``) prints one line on stderr saying so.
    """
    st = store_for(name)
    value, why = st.read(key)
    if value is None or validate is None or validate(value):
        return value
    _damaged(st.path(key), "payload of the wrong shape")
    return None


def store(name: str, key: str, value: Any) -> None:
    """Store ``value`` (JSON) atomically with its content hash; silently skip when the cache
    is unusable or the value is not JSON (NaN, say)."""
    store_for(name).write(key, value)
