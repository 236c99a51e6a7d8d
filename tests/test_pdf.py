"""The whole book as a PDF (``make pdf`` = ``scripts/book_pdf.py``), read back as a reader would.

The book page (``print/``) is printed by headless Chromium (``Page.printToPDF``) and the PDF's
text is extracted with poppler's ``pdftotext``. What the printed page shows (read in Chromium
with print media emulated, at the printable width) must be in the PDF: every numbered
equation's tag and its glyphs, every cell of Tables I-IV, every answer (in the appendix, not in
the body), the contents list with the right page numbers and a page number on every page. No
element is wider than the printable area or cut inside its box, and the PDF carries no build
time and no local server address.
"""

from __future__ import annotations

import re
import subprocess
import sys
from collections import Counter
from datetime import UTC, datetime
from pathlib import Path

import pytest
from site_fixtures import ROOT, SOURCE_DATE_EPOCH, BuiltSite, cold_site

sys.path.insert(0, str(ROOT / "scripts"))
import book_pdf  # noqa: E402

pytestmark = [pytest.mark.slow, pytest.mark.browser]

ZERO_WIDTH = dict.fromkeys(map(ord, "\u200b\u2060\u00ad"), None)

#: What the printed page shows, read in the browser: the visible text of an element is its
#: text without KaTeX's MathML copy (which is there for screen readers, not drawn).
PAGE_JS = r"""
const shown = (el) => {  // text nodes joined by spaces: "-4.6977" and its note mark "1" apart
  const c = el.cloneNode(true);
  for (const m of c.querySelectorAll('.katex-mathml, .headerlink, .fb-eq-link')) m.remove();
  const parts = [];
  const walker = document.createTreeWalker(c, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) parts.push(n.data);
  return parts.join(' ');
};
const out = {tags: [], displays: [], tables: {}, answers: [], refs: [], folded: 0};
for (const d of document.querySelectorAll('article .katex-display')) {
  const tag = d.querySelector('.tag');
  const html = d.querySelector('.katex-html');
  if (!tag || !html) continue;
  const c = html.cloneNode(true); c.querySelector('.tag').remove();
  out.tags.push(tag.textContent.trim());
  out.displays.push([tag.textContent.trim(), c.textContent]);
}
for (const n of [1, 2, 3, 4]) {
  const t = document.querySelector('[id$="table-' + n + '"]');
  const cap = t && t.querySelector('caption');
  out.tables[n] = t ? {caption: cap ? shown(cap) : '',
                       cells: [...t.querySelectorAll('th, td')].map(c => [shown(c),
                               !!c.querySelector('.katex')])} : null;
}
for (const a of document.querySelectorAll('.fb-answer')) {
  const back = a.querySelector('.fb-answer-title a');
  out.answers.push({id: a.id, back: back.getAttribute('href'), text: shown(a),
                    parts: [...a.childNodes].filter(n => n.nodeType === 1)
                      .flatMap(n => [...n.querySelectorAll('p, li')].concat(
                        n.matches('p, li') ? [n] : [])).map(shown)});
}
for (const r of document.querySelectorAll('.fb-answer-ref'))
  out.refs.push({id: r.id, to: r.querySelector('a').getAttribute('href')});
for (const s of document.querySelectorAll('details > summary'))
  if (/^(Answer|Answers|Worked solution)$/.test(s.textContent.trim())) out.folded++;
out.ids = [...document.querySelectorAll('[id]')].map(e => e.id);
// the anchors of the paper's equations: a tagged display, or (an equation the book quotes
// rather than typesets) a heading or entry titled "Eq. (N)"
out.anchors = [];
for (const e of document.querySelectorAll('[id]')) {
  const m = /(?:^|--)eq-(\d+)$/.exec(e.id);
  if (!m) continue;
  const tag = e.querySelector('.katex-display .tag');
  const head = e.matches('h1, h2, h3, h4') ? e : e.closest('.fb-erratum') &&
               e.closest('.fb-erratum').previousElementSibling;
  out.anchors.push([Number(m[1]), tag ? tag.textContent.trim() : '',
                    head ? shown(head).replace(/¶/g, '').trim() : '']);
}
out.contents = [...document.querySelectorAll('.fb-pack-contents a')].map(a => {
  const n = a.parentElement.querySelector(':scope > .fb-toc-page');
  return [a.getAttribute('href').slice(1), a.textContent.trim(), n ? Number(n.textContent) : 0];
});
return out;
"""


def _squash(text: str) -> str:
    """Text without whitespace, zero-width characters and the typesetting's spacing, so that
    what pdftotext reads (line breaks anywhere) compares with what the page shows."""
    return re.sub(r"\s+", "", text.translate(ZERO_WIDTH)).replace("\u2212", "-")


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="module")
def book(built_site: BuiltSite, tmp_path_factory: pytest.TempPathFactory, monkeypatch_module):
    monkeypatch_module.setenv("SOURCE_DATE_EPOCH", SOURCE_DATE_EPOCH)
    out = tmp_path_factory.mktemp("book") / "book.pdf"
    seen: dict = {}

    def inspect(drv) -> None:
        seen.update(drv.execute_script(PAGE_JS))

    original = book_pdf.render
    monkeypatch_module.setattr(book_pdf, "render",
                               lambda site, tmp: original(site, tmp, inspect=inspect))
    path, report = book_pdf.make_book(built_site.path, out)
    data = path.read_bytes()
    texts = book_pdf.page_texts(data, out.parent)
    return {"pdf": data, "report": report, "page": seen, "texts": texts,
            "text": "\f".join(texts)}


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def test_every_numbered_equation_is_printed(book):
    """Each of the paper's equations (1)..(46) has its anchor in the book, and it is printed:
    a typeset display's tag is a line of its own in the PDF (a tag, not a reference in the
    prose), as often as the page shows it; an equation the book quotes (the verification
    entries of Eqs. (29), (30), (39), the worked example of Eq. (23)) has its title printed."""
    anchors = book["page"]["anchors"]
    assert {n for n, _, _ in anchors} == set(range(1, 47))
    lines = Counter(line.strip().translate(ZERO_WIDTH) for line in book["text"].splitlines())
    text = _squash(book["text"])
    for n in range(1, 47):
        tagged = [tag for m, tag, _ in anchors if m == n and tag]
        titled = [head for m, tag, head in anchors if m == n and not tag and head]
        assert tagged or any(f"({n})" in h for h in titled), n
        assert all(tag == f"({n})" for tag in tagged), (n, tagged)
        for head in titled:
            assert _squash(head) in text, (n, head)
    tags = [t for t in book["page"]["tags"] if re.fullmatch(r"\(\d+\)", t)]
    assert len(set(tags)) >= 42
    for tag, count in Counter(tags).items():
        assert lines[tag] >= count, (tag, lines[tag], count)


def test_every_equation_glyph_is_on_its_page(book):
    """The letters and digits each numbered display draws are on the PDF page that holds
    its tag (or the page before, when the tag line breaks under the formula)."""
    pages = [Counter(c for c in _squash(t) if c.isalnum()) for t in book["texts"]]
    tag_pages: dict[str, list[int]] = {}
    for i, t in enumerate(book["texts"]):
        for line in t.splitlines():
            if re.fullmatch(r"\(\S{1,4}\)", line.strip().translate(ZERO_WIDTH)):
                tag_pages.setdefault(line.strip().translate(ZERO_WIDTH), []).append(i)
    missing = []
    for tag, glyphs in book["page"]["displays"]:
        want = Counter(c for c in _squash(glyphs) if c.isalnum())
        candidates = tag_pages.get(tag, [])
        ok = any(not (want - (pages[i] + (pages[i - 1] if i else Counter())))
                 for i in candidates)
        if not ok:
            missing.append(tag)
    assert missing == []


_NUMBER = re.compile(r"[-\u2212]?\d+(?:\.\d+)?")


@pytest.mark.parametrize("number", [1, 2, 3, 4])
def test_every_cell_of_tables_i_to_iv_is_printed(book, number):
    """Every cell of the table is on the PDF pages that hold the table (found by its caption):
    a text cell as it reads, a cell with math by its numbers (each one a number in the PDF's
    text) and its other letters and digits (pdftotext reads a fraction or a subscript in
    another order than the page's DOM)."""
    table = book["page"]["tables"][str(number)]
    assert table and table["cells"], f"Table {number} is not in the book"
    caption = _squash(table["caption"])[:40]
    assert caption
    texts = book["texts"]
    at = [i for i, t in enumerate(texts) if caption in _squash(t)]
    assert at, f"Table {number}'s caption is not in the PDF"
    where = "".join(texts[at[0]:at[0] + 2])
    flat = _squash(where)
    numbers = Counter(m.replace("\u2212", "-") for m in _NUMBER.findall(where))
    chars = Counter(c for c in flat if c.isalnum())
    absent = []
    for cell, math in table["cells"]:
        flat_cell = _squash(cell)
        if not flat_cell:
            continue
        if not math:
            found = Counter(v.replace("\u2212", "-")
                            for v in _NUMBER.findall(cell.translate(ZERO_WIDTH)))
            if flat_cell not in flat and not (found <= numbers
                                              and Counter(c for c in flat_cell if c.isalnum())
                                              <= chars):
                absent.append(cell)
            continue
        values = [v for v in _NUMBER.findall(cell.translate(ZERO_WIDTH)) if "." in v]
        if any(numbers[v.replace("\u2212", "-")] == 0 for v in values) or not (
                Counter(c for c in flat_cell if c.isalnum()) <= chars):
            absent.append(cell)
    assert absent == []


def test_answers_are_in_the_appendix_with_links_both_ways(book, built_site: BuiltSite):
    page = book["page"]
    assert page["folded"] == 0  # no folded answer left in the body
    # as many answers as the pages of the book fold (counted in the built pages themselves)
    sources = [*sorted((built_site.path / "lectures").rglob("index.html")),
               *(built_site.path / p / "index.html" for p in ("notation", "bibliography",
                                                              "reference/verification"))]
    folded = sum(len(re.findall(r"<summary>\s*(?:Answer|Answers|Worked solution)\s*</summary>",
                                p.read_text(encoding="utf-8"))) for p in sources)
    assert len(page["answers"]) == len(page["refs"]) == folded >= 30
    ids = set(page["ids"])
    for ref, ans in zip(page["refs"], page["answers"], strict=True):
        assert ref["to"] == "#" + ans["id"] and ans["back"] == "#" + ref["id"]
        assert ref["id"] in ids and ans["id"] in ids
    # each answer's text is in the PDF, after the appendix's first page
    start = book["report"]["starts"]["answers"]
    tail = _squash("".join(book["texts"][start - 1:]))
    for ans in page["answers"]:
        for part in ans["parts"] or [ans["text"]]:
            words = [w for w in re.split(r"[^\w.°-]+", part) if len(w) > 3]
            for w in words:
                assert _squash(w) in tail, (ans["id"], w)


def test_contents_with_page_numbers_and_every_page_numbered(book):
    texts, starts = book["texts"], book["report"]["starts"]
    contents = book["page"]["contents"]
    assert [c[0] for c in contents][-1] == "answers"
    assert len(contents) == len(starts) >= 11  # overview, 6 lectures, 3 appendices, answers
    titles = book["report"]["titles"]  # each part's own heading (the contents use nav titles)
    for sid, title, number in contents:
        head = _squash(" ".join(texts[number - 1].strip().splitlines()[:4])).lower()
        assert _squash(titles[sid]).lower() in head, (sid, title, number)
    numbers = [c[2] for c in contents]
    assert numbers == sorted(numbers) and len(set(numbers)) == len(numbers)
    total = book["report"]["pages"]
    assert total == len([t for t in texts if t.strip()]) >= 40
    for i, t in enumerate(texts[:total], 1):
        assert f"{i} / {total}" in t, i


def test_lectures_in_order(book):
    starts = book["report"]["starts"]
    stems = [s for s in starts if s[:2].isdigit()]
    lectures = sorted(p.stem for p in (Path(__file__).resolve().parents[1] / "lectures")
                      .glob("[0-9][0-9]-*.md"))
    assert stems == lectures  # every numbered lecture, in order
    assert starts["lectures"] < starts[stems[0]]


def test_nothing_wider_than_the_printable_area(book):
    geo = book["report"]["geometry"]
    assert geo["width"] <= book_pdf.PRINT_WIDTH_PX
    assert geo["checked"] > 300
    assert geo["too_wide"] == [] and geo["cut"] == []


def test_the_pdf_is_reproducible(book):
    """Dates are SOURCE_DATE_EPOCH's, no local address is left in a link, no document ID."""
    data = book["pdf"]
    stamp = datetime.fromtimestamp(int(SOURCE_DATE_EPOCH), UTC).strftime("%Y%m%d%H%M%S")
    dates = re.findall(rb"/(?:CreationDate|ModDate)\s*\(D:(\d{14})", data)
    assert dates and all(d.decode() == stamp for d in dates)
    assert b"127.0.0.1" not in data and b"localhost" not in data
    assert not re.search(rb"/ID\s*\[", data)


def test_bad_input(tmp_path: Path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "book_pdf.py"), "--site",
                           str(tmp_path), "--out", str(tmp_path / "x.pdf")],
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "has no course pack" in proc.stderr
    assert not (tmp_path / "x.pdf").exists()
    (tmp_path / "site" / "print").mkdir(parents=True)
    (tmp_path / "site" / "print" / "index.html").write_text("<p>x</p>", encoding="utf-8")
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "book_pdf.py"), "--out",
                           str(tmp_path / "no" / "x.pdf"), "--site", str(tmp_path / "site")],
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1
    assert "does not exist" in proc.stderr and not (tmp_path / "no").exists()


def test_make_pdf_is_the_command():
    make = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert re.search(r"^pdf:.*\n(?:\t.*\n)*?\t.*scripts/book_pdf\.py", make, re.MULTILINE)
    assert "make pdf" in (ROOT / "README.md").read_text(encoding="utf-8")
