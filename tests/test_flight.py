"""Closed-loop flights of the JSBSim aircraft with the FCC (the first CI smoke flights)."""

import numpy as np
import pytest

from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import FCC
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario
from gtm_adaptive.summary import summarize

SHORT = ("duration_s=20",)


def fly(name, *overrides):
    sc = load_scenario(scenarios_dir() / name, overrides=SHORT + overrides)
    flight = Flight(sc)
    status = flight.run()
    return flight, summarize(flight.data, status.as_dict(), flight.delta_max, flight.dt)


@pytest.fixture(scope="module")
def damaged():
    """The damaged doublet without and with adaptation (fixed gain and tuned)."""
    return {mode: fly("damaged_metrics_driven.toml", f"adaptation.mode={mode}")
            for mode in ("off", "fixed", "tuned")}


def test_nominal_doublet_tracks_pitch_and_holds_roll_and_yaw():
    flight, s = fly("nominal.toml")
    assert s["status"] == "completed", s
    amp = flight.scenario.commands.q[0].amplitude_deg_s
    assert s["rms_error_dps"]["q"] < 0.1 * amp
    assert s["max_error_dps"]["p"] < 0.2 and s["max_error_dps"]["r"] < 0.2
    # the aircraft really flew the doublet: pitch rate follows the reference
    q = flight.data.column(FCC, "ref_q_rad_s")
    assert np.degrees(q.max()) > 0.8 * amp and np.degrees(q.min()) < -0.8 * amp


def test_damaged_with_adaptation_tracks_better_in_every_axis(damaged):
    _, off = damaged["off"]
    for mode in ("fixed", "tuned"):
        _, on = damaged[mode]
        assert on["status"] == "completed", (mode, on)
        for axis in "pqr":
            assert on["rms_error_dps"][axis] < off["rms_error_dps"][axis], (mode, axis, on, off)


def test_baseline_without_adaptation_status(damaged):
    # without adaptation the damaged aircraft still flies (PI + inversion), but worse
    _, off = damaged["off"]
    assert off["status"] == "completed", off


def test_tuned_pitch_margin_estimate_holds_the_target(damaged):
    flight, _ = damaged["tuned"]
    rows = flight.data.windows["q"][1:]
    assert len(rows) > 10
    pm = np.array([r["pm_est_deg"] for _, r in rows])
    assert np.all(np.abs(pm - 45.0) < 1.0), pm
    _, fixed = damaged["fixed"]
    assert 15.0 < fixed["pm_estimate_deg"]["q"]["median"] < 28.0


def test_same_scenario_twice_is_bit_identical():
    a, _ = fly("damaged_fixed_gain.toml", "duration_s=8")
    b, _ = fly("damaged_fixed_gain.toml", "duration_s=8")
    for topic, arr in a.data.arrays.items():
        np.testing.assert_array_equal(arr[: a.data.n], b.data.arrays[topic][: b.data.n])


def test_one_step_delay_shifts_commands_by_one_step():
    a, _ = fly("damaged_fixed_gain.toml", "duration_s=6")
    b, _ = fly("damaged_fixed_gain.toml", "duration_s=6", "delay_s=0.008333333333333333")
    cmd = slice(FCC.index("delta_a_cmd_rad"), FCC.index("delta_r_cmd_rad") + 1)
    out = slice(FCC.index("delta_a_rad"), FCC.index("delta_r_rad") + 1)
    for f in (a, b):
        assert f.data.n > 100
    ca, oa = a.data.arrays[FCC.topic][: a.data.n, cmd], a.data.arrays[FCC.topic][: a.data.n, out]
    cb, ob = b.data.arrays[FCC.topic][: b.data.n, cmd], b.data.arrays[FCC.topic][: b.data.n, out]
    np.testing.assert_array_equal(oa, ca)  # no delay: the command reaches the aircraft at once
    np.testing.assert_array_equal(ob[1:], cb[:-1])  # one step: exactly one step later
    np.testing.assert_array_equal(ob[0], b.model.delta_trim_rad)
