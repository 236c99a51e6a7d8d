"""``fourbar grade``: score submitted numbers against an assignment's key."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from fourbar.assign.grading import grade, load_key, scores_csv, table_text
from fourbar.assign.marks import canvas_people, marks_csv, roster_columns
from fourbar.assign.roster import read_table
from fourbar.assign.safety import MANIFEST, is_key_file, printable, read_head
from fourbar.commands._common import dump
from fourbar.errors import FourbarError
from fourbar.store import atomic_write

HELP = """\
Score SUBMISSIONS (CSV: an 'id' column and one column per question, as in
DIR/key/submissions-template.csv) against the key DIR/key/answers.json. A number is correct
within the key's tolerance (modulo 360 degrees for an angle); one mark per question; a
non-finite or absurdly large number is wrong. Prints a table, one row per student of the key:
ok, wrong, blank, 'not a number', or - (no row). Ids of the submissions that are not in the
key are skipped and listed on stderr. --csv never overwrites the key, the submissions or any
file but an earlier marks file.

--csv writes the detail (1/0 per question; 0 for a student with no submission). For the LMS
gradebook use --marks FILE: one score column, an EMPTY score (no grade, not 0) for a student
with no submission, and the student's id under the header of the LMS user field it must
equal. Moodle (Grades > Import > CSV file): map "ID number" to the user field of the same
name (--map-to idnumber, username or email) and the score column to a grade item. Canvas
(Grades > Import): the id goes in "SIS User ID" or "SIS Login ID" (--map-to sis-user-id or
sis-login-id). --id-column COL takes the id from another roster column (email, username).
Every student of the key must be a user of the course: Moodle stops the whole import at an
unknown one. Never import DIR/key/gradebook.csv: it is the answer key, not grades."""

MARKS_HEADER_END = ",score,max"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "grade",
        help="score submissions against an assignment key",
        description=HELP,
        epilog="example:\n  fourbar grade --key hw3/key/answers.json subs.csv --csv marks.csv",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("submissions", metavar="SUBMISSIONS.csv", help="the submitted answers")
    p.add_argument("--key", required=True, metavar="JSON", help="answers.json of the assignment")
    p.add_argument("--json", action="store_true", help="print the full result as JSON")
    p.add_argument("--csv", metavar="FILE", help="also write marks for a gradebook to FILE")
    p.add_argument("--marks", metavar="FILE",
                   help="write the marks file for an LMS gradebook import to FILE")
    p.add_argument("--lms", default="moodle", choices=("moodle", "canvas"),
                   help="the LMS of --marks (default moodle)")
    p.add_argument("--id-column", default="id", metavar="COL",
                   help="the roster column whose value the LMS knows the student by "
                   "(default id)")
    p.add_argument("--map-to", metavar="FIELD",
                   help="the LMS user field the id equals: idnumber (default), username, email "
                   "for Moodle; sis-user-id (default), sis-login-id for Canvas")
    p.add_argument("--canvas-export", metavar="CSV",
                   help="with --lms canvas: the course's own gradebook export (Grades > Export), "
                   "to fill in each student's Canvas ID, name and section (recommended)")
    p.add_argument("--item", default=None, metavar="NAME",
                   help="the grade column's name (default 'fourbar SET')")
    p.set_defaults(func=run)


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.absolute().resolve() == b.absolute().resolve()


def _is_marks_file(p: Path) -> bool:
    """An earlier output of ``grade --csv``: its header line ends with ``,score,max``."""
    head = read_head(p, 65536)
    return head is not None and head.split(b"\n", 1)[0].rstrip(b"\r").endswith(
        MARKS_HEADER_END.encode())


def check_csv_target(out: Path, name: str, inputs: list[Path]) -> None:
    """Refuse a --csv target that is a directory, an input, a key file, inside an assignment's
    folder, or an existing file that is not an earlier marks file."""
    if not out.absolute().resolve().parent.is_dir():
        raise FourbarError(f"--csv {name}: the directory does not exist")
    if out.is_dir():
        raise FourbarError(f"--csv {name}: is a directory, give a file name")
    for p in inputs:
        if _same_file(out, p):
            raise FourbarError(f"--csv {name}: is one of the input files; give another name")
    real = out.absolute().resolve()
    for d in real.parents:
        if (d / MANIFEST).is_file():
            raise FourbarError(f"--csv {name}: inside the assignment {d}; write marks elsewhere")
    if out.exists() or out.is_symlink():
        if out.is_symlink() or is_key_file(out) or not _is_marks_file(out):
            raise FourbarError(f"--csv {name}: exists and is not a marks file of fourbar grade; "
                               "refusing to overwrite it")


def _write_csv(out: Path, name: str, text: str, what: str = "--csv") -> None:
    try:
        atomic_write(out.absolute(), text.encode("utf-8"), parents=False)
    except OSError as exc:
        raise FourbarError(f"{what} {name}: cannot write there ({exc.strerror})") from None


def check_marks_target(out: Path, name: str, inputs: list[Path], head: str) -> None:
    """Refuse a --marks target that is a directory, an input, a key file, inside an
    assignment's folder, or an existing file other than an earlier marks file with the same
    header line."""
    if not out.absolute().resolve().parent.is_dir():
        raise FourbarError(f"--marks {name}: the directory does not exist")
    if out.is_dir():
        raise FourbarError(f"--marks {name}: is a directory, give a file name")
    for p in inputs:
        if _same_file(out, p):
            raise FourbarError(f"--marks {name}: is one of the input files; give another name")
    for d in out.absolute().resolve().parents:
        if (d / MANIFEST).is_file():
            raise FourbarError(f"--marks {name}: inside the assignment {d}; write marks "
                               "elsewhere")
    if out.exists() or out.is_symlink():
        first = (read_head(out, 65536) or b"").split(b"\n", 1)[0].rstrip(b"\r")
        if out.is_symlink() or is_key_file(out) or first != head.encode("utf-8"):
            raise FourbarError(f"--marks {name}: exists and is not an earlier marks file of "
                               "the same kind; refusing to overwrite it")


def run(args: argparse.Namespace) -> int:
    if args.csv:
        check_csv_target(Path(args.csv), args.csv, [Path(args.key), Path(args.submissions)])
    key = load_key(args.key)
    subs = read_table(args.submissions, "submissions")
    unknown: list[str] = []
    results = grade(key, subs, unknown)
    marks = None
    if args.marks:
        sets = sorted({e.set for e in key})
        item = args.item if args.item is not None else f"fourbar {' '.join(sets)}".strip()
        if args.canvas_export and args.lms != "canvas":
            raise FourbarError("--canvas-export: only with --lms canvas")
        people = canvas_people(args.canvas_export) if args.canvas_export else None
        marks = marks_csv(results, roster_columns(args.key), args.lms, args.id_column,
                          args.map_to, item, people)
        if args.csv and (Path(args.marks).absolute() == Path(args.csv).absolute()
                         or _same_file(Path(args.marks), Path(args.csv))):
            raise FourbarError("--marks: give a file other than --csv")
        check_marks_target(Path(args.marks), args.marks,
                           [Path(args.key), Path(args.submissions)], marks.split("\n", 1)[0])
    if args.csv:
        _write_csv(Path(args.csv), args.csv, scores_csv(results))
    if marks is not None:
        _write_csv(Path(args.marks), args.marks, marks, "--marks")
    if args.json:
        dump(results)
    else:
        sys.stdout.write(table_text(results))
    if unknown:
        shown = ", ".join(printable(u) for u in unknown[:20]) + (" ..." if len(unknown) > 20
                                                                 else "")
        print(f"fourbar grade: {len(unknown)} id(s) of the submissions not in the key, not "
              f"graded: {shown}", file=sys.stderr)
    return 0
