"""Vendor KaTeX into docs/assets/katex/ (run by hand when upgrading; never at build time).

Usage: ``python scripts/site/vendor_katex.py 0.16.22``. Needs ``npm`` (it runs ``npm pack``, which
talks only to the npm registry). Copies the minified script, stylesheet, auto-render extension,
the woff2 fonts and the licence, and drops the woff/ttf fallbacks from the stylesheet's
``@font-face`` rules so the stylesheet names only files that are shipped.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

DEST = Path(__file__).resolve().parents[2] / "docs" / "assets" / "katex"
FALLBACKS = re.compile(
    r',url\(fonts/[^)]+\.woff\) format\("woff"\),url\(fonts/[^)]+\.ttf\) format\("truetype"\)'
)


def strip_fallback_fonts(css: str) -> str:
    """Keep only the woff2 source of each ``@font-face`` rule."""
    return FALLBACKS.sub("", css)


def main(version: str) -> int:
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(["npm", "pack", f"katex@{version}"], cwd=tmp, check=True)
        tgz = next(Path(tmp).glob("katex-*.tgz"))
        with tarfile.open(tgz) as tar:
            tar.extractall(tmp, filter="data")
        pkg = Path(tmp) / "package"
        if DEST.exists():
            shutil.rmtree(DEST / "fonts", ignore_errors=True)
        (DEST / "fonts").mkdir(parents=True, exist_ok=True)
        for rel in ("dist/katex.min.js", "dist/contrib/auto-render.min.js", "LICENSE"):
            shutil.copy(pkg / rel, DEST / Path(rel).name)
        css = (pkg / "dist/katex.min.css").read_text(encoding="utf-8")
        (DEST / "katex.min.css").write_text(strip_fallback_fonts(css), encoding="utf-8")
        for font in sorted((pkg / "dist/fonts").glob("*.woff2")):
            shutil.copy(font, DEST / "fonts" / font.name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "0.16.22"))
