"""What ``fourbar assignment`` writes: student sheets (no answers), the readable solution key,
the Moodle XML export and the gradebook CSV."""

from __future__ import annotations

import csv
import html
import io

from fourbar.assign.doc import Doc
from fourbar.assign.safety import KEY_MARKER, csv_cell
from fourbar.assign.sets import ProblemSet, givens
from fourbar.assign.work import Work, fmt

ZERO = 1e-12
"""Below this size a key value is zero (rounding residue of an exact zero, e.g. 7.3e-17)."""


def number(x: float) -> str:
    """A key value in an export: ten significant digits, no exponent for ordinary sizes, and
    exact zeros (|x| < `ZERO`) as ``0``."""
    return "0" if abs(x) < ZERO else f"{x:.10g}"


def display_name(row: dict[str, str]) -> str:
    """The student's name from a roster row (a ``name`` column, any case), else ''."""
    for k, v in row.items():
        if k.lower() in ("name", "full name", "fullname", "student"):
            return v.strip()
    return ""


def who(row: dict[str, str]) -> str:
    name = display_name(row)
    return f"{name} ({row['id']})" if name else row["id"]


def given_lines(ps: ProblemSet, w: Work) -> list[str]:
    p, g = w.params, givens(w.params)
    turn = "the triangle P₁₂ → P₂₃ → P₃₄ runs " + (
        "clockwise" if p["mode"] == "minus" else "counter-clockwise")
    out = [f"Link lengths: a₁ = {g['a1']} (input, pivot P₁₄ at the origin), a₂ = {g['a2']} "
           f"(coupler), a₃ = {g['a3']} (output, pivot P₃₄ at (a₄, 0)), a₄ = {g['a4']} (ground); "
           f"a {w.linkage.grashof} linkage."]
    if "theta1" in ps.given:
        out.append(f"Input angle θ₁ = {g['theta1']}°, assembly mode {g['mode']} ({turn}, as "
                   "in the figure).")
    else:
        out.append(f"Assembly mode {g['mode']} ({turn}); the figure shows one pose, "
                   f"θ₁ = {g['theta1']}°.")
    out.append(ps.intro.format(**g))
    return out


def submission_line(ps: ProblemSet, sid: str) -> str:
    return (template_head(ps) + template_row(ps, sid)).rstrip("\n")


def sheet(ps: ProblemSet, row: dict[str, str], w: Work, svg: str, caption: str = "") -> Doc:
    """A student's sheet: givens, their figure (with ``caption`` saying what it shows), the
    questions; no answers."""
    g = givens(w.params)
    d = Doc(f"{ps.title}: {who(row)}")
    d.h(1, f"{ps.title}: assignment")
    d.p(f"Student: {who(row)}")
    d.p(f"Problem set: {ps.name} ({ps.title})")
    d.h(2, "Your linkage")
    for line in given_lines(ps, w):
        d.p(line)
    d.raw(f'<div class="figure">\n{svg}</div>')
    if caption:
        d.p(caption)
    d.h(2, "Questions")
    d.ol([f"{q.name}{' [' + q.unit + ']' if q.unit else ''}: {q.prompt.format(**g)} "
          f"Accepted {q.rule()}." for q in ps.questions])
    d.h(2, "Submitting")
    d.p("Give your answers as numbers (decimal point, no units), in a CSV file with these "
        "columns and your row:")
    d.pre(submission_line(ps, row["id"]))
    return d


def key_head(ps: ProblemSet, n: int) -> Doc:
    """The solution key's title and note (the part before the students)."""
    d = Doc(f"Solution key: {ps.title}")
    d.h(1, f"Solution key: {ps.title} ({ps.name})")
    d.p(f"{n} students. Private ({KEY_MARKER}). Numbers are rounded to 4 decimals "
        "here; answers.json holds them in full.")
    return d


def key_student(ps: ProblemSet, row: dict, w: Work, answers: dict, tols: dict) -> Doc:
    """One student's part of the solution key: givens, worked steps, answers."""
    d = Doc("")
    d.h(2, who(row), cls="student")
    for line in given_lines(ps, w):
        d.p(line)
    d.ol(ps.steps(w))
    d.table(["question", "answer", "unit", "accepted ±"],
            [[q.name, fmt(answers[q.name]), q.unit, f"{tols[q.name]:.4g}"]
             for q in ps.questions])
    return d


def key_doc(ps: ProblemSet, entries: list[tuple[dict, Work, dict, dict]]) -> Doc:
    """The readable solution key: for each student the givens, the worked steps and a table of
    answers with their tolerances."""
    d = key_head(ps, len(entries))
    for row, w, answers, tols in entries:
        d.blocks += key_student(ps, row, w, answers, tols).blocks
    return d


MOODLE_HEAD = (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {KEY_MARKER} -->\n'
               "<!-- One category per student: Moodle cannot give a category to one student "
               "only, so use it for one quiz per student, or use the pool (the moodle-pool export "
               "of fourbar assignment) for a class quiz. -->\n<quiz>\n")
MOODLE_TAIL = "</quiz>\n"


def moodle_student(ps: ProblemSet, row: dict, w: Work, answers: dict, tols: dict) -> str:
    """One student's Moodle category and numerical questions (units declared, the way to type
    the answer stated, an angle's neighbour across 0°/360° accepted when the tolerance reaches
    it). Moodle cannot give this category to this student alone: it serves one quiz per
    student; a class quiz uses the pool (`fourbar.assign.moodle`)."""
    from fourbar.assign.moodle import how_to_type, unit_names  # moodle imports this module

    e = html.escape
    sid = row["id"]
    g = givens(w.params)
    out = [
        '  <question type="category">',
        # Moodle splits category paths at "/", and reads "//" as a literal slash
        f"    <category><text>$course$/fourbar/{e(ps.name)}/{e(sid.replace('/', '//'))}"
        "</text></category>",
        "  </question>",
    ]
    # no figure here: the student's figure is on their sheet
    context = "".join(f"<p>{e(t.replace('as in the figure', 'as in the figure on your sheet'))}"
                      "</p>" for t in given_lines(ps, w))
    for q in ps.questions:
        unit = f" [{q.unit}]" if q.unit else ""
        text = (f"{context}<p>{e(q.prompt.format(**g))}{e(unit)}</p>"
                f"<p>{e(how_to_type(q))}</p>")
        a, t = answers[q.name], tols[q.name]
        keys = [a]
        if q.angle and a - t < 0.0:
            keys.append(a + 360.0)
        elif q.angle and a + t >= 360.0:
            keys.append(a - 360.0)
        out += [
            '  <question type="numerical">',
            f"    <name><text>{e(sid)} {e(ps.name)} {e(q.name)}</text></name>",
            f'    <questiontext format="html"><text>{e(text)}</text></questiontext>',
            "    <defaultgrade>1</defaultgrade>",
            "    <penalty>0</penalty>",
            "    <hidden>0</hidden>",
        ]
        for k in keys:
            out += [
                f'    <answer fraction="100" format="moodle_auto_format">'
                f"<text>{number(k)}</text>",
                f"      <tolerance>{number(t)}</tolerance>",
                "      <feedback><text></text></feedback>",
                "    </answer>",
            ]
        names = unit_names(q)
        if names:
            out += ["    <units>", *(f"      <unit><multiplier>1</multiplier><unit_name>{e(n)}"
                                     "</unit_name></unit>" for n in names), "    </units>"]
        out += [
            "    <unitgradingtype>0</unitgradingtype>",
            "    <unitpenalty>0</unitpenalty>",
            f"    <showunits>{0 if names else 3}</showunits>",
            "    <unitsleft>0</unitsleft>",
            "  </question>",
        ]
    return "\n".join(out) + "\n"


def moodle_xml(ps: ProblemSet, entries: list[tuple[dict, Work, dict, dict]]) -> str:
    """Moodle XML: a category per student holding one numerical question per question, with the
    key's value and its absolute tolerance (Moodle's 'nominal' tolerance)."""
    return MOODLE_HEAD + "".join(moodle_student(ps, *e) for e in entries) + MOODLE_TAIL


def csv_line(cells: list) -> str:
    """One CSV line; free-text cells neutralised for spreadsheets (`csv_cell`)."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([csv_cell(c) for c in cells])
    return buf.getvalue()


def gradebook_head(ps: ProblemSet, columns: list[str]) -> str:
    extra = [c for c in columns if c != "id"]
    head = ["id", *extra, "set"]
    for q in ps.questions:
        head += [q.name, f"{q.name}_tolerance"]
    return csv_line(head)


def gradebook_row(ps: ProblemSet, columns: list[str], row: dict, answers: dict,
                  tols: dict) -> str:
    """A student's gradebook line: roster cells are free text; answers are numbers."""
    extra = [c for c in columns if c != "id"]
    line: list = [row["id"], *(row.get(c, "") for c in extra), ps.name]
    for q in ps.questions:
        line += [_num(answers[q.name]), _num(tols[q.name])]
    return csv_line(line)


class _Num(float):
    """A float that prints as `number` (a numeric cell, never neutralised)."""

    def __str__(self) -> str:
        return number(self)


def _num(x: float) -> float:
    return _Num(x)


def gradebook_csv(ps: ProblemSet, columns: list[str],
                  entries: list[tuple[dict, Work, dict, dict]]) -> str:
    """One row per student: the roster's columns, the set, and each answer with its tolerance."""
    return gradebook_head(ps, columns) + "".join(
        gradebook_row(ps, columns, row, answers, tols) for row, _w, answers, tols in entries)


def template_head(ps: ProblemSet) -> str:
    return csv_line(["id", *(q.name for q in ps.questions)])


def template_row(ps: ProblemSet, sid: str) -> str:
    return csv_line([sid, *([""] * len(ps.questions))])


def template_csv(ps: ProblemSet, ids: list[str]) -> str:
    """An empty submissions file: the id column and one column per question."""
    return template_head(ps) + "".join(template_row(ps, sid) for sid in ids)


__all__ = ["gradebook_csv", "key_doc", "moodle_xml", "sheet", "template_csv"]
