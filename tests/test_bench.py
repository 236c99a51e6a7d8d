"""Smoke test of scripts/bench.py: it runs, its JSON has the documented shape, and every
contender it timed agreed with the hand-written closed form first. No timing asserts (the
machine is shared); the optional peers (the ``bench`` extra) are skipped when not installed."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "scripts" / "bench.py"
PEERS = {"mechanism": "mechanism", "pylinkage": "pylinkage"}


def run_bench(*args: str) -> dict:
    p = subprocess.run([sys.executable, str(BENCH), "--quick", "--json", "--reps", "1", *args],
                       capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


@pytest.fixture(scope="module")
def core() -> dict:
    """The parts that need no optional package: fourbar and the closed form, extrema."""
    return run_bench("--no-peers", "--parts", "kernel,extrema")


def test_kernel_json_shape_and_rates(core):
    k = core["kernel"]
    assert set(k) == {"fourbar", "numpy_closed_form", "mechanism", "pylinkage"}
    assert k["fourbar"] > 0 and k["numpy_closed_form"] > 0
    assert k["mechanism"] is None and k["pylinkage"] is None
    skipped = core["kernel_details"]["skipped"]
    assert "disabled" in skipped["mechanism"] and "disabled" in skipped["pylinkage"]
    m = core["machine"]
    assert m["nproc"] >= 1 and m["numpy"]


def test_closed_form_is_right(core):
    # Table I of the paper (a = 5, 6, 8, 2 at theta1 = 45 deg, printed to 4 decimals) and
    # finite differences of the closed form's own positions.
    cf = core["kernel_details"]["closed_form_checks"]
    assert cf["table_I_max_abs_deg"] < 1e-4
    assert cf["fd_velocity_max_rel"] < 1e-6
    assert cf["fd_acceleration_max_rel"] < 1e-4


def test_fourbar_agrees_with_closed_form(core):
    d = core["kernel_details"]["agreement_vs_closed_form"]["fourbar"]
    assert d["theta4_rad"] < 1e-9 and d["omega4_rel"] < 1e-9 and d["alpha4_rel"] < 1e-9


def test_extrema_match_dense_grid(core):
    for lk, e in core["extrema"].items():
        assert e["agree"], lk
        for mode in e["comparison"].values():
            for c in mode.values():
                assert c["count_poly"] > 0 and c["max_dtheta1_deg"] < 1e-4


def test_bad_part_is_one_line_exit_2():
    p = subprocess.run([sys.executable, str(BENCH), "--parts", "nonsense"], capture_output=True,
                       text=True, cwd=ROOT, timeout=60)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr


@pytest.fixture(scope="module")
def with_peers() -> dict:
    if all(importlib.util.find_spec(m) is None for m in PEERS.values()):
        pytest.skip("no peer installed (optional: pip install -e '.[bench]')")
    return run_bench("--parts", "kernel")


@pytest.mark.parametrize("peer", sorted(PEERS))
def test_peer_agrees_when_installed(peer, with_peers):
    if importlib.util.find_spec(PEERS[peer]) is None:
        pytest.skip(f"{peer} not installed (optional: pip install -e '.[bench]')")
    res = with_peers
    details = res["kernel_details"]
    assert peer not in details["skipped"], details["skipped"].get(peer)
    d = details["agreement_vs_closed_form"][peer]
    assert d["theta4_rad"] < 1e-6 and d["omega4_rel"] < 1e-6 and d["alpha4_rel"] < 1e-6
    assert res["kernel"][peer] > 0


def test_every_part_carries_the_load_and_the_targets_are_judged(core):
    """Issue 21: each measurement comes with the load average, and the targets are reported
    (met or not) from the run's own ratios: no timing is asserted here."""
    assert set(core["load"]) == {"kernel", "extrema"}
    for v in core["load"].values():
        assert set(v) == {"before", "after"}
    names = [t["target"] for t in core["targets"]]
    assert any("10^6 kernel" in n for n in names)
    for t in core["targets"]:
        assert isinstance(t["met"], bool) and t["bound"][:2] in ("<=", ">=")


def test_targets_are_read_from_the_results():
    import importlib.util

    spec = importlib.util.spec_from_file_location("bench_mod", BENCH)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    res = {"latency": {"analyze_over_baseline": 2.5, "sweep1_over_baseline": 12.0},
           "site": {"cold_over_warm": 5.0}}
    got = {t["target"]: t["met"] for t in bench.targets(res)}
    assert got == {"analyze per call / plain-Python baseline": True,
                   "one-angle sweep / plain-Python baseline": False,
                   "cold strict build / warm strict build (wall)": True}


def test_the_readme_table_is_printed_from_a_run(core, tmp_path):
    """``--markdown`` turns a run's JSON into the README's table (nothing typed by hand)."""
    import json

    path = tmp_path / "run.json"
    path.write_text(json.dumps(core), encoding="utf-8")
    p = subprocess.run([sys.executable, str(BENCH), "--markdown", str(path)],
                       capture_output=True, text=True, check=True)
    lines = p.stdout.strip().splitlines()
    assert lines[0] == "| figure | measured | target |"
    assert any("10^6 kernel" in line and "(load " in line for line in lines)
    bad = subprocess.run([sys.executable, str(BENCH), "--markdown", str(tmp_path / "no.json")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1


def test_kernel_reports_cpu_beside_wall(core):
    """Issue 21: the kernel's ratios in CPU time beside the wall-clock ones (the machine is
    shared: wall time also counts waiting for a core), from the same interleaved repetitions."""
    k = core["kernel_details"]
    assert set(k["repetition_cpu_seconds"]) == set(k["repetition_seconds"])
    for name, cpu in k["repetition_cpu_seconds"].items():
        assert len(cpu) == len(k["repetition_seconds"][name]) and all(c >= 0 for c in cpu)
    assert k["rates_cpu"]["fourbar"] > 0 and k["rates_cpu"]["numpy_closed_form"] > 0
    assert k["fourbar_over_cpu"]["fourbar"] == 1.0
    names = [t["target"] for t in core["targets"]]
    assert any("10^6 kernel" in n and "CPU" in n and "round-robin" in n for n in names)


def test_the_cold_build_target_is_judged_in_cpu_too():
    import importlib.util

    spec = importlib.util.spec_from_file_location("bench_mod", BENCH)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    got = {t["target"]: t["met"] for t in bench.targets(
        {"site": {"cold_over_warm": 4.8, "cold_over_warm_cpu": 8.0}})}
    assert got == {"cold strict build / warm strict build (wall)": True,
                   "cold strict build / warm strict build (CPU)": False}
