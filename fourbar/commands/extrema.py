"""``fourbar extrema``: Tables III and IV for any linkage."""

from __future__ import annotations

import argparse

from fourbar.commands._common import add_links, dump, finite
from fourbar.extrema import extrema
from fourbar.linkage import Linkage

HELP = """\
For constant input rate theta1' = W, find in each assembly mode, as roots of polynomials (the
paper's resultant and short Chebyshev series of each branch, not a scan of a grid): the
extreme velocity ratios theta4'/theta1' (where dP13/dtheta1 = 0, the paper's Eq. 32, and the
collineation axis is perpendicular to the coupler), the poses where the ratio is exactly 1
because the coupler is parallel to the ground (Table II), and the extremes of the output
acceleration theta4'' (Table IV). Parallelograms, kites and rhombi have branches on
which the ratio is constant: those stretches are reported instead of extremes. Angles in
degrees in (-180, 180]."""


def _num(x: float) -> str:
    """4 decimals for ordinary sizes, 6 significant digits for very large or small ones."""
    return f"{x:.4f}" if x == 0 or 1e-3 <= abs(x) < 1e6 else f"{x:.6g}"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "extrema",
        help="extreme velocity ratios and output accelerations (Tables II-IV)",
        description=HELP,
        epilog="example:\n  fourbar extrema 5 6 8 2 --omega1 10      the paper's Tables III and IV",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_links(p)
    p.add_argument("--omega1", type=finite, default=1.0, metavar="W",
                   help="constant input rate theta1' in rad/s (default 1)")
    p.add_argument("--json", action="store_true", help="print one JSON object (for scripts)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    lk = Linkage(args.a1, args.a2, args.a3, args.a4)
    ex = extrema(lk, args.omega1).to_dict()
    if args.json:
        dump(ex)
        return 0
    kind = f" ({ex['special']})" if ex["special"] else ""
    print(f"{lk}: {lk.grashof}{kind}, theta1' = {args.omega1:g} rad/s")
    for m in ex["modes"]:
        print(f"\nmode {m['mode']}")
        print("  extreme ratios theta4'/theta1' (collineation axis perpendicular to the coupler):")
        for e in m["ratio_extrema"] or [None]:
            if e is None:
                print("    none")
                continue
            p13 = "inf" if e["P13"] is None else _num(e["P13"])
            print(f"    theta1 = {e['theta1']:10.4f}  ratio = {e['ratio']:8.4f} ({e['kind']})"
                  f"  P13 = {p13}")
        print("  unit ratio (coupler parallel to x0, P13 at infinity):")
        for e in m["unit_ratio"] or [None]:
            print("    none" if e is None else f"    theta1 = {e['theta1']:10.4f}")
        print("  extreme output accelerations theta4'':")
        for e in m["alpha4_extrema"] or [None]:
            if e is None:
                print("    none")
                continue
            print(f"    theta1 = {e['theta1']:10.4f}  theta4' = {e['omega4']:9.4f} rad/s"
                  f"  theta4'' = {e['alpha4']:10.4f} rad/s^2 ({e['kind']})")
        for c in m["constant_ratio"]:
            print(f"  theta1 in ({c['theta1_from']:g}, {c['theta1_to']:g}): {c['branch']} branch,"
                  f" theta4'/theta1' = {c['ratio']:g} identically")
        for note in m["notes"]:
            print(f"  note: {note}")
    return 0
