"""The figure modules drawn on small made-up inputs (the report's studies draw them on real
runs in the slow tests): each writes the PNG it names, at the figure's size."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.flightdata import STEP_CHANNELS, FlightData

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def small_flight(frequency_hz: float, n: int = 240) -> FlightData:
    """Two seconds at 120 Hz, every step channel a sine of its own phase."""
    data = FlightData(n)
    data.t[:] = np.arange(n) / 120.0
    for spec in STEP_CHANNELS:
        rows = data.arrays[spec.topic]
        rows[:] = 0.1 * np.sin(2 * np.pi * frequency_hz * data.t[:, None]
                               + np.arange(rows.shape[1]))
    data.n = n
    return data


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC, path
    return struct.unpack(">II", data[16:24])


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    from gtm_adaptive.plots import pyplot

    pyplot().close("all")


def test_delays_draw_the_brackets_and_the_window_sweep(tmp_path):
    from gtm_adaptive.plots import delays

    name = delays.tolerated_and_estimated(
        tmp_path / "bars.png", ["adjusted", "fixed"], ["C0", "C1"], [(0.15, 0.16), (0.04, None)],
        [0.167, 0.045], [0.16, 0.05], [0.17, 0.05], "tolerated delays")
    assert name == "bars.png"
    assert png_size(tmp_path / name) == (1100, 460)  # figsize (11, 4.6) at 100 dpi
    name = delays.against_window(
        tmp_path / "window.png", [0.3, 0.65, 1.3], [0.16, 0.15, 0.12], [0.17, None, 0.13],
        [0.16, 0.16, 0.15], {"pitch": [0.1, 0.2, 0.3], "roll": [0.2, 0.3, 0.4],
                             "yaw": [0.0, 0.1, 0.1]}, 0.65, "against the window")
    assert png_size(tmp_path / name) == (1100, 440)


def test_flights_draw_the_rates_and_a_signal_of_each_run(tmp_path):
    from gtm_adaptive.plots import flights

    a, b = small_flight(1.0), small_flight(2.0)
    runs = [(a, "adjusted", "C0"), (b, "fixed", "C1")]
    name = flights.rates(tmp_path / "rates.png", runs, "body rates")
    assert png_size(tmp_path / name) == (1000, round(100 * (2.6 * 3 + 0.6)))
    name = flights.signal(tmp_path / "uad.png", runs, "uad", "u_ad {axis}", "adaptive signal")
    assert png_size(tmp_path / name)[0] == 1000
