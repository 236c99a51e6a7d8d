"""One local static server for a built site, shared by the tests and the scripts.

It behaves like the usual static hosts (GitHub Pages, Netlify, a plain nginx), so that what the
browser measures is what a reader gets:

* text (HTML, CSS, JS, JSON, SVG, XML) is gzipped when the client asks for it, so transfer
  sizes are the ones a reader downloads;
* the site may sit under a sub-path (``prefix="/fourbar/"``), as a GitHub project site does;
* a missing file gets the site's ``404.html`` with status 404, as the hosts serve it.

Usage::

    with serve(Path("site"), prefix="/book/") as base:   # base = "http://127.0.0.1:PORT/book/"
        ...

``Handler`` is the request handler on its own (``functools.partial(Handler, directory=...)``)
for code that runs its own ``ThreadingHTTPServer``.
"""

from __future__ import annotations

import functools
import gzip
import posixpath
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

#: Suffixes the usual hosts compress.
COMPRESS = frozenset({".html", ".css", ".js", ".json", ".svg", ".xml", ".txt", ".map"})


class Handler(SimpleHTTPRequestHandler):
    """Static files from ``directory``, quiet, gzipped when asked, under ``prefix``, with the
    site's ``404.html`` for a missing path."""

    prefix = "/"
    COMPRESS = COMPRESS  # kept as a class attribute: older callers read it from here

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - stdlib name
        pass

    def _site_path(self) -> str | None:
        """The request's path inside the site, or None when it lies outside the prefix."""
        path = unquote(urlsplit(self.path).path)
        if self.prefix != "/":
            if path == self.prefix.rstrip("/"):
                return ""  # /book -> redirect to /book/
            if not path.startswith(self.prefix):
                return None
            path = "/" + path[len(self.prefix):]
        return path

    def translate_path(self, path: str) -> str:
        inside = self._site_path()
        if inside is None:
            return str(Path(self.directory) / "\0-outside-the-prefix")
        return super().translate_path(inside)

    def do_GET(self) -> None:  # noqa: N802 - stdlib name
        self._answer(body=True)

    def do_HEAD(self) -> None:  # noqa: N802 - stdlib name
        self._answer(body=False)

    def _answer(self, body: bool) -> None:
        url_path = urlsplit(self.path).path
        path = Path(self.translate_path(self.path))
        status = 200
        if path.is_dir():
            if not url_path.endswith("/"):
                self.send_response(301)
                self.send_header("Location", url_path + "/")
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
            path = path / "index.html"
        if not path.is_file():
            path, status = Path(self.directory) / "404.html", 404
            if not path.is_file():
                self.send_error(404)
                return
        data = path.read_bytes()
        gzipped = ("gzip" in self.headers.get("Accept-Encoding", "")
                   and path.suffix in self.COMPRESS)
        if gzipped:
            data = gzip.compress(data, 6, mtime=0)
        self.send_response(status)
        self.send_header("Content-Type", self.guess_type(str(path)))
        if gzipped:
            self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        if body:
            try:
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):
                pass  # the browser dropped the request (a prefetch, a cancelled load)


def handler(site: Path, prefix: str = "/") -> functools.partial[Handler]:
    """A request handler class bound to ``site`` served under ``prefix`` (``/`` or
    ``/name/``)."""
    prefix = "/" + posixpath.normpath("/" + prefix).strip("/") + "/"
    prefix = "/" if prefix == "//" else prefix
    bound = type("BoundHandler", (Handler,), {"prefix": prefix})
    return functools.partial(bound, directory=str(site))


@contextmanager
def serve(site: Path, prefix: str = "/") -> Iterator[str]:
    """Serve ``site`` on 127.0.0.1 (a free port) under ``prefix`` for the duration of the
    block; yields the site's base URL (ending in ``/``)."""
    bound = handler(site, prefix)
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), bound)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}{bound.func.prefix}"
    finally:
        httpd.shutdown()
        httpd.server_close()
