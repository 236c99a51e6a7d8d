"""Issue 22's mutation-killing tests for the verification checker's internals and the
independent routes it uses (mutation target ``verify``).

The checker's methods are called directly on small sympy expressions whose truth is known by
hand (an identity, a quantity just over the tolerance, a symbol the point leaves out, a radicand
negative at every configuration), so each test is fast; the cross-check with the numeric core
and the cache key are driven through stand-ins whose effect is known exactly.
"""

from __future__ import annotations

import pytest
import sympy as sp

from fourbar.paper import verify as V


@pytest.fixture(scope="module")
def checker():
    return V._Checker()


def test_core_crosscheck_floors_the_angular_velocity_scale_at_one(monkeypatch):
    """The core's angular velocities all 1e-6 rad/s too large (absolutely): where some link turns
    slower than 1 rad/s the floor of 1 makes the relative difference the absolute one, 1e-6."""
    import types

    import fourbar

    ps = V.configurations(3)
    # the precondition, from the geometry oracle's poses: some |thetadot_i| is below 1
    assert min(abs(float(w)) for p in ps for w in p.omega) < 1.0
    analyze = fourbar.analyze

    def off(*args, **kw):
        st = analyze(*args, **kw)
        return types.SimpleNamespace(theta=st.theta, alpha=st.alpha,
                                     omega={i: st.omega[i] + 1e-6 for i in range(1, 5)})

    monkeypatch.setattr(fourbar, "analyze", off)
    res = V.core_crosscheck(3)
    assert res["max_rate_rel_diff"] == pytest.approx(1e-6, rel=1e-6)
    assert res["configurations"] == 6 and res["max_theta_diff_deg"] < 1e-9


def test_report_key_follows_the_symbolic_python_sources(monkeypatch, tmp_path):
    """The key changes when a Python file of the symbolic package changes (here a stand-in
    folder), and not when a file of another kind there does."""
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "notes.txt").write_text("one\n")
    monkeypatch.setattr(V, "_SYM", tmp_path)
    before = V.report_key()
    (tmp_path / "notes.txt").write_text("two\n")
    assert V.report_key() == before
    (tmp_path / "a.py").write_text("x = 2\n")
    assert V.report_key() != before


def test_ev_gives_the_exact_value_when_the_point_leaves_a_symbol_out(checker):
    """A symbol missing from the point (here y, or the branch sign pm when none is given) sends
    ``_ev`` to exact substitution, which still gives the value where the symbol's term vanishes:
    x y + 1 at x = 0 is 1, pm x + 2 at x = 0 is 2."""
    x, y = sp.symbols("x_ev y_ev", real=True)
    pm = checker.ns["pm"]
    with checker.mp.workdps(60):
        assert checker._ev(x * y + 1, {x: sp.Integer(0)}) == 1
        assert checker._ev(pm * x + 2, {x: sp.Integer(0)}) == 2
        assert checker._ev(pm * x + 2, {x: sp.Integer(3)}, pm=-1) == -1


def test_ev_keeps_sixty_digits_on_the_compiled_route(checker):
    """At a point where the compiled function is finite, ``_ev`` evaluates at 60 digits from the
    exact rationals: x/3 at x = 1 is 1/3 to 1e-58 (a 50-digit value would be 3e-51 off), and
    sqrt(x) at x = -4 is 2i."""
    x = sp.Symbol("x_digits", real=True)
    mp = checker.mp
    with mp.workdps(60):
        third = checker._ev(x / 3, {x: sp.Integer(1)})
        assert abs(third - mp.mpf(1) / 3) < mp.mpf("1e-58")
        root = checker._ev(sp.sqrt(x), {x: sp.Integer(-4)})
        assert abs(root - mp.mpc(0, 2)) < mp.mpf("1e-58")


def test_same_has_an_absolute_floor_of_1e_30(checker):
    """Where the derived value is tiny (x 1e-40) the tolerance of ``same`` is 1e-30 (1 + |d|),
    about 1e-30: a difference of 1.5e-30 is too much, one of 0.5e-30 is within it."""
    x = sp.Symbol("x_floor", real=True)
    tiny = sp.Rational(1, 10**30)
    d = x * tiny ** 2 * 10**20
    assert not checker.same(d + sp.Rational(3, 2) * tiny, d)
    assert checker.same(d + tiny / 2, d)


def test_numeric_skips_configurations_where_a_term_has_no_real_value(checker):
    """The zero form is evaluated in real (math) arithmetic: sqrt(-1 - v1^2) has no real value
    at any configuration, so none is counted; the identity vdot1 = (1 + v1^2) thetadot1 / 2
    (the derivative of tan(theta1/2)) holds at all 32."""
    v1, vd1, thd1 = (checker.ns[n] for n in ("v1", "vd1", "thd1"))
    res = checker.numeric(sp.sqrt(-1 - v1**2), sp.Integer(0), zero_form=True)
    assert (res["n"], res["fails"], res["worst_env"]) == (0, 0, None)
    ok = checker.numeric(vd1, (1 + v1**2) * thd1 / 2, zero_form=True)
    assert ok["n"] == 2 * V.N_CONFIGS and ok["fails"] == 0 and ok["worst"] < 1e-12


def test_parallel_text_quotes_the_equation_asked_for():
    """Eqs. (36) and (37) each get their own residual in the text (the stand-in results give
    them different bounds), and the control and pose count are the same for both."""
    ck = V._Checker.__new__(V._Checker)  # parallel_text reads only the cached results
    ck._par = {"linkages": [((5, 6, 8, 2), "minus", 2), ((4, 5, 3.5, 2), "plus", 0)],
               "plus_x": 1, "minus_x": 1, "eq33": 1e-40, "eq34": 1e-40, "eq34_on_minus_x": 1.5,
               "eq36": 1e-40, "eq37": 3e-35, "control36": 0.0271}
    t36, t37 = ck.parallel_text("eq36"), ck.parallel_text("eq37")
    assert "the residual of Eq. (36) divided by a1 + a3 is at most 1e-40;" in t36
    assert "the residual of Eq. (37) divided by a1 + a3 is at most 3e-35;" in t37
    for t in (t36, t37):
        assert t.startswith("at all the 2 poses of the linkages a = (5, 6, 8, 2) (both modes)")
        assert "at generic poses of the same linkages it is at least 0.0271" in t
