"""The BLSA of the L1 adaptive element: its loop ``L0(s)`` through the filter ``C(s)`` and its
margins, analytic (see :mod:`gtm_adaptive.blsa`)."""

from __future__ import annotations

import math

from gtm_adaptive.blsa.loops import (
    Margins,
    _cubic_real_roots,
    _ideal_margins,
    _non_negative,
    _positive,
)
from gtm_adaptive.jit import kernel

__all__ = ["l1_margins", "l1_open_loop"]


def l1_open_loop(kp: float, ki: float, omega_c: float):
    """The loop ``L0(s)`` of an L1 adaptive element with the filter ``C(s) = omega_c / (s +
    omega_c)`` on the PI loop of one axis, as a python-control transfer function.

    Derivation (the fast-adaptation limit of :mod:`gtm_adaptive.fcc.laws.l1`). The plant seen
    through the inversion is ``s omega = u + d`` (``u`` the applied acceleration, ``d`` the
    uncertainty); the FCC commands ``v = omega_m_dot + K(s) omega_e - u_ad`` with
    ``K(s) = k_p + k_i / s``. With fast adaptation the estimate is the whole mismatch between the
    rate and the prediction, ``sigma_hat = s omega - v``, and ``u_ad = C(s) sigma_hat``. Broken
    at the plant input (``omega = u / s`` without the exogenous signals), the controller gives
    ``v (1 - C) = -(K + C s) omega``, so the loop gain is::

        L0(s) = (K(s) + C(s) s) / (s (1 - C(s)))
              = [(k_p s + k_i)(s + omega_c) + omega_c s^2] / s^3
              = [(k_p + omega_c) s^2 + (k_i + k_p omega_c) s + k_i omega_c] / s^3

    ``omega_c -> 0`` leaves the PI loop ``(k_p s + k_i) / s^2`` (the limit of eq 30); as
    ``omega_c`` grows the gain crossover moves up with it and the time-delay margin falls to
    zero while the phase margin tends to 90 deg. The time-delay margin of the L1 closed loop is
    bounded below by that of ``L0`` (Cao and Hovakimyan, "Stability margins of L1 adaptive
    control architecture", IEEE TAC 55(2), 2010; Hovakimyan and Cao, *L1 Adaptive Control
    Theory*, SIAM 2010, §2.2).

    Parameters
    ----------
    kp, ki : float
        PI gains of the axis, > 0.
    omega_c : float
        Filter bandwidth (rad/s), >= 0.

    Returns
    -------
    control.TransferFunction
    """
    import control

    kp = _positive("kp", kp)
    ki = _positive("ki", ki)
    wc = _non_negative("omega_c", omega_c)
    if wc == 0.0:
        return control.tf([kp, ki], [1.0, 0.0, 0.0])
    return control.tf([kp + wc, ki + kp * wc, ki * wc], [1.0, 0.0, 0.0, 0.0])


def _cubic_loop_margins(n2: float, n1: float, n0: float, g: float) -> Margins:
    """Margins of ``(n2 s^2 + n1 s + n0) / s^3`` (``n0 > 0``): the crossovers are the positive
    roots of ``x^3 - n2^2 x^2 + (2 n0 n2 - n1^2) x - n0^2 = 0`` (``x = w^2``), the phase margin
    at one ``atan2(n2 w^2 - n0, n1 w)``; as :func:`ideal_margins` for several."""
    return Margins(*_cubic_loop(n2, n1, n0), g)


@kernel
def _cubic_loop(n2: float, n1: float, n0: float) -> tuple[float, float, float]:
    """``(pm_deg, wg_rad_s, tdm_s)`` of :func:`_cubic_loop_margins` (a kernel, which the L1
    tuner's search runs compiled)."""
    xs = [x for x in _cubic_real_roots(-n2 * n2, 2.0 * n0 * n2 - n1 * n1, -n0 * n0) if x > 0.0]
    best_pm, best_w, tdm = math.inf, math.nan, math.inf
    for x in xs:
        w = math.sqrt(x)
        pm = math.atan2(n2 * x - n0, n1 * w)
        if abs(pm) < abs(best_pm):
            best_pm, best_w = pm, w
        tdm = min(tdm, pm / w)
    return math.degrees(best_pm), best_w, tdm


def l1_margins(kp: float, ki: float, omega_c: float) -> Margins:
    """Phase margin, crossover and time-delay margin of :func:`l1_open_loop`, analytic.

    Parameters
    ----------
    kp, ki : float
        PI gains of the axis, > 0.
    omega_c : float
        Filter bandwidth (rad/s), >= 0 (0: the PI loop alone).

    Returns
    -------
    Margins
        ``gamma_alpha0`` holds ``omega_c``.
    """
    kp = _positive("kp", kp)
    ki = _positive("ki", ki)
    wc = _non_negative("omega_c", omega_c)
    if wc == 0.0:
        m = _ideal_margins(kp, ki, 0.0, 1.0, 1.0)
        return Margins(m.pm_deg, m.wg_rad_s, m.tdm_s, 0.0)
    return _cubic_loop_margins(kp + wc, ki + kp * wc, ki * wc, wc)
