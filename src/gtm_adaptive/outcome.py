"""How a flight ends, and whether it was stable: departure limits, status, stability criterion.

The closed loop (:mod:`gtm_adaptive.flight`) checks the departure limits every step and ends
with a :class:`FlightStatus`; the delay-margin search (:mod:`gtm_adaptive.delay_margin`) and the
reports judge a finished flight with :func:`judge`. Both use this module and neither imports the
other.

Stability criterion of a flight (stated in every output of the delay-margin search): it is
*stable* when

1. it does not depart (no state outside the scenario's ``[limits]``, nothing non-finite), and
2. its tracking error has settled at the end: over the last ``TAIL_S`` seconds the RMS of the
   rate tracking error (all three axes, deg/s) is below ``BOUND_DPS`` and at most
   ``GROWTH_LIMIT`` times that of the ``TAIL_S`` seconds before, or below ``FLOOR_DPS`` (an
   error that small is settled, whatever its trend).

This is the distinction of the paper's Fig 13: within the tolerated delay the tracking error
stays bounded and settles after the doublet; beyond it the error grows until the aircraft
departs. A growing oscillation that has not yet departed by the end of the flight, or a sustained
limit cycle (bounded by the actuators' rate limits), is unstable by rule 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.flightdata import FCC
from gtm_adaptive.stats import finite_median, tail_rms

TAIL_S = 5.0
GROWTH_LIMIT = 1.0
BOUND_DPS = 0.5
FLOOR_DPS = 0.05

CRITERION = (f"stable = no departure, and the RMS rate tracking error (p, q, r) over the last "
             f"{TAIL_S:g} s is below {FLOOR_DPS:g} deg/s, or below {BOUND_DPS:g} deg/s and at "
             f"most {GROWTH_LIMIT:g}x that of the {TAIL_S:g} s before")

ERRORS = slice(FCC.index("err_p_rad_s"), FCC.index("err_r_rad_s") + 1)


@dataclass
class FlightStatus:
    """How a flight ended."""

    status: str = "running"  # running | completed | departed | interrupted
    t_end_s: float = 0.0
    reason: str = ""
    steps: int = 0

    def as_dict(self) -> dict:
        return {"status": self.status, "t_end_s": self.t_end_s, "reason": self.reason,
                "steps": self.steps}


@dataclass
class Limits:
    """Departure bounds in radians (from the scenario's ``[limits]`` in degrees)."""

    max_rate: float
    max_bank: float
    max_pitch: float
    max_alpha: float
    min_alpha: float
    max_beta: float
    min_altitude_ft: float

    @classmethod
    def from_scenario(cls, lim) -> Limits:
        return cls(lim.max_rate_rad_s, lim.max_bank_rad, lim.max_pitch_rad, lim.max_alpha_rad,
                   lim.min_alpha_rad, lim.max_beta_rad, lim.min_altitude_ft)

    def exceeded(self, v) -> bool:
        """Whether the aircraft row ``v`` (a sequence of floats) is outside the bounds or not
        finite; the fast test of every step (:meth:`check` gives the reason).

        Every bound is a chained comparison, false for NaN, so a NaN fails it too.
        """
        p, q, r, alpha, beta, phi, theta, _, _, alt = v[0:10]
        m = self.max_rate
        b = self.max_bank
        t = self.max_pitch
        s = self.max_beta
        return not (-m <= p <= m and -m <= q <= m and -m <= r <= m and -b <= phi <= b
                    and -t <= theta <= t and self.min_alpha <= alpha <= self.max_alpha
                    and -s <= beta <= s and self.min_altitude_ft <= alt < math.inf)

    def check(self, row) -> str:
        """Reason for departure, or ``""`` while inside the bounds."""
        p, q, r, alpha, beta, phi, theta = (float(x) for x in row[0:7])
        alt = float(row[9])
        if not all(map(math.isfinite, (p, q, r, alpha, beta, phi, theta, alt))):
            return "non-finite state"
        m = self.max_rate
        if abs(p) > m or abs(q) > m or abs(r) > m:
            return (f"body rate beyond {math.degrees(m):.0f} deg/s (p, q, r = "
                    f"{math.degrees(p):.1f}, {math.degrees(q):.1f}, {math.degrees(r):.1f} deg/s)")
        if abs(phi) > self.max_bank:
            return f"bank {math.degrees(phi):.1f} deg beyond {math.degrees(self.max_bank):.0f}"
        if abs(theta) > self.max_pitch:
            return f"pitch {math.degrees(theta):.1f} deg beyond {math.degrees(self.max_pitch):.0f}"
        if alpha > self.max_alpha or alpha < self.min_alpha:
            return (f"alpha {math.degrees(alpha):.1f} deg outside "
                    f"[{math.degrees(self.min_alpha):.0f}, {math.degrees(self.max_alpha):.0f}]")
        if abs(beta) > self.max_beta:
            return f"sideslip {math.degrees(beta):.1f} deg beyond {math.degrees(self.max_beta):.0f}"
        if alt < self.min_altitude_ft:
            return f"altitude {alt:.0f} ft below {self.min_altitude_ft:.0f} ft"
        return ""


def judge(data, status: str, dt: float) -> tuple[bool, float, float]:
    """Apply the stability criterion to a flight's data; returns (stable, tail RMS, growth)."""
    err = np.degrees(data.arrays[FCC.topic][:data.n, ERRORS])
    return judge_errors(err, status, dt)


def judge_errors(err_dps: np.ndarray, status: str, dt: float) -> tuple[bool, float, float]:
    """The stability criterion on a rate tracking error history (n, 3) in deg/s."""
    tail = round(TAIL_S / dt)
    if status == "departed" or len(err_dps) < 2 * tail:
        return False, math.nan, math.nan
    last = tail_rms(err_dps, tail)
    before = tail_rms(err_dps, tail, offset=tail)
    growth = last / before if before > 0 else math.inf if last > 0 else 0.0
    stable = math.isfinite(last) and (
        last < FLOOR_DPS or (last < BOUND_DPS and growth <= GROWTH_LIMIT))
    return stable, last, growth


def median_tdm_estimate(tdm_by_axis) -> float | None:
    """Median BLSA time-delay margin estimate over each axis' windows after its first (which
    flies the initial gain); ``tdm_by_axis`` maps an axis to its windows' estimates in order."""
    values = [v for seq in tdm_by_axis.values() for v in list(seq)[1:]]
    m = finite_median(values)
    return m if math.isfinite(m) else None
