"""Typed numbers behind the report's claims, for the lectures to cite by name (issue 11).

``eq32_roots()``: what is true of Eq. (32)'s critical values; ``by_verdict("transcription")``:
the report's items with one verdict. Freudenstein's Eq. (39) is analysed in
`fourbar.paper.freudenstein` (``eq39_analysis``).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Eq32Roots:
    """The critical values of v1 where P13 is extreme (Eq. 32), for one linkage.

    Attributes
    ----------
    a : tuple of int
        Link lengths (the paper's Table I linkage by default).
    degree_v1 : int
        Degree in v1 of the eliminated polynomial (both assembly modes together).
    degree_u : int
        Its degree in u = v1^2 (it is even in v1).
    u_positive, u_negative, u_complex_pairs : int
        Roots in u: real positive, real negative, complex-conjugate pairs.
    v1_real, v1_imaginary, v1_complex : int
        Roots in v1: real, purely imaginary (from negative u), other complex.
    per_mode : dict
        {"minus": (theta1, ...), "plus": (...)}: the real critical values of each assembly
        mode, in degrees (Table III's theta1crit1, 2 and their mirror images).
    """

    a: tuple
    degree_v1: int
    degree_u: int
    u_positive: int
    u_negative: int
    u_complex_pairs: int
    v1_real: int
    v1_imaginary: int
    v1_complex: int
    per_mode: dict = field(default_factory=dict)


def eq32_roots() -> Eq32Roots:
    """Eq. (32)'s roots for the Table I linkage a = (5, 6, 8, 2), from the symbolic derivation
    (Sturm counts in u, exact) and the loop-closure pose of each real root (its mode).

    Examples
    --------
    >>> r = eq32_roots()
    >>> r.degree_v1, r.u_positive, r.u_negative, r.u_complex_pairs
    (12, 2, 2, 1)
    >>> [round(t, 4) for t in r.per_mode["minus"]]
    [-154.3136, -11.7026]
    """
    from fourbar import symbolic
    from fourbar.paper.geometry import pose

    case = symbolic.equations()["eq32"]["facts"]["cases"][0]
    u = case["u"]
    modes: dict[str, list[float]] = {"minus": [], "plus": []}
    for r in case["roots"]:
        for m, got in modes.items():
            p = pose(tuple(case["a"]), r["theta1_deg"], m)
            if p is not None and p.icv["P13"] is not None and abs(
                    float(p.icv["P13"][0]) - r["P13"]) < 1e-6 * (1 + abs(r["P13"])):
                got.append(r["theta1_deg"])
    return Eq32Roots(
        a=tuple(case["a"]), degree_v1=case["degree"], degree_u=u["degree"],
        u_positive=u["positive"], u_negative=u["negative"], u_complex_pairs=u["nonreal"] // 2,
        v1_real=case["real_roots"], v1_imaginary=2 * u["negative"], v1_complex=2 * u["nonreal"],
        per_mode={m: tuple(sorted(v)) for m, v in modes.items()})


def by_verdict(verdict: str) -> list[str]:
    """Ids of the report's items with this verdict ("verified", "erratum", "transcription",
    "quoted"), in the paper's order.

    Examples
    --------
    >>> by_verdict("transcription")
    ['eq15', 'eq21', 'eq28', 'eq29.1']
    """
    from fourbar.paper.verify import VERDICTS, report

    if verdict not in VERDICTS:
        raise ValueError(f"unknown verdict {verdict!r}; known: {', '.join(VERDICTS)}")
    return [it["id"] for it in report() if it["verdict"] == verdict]


__all__ = ["Eq32Roots", "by_verdict", "eq32_roots"]
