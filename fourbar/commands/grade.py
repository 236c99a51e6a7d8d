"""``fourbar grade``: score submitted numbers against an assignment's key."""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from fourbar.assign.grading import grade, load_key, scores_csv, table_text
from fourbar.assign.roster import read_table
from fourbar.commands._common import dump
from fourbar.errors import FourbarError

HELP = """\
Score SUBMISSIONS (CSV: an 'id' column and one column per question, as in
DIR/key/submissions-template.csv) against the key DIR/key/answers.json. A number is correct
within the key's tolerance (modulo 360 degrees for an angle); one mark per question. Prints a
table, one row per student of the key: ok, wrong, blank, 'not a number', or - (no row)."""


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


def run(args: argparse.Namespace) -> int:
    key = load_key(args.key)
    subs = read_table(args.submissions, "submissions")
    results = grade(key, subs)
    if args.csv:
        out = Path(args.csv)
        if not out.resolve().parent.is_dir():
            raise FourbarError(f"--csv {args.csv}: the directory does not exist")
        if out.is_dir():
            raise FourbarError(f"--csv {args.csv}: is a directory, give a file name")
        try:
            fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", dir=out.resolve().parent)
        except OSError as exc:
            raise FourbarError(f"--csv {args.csv}: cannot write there ({exc.strerror})") from None
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
                f.write(scores_csv(results))
            os.replace(tmp, out)
        except OSError as exc:
            os.unlink(tmp)
            raise FourbarError(f"--csv {args.csv}: cannot write there ({exc.strerror})") from None
        except BaseException:
            os.unlink(tmp)
            raise
    if args.json:
        dump(results)
    else:
        sys.stdout.write(table_text(results))
    return 0
