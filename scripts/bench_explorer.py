"""The explorer page in headless Chromium: its weight on the wire, load to interactive on the 390 px
phone profile, and the frame rate while dragging the input joint (issue 17).

* page weight: bytes transferred for a first visit of ``explorer/`` (browser cache off) from a
  local server that gzips text as the usual hosts do, and the same uncompressed;
* load to interactive: from navigation start to the explorer's ``performance.mark("fbx-ready")``
  (its first complete drawing) at 390 x 844 px, mobile; the median of ``loads`` visits;
* drag: ``frames`` animation frames, each moving the input joint P12 by 1 degree with a pointer
  event; the frame rate from the requestAnimationFrame timestamps, with the slowest frames.

Reported, not asserted. :func:`bench_explorer` is the part for ``scripts/bench.py``; run alone:

    python scripts/bench_explorer.py [--site DIR] [--json]

Without ``--site`` the site is built first (``mkdocs build --strict`` into a temporary
directory, the block cache reused).
"""

from __future__ import annotations

import argparse
import functools
import gzip
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PHONE = {"width": 390, "height": 844, "deviceScaleFactor": 2, "mobile": True}


class _Gzip(SimpleHTTPRequestHandler):
    """A static server that gzips text when asked to (as GitHub Pages does)."""

    COMPRESS = {".html", ".css", ".js", ".json", ".svg", ".xml", ".txt"}

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - stdlib name
        pass

    def do_GET(self) -> None:  # noqa: N802 - stdlib name
        url_path = self.path.split("?", 1)[0].split("#", 1)[0]
        path = Path(self.translate_path(self.path))
        if path.is_dir():
            if not url_path.endswith("/"):
                return super().do_GET()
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


def _build(out: Path) -> Path:
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-q", "-d", str(out)],
                   cwd=ROOT, check=True, env=env, capture_output=True, text=True)
    return out


def _driver():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--window-size=1280,1000"):
        opts.add_argument(flag)
    drv = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    drv.set_page_load_timeout(60)
    drv.execute_cdp_cmd("Network.enable", {})
    drv.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": True})
    return drv


READY_JS = """
const done = arguments[arguments.length - 1];
const poll = () => {
  const m = performance.getEntriesByName('fbx-ready');
  if (m.length) {
    const nav = performance.getEntriesByType('navigation')[0];
    const res = performance.getEntriesByType('resource');
    done({ready_ms: m[0].startTime,
          wire: nav.transferSize + res.reduce((s, r) => s + r.transferSize, 0),
          decoded: nav.decodedBodySize + res.reduce((s, r) => s + r.decodedBodySize, 0),
          requests: 1 + res.length});
  } else { setTimeout(poll, 20); }
};
poll();
"""

DRAG_JS = """
const [frames] = arguments, done = arguments[arguments.length - 1];
const view = document.querySelector('.fbx-view');
const X = window.fourbarExplorer;
const g = view.querySelector('.fbx-ground');
const o = [Number(g.getAttribute('x1')), Number(g.getAttribute('y1'))];
const h = view.querySelector('.fbx-handle');
const c = [Number(h.getAttribute('cx')), Number(h.getAttribute('cy'))];
const rad = Math.hypot(c[0] - o[0], c[1] - o[1]);
const screen = (x, y) => { const p = view.createSVGPoint(); p.x = x; p.y = y;
  return p.matrixTransform(view.getScreenCTM()); };
const ev = (type, el, q) => el.dispatchEvent(new PointerEvent(type, {bubbles: true,
  clientX: q.x, clientY: q.y, pointerId: 1, isPrimary: true}));
view.scrollIntoView({block: 'center'});
ev('pointerdown', h, screen(c[0], c[1]));
const t0 = X.state().theta['1'];
const stamps = [];
let k = 0;
const step = (ts) => {
  stamps.push(ts);
  if (k++ >= frames) { ev('pointerup', view, screen(c[0], c[1])); done(stamps); return; }
  const t = (t0 + k) * Math.PI / 180;
  ev('pointermove', view, screen(o[0] + rad * Math.cos(t), o[1] - rad * Math.sin(t)));
  requestAnimationFrame(step);
};
requestAnimationFrame(step);
"""


def measure(site: Path, loads: int = 5, frames: int = 240) -> dict:
    """The numbers of the module docstring for the built site at ``site``."""
    handler = functools.partial(_Gzip, directory=str(site))
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{httpd.server_address[1]}/explorer/"
    drv = _driver()
    try:
        drv.set_script_timeout(120)
        drv.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", PHONE)
        runs = []
        for _ in range(loads):
            drv.get(url)
            runs.append(drv.execute_async_script(READY_JS))
        drv.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
        drv.get(url)
        drv.execute_async_script(READY_JS)
        stamps = drv.execute_async_script(DRAG_JS, frames)
    finally:
        drv.quit()
        httpd.shutdown()
        httpd.server_close()
    gaps = sorted(b - a for a, b in zip(stamps, stamps[1:], strict=False))
    elapsed = stamps[-1] - stamps[0]
    return {
        "page_bytes_compressed": runs[0]["wire"],
        "page_bytes_uncompressed": runs[0]["decoded"],
        "requests": runs[0]["requests"],
        "load_to_interactive_ms_phone_median": statistics.median(r["ready_ms"] for r in runs),
        "load_to_interactive_ms_phone_max": max(r["ready_ms"] for r in runs),
        "drag_frames": len(gaps),
        "drag_fps": 1000.0 * len(gaps) / elapsed if elapsed > 0 else float("inf"),
        "drag_frame_ms_p95": gaps[min(len(gaps) - 1, int(0.95 * len(gaps)))],
        "drag_frame_ms_max": gaps[-1],
    }


def bench_explorer(site: Path | None = None, quick: bool = False) -> dict:
    """The benchmark part (``scripts/bench.py --parts explorer``)."""
    if site is not None:
        return measure(site, 3 if quick else 5, 120 if quick else 240)
    with tempfile.TemporaryDirectory() as tmp:
        return measure(_build(Path(tmp) / "site"), 3 if quick else 5, 120 if quick else 240)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--site", type=Path, help="a built site (default: build one)")
    ap.add_argument("--quick", action="store_true", help="fewer loads and frames")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args(argv)
    if args.site is not None and not (args.site / "explorer" / "index.html").is_file():
        print(f"bench_explorer: {args.site} has no explorer/index.html", file=sys.stderr)
        return 2
    res = bench_explorer(args.site, args.quick)
    if args.json:
        print(json.dumps(res, indent=1, sort_keys=True))
    else:
        for k, v in res.items():
            print(f"{k} = {v:.1f}" if isinstance(v, float) else f"{k} = {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
