"""Scoring submitted numbers against a key (``answers.json``) with its tolerances.

A submission file is CSV with an ``id`` column and one column per question (the question names
of the key; ``fourbar assignment`` writes an empty one as ``key/submissions-template.csv``).
A value is correct when it is within the key's absolute tolerance of the answer, modulo 360° for
an angle. Each question is worth one mark.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

from fourbar.assign.roster import Table
from fourbar.assign.safety import (
    MAX_KEY_BYTES,
    check_id,
    csv_cell,
    load_json,
    printable,
    read_bounded,
)
from fourbar.assign.sets import SETS
from fourbar.errors import FourbarError

STATUS = {"ok": "ok", "wrong": "wrong", "blank": "blank", "bad": "not a number",
          "missing": "no submission"}


@dataclass(frozen=True)
class KeyEntry:
    id: str
    set: str
    answers: dict[str, float]
    tolerances: dict[str, float]


MAX_KEY_VALUE = 1e9
"""A key's answers and tolerances must be below this in size (anything larger is not a
kinematic answer but a corrupt or crafted key)."""
MAX_ANGLE = 1e6
"""A submitted number beyond this size is wrong, whatever the arithmetic says (no answer of a
set is that large, and an angle of 1e300 degrees has no meaningful remainder mod 360)."""
MAX_VALUE = 1e12


def load_key(path: str | Path) -> list[KeyEntry]:
    """Read and check ``answers.json``: a bounded read of a regular file, then its schema (a
    list of objects with an ``id`` string, ``answers`` and ``tolerances`` of finite numbers
    of sane size); one FourbarError naming the entry otherwise."""
    name = str(path)
    raw = read_bounded(Path(path), "--key", MAX_KEY_BYTES)
    data = load_json(raw, "--key", name)
    if not isinstance(data, list) or not data:
        raise FourbarError(f"--key {name}: expected a non-empty JSON list of students")
    out, seen = [], set()
    for i, e in enumerate(data, 1):
        where = f"--key {name} entry {i}"
        if not isinstance(e, dict):
            raise FourbarError(f"{where}: not an object")
        sid, ans = e.get("id"), e.get("answers")
        if not isinstance(sid, str) or not sid:
            raise FourbarError(f"{where}: no 'id' string")
        check_id(sid, where)
        if sid in seen:
            raise FourbarError(f"{where}: duplicate id {printable(sid)!r}")
        seen.add(sid)
        psid = printable(sid)
        if not isinstance(ans, dict) or not ans:
            raise FourbarError(f"{where} ({psid}): no 'answers' object")
        tols = e.get("tolerances", {})
        if not isinstance(tols, dict):
            raise FourbarError(f"{where} ({psid}): 'tolerances' is not an object")
        set_name = e.get("set", "")
        if not isinstance(set_name, str):
            raise FourbarError(f"{where} ({psid}): 'set' is not a string")
        for q, v in ans.items():
            if not (_is_number(v) and abs(v) <= MAX_KEY_VALUE):
                raise FourbarError(f"{where} ({psid}): answer {printable(q)!r} is not a "
                                   f"number of at most {MAX_KEY_VALUE:g}")
            t = tols.get(q, 0.0)
            if not (_is_number(t) and 0 <= t <= MAX_KEY_VALUE):
                raise FourbarError(f"{where} ({psid}): tolerance of {printable(q)!r} is not a "
                                   "number >= 0")
            if _is_angle(set_name, q) and t >= 180.0:
                raise FourbarError(f"{where} ({psid}): tolerance of the angle {q!r} is "
                                   "180 degrees or more (every answer would be right)")
        out.append(KeyEntry(sid, set_name, {q: float(v) for q, v in ans.items()},
                            {q: float(tols.get(q, 0.0)) for q in ans}))
    return out


def _is_number(v: object) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def parse_number(text: str) -> float | None:
    """A submitted number; ``None`` if it is not one (a Unicode minus sign is accepted)."""
    t = text.strip().replace("\u2212", "-")
    try:
        x = float(t)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def question_names(key: list[KeyEntry]) -> list[str]:
    names: list[str] = []
    for e in key:
        names += [q for q in e.answers if q not in names]
    return names


def _is_angle(set_name: str, q: str) -> bool:
    ps = SETS.get(set_name)
    return bool(ps and any(x.name == q and x.angle for x in ps.questions))


def angle_error(x: float, answer: float) -> float:
    """x - answer reduced to [-180, 180] degrees, exactly: each value is reduced mod 360 first
    (``math.remainder`` is exact), so nothing is lost to rounding for |x| up to MAX_ANGLE."""
    return math.remainder(math.remainder(x, 360.0) - math.remainder(answer, 360.0), 360.0)


def check_value(x: float, answer: float, tol: float, angle: bool) -> tuple[bool, float | None]:
    """Is the submitted ``x`` within ``tol`` of ``answer`` (mod 360 for an angle)? Returns
    ``(ok, error)``; a non-finite or absurdly large ``x`` is wrong with no error."""
    if not math.isfinite(x) or abs(x) > (MAX_ANGLE if angle else MAX_VALUE):
        return False, None
    err = angle_error(x, answer) if angle else x - answer
    # a hair of slack for the 10 digits the exports print
    ok = abs(err) <= tol + 1e-9 * max(1.0, abs(answer))
    return ok, (0.0 if abs(err) < 1e-12 * max(1.0, abs(answer)) else err)


def grade(key: list[KeyEntry], subs: Table, unknown: list[str] | None = None) -> list[dict]:
    """Score every student of the key. Returns, in key order,
    ``[{"id", "submitted", "score", "max", "questions": {q: {"status", "value", "answer",
    "tolerance", "error"}}}]``. Ids in the submissions that are not in the key are skipped
    and appended to ``unknown`` (if given); a file without a single question column raises
    FourbarError."""
    names = question_names(key)
    if not any(q in subs.columns for q in names):
        raise FourbarError(f"submissions {subs.path}: no column named after a question of the "
                           f"key (expected id,{','.join(names)})")
    by_id = {e.id: e for e in key}
    rows = {}
    for row in subs.rows:
        if row["id"] not in by_id:
            if unknown is not None:
                unknown.append(row["id"])
            continue
        rows[row["id"]] = row
    results = []
    for e in key:
        row = rows.get(e.id)
        qs, score = {}, 0
        for q, ans in e.answers.items():
            tol = e.tolerances.get(q, 0.0)
            r = {"status": "missing", "value": None, "answer": ans, "tolerance": tol,
                 "error": None}
            if row is not None:
                raw = row.get(q, "")
                if not raw.strip():
                    r["status"] = "blank"
                else:
                    x = parse_number(raw)
                    if x is None:
                        r["status"] = "bad"
                    else:
                        ok, r["error"] = check_value(x, ans, tol, _is_angle(e.set, q))
                        r["value"] = x
                        r["status"] = "ok" if ok else "wrong"
                        score += ok
            qs[q] = r
        results.append({"id": e.id, "submitted": row is not None, "score": score,
                        "max": len(e.answers), "questions": qs})
    return results


def table_text(results: list[dict]) -> str:
    """The per-student, per-question table printed by ``fourbar grade``."""
    names: list[str] = []
    for r in results:
        names += [q for q in r["questions"] if q not in names]
    head = ["id", *names, "score"]
    body = []
    for r in results:
        cells = [printable(r["id"])]
        for q in names:
            s = r["questions"].get(q)
            cells.append("" if s is None else STATUS[s["status"]] if s["status"] != "missing"
                         else "-")
        cells.append(f"{r['score']}/{r['max']}")
        body.append(cells)
    widths = [max(len(str(c)) for c in col) for col in zip(head, *body, strict=True)]
    lines = ["  ".join(str(c).ljust(wd) for c, wd in zip(row, widths, strict=True)).rstrip()
             for row in [head, *body]]
    n_sub = sum(r["submitted"] for r in results)
    total = sum(r["score"] for r in results)
    most = sum(r["max"] for r in results)
    full = sum(r["score"] == r["max"] for r in results)
    lines.append("")
    lines.append(f"{len(results)} students in the key, {n_sub} submitted; {full} with full "
                 f"marks; {total}/{most} marks in all")
    return "\n".join(lines) + "\n"


def scores_csv(results: list[dict]) -> str:
    """Marks for a gradebook import: id, 1/0 per question, score, max."""
    names: list[str] = []
    for r in results:
        names += [q for q in r["questions"] if q not in names]
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow([csv_cell(c) for c in ["id", *names, "score", "max"]])
    for r in results:
        wr.writerow([csv_cell(r["id"]), *(int(r["questions"].get(q, {}).get("status") == "ok")
                                          for q in names), r["score"], r["max"]])
    return buf.getvalue()
