"""One look for every figure: dark ink and deep series colours on an opaque white panel,
readable at the book's column width in both palettes, and deterministic SVG output.

Panel and colours. Every figure carries its own white background (the SVG's figure patch),
so the contrast of its text never depends on the page behind it: the book shows the file
with ``<img>`` on a grey card in the light palette, and in the dark palette either as it is
(a white panel) or through the problem sets' filter ``invert(0.88) hue-rotate(180deg)`` (see
``docs/assets/stylesheets/fourbar.css``). Every colour that text is drawn in has a contrast
of at least 4.5:1 against the panel in both cases (tests/test_svg_readability.py computes it
from the SVG). Muted ink (grids, construction lines) carries no text.

Size. The book's column is about `COLUMN_PX` CSS pixels wide at a 1280 px window; a
figure no wider than `MAX_WIDTH_IN` is shown at its natural size (1 pt = 4/3 px), so
every font of at least `MIN_FONT_PT` renders at 11 px or more.

Determinism. SVG text is drawn as paths (``svg.fonttype = "path"``: no dependence on the
reader's fonts, so it renders the same offline everywhere), ``svg.hashsalt`` is fixed per
figure, and no metadata (date, creator, URLs) is written, so the same inputs give the same
bytes, whatever ``SOURCE_DATE_EPOCH`` says.
"""

from __future__ import annotations

import io
import re
from collections.abc import Iterator
from contextlib import contextmanager

import matplotlib
import numpy as np

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure as MplFigure  # noqa: E402

PANEL = "#ffffff"
"""The panel every figure is drawn on (opaque, so text contrast is the figure's own)."""
# ink 12.7:1 on the panel (8.5:1 inverted); series colours >= 4.79:1 (5.18:1 inverted)
from fourbar.content.palette import (  # noqa: E402 - the one palette, shared with the sheets
    BLUE,
    GOLD,
    GREEN,
    INK,
    MUTED,
    ORANGE,
    PURPLE,
    RED,
    TEAL,
)
from fourbar.content.svg_a11y import label_svg  # noqa: E402 - also used by the sheets

INK_FALLBACK = INK
"""Kept for callers of the old names (the SVG no longer uses CSS custom properties)."""
MUTED_FALLBACK = MUTED

COLUMN_PX = 662.0
"""Width (CSS px) of the book's content column at a 1280 px window, less the figure card's
padding (Material: 61rem grid - two 12.1rem sidebars - 2 x 1.2rem margins, 1rem = 20 px,
minus the card's 0.6rem padding and border); measured in Chromium as the <img> width."""
MAX_WIDTH_IN = COLUMN_PX / 96.0
"""The widest figure (inches) shown unscaled in that column (1 in = 96 px)."""
MIN_FONT_PT = 9.0
"""The smallest font (points) of any figure text: 8.25 pt = 11 px at natural size."""

MODE_COLOURS = {"minus": BLUE, "plus": ORANGE}
"""One colour per assembly mode, used by every figure."""
LINK_COLOURS = {1: BLUE, 2: GREEN, 3: ORANGE}
"""The links a1 (input), a2 (coupler), a3 (output); the ground a4 is drawn in ink."""
KENNEDY_COLOURS = {
    "P13-P14-P34": PURPLE,
    "P24-P12-P14": TEAL,
    "P13-P12-P23": GOLD,
    "P24-P23-P34": RED,
}
"""The four Aronhold-Kennedy lines (keys as in fourbar.kinematics.centres.KENNEDY_LINES)."""
COLLINEATION_COLOUR = RED

RC = {
    "svg.fonttype": "path",
    "svg.image_inline": True,
    "figure.facecolor": PANEL,
    "axes.facecolor": "none",
    "savefig.facecolor": PANEL,
    "savefig.edgecolor": "none",
    "savefig.transparent": False,
    "figure.dpi": 100,
    "font.family": "DejaVu Sans",
    "font.size": 10.0,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10.0,
    "xtick.labelsize": 9.5,
    "ytick.labelsize": 9.5,
    "legend.fontsize": 9.5,
    "legend.frameon": True,
    "legend.framealpha": 1.0,
    "legend.facecolor": PANEL,
    "legend.edgecolor": MUTED,
    "legend.fancybox": False,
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
    """The figures' rcParams (for drawing; `svg_text` adds the per-figure salt)."""
    with plt.rc_context(RC):
        yield


def new_figure(width: float, height: float) -> MplFigure:
    """A figure (inches) not registered with pyplot, so nothing leaks between figures."""
    return MplFigure(figsize=(width, height), layout="constrained")


SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


def svg_text(fig: MplFigure, name: str, alt: str, caption: str = "") -> str:
    """The figure as a standalone, deterministic SVG document (no DOCTYPE, no metadata),
    accessible by itself: ``role="img"``, named by a ``<title>`` holding the alt text
    (``aria-labelledby``) and described by a ``<desc>`` (``aria-describedby``) holding the
    caption, whose numbers the package computed, and `data_summary`'s plotted extremes.
    Every figure saved here gets both, so a new figure inherits them."""
    buf = io.StringIO()
    with figure_style(name):
        fig.savefig(buf, format="svg", metadata=SVG_METADATA)
    s = buf.getvalue()
    s = re.sub(r"<!DOCTYPE[^>]*>\s*", "", s, count=1)
    s = _round_coordinates(s)
    s = re.sub(r"\n +", "\n", s)  # no indentation: the file is for browsers, not people
    return label_svg(s, f"fig-{name}", alt, " ".join(x for x in (caption, data_summary(fig)) if x))


def _num(v: float) -> str:
    """A plotted value to 4 significant digits, Unicode minus (as the captions print)."""
    s = f"{v:.4g}"
    if "e" not in s and "." in s:
        s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s.replace("-", "\u2212")


def data_summary(fig: MplFigure) -> str:
    """What each plot of ``fig`` shows, in numbers: for every labelled curve of every axes
    with visible axes (plots, not drawings), its least and greatest value within the view and
    where it reaches them. Derived from the plotted data, so any new figure gets it."""
    parts = []
    for ax in fig.axes:
        if not ax.axison:
            continue
        xlabel = ax.get_xlabel() or next(
            (a.get_xlabel() for a in ax.get_shared_x_axes().get_siblings(ax) if a.get_xlabel()),
            "x")
        what = ax.get_title() or ax.get_ylabel() or "plot"
        (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
        curves = []
        for line in ax.get_lines():
            label = str(line.get_label())
            x = np.asarray(line.get_xdata(), dtype=float)
            y = np.asarray(line.get_ydata(), dtype=float)
            if label.startswith("_") or x.size < 3 or x.shape != y.shape:
                continue
            ok = np.isfinite(x) & np.isfinite(y) & (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
            if not ok.any():
                continue
            xs, ys = x[ok], y[ok]
            lo, hi = int(np.argmin(ys)), int(np.argmax(ys))
            curves.append(f"{label} from {_num(ys[lo])} at {xlabel} = {_num(xs[lo])} to "
                          f"{_num(ys[hi])} at {xlabel} = {_num(xs[hi])}")
        if curves:
            parts.append(f"{what}: " + "; ".join(curves) + ".")
    return ("Plotted data (within the axes shown): " + " ".join(parts)) if parts else ""


_COORD_ATTR = re.compile(r'(\s(?:d|x|y|width|height)=")([^"]*)(")')
_TRANSLATE = re.compile(r"(translate\()([^)]*)(\))")
_DECIMAL = re.compile(r"-?\d+\.\d{3,}")


def _round_coordinates(svg: str) -> str:
    """Coordinates in the drawing attributes (``d``, ``x``, ``y``, ``width``, ``height`` and
    the ``translate(...)`` of a ``transform``) rounded to 2 decimals: 0.01 pt is far below a
    pixel, and matplotlib's 6 decimals make up about a third of a plot's bytes. Scale factors
    are kept (a text's ``scale(0.095 -0.095)`` is its font size; rounding it to 0.1 would
    redraw 9.5 pt text at 10 pt). Text (the alt text, comments) is left alone."""

    def fix(num: re.Match[str]) -> str:
        v = f"{float(num.group(0)):.2f}".rstrip("0").rstrip(".")
        return "0" if v == "-0" else v

    def nums(m: re.Match[str]) -> str:
        return m.group(1) + _DECIMAL.sub(fix, m.group(2)) + m.group(3)

    svg = _COORD_ATTR.sub(nums, svg)
    return re.sub(r'(\stransform=")([^"]*)(")',
                  lambda m: m.group(1) + _TRANSLATE.sub(nums, m.group(2)) + m.group(3), svg)


def inline_svg(svg: str, name: str) -> str:
    """The SVG for inlining in an HTML page: no XML prolog, the default ``*{...}`` style
    scoped to this figure, and every id prefixed so two figures never share one."""
    s = re.sub(r"<\?xml[^>]*\?>\s*", "", svg, count=1)
    prefix = f"{name}-"
    # the root's id and its title's and desc's (aria-labelledby, aria-describedby) stay
    keep = {f"fig-{name}{x}" for x in ("", "-title", "-desc")}
    ids = set(re.findall(r'\bid="([^"]+)"', s)) - keep
    for i in sorted(ids, key=len, reverse=True):
        s = s.replace(f'id="{i}"', f'id="{prefix}{i}"')
        s = s.replace(f'"#{i}"', f'"#{prefix}{i}"')
        s = s.replace(f"url(#{i})", f"url(#{prefix}{i})")
    s = s.replace("*{stroke-linejoin", f"#fig-{name} *{{stroke-linejoin", 1)
    return s
