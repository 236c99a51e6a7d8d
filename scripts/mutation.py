"""Mutation testing of the package and the site layer with mutmut (issue 22), in one command.

    .venv/bin/pip install -e '.[docs,test,mutation]'
    .venv/bin/python scripts/mutation.py                          # fourbar/ and the site layer
    .venv/bin/python scripts/mutation.py scripts/site/fourbar_site  # only the site layer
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
    sys.exit(f"mutation.py: {path} is not inside {' or '.join(PACKAGES)}")


def stage(paths: list[str]) -> None:
    """A fresh staging copy with mutmut's configuration for ``paths`` (staging paths)."""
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
             "pytest_add_cli_args_test_selection=tests/",
             "pytest_add_cli_args=" + "\n    ".join(["", "-m", TESTS, "-p", "no:randomly",
                                                     "-p", "no:cacheprovider", "-q"]),
             ""]
    (STAGE / "setup.cfg").write_text("\n".join(lines), encoding="utf-8")


def mutmut(*args: str, capture: bool = False) -> subprocess.CompletedProcess[str]:
    exe = Path(sys.executable).with_name("mutmut")
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "HYPOTHESIS_PROFILE": "dev"}
    return subprocess.run([str(exe), *args], cwd=STAGE, env=env, text=True, check=False,
                          capture_output=capture)


def report(paths: list[str]) -> tuple[str, dict[str, int]]:
    """The Markdown report of the finished run and the count per status."""
    out = mutmut("results", "--all", "true", capture=True).stdout
    status: dict[str, str] = {}
    for line in out.splitlines():
        name, sep, what = line.strip().rpartition(": ")
        if sep and name:
            status[name] = what.strip()
    counts = Counter(status.values())
    skipped = counts.get("skipped", 0) + counts.get("not checked", 0)
    total = len(status) - skipped
    killed = counts.get("killed", 0) + counts.get("timeout", 0) + counts.get("segfault", 0)
    score = killed / total if total else 0.0
    per_file: dict[str, Counter] = {}
    for name, what in status.items():
        module = name.split(".x_")[0].split(".xǁ")[0]
        per_file.setdefault(module, Counter())[what] += 1
    lines = [f"# Mutation report: {', '.join(paths)}", "",
             f"Score: {killed} killed of {total} mutants = {100 * score:.1f}% "
             f"(mutmut {mutmut_version()}, tests: -m \"{TESTS}\")", "",
             "| status | mutants |", "|---|--:|"]
    lines += [f"| {k} | {v} |" for k, v in sorted(counts.items())]
    lines += ["", "| module | killed | survived | other |", "|---|--:|--:|--:|"]
    for module, c in sorted(per_file.items()):
        other = sum(c.values()) - c["killed"] - c["survived"]
        lines.append(f"| {module} | {c['killed']} | {c['survived']} | {other} |")
    survivors = sorted(n for n, w in status.items() if w == "survived")
    lines += ["", f"## Surviving mutants ({len(survivors)})", ""]
    for name in survivors:
        diff = mutmut("show", name, capture=True).stdout.strip()
        lines += [f"### {name}", "", "```diff", diff, "```", ""]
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
    args = parser.parse_args(argv)
    if shutil.which("mutmut", path=str(Path(sys.executable).parent)) is None:
        print("mutation.py: mutmut is not installed: pip install -e '.[mutation]'",
              file=sys.stderr)
        return 2
    paths = [staged(p) for p in args.paths]
    stage(paths)
    run = mutmut("run", "--max-children", str(args.max_children))
    if run.returncode != 0:
        print(f"mutation.py: mutmut run failed (status {run.returncode})", file=sys.stderr)
        return 1
    text, counts = report(args.paths)
    (STAGE / "report.md").write_text(text, encoding="utf-8")
    (STAGE / "counts.json").write_text(json.dumps(counts, indent=1) + "\n", encoding="utf-8")
    print(text.split("\n\n")[1])
    print(f"report: {(STAGE / 'report.md').relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
