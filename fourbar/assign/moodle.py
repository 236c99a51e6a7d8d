"""Moodle XML for Moodle to grade: a pool of verified variants per question, with figures,
units and typing instructions, for a quiz of "random question from category" slots.

Written against Moodle's own importer and numerical question type (``question/format/xml/
format.php``: ``import_numerical``, ``import_text_with_files``; ``question/type/numerical/
questiontype.php``: ``qtype_numerical_answer_processor::apply_units``; ``question.php``:
``get_matching_answer``, ``qtype_numerical_answer::get_tolerance_interval``):

* one category per question, ``$course$/fourbar/<set> (<class>)/<question>``, holding N
  numerical questions, one per pool variant (`fourbar.assign.pool.pool`); a quiz takes
  one random question from each category, so each student gets some variant that Moodle
  grades. Moodle cannot hand category X to student X only: a per-student keyed assignment
  goes through sheets and ``fourbar grade`` instead (docs/instructors/lms-keyed.md);
* the figure is a ``<file encoding="base64">`` of the question text, shown by an ``<img>``
  whose ``src`` is ``@@PLUGINFILE@@/<name>`` (Moodle rewrites it to the stored file);
* the unit is declared (``<units>``, multiplier 1, optional: ``unitgradingtype`` 0,
  ``showunits`` 0 = typed in the answer box), so ``237.3 deg`` and ``237.3`` are both read;
* the answer is the key with the sheets' absolute tolerance (Moodle's "nominal" type);
* an angle is asked in [0°, 360°) and the pool keeps angles clear of 0° and 360°
  (`fourbar.assign.pool.seam_clear`), since Moodle does not reduce modulo 360;
* the question says how to type a number: Moodle refuses the minus sign U+2212 (its pattern is
  ``[+-]?``) and reads a decimal comma only where the site's language uses one.

Each question carries its own self-test in an XML comment (``fourbar-selftest``): the key, and
two wrong answers that the rule must refuse; the test suite runs them.
"""

from __future__ import annotations

import base64
import html
import json
import re
from pathlib import Path

from fourbar.assign.figure import sheet_figure
from fourbar.assign.pool import pool
from fourbar.assign.render import given_lines, number
from fourbar.assign.safety import KEY_MARKER, check_not_published, read_head
from fourbar.assign.sets import ProblemSet, Question, givens
from fourbar.assign.work import Work
from fourbar.errors import FourbarError
from fourbar.store import atomic_write

UNIT_NAMES = {"°": ("°", "deg", "degrees"), "rad/s": ("rad/s",),
              "rad/s²": ("rad/s²", "rad/s^2", "rad/s2")}
"""The unit names Moodle accepts after the number for each unit of a question (all with multiplier
1; Moodle removes spaces before it looks the unit up, so none has one).
"""

FIGURE_ALT = "Sketch of the four-bar linkage with its links and joints named"

POOL_MARK = "fourbar-moodle-pool"
"""In the first lines of every pool file (so ``--force`` replaces only such a file)."""
HEAD = (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {KEY_MARKER} -->\n'
        f"<!-- {POOL_MARK}: import into the question bank (Import > Moodle XML) -->\n<quiz>\n")
TAIL = "</quiz>\n"


def unit_names(q: Question) -> tuple[str, ...]:
    """The unit names declared for ``q`` (empty for a pure number)."""
    if not q.unit:
        return ()
    return UNIT_NAMES.get(q.unit, (q.unit.replace(" ", ""),))


def how_to_type(q: Question, platform: str = "moodle") -> str:
    """What the question tells the student about typing the answer, for Moodle's reading of a
    number (`fourbar.assign.moodle`) or PrairieLearn's (``platform="prairielearn"``:
    either minus sign is read, the unit is printed after the box and must not be typed)."""
    rule = q.rule().replace(" (modulo 360°)", "")
    if platform == "prairielearn":
        parts = ["Type one number with a decimal point (12.5), negative with a minus sign "
                 "(-0.25)."]
    else:
        parts = ["Type one number with a decimal point (12.5) and the keyboard's minus key for "
                 "a negative value (-0.25); the typographic minus sign (−) and a decimal comma "
                 "are not read."]
    if q.angle:
        parts.append("Give the angle in degrees with 0 ≤ value < 360.")
    names = unit_names(q)
    if names and platform == "prairielearn":
        parts.append("The unit is printed after the box: type the number only.")
    elif names:
        example = f"{'237.5' if q.angle else '12.5'} {names[1] if len(names) > 1 else names[0]}"
        parts.append(f"The unit may follow the number ({example}) or be left out.")
    parts.append(f"Accepted {rule}.")
    return " ".join(parts)


def category_path(ps: ProblemSet, kind: str, q: Question) -> str:
    """The Moodle category of question ``q``'s pool (``/`` separates levels)."""
    return f"$course$/fourbar/{ps.name} ({kind})/{q.name}"


def self_test(q: Question, answer: float, tol: float) -> dict:
    """The question's own test: the key (must be accepted) and two wrong answers (must be
    refused): twice the tolerance off, and the sign flipped (a typical slip; for an angle or a
    value near zero, twice the tolerance off on the other side)."""
    wrong = [answer + 2.0 * tol]
    if q.angle or abs(answer) <= 2.0 * tol:
        wrong.append(answer - 2.0 * tol)
    else:
        wrong.append(-answer)
    return {"accept": number(answer), "refuse": [number(x) for x in wrong]}


def lms_given_lines(ps: ProblemSet, w: Work) -> list[str]:
    """The givens as the sheets state them (`given_lines`), less
    the sheets' remark on the pose a figure shows when no input angle is given: an exported
    question's figure is drawn at the pose its caption names."""
    return [re.sub(r"; the figure shows one pose, θ₁ = [^°]*°", "", t)
            for t in given_lines(ps, w)]


def _e(text: str) -> str:
    return html.escape(text, quote=True)


def question_xml(ps: ProblemSet, kind: str, q: Question, i: int, w: Work, answer: float,
                 tol: float, figure: tuple[str, str]) -> str:
    """One numerical question of the pool: variant ``i`` of question ``q``."""
    svg, caption = figure
    fname = f"{ps.name}-{i:04d}.svg"
    g = givens(w.params)
    body = "".join(f"<p>{_e(t)}</p>" for t in lms_given_lines(ps, w))
    body += (f'<p><img src="@@PLUGINFILE@@/{fname}" alt="{_e(FIGURE_ALT)}" '
             'style="max-width:100%"></p>'
             f"<p><em>{_e(caption)}</em></p>"
             f"<p><strong>{_e(q.prompt.format(**g))}</strong>"
             f"{_e(' [' + q.unit + ']') if q.unit else ''}</p>"
             f"<p>{_e(how_to_type(q))}</p>")
    data = base64.b64encode(svg.encode("utf-8")).decode("ascii")
    ident = f"fourbar-{ps.name}-{kind}-{i:04d}-{q.name}"
    out = [
        '  <question type="numerical">',
        f"    <!-- fourbar-selftest {json.dumps(self_test(q, answer, tol))} -->",
        f"    <name><text>{_e(f'{ps.name} {q.name} #{i:04d}')}</text></name>",
        f'    <questiontext format="html"><text>{_e(body)}</text>',
        f'      <file name="{fname}" path="/" encoding="base64">{data}</file>',
        "    </questiontext>",
        '    <generalfeedback format="html"><text></text></generalfeedback>',
        "    <defaultgrade>1</defaultgrade>",
        "    <penalty>0.3333333</penalty>",
        "    <hidden>0</hidden>",
        f"    <idnumber>{_e(ident)}</idnumber>",
        '    <answer fraction="100" format="moodle_auto_format">',
        f"      <text>{number(answer)}</text>",
        '      <feedback format="html"><text></text></feedback>',
        f"      <tolerance>{number(tol)}</tolerance>",
        "    </answer>",
    ]
    names = unit_names(q)
    if names:
        out.append("    <units>")
        out += [f"      <unit><multiplier>1</multiplier><unit_name>{_e(n)}</unit_name></unit>"
                for n in names]
        out.append("    </units>")
    out += [
        "    <unitgradingtype>0</unitgradingtype>",
        "    <unitpenalty>0</unitpenalty>",
        f"    <showunits>{0 if names else 3}</showunits>",
        "    <unitsleft>0</unitsleft>",
        "  </question>",
    ]
    return "\n".join(out) + "\n"


def category_xml(path: str, info: str) -> str:
    return ("  <question type=\"category\">\n"
            f"    <category><text>{_e(path)}</text></category>\n"
            f'    <info format="html"><text>{_e(info)}</text></info>\n'
            "  </question>\n")


def pool_xml(ps: ProblemSet, kind: str, seed: str, n: int) -> str:
    """Moodle XML of a pool of ``n`` variants of every question of ``ps`` (a category per
    question); the same bytes for the same arguments."""
    variants = pool(ps, kind, seed, n)
    figures = [sheet_figure(ps, w, answers, whose="the") for _p, w, answers, _t in variants]
    parts = [HEAD]
    for q in ps.questions:
        parts.append(category_xml(
            category_path(ps, kind, q),
            f"fourbar {ps.title}: {n} variants of question {q.name}, one linkage each; put one "
            "'random question from this category' in the quiz."))
        for i, ((_p, w, answers, tols), fig) in enumerate(zip(variants, figures, strict=True),
                                                          1):
            parts.append(question_xml(ps, kind, q, i, w, answers[q.name], tols[q.name], fig))
    parts.append(TAIL)
    return "".join(parts)


def write_pool(ps: ProblemSet, kind: str, seed: str, n: int, out: str | Path,
               force: bool = False) -> Path:
    """Write `pool_xml` to the file ``out`` (``.xml``; mode 0600, a private key file):
    a new file, or with ``force`` an earlier pool file of fourbar; written to a temporary file
    renamed into place, so nothing is half-written."""
    p = Path(out)
    if p.suffix.lower() != ".xml":
        raise FourbarError(f"--out {out}: a Moodle pool is one XML file; give a name ending "
                           "in .xml")
    if not p.absolute().parent.is_dir():
        raise FourbarError(f"--out {out}: the directory {p.absolute().parent} does not exist")
    check_not_published(p)
    if p.exists() or p.is_symlink():
        if p.is_symlink() or not p.is_file():
            raise FourbarError(f"--out {out}: exists and is not a regular file")
        if not force:
            raise FourbarError(f"--out {out}: exists (pass --force to replace an earlier pool)")
        head = read_head(p, 4096) or b""
        if POOL_MARK.encode() not in head:
            raise FourbarError(f"--out {out}: not a Moodle pool of fourbar; refusing to "
                               "replace it")
    text = pool_xml(ps, kind, seed, n)
    try:
        atomic_write(p.absolute(), text.encode("utf-8"), mode=0o600, parents=False)
    except OSError as exc:
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    return p
