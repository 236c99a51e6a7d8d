"""A cold build's slowest results computed beside it, in a second process (issue 21).

A cold build spends most of its time on two package results that live in the package's own
cache (:mod:`fourbar.symbolic.cache`, not the block cache): the symbolic derivations
(``fourbar.symbolic.equations()``) and, from them, the paper's verification report
(``fourbar.paper.verify.report()``). Neither depends on anything the build does, so when the
report is not cached yet :func:`start` computes both in a child process while the build draws
its figures and renders the pages that need neither. The build then *waits* for them
(:meth:`Prefetch.wait`) instead of computing them again: each is computed once, by the child,
and read back from the package cache, whose entries are verified by their hash. The bytes of
the site are the same either way (the results are pure functions of the sources).

The child says ``symbolic`` and ``report`` on its stdout as each is stored. If it fails, the
build computes what it needs itself, as without prefetching (the error, if any, is then the
build's own). ``FOURBAR_SITE_PREFETCH=0`` switches it off.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterable
from pathlib import Path

#: The stages the child reports, in order.
STAGES = ("symbolic", "report")

_CODE = """
import sys
sys.path.insert(0, sys.argv[1])
from fourbar import symbolic
symbolic.equations()
print("symbolic", flush=True)
from fourbar.paper import verify
verify.report()
print("report", flush=True)
"""


class Prefetch:
    """A running child computing :data:`STAGES`; :meth:`wait` blocks until one is stored."""

    def __init__(self, proc: subprocess.Popen[str] | None) -> None:
        self.proc = proc
        self.done: set[str] = set()

    def wait(self, stage: str) -> None:
        """Return once ``stage`` is in the package cache, or the child has ended (the caller
        then computes it itself, as without prefetching)."""
        proc = self.proc
        if proc is None or stage in self.done or proc.stdout is None:
            return
        while stage not in self.done:
            line = proc.stdout.readline()
            if not line:  # the child ended (or failed): nothing more will come
                self.close()
                return
            self.done.add(line.strip())

    def close(self) -> None:
        """Wait for the child to end (it is stopped if the build ends first)."""
        proc, self.proc = self.proc, None
        if proc is None:
            return
        if proc.poll() is None and not all(s in self.done for s in STAGES):
            proc.terminate()  # the build ended early (an error): do not leave it running
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:  # pragma: no cover - a stuck child
            proc.kill()
            proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()


def wanted(page_dirs: Iterable[Path]) -> bool:
    """True if a page under ``page_dirs`` shows the verification report (a small book that
    does not, such as a test's, is built without a child)."""
    for d in page_dirs:
        for p in sorted(d.rglob("*.md")) if d.is_dir() else []:
            if "<!-- fourbar:verify" in p.read_text(encoding="utf-8", errors="replace"):
                return True
    return False


def start(root: Path, page_dirs: Iterable[Path] | None = None) -> Prefetch:
    """Start the child for the book at ``root`` when one of its pages (under ``page_dirs``,
    default ``docs/`` and ``lectures/``) shows the verification report and the report is not
    in the package cache yet (a warm build starts nothing)."""
    if os.environ.get("FOURBAR_SITE_PREFETCH", "1") == "0":
        return Prefetch(None)
    if not wanted(page_dirs if page_dirs is not None else [root / "docs", root / "lectures"]):
        return Prefetch(None)
    try:
        from fourbar.paper.verify import report_key
        from fourbar.symbolic.cache import entry_path

        if entry_path("report", report_key()).is_file():
            return Prefetch(None)
    except (ImportError, OSError):
        return Prefetch(None)
    try:
        proc = subprocess.Popen([sys.executable, "-c", _CODE, str(root)], cwd=root,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, text=True)
    except OSError:
        return Prefetch(None)
    return Prefetch(proc)
