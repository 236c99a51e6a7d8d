"""PrairieLearn export: each question folder passes infoQuestion.json's schema and
pl-number-input's attributes; server.py, run by a plain Python with the vendored fourbar on the
path (as PrairieLearn runs it with serverFilesCourse), gives for 200 variant seeds per set the
answers fourbar gives and the sheets' tolerances, graded by PrairieLearn's rule
(test_lms_rules.py) with each variant's self-test."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest
from test_lms_rules import PL_NUMBER_INPUT_ATTRIBUTES, pl_correct, pl_info_errors

from fourbar.assign.pool import SEAM_TOLERANCES, in_pool_family
from fourbar.assign.prairielearn import export_files, qid, question_uuid, write_export
from fourbar.assign.sets import SETS, solve_variant
from fourbar.assign.variants import problem_key

SEEDS = 200
KIND = "crank-rocker"

DRIVER = r"""
import importlib.util, json, sys
import fourbar
spec = importlib.util.spec_from_file_location("server", "server.py")
server = importlib.util.module_from_spec(spec)
spec.loader.exec_module(server)
out = []
for seed in range(int(sys.argv[1])):
    data = {"params": {}, "correct_answers": {}, "variant_seed": seed, "options": {}}
    server.generate(data)
    out.append({"params": data["params"], "correct_answers": data["correct_answers"],
                "self_test": server.fourbar_self_test(data)})
print(json.dumps({"fourbar": fourbar.__file__, "variants": out}))
"""


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    out = tmp_path_factory.mktemp("pl") / "course"
    write_export(export_files(list(SETS.values()), KIND), out)
    return out


@pytest.fixture(scope="module")
def runs(course):
    """server.py of every set run for SEEDS seeds in a fresh interpreter whose only way to
    fourbar is the exported serverFilesCourse (PYTHONPATH first, as PrairieLearn's)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env["PYTHONPATH"] = str(course / "serverFilesCourse")
    out = {}
    for name, ps in SETS.items():
        qdir = course / "questions" / qid(ps, KIND)
        r = subprocess.run([sys.executable, "-c", DRIVER, str(SEEDS)], cwd=qdir, env=env,
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        out[name] = json.loads(r.stdout)
    return out


def test_the_subprocess_imports_the_vendored_fourbar(course, runs):
    for r in runs.values():
        assert Path(r["fourbar"]).is_relative_to(course / "serverFilesCourse")


def test_info_json_passes_the_schema_with_a_stable_uuid(course):
    uuids = set()
    for ps in SETS.values():
        info = json.loads((course / "questions" / qid(ps, KIND) / "info.json").read_text())
        assert pl_info_errors(info) == []
        assert info["type"] == "v3" and info["uuid"] == question_uuid(ps, KIND)
        uuids.add(info["uuid"])
    assert len(uuids) == len(SETS)
    assert question_uuid(SETS["velocity"], KIND) == question_uuid(SETS["velocity"], KIND)
    assert question_uuid(SETS["velocity"], KIND) != question_uuid(SETS["velocity"], "drag-link")


class _Elements(HTMLParser):
    def __init__(self):
        super().__init__()
        self.inputs: list[dict] = []

    def handle_starttag(self, tag, attrs):
        if tag == "pl-number-input":
            self.inputs.append(dict(attrs))


def _inputs(course, ps) -> list[dict]:
    p = _Elements()
    p.feed((course / "questions" / qid(ps, KIND) / "question.html").read_text())
    return p.inputs


def test_question_html_uses_pl_number_input_with_the_sheets_tolerance(course):
    for ps in SETS.values():
        inputs = _inputs(course, ps)
        assert [i["answers-name"] for i in inputs] == [q.name for q in ps.questions]
        for i, q in zip(inputs, ps.questions, strict=True):
            assert set(i) <= PL_NUMBER_INPUT_ATTRIBUTES
            assert i["comparison"] == "relabs" and i["rtol"] == "0"
            assert i["atol"] == "{{params.atol." + q.name + "}}"
            assert i.get("suffix", "") == q.unit
        html = (course / "questions" / qid(ps, KIND) / "question.html").read_text()
        assert "{{{params.figure}}}" in html and "{{#params.givens}}" in html


def _render(template: str, params: dict) -> str:
    """The mustache a pl-number-input's attributes use: {{params.a.b}}."""
    def look(m):
        v = params
        for k in m.group(1).split(".")[1:]:
            v = v[k]
        return str(v)
    return re.sub(r"\{\{(params(?:\.[\w]+)+)\}\}", look, template)


def test_server_py_answers_equal_fourbars_for_200_seeds(runs, course):
    for name, ps in SETS.items():
        variants = runs[name]["variants"]
        assert len(variants) == SEEDS
        keys = set()
        inputs = _inputs(course, ps)
        for v in variants:
            params = {k: v["params"]["fourbar"][k] for k in (
                "links", "theta1", "mode", "omega1", "alpha1")}
            assert in_pool_family(params["links"])
            _w, answers, tols = solve_variant(ps, params)
            assert v["correct_answers"] == answers  # the same numbers, bit for bit
            keys.add(problem_key(ps, params))
            for i, q in zip(inputs, ps.questions, strict=True):
                atol = float(_render(i["atol"], v["params"]))
                assert atol == tols[q.name] == q.tolerance(answers[q.name])
                if q.angle:
                    assert SEAM_TOLERANCES * atol <= answers[q.name] <= 360 - SEAM_TOLERANCES * atol
                st = v["self_test"][q.name]
                assert pl_correct(st["accept"], answers[q.name], 0.0, atol) is True
                assert [pl_correct(x, answers[q.name], 0.0, atol) for x in st["refuse"]] == [
                    False, False]
                # the sheets' rule at its edges (PrairieLearn's default rtol 1e-2 would not)
                a = answers[q.name]
                assert pl_correct(repr(a + 0.999 * atol), a, 0.0, atol)
                assert not pl_correct(repr(a + 1.001 * atol), a, 0.0, atol)
        # the seeds give (almost always) different problems; a set unique on its links alone
        # draws from the pool's finite lattice of linkages (about 10^3 per class for the
        # transmission set), where 200 draws repeat a few by the birthday rule
        assert len(keys) >= (0.9 if ps.unique_on == "links" else 0.95) * SEEDS, name


def test_typical_answers_in_prairielearn(runs):
    v = runs["velocity"]["variants"]
    neg = next(x for x in v if x["correct_answers"]["ratio41"] < -0.05)
    a = neg["correct_answers"]["ratio41"]
    atol = float(neg["params"]["atol"]["ratio41"])
    assert pl_correct(f"\u2212{-a:.4f}", a, 0.0, atol) is True  # U+2212 is read
    assert pl_correct(f"{a:.4f}", a, 0.0, atol) is True
    assert pl_correct(f"{a:.4f}".replace(".", ","), a, 0.0, atol) is None  # invalid, retype
    t = v[0]["correct_answers"]["theta4"]
    assert pl_correct(f"{t:.3f} deg", t, 0.0, 0.05) is None


def test_export_is_deterministic_and_replaces_only_its_own(tmp_path):
    a = export_files(list(SETS.values()), KIND)
    assert a == export_files(list(SETS.values()), KIND)
    out = tmp_path / "pl"
    write_export(a, out)
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert {k.as_posix() for k in before} == set(a)
    write_export(a, out, force=True)
    assert {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def _cli(args, cwd):
    return subprocess.run([sys.executable, "-m", "fourbar", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


def test_cli_export_and_bad_input(tmp_path):
    r = _cli(["assignment", "--export", "prairielearn", "--set", "velocity", "--out", "pl"],
             tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "pl/questions/fourbar/velocity-crank-rocker/server.py").is_file()
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine/notes.txt").write_text("keep")
    for argv in (["--out", "pl"], ["--out", "mine", "--force"], ["--set", "nope", "--out", "x"],
                 ["--set", "all", "--kind", "double-rocker", "--out", "x"]):
        r = _cli(["assignment", "--export", "prairielearn", *argv], tmp_path)
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert "Traceback" not in r.stderr
    assert (tmp_path / "mine/notes.txt").read_text() == "keep"
    assert not (tmp_path / "x").exists()
