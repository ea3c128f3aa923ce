"""Manoeuvring trims: JSBSim's turn trim, the rate model about a turn, the FCC on trim rates."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from gtm_adaptive import assembly
from gtm_adaptive.errors import TrimError, UserError
from gtm_adaptive.fcc.controller import OUT_COMMAND, OUT_ERROR
from gtm_adaptive.plant import FlightCondition, linearize, load_fdm, trim
from gtm_adaptive.plant.linearize import rate_derivatives
from gtm_adaptive.scenario import parse_scenario

CLIMBING_TURN = FlightCondition(15000.0, 0.6, bank_deg=45.0, gamma_deg=3.0)
G_FPS2 = 32.174


@pytest.fixture(scope="module")
def turn():
    return linearize(CLIMBING_TURN)


def test_the_climbing_turn_trims_to_its_bank_and_flight_path(turn):
    t = turn.trim
    assert t.phi_deg == pytest.approx(45.0, abs=0.5)
    assert t.gamma_deg == pytest.approx(3.0, abs=0.2)
    assert turn.sigma_trim[2] == pytest.approx(math.radians(t.phi_deg))
    assert max(abs(t.udot), abs(t.vdot), abs(t.wdot)) * 0.3048 < 1e-3
    # JSBSim's coordinated turn: psi_dot = g tan(phi) / V, body rates from theta and phi
    psi_dot = G_FPS2 * math.tan(math.radians(t.phi_deg)) / t.vt_fps
    th, ph = math.radians(t.theta_deg), math.radians(t.phi_deg)
    want = psi_dot * np.array([-math.sin(th), math.cos(th) * math.sin(ph),
                               math.cos(th) * math.cos(ph)])
    np.testing.assert_allclose(turn.omega_trim, want, rtol=2e-3)
    np.testing.assert_allclose(np.radians([t.p_deg_s, t.q_deg_s, t.r_deg_s]), turn.omega_trim)


def test_straight_trims_have_exactly_zero_trim_rates():
    level = linearize(FlightCondition())
    climb = linearize(FlightCondition(15000.0, 0.6, gamma_deg=3.0))
    assert level.omega_trim.tolist() == [0.0, 0.0, 0.0]
    assert climb.omega_trim.tolist() == [0.0, 0.0, 0.0]
    assert climb.trim.gamma_deg == pytest.approx(3.0, abs=0.01)
    assert climb.trim.throttle > level.trim.throttle


def test_differences_agree_with_fglinearization_where_it_works():
    """The rate model of a banked trim comes from central differences in JSBSim's trim mode;
    at a straight trim, where FGLinearization finishes, both give the same matrices."""
    condition = FlightCondition(15000.0, 0.6, gamma_deg=3.0)
    ref = linearize(condition)
    fdm = load_fdm()
    trim(fdm, condition)
    a1, a2, b = rate_derivatives(fdm)
    for got, want in ((a1, ref.A1), (a2, ref.A2), (b / ref.command_scale_rad, ref.B)):
        np.testing.assert_allclose(got, want, atol=1e-4 * np.abs(want).max())


def test_the_turn_model_differs_from_the_level_one(turn):
    level = linearize(FlightCondition())
    # the turn's rates couple the axes (gyroscopic terms) and its bank shifts the trim
    assert abs(turn.A1[1, 0]) > 0.01 and abs(level.A1[1, 0]) < 1e-3
    assert turn.sigma_trim[0] > level.sigma_trim[0]  # more lift: a higher angle of attack
    assert np.linalg.cond(turn.B) < 100.0


@pytest.mark.parametrize("condition, reason", [
    (FlightCondition(15000.0, 0.6, bank_deg=70.0), "envelope"),
    (FlightCondition(15000.0, 0.6, bank_deg=45.0, gamma_deg=8.0), "thrust cannot balance drag"),
])
def test_an_unreachable_manoeuvre_is_refused_with_the_reason(condition, reason):
    with pytest.raises(TrimError, match=reason) as err:
        trim(load_fdm(), condition)
    assert "deg bank" in str(err.value)


def test_bank_and_flight_path_out_of_range_are_refused():
    with pytest.raises(UserError, match="bank_deg"):
        FlightCondition(15000.0, 0.6, bank_deg=85.0)
    with pytest.raises(UserError, match="gamma_deg"):
        FlightCondition(15000.0, 0.6, gamma_deg=-25.0)


@pytest.mark.parametrize("law", ["mrac", "l1"])
def test_the_fcc_holds_the_trim_rates_without_error(turn, law):
    """At the turn's rates and trim state, with no command, the FCC's tracking error is zero
    and it commands the trim surfaces: it works in deviations from the trim rates."""
    sc = parse_scenario(f'[adaptation]\nlaw = "{law}"\nmode = "fixed"\n')
    fcc = assembly.make_controller(sc, turn, turn.command_scale_rad)
    omega = tuple(turn.omega_trim.tolist())
    sigma = tuple(turn.sigma_trim.tolist())
    for _ in range(5):
        out = fcc.compute((0.0, 0.0, 0.0), omega, sigma)
    assert out[OUT_ERROR] == (0.0, 0.0, 0.0)
    np.testing.assert_allclose(out[OUT_COMMAND], turn.delta_trim_rad, atol=1e-12)
    assert out[0:3] == omega  # the logged command is omega_c + omega_trim


def test_a_model_without_trim_rates_flies_as_one_with_zero_rates(turn):
    sc = parse_scenario("")
    bare = SimpleNamespace(A1=turn.A1, A2=turn.A2, B=turn.B, sigma_trim=turn.sigma_trim,
                           delta_trim_rad=turn.delta_trim_rad)
    zero = SimpleNamespace(**vars(bare), omega_trim=np.zeros(3))
    a = assembly.make_controller(sc, bare, turn.command_scale_rad)
    b = assembly.make_controller(sc, zero, turn.command_scale_rad)
    for k in range(20):
        omega, sigma = (0.01 * k, -0.002, 0.003), tuple(turn.sigma_trim.tolist())
        assert a.compute((0.0, 0.02, 0.0), omega, sigma) == b.compute((0.0, 0.02, 0.0), omega,
                                                                       sigma)


def test_the_linear_plant_flies_about_the_trim_rates(turn):
    """The linear rate model's state is the deviation from the trim rates; the rows it logs
    are the rates themselves."""
    from gtm_adaptive.plant.linear import LinearRatePlant

    plant = LinearRatePlant(turn, 1.0 / 120.0, 100.0)
    row = plant.reset()
    omega = plant.omega
    assert omega == tuple(turn.omega_trim.tolist()) and row[:3].tolist() == list(omega)
    for _ in range(50):  # at the trim command it stays at the trim rates
        row = plant.step(turn.delta_trim_rad)
    np.testing.assert_allclose(plant.omega, turn.omega_trim, atol=1e-9)
    np.testing.assert_allclose(row[:3], turn.omega_trim, atol=1e-9)
