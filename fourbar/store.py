"""The one content-addressed store behind every cache of the project (issue 10).

A `Store` is a directory of entries addressed by a key. Its parts, each in one place:

* **where an entry lives**: ``layout(key)``, a path relative to the directory (a content hash
  of the key and a salt for the site's blocks, ``name-key.json`` for the derivations);
* **what an entry is**: a `Codec` that frames a value with a version and the SHA-256 of
  what it covers, and on reading refuses (raises `Damaged`) anything whose frame or hash
  does not match: an edited, truncated, foreign or old entry is never served;
* **how it is written**: atomically (a temporary file in the same folder, then
  `os.replace`), so a reader sees the old entry or the new one, never half of one;
* **how it is read**: bounded (`MAX_BYTES`), regular files only (no symlinks);
* **how it is cleared**: `Store.clear`, and `clear_caches` for every cache at once.

Two codecs cover the two kinds of entry: `JsonEnvelope` (JSON data: the symbolic
derivations and the verification report, `fourbar.symbolic.cache`) and
`HeaderText` (text blocks of the site build, ``scripts/site/fourbar_site/cache.py``).
Digests of source trees, the usual keys, are `tree_digest` and `files_digest`.
No sympy, numpy or MkDocs import here.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, Protocol

MAX_BYTES = 64 * 1024 * 1024
"""Entries larger than this are refused unread (bounded reads)."""


class Damaged(Exception):
    """An entry that is present but must not be served; the message says why."""


class Codec(Protocol):
    """How a value is framed in an entry (with its version and content hash) and checked."""

    def encode(self, key: str, value: Any) -> bytes:
        """The entry's bytes; raises TypeError or ValueError for a value it cannot store."""
        ...

    def decode(self, key: str, raw: bytes) -> Any:
        """The value of a sound entry for ``key``; raises `Damaged` otherwise."""
        ...


# --- digests ---------------------------------------------------------------------------------


def sha256_hex(data: bytes | str) -> str:
    """SHA-256 of bytes (a string is UTF-8 encoded first), as 64 hex digits."""
    return hashlib.sha256(data.encode() if isinstance(data, str) else data).hexdigest()


def canonical_json(value: Any) -> str:
    """The canonical JSON text of ``value`` (sorted keys, ASCII, no NaN): what is hashed."""
    return json.dumps(value, sort_keys=True, indent=1, ensure_ascii=True, allow_nan=False)


def json_hash(value: Any) -> str:
    """SHA-256 of the canonical JSON of ``value``."""
    return sha256_hex(canonical_json(value))


def files_digest(paths: Iterable[Path], extra: str = "", length: int = 24) -> str:
    """Digest of the given files' names and bytes (in sorted name order) and ``extra``."""
    h = hashlib.sha256(extra.encode())
    for p in sorted(paths, key=lambda q: q.name):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:length]


def tree_digest(roots: Iterable[Path], suffixes: tuple[str, ...] = (".py", ".json")) -> str:
    """Digest of the relative paths and bytes of every source file under ``roots`` (a root may
    be a single file)."""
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


# --- files -----------------------------------------------------------------------------------


def atomic_write(path: Path, data: bytes, *, mode: int | None = None,
                 parents: bool = True) -> None:
    """Write ``data`` to ``path`` atomically: a temporary file beside it, then `os.replace`,
    so a reader sees the old file or the whole new one and a failure leaves nothing behind.
    The folder is created if needed (``parents``; else a missing one is an OSError); ``mode``
    sets the file's permission bits before anything is written. Raises OSError."""
    if parents:
        path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem[:40]}-", suffix=".tmp")
    try:
        if mode is not None:
            os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def read_bounded(path: Path, max_bytes: int = MAX_BYTES) -> bytes | None:
    """The bytes of the regular file ``path``, None if it does not exist; raises
    `Damaged` for a symlink or other non-regular file, one over ``max_bytes``, or one
    that cannot be read."""
    try:
        st = os.lstat(path)
    except OSError:
        return None  # absent: a plain miss
    if not stat.S_ISREG(st.st_mode):
        raise Damaged("not a regular file")
    if st.st_size > max_bytes:
        raise Damaged("too large")
    try:
        return path.read_bytes()
    except OSError as exc:
        raise Damaged(f"unreadable: {type(exc).__name__}") from None


def is_private(d: Path) -> bool:
    """True if ``d`` is a real directory (not a symlink) owned by the current user and not
    writable by group or others: nobody else can plant an entry there (issue 12.6)."""
    try:
        st = os.lstat(d)
    except OSError:
        return False
    if not stat.S_ISDIR(st.st_mode):
        return False  # a symlink or a file
    if hasattr(os, "getuid") and st.st_uid != os.getuid():
        return False
    return not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def private_dir(candidates: Iterable[Path]) -> Path:
    """The first candidate that is (or can be created, mode 0700, as) a private writable
    directory. Raises OSError if none is."""
    for c in candidates:
        try:
            if not c.exists() and not c.is_symlink():
                c.parent.mkdir(parents=True, exist_ok=True)
                c.mkdir(mode=0o700)
            if not is_private(c):
                continue
            probe = c / f".probe-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return c
        except OSError:
            continue
    raise OSError("no private writable cache directory")


def user_cache_candidates() -> list[Path]:
    """Where the package's own cache may live, in order: ``$FOURBAR_CACHE``, else
    ``$XDG_CACHE_HOME/fourbar`` or ``~/.cache/fourbar``; then a per-user folder
    ``fourbar-cache-<uid>`` in the system temp dir."""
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


def user_cache_dir() -> Path:
    """The package's private cache directory (see `user_cache_candidates`)."""
    return private_dir(user_cache_candidates())


# --- codecs ----------------------------------------------------------------------------------


class JsonEnvelope:
    """JSON entries ``{"format", "name", "key", "sha256", "payload"}``: the hash is that of the
    payload's canonical JSON; name, key and format must be this store's."""

    FIELDS = frozenset({"format", "name", "key", "sha256", "payload"})

    def __init__(self, name: str, version: int) -> None:
        self.name = name
        self.version = version

    def encode(self, key: str, value: Any) -> bytes:
        env = {"format": self.version, "name": self.name, "key": key,
               "sha256": json_hash(value), "payload": value}
        return canonical_json(env).encode()

    def decode(self, key: str, raw: bytes) -> Any:
        try:
            env = json.loads(raw.decode("utf-8"))
        except (ValueError, RecursionError):  # UnicodeDecodeError is a ValueError
            raise Damaged("not valid JSON") from None
        if not isinstance(env, dict) or set(env) != self.FIELDS:
            raise Damaged("unexpected layout")
        if env["format"] != self.version or env["name"] != self.name or env["key"] != key:
            raise Damaged("written for another entry")
        try:
            ok = env["sha256"] == json_hash(env["payload"])
        except (ValueError, TypeError):
            ok = False
        if not ok:
            raise Damaged("content hash mismatch")
        return env["payload"]


class HeaderText:
    """Text entries: one header line ``<magic> sha256=<hex>``, then the text; the hash covers
    the salt, the key and the text, so an entry moved to another key or salt is refused."""

    def __init__(self, magic: str, salt: str) -> None:
        self.magic = magic
        self.salt = salt

    def hash(self, key: str, text: str) -> str:
        return sha256_hex(f"{self.salt}\0{key}\0{text}")

    def encode(self, key: str, value: str) -> bytes:
        return f"{self.magic} sha256={self.hash(key, value)}\n{value}".encode()

    def decode(self, key: str, raw: bytes) -> str:
        try:
            text_all = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise Damaged(f"unreadable: {type(exc).__name__}") from None
        header, sep, text = text_all.partition("\n")
        words = header.split(" ")
        if (not sep or len(words) != 2 or words[0] != self.magic
                or not words[1].startswith("sha256=")):
            raise Damaged("no valid header")
        if words[1].removeprefix("sha256=") != self.hash(key, text):
            raise Damaged("content hash differs")
        return text


# --- the store -------------------------------------------------------------------------------


class Store:
    """A directory of verified entries addressed by key.

    Parameters
    ----------
    directory : Path, or a callable returning one (resolved on every access; an OSError from
        it makes that access a miss that writes nothing, e.g. no private directory exists)
    codec : the entry format (`JsonEnvelope`, `HeaderText`)
    layout : key -> the entry's path relative to the directory
    pattern : glob (relative to the directory) of the entries `clear` removes
    enabled : False: nothing is read or written (every access computes)
    on_damaged : called as ``on_damaged(path, key, why)`` when a present entry is refused

    ``hits``, ``misses`` and ``repaired`` count what `get_or_compute` did (a repaired
    entry is a miss too).
    """

    def __init__(
        self,
        directory: Path | Callable[[], Path],
        codec: Codec,
        layout: Callable[[str], str],
        pattern: str = "**/*",
        enabled: bool = True,
        on_damaged: Callable[[Path, str, str], None] | None = None,
        max_bytes: int = MAX_BYTES,
    ) -> None:
        self._directory = directory
        self.codec = codec
        self.layout = layout
        self.pattern = pattern
        self.enabled = enabled
        self.on_damaged = on_damaged
        self.max_bytes = max_bytes
        self.hits = 0
        self.misses = 0
        self.repaired = 0

    @property
    def directory(self) -> Path:
        """The store's directory (raises OSError if it cannot be had)."""
        d = self._directory
        return d if isinstance(d, Path) else d()

    def path(self, key: str) -> Path:
        """Where the entry for ``key`` lives."""
        return self.directory / self.layout(key)

    def read(self, key: str) -> tuple[Any, str | None]:
        """``(value, None)`` for a sound entry, ``(None, None)`` if absent (or the store is
        disabled or has no directory), ``(None, why)`` if present but refused; a refused
        entry is reported to ``on_damaged``."""
        if not self.enabled:
            return None, None
        try:
            path = self.path(key)
        except OSError:
            return None, None
        try:
            raw = read_bounded(path, self.max_bytes)
            if raw is None:
                return None, None
            return self.codec.decode(key, raw), None
        except Damaged as exc:
            why = str(exc)
        if self.on_damaged is not None:
            self.on_damaged(path, key, why)
        return None, why

    def write(self, key: str, value: Any) -> Path | None:
        """Store ``value`` under ``key`` atomically; the path written, or None when the store
        is disabled or unusable or the codec cannot encode the value (it is then not cached)."""
        if not self.enabled:
            return None
        try:
            data = self.codec.encode(key, value)
        except (TypeError, ValueError):
            return None
        try:
            path = self.path(key)
            atomic_write(path, data)
        except OSError:
            return None
        return path

    def get_or_compute(self, key: str, compute: Callable[[], Any]) -> Any:
        """The stored value for ``key``, or ``compute()`` stored on a miss or a refused entry."""
        value, why = self.read(key)
        if value is not None:
            self.hits += 1
            return value
        if why is not None:
            self.repaired += 1
        self.misses += 1
        value = compute()
        self.write(key, value)
        return value

    def clear(self) -> int:
        """Remove every entry of this store (the files its ``pattern`` matches, and stray
        temporary files); returns how many were removed."""
        try:
            d = self.directory
        except OSError:
            return 0
        if not d.is_dir():
            return 0
        n = 0
        for p in sorted(d.glob(self.pattern)):
            if p.is_file() or p.is_symlink():
                p.unlink()
                n += 1
        return n


def clear_caches(book: Path | None = None) -> list[Path]:
    """The one place to clear every cache: the package's (derivations, verification report)
    and, given a book's root, its site cache ``.cache/fourbar-site`` (computed blocks, the
    KaTeX cache, the kept wheel). Returns what was removed. A cold build follows."""
    removed = []
    try:
        d = user_cache_dir()
    except OSError:
        d = None
    if d is not None:
        for p in sorted(d.glob("*.json")):
            p.unlink()
            removed.append(p)
    if book is not None:
        site = Path(book) / ".cache" / "fourbar-site"
        if site.is_dir():
            shutil.rmtree(site)
            removed.append(site)
    return removed
