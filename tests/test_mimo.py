"""Three-axis margins of the BLSA loop (gtm_adaptive.mimo), checked against the one-axis
analysis, python-control and the linear-model flights."""

from __future__ import annotations

import json
from types import SimpleNamespace

import control
import numpy as np
import pytest

from gtm_adaptive import blsa, mimo
from gtm_adaptive.assembly import damaged_model, fcc_parameters, nominal_model
from gtm_adaptive.cli import main
from gtm_adaptive.delay_margin import search
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

OMEGA_N = (3.5, 2.5, 2.0)


def per_axis(gamma_alpha0):
    kp, ki = zip(*(blsa.pi_gains(w) for w in OMEGA_N))
    p = [blsa.lyapunov_p(kp[j], ki[j]) for j in range(3)]
    return {"kp": kp, "ki": ki, "p12": [m[0, 1] for m in p], "p22": [m[1, 1] for m in p],
            "gamma_alpha0": gamma_alpha0}


def integrator(b=None):
    """omega' = B delta: the inversion on it leaves each axis' G* (eq 30) as the loop."""
    return SimpleNamespace(A1=np.zeros((3, 3)), B=np.diag([7.0, -3.0, -1.7]) if b is None else b)


@pytest.mark.parametrize("gamma_alpha0", [0.0, 57.4, 360.0])
def test_on_an_integrator_plant_the_delay_margin_is_the_smallest_axis_tdm(gamma_alpha0):
    g = per_axis(gamma_alpha0)
    plant = integrator(np.array([[7.0, 0.2, 1.0], [0.1, -3.0, 0.0], [0.6, 0.0, -1.7]]))
    m = mimo.mimo_margins(plant, plant, **g)
    siso = [blsa.ideal_margins(g["kp"][j], g["ki"][j], gamma_alpha0, g["p12"][j], g["p22"][j])
            for j in range(3)]
    best = min(siso, key=lambda s: s.tdm_s)
    assert m.tdm_s == pytest.approx(best.tdm_s, rel=1e-7)
    assert m.w_c_rad_s == pytest.approx(best.wg_rad_s, rel=1e-7)


def test_singular_value_margin_is_python_controls_stability_margin_for_decoupled_axes():
    g = per_axis(57.4)
    m = mimo.mimo_margins(integrator(), integrator(), w=np.logspace(-2, 3, 40000), **g)
    sm = min(control.stability_margins(
        blsa.ideal_open_loop(g["kp"][j], g["ki"][j], 57.4, g["p12"][j], g["p22"][j]))[2]
        for j in range(3))
    assert m.sv_alpha == pytest.approx(sm, rel=1e-4)
    assert m.sv_pm_deg == pytest.approx(np.degrees(2 * np.arcsin(sm / 2)), rel=1e-4)
    assert m.sv_gm_low == pytest.approx(1 / (1 + sm), rel=1e-4)


def test_lags_cost_delay_margin():
    g = per_axis(360.0)
    ideal = mimo.mimo_margins(integrator(), integrator(), **g)
    lagged = mimo.mimo_margins(integrator(), integrator(), actuator_bandwidth_rad_s=100.0,
                               hold_s=1 / 120, **g)
    # about 1/w_a of lag at the crossover and half a step of hold
    assert ideal.tdm_s - lagged.tdm_s == pytest.approx(0.01 + 0.5 / 120, abs=0.002)


def test_bad_gains_are_refused():
    with pytest.raises(mimo.MIMOError, match="kp"):
        mimo.mimo_margins(integrator(), integrator(), **{**per_axis(1.0), "kp": (1.0, 0.0, 1.0)})
    with pytest.raises(mimo.MIMOError, match="gamma_alpha0"):
        mimo.mimo_margins(integrator(), integrator(), **per_axis(-1.0))


@pytest.mark.slow
def test_predicts_the_delay_the_linear_damaged_flight_tolerates():
    """With the bias neuron alone the adaptive law is its linear equivalent (eq 27): the
    three-axis analysis with the actuators and the hold predicts the bisected delay."""
    sc = load_scenario(scenarios_dir() / "damaged_fixed_gain.toml",
                       overrides=["adaptation.basis_state_scale=0"])
    par = fcc_parameters(sc)
    p = [blsa.lyapunov_p(par.kp[j], par.ki[j], par.lyapunov_q[j]) for j in range(3)]
    result = search(sc, plant="linear-damaged", resolution_s=sc.dt_s, workers=1)
    alpha0 = par.basis_scale ** 2
    predicted = mimo.mimo_margins(
        damaged_model(sc), nominal_model(sc), kp=par.kp, ki=par.ki,
        p12=[m[0, 1] for m in p], p22=[m[1, 1] for m in p], gamma_alpha0=1000.0 * alpha0,
        actuator_bandwidth_rad_s=sc.aircraft.actuator_bandwidth_rad_s, hold_s=sc.dt_s)
    lo, hi = result.bracket_s
    assert lo <= predicted.tdm_s < hi


@pytest.mark.slow
def test_margins_command_mimo_columns(capsys):
    assert main(["margins", "--mimo", "--gammas", "100,1000", "--alpha0", "0.36",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    r100, r1000 = out["rows"]
    assert out["mimo"]["scenario"].endswith("damaged_metrics_driven.toml")
    assert r100["mimo_ideal"]["tdm_s"] > r1000["mimo_ideal"]["tdm_s"]
    assert r1000["mimo_damaged"]["tdm_s"] < r1000["mimo_ideal"]["tdm_s"]
    assert r1000["mimo_ideal_lags"]["tdm_s"] < r1000["mimo_ideal"]["tdm_s"]
    assert 0 < r1000["mimo_damaged"]["sv_pm_deg"] < r100["mimo_damaged"]["sv_pm_deg"]
    assert main(["margins", "--mimo", "--gammas", "1000"]) == 0
    assert "TDM 3ax" in capsys.readouterr().out


def test_closed_loop_poles_match_the_return_ratio():
    """det(I + L(s)) vanishes at the closed-loop poles; a sign-reversed plant is unstable."""
    g = per_axis(57.4)
    plant = SimpleNamespace(A1=np.array([[-1.6, 0.2, 0.7], [0.0, -0.9, 0.0], [-0.15, 0.0, -0.3]]),
                            B=np.array([[7.5, 0.4, 1.3], [-0.1, -3.1, 0.0], [0.7, 0.0, -1.8]]))
    nominal = SimpleNamespace(A1=np.diag([-1.7, -0.94, -0.3]), B=np.diag([7.7, -3.1, -1.7]))
    poles = mimo.closed_loop_poles(plant, nominal, actuator_bandwidth_rad_s=100.0, **g)
    assert np.max(poles.real) < 0
    for s in poles[np.abs(poles) > 0.5][:6]:
        lam = mimo.return_ratio_at(np.array([s]), plant, nominal,
                                   actuator_bandwidth_rad_s=100.0, **g)[0]
        assert abs(np.linalg.det(np.eye(3) + lam)) < 1e-6 * np.linalg.norm(lam) ** 3
    flipped = SimpleNamespace(A1=plant.A1, B=-plant.B)
    assert mimo.mimo_margins(flipped, nominal, **g).tdm_s == 0.0
