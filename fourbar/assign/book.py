"""The book's exercises, rendered from the same problem sets as the assignments.

A lecture asks for its exercise by set name; the student edition shows the givens, the figure
and the questions, and the instructor edition adds the answers and the worked steps. Nothing
here is MkDocs-specific: the site layer puts the returned Markdown into the page.
"""

from __future__ import annotations

from fourbar.assign.doc import Doc
from fourbar.assign.figure import sheet_figure
from fourbar.assign.render import given_lines
from fourbar.assign.sets import exercise, get_set, solve_variant
from fourbar.assign.work import fmt


def exercise_markdown(set_name: str, solutions: bool = False, figure: bool = True,
                      heading_level: int = 2) -> str:
    """Markdown of the book's exercise for ``set_name`` (its default variant).

    Parameters
    ----------
    solutions : bool
        False for the student edition (no answers anywhere in the text), True for the
        instructor edition (answers with tolerances and the worked steps).
    figure : bool
        Include the linkage figure as an inline ``<svg>`` (wrapped in ``<div class="figure">``).
    heading_level : int
        Level of the "Exercise" heading (the solution heading is one deeper).

    Examples
    --------
    >>> md = exercise_markdown("velocity", figure=False)
    >>> md.splitlines()[0]
    '## Exercise: Velocity ratios'
    >>> "20.5445" in md, "20.5445" in exercise_markdown("velocity", solutions=True, figure=False)
    (False, True)
    """
    ps = get_set(set_name)
    ex = exercise(set_name)
    w, answers, tols = solve_variant(ps, ex["params"])
    d = Doc(ps.title)
    d.h(heading_level, f"Exercise: {ps.title}")
    for line in given_lines(ps, w):
        d.p(line)
    if figure:
        svg, caption = sheet_figure(ps, w, answers, "the")  # nothing to measure answers from
        d.raw(f'<div class="figure">\n{svg}</div>')
        d.p(caption)
    d.ol([f"{q['prompt']}" + (f" [{q['unit']}]" if q["unit"] else "") for q in ex["questions"]])
    if solutions:
        d.h(heading_level + 1, "Solution")
        d.ol(ex["steps"])
        d.table(["question", "answer", "unit", "accepted ±"],
                [[q["name"], fmt(answers[q["name"]]), q["unit"], f"{tols[q['name']]:.4g}"]
                 for q in ex["questions"]])
    return d.markdown()
