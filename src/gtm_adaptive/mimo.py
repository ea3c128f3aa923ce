"""Three-axis margins of the BLSA loop, broken at the surface commands (beyond the paper).

The paper analyses one axis at a time (eqs 29-32) and leaves multivariable margins to future
work. Here the three axes are taken together, with the BLSA bound of the adaptive law (eq 27) on
each axis and the aircraft's linear rate model (eq 18) as the plant::

    plant       omega = (s I - A1)^-1 B A(s) delta          A(s) = w_a / (s + w_a) or 1
    controller  delta = B*^-1 (nu - A1* omega),   nu = -diag(c_j(s)) omega
                c_j(s) = k_p,j + k_i,j / s + g_j (P22,j s + P12,j) / (s (s + lambda_j))

(``g_j, lambda_j``: the adaptive law's linear equivalent on axis ``j``,
:class:`gtm_adaptive.fcc.laws.base.LinearEquivalent`; MRAC's eq 27 has ``lambda = 0``).

(``omega_e = -omega`` for the loop; the reference and trim terms are inputs outside it). The
return ratio at the plant input is ``L(s) = -K(s) P(s)`` with ``delta = K omega``. The transport
delay of the simulation sits exactly there, in all three channels at once, so:

* **uniform delay margin**: the smallest ``tau`` with ``det(I + L(jw) e^(-j w tau)) = 0``, i.e.
  the smallest ``(pi + arg lambda) / w`` over the frequencies where an eigenvalue ``lambda`` of
  ``L(jw)`` has unit magnitude (the eigen-loci; exact for a delay common to the channels, given a
  stable loop without delay, which :func:`closed_loop_poles` checks: an unstable loop has margin
  0). A sample-and-hold of step ``T`` is counted as ``T/2`` more delay.
* **singular-value (disk) margins**: with ``a = min_w sigma_min(I + L(jw))``, the loop stays
  stable under simultaneous, independent gain changes in ``[1/(1+a), 1/(1-a)]`` or phase changes
  up to ``+-2 asin(a/2)`` in every channel (the multiloop margins of Lehtomaki et al.).

With the nominal model as the plant and no actuator (``A = 1``) the inversion cancels it and each
eigenvalue of ``L`` is one axis' loop as seen at the plant input. That is not G* (eq 30), which
is cut after the inversion: the uniform delay margin here also counts the inversion's own delayed
feedback ``A1* omega(t - tau)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq


class MIMOError(ValueError):
    """An input of the three-axis analysis it does not take (a gain, a law without a linear
    equivalent); the message names it and what is allowed. The command line reports it as bad
    input (exit code 2)."""


#: Frequency grid of the eigen-loci and singular-value scans (rad/s).
DEFAULT_GRID = np.logspace(-2, 3, 6000)


@dataclass(frozen=True)
class MimoMargins:
    """Three-axis margins of the BLSA loop at the plant input.

    Attributes
    ----------
    tdm_s : float
        Uniform delay margin (s), the sample-and-hold's ``T/2`` deducted; 0 if the loop is
        unstable without delay, ``inf`` if no eigenvalue crosses the unit circle.
    w_c_rad_s : float
        Frequency of that crossing (rad/s).
    sv_alpha : float
        ``min_w sigma_min(I + L(jw))``.
    sv_gm_low, sv_gm_high : float
        Simultaneous gain margin factors ``1/(1+a)`` and ``1/(1-a)`` (``inf`` if ``a >= 1``).
    sv_pm_deg : float
        Simultaneous phase margin ``2 asin(a/2)`` (deg).
    """

    tdm_s: float
    w_c_rad_s: float
    sv_alpha: float
    sv_gm_low: float
    sv_gm_high: float
    sv_pm_deg: float

    def as_dict(self) -> dict:
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                for k, v in self.__dict__.items()}


def scenario_margins(scenario, gamma_alpha0: float, *, damaged: bool = False,
                     lags: bool = False, alpha0: float | None = None) -> MimoMargins:
    """:func:`mimo_margins` of a scenario's loop: its three axes' gains, the inversion on the
    undamaged model, the plant undamaged (the ideal plant) or ``damaged`` (the scenario's damage
    case at its severity), and with ``lags`` the scenario's actuators and sample-and-hold.

    The adaptive law is the scenario's, taken as its linear equivalent at ``Gamma alpha0 =
    gamma_alpha0`` on every axis (the one scalar Gamma), over a window with ``alpha0`` (default
    ``adaptation.basis_scale**2``, the bias neuron's share, for laws whose leakage depends on
    it)."""
    from gtm_adaptive.assembly import damaged_model, fcc_parameters, nominal_model
    from gtm_adaptive.fcc.laws import law_module, law_names
    from gtm_adaptive.fcc.loop import LoopConstants

    nominal = nominal_model(scenario)
    plant = damaged_model(scenario) if damaged else nominal
    extra = ({"actuator_bandwidth_rad_s": float(scenario.aircraft.actuator_bandwidth_rad_s),
              "hold_s": scenario.dt_s} if lags else {})
    params = fcc_parameters(scenario)
    loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
    a0 = float(alpha0) if alpha0 is not None else params.basis_scale ** 2
    module = law_module(params.law)
    if not hasattr(module, "LAW"):
        raise MIMOError(
            f"adaptation.law = {params.law!r}: the three-axis margins take a law of the MRAC "
            "family as its linear equivalent (eq 27 with a leakage); this law is an FCC of "
            "another structure (allowed: " + ", ".join(
                n for n in law_names() if hasattr(law_module(n), "LAW")) + ")")
    law = module.LAW(7, loops, [0.0] * 3, params.dt, params.weight_limit,
                     dict(params.law_settings))
    leakage = [law.linear_equivalent(j, gamma_alpha0 / a0, a0).leakage for j in range(3)]
    return mimo_margins(plant, nominal, gamma_alpha0=gamma_alpha0, leakage=leakage,
                        **loops.keywords(), **extra)


def controller_gains(kp, ki, p12, p22, gamma_alpha0):
    """The per-axis gains as arrays of shape (3,), checked."""
    arrays = []
    for name, v in (("kp", kp), ("ki", ki), ("p12", p12), ("p22", p22),
                    ("gamma_alpha0", gamma_alpha0)):
        a = np.broadcast_to(np.asarray(v, dtype=float), (3,)).copy()
        if not np.all(np.isfinite(a)) or np.any(a < 0) or (name != "gamma_alpha0"
                                                            and np.any(a == 0)):
            raise MIMOError(f"{name} must be {'>= 0' if name == 'gamma_alpha0' else '> 0'} "
                            f"and finite on every axis, got {a.tolist()}")
        arrays.append(a)
    return arrays


def return_ratio(w, plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                 actuator_bandwidth_rad_s: float | None = None, leakage=0.0) -> np.ndarray:
    """``L(jw)`` at the plant input, shape ``(len(w), 3, 3)``.

    Parameters
    ----------
    w : array_like
        Frequencies (rad/s), > 0.
    plant, nominal : RateModel
        The aircraft flown (``A1``, ``B``) and the model the inversion uses.
    kp, ki, p12, p22, gamma_alpha0 : float or array_like of 3
        PI gains, Lyapunov entries and ``Gamma alpha0`` per axis [p, q, r].
    actuator_bandwidth_rad_s : float, optional
        First-order actuators in front of the plant (none if omitted).
    leakage : float or array_like of 3
        The adaptive law's leakage ``lambda`` per axis (0: MRAC).
    """
    w = np.asarray(w, dtype=float)
    return return_ratio_at(1j * w, plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                           actuator_bandwidth_rad_s, leakage)


def return_ratio_at(s, plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                    actuator_bandwidth_rad_s: float | None = None, leakage=0.0) -> np.ndarray:
    """``L(s)`` at complex points ``s``, shape ``(len(s), 3, 3)``; see :func:`return_ratio`."""
    kp, ki, p12, p22, g = controller_gains(kp, ki, p12, p22, gamma_alpha0)
    lam = _leakage(leakage)
    s_pts = np.asarray(s, dtype=complex)
    a1, b = np.asarray(plant.A1, float), np.asarray(plant.B, float)
    a1n, bn_inv = np.asarray(nominal.A1, float), np.linalg.inv(np.asarray(nominal.B, float))
    s = s_pts[:, None, None]
    p = np.linalg.solve(s * np.eye(3) - a1, np.broadcast_to(b, (s_pts.size, 3, 3)))
    if actuator_bandwidth_rad_s is not None:
        p = p * (actuator_bandwidth_rad_s / (s + actuator_bandwidth_rad_s))
    s1 = s[:, :, 0]
    c = kp + ki / s1 + g * (p22 * s1 + p12) / (s1 * (s1 + lam))   # (n, 3)
    k_ctl = bn_inv @ (-(c[:, :, None] * np.eye(3)) - a1n)        # delta = K omega
    return -k_ctl @ p


def closed_loop_poles(plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                      actuator_bandwidth_rad_s: float | None = None, leakage=0.0) -> np.ndarray:
    """Poles of the loop without delay, from its state-space form.

    States ``omega``, the actuators (if any), the PI integral ``z`` (``z' = omega_e = -omega``)
    and ``u_ad`` (``u_ad' = -g (P12 z + P22 omega_e) - lambda u_ad``, eq 27 with the law's
    leakage); ``delta = B*^-1 (K_i z - K_p omega - u_ad - A1* omega)``.
    """
    kp, ki, p12, p22, g = controller_gains(kp, ki, p12, p22, gamma_alpha0)
    lam = _leakage(leakage)
    a1, b = np.asarray(plant.A1, float), np.asarray(plant.B, float)
    a1n, bn_inv = np.asarray(nominal.A1, float), np.linalg.inv(np.asarray(nominal.B, float))
    eye, zero = np.eye(3), np.zeros((3, 3))
    sel = eye[g > 0]                 # u_ad states of the adapting axes only (g = 0: no state)
    m = sel.shape[0]
    zm, zmt = np.zeros((m, 3)), np.zeros((3, m))
    zmm = -np.diag(lam[g > 0])       # the leakage of the adapting axes
    # delta = D_w omega + D_z z + D_u v, u_ad = sel' v
    d_w, d_z, d_u = bn_inv @ (-np.diag(kp) - a1n), bn_inv @ np.diag(ki), -bn_inv @ sel.T
    v_w, v_z = sel @ np.diag(g * p22), -sel @ np.diag(g * p12)
    if actuator_bandwidth_rad_s is None:
        rows = [[a1 + b @ d_w, b @ d_z, b @ d_u], [-eye, zero, zmt], [v_w, v_z, zmm]]
    else:
        w_a = float(actuator_bandwidth_rad_s)
        rows = [[a1, b, zero, zmt],
                [w_a * d_w, -w_a * eye, w_a * d_z, w_a * d_u],
                [-eye, zero, zero, zmt],
                [v_w, zm, v_z, zmm]]
    return np.linalg.eigvals(np.block(rows))


def _leakage(leakage) -> np.ndarray:
    lam = np.broadcast_to(np.asarray(leakage, dtype=float), (3,)).copy()
    if not np.all(np.isfinite(lam)) or np.any(lam < 0):
        raise MIMOError(f"leakage must be >= 0 and finite on every axis, got {lam.tolist()}")
    return lam


def _sorted_eigs(m: np.ndarray) -> np.ndarray:
    """Eigenvalues of each matrix of a stack, sorted by magnitude (continuous in w)."""
    ev = np.linalg.eigvals(m)
    return np.take_along_axis(ev, np.argsort(np.abs(ev), axis=-1), axis=-1)


def uniform_delay_margin(loop, w) -> tuple[float, float]:
    """Smallest delay common to all channels that destabilises ``loop`` (eigen-loci).

    Parameters
    ----------
    loop : callable
        ``loop(w_array) -> L(jw)`` of shape ``(n, 3, 3)``.
    w : array_like
        Scan grid (rad/s); each crossing found on it is refined by ``brentq``.

    Returns
    -------
    tau_s, w_c : float
        The margin and its crossing frequency (``inf``, nan without a crossing).
    """
    w = np.asarray(w, dtype=float)
    ev = _sorted_eigs(loop(w))
    mag = np.abs(ev) - 1.0
    best, w_best = math.inf, math.nan
    for rank in range(ev.shape[1]):
        f = mag[:, rank]
        for k in np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) <= 0)[0]:
            def h(x, rank=rank):
                return float(np.abs(_sorted_eigs(loop(np.array([x]))[0])[rank]) - 1.0)
            wc = w[k] if f[k] == 0 else brentq(h, w[k], w[k + 1], xtol=1e-12)
            lam = _sorted_eigs(loop(np.array([wc]))[0])[rank]
            tau = ((np.angle(lam) + math.pi) % (2.0 * math.pi)) / wc
            if tau < best:
                best, w_best = float(tau), float(wc)
    return best, w_best


def singular_value_margins(l_jw: np.ndarray) -> tuple[float, float, float, float]:
    """``(a, gm_low, gm_high, pm_deg)`` from ``a = min sigma_min(I + L)`` over the grid."""
    eye = np.eye(l_jw.shape[1])
    a = float(np.min(np.linalg.svd(eye + l_jw, compute_uv=False)[:, -1]))
    gm_low = 1.0 / (1.0 + a)
    gm_high = 1.0 / (1.0 - a) if a < 1.0 else math.inf
    pm = math.degrees(2.0 * math.asin(min(a, 2.0) / 2.0))
    return a, gm_low, gm_high, pm


def mimo_margins(plant, nominal, kp, ki, p12, p22, gamma_alpha0, *,
                 actuator_bandwidth_rad_s: float | None = None, hold_s: float = 0.0,
                 w=None, leakage=0.0) -> MimoMargins:
    """Uniform delay margin and singular-value margins of the three-axis BLSA loop.

    Parameters
    ----------
    plant, nominal : RateModel
        The aircraft flown and the inversion's model (the same for the ideal plant).
    kp, ki, p12, p22, gamma_alpha0 : float or array_like of 3
        Per-axis gains [p, q, r]; a scalar ``Gamma alpha0`` is the paper's one scalar Gamma.
    actuator_bandwidth_rad_s : float, optional
        First-order actuators (none if omitted).
    hold_s : float
        Sample-and-hold step ``T``; ``T/2`` is deducted from the delay margin.
    w : array_like, optional
        Scan grid (default :data:`DEFAULT_GRID`).
    leakage : float or array_like of 3
        The adaptive law's leakage per axis (0: MRAC).

    Returns
    -------
    MimoMargins
    """
    grid = DEFAULT_GRID if w is None else np.asarray(w, dtype=float)

    def loop(x):
        return return_ratio(x, plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                            actuator_bandwidth_rad_s, leakage)

    a, lo, hi, pm = singular_value_margins(loop(grid))
    poles = closed_loop_poles(plant, nominal, kp, ki, p12, p22, gamma_alpha0,
                              actuator_bandwidth_rad_s, leakage)
    if np.max(poles.real) >= 0.0:
        return MimoMargins(0.0, math.nan, a, lo, hi, pm)
    tau, wc = uniform_delay_margin(loop, grid)
    return MimoMargins(max(0.0, tau - 0.5 * hold_s), wc, a, lo, hi, pm)
