"""The explorer's kinematics as JavaScript, generated from sympy derivations of the loop closure.

``python -m fourbar.content.jskernel`` writes ``docs/assets/explorer/fourbar-kernel.js``; the
site build regenerates the text and fails if the committed copy differs (`check`), and so
does a test. The page loads the file with a plain ``<script>`` (no ``fetch``), so it works from
``file://``.

What is generated, and from what (`derivations`; each is checked symbolically before it is
printed with sympy's `JavascriptCodePrinter`):

* the velocity basis m (`fourbar.kinematics.basis`): the null vector n = r1 x r2 of the
  Jacobian of the loop closure, m = (n1, n2 - n1, n3 - n2, n3), proved equal to the
  cancellation-free sine form (two links times the sine of the opposite joint's angle);
* the joint-angle derivatives of order 2 and 3 (accelerations, jerk): the loop closure
  differentiated n times in t, solved for psi^(n) by Cramer's rule with determinant m1
  (`fourbar.kinematics.derivatives`);
* the position, velocity and acceleration of a point fixed to the coupler (P12 + (u + i v)
  e^{i phi} differentiated in t, checked against the rigid-body transport of
  `fourbar.kinematics.coupler`);
* the instant centres P13 and P24 as meets of lines (homogeneous cross products,
  `fourbar.kinematics.icv_one`), and the direction of a line through two points;
* the half-angle form of a triangle's angle (`fourbar.linkage.interior_angle`) from the
  law of cosines, for the ranges of motion;
* every tolerance and name table, read from the package (nothing retyped).

Hand-written (``fourbar/content/kernel_scaffold.js``): the circle intersection that solves the
position (the same arithmetic as `fourbar.kinematics.pose_one`, driver theta1), the
flags, the JSON shape, the Grashof classification and the root finding of :js:`extrema`.

The JavaScript API (``window.FourbarKernel``; stable, used by the explorer and the exercises)::

    FourbarKernel.version                       // "fourbar-kernel/1"
    FourbarKernel.analyze({a: [a1, a2, a3, a4], theta1: 45, mode: "minus",
                           omega1: 1, alpha1: 0})
        // -> the object of `fourbar analyze A1 A2 A3 A4 --theta1 T --json` (theta1 drives):
        //    linkage, grashof, driver, mode, theta, v, ratios, icv, kennedy,
        //    collineation_axis, omega, alpha, flags; null for infinity and undefined values.
        //    Throws an Error whose .kind is "input" (bad lengths or numbers), "out-of-range"
        //    (the chain cannot close; .range gives theta1's range) or "singular".
    FourbarKernel.grashof([a1, a2, a3, a4])     // "crank-rocker", ..., "change-point"
    FourbarKernel.range([a1, a2, a3, a4])       // null (theta1 turns fully) or [[lo, hi], ...]
                                                //   in degrees, as Linkage.range_of_motion(1)
    FourbarKernel.extrema([a1, a2, a3, a4], omega1)
        // -> the shape of `fourbar extrema --json` (ratio extrema, unit-ratio poses and
        //    extremes of theta4'' per mode, angles in (-180, 180]), found as sign changes
        //    of the generated theta4'' and jerk along each branch, polished by bisection.
    FourbarKernel.analyze({..., coupler: [u, v]})
        // -> adds "coupler": {uv, xy, v, a} as `fourbar analyze ... --coupler U V --json`
        //    (the point at (u, v) in the coupler's frame: origin P12, x axis towards P23;
        //    v and a null at a dead centre or change point)
    FourbarKernel.couplerCurve([a1, a2, a3, a4], [u, v], n)
        // -> {uv, branches: [{mode, points: [[x, y], ...]}, ...]}: the coupler curve over
        //    every mode and range interval, n steps each, split at undetermined poses
    FourbarKernel.FLAG_DOC                      // {flag: sentence}, as fourbar.FLAG_DOC

Angles in degrees at the interface, as in the package.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

from fourbar.content import generated
from fourbar.coupler_curve import MAX_REACH
from fourbar.kinematics import (
    FLAG_DOC,
    FLAT_TOL,
    ICV_NAMES,
    KENNEDY_LINES,
    MAX_RATE,
    MODES,
    PAIRS,
    PARALLEL_TOL,
    REST_TOL,
    SHORT_BASE,
)
from fourbar.linkage import GRASHOF_CLASSES, MIN_RELATIVE_LENGTH, REL_TOL

VERSION = "fourbar-kernel/1"
HERE = Path(__file__).resolve().parent
SCAFFOLD = HERE / "kernel_scaffold.js"
TARGET = Path("docs/assets/explorer/fourbar-kernel.js")
"""Where the generated kernel is committed (relative to the repository root)."""


def _js(expr) -> str:
    """One sympy expression as JavaScript (``Math.sin`` etc.)."""
    from sympy.printing.jscode import JavascriptCodePrinter

    return JavascriptCodePrinter({"strict": False}).doprint(expr)


def _function(name: str, args: list[str], exprs, doc: str) -> str:
    """A JS function returning an array of expressions, common subexpressions shared;
    ``exprs`` may be ``(prelude, exprs)`` with named intermediate values first."""
    import sympy as sp

    prelude, exprs = exprs if isinstance(exprs, tuple) else ([], exprs)
    lines = [f"  // {doc}", f"  function {name}({', '.join(args)}) {{"]
    for pname, pexpr in prelude:
        lines.append(f"    var {pname} = {_js(pexpr)};")
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    for s, e in subs:
        lines.append(f"    var {s} = {_js(e)};")
    lines.append("    return [" + ", ".join(_js(e) for e in reduced) + "];")
    lines.append("  }")
    return "\n".join(lines)


@cache
def derivations() -> dict[str, tuple[list[str], list, str]]:
    """The generated functions: name -> (argument names, sympy expressions, comment).

    Every expression is derived here from the loop closure and checked symbolically; a failed
    check raises (the build stops)."""
    import sympy as sp

    a1, a2, a3, a4 = sp.symbols("a1:5", positive=True)
    t1, t2, t3, t4 = sp.symbols("t1:5", real=True)
    bx, by, cx, cy = sp.symbols("bx by cx cy", real=True)
    out: dict[str, tuple[list[str], list, str]] = {}

    # The loop closure z1 + z2 + z3 = a4 in joint points: z1 = P12 - P14, z2 = P23 - P12,
    # z3 = P34 - P23 (z_k = r_k e^{i psi_k}, psi3 = psi4 + pi). Rows of J: d/dpsi_k of the loop's
    # x and y components are -Im z_k and Re z_k.
    z = [(bx, by), (cx - bx, cy - by), (a4 - cx, -cy)]
    r1 = sp.Matrix([-zk[1] for zk in z])
    r2 = sp.Matrix([zk[0] for zk in z])
    n = r1.cross(r2)
    m_rows = [n[0], n[1] - n[0], n[2] - n[1], n[2]]

    # The sine form: with the loop's edge vectors e1 = P12 - P14, e2 = P23 - P12,
    # e3 = P34 - P23, e4 = P14 - P34, m_i is the cross product of the two edges that meet at
    # the joint opposite joint i, that is two links times the sine of the opposite angle.
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    def edges(e1, e2, e3, e4):
        return [cross(e2, e3), -cross(e3, e4), cross(e4, e1), cross(e1, e2)]

    in_points = edges((bx, by), (cx - bx, cy - by), (a4 - cx, -cy), (-a4, 0))
    for k in range(4):
        if sp.expand(m_rows[k] - in_points[k]) != 0:
            raise RuntimeError(f"velocity basis: m{k + 1} is not a cross product of edges")
    # each edge as its link's length and absolute direction: psi1 = theta1,
    # psi2 = theta1 + theta2, P34 -> P23 at theta4 (so e3 points at theta4 + pi), e4 at pi
    def polar(r, phi):
        return (r * sp.cos(phi), r * sp.sin(phi))

    in_angles = edges(polar(a1, t1), polar(a2, t1 + t2), polar(a3, t4 + sp.pi),
                      polar(a4, sp.pi))
    sines = [a2 * a3 * sp.sin(t3), a3 * a4 * sp.sin(t4), -a1 * a4 * sp.sin(t1),
             a1 * a2 * sp.sin(t2)]
    closure = {t3: t4 - t2 - t1 + sp.pi}  # theta1 + theta2 + theta3 - theta4 = pi
    for k in range(4):
        d = sp.expand(sp.expand_trig(in_angles[k] - sines[k].subs(closure)))
        if sp.simplify(d) != 0:
            raise RuntimeError(f"velocity basis: m{k + 1} is not its sine form")
    out["basis"] = (["a1", "a2", "a3", "a4", "t1", "t2", "t3", "t4"], sines,
                    "velocity basis m (Eq. 21: theta_i'/theta_j' = m_i/m_j), sine form")
    out["nullVector"] = (["a4", "bx", "by", "cx", "cy"], list(n),
                         "n = r1 x r2, the null vector of J: psi' = (theta1'/m1) n")

    # Higher derivatives: the loop closure sum_k |z_k| (cos psi_k(t), sin psi_k(t)) = (a4, 0)
    # differentiated `order` times in t. It is linear in psi^(order), with the rows r1, r2 of J
    # as coefficients; with psi1^(order) given (theta1 drives) Cramer's rule solves it, by the
    # adjugate of [e1; r1; r2], whose determinant is n1 = m1.
    tt = sp.Symbol("t", real=True)
    psi = [sp.Function(f"psi{k}")(tt) for k in (1, 2, 4)]
    size = [sp.Symbol(f"r{k}", positive=True) for k in (1, 2, 3)]
    loop = [sum(size[k] * sp.cos(psi[k]) for k in range(3)),
            sum(size[k] * sp.sin(psi[k]) for k in range(3))]
    names = {1: ["w1", "w2", "w4"], 2: ["q1", "q2", "q4"], 3: ["j1", "j2", "j4"]}
    md, rx, ry = sp.symbols("md Rx Ry", real=True)
    system = sp.Matrix([[1, 0, 0], list(r1), list(r2)])
    if sp.expand(system.det() - n[0]) != 0:
        raise RuntimeError("Cramer's determinant is not m1")
    adj = system.adjugate()
    for order in (2, 3):
        rep = {sp.Derivative(psi[k], (tt, o)): sp.Symbol(names[o][k], real=True)
               for o in range(order, 0, -1) for k in range(3)}
        rows = []
        for comp in loop:
            e = sp.diff(comp, tt, order)
            for o in range(order, 0, -1):  # highest first: psi'' is also d/dt of psi'
                e = e.subs({d: s for d, s in rep.items() if d.derivative_count == o})
            for k in range(3):  # |z_k| cos psi_k, |z_k| sin psi_k: the edge in points
                e = e.subs({size[k] * sp.cos(psi[k]): z[k][0], size[k] * sp.sin(psi[k]): z[k][1]})
            if e.has(*size) or e.has(*psi):
                raise RuntimeError(f"order {order}: the loop's terms are not all edges")
            rows.append(e)
        top = [sp.Symbol(s, real=True) for s in names[order]]
        for comp, row in zip(rows, (r1, r2), strict=True):
            coef = [sp.expand(sp.diff(comp, s)) for s in top]
            if any(sp.expand(c - r) != 0 for c, r in zip(coef, row, strict=True)):
                raise RuntimeError(f"order {order}: psi^(n) is not multiplied by J")
        # the rest: the lower orders' terms, moved to the right-hand side
        rest = [comp.subs({s: 0 for s in top}) for comp in rows]
        rhs = [top[0], -rx, -ry]
        outs = [sum(adj[k, c] * rhs[c] for c in range(3)) / md for k in range(3)]
        lower = [s for o in range(1, order) for s in names[o]]
        out[f"psi{order}"] = (
            ["a4", "bx", "by", "cx", "cy", "md", *lower, names[order][0]],
            ([("Rx", rest[0]), ("Ry", rest[1])], outs),
            f"psi^(n) = (psi1, psi2, psi4), n = {order}: the loop closure differentiated n times")

    # Instant centres: P13 = (P12 x P23) x (P14 x P34), P24 = (P14 x P12) x (P34 x P23)
    h = {"P12": sp.Matrix([bx, by, 1]), "P23": sp.Matrix([cx, cy, 1]),
         "P14": sp.Matrix([0, 0, 1]), "P34": sp.Matrix([a4, 0, 1])}
    l13, g13 = h["P12"].cross(h["P23"]), h["P14"].cross(h["P34"])
    l24, g24 = h["P14"].cross(h["P12"]), h["P34"].cross(h["P23"])
    p13, p24 = l13.cross(g13), l24.cross(g24)
    out["centres"] = (["a4", "bx", "by", "cx", "cy"],
                      [*l13, *g13, *p13, *l24, *g24, *p24],
                      "lines P12P23, P14P34, their meet P13; lines P14P12, P34P23, meet P24")
    px, py, pw, qx, qy, qw = sp.symbols("px py pw qx qy qw", real=True)
    ln = sp.Matrix([px, py, pw]).cross(sp.Matrix([qx, qy, qw]))
    out["lineDirection"] = (["px", "py", "pw", "qx", "qy", "qw"], [ln[1], -ln[0]],
                            "direction (l1, -l0) of the line l = p x q through two points")

    # A point fixed to the coupler at (u, v) in its frame (origin P12, x axis towards P23):
    # P(t) = a1 e^{i theta1(t)} + (u + i v) e^{i phi(t)}, phi the coupler's absolute angle
    # (psi2), differentiated in t by sympy; then a1 (cos, sin) theta1 = P12 and
    # (cos, sin) phi = (P23 - P12) / a2 put it in the joint points the kernel has.
    uu, vv, w1, wc, al1, alc = sp.symbols("u v w1 wc al1 alc", real=True)
    th = sp.Function("theta1")(tt)
    ph = sp.Function("phi")(tt)
    pos = [a1 * sp.cos(th) + uu * sp.cos(ph) - vv * sp.sin(ph),
           a1 * sp.sin(th) + uu * sp.sin(ph) + vv * sp.cos(ph)]
    rates = {sp.Derivative(th, (tt, 2)): al1, sp.Derivative(ph, (tt, 2)): alc}
    rates1 = {sp.Derivative(th, tt): w1, sp.Derivative(ph, tt): wc}
    joints = {sp.cos(th): bx / a1, sp.sin(th): by / a1, sp.cos(ph): (cx - bx) / a2,
              sp.sin(ph): (cy - by) / a2}
    point = []
    for order in (0, 1, 2):
        for comp in pos:
            e = sp.diff(comp, tt, order).subs(rates).subs(rates1).subs(joints)
            if e.has(tt) or e.has(th) or e.has(ph):
                raise RuntimeError(f"coupler point: order {order} is not in joint points")
            point.append(e)
    # the check: rigid-body transport along the coupler (fourbar.kinematics.coupler), with
    # r = P - P12: v = w1 k x P12 + wc k x r, a = al1 k x P12 - w1^2 P12 + alc k x r - wc^2 r
    rx, ry = point[0] - bx, point[1] - by
    want = [point[0], point[1], -w1 * by - wc * ry, w1 * bx + wc * rx,
            -al1 * by - w1**2 * bx - alc * ry - wc**2 * rx,
            al1 * bx - w1**2 * by + alc * rx - wc**2 * ry]
    if any(sp.simplify(g - w) != 0 for g, w in zip(point, want, strict=True)):
        raise RuntimeError("coupler point: not rigid-body transport along the coupler")
    out["couplerPoint"] = (["a2", "bx", "by", "cx", "cy", "u", "v", "w1", "wc", "al1", "alc"],
                           point, "coupler point (u, v): position, velocity, acceleration "
                           "(d/dt of P12 + (u + i v) e^{i phi}, phi = psi2)")

    # A triangle's angle between sides p, q opposite d: tan^2(t/2) = u / v (law of cosines)
    dd, pp, qq = sp.symbols("d p q", positive=True)
    u = (dd - (pp - qq)) * (dd + (pp - qq))
    v = ((pp + qq) - dd) * ((pp + qq) + dd)
    c = (pp**2 + qq**2 - dd**2) / (2 * pp * qq)
    if sp.simplify(u / v - (1 - c) / (1 + c)) != 0:
        raise RuntimeError("interior angle: not the law of cosines")
    out["halfAngleParts"] = (["d", "p", "q"], [u, v],
                             "tan^2(t/2) = u/v for the angle t between p and q (law of cosines)")
    return out


def _constants() -> str:
    table = {
        "VERSION": VERSION, "REL_TOL": REL_TOL, "FLAT_TOL": FLAT_TOL, "REST_TOL": REST_TOL,
        "SHORT_BASE": SHORT_BASE, "PARALLEL_TOL": PARALLEL_TOL,
        "MIN_RELATIVE_LENGTH": MIN_RELATIVE_LENGTH, "MAX_RATE": MAX_RATE,
        "MODES": list(MODES), "PAIRS": [list(p) for p in PAIRS], "ICV_NAMES": list(ICV_NAMES),
        "KENNEDY_LINES": {k: [list(v[0]), list(v[1])] for k, v in KENNEDY_LINES.items()},
        "GRASHOF_CLASSES": list(GRASHOF_CLASSES), "FLAG_DOC": FLAG_DOC,
        "MAX_REACH": MAX_REACH,
    }
    return "  var K = " + json.dumps(table, separators=(", ", ": ")) + ";"


def generate() -> str:
    """The whole kernel as JavaScript text (deterministic)."""
    parts = [
        "/* fourbar-kernel.js: GENERATED by `python -m fourbar.content.jskernel` from the sympy",
        "   derivations in fourbar/content/jskernel.py and the scaffold kernel_scaffold.js.",
        "   Do not edit: the site build fails when this file is stale. */",
        "(function (root) {",
        '  "use strict";',
        _constants(),
    ]
    for name, (args, exprs, doc) in derivations().items():
        parts.append(_function(name, args, exprs, doc))
    parts.append(SCAFFOLD.read_text(encoding="utf-8").rstrip())
    parts.append('})(typeof window !== "undefined" ? window : globalThis);')
    return "\n".join(parts) + "\n"


def check(root: Path, text: str | None = None) -> str | None:
    """None if ``root / TARGET`` is the generated text (``text``, if the caller has it), else
    a one-line reason."""
    return generated.check(root, TARGET, generate() if text is None else text,
                           "python -m fourbar.content.jskernel",
                           " (the package's derivations or the scaffold changed)")


def write(root: Path) -> Path:
    """Write the generated kernel under ``root`` (unchanged bytes are not rewritten)."""
    return generated.write(root, TARGET, generate())


def main(argv: list[str] | None = None) -> int:
    """``python -m fourbar.content.jskernel [--check] [ROOT]``: write (or check) the kernel."""
    return generated.main(argv, check, write)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
