"""Issue 12.1: a student's sheet must not let anyone measure an answer.

The attacker reads their own sheet as a student would: the SVG's lines, circles and labels
give the joints in pixels; the ground link's known length gives the scale. From them they
recover the drawn pose (theta1, theta4, the coupler's angle), the instant centres P13 and P24
by intersecting the drawn lines (Aronhold-Kennedy), the ratio theta4'/theta1' from P13
(Freudenstein's theorem, Eq. 21), and every answer of the set at the drawn pose. Each answer
must be more than ten times its tolerance from everything recovered (or not recoverable).
"""

from __future__ import annotations

import json
import math
import re

import pytest
from assign_helpers import strong as sk

from fourbar.assign import SETS
from fourbar.assign.sets import solve_variant
from fourbar.cli import main

CASES = [(s, k) for s in SETS for k in SETS[s].kinds[:2]]


def meet(p, q, r, s):
    """Intersection of line pq with line rs (None if parallel)."""
    d1 = (q[0] - p[0], q[1] - p[1])
    d2 = (s[0] - r[0], s[1] - r[1])
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(den) < 1e-12:
        return None
    t = ((r[0] - p[0]) * d2[1] - (r[1] - p[1]) * d2[0]) / den
    return (p[0] + t * d1[0], p[1] + t * d1[1])


def joints_from_svg(svg: str, a4: float) -> dict[str, tuple[float, float]]:
    """The four joints in the linkage's units, measured from the drawing: links are told apart
    by their colour, matched to the colour of their label ``a₁ = ...``."""
    colour_of = {}
    for colour, sub in re.findall(r'<text[^>]*fill="([^"]+)"[^>]*>a([₁₂₃₄]) =', svg):
        colour_of["₁₂₃₄".index(sub) + 1] = colour
    lines = {}
    for x1, y1, x2, y2, colour in re.findall(
            r'<line x1="([-\d.]+)" y1="([-\d.]+)" x2="([-\d.]+)" y2="([-\d.]+)" stroke="([^"]+)"',
            svg):
        lines[colour] = ((float(x1), float(y1)), (float(x2), float(y2)))
    l1, l2, l4 = (lines[colour_of[i]] for i in (1, 2, 4))
    p14 = next(p for p in l1 if p in l4)
    p12 = next(p for p in l1 if p != p14)
    p34 = next(p for p in l4 if p != p14)
    p23 = next(p for p in l2 if p != p12)
    scale = math.dist(p14, p34) / a4
    return {k: ((p[0] - p14[0]) / scale, -(p[1] - p14[1]) / scale)
            for k, p in (("P14", p14), ("P12", p12), ("P23", p23), ("P34", p34))}


def recovered(ps, params, svg: str) -> dict[str, list[float]]:
    """For each question, every value the attacker gets from the drawing."""
    a4 = params["links"][3]
    j = joints_from_svg(svg, a4)
    t1 = math.degrees(math.atan2(j["P12"][1], j["P12"][0])) % 360.0
    t4 = math.degrees(math.atan2(j["P23"][1], j["P23"][0] - a4)) % 360.0
    coupler = math.degrees(math.atan2(j["P23"][1] - j["P12"][1],
                                      j["P23"][0] - j["P12"][0])) % 360.0
    p13 = meet(j["P14"], j["P34"], j["P12"], j["P23"])
    p24 = meet(j["P14"], j["P12"], j["P34"], j["P23"])
    ratio = p13[0] / (p13[0] - a4) if p13 and abs(p13[0] - a4) > 1e-9 else math.nan
    out: dict[str, list[float]] = {q.name: [] for q in ps.questions}
    if "theta1" in ps.given:  # the set's answers at the drawn pose, by the library itself
        try:
            _, at_drawn, _ = solve_variant(ps, dict(params, theta1=round(t1)))
            for q in ps.questions:
                out[q.name].append(at_drawn[q.name])
        except Exception:  # noqa: BLE001 - an unreachable pose is nothing recovered
            pass
    for q in ps.questions:
        if q.angle:
            out[q.name] += [t1, t4, coupler]
        elif not q.unit:
            out[q.name].append(ratio)
    for name, v in (("P13_x", p13[0] if p13 else math.nan),
                    ("P24_x", p24[0] if p24 else math.nan),
                    ("P24_y", p24[1] if p24 else math.nan)):
        if name in out:
            out[name].append(v)
    return out


@pytest.fixture(scope="module")
def sheets(tmp_path_factory):
    base = tmp_path_factory.mktemp("leak")
    got = {}
    for set_name, kind in CASES:
        d = base / f"{set_name}-{kind}"
        assert main(["assignment", "--count", "8", "--seed", sk(f"leak-{set_name}"), "--out",
                     str(d), "--set", set_name, "--kind", kind]) == 0
        key = json.loads((d / "key" / "answers.json").read_text(encoding="utf-8"))
        got[set_name, kind] = [(e, (d / (e["sheet"] + ".html")).read_text(encoding="utf-8"))
                               for e in key]
    return got


@pytest.mark.parametrize("case", CASES, ids=[f"{s}-{k}" for s, k in CASES])
def test_no_answer_can_be_measured_from_a_sheet(sheets, case):
    ps = SETS[case[0]]
    for entry, page in sheets[case]:
        svg = page[page.index("<svg"):page.index("</svg>")]
        found = recovered(ps, entry["params"], svg)
        for q in ps.questions:
            ans, tol = entry["answers"][q.name], entry["tolerances"][q.name]
            for v in found[q.name]:
                if not math.isfinite(v):
                    continue  # not recoverable
                d = abs(math.remainder(v - ans, 360.0)) if q.angle else abs(v - ans)
                assert d > 10 * tol, (entry["id"], q.name, ans, v, tol)


def test_the_attack_works_on_a_figure_to_scale():
    """The same measurement on a drawing of the student's own pose recovers the answers (so
    the test above would catch a figure that leaks)."""
    from fourbar.assign.figure import linkage_svg

    ps = SETS["instant-centres"]
    w, answers, tols = solve_variant(ps, ps.default)
    found = recovered(ps, w.params, linkage_svg(w))
    for q in ps.questions:
        ans = answers[q.name]
        assert min(abs(v - ans) for v in found[q.name] if math.isfinite(v)) < 10 * tols[q.name]


def test_sheet_says_what_its_figure_shows(sheets):
    for case, entries in sheets.items():
        for entry, page in entries:
            assert "drawn at another input angle" in page or "schematic" in page, case
            # the arc is labelled θ₁ but never with the student's own value
            svg = page[page.index("<svg"):page.index("</svg>")]
            assert f"θ₁ = {entry['params']['theta1']:g}°" not in svg


def test_schematic_when_no_pose_is_safe(monkeypatch):
    """If no other pose is far enough from every answer, the sheet gets a fixed schematic that
    does not depend on the student's linkage at all, and says so."""
    from fourbar.assign import figure

    ps = SETS["velocity"]
    w, answers, _ = solve_variant(ps, ps.default)
    monkeypatch.setattr(figure, "figure_pose", lambda *a: None)
    svg, caption = figure.sheet_figure(ps, w, answers)
    other, _ = figure.sheet_figure(ps, solve_variant(ps, dict(ps.default, theta1=80.0))[0],
                                   answers)
    assert "schematic" in caption and "θ₁ =" not in svg
    assert svg == other  # the same drawing whatever the pose
