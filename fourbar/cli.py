"""The ``fourbar`` command line. Subcommands live one per module in `fourbar.commands`;
each defines ``register(subparsers)``. Bad input of any kind ends in one line on stderr and exit
status 2, never a traceback."""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import re
import sys

from fourbar import __version__
from fourbar.errors import FourbarError

EPILOG = """\
conventions:
  links     a1 input (pivot P14 at the origin), a2 coupler, a3 output (pivot P34 at (a4, 0)),
            a4 ground
  angles    degrees: theta1 of a1 from the x0-axis; theta2 of the coupler relative to a1;
            theta3 of a3 (from the coupler joint back to P34) relative to the coupler;
            theta4 of a3 at P34 from the x0-axis
  modes     minus / plus: the three joints other than the driver's, taken in the order
            P14 -> P12 -> P23 -> P34, turn clockwise (minus, the paper's examples) or
            counter-clockwise (plus)
  rates     a dot is a time derivative: θ̇i is the rate of joint i (rad/s), θ̈i its
            angular acceleration (rad/s^2); the velocity ratio i/j is θ̇i/θ̇j
  ranges    pose angles in [0, 360); driver angles of extremes (extrema) in (-180, 180]

examples:
  fourbar analyze 5 6 8 2 --theta1 45            Table I of the paper
  fourbar analyze 7 13 8 16 --theta1 60 --json    Eq. (23)'s ratio, for scripts
  fourbar extrema 5 6 8 2 --omega1 10             Tables III and IV
  fourbar verify                                  the paper's equations, checked
"""


NEGATIVE_NUMBER = re.compile(r"^-[\d_.]+([eE][-+]?[\d_]+)?$|^-(inf|infinity|nan)$", re.I)
"""What argparse should read as a (negative) number rather than an option: -1, -1.5, -.5,
-1e2, -inf and -nan (the last two are then rejected by the number checks with a clear line)."""


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit status 2, and negative numbers
    in any float notation are values, not options."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="fourbar",
        description="Velocity and acceleration kinematics of planar 4R (four-bar) linkages, "
        "after Hayes et al. (2021): positions, the twelve signed velocity ratios, instant "
        "centres, extreme velocity ratios and accelerations.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"fourbar {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=OneLineParser)
    import fourbar.commands as commands

    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue  # shared helpers, not commands
        module = importlib.import_module(f"fourbar.commands.{info.name}")
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``fourbar`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        print("fourbar: error: a command is needed, e.g. 'fourbar analyze 5 6 8 2 --theta1 45' "
              "(see fourbar --help)", file=sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except FourbarError as exc:
        print(f"fourbar {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # (an OSError: before the next clause) e.g. `| head`
        return 0
    except OSError as exc:  # a file the user named cannot be read or written
        where = f" {exc.filename}" if exc.filename else ""
        print(f"fourbar {args.command}: error:{where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("fourbar: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
