"""Reading a class roster (or a file of submissions): CSV with an ``id`` column.

Other columns (``name``, ``email``, ...) are kept as they are; names may hold commas, quotes and
any Unicode (quoted as CSV allows). A missing, empty or undecodable file, a missing ``id``
column, an empty or duplicate id or a malformed row raises
[`FourbarError`][fourbar.errors.FourbarError] with one line that names the file and the row.
"""

from __future__ import annotations

import csv
import hashlib
import io
import re
from dataclasses import dataclass
from pathlib import Path

from fourbar.assign.safety import MAX_CSV_BYTES, check_id, read_bounded
from fourbar.errors import FourbarError


@dataclass(frozen=True)
class Table:
    """A CSV file read whole: its column names and its rows (dicts), with their line numbers."""

    path: str
    columns: list[str]
    rows: list[dict[str, str]]
    lines: list[int]


def read_table(path: str | Path, what: str = "roster", strict_ids: bool | None = None) -> Table:
    """Read a UTF-8 CSV file (a byte-order mark is allowed) with an ``id`` column.

    The file must be a regular file of at most `MAX_CSV_BYTES`.
    With ``strict_ids`` (the default for a roster) every id must pass
    `check_id`, since it goes into file names, XML and CSV.
    """
    name = str(path)
    if strict_ids is None:
        strict_ids = "roster" in what
    raw = read_bounded(Path(path), what, MAX_CSV_BYTES)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise FourbarError(
            f"{what} {name} line {line}: not UTF-8 text (byte 0x{raw[exc.start]:02x}); "
            "save the file as UTF-8 CSV") from None
    if not text.strip():
        raise FourbarError(f"{what} {name}: the file is empty")
    if "\0" in text:
        raise FourbarError(f"{what} {name}: contains NUL bytes; not a CSV text file")
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        header = next(reader)
    except csv.Error as exc:
        raise FourbarError(f"{what} {name} line 1: bad CSV header ({exc})") from None
    columns = [c.strip() for c in header]
    if "id" not in columns:  # accept ID, Id
        columns = ["id" if c.lower() == "id" else c for c in columns]
    if "id" not in columns:
        raise FourbarError(
            f"{what} {name}: no 'id' column in the header line "
            f"(found: {', '.join(repr(c) for c in columns) or 'nothing'})")
    seen_cols: set[str] = set()
    for c in columns:
        if c in seen_cols:
            raise FourbarError(f"{what} {name} line 1: column {c!r} appears twice")
        seen_cols.add(c)
    rows: list[dict[str, str]] = []
    lines: list[int] = []
    first_line: dict[str, int] = {}
    try:
        for fields in reader:
            line = reader.line_num
            if not any(f.strip() for f in fields):
                continue  # blank line
            if len(fields) != len(columns):
                raise FourbarError(
                    f"{what} {name} line {line}: {len(fields)} fields, the header has "
                    f"{len(columns)} (quote a value that holds a comma)")
            row = dict(zip(columns, fields, strict=True))
            sid = row["id"].strip()
            if not sid:
                raise FourbarError(f"{what} {name} line {line}: empty id")
            if sid in first_line:
                raise FourbarError(
                    f"{what} {name} line {line}: duplicate id {sid!r} (first on line "
                    f"{first_line[sid]})")
            if strict_ids:
                check_id(sid, f"{what} {name} line {line}")
            elif any(ch in sid for ch in "\r\n\t"):
                raise FourbarError(f"{what} {name} line {line}: id {sid!r} holds a control "
                                   "character")
            first_line[sid] = line
            row["id"] = sid
            rows.append(row)
            lines.append(line)
    except csv.Error as exc:
        raise FourbarError(f"{what} {name} line {reader.line_num}: bad CSV ({exc})") from None
    if not rows:
        raise FourbarError(f"{what} {name}: no rows below the header")
    return Table(name, columns, rows, lines)


def count_roster(n: int) -> Table:
    """A roster of ``n`` anonymous students ``student-001``, ``student-002``, ..."""
    width = max(3, len(str(n)))
    rows = [{"id": f"student-{i:0{width}d}"} for i in range(1, n + 1)]
    return Table(f"--count {n}", ["id"], rows, list(range(2, n + 2)))


_SAFE = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")


def file_stems(ids: list[str]) -> dict[str, str]:
    """A safe, distinct file name stem for each id: the id itself when it is plain ASCII
    (letters, digits, ``._-``), otherwise a slug plus the first 10 hex digits of its SHA-256.
    Stems differing only in case also get the hash (case-insensitive file systems)."""
    stems: dict[str, str] = {}
    for sid in ids:
        if _SAFE.fullmatch(sid):
            stems[sid] = sid
        else:
            slug = re.sub(r"[^A-Za-z0-9._-]+", "_", sid).strip("._-")[:40] or "id"
            stems[sid] = f"{slug}-{hashlib.sha256(sid.encode('utf-8')).hexdigest()[:10]}"
    lower: dict[str, int] = {}
    for s in stems.values():
        lower[s.lower()] = lower.get(s.lower(), 0) + 1
    for sid, s in stems.items():
        if lower[s.lower()] > 1:
            stems[sid] = f"{s}-{hashlib.sha256(sid.encode('utf-8')).hexdigest()[:10]}"
    return stems
