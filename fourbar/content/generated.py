"""A file the package generates into the book (the JS kernel, the practice sets' constants):
written by ``python -m <module>``, checked by ``--check`` and by the site build, which stops on
a stale copy. One home for the write / check / command-line logic of every such file."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path


def check(root: Path, target: str, text: str, command: str, why: str = "") -> str | None:
    """None if ``root / target`` holds ``text``, else a one-line reason naming ``command``."""
    path = root / target
    if not path.is_file():
        return f"{target} is missing: run `{command}`"
    if path.read_text(encoding="utf-8") != text:
        return f"{target} is stale{why}: run `{command}`"
    return None


def write(root: Path, target: str, text: str) -> Path:
    """Write ``text`` to ``root / target`` (unchanged bytes are not rewritten)."""
    path = root / target
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return path


def main(argv: list[str] | None, check_fn: Callable[[Path], str | None],
         write_fn: Callable[[Path], Path]) -> int:
    """``python -m <module> [--check] [ROOT]``: write the file under ROOT (default: here), or
    with ``--check`` exit 1 with the reason when it is missing or stale."""
    args = sys.argv[1:] if argv is None else list(argv)
    rest = [x for x in args if x != "--check"]
    root = Path(rest[0]) if rest else Path.cwd()
    if "--check" in args:
        reason = check_fn(root)
        if reason:
            print(f"fourbar: {reason}", file=sys.stderr)
            return 1
        return 0
    print(write_fn(root))
    return 0
