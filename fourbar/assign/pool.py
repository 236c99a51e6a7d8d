"""Variants for an LMS to grade: a pool of them per problem set (Moodle's "random question from
category") or one per PrairieLearn variant seed.

A pool variant is drawn and checked exactly as a student's keyed variant is
(`fourbar.assign.variants`: away from singular poses, the set's own test), from another
*family* of values, so no pool variant is ever a student's keyed variant, whatever the seed:

* keyed sheets have link lengths in steps of 0.5 (``variants.LENGTH_STEP``);
* a pool variant's lengths are one of those tuples halved, with at least one length an odd
  multiple of 0.25 (2.75, 0.25 · 11): it is never a multiple of 0.5, so never a sheet's.
  Halving keeps the Grashof class and every angle, ratio and test of the tuple (they are
  scale-free).

An angle answer is posed in [0°, 360°) and a pool variant is kept only if the answer lies at
least `SEAM_TOLERANCES` tolerances inside that range: then exactly one number in the
range is right and a platform that cannot reduce modulo 360 (Moodle, PrairieLearn) grades it
as ``fourbar grade`` does.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator

from fourbar import Linkage
from fourbar.assign.sets import ProblemSet, answers_of
from fourbar.assign.variants import (
    ALPHA1,
    MAX_ATTEMPTS,
    OMEGA1,
    KeyedStream,
    _check_kind,
    draw_theta1,
    link_tables,
    pose_ok,
    pose_prefilter,
    problem_key,
)
from fourbar.assign.work import Work
from fourbar.errors import FourbarError

SEAM_TOLERANCES = 3.0
"""An angle answer lies at least this many tolerances from 0° and 360°."""
MAX_POOL = 1000
"""The most variants a pool may hold (Moodle imports larger files, but nobody reviews them)."""
POOL_LABEL = "lms-pool"
"""Labels of the two draws (the HMAC message starts with one of them, never a student id)."""
PL_LABEL = "prairielearn"


@functools.cache
def pool_links(kind: str) -> tuple[tuple[float, float, float, float], ...]:
    """The link-length tuples of the pool family for Grashof class ``kind``: each keyed tuple
    (`link_tables`) with a length that is an odd multiple of
    0.5, halved (lengths in steps of 0.25 from 0.5 to 6, one of them never a multiple of 0.5)."""
    table = link_tables().get(kind, ())
    return tuple(tuple(x / 2.0 for x in a) for a in table if any(x % 1.0 for x in a))


def in_pool_family(links: list[float] | tuple[float, ...]) -> bool:
    """True for lengths of the pool family (some length not a multiple of 0.5); a keyed
    sheet's lengths are all multiples of 0.5, so a keyed variant is never in it."""
    return any((4.0 * x) % 2.0 == 1.0 for x in links)


def seam_clear(ps: ProblemSet, answers: dict[str, float], tols: dict[str, float]) -> bool:
    """Every angle answer at least `SEAM_TOLERANCES` tolerances inside [0°, 360°)."""
    for q in ps.questions:
        if q.angle:
            a, t = answers[q.name], tols[q.name]
            if not (SEAM_TOLERANCES * t <= a <= 360.0 - SEAM_TOLERANCES * t):
                return False
    return True


def _draws(ps: ProblemSet, kind: str, stream: KeyedStream
           ) -> Iterator[tuple[dict, tuple, Work, dict, dict]]:
    """Acceptable pool-family variants in the order of their draws (at most MAX_ATTEMPTS
    draws per variant yielded): ``(params, problem key, work, answers, tolerances)``."""
    _check_kind(ps, kind)
    table = pool_links(kind)
    if not table:
        raise FourbarError(f"--kind {kind}: no linkage of that class found")
    needs_alpha = "alpha1" in ps.given
    misses = 0
    while misses < MAX_ATTEMPTS:
        misses += 1
        links = table[stream.below(len(table))]
        lk = Linkage(*links)
        theta1 = draw_theta1(stream, lk)
        mode = ("minus", "plus")[stream.below(2)]
        omega1 = float(stream.between(*OMEGA1))
        alpha1 = float(stream.between(*ALPHA1)) if needs_alpha else 0.0
        if math.isnan(theta1) or not pose_prefilter(lk, theta1, mode):
            continue
        params = {"links": list(links), "theta1": theta1, "mode": mode, "omega1": omega1,
                  "alpha1": alpha1, "kind": lk.grashof}
        w = Work(params)
        if not pose_ok(w, prefiltered=True) or not ps.accept(w):
            continue
        answers, tols = answers_of(ps, w)
        if not seam_clear(ps, answers, tols):
            continue
        misses = 0
        yield params, problem_key(ps, params), w, answers, tols


def pool(ps: ProblemSet, kind: str, seed: str, n: int) -> list[tuple[dict, Work, dict, dict]]:
    """``n`` different pool variants of ``ps`` drawn from ``seed``: ``[(params, work, answers,
    tolerances)]``, the same list for the same arguments."""
    if not 1 <= n <= MAX_POOL:
        raise FourbarError(f"--variants: {n} is out of range (1 to {MAX_POOL})")
    stream = KeyedStream(seed, f"{POOL_LABEL}\0{ps.name}\0{kind}")
    out, taken = [], set()
    for params, key, w, answers, tols in _draws(ps, kind, stream):
        if key in taken:
            continue
        taken.add(key)
        out.append((params, w, answers, tols))
        if len(out) == n:
            return out
    raise FourbarError(f"--variants {n}: set {ps.name!r} ({kind}) has only {len(out)} "
                       "different variants within the draw limit; ask for fewer")


def seeded_variant(ps: ProblemSet, kind: str, variant_seed: int | str
                   ) -> tuple[dict, Work, dict, dict]:
    """The pool-family variant for a platform's own variant seed (PrairieLearn's
    ``data["variant_seed"]``): ``(params, work, answers, tolerances)``."""
    stream = KeyedStream(f"{PL_LABEL}-variant-seed:{variant_seed}", f"{ps.name}\0{kind}")
    for params, _key, w, answers, tols in _draws(ps, kind, stream):
        return params, w, answers, tols
    raise FourbarError(f"set {ps.name!r} ({kind}): no acceptable variant for seed "
                       f"{variant_seed!r}")
