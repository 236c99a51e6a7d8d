"""Configurations for checking the page's kinematics (``fourbar-kernel.js``) against the package,
and the comparison itself; shared by the Node test (``test_explorer_kernel.py``) and the browser
test of the explorer's contract (``test_browser.py``).

The configurations cover every Grashof class (a change-point linkage built exactly), both modes,
theta1 = 0 and 180, the ends of a rocker's range (dead centres: exactly, and 1e-9 to 1e-3 deg
inside), the output's toggles (where theta4' = 0, found by bisection on ``fourbar.analyze``) and
random angles, with random input rates. Expected values come from ``fourbar analyze --json``'s
own dict (``fourbar.commands.analyze.as_dict``) and ``fourbar.extrema``.
"""

from __future__ import annotations

import math
import random

from fourbar import GRASHOF_CLASSES, Linkage, analyze
from fourbar.commands._common import jsonable
from fourbar.commands.analyze import as_dict
from fourbar.errors import FourbarError
from fourbar.extrema import extrema

#: Relative tolerance of the comparison (issue 17); a value is also accepted within this much
#: of the largest magnitude of its own family (the four rates, the twelve ratios, ...), so
#: that a value that is zero up to rounding is not held to a relative digit it cannot have.
REL = 1e-9
#: Within ``near`` degrees of a dead centre or toggle a rate grows like near^(-1/2) and its
#: sensitivity to the last bit of the angles like 1/near: there two correct implementations
#: (Python's libm and the browser's) agree only to about 1e-16 rad / near. The tolerance is
#: then REL * max(1, CONDITION / near) (1e-9 down to 1e-4 deg away, 1e-5 at 1e-9 deg).
CONDITION = 1e-4
#: Extrema: theta1 to this many degrees.
EXTREMA_DEG = 1e-6


def linkage_of_class(cls: str, rng: random.Random) -> tuple[float, ...]:
    """Random link lengths of Grashof class ``cls`` (a change point exactly, in dyadic numbers)."""
    if cls == "change-point":
        s, p = rng.randint(1, 8) / 4, rng.randint(9, 16) / 4
        q = rng.randint(9, 16) / 4
        ln = p + q - s
        a = [s, p, q, ln]
        rng.shuffle(a)
        return tuple(a)
    for _ in range(100_000):
        a = tuple(round(rng.uniform(0.5, 10.0), 3) for _ in range(4))
        try:
            if Linkage(*a).grashof == cls:
                return a
        except FourbarError:
            continue
    raise AssertionError(f"no linkage of class {cls}")


def _toggle_angles(lk: Linkage, mode: str) -> list[float]:
    """theta1 where theta4' changes sign (the output's toggles), by bisection on analyze."""
    rom = lk.range_of_motion(1) or [(-180.0, 180.0)]
    out = []
    for lo, hi in rom:
        n = 90
        ts = [lo + (hi - lo) * (k + 0.5) / n for k in range(n)]
        ws = [analyze(lk, t, mode=mode).omega[4] for t in ts]
        for k in range(n - 1):
            if ws[k] * ws[k + 1] < 0:
                x0, x1, w0 = ts[k], ts[k + 1], ws[k]
                for _ in range(60):
                    xm = 0.5 * (x0 + x1)
                    wm = analyze(lk, xm, mode=mode).omega[4]
                    if (wm > 0) == (w0 > 0):
                        x0, w0 = xm, wm
                    else:
                        x1 = xm
                out.append(0.5 * (x0 + x1))
    return out


def configurations(n_linkages: int = 12, seed: int = 17) -> list[dict]:
    """Configurations ``{"a", "theta1", "mode", "omega1", "alpha1"}`` (at least 1000 with the
    defaults), each in the range of motion of its linkage."""
    rng = random.Random(seed)
    out: list[dict] = []
    for cls in GRASHOF_CLASSES:
        for _ in range(n_linkages // 2):
            a = linkage_of_class(cls, rng)
            lk = Linkage(*a)
            rom = lk.range_of_motion(1)
            for mode in ("minus", "plus"):
                # (angle, its distance in degrees from a singular pose, or None)
                angles = [(t, None) for t in (0.0, 180.0, 90.0, -90.0, 45.0)]
                for lo, hi in rom or []:
                    for end, inward in ((lo, 1.0), (hi, -1.0)):
                        angles += [(end, None)] + [(end + inward * d, d)
                                                   for d in (1e-9, 1e-6, 1e-3, 0.1)]
                # the output's toggles are irrational angles: next to them, not on them (on a
                # rounded toggle, whether theta4' is zero is decided by the last bit)
                for t in _toggle_angles(lk, mode):
                    angles += [(t + 1e-7, 1e-7), (t - 1e-4, 1e-4)]
                spans = rom or [(-180.0, 180.0)]
                for _ in range(6):
                    lo, hi = rng.choice(spans)
                    angles.append((rng.uniform(lo, hi), None))
                for t, near in angles:
                    if any(lo <= t <= hi or lo <= t + 360 <= hi or lo <= t - 360 <= hi
                           for lo, hi in (rom or [(-180.0, 180.0)])):
                        out.append({"a": list(a), "theta1": t, "mode": mode,
                                    "omega1": round(rng.uniform(-20, 20), 3),
                                    "alpha1": round(rng.uniform(-50, 50), 3), "near": near})
    return out


def expected(cfg: dict) -> dict:
    """``fourbar analyze --json`` for one configuration, or ``{"error": kind}``."""
    try:
        st = analyze(Linkage(*cfg["a"]), cfg["theta1"], 1, cfg["mode"], cfg["omega1"],
                     cfg["alpha1"])
    except FourbarError as exc:
        return {"error": type(exc).__name__}
    return jsonable(as_dict(st))  # type: ignore[return-value]


_FAMILIES = ("theta", "v", "ratios", "omega", "alpha")


def tolerance(cfg: dict) -> float:
    """The relative tolerance for one configuration (:data:`REL`, :data:`CONDITION`)."""
    near = cfg.get("near")
    return REL * max(1.0, CONDITION / near) if near else REL


def differences(want: dict, got: dict, rel: float = REL) -> tuple[list[str], float]:
    """Where ``got`` (the page's) differs from ``want`` (the package's), and the largest
    relative difference seen (relative to the value itself). ``v`` = tan(theta/2) is compared
    through its angle (it is infinite at 180 deg, and its relative error unbounded next to it).
    """
    bad: list[str] = []
    worst = 0.0
    if "error" in want or "error" in got:
        return ([] if ("error" in want) == ("error" in got) else [f"error {want} vs {got}"]), 0.0
    for key in ("linkage", "grashof", "driver", "mode", "flags"):
        if want[key] != got[key]:
            bad.append(f"{key}: {want[key]!r} vs {got[key]!r}")

    def num(path: str, w, g, scale: float, angle: bool = False) -> None:
        nonlocal worst
        if w is None or g is None:
            if (w is None) != (g is None):
                bad.append(f"{path}: {w} vs {g}")
            return
        if angle:  # [0, 360): 359.999... and 0 are the same angle
            g = w + math.remainder(g - w, 360.0)
        if w != 0:
            worst = max(worst, abs(g - w) / abs(w))
        if not abs(g - w) <= rel * max(abs(w), scale):
            bad.append(f"{path}: {w!r} vs {g!r}")

    def as_angle(v):  # v = tan(theta/2) as theta in degrees; null (infinite) is 180
        return 180.0 if v is None else math.degrees(2 * math.atan(v))

    for k, w in want["v"].items():
        num(f"v[{k}] as an angle", as_angle(w), as_angle(got["v"].get(k)), 360.0, True)
    for fam in _FAMILIES:
        if fam == "v":
            continue
        vals = [abs(v) for v in want[fam].values() if v is not None]
        scale = max(vals, default=0.0) if fam != "ratios" else 0.0
        if fam == "theta":
            scale = 360.0
        for k, w in want[fam].items():
            num(f"{fam}[{k}]", w, got[fam].get(k, "missing"), scale, fam == "theta")
    size = sum(want["linkage"])
    for k, w in want["icv"].items():
        g = got["icv"].get(k)
        if w is None or g is None:
            if (w is None) != (g is None):
                bad.append(f"icv[{k}]: {w} vs {g}")
            continue
        sc = size if math.hypot(*w) < 1e6 * size else 0.0
        for c in range(2):
            num(f"icv[{k}][{c}]", w[c], g[c], sc)
    for line, d in want["kennedy"].items():
        for k, w in d.items():
            num(f"kennedy[{line}][{k}]", w, got["kennedy"][line][k], size)
    wa, ga = want["collineation_axis"], got["collineation_axis"]
    if (wa is None) != (ga is None):
        bad.append(f"collineation_axis: {wa} vs {ga}")
    elif wa is not None:
        # the same line: the direction to 1e-9 and the page's point on the package's line
        for c in range(2):
            num(f"collineation_axis.direction[{c}]", wa["direction"][c], ga["direction"][c], 1.0)
        dx, dy = wa["direction"]
        off = (ga["point"][0] - wa["point"][0]) * dy - (ga["point"][1] - wa["point"][1]) * dx
        if abs(off) > rel * max(size, math.hypot(*wa["point"])):
            bad.append(f"collineation_axis: the point is {off} off the line")
    return bad, worst


def extrema_linkages(n: int = 100, seed: int = 1717) -> list[list[float]]:
    """``n`` random linkages (every class but the change point, whose flat poses the package
    leaves out with a note) for the extrema check."""
    rng = random.Random(seed)
    classes = [c for c in GRASHOF_CLASSES if c != "change-point"]
    return [list(linkage_of_class(classes[k % len(classes)], rng)) for k in range(n)]


def expected_extrema(a: list[float]) -> dict:
    return jsonable(extrema(Linkage(*a)).to_dict())  # type: ignore[return-value]


def extrema_differences(want: dict, got: dict) -> tuple[list[str], float]:
    """Differences between two ``fourbar extrema --json`` objects: the same poses (count and
    kind) per mode, theta1 within :data:`EXTREMA_DEG`, the values to 1e-6 relative."""
    bad: list[str] = []
    worst = 0.0
    for wm, gm in zip(want["modes"], got["modes"], strict=True):
        for key in ("ratio_extrema", "unit_ratio", "alpha4_extrema"):
            w, g = wm[key], gm[key]
            if len(w) != len(g):
                bad.append(f"{wm['mode']} {key}: {len(w)} poses vs {len(g)}: "
                           f"{[e['theta1'] for e in w]} vs {[e['theta1'] for e in g]}")
                continue
            for x, y in zip(w, g, strict=True):
                d = abs(math.remainder(x["theta1"] - y["theta1"], 360.0))
                worst = max(worst, d)
                if d > EXTREMA_DEG:
                    bad.append(f"{wm['mode']} {key}: theta1 {x['theta1']} vs {y['theta1']}")
                if x.get("kind") != y.get("kind"):
                    bad.append(f"{wm['mode']} {key} at {x['theta1']}: kind {x.get('kind')} vs "
                               f"{y.get('kind')}")
                for f in ("ratio", "omega4", "alpha4"):
                    if f in x and abs(x[f] - y[f]) > 1e-6 * max(1.0, abs(x[f])):
                        bad.append(f"{wm['mode']} {key} at {x['theta1']}: {f} {x[f]} vs {y[f]}")
    return bad, worst
