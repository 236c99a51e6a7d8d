"""The old name of the book's PDF command, kept so that existing instructions still work.

Usage::

    python scripts/course_pack.py [--site DIR] [--out FILE.pdf]

It is ``scripts/book_pdf.py`` (``make pdf``) with the old default output,
``build/course-pack.pdf`` (``build/course-pack-instructor.pdf`` for the instructor edition):
the course pack page (``docs/print.md``) is now the source of the whole-book PDF, with the
print stylesheet, page numbers, a table of contents and the answers in an appendix. Bad input:
one line on stderr, exit status 2, nothing written.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import book_pdf  # noqa: E402
from serve_static import serve  # noqa: E402, F401 - the old name of the local server

PACK_PAGE = book_pdf.BOOK_PAGE
PackError = book_pdf.BookError
build = book_pdf.build
chromium = book_pdf.chromium


def make_pack(site: Path | None, out: Path) -> Path:
    """Build the book (unless ``site`` is given), print it to ``out``."""
    return book_pdf.make_book(site, out)[0]


def main(argv: list[str] | None = None) -> int:
    return book_pdf.main(argv, prog="course_pack", default=book_pdf.default_out("course-pack"))


if __name__ == "__main__":
    sys.exit(main())
