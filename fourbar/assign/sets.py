"""The problem sets, defined once as data: one per lecture of the velocity, instant-centre,
extreme-ratio and acceleration chapters.

Each [`ProblemSet`][fourbar.assign.sets.ProblemSet] has the book's default variant (the lecture's
worked exercise), the Grashof classes it can be drawn for, and its questions: a name (the key in
``answers.json`` and the column of a submission), a prompt template filled with the variant's
givens, the function that computes the answer with [`fourbar`][fourbar], the unit and the tolerance.
``steps`` writes the worked solution of any variant. The lectures render their exercise from the
same definition with [`exercise`][fourbar.assign.sets.exercise]; ``fourbar assignment`` draws a
variant per student from it.

Text is plain Unicode in the book's notation (θ₁, θ̇₄ for a rate, θ̈₄ for an acceleration, φ₂
for the absolute coupler angle; the notation page) so a prompt reads the same in Markdown, HTML
and Moodle. Angles asked for are pose angles in [0°, 360°) and driver angles of extremes in
(−180°, 180°], as the notation page states; any angle equal modulo 360° is accepted.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from fourbar.assign.work import Work, fmt, fmt_len
from fourbar.errors import FourbarError

FULL_TURN_INPUT = ("crank-rocker", "drag-link")
DRAWABLE = ("crank-rocker", "drag-link", "rocker-crank", "double-rocker", "triple-rocker")


@dataclass(frozen=True)
class Question:
    """One numerical question.

    The answer is accepted when ``|submitted - answer| <= max(tol_abs, tol_rel * |answer|)``,
    modulo 360 for an angle (``angle=True``).
    """

    name: str
    prompt: str
    answer: Callable[[Work], float]
    unit: str = ""
    tol_abs: float = 0.0
    tol_rel: float = 0.0
    angle: bool = False

    def tolerance(self, value: float) -> float:
        """The absolute tolerance for the answer ``value``."""
        return max(self.tol_abs, self.tol_rel * abs(value))

    def rule(self) -> str:
        """The tolerance rule as told to a student (never the absolute value, which would
        reveal the size of the answer)."""
        parts = []
        if self.tol_rel:
            parts.append(f"{self.tol_rel * 100:g} %")
        if self.tol_abs:
            unit = "" if not self.unit else self.unit if self.unit == "°" else " " + self.unit
            parts.append(f"{self.tol_abs:g}{unit}")
        return "within " + " or ".join(parts) + (" (modulo 360°)" if self.angle else "")


@dataclass(frozen=True)
class ProblemSet:
    name: str
    title: str
    lecture: str
    intro: str
    default: dict
    questions: tuple[Question, ...]
    steps: Callable[[Work], list[str]]
    kinds: tuple[str, ...] = DRAWABLE
    given: tuple[str, ...] = ("links", "theta1", "mode")
    accept: Callable[[Work], bool] = field(default=lambda w: True)
    unique_on: str = "pose"
    """Which givens make two variants the same problem (mirror images count as the same)."""

    def question(self, name: str) -> Question:
        for q in self.questions:
            if q.name == name:
                return q
        raise FourbarError(f"set {self.name!r} has no question {name!r}")


def givens(params: dict) -> dict[str, str]:
    """The strings a prompt template may use: {a1}..{a4}, {theta1}, {mode}, {omega1}, {alpha1}."""
    a = params["links"]
    return {
        "a1": fmt_len(a[0]), "a2": fmt_len(a[1]), "a3": fmt_len(a[2]), "a4": fmt_len(a[3]),
        "theta1": fmt_len(params["theta1"]), "mode": params["mode"],
        "omega1": fmt_len(params.get("omega1", 1.0)), "alpha1": fmt_len(params.get("alpha1", 0.0)),
    }


# -- shared worked steps ------------------------------------------------------------------------


def _position_steps(w: Work) -> list[str]:
    th = w.state.theta
    k = w.linkage.k
    return [
        f"Freudenstein's constants: k₁ = {fmt(k['k1'])}, k₂ = a₄/a₁ = {fmt(k['k2'])}, "
        f"k₃ = a₄/a₃ = {fmt(k['k3'])}; the equation k₁ + k₂ cos θ₄ − k₃ cos θ₁ = cos(θ₄ − θ₁) "
        f"has two roots θ₄ at θ₁ = {fmt_len(w.theta1)}°; assembly mode {w.mode} "
        f"(sign of sin θ₃ {'negative' if w.mode == 'minus' else 'positive'}) picks "
        f"θ₄ = {fmt(th[4])}°.",
        f"Closing the loop: P₁₂ = a₁(cos θ₁, sin θ₁) = ({fmt(w.points['P12'][0])}, "
        f"{fmt(w.points['P12'][1])}), P₂₃ = (a₄, 0) + a₃(cos θ₄, sin θ₄) = "
        f"({fmt(w.points['P23'][0])}, {fmt(w.points['P23'][1])}), so θ₂ = {fmt(th[2])}° and "
        f"θ₃ = {fmt(th[3])}° (check: θ₁ + θ₂ + θ₃ = θ₄ + 180° mod 360°).",
    ]


def _basis_steps(w: Work) -> list[str]:
    # the lecture's names m1, n2, m4 (Lecture 3, the notation page)
    m1, n2, m4 = w.m
    return [
        f"Velocity basis from the loop closure: m₁ = a₂a₃ sin θ₃ = {fmt(m1)}, "
        f"n₂ = a₁a₃ sin(θ₄ − θ₁) = {fmt(n2)}, m₄ = a₁a₂ sin θ₂ = {fmt(m4)}; the joint rates "
        f"(θ̇₁, θ̇₂, θ̇₃, θ̇₄) are proportional to (m₁, n₂ − m₁, m₄ − n₂, m₄).",
    ]


# -- velocity (lecture 3) -----------------------------------------------------------------------


def _r(i: int) -> Callable[[Work], float]:
    return lambda w: w.state.ratios[(i, 1)]


def _velocity_steps(w: Work) -> list[str]:
    st = w.state
    return _position_steps(w) + _basis_steps(w) + [
        f"θ̇₄/θ̇₁ = m₄/m₁ = a₁ sin θ₂ / (a₃ sin θ₃) = {fmt(st.ratios[4, 1])}.",
        f"θ̇₃/θ̇₁ = (m₄ − n₂)/m₁ = {fmt(st.ratios[3, 1])}.",
        f"θ̇₂/θ̇₁ = (n₂ − m₁)/m₁ = {fmt(st.ratios[2, 1])}.",
        f"θ̇₄ = (θ̇₄/θ̇₁) θ̇₁ = {fmt(st.ratios[4, 1])} × {fmt_len(w.omega1)} = "
        f"{fmt(st.omega[4])} rad/s.",
    ]


def _moderate(w: Work, limit: float = 8.0) -> bool:
    r = w.state.ratios
    return all(abs(r[i, 1]) <= limit for i in (2, 3, 4))


VELOCITY = ProblemSet(
    name="velocity",
    title="Velocity ratios",
    lecture="lectures/03-velocity.md",
    intro="The input link a₁ turns at the constant rate θ̇₁ = {omega1} rad/s.",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 10.0,
             "alpha1": 0.0},
    given=("links", "theta1", "mode", "omega1"),
    questions=(
        Question("theta4", "The output angle θ₄ of a₃ at P₃₄, in [0°, 360°).",
                 lambda w: w.state.theta[4], "°", tol_abs=0.05, angle=True),
        Question("ratio41", "The velocity ratio θ̇₄/θ̇₁ (signed).", _r(4),
                 tol_abs=0.002, tol_rel=0.002),
        Question("ratio31", "The velocity ratio θ̇₃/θ̇₁ of the output joint P₂₃ (signed).",
                 _r(3), tol_abs=0.002, tol_rel=0.002),
        Question("ratio21", "The velocity ratio θ̇₂/θ̇₁ of the coupler joint P₁₂ (signed).",
                 _r(2), tol_abs=0.002, tol_rel=0.002),
        Question("omega4", "The output rate θ̇₄ when θ̇₁ = {omega1} rad/s.",
                 lambda w: w.state.omega[4], "rad/s", tol_abs=0.01, tol_rel=0.002),
    ),
    steps=_velocity_steps,
    accept=_moderate,
)


# -- instant centres (lecture 4) ----------------------------------------------------------------


def _icv(name: str, k: int) -> Callable[[Work], float]:
    return lambda w: w.state.icv[name][k]


def _centre_steps(w: Work) -> list[str]:
    st, a4 = w.state, w.linkage.a[3]
    x13, y13 = st.icv["P13"]
    x24, y24 = st.icv["P24"]
    return _position_steps(w) + [
        "The primary centres are the joints: P₁₄ = (0, 0), P₁₂ = "
        f"({fmt(w.points['P12'][0])}, {fmt(w.points['P12'][1])}), P₂₃ = "
        f"({fmt(w.points['P23'][0])}, {fmt(w.points['P23'][1])}), P₃₄ = ({fmt_len(a4)}, 0).",
        "Aronhold-Kennedy: P₁₃ lies on the line P₁₄P₃₄ (the ground line) and on the line "
        f"P₁₂P₂₃ (the coupler): P₁₃ = ({fmt(x13)}, {fmt(y13)}).",
        "P₂₄ lies on the line P₁₄P₁₂ (link a₁) and on the line P₃₄P₂₃ (link a₃): "
        f"P₂₄ = ({fmt(x24)}, {fmt(y24)}).",
        "P₁₃ moves with a₁ and with a₃: θ̇₁ · x₁₃ = θ̇₄ · (x₁₃ − a₄), so θ̇₄/θ̇₁ = "
        f"x₁₃/(x₁₃ − a₄) = {fmt(x13)}/({fmt(x13)} − {fmt_len(a4)}) = {fmt(st.ratios[4, 1])} "
        "(Freudenstein's theorem, Eq. 21).",
    ]


def _centres_near(w: Work) -> bool:
    st, s = w.state, w.linkage.scale
    return _moderate(w) and all(
        st.icv[n] is not None and math.hypot(*st.icv[n]) <= 2.0 * s for n in ("P13", "P24"))


CENTRES = ProblemSet(
    name="instant-centres",
    title="Instant centres",
    lecture="lectures/04-instant-centres.md",
    intro="Locate the secondary instant centres with the Aronhold-Kennedy theorem "
    "(P₁₄ at the origin, P₃₄ at (a₄, 0)).",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 1.0,
             "alpha1": 0.0},
    questions=(
        Question("P13_x", "The x-coordinate of the instant centre P₁₃ (of a₁ relative to a₃).",
                 _icv("P13", 0), tol_abs=0.01, tol_rel=0.002),
        Question("P24_x", "The x-coordinate of the instant centre P₂₄ (of the coupler relative "
                 "to the ground).", _icv("P24", 0), tol_abs=0.01, tol_rel=0.002),
        Question("P24_y", "The y-coordinate of P₂₄.", _icv("P24", 1), tol_abs=0.01,
                 tol_rel=0.002),
        Question("ratio41", "The velocity ratio θ̇₄/θ̇₁ from the positions of P₁₃, P₁₄ and P₃₄.",
                 _r(4), tol_abs=0.002, tol_rel=0.002),
    ),
    steps=_centre_steps,
    accept=_centres_near,
)


# -- extreme ratios (lecture 5) -----------------------------------------------------------------


def half_turn(deg: float) -> float:
    """A driver angle in (-180, 180] degrees, the range of the text, Table III and
    ``fourbar extrema`` (the notation page)."""
    r = math.remainder(deg, 360.0)
    return 180.0 if r == -180.0 else r + 0.0


def _ext(which: str, key: str) -> Callable[[Work], float]:
    if key == "theta1":
        return lambda w: half_turn(w.extreme(which)["theta1"])
    return lambda w: w.extreme(which)[key]


def _extreme_steps(w: Work) -> list[str]:
    ordered = sorted(w.ratio_extrema, key=lambda e: half_turn(e["theta1"]))
    rows = "; ".join(f"θ₁ = {fmt(half_turn(e['theta1']))}°: θ̇₄/θ̇₁ = {fmt(e['ratio'])}, "
                     f"x₁₃ = {fmt(e['P13'])}" for e in ordered)
    hi, lo = w.extreme("max"), w.extreme("min")
    return [
        "θ̇₄/θ̇₁ = x₁₃/(x₁₃ − a₄) with P₁₃ = (x₁₃, 0) on the ground line, so the ratio is "
        "extreme exactly where x₁₃ is: dx₁₃/dθ₁ = 0 along the motion (Eq. 32; there the "
        "collineation axis P₁₃P₂₄ is perpendicular to the coupler).",
        "Eliminating θ₄ with the IO equation (Eq. 5) leaves a polynomial in v₁ = tan(θ₁/2); its "
        f"real roots on the {w.mode} branch are: {rows}.",
        f"Largest: θ̇₄/θ̇₁ = {fmt(hi['ratio'])} at θ₁ = {fmt(half_turn(hi['theta1']))}°; "
        f"smallest: {fmt(lo['ratio'])} at θ₁ = {fmt(half_turn(lo['theta1']))}°.",
    ]


def _extremes_clear(w: Work) -> bool:
    ex = w.ratio_extrema
    if len(ex) < 2 or not all(math.isfinite(e["ratio"]) for e in ex):
        return False
    hi, lo = w.extreme("max"), w.extreme("min")
    if hi["ratio"] - lo["ratio"] < 0.2 or max(abs(hi["ratio"]), abs(lo["ratio"])) > 8.0:
        return False
    # the global extreme must be clearly the largest/smallest (its theta1 is then unambiguous)
    others = [e["ratio"] for e in ex if e is not hi]
    others_lo = [e["ratio"] for e in ex if e is not lo]
    return all(hi["ratio"] - r > 0.05 for r in others) and all(
        r - lo["ratio"] > 0.05 for r in others_lo)


EXTREMES = ProblemSet(
    name="extreme-ratios",
    title="Extreme velocity ratios",
    lecture="lectures/05-extreme-ratios.md",
    intro="The input link a₁ makes full turns. Over a full turn, in the given assembly mode:",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 1.0,
             "alpha1": 0.0},
    kinds=FULL_TURN_INPUT,
    given=("links", "mode"),
    questions=(
        Question("ratio_max", "The largest value of θ̇₄/θ̇₁ over a full turn of a₁.",
                 _ext("max", "ratio"), tol_abs=0.002, tol_rel=0.002),
        Question("theta1_max", "The input angle θ₁ at which it occurs, in (−180°, 180°].",
                 _ext("max", "theta1"), "°", tol_abs=0.5, angle=True),
        Question("ratio_min", "The smallest value of θ̇₄/θ̇₁ over a full turn of a₁.",
                 _ext("min", "ratio"), tol_abs=0.002, tol_rel=0.002),
        Question("theta1_min", "The input angle θ₁ at which it occurs, in (−180°, 180°].",
                 _ext("min", "theta1"), "°", tol_abs=0.5, angle=True),
    ),
    steps=_extreme_steps,
    accept=_extremes_clear,
    unique_on="links",
)


# -- acceleration (lecture 6) -------------------------------------------------------------------


def _acceleration_steps(w: Work) -> list[str]:
    st = w.state
    a1, a2, a3, _ = w.linkage.a
    t1 = math.radians(st.theta[1])
    p2 = t1 + math.radians(st.theta[2])
    t4 = math.radians(st.theta[4])
    w1, w2, w4 = st.omega[1], st.omega[1] + st.omega[2], st.omega[4]
    # right-hand side of the twice-differentiated loop a1 e^{i t1} + a2 e^{i p2} - a3 e^{i t4}
    rx = a1 * (w.alpha1 * math.sin(t1) + w1 * w1 * math.cos(t1)) + a2 * w2 * w2 * math.cos(p2) \
        - a3 * w4 * w4 * math.cos(t4)
    ry = -a1 * (w.alpha1 * math.cos(t1) - w1 * w1 * math.sin(t1)) + a2 * w2 * w2 * math.sin(p2) \
        - a3 * w4 * w4 * math.sin(t4)
    return _position_steps(w) + _basis_steps(w) + [
        f"Rates: θ̇₂ = {fmt(st.omega[2])}, θ̇₃ = {fmt(st.omega[3])}, θ̇₄ = {fmt(st.omega[4])} "
        "rad/s; the absolute angular velocities of a₁, the coupler and a₃ (Lecture 4): "
        f"ω₁ = θ̇₁ = {fmt(w1)}, ω₂ = φ̇₂ = θ̇₁ + θ̇₂ = {fmt(w2)}, ω₃ = θ̇₄ = {fmt(w4)} rad/s, "
        "with φ₂ = θ₁ + θ₂ the absolute coupler angle.",
        "Differentiating the loop a₁e^{iθ₁} + a₂e^{iφ₂} − a₃e^{iθ₄} = a₄ twice gives two "
        "linear equations for φ̈₂ and θ̈₄: −a₂ sin φ₂ · φ̈₂ + a₃ sin θ₄ · θ̈₄ = "
        f"{fmt(rx)}, a₂ cos φ₂ · φ̈₂ − a₃ cos θ₄ · θ̈₄ = {fmt(ry)} "
        f"(θ̈₁ = {fmt_len(w.alpha1)} rad/s²).",
        f"Solving: θ̈₄ = {fmt(st.alpha[4])} rad/s², φ̈₂ = {fmt(w.alpha1 + st.alpha[2])} "
        f"rad/s², so θ̈₂ = φ̈₂ − θ̈₁ = {fmt(st.alpha[2])} rad/s² and "
        f"θ̈₃ = θ̈₄ − φ̈₂ = {fmt(st.alpha[3])} rad/s².",
    ]


def _accel_moderate(w: Work) -> bool:
    lim = 30.0 * (w.omega1 * w.omega1 + abs(w.alpha1))
    return _moderate(w) and all(abs(w.state.alpha[i]) <= lim for i in (2, 3, 4))


ACCELERATION = ProblemSet(
    name="acceleration",
    title="Angular accelerations",
    lecture="lectures/06-acceleration.md",
    intro="At this instant the input link a₁ turns at θ̇₁ = {omega1} rad/s with angular "
    "acceleration θ̈₁ = {alpha1} rad/s².",
    default={"links": [5.0, 6.0, 8.0, 2.0], "theta1": 45.0, "mode": "minus", "omega1": 10.0,
             "alpha1": 0.0},
    given=("links", "theta1", "mode", "omega1", "alpha1"),
    questions=(
        Question("omega4", "The output rate θ̇₄.", lambda w: w.state.omega[4], "rad/s",
                 tol_abs=0.01, tol_rel=0.002),
        Question("alpha4", "The output angular acceleration θ̈₄.", lambda w: w.state.alpha[4],
                 "rad/s²", tol_abs=0.05, tol_rel=0.003),
        Question("alpha2", "The coupler joint's angular acceleration θ̈₂ (at P₁₂, relative "
                 "to a₁).", lambda w: w.state.alpha[2], "rad/s²", tol_abs=0.05, tol_rel=0.003),
    ),
    steps=_acceleration_steps,
    accept=_accel_moderate,
)


SETS: dict[str, ProblemSet] = {s.name: s for s in (VELOCITY, CENTRES, EXTREMES, ACCELERATION)}


def get_set(name: str) -> ProblemSet:
    """The problem set called ``name``; raises FourbarError naming the choices."""
    try:
        return SETS[name]
    except KeyError:
        raise FourbarError(
            f"--set: unknown set {name!r} (choose from {', '.join(SETS)})") from None


def answers_of(ps: ProblemSet, w: Work) -> tuple[dict[str, float], dict[str, float]]:
    """A solved variant's answers ``{name: value}`` and absolute tolerances ``{name: tol}``."""
    # a rounding residue of an exact zero (7.3e-17) is written as the zero it is
    answers = {q.name: (lambda v: 0.0 if abs(v) < 1e-12 else v)(float(q.answer(w)))
               for q in ps.questions}
    tols = {q.name: q.tolerance(answers[q.name]) for q in ps.questions}
    return answers, tols


def solve_variant(ps: ProblemSet, params: dict) -> tuple[Work, dict[str, float], dict[str, float]]:
    """Solve one variant: its `Work`, answers and absolute tolerances."""
    w = Work(params)
    return (w, *answers_of(ps, w))


def exercise(set_name: str) -> dict:
    """The book's exercise for a set: its default variant's prompts, answers and worked steps.

    Returns
    -------
    dict
        ``{"set", "title", "lecture", "params", "intro", "givens": {name: text},
        "questions": [{"name", "prompt", "unit", "answer", "tolerance", "rule"}],
        "steps": [text, ...]}``. Text is plain Unicode. A lecture shows ``intro`` and the
        prompts (the student edition) and, in the instructor edition only, ``answer`` and
        ``steps``.

    Examples
    --------
    >>> ex = exercise("velocity")
    >>> ex["params"]["links"], [q["name"] for q in ex["questions"]][:2]
    ([5.0, 6.0, 8.0, 2.0], ['theta4', 'ratio41'])
    >>> round(ex["questions"][0]["answer"], 4)
    20.5445
    """
    ps = get_set(set_name)
    params = dict(ps.default)
    w, answers, tols = solve_variant(ps, params)
    params["kind"] = w.linkage.grashof
    g = givens(params)
    return {
        "set": ps.name,
        "title": ps.title,
        "lecture": ps.lecture,
        "params": params,
        "intro": ps.intro.format(**g),
        "givens": g,
        "questions": [
            {"name": q.name, "prompt": q.prompt.format(**g), "unit": q.unit,
             "answer": answers[q.name], "tolerance": tols[q.name], "rule": q.rule()}
            for q in ps.questions
        ],
        "steps": ps.steps(w),
    }

# issue 20: the chapters beyond the paper (helper beyond's module; one additive line)
from fourbar.assign.sets_beyond import BEYOND_SETS  # noqa: E402

SETS.update(BEYOND_SETS)
