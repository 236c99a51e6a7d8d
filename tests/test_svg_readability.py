"""Every SVG the book ships (and a student sheet's drawing), read from its geometry: text
size at the rendered width, contrast of every text colour against the background it is shown
on in both palettes, and no two text boxes, nor a text box and a drawn line, overlapping.

The figures draw text as glyph paths (``svg.fonttype = "path"``): a text is a
``<g id="text_N">`` group whose glyphs are ``<use>`` references to ``<path>`` outlines in font
units of 1/100 em (matplotlib's ``TextToPath.FONT_SCALE``), placed by a
``translate(x y) [rotate(a)] scale(s -s)`` transform, so the font size is ``100 s`` points and
a glyph's box is its outline's box under the composed transforms. Contrast follows WCAG 2.1
(relative luminance of sRGB); the dark palette is checked both with the figure as it is and
through the problem sets' filter ``invert(0.88) hue-rotate(180deg)`` (Filter Effects 1,
computed in sRGB), so either way of showing it in the dark is covered.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import svgelements

from fourbar.content import figures, style

SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}href"
#: CSS px per point.
PX_PER_PT = 96.0 / 72.0
#: Smallest text (CSS px) at the rendered size in the 1280 px layout.
MIN_PX = 11.0
#: Clearance (pt) kept free of lines and markers around every label's glyph box.
CLEAR = 1.0
#: WCAG AA for normal text.
MIN_CONTRAST = 4.5


# -- colour ----------------------------------------------------------------------------------


def _rgb(h: str) -> np.ndarray:
    h = h.strip().lstrip("#")
    if len(h) == 3:
        h = "".join(c * 2 for c in h)
    return np.array([int(h[i:i + 2], 16) / 255.0 for i in (0, 2, 4)])


def luminance(c: np.ndarray) -> float:
    """WCAG 2.1 relative luminance of an sRGB colour in [0, 1]."""
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return float(lin @ np.array([0.2126, 0.7152, 0.0722]))


def contrast(a: np.ndarray, b: np.ndarray) -> float:
    la, lb = sorted((luminance(a), luminance(b)))
    return (lb + 0.05) / (la + 0.05)


_HUE180 = np.array([[-0.574, 1.430, 0.144], [0.426, 0.430, 0.144], [0.426, 1.430, -0.856]])


def dark_filter(c: np.ndarray) -> np.ndarray:
    """``invert(0.88) hue-rotate(180deg)`` (Filter Effects 1 matrices, sRGB, clamped)."""
    return np.clip(_HUE180 @ np.clip(0.88 - 0.76 * c, 0, 1), 0, 1)


def test_colour_maths_against_known_values():
    assert contrast(_rgb("#000"), _rgb("#fff")) == pytest.approx(21.0)
    assert contrast(_rgb("#777777"), _rgb("#ffffff")) == pytest.approx(4.48, abs=0.01)
    assert np.allclose(dark_filter(_rgb("#ffffff")), 0.12)  # invert(0.88) of white
    assert np.allclose(dark_filter(_rgb("#000000")), 0.88)


# -- geometry --------------------------------------------------------------------------------


def _matrix(transform: str | None) -> np.ndarray:
    """A 3x3 affine matrix for an SVG transform list (translate, scale, rotate, matrix)."""
    m = np.eye(3)
    for op, args in re.findall(r"(\w+)\(([^)]*)\)", transform or ""):
        v = [float(x) for x in re.split(r"[\s,]+", args.strip()) if x]
        if op == "translate":
            t = np.array([[1, 0, v[0]], [0, 1, v[1] if len(v) > 1 else 0.0], [0, 0, 1]])
        elif op == "scale":
            t = np.diag([v[0], v[1] if len(v) > 1 else v[0], 1.0])
        elif op == "rotate":
            a = math.radians(v[0])
            t = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0],
                          [0, 0, 1]])
        elif op == "matrix":
            t = np.array([[v[0], v[2], v[4]], [v[1], v[3], v[5]], [0, 0, 1]])
        else:
            raise ValueError(op)
        m = m @ t
    return m


def _polylines(d: str) -> list[np.ndarray]:
    """Sub-paths of a path's data as point lists, absolute coordinates, curves by their
    control polygon (svgelements parses every command, relative ones included)."""
    out, cur = [], []
    for seg in svgelements.Path(d):
        if isinstance(seg, svgelements.Move):
            if len(cur) > 1:
                out.append(np.array(cur))
            cur = [(seg.end.x, seg.end.y)]
            continue
        ctrl = [getattr(seg, k, None) for k in ("control", "control1", "control2")]
        cur.extend((q.x, q.y) for q in ctrl if q is not None)
        if seg.end is not None:
            cur.append((seg.end.x, seg.end.y))
    if len(cur) > 1:
        out.append(np.array(cur))
    return out


def _points(d: str) -> np.ndarray:
    """The points (end and control points) of a path's data; the outline lies in their
    hull, so their box bounds the outline's."""
    lines = _polylines(d)
    if not lines:
        return np.zeros((0, 2))
    return np.concatenate(lines)


@dataclass
class Text:
    label: str
    size_pt: float
    colour: str
    box: tuple[float, float, float, float]
    in_legend: bool


@dataclass
class Drawing:
    width_pt: float
    background: str | None
    texts: list[Text]
    segments: list[tuple[np.ndarray, np.ndarray]]
    markers: list[tuple[float, float, float, float]]


def _style(el: ET.Element, key: str) -> str | None:
    m = re.search(rf"(?:^|;)\s*{key}\s*:\s*([^;]+)", el.get("style", ""))
    return m.group(1).strip() if m else el.get(key)


def _clip(p: np.ndarray, q: np.ndarray, box) -> tuple[np.ndarray, np.ndarray] | None:
    """The part of segment pq inside box (x0, y0, x1, y1) (Liang-Barsky), or None."""
    x0, y0, x1, y1 = box
    d = q - p
    t0, t1 = 0.0, 1.0
    for pk, qk in ((-d[0], p[0] - x0), (d[0], x1 - p[0]), (-d[1], p[1] - y0),
                   (d[1], y1 - p[1])):
        if pk == 0.0:
            if qk < 0.0:
                return None
            continue
        t = qk / pk
        if pk < 0.0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return None
    return p + t0 * d, p + t1 * d


def parse(svg: str) -> Drawing:
    """Texts (label, size, colour, box in SVG points) and stroked segments of a
    matplotlib SVG (or any SVG whose text is glyph paths or ``<text>`` elements)."""
    root = ET.fromstring(svg.encode("utf-8"))
    width = float(re.match(r"[\d.]+", root.get("width")).group(0))
    glyphs: dict[str, np.ndarray] = {}
    clips: dict[str, tuple[float, float, float, float]] = {}
    for el in root.iter():
        if el.tag == SVG + "path" and el.get("id"):
            pts = _points(el.get("d", ""))
            if len(pts):
                glyphs[el.get("id")] = (_matrix(el.get("transform")) @ np.c_[pts, np.ones(
                    len(pts))].T)[:2].T
        if el.tag == SVG + "clipPath":
            r = el.find(SVG + "rect")
            if r is not None:
                x, y = float(r.get("x", 0)), float(r.get("y", 0))
                clips[el.get("id")] = (x, y, x + float(r.get("width")),
                                       y + float(r.get("height")))
    texts: list[Text] = []
    segments: list[tuple[np.ndarray, np.ndarray]] = []
    markers: list[tuple[float, float, float, float]] = []
    background = None

    def walk(el: ET.Element, m: np.ndarray, text: dict | None, legend: bool,
             font: float = 12.0, colour: str = "#000000") -> None:
        nonlocal background
        m = m @ _matrix(el.get("transform"))
        tag = el.tag.replace(SVG, "")
        gid = el.get("id", "")
        if tag == "defs" or tag == "clipPath":
            return
        size = _style(el, "font-size")
        font = float(re.match(r"[\d.]+", size).group(0)) if size else font
        fill = _style(el, "fill")
        colour = fill if fill and fill.startswith("#") else colour
        if tag == "text":
            texts.append(_text_element(el, m, font, colour, legend))
            return
        if tag == "g" and re.fullmatch(r"text_\d+", gid):
            t = {"pts": [], "size": [], "colour": None}
            for child in el:
                walk(child, m, t, legend)
            if t["pts"]:
                pts = np.vstack(t["pts"])
                texts.append(Text("?", min(t["size"]), t["colour"] or "#000000",
                                  (*pts.min(axis=0), *pts.max(axis=0)), legend))
            return
        if tag == "g" and gid.startswith("legend"):
            legend = True
        if text is not None:
            fill = _style(el, "fill")
            if fill and fill.startswith("#"):
                text["colour"] = fill
            if tag == "use":
                ref = el.get(XLINK, "").lstrip("#")
                if ref in glyphs:
                    mm = m @ _matrix(f"translate({el.get('x', 0)} {el.get('y', 0)})")
                    g = glyphs[ref]
                    text["pts"].append((mm @ np.c_[g, np.ones(len(g))].T)[:2].T)
                    text["size"].append(100.0 * math.sqrt(abs(np.linalg.det(mm[:2, :2]))))
        elif tag == "use" and el.get(XLINK, "").lstrip("#") in glyphs:
            # a marker (pivot, centre, data point, tick mark) placed at (x, y)
            mm = m @ _matrix(f"translate({el.get('x', 0)} {el.get('y', 0)})")
            g = glyphs[el.get(XLINK).lstrip("#")]
            xy = (mm @ np.c_[g, np.ones(len(g))].T)[:2].T
            markers.append((*xy.min(axis=0), *xy.max(axis=0)))
        elif tag == "path":
            d = el.get("d", "")
            stroke = _style(el, "stroke")
            fill = _style(el, "fill")
            if background is None and fill and fill.startswith("#") and gid == "":
                pts = _points(d)
                if len(pts) and np.ptp(pts[:, 0]) >= width - 1e-6:
                    background = fill  # the figure patch, drawn first and full width
            if stroke and stroke != "none":
                box = clips.get((el.get("clip-path") or "").removeprefix("url(#").rstrip(")"))
                for poly in _polylines(d):
                    xy = (m @ np.c_[poly, np.ones(len(poly))].T)[:2].T
                    for i in range(len(xy) - 1):
                        seg = (xy[i], xy[i + 1])
                        if box is not None:
                            seg = _clip(*seg, box)
                        if seg is not None:
                            segments.append(seg)
        for child in el:
            walk(child, m, text, legend, font, colour)

    walk(root, np.eye(3), None, False)
    labels = _labels(svg)  # matplotlib's comment before each text's glyphs
    glyph_texts = [t for t in texts if t.label == "?"]
    if len(labels) == len(glyph_texts):
        for t, lab in zip(glyph_texts, labels, strict=True):
            t.label = lab
    return Drawing(width, background, texts, segments, markers)


#: DejaVu Sans: half the em box's height (ascender 0.928, descender 0.236 em) above the
#: baseline is where ``dominant-baseline="central"`` puts the anchor.
_CENTRAL = (0.928 - 0.236) / 2


def _text_element(el: ET.Element, m: np.ndarray, font: float, colour: str,
                  legend: bool) -> Text:
    """A ``<text>`` element's box from DejaVu Sans's own outlines (matplotlib ships the
    font), placed by its x, y, ``text-anchor`` and ``dominant-baseline``."""
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextPath

    label = "".join(el.itertext())
    ext = TextPath((0, 0), label, size=font, prop=FontProperties(family="DejaVu Sans"))
    e = ext.get_extents()
    advance = e.x1  # ends at the last glyph's right side
    anchor = _style(el, "text-anchor") or "start"
    dx = {"start": 0.0, "middle": -advance / 2, "end": -advance}.get(anchor, 0.0)
    base = _style(el, "dominant-baseline") or "auto"
    dy = _CENTRAL * font if base in ("central", "middle") else 0.0
    x, y = float(el.get("x", 0)), float(el.get("y", 0))
    # glyph box in text space (y up) -> SVG (y down)
    corners = np.array([[x + dx + e.x0, y + dy - e.y0], [x + dx + e.x1, y + dy - e.y1]])
    xy = (m @ np.c_[corners, np.ones(2)].T)[:2].T
    size = font * math.sqrt(abs(np.linalg.det(m[:2, :2])))
    return Text(label, size, colour, (*xy.min(axis=0), *xy.max(axis=0)), legend)


def _labels(svg: str) -> list[str]:
    """matplotlib writes each text's string as a comment at the top of its group."""
    return re.findall(r'<g id="text_\d+">\s*<!-- (.*?) -->', svg, re.DOTALL)


def _overlap(a, b, pad: float = 0.0) -> bool:
    return (min(a[2], b[2]) - max(a[0], b[0]) > pad) and (min(a[3], b[3]) - max(a[1], b[1]) > pad)


def _hits(seg, box) -> bool:
    return _clip(seg[0], seg[1], box) is not None


# -- the checks ------------------------------------------------------------------------------


def problems(svg: str, name: str, column_px: float = style.COLUMN_PX) -> list[str]:
    """Every readability problem of one SVG, as readable lines (empty: none)."""
    dr = parse(svg)
    out = []
    scale = min(1.0, column_px / (dr.width_pt * PX_PER_PT))
    bg = _rgb(dr.background or "#ffffff")
    shown = {"light": bg, "dark (as is)": bg, "dark (filtered)": dark_filter(bg)}
    for t in dr.texts:
        px = t.size_pt * PX_PER_PT * scale
        if px < MIN_PX - 0.05:
            out.append(f"{name}: {t.label!r} is {px:.1f} px (< {MIN_PX:g}) at the column width")
        ink = _rgb(t.colour)
        for pal, b in shown.items():
            c = dark_filter(ink) if pal == "dark (filtered)" else ink
            r = contrast(c, b)
            if r < MIN_CONTRAST:
                out.append(f"{name}: {t.label!r} in {t.colour} has contrast {r:.2f} ({pal})")
    for i, a in enumerate(dr.texts):
        for b in dr.texts[i + 1:]:
            if _overlap(a.box, b.box, pad=0.3):
                out.append(f"{name}: labels {a.label!r} and {b.label!r} overlap")
    for t in dr.texts:
        if t.in_legend:
            continue  # the legend is an opaque box over the lines
        x0, y0, x1, y1 = t.box
        # a clearance of CLEAR pt: a label touching a pivot or a line reads as sitting on it
        outer = (x0 - CLEAR, y0 - CLEAR, x1 + CLEAR, y1 + CLEAR)
        if any(_hits(s, outer) for s in dr.segments):
            out.append(f"{name}: label {t.label!r} is crossed by a line")
        if any(_overlap(outer, b) for b in dr.markers):
            out.append(f"{name}: label {t.label!r} covers a marker")
    return out


@pytest.fixture(scope="module")
def book_figures() -> list[figures.Figure]:
    return figures.all_figures()


def test_the_parser_reads_sizes_colours_and_boxes():
    """A known drawing: two 10 pt labels, one 7 pt, one grey; one pair overlapping."""
    from fourbar.content.style import base_style, new_figure, svg_text

    with base_style():
        fig = new_figure(4.0, 2.0)
        ax = fig.add_subplot()
        ax.set_axis_off()
        ax.text(0.1, 0.5, "AAAA", fontsize=10, color="#000000")
        ax.text(0.12, 0.5, "BBBB", fontsize=10, color="#000000")
        ax.text(0.7, 0.2, "small", fontsize=7, color="#000000")
        ax.text(0.7, 0.8, "grey", fontsize=12, color="#aaaaaa")
        svg = svg_text(fig, "probe", "a probe drawing for the checker")
    dr = parse(svg)
    assert sorted(round(t.size_pt, 3) for t in dr.texts) == [7.0, 10.0, 10.0, 12.0]
    assert dr.background == style.PANEL
    found = problems(svg, "probe")
    assert any("'small' is 9.3 px" in p for p in found)
    assert any("'grey' in #aaaaaa" in p for p in found)
    assert any("'AAAA' and 'BBBB' overlap" in p for p in found)
    assert len(found) == 5  # small, grey light + grey as-is dark, the overlap, and grey inverted
    # a 10 pt A is about 7.3 pt tall (DejaVu's cap height 0.729 em)
    a = next(t for t in dr.texts if t.label == "AAAA")
    assert a.box[3] - a.box[1] == pytest.approx(7.29, abs=0.3)


def test_every_book_figure_reads_well(book_figures):
    found = [p for f in book_figures for p in problems(f.svg, f.name)]
    assert not found, "\n".join(found)


def test_every_book_figure_fits_the_column(book_figures):
    for f in book_figures:
        w = parse(f.svg).width_pt / 72.0
        assert w <= style.MAX_WIDTH_IN + 1e-9, (f.name, w)


def _sheet_svgs(tmp: Path) -> list[tuple[str, str]]:
    from assign_helpers import strong

    """The inline SVGs of student sheets written by ``fourbar assignment`` (one per set)."""
    out = []
    for pset in ("velocity", "instant-centres", "extreme-ratios", "acceleration"):
        d = tmp / pset
        proc = subprocess.run(
            [sys.executable, "-m", "fourbar", "assignment", "--count", "2", "--seed",
             strong("readability-probe"), "--out", str(d), "--set", pset, "--no-progress"],
            capture_output=True, text=True, check=False)
        assert proc.returncode == 0, proc.stderr
        for page in sorted((d / "students").glob("*.html")):
            for k, svg in enumerate(re.findall(r"<svg\b.*?</svg>", page.read_text("utf-8"),
                                               re.DOTALL)):
                out.append((f"{pset}/{page.stem}#{k}", svg))
    return out


def test_student_sheets_read_well(tmp_path):
    sheets = _sheet_svgs(tmp_path)
    assert sheets
    found = [p for name, svg in sheets for p in problems(svg, name)]
    assert not found, "\n".join(found)
