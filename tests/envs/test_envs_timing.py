"""The agent acts on the command of the step it observed: ``Flight.command`` then
``Flight.actuate`` fly the plain flight's bits, and a residual chosen on row k is added to the
surface command of step k (not of step k + 1)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("gymnasium")

from gtm_adaptive.envs import DamagedGTMEnv
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT, FCC
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

SHORT = ["duration_s=0.5", "damage.time_s=0.2"]
ELEVATOR = AIRCRAFT.index("elevator_rad")
DELAYED = slice(FCC.index("delta_a_rad"), FCC.index("delta_r_rad") + 1)


def same_data(a, b) -> None:
    assert a.n == b.n and a.t.tobytes() == b.t.tobytes()
    for topic in a.arrays:
        assert a.arrays[topic].tobytes() == b.arrays[topic].tobytes(), topic
    assert a.events == b.events and a.windows == b.windows


def test_command_then_actuate_flies_the_steps_bits():
    sc = load_scenario(scenarios_dir() / "turbulence_moderate.toml", ["duration_s=3"])
    plain = Flight(sc)
    plain.run()
    split = Flight(sc)
    split.reset()
    with pytest.raises(RuntimeError, match="command"):
        split.actuate()  # nothing pending yet
    assert split.pending is None
    while split.command().status == "running":
        assert split.pending is not None and split.data.n == split.k + 1
        with pytest.raises(RuntimeError, match="actuate"):
            split.command()  # step k's command computed once only
        split.actuate()
    assert split.status == plain.status and split.pending is None
    same_data(split.data, plain.data)
    with pytest.raises(RuntimeError, match="ended"):
        split.command()


@pytest.mark.parametrize("k", [0, 7])
def test_a_residual_chosen_on_row_k_changes_the_command_of_step_k(k):
    env = DamagedGTMEnv("turbulence_moderate", overrides=SHORT + ["delay_s=0"], reseed=False)
    obs, _ = env.reset()
    flight = env.unwrapped.flight
    for _ in range(k):
        obs, *_ = env.step(np.zeros(3, np.float32))
    assert flight.k == k and flight.data.n == k + 1  # the agent sees row k
    theta = AIRCRAFT.index("theta_rad")
    assert obs[6] == np.float32(flight.data.arrays["/aircraft"][k, theta])
    act = env.unwrapped._actuated
    fcc_k = flight.data.arrays["/fcc"][k, DELAYED].copy()  # what the FCC sends in step k
    limits = np.asarray(flight.delta_max, dtype=float)
    action = np.array([0.0, 1.0, 0.0], np.float32)
    env.step(action)
    residual = action * env.unwrapped.residual_scale * limits
    # the command the aircraft held over step k: the FCC's of step k plus the residual
    applied = np.array(act.applied)
    assert applied[1] == pytest.approx(min(fcc_k[1] + residual[1], limits[1]), abs=1e-15)
    assert applied[1] - fcc_k[1] > 0.5 * residual[1] > 0.0  # the sign and size of the residual
    assert applied[0] == fcc_k[0] and applied[2] == fcc_k[2]
    # the aircraft's elevator leaves the FCC's flight at row k + 1, the end of step k
    plain = Flight(env.unwrapped.scenario)
    plain.run()
    flown = flight.data.arrays["/aircraft"][:flight.data.n, ELEVATOR]
    differ = np.flatnonzero(flown != plain.data.arrays["/aircraft"][:flight.data.n, ELEVATOR])
    assert differ.size and differ[0] == k + 1
    assert flown[k + 1] > plain.data.arrays["/aircraft"][k + 1, ELEVATOR]  # the residual's way
