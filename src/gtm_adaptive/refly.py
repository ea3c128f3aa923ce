"""Re-fly a recorded flight's FCC open loop on its recorded sensor data.

The flight-control computer of the recorded scenario (rebuilt from the resolved scenario in the
log, with the nominal model linearised anew) is stepped on the recorded aircraft state, row by
row, and its surface commands are compared with the recorded ones. An unchanged build gives a
largest difference of exactly 0: the FCC is deterministic and the log keeps every float exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gtm_adaptive.fcc.computer import FlightControlComputer
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, FCC
from gtm_adaptive.sensors import OMEGA, SIGMA_INDEX, sensor_noise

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


def refly(scenario, data) -> ReflyResult:
    """Step the scenario's FCC on ``data``'s recorded sensors; compare its commands.

    Parameters
    ----------
    scenario : Scenario
        The recorded scenario (as resolved in the log).
    data : FlightData
        The recorded flight.
    """
    from gtm_adaptive.actuators import SCALES
    from gtm_adaptive.flight import fcc_parameters, nominal_model
    from gtm_adaptive.plant import load_fdm

    model = nominal_model(scenario)
    fdm = load_fdm(1.0 / scenario.rate_hz)
    delta_max = np.array([fdm.get_property_value(name) for name in SCALES])
    fcc = FlightControlComputer(fcc_parameters(scenario), model, delta_max)
    n = data.n
    ac = data.arrays[AIRCRAFT.topic]
    recorded = data.arrays[FCC.topic][:n, CMD]
    commands = data.arrays[FCC.topic][:n, 0:3]
    fcc_row = np.zeros(len(FCC.fields))
    ad_row = np.zeros(len(ADAPTIVE.fields))
    sigma_index = list(SIGMA_INDEX)
    s = scenario.sensors
    noise = (sensor_noise(s.seed, n, s.rate_noise_rad_s, s.angle_noise_rad) if s.noise
             else None)
    diffs = np.zeros(n)
    for k in range(n):
        omega = ac[k, OMEGA].copy()
        sigma = ac[k, sigma_index]
        if noise is not None:
            omega += noise[k, :3]
            sigma += noise[k, 3:]
        delta = fcc.step(commands[k], omega, sigma, fcc_row, ad_row)
        diffs[k] = np.max(np.abs(delta - recorded[k]))
    nz = np.flatnonzero(diffs)
    first = int(nz[0]) if nz.size else None
    return ReflyResult(n, float(diffs.max()) if n else 0.0, first,
                       float(data.t[first]) if first is not None else None)
