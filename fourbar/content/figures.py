"""The book's figures, drawn by matplotlib from the package: the paper's eight (Figs. 1-8) and
the course's own (velocity ratios, IO curves, the path of P13, the centrodes).

Every function returns a [`Figure`][fourbar.content.figures.Figure] (deterministic SVG text, alt
text, caption); every number a caption or label shows is computed here by [`fourbar`][fourbar],
never typed.

Examples
--------
>>> fig = fig2_instant_centres()
>>> fig.name, fig.number, fig.svg.startswith("<?xml")
('fig2-instant-centres', 2, True)
"""

from __future__ import annotations

import functools
import html
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fourbar import Linkage, analyze, sweep
from fourbar.algebraic import IO_EQUATIONS, io_residual
from fourbar.content import draw, style
from fourbar.extrema import extrema
from fourbar.kinematics import (
    KENNEDY_LINES,
    MODES,
    follow_circuit,
    icv_homogeneous,
    ratios_from_centres,
)

PAPER_LINKAGE = (5.0, 6.0, 8.0, 2.0)
"""The paper's example linkage (Tables I, III, IV): a1, a2, a3, a4."""
TABLE_I_THETA1 = 45.0
"""Table I's input angle (degrees) and assembly mode."""
TABLE_I_MODE = "minus"
OMEGA1 = 10.0
"""Table IV's constant input rate θ̇₁ (rad/s)."""
SIX_RATIOS = ((4, 1), (3, 2), (1, 2), (4, 2), (3, 1), (4, 3))
"""The six signed ratios the paper lists in Eq. (30), as (i, j) = θ̇ᵢ/θ̇ⱼ."""


@dataclass(frozen=True)
class Figure:
    """A rendered figure.

    Attributes
    ----------
    name : str
        File stem, e.g. ``"fig2-instant-centres"`` (``write_figures`` writes ``name.svg``).
    number : int or None
        The paper's figure number, ``None`` for the course's own figures.
    title : str
        A short title.
    alt : str
        Alt text: what the figure shows, for a reader who cannot see it.
    caption : str
        The caption (plain text with Unicode symbols; numbers from the package).
    svg : str
        The standalone SVG document.
    """

    name: str
    number: int | None
    title: str
    alt: str
    caption: str
    svg: str

    def inline(self) -> str:
        """The SVG ready to paste into HTML (ids prefixed, default style scoped)."""
        return style.inline_svg(self.svg, self.name)

    def html(self, src: str | None = None) -> str:
        """A ``<figure class="fourbar-figure">`` with the image (``<img src=...>`` when ``src``
        is given, else the inline SVG) and a ``<figcaption>``."""
        label = f"Fig. {self.number}. " if self.number else ""
        body = (
            f'<img src="{html.escape(src, quote=True)}" alt="{html.escape(self.alt, quote=True)}"'
            ' loading="lazy">'
            if src
            else self.inline()
        )
        return (
            f'<figure class="fourbar-figure" id="{self.name}">\n{body}\n'
            f"<figcaption>{html.escape(label + self.caption)}</figcaption>\n</figure>"
        )


def _f(x: float, nd: int = 4) -> str:
    """A number as printed in captions: rounded to ``nd`` decimals, trailing zeros dropped
    (45.0000 -> "45", -71.7900 -> "−71.79"), no negative zero, Unicode minus.

    Examples
    --------
    >>> _f(45.0), _f(-71.79), _f(32.457119), _f(-0.00001), _f(1.00003)
    ('45', '−71.79', '32.4571', '0', '1')
    """
    s = f"{x:.{nd}f}"
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s.replace("-", "\u2212")


def _deg(x: float) -> str:
    return _f(x) + "°"


def _t1(c: draw.Config) -> str:
    """theta1 of a configuration in (-180, 180], as Table III prints it."""
    t = c.theta[1] % 360.0
    return _deg(t - 360.0 if t > 180.0 else t)


def _paper() -> Linkage:
    return Linkage(*PAPER_LINKAGE)


def _finish(fig, name: str, number: int | None, title: str, alt: str, caption: str) -> Figure:
    svg = style.svg_text(fig, name, alt, caption)  # caption: the <desc>, with its numbers
    return Figure(name, number, title, alt, caption, svg)


def _auto_view(points, margin: float) -> tuple[tuple[float, float], tuple[float, float]]:
    pts = np.array([p for p in points if p is not None], dtype=float)
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    return (float(lo[0]), float(hi[0])), (float(lo[1]), float(hi[1]))


def _new(width: float, height: float, name: str):
    return style.new_figure(width, height)


def _styled(fn: Callable[[], Figure]) -> Callable[[], Figure]:
    """Run a figure function with the figures' rcParams in force (artists read them when
    they are created)."""

    @functools.wraps(fn)
    def wrapper() -> Figure:
        with style.base_style():
            return fn()

    return wrapper


def _describe_pose(c: draw.Config) -> str:
    t = c.theta
    return (
        f"θ₁ = {_deg(t[1])}, θ₂ = {_deg(t[2])}, θ₃ = {_deg(t[3])}, θ₄ = {_deg(t[4])}"
    )


def _breaks(y: np.ndarray, limit: float) -> np.ndarray:
    """Values beyond the view set to NaN, and a NaN at every jump through a pole, so a curve
    is never joined across an asymptote."""
    y = np.array(y, dtype=float)
    y[~np.isfinite(y)] = np.nan
    jump = np.abs(np.diff(y)) > limit
    y[1:][jump] = np.nan
    y[np.abs(y) > 3 * limit] = np.nan
    return y


# --------------------------------------------------------------------------------------------
# The paper's figures
# --------------------------------------------------------------------------------------------


@_styled
def fig1_chain() -> Figure:
    """Fig. 1: the planar 4R chain, its links a1..a4 and joint angles theta1..theta4 as the
    package defines them (drawn at Table I's configuration)."""
    name = "fig1-4r-chain"
    lk = _paper()
    c = draw.config(lk, TABLE_I_THETA1, TABLE_I_MODE)
    t = c.theta
    fig = _new(6.4, 3.6, name)
    ax = fig.add_subplot()
    draw.equal_view(ax, (-1.6, 12.2), (-1.9, 5.6))
    p12, p23, p34 = (np.array(c.point(k)) for k in ("P12", "P23", "P34"))
    # the x0, y0 axes and the extensions the angles are measured from
    ax.annotate("", (11.9, 0), (-1.2, 0), arrowprops={"arrowstyle": "-|>", "color": style.MUTED,
                                                       "lw": 0.8})
    ax.annotate("", (0, 5.3), (0, -1.2), arrowprops={"arrowstyle": "-|>", "color": style.MUTED,
                                                      "lw": 0.8})
    ax.text(11.9, -0.45, "x₀", ha="right", va="top", color=style.INK)
    ax.text(0.25, 5.3, "y₀", ha="left", va="top", color=style.INK)
    for base, ang in ((p12, t[1]), (p23, t[1] + t[2])):
        e = base + 1.6 * np.array([math.cos(math.radians(ang)), math.sin(math.radians(ang))])
        ax.plot(*zip(base, e, strict=True), color=style.MUTED, lw=0.8, ls=(0, (3, 2)))
    draw.chain(ax, c, ground_size=0.35, labels=True)
    ax.annotate("a₄", (lk.a4 / 2, 0), xytext=(0, -12), textcoords="offset points",
                ha="center", va="center", fontsize=11)
    draw.angle_arc(ax, (0, 0), 0.0, t[1], 1.3, style.BLUE, "θ₁", 1.75)
    draw.angle_arc(ax, tuple(p12), t[1], t[2], 0.75, style.GREEN, "θ₂", 1.15)
    draw.angle_arc(ax, tuple(p23), t[1] + t[2], t[3], 0.75, style.ORANGE, "θ₃", 1.15)
    draw.angle_arc(ax, tuple(p34), 0.0, t[4], 3.2, style.PURPLE, "θ₄", 3.65)
    labels = [ax.annotate(draw.centre_label(nm), c.point(nm), xytext=(6, 6),
                          textcoords="offset points", fontsize=10.5)
              for nm in ("P14", "P12", "P23", "P34")]
    draw.place_labels(ax, labels, radius=7.0)
    alt = (
        "A four-bar linkage drawn to scale: the ground link a4 between fixed pivots P14 at the "
        "origin and P34 on the x0 axis, the input link a1 from P14 to P12, the coupler a2 from "
        "P12 to P23 and the output link a3 from P34 to P23. Counter-clockwise arcs mark theta1 "
        "(a1 from the x0 axis), theta2 (a2 from the extension of a1), theta3 (the direction "
        "from P23 back to P34 from the extension of a2) and theta4 (a3 from the x0 axis)."
    )
    cap = (
        "The planar 4R closed chain and its joint angles, each measured counter-clockwise: θ₁ "
        "and θ₄ from the x₀ axis, θ₂ from the extension of a₁, θ₃ from the extension of a₂ to "
        f"the direction P₂₃→P₃₄. Drawn for a = ({', '.join(f'{x:g}' for x in lk.a)}) at "
        f"Table I's configuration: {_describe_pose(c)}; θ₁ + θ₂ + θ₃ − θ₄ = "
        f"{_deg((t[1] + t[2] + t[3] - t[4]) % 360.0)} (mod 360°)."
    )
    return _finish(fig, name, 1, "The planar 4R chain", alt, cap)


def _kennedy(ax, c: draw.Config, lw: float = 1.0) -> None:
    """The four Aronhold-Kennedy lines, each through its two R-pairs (always finite)."""
    for key, ((a, b, cc), _ratio) in KENNEDY_LINES.items():
        ends = [n for n in (a, b, cc) if n not in ("P13", "P24")]
        label = "–".join(draw.centre_label(n) for n in (a, b, cc))
        draw.line_through(ax, c.hom[ends[0]], c.hom[ends[1]], style.KENNEDY_COLOURS[key],
                          label=label, lw=lw)


def _broken_view(c: draw.Config, name: str, width: float = 6.8):
    """A figure with a broken x axis for a pose whose P13 lies far out on the ground line: a
    wide panel around the linkage and the other centres, a narrow one around P13, both at
    one scale (inches per unit) and one y range. Returns (fig, left axes, right axes)."""
    near = [c.point(n) for n in c.hom if n != "P13"]
    (x0, x1), ylim = _auto_view(near, 1.5)
    x1 += 1.0
    p13 = c.point("P13")
    far = (p13[0] - 2.2, p13[0] + 1.8)
    margin, gap = 0.06, 0.34
    scale = (width - 2 * margin - gap) / ((x1 - x0) + (far[1] - far[0]))
    height = (ylim[1] - ylim[0]) * scale + 2 * margin
    fig = _new(width, height, name)
    fig.set_layout_engine("none")
    wl, wr = (x1 - x0) * scale / width, (far[1] - far[0]) * scale / width
    hh = (ylim[1] - ylim[0]) * scale / height
    axl = fig.add_axes((margin / width, margin / height, wl, hh))
    axr = fig.add_axes((1 - margin / width - wr, margin / height, wr, hh))
    draw.equal_view(axl, (x0, x1), ylim)
    draw.equal_view(axr, far, ylim)
    return fig, axl, axr


def _break_marks(ax, lines: list[tuple[np.ndarray, np.ndarray]], x: float,
                 lean: float = 0.12) -> None:
    """Short slanted strokes where the lines through the given pairs of homogeneous points
    cross x = ``x``, the edge of a panel of a broken x axis."""
    for p, q in lines:
        ln = np.cross(p, q)
        y = -(ln[0] * x + ln[2]) / ln[1]
        for dx in (-0.12, 0.12):
            ax.plot([x + dx - lean, x + dx + lean], [y - 0.3, y + 0.3], color=style.INK,
                    lw=1.0, zorder=6, solid_capstyle="butt", clip_on=False)


@_styled
def fig2_instant_centres() -> Figure:
    """Fig. 2: the six instant centres and the four Aronhold-Kennedy lines at Table I's
    configuration, with the four ratios the generalised theorem 1 reads off them.

    P13 lies far out on the ground line (x = 32.46 against a linkage 11 units wide), so the x
    axis is broken: a wide panel holds the linkage, a narrow one P13, both at one scale."""
    name = "fig2-instant-centres"
    lk = _paper()
    c = draw.config(lk, TABLE_I_THETA1, TABLE_I_MODE)
    th = np.radians([c.theta[i] for i in range(1, 5)])
    kr = ratios_from_centres(lk.a, th)
    fig, axl, axr = _broken_view(c, name)
    x1, far0 = axl.get_xlim()[1], axr.get_xlim()[0]
    p13 = c.point("P13")
    ground, coupler = (c.hom["P14"], c.hom["P34"]), (c.hom["P12"], c.hom["P23"])
    labels = {}
    for ax in (axl, axr):
        _kennedy(ax, c, lw=1.3)
    draw.chain(axl, c, ground_size=0.3, lw=2.6)
    _break_marks(axl, [ground, coupler], x1)
    _break_marks(axr, [ground], far0)  # the coupler line is too close to it here
    labels[axl] = draw.centres(axl, c, names=("P14", "P34", "P24", "P12", "P23"))
    labels[axr] = draw.centres(axr, c, names=("P13",))
    axr.legend(*axl.get_legend_handles_labels(), loc="upper right", fontsize=10,
               handlelength=1.6, borderaxespad=0.1, bbox_to_anchor=(1.0, 1.0))
    for ax, labs in labels.items():
        draw.place_labels(ax, labs)
    lines = "; ".join(
        f"{_ratio_label(*KENNEDY_LINES[k][1])} = {_f(float(kr[KENNEDY_LINES[k][1]]))}"
        for k in KENNEDY_LINES
    )
    alt = (
        "The linkage of Table I with its six instant centres marked and labelled and the four "
        "Aronhold-Kennedy lines drawn through them: the ground line through P13, P14 and P34, "
        "the line of link a1 through P24, P12 and P14, the coupler line through P13, P12 and "
        "P23, and the line of link a3 through P24, P23 and P34. P24, where the lines of a1 and "
        "a3 meet, lies below and left of P14. P13, where the coupler line meets the ground "
        f"line, is far to the right at x = {_f(p13[0], 2)}; the x axis is broken (slanted "
        "marks) between the linkage and a narrow panel showing P13, at the same scale."
    )
    cap = (
        f"The six instant centres and the four Aronhold-Kennedy lines for a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}) at θ₁ = {_deg(c.theta[1])} (mode "
        f"{c.mode}). P₁₃ = ({_f(p13[0])}, {_f(p13[1] + 0.0)}) lies beyond the break in the x "
        f"axis (between x = {_f(x1, 1)} and {_f(far0, 1)}; one scale throughout). The ratios "
        f"of directed distances along the lines give {lines}."
    )
    return _finish(fig, name, 2, "Instant centres and Aronhold-Kennedy lines", alt, cap)


def _ratio_label(i: int, j: int) -> str:
    return f"θ\u0307{draw._sub(i)}/θ\u0307{draw._sub(j)}"


def _collineation(ax, c: draw.Config, colour: str = style.COLLINEATION_COLOUR,
                  label: str | None = "collineation axis P₁₃P₂₄", lw: float = 1.4) -> None:
    draw.line_through(ax, c.hom["P13"], c.hom["P24"], colour, label=label, lw=lw,
                      ls=(0, (6, 2)))


def _coupler_line(ax, c: draw.Config, label: str | None = "coupler line") -> None:
    draw.line_through(ax, c.hom["P12"], c.hom["P23"], style.GREEN, label=label, lw=0.9,
                      ls=(0, (2, 2)))


@_styled
def fig3_collineation_axis() -> Figure:
    """Fig. 3: the collineation axis, the line through the secondary centres P13 and P24."""
    name = "fig3-collineation-axis"
    lk = _paper()
    c = draw.config(lk, TABLE_I_THETA1, TABLE_I_MODE)
    fig, axl, axr = _broken_view(c, name)
    for ax in (axl, axr):
        draw.line_through(ax, c.hom["P14"], c.hom["P34"], style.MUTED, lw=0.8)
        _coupler_line(ax, c)
        _collineation(ax, c, label="collineation axis", lw=1.6)
    draw.chain(axl, c, ground_size=0.3)
    p14, p12, p24 = c.hom["P14"], c.hom["P12"], c.hom["P24"]
    _break_marks(axl, [(p14, c.hom["P34"]), (p12, c.hom["P23"]), (p24, c.hom["P13"])],
                 axl.get_xlim()[1])
    _break_marks(axr, [(p14, c.hom["P34"])], axr.get_xlim()[0])
    labels = {axl: draw.centres(axl, c, names=("P24", "P12", "P23", "P14", "P34")),
              axr: draw.centres(axr, c, names=("P13",))}
    axr.legend(*axl.get_legend_handles_labels(), loc="upper right", fontsize=10,
               handlelength=1.8, borderaxespad=0.1, bbox_to_anchor=(1.0, 1.0))
    for ax, labs in labels.items():
        draw.place_labels(ax, labs)
    u = _unit(c.hom["P12"], c.hom["P23"])
    v = _unit(c.hom["P24"], c.hom["P13"])
    ang = math.degrees(math.acos(min(1.0, abs(float(u @ v)))))
    alt = (
        "The linkage of Table I with the collineation axis drawn as a dashed line through the "
        "secondary instant centres P24 (below left of the origin) and P13 (far right on the "
        "ground line, beyond a break in the x axis marked by slanted strokes); the coupler "
        "line runs from P12 through P23 to P13."
    )
    cap = (
        f"The collineation axis: the line through the secondary centres P₁₃ and P₂₄, here at "
        f"Table I's configuration (θ₁ = {_deg(c.theta[1])}), where it makes "
        f"{_f(ang, 2)}° with the coupler. Freudenstein's theorem 2: θ̇₄/θ̇₁ is extreme where "
        "the two are perpendicular."
    )
    return _finish(fig, name, 3, "The collineation axis", alt, cap)


def _unit(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Unit direction of the line through homogeneous points p, q (either may be at
    infinity)."""
    ln = np.cross(p, q)
    d = np.array([ln[1], -ln[0]], dtype=float)
    return d / np.hypot(*d)


def _table_iii(lk: Linkage, mode: str = "minus") -> dict:
    ex = extrema(lk, omega1=OMEGA1)
    return next(m for m in ex["modes"] if m["mode"] == mode)


def _perpendicular(which: int, number: int, name: str) -> Figure:
    lk = _paper()
    m = _table_iii(lk)
    e = sorted(m["ratio_extrema"], key=lambda r: r["theta1"])[which]
    c = draw.config(lk, e["theta1"], m["mode"])
    fig = _new(5.4, 4.2, name)
    ax = fig.add_subplot()
    xlim, ylim = _auto_view([c.point(n) for n in c.hom], 1.5)
    draw.equal_view(ax, xlim, ylim)
    draw.line_through(ax, c.hom["P14"], c.hom["P34"], style.MUTED, lw=0.8)
    _coupler_line(ax, c)
    _collineation(ax, c)
    draw.chain(ax, c, ground_size=0.3)
    labels = draw.centres(ax, c, names=("P13", "P24", "P12", "P23", "P14", "P34"))
    cl = np.cross(c.hom["P12"], c.hom["P23"])
    al = np.cross(c.hom["P13"], c.hom["P24"])
    x = draw.meet(cl, al)
    u, v = _unit(c.hom["P12"], c.hom["P23"]), _unit(c.hom["P13"], c.hom["P24"])
    if x is not None:
        # point u, v from the meet towards the drawn parts of the two lines
        u = u if (np.array(c.point("P12")) - x) @ u > 0 else -u
        v = v if (np.array(c.point("P24")) - x) @ v > 0 else -v
        draw.right_angle(ax, x, u, v, 0.35)
    ax.legend(loc="best", fontsize=10)
    draw.place_labels(ax, labels)
    dot = abs(float(_unit(c.hom["P12"], c.hom["P23"]) @ _unit(c.hom["P13"], c.hom["P24"])))
    kind = "minimum" if e["kind"] == "min" else "maximum"
    alt = (
        f"The linkage at the {kind} of the velocity ratio θ̇₄/θ̇₁. The coupler line "
        "and the dashed collineation axis through P13 (on the ground line) and P24 cross at a "
        "right angle, marked with a small square."
    )
    cap = (
        f"The collineation axis is perpendicular to the coupler (Freudenstein's theorem 2) at "
        f"θ₁ = {_deg(e['theta1'])} (Table III, mode {m['mode']}): θ̇₄/θ̇₁ = "
        f"{_f(e['ratio'])} is the {kind}, P₁₃ = {_f(e['P13'])}; "
        f"|cos| of the angle between the lines = {dot:.1e}."
    )
    return _finish(fig, name, number, f"Collineation axis perpendicular to the coupler ({kind})",
                   alt, cap)


@_styled
def fig4_perpendicular() -> Figure:
    """Fig. 4: the first extreme ratio of Table III (collineation axis perpendicular to the
    coupler)."""
    return _perpendicular(0, 4, "fig4-perpendicular-first")


@_styled
def fig6_perpendicular() -> Figure:
    """Fig. 6: the second extreme ratio of Table III."""
    return _perpendicular(1, 6, "fig6-perpendicular-second")


def _unit_poses(lk: Linkage, mode: str = "minus") -> dict[str, draw.Config]:
    """The two unit-ratio poses of a mode (coupler parallel to x0), keyed "convex" and
    "crossed" (links a1 and a3 cross)."""
    out = {}
    for u in _table_iii(lk, mode)["unit_ratio"]:
        c = draw.config(lk, u["theta1"], mode)
        out["crossed" if _crossed(c) else "convex"] = c
    return out


def _crossed(c: draw.Config) -> bool:
    """True if the segments a1 (P14-P12) and a3 (P34-P23) cross."""
    p, r = np.array(c.point("P14")), np.array(c.point("P12")) - np.array(c.point("P14"))
    q, s = np.array(c.point("P34")), np.array(c.point("P23")) - np.array(c.point("P34"))
    den = r[0] * s[1] - r[1] * s[0]
    if den == 0:
        return False
    t = ((q - p)[0] * s[1] - (q - p)[1] * s[0]) / den
    w = ((q - p)[0] * r[1] - (q - p)[1] * r[0]) / den
    return 0 < t < 1 and 0 < w < 1


def _infinity_note(ax, c: draw.Config, colour: str) -> None:
    """Arrow and label for P13 at infinity along the (horizontal) coupler line."""
    y = c.point("P12")[1]
    x1 = ax.get_xlim()[1]
    ax.annotate("P₁₃ at ∞", (x1, y), xytext=(-4, 6 if y > 0 else -6),
                textcoords="offset points", ha="right", va="bottom" if y > 0 else "top",
                color=colour, fontsize=10.5)
    ax.annotate("", (x1, y), (x1 - 0.9, y), arrowprops={"arrowstyle": "-|>", "color": colour,
                                                        "lw": 1.0})


@_styled
def fig5_parallel_convex() -> Figure:
    """Fig. 5: coupler and collineation axis parallel to x0, convex quadrangle (ratio 1)."""
    name = "fig5-parallel-convex"
    lk = _paper()
    c = _unit_poses(lk)["convex"]
    fig = _new(6.2, 3.6, name)
    ax = fig.add_subplot()
    xlim, ylim = _auto_view([c.point(n) for n in c.hom], 1.5)
    xlim = (xlim[0], xlim[1] + 2.5)
    draw.equal_view(ax, xlim, ylim)
    draw.line_through(ax, c.hom["P14"], c.hom["P34"], style.MUTED, lw=0.8)
    _coupler_line(ax, c)
    _collineation(ax, c)
    draw.chain(ax, c, ground_size=0.3)
    labels = draw.centres(ax, c, names=("P24", "P12", "P23", "P14", "P34"))
    _infinity_note(ax, c, style.INK)
    ax.legend(loc="best", fontsize=10)
    draw.place_labels(ax, labels)
    r = c.ratios[(4, 1)]
    alt = (
        "The linkage as a convex quadrangle with the coupler horizontal, parallel to the x0 "
        "axis; the dashed collineation axis through P24, below the ground, is horizontal too, "
        "and an arrow notes that P13 has gone to infinity along the x0 axis."
    )
    cap = (
        f"The collineation axis and the coupler are parallel to the x₀ axis; the linkage is a "
        f"convex quadrangle. θ₁ = {_t1(c)}, θ₄ = {_deg(c.theta[4])} (Table III, "
        f"mode {c.mode}); P₁₃ is at infinity and θ̇₄/θ̇₁ = {_f(r)} (the corollary to "
        "theorem 2)."
    )
    return _finish(fig, name, 5, "Coupler parallel to x0, convex quadrangle", alt, cap)


@_styled
def fig7_drag_link_parallel() -> Figure:
    """Fig. 7: the drag-link with the coupler parallel to x0, as a convex and as a crossed
    quadrangle (the two unit-ratio poses of one assembly mode)."""
    name = "fig7-drag-link-parallel"
    lk = _paper()
    poses = _unit_poses(lk)
    colours = {"convex": style.TEAL, "crossed": style.PURPLE}
    fig = _new(6.2, 4.6, name)
    ax = fig.add_subplot()
    pts = [p.point(n) for p in poses.values() for n in p.hom]
    xlim, ylim = _auto_view(pts, 1.4)
    xlim = (xlim[0], xlim[1] + 2.5)
    draw.equal_view(ax, xlim, ylim)
    draw.line_through(ax, poses["convex"].hom["P14"], poses["convex"].hom["P34"], style.MUTED,
                      lw=0.8)
    labels = []
    for key, c in poses.items():
        col = colours[key]
        _collineation(ax, c, colour=col, label=f"collineation axis ({key})", lw=1.1)
        draw.chain(ax, c, colours={1: col, 2: col, 3: col}, lw=2.2,
                   ground_size=0.3 if key == "convex" else None)
        # the fixed pivots are shared by both poses: label them once, with the convex one
        names = ("P24", "P12", "P23") + (("P14", "P34") if key == "convex" else ())
        labels += draw.centres(ax, c, names=names)
        _infinity_note(ax, c, col)
    ax.legend(loc="best", fontsize=10)
    draw.place_labels(ax, labels)
    cv, cr = poses["convex"], poses["crossed"]
    alt = (
        "The drag-link drawn twice with its coupler horizontal: above the ground as a convex "
        "quadrangle and below it as a crossed quadrangle in which links a1 and a3 cross. Each "
        "has a horizontal dashed collineation axis through its P24, and P13 at infinity."
    )
    cap = (
        f"The drag-link a = ({', '.join(f'{x:g}' for x in lk.a)}) with the coupler and the "
        "collineation axis parallel to the x₀ axis, in one assembly mode "
        f"({cv.mode}): the convex quadrangle at θ₁ = {_t1(cv)} and the crossed "
        f"quadrangle (a₁ and a₃ cross) at θ₁ = {_t1(cr)}. In both θ̇₄/θ̇₁ = "
        f"{_f(cv.ratios[(4, 1)])}."
    )
    return _finish(fig, name, 7, "Drag-link: convex and crossed quadrangles", alt, cap)


@_styled
def fig8_output_acceleration() -> Figure:
    """Fig. 8: θ̈₄ against theta1 at constant θ̇₁ = 10 rad/s, both modes, with the
    extremes from [`fourbar.extrema.extrema`][fourbar.extrema.extrema] (Table IV) marked."""
    name = "fig8-output-acceleration"
    lk = _paper()
    t = np.linspace(-180.0, 180.0, 721)
    ex = extrema(lk, omega1=OMEGA1)
    fig = _new(6.4, 3.6, name)
    ax = fig.add_subplot()
    ax.axhline(0.0, color=style.MUTED, lw=0.6)
    notes = []
    marks = []
    for m in ex["modes"]:
        col = style.MODE_COLOURS[m["mode"]]
        sw = sweep(lk, t, mode=m["mode"], omega=OMEGA1)
        ax.plot(t, sw.alpha[:, 3], color=col, label=f"mode {m['mode']}")
        for e in m["alpha4_extrema"]:
            ax.plot(e["theta1"], e["alpha4"], "o", color=col, mfc="none", ms=7, mew=1.4)
            marks.append(ax.annotate(f"{_f(e['alpha4'])}\nat {_f(e['theta1'])}°",
                                     (e["theta1"], e["alpha4"]), xytext=(7, 8),
                                     textcoords="offset points", fontsize=9.5, color=col))
            notes.append(f"{e['kind']} {_f(e['alpha4'])} rad/s² at θ₁ = {_deg(e['theta1'])} "
                         f"(mode {m['mode']}, θ̇₄ = {_f(e['omega4'])} rad/s)")
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 45))
    lo = min(e["alpha4"] for m in ex["modes"] for e in m["alpha4_extrema"])
    hi = max(e["alpha4"] for m in ex["modes"] for e in m["alpha4_extrema"])
    ax.set_ylim(lo * 1.5, hi * 1.5)  # room for the labels of the extremes
    ax.set_xlabel("θ₁ (deg)")
    ax.set_ylabel("θ̈₄ (rad/s²)")
    ax.legend(loc="lower left")
    draw.place_labels(ax, marks, radius=7.0)  # no grid: the labels need clear ground
    alt = (
        "Two smooth curves of the output angular acceleration θ̈₄ against the input angle "
        "theta1 from -180 to 180 degrees, one per assembly mode, each mirror image of the "
        "other; the maximum and minimum of each curve are circled and labelled."
    )
    cap = (
        f"Output angular acceleration θ̈₄ against θ₁ for θ̇₁ = {OMEGA1:g} rad/s, both assembly "
        f"modes of a = ({', '.join(f'{x:g}' for x in lk.a)}). Extremes (roots of θ⃛₄ = 0): "
        + "; ".join(notes) + "."
    )
    return _finish(fig, name, 8, "Output angular acceleration", alt, cap)


# --------------------------------------------------------------------------------------------
# The course's figures
# --------------------------------------------------------------------------------------------


@_styled
def velocity_ratios() -> Figure:
    """The six signed velocity ratios against theta1 for both modes, with the extremes and
    unit-ratio poses of Table III marked on θ̇₄/θ̇₁."""
    name = "velocity-ratios"
    lk = _paper()
    t = np.linspace(-180.0, 180.0, 721)
    sws = {m: sweep(lk, t, mode=m) for m in MODES}
    ex = extrema(lk, omega1=OMEGA1)
    fig = _new(6.8, 6.6, name)
    axs = fig.subplots(3, 2, sharex=True)
    limit = 6.0
    for ax, (i, j) in zip(axs.flat, SIX_RATIOS, strict=True):
        ax.axhline(0.0, color=style.MUTED, lw=0.6)
        for m, sw in sws.items():
            ax.plot(t, _breaks(sw.ratio(i, j), limit), color=style.MODE_COLOURS[m], lw=1.3,
                    label=f"mode {m}")
        ax.set_title(_ratio_label(i, j))
        ax.set_ylim(-limit, limit)
        ax.set_xlim(-180, 180)
        ax.set_xticks(np.arange(-180, 181, 90))
        ax.grid(True)
    ax41 = axs.flat[0]
    ax41.set_ylim(-0.5, 2.5)
    for m in ex["modes"]:
        col = style.MODE_COLOURS[m["mode"]]
        for e in m["ratio_extrema"]:
            ax41.plot(e["theta1"], e["ratio"], "o", color=col, mfc="none", ms=6, mew=1.3)
        for u in m["unit_ratio"]:
            ax41.plot(u["theta1"], 1.0, "s", color=col, mfc="none", ms=5, mew=1.1)
    for ax in axs[-1]:
        ax.set_xlabel("θ₁ (deg)")
    axs.flat[0].legend(loc="upper left")
    mm = next(m for m in ex["modes"] if m["mode"] == "minus")
    rx = "; ".join(f"{e['kind']} {_f(e['ratio'])} at θ₁ = {_deg(e['theta1'])}"
                   for e in mm["ratio_extrema"])
    ux = " and ".join(_deg(u["theta1"]) for u in mm["unit_ratio"])
    alt = (
        "Six small plots of the signed velocity ratios θ̇₄/θ̇₁, θ̇₃/θ̇₂, "
        "θ̇₁/θ̇₂, θ̇₄/θ̇₂, θ̇₃/θ̇₁ and θ̇₄/θ̇₃ against theta1, "
        "one curve per assembly mode. θ̇₄/θ̇₁ stays between about 0.7 and 1.74 with "
        "its extremes circled and the unit-ratio poses marked by squares; the ratios with "
        "θ̇₂ or θ̇₃ in the denominator run off to infinity where that rate vanishes."
    )
    cap = (
        f"The six signed velocity ratios against θ₁ for a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}), both assembly modes. On θ̇₄/θ̇₁ circles mark "
        f"the extremes and squares the unit-ratio poses (Table III); mode minus: {rx}; ratio 1 "
        f"at θ₁ = {ux}. Plots are clipped at ±{limit:g}: a ratio is infinite where its "
        "denominator rate vanishes."
    )
    return _finish(fig, name, None, "The six velocity ratios", alt, cap)


@_styled
def io_curves() -> Figure:
    """The six v_i-v_j input-output equations (Eqs. 5-10) as plane algebraic curves: the zero
    set of [`fourbar.algebraic.io_residual`][fourbar.algebraic.io_residual], with each mode's sweep
    drawn over it."""
    name = "io-curves"
    lk = _paper()
    lim = 5.0
    g = np.linspace(-lim, lim, 301)
    vi, vj = np.meshgrid(g, g, indexing="xy")
    t = np.linspace(-180.0, 180.0, 721)
    sws = {m: sweep(lk, t, mode=m) for m in MODES}
    fig = _new(6.8, 4.9, name)
    axs = fig.subplots(2, 3)
    for ax, ((i, j), (eq, _names)) in zip(axs.flat, sorted(IO_EQUATIONS.items(),
                                                           key=lambda kv: kv[1][0]), strict=True):
        z = io_residual(lk, i, j, vi, vj)
        z = z / np.max(np.abs(z))
        ax.contour(vi, vj, z, levels=[0.0], colors=[style.INK], linewidths=4.0, alpha=0.25)
        for m, sw in sws.items():
            x, y = sw.v[:, i - 1].copy(), sw.v[:, j - 1].copy()
            bad = (np.abs(x) > 2 * lim) | (np.abs(y) > 2 * lim)
            x[bad], y[bad] = np.nan, np.nan
            jump = np.hypot(np.diff(x), np.diff(y)) > lim
            x[1:][jump] = np.nan
            ax.plot(x, y, color=style.MODE_COLOURS[m], lw=1.2, label=f"mode {m}")
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(f"Eq. ({eq}): v{draw._sub(i)}–v{draw._sub(j)}")
        ax.set_xlabel(f"v{draw._sub(i)}", labelpad=1)
        ax.set_ylabel(f"v{draw._sub(j)}", labelpad=1)
        ax.grid(True)
    axs.flat[0].legend(loc="lower right")
    alt = (
        "Six square plots, one per input-output equation (5) to (10), each showing the plane "
        "curve of pairs (v_i, v_j) on which the linkage moves, for v between -5 and 5. A wide "
        "grey band is the zero set of the algebraic equation; the two assembly modes, traced "
        "by the sweep in two colours, lie exactly on it and together make up the whole curve."
    )
    cap = (
        f"The six algebraic input-output curves, Eqs. (5)–(10), for a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}): the grey band is the zero set of the "
        "biquadratic in (vᵢ, vⱼ), the coloured lines the two assembly modes from the "
        "loop-closure sweep. Each equation carries both modes at once; vᵢ = tan(θᵢ/2) leaves "
        f"the window (|v| > {lim:g}) as θᵢ approaches 180°."
    )
    return _finish(fig, name, None, "The input-output curves", alt, cap)


def _p13_x(lk: Linkage, sw) -> np.ndarray:
    """P13's x-coordinate along a sweep; NaN where P13 is at infinity."""
    hom = icv_homogeneous(lk.a, np.radians(sw.theta))["P13"]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(hom[:, 2] == 0.0, np.nan, hom[:, 0] / hom[:, 2])


@_styled
def p13_path() -> Figure:
    """The position of P13 along the x0 axis against theta1, with the finite extremes of
    Table III (Eq. 32) and the unit-ratio poses where P13 runs off to infinity."""
    name = "p13-path"
    lk = _paper()
    t = np.linspace(-180.0, 180.0, 1441)
    ex = extrema(lk, omega1=OMEGA1)
    fig = _new(6.6, 3.8, name)
    ax = fig.add_subplot()
    limit = 25.0
    for m in ex["modes"]:
        col = style.MODE_COLOURS[m["mode"]]
        x = _p13_x(lk, sweep(lk, t, mode=m["mode"]))
        ax.plot(t, _breaks(x, limit), color=col, label=f"mode {m['mode']}")
        for e in m["ratio_extrema"]:
            ax.plot(e["theta1"], e["P13"], "o", color=col, mfc="none", ms=6, mew=1.3)
        for u in m["unit_ratio"]:
            ax.axvline(u["theta1"], color=col, lw=0.8, ls=(0, (3, 3)))
    for y in (0.0, lk.a4):
        ax.axhline(y, color=style.MUTED, lw=0.6)
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 45))
    ax.set_ylim(-limit, limit)
    ax.set_xlabel("θ₁ (deg)")
    ax.set_ylabel("x of P₁₃")
    ax.grid(True)
    ax.legend(loc="lower left")
    mm = next(m for m in ex["modes"] if m["mode"] == "minus")
    rx = " and ".join(f"{_f(e['P13'])} at θ₁ = {_deg(e['theta1'])}" for e in mm["ratio_extrema"])
    alt = (
        "P13's position along the x0 axis against theta1 for both assembly modes: each curve "
        "has two finite turning points, circled, just outside the ground pivots, and runs off "
        "to plus or minus infinity at the two dashed vertical lines where the coupler is "
        "parallel to the ground."
    )
    cap = (
        "The path of P₁₃ along the x₀ axis as θ₁ turns (a = "
        f"{', '.join(f'{x:g}' for x in lk.a)}). Its finite extremes (Eq. 32, circles) are the "
        f"extreme-ratio poses; mode minus: {rx}. At the dashed lines the coupler is parallel to "
        "x₀ and P₁₃ passes through infinity. The thin lines mark the pivots P₁₄ and P₃₄: P₁₃ "
        "never enters the gap between its extremes."
    )
    return _finish(fig, name, None, "The path of P13 along x0", alt, cap)


@_styled
def centrodes() -> Figure:
    """The fixed centrodes (polodes) of P24 and P13 in the ground frame, and the moving
    centrode of P24 in the coupler's frame."""
    name = "centrodes"
    lk = _paper()
    t = np.linspace(-180.0, 180.0, 1441)
    fig = _new(6.8, 3.9, name)
    ax0, ax1 = fig.subplots(1, 2)
    box = 14.0
    escapes = False
    for m in MODES:
        col = style.MODE_COLOURS[m]
        sw = sweep(lk, t, mode=m)
        th = np.radians(sw.theta)
        h = icv_homogeneous(lk.a, th)
        with np.errstate(divide="ignore", invalid="ignore"):
            p24 = h["P24"][:, :2] / h["P24"][:, 2:3]
        x, y = p24[:, 0].copy(), p24[:, 1].copy()
        escapes = escapes or bool(np.any(h["P24"][:, 2] == 0.0) or np.nanmax(np.abs(p24)) > 1e3)
        far = (np.abs(x) > 3 * box) | (np.abs(y) > 3 * box) | ~np.isfinite(x)
        x[far], y[far] = np.nan, np.nan
        jump = np.hypot(np.diff(x), np.diff(y)) > box
        x[1:][jump] = np.nan
        ax0.plot(x, y, color=col, lw=1.3, label=f"P₂₄, mode {m}")
        # moving centrode: P24 in the coupler frame (origin P12, x along a2)
        p12 = np.stack([lk.a1 * np.cos(th[:, 0]), lk.a1 * np.sin(th[:, 0])], -1)
        phi = th[:, 0] + th[:, 1]
        d = p24 - p12
        xm = d[:, 0] * np.cos(phi) + d[:, 1] * np.sin(phi)
        ym = -d[:, 0] * np.sin(phi) + d[:, 1] * np.cos(phi)
        far = (np.abs(xm) > 3 * box) | (np.abs(ym) > 3 * box) | ~np.isfinite(xm)
        xm[far], ym[far] = np.nan, np.nan
        jump = np.hypot(np.diff(xm), np.diff(ym)) > box
        xm[1:][jump] = np.nan
        ax1.plot(xm, ym, color=col, lw=1.3, label=f"mode {m}")
    # P13's fixed centrode: the parts of the x0 axis it visits (outside its finite extremes)
    ex = extrema(lk, omega1=OMEGA1)
    p13 = sorted(e["P13"] for m in ex["modes"] for e in m["ratio_extrema"])
    lo, hi = p13[0], p13[-1]
    for seg in ((-3 * box, lo), (hi, 3 * box)):
        ax0.plot(seg, (0, 0), color=style.PURPLE, lw=4.0, alpha=0.6, solid_capstyle="butt")
    ax0.plot([], [], color=style.PURPLE, lw=4.0, alpha=0.6, label="P₁₃ (on x₀)")
    c = draw.config(lk, TABLE_I_THETA1, TABLE_I_MODE)
    draw.chain(ax0, c, lw=1.4, joint_size=3.5, alpha=0.8)
    ax0.set_xlim(-7.0, 11.0)
    ax0.set_ylim(-6.0, 6.0)
    ax1.set_xlim(-6.0, 9.0)
    ax1.set_ylim(-10.0, 10.0)
    for ax in (ax0, ax1):
        ax.set_aspect("equal", adjustable="box")
        ax.grid(True)
    ax0.set_title("fixed centrodes (ground frame)")
    ax1.set_title("moving centrode of P₂₄ (coupler frame)")
    ax1.plot([0, lk.a2], [0, 0], color=style.GREEN, lw=2.6)
    ax1.plot([0, lk.a2], [0, 0], "o", mfc="none", mec=style.INK, ms=4)
    ax0.legend(loc="lower left")
    ax1.legend(loc="lower left")
    alt = (
        "Left: in the ground frame, the curves traced by the coupler's instant centre P24 in "
        "each assembly mode, and the two rays of the x0 axis, outside a central gap, that P13 "
        "visits; the linkage of Table I is drawn faintly. Right: the same centre P24 seen from "
        "the coupler, whose centre line is drawn along the horizontal axis from the origin."
    )
    cap = (
        "Centrodes (polodes) of a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}). Left, in the ground frame: P₂₄ (the "
        "coupler's instant centre) for both modes and P₁₃, which stays on x₀ outside "
        f"({_f(lo)}, {_f(hi)}). Right: P₂₄ in the coupler's frame (origin P₁₂, x along a₂); "
        "the moving centrode rolls without slipping on the fixed one."
        + (" Curves leave the window where a₁ and a₃ become parallel and P₂₄ goes to "
           "infinity." if escapes else " Here a₁ and a₃ are never parallel, so P₂₄ stays "
           "finite and both centrodes are closed curves.")
    )
    return _finish(fig, name, None, "Centrodes of P13 and P24", alt, cap)


@_styled
def circuit() -> Figure:
    """One circuit of the triple-rocker (7, 13, 8, 16), traced by
    [`fourbar.kinematics.circuits.follow_circuit`][fourbar.kinematics.circuits.follow_circuit]: the
    motion passes the input's dead centres, where the input's assembly mode changes (issue 11, item
    4)."""
    name = "circuit"
    lk = Linkage(7.0, 13.0, 8.0, 16.0)
    path = follow_circuit(lk, 60.0, step=0.5)
    th1 = (path.theta[:, 0] + 180.0) % 360.0 - 180.0  # driver angles in (-180, 180]
    th4 = path.theta[:, 3]
    modes = path.input_mode
    changes = path.mode_changes()
    dc = lk.range_of_motion(1)[0][1]
    fig = _new(6.8, 3.6, name)
    ax, ax2 = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.1, 1.0]})
    for m in MODES:
        x = np.where(np.array(modes) == m, th1, np.nan)
        ax.plot(x, th4, color=style.MODE_COLOURS[m], lw=1.8, label=f"input mode {m}")
    for x in (-dc, dc):
        ax.axvline(x, color=style.MUTED, lw=0.8, ls="--")
    for ch in changes:
        ax.plot([(ch.theta[0] + 180.0) % 360.0 - 180.0], [ch.theta[3]], "o", ms=5,
                color=style.INK)
    ax.set_xlabel("θ₁ (deg)")
    ax.set_ylabel("θ₄ (deg)")
    ax.set_xlim(-180, 180)
    ax.set_title("one circuit in (θ₁, θ₄)")
    ax.grid(True)
    ax.legend(loc="lower left")  # the curve leaves that corner free
    # the pose at the first dead centre, and the poses a little before and after it
    first = changes[0]
    k = first.index
    for idx, alpha in ((max(k - 12, 0), 0.45), (min(k + 13, len(th1) - 1), 0.45)):
        cfg = draw.config(lk, float(th1[idx]), modes[idx])
        draw.chain(ax2, cfg, colours={i: style.MODE_COLOURS[modes[idx]] for i in (1, 2, 3)},
                   alpha=alpha, lw=1.8)
    cfg = draw.config(lk, float((first.theta[0] + 180.0) % 360.0 - 180.0), first.before)
    draw.chain(ax2, cfg)
    pts = np.array([cfg.point(n) for n in ("P14", "P12", "P23", "P34")])
    (x0, x1), (y0, y1) = _auto_view(pts, 3.0)
    draw.equal_view(ax2, (x0, x1), (y0, y1))
    ends = {1: ("P14", "P12"), 2: ("P12", "P23"), 3: ("P34", "P23")}
    labels = [ax2.annotate(f"a{'₁₂₃'[k - 1]}", (np.array(cfg.point(u)) + cfg.point(v)) / 2,
                           xytext=(6, 6), textcoords="offset points", fontsize=10.5,
                           color=style.LINK_COLOURS[k]) for k, (u, v) in ends.items()]
    draw.place_labels(ax2, labels, radius=7.0)
    ax2.set_title("the input's dead centre (θ₃ = 0)")
    ax2.set_axis_off()
    t1c, t4c = _deg((first.theta[0] + 180.0) % 360.0 - 180.0), _deg(first.theta[3])
    alt = (
        "Left: a closed curve of output angle theta4 against input angle theta1 for the "
        "triple-rocker a = (7, 13, 8, 16), drawn in two colours for the input's two assembly "
        "modes; the curve touches the dashed lines theta1 = plus and minus the input's limit, "
        "where the colour changes. Right: the linkage at that dead centre, coupler and output "
        "in one line, with fainter poses just before and after it in the two modes."
    )
    cap = (
        f"One circuit of the triple-rocker a = ({', '.join(f'{x:g}' for x in lk.a)}), traced "
        f"by follow_circuit (the fastest of input and output drives). The input swings between "
        f"θ₁ = ±{_deg(dc)} (dashed), its dead centres; there the output keeps turning and the "
        f"pose passes from one input assembly mode to the other (dots: θ₁ = {t1c}, "
        f"θ₄ = {t4c}). Right: the linkage at that dead centre, with the poses shortly before "
        "and after it in the colours of their modes."
    )
    return _finish(fig, name, None, "A circuit through the input's dead centre", alt, cap)


# --------------------------------------------------------------------------------------------
# Drawings for the learner (issue 15): ratios as signed distances, a cycle of acceleration
# --------------------------------------------------------------------------------------------

_KENNEDY_READING = (
    ("P13-P14-P34", (4, 1), 1.0),
    ("P24-P12-P14", (1, 2), -1.0),
    ("P13-P12-P23", (3, 2), -1.0),
    ("P24-P23-P34", (4, 3), 1.0),
)
"""The four Aronhold-Kennedy lines as theorem 1 reads them: (line key, ratio, sign), the
ratio being sign * d(p, q) / d(p, r) for the line's centres (p, q, r), p the secondary one
(Eqs. 21 and 24-26 with the corrected signs of fourbar.kinematics.centres)."""


def _d(p: str, q: str) -> str:
    """'P13', 'P14' -> 'd(P₁₃P₁₄)'."""
    return f"d({draw.centre_label(p)}{draw.centre_label(q)})"


@_styled
def kennedy_number_lines() -> Figure:
    """Theorem 1 generalised, read off as signed distances: each Aronhold-Kennedy line at
    Table I's pose drawn as a number line with its three centres, the secondary one at 0,
    and the two directed distances whose quotient is the line's velocity ratio."""
    name = "kennedy-number-lines"
    lk = _paper()
    st = analyze(lk, TABLE_I_THETA1, driver=1, mode=TABLE_I_MODE)
    fig = _new(6.6, 6.4, name)
    axs = fig.subplots(4, 1)
    notes, alts = [], []
    for ax, (key, (i, j), sign) in zip(axs, _KENNEDY_READING, strict=True):
        (p, q, r), _ratio = KENNEDY_LINES[key]
        d = st.kennedy[key]
        t = {p: 0.0, q: d[p + q], r: d[p + r]}
        col = style.KENNEDY_COLOURS[key]
        lo, hi = min(t.values()), max(t.values())
        span = hi - lo
        ax.set_xlim(lo - 0.12 * span, hi + 0.12 * span)
        ax.set_ylim(-1.6, 1.25)
        ax.set_axis_off()
        ax.plot([lo - 0.08 * span, hi + 0.08 * span], [0, 0], color=col, lw=1.3)
        names = []
        for n, x in t.items():
            secondary = n == p
            ax.plot(x, 0, "o", ms=6, mec=style.INK, mfc=style.INK if secondary else "none",
                    mew=1.2, zorder=5)
            names.append(ax.annotate(draw.centre_label(n), (x, 0), xytext=(0, 7),
                                     textcoords="offset points", fontsize=10.5))
        for n, y in ((q, -0.55), (r, -1.2)):
            ax.annotate("", (t[n], y), (0.0, y),
                        arrowprops={"arrowstyle": "-|>", "color": style.INK, "lw": 1.0,
                                    "shrinkA": 0, "shrinkB": 0})
            ax.text(t[n], y, f"  {_d(p, n)} = {_f(t[n])}  ", ha="left" if t[n] > 0 else "right",
                    va="center", fontsize=9.5, color=style.INK)
        draw.place_labels(ax, names, radius=6.0, pad=5.0)  # P14 and P34 sit 2 apart
        ratio = sign * t[q] / t[r]
        label = _ratio_label(i, j)
        head = (f"{label} = {'−' if sign < 0 else ''}{_d(p, q)}/{_d(p, r)} = {_f(ratio)}")
        ax.set_title(head, fontsize=10.5, color=col, loc="left", pad=2)
        notes.append(f"{label} = {_f(ratio)} (loop closure: {_f(st.ratios[(i, j)])})")
        alts.append(f"on the line through {p}, {q} and {r}, {q} is at {_f(t[q])} and {r} at "
                    f"{_f(t[r])} from {p}, so {label} = {_f(ratio)}")
    alt = (
        "Four number lines, one per Aronhold-Kennedy line of the linkage of Table I, each with "
        "its three instant centres marked, the secondary centre filled at zero, and arrows for "
        "the two directed distances measured from it: " + "; ".join(alts) + "."
    )
    cap = (
        f"The generalised theorem 1 as arithmetic on signed distances, at Table I's pose "
        f"(a = ({', '.join(f'{x:g}' for x in lk.a)}), θ₁ = {_deg(st.theta[1])}, mode "
        f"{st.mode}). Each Aronhold-Kennedy line is drawn as a number line, directed towards "
        "positive x (positive y if vertical), with its secondary centre at 0; the quotient of "
        "the two distances measured from it, with the sign of Eqs. (24) and (25), is the "
        "line's velocity ratio: " + "; ".join(notes) + "."
    )
    return _finish(fig, name, None, "Velocity ratios as signed distances", alt, cap)


@_styled
def rate_and_acceleration() -> Figure:
    """A cycle of the output at constant input speed: theta4-dot and theta4-ddot against
    theta1 (mode minus), with the extremes of each from
    [`fourbar.extrema.extrema`][fourbar.extrema.extrema] (Table III's ratio extremes times
    theta1-dot, Table IV's acceleration extremes)."""
    name = "rate-and-acceleration"
    lk = _paper()
    m = _table_iii(lk, TABLE_I_MODE)
    t = np.linspace(-180.0, 180.0, 721)
    sw = sweep(lk, t, mode=m["mode"], omega=OMEGA1)
    fig = _new(6.6, 5.4, name)
    top, bot = fig.subplots(2, 1, sharex=True)
    col = style.MODE_COLOURS[m["mode"]]
    top.plot(t, sw.omega[:, 3], color=col)
    bot.plot(t, sw.alpha[:, 3], color=col)
    bot.axhline(0.0, color=style.MUTED, lw=0.6)
    marks = {top: [], bot: []}
    for e in m["ratio_extrema"]:
        w4 = e["ratio"] * OMEGA1
        top.plot(e["theta1"], w4, "o", color=col, mfc="none", ms=7, mew=1.4)
        marks[top].append(top.annotate(f"{e['kind']} {_f(w4)}\nat {_f(e['theta1'])}°",
                                       (e["theta1"], w4), xytext=(7, 7),
                                       textcoords="offset points", fontsize=9.5))
        for ax in (top, bot):
            ax.axvline(e["theta1"], color=style.MUTED, lw=0.8, ls=(0, (3, 3)))
    for e in m["alpha4_extrema"]:
        bot.plot(e["theta1"], e["alpha4"], "s", color=col, mfc="none", ms=6, mew=1.4)
        marks[bot].append(bot.annotate(f"{e['kind']} {_f(e['alpha4'])}\nat {_f(e['theta1'])}°",
                                       (e["theta1"], e["alpha4"]), xytext=(7, 7),
                                       textcoords="offset points", fontsize=9.5))
    w = [e["ratio"] * OMEGA1 for e in m["ratio_extrema"]]
    top.set_ylim(0.0, max(w) * 1.35)
    a = [e["alpha4"] for e in m["alpha4_extrema"]]
    bot.set_ylim(min(a) * 1.6, max(a) * 1.6)
    bot.set_xlim(-180, 180)
    bot.set_xticks(np.arange(-180, 181, 45))
    bot.set_xlabel("θ₁ (deg)")
    top.set_ylabel("θ̇₄ (rad/s)")
    bot.set_ylabel("θ̈₄ (rad/s²)")
    for ax, labs in marks.items():
        draw.place_labels(ax, labs, radius=7.0, inside_axes=True)
    rx = "; ".join(f"{e['kind']} θ̇₄ = {_f(e['ratio'] * OMEGA1)} rad/s at θ₁ = "
                   f"{_deg(e['theta1'])}" for e in m["ratio_extrema"])
    ax_ = "; ".join(f"{e['kind']} θ̈₄ = {_f(e['alpha4'])} rad/s² at θ₁ = {_deg(e['theta1'])}"
                    for e in m["alpha4_extrema"])
    alt = (
        f"Two plots over one turn of the input, theta1 from -180 to 180 degrees, mode "
        f"{m['mode']}. Top: the output rate θ̇₄, always positive, with its extremes circled: "
        f"{rx}. Bottom: the output acceleration θ̈₄ with its extremes marked by squares: "
        f"{ax_}. Dashed vertical lines through the rate's extremes cross the acceleration "
        "curve where it is zero."
    )
    cap = (
        f"One cycle of the output at constant θ̇₁ = {OMEGA1:g} rad/s (a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}), mode {m['mode']}). Top: θ̇₄ = "
        f"(θ̇₄/θ̇₁) θ̇₁, extremes from Table III: {rx}. Bottom: θ̈₄, extremes from Table IV "
        f"(roots of θ⃛₄ = 0): {ax_}. At the dashed lines θ̇₄ is extreme, so θ̈₄ = 0 there: "
        "the output speeds up between the slowest and the fastest pose and slows down after."
    )
    return _finish(fig, name, None, "Output rate and acceleration over a cycle", alt, cap)


# --------------------------------------------------------------------------------------------
# Drawings for Lecture 1 (issue 15): assembly modes, the Grashof classes
# --------------------------------------------------------------------------------------------


@_styled
def two_assembly_modes() -> Figure:
    """The two assembly modes of one linkage at one input angle: the coupler and output
    mirrored in the diagonal P12-P34 (Table I's linkage at theta1 = 45 deg)."""
    name = "two-assembly-modes"
    lk = _paper()
    cs = {m: draw.config(lk, TABLE_I_THETA1, m) for m in MODES}
    fig = _new(6.2, 4.4, name)
    ax = fig.add_subplot()
    pts = [c.point(n) for c in cs.values() for n in ("P14", "P12", "P23", "P34")]
    xlim, ylim = _auto_view(pts, 1.2)
    draw.equal_view(ax, xlim, ylim)
    p12, p34 = cs["minus"].point("P12"), cs["minus"].point("P34")
    ax.plot(*zip(p12, p34, strict=True), color=style.MUTED, lw=1.0, ls=(0, (2, 2)),
            label="diagonal P₁₂P₃₄ (mirror line)")
    labels = []
    for m, c in cs.items():
        col = style.MODE_COLOURS[m]
        draw.chain(ax, c, colours={1: style.INK, 2: col, 3: col}, lw=2.4,
                   ground_size=0.3 if m == "minus" else None)
        ax.plot([], [], color=col, lw=2.4, label=f"mode {m}: θ₄ = {_deg(c.theta[4])}")
        labels.append(ax.annotate(draw.centre_label("P23") + f" ({m})", c.point("P23"),
                                  xytext=(6, 6), textcoords="offset points", fontsize=10.5,
                                  color=col))
    for n in ("P14", "P12", "P34"):
        labels.append(ax.annotate(draw.centre_label(n), cs["minus"].point(n), xytext=(6, 6),
                                  textcoords="offset points", fontsize=10.5))
    ax.legend(loc="lower right")
    draw.place_labels(ax, labels, radius=7.0)
    mi, pl = cs["minus"], cs["plus"]
    alt = (
        f"The linkage a = ({', '.join(f'{x:g}' for x in lk.a)}) at θ₁ = {_deg(mi.theta[1])} "
        "drawn in both assembly modes: the ground and the input link a1 are shared; the "
        "coupler and the output link form two triangles on the diagonal from P12 to P34, "
        f"mirror images of each other, with the output at θ₄ = {_deg(mi.theta[4])} in mode "
        f"minus and θ₄ = {_deg(pl.theta[4])} in mode plus."
    )
    cap = (
        f"The two assembly modes of a = ({', '.join(f'{x:g}' for x in lk.a)}) at θ₁ = "
        f"{_deg(mi.theta[1])}: for one input angle the chain closes twice, with the coupler "
        "and output triangle P₁₂P₂₃P₃₄ mirrored in the diagonal P₁₂P₃₄. Mode minus: "
        f"{_describe_pose(mi)}; mode plus: {_describe_pose(pl)}."
    )
    return _finish(fig, name, None, "The two assembly modes", alt, cap)


GRASHOF_EXAMPLES = (
    (2.0, 5.0, 4.0, 6.0),
    (5.0, 6.0, 8.0, 2.0),
    (4.0, 5.0, 2.0, 6.0),
    (5.0, 2.0, 4.0, 6.0),
    (7.0, 13.0, 8.0, 16.0),
    (2.0, 4.0, 3.0, 5.0),
)
"""One example linkage per Grashof class (a1 input, a2 coupler, a3 output, a4 ground); the
class printed is the package's (Linkage.grashof), the examples are only inputs."""


def _interval_text(iv: tuple[float, float]) -> str:
    return f"{_f(iv[0], 1)}° to {_f(iv[1], 1)}°"


def _range_text(rom: list[tuple[float, float]] | None) -> str:
    if rom is None or rom == [(-180.0, 180.0)]:
        return "full turn"
    return " or ".join(_interval_text(iv) for iv in rom)


def _pose_angle(rom: list[tuple[float, float]] | None) -> float:
    """An input angle well inside the input's range (60 deg if it turns fully)."""
    if rom is None or rom == [(-180.0, 180.0)]:
        return 60.0
    lo, hi = rom[-1]
    return lo + 0.6 * (hi - lo)


def _containing(rom: list[tuple[float, float]] | None, angle: float):
    """The interval of ``rom`` holding ``angle`` (degrees, any turn), None for a full turn."""
    if rom is None:
        return None
    for lo, hi in rom:
        for k in (-360.0, 0.0, 360.0):
            if lo - 1e-9 <= angle + k <= hi + 1e-9:
                return (lo, hi)
    return rom[0]


@_styled
def six_grashof_classes() -> Figure:
    """The six Grashof classes, one example each, drawn at a pose with the ranges of motion
    of the input (theta1 at P14) and the output (theta4 at P34) shaded, from
    [`fourbar.Linkage.range_of_motion`][fourbar.linkage.Linkage.range_of_motion]."""
    from matplotlib.patches import Wedge

    name = "six-grashof-classes"
    fig = _new(6.6, 7.6, name)
    axs = fig.subplots(3, 2)
    notes, alts = [], []
    for ax, a in zip(axs.flat, GRASHOF_EXAMPLES, strict=True):
        lk = Linkage(*a)
        r1, r4 = lk.range_of_motion(1), lk.range_of_motion(4)
        c = draw.config(lk, _pose_angle(r1), "minus")
        size = max(a)
        pts = [c.point(n) for n in ("P14", "P12", "P23", "P34")]
        pts += [(-0.45 * size, -0.45 * size), (lk.a4 + 0.45 * size, 0.45 * size)]
        xlim, ylim = _auto_view(pts, 0.12 * size)
        draw.equal_view(ax, xlim, ylim)
        drawn = []
        for centre, rom, ang, col, rad in (((0.0, 0.0), r1, c.theta[1], style.BLUE, lk.a1),
                                           ((lk.a4, 0.0), r4, c.theta[4], style.ORANGE,
                                            lk.a3)):
            iv = _containing(rom, ang)
            drawn.append(_range_text(None if iv is None else [iv]))
            lo, hi = (0.0, 360.0) if iv is None else iv
            ax.add_patch(Wedge(centre, 0.35 * rad + 0.1 * size, lo, hi, width=0.1 * size,
                               facecolor=col, alpha=0.22, edgecolor="none", zorder=1))
        draw.chain(ax, c, ground_size=0.05 * size, lw=2.2, joint_size=4.0)
        ax.set_title(f"{lk.grashof}, a = ({', '.join(f'{x:g}' for x in a)})\n"
                     f"θ₁: {drawn[0]}; θ₄: {drawn[1]}",
                     fontsize=9.5, pad=2)
        notes.append(f"{lk.grashof} a = ({', '.join(f'{x:g}' for x in a)}): θ₁ "
                     f"{_range_text(r1)}, θ₄ {_range_text(r4)}")
        alts.append(f"{lk.grashof} with lengths {', '.join(f'{x:g}' for x in a)}: input "
                    f"{_range_text(r1)}, output {_range_text(r4)}")
    alt = (
        "Six small drawings of four-bar linkages, one per Grashof class, each at one pose "
        "with a shaded ring sector at the input pivot P14 (blue) and at the output pivot P34 "
        "(orange) showing the range the input and output angles can sweep in the drawn "
        "assembly mode: " + "; ".join(alts) + "."
    )
    cap = (
        "The six Grashof classes (s + l < p + q: the shortest link names the class; s + l > "
        "p + q: triple-rocker; s + l = p + q: change-point), each drawn at one pose in mode "
        "minus with the range of θ₁ shaded at P₁₄ and of θ₄ at P₃₄ (the arc holding the "
        "drawn pose; where there are two, the other belongs to the mirror circuit): "
        + "; ".join(notes) + "."
    )
    return _finish(fig, name, None, "The six Grashof classes", alt, cap)


def _roots_of_ratio(lk: Linkage, i: int, j: int, mode: str) -> list[float]:
    """Input angles (degrees) where theta_i-dot/theta_j-dot = 0 in one mode: sign changes
    of the sweep's ratio, refined by bisection on
    [`fourbar.analyze`][fourbar.kinematics.state.analyze]."""
    t = np.linspace(-180.0, 180.0, 721)
    r = sweep(lk, t, mode=mode).ratio(i, j)
    out = []
    for k in np.flatnonzero(np.sign(r[:-1]) * np.sign(r[1:]) < 0):
        lo, hi = float(t[k]), float(t[k + 1])
        if abs(r[k]) > 10 or abs(r[k + 1]) > 10:
            continue  # a pole, not a root
        f_lo = analyze(lk, lo, mode=mode).ratios[(i, j)]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            f_mid = analyze(lk, mid, mode=mode).ratios[(i, j)]
            if np.sign(f_mid) == np.sign(f_lo):
                lo, f_lo = mid, f_mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi))
    return out


@_styled
def toggle_poses() -> Figure:
    """Toggle and dead-centre poses: a crank-rocker's two toggles (crank and coupler in line,
    the rocker at rest, theta4-dot = 0) and a triple-rocker's input limit (coupler and
    output in line: the package flags a dead centre, the input cannot be driven through)."""
    name = "toggle-poses"
    crank, rocker = Linkage(2.0, 5.0, 4.0, 6.0), Linkage(7.0, 13.0, 8.0, 16.0)
    fig = _new(6.6, 3.6, name)
    ax0, ax1 = fig.subplots(1, 2)
    toggles = [draw.config(crank, t, "minus") for t in _roots_of_ratio(crank, 4, 1, "minus")]
    pts = [c.point(n) for c in toggles for n in ("P14", "P12", "P23", "P34")]
    draw.equal_view(ax0, *_auto_view(pts, 1.0))
    cols = (style.BLUE, style.ORANGE)
    for c, col in zip(toggles, cols, strict=True):
        draw.chain(ax0, c, colours={1: col, 2: col, 3: col}, lw=2.2, ground_size=0.3,
                   joint_size=4.0)
        folded = abs(c.theta[2] % 360.0 - 180.0) < 90.0
        ax0.plot([], [], color=col, lw=2.2,
                 label=f"{'folded' if folded else 'stretched'}, θ₄ = {_f(c.theta[4], 1)}°")
    ax0.legend(loc="lower right", fontsize=9.0)
    ax0.set_title(f"crank-rocker a = ({', '.join(f'{x:g}' for x in crank.a)}):\n"
                  "toggles, θ̇₄ = 0", fontsize=9.5)
    lim = rocker.range_of_motion(1)[0][1]
    dead = analyze(rocker, lim, mode="minus")
    c1 = draw.config(rocker, lim, "minus")
    pts = [c1.point(n) for n in ("P14", "P12", "P23", "P34")]
    draw.equal_view(ax1, *_auto_view(pts, 2.0))
    draw.chain(ax1, c1, ground_size=0.8, lw=2.2, joint_size=4.0)
    ax1.set_title(f"triple-rocker a = ({', '.join(f'{x:g}' for x in rocker.a)}):\n"
                  f"input limit θ₁ = {_f(lim, 2)}°, a₂ and a₃ in line", fontsize=9.5)
    tog = "; ".join(f"θ₁ = {_t1(c)}, θ₂ = {_deg(c.theta[2])}, θ₄ = "
                    f"{_deg(c.theta[4])}" for c in toggles)
    alt = (
        "Left: a crank-rocker drawn twice, at the two input angles where the crank and the "
        f"coupler lie in one line, once stretched out and once folded ({tog}); there the "
        "rocker stops and turns back. Right: a triple-rocker at the limit of its input, "
        f"θ₁ = {_deg(lim)}, with the coupler and the output link in one line "
        f"(θ₃ = {_deg(dead.theta[3])})."
    )
    cap = (
        "Toggle and dead-centre poses. Left: the two toggles of the crank-rocker a = "
        f"({', '.join(f'{x:g}' for x in crank.a)}) (mode minus), where a₁ and a₂ are in line "
        f"(θ₂ = 0° or 180°) and θ̇₄/θ̇₁ = 0: {tog}. The rocker swings between these two θ₄. "
        f"Right: the triple-rocker a = ({', '.join(f'{x:g}' for x in rocker.a)}) at its "
        f"input limit θ₁ = {_deg(lim)} (Linkage.range_of_motion), where a₂ and a₃ are in "
        f"line (θ₃ = {_deg(dead.theta[3])}): the package flags a "
        f"{', '.join(dead.flags) or 'regular pose'}; θ̇₁ must vanish there, so the input "
        "cannot drive the chain through it."
    )
    return _finish(fig, name, None, "Toggle and dead-centre poses", alt, cap)


FIGURES: tuple[Callable[[], Figure], ...] = (
    fig1_chain,
    fig2_instant_centres,
    fig3_collineation_axis,
    fig4_perpendicular,
    fig5_parallel_convex,
    fig6_perpendicular,
    fig7_drag_link_parallel,
    fig8_output_acceleration,
    velocity_ratios,
    io_curves,
    p13_path,
    centrodes,
    circuit,
)
"""Every figure, in book order: (function, name)."""


FIGURES = FIGURES + (
    kennedy_number_lines,
    rate_and_acceleration,
    two_assembly_modes,
    six_grashof_classes,
    toggle_poses,
)
"""The drawings added for the learner (kept apart from the tuple above so that additions to
either merge cleanly)."""


# --------------------------------------------------------------------------------------------
# Beyond the paper (issue 20): Lecture 7's transmission angle
# --------------------------------------------------------------------------------------------

TRANSMISSION_LINKAGES = (((2.0, 4.0, 5.0, 6.0), style.BLUE), (PAPER_LINKAGE, style.ORANGE),
                         ((7.0, 13.0, 8.0, 16.0), style.GREEN))
"""Lecture 7's three linkages: (lengths, colour)."""


@_styled
def transmission_angle() -> Figure:
    """The transmission angle mu over the input's range for a crank-rocker, the paper's
    drag-link and Eq. (23)'s triple-rocker, with the extremes of
    `fourbar.extrema.transmission_extrema` marked (the same in both modes)."""
    from fourbar.extrema import transmission_extrema
    from fourbar.kinematics import pose_extras

    name = "transmission-angle"
    fig = _new(6.8, 3.9, name)
    ax = fig.subplots()
    ax.axhline(90.0, color=style.MUTED, lw=0.8, ls=(0, (4, 3)))
    marks, told = [], []
    for lengths, col in TRANSMISSION_LINKAGES:
        lk = Linkage(*lengths)
        rom = lk.range_of_motion(1) or [(-180.0, 180.0)]
        label = f"a = ({', '.join(f'{x:g}' for x in lengths)}), {lk.grashof}"
        for k, (lo, hi) in enumerate(rom):
            t = np.linspace(lo, hi, 721)
            mu = [pose_extras(lk, float(x)).transmission for x in t]
            ax.plot(t, mu, color=col, lw=1.8, label=label if k == 0 else None)
        found = transmission_extrema(lk)
        for e in found:
            ax.plot(e.theta1, e.transmission, "o", color=col, mfc="none", ms=6.5, mew=1.4)
            if e.at != "dead-centre" or e.theta1 > 0:
                marks.append(ax.annotate(_deg(e.transmission), (e.theta1, e.transmission),
                                         xytext=(6, 6), textcoords="offset points",
                                         fontsize=9.5, color=style.INK))
        told.append(f"{label}: " + ", ".join(
            f"{e.kind} {_deg(e.transmission)} at θ₁ = {_deg(e.theta1)} ({e.at})"
            for e in found))
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 45))
    ax.set_ylim(0, 200)
    ax.set_yticks(np.arange(0, 181, 30))
    ax.set_xlabel("θ₁ (deg)")
    ax.set_ylabel("μ (deg)")
    ax.legend(loc="upper center", ncol=1, fontsize=9.5, framealpha=1.0)
    draw.place_labels(ax, marks, radius=7.0, inside_axes=True)
    alt = (
        "Plot of the transmission angle mu in degrees against the input angle theta1 from -180 "
        "to 180 degrees for three linkages, with a dashed line at 90 degrees. "
        + "; ".join(told) + ". The crank-rocker stays near 90 degrees, the drag-link far from "
        "it, and the triple-rocker's curve reaches 180 degrees at the ends of its range."
    )
    cap = (
        "The transmission angle μ (at P₂₃, between coupler and output link) over the input's "
        "range, the same in both assembly modes. Circles: its extremes, at θ₁ = 0 and 180° "
        "(roots of d(cos μ)/dθ₁ ∝ v₁) and, for the triple-rocker, at the ends of its range, "
        "where μ = 180° (the input's dead centres). " + "; ".join(told) + "."
    )
    return _finish(fig, name, None, "The transmission angle over the motion", alt, cap)


@_styled
def output_jerk() -> Figure:
    """The output jerk over a cycle at constant input rate (the paper's linkage, mode minus,
    Table IV's 10 rad/s), with its extremes from `fourbar.extrema.jerk4_extrema` and
    the zeros at Table IV's acceleration extremes."""
    from fourbar.extrema import jerk4_extrema
    from fourbar.kinematics import pose_extras

    name = "output-jerk"
    lk = _paper()
    mode = TABLE_I_MODE
    t = np.linspace(-180.0, 180.0, 721)
    j = np.array([pose_extras(lk, float(x), 1, mode, OMEGA1).jerk[4] for x in t])
    found = jerk4_extrema(lk, mode, OMEGA1)
    acc = _table_iii(lk, mode)["alpha4_extrema"]
    fig = _new(6.8, 3.8, name)
    ax = fig.subplots()
    col = style.MODE_COLOURS[mode]
    ax.axhline(0.0, color=style.MUTED, lw=0.6)
    for e in acc:
        ax.axvline(e["theta1"], color=style.MUTED, lw=0.8, ls=(0, (3, 3)))
    ax.plot(t, j, color=col, lw=1.8)
    marks = []
    for e in found:
        ax.plot(e.theta1, e.jerk4, "o", color=col, mfc="none", ms=7, mew=1.4)
        marks.append(ax.annotate(f"{e.kind} {_f(e.jerk4, 1)}\nat {_f(e.theta1, 2)}°",
                                 (e.theta1, e.jerk4), xytext=(7, 7), textcoords="offset points",
                                 fontsize=9.5))
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 45))
    lo, hi = min(e.jerk4 for e in found), max(e.jerk4 for e in found)
    ax.set_ylim(lo * 1.35, hi * 2.2)
    ax.set_xlabel("θ₁ (deg)")
    ax.set_ylabel("d³θ₄/dt³ (rad/s³)")  # a triple dot is not in the figure font
    draw.place_labels(ax, marks, radius=7.0, inside_axes=True)
    told = "; ".join(f"{e.kind} {_f(e.jerk4, 1)} rad/s³ at θ₁ = {_deg(e.theta1)}" for e in found)
    zeros = " and ".join(_deg(e["theta1"]) for e in acc)
    alt = (
        f"Plot of the output jerk over one turn of the input, theta1 from -180 to 180 degrees, "
        f"for the paper's linkage in mode {mode} at a constant input rate of {OMEGA1:g} rad/s. "
        f"The curve has a deep negative spike shortly before theta1 = 0 and smaller swings "
        f"elsewhere; its extremes are circled: {told}. Dashed vertical lines at {zeros} mark "
        "where the curve crosses zero, the extremes of the output acceleration."
    )
    cap = (
        f"The output jerk θ⃛₄ over a cycle at constant θ̇₁ = {OMEGA1:g} rad/s (a = "
        f"({', '.join(f'{x:g}' for x in lk.a)}), mode {mode}). Circles: its extremes, roots of "
        f"the fourth derivative of θ₄ (jerk4_extrema): {told}. Dashed: θ⃛₄ = 0 at "
        f"θ₁ = {zeros}, Table IV's extremes of θ̈₄."
    )
    return _finish(fig, name, None, "The output jerk over a cycle", alt, cap)


@_styled
def coupler_curves() -> Figure:
    """One coupler curve per Grashof class (Lecture 8's points), traced by sweeping both
    assembly modes, with the real singular points of the implicit sextic
    (`fourbar.coupler_curve.coupler_curve`) marked: crunodes by crosses, acnodes by
    open squares."""
    from fourbar.content.book.lecture08 import CLASS_CURVES, MIDPOINT
    from fourbar.coupler_curve import coupler_curve
    from fourbar.kinematics import coupler_curve_points

    name = "coupler-curves"
    cases = [*CLASS_CURVES.items(), ("crank-rocker, coupler midpoint", MIDPOINT)]
    fig = _new(6.8, 5.6, name)
    axs = fig.subplots(2, 3)
    told = []
    for ax, (cls, (lengths, (u, v))) in zip(axs.flat, cases, strict=True):
        lk = Linkage(*lengths)
        rom = lk.range_of_motion(1) or [(-180.0, 180.0)]
        pts = []
        for m in MODES:
            for lo, hi in rom:
                t = np.linspace(lo, hi, 1441)
                sw = sweep(lk, t, mode=m)
                x, y = coupler_curve_points(lk.a, np.radians(sw.theta), u, v)
                ax.plot(x, y, color=style.MODE_COLOURS[m], lw=1.3)
                pts += list(zip(x, y, strict=True))
        cc = coupler_curve(lk, u, v)
        for p in cc.singular:
            if p.kind == "crunode":
                ax.plot(p.x, p.y, "x", color=style.INK, ms=7, mew=1.6)
            else:
                ax.plot(p.x, p.y, "s", color=style.INK, mfc="none", ms=6, mew=1.3)
            pts.append((p.x, p.y))
        ax.plot([0.0, lk.a4], [0.0, 0.0], "^", color=style.MUTED, ms=6)
        pts += [(0.0, 0.0), (lk.a4, 0.0)]
        arr = np.array(pts)
        (x0, x1), (y0, y1) = _auto_view(arr, 0.08 * float(np.ptp(arr[:, 0]) + np.ptp(arr[:, 1])))
        draw.equal_view(ax, (x0, x1), (y0, y1))
        ax.set_xticks([])
        ax.set_yticks([])
        short = cls.split(",")[0] + (" midpoint" if "," in cls else "")
        ax.set_title(f"{short}\n({_f(u)}, {_f(v)})", fontsize=10)
        kinds = {k: sum(p.kind == k for p in cc.singular) for k in ("crunode", "acnode", "cusp")}
        told.append(f"{cls}, a = ({', '.join(f'{x:g}' for x in lengths)}), (u, v) = "
                    f"({u:g}, {v:g}): {kinds['crunode']} crunode(s), {kinds['acnode']} "
                    f"acnode(s), {cc.complex_singular} complex double point(s)")
    alt = (
        "Six small plots of coupler curves, one per Grashof class and a sixth for the midpoint "
        "of a crank-rocker's coupler, each traced in two colours for the two assembly modes, "
        "with the ground pivots as grey triangles, crunodes (self-crossings) as crosses and "
        "acnodes (isolated real points) as open squares. " + "; ".join(told) + "."
    )
    cap = (
        "Coupler curves of one point per Grashof class (the title gives the point (u, v) in "
        "the coupler's frame), mode minus in blue and mode plus in orange, ground pivots as "
        "triangles. The real singular points of each implicit sextic F(x, y) = 0, found exactly: "
        "crosses are crunodes, where the curve crosses itself (two poses put the point there), "
        "squares acnodes, real points of F = 0 the linkage never reaches. "
        + "; ".join(told) + "."
    )
    return _finish(fig, name, None, "Coupler curves and their double points", alt, cap)


FIGURES = FIGURES + (transmission_angle, output_jerk, coupler_curves)


def all_figures() -> list[Figure]:
    """Render every figure (the paper's eight first, then the course's)."""
    return [f() for f in FIGURES]


def write_figures(outdir: str | Path) -> list[Path]:
    """Write ``name.svg`` for every figure into ``outdir`` (created if needed); files whose
    bytes would not change are left untouched (so a watcher does not loop). Returns the
    paths."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for fig in all_figures():
        p = out / f"{fig.name}.svg"
        data = fig.svg.encode("utf-8")
        if not p.exists() or p.read_bytes() != data:
            tmp = p.with_suffix(".svg.tmp")
            tmp.write_bytes(data)
            tmp.replace(p)
        paths.append(p)
    return paths
