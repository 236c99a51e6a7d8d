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
cached on disk ($FOURBAR_CACHE, else ~/.cache/fourbar).

--json prints {"items": [...]}, one object per item with the keys id, kind, status
("verified" | "erratum"), severity ("" | "typo" | "error"), printed, correct, evidence, note."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("verify", help="verify the paper's equations and tables (errata)",
                       description=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help='print {"items": [...]} as JSON')
    p.add_argument("--errata", action="store_true", help="list only the errata")
    p.add_argument("--refresh", action="store_true", help="recompute, ignoring the cache")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from fourbar.paper.verify import report

    items = report(refresh=args.refresh)
    if args.errata:
        items = [it for it in items if it["status"] == "erratum"]
    if args.json:
        json.dump({"items": items}, sys.stdout, indent=1, sort_keys=True, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    n_err = sum(it["status"] == "erratum" for it in items)
    print(f"{len(items)} items: {len(items) - n_err} verified, {n_err} errata")
    for it in items:
        mark = "ok " if it["status"] == "verified" else "ERR"
        sev = f" ({it['severity']})" if it["severity"] else ""
        print(f"{mark} {it['id']}{sev}")
        if it["status"] == "erratum":
            print(f"      printed: {it['printed']}")
            print(f"      correct: {it['correct']}")
            print(f"      evidence: {it['evidence']}")
    return 0
