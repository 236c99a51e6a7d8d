"""Thousands of random linkages of every Grashof class, both modes, every driver: the
loop-closure core against the instant-centre route and the algebraic route, and positions
against the chain's own closure. (Hypothesis explores the edges; this covers the bulk.)"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from fourbar import FourbarError, Linkage, analyze
from fourbar import algebraic as alg
from fourbar.kinematics.centres import ratios_from_centres
from fourbar.linkage import GRASHOF_CLASSES


def _random_cases(n: int, seed: int = 2021):
    rng = np.random.default_rng(seed)
    while n:
        a = rng.uniform(0.5, 10.0, 4)
        if rng.random() < 0.05:  # make some change-point linkages on purpose
            s, l_, p = sorted(a)[0], sorted(a)[3], sorted(a)[1]
            a = np.array([s, l_, p, s + l_ - p])
        try:
            lk = Linkage(*a)
        except FourbarError:
            continue
        d = int(rng.integers(1, 5))
        lo, hi = lk.cos_bounds(d)
        lo, hi = max(lo, -1.0), min(hi, 1.0)
        if hi - lo < 1e-2:
            continue
        c = rng.uniform(lo + 1e-3 * (hi - lo), hi - 1e-3 * (hi - lo))
        t = math.degrees(math.acos(c)) * rng.choice([-1.0, 1.0])
        yield lk, d, t, ("minus", "plus")[n % 2]
        n -= 1


def test_thousands_of_linkages_three_routes_agree():
    classes: Counter = Counter()
    worst = 0.0
    for lk, d, t, mode in _random_cases(4000):
        st = analyze(lk, t, d, mode)
        classes[lk.grashof] += 1
        if st.flags and not set(st.flags) <= {"P13-at-infinity", "P24-at-infinity"}:
            continue
        th = np.array([st.theta[i] for i in range(1, 5)])
        # closure, straight from the angle conventions
        b = lk.a1 * np.exp(1j * math.radians(th[0]))
        c = b + lk.a2 * np.exp(1j * math.radians(th[0] + th[1]))
        assert abs(abs(c - lk.a4) - lk.a3) <= 1e-10 * lk.scale
        for (i, j), r in ratios_from_centres(lk.a, np.radians(th)).items():
            ref = st.ratios[(i, j)]
            err = abs(float(r) - ref) / max(1.0, abs(ref))
            worst = max(worst, err)
        for i, j in alg.IO_EQUATIONS:
            ref = st.ratios[(j, i)]
            got = float(alg.theta_dot_ratio(lk, i, j, th[i - 1], th[j - 1]))
            worst = max(worst, abs(got - ref) / max(1.0, abs(ref)))
    assert worst < 1e-9, worst
    assert set(classes) == set(GRASHOF_CLASSES), classes
    assert min(classes.values()) >= 20, classes
