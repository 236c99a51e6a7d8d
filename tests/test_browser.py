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

import functools
import gzip
import json
import math
import re
import threading
from collections.abc import Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urlsplit

import pytest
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


class _QuietHandler(SimpleHTTPRequestHandler):
    """A static server that, like GitHub Pages and most hosts, gzips text when asked to, so
    that the transfer sizes the browser reports are what a reader downloads."""

    COMPRESS = {".html", ".css", ".js", ".json", ".svg", ".xml", ".txt"}

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - stdlib name
        pass

    def do_GET(self) -> None:  # noqa: N802 - stdlib name
        url_path = self.path.split("?", 1)[0].split("#", 1)[0]
        path = Path(self.translate_path(self.path))
        if path.is_dir():
            if not url_path.endswith("/"):
                return super().do_GET()  # the redirect to the directory's URL
            path = path / "index.html"
        if ("gzip" not in self.headers.get("Accept-Encoding", "") or not path.is_file()
                or path.suffix not in self.COMPRESS):
            return super().do_GET()
        body = gzip.compress(path.read_bytes(), 6, mtime=0)
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(str(path)))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)


@pytest.fixture(scope="module")
def server(built_site: BuiltSite) -> Iterator[str]:
    handler = functools.partial(_QuietHandler, directory=str(built_site.path))
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()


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
    drv.set_page_load_timeout(30)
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


def test_explorer_in_a_lecture_shows_fourbar_analyze(built_site, server, driver):
    """Slider and keyboard on a real lecture page; the six ratios equal analyze's (4 decimals)."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    from fourbar import Linkage, analyze

    site = built_site.path
    page = _explorer_page(site)
    driver.get_log("browser")
    driver.get(_url(server, site, page))
    WebDriverWait(driver, 20).until(lambda d: d.execute_script(
        "return document.querySelector('.fourbar-explorer').dataset.fbxReady") == "yes")
    root = driver.find_element(By.CSS_SELECTOR, ".fourbar-explorer")
    data = json.loads((page.parent / root.get_attribute("data-src")).read_text(encoding="utf-8"))
    lk = Linkage(*data["linkage"])

    def state() -> tuple[str, int]:
        return root.get_attribute("data-state-mode"), int(root.get_attribute("data-state-index"))

    def check(mode: str, k: int) -> None:
        assert state() == (mode, k)
        t1 = data["modes"][mode]["theta"][k][0]
        st = analyze(lk, t1, mode=mode)
        for key in data["ratios"]:
            i, j = (int(x) for x in key.split("/"))
            text = root.find_element(By.CSS_SELECTOR, f'td.fbx-ratio[data-ratio="{key}"]').text
            want, got = st.ratios[i, j], _shown(text)
            if math.isfinite(want):
                assert abs(got - want) <= 0.5e-4 + 1e-9, (mode, t1, key, text, want)
            else:
                assert got == want, (mode, t1, key, text, want)

    # it opens where the directive says (data-theta1, data-mode)
    mode, k = state()
    assert mode == root.get_attribute("data-mode")
    if root.get_attribute("data-theta1") is not None:  # the sample nearest the directive's angle
        t0, th = float(root.get_attribute("data-theta1")), data["modes"][mode]["theta"]
        assert k == min(range(len(th)), key=lambda n: abs(th[n][0] - t0))
    check(mode, k)
    slider = root.find_element(By.CSS_SELECTOR, ".fbx-slider")
    for mode, want_t1 in (("minus", 45.0), ("minus", 200.0), ("plus", 120.0), ("plus", -30.0)):
        root.find_element(By.CSS_SELECTOR, f"input[type=radio][value={mode}]").click()
        md = data["modes"][mode]
        k = min(range(len(md["theta"])), key=lambda n: abs(md["theta"][n][0] - want_t1))
        driver.execute_script(
            "arguments[0].value = arguments[1];"
            "arguments[0].dispatchEvent(new Event('input', {bubbles: true}));", slider, k)
        check(mode, k)
    slider.send_keys(Keys.ARROW_RIGHT)  # the keyboard moves one sample
    check(mode, k + 1)
    ARTIFACTS.mkdir(exist_ok=True)
    assert driver.save_screenshot(str(ARTIFACTS / "lecture-explorer.png"))
    errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []


def test_explorer_by_keyboard_alone(built_site, server, driver):
    """Tab reaches the explorer's mode radios, its slider and its Kennedy-line rows; each shows a
    visible focus ring (the screenshot of the control's box changes when it takes focus), the
    arrow keys move the slider and a focused row highlights its line."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    site = built_site.path
    driver.get(_url(server, site, _explorer_page(site)))
    WebDriverWait(driver, 20).until(lambda d: d.execute_script(
        "return document.querySelector('.fourbar-explorer').dataset.fbxReady") == "yes")
    root = driver.find_element(By.CSS_SELECTOR, ".fourbar-explorer")
    targets = {"radio": root.find_element(By.CSS_SELECTOR, "input[type=radio]:checked"),
               "slider": root.find_element(By.CSS_SELECTOR, ".fbx-slider"),
               "row": root.find_element(By.CSS_SELECTOR, "tr.fbx-has-line")}
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", root)
    # a focus ring is drawn around (outside) the control: photograph the box that holds it
    boxes = {k: el.find_element(By.XPATH, "..") for k, el in targets.items()}
    shots_before = {k: box.screenshot_as_png for k, box in boxes.items()}
    # walk with Tab from the page's top; record which controls get focus, in order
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
                driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", root)
                shots_focused[k] = boxes[k].screenshot_as_png
                if k == "row":
                    assert root.find_elements(By.CSS_SELECTOR, ".fbx-kennedy.fbx-hl")
        if len(reached) == len(targets):
            break
    assert reached == ["radio", "slider", "row"]
    for k in targets:  # the focus ring changes what the control looks like
        assert shots_focused[k] != shots_before[k], f"no visible focus on the {k}"
    k0 = int(root.get_attribute("data-state-index"))
    targets["slider"].send_keys(Keys.ARROW_RIGHT)
    assert int(root.get_attribute("data-state-index")) == k0 + 1
