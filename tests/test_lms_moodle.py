"""Route 2, the LMS-graded pool for Moodle: the XML read by a re-implementation of Moodle's
importer and graded by its numerical rule (test_lms_rules.py): categories, figures, units,
tolerances, self-tests; typical student answers probed; pool variants checked against an
independent loop-closure solution of the givens the question prints; bad input."""

from __future__ import annotations

import html
import json
import math
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from assign_helpers import strong
from test_lms_rules import DE, EN, category_levels, moodle_grade, moodle_import, moodle_validation

from fourbar.assign.moodle import category_path, how_to_type, pool_xml, unit_names
from fourbar.assign.pool import SEAM_TOLERANCES, in_pool_family, pool, pool_links
from fourbar.assign.sets import SETS
from fourbar.assign.variants import draw_variant, link_tables

SEED = strong("lms-moodle")
N = {"velocity": 12, "instant-centres": 6, "extreme-ratios": 6, "acceleration": 6,
     "transmission": 6, "coupler-point": 6, "jerk": 6}


@pytest.fixture(scope="module")
def imported():
    return {name: (pool_xml(ps, "crank-rocker", SEED, N[name]), ps) for name, ps in SETS.items()}


def _parsed(xml: str):
    qs = moodle_import(xml.encode("utf-8"))
    assert all(not isinstance(q, dict) for q in qs)
    return qs


def test_categories_hold_n_variants_of_one_question(imported):
    for name, (xml, ps) in imported.items():
        qs = _parsed(xml)
        assert len(qs) == N[name] * len(ps.questions)
        for q in ps.questions:
            inside = [x for x in qs if x.category == category_path(ps, "crank-rocker", q)]
            assert len(inside) == N[name]
            ctx, levels = category_levels(inside[0].category)
            assert ctx == "$course$" and levels == ["fourbar", f"{name} (crank-rocker)", q.name]
            # N different linkages: the givens differ
            texts = {re.sub(r"<img[^>]*>", "", x.text).split("<strong>")[0] for x in inside}
            assert len(texts) == N[name]
        assert len({x.idnumber for x in qs}) == len(qs)


def test_every_question_shows_its_embedded_figure(imported):
    for xml, _ps in imported.values():
        for q in _parsed(xml):
            refs = re.findall(r'src="@@PLUGINFILE@@/([^"]+)"', q.text)
            assert len(refs) == 1 and set(q.files) == {"/" + refs[0]}
            svg = ET.fromstring(q.files["/" + refs[0]])
            assert svg.tag == "{http://www.w3.org/2000/svg}svg" and len(svg) > 5
            assert q.text_format == "html" and "as drawn" not in q.text


def test_units_declared_and_typing_explained(imported):
    for xml, ps in imported.values():
        by_name = {q.name: q for q in ps.questions}
        for mq in _parsed(xml):
            q = by_name[mq.name.split()[1]]
            if q.unit:
                assert list(mq.units) == list(unit_names(q)) and set(mq.units.values()) == {1.0}
                assert mq.showunits == 0 and mq.unitgradingtype == 0
            else:
                assert mq.units == {} and mq.showunits == 3
            assert html.escape(how_to_type(q)) in mq.text


def test_tolerances_are_the_sheets_and_moodle_applies_them(imported):
    for xml, ps in imported.values():
        by_name = {q.name: q for q in ps.questions}
        for mq in _parsed(xml):
            q = by_name[mq.name.split()[1]]
            [(text, fraction, tol)] = mq.answers
            a = float(text)
            assert fraction == 1.0
            assert tol == pytest.approx(q.tolerance(a), rel=1e-9, abs=1e-12)
            for k, ok in ((0.0, 1.0), (0.999, 1.0), (-0.999, 1.0), (1.001, 0.0), (-1.001, 0.0)):
                assert moodle_grade(mq, repr(a + k * tol)) == ok, (mq.name, k)
            assert moodle_grade(mq, f"{a:.4f}") == 1.0  # the key as the sheets round it


def test_each_question_carries_a_self_test_that_passes(imported):
    n = 0
    for xml, _ps in imported.values():
        for mq in _parsed(xml):
            [c] = [c for c in mq.comments if c.strip().startswith("fourbar-selftest")]
            st = json.loads(c.strip()[len("fourbar-selftest"):])
            assert moodle_grade(mq, st["accept"]) == 1.0
            assert len(st["refuse"]) == 2
            assert all(moodle_grade(mq, x) == 0.0 for x in st["refuse"])
            n += 1
    assert n == sum(N[s] * len(SETS[s].questions) for s in N)


def _probe_question(imported, unit: bool, negative: bool):
    xml, ps = imported["velocity"]
    for mq in _parsed(xml):
        q = ps.question(mq.name.split()[1])
        a = float(mq.answers[0][0])
        if bool(q.unit) == unit and (a < 0) == negative and abs(a) > 0.05:
            return mq, q, a
    raise AssertionError("no such question in the pool")


def test_probe_typical_student_answers(imported):
    """The documented rule (docs/instructors/lms-pool.md): a unit may follow, '-' is read,
    U+2212 and a decimal comma are not (except on a site whose language uses a comma)."""
    mq, q, a = _probe_question(imported, unit=True, negative=False)  # theta4 in degrees
    for typed in (f"{a:.3f}", f"{a:.3f} deg", f"{a:.3f}°", f"{a:.3f} degrees", f" {a:.3f}deg"):
        assert moodle_validation(mq, typed) == "" and moodle_grade(mq, typed) == 1.0, typed
    assert moodle_grade(mq, f"{a - 360:.3f}") == 0.0  # the range [0, 360) is asked for
    comma = f"{a:.3f}".replace(".", ",")
    assert moodle_validation(mq, comma, EN) == "pleaseenteranswerwithoutthousandssep"
    assert moodle_grade(mq, comma, EN) == 0.0
    assert moodle_validation(mq, comma, DE) == "" and moodle_grade(mq, comma, DE) == 1.0
    mq, q, a = _probe_question(imported, unit=False, negative=True)  # a negative ratio
    plain = f"{a:.4f}"
    assert plain.startswith("-") and moodle_grade(mq, plain) == 1.0
    assert moodle_validation(mq, "\u2212" + plain[1:]) == "invalidnumber"
    assert moodle_grade(mq, "\u2212" + plain[1:]) == 0.0
    assert moodle_validation(mq, plain + " rad/s") == "invalidnumbernounit"  # no unit here
    assert "minus key" in mq.text and "decimal comma" in mq.text


def _circle_pose(a, theta1: float, mode: str):
    """The joints from the printed givens by intersecting two circles (an independent
    solution): P12 = a1 (cos t1, sin t1), P34 = (a4, 0), P23 at distance a2 and a3 from them,
    on the side where P12 -> P23 -> P34 turns clockwise for mode minus. Returns (P12, P23)."""
    a1, a2, a3, a4 = a
    bx, by = a1 * math.cos(math.radians(theta1)), a1 * math.sin(math.radians(theta1))
    dx, dy = a4 - bx, -by
    d = math.hypot(dx, dy)
    along = (a2 * a2 - a3 * a3 + d * d) / (2 * d)
    h = math.sqrt(a2 * a2 - along * along)
    for s in (1.0, -1.0):
        cx = bx + along * dx / d - s * h * dy / d
        cy = by + along * dy / d + s * h * dx / d
        turn = (cx - bx) * (0 - cy) - (cy - by) * (a4 - cx)  # cross(P23 - P12, P34 - P23)
        if (turn < 0) == (mode == "minus"):
            return (bx, by), (cx, cy)
    raise AssertionError


def _circle_theta4(a, theta1: float, mode: str) -> float:
    _b, (cx, cy) = _circle_pose(a, theta1, mode)
    return math.degrees(math.atan2(cy, cx - a[3])) % 360.0


def _meet(p, q, r, s):
    """The intersection of the lines pq and rs."""
    d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0])
    t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d
    return p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])


def _givens(text: str):
    a = [float(re.search(rf"a{s} = ([\d.]+)", text).group(1)) for s in "₁₂₃₄"]
    m = re.search(r"θ₁ = ([\d.]+)°, assembly mode (\w+)", text)
    return a, float(m.group(1)), m.group(2)


def test_pool_keys_match_an_independent_solution_of_the_printed_givens(imported):
    xml, ps = imported["velocity"]
    for mq in _parsed(xml):
        a, t1, mode = _givens(mq.text)
        key = float(mq.answers[0][0])
        if mq.name.split()[1] == "theta4":
            assert key == pytest.approx(_circle_theta4(a, t1, mode), abs=1e-7)
        if mq.name.split()[1] == "ratio41":  # central difference of the circle solution
            h = 1e-4
            d = (_circle_theta4(a, t1 + h, mode) - _circle_theta4(a, t1 - h, mode)) / (2 * h)
            assert key == pytest.approx(d, rel=1e-6, abs=1e-8)


def test_instant_centres_keys_match_line_intersections_of_the_printed_givens(imported):
    xml, _ps = imported["instant-centres"]
    for mq in _parsed(xml):
        a, t1, mode = _givens(mq.text)
        b, c = _circle_pose(a, t1, mode)
        o, d = (0.0, 0.0), (a[3], 0.0)
        p13, p24 = _meet(o, d, b, c), _meet(o, b, d, c)  # Aronhold-Kennedy
        want = {"P13_x": p13[0], "P24_x": p24[0], "P24_y": p24[1],
                "ratio41": p13[0] / (p13[0] - a[3])}[mq.name.split()[1]]
        assert float(mq.answers[0][0]) == pytest.approx(want, rel=1e-8, abs=1e-8)


def test_angles_posed_so_that_one_number_in_range_is_right():
    for name in ("velocity", "extreme-ratios"):
        ps = SETS[name]
        for _p, _w, answers, tols in pool(ps, "crank-rocker", SEED, 40):
            for q in ps.questions:
                if q.angle:
                    t = tols[q.name]
                    assert SEAM_TOLERANCES * t <= answers[q.name] <= 360 - SEAM_TOLERANCES * t


def test_pool_family_is_disjoint_from_keyed_variants():
    keyed_lengths = {x for t in link_tables().values() for a in t for x in a}
    assert all((2 * x) % 1 == 0 for x in keyed_lengths)  # keyed: multiples of 0.5
    for kind in ("crank-rocker", "drag-link", "double-rocker"):
        assert pool_links(kind) and all(in_pool_family(a) for a in pool_links(kind))
    for ps in SETS.values():
        for params, *_ in pool(ps, "crank-rocker", SEED, 30):
            assert in_pool_family(params["links"])
        taken: set = set()
        for i in range(30):  # keyed variants, with the very same seed, are never in it
            params, _w = draw_variant(ps, "crank-rocker", SEED, f"s{i:03d}", taken)
            assert not in_pool_family(params["links"])


def test_pool_is_deterministic_and_depends_on_the_seed():
    ps = SETS["acceleration"]
    a = pool_xml(ps, "crank-rocker", SEED, 4)
    assert a == pool_xml(ps, "crank-rocker", SEED, 4)
    assert a != pool_xml(ps, "crank-rocker", strong("another"), 4)


def _cli(args, cwd):
    return subprocess.run([sys.executable, "-m", "fourbar", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


def test_cli_writes_a_private_pool_the_same_bytes_twice(tmp_path):
    seed = tmp_path / "course.seed"
    seed.write_text(SEED + "\n")
    seed.chmod(0o600)
    out = tmp_path / "pool.xml"
    r = _cli(["assignment", "--export", "moodle-pool", "--variants", "3", "--set", "velocity",
              "--seed-file", str(seed), "--out", str(out)], tmp_path)
    assert r.returncode == 0, r.stderr
    first = out.read_bytes()
    assert out.stat().st_mode & 0o777 == 0o600
    assert len(_parsed(first.decode())) == 3 * len(SETS["velocity"].questions)
    r = _cli(["assignment", "--export", "moodle-pool", "--variants", "3", "--set", "velocity",
              "--seed-file", str(seed), "--out", str(out), "--force"], tmp_path)
    assert r.returncode == 0 and out.read_bytes() == first


@pytest.mark.parametrize("extra", [
    ["--variants", "abc"], ["--variants", "0"], ["--variants", "5000"],
    ["--out", "pool.txt"], ["--out", "missing/pool.xml"], ["--set", "all"],
    ["--set", "extreme-ratios", "--kind", "double-rocker"], ["--roster", "r.csv"],
    ["--out", "other.xml", "--force"], ["--out", "other.xml"], ["--no-seed"]])
def test_cli_bad_input_one_line_exit_2(tmp_path, extra):
    seed = tmp_path / "course.seed"
    seed.write_text(SEED + "\n")
    seed.chmod(0o600)
    (tmp_path / "other.xml").write_text("<quiz/>\n")
    args = {"--variants": "3", "--set": "velocity", "--seed-file": str(seed),
            "--out": "pool.xml"}
    flags = []
    it = iter(extra)
    for a in it:
        if a == "--no-seed":
            del args["--seed-file"]
        elif a in ("--force",):
            flags.append(a)
        else:
            args[a] = next(it)
    argv = ["assignment", "--export", "moodle-pool", *[x for kv in args.items() for x in kv],
            *flags]
    r = _cli(argv, tmp_path)
    assert r.returncode == 2, (extra, r.stdout, r.stderr)
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert not (tmp_path / "pool.xml").exists()
    assert (tmp_path / "other.xml").read_text() == "<quiz/>\n"


def test_per_student_export_declares_units_and_wraps_angles_at_the_seam():
    """key/moodle.xml (one quiz per student): units, typing rule, and for an angle whose
    tolerance reaches across 0°/360° the neighbour answer, as `fourbar grade` accepts it."""
    from fourbar.assign.render import MOODLE_HEAD, MOODLE_TAIL, moodle_student
    from fourbar.assign.sets import answers_of

    ps = SETS["velocity"]
    _params, w = draw_variant(ps, "crank-rocker", SEED, "s1", set())
    answers, tols = answers_of(ps, w)
    answers = dict(answers, theta4=359.98)
    xml = MOODLE_HEAD + moodle_student(ps, {"id": "s1"}, w, answers, tols) + MOODLE_TAIL
    assert "one quiz per student" in xml
    qs = moodle_import(xml.encode())
    assert {q.category for q in qs} == {"$course$/fourbar/velocity/s1"}
    th = next(q for q in qs if q.name.endswith("theta4"))
    assert [float(a) for a, _f, _t in th.answers] == pytest.approx([359.98, -0.02], abs=1e-9)
    for typed in ("359.99", "0.01 deg", "359.95°"):
        assert moodle_grade(th, typed) == 1.0, typed
    assert moodle_grade(th, "0.04") == 0.0 and moodle_grade(th, "359.92") == 0.0
    assert "as in the figure on your sheet" in th.text and "minus key" in th.text
    assert list(th.units) == ["°", "deg", "degrees"]
