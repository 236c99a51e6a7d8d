"""TEMPORARY stand-in for the parts of ``fourbar`` that are still being written.

Used only when ``FOURBAR_SITE_STANDIN=1``; the default build requires the real package.
Hard-coded numbers of the paper's example (5, 6, 8, 2) at theta1 = 45 deg. Delete this file
(and the branch in ``providers``) once the package provides every contract.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

_THETA = {1: 45.0, 2: 308.0304, 3: 207.5141, 4: 20.5445}


class Linkage:
    def __init__(self, *a: float) -> None:
        self.a = tuple(float(x) for x in a)
        self.grashof = "drag-link"


def _icv() -> dict[str, tuple[float, float] | None]:
    r = math.radians
    b = (5 * math.cos(r(45)), 5 * math.sin(r(45)))
    c = (2 + 8 * math.cos(r(_THETA[4])), 8 * math.sin(r(_THETA[4])))

    def meet(p, q, s, t):
        d1, d2 = (q[0] - p[0], q[1] - p[1]), (t[0] - s[0], t[1] - s[1])
        den = d1[0] * d2[1] - d1[1] * d2[0]
        u = ((s[0] - p[0]) * d2[1] - (s[1] - p[1]) * d2[0]) / den
        return (p[0] + u * d1[0], p[1] + u * d1[1])

    return {
        "P12": b, "P23": c, "P14": (0.0, 0.0), "P34": (2.0, 0.0),
        "P13": meet(b, c, (0.0, 0.0), (2.0, 0.0)), "P24": meet((0.0, 0.0), b, (2.0, 0.0), c),
    }


def analyze(lk: Linkage, theta1: float, **_: Any) -> SimpleNamespace:
    ratios = {(4, 1): 1.0657, (3, 2): -1.2595, (1, 2): -3.9492, (4, 2): -4.2085,
              (3, 1): 0.3189, (4, 3): 3.3419}
    return SimpleNamespace(theta=dict(_THETA), ratios=ratios, icv=_icv(), mode="minus")


def extrema(lk: Linkage, omega1: float = 10.0) -> dict[str, Any]:
    return {"modes": [{
        "mode": "minus",
        "ratio_extrema": [{"theta1": 205.6864, "ratio": 0.7014, "P13": -4.6987},
                          {"theta1": 348.2974, "ratio": 1.7411, "P13": 4.6987}],
        "unit_ratio": [{"theta1": 54.9004}, {"theta1": 288.21}],
        "alpha4_extrema": [{"theta1": 12.3685, "omega4": 14.7804, "alpha4": 96.1559},
                           {"theta1": 320.5711, "omega4": 14.3701, "alpha4": -92.5833}],
    }]}


def latex(eq_id: str) -> str:
    known = {
        "eq1": r"k_1\cos\theta_1 - k_2\cos\theta_4 + k_3 = \cos(\theta_1 - \theta_4)",
        "eq41": r"\ddot\theta_i = \frac{2\ddot v_i}{1 + v_i^2} - \dot\theta_i^2 v_i",
    }
    return known.get(eq_id, rf"\text{{stand-in for equation {eq_id[2:]}}}")


def table2_conditions() -> list[tuple[str, str, str, bool | None]]:
    return [(r"\text{Condition 1}", "v_1 + v_2 = 0", "v_1 + v_2 = 0", True),
            (r"\text{Condition 2}", r"v_4 = \dots", r"v_4 = \dots", None)]


TABLES = {
    1: {"a1": "5", "a2": "6", "a3": "8", "a4": "2", "theta1": "45°", "theta2": "308.0304°",
        "theta3": "207.5141°", "theta4": "20.5445°", "d_P13P14": "-32.4571",
        "d_P13P12": "-29.1205", "d_P24P12": "6.6954", "d_P24P23": "11.4161"},
    2: {},
    3: {"theta1_crit1": "-154.3136°", "theta1_crit2": "-11.7026°", "theta1_crit3": "54.9004°",
        "theta1_crit4": "-71.7900°", "P13_1": "-4.6987", "P13_2": "4.6987", "P13_3": "∞",
        "P13_4": "∞", "ratio41_1": "0.7014", "ratio41_2": "1.7411", "ratio41_3": "1",
        "ratio41_4": "1"},
    4: {"theta1_crit1": "12.3685°", "theta1_crit2": "-39.4289°", "omega4_crit1": "14.7804",
        "omega4_crit2": "14.3701", "alpha4_max1": "96.1559", "alpha4_max2": "-92.5833"},
}


def figure(name: str) -> SimpleNamespace:
    svg = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="320" height="120" viewBox="0 0 320 120">'
        f'<rect width="320" height="120" fill="#eee"/><text x="20" y="65">{name}</text></svg>\n'
    )
    return SimpleNamespace(svg=svg, alt=f"Stand-in drawing for {name}",
                           caption=f"Stand-in caption for {name}.")


def cli_help(argv: list[str]) -> str:
    if argv == ["--help"]:
        return "usage: fourbar [-h] {analyze,extrema} ...\n\npositional arguments:\n  {analyze,extrema}\n"
    return f"usage: fourbar {argv[0]} [-h]\n"


_MODULES = {
    "fourbar": SimpleNamespace(__name__="fourbar", Linkage=Linkage, analyze=analyze,
                               solve=None, sweep=None),
    "fourbar.extrema": SimpleNamespace(__name__="fourbar.extrema", extrema=extrema),
    "fourbar.symbolic": SimpleNamespace(__name__="fourbar.symbolic", latex=latex,
                                        table2_conditions=table2_conditions),
    "fourbar.paper.printed": SimpleNamespace(__name__="fourbar.paper.printed", TABLES=TABLES),
    "fourbar.content.figures": SimpleNamespace(__name__="fourbar.content.figures", figure=figure),
}


def module(name: str) -> Any:
    return _MODULES[name]
