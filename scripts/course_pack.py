"""Print the course pack (every lecture on one page, ``docs/print.md``) to PDF.

Usage::

    python scripts/course_pack.py [--site DIR] [--out FILE.pdf]

Without ``--site`` the book is built first (``mkdocs build --strict`` into a temporary
directory; ``FOURBAR_EDITION`` picks the edition as for any build). The site is then served on
127.0.0.1 and headless Chromium (``chromium --headless --no-sandbox --print-to-pdf=...``; the
binary is ``$CHROMIUM`` or Debian's ``/usr/bin/chromium``) prints ``print/`` once its math is
typeset. Default output: ``build/course-pack.pdf`` (``build/course-pack-instructor.pdf`` for
the instructor edition; ``build/`` is git-ignored). Bad input: one line on stderr, exit status
2, nothing written.
"""

from __future__ import annotations

import argparse
import functools
import os
import shutil
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACK_PAGE = "print/"
#: Virtual time Chromium gives the page's scripts (KaTeX) before printing, in milliseconds.
BUDGET_MS = "30000"


class PackError(Exception):
    """Something the user can fix; printed as one line."""


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - stdlib name
        pass


@contextmanager
def serve(site: Path) -> Iterator[str]:
    """Serve ``site`` on 127.0.0.1 (a free port) for the duration of the block."""
    handler = functools.partial(_Quiet, directory=str(site))
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()


def build(dest: Path) -> None:
    """The strict build of the book into ``dest``."""
    proc = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "--site-dir", str(dest)],
        cwd=ROOT, capture_output=True, text=True, check=False,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    if proc.returncode != 0:
        lines = [x for x in proc.stderr.splitlines() if x.strip() and "│" not in x]
        raise PackError(f"the book does not build: {(lines or ['(no output)'])[-1].strip()}")


def chromium() -> str:
    exe = os.environ.get("CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(exe).is_file():
        raise PackError(f"no Chromium at {exe} (install Debian's chromium, or set CHROMIUM)")
    return exe


def print_pdf(url: str, out: Path, profile: Path) -> None:
    """Headless Chromium prints ``url`` to ``out`` (written atomically)."""
    tmp = out.with_name(out.name + ".tmp")
    cmd = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={profile}", "--no-pdf-header-footer",
           f"--virtual-time-budget={BUDGET_MS}", "--run-all-compositor-stages-before-draw",
           f"--print-to-pdf={tmp}", url]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
    except subprocess.TimeoutExpired:
        tmp.unlink(missing_ok=True)
        raise PackError("Chromium did not finish printing within 300 s") from None
    if proc.returncode != 0 or not tmp.is_file() or tmp.stat().st_size == 0:
        tmp.unlink(missing_ok=True)
        tail = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise PackError(f"Chromium could not print {url}: {tail}")
    if not tmp.read_bytes().startswith(b"%PDF"):
        tmp.unlink(missing_ok=True)
        raise PackError("Chromium wrote something that is not a PDF")
    tmp.replace(out)


def make_pack(site: Path | None, out: Path) -> Path:
    """Build the book (unless ``site`` is given), print its course pack to ``out``."""
    if site is not None and not (site / "print" / "index.html").is_file():
        raise PackError(f"--site: {site} has no course pack (print/index.html); build it first")
    if not out.parent.is_dir():
        raise PackError(f"--out: directory {out.parent} does not exist")
    with tempfile.TemporaryDirectory(prefix="fourbar-pack-") as tmp:
        if site is None:
            site = Path(tmp) / "site"
            build(site)
        with serve(site) as base:
            print_pdf(base + PACK_PAGE, out, Path(tmp) / "profile")
    return out


def main(argv: list[str] | None = None) -> int:
    instructor = os.environ.get("FOURBAR_EDITION", "").strip().lower() == "instructor"
    default = "build/course-pack-instructor.pdf" if instructor else "build/course-pack.pdf"
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--site", type=Path, help="a built site (default: build the book now)")
    parser.add_argument("--out", type=Path, default=Path(default), help=f"default {default}")
    args = parser.parse_args(argv)
    if args.out == Path(default):
        (ROOT / "build").mkdir(exist_ok=True)
        args.out = ROOT / default
    try:
        out = make_pack(args.site, args.out.resolve())
    except PackError as exc:
        print(f"course_pack: {exc}", file=sys.stderr)
        return 2
    print(f"course_pack: wrote {out} ({out.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
