"""On-disk cache of computed blocks, each entry verified by its content hash before it is used.

A block's key is the SHA-256 of (its directive text, the digest of every source file that can
change its output: the ``fourbar`` package and this site layer). So an edit to the package or
to a renderer invalidates exactly what it should, a warm rebuild never imports ``fourbar``, and
a cached build is byte-identical to a cold one (blocks are pure functions of their key).

Each entry is one header line, ``fourbar-block/2 sha256=<hex>``, and the block's text; the hash
covers the salt, the key and the text. An entry whose header or hash does not match (edited,
truncated, written by another version, unreadable) is never served: the block is recomputed,
the entry rewritten, and one INFO line says so (issue 13, item 5).

The cache lives in ``.cache/fourbar-site/`` next to ``mkdocs.yml`` (git-ignored). Set
``FOURBAR_SITE_CACHE=0`` to bypass it (reads and writes).
"""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

log = logging.getLogger("mkdocs.plugins.fourbar_site")

#: The first word of an entry's header: the entry format's version.
MAGIC = "fourbar-block/2"


def tree_digest(roots: Iterable[Path], suffixes: tuple[str, ...] = (".py", ".json")) -> str:
    """Digest of the relative paths and bytes of every source file under ``roots``."""
    h = hashlib.sha256()
    for root in roots:
        if root.is_file():
            files = [root]
            base = root.parent
        else:
            files = sorted(
                p for p in root.rglob("*") if p.suffix in suffixes and "__pycache__" not in p.parts
            )
            base = root
        for p in files:
            h.update(str(p.relative_to(base)).encode() + b"\0")
            h.update(p.read_bytes() + b"\0")
    return h.hexdigest()


def _short(key: str, limit: int = 60) -> str:
    return key if len(key) <= limit else key[: limit - 1] + "…"


class BlockCache:
    """A directory of text blocks addressed by key; writes are atomic, reads are verified.

    The site's one cache: every computed block (equations, tables, values, figures, explorer
    data, ...) goes through ``get_or_compute``. ``hits``, ``misses`` and ``repaired`` count
    what a build did (a repaired entry is a miss too)."""

    def __init__(self, directory: Path, salt: str, enabled: bool = True) -> None:
        self.directory = directory
        self.salt = salt
        self.enabled = enabled and os.environ.get("FOURBAR_SITE_CACHE", "1") != "0"
        self.hits = 0
        self.misses = 0
        self.repaired = 0

    def _path(self, key: str) -> Path:
        digest = hashlib.sha256(f"{self.salt}\0{key}".encode()).hexdigest()
        return self.directory / digest[:2] / f"{digest}.txt"

    def _hash(self, key: str, text: str) -> str:
        return hashlib.sha256(f"{self.salt}\0{key}\0{text}".encode()).hexdigest()

    def _entry(self, key: str, text: str) -> bytes:
        return f"{MAGIC} sha256={self._hash(key, text)}\n{text}".encode()

    def _read(self, path: Path, key: str) -> tuple[str | None, str]:
        """(text, "") for a sound entry, else (None, why it is not)."""
        try:
            raw = path.read_bytes().decode("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            return None, f"unreadable: {type(exc).__name__}"
        header, sep, text = raw.partition("\n")
        words = header.split(" ")
        if not sep or len(words) != 2 or words[0] != MAGIC or not words[1].startswith("sha256="):
            return None, "no valid header"
        if words[1].removeprefix("sha256=") != self._hash(key, text):
            return None, "content hash differs"
        return text, ""

    def get_or_compute(self, key: str, compute: Callable[[], str]) -> str:
        """Return the cached text for ``key``, computing and storing it on a miss or when the
        stored entry fails its check."""
        path = self._path(key)
        if self.enabled and path.exists():
            text, why = self._read(path, key)
            if text is not None:
                self.hits += 1
                return text
            self.repaired += 1
            log.info("fourbar site: cache entry %s for %r was damaged (%s): recomputed",
                     path.name[:12], _short(key), why)
        self.misses += 1
        text = compute()
        if self.enabled:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
            with os.fdopen(fd, "wb") as f:
                f.write(self._entry(key, text))
            os.replace(tmp, path)
        return text
