"""Route 1, keyed sheets: `fourbar grade --marks` imported by a re-implementation of Moodle's
CSV grade import (grade/import/csv/classes/load_data.php: prepare_import_grade_data,
map_user_data_with_value, check_user_exists, update_grade_item) and of Canvas's gradebook
import (matching on ID, SIS User ID or SIS Login ID; an empty score changes nothing). The id
mapping roster -> ID number / username / email is tested; a student with no submission gets
no grade, not 0; the answer key (key/gradebook.csv) is refused by the same import."""

from __future__ import annotations

import csv
import io
import json
import subprocess
import sys

import pytest
from assign_helpers import strong

from fourbar.assign.marks import CANVAS_COLUMNS

SEED = strong("lms-marks")


class ImportAborted(Exception):
    pass


def moodle_grade_import(text: str, mapfrom: str, mapto: str, users: list[dict],
                        item_columns: list[str]) -> dict[int, dict[str, float | None]]:
    """Moodle's CSV grade import: ``mapfrom`` (a header) identifies the user by ``mapto``
    (userid, useridnumber, username, useremail); each of ``item_columns`` goes to a grade item.
    Returns {user id: {column: grade or None}}; raises ImportAborted where Moodle stops the
    whole import (usermappingerror, usermappingerrorusernotfound, badgrade)."""
    field = {"userid": "id", "useridnumber": "idnumber", "username": "username",
             "useremail": "email"}[mapto]
    rows = list(csv.reader(io.StringIO(text)))
    header = [h.strip() for h in rows[0]]
    out: dict[int, dict] = {}
    for line in rows[1:]:
        if len(line) <= 1:
            continue  # "There is no data on this line"
        student, grades = None, {}
        for head, value in zip(header, line, strict=False):
            value = value.strip()
            if head == mapfrom:
                if value:  # "Skip invalid row with blank user field"
                    hits = [u for u in users if str(u[field]) == value]
                    if len(hits) != 1:
                        raise ImportAborted(f"usermappingerror {value}")
                    student = hits[0]["id"]
            elif head in item_columns:
                if value in ("", "-"):
                    grades[head] = None
                else:
                    try:  # unformat_float
                        grades[head] = float(value)
                    except ValueError:
                        raise ImportAborted(f"badgrade {value!r}") from None
        if student is None:
            raise ImportAborted("usermappingerrorusernotfound")
        out[student] = grades
    return out


def canvas_grade_import(text: str, users: list[dict], column: str) -> dict[int, float]:
    """Canvas's gradebook import: the fixed first columns, students found by ID, SIS User ID
    or SIS Login ID; an empty cell leaves the grade as it was (not in the result)."""
    rows = list(csv.DictReader(io.StringIO(text)))
    out = {}
    for r in rows:
        if r["Student"] == "Points Possible":
            continue
        hits = [u for u in users if (r["ID"] and str(u["id"]) == r["ID"])
                or (r["SIS User ID"] and u["sis_user_id"] == r["SIS User ID"])
                or (r["SIS Login ID"] and u["sis_login_id"] == r["SIS Login ID"])]
        assert len(hits) == 1, f"Canvas: no student for row {r}"
        if r[column].strip():
            out[hits[0]["id"]] = float(r[column])
    return out


def _cli(args, cwd):
    return subprocess.run([sys.executable, "-m", "fourbar", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    d = tmp_path_factory.mktemp("marks")
    (d / "seed").write_text(SEED + "\n")
    (d / "seed").chmod(0o600)
    roster = [("s01", "Ann Lee", "ann@uni.example", "alee"),
              ("s02", "Bo Chen", "bo@uni.example", "bchen"),
              ("s03", "=HYPERLINK(1)", "cy@uni.example", "cy"),
              ("s04", "Di Roe", "di@uni.example", "droe")]
    with open(d / "roster.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "name", "email", "username"])
        w.writerows(roster)
    r = _cli(["assignment", "--roster", "roster.csv", "--seed-file", "seed", "--out", "hw"], d)
    assert r.returncode == 0, r.stderr
    key = json.loads((d / "hw/key/answers.json").read_text())
    names = list(key[0]["answers"])
    with open(d / "subs.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", *names])
        w.writerow(["s01", *(repr(v) for v in key[0]["answers"].values())])  # all right
        w.writerow(["s02", *(["0"] * len(names))])  # submitted, all wrong: a real 0
        w.writerow(["s03", repr(key[2]["answers"][names[0]]), *([""] * (len(names) - 1))])
        # s04 submitted nothing
    users = [{"id": 100 + i, "idnumber": sid, "email": email, "username": user,
              "sis_user_id": sid, "sis_login_id": email}
             for i, (sid, _n, email, user) in enumerate(roster)]
    return d, users, len(names)


def _marks(d, name, *extra):
    r = _cli(["grade", "--key", "hw/key/answers.json", "subs.csv", "--marks", name, *extra], d)
    assert r.returncode == 0, r.stderr
    return (d / name).read_text(encoding="utf-8")


@pytest.mark.parametrize(("extra", "header", "mapto"), [
    ((), "ID number", "useridnumber"),
    (("--id-column", "email", "--map-to", "email"), "Email address", "useremail"),
    (("--id-column", "username", "--map-to", "username"), "Username", "username")])
def test_moodle_imports_the_marks_with_each_id_mapping(graded, extra, header, mapto):
    d, users, n = graded
    text = _marks(d, f"moodle-{mapto}.csv", *extra, "--item", "HW 3")
    assert text.splitlines()[0] == f"{header},HW 3"
    got = moodle_grade_import(text, header, mapto, users, ["HW 3"])
    assert got == {100: {"HW 3": float(n)}, 101: {"HW 3": 0.0}, 102: {"HW 3": 1.0},
                   103: {"HW 3": None}}  # no submission: no grade, not 0


def test_moodle_refuses_the_answer_key_and_unknown_students(graded):
    d, users, _n = graded
    gb = (d / "hw/key/gradebook.csv").read_text(encoding="utf-8")
    with pytest.raises(ImportAborted, match="badgrade"):  # its 'set' column is text
        moodle_grade_import(gb, "id", "useridnumber", users, ["set"])
    text = _marks(d, "m.csv")
    with pytest.raises(ImportAborted, match="usermappingerror"):  # a student not enrolled
        moodle_grade_import(text, "ID number", "useridnumber", users[:3], ["fourbar velocity"])


def test_canvas_imports_the_marks(graded):
    d, users, n = graded
    for extra, col in (((), "SIS User ID"),
                       (("--id-column", "email", "--map-to", "sis-login-id"), "SIS Login ID")):
        text = _marks(d, f"canvas-{col[:3]}.csv", "--lms", "canvas", *extra)
        head = next(csv.reader(io.StringIO(text)))
        assert tuple(head[:5]) == CANVAS_COLUMNS and head[5] == "fourbar velocity"
        rows = list(csv.DictReader(io.StringIO(text)))
        assert rows[0]["Student"] == "Points Possible" and rows[0]["fourbar velocity"] == str(n)
        assert rows[3]["Student"] == "'=HYPERLINK(1)"  # a name never runs as a formula
        assert canvas_grade_import(text, users, "fourbar velocity") == {
            100: float(n), 101: 0.0, 102: 1.0}  # s04: empty, the grade stays as it was


def test_marks_are_deterministic_and_rewritable(graded):
    d, _users, _n = graded
    a = _marks(d, "again.csv")
    assert _marks(d, "again.csv") == a


@pytest.mark.parametrize("extra", [
    ("--id-column", "phone"), ("--lms", "blackboard"), ("--map-to", "sis-user-id"),
    ("--lms", "canvas", "--map-to", "email"), ("--item", " "),
    ("--marks-to-existing",), ("--marks-to-key",)])
def test_marks_bad_input_one_line_exit_2(graded, extra):
    d, _users, _n = graded
    (d / "notes.csv").write_text("id,x\n1,2\n")
    target = "bad.csv"
    if extra == ("--marks-to-existing",):
        target, extra = "notes.csv", ()
    elif extra == ("--marks-to-key",):
        target, extra = "hw/key/answers.json", ()
    before = (d / "hw/key/answers.json").read_bytes()
    r = _cli(["grade", "--key", "hw/key/answers.json", "subs.csv", "--marks", target, *extra], d)
    assert r.returncode == 2, (extra, r.stderr)
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert not (d / "bad.csv").exists() and (d / "notes.csv").read_text() == "id,x\n1,2\n"
    assert (d / "hw/key/answers.json").read_bytes() == before


def test_marks_refuse_a_shared_or_empty_id(tmp_path):
    (tmp_path / "seed").write_text(SEED + "\n")
    (tmp_path / "seed").chmod(0o600)
    (tmp_path / "roster.csv").write_text("id,email\na1,x@u\na2,x@u\na3,\n")
    assert _cli(["assignment", "--roster", "roster.csv", "--seed-file", "seed", "--out", "hw"],
                tmp_path).returncode == 0
    (tmp_path / "subs.csv").write_text("id,theta4\na1,1\n")
    r = _cli(["grade", "--key", "hw/key/answers.json", "subs.csv", "--marks", "m.csv",
              "--id-column", "email", "--map-to", "email"], tmp_path)
    assert r.returncode == 2 and "shared" in r.stderr and not (tmp_path / "m.csv").exists()


def test_canvas_marks_joined_with_the_courses_own_export(graded):
    """--canvas-export: each row carries the Canvas ID, name and section of the course's own
    gradebook export (Canvas's importer needs them in that order), matched on SIS User ID."""
    d, users, n = graded
    with open(d / "canvas-export.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([*CANVAS_COLUMNS, "Quiz 1 (55)"])
        w.writerow(["    Points Possible", "", "", "", "", "10"])
        for u in reversed(users):
            w.writerow([f"Name {u['id']}", u["id"], u["sis_user_id"], u["sis_login_id"],
                        "Sec A", "7"])
    text = _marks(d, "canvas-joined.csv", "--lms", "canvas", "--canvas-export",
                  "canvas-export.csv")
    rows = list(csv.DictReader(io.StringIO(text)))[1:]
    assert [r["ID"] for r in rows] == ["100", "101", "102", "103"]
    assert rows[0]["Student"] == "Name 100" and rows[0]["Section"] == "Sec A"
    assert canvas_grade_import(text, users, "fourbar velocity") == {
        100: float(n), 101: 0.0, 102: 1.0}
    # a student of the key missing from the export: refused, one line, nothing written
    lines = (d / "canvas-export.csv").read_text().splitlines()
    (d / "short.csv").write_text("\n".join(lines[:-1]) + "\n")
    r = _cli(["grade", "--key", "hw/key/answers.json", "subs.csv", "--marks", "x.csv",
              "--lms", "canvas", "--canvas-export", "short.csv"], d)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert not (d / "x.csv").exists()
