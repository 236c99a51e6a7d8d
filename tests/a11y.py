"""The standards' own checkers on the built site: axe-core in Chromium, the Nu Html Checker.

Both are installed by ``scripts/system-deps.sh`` into ``.tools/node_modules`` (versions pinned in
``scripts/tools/package.json``). Runnable for a report::

    .venv/bin/python tests/a11y.py site [site-instructor]   # axe, light and dark, every page
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import reader_view as rv

ROOT = Path(__file__).resolve().parents[1]
TOOLS = ROOT / ".tools" / "node_modules"
AXE = TOOLS / "axe-core" / "axe.min.js"
VNU = TOOLS / "vnu-jar" / "build" / "dist" / "vnu.jar"
PALETTES = ("default", "slate")
#: KaTeX's visual copy of each formula is aria-hidden (its MathML copy is what assistive
#: technology reads, and is checked); its thousands of glyph boxes take the same colours as
#: the text around them, so leaving them out saves minutes per page and hides nothing.

RUN_AXE = """
const done = arguments[arguments.length - 1];
axe.run({exclude: [['.katex-html']]}, arguments[0]).then(r => done(r.violations.map(v => ({
  id: v.id, impact: v.impact,
  nodes: v.nodes.map(n => n.target.join(' ') + ' :: ' + (n.failureSummary || '').slice(0, 160))
})))).catch(e => done([{id: 'axe-error', impact: 'critical', nodes: [String(e)]}]));
"""


#: In the dark palette only the colours change: the rules that look at colours.
COLOUR_RULES = ["color-contrast", "link-in-text-block"]


SETTLE = """
const done = arguments[arguments.length - 1];
requestAnimationFrame(() => requestAnimationFrame(() => {
  const running = document.getAnimations().filter(
    a => a.effect && a.effect.getTiming().iterations !== Infinity);
  Promise.all(running.map(a => a.finished.catch(() => null))).then(() => done(true));
}));
"""


def axe_page(driver, url: str, palette: str) -> list[dict]:
    """axe-core's violations of the page at ``url`` in the given Material palette (every rule
    in the light one, the colour rules in the dark one)."""
    rv.load(driver, url)
    driver.execute_script(
        "document.body.setAttribute('data-md-color-scheme', arguments[0]);", palette)
    # the theme's colour transitions (125-250 ms) must end first: a reader sees the settled
    # colours, and axe measuring half-way through a fade reports contrasts nobody sees
    driver.set_script_timeout(30)
    driver.execute_async_script(SETTLE)
    driver.execute_script(AXE.read_text(encoding="utf-8"))
    driver.set_script_timeout(900)
    options: dict = {"resultTypes": ["violations"]}
    if palette != PALETTES[0]:
        options["runOnly"] = COLOUR_RULES
    return driver.execute_async_script(RUN_AXE, options)


def axe_site(site: Path, verbose: bool = False,
             skip: tuple[str, ...] = ()) -> dict[tuple[str, str], list[dict]]:
    """{(page, palette): violations} for every page of the built site."""
    out = {}
    with tempfile.TemporaryDirectory() as prof, rv.serve(site) as base:
        drv = rv.chromium(Path(prof))
        drv.command_executor._client_config.timeout = 900  # the course pack takes minutes
        try:
            for page in rv.pages(site, skip):
                for palette in PALETTES:
                    name = page.relative_to(site).as_posix()
                    t0 = time.monotonic()
                    out[(name, palette)] = axe_page(drv, rv.url_of(base, site, page), palette)
                    if verbose:
                        print(f"  {name} {palette}: {time.monotonic() - t0:.1f} s", flush=True)
        finally:
            drv.quit()
    return out


def summary(results: dict[tuple[str, str], list[dict]]) -> tuple[Counter, Counter]:
    """(nodes per impact, nodes per rule id)."""
    impacts, rules = Counter(), Counter()
    for violations in results.values():
        for v in violations:
            impacts[v["impact"]] += len(v["nodes"])
            rules[f"{v['id']} ({v['impact']})"] += len(v["nodes"])
    return impacts, rules


def vnu(files: list[Path]) -> list[dict]:
    """The Nu Html Checker's errors for ``files`` (HTML and SVG), as its JSON messages."""
    proc = subprocess.run(
        ["java", "-Xss4m", "-jar", str(VNU), "--format", "json", "--exit-zero-always",
         "--also-check-svg", *map(str, files)],
        capture_output=True, text=True, timeout=900, check=False)
    messages = json.loads(proc.stderr or proc.stdout)["messages"]
    return [m for m in messages if m.get("type") == "error"]


def main(argv: list[str]) -> int:
    for arg in argv[1:]:
        if arg.startswith("-"):
            continue
        impacts, rules = summary(axe_site(Path(arg), verbose="-v" in argv,
                                          skip=("print/",) if "--no-print" in argv else ()))
        print(f"{arg}: axe nodes by impact {dict(impacts)}")
        for rule, n in rules.most_common():
            print(f"   {rule}: {n}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
