"""Marks for an LMS gradebook import: one row per student of the key, one score column.

Moodle (``grade/import/csv/classes/load_data.php``): the instructor maps one column to a user
field (``userid``, ``useridnumber``, ``username`` or ``useremail``) and a score column to a
grade item or a new one. A row whose user is not in the course stops the whole import
("usermappingerrorusernotfound"), as does a row with an empty user cell; an empty score (or
``-``) is "no grade", anything else must be a number. Canvas (Grades > Import): the columns
``Student, ID, SIS User ID, SIS Login ID, Section`` then one column per assignment; a student is
found by ``ID`` (Canvas's own), ``SIS User ID`` or ``SIS Login ID``, and an empty score leaves
the grade unchanged.

So the file written here has, per student, the value of a roster column (``--id-column``; the
roster's ``id`` by default) under the header of the LMS field it must equal (``--map-to``), the
score as a number, and an **empty** score for a student with no submission (never 0). An empty
or repeated id value is refused (it would stop Moodle's import or grade the wrong student).
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from fourbar.assign.render import display_name
from fourbar.assign.safety import (
    MAX_CSV_BYTES,
    MAX_KEY_BYTES,
    csv_cell,
    load_json,
    printable,
    read_bounded,
)
from fourbar.errors import FourbarError

MOODLE_FIELDS = {"idnumber": "ID number", "username": "Username", "email": "Email address"}
"""``--map-to`` choices: the header written for each, per LMS (Moodle's own names in its gradebook
export and mapping menu; Canvas's columns of its gradebook export).
"""
CANVAS_FIELDS = {"sis-user-id": "SIS User ID", "sis-login-id": "SIS Login ID"}
CANVAS_COLUMNS = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")
DEFAULT_MAP = {"moodle": "idnumber", "canvas": "sis-user-id"}


def roster_columns(key_path: str | Path) -> dict[str, dict[str, str]]:
    """Each student's roster cells as ``answers.json`` keeps them (``{id: {column: value}}``,
    the ``id`` column included). The key itself is checked by `grading.load_key`."""
    data = load_json(read_bounded(Path(key_path), "--key", MAX_KEY_BYTES), "--key",
                     str(key_path))
    out: dict[str, dict[str, str]] = {}
    for e in data if isinstance(data, list) else []:
        if isinstance(e, dict) and isinstance(e.get("id"), str):
            roster = e.get("roster") if isinstance(e.get("roster"), dict) else {}
            out[e["id"]] = {"id": e["id"], **{str(k): str(v) for k, v in roster.items()
                                              if isinstance(v, str)}}
    return out


def _ids(results: list[dict], roster: dict[str, dict[str, str]], column: str) -> list[str]:
    """The ``column`` value of every student, checked: present, non-empty and unique."""
    values, seen = [], {}
    for r in results:
        cells = roster.get(r["id"], {"id": r["id"]})
        if column not in cells:
            have = ", ".join(sorted(cells))
            raise FourbarError(f"--id-column {printable(column)}: not a roster column of the "
                               f"key (it has {have})")
        v = cells[column].strip()
        if not v:
            raise FourbarError(f"--id-column {printable(column)}: empty for student "
                               f"{printable(r['id'])!r}; an LMS import stops on an empty id")
        if v in seen:
            raise FourbarError(f"--id-column {printable(column)}: {printable(v)!r} is shared by "
                               f"{printable(seen[v])!r} and {printable(r['id'])!r}")
        seen[v] = r["id"]
        values.append(v)
    return values


def _score(r: dict) -> int | str:
    """The score, or '' for a student who submitted nothing (no grade, not a zero)."""
    return r["score"] if r["submitted"] else ""


def canvas_people(path: str | Path) -> dict[str, dict[str, dict[str, str]]]:
    """The first five columns of a Canvas gradebook export (Grades > Export), by the value of
    each SIS column: ``{"SIS User ID": {value: row}, "SIS Login ID": {...}}``; its
    ``Points Possible`` and empty rows are skipped."""
    raw = read_bounded(Path(path), "--canvas-export", MAX_CSV_BYTES)
    try:
        text = raw.decode("utf-8-sig")
        rows = list(csv.reader(io.StringIO(text, newline=""), strict=True))
    except (UnicodeDecodeError, csv.Error) as exc:
        raise FourbarError(f"--canvas-export {path}: not a UTF-8 CSV file ({exc})") from None
    head = [h.strip() for h in rows[0]] if rows else []
    if tuple(head[:5]) != CANVAS_COLUMNS:
        raise FourbarError(f"--canvas-export {path}: not a Canvas gradebook export (its first "
                           f"columns must be {', '.join(CANVAS_COLUMNS)})")
    out: dict[str, dict[str, dict[str, str]]] = {c: {} for c in CANVAS_FIELDS.values()}
    for r in rows[1:]:
        cells = dict(zip(CANVAS_COLUMNS, [*r[:5], "", "", "", "", ""][:5], strict=True))
        if not any(cells.values()) or "Points Possible" in cells["Student"]:
            continue
        for c in out:
            if cells[c].strip():
                out[c][cells[c].strip()] = cells
    return out


def marks_csv(results: list[dict], roster: dict[str, dict[str, str]], lms: str = "moodle",
              id_column: str = "id", map_to: str | None = None, item: str = "fourbar",
              people: dict[str, dict[str, dict[str, str]]] | None = None) -> str:
    """The marks file for ``lms`` (``moodle`` or ``canvas``) from `grading.grade`'s
    ``results``: the id (``id_column`` of the roster) under the header of ``map_to``, the
    score under ``item``; an empty score for a student with no submission. For Canvas,
    ``people`` (`canvas_people` of the course's own gradebook export) fills in the
    student's Canvas ``ID``, name and section, matched on the ``map_to`` column; a student
    missing from it is refused."""
    map_to = map_to or DEFAULT_MAP.get(lms, "")
    fields = {"moodle": MOODLE_FIELDS, "canvas": CANVAS_FIELDS}.get(lms)
    if fields is None:
        raise FourbarError(f"--lms: unknown {printable(lms)!r} (choose moodle or canvas)")
    if map_to not in fields:
        raise FourbarError(f"--map-to: {printable(map_to)!r} is not a {lms} user field "
                           f"(choose from {', '.join(fields)})")
    if not item.strip():
        raise FourbarError("--item: the grade item's name is empty")
    ids = _ids(results, roster, id_column)
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    if lms == "moodle":
        wr.writerow([fields[map_to], csv_cell(item)])
        for r, v in zip(results, ids, strict=True):
            wr.writerow([csv_cell(v), _score(r)])
        return buf.getvalue()
    wr.writerow([*CANVAS_COLUMNS, csv_cell(item)])
    most = max((r["max"] for r in results), default=0)
    wr.writerow(["Points Possible", "", "", "", "", most])
    for r, v in zip(results, ids, strict=True):
        cells = roster.get(r["id"], {})
        row = {c: "" for c in CANVAS_COLUMNS}
        row["Student"] = display_name({k: x for k, x in cells.items() if k != "id"})
        row[fields[map_to]] = v
        if people is not None:
            found = people[fields[map_to]].get(v)
            if found is None:
                raise FourbarError(f"--canvas-export: no student with {fields[map_to]} "
                                   f"{printable(v)!r} (student {printable(r['id'])!r} of the "
                                   "key); Canvas would not import the file")
            row = dict(found)
        row = {c: csv_cell(x) for c, x in row.items()}
        wr.writerow([*(row[c] for c in CANVAS_COLUMNS), _score(r)])
    return buf.getvalue()
