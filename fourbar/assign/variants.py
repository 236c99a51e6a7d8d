"""Drawing each student's variant from a private seed and the student's id.

The draws come from a keyed hash: HMAC-SHA256 with the instructor's seed as the key and the
set, the Grashof class and the student id as the message, stretched by a block counter. Without
the seed nobody can compute a variant, so one student cannot derive another's; with it the same
student always gets the same variant.

Values are those an exam would use: link lengths in steps of 0.5 between 1 and 12, a whole-degree
input angle at least 5° inside the range of motion, an integer input rate. A draw is rejected and
redrawn when the pose is near a singularity (any flag of
[`fourbar.analyze`][fourbar.kinematics.state.analyze], a transmission angle within 20° of 0° or
180°, a1 or a3 within 10° of the coupler's line or of each other's direction, a velocity ratio above
8), when the set's own test fails, or when another student has the same problem already (a mirror
image counts as the same problem).
"""

from __future__ import annotations

import functools
import hashlib
import hmac
import itertools
import math
from collections.abc import Iterator

import numpy as np

from fourbar import Linkage
from fourbar.assign.kernel import angles, basis, mode_sign
from fourbar.assign.sets import DRAWABLE, ProblemSet
from fourbar.assign.work import Work
from fourbar.errors import FourbarError

LENGTH_STEP = 0.5
LENGTH_MIN = 1.0
LENGTH_MAX = 12.0
_N_LENGTHS = int(round((LENGTH_MAX - LENGTH_MIN) / LENGTH_STEP)) + 1
MAX_RATIO_LONGEST_SHORTEST = 5.0
ANGLE_MARGIN = 5  # degrees inside the range of motion
OMEGA1 = (2, 20)  # rad/s, integers
ALPHA1 = (-20, 20)  # rad/s^2, integers
MAX_ATTEMPTS = 5000
MAX_RATIO = 8.0  # |theta_i'/theta1'| for i = 2, 3, 4
_SIN20 = math.sin(math.radians(20.0))
_SIN10 = math.sin(math.radians(10.0))
VERSION = b"fourbar-assign/1"


class KeyedStream:
    """Uniform integers from HMAC-SHA256(seed, label || counter) blocks (four 64-bit words each)."""

    def __init__(self, seed: str, label: str):
        self._base = hmac.new(seed.encode("utf-8"), VERSION + b"\0" + label.encode("utf-8"),
                              hashlib.sha256)
        self._block = 0
        self._words: list[int] = []

    def _word(self) -> int:
        if not self._words:
            h = self._base.copy()
            h.update(b"\0" + self._block.to_bytes(8, "big"))
            d = h.digest()
            self._words = [int.from_bytes(d[i:i + 8], "big") for i in (24, 16, 8, 0)]
            self._block += 1
        return self._words.pop()

    def below(self, n: int) -> int:
        """An integer in [0, n) (bias below n / 2^64)."""
        return self._word() % n

    def between(self, lo: int, hi: int) -> int:
        """An integer in [lo, hi]."""
        return lo + self.below(hi - lo + 1)


def grashof_of(a: tuple[float, ...]) -> tuple[str, float]:
    """Grashof class of lengths ``a`` ([`fourbar.Linkage.grashof`][fourbar.linkage.Linkage.grashof])
    and the sampler's margin |s + l - p - q| (how far the lengths are from a change point)."""
    s, l = min(a), max(a)
    return Linkage(*a).grashof, abs((s + l) - (sum(a) - s - l))


@functools.lru_cache(maxsize=1)
def link_tables() -> dict[str, tuple[tuple[float, float, float, float], ...]]:
    """Every nice length tuple (steps of LENGTH_STEP in [LENGTH_MIN, LENGTH_MAX], longest at
    most MAX_RATIO_LONGEST_SHORTEST times the shortest and 1 shorter than the other three
    together, at least 1 from a change point), by Grashof class
    ([`Linkage.grashof`][fourbar.linkage.Linkage.grashof]), in a fixed order. Built once per
    process."""
    vals = LENGTH_MIN + LENGTH_STEP * np.arange(_N_LENGTHS)
    grid = np.stack(np.meshgrid(vals, vals, vals, vals, indexing="ij"), -1).reshape(-1, 4)
    lo, hi, total = grid.min(1), grid.max(1), grid.sum(1)
    keep = (hi <= MAX_RATIO_LONGEST_SHORTEST * lo) & (hi <= total - hi - 1.0) & (
        np.abs(2.0 * (lo + hi) - total) >= 2.0)  # |s + l - p - q| >= 1
    tables: dict[str, list] = {}
    for row in grid[keep].tolist():
        a = tuple(row)
        tables.setdefault(Linkage(*a).grashof, []).append(a)
    return {k: tuple(v) for k, v in tables.items()}


def draw_links(stream: KeyedStream, kind: str) -> tuple[float, float, float, float]:
    """Four nice lengths of Grashof class ``kind``, uniformly from `link_tables`."""
    table = link_tables().get(kind)
    if not table:
        raise FourbarError(f"--kind {kind}: no linkage of that class found")
    return table[stream.below(len(table))]


def draw_theta1(stream: KeyedStream, lk: Linkage) -> float:
    """A whole-degree input angle in [0, 360), at least ANGLE_MARGIN inside the range."""
    rom = lk.range_of_motion(1)
    if rom is None:
        return float(stream.below(360))
    choices: list[int] = []
    for lo, hi in rom:
        choices.extend(range(math.ceil(lo) + ANGLE_MARGIN, math.floor(hi) - ANGLE_MARGIN + 1))
    if not choices:
        return math.nan
    return float(choices[stream.below(len(choices))] % 360)


def regular_poses(th: np.ndarray, m: np.ndarray) -> np.ndarray:
    """Which poses are away from every singular pose (see the module docstring): joint angles
    ``th`` (radians, shape (n, 4)) and their velocity basis ``m`` (shape (n, 4))."""
    t1, t2, t3, t4 = th.T
    ok = np.abs(np.sin(t3)) >= _SIN20  # transmission angle away from 0 and 180
    ok &= (np.abs(np.sin(t2)) >= _SIN10) & (np.abs(np.sin(t4 - t1)) >= _SIN10)
    ok &= np.abs(np.sin(t1 + t2)) >= _SIN10 * 0.5  # coupler not parallel to the ground
    return ok & np.all(np.abs(m[:, 1:]) <= MAX_RATIO * np.abs(m[:, :1]), axis=1)


def pose_prefilter(lk: Linkage, theta1: float, mode: str) -> bool:
    """Away from every singular pose (see the module docstring), from the position and
    velocity kernels alone: the cheap test run on every draw, before
    [`fourbar.analyze`][fourbar.kinematics.state.analyze]."""
    try:
        th = angles(lk.unit, np.radians([theta1]), 1, mode_sign(mode))
    except FourbarError:
        return False
    return bool(regular_poses(th, basis(lk.unit, th))[0])


def pose_ok(w: Work, prefiltered: bool = False) -> bool:
    """The full test on the analysed pose: no flag of
    [`fourbar.analyze`][fourbar.kinematics.state.analyze] and the pre-filter's conditions (not run
    again if ``prefiltered``)."""
    st = w.state
    if st.flags or not (prefiltered or pose_prefilter(w.linkage, w.theta1, w.mode)):
        return False
    return all(math.isfinite(st.ratios[i, 1]) for i in (2, 3, 4))


def problem_key(ps: ProblemSet, params: dict) -> tuple:
    """What makes two variants the same problem; a mirror image (theta1 -> -theta1 with the
    other mode) is the same problem."""
    links = tuple(params["links"])
    if ps.unique_on == "links":
        return links
    t = params["theta1"] if params["mode"] == "minus" else (360.0 - params["theta1"]) % 360.0
    return (links, t)


def _check_kind(ps: ProblemSet, kind: str) -> None:
    if kind not in DRAWABLE:
        raise FourbarError(f"--kind: unknown class {kind!r} (choose from {', '.join(ps.kinds)})")
    if kind not in ps.kinds:
        raise FourbarError(f"--kind {kind}: set {ps.name!r} needs one of {', '.join(ps.kinds)}")


def _attempts(ps: ProblemSet, kind: str, seed: str, sid: str, taken: set | frozenset
              ) -> Iterator[tuple[dict, tuple, Work]]:
    """The acceptable variants of student ``sid`` in the order of their draws (at most
    MAX_ATTEMPTS draws), skipping the problem keys in ``taken``: ``(params, key, work)``."""
    _check_kind(ps, kind)
    stream = KeyedStream(seed, f"{ps.name}\0{kind}\0{sid}")
    needs_alpha = "alpha1" in ps.given
    for _ in range(MAX_ATTEMPTS):
        links = draw_links(stream, kind)
        lk = Linkage(*links)
        theta1 = draw_theta1(stream, lk)
        mode = ("minus", "plus")[stream.below(2)]
        omega1 = float(stream.between(*OMEGA1))
        alpha1 = float(stream.between(*ALPHA1)) if needs_alpha else 0.0
        if math.isnan(theta1):
            continue
        params = {"links": list(links), "theta1": theta1, "mode": mode, "omega1": omega1,
                  "alpha1": alpha1, "kind": lk.grashof}
        key = problem_key(ps, params)
        if key in taken or not pose_prefilter(lk, theta1, mode):
            continue
        w = Work(params)
        if not pose_ok(w, prefiltered=True) or not ps.accept(w):
            continue
        yield params, key, w


def draw_variant(ps: ProblemSet, kind: str, seed: str, sid: str, taken: set) -> tuple[dict, Work]:
    """The variant of student ``sid``: parameters and their solved `Work`.

    ``taken`` holds the problem keys already handed out; the new key is added to it.
    """
    for params, key, w in _attempts(ps, kind, seed, sid, taken):
        taken.add(key)
        return params, w
    raise FourbarError(
        f"student {sid!r}: no acceptable variant of set {ps.name!r} ({kind}) in "
        f"{MAX_ATTEMPTS} draws; the roster may be larger than the set's supply of variants")


def variant_candidates(ps: ProblemSet, kind: str, seed: str, sid: str, k: int = 3
                       ) -> list[tuple[dict, tuple, Work]]:
    """The first ``k`` acceptable variants of ``sid`` whatever is taken: the first of them not
    yet taken is exactly what `draw_variant` returns (so they can be drawn in parallel
    and the collisions settled in order); if all are taken, call `draw_variant`."""
    return list(itertools.islice(_attempts(ps, kind, seed, sid, frozenset()), k))
