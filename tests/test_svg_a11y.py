"""Every drawing the book and the problem sets ship is accessible by itself (issue 16): the SVG
root has ``role="img"``, ``aria-labelledby`` naming its ``<title>`` and ``aria-describedby``
naming a ``<desc>`` that carries the figure's numbers (checked against the paper's printed
values and against the variant's own givens, not against the drawing code's output)."""

from __future__ import annotations

import html
import re
from pathlib import Path

import pytest
from site_fixtures import BuiltSite, cold_site

from fourbar.assign import SETS, exercise
from fourbar.cli import main as fourbar_main
from fourbar.content import figures

ROOT_TAG = re.compile(r"<svg\b[^>]*>")


def _attr(tag: str, name: str) -> str | None:
    m = re.search(rf'\s{name}="([^"]*)"', tag)
    return html.unescape(m.group(1)) if m else None


def _element_text(svg: str, tag: str, ident: str) -> str:
    m = re.search(rf'<{tag} id="{re.escape(ident)}">(.*?)</{tag}>', svg, re.DOTALL)
    assert m, (tag, ident)
    return html.unescape(m.group(1))


def accessible(svg: str) -> tuple[str, str]:
    """(name, description) of an SVG document or inline SVG, after checking the wiring: the
    root is an image named by its own ``<title>`` and described by its own ``<desc>``, the
    two being the root's first children."""
    root = ROOT_TAG.search(svg)
    assert root, svg[:200]
    tag = root.group(0)
    assert _attr(tag, "role") == "img", tag
    assert _attr(tag, "aria-label") is None, tag  # the title is the one name
    name_id, desc_id = _attr(tag, "aria-labelledby"), _attr(tag, "aria-describedby")
    assert name_id and desc_id, tag
    after = svg[root.end():].lstrip()
    assert after.startswith(f'<title id="{name_id}">'), after[:120]
    name, desc = _element_text(svg, "title", name_id), _element_text(svg, "desc", desc_id)
    assert after.index("<desc") < after.index("</title>") + 40  # desc follows the title
    assert len(name) > 20 and len(desc) > 40, (name, desc)
    return name, desc


def _numbers(text: str) -> list[float]:
    return [float(x.replace("\u2212", "-")) for x in re.findall(r"[\u2212-]?\d+(?:\.\d+)?", text)]


@pytest.fixture(scope="module")
def figs() -> dict[str, figures.Figure]:
    return {f.name: f for f in figures.all_figures()}


def test_every_book_figure_is_named_and_described(figs):
    for f in figs.values():
        name, desc = accessible(f.svg)
        assert name == f.alt, f.name
        assert desc.startswith(f.caption), f.name  # the caption's computed numbers
        assert re.search(r"\d", desc), f.name


def test_inline_figures_keep_their_title_and_desc(figs):
    for f in figs.values():
        accessible(f.inline())


def test_fig1_desc_carries_the_link_lengths_and_table_I_pose(figs):
    desc = accessible(figs["fig1-4r-chain"].svg)[1]
    assert "a = (5, 6, 8, 2)" in desc
    assert "θ₁ = 45°" in desc and "θ₄ = 20.5445°" in desc  # Hayes et al. (2021), Table I


def test_plot_desc_carries_the_plotted_extremes(figs):
    """The data summary of the velocity-ratio plot: θ̇₄/θ̇₁ in mode minus spans Table III's
    extremes (min 0.7014 at θ₁ = -154.3136°, max 1.7411 at -11.7026°), to the plot's
    0.5° sampling."""
    desc = accessible(figs["velocity-ratios"].svg)[1]
    summary = desc.split("Plotted data")[1]
    part = summary.split("θ̇₄/θ̇₁:")[1].split("mode plus")[0]
    lo, lo_at, hi, hi_at = _numbers(part)[:4]
    assert lo == pytest.approx(0.7014, abs=2e-4) and lo_at == pytest.approx(-154.3136, abs=0.5)
    assert hi == pytest.approx(1.7411, abs=2e-3) and hi_at == pytest.approx(-11.7026, abs=0.5)


def test_drawings_without_plots_have_no_data_summary(figs):
    assert "Plotted data" not in accessible(figs["fig1-4r-chain"].svg)[1]


@pytest.mark.parametrize("set_name", list(SETS))
def test_book_exercise_sketch_is_named_and_described(set_name):
    from fourbar.assign.book import exercise_markdown

    md = exercise_markdown(set_name)
    svg = md[md.index("<svg"):md.index("</svg>") + 6]
    name, desc = accessible(svg)
    assert "not to be measured" in name
    links = exercise(set_name)["params"]["links"]
    for k, v in zip(("a₁", "a₂", "a₃", "a₄"), links, strict=True):
        assert f"{k} = {v:g}" in desc, (k, v, desc)


def test_every_student_sheet_sketch_is_named_and_described(tmp_path, capsys):
    roster = tmp_path / "r.csv"
    roster.write_text("id,name\ns1,Ann\ns2,Bo\n", encoding="utf-8")
    seed = tmp_path / "k.seed"
    assert fourbar_main(["assignment", "--new-secret", str(seed)]) == 0
    out = tmp_path / "hw"
    assert fourbar_main(["assignment", "--roster", str(roster), "--seed-file", str(seed),
                         "--out", str(out)]) == 0
    capsys.readouterr()
    sheets = sorted((out / "students").rglob("*.html"))
    assert len(sheets) == 2
    for p in sheets:
        text = p.read_text(encoding="utf-8")
        svgs = re.findall(r"<svg\b.*?</svg>", text, re.DOTALL)
        assert svgs, p
        for svg in svgs:
            name, desc = accessible(svg)
            assert re.search(r"a₁ = \d", desc) and "θ₁ =" in desc or "schematic" in desc, desc


# -- the built book: every SVG file and every inline drawing -------------------------------


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.mark.slow
def test_every_shipped_svg_is_named_and_described(built_site):
    site: Path = built_site.path
    files = sorted((site / "figures").glob("*.svg"))
    assert len(files) >= 12
    for p in files:
        accessible(p.read_text(encoding="utf-8"))
    inline = 0
    for page in sorted(site.rglob("*.html")):
        text = page.read_text(encoding="utf-8")
        for m in re.finditer(r"<svg\b[^>]*\bfb-sketch-.*?</svg>", text, re.DOTALL):
            inline += 1
            accessible(m.group(0))
            assert text.count(f'id="{_attr(ROOT_TAG.match(m.group(0)).group(0), "id")}"') == 1
    assert inline >= 4 + 4 + 4  # Lectures 3-6, the assignments page, the course pack
