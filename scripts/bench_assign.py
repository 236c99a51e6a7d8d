"""Time and peak memory of ``fourbar assignment`` for a large class (issue 12, item 8).

Runs the command in a child process (so its peak resident memory is measured alone, with
``getrusage(RUSAGE_CHILDREN)``) and prints one line per run::

    python scripts/bench_assign.py --count 100000 [--set velocity] [--keep DIR]

Not a test: the numbers depend on the machine and its load. The seed is a fixed strong one,
so runs are comparable.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SEED = "fourbar-secret-v1-" + hashlib.sha256(b"bench_assign").hexdigest()


def run_once(count: int, set_name: str, kind: str, out: Path) -> dict:
    seed_file = out.parent / "bench.seed"
    seed_file.write_text(SEED + "\n", encoding="ascii")
    seed_file.chmod(0o600)
    cmd = [sys.executable, "-m", "fourbar", "assignment", "--count", str(count), "--seed-file",
           str(seed_file), "--out", str(out), "--set", set_name, "--kind", kind, "--force",
           "--no-progress"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"bench_assign: the command failed: {p.stderr.strip()}")
    files = sum(1 for _ in (out / "students").iterdir())
    size = sum(f.stat().st_size for f in out.rglob("*") if f.is_file())
    return {"count": count, "set": set_name, "kind": kind, "wall_s": round(wall, 2),
            "cpu_s": round(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime,
                           2),
            "peak_rss_mb": round(after.ru_maxrss / 1024, 1), "sheets": files,
            "output_mb": round(size / 2**20, 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=20000)
    ap.add_argument("--set", default="velocity")
    ap.add_argument("--kind", default="crank-rocker")
    ap.add_argument("--keep", metavar="DIR", help="write the output here and keep it")
    args = ap.parse_args()
    base = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench-assign-"))
    base.mkdir(parents=True, exist_ok=True)
    try:
        res = run_once(args.count, args.set, args.kind, base / "hw")
        with open("/proc/loadavg", encoding="ascii") as f:
            res["loadavg"] = f.read().split()[0]
        print(json.dumps(res))
    finally:
        if not args.keep:
            shutil.rmtree(base, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
