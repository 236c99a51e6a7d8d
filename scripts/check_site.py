"""Check a built site: internal links and anchors, and no reference to another host.

Usage: ``python scripts/check_site.py [SITE_DIR]`` (default ``site``). Prints one line per
problem and exits 1 if there is any, 0 otherwise.

What is checked
---------------
* Every HTML page: each ``href``/``src``/``srcset``/``poster``/``data``/``action`` (and
  ``style`` ``url()``) that points inside the site must name an existing file, and its
  ``#fragment`` an existing ``id`` (or ``<a name>``) of the target page. Pages count as the
  ``index.html`` of a directory URL.
* No attribute of any element, no inline style and no inline script may name another host
  (``http:``, ``https:``, ``ws:`` ... or ``//host``): neither resources nor plain links.
  The W3C namespace names (``NAMESPACE_URIS``) are not requests and are allowed where they
  are namespace names only: as the value of an ``xmlns``/``xmlns:*`` attribute, as the
  system identifier of an SVG's ``<!DOCTYPE>``, and in scripts as a whole string literal that
  is not handed to a fetching call (``createElementNS("http://www.w3.org/2000/svg", ...)``).
  Anywhere else (``src``, ``href``, ``data-src``, ``fetch(...)``) they are another host.
* Every stylesheet: ``url()`` and ``@import`` must be relative and exist.
* Every script (and SVG): URL literals are allowed only if listed in ``INERT_URLS`` with the
  reason they cannot cause a request (licence comments, code paths the site never takes);
  ``GUARDS`` turns each such code path into an HTML condition that is checked on every page.
"""

from __future__ import annotations

import re
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

URL_ATTRS = {"href", "src", "poster", "data", "action", "xlink:href", "formaction", "background",
             "data-src"}
NAMESPACE_URIS = (
    "http://www.w3.org/2000/svg",
    "http://www.w3.org/1999/xhtml",
    "http://www.w3.org/1999/xlink",
    "http://www.w3.org/1998/Math/MathML",
    "http://www.w3.org/XML/1998/namespace",
)
#: URL literals in the themes' and libraries' scripts that never turn into a request here, as
#: (host, path prefix): the site itself holds no such address, only Material's bundle does.
INERT_URLS: dict[tuple[str, str], str] = {
    ("unpkg.com", "/mermaid@11/dist/mermaid.min.js"):
        "Material loads mermaid only for a page with a mermaid diagram (guarded below)",
    ("unpkg.com", "/resize-observer-polyfill"):
        "Material loads it only when the browser lacks ResizeObserver (every target has it)",
    ("api.github.com", "/users/"): "repository facts, only with repo_url (guarded below)",
    ("api.github.com", "/repos/"): "repository facts, only with repo_url (guarded below)",
    ("${e}", "/api/v4/projects/"): "GitLab repository facts, only with repo_url (guarded)",
}


def is_inert(url: str) -> bool:
    """Whether a script's URL literal is one of :data:`INERT_URLS` (scheme https only)."""
    if not url.startswith("https://"):
        return False
    host, _, rest = url[len("https://"):].partition("/")
    return any(host == h and ("/" + rest).startswith(p) for h, p in INERT_URLS)


#: Licence and documentation comments of vendored code (a host name in a comment).
COMMENT_URL_HOSTS = {
    "www.mozilla.org", "github.com", "snowball.tartarus.org", "code.google.com", "tartarus.org",
    "wiki.ecmascript.org", "wiki.commonjs.org", "underscorejs.org", "people.mozilla.org",
    "narwhaljs.org", "msdn.microsoft.com", "lunrjs.com", "en.wikipedia.org", "docs.python.org",
    "chasen.org", "fontawesome.com", "developer.mozilla.org", "clipboardjs.com", "bit.ly",
}
#: (regex over a page's HTML that must NOT match, why): conditions under which an inert URL
#: above would become a request.
GUARDS = [
    (re.compile(r'class="[^"]*\bmermaid\b'), "a mermaid diagram makes Material load unpkg.com"),
    (re.compile(r'data-md-component="source"'), "repo_url makes Material query api.github.com"),
]
JS_URL = re.compile(
    r"""(?:https?|wss?|ftp):\/\/[^\s"'`<>)\\]+"""  # scheme://...
    r"""|(?<![:\w/\\])\/\/[a-z0-9-]+\.[a-z0-9.-]+\/""",  # protocol-relative //host/
    re.IGNORECASE,
)
CSS_URL = re.compile(r"""url\(\s*(['"]?)(?P<u>[^'")]*)\1\s*\)|@import\s+(['"])(?P<i>[^'"]+)\3""")
COMMENT = re.compile(r"/\*.*?\*/|(?<![:\\'\"])//[^\n]*", re.DOTALL)
LOCAL_HOSTS = {"127.0.0.1", "localhost"}
SCHEME_URL = re.compile(r"^\s*(?:[a-z][a-z0-9+.-]*:)?//", re.IGNORECASE)
XMLNS = re.compile(r"^xmlns(?::[\w.-]+)?$")
#: A call or assignment that would fetch the string literal that follows it.
FETCHING = re.compile(
    r"(?:\bfetch|\bopen|\bimport|importScripts|sendBeacon|WebSocket|EventSource|\bsrc|\bhref"
    r"|\burl|location|\baction)\s*(?:\(|=|:)\s*$",
    re.IGNORECASE,
)
SVG_NAMESPACE_USE = re.compile(
    r"""\bxmlns(?::[\w.-]+)?\s*=\s*(['"])(?P<u>[^'"]*)\1"""
    r"""|<!DOCTYPE\s+svg\s+PUBLIC\s+(['"])[^'"]*\3\s+(['"])(?P<d>[^'"]*)\4""",
    re.IGNORECASE,
)


def is_namespace_literal(text: str, start: int, end: int) -> bool:
    """True if ``text[start:end]`` is a W3C namespace name written as a whole string literal
    (quoted on both sides) that is not the argument of a fetching call or assignment."""
    url = text[start:end]
    if url not in NAMESPACE_URIS or start == 0 or end >= len(text):
        return False
    quote = text[start - 1]
    if quote not in "\"'`" or text[end] != quote:
        return False
    return not FETCHING.search(text[max(0, start - 41) : start - 1])


def is_external(url: str) -> bool:
    u = url.strip()
    if u.startswith("//"):
        return True
    scheme = urlsplit(u).scheme.lower()
    return scheme not in ("", "data", "mailto", "blob", "about")


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.refs: list[tuple[str, str, str]] = []  # (tag, attr, url)
        self.inline_css: list[str] = []
        self.inline_js: list[str] = []
        self._in: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        d = {k: v or "" for k, v in attrs}
        for k in ("id",):
            if d.get(k):
                self.ids.add(d[k])
        if tag == "a" and d.get("name"):
            self.ids.add(d["name"])
        for k, v in d.items():
            if k in URL_ATTRS and v:
                self.refs.append((tag, k, v))
            elif k in ("srcset", "imagesrcset") and v:
                for part in v.split(","):
                    if part.strip():
                        self.refs.append((tag, k, part.strip().split()[0]))
            elif k == "style":
                self.inline_css.append(v)
            elif k == "content" and tag == "meta" and is_external(v) and "://" in v:
                self.refs.append((tag, k, v))
            elif v and SCHEME_URL.match(v) and not (XMLNS.match(k) and v in NAMESPACE_URIS):
                self.refs.append((tag, k, v))  # any other attribute naming a host
        if tag in ("style", "script") and "src" not in d:
            self._in = tag
            if tag == "script" and d.get("type", "") not in ("", "text/javascript", "module"):
                self._in = None

    def handle_endtag(self, tag: str) -> None:
        if tag == self._in:
            self._in = None

    def handle_data(self, data: str) -> None:
        if self._in == "style":
            self.inline_css.append(data)
        elif self._in == "script":
            self.inline_js.append(data)


def _target(site: Path, page: Path, url: str) -> tuple[Path, str]:
    parts = urlsplit(url)
    path = unquote(parts.path)
    if path.startswith("/"):  # root-relative (MkDocs writes 404.html so): from the site root
        target = (site / path.lstrip("/")).resolve()
    else:
        target = (page.parent / path).resolve() if path else page.resolve()
    if path.endswith("/") or target.is_dir():
        target = target / "index.html"
    return target, unquote(parts.fragment)


def _js_problems(text: str, where: str) -> list[str]:
    out = []
    for m in JS_URL.finditer(text):
        url = m.group(0)
        if is_namespace_literal(text, m.start(), m.end()):
            continue
        if is_inert(url):
            continue
        host = urlsplit(url if "://" in url else "http:" + url).hostname or ""
        if host in LOCAL_HOSTS or host in COMMENT_URL_HOSTS:
            continue
        out.append(f"{where}: script names another host: {url}")
    return out


def _svg_problems(text: str, where: str) -> list[str]:
    """URLs in an SVG file: W3C namespace names only as ``xmlns`` values or the DOCTYPE's
    system identifier; everything else is checked as script text is."""
    allowed = set()
    for m in SVG_NAMESPACE_USE.finditer(text):
        group = "u" if m["u"] is not None else "d"
        url = m[group]
        if url in NAMESPACE_URIS or (group == "d" and url.startswith("http://www.w3.org/")):
            allowed.add(m.start(group))
    out = []
    for m in JS_URL.finditer(text):
        if m.start() in allowed:
            continue
        host = urlsplit(m.group(0) if "://" in m.group(0) else "http:" + m.group(0)).hostname
        if host in LOCAL_HOSTS:
            continue
        out.append(f"{where}: SVG names another host: {m.group(0)}")
    return out


def _css_problems(site: Path, text: str, base: Path, where: str) -> list[str]:
    out = []
    for m in CSS_URL.finditer(COMMENT.sub("", text) if "/*" in text else text):
        url = m["u"] if m["u"] is not None else m["i"]
        if not url or url.startswith(("data:", "#")):
            continue
        if is_external(url):
            out.append(f"{where}: stylesheet names another host: {url}")
            continue
        path = (base / unquote(urlsplit(url).path)).resolve()
        if not path.is_file():
            out.append(f"{where}: stylesheet url() to a missing file: {url}")
        elif site.resolve() not in path.parents:
            out.append(f"{where}: stylesheet url() outside the site: {url}")
    return out


def check_site(site: Path) -> list[str]:
    """All problems of the site built in ``site`` (empty list: the site is clean)."""
    site = site.resolve()
    problems: list[str] = []
    pages: dict[Path, _Page] = {}
    for html in sorted(site.rglob("*.html")):
        p = _Page()
        p.feed(html.read_text(encoding="utf-8"))
        pages[html.resolve()] = p
    for path, p in pages.items():
        rel = path.relative_to(site).as_posix()
        text = path.read_text(encoding="utf-8")
        for rx, why in GUARDS:
            if rx.search(text):
                problems.append(f"{rel}: {why}")
        for tag, attr, url in p.refs:
            if is_external(url):
                host = urlsplit(url if "://" in url else "http:" + url).hostname or url
                problems.append(f"{rel}: <{tag} {attr}> names another host ({host}): {url}")
                continue
            if urlsplit(url).scheme:
                continue  # data:, mailto:, ...
            target, frag = _target(site, path, url)
            if site not in target.parents and target != site:
                problems.append(f"{rel}: <{tag} {attr}> leaves the site: {url}")
            elif not target.is_file():
                problems.append(f"{rel}: <{tag} {attr}> to a missing file: {url}")
            elif frag and target.suffix == ".html":
                ids = pages[target].ids if target in pages else set()
                if frag not in ids:
                    problems.append(f"{rel}: <{tag} {attr}> to a missing anchor: {url}")
        for css in p.inline_css:
            problems += _css_problems(site, css, path.parent, f"{rel} (inline style)")
        for js in p.inline_js:
            problems += _js_problems(js, f"{rel} (inline script)")
    for css in sorted(site.rglob("*.css")):
        rel = css.relative_to(site).as_posix()
        problems += _css_problems(site, css.read_text(encoding="utf-8"), css.parent, rel)
    for js in sorted(site.rglob("*.js")):
        rel = js.relative_to(site).as_posix()
        problems += _js_problems(js.read_text(encoding="utf-8", errors="replace"), rel)
    for svg in sorted(site.rglob("*.svg")):
        rel = svg.relative_to(site).as_posix()
        problems += _svg_problems(svg.read_text(encoding="utf-8", errors="replace"), rel)
    return problems


def main(argv: list[str]) -> int:
    site = Path(argv[0]) if argv else Path("site")
    if not (site / "index.html").is_file():
        print(f"check_site: {site} is not a built site (no index.html)", file=sys.stderr)
        return 2
    problems = check_site(site)
    for line in problems:
        print(line)
    print(f"check_site: {len(problems)} problem(s) in {site}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
