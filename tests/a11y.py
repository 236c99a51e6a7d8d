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
// math_only: every node is an element whose only content is typeset math (see MATH_ONLY)
const mathOnly = (n) => {
  const el = n.target.length === 1 && document.querySelector(n.target[0]);
  if (!el || !el.querySelector('.katex')) return false;
  const bare = el.cloneNode(true);
  bare.querySelectorAll('.katex').forEach(k => k.remove());
  return bare.textContent.trim() === '';
};
axe.run({exclude: [['.katex-html']]}, arguments[0]).then(r => done(r.violations.map(v => ({
  id: v.id, impact: v.impact, math_only: v.nodes.every(mathOnly),
  nodes: v.nodes.map(n => n.target.join(' ') + ' :: ' + (n.failureSummary || '').slice(0, 160))
})))).catch(e => done([{id: 'axe-error', impact: 'critical', nodes: [String(e)]}]));
"""


#: The one finding left, and why: a table header cell whose only content is a formula
#: (Lecture 1's "s + l", the sign tables' "A1"). KaTeX writes each formula twice, MathML for
#: assistive technology (visually hidden) and HTML for the eye (aria-hidden), and axe's
#: best-practice rule empty-table-header (minor) counts neither as text both seen and read,
#: even when the MathML is drawn; a screen reader reads the header's MathML. Allowed for such
#: cells only (checked node by node: ``math_only``).
MATH_ONLY = ("empty-table-header",)


def allowed(v: dict) -> bool:
    """Whether a violation is the known math-only header finding (:data:`MATH_ONLY`)."""
    return v["id"] in MATH_ONLY and v["impact"] == "minor" and bool(v.get("math_only"))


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


def axe_page(driver, url: str, palette: str, rules: dict | None = None) -> list[dict]:
    """axe-core's violations of the page at ``url`` in the given Material palette (every rule
    in the light one, the colour rules in the dark one; ``rules`` switches rules off or on,
    axe's ``{"rules": {id: {"enabled": bool}}}``)."""
    rv.load(driver, url)
    # The dark palette is switched to, and read, with transitions off: blocks below the
    # screen skip rendering (content-visibility: auto), and a skipped block's colour fade does
    # not advance until a reader scrolls to it, where it completes; axe reading it before
    # would report the old palette's colour, which nobody sees. Then every running fade
    # (Material's header, 125-250 ms) must end: half-way through one, axe reports contrasts
    # nobody sees either.
    switch = palette != PALETTES[0]
    if switch:
        driver.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": REDUCED_MOTION})
        driver.execute_script(
            "document.body.setAttribute('data-md-color-scheme', arguments[0]);", palette)
    try:
        driver.set_script_timeout(30)
        driver.execute_async_script(SETTLE)
        driver.execute_script(AXE.read_text(encoding="utf-8"))
        driver.set_script_timeout(900)
        options: dict = {"resultTypes": ["violations"]}
        if switch:
            options["runOnly"] = COLOUR_RULES
        if rules:
            options["rules"] = rules
        return driver.execute_async_script(RUN_AXE, options)
    finally:
        if switch:
            driver.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": []})


#: Reduced motion, asked for as a reader's system does (CSS media feature emulated).
REDUCED_MOTION = [{"name": "prefers-reduced-motion", "value": "reduce"}]

MOTION_JS = """
const moving = [];
const secs = (v) => Math.max(...v.split(',').map(
  s => parseFloat(s) * (s.trim().endsWith('ms') ? 0.001 : 1)));
for (const el of document.querySelectorAll('*')) {
  for (const pseudo of [null, '::before', '::after']) {
    const cs = getComputedStyle(el, pseudo);
    const t = secs(cs.transitionDuration) + secs(cs.transitionDelay);
    const a = cs.animationName !== 'none' ? secs(cs.animationDuration) : 0;
    if (t > 0 || a > 0) moving.push((el.id ? '#' + el.id : el.tagName.toLowerCase() + '.' +
      [...el.classList].join('.')) + (pseudo || '') + ` transition ${t}s animation ${a}s`);
  }
}
const smooth = getComputedStyle(document.documentElement).scrollBehavior === 'smooth';
return {moving: moving.slice(0, 20), count: moving.length, smooth,
        running: document.getAnimations().filter(x => x.playState === 'running').length};
"""


def motion(driver, url: str) -> dict:
    """What still moves on the page at ``url`` with reduced motion asked for: elements (and
    pseudo-elements) with a transition or an animation longer than 0 s, smooth scrolling, and
    animations running after load."""
    driver.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": REDUCED_MOTION})
    try:
        rv.load(driver, url)
        return driver.execute_script(MOTION_JS)
    finally:
        driver.execute_cdp_cmd("Emulation.setEmulatedMedia", {"features": []})


def axe_site(site: Path, verbose: bool = False, skip: tuple[str, ...] = (),
             only: tuple[str, ...] = (), palettes: tuple[str, ...] = PALETTES,
             rules: dict | None = None) -> dict[tuple[str, str], list[dict]]:
    """{(page, palette): violations} for every page of the built site (or the pages whose
    site path starts with one of ``only``)."""
    out = {}
    with tempfile.TemporaryDirectory() as prof, rv.serve(site) as base:
        drv = rv.chromium(Path(prof))
        drv.command_executor._client_config.timeout = 900  # the course pack takes minutes
        try:
            for page in rv.pages(site, skip):
                name = page.relative_to(site).as_posix()
                if only and not name.startswith(only):
                    continue
                for palette in palettes:
                    t0 = time.monotonic()
                    out[(name, palette)] = axe_page(drv, rv.url_of(base, site, page), palette,
                                                    rules)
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
