"""What a reader sees: measured in a real Chromium, page by page, at a given window width.

Used by ``tests/test_layout.py`` and runnable on any built site for a report::

    .venv/bin/python tests/reader_view.py site            # every page at 1280, 768, 390 px

Counted per page (``MEASURE_JS``):

- ``overprinted``: equation tags ``(N)`` whose glyph rectangles intersect a glyph rectangle of
  their formula (text-node rectangles from ``Range.getClientRects``, so blank space does not
  count, only ink-bearing characters).
- ``hidden_overflow``: display equations, tables and code blocks whose content is wider than
  their box and that are *not* deliberately scrollable: a scrollable box must be focusable
  (``tabindex="0"``), be a named region (``role="region"`` + ``aria-label``) and draw a visible
  cue (a gradient background: the scroll shadow). Content clipped by ``overflow: hidden`` counts.
- ``hidden_columns``: table columns whose header or first-row cell lies (partly) outside the
  visible part of the table's scrolling box at load time; a stacked table has none.
- ``scroll_columns``: the same columns when their box is deliberately scrollable (allowed on
  narrow screens only).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

_SITE_LAYER = str(Path(__file__).resolve().parents[1] / "scripts" / "site")
if _SITE_LAYER not in sys.path:
    sys.path.append(_SITE_LAYER)  # appended: a mutated copy put first (mutation run) stays first

import serve_static  # noqa: E402

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
WIDTHS = (1280, 768, 390)

MEASURE_JS = r"""
const root = document.querySelector('article') || document.body;
const textRects = (el) => {
  const out = [];
  const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (!n.data.trim()) continue;
    const r = document.createRange(); r.selectNodeContents(n);
    for (const q of r.getClientRects()) if (q.width > 0.5 && q.height > 0.5) out.push(q);
  }
  return out;
};
const meets = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5 &&
                        Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;
const deliberate = (box) => box.getAttribute('tabindex') === '0' &&
  box.getAttribute('role') === 'region' && !!(box.getAttribute('aria-label') || '').trim() &&
  /gradient/.test(getComputedStyle(box).backgroundImage);
const scroller = (el) => {  // the nearest ancestor (or el) that clips el horizontally
  for (let e = el; e && e !== document.body; e = e.parentElement) {
    const ox = getComputedStyle(e).overflowX;
    if (ox !== 'visible') return e;
  }
  return null;
};
const name = (el) => {
  const eq = el.closest('[id^="eq-"]');
  const t = el.closest('.fb-table, table');
  return eq ? '#' + eq.id : (t && t.closest('[id]') ? '#' + t.closest('[id]').id :
         (el.textContent || '').trim().slice(0, 50));
};
const res = {overprinted: [], hidden_overflow: [], hidden_columns: [], scroll_columns: [],
             crushed: [], scrollable: 0, tags: 0, displays: 0, tables: 0};
// 1. tags over formulas
for (const tag of root.querySelectorAll('.katex-display .tag')) {
  res.tags++;
  const html = tag.closest('.katex-html');
  const glyphs = [...html.children].filter(c => c !== tag).flatMap(textRects);
  const tr = textRects(tag);
  if (tr.some(a => glyphs.some(b => meets(a, b))))
    res.overprinted.push(tag.textContent.trim() + ' ' + name(tag));
}
// 2. displays, tables and code blocks wider than their box
const boxes = new Set();
for (const d of root.querySelectorAll('.katex-display')) {
  res.displays++;
  const k = d.querySelector('.katex-html');
  const inner = k ? k.scrollWidth : d.scrollWidth;
  let box = d;
  for (let e = d; e && e !== root; e = e.parentElement) {
    if (e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).overflowX !== 'visible') {
      box = e; break;
    }
  }
  boxes.add(box);
  // content left of the box's scroll origin: no scrolling reaches it (a centred piece wider
  // than its box overflows on both sides)
  if (k && d.offsetParent !== null) {
    const scroll = scroller(d) || d;
    const left = scroll.getBoundingClientRect().left + scroll.clientLeft;
    const first = Math.min(...[...k.children].map(c => c.getBoundingClientRect().left));
    if (first + scroll.scrollLeft < left - 1)
      res.hidden_overflow.push(name(d) + ' (' + Math.round(left - first - scroll.scrollLeft) +
                               ' px left of its box)');
  }
}
for (const t of root.querySelectorAll('table')) {
  res.tables++; const s = scroller(t); if (s) boxes.add(s);
}
for (const c of root.querySelectorAll('pre > code')) boxes.add(c);
for (const box of boxes) {
  if (box.scrollWidth <= box.clientWidth + 1) continue;
  if (box.offsetParent === null) continue;  // not shown (folded answer, other tab)
  const ox = getComputedStyle(box).overflowX;
  if ((ox === 'auto' || ox === 'scroll') && deliberate(box)) { res.scrollable++; continue; }
  res.hidden_overflow.push(name(box) + ' (' + box.scrollWidth + ' in ' + box.clientWidth + ')');
}
// 3. displays broken into more rows than the column needs: a display that wraps between its
// pieces must be as wide as the box it sits in (less that box's padding), so that a row breaks
// only where the next piece does not fit
for (const d of root.querySelectorAll('.katex-display')) {
  if (d.offsetParent === null) continue;
  const k = d.querySelector(':scope > .katex > .katex-html');
  if (!k) continue;
  const rows = new Set([...k.children].map(c => Math.round(c.getBoundingClientRect().top)));
  if (rows.size < 2) continue;
  const box = d.parentElement, cs = getComputedStyle(box);
  const avail = box.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
  const width = d.getBoundingClientRect().width;
  if (width < avail - 1)
    res.crushed.push(name(d) + ' (' + rows.size + ' rows in ' + Math.round(width) + ' of ' +
                     Math.round(avail) + ')');
}
// 4. table columns outside the visible box
for (const t of root.querySelectorAll('table')) {
  if (t.offsetParent === null) continue;
  const row = t.tHead && t.tHead.rows.length ? t.tHead.rows[t.tHead.rows.length - 1] : t.rows[0];
  if (!row) continue;
  const s = scroller(t);
  const view = s ? s.getBoundingClientRect() : {left: 0, right: innerWidth};
  const right = Math.min(view.right, document.documentElement.clientWidth);
  const hidden = [...row.cells].filter(c => {
    const r = c.getBoundingClientRect();
    return r.width > 0 && (r.right > right + 1 || r.left < view.left - 1);
  }).length;
  if (!hidden) continue;
  const label = name(t) + ': ' + hidden + ' of ' + row.cells.length;
  (s && deliberate(s) ? res.scroll_columns : res.hidden_columns).push(label);
}
return res;
"""


#: The one local static server (gzip, sub-path prefix, the site's 404 page), shared with the
#: other browser tests and the PDF script.
serve = serve_static.serve


def chromium(profile: Path, width: int = 1280):
    """A headless Debian Chromium driven by Selenium."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = str(CHROMIUM)
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", f"--window-size={width},1000", f"--user-data-dir={profile}"):
        opts.add_argument(flag)
    drv = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=opts)
    drv.set_page_load_timeout(180)  # a busy CI machine (the PDF printing beside it)
    return drv


def set_width(driver, width: int) -> None:
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {
        "width": width, "height": 900, "deviceScaleFactor": 1, "mobile": width < 600})


def pages(site: Path, skip: tuple[str, ...] = ()) -> list[Path]:
    """Every HTML page of the book (not the theme's assets, not the 404 page)."""
    return sorted(p for p in site.rglob("index.html")
                  if not p.relative_to(site).as_posix().startswith(("assets/", "search/", *skip)))


def url_of(base: str, site: Path, page: Path) -> str:
    rel = page.parent.relative_to(site).as_posix()
    return base + ("" if rel == "." else rel + "/")


def load(driver, url: str) -> None:
    from selenium.webdriver.support.ui import WebDriverWait

    driver.get(url)
    # client-side typesetting (older builds) finishes when every .arithmatex holds a .katex
    WebDriverWait(driver, 120).until(lambda d: d.execute_script(
        "return document.readyState === 'complete' && document.fonts.status === 'loaded' && "
        "[...document.querySelectorAll('.arithmatex')].every(e => e.querySelector('.katex'))"))
    read_through(driver)


#: A reader's pass through the page: a screen at a time to the end, then back to the top.
#: scroll-cue.js measures each wide box as it comes near the viewport (the page's lower
#: blocks skip layout until then), and says "done" when it has seen every box.
READ_THROUGH_JS = """
const done = arguments[arguments.length - 1];
const cue = () => document.documentElement.dataset.fbScrollCue === 'done' ||
  !document.querySelector('script[src*="scroll-cue"]');
// two frames (the blocks that came near the viewport are laid out, the observer has run), or
// 250 ms if the browser paints no frame (a window in the background)
const frame = () => new Promise((ok) => {
  const t = setTimeout(ok, 250);
  requestAnimationFrame(() => requestAnimationFrame(() => { clearTimeout(t); ok(); }));
});
(async () => {
  const step = Math.max(200, innerHeight * 0.8);
  for (let y = 0; y <= document.documentElement.scrollHeight; y += step) {
    scrollTo(0, y);
    await frame();
  }
  for (let k = 0; k < 200 && !cue(); k++) await frame();
  scrollTo(0, 0);
  await frame();
  done(cue());
})();
"""


def read_through(driver) -> None:
    """Scroll through the loaded page as a reader does; fail if a wide box was never measured."""
    driver.set_script_timeout(600)  # a long page on a loaded machine
    if not driver.execute_async_script(READ_THROUGH_JS):
        raise AssertionError(f"scroll-cue.js did not measure every box on {driver.current_url}")


def measure(driver) -> dict:
    return driver.execute_script(MEASURE_JS)


def report(site: Path, widths: tuple[int, ...] = WIDTHS) -> dict[int, dict[str, dict]]:
    import tempfile

    out: dict[int, dict[str, dict]] = {}
    with tempfile.TemporaryDirectory() as prof, serve(site) as base:
        drv = chromium(Path(prof))
        try:
            for w in widths:
                set_width(drv, w)
                out[w] = {}
                for page in pages(site):
                    load(drv, url_of(base, site, page))
                    out[w][page.relative_to(site).as_posix()] = measure(drv)
        finally:
            drv.quit()
    return out


def main(argv: list[str]) -> int:
    site = Path(argv[1] if len(argv) > 1 else "site")
    data = report(site)
    for w, per_page in data.items():
        totals = {k: sum(len(v[k]) for v in per_page.values())
                  for k in ("overprinted", "hidden_overflow", "hidden_columns", "scroll_columns",
                            "crushed")}
        tags = sum(v["tags"] for v in per_page.values())
        print(f"{w} px: {json.dumps(totals)} (of {tags} tags, "
              f"{sum(v['displays'] for v in per_page.values())} displays, "
              f"{sum(v['tables'] for v in per_page.values())} tables)")
        if "-v" in argv:
            for page, v in per_page.items():
                for k in ("overprinted", "hidden_overflow", "hidden_columns"):
                    if v[k]:
                        print(f"   {page} {k}: {v[k][:8]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
