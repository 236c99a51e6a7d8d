#!/usr/bin/env python3
"""Side-by-side benchmark of fourbar against the tools a user could pick instead.

One process run, the same work for everybody: a full revolution of the drag-link
a = (5, 6, 8, 2) driven at theta1' = 10 rad/s (theta1'' = 0), assembly mode "minus", with the
positions, velocities and accelerations of every joint. Rates are configurations per second,
the median of several repetitions; on a shared machine trust the ratios more than the rates.

Contenders (the peers are optional: ``pip install -e '.[bench]'``):

* ``fourbar``            -- ``fourbar.sweep(..., degrees_out=False)``, the documented vectorized
  call;
* ``numpy_closed_form``  -- a hand-written numpy closed form of the same work, written here and
  independent of fourbar's code (the practical limit of numpy on this machine);
* ``mechanism``          -- the ``mechanism`` package: three ``scipy.optimize.fsolve`` calls per
  configuration; timed on a subset of the angles;
* ``pylinkage``          -- ``pylinkage``'s numba path, ``Linkage.step_fast_with_kinematics``.

Before any timing every contender must agree with the closed form on theta4, theta4' and
theta4'' at a few angles (each peer's output is converted to the paper's conventions first):
a fast wrong answer does not count. The closed form itself is checked against the paper's
Table I and against finite differences of its own positions.

The same run measures the other figures the issues name: extrema per linkage (polynomial roots,
``fourbar.extrema``) against a dense-grid search that must find the same extrema; the symbolic
derivations cold (fresh process) and warm; the site build cold, warm and plain (full runs only,
in a temporary copy of the book); 1000-student assignment generation. Parts whose code does not
exist yet are reported as "not available".

Usage::

    python scripts/bench.py            # everything, human-readable table
    python scripts/bench.py --quick    # under 30 s (smaller sizes, no site build/assignments)
    python scripts/bench.py --json     # one JSON object on stdout
    python scripts/bench.py --parts kernel,extrema --no-peers

Environment: on some processors this workplace sets OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE,
which slow a current numpy's BLAS. The kernel is element-wise (no BLAS) and is unaffected; the
JSON records whether they were set. To benchmark without them, unset both in that command only.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

A = (5.0, 6.0, 8.0, 2.0)
OMEGA = 10.0
CHECK_DEG = (0.0, 45.0, 100.0, 200.0, 300.0)
PARTS = ("kernel", "latency", "extrema", "symbolic", "site", "assignment", "profile")
TWO_PI = 2.0 * math.pi

#: Hook point for parts added later (build times, extrema latency, assignments per student):
#: ``EXTRA_PARTS["name"] = fn(quick: bool, reps: int) -> dict``; ``--parts name`` runs it and
#: its dict lands under ``res["name"]`` in the JSON (the text report prints it as key=value).
EXTRA_PARTS: dict[str, Callable[[bool, int], dict]] = {}


def _extrema_latency(quick: bool, reps: int) -> dict:
    """Issue 13.4: extrema median and worst time over random linkages of every class."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_extrema import bench_extrema_latency

    return bench_extrema_latency(count=200 if quick else 1000)


def _assignment_scale(quick: bool, reps: int) -> dict:
    """Issue 12.8: wall time, CPU time and peak memory of a large class (a child process)."""
    import tempfile

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_assign import run_once

    with tempfile.TemporaryDirectory() as tmp:
        res = run_once(2000 if quick else ASSIGN_STUDENTS, "velocity", "crank-rocker",
                       Path(tmp) / "out")
    res["wall_ms_per_student"] = 1e3 * res["wall_s"] / res["count"]
    res["cpu_ms_per_student"] = 1e3 * res["cpu_s"] / res["count"]
    return res


#: Class size of the assignment part in a full run (``--students``; the README's 10^5 figure
#: is ``python scripts/bench_assign.py --count 100000``).
ASSIGN_STUDENTS = 10_000


EXTRA_PARTS["extrema_latency"] = _extrema_latency
EXTRA_PARTS["assignment_scale"] = _assignment_scale


def _explorer(quick: bool, reps: int) -> dict:
    """Issue 17: the explorer page's weight, load to interactive (phone), drag frame rate."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_explorer import bench_explorer

    return bench_explorer(quick=quick)


EXTRA_PARTS["explorer"] = _explorer

# ----------------------------------------------------------------------------------------------
# The hand-written closed form (independent of fourbar's code)
# ----------------------------------------------------------------------------------------------


def closed_form(a, t1, omega1=OMEGA, alpha1=0.0, side=1.0):
    """theta, theta', theta'' (N, 4), radians, of the 4R driven at theta1 = t1.

    B = P12, C = P23, D = P34 = (a4, 0). C is the apex over the diagonal B->D with |BC| = a2,
    |CD| = a3; ``side=+1`` puts it left of B->D, which makes P12-P23-P34 clockwise: the
    "minus" mode. Rates come from the loop b + u = r (b = B, u = C - B, r = C - D) and its
    derivatives, dotted with u and r to eliminate one unknown each (no trig after the angles).
    """
    a1, a2, a3, a4 = a
    bx = a1 * np.cos(t1)
    by = a1 * np.sin(t1)
    dx = a4 - bx
    dy = -by
    d2 = dx * dx + dy * dy
    k = (a2 * a2 - a3 * a3 + d2) / (2.0 * d2)
    g = side * np.sqrt(a2 * a2 / d2 - k * k)
    ux = k * dx - g * dy  # u = C - B = k d + g * (left normal of d)
    uy = k * dy + g * dx
    rx = bx + ux - a4  # r = C - D
    ry = by + uy
    psi2 = np.arctan2(uy, ux)
    psi4 = np.arctan2(ry, rx)
    den = ux * ry - uy * rx  # u x r
    w1 = omega1
    w4 = w1 * (ux * by - uy * bx) / den  # (u x b) / (u x r)
    w2 = w1 * (rx * by - ry * bx) / den  # (r x b) / (u x r)
    # b'' + u'' = r''  =>  alpha2 perp(u) - alpha4 perp(r) = q
    qx = alpha1 * by + w1 * w1 * bx + w2 * w2 * ux - w4 * w4 * rx
    qy = -alpha1 * bx + w1 * w1 * by + w2 * w2 * uy - w4 * w4 * ry
    al4 = (qx * ux + qy * uy) / den
    al2 = (qx * rx + qy * ry) / den
    n = np.shape(t1)[0]
    th = np.empty((n, 4))
    th[:, 0] = t1
    th[:, 1] = psi2 - t1
    th[:, 2] = psi4 - psi2 + math.pi
    th[:, 3] = psi4
    th -= TWO_PI * np.floor(th / TWO_PI)
    om = np.empty((n, 4))
    om[:, 0] = w1
    om[:, 1] = w2 - w1
    om[:, 2] = w4 - w2
    om[:, 3] = w4
    ac = np.empty((n, 4))
    ac[:, 0] = alpha1
    ac[:, 1] = al2 - alpha1
    ac[:, 2] = al4 - al2
    ac[:, 3] = al4
    return th, om, ac


def closed_form_one(a, t1, omega1=OMEGA, alpha1=0.0, side=1.0):
    """The plain-Python baseline for one configuration (floats and :mod:`math`, independent of
    fourbar's code): what ``fourbar.analyze`` returns, computed the shortest way. Angles,
    rates and accelerations as :func:`closed_form`; the six instant centres by intersecting the
    lines directly (P13 on the ground line y = 0, P24 where P14-P12 meets P34-P23); the twelve
    ratios theta_i'/theta_j'. Returns (theta, omega, alpha, icv, ratios)."""
    a1, a2, a3, a4 = a
    bx, by = a1 * math.cos(t1), a1 * math.sin(t1)
    dx, dy = a4 - bx, -by
    d2 = dx * dx + dy * dy
    k = (a2 * a2 - a3 * a3 + d2) / (2.0 * d2)
    g = side * math.sqrt(a2 * a2 / d2 - k * k)
    ux, uy = k * dx - g * dy, k * dy + g * dx
    rx, ry = bx + ux - a4, by + uy
    psi2, psi4 = math.atan2(uy, ux), math.atan2(ry, rx)
    den = ux * ry - uy * rx
    w1 = omega1
    w4 = w1 * (ux * by - uy * bx) / den
    w2 = w1 * (rx * by - ry * bx) / den
    qx = alpha1 * by + w1 * w1 * bx + w2 * w2 * ux - w4 * w4 * rx
    qy = -alpha1 * bx + w1 * w1 * by + w2 * w2 * uy - w4 * w4 * ry
    al4, al2 = (qx * ux + qy * uy) / den, (qx * rx + qy * ry) / den
    th = [x % TWO_PI for x in (t1, psi2 - t1, psi4 - psi2 + math.pi, psi4)]
    om = [w1, w2 - w1, w4 - w2, w4]
    ac = [alpha1, al2 - alpha1, al4 - al2, al4]
    cx, cy = bx + ux, by + uy
    p13 = (bx - by * ux / uy, 0.0) if uy != 0.0 else None
    cr = bx * ry - by * rx  # P24 = t b with t = (D x r) / (b x r)
    p24 = ((a4 * ry) / cr * bx, (a4 * ry) / cr * by) if cr != 0.0 else None
    icv = {"P12": (bx, by), "P13": p13, "P14": (0.0, 0.0), "P23": (cx, cy), "P24": p24,
           "P34": (a4, 0.0)}
    ratios = {(i, j): om[i - 1] / om[j - 1] if om[j - 1] else math.inf
              for i in range(1, 5) for j in range(1, 5) if i != j}
    return th, om, ac, icv, ratios


BLOCK = 4096


def closed_form_blocked(a, t1, omega1=OMEGA, alpha1=0.0, side=1.0, block=BLOCK):
    """:func:`closed_form` evaluated in blocks of ``block`` angles into preallocated outputs.

    Same arithmetic; the temporaries of a block stay in cache and their memory is reused, which
    on this machine is worth about 2-3x at a million configurations (see the profile part)."""
    n = np.shape(t1)[0]
    th, om, ac = np.empty((n, 4)), np.empty((n, 4)), np.empty((n, 4))
    for i in range(0, n, block):
        j = min(i + block, n)
        th[i:j], om[i:j], ac[i:j] = closed_form(a, t1[i:j], omega1, alpha1, side)
    return th, om, ac


def check_closed_form() -> dict:
    """The closed form against Table I (theta2..4 at theta1 = 45 deg) and finite differences."""
    th, om, ac = closed_form(A, np.radians([45.0]))
    table1 = np.array([308.0304, 207.5141, 20.5445])
    err_t1 = float(np.max(np.abs(np.degrees(th[0, 1:]) - table1)))
    # finite differences in time at constant theta1' (theta1 = omega t)
    h = 1e-5
    t = np.radians(np.array(CHECK_DEG))
    tp, _, _ = closed_form(A, t + OMEGA * h)
    tm, _, _ = closed_form(A, t - OMEGA * h)
    t0, om0, ac0 = closed_form(A, t)

    def wrap(x):
        return (x + math.pi) % TWO_PI - math.pi

    fd_w = wrap(tp - tm) / (2 * h)
    fd_a = (wrap(tp - t0) - wrap(t0 - tm)) / (h * h)
    return {
        "table_I_max_abs_deg": err_t1,
        "fd_velocity_max_rel": float(np.max(np.abs(fd_w - om0)) / np.max(np.abs(om0))),
        "fd_acceleration_max_rel": float(np.max(np.abs(fd_a - ac0)) / np.max(np.abs(ac0))),
    }


# ----------------------------------------------------------------------------------------------
# Contenders: each returns (theta4, theta4', theta4'') in radians at driver angles t (radians)
# and a timed callable doing the full work for n configurations
# ----------------------------------------------------------------------------------------------


def fourbar_runner():
    from fourbar import Linkage, sweep

    lk = Linkage(*A)

    def work(n):
        deg = np.linspace(0.0, 360.0, n, endpoint=False)
        return lambda: sweep(lk, deg, driver=1, mode="minus", omega=OMEGA, alpha=0.0,
                             degrees_out=False)

    def values(t):
        sw = sweep(lk, np.degrees(t), omega=OMEGA, alpha=0.0, degrees_out=False)
        return sw.theta[:, 3], sw.omega[:, 3], sw.alpha[:, 3]

    return work, values


def numpy_runner(blocked=True):
    cf = closed_form_blocked if blocked else closed_form

    def work(n):
        t = np.linspace(0.0, TWO_PI, n, endpoint=False)
        return lambda: cf(A, t)

    def values(t):
        th, om, ac = cf(A, t)
        return th[:, 3], om[:, 3], ac[:, 3]

    return work, values


def numpy_unblocked_runner():
    return numpy_runner(blocked=False)


def mechanism_runner():
    """The `mechanism` package: vectors a (P14->P12), b (P12->P23), c (P34->P23), d (ground)."""
    import warnings

    import matplotlib

    matplotlib.use("Agg")
    from mechanism import Mechanism, Vector, get_joints

    a1, a2, a3, a4 = A

    def build(t):
        O, B, C, D = get_joints("O B C D")
        va = Vector((O, B), r=a1)
        vb = Vector((B, C), r=a2)
        vc = Vector((D, C), r=a3)
        vd = Vector((O, D), r=a4, theta=0, style="ground")

        def loops(x, i):
            return va(i) + vb(x[0]) - vc(x[1]) - vd()

        th0, _, _ = closed_form(A, t[:1])  # a starting guess on the "minus" branch
        guess_pos = np.array([th0[0, 0] + th0[0, 1], th0[0, 3]])
        mech = Mechanism(vectors=(va, vb, vc, vd), origin=O, loops=loops, pos=t,
                         vel=np.full(t.shape, OMEGA), acc=np.zeros(t.shape),
                         guess=(guess_pos, np.zeros(2), np.zeros(2)))
        return mech, vc

    def run(mech):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            mech.iterate()

    def work(n):
        t = np.linspace(0.0, TWO_PI, n, endpoint=False)
        mech, vc = build(t)
        run(mech)  # once untimed, to check that the march stayed on the "minus" branch
        ref = closed_form(A, t)[0][:, 3]
        if np.max(angdiff(vc.pos.thetas, ref)) > 1e-6:
            raise RuntimeError(f"mechanism left the branch with {n} steps per revolution")
        return lambda: run(mech)

    def values(t):
        # fsolve continues from the previous solution: march in one-degree steps so that it
        # stays on the branch, and pick the check angles out of the march
        grid = np.radians(np.arange(360.0))
        mech, vc = build(grid)
        run(mech)
        idx = _grid_index(t, 360)
        return vc.pos.thetas[idx], vc.vel.omegas[idx], vc.acc.alphas[idx]

    return work, values


def pylinkage_runner():
    """pylinkage's numba path. Its crank advances ``angular_velocity`` rad per step and the dyad
    keeps the intersection nearest its previous position, so a start on the "minus" pose stays
    on that branch; joint velocities/accelerations come from ``set_input_velocity``."""
    from pylinkage.actuators import Crank
    from pylinkage.components import Ground
    from pylinkage.dyads import RRRDyad
    from pylinkage.simulation import Linkage as PLinkage

    a1, a2, a3, a4 = A

    def build(n):
        step = TWO_PI / n
        th0, _, _ = closed_form(A, np.array([-step]))
        cx = a4 + a3 * math.cos(th0[0, 3])
        cy = a3 * math.sin(th0[0, 3])
        o1 = Ground(0.0, 0.0, name="P14")
        o2 = Ground(a4, 0.0, name="P34")
        crank = Crank(anchor=o1, radius=a1, angular_velocity=step, initial_angle=-step,
                      name="P12")
        rocker = RRRDyad(crank.output, o2, distance1=a2, distance2=a3, x=cx, y=cy, name="P23")
        lk = PLinkage([o1, o2, crank, rocker], name="drag-link")
        lk.set_input_velocity(crank, omega=OMEGA, alpha=0.0)
        lk.compile()
        return lk, [o1, o2, crank, rocker]

    def run(lk, start, n):
        lk.set_coords(start)  # every repetition starts from the same pose
        return lk.step_fast_with_kinematics(iterations=n)

    def work(n):
        lk, comps = build(n)
        start = [c.position for c in comps]
        run(lk, start, min(n, 16))  # numba compile / cache load outside the timing
        return lambda: run(lk, start, n)

    def values(t):
        # step the grid of one-degree steps and pick the check angles out of it
        n = 360
        lk, comps = build(n)
        pos, vel, acc = run(lk, [c.position for c in comps], n)
        idx = _grid_index(t, n)
        r = pos[idx, 3] - np.array([a4, 0.0])
        v, ac = vel[idx, 3], acc[idx, 3]
        rr = r[:, 0] ** 2 + r[:, 1] ** 2
        t4 = np.arctan2(r[:, 1], r[:, 0])
        w4 = (r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0]) / rr  # omega = (r x v) / |r|^2
        al4 = (r[:, 0] * ac[:, 1] - r[:, 1] * ac[:, 0]) / rr  # tangential part: alpha |r|^2
        return t4, w4, al4

    return work, values


def _grid_index(t, n=360):
    """Indices of the angles t (radians, whole degrees) in a grid of one-degree steps from 0."""
    idx = np.rint(np.degrees(t)).astype(int) % n
    if not np.allclose(np.degrees(t) % 360.0, idx):
        raise ValueError("check angles must be whole degrees")
    return idx


PEERS = {
    "mechanism": ("mechanism", mechanism_runner),
    "pylinkage": ("pylinkage", pylinkage_runner),
}


def angdiff(x, y):
    return np.abs((np.asarray(x) - np.asarray(y) + math.pi) % TWO_PI - math.pi)


def bench_kernel(quick: bool, peers: bool, reps: int) -> dict:
    n = 200_000 if quick else 1_000_000
    n_mech = 90 if quick else 360  # a full revolution in 4 or 1 degree steps
    contenders = {"fourbar": fourbar_runner, "numpy_closed_form": numpy_runner,
                  "numpy_closed_form_unblocked": numpy_unblocked_runner}
    skipped = {}
    for name, (module, runner) in PEERS.items():
        if not peers:
            skipped[name] = "peers disabled (--no-peers)"
        elif importlib.util.find_spec(module) is None:
            skipped[name] = f"{module} not installed (pip install -e '.[bench]')"
        else:
            contenders[name] = runner
    t = np.radians(np.array(CHECK_DEG))
    ref = closed_form(A, t)
    ref = (ref[0][:, 3], ref[1][:, 3], ref[2][:, 3])
    agree, rates, sizes, raw, failed = {}, {}, {}, {}, {}
    timed: dict[str, tuple[Callable[[], object], int]] = {}
    for name, runner in contenders.items():
        try:
            work, values = runner()
            got = values(t)
        except Exception as exc:  # a peer that breaks is reported, not fatal
            skipped[name] = f"failed: {type(exc).__name__}: {exc}"
            continue
        d = {
            "theta4_rad": float(np.max(angdiff(got[0], ref[0]))),
            "omega4_rel": float(np.max(np.abs(got[1] - ref[1])) / np.max(np.abs(ref[1]))),
            "alpha4_rel": float(np.max(np.abs(got[2] - ref[2])) / np.max(np.abs(ref[2]))),
        }
        agree[name] = d
        if max(d.values()) > 1e-6:
            failed[name] = "disagrees with the closed form: not timed"
            continue
        m = n_mech if name == "mechanism" else n
        try:
            fn = work(m)
            fn()  # warm-up
        except Exception as exc:
            skipped[name] = f"failed: {type(exc).__name__}: {exc}"
            continue
        timed[name] = (fn, m)
        sizes[name] = m
    # Repetitions interleaved round-robin, so that a change in the machine's load touches every
    # contender alike (timing them one after another lets the load decide the ratios).
    # Wall and CPU seconds of each repetition side by side: on a shared machine the wall
    # clock also counts the time the process waited for a core, CPU time does not.
    times: dict[str, list[float]] = {k: [] for k in timed}
    cpu: dict[str, list[float]] = {k: [] for k in timed}
    for rep in range(reps):
        for name, (fn, _) in timed.items():
            if name == "mechanism" and rep >= 3:
                continue  # the slow per-configuration solver: three repetitions are enough
            t0, c0 = time.perf_counter(), time.process_time()
            fn()
            times[name].append(time.perf_counter() - t0)
            cpu[name].append(time.process_time() - c0)
    rates_cpu = {}
    for name, (_, m) in timed.items():
        rates[name], raw[name] = m / statistics.median(times[name]), times[name]
        c = statistics.median(cpu[name])
        rates_cpu[name] = m / c if c > 0 else None
    skipped.update(failed)
    base = rates.get("fourbar")
    ratios = {k: (base / v if base and v else None) for k, v in rates.items()}
    base_cpu = rates_cpu.get("fourbar")
    ratios_cpu = {k: (base_cpu / v if base_cpu and v else None) for k, v in rates_cpu.items()}
    return {
        "rates": {k: rates.get(k) for k in ("fourbar", "numpy_closed_form", "mechanism",
                                            "pylinkage")},
        "rates_extra": {"numpy_closed_form_unblocked": rates.get("numpy_closed_form_unblocked")},
        "fourbar_over": ratios,
        "rates_cpu": {k: rates_cpu.get(k) for k in ("fourbar", "numpy_closed_form",
                                                    "mechanism", "pylinkage")},
        "fourbar_over_cpu": ratios_cpu,
        "configurations": sizes,
        "repetition_seconds": raw,
        "repetition_cpu_seconds": cpu,
        "agreement_vs_closed_form": agree,
        "check_angles_deg": list(CHECK_DEG),
        "closed_form_checks": check_closed_form(),
        "skipped": skipped,
    }


# ----------------------------------------------------------------------------------------------
# Extrema: polynomial roots (fourbar.extrema) against a dense grid
# ----------------------------------------------------------------------------------------------

EXTREMA_LINKAGES = ((5.0, 6.0, 8.0, 2.0), (7.0, 13.0, 8.0, 16.0))


def _refine_extrema(t, y):
    """Interior local extrema of samples y(t) on a uniform periodic grid, refined by a parabola
    through the three samples around each; returns (t*, y*, kind)."""
    ym, yp = np.roll(y, 1), np.roll(y, -1)
    ok = np.isfinite(ym) & np.isfinite(y) & np.isfinite(yp)
    is_max = ok & (y > ym) & (y >= yp)
    is_min = ok & (y < ym) & (y <= yp)
    h = t[1] - t[0]
    out = []
    for i in np.nonzero(is_max | is_min)[0]:
        c2 = ym[i] - 2 * y[i] + yp[i]
        s = 0.5 * (ym[i] - yp[i]) / c2 if c2 != 0 else 0.0
        out.append((t[i] + s * h, y[i] - 0.25 * (ym[i] - yp[i]) * s,
                    "max" if is_max[i] else "min"))
    return out


def _sign_roots(t, f):
    """Zeros of f(t) on a periodic grid by linear interpolation between samples of opposite sign."""
    fp = np.roll(f, -1)
    tp = np.roll(t, -1)
    tp = np.where(tp < t, tp + TWO_PI, tp)
    ok = np.isfinite(f) & np.isfinite(fp) & (np.sign(f) != np.sign(fp)) & (f != 0)
    idx = np.nonzero(ok)[0]
    return [t[i] + (tp[i] - t[i]) * f[i] / (f[i] - fp[i]) for i in idx]


def grid_extrema(a, n, omega1=OMEGA) -> dict:
    """Ratio extrema, unit-ratio poses and alpha4 extrema by sampling both modes densely."""
    t = np.linspace(-math.pi, math.pi, n, endpoint=False)
    out = {}
    with np.errstate(invalid="ignore", divide="ignore"):
        for mode, side in (("minus", 1.0), ("plus", -1.0)):
            th, om, ac = closed_form(a, t, omega1=omega1, side=side)
            ratio = om[:, 3] / om[:, 0]
            f = a[2] * np.sin(th[:, 3]) - a[0] * np.sin(th[:, 0])
            out[mode] = {
                "ratio_extrema": _refine_extrema(t, ratio),
                "unit_ratio": _sign_roots(t, f),
                "alpha4_extrema": _refine_extrema(t, ac[:, 3]),
            }
    return out


def _compare(poly: list[tuple[float, float]], grid: list[tuple[float, float]]):
    """Pair each polynomial-route extremum with the nearest grid one: counts, max differences."""
    if len(poly) != len(grid):
        return {"count_poly": len(poly), "count_grid": len(grid), "match": False}
    dt, dv = 0.0, 0.0
    for tp, vp in poly:
        j = min(range(len(grid)), key=lambda k: abs(math.remainder(grid[k][0] - tp, TWO_PI)))
        dt = max(dt, abs(math.remainder(grid[j][0] - tp, TWO_PI)))
        if vp is not None:
            dv = max(dv, abs(grid[j][1] - vp) / max(1.0, abs(vp)))
    return {"count_poly": len(poly), "count_grid": len(grid), "match": True,
            "max_dtheta1_deg": math.degrees(dt), "max_rel_dvalue": dv}


def bench_extrema(quick: bool, reps: int) -> dict:
    from fourbar import Linkage
    from fourbar.extrema import extrema

    n = 1 << (18 if quick else 21)
    res = {}
    for a in EXTREMA_LINKAGES:
        lk = Linkage(*a)
        ex = extrema(lk, omega1=OMEGA)  # warm-up (imports, first call)
        tpoly = []
        for _ in range(reps):
            t0 = time.perf_counter()
            ex = extrema(lk, omega1=OMEGA)
            tpoly.append(time.perf_counter() - t0)
        tgrid = []
        for _ in range(max(1, reps // 2)):
            t0 = time.perf_counter()
            gr = grid_extrema(a, n)
            tgrid.append(time.perf_counter() - t0)
        cmp = {}
        for m in ex["modes"]:
            g = gr[m["mode"]]
            cmp[m["mode"]] = {
                "ratio_extrema": _compare(
                    [(math.radians(e["theta1"]), e["ratio"]) for e in m["ratio_extrema"]],
                    [(x, y) for x, y, _ in g["ratio_extrema"]]),
                "unit_ratio": _compare([(math.radians(e["theta1"]), None) for e in m["unit_ratio"]],
                                       [(x, 0.0) for x in g["unit_ratio"]]),
                "alpha4_extrema": _compare(
                    [(math.radians(e["theta1"]), e["alpha4"]) for e in m["alpha4_extrema"]],
                    [(x, y) for x, y, _ in g["alpha4_extrema"]]),
            }
        agree = all(c["match"] for mode in cmp.values() for c in mode.values())
        res[",".join(f"{x:g}" for x in a)] = {
            "fourbar_extrema_s": statistics.median(tpoly),
            "dense_grid_s": statistics.median(tgrid),
            "grid_points_per_mode": n,
            "speedup": statistics.median(tgrid) / statistics.median(tpoly),
            "agree": agree,
            "comparison": cmp,
        }
    return res


# ----------------------------------------------------------------------------------------------
# Symbolic derivations, site build, assignments: subprocesses, reported "not available" if absent
# ----------------------------------------------------------------------------------------------

def _python() -> str:
    return sys.executable


def _tool(name: str) -> str | None:
    here = Path(sys.executable).parent / name
    if here.exists():
        return str(here)
    return shutil.which(name)


_SYMBOLIC_CODE = """
import json, sys, time
t0 = time.perf_counter()
from fourbar import symbolic
t1 = time.perf_counter()
eqs = symbolic.equations()
t2 = time.perf_counter()
symbolic.equations()
t3 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "first_call_s": t2 - t1, "memo_s": t3 - t2,
                  "equations": len(eqs)}))
"""


def bench_symbolic() -> dict:
    """All derivations (``fourbar.symbolic.equations()``): cold = fresh process with an empty
    ``$FOURBAR_CACHE``; warm = fresh process on the cache the cold run filled; memo = a second
    call in the same process."""
    try:
        mod = importlib.import_module("fourbar.symbolic")
    except Exception as exc:
        return {"status": f"not available (import fourbar.symbolic: {type(exc).__name__})"}
    if not callable(getattr(mod, "equations", None)):
        return {"status": "not available (fourbar.symbolic.equations() does not exist)"}
    res: dict = {"status": "ok", "entry": "fourbar.symbolic.equations()"}
    with tempfile.TemporaryDirectory(prefix="fourbar-bench-sym-") as tmp:
        env = {**os.environ, "FOURBAR_CACHE": tmp}
        for label in ("cold", "warm"):
            t0 = time.perf_counter()
            p = subprocess.run([_python(), "-c", _SYMBOLIC_CODE], capture_output=True, text=True,
                               cwd=ROOT, env=env, timeout=1800)
            wall = time.perf_counter() - t0
            if p.returncode != 0:
                tail = (p.stderr.strip().splitlines() or ["?"])[-1]
                return {**res, "status": f"{label} run failed: {tail}"}
            out = json.loads(p.stdout.strip().splitlines()[-1])
            res[f"{label}_s"] = out["first_call_s"]
            res[f"{label}_process_s"] = wall
            res["equations"] = out["equations"]
            if label == "cold":
                res["memo_s"] = out["memo_s"]
    res["cold_over_warm"] = res["cold_s"] / res["warm_s"] if res["warm_s"] else None
    return res


def _copy_book(dst: Path) -> None:
    """The book's sources (and the wheel's: pyproject.toml, README.md), without any cache."""
    ignore = shutil.ignore_patterns("__pycache__", ".cache", "*.pyc", "*.egg-info")
    for f in ("mkdocs.yml", "pyproject.toml", "README.md"):
        if (ROOT / f).exists():
            shutil.copy2(ROOT / f, dst / f)
    for d in ("docs", "lectures", "fourbar", "scripts"):
        if (ROOT / d).exists():
            shutil.copytree(ROOT / d, dst / d, ignore=ignore)


def _tree_bytes(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file()}


def load_average() -> float | None:
    """The 1-minute load average (the machine is shared: every measurement carries it)."""
    try:
        return os.getloadavg()[0]
    except OSError:
        return None


#: Environment variables that would let a "cold" build find a cache: dropped for every build.
_CACHE_ENV = ("FOURBAR_SITE_CACHE", "FOURBAR_SITE_CACHE_DIR", "FOURBAR_SITE_PLAIN")


def _site_round(mkdocs: str, tmp: Path) -> dict:
    """One cold build (a fresh copy of the book: no symbolic cache, no site cache, no KaTeX
    cache, no kept wheel), then a warm and a plain build of the same copy, back to back."""
    book = tmp / "book"
    book.mkdir()
    _copy_book(book)
    (tmp / "fourbar-cache").mkdir()
    base_env = {k: v for k, v in os.environ.items() if k not in _CACHE_ENV}
    base_env["FOURBAR_CACHE"] = str(tmp / "fourbar-cache")
    runs = (("cold", "site-cold", {}, ["--strict"]),
            ("warm", "site-warm", {}, ["--strict"]),
            ("plain", "site-plain", {"FOURBAR_SITE_PLAIN": "1"}, []))
    res: dict = {"status": "ok"}
    for label, out, extra_env, flags in runs:
        env = {**base_env, **extra_env}
        res[f"{label}_load"] = load_average()
        t0, c0 = time.perf_counter(), _children_cpu()
        p = subprocess.run([mkdocs, "build", "-q", *flags, "-d", str(tmp / out)],
                           cwd=book, env=env, capture_output=True, text=True, timeout=1800)
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            tail = (p.stderr.strip().splitlines() or ["?"])[-1]
            return {**res, f"{label}_s": None, "status": f"{label} build failed: {tail}"}
        res[f"{label}_s"] = dt
        res[f"{label}_cpu_s"] = _children_cpu() - c0
    cold, warm = _tree_bytes(tmp / "site-cold"), _tree_bytes(tmp / "site-warm")
    res["cold_warm_identical"] = cold == warm
    res["pages"] = sum(1 for k in cold if k.endswith(".html"))
    res["cold_over_warm"] = res["cold_s"] / res["warm_s"]
    res["cold_over_warm_cpu"] = res["cold_cpu_s"] / res["warm_cpu_s"]
    res["warm_over_plain"] = res["warm_s"] / res["plain_s"]
    res["cold_over_plain"] = res["cold_s"] / res["plain_s"]
    return res


def _children_cpu() -> float:
    """CPU seconds used by finished child processes (and theirs) so far."""
    import resource

    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def bench_site(rounds: int = 2) -> dict:
    """Cold, warm and plain strict builds, ``rounds`` times (each round in a fresh copy), as
    wall and CPU seconds with the load average at the start of each build; the summary is the
    median over rounds of each ratio (cold / warm is the issue's target, at most 6)."""
    if not (ROOT / "mkdocs.yml").exists():
        return {"status": "not available (no mkdocs.yml)"}
    mkdocs = _tool("mkdocs")
    if mkdocs is None:
        return {"status": "not available (mkdocs not installed)"}
    per = []
    for _ in range(rounds):
        with tempfile.TemporaryDirectory(prefix="fourbar-bench-site-") as tmp:
            r = _site_round(mkdocs, Path(tmp))
        if r["status"] != "ok":
            return r
        per.append(r)
    res: dict = {"status": "ok", "rounds": per, "pages": per[0]["pages"],
                 "cold_warm_identical": all(r["cold_warm_identical"] for r in per)}
    for k in ("cold_s", "warm_s", "plain_s", "cold_over_warm", "cold_over_warm_cpu",
              "warm_over_plain", "cold_over_plain"):
        res[k] = statistics.median(r[k] for r in per)
    return res


def bench_assignment() -> dict:
    exe = _tool("fourbar")
    if exe is None:
        return {"status": "not available (no fourbar executable)"}
    p = subprocess.run([exe, "assignment", "--help"], capture_output=True, text=True, cwd=ROOT)
    if p.returncode != 0:
        return {"status": "not available (no `fourbar assignment` command)"}
    with tempfile.TemporaryDirectory(prefix="fourbar-bench-assign-") as tmp:
        t0 = time.perf_counter()
        seed = ("fourbar-secret-v1-1b32c28cb38c05480eccc1bd60ff9702"
                "9b57a05c96718b96dad7e9d84894f549")  # a fixed, strong seed
        p = subprocess.run([exe, "assignment", "--count", "1000", "--seed", seed, "--out",
                            str(Path(tmp) / "out")], capture_output=True, text=True, cwd=ROOT,
                           timeout=1800)
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            return {"status": f"failed: {(p.stderr.strip().splitlines() or ['?'])[-1]}"}
        files = sum(1 for x in Path(tmp).rglob("*") if x.is_file())
    return {"status": "ok", "students": 1000, "seconds": dt, "files": files}


# ----------------------------------------------------------------------------------------------
# Latency where people wait: one configuration, small sweeps (issue 21)
# ----------------------------------------------------------------------------------------------

SWEEP_SIZES = (1, 10, 100, 10_000, 1_000_000)


def _per_call(fn, reps: int, budget: float = 0.05) -> float:
    """Median CPU seconds per call of ``fn`` (``time.process_time``: on a shared machine wall
    time mostly measures the other processes), each repetition a loop of ~``budget`` s."""
    fn()
    t0 = time.process_time()
    k = 0
    while time.process_time() - t0 < 0.01:
        fn()
        k += 1
    loops = max(1, int(budget / (0.01 / max(k, 1))))
    ts = []
    for _ in range(reps):
        t0 = time.process_time()
        for _ in range(loops):
            fn()
        ts.append((time.process_time() - t0) / loops)
    return statistics.median(ts)


def bench_latency(quick: bool, reps: int) -> dict:
    """``fourbar.analyze`` per call against the plain-Python baseline :func:`closed_form_one`
    (same outputs); ``fourbar.sweep`` at the sizes of :data:`SWEEP_SIZES` against the blocked
    numpy closed form at the same size, and its one-angle call against the plain-Python
    baseline. Values must agree before anything is timed."""
    from fourbar import Linkage, analyze, sweep

    lk = Linkage(*A)
    worst = 0.0
    for deg in CHECK_DEG[1:]:  # (at 0 deg theta3' = 0: infinite ratios)
        st = analyze(lk, deg, omega=OMEGA)
        th, om, ac, icv, ratios = closed_form_one(A, math.radians(deg))
        worst = max(worst, max(abs(angdiff(math.radians(st.theta[i + 1]), th[i]))
                               for i in range(4)))
        worst = max(worst, max(abs(st.omega[i + 1] - om[i]) / OMEGA for i in range(4)))
        worst = max(worst, max(abs(st.ratios[k] - r) / max(1.0, abs(r))
                               for k, r in ratios.items() if math.isfinite(r)))
    if worst > 1e-9:
        raise SystemExit(f"bench: analyze and the plain-Python baseline disagree by {worst:.2e}")
    t45 = math.radians(45.0)
    base = _per_call(lambda: closed_form_one(A, t45), reps)
    ana = _per_call(lambda: analyze(lk, 45.0, omega=OMEGA), reps)
    sweep1 = _per_call(lambda: sweep(lk, [45.0], omega=OMEGA), reps)
    sizes = [n for n in SWEEP_SIZES if not (quick and n > 100_000)]
    per_n = {}
    for n in sizes:
        deg = np.linspace(0.0, 360.0, n, endpoint=False)
        rad = np.radians(deg)
        r = max(1, reps if n <= 10_000 else min(reps, 3))
        fb = _per_call(lambda deg=deg: sweep(lk, deg, omega=OMEGA, degrees_out=False), r)
        cf = _per_call(lambda rad=rad: closed_form_blocked(A, rad), r)
        per_n[str(n)] = {"fourbar_s": fb, "numpy_closed_form_s": cf,
                         "numpy_over_fourbar": cf / fb}
    return {
        "agreement_max": worst,
        "analyze_s": ana,
        "plain_python_baseline_s": base,
        "analyze_over_baseline": ana / base,
        "sweep1_s": sweep1,
        "sweep1_over_baseline": sweep1 / base,
        "sweep": per_n,
    }


def _latency_text(lat: dict) -> list[str]:
    lines = ["", f"analyze, one configuration: {1e6 * lat['analyze_s']:.1f} us per call, "
             f"{lat['analyze_over_baseline']:.2f}x the plain-Python baseline "
             f"({1e6 * lat['plain_python_baseline_s']:.1f} us); sweep of one angle "
             f"{1e6 * lat['sweep1_s']:.1f} us, {lat['sweep1_over_baseline']:.2f}x",
             f"{'sweep N':>10s} {'fourbar s':>11s} {'numpy cf s':>11s} {'numpy/fourbar':>14s}"]
    for n, d in lat["sweep"].items():
        lines.append(f"{n:>10s} {d['fourbar_s']:11.3g} {d['numpy_closed_form_s']:11.3g} "
                     f"{d['numpy_over_fourbar']:14.3f}")
    return lines


# ----------------------------------------------------------------------------------------------
# Profile of the fourbar kernel: where a sweep's time goes, stage by stage
# ----------------------------------------------------------------------------------------------


def bench_profile(quick: bool, reps: int) -> dict:
    """Each stage of ``fourbar.sweep`` (blocks of ``SWEEP_BLOCK`` angles) over the whole
    revolution, against the blocked closed form of the same work."""
    from fourbar import Linkage, sweep
    # by module path: the package exports a function named ``rates`` too
    P = importlib.import_module("fourbar.kinematics.position")
    R = importlib.import_module("fourbar.kinematics.rates")
    from fourbar.kinematics.position import check_angles
    from fourbar.kinematics.state import SWEEP_BLOCK

    n = 200_000 if quick else 1_000_000
    lk = Linkage(*A)
    a = lk.unit
    deg = np.linspace(0.0, 360.0, n, endpoint=False)
    rad = np.radians(deg)
    blocks = [(i, min(i + SWEEP_BLOCK, n)) for i in range(0, n, SWEEP_BLOCK)]
    pts = [P.joint_points(a, rad[i:j], 1, -1) for i, j in blocks]
    th, om, al = np.empty((n, 4)), np.empty((n, 4)), np.empty((n, 4))

    def stage_points():
        for i, j in blocks:
            P.joint_points(a, rad[i:j], 1, -1)

    def stage_angles():
        for (i, j), p in zip(blocks, pts, strict=True):
            P.angles_from_points(a, rad[i:j], 1, *p, out=th[i:j])

    def stage_rates():
        for (i, j), p in zip(blocks, pts, strict=True):
            R.rates_from_points(a, *p, 1, OMEGA, 0.0, out=(om[i:j], al[i:j], None))

    stages = {
        "sweep (total)": lambda: sweep(lk, deg, omega=OMEGA, alpha=0.0, degrees_out=False),
        "  input checks": lambda: check_angles(deg),
        "  joint points (circle intersection)": stage_points,
        "  angles from the points": stage_angles,
        "  rates and accelerations (Cramer)": stage_rates,
        "numpy_closed_form (blocked)": lambda: closed_form_blocked(A, rad),
        "numpy_closed_form (unblocked)": lambda: closed_form(A, rad),
    }
    out = {}
    for name, fn in stages.items():
        fn()
        out[name] = statistics.median(_times(fn, reps))
    cf = out["numpy_closed_form (blocked)"]
    return {
        "configurations": n,
        "block": SWEEP_BLOCK,
        "seconds": out,
        "over_closed_form": {k: v / cf for k, v in out.items()},  # the blocked one
    }


def _times(fn, reps):
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return ts


# ----------------------------------------------------------------------------------------------


def machine() -> dict:
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = {
        "nproc": os.cpu_count(),
        "cpu": cpu,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE"),
        "OPENBLAS_L2_SIZE": os.environ.get("OPENBLAS_L2_SIZE"),
    }
    for mod in ("mechanism", "pylinkage", "numba", "scipy"):
        try:
            from importlib.metadata import version

            info[mod] = version(mod)
        except Exception:
            info[mod] = None
    return info


def _fmt_rate(x):
    return "-" if x is None else f"{x:.3g}"


def report_text(res: dict) -> str:
    lines = []
    m = res["machine"]
    lines.append(f"machine: {m['nproc']} cores, {m['cpu']}, python {m['python']}, "
                 f"numpy {m['numpy']}, mechanism {m['mechanism']}, pylinkage {m['pylinkage']}, "
                 f"numba {m['numba']}")
    if "kernel_details" in res:
        k = res["kernel_details"]
        cf = k["closed_form_checks"]
        lines.append(f"closed form vs Table I: {cf['table_I_max_abs_deg']:.1e} deg; vs finite "
                     f"differences: omega {cf['fd_velocity_max_rel']:.1e}, alpha "
                     f"{cf['fd_acceleration_max_rel']:.1e} (relative)")
        lines.append("agreement with the closed form on theta4, theta4', theta4'' at "
                     f"{k['check_angles_deg']} deg:")
        for name, d in k["agreement_vs_closed_form"].items():
            lines.append(f"  {name:28s} theta4 {d['theta4_rad']:.1e} rad, theta4' "
                         f"{d['omega4_rel']:.1e}, theta4'' {d['alpha4_rel']:.1e} (relative)")
        lines.append("")
        lines.append(f"{'kernel':28s} {'configs/s':>12s} {'configs':>10s} {'fourbar / this':>15s}"
                     f" {'(CPU)':>8s}")
        for name, r in {**k["rates"], **k["rates_extra"]}.items():
            ratio = k["fourbar_over"].get(name)
            ratio_cpu = k.get("fourbar_over_cpu", {}).get(name)
            size = k["configurations"].get(name, "-")
            lines.append(f"{name:28s} {_fmt_rate(r):>12s} {size!s:>10s}"
                         f" {('-' if ratio is None else f'{ratio:.3g}'):>15s}"
                         f" {('-' if ratio_cpu is None else f'{ratio_cpu:.3g}'):>8s}")
        for name, why in k["skipped"].items():
            lines.append(f"  {name}: skipped: {why}")
    if "latency" in res:
        lines += _latency_text(res["latency"])
    if "extrema" in res:
        lines.append("")
        lines.append(f"{'extrema, linkage':20s} {'fourbar ms':>11s} {'grid ms':>9s} {'speedup':>8s}"
                     f" {'agree':>6s}")
        for a, e in res["extrema"].items():
            lines.append(f"{a:20s} {1e3 * e['fourbar_extrema_s']:11.2f} "
                         f"{1e3 * e['dense_grid_s']:9.1f} {e['speedup']:8.1f} {e['agree']!s:>6s}")
    if "site" in res and res["site"].get("rounds"):
        lines.append("")
        lines.append("site builds (wall s, CPU s, load at start): cold / warm / plain")
        for k, r in enumerate(res["site"]["rounds"], start=1):
            lines.append(f"  round {k}: " + " / ".join(
                f"{r[f'{x}_s']:.2f} s, {r[f'{x}_cpu_s']:.2f} s cpu, load {r[f'{x}_load']:.2f}"
                for x in ("cold", "warm", "plain"))
                + f"; cold/warm {r['cold_over_warm']:.2f}, identical {r['cold_warm_identical']}")
        st = res["site"]
        lines.append(f"  median: cold/warm {st['cold_over_warm']:.2f} (CPU "
                     f"{st['cold_over_warm_cpu']:.2f}), warm/plain {st['warm_over_plain']:.2f}, "
                     f"cold/plain {st['cold_over_plain']:.2f}; {st['pages']} pages")
    elif "site" in res:
        lines.append(f"site: {res['site'].get('status')}")
    for name in EXTRA_PARTS:
        if name in res and isinstance(res[name], dict):
            lines.append("")
            lines.append(f"{name}: " + ", ".join(
                f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}"
                for k, v in res[name].items() if not isinstance(v, (dict, list))))
    for part in ("symbolic", "assignment"):
        if part in res:
            lines.append("")
            items = res[part].items()
            lines.append(f"{part}: " + ", ".join(
                f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}" for k, v in items))
    if "profile" in res:
        p = res["profile"]
        lines.append("")
        lines.append(f"profile at {p['configurations']} configurations, blocks of {p['block']} "
                     "(median seconds, and over the blocked closed form):")
        for name, s in p["seconds"].items():
            lines.append(f"  {name:40s} {s:8.4f}  {p['over_closed_form'][name]:6.2f}x")
    for part, why in res.get("skipped_parts", {}).items():
        lines.append(f"{part}: skipped: {why}")
    if res.get("load"):
        lines.append("")
        lines.append("load average (1 min) before/after each part: " + ", ".join(
            f"{k} {v['before']:.2f}/{v['after']:.2f}" for k, v in res["load"].items()
            if v["before"] is not None and v["after"] is not None))
    if res.get("targets"):
        lines.append("")
        lines.append("targets (issue 21):")
        for t in res["targets"]:
            lines.append(f"  {t['target']:66s} {t['value']:7.3f} {t['bound']:>7s}  "
                         f"{'met' if t['met'] else 'NOT met'}")
    return "\n".join(lines)


def _ratio(x, digits: int = 2) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def report_markdown(res: dict) -> str:
    """The README's benchmark table from one run (``--markdown``): every figure with the load
    average of its part, so the table is printed, not typed."""
    load = res.get("load", {})

    def at(part: str) -> str:
        v = load.get(part) or {}
        b, a = v.get("before"), v.get("after")
        return "" if b is None or a is None else f" (load {b:.1f}-{a:.1f})"

    rows = ["| figure | measured | target |", "|---|---:|---|"]
    k = res.get("kernel_details")
    if k:
        cf = k["fourbar_over"].get("numpy_closed_form")
        cf_cpu = k.get("fourbar_over_cpu", {}).get("numpy_closed_form")
        rows.append(f"| 10^6 kernel, interleaved{at('kernel')}: fourbar / numpy closed form, wall "
                    f"(CPU) | {_ratio(cf)} ({_ratio(cf_cpu)}); "
                    f"{_fmt_rate(k['rates']['fourbar'])} configurations/s | >= 0.8 |")
        for peer in ("pylinkage", "mechanism"):
            r = k["fourbar_over"].get(peer)
            if r is not None:
                rows.append(f"| fourbar / {peer} (same run) | {r:.3g} | reported |")
    lat = res.get("latency")
    if lat:
        rows.append(f"| `analyze` one pose{at('latency')}, CPU / plain-Python baseline | "
                    f"{_ratio(lat['analyze_over_baseline'])} ({1e6 * lat['analyze_s']:.1f} us vs "
                    f"{1e6 * lat['plain_python_baseline_s']:.1f} us) | <= 3 |")
        rows.append(f"| `sweep` of one angle / plain-Python baseline | "
                    f"{_ratio(lat['sweep1_over_baseline'])} ({1e6 * lat['sweep1_s']:.1f} us) "
                    "| <= 10 |")
        for n, d in lat["sweep"].items():
            target = ">= 0.8" if n == "1000000" else "reported"
            rows.append(f"| `sweep` N = {int(n):,}: numpy closed form / fourbar, CPU | "
                        f"{_ratio(d['numpy_over_fourbar'])} ({d['fourbar_s']:.3g} s) | {target} |")
    site = res.get("site")
    if site and site.get("rounds"):
        for i, r in enumerate(site["rounds"], start=1):
            rows.append(
                f"| strict build round {i}, cold (no caches at all) / warm / plain mkdocs, wall "
                f"(load {r['cold_load']:.1f} / {r['warm_load']:.1f} / {r['plain_load']:.1f}) | "
                f"{r['cold_s']:.1f} s / {r['warm_s']:.2f} s / {r['plain_s']:.2f} s; cold/warm "
                f"{r['cold_over_warm']:.1f} (CPU {r['cold_over_warm_cpu']:.1f}) "
                "| cold <= 6x warm |")
        rows.append(f"| warm / plain (median) | {_ratio(site['warm_over_plain'])}; cold and warm "
                    f"byte-identical: {site['cold_warm_identical']} | < 1.5 |")
    ex = res.get("extrema_latency")
    if ex:
        rows.append(f"| extrema over {ex['linkages']} random linkages{at('extrema_latency')} | "
                    f"median {ex['median_ms']:.1f} ms, worst {ex['worst_ms']:.0f} ms (CPU median "
                    f"{ex['cpu_median_ms']:.1f} ms, worst {ex['cpu_worst_ms']:.0f} ms) | "
                    "median < 50 ms, worst < 0.5 s |")
    sym = res.get("symbolic")
    if sym and sym.get("status") == "ok":
        rows.append(f"| all derivations, cold / warm process{at('symbolic')} | "
                    f"{sym['cold_s']:.1f} s / {sym['warm_s']:.2f} s | < 10 s / < 0.5 s |")
    asg = res.get("assignment_scale")
    if asg:
        rows.append(f"| {asg['count']:,}-student assignment{at('assignment_scale')} | "
                    f"{asg['wall_ms_per_student']:.2f} ms wall, {asg['cpu_ms_per_student']:.2f} ms"
                    f" CPU per student ({asg['wall_s']:.1f} s, peak {asg['peak_rss_mb']:.0f} MB) "
                    "| 10^5 in < 2 min |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="smaller sizes, no site build or assignments (< 30 s)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--markdown", metavar="JSON", help="print the README's table from the JSON "
                    "of an earlier run (no measuring)")
    ap.add_argument("--no-peers", action="store_true", help="skip mechanism and pylinkage")
    ap.add_argument("--parts", default=",".join(PARTS),
                    help=f"comma-separated subset of {','.join(PARTS)}")
    ap.add_argument("--reps", type=int, default=None, help="repetitions (median is reported)")
    ap.add_argument("--site-rounds", type=int, default=2,
                    help="cold/warm/plain build rounds, each in a fresh copy (default 2)")
    ap.add_argument("--students", type=int, default=None,
                    help=f"class size of the assignment_scale part (default {ASSIGN_STUDENTS})")
    args = ap.parse_args(argv)
    if args.markdown:
        try:
            print(report_markdown(json.loads(Path(args.markdown).read_text(encoding="utf-8"))))
        except (OSError, ValueError, KeyError, TypeError) as exc:
            print(f"bench: cannot read {args.markdown}: {exc}", file=sys.stderr)
            return 2
        return 0
    if args.students:
        globals()["ASSIGN_STUDENTS"] = args.students
    parts = [p.strip() for p in args.parts.split(",") if p.strip()]
    bad = [p for p in parts if p not in PARTS and p not in EXTRA_PARTS]
    if bad or args.reps is not None and args.reps < 1:
        print(f"bench: unknown part(s) {bad}: choose from {', '.join(PARTS)}" if bad
              else "bench: --reps must be at least 1", file=sys.stderr)
        return 2
    reps = args.reps or (3 if args.quick else 7)
    res: dict = {"machine": machine(), "quick": args.quick, "skipped_parts": {}, "load": {}}
    _run_parts(args, parts, reps, res)
    res["targets"] = targets(res)
    if args.json:
        print(json.dumps(res, indent=1, sort_keys=True, default=float))
    else:
        print(report_text(res))
    return 0


#: The issue's targets (issue 21), as (name, where in the results, comparison, bound).
TARGETS = (
    ("analyze per call / plain-Python baseline", ("latency", "analyze_over_baseline"), "<=", 3.0),
    ("one-angle sweep / plain-Python baseline", ("latency", "sweep1_over_baseline"), "<=", 10.0),
    ("10^6 kernel: numpy closed form / fourbar (CPU)",
     ("latency", "sweep", "1000000", "numpy_over_fourbar"), ">=", 0.8),
    ("10^6 kernel: fourbar / numpy closed form rate (wall, round-robin)",
     ("kernel_details", "fourbar_over", "numpy_closed_form"), ">=", 0.8),
    ("10^6 kernel: fourbar / numpy closed form rate (CPU, round-robin)",
     ("kernel_details", "fourbar_over_cpu", "numpy_closed_form"), ">=", 0.8),
    ("cold strict build / warm strict build (wall)", ("site", "cold_over_warm"), "<=", 6.0),
    ("cold strict build / warm strict build (CPU)", ("site", "cold_over_warm_cpu"), "<=", 6.0),
)


def targets(res: dict) -> list[dict]:
    """Each target of :data:`TARGETS` that this run measured: the value and whether it is met."""
    out = []
    for name, path, op, bound in TARGETS:
        v = res
        for k in path:
            v = v.get(k) if isinstance(v, dict) else None
        if isinstance(v, (int, float)):
            met = v <= bound if op == "<=" else v >= bound
            out.append({"target": name, "value": v, "bound": f"{op} {bound:g}", "met": met})
    return out


def _run_parts(args, parts: list[str], reps: int, res: dict) -> None:
    """Run the chosen parts in order, each with the load average before and after it."""
    for part in [*PARTS, *EXTRA_PARTS]:
        if part in parts:
            before = load_average()
            _run_part(part, args, reps, res)
            res["load"][part] = {"before": before, "after": load_average()}


def _run_part(part: str, args, reps: int, res: dict) -> None:
    parts = [part]
    if "kernel" in parts:
        details = bench_kernel(args.quick, not args.no_peers, reps)
        res["kernel"] = details["rates"]  # {"fourbar": rate, ...}, configurations per second
        res["kernel_details"] = details
    if "latency" in parts:
        res["latency"] = bench_latency(args.quick, reps)
    if "extrema" in parts:
        res["extrema"] = bench_extrema(args.quick, reps)
    if "symbolic" in parts:
        res["symbolic"] = bench_symbolic()
    if "site" in parts:
        if args.quick:
            res["skipped_parts"]["site"] = "--quick (three mkdocs builds)"
        else:
            res["site"] = bench_site(max(1, args.site_rounds))
    if "assignment" in parts:
        if args.quick:
            res["skipped_parts"]["assignment"] = "--quick (1000 students take ~10 s)"
        else:
            res["assignment"] = bench_assignment()
    if "profile" in parts:
        res["profile"] = bench_profile(args.quick, reps)
    for name, fn in EXTRA_PARTS.items():  # parts registered by other modules (hook point)
        if name in parts:
            res[name] = fn(args.quick, reps)


if __name__ == "__main__":
    sys.exit(main())
