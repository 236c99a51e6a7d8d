"""The page's kinematics (``docs/assets/explorer/fourbar-kernel.js``, generated from the sympy
derivations by ``fourbar.content.jskernel``) is current, and gives the package's numbers.

The kernel runs here in Node (no browser needed); ``test_browser.py`` runs the same comparison
through the explorer's contract in Chromium.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest
from explorer_configs import (
    configurations,
    differences,
    expected,
    expected_extrema,
    extrema_differences,
    extrema_linkages,
    tolerance,
)

from fourbar import GRASHOF_CLASSES
from fourbar.content import jskernel

ROOT = Path(__file__).resolve().parents[1]
KERNEL = ROOT / jskernel.TARGET
NODE = shutil.which("node")

RUNNER = """
require(process.argv[1]);
const K = globalThis.FourbarKernel;
const job = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const run = (f) => { try { return f(); } catch (e) { return {error: e.kind || String(e)}; } };
const out = {
  analyze: job.configs.map(c => run(() => K.analyze(c))),
  extrema: job.linkages.map(a => run(() => K.extrema(a, 1))),
  grashof: job.linkages.map(a => K.grashof(a)),
  range: job.linkages.map(a => K.range(a)),
};
process.stdout.write(JSON.stringify(out));
"""


def run_kernel(configs: list[dict], linkages: list[list[float]]) -> dict:
    proc = subprocess.run([NODE, "-e", RUNNER, str(KERNEL)], input=json.dumps(
        {"configs": configs, "linkages": linkages}), capture_output=True, text=True, check=True,
        timeout=600)
    return json.loads(proc.stdout)


def test_the_committed_kernel_is_the_generated_one():
    assert jskernel.check(ROOT) is None


def test_a_stale_kernel_is_refused(tmp_path):
    target = tmp_path / jskernel.TARGET
    target.parent.mkdir(parents=True)
    assert "missing" in jskernel.check(tmp_path)
    target.write_text(jskernel.generate().replace("Math.sin", "Math.cos", 1), encoding="utf-8")
    assert "stale" in jskernel.check(tmp_path)
    assert jskernel.main(["--check", str(tmp_path)]) == 1
    jskernel.main([str(tmp_path)])
    assert jskernel.check(tmp_path) is None


def test_the_kernel_names_no_number_by_hand():
    """Tolerances and tables come from the package (the generated constant table)."""
    text = KERNEL.read_text(encoding="utf-8")
    for name in ("FLAT_TOL", "REST_TOL", "PARALLEL_TOL", "SHORT_BASE", "REL_TOL"):
        assert f'"{name}": ' in text
    assert "fetch(" not in text and "XMLHttpRequest" not in text


@pytest.mark.skipif(NODE is None, reason="node is not installed")
def test_kernel_matches_fourbar_analyze_and_extrema():
    """At least 1000 configurations (every Grashof class, both modes, theta1 = 0 and 180, dead
    centres and toggles) to 1e-9; the extrema of 100 random linkages to 1e-6 deg."""
    configs = configurations()
    assert len(configs) >= 1000
    linkages = extrema_linkages(100)
    got = run_kernel(configs, linkages)
    bad, worst = [], 0.0
    for cfg, g in zip(configs, got["analyze"], strict=True):
        diffs, w = differences(expected(cfg), g, tolerance(cfg))
        worst = max(worst, w)
        bad += [f"{cfg}: {d}" for d in diffs]
    assert bad[:20] == [], f"{len(bad)} differences"
    classes = {json.dumps(c["a"]) for c in configs}
    assert len(classes) >= 6 * 3
    flagged = {f for g in got["analyze"] if "flags" in g for f in g["flags"]}
    assert {"dead-centre", "change-point"} <= flagged
    bad = []
    for a, g in zip(linkages, got["extrema"], strict=True):
        diffs, _ = extrema_differences(expected_extrema(a), g)
        bad += [f"{a}: {d}" for d in diffs]
    assert bad[:20] == [], f"{len(bad)} differences"
    from fourbar import Linkage
    for a, cls, rom in zip(linkages, got["grashof"], got["range"], strict=True):
        lk = Linkage(*a)
        assert cls == lk.grashof and cls in GRASHOF_CLASSES
        want = lk.range_of_motion(1)
        assert (rom is None) == (want is None)
        if want is not None:
            assert len(rom) == len(want)
            for (lo, hi), (glo, ghi) in zip(want, rom, strict=True):
                assert abs(glo - lo) <= 1e-12 * 180 and abs(ghi - hi) <= 1e-12 * 180
