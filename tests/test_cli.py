"""The command line: the paper's numbers, JSON shape, and one-line errors with status 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from fourbar.cli import main


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fourbar", *args], capture_output=True, text=True)


def test_analyze_json_table1(capsys):
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "45", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"theta", "v", "ratios", "icv", "omega", "alpha", "mode", "grashof"}
    assert out["theta"]["2"] == pytest.approx(308.0304, abs=5e-5)  # Table I
    assert out["ratios"]["4/1"] == pytest.approx(1.0657, abs=5e-5)  # Eq. (30)
    assert len(out["ratios"]) == 12
    assert set(out["icv"]) == {"P12", "P13", "P14", "P23", "P24", "P34"}
    assert out["mode"] == "minus" and out["grashof"] == "drag-link"
    assert out["omega"]["1"] == 1.0 and out["alpha"]["1"] == 0.0


def test_analyze_eq23(capsys):
    assert main(["analyze", "7", "13", "8", "16", "--theta1", "60", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ratios"]["4/1"] == pytest.approx(0.6974, abs=5e-5)


def test_both_modes_reachable(capsys):
    seen = set()
    for mode in ("minus", "plus"):
        args = ["analyze", "5", "6", "8", "2", "--theta1", "45", "--mode", mode, "--json"]
        assert main(args) == 0
        out = json.loads(capsys.readouterr().out)
        seen.add(round(out["theta"]["4"], 6))
        assert out["mode"] == mode
    assert len(seen) == 2


def test_nulls_at_infinity(capsys):
    # theta1 = 180: v1 is infinite -> null; P13 at infinity at a unit-ratio pose -> null
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "180", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["v"]["1"] is None
    # at theta1 = 180 P12 = (-5, 0) lies on the ground line, so P13 = P12 and Eq. (21) gives
    # d_P13P14 / d_P13P34 = 5 / 7 exactly
    assert out["ratios"]["4/1"] == pytest.approx(5 / 7, rel=1e-12)


def test_extrema_json(capsys):
    assert main(["extrema", "5", "6", "8", "2", "--omega1", "10", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    m = next(m for m in out["modes"] if m["mode"] == "minus")
    assert {round(e["theta1"], 4) for e in m["ratio_extrema"]} == {-154.3136, -11.7026}
    assert {round(e["theta1"], 4) for e in m["alpha4_extrema"]} == {12.3685, -39.4289}
    assert {round(e["theta1"], 4) for e in m["unit_ratio"]} == {-71.79, 54.9004}


@pytest.mark.parametrize(
    "args",
    [
        ["analyze", "5", "6", "8", "nan", "--theta1", "45"],
        ["analyze", "5", "6", "8", "inf", "--theta1", "45"],
        ["analyze", "5", "six", "8", "2", "--theta1", "45"],
        ["analyze", "0", "6", "8", "2", "--theta1", "45"],
        ["analyze", "1", "1", "10", "1", "--theta1", "45"],
        ["analyze", "7", "13", "8", "16", "--theta1", "170"],
        ["analyze", "5", "6", "8", "2", "--theta1", "45", "--mode", "sideways"],
        ["analyze", "5", "6", "8", "2"],
        ["analyze", "5", "6", "8", "2", "--theta1", "45", "--omega1", "nan"],
        ["extrema", "5", "6", "8", "-2"],
        ["extrema", "5", "6", "8", "2", "--omega1", "0"],
        ["extrema", "1e308", "1e308", "1e308", "1e308"],
        ["analyze", "5", "6", "8", "-inf", "--theta1", "45"],
        ["analyze", "2", "5", "5", "2", "--theta1", "0"],
        ["analyze", "5", "6", "8", "2", "--theta4", "20", "--omega1", "3"],
        ["analyze", "5", "6", "8", "2", "--theta1", "45", "--omega1", "1e200"],
        ["assignment", "--count", "2", "--seed", "s", "--out", "/proc/fourbar-no"],
        ["nonsense"],
        [],
    ],
)
def test_bad_input_one_line_exit_2(args):
    r = run(*args)
    assert r.returncode == 2, r.stderr
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "Traceback" not in r.stderr


def test_help_teaches():
    r = run("analyze", "--help")
    assert r.returncode == 0
    assert "velocity ratios" in r.stdout and "examples:" in r.stdout
    r = run("--help")
    assert "conventions:" in r.stdout and "analyze" in r.stdout and "extrema" in r.stdout


def test_negative_numbers_in_any_notation(capsys):
    assert main(["analyze", "5", "6", "8", "2", "--theta1", "-1e2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["theta"]["1"] == pytest.approx(260.0)


@pytest.mark.parametrize("bad", ["1_000", "-1_0", "\u0661\u0662", "x" * 100_000])
def test_numbers_are_plain_ascii_and_errors_short(bad):
    """Issue 13.7: underscores refused with or without a sign, Arabic-Indic digits refused, a
    huge bad number not echoed whole."""
    r = run("analyze", "5", "6", "8", "2", "--theta1", bad)
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and len(r.stderr) < 300, r.stderr[:300]


def test_tiny_angle_prints_no_warning():
    r = run("analyze", "3", "3", "3", "3", "--theta2", "1e-320", "--json")
    assert r.returncode == 0 and r.stderr == ""


def test_omega_options_agree_or_are_refused(capsys):
    """Issue 22: the --omega1/--omega check, both outcomes."""
    base = ["analyze", "5", "6", "8", "2", "--theta1", "45", "--json"]
    assert main(base + ["--omega1", "3", "--omega", "3"]) == 0
    assert json.loads(capsys.readouterr().out)["omega"]["1"] == 3.0
    r = run(*base, "--omega1", "3", "--omega", "4")
    assert r.returncode == 2 and "disagree" in r.stderr
