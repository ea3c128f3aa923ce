"""The BLSA of the MRAC family's loops: gains, the Lyapunov matrix, the ideal loop (eq 30) and
the leaky one, the gain for a target margin, tables and curves (see :mod:`gtm_adaptive.blsa`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.jit import kernel
from gtm_adaptive.roots import brentq

__all__ = ["BLSAError", "Margins", "UnreachableMarginError", "gamma_alpha0_on_phase_curve", "gamma_alpha0_on_unit_gain_curve", "ideal_margins", "ideal_open_loop", "loop_margins", "loop_open_loop", "lyapunov_p", "margins_table", "max_phase_margin", "pi_gains", "single_crossover", "solve_gamma_alpha0"]


class BLSAError(ValueError):
    """An input the analysis does not take (a gain, a weight, a plant that is not finite or
    positive); the message names it and what is allowed. The command line reports it as bad
    input (exit code 2)."""


class UnreachableMarginError(BLSAError):
    """A target phase margin that no adaptive gain ``Gamma alpha0 >= 0`` gives."""


@dataclass(frozen=True)
class Margins:
    """Margins of one axis' open loop.

    Attributes
    ----------
    pm_deg : float
        Phase margin (deg) at the gain crossover with the smallest ``|phase margin|``.
    wg_rad_s : float
        Gain-crossover frequency of that margin (rad/s).
    tdm_s : float
        Time-delay margin estimate (s): ``phi_m / w_g`` with ``phi_m`` in radians (the smallest
        such ratio over the crossovers when there are several).
    gamma_alpha0 : float
        The product ``Gamma alpha0`` the margins belong to (1/s per unit P).
    """

    pm_deg: float
    wg_rad_s: float
    tdm_s: float
    gamma_alpha0: float


# --------------------------------------------------------------------------------------------
# gains and the Lyapunov matrix


def _positive(name: str, value: float, error: type[BLSAError] = BLSAError) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise error(f"{name} must be a positive number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0.0):
        raise error(f"{name} must be a positive finite number, got {value!r}")
    return v


def _non_negative(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise BLSAError(f"{name} must be a non-negative number, got {value!r}") from None
    if not (math.isfinite(v) and v >= 0.0):
        raise BLSAError(f"{name} must be a non-negative finite number, got {value!r}")
    return v


def pi_gains(omega_n: float, zeta: float = 1.0 / math.sqrt(2.0)) -> tuple[float, float]:
    """PI gains that give the error dynamics ``s^2 + 2 zeta w_n s + w_n^2``.

    Parameters
    ----------
    omega_n : float
        Natural frequency of the tracking-error dynamics (rad/s), > 0.
    zeta : float
        Damping ratio, > 0 (default ``1/sqrt(2)``).

    Returns
    -------
    kp, ki : float
        ``k_p = 2 zeta w_n`` (1/s) and ``k_i = w_n^2`` (1/s^2).
    """
    w = _positive("omega_n", omega_n)
    z = _positive("zeta", zeta)
    return 2.0 * z * w, w * w


def lyapunov_p(kp: float, ki: float, q=1.0) -> np.ndarray:
    """Solve ``P A_c + A_c' P = -Q`` for one axis, ``A_c = [[0, 1], [-k_i, -k_p]]``.

    Parameters
    ----------
    kp, ki : float
        PI gains, > 0 (``A_c`` is then Hurwitz).
    q : float or array_like, shape (2, 2)
        ``Q = q I`` for a positive scalar, or a symmetric positive-definite 2x2 matrix.

    Returns
    -------
    ndarray, shape (2, 2)
        The symmetric positive-definite ``P``; ``P[0, 1]`` is ``P12``, ``P[1, 1]`` is ``P22``.

    Notes
    -----
    Closed form: ``P12 = Q11 / (2 k_i)``, ``P22 = (P12 + Q22 / 2) / k_p``,
    ``P11 = k_p P12 + k_i P22 - Q12``.
    """
    kp = _positive("kp", kp)
    ki = _positive("ki", ki)
    qa = np.asarray(q, dtype=float)
    if qa.ndim == 0:
        qs = _positive("Q (lyapunov_q)", float(qa))
        qm = np.array([[qs, 0.0], [0.0, qs]])
    elif qa.shape == (2, 2):
        qm = qa
        if not (np.all(np.isfinite(qm)) and np.allclose(qm, qm.T)):
            raise BLSAError(f"Q (lyapunov_q) must be a finite symmetric 2x2 matrix, got {q!r}")
        if np.min(np.linalg.eigvalsh(qm)) <= 0.0:
            raise BLSAError(f"Q (lyapunov_q) must be positive definite, got {q!r}")
    else:
        raise BLSAError(
            f"Q (lyapunov_q) must be a positive number or a 2x2 matrix, got shape {qa.shape}")
    p12 = qm[0, 0] / (2.0 * ki)
    p22 = (p12 + 0.5 * qm[1, 1]) / kp
    p11 = kp * p12 + ki * p22 - qm[0, 1]
    return np.array([[p11, p12], [p12, p22]])


def single_crossover(kp: float, ki: float, p12: float, p22: float) -> bool:
    """True when ``G*`` provably has one gain crossover for every ``Gamma alpha0 >= 0``.

    Sufficient condition: the linear coefficient of the eq-32 cubic in ``w^2``,
    ``2 g P12 k_p - (k_i + g P22)^2``, is negative for all ``g >= 0`` (Descartes' rule then
    leaves one positive root).

    Parameters
    ----------
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, all > 0.

    Returns
    -------
    bool
        True if the condition holds; False means only that it is not proven (a second
        crossover may or may not occur; :func:`ideal_margins` handles several).
    """
    # h(g) = (k_i + g P22)^2 - 2 g P12 k_p = P22^2 g^2 + 2 (k_i P22 - P12 k_p) g + k_i^2 > 0
    lin = ki * p22 - p12 * kp
    if lin >= 0.0:
        return True
    return lin * lin < (p22 * ki) ** 2


# --------------------------------------------------------------------------------------------
# ideal open loop (eq 30) and its margins (eqs 31, 32)


def _check_loop(kp: float, ki: float, p12: float, p22: float) -> tuple[float, float, float, float]:
    return (_positive("kp", kp), _positive("ki", ki), _positive("P12", p12),
            _positive("P22", p22))


def ideal_open_loop(kp: float, ki: float, gamma_alpha0: float, p12: float, p22: float):
    """The ideal open loop ``G*(s)`` of eq 30 as a python-control transfer function.

    Parameters
    ----------
    kp, ki : float
        PI gains of the axis, > 0.
    gamma_alpha0 : float
        ``Gamma alpha0 >= 0``.
    p12, p22 : float
        Lyapunov entries of the axis, > 0.

    Returns
    -------
    control.TransferFunction
        ``(k_p s^2 + (k_i + g P22) s + g P12) / s^3``; for ``g = 0`` the common factor ``s`` is
        cancelled: ``(k_p s + k_i) / s^2``.
    """
    import control

    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    g = _non_negative("gamma_alpha0", gamma_alpha0)
    if g == 0.0:
        return control.tf([kp, ki], [1.0, 0.0, 0.0])
    return control.tf([kp, ki + g * p22, g * p12], [1.0, 0.0, 0.0, 0.0])


@kernel
def _cubic_real_roots(b: float, c: float, d: float) -> list[float]:
    """Real roots of ``x^3 + b x^2 + c x + d`` (closed form, Newton-polished)."""
    shift = -b / 3.0
    p = c - b * b / 3.0
    q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d
    delta = 0.25 * q * q + p * p * p / 27.0
    if delta > 0.0:
        u = math.cbrt(-0.5 * q - math.copysign(math.sqrt(delta), q))
        t = u - p / (3.0 * u) if u != 0.0 else 0.0
        roots = [t + shift]
    elif p == 0.0:
        roots = [shift]
    else:
        m = 2.0 * math.sqrt(-p / 3.0)
        arg = 1.5 * q / p * math.sqrt(-3.0 / p)
        theta = math.acos(max(-1.0, min(1.0, arg))) / 3.0
        roots = [shift + m * math.cos(theta - 2.0 * math.pi * k / 3.0) for k in range(3)]
    out = []
    for x in roots:
        for _ in range(3):
            fx = ((x + b) * x + c) * x + d
            dfx = (3.0 * x + 2.0 * b) * x + c
            if dfx == 0.0:
                break
            step = fx / dfx
            x -= step
            if abs(step) <= 1e-15 * max(1.0, abs(x)):
                break
        out.append(x)
    return out


@kernel
def _stiff_cubic_real_roots(b: float, c: float, d: float) -> list[float]:
    """Real roots of ``x^3 + b x^2 + c x + d`` when ``|b|`` dwarfs the other roots.

    The closed form of :func:`_cubic_real_roots` finds the large root (near ``-b``) to full
    relative precision but loses the small ones to cancellation against ``b / 3``. Here the large
    root ``r1`` is taken from it (Newton-polished) and the other two from Vieta's relations,
    ``r2 r3 = -d / r1`` and ``r2 + r3 = (c - r2 r3) / r1``, solved as a quadratic without
    cancellation, then polished.
    """
    rs = _cubic_real_roots(b, c, d)
    r1 = rs[0]
    for x in rs[1:]:  # max(rs, key=abs): the first of the largest magnitude
        if abs(x) > abs(r1):
            r1 = x
    if r1 == 0.0:
        return _cubic_real_roots(b, c, d)
    prod = -d / r1
    bq = -(c - prod) / r1                      # x^2 + bq x + prod = 0
    disc = bq * bq - 4.0 * prod
    if disc < 0.0:
        return [r1]
    qq = -0.5 * (bq + math.copysign(math.sqrt(disc), bq))
    out = [r1]
    for x in ([qq, prod / qq] if qq != 0.0 else [0.0]):
        for _ in range(8):
            fx = ((x + b) * x + c) * x + d
            dfx = (3.0 * x + 2.0 * b) * x + c
            if dfx == 0.0:
                break
            step = fx / dfx
            x -= step
            if abs(step) <= 1e-15 * max(1.0, abs(x)):
                break
        out.append(x)
    return out


#: Leakage (1/s) above which :func:`_leaky_margins` finds its crossovers with
#: :func:`_stiff_cubic_real_roots` (the closed form alone is exact below it, and loses the
#: crossovers to cancellation from about 1e5 1/s).
STIFF_LEAKAGE = 1.0e4


def _ideal_margins(kp: float, ki: float, g: float, p12: float, p22: float) -> Margins:
    """Margins of eq 30 for already-validated inputs (the fast path of the tuner)."""
    return Margins(*_ideal(kp, ki, g, p12, p22), g)


def _ideal(kp: float, ki: float, g: float, p12: float,
           p22: float) -> tuple[float, float, float]:
    """``(pm_deg, wg_rad_s, tdm_s)`` of :func:`_ideal_margins` (Python floats in, no object
    built: the tuner's gain search evaluates it some hundred times a window)."""
    if g == 0.0:
        # G* = (k_p s + k_i) / s^2: w^4 - k_p^2 w^2 - k_i^2 = 0
        k2 = kp * kp
        x = 0.5 * (k2 + math.sqrt(k2 * k2 + 4.0 * ki * ki))
        xs = [x]
    else:
        a = ki + g * p22
        xs = [x for x in _cubic_real_roots(-kp * kp, 2.0 * g * p12 * kp - a * a,
                                           -(g * p12) ** 2) if x > 0.0]
    best_pm = math.inf
    best_w = math.nan
    tdm = math.inf
    a = ki + g * p22
    for x in xs:
        w = math.sqrt(x)
        pm = math.atan2(kp * x - g * p12, a * w)
        if abs(pm) < abs(best_pm):
            best_pm, best_w = pm, w
        tdm = min(tdm, pm / w)
    return math.degrees(best_pm), best_w, tdm


def ideal_margins(kp: float, ki: float, gamma_alpha0: float, p12: float,
                  p22: float) -> Margins:
    """Phase margin, gain crossover and time-delay margin of ``G*`` (eqs 30-32), analytic.

    Parameters
    ----------
    kp, ki : float
        PI gains of the axis, > 0.
    gamma_alpha0 : float
        ``Gamma alpha0 >= 0`` (0 gives ``G* = (k_p s + k_i) / s^2``, the largest margin).
    p12, p22 : float
        Lyapunov entries of the axis, > 0.

    Returns
    -------
    Margins

    Notes
    -----
    The gain crossovers are the positive roots of the eq-32 cubic in ``x = w^2``,
    ``x^3 - k_p^2 x^2 + (2 g P12 k_p - (k_i + g P22)^2) x - g^2 P12^2 = 0`` (closed form);
    the phase margin at a crossover is ``atan2(k_p w^2 - g P12, (k_i + g P22) w)`` (eq 31 on
    its correct branch). If there are several crossovers the one with the smallest
    ``|phi_m|`` is reported (as python-control does), and ``tdm_s`` is the smallest
    ``phi_i / w_i``.
    """
    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    g = _non_negative("gamma_alpha0", gamma_alpha0)
    return _ideal_margins(kp, ki, g, p12, p22)


def loop_open_loop(kp: float, ki: float, gamma_alpha0: float, p12: float, p22: float,
                   leakage: float = 0.0):
    """The ideal open loop of an adaptive law with a leakage, as a python-control transfer function.

    A law whose linear equivalent over a window is ``d(u_ad)/dt = -g b' P e - lambda u_ad``
    (MRAC: ``lambda = 0``; sigma-modification, e-modification and the optimal control modification
    add a leakage) gives, on the ideal plant, ``u_ad = -g (P22 s + P12) / (s (s + lambda)) w_e``
    and the loop from ``w_e`` to ``w``::

        L(s) = [(k_p s + k_i)(s + lambda) + g (P22 s + P12)] / [s^2 (s + lambda)]

    which is eq 30's ``G*`` for ``lambda = 0``.

    Parameters
    ----------
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, > 0.
    gamma_alpha0 : float
        ``g = Gamma alpha0 >= 0``.
    leakage : float
        ``lambda >= 0`` (1/s).

    Returns
    -------
    control.TransferFunction
    """
    import control

    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    g = _non_negative("gamma_alpha0", gamma_alpha0)
    lam = _non_negative("leakage", leakage)
    if lam == 0.0:
        return ideal_open_loop(kp, ki, g, p12, p22)
    num = [kp, kp * lam + ki + g * p22, ki * lam + g * p12]
    return control.tf(num, [1.0, lam, 0.0, 0.0])


def _leaky_margins(kp: float, ki: float, g: float, p12: float, p22: float,
                   lam: float) -> Margins:
    """Margins of :func:`loop_open_loop` for validated inputs with ``lambda > 0`` (closed form).

    With ``N = n2 s^2 + n1 s + n0`` and ``D = s^2 (s + lambda)``, ``|N(jw)| = |D(jw)|`` is the
    cubic ``x^3 + (lambda^2 - n2^2) x^2 + (2 n0 n2 - n1^2) x - n0^2 = 0`` in ``x = w^2``, and the
    phase margin at a crossover is ``atan2(n1 w, n0 - n2 w^2) - atan2(w, lambda)``.
    """
    return Margins(*_leaky(kp, ki, g, p12, p22, lam), g)


@kernel
def _leaky(kp: float, ki: float, g: float, p12: float, p22: float,
           lam: float) -> tuple[float, float, float]:
    """``(pm_deg, wg_rad_s, tdm_s)`` of :func:`_leaky_margins` (as :func:`_ideal`)."""
    n2, n1, n0 = kp, kp * lam + ki + g * p22, ki * lam + g * p12
    b, c, d = lam * lam - n2 * n2, 2.0 * n0 * n2 - n1 * n1, -n0 * n0
    xs = [x for x in (_stiff_cubic_real_roots(b, c, d) if lam > STIFF_LEAKAGE
                      else _cubic_real_roots(b, c, d)) if x > 0.0]
    best_pm, best_w, tdm = math.inf, math.nan, math.inf
    for x in xs:
        w = math.sqrt(x)
        pm = math.atan2(n1 * w, n0 - n2 * x) - math.atan2(w, lam)
        pm = (pm + math.pi) % (2.0 * math.pi) - math.pi
        if abs(pm) < abs(best_pm):
            best_pm, best_w = pm, w
        tdm = min(tdm, pm / w)
    return math.degrees(best_pm), best_w, tdm


def loop_margins(kp: float, ki: float, gamma_alpha0: float, p12: float, p22: float,
                 leakage: float = 0.0) -> Margins:
    """Phase margin, crossover and time-delay margin of :func:`loop_open_loop`, analytic.

    ``leakage = 0`` is :func:`ideal_margins` (eq 30) exactly.

    Parameters
    ----------
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, > 0.
    gamma_alpha0 : float
        ``g = Gamma alpha0 >= 0``.
    leakage : float
        ``lambda >= 0`` (1/s).

    Returns
    -------
    Margins
        As :func:`ideal_margins`: the crossover with the smallest ``|phi_m|``, and the smallest
        ``phi_i / w_i`` as ``tdm_s``.
    """
    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    g = _non_negative("gamma_alpha0", gamma_alpha0)
    lam = _non_negative("leakage", leakage)
    if lam == 0.0:
        return _ideal_margins(kp, ki, g, p12, p22)
    return _leaky_margins(kp, ki, g, p12, p22, lam)


def max_phase_margin(kp: float, ki: float, p12: float, p22: float) -> Margins:
    """The largest phase margin reachable by adjusting ``Gamma``: the ``Gamma alpha0 -> 0`` limit.

    Parameters
    ----------
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, all > 0. (``P12`` and ``P22`` drop out of the
        limit, ``G* -> (k_p s + k_i) / s^2``; they are checked for consistency.)

    Returns
    -------
    Margins
        ``phi_max = atan(k_p w_0 / k_i)`` with ``w_0^2 = (k_p^2 + sqrt(k_p^4 + 4 k_i^2)) / 2``,
        and ``gamma_alpha0 = 0``.
    """
    return ideal_margins(kp, ki, 0.0, p12, p22)


def _gains_text(kp: float, ki: float, p12: float, p22: float) -> str:
    return f"k_p = {kp:.6g}, k_i = {ki:.6g}, P12 = {p12:.6g}, P22 = {p22:.6g}"


def solve_gamma_alpha0(target_pm_deg: float, kp: float, ki: float, p12: float,
                       p22: float) -> Margins:
    """The ``Gamma alpha0`` at which ``G*`` has a given phase margin (eqs 31-32 solved together).

    Parameters
    ----------
    target_pm_deg : float
        Desired phase margin (deg), ``0 < target <= max_phase_margin(...)``.
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, all > 0.

    Returns
    -------
    Margins
        Margins at the solution; ``gamma_alpha0`` is the answer, ``wg_rad_s`` its crossover.

    Raises
    ------
    UnreachableMarginError
        If the target is not positive or exceeds the largest reachable margin (the message
        names the target, the limit and the gains), or if, for unusual gains with several gain
        crossovers, another crossover has the smaller margin at the solution.

    Notes
    -----
    Eliminating ``g`` leaves ``f(w) = P22 sin(phi) w^3 + (P12 cos(phi) - P22 k_p) w^2
    - k_i P12`` with one positive root, found by Brent's method (:func:`gtm_adaptive.roots.brentq`,
    scipy's ``brentq`` to the last bit, without importing scipy) on the bracket
    documented in the module docstring; then ``g = (w^2 cos(phi) - k_i) / P22``. The solution is
    unique and needs no initial guess; the cost is some 20 microseconds.
    """
    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    limit = _ideal_margins(kp, ki, 0.0, p12, p22)
    try:
        target = float(target_pm_deg)
    except (TypeError, ValueError):
        raise UnreachableMarginError(
            f"target phase margin must be a number of degrees, got {target_pm_deg!r}; "
            f"allowed: 0 < target <= {limit.pm_deg:.2f} deg for "
            f"{_gains_text(kp, ki, p12, p22)}") from None
    if not (math.isfinite(target) and target > 0.0):
        raise UnreachableMarginError(
            f"target phase margin {target_pm_deg!r} deg is not positive; allowed: "
            f"0 < target <= {limit.pm_deg:.2f} deg for {_gains_text(kp, ki, p12, p22)}")
    if target > limit.pm_deg:
        raise UnreachableMarginError(
            f"target phase margin {target:g} deg is above the largest reachable margin "
            f"{limit.pm_deg:.2f} deg (the Gamma*alpha0 -> 0 limit) for "
            f"{_gains_text(kp, ki, p12, p22)}; ask for at most {limit.pm_deg:.2f} deg")
    if target == limit.pm_deg:
        return limit
    phi = math.radians(target)
    s, c = math.sin(phi), math.cos(phi)
    a3 = p22 * s
    a2 = p12 * c - p22 * kp
    a0 = -ki * p12

    def f(w: float) -> float:
        return (a3 * w + a2) * w * w + a0

    w_lo = math.sqrt(ki / c)
    w_hi = 2.0 * max(1.0, w_lo, (abs(a2) - a0) / a3)
    f_lo = f(w_lo)
    if f_lo > 0.0:  # only by rounding when the target is within ~1e-12 deg of the limit
        return limit
    w = w_lo if f_lo == 0.0 else brentq(f, w_lo, w_hi, xtol=1e-13, rtol=4.0 * 2.0**-52)
    g = max(0.0, (w * w * c - ki) / p22)
    m = _ideal_margins(kp, ki, g, p12, p22)
    if abs(m.pm_deg - target) > 1e-6:
        raise UnreachableMarginError(
            f"target phase margin {target:g} deg: at Gamma*alpha0 = {g:.6g} the crossover at "
            f"{w:.4g} rad/s has that margin but another crossover has {m.pm_deg:.2f} deg "
            f"({_gains_text(kp, ki, p12, p22)}); choose PI gains with a single gain crossover")
    return m


def margins_table(kp: float, ki: float, p12: float, p22: float, gammas,
                  alpha0: float | None = None) -> list[dict]:
    """Rows of the paper's Fig 2: phase and time-delay margins against Gamma or Gamma alpha0.

    Parameters
    ----------
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis, all > 0.
    gammas : iterable of float
        Adaptive gains ``Gamma`` (when ``alpha0`` is given) or products ``Gamma alpha0``
        (when it is None), each >= 0.
    alpha0 : float or None
        Window mean of ``beta' beta`` (> 0), or None to tabulate against ``Gamma alpha0``.

    Returns
    -------
    list of dict
        One row per entry: ``gamma_alpha0``, ``pm_deg``, ``tdm_s``, ``wg_rad_s``, and with
        ``alpha0`` given also ``gamma`` and ``alpha0``.
    """
    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    a0 = None if alpha0 is None else _positive("alpha0", alpha0)
    rows = []
    for value in gammas:
        v = _non_negative("gamma" if a0 is not None else "gamma_alpha0", value)
        g = v if a0 is None else v * a0
        m = _ideal_margins(kp, ki, g, p12, p22)
        row: dict = {}
        if a0 is not None:
            row["gamma"] = v
            row["alpha0"] = a0
        row.update(gamma_alpha0=g, pm_deg=m.pm_deg, tdm_s=m.tdm_s, wg_rad_s=m.wg_rad_s)
        rows.append(row)
    return rows


def gamma_alpha0_on_phase_curve(phi_deg: float, w, kp: float, ki: float, p12: float,
                                p22: float) -> np.ndarray:
    """``Gamma alpha0`` at which eq 31 gives phase margin ``phi`` at frequency ``w`` (Fig 4).

    Parameters
    ----------
    phi_deg : float
        Phase margin (deg), in (0, 90).
    w : array_like
        Frequencies (rad/s), > 0.
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis.

    Returns
    -------
    ndarray
        ``w (k_p w - k_i tan phi) / (P12 + P22 w tan phi)``; negative values mean no
        ``Gamma alpha0 >= 0`` gives that phase at that frequency.
    """
    t = math.tan(math.radians(float(phi_deg)))
    w = np.asarray(w, dtype=float)
    return w * (kp * w - ki * t) / (p12 + p22 * w * t)


def gamma_alpha0_on_unit_gain_curve(w, kp: float, ki: float, p12: float,
                                    p22: float) -> np.ndarray:
    """``Gamma alpha0 >= 0`` at which ``|G*(j w)| = 1`` (eq 32 corrected to match eq 30; Fig 4).

    Parameters
    ----------
    w : array_like
        Frequencies (rad/s), > 0.
    kp, ki, p12, p22 : float
        PI gains and Lyapunov entries of the axis.

    Returns
    -------
    ndarray
        The largest real root ``g`` of
        ``(P12^2 + P22^2 x) g^2 + 2 x (k_i P22 - k_p P12) g + x (k_p^2 x + k_i^2 - x^2) = 0``
        (``x = w^2``), nan where it has no non-negative root.
    """
    x = np.asarray(w, dtype=float) ** 2
    a = p12 * p12 + p22 * p22 * x
    b = 2.0 * x * (ki * p22 - kp * p12)
    c = x * (kp * kp * x + ki * ki - x * x)
    disc = b * b - 4.0 * a * c
    with np.errstate(invalid="ignore"):
        g = (-b + np.sqrt(disc)) / (2.0 * a)
    return np.where((disc >= 0.0) & (g >= 0.0), g, np.nan)
