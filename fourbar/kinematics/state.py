"""The public layer: one configuration ([`analyze`][fourbar.kinematics.state.analyze]) or a
vectorized sweep ([`sweep`][fourbar.kinematics.state.sweep]), validated, with singular poses flagged
rather than hidden."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fourbar.errors import FourbarError, OutOfRangeError
from fourbar.kinematics import centres
from fourbar.kinematics.centres import icv_one
from fourbar.kinematics.position import (
    angles_from_points,
    check_angles,
    half_angle,
    joint_points,
    mode_name,
    mode_sign,
    pose_one,
    to_degrees,
    wrap360,
)
from fourbar.kinematics.rates import basis, basis_one, derivatives, rates_from_points
from fourbar.linkage import Linkage, _check_joint

SWEEP_BLOCK = 8192
"""Angles per block of [`sweep`][fourbar.kinematics.state.sweep] (a few dozen float64 temporaries of
this length fit in L2)."""

PAIRS = tuple((i, j) for i in range(1, 5) for j in range(1, 5) if i != j)
"""Ordered pairs (i, j) of the twelve ratios thetadot_i/thetadot_j."""


FLAG_DOC = {
    "dead-centre": "the driving joint is at a dead centre (a toggle at the end of its range): "
    "it cannot turn there, so the rates it drives are infinite (JSON null; nan where a joint "
    "is at rest too), accelerations undefined, and ratios over its rate infinite",
    "change-point": "all joint rates vanish together (a flat, folded change-point pose): the "
    "motion may branch, so velocity ratios, rates and accelerations are undefined (null)",
    "P13-at-infinity": "the coupler is parallel to the ground line: P13 is at infinity and "
    "thetadot4/thetadot1 = 1 (the corollary to Freudenstein's theorem 2)",
    "P24-at-infinity": "links a1 and a3 are parallel: P24 is at infinity and the coupler is "
    "instantaneously translating",
}
"""What each flag of `State.flags` means, as `fourbar analyze` prints it under its table."""


MAX_RATE = 1e100
"""Largest driver rate accepted (rad/s); accelerations up to its square. Beyond, the
centripetal terms (rate squared times length) would overflow a float."""
_MAX_ACC = MAX_RATE**2


def _number(name: str, value: object, limit: float = math.inf) -> float:
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise FourbarError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise FourbarError(f"{name} must be finite, got {value!r}")
    if abs(x) > limit:
        raise FourbarError(f"|{name}| must be at most {limit:g}, got {value!r}")
    return x


@dataclass(frozen=True)
class State:
    """Everything about one configuration. Angles in degrees, rates in rad/s and rad/s^2.

    The one record of "a linkage in a pose with its rates" (issue 10): `analyze` makes
    it; the CLI, the content layer (``fourbar.content.draw.Config`` is this class), the
    assignments (``fourbar.assign.work.Work.state``) and the book's named numbers read it;
    `Sweep.state` gives one pose of a sweep as one. ``Pose`` (from
    `solve`) is its angles-only view.

    Attributes
    ----------
    theta, v, omega, alpha : dict[int, float]
        Joint angles theta1..theta4 (degrees, [0, 360)), v_i = tan(theta_i/2) (``inf`` at 180),
        joint rates thetadot_i and accelerations thetaddot_i.
    ratios : dict[tuple[int, int], float]
        thetadot_i/thetadot_j for the twelve ordered pairs; ``inf`` where thetadot_j = 0 and
        thetadot_i != 0, ``nan`` where both vanish (a change point). Independent of omega.
    icv : dict[str, tuple[float, float] | None]
        The six instant centres; ``None`` for a centre at infinity.
    kennedy : dict[str, dict[str, float | None]]
        Signed distances d_XY along each Aronhold-Kennedy line (see
        [`kennedy_distances`][fourbar.kinematics.centres.kennedy_distances]
        for the direction convention).
    collineation : dict | None
        The collineation axis through P13 and P24 (a point and a unit direction).
    flags : list[str]
        Singular features of the pose; see [`FLAG_DOC`][fourbar.kinematics.state.FLAG_DOC].

    ``v``, ``kennedy`` and ``collineation`` are computed on first use (most callers never
    read them, and one configuration is the call people wait for).
    """

    linkage: Linkage
    mode: str
    driver: int
    theta: dict[int, float]
    omega: dict[int, float]
    alpha: dict[int, float]
    ratios: dict[tuple[int, int], float]
    icv: dict[str, tuple[float, float] | None]
    flags: list[str] = field(default_factory=list)
    _hom: dict | None = field(default=None, repr=False, compare=False)
    """the six centres as homogeneous points on unit lengths, and the size they scale by:
    what [`kennedy`][fourbar.kinematics.state.State.kennedy] and
    [`collineation`][fourbar.kinematics.state.State.collineation] are computed from, on first use"""
    _size: float = field(default=1.0, repr=False, compare=False)

    @cached_property
    def v(self) -> dict[int, float]:
        """v_i = tan(theta_i/2), ``inf`` at 180 deg (Eq. 5; computed on first use)."""
        return {i: _half_angle_one(t) for i, t in self.theta.items()}

    @cached_property
    def kennedy(self) -> dict[str, dict[str, float | None]]:
        """Signed distances d_XY along each Aronhold-Kennedy line (computed on first use)."""
        return _scaled_distances(centres.kennedy_distances(None, None, self._hom), self._size)

    @cached_property
    def collineation(self) -> dict | None:
        """The collineation axis through P13 and P24 (computed on first use)."""
        return _scaled_axis(centres.collineation_axis(None, None, self._hom), self._size)

    @cached_property
    def hom(self) -> dict[str, NDArray]:
        """The six instant centres as homogeneous points (X, Y, W) in the linkage's units,
        W = 0 for a centre at infinity (Eqs. 21, 24-26, by
        `icv_homogeneous` on the given lengths; computed
        on first use). What the figures draw lines through."""
        th = np.radians([self.theta[i] for i in range(1, 5)])
        return {k: np.asarray(v, dtype=float)
                for k, v in centres.icv_homogeneous(self.linkage.a, th).items()}

    def point(self, name: str) -> tuple[float, float] | None:
        """Cartesian position of the centre ``name`` from `hom`, ``None`` at infinity."""
        x, y, w = self.hom[name]
        return None if w == 0.0 else (float(x / w), float(y / w))

    @property
    def grashof(self) -> str:
        return self.linkage.grashof

    def ratio(self, i: int, j: int) -> float:
        """thetadot_i / thetadot_j."""
        return self.ratios[(i, j)]


def _scaled_distances(d: dict, size: float) -> dict:
    """Signed distances computed on unit lengths, back in the linkage's units."""
    return {line: {k: (None if v is None else v * size) for k, v in dd.items()}
            for line, dd in d.items()}


def _scaled_axis(axis: dict | None, size: float) -> dict | None:
    """The collineation axis computed on unit lengths, its point back in the linkage's units."""
    if axis is None:
        return None
    return {"point": [axis["point"][0] * size, axis["point"][1] * size],
            "direction": axis["direction"]}


REST_TOL = 8 * 2.0**-52
"""|sin| of a joint angle at or below which the joint opposite it is at rest (the angle is
0 or 180 deg to rounding: sin(pi) is 1.2e-16 in floats). Relative, so it holds at any size."""

_DEG = 180.0 / math.pi
_PAIR_INDEX = tuple(((i, j), i - 1, j - 1) for i, j in PAIRS)


def _wrap360_one(x: float) -> float:
    """[`wrap360`][fourbar.kinematics.position.wrap360] for one float."""
    if 0.0 <= x < 360.0:
        return x + 0.0  # -0.0 (a driver given as -0) is 0.0, as in wrap360
    x %= 360.0
    return x - 360.0 if x >= 360.0 else x


def _half_angle_one(t: float) -> float:
    """[`half_angle`][fourbar.kinematics.position.half_angle] for one angle in [0, 360) degrees."""
    if t == 180.0:
        return math.inf
    if t == 90.0:
        return 1.0
    if t == 270.0:
        return -1.0
    return math.tan(math.radians(t) / 2.0)


def range_message(linkage: Linkage, driver: int, prefix: str = "") -> str:
    """The out-of-range sentence: the driver's range, rounded inward (so that the printed ends
    are themselves inside it)."""
    rom = linkage.range_of_motion(driver)
    ranges = " or ".join(
        f"[{math.ceil(lo * 1e4) / 1e4:.4f}, {math.floor(hi * 1e4) / 1e4:.4f}]"
        for lo, hi in rom or []
    )
    who = prefix or f"theta{driver}"
    return f"{who} outside the range of motion of {linkage}: it must lie in {ranges} deg"


def _ratio_table(m: list[float], zero: list[bool]) -> dict[tuple[int, int], float]:
    """thetadot_i/thetadot_j = m_i / m_j, exactly infinite (or nan) where joint j is at rest."""
    if not (zero[0] or zero[1] or zero[2] or zero[3]):
        return {k: m[i] / m[j] for k, i, j in _PAIR_INDEX}
    out = {}
    for i, j in PAIRS:
        mi, mj = m[i - 1], m[j - 1]
        if zero[j - 1]:
            out[(i, j)] = math.nan if zero[i - 1] else math.copysign(math.inf, mi * (mj or 1.0))
        else:
            out[(i, j)] = 0.0 if zero[i - 1] else mi / mj
    return out


def analyze(
    linkage: Linkage,
    theta: float,
    driver: int = 1,
    mode: object = "minus",
    omega: float = 1.0,
    alpha: float = 0.0,
) -> State:
    """Positions, the twelve velocity ratios, instant centres, rates and accelerations of one
    configuration.

    This is the single-configuration path: plain floats and `math` throughout
    ([`pose_one`][fourbar.kinematics.position.pose_one],
    [`derivatives`][fourbar.kinematics.rates.derivatives],
    [`icv_one`][fourbar.kinematics.centres.icv_one]), the same arithmetic as the array kernels of
    [`sweep`][fourbar.kinematics.state.sweep], with which it agrees to rounding.

    Parameters
    ----------
    linkage : Linkage
    theta : float
        The driving joint's angle in degrees.
    driver : {1, 2, 3, 4}
        Which joint drives (default the input, theta1).
    mode : {"minus", "plus"}
        Assembly mode (see [`fourbar.kinematics.position`][fourbar.kinematics.position]).
    omega, alpha : float
        The driver's rate theta_driver' (rad/s) and acceleration theta_driver'' (rad/s^2).

    Raises
    ------
    OutOfRangeError
        If the angle is outside the driver's range of motion (the message gives the range).
    SingularPoseError
        If the angle makes two joints coincide (the pose is not determined).

    Examples
    --------
    >>> st = analyze(Linkage(5, 6, 8, 2), 45.0)
    >>> pairs = [(4, 1), (3, 2), (1, 2), (4, 2), (3, 1), (4, 3)]   # Eq. (30)
    >>> [round(st.ratios[k], 4) for k in pairs]
    [1.0657, -1.2593, -3.9492, -4.2085, 0.3189, 3.3419]
    """
    # fast paths for the usual types; the checking functions for everything else
    if driver.__class__ is not int or not 0 < driver < 5:
        driver = _check_joint(driver)
    sigma = -1 if mode == "minus" else 1 if mode == "plus" else mode_sign(mode)
    t = theta if theta.__class__ is float and -1e300 < theta < 1e300 else _number(
        f"theta{driver}", theta)
    t = _wrap360_one(t)  # reduce first: radians of 1e12 deg lose digits
    w = omega if omega.__class__ is float and -MAX_RATE <= omega <= MAX_RATE else _number(
        "omega", omega, MAX_RATE)
    al = alpha if alpha.__class__ is float and -_MAX_ACC <= alpha <= _MAX_ACC else _number(
        "alpha", alpha, _MAX_ACC)
    unit, size = linkage.unit, linkage.scale  # kernels on lengths of sum 1; centres scaled back
    d = driver - 1
    try:
        th, pts, toggle, fold = pose_one(unit, math.radians(t), driver, sigma)
    except OutOfRangeError:
        raise OutOfRangeError(range_message(linkage, driver)) from None
    # th is in [0, 2 pi): degrees in [0, 360], 360 only by rounding (then 0, as wrap360 does)
    deg = [x * _DEG if x * _DEG < 360.0 else 0.0 for x in th]
    deg[d] = t  # the given angle exactly, without a radian trip
    m = basis_one(unit, th)
    # a joint is at rest where the angle opposite it is 0 or 180 deg; the driver where the
    # triangle opposite it is flat (decided from its sides: the toggle of pose_one)
    a1, a2, a3, a4 = unit  # m_i = (two links) sin(opposite angle): at rest if that sine is 0
    zero = [abs(m[0]) <= REST_TOL * (a2 * a3), abs(m[1]) <= REST_TOL * (a3 * a4),
            abs(m[2]) <= REST_TOL * (a1 * a4), abs(m[3]) <= REST_TOL * (a1 * a2)]
    zero[d] = zero[d] or toggle
    flags: list[str] = []
    if fold:
        flags.append("change-point")
        om = [math.nan] * 4
        acc = [math.nan] * 4
        om[d], acc[d] = w, al
    elif toggle:
        flags.append("dead-centre")
        # omega_i = omega_d m_i / m_d with m_d = 0: infinite wherever m_i is not zero
        sgn = math.copysign(1.0, m[d]) if m[d] != 0 else 1.0
        om = [math.nan if zero[i] or w == 0 else math.copysign(math.inf, w * m[i] * sgn)
              for i in range(4)]
        acc = [math.nan] * 4
        om[d], acc[d] = w, al
    else:
        om, acc = derivatives(unit, pts, m, driver, (w, al))
        if zero[0] or zero[1] or zero[2] or zero[3]:
            om = [0.0 if zero[i] and i != d else om[i] for i in range(4)]
    hom = icv_one(unit, pts)  # on unit lengths: no product of sizes overflows
    bx, by, cx, cy = pts
    icvs: dict[str, tuple[float, float] | None] = {
        "P12": (bx * size + 0.0, by * size + 0.0), "P13": None, "P14": (0.0, 0.0),
        "P23": (cx * size + 0.0, cy * size + 0.0), "P24": None, "P34": (a4 * size, 0.0)}
    for name in ("P13", "P24"):  # the secondary centres, possibly at infinity
        p = hom[name]
        if p[2] == 0.0:
            if not fold:  # the flat fold: the centres' notes would promise a ratio of 1
                flags.append(f"{name}-at-infinity")
        else:
            icvs[name] = (p[0] / p[2] * size + 0.0, p[1] / p[2] * size + 0.0)
    ratios = ({k: math.nan for k in PAIRS} if fold else _ratio_table(m, zero))
    return State(
        linkage=linkage,
        mode=mode_name(sigma),
        driver=driver,
        theta={1: deg[0], 2: deg[1], 3: deg[2], 4: deg[3]},
        omega={1: om[0], 2: om[1], 3: om[2], 4: om[3]},
        alpha={1: acc[0], 2: acc[1], 3: acc[2], 4: acc[3]},
        ratios=ratios,
        icv=icvs,
        flags=flags,
        _hom=hom,
        _size=size,
    )


SMALL_SWEEP = 32
"""Sweeps of at most this many angles take the single-configuration path angle by angle
(below it numpy's per-call overhead costs more than the arithmetic)."""


def _small_sweep(a, t, driver, sigma, w, al, degrees_out):
    """A short sweep by [`pose_one`][fourbar.kinematics.position.pose_one] and
    [`derivatives`][fourbar.kinematics.rates.derivatives], or None (the array path then decides)
    when an angle is out of range, singular or at a toggle, or the rates are arrays."""
    if np.ndim(w) or np.ndim(al):
        return None
    w, al = float(w), float(al)
    ths, oms, accs = [], [], []
    for x in t:
        deg = _wrap360_one(x)
        try:
            ang, pts, toggle, _ = pose_one(a, math.radians(deg), driver, sigma)
        except FourbarError:
            return None
        if toggle:
            return None
        o, c = derivatives(a, pts, basis_one(a, ang), driver, (w, al))
        if degrees_out:
            ang = [_wrap360_one(math.degrees(y)) for y in ang]
            ang[driver - 1] = deg
        ths.append(ang)
        oms.append(o)
        accs.append(c)
    return ths, oms, accs


@dataclass(frozen=True)
class Sweep:
    """A vectorized sweep. Arrays have shape (N, 4); column i-1 is joint i.

    Attributes
    ----------
    theta : ndarray
        Joint angles in degrees, [0, 360).
    omega, alpha : ndarray
        Joint rates (rad/s) and accelerations (rad/s^2).
    m : ndarray
        The velocity basis: thetadot_i/thetadot_j = m[:, i-1] / m[:, j-1] (computed on first use).
    """

    linkage: Linkage
    mode: str
    driver: int
    theta: NDArray
    omega: NDArray
    alpha: NDArray
    degrees: bool = True

    @cached_property
    def m(self) -> NDArray:
        """The velocity basis (see
        [`fourbar.kinematics.rates.basis`][fourbar.kinematics.rates.basis])."""
        return basis(self.linkage.unit, np.radians(self.theta) if self.degrees else self.theta)

    @property
    def v(self) -> NDArray:
        """tan(theta_i/2), ``inf`` at 180 deg."""
        return half_angle(self.theta)

    def ratio(self, i: int, j: int) -> NDArray:
        """thetadot_i/thetadot_j along the sweep."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.m[..., i - 1] / self.m[..., j - 1]

    def state(self, k: int | tuple[int, ...]) -> State:
        """Pose ``k`` of the sweep as the one record, `State` (by `analyze` at
        that driver angle, rate and acceleration: the same numbers to rounding, plus the
        instant centres, ratios and flags a sweep does not keep)."""
        d = self.driver - 1
        t = float(self.theta[k][d])
        return analyze(self.linkage, t if self.degrees else math.degrees(t), self.driver,
                       self.mode, float(self.omega[k][d]), float(self.alpha[k][d]))


def sweep(
    linkage: Linkage,
    theta: ArrayLike,
    driver: int = 1,
    mode: object = "minus",
    omega: ArrayLike = 1.0,
    alpha: ArrayLike = 0.0,
    degrees_out: bool = True,
) -> Sweep:
    """Positions, rates and accelerations for an array of driver angles, in one vectorized call.

    The whole sweep stays in one assembly mode (no branch jumping). ``omega`` and ``alpha``
    (the driver's rate and acceleration) may be scalars or arrays broadcast against ``theta``.
    With ``degrees_out=False`` the angles stay in radians (the fastest path, for benchmarks).

    Raises
    ------
    OutOfRangeError
        If any angle is outside the driver's range of motion.

    Examples
    --------
    >>> import numpy as np
    >>> sw = sweep(Linkage(5, 6, 8, 2), np.linspace(0, 360, 5), omega=10.0)
    >>> sw.theta.shape, sw.omega.shape
    ((5, 4), (5, 4))
    """
    driver = _check_joint(driver)
    sigma = mode_sign(mode)
    scalar_rates = isinstance(omega, (int, float)) and isinstance(alpha, (int, float))
    if scalar_rates:  # plain numbers: checked without array machinery
        w, al = _number("omega", omega, MAX_RATE), _number("alpha", alpha, _MAX_ACC)
    else:
        w = check_angles(omega, "omega")
        al = check_angles(alpha, "alpha")
        if np.max(np.abs(w)) > MAX_RATE or np.max(np.abs(al)) > _MAX_ACC:
            raise FourbarError(f"|omega| must be at most {MAX_RATE:g} and |alpha| {_MAX_ACC:g}")
        w = float(w) if np.ndim(w) == 0 else w  # the kernels take scalars as Python floats
        al = float(al) if np.ndim(al) == 0 else al
    if scalar_rates and isinstance(theta, (list, tuple)) and len(theta) <= SMALL_SWEEP:
        # a short list of angles: the single-configuration path, no arrays until the end
        try:
            vals = [float(x) for x in theta]
        except (TypeError, ValueError):
            vals = None
        if vals is not None and all(math.isfinite(x) for x in vals) and vals:
            small = _small_sweep(linkage.unit, vals, driver, sigma, w, al, degrees_out)
            if small is not None:
                th, om, acc = (np.array(x, dtype=float) for x in small)
                return Sweep(linkage, mode_name(sigma), driver, th, om, acc, degrees_out)
    t = np.atleast_1d(check_angles(theta, f"theta{driver}"))
    shape = t.shape
    t = t.ravel()
    n = t.shape[0]
    w = np.broadcast_to(w, shape).ravel() if np.ndim(w) else w
    al = np.broadcast_to(al, shape).ravel() if np.ndim(al) else al
    a = linkage.unit  # angles and rates depend only on the length ratios
    if n <= SMALL_SWEEP:
        small = _small_sweep(a, t.tolist(), driver, sigma, w, al, degrees_out)
        if small is not None:
            th, om, acc = (np.array(x, dtype=float).reshape(shape + (4,)) for x in small)
            return Sweep(linkage, mode_name(sigma), driver, th, om, acc, degrees_out)
    th, om, acc = (np.empty((n, 4)) for _ in range(3))
    # Blocks of SWEEP_BLOCK angles: every temporary stays in cache and is reused, instead of
    # some 60 passes over N-long arrays that each fault in fresh memory.
    for i in range(0, n, SWEEP_BLOCK):
        j = min(i + SWEEP_BLOCK, n)
        tdeg = wrap360(t[i:j])  # reduce first: radians of 1e12 deg lose digits
        r = np.radians(tdeg)
        try:
            pts = joint_points(a, r, driver, sigma)
        except OutOfRangeError as exc:  # name the angle and its index, without re-solving
            k = i + getattr(exc, "index", 0)
            raise OutOfRangeError(range_message(
                linkage, driver, f"theta{driver} = {t[k]:.17g} (index {k})")) from None
        except FourbarError as exc:
            k = i + getattr(exc, "index", 0)
            raise type(exc)(f"theta{driver} = {t[k]:.17g} (index {k}): {exc}") from None
        angles_from_points(a, r, driver, *pts, out=th[i:j])
        rates_from_points(a, *pts, driver, w[i:j] if np.ndim(w) else w,
                          al[i:j] if np.ndim(al) else al, out=(om[i:j], acc[i:j], None))
        if degrees_out:
            th[i:j] = to_degrees(th[i:j])
            th[i:j, driver - 1] = tdeg
    th, om, acc = (x.reshape(shape + (4,)) for x in (th, om, acc))
    return Sweep(linkage, mode_name(sigma), driver, th, om, acc, degrees_out)
