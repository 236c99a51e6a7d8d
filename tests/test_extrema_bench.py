"""The extrema latency benchmark (scripts/bench_extrema.py) runs and reports what issue 13 asks:
median and worst time over random linkages of every Grashof class (no timing is asserted)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from fourbar.linkage import GRASHOF_CLASSES

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "bench_extrema.py"


def _module():
    spec = importlib.util.spec_from_file_location("bench_extrema", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_random_linkages_cover_every_class_and_the_special_ones():
    lks = _module().random_linkages(120, seed=0)
    assert len(lks) == 120
    assert {lk.grashof for lk in lks} == set(GRASHOF_CLASSES)
    assert all(lk.grashof == g for lk, g in zip(lks, GRASHOF_CLASSES * 20, strict=True))


def test_latency_report_shape():
    res = _module().bench_extrema_latency(count=12, seed=1)
    assert res["linkages"] == res["count"] == 12
    assert 0 < res["median_ms"] <= res["p99_ms"] <= res["worst_ms"]
    assert 0 < res["cpu_median_ms"] <= res["cpu_worst_ms"]
    assert set(res["per_class"]) == set(GRASHOF_CLASSES)
    assert sum(c["count"] for c in res["per_class"].values()) == 12
