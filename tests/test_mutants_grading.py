"""Mutation-killing tests for ``fourbar.assign.grading`` (issue 22).

Each test pins a behaviour the grading contract states (the module and function docstrings):
exact error messages naming the entry, the tolerance bound with its 1e-9 relative slack, the
angle reduction mod 360, the zeroing of a rounding-level error, and the exact text of the
printed table and the gradebook CSV. Expected values are worked out by hand from that
contract (the arithmetic is in the comments), never read back from the code.
"""

from __future__ import annotations

import json
import math

import pytest

from fourbar.assign.grading import (
    KeyEntry,
    _is_angle,
    _is_number,
    angle_error,
    check_value,
    grade,
    load_key,
    parse_number,
    scores_csv,
    table_text,
)
from fourbar.assign.roster import Table
from fourbar.errors import FourbarError

GOOD = {"id": "s1", "set": "velocity", "answers": {"theta4": 30.0, "ratio41": 0.5},
        "tolerances": {"theta4": 0.5, "ratio41": 0.01}}


def key_file(tmp_path, data) -> str:
    p = tmp_path / "answers.json"
    p.write_text(json.dumps(data), encoding="utf-8")
    return str(p)


def key_error(tmp_path, data) -> str:
    path = key_file(tmp_path, data)
    with pytest.raises(FourbarError) as exc:
        load_key(path)
    return str(exc.value).replace(path, "KEY")


# -- load_key: every refusal, with its whole message ----------------------------------------


@pytest.mark.parametrize("data", [[], {"a": 1}, "text"])
def test_key_not_a_list(tmp_path, data):
    assert key_error(tmp_path, data) == "--key KEY: expected a non-empty JSON list of students"


def test_key_entry_not_object_counts_from_one(tmp_path):
    # the second entry is the bad one: the message counts entries from 1
    assert key_error(tmp_path, [GOOD, 5]) == "--key KEY entry 2: not an object"


@pytest.mark.parametrize("sid", ["", 5, None])
def test_key_id_not_a_string(tmp_path, sid):
    assert key_error(tmp_path, [{**GOOD, "id": sid}]) == "--key KEY entry 1: no 'id' string"


def test_key_bad_id_names_the_entry(tmp_path):
    msg = key_error(tmp_path, [{**GOOD, "id": "a\x1bb"}])
    assert msg.startswith("--key KEY entry 1: id ")
    assert "U+001B" in msg


def test_key_duplicate_id(tmp_path):
    assert (key_error(tmp_path, [GOOD, {**GOOD}])
            == "--key KEY entry 2: duplicate id 's1'")


@pytest.mark.parametrize("ans", [{}, [1], None, "x"])
def test_key_no_answers(tmp_path, ans):
    assert (key_error(tmp_path, [{**GOOD, "answers": ans}])
            == "--key KEY entry 1 (s1): no 'answers' object")


def test_key_tolerances_not_object(tmp_path):
    assert (key_error(tmp_path, [{**GOOD, "tolerances": [0.1]}])
            == "--key KEY entry 1 (s1): 'tolerances' is not an object")


def test_key_set_not_string(tmp_path):
    assert (key_error(tmp_path, [{**GOOD, "set": 3}])
            == "--key KEY entry 1 (s1): 'set' is not a string")


@pytest.mark.parametrize("v", [True, "1", 2e9, -1e9 - 1, None])
def test_key_answer_not_a_sane_number(tmp_path, v):
    assert (key_error(tmp_path, [{**GOOD, "answers": {"ratio41": v}}])
            == "--key KEY entry 1 (s1): answer 'ratio41' is not a number of at most 1e+09")


@pytest.mark.parametrize("t", [-1, -1e-300, True, "0.1", 2e9])
def test_key_tolerance_not_a_sane_number(tmp_path, t):
    assert (key_error(tmp_path, [{**GOOD, "tolerances": {"theta4": 0.5, "ratio41": t}}])
            == "--key KEY entry 1 (s1): tolerance of 'ratio41' is not a number >= 0")


@pytest.mark.parametrize("t", [180, 180.0, 500])
def test_key_angle_tolerance_half_turn_refused(tmp_path, t):
    assert (key_error(tmp_path, [{**GOOD, "tolerances": {"theta4": t}}])
            == "--key KEY entry 1 (s1): tolerance of the angle 'theta4' is 180 degrees or "
               "more (every answer would be right)")


def test_key_limits_are_inclusive(tmp_path):
    # |answer| = 1e9 and tolerance 1e9 (not an angle) are allowed; tolerance 0 is allowed; an
    # angle tolerance just under 180 is allowed, and 180 is fine for a question that is not
    # an angle (ratio41)
    data = [{"id": "a", "set": "velocity", "answers": {"ratio41": 1e9, "ratio31": -1e9,
                                                        "theta4": 1.0},
             "tolerances": {"ratio41": 1e9, "ratio31": 0, "theta4": 179.5}},
            {"id": "b", "set": "velocity", "answers": {"ratio41": 1.0},
             "tolerances": {"ratio41": 180}}]
    key = load_key(key_file(tmp_path, data))
    assert key[0] == KeyEntry("a", "velocity", {"ratio41": 1e9, "ratio31": -1e9, "theta4": 1.0},
                              {"ratio41": 1e9, "ratio31": 0.0, "theta4": 179.5})
    assert key[1].tolerances == {"ratio41": 180.0}


def test_key_defaults(tmp_path):
    # no "tolerances" and no "set": tolerance 0 for every answer, set ""; a missing
    # tolerance of an angle of a set is 0 as well (no refusal)
    key = load_key(key_file(tmp_path, [{"id": "a", "answers": {"q": 2}},
                                       {"id": "b", "set": "velocity",
                                        "answers": {"theta4": 5, "ratio41": 1},
                                        "tolerances": {"ratio41": 0.25}}]))
    assert key == [KeyEntry("a", "", {"q": 2.0}, {"q": 0.0}),
                   KeyEntry("b", "velocity", {"theta4": 5.0, "ratio41": 1.0},
                            {"theta4": 0.0, "ratio41": 0.25})]
    assert all(type(v) is float for e in key for v in [*e.answers.values(),
                                                       *e.tolerances.values()])


def test_key_unreadable_messages(tmp_path):
    missing = tmp_path / "nope.json"
    with pytest.raises(FourbarError) as exc:
        load_key(missing)
    assert str(exc.value) == f"--key {missing}: no such file"
    bad = tmp_path / "bad.json"
    bad.write_text("[1,", encoding="utf-8")
    with pytest.raises(FourbarError) as exc:
        load_key(bad)
    assert str(exc.value).startswith(f"--key {bad} line 1: not JSON (")


# -- small helpers ---------------------------------------------------------------------------


def test_is_number():
    assert _is_number(1) and _is_number(-2.5) and _is_number(0)
    for v in (True, False, math.inf, -math.inf, math.nan, "1", None, [1]):
        assert not _is_number(v), v


def test_is_angle():
    assert _is_angle("velocity", "theta4")
    assert not _is_angle("velocity", "ratio41")  # a question of a set with an angle
    assert _is_angle("extreme-ratios", "theta1_min")
    assert not _is_angle("no-such-set", "theta4")
    assert not _is_angle("", "theta4")


@pytest.mark.parametrize("text", ["inf", "-inf", "nan", "1e400", "", "x", "1,5"])
def test_parse_number_refuses(text):
    assert parse_number(text) is None


def test_parse_number_accepts():
    assert parse_number(" \u22122.5 ") == -2.5
    assert parse_number("1e3") == 1000.0


@pytest.mark.parametrize(("x", "answer", "err"), [
    (350.0, 10.0, -20.0), (10.0, 350.0, 20.0),
    # 170 - (-170) = 340, i.e. -20 mod 360 (each value reduced first: 170 and -170)
    (170.0, -170.0, -20.0), (-170.0, 170.0, 20.0),
    (720.0 + 5.0, 5.0, 0.0), (1e6, 1e6 - 360.0 * 2777, 0.0), (90.0, -90.0, 180.0)])
def test_angle_error(x, answer, err):
    assert abs(angle_error(x, answer)) == abs(err)
    if abs(err) != 180.0:
        assert angle_error(x, answer) == err


# -- check_value: the bound, the slack, the zeroed error --------------------------------------


def test_check_value_non_finite_or_huge_has_no_error():
    assert check_value(math.nan, 0.0, 1.0, False) == (False, None)
    assert check_value(math.inf, 0.0, 1.0, True) == (False, None)
    assert check_value(2e12, 2e12, 1.0, False) == (False, None)
    # an angle is bounded by 1e6, a value by 1e12, both inclusive
    assert check_value(2e6, 2e6, 1.0, True) == (False, None)
    assert check_value(2e6, 2e6, 0.0, False) == (True, 0.0)
    assert check_value(1e12, 1e12, 0.0, False) == (True, 0.0)
    assert check_value(1e6, 1e6, 0.0, True) == (True, 0.0)


def test_check_value_angle_only_for_angles():
    assert check_value(370.0, 10.0, 0.0, True) == (True, 0.0)
    assert check_value(370.0, 10.0, 0.0, False) == (False, 360.0)
    assert check_value(-350.0, 10.0, 0.5, True) == (True, 0.0)


def test_check_value_bound_inclusive_with_slack():
    # answer 0: the slack is 1e-9 * max(1, 0) = 1e-9, so err 1e-9 is in, 1.5e-9 out
    assert check_value(1e-9, 0.0, 0.0, False)[0] is True
    assert check_value(-1e-9, 0.0, 0.0, False)[0] is True
    assert check_value(1.5e-9, 0.0, 0.0, False)[0] is False
    # answer 1e6: the slack is 1e-3 (relative): 1e6 + 5e-4 is right with tolerance 0,
    # 1e6 + 2e-3 is not
    assert check_value(1e6 + 5e-4, 1e6, 0.0, False)[0] is True
    assert check_value(1e6 + 2e-3, 1e6, 0.0, False)[0] is False
    # exactly the tolerance away (binary fractions, so exact): right
    assert check_value(10.5, 10.0, 0.5, False) == (True, 0.5)
    assert check_value(9.5, 10.0, 0.5, False) == (True, -0.5)
    assert check_value(10.75, 10.0, 0.5, False) == (False, 0.75)


def test_check_value_error_zeroed_only_at_rounding_level():
    assert check_value(10.0, 10.0, 0.0, False) == (True, 0.0)
    # |err| < 1e-12 * max(1, |answer|) is reported as 0; at 1e6 that is 1e-6
    ok, err = check_value(1e6 + 1e-7, 1e6, 0.0, False)
    assert ok and err == 0.0
    # answer 0: 1e-12 exactly is not below 1e-12, 1.5e-12 is not below either
    assert check_value(1e-12, 0.0, 0.0, False) == (True, 1e-12)
    assert check_value(1.5e-12, 0.0, 0.0, False) == (True, 1.5e-12)
    assert check_value(5e-13, 0.0, 0.0, False) == (True, 0.0)
    ok, err = check_value(10.4, 10.0, 0.5, False)
    assert ok and err == pytest.approx(0.4, abs=1e-12)
    ok, err = check_value(11.0, 10.0, 0.5, False)
    assert not ok and err == 1.0


# -- grade -----------------------------------------------------------------------------------


def table(columns, rows) -> Table:
    return Table("subs.csv", columns, [dict(zip(columns, r, strict=True)) for r in rows],
                 list(range(2, 2 + len(rows))))


KEY = [KeyEntry("a", "velocity", {"theta4": 30.0, "ratio41": 0.5},
                {"theta4": 0.5, "ratio41": 0.01}),
       KeyEntry("b", "", {"theta4": 30.0, "ratio41": 2.0}, {"ratio41": 0.25}),
       KeyEntry("c", "velocity", {"theta4": 1.0, "ratio41": 1.0}, {})]


def q(status, value, answer, tol, error):
    return {"status": status, "value": value, "answer": answer, "tolerance": tol,
            "error": error}


def test_grade_whole_result():
    subs = table(["id", "theta4", "ratio41"],
                 [["zz", "1", "1"],          # not in the key, listed first
                  ["a", "390.25", " x "],    # 390.25 = 30.25 mod 360: within 0.5
                  ["b", "390", "2.25"],      # b's set is not known: 390 is not an angle
                  ["yy", "", ""]])
    unknown: list[str] = []
    res = grade(KEY, subs, unknown)
    assert unknown == ["zz", "yy"]
    assert res == [
        {"id": "a", "submitted": True, "score": 1, "max": 2,
         "questions": {"theta4": q("ok", 390.25, 30.0, 0.5, 0.25),
                       "ratio41": q("bad", None, 0.5, 0.01, None)}},
        {"id": "b", "submitted": True, "score": 1, "max": 2,
         "questions": {"theta4": q("wrong", 390.0, 30.0, 0.0, 360.0),
                       "ratio41": q("ok", 2.25, 2.0, 0.25, 0.25)}},
        {"id": "c", "submitted": False, "score": 0, "max": 2,
         "questions": {"theta4": q("missing", None, 1.0, 0.0, None),
                       "ratio41": q("missing", None, 1.0, 0.0, None)}}]


def test_grade_blank_and_absent_column():
    # a file with only one of the key's question columns: the other is blank for everyone
    subs = table(["id", "ratio41"], [["c", "  "], ["a", "0.505"]])
    res = grade(KEY, subs)
    assert res[0]["questions"]["theta4"] == q("blank", None, 30.0, 0.5, None)
    assert res[0]["questions"]["ratio41"]["status"] == "ok"
    assert res[2]["questions"] == {"theta4": q("blank", None, 1.0, 0.0, None),
                                   "ratio41": q("blank", None, 1.0, 0.0, None)}
    assert [r["score"] for r in res] == [1, 0, 0]


def test_grade_zero_tolerance_when_absent():
    # c has no tolerances: a value 0.5 off is wrong, the exact one right
    subs = table(["id", "theta4", "ratio41"], [["c", "1.5", "1"]])
    res = grade(KEY, subs)[2]
    assert res["questions"] == {"theta4": q("wrong", 1.5, 1.0, 0.0, 0.5),
                                "ratio41": q("ok", 1.0, 1.0, 0.0, 0.0)}
    assert res["score"] == 1


def test_grade_no_question_column():
    subs = table(["id", "other"], [["a", "1"]])
    with pytest.raises(FourbarError) as exc:
        grade(KEY, subs)
    assert str(exc.value) == ("submissions subs.csv: no column named after a question of the "
                              "key (expected id,theta4,ratio41)")


# -- the printed table and the gradebook CSV -------------------------------------------------

RESULTS = [
    {"id": "s1", "submitted": True, "score": 1, "max": 2,
     "questions": {"a": {"status": "ok"}, "b": {"status": "bad"}}},
    {"id": "=s2", "submitted": False, "score": 0, "max": 2,
     "questions": {"b": {"status": "missing"}, "c": {"status": "missing"}}},
    {"id": "s3", "submitted": True, "score": 2, "max": 2,
     "questions": {"c": {"status": "ok"}, "b": {"status": "ok"}}},
    {"id": "s4", "submitted": True, "score": 0, "max": 1,
     "questions": {"c": {"status": "blank"}}},
]


def test_table_text_exact():
    # columns: id (3 wide: "=s2"), a (2: "ok"), b (12: "not a number"), c (5: "blank"),
    # score (5: the header); two spaces between columns, trailing spaces dropped
    expected = "\n".join([
        "id   a   b             c      score",
        "s1   ok  not a number         1/2",
        "=s2      -             -      0/2",
        "s3       ok            ok     2/2",
        "s4                     blank  0/1",
        "",
        "4 students in the key, 3 submitted; 1 with full marks; 3/7 marks in all",
    ]) + "\n"
    assert table_text(RESULTS) == expected


def test_table_text_wide_cells():
    res = [{"id": "a-long-student-id", "submitted": False, "score": 0, "max": 1,
            "questions": {"x": {"status": "missing"}}},
           {"id": "b", "submitted": True, "score": 0, "max": 1,
            "questions": {"x": {"status": "wrong"}}}]
    assert table_text(res) == ("id                 x      score\n"
                               "a-long-student-id  -      0/1\n"
                               "b                  wrong  0/1\n"
                               "\n"
                               "2 students in the key, 1 submitted; 0 with full marks; "
                               "0/2 marks in all\n")


def test_table_text_header_wider_than_cells():
    # a question name wider than every cell of its column sets the width; an empty key gives
    # the header alone
    res = [{"id": "s1", "submitted": True, "score": 1, "max": 1,
            "questions": {"long_question": {"status": "ok"}}}]
    assert table_text(res) == ("id  long_question  score\n"
                               "s1  ok             1/1\n"
                               "\n"
                               "1 students in the key, 1 submitted; 1 with full marks; "
                               "1/1 marks in all\n")
    assert table_text([]) == ("id  score\n\n0 students in the key, 0 submitted; 0 with full "
                              "marks; 0/0 marks in all\n")


def test_scores_csv_exact():
    # a formula-like id gets a leading quote; 1 only for "ok"; a question a student does not
    # have is 0; Unix line ends
    assert scores_csv(RESULTS) == ("id,a,b,c,score,max\n"
                                   "s1,1,0,0,1,2\n"
                                   "'=s2,0,0,0,0,2\n"
                                   "s3,0,1,1,2,2\n"
                                   "s4,0,0,0,0,1\n")
