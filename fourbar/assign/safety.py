"""Keeping an assignment's secrets: strong seeds, bounded reads, safe cells and ids, and
finding key files where a site would publish them.

Every file the tool reads goes through `read_bounded` (a regular file, opened without
blocking, at most a fixed number of bytes), every JSON file through `load_json` (no huge
integers, no deep nesting), every CSV cell written through `csv_cell`, every id through
`check_id`, and everything printed to a terminal through `printable`.
"""

from __future__ import annotations

import json
import math
import os
import re
import secrets
import stat
import unicodedata
from collections.abc import Iterable
from pathlib import Path

from fourbar.errors import FourbarError

SEED_PREFIX = "fourbar-secret-v1-"
"""First characters of every seed file the tool writes (``fourbar assignment --new-secret``)."""
KEY_MARKER = "fourbar-private-key: do not publish"
"""Written into every private file of an assignment (the key and the manifest), so a site
build can refuse to publish it (`find_key_files`)."""
MANIFEST = ".fourbar-manifest.json"
"""The manifest of an output directory: the files ``fourbar assignment`` wrote there."""
SECRET_BITS = 256
MIN_SEED_BITS = 128
HOW_TO_SEED = ("make one with: fourbar assignment --new-secret FILE, then pass "
               "--seed-file FILE")

MAX_SEED_BYTES = 4096
"""Upper bounds on what is read (bytes)."""
MAX_CSV_BYTES = 64 * 1024 * 1024
MAX_KEY_BYTES = 512 * 1024 * 1024
MAX_INT_DIGITS = 18


# -- seeds --------------------------------------------------------------------------------------


def seed_bits(seed: str) -> float:
    """A conservative estimate of a seed's entropy in bits.

    A seed made by `new_secret` counts its random hex digits (4 bits each). Any other
    text counts ``log2`` of the pool of the character classes it uses (lower, upper, digits,
    other), per character, but only as many characters as the seed has distinct ones times two
    (so ``aaaa...`` or ``abab...`` scores low); words, dates and counters are not detected,
    so a long human phrase may pass: prefer a generated seed.
    """
    if seed.startswith(SEED_PREFIX):
        body = seed[len(SEED_PREFIX):]
        # random hex has nearly all 16 digits; "0000..." or "abab..." is not random
        ok = re.fullmatch(r"[0-9a-f]+", body) and len(set(body)) >= min(10, len(body))
        return 4.0 * len(body) if ok else 0.0
    pool = (26 * any(c.islower() for c in seed) + 26 * any(c.isupper() for c in seed)
            + 10 * any(c.isdigit() for c in seed)
            + 33 * any(not c.isalnum() for c in seed))
    if pool == 0:
        return 0.0
    n = min(len(seed), 2 * len(set(seed)))
    return n * math.log2(pool)


def check_seed(seed: str, where: str = "--seed") -> str:
    """The seed if it is strong enough (at least `MIN_SEED_BITS` by `seed_bits`,
    20 characters, no white space: a phrase of words is guessable however long it is), else
    FourbarError saying how to make one."""
    if len(seed) < 20 or seed_bits(seed) < MIN_SEED_BITS or any(c.isspace() for c in seed):
        raise FourbarError(f"{where}: too weak to keep the variants secret (short or "
                           f"low-entropy); {HOW_TO_SEED}")
    return seed


def new_secret(path: str | Path) -> str:
    """Write a new seed of `SECRET_BITS` random bits to ``path``: created with mode 0600
    and ``O_EXCL`` (never overwriting), written and synced before its name appears."""
    p = Path(path)
    seed = SEED_PREFIX + secrets.token_hex(SECRET_BITS // 8)
    text = (f"{seed}\n# {KEY_MARKER}. The seed of fourbar assignment: whoever has it can "
            "compute every student's answers.\n")
    if p.exists() or p.is_symlink():
        raise FourbarError(f"--new-secret {path}: exists; refusing to overwrite a secret")
    parent = p.absolute().parent
    if not parent.is_dir():
        raise FourbarError(f"--new-secret {path}: the directory {parent} does not exist")
    tmp = parent / f".{p.name}.{secrets.token_hex(6)}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0),
                     0o600)
        try:
            os.write(fd, text.encode("ascii"))
            os.fsync(fd)
        finally:
            os.close(fd)
        os.link(tmp, p)  # fails if p appeared meanwhile: never overwrite
    except FileExistsError:
        raise FourbarError(f"--new-secret {path}: exists; refusing to overwrite a secret") \
            from None
    except OSError as exc:
        raise FourbarError(f"--new-secret {path}: cannot write ({exc.strerror})") from None
    finally:
        try:
            os.unlink(tmp)
        except OSError:
            pass
    return seed


def read_seed_file(path: str | Path) -> str:
    """The seed on the first line of ``path`` (a bounded read), checked by `check_seed`."""
    raw = read_bounded(path, "--seed-file", MAX_SEED_BYTES)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise FourbarError(f"--seed-file {path}: not UTF-8 text") from None
    line = text.split("\n", 1)[0].strip()
    if not line:
        raise FourbarError(f"--seed-file {path}: the first line is empty; {HOW_TO_SEED}")
    return check_seed(line, f"--seed-file {path}")


# -- bounded reads ------------------------------------------------------------------------------


def read_bounded(path: str | Path, what: str, limit: int) -> bytes:
    """The bytes of a regular file, at most ``limit`` of them.

    Opened with ``O_NONBLOCK`` and checked with ``fstat`` before reading, so a FIFO, a device
    (``/dev/zero``) or a directory is refused at once instead of hanging or filling memory.
    """
    name = str(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise FourbarError(f"{what} {name}: no such file") from None
    except IsADirectoryError:
        raise FourbarError(f"{what} {name}: is a directory, not a file") from None
    except OSError as exc:
        raise FourbarError(f"{what} {name}: cannot read ({exc.strerror})") from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise FourbarError(f"{what} {name}: is a directory, not a file")
        if not stat.S_ISREG(st.st_mode):
            raise FourbarError(f"{what} {name}: not a regular file (a pipe or a device?)")
        if st.st_size > limit:
            raise FourbarError(f"{what} {name}: too large ({st.st_size} bytes, at most {limit})")
        chunks, total = [], 0
        while True:
            b = os.read(fd, min(1 << 20, limit + 1 - total))
            if not b:
                break
            chunks.append(b)
            total += len(b)
            if total > limit:
                raise FourbarError(f"{what} {name}: too large (more than {limit} bytes)")
        return b"".join(chunks)
    except OSError as exc:
        raise FourbarError(f"{what} {name}: cannot read ({exc.strerror})") from None
    finally:
        os.close(fd)


def _int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise ValueError(f"an integer of {len(text)} digits")
    return int(text)


def _float(text: str) -> float:
    if len(text) > 64:
        raise ValueError(f"a number of {len(text)} characters")
    x = float(text)
    if not math.isfinite(x):
        raise ValueError(f"a number out of range ({text[:20]})")
    return x


def _constant(text: str) -> float:
    raise ValueError(f"{text} is not a number JSON allows")


def load_json(raw: bytes, what: str, name: str) -> object:
    """Parse JSON text: UTF-8, no integer over `MAX_INT_DIGITS` digits, no NaN or
    infinity, no overflowing float, no nesting deeper than the parser's recursion limit (a
    RecursionError is caught); FourbarError otherwise. The caller checks the shape."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise FourbarError(f"{what} {name}: not UTF-8 text") from None
    try:
        return json.loads(text, parse_int=_int, parse_float=_float, parse_constant=_constant)
    except json.JSONDecodeError as exc:
        raise FourbarError(f"{what} {name} line {exc.lineno}: not JSON ({exc.msg})") from None
    except RecursionError:
        raise FourbarError(f"{what} {name}: nested too deeply to be a key file") from None
    except ValueError as exc:
        raise FourbarError(f"{what} {name}: not a valid file ({exc})") from None


def read_head(path: str | Path, n: int = 4096) -> bytes | None:
    """The first ``n`` bytes of a regular file (None for anything else or on error), read
    without blocking on a pipe."""
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError:
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        return os.read(fd, n)
    except OSError:
        return None
    finally:
        os.close(fd)


# -- cells, ids and terminal text ---------------------------------------------------------------

_FORMULA_START = ("=", "+", "-", "@", "\t", "\r", "\n", "\uff1d", "\uff0b", "\uff0d", "\uff20")
"""A cell starting with one of these is a formula to a spreadsheet (OWASP's CSV injection list)."""
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")


def csv_cell(value: object) -> str:
    """A cell a spreadsheet shows as text, never runs: free text that starts with a formula
    character (``= + - @``, tab, CR, LF and their full-width forms) gets a leading ``'``
    (OWASP's rule). Numbers (``int``/``float``) are written as numbers, so ``-1.5`` stays a
    number; a string that happens to look like a number is free text and is left alone only
    if it is a plain decimal number."""
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, (int, float)):
        return str(value)
    s = str(value)
    # some spreadsheets skip leading spaces before reading a formula
    if s.lstrip(" \u00a0\u3000").startswith(_FORMULA_START) and not _NUMBER.fullmatch(s):
        s = "'" + s
    # a bare CR is not quoted by the csv module when lines end in LF: it would split the row
    return s.replace("\r\n", "\n").replace("\r", "\n")


def check_id(sid: str, where: str) -> str:
    """A student id usable in file names, XML, CSV and a terminal: at most 200 characters, no
    control or format character (``\\x0b``, escapes, bidi overrides), no leading or trailing
    space, not starting with ``/`` or ``.``; FourbarError naming ``where`` otherwise."""
    if not sid:
        raise FourbarError(f"{where}: empty id")
    if len(sid) > 200:
        raise FourbarError(f"{where}: id longer than 200 characters")
    bad = next((c for c in sid if unicodedata.category(c) in ("Cc", "Cf", "Cs", "Co", "Zl",
                                                              "Zp")), None)
    if bad is not None:
        raise FourbarError(f"{where}: id {printable(sid)} holds the control character "
                           f"U+{ord(bad):04X}")
    if sid != sid.strip():
        raise FourbarError(f"{where}: id {printable(sid)} starts or ends with a space")
    if sid[0] in "/.":
        raise FourbarError(f"{where}: id {printable(sid)} starts with {sid[0]!r}")
    return sid


def printable(s: str) -> str:
    """``s`` safe to print on a terminal: control and format characters shown as escapes."""
    if all(unicodedata.category(c)[0] != "C" for c in s):
        return s
    return "".join(c if unicodedata.category(c)[0] != "C" else f"\\x{ord(c):02x}"
                   if ord(c) < 256 else f"\\u{ord(c):04x}" for c in s)


# -- keeping the key off the site ---------------------------------------------------------------

SITE_SOURCES = ("docs", "lectures")
SITE_OUTPUTS = ("site", "site-instructor")


def _site_roots(start: Path) -> list[Path]:
    """The source and output folders of every MkDocs project above ``start``: the folders
    next to a ``mkdocs*.yml`` named ``docs``, ``lectures``, ``site``, ``site-instructor`` and
    any ``docs_dir:``/``site_dir:`` the file sets."""
    roots: list[Path] = []
    for d in [start, *start.parents]:
        configs = sorted(d.glob("mkdocs*.yml")) + sorted(d.glob("mkdocs*.yaml"))
        if not configs:
            continue
        names = list(SITE_SOURCES + SITE_OUTPUTS)
        for cfg in configs:
            try:
                text = read_bounded(cfg, "mkdocs config", 1 << 20).decode("utf-8", "replace")
            except FourbarError:
                continue
            for m in re.finditer(r"^(?:docs_dir|site_dir)\s*:\s*['\"]?([^'\"#\n]+?)['\"]?\s*$",
                                 text, re.M):
                names.append(m.group(1).strip())
        roots += [(d / n).resolve() for n in names]
    return roots


def check_not_published(out: str | Path, what: str = "--out") -> None:
    """FourbarError if ``out`` lies inside a site's sources or output (a build would copy the
    key into the published site)."""
    target = Path(out).absolute().resolve()
    for root in _site_roots(target.parent):
        if target == root or root in target.parents:
            raise FourbarError(f"{what} {out}: inside {root}, which a site build publishes; "
                               "write the assignment outside the site's folders")


def is_key_file(path: Path) -> bool:
    """True for a private file of ``fourbar assignment`` (a key, a manifest, a seed file): it
    carries `KEY_MARKER` or `SEED_PREFIX` in its first 4 KiB."""
    head = read_head(path)
    if head is None:
        return False
    if KEY_MARKER.encode() in head or head.startswith(SEED_PREFIX.encode()):
        return True
    # the gradebook (a CSV a spreadsheet must read, so no marker line): its header
    first = head.split(b"\n", 1)[0].lstrip(b"\xef\xbb\xbf")
    return first.startswith(b"id,") and b",set," in first and first.rstrip(b"\r").endswith(
        b"_tolerance")


def key_files_among(paths: Iterable[str | Path]) -> list[Path]:
    """The private files of ``fourbar assignment`` among ``paths`` (sorted): what a site
    build's ``on_files`` hook checks on every file it would publish.

    Examples
    --------
    >>> key_files_among([])
    []
    """
    return sorted(Path(p) for p in paths if is_key_file(Path(p)))


def find_key_files(root: str | Path) -> list[Path]:
    """Every private file of ``fourbar assignment`` under ``root`` (sorted): a site build
    calls this on its sources and fails if the list is not empty.

    Examples
    --------
    >>> find_key_files("/nonexistent")
    []
    """
    base = Path(root)
    found = []
    for dirpath, dirnames, filenames in os.walk(base):
        dirnames[:] = sorted(d for d in dirnames if d not in (".git", ".venv", "node_modules"))
        for fn in filenames:
            p = Path(dirpath) / fn
            if is_key_file(p):
                found.append(p)
    return sorted(found)


__all__ = ["HOW_TO_SEED", "KEY_MARKER", "SEED_PREFIX", "check_id", "check_not_published",
           "check_seed", "csv_cell", "find_key_files", "is_key_file", "key_files_among",
           "load_json", "new_secret", "printable", "read_bounded", "read_seed_file",
           "seed_bits"]
