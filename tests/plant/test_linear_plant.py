"""The linear rate model as a plant, and the FCC flown against it."""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from gtm_adaptive import blsa
from gtm_adaptive.delay_margin import search
from gtm_adaptive.fcc.basis import RatesAnglesBasis
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import FCC
from gtm_adaptive.outcome import judge
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant.linear import LinearRatePlant
from gtm_adaptive.scenario import load_scenario

DT = 1.0 / 120.0


def toy_model(A1, B, delta_trim=(0.0, 0.0, 0.0)):
    return SimpleNamespace(A1=np.asarray(A1, float), A2=np.zeros((3, 4)),
                           B=np.asarray(B, float), sigma_trim=np.array([0.05, 0.0, 0.0, 0.6]),
                           delta_trim_rad=np.asarray(delta_trim, float),
                           command_scale_rad=np.radians([20.0, 30.0, 30.0]))


def test_actuator_and_rate_follow_the_exact_solution():
    # omega_dot = a omega + b x, x_dot = w (u - x): a step in u, compared with the closed form
    a, b, w = -1.5, 2.0, 20.0
    plant = LinearRatePlant(toy_model(np.diag([a, a, a]), np.diag([b, b, b])), DT, w)
    u = 0.1
    for _ in range(60):
        plant.step((u, u, u))
    t = 60 * DT
    x = u * (1 - math.exp(-w * t))
    omega = b * u * ((math.exp(a * t) - 1) / a - (math.exp(a * t) - math.exp(-w * t)) / (a + w))
    assert plant.x[3] == pytest.approx(x, rel=1e-12)
    assert plant.omega[0] == pytest.approx(omega, rel=1e-10)


def test_trim_is_an_equilibrium_and_commands_are_clipped():
    model = toy_model(np.diag([-1.0, -1.0, -0.3]), np.diag([7.0, -3.0, -1.7]),
                      delta_trim=(0.01, -0.02, 0.0))
    plant = LinearRatePlant(model, DT, 100.0)
    for _ in range(100):
        plant.step(model.delta_trim_rad)
    assert np.allclose(plant.omega, 0.0, atol=1e-15)
    plant.step((10.0, -10.0, 0.0))
    assert plant.x[3] <= model.command_scale_rad[0] and plant.x[4] >= -model.command_scale_rad[1]


def test_damage_switches_the_model_at_its_time():
    nominal = toy_model(np.diag([-1.0] * 3), np.eye(3))
    damaged = toy_model(np.diag([-1.0] * 3), np.eye(3), delta_trim=(0.05, 0.0, 0.0))
    plant = LinearRatePlant(nominal, DT, 100.0, damaged=damaged, damage_time_s=0.5)
    for k in range(120):
        plant.step((0.0, 0.0, 0.0))
        if k + 1 <= 60:
            assert plant.omega == (0.0, 0.0, 0.0)
    assert plant.omega[0] < -0.01  # the damaged trim needs 0.05 rad more: the aircraft rolls


def test_bias_only_basis_has_no_state_terms():
    basis = RatesAnglesBasis(0.6, [0.05, 0.0, 0.0, 0.6], state_scale=0.0)
    assert basis.output((0.1, -0.2, 0.3), (0.2, 0.1, 0.4, 0.6)) == pytest.approx(0.36)
    assert basis.values[1:] == (0.0,) * 6


def _scenario(name, *overrides):
    return load_scenario(scenarios_dir() / name, overrides=["duration_s=25", *overrides])


def test_fcc_on_the_ideal_plant_tracks_the_reference_model():
    """The inversion cancels the nominal model exactly: the rates follow omega_m closely."""
    flight = Flight(_scenario("nominal.toml", 'adaptation.mode="off"'), plant="linear-nominal")
    status = flight.run()
    assert status.status == "completed" and judge(flight.data, status.status, flight.dt).stable
    err = flight.data.arrays[FCC.topic][:flight.data.n, FCC.index("err_p_rad_s"):
                                        FCC.index("err_r_rad_s") + 1]
    # a 3 deg/s doublet; what is left is the actuators' lag behind omega_m_dot
    assert 0.0 < np.degrees(np.max(np.abs(err))) < 0.2


def test_linear_plant_gives_the_aircraft_row_of_its_state():
    """Rates and surfaces from its state, the rest held at the nominal trim."""
    sc = _scenario("damaged_metrics_driven.toml")
    flight = Flight(sc, plant="linear-damaged")
    flight.run()
    data, trim = flight.data, flight.trim
    row = data.arrays["/aircraft"][:data.n]
    from gtm_adaptive.flightdata import AIRCRAFT

    col = {f: row[:, AIRCRAFT.index(f)] for f in AIRCRAFT.fields}
    assert np.all(col["alpha_rad"] == np.radians(trim.alpha_deg))
    assert np.all(col["altitude_ft"] == trim.altitude_ft)
    assert np.array_equal(col["aileron_left_rad"], -col["aileron_right_rad"])
    assert np.max(np.abs(col["q_rad_s"])) > 0.01          # the doublet is flown
    k = round(sc.damage.time_s / flight.dt)
    assert np.all(col["damage_norm"][:k] == 0.0) and np.all(col["damage_norm"][k + 1:] == 1.0)
    assert [e[1] for e in data.events].count("damage") == 1


@pytest.mark.parametrize("damaged_dynamics", [True, False])
def test_damage_brings_its_moment_with_or_without_its_dynamics(damaged_dynamics):
    """Damaged model: w' = -5 w + 2 (0 - 0.05); ideal plant: w' = -w + 2 (0 - 0.05)."""
    nominal = toy_model(np.diag([-1.0] * 3), np.eye(3))
    damaged = toy_model(np.diag([-5.0] * 3), 2.0 * np.eye(3), delta_trim=(0.05, 0.0, 0.0))
    plant = LinearRatePlant(nominal, DT, 100.0, damaged=damaged, damage_time_s=0.0,
                            damaged_dynamics=damaged_dynamics)
    for _ in range(120):
        plant.step((0.0, 0.0, 0.0))
    a = -5.0 if damaged_dynamics else -1.0
    assert plant.omega[0] == pytest.approx(0.1 / a * (1.0 - math.exp(a * 1.0)), rel=1e-9)
    assert plant.omega[1:] == (0.0, 0.0)


@pytest.mark.slow
def test_bias_only_law_on_the_ideal_plant_is_bounded_by_the_blsa_estimate():
    """With eq 27 exact, the tolerated delay is the G* estimate less the sampling and lag."""
    sc = _scenario("damaged_fixed_gain.toml", "adaptation.basis_state_scale=0")
    c = sc.controller
    p = blsa.lyapunov_p(c.kp[1], c.ki[1], c.lyapunov_q[1])
    est = blsa.ideal_margins(c.kp[1], c.ki[1], 1000.0 * 0.36, p[0, 1], p[1, 1]).tdm_s
    r = search(sc, plant="linear-nominal", resolution_s=DT, max_delay_s=0.2, workers=1)
    lo, hi = r.bracket_s
    assert hi is not None and hi - lo == pytest.approx(DT) and r.plant == "linear-nominal"
    assert r.tdm_estimate_s == pytest.approx(est, rel=0.02) and not r.logs
    # half a step of sample-and-hold and about 0.01 s of actuator lag at the crossover
    assert est - 0.03 <= r.tolerated_delay_s < est


@pytest.mark.slow
def test_state_neurons_add_margin_at_high_gain_on_the_ideal_plant():
    """Eq 27 leaves out the state neurons; with them the fixed gain tolerates more delay."""
    def tolerated(k):  # the shipped 40 s flight: the slow settling near the limit needs it
        sc = _scenario("damaged_fixed_gain.toml", "duration_s=40",
                       f"adaptation.basis_state_scale={k}")
        return search(sc, plant="linear-nominal", resolution_s=DT, max_delay_s=0.2,
                      workers=1).tolerated_delay_s
    assert tolerated(1) > tolerated(0) + 3 * DT


def test_unknown_plant_is_refused():
    with pytest.raises(ValueError, match="jsbsim, linear-nominal, linear-damaged"):
        Flight(_scenario("nominal.toml"), plant="linear")
    with pytest.raises(ValueError, match="linear-nominal"):
        search(_scenario("nominal.toml"), plant="linear")


@pytest.mark.slow
def test_delay_margin_command_on_the_linear_plant(capsys, tmp_path):
    from gtm_adaptive.cli import main

    rc = main(["delay-margin", "--plant", "linear-damaged", "--set", "duration_s=25",
               "--resolution-s", "0.02", "--json", "--quiet", "--keep", str(tmp_path)])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["plant"] == "linear-damaged"
    assert 0.05 < out["tolerated_delay_s"] < out["bracket_s"][1]
    # the bracket's two flights are logged and replay like any other flight
    from gtm_adaptive.flightlog import read_flight

    rec = read_flight(out["logs"]["stable"])
    # flown as its probe was: on past 25 s while the criterion was undecided
    probe = next(p for p in out["probes"] if p["delay_s"] == out["bracket_s"][0])
    assert rec.status["status"] == "completed"
    assert rec.data.n == round(probe["judged_s"] * 120) + 1 >= 25 * 120 + 1
