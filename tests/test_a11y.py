"""Accessibility and validity by the standards' own checkers (issue 16).

* axe-core (pinned in ``scripts/tools/package.json``, installed by ``scripts/system-deps.sh``)
  injected into Chromium through Selenium, over every page of both editions, light palette (every
  rule) and dark palette (the colour rules): 0 violations of any impact, but for math-only
  table header cells (``a11y.MATH_ONLY``: why, there). The course pack is
  checked on its own (every rule but colour contrast, whose CSS and text are the lectures'
  and which takes minutes over its 100,000 nodes).
* The Nu Html Checker (``vnu.jar`` from the pinned ``vnu-jar``, on Debian's Java) over every
  HTML and SVG file of both editions: 0 errors, nothing allow-listed.
* Reduced motion (the media feature emulated in Chromium): nothing moves.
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
def test_axe_finds_nothing(edition, request):
    """Every impact: critical, serious, moderate and minor (but ``a11y.MATH_ONLY``)."""
    _tools()
    site: BuiltSite = request.getfixturevalue(
        "built_site" if edition == "public" else "instructor_site")
    results = a11y.axe_site(site.path, skip=("print/",))  # the pack: the test below
    assert len(results) >= 2 * 15
    bad = [f"{page} [{palette}] {v['id']} ({v['impact']}): {v['nodes'][:3]}"
           for (page, palette), violations in sorted(results.items()) for v in violations
           if not a11y.allowed(v)]
    assert bad == []


def test_axe_on_the_course_pack(built_site):
    _tools()
    results = a11y.axe_site(built_site.path, only=("print/",), palettes=a11y.PALETTES[:1],
                            rules={"color-contrast": {"enabled": False}})
    assert list(results) == [("print/index.html", "default")]
    bad = [f"{v['id']} ({v['impact']}): {v['nodes'][:3]}"
           for violations in results.values() for v in violations if not a11y.allowed(v)]
    assert bad == []


def test_nothing_moves_with_reduced_motion(built_site):
    import tempfile

    import reader_view as rv

    with tempfile.TemporaryDirectory() as prof, rv.serve(built_site.path) as base:
        drv = rv.chromium(Path(prof))
        try:
            for page in ("", "lectures/05-extreme-ratios/"):
                got = a11y.motion(drv, base + page)
                assert got["count"] == 0 and not got["smooth"], (page, got)
                assert got["running"] == 0, (page, got)
            # the control: without the preference the theme does animate (so the check sees)
            rv.load(drv, base)
            assert drv.execute_script(a11y.MOTION_JS)["count"] > 0
        finally:
            drv.quit()


def _checked_files(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("*") if p.suffix in (".html", ".svg")
                  and not p.relative_to(site).as_posix().startswith("assets/javascripts/"))


@pytest.mark.parametrize("edition", ["public", "instructor"])
def test_nu_html_checker_finds_no_error(edition, request):
    _tools()
    site: BuiltSite = request.getfixturevalue(
        "built_site" if edition == "public" else "instructor_site")
    files = _checked_files(site.path)
    assert len(files) >= 20
    assert sum(p.suffix == ".svg" for p in files) >= 12
    errors = [f"{e.get('url', '?').rsplit(site.path.name, 1)[-1]}:{e.get('lastLine', '?')}: "
              f"{e['message']}" for e in a11y.vnu(files)]
    assert errors == []
