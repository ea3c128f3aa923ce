"""The measures the report adds to a flight's summary (gtm_adaptive.reproduce.measures), on
made-up flights whose answer is known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.flightdata import AXES, FCC, FlightData
from gtm_adaptive.reproduce.experiments import FlightRun
from gtm_adaptive.reproduce.measures import peak_rms_dps, uad_roughness

DT = 1 / 120


def run_of(data: FlightData) -> FlightRun:
    return FlightRun(label="made up", scenario_path="", overrides=(), data=data,
                     status={"status": "completed"}, dt=DT, stable=True, tail_rms_dps=0.0,
                     summary={})


def flight(n: int) -> FlightData:
    data = FlightData(n)
    data.t[:] = np.arange(n) * DT
    data.arrays[FCC.topic][:] = 0.0
    data.n = n
    return data


def test_the_peak_rms_error_is_that_of_the_worst_window():
    data = flight(600)  # 5 s; a 1 s burst of 3 deg/s on every axis from 2 s, 1 deg/s at 4 s
    for axis in AXES:
        err = data.column(FCC, f"err_{axis}_rad_s")
        err[240:360] = math.radians(3.0)
        err[480:490] = math.radians(1.0)
    assert peak_rms_dps(run_of(data)) == pytest.approx(3.0, rel=1e-12)
    # over 2 s windows the burst's RMS is diluted by half a window of zeros
    assert peak_rms_dps(run_of(data), window_s=2.0) == pytest.approx(3.0 / math.sqrt(2),
                                                                     rel=1e-3)
    assert math.isnan(peak_rms_dps(run_of(flight(60))))  # shorter than the window


def test_uad_roughness_is_the_rms_slope_after_the_time_given():
    data = flight(600)
    t = data.times()
    uad = data.column(FCC, "uad_q_rad_s2")
    uad[:] = np.where(t < 2.5, 0.0, 0.5 * (t - 2.5))  # a ramp of slope 0.5 from 2.5 s
    assert uad_roughness(run_of(data), "q", after_s=2.6) == pytest.approx(0.5, rel=1e-9)
    assert uad_roughness(run_of(data), "p") == 0.0
