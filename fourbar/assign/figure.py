"""A student's own linkage, drawn to scale with matplotlib as an inline SVG.

The figure is built once per process and only its data are changed per student (building a
matplotlib figure costs far more than drawing one). Output is reproducible: a fixed
``svg.hashsalt``, no date in the metadata, text kept as text (``svg.fonttype = none``), and the
XML prologue stripped so the ``<svg>`` element can sit inside Markdown or HTML.
"""

from __future__ import annotations

import html
import io
import math
from collections.abc import Iterator

import matplotlib
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure
from matplotlib.patches import Arc

from fourbar.assign.work import Work, fmt_len
from fourbar.content.style import SVG_METADATA

_RC = {"svg.hashsalt": "fourbar-assign", "svg.fonttype": "none", "font.size": 9.0,
       "font.family": "DejaVu Sans"}

WIDTH_IN = 4.6

LINK_COLOURS = {"a1": "#1f77b4", "a2": "#2ca02c", "a3": "#d62728", "a4": "#555555"}


class _Drawing:
    """The reusable figure: four links, four joints and the theta1 arc. The labels are SVG
    ``<text>`` elements placed with the axes' transform after matplotlib has drawn the rest
    (laying text out through matplotlib costs more than the whole drawing)."""

    def __init__(self) -> None:
        with matplotlib.rc_context(_RC):
            self.fig = Figure(figsize=(WIDTH_IN, 3.2), dpi=72)
            FigureCanvasSVG(self.fig)
            ax = self.ax = self.fig.add_axes((0.02, 0.02, 0.96, 0.96))
            ax.set_aspect("equal")
            ax.axis("off")
            self.links = {
                k: ax.plot([], [], color=c, lw=3 if k != "a4" else 1.5,
                           ls="-" if k != "a4" else "--", solid_capstyle="round")[0]
                for k, c in LINK_COLOURS.items()
            }
            self.joints = ax.plot([], [], "o", ms=6, mfc="white", mec="black", mew=1.2)[0]
            self.ground = ax.plot([], [], "^", ms=11, mfc="#bbbbbb", mec="black", mew=1.0)[0]
            self.arc = Arc((0, 0), 1, 1, theta1=0, theta2=0, color="black", lw=0.8)
            ax.add_patch(self.arc)
        self.height = self.fig.get_figheight() * 72.0

    def _labels(self, w: Work, span: float) -> list[tuple[float, float, str, str, str]]:
        """(x, y, text, colour, anchor) in data coordinates."""
        pts = w.points
        a = dict(zip(("a1", "a2", "a3", "a4"), w.linkage.a, strict=True))
        xs = [p[0] for p in pts.values()]
        ys = [p[1] for p in pts.values()]
        cx, cy = sum(xs) / 4, sum(ys) / 4
        ends = {"a1": ("P14", "P12"), "a2": ("P12", "P23"), "a3": ("P34", "P23"),
                "a4": ("P14", "P34")}
        out = []
        for k, (p, q) in ends.items():
            (x0, y0), (x1, y1) = pts[p], pts[q]
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2
            nx, ny = -(y1 - y0), x1 - x0  # label off the midpoint, outside the quadrilateral
            norm = math.hypot(nx, ny) or 1.0
            nx, ny = nx / norm, ny / norm
            if (mx - cx) * nx + (my - cy) * ny < 0:
                nx, ny = -nx, -ny
            off = 0.07 * span * (1.4 if k == "a4" else 1.0)
            sub = "₁₂₃₄"[int(k[1]) - 1]
            out.append((mx + off * nx, my + off * ny, f"a{sub} = {fmt_len(a[k])}",
                        LINK_COLOURS[k], "middle"))
        names = {"P14": "P₁₄", "P12": "P₁₂", "P23": "P₂₃", "P34": "P₃₄"}
        for n, label in names.items():
            x, y = pts[n]
            if n in ("P14", "P34"):  # ground pivots: below and outward
                dx, dy = (-1.0 if n == "P14" else 1.0) * 0.8, -0.6
            else:
                dx, dy = x - cx, y - cy
            d = math.hypot(dx, dy) or 1.0
            out.append((x + 0.07 * span * dx / d, y + 0.07 * span * dy / d, label, "#000000",
                        "middle"))
        return out

    def svg(self, w: Work, caption_angle: bool = True) -> str:
        pts = w.points
        a4 = w.linkage.a4
        xs = [p[0] for p in pts.values()]
        ys = [p[1] for p in pts.values()]
        span = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
        pad = 0.16 * span
        ends = {"a1": ("P14", "P12"), "a2": ("P12", "P23"), "a3": ("P34", "P23"),
                "a4": ("P14", "P34")}
        for k, (p, q) in ends.items():
            (x0, y0), (x1, y1) = pts[p], pts[q]
            self.links[k].set_data([x0, x1], [y0, y1])
        self.joints.set_data([pts["P12"][0], pts["P23"][0]], [pts["P12"][1], pts["P23"][1]])
        self.ground.set_data([0.0, a4], [0.0, 0.0])
        r = 0.28 * w.linkage.a1
        self.arc.width = self.arc.height = 2 * r
        self.arc.theta1, self.arc.theta2 = 0.0, w.theta1
        self.ax.set_xlim(min(xs) - pad, max(xs) + pad)
        self.ax.set_ylim(min(ys) - pad, max(ys) + pad)
        # the figure's height follows the drawing's aspect (within limits)
        aspect = (max(ys) - min(ys) + 2 * pad) / (max(xs) - min(xs) + 2 * pad)
        height_in = min(max(WIDTH_IN * aspect, 1.4), 4.2)
        self.fig.set_size_inches(WIDTH_IN, height_in)
        self.height = height_in * 72.0
        labels = self._labels(w, span)
        half = math.radians(w.theta1 / 2)
        labels.append((1.2 * r * math.cos(half), 1.2 * r * math.sin(half),
                       f"θ₁ = {fmt_len(w.theta1)}°" if caption_angle else "θ₁", "#000000",
                       "start" if math.cos(half) >= 0 else "end"))
        buf = io.StringIO()
        self.fig.savefig(buf, format="svg", metadata=SVG_METADATA)  # no date, no RDF links
        text = buf.getvalue()
        self.ax.apply_aspect()
        to_pt = self.ax.transData.transform
        items = []
        for x, y, s, colour, anchor in labels:
            px, py = to_pt((x, y))
            items.append(f'<text x="{px:.2f}" y="{self.height - py:.2f}" fill="{colour}" '
                         f'text-anchor="{anchor}" dominant-baseline="central">'
                         f"{html.escape(s)}</text>")
        group = ('<g font-family="DejaVu Sans, Verdana, sans-serif" font-size="9">\n'
                 + "\n".join(items) + "\n</g>\n")
        text = text[text.index("<svg"):].rstrip()
        return text[: -len("</svg>")] + group + "</svg>\n"


_DRAWING: _Drawing | None = None


def linkage_svg(w: Work, caption_angle: bool = True) -> str:
    """The SVG (a ``<svg>`` element, no XML prologue) of the variant's pose, to scale.

    ``caption_angle=False`` labels the input angle only as θ₁ (for a set whose answers do not
    depend on the pose drawn).
    """
    global _DRAWING
    if _DRAWING is None:
        _DRAWING = _Drawing()
    with matplotlib.rc_context(_RC):
        return _DRAWING.svg(w, caption_angle)


def linkage_svgs(works: list[Work], caption_angle: bool = True) -> Iterator[str]:
    """:func:`linkage_svg` for many variants, under one rc context (cheaper)."""
    global _DRAWING
    if _DRAWING is None:
        _DRAWING = _Drawing()
    with matplotlib.rc_context(_RC):
        for w in works:
            yield _DRAWING.svg(w, caption_angle)
