"""The page's kinematics (``docs/assets/explorer/fourbar-kernel.js``, generated from the sympy
derivations by ``fourbar.content.jskernel``) is current, and gives the package's numbers.

The kernel runs here in Node (no browser needed); ``test_browser.py`` runs the same comparison
through the explorer's contract in Chromium.
"""

from __future__ import annotations

import json
import math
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


COUPLER_RUNNER = """
require(process.argv[1]);
const K = globalThis.FourbarKernel;
const job = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const run = (f) => { try { return f(); } catch (e) { return {error: e.kind || String(e)}; } };
process.stdout.write(JSON.stringify(job.configs.map(c => run(() => K.analyze(c)))));
"""


def _with_points(configs: list[dict], seed: int = 2020) -> list[dict]:
    """Each configuration with a coupler point (u, v) spread over and around the coupler."""
    import random

    rng = random.Random(seed)
    out = []
    for cfg in configs:
        a2 = cfg["a"][1]
        uv = [round(rng.uniform(-1.0, 2.0) * a2, 4), round(rng.uniform(-1.5, 1.5) * a2, 4)]
        out.append({**cfg, "coupler": uv})
    return out


def _expected_coupler(cfg: dict) -> dict:
    from fourbar import Linkage
    from fourbar.commands._common import jsonable
    from fourbar.commands.analyze import extras_dict
    from fourbar.errors import FourbarError
    from fourbar.kinematics.extras import pose_extras

    try:
        ex = pose_extras(Linkage(*cfg["a"]), cfg["theta1"], 1, cfg["mode"], cfg["omega1"],
                         cfg["alpha1"], 0.0, tuple(cfg["coupler"]))
    except FourbarError as exc:
        return {"error": type(exc).__name__}
    return jsonable(extras_dict(ex))["coupler"]  # type: ignore[index]


@pytest.mark.skipif(NODE is None, reason="node is not installed")
def test_kernel_coupler_point_matches_fourbar_analyze_coupler():
    """The generated coupler point (position, velocity, acceleration) against `fourbar
    analyze --coupler U V --json`'s key ``coupler``: the >= 1000 configurations of the
    kinematics check (every Grashof class, both modes, dead centres, toggles, theta1 = 0 and
    180, random rates), each with a random point, to 1e-9 relative (of the vector's own size;
    near a singular pose the tolerance of the rates' check); null where the package has null."""
    configs = _with_points(configurations())
    proc = subprocess.run([NODE, "-e", COUPLER_RUNNER, str(KERNEL)],
                          input=json.dumps({"configs": configs}), capture_output=True,
                          text=True, check=True, timeout=600)
    got = json.loads(proc.stdout)
    bad, checked, nulls = [], 0, 0
    for cfg, g in zip(configs, got, strict=True):
        want = _expected_coupler(cfg)
        if "error" in want or "error" in g:
            assert ("error" in want) == ("error" in g), (cfg, want, g)
            continue
        g = g["coupler"]
        assert g["uv"] == cfg["coupler"]
        rel = tolerance(cfg)
        for key in ("xy", "v", "a"):
            w, x = want[key], g[key]
            if None in w or None in x:
                assert w == x or (None in w and None in x), (cfg, key, w, x)
                nulls += 1
                continue
            scale = math.hypot(*w) + (sum(cfg["a"]) if key == "xy" else 0.0)
            for c in range(2):
                if not abs(x[c] - w[c]) <= rel * scale:
                    bad.append(f"{cfg} {key}[{c}]: {w[c]!r} vs {x[c]!r}")
            checked += 1
    assert bad[:20] == [], f"{len(bad)} differences"
    assert checked >= 3000 and nulls > 0


@pytest.mark.skipif(NODE is None, reason="node is not installed")
def test_kernel_coupler_curve_points_lie_on_the_implicit_curve():
    """Every point of FourbarKernel.couplerCurve lies on `fourbar curve`'s F(x, y) = 0 to 1e-9
    relative (|F| over the sum of its terms' sizes), for one linkage of each class and the
    exact change point; branches: two per range interval (one per mode)."""
    from fourbar import Linkage
    from fourbar.coupler_curve import coupler_curve

    cases = [((2, 4, 5, 6), (2.0, 2.0)), ((5, 6, 8, 2), (3.0, 1.0)), ((4, 6, 2, 5), (3.0, 2.0)),
             ((6, 2, 5, 4), (1.0, -1.0)), ((7, 13, 8, 16), (5.0, 4.0)),
             ((1, 3, 3, 5), (1.0, 1.0))]
    script = ("require(process.argv[1]); const K = globalThis.FourbarKernel;"
              "const job = JSON.parse(require('fs').readFileSync(0, 'utf8'));"
              "process.stdout.write(JSON.stringify("
              "job.map(c => K.couplerCurve(c[0], c[1], 360))));")
    proc = subprocess.run([NODE, "-e", script, str(KERNEL)], input=json.dumps(cases),
                          capture_output=True, text=True, check=True, timeout=600)
    for (a, uv), curve in zip(cases, json.loads(proc.stdout), strict=True):
        lk = Linkage(*a)
        cc = coupler_curve(lk, *uv)
        rom = lk.range_of_motion(1)
        assert len(curve["branches"]) >= 2 * (1 if rom is None else len(rom))
        worst = 0.0
        for br in curve["branches"]:
            for x, y in br["points"]:
                value, scale = cc.evaluate(x, y)
                worst = max(worst, abs(value) / scale)
        assert worst <= 1e-9, (a, uv, worst)
