"""Issue 12.2-12.10: grading bypasses, weak seeds, formula injection, publishing the key, ids,
and the safety of the data (atomic replacement, fault injection, bounded and checked reads)."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import stat
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from assign_helpers import strong as sk

from fourbar.assign import build
from fourbar.assign.grading import angle_error, check_value
from fourbar.assign.render import number
from fourbar.assign.safety import (
    SEED_PREFIX,
    check_seed,
    csv_cell,
    find_key_files,
    printable,
    seed_bits,
)
from fourbar.cli import main
from fourbar.errors import FourbarError

ROOT = Path(__file__).resolve().parents[1]


def run(args, capsys):
    code = main([str(x) for x in args])
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(code, out, err):
    assert code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err, err


def tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def make(out: Path, capsys, n=4, seed="t", extra=()):
    code, o, e = run(["assignment", "--count", n, "--seed", sk(seed), "--out", out, *extra],
                     capsys)
    assert code == 0, e
    return json.loads((out / "key" / "answers.json").read_text(encoding="utf-8"))


def subs_file(path: Path, entries, value) -> Path:
    names = list(entries[0]["answers"])
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["id", *names])
    for e in entries:
        wr.writerow([e["id"], *(value(e, q, e["answers"][q]) for q in names)])
    path.write_text(buf.getvalue(), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def hw(tmp_path_factory):
    d = tmp_path_factory.mktemp("hw") / "hw"
    assert main(["assignment", "--count", "6", "--seed", sk("hw"), "--out", str(d)]) == 0
    return d, json.loads((d / "key" / "answers.json").read_text(encoding="utf-8"))


# -- 12.2 grading bypass ------------------------------------------------------------------------


@pytest.mark.parametrize("trick", ["1e300", repr(360.0 * 2**60), "-1e308", "1.7e308", "inf",
                                   "nan", "1e7", repr(360.0 * 2**40)])
def test_huge_or_non_finite_answers_are_wrong(hw, tmp_path, capsys, trick):
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1], lambda e, q, v: trick)
    code, out, err = run(["grade", "--key", key, subs, "--json"], capsys)
    assert code == 0 and "Traceback" not in err
    for r in json.loads(out):
        assert r["score"] == 0, (trick, r)


def test_angle_comparison_is_exact():
    # x = answer + k turns is the same angle, exactly, up to the bound
    ans = 20.544512345678
    for k in (1, -3, 100, 2000):
        assert check_value(ans + 360.0 * k, ans, 0.05, True)[0]
    assert angle_error(ans + 360.0, ans) == pytest.approx(0.0, abs=1e-12)
    assert not check_value(ans + 0.06, ans, 0.05, True)[0]
    assert not check_value(360.0 * 2**60, 0.0, 0.05, True)[0]
    assert check_value(-1e308, 1.0, 0.1, False) == (False, None)


def test_key_with_absurd_values_is_refused(tmp_path, capsys):
    for bad in ([{"id": "a", "set": "velocity", "answers": {"theta4": -1e308},
                  "tolerances": {"theta4": 0.05}}],
                [{"id": "a", "set": "velocity", "answers": {"theta4": 10.0},
                  "tolerances": {"theta4": 400.0}}]):
        key = tmp_path / "k.json"
        key.write_text(json.dumps(bad), encoding="utf-8")
        subs = tmp_path / "s.csv"
        subs.write_text("id,theta4\na,1.7e308\n", encoding="utf-8")
        one_line_error(*run(["grade", "--key", key, subs], capsys))


# -- 12.3 weak seeds ----------------------------------------------------------------------------


@pytest.mark.parametrize("seed", ["s", "   ", "4711", "term 2025 secret", "a" * 64,
                                  "abababababababababababababab",
                                  "correct horse battery staple", "  " + "x" * 30])
def test_weak_seeds_are_refused(tmp_path, capsys, seed):
    code, out, err = run(["assignment", "--count", 2, "--seed", seed, "--out", tmp_path / "o"],
                         capsys)
    one_line_error(code, out, err)
    assert "--new-secret" in err and not (tmp_path / "o").exists()
    (tmp_path / "seed").write_text(seed + "\n", encoding="utf-8")
    code, out, err = run(["assignment", "--count", 2, "--seed-file", tmp_path / "seed", "--out",
                          tmp_path / "o"], capsys)
    one_line_error(code, out, err)
    assert "--new-secret" in err


def test_missing_seed_says_how_to_make_one(tmp_path, capsys):
    code, out, err = run(["assignment", "--count", 2, "--out", tmp_path / "o"], capsys)
    one_line_error(code, out, err)
    assert "--new-secret" in err


def test_new_secret_file(tmp_path, capsys):
    f = tmp_path / "course.seed"
    code, out, _ = run(["assignment", "--new-secret", f], capsys)
    assert code == 0 and str(f) in out
    assert stat.S_IMODE(f.stat().st_mode) == 0o600
    seed = f.read_text(encoding="ascii").splitlines()[0]
    assert seed.startswith(SEED_PREFIX) and seed_bits(seed) >= 256
    assert check_seed(seed) == seed
    before = f.read_bytes()
    one_line_error(*run(["assignment", "--new-secret", f], capsys))  # never overwritten
    assert f.read_bytes() == before
    link = tmp_path / "link"
    link.symlink_to(tmp_path / "elsewhere")
    one_line_error(*run(["assignment", "--new-secret", link], capsys))
    assert not (tmp_path / "elsewhere").exists()
    g = tmp_path / "other.seed"
    assert run(["assignment", "--new-secret", g], capsys)[0] == 0
    assert g.read_text().splitlines()[0] != seed  # random
    out_dir = tmp_path / "hw"
    code, _, err = run(["assignment", "--count", 2, "--seed-file", f, "--out", out_dir], capsys)
    assert code == 0, err
    assert sorted(os.listdir(tmp_path)) == ["course.seed", "hw", "link", "other.seed"]


def test_help_examples_use_a_seed_file(capsys):
    with pytest.raises(SystemExit):
        main(["assignment", "--help"])
    text = capsys.readouterr().out
    examples = text[text.index("examples:"):]
    assert "--new-secret" in examples and "--seed-file" in examples
    assert "--seed " not in examples and "--seed s" not in examples


# -- 12.4 formula injection ---------------------------------------------------------------------

EVIL = ["=HYPERLINK(\"http://x\",\"y\")", "+1+2", "-2+3", "@SUM(A1)", "\tx", " =1+1",
        "\uff1dcmd", "\rx"]


def test_csv_cells_are_neutralised_numbers_kept():
    for s in EVIL:
        assert csv_cell(s).startswith("'"), s
    assert csv_cell(-1.5) == "-1.5" and csv_cell(0) == "0" and csv_cell("-1.5") == "-1.5"
    assert csv_cell("Ana") == "Ana" and csv_cell("") == ""


def test_every_csv_written_is_safe(tmp_path, capsys):
    roster = tmp_path / "r.csv"
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n", quoting=csv.QUOTE_ALL)
    wr.writerow(["id", "name", "email"])
    for i, s in enumerate(EVIL):
        wr.writerow([f"s{i}" if i % 2 else f"=s{i}", s, "@" + s])
    roster.write_text(buf.getvalue(), encoding="utf-8")
    out = tmp_path / "hw"
    assert run(["assignment", "--roster", roster, "--seed", sk("csv"), "--out", out],
               capsys)[0] == 0
    entries = json.loads((out / "key/answers.json").read_text(encoding="utf-8"))
    subs = subs_file(tmp_path / "s.csv", entries, lambda e, q, v: repr(v))
    marks = tmp_path / "marks.csv"
    assert run(["grade", "--key", out / "key/answers.json", subs, "--csv", marks], capsys)[0] == 0
    negative = 0
    for f in (out / "key/gradebook.csv", out / "key/submissions-template.csv", marks):
        rows = list(csv.reader(io.StringIO(f.read_text(encoding="utf-8"))))
        for row in rows[1:]:
            for cell in row:
                if cell[:1] in ("=", "+", "-", "@", "\t", "\r", "\uff1d") or cell.lstrip()[:1] \
                        in ("=",):
                    float(cell)  # only a plain number may start so
                    negative += cell.startswith("-")
    assert negative > 0  # negative answers stay numbers in the gradebook
    gb = list(csv.DictReader(io.StringIO((out / "key/gradebook.csv").read_text())))
    for row, e in zip(gb, entries, strict=True):
        for q, v in e["answers"].items():
            assert float(row[q]) == pytest.approx(v, rel=1e-9, abs=1e-12)
        assert row["id"].lstrip("'") == e["id"]


# -- 12.5 the key must not be published ---------------------------------------------------------


def site_project(tmp_path: Path, config: str = "site_name: t\n") -> Path:
    root = tmp_path / "course"
    (root / "docs").mkdir(parents=True)
    (root / "lectures").mkdir()
    (root / "mkdocs.yml").write_text(config, encoding="utf-8")
    return root


@pytest.mark.parametrize("where", ["docs/hw1", "lectures/hw", "site/hw", "site-instructor/x",
                                   "docs", "book/hw", "out/hw"])
def test_out_inside_the_site_is_refused(tmp_path, capsys, where):
    root = site_project(tmp_path, "site_name: t\ndocs_dir: book\nsite_dir: 'out'\n")
    for d in ("book", "out", "site", "site-instructor"):
        (root / d).mkdir(exist_ok=True)
    code, out, err = run(["assignment", "--count", 2, "--seed", sk("p"), "--out",
                          root / where], capsys)
    one_line_error(code, out, err)
    assert "site" in err
    assert find_key_files(root) == []


def test_out_beside_the_site_is_fine(tmp_path, capsys):
    root = site_project(tmp_path)
    make(root / "hw1", capsys)
    assert find_key_files(root / "docs") == []


def test_find_key_files(tmp_path, capsys):
    out = tmp_path / "hw"
    make(out, capsys)
    seed = tmp_path / "s.seed"
    run(["assignment", "--new-secret", seed], capsys)
    found = {p.relative_to(tmp_path).as_posix() for p in find_key_files(tmp_path)}
    assert found == {"hw/.fourbar-manifest.json", "hw/key/answers.json", "hw/key/gradebook.csv",
                     "hw/key/moodle.xml", "hw/key/solutions.html", "hw/key/solutions.md",
                     "s.seed"}
    # a copied key file is found wherever it is, under any name
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "notes.txt").write_bytes((out / "key/moodle.xml").read_bytes())
    assert find_key_files(tmp_path / "docs") == [tmp_path / "docs" / "notes.txt"]
    # what the site's on_files hook calls on the files it would publish
    from fourbar.assign.safety import key_files_among

    everything = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert key_files_among(everything) == sorted(find_key_files(tmp_path))
    assert key_files_among(p for p in everything if "students" in p.parts) == []


def test_the_books_own_sources_hold_no_key():
    for d in ("docs", "lectures"):
        assert find_key_files(ROOT / d) == []


# -- 12.6 ids, terminals, permissions, Moodle XML -----------------------------------------------


@pytest.mark.parametrize("sid", ["a\x0bb", "/abs", ".hidden", "x\x1b[31m", "a\u202eb", "b\x00",
                                 " lead"])
def test_bad_ids_are_refused_at_roster_load(tmp_path, capsys, sid):
    roster = tmp_path / "r.csv"
    roster.write_bytes(b"id,name\n" + f'"{sid}",N\nok,M\n'.encode())
    code, out, err = run(["assignment", "--roster", roster, "--seed", sk("i"), "--out",
                          tmp_path / "o"], capsys)
    if sid == " lead":  # surrounding spaces are trimmed, as before
        assert code == 0
        return
    one_line_error(code, out, err)
    assert "\x1b" not in err and "\x0b" not in err and not (tmp_path / "o").exists()


def test_moodle_xml_is_well_formed(tmp_path, capsys):
    roster = tmp_path / "r.csv"
    roster.write_text('id,name\n"a/b",X\n"<q&\'""x>",Y\n李,Z\n"x//y",W\n', encoding="utf-8")
    out = tmp_path / "hw"
    assert run(["assignment", "--roster", roster, "--seed", sk("m"), "--out", out],
               capsys)[0] == 0
    root = ET.parse(out / "key/moodle.xml").getroot()
    cats = [c.text for c in root.iter("text") if c.text and c.text.startswith("$course$")]
    assert cats == ["$course$/fourbar/velocity/a//b", "$course$/fourbar/velocity/<q&'\"x>",
                    "$course$/fourbar/velocity/李", "$course$/fourbar/velocity/x////y"]


def test_key_files_are_private(hw):
    d = hw[0]
    assert stat.S_IMODE((d / "key").stat().st_mode) == 0o700
    for f in (d / "key").iterdir():
        assert stat.S_IMODE(f.stat().st_mode) == 0o600, f
    assert stat.S_IMODE((d / "students").stat().st_mode) == 0o755


def test_grade_prints_ids_without_escapes(hw, tmp_path, capsys):
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1], lambda e, q, v: repr(v))
    subs.write_text(subs.read_text() + "\x1b]0;pwned\x07\x1b[2J,1,2,3,4,5\n", encoding="utf-8")
    code, out, err = run(["grade", "--key", key, subs], capsys)
    assert code == 0
    assert "\x1b" not in out + err and "\x07" not in out + err
    assert "1 id(s) of the submissions not in the key" in err and "\\x1b" in err
    assert printable("a\x1bb") == "a\\x1bb"


# -- 12.7 replacing DIR: old or new, never neither ----------------------------------------------


def test_second_rename_failing_keeps_the_old_output(tmp_path, capsys, monkeypatch):
    out = tmp_path / "hw"
    make(out, capsys, seed="old")
    before = tree(out)
    monkeypatch.setattr(build, "exchange", None)  # the two-rename fallback
    real = os.rename
    calls = []

    def flaky(a, b):
        calls.append((a, b))
        if len(calls) == 2:
            raise OSError(5, "Input/output error")
        return real(a, b)

    monkeypatch.setattr(os, "rename", flaky)
    code, o, e = run(["assignment", "--count", 4, "--seed", sk("new"), "--out", out, "--force"],
                     capsys)
    one_line_error(code, o, e)
    assert len(calls) == 3  # target -> backup, (new -> target fails), backup -> target
    assert tree(out) == before
    assert sorted(os.listdir(tmp_path)) == ["hw"]


def test_exchange_failing_keeps_the_old_output(tmp_path, capsys, monkeypatch):
    out = tmp_path / "hw"
    make(out, capsys, seed="old")
    before = tree(out)

    def broken(a, b):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(build, "exchange", broken)
    one_line_error(*run(["assignment", "--count", 4, "--seed", sk("new"), "--out", out,
                         "--force"], capsys))
    assert tree(out) == before and sorted(os.listdir(tmp_path)) == ["hw"]


def test_exchange_replaces_in_one_step(tmp_path, capsys):
    out = tmp_path / "hw"
    make(out, capsys, seed="old")
    new = tmp_path / "ref"
    make(new, capsys, seed="new")
    make(out, capsys, seed="new", extra=["--force"])
    assert tree(out) == tree(new) and sorted(os.listdir(tmp_path)) == ["hw", "ref"]


KILLER = textwrap.dedent("""
    import os, signal, sys
    from fourbar.assign import build, render
    mode, target, seed = sys.argv[1], sys.argv[2], sys.argv[3]
    if mode == "mid-write":
        real_sheet = render.sheet
        n = [0]
        def sheet(*a, **k):
            n[0] += 1
            if n[0] == 3:
                os.kill(os.getpid(), signal.SIGKILL)
            return real_sheet(*a, **k)
        render.sheet = sheet
    else:  # between the two renames of the fallback
        build.exchange = None
        real_rename = os.rename
        n = [0]
        def rename(a, b):
            n[0] += 1
            if n[0] == 2:
                os.kill(os.getpid(), signal.SIGKILL)
            return real_rename(a, b)
        os.rename = rename
    from fourbar.cli import main
    main(["assignment", "--count", "5", "--seed", seed, "--out", target, "--force"])
""")


@pytest.mark.parametrize("mode", ["mid-write", "between-renames"])
def test_sigkill_leaves_old_or_new(tmp_path, capsys, mode):
    out = tmp_path / "hw"
    make(out, capsys, seed="old")
    before = tree(out)
    p = subprocess.run([sys.executable, "-c", KILLER, mode, str(out), sk("new")],
                       capture_output=True, timeout=120, cwd=ROOT)
    assert p.returncode == -9
    leftovers = [n for n in os.listdir(tmp_path) if n != "hw"]
    assert leftovers  # the killed run left its temporary tree behind
    if mode == "mid-write":
        assert tree(out) == before  # the previous output, intact
    else:
        assert not out.exists()  # killed between the renames: the next run restores it
        assert build.recover(out)
        capsys.readouterr()
        assert tree(out) == before
    # the next run cleans up and says so
    code, _, err = run(["assignment", "--count", 5, "--seed", sk("new"), "--out", out,
                        "--force"], capsys)
    assert code == 0 and (mode == "between-renames" or "interrupted run" in err)
    assert sorted(os.listdir(tmp_path)) == ["hw"]
    assert len(json.loads((out / "key/answers.json").read_text())) == 5


# -- 12.8 never overwrite an input or the key; --force removes only the tool's files ------------


def test_grade_csv_never_overwrites_inputs_or_keys(hw, tmp_path, capsys):
    d, entries = hw
    key = d / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", entries, lambda e, q, v: repr(v))
    other = tmp_path / "notes.txt"
    other.write_text("mine\n")
    saved = {p: p.read_bytes() for p in (key, subs, other, d / "key/gradebook.csv")}
    for target in (key, subs, other, d / "key/gradebook.csv", d / "marks.csv",
                   d / "students" / "m.csv"):
        one_line_error(*run(["grade", "--key", key, subs, "--csv", target], capsys))
    assert {p: p.read_bytes() for p in saved} == saved
    assert not (d / "marks.csv").exists()
    marks = tmp_path / "marks.csv"
    assert run(["grade", "--key", key, subs, "--csv", marks], capsys)[0] == 0
    assert run(["grade", "--key", key, subs, "--csv", marks], capsys)[0] == 0  # its own file


def test_grade_csv_directory_message(hw, tmp_path, capsys):
    # issue 22: the is-a-directory check of commands/grade.py
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1], lambda e, q, v: repr(v))
    (tmp_path / "d").mkdir()
    code, out, err = run(["grade", "--key", key, subs, "--csv", tmp_path / "d"], capsys)
    one_line_error(code, out, err)
    assert "is a directory" in err


def test_force_removes_only_what_the_tool_wrote(tmp_path, capsys):
    out = tmp_path / "hw"
    out.mkdir()
    roster = out / "roster.csv"
    roster.write_text("id\nann\nbob\ncid\n", encoding="utf-8")
    code, _, err = run(["assignment", "--roster", roster, "--seed", sk("f"), "--out", out,
                        "--force"], capsys)
    assert code == 0, err
    (out / "notes").mkdir()
    (out / "notes" / "todo.txt").write_text("x")
    roster.write_text("id\nann\nbob\n", encoding="utf-8")  # cid left the course
    code, _, err = run(["assignment", "--roster", roster, "--seed", sk("f"), "--out", out,
                        "--force"], capsys)
    assert code == 0, err
    assert roster.read_text() == "id\nann\nbob\n" and (out / "notes/todo.txt").exists()
    assert sorted(os.listdir(out / "students")) == ["ann.html", "ann.md", "bob.html", "bob.md"]


def test_force_refuses_to_replace_a_file_it_did_not_write(tmp_path, capsys):
    out = tmp_path / "hw"
    (out / "key").mkdir(parents=True)
    (out / "key" / "answers.json").write_text("my own notes")
    one_line_error(*run(["assignment", "--count", 2, "--seed", sk("f"), "--out", out,
                         "--force"], capsys))
    assert (out / "key" / "answers.json").read_text() == "my own notes"


# -- 12.9 bounded, validated reads --------------------------------------------------------------


def bad_key(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "k.json"
    p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize("case", ["400-digits", "5000-digits", "deep", "deep-object",
                                  "huge-float", "nan", "wrong-shape", "bad-id", "str-tol"])
def test_crafted_keys_fail_cleanly(tmp_path, capsys, case):
    good = {"id": "a", "set": "velocity", "answers": {"theta4": 10.0},
            "tolerances": {"theta4": 0.05}}
    text = {
        "400-digits": json.dumps([good]).replace("10.0", "9" * 400),
        "5000-digits": json.dumps([good]).replace("10.0", "9" * 5000),
        "deep": "[" * 100000 + "]" * 100000,
        "deep-object": '{"a":' * 50000 + "1" + "}" * 50000,
        "huge-float": json.dumps([good]).replace("10.0", "1e999"),
        "nan": json.dumps([good]).replace("10.0", "NaN"),
        "wrong-shape": json.dumps([{"id": "a", "answers": [1, 2]}]),
        "bad-id": json.dumps([dict(good, id="a\x0bb")]),
        "str-tol": json.dumps([dict(good, tolerances={"theta4": "0.05"})]),
    }[case]
    key = bad_key(tmp_path, text)
    subs = tmp_path / "s.csv"
    subs.write_text("id,theta4\na,10\n", encoding="utf-8")
    one_line_error(*run(["grade", "--key", key, subs], capsys))


@pytest.mark.parametrize("what", ["key", "roster", "submissions", "seed"])
def test_devices_and_fifos_fail_cleanly(hw, tmp_path, what):
    """/dev/zero (endless) and a FIFO without a writer (a read would block forever)."""
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1], lambda e, q, v: repr(v))
    for bad in ("/dev/zero", str(fifo)):
        args = {
            "key": ["grade", "--key", bad, str(subs)],
            "submissions": ["grade", "--key", str(key), bad],
            "roster": ["assignment", "--roster", bad, "--seed", sk("d"), "--out",
                       str(tmp_path / "o")],
            "seed": ["assignment", "--count", "2", "--seed-file", bad, "--out",
                     str(tmp_path / "o")],
        }[what]
        p = subprocess.run([sys.executable, "-m", "fourbar", *args], capture_output=True,
                           text=True, timeout=60, cwd=ROOT)
        assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
        assert "Traceback" not in p.stderr and not (tmp_path / "o").exists()


def test_corrupt_manifest_fails_cleanly(tmp_path, capsys):
    out = tmp_path / "hw"
    make(out, capsys)
    (out / ".fourbar-manifest.json").write_text("[" * 10000)
    one_line_error(*run(["assignment", "--count", 2, "--seed", sk("t"), "--out", out,
                         "--force"], capsys))


# -- 12.10 unknown ids, exact zeros ---------------------------------------------------------------


def test_unknown_ids_do_not_stop_grading(hw, tmp_path, capsys):
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1], lambda e, q, v: repr(v))
    subs.write_text(subs.read_text() + "intruder,1,2,3,4,5\nother,1,1,1,1,1\n",
                    encoding="utf-8")
    code, out, err = run(["grade", "--key", key, subs, "--json"], capsys)
    assert code == 0
    res = json.loads(out)
    assert all(r["score"] == r["max"] for r in res) and len(res) == len(hw[1])
    assert "2 id(s)" in err and "intruder" in err and "other" in err


def test_exact_zeros_are_written_as_0(hw, tmp_path, capsys):
    assert number(7.27562991e-17) == "0" and number(-0.0) == "0" and number(1.5) == "1.5"
    key = hw[0] / "key" / "answers.json"
    subs = subs_file(tmp_path / "s.csv", hw[1],
                     lambda e, q, v: repr(v + 360.0) if q == "theta4" else repr(v))
    code, out, _ = run(["grade", "--key", key, subs, "--json"], capsys)
    assert code == 0
    for r in json.loads(out):
        assert r["questions"]["theta4"]["error"] == 0 and r["score"] == r["max"]


# -- issue 22 survivors ---------------------------------------------------------------------------


def test_slack_for_printed_digits():
    """grading.py: the 1e-9 relative slack. 0.4 - 0.3 is 0.10000000000000003 in binary, just
    over a tolerance of 0.1; the value printed to 10 digits must be accepted."""
    assert (0.4 - 0.3) > 0.1
    assert check_value(0.4, 0.3, 0.1, False)[0]
    ans, tol = 1.23456789012345, 0.002
    assert check_value(float(f"{ans + tol:.10g}"), ans, tol, False)[0]
    assert not check_value(ans + tol * 1.001, ans, tol, False)[0]


def test_mirror_images_are_the_same_problem():
    """variants.py problem_key: reflecting in the ground line maps theta1 -> -theta1 and
    swaps the assembly mode; both are one problem, and the same angle in the other mode is
    not."""
    from fourbar import Linkage, analyze
    from fourbar.assign.sets import SETS as S
    from fourbar.assign.variants import problem_key

    ps = S["velocity"]
    links = [5.0, 6.0, 8.0, 2.0]
    a = problem_key(ps, {"links": links, "theta1": 30.0, "mode": "minus"})
    b = problem_key(ps, {"links": links, "theta1": 330.0, "mode": "plus"})
    c = problem_key(ps, {"links": links, "theta1": 30.0, "mode": "plus"})
    assert a == b and a != c
    # and the mirror really is one: the same ratios, theta4 mirrored
    s1, s2 = analyze(Linkage(*links), 30.0, 1, "minus"), analyze(Linkage(*links), 330.0, 1, "plus")
    assert s1.ratios[4, 1] == pytest.approx(s2.ratios[4, 1], rel=1e-12)
    assert math.remainder(s1.theta[4] + s2.theta[4], 360.0) == pytest.approx(0.0, abs=1e-9)


def test_check_seed_rejects_spaces_around():
    with pytest.raises(FourbarError):
        check_seed(" " + sk("x"))


# -- issue 10: the assignments go through the public API ----------------------------------------


def test_assign_imports_only_the_public_api():
    """Every module of fourbar.assign imports from fourbar only the public package, its errors,
    the book's palette (plain data), the store's atomic file write and fourbar.assign itself;
    the few kernel functions it needs come through fourbar.assign.kernel, the one documented
    door."""
    import ast

    # palette and svg_a11y: plain data and string work, no plotting library, no kinematics;
    # store: files only (an atomic write), no kinematics either
    allowed = {"fourbar", "fourbar.errors", "fourbar.content.palette", "fourbar.content.svg_a11y",
               "fourbar.store"}
    for path in sorted((ROOT / "fourbar" / "assign").glob("*.py")):
        if path.name == "kernel.py":
            continue
        tree_ = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree_):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module] if isinstance(node, ast.ImportFrom) and node.module
                     else [])
            for n in names:
                if n.split(".")[0] == "fourbar":
                    assert n in allowed or n.startswith("fourbar.assign"), (path.name, n)


# -- item 8: many students, drawn in parallel, the same bytes ---------------------------------


def test_parallel_drawing_gives_the_same_bytes(tmp_path, monkeypatch):
    """Workers draw each student's first acceptable variants ignoring the others; the parent
    settles collisions in roster order. With a coarse problem key (the input link's length
    only: many collisions, some students needing a variant beyond the first three) the output
    must be byte-identical to the sequential loop's."""
    from fourbar.assign import variants
    from fourbar.assign.roster import count_roster
    from fourbar.assign.sets import SETS as S

    monkeypatch.setattr(variants, "problem_key", lambda ps, p: (p["links"][0], p["mode"]))
    ps, table = S["velocity"], count_roster(30)
    build.generate(ps, table, sk("par"), "crank-rocker", tmp_path / "one", workers=1)
    build.generate(ps, table, sk("par"), "crank-rocker", tmp_path / "two", workers=2)
    assert tree(tmp_path / "one") == tree(tmp_path / "two")
    keys = [(e["params"]["links"][0], e["params"]["mode"])
            for e in json.loads((tmp_path / "one/key/answers.json").read_text())]
    assert len(set(keys)) == len(keys) == 30  # collisions were settled
