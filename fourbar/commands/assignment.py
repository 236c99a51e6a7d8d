"""``fourbar assignment``: a different linkage for every student, with a private key."""

from __future__ import annotations

import argparse
import sys

from fourbar.assign.roster import count_roster, read_table
from fourbar.assign.safety import HOW_TO_SEED, check_seed, new_secret, read_seed_file
from fourbar.assign.sets import DRAWABLE, SETS, get_set
from fourbar.errors import FourbarError

HELP = """\
Draw each student's linkage, input angle and assembly mode from the private SEED and the
student's id (HMAC-SHA256, so nobody without the seed can compute a variant), with nice values
(lengths in steps of 0.5, whole degrees), of the requested Grashof class, away from singular
poses, and different for every student. Writes, atomically (nothing if anything fails):

  DIR/students/ID.md, ID.html     one sheet per student with their figure, no answers
  DIR/key/answers.json            [{"id", "params": {"links", "theta1", "mode", ...},
                                    "answers": {name: number}, "tolerances": {...}}, ...]
  DIR/key/solutions.md, .html     the readable key with the worked steps
  DIR/key/moodle.xml              a Moodle category per student (one quiz per student:
                                  Moodle cannot give category X to student X alone)
  DIR/key/gradebook.csv           the ANSWER KEY as a table (answers, tolerances): never
                                  import it into a gradebook; import `fourbar grade --marks`
  DIR/key/submissions-template.csv  the file `fourbar grade` scores

Two ways into an LMS (docs/instructors/lms-keyed.md, lms-pool.md):
  keyed sheets   hand out the sheets, score with `fourbar grade`, import its --marks file
  LMS-graded     --export moodle-pool --variants N --out pool.xml: a Moodle category of N
                 verified variants per question (figure, units, typing rules) for a quiz of
                 "random question from category" slots, graded by Moodle; every student
                 gets some variant, not their keyed one. --export prairielearn --out DIR:
                 a PrairieLearn question per set whose server.py draws the variant from
                 PrairieLearn's seed with fourbar. Pool variants never equal a keyed one.

Same seed and roster: byte-identical output. The seed must be strong (at least 128 random
bits): make one with --new-secret FILE (256 bits from the system's secure generator, a file of
mode 0600 that is never overwritten) and pass --seed-file FILE. Keep the seed file and DIR/key
private, and DIR outside the site's folders (docs/, lectures/, site/): the command refuses
them."""


def register(sub: argparse._SubParsersAction) -> None:
    sets = ", ".join(f"{n} ({s.title}, {s.lecture})" for n, s in SETS.items())
    p = sub.add_parser(
        "assignment",
        help="per-student assignments with private solution keys",
        description=HELP,
        epilog="problem sets: " + sets + "\n\nexamples:\n"
        "  fourbar assignment --new-secret ~/private/course.seed\n"
        "  fourbar assignment --roster class.csv --seed-file ~/private/course.seed --out hw3\n"
        "  fourbar assignment --count 30 --seed-file ~/private/course.seed --out hw4 "
        "--set acceleration --kind drag-link\n"
        "  fourbar assignment --export moodle-pool --variants 40 --set velocity "
        "--seed-file ~/private/course.seed --out velocity-pool.xml\n"
        "  fourbar assignment --export prairielearn --set all --out pl-fourbar",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--new-secret", metavar="FILE",
                   help="write a new random seed to FILE (mode 0600; never overwrites) and stop")
    who = p.add_mutually_exclusive_group()
    who.add_argument("--roster", metavar="CSV", help="roster: CSV with an 'id' column (UTF-8)")
    who.add_argument("--count", metavar="N", help="N anonymous students instead of a roster")
    seed = p.add_mutually_exclusive_group()
    seed.add_argument("--seed-file", metavar="FILE",
                      help="read the seed from FILE's first line (made by --new-secret)")
    seed.add_argument("--seed", metavar="S",
                      help="the seed itself (at least 128 random bits; visible in shell history "
                      "and the process list: prefer --seed-file)")
    p.add_argument("--out", metavar="DIR", help="output directory (new or empty)")
    p.add_argument("--set", default="velocity", metavar="NAME",
                   help=f"problem set: {', '.join(SETS)} (default velocity; 'all' with "
                   "--export prairielearn)")
    p.add_argument("--kind", default="crank-rocker", metavar="CLASS",
                   help="Grashof class of every linkage: " + ", ".join(DRAWABLE)
                   + " (default crank-rocker; extreme-ratios needs crank-rocker or drag-link)")
    p.add_argument("--export", choices=("moodle-pool", "prairielearn"), metavar="FORMAT",
                   help="instead of sheets: moodle-pool (a Moodle XML file --out FILE.xml of "
                   "--variants N variants per question, for random-question quizzes) or "
                   "prairielearn (a course fragment --out DIR); --set all exports every set")
    p.add_argument("--variants", metavar="N", default="50",
                   help="variants per question in a moodle-pool export (default 50)")
    p.add_argument("--force", action="store_true",
                   help="replace the files of an earlier run in DIR (other files are kept)")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="progress on stderr even when it is not a terminal")
    bar.add_argument("--no-progress", dest="progress", action="store_false",
                     help="no progress bar (default: a bar when stderr is a terminal)")
    p.set_defaults(func=run, parser=p)


def _count(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise FourbarError(f"--count: {text!r} is not a whole number") from None
    if not 1 <= n <= 100000:
        raise FourbarError(f"--count: {n} is out of range (1 to 100000)")
    return n


def run(args: argparse.Namespace) -> int:
    from fourbar.assign.build import generate

    if args.new_secret is not None:
        new_secret(args.new_secret)
        print(f"new secret seed in {args.new_secret} (mode 0600): keep it private and pass "
              f"--seed-file {args.new_secret}", file=sys.stdout)
        return 0
    if args.export is not None:
        return _export(args)
    if args.roster is None and args.count is None:
        args.parser.error("one of the arguments --roster --count is required")
    if args.out is None:
        args.parser.error("the argument --out is required")
    if args.seed is None and args.seed_file is None:
        raise FourbarError(f"assignment: a secret seed is required; {HOW_TO_SEED}")
    ps = get_set(args.set)
    if args.kind not in DRAWABLE:
        raise FourbarError(f"--kind: unknown class {args.kind!r} (choose from "
                           f"{', '.join(ps.kinds)})")
    if args.kind not in ps.kinds:
        raise FourbarError(f"--kind {args.kind}: set {ps.name!r} needs one of "
                           f"{', '.join(ps.kinds)}")
    seed = read_seed_file(args.seed_file) if args.seed_file is not None else check_seed(
        args.seed)
    table = count_roster(_count(args.count)) if args.count is not None else read_table(
        args.roster, "--roster")
    summary = generate(ps, table, seed, args.kind, args.out, args.force, args.progress)
    print(f"{summary['students']} students, set {ps.name} ({ps.title}), {args.kind}: "
          f"sheets in {args.out}/students, key in {args.out}/key (keep it private)",
          file=sys.stdout)
    return 0


def _export_sets(args: argparse.Namespace) -> list:
    sets = list(SETS.values()) if args.set == "all" else [get_set(args.set)]
    for ps in sets:
        if args.kind not in DRAWABLE:
            raise FourbarError(f"--kind: unknown class {args.kind!r} (choose from "
                               f"{', '.join(DRAWABLE)})")
        if args.kind not in ps.kinds:
            raise FourbarError(f"--kind {args.kind}: set {ps.name!r} needs one of "
                               f"{', '.join(ps.kinds)}")
    return sets


def _export(args: argparse.Namespace) -> int:
    """``--export``: an LMS-graded pool (Moodle XML) or PrairieLearn questions."""
    if args.out is None:
        args.parser.error("the argument --out is required")
    if args.roster is not None or args.count is not None:
        raise FourbarError("--export: takes no --roster or --count (the LMS hands out the "
                           "variants)")
    sets = _export_sets(args)
    if args.export == "prairielearn":
        from fourbar.assign.prairielearn import export_files, write_export

        write_export(export_files(sets, args.kind), args.out, args.force)
        print(f"PrairieLearn questions for {', '.join(ps.name for ps in sets)} ({args.kind}) "
              f"in {args.out}: see {args.out}/README-fourbar.md", file=sys.stdout)
        return 0
    from fourbar.assign.moodle import write_pool

    if len(sets) != 1:
        raise FourbarError("--export moodle-pool: give one --set (one file per set)")
    if args.seed is None and args.seed_file is None:
        raise FourbarError(f"--export moodle-pool: a secret seed is required; {HOW_TO_SEED}")
    seed = read_seed_file(args.seed_file) if args.seed_file is not None else check_seed(
        args.seed)
    try:
        n = int(args.variants)
    except ValueError:
        raise FourbarError(f"--variants: {args.variants!r} is not a whole number") from None
    write_pool(sets[0], args.kind, seed, n, args.out, args.force)
    print(f"Moodle pool: {n} variants of each of the {len(sets[0].questions)} questions of "
          f"{sets[0].name} ({args.kind}) in {args.out} (private: it holds the answers)",
          file=sys.stdout)
    return 0
