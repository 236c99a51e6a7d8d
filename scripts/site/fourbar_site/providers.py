"""Every call from the site into the ``fourbar`` package, one adapter per kind of content.

This module is the contract between the book and the package. Each adapter imports lazily (a
warm, fully cached build never imports ``fourbar``) and turns a missing module or attribute
into a ``SiteError`` that names what is missing, so the build stops with a clear message.

Contracts (the package side provides these):

``fourbar``                      ``Linkage``, ``solve``, ``analyze``, ``sweep`` (core API)
``fourbar.extrema.extrema``      ``extrema(lk, omega1=...) -> {"modes": [...]}`` (issue 2 JSON)
``fourbar.symbolic.latex(eq_id) -> str``
                                 display TeX of equation ``eq_id`` ("eq18"), ending in its
                                 ``\\tag{18}`` (or none); KeyError for an unknown id
``fourbar.symbolic.table2_conditions() -> list[(label_tex, derived_tex, printed_tex, agrees)]``
``fourbar.paper.printed.TABLES`` ``{1: {"a1": "5", "d_P13P14": "-32.4571", ...}, 2: ..., ...}``
                                 the paper's printed table cells as text (keys: see ``tables``)
``fourbar.content.figures.figure(name) -> obj``  with ``.svg`` (str), ``.alt``, ``.caption``
``fourbar.cli.main(argv) -> int``                  the CLI (``--help`` text for the reference)

``FOURBAR_SITE_STANDIN=1`` fills each missing module or attribute from ``standin``
(hard-coded data) while the package is being written; without it the real package is required. Delete ``standin.py`` once the package is
complete.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

from .errors import SiteError

ROOT = Path(__file__).resolve().parents[3]


def standin_active() -> bool:
    return os.environ.get("FOURBAR_SITE_STANDIN") == "1"


def _module(name: str, purpose: str) -> ModuleType:
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        if standin_active():
            from . import standin

            return standin.module(name)
        raise SiteError(f"{purpose} needs {name}, which does not import: {exc}") from exc


def _attr(module: ModuleType, attr: str, purpose: str) -> Any:
    try:
        return getattr(module, attr)
    except AttributeError:
        if standin_active():
            from . import standin

            return getattr(standin.module(module.__name__), attr)
        raise SiteError(f"{purpose} needs {module.__name__}.{attr}, which does not exist") from None


def core(name: str) -> Any:
    """One name of the core API (``Linkage``, ``solve``, ``analyze``, ``sweep``)."""
    return _attr(_module("fourbar", "the core API"), name, "the core API")


def extrema(lk: Any, omega1: float = 10.0) -> dict[str, Any]:
    fn = _attr(_module("fourbar.extrema", "Tables III/IV"), "extrema", "Tables III/IV")
    return fn(lk, omega1=omega1)


def value_namespace() -> dict[str, Any]:
    """The names an inline ``fourbar:value`` expression may use."""
    names: dict[str, Any] = {n: core(n) for n in ("Linkage", "solve", "analyze", "sweep")}
    names["extrema"] = lambda lk, omega1=10.0: extrema(lk, omega1)
    names.update(abs=abs, min=min, max=max, len=len, round=round)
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


def table2_conditions() -> list[tuple[str, str, str, bool | None]]:
    fn = _attr(_module("fourbar.symbolic", "Table II"), "table2_conditions", "Table II")
    return list(fn())


def printed_table(number: int) -> dict[str, str]:
    purpose = f"Table {number}"
    tables = _attr(_module("fourbar.paper.printed", purpose), "TABLES", purpose)
    try:
        return dict(tables[number])
    except KeyError:
        raise SiteError(f"fourbar.paper.printed.TABLES has no table {number}") from None


@dataclass(frozen=True)
class Figure:
    name: str
    svg: str
    alt: str
    caption: str


def figure(name: str) -> Figure:
    purpose = f"figure {name!r}"
    fn = _attr(_module("fourbar.content.figures", purpose), "figure", purpose)
    obj = fn(name)
    svg, alt, caption = (
        obj if isinstance(obj, tuple) else (obj.svg, obj.alt, obj.caption)
    )
    if isinstance(svg, bytes):
        svg = svg.decode("utf-8")
    if not alt or not str(alt).strip():
        raise SiteError(f"figure {name!r} has no alt text")
    return Figure(name, svg, str(alt), str(caption))


def cli_help(argv: list[str]) -> str:
    """``fourbar ARGV`` output (e.g. ``["--help"]``), run in a fresh interpreter.

    Fixed width and no colour, so the text is the same on every machine.
    """
    if standin_active() and importlib.util.find_spec("fourbar.cli") is None:
        from . import standin

        return standin.cli_help(argv)
    env = {
        **os.environ, "COLUMNS": "90", "NO_COLOR": "1", "PYTHON_COLORS": "0", "TERM": "dumb",
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    code = "import sys; from fourbar.cli import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.run(
        [sys.executable, "-c", code, *argv], capture_output=True, text=True, env=env, cwd=ROOT,
        timeout=120, check=False,
    )
    if proc.returncode != 0 and standin_active():
        from . import standin

        return standin.cli_help(argv)
    if proc.returncode != 0:
        err = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise SiteError(f"`fourbar {' '.join(argv)}` exited {proc.returncode}: {err}")
    return proc.stdout
