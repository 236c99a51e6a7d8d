"""Generate a whole assignment into a directory, atomically.

Everything is written into a temporary directory next to the target and renamed into place at
the end, so a failure (a bad roster, a set that runs out of variants, a full disk) leaves nothing
behind and an interrupted run never leaves a half-written assignment.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

from fourbar.assign import render
from fourbar.assign.figure import linkage_svgs
from fourbar.assign.roster import Table, file_stems
from fourbar.assign.sets import ProblemSet, answers_of
from fourbar.assign.variants import draw_variant
from fourbar.errors import FourbarError


def plan_output(out: str | Path, force: bool) -> Path:
    """Check ``--out`` before any work: its parent must exist; an existing non-empty directory
    is replaced only with ``force``."""
    p = Path(out)
    parent = p.resolve().parent
    if not parent.is_dir():
        raise FourbarError(f"--out {out}: the parent directory {parent} does not exist")
    if p.exists() or p.is_symlink():
        if not p.is_dir() or p.is_symlink():
            raise FourbarError(f"--out {out}: exists and is not a directory")
        if any(p.iterdir()) and not force:
            raise FourbarError(f"--out {out}: directory exists and is not empty "
                               "(pass --force to replace it)")
    return p


class Progress:
    """A progress bar on stderr (only when stderr is a terminal, or when asked)."""

    def __init__(self, total: int, enabled: bool | None = None, label: str = "students"):
        self.total = total
        self.label = label
        tty = sys.stderr.isatty()
        self.enabled = (tty and total >= 50) if enabled is None else enabled
        self.tty = tty
        self.last = -1

    def update(self, done: int, phase: str = "") -> None:
        """``done`` of ``total`` steps; a student counts once drawn and once written."""
        if not self.enabled:
            return
        pct = done * 100 // self.total
        if pct == self.last:
            return
        self.last = pct
        n = (self.total + 1) // 2
        msg = f"{phase} {min(done if done <= n else done - n, n)}/{n} {self.label}"
        if self.tty:
            bar = "#" * (pct // 4)
            sys.stderr.write(f"\r[{bar:<25}] {msg}   ")
            if done == self.total:
                sys.stderr.write("\n")
        elif pct % 10 == 0:
            sys.stderr.write(msg + "\n")
        sys.stderr.flush()


def generate(ps: ProblemSet, table: Table, seed: str, kind: str, out: str | Path,
             force: bool = False, progress: bool | None = None,
             figures: Callable = linkage_svgs) -> dict:
    """Draw every student's variant, solve it and write the assignment into ``out``.

    Layout::

        out/students/<id>.md, <id>.html      one sheet per student, no answers
        out/key/answers.json                 [{"id", "set", "sheet", "params", "answers",
                                               "tolerances", "roster"}, ...]
        out/key/solutions.md, solutions.html the readable key with the worked steps
        out/key/moodle.xml                   numerical questions with tolerances
        out/key/gradebook.csv                answers and tolerances, a row per student
        out/key/submissions-template.csv     the file ``fourbar grade`` reads, empty

    Returns a summary ``{"students", "set", "kind", "out"}``.
    """
    target = plan_output(out, force)
    if not seed:
        raise FourbarError("--seed: must not be empty")
    ids = [r["id"] for r in table.rows]
    stems = file_stems(ids)
    bar = Progress(2 * len(ids), progress)
    taken: set = set()
    entries = []
    for i, row in enumerate(table.rows):
        _params, w = draw_variant(ps, kind, seed, row["id"], taken)
        answers, tols = answers_of(ps, w)
        entries.append((row, w, answers, tols))
        bar.update(i + 1, "drawn")
    parent = target.resolve().parent
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-", dir=parent))
    except OSError as exc:
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    try:
        _write_all(ps, table, entries, stems, tmp, figures, bar)
        _swap_into_place(tmp, target)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return {"students": len(entries), "set": ps.name, "kind": kind, "out": str(target)}


def _write(path: Path, text: str) -> None:
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def _write_all(ps: ProblemSet, table: Table, entries: list, stems: dict[str, str], tmp: Path,
               figures: Callable, bar: Progress) -> None:
    students = tmp / "students"
    key = tmp / "key"
    students.mkdir()
    key.mkdir()
    caption = "theta1" in ps.given
    records = []
    svgs = figures([w for _, w, _, _ in entries], caption)
    for i, ((row, w, answers, tols), svg) in enumerate(zip(entries, svgs, strict=True)):
        bar.update(len(entries) + i + 1, "written")
        stem = stems[row["id"]]
        doc = render.sheet(ps, row, w, svg)
        _write(students / f"{stem}.md", doc.markdown())
        _write(students / f"{stem}.html", doc.html())
        records.append({
            "id": row["id"],
            "set": ps.name,
            "sheet": f"students/{stem}",
            "params": w.params,
            "answers": answers,
            "tolerances": tols,
            "roster": {k: v for k, v in row.items() if k != "id"},
        })
    _write(key / "answers.json",
           json.dumps(records, indent=1, ensure_ascii=False, allow_nan=False) + "\n")
    kd = render.key_doc(ps, entries)
    _write(key / "solutions.md", kd.markdown())
    _write(key / "solutions.html", kd.html())
    _write(key / "moodle.xml", render.moodle_xml(ps, entries))
    _write(key / "gradebook.csv", render.gradebook_csv(ps, table.columns, entries))
    _write(key / "submissions-template.csv", render.template_csv(ps, [r["id"] for r, *_ in
                                                                    entries]))


def _swap_into_place(tmp: Path, target: Path) -> None:
    os.chmod(tmp, 0o755)
    if (tmp / "key").is_dir():
        os.chmod(tmp / "key", 0o700)  # the answers: readable by the instructor only
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=tmp.parent))
        os.rmdir(old)
        os.rename(target, old)
        os.rename(tmp, target)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.rename(tmp, target)
