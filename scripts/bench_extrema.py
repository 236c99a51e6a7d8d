"""Latency of ``fourbar.extrema`` over many random linkages of every Grashof class.

Issue 13 asks every call to take under 50 ms median and under 0.5 s worst, whatever the BLAS
threading, so the BLAS threads are left at their default here. :func:`bench_extrema_latency`
is the part for ``scripts/bench.py``; run alone:

    python scripts/bench_extrema.py [--count 1000] [--seed 0] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fourbar import Linkage  # noqa: E402
from fourbar.extrema import extrema  # noqa: E402
from fourbar.linkage import GRASHOF_CLASSES as GRASHOF  # noqa: E402


def random_linkages(count: int, seed: int = 0) -> list[Linkage]:
    """count linkages, as many of each Grashof class as the count allows: lengths log-uniform
    over two decades, plus change-point linkages (s + l = p + q) and parallelograms and kites
    among them."""
    rng = np.random.default_rng(seed)
    per = math.ceil(count / len(GRASHOF))
    found: dict[str, list[Linkage]] = {g: [] for g in GRASHOF}
    while min(len(v) for v in found.values()) < per:
        if len(found["change-point"]) < per and rng.random() < 0.2:
            s, p, q = sorted(10 ** rng.uniform(0, 2, 3))
            a = [s, p, q, p + q - s]
            if rng.random() < 0.2:  # a parallelogram or a kite
                a = [s, q, s, q] if rng.random() < 0.5 else [s, s, q, q]
            rng.shuffle(a)
        else:
            a = list(10 ** rng.uniform(0, 2, 4))
        try:
            lk = Linkage(*a)
        except ValueError:
            continue
        if len(found[lk.grashof]) < per:
            found[lk.grashof].append(lk)
    mixed = [lk for group in zip(*found.values(), strict=True) for lk in group]
    return mixed[:count]


def bench_extrema_latency(count: int = 1000, seed: int = 0) -> dict:
    """Median, 99th percentile and worst wall time of one ``extrema`` call (both modes), per
    class and overall, with the BLAS threads at their default."""
    lks = random_linkages(count, seed)
    extrema(Linkage(5, 6, 8, 2), omega1=10.0)  # warm-up: imports, first calls
    times: dict[str, list[float]] = {g: [] for g in GRASHOF}
    cpu: list[float] = []
    worst = (0.0, None)
    for lk in lks:
        c0, t0 = time.process_time(), time.perf_counter()
        extrema(lk, omega1=10.0)
        dt = time.perf_counter() - t0
        cpu.append(time.process_time() - c0)
        times[lk.grashof].append(dt)
        if dt > worst[0]:
            worst = (dt, list(lk.a))
    every = [t for ts in times.values() for t in ts]

    def summary(ts: list[float]) -> dict:
        ts = sorted(ts)
        return {"count": len(ts), "median_ms": 1e3 * statistics.median(ts),
                "p99_ms": 1e3 * ts[min(len(ts) - 1, int(0.99 * len(ts)))],
                "worst_ms": 1e3 * ts[-1]}

    cpu.sort()
    return {"linkages": len(lks), "seed": seed, **summary(every),
            "worst_linkage": worst[1],
            # CPU time of this process: what the wall time would be on an idle machine
            "cpu_median_ms": 1e3 * statistics.median(cpu), "cpu_worst_ms": 1e3 * cpu[-1],
            "per_class": {g: summary(ts) for g, ts in times.items() if ts}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    res = bench_extrema_latency(args.count, args.seed)
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    print(f"extrema over {res['linkages']} random linkages: median {res['median_ms']:.1f} ms, "
          f"p99 {res['p99_ms']:.1f} ms, worst {res['worst_ms']:.1f} ms ({res['worst_linkage']}); "
          f"CPU median {res['cpu_median_ms']:.1f} ms, worst {res['cpu_worst_ms']:.1f} ms")
    for g, s in res["per_class"].items():
        print(f"  {g:14s} n={s['count']:4d}  median {s['median_ms']:6.1f} ms  "
              f"p99 {s['p99_ms']:6.1f} ms  worst {s['worst_ms']:6.1f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
