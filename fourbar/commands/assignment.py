"""``fourbar assignment``: a different linkage for every student, with a private key."""

from __future__ import annotations

import argparse
import sys

from fourbar.assign.roster import count_roster, read_table
from fourbar.assign.sets import SETS, get_set
from fourbar.errors import FourbarError
from fourbar.linkage import GRASHOF_CLASSES

HELP = """\
Draw each student's linkage, input angle and assembly mode from the private SEED and the
student's id (HMAC-SHA256, so nobody without the seed can compute a variant), with nice values
(lengths in steps of 0.5, whole degrees), of the requested Grashof class, away from singular
poses, and different for every student. Writes, atomically (nothing if anything fails):

  DIR/students/ID.md, ID.html     one sheet per student with their figure, no answers
  DIR/key/answers.json            [{"id", "params": {"links", "theta1", "mode", ...},
                                    "answers": {name: number}, "tolerances": {...}}, ...]
  DIR/key/solutions.md, .html     the readable key with the worked steps
  DIR/key/moodle.xml              Moodle numerical questions with tolerances
  DIR/key/gradebook.csv           answers and tolerances, one row per student
  DIR/key/submissions-template.csv  the file `fourbar grade` scores

Same seed and roster: byte-identical output. Keep the seed and DIR/key private."""


def register(sub: argparse._SubParsersAction) -> None:
    sets = ", ".join(f"{n} ({s.title}, {s.lecture})" for n, s in SETS.items())
    p = sub.add_parser(
        "assignment",
        help="per-student assignments with private solution keys",
        description=HELP,
        epilog="problem sets: " + sets + "\n\nexamples:\n"
        "  fourbar assignment --roster class.csv --seed 'term 2025 secret' --out hw3\n"
        "  fourbar assignment --count 30 --seed s --out hw4 --set acceleration --kind drag-link",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    who = p.add_mutually_exclusive_group(required=True)
    who.add_argument("--roster", metavar="CSV", help="roster: CSV with an 'id' column (UTF-8)")
    who.add_argument("--count", metavar="N", help="N anonymous students instead of a roster")
    seed = p.add_mutually_exclusive_group(required=True)
    seed.add_argument("--seed", metavar="S", help="the private seed (any text)")
    seed.add_argument("--seed-file", metavar="FILE",
                      help="read the seed from FILE's first line (keeps it out of shell history)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (new or empty)")
    p.add_argument("--set", default="velocity", metavar="NAME",
                   help=f"problem set: {', '.join(SETS)} (default velocity)")
    p.add_argument("--kind", default="crank-rocker", metavar="CLASS",
                   help="Grashof class of every linkage: " + ", ".join(
                       k for k in GRASHOF_CLASSES if k != "change-point")
                   + " (default crank-rocker; extreme-ratios needs crank-rocker or drag-link)")
    p.add_argument("--force", action="store_true", help="replace DIR if it is not empty")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="progress on stderr even when it is not a terminal")
    bar.add_argument("--no-progress", dest="progress", action="store_false",
                     help="no progress bar (default: a bar when stderr is a terminal)")
    p.set_defaults(func=run)


def _count(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise FourbarError(f"--count: {text!r} is not a whole number") from None
    if not 1 <= n <= 100000:
        raise FourbarError(f"--count: {n} is out of range (1 to 100000)")
    return n


def _seed_from_file(path: str) -> str:
    try:
        with open(path, encoding="utf-8") as f:
            line = f.readline().strip()
    except FileNotFoundError:
        raise FourbarError(f"--seed-file {path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise FourbarError(f"--seed-file {path}: cannot read ({exc})") from None
    if not line:
        raise FourbarError(f"--seed-file {path}: the first line is empty")
    return line


def run(args: argparse.Namespace) -> int:
    from fourbar.assign.build import generate

    ps = get_set(args.set)
    if args.kind not in GRASHOF_CLASSES or args.kind == "change-point":
        raise FourbarError(f"--kind: unknown class {args.kind!r} (choose from "
                           f"{', '.join(ps.kinds)})")
    if args.kind not in ps.kinds:
        raise FourbarError(f"--kind {args.kind}: set {ps.name!r} needs one of "
                           f"{', '.join(ps.kinds)}")
    if args.seed_file is not None:
        args.seed = _seed_from_file(args.seed_file)
    if not args.seed:
        raise FourbarError("--seed: must not be empty")
    table = count_roster(_count(args.count)) if args.count is not None else read_table(
        args.roster, "--roster")
    summary = generate(ps, table, args.seed, args.kind, args.out, args.force, args.progress)
    print(f"{summary['students']} students, set {ps.name} ({ps.title}), {args.kind}: "
          f"sheets in {args.out}/students, key in {args.out}/key (keep it private)",
          file=sys.stdout)
    return 0
