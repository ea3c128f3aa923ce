"""The shipped disturbed scenarios (the climbing turn, moderate turbulence) and the refusals of
bad disturbed input before any flight."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive import assembly, cli
from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.fcc.laws import law_names
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant.damage import case_names
from gtm_adaptive.scenario import load_scenario, parse_scenario

TURN = "scenarios/damage_in_climbing_turn.toml"
TURBULENT = "scenarios/turbulence_moderate.toml"


def flight_path_deg(data) -> np.ndarray:
    """The flight-path angle of the logged state (still air): the climb of the velocity."""
    a, b, ph, th = (data.column(AIRCRAFT, n) for n in ("alpha_rad", "beta_rad", "phi_rad",
                                                       "theta_rad"))
    return np.degrees(np.arcsin(np.cos(a) * np.cos(b) * np.sin(th)
                                - (np.sin(ph) * np.sin(b) + np.cos(ph) * np.sin(a) * np.cos(b))
                                * np.cos(th)))


def test_the_climbing_turn_trims_and_is_held_until_the_damage():
    sc = load_scenario(TURN, ["duration_s=10.5"])
    flight = Flight(sc)
    assert flight.run().status == "completed"
    t = flight.trim
    assert t.phi_deg == pytest.approx(45.0, abs=0.5) and t.gamma_deg == pytest.approx(3.0, abs=0.2)
    d = flight.data
    before = d.times() < sc.damage.time_s
    bank = np.degrees(d.column(AIRCRAFT, "phi_rad"))[before]
    gamma = flight_path_deg(d)[before]
    assert np.all(np.abs(bank - 45.0) < 0.5) and np.all(np.abs(gamma - 3.0) < 0.2)
    # the FCC holds the turn's rates: its command and reference are the trim's
    np.testing.assert_allclose(d.column(AIRCRAFT, "q_rad_s")[before],
                               flight.model.omega_trim[1], atol=2e-4)


@pytest.mark.slow
@pytest.mark.parametrize("case", case_names())
def test_every_damage_case_flies_from_the_climbing_turn(case):
    """Every case is flown from the turn: to the end, or departing after the damage with its
    reason (the vertical tail departs in sideslip, as it does from straight flight)."""
    sc = load_scenario(TURN, [f"damage.case={case}"])
    flight = Flight(sc)
    status = flight.run()
    assert status.status in ("completed", "departed"), status
    if status.status == "departed":
        assert status.t_end_s > sc.damage.time_s and status.reason
    else:
        assert abs(math.degrees(flight.data.column(AIRCRAFT, "phi_rad")[-1]) - 45.0) < 5.0


@pytest.mark.slow
@pytest.mark.parametrize("law", law_names())
def test_every_law_flies_the_turbulent_scenario(law):
    """Metrics-driven, each registered law flies the turbulent scenario to its end (a law that
    departs must say why; none does today)."""
    status = Flight(load_scenario(TURBULENT, [f"adaptation.law={law}"])).run()
    assert status.status == "completed" or (status.status == "departed" and status.reason)
    assert status.status == "completed", (law, status)


REFUSED = [
    (('[[atmosphere.gusts]]\nstart_s = 1\nmagnitude_fps = 10\nrise_s = 0\nsteady_s = 0\n'
      'decay_s = 0\n'), "atmosphere.gusts[0].rise_s", "ends as it starts"),
    (('[[atmosphere.gusts]]\nstart_s = 1\nmagnitude_fps = 10\n[[atmosphere.gusts]]\n'
      'start_s = 2\nmagnitude_fps = 10\n'), "atmosphere.gusts[1].start_s",
     "before the end of atmosphere.gusts[0] (3 s)", "start_s >= 3"),
    ('duration_s = 10\n[[atmosphere.gusts]]\nstart_s = 12\nmagnitude_fps = 10\n',
     "atmosphere.gusts[0].start_s", "not before the end of the flight"),
    ('[[atmosphere.gusts]]\nstart_s = 1\nmagnitude_fps = 10\nz = 0\n', "atmosphere.gusts[0].z",
     "direction"),
    ('[[atmosphere.gusts]]\nstart_s = 1\n', "atmosphere.gusts[0].magnitude_fps", "is required"),
    ('[[atmosphere.gusts]]\nstart_s = 1\nmagnitude_fps = 1\nspeed = 3\n',
     "atmosphere.gusts[0].speed", "unknown key", "[[atmosphere.gusts]]"),
    ('[atmosphere.wind]\nramp_to_speed_kt = 20\n', "atmosphere.wind.ramp_to_speed_kt",
     "without atmosphere.wind.ramp_start_s"),
    ('[atmosphere.turbulence]\nmodel = "von_karman"\n', "atmosphere.turbulence.model",
     '"none", "dryden", "tustin"'),
    ('[atmosphere.turbulence]\nseverity = "extreme"\n', "atmosphere.turbulence.severity",
     'one of "light", "moderate", "severe", or an integer 1 <= x <= 7'),
    ('[atmosphere.turbulence]\nseverity = 0\n', "atmosphere.turbulence.severity",
     "out of range"),
    ('[sensors]\nq_noise_deg_s = 0.5\n', "sensors.q_noise_deg_s", 'sensors.model = "ideal"',
     '"gtm_t2"'),
    ('[trim]\nbank_deg = 70\n', "trim.bank_deg", "70 deg cannot be trimmed", "allowed"),
    ('[trim]\nbank_deg = 45\ngamma_deg = 8\n', "trim.bank_deg", "thrust cannot balance drag"),
    ('[trim]\nbank_deg = 50\n[limits]\nmax_bank_deg = 45\n', "trim.bank_deg",
     "limits.max_bank_deg = 45"),
]


@pytest.mark.parametrize("case", REFUSED)
def test_bad_disturbed_input_is_refused_naming_the_key(case):
    text, *fragments = case
    with pytest.raises(ScenarioError) as err:
        parse_scenario(text, source="bad.toml", overrides=["adaptation.mode=fixed"])
    message = str(err.value)
    assert "\n" not in message
    for f in fragments:
        assert f in message, (f, message)


def test_a_linear_plant_refuses_what_it_cannot_fly():
    sc = load_scenario(TURBULENT)
    for plant in ("linear-nominal", "linear-damaged", "linear-full"):
        with pytest.raises(UserError, match="linear models fly neither"):
            assembly.make_plant(sc, plant)


def test_the_cli_refuses_an_unreachable_turn_before_the_flight(tmp_path, capsys):
    code = cli.main(["fly", TURN, "--set", "trim.bank_deg=75", "--set", "limits.max_bank_deg=80",
                     "--mcap", str(tmp_path / "x.mcap")])
    assert code == 2
    err = capsys.readouterr().err
    assert "trim.bank_deg" in err and "cannot be trimmed" in err and "Traceback" not in err
    assert not (tmp_path / "x.mcap").exists()
