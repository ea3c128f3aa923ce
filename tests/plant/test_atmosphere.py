"""JSBSim's air as the aircraft flies in it: turbulence types and levels, seeds, gusts, wind."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive import assembly
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT, ATMOSPHERE, FCC, MEASURED
from gtm_adaptive.plant import FlightCondition, load_fdm, trim
from gtm_adaptive.plant import atmosphere as air
from gtm_adaptive.scenario import load_scenario, parse_scenario, seed_overrides
from gtm_adaptive.summary import summarize

TURBULENT = "scenarios/turbulence_moderate.toml"


def _first_turbulence(turb_type: int, seed: int = 7) -> tuple[np.ndarray, float]:
    fdm = load_fdm()
    trim(fdm, FlightCondition())
    v = fdm["velocities/vt-fps"]
    fdm[air.SEED] = seed
    fdm[air.TURB] = turb_type
    fdm[air.SEVERITY] = 4
    fdm.run()
    return np.array([fdm[p] for p in air.READ[6:9]]), v


def test_which_turbulence_type_is_which():
    """On the first step of the same seed both models draw the same normal numbers; their
    difference equations then scale them by ratios fixed by T, tau and C_BL alone: type 3 is
    FGWinds' milspec model, type 4 its Tustin one (the header comment's "4 resp. 5" is not)."""
    milspec, v = _first_turbulence(air.TURBULENCE_TYPES["dryden"])
    tustin, _ = _first_turbulence(air.TURBULENCE_TYPES["tustin"])
    T, L = 1.0 / 120.0, 1750.0  # step; scale length above 2,000 ft
    tau = L / v
    c_bl = 1.0 / tau / math.tan(T / 2.0 / tau)
    omega = v / L
    ratio_u = (T / tau) * (1.0 + c_bl * tau)  # eq 30 over eq 18 (Yeager)
    ratio_w = math.sqrt(4.0 * T / tau) / (math.sqrt(3.0 * omega / T)
                                          * (c_bl + omega / math.sqrt(3.0)) / (omega + c_bl) ** 2)
    assert milspec[0] / tustin[0] == pytest.approx(ratio_u, rel=1e-3)
    assert milspec[2] / tustin[2] == pytest.approx(ratio_w, rel=1e-6)


def test_severity_levels_are_mil_f_8785c_rows():
    assert air.SEVERITY_INDEX == {"light": 3, "moderate": 4, "severe": 6}
    at_15k = [air.mil_turbulence(15000.0, air.SEVERITY_INDEX[s], air.W20_KT[s])["sigma_w"]
              for s in ("light", "moderate", "severe")]
    assert at_15k == pytest.approx([4.6, 8.0, 22.1])
    low = air.mil_turbulence(500.0, 4, 30.0)  # below 1,000 ft: sigma_w = 0.1 W20
    assert low["sigma_w"] == pytest.approx(0.1 * 30.0 * air.KT_TO_FPS)
    assert low["sigma_u"] > low["sigma_w"] and low["L_w"] == 500.0
    assert air.default_w20_kt(5) == pytest.approx(37.5)


def _fly(scenario, extra=()):
    flight = Flight(load_scenario(scenario, list(extra)))
    status = flight.run()
    return flight, summarize(flight.data, status.as_dict(), flight.delta_max, flight.dt)


def test_still_air_writes_nothing_and_logs_no_disturbance():
    sc = load_scenario("scenarios/damaged_metrics_driven.toml")
    assert assembly.atmosphere_of(sc).still and sc.atmosphere.still
    plant = assembly.make_plant(sc)
    assert plant.channels == () and plant.measures_truth
    flight = Flight(sc, plant=plant)
    assert flight.data.channels[-1].topic == "/adaptive"  # /aircraft, /fcc, /adaptive only


def test_same_seed_same_flight_other_seed_other_flight():
    short = ["duration_s=6"]
    a = _fly(TURBULENT, short)[1]
    b = _fly(TURBULENT, short)[1]
    c = _fly(TURBULENT, [*short, "atmosphere.turbulence.seed=2"])[1]
    assert a == b
    assert c != a and c["rms_error_dps"]["q"] != a["rms_error_dps"]["q"]


def test_seed_overrides_seed_every_draw_from_one_integer():
    assert seed_overrides(5) == seed_overrides(5) != seed_overrides(6)
    sc = load_scenario(TURBULENT, seed_overrides(5))
    keys = [s.split("=")[0] for s in seed_overrides(5)]
    assert keys == ["atmosphere.turbulence.seed", "sensors.seed"]
    assert sc.atmosphere.turbulence.seed == int(seed_overrides(5)[0].split("=")[1])
    with pytest.raises(ValueError, match="seed"):
        seed_overrides(-1)


@pytest.mark.slow
def test_moderate_turbulence_disturbs_the_default_scenario_several_times():
    """The RMS pitch-rate tracking error of the default scenario (ideal sensors: the error is
    the true one): still air against moderate Dryden turbulence (0.068 and 0.247 deg/s)."""
    default = "scenarios/damaged_metrics_driven.toml"
    still = _fly(default)[1]["rms_error_dps"]["q"]
    rough = _fly(default, ["atmosphere.turbulence.model=dryden"])[1]["rms_error_dps"]["q"]
    assert rough > 3.0 * still, (still, rough)


@pytest.mark.slow
def test_turbulence_intensities_agree_with_mil_f_8785c_over_a_short_record():
    """sigma_u, sigma_v, sigma_w of the logged turbulence over 120 s against the specification.

    The tolerance is 3.5 standard deviations of a sigma measured over a record this long
    (:func:`~gtm_adaptive.plant.atmosphere.sigma_record_uncertainty`: about 11 % for u, 8 % for
    v and w at 120 s); the 10-minute record is tools/turbulence_statistics.py."""
    flight, _ = _fly("scenarios/nominal.toml", [
        "duration_s=120", "atmosphere.turbulence.model=dryden", "atmosphere.turbulence.seed=1"])
    d = flight.data
    assert flight.status.status == "completed"
    h = float(np.mean(d.column(AIRCRAFT, "altitude_ft")))
    v = float(np.mean(d.column(AIRCRAFT, "vt_fps")))
    mil = air.mil_turbulence(h, 4, 30.0)
    for c, axis in (("u", "north"), ("v", "east"), ("w", "down")):
        sigma = float(np.std(d.column(ATMOSPHERE, f"turb_{axis}_fps")))
        rel = air.sigma_record_uncertainty("dryden", c, 1750.0, v, 120.0)
        assert abs(sigma / mil[f"sigma_{c}"] - 1.0) < 3.5 * rel, (c, sigma, mil)
    rates = np.std(d.arrays[ATMOSPHERE.topic][:, 9:12], axis=0)
    assert np.all(rates > 0.0)  # the turbulence rates p, q, r are logged too


def test_a_gust_and_a_wind_ramp_are_flown_when_they_say():
    sc = parse_scenario('''
duration_s = 4.0
[adaptation]
mode = "fixed"
[[commands.q]]
kind = "step"
amplitude_deg_s = 0.0
[[atmosphere.gusts]]
start_s = 1.0
rise_s = 0.5
steady_s = 0.5
decay_s = 0.5
magnitude_fps = 20.0
frame = "local"
[atmosphere.wind]
ramp_start_s = 2.0
ramp_duration_s = 1.0
ramp_to_speed_kt = 20.0
ramp_to_from_deg = 270.0
''')
    flight = Flight(sc)
    assert flight.run().status == "completed"
    d, t = flight.data, flight.data.times()
    gust = d.column(ATMOSPHERE, "gust_down_fps")
    assert np.all(gust[t < 1.0] == 0.0)
    steady = (t > 1.55) & (t < 1.95)
    np.testing.assert_allclose(gust[steady], 20.0, rtol=1e-9)
    # FGWinds evaluates the profile at the elapsed time at the start of each step, so the row
    # one step after the start holds its value at 0: halfway up the rise is a step after 1.25 s
    mid = np.argmin(np.abs(t - (1.25 + sc.dt_s)))
    assert gust[mid] == pytest.approx(10.0, rel=1e-6)
    assert np.all(gust[t > 2.6] == 0.0)
    # the wind of each step of the ramp is written before the step: a row holds the value of
    # the step before it; from the west, the air moves east
    east = d.column(ATMOSPHERE, "wind_east_fps")
    assert np.all(np.abs(east[t <= 2.0 + sc.dt_s]) < 1e-9)
    halfway = np.argmin(np.abs(t - (2.5 + sc.dt_s)))
    assert east[halfway] == pytest.approx(10.0 * air.KT_TO_FPS, rel=1e-9)
    np.testing.assert_allclose(east[t > 3.05], 20.0 * air.KT_TO_FPS, rtol=1e-9)
    assert np.max(np.abs(d.column(FCC, "err_q_rad_s"))) > 1e-3  # the aircraft felt the gust


def test_a_steady_wind_keeps_the_trim():
    """In a steady wind the aircraft is trimmed in still air and then given the wind's ground
    velocity: its air-relative state, and so what the FCC sees, is the trim's."""
    fdm = load_fdm()
    trim(fdm, FlightCondition())
    before = [fdm[p] for p in ("velocities/vt-fps", "aero/alpha-rad", "aero/beta-rad")]
    north, east = air.wind_ned_fps(300.0, 40.0)
    air.put_in_wind(fdm, north, east)
    after = [fdm[p] for p in ("velocities/vt-fps", "aero/alpha-rad", "aero/beta-rad")]
    np.testing.assert_allclose(after, before, atol=1e-9)
    assert fdm["atmosphere/wind-east-fps"] == pytest.approx(east)
    assert fdm["velocities/v-east-fps"] == pytest.approx(east, abs=1e-6)
    assert abs(fdm["accelerations/qdot-rad_sec2"]) < 1e-9


def test_the_disturbance_and_the_measurement_are_logged_and_read_back(tmp_path):
    from gtm_adaptive.flightlog import McapSink, read_flight

    sc = load_scenario(TURBULENT, ["duration_s=3"])
    log = tmp_path / "t.mcap"
    flight = Flight(sc, sinks=[McapSink(log, background=False)])
    flight.run()
    rec = read_flight(log)
    assert [c.topic for c in rec.data.channels] == ["/aircraft", "/fcc", "/adaptive",
                                                     "/measured", "/atmosphere"]
    for spec in (AIRCRAFT, FCC, MEASURED, ATMOSPHERE):
        assert np.array_equal(rec.data.arrays[spec.topic][: rec.data.n],
                              flight.data.arrays[spec.topic][: flight.data.n], equal_nan=True)
    assert not rec.warnings
