"""On-disk cache of JSON results, keyed on a hash of the code that produced them.

The directory is ``$FOURBAR_CACHE`` if set, else ``$XDG_CACHE_HOME/fourbar`` or
``~/.cache/fourbar``; if that is not writable, a ``fourbar-cache`` folder in the system temp
dir. Writes are atomic (temporary file, then :func:`os.replace`). No sympy import here.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any


def cache_dir() -> Path:
    """The writable cache directory (created if needed)."""
    env = os.environ.get("FOURBAR_CACHE")
    if env:
        candidates = [Path(env)]
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        base = Path(xdg) if xdg else Path.home() / ".cache"
        candidates = [base / "fourbar"]
    candidates.append(Path(tempfile.gettempdir()) / "fourbar-cache")
    for c in candidates:
        try:
            c.mkdir(parents=True, exist_ok=True)
            probe = c / f".probe-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return c
        except OSError:
            continue
    raise OSError("no writable cache directory")


def source_hash(paths: list[Path], extra: str = "") -> str:
    """SHA-256 of the given files' bytes (in sorted path order) and ``extra``."""
    h = hashlib.sha256(extra.encode())
    for p in sorted(paths, key=lambda q: q.name):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:24]


def load(name: str, key: str) -> Any | None:
    """The cached value stored under ``name`` for ``key``, or None."""
    try:
        path = cache_dir() / f"{name}-{key}.json"
        with path.open(encoding="utf-8") as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def store(name: str, key: str, value: Any) -> None:
    """Store ``value`` (JSON) atomically; silently skip when the cache is unusable."""
    try:
        d = cache_dir()
    except OSError:
        return
    data = json.dumps(value, sort_keys=True, indent=1, ensure_ascii=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=f".{name}-", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(data)
        os.replace(tmp, d / f"{name}-{key}.json")
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
