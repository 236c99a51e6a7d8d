"""The one directive registry: for each kind, its syntax (parser) and its renderer.

A ``Kind`` says everything the site knows about one directive kind: whether it is a block or
inline, the pattern its arguments must match and how they are normalised (the parser), the
anchor it claims on its page, and how it is rendered: ``compute`` for a block that is a pure
function of its arguments (cached under ``Directive.key()``), ``place`` for one that needs the
page (a figure's or the explorer's URL, the course pack). ``directives`` parses with this
table; the MkDocs hook renders with ``render`` and prepares figures and explorer data with
``figure_data``/``explorer_data``. Adding a kind is adding one entry to ``KINDS``.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from . import pack, practice_block, providers, render, tables, values
from .errors import SiteError

if TYPE_CHECKING:
    from .cache import BlockCache
    from .directives import Directive


@dataclass(frozen=True)
class ExplorerArgs:
    """The arguments of ``<!-- fourbar:explorer A1 A2 A3 A4 [theta1=DEG] [mode=M]
    [coupler=U,V] -->`` (a coupler point shown with its curve)."""

    links: tuple[float, float, float, float]
    theta1: float | None
    mode: str
    coupler: tuple[float, float] | None = None

    @property
    def stem(self) -> str:
        """File name stem of the linkage's data: ``linkage-5-6-8-2``."""
        return "linkage-" + "-".join(f"{a:g}" for a in self.links)


def explorer_args(args: str) -> ExplorerArgs:
    """Parse the (checked, normalised) argument string of an explorer directive."""
    words = args.split()
    links = tuple(float(w) for w in words[:4])
    opts = dict(w.split("=", 1) for w in words[4:])
    theta1 = float(opts["theta1"]) if "theta1" in opts else None
    cp = tuple(float(x) for x in opts["coupler"].split(",")) if "coupler" in opts else None
    return ExplorerArgs(links, theta1, opts.get("mode", "minus"), cp)  # type: ignore[arg-type]


EXERCISE = re.compile(r"^(?P<set>[a-z][a-z0-9-]*)(?:\s+level=(?P<level>[1-5]))?$")


def exercise_args(args: str) -> tuple[str, int]:
    """(set name, heading level) of an exercise directive (level 2 unless given)."""
    m = EXERCISE.match(args)
    if m is None:
        raise SiteError(f"bad arguments for fourbar:exercise: {args!r}")
    return m["set"], int(m["level"] or 2)


@dataclass
class Context:
    """What rendering one page's directives needs from the build (the hook fills it in).

    ``prepared`` maps "figure" to {name: (file, alt, caption)} and "explorer" to {stem: file}
    (made by the hook in ``on_files``); ``url(file)`` is a file's URL relative to the page;
    ``state`` is the build's mutable record (its "pack" entry: the course-pack page)."""

    page: str
    cache: BlockCache
    edition: str = "public"
    plain: bool = False
    seen: set[str] = field(default_factory=set)
    prepared: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    url: Callable[[Any], str] = str
    state: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Kind:
    """One directive kind: syntax and renderer."""

    name: str
    block: bool
    pattern: re.Pattern[str] | None  # None: free text (an expression)
    normalise: Callable[[re.Match[str], str], str] = lambda m, where: " ".join(m.string.split())
    anchor: Callable[[str], str] | None = None
    compute: Callable[[Directive, Context], str] | None = None
    place: Callable[[Directive, Context], str] | None = None
    plain: Callable[[Directive], str] = lambda d: ""
    by_edition: bool = False  # its block differs between the editions (cache key says which)


# --- parsers ------------------------------------------------------------------------------

ROMAN = {"I": "1", "II": "2", "III": "3", "IV": "4"}


def _table_args(m: re.Match[str], where: str) -> str:
    return ROMAN.get(m.string, m.string)


def _explorer_norm(m: re.Match[str], where: str) -> str:
    opts = m["options"].split()
    names = [o.split("=")[0] for o in opts]
    if len(set(names)) != len(names):
        raise SiteError(f"{where}: fourbar:explorer gives an option twice: {m.string!r}")
    return " ".join([*m["links"].split(), *sorted(opts)])


# --- renderers ----------------------------------------------------------------------------


def _equation(d: Directive, ctx: Context) -> str:
    return render.equation_html(d.args, providers.equation_latex(d.args))


def _table(d: Directive, ctx: Context) -> str:
    return render.table_html(tables.build(int(d.args)))


def _value(d: Directive, ctx: Context) -> str:
    expr, spec = values.split_format(d.args)
    return values.format_value(values.evaluate(expr, providers.value_namespace(d.page)), spec)


def _verify(d: Directive, ctx: Context) -> str:
    return render.verify_markdown(providers.verify_report())


def _cli(d: Directive, ctx: Context) -> str:
    return render.cli_markdown(providers.cli_reference([d.args] if d.args else []))


def _exercise(d: Directive, ctx: Context) -> str:
    name, level = exercise_args(d.args)
    ex = providers.exercise(name, level)
    solution = ex.solution if ctx.edition == "instructor" else None
    return render.exercise_markdown(name, ex.student, ex.answers, solution)


def _prepared(d: Directive, ctx: Context, name: str) -> Any:
    try:
        return ctx.prepared[d.kind][name]
    except KeyError:  # the page changed between on_files and now
        raise SiteError(f"fourbar:{d.kind} {d.args} was not prepared (page edited during "
                        "the build? build again)") from None


def _figure(d: Directive, ctx: Context) -> str:
    file, alt, caption = _prepared(d, ctx, d.args)
    return render.figure_html(d.args, ctx.url(file), alt, caption)


def _explorer(d: Directive, ctx: Context) -> str:
    ea = explorer_args(d.args)
    file = _prepared(d, ctx, ea.stem)
    if ea.theta1 is not None and not ctx.plain:  # the pose it opens in must exist
        ctx.cache.get_or_compute(f"explorer-pose {d.args}", lambda: providers.explorer_pose(
            ea.links, ea.theta1, ea.mode))  # type: ignore[arg-type]
    return render.explorer_html(ctx.url(file), ea.links, ea.theta1, ea.mode, ea.coupler)


def _coursepack(d: Directive, ctx: Context) -> str:
    if ctx.state.get("pack") not in (None, ctx.page):
        raise SiteError(f"a second course pack (the first is {ctx.state['pack']})")
    ctx.state["pack"] = ctx.page
    return pack.PLACEHOLDER


def _no_render(d: Directive, ctx: Context) -> str:
    raise SiteError(f"no renderer for fourbar:{d.kind}")  # regions are handled by expand


KINDS: dict[str, Kind] = {k.name: k for k in (
    Kind("eq", True, re.compile(r"^(?P<n>[1-9][0-9]*|[a-z][a-z0-9_]*)$"),
         anchor=lambda a: f"eq-{a}", compute=_equation,
         plain=lambda d: f'<div id="eq-{d.args}"></div>'),
    Kind("table", True, re.compile(r"^(?P<n>[1-4]|I|II|III|IV)$"), normalise=_table_args,
         anchor=lambda a: f"table-{a}", compute=_table,
         plain=lambda d: f'<div id="table-{d.args}"></div>'),
    Kind("figure", True, re.compile(r"^(?P<name>[a-z][a-z0-9_-]*)$"), anchor=lambda a: a,
         place=_figure),
    Kind("cli", True, re.compile(r"^(?P<command>[a-z][a-z0-9_-]*)?$"), compute=_cli),
    Kind("verify", True, re.compile(r"^$"), compute=_verify),
    Kind("value", False, None, compute=_value, plain=lambda d: "0"),
    Kind("explorer", True, re.compile(
        r"^(?P<links>[0-9]+(?:\.[0-9]+)?(?:\s+[0-9]+(?:\.[0-9]+)?){3})"
        r"(?P<options>(?:\s+(?:theta1=-?[0-9]+(?:\.[0-9]+)?|mode=(?:minus|plus)"
        r"|coupler=-?[0-9]+(?:\.[0-9]+)?,-?[0-9]+(?:\.[0-9]+)?))*)$"),
        normalise=_explorer_norm, place=_explorer),
    Kind("exercise", True, EXERCISE, anchor=lambda a: f"exercise-{exercise_args(a)[0]}",
         compute=_exercise, by_edition=True),
    Kind("coursepack", True, re.compile(r"^$"), place=_coursepack),
    Kind("practice", True, practice_block.PATTERN, anchor=practice_block.anchor,
         place=practice_block.place),
    Kind("instructor", True, re.compile(r"^$"), place=_no_render),
    Kind("end", True, re.compile(r"^(?:instructor)?$"), place=_no_render),
)}


def parse(kind: str, args: str, where: str) -> str:
    """The checked, normalised argument string of a ``kind`` directive written at ``where``."""
    if kind not in KINDS:
        known = ", ".join(sorted(KINDS))
        raise SiteError(f"{where}: unknown fourbar directive {kind!r} (known: {known})")
    k = KINDS[kind]
    if k.pattern is None:
        if not args:
            raise SiteError(f"{where}: fourbar:{kind} needs an expression")
        return args
    m = k.pattern.match(args)
    if m is None and kind == "end":
        raise SiteError(f"{where}: fourbar:end takes nothing or 'instructor', got {args!r}")
    if m is None and kind == "instructor":
        raise SiteError(f"{where}: fourbar:instructor takes no arguments, got {args!r}")
    if m is None:
        raise SiteError(f"{where}: bad arguments for fourbar:{kind}: {args!r}")
    return k.normalise(m, where)


def cache_key(d: Directive, ctx: Context) -> str:
    """The cache key of a computed block (the edition too, for kinds that differ by it)."""
    return d.key() + (f" edition={ctx.edition}" if KINDS[d.kind].by_edition else "")


def render_directive(d: Directive, ctx: Context) -> str:
    """The block (or inline text) of ``d`` on the page of ``ctx``: its anchor claimed (twice
    on one page is an error), then placed, or computed through the cache."""
    kind = KINDS[d.kind]
    if kind.anchor is not None:
        anchor = kind.anchor(d.args)
        if anchor in ctx.seen:
            raise SiteError(f"#{anchor} appears twice on this page")
        ctx.seen.add(anchor)
    if kind.place is not None:
        return kind.place(d, ctx)
    if ctx.plain:
        return kind.plain(d)
    assert kind.compute is not None
    compute = kind.compute
    return ctx.cache.get_or_compute(cache_key(d, ctx), lambda: compute(d, ctx))


def figure_data(name: str, cache: BlockCache) -> dict[str, str]:
    """{"svg", "alt", "caption"} of figure ``name``, through the cache."""
    def compute() -> str:
        fig = providers.figure(name)
        return json.dumps({"svg": fig.svg, "alt": fig.alt, "caption": fig.caption})

    return json.loads(cache.get_or_compute(f"figure {name}", compute))


def explorer_data(links: tuple[float, ...], cache: BlockCache) -> str:
    """The explorer's JSON data of the linkage ``links``, through the cache."""
    key = f"explorer {' '.join(f'{a:g}' for a in links)} n={providers.EXPLORER_SAMPLES}"
    return cache.get_or_compute(key, lambda: providers.explorer_json(links))  # type: ignore[arg-type]
