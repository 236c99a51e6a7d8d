"""The interactive explorer: its data against fourbar.analyze, and the page itself driven in a
real headless Chromium, whose displayed ratios must equal ``fourbar analyze`` to 4 decimals.
"""

from __future__ import annotations

import json
import math
import re
import shutil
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
    kernel = (ASSETS / "fourbar-kernel.js").read_text()
    assert len(js) < 52_000 and len(css) < 16_000 and len(kernel) < 40_000
    for text in (js, kernel):  # nothing fetched: it works offline and from file://
        assert "fetch(" not in text and "XMLHttpRequest" not in text and "import " not in text
    # the only URL is the SVG namespace name (never fetched)
    assert set(re.findall(r"https?://[^\s\"')]+", js)) == {"http://www.w3.org/2000/svg"}
    assert not re.findall(r"https?://", kernel)
    assert "http" not in css and "@import" not in css


# -- the page from file://, in a real browser ------------------------------------------------

PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>explorer test</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="explorer.css"></head>
<body style="max-width: 60rem; margin: 1rem auto; font-family: sans-serif">
<p class="fbx-page-marker" hidden></p>
<div class="fourbar-explorer" data-a="A" data-theta1="T" data-mode="minus"></div>
<script src="fourbar-kernel.js"></script>
<script src="explorer.js"></script>
</body></html>
"""


@pytest.fixture(scope="module")
def page_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("explorer-file")
    for name in ("explorer.js", "explorer.css", "fourbar-kernel.js"):
        shutil.copy(ASSETS / name, root / name)
    (root / "paper.html").write_text(PAGE.replace("A", "5,6,8,2").replace("T", "45"))
    (root / "rocker.html").write_text(PAGE.replace("A", "7,13,8,16").replace("T", "120"))
    return root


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
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    yield drv
    drv.quit()


def _open(browser, url: str):
    from selenium.webdriver.support.ui import WebDriverWait

    browser.get(url)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script(
        "const e = document.querySelector('.fourbar-explorer');"
        "e.scrollIntoView({block: 'center'});"  # one in a lecture is drawn as it nears the view
        "return e.dataset.fbxReady") == "yes")


#: Drag the input joint P12 along a circle of angles (degrees), one pointer event per frame;
#: returns per step the explorer's theta1, mode and the coupler joint P23.
DRAG_JS = """
const [angles] = arguments;
const view = document.querySelector('.fbx-view');
const X = window.fourbarExplorer;
const handle = () => view.querySelector('.fbx-handle');
const at = (deg) => {  // the screen point at the given angle, at the crank's radius
  const h = handle().getBoundingClientRect(), r = view.getBoundingClientRect();
  const st = X.state(), p = st.icv.P12, a1 = st.linkage[0];
  const k = h.width / 14;  // not needed: use the drawing's own transform below
  return null;
};
const svgPoint = (x, y) => {
  const m = view.getScreenCTM(); const pt = view.createSVGPoint(); pt.x = x; pt.y = y;
  const q = pt.matrixTransform(m); return [q.x, q.y];
};
const ev = (type, xy) => view.dispatchEvent(new PointerEvent(type, {bubbles: true,
  clientX: xy[0], clientY: xy[1], pointerId: 1, isPrimary: true}));
const out = [];
const h = handle();
const c0 = [Number(h.getAttribute('cx')), Number(h.getAttribute('cy'))];
h.dispatchEvent(new PointerEvent('pointerdown', {bubbles: true, clientX: svgPoint(...c0)[0],
  clientY: svgPoint(...c0)[1], pointerId: 1, isPrimary: true}));
// the pivot P14 on the screen: the ground line's first end
const g = view.querySelector('.fbx-ground');
const o = [Number(g.getAttribute('x1')), Number(g.getAttribute('y1'))];
const rad = Math.hypot(c0[0] - o[0], c0[1] - o[1]);
for (const d of angles) {
  const t = d * Math.PI / 180;
  ev('pointermove', svgPoint(o[0] + rad * Math.cos(t), o[1] - rad * Math.sin(t)));
  const st = X.state();
  out.push({theta1: st.theta['1'], mode: st.mode, P23: st.icv.P23});
}
ev('pointerup', svgPoint(...c0));
return out;
"""


@pytest.mark.browser
@pytest.mark.slow
def test_explorer_from_a_file_url(page_dir, browser):
    """From file:// (no server, nothing fetched): the paper's pose is analyze's; dragging the
    input joint turns theta1; dragging a rocker's input past its dead centre passes to the other
    mode as the motion does, with the coupler joint moving continuously (no branch jump)."""
    _open(browser, (page_dir / "paper.html").as_uri())
    st = browser.execute_script("return window.fourbarExplorer.state();")
    want = analyze(PAPER, 45.0)
    assert st["theta"]["4"] == pytest.approx(want.theta[4], rel=1e-12)
    assert st["ratios"]["4/1"] == pytest.approx(want.ratios[4, 1], rel=1e-12)
    steps = browser.execute_script(DRAG_JS, [45 + 2 * k for k in range(30)])
    assert [round(s["theta1"], 6) for s in steps] == pytest.approx(
        [45 + 2 * k for k in range(30)], abs=1e-3)  # to the pixel: the events carry screen points
    # a rocker (triple-rocker, theta1 in [-127.38, 127.38]): drag up to the end and back
    lk = Linkage(7, 13, 8, 16)
    hi = lk.range_of_motion(1)[0][1]
    _open(browser, (page_dir / "rocker.html").as_uri())
    path = [120 + k for k in range(12)] + [131 - k for k in range(20)]
    steps = browser.execute_script(DRAG_JS, path)
    modes = [s["mode"] for s in steps]
    assert modes[0] == "minus" and modes[-1] == "plus"  # passed through the dead centre
    assert max(s["theta1"] if s["theta1"] <= 180 else s["theta1"] - 360 for s in steps) == (
        pytest.approx(hi, abs=1e-9))
    jumps = [math.dist(p["P23"], q["P23"]) for p, q in zip(steps, steps[1:], strict=False)]
    assert max(jumps) < 0.2 * lk.scale / 4, jumps  # continuous: no jump to the other branch
    for s in steps:  # every step is analyze's pose in the mode shown
        t = analyze(lk, s["theta1"], mode=s["mode"])
        assert math.dist(s["P23"], t.icv["P23"]) < 1e-9 * lk.scale
    logs = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not logs, logs


@pytest.mark.browser
@pytest.mark.slow
def test_reduced_motion_and_nothing_animates(page_dir, browser):
    """The explorer never animates (no play button, no transitions) under any motion setting."""
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {
        "features": [{"name": "prefers-reduced-motion", "value": "reduce"}]})
    try:
        _open(browser, (page_dir / "paper.html").as_uri())
        moving = browser.execute_script(
            "return [...document.querySelectorAll('.fourbar-explorer *')].filter(e => {"
            "const s = getComputedStyle(e); return parseFloat(s.transitionDuration) > 0 ||"
            " s.animationName !== 'none';}).length;")
        assert moving == 0
        assert not browser.find_elements("css selector", ".fbx-play")
    finally:
        browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": []})


def _curve_json(a, uv, capsys=None) -> dict:
    """``fourbar curve A1..A4 --coupler U V --json``, run through the command line."""
    import contextlib
    import io

    from fourbar.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["curve", *(f"{x:g}" for x in a), "--coupler", f"{uv[0]:g}", f"{uv[1]:g}",
                     "--json"]) == 0
    return json.loads(buf.getvalue())


def _residual(terms: list[dict], x: float, y: float) -> float:
    """|F(x, y)| over the sum of its terms' sizes (F from the JSON's exact coefficients)."""
    from fractions import Fraction

    vals = [Fraction(t["coefficient"]) * Fraction(x) ** t["x"] * Fraction(y) ** t["y"]
            for t in terms]
    return float(abs(sum(vals)) / sum(abs(v) for v in vals))


@pytest.mark.browser
@pytest.mark.slow
def test_explorer_coupler_point_and_its_curve(page_dir, browser):
    """A coupler point set through the contract: its position, velocity and acceleration are
    `fourbar analyze --coupler`'s, the readout table shows them, and every drawn point of its
    curve (read through the contract) lies on `fourbar curve --json`'s F = 0 to 1e-9 relative;
    the inputs work by keyboard and the point is kept in the URL."""
    from fourbar.kinematics.extras import pose_extras

    _open(browser, (page_dir / "paper.html").as_uri())
    cases = [((5, 6, 8, 2), (3.0, 1.0), 45.0), ((7, 13, 8, 16), (5.0, 4.0), 100.0),
             ((6, 2, 5, 4), (1.0, -1.0), 40.0), ((2, 4, 5, 6), (2.0, 0.0), 0.0)]
    for a, uv, t1 in cases:
        st = browser.execute_script(
            "return window.fourbarExplorer.set({a: arguments[0], theta1: arguments[1], "
            "mode: 'minus', omega1: 10, alpha1: 3, coupler: arguments[2]});", list(a), t1,
            list(uv))
        ex = pose_extras(Linkage(*a), t1, 1, "minus", 10.0, 3.0, 0.0, uv).coupler
        for key, want in (("xy", ex.xy), ("v", ex.v), ("a", ex.a)):
            size = math.hypot(*want) + (sum(a) if key == "xy" else 0.0)
            assert math.dist(st["coupler"][key], want) <= 1e-9 * size, (a, key)
        cells = browser.execute_script(
            "return [...document.querySelectorAll('.fbx-coupler-table td')]"
            ".map(td => td.textContent);")
        want_cells = []
        for w in (ex.xy, ex.v, ex.a):
            want_cells += [f"{w[0]:.4f}", f"{w[1]:.4f}", f"{math.hypot(*w):.4f}"]
        assert [c.replace("\u2212", "-") for c in cells] == [
            c if c != "-0.0000" else "0.0000" for c in want_cells]
        curve = browser.execute_script("return window.fourbarExplorer.couplerCurve();")
        terms = _curve_json(a, uv)["terms"]
        lk = Linkage(*a)
        rom = lk.range_of_motion(1)
        assert len(curve["branches"]) == 2 * (1 if rom is None else len(rom))
        pts = [p for b in curve["branches"] for p in b["points"]]
        assert len(pts) > 1000
        worst = max(_residual(terms, x, y) for x, y in pts[::3])
        assert worst <= 1e-9, (a, uv, worst)
        # the drawn path: one subpath per branch
        d = browser.execute_script(
            "return [...document.querySelectorAll('.fbx-view .fbx-coupler-curve')]"
            ".map(p => p.getAttribute('d')).join(' ');")
        assert d.count("M") == len(curve["branches"])
        assert browser.find_elements("css selector", ".fbx-view .fbx-coupler-point")
    # the vectors on request, and the coupler inputs by keyboard
    browser.execute_script("window.fourbarExplorer.set({a: [5, 6, 8, 2], theta1: 45, "
                           "coupler: [3, 1], showV: true, showA: true});")
    assert browser.find_elements("css selector", ".fbx-view line.fbx-vel")
    assert browser.find_elements("css selector", ".fbx-view line.fbx-acc")
    from selenium.webdriver.common.keys import Keys

    box = browser.find_element("css selector", ".fbx-cp-u")
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys("2.5", Keys.TAB)
    st = browser.execute_script("return window.fourbarExplorer.state();")
    assert st["coupler"]["uv"] == [2.5, 1.0]
    assert browser.execute_script("return document.activeElement.className") == "fbx-cp-v"
    browser.execute_script("window.fourbarExplorer.set({coupler: [2.5, 1]});")
    assert "coupler=2.5,1" in browser.current_url
    assert "--coupler 2.5 1" in browser.execute_script("return window.fourbarExplorer.command();")
    browser.execute_script("window.fourbarExplorer.set({coupler: null});")
    assert "coupler" not in browser.execute_script("return window.fourbarExplorer.state();")
    assert browser.execute_script("return window.fourbarExplorer.couplerCurve();") is None
    assert not browser.find_elements("css selector", ".fbx-view .fbx-coupler-curve")
    logs = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not logs, logs
