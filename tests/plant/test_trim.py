"""Trim with JSBSim's own trim: the design point, the damaged aircraft, refusals, the CLI."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive import cli
from gtm_adaptive.errors import TrimError, UserError
from gtm_adaptive.plant import FlightCondition, load_fdm, trim
from gtm_adaptive.plant.damage import Damage

FT_TO_M = 0.3048


@pytest.fixture(scope="module")
def fdm():
    return load_fdm()


@pytest.fixture(scope="module")
def design(fdm):
    result = trim(fdm, FlightCondition(15000.0, 0.6))
    thrust = fdm["propulsion/engine[0]/thrust-lbs"] + fdm["propulsion/engine[1]/thrust-lbs"]
    return result, thrust


def test_design_point_trim(design):
    result, thrust = design
    assert result.alpha_deg == pytest.approx(4.0, abs=0.5)
    assert result.CL == pytest.approx(0.372, rel=0.02)
    assert result.mach == pytest.approx(0.6, abs=1e-6)
    assert result.altitude_ft == pytest.approx(15000.0, abs=1.0)
    assert result.qbar_psf == pytest.approx(301.0, rel=0.01)
    assert thrust == pytest.approx(21000.0, rel=0.10)
    assert 0.0 < result.throttle < 1.0


def test_design_point_residuals_below_1e_3_si(design):
    result, _ = design
    for name in ("udot", "vdot", "wdot"):
        assert abs(getattr(result, name)) * FT_TO_M < 1e-3, name
    for name in ("pdot", "qdot", "rdot"):
        assert abs(getattr(result, name)) < 1e-3, name


def test_stabilizer_carries_the_pitch_trim(design):
    result, _ = design
    assert result.elevator_deg == 0.0
    assert result.stabilizer_deg > 0.2  # nose-down stabilizer balances the nose-up Cm at 4 deg
    assert abs(result.aileron_deg) < 1e-6 and abs(result.rudder_deg) < 1e-6


def test_trim_keeps_a_scheduled_loss(fdm):
    fdm["damage/trigger-time-s"] = 5.0
    result = trim(fdm, FlightCondition(15000.0, 0.6))
    assert not result.damaged
    assert fdm["damage/trigger-time-s"] == 5.0
    assert fdm["damage/left-wingtip-loss"] == 0.0
    fdm["damage/trigger-time-s"] = 1e9


def test_damaged_trim(fdm):
    result = trim(fdm, FlightCondition(15000.0, 0.6), damage=Damage.named("left_wingtip"))
    assert result.damaged
    assert result.weight_lbs == pytest.approx(218500.0 - 3065.0, rel=1e-4)
    assert result.aileron_deg > 1.0  # right roll command against the left-wing-down moment
    assert result.max_residual_si() < 1e-3
    assert result.elevator_deg == 0.0


def test_trim_at_a_calibrated_airspeed(fdm):
    result = trim(fdm, FlightCondition(10000.0, mach=None, kcas=250.0))
    assert result.vc_kts == pytest.approx(250.0, abs=0.5)
    assert result.alpha_deg > 4.0  # slower than the design point


@pytest.mark.parametrize("condition", [FlightCondition(1000.0, 0.15),
                                       FlightCondition(45000.0, 0.6)],
                         ids=["too-slow", "too-high"])
def test_untrimmable_condition_raises_trim_error(fdm, condition):
    with pytest.raises(TrimError) as info:
        trim(fdm, condition)
    message = str(info.value)
    assert "cannot trim" in message
    assert f"{condition.altitude_ft:,.0f} ft" in message


@pytest.mark.parametrize("kwargs, field", [
    ({"altitude_ft": -100.0}, "altitude_ft"),
    ({"altitude_ft": 60000.0}, "altitude_ft"),
    ({"mach": 0.95}, "mach"),
    ({"mach": None, "kcas": 20.0}, "kcas"),
    ({"mach": 0.5, "kcas": 250.0}, "mach/kcas"),
    ({"mach": None, "kcas": None}, "mach/kcas"),
])
def test_flight_condition_validation(kwargs, field):
    with pytest.raises(UserError) as info:
        FlightCondition(**kwargs)
    assert str(info.value).startswith(field)


def test_cli_trim_json(capsys):
    assert cli.main(["trim", "--json", "--altitude-ft", "15000", "--mach", "0.6"]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in ("alpha_deg", "theta_deg", "throttle", "elevator_deg", "stabilizer_deg", "mach",
                "altitude_ft", "weight_lbs"):
        assert isinstance(data[key], float), key
    assert data["alpha_deg"] == pytest.approx(4.0, abs=0.5)


def test_cli_trim_table_and_damaged(capsys):
    assert cli.main(["trim", "--damaged"]) == 0
    out = capsys.readouterr().out
    assert "damaged" in out and "angle of attack" in out


def test_cli_trim_refuses_clearly(capsys):
    assert cli.main(["trim", "--altitude-ft", "45000"]) == 2
    err = capsys.readouterr().err
    assert "cannot trim" in err and "Traceback" not in err
    assert cli.main(["trim", "--mach", "3"]) == 2
    assert "mach" in capsys.readouterr().err
