"""Mutation testing of the package and the site layer with mutmut (issue 22), in one command.

    .venv/bin/pip install -e '.[docs,test,mutation]'
    .venv/bin/python scripts/mutation.py                          # fourbar/ and the site layer
    .venv/bin/python scripts/mutation.py scripts/site/fourbar_site \
        --tests tests/test_site.py tests/test_site_cache.py tests/test_book.py  # the site layer
    .venv/bin/python scripts/mutation.py fourbar/kinematics --max-children 2

mutmut names a mutant by the module path of its file, and the site layer is imported as
``fourbar_site`` (from ``scripts/site``), not as ``scripts.site.fourbar_site``. So the run
happens in a staging copy, ``build/mutation/``, where every package to mutate sits at the top
(``fourbar/``, ``fourbar_site/``) next to a copy of everything the tests read; mutmut's own
configuration (``setup.cfg`` ``[mutmut]``) is written there, so the checkout is not touched.
The tests are the fast suite (``-m "not slow and not browser"``).

The report, ``build/mutation/report.md``, gives the score (killed / (mutants - skipped)), the
count per status and per file, and every surviving mutant with its diff; ``mutmut`` commands
(``show``, ``results``, ``browse``) work inside ``build/mutation/`` afterwards. Exit status 0
when the run completed (whatever the score), 2 on bad arguments.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STAGE = ROOT / "build" / "mutation"
#: Where each mutable tree of the checkout goes in the staging copy (its import name).
PACKAGES = {"fourbar": "fourbar", "scripts/site/fourbar_site": "fourbar_site"}
#: What the tests read besides the packages (copied as they are).
ALSO_COPY = ("scripts", "docs", "lectures", "mkdocs.yml")
TESTS = "not slow and not browser"
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".cache", "mutants")


def staged(path: str) -> str:
    """The staging path of a checkout path to mutate (``scripts/site/fourbar_site/x.py`` ->
    ``fourbar_site/x.py``); exits with status 2 for a path outside the mutable packages."""
    rel = Path(path).resolve().relative_to(ROOT).as_posix() if Path(path).exists() else path
    for src, dest in PACKAGES.items():
        if rel == src or rel.startswith(src + "/"):
            return dest + rel[len(src):]
    print(f"mutation.py: {path} is not inside {' or '.join(PACKAGES)}", file=sys.stderr)
    raise SystemExit(2)


def stage(paths: list[str], tests: list[str]) -> None:
    """A fresh staging copy with mutmut's configuration for ``paths`` (staging paths), run
    against the fast tests among ``tests`` (test files or folders)."""
    if STAGE.exists():
        shutil.rmtree(STAGE)
    STAGE.mkdir(parents=True)
    for src, dest in PACKAGES.items():
        shutil.copytree(ROOT / src, STAGE / dest, ignore=IGNORE)
    shutil.copytree(ROOT / "tests", STAGE / "tests", ignore=IGNORE)
    for name in ALSO_COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, STAGE / name, ignore=IGNORE)
        elif src.exists():
            shutil.copy2(src, STAGE / name)
    shutil.copy2(ROOT / "pyproject.toml", STAGE / "pyproject.toml")  # pytest's settings
    roots = sorted({p.split("/")[0] for p in paths})
    also = [*sorted(set(PACKAGES.values()) - set(roots)), *ALSO_COPY]
    only = [p if p.endswith(".py") else p.rstrip("/") + "/*" for p in paths]
    lines = ["[mutmut]", "source_paths=" + "\n    ".join(["", *roots]),
             "only_mutate=" + "\n    ".join(["", *only]),
             "also_copy=" + "\n    ".join(["", *also]),
             "pytest_add_cli_args_test_selection=" + "\n    ".join(["", *tests]),
             "pytest_add_cli_args=" + "\n    ".join(["", "-m", TESTS, "-p", "no:randomly",
                                                     "-p", "no:cacheprovider", "-q"]),
             ""]
    (STAGE / "setup.cfg").write_text("\n".join(lines), encoding="utf-8")


def mutmut(*args: str, capture: bool = False) -> subprocess.CompletedProcess[str]:
    exe = Path(sys.executable).with_name("mutmut")
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    return subprocess.run([str(exe), *args], cwd=STAGE, env=env, text=True, check=False,
                          capture_output=capture)


#: Run inside the staging copy: every mutant's status and, for those not killed, its diff
#: (one process, instead of one ``mutmut show`` per mutant).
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
        diff = "" if status == "killed" else get_diff_for_mutant(key, path=path)
        out[key] = [str(path), status, diff]
json.dump(out, sys.stdout)
"""

#: Statuses that count as killed, and those left out of the score (never tested).
KILLED = ("killed", "timeout", "segfault", "caught by type check")
UNSCORED = ("skipped", "not checked", "check was interrupted by user")


def string_only(diff: str) -> bool:
    """True when a mutant only changes the text of a string literal (mutmut's ``XX...XX``
    wrap or a case change): for a message, an equivalent mutant unless a test reads it."""
    old = [ln[1:] for ln in diff.splitlines() if ln.startswith("-") and not ln.startswith("---")]
    new = [ln[1:] for ln in diff.splitlines() if ln.startswith("+") and not ln.startswith("+++")]
    if not old or len(old) != len(new):
        return False
    return all(a.lower() == b.replace("XX", "").lower() and a != b
               for a, b in zip(old, new, strict=True))


def report(paths: list[str]) -> tuple[str, dict[str, int]]:
    """The Markdown report of the finished run and the count per status."""
    exe = Path(sys.executable)
    proc = subprocess.run([str(exe), "-c", _COLLECT], cwd=STAGE, capture_output=True,
                          text=True, check=True)
    data: dict[str, list[str]] = json.loads(proc.stdout)
    counts = Counter(status for _, status, _ in data.values())
    scored = {k: v for k, v in data.items() if v[1] not in UNSCORED}
    killed = sum(1 for _, st, _ in scored.values() if st in KILLED)
    live = {k: v for k, v in scored.items() if v[1] not in KILLED}
    strings = {k for k, (_, _, diff) in live.items() if string_only(diff)}

    def pct(a: int, b: int) -> str:
        return f"{100 * a / b:.1f}%" if b else "n/a"

    total = len(scored)
    per_file: dict[str, Counter] = {}
    for _key, (path, st, _) in scored.items():
        per_file.setdefault(path, Counter())["killed" if st in KILLED else st] += 1
    lines = [f"# Mutation report: {', '.join(paths)}", "",
             f"Score: {killed} of {total} mutants killed = {pct(killed, total)} "
             f"(mutmut {mutmut_version()}, tests: -m \"{TESTS}\").", "",
             f"Not killed: {len(live)}, of which {len(strings)} change only the text of a "
             f"string literal (a message); without those: "
             f"{pct(killed, total - len(strings))} of {total - len(strings)}.", "",
             "| status | mutants |", "|---|--:|"]
    lines += [f"| {k} | {v} |" for k, v in sorted(counts.items())]
    lines += ["", "| file | killed | survived | no tests | other |", "|---|--:|--:|--:|--:|"]
    for path, c in sorted(per_file.items()):
        other = sum(c.values()) - c["killed"] - c["survived"] - c["no tests"]
        lines.append(f"| {path} | {c['killed']} | {c['survived']} | {c['no tests']} | {other} |")
    lines += ["", f"## Not killed, other than string-literal text ({len(live) - len(strings)})",
              ""]
    for key in sorted(set(live) - strings):
        path, st, diff = live[key]
        lines += [f"### {key} ({st})", "", "```diff", diff.strip(), "```", ""]
    lines += ["", f"## String-literal text only ({len(strings)})", ""]
    lines += [f"- {key} ({live[key][1]})" for key in sorted(strings)]
    return "\n".join(lines) + "\n", dict(counts)


def mutmut_version() -> str:
    out = mutmut("--version", capture=True).stdout.strip()
    return out.rsplit(" ", 1)[-1] if out else "?"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="*", default=["fourbar", "scripts/site/fourbar_site"],
                        help="files or folders to mutate (default: fourbar and the site layer)")
    parser.add_argument("--max-children", type=int, default=os.cpu_count() or 1,
                        help="mutants tested in parallel (default: one per core)")
    parser.add_argument("--report-only", action="store_true",
                        help="only write the report of the last run in build/mutation/")
    parser.add_argument("--tests", nargs="+", default=["tests/"], metavar="PATH",
                        help="test files or folders to run (default: tests/; the slow and "
                             "browser tests are always left out)")
    args = parser.parse_args(argv)
    if shutil.which("mutmut", path=str(Path(sys.executable).parent)) is None:
        print("mutation.py: mutmut is not installed: pip install -e '.[mutation]'",
              file=sys.stderr)
        return 2
    paths = [staged(p) for p in args.paths]
    if args.report_only:
        if not (STAGE / "mutants").is_dir():
            print("mutation.py: no run to report on in build/mutation/", file=sys.stderr)
            return 2
        return write_report(args.paths)
    for t in args.tests:
        if not (ROOT / t).exists() or not (ROOT / t).resolve().is_relative_to(ROOT / "tests"):
            print(f"mutation.py: {t} is not a test file or folder under tests/", file=sys.stderr)
            return 2
    stage(paths, [Path(t).as_posix() for t in args.tests])
    run = mutmut("run", "--max-children", str(args.max_children))
    if run.returncode != 0:
        print(f"mutation.py: mutmut run failed (status {run.returncode})", file=sys.stderr)
        return 1
    return write_report(args.paths)


def write_report(paths: list[str]) -> int:
    text, counts = report(paths)
    (STAGE / "report.md").write_text(text, encoding="utf-8")
    (STAGE / "counts.json").write_text(json.dumps(counts, indent=1) + "\n", encoding="utf-8")
    print("\n".join(text.split("\n\n")[1:3]))
    print(f"report: {(STAGE / 'report.md').relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
