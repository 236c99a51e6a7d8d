"""Extremes, found as roots of polynomials rather than by sampling: the extreme velocity ratios
theta4'/theta1' (Eq. 32, Table III), the poses where the ratio is 1 because the coupler is
parallel to the ground (Table II, Eqs. 33-38), and the extremes of theta4'' at constant theta1'
(Table IV).

Method. Along the motion the angles obey Freudenstein's equation (Eq. 1), written here as
F(t1, t4) = K + 2 a3 a4 cos t4 - 2 a1 a4 cos t1 - 2 a1 a3 cos(t4 - t1) = 0. Each condition is a
trigonometric polynomial g(t1, t4) of degree (p, q) (the numerator of dP13/dt1, of P13's
denominator, or of theta4''' once cleared of F4 = dF/dt4). Substituting v = tan(t/2) turns both
into polynomials; eliminating v4 leaves one polynomial in v1, the resultant

    R(v1) = (A v1^2 + C)^(2q) * prod over the two roots v4 of Eq. (5) of G(v1, v4),

of degree at most 4(p + q). With z = e^{i t1} (so v1 = -i (z - 1)/(z + 1)), R(v1) (z + 1)^D is
a polynomial in z whose roots on the unit circle are the real critical t1; its coefficients come
exactly from an FFT of samples of R on that circle (the two v4 roots by the quadratic formula).
When a1 turns fully, the roots of the branch's own trigonometric interpolant are added as
candidates, for linkages whose clustered roots make the resultant ill-conditioned. Each
candidate is then assigned to the assembly mode in which g vanishes and polished by secant
steps on g itself, so the result is as exact as the floating-point evaluation of g.

Known limit: next to a change-point pose (a linkage within about 1e-3 of s + l = p + q) the
extremes of theta4'' crowd together and one may be missed; change-point poses themselves are
left out with a note.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from fourbar.errors import FourbarError
from fourbar.kinematics.position import MODES, angles, mode_sign
from fourbar.kinematics.rates import basis
from fourbar.linkage import REL_TOL, Linkage

Trig = Callable[[np.ndarray, np.ndarray], np.ndarray]


class _Freudenstein:
    """Freudenstein's equation (Eq. 1 times 2 a1 a3) and its partials up to third order."""

    def __init__(self, lk: Linkage):
        a1, a2, a3, a4 = lk.a
        self.a = lk.a
        self.coefficients = lk.coefficients  # A..D of Eq. (5), defined once in Linkage
        self.K = a1 * a1 - a2 * a2 + a3 * a3 + a4 * a4
        self.p, self.q, self.r = 2 * a3 * a4, 2 * a1 * a4, 2 * a1 * a3

    def partials(self, t1, t4):
        p, q, r = self.p, self.q, self.r
        s1, c1, s4, c4 = np.sin(t1), np.cos(t1), np.sin(t4), np.cos(t4)
        sd, cd = np.sin(t4 - t1), np.cos(t4 - t1)
        return {
            "1": q * s1 - r * sd,
            "4": -p * s4 + r * sd,
            "11": q * c1 + r * cd,
            "14": -r * cd,
            "44": -p * c4 + r * cd,
            "111": -q * s1 + r * sd,
            "114": -r * sd,
            "144": r * sd,
            "444": p * s4 - r * sd,
        }

    def derivatives(self, t1, t4):
        """theta4', theta4'', theta4''' with respect to theta1 along the motion (implicit
        differentiation of Eq. 1; theta4'' is theta4'' / theta1'^2 at constant theta1')."""
        f = self.partials(t1, t4)
        with np.errstate(divide="ignore", invalid="ignore"):
            d1 = -f["1"] / f["4"]
            d2 = -(f["11"] + 2 * f["14"] * d1 + f["44"] * d1**2) / f["4"]
            d3 = -(
                f["111"]
                + 3 * f["114"] * d1
                + 3 * f["144"] * d1**2
                + f["444"] * d1**3
                + 3 * (f["14"] + f["44"] * d1) * d2
            ) / f["4"]
        return d1, d2, d3

    # -- the conditions, as trigonometric polynomials in (t1, t4) ------------------------------

    def p13_parts(self, t1, t4):
        """P13's x-coordinate Xn/Xd (coupler line meets ground line) and their partials."""
        a1, _, a3, a4 = self.a
        s1, c1, s4, c4 = np.sin(t1), np.cos(t1), np.sin(t4), np.cos(t4)
        sd, cd = np.sin(t4 - t1), np.cos(t4 - t1)
        xn = a1 * a3 * sd - a1 * a4 * s1
        xd = a3 * s4 - a1 * s1
        return xn, xd, -a1 * a3 * cd - a1 * a4 * c1, a1 * a3 * cd, -a1 * c1, a3 * c4

    def g_p13(self, t1, t4):
        """Numerator of dP13/dtheta1 along the motion (Eq. 32), degree (3, 3)."""
        f = self.partials(t1, t4)
        xn, xd, xn1, xn4, xd1, xd4 = self.p13_parts(t1, t4)
        return (xn1 * f["4"] - xn4 * f["1"]) * xd - xn * (xd1 * f["4"] - xd4 * f["1"])

    def g_parallel(self, t1, t4):
        """a3 sin t4 - a1 sin t1: zero when the coupler is parallel to x0 (Eq. 36)."""
        return self.p13_parts(t1, t4)[1]

    def g_jerk(self, t1, t4):
        """theta4''' times -F4^4 (zero at the extremes of theta4''), degree (5, 5)."""
        f = self.partials(t1, t4)
        f1, f4 = f["1"], f["4"]
        # theta4''' F4^4 with d1 = -F1/F4 and d2 = -N/F4^3, N = F11 F4^2 - 2 F14 F1 F4 + F44 F1^2
        n = f["11"] * f4**2 - 2 * f["14"] * f1 * f4 + f["44"] * f1**2
        cubic = f["111"] * f4**3 - 3 * f["114"] * f1 * f4**2 + 3 * f["144"] * f1**2 * f4
        cubic = cubic - f["444"] * f1**3
        return cubic * f4 - 3 * (f["14"] * f4 - f["44"] * f1) * n

    def resultant_angles(self, g: Trig, deg: tuple[int, int]) -> np.ndarray:
        """Real roots theta1 (radians) of R(v1) = Res_v4(Eq. 5, G), G = g (1+v1^2)^p (1+v4^2)^q.

        R has degree D <= 4(p + q) in v1. With v1 = tan(theta1/2) = -i (z - 1)/(z + 1) and
        z = e^{i theta1}, R(v1) (z + 1)^D is a polynomial of degree D in z whose roots on the
        unit circle are the real roots (a root at z = -1 is theta1 = 180 deg, where R drops
        degree). Roots on the unit circle are well conditioned, unlike roots spread along the
        real v1 axis; the coefficients come exactly from an FFT of samples on that circle.
        """
        a1, _, a3, _ = self.a
        A, B, C, D = (self.coefficients[k] for k in "ABCD")
        p, q = deg
        deg_r = 4 * (p + q)
        n = 1 << math.ceil(math.log2(deg_r + 1))
        h = 2 * math.pi / n
        # Offset the samples from theta1 = 180 deg (z = -1) and from the zeros of A v1^2 + C
        # (where a root v4 runs off to infinity) by as much as the grid allows.
        bad = [math.pi]
        if A != 0 and -C / A > 0:
            r = math.sqrt(-C / A)
            bad += [2 * math.atan(r), -2 * math.atan(r)]

        def clearance(frac: float) -> float:
            return min(abs(math.remainder(b - frac * h, h)) for b in bad)

        delta = h * max((0.5, 0.25, 0.75, 0.375, 0.625, 0.125, 0.875), key=clearance)
        t1 = delta + h * np.arange(n)
        z = np.exp(1j * t1)
        v1 = np.tan(t1 / 2)
        lead, mid, const = A * v1 * v1 + C, -8 * a1 * a3 * v1, B * v1 * v1 + D
        disc = np.sqrt((mid * mid - 4 * lead * const).astype(complex))
        res = lead ** (2 * q) * (1 + v1 * v1) ** (2 * p) * (z + 1) ** deg_r
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for sgn in (1.0, -1.0):
                v4 = (-mid + sgn * disc) / (2 * lead)
                res = res * g(t1, 2 * np.arctan(v4)) * (1 + v4 * v4) ** q
        if not np.all(np.isfinite(res)):
            # A = C = 0 (e.g. a rhombus): Eq. (5) is linear in v4 and the formula above does not
            # apply; the branch interpolant supplies the candidates instead.
            return np.array([])
        coef = np.fft.fft(res) / n * np.exp(-1j * delta * np.arange(n))  # coef[k]: z^k
        coef = coef[: deg_r + 1]  # the degree bound; the rest is rounding noise
        coef[np.abs(coef) < 1e-13 * np.max(np.abs(coef))] = 0.0
        nz = np.nonzero(coef)[0]
        if nz.size == 0:
            return np.array([])
        try:
            roots = np.roots(coef[: nz[-1] + 1][::-1])
        except np.linalg.LinAlgError:
            return np.array([])
        # generous: a candidate that is not a root on a real branch is rejected after polishing
        keep = np.abs(np.abs(roots) - 1.0) <= 2e-2  # clustered roots sit slightly off the circle
        return np.sort(np.angle(roots[keep]))


def _polish(fn: Callable[[float], float], t0: float, step: float = 1e-6) -> float:
    """Secant iterations on a smooth scalar function from t0 (radians)."""
    x0, x1 = t0, t0 + step
    f0, f1 = fn(x0), fn(x1)
    for _ in range(30):
        if f1 == f0 or not np.isfinite(f1):
            break
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        if abs(x2 - x1) < 1e-15 * max(1.0, abs(x1)):
            x1 = x2
            break
        x0, f0, x1, f1 = x1, f1, x2, fn(x2)
    return x1


def _branch(lk: Linkage, sigma: int):
    """theta4 of theta1 (radians) on one branch, or None outside the range."""

    def t4_of(t1: float) -> float | None:
        try:
            return float(angles(lk.a, np.array([t1]), 1, sigma)[0, 3])
        except FourbarError:
            return None

    return t4_of


def _branch_angles(lk: Linkage, g: Trig, sigma: int) -> list[float]:
    """Real roots theta1 of g along one crank branch, from the branch's own trigonometric
    interpolant: g(theta1, theta4(theta1)) is analytic and 2 pi-periodic when a1 turns fully,
    so its Fourier coefficients decay geometrically (the sample count doubles until they have);
    the roots of that trigonometric polynomial on the unit circle complete the resultant's
    candidates where clustered roots make the resultant ill-conditioned. Each candidate is
    still polished on g itself."""
    if lk.range_of_motion(1) is not None:
        return []  # a rocker's branch is not periodic in theta1
    n = 32
    while True:
        t1 = 2 * math.pi * np.arange(n) / n
        c = np.fft.fft(g(t1, angles(lk.a, t1, 1, sigma)[:, 3])) / n
        c = np.concatenate([c[n // 2 + 1:], c[: n // 2]])  # z^-(n/2-1) .. z^(n/2-1)
        top = np.max(np.abs(c))
        tail = max(np.max(np.abs(c[: n // 8])), np.max(np.abs(c[-n // 8:])))
        if tail <= 1e-13 * top or n >= 512:
            break
        n *= 2
    big = np.nonzero(np.abs(c) > 1e-14 * top)[0]
    if big.size < 2:
        return []
    roots = np.roots(c[big[0]: big[-1] + 1][::-1])
    keep = np.abs(np.abs(roots) - 1.0) <= 1e-2
    return list(np.angle(roots[keep]))


def _critical(
    lk: Linkage, fr: _Freudenstein, g: Trig, deg: tuple[int, int], power: int, sigma: int
) -> list[float]:
    """theta1 values (radians, sorted, in (-pi, pi]) on branch sigma where g vanishes."""
    t4_of = _branch(lk, sigma)
    cands = list(fr.resultant_angles(g, deg))
    if g.__name__ == "g_jerk" or not cands:  # clusters occur in the high-degree condition
        cands += _branch_angles(lk, g, sigma)
    found: list[tuple[float, float]] = []  # (residual, theta1)
    # g's magnitude along the branch, to judge "zero" (a normalisation, not a search)
    probe = [(x, t4_of(x)) for x in np.linspace(-math.pi, math.pi, 17)]
    mags = [abs(float(g(np.array(x), np.array(y)))) for x, y in probe if y is not None]
    scale = max(mags) if mags and max(mags) > 0 else lk.scale**power
    for t1 in cands:
        t4 = t4_of(t1)
        if t4 is None:
            continue
        if abs(float(g(np.array(t1), np.array(t4)))) > 0.5 * scale:  # far from any root
            continue

        def along(x: float) -> float:
            y = t4_of(x)
            return math.nan if y is None else float(g(np.array(x), np.array(y)))

        x = _polish(along, t1)
        x = math.remainder(x, 2 * math.pi)
        if x <= -math.pi:
            x += 2 * math.pi
        res = abs(along(x))
        if math.isfinite(res) and res <= 1e-10 * scale:
            found.append((res, x))
    # several candidates may polish onto one root: keep the best of each cluster
    roots: list[float] = []
    for _, x in sorted(found):
        if all(abs(math.remainder(x - r, 2 * math.pi)) > 1e-4 for r in roots):
            roots.append(x)
    return sorted(roots)


def _regular(lk: Linkage, roots: list[float], sigma: int, what: str, notes: list[str]) -> list:
    """Drop flat change-point poses, where every joint rate vanishes (the velocity basis is
    zero), the ratio is 0/0 and the motion branches. On a change-point linkage the roots found
    within about 0.06 deg of the flat pose are artefacts of the two branches crossing there, so
    the tolerance is wider (1e-3 of the squared length scale)."""
    keep = []
    tol = (1e-3 if lk.grashof == "change-point" else REL_TOL) * lk.scale**2
    for t1 in roots:
        m = basis(lk.a, angles(lk.a, np.array([t1]), 1, sigma))[0]
        if np.all(np.abs(m) <= tol):
            notes.append(f"{what}: theta1 = {math.degrees(t1):.4f} is at (or next to) a change "
                         "point (flat pose, branches cross, ratio undefined); left out")
        else:
            keep.append(t1)
    return keep


def ratio_extrema(linkage: Linkage, mode: object = "minus", notes: list | None = None) -> list:
    """Extremes of theta4'/theta1' in one assembly mode: the roots of dP13/dtheta1 (Eq. 32).

    Returns ``[{"theta1", "ratio", "P13", "kind"}]`` sorted by theta1 (degrees in (-180, 180]);
    ``P13`` is the x-coordinate of the centre on the ground line, ``kind`` "max" or "min".
    """
    size, linkage = linkage.scale, Linkage(*linkage.unit)  # angles depend on ratios only
    fr, sigma = _Freudenstein(linkage), mode_sign(mode)
    notes = [] if notes is None else notes
    t4_of = _branch(linkage, sigma)
    out = []
    roots = _critical(linkage, fr, fr.g_p13, (3, 3), 6, sigma)
    for t1 in _regular(linkage, roots, sigma, "ratio", notes):
        t4 = t4_of(t1)
        d1, _, d3 = fr.derivatives(np.array(t1), np.array(t4))
        xn, xd, *_ = fr.p13_parts(t1, t4)
        out.append({"theta1": math.degrees(t1), "ratio": float(d1),
                    "P13": float(xn / xd) * size if xd != 0 else None,
                    "kind": "max" if d3 < 0 else "min"})
    return out


def unit_ratio_poses(linkage: Linkage, mode: object = "minus", notes: list | None = None) -> list:
    """Poses where the coupler is parallel to the ground line, so P13 is at infinity and
    theta4'/theta1' = 1 (Table II, Eqs. 33-38): ``[{"theta1", "theta4"}]`` in degrees."""
    linkage = Linkage(*linkage.unit)
    fr, sigma = _Freudenstein(linkage), mode_sign(mode)
    notes = [] if notes is None else notes
    t4_of = _branch(linkage, sigma)
    roots = _critical(linkage, fr, fr.g_parallel, (1, 1), 1, sigma)
    return [{"theta1": math.degrees(t1), "theta4": math.degrees(t4_of(t1))}
            for t1 in _regular(linkage, roots, sigma, "unit", notes)]


def alpha4_extrema(
    linkage: Linkage, mode: object = "minus", omega1: float = 1.0, notes: list | None = None
) -> list:
    """Extremes of theta4'' at constant theta1' = omega1 (Table IV): the roots of theta4''' = 0.

    Returns ``[{"theta1", "omega4", "alpha4", "kind"}]`` (degrees, rad/s, rad/s^2).
    """
    linkage = Linkage(*linkage.unit)
    fr, sigma = _Freudenstein(linkage), mode_sign(mode)
    notes = [] if notes is None else notes
    t4_of = _branch(linkage, sigma)
    w = float(omega1)
    out = []
    roots = _critical(linkage, fr, fr.g_jerk, (5, 5), 10, sigma)
    for t1 in _regular(linkage, roots, sigma, "alpha4", notes):
        d1, d2, _ = fr.derivatives(np.array(t1), np.array(t4_of(t1)))
        # max or min: the sign of a central second difference of theta4''
        h = 1e-3
        side = [fr.derivatives(np.array(x), np.array(t4_of(x)))[1] for x in (t1 - h, t1 + h)]
        out.append({"theta1": math.degrees(t1), "omega4": float(d1) * w,
                    "alpha4": float(d2) * w * w,
                    "kind": "max" if side[0] + side[1] < 2 * d2 else "min"})
    return out


def extrema(linkage: Linkage, omega1: float = 1.0) -> dict:
    """Extreme velocity ratios, unit-ratio poses and extremes of theta4'' at constant theta1',
    in both assembly modes (:func:`ratio_extrema`, :func:`unit_ratio_poses`,
    :func:`alpha4_extrema`).

    Parameters
    ----------
    linkage : Linkage
    omega1 : float
        The constant input rate theta1' in rad/s (scales omega4 by omega1, alpha4 by omega1^2).

    Returns
    -------
    dict
        ``{"linkage", "omega1", "modes": [{"mode", "ratio_extrema", "unit_ratio",
        "alpha4_extrema", "notes"}, ...]}`` with angles in degrees in (-180, 180].

    Examples
    --------
    >>> ex = extrema(Linkage(5, 6, 8, 2), omega1=10.0)
    >>> [round(e["theta1"], 4) for e in ex["modes"][0]["ratio_extrema"]]
    [-154.3136, -11.7026]
    """
    w = float(omega1)
    if not math.isfinite(w) or w == 0.0 or abs(w) > 1e100:
        raise FourbarError("omega1 must be a finite, non-zero rate of at most 1e100 rad/s "
                           "(at rest theta4'' is zero everywhere)")
    out = []
    for mode in MODES:
        notes: list[str] = []
        if linkage.grashof == "change-point":
            notes.append("change-point linkage: the two modes cross at the flat pose(s), where "
                         "extremes next to the crossing may be left out")
        out.append({
            "mode": mode,
            "ratio_extrema": ratio_extrema(linkage, mode, notes),
            "unit_ratio": unit_ratio_poses(linkage, mode, notes),
            "alpha4_extrema": alpha4_extrema(linkage, mode, w, notes),
            "notes": notes,
        })
    return {"linkage": list(linkage.a), "omega1": w, "modes": out}
