"""fourbar.paper.verify and `fourbar verify`: the statuses of the report.

The errata asserted here were found by derivation (fourbar.symbolic) and by independent
computation (fourbar.paper.geometry / numbers); each is explained in the report's evidence."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from fourbar.paper.verify import report

ERRATA = {
    "eq3": "error",            # k1 where Eq. (2)'s k2 = a4/a1 belongs
    "eq15": "typo",            # theta_4 / thetadot_1
    "eq18": "error",           # 4 a2 a4 where Eq. (8) gives 4 a1 a3
    "eq21": "typo",            # theta_4 / thetadot_1
    "eq22": "error",           # P13 / (P13 + a4): must be P13 / (P13 - a4)
    "eq24": "error",           # sign: -d_P24P12 / (d_P24P12 + d_P12P14)
    "eq25": "error",           # sign: -d_P13P12 / (d_P13P12 + d_P12P23)
    "eq28": "typo",            # dotted partial signs for thetadots
    "eq29.1": "typo",          # theta_4 / thetadot_1
    "eq29.2": "error",         # d_P14P12 in the denominator (formula gives 0.5725)
    "eq29.3": "error",         # formula gives +1.2593; true ratio -1.2593
    "eq30.thd3_thd2": "error",  # -1.2593, not -1.2595
    "eq31": "error",           # denominator - a3 v1 must be - a3 v4
    "eq32": "error",           # degree 12 in v1 (6 in v1^2), 4 real roots
    "eq35": "error",           # radicand -(A1B2 v1^2 + C2D2)(A2B1 v1^2 + C1D1)
    "eq38": "error",           # 4 a1 v1^2 must be 4 a1^2 v1^2
    "eq39": "error",           # cited closed form does not hold
    "eq44": "error",           # coefficient of vdot2^2 is B1C1 v3^2 + A1D2
    "eq46": "error",           # 4 a2 a4 -> -4 a2 a4 and 8 a2 a4 -> -8 a2 a4 (Eq. 10)
    "table1.d_P13P12": "error",  # -29.1369
    "table2.condition2": "error",
    "table3.P13_1": "error",   # -4.6977
    "table4.thetaddot4_1": "error",  # -96.1559 in mode minus
    "table4.thetaddot4_2": "error",  # +92.5833 in mode minus
}


@pytest.fixture(scope="module")
def items():
    return report()


def test_statuses(items):
    by_id = {it["id"]: it for it in items}
    for k, sev in ERRATA.items():
        assert by_id[k]["status"] == "erratum", k
        assert by_id[k]["severity"] == sev, k
    for k, it in by_id.items():
        if k not in ERRATA:
            assert it["status"] == "verified", (k, it["evidence"])
    # every numbered equation 1..46 is covered
    numbers = {int(k.split(".")[0][2:]) for k in by_id if k.startswith("eq")}
    assert numbers == set(range(1, 47))


def test_item_shape(items):
    for it in items:
        assert set(it) == {"id", "kind", "status", "severity", "printed", "correct", "evidence",
                           "note"}
        assert it["status"] in ("verified", "erratum") and it["evidence"]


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
    txt = subprocess.run([sys.executable, "-m", "fourbar", "verify", "--errata"],
                         capture_output=True, text=True, check=True).stdout
    assert "ERR eq18" in txt and "ok  eq1" not in txt


def test_core_crosscheck():
    from fourbar.paper.verify import core_crosscheck

    res = core_crosscheck(4)
    assert res is not None, "the numeric core must be importable"
    assert res["max_theta_diff_deg"] < 1e-9 and res["max_rate_rel_diff"] < 1e-9
