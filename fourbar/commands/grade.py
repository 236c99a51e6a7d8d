"""``fourbar grade``: score submitted numbers against an assignment's key."""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from fourbar.assign.grading import grade, load_key, scores_csv, table_text
from fourbar.assign.roster import read_table
from fourbar.assign.safety import MANIFEST, is_key_file, printable, read_head
from fourbar.commands._common import dump
from fourbar.errors import FourbarError

HELP = """\
Score SUBMISSIONS (CSV: an 'id' column and one column per question, as in
DIR/key/submissions-template.csv) against the key DIR/key/answers.json. A number is correct
within the key's tolerance (modulo 360 degrees for an angle); one mark per question; a
non-finite or absurdly large number is wrong. Prints a table, one row per student of the key:
ok, wrong, blank, 'not a number', or - (no row). Ids of the submissions that are not in the
key are skipped and listed on stderr. --csv never overwrites the key, the submissions or any
file but an earlier marks file."""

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


def _write_csv(out: Path, name: str, text: str) -> None:
    parent = out.absolute().resolve().parent
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", dir=parent)
    except OSError as exc:
        raise FourbarError(f"--csv {name}: cannot write there ({exc.strerror})") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, out)
    except OSError as exc:
        os.unlink(tmp)
        raise FourbarError(f"--csv {name}: cannot write there ({exc.strerror})") from None
    except BaseException:
        os.unlink(tmp)
        raise


def run(args: argparse.Namespace) -> int:
    if args.csv:
        check_csv_target(Path(args.csv), args.csv, [Path(args.key), Path(args.submissions)])
    key = load_key(args.key)
    subs = read_table(args.submissions, "submissions")
    unknown: list[str] = []
    results = grade(key, subs, unknown)
    if args.csv:
        _write_csv(Path(args.csv), args.csv, scores_csv(results))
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
