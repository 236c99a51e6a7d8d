"""``fourbar extrema``: Tables III and IV for any linkage."""

from __future__ import annotations

import argparse
from collections.abc import Callable

from fourbar.commands._common import add_links, dump, finite
from fourbar.extrema import extrema
from fourbar.linkage import Linkage

HELP = """\
For constant input rate thetadot1 = W, find in each assembly mode, as roots of polynomials
(the paper's resultant and short Chebyshev series of each branch, not a scan of a grid): the
extreme velocity ratios thetadot4/thetadot1 (where dP13/dtheta1 = 0, the paper's Eq. 32, and
the collineation axis is perpendicular to the coupler), the poses where the ratio is exactly 1
because the coupler is parallel to the ground (Table II), the extremes of the output
acceleration thetaddot4 (Table IV), of the output jerk thetadddot4 (roots of the fourth
derivative of theta4) and of the transmission angle mu (the angle at P23 between coupler and
output link: its extremes are at theta1 = 0 and 180 deg, where d(cos mu)/dtheta1 ~ v1 vanishes,
and at the ends of a rocker input's range, where mu = 0 or 180 deg). Parallelograms, kites and
rhombi have branches on which the ratio is constant: those stretches are reported instead of
extremes. Angles in degrees in (-180, 180]; a dot is a time derivative.

With --coupler U V (the point at U, V in the coupler's frame: origin P12, x axis from P12
towards P23) each mode also gets the extremes of that point's speed |v| and acceleration
magnitude |a| at the constant input rate, as certified roots too: in the half-angle of
theta1 the stationary points of |v|^2 and |a|^2 are the roots of one polynomial each, the
resultant that eliminates the output's half-angle (JSON: coupler_speed_extrema
[{"theta1", "speed", "kind"}] and coupler_accel_extrema [{"theta1", "accel", "kind"}] per
mode, lengths per second and per second squared). Their flags, per mode (coupler_flags):
"dead-centre" (a rocker input: towards the ends of its range the speed and acceleration
grow without bound, so the listed extremes are the interior ones), "constant" (the point is
P12, or a parallelogram or folded kite branch: constant speed there, no extremes) and
"change-point" (stationary points at the flat pose are left out)."""


def _listing(title: str | None, records: list, line: Callable[[dict], str],
             none: str = "    none") -> None:
    """One section of the text report: its title, then one line per record, or ``none``."""
    if title is not None:
        print(title)
    for e in records or [None]:
        print(none if e is None else line(e))


def _num(x: float) -> str:
    """4 decimals for ordinary sizes, 6 significant digits for very large or small ones."""
    return f"{x:.4f}" if x == 0 or 1e-3 <= abs(x) < 1e6 else f"{x:.6g}"


def _deg(x: float) -> str:
    """theta1 in the text report: 4 decimals, and a root a rounding error below 0 (-8e-16 at a
    change-point linkage's non-flat crossing) printed as 0.0000, not -0.0000."""
    return f"{round(x, 4) + 0.0:10.4f}"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "extrema",
        help="extreme velocity ratios and output accelerations (Tables II-IV)",
        description=HELP,
        epilog="example:\n  fourbar extrema 5 6 8 2 --omega1 10      the paper's Tables III "
               "and IV, and the jerk and transmission extremes\n"
               "  fourbar extrema 5 6 8 2 --omega1 10 --coupler 3 1   and a coupler point's "
               "extreme speeds and accelerations",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_links(p)
    p.add_argument("--omega1", type=finite, default=1.0, metavar="W",
                   help="constant input rate thetadot1 in rad/s (default 1)")
    p.add_argument("--coupler", type=finite, nargs=2, metavar=("U", "V"),
                   help="also the extremes of this coupler point's speed and acceleration: U "
                        "along P12->P23 from P12, V to its left (lengths)")
    p.add_argument("--json", action="store_true", help="print one JSON object (for scripts)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    lk = Linkage(args.a1, args.a2, args.a3, args.a4)
    coupler = getattr(args, "coupler", None)
    ex = extrema(lk, args.omega1, beyond=True, coupler=coupler).to_dict()
    if args.json:
        dump(ex)
        return 0
    kind = f" ({ex['special']})" if ex["special"] else ""
    print(f"{lk}: {lk.grashof}{kind}, thetadot1 = {args.omega1:g} rad/s")
    for m in ex["modes"]:
        print(f"\nmode {m['mode']}")
        _listing("  extreme ratios thetadot4/thetadot1 (collineation axis perpendicular to the "
                 "coupler):", m["ratio_extrema"],
                 lambda e: f"    theta1 = {_deg(e['theta1'])}  ratio = {e['ratio']:8.4f} "
                           f"({e['kind']})  P13 = {'inf' if e['P13'] is None else _num(e['P13'])}")
        _listing("  unit ratio (coupler parallel to x0, P13 at infinity):", m["unit_ratio"],
                 lambda e: f"    theta1 = {_deg(e['theta1'])}")
        _listing("  extreme output accelerations thetaddot4:", m["alpha4_extrema"],
                 lambda e: f"    theta1 = {_deg(e['theta1'])}  thetadot4 = {e['omega4']:9.4f} "
                           f"rad/s  thetaddot4 = {e['alpha4']:10.4f} rad/s^2 ({e['kind']})")
        _listing("  extreme output jerks thetadddot4:", m["jerk4_extrema"],
                 lambda e: f"    theta1 = {_deg(e['theta1'])}  thetadddot4 = "
                           f"{_num(e['jerk4']):>10} rad/s^3 ({e['kind']})")
        _listing("  extreme transmission angles mu (the same in both modes):",
                 m["transmission_extrema"],
                 lambda e: f"    theta1 = {_deg(e['theta1'])}  mu = {e['transmission']:8.4f} "
                           f"deg ({e['kind']}, {e['at']})")
        if "coupler_speed_extrema" in m:
            u, v = coupler
            flags = f" (flags: {', '.join(m['coupler_flags'])})" if m["coupler_flags"] else ""
            print(f"  coupler point ({u:g}, {v:g}): extreme speeds |v| and accelerations |a|"
                  f"{flags}:")
            for key, name, sym, unit in (("coupler_speed_extrema", "speed", "|v|", "/s"),
                                         ("coupler_accel_extrema", "accel", "|a|", "/s^2")):
                _listing(None, m[key],
                         lambda e, name=name, sym=sym, unit=unit:
                         f"    theta1 = {_deg(e['theta1'])}  {sym} = "
                         f"{_num(e[name]):>10}{unit} ({e['kind']})",
                         none=f"    {name}: none")
        for c in m["constant_ratio"]:
            print(f"  theta1 in ({c['theta1_from']:g}, {c['theta1_to']:g}): {c['branch']} branch,"
                  f" thetadot4/thetadot1 = {c['ratio']:g} identically")
        for note in m["notes"]:
            print(f"  note: {note}")
    return 0
