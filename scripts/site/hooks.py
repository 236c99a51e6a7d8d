"""MkDocs hooks of the fourbar textbook (registered in ``mkdocs.yml`` under ``hooks:``).

What they do, in build order:

``on_startup``        remember whether this is ``build`` or ``serve``.
``on_config``         put the checkout first on ``sys.path`` (the book shows *this* ``fourbar``),
                      default ``SOURCE_DATE_EPOCH`` to the last commit's time (reproducible dates),
                      open the block cache keyed on the package and site-layer sources, and under
                      ``mkdocs serve`` drop stale ``fourbar`` modules when the package changed.
                      Also pick the edition (``FOURBAR_EDITION``, below).
``on_files``          add every ``lectures/**/*.md`` as a page at ``lectures/...`` (docs_dir stays
                      ``docs/``; no symlinks), every figure a page asks for as a generated
                      ``figures/<name>.svg`` and every explorer's data as a generated
                      ``assets/explorer/linkage-A1-A2-A3-A4.json``.
``on_page_markdown``  expand the ``<!-- fourbar:... -->`` directives (see
                      ``fourbar_site.directives``); any failure stops the build with page:line.
                      Instructor regions (``<!-- fourbar:instructor -->`` ... ``<!-- fourbar:end
                      -->``) are dropped, unevaluated, from the public edition.
``on_page_content``   keep each lecture's HTML for the course pack.
``on_page_context``   fill the course-pack page (``docs/print.md``) with every lecture's HTML, in
                      navigation order (``fourbar_site.pack``).
``on_post_page``      typeset every formula of the page with the vendored KaTeX run by Node
                      (``katex_render``: HTML plus MathML; no script in the reader's browser),
                      then make the theme's markup valid and accessible (``html_fixes``).

Environment: ``FOURBAR_SITE_CACHE=0`` bypasses the cache, ``FOURBAR_SITE_CACHE_DIR`` moves it;
``FOURBAR_SITE_PLAIN=1`` renders every directive as an empty placeholder without computing
(the benchmark's "plain" build).

Editions: ``FOURBAR_EDITION=instructor`` builds the instructor edition: every exercise gets its
worked solution, every page a banner and ``noindex``, and the site goes to ``site-instructor/``
instead of ``site/`` (unless ``--site-dir`` names another directory), so that it is never
published by accident. Unset, empty or ``public``: the public (student) edition.
"""

from __future__ import annotations

import logging
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

from mkdocs.config.defaults import MkDocsConfig
from mkdocs.exceptions import PluginError
from mkdocs.plugins import event_priority
from mkdocs.structure.files import File, Files
from mkdocs.structure.pages import Page

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from fourbar_site import directives, downloads, pack, prefetch, registry  # noqa: E402
from fourbar_site.cache import BlockCache, tree_digest  # noqa: E402
from fourbar_site.errors import SiteError  # noqa: E402
from html_fixes import fix as fix_html  # noqa: E402
from katex_render import Katex, KatexError, typeset  # noqa: E402
from notfound import relocatable  # noqa: E402
from search_text import collect_equations, exclude_answers, rewrite_index  # noqa: E402

log = logging.getLogger("mkdocs.plugins.fourbar_site")

LECTURES = "lectures"
FIGURES = "figures"
DOWNLOADS = "downloads"
EXPLORERS = "assets/explorer"
EDITIONS = ("public", "instructor")
INSTRUCTOR_SITE_DIR = "site-instructor"

_state: dict[str, Any] = {"command": "build", "package_digest": None}


def _plain() -> bool:
    return os.environ.get("FOURBAR_SITE_PLAIN") == "1"


def edition() -> str:
    """The edition asked for by ``FOURBAR_EDITION`` (``public`` when unset or empty)."""
    value = os.environ.get("FOURBAR_EDITION", "").strip().lower() or "public"
    if value not in EDITIONS:
        raise PluginError(
            f"fourbar site: FOURBAR_EDITION must be 'public' or 'instructor', got {value!r}")
    return value


def _instructor() -> bool:
    return _state.get("edition") == "instructor"


def on_startup(command: str, dirty: bool) -> None:
    _state["command"] = command


def on_config(config: MkDocsConfig) -> MkDocsConfig:
    root = Path(config.config_file_path).resolve().parent
    _state["root"] = root
    if str(root) not in sys.path:
        sys.path.insert(0, str(root))
    if "SOURCE_DATE_EPOCH" not in os.environ:
        os.environ["SOURCE_DATE_EPOCH"] = _commit_time(root)
    package = tree_digest([root / "fourbar"]) if (root / "fourbar").exists() else "none"
    site_layer = tree_digest([HERE / "fourbar_site", HERE / "hooks.py"])
    previous = _state["package_digest"]
    if previous is not None and previous != package:
        # mkdocs serve keeps this process: forget the old package so the new one is imported.
        for name in [m for m in sys.modules if m == "fourbar" or m.startswith("fourbar.")]:
            del sys.modules[name]
        log.info("fourbar package changed: reloading it")
    _state["package_digest"] = package
    cache_dir = Path(os.environ.get("FOURBAR_SITE_CACHE_DIR", root / ".cache" / "fourbar-site"))
    _state["cache"] = BlockCache(cache_dir, f"{package}:{site_layer}")
    _state["figures"] = {}
    _state["explorers"] = {}
    _state["contents"] = {}
    _state["equations"] = []
    _state["pack"] = None
    if _state.get("katex") is not None:
        _state["katex"].close()
    katex_cache = None if os.environ.get("FOURBAR_SITE_CACHE") == "0" else cache_dir
    bundle = root / "docs" / "assets" / "katex" / "katex.min.js"
    if not bundle.is_file():  # a book without its own copy uses the one next to these hooks
        bundle = HERE.parents[1] / "docs" / "assets" / "katex" / "katex.min.js"
    _state["katex"] = Katex(bundle, katex_cache)
    _state["formulas"] = 0
    if _state.get("prefetch") is not None:
        _state["prefetch"].close()
    # a cold build: derivations and the verification report computed beside it, once
    _state["prefetch"] = prefetch.Prefetch(None) if _plain() else prefetch.start(
        root, [Path(config.docs_dir), root / LECTURES])
    # edit buttons only with a repository; the path below it is ours (not MkDocs' GitHub
    # default "edit/master/docs/"): on_files names each page's file from the repository root
    config.edit_uri = os.environ.get("REPO_EDIT_URI", "edit/main/") if config.repo_url else None
    ed = edition()
    _state["edition"] = ed
    config.extra["fourbar_edition"] = ed
    if ed == "instructor":
        if Path(config.site_dir).resolve() == (root / "site").resolve():
            config.site_dir = str(root / INSTRUCTOR_SITE_DIR)
        config.site_name = f"{config.site_name} (instructor edition)"
    log.info("fourbar site: %s edition into %s", ed, config.site_dir)
    return config


def _commit_time(root: Path) -> str:
    """Time of the last commit (seconds), so dates in the build depend on the checkout only."""
    try:
        out = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=root, capture_output=True,
                             text=True, timeout=30, check=False).stdout.strip()
    except OSError:
        out = ""
    return out if out.isdigit() else "0"


def _fail(exc: SiteError) -> PluginError:
    return PluginError(f"fourbar site: {exc}")


def on_files(files: Files, config: MkDocsConfig) -> Files:
    root: Path = _state["root"]
    lectures = root / LECTURES
    try:
        if not lectures.is_dir():
            raise SiteError(f"no {LECTURES}/ directory next to mkdocs.yml")
        for path in sorted(lectures.rglob("*.md")):
            uri = f"{LECTURES}/{path.relative_to(lectures).as_posix()}"
            if uri in files.src_uris:
                raise SiteError(f"{uri} exists both in docs/ and in {LECTURES}/")
            files.append(File(uri, str(root), config.site_dir, config.use_directory_urls))
        for f in files.documentation_pages():  # edit buttons (REPO_URL) name the file in the repo
            if not f.src_uri.startswith(f"{LECTURES}/") and f.generated_by is None:
                f.edit_uri = f"{Path(config.docs_dir).name}/{f.src_uri}"
        names: dict[str, str] = {}
        linkages: dict[tuple[float, ...], str] = {}
        for f in files.documentation_pages():
            text = Path(f.abs_src_path).read_text(encoding="utf-8") if f.abs_src_path else ""
            for d in directives.edition_directives(text, f.src_uri, _instructor()):
                if d.kind == "figure":
                    names.setdefault(d.args, d.where())
                elif d.kind == "explorer":
                    linkages.setdefault(directives.explorer_args(d.args).links, d.where())
        for name in sorted(names):
            _add_figure(files, config, name, names[name])
        for links in sorted(linkages):
            _add_explorer(files, config, links, linkages[links])
        _refuse_keys(files)
        _check_kernel(root)
        _add_downloads(files, config, root)
        # the names at the top of the site, by which 404.html finds the root (notfound.py)
        _state["top_level"] = sorted({f.dest_uri.split("/", 1)[0] for f in files}
                                     | {"404.html", "search", "sitemap.xml", "sitemap.xml.gz"})
    except SiteError as exc:
        raise _fail(exc) from exc
    return files


def _wheel(root: Path, tmp: Path) -> Path:
    """The package's wheel, built once per package digest (a build takes 10-20 s) and kept
    beside the block cache; the bytes are the same either way (SOURCE_DATE_EPOCH)."""
    digest = tree_digest([root / "fourbar", root / "pyproject.toml", root / "README.md"])
    kept = _state["cache"].directory / "wheels" / digest
    found = sorted(kept.glob("*.whl")) if kept.is_dir() else []
    if found and (kept / f"{found[0].name}.sha256").is_file():
        for f in (found[0], kept / f"{found[0].name}.sha256"):
            (tmp / f.name).write_bytes(f.read_bytes())
        return tmp / found[0].name
    try:
        wheel = downloads.build_wheel(root, tmp)
    except RuntimeError as exc:
        raise SiteError(str(exc)) from exc
    if _state["cache"].enabled:
        kept.mkdir(parents=True, exist_ok=True)
        for f in (wheel, wheel.with_name(f"{wheel.name}.sha256")):
            (kept / f.name).write_bytes(f.read_bytes())
    return wheel


def _add_downloads(files: Files, config: MkDocsConfig, root: Path) -> None:
    """Issue 18: the wheel the book was built with (and its hash) and each lecture's code as a
    script and a notebook, under ``downloads/``; only for a book with its own package."""
    _state["wheel"] = None
    if "run.md" not in files.src_uris or not (root / "pyproject.toml").is_file():
        return
    import tempfile

    with tempfile.TemporaryDirectory(prefix="fourbar-downloads-") as tmp:
        wheel = _wheel(root, Path(tmp))
        _state["wheel"] = downloads.Wheel(Path(wheel.name), downloads.sha256(wheel))
        for path in [wheel, wheel.with_name(f"{wheel.name}.sha256"),
                     *downloads.write_lecture_downloads(root / LECTURES, Path(tmp))]:
            files.append(File.generated(config, f"{DOWNLOADS}/{path.name}",
                                        content=path.read_bytes()))


def _refuse_keys(files: Files) -> None:
    """Issue 12.5: an assignment's key among the sources would be published; stop instead."""
    from fourbar.assign.safety import key_files_among

    leaked = key_files_among(f.abs_src_path for f in files if f.abs_src_path)
    if leaked:
        raise SiteError("private assignment files among the book's sources, not publishing: "
                        + ", ".join(map(str, leaked)))


def _add_figure(files: Files, config: MkDocsConfig, name: str, where: str) -> None:
    uri = f"{FIGURES}/{name}.svg"
    if _plain():
        data = {"svg": "<svg xmlns='http://www.w3.org/2000/svg' width='1' height='1'/>",
                "alt": name, "caption": name}
    else:
        try:
            data = registry.figure_data(name, _state["cache"])
        except SiteError as exc:
            raise SiteError(f"{where}: {exc}") from exc
        except Exception as exc:
            msg = f"{where}: figure {name!r} failed: {type(exc).__name__}: {exc}"
            raise SiteError(msg) from exc
    file = File.generated(config, uri, content=data["svg"])
    files.append(file)
    _state["figures"][name] = (file, data["alt"], data["caption"])


def _add_explorer(files: Files, config: MkDocsConfig, links: tuple[float, ...],
                  where: str) -> None:
    args = directives.ExplorerArgs(links, None, "minus")  # type: ignore[arg-type]
    uri = f"{EXPLORERS}/{args.stem}.json"
    if uri in files.src_uris:
        raise SiteError(f"{where}: {uri} exists in docs/ and would be generated")
    if _plain():
        text = '{"format":"fourbar-explorer/1"}'
    else:
        try:
            text = registry.explorer_data(links, _state["cache"])
        except SiteError as exc:
            raise SiteError(f"{where}: {exc}") from exc
        except Exception as exc:
            msg = f"{where}: explorer data for {args.stem} failed: {type(exc).__name__}: {exc}"
            raise SiteError(msg) from exc
    file = File.generated(config, uri, content=text)
    files.append(file)
    _state["explorers"][args.stem] = file


def _check_kernel(root: Path) -> None:
    """The explorer's kinematics (``docs/assets/explorer/fourbar-kernel.js``) is generated from
    the package's sympy derivations (``fourbar.content.jskernel``): a stale copy stops the build."""
    if _plain() or not (root / "docs" / EXPLORERS).is_dir():  # a book without the explorer
        return
    from fourbar.content import jskernel

    text = _state["cache"].get_or_compute(f"jskernel {jskernel.VERSION}", jskernel.generate)
    reason = jskernel.check(root, text)
    if reason:
        raise SiteError(reason)


def _render(d: directives.Directive, page: Page, seen: set[str]) -> str:
    ctx = registry.Context(
        page=page.file.src_uri, cache=_state["cache"], edition=_state["edition"], plain=_plain(),
        seen=seen, prepared={"figure": _state["figures"], "explorer": _state["explorers"]},
        url=lambda file: file.url_relative_to(page.file), state=_state)
    return registry.render_directive(d, ctx)


def on_page_markdown(markdown: str, page: Page, config: MkDocsConfig, files: Files) -> str:
    seen: set[str] = set()
    _state["prefetch"].wait("symbolic")  # not computed a second time here
    if "fourbar:verify" in markdown:
        _state["prefetch"].wait("report")
    if page.file.src_uri == "run.md" and _state.get("wheel") is not None:
        import fourbar

        markdown = downloads.fill_run_page(markdown, _state["wheel"], fourbar.__version__,
                                           downloads.lecture_list(_state["root"] / LECTURES))
    try:
        out = directives.expand(markdown, page.file.src_uri, lambda d: _render(d, page, seen),
                                instructor=_instructor())
        kinds = {d.kind for d in directives.edition_directives(markdown, page.file.src_uri,
                                                                _instructor())}
    except SiteError as exc:
        raise _fail(exc) from exc
    # the explorer's script and style are linked only by pages that show one (main.html)
    page.meta["fourbar_explorer"] = bool(kinds & {"explorer", "coursepack"})
    return out


def on_page_content(html: str, page: Page, config: MkDocsConfig, files: Files) -> str:
    if page.file.src_uri.startswith(f"{LECTURES}/") or pack.is_appendix(page.file.src_uri):
        _state["contents"][page.file.src_uri] = html
    return html


@event_priority(50)  # before Material's search plugin indexes the page (priority 0)
def on_page_context(context: dict, page: Page, config: MkDocsConfig, nav: Any) -> dict:
    """Fill the course pack with every lecture of the navigation, in order. Before that (and
    before the search plugin reads the page): folded answers are kept out of the search
    index, and the numbered equations are kept for it (``search_text``)."""
    if page.content:
        page.content = exclude_answers(page.content)
        _state["equations"].extend(collect_equations(page.content, page.file.src_uri, page.url))
    if page.file.src_uri != _state["pack"]:
        return context
    from mkdocs.structure.toc import AnchorLink, TableOfContents

    chosen = [
        pack.Lecture(p.url, pack.stem_of(p.file.src_uri), p.title or p.file.name,
                     _state["contents"][p.file.src_uri])
        for p in nav.pages if p.file.src_uri in _state["contents"]
    ]
    appendix = {pack.stem_of(uri) for uri in pack.APPENDICES}
    lectures = [lec for lec in chosen if lec.stem not in appendix]
    appendices = [lec for lec in chosen if lec.stem in appendix]
    content = page.content or ""
    if content.count(pack.PLACEHOLDER) != 1:
        raise _fail(SiteError(f"{page.file.src_uri}: the course pack's placeholder is missing"))
    page.content = content.replace(pack.PLACEHOLDER,
                                   pack.assemble(lectures, page.url, appendices))
    page.toc = TableOfContents([AnchorLink(lec.title, lec.stem, 2)
                                for lec in [*lectures, *appendices]]
                               + [AnchorLink("Answers", pack.ANSWERS_ID, 2)])
    return context


def on_post_page(output: str, page: Page, config: MkDocsConfig) -> str:
    """Typeset the math of the whole page (article, navigation and table of contents)."""
    try:
        output, n = typeset(output, _state["katex"])
    except KatexError as exc:
        raise PluginError(f"fourbar site: {page.file.src_uri}: {exc}") from exc
    _state["formulas"] += n
    return fix_html(output)


def on_post_template(output_content: str, template_name: str, config: MkDocsConfig) -> str:
    """The theme's static pages (``404.html``): the same fixes as every page, and links that
    work on any host, sub-path included (``notfound``)."""
    if template_name == "404.html":
        output_content = relocatable(output_content, config.site_url or "",
                                     _state.get("top_level", []))
    return fix_html(output_content)


@event_priority(-50)  # after the search plugin has written its index
def on_post_build(config: MkDocsConfig) -> None:
    _state["prefetch"].close()
    added = rewrite_index(Path(config.site_dir), _state.get("equations", []))
    log.info("fourbar site: search index without TeX, %d equation entries", added)
    cache: BlockCache = _state["cache"]
    log.info("fourbar site: %d computed blocks from cache, %d computed", cache.hits, cache.misses)
    katex: Katex = _state["katex"]
    katex.close()
    log.info("fourbar site: %d formulas typeset at build time (%d new to the KaTeX cache)",
             _state["formulas"], katex.rendered)


def on_build_error(error: Exception) -> None:
    if _state.get("prefetch") is not None:
        _state["prefetch"].close()
    if _state.get("katex") is not None:
        _state["katex"].close()
