"""The book's figures: deterministic SVG, alt text, and the paper's numbers in their captions.

Printed numbers are the paper's (Hayes et al. 2021): Table I (a = 5, 6, 8, 2 at theta1 = 45
deg), Table III (extreme ratios and unit-ratio poses) and Table IV (extremes of θ̈₄ at
θ̇₁ = 10 rad/s), compared to the digits printed.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from fourbar import Linkage, analyze, solve
from fourbar.content import figures
from fourbar.content.draw import config


@pytest.fixture(scope="module")
def figs() -> dict[str, figures.Figure]:
    return {f.name: f for f in figures.all_figures()}


def _by_number(figs, n: int) -> figures.Figure:
    (f,) = [f for f in figs.values() if f.number == n]
    return f


def _text(s: str) -> str:
    """Caption text with Unicode minus turned into '-' for matching numbers."""
    return s.replace("\u2212", "-")


def test_rebuild_is_byte_identical(figs):
    again = {f.name: f.svg for f in figures.all_figures()}
    assert again.keys() == figs.keys()
    for name, svg in again.items():
        assert svg == figs[name].svg, name


def test_rebuild_in_another_process_ignores_source_date_epoch(figs):
    code = (
        "import hashlib, json\n"
        "from fourbar.content import figures\n"
        "print(json.dumps({f.name: hashlib.sha256(f.svg.encode()).hexdigest()"
        " for f in figures.all_figures()}))\n"
    )
    env = {**os.environ, "SOURCE_DATE_EPOCH": "1234567890", "PYTHONHASHSEED": "7"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout
    there = json.loads(out)
    here = {n: hashlib.sha256(f.svg.encode()).hexdigest() for n, f in figs.items()}
    assert there == here


def test_the_paper_eight_and_the_course_figures(figs):
    assert sorted(f.number for f in figs.values() if f.number) == list(range(1, 9))
    for name in ("velocity-ratios", "io-curves", "p13-path", "centrodes"):
        assert name in figs
    assert len({f.name for f in figs.values()}) == len(figs)


def test_every_figure_has_alt_text_and_caption(figs):
    for f in figs.values():
        assert len(f.alt.strip()) > 40, f.name
        assert len(f.caption.strip()) > 40, f.name
        assert 'aria-labelledby="' in f.svg and "<title id=" in f.svg, f.name


def test_svg_is_clean_and_self_contained(figs):
    for f in figs.values():
        s = f.svg
        assert s.startswith("<?xml") and "<svg" in s, f.name
        assert "<!DOCTYPE" not in s and "<metadata" not in s, f.name
        assert "matplotlib.org" not in s and "dc:date" not in s, f.name
        # the only URLs are XML namespace names, never fetched
        urls = set(re.findall(r"https?://[^\s\"')]+", s))
        assert urls <= {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"}, f.name
        assert "<image" not in s, f.name  # vector only, nothing rasterised
        assert "var(--fourbar-ink" not in s, f.name  # plain colours on an opaque panel
        assert len(s) < 250_000, (f.name, len(s))


def test_inline_svgs_never_share_an_id(figs):
    seen: dict[str, str] = {}
    for f in figs.values():
        s = f.inline()
        assert not s.startswith("<?xml")
        assert f"#fig-{f.name} *{{" in s  # matplotlib's default style scoped to the figure
        for i in re.findall(r'\bid="([^"]+)"', s):
            assert i not in seen, (i, f.name, seen.get(i))
            seen[i] = f.name
        for ref in re.findall(r'(?:href="#|url\(#)([^")]+)', s):
            assert ref in seen and seen[ref] == f.name, (ref, f.name)


def test_html_snippet(figs):
    f = figs["fig2-instant-centres"]
    h = f.html("figures/fig2-instant-centres.svg")
    assert h.startswith('<figure class="fourbar-figure" id="fig2-instant-centres">')
    assert 'src="figures/fig2-instant-centres.svg"' in h and "alt=" in h
    assert "<figcaption>Fig. 2. " in h


def test_write_figures(tmp_path):
    paths = figures.write_figures(tmp_path)
    assert len(paths) == len(figures.FIGURES)
    stamps = {p: p.stat().st_mtime_ns for p in paths}
    data = {p: p.read_bytes() for p in paths}
    figures.write_figures(tmp_path)
    for p in paths:
        assert p.read_bytes() == data[p]
        assert p.stat().st_mtime_ns == stamps[p]  # unchanged bytes are not rewritten
    assert not list(tmp_path.glob("*.tmp"))


# -- the paper's numbers, as printed ---------------------------------------------------------


def test_fig1_and_fig2_show_table_i(figs):
    cap1 = _text(_by_number(figs, 1).caption)
    for printed in ("θ₁ = 45°", "θ₂ = 308.0304°", "θ₃ = 207.5141°", "θ₄ = 20.5445°"):
        assert printed in cap1
    assert "θ₁ + θ₂ + θ₃ − θ₄ = 180° (mod 360°).".replace("−", "-") in cap1
    cap2 = _text(_by_number(figs, 2).caption)
    assert "P₁₃ = (32.4571, 0)" in cap2  # Table I: d_P13P14 = -32.4571, P14 at the origin
    for printed in ("θ̇₄/θ̇₁ = 1.0657", "θ̇₁/θ̇₂ = -3.9492", "θ̇₄/θ̇₃ = 3.3419"):  # Eq. (29)
        assert printed in cap2
    # Eq. (29) prints θ̇₃/θ̇₂ = -1.2595; a central difference of the positions gives
    # -1.2593 (as does the caption), so the paper's last digit is off.
    h = 1e-4
    th = solve(Linkage(5, 6, 8, 2), [45.0 - h, 45.0 + h]).theta
    fd = (th[1, 2] - th[0, 2]) / (th[1, 1] - th[0, 1])
    assert round(fd, 4) == -1.2593
    assert f"θ̇₃/θ̇₂ = {fd:.4f}" in cap2


def test_figs_4_and_6_are_table_iii_extremes(figs):
    cap4, cap6 = _text(_by_number(figs, 4).caption), _text(_by_number(figs, 6).caption)
    assert "θ₁ = -154.3136°" in cap4 and "θ̇₄/θ̇₁ = 0.7014" in cap4 and "minimum" in cap4
    assert "θ₁ = -11.7026°" in cap6 and "θ̇₄/θ̇₁ = 1.7411" in cap6 and "maximum" in cap6
    assert "P₁₃ = 4.6987" in cap6
    # Table III prints P13_1 = -4.6987; the centre of the pose itself, found by intersecting
    # the coupler line with the ground line (analyze), is -4.6977: the caption follows it.
    p13 = analyze(Linkage(5, 6, 8, 2), -154.3136).icv["P13"]
    assert f"P₁₃ = {p13[0]:.4f}" in cap4
    for cap in (cap4, cap6):  # perpendicular: |cos| printed, tiny
        cos = float(re.search(r"= ([0-9.e+-]+)\.$", cap).group(1))
        assert cos < 1e-6


def test_figs_5_and_7_are_the_unit_ratio_poses(figs):
    cap5, cap7 = _text(_by_number(figs, 5).caption), _text(_by_number(figs, 7).caption)
    assert "θ₁ = 54.9004°" in cap5 and "θ̇₄/θ̇₁ = 1 (" in cap5
    assert "convex quadrangle at θ₁ = 54.9004°" in cap7
    assert "crossed quadrangle (a₁ and a₃ cross) at θ₁ = -71.79°" in cap7
    assert cap7.endswith("θ̇₄/θ̇₁ = 1.")
    lk = Linkage(5, 6, 8, 2)
    up, down = config(lk, 54.9004), config(lk, -71.79)
    assert up.point("P12")[1] > 0 and down.point("P12")[1] < 0  # "upper convex, lower crossed"
    assert up.point("P13") is None or abs(up.point("P13")[0]) > 1e4


def test_fig8_marks_table_iv(figs):
    cap = _text(_by_number(figs, 8).caption)
    for printed in ("12.3685°", "-39.4289°", "96.1559", "92.5833", "θ̇₄ = 14.7804",
                    "θ̇₄ = 14.3701"):
        assert printed in cap


def test_velocity_ratio_figure_marks_table_iii(figs):
    cap = _text(figs["velocity-ratios"].caption)
    assert "min 0.7014 at θ₁ = -154.3136°" in cap and "max 1.7411 at θ₁ = -11.7026°" in cap
    assert "-71.79°" in cap and "54.9004°" in cap


def test_io_curves_lie_on_the_algebraic_curves():
    """The curves drawn are the zero sets of Eqs. (5)-(10); the sweep drawn over them must lie
    on them (an independent check of the two routes the figure overlays)."""
    from fourbar import sweep
    from fourbar.algebraic import IO_EQUATIONS, io_coefficients, io_residual

    lk = Linkage(5, 6, 8, 2)
    t = np.linspace(-179.0, 179.0, 37)
    for mode in ("minus", "plus"):
        v = sweep(lk, t, mode=mode).v
        for i, j in IO_EQUATIONS:
            ok = np.isfinite(v[:, i - 1]) & np.isfinite(v[:, j - 1])
            vi, vj = v[ok, i - 1], v[ok, j - 1]
            scale = max(abs(c) for c in io_coefficients(lk, i, j)) * (1 + vi**2) * (1 + vj**2)
            assert np.all(np.abs(io_residual(lk, i, j, vi, vj)) <= 1e-9 * scale)


# -- presentation: numbers, labels, file size -----------------------------------------------


def test_caption_numbers_drop_trailing_zeros(figs):
    assert figures._f(45.0) == "45" and figures._f(-71.79) == "\u221271.79"
    assert figures._f(-0.00001) == "0" and figures._f(32.457119) == "32.4571"
    for f in figs.values():
        for text in (f.caption, f.alt):
            assert not re.search(r"\d\.\d*0(?![\de])", text), (f.name, text)


def test_centre_labels_do_not_collide():
    """Fig. 6's pose puts P24 0.4 units from P34 and both near P14: the placed labels must not
    overlap one another nor cover another centre's marker."""
    from fourbar.content import draw, style

    lk = Linkage(5, 6, 8, 2)
    c = config(lk, -11.7026)
    with style.base_style():
        fig = style.new_figure(5.4, 4.2)
        ax = fig.add_subplot()
        draw.equal_view(ax, (-2, 12), (-10, 2))
        draw.line_through(ax, c.hom["P13"], c.hom["P24"], style.RED)
        draw.chain(ax, c, ground_size=0.3)
        labels = draw.centres(ax, c)
        draw.place_labels(ax, labels)
        fig.draw_without_rendering()
        r = fig._get_renderer()
        boxes = [lab.get_window_extent(r) for lab in labels]
    assert len(boxes) == 6
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (a, b)
        for name in c.hom:
            x, y = ax.transData.transform(c.point(name))
            assert not (a.x0 < x < a.x1 and a.y0 < y < a.y1), name


def test_svg_coordinates_rounded_text_kept():
    from fourbar.content.style import _round_coordinates

    s = ('<svg aria-label="ratio 1.0657 at 45.0000"><path d="M 1.234567 -0.001 L 3 4.5"/>'
         '<use x="10.555" y="-2.004999" transform="translate(1.23456 7) scale(0.1 -0.1)"/>')
    out = _round_coordinates(s)
    assert 'aria-label="ratio 1.0657 at 45.0000"' in out
    assert 'd="M 1.23 0 L 3 4.5"' in out
    assert 'x="10.55"' in out or 'x="10.56"' in out
    assert 'transform="translate(1.23 7) scale(0.1 -0.1)"' in out


def test_plot_files_stay_small(figs):
    assert len(figs["velocity-ratios"].svg) < 95_000
    assert len(figs["io-curves"].svg) < 95_000


# -- notation: a dot for a time derivative, never a prime -----------------------------------

#: A rate written with a prime: a symbol (theta, omega, alpha, phi, a Latin letter, with or
#: without a subscript) followed by a prime mark (ASCII ' or '', Unicode ′ ″ ‴).
_PRIMED = re.compile(r"(?:θ|φ|ω|α|theta|phi|omega|alpha|[a-z])(?:_?\{?[0-9₀-₉ᵢⱼ]+\}?)?"
                     r"(?:′|″|‴|'(?![a-z]))", re.IGNORECASE)


def _svg_strings(svg: str) -> list[str]:
    """What a reader meets in an SVG: its title, aria-label and every text's string."""
    return (re.findall(r'aria-label="([^"]*)"', svg)
            + re.findall(r"<(?:title|desc)\b[^>]*>(.*?)</(?:title|desc)>", svg, re.DOTALL)
            + re.findall(r'<g id="text_\d+">\s*<!-- (.*?) -->', svg, re.DOTALL))


def test_the_prime_detector():
    for bad in ("θ₄′/θ₁′", "theta4''", "θ₄″", "omega_2'", "a1' = 3", "φ₂′"):
        assert _PRIMED.search(bad), bad
    for ok in ("θ̇₄/θ̇₁", "θ̈₄", "Freudenstein's theorem", "the paper's", "φ₂", "P₁₃"):
        assert not _PRIMED.search(ok), ok


def test_no_rate_is_written_with_a_prime(figs):
    for f in figs.values():
        for text in (f.caption, f.alt, f.title, *_svg_strings(f.svg)):
            m = _PRIMED.search(text)
            assert m is None, (f.name, m and m.group(0), text)


# -- the drawings added for the learner -------------------------------------------------------


def test_kennedy_number_lines_show_eq_29(figs):
    """Each line's quotient of signed distances is the paper's Eq. (29) value (theta3'/theta2'
    to the finite difference's -1.2593, see above), and agrees with loop closure."""
    cap = _text(figs["kennedy-number-lines"].caption)
    for printed in ("θ̇₄/θ̇₁ = 1.0657", "θ̇₁/θ̇₂ = -3.9492", "θ̇₃/θ̇₂ = -1.2593",
                    "θ̇₄/θ̇₃ = 3.3419"):
        assert f"{printed} (loop closure: {printed.split(' = ')[1]})" in cap, printed
    alt = _text(figs["kennedy-number-lines"].alt)
    # Table I prints d_P13P14 = -32.4571 (P13 at x = 32.4571, P14 at the origin)
    assert "P14 is at -32.4571" in alt


def test_rate_and_acceleration_marks_tables_iii_and_iv(figs):
    cap = _text(figs["rate-and-acceleration"].caption)
    # Table III's ratio extremes times theta1-dot = 10 rad/s; Table IV's alpha4 extremes
    for printed in ("min θ̇₄ = 7.0139 rad/s at θ₁ = -154.3136°",
                    "max θ̇₄ = 17.4109 rad/s at θ₁ = -11.7026°",
                    "max θ̈₄ = 92.5833 rad/s² at θ₁ = -39.4289°",
                    "min θ̈₄ = -96.1559 rad/s² at θ₁ = 12.3685°"):
        assert printed in cap, printed
    # the dashed lines: where theta4-dot is extreme, theta4-ddot vanishes (finite difference
    # of the output angle twice, at theta1-dot = 10 rad/s, independent of the sweep's rates)
    h = 1e-3
    for t1 in (-154.3136, -11.7026):
        th4 = solve(Linkage(5, 6, 8, 2), [t1 - h, t1, t1 + h]).theta[:, 3]
        acc = (th4[2] - 2 * th4[1] + th4[0]) / np.radians(h) ** 2 * np.radians(1.0) * 100.0
        assert abs(acc) < 0.05, (t1, acc)


def test_assembly_modes_are_mirror_images(figs):
    """Mode plus is mode minus with P23 reflected in the diagonal P12-P34 (checked here by
    reflecting, not by solving again), and mode minus is Table I's pose."""
    cap = _text(figs["two-assembly-modes"].caption)
    assert "θ₄ = 20.5445°" in cap  # Table I
    lk = Linkage(5, 6, 8, 2)
    c = config(lk, 45.0, "minus")
    p12, p23, p34 = (np.array(c.point(n)) for n in ("P12", "P23", "P34"))
    u = (p34 - p12) / np.hypot(*(p34 - p12))
    r = p12 + 2 * ((p23 - p12) @ u) * u - (p23 - p12)  # reflection of P23
    theta4_plus = np.degrees(np.arctan2(*(r - p34)[::-1])) % 360.0
    assert "mode plus: θ₁ = 45°" in cap
    assert f"θ₄ = {theta4_plus:.4f}°" in cap
    assert np.hypot(*(r - p12)) == pytest.approx(6.0) and np.hypot(*(r - p34)) == pytest.approx(8)


def test_grashof_classes_and_their_ranges(figs):
    """Each example's class by s + l against p + q, and the crank-rocker's rocking range from
    its two toggle poses (a1 and a2 in line: |P14P23| = a2 -+ a1), by the law of cosines."""
    cap = _text(figs["six-grashof-classes"].caption)
    names = {(2, 5, 4, 6): "crank-rocker", (5, 6, 8, 2): "drag-link",
             (4, 5, 2, 6): "rocker-crank", (5, 2, 4, 6): "double-rocker",
             (7, 13, 8, 16): "triple-rocker", (2, 4, 3, 5): "change-point"}
    for a, cls in names.items():
        s, l = min(a), max(a)
        pq = sum(a) - s - l
        expect = ("triple-rocker" if s + l > pq else "change-point" if s + l == pq else
                  ("crank-rocker", "double-rocker", "rocker-crank", "drag-link")[a.index(s)])
        assert expect == cls
        assert f"{cls} a = ({', '.join(str(x) for x in a)})" in cap
    a1, a2, a3, a4 = 2, 5, 4, 6
    ends = sorted(180 - np.degrees(np.arccos((a4**2 + a3**2 - d**2) / (2 * a4 * a3)))
                  for d in (a2 - a1, a2 + a1))
    assert f"or {ends[0]:.1f}° to {ends[1]:.1f}°" in cap


def test_toggle_poses(figs):
    """The crank-rocker's toggles put the rocker at the ends of its swing: theta4 from the
    triangle P14-P34-P23 with |P14P23| = a2 -+ a1 (law of cosines); the triple-rocker's
    input limit is where cos(theta1) reaches its bound (a2 + a3 = |P12P34|)."""
    cap = _text(figs["toggle-poses"].caption)
    a1, a2, a3, a4 = 2, 5, 4, 6
    for d in (a2 - a1, a2 + a1):
        t4 = 180 - np.degrees(np.arccos((a4**2 + a3**2 - d**2) / (2 * a4 * a3)))
        assert f"θ₄ = {t4:.4f}°" in cap
    b1, b2, b3, b4 = 7, 13, 8, 16  # |P12P34|^2 = b1^2 + b4^2 - 2 b1 b4 cos(theta1) = (b2+b3)^2
    lim = np.degrees(np.arccos((b1**2 + b4**2 - (b2 + b3) ** 2) / (2 * b1 * b4)))
    assert f"input limit θ₁ = {lim:.4f}°" in cap and "dead-centre" in cap
