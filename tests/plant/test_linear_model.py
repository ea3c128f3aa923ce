"""The full linear model of the rigid aircraft (``linearize --full``): its names and units, its
rate rows against the rate model of eq 19, its subsystems, its files, and the initial condition
that FGLinearization perturbs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from gtm_adaptive.plant import FlightCondition
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.linear_model import (
    AXES,
    INPUTS,
    STATES,
    FullModel,
    linearize_full,
)

CONDITION = FlightCondition(15000.0, 0.6)
RATES = ["p_rad_s", "q_rad_s", "r_rad_s"]


@pytest.fixture(scope="module")
def models():
    """Full and rate models of the undamaged aircraft and of the wing-tip case (linearized
    once per process, as the flights take them)."""
    from gtm_adaptive import assembly

    out = {}
    for case in (None, "left_wingtip"):
        damage = Damage.named(case) if case else None
        out[case] = (assembly.full_model(CONDITION, damage), assembly.rate_model(CONDITION, damage))
    return out


def test_states_and_inputs_are_named_with_their_units(models):
    full, _ = models[None]
    assert full.states == ("vt_fps", "alpha_rad", "theta_rad", "q_rad_s", "beta_rad",
                           "phi_rad", "p_rad_s", "psi_rad", "r_rad_s", "altitude_ft")
    assert full.inputs == ("throttle_norm", "aileron_rad", "elevator_rad", "rudder_rad")
    assert full.state_units == tuple(v[1] for v in STATES.values())
    assert full.input_units == tuple(v[1] for v in INPUTS.values())
    assert full.outputs == full.states
    assert full.A.shape == (10, 10) and full.B.shape == (10, 4)
    np.testing.assert_array_equal(full.C, np.eye(10))
    np.testing.assert_array_equal(full.D, np.zeros((10, 4)))
    # the trim: level at 15,000 ft, Mach 0.6 (about 634 ft/s), heading in (-pi, pi]
    x0 = dict(zip(full.states, full.x0))
    assert x0["altitude_ft"] == pytest.approx(15000.0, abs=1e-6)
    assert x0["vt_fps"] == pytest.approx(full.trim.vt_fps)
    assert x0["alpha_rad"] == pytest.approx(math.radians(full.trim.alpha_deg))
    assert -math.pi < x0["psi_rad"] <= math.pi


def test_the_rate_model_of_eq_19_is_the_full_models_rate_rows(models):
    for case, (full, rate) in models.items():
        i = [full.state_index(s) for s in RATES]
        sigma = [full.state_index(s) for s in ("alpha_rad", "beta_rad", "phi_rad")]
        surf = [full.input_index(u) for u in ("aileron_rad", "elevator_rad", "rudder_rad")]
        thr = full.input_index("throttle_norm")
        np.testing.assert_allclose(rate.A1, full.A[np.ix_(i, i)], rtol=1e-6, atol=1e-7,
                                   err_msg=str(case))
        np.testing.assert_allclose(rate.A2[:, :3], full.A[np.ix_(i, sigma)], rtol=1e-6,
                                   atol=1e-7, err_msg=str(case))
        np.testing.assert_allclose(rate.A2[:, 3], full.B[i, thr], rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(rate.B, full.B[np.ix_(i, surf)], rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(rate.sigma_trim[:3], full.x0[sigma], atol=1e-12)
        np.testing.assert_allclose(rate.delta_trim_rad, full.u0[surf], atol=1e-12)
        np.testing.assert_allclose(rate.command_scale_rad, full.command_scale_rad)


def test_the_axes_decouple_for_the_undamaged_aircraft_and_not_for_the_wing_tip(models):
    from gtm_adaptive.modes import analyse_model

    full, _ = models[None]
    damaged, _ = models["left_wingtip"]
    lon, lat = full.subsystem("longitudinal"), full.subsystem("lateral")
    assert lon.states == AXES["longitudinal"][0] and lat.inputs == AXES["lateral"][1]
    # the subsystems' eigenvalues are the full model's
    both = np.sort_complex(np.concatenate([np.linalg.eigvals(lon.A), np.linalg.eigvals(lat.A)]))
    np.testing.assert_allclose(both, np.sort_complex(np.linalg.eigvals(full.A)), atol=1e-6)
    assert analyse_model(full).coupling["cross_share"]["largest"] < 1e-3
    # the asymmetric case puts its control and its trim into the other axis
    cross = damaged.cross_coupling()
    assert abs(cross["B_lon_lat"][damaged.subsystem("longitudinal").states.index("q_rad_s"),
                                  0]) > 0.01  # aileron pitches the damaged aircraft
    assert analyse_model(damaged).coupling["cross_share"]["largest"] > 0.1


def test_python_control_statespace_and_files(models, tmp_path):
    import control

    full, _ = models["left_wingtip"]
    sys = full.to_statespace()
    assert isinstance(sys, control.StateSpace)
    assert sys.state_labels == list(full.states) and sys.input_labels == list(full.inputs)
    np.testing.assert_array_equal(sys.A, full.A)
    path = tmp_path / "m.npz"
    full.save_npz(path)
    back = FullModel.load_npz(path)
    np.testing.assert_array_equal(back.A, full.A)
    np.testing.assert_array_equal(back.B, full.B)
    assert back.states == full.states and back.input_units == full.input_units
    assert back.trim == full.trim
    d = json.loads(json.dumps(full.as_dict()))
    assert d["states"] == list(full.states) and len(d["A"]) == 10
    assert d["trim"]["damage_case"] == "left_wingtip"


def test_the_speed_column_is_that_of_the_trim_not_of_its_first_guess(models):
    # FGLinearization right after JSBSim's trim gave the wing-tip case X_u = -0.037 1/s (the
    # flap's -0.196); the same derivative of the trimmed aircraft is close to the undamaged
    # aircraft's -0.0099, as the one regressed from the flap case's nonlinear flight (-0.0126)
    xu = {case: full.A[0, full.state_index("vt_fps")] for case, (full, _) in models.items()}
    assert -0.011 < xu[None] < -0.009
    assert -0.015 < xu["left_wingtip"] < -0.009


def test_a_condition_that_does_not_trim_says_why():
    from gtm_adaptive.errors import TrimError

    with pytest.raises(TrimError, match="cannot trim the undamaged aircraft at 35,000 ft"):
        linearize_full(FlightCondition(35000.0, 0.4))
