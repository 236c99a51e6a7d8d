"""``404.html`` that works wherever the book is hosted, at any depth of a missing URL.

A host serves the site's ``404.html`` for every missing path (``/fourbar/lectures/nope``), so
MkDocs writes its links root-absolute (``/assets/...``, or the path of ``site_url``). On a
sub-path host without the matching ``site_url`` (a GitHub project site, a course server's
``/~me/book/``) they point outside the book and the page has no style and no working links.

``relocatable`` makes every link of the page relative to the site root, and puts first in its
``<head>`` a short script that finds the site root from the missing URL and sets it as the
page's ``<base>``: the root is the path up to the first segment that names a top-level entry of
the site (``lectures``, ``assets``, ...), or else the folder of the missing page. Material's
configuration (``__config``: its base, the search worker) is set to that root before its bundle
runs. Without JavaScript the relative links still resolve for a missing page one level below
the root.
"""

from __future__ import annotations

import json
import re
from urllib.parse import urlsplit

_ATTR = re.compile(r'(?P<pre>\s(?:href|src|action)=")(?P<url>/[^"]*)"')
_CONFIG = re.compile(r'(<script id="__config" type="application/json">)(?P<json>.*?)(</script>)',
                     re.DOTALL)
_BUNDLE = re.compile(r'<script src="[^"]*assets/javascripts/bundle\.[^"]*"')

ROOT_JS = """(function () {
  var known = %s;
  var segs = location.pathname.split("/").slice(1);
  var i = -1;
  for (var k = 0; k < segs.length; k++) {
    if (known.indexOf(decodeURIComponent(segs[k])) >= 0) { i = k; break; }
  }
  var dir = function (n) {
    return "/" + segs.slice(0, n).map(function (s) { return s + "/"; }).join("");
  };
  var root = null;
  if (i >= 0) root = dir(i);
  else {  // no known name in the path: the deepest folder that has this 404.html
    if (segs.length && segs[segs.length - 1] === "") segs.pop();
    for (var n = segs.length - 1; n >= 0 && root === null; n--) {
      try {
        var x = new XMLHttpRequest();
        x.open("HEAD", dir(n) + "404.html", false);
        x.send();
        if (x.status === 200) root = dir(n);
      } catch (e) { break; }
    }
    if (root === null) root = dir(Math.max(segs.length - 1, 0));
  }
  window.__fbRoot = root;
  document.write('<base href="' + root.replace(/"/g, "%%22") + '">');
})();"""

CONFIG_JS = """(function () {
  var c = document.getElementById("__config");
  if (!c || !window.__fbRoot) return;
  var j = JSON.parse(c.textContent);
  j.base = window.__fbRoot;
  c.textContent = JSON.stringify(j);
})();"""


def _relative(url: str, prefix: str) -> str:
    """A root-absolute URL (under ``prefix``) made relative to the site root."""
    path = url[len(prefix):] if url.startswith(prefix) else url.lstrip("/")
    return "./" if path in ("", ".") else path


def relocatable(page: str, site_url: str, top_level: list[str]) -> str:
    """``page`` (the rendered ``404.html``) with links relative to the site root and the
    script that sets the root (``top_level``: the names at the top of the built site)."""
    prefix = urlsplit(site_url or "").path or "/"
    prefix = prefix if prefix.endswith("/") else prefix + "/"
    page = _ATTR.sub(lambda m: f'{m["pre"]}{_relative(m["url"], prefix)}"', page)

    def config(m: re.Match[str]) -> str:
        data = json.loads(m["json"])
        data["base"] = "."
        if isinstance(data.get("search"), str) and data["search"].startswith("/"):
            data["search"] = _relative(data["search"], prefix)
        return m.group(1) + json.dumps(data) + m.group(3)

    page = _CONFIG.sub(config, page, count=1)
    script = "<script>" + ROOT_JS % json.dumps(sorted(set(top_level))) + "</script>"
    # right after the charset declaration (which must stay in the first 1024 bytes), before
    # the first URL of the page
    at = re.search(r"<meta charset=[^>]*>", page) or re.search(r"<head>", page)
    if at is not None:
        page = page[:at.end()] + script + page[at.end():]
    return _BUNDLE.sub(lambda m: f"<script>{CONFIG_JS}</script>" + m.group(0), page, count=1)
