"""One notation where a reader sees it (issue 15): no rate written with a prime.

Read, with the detector of ``test_notation_detector.py``, everything a student or an instructor
meets:

* every page of both built editions (prose, attributes, the TeX of every formula, the inline
  SVG figures) and every SVG file the site ships (the figures, opened full size);
* the explorer as built: the string literals of its script and the labels of its data;
* the student sheets and the instructor's keys and worked solutions that ``fourbar
  assignment`` writes for a small roster, for every problem set;
* the ``--help`` of ``fourbar`` and of every subcommand, and the output of each command on the
  paper's example.

A string found in a file owned elsewhere is listed in :data:`ELSEWHERE` with the file that
prints it: the test then xfails and names them; any other primed rate fails it. When the owner
fixes the string, its entry goes (an entry that is no longer found fails the test, so the list
cannot go stale).
"""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from assign_helpers import strong
from site_fixtures import BuiltSite, cold_site, shared_build
from test_notation_detector import html_primes, js_primes, primes

ELSEWHERE: dict[tuple[str, str], str] = {
    # (surface, primed token): the file that writes it. Empty: every surface is clean; an
    # entry goes here only while a string in a file owned elsewhere waits for its fix.
}


def _check(found: dict[str, list[str]], surfaces: set[str] | None = None) -> None:
    """``found``: primed tokens per surface. Fail on a token not known to be elsewhere, and on
    a known entry of one of ``surfaces`` (default: those in ``found``) that is no longer found;
    xfail naming the known ones that are."""
    surfaces = set(found) if surfaces is None else surfaces
    ours = sorted(f"{s}: {t}" for s, toks in found.items() for t in toks
                  if (s, t) not in ELSEWHERE)
    assert not ours, f"rates written with a prime: {ours}"
    gone = sorted((s, t) for (s, t) in ELSEWHERE if s in surfaces and t not in found.get(s, []))
    assert not gone, f"fixed, remove from ELSEWHERE: {gone}"
    seen = sorted({(s, t) for s, toks in found.items() for t in toks})
    if seen:
        pytest.xfail("primed rates in files owned elsewhere: "
                     + "; ".join(f"{t} in {s} ({ELSEWHERE[s, t]})" for s, t in seen))


# -- the built site, both editions ----------------------------------------------------------------


@pytest.fixture(scope="module")
def public_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def instructor_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return shared_build(tmp_path_factory, "site-instructor", FOURBAR_EDITION="instructor",
                        FOURBAR_SITE_CACHE="0")


def _site_pages(site: Path) -> dict[str, list[str]]:
    """Primed rates per shipped page and figure: every HTML page but the theme's search index
    pages, every SVG file."""
    found: dict[str, list[str]] = {}
    files = [*site.rglob("*.html"), *site.rglob("*.svg")]
    assert len(files) > 20, files
    for path in sorted(files):
        rel = path.relative_to(site).as_posix()
        hits = html_primes(path.read_text(encoding="utf-8"))
        if hits:
            found[rel] = hits
    return found


@pytest.mark.slow
@pytest.mark.parametrize("edition", ["public", "instructor"])
def test_site_writes_no_rate_with_a_prime(edition: str, request: pytest.FixtureRequest) -> None:
    site = request.getfixturevalue(f"{edition}_site").path
    pages = {s for (s, _) in ELSEWHERE if s.endswith(".html")}
    _check(_site_pages(site), surfaces=pages)


@pytest.mark.slow
def test_site_pages_are_read(public_site: BuiltSite) -> None:
    """The reader sees what the detector reads: a lecture's rates (typeset TeX) and a figure's
    labels (SVG text) are among the strings it collects."""
    from test_notation_detector import _Reader

    r = _Reader()
    r.feed((public_site.path / "lectures" / "03-velocity" / "index.html")
           .read_text(encoding="utf-8"))
    assert any("\\dot\\theta" in t for t in r.tex)
    assert any("θ" in t for t in r.text)
    svgs = sorted((public_site.path).rglob("*.svg"))
    assert svgs
    r = _Reader()
    r.feed(svgs[0].read_text(encoding="utf-8"))
    assert r.svg or r.text


# -- the explorer, as built ----------------------------------------------------------------------


@pytest.mark.slow
def test_explorer_labels(public_site: BuiltSite) -> None:
    scripts = sorted(public_site.path.glob("assets/explorer/*.js"))
    data = sorted(public_site.path.glob("assets/explorer/*.json"))
    assert scripts, "the built site has no explorer script"
    found: dict[str, list[str]] = {}
    for js in scripts:
        hits = js_primes(js.read_text(encoding="utf-8"))
        if hits:
            found[js.name] = hits

    def strings(x: object) -> list[str]:
        if isinstance(x, str):
            return [x]
        if isinstance(x, dict):
            return [s for k, v in x.items() for s in (strings(k) + strings(v))]
        if isinstance(x, list):
            return [s for v in x for s in strings(v)]
        return []

    for d in data:
        hits = [p for s in strings(json.loads(d.read_text(encoding="utf-8"))) for p in primes(s)]
        if hits:
            found[d.name] = hits
    _check(found, surfaces={"explorer.js"})


# -- student sheets, keys and worked solutions ---------------------------------------------------


@pytest.fixture(scope="module")
def assignments(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from fourbar.assign.sets import SETS

    base = tmp_path_factory.mktemp("notation-assign")
    seed = base / "course.seed"
    seed.write_text(strong("notation") + "\n", encoding="utf-8")
    seed.chmod(0o600)
    roster = base / "roster.csv"
    with roster.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "name"])
        for sid, name in (("s001", "Ada"), ("s002", "Ben"), ("s003", "Cai")):
            w.writerow([sid, name])
    for name in SETS:
        out = base / name
        proc = subprocess.run(
            [sys.executable, "-m", "fourbar", "assignment", "--roster", str(roster),
             "--seed-file", str(seed), "--out", str(out), "--set", name],
            capture_output=True, text=True, timeout=600, check=False)
        assert proc.returncode == 0, proc.stderr
    return base


def test_sheets_keys_and_worked_solutions(assignments: Path) -> None:
    found: dict[str, list[str]] = {}
    files = [p for p in sorted(assignments.rglob("*")) if p.is_file()
             and p.suffix in (".md", ".html", ".svg", ".json", ".xml", ".csv", ".txt")]
    kinds = {p.suffix for p in files}
    assert {".md", ".html", ".json"} <= kinds, kinds
    for p in files:
        text = p.read_text(encoding="utf-8")
        hits = html_primes(text) if p.suffix in (".html", ".svg", ".xml") else primes(text)
        if hits:
            found[p.relative_to(assignments).as_posix()] = hits
    assert found == {}, f"rates written with a prime: {found}"


def test_sheets_use_the_lectures_names() -> None:
    """The worked solutions name the velocity basis as Lecture 3 does (m1, n2, m4) and the
    absolute coupler angle phi2, and give a driver angle in (-180, 180] (the notation page)."""
    from fourbar.assign.sets import exercise

    vel = " ".join(exercise("velocity")["steps"])
    assert "m₁ = a₂a₃ sin θ₃" in vel and "m₄ = a₁a₂ sin θ₂" in vel and "n₁" not in vel
    acc = " ".join(exercise("acceleration")["steps"])
    assert "φ₂" in acc and "ψ" not in acc
    ext = exercise("extreme-ratios")
    theta1 = {q["name"]: q["answer"] for q in ext["questions"]}
    # Table III: the ratio extremes of (5, 6, 8, 2), mode minus, at -11.7026 and -154.3136 deg
    assert theta1["theta1_max"] == pytest.approx(-11.7026, abs=5e-5)
    assert theta1["theta1_min"] == pytest.approx(-154.3136, abs=5e-5)
    assert "−11.7026°" in " ".join(ext["steps"]) or "-11.7026°" in " ".join(ext["steps"])


# -- the command line ----------------------------------------------------------------------------


def _cli(*args: str) -> str:
    env = {**os.environ, "LC_ALL": "C", "LANG": "C"}
    env.pop("PYTHONIOENCODING", None)
    proc = subprocess.run([sys.executable, "-m", "fourbar", *args], capture_output=True,
                          text=True, encoding="utf-8", timeout=600, check=False, env=env)
    assert proc.returncode == 0, (args, proc.stderr)
    return proc.stdout


def _subcommands() -> list[str]:
    from fourbar.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sorted(sub.choices)


def test_every_subcommand_is_read() -> None:
    assert {"analyze", "extrema", "verify", "assignment", "grade"} <= set(_subcommands())


def test_top_level_help_states_the_dot() -> None:
    out = _cli("--help")  # under the C locale: Python still writes UTF-8
    assert "θ̇i" in out and "θ̈i" in out and primes(out) == []


@pytest.mark.parametrize("command", _subcommands())
def test_help_of_every_subcommand(command: str) -> None:
    surface = f"cli {command} --help"
    _check({surface: primes(_cli(command, "--help"))})


@pytest.mark.parametrize("surface, args", [
    ("cli analyze", ("analyze", "5", "6", "8", "2", "--theta1", "45", "--omega1", "10")),
    ("cli extrema", ("extrema", "5", "6", "8", "2", "--omega1", "10")),
    ("cli verify", ("verify",)),
])
def test_output_of_the_commands(surface: str, args: tuple[str, ...]) -> None:
    _check({surface: primes(_cli(*args))})


def test_notes_of_analyze() -> None:
    """A parallelogram's pose has the coupler parallel to the ground and a1 parallel to a3:
    ``analyze`` prints the P13- and P24-at-infinity notes (every note it has but two)."""
    out = _cli("analyze", "2", "3", "2", "3", "--theta1", "60")
    notes = [line for line in out.splitlines() if line.startswith("note:")]
    assert len(notes) == 2, out
    _check({"cli analyze notes": primes("\n".join(notes))})


def test_every_flag_note_is_read() -> None:
    """The notes a singular pose prints (FLAG_DOC) are read whether or not a pose shows them."""
    from fourbar.kinematics.state import FLAG_DOC

    _check({"cli analyze notes": primes("\n".join(FLAG_DOC.values()))})
