"""The API reference documents every ``fourbar`` name the book's examples use (issue 18).

The names are collected from the code of the examples (the same blocks the snippet tests run
and the downloads contain): every ``import fourbar...`` and ``from fourbar... import ...``,
and every attribute chain on a name bound by those imports (``fourbar.algebraic.vdot``,
``symbolic.latex``). Each name is resolved by importing it, then mapped to where mkdocstrings
documents it: a module under its name, a class or function under the module that defines it
(``fourbar.Linkage`` is documented as ``fourbar.linkage.Linkage``), anything else under the
path it was reached by. The built API page must have an anchor for each.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import re

import pytest
from site_fixtures import ROOT, BuiltSite, cold_site

downloads = importlib.import_module("fourbar_site.downloads")

PAGES = sorted([*(ROOT / "lectures").glob("*.md"), *(ROOT / "docs").rglob("*.md")])
ANCHOR = re.compile(r'\bid="(fourbar[\w.]*)"')
ROLE = re.compile(r":(?:func|attr|data|class|mod|meth|exc|obj):`")


def names_used(code: str) -> set[str]:
    """The dotted ``fourbar`` names a piece of code imports or reaches through an import."""
    tree = ast.parse(code)
    bound: dict[str, str] = {}  # local name -> dotted path
    used: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "fourbar":
                    used.add(alias.name)
                    bound[alias.asname or alias.name.split(".")[0]] = (
                        alias.name if alias.asname else "fourbar")
        elif isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "fourbar":
            for alias in node.names:
                path = f"{node.module}.{alias.name}"
                used.add(path)
                bound[alias.asname or alias.name] = path
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            chain, base = [], node
            while isinstance(base, ast.Attribute):
                chain.append(base.attr)
                base = base.value
            if isinstance(base, ast.Name) and base.id in bound:
                used.add(".".join([bound[base.id], *reversed(chain)]))
    return used


def resolve(path: str) -> tuple[str, bool]:
    """Where ``path`` is documented, and whether it names something of the package (an
    attribute chain may end on a plain value, e.g. ``.items`` of a dict: not ours)."""
    parts = path.split(".")
    for n in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:n]))
        except ImportError:
            continue
        anchor = obj.__name__
        for part in parts[n:]:
            if not hasattr(obj, part):
                return anchor, False
            parent, obj = obj, getattr(obj, part)
            if inspect.ismodule(obj):
                anchor = obj.__name__
            elif (inspect.isclass(obj) or inspect.isfunction(obj)) and \
                    obj.__module__.startswith("fourbar"):
                anchor = f"{obj.__module__}.{obj.__qualname__}"
            elif inspect.ismodule(parent) or inspect.isclass(parent):
                anchor = f"{anchor}.{part}"  # a module constant, a property
            else:
                return anchor, False  # a method of a plain value
        return anchor, True
    raise AssertionError(f"{path}: not importable")


def used_in_book() -> dict[str, set[str]]:
    """Each documented place and the pages whose examples use it."""
    found: dict[str, set[str]] = {}
    for page in PAGES:
        rel = page.relative_to(ROOT).as_posix()
        if rel == "docs/reference/api.md":
            continue
        for block in downloads.blocks(page.read_text(encoding="utf-8"), rel):
            for name in names_used(block.code):
                anchor, ours = resolve(name)
                if ours:
                    found.setdefault(anchor, set()).add(rel)
    return found


def test_names_used() -> None:
    code = ("import fourbar\nfrom fourbar import Linkage, symbolic as s\n"
            "import fourbar.extrema as fx\nfrom fourbar.algebraic import IO_EQUATIONS\n"
            "fourbar.algebraic.vdot(1)\ns.latex('eq1')\nfx.extrema\nLinkage(5, 6, 8, 2).a\n"
            "IO_EQUATIONS.items()\nother.thing\n")
    assert names_used(code) == {
        "fourbar", "fourbar.Linkage", "fourbar.symbolic", "fourbar.extrema", "fourbar.algebraic",
        "fourbar.algebraic.IO_EQUATIONS", "fourbar.algebraic.vdot", "fourbar.symbolic.latex",
        "fourbar.extrema.extrema", "fourbar.algebraic.IO_EQUATIONS.items"}


def test_resolve() -> None:
    assert resolve("fourbar.Linkage") == ("fourbar.linkage.Linkage", True)
    assert resolve("fourbar.algebraic.IO_EQUATIONS") == ("fourbar.algebraic.IO_EQUATIONS", True)
    assert resolve("fourbar.algebraic.IO_EQUATIONS.items")[1] is False
    assert resolve("fourbar.kinematics.centres") == ("fourbar.kinematics.centres", True)


def test_the_book_uses_the_names_of_the_issue() -> None:
    """The collector finds what issue 18 lists (so an empty set cannot pass the next test)."""
    used = used_in_book()
    for name in ("fourbar.algebraic.IO_EQUATIONS", "fourbar.algebraic.io_residual",
                 "fourbar.algebraic.vdot_ratio", "fourbar.algebraic.vdot",
                 "fourbar.algebraic.vddot", "fourbar.algebraic.theta_ddot_from_v",
                 "fourbar.extrema.extrema", "fourbar.kinematics.centres.ratios_from_centres",
                 "fourbar.linkage.Linkage", "fourbar.kinematics.state.analyze"):
        assert name in used, name


@pytest.fixture(scope="module")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.mark.slow
def test_api_page_documents_every_name_the_book_uses(built_site: BuiltSite) -> None:
    html = (built_site.path / "reference" / "api" / "index.html").read_text(encoding="utf-8")
    anchors = set(ANCHOR.findall(html))
    missing = {name: sorted(pages) for name, pages in used_in_book().items()
               if name not in anchors}
    assert not missing, f"used in examples, absent from the API page: {missing}"


@pytest.mark.slow
def test_api_page_prints_no_sphinx_role(built_site: BuiltSite) -> None:
    """Roles such as :func:`solve` are reStructuredText; mkdocstrings prints them raw. The
    docstrings use Markdown cross-references instead (``[`solve`][fourbar...solve]``), and a
    cross-reference whose target the page does not document is printed raw too (autorefs only
    warns of it in some contexts), so none may be left over either."""
    html = (built_site.path / "reference" / "api" / "index.html").read_text(encoding="utf-8")
    text = re.sub(r"<[^>]+>", "", html)
    roles = sorted(set(re.findall(r":(?:func|attr|data|class|mod|meth|exc|obj):`?[\w.~]+", text)))
    assert roles == [], f"{len(roles)} Sphinx roles in docstrings, e.g. {roles[:3]}"
    unresolved = sorted(set(re.findall(r"\]\[(fourbar[\w.]*)\]", text)))
    assert unresolved == [], f"cross-references to undocumented names: {unresolved}"
    assert html.count("autorefs-internal") > 50  # the references became links


def test_docstrings_use_no_sphinx_role_nor_attribute_comment() -> None:
    """The source form of the same rule, for every module (also those the page leaves out):
    no Sphinx role in a docstring and no ``#:`` attribute comment, which griffe does not read
    (an attribute's docstring is the string literal after it)."""
    import griffe

    pkg = griffe.load("fourbar", search_paths=[str(ROOT)])
    found: list[str] = []

    def walk(obj) -> None:
        if obj.is_alias:
            return
        doc = obj.docstring
        if doc is not None and ROLE.search(doc.value):
            found.append(obj.path)
        if doc is not None and ">>>" in doc.value and not re.search(
                r"^Examples\n-+\s*$", doc.value.split(">>>")[0], re.M):
            found.append(f"{obj.path} (a >>> example outside an Examples section)")
        for member in obj.members.values():
            walk(member)

    walk(pkg)
    comments = [f"{p.relative_to(ROOT)}:{n}" for p in sorted((ROOT / "fourbar").rglob("*.py"))
                for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
                if line.lstrip().startswith("#:")]
    assert found == [] and comments == [], (found, comments)
