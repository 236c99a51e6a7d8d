"""The lectures' practice sets (issue 18): the generator, its family and, in a real headless
Chromium on the built site, every set's page.

The answers typed into the page are computed here by the package (`fourbar analyze` and
`fourbar extrema`, through `fourbar.content.practice.draw`), never read from the page's
JavaScript; the page must show the very variant Python draws for the same number, accept the
right answers, name each common mistake and refuse a wrong answer.
"""

from __future__ import annotations

import functools
import json
import math
import random
import shutil
import subprocess
import threading
from collections.abc import Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest
from site_fixtures import ROOT, BuiltSite, cold_site

from fourbar import Linkage
from fourbar.assign.pool import in_pool_family, pool_links
from fourbar.assign.variants import link_tables
from fourbar.content import practice
from fourbar.errors import FourbarError

SETS = practice.SETS
N_FRESH = 20
_draw = functools.lru_cache(maxsize=None)(practice.draw)


def draw(ps: practice.PracticeSet | str, variant: int) -> practice.Solved:
    """The package's solution of a variant (drawn once per test run)."""
    return _draw(ps if isinstance(ps, str) else ps.name, variant)
MANDATED = {"mode", "radians", "degrees", "inverted", "relative", "absolute", "sign"}
"""The common mistakes the issue names (degrees for radians both ways, relative vs absolute)."""


def fresh_variants(ps: practice.PracticeSet, n: int = N_FRESH) -> list[int]:
    """``n`` variant numbers as a student's "New problem" clicks would give (fixed here)."""
    rnd = random.Random(ps.salt)
    return [rnd.randint(1, practice.MAX_VARIANT) for _ in range(n)]


# -- the generator and the family (no browser) --------------------------------------------------


def test_the_generated_constants_are_current():
    assert practice.check(ROOT) is None


def test_a_stale_copy_is_refused(tmp_path):
    assert "missing" in practice.check(tmp_path)
    target = tmp_path / practice.TARGET
    target.parent.mkdir(parents=True)
    target.write_text(practice.generate().replace('"salt": 303', '"salt": 304'), "utf-8")
    assert "stale" in practice.check(tmp_path)
    assert practice.main(["--check", str(tmp_path)]) == 1
    practice.main([str(tmp_path)])
    assert practice.check(tmp_path) is None


NODE = shutil.which("node")
RUNNER = """
globalThis.window = globalThis;
globalThis.document = {readyState: "complete", querySelectorAll: () => []};
for (const f of process.argv.slice(1)) require(f);
const job = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const out = job.map(([name, v]) => {
  const c = window.FourbarPractice.draw(name, v);
  return c && {p: c.p, values: c.values, traps: c.traps};
});
process.stdout.write(JSON.stringify(out));
"""


@pytest.mark.skipif(NODE is None, reason="node is not installed")
def test_the_page_script_draws_and_solves_as_the_package():
    """The page's generator and answers (node running practice.js on the generated kernel)
    against the package's, 40 variants per set: the same givens, the same answers to 1e-8,
    the same mistakes recognised."""
    files = [ROOT / "docs/assets/explorer/fourbar-kernel.js", ROOT / practice.TARGET,
             ROOT / "docs/assets/practice/practice.js"]
    job = [(ps.name, v) for ps in SETS for v in range(1, 41)]
    proc = subprocess.run([NODE, "-e", RUNNER, *map(str, files)], input=json.dumps(job),
                          capture_output=True, text=True, check=True, timeout=600)
    for (name, v), page in zip(job, json.loads(proc.stdout), strict=True):
        ps, py = practice.BY_NAME[name], draw(name, v)
        assert page is not None and _same_params(page["p"], py.params), (name, v)
        for q in ps.questions:
            want, got = py.values[q.name], page["values"][q.name]
            if q.kind == "choice":
                assert got == want
            else:
                assert practice.distance(q, got, want) <= 1e-8 * max(1.0, abs(want)), (name, v)
            assert set(page["traps"][q.name]) == set(py.traps[q.name]), (name, v, q.name)
            for kind, t in py.traps[q.name].items():
                assert abs(page["traps"][q.name][kind] - t) <= 1e-7 * max(1.0, abs(t))


def test_the_practice_family_is_disjoint_from_every_keyed_and_pooled_variant():
    keyed = {a for t in link_tables().values() for a in t}
    assert keyed and all((2 * x) % 1 == 0 for a in keyed for x in a)  # multiples of 0.5
    assert not any(practice.in_practice_family(a) for a in keyed)
    for kind in practice.DRAWABLE:
        pooled = pool_links(kind)
        assert all((4 * x) % 1 == 0 for a in pooled for x in a)  # multiples of 0.25
        assert not any(practice.in_practice_family(a) for a in pooled)
    assert not practice.in_practice_family((5, 6, 8, 2))  # nor the running example
    for ps in SETS:
        for v in range(1, 9):
            links = tuple(draw(ps, v).params["links"])
            assert practice.in_practice_family(links)
            assert links not in keyed and not in_pool_family(links)


def test_integer_classes_are_the_package_s():
    rnd = random.Random(7)
    seen = set()
    for _ in range(3000):
        t = [rnd.randint(practice.LENGTH_MIN, practice.LENGTH_MAX) for _ in range(4)]
        kind = practice.grashof_tenths(t)
        if kind is not None:
            assert kind == Linkage(*(x / 10 for x in t)).grashof, t
            seen.add(kind)
    assert seen == set(practice.DRAWABLE)


def test_draws_are_deterministic_and_checked():
    a, b = practice.draw("velocity-ratios", 17), practice.draw("velocity-ratios", 17)
    assert a.params == b.params and a.values == b.values
    assert practice.draw("velocity-ratios", 18).params != a.params
    for bad in (0, -3, practice.MAX_VARIANT + 1, 2.5):
        with pytest.raises(FourbarError):
            practice.draw("velocity-ratios", bad)


def _rad(x: float) -> float:
    return math.radians(x)


def _ratio41(params: dict, theta1: float) -> float:
    return practice.analyze_json(params, theta1=theta1)["ratios"]["4/1"]


@pytest.mark.parametrize("ps", SETS, ids=lambda s: s.name)
def test_answers_hold_independent_checks(ps):
    """Each answer against a relation the package's code does not use to compute it."""
    for v in fresh_variants(ps, 8):
        s = draw(ps, v)
        p, an, val = s.params, s.an, s.values
        a1, a2, a3, a4 = p["links"]
        th = {int(k): x for k, x in an["theta"].items()}
        # loop closure of the pose every set is built on
        x = a1 * math.cos(_rad(th[1])) + a2 * math.cos(_rad(th[1] + th[2]))
        y = a1 * math.sin(_rad(th[1])) + a2 * math.sin(_rad(th[1] + th[2]))
        assert math.hypot(x - a4, y) == pytest.approx(a3, rel=1e-9)
        assert p["kind"] in ps.kinds and an["grashof"] == p["kind"]
        if ps.name == "io-equations":
            assert val["v4"] == pytest.approx(math.tan(_rad(th[4]) / 2), rel=1e-9)
        if ps.name in ("velocity-ratios", "instant-centres"):
            x13 = an["icv"]["P13"][0]
            assert val["r41"] == pytest.approx(x13 / (x13 - a4), rel=1e-7)
        if ps.name == "transmission":  # law of cosines on the diagonal P12P34
            d2 = [a1 * a1 + a4 * a4 - 2 * a1 * a4 * math.cos(_rad(t)) for t in (0.0, 180.0, th[1])]
            mus = [math.degrees(math.acos((a2 * a2 + a3 * a3 - d) / (2 * a2 * a3))) for d in d2]
            assert val["mumin"] == pytest.approx(min(mus[:2]), abs=1e-7)
            assert val["mu"] == pytest.approx(mus[2], abs=1e-7)
        if ps.name == "extreme-ratios":
            # a central difference of the ratio vanishes at the maximum
            r41 = functools.partial(_ratio41, p)
            h = 1e-3
            t = val["thmax"]
            assert r41(t) >= max(r41(t - 0.5), r41(t + 0.5))
            assert abs(r41(t + h) - r41(t - h)) / (2 * h) < 1e-4
        if ps.name == "jerk":  # θ⃛4 = θ̇1 dθ̈4/dθ1 at constant θ̇1 (finite difference)
            h = 1e-4
            up = practice.analyze_json(p, theta1=th[1] + math.degrees(h))["alpha"]["4"]
            down = practice.analyze_json(p, theta1=th[1] - math.degrees(h))["alpha"]["4"]
            assert val["jerk4"] == pytest.approx(p["omega1"] * (up - down) / (2 * h),
                                                 rel=1e-5, abs=1e-6)
        if ps.name == "coupler-point":
            u, w = p["coupler"]
            phi = _rad(th[1] + th[2])
            bx = a1 * math.cos(_rad(th[1]))
            assert val["cx"] == pytest.approx(bx + u * math.cos(phi) - w * math.sin(phi),
                                              abs=1e-9)


def test_one_exercises_section_per_lecture_holding_its_practice_set():
    assert len({ps.salt for ps in SETS}) == len(SETS)
    lectures = sorted((ROOT / "lectures").glob("0*.md"))
    assert [p.stem for p in lectures] == [ps.lecture for ps in SETS]  # lecture order
    for ps, path in zip(SETS, lectures, strict=True):
        text = path.read_text(encoding="utf-8")
        assert text.count("\n## Exercises\n") == 1
        tail = text[text.index("\n## Exercises\n"):]
        assert f"<!-- fourbar:practice {ps.name} -->" in tail
        assert "\n## " not in tail[1:]  # the last section: practice sits inside it
        assert "\n### Exercise:" not in text and " level=3 -->" not in tail


def test_every_set_recognises_the_issue_s_mistakes_somewhere():
    declared = {t for ps in SETS for q in ps.questions for t in q.traps}
    assert MANDATED <= declared
    for ps in SETS:
        assert any(q.traps for q in ps.questions)
        assert all(t in practice.HINTS for q in ps.questions for t in q.traps)


# -- the page in Chromium -----------------------------------------------------------------------


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - stdlib name
        pass


@pytest.fixture(scope="module")
def server(built_site: BuiltSite) -> Iterator[str]:
    httpd = ThreadingHTTPServer(("127.0.0.1", 0),
                                functools.partial(_Quiet, directory=str(built_site.path)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()


@pytest.fixture(scope="module")
def driver(tmp_path_factory: pytest.TempPathFactory):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    for exe in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        if not Path(exe).exists():
            pytest.fail(f"{exe} is missing (.ci/run installs Debian's chromium, chromium-driver)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--window-size=1280,1000",
                 f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    drv.set_page_load_timeout(30)
    try:
        yield drv
    finally:
        drv.quit()


class Page:
    """One practice set on its lecture's page, driven as a student would (keys and clicks)."""

    def __init__(self, driver, server: str, ps: practice.PracticeSet):
        from selenium.webdriver.support.ui import WebDriverWait

        self.d, self.ps = driver, ps
        driver.get(f"{server}lectures/{ps.lecture}/")
        # a student scrolls to the set: its first variant is drawn as it comes near the view
        WebDriverWait(driver, 20).until(lambda d: d.execute_script(
            "const e = document.getElementById(arguments[0]);"
            "if (e) e.scrollIntoView({block: 'center'});"
            "return e && !e.hidden && e.dataset.variant === '1';", f"practice-{ps.name}"))
        self.root = driver.find_element("id", f"practice-{ps.name}")

    def _el(self, css: str):
        return self.root.find_element("css selector", css)

    def load(self, variant: int) -> dict:
        """Type the variant number and press Enter; the parameters the page shows."""
        import json

        from selenium.webdriver.common.keys import Keys

        box = self._el(".fbp-variant")
        box.clear()
        box.send_keys(str(variant), Keys.ENTER)
        shown, text, params = self.d.execute_script(
            "const r = arguments[0], g = r.querySelector('.fbp-given');"
            "return [r.dataset.variant, g.textContent, g.dataset.params];", self.root)
        assert shown == str(variant) and text.startswith(f"Variant {variant}:")
        return json.loads(params)

    def answer(self, values: dict[str, object]) -> dict[str, tuple[str, str | None, str]]:
        """Fill the boxes named in ``values`` (others left empty), press "Check answers";
        per question (state, mistake, text) of its feedback."""
        from selenium.webdriver.support.ui import Select

        for q in self.ps.questions:
            el = self._el(f'[data-q="{q.name}"]')
            if q.kind == "choice":
                Select(el).select_by_value(str(values.get(q.name, "")))
            else:
                el.clear()
                if q.name in values:
                    el.send_keys(_typed(values[q.name]))
        self._el(".fbp-form button[type=submit]").click()
        rows = self.d.execute_script(
            "return [...arguments[0].querySelectorAll('[data-feedback]')].map(e =>"
            " [e.dataset.feedback, e.dataset.state || null, e.dataset.mistake || null,"
            " e.textContent]);", self.root)
        return {name: (state, mistake, text) for name, state, mistake, text in rows}


def _typed(x) -> str:
    return x if isinstance(x, str) else f"{x:.6g}" if abs(x) >= 1e-3 else f"{x:.6e}"


def _same_params(page: dict, py: dict) -> bool:
    if set(page) != set(py):
        return False
    return all(page[k] == py[k] if not isinstance(py[k], list) else
               all(abs(a - b) < 1e-12 for a, b in zip(page[k], py[k], strict=True))
               for k in py)


@pytest.mark.parametrize("ps", SETS, ids=lambda s: s.name)
def test_fresh_variants_answered_right_are_accepted(driver, server, ps):
    page = Page(driver, server, ps)
    for v in fresh_variants(ps):
        solved = draw(ps, v)
        shown = page.load(v)
        assert _same_params(shown, solved.params), (v, shown, solved.params)
        fb = page.answer(solved.values)
        assert all(state == "right" for state, _m, _t in fb.values()), (v, fb)
        status = page._el(".fbp-status").text
        assert status == f"{len(ps.questions)} of {len(ps.questions)} accepted."


def _wrong_value(q: practice.Question, s: practice.Solved):
    """A value far from the answer and from every recognised mistake."""
    want = s.values[q.name]
    if q.kind == "choice":
        return next(k for k in practice.DRAWABLE if k != want)
    for x in (want * 1.37 + 0.71, want * 0.5 - 1.3, want + 17.0, -want - 3.1):
        far = [abs(x - t) for t in (want, *s.traps[q.name].values())]
        if q.kind == "angle":
            far = [min(d % 360, 360 - d % 360) for d in far]
        if min(far) > 10 * q.tolerance(want) + 0.1:
            return x
    raise AssertionError(f"no wrong value for {q.name}")


def _variant_with(ps: practice.PracticeSet, q: practice.Question, kind: str) -> practice.Solved:
    for v in range(1, 200):
        s = draw(ps, v)
        if kind in s.traps[q.name]:
            return s
    raise AssertionError(f"{ps.name}/{q.name}: no variant below 200 has mistake {kind!r}")


@pytest.mark.parametrize("ps", SETS, ids=lambda s: s.name)
def test_each_common_mistake_gets_its_hint_and_a_wrong_answer_is_refused(driver, server, ps):
    page = Page(driver, server, ps)
    for q in ps.questions:
        for kind in q.traps:
            s = _variant_with(ps, q, kind)
            page.load(s.variant)
            state, mistake, text = page.answer({q.name: s.traps[q.name][kind]})[q.name]
            assert (state, mistake) == ("wrong", kind), (s.variant, q.name, kind, text)
            assert practice.HINTS[kind].split(":")[0].split("{")[0][:30] in text
        s = draw(ps, 1)
        page.load(1)
        state, mistake, text = page.answer({q.name: _wrong_value(q, s)})[q.name]
        expected = "choice" if q.kind == "choice" else "wrong"
        assert (state, mistake) == ("wrong", expected), (q.name, text)
        assert "Not accepted" in text or q.kind == "choice"


@pytest.mark.parametrize("ps", SETS, ids=lambda s: s.name)
def test_worked_solution_keyboard_and_console(driver, server, ps):
    from selenium.webdriver.common.keys import Keys

    page = Page(driver, server, ps)
    s = draw(ps, 1)
    driver.get_log("browser")  # drop what loading logged before the set started
    show = page._el(".fbp-show")
    solution = page._el(".fbp-solution")
    assert not solution.is_displayed()
    show.send_keys(Keys.ENTER)  # a button: Enter activates it from the keyboard
    assert show.get_attribute("aria-expanded") == "true" and solution.is_displayed()
    steps = solution.find_elements("css selector", "li")
    assert len(steps) >= 2
    # the worked solution ends with this variant's answers, the package's numbers to 4 places
    for q in ps.questions:
        want = s.values[q.name]
        if q.kind != "choice":
            assert f"{want:.4f}" in solution.text, (q.name, want)
    # keyboard: from the variant box Tab reaches the buttons, and focus is visible there
    page._el(".fbp-variant").send_keys(Keys.TAB)
    focused = driver.switch_to.active_element
    assert focused.text == "Show this variant"
    assert driver.execute_script("return getComputedStyle(arguments[0]).outlineStyle",
                                 focused) != "none"
    page._el(".fbp-new").send_keys(Keys.ENTER)  # a fresh variant, drawn in the page
    n = int(page.root.get_attribute("data-variant"))
    assert 1 <= n <= practice.MAX_VARIANT
    assert page._el(".fbp-given").text.startswith(f"Variant {n}:")
    assert page._el(".fbp-variant").get_attribute("value") == str(n)
    severe = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert severe == []
