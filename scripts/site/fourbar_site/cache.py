"""On-disk cache of computed blocks, each entry verified by its content hash before it is used.

A thin layer over the project's one store, :mod:`fourbar.store` (its ``HeaderText``
entries): what stays here is what is particular to the site, namely the location
``.cache/fourbar-site/`` next to ``mkdocs.yml``, the ``FOURBAR_SITE_CACHE=0`` switch and the
INFO line that reports a repaired entry.

A block's key is the SHA-256 of (its directive text, the digest of every source file that can
change its output: the ``fourbar`` package and this site layer). So an edit to the package or
to a renderer invalidates exactly what it should, a warm rebuild never imports ``fourbar``, and
a cached build is byte-identical to a cold one (blocks are pure functions of their key).

Each entry is one header line, ``fourbar-block/2 sha256=<hex>``, and the block's text; the hash
covers the salt, the key and the text. An entry whose header or hash does not match (edited,
truncated, written by another version, unreadable) is never served: the block is recomputed,
the entry rewritten, and one INFO line says so (issue 13, item 5).

Set ``FOURBAR_SITE_CACHE=0`` to bypass it (reads and writes).
"""

from __future__ import annotations

import importlib.util
import logging
import os
import sys
from collections.abc import Callable
from pathlib import Path


def _load_store():
    """:mod:`fourbar.store`, loaded from its file beside this site layer without importing the
    ``fourbar`` package: the hooks decide which checkout's package a build shows (it must be
    the book's, first on ``sys.path`` once ``on_config`` ran), and a warm build imports none."""
    name = "_fourbar_store"
    if name in sys.modules:
        return sys.modules[name]
    path = Path(__file__).resolve().parents[3] / "fourbar" / "store.py"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:  # pragma: no cover - a broken checkout
        raise ImportError(f"fourbar.store not found at {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


_store = _load_store()
HeaderText, Store, sha256_hex, tree_digest = (
    _store.HeaderText, _store.Store, _store.sha256_hex, _store.tree_digest)

log = logging.getLogger("mkdocs.plugins.fourbar_site")

#: The first word of an entry's header: the entry format's version.
MAGIC = "fourbar-block/2"

__all__ = ["MAGIC", "BlockCache", "tree_digest"]


def _short(key: str, limit: int = 60) -> str:
    return key if len(key) <= limit else key[: limit - 1] + "…"


class BlockCache(Store):
    """A directory of text blocks addressed by key; writes are atomic, reads are verified.

    The site's one cache: every computed block (equations, tables, values, figures, explorer
    data, ...) goes through ``get_or_compute``. ``hits``, ``misses`` and ``repaired`` count
    what a build did (a repaired entry is a miss too)."""

    def __init__(self, directory: Path, salt: str, enabled: bool = True) -> None:
        self.salt = salt
        super().__init__(
            directory, HeaderText(MAGIC, salt), self._layout, pattern="??/*.txt",
            enabled=enabled and os.environ.get("FOURBAR_SITE_CACHE", "1") != "0",
            on_damaged=self._report)

    def _layout(self, key: str) -> str:
        digest = sha256_hex(f"{self.salt}\0{key}")
        return f"{digest[:2]}/{digest}.txt"

    @staticmethod
    def _report(path: Path, key: str, why: str) -> None:
        log.info("fourbar site: cache entry %s for %r was damaged (%s): recomputed",
                 path.name[:12], _short(key), why)

    def _path(self, key: str) -> Path:
        return self.path(key)

    def _hash(self, key: str, text: str) -> str:
        return self.codec.hash(key, text)

    def _entry(self, key: str, text: str) -> bytes:
        return self.codec.encode(key, text)

    def _read(self, path: Path, key: str) -> tuple[str | None, str]:
        """(text, "") for a sound entry at ``path``, else (None, why it is not)."""
        try:
            raw = _store.read_bounded(path, self.max_bytes)
            if raw is None:
                return None, "absent"
            return self.codec.decode(key, raw), ""
        except _store.Damaged as exc:
            return None, str(exc)

    def get_or_compute(self, key: str, compute: Callable[[], str]) -> str:
        """Return the cached text for ``key``, computing and storing it on a miss or when the
        stored entry fails its check."""
        return super().get_or_compute(key, compute)
