"""Argument types shared by the subcommands: numbers that must be finite, link lengths."""

from __future__ import annotations

import argparse
import json
import math
import re
import sys

NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|[+-]?(inf|infinity|nan)",
                    re.ASCII | re.IGNORECASE)
"""A number as a person types it: ASCII digits, optional sign, point and exponent. Python's
float() also takes "1_000" and non-ASCII digits; the command line takes neither (nor "-1_0")."""


def _shown(text: str, limit: int = 40) -> str:
    """The user's text for an error line, cut short (never a 100,000-character echo)."""
    return repr(text) if len(text) <= limit else repr(text[:limit]) + f"... ({len(text)} chars)"


def finite(text: str) -> float:
    """An argparse type: a finite real number (rejects NaN, inf and non-numbers)."""
    if not NUMBER.fullmatch(text.strip()):
        raise argparse.ArgumentTypeError(f"{_shown(text)} is not a number")
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{_shown(text)} is not a number") from None
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"{_shown(text)} is not a finite number")
    return x


def add_links(p: argparse.ArgumentParser) -> None:
    for i, role in enumerate(("input link", "coupler", "output link", "ground link"), 1):
        p.add_argument(f"a{i}", type=finite, metavar=f"A{i}", help=f"length of a{i}, the {role}")


def jsonable(x: object) -> object:
    """Floats to JSON: infinities and NaN become null (JSON has no such numbers)."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    return x


def dump(obj: object) -> None:
    json.dump(jsonable(obj), sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")
