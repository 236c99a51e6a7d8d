"""Re-implementations of the platforms' importers and grading rules, checked against the
platforms' own test cases; the LMS export tests (test_lms_*.py) grade through them.

Moodle (read from github.com/moodle/moodle):

* ``question/format/xml/format.php``: ``readquestions`` (xmlize, UTF-8), ``import_question``,
  ``import_category``, ``import_headers``, ``import_text_with_files`` (``<file name path
  encoding="base64">`` of a text, trimmed ``<text>``), ``import_answer``, ``import_numerical``
  (``<answer fraction>``, ``<tolerance>``, ``<units><unit><multiplier><unit_name>``,
  ``unitgradingtype`` default 0, ``unitpenalty`` 0.1, ``showunits`` default 3 without units
  and 0 with them, ``unitsleft`` 0);
* ``question/type/numerical/questiontype.php``: ``qtype_numerical_answer_processor::
  apply_units`` (spaces removed, ``x10^``/``×10^``/``*10**`` read as ``e``, comma rules,
  pattern ``[+-]?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:e[-+]?\\d+)?``, multiplier ``1/units[unit]``),
  ``contains_thousands_seaparator``;
* ``question/type/numerical/question.php``: ``is_complete_response``,
  ``get_validation_error``, ``get_matching_answer``, ``apply_unit_penalty``,
  ``qtype_numerical_answer::get_tolerance_interval`` (nominal: ``tol + eps max(tol, |a|,
  eps)``, eps = 10^-precision, PHP's precision 14);
* the cases below are Moodle's ``question/type/numerical/tests/answerprocessor_test.php``.

PrairieLearn (read from github.com/PrairieLearn/PrairieLearn):

* ``apps/prairielearn/python/prairielearn/conversion_utils.py``: ``string_to_number`` (U+2212
  replaced by ``-``, spaces between digits removed, ``float``), ``string_fraction_to_number``
  (blank and ``/`` refused when fractions are off);
* ``apps/prairielearn/elements/pl-number-input/pl-number-input.py``: comparison ``relabs``
  through ``grading_utils.is_correct_scalar_ra`` = ``np.allclose(sub, true, rtol, atol)``,
  defaults rtol 1e-2, atol 1e-8; attributes of ``schemas/pl-number-input.json``;
* ``apps/prairielearn/src/schemas/schemas/infoQuestion.json``: required ``uuid`` (pattern
  below), ``type``, ``title``, ``topic``; no other properties than those listed.
"""

from __future__ import annotations

import base64
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
import pytest

# -- Moodle: the XML importer ---------------------------------------------------------------

UNITINPUT, UNITNONE = 0, 3
PHP_EPS = 10.0 ** -14


@dataclass
class MoodleNumerical:
    category: str
    name: str
    text: str
    text_format: str
    files: dict[str, bytes]
    answers: list[tuple[str, float, float]]  # (answer, fraction, tolerance)
    units: dict[str, float]  # unit -> multiplier, in file order
    unitgradingtype: int
    unitpenalty: float
    showunits: int
    unitsleft: int
    idnumber: str | None
    comments: list[str] = field(default_factory=list)


def _text(el: ET.Element | None, default: str = "") -> str:
    """getpath(..., ['#', 'text', 0, '#'], default, true): the trimmed <text> child."""
    if el is None:
        return default
    t = el.find("text")
    return default if t is None else (t.text or "").strip()


def _value(el: ET.Element, tag: str, default):
    c = el.find(tag)
    return default if c is None else (c.text or "")


def moodle_import(xml: bytes) -> list[MoodleNumerical | dict]:
    """What Moodle's XML import makes of ``xml``: numerical questions (with the category they
    go to) and, for any other type, ``{"type": ...}``. Raises on malformed XML."""
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True), encoding="utf-8")
    root = ET.fromstring(xml, parser=parser)
    assert root.tag == "quiz"
    out: list = []
    category = "$course$/top/Default"
    for q in root.findall("question"):
        kind = q.get("type")
        if kind == "category":
            category = _text(q.find("category"))
            continue
        if kind != "numerical":
            out.append({"type": kind})
            continue
        qt = q.find("questiontext")
        files = {}
        for f in qt.findall("file"):
            assert f.get("encoding") == "base64"
            full = (f.get("path") or "/") + f.get("name")
            assert full not in files, f"duplicate file {full}"
            files[full] = base64.b64decode(f.text or "", validate=True)
        answers = []
        for a in q.findall("answer"):
            answers.append((_text(a), float(a.get("fraction", "0")) / 100.0,
                            float(_value(a, "tolerance", "0"))))
        units = {}
        u = q.find("units")
        if u is not None:
            for unit in u.findall("unit"):
                units[(_value(unit, "unit_name", "")).strip()] = float(
                    _value(unit, "multiplier", "1"))
        show = q.find("showunits")
        out.append(MoodleNumerical(
            category=category, name=_text(q.find("name")), text=_text(qt),
            text_format=qt.get("format", "html"), files=files, answers=answers, units=units,
            unitgradingtype=int(_value(q, "unitgradingtype", "0")),
            unitpenalty=float(_value(q, "unitpenalty", "0.1")),
            showunits=int(show.text) if show is not None else (UNITINPUT if units else UNITNONE),
            unitsleft=int(_value(q, "unitsleft", "0")),
            idnumber=_value(q, "idnumber", None),
            comments=[c.text for c in q if c.tag is ET.Comment]))
    return out


def category_levels(path: str) -> tuple[str, list[str]]:
    """Moodle's split of a category path: the context (``$course$``...) and the levels ("/"
    separates, "//" is a literal slash)."""
    parts = [p.replace("\0", "/") for p in path.replace("//", "\0").split("/")]
    return parts[0], [p.strip() for p in parts[1:]]


# -- Moodle: the numerical question type ----------------------------------------------------


def apply_units(response: str | None, units: dict[str, float], unitsbefore: bool = False,
                decsep: str = ".", thousandssep: str = ","
                ) -> tuple[float | None, str | None, float | None]:
    """qtype_numerical_answer_processor::apply_units: (value, unit, multiplier)."""
    if response is None:
        return None, None, None
    r = response.replace(" ", "")
    r = re.sub(r"(?:e|E|(?:x|\*|×)10(?:\^|\*\*))([+-]?\d+)", r"e\1", r)
    if "." in r or r.count(",") > 1:
        r = r.replace(",", "")
    else:  # PHP's str_replace with arrays: one replacement after the other
        for a, b in ((thousandssep, ""), (decsep, "."), (",", ".")):
            r = r.replace(a, b)
    pat = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?"
    m = re.search(pat + r"$", r) if unitsbefore else re.match(pat, r)
    if not m:
        return None, None, None
    num = m.group(0)
    unit = r[: len(r) - len(num)] if unitsbefore else r[len(num):]
    mult = 1.0 / units[unit] if unit in units else None
    return float(num), unit, mult


def within_tolerance(answer: float, tol: float, value: float) -> bool:
    """qtype_numerical_answer::within_tolerance for the nominal tolerance type."""
    t = tol + PHP_EPS * max(abs(tol), abs(answer), PHP_EPS)
    return answer - t <= value <= answer + t


@dataclass(frozen=True)
class Locale:
    decsep: str = "."
    thousandssep: str = ","


EN, DE = Locale(".", ","), Locale(",", ".")


def moodle_validation(q: MoodleNumerical, response: str, loc: Locale = EN) -> str:
    """get_validation_error (the response trimmed as PARAM_RAW_TRIMMED): '' when complete."""
    response = response.strip()
    if not (response or response == "0"):
        return "pleaseenterananswer"
    value, unit, _m = apply_units(response, q.units, bool(q.unitsleft), loc.decsep,
                                  loc.thousandssep)
    if value is None:
        return "invalidnumber"
    if q.showunits != UNITINPUT and unit:
        return "invalidnumbernounit"
    if loc.thousandssep in (".", ",") and loc.thousandssep in response:
        return "pleaseenteranswerwithoutthousandssep"
    return ""


def moodle_grade(q: MoodleNumerical, response: str, loc: Locale = EN) -> float:
    """The fraction a complete response earns (grade_response); an incomplete one earns 0."""
    if moodle_validation(q, response, loc):
        return 0.0
    value, _unit, mult = apply_units(response.strip(), q.units, bool(q.unitsleft),
                                     loc.decsep, loc.thousandssep)
    scaled = value * mult if mult is not None else value
    for a, fraction, tol in q.answers:
        a = float(a)
        if within_tolerance(a, tol, scaled):
            right = mult is not None
        elif within_tolerance(a, tol, value):
            right = False
        else:
            continue
        if right:
            return fraction
        if q.unitgradingtype == 1:
            fraction -= q.unitpenalty * fraction
        elif q.unitgradingtype == 2:
            fraction -= q.unitpenalty
        return max(fraction, 0.0)
    return 0.0


# -- PrairieLearn ---------------------------------------------------------------------------

PL_UUID = re.compile(r"^([0-9a-fA-F]{8}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-"
                     r"[0-9a-fA-F]{12})$")
PL_INFO_REQUIRED = ("uuid", "type", "title", "topic")
PL_INFO_PROPERTIES = {
    "comment", "uuid", "type", "title", "topic", "tags", "authors", "clientFiles",
    "clientTemplates", "template", "gradingMethod", "singleVariant", "showCorrectAnswer",
    "partialCredit", "options", "externalGradingOptions", "dependencies", "workspaceOptions",
    "sharingSets", "sharePublicly", "shareSourcePublicly", "preferences"}
PL_TYPES = ("Calculation", "MultipleChoice", "Checkbox", "File", "MultipleTrueFalse", "v3")
PL_NUMBER_INPUT_ATTRIBUTES = {
    "allow-blank", "allow-complex", "allow-fractions", "answers-name", "aria-label", "atol",
    "blank-value", "comparison", "correct-answer", "custom-format", "digits", "display",
    "initial-value", "label", "placeholder", "rtol", "show-correct-answer", "show-help-text",
    "show-placeholder", "show-score", "size", "suffix", "weight"}


def pl_info_errors(info: object) -> list[str]:
    """What infoQuestion.json's schema refuses in ``info`` (empty when valid)."""
    if not isinstance(info, dict):
        return ["not an object"]
    errs = [f"missing {k}" for k in PL_INFO_REQUIRED if k not in info]
    errs += [f"unknown property {k}" for k in info if k not in PL_INFO_PROPERTIES]
    if not (isinstance(info.get("uuid"), str) and PL_UUID.match(info["uuid"])):
        errs.append("uuid does not match the pattern")
    if info.get("type") not in PL_TYPES:
        errs.append("type not in the enum")
    for k in ("title", "topic"):
        if not isinstance(info.get(k), str):
            errs.append(f"{k} is not a string")
    if "tags" in info and not (isinstance(info["tags"], list)
                               and all(isinstance(t, str) for t in info["tags"])):
        errs.append("tags is not a list of strings")
    return errs


def pl_string_to_number(s: str) -> float | None:
    """conversion_utils.string_to_number with allow_complex=False."""
    s = s.replace("\u2212", "-")
    s = re.sub(r"(?<=\d)\s+(?=\d)", "", s)
    try:
        return float(s)
    except ValueError:
        return None


def pl_parse(s: str | None, allow_fractions: bool = False) -> float | None:
    """string_fraction_to_number: the number, or None for a format error."""
    if s is None or not s.strip():
        return None
    s = s.replace("\u2215", "/").replace("\u00f7", "/")
    if s.count("/") == 1:
        if not allow_fractions:
            return None
        a, b = (pl_string_to_number(x) for x in s.split("/"))
        if a is None or b is None or b == 0:
            return None
        return a / b
    x = pl_string_to_number(s)
    return x if x is not None and math.isfinite(x) else None


def pl_correct(sub: str, answer: float, rtol: float = 1e-2, atol: float = 1e-8) -> bool | None:
    """pl-number-input relabs grading of the raw submission: True/False, None if invalid."""
    x = pl_parse(sub)
    if x is None:
        return None
    return bool(np.allclose(np.float64(x), np.float64(answer), rtol, atol))


# -- the re-implementations against the platforms' own test cases ---------------------------

#: question/type/numerical/tests/answerprocessor_test.php, apply_units_provider
APPLY_UNITS_CASES = [
    (3e8, "m/s", 1, "3x10^8 m/s"), (3e8, "", None, "3x10^8"), (1, "c", 299792458, "1c"),
    (1, "mph", 0.44704, "0001.000 mph"), (1, "frogs", None, "1 frogs"),
    (None, None, None, ". m/s"), (None, None, None, ""), (None, None, None, "    ")]


@pytest.mark.parametrize(("value", "unit", "mult", "text"), APPLY_UNITS_CASES)
def test_apply_units_as_moodles_own_tests(value, unit, mult, text):
    units = {"m/s": 1, "c": 3.3356409519815e-9, "mph": 2.2369362920544}
    v, u, m = apply_units(text, units)
    assert (v is None) == (value is None) and (value is None or abs(v - value) < 1e-4)
    assert u == unit
    assert (m is None) == (mult is None) and (mult is None or abs(m - mult) < 1e-4)


def test_apply_units_other_locales_as_moodles_own_tests():
    # euro_provider: decsep ",", thousandssep " "; percent_provider; currency_provider
    assert apply_units("-1 000", {}, False, ",", " ") == (-1000.0, "", None)
    assert apply_units("3,14159", {}, False, ",", " ")[:2] == (3.14159, "")
    assert apply_units("3%", {"%": 100})[:2] == (3.0, "%")
    assert apply_units("1e-6 %", {"%": 100})[0] == 1e-6
    assert apply_units("£1,234.56", {"$": 1, "£": 1}, True) == (1234.56, "£", 1.0)
    assert apply_units("frog 100", {"$": 1, "£": 1}, True) == (100.0, "frog", None)


def test_nominal_tolerance_interval():
    # |x - a| <= tol, with PHP's 1e-14 slack only
    assert within_tolerance(10.0, 0.05, 10.05) and within_tolerance(10.0, 0.05, 9.95)
    assert not within_tolerance(10.0, 0.05, 10.0500001)
    assert within_tolerance(-3.0, 0.0, -3.0) and not within_tolerance(-3.0, 0.0, -3.000001)


def test_pl_rule_is_numpy_allclose_with_defaults():
    # the documented default rtol 1e-2 accepts 1 % off: the reason the export sets its own
    assert pl_correct("101", 100.0) is True and pl_correct("102", 100.0) is False
    assert pl_correct("\u22122.5", -2.5, 0, 1e-9) is True  # U+2212 is read
    assert pl_correct("2,5", 2.5) is None and pl_correct("1/2", 0.5) is None
    assert pl_correct("3 rad/s", 3.0) is None and pl_correct("", 0.0) is None


def test_pl_info_schema_check():
    good = {"uuid": "0f0e7f6e-1a1b-4c4d-8e8f-0a0b0c0d0e0f", "type": "v3", "title": "t",
            "topic": "x"}
    assert pl_info_errors(good) == []
    assert pl_info_errors({**good, "uuid": "nope"}) and pl_info_errors({**good, "x": 1})
    assert pl_info_errors({k: v for k, v in good.items() if k != "topic"})
