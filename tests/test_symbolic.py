"""fourbar.symbolic: every derived equation against independent numerics (loop-closure geometry
of fourbar.paper.geometry and, when importable, the numeric core fourbar.analyze), the LaTeX
contract and the disk cache."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fourbar import symbolic
from fourbar.paper.geometry import pose
from fourbar.paper.verify import _generic, configurations, values
from fourbar.symbolic.symbols import NAMESPACE

NS = dict(NAMESPACE)
for _n in ("v_i", "vdot_i", "vddot_i", "thetadot_i", "thetaddot_i"):
    NS[_n] = sp.Symbol(_n, real=True)

EQS = symbolic.equations()
#: Equations checked numerically here (identities at any configuration).
NUMERIC = [k for k in EQS if k not in ("eq2", "eq4", "coef", "eq32", "eq33", "eq34", "eq35",
                                       "eq36", "eq37", "eq38")]


def _residual(eq_id):
    """(names, f_lhs, f_rhs, f_scale): f_scale is the sum of |terms| of lhs - rhs."""
    d = EQS[eq_id]
    lhs, rhs = sp.sympify(d["lhs"], locals=NS), sp.sympify(d["rhs"], locals=NS)
    names = sorted({s.name for s in (lhs - rhs).free_symbols})
    syms = [NS[n] for n in names]
    fl = sp.lambdify(syms, lhs, "math")
    fr = sp.lambdify(syms, rhs, "math")
    terms = sp.lambdify(syms, list(sp.Add.make_args(sp.expand(lhs - rhs))), "math")
    return names, fl, fr, lambda *x: sum(abs(t) for t in terms(*x))


@pytest.fixture(scope="module")
def configs():
    return configurations(8, seed=7)


@pytest.mark.parametrize("eq_id", NUMERIC)
def test_derived_equation_holds_at_random_configurations(eq_id, configs):
    names, fl, fr, fs = _residual(eq_id)
    modes = set()
    for p in configs:
        for i in (range(1, 5) if eq_id in ("eq13", "eq14", "eq41") else [None]):
            env = _generic(values(p), i) if i else values(p)
            args = [env[n] for n in names]
            lv, rv = fl(*args), fr(*args)
            assert abs(lv - rv) <= 1e-10 * (fs(*args) + abs(lv)), (eq_id, p.a)
        modes.add(math.sin(p.theta[2]) > 0)
    assert modes == {True, False}  # both assembly modes were exercised


def test_against_numeric_core_when_present(configs):
    core = pytest.importorskip("fourbar.kinematics.state")
    from fourbar import Linkage, analyze

    assert core is not None
    names, fl, fr, _ = _residual("eq15")
    n18, f18l, f18r, _ = _residual("eq28")
    for p in configs:
        mode = "minus" if math.sin(p.theta[2]) < 0 else "plus"
        stt = analyze(Linkage(*p.a), math.degrees(p.theta[0]), mode=mode, omega=p.omega[0])
        env = values(p)
        env.update({f"v{i}": math.tan(math.radians(stt.theta[i]) / 2) for i in range(1, 5)})
        assert fr(*[env[n] for n in names]) == pytest.approx(stt.omega[4] / stt.omega[1],
                                                              rel=1e-9)
        assert f18r(*[env[n] for n in n18]) == pytest.approx(stt.omega[4] / stt.omega[2],
                                                              rel=1e-9)


_IO = {k: _residual(k) for k in ("eq5", "eq6", "eq7", "eq8", "eq9", "eq10", "eq40", "eq46")}


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(a=st.tuples(*[st.floats(1.0, 10.0)] * 4), t1=st.floats(-179.0, 179.0),
       mode=st.sampled_from(["minus", "plus"]), w=st.floats(0.5, 5.0), al=st.floats(-5, 5))
def test_io_and_acceleration_equations_property(a, t1, mode, w, al):
    p = pose(a, t1, mode, omega1=w, alpha1=al)
    if p is None or max(abs(p.v(i)) for i in range(1, 5)) > 50:
        return
    env = values(p)
    for eq_id, (names, fl, fr, fs) in _IO.items():
        args = [env[n] for n in names]
        assert abs(fl(*args) - fr(*args)) <= 1e-10 * fs(*args), eq_id


def test_eq32_true_degree_and_real_roots():
    facts = EQS["eq32"]["facts"]
    assert facts["degree"] == 12  # the paper claims 6
    case = facts["cases"][0]
    assert case["a"] == [5, 6, 8, 2] and case["even_in_v1"] and case["real_roots"] == 4
    # Table III's theta1crit1, crit2 (mode minus) and their mirror images (mode plus)
    got = sorted(round(r["theta1_deg"], 4) for r in case["roots"])
    assert got == [-154.3136, -11.7026, 11.7026, 154.3136]


def test_io_equations_match_the_paper_where_it_is_right():
    # Eq. (8)'s cross term is -8 a1 a3 (so Eq. 18's 4 a2 a4 is the misprint)
    assert "- 8 a_{1} a_{3} v_{2} v_{3}" in symbolic.latex("eq8")
    assert "- 8 a_{2} a_{4} v_{3} v_{4}" in symbolic.latex("eq10")
    assert symbolic.latex("eq5").startswith("A v_{1}^{2} v_{4}^{2} + B v_{1}^{2} + C v_{4}^{2}")


def test_latex_contract():
    ids = symbolic.ids()
    assert ids[0] == "eq1" and "eq46" in ids and "coef" in ids
    for k in ids:
        tex = symbolic.latex(k)
        if k != "coef":
            assert tex.endswith(rf"\tag{{{EQS[k]['number']}}}"), k
    with pytest.raises(KeyError):
        symbolic.latex("eq999")
    assert symbolic.latex_all()["eq18"] == symbolic.latex("eq18")


def test_cache_warm_path_is_sympy_free(tmp_path):
    """The warm path reads the disk cache without importing sympy (its time is measured by
    scripts/bench.py, not asserted here)."""
    env = dict(os.environ, FOURBAR_CACHE=str(tmp_path))
    code = ("import time, sys; t = time.perf_counter(); import fourbar.symbolic as s; "
            "x = s.latex('eq18'); print(time.perf_counter() - t, 'sympy' in sys.modules)")
    cold = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          check=True)
    assert len(list(tmp_path.glob("symbolic-*.json"))) == 1
    assert cold.stdout.split()[1] == "True"  # the cold run derived with sympy
    warm = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          check=True)
    assert warm.stdout.split()[1] == "False"
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporary file


def test_cache_is_deterministic(tmp_path):
    from fourbar.symbolic.derive import derive_json

    a = derive_json()
    assert a == EQS  # same content as the cached run
