"""The whole book as one PDF: ``make pdf`` (``python scripts/book_pdf.py``).

Usage::

    python scripts/book_pdf.py [--site DIR] [--out FILE.pdf]

Without ``--site`` the book is built first (``mkdocs build --strict`` into a temporary
directory; ``FOURBAR_EDITION`` picks the edition as for any build). The site is served on
127.0.0.1 (``scripts/site/serve_static.py``) and headless Chromium, driven through the DevTools
protocol (Selenium's ``execute_cdp_cmd``), prints the whole-book page (``print/``, from
``docs/print.md``: every lecture in order, the appendices and the answers) with the print
stylesheet (``docs/assets/stylesheets/print.css``), page numbers in the footer and a PDF outline.
It prints twice: the first pass finds the page each lecture and appendix starts on (text
extracted with poppler's ``pdftotext``), the second prints the table of contents with them.

The PDF's dates are set to ``SOURCE_DATE_EPOCH`` (the last commit's time when unset), so the
same site gives the same bytes (Chromium writes no document ID). Default output:
``build/fourbar-book.pdf`` (``build/fourbar-book-instructor.pdf`` for the instructor edition;
``build/`` is git-ignored). Bad input: one line on stderr, exit status 2, nothing written.
"""

from __future__ import annotations

import argparse
import base64
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.append(str(ROOT / "scripts" / "site"))  # appended: a mutated site layer stays first

import serve_static  # noqa: E402

BOOK_PAGE = "print/"
CHROMEDRIVER = Path("/usr/bin/chromedriver")
#: A4 in inches, and the margins of print.css's @page rule (16/15/18/15 mm).
PAPER = (8.27, 11.69)
MARGINS_MM = (16.0, 15.0, 18.0, 15.0)
#: Width of the printable area in CSS pixels (96 per inch), for measuring the page.
PRINT_WIDTH_PX = round((PAPER[0] - (MARGINS_MM[1] + MARGINS_MM[3]) / 25.4) * 96)
FOOTER = ('<div style="width:100%;font-size:8px;font-family:sans-serif;color:#555;'
          'text-align:center;"><span class="pageNumber"></span> / '
          '<span class="totalPages"></span></div>')

#: The print-emulated page: what is too wide for the printable area, or cut inside its box.
MEASURE_JS = r"""
const root = document.querySelector('article') || document.body;
const right = root.getBoundingClientRect().right, left = root.getBoundingClientRect().left;
const name = (el) => {
  const id = el.closest('[id]');
  return el.tagName.toLowerCase() + (el.className && typeof el.className === 'string' ?
         '.' + el.className.split(' ')[0] : '') + (id ? ' in #' + id.id : '');
};
const out = {width: root.clientWidth, too_wide: [], cut: [], checked: 0};
const sel = '.katex-display, div.arithmatex, table, pre, figure, img, svg, .fb-table, ' +
            '.md-typeset__table, .admonition, details, .fb-answer';
for (const el of root.querySelectorAll(sel)) {
  if (el.closest('svg') && el.tagName.toLowerCase() !== 'svg') continue;
  const r = el.getBoundingClientRect();
  if (r.width === 0 && r.height === 0) continue;
  out.checked++;
  if (r.right > right + 1 || r.left < left - 1)
    out.too_wide.push(name(el) + ' (' + Math.round(r.width) + ' px)');
  const ox = getComputedStyle(el).overflowX;
  if (ox !== 'visible' && el.scrollWidth > el.clientWidth + 1)
    out.cut.push(name(el) + ' (' + el.scrollWidth + ' in ' + el.clientWidth + ')');
}
return out;
"""

#: Links into the local server would print as http://127.0.0.1:PORT/...: they point to the
#: published book instead when it has a canonical URL (SITE_URL), else they are dropped (text
#: kept). In-page links and links to other hosts stay.
LINKS_JS = r"""
const canon = document.querySelector('link[rel="canonical"]');
const here = new URL(location.href);
const site = new URL(arguments[0], here);
const published = canon ? new URL('../', canon.href) : null;  // the page is print/
for (const a of document.querySelectorAll('a[href]')) {
  const u = new URL(a.getAttribute('href'), here);
  if (u.origin !== here.origin) continue;
  if (u.pathname === here.pathname && u.hash) { a.setAttribute('href', u.hash); continue; }
  if (published && u.pathname.startsWith(site.pathname))
    a.setAttribute('href', new URL(u.pathname.slice(site.pathname.length) + u.search + u.hash,
                                   published).href);
  else a.removeAttribute('href');
}
"""

#: Section starts of the book (lectures, appendices, answers): id and title.
SECTIONS_JS = r"""
return [...document.querySelectorAll('.fb-pack > section')].map(s => {
  const h = s.querySelector('h1');
  return [s.id, h ? h.textContent.replace(/¶/g, '').trim() : s.id];
});
"""

#: Writes page numbers into the contents list.
TOC_JS = r"""
const pages = arguments[0];
for (const a of document.querySelectorAll('.fb-pack-contents a[href^="#"]')) {
  const n = pages[a.getAttribute('href').slice(1)];
  if (!n) continue;
  let s = a.parentElement.querySelector(':scope > .fb-toc-page');
  if (!s) { s = document.createElement('span'); s.className = 'fb-toc-page';
            a.after(s); }
  s.textContent = String(n);
}
"""


class BookError(Exception):
    """Something the user can fix; printed as one line."""


def build(dest: Path) -> None:
    """The strict build of the book into ``dest``."""
    proc = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "--site-dir", str(dest)],
        cwd=ROOT, capture_output=True, text=True, check=False,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    if proc.returncode != 0:
        lines = [x for x in proc.stderr.splitlines() if x.strip() and "│" not in x]
        raise BookError(f"the book does not build: {(lines or ['(no output)'])[-1].strip()}")


def chromium() -> str:
    exe = os.environ.get("CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(exe).is_file():
        raise BookError(f"no Chromium at {exe} (install Debian's chromium, or set CHROMIUM)")
    return exe


def driver(profile: Path):
    """Headless Chromium under Selenium, its window as wide as the printable area."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        raise BookError("selenium is not installed (make setup installs it)") from None
    if not CHROMEDRIVER.is_file() and not shutil.which("chromedriver"):
        raise BookError("no chromedriver (install Debian's chromium-driver)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium()
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--window-size=1280,1000", f"--user-data-dir={profile}"):
        opts.add_argument(flag)
    exe = str(CHROMEDRIVER) if CHROMEDRIVER.is_file() else shutil.which("chromedriver")
    drv = webdriver.Chrome(service=Service(exe), options=opts)
    drv.set_page_load_timeout(300)
    drv.set_script_timeout(300)
    # printing the whole book takes minutes on a busy machine; Selenium's default is 120 s
    config = getattr(drv.command_executor, "_client_config", None)
    if config is not None:
        config.timeout = 900
    return drv


def open_book(drv, url: str) -> None:
    """Load the book page as printed: print media, the printable width, fonts loaded."""
    drv.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": "print"})
    drv.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {
        "width": PRINT_WIDTH_PX, "height": 1000, "deviceScaleFactor": 1, "mobile": False})
    drv.get(url)
    deadline = time.monotonic() + 60
    while not drv.execute_script("return document.readyState === 'complete' && "
                                 "document.fonts.status === 'loaded'"):
        if time.monotonic() > deadline:
            raise BookError(f"{url} did not finish loading in 60 s")
        time.sleep(0.2)


def measure(drv) -> dict:
    """Elements wider than the printable area or cut inside their box (print media)."""
    return drv.execute_script(MEASURE_JS)


def print_pdf(drv) -> bytes:
    """``Page.printToPDF`` of the loaded page: A4, print.css's margins, page numbers."""
    top, right, bottom, left = (m / 25.4 for m in MARGINS_MM)
    data = drv.execute_cdp_cmd("Page.printToPDF", {
        "paperWidth": PAPER[0], "paperHeight": PAPER[1],
        "marginTop": top, "marginRight": right, "marginBottom": bottom, "marginLeft": left,
        "printBackground": True, "preferCSSPageSize": True,
        "displayHeaderFooter": True, "headerTemplate": "<span></span>", "footerTemplate": FOOTER,
        "generateDocumentOutline": True, "generateTaggedPDF": True,
    })
    return base64.b64decode(data["data"])


def page_texts(pdf: bytes, tmp: Path) -> list[str]:
    """The text of each page (poppler's ``pdftotext``; pages are split by form feeds)."""
    exe = shutil.which("pdftotext")
    if exe is None:
        raise BookError("pdftotext is missing (install Debian's poppler-utils)")
    src = tmp / "pass.pdf"
    src.write_bytes(pdf)
    proc = subprocess.run([exe, "-enc", "UTF-8", str(src), "-"], capture_output=True,
                          timeout=300, check=False)
    if proc.returncode != 0:
        raise BookError("pdftotext could not read the PDF Chromium wrote")
    return proc.stdout.decode("utf-8").split("\f")


def start_pages(sections: list[list[str]], texts: list[str]) -> dict[str, int]:
    """The page (from 1) each section starts on: the first page, after the previous section's,
    whose first lines hold the section's title (each section starts a new page)."""
    found: dict[str, int] = {}
    page = 0
    squash = lambda s: re.sub(r"\W+", "", s).lower()  # noqa: E731 - local helper
    for sid, title in sections:
        want = squash(title)
        for i in range(page, len(texts)):
            head = squash(" ".join(texts[i].strip().splitlines()[:4]))
            if want and want in head:
                found[sid] = page = i + 1
                break
    return found


def fix_dates(pdf: bytes, epoch: int) -> bytes:
    """Set the creation and modification dates to ``epoch`` (same length: offsets stay)."""
    stamp = datetime.fromtimestamp(epoch, UTC).strftime("D:%Y%m%d%H%M%S+00'00'")

    def sub(m: re.Match[bytes]) -> bytes:
        old = m.group(2)
        new = stamp.encode("ascii")
        if len(new) > len(old):
            new = new[:len(old)]
        return m.group(1) + new.ljust(len(old)) + m.group(3)

    return re.sub(rb"(/(?:CreationDate|ModDate)\s*\()([^)]*)(\))", sub, pdf)


def source_date_epoch() -> int:
    value = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if value.isdigit():
        return int(value)
    out = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=ROOT, capture_output=True,
                         text=True, timeout=30, check=False).stdout.strip()
    return int(out) if out.isdigit() else 0


def render(site: Path, tmp: Path, inspect=None) -> tuple[bytes, dict]:
    """Print the book page of ``site`` (two passes); returns the PDF and a report: the page
    geometry measured in print media, the number of pages and the start page of each part.
    ``inspect(driver)``, if given, runs on the loaded page and its result is ``report["page"]``
    (the tests read what the page shows with it)."""
    drv = driver(tmp / "profile")
    try:
        with serve_static.serve(site) as base:
            open_book(drv, base + BOOK_PAGE)
            drv.execute_script(LINKS_JS, base)
            geometry = measure(drv)
            sections = drv.execute_script(SECTIONS_JS)
            first = print_pdf(drv)
            starts = start_pages(sections, page_texts(first, tmp))
            drv.execute_script(TOC_JS, starts)
            pdf = print_pdf(drv)
            seen = inspect(drv) if inspect is not None else None
    finally:
        drv.quit()
    texts = page_texts(pdf, tmp)
    return pdf, {"geometry": geometry, "pages": len([t for t in texts if t.strip()]),
                 "starts": starts, "sections": len(sections), "page": seen,
                 "titles": dict(sections)}


def make_book(site: Path | None, out: Path) -> tuple[Path, dict]:
    """Build the book (unless ``site`` is given) and print it to ``out`` (atomically)."""
    if site is not None and not (site / "print" / "index.html").is_file():
        raise BookError(f"--site: {site} has no course pack (print/index.html); build it first")
    if not out.parent.is_dir():
        raise BookError(f"--out: directory {out.parent} does not exist")
    with tempfile.TemporaryDirectory(prefix="fourbar-book-") as tmpdir:
        tmp = Path(tmpdir)
        if site is None:
            site = tmp / "site"
            build(site)
        pdf, report = render(site, tmp)
    if not pdf.startswith(b"%PDF"):
        raise BookError("Chromium wrote something that is not a PDF")
    partial = out.with_name(out.name + ".tmp")
    partial.write_bytes(fix_dates(pdf, source_date_epoch()))
    partial.replace(out)
    return out, report


def default_out(stem: str = "fourbar-book") -> Path:
    instructor = os.environ.get("FOURBAR_EDITION", "").strip().lower() == "instructor"
    return Path("build") / (f"{stem}-instructor.pdf" if instructor else f"{stem}.pdf")


def main(argv: list[str] | None = None, prog: str = "book_pdf",
         default: Path | None = None) -> int:
    default = default or default_out()
    parser = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    parser.add_argument("--site", type=Path, help="a built site (default: build the book now)")
    parser.add_argument("--out", type=Path, default=default, help=f"default {default}")
    args = parser.parse_args(argv)
    if args.out == default:
        (ROOT / "build").mkdir(exist_ok=True)
        args.out = ROOT / default
    started = time.monotonic()
    try:
        out, report = make_book(args.site, args.out.resolve())
    except BookError as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    geo = report["geometry"]
    print(f"{prog}: wrote {out} ({out.stat().st_size} bytes, {report['pages']} pages, "
          f"{report['sections']} parts; {len(geo['too_wide'])} elements wider than the "
          f"{geo['width']} px printable width, {len(geo['cut'])} cut; "
          f"{time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
