"""The interactive explorer: its data against fourbar.analyze, and the page itself driven in a
real headless Chromium, whose displayed ratios must equal ``fourbar analyze`` to 4 decimals.
"""

from __future__ import annotations

import functools
import http.server
import json
import math
import re
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

from fourbar import Linkage, analyze
from fourbar.content import explorer
from fourbar.extrema import extrema

ROOT = Path(__file__).resolve().parents[1]
ASSETS = ROOT / "docs" / "assets" / "explorer"
ARTIFACTS = ROOT / "test-artifacts"
PAPER = Linkage(5, 6, 8, 2)


@pytest.fixture(scope="module")
def paper_data() -> dict:
    return explorer.data(PAPER)


def _pair(key: str) -> tuple[int, int]:
    i, j = key.split("/")
    return int(i), int(j)


def _value(v) -> float:
    return {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}.get(v, v)


@pytest.mark.parametrize("mode", ["minus", "plus"])
def test_samples_match_analyze(paper_data, mode):
    md = paper_data["modes"][mode]
    n = len(md["theta"])
    for k in (0, 7, n // 3, n // 2, n - 5):
        t1 = md["theta"][k][0]
        st = analyze(PAPER, t1, mode=mode)
        for i in (2, 3, 4):
            d = (md["theta"][k][i - 1] - st.theta[i] + 180.0) % 360.0 - 180.0
            assert abs(d) < 1e-5
        for key in paper_data["ratios"]:
            want, got = st.ratios[_pair(key)], _value(md["ratio"][key][k])
            if math.isfinite(want):
                assert abs(got - want) <= 1e-6 * max(1.0, abs(want))
            else:  # the same contract as analyze: +-inf where the denominator rate vanishes
                assert got == want or (math.isnan(got) and math.isnan(want))
        for name in ("P12", "P23", "P13", "P24"):
            got, want = md[name][k], st.icv[name]
            if want is None:
                assert got is None
            else:
                assert np.allclose(got, want, atol=1e-4)


def test_table_i_pose_and_collineation_axis(paper_data):
    md = paper_data["modes"]["minus"]
    k = next(k for k, t in enumerate(md["theta"]) if t[0] == 45.0)
    # Table I
    assert [round(x, 4) for x in md["theta"][k]] == [45.0, 308.0304, 207.5141, 20.5445]
    assert round(md["ratio"]["4/1"][k], 4) == 1.0657  # Eq. (30)
    l0, l1, l2 = md["axis"][k]
    for name in ("P13", "P24"):  # the axis passes through both secondary centres
        x, y = md[name][k]
        assert abs(l0 * x + l1 * y + l2) < 1e-3


def test_marks_are_the_extremes(paper_data):
    ex = extrema(PAPER)
    for mode, md in paper_data["modes"].items():
        em = next(m for m in ex["modes"] if m["mode"] == mode)
        kinds = sorted(mk["kind"] for mk in md["marks"])
        assert kinds == sorted([f"ratio-{e['kind']}" for e in em["ratio_extrema"]]
                               + ["unit-ratio"] * len(em["unit_ratio"]))
        for mk in md["marks"]:
            r = md["ratio"]["4/1"][mk["index"]]
            if mk["kind"] == "unit-ratio":  # the corollary: ratio 1, P13 at infinity
                assert abs(r - 1.0) < 1e-6
                p13 = md["P13"][mk["index"]]
                assert p13 is None or abs(p13[0]) > 1e4
    # Table III (mode minus), as printed
    md = paper_data["modes"]["minus"]
    got = {round(mk["theta1"], 4): round(md["ratio"]["4/1"][mk["index"]], 4)
           for mk in md["marks"] if mk["kind"] != "unit-ratio"}
    assert got == {-154.3136: 0.7014, -11.7026: 1.7411}
    assert sorted(round(mk["theta1"], 2) for mk in md["marks"] if mk["kind"] == "unit-ratio") == [
        -71.79, 54.9]


@pytest.mark.parametrize("lengths", [(4, 2, 5, 6), (3, 4, 5, 7), (2, 4, 5, 6)])
def test_rocker_inputs_cover_their_range(lengths):
    lk = Linkage(*lengths)
    d = explorer.data(lk, n=181)
    rom = lk.range_of_motion(1) or [(-180.0, 180.0)]
    assert d["full_turn"] == (lk.range_of_motion(1) is None)
    for md in d["modes"].values():
        assert len(md["segments"]) == len(rom)
        for (lo, hi), (a, b) in zip(rom, md["segments"], strict=True):
            assert md["theta"][a][0] == pytest.approx(lo, abs=1e-6)
            assert md["theta"][b][0] == pytest.approx(hi, abs=1e-6)
            t = [row[0] for row in md["theta"][a : b + 1]]
            assert t == sorted(t)


def test_json_is_deterministic_and_strict(paper_data):
    a = explorer.to_json(paper_data)
    b = explorer.to_json(explorer.data(PAPER))
    assert a == b
    assert "NaN" not in a and "Infinity" not in a
    assert json.loads(a)["format"] == "fourbar-explorer/1"
    assert len(a) < 400_000


def test_write_leaves_unchanged_file_alone(tmp_path):
    p = explorer.write(PAPER, tmp_path / "x" / "paper.json", n=61)
    stamp = p.stat().st_mtime_ns
    explorer.write(PAPER, p, n=61)
    assert p.stat().st_mtime_ns == stamp
    assert json.loads(p.read_text())["linkage"] == [5.0, 6.0, 8.0, 2.0]


def test_bad_n():
    from fourbar import FourbarError

    with pytest.raises(FourbarError):
        explorer.data(PAPER, n=1)


def test_assets_are_small_and_local():
    js = (ASSETS / "explorer.js").read_text()
    css = (ASSETS / "explorer.css").read_text()
    assert len(js) < 30_000 and len(css) < 10_000
    assert "fetch(src)" in js and "import " not in js
    # the only URL is the SVG namespace name (never fetched)
    import re

    assert set(re.findall(r"https?://[^\s\"')]+", js)) == {"http://www.w3.org/2000/svg"}
    assert "http" not in css and "@import" not in css


# -- the page, in a real browser -------------------------------------------------------------

PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>explorer test</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="explorer.css"></head>
<body style="max-width: 60rem; margin: 1rem auto; font-family: sans-serif">
<div class="fourbar-explorer" data-src="paper.json" data-theta1="45" data-mode="minus"></div>
<script src="explorer.js"></script>
</body></html>
"""


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    root = tmp_path_factory.mktemp("explorer-site")
    for name in ("explorer.js", "explorer.css"):
        shutil.copy(ASSETS / name, root / name)
    explorer.write(PAPER, root / "paper.json")
    (root / "index.html").write_text(PAGE)

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(root))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}", root
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    if not Path("/usr/bin/chromedriver").exists():
        pytest.skip("no /usr/bin/chromedriver")
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1200,900",
                 f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        opts.add_argument(flag)
    drv = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    yield drv
    drv.quit()


def _cli_ratios(capsys, t1: float, mode: str) -> dict[str, float]:
    """The twelve ratios as ``fourbar analyze ... --json`` prints them."""
    from fourbar.cli import main

    capsys.readouterr()
    assert main(["analyze", "5", "6", "8", "2", "--theta1", repr(t1), "--mode", mode,
                 "--json"]) == 0
    return json.loads(capsys.readouterr().out)["ratios"]


def _shown(text: str) -> float:
    return float(text.replace("\u2212", "-"))


@pytest.mark.browser
@pytest.mark.slow
def test_explorer_in_chromium_shows_fourbar_analyze(served, browser, capsys):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    base, root = served
    data = json.loads((root / "paper.json").read_text())
    browser.get(base + "/index.html")
    WebDriverWait(browser, 20).until(
        lambda d: d.execute_script(
            "return document.querySelector('.fourbar-explorer').dataset.fbxReady") == "yes")
    ARTIFACTS.mkdir(exist_ok=True)

    def state() -> tuple[str, int]:
        el = browser.find_element(By.CSS_SELECTOR, ".fourbar-explorer")
        return el.get_attribute("data-state-mode"), int(el.get_attribute("data-state-index"))

    # the page opens at data-theta1 = 45 (Table I)
    mode, k = state()
    assert mode == "minus" and data["modes"]["minus"]["theta"][k][0] == 45.0

    checks = [("minus", 45.0), ("minus", -154.313561), ("plus", 120.5)]
    for n, (mode, want_t1) in enumerate(checks):
        browser.find_element(By.CSS_SELECTOR, f"input[type=radio][value={mode}]").click()
        md = data["modes"][mode]
        k = min(range(len(md["theta"])), key=lambda i: abs(md["theta"][i][0] - want_t1))
        t1 = md["theta"][k][0]
        browser.execute_script(
            "var s = document.querySelector('.fbx-slider'); s.value = arguments[0];"
            "s.dispatchEvent(new Event('input', {bubbles: true}));", k)
        assert state() == (mode, k)
        shown_t1 = browser.find_element(By.CSS_SELECTOR, ".fbx-theta1").text
        assert _shown_angle(shown_t1) == f"{t1 % 360:.4f}", (t1, shown_t1)  # in [0, 360)
        cli = _cli_ratios(capsys, t1, mode)
        for key in data["ratios"]:
            text = browser.find_element(By.CSS_SELECTOR, f'td.fbx-ratio[data-ratio="{key}"]').text
            assert _shown(text) == round(cli[key], 4), (mode, t1, key, text, cli[key])
        browser.save_screenshot(str(ARTIFACTS / f"explorer-{n + 1}-{mode}-{t1:g}.png"))

    # keyboard: one arrow press moves one sample
    slider = browser.find_element(By.CSS_SELECTOR, ".fbx-slider")
    _, k = state()
    slider.send_keys(Keys.ARROW_RIGHT)
    assert state()[1] == k + 1

    # play, then pause: while playing theta1 keeps its format and stays in [0, 360); paused,
    # the view lands back on a sample and shows its exact numbers
    browser.find_element(By.CSS_SELECTOR, ".fbx-play").click()
    playing = []
    for _ in range(8):
        browser.execute_script("return new Promise(r => setTimeout(r, 60))")
        playing.append(browser.find_element(By.CSS_SELECTOR, ".fbx-theta1").text)
    browser.find_element(By.CSS_SELECTOR, ".fbx-play").click()
    assert len(set(playing)) > 1, playing  # it did move
    assert all(0.0 <= float(_shown_angle(t)) < 360.0 for t in playing), playing
    assert _shown_angle(browser.find_element(By.CSS_SELECTOR, ".fbx-theta1").text)
    mode, k = state()
    md = data["modes"][mode]
    text = browser.find_element(By.CSS_SELECTOR, 'td.fbx-ratio[data-ratio="4/1"]').text
    assert _shown(text) == round(md["ratio"]["4/1"][k], 4)

    # nothing was requested from any host but the local server; no console errors
    urls = browser.execute_script(
        "return performance.getEntriesByType('resource').map(e => e.name)")
    assert urls and all(u.startswith(base + "/") for u in urls), urls
    logs = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not logs, logs


def _shown_angle(text: str) -> str:
    """The number of an explorer's "θ₁ = 205.6864°" read-out; it must have 4 decimals."""
    m = re.fullmatch(r"\u03b8\u2081 = ([0-9]{1,3}\.[0-9]{4})\u00b0", text.strip())
    assert m, text
    return m[1]


@pytest.mark.browser
@pytest.mark.slow
def test_reduced_motion_never_autoplays(served, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    base, root = served
    (root / "auto.html").write_text(PAGE.replace("data-mode=", "data-autoplay data-mode="))
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {
        "features": [{"name": "prefers-reduced-motion", "value": "reduce"}]})
    try:
        browser.get(base + "/auto.html")
        WebDriverWait(browser, 20).until(
            lambda d: d.execute_script(
                "return document.querySelector('.fourbar-explorer').dataset.fbxReady") == "yes")
        assert browser.find_element(By.CSS_SELECTOR, ".fbx-play").get_attribute(
            "aria-pressed") == "false"
    finally:
        browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": []})
    browser.get(base + "/auto.html")
    WebDriverWait(browser, 20).until(
        lambda d: d.execute_script(
            "return document.querySelector('.fourbar-explorer').dataset.fbxReady") == "yes")
    assert browser.find_element(By.CSS_SELECTOR, ".fbx-play").get_attribute(
        "aria-pressed") == "true"
    browser.save_screenshot(str(ARTIFACTS / "explorer-autoplay.png"))
