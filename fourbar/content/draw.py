"""Drawing primitives shared by the figures: a configuration of the chain, its instant centres,
lines through homogeneous points clipped to the view, angle arcs and right-angle marks.

Geometry comes from the package ([`fourbar.analyze`][fourbar.kinematics.state.analyze] and
[`fourbar.kinematics.centres.icv_homogeneous`][fourbar.kinematics.centres.icv_homogeneous]); this
module only draws it.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Arc, FancyArrowPatch
from matplotlib.text import Annotation

from fourbar import Linkage, State, analyze
from fourbar.content import style
from fourbar.kinematics import ICV_NAMES

Config = State
"""One configuration, in the numbers the figures need: the package's one record of a pose,
[`State`][fourbar.kinematics.state.State] (``theta``, ``ratios``, the homogeneous centres
``hom``, ``point``)."""


def config(linkage: Linkage, theta1: float, mode: str = "minus") -> Config:
    """The configuration at input angle theta1 (degrees) in the given assembly mode."""
    return analyze(linkage, theta1, driver=1, mode=mode)


def equal_view(ax: Axes, xlim: tuple[float, float], ylim: tuple[float, float]) -> None:
    """Fix the limits with equal scales and no axes frame (a drawing, not a plot)."""
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal", adjustable="box")
    ax.set_axis_off()


def clip_line(
    line: np.ndarray, xlim: tuple[float, float], ylim: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray] | None:
    """End points of the homogeneous line ``l0 x + l1 y + l2 = 0`` inside the box, or None."""
    l0, l1, l2 = (float(v) for v in line)
    pts = []
    if abs(l1) > 1e-15:
        for x in xlim:
            y = -(l0 * x + l2) / l1
            if ylim[0] - 1e-9 <= y <= ylim[1] + 1e-9:
                pts.append((x, y))
    if abs(l0) > 1e-15:
        for y in ylim:
            x = -(l1 * y + l2) / l0
            if xlim[0] - 1e-9 <= x <= xlim[1] + 1e-9:
                pts.append((x, y))
    if len(pts) < 2:
        return None
    pts.sort()
    return np.array(pts[0]), np.array(pts[-1])


def line_through(
    ax: Axes, p: np.ndarray, q: np.ndarray, colour: str, label: str | None = None, **kw
) -> None:
    """Draw the whole line through homogeneous points p and q (either may be at infinity)
    across the axes' current view."""
    seg = clip_line(np.cross(p, q), ax.get_xlim(), ax.get_ylim())
    if seg is None:
        return
    (x0, y0), (x1, y1) = seg
    kw.setdefault("lw", 1.0)
    ax.plot([x0, x1], [y0, y1], color=colour, label=label, zorder=1, **kw)


def ground(ax: Axes, x: float, size: float) -> None:
    """A ground symbol (a short hatched base) under a fixed pivot at (x, 0)."""
    w = size
    ax.plot([x - w, x + w], [-0.55 * w, -0.55 * w], color=style.INK, lw=1.0, zorder=2)
    for k in range(5):
        x0 = x - w + k * (2 * w / 4)
        ax.plot([x0, x0 - 0.35 * w], [-0.55 * w, -0.95 * w], color=style.INK, lw=0.7, zorder=2)
    ax.plot([x - 0.5 * w, x, x + 0.5 * w], [-0.55 * w, 0.0, -0.55 * w], color=style.INK,
            lw=1.0, zorder=2)


def chain(
    ax: Axes,
    c: Config,
    colours: dict[int, str] | None = None,
    joint_size: float = 5.0,
    ground_size: float | None = None,
    lw: float = 2.6,
    alpha: float = 1.0,
    labels: bool = False,
) -> None:
    """Draw the four links (ground dashed in ink) and the four R-pairs."""
    colours = colours or style.LINK_COLOURS
    p14, p12, p23, p34 = (np.array(c.point(k)) for k in ("P14", "P12", "P23", "P34"))
    ax.plot(*zip(p14, p34, strict=True), color=style.INK, lw=1.2, ls=(0, (4, 3)), zorder=2,
            alpha=alpha)
    for link, (u, v) in {1: (p14, p12), 2: (p12, p23), 3: (p34, p23)}.items():
        ax.plot(*zip(u, v, strict=True), color=colours[link], lw=lw, zorder=3, alpha=alpha,
                solid_capstyle="round")
        if labels:
            mid = (u + v) / 2
            d = v - u
            n = np.array([-d[1], d[0]]) / np.hypot(*d)
            ax.annotate(f"a{_sub(link)}", mid, xytext=(9 * n[0], 9 * n[1]),
                        textcoords="offset points", ha="center", va="center",
                        color=colours[link], fontsize=11)
    xs = [p[0] for p in (p14, p12, p23, p34)]
    ys = [p[1] for p in (p14, p12, p23, p34)]
    ax.plot(xs, ys, ls="none", marker="o", ms=joint_size, mfc="none", mec=style.INK, mew=1.2,
            zorder=4, alpha=alpha)
    if ground_size:
        for x in (0.0, c.linkage.a4):
            ground(ax, x, ground_size)


def _sub(k: int | str) -> str:
    return str(k).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def centre_label(name: str) -> str:
    """'P13' -> 'P₁₃'."""
    return "P" + _sub(name[1:])


LABEL_SIZE = 11.5
"""Label size (points) of the instant centres: about 14 px at the page's width."""


def centres(
    ax: Axes,
    c: Config,
    names: tuple[str, ...] = ICV_NAMES,
    offsets: dict[str, tuple[float, float]] | None = None,
    size: float = 6.0,
    fontsize: float = LABEL_SIZE,
) -> list[Annotation]:
    """Mark and label the instant centres (filled: secondary P13, P24; open: the R-pairs).

    Labels get ``offsets[name]`` (points) if given, else a provisional place; pass the
    returned labels to `place_labels` once everything else is drawn."""
    offsets = offsets or {}
    labels = []
    for name in names:
        p = c.point(name)
        if p is None:
            continue
        secondary = name in ("P13", "P24")
        ax.plot(*p, ls="none", marker="o", ms=size, mec=style.INK,
                mfc=style.INK if secondary else "none", mew=1.2, zorder=5)
        dx, dy = offsets.get(name, (6, 6))
        labels.append(ax.annotate(centre_label(name), p, xytext=(dx, dy),
                                  textcoords="offset points", fontsize=fontsize,
                                  ha="left" if dx >= 0 else "right",
                                  va="bottom" if dy >= 0 else "top", zorder=6,
                                  annotation_clip=False))
    return labels


def _candidates(radius: float) -> list[tuple[float, float, str, str, float]]:
    """Label offsets (points) around an anchor, with their alignment and a small preference
    cost: the eight compass directions and four shallow ones (20 degrees off the horizontal,
    for a label between a horizontal line and a steep one) at one to four radii."""
    out = []
    for k, ring in enumerate((radius, 2.0 * radius, 3.0 * radius, 4.0 * radius)):
        for j, deg in enumerate((45, 135, 315, 225, 0, 180, 90, 270, 20, 160, 340, 200)):
            ca, sa = math.cos(math.radians(deg)), math.sin(math.radians(deg))
            ha = "left" if ca > 0.3 else "right" if ca < -0.3 else "center"
            va = "bottom" if sa > 0.3 else "top" if sa < -0.3 else "center"
            out.append((ring * ca, ring * sa, ha, va, 0.5 * j + 12.0 * k))
    return out


def _seg_in_box(p: np.ndarray, q: np.ndarray, box: tuple[float, float, float, float]) -> float:
    """Length of the segment pq inside the box (x0, y0, x1, y1) (Liang-Barsky clipping)."""
    x0, y0, x1, y1 = box
    d = q - p
    t0, t1 = 0.0, 1.0
    for pk, qk in ((-d[0], p[0] - x0), (d[0], x1 - p[0]), (-d[1], p[1] - y0),
                   (d[1], y1 - p[1])):
        if pk == 0.0:
            if qk < 0.0:
                return 0.0
            continue
        t = qk / pk
        if pk < 0.0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return 0.0
    return float((t1 - t0) * np.hypot(*d))


def _segs_in_box(p: np.ndarray, d: np.ndarray, length: np.ndarray,
                 box: tuple[float, float, float, float]) -> np.ndarray:
    """`_seg_in_box` for many segments at once (starts ``p``, directions ``d``, shape (n, 2),
    and their lengths): the same clipping arithmetic, element by element, so the same values.
    A segment is dropped when a parallel edge leaves it outside or its entry passes its exit
    (the entry only grows and the exit only shrinks, so testing once at the end is the same
    as testing after each edge)."""
    x0, y0, x1, y1 = box
    n = p.shape[0]
    t0, t1 = np.zeros(n), np.ones(n)
    out = np.zeros(n, dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for pk, qk in ((-d[:, 0], p[:, 0] - x0), (d[:, 0], x1 - p[:, 0]),
                       (-d[:, 1], p[:, 1] - y0), (d[:, 1], y1 - p[:, 1])):
            out |= (pk == 0.0) & (qk < 0.0)
            t = qk / pk
            t0 = np.where(pk < 0.0, np.maximum(t0, t), t0)
            t1 = np.where(pk > 0.0, np.minimum(t1, t), t1)
    out |= t0 > t1
    return np.where(out, 0.0, (t1 - t0) * length)


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def place_labels(ax: Axes, labels: list[Annotation], radius: float = 6.0,
                 pad: float = 2.0, inside_axes: bool = False) -> None:
    """Move each label to the place around its anchor that least covers the lines and
    markers drawn in ``ax``, its other text, the legend and the labels already placed (a greedy
    search over 48 candidate offsets, repeated twice so early labels also see the later ones).

    With ``inside_axes`` a label stays inside the axes (a plot's labels must not cover its
    tick labels); otherwise inside the figure. Call it when everything else is drawn; the
    layout is fixed first (labels are taken out of the layout so that moving them cannot
    change it). Deterministic: no randomness, ties
    go to the earlier candidate.
    """
    if not labels:
        return
    fig = ax.get_figure(root=True)
    for lab in labels:
        lab.set_in_layout(False)
    fig.draw_without_rendering()
    renderer = fig._get_renderer()
    ppx = fig.dpi / 72.0
    segments: list[tuple[np.ndarray, np.ndarray]] = []
    blocks: list[tuple[float, float, float, float]] = []
    for line in ax.get_lines():
        if not line.get_visible():
            continue
        # the line's own transform: axhline/axvline mix data and axes coordinates
        xy = line.get_transform().transform(np.column_stack(line.get_data()).astype(float))
        ok = np.all(np.isfinite(xy), axis=1)
        if line.get_linestyle() not in ("None", "none", "", " "):
            for i in range(len(xy) - 1):
                if ok[i] and ok[i + 1]:
                    segments.append((xy[i], xy[i + 1]))
        if line.get_marker() not in ("None", "none", "", " ", None):
            r = 0.5 * line.get_markersize() * ppx + 1.0
            blocks.extend((x - r, y - r, x + r, y + r) for x, y in xy[ok])
    for patch in ax.patches:  # angle arcs and arrow heads, as polylines
        path = patch.get_transform().transform_path(patch.get_path())
        for poly in path.to_polygons(closed_only=False):
            segments.extend((poly[i], poly[i + 1]) for i in range(len(poly) - 1))
    for text in ax.texts:  # other text (angle names, link names, notes)
        if text not in labels and text.get_visible() and text.get_text():
            e = text.get_window_extent(renderer)
            blocks.append((e.x0, e.y0, e.x1, e.y1))
    leg = ax.get_legend()
    if leg is not None:
        e = leg.get_window_extent(renderer)
        blocks.append((e.x0, e.y0, e.x1, e.y1))
    fb = ax.bbox if inside_axes else fig.bbox  # a plot keeps its labels off the axes
    placed: dict[int, tuple[float, float, float, float]] = {}
    cands = _candidates(radius)
    # the segments as arrays, clipped against each candidate box in one go
    seg_p = np.array([p for p, _ in segments], dtype=float).reshape(-1, 2)
    seg_d = np.array([q - p for p, q in segments], dtype=float).reshape(-1, 2)
    seg_len = np.hypot(seg_d[:, 0], seg_d[:, 1])
    for _round in range(2):
        for k, lab in enumerate(labels):
            placed.pop(k, None)
            best = None
            for dx, dy, ha, va, pref in cands:
                lab.xyann = (dx, dy)
                lab.set_ha(ha)
                lab.set_va(va)
                e = lab.get_window_extent(renderer)
                box = (e.x0 - pad, e.y0 - pad, e.x1 + pad, e.y1 + pad)
                cost = pref
                # any line through the label costs more than moving one ring further out
                crossed = _segs_in_box(seg_p, seg_d, seg_len, box)
                cost += sum((15.0 + crossed[crossed > 0.0]).tolist())
                hits = [_overlap(box, b) for b in blocks]
                cost += sum(3.0 * math.sqrt(h) + 20.0 for h in hits if h > 0.0)
                hits = [_overlap(box, b) for b in placed.values()]
                cost += sum(5.0 * math.sqrt(h) + 40.0 for h in hits if h > 0.0)
                if e.x0 < fb.x0 or e.x1 > fb.x1 or e.y0 < fb.y0 or e.y1 > fb.y1:
                    cost += 1e4
                if best is None or cost < best[0]:
                    best = (cost, dx, dy, ha, va, box)
            _cost, dx, dy, ha, va, box = best
            lab.xyann = (dx, dy)
            lab.set_ha(ha)
            lab.set_va(va)
            placed[k] = box


def angle_arc(
    ax: Axes,
    centre: tuple[float, float],
    start_deg: float,
    sweep_deg: float,
    radius: float,
    colour: str,
    label: str,
    label_radius: float | None = None,
) -> None:
    """A counter-clockwise arc of ``sweep_deg`` from direction ``start_deg`` with an arrow
    head at its end and a label at its middle."""
    ax.add_patch(Arc(centre, 2 * radius, 2 * radius, theta1=start_deg,
                     theta2=start_deg + sweep_deg, color=colour, lw=1.1, zorder=3))
    end = math.radians(start_deg + sweep_deg)
    tip = (centre[0] + radius * math.cos(end), centre[1] + radius * math.sin(end))
    back = end - min(0.25, math.radians(sweep_deg) / 3)
    tail = (centre[0] + radius * math.cos(back), centre[1] + radius * math.sin(back))
    ax.add_patch(FancyArrowPatch(tail, tip, arrowstyle="-|>", mutation_scale=9, color=colour,
                                 lw=1.0, zorder=3, connectionstyle="arc3,rad=0.25"))
    mid = math.radians(start_deg + sweep_deg / 2)
    r = label_radius or radius * 1.35
    ax.text(centre[0] + r * math.cos(mid), centre[1] + r * math.sin(mid), label, color=colour,
            ha="center", va="center", fontsize=10.5, zorder=6)


def right_angle(ax: Axes, at: np.ndarray, u: np.ndarray, v: np.ndarray, size: float) -> None:
    """A right-angle mark at ``at`` between unit directions u and v."""
    a = at + size * u
    b = at + size * (u + v)
    d = at + size * v
    ax.plot([a[0], b[0], d[0]], [a[1], b[1], d[1]], color=style.INK, lw=0.9, zorder=4)


def meet(l1: np.ndarray, l2: np.ndarray) -> np.ndarray | None:
    """Cartesian intersection of two homogeneous lines, None if parallel."""
    x = np.cross(l1, l2)
    return None if abs(x[2]) < 1e-12 else x[:2] / x[2]
