"""Screenshots of the learner's drawings, as a reader sees them (issue 15).

Each figure added for the learner is photographed in a real Chromium on the lecture page that
shows it, at a 1280 px desktop window and a 390 px phone, in the light and the dark palette:
``build/screenshots/<figure>-<width>-<palette>.png`` (gitignored; CI can keep them as
artifacts). Besides keeping the pictures, each shot checks what a reader would notice first:
the drawing loaded, it fits the window (no sideways scroll, nothing cut off), it is shown at a
readable size (the figure's natural width at 1280 px, the column's width on a phone), and its
panel is opaque in both palettes (the dark palette does not show through a transparent figure).
"""

from __future__ import annotations

import io

import pytest
import reader_view as rv
from site_fixtures import ROOT, BuiltSite, cold_site

pytestmark = [pytest.mark.slow, pytest.mark.browser]

SHOTS = ROOT / "build" / "screenshots"
PALETTES = {"light": "default", "dark": "slate"}
WIDTHS = (1280, 390)

NEW_FIGURES = {
    "two-assembly-modes": "01-the-planar-4r",
    "six-grashof-classes": "01-the-planar-4r",
    "circuit": "01-the-planar-4r",
    "toggle-poses": "03-velocity",
    "kennedy-number-lines": "04-instant-centres",
    "rate-and-acceleration": "06-acceleration",
}
"""The drawings added for the learner (issue 15), and the lecture page that shows each."""

SETTLE = """
const done = arguments[arguments.length - 1];
requestAnimationFrame(() => requestAnimationFrame(() => {
  const running = document.getAnimations().filter(
    a => a.effect && a.effect.getTiming().iterations !== Infinity);
  Promise.all(running.map(a => a.finished.catch(() => null))).then(() => done(true));
}));
"""

MEASURE = """
const fig = document.getElementById(arguments[0]);
fig.scrollIntoView({block: 'start'});
const img = fig.querySelector('img');
const r = img.getBoundingClientRect();
return {loaded: img.complete && img.naturalWidth > 0, natural: img.naturalWidth,
        shown: r.width, left: r.left, right: r.right,
        page: document.documentElement.scrollWidth, window: document.documentElement.clientWidth,
        column: fig.clientWidth - parseFloat(getComputedStyle(fig).paddingLeft)
                - parseFloat(getComputedStyle(fig).paddingRight)};
"""


@pytest.fixture(scope="module")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def browser(built_site: BuiltSite, tmp_path_factory: pytest.TempPathFactory):
    with rv.serve(built_site.path) as base:
        drv = rv.chromium(tmp_path_factory.mktemp("shots-profile"))
        try:
            yield drv, base
        finally:
            drv.quit()


def test_the_list_is_the_figures_added() -> None:
    """Every listed figure is one the package draws (a renamed figure cannot drop out)."""
    from fourbar.content.figures import FIGURES

    names = {f().name for f in FIGURES}
    assert set(NEW_FIGURES) <= names, set(NEW_FIGURES) - names


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("palette", sorted(PALETTES))
@pytest.mark.parametrize("name", sorted(NEW_FIGURES))
def test_figure_shot(browser, built_site: BuiltSite, name: str, palette: str, width: int) -> None:
    from PIL import Image
    from selenium.webdriver.common.by import By

    drv, base = browser
    page = built_site.path / "lectures" / NEW_FIGURES[name] / "index.html"
    rv.set_width(drv, width)
    rv.load(drv, rv.url_of(base, built_site.path, page))
    drv.execute_script("document.body.setAttribute('data-md-color-scheme', arguments[0]);",
                       PALETTES[palette])
    drv.set_script_timeout(30)
    drv.execute_async_script(SETTLE)
    m = drv.execute_script(MEASURE, name)
    assert m["loaded"], m
    assert m["page"] <= m["window"], f"the page scrolls sideways: {m}"
    assert m["left"] >= 0 and m["right"] <= m["window"] + 0.5, f"cut off: {m}"
    if width >= 1280:  # shown at its natural size (the text sizes the style guarantees)
        assert m["shown"] >= min(m["natural"], m["column"]) - 1, m
    else:  # on a phone it takes the figure card's whole width, not less
        assert m["shown"] >= min(m["natural"], m["column"]) - 1, m
    fig = drv.find_element(By.ID, name)
    png = fig.screenshot_as_png
    SHOTS.mkdir(parents=True, exist_ok=True)
    out = SHOTS / f"{name}-{width}-{palette}.png"
    out.write_bytes(png)
    assert out.stat().st_size > 5_000
    # the drawing's panel is opaque: its pixels do not take the dark page's background colour
    shot = Image.open(io.BytesIO(png)).convert("RGB")
    img_box = drv.execute_script(
        "const a = document.getElementById(arguments[0]).querySelector('img')"
        ".getBoundingClientRect(), f = document.getElementById(arguments[0])"
        ".getBoundingClientRect(); return [a.left - f.left, a.top - f.top, a.width, a.height];",
        name)
    x0, y0, w, h = (round(v) for v in img_box)
    drawing = shot.crop((max(x0, 0), max(y0, 0), min(x0 + w, shot.width),
                         min(y0 + h, shot.height)))
    colours = drawing.getcolors(maxcolors=1 << 16)
    assert colours is None or len(colours) > 8, "the drawing looks blank"
    light_share = sum(c for c, rgb in (colours or []) if sum(rgb) > 600) / max(
        1, drawing.width * drawing.height)
    assert colours is None or light_share > 0.5, (
        f"{name} ({palette}): the drawing's panel is not light ({light_share:.0%})")

