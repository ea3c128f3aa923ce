"""The signals of a flight, by channel, in preallocated arrays.

A flight writes one row per step into each per-step channel (:class:`FlightData`); sinks (the
MCAP logger, the Rerun viewer) are handed ranges of finished rows in batches, and replay fills the
same structure from a recording. Field names carry their units: ``_rad``, ``_rad_s``, ``_norm``,
``_ft``, ``_fps``; the FCC works in radians and rad/s throughout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

AXES = ("p", "q", "r")


@dataclass(frozen=True)
class ChannelSpec:
    """One logged channel: a topic and its float fields, one message per step (or per window)."""

    topic: str
    fields: tuple[str, ...]
    description: str

    def index(self, name: str) -> int:
        return self.fields.index(name)


def _axes(prefix: str, suffix: str) -> tuple[str, ...]:
    return tuple(f"{prefix}_{a}_{suffix}" for a in AXES)


AIRCRAFT = ChannelSpec(
    "/aircraft",
    (
        "p_rad_s", "q_rad_s", "r_rad_s",
        "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad",
        "vt_fps", "altitude_ft", "mach",
        "aileron_left_rad", "aileron_right_rad", "spoiler_left_rad", "spoiler_right_rad",
        "elevator_rad", "stabilizer_rad", "rudder_rad", "throttle_norm",
        "damage_norm",
    ),
    "Aircraft state from JSBSim: body rates, aerodynamic angles, attitude, airspeed, altitude, "
    "surface positions, throttle and damage state",
)

FCC = ChannelSpec(
    "/fcc",
    _axes("cmd", "rad_s") + _axes("ref", "rad_s") + _axes("err", "rad_s")
    + _axes("ue", "rad_s2") + _axes("uad", "rad_s2")
    + ("delta_a_cmd_rad", "delta_e_cmd_rad", "delta_r_cmd_rad")
    + ("delta_a_rad", "delta_e_rad", "delta_r_rad"),
    "Flight-control computer: rate command (omega_c), reference (omega_m), tracking error "
    "(omega_e = omega_m - omega), PI output u_e, adaptive signal u_ad, surface commands as computed "
    "and as they reach the aircraft after the transport delay",
)

ADAPTIVE = ChannelSpec(
    "/adaptive",
    tuple(f"gamma_{a}" for a in AXES)
    + tuple(f"wnorm_{a}" for a in AXES) + ("beta_sq",),
    "Adaptive law state: adaptive gain Gamma per axis, Frobenius norm of each axis' weights, "
    "and beta'beta of the basis",
)

TUNER_FIELDS = ("alpha0", "gamma", "gamma_alpha0", "pm_est_deg", "tdm_est_s", "wg_rad_s")


def tuner_spec(axis: str) -> ChannelSpec:
    """Channel of one tuned axis: one message per BLSA time window."""
    return ChannelSpec(
        f"/tuner/{axis}",
        TUNER_FIELDS,
        f"BLSA metrics tuner, {axis} axis, one message per window: window mean alpha0 of "
        "beta'beta, the adaptive gain in effect in the window, their product, the ideal open "
        "loop's phase margin, time-delay margin and gain-crossover frequency",
    )


STEP_CHANNELS = (AIRCRAFT, FCC, ADAPTIVE)


@dataclass
class FlightData:
    """Per-step signals of one flight: ``t`` (s) and one 2-D array per step channel.

    Parameters
    ----------
    capacity : int
        Number of steps the arrays can hold (a flight's ``duration_s * rate_hz`` plus one).
    """

    capacity: int
    t: np.ndarray = field(init=False)
    arrays: dict[str, np.ndarray] = field(init=False)
    windows: dict[str, list[tuple[float, dict]]] = field(init=False)  # axis -> [(t_end, record)]
    events: list[tuple[float, str, dict]] = field(init=False)
    n: int = field(init=False, default=0)  # number of complete rows

    def __post_init__(self) -> None:
        self.t = np.full(self.capacity, np.nan)
        self.arrays = {c.topic: np.full((self.capacity, len(c.fields)), np.nan)
                       for c in STEP_CHANNELS}
        self.windows = {}
        self.events = []

    def column(self, spec: ChannelSpec, name: str) -> np.ndarray:
        """One field of a step channel over the complete rows (a view)."""
        return self.arrays[spec.topic][: self.n, spec.index(name)]

    def times(self) -> np.ndarray:
        return self.t[: self.n]
