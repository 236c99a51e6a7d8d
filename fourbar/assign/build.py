"""Generate a whole assignment into a directory, atomically, one student at a time.

Each student is drawn, solved, and written at once (sheets, and their part of every key file,
appended to open files), so memory does not grow with the class. Everything goes into a
temporary directory next to the target, which then takes the target's place:

* a new target: one ``rename``;
* an existing target (``--force``): one atomic exchange of the two directories
  (``renameat2(RENAME_EXCHANGE)`` on Linux), so the name always holds a complete output; where
  the exchange is not available, two renames with a rollback of the first if the second fails,
  and a recovery of the previous output by the next run if the process died in between.

Files in the target that the tool did not write (those not in its manifest
`MANIFEST`) are carried over; only the tool's own files are
replaced. Leftover temporary trees of a killed run are removed (and said so) by the next run.
"""

from __future__ import annotations

import ctypes
import errno
import json
import multiprocessing
import os
import shutil
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from fourbar.assign import render
from fourbar.assign.figure import sheet_figure
from fourbar.assign.roster import Table, file_stems
from fourbar.assign.safety import (
    KEY_MARKER,
    MANIFEST,
    check_not_published,
    check_seed,
    load_json,
    read_bounded,
)
from fourbar.assign.sets import SETS, ProblemSet, answers_of
from fourbar.assign.variants import draw_variant, variant_candidates
from fourbar.assign.work import Work
from fourbar.errors import FourbarError

PARALLEL_FROM = 2000
"""From this class size on, variants are drawn and rendered by several processes."""

KEY_FILES = ("answers.json", "solutions.md", "solutions.html", "moodle.xml", "gradebook.csv",
             "submissions-template.csv")


def plan_output(out: str | Path, force: bool) -> Path:
    """Check ``--out`` before any work: its parent must exist, it must not be inside a site's
    sources or output; an existing non-empty directory is replaced only with ``force``."""
    p = Path(out)
    parent = p.absolute().parent
    if not parent.is_dir():
        raise FourbarError(f"--out {out}: the parent directory {parent} does not exist")
    check_not_published(p)
    recover(p)
    if p.exists() or p.is_symlink():
        if not p.is_dir() or p.is_symlink():
            raise FourbarError(f"--out {out}: exists and is not a directory")
        if any(p.iterdir()) and not force:
            raise FourbarError(f"--out {out}: directory exists and is not empty "
                               "(pass --force to replace it)")
    return p


def _leftovers(target: Path, kind: str) -> list[Path]:
    parent = target.absolute().parent
    return sorted(q for q in parent.glob(f".{target.name}.{kind}-*")
                  if q.is_dir() and not q.is_symlink())


def recover(target: Path) -> list[str]:
    """Clean up after a run that was killed: a missing target with a complete previous output
    beside it (``.NAME.old-*``, holding a manifest) is put back; temporary trees
    (``.NAME.tmp-*``) and stale backups are removed. Returns (and prints on stderr) what it
    did."""
    said = []
    olds = [q for q in _leftovers(target, "old") if (q / MANIFEST).is_file()]
    if not (target.exists() or target.is_symlink()) and olds:
        os.rename(olds[-1], target)
        said.append(f"restored the previous output {target} from {olds[-1].name} "
                    "(a run was interrupted)")
    for q in _leftovers(target, "tmp") + _leftovers(target, "old"):
        shutil.rmtree(q, ignore_errors=True)
        said.append(f"removed {q.name}, left by an interrupted run")
    for s in said:
        print(f"fourbar assignment: {s}", file=sys.stderr)
    return said


def read_manifest(d: Path) -> list[str] | None:
    """The files the tool wrote in ``d`` (relative paths), or None if ``d`` has no manifest."""
    m = d / MANIFEST
    if not m.is_file():
        return None
    data = load_json(read_bounded(m, "manifest", 64 * 1024 * 1024), "manifest", str(m))
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        raise FourbarError(f"--out {d}: {MANIFEST} is not a manifest of fourbar assignment")
    return files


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
        """``done`` of ``total`` students written."""
        if not self.enabled:
            return
        pct = done * 100 // self.total
        if pct == self.last:
            return
        self.last = pct
        msg = f"{phase} {done}/{self.total} {self.label}"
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
             figures: Callable | None = None, workers: int | None = None) -> dict:
    """Draw every student's variant, solve it and write the assignment into ``out``.

    Layout::

        out/students/<id>.md, <id>.html      one sheet per student, no answers
        out/key/answers.json                 [{"id", "set", "sheet", "params", "answers",
                                               "tolerances", "roster", "private"}, ...]
        out/key/solutions.md, solutions.html the readable key with the worked steps
        out/key/moodle.xml                   numerical questions with tolerances
        out/key/gradebook.csv                answers and tolerances, a row per student
        out/key/submissions-template.csv     the file ``fourbar grade`` reads, empty
        out/.fourbar-manifest.json           the files above (``--force`` replaces only these)

    ``figures(ps, w, answers) -> (svg, caption)`` draws a sheet's figure (default
    `sheet_figure`). ``workers`` processes draw and render
    (default `default_workers`; the output is the same bytes for any number).
    Returns ``{"students", "set", "kind", "out"}``.
    """
    check_seed(seed)
    target = plan_output(out, force)
    figure = figures or sheet_figure
    ids = [r["id"] for r in table.rows]
    stems = file_stems(ids)
    bar = Progress(len(ids), progress)
    parent = target.absolute().parent
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-", dir=parent))
    except OSError as exc:
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    try:
        n = default_workers(len(ids)) if workers is None else workers
        files = _write_all(ps, table, seed, kind, stems, tmp, figure, bar,
                           n if figure is sheet_figure else 1)
        _carry_over(target, tmp, files)
        _seal(tmp, files)
        _swap_into_place(tmp, target)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return {"students": len(ids), "set": ps.name, "kind": kind, "out": str(target)}


class _Out:
    """The open output files of the key, written one student at a time."""

    def __init__(self, key: Path):
        self.f = {n: open(key / n, "w", encoding="utf-8", newline="\n")  # noqa: SIM115
                  for n in KEY_FILES}

    def close(self) -> None:
        for f in self.f.values():
            f.close()


def _write(path: Path, text: str) -> None:
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def _render(ps: ProblemSet, columns: list[str], row: dict, stem: str, w, figure: Callable
            ) -> dict[str, str]:
    """Everything written for one student: the sheet and their part of each key file."""
    answers, tols = answers_of(ps, w)
    svg, caption = figure(ps, w, answers)
    doc = render.sheet(ps, row, w, svg, caption)
    record = {"id": row["id"], "set": ps.name, "sheet": f"students/{stem}", "params": w.params,
              "answers": answers, "tolerances": tols,
              "roster": {k: v for k, v in row.items() if k != "id"}, "private": KEY_MARKER}
    part = render.key_student(ps, row, w, answers, tols)
    return {"md": doc.markdown(), "html": doc.html(),
            "answers.json": json.dumps(record, ensure_ascii=False, allow_nan=False),
            "solutions.md": "\n" + part.markdown(), "solutions.html": part.html_body(),
            "moodle.xml": render.moodle_student(ps, row, w, answers, tols),
            "gradebook.csv": render.gradebook_row(ps, columns, row, answers, tols),
            "submissions-template.csv": render.template_row(ps, row["id"])}


def _speculate(job: tuple) -> tuple[list, dict | None]:
    """In a worker: a student's first few acceptable variants (whatever other students took)
    and the rendering of the first; the parent settles collisions in roster order."""
    set_name, kind, seed, row, stem, columns = job
    ps = SETS[set_name]
    # one: a collision (a few per cent of a large class) is drawn on by the parent
    cands = variant_candidates(ps, kind, seed, row["id"], 1)
    rendered = _render(ps, columns, row, stem, cands[0][2], sheet_figure) if cands else None
    return [(params, key) for params, key, _w in cands], rendered


def _students(ps: ProblemSet, table: Table, seed: str, kind: str, stems: dict[str, str],
              figure: Callable, workers: int) -> Iterator[dict[str, str]]:
    """Each student's rendering in roster order; the same bytes whatever ``workers`` is (a
    student gets the first acceptable variant not taken by an earlier student)."""
    taken: set = set()
    if workers <= 1:
        for row in table.rows:
            _params, w = draw_variant(ps, kind, seed, row["id"], taken)
            yield _render(ps, table.columns, row, stems[row["id"]], w, figure)
        return
    jobs = ((ps.name, kind, seed, row, stems[row["id"]], table.columns) for row in table.rows)
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        for row, (cands, rendered) in zip(table.rows, pool.imap(_speculate, jobs, chunksize=16),
                                          strict=True):
            j = next((j for j, (_p, key) in enumerate(cands) if key not in taken), None)
            if j == 0:
                taken.add(cands[0][1])
                yield rendered  # type: ignore[misc]
                continue
            if j is not None:
                taken.add(cands[j][1])
                w = Work(cands[j][0])
            else:  # all taken: draw on, as the sequential loop would
                _params, w = draw_variant(ps, kind, seed, row["id"], taken)
            yield _render(ps, table.columns, row, stems[row["id"]], w, figure)


def default_workers(n_students: int) -> int:
    """Processes for a class of ``n_students``: one for a small class; for a large one, one
    per available core (at most 4)."""
    if n_students < PARALLEL_FROM:
        return 1
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, min(cores, 4))


def _write_all(ps: ProblemSet, table: Table, seed: str, kind: str, stems: dict[str, str],
               tmp: Path, figure: Callable, bar: Progress, workers: int = 1) -> list[str]:
    students = tmp / "students"
    key = tmp / "key"
    students.mkdir()
    key.mkdir(mode=0o700)
    files = []
    out = _Out(key)
    try:
        f = out.f
        head = render.key_head(ps, len(table.rows))
        f["answers.json"].write("[\n")
        f["solutions.md"].write(f"<!-- {KEY_MARKER} -->\n\n" + head.markdown())
        f["solutions.html"].write(head.html_head().replace(
            "<body>\n", f"<!-- {KEY_MARKER} -->\n<body>\n", 1) + head.html_body())
        f["moodle.xml"].write(render.MOODLE_HEAD)
        f["gradebook.csv"].write(render.gradebook_head(ps, table.columns))
        f["submissions-template.csv"].write(render.template_head(ps))
        parts = _students(ps, table, seed, kind, stems, figure, workers)
        for i, (row, r) in enumerate(zip(table.rows, parts, strict=True)):
            stem = stems[row["id"]]
            _write(students / f"{stem}.md", r["md"])
            _write(students / f"{stem}.html", r["html"])
            files += [f"students/{stem}.md", f"students/{stem}.html"]
            f["answers.json"].write(("" if i == 0 else ",\n") + r["answers.json"])
            for n in KEY_FILES[1:]:
                f[n].write(r[n])
            bar.update(i + 1, "written")
        f["answers.json"].write("\n]\n")
        f["solutions.html"].write(render.Doc.HTML_TAIL)
        f["moodle.xml"].write(render.MOODLE_TAIL)
    finally:
        out.close()
    files += [f"key/{n}" for n in KEY_FILES]
    return files


def _carry_over(target: Path, tmp: Path, files: list[str]) -> None:
    """Copy into the new tree every file of the old target that the tool did not write (per
    the old manifest; all of them if it has none), refusing if one is in the way of a new
    file."""
    if not target.is_dir():
        return
    ours = set(read_manifest(target) or []) | {MANIFEST}
    new = set(files)
    for dirpath, _dirs, names in os.walk(target):
        for n in names:
            src = Path(dirpath) / n
            rel = src.relative_to(target).as_posix()
            if rel in ours:
                continue
            if rel in new:
                raise FourbarError(f"--out {target}: {rel} was not written by fourbar "
                                   "assignment and would be replaced; move it away first")
            dst = tmp / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            if src.is_symlink():
                os.symlink(os.readlink(src), dst)
            else:
                try:
                    os.link(src, dst)
                except OSError:
                    shutil.copy2(src, dst)


def _seal(tmp: Path, files: list[str]) -> None:
    """Permissions (the key: 0600 files in a 0700 folder) and the manifest, written last."""
    for n in KEY_FILES:
        os.chmod(tmp / "key" / n, 0o600)
    os.chmod(tmp / "key", 0o700)
    manifest = {"private": KEY_MARKER, "tool": "fourbar assignment", "files": sorted(files)}
    fd = os.open(tmp / MANIFEST, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(json.dumps(manifest, indent=0) + "\n")
    os.chmod(tmp, 0o755)


def _renameat2_exchange(a: Path, b: Path) -> None:
    """Atomically exchange the directories ``a`` and ``b`` (Linux ``renameat2``); OSError if
    the system cannot."""
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        raise OSError(errno.ENOSYS, "renameat2 not available") from None
    at_fdcwd, rename_exchange = -100, 2
    if fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) != 0:
        e = ctypes.get_errno()
        raise OSError(e, os.strerror(e))


exchange: Callable[[Path, Path], None] | None = _renameat2_exchange if sys.platform.startswith(
    "linux") else None
"""How two directories are exchanged (tests replace it to exercise the fallback)."""


def _swap_into_place(tmp: Path, target: Path) -> None:
    if not (target.exists() or target.is_symlink()):
        os.rename(tmp, target)
        return
    if exchange is not None:
        try:
            exchange(tmp, target)
        except OSError as exc:
            if exc.errno not in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EPERM):
                raise
        else:
            shutil.rmtree(tmp, ignore_errors=True)  # tmp now holds the old output
            return
    # two renames, the first undone if the second fails; a crash in between is recovered by
    # the next run (recover())
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=tmp.parent))
    os.rmdir(old)
    os.rename(target, old)
    try:
        os.rename(tmp, target)
    except BaseException:
        os.rename(old, target)
        raise
    shutil.rmtree(old, ignore_errors=True)
