"""One look for every figure: mid-tone colours on a transparent background, readable on the
light and the dark palette of the site, and deterministic SVG output.

Colours. Every mark uses a mid-tone colour whose contrast is at least 3.4:1 against both a
white page and Material's dark "slate" page (about 4:1 for the neutral ink). Neutral ink
(text, axes, links) and muted ink (grids, construction lines) are written into the SVG as
``var(--fourbar-ink, #7c8089)`` and ``var(--fourbar-muted, #8d929a)``: a page that inlines
the SVG can set these custom properties (for example to its text colour) and a page that
shows the file with ``<img>`` gets the mid-tone fallback.

Determinism. SVG text is drawn as paths (``svg.fonttype = "path"``: no dependence on the
reader's fonts, so it renders the same offline everywhere), ``svg.hashsalt`` is fixed per
figure, and no metadata (date, creator, URLs) is written, so the same inputs give the same
bytes, whatever ``SOURCE_DATE_EPOCH`` says.
"""

from __future__ import annotations

import html
import io
import re
from collections.abc import Iterator
from contextlib import contextmanager

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure as MplFigure  # noqa: E402

#: Sentinel colours replaced in the SVG text by CSS custom properties with fallbacks.
INK = "#123401"
MUTED = "#123402"
INK_FALLBACK = "#7c8089"
MUTED_FALLBACK = "#8d929a"

#: Mid-tone series colours (contrast >= 3.4:1 on white and on #1e2029).
BLUE = "#3a7fc7"
ORANGE = "#cc6a1f"
GREEN = "#3a9350"
RED = "#d3455b"
PURPLE = "#9466c9"
TEAL = "#1f8f8f"
GOLD = "#a8861c"

#: One colour per assembly mode, used by every figure.
MODE_COLOURS = {"minus": BLUE, "plus": ORANGE}
#: The links a1 (input), a2 (coupler), a3 (output); the ground a4 is drawn in ink.
LINK_COLOURS = {1: BLUE, 2: GREEN, 3: ORANGE}
#: The four Aronhold-Kennedy lines (keys as in fourbar.kinematics.centres.KENNEDY_LINES).
KENNEDY_COLOURS = {
    "P13-P14-P34": PURPLE,
    "P24-P12-P14": TEAL,
    "P13-P12-P23": GOLD,
    "P24-P23-P34": RED,
}
COLLINEATION_COLOUR = RED

RC = {
    "svg.fonttype": "path",
    "svg.image_inline": True,
    "figure.facecolor": "none",
    "axes.facecolor": "none",
    "savefig.facecolor": "none",
    "savefig.edgecolor": "none",
    "savefig.transparent": True,
    "figure.dpi": 100,
    "font.family": "DejaVu Sans",
    "font.size": 10.0,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10.0,
    "legend.fontsize": 9.0,
    "legend.frameon": False,
    "text.color": INK,
    "axes.edgecolor": INK,
    "axes.labelcolor": INK,
    "xtick.color": INK,
    "ytick.color": INK,
    "grid.color": MUTED,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "axes.grid": False,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.6,
    "lines.solid_capstyle": "round",
    "path.simplify": True,
    "path.simplify_threshold": 0.25,
    "axes.unicode_minus": True,
    "mathtext.fontset": "dejavusans",
}


@contextmanager
def figure_style(name: str) -> Iterator[None]:
    """The figures' rcParams, with a hash salt fixed per figure (distinct ids per figure, so
    several SVGs can be inlined in one page)."""
    with plt.rc_context({**RC, "svg.hashsalt": f"fourbar-{name}", "svg.id": f"fig-{name}"}):
        yield


@contextmanager
def base_style() -> Iterator[None]:
    """The figures' rcParams (for drawing; :func:`svg_text` adds the per-figure salt)."""
    with plt.rc_context(RC):
        yield


def new_figure(width: float, height: float) -> MplFigure:
    """A figure (inches) not registered with pyplot, so nothing leaks between figures."""
    return MplFigure(figsize=(width, height), layout="constrained")


SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


def svg_text(fig: MplFigure, name: str, alt: str) -> str:
    """The figure as a standalone, deterministic SVG document (no DOCTYPE, no metadata),
    with ``role="img"``, an ``aria-label`` and a ``<title>`` holding the alt text."""
    buf = io.StringIO()
    with figure_style(name):
        fig.savefig(buf, format="svg", metadata=SVG_METADATA)
    s = buf.getvalue()
    s = re.sub(r"<!DOCTYPE[^>]*>\s*", "", s, count=1)
    s = _round_coordinates(s)
    s = re.sub(r"\n +", "\n", s)  # no indentation: the file is for browsers, not people
    s = s.replace(INK, f"var(--fourbar-ink, {INK_FALLBACK})")
    s = s.replace(MUTED, f"var(--fourbar-muted, {MUTED_FALLBACK})")
    label = html.escape(alt, quote=True)
    s = s.replace(
        f'id="fig-{name}"',
        f'id="fig-{name}" role="img" aria-label="{label}"',
        1,
    )
    s = re.sub(r"(<svg [^>]*>)", lambda m: m.group(1) + f"\n <title>{label}</title>", s, count=1)
    return s


_COORD_ATTR = re.compile(r'(\s(?:d|x|y|width|height|transform)=")([^"]*)(")')
_DECIMAL = re.compile(r"-?\d+\.\d{3,}")


def _round_coordinates(svg: str) -> str:
    """Coordinates in the drawing attributes (``d``, ``x``, ``y``, ``width``, ``height``,
    ``transform``) rounded to 2 decimals: 0.01 pt is far below a pixel, and matplotlib's 6
    decimals make up about a third of a plot's bytes. Text (the alt text, comments) is left
    alone."""

    def fix(num: re.Match[str]) -> str:
        v = f"{float(num.group(0)):.2f}".rstrip("0").rstrip(".")
        return "0" if v == "-0" else v

    return _COORD_ATTR.sub(lambda m: m.group(1) + _DECIMAL.sub(fix, m.group(2)) + m.group(3),
                           svg)


def inline_svg(svg: str, name: str) -> str:
    """The SVG for inlining in an HTML page: no XML prolog, the default ``*{...}`` style
    scoped to this figure, and every id prefixed so two figures never share one."""
    s = re.sub(r"<\?xml[^>]*\?>\s*", "", svg, count=1)
    prefix = f"{name}-"
    ids = set(re.findall(r'\bid="([^"]+)"', s)) - {f"fig-{name}"}
    for i in sorted(ids, key=len, reverse=True):
        s = s.replace(f'id="{i}"', f'id="{prefix}{i}"')
        s = s.replace(f'"#{i}"', f'"#{prefix}{i}"')
        s = s.replace(f"url(#{i})", f"url(#{prefix}{i})")
    s = s.replace("*{stroke-linejoin", f"#fig-{name} *{{stroke-linejoin", 1)
    return s
