"""The built site in a real headless Chromium (Debian's chromium + /usr/bin/chromedriver).

Every lecture page is loaded from a local ``http.server`` on 127.0.0.1 and must show: all math
typeset by the vendored KaTeX (no error marker, no raw TeX left), every image loaded, no console
error, no request to any host but the local server, under 1 MB transferred and nothing wider
than the window. Pages are weighed as a first visit (browser cache off) from a server that gzips
text as the usual hosts do. No page scrolls sideways at 1280 px, nor the lectures on a 390 px
phone. Screenshots (light and dark palette) go to ``test-artifacts/``. The course pack
and the problem sets page get the same checks (but no size limit: the pack is the whole book).
The explorer of a real lecture page is driven with the slider and the keyboard and must show
``fourbar.analyze``'s ratios to 4 decimals.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import reader_view as rv
from site_fixtures import ROOT, BuiltSite, cold_site, lecture_pages

pytestmark = [pytest.mark.slow, pytest.mark.browser]

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
ARTIFACTS = ROOT / "test-artifacts"
LOCAL = {"127.0.0.1", "localhost"}
MAX_BYTES = 1_000_000
TEX_COMMAND = re.compile(r"\\(?:frac|dot|ddot|theta|sqrt|left|right|text|tag|cdot|pm)\b")
PHONE = {"width": 390, "height": 844, "deviceScaleFactor": 1, "mobile": True}


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def server(built_site: BuiltSite) -> Iterator[str]:
    """The site from the one local static server (gzip as the usual hosts do, so the transfer
    sizes the browser reports are what a reader downloads)."""
    with rv.serve(built_site.path) as base:
        yield base


@pytest.fixture(scope="module")
def driver(tmp_path_factory: pytest.TempPathFactory):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    for exe in (CHROMIUM, CHROMEDRIVER):
        if not exe.exists():
            pytest.fail(f"{exe} is missing (.ci/run installs Debian's chromium, chromium-driver)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = str(CHROMIUM)
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1280,1000",
                 f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    drv = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=opts)
    drv.set_page_load_timeout(180)  # the course pack (nine lectures, explorers) on a busy machine
    drv.execute_cdp_cmd("Network.enable", {})  # every page is weighed as a first visit
    drv.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": True})
    try:
        yield drv
    finally:
        drv.quit()


def _url(server: str, site: Path, page: Path) -> str:
    return server + page.parent.relative_to(site).as_posix().strip(".") + "/"


def _wait_for_math(driver) -> None:
    from selenium.webdriver.support.ui import WebDriverWait

    WebDriverWait(driver, 15).until(lambda d: d.execute_script(
        "return document.readyState === 'complete' && [...document.querySelectorAll('.arithmatex')]"
        ".every(e => e.querySelector('.katex'))"))


STATE_JS = """
const article = document.querySelector('article') || document.body;
const clone = article.cloneNode(true);
clone.querySelectorAll('.katex, pre, code, script, style').forEach(e => e.remove());
return {
  arithmatex: document.querySelectorAll('.arithmatex').length,
  typeset: [...document.querySelectorAll('.arithmatex')]
    .filter(e => e.querySelector('.katex')).length,
  errors: document.querySelectorAll('.katex-error').length,
  text: clone.textContent,
  images: [...document.images].map(i => ({src: i.currentSrc || i.src, complete: i.complete,
                                          width: i.naturalWidth})),
  resources: performance.getEntriesByType('resource').map(r => ({name: r.name,
                                                                size: r.transferSize})),
  navigation: performance.getEntriesByType('navigation').map(r => r.transferSize)[0] || 0,
  scrollWidth: document.documentElement.scrollWidth,
  clientWidth: document.documentElement.clientWidth,
};
"""


def _requested_hosts(driver) -> set[str]:
    hosts = set()
    for entry in driver.get_log("performance"):
        msg = json.loads(entry["message"])["message"]
        if msg.get("method") == "Network.requestWillBeSent":
            url = msg["params"]["request"]["url"]
            if urlsplit(url).scheme in ("http", "https", "ws", "wss"):
                hosts.add(urlsplit(url).hostname or url)
    return hosts


def test_every_lecture_page_renders_offline(built_site, server, driver):
    """Every lecture, plus the home page and the verification page (the most math)."""
    site = built_site.path
    pages = lecture_pages(site)
    assert len(pages) >= 7
    pages += [site / "index.html", site / "reference" / "verification" / "index.html",
              site / "instructors" / "assignments" / "index.html"]
    pack = site / "print" / "index.html"
    pages.append(pack)
    problems: list[str] = []
    for page in pages:
        url = _url(server, site, page)
        driver.get_log("performance")  # drop entries of the previous page
        driver.get_log("browser")
        driver.get(url)
        try:
            _wait_for_math(driver)
        except Exception:
            problems.append(f"{url}: math was not typeset within 15 s")
        state = driver.execute_script(STATE_JS)
        name = page.relative_to(site).as_posix()
        if state["typeset"] != state["arithmatex"]:
            problems.append(f"{name}: {state['arithmatex'] - state['typeset']} math blocks untyped")
        if state["errors"]:
            problems.append(f"{name}: {state['errors']} KaTeX error markers")
        for raw in ("\\(", "\\)", "\\[", "\\]", "$$"):
            if raw in state["text"]:
                problems.append(f"{name}: raw TeX {raw!r} left in the page text")
        commands = sorted(set(TEX_COMMAND.findall(state["text"])))
        if commands:  # TeX outside any math delimiters, shown as it was written
            problems.append(f"{name}: raw TeX left in the page text: {commands[:5]}")
        if state["scrollWidth"] > state["clientWidth"]:
            problems.append(f"{name}: the page is {state['scrollWidth']} px wide in a "
                            f"{state['clientWidth']} px window")
        for img in state["images"]:
            if not img["complete"] or img["width"] == 0:
                problems.append(f"{name}: image not loaded: {img['src']}")
        for entry in driver.get_log("browser"):
            if entry["level"] in ("SEVERE", "ERROR"):
                problems.append(f"{name}: console error: {entry['message']}")
        hosts = _requested_hosts(driver) | {
            urlsplit(r["name"]).hostname or "" for r in state["resources"]
            if urlsplit(r["name"]).scheme in ("http", "https")}
        if hosts - LOCAL:
            problems.append(f"{name}: requests to other hosts: {sorted(hosts - LOCAL)}")
        wire = state["navigation"] + sum(r["size"] for r in state["resources"])
        if wire >= MAX_BYTES and page != pack:
            problems.append(f"{name}: {wire} bytes on the wire (limit {MAX_BYTES})")
    assert problems == []


def _all_pages(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("index.html") if p.parent == site or
                  not p.parent.relative_to(site).as_posix().startswith(("assets", "search")))


def _width(driver, url: str) -> tuple[int, int]:
    driver.get(url)
    try:
        _wait_for_math(driver)
    except Exception:
        pass  # reported by the rendering test; the width is still worth knowing
    return tuple(driver.execute_script(
        "return [document.documentElement.scrollWidth, document.documentElement.clientWidth];"))


def test_no_page_is_wider_than_the_window(built_site, server, driver):
    """No page scrolls sideways: every page at 1280 px, the lectures, the verification page and
    the problem sets on a 390 px phone (a long equation or table scrolls in its own block)."""
    site = built_site.path
    pages = _all_pages(site)
    assert len(pages) >= 15
    wide = []
    for page in pages:
        sw, cw = _width(driver, _url(server, site, page))
        if sw > cw:
            wide.append(f"{page.relative_to(site)}: {sw} px in a {cw} px window")
    phone_pages = [*lecture_pages(site), site / "reference" / "verification" / "index.html",
                   site / "instructors" / "assignments" / "index.html", site / "index.html"]
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", PHONE)
    try:
        for page in phone_pages:
            sw, cw = _width(driver, _url(server, site, page))
            assert cw == PHONE["width"], "the phone emulation did not take"
            if sw > cw:
                wide.append(f"{page.relative_to(site)} (phone): {sw} px in a {cw} px window")
    finally:
        driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    assert wide == []


def test_screenshots_light_and_dark(built_site, server, driver):
    """Screenshots (artifacts): the overview lecture (light, dark), lecture 1, verification."""
    site = built_site.path
    index = site / "lectures" / "index.html"
    first = next(p for p in lecture_pages(site) if p.parent.name.startswith("01-"))
    ARTIFACTS.mkdir(exist_ok=True)
    shots = [(index, "light", "lecture-index-light.png"),
             (index, "dark", "lecture-index-dark.png"),
             (first, "light", "lecture-01-light.png"),
             (site / "reference" / "verification" / "index.html", "light", "verification.png")]
    fifth = next(p for p in lecture_pages(site) if p.parent.name.startswith("05-"))
    shots += [(fifth, "light", "figure-light.png"), (fifth, "dark", "figure-dark.png")]
    for page, palette, filename in shots:
        driver.get(_url(server, site, page))
        _wait_for_math(driver)
        scheme = "slate" if palette == "dark" else "default"
        driver.execute_script(
            "document.body.setAttribute('data-md-color-scheme', arguments[0]);", scheme)
        if filename.startswith("figure-"):  # a figure card, in view
            driver.execute_script("document.querySelector('.fb-figure').scrollIntoView();")
        out = ARTIFACTS / filename
        assert driver.save_screenshot(str(out))
        assert out.stat().st_size > 10_000


def _explorer_page(site: Path) -> Path:
    """A built lecture page with an explorer: lecture 4 or 5 once they have one, else any."""
    pages = [p for p in lecture_pages(site)
             if 'class="fourbar-explorer"' in p.read_text(encoding="utf-8")]
    assert pages, "no lecture page shows an explorer"
    preferred = [p for p in pages if p.parent.name.startswith(("04-", "05-"))]
    return (preferred or pages)[0]


def _shown(text: str) -> float:
    t = text.strip().replace("\u2212", "-")
    special = {"\u221e": math.inf, "-\u221e": -math.inf, "undefined": math.nan, "": math.nan}
    return special[t] if t in special else float(t)


def _open_explorer(driver, url: str):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    driver.get(url)
    WebDriverWait(driver, 20).until(lambda d: d.execute_script(
        "const e = document.querySelector('.fourbar-explorer');"
        # a reader scrolls to it: an explorer in a lecture is drawn as it comes near the view
        "if (e) e.scrollIntoView({block: 'center'});"
        "return e && e.dataset.fbxReady === 'yes' && !!window.fourbarExplorer;"))
    return driver.find_element(By.CSS_SELECTOR, ".fourbar-explorer")


BATCH_JS = """
const [configs, linkages] = arguments;
const X = window.fourbarExplorer;
const run = (f) => { try { return f(); } catch (e) { return {error: e.kind || String(e)}; } };
const t0 = performance.now();
const states = configs.map(c => run(() => { X.set(c); return X.state(); }));
const t1 = performance.now();
const extrema = linkages.map(a => run(() => { X.set({a: a, omega1: 1}); return X.extrema(); }));
return {states, extrema, ms_per_set: (t1 - t0) / configs.length};
"""


def test_explorer_contract_matches_the_package(built_site, server, driver):
    """window.fourbarExplorer.set/state/extrema against fourbar analyze and fourbar extrema:
    at least 1000 configurations (every Grashof class, both modes, dead centres, toggles,
    theta1 = 0 and 180) to 1e-9 relative (explorer_configs.tolerance), and the extrema of 100
    random linkages to 1e-6 deg. One batched execute_script."""
    from explorer_configs import (
        configurations,
        differences,
        expected,
        expected_extrema,
        extrema_differences,
        extrema_linkages,
        tolerance,
    )

    site = built_site.path
    _open_explorer(driver, _url(server, site, site / "explorer" / "index.html"))
    configs = configurations()
    linkages = extrema_linkages(100)
    assert len(configs) >= 1000
    driver.set_script_timeout(900)
    driver.command_executor._client_config.timeout = 900  # a loaded machine: minutes, not 120 s
    got = driver.execute_script(BATCH_JS, configs, linkages)
    bad, worst = [], 0.0
    for cfg, g in zip(configs, got["states"], strict=True):
        diffs, w = differences(expected(cfg), g, tolerance(cfg))
        worst = max(worst, w)
        bad += [f"{cfg}: {d}" for d in diffs]
    assert bad[:20] == [], f"{len(bad)} differences"
    ex_bad, ex_worst = [], 0.0
    for a, g in zip(linkages, got["extrema"], strict=True):
        diffs, w = extrema_differences(expected_extrema(a), g)
        ex_worst = max(ex_worst, w)
        ex_bad += [f"{a}: {d}" for d in diffs]
    assert ex_bad[:20] == [], f"{len(ex_bad)} differences"
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "explorer-contract.json").write_text(json.dumps({
        "configurations": len(configs), "max_relative_difference": worst,
        "extrema_linkages": len(linkages), "max_extrema_theta1_difference_deg": ex_worst,
        "ms_per_set": got["ms_per_set"]}, indent=1) + "\n", encoding="utf-8")


def test_explorer_in_a_lecture_shows_fourbar_analyze(built_site, server, driver):
    """The embedded explorer of a lecture opens at its directive's pose and shows analyze's
    twelve ratios (4 decimals); the slider moves theta1 in (-180, 180] without wrapping."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    from fourbar import Linkage, analyze

    site = built_site.path
    driver.get_log("browser")
    root = _open_explorer(driver, _url(server, site, _explorer_page(site)))
    a = [float(x) for x in root.get_attribute("data-a").split(",")]
    t0 = float(root.get_attribute("data-theta1"))
    assert float(root.get_attribute("data-state-theta1")) == t0
    st = analyze(Linkage(*a), t0, mode=root.get_attribute("data-mode"))
    for (i, j), want in st.ratios.items():
        text = root.find_element(By.CSS_SELECTOR, f'td.fbx-ratio[data-ratio="{i}/{j}"]').text
        assert abs(_shown(text) - want) <= 0.5e-4 + 1e-9, (i, j, text, want)
    slider = root.find_element(By.CSS_SELECTOR, ".fbx-slider")
    assert (slider.get_attribute("min"), slider.get_attribute("max")) == ("-180", "180")
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", slider)
    driver.execute_script("arguments[0].value = -170; arguments[0].dispatchEvent("
                          "new Event('input', {bubbles: true}));", slider)
    assert float(root.get_attribute("data-state-theta1")) == -170.0
    slider.send_keys(Keys.ARROW_LEFT)
    assert float(root.get_attribute("data-state-theta1")) == pytest.approx(-170.1)
    errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []


def _boxes(driver) -> list[dict]:
    return driver.execute_script(
        "return [...document.querySelectorAll('.fourbar-explorer .fbx-view .fbx-label')].map(t => {"
        "const b = t.getBBox(); return {text: t.textContent, x: b.x, y: b.y, w: b.width, "
        "h: b.height};});")


def test_explorer_page_labels_url_and_exports(built_site, server, driver):
    """The explorer page: the URL gives the view (and follows it), no two centre labels overlap
    (at theta1 = 171 deg mode plus and across a sweep), an off-view centre is marked with its
    coordinates, the command, CSV and SVG exports are right."""
    from selenium.webdriver.common.by import By

    from fourbar import Linkage, analyze

    site = built_site.path
    base = _url(server, site, site / "explorer" / "index.html")
    root = _open_explorer(driver, base + "?a=5,6,8,2&theta1=171&mode=plus")
    st = driver.execute_script("return window.fourbarExplorer.state();")
    want = analyze(Linkage(5, 6, 8, 2), 171.0, mode="plus")
    assert st["mode"] == "plus" and st["theta"]["4"] == pytest.approx(want.theta[4], rel=1e-12)
    for t1 in [171.0] + [float(t) for t in range(-180, 180, 15)]:
        for mode in ("minus", "plus"):
            driver.execute_script("window.fourbarExplorer.set(arguments[0]);",
                                  {"theta1": t1, "mode": mode})
            boxes = _boxes(driver)
            assert len(boxes) == 6
            for p in range(6):
                for q in range(p + 1, 6):
                    b, c = boxes[p], boxes[q]
                    dx = min(b["x"] + b["w"], c["x"] + c["w"]) - max(b["x"], c["x"])
                    dy = min(b["y"] + b["h"], c["y"] + c["h"]) - max(b["y"], c["y"])
                    overlap = dx > 0.5 and dy > 0.5
                    assert not overlap, (t1, mode, b["text"], c["text"])
    driver.execute_script("window.fourbarExplorer.set(arguments[0]);",
                          {"a": [5, 6, 8, 2], "theta1": 45, "mode": "minus"})
    assert "a=5,6,8,2&theta1=45&mode=minus" in driver.current_url
    off = root.find_element(By.CSS_SELECTOR, ".fbx-offview-list").text  # P13 at x = 32.46
    assert "P\u2081\u2083 = (32.4571" in off
    assert [b["text"] for b in _boxes(driver) if b["text"].startswith("P\u2081\u2083")] == [
        "P\u2081\u2083 (32.46, 0.00)"]
    cmd = driver.execute_script("return window.fourbarExplorer.command();")
    assert cmd == "fourbar analyze 5 6 8 2 --theta1 45 --mode minus --omega1 1 --alpha1 0"
    csv = driver.execute_script("return window.fourbarExplorer.csv();").splitlines()
    assert csv[0].startswith("theta1_deg,theta2_deg") and len(csv) == 1 + 360
    row = next(dict(zip(csv[0].split(","), r.split(","), strict=True)) for r in csv[1:]
               if r.startswith("45,"))
    assert float(row["theta1_deg"]) == 45.0
    assert float(row["ratio_4_1"]) == pytest.approx(analyze(Linkage(5, 6, 8, 2), 45.0).ratios[
        4, 1], rel=1e-12)
    svg = driver.execute_script("return window.fourbarExplorer.svg();")
    assert svg.startswith("<?xml") and "<svg" in svg and "fbx-kennedy" in svg
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "explorer-drawing.svg").write_text(svg, encoding="utf-8")
    for palette in ("default", "slate"):
        driver.execute_script("document.body.setAttribute('data-md-color-scheme', arguments[0]);",
                              palette)
        driver.execute_script("arguments[0].scrollIntoView();", root)
        assert driver.save_screenshot(str(ARTIFACTS / f"explorer-page-{palette}.png"))
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", PHONE)
    try:
        _open_explorer(driver, base)
        sw, cw = driver.execute_script("return [document.documentElement.scrollWidth, "
                                       "document.documentElement.clientWidth];")
        assert sw <= cw
        assert driver.save_screenshot(str(ARTIFACTS / "explorer-page-phone.png"))
    finally:
        driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})


def test_explorer_by_keyboard_alone(built_site, server, driver):
    """Tab reaches the explorer's mode radio, its slider, a Kennedy-line legend button and a
    jump button; each shows a visible focus ring (the screenshot of the control's box changes
    when it takes focus); the arrow keys move the slider, a focused legend button highlights its
    line, Enter on a jump button moves to that pose."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    site = built_site.path
    root = _open_explorer(driver, _url(server, site, site / "explorer" / "index.html"))
    targets = {"radio": root.find_element(By.CSS_SELECTOR, "input[type=radio]:checked"),
               "slider": root.find_element(By.CSS_SELECTOR, ".fbx-slider"),
               "legend": root.find_element(By.CSS_SELECTOR, ".fbx-legend-item"),
               "jump": root.find_element(By.CSS_SELECTOR, ".fbx-jump")}
    boxes = {k: el.find_element(By.XPATH, "..") for k, el in targets.items()}
    shots_before = {}
    for k, box in boxes.items():
        driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", box)
        shots_before[k] = box.screenshot_as_png
    driver.execute_script("document.activeElement && document.activeElement.blur();"
                          "window.scrollTo(0, 0);")
    reached: list[str] = []
    shots_focused = {}
    for _ in range(400):
        ActionChains(driver).send_keys(Keys.TAB).perform()
        for k, el in targets.items():
            if k not in reached and driver.execute_script(
                    "return document.activeElement === arguments[0]", el):
                reached.append(k)
                driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", boxes[k])
                shots_focused[k] = boxes[k].screenshot_as_png
                if k == "legend":
                    assert root.find_elements(By.CSS_SELECTOR, ".fbx-kennedy.fbx-hl")
        if len(reached) == len(targets):
            break
    assert reached == ["radio", "slider", "legend", "jump"]
    for k in targets:
        assert shots_focused[k] != shots_before[k], f"no visible focus on the {k}"
    t = float(targets["jump"].get_attribute("data-theta1"))
    targets["jump"].send_keys(Keys.ENTER)
    assert float(root.get_attribute("data-state-theta1")) == t
    t0 = float(root.get_attribute("data-state-theta1"))
    targets["slider"].send_keys(Keys.ARROW_RIGHT)
    assert float(root.get_attribute("data-state-theta1")) != t0
