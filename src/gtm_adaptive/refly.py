"""Re-fly a recorded flight's FCC open loop on its recorded sensor data.

The flight-control computer of the recorded scenario (rebuilt from the resolved scenario in the
log, with the nominal model linearised anew) flies the closed loop of
:class:`gtm_adaptive.flight.Flight` against a :class:`~gtm_adaptive.plant.recorded.RecordedPlant`:
each step it sees the recorded aircraft row (and the scenario's noise, from its seed; or the
recorded measurements, when the log holds them), and its surface commands are compared with the
recorded ones. An unchanged build gives a largest
difference of exactly 0: the FCC is deterministic and the log keeps every float exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gtm_adaptive.flightdata import AIRCRAFT, FCC, MEASURED
from gtm_adaptive.plant.recorded import RecordedPlant
from gtm_adaptive.plant.sensors import Measurement

CMD = slice(FCC.index("delta_a_cmd_rad"), FCC.index("delta_r_cmd_rad") + 1)


@dataclass(frozen=True)
class ReflyResult:
    """Outcome of :func:`refly`."""

    steps: int
    max_abs_diff_rad: float
    first_diff_step: int | None
    first_diff_t_s: float | None

    def as_dict(self) -> dict:
        return {"steps": self.steps, "max_abs_diff_rad": self.max_abs_diff_rad,
                "first_diff_step": self.first_diff_step, "first_diff_t_s": self.first_diff_t_s}


def refly(scenario, data, delta_max=None) -> ReflyResult:
    """Step the scenario's FCC on ``data``'s recorded sensors; compare its commands.

    Parameters
    ----------
    scenario : Scenario
        The recorded scenario (as resolved in the log).
    data : FlightData
        The recorded flight.
    delta_max : array_like, shape (3,), optional
        The recorded aircraft's command limits (rad); default: read from the aircraft.
    """
    from gtm_adaptive.flight import Flight

    if delta_max is None:
        from gtm_adaptive.plant import load_fdm
        from gtm_adaptive.plant.actuators import command_limits_rad

        delta_max = command_limits_rad(load_fdm(scenario.dt_s))

    n = data.n
    if n == 0:
        return ReflyResult(0, 0.0, None, None)
    measured = data.arrays[MEASURED.topic][:n] if data.has(MEASURED) else None
    plant = RecordedPlant(data.arrays[AIRCRAFT.topic][:n], delta_max,
                          Measurement() if measured is not None
                          else Measurement.of_scenario(scenario.sensors, n), measured)
    flight = Flight(scenario, plant=plant)
    flight.reset()
    for _ in range(n):
        if flight.step().status != "running":
            break
    m = flight.data.n
    diffs = np.zeros(n)
    diffs[:m] = np.max(np.abs(flight.data.arrays[FCC.topic][:m, CMD]
                              - data.arrays[FCC.topic][:m, CMD]), axis=1)
    diffs[m:] = np.inf  # the re-flown loop ended before the recording did
    nz = np.flatnonzero(diffs)
    first = int(nz[0]) if nz.size else None
    return ReflyResult(n, float(diffs.max()), first,
                       float(data.t[first]) if first is not None else None)
