"""Inline computed values: a small, safe evaluator for ``fourbar:value`` expressions.

An expression is a Python expression over the names ``providers.value_namespace()`` offers
(``Linkage``, ``solve``, ``analyze``, ``sweep``, ``extrema``, ``abs``, ``min``, ``max``,
``len``, ``round`` and ``math``'s ``cos sin tan atan2 acos asin sqrt radians degrees pi``):
calls, attribute access (no dunders), subscripts, numbers, strings, tuples, lists, unary minus
and + - * / **, each operation bounded (``MAX_INT_BITS``, ``MAX_SEQUENCE``, ``TIME_LIMIT``).
Anything else (comprehensions, lambdas, names not offered, dunder attributes) is rejected
before evaluation.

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
import contextlib
import math
import numbers
import operator
import re
import signal
import threading
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from . import text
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
        msg = exc.msg if len(exc.msg) <= 80 else exc.msg[:79] + "…"
        raise SiteError(f"fourbar:value: not an expression: {expr!r:.80} ({msg})") from exc
    except ValueError as exc:  # an integer literal of more digits than Python converts
        raise SiteError(f"fourbar:value: {exc} in {expr!r:.80}") from exc
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED):
            raise SiteError(f"fourbar:value: {type(node).__name__} is not allowed in {expr!r}")
        if isinstance(node, ast.keyword) and node.arg is None:
            raise SiteError(f"fourbar:value: ** unpacking is not allowed in {expr!r}")
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise SiteError(f"fourbar:value: private attribute {node.attr!r} in {expr!r}")
        if isinstance(node, ast.Name) and node.id not in names:
            known = ", ".join(sorted(names))
            raise SiteError(f"fourbar:value: unknown name {node.id!r} (known: {known})")
    return tree


#: Bounds of the evaluator (issue 13, item 6): an integer result's size, a list or string
#: result's length, and the wall time of one expression (checked between Python steps).
MAX_INT_BITS = 1024
MAX_SEQUENCE = 10_000
TIME_LIMIT = 60.0

_BINOPS: dict[type, Callable[[Any, Any], Any]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
    ast.Div: operator.truediv, ast.Pow: operator.pow,
}
_SYMBOL = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}


def _int_bits(x: Any) -> int:
    return abs(int(x)).bit_length() if isinstance(x, int) and not isinstance(x, bool) else 0


def _bounded(op: type, a: Any, b: Any, expr: str) -> None:
    """Refuse, before computing it, an operation whose result would exceed the bounds."""
    def too_big(what: str) -> SiteError:
        return SiteError(f"fourbar:value: {a!r:.40} {_SYMBOL[op]} {b!r:.40} in {expr!r:.80} "
                         f"would be {what}; compute large numbers in Python, not in a directive")

    ints = isinstance(a, int) and isinstance(b, int)
    if op is ast.Pow and ints and b > 0 and abs(a) > 1:
        if b * math.log2(abs(a)) > MAX_INT_BITS:
            raise too_big(f"an integer of over {MAX_INT_BITS} bits")
    elif op is ast.Mult and ints and _int_bits(a) + _int_bits(b) > MAX_INT_BITS + 1:
        raise too_big(f"an integer of over {MAX_INT_BITS} bits")
    elif op is ast.Mult and isinstance(b, int) and isinstance(a, str | list | tuple):
        if len(a) * b > MAX_SEQUENCE:
            raise too_big(f"a sequence of over {MAX_SEQUENCE} items")
    elif op is ast.Mult and isinstance(a, int) and isinstance(b, str | list | tuple):
        _bounded(op, b, a, expr)


class _Interpreter:
    """Evaluates a checked tree node by node, so that every operation is bounded first."""

    def __init__(self, expr: str, names: Mapping[str, Any]) -> None:
        self.expr = expr
        self.names = names

    def run(self, node: ast.AST) -> Any:
        method = getattr(self, f"_{type(node).__name__}")
        return method(node)

    def _Expression(self, node: ast.Expression) -> Any:
        return self.run(node.body)

    def _Constant(self, node: ast.Constant) -> Any:
        return node.value

    def _Name(self, node: ast.Name) -> Any:
        return self.names[node.id]

    def _Tuple(self, node: ast.Tuple) -> tuple:
        return tuple(self.run(e) for e in node.elts)

    def _List(self, node: ast.List) -> list:
        return [self.run(e) for e in node.elts]

    def _Attribute(self, node: ast.Attribute) -> Any:
        return getattr(self.run(node.value), node.attr)

    def _Subscript(self, node: ast.Subscript) -> Any:
        return self.run(node.value)[self.run(node.slice)]

    def _Slice(self, node: ast.Slice) -> slice:
        parts = (node.lower, node.upper, node.step)
        return slice(*(None if p is None else self.run(p) for p in parts))

    def _UnaryOp(self, node: ast.UnaryOp) -> Any:
        x = self.run(node.operand)
        return -x if isinstance(node.op, ast.USub) else +x

    def _BinOp(self, node: ast.BinOp) -> Any:
        a, b = self.run(node.left), self.run(node.right)
        _bounded(type(node.op), a, b, self.expr)
        return _BINOPS[type(node.op)](a, b)

    def _Call(self, node: ast.Call) -> Any:
        fn = self.run(node.func)
        kwargs = {k.arg: self.run(k.value) for k in node.keywords}
        return fn(*(self.run(a) for a in node.args), **kwargs)


@contextlib.contextmanager
def _time_limit(seconds: float, expr: str) -> Iterator[None]:
    """Stop an expression that runs longer than ``seconds`` (main thread only: a signal timer;
    elsewhere, as under ``mkdocs serve``'s rebuild thread, no limit)."""
    if threading.current_thread() is not threading.main_thread() or seconds <= 0:
        yield
        return

    def stop(signum: int, frame: Any) -> None:
        raise SiteError(f"fourbar:value: {expr!r:.80} ran over {seconds:g} s; "
                        "compute it in Python (fourbar/content/book/) instead")

    previous = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def evaluate(expr: str, names: Mapping[str, Any], time_limit: float | None = None) -> Any:
    """Evaluate a checked expression with only ``names`` in scope, within the bounds above
    (``time_limit`` seconds, ``TIME_LIMIT`` unless given)."""
    tree = check(expr, names)
    with _time_limit(TIME_LIMIT if time_limit is None else time_limit, expr):
        try:
            return _Interpreter(expr, names).run(tree)
        except OverflowError as exc:
            raise SiteError(f"fourbar:value: {expr!r:.80} overflows: {exc}") from exc


def format_value(value: Any, spec: str) -> str:
    """Format a computed value for prose: numbers with ``spec`` (``text.number``: infinity as
    ∞, no negative zero), integers exactly, text as it is."""
    if isinstance(value, bool) or value is None:
        raise SiteError(f"fourbar:value: computed {value!r}, not a number or text")
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        try:
            return text.number(value, spec)
        except SiteError as exc:
            raise SiteError(f"fourbar:value: {exc}") from exc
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
