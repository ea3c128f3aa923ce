"""The flight-control computer's instruments, built in the aircraft (``Systems/sensors.xml``).

Each signal the FCC reads of the aircraft's motion is measured inside JSBSim as
``truth + std n + bias`` with ``n`` a JSBSim ``<sensor>``'s unit white noise (one draw per step,
its own seed): the body rates p, q, r and the bank phi as the inertial unit gives them, the
angle of attack and the sideslip as the air-data vanes do. The throttle is the FCC's own
command and is read as it is.

:data:`GTM_T2` holds GTM DesignSim's figures for the T2 subscale aircraft, estimated from its
flight data (``NoiseParams_T2.m``: the MIDG inertial unit for p, q, r and phi, the air data for
alpha and beta): standard deviations of the white noise and biases, in degrees and deg/s as
the source gives them. ``sensors.model = "gtm_t2"`` flies them, each figure replaceable by its
own scenario key.

Timing: JSBSim runs the flight-control system between integrating the state and computing the
aerodynamic angles, so after a step the measured rates and bank are of that step's state and
the measured alpha and beta of the state one step before (a sensor delay of one frame).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

#: The measured signals, in the order of the FCC's omega and the first three of its sigma.
SIGNALS = ("p", "q", "r", "alpha", "beta", "phi")
#: The JSBSim unit suffix of each signal.
UNIT = {"p": "rad_sec", "q": "rad_sec", "r": "rad_sec", "alpha": "rad", "beta": "rad",
        "phi": "rad"}
#: The measurement of each signal (the output of its chain in ``Systems/sensors.xml``).
MEASURED = {s: f"sensors/{s}-{UNIT[s]}" for s in SIGNALS}
ENABLED = "sensors/enabled"

#: GTM DesignSim's T2 figures (``NoiseParams_T2.m``): white-noise standard deviation and bias
#: of each signal, deg or deg/s. p, q, r, phi from the MIDG; alpha, beta from the air-data vanes.
GTM_T2 = {
    "noise": {"p": 0.5350, "q": 0.4737, "r": 0.3397, "alpha": 0.031, "beta": 0.033,
              "phi": 0.02},
    "bias": {"p": -0.0057, "q": -0.0115, "r": -0.0286, "alpha": 0.0, "beta": 0.0, "phi": 0.0},
}
#: The instrument presets of ``sensors.model`` (``"ideal"``: the FCC reads the truth).
MODELS = ("ideal", "gtm_t2")


def signal_seeds(seed: int) -> dict[str, int]:
    """The seed of each signal's noise, drawn from ``seed`` (``numpy.random.SeedSequence``):
    distinct streams, each a JSBSim ``int`` (0 .. 2**31 - 1)."""
    words = np.random.SeedSequence(int(seed)).generate_state(len(SIGNALS), dtype=np.uint32)
    return {s: int(w) & 0x7FFFFFFF for s, w in zip(SIGNALS, words.tolist())}


@dataclass(frozen=True)
class Instruments:
    """The errors of the FCC's instruments: noise standard deviation and bias of each signal
    (radians and rad/s), and the seed their noise is drawn from."""

    noise: Mapping[str, float]
    bias: Mapping[str, float]
    seed: int = 0

    @classmethod
    def from_degrees(cls, noise_deg: Mapping[str, float], bias_deg: Mapping[str, float],
                     seed: int = 0) -> Instruments:
        """From figures in degrees and deg/s (as :data:`GTM_T2` and the scenario keys)."""
        rad = math.radians
        return cls({s: rad(noise_deg[s]) for s in SIGNALS}, {s: rad(bias_deg[s]) for s in SIGNALS},
                   int(seed))

    def properties(self) -> dict[str, float]:
        """The properties that set the instruments (written after the trim)."""
        out = {ENABLED: 1.0}
        seeds = signal_seeds(self.seed)
        for s in SIGNALS:
            out[f"sensors/{s}/noise-std-{UNIT[s]}"] = float(self.noise[s])
            out[f"sensors/{s}/bias-{UNIT[s]}"] = float(self.bias[s])
            out[f"sensors/{s}/unit-noise/randomseed"] = float(seeds[s])
        return out
