"""A student's linkage as a small inline SVG that cannot be measured for the answers.

A figure to scale at the student's own pose would give the answers away: from the joints'
coordinates one reads theta4, intersects lines for the instant centres and gets the ratios. So
a sheet's figure shows the student's linkage (their link lengths and assembly mode) at another
input angle, chosen so that every answer measured from it, for any question of the set, is more
than `MARGIN` times that question's tolerance away from the student's answer; the joints
are then rounded to whole pixels. The sheet says so under the figure (`caption`).

The SVG is written directly (no plotting library): four lines, two joints, two ground pivots,
the input angle's arc and text labels. The same variant gives the same bytes.
"""

from __future__ import annotations

import hashlib
import html
import math
from collections.abc import Iterable, Iterator
from types import SimpleNamespace

import numpy as np

import fourbar.content.palette as palette
from fourbar import sweep
from fourbar.assign.kernel import icv as centres_icv
from fourbar.assign.sets import ProblemSet, Question
from fourbar.assign.variants import regular_poses
from fourbar.assign.work import Work, fmt_len
from fourbar.content.svg_a11y import label_svg
from fourbar.errors import FourbarError

MARGIN = 20.0
"""A figure's pose is accepted when every measurable value is this many tolerances away from
every answer (twice the tenfold the sheets promise, to spare a careful measurer nothing)."""

WIDTH = 331.0  # px (4.6 in at 72 dpi)
PAD = 36.0
# the book's one palette (fourbar.content.palette): text colours >= 4.5:1 on the white panel
LINK_COLOURS = {"a1": palette.BLUE, "a2": palette.GREEN, "a3": palette.ORANGE, "a4": palette.INK}
INK = palette.INK
ENDS = {"a1": ("P14", "P12"), "a2": ("P12", "P23"), "a3": ("P34", "P23"), "a4": ("P14", "P34")}
NAMES = {"P14": "P₁₄", "P12": "P₁₂", "P23": "P₂₃", "P34": "P₃₄"}


# -- choosing a pose that gives nothing away ----------------------------------------------------


def _measurable(ps: ProblemSet, q: Question, wf: Work) -> list[float]:
    """What a drawing of the pose ``wf`` lets one measure that could stand in for the answer
    to ``q``: the same question asked of the drawn pose (when the set's answers depend on the
    pose), the drawn links' angles for an angle, and for a ratio thetadot4/thetadot1 of the drawn
    pose (which the instant centre P13 of the drawing gives, Eq. 21)."""
    st = wf.state
    vals = [q.answer(wf)] if "theta1" in ps.given else []
    if q.angle:
        vals += [wf.theta1, st.theta[4], (wf.theta1 + st.theta[2]) % 360.0]
    elif not q.unit:
        vals.append(st.ratios[4, 1])
    return vals


def _apart(q: Question, answer: float, value: float) -> float:
    """|answer - value| in tolerances of q (modulo 360 for an angle)."""
    d = abs(math.remainder(answer - value, 360.0) if q.angle else answer - value)
    return d / max(q.tolerance(answer), 1e-12)


def leak_margin(ps: ProblemSet, w: Work, wf: Work, answers: dict[str, float]) -> float:
    """The smallest distance, in tolerances, between an answer of ``w`` and anything a drawing
    of ``wf`` lets one measure for it."""
    return min(_apart(q, answers[q.name], v) for q in ps.questions
               for v in _measurable(ps, q, wf))


def _candidates(w: Work) -> np.ndarray:
    """Whole-degree input angles in a fixed order (starting far from the student's own),
    at least 20 degrees from it and 1 degree inside the range of motion."""
    start = int(round(w.theta1)) + 137
    t = (start + 7 * np.arange(360)) % 360
    t = t[np.abs(np.remainder(t - w.theta1 + 180.0, 360.0) - 180.0) >= 20.0].astype(float)
    rom = w.linkage.range_of_motion(1)
    if rom is not None:
        inside = np.zeros(t.shape, bool)
        for lo, hi in rom:
            inside |= (np.remainder(t - lo, 360.0) >= 1.0) & (
                np.remainder(t - lo, 360.0) <= (hi - lo) - 1.0)
        t = t[inside]
    return t


class _Drawn:
    """One pose of a sweep, with as much of a `Work` as a question's answer reads
    (``theta1``, ``params``, ``linkage``, ``state.theta/ratios/omega/alpha/icv``, ``points``)."""

    def __init__(self, w: Work, sw, icv: dict[str, np.ndarray], i: int):
        self.params = dict(w.params, theta1=float(sw.theta[i, 0]))
        self.linkage, self.mode = w.linkage, w.mode
        self.theta1 = float(sw.theta[i, 0])
        m = sw.m[i]
        s = w.linkage.scale
        self.state = SimpleNamespace(
            theta={j: float(sw.theta[i, j - 1]) for j in (1, 2, 3, 4)},
            omega={j: float(sw.omega[i, j - 1]) for j in (1, 2, 3, 4)},
            alpha={j: float(sw.alpha[i, j - 1]) for j in (1, 2, 3, 4)},
            ratios={(j, 1): float(m[j - 1] / m[0]) for j in (1, 2, 3, 4)},
            icv={k: (float(v[0]) * s, float(v[1]) * s) for k, v in icv.items()},
        )
        self.points = {k: self.state.icv[k] for k in ("P14", "P12", "P23", "P34")}


def figure_pose(ps: ProblemSet, w: Work, answers: dict[str, float]) -> _Drawn | None:
    """The pose to draw for variant ``w``: the same links and mode at the first input angle of
    `_candidates` that is regular (`regular_poses`) and
    farther than `MARGIN` tolerances from every answer (`leak_margin`); ``None``
    if there is none (then a schematic is drawn). One vectorized
    [`fourbar.sweep`][fourbar.kinematics.state.sweep] over the candidates, not an analysis per
    candidate."""
    t = _candidates(w)
    for part in (t[:24], t[24:]):  # the first few almost always hold one: sweep them first
        if len(part):
            d = _first_safe(ps, w, answers, part)
            if d is not None:
                return d
    return None


def _first_safe(ps: ProblemSet, w: Work, answers: dict[str, float], t: np.ndarray
                ) -> _Drawn | None:
    try:
        sw = sweep(w.linkage, t, 1, w.mode, w.omega1, w.alpha1)
    except FourbarError:
        return None
    idx = np.flatnonzero(regular_poses(np.radians(sw.theta), sw.m))
    if not len(idx):
        return None
    icv = centres_icv(w.linkage.unit, np.radians(sw.theta[idx]))
    for n, i in enumerate(idx):
        d = _Drawn(w, sw, {k: v[n] for k, v in icv.items()}, int(i))
        if all(math.isfinite(x) for p in d.points.values() for x in p) and leak_margin(
                ps, w, d, answers) > MARGIN:  # type: ignore[arg-type]
            return d
    return None


# -- drawing ------------------------------------------------------------------------------------


def _schematic_points() -> dict[str, tuple[float, float]]:
    """A fixed, generic quadrilateral (not the student's): the fallback figure."""
    return {"P14": (0.0, 0.0), "P12": (1.0, 2.0), "P23": (4.0, 2.6), "P34": (4.5, 0.0)}


def _points(w: Work) -> dict[str, tuple[float, float]]:
    return {k: (float(x), float(y)) for k, (x, y) in w.points.items()}


def _svg(pts: dict[str, tuple[float, float]], lengths: dict[str, str], theta1: float | None
         ) -> str:
    xs = [p[0] for p in pts.values()]
    ys = [p[1] for p in pts.values()]
    s = (WIDTH - 2 * PAD) / max(max(xs) - min(xs), 1e-9)
    height = min(max((max(ys) - min(ys)) * s + 2 * PAD, 100.0), 300.0)
    s = min(s, (height - 2 * PAD) / max(max(ys) - min(ys), 1e-9))
    x0 = (WIDTH - (max(xs) - min(xs)) * s) / 2 - min(xs) * s
    y0 = (height + (max(ys) - min(ys)) * s) / 2 + min(ys) * s

    def px(p: tuple[float, float]) -> tuple[int, int]:  # whole pixels: a coarse drawing
        return round(x0 + p[0] * s), round(y0 - p[1] * s)

    P = {k: px(p) for k, p in pts.items()}
    cx = sum(p[0] for p in P.values()) / 4
    cy = sum(p[1] for p in P.values()) / 4
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH:.0f}" '
           f'height="{height:.0f}" viewBox="0 0 {WIDTH:.0f} {height:.0f}">']
    for k, (a, b) in ENDS.items():
        (ax, ay), (bx, by) = P[a], P[b]
        dash = ' stroke-dasharray="6 4"' if k == "a4" else ""
        w = 1.5 if k == "a4" else 3
        out.append(f'<line x1="{ax}" y1="{ay}" x2="{bx}" y2="{by}" stroke="{LINK_COLOURS[k]}" '
                   f'stroke-width="{w}" stroke-linecap="round"{dash}/>')
    for k in ("P14", "P34"):
        x, y = P[k]
        out.append(f'<path d="M{x} {y}l-7 12h14z" fill="#bbbbbb" stroke="{INK}"/>')
    for k in ("P12", "P23"):
        x, y = P[k]
        out.append(f'<circle cx="{x}" cy="{y}" r="4" fill="white" stroke="{INK}"/>')
    if theta1 is not None:
        r = max(0.28 * math.dist(P["P14"], P["P12"]), 12.0)
        t = math.radians(theta1)
        ex, ey = P["P14"][0] + r * math.cos(t), P["P14"][1] - r * math.sin(t)
        big = 1 if theta1 % 360.0 > 180.0 else 0
        out.append(f'<path d="M{P["P14"][0] + r:.0f} {P["P14"][1]}A{r:.0f} {r:.0f} 0 {big} 0 '
                   f'{ex:.0f} {ey:.0f}" fill="none" stroke="{INK}" stroke-width="0.8"/>')
        lx, ly = P["P14"][0] + (r + 9) * math.cos(t / 2), P["P14"][1] - (r + 9) * math.sin(t / 2)
        out.append(_text(lx, ly, "θ₁", INK))
    # what a label must keep clear of: the links, the ground markers, the labels placed
    segs = [(P[a], P[b]) for a, b in ENDS.values()]
    for k in ("P14", "P34"):
        x, y = P[k]
        segs += [((x, y), (x - 7, y + 12)), ((x - 7, y + 12), (x + 7, y + 12)),
                 ((x + 7, y + 12), (x, y))]
    boxes: list[tuple[float, float, float, float]] = []
    for k, (a, b) in ENDS.items():
        (ax, ay), (bx, by) = P[a], P[b]
        mx, my = (ax + bx) / 2, (ay + by) / 2
        nx, ny = -(by - ay), bx - ax
        n = math.hypot(nx, ny) or 1.0
        nx, ny = nx / n, ny / n
        if (mx - cx) * nx + (my - cy) * ny < 0:
            nx, ny = -nx, -ny
        off = 14.0 * (1.4 if k == "a4" else 1.0)
        sub = "₁₂₃₄"[int(k[1]) - 1]
        text = f"a{sub} = {lengths[k]}"
        lx, ly = _clear_spot(mx, my, text, (off * nx, off * ny), segs, boxes)
        boxes.append(_box(lx, ly, text))
        out.append(_text(lx, ly, text, LINK_COLOURS[k]))
    for k, label in NAMES.items():
        x, y = P[k]
        lx, ly = _clear_spot(x, y, label, (x - cx, y - cy), segs, boxes)
        boxes.append(_box(lx, ly, label))
        out.append(_text(lx, ly, label, INK))
    svg = "\n".join(out) + "\n</svg>\n"
    # an id from the drawing itself: distinct sketches on one page never share one
    sid = "fb-sketch-" + hashlib.sha256(svg.encode("utf-8")).hexdigest()[:12]
    return label_svg(svg, sid, TITLE, describe(lengths, theta1))


TITLE = "Sketch of the linkage, not to be measured"
"""The sketch's accessible name (its ``<title>``)."""


def describe(lengths: dict[str, str], theta1: float | None) -> str:
    """The sketch's ``<desc>``: its links with their lengths and ends, and the input angle it
    is drawn at (the numbers the drawing shows, and nothing it does not)."""
    links = (f"input link a₁ = {lengths['a1']} from P₁₄ to P₁₂, coupler a₂ = {lengths['a2']} "
             f"from P₁₂ to P₂₃, output link a₃ = {lengths['a3']} from P₃₄ to P₂₃ and ground "
             f"a₄ = {lengths['a4']} (dashed) between the fixed pivots P₁₄ and P₃₄")
    if theta1 is None:
        return f"A schematic four-bar linkage, not drawn to these lengths: {links}."
    return (f"A four-bar linkage with its {links}, drawn at the input angle θ₁ = "
            f"{fmt_len(theta1)}° (an arc at P₁₄ marks it), joints rounded to whole pixels.")


def _box(x: float, y: float, s: str) -> tuple[float, float, float, float]:
    """The box (x0, y0, x1, y1) of a 9 px label centred at (x, y), a margin of 2 px included."""
    half = 2.9 * len(s) + 2.0
    return (x - half, y - 7.0, x + half, y + 7.0)


def _crosses(box: tuple[float, float, float, float], seg) -> bool:
    """Whether a segment passes through a box (sampled finely enough for 1 px)."""
    (ax, ay), (bx, by) = seg
    n = max(int(math.dist((ax, ay), (bx, by))), 1)
    return any(box[0] <= ax + (bx - ax) * i / n <= box[2]
               and box[1] <= ay + (by - ay) * i / n <= box[3] for i in range(n + 1))


def _clear_spot(x, y, s, away, segs, boxes) -> tuple[float, float]:
    """Where to put the label of a joint at (x, y): the first of a ring of spots (starting
    in the direction ``away`` from the drawing) that no line crosses and no label covers."""
    start = math.atan2(away[1], away[0]) if any(away) else math.pi / 2
    for r in (16.0, 22.0, 30.0):
        for i in range(16):
            t = start + (i + 1) // 2 * (1 if i % 2 else -1) * math.pi / 8
            lx, ly = x + r * math.cos(t), y + r * math.sin(t)
            b = _box(lx, ly, s)
            if not any(_crosses(b, g) for g in segs) and not any(
                    b[0] < o[2] and o[0] < b[2] and b[1] < o[3] and o[1] < b[3] for o in boxes):
                return lx, ly
    return x + 16.0 * math.cos(start), y + 16.0 * math.sin(start)


def _text(x: float, y: float, s: str, colour: str) -> str:
    return (f'<text x="{x:.0f}" y="{y:.0f}" fill="{colour}" text-anchor="middle" '
            'dominant-baseline="central" font-family="DejaVu Sans, Verdana, sans-serif" '
            f'font-size="9">{html.escape(s)}</text>')


def _lengths(w: Work) -> dict[str, str]:
    return {k: fmt_len(v) for k, v in zip(("a1", "a2", "a3", "a4"), w.params["links"],
                                          strict=True)}


def sheet_figure(ps: ProblemSet, w: Work, answers: dict[str, float],
                 whose: str = "your") -> tuple[str, str]:
    """The figure of a sheet and its caption: ``(svg, caption)``; ``whose`` names the
    linkage in the caption (``"your"`` on a student's sheet, ``"the"`` in the book)."""
    wf = figure_pose(ps, w, answers)
    if wf is None:
        return _svg(_schematic_points(), _lengths(w), None), caption(None, whose)
    return _svg(_points(wf), _lengths(w), wf.theta1), caption(wf.theta1, whose)


def caption(theta1: float | None, whose: str = "your") -> str:
    """What the sheet says about its figure."""
    if theta1 is None:
        return (f"Figure: a schematic of a four-bar linkage, not {whose} linkage's shape or "
                "pose; it only names the links and joints.")
    mode = "your assembly mode" if whose == "your" else "its assembly mode"
    return (f"Figure: {whose} linkage in {mode}, but drawn at another input angle "
            f"(θ₁ = {fmt_len(theta1)}°) and rounded to whole pixels, so nothing can be "
            f"measured from it: compute {'your' if whose == 'your' else 'the'} answers from "
            "the givens.")


def sheet_figures(ps: ProblemSet, works: Iterable[tuple[Work, dict[str, float]]]
                  ) -> Iterator[tuple[str, str]]:
    """`sheet_figure` for many variants."""
    for w, answers in works:
        yield sheet_figure(ps, w, answers)


def linkage_svg(w: Work, caption_angle: bool = True) -> str:
    """The SVG of the variant's own pose, to scale (to whole pixels): for a figure whose pose
    is itself given (never a sheet that asks for an answer at that pose; see
    `sheet_figure`)."""
    return _svg(_points(w), _lengths(w), w.theta1 if caption_angle else w.theta1)


def linkage_svgs(works: list[Work], caption_angle: bool = True) -> Iterator[str]:
    """`linkage_svg` for many variants."""
    for w in works:
        yield linkage_svg(w, caption_angle)
