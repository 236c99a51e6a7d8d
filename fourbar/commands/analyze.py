"""``fourbar analyze``: one configuration, everything about it."""

from __future__ import annotations

import argparse
import math

from fourbar.commands._common import add_links, dump, finite
from fourbar.errors import FourbarError
from fourbar.kinematics.extras import PoseExtras, pose_extras
from fourbar.kinematics.state import FLAG_DOC, PAIRS, State, analyze
from fourbar.linkage import Linkage

HELP = """\
Solve one configuration of the linkage A1 A2 A3 A4 from one joint angle and print the four
joint angles, their tangent half-angle parameters v_i = tan(theta_i/2), all twelve signed
velocity ratios thetadot_i/thetadot_j, the six instant centres, the angular velocities
thetadot_i, accelerations thetaddot_i and jerks thetadddot_i of every joint for the given
driver rate (default 1 rad/s, no acceleration, no jerk), and the transmission angle mu (the
angle at P23 between the coupler and the output link, 0..180 deg; 90 deg transmits best, 0 or
180 is a toggle). With --coupler U V it adds the point at (U, V) in the coupler's frame (origin
P12, x axis from P12 towards P23, y axis to its left) with its velocity and acceleration in the
ground frame.

A dot is a time derivative: thetadot1 is the input rate (rad/s), thetaddot1 its acceleration
(rad/s^2), thetadddot1 its jerk (rad/s^3; the driver's jerk is taken as 0).

A ratio is negative when the two joints turn in opposite senses. A centre at infinity prints
as 'inf' (JSON: null); so does an infinite v_i (theta_i = 180 deg) or an undefined ratio."""

EXAMPLES = """\
examples:
  fourbar analyze 5 6 8 2 --theta1 45                       the paper's Table I pose
  fourbar analyze 5 6 8 2 --theta1 45 --mode plus           the other assembly mode
  fourbar analyze 5 6 8 2 --theta4 20.5445                  drive from the output angle
  fourbar analyze 5 6 8 2 --theta1 45 --omega1 10 --json    rates for thetadot1 = 10 rad/s
  fourbar analyze 5 6 8 2 --theta1 45 --coupler 3 1         a coupler point and its motion
"""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "analyze",
        help="angles, velocity ratios, instant centres, rates of one configuration",
        description=HELP,
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_links(p)
    g = p.add_mutually_exclusive_group(required=True)
    for j in range(1, 5):
        g.add_argument(f"--theta{j}", type=finite, metavar="DEG",
                       help=f"drive from joint angle theta{j} (degrees)")
    p.add_argument("--mode", default="minus", choices=["minus", "plus"],
                   help="assembly mode (default: minus, the paper's examples)")
    p.add_argument("--omega1", type=finite, metavar="W",
                   help="thetadot1 in rad/s, when theta1 drives (default 1)")
    p.add_argument("--alpha1", type=finite, metavar="AL",
                   help="thetaddot1 in rad/s^2, when theta1 drives (default 0)")
    p.add_argument("--omega", type=finite, metavar="W",
                   help="rate of whichever joint drives, in rad/s (default 1)")
    p.add_argument("--alpha", type=finite, metavar="AL",
                   help="angular acceleration of whichever joint drives, rad/s^2 (default 0)")
    p.add_argument("--coupler", type=finite, nargs=2, metavar=("U", "V"),
                   help="a coupler point: U along P12->P23 from P12, V to its left (lengths)")
    p.add_argument("--json", action="store_true", help="print one JSON object (for scripts)")
    p.set_defaults(func=run)


def as_dict(st: State) -> dict:
    """The JSON shape of ``fourbar analyze --json``."""
    return {
        "linkage": list(st.linkage.a),
        "grashof": st.grashof,
        "driver": st.driver,
        "mode": st.mode,
        "theta": {str(i): st.theta[i] for i in range(1, 5)},
        "v": {str(i): st.v[i] for i in range(1, 5)},
        "ratios": {f"{i}/{j}": st.ratios[(i, j)] for i, j in PAIRS},
        "icv": {k: (list(p) if p is not None else None) for k, p in st.icv.items()},
        "kennedy": st.kennedy,
        "collineation_axis": st.collineation,
        "omega": {str(i): st.omega[i] for i in range(1, 5)},
        "alpha": {str(i): st.alpha[i] for i in range(1, 5)},
        "flags": list(st.flags),
    }


def extras_dict(ex: PoseExtras) -> dict:
    """The keys issue 20 adds to ``fourbar analyze --json``: ``transmission`` (degrees in
    [0, 180]), ``jerk`` (rad/s^3, driver's jerk 0) and, for ``--coupler``, ``coupler``."""
    out: dict = {"transmission": ex.transmission,
                 "jerk": {str(i): ex.jerk[i] for i in range(1, 5)}}
    if ex.coupler is not None:
        c = ex.coupler
        out["coupler"] = {"uv": list(c.uv), "xy": list(c.xy), "v": list(c.v), "a": list(c.a)}
    return out


def _f(x: float, nd: int = 4) -> str:
    """Fixed decimals for ordinary sizes, 6 significant digits for very large or small ones."""
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return f"{x:.{nd}f}" if x == 0 or 1e-3 <= abs(x) < 1e6 else f"{x:.6g}"


def _driver_rates(args: argparse.Namespace, driver: int) -> tuple[float, float]:
    """The driver's rate and acceleration from --omega/--alpha or --omega1/--alpha1."""
    out = []
    for generic, one, default in (("omega", "omega1", 1.0), ("alpha", "alpha1", 0.0)):
        g, o = getattr(args, generic), getattr(args, one)
        if o is not None and driver != 1:
            what = "rate" if generic == "omega" else "acceleration"
            raise FourbarError(f"--{one} sets the input's {what}, but theta{driver} drives: "
                               f"use --{generic}")
        if o is not None and g is not None and o != g:
            raise FourbarError(f"--{one} and --{generic} disagree; give one of them")
        out.append(o if o is not None else g if g is not None else default)
    return out[0], out[1]


def run(args: argparse.Namespace) -> int:
    lk = Linkage(args.a1, args.a2, args.a3, args.a4)
    driver = next(j for j in range(1, 5) if getattr(args, f"theta{j}") is not None)
    omega, alpha = _driver_rates(args, driver)
    theta = getattr(args, f"theta{driver}")
    st = analyze(lk, theta, driver, args.mode, omega, alpha)
    ex = pose_extras(lk, theta, driver, args.mode, omega, alpha, 0.0, args.coupler)
    if args.json:
        dump(as_dict(st) | extras_dict(ex))
        return 0
    print(f"{lk}: {st.grashof}, mode {st.mode}, driven by theta{driver} "
          f"at thetadot{driver} = {omega:g} rad/s, thetaddot{driver} = {alpha:g} rad/s^2")
    head = ("joint", "theta (deg)", "v", "omega (rad/s)", "alpha (rad/s^2)", "jerk (rad/s^3)")
    print(f"{head[0]:>5} {head[1]:>12} {head[2]:>12} {head[3]:>14} {head[4]:>16} {head[5]:>15}")
    for i in range(1, 5):
        print(f"{i:>5} {_f(st.theta[i]):>12} {_f(st.v[i], 6):>12} {_f(st.omega[i]):>14} "
              f"{_f(st.alpha[i]):>16} {_f(ex.jerk[i]):>15}")
    print(f"\ntransmission angle mu = {_f(ex.transmission)} deg (angle at P23 between the "
          "coupler and the output link)")
    if ex.coupler is not None:
        c = ex.coupler
        print(f"coupler point (u, v) = ({c.uv[0]:g}, {c.uv[1]:g}): position "
              f"({_f(c.xy[0])}, {_f(c.xy[1])}), velocity ({_f(c.v[0])}, {_f(c.v[1])}), "
              f"acceleration ({_f(c.a[0])}, {_f(c.a[1])})")
    print("\nvelocity ratios thetadot_i/thetadot_j (row i, column j):")
    print("      " + "".join(f"{j:>11}" for j in range(1, 5)))
    for i in range(1, 5):
        cells = ("" if i == j else _f(st.ratios[(i, j)]) for j in range(1, 5))
        row = "".join(f"{c:>11}" for c in cells)
        print(f"{i:>5} {row}")
    print("\ninstant centres:")
    for k, p in st.icv.items():
        print(f"  {k}: " + ("at infinity" if p is None else f"({_f(p[0])}, {_f(p[1])})"))
    print("\nsigned distances along the Aronhold-Kennedy lines (directed to +x):")
    for name, d in st.kennedy.items():
        a, b, c = name.split("-")
        shown = [f"d_{x}{y} = {_f(d[x + y]) if d[x + y] is not None else 'inf'}"
                 for x, y in ((a, b), (b, c))]
        print(f"  {name}: " + ", ".join(shown))
    for fl in st.flags:
        print(f"note: {fl}: {FLAG_DOC[fl]}" if fl in FLAG_DOC else f"note: {fl}")
    return 0
