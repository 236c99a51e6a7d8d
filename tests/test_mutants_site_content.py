"""Issue 22: mutation-killing tests for the site's content providers (``providers``, ``tables``,
``text`` of ``scripts/site/fourbar_site``).

Numbers come from an independent route: the extremes of thetaddot4 are checked by central
finite differences of theta4 from the loop-closure oracle ``fourbar.paper.geometry.pose`` and
against the paper's printed thetadot4 of Table IV (right as printed); a caption against the
paper's printed caption. Error messages are checked by removing the module or attribute they
name; the CLI reference by a stand-in ``fourbar.cli`` whose subcommand name has a space.
"""

from __future__ import annotations

import importlib
import math
import sys
import textwrap

import pytest
from site_fixtures import SiteError, providers

# importing site_fixtures put the site layer on the path
tables = importlib.import_module("fourbar_site.tables")

# --- providers.extrema -----------------------------------------------------------------------


def _theta4(theta1_deg: float) -> float:
    from fourbar.paper import geometry

    return float(geometry.pose((5, 6, 8, 2), theta1_deg, "minus").theta[3])


def test_extrema_default_rate_is_ten_rad_per_s():
    """Called without omega1, the extremes are those at thetadot1 = 10 rad/s (the paper's Table
    IV): thetadot4 = 10 dtheta4/dtheta1 and thetaddot4 = 100 d2theta4/dtheta1^2 at each extreme,
    by central differences of the loop-closure oracle's theta4, and thetadot4 as Table IV prints."""
    from fourbar import Linkage

    ext = providers.extrema(Linkage(5.0, 6.0, 8.0, 2.0)).to_dict()
    assert ext["omega1"] == 10.0
    minus = next(m for m in ext["modes"] if m["mode"] == "minus")
    h = 1e-3  # degrees
    hr = math.radians(h)
    got = sorted(minus["alpha4_extrema"], key=lambda e: e["theta1"])
    assert len(got) == 2
    for e in got:
        t1 = e["theta1"]
        lo, mid, hi = _theta4(t1 - h), _theta4(t1), _theta4(t1 + h)
        assert e["omega4"] == pytest.approx(10.0 * (hi - lo) / (2 * hr), rel=1e-7)
        assert e["alpha4"] == pytest.approx(100.0 * (hi - 2 * mid + lo) / hr ** 2, rel=1e-4)
    # Table IV prints thetadot4 14.3701 at theta1 -39.4289 and 14.7804 at 12.3685
    assert [round(e["theta1"], 4) for e in got] == [-39.4289, 12.3685]
    assert [round(e["omega4"], 4) for e in got] == [14.3701, 14.7804]


def test_a_missing_extrema_module_names_the_tables_that_need_it(monkeypatch):
    """fourbar.extrema that does not import: the error names Tables III/IV as printed."""
    from fourbar import Linkage

    monkeypatch.setitem(sys.modules, "fourbar.extrema", None)
    with pytest.raises(SiteError, match=r"^Tables III/IV needs fourbar\.extrema, which does not "
                                        r"import: "):
        providers.extrema(Linkage(5.0, 6.0, 8.0, 2.0), omega1=10.0)


# --- providers.exercise, providers.figure: what a missing attribute is needed for --------------


def test_a_missing_exercise_function_names_the_exercise(monkeypatch):
    """fourbar.assign.sets without ``exercise``: the error names the exercise that needs it."""
    from fourbar.assign import book, sets

    monkeypatch.setattr(book, "exercise_markdown", lambda name, solutions, figure, heading_level:
                        "## Exercise\n\nQ?\n" + ("\nThe solution.\n" if solutions else ""))
    monkeypatch.delattr(sets, "exercise")
    with pytest.raises(SiteError, match=r"^exercise 'velocity' needs fourbar\.assign\.sets\."
                                        r"exercise, which does not exist$"):
        providers.exercise("velocity", 2)


def test_a_missing_figure_list_names_the_figure(monkeypatch):
    """fourbar.content.figures without ``FIGURES``: the error names the figure that needs it."""
    from fourbar.content import figures

    monkeypatch.delattr(figures, "FIGURES")
    with pytest.raises(SiteError, match=r"^figure 'fig2' needs fourbar\.content\.figures\."
                                        r"FIGURES, which does not exist$"):
        providers.figure("fig2")


# --- providers.cli_reference -----------------------------------------------------------------


def test_a_subcommand_is_everything_after_fourbar(tmp_path, monkeypatch):
    """A stand-in CLI with a subcommand named "show all": asked for it, the reference gives its
    help (the name is all the words after "fourbar", not only the last one)."""
    pkg = tmp_path / "fourbar"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("", encoding="utf-8")
    (pkg / "cli.py").write_text(textwrap.dedent("""\
        import argparse

        def build_parser():
            parser = argparse.ArgumentParser(prog="fourbar")
            sub = parser.add_subparsers(dest="command")
            sub.add_parser("show all", description="Show every linkage.")
            sub.add_parser("all", description="Another one.")
            return parser
        """), encoding="utf-8")
    monkeypatch.setattr(providers, "ROOT", tmp_path)
    pairs = providers.cli_reference(["show all"])
    assert [cmd for cmd, _ in pairs] == ["fourbar show all"]
    assert "Show every linkage." in pairs[0][1]


# --- tables.table_1 --------------------------------------------------------------------------

#: Table I's caption as the paper prints it (Hayes et al. 2021).
PAPER_TABLE_1 = "TABLE I CONFIGURATION PARAMETERS FOR A CLOSED 4R chain."


def test_table_1_caption_is_the_papers_in_sentence_case():
    """Table I's caption is the paper's without "TABLE I" (the site numbers the table), as a
    sentence: capital first letter, final period, and "of" where the paper prints "for"."""
    t = tables.table_1()
    assert t.number == 1
    assert t.caption[0].isupper() and t.caption.endswith(".")
    paper = PAPER_TABLE_1.split(" ", 2)[2].lower()
    assert t.caption.lower().replace(" of ", " for ") == paper
