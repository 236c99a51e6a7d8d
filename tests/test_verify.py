"""fourbar.paper.verify and `fourbar verify`: the statuses of the report.

The errata asserted here were found by derivation (fourbar.symbolic) and by independent
computation (fourbar.paper.geometry / numbers); each is explained in the report's evidence."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from fourbar.paper.verify import report

ERRATA = {
    "eq3": "error",            # k1 where Eq. (2)'s k2 = a4/a1 belongs
    "eq18": "error",           # 4 a2 a4 where Eq. (8) gives 4 a1 a3
    "eq22": "error",           # P13 / (P13 + a4): must be P13 / (P13 - a4)
    "eq24": "error",           # sign: -d_P24P12 / (d_P24P12 + d_P12P14)
    "eq25": "error",           # sign: -d_P13P12 / (d_P13P12 + d_P12P23)
    "eq29.2": "error",         # d_P14P12 in the denominator (formula gives 0.5725)
    "eq29.3": "error",         # formula gives +1.2593; true ratio -1.2593
    "eq30.thd3_thd2": "error",  # -1.2593, not -1.2595
    "eq31": "error",           # denominator - a3 v1 must be - a3 v4
    "eq32": "error",           # degree 12 in v1 for both modes; 2 real per mode holds
    "eq35": "error",           # radicand -(A1B2 v1^2 + C2D2)(A2B1 v1^2 + C1D1)
    "eq38": "error",           # 4 a1 v1^2 must be 4 a1^2 v1^2
    "eq44": "error",           # coefficient of vdot2^2 is B1C1 v3^2 + A1D2
    "eq46": "error",           # 4 a2 a4 -> -4 a2 a4 and 8 a2 a4 -> -8 a2 a4 (Eq. 10)
    "table1.d_P13P12": "error",  # -29.1369
    "table2.condition2": "error",
    "table3.P13_1": "error",   # -4.6977
    "table4.thetaddot4_1": "error",  # -96.1559 in mode minus
    "table4.thetaddot4_2": "error",  # +92.5833 in mode minus
}
#: Damage of the source text (a text conversion), not the paper's: a dot lost on a fraction's
#: numerator (15, 21, 29.1), a dotted partial sign for a dotted theta (28).
TRANSCRIPTION = {"eq15", "eq21", "eq28", "eq29.1"}
#: Claims the paper quotes and itself disputes.
QUOTED = {"eq39"}


@pytest.fixture(scope="module")
def items():
    return report()


def test_statuses(items):
    by_id = {it["id"]: it for it in items}
    for k, sev in ERRATA.items():
        assert by_id[k]["verdict"] == "erratum" and by_id[k]["status"] == "erratum", k
        assert by_id[k]["severity"] == sev, k
    for k in TRANSCRIPTION:
        assert by_id[k]["verdict"] == "transcription", k
        assert by_id[k]["status"] == "verified" and by_id[k]["severity"] == "", k
        assert "Check the published PDF" in by_id[k]["evidence"], k
    for k in QUOTED:
        assert by_id[k]["verdict"] == "quoted" and by_id[k]["status"] == "verified", k
    for k, it in by_id.items():
        if k not in ERRATA and k not in TRANSCRIPTION and k not in QUOTED:
            assert it["verdict"] == "verified" and it["status"] == "verified", (k, it["evidence"])
    # every numbered equation 1..46 is covered
    numbers = {int(k.split(".")[0][2:]) for k in by_id if k.startswith("eq")}
    assert numbers == set(range(1, 47))
    # eq26 and Table IV's angles stay verified (issue 11)
    for k in ("eq26", "table4.theta1crit1", "table4.theta1crit2"):
        assert by_id[k]["verdict"] == "verified", k


def test_item_shape(items):
    from fourbar.paper.verify import ITEM_KEYS, VERDICTS

    for it in items:
        assert set(it) == ITEM_KEYS
        assert it["verdict"] in VERDICTS and it["evidence"]
        assert it["status"] == ("erratum" if it["verdict"] == "erratum" else "verified")
        # human labels, plain-text evidence (issue 14)
        assert it["label"] == it["title"] and it["id"] not in it["label"]
        assert it["label"].startswith(("Eq. (", "Table ")), it["label"]
        assert "**" not in it["evidence"] and "*" not in it["evidence"], it["id"]
        assert "thd" not in it["label"] and "_thd" not in it["label"]


def test_labels():
    from fourbar.paper.labels import label, plain

    assert label("eq30.thd3_thd2") == "Eq. (30): thetadot3/thetadot2"
    assert label("table1.d_P13P12") == "Table I, directed distance d(P13, P12)"
    assert label("table3.P13_1") == "Table III, row 1, P13"
    assert label("eq18", {"eq18": "Velocity-parameter ratio vdot3/vdot2"}) == (
        "Eq. (18): Velocity-parameter ratio vdot3/vdot2")
    assert plain("k1 = (a1**2 - a2**2)/(2*a1*a3)") == "k1 = (a1^2 - a2^2)/(2 a1 a3)"


def test_transcription_damage_patterns():
    """The repair is computed from the printed left side, not listed by id."""
    import sympy as sp

    from fourbar.paper.verify import _Checker, _transcription_damage

    ck = _Checker.__new__(_Checker)  # parse() needs only the namespace
    from fourbar.symbolic.symbols import NAMESPACE

    ck.sp, ck.ns = sp, dict(NAMESPACE)
    thd = [ck.ns[f"thd{i}"] for i in range(1, 5)]
    assert "numerator" in _transcription_damage(ck, "th4/thd1", thd[3] / thd[0])
    assert "partial" in _transcription_damage(ck, "partialdot4/partialdot2", thd[3] / thd[1])
    assert _transcription_damage(ck, "th4/thd1", thd[3] / thd[1]) is None
    assert _transcription_damage(ck, "thd1/thd4", thd[3] / thd[0]) is None


def test_eq32_correction_matches_numpy_on_the_polynomial(items):
    """Issue 11.2: in u = v1^2 the critical polynomial has 4 real roots (2 positive, 2
    negative) and one complex pair; 2 real critical values per mode."""
    import numpy as np
    import sympy as sp

    from fourbar import symbolic

    rec = symbolic.equations()["eq32"]
    case = rec["facts"]["cases"][0]
    assert case["a"] == [5, 6, 8, 2]
    # the polynomial printed in Eq. (32)'s LaTeX is re-derived here from the symbolic layer
    from fourbar.symbolic.centres import critical_polynomial

    pc = critical_polynomial((5, 6, 8, 2))
    coeffs = [float(c) for c in sp.Poly(pc.as_expr().subs(sp.Symbol("v1", real=True),
                                                          sp.sqrt(sp.Symbol("u"))),
                                        sp.Symbol("u")).all_coeffs()]
    u = np.roots(coeffs)
    real = u[np.abs(u.imag) < 1e-9 * np.abs(u)].real
    assert len(u) == 6 and len(real) == 4
    assert sum(real > 0) == 2 and sum(real < 0) == 2
    text = {it["id"]: it for it in items}["eq32"]["correct"]
    assert "4 real (2 positive, 2 negative) and 1 complex-conjugate pair" in text
    assert "per assembly mode there are 2 real critical values" in text
    assert "6 roots, 2 real positive, 4 complex" not in text  # the old, wrong correction


def test_eq39_is_quoted_and_explained(items):
    """Issue 11.3: Freudenstein's crank-rocker expression is |thetaddot4| at the extended rest
    pose when (a1 + a2)^2 + a3^2 = a4^2; checked here by differentiating positions."""
    import mpmath

    from fourbar.paper.freudenstein import eq39_analysis
    from fourbar.paper.geometry import pose

    it = {i["id"]: i for i in items}["eq39"]
    assert it["verdict"] == "quoted" and "96.1559" in it["evidence"]
    r = eq39_analysis((1, 7, 6, 10), 10.0)
    assert r.exact_condition == 0
    assert r.crank_rocker_formula == pytest.approx(100 * 1 * 8 / (7 * 6), rel=1e-15)
    ext = next(q for q in r.rest_poses if q.kind == "extended")
    # the extended pose: P23 at distance a1 + a2 = 8 from P14 and 6 from P34 = (10, 0)
    assert ext.theta1 == pytest.approx(math.degrees(math.atan2(6, 8)), abs=1e-9)
    with mpmath.workdps(30):
        def th4(t):
            return pose((1, 7, 6, 10), ext.theta1 + mpmath.degrees(10 * t), "minus",
                        high_precision=True).theta[3]
        assert float(mpmath.diff(th4, 0, 1)) == pytest.approx(0, abs=1e-12)
        fd = float(mpmath.diff(th4, 0, 2))
    assert abs(fd) == pytest.approx(r.crank_rocker_formula, rel=1e-12)
    # a generic crank-rocker: smaller by |sin theta3| at the extended pose
    g = eq39_analysis((2, 7, 6, 8), 10.0)
    e = next(q for q in g.rest_poses if q.kind == "extended")
    assert abs(e.thetaddot4) * abs(math.sin(math.radians(e.theta3))) == pytest.approx(
        g.crank_rocker_formula, rel=1e-12)
    assert g.max_abs_thetaddot4 > abs(e.thetaddot4)
    # the drag-link never rests
    d = eq39_analysis((5, 6, 8, 2), 10.0)
    assert d.rest_poses == [] and d.min_abs_ratio > 0.7


def test_signed_distances_are_needed(items):
    """Issue 11.6: with absolute values the printed fractions cannot give 1.0657 or 3.3419."""
    by_id = {it["id"]: it for it in items}
    for k in ("eq21", "eq24", "eq25", "eq26"):
        assert "Signed distances are needed" in by_id[k]["evidence"], k
    assert "3.3419 with directed distances" in by_id["eq26"]["evidence"]


def test_independent_evidence(items):
    """Issue 11.7: no 'loop-closure geometry' claim where only a definition was compared."""
    by_id = {it["id"]: it for it in items}
    for k in ("eq13", "eq14", "eq41"):
        assert "differentiated numerically" in by_id[k]["evidence"], k
        assert "not independent" in by_id[k]["evidence"], k
    for k in ("eq33", "eq34", "eq36", "eq37"):
        assert "roots of sin(theta1 + theta2)" in by_id[k]["evidence"], k


def test_independent_checks_directly():
    from fourbar.paper.independent import parallel_conditions, rate_identities

    assert rate_identities((5, 6, 8, 2), 45, "minus", 2.5, 1.5) < 1e-25
    r = parallel_conditions(((5, 6, 8, 2),))
    assert r["plus_x"] == 2 and r["minus_x"] == 2  # Table III's two rows at infinity, x2 modes
    assert max(r["eq33"], r["eq34"], r["eq36"], r["eq37"]) < 1e-20
    assert r["control36"] > 1e-3 and r["eq34_on_minus_x"] > 0.1


def test_true_values_in_the_report(items):
    by_id = {it["id"]: it for it in items}
    # independent checks (hand geometry): |P13 - P12| = sqrt((x13 - 5/sqrt2)^2 + 12.5)
    x13 = 32.4571197
    assert by_id["table1.d_P13P12"]["correct"] == pytest.approx(
        -((x13 - 5 / 2**0.5) ** 2 + 12.5) ** 0.5, abs=1e-4)
    # Freudenstein's theorem: ratio = x13 / (x13 - a4) at the Table III critical point
    assert by_id["table3.P13_1"]["correct"] == pytest.approx(-4.6977, abs=1e-4)
    assert by_id["table4.thetaddot4_1"]["correct"] == pytest.approx(-96.1559, abs=1e-4)
    assert by_id["eq30.thd3_thd2"]["correct"] == pytest.approx(-1.2593, abs=1e-4)
    assert "A_{1} D_{2} v_{2}" in by_id["eq18"]["correct"]
    assert r"4 a_{1}^{2} v_{1}^{2}" in by_id["eq38"]["correct"]


def test_cli_json_and_text():
    out = subprocess.run([sys.executable, "-m", "fourbar", "verify", "--json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert {it["id"] for it in data["items"] if it["status"] == "erratum"} == set(ERRATA)
    assert {it["id"] for it in data["items"] if it["verdict"] == "transcription"} == TRANSCRIPTION
    assert {it["id"] for it in data["items"] if it["verdict"] == "quoted"} == QUOTED
    txt = subprocess.run([sys.executable, "-m", "fourbar", "verify", "--errata"],
                         capture_output=True, text=True, check=True).stdout
    assert "ERR eq18" in txt and "ok  eq1" not in txt


def test_core_crosscheck():
    from fourbar.paper.verify import core_crosscheck

    res = core_crosscheck(4)
    assert res is not None, "the numeric core must be importable"
    assert res["max_theta_diff_deg"] < 1e-9 and res["max_rate_rel_diff"] < 1e-9


@pytest.fixture(scope="module")
def checker():
    from fourbar.paper.verify import _Checker

    return _Checker()


@pytest.mark.parametrize("rel,fails", [(3e-7, True), (3e-8, False)])
def test_numeric_verdict_threshold(checker, rel, fails):
    """Issue 22 (paper/verify.py:230): a relative error of 3e-7 must fail the numeric check
    and 3e-8 must pass, so the threshold cannot be 10x looser or 10x tighter unnoticed."""
    rel = checker.sp.Rational(str(rel))
    lhs, rhs = checker.derived_pair("eq15")
    num = checker.numeric(lhs, rhs * (1 + rel), False)
    assert num["n"] == 32
    assert (num["fails"] == num["n"]) if fails else (num["fails"] == 0)
    # the zero form uses the same threshold on the residual relative to its terms
    zl, zr = checker.derived_pair("eq5")
    lead = next(iter(checker.sp.Add.make_args(checker.sp.expand(zl))))
    z = checker.numeric(zl + 2 * rel * lead, zr, True)
    assert (z["fails"] > 0) if fails else (z["fails"] == 0)


def test_rounds_to_tolerance():
    """The table-cell verdict: the printed digits (at least 4 decimals) must round the truth."""
    from fourbar.paper.verify import _rounds_to

    assert _rounds_to(1.0657, 1.06574) and _rounds_to(1.0657, 1.06566)
    assert not _rounds_to(1.0657, 1.06576) and not _rounds_to(1.0657, 1.06564)
    assert not _rounds_to(-1.2595, -1.2593)
    assert _rounds_to(1.26, 1.26004) and not _rounds_to(1.26, 1.2593)  # 4 decimals at least
    assert not _rounds_to(1.26, 1.2597) and not _rounds_to(1.26, 1.2603)
    assert _rounds_to(96.1559, 96.155878) and not _rounds_to(96.1559, -96.155878)
    assert _rounds_to(math.inf, math.inf) and not _rounds_to(math.inf, 4.6987)
    assert not _rounds_to(4.6987, math.inf)


def test_symbolic_comparisons(checker):
    """same() and proportional() reject near misses at the 50-digit level."""
    sp = checker.sp
    lhs, rhs = checker.derived_pair("eq15")
    assert checker.same(rhs, rhs) and not checker.same(rhs, rhs * (1 + sp.Rational(1, 10**20)))
    zl, _ = checker.derived_pair("eq5")
    assert checker.proportional(3 * zl, zl) and checker.proportional(-zl, zl)
    assert not checker.proportional(zl + sp.Rational(1, 10**20), zl)
    assert not checker.proportional(0 * zl, zl)
    small = zl / 10**12  # values far below 1 at the test points are still compared
    assert checker.proportional(2 * small, small)
    pm = checker.ns["pm"]
    v38l, v38r = checker.derived_pair("eq38")
    assert checker.same(v38r, v38r.subs(pm, -pm))  # the +- branches as a set
    assert not checker.same(v38r, v38r * (1 + sp.Rational(1, 10**20)))
