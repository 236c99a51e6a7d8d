"""fourbar.assign and ``fourbar assignment``: problem sets, keyed variants, output, bad input.

Answers are checked against the paper's printed numbers (Tables I and III of Hayes et al. 2021)
and, for drawn variants, against an independent computation written here from the geometry:
circle intersection for the pose, central finite differences for rates and accelerations,
line intersections for the instant centres, dense sampling for the extreme ratios.
"""

from __future__ import annotations

import json
import math
import os
import re
import time
from pathlib import Path

import numpy as np
import pytest
from assign_helpers import strong as sk

from fourbar import Linkage, analyze
from fourbar.assign import SETS, exercise
from fourbar.assign.sets import solve_variant
from fourbar.assign.variants import KeyedStream, draw_variant, problem_key
from fourbar.cli import main

# -- an independent solver (geometry only) ------------------------------------------------------


def pose(a, t1_deg, mode):
    """B = P12 and C = P23 by intersecting circles; mode from the orientation of P12-P23-P34."""
    a1, a2, a3, a4 = a
    t1 = np.radians(t1_deg)
    b = np.stack([a1 * np.cos(t1), a1 * np.sin(t1)], -1)
    p34 = np.array([a4, 0.0])
    d = p34 - b
    L = np.hypot(d[..., 0], d[..., 1])
    along = (a2**2 - a3**2 + L**2) / (2 * L)
    h = np.sqrt(a2**2 - along**2)
    u = d / L[..., None]
    perp = np.stack([-u[..., 1], u[..., 0]], -1)
    out = []
    for s in (1.0, -1.0):
        c = b + along[..., None] * u + s * h[..., None] * perp
        cross = (c[..., 0] - b[..., 0]) * (p34[1] - c[..., 1]) - (c[..., 1] - b[..., 1]) * (
            p34[0] - c[..., 0])
        out.append((c, cross))
    want = -1.0 if mode == "minus" else 1.0
    c = np.where((np.sign(out[0][1]) == want)[..., None], out[0][0], out[1][0])
    return b, c


def theta4(a, t1_deg, mode):
    _, c = pose(a, t1_deg, mode)
    return np.degrees(np.arctan2(c[..., 1], c[..., 0] - a[3]))


def d_theta4(a, t1, mode, h=1e-4):
    """dtheta4/dtheta1 by a central difference (degrees cancel)."""
    hi, lo = theta4(a, t1 + h, mode), theta4(a, t1 - h, mode)
    return ((hi - lo + 180.0) % 360.0 - 180.0) / (2 * h)


def meet(p, q, r, s):
    """Intersection of line pq with line rs."""
    d1, d2 = np.subtract(q, p), np.subtract(s, r)
    den = d1[0] * d2[1] - d1[1] * d2[0]
    t = ((r[0] - p[0]) * d2[1] - (r[1] - p[1]) * d2[0]) / den
    return (p[0] + t * d1[0], p[1] + t * d1[1])


# -- the book's exercises against the paper -----------------------------------------------------


def answers(name):
    return {q["name"]: q["answer"] for q in exercise(name)["questions"]}


def test_velocity_exercise_matches_table_I():
    ans = answers("velocity")
    # Table I: theta4 = 20.5445 deg; theta4'/theta1' = d_P13P14/d_P13P34 (Eq. 21) with
    # d_P13P14 = -32.4571 and d_P13P34 = a4 + d_P13P14
    assert ans["theta4"] == pytest.approx(20.5445, abs=5e-5)
    assert ans["ratio41"] == pytest.approx(-32.4571 / (2 - 32.4571), abs=1e-5)
    assert ans["omega4"] == pytest.approx(10 * ans["ratio41"], rel=1e-12)
    # theta3'/theta1' and theta2'/theta1' by finite differences of the loop closure
    a = (5.0, 6.0, 8.0, 2.0)
    b, c = pose(a, np.array([45.0 - 1e-4, 45.0 + 1e-4]), "minus")
    t2 = np.degrees(np.arctan2(c[:, 1] - b[:, 1], c[:, 0] - b[:, 0])) - np.array([45 - 1e-4,
                                                                                  45 + 1e-4])
    assert ans["ratio21"] == pytest.approx((t2[1] - t2[0]) / 2e-4, abs=1e-6)
    t4 = theta4(a, np.array([45.0 - 1e-4, 45.0 + 1e-4]), "minus")
    assert ans["ratio31"] == pytest.approx((t4[1] - t4[0]) / 2e-4 - 1 - ans["ratio21"], abs=1e-6)


def test_centre_exercise_matches_table_I():
    ans = answers("instant-centres")
    # d_P13P14 = -32.4571: P13 is 32.4571 to the right of P14 on the ground line
    assert ans["P13_x"] == pytest.approx(32.4571, abs=5e-5)
    # d_P24P12 = 6.6954 along the line of a1 (at 45 degrees through P14)
    p12 = (5 * math.cos(math.pi / 4), 5 * math.sin(math.pi / 4))
    assert math.hypot(p12[0] - ans["P24_x"], p12[1] - ans["P24_y"]) == pytest.approx(
        6.6954, abs=5e-5)
    assert ans["P24_x"] == pytest.approx(ans["P24_y"], abs=1e-12)
    assert ans["ratio41"] == pytest.approx(32.4571 / 30.4571, abs=1e-5)


def test_extreme_exercise_matches_table_III():
    ans = answers("extreme-ratios")
    # Table III: (thetadot4/thetadot1)_2 = 1.7411 at -11.7026 deg, _1 = 0.7014 at -154.3136 deg
    # (driver angles in (-180, 180], as the table prints them and the notation page states)
    assert ans["ratio_max"] == pytest.approx(1.7411, abs=5e-5)
    assert ans["theta1_max"] == pytest.approx(-11.7026, abs=5e-5)
    assert ans["ratio_min"] == pytest.approx(0.7014, abs=5e-5)
    assert ans["theta1_min"] == pytest.approx(-154.3136, abs=5e-5)


def test_acceleration_exercise_by_finite_differences():
    ans = answers("acceleration")
    a, w1, h = (5.0, 6.0, 8.0, 2.0), 10.0, 1e-5
    t = np.degrees(w1 * h * np.array([-1.0, 0.0, 1.0])) + 45.0
    t4 = np.unwrap(np.radians(theta4(a, t, "minus")))
    assert ans["omega4"] == pytest.approx((t4[2] - t4[0]) / (2 * h), rel=1e-7)
    assert ans["alpha4"] == pytest.approx((t4[2] - 2 * t4[1] + t4[0]) / h**2, rel=1e-4)


def test_exercise_shape_and_steps():
    for name, ps in SETS.items():
        ex = exercise(name)
        assert ex["lecture"].startswith("lectures/0") and ex["set"] == name
        assert [q["name"] for q in ex["questions"]] == [q.name for q in ps.questions]
        assert ex["steps"] and all(isinstance(s, str) and s for s in ex["steps"])
        assert all("{" not in q["prompt"] for q in ex["questions"])
        assert json.dumps(ex, allow_nan=False)


@pytest.mark.parametrize("set_name", list(SETS))
def test_book_exercise_editions(set_name):
    from fourbar.assign.book import exercise_markdown

    student = exercise_markdown(set_name)
    teacher = exercise_markdown(set_name, solutions=True, figure=False)
    assert "<svg" in student and "<svg" not in teacher
    text = student.split("<svg")[0] + student.split("</svg>")[1]
    for q in exercise(set_name)["questions"]:
        v = q["answer"]
        assert f"{v:.4f}" in teacher
        assert f"{v:.4f}" not in text and f"{v:.2f}" not in text
        assert q["prompt"] in student.replace("\\", "")


def test_unknown_set():
    from fourbar import FourbarError
    with pytest.raises(FourbarError, match="unknown set"):
        exercise("nope")


# -- keyed variants -----------------------------------------------------------------------------


def test_keyed_stream_is_hmac_of_seed_and_label():
    import hashlib
    import hmac

    s = KeyedStream("seed", "label")
    d = hmac.new(b"seed", b"fourbar-assign/1\0label\0" + (0).to_bytes(8, "big"),
                 hashlib.sha256).digest()
    assert s.below(2**64) == int.from_bytes(d[:8], "big")
    assert KeyedStream("seed", "label").below(1000) == KeyedStream("seed", "label").below(1000)


def draws(set_name, kind, n, seed="s"):
    ps = SETS[set_name]
    taken: set = set()
    return ps, [draw_variant(ps, kind, seed, f"id{i}", taken) for i in range(n)]


@pytest.mark.parametrize("set_name", list(SETS))
def test_variants_are_nice_distinct_and_regular(set_name):
    ps = SETS[set_name]
    for kind in ps.kinds:
        _, vs = draws(set_name, kind, 40)
        keys = set()
        for params, _w in vs:
            a = params["links"]
            assert all(x * 2 == int(x * 2) and 1 <= x <= 12 for x in a)
            assert params["theta1"] == int(params["theta1"]) and 0 <= params["theta1"] < 360
            assert Linkage(*a).grashof == kind == params["kind"]
            st = analyze(Linkage(*a), params["theta1"], mode=params["mode"])
            assert st.flags == []
            assert abs(math.sin(math.radians(st.theta[3]))) >= math.sin(math.radians(20)) - 1e-12
            keys.add(problem_key(ps, params))
        assert len(keys) == len(vs)


def test_variants_reproducible_and_keyed():
    _, v1 = draws("velocity", "crank-rocker", 20, seed="alpha")
    _, v2 = draws("velocity", "crank-rocker", 20, seed="alpha")
    _, v3 = draws("velocity", "crank-rocker", 20, seed="beta")
    assert [p for p, _ in v1] == [p for p, _ in v2]
    assert sum(p == q for (p, _), (q, _) in zip(v1, v3, strict=True)) <= 1
    # a student's variant does not depend on who else is on the roster
    ps = SETS["velocity"]
    alone = draw_variant(ps, "crank-rocker", "alpha", "id7", set())[0]
    assert alone == v1[7][0]


@pytest.mark.parametrize("kind", ["crank-rocker", "double-rocker", "triple-rocker"])
def test_drawn_answers_independently(kind):
    """Answers of drawn variants against the geometry-only solver above."""
    for set_name in ("velocity", "instant-centres", "acceleration"):
        ps, vs = draws(set_name, kind, 12, seed=f"ind-{kind}")
        for params, _w in vs:
            a, t1, mode = params["links"], params["theta1"], params["mode"]
            _, ans, tols = solve_variant(ps, params)
            r41 = d_theta4(a, t1, mode)
            b, c = (tuple(x) for x in pose(a, t1, mode))
            if "theta4" in ans:
                assert ans["theta4"] == pytest.approx(theta4(a, t1, mode) % 360, abs=1e-9)
            if "ratio41" in ans:
                assert ans["ratio41"] == pytest.approx(r41, rel=1e-6, abs=1e-8)
            if "omega4" in ans:
                assert ans["omega4"] == pytest.approx(params["omega1"] * r41, rel=1e-6, abs=1e-8)
            if "P13_x" in ans:
                assert ans["P13_x"] == pytest.approx(meet(b, c, (0, 0), (1, 0))[0], rel=1e-9)
                p24 = meet((0, 0), b, (a[3], 0), c)
                assert (ans["P24_x"], ans["P24_y"]) == pytest.approx(p24, rel=1e-9, abs=1e-9)
            if "alpha4" in ans:
                w1, al1, h = params["omega1"], params["alpha1"], 1e-5
                tt = np.array([-h, 0.0, h])
                t4 = np.unwrap(np.radians(theta4(a, t1 + np.degrees(w1 * tt + al1 * tt**2 / 2),
                                                 mode)))
                scale = 1 + abs(ans["alpha4"])
                assert ans["alpha4"] == pytest.approx((t4[2] - 2 * t4[1] + t4[0]) / h**2,
                                                      abs=2e-4 * scale)
            assert all(tols[q] > 0 for q in tols)


def test_extreme_ratios_by_dense_sampling():
    ps, vs = draws("extreme-ratios", "crank-rocker", 6, seed="ext")
    _, vd = draws("extreme-ratios", "drag-link", 6, seed="ext")
    for params, _w in vs + vd:
        a, mode = params["links"], params["mode"]
        _, ans, _ = solve_variant(ps, params)
        grid = np.arange(0.0, 360.0, 0.01)
        r = d_theta4(a, grid, mode, h=1e-4)
        i, j = int(np.argmax(r)), int(np.argmin(r))
        assert ans["ratio_max"] == pytest.approx(r[i], abs=1e-6)
        assert ans["ratio_min"] == pytest.approx(r[j], abs=1e-6)
        assert abs(math.remainder(ans["theta1_max"] - grid[i], 360)) < 0.02
        assert abs(math.remainder(ans["theta1_min"] - grid[j], 360)) < 0.02


# -- the command --------------------------------------------------------------------------------


ROSTER = (
    'id,name,email\n'
    's001,"O\'Brien, Ann ""Annie""",ann@example.org\n'
    's002,Zoë Ωmega-Łukasz 李,z@example.org\n'
    'ü/é 3,"<script>alert(1)</script> *x* | y",x@example.org\n'
    'S004,"Comma, Quote "" and\nnewline",q@example.org\n'
)


def write(p: Path, text: str | bytes) -> Path:
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8")
    return p


def run(args, capsys):
    code = main([str(x) for x in args])
    out, err = capsys.readouterr()
    return code, out, err


def tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_assignment_outputs(tmp_path, capsys):
    roster = write(tmp_path / "r.csv", ROSTER)
    out = tmp_path / "hw"
    code, stdout, err = run(["assignment", "--roster", roster, "--seed", sk("k1"), "--out", out],
                            capsys)
    assert code == 0 and err == "" and "4 students" in stdout
    files = tree(out)
    key = json.loads(files["key/answers.json"])
    assert [e["id"] for e in key] == ["s001", "s002", "ü/é 3", "S004"]
    assert key[1]["roster"]["name"] == "Zoë Ωmega-Łukasz 李"
    for e in key:
        assert set(e["params"]) >= {"links", "theta1", "mode"}
        assert set(e["answers"]) == {q.name for q in SETS["velocity"].questions}
        stem = e["sheet"]
        md = files[f"{stem}.md"].decode()
        html = files[f"{stem}.html"].decode()
        assert "<svg" in md and "<svg" in html and "</html>" in html
        text = md.split("<svg")[0] + md.split("</svg>")[1]
        # the tolerance rules ("Accepted within 0.05° ...") are not answers
        text = re.sub(r"Accepted within [^.]*(\.\d+[^.]*)*\.", "", text)
        for v in e["answers"].values():
            for s in (f"{v:.4f}", f"{v:.3f}", f"{v:.2f}"):
                assert s not in text, (stem, s)
        svg_text = " ".join(html[html.index("<svg"):html.index("</svg>")].split("<text")[1:])
        for v in e["answers"].values():
            assert f"{v:.2f}" not in svg_text

        assert "src=" not in html and "@import" not in html and "url(http" not in html
        assert all(h.startswith("#") for h in re.findall(r'href="([^"]*)"', html))
    # names are escaped, never markup
    sheet = files[key[2]["sheet"] + ".html"].decode()
    assert "<script>" not in sheet and "&lt;script&gt;" in sheet
    assert "/" not in key[2]["sheet"].split("/", 1)[1]
    assert {"key/solutions.md", "key/solutions.html", "key/moodle.xml", "key/gradebook.csv",
            "key/submissions-template.csv"} <= set(files)
    import xml.etree.ElementTree as ET

    quiz = ET.fromstring(files["key/moodle.xml"])
    qs = quiz.findall("question[@type='numerical']")
    assert len(qs) == 4 * 5
    cats = [c.text for c in quiz.findall("question[@type='category']/category/text")]
    assert cats[2] == "$course$/fourbar/velocity/ü//é 3"
    first = qs[0]
    assert float(first.find("answer/text").text) == pytest.approx(
        key[0]["answers"]["theta4"], rel=1e-9)
    assert float(first.find("answer/tolerance").text) == pytest.approx(0.05)
    import csv
    import io

    rows = list(csv.DictReader(io.StringIO(files["key/gradebook.csv"].decode())))
    assert rows[3]["name"] == 'Comma, Quote " and\nnewline'
    assert float(rows[0]["ratio41"]) == pytest.approx(key[0]["answers"]["ratio41"], rel=1e-9)
    sol = files["key/solutions.md"].decode()
    assert all(e["id"].replace("/", "") in sol.replace("\\", "").replace("/", "") for e in key)


def test_same_seed_same_bytes(tmp_path, capsys):
    roster = write(tmp_path / "r.csv", ROSTER)
    for set_name in SETS:
        outs = []
        for i in range(2):
            out = tmp_path / f"{set_name}-{i}"
            code, _, _ = run(["assignment", "--roster", roster, "--seed", sk("same"), "--out", out,
                              "--set", set_name, "--kind", "drag-link"], capsys)
            assert code == 0
            outs.append(tree(out))
        assert outs[0] == outs[1]
        assert len(outs[0]) == 2 * 4 + 6 + 1  # sheets, key, manifest
    a = tmp_path / "c1"
    b = tmp_path / "c2"
    run(["assignment", "--count", 25, "--seed", sk("x"), "--out", a], capsys)
    run(["assignment", "--count", 25, "--seed", sk("y"), "--out", b], capsys)
    assert tree(a)["key/answers.json"] != tree(b)["key/answers.json"]


BAD_ROSTERS = {
    "empty": (b"", "empty"),
    "blank": (b"\n \n", "empty"),
    "no-id": (b"name,email\nA,a@x\n", "no 'id' column"),
    "header-only": (b"id,name\n", "no rows"),
    "duplicate": (b"id,name\ns1,A\ns2,B\ns1,C\n", "line 4: duplicate id 's1' (first on line 2)"),
    "empty-id": (b"id,name\ns1,A\n,B\n", "line 3: empty id"),
    "ragged": (b"id,name\ns1,A,extra\n", "line 2: 3 fields"),
    "latin1": ("id,name\ns1,Zo\u00eb\n".encode("latin-1"), "line 2: not UTF-8"),
    "binary": (b"\x89PNG\r\n\x1a\n\x00\x00", "not UTF-8"),
}


@pytest.mark.parametrize("case", list(BAD_ROSTERS))
def test_bad_roster(tmp_path, capsys, case):
    data, msg = BAD_ROSTERS[case]
    roster = write(tmp_path / "r.csv", data)
    out = tmp_path / "hw"
    code, stdout, err = run(["assignment", "--roster", roster, "--seed", sk("k"), "--out", out],
                            capsys)
    assert code == 2
    assert err.count("\n") == 1 and msg in err and "Traceback" not in err, err
    assert sorted(os.listdir(tmp_path)) == ["r.csv"]


def test_seed_file_and_header_case(tmp_path, capsys):
    (tmp_path / "seed.txt").write_text(sk("secret words") + "\n", encoding="utf-8")
    roster = write(tmp_path / "r.csv", "\ufeffID,name\ns1,A\ns2,B\n")  # BOM, upper-case ID
    a, b = tmp_path / "a", tmp_path / "b"
    assert run(["assignment", "--roster", roster, "--seed-file", tmp_path / "seed.txt",
                "--out", a], capsys)[0] == 0
    assert run(["assignment", "--roster", roster, "--seed", sk("secret words"), "--out", b],
               capsys)[0] == 0
    assert tree(a) == tree(b)
    code, _, err = run(["assignment", "--roster", roster, "--seed-file", tmp_path / "no.txt",
                        "--out", tmp_path / "c"], capsys)
    assert code == 2 and "--seed-file" in err and not (tmp_path / "c").exists()


def test_missing_roster(tmp_path, capsys):
    code, _, err = run(["assignment", "--roster", tmp_path / "nope.csv", "--seed", sk("k"), "--out",
                        tmp_path / "hw"], capsys)
    assert code == 2 and "no such file" in err and err.count("\n") == 1
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("extra, msg", [
    (["--count", "0"], "--count"),
    (["--count", "many"], "--count"),
    (["--count", "3", "--kind", "pentagon"], "--kind"),
    (["--count", "3", "--kind", "change-point"], "--kind"),
    (["--count", "3", "--set", "statics"], "--set"),
    (["--count", "3", "--set", "extreme-ratios", "--kind", "double-rocker"], "--kind"),
    (["--count", "3", "--seed", ""], "--seed"),
])
def test_bad_options(tmp_path, capsys, extra, msg):
    args = ["assignment", "--seed", sk("k"), "--out", tmp_path / "hw", *extra]
    code, _, err = run(args, capsys)
    assert code == 2 and msg in err and err.count("\n") == 1, err
    assert os.listdir(tmp_path) == []


def test_usage_errors_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["assignment", "--seed", sk("k"), "--out", str(tmp_path / "hw")])  # no roster/count
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        main(["assignment", "--roster", "r.csv", "--count", "3", "--seed", sk("k"), "--out",
              str(tmp_path / "hw")])
    assert exc.value.code == 2
    assert os.listdir(tmp_path) == []


def test_out_dir_rules(tmp_path, capsys):
    out = tmp_path / "hw"
    out.mkdir()
    (out / "old.txt").write_text("keep")
    code, _, err = run(["assignment", "--count", 3, "--seed", sk("k"), "--out", out], capsys)
    assert code == 2 and "--force" in err and (out / "old.txt").exists()
    code, _, _ = run(["assignment", "--count", 3, "--seed", sk("k"), "--out", out, "--force"],
                     capsys)
    # --force replaces only what the tool wrote: a file of the instructor's stays (12.8)
    assert code == 0 and (out / "old.txt").read_text() == "keep"
    assert (out / "key/answers.json").exists()
    assert sorted(os.listdir(tmp_path)) == ["hw"]  # no temporary directories left
    code, _, err = run(["assignment", "--count", 3, "--seed", sk("k"), "--out",
                        tmp_path / "no" / "such" / "dir"], capsys)
    assert code == 2 and "parent directory" in err


def test_progress_counter(tmp_path, capsys):
    code, _, err = run(["assignment", "--count", 60, "--seed", sk("k"), "--out", tmp_path / "hw",
                        "--progress"], capsys)
    assert code == 0 and "written 60/60 students" in err
    code, _, err = run(["assignment", "--count", 60, "--seed", sk("k"), "--out", tmp_path / "h2"],
                       capsys)
    assert err == ""  # not a terminal: quiet unless asked


@pytest.mark.slow
def test_benchmark_1000_students(tmp_path, capsys):
    t = time.perf_counter()
    code, _, _ = run(["assignment", "--count", 1000, "--seed", sk("bench"), "--out",
                      tmp_path / "hw"], capsys)
    elapsed = time.perf_counter() - t
    assert code == 0
    assert len(json.loads((tmp_path / "hw/key/answers.json").read_text())) == 1000
    assert len(list((tmp_path / "hw/students").iterdir())) == 2000
    # the time is measured by scripts/bench.py (no timing asserts in tests)
    print(f"1000 students: {elapsed:.1f} s")
