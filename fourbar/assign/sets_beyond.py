"""Problem sets of the chapters beyond the paper (issue 20): Lecture 7's transmission angle and
mechanical advantage, Lecture 8's coupler point and Lecture 9's jerk. Registered in
`fourbar.assign.sets.SETS` by one line there, so ``fourbar assignment --set
transmission`` (``coupler-point``, ``jerk``) draws variants of them like any other set.

Text is plain Unicode with a dot for a time derivative (θ̇₁), as on the notation page."""

from __future__ import annotations

import math

from fourbar.assign.kernel import pose_extras
from fourbar.assign.sets import ProblemSet, Question, _accel_moderate, _moderate, _position_steps
from fourbar.assign.work import Work, fmt, fmt_len


def transmission_angle(w: Work) -> float:
    """mu = |theta3 - 180| in degrees, [0, 180]: the angle at P23 between the coupler and the
    output link (Lecture 7)."""
    return abs(w.state.theta[3] % 360.0 - 180.0)


def mechanical_advantage(w: Work) -> float:
    """MA = thetadot1 / thetadot4 (signed; lossless output torque over input torque)."""
    return 1.0 / w.state.ratios[4, 1]


def _transmission_steps(w: Work) -> list[str]:
    a1, a2, a3, a4 = w.linkage.a
    st = w.state
    bx, by = w.points["P12"]
    d2 = (bx - a4) ** 2 + by * by
    cos_mu = (a2 * a2 + a3 * a3 - d2) / (2 * a2 * a3)
    x13 = st.icv["P13"][0] if st.icv["P13"] is not None else math.inf
    t2, t3 = (math.radians(st.theta[i]) for i in (2, 3))
    where = (f"P₁₃ = ({fmt(x13)}, 0) on the ground line, so MA = (x₁₃ − a₄)/x₁₃ = "
             f"{fmt((x13 - a4) / x13)}" if math.isfinite(x13)
             else "P₁₃ is at infinity (coupler parallel to the ground), so MA = 1")
    return _position_steps(w) + [
        f"The diagonal P₁₂P₃₄: d² = a₁² + a₄² − 2a₁a₄ cos θ₁ = {fmt(d2)}.",
        f"Law of cosines in the triangle P₁₂P₂₃P₃₄: cos μ = (a₂² + a₃² − d²)/(2a₂a₃) = "
        f"{fmt(cos_mu)}, so μ = {fmt(transmission_angle(w))}° (the same as |θ₃ − 180°|; "
        "it does not depend on the assembly mode).",
        f"Mechanical advantage from the velocity ratio: MA = θ̇₁/θ̇₄ = a₃ sin θ₃ / (a₁ sin θ₂) = "
        f"{fmt_len(a3)} × {fmt(math.sin(t3))} / ({fmt_len(a1)} × {fmt(math.sin(t2))}) = "
        f"{fmt(mechanical_advantage(w))}.",
        f"Check with the instant centres: {where}.",
    ]


def _transmission_clear(w: Work) -> bool:
    mu = transmission_angle(w)
    return _moderate(w) and 15.0 <= mu <= 165.0 and abs(w.state.ratios[4, 1]) >= 0.125


TRANSMISSION = ProblemSet(
    name="transmission",
    title="Transmission angle and mechanical advantage",
    lecture="lectures/07-transmission.md",
    intro="At the given pose of the linkage (the input link a₁ at θ₁ = {theta1}°):",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 1.0,
             "alpha1": 0.0},
    questions=(
        Question("mu", "The transmission angle μ at P₂₃ between the coupler and the output "
                 "link a₃, in [0°, 180°].", transmission_angle, "°", tol_abs=0.05),
        Question("ma", "The mechanical advantage MA = θ̇₁/θ̇₄ (signed): the output torque per "
                 "unit input torque, losses neglected.", mechanical_advantage,
                 tol_abs=0.002, tol_rel=0.002),
    ),
    steps=_transmission_steps,
    accept=_transmission_clear,
)

def _rates(w: Work) -> tuple[float, float]:
    """The input's rate and acceleration of a variant, read from its givens (the sheets'
    figure evaluates answers on a drawn pose that carries the givens but no Work fields)."""
    return float(w.params.get("omega1", 1.0)), float(w.params.get("alpha1", 0.0))


# -- a coupler point (lecture 8) ---------------------------------------------------------------


def _apex(w: Work):
    """The coupler point of the set: the apex of the right isosceles triangle erected on the
    coupler to its left, (u, v) = (a2/2, a2/2) in the coupler's frame."""
    a2 = w.linkage.a[1]
    return pose_extras(w.linkage, w.theta1, 1, w.mode, *_rates(w),
                       coupler=(a2 / 2, a2 / 2)).coupler


def _coupler_steps(w: Work) -> list[str]:
    st, cp = w.state, _apex(w)
    a1, a2 = w.linkage.a[0], w.linkage.a[1]
    bx, by = w.points["P12"]
    phi = st.theta[1] + st.theta[2]
    wc = st.omega[1] + st.omega[2]
    return _position_steps(w) + [
        f"The coupler's absolute angle φ₂ = θ₁ + θ₂ = {fmt(phi % 360.0)}°; the point is "
        f"P = P₁₂ + (u + iv) e^{{iφ₂}} with u = v = a₂/2 = {fmt_len(a2 / 2)}: "
        f"P = ({fmt(cp.xy[0])}, {fmt(cp.xy[1])}).",
        f"Rates (Lecture 3): θ̇₂ = {fmt(st.omega[2])} rad/s, so the coupler turns at "
        f"φ̇₂ = θ̇₁ + θ̇₂ = {fmt(wc)} rad/s.",
        f"Rigid-body transport: Ṗ = iθ̇₁ a₁e^{{iθ₁}} + iφ̇₂ (P − P₁₂) = "
        f"({fmt(cp.v[0])}, {fmt(cp.v[1])}) (with P₁₂ = ({fmt(bx)}, {fmt(by)}), "
        f"a₁ = {fmt_len(a1)}), so the speed is |Ṗ| = {fmt(math.hypot(*cp.v))}.",
        "Check: Ṗ is perpendicular to the line from the coupler's instant centre P₂₄ to P, "
        "and |Ṗ| = |φ̇₂| |P − P₂₄|.",
    ]


def _coupler_clear(w: Work) -> bool:
    return _moderate(w) and math.hypot(*_apex(w).v) <= 30.0 * abs(_rates(w)[0]) * w.linkage.scale


COUPLER_POINT = ProblemSet(
    name="coupler-point",
    title="A coupler point",
    lecture="lectures/08-coupler-curves.md",
    intro="The point P is fixed to the coupler at the apex of the right isosceles triangle "
    "erected on it to its left: (u, v) = (a₂/2, a₂/2) in the coupler's frame (origin P₁₂, "
    "x axis towards P₂₃). The input link turns at θ̇₁ = {omega1} rad/s.",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 10.0,
             "alpha1": 0.0},
    given=("links", "theta1", "mode", "omega1"),
    questions=(
        Question("x", "The x-coordinate of P (P₁₄ at the origin, P₃₄ at (a₄, 0)).",
                 lambda w: _apex(w).xy[0], tol_abs=0.01, tol_rel=0.002),
        Question("y", "The y-coordinate of P.", lambda w: _apex(w).xy[1], tol_abs=0.01,
                 tol_rel=0.002),
        Question("speed", "The speed |Ṗ| of P (length units per second).",
                 lambda w: math.hypot(*_apex(w).v), tol_abs=0.02, tol_rel=0.003),
    ),
    steps=_coupler_steps,
    accept=_coupler_clear,
)


# -- jerk (lecture 9) ---------------------------------------------------------------------------


def _jerk(i: int):
    def answer(w: Work) -> float:
        return pose_extras(w.linkage, w.theta1, 1, w.mode, *_rates(w), 0.0).jerk[i]

    return answer


def _jerk_steps(w: Work) -> list[str]:
    st = w.state
    ex = pose_extras(w.linkage, w.theta1, 1, w.mode, *_rates(w), 0.0)
    return _position_steps(w) + [
        f"Rates and accelerations (Lectures 3 and 6): θ̇₂ = {fmt(st.omega[2])}, "
        f"θ̇₄ = {fmt(st.omega[4])} rad/s; θ̈₂ = {fmt(st.alpha[2])}, θ̈₄ = {fmt(st.alpha[4])} "
        "rad/s².",
        "Differentiate the loop a₁e^{iψ₁} + a₂e^{iψ₂} − a₃e^{iψ₄} = a₄ three times "
        "(ψ₁ = θ₁, ψ₂ = θ₁ + θ₂, ψ₄ = θ₄): the unknown third derivatives ψ₂⃛, ψ₄⃛ enter "
        "linearly with the same 2 × 2 matrix as the rates, and the right-hand side holds "
        "the products of lower derivatives (i³ψ̇³ + 3i²ψ̇ψ̈ + iψ⃛ for each link, with "
        "θ⃛₁ = 0).",
        f"Solving: θ⃛₄ = {fmt(ex.jerk[4])} rad/s³ and θ⃛₂ = {fmt(ex.jerk[2])} rad/s³ "
        f"(θ⃛₃ = θ⃛₄ − θ⃛₁ − θ⃛₂ = {fmt(ex.jerk[3])} rad/s³).",
    ]


def _jerk_moderate(w: Work) -> bool:
    om, al = _rates(w)
    lim = 60.0 * (abs(om) ** 3 + abs(om * al))
    return _accel_moderate(w) and all(abs(_jerk(i)(w)) <= lim for i in (2, 3, 4))


JERK = ProblemSet(
    name="jerk",
    title="Jerk",
    lecture="lectures/09-jerk.md",
    intro="At this instant the input link a₁ turns at θ̇₁ = {omega1} rad/s with angular "
    "acceleration θ̈₁ = {alpha1} rad/s² and no jerk (θ⃛₁ = 0).",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 10.0,
             "alpha1": 0.0},
    given=("links", "theta1", "mode", "omega1", "alpha1"),
    questions=(
        Question("jerk4", "The output jerk θ⃛₄.", _jerk(4), "rad/s³", tol_abs=0.5,
                 tol_rel=0.003),
        Question("jerk2", "The jerk θ⃛₂ of the coupler joint P₁₂ (relative to a₁).", _jerk(2),
                 "rad/s³", tol_abs=0.5, tol_rel=0.003),
    ),
    steps=_jerk_steps,
    accept=_jerk_moderate,
)

BEYOND_SETS: dict[str, ProblemSet] = {s.name: s for s in (TRANSMISSION, COUPLER_POINT, JERK)}
"""The sets of this module, by name (merged into `fourbar.assign.sets.SETS`)."""
