"""The FCC's instruments in the aircraft's JSBSim model: the chain, its timing, the T2 figures."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT, MEASURED
from gtm_adaptive.plant import FlightCondition, load_fdm, trim
from gtm_adaptive.plant.instruments import GTM_T2, SIGNALS, Instruments, signal_seeds
from gtm_adaptive.plant.instruments import MEASURED as MEASURED_PROPS
from gtm_adaptive.refly import refly
from gtm_adaptive.scenario import load_scenario

TRUTH = {"p": "velocities/p-rad_sec", "q": "velocities/q-rad_sec", "r": "velocities/r-rad_sec",
         "alpha": "aero/alpha-rad", "beta": "aero/beta-rad", "phi": "attitude/phi-rad"}


def _instrumented(noise: float, bias: float):
    fdm = load_fdm()
    inst = Instruments({s: noise for s in SIGNALS}, {s: bias for s in SIGNALS}, seed=3)
    for name, value in inst.properties().items():
        fdm[name] = value
    trim(fdm, FlightCondition())
    fdm["fcs/elevator-cmd-norm"] = -0.05  # a pull: every signal moves
    fdm["fcs/aileron-cmd-norm"] = 0.05
    return fdm


def test_the_chain_is_the_truth_without_errors_rates_and_bank_now_alpha_beta_a_step_late():
    fdm = _instrumented(0.0, 0.0)
    rows = []
    for _ in range(30):
        before = {s: fdm[TRUTH[s]] for s in SIGNALS}
        fdm.run()
        rows.append((before, {s: fdm[TRUTH[s]] for s in SIGNALS},
                     {s: fdm[MEASURED_PROPS[s]] for s in SIGNALS}))
    for before, now, measured in rows[5:]:
        for s in ("p", "q", "r", "phi"):
            assert measured[s] == now[s], s  # JSBSim integrates, then runs its FCS
        for s in ("alpha", "beta"):
            assert measured[s] == before[s] != now[s], s  # computed after the FCS


def test_a_bias_alone_is_added_exactly():
    fdm = _instrumented(0.0, 1.0e-3)
    fdm.run()
    for s in ("p", "q", "r", "phi"):
        assert fdm[MEASURED_PROPS[s]] - fdm[TRUTH[s]] == pytest.approx(1.0e-3, abs=1e-15)


def test_each_signal_draws_its_own_seeded_noise():
    seeds = signal_seeds(3)
    assert len(set(seeds.values())) == len(SIGNALS) and seeds == signal_seeds(3)
    a, b = _instrumented(0.01, 0.0), _instrumented(0.01, 0.0)
    a.run()
    b.run()
    errors = [a[MEASURED_PROPS[s]] - a[TRUTH[s]] for s in ("p", "q", "r")]
    assert errors == [b[MEASURED_PROPS[s]] - b[TRUTH[s]] for s in ("p", "q", "r")]
    assert len(set(errors)) == 3


@pytest.fixture(scope="module")
def t2_flight():
    """60 s of the undamaged aircraft on the gtm_t2 instruments."""
    flight = Flight(load_scenario("scenarios/nominal.toml",
                                  ["duration_s=60", "sensors.model=gtm_t2", "sensors.seed=11"]))
    assert flight.run().status == "completed"
    return flight


@pytest.mark.slow
def test_gtm_t2_noise_and_bias_of_p_q_r_as_the_reference(t2_flight):
    """Measurement minus truth of p, q, r over 60 s: the standard deviations within 10 % of
    GTM DesignSim's T2 figures; the means within 4 standard errors of the biases (a 60 s record
    at 120 Hz resolves a mean to sigma / sqrt(7200), 0.006 deg/s for p: more than its bias, so
    the biases themselves are checked exactly below)."""
    d = t2_flight.data
    n = d.n
    for s in ("p", "q", "r"):
        err = np.degrees(d.column(MEASURED, f"{s}_rad_s") - d.column(AIRCRAFT, f"{s}_rad_s"))
        std, ref = float(np.std(err)), GTM_T2["noise"][s]
        assert abs(std / ref - 1.0) < 0.10, (s, std, ref)
        assert abs(float(np.mean(err)) - GTM_T2["bias"][s]) < 4.0 * ref / math.sqrt(n), s


def test_gtm_t2_biases_exactly_with_the_noise_keys_at_zero():
    zero = [f"sensors.{s}_noise_deg_s=0" for s in ("p", "q", "r")]
    flight = Flight(load_scenario("scenarios/nominal.toml",
                                  ["duration_s=1", "sensors.model=gtm_t2", *zero]))
    flight.run()
    d = flight.data
    for s in ("p", "q", "r"):
        err = np.degrees(d.column(MEASURED, f"{s}_rad_s") - d.column(AIRCRAFT, f"{s}_rad_s"))
        np.testing.assert_allclose(err, GTM_T2["bias"][s], rtol=1e-9, atol=1e-12)


def test_a_per_key_figure_replaces_the_preset():
    flight = Flight(load_scenario("scenarios/nominal.toml", [
        "duration_s=10", "sensors.model=gtm_t2", "sensors.q_noise_deg_s=2.0"]))
    flight.run()
    d = flight.data
    err = np.degrees(d.column(MEASURED, "q_rad_s") - d.column(AIRCRAFT, "q_rad_s"))
    assert float(np.std(err)) == pytest.approx(2.0, rel=0.05)


def test_ideal_sensors_read_the_truth_and_log_no_measurement():
    flight = Flight(load_scenario("scenarios/nominal.toml", ["duration_s=1"]))
    flight.run()
    assert not flight.data.has(MEASURED) and flight.plant.measures_truth


def test_the_added_noise_keys_still_work_and_are_logged():
    flight = Flight(load_scenario("scenarios/nominal.toml", [
        "duration_s=10", "sensors.noise=true", "sensors.rate_noise_rad_s=0.001"]))
    flight.run()
    d = flight.data
    err = d.column(MEASURED, "q_rad_s") - d.column(AIRCRAFT, "q_rad_s")
    assert float(np.std(err)) == pytest.approx(0.001, rel=0.05)


@pytest.mark.slow
def test_refly_on_recorded_measurements_is_exact(t2_flight):
    result = refly(t2_flight.scenario, t2_flight.data, t2_flight.delta_max)
    assert result.max_abs_diff_rad == 0.0 and result.steps == t2_flight.data.n
