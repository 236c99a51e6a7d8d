"""Instant centres: the Aronhold-Kennedy ratios (21), (24)-(26), P13 in v1, v4 (22), (31), and
the critical-point equation (32) with its true degree.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from fourbar.symbolic import render as L
from fourbar.symbolic.position import io_factored
from fourbar.symbolic.record import Derived
from fourbar.symbolic.symbols import (
    DIST,
    LATEX_NAMES,
    P13,
    PRODUCTS,
    THD,
    V,
    a1,
    a2,
    a3,
    a4,
    expand_factors,
    half_angle,
)

AK_LINES: dict[str, dict] = {
    "eq21": {"number": 21, "ratio": (4, 1), "icv": "P13",
             # link 1 about P14 (thetadot1) minus link 3 about P34 (thetadot4)
             "chain": [(1, 1, "P14"), (4, -1, "P34")], "xyz": ("P13", "P14", "P34")},
    "eq24": {"number": 24, "ratio": (1, 2), "icv": "P24",
             # link 2 w.r.t. ground: link 1 about P14 then link 2 about P12
             "chain": [(1, 1, "P14"), (2, 1, "P12")], "xyz": ("P24", "P12", "P14")},
    "eq25": {"number": 25, "ratio": (3, 2), "icv": "P13",
             # link 3 w.r.t. link 1: link 2 about P12 then link 3 about P23
             "chain": [(2, 1, "P12"), (3, 1, "P23")], "xyz": ("P13", "P12", "P23")},
    "eq26": {"number": 26, "ratio": (4, 3), "icv": "P24",
             # link 2 w.r.t. ground: link 3 about P34, then link 2 w.r.t. link 3 about P23
             "chain": [(4, 1, "P34"), (3, -1, "P23")], "xyz": ("P24", "P23", "P34")},
}
"""For each Aronhold-Kennedy ratio: equation number, (numerator, denominator) joint indices of
thetadot, the ICV whose relative velocity vanishes, the rotations (rate index, sign, pivot)
whose sum is the velocity of that ICV in the relative motion, and the three ICVs X, Y, Z
used by the printed form d_XY / (d_XY + d_YZ)."""


def aronhold_kennedy(eq_id: str) -> Derived:
    """One of Eqs. (21), (24)-(26) from the velocity composition along its line.

    A rotation at rate w about pivot P moves the point of the line at coordinate s with normal
    velocity w (s - s_P). The ICV named in `AK_LINES` has zero velocity in the relative
    motion, which fixes the ratio; it is then written in the directed distances d_XY, d_YZ of
    the printed form (s_X = 0, s_Y = d_XY, s_Z = d_XY + d_YZ)."""
    spec = AK_LINES[eq_id]
    s = {name: sp.Symbol(f"s_{name}", real=True) for name in ("P12", "P13", "P14", "P23", "P24",
                                                               "P34")}
    w = {k: THD[k - 1] for k in range(1, 5)}
    x = s[spec["icv"]]
    condition = sum(sign * w[k] * (x - s[p]) for k, sign, p in spec["chain"])
    num, den = spec["ratio"]
    r = sp.Symbol("r")
    ratio = sp.solve(condition.subs(w[num], r * w[den]), r)[0]
    X, Y, Z = spec["xyz"]
    p, q = DIST[(X, Y)], DIST[(Y, Z)]
    in_d = sp.simplify(ratio.subs({s[X]: 0, s[Y]: p, s[Z]: p + q}))
    sign = 1 if sp.simplify(in_d - p / (p + q)) == 0 else -1
    if sp.simplify(in_d - sign * p / (p + q)) != 0:
        raise RuntimeError(f"{eq_id}: unexpected form {in_d}")
    lhs = w[num] / w[den]
    pt, qt = LATEX_NAMES[p], LATEX_NAMES[q]
    body = (rf"\frac{{{LATEX_NAMES[w[num]]}}}{{{LATEX_NAMES[w[den]]}}} = "
            rf"{'-' if sign < 0 else ''}\frac{{{pt}}}{{{pt} + {qt}}}")
    chain = " ".join(f"{'-' if sg < 0 else '+'} thetadot{k} (s - s_{pv})"
                     for k, sg, pv in spec["chain"]).lstrip("+ ")
    steps = [f"Normal velocity of the point s of the line in the relative motion: {chain}; "
             f"it vanishes at s = s_{spec['icv']}.",
             f"thetadot{num}/thetadot{den} = {sp.sstr(ratio)} = {sp.sstr(in_d)} "
             f"with s_{X} = 0, s_{Y} = d_{X}{Y}, s_{Z} = d_{X}{Y} + d_{Y}{Z}."]
    return Derived(eq_id, spec["number"], f"Aronhold-Kennedy ratio thetadot{num}/thetadot{den}",
                   lhs, sign * p / (p + q), L.tagged(body, spec["number"]), steps)


@cache
def p13_rational() -> tuple[sp.Expr, sp.Expr]:
    """(N, D) with P13 = N / D: the x-axis crossing of the coupler line P12 P23 in v1, v4."""
    v1, v4 = V[0], V[3]
    c1, s1 = half_angle(v1)
    c4, s4 = half_angle(v4)
    bx, by = a1 * c1, a1 * s1
    cx, cy = a4 + a3 * c4, a3 * s4
    x = sp.cancel((bx * cy - by * cx) / (cy - by))
    n, d = sp.fraction(x)
    n, d = sp.expand(n), sp.expand(d)
    # normalise like the paper: denominator starting with +a1 v1 v4^2
    if sp.Poly(d, v1, v4).coeff_monomial(v1 * v4**2) != a1:
        n, d = -n, -d
    content = sp.gcd(sp.Poly(n, v1, v4).content(), a1)
    if content == a1:
        n = a1 * sp.expand(n / a1)
    return n, d


def _p13_tex() -> str:
    n, d = p13_rational()
    v = (V[0], V[3])
    inner = sp.expand(n / a1)
    return rf"\frac{{a_{{1}}\left({L.poly(inner, v)}\right)}}{{{L.poly(d, v)}}}"


def p13_equations() -> list[Derived]:
    """Eqs. (31) (P13 in v1, v4) and (22) (thetadot4/thetadot1 = P13 / (P13 - a4))."""
    n, d = p13_rational()
    v1, v4 = V[0], V[3]
    f = expand_factors(io_factored()[(1, 4)])
    # proof that P13/(P13 - a4) equals Eq. (15) on the curve F = 0
    ratio15 = -(sp.diff(f, v1)) * (1 + v1**2) / (sp.diff(f, v4) * (1 + v4**2))
    diff = sp.numer(sp.together(n / (n - a4 * d) - ratio15))
    rem = sp.rem(sp.Poly(sp.expand(diff), v4), sp.Poly(f, v4))
    if not rem.is_zero:
        raise RuntimeError("Eq. (22) does not reduce to Eq. (15) modulo Eq. (5)")
    x = _p13_tex()
    eq31 = Derived(
        "eq31", 31, "x-coordinate of the instant centre P13", P13, n / d,
        L.tagged(rf"P_{{13}} = {x}", 31),
        ["P13 = P12 + s (P23 - P12) with zero y: x = (Bx Cy - By Cx) / (Cy - By), "
         "B = a1 (cos th1, sin th1), C = (a4 + a3 cos th4, a3 sin th4), tangent half-angles."])
    # flattened (issue 14): P13 / (P13 - a4) with P13 given on its own line, not a fraction of
    # fractions
    show = P13 / L.add(P13, -a4)
    eq22 = Derived(
        "eq22", 22, "thetadot4/thetadot1 from P13 (Freudenstein's theorem 1 in v1, v4)",
        THD[3] / THD[0], (n / d) / (n / d - a4),
        L.tagged(rf"\begin{{aligned}}\frac{{\dot{{\theta}}_{{4}}}}{{\dot{{\theta}}_{{1}}}} &= "
                 rf"{L.ptex(show)}, \\ P_{{13}} &= {x}\end{{aligned}}", 22),
        ["Eq. (21) with d_P13P14 = -P13 and d_P14P34 = a4 gives P13 / (P13 - a4).",
         "Proof: the numerator of P13/(P13 - a4) minus Eq. (15) leaves remainder 0 on division "
         "by Eq. (5) with respect to v4."], display=(THD[3] / THD[0], show, {P13: n / d}))
    return [eq22, eq31]


def u_root_counts(pc: sp.Poly) -> dict[str, int]:
    """Exact root counts of an even polynomial in v1 as a polynomial in u = v1^2: degree, real
    positive, real negative, zero, and non-real roots (with multiplicity; Sturm counting)."""
    u = sp.Symbol("u")
    pu = sp.Poly(sum(c * u ** (m[0] // 2) for m, c in pc.terms()), u)
    real = int(pu.count_roots())
    zero = int(pu.as_expr().subs(u, 0) == 0)
    positive = int(pu.count_roots(0, None)) - zero
    return {"degree": int(pu.degree()), "positive": positive, "negative": real - positive - zero,
            "zero": zero, "nonreal": int(pu.degree()) - real}


def _critical(f: sp.Expr, g: sp.Expr, sub: dict) -> tuple[sp.Poly, list[str]]:
    """Res_v4(G, F) at the lengths ``sub`` without its factors (1 + v1^2)^e."""
    v1, v4 = V[0], V[3]
    res = sp.resultant(sp.expand(g.subs(sub)), sp.expand(f.subs(sub)), v4)
    _, factors = sp.factor_list(res)
    crit = sp.Integer(1)
    dropped = []
    for fac, e in factors:
        if sp.expand(fac - (1 + v1**2)) == 0:
            dropped.append(f"(1 + v1^2)^{e}")
            continue
        crit *= fac**e
    return sp.Poly(crit, v1), dropped


def critical_system() -> tuple[sp.Expr, sp.Expr]:
    """(F, G): Eq. (5) in the lengths and G = (N_v1 D - N D_v1) F_v4 - (N_v4 D - N D_v4) F_v1,
    the numerator of dP13/dv1 along F = 0 (Eq. 32 before elimination)."""
    v1, v4 = V[0], V[3]
    n, d = p13_rational()
    f = expand_factors(io_factored()[(1, 4)])
    g = ((sp.diff(n, v1) * d - n * sp.diff(d, v1)) * sp.diff(f, v4)
         - (sp.diff(n, v4) * d - n * sp.diff(d, v4)) * sp.diff(f, v1))
    return f, g


def critical_polynomial(lengths: tuple[int, int, int, int]) -> sp.Poly:
    """Eq. (32) eliminated: the critical-point polynomial in v1 at integer lengths (both
    assembly modes together)."""
    f, g = critical_system()
    return _critical(f, g, dict(zip((a1, a2, a3, a4), lengths, strict=True)))[0]


def branch_counts(pc: sp.Poly, f: sp.Expr, g: sp.Expr) -> dict[str, dict]:
    """Split the roots of the critical polynomial between the two solutions of Eq. (5) for v4,
    v4 = (-b +- sqrt(b^2 - 4 a c)) / (2 a) with the principal square root (one per assembly
    mode): for each branch, how many roots are real, non-real, and whether its non-real roots
    are closed under complex conjugation (so come in conjugate pairs)."""
    import mpmath

    v1, v4 = V[0], V[3]
    # the coefficients of F and G in v4, as polynomials in v1 compiled once to mpmath (what
    # substituting each root into F and G and building polynomials in v4 computed, 30 digits)
    fq, gq = sp.Poly(f, v4), sp.Poly(g, v4)
    f_co = [sp.lambdify(v1, c, modules="mpmath") for c in fq.all_coeffs()]
    g_co = [sp.lambdify(v1, c, modules="mpmath") for c in gq.all_coeffs()]
    qa, qb, qc = (sp.lambdify(v1, fq.coeff_monomial(v4**k), modules="mpmath") for k in (2, 1, 0))
    out: dict[str, list[complex]] = {"+": [], "-": []}
    for r in pc.nroots(n=30, maxsteps=200):
        z = complex(r)
        with mpmath.workdps(30):
            x = mpmath.mpc(*(mpmath.mpf(str(c)) for c in r.as_real_imag()))
            fr = [mpmath.mpc(c(x)) for c in f_co]
            gr = [mpmath.mpc(c(x)) for c in g_co]
            try:
                v4s = mpmath.polyroots(fr, maxsteps=50, cleanup=True, error=False,
                                       extraprec=10 * (len(fr) - 1))
            except mpmath.libmp.NoConvergence:
                v4s = mpmath.polyroots(fr, maxsteps=50, cleanup=True, error=False,
                                       extraprec=15 * (len(fr) - 1))
            w = min((complex(y) for y in v4s),
                    key=lambda y: abs(complex(mpmath.polyval(gr, mpmath.mpc(y)))))
            av, bv, cv = (complex(c(x)) for c in (qa, qb, qc))
        root = (bv * bv - 4 * av * cv) ** 0.5
        plus = (-bv + root) / (2 * av)
        minus = (-bv - root) / (2 * av)
        out["+" if abs(w - plus) <= abs(w - minus) else "-"].append(z)
    res = {}
    for k, zs in out.items():
        nonreal = [z for z in zs if abs(z.imag) > 1e-12 * (1 + abs(z))]
        closed = all(any(abs(z.conjugate() - y) < 1e-9 * (1 + abs(z)) for y in nonreal)
                     for z in nonreal)
        res[k] = {"roots": len(zs), "real": len(zs) - len(nonreal), "nonreal": len(nonreal),
                  "conjugate_closed": closed}
    return res


def critical_equation(lengths_sets: tuple[tuple[int, int, int, int], ...] = (
        (5, 6, 8, 2), (3, 7, 9, 11), (4, 5, 7, 9))) -> Derived:
    """Eq. (32): dP13/dv1 = 0 along Eq. (5), eliminated to one polynomial in v1.

    With P13 = N/D and F the left side of Eq. (5), dP13/dv1 = 0 on F = 0 reads
    G = (N_v1 D - N D_v1) F_v4 - (N_v4 D - N D_v4) F_v1 = 0. The resultant of G and F with
    respect to v4, stripped of factors without real roots that are not critical points
    ((1 + v1^2)^2), is the critical-point polynomial. It is computed at integer lengths (the
    paper's Table I and two generic sets)."""
    v1, v4 = V[0], V[3]
    n, d = p13_rational()
    f = expand_factors(io_factored()[(1, 4)])
    g = ((sp.diff(n, v1) * d - n * sp.diff(d, v1)) * sp.diff(f, v4)
         - (sp.diff(n, v4) * d - n * sp.diff(d, v4)) * sp.diff(f, v1))
    facts: dict = {"cases": []}
    table_poly = None
    for lengths in lengths_sets:
        sub = dict(zip((a1, a2, a3, a4), lengths, strict=True))
        pc, dropped = _critical(f, g, sub)
        real = sorted(float(r) for r in pc.real_roots())
        even = all(m[0] % 2 == 0 for m in pc.monoms())
        roots = []
        for r in real:
            # v4 on the curve where G = F = 0 (common root of two polynomials in v4)
            fr = sp.Poly(f.subs(sub).subs(v1, r), v4)
            gr = sp.Poly(g.subs(sub).subs(v1, r), v4)
            cands = [complex(z).real for z in fr.nroots(n=30) if abs(complex(z).imag) < 1e-9]
            best = min(cands, key=lambda z: abs(complex(gr.eval(z))))
            p13 = float((n / d).subs(sub).subs({v1: r, v4: best}))
            roots.append({"v1": r, "theta1_deg": float(2 * sp.atan(r) * 180 / sp.pi),
                          "v4": best, "theta4_deg": float(2 * sp.atan(best) * 180 / sp.pi),
                          "P13": p13})
        case = {"a": list(lengths), "degree": pc.degree(), "even_in_v1": even,
                "real_roots": len(real), "roots": roots, "dropped": dropped}
        if even:
            case["u"] = u_root_counts(pc)
        case["branches"] = branch_counts(pc, sp.expand(f.subs(sub)), sp.expand(g.subs(sub)))
        facts["cases"].append(case)
        if table_poly is None:
            table_poly = pc
    degs = sorted({c["degree"] for c in facts["cases"]})
    facts["degree"] = degs[0] if len(degs) == 1 else degs
    # dP13/dv1 along F = 0, printed from the derivative symbols; then the eliminated polynomial
    # broken at top-level terms (issue 14)
    pf, ff = sp.Function("P_{13}")(v1, v4), sp.Function("F")(v1, v4)
    # dP13/dv1 = P_v1 - P_v4 F_v1 / F_v4 along F = 0; its numerator, without nested fractions
    total = L.add(sp.Derivative(pf, v1) * sp.Derivative(ff, v4),
                  -sp.Derivative(pf, v4) * sp.Derivative(ff, v1))
    terms = L.poly_terms(table_poly.as_expr(), (v1,))
    lines = [rf"\frac{{dP_{{13}}}}{{dv_{{1}}}} = 0 \iff {{}} & {L.ptex(total)} = 0, \quad F = 0"]
    cur: list = []
    for t in terms:
        if cur and L.width(L._join(cur + [t])) > L.MAX_WIDTH - 8:
            lines.append(("a = (5, 6, 8, 2){:}\\ " if len(lines) == 1 else "")
                         + "&" + ("" if len(lines) == 1 else r"\quad ")
                         + L._join(cur if len(lines) == 1 else [(1, "")] + cur).lstrip())
            cur = []
        cur.append(t)
    lines.append(("a = (5, 6, 8, 2){:}\\ " if len(lines) == 1 else "") + "&"
                 + ("" if len(lines) == 1 else r"\quad ")
                 + L._join(cur if len(lines) == 1 else [(1, "")] + cur).lstrip() + " = 0")
    body = r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"
    steps = [
        "G = (N_v1 D - N D_v1) F_v4 - (N_v4 D - N D_v4) F_v1 with P13 = N/D (Eq. 31) and F of "
        "Eq. (5); v4 eliminated by the resultant Res_v4(G, F).",
    ] + [f"a = {tuple(c['a'])}: degree {c['degree']} in v1 ("
         + (f"even, i.e. degree {c['degree'] // 2} in v1^2" if c["even_in_v1"] else "not even")
         + "), "
         f"{c['real_roots']} real roots at theta1 = "
         + ", ".join(f"{r['theta1_deg']:.4f}" for r in c["roots"]) + " deg; dropped "
         + ", ".join(c["dropped"]) for c in facts["cases"]]
    return Derived("eq32", 32, "Critical points of P13", sp.Symbol("dP13_dv1"),
                   sp.Integer(0), L.tagged(body, 32), steps, facts)


def centre_equations() -> list[Derived]:
    """Eqs. (21), (22), (24)-(26), (31), (32)."""
    out = [aronhold_kennedy(k) for k in AK_LINES] + p13_equations() + [critical_equation()]
    return sorted(out, key=lambda r: r.number)


__all__ = ["AK_LINES", "aronhold_kennedy", "centre_equations", "critical_equation",
           "p13_equations", "p13_rational", "PRODUCTS"]
