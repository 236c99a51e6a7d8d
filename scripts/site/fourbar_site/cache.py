"""On-disk cache of computed blocks.

A block's key is the SHA-256 of (its directive text, the digest of every source file that can
change its output: the ``fourbar`` package and this site layer). So an edit to the package or
to a renderer invalidates exactly what it should, a warm rebuild never imports ``fourbar``, and
a cached build is byte-identical to a cold one (blocks are pure functions of their key).

The cache lives in ``.cache/fourbar-site/`` next to ``mkdocs.yml`` (git-ignored). Set
``FOURBAR_SITE_CACHE=0`` to bypass it (reads and writes).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path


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


class BlockCache:
    """A directory of text blocks addressed by key; writes are atomic."""

    def __init__(self, directory: Path, salt: str, enabled: bool = True) -> None:
        self.directory = directory
        self.salt = salt
        self.enabled = enabled and os.environ.get("FOURBAR_SITE_CACHE", "1") != "0"
        self.hits = 0
        self.misses = 0

    def _path(self, key: str) -> Path:
        digest = hashlib.sha256(f"{self.salt}\0{key}".encode()).hexdigest()
        return self.directory / digest[:2] / f"{digest}.txt"

    def get_or_compute(self, key: str, compute: Callable[[], str]) -> str:
        """Return the cached text for ``key``, computing and storing it on a miss."""
        path = self._path(key)
        if self.enabled and path.is_file():
            self.hits += 1
            return path.read_text(encoding="utf-8")
        self.misses += 1
        text = compute()
        if self.enabled:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
            with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
                f.write(text)
            os.replace(tmp, path)
        return text
