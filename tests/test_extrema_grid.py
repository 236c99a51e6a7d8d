"""Every extremum the root finder reports is one a dense grid of :func:`fourbar.sweep` finds, and
every one the grid finds is reported (no miss, no extra), over random linkages of every Grashof
class: crank and rocker inputs, linkages next to a change point and exact change points.

The grid is independent of :mod:`fourbar.extrema`: it samples the motion with the public
``sweep`` (2^16 points per stretch, denser next to theta1 = 0 and 180 deg, and uniform in u with
theta1 = centre - half cos u on a rocker's interval so that the toggles are sampled finely),
finds where the sampled series turns, and refines each turn by bisection: on the sign of
alpha4 (= omega1^2 d(ratio)/dtheta1, so no finite difference) for the ratio, on a central
difference of alpha4 for theta4''.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourbar import Linkage, sweep
from fourbar.extrema import extrema, special

TOL_DEG = 1e-6  # theta1 agreement after refinement
EDGE_U = 1e-3  # a rocker's grid leaves out u < EDGE_U and u > pi - EDGE_U (the toggles)
FLAT_DEG = 0.5  # an exact change point's grid leaves out this much around its flat poses
CLASSES = ("crank-rocker", "drag-link", "rocker-crank", "double-rocker", "triple-rocker")


def _random_linkages(seed: int, per_class: int) -> list[Linkage]:
    """per_class linkages of each Grashof class, lengths 0.5..20 (a derandomized draw)."""
    rng = np.random.default_rng(seed)
    found: dict[str, list[Linkage]] = {c: [] for c in CLASSES}
    while min(len(v) for v in found.values()) < per_class:
        a = rng.uniform(0.5, 20.0, 4)
        if max(a) >= 0.95 * (a.sum() - max(a)):
            continue
        lk = Linkage(*a)
        if lk.grashof in found and len(found[lk.grashof]) < per_class:
            found[lk.grashof].append(lk)
    return [lk for c in CLASSES for lk in found[c]]


def _change_point_neighbours(seed: int, n: int) -> list[Linkage]:
    """Change-point linkages (s + l = p + q) and their neighbours at 1e-4..1e-2 of the size."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        s, p, q = sorted(rng.uniform(1.0, 10.0, 3))
        lengths = [s, p, q, p + q - s]
        rng.shuffle(lengths)
        eps = 0.0 if len(out) % 3 == 0 else float(10 ** rng.uniform(-4, -2))
        lengths[int(rng.integers(4))] *= 1 + eps * rng.choice([-1, 1])
        try:
            lk = Linkage(*lengths)
        except ValueError:
            continue
        if special(lk) is None:
            out.append(lk)
    return out


ISSUE_EXAMPLES = [
    Linkage(4.818626, 1.124705, 2.022999, 5.625966),  # issue 13: a theta4'' minimum at -17.2478
    Linkage(7, 9, 10, 9),  # issue 13: degree-512 companion matrices before
    Linkage(7.375, 7.4375, 7.375, 7.25),  # a drag-link 2e-3 from a change point: ratio 63
    Linkage(7, 11, 11, 8),  # clustered theta4'' extremes near theta1 = 0
    Linkage(7, 13, 8, 16),  # the paper's triple-rocker (Eq. 23)
    Linkage(5, 6, 8, 2),  # the paper's drag-link (Tables III, IV)
]


def _stretches(lk: Linkage, n: int) -> list[np.ndarray]:
    """Grid stretches of theta1 in degrees, each monotone and inside the range of motion."""
    rom = lk.range_of_motion(1)
    flat = lk.grashof == "change-point"
    if rom is None or rom == [(-180.0, 180.0)]:
        t = np.linspace(-180.0, 180.0, n, endpoint=False)
        dense = [np.linspace(c - 1.0, c + 1.0, n // 8) for c in (-180.0, 0.0, 180.0)]
        t = np.unique(np.concatenate([t] + dense))
        t = t[(t >= -180.0) & (t < 180.0)]
        if flat:
            d = np.minimum(np.abs(t), 180.0 - np.abs(t))
            return [t[(t < 0) & (d > FLAT_DEG)], t[(t > 0) & (d > FLAT_DEG)]]
        return [t]
    out = []
    u = np.linspace(EDGE_U, math.pi - EDGE_U, n)
    for lo, hi in rom:
        t = 0.5 * (lo + hi) - 0.5 * (hi - lo) * np.cos(u)
        if flat:
            d = np.abs((t + 180.0) % 360.0 - 180.0)
            d = np.minimum(d, 180.0 - d)
            keep = d > FLAT_DEG
            # split where the flat poses were cut out: each piece is one branch
            cuts = np.nonzero(np.diff(keep.astype(int)) != 0)[0] + 1
            out += [p for p, k in zip(np.split(t, cuts), np.split(keep, cuts), strict=True)
                    if k.all() and p.size > 3]
        else:
            out.append(t)
    return out


def _alpha(lk: Linkage, t: np.ndarray, mode: str) -> np.ndarray:
    return sweep(lk, t, mode=mode).alpha[:, 3]


def _jerk(lk: Linkage, t: np.ndarray, mode: str, h: float = 1e-4) -> np.ndarray:
    """d alpha4 / d theta1 by a central difference (h in degrees)."""
    return (_alpha(lk, t + h, mode) - _alpha(lk, t - h, mode)) / math.radians(2 * h)


def _bisect(fn, lo: np.ndarray, hi: np.ndarray, iters: int = 45) -> np.ndarray:
    """Where fn changes sign between lo and hi (arrays, one bracket each)."""
    flo = fn(lo)
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        fm = fn(mid)
        left = np.sign(fm) == np.sign(flo)
        lo, flo, hi = np.where(left, mid, lo), np.where(left, fm, flo), np.where(left, hi, mid)
    return 0.5 * (lo + hi)


def _grid_turns(t: np.ndarray, y: np.ndarray, periodic: bool):
    """Brackets (lo, hi) in degrees where the sampled y turns, and the kinds."""
    if periodic:
        dy = np.diff(np.r_[y, y[0]])
        nxt = np.r_[t[1:], t[0] + 360.0]
    else:
        dy, nxt = np.diff(y), t[1:]
    turn = np.nonzero(np.sign(dy[1:]) != np.sign(dy[:-1]))[0]
    if periodic and np.sign(dy[0]) != np.sign(dy[-1]):
        turn = np.r_[turn, -1]
    lo = np.array([t[i] if i >= 0 else t[-1] - 360.0 for i in turn])
    hi = np.array([nxt[i + 1] if i >= 0 else nxt[0] for i in turn])
    kind = np.where(dy[turn] > 0, "max", "min") if len(turn) else np.array([])
    return lo, hi, kind


def _grid_extrema(lk: Linkage, mode: str, n: int):
    """{"ratio": [(theta1, kind)], "alpha4": [...]}, and the stretches they were looked for on."""
    found: dict[str, list[tuple[float, str]]] = {"ratio": [], "alpha4": []}
    stretches = _stretches(lk, n)
    periodic = len(stretches) == 1 and lk.range_of_motion(1) in (None, [(-180.0, 180.0)])
    for t in stretches:
        sw = sweep(lk, t, mode=mode)
        for key, y, deriv in (("ratio", sw.ratio(4, 1), lambda x: _alpha(lk, x, mode)),
                              ("alpha4", sw.alpha[:, 3], lambda x: _jerk(lk, x, mode))):
            lo, hi, kind = _grid_turns(t, y, periodic)
            if len(lo) == 0:
                continue
            # the turn lies between the neighbours of the turning sample
            root = _bisect(deriv, lo, hi)
            found[key] += [(float((r + 180.0) % 360.0 - 180.0), str(k))
                           for r, k in zip(root, kind, strict=True)]
    return found, stretches


def _inside(theta: float, stretches: list[np.ndarray], margin: float) -> bool:
    for t in stretches:
        for x in (theta, theta + 360.0, theta - 360.0):
            if t[0] + margin < x < t[-1] - margin:
                return True
    return False


def _gap(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _check(lk: Linkage, n: int = 1 << 16) -> None:
    ex = extrema(lk, omega1=1.0)
    for m in ex.modes:
        grid, stretches = _grid_extrema(lk, m.mode, n)
        step = max(float(np.max(np.diff(t))) for t in stretches)
        for key, reported in (("ratio", m.ratio_extrema), ("alpha4", m.alpha4_extrema)):
            mine = [(e.theta1, e.kind) for e in reported
                    if _inside(e.theta1, stretches, 2 * step)]
            seen = [g for g in grid[key] if _inside(g[0], stretches, 2 * step)]
            for g, kind in seen:  # no miss
                near = [e for e in mine if _gap(e[0], g) < TOL_DEG]
                assert near, (lk, m.mode, key, "missed", g, kind, mine)
                assert near[0][1] == kind, (lk, m.mode, key, "kind", g, kind, near)
            for e, _ in mine:  # no extra
                assert any(_gap(e, g) < TOL_DEG for g, _ in seen), (
                    lk, m.mode, key, "extra", e, seen)


@pytest.mark.parametrize("lk", ISSUE_EXAMPLES, ids=str)
def test_issue_examples_match_the_grid(lk):
    _check(lk)


def test_issue_13_minimum_is_found():
    # Issue 13: (4.818626, 1.124705, 2.022999, 5.625966) mode minus has a theta4'' minimum at
    # theta1 = -17.2478 deg that was not reported.
    m = extrema(Linkage(4.818626, 1.124705, 2.022999, 5.625966)).mode("minus")
    hit = [e for e in m.alpha4_extrema if abs(e.theta1 + 17.2478) < 5e-5]
    assert len(hit) == 1 and hit[0].kind == "min"


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_random_linkages_of_every_class_match_the_grid(seed):
    for lk in _random_linkages(seed, 4):
        _check(lk)


@pytest.mark.parametrize("seed", [11, 12])
def test_change_points_and_neighbours_match_the_grid(seed):
    for lk in _change_point_neighbours(seed, 6):
        _check(lk)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [100, 101])
def test_more_random_linkages_match_the_grid(seed):
    for lk in _random_linkages(seed, 8) + _change_point_neighbours(seed, 10):
        _check(lk)
