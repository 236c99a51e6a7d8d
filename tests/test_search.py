"""Search, read from the built index and typed into the real search box in Chromium.

The index (``search/search_index.json``, rewritten by ``scripts/site/search_text.py``) holds
no TeX and none of KaTeX's glyph text, no folded answer, and one entry per numbered equation
at its anchor. In the browser, "Eq. (22)", "eq 22" and "(22)" lead first to Eq. (22)'s anchor,
"k_1" and "k1" to the first equation of the book that uses k_1, and no preview shows a
backslash.
"""

from __future__ import annotations

import html
import json
import re
import tempfile
from pathlib import Path

import pytest
import reader_view as rv
from site_fixtures import BuiltSite, cold_site, lecture_pages

#: TeX that a reader should never see: a command, or math delimiters.
TEX = re.compile(r"\\(?:[A-Za-z]+|[()\[\]])")
CODE = re.compile(r"<(pre|code)>.*?</\1>", re.DOTALL)
ANSWER = re.compile(
    r"<details[^>]*>\s*<summary>\s*(?:Answer|Answers|Worked solution)\s*</summary>(.*?)"
    r"</details>", re.DOTALL)
KATEX = re.compile(r'<span class="katex">.*?</annotation></semantics></math></span>'
                   r'<span class="katex-html" aria-hidden="true">', re.DOTALL)


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def index(built_site: BuiltSite) -> list[dict]:
    data = json.loads((built_site.path / "search" / "search_index.json").read_text("utf-8"))
    return data["docs"]


def _prose(fragment: str) -> str:
    """A built page's HTML fragment as plain text, every formula dropped (math aside)."""
    fragment = re.sub(r'<span class="katex">.*?</span></span></span>\s*</span>', " ", fragment,
                      flags=re.DOTALL)
    fragment = re.sub(r'<span class="arithmatex">.*?</span>', " ", fragment, flags=re.DOTALL)
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())


def test_no_tex_and_no_katex_glyph_text_in_the_index(index):
    assert len(index) > 300
    for entry in index:
        for key in ("title", "text"):
            outside_code = CODE.sub("", entry[key])
            assert not TEX.search(outside_code), (entry["location"], key,
                                                  TEX.search(outside_code)[0])
            # KaTeX's HTML draws \dot as a spacing dot (U+02D9) and fills its vertical lists
            # with zero-width spaces; its class names would show markup: none here
            assert not re.search("[\u02d9\u200b]|katex-|<math", entry[key]), entry["location"]
    # the math is there as readable text: the loop closure's theta_1 as "θ₁"
    assert any("θ₁" in e["text"] for e in index)


def test_no_folded_answer_in_the_index(index, built_site: BuiltSite):
    """The text of every folded answer of the lectures (the plain prose of it, formulas aside)
    is in no index entry."""
    text = " ".join(" ".join(html.unescape(re.sub(r"<[^>]+>", " ", e["text"])).split())
                    for e in index)
    checked = 0
    for page in lecture_pages(built_site.path):
        for body in ANSWER.findall(page.read_text(encoding="utf-8")):
            runs = [r.strip(" .,;:") for r in re.split(r"\s{2,}|[.;:]\s", _prose(body))]
            runs = [r for r in runs if len(r) >= 24]
            if runs:  # an indexed answer would have all of its prose in the index
                checked += 1
                assert not all(run in text for run in runs), (page, runs)
    assert checked >= 20


def test_every_numbered_equation_has_an_entry_at_its_anchor(index, built_site: BuiltSite):
    by_location = {e["location"]: e for e in index}
    for page in lecture_pages(built_site.path):
        html_text = page.read_text(encoding="utf-8")
        url = page.parent.relative_to(built_site.path).as_posix() + "/"
        for n in re.findall(r'<div class="arithmatex fb-eq" id="eq-(\d+)">', html_text):
            entries = [e for loc, e in by_location.items() if loc.endswith(f"#eq-{n}")]
            assert entries, n
            assert any(e["title"].startswith(f"Eq. ({n})") for e in entries), n
            # the entry is at one of the equation's anchors in the lectures
            assert any(loc.endswith(f"/#eq-{n}") and loc.startswith("lectures/")
                       for loc in by_location if by_location[loc] in entries), (n, url)


def _first_use(built_site: BuiltSite, symbol: re.Pattern[str]) -> str:
    """The anchor of the first numbered display of the lectures (in chapter order, the
    overview last) whose TeX (KaTeX's annotation in the built page) uses ``symbol``."""
    pages = sorted(lecture_pages(built_site.path),
                   key=lambda p: (p.parent.name == "lectures", p.parent.name))
    for page in pages:
        text = page.read_text(encoding="utf-8")
        for m in re.finditer(r'<div class="arithmatex fb-eq" id="(eq-\d+)">(.*?)</annotation>',
                             text, re.DOTALL):
            if symbol.search(html.unescape(m[2])):
                url = page.parent.relative_to(built_site.path).as_posix()
                return f"{url}/#{m[1]}"
    raise AssertionError("no equation uses the symbol")


@pytest.fixture(scope="module")
def searched(built_site: BuiltSite) -> dict[str, list[dict]]:
    """What the search box shows for each query: each result's link and preview text."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    queries = ("Eq. (22)", "eq 22", "(22)", "k_1", "k1", "Freudenstein")
    out: dict[str, list[dict]] = {}
    with tempfile.TemporaryDirectory() as prof, rv.serve(built_site.path) as base:
        drv = rv.chromium(Path(prof))
        try:
            drv.get(base)
            box = drv.find_element(By.CSS_SELECTOR, "input[data-md-component='search-query']")
            # the worker has loaded the index when a query gets results
            for q in queries:
                drv.execute_script("arguments[0].focus(); arguments[0].value = '';", box)
                box.send_keys(q)
                WebDriverWait(drv, 30).until(lambda d: d.execute_script(
                    "const m = document.querySelector('.md-search-result__meta');"
                    "return m && /\\d/.test(m.textContent) && "
                    "document.querySelector('.md-search-result__link');"))
                out[q] = drv.execute_script("""
                  return [...document.querySelectorAll('.md-search-result__link')].map(a => ({
                    href: new URL(a.href).pathname + new URL(a.href).hash,
                    text: a.innerText}));""")
        finally:
            drv.quit()
    return {q: [{**r, "href": r["href"].lstrip("/")} for r in v] for q, v in out.items()}


def _top(results: list[dict]) -> str:
    """The best hit: Material groups results by page (the page's link first, then its best
    sections), so the first link to an anchor of the first group."""
    return next(r["href"] for r in results if "#" in r["href"])


@pytest.mark.slow
@pytest.mark.browser
@pytest.mark.parametrize("query", ["Eq. (22)", "eq 22", "(22)"])
def test_search_finds_an_equation_by_number(searched, query):
    assert searched[query][0]["href"] == "lectures/04-instant-centres/"
    assert _top(searched[query]) == "lectures/04-instant-centres/#eq-22"


@pytest.mark.slow
@pytest.mark.browser
@pytest.mark.parametrize("query", ["k_1", "k1"])
def test_search_finds_an_equation_by_symbol(searched, built_site, query):
    want = _first_use(built_site, re.compile(r"k_\{?1\}?(?![0-9])"))
    assert _top(searched[query]) == want, [r["href"] for r in searched[query][:5]]


@pytest.mark.slow
@pytest.mark.browser
def test_no_backslash_in_any_preview(searched):
    for q, results in searched.items():
        assert results, q
        for r in results:
            assert "\\" not in r["text"], (q, r["href"], r["text"][:200])
