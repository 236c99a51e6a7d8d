"""``fourbar curve``: the implicit coupler curve of a point and its real singular points."""

from __future__ import annotations

import argparse

from fourbar.commands._common import add_links, dump, finite
from fourbar.coupler_curve import coupler_curve
from fourbar.linkage import Linkage

HELP = """\
The coupler curve of the point at (U, V) in the coupler's frame (origin P12, x axis from P12
towards P23, y axis to its left) as an algebraic curve F(x, y) = 0 in the ground frame: the
coupler angle eliminated exactly (sympy, rational arithmetic on the lengths as typed), so F
has integer coefficients. A general four-bar coupler curve has degree 6 and its highest terms
are a multiple of (x^2 + y^2)^3 (a tricircular sextic); a point on a joint gives a circle.

It also prints the real singular points: crunodes (the curve crosses itself: two poses put
the point in the same place), acnodes (an isolated real point the linkage never reaches) and
cusps (the point stops there: it is the coupler's instant centre P13 at that pose), found as
common roots of resultants, isolated exactly and refined to 50 digits. The count of non-real
singular points is given too (a general curve has three in the finite plane)."""

EXAMPLES = """\
examples:
  fourbar curve 2 4 5 6 --coupler 2 0            the midpoint of a crank-rocker's coupler
  fourbar curve 7 13 8 16 --coupler 5 4 --json   a triple-rocker's curve, for scripts
"""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "curve",
        help="implicit coupler curve of a coupler point and its singular points",
        description=HELP,
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_links(p)
    p.add_argument("--coupler", type=finite, nargs=2, metavar=("U", "V"), required=True,
                   help="the point: U along P12->P23 from P12, V to its left (lengths)")
    p.add_argument("--json", action="store_true", help="print one JSON object (for scripts)")
    p.set_defaults(func=run)


def _term(i: int, j: int, c: int) -> str:
    mono = "*".join(f"{s}^{k}" if k > 1 else s for s, k in (("x", i), ("y", j)) if k)
    return f"{c}{'*' + mono if mono else ''}"


def run(args: argparse.Namespace) -> int:
    lk = Linkage(args.a1, args.a2, args.a3, args.a4)
    u, v = args.coupler
    cc = coupler_curve(lk, u, v)
    if args.json:
        dump(cc.to_dict())
        return 0
    print(f"{lk}: {lk.grashof}, coupler point (u, v) = ({u:g}, {v:g})")
    print(f"implicit coupler curve F(x, y) = 0, degree {cc.degree}, {len(cc.terms)} terms:")
    print("  F = " + "\n    + ".join(_term(*t) for t in cc.terms).replace("+ -", "- "))
    if len(cc.factors) > 1:
        print("factors over the rationals: " + "; ".join(f for f, _ in cc.factors))
    print("real singular points:" + ("" if cc.singular else " none"))
    for p in cc.singular:
        print(f"  ({p.x:.6f}, {p.y:.6f})  {p.kind}")
    print(f"non-real singular points in the finite plane: {cc.complex_singular}")
    return 0
