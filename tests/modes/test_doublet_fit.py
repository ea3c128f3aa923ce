"""The linear model against the nonlinear aircraft: the modes fitted to small doublets on JSBSim
(``linearize --full --compare --fit``), and the fit itself on a known response."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.modes.doublet import (
    FITS,
    Doublet,
    euler_shift,
    fit_check,
    fit_exponentials,
    respond,
)
from gtm_adaptive.plant import FlightCondition

CONDITION = FlightCondition(15000.0, 0.6)


def test_the_fit_recovers_known_modes():
    t = np.arange(0.0, 20.0, 1.0 / 30.0)
    lam, real = complex(-0.18, 1.6), -1.8
    y = np.column_stack([
        np.exp(lam.real * t) * np.cos(lam.imag * t + 0.3) + 0.5 * np.exp(real * t) + 0.01 * t,
        0.2 * np.exp(lam.real * t) * np.sin(lam.imag * t) - np.exp(real * t)])
    f = fit_exponentials(t, y, 1, 1, (np.linspace(-1, -0.05, 6), np.linspace(0.5, 3, 6),
                                      (-0.5, -2.0)))
    assert f.oscillatory[0] == pytest.approx(lam, abs=1e-6)
    assert f.real[0] == pytest.approx(real, abs=1e-5)
    assert f.residual < 1e-8


def test_the_doublet_starts_and_ends_where_it_says():
    d = Doublet("rudder", 2.0, half_period_s=0.5, start_s=1.0)
    u = d.command_rad(np.array([0.99, 1.0, 1.49, 1.5, 1.99, 2.0]))
    a = math.radians(2.0)
    np.testing.assert_allclose(u, [0.0, a, a, -a, -a, 0.0])
    assert d.end_s == 2.0


def test_euler_step_shift_of_an_oscillation():
    # forward Euler: ln(1 + lambda dt) / dt - lambda, to second order in dt
    lam, dt = complex(-0.1773, 1.6088), 1.0 / 120.0
    exact = (np.log(1 + lam * dt) / dt - lam).real
    assert euler_shift(lam, dt) == pytest.approx(exact, rel=1e-2)


@pytest.mark.slow
def test_modes_fitted_to_the_nonlinear_aircraft_agree_with_the_linear_model():
    """Undamaged, 15,000 ft, Mach 0.6. At the flights' 120 Hz every figure is within 5 % of the
    linear model but the Dutch roll's damping, which JSBSim's rectangular Euler step reduces
    by the amount the step predicts; at 480 Hz that one is within 5 % too."""
    coarse = {f["mode"]: f for f in fit_check(CONDITION, dt=1.0 / 120.0)}
    fine = {f["mode"]: f for f in fit_check(
        CONDITION, dt=1.0 / 480.0, plans=tuple(p for p in FITS if p.mode != "phugoid"))}
    assert set(coarse) == {"short_period", "phugoid", "dutch_roll", "roll"}
    for mode, f in coarse.items():
        for key, err in f["error"].items():
            if (mode, key) != ("dutch_roll", "zeta"):
                assert abs(err) < 0.05, (mode, key, err)
        assert f["residual"] < 0.01, mode
    for mode, f in fine.items():
        for key, err in f["error"].items():
            assert abs(err) < 0.05, (mode, key, err)
    dr = coarse["dutch_roll"]
    zeta, wn = dr["linear"]["zeta"], dr["linear"]["wn_rad_s"]
    lam = complex(-zeta * wn, wn * math.sqrt(1 - zeta ** 2))
    predicted = -(lam.real + euler_shift(lam, 1.0 / 120.0)) / wn
    assert dr["fitted"]["zeta"] == pytest.approx(predicted, rel=0.01)
    assert abs(fine["dutch_roll"]["error"]["zeta"]) < abs(dr["error"]["zeta"]) / 3


@pytest.mark.slow
def test_the_linear_model_flies_the_doublets_as_the_aircraft_does():
    from gtm_adaptive.modes.analysis import damage_for

    for case in ("undamaged", "left_wingtip"):
        for r in respond(CONDITION, damage_for(case)):
            main = {"elevator": "alpha_rad", "aileron": "p_rad_s", "rudder": "beta_rad"}
            s = main[r.doublet.surface]
            assert r.rms_difference(s) < 0.05 * r.peak(s), (case, r.doublet.surface)
