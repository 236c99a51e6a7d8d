"""Mutation testing of the package and the site layer with mutmut (issue 22), in one command.

    .venv/bin/pip install -e '.[docs,test,mutation]'
    nice -n 19 .venv/bin/python scripts/mutation.py all            # every target, in turn
    nice -n 19 .venv/bin/python scripts/mutation.py grading        # one target (see TARGETS)
    .venv/bin/python scripts/mutation.py kinematics --sample 300 --seed 22   # a random sample
    .venv/bin/python scripts/mutation.py --report-only             # rewrite MUTATION.md only

A target is a set of files to mutate and the fast tests that cover them (``TARGETS``: test
files, folders or node ids); a path
under ``fourbar/`` or ``scripts/site/fourbar_site/`` with ``--tests`` makes an ad-hoc one.
mutmut names a mutant by the module path of its file, and the site layer is imported as
``fourbar_site`` (from ``scripts/site``), not as ``scripts.site.fourbar_site``. So each target
runs in its own staging copy, ``build/mutation/<target>/``, where every package sits at the top
(``fourbar/``, ``fourbar_site/``) next to a copy of everything the tests read; mutmut's
configuration (``setup.cfg`` ``[mutmut]``) is written there, so the checkout is not touched.
A staging copy is kept between runs (``--fresh`` starts over): mutmut re-tests only what a
changed source or test file can affect. mutmut runs each mutant with the tests that call the
mutated function (its own per-test selection), one worker by default (``--max-children``).

``--sample N --seed S`` tests a random sample of N of a target's mutants (Python's
``random.Random(S).sample`` over the sorted mutant names) and the score comes with a 95%
Wilson interval; without it every mutant is tested. The draw depends on the whole list of
names, so any edit of a target's source that adds or removes a mutant redraws its sample: a
sampled score is the score of the source it was measured on.

The report, ``MUTATION.md`` at the top of the checkout, gives per target the score and every
mutant not killed with its diff, and lists every mutant that survived a measured run with what
happened to it: "killed by <test>" or "equivalent: <why>", read from
``scripts/mutation_notes.toml`` (a mutant listed there as killed but found alive is flagged).
Score = killed / (tested - equivalent); the raw killed / tested is given too. ``mutmut``
commands (``show``, ``results``, ``browse``) work inside a staging copy afterwards.
Exit status 0 when the runs completed (whatever the score), 2 on bad arguments.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tomllib
from collections import Counter
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "build" / "mutation"
REPORT = ROOT / "MUTATION.md"
NOTES = ROOT / "scripts" / "mutation_notes.toml"
#: Where each mutable tree of the checkout goes in the staging copy (its import name).
PACKAGES = {"fourbar": "fourbar", "scripts/site/fourbar_site": "fourbar_site"}
#: What the tests read besides the packages (copied as they are).
ALSO_COPY = ("scripts", "docs", "lectures", "mkdocs.yml")
TESTS = "not slow and not browser"
#: Examples per hypothesis test in a mutation run (the suite's "ci" profile has 300): the
#: same derandomized examples, fewer of them, so a score measured this way is a lower bound
#: of the whole suite's. Loaded through a plugin outside the checkout's tests (``-p``).
EXAMPLES = 15
_PROFILE = f"""from hypothesis import HealthCheck, settings
settings.register_profile("mutation", max_examples={EXAMPLES}, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])


def pytest_configure(config):
    # the site's other modules (html_fixes, hooks) are imported from scripts/site, which is
    # last on the path: the (mutated) fourbar_site at the top of the copy is found first
    import os, sys
    sys.path.append(os.path.join(os.getcwd(), "scripts", "site"))
    # the verification report is cached on disk under a hash of the (mutated) sources, which
    # is one file for all mutants: every mutant must build its own report, so that one entry
    # is never read back in a mutation run (the symbolic derivations stay cached)
    from fourbar.symbolic import cache
    load = cache.load
    cache.load = lambda name, key, validate=None: (
        None if name == "report" else load(name, key, validate=validate))
"""
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".cache", "mutants")
#: What a staging copy holds besides the checkout's files (kept by ``sync``).
KEEP = {"mutants", "__pycache__", "_plugins", "setup.cfg", "result.json", ".hypothesis"}

#: The targets of issue 22: files to mutate (checkout paths) and the fast tests that cover
#: them (mutmut picks, per mutant, the tests among these that call the mutated function).
TARGETS: dict[str, tuple[list[str], list[str]]] = {
    "grading": (["fourbar/assign/grading.py"],
                ["tests/test_grade.py", "tests/test_assign.py", "tests/test_mutants_grading.py"]),
    "algebraic": (["fourbar/algebraic.py"],
                  ["tests/test_algebraic_terms.py", "tests/test_core.py",
                   "tests/test_mutants_algebraic.py"]),
    # the report's families one by one (tests/test_mutants_verify.py), and those tests of
    # test_verify.py that do not read the whole report (its module-scoped fixture would be
    # credited to one test and rebuild all of it for every mutant)
    "verify": (["fourbar/paper/verify.py"],
               ["tests/test_mutants_verify.py", "tests/test_mutants_verify_checker.py",
                *(f"tests/test_verify.py::{t}" for t in (
                    "test_labels", "test_transcription_damage_patterns", "test_core_crosscheck",
                    "test_numeric_verdict_threshold", "test_rounds_to_tolerance",
                    "test_symbolic_comparisons"))]),
    "kinematics": (["fourbar/kinematics"],
                   ["tests/test_core.py", "tests/test_kernel_mutants.py", "tests/test_circuits.py",
                    "tests/test_special_linkages.py", "tests/test_transmission.py",
                    "tests/test_coupler.py", "tests/test_mutants_kinematics.py",
                    "tests/test_mutants_state.py", "tests/test_mutants_kinA.py",
                    "tests/test_mutants_kinB.py", "tests/test_mutants_kinC.py"]),
    "extrema": (["fourbar/extrema.py"],
                ["tests/test_extrema.py", "tests/test_extrema_special.py",
                 "tests/test_extrema_grid.py", "tests/test_transmission.py", "tests/test_jerk.py",
                 "tests/test_mutants_extrema.py", "tests/test_mutants_extA.py",
                 "tests/test_mutants_extB.py", "tests/test_mutants_extC.py",
                 *(f"tests/test_mutants_ext{x}.py" for x in "DEFG")]),
    "site": (["scripts/site/fourbar_site"],
             ["tests/test_site_units.py", "tests/test_site_cache.py", "tests/test_site.py",
              "tests/test_site_render.py", "tests/test_downloads.py", "tests/test_book.py",
              "tests/test_store.py", "tests/test_mutants_site.py",
              "tests/test_mutants_site_content.py", "tests/test_mutants_siteA.py",
              "tests/test_mutants_siteB.py", "tests/test_mutants_siteC.py"]),
}

#: Statuses that count as killed, and those left out of the score (never tested).
KILLED = ("killed", "timeout", "segfault", "caught by type check")
UNSCORED = ("skipped", "not checked", "check was interrupted by user")


def staged(path: str) -> str:
    """The staging path of a checkout path to mutate (``scripts/site/fourbar_site/x.py`` ->
    ``fourbar_site/x.py``); exits with status 2 for a path outside the mutable packages."""
    rel = Path(path).resolve().relative_to(ROOT).as_posix() if Path(path).exists() else path
    for src, dest in PACKAGES.items():
        if rel == src or rel.startswith(src + "/"):
            return dest + rel[len(src):]
    print(f"mutation.py: {path} is not inside {' or '.join(PACKAGES)}", file=sys.stderr)
    raise SystemExit(2)


def stage(where: Path, paths: list[str], tests: list[str], fresh: bool) -> None:
    """The staging copy ``where`` with mutmut's configuration for ``paths`` (staging paths),
    run against the fast tests among ``tests``; an existing copy is brought up to date (the
    sources and tests are copied over it, mutmut's cache in ``mutants/`` is kept)."""
    if fresh and where.exists():
        shutil.rmtree(where)
    where.mkdir(parents=True, exist_ok=True)
    for src, dest in PACKAGES.items():
        sync(ROOT / src, where / dest)
    sync(ROOT / "tests", where / "tests")
    for name in ALSO_COPY:
        src = ROOT / name
        if src.is_dir():
            sync(src, where / name)
        elif src.exists():
            shutil.copy2(src, where / name)
    shutil.copy2(ROOT / "pyproject.toml", where / "pyproject.toml")  # pytest's settings
    # the site layer finds the checkout's root three folders above its own file (it loads
    # fourbar/store.py from there and runs the CLI there); from <staging>/mutants/fourbar_site/
    # that is BUILD, so BUILD/fourbar is a link to the checkout's (unmutated) package
    link = BUILD / "fourbar"
    if link.is_dir() and not link.is_symlink():
        shutil.rmtree(link)
    if not link.is_symlink():
        link.symlink_to(ROOT / "fourbar", target_is_directory=True)
    roots = sorted({p.split("/")[0] for p in paths})
    also = [*sorted(set(PACKAGES.values()) - set(roots)), *ALSO_COPY]
    only = [p if p.endswith(".py") else p.rstrip("/") + "/*" for p in paths]
    tests = [t for t in tests if (where / t.split("::")[0]).exists()]
    lines = ["[mutmut]", "source_paths=" + "\n    ".join(["", *roots]),
             "only_mutate=" + "\n    ".join(["", *only]),
             "also_copy=" + "\n    ".join(["", *also]),
             "pytest_add_cli_args_test_selection=" + "\n    ".join(["", *tests]),
             "pytest_add_cli_args=" + "\n    ".join(["", "-m", TESTS, "-p", "no:randomly",
                                                     "-p", "no:cacheprovider",
                                                     "-p", "mutation_profile", "-q"]),
             ""]
    text = "\n".join(lines)
    (where / "_plugins").mkdir(exist_ok=True)
    plugin = where / "_plugins" / "mutation_profile.py"
    if not plugin.exists() or plugin.read_text(encoding="utf-8") != _PROFILE:
        plugin.write_text(_PROFILE, encoding="utf-8")
    cfg = where / "setup.cfg"
    if not cfg.exists() or cfg.read_text(encoding="utf-8") != text:
        cfg.write_text(text, encoding="utf-8")


def sync(src: Path, dest: Path) -> None:
    """Copy the tree ``src`` over ``dest``, dropping files that are gone from ``src``; files
    whose bytes are unchanged keep their time stamps (mutmut's change detection)."""
    dest.mkdir(parents=True, exist_ok=True)
    names = set(os.listdir(src)) - set(IGNORE(str(src), os.listdir(src)))
    for name in set(os.listdir(dest)) - names - KEEP:
        gone = dest / name
        shutil.rmtree(gone) if gone.is_dir() else gone.unlink()
    for name in sorted(names):
        s, d = src / name, dest / name
        if s.is_dir():
            sync(s, d)
        elif not d.exists() or d.read_bytes() != s.read_bytes():
            shutil.copy2(s, d)


def mutmut(where: Path, *args: str, nice: int = 19,
           capture: bool = False) -> subprocess.CompletedProcess[str]:
    exe = Path(sys.executable).with_name("mutmut")
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "NUMBA_NUM_THREADS": "1", "HYPOTHESIS_PROFILE": "mutation",
           "PYTHONPATH": os.pathsep.join([str(where / "_plugins"),
                                          *filter(None, [os.environ.get("PYTHONPATH")])])}
    cmd = ["nice", "-n", str(nice), str(exe), *args] if nice else [str(exe), *args]
    return subprocess.run(cmd, cwd=where, env=env, text=True, check=False,
                          capture_output=capture)


def python(where: Path, code: str) -> str:
    """Run ``code`` in a Python inside the staging copy ``where``; its standard output."""
    proc = subprocess.run([sys.executable, "-c", code], cwd=where, capture_output=True,
                          text=True, check=False)
    if proc.returncode:
        sys.stderr.write(proc.stderr)
        raise SystemExit(f"mutation.py: a step in {where} failed (status {proc.returncode})")
    return proc.stdout


#: Writes the mutants (mutmut's first step) without testing any; prints their names.
_GENERATE = """
import json, os
from mutmut.configuration import config, get_mutants_dir
from mutmut.__main__ import (copy_src_dir, copy_also_copy_files, setup_source_paths,
    create_mutants, walk_mutatable_files, SourceFileMutationData)
config(); os.makedirs(get_mutants_dir(), exist_ok=True)
copy_src_dir(); copy_also_copy_files(); setup_source_paths(); create_mutants(1)
names = []
for path in walk_mutatable_files():
    m = SourceFileMutationData(path=path); m.load(); names += list(m.exit_code_by_key)
print(json.dumps(sorted(names)))
"""

#: Every mutant's status and, for those not killed, its diff (one process, instead of one
#: ``mutmut show`` per mutant).
_COLLECT = """
import json, sys
from mutmut.__main__ import walk_mutatable_files, SourceFileMutationData, status_by_exit_code
from mutmut.mutation.diff_apply import get_diff_for_mutant
out = {}
for path in walk_mutatable_files():
    m = SourceFileMutationData(path=path)
    m.load()
    for key, code in m.exit_code_by_key.items():
        status = status_by_exit_code[code]
        # a diff only for what the report shows (not for killed or never-tested mutants)
        diff = ("" if status in ("killed", "not checked")
                else get_diff_for_mutant(key, path=path))
        out[key] = [str(path), status, diff]
json.dump(out, sys.stdout)
"""


def run_target(name: str, paths: list[str], tests: list[str], args: argparse.Namespace) -> int:
    """Stage, run mutmut on (a sample of) the target's mutants and save its result."""
    where = BUILD / name
    stage(where, [staged(p) for p in paths], tests, args.fresh)
    names: list[str] = json.loads(python(where, _GENERATE).strip().splitlines()[-1])
    chosen = (sorted(random.Random(args.seed).sample(names, args.sample))
              if args.sample and args.sample < len(names) else None)
    print(f"{name}: {len(names)} mutants; testing "
          f"{'all' if chosen is None else f'a sample of {len(chosen)} (seed {args.seed})'}")
    run = mutmut(where, "run", "--max-children", str(args.max_children), *(chosen or []),
                 nice=args.nice)
    if run.returncode != 0:
        print(f"mutation.py: mutmut run failed for {name} (status {run.returncode})",
              file=sys.stderr)
        return 1
    data: dict[str, list[str]] = json.loads(python(where, _COLLECT))
    if chosen is not None:
        data = {k: v for k, v in data.items() if k in set(chosen)}
    result = {"target": name, "paths": paths, "tests": tests, "mutants": len(names),
              "sample": None if chosen is None else {"size": len(chosen), "seed": args.seed},
              "date": datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC"),
              "mutmut": mutmut_version(where), "data": data}
    (where / "result.json").write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    return 0


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The 95% Wilson score interval of a proportion k/n."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def load_notes() -> dict[str, dict[str, str]]:
    notes = tomllib.loads(NOTES.read_text(encoding="utf-8")) if NOTES.exists() else {}
    return {k: notes.get(k, {}) for k in ("equivalent", "killed_by", "history")}


def check_kills(name: str) -> dict[str, bool]:
    """For each mutant of target ``name`` listed as "killed by <test>", whether that test
    really fails with the mutant active (pytest in the staging copy's ``mutants/`` with
    ``MUTANT_UNDER_TEST`` set, as mutmut runs it); saved beside the target's result."""
    where = BUILD / name
    res = json.loads((where / "result.json").read_text(encoding="utf-8"))
    sync(ROOT / "tests", where / "mutants" / "tests")  # the tests as they are now
    out = {}
    for key, test in load_notes()["killed_by"].items():
        if key not in res["data"]:
            continue
        env = {**os.environ, "MUTANT_UNDER_TEST": key, "HYPOTHESIS_PROFILE": "mutation",
               "PYTHONPATH": str(where / "_plugins")}
        proc = subprocess.run(["nice", "-n", "19", sys.executable, "-m", "pytest", test, "-x",
                               "-q", "-p", "no:randomly", "-p", "no:cacheprovider",
                               "-p", "mutation_profile"],
                              cwd=where / "mutants", env=env, capture_output=True, text=True,
                              check=False)
        out[key] = proc.returncode == 1  # 1: tests failed (not 4/5: no such test)
        print(f"{key}: {'fails' if out[key] else 'DOES NOT FAIL'} with {test}")
    (where / "kills.json").write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    return out


def pct(a: float, b: float) -> str:
    return f"{100 * a / b:.1f}%" if b else "n/a"


#: Said in a section of the report carried over from the previous ``MUTATION.md``.
CARRIED = ("*Carried over from the previous report: this target was not re-run in the "
           "checkout that wrote this one (no `build/mutation/<target>/result.json`).*")


def previous_report() -> tuple[dict[str, str], dict[str, str]]:
    """The score-table row and the section of each target in the current ``MUTATION.md``
    (``build/`` is not committed, so a target not re-run keeps what was measured)."""
    if not REPORT.exists():
        return {}, {}
    text = REPORT.read_text(encoding="utf-8")
    rows = {line.split("|")[1].strip(): line for line in text.splitlines()
            if line.startswith("| ") and line.split("|")[1].strip() in TARGETS}
    sections = {}
    for chunk in text.split("\n## ")[1:]:
        name = chunk.split("\n", 1)[0].strip()
        if name in TARGETS:
            sections[name] = "## " + chunk
    return rows, sections


def report() -> str:
    """``MUTATION.md``: the score table over every target run so far, then per target each
    mutant not killed (diff and verdict) and each earlier survivor now killed (by what)."""
    notes = load_notes()
    equivalent, killed_by = notes["equivalent"], notes["killed_by"]
    old_rows, old_sections = previous_report()
    rows, sections = [], []
    for name in TARGETS:
        path = BUILD / name / "result.json"
        if not path.exists() and name in old_rows and " | not run |" not in old_rows[name]:
            # measured on another machine or in an earlier checkout: keep what it measured
            rows.append(old_rows[name])
            sec = old_sections.get(name, f"## {name}\n")
            if CARRIED not in sec:
                head, _, rest = sec.partition("\n\n")
                sec = f"{head}\n\n{CARRIED}\n\n{rest}"
            sections += [sec.rstrip("\n"), ""]
            continue
        if not path.exists():
            if name in notes["history"]:
                sections += [f"## {name}", "", notes["history"][name], ""]
            rows.append(f"| {name} | {', '.join(TARGETS[name][0])} | not run | | | | | | |")
            continue
        res = json.loads(path.read_text(encoding="utf-8"))
        data = {k: v for k, v in res["data"].items() if v[1] not in UNSCORED}
        kills = BUILD / name / "kills.json"
        checked = json.loads(kills.read_text(encoding="utf-8")) if kills.exists() else {}
        ran_killed = {k for k, v in data.items() if v[1] in KILLED}
        # a survivor of the run that its "killed by" test was seen to kill counts as killed
        killed = ran_killed | {k for k in data if checked.get(k)}
        live = sorted(set(data) - killed)
        equiv = [k for k in live if k in equivalent]
        open_ = [k for k in live if k not in equivalent]
        n = len(data) - len(equiv)
        lo, hi = wilson(len(killed), n)
        sample = res["sample"]
        tested = (f"{len(data)} of {res['mutants']} (sample, seed {sample['seed']})" if sample
                  else f"{len(data)} (all)")
        ci = f"{100 * lo:.1f}-{100 * hi:.1f}%" if sample else "exact"
        rows.append(f"| {name} | {', '.join(res['paths'])} | {tested} | {len(ran_killed)} | "
                    f"{len(killed) - len(ran_killed)} | {len(equiv)} | {len(open_)} | "
                    f"**{pct(len(killed), n)}** ({ci}) | {pct(len(ran_killed), len(data))} |")
        counts = Counter(v[1] for v in data.values())
        sec = [f"## {name}", "",
               f"Measured {res['date']} with mutmut {res['mutmut']}; files: "
               f"{', '.join(f'`{p}`' for p in res['paths'])}; tests: "
               f"{', '.join(f'`{t}`' for t in res['tests'])} (`-m \"{TESTS}\"`). Statuses: "
               f"{', '.join(f'{k} {v}' for k, v in sorted(counts.items()))}.", ""]
        if open_:
            sec += [f"### Not killed, not shown equivalent ({len(open_)})", ""]
            for key in open_:
                sec += [f"#### `{key}` ({data[key][1]})", "", "```diff",
                        data[key][2].strip(), "```", ""]
        if equiv:
            sec += [f"### Equivalent ({len(equiv)})", ""]
            for key in equiv:
                sec += [f"#### `{key}`", "", f"equivalent: {equivalent[key]}", "", "```diff",
                        data[key][2].strip(), "```", ""]
        if name in notes["history"]:
            sec += [notes["history"][name], ""]
        earlier = sorted(k for k in killed_by if k in data)
        if earlier:
            sec += [f"### Survivors, killed by a test added after ({len(earlier)})", ""]
            for key in earlier:
                flag = "" if key in ran_killed else f" (the run: {data[key][1]})"
                if key in checked:
                    flag += (" (checked: that test fails with the mutant)" if checked[key]
                             else " **(not confirmed: that test passes with the mutant)**")
                sec += [f"#### `{key}`", "", f"killed by `{killed_by[key]}`{flag}", ""]
                if data[key][2]:
                    sec += ["```diff", data[key][2].strip(), "```", ""]
        sections += sec
    head = ["# Mutation testing report (issue 22)", "",
            "Written by `scripts/mutation.py` (see its docstring and the README); do not edit "
            "by hand. *killed in run*: by mutmut's run; *killed after*: survivors of that run "
            "whose \"killed by <test>\" verdict (`scripts/mutation_notes.toml`) was checked by "
            "running that test against the mutant (`--check-kills`: it fails). Score = "
            "killed / (tested - equivalent), with a 95% Wilson interval when a random sample "
            "was tested; raw = killed in run / tested. Hypothesis tests run 15 derandomized "
            "examples each in these runs (the suite's profile: 300), so the scores are lower "
            "bounds for the whole suite.", "",
            "| target | files | mutants tested | killed in run | killed after | equivalent | "
            "open | score | raw |",
            "|---|---|--:|--:|--:|--:|--:|--:|--:|", *rows, ""]
    return "\n".join(head + sections).rstrip() + "\n"


def mutmut_version(where: Path) -> str:
    out = mutmut(where, "--version", nice=0, capture=True).stdout.strip()
    return out.rsplit(" ", 1)[-1] if out else "?"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("targets", nargs="*", default=["all"], metavar="TARGET",
                        help=f"'all', a target ({', '.join(TARGETS)}) or a file or folder "
                             "to mutate with --tests (default: all)")
    parser.add_argument("--tests", nargs="+", metavar="PATH",
                        help="test files for a path target (the slow and browser tests are "
                             "always left out)")
    parser.add_argument("--sample", type=int, metavar="N",
                        help="test a random sample of N mutants per target")
    parser.add_argument("--seed", type=int, default=22, help="the sample's seed (default 22)")
    parser.add_argument("--max-children", type=int, default=1,
                        help="mutants tested in parallel (default: 1)")
    parser.add_argument("--nice", type=int, default=19, help="niceness of mutmut (default 19)")
    parser.add_argument("--fresh", action="store_true",
                        help="discard the staging copy and mutmut's cache first")
    parser.add_argument("--check-kills", action="store_true",
                        help="after the runs, check each 'killed by <test>' verdict of the "
                             "notes by running that test against its mutant")
    parser.add_argument("--report-only", action="store_true",
                        help=f"only rewrite {REPORT.name} from the runs in build/mutation/")
    args = parser.parse_args(argv)
    if shutil.which("mutmut", path=str(Path(sys.executable).parent)) is None:
        print("mutation.py: mutmut is not installed: pip install -e '.[mutation]'",
              file=sys.stderr)
        return 2
    if args.sample is not None and args.sample < 1:
        print("mutation.py: --sample must be a positive count", file=sys.stderr)
        return 2
    jobs: list[tuple[str, list[str], list[str]]] = []
    for t in args.targets:
        if t == "all":
            jobs += [(k, *v) for k, v in TARGETS.items()]
        elif t in TARGETS:
            jobs.append((t, *TARGETS[t]))
        else:
            staged(t)  # exits with status 2 outside the packages
            if not args.tests:
                print(f"mutation.py: {t} is not a target; give --tests for a path",
                      file=sys.stderr)
                return 2
            jobs.append((Path(staged(t)).as_posix().replace("/", "."), [t], args.tests))
    for _, _, tests in jobs:
        for t in tests:
            p = ROOT / t.split("::")[0]  # a file, a folder or a test's node id
            if not p.resolve().is_relative_to(ROOT / "tests") or (
                    not p.exists() and not Path(t).name.startswith("test_mutants_")):
                print(f"mutation.py: {t} is not a test file or folder under tests/",
                      file=sys.stderr)
                return 2
    status = 0
    if not args.report_only:
        for name, paths, tests in jobs:
            status = max(status, run_target(name, paths, tests, args))
    if args.check_kills:
        for name, _, _ in jobs:
            if (BUILD / name / "result.json").exists():
                check_kills(name)
    REPORT.write_text(report(), encoding="utf-8")
    print(REPORT.read_text(encoding="utf-8").split("\n\n")[2])
    print(f"report: {REPORT.relative_to(ROOT)}")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
