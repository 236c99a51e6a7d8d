"""Every call from the site into the ``fourbar`` package, one adapter per kind of content.

This module is the contract between the book and the package. Each adapter imports lazily (a
warm, fully cached build never imports ``fourbar``) and turns a missing module or attribute
into a ``SiteError`` that names what is missing, so the build stops with a clear message.

Contracts (what the package provides, and how the site reads it):

``fourbar``                      ``Linkage``, ``solve``, ``analyze``, ``sweep`` (core API)
``fourbar.content.book.page_values(page) -> Mapping[str, number | str]``
                                 a page's named values (module ``lectureNN`` per lecture)
``fourbar.extrema.extrema``      ``extrema(lk, omega1=...) -> {"modes": [...]}`` (issue 2 JSON)
``fourbar.symbolic.latex(eq_id) -> str``
                                 display TeX of equation ``eq_id`` ("eq18"), ending in its
                                 ``\\tag{18}`` (or none); KeyError for an unknown id
``fourbar.paper.printed``        ``TABLE1`` (dict), ``TABLE2`` (condition -> equation id),
                                 ``TABLE3`` (list of rows), ``TABLE4`` (``rows``), numbers as
                                 printed, and ``EQUATIONS[id]["latex"]`` (printed TeX); read
                                 by ``printed_table`` into text cells keyed as in ``tables``
``fourbar.content.figures.FIGURES``  figure functions returning objects with ``.name``,
                                 ``.number``, ``.alt``, ``.caption``, ``.svg``; a directive
                                 names a function (``fig2`` = the one named ``fig2_*``,
                                 ``velocity-ratios`` = ``velocity_ratios``)
``fourbar.paper.verify.report()`` list of ``{"id", "status", ...}`` (errata marks, Table II)
``fourbar.cli.build_parser()``   the CLI's argparse parser (help texts for the reference)
"""

from __future__ import annotations

import importlib
import json
import math
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

from . import text
from .errors import SiteError

ROOT = Path(__file__).resolve().parents[3]


def _module(name: str, purpose: str) -> ModuleType:
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        raise SiteError(f"{purpose} needs {name}, which does not import: {exc}") from exc


def _attr(module: ModuleType, attr: str, purpose: str) -> Any:
    try:
        return getattr(module, attr)
    except AttributeError:
        raise SiteError(f"{purpose} needs {module.__name__}.{attr}, which does not exist") from None


def core(name: str) -> Any:
    """One name of the core API (``Linkage``, ``solve``, ``analyze``, ``sweep``)."""
    return _attr(_module("fourbar", "the core API"), name, "the core API")


def extrema(lk: Any, omega1: float = 10.0) -> dict[str, Any]:
    fn = _attr(_module("fourbar.extrema", "Tables III/IV"), "extrema", "Tables III/IV")
    return fn(lk, omega1=omega1)


#: The folder (of the site's pages) whose pages have named values: the lectures.
BOOK_PAGES = "lectures/"


def page_values(page: str) -> dict[str, Any]:
    """The named values of ``page``, a page path such as ``lectures/03-velocity.md``
    (``fourbar.content.book.page_values`` of its stem; empty outside ``lectures/``)."""
    if not page.startswith(BOOK_PAGES):
        return {}
    purpose = f"the named values of {page}"
    fn = _attr(_module("fourbar.content.book", purpose), "page_values", purpose)
    try:
        return dict(fn(page.rsplit("/", 1)[-1].removesuffix(".md")))
    except (TypeError, ValueError) as exc:
        raise SiteError(str(exc)) from exc


def value_namespace(page: str | None = None) -> dict[str, Any]:
    """The names an inline ``fourbar:value`` expression may use: the base names below, plus
    (when ``page`` is given) the page's named values, which shadow them."""
    names: dict[str, Any] = {n: core(n) for n in ("Linkage", "solve", "analyze", "sweep")}
    names["extrema"] = lambda lk, omega1=10.0: extrema(lk, omega1)
    names.update(abs=abs, min=min, max=max, len=len, round=round)
    # the trigonometry a worked example needs (degrees helpers included)
    trig = ("cos", "sin", "tan", "atan2", "acos", "asin", "sqrt", "radians", "degrees", "pi")
    names.update({k: getattr(math, k) for k in trig})
    if page is not None:
        names.update(page_values(page))
    return names


def equation_latex(eq: str) -> str:
    """Display TeX of the paper's equation ``eq`` ("18" or an id such as "coef")."""
    eq_id = f"eq{eq}" if eq.isdigit() else eq
    purpose = f"equation {eq_id}"
    fn = _attr(_module("fourbar.symbolic", purpose), "latex", purpose)
    try:
        tex = fn(eq_id)
    except KeyError as exc:
        raise SiteError(f"fourbar.symbolic has no equation {eq_id!r}: {exc}") from None
    if not isinstance(tex, str) or not tex.strip():
        raise SiteError(f"fourbar.symbolic.latex({eq_id!r}) returned {tex!r}")
    return tex


def printed_number(x: float) -> str:
    """The paper's printed text of a transcribed number (``text.printed``).

    The paper prints integers bare (5, 45°, 1) and every other entry with four decimals, so a
    float that is integral prints as an integer and any other with four decimals; infinity is ∞.
    """
    return text.printed(x)


def printed_table(number: int) -> dict[str, str]:
    """The paper's printed cells of Table ``number``, as text keyed like ``tables`` cells."""
    purpose = f"Table {number}"
    printed = _module("fourbar.paper.printed", purpose)
    if number == 1:
        t1 = _attr(printed, "TABLE1", purpose)
        return {k: printed_number(v) + ("°" if k.startswith("theta") else "")
                for k, v in t1.items()}
    if number == 2:
        t2 = _attr(printed, "TABLE2", purpose)
        eqs = _attr(printed, "EQUATIONS", purpose)
        return {k: eqs[v]["latex"] for k, v in t2.items()}
    if number == 3:
        cells = {}
        for j, row in enumerate(_attr(printed, "TABLE3", purpose), 1):
            cells[f"theta1_crit{j}"] = printed_number(row["theta1"]) + "°"
            cells[f"P13_{j}"] = printed_number(row["P13"])
            cells[f"ratio41_{j}"] = printed_number(row["ratio"])
        return cells
    if number == 4:
        cells = {}
        for j, row in enumerate(_attr(printed, "TABLE4", purpose)["rows"], 1):
            cells[f"theta1_crit{j}"] = printed_number(row["theta1"]) + "°"
            cells[f"omega4_crit{j}"] = printed_number(row["thetadot4"])
            cells[f"alpha4_max{j}"] = printed_number(row["thetaddot4"])
        return cells
    raise SiteError(f"the paper has no Table {number}")


def verify_report() -> list[dict[str, Any]]:
    """Every item of ``fourbar verify`` (``fourbar.paper.verify.report()``)."""
    return list(_attr(_module("fourbar.paper.verify", "the verification page"), "report",
                      "the verification page")())


def verify_status(item_id: str) -> str | None:
    """``"verified"``/``"erratum"`` for one item of ``fourbar.paper.verify.report()``."""
    report = _attr(_module("fourbar.paper.verify", "errata marks"), "report", "errata marks")
    for item in report():
        if item.get("id") == item_id:
            return item.get("status")
    return None


def table2_conditions() -> list[tuple[str, str, str, bool | None]]:
    """(label, derived TeX, printed TeX, agrees) for Table II's two conditions."""
    printed = _module("fourbar.paper.printed", "Table II")
    t2 = _attr(printed, "TABLE2", "Table II")
    eqs = _attr(printed, "EQUATIONS", "Table II")
    rows = []
    for i, key in enumerate(sorted(t2), 1):
        eq_id = t2[key]
        derived = re.sub(r"\s*\\tag\{[^}]*\}\s*$", "", equation_latex(eq_id))
        status = verify_status(eq_id)
        agrees = None if status is None else status == "verified"
        rows.append((f"\\text{{Condition {i}}}", derived, eqs[eq_id]["latex"], agrees))
    return rows


@dataclass(frozen=True)
class Figure:
    name: str
    svg: str
    alt: str
    caption: str


def figure(name: str) -> Figure:
    """The figure drawn by the ``fourbar.content.figures`` function that ``name`` names."""
    purpose = f"figure {name!r}"
    functions = _attr(_module("fourbar.content.figures", purpose), "FIGURES", purpose)
    wanted = name.replace("-", "_")
    matches = [f for f in functions
               if f.__name__ == wanted or f.__name__.startswith(wanted + "_")]
    if len(matches) != 1:
        known = ", ".join(f.__name__ for f in functions)
        raise SiteError(f"{purpose} names {len(matches)} figure functions (known: {known})")
    obj = matches[0]()
    svg = obj.svg.decode("utf-8") if isinstance(obj.svg, bytes) else obj.svg
    if not obj.alt or not str(obj.alt).strip():
        raise SiteError(f"{purpose} has no alt text")
    number = getattr(obj, "number", None)
    caption = (f"Fig. {number}. " if number else "") + str(obj.caption)
    return Figure(name, svg, str(obj.alt), caption)


_CLI_SCRIPT = """
import argparse, json, sys
from fourbar.cli import build_parser
parser = build_parser()
out = [["fourbar", parser.format_help()]]
for action in parser._actions:
    if isinstance(action, argparse._SubParsersAction):
        for name, sub in action.choices.items():
            if name in sys.argv[1:] or len(sys.argv) == 1:
                out.append(["fourbar " + name, sub.format_help()])
print(json.dumps(out))
"""


def cli_reference(commands: list[str]) -> list[tuple[str, str]]:
    """(command line, help text) of ``fourbar`` and its subcommands (or only ``commands``).

    Run in a fresh interpreter with a fixed width and no colour, so the text is the same on
    every machine; the parser comes from ``fourbar.cli.build_parser()``.
    """
    env = {
        **os.environ, "COLUMNS": "90", "NO_COLOR": "1", "PYTHON_COLORS": "0", "TERM": "dumb",
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    proc = subprocess.run(
        [sys.executable, "-c", _CLI_SCRIPT, *commands], capture_output=True, text=True, env=env,
        cwd=ROOT, timeout=120, check=False,
    )
    if proc.returncode != 0:
        err = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise SiteError(f"reading the CLI's help (fourbar.cli.build_parser) failed: {err}")
    pairs = [(cmd, text) for cmd, text in json.loads(proc.stdout)]
    missing = set(commands) - {cmd.split(" ", 1)[-1] for cmd, _ in pairs[1:]}
    if missing:
        raise SiteError(f"fourbar has no subcommand {', '.join(sorted(missing))}")
    return pairs if not commands else pairs[1:]


#: theta1 samples per assembly mode in the explorer's data (1° steps over a full turn).
EXPLORER_SAMPLES = 361


def explorer_json(links: tuple[float, float, float, float]) -> str:
    """The explorer's data for a linkage (``fourbar.content.explorer``, ``fourbar-explorer/1``)."""
    purpose = "the linkage explorer"
    mod = _module("fourbar.content.explorer", purpose)
    data, to_json = _attr(mod, "data", purpose), _attr(mod, "to_json", purpose)
    return to_json(data(core("Linkage")(*links), EXPLORER_SAMPLES))


def explorer_pose(links: tuple[float, float, float, float], theta1: float, mode: str) -> str:
    """Check that the pose an explorer opens in exists: ``analyze`` at ``theta1`` in ``mode``.

    Returns the pose's angles as JSON (cacheable text); an input angle outside the range of
    motion is a ``SiteError`` naming the range (as ``fourbar`` states it)."""
    lk = core("Linkage")(*links)
    try:
        st = core("analyze")(lk, theta1, mode=mode)
    except ValueError as exc:
        raise SiteError(f"fourbar:explorer theta1={theta1:g} (mode {mode}): {exc}") from None
    return json.dumps({str(i): float(st.theta[i]) for i in (1, 2, 3, 4)})


@dataclass(frozen=True)
class Exercise:
    """A book exercise in its parts: what every edition shows, the short answers, and the
    worked solution (instructor edition only)."""

    student: str
    answers: list[tuple[str, str]]
    solution: str


def exercise(set_name: str, level: int) -> Exercise:
    """The exercise of problem set ``set_name`` (``fourbar.assign``), split by edition.

    ``fourbar.assign.book.exercise_markdown`` gives the student text (``solutions=False``) and
    the same text followed by the worked solution (``solutions=True``); the short answers come
    from ``fourbar.assign.sets.exercise`` (each question's answer, 4 decimals, and unit).
    """
    purpose = f"exercise {set_name!r}"
    book = _module("fourbar.assign.book", purpose)
    sets = _module("fourbar.assign.sets", purpose)
    fmt = _attr(_module("fourbar.assign.work", purpose), "fmt", purpose)
    markdown = _attr(book, "exercise_markdown", purpose)
    student = markdown(set_name, solutions=False, figure=True, heading_level=level).rstrip("\n")
    full = markdown(set_name, solutions=True, figure=True, heading_level=level).rstrip("\n")
    if not full.startswith(student) or len(full) == len(student):
        raise SiteError(f"{purpose}: the instructor text does not extend the student text")
    ex = _attr(sets, "exercise", purpose)(set_name)
    answers = []
    for q in ex["questions"]:
        unit = q["unit"]
        text = fmt(q["answer"]) + (unit if unit == "°" else f" {unit}" if unit else "")
        answers.append((q["prompt"], text))
    return Exercise(student, answers, full[len(student):].strip("\n"))
