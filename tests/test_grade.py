"""``fourbar grade``: the key scores full marks against itself; tolerances, angles modulo 360,
blanks, junk, absent students and bad input."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from assign_helpers import strong as sk

from fourbar.assign import SETS
from fourbar.cli import main


def run(args, capsys):
    code = main([str(x) for x in args])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def keys(tmp_path_factory):
    """One small assignment per set; returns {set: (key path, entries)}."""
    base = tmp_path_factory.mktemp("assign")
    out = {}
    for name in SETS:
        d = base / name
        assert main(["assignment", "--count", "12", "--seed", sk("grading"), "--out", str(d),
                     "--set", name]) == 0
        path = d / "key" / "answers.json"
        out[name] = (path, json.loads(path.read_text(encoding="utf-8")))
    return out


def submissions(path: Path, entries, value=lambda e, q, v: repr(v), skip=()):
    names = list(entries[0]["answers"])
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["id", *names])
    for e in entries:
        if e["id"] in skip:
            continue
        wr.writerow([e["id"], *(value(e, q, e["answers"][q]) for q in names)])
    path.write_text(buf.getvalue(), encoding="utf-8")
    return path


@pytest.mark.parametrize("set_name", list(SETS))
def test_key_scores_full_marks_against_itself(keys, tmp_path, capsys, set_name):
    key, entries = keys[set_name]
    subs = submissions(tmp_path / "s.csv", entries)
    code, out, err = run(["grade", "--key", key, subs, "--json"], capsys)
    assert code == 0 and err == ""
    res = json.loads(out)
    assert [r["id"] for r in res] == [e["id"] for e in entries]
    assert all(r["score"] == r["max"] == len(entries[0]["answers"]) for r in res)
    code, out, _ = run(["grade", "--key", key, subs], capsys)
    assert code == 0
    assert "12 students in the key, 12 submitted; 12 with full marks" in out
    # the exported ten-digit values (gradebook) and a student's four decimals also pass
    gb = list(csv.DictReader(io.StringIO(
        (key.parent / "gradebook.csv").read_text(encoding="utf-8"))))
    by_id = {r["id"]: r for r in gb}
    subs = submissions(tmp_path / "s2.csv", entries, lambda e, q, v: by_id[e["id"]][q])
    res = json.loads(run(["grade", "--key", key, subs, "--json"], capsys)[1])
    assert all(r["score"] == r["max"] for r in res)
    subs = submissions(tmp_path / "s3.csv", entries, lambda e, q, v: f"{v:.4f}")
    res = json.loads(run(["grade", "--key", key, subs, "--json"], capsys)[1])
    assert all(r["score"] == r["max"] for r in res)


def test_marks_for_wrong_blank_junk_and_absent(keys, tmp_path, capsys):
    key, entries = keys["velocity"]
    ids = [e["id"] for e in entries]

    def value(e, q, v):
        tol = e["tolerances"][q]
        if e["id"] == ids[0]:
            return repr(v + 1.01 * tol)  # just outside
        if e["id"] == ids[1]:
            return repr(v - 0.99 * tol)  # just inside
        if e["id"] == ids[2]:
            return "" if q == "theta4" else "abc" if q == "ratio41" else repr(v)
        if e["id"] == ids[3] and q == "theta4":
            return repr(v + 360.0)  # the same angle
        if e["id"] == ids[4] and q == "theta4":
            return repr(v - 359.99)  # 0.01 deg away, across 0/360
        if e["id"] == ids[5] and q == "ratio41":
            return "\u2212" + repr(-v) if v < 0 else repr(v)  # a typographic minus sign
        return repr(v)

    subs = submissions(tmp_path / "s.csv", entries, value, skip={ids[6]})
    csv_out = tmp_path / "marks.csv"
    code, out, _ = run(["grade", "--key", key, subs, "--json", "--csv", csv_out], capsys)
    assert code == 0
    res = {r["id"]: r for r in json.loads(out)}
    n = len(entries[0]["answers"])
    assert res[ids[0]]["score"] == 0
    assert res[ids[1]]["score"] == n
    q2 = res[ids[2]]["questions"]
    assert q2["theta4"]["status"] == "blank" and q2["ratio41"]["status"] == "bad"
    assert res[ids[2]]["score"] == n - 2
    assert res[ids[3]]["score"] == n and res[ids[4]]["score"] == n
    assert res[ids[5]]["score"] == n
    assert res[ids[6]]["submitted"] is False and res[ids[6]]["score"] == 0
    marks = list(csv.DictReader(io.StringIO(csv_out.read_text(encoding="utf-8"))))
    assert [int(m["score"]) for m in marks] == [res[i]["score"] for i in ids]
    code, table, _ = run(["grade", "--key", key, subs], capsys)
    line = next(x for x in table.splitlines() if x.startswith(ids[2]))
    assert "blank" in line and "not a number" in line and f"{n - 2}/{n}" in line
    assert "12 students in the key, 11 submitted; 9 with full marks" in table


def test_unicode_ids_round_trip(tmp_path, capsys):
    roster = tmp_path / "r.csv"
    roster.write_text('id,name\n"é, 1",A\n李2,B\n', encoding="utf-8")
    out = tmp_path / "hw"
    assert run(["assignment", "--roster", roster, "--seed", sk("u"), "--out", out], capsys)[0] == 0
    key = out / "key" / "answers.json"
    entries = json.loads(key.read_text(encoding="utf-8"))
    subs = submissions(tmp_path / "s.csv", entries)
    code, text, _ = run(["grade", "--key", key, subs], capsys)
    assert code == 0 and "2 with full marks" in text and "李2" in text


@pytest.mark.parametrize("case", ["no-key", "bad-json", "not-list", "no-columns",
                                  "no-subs", "dup-id"])
def test_bad_input(keys, tmp_path, capsys, case):
    key, entries = keys["velocity"]
    subs = submissions(tmp_path / "s.csv", entries)
    if case == "no-key":
        key = tmp_path / "nope.json"
    elif case == "bad-json":
        key = tmp_path / "k.json"
        key.write_text("[{", encoding="utf-8")
    elif case == "not-list":
        key = tmp_path / "k.json"
        key.write_text('{"id": 1}', encoding="utf-8")
    elif case == "unknown-id":
        subs.write_text(subs.read_text() + "intruder,1,2,3,4,5\n", encoding="utf-8")
    elif case == "no-columns":
        subs.write_text("id,foo\n" + entries[0]["id"] + ",1\n", encoding="utf-8")
    elif case == "no-subs":
        subs = tmp_path / "missing.csv"
    elif case == "dup-id":
        first = subs.read_text().splitlines()[1]
        subs.write_text(subs.read_text() + first + "\n", encoding="utf-8")
    marks = tmp_path / "marks.csv"
    code, out, err = run(["grade", "--key", key, subs, "--csv", marks], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err, err
    assert not marks.exists()
