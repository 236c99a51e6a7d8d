"""The public practice sets: one per lecture, fresh variants drawn in the page, checked there.

Every parameter of the practice generator lives here, once: the family of link lengths, the
ranges of the givens, each set's questions (labels, units, tolerances), the mistakes each
question recognises and their hints. ``python -m fourbar.content.practice`` writes them as
``docs/assets/practice/practice-sets.js`` (``window.FourbarPracticeSets``); the site build and a
test fail when the committed copy differs (`check`), as for the explorer's kernel
(`fourbar.content.jskernel`). The page's hand-written ``docs/assets/practice/practice.js``
draws a variant with the same generator (`draw`), computes its answers with
``window.FourbarKernel`` and writes the worked solution; this module computes the same
answers with the package (``fourbar analyze --json`` and ``fourbar extrema --json``), so a
test can check that the page and the package agree without reading the page's JavaScript.

The practice family
-------------------
A practice linkage has its lengths in tenths from `LENGTH_MIN` to `LENGTH_MAX`, at least one
of them *not a multiple of 0.25* (2.3, 4.7; `in_practice_family`). A keyed sheet's lengths
are multiples of 0.5 (`fourbar.assign.variants.LENGTH_STEP`) and a Moodle/PrairieLearn pool's
are multiples of 0.25 (`fourbar.assign.pool`), so no practice variant is ever an instructor's
keyed or pooled variant, and none is the running example (5, 6, 8, 2): the three families are
disjoint whatever the seeds. Practice variants are public (the worked solution is in the page);
keyed variants stay private.

The generator
-------------
A variant number n (1 to `MAX_VARIANT`) seeds a 32-bit generator (mulberry32, `Rng`) at
``n * 0x9E3779B1 + salt`` with a salt per set; the draws, in this order, are four lengths
(tenths), theta1 (whole degrees), the mode, then omega1, alpha1 and the coupler point (U, V)
when the set gives them. A draw is rejected and redrawn when no length is outside the 0.25
grid, the class is not one the set is for, the shortest link is not unique, the lengths are
within 0.5 of a change point or a folded chain, the pose is near a singular one (the keyed
sheets' test: a flag, a transmission angle within 20° of 0° or 180°, a1 or a3 within 10° of the
coupler's line, a ratio above 8) or an answer is not finite.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from fourbar.content import generated
from fourbar.errors import FourbarError

VERSION = "fourbar-practice/1"
TARGET = Path("docs/assets/practice/practice-sets.js")
"""Where the generated constants are committed (relative to the repository root)."""

LENGTH_MIN = 10
"""Shortest length, in tenths (1.0)."""
LENGTH_MAX = 90
"""Longest length, in tenths (9.0)."""
MAX_LONGEST_OVER_SHORTEST = 4
"""The longest link is at most this many times the shortest."""
CLOSE_MARGIN = 10
"""The longest link is at least this many tenths shorter than the other three together."""
CHANGE_POINT_MARGIN = 5
"""|s + l - p - q| at least this many tenths (away from a change point)."""
OMEGA1 = (2, 12)
"""Input rate θ̇₁ in rad/s, whole numbers (inclusive)."""
ALPHA1 = (-10, 10)
"""Input acceleration θ̈₁ in rad/s², whole numbers (inclusive)."""
COUPLER_U = (-20, 60)
"""Coupler point U and V in tenths (inclusive)."""
COUPLER_V = (-30, 30)
MAX_VARIANT = 999999
MAX_DRAWS = 2000
"""Draws tried for one variant before giving up (none needs more than a few hundred)."""
MIN_SIN_TRANSMISSION = math.sin(math.radians(20.0))
MIN_SIN_LINE = math.sin(math.radians(10.0))
MAX_RATIO = 8.0
MAX_SIZE = 50.0
"""An answer that is not an angle is at most this large in size (else the draw is rejected)."""
TRAP_SEPARATION = 4.0
"""A mistake is recognised only if its value is this many tolerances from the right answer
and from every mistake listed before it (else it is not a mistake for this variant)."""
DRAWABLE = ("crank-rocker", "drag-link", "rocker-crank", "double-rocker", "triple-rocker")

HINTS = {
    "mode": "That is the value in the other assembly mode. This problem's mode is {mode}: "
            "with P14 → P12 → P23 → P34 turning {turn}, the sign of sin θ₃ is {sign}.",
    "radians": "That is the right angle in radians; this answer is asked in degrees.",
    "tan-radians": "That is tan(θ/2) with θ in degrees read as radians: set the calculator "
                   "to degrees (or convert θ/2 to radians first).",
    "degrees": "That is the right rate in degrees per second; give it in rad/s.",
    "inverted": "That is the inverse ratio: θ̇ᵢ/θ̇ⱼ has the rate of joint i on top.",
    "sign": "The size is right, the sign is not: a ratio or rate is negative when the joints "
            "turn in opposite senses; check the sign convention of the lecture.",
    "absolute": "That is the absolute angle (or rate) of the coupler, measured from the "
                "ground; θ₂ and its rates are measured relative to the input link a₁.",
    "relative": "That uses the relative angle θ₂ (or θ̇₂) where the coupler's absolute "
                "direction φ₂ = θ₁ + θ₂ (or φ̇₂ = θ̇₁ + θ̇₂) is needed.",
    "joint-angle": "That is the joint angle θ₃ (measured from the coupler's direction); the "
                   "transmission angle μ is the interior angle at P23, between 0° and 180°.",
    "supplement": "That is 180° − μ: the transmission angle is the interior angle at P23 "
                  "between the coupler and the output link.",
    "full-angle": "That is tan θ, not the half-angle parameter tan(θ/2).",
    "other-extreme": "That belongs to the other extreme (the minimum for a maximum, or the "
                     "other way round).",
    "wrong": "Not accepted. Check the givens (lengths, θ₁, the mode) and the steps; the "
             "worked solution shows them for this variant.",
    "choice": "Not that class. Compare s + l with p + q (s shortest, l longest) and see which "
              "link is the shortest.",
}
"""What the page says for each recognised mistake (the key is the mistake's kind)."""


@dataclass(frozen=True)
class Question:
    """One answer box: ``kind`` is "angle" (degrees, modulo 360), "number" or "choice"."""

    name: str
    label: str
    unit: str = ""
    kind: str = "number"
    tol_abs: float = 0.0
    tol_rel: float = 0.0
    traps: tuple[str, ...] = ()

    def tolerance(self, value: float) -> float:
        """The accepted distance from the answer ``value``."""
        return max(self.tol_abs, self.tol_rel * abs(value))

    def rule(self) -> str:
        """The tolerance as told to the student."""
        if self.kind == "choice":
            return "pick one"
        parts = []
        if self.tol_rel:
            parts.append(f"{self.tol_rel * 100:g} %")
        if self.tol_abs:
            parts.append(f"{self.tol_abs:g}{'°' if self.unit == '°' else ''}")
        mod = ", modulo 360°" if self.kind == "angle" else ""
        return "accepted within " + " or ".join(parts) + mod


def _angle(name, label, traps):
    return Question(name, label, "°", "angle", tol_abs=0.05, traps=traps)


def _ratio(name, label, traps, unit=""):
    return Question(name, label, unit, "number", tol_abs=0.002, tol_rel=0.002, traps=traps)


@dataclass(frozen=True)
class PracticeSet:
    """One lecture's practice set: the classes it draws, the givens, the questions."""

    name: str
    lecture: str
    title: str
    salt: int
    intro: str
    questions: tuple[Question, ...]
    kinds: tuple[str, ...] = DRAWABLE
    given: tuple[str, ...] = ("theta1", "mode")
    extra: dict = field(default_factory=dict)


SETS: tuple[PracticeSet, ...] = (
    PracticeSet(
        "positions", "01-the-planar-4r", "Positions, Grashof class, range of motion", 101,
        "Solve the pose and classify the linkage.",
        (Question("grashof", "Grashof class", kind="choice"),
         _angle("theta4", "θ₄ in degrees", ("mode", "radians", "sign")),
         _angle("theta2", "θ₂ in degrees (relative to a₁)", ("absolute", "mode", "radians")),
         Question("swing", "The input's swing θ₁,max − θ₁,min in degrees (the range that "
                  "holds the given θ₁)", "°", "number", tol_abs=0.05, traps=("radians",))),
        kinds=("rocker-crank", "double-rocker", "triple-rocker")),
    PracticeSet(
        "io-equations", "02-algebraic-io-equations", "Half-angle parameters", 202,
        "Find the tangent half-angle parameters vᵢ = tan(θᵢ/2) of the pose.",
        (_ratio("v4", "v₄ = tan(θ₄/2)", ("mode", "tan-radians", "full-angle", "sign")),
         _ratio("v2", "v₂ = tan(θ₂/2)", ("absolute", "mode", "tan-radians")))),
    PracticeSet(
        "velocity-ratios", "03-velocity", "Velocity ratios", 303,
        "Find the velocity ratios and the coupler's relative rate.",
        (_ratio("r41", "θ̇₄/θ̇₁", ("inverted", "sign", "mode")),
         _ratio("r32", "θ̇₃/θ̇₂", ("inverted", "sign", "mode")),
         _ratio("omega2", "θ̇₂ in rad/s (relative to a₁)", ("absolute", "degrees", "mode",
                                                            "sign"), "rad/s")),
        given=("theta1", "mode", "omega1")),
    PracticeSet(
        "instant-centres", "04-instant-centres", "Instant centres", 404,
        "Locate two instant centres (ground frame: P14 at the origin, P34 at (a₄, 0)) and "
        "read a ratio from them.",
        (_ratio("p13x", "x of P13 (it lies on the ground line)", ("mode", "sign")),
         _ratio("p24y", "y of P24", ("mode", "sign")),
         _ratio("r41", "θ̇₄/θ̇₁ = P13/(P13 − a₄)", ("inverted", "sign", "mode")))),
    PracticeSet(
        "extreme-ratios", "05-extreme-ratios", "Extreme velocity ratios", 505,
        "The input turns fully. Over a full turn in the given mode, find the extremes of the "
        "velocity ratio θ̇₄/θ̇₁.",
        (_ratio("rmax", "Largest θ̇₄/θ̇₁", ("inverted", "other-extreme", "sign")),
         _angle("thmax", "θ₁ where it occurs, in degrees", ("mode", "radians",
                                                              "other-extreme")),
         _ratio("rmin", "Smallest θ̇₄/θ̇₁", ("inverted", "other-extreme", "sign"))),
        kinds=("crank-rocker", "drag-link"), given=("mode",)),
    PracticeSet(
        "acceleration", "06-acceleration", "Angular accelerations", 606,
        "Find the angular accelerations for the given input rate and acceleration.",
        (_ratio("alpha4", "θ̈₄ in rad/s²", ("mode", "sign", "degrees"), "rad/s²"),
         _ratio("alpha2", "θ̈₂ in rad/s² (relative to a₁)", ("absolute", "mode", "sign"),
                "rad/s²")),
        given=("theta1", "mode", "omega1", "alpha1")),
    PracticeSet(
        "transmission", "07-transmission", "Transmission angle", 707,
        "The input turns fully. Find the transmission angle μ (at P23, between the coupler "
        "and the output link, 0° to 180°) at the pose, and its smallest value over a full turn.",
        (_angle("mu", "μ at the pose, in degrees", ("joint-angle", "supplement", "radians")),
         Question("mumin", "Smallest μ over a full turn, in degrees", "°", "number",
                  tol_abs=0.05, traps=("other-extreme", "supplement", "radians"))),
        kinds=("crank-rocker", "drag-link")),
    PracticeSet(
        "coupler-point", "08-coupler-curves", "A coupler point", 808,
        "The coupler point C is at (U, V) in the coupler's frame (origin P12, x axis from P12 "
        "towards P23, y axis to its left). Find where it is and how fast it moves.",
        (_ratio("cx", "x of C", ("mode", "relative")),
         _ratio("cy", "y of C", ("mode", "relative")),
         _ratio("speed", "Speed of C (length units per second)", ("mode", "relative",
                                                                 "degrees"))),
        given=("theta1", "mode", "omega1", "coupler")),
    PracticeSet(
        "jerk", "09-jerk", "Jerk at constant input speed", 909,
        "The input turns at the constant rate θ̇₁ (θ̈₁ = 0, no input jerk).",
        (_ratio("alpha4", "θ̈₄ in rad/s²", ("mode", "sign", "degrees"), "rad/s²"),
         _ratio("jerk4", "θ⃛₄ in rad/s³", ("mode", "sign", "degrees"), "rad/s³")),
        given=("theta1", "mode", "omega1")),
)
BY_NAME = {s.name: s for s in SETS}


# -- the generator ------------------------------------------------------------------------------

_M32 = 0xFFFFFFFF


def _imul(a: int, b: int) -> int:
    return (a * b) & _M32


class Rng:
    """mulberry32, bit for bit as in the page (``Math.imul`` and unsigned shifts on 32-bit
    words)."""

    def __init__(self, seed: int):
        self.state = seed & _M32

    def next(self) -> float:
        """A number in [0, 1) (a multiple of 2⁻³²)."""
        self.state = (self.state + 0x6D2B79F5) & _M32
        a = self.state
        t = _imul(a ^ (a >> 15), 1 | a)
        t = ((t + _imul(t ^ (t >> 7), 61 | t)) & _M32) ^ t
        return ((t ^ (t >> 14)) & _M32) / 4294967296.0

    def below(self, n: int) -> int:
        """An integer in [0, n) (exact: the product is below 2⁵³)."""
        return math.floor(self.next() * n)

    def between(self, lo: int, hi: int) -> int:
        """An integer in [lo, hi]."""
        return lo + self.below(hi - lo + 1)


def seed_of(ps: PracticeSet, variant: int) -> int:
    """The generator's seed for a set's variant number."""
    return (variant * 0x9E3779B1 + ps.salt) & _M32


def in_practice_family(links) -> bool:
    """True for lengths of the practice family: some length is not a multiple of 0.25 (a
    keyed sheet's are multiples of 0.5, a pool's of 0.25: neither is ever in it)."""
    return any(abs(4.0 * x - round(4.0 * x)) > 1e-9 for x in links)


def grashof_tenths(t: list[int]) -> str | None:
    """The Grashof class of lengths in tenths (integer arithmetic, so page and package agree
    exactly), or None when the lengths are not drawable (see the module docstring)."""
    s, l = min(t), max(t)
    total = sum(t)
    if t.count(s) != 1 or l > MAX_LONGEST_OVER_SHORTEST * s or l + CLOSE_MARGIN > total - l:
        return None
    excess = 2 * (s + l) - total  # (s + l) - (p + q)
    if abs(excess) < 2 * CHANGE_POINT_MARGIN:
        return None
    if excess > 0:
        return "triple-rocker"
    return ("crank-rocker", "double-rocker", "rocker-crank", "drag-link")[t.index(s)]


def _draw_givens(ps: PracticeSet, rng: Rng) -> dict | None:
    t = [rng.between(LENGTH_MIN, LENGTH_MAX) for _ in range(4)]
    params = {"links": [x / 10.0 for x in t], "theta1": float(rng.below(360)),
              "mode": ("minus", "plus")[rng.below(2)]}
    if "omega1" in ps.given:
        params["omega1"] = float(rng.between(*OMEGA1))
    if "alpha1" in ps.given:
        params["alpha1"] = float(rng.between(*ALPHA1))
    if "coupler" in ps.given:
        params["coupler"] = [rng.between(*COUPLER_U) / 10.0, rng.between(*COUPLER_V) / 10.0]
    if all(x % 5 == 0 for x in t):
        return None
    kind = grashof_tenths(t)
    if kind is None or kind not in ps.kinds:
        return None
    params["kind"] = kind
    return params


# -- the package's answers ----------------------------------------------------------------------


def package_json(args: list[str]) -> dict:
    """The JSON that ``fourbar ARGS --json`` prints (run in this process); FourbarError if the
    command fails (exit status 2)."""
    from fourbar.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([*args, "--json"])
    if code != 0:
        raise FourbarError(err.getvalue().strip() or f"fourbar {' '.join(args)} failed")
    return json.loads(out.getvalue())


def _num(x: float) -> str:
    return repr(float(x))


def analyze_json(params: dict, mode: str | None = None, theta1: float | None = None,
                 alpha1: float | None = None) -> dict:
    """``fourbar analyze`` of a variant (optionally in another mode or pose)."""
    a = params["links"]
    args = ["analyze", *map(_num, a), "--theta1", _num(params["theta1"] if theta1 is None
                                                      else theta1),
            "--mode", mode or params["mode"], "--omega1", _num(params.get("omega1", 1.0)),
            "--alpha1", _num(params.get("alpha1", 0.0) if alpha1 is None else alpha1)]
    if "coupler" in params:
        args += ["--coupler", *map(_num, params["coupler"])]
    return package_json(args)


def other(mode: str) -> str:
    return "plus" if mode == "minus" else "minus"


def _wrap(x: float) -> float:
    return x % 360.0


def _mode_extremes(ext: dict, mode: str) -> tuple[dict, dict] | None:
    entry = next(m for m in ext["modes"] if m["mode"] == mode)
    hi = [e for e in entry["ratio_extrema"] if e["kind"] == "max"]
    lo = [e for e in entry["ratio_extrema"] if e["kind"] == "min"]
    if len(hi) != 1 or len(lo) != 1:
        return None
    return hi[0], lo[0]


class Solved:
    """A variant solved by the package: ``values[q]`` is question q's answer and
    ``traps[q]`` the mistaken values it recognises, ``{kind: value}``, kept by the rule of
    `TRAP_SEPARATION` (the page keeps the same ones)."""

    variant: int = 0
    """The variant number it was drawn for (set by `draw`)."""

    def __init__(self, ps: PracticeSet, params: dict, an: dict | None = None):
        self.ps, self.params = ps, params
        self.an = analyze_json(params) if an is None else an
        self.ao = analyze_json(params, mode=other(params["mode"]))
        raw_values, raw_traps = _SOLVERS[ps.name](self)
        self.values: dict[str, float | str] = raw_values
        self.traps: dict[str, dict[str, float]] = {}
        for q in ps.questions:
            self.traps[q.name] = keep_traps(q, raw_values[q.name], raw_traps.get(q.name, {}))

    def ok(self) -> bool:
        """Every answer finite (and not huge), every mistaken value finite."""
        for q in self.ps.questions:
            v = self.values[q.name]
            if q.kind == "choice":
                continue
            if v is None or not math.isfinite(v) or (q.kind != "angle" and abs(v) > MAX_SIZE):
                return False
        return True


def distance(q: Question, x: float, y: float) -> float:
    """|x - y|, modulo 360 for an angle."""
    d = abs(x - y)
    return min(d % 360.0, 360.0 - d % 360.0) if q.kind == "angle" else d


def keep_traps(q: Question, value, raw: dict[str, float]) -> dict[str, float]:
    """The mistaken values of ``q`` that count, in the order of ``q.traps``: finite, and at
    least `TRAP_SEPARATION` tolerances from the answer and from those kept before."""
    if q.kind == "choice":
        return {}
    kept: dict[str, float] = {}
    sep = TRAP_SEPARATION * q.tolerance(value)
    for kind in q.traps:
        t = raw.get(kind)
        if t is None or not math.isfinite(t):
            continue
        if distance(q, t, value) <= sep or any(distance(q, t, k) <= sep
                                                for k in kept.values()):
            continue
        kept[kind] = t
    return kept


def _in_range(params: dict) -> bool:
    """False when theta1 lies outside the input's range of motion: a shortcut only (the
    analysis would fail there, and a pose at a limit is flagged), so the page need not take it."""
    from fourbar import Linkage

    rom = Linkage(*params["links"]).range_of_motion(1)
    t1 = params["theta1"]
    return rom is None or any(lo < t1 + k * 360.0 < hi for lo, hi in rom for k in (-1, 0, 1))


def _pose_ok(an: dict) -> bool:
    th = {int(k): math.radians(v) for k, v in an["theta"].items()}
    r = an["ratios"]
    return (not an["flags"] and abs(math.sin(th[3])) >= MIN_SIN_TRANSMISSION
            and abs(math.sin(th[2])) >= MIN_SIN_LINE
            and abs(math.sin(th[4] - th[1])) >= MIN_SIN_LINE
            and all(r[f"{i}/1"] is not None and abs(r[f"{i}/1"]) <= MAX_RATIO
                    for i in (2, 3, 4)))


def _deg_traps(value: float) -> dict[str, float]:
    return {"radians": math.radians(value), "sign": _wrap(-value)}


def _solve_positions(s: Solved):
    an, ao, p = s.an, s.ao, s.params
    from fourbar import Linkage

    t1 = p["theta1"]
    rom = Linkage(*p["links"]).range_of_motion(1) or []
    swing = math.nan
    for lo, hi in rom:
        if any(lo <= t1 + k * 360.0 <= hi for k in (-1, 0, 1)):
            swing = hi - lo
    th = an["theta"]
    values = {"grashof": an["grashof"], "theta4": th["4"], "theta2": th["2"], "swing": swing}
    traps = {
        "theta4": {"mode": ao["theta"]["4"], **_deg_traps(th["4"])},
        "theta2": {"absolute": _wrap(t1 + th["2"]), "mode": ao["theta"]["2"],
                   "radians": math.radians(th["2"])},
        "swing": {"radians": math.radians(swing)},
    }
    return values, traps


def _tan_half_deg_as_rad(deg: float) -> float:
    return math.tan(deg / 2.0)


def _solve_io(s: Solved):
    an, ao = s.an, s.ao
    th = an["theta"]
    v4, v2 = an["v"]["4"], an["v"]["2"]
    values = {"v4": v4, "v2": v2}
    traps = {
        "v4": {"mode": ao["v"]["4"], "tan-radians": _tan_half_deg_as_rad(th["4"]),
               "full-angle": math.tan(math.radians(th["4"])), "sign": -v4 if v4 else None},
        "v2": {"absolute": math.tan(math.radians(s.params["theta1"] + th["2"]) / 2.0),
               "mode": ao["v"]["2"], "tan-radians": _tan_half_deg_as_rad(th["2"])},
    }
    return values, traps


def _inv(x):
    return 1.0 / x if x else None


def _solve_velocity(s: Solved):
    an, ao = s.an, s.ao
    r41, r32, w2 = an["ratios"]["4/1"], an["ratios"]["3/2"], an["omega"]["2"]
    values = {"r41": r41, "r32": r32, "omega2": w2}
    traps = {
        "r41": {"inverted": _inv(r41), "sign": -r41, "mode": ao["ratios"]["4/1"]},
        "r32": {"inverted": _inv(r32), "sign": -r32, "mode": ao["ratios"]["3/2"]},
        "omega2": {"absolute": an["omega"]["1"] + w2, "degrees": math.degrees(w2),
                   "mode": ao["omega"]["2"], "sign": -w2},
    }
    return values, traps


def _icv(an: dict, name: str, k: int) -> float | None:
    p = an["icv"][name]
    return None if p is None else p[k]


def _solve_centres(s: Solved):
    an, ao = s.an, s.ao
    x13, y24, r41 = _icv(an, "P13", 0), _icv(an, "P24", 1), an["ratios"]["4/1"]
    values = {"p13x": math.nan if x13 is None else x13,
              "p24y": math.nan if y24 is None else y24, "r41": r41}
    traps = {
        "p13x": {"mode": _icv(ao, "P13", 0), "sign": -x13 if x13 else None},
        "p24y": {"mode": _icv(ao, "P24", 1), "sign": -y24 if y24 else None},
        "r41": {"inverted": _inv(r41), "sign": -r41, "mode": ao["ratios"]["4/1"]},
    }
    return values, traps


def _solve_extremes(s: Solved):
    p = s.params
    ext = package_json(["extrema", *map(_num, p["links"])])
    mine, theirs = _mode_extremes(ext, p["mode"]), _mode_extremes(ext, other(p["mode"]))
    if mine is None or theirs is None:
        return {"rmax": math.nan, "thmax": math.nan, "rmin": math.nan}, {}
    hi, lo = mine
    values = {"rmax": hi["ratio"], "thmax": hi["theta1"], "rmin": lo["ratio"]}
    traps = {
        "rmax": {"inverted": _inv(hi["ratio"]), "other-extreme": lo["ratio"],
                 "sign": -hi["ratio"]},
        "thmax": {"mode": theirs[0]["theta1"], "radians": math.radians(hi["theta1"]),
                  "other-extreme": lo["theta1"]},
        "rmin": {"inverted": _inv(lo["ratio"]), "other-extreme": hi["ratio"],
                 "sign": -lo["ratio"]},
    }
    return values, traps


def _solve_acceleration(s: Solved):
    an, ao = s.an, s.ao
    a4, a2 = an["alpha"]["4"], an["alpha"]["2"]
    values = {"alpha4": a4, "alpha2": a2}
    traps = {
        "alpha4": {"mode": ao["alpha"]["4"], "sign": -a4, "degrees": math.degrees(a4)},
        "alpha2": {"absolute": an["alpha"]["1"] + a2, "mode": ao["alpha"]["2"], "sign": -a2},
    }
    return values, traps


def _solve_transmission(s: Solved):
    an, p = s.an, s.params
    mu = an["transmission"]  # the same in both modes (mirror images): no mode mistake
    ends = [analyze_json(p, theta1=t)["transmission"] for t in (0.0, 180.0)]
    mumin, mumax = min(ends), max(ends)
    values = {"mu": mu, "mumin": mumin}
    traps = {
        "mu": {"joint-angle": _wrap(an["theta"]["3"]),
               "supplement": 180.0 - mu, "radians": math.radians(mu)},
        "mumin": {"other-extreme": mumax, "supplement": 180.0 - mumin,
                  "radians": math.radians(mumin)},
    }
    return values, traps


def _coupler_relative(an: dict, u: float, v: float) -> tuple[float, float, float]:
    """The coupler point and its speed with θ₂ and θ̇₂ taken for the coupler's absolute angle
    and rate (the "relative" mistake)."""
    px, py = an["icv"]["P12"]
    t2 = math.radians(an["theta"]["2"])
    c, sn = math.cos(t2), math.sin(t2)
    rx, ry = u * c - v * sn, u * sn + v * c
    w1, w2 = an["omega"]["1"], an["omega"]["2"]
    # true offset from P12, rotated by the (wrong) relative rate
    cx, cy = an["coupler"]["xy"]
    ox, oy = cx - px, cy - py
    vx, vy = -w1 * py - w2 * oy, w1 * px + w2 * ox
    return px + rx, py + ry, math.hypot(vx, vy)


def _solve_coupler(s: Solved):
    an, ao = s.an, s.ao
    u, v = s.params["coupler"]
    cx, cy = an["coupler"]["xy"]
    speed = math.hypot(*an["coupler"]["v"])
    rx, ry, rspeed = _coupler_relative(an, u, v)
    values = {"cx": cx, "cy": cy, "speed": speed}
    traps = {
        "cx": {"mode": ao["coupler"]["xy"][0], "relative": rx},
        "cy": {"mode": ao["coupler"]["xy"][1], "relative": ry},
        "speed": {"mode": math.hypot(*ao["coupler"]["v"]), "relative": rspeed,
                  "degrees": math.degrees(speed)},
    }
    return values, traps


def _solve_jerk(s: Solved):
    an, ao = s.an, s.ao
    a4, j4 = an["alpha"]["4"], an["jerk"]["4"]
    values = {"alpha4": a4, "jerk4": j4}
    traps = {
        "alpha4": {"mode": ao["alpha"]["4"], "sign": -a4, "degrees": math.degrees(a4)},
        "jerk4": {"mode": ao["jerk"]["4"], "sign": -j4, "degrees": math.degrees(j4)},
    }
    return values, traps


_SOLVERS: dict[str, Callable[[Solved], tuple[dict, dict]]] = {
    "positions": _solve_positions, "io-equations": _solve_io,
    "velocity-ratios": _solve_velocity, "instant-centres": _solve_centres,
    "extreme-ratios": _solve_extremes, "acceleration": _solve_acceleration,
    "transmission": _solve_transmission, "coupler-point": _solve_coupler,
    "jerk": _solve_jerk,
}


def draw(ps: PracticeSet | str, variant: int) -> Solved:
    """Variant ``variant`` of a practice set, drawn exactly as the page draws it and solved by
    the package (``fourbar analyze``/``extrema``)."""
    ps = BY_NAME[ps] if isinstance(ps, str) else ps
    if not (isinstance(variant, int) and 1 <= variant <= MAX_VARIANT):
        raise FourbarError(f"variant {variant!r}: a whole number from 1 to {MAX_VARIANT}")
    rng = Rng(seed_of(ps, variant))
    for _ in range(MAX_DRAWS):
        params = _draw_givens(ps, rng)
        if params is None or not _in_range(params):
            continue
        try:
            an = analyze_json(params)
            if not _pose_ok(an):
                continue
            s = Solved(ps, params, an)
        except FourbarError:
            continue
        if s.ok():
            s.variant = variant
            return s
    raise FourbarError(f"practice set {ps.name!r}: no acceptable variant {variant} in "
                       f"{MAX_DRAWS} draws")


# -- the generated JavaScript -------------------------------------------------------------------


def constants() -> dict:
    """Everything the page's generator and checker read (JSON-able, deterministic)."""
    return {
        "VERSION": VERSION, "LENGTH_MIN": LENGTH_MIN, "LENGTH_MAX": LENGTH_MAX,
        "MAX_LONGEST_OVER_SHORTEST": MAX_LONGEST_OVER_SHORTEST, "CLOSE_MARGIN": CLOSE_MARGIN,
        "CHANGE_POINT_MARGIN": CHANGE_POINT_MARGIN, "OMEGA1": list(OMEGA1),
        "ALPHA1": list(ALPHA1), "COUPLER_U": list(COUPLER_U), "COUPLER_V": list(COUPLER_V),
        "MAX_VARIANT": MAX_VARIANT, "MAX_DRAWS": MAX_DRAWS,
        "MIN_SIN_TRANSMISSION": MIN_SIN_TRANSMISSION, "MIN_SIN_LINE": MIN_SIN_LINE,
        "MAX_RATIO": MAX_RATIO, "MAX_SIZE": MAX_SIZE, "TRAP_SEPARATION": TRAP_SEPARATION,
        "DRAWABLE": list(DRAWABLE), "HINTS": HINTS,
        "SETS": {s.name: {
            "lecture": s.lecture, "title": s.title, "salt": s.salt, "intro": s.intro,
            "kinds": list(s.kinds), "given": list(s.given),
            "questions": [{"name": q.name, "label": q.label, "unit": q.unit, "kind": q.kind,
                           "tol_abs": q.tol_abs, "tol_rel": q.tol_rel, "traps": list(q.traps),
                           "rule": q.rule()} for q in s.questions]} for s in SETS},
    }


def generate() -> str:
    """The generated file's text (deterministic)."""
    body = json.dumps(constants(), ensure_ascii=False, indent=1, sort_keys=False)
    return ("/* practice-sets.js: GENERATED by `python -m fourbar.content.practice` from\n"
            "   fourbar/content/practice.py (the practice sets' one source). Do not edit: the\n"
            "   site build fails when this file is stale. */\n"
            f"window.FourbarPracticeSets = {body};\n")


def check(root: Path) -> str | None:
    """None if ``root / TARGET`` is the generated text, else a one-line reason."""
    return generated.check(root, TARGET, generate(), "python -m fourbar.content.practice")


def write(root: Path) -> Path:
    """Write the generated constants under ``root`` (unchanged bytes are not rewritten)."""
    return generated.write(root, TARGET, generate())


def main(argv: list[str] | None = None) -> int:
    """``python -m fourbar.content.practice [--check] [ROOT]``: write (or check) the file."""
    return generated.main(argv, check, write)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
