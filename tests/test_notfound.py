"""``404.html`` on a sub-path host: the site served under ``/book/`` (as a GitHub project site
is), a missing URL at several depths gets the 404 page, and in Chromium that page is styled
(Material's stylesheet applied), and every link and asset on it resolves inside ``/book/`` to a
file the site has.
"""

from __future__ import annotations

import re
import tempfile
import urllib.error
import urllib.request
from pathlib import Path

import pytest
import reader_view as rv
from site_fixtures import BuiltSite, cold_site

pytestmark = [pytest.mark.slow, pytest.mark.browser]

PREFIX = "/book/"
MISSING = ("nope", "lectures/nope", "lectures/01-the-planar-4r/no/such/page/", "a/b/c")


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


def test_no_root_absolute_link_in_the_404_page(built_site: BuiltSite):
    page = (built_site.path / "404.html").read_text(encoding="utf-8")
    assert not re.search(r'\s(?:href|src|action)="/(?!/)', page)


@pytest.fixture(scope="module")
def views(built_site: BuiltSite) -> dict[str, dict]:
    out = {}
    with tempfile.TemporaryDirectory() as prof, rv.serve(built_site.path, PREFIX) as base:
        drv = rv.chromium(Path(prof))
        try:
            for missing in MISSING:
                drv.get(base + missing)
                out[missing] = drv.execute_script("""
                  const urls = [...document.querySelectorAll('a[href], link[href]')]
                    .map(e => e.href).concat([...document.querySelectorAll('script[src], img[src]')]
                    .map(e => e.src));
                  const sheets = [...document.styleSheets].filter(s => {
                    try { return s.cssRules.length > 0; } catch (e) { return false; } });
                  return {urls, sheets: sheets.map(s => s.href),
                          header: getComputedStyle(document.querySelector('.md-header'))
                                    .backgroundColor,
                          title: document.querySelector('h1') &&
                                 document.querySelector('h1').textContent};""")
        finally:
            drv.quit()
        # each URL the pages name, fetched from the same server
        for view in out.values():
            view["status"] = {}
            for url in sorted({u.split("#")[0] for u in view["urls"]}):
                if not url.startswith("http://127.0.0.1"):
                    continue
                try:
                    with urllib.request.urlopen(url) as r:
                        view["status"][url] = r.status
                except urllib.error.HTTPError as exc:
                    view["status"][url] = exc.code
        out["base"] = {"url": base}
    return out


def test_the_server_serves_nothing_outside_the_prefix(built_site: BuiltSite):
    with rv.serve(built_site.path, PREFIX) as base:
        outside = base[:-len(PREFIX)] + "/index.html"
        with pytest.raises(urllib.error.HTTPError) as exc:
            urllib.request.urlopen(outside)
        assert exc.value.code == 404
        with urllib.request.urlopen(base + "lectures/") as r:
            assert r.status == 200


@pytest.mark.parametrize("missing", MISSING)
def test_the_404_page_is_styled_and_its_links_work_under_a_prefix(views, missing):
    view, base = views[missing], views["base"]["url"]
    assert view["title"] and "404" in view["title"]
    assert any("main." in (s or "") for s in view["sheets"]), view["sheets"]
    assert view["header"] not in ("rgba(0, 0, 0, 0)", "transparent")  # Material's header
    local = [u for u in view["status"]]
    assert len(local) > 20
    assert all(u.startswith(base) for u in local), [u for u in local if not u.startswith(base)]
    assert {u: s for u, s in view["status"].items() if s != 200} == {}
