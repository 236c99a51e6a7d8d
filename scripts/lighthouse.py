"""Lighthouse over the built book, served locally: performance and accessibility per page.

Usage (after ``mkdocs build`` and ``scripts/system-deps.sh``, which installs the Lighthouse
pinned in ``scripts/tools/package.json`` into ``.tools/``)::

    .venv/bin/python scripts/lighthouse.py                  # site/, home + every lecture
    .venv/bin/python scripts/lighthouse.py site --form-factor mobile --pages index.html
    make lighthouse                                         # the same as the first line

Each page is audited in a fresh headless Debian Chromium (``CHROME_PATH``, default
``/usr/bin/chromium``; ``--no-sandbox`` as root) in Lighthouse's mobile emulation (a Moto G
Power on slow 4G, simulated throttling: the figure issue 14 asks for) and with its desktop
preset. The site is served from ``127.0.0.1`` with gzip, as any static host serves it
(Python's ``http.server`` sends text uncompressed, which no real host does).

Writes ``build/lighthouse/report.json`` (scores 0-100, the metrics, the DOM size and every
failed accessibility audit per page and form factor), ``build/lighthouse/report.md`` (the same
as a table) and each run's full Lighthouse JSON next to them. Exit status 0 whatever the scores
(a report, not a timing assert); 2 with one line on stderr when a tool or the site is missing.
"""

from __future__ import annotations

import argparse
import functools
import gzip
import io
import json
import os
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIGHTHOUSE = ROOT / ".tools" / "node_modules" / "lighthouse" / "cli" / "index.js"
FORM_FACTORS = ("mobile", "desktop")
CATEGORIES = ("performance", "accessibility")
METRICS = {
    "first-contentful-paint": "FCP (ms)",
    "largest-contentful-paint": "LCP (ms)",
    "total-blocking-time": "TBT (ms)",
    "cumulative-layout-shift": "CLS",
    "speed-index": "SI (ms)",
}
#: What a static host compresses (the rest, fonts and images, is compressed already).
COMPRESSIBLE = (".html", ".css", ".js", ".json", ".svg", ".xml", ".txt", ".map")


class _GzipHandler(SimpleHTTPRequestHandler):
    """Static files, gzipped for a client that accepts it (compressed once, kept in memory)."""

    cache: dict[Path, bytes] = {}

    def log_message(self, *args) -> None:  # quiet
        pass

    def send_head(self):
        path = Path(self.translate_path(self.path))
        if path.is_dir():
            if not self.path.split("?")[0].endswith("/"):
                return super().send_head()  # the redirect to the folder's URL
            path = path / "index.html"
        if (path.suffix not in COMPRESSIBLE or not path.is_file()
                or "gzip" not in self.headers.get("Accept-Encoding", "")):
            return super().send_head()
        body = self.cache.get(path)
        if body is None:
            body = self.cache[path] = gzip.compress(path.read_bytes(), 6, mtime=0)
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(str(path)))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "max-age=600")
        self.end_headers()
        return io.BytesIO(body)


@contextmanager
def serve(site: Path) -> Iterator[str]:
    """The site on http://127.0.0.1:<free port>/ for the duration."""
    httpd = ThreadingHTTPServer(("127.0.0.1", 0),
                                functools.partial(_GzipHandler, directory=str(site)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()


def default_pages(site: Path) -> list[str]:
    """The home page and every lecture page (site paths of their ``index.html``)."""
    lectures = sorted(p.relative_to(site).as_posix()
                      for p in (site / "lectures").glob("*/index.html"))
    return ["index.html", "lectures/index.html", *lectures]


def run_lighthouse(url: str, form_factor: str, out: Path, chrome: str,
                   categories: tuple[str, ...] = CATEGORIES) -> dict:
    """One Lighthouse run; its full JSON report is written to ``out`` and returned."""
    flags = "--headless=new --no-sandbox --disable-gpu --no-first-run --disable-dev-shm-usage"
    with tempfile.TemporaryDirectory() as profile:
        cmd = ["node", str(LIGHTHOUSE), url, "--output=json", f"--output-path={out}",
               f"--only-categories={','.join(categories)}", "--quiet",
               f"--chrome-flags={flags} --user-data-dir={profile}"]
        if form_factor == "desktop":
            cmd.append("--preset=desktop")
        env = {**os.environ, "CHROME_PATH": chrome}
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600,
                              check=False)
    if proc.returncode != 0 or not out.is_file():
        raise RuntimeError(f"lighthouse failed on {url} ({form_factor}): "
                           f"{(proc.stderr or proc.stdout).strip()[-400:]}")
    return json.loads(out.read_text(encoding="utf-8"))


def summarise(lhr: dict) -> dict:
    """Scores (0-100), metrics, DOM size and the failed accessibility audits of one report."""
    audits = lhr["audits"]
    row = {c: round(100 * lhr["categories"][c]["score"])
           for c in lhr["categories"] if lhr["categories"][c]["score"] is not None}
    row["metrics"] = {label: round(audits[k]["numericValue"], 3 if k.startswith("cumul") else 0)
                      for k, label in METRICS.items() if k in audits}
    dom = audits.get("dom-size", {}).get("numericValue")
    if dom is not None:
        row["dom_nodes"] = int(dom)
    a11y = lhr["categories"].get("accessibility", {}).get("auditRefs", [])
    row["failed_accessibility"] = sorted(
        r["id"] for r in a11y if r.get("weight", 0) > 0
        and audits[r["id"]].get("score") is not None and audits[r["id"]]["score"] < 1)
    perf = lhr["categories"].get("performance", {}).get("auditRefs", [])
    row["performance_opportunities"] = sorted(
        r["id"] for r in perf if audits[r["id"]].get("details", {}).get("type") == "opportunity"
        and (audits[r["id"]].get("score") or 1) < 0.9)
    return row


def markdown(report: dict) -> str:
    lines = ["| page | form factor | performance | accessibility | "
             + " | ".join(METRICS.values()) + " | DOM nodes | failed a11y audits |",
             "|---|---|---|---|" + "---|" * len(METRICS) + "---|---|"]
    for page, by_ff in report["pages"].items():
        for ff, r in by_ff.items():
            m = r.get("metrics", {})
            lines.append(f"| {page} | {ff} | {r.get('performance', '-')} | "
                         f"{r.get('accessibility', '-')} | "
                         + " | ".join(str(m.get(v, "-")) for v in METRICS.values())
                         + f" | {r.get('dom_nodes', '-')} | "
                         f"{', '.join(r.get('failed_accessibility', [])) or '-'} |")
    return (f"# Lighthouse {report['lighthouse']} on {report['site']}\n\n"
            + "\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("site", nargs="?", default="site", help="the built site (default: site)")
    ap.add_argument("--out", default="build/lighthouse", help="report folder")
    ap.add_argument("--pages", nargs="*", help="site paths (default: home + every lecture)")
    ap.add_argument("--form-factor", choices=[*FORM_FACTORS, "both"], default="both")
    args = ap.parse_args(argv)
    site = Path(args.site)
    chrome = os.environ.get("CHROME_PATH", "/usr/bin/chromium")
    for need, what in ((site / "index.html", "the built site (run mkdocs build)"),
                       (LIGHTHOUSE, "Lighthouse (run scripts/system-deps.sh)"),
                       (Path(chrome), "Chromium (CHROME_PATH)")):
        if not need.is_file():
            print(f"lighthouse: {need} is missing: {what}", file=sys.stderr)
            return 2
    pages = args.pages or default_pages(site)
    missing = [p for p in pages if not (site / p).is_file()]
    if missing:
        print(f"lighthouse: no such page in {site}: {missing[0]}", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ffs = FORM_FACTORS if args.form_factor == "both" else (args.form_factor,)
    version = json.loads((LIGHTHOUSE.parents[1] / "package.json").read_text())["version"]
    report: dict = {"lighthouse": version, "site": str(site), "pages": {}}
    with serve(site) as base:
        for page in pages:
            url = base + page.removesuffix("index.html")
            stem = page.removesuffix("/index.html").removesuffix("index.html").replace("/", "_")
            for ff in ffs:
                lhr = run_lighthouse(url, ff, out / f"{stem or 'home'}.{ff}.json", chrome)
                row = summarise(lhr)
                report["pages"].setdefault(page, {})[ff] = row
                print(f"{page} [{ff}]: performance {row.get('performance')}, "
                      f"accessibility {row.get('accessibility')}, {row.get('metrics')}",
                      flush=True)
    (out / "report.json").write_text(json.dumps(report, indent=1, sort_keys=True) + "\n")
    (out / "report.md").write_text(markdown(report))
    print(f"wrote {out / 'report.json'} and {out / 'report.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
