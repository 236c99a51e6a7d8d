"""Inline computed values: a small, safe evaluator for ``fourbar:value`` expressions.

An expression is a Python expression over the names ``providers.value_namespace()`` offers
(``Linkage``, ``solve``, ``analyze``, ``sweep``, ``extrema``, ``abs``, ``min``, ``max``,
``len``, ``round`` and ``math``'s ``cos sin tan atan2 acos asin sqrt radians degrees pi``): calls, attribute access (no dunders), subscripts, numbers, strings,
tuples, lists, unary minus and + - * / **. Anything else (comprehensions, lambdas, names not
offered, dunder attributes) is rejected before evaluation.

A page's *named values* (``fourbar.content.book.page_values``: module ``lectureNN`` beside
lecture NN) join these names and shadow them, so a lecture writes a name instead of arithmetic:

    <!-- fourbar:value example_grashof -->
    <!-- fourbar:value -theta4_at_45 fmt=.2f -->
    <!-- fourbar:value analyze(Linkage(5, 6, 8, 2), 45).ratios[4, 1] -->

In ``lectures/`` an expression longer than ``MAX_LECTURE_EXPRESSION`` characters belongs in the
page's Python module (``too_long`` says so; ``long_expressions`` lists what remains). Run
``PYTHONPATH=scripts/site python -m fourbar_site.values lectures/*.md`` to list them.
"""

from __future__ import annotations

import ast
import math
import numbers
import re
from collections.abc import Mapping
from typing import Any

from .errors import SiteError

#: The longest value expression a lecture may write (issue 10); longer ones move to Python.
MAX_LECTURE_EXPRESSION = 80
FMT = re.compile(r"\s+fmt=(?P<fmt>\S+)\s*$")
DEFAULT_FMT = ".4f"
_ALLOWED = (
    ast.Expression, ast.Call, ast.Attribute, ast.Subscript, ast.Constant, ast.Tuple, ast.List,
    ast.UnaryOp, ast.USub, ast.UAdd, ast.BinOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow,
    ast.keyword, ast.Name, ast.Load, ast.Slice,
)


def split_format(args: str) -> tuple[str, str]:
    """Split ``"EXPR fmt=SPEC"`` into (EXPR, SPEC); SPEC defaults to ``.4f``."""
    m = FMT.search(args)
    if m is None:
        return args.strip(), DEFAULT_FMT
    return args[: m.start()].strip(), m["fmt"]


def check(expr: str, names: Mapping[str, Any]) -> ast.Expression:
    """Parse ``expr`` and reject every construct outside the allowed subset."""
    try:
        tree = ast.parse(expr, mode="eval")
    except SyntaxError as exc:
        raise SiteError(f"fourbar:value: not an expression: {expr!r} ({exc.msg})") from exc
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED):
            raise SiteError(f"fourbar:value: {type(node).__name__} is not allowed in {expr!r}")
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise SiteError(f"fourbar:value: private attribute {node.attr!r} in {expr!r}")
        if isinstance(node, ast.Name) and node.id not in names:
            known = ", ".join(sorted(names))
            raise SiteError(f"fourbar:value: unknown name {node.id!r} (known: {known})")
    return tree


def evaluate(expr: str, names: Mapping[str, Any]) -> Any:
    """Evaluate a checked expression with only ``names`` in scope."""
    tree = check(expr, names)
    code = compile(tree, "<fourbar:value>", "eval")
    return eval(code, {"__builtins__": {}}, dict(names))  # noqa: S307 - checked subset above


def format_value(value: Any, spec: str) -> str:
    """Format a computed value for prose: numbers with ``spec``, infinity as the sign ∞."""
    if isinstance(value, bool) or value is None:
        raise SiteError(f"fourbar:value: computed {value!r}, not a number or text")
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            raise SiteError("fourbar:value: computed NaN")
        if math.isinf(x):
            return "∞" if x > 0 else "−∞"
        try:
            text = format(x, spec)
        except ValueError as exc:
            raise SiteError(f"fourbar:value: bad format {spec!r}: {exc}") from exc
        return "0" + text[2:] if text.startswith("-0") and float(text) == 0 else text
    shape = getattr(value, "shape", None)
    if shape == ():
        return format_value(value.item(), spec)
    raise SiteError(f"fourbar:value: computed a {type(value).__name__}, not a number or text")


def book_module(page: str) -> str:
    """``fourbar/content/book/<module>.py``: where the named values of ``page`` live."""
    from pathlib import PurePosixPath

    stem = PurePosixPath(page).name.removesuffix(".md")
    m = re.match(r"^([0-9]{2})(?:-|$)", stem)
    module = "overview" if stem == "index" else f"lecture{m[1]}" if m else "lectureNN"
    return f"fourbar/content/book/{module}.py"


def too_long(expr: str, where: str, page: str) -> SiteError | None:
    """The error for a lecture's value expression over ``MAX_LECTURE_EXPRESSION`` characters
    (None if it is short enough): one line naming page:line and the module to move it to."""
    if len(expr) <= MAX_LECTURE_EXPRESSION:
        return None
    return SiteError(
        f"{where}: fourbar:value expression of {len(expr)} characters (limit "
        f"{MAX_LECTURE_EXPRESSION}): name it in {book_module(page)} and write its name here"
    )


def long_expressions(markdown: str, page: str = "page.md") -> list[SiteError]:
    """Every value expression of ``markdown`` over the lecture limit, as the build's errors
    (``str(err)`` is ``page:line: ...``), in page order. Instructor regions count too."""
    from .directives import iter_directives

    found = []
    for _, _, d in iter_directives(markdown, page):
        if d.kind == "value":
            err = too_long(split_format(d.args)[0], d.where(), page)
            if err is not None:
                found.append(err)
    return found


def main(argv: list[str] | None = None) -> int:
    """List the over-long value expressions of the given Markdown files; status 1 if any."""
    import sys
    from pathlib import Path

    paths = sys.argv[1:] if argv is None else argv
    count = 0
    for path in paths:
        text = Path(path).read_text(encoding="utf-8")
        for err in long_expressions(text, Path(path).as_posix()):
            print(err)
            count += 1
    print(f"{count} value expressions over {MAX_LECTURE_EXPRESSION} characters", file=sys.stderr)
    return 1 if count else 0


if __name__ == "__main__":
    raise SystemExit(main())
