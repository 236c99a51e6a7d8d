"""``fourbar verify``: every numbered equation, table cell and numeric claim of the paper held
against the sympy derivation and independent numerics."""

from __future__ import annotations

import argparse
import json
import sys

HELP = """\
Compare each of the paper's printed equations with its sympy derivation (equal up to a
non-zero factor or rearrangement) and with loop-closure numerics at random configurations of
both assembly modes, and each table cell with an independent 30-digit computation. Results are
cached on disk in a private directory ($FOURBAR_CACHE, else ~/.cache/fourbar, else a per-user
0700 folder in the temp dir), each entry checked by its content hash and recomputed if damaged.

Verdicts: verified (the printed item is right); erratum (the paper prints something wrong);
transcription (our source text, a text conversion of the paper, is damaged here: check the
published PDF); quoted (a claim the paper quotes from another author and itself disputes).

--json prints {"items": [...]}, one object per item with the keys id, label (a reader's
heading, e.g. "Eq. (30): thetadot3/thetadot2"), title (the same), kind, verdict, status (the
legacy two-valued form: "erratum" for an erratum, else "verified"), severity ("" | "typo" |
"error"), printed, correct, evidence, note."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("verify", help="verify the paper's equations and tables (errata)",
                       description=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help='print {"items": [...]} as JSON')
    p.add_argument("--errata", action="store_true",
                   help="list only the errata (verdict erratum)")
    p.add_argument("--refresh", action="store_true", help="recompute, ignoring the cache")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from fourbar.paper.verify import VERDICTS, report

    items = report(refresh=args.refresh)
    if args.errata:
        items = [it for it in items if it["verdict"] == "erratum"]
    if args.json:
        json.dump({"items": items}, sys.stdout, indent=1, sort_keys=True, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    counts = {v: sum(it["verdict"] == v for it in items) for v in VERDICTS}
    print(f"{len(items)} items: {counts['verified']} verified, {counts['erratum']} errata, "
          f"{counts['transcription']} transcription, {counts['quoted']} quoted")
    for it in items:
        sev = f" ({it['severity']})" if it["severity"] else ""
        print(f"{MARKS[it['verdict']]} {it['id']}{sev}: {it['label']}")
        if it["verdict"] != "verified":
            print(f"      printed: {it['printed']}")
            print(f"      correct: {it['correct']}")
            print(f"      evidence: {it['evidence']}")
    return 0


MARKS = {"verified": "ok ", "erratum": "ERR", "transcription": "TXT", "quoted": "QUO"}
"""The mark printed before each item, per verdict."""
