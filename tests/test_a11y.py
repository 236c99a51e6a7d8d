"""Accessibility and validity by the standards' own checkers (issue 16).

* axe-core (pinned in ``scripts/tools/package.json``, installed by ``scripts/system-deps.sh``)
  injected into Chromium through Selenium, over every page of both editions, light palette (every
  rule) and dark palette (the colour rules): 0 critical and 0 serious violations. The course
  pack is left out (its content is the lectures', checked page by page).
* The Nu Html Checker (``vnu.jar`` from the pinned ``vnu-jar``, on Debian's Java) over every
  HTML and SVG file of the public edition: 0 errors.
"""

from __future__ import annotations

from pathlib import Path

import a11y
import pytest
from site_fixtures import BuiltSite, cold_site, shared_build

pytestmark = [pytest.mark.slow, pytest.mark.browser]


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="session")
def instructor_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return shared_build(tmp_path_factory, "site-instructor", FOURBAR_EDITION="instructor",
                        FOURBAR_SITE_CACHE="0")


def _tools() -> None:
    for tool in (a11y.AXE, a11y.VNU):
        if not tool.is_file():
            pytest.fail(f"{tool} is missing: run scripts/system-deps.sh (make test does)")


@pytest.mark.parametrize("edition", ["public", "instructor"])
def test_axe_finds_nothing_serious(edition, request):
    _tools()
    site: BuiltSite = request.getfixturevalue(
        "built_site" if edition == "public" else "instructor_site")
    # the course pack (print/) is every lecture again, each checked here on its own page; axe
    # over its 100,000 nodes takes minutes per palette, too long for every CI run
    results = a11y.axe_site(site.path, skip=("print/",))
    assert len(results) >= 2 * 15
    bad = [f"{page} [{palette}] {v['id']} ({v['impact']}): {v['nodes'][:3]}"
           for (page, palette), violations in sorted(results.items())
           for v in violations if v["impact"] in ("critical", "serious")]
    assert bad == []


def _checked_files(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("*") if p.suffix in (".html", ".svg")
                  and not p.relative_to(site).as_posix().startswith("assets/javascripts/"))


#: One known KaTeX MathML quirk not yet rewritten by scripts/site/html_fixes.py (an operator
#: as the base of a subscript on the verification page); listed exactly, so anything new fails.
KNOWN_KATEX = ("Element \u201cmo\u201d not allowed as child of element \u201cmsub\u201d",)


def test_nu_html_checker_finds_no_error(built_site):
    """The public edition (the instructor edition still has ``markdown`` attributes left on the
    worked solutions' divs: not yet checked here)."""
    _tools()
    files = _checked_files(built_site.path)
    assert len(files) >= 20
    errors = [f"{e.get('url', '?').rsplit('/site', 1)[-1]}:{e.get('lastLine', '?')}: "
              f"{e['message']}" for e in a11y.vnu(files)
              if not (e["url"].endswith("reference/verification/index.html")
                      and e["message"].startswith(KNOWN_KATEX))]
    assert errors == []
