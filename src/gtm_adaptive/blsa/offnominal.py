"""The off-nominal open loop (eq 29) of the damaged aircraft, and the margins python-control
finds for a loop (the tests' cross-check of the analytic ones; see :mod:`gtm_adaptive.blsa`)."""

from __future__ import annotations

import math

from gtm_adaptive.blsa.loops import (
    BLSAError,
    Margins,
    _check_loop,
    _non_negative,
    ideal_margins,
    ideal_open_loop,
)

__all__ = ["crosscheck_with_control", "offnominal_margins", "offnominal_open_loop"]


# --------------------------------------------------------------------------------------------
# off-nominal open loop (eq 29)


def offnominal_open_loop(kp: float, ki: float, gamma_alpha0: float, p12: float, p22: float,
                         a_true: float, b_true: float, a_nom: float, b_nom: float):
    """The off-nominal open loop ``G(s)`` of eq 29 for one axis.

    Parameters
    ----------
    kp, ki : float
        PI gains of the axis, > 0.
    gamma_alpha0 : float
        ``Gamma alpha0 >= 0``.
    p12, p22 : float
        Lyapunov entries of the axis, > 0.
    a_true, b_true : float
        The axis' rate damping ``A1[j, j]`` (1/s) and control power ``B[j, j]`` (rad/s^2 per
        rad) of the true (damaged) aircraft's linearization.
    a_nom, b_nom : float
        The same entries of the nominal model the dynamic inversion uses (``b_nom != 0``).

    Returns
    -------
    control.TransferFunction
        ``r (k_p s^2 + (k_i + g P22) s + g P12) / (s^3 + (r a* - a) s^2)``, ``r = b / b*``
        (for ``g = 0`` the common factor ``s`` is cancelled).

    Notes
    -----
    Derivation for one axis (cross-axis terms and the trim terms ``A2 sigma`` are constant or
    outside the loop and drop out of the loop transfer function). The aircraft is
    ``w' = a w + b delta``; the dynamic inversion on the nominal model is
    ``delta = (w'_d - a* w) / b*`` (eq 23), with the desired acceleration
    ``w'_d = w'_m + u_e - u_ad`` (eq 22), ``u_e = (k_p + k_i / s) w_e`` (eq 21). The BLSA bound of
    the adaptive law, eq 27, ``s u_ad = -g b' P e = -g (P12 / s + P22) w_e`` (``e`` holds the
    integral of ``w_e``) gives ``u_ad = -g (P22 s + P12) / s^2 w_e``; eq 28 prints one power of
    ``s`` fewer, but only ``1/s^2`` reproduces eq 30. Hence

        ``(s - a + r a*) w = r w'_m + r (k_p s^2 + (k_i + g P22) s + g P12) / s^2 w_e``.

    The reference acceleration ``w'_m`` is an exogenous input; the loop from ``w_e`` to ``w``
    is the transfer function returned above, which is eq 29 with ``B B*^-1 -> r`` and
    ``B B*^-1 A1* - A1 -> r a* - a``. With the true plant equal to the nominal one (``r = 1``,
    ``a = a*``) it reduces to ``G*`` of eq 30.
    """
    import control

    kp, ki, p12, p22 = _check_loop(kp, ki, p12, p22)
    g = _non_negative("gamma_alpha0", gamma_alpha0)
    vals = {"a_true": a_true, "b_true": b_true, "a_nom": a_nom, "b_nom": b_nom}
    for name, v in vals.items():
        if not math.isfinite(float(v)):
            raise BLSAError(f"{name} must be a finite number, got {v!r}")
    if float(b_nom) == 0.0:
        raise BLSAError("b_nom (nominal control power) must be non-zero for the inversion")
    r = float(b_true) / float(b_nom)
    pole = r * float(a_nom) - float(a_true)
    if g == 0.0:
        return control.tf([r * kp, r * ki], [1.0, pole, 0.0])
    return control.tf([r * kp, r * (ki + g * p22), r * g * p12], [1.0, pole, 0.0, 0.0])


def _margins_from_control(loop, g: float) -> Margins:
    import control

    _gm, pm, _sm, _wpc, wgc, _wms = control.stability_margins(loop)
    pm = float(pm)
    wgc = float(wgc)
    if not (math.isfinite(pm) and math.isfinite(wgc)) or wgc <= 0.0:
        return Margins(math.inf, math.nan, math.inf, g)
    return Margins(pm, wgc, math.radians(pm) / wgc, g)


def offnominal_margins(kp: float, ki: float, gamma_alpha0: float, p12: float, p22: float,
                       a_true: float, b_true: float, a_nom: float, b_nom: float) -> Margins:
    """Margins of the off-nominal open loop of eq 29 (numerical, python-control).

    Parameters
    ----------
    kp, ki, gamma_alpha0, p12, p22, a_true, b_true, a_nom, b_nom : float
        As for :func:`offnominal_open_loop`.

    Returns
    -------
    Margins
        From ``control.stability_margins`` (the crossover with the smallest ``|phi_m|``);
        ``tdm_s = phi_m / w_g`` (negative when the loop is unstable without delay). Without a
        gain crossover ``pm_deg`` and ``tdm_s`` are ``inf`` and ``wg_rad_s`` is nan.
    """
    loop = offnominal_open_loop(kp, ki, gamma_alpha0, p12, p22, a_true, b_true, a_nom, b_nom)
    return _margins_from_control(loop, float(gamma_alpha0))


def crosscheck_with_control(kp: float, ki: float, gamma_alpha0: float, p12: float,
                            p22: float) -> tuple[Margins, Margins]:
    """The analytic margins of ``G*`` beside python-control's ``stability_margins`` of it.

    Parameters
    ----------
    kp, ki, gamma_alpha0, p12, p22 : float
        As for :func:`ideal_margins`.

    Returns
    -------
    analytic, numerical : Margins
    """
    analytic = ideal_margins(kp, ki, gamma_alpha0, p12, p22)
    numerical = _margins_from_control(ideal_open_loop(kp, ki, gamma_alpha0, p12, p22),
                                      float(gamma_alpha0))
    return analytic, numerical
