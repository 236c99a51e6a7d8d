"""What ``fourbar assignment`` writes: student sheets (no answers), the readable solution key,
the Moodle XML export and the gradebook CSV."""

from __future__ import annotations

import csv
import html
import io

from fourbar.assign.doc import Doc
from fourbar.assign.sets import ProblemSet, givens
from fourbar.assign.work import Work, fmt


def number(x: float) -> str:
    """A key value in an export: ten significant digits, no exponent for ordinary sizes."""
    return f"{x:.10g}"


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
                   "drawn).")
    else:
        out.append(f"Assembly mode {g['mode']} ({turn}); the figure shows one pose, "
                   f"θ₁ = {g['theta1']}°.")
    out.append(ps.intro.format(**g))
    return out


def submission_line(ps: ProblemSet, sid: str) -> str:
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["id", *(q.name for q in ps.questions)])
    wr.writerow([sid, *([""] * len(ps.questions))])
    return buf.getvalue().rstrip("\n")


def sheet(ps: ProblemSet, row: dict[str, str], w: Work, svg: str) -> Doc:
    """A student's sheet: givens, their figure, the questions; no answers."""
    g = givens(w.params)
    d = Doc(f"{ps.title}: {who(row)}")
    d.h(1, f"{ps.title}: assignment")
    d.p(f"Student: {who(row)}")
    d.p(f"Problem set: {ps.name} ({ps.title})")
    d.h(2, "Your linkage")
    for line in given_lines(ps, w):
        d.p(line)
    d.raw(f'<div class="figure">\n{svg}</div>')
    d.h(2, "Questions")
    d.ol([f"{q.name}{' [' + q.unit + ']' if q.unit else ''}: {q.prompt.format(**g)} "
          f"Accepted {q.rule()}." for q in ps.questions])
    d.h(2, "Submitting")
    d.p("Give your answers as numbers (decimal point, no units), in a CSV file with these "
        "columns and your row:")
    d.pre(submission_line(ps, row["id"]))
    return d


def key_doc(ps: ProblemSet, entries: list[tuple[dict, Work, dict, dict]]) -> Doc:
    """The readable solution key: for each student the givens, the worked steps and a table of
    answers with their tolerances."""
    d = Doc(f"Solution key: {ps.title}")
    d.h(1, f"Solution key: {ps.title} ({ps.name})")
    d.p(f"{len(entries)} students. Private: do not publish. Numbers are rounded to 4 decimals "
        "here; answers.json holds them in full.")
    for row, w, answers, tols in entries:
        d.h(2, who(row), cls="student")
        for line in given_lines(ps, w):
            d.p(line)
        d.ol(ps.steps(w))
        d.table(["question", "answer", "unit", "accepted ±"],
                [[q.name, fmt(answers[q.name]), q.unit, f"{tols[q.name]:.4g}"]
                 for q in ps.questions])
    return d


def moodle_xml(ps: ProblemSet, entries: list[tuple[dict, Work, dict, dict]]) -> str:
    """Moodle XML: a category per student holding one numerical question per question, with the
    key's value and its absolute tolerance (Moodle's 'nominal' tolerance)."""
    e = html.escape
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<quiz>"]
    for row, w, answers, tols in entries:
        sid = row["id"]
        g = givens(w.params)
        out += [
            '  <question type="category">',
            # Moodle splits category paths at "/", and reads "//" as a literal slash
            f"    <category><text>$course$/fourbar/{e(ps.name)}/{e(sid.replace('/', '//'))}"
            "</text></category>",
            "  </question>",
        ]
        context = "".join(f"<p>{e(t)}</p>" for t in given_lines(ps, w))
        for q in ps.questions:
            unit = f" [{q.unit}]" if q.unit else ""
            text = f"{context}<p>{e(q.prompt.format(**g))}{e(unit)}</p>"
            out += [
                '  <question type="numerical">',
                f"    <name><text>{e(sid)} {e(ps.name)} {e(q.name)}</text></name>",
                f'    <questiontext format="html"><text>{e(text)}</text></questiontext>',
                "    <defaultgrade>1</defaultgrade>",
                "    <penalty>0</penalty>",
                "    <hidden>0</hidden>",
                f'    <answer fraction="100" format="moodle_auto_format">'
                f"<text>{number(answers[q.name])}</text>",
                f"      <tolerance>{number(tols[q.name])}</tolerance>",
                "      <feedback><text></text></feedback>",
                "    </answer>",
                "  </question>",
            ]
    out.append("</quiz>")
    return "\n".join(out) + "\n"


def gradebook_csv(ps: ProblemSet, columns: list[str],
                  entries: list[tuple[dict, Work, dict, dict]]) -> str:
    """One row per student: the roster's columns, the set, and each answer with its tolerance."""
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    extra = [c for c in columns if c != "id"]
    head = ["id", *extra, "set"]
    for q in ps.questions:
        head += [q.name, f"{q.name}_tolerance"]
    wr.writerow(head)
    for row, _w, answers, tols in entries:
        line = [row["id"], *(row.get(c, "") for c in extra), ps.name]
        for q in ps.questions:
            line += [number(answers[q.name]), number(tols[q.name])]
        wr.writerow(line)
    return buf.getvalue()


def template_csv(ps: ProblemSet, ids: list[str]) -> str:
    """An empty submissions file: the id column and one column per question."""
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["id", *(q.name for q in ps.questions)])
    for sid in ids:
        wr.writerow([sid, *([""] * len(ps.questions))])
    return buf.getvalue()


__all__ = ["gradebook_csv", "key_doc", "moodle_xml", "sheet", "template_csv"]
