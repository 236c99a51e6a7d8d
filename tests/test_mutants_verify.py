"""Issue 22: the verification report's parts, each tested on its own (mutation target ``verify``).

``tests/test_verify.py`` checks the whole report through one module-scoped fixture; in a mutation
run that fixture is credited to the module's first test only, and every mutant would rebuild
the whole report. Here each family of items is built by the function that makes it (equations,
numbers and claims, the final pass of ``_build``), so a mutant reruns only its family, and the
verdicts and true values are held against the paper's errata list of ``test_verify`` and the
independent oracle of ``fourbar.paper.geometry`` (loop closure in mpmath).
"""

from __future__ import annotations

import math
import re

import pytest
import test_verify as tv

from fourbar.paper import geometry
from fourbar.paper import printed as P
from fourbar.paper import verify as V

EQ_IDS = set(P.EQUATIONS)


def _verdicts_hold(items: list[dict], ids: set[str]) -> None:
    """Every item's verdict, status and severity as the paper's errata list says."""
    by_id = {it["id"]: it for it in items}
    assert set(by_id) == ids
    for k, it in by_id.items():
        if k in tv.ERRATA:
            want = ("erratum", "erratum", tv.ERRATA[k])
        elif k in tv.TRANSCRIPTION:
            want = ("transcription", "verified", "")
        elif k in tv.QUOTED:
            want = ("quoted", "verified", "")
        else:
            want = ("verified", "verified", "")
        assert (it["verdict"], it["status"], it["severity"]) == want, (k, it["evidence"])
        assert set(it) == V.ITEM_KEYS - {"label", "title"}, k
        assert it["evidence"] and isinstance(it["note"], str), k


@pytest.fixture(scope="module")
def checker():
    return V._Checker()


def test_equation_items(checker):
    """Eqs. (1)-(46) and the coefficient list: verdicts and the evidence each kind must give."""
    items = V._equation_items(checker)
    _verdicts_hold(items, EQ_IDS)
    by_id = {it["id"]: it for it in items}
    assert [it["id"] for it in items] == list(P.EQUATIONS)  # the paper's order
    for k, it in by_id.items():
        assert it["kind"] == "equation" and it["printed"] == P.EQUATIONS[k]["latex"]
        assert it["note"] == P.EQUATIONS[k]["note"]
        assert it["evidence"].startswith(("Derivation: ", "Transcription damage")), k
        assert it["correct"] == checker.derived[k]["latex"], k
    for k in tv.TRANSCRIPTION & EQ_IDS:
        assert by_id[k]["evidence"].startswith("Transcription damage, not the paper's error")
        assert "Check the published PDF. Derivation: " in by_id[k]["evidence"], k
    # the printed form of an erratum is said not to equal the derivation (but for eq3's k1)
    for k in ("eq18", "eq22", "eq31", "eq35", "eq38", "eq44", "eq46"):
        assert "NOT equal to the derived one" in by_id[k]["evidence"], k
    assert "Printed form equals the derived one (exact" in by_id["eq15"]["evidence"]
    assert "equals the derived one up to a constant factor" in by_id["eq5"]["evidence"]
    # a numeric check at every configuration, both modes
    n = 2 * V.N_CONFIGS
    assert f"Numeric check at {n} random configurations" in by_id["eq5"]["evidence"]
    assert f"Numeric check at {4 * n} random configurations" in by_id["eq13"]["evidence"]
    assert "max relative error" in by_id["eq15"]["evidence"]
    fails = re.search(r"fails at (\d+); e\.g\. a = \(", by_id["eq22"]["evidence"])
    assert fails and 0 < int(fails[1]) <= n
    assert "(both modes, loop-closure geometry)" in by_id["eq15"]["evidence"]
    assert "vdot, vddot from them by Eqs. (13), (41)" in by_id["eq18"]["evidence"]
    # Table I (5, 6, 8, 2) at 45 deg: eq26's fraction with absolute and with signed distances
    p = geometry.pose((5, 6, 8, 2), 45.0, "minus")
    d = {k: float(v) for k, v in p.dist.items()}
    f = lambda x, y: x / (x + y)  # noqa: E731 - Eq. (26)'s printed fraction
    signed = f(d["d_P24P23"], d["d_P23P34"])
    absval = f(abs(d["d_P24P23"]), abs(d["d_P23P34"]))
    assert f"gives {absval:.4f} with absolute values and {signed:.4f} with directed" in (
        by_id["eq26"]["evidence"])
    for k in tv.ERRATA.keys() & {"eq21", "eq24", "eq25"} | {"eq21", "eq26"}:
        assert "Signed distances are needed" in by_id[k]["evidence"], k
    for k in ("eq13", "eq14", "eq41"):
        assert "largest relative residual of Eqs. (13), (14), (41)" in by_id[k]["evidence"]
    for k in ("eq33", "eq34"):
        assert "where it points along +x0" in by_id[k]["evidence"], k
    for k in ("eq36", "eq37"):
        assert "(the condition is not an identity)" in by_id[k]["evidence"], k


def _stub_equations() -> list[dict]:
    """Equation items for Table II to copy: each field names its equation."""
    return [{"id": k, "status": f"status-{k}", "verdict": f"verdict-{k}",
             "severity": f"severity-{k}", "printed": f"printed-{k}", "correct": f"correct-{k}",
             "evidence": f"evidence-{k}"} for k in P.EQUATIONS]


def test_numeric_items(checker):
    """Tables I-IV, Eqs. (23), (29), (30), (32), (39): verdicts, and the true values from the
    mpmath oracle rounded as the report rounds them."""
    checker.eq_items = _stub_equations()
    items = V._numeric_items(checker)
    by_id = {it["id"]: it for it in items}
    tables = {k for k in by_id if k.startswith("table2.")}
    assert tables == {f"table2.{c}" for c in P.TABLE2}
    for cell, eq_id in P.TABLE2.items():
        it = by_id[f"table2.{cell}"]
        assert (it["status"], it["verdict"], it["severity"], it["printed"], it["correct"]) == (
            f"status-{eq_id}", f"verdict-{eq_id}", f"severity-{eq_id}", f"printed-{eq_id}",
            f"correct-{eq_id}")
        assert it["evidence"] == f"Same as {eq_id}: evidence-{eq_id}" and it["kind"] == "equation"
        assert it["note"] == ""
    _verdicts_hold([it for it in items if it["id"] not in tables], set(by_id) - tables)
    # Table I against the oracle (4 decimals)
    p = geometry.pose((5, 6, 8, 2), 45.0, "minus")
    for k in (2, 3, 4):
        assert by_id[f"table1.theta{k}"]["correct"] == round(math.degrees(p.theta[k - 1]), 4)
        assert by_id[f"table1.theta{k}"]["printed"] == P.TABLE1[f"theta{k}"]
        assert by_id[f"table1.theta{k}"]["evidence"].endswith(
            f" theta{k} = {math.degrees(p.theta[k - 1]):.6f} deg.")
    for name in ("d_P13P14", "d_P13P12", "d_P24P12", "d_P24P23"):
        assert by_id[f"table1.{name}"]["correct"] == round(float(p.dist[name]), 4), name
    # Eq. (30): angular-velocity ratios of the same pose
    om = [float(x) for x in p.omega]
    for (i, j), printed in P.EQ30.items():
        it = by_id[f"eq30.thd{i}_thd{j}"]
        assert it["correct"] == round(om[i - 1] / om[j - 1], 4) and it["printed"] == printed
    # Eq. (23): a = (7, 13, 8, 16) at 60 deg
    q = geometry.pose((7, 13, 8, 16), 60.0, "minus")
    assert by_id["eq23.theta4"]["correct"] == round(math.degrees(q.theta[3]), 4)
    assert by_id["eq23"]["correct"] == round(float(q.omega[3] / q.omega[0]), 4)
    # Eq. (29): the corrected Aronhold-Kennedy fractions with the true distances
    d = {k: float(v) for k, v in p.dist.items()}
    fix = {"eq29.1": d["d_P13P14"] / (d["d_P13P14"] + d["d_P14P34"]),
           "eq29.2": -d["d_P24P12"] / (d["d_P24P12"] + d["d_P12P14"]),
           "eq29.3": -d["d_P13P12"] / (d["d_P13P12"] + d["d_P12P23"]),
           "eq29.4": d["d_P24P23"] / (d["d_P24P23"] + d["d_P23P34"])}
    for k, v in fix.items():
        assert by_id[k]["correct"].split(" = ")[1] == f"{v:.4f}", k
        assert by_id[k]["kind"] == "value"
    gives = re.search(r"the printed formula gives (-?[0-9.]+) with the true distances",
                      by_id["eq29.2"]["evidence"])
    assert gives and float(gives[1]) == pytest.approx(0.5725, abs=5e-5)  # the erratum's value
    assert f"thetadot1/thetadot2 from the velocity loop closure is {om[0] / om[1]:.6f}." in (
        by_id["eq29.2"]["evidence"])
    assert "Check the published PDF." in by_id["eq29.1"]["evidence"]
    # Tables III, IV: the values test_verify derives by hand
    assert by_id["table3.P13_1"]["correct"] == pytest.approx(-4.6977, abs=1e-4)
    assert by_id["table4.thetaddot4_1"]["correct"] == pytest.approx(-96.1559, abs=1e-4)
    assert by_id["table4.thetaddot4_1"]["note"].startswith("sign: the printed value is")
    assert by_id["table4.thetadot4_1"]["note"] == ""
    inf_rows = [k for k in by_id if k.startswith("table3.P13_") and by_id[k]["correct"] == "inf"]
    assert len(inf_rows) == 2  # the coupler parallel to x0 twice per turn
    along = set()
    for k in inf_rows:  # the coupler's direction at that theta1, from the oracle's pose
        ev = by_id[k]["evidence"]
        t1 = float(re.search(r"parallel to x0 at theta1 = (-?[0-9.]+) deg", ev)[1])
        c = geometry.pose((5, 6, 8, 2), t1, "minus")
        plus = math.cos(float(c.theta[0] + c.theta[1])) > 0
        assert ("points along + x0 (satisfying Condition 1)" if plus else
                "points along - x0 (NOT satisfying (theta1 + theta2 = pi there)") in ev, k
        assert ("Mode plus is the mirror image: the same values at -theta1. The coupler at "
                f"theta1 = {t1:.4f} deg points along ") in ev, k
        along.add(plus)
    assert along == {True, False}  # one row along +x0, one along -x0
    # the claims
    assert by_id["eq32"]["kind"] == "claim" and by_id["eq39"]["kind"] == "claim"
    text = by_id["eq32"]["correct"]
    assert "4 real (2 positive, 2 negative) and 1 complex-conjugate pair" in text
    assert "per assembly mode there are 2 real critical values" in text
    assert "of degree 12 in v1 for both modes together" in text
    ev = by_id["eq39"]["evidence"]
    assert "96.1559" in ev and "(1, 7, 6, 10)" in ev and "(2, 7, 6, 8)" in ev
    assert by_id["eq39"]["printed"] == P.EQ39["latex"]


def test_build_finishes_every_item(monkeypatch):
    """``_build``'s last pass: infinite numbers as "inf", plain evidence, words for symbols,
    labels, and the paper's order (equations by number, then the tables)."""
    class Ck:
        derived = {"eq5": {"title": "Input-output equation"}, "eq30": {"title": "ratios"}}

    monkeypatch.setattr(V, "_Checker", Ck)
    monkeypatch.setattr(V, "_equation_items", lambda ck: [
        {"id": "eq5", "kind": "equation", "printed": "x", "correct": "y",
         "evidence": "a**2*b"}])
    monkeypatch.setattr(V, "_numeric_items", lambda ck: [
        {"id": "table3.P13_2", "kind": "value", "printed": math.inf, "correct": math.inf,
         "evidence": "e"},
        {"id": "eq30.thd3_thd2", "kind": "value", "printed": "thd3/thd2 = th1", "correct":
         "thd3/thd2", "evidence": "e"},
        {"id": "eq29.1", "kind": "value", "printed": 1.5, "correct": 2.5, "evidence": "e"},
        {"id": "coef", "kind": "equation", "printed": "p", "correct": "c", "evidence": "e"},
        {"id": "eq32", "kind": "claim", "printed": "p", "correct": "c", "evidence": "e"}])
    items = V._build()
    assert [it["id"] for it in items] == ["eq5", "coef", "eq29.1", "eq30.thd3_thd2", "eq32",
                                          "table3.P13_2"]
    by_id = {it["id"]: it for it in items}
    assert by_id["eq5"]["evidence"] == "a^2 b"
    assert (by_id["table3.P13_2"]["printed"], by_id["table3.P13_2"]["correct"]) == ("inf", "inf")
    assert (by_id["eq29.1"]["printed"], by_id["eq29.1"]["correct"]) == (1.5, 2.5)
    assert by_id["eq30.thd3_thd2"]["printed"] == "thetadot3/thetadot2 = theta1"
    assert by_id["eq30.thd3_thd2"]["correct"] == "thetadot3/thetadot2"
    assert by_id["eq5"]["label"] == by_id["eq5"]["title"] == "Eq. (5): Input-output equation"
    assert by_id["eq29.1"]["label"] == (
        "Eq. (29), line 1: thetadot4/thetadot1 on an Aronhold-Kennedy line")
    assert by_id["eq32"]["label"] == "Eq. (32): the critical values of v1 (P13 extreme)"
    assert by_id["table3.P13_2"]["label"] == "Table III, row 2, P13"


def test_order_is_the_papers():
    ids = ["table1.theta2", "eq30.thd4_thd1", "eq10", "coef", "eq5", "eq4", "eq30", "eq9",
           "eq23.theta4", "eq6", "table2.condition1"]
    got = sorted(ids, key=lambda k: V._order({"id": k}))
    assert got == ["eq4", "eq5", "coef", "eq6", "eq9", "eq10", "eq23.theta4", "eq30",
                   "eq30.thd4_thd1", "table1.theta2", "table2.condition1"]


def _item(**kw) -> dict:
    it = {"id": "eq5", "kind": "equation", "verdict": "verified", "status": "verified",
          "severity": "", "printed": "p", "correct": "c", "evidence": "e", "note": "",
          "label": "Eq. (5)", "title": "Eq. (5)"}
    it.update(kw)
    return it


@pytest.mark.parametrize("data, ok", [
    ([_item()], True),
    ([_item(verdict="erratum", status="erratum")], True),
    ([_item(verdict="quoted")], True),
    ([], False), ({}, False), ("x", False), ([_item(), 3], False),
    ([_item(verdict="erratum")], False),
    ([_item(verdict="wrong")], False),
    ([{**_item(), "extra": 1}], False),
    ([{k: v for k, v in _item().items() if k != "note"}], False),
    ([_item(id=5)], False), ([_item(kind=None)], False), ([_item(evidence=[])], False),
    ([_item(label=1)], False),
])
def test_a_cached_report_must_have_the_shape(data, ok):
    assert V._valid_report(data) is ok


def test_report_is_read_back_unless_refreshed(monkeypatch):
    calls, stored = [], {}
    monkeypatch.setattr(V, "_build", lambda: calls.append(1) or [_item()])
    monkeypatch.setattr(V._cache, "load", lambda name, key, validate=None: stored.get(
        (name, key)) if validate(stored.get((name, key))) else None)
    monkeypatch.setattr(V._cache, "store", lambda name, key, value: stored.update(
        {(name, key): value}))
    assert V.report() == [_item()] and len(calls) == 1
    assert set(stored) == {("report", V.report_key())}
    assert V.report() == [_item()] and len(calls) == 1
    assert V.report(refresh=True) == [_item()] and len(calls) == 2


def test_report_key_follows_the_sources():
    key = V.report_key()
    assert re.fullmatch(r"[0-9a-f]{24}", key) and key == V.report_key()


def test_values_of_a_pose_are_the_oracles():
    p = geometry.pose((5, 6, 8, 2), 45.0, "minus", omega1=2.0, alpha1=-1.0)
    env = V.values(p)
    a1, a2, a3, a4 = 5.0, 6.0, 8.0, 2.0
    th = [float(t) for t in p.theta]
    assert [env[f"th{i}"] for i in range(1, 5)] == th
    assert env["th2abs"] == th[0] + th[1]
    for i in range(1, 5):
        assert env[f"v{i}"] == pytest.approx(math.tan(th[i - 1] / 2), rel=1e-12)
        assert env[f"thd{i}"] == float(p.omega[i - 1])
        assert env[f"thdd{i}"] == float(p.alpha[i - 1])
        assert env[f"vd{i}"] == pytest.approx(  # d tan(t/2)/dt = (1 + v^2) thetadot / 2
            (1 + env[f"v{i}"] ** 2) * env[f"thd{i}"] / 2, rel=1e-12)
        assert env[f"vdd{i}"] == float(p.vddot(i))
    assert (env["A1"], env["A2"], env["B1"], env["B2"]) == (-7.0, 5.0, 9.0, 21.0)
    assert (env["C1"], env["C2"], env["D1"], env["D2"]) == (5.0, 17.0, 1.0, -11.0)
    assert (env["A"], env["B"], env["C"], env["D"]) == (-35.0, 189.0, 85.0, -11.0)
    assert env["k1"] == (a1**2 - a2**2 + a3**2 + a4**2) / (2 * a1 * a3)
    assert (env["k2"], env["k3"], env["k4"]) == (a4 / a1, a4 / a3, a4 / a2)
    assert env["k5"] == (a3**2 - a1**2 - a2**2 - a4**2) / (2 * a1 * a2)
    assert env["a1"] == a1 and env["a4"] == a4 and env["P13"] == float(p.icv["P13"][0])
    assert env["d_P13P12"] == float(p.dist["d_P13P12"])
    g = V._generic(env, 3)
    assert (g["v_i"], g["vdot_i"], g["vddot_i"], g["thetadot_i"], g["thetaddot_i"]) == (
        env["v3"], env["vd3"], env["vdd3"], env["thd3"], env["thdd3"])
    assert "v_i" not in env  # a copy


def test_configurations_are_well_conditioned_and_seeded():
    ps = V.configurations(3, seed=7)
    assert len(ps) == 6 and [geometry.mode_of(p) for p in ps] == ["minus"] * 3 + ["plus"] * 3
    for p in ps:
        a = [float(x) for x in p.a]
        assert all(1.0 <= x <= 10.0 and round(x, 3) == x for x in a)
        vs = [abs(float(p.v(i))) for i in range(1, 5)]
        assert max(vs) <= 20 and min(vs) >= 0.02 and abs(float(p.icv["P13"][0])) <= 200
        assert min(abs(math.sin(float(p.theta[k]))) for k in (1, 2)) >= 0.1
        assert 0.5 <= abs(float(p.omega[0])) <= 5.0 and abs(float(p.alpha[0])) <= 5.0
        assert p.icv["P24"] is not None
    again = V.configurations(3, seed=7)
    assert [[float(x) for x in p.a] for p in again] == [[float(x) for x in p.a] for p in ps]
    assert [float(p.a[0]) for p in V.configurations(3, seed=8)] != [float(p.a[0]) for p in ps]
    assert len(V.configurations()) == 2 * V.N_CONFIGS


def test_formats_and_words():
    assert V._fmt(1234567.0) == "1.23457e+06" and V._fmt(0.5) == "0.5"
    assert V._plain_sym("thd4/thd1 = th2 + thd10") == "thetadot4/thetadot1 = theta2 + thetadot10"
    assert V._plain_sym("xthd1") == "xthd1"
    text = V._transcription_text("a dot lost", "th4/thd1", "thd4/thd1")
    assert text.startswith("Transcription damage, not the paper's error: our source text (a "
                           "text conversion of the published paper) reads theta4/thetadot1, a "
                           "dot lost; repaired to thetadot4/thetadot1 the equation")
    dotted = [k[2:] for k, e in P.EQUATIONS.items() if "\\frac{\\dot{\\theta}" in e["latex"]]
    assert dotted and f"fraction numerators in Eqs. ({', '.join(dotted)})." in text


def test_config_text():
    p = geometry.pose((5, 6, 8, 2), 45.0, "plus", omega1=2.5)
    th = ", ".join(f"{math.degrees(float(t)):.4f}" for t in p.theta)
    assert V._config_text(p) == (f"a = (5, 6, 8, 2), theta = ({th}) deg, mode plus, "
                                 "thetadot1 = 2.5000")


def test_a_value_exactly_half_a_unit_off_rounds_either_way():
    """The truth halfway between two printed values: both round it (round half either way)."""
    assert V._rounds_to(1.0657, 1.06575) and V._rounds_to(1.0658, 1.06575)
    assert V._rounds_to(0.0, 5e-5) and V._rounds_to(-0.0001, -5e-5)
    assert not V._rounds_to(0.0, 5.0001e-5)


def test_core_crosscheck_counts_and_measures_relative_differences(monkeypatch):
    import types

    import fourbar

    res = V.core_crosscheck()
    assert res["configurations"] == 16  # 8 per assembly mode by default
    assert V.core_crosscheck(3)["configurations"] == 6
    analyze = fourbar.analyze

    def off(*args, **kw):  # the core's accelerations 1e-6 too large (relatively)
        st = analyze(*args, **kw)
        return types.SimpleNamespace(theta=st.theta, omega=st.omega,
                                     alpha={i: st.alpha[i] * (1 + 1e-6) for i in range(1, 5)})

    monkeypatch.setattr(fourbar, "analyze", off)
    res = V.core_crosscheck(3)
    # |d alpha| / max(1, |alpha|) = 1e-6 wherever |alpha| >= 1 (some link's is, at 6 poses)
    assert res["max_rate_rel_diff"] == pytest.approx(1e-6, rel=1e-6)
    assert res["max_theta_diff_deg"] < 1e-9


def test_the_report_configurations_span_their_input_rates():
    """The 32 configurations of the report draw |thetadot1| from [0.5, 5] and use that range:
    slow and fast inputs both occur (a narrower or wider draw changes the sample)."""
    w = [abs(float(p.omega[0])) for p in V.configurations()]
    assert all(0.5 <= x <= 5.0 for x in w)
    assert min(w) < 1.0 and max(w) > 4.5
    al = [float(p.alpha[0]) for p in V.configurations()]
    assert all(-5.0 <= x <= 5.0 for x in al) and min(al) < -4.0 and max(al) > 4.0


def test_a_symbol_the_expansion_cancels_still_gets_a_value(checker):
    """``same`` and ``proportional`` evaluate the compact forms at points drawn for the expanded
    ones; a symbol of the compact form that the expansion of A1..D2 cancels (here s times
    A1 minus its definition, Eq. 5) is given a value, any, so the comparison is still made."""
    import sympy as sp

    from fourbar.symbolic.symbols import A1, FACTORS, a1, a2

    s = sp.Symbol("s_cancelled", real=True)
    # 0 once A1 is written out and the whole expanded; substituting numbers alone leaves it a
    # polynomial in s that sympy does not cancel, so s must be given a value
    nothing = s * (A1 - FACTORS[A1]) + (s + 1) ** 2 - s ** 2 - 2 * s - 1
    d = A1 * a2 + a1 ** 2
    assert checker.same(d + nothing, d) and checker.same(d, d + nothing)
    assert not checker.same(d + nothing + a1, d)
    assert checker.proportional(3 * d + nothing, d)
    assert not checker.proportional(3 * d + nothing + a1, d)


def test_a_denominator_exactly_at_the_floor_still_counts(checker):
    """``proportional`` skips a point only where the denominator is below 1e-30 in size; one
    of exactly 1e-30 (the binary double, held exactly at 60 digits) is a ratio like any other."""
    import sympy as sp

    c = sp.Rational(1e-30)  # the double nearest 1e-30, exactly
    assert checker.proportional(2 * c, c)
    assert checker.proportional(c / 2, c / 4) is False  # every point skipped: no ratio


# --- survivors of the 150-mutant sample (helper ver1): one equation, Eq. (32), Eq. (39) ---


def _only(monkeypatch, checker, eqs: dict) -> dict:
    """Equation items of ``eqs`` alone (P.EQUATIONS narrowed), by id."""
    monkeypatch.setattr(P, "EQUATIONS", eqs)
    return {it["id"]: it for it in V._equation_items(checker)}


def test_an_erratum_says_the_printed_form_is_not_the_derived_one(monkeypatch, checker):
    """Eq. (22), an erratum of the paper (P13 + a4 where the derivation has P13 - a4): the
    evidence says so in full."""
    it = _only(monkeypatch, checker, {"eq22": P.EQUATIONS["eq22"]})["eq22"]
    assert (it["verdict"], it["status"], it["severity"]) == ("erratum", "erratum",
                                                              tv.ERRATA["eq22"])
    assert ("The printed form is NOT equal to the derived one up to a constant factor (exact "
            "test at random points, 50 digits).") in it["evidence"]


def test_a_verified_equation_has_no_misprinted_left_side(monkeypatch, checker):
    """Eq. (12), verified by the errata list: its evidence names no misprinted left side and
    no transcription damage (the left side is checked only when it differs from the derived)."""
    assert "eq12" not in tv.ERRATA and "eq12" not in tv.TRANSCRIPTION
    it = _only(monkeypatch, checker, {"eq12": P.EQUATIONS["eq12"]})["eq12"]
    assert (it["verdict"], it["status"], it["severity"]) == ("verified", "verified", "")
    assert "misprinted" not in it["evidence"] and "Transcription" not in it["evidence"]
    assert "Printed form equals the derived one (exact test" in it["evidence"]


def test_a_misprinted_left_side_is_counted_against_the_configurations(monkeypatch, checker):
    """Eq. (12) with its left side misprinted vd3/vd1 (not a known transcription pattern): a
    typo-severity erratum whose evidence names both left sides and counts the configurations
    where vd3/vd1 is not the true vd4/vd1 (vd_i = (1 + v_i^2) thetadot_i / 2, oracle poses)."""
    eq = {**P.EQUATIONS["eq12"], "lhs": "vd3/vd1"}
    it = _only(monkeypatch, checker, {"eq12": eq})["eq12"]
    assert (it["verdict"], it["status"], it["severity"]) == ("erratum", "erratum", "typo")
    assert "The left side is misprinted: printed 'vd3/vd1', derived 'vd4/vd1'." in it["evidence"]

    def vd(p, i):
        return (1 + math.tan(float(p.theta[i - 1]) / 2) ** 2) * float(p.omega[i - 1]) / 2

    ps = checker.configs
    off = sum(abs(vd(p, 3) - vd(p, 4)) > 1e-7 * abs(vd(p, 4)) for p in ps)
    assert off > 0
    assert f"With the printed left side it fails at {off} of {len(ps)} configurations." in (
        it["evidence"])


def test_a_derivation_stated_with_a_right_side_is_compared_as_a_difference(monkeypatch,
                                                                          checker):
    """Eq. (5) against its derivation restated as lhs = 8 a1 a3 v1 v4 (the same equation):
    the zero form printed is compared with derived lhs minus rhs, so it stays verified."""
    import copy

    ck = copy.copy(checker)
    d5 = checker.derived["eq5"]
    assert d5["rhs"] == "0" and "- 8*a1*a3*v1*v4" in d5["lhs"]
    ck.derived = {**checker.derived, "eq5": {
        **d5, "lhs": d5["lhs"].replace(" - 8*a1*a3*v1*v4", ""), "rhs": "8*a1*a3*v1*v4"}}
    it = _only(monkeypatch, ck, {"eq5": P.EQUATIONS["eq5"]})["eq5"]
    assert (it["verdict"], it["status"], it["severity"]) == ("verified", "verified", "")
    assert "equals the derived one up to a constant factor" in it["evidence"]


def test_a_definition_points_to_its_independent_check(monkeypatch, checker):
    """Eq. (34), verified: the comparison with itself is said to be of a definition, and the
    independent check (poses found from the coupler's direction) follows, as one sentence."""
    it = _only(monkeypatch, checker, {"eq34": P.EQUATIONS["eq34"]})["eq34"]
    assert (it["verdict"], it["status"], it["severity"]) == ("verified", "verified", "")
    assert (" That comparison is of a definition with the same definition; the independent "
            "check is: " + checker.parallel_text("eq34")) in it["evidence"]


def test_eq32_would_be_verified_if_printed_as_derived(monkeypatch, checker):
    """Eq. (32) is an erratum only for its degree (12 for both modes together, per the errata
    list; 2 real critical values per mode holds): printed with degree 12 it is verified."""
    it = V._eq32_item(checker)
    assert (it["verdict"], it["status"], it["severity"]) == ("erratum", "erratum",
                                                              tv.ERRATA["eq32"])
    monkeypatch.setattr(P, "EQ32", {**P.EQ32, "degree": 12})
    it = V._eq32_item(checker)
    assert (it["verdict"], it["status"], it["severity"]) == ("verified", "verified", "")
    monkeypatch.setattr(P, "EQ32", {**P.EQ32, "real_roots": 3})
    assert V._eq32_item(checker)["status"] == "erratum"


@pytest.fixture(scope="module")
def eq39():
    return V._eq39_item({"minus": [{"thetaddot4": -96.1559}]})  # Table IV's, by hand


def test_eq39_drag_link_maximum_is_in_mode_minus(eq39):
    """The drag-link's largest |thetaddot4| (Table I, thetadot1 = 10, mode minus) is reported
    where the oracle's pose in mode minus has it: a local maximum of value 96.1559."""
    from fourbar.paper import numbers as NB

    m = re.search(r"the true maximum \|thetaddot4\| is ([0-9.]+) at theta1 = (-?[0-9.]+) deg "
                  r"\(Table IV: 96\.1559\)", eq39["evidence"])
    assert m and float(m[1]) == pytest.approx(96.1559, abs=1e-4)
    t = float(m[2])

    def acc(t1):
        return abs(float(geometry.pose(NB.TABLE1_A, t1, "minus", omega1=10.0).alpha[3]))

    assert acc(t) == pytest.approx(96.1559, abs=1e-3)
    assert acc(t - 0.05) < acc(t) and acc(t + 0.05) < acc(t)


def test_eq39_rest_pose_formula_and_its_90_degree_case(eq39):
    """The derived rest-pose law thetaddot4 = -thetadot1^2 a1 (a1 + a2 cos theta2) /
    (a2 a3 sin theta3) holds at the oracle's extended rest poses; with a transmission angle of
    90 deg (a = (1, 7, 6, 10)) it is the crank-rocker formula, as the verdict text says."""
    assert eq39["verdict"] == "quoted" and "eq39" in tv.QUOTED
    assert ("The crank-rocker expression is therefore |thetaddot4| at the extended rest pose "
            "exactly when the transmission angle there is 90 deg, (a1 + a2)^2 + a3^2 = a4^2, "
            "and |sin theta3| times it otherwise;") in eq39["correct"]
    w = 10.0
    for a in ((2, 7, 6, 8), (1, 7, 6, 10)):
        a1, a2, a3, a4 = a
        c = ((a1 + a2) ** 2 + a4**2 - a3**2) / (2 * (a1 + a2) * a4)  # law of cosines
        p = geometry.pose(a, math.degrees(math.acos(c)), "minus", omega1=w)
        assert abs(float(p.theta[1])) < 1e-9 and abs(float(p.omega[3])) < 1e-9  # at rest
        s3 = math.sin(float(p.theta[2]))
        law = -(w**2) * a1 * (a1 + a2) / (a2 * a3 * s3)
        assert float(p.alpha[3]) == pytest.approx(law, rel=1e-9)
        assert f"|thetaddot4| = {abs(law):.4f}" in eq39["evidence"]
    assert abs(s3) == pytest.approx(1.0, abs=1e-12)  # (1 + 7)^2 + 6^2 = 10^2
    assert abs(law) == pytest.approx(w**2 * 1 * 8 / (7 * 6), rel=1e-12)
