"""The angular-rate model (paper eq 19) from JSBSim's FGLinearization, cross-checked.

The cross-checks are finite differences of ``accelerations/[pqr]dot-rad_sec2`` of the running
model: control columns with the state frozen (integration suspended) and the actuators stepped
to steady state at the perturbed command; rate columns by perturbing the initial p, q, r.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from gtm_adaptive import cli
from gtm_adaptive.plant import FlightCondition, linearize, load_fdm, trim
from gtm_adaptive.plant.damage import Damage

CONDITION = FlightCondition(15000.0, 0.6)
ACCELS = ["accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2",
          "accelerations/rdot-rad_sec2"]
COMMANDS = ["fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm"]


@pytest.fixture(scope="module")
def nominal():
    return linearize(CONDITION)


@pytest.fixture(scope="module")
def damaged():
    return linearize(CONDITION, damage=Damage.named("left_wingtip"))


def test_shapes_and_trim(nominal):
    assert nominal.A1.shape == (3, 3) and nominal.A2.shape == (3, 4) and nominal.B.shape == (3, 3)
    assert nominal.sigma_trim[0] == pytest.approx(np.radians(nominal.trim.alpha_deg))
    assert nominal.sigma_trim[3] == pytest.approx(nominal.trim.throttle)
    np.testing.assert_allclose(nominal.delta_trim_rad, 0.0, atol=1e-9)
    assert np.linalg.cond(nominal.B) < 100.0  # invertible, as dynamic inversion needs


def test_signs_follow_the_conventions(nominal):
    a1, a2, b = nominal.A1, nominal.A2, nominal.B
    assert a1[0, 0] < 0 and a1[1, 1] < 0 and a1[2, 2] < 0  # rate damping
    assert a2[1, 0] < 0  # Cm_alpha < 0: statically stable
    assert a2[0, 1] < 0 and a2[2, 1] > 0  # Cl_beta < 0, Cn_beta > 0
    assert b[0, 0] > 0  # positive aileron rolls right
    assert b[1, 1] < 0  # elevator trailing edge down pitches nose down
    assert b[2, 2] < 0  # positive rudder: Cn < 0
    assert abs(b[0, 1]) < 1e-6 and abs(b[1, 0]) < 1e-6  # symmetric aircraft: no coupling


def _frozen_control_derivatives(fdm, scales, h=0.02):
    fdm.suspend_integration()
    columns = []
    for cmd, scale in zip(COMMANDS, scales):
        trim_value = fdm[cmd]
        values = []
        for sign in (1.0, -1.0):
            fdm[cmd] = trim_value + sign * h
            for _ in range(400):  # the actuators reach the command; the state stays frozen
                fdm.run()
            values.append(np.array([fdm[a] for a in ACCELS]))
        fdm[cmd] = trim_value
        columns.append((values[0] - values[1]) / (2 * h * scale))
    fdm.resume_integration()
    return np.column_stack(columns)


def _rate_derivatives(fdm, h=1e-3):
    state = {"ic/alpha-rad": fdm["aero/alpha-rad"], "ic/beta-rad": fdm["aero/beta-rad"],
             "ic/phi-rad": fdm["attitude/phi-rad"], "ic/theta-rad": fdm["attitude/theta-rad"],
             "ic/psi-true-rad": fdm["attitude/psi-rad"], "ic/vt-fps": fdm["velocities/vt-fps"],
             "ic/h-sl-ft": fdm["position/h-sl-ft"]}
    columns = []
    for axis in ("p", "q", "r"):
        values = []
        for sign in (1.0, -1.0):
            for name, value in state.items():
                fdm[name] = value
            for other in ("p", "q", "r"):
                fdm[f"ic/{other}-rad_sec"] = sign * h if other == axis else 0.0
            fdm.run_ic()
            values.append(np.array([fdm[a] for a in ACCELS]))
        columns.append((values[0] - values[1]) / (2 * h))
    return np.column_stack(columns)


@pytest.mark.parametrize("damaged_case", [False, True], ids=["nominal", "damaged"])
def test_cross_check_against_finite_differences(nominal, damaged, damaged_case):
    model = damaged if damaged_case else nominal
    fdm = load_fdm()
    trim(fdm, CONDITION, damage=Damage.named("left_wingtip") if damaged_case else None)
    b_fd = _frozen_control_derivatives(fdm, model.command_scale_rad)
    np.testing.assert_allclose(model.B, b_fd, rtol=0.03, atol=0.02 * np.abs(model.B).max())
    trim(fdm, CONDITION, damage=Damage.named("left_wingtip") if damaged_case else None)
    a1_fd = _rate_derivatives(fdm)
    np.testing.assert_allclose(model.A1, a1_fd, rtol=0.03, atol=0.02 * np.abs(model.A1).max())


def test_damage_changes_the_rate_model(nominal, damaged):
    # Less roll damping (Cl_p scaled by about 0.73, partly offset by the lower Ixx).
    assert nominal.A1[0, 0] < damaged.A1[0, 0] < 0
    # The left-wing-down moment grows with alpha; the nominal aircraft has no such term.
    assert damaged.A2[0, 0] < -1.0 and abs(nominal.A2[0, 0]) < 1e-6
    # The trim needs a right roll command.
    assert damaged.delta_trim_rad[0] > 0.0
    assert not np.allclose(nominal.B, damaged.B, rtol=0.01)


def test_as_dict_is_json(nominal):
    data = json.loads(json.dumps(nominal.as_dict()))
    assert np.array(data["A1"]).shape == (3, 3)
    assert np.array(data["A2"]).shape == (3, 4)
    assert data["units"]["delta"] == ["rad", "rad", "rad"]


def test_cli_linearize_json(capsys):
    assert cli.main(["linearize", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert np.array(data["B"]).shape == (3, 3)
    assert "units" in data and data["units"]["omega"] == ["rad/s"] * 3
    assert cli.main(["linearize"]) == 0
    assert "A1" in capsys.readouterr().out
