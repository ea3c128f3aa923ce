"""Measures of a flight that the report adds to its summary."""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.flightdata import AXES, FCC
from gtm_adaptive.reproduce.experiments import FlightRun
from gtm_adaptive.summary import duad_rms


def peak_rms_dps(run: FlightRun, window_s: float = 1.0) -> float:
    """Largest RMS rate tracking error (p, q, r together, deg/s) over any ``window_s`` window."""
    e = np.degrees(np.stack([run.series(FCC, f"err_{a}_rad_s") for a in AXES], axis=1))
    n = max(1, round(window_s / run.dt))
    if e.shape[0] < n:
        return math.nan
    sq = np.concatenate([[0.0], np.cumsum(np.sum(e * e, axis=1) / 3.0)])
    return float(np.sqrt(np.max(sq[n:] - sq[:-n]) / n))


def uad_roughness(run: FlightRun, axis: str, after_s: float = 2.5) -> float:
    """RMS of d(u_ad)/dt (rad/s^3) after ``after_s``: how much the adaptive signal oscillates
    once the damage has struck."""
    return duad_rms(run.data, axis, run.dt, after_s)  # as ``fly --json``'s rms_duad_dt
