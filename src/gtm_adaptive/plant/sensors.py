"""What the flight-control computer reads from the aircraft, in one place.

The sensors read JSBSim's property tree (held nodes, no look-up per step) into the aircraft log
row (the truth) and give the FCC its measurements: ``omega = [p, q, r]`` (rad/s) and
``sigma = [alpha, beta, phi, throttle]`` (rad, rad, rad, norm), with optional seeded Gaussian
noise (off by default). With the aircraft's instruments on (``measured``, see
:mod:`~gtm_adaptive.plant.instruments`) a second block of properties, their measurements, is
read each step and the FCC's omega and sigma come from it; the truth row is logged as before.
A third block, ``logged``, is read into :attr:`Sensors.rows` for channels of their own (the
disturbance of :mod:`~gtm_adaptive.plant.atmosphere`).
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant.damage import CASES, DEFAULT_CASE

# Field of the aircraft channel -> JSBSim property (units in both names).
PROPERTIES = {
    "p_rad_s": "velocities/p-rad_sec",
    "q_rad_s": "velocities/q-rad_sec",
    "r_rad_s": "velocities/r-rad_sec",
    "alpha_rad": "aero/alpha-rad",
    "beta_rad": "aero/beta-rad",
    "phi_rad": "attitude/phi-rad",
    "theta_rad": "attitude/theta-rad",
    "psi_rad": "attitude/psi-rad",
    "vt_fps": "velocities/vt-fps",
    "altitude_ft": "position/h-sl-ft",
    "mach": "velocities/mach",
    "aileron_left_rad": "fcs/left-aileron-pos-rad",
    "aileron_right_rad": "fcs/right-aileron-pos-rad",
    "spoiler_left_rad": "fcs/left-spoiler-pos-rad",
    "spoiler_right_rad": "fcs/right-spoiler-pos-rad",
    "elevator_rad": "fcs/elevator-pos-rad",
    "stabilizer_rad": "fcs/stabilizer-pos-rad",
    "rudder_rad": "fcs/rudder-pos-rad",
    "throttle_norm": "fcs/throttle-pos-norm[0]",
    # the flown case's state property (Sensors); the default case's unless told
    "damage_norm": CASES[DEFAULT_CASE].state_property,
    "latitude_rad": "position/lat-geod-rad",
    "longitude_rad": "position/long-gc-rad",
}
assert tuple(PROPERTIES) == AIRCRAFT.fields

OMEGA = slice(0, 3)  # p, q, r in the aircraft row
SIGMA_INDEX = (AIRCRAFT.index("alpha_rad"), AIRCRAFT.index("beta_rad"),
               AIRCRAFT.index("phi_rad"), AIRCRAFT.index("throttle_norm"))


def sensor_noise(seed: int, steps: int, rate_noise_rad_s: float,
                 angle_noise_rad: float) -> np.ndarray:
    """Noise of the FCC's measurements for a whole flight, drawn up front.

    Returns
    -------
    ndarray, shape (steps, 7)
        Columns p, q, r (rad/s), alpha, beta, phi (rad), throttle (always 0).
    """
    rng = np.random.default_rng(seed)
    std = np.array([rate_noise_rad_s] * 3 + [angle_noise_rad] * 3 + [0.0])
    return rng.standard_normal((steps, 7)) * std


class Measurement:
    """The FCC's measurements of an aircraft row: ``omega`` and ``sigma``, with optional noise.

    Shared by every plant (the JSBSim aircraft, the linear rate model, a recorded flight), so
    that each gives the FCC the same measurements of the same truth.

    Parameters
    ----------
    noise : bool
        Add Gaussian noise to the FCC's measurements (not to the logged truth).
    seed : int
        Seed of the noise generator (a run is deterministic for a seed).
    rate_noise_rad_s, angle_noise_rad : float
        Standard deviations of the rate and angle noise.
    capacity : int
        Number of steps the noise is drawn for up front.

    Attributes
    ----------
    noisy : bool
        Whether noise is added (the measurement is then not the truth).
    """

    def __init__(self, *, noise: bool = False, seed: int = 0, rate_noise_rad_s: float = 0.0,
                 angle_noise_rad: float = 0.0, capacity: int = 0) -> None:
        self._sigma_index = list(SIGMA_INDEX)
        self.noisy = bool(noise)
        self._noise = None
        if noise:
            self._noise = sensor_noise(seed, capacity, rate_noise_rad_s, angle_noise_rad).tolist()
        self._k = 0

    @classmethod
    def of_scenario(cls, sensors, capacity: int) -> Measurement:
        """From a scenario's ``[sensors]`` table."""
        return cls(noise=sensors.noise, seed=sensors.seed,
                   rate_noise_rad_s=sensors.rate_noise_rad_s,
                   angle_noise_rad=sensors.angle_noise_rad, capacity=capacity)

    def measure(self, v: list[float]) -> tuple[list[float], tuple[float, float, float],
                                               tuple[float, float, float, float]]:
        """The measurement of this step's aircraft row ``v`` (in the order of :data:`PROPERTIES`).

        Returns
        -------
        values : list of float
            ``v`` itself, the aircraft log row (the truth).
        omega, sigma : tuple of float
            The FCC's measurements (with the step's noise when noise is on).
        """
        a, b, c, d = self._sigma_index
        if self._noise is None:
            self._k += 1
            return v, (v[0], v[1], v[2]), (v[a], v[b], v[c], v[d])
        n0, n1, n2, n3, n4, n5, n6 = self._noise[self._k]
        self._k += 1
        return v, (v[0] + n0, v[1] + n1, v[2] + n2), (v[a] + n3, v[b] + n4, v[c] + n5, v[d] + n6)


class Sensors:
    """Reads the aircraft state from JSBSim each step.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The running model.
    measurement : Measurement
        How the FCC's measurements are made of the row (noise).
    damage_property : str, optional
        The property read as ``damage_norm``: the state property of the damage case flown
        (default: that of :data:`~gtm_adaptive.plant.damage.DEFAULT_CASE`, the wing tip).
    measured : sequence of 6 str, optional
        The properties the FCC reads for p, q, r, alpha, beta, phi instead of the truth's (the
        aircraft's instruments); default: the truth.
    logged : sequence of (properties, convert), optional
        Further blocks read each step: ``convert(values)`` of each block's values goes into
        :attr:`rows`, in order.

    Attributes
    ----------
    rows : list of list of float
        The rows of the ``logged`` blocks at the current step.
    """

    def __init__(self, fdm, measurement: Measurement | None = None, *,
                 damage_property: str | None = None, measured=None, logged=()) -> None:
        manager = fdm.get_property_manager()
        props = dict(PROPERTIES)
        if damage_property is not None:
            props["damage_norm"] = damage_property
        self._nodes = [manager.get_node(prop, False) for prop in props.values()]
        missing = [p for p, n in zip(props.values(), self._nodes) if n is None]
        if missing:
            raise RuntimeError(f"aircraft lacks sensed properties: {', '.join(missing)}")
        self._getters = [n.get_double_value for n in self._nodes]
        self._measure = (measurement or Measurement()).measure
        self._measured = None
        if measured is not None:
            index = (0, 1, 2, *SIGMA_INDEX[:3])
            self._measured = list(zip(index, self._held(manager, measured)))
        self._logged = [(self._held(manager, props), convert) for props, convert in logged]
        self.rows: list[list[float]] = [[] for _ in self._logged]
        if self._measured is not None or self._logged:
            self.sample = self._sample_more

    @staticmethod
    def _held(manager, properties) -> list:
        nodes = [manager.get_node(prop, False) for prop in properties]
        missing = [p for p, n in zip(properties, nodes) if n is None]
        if missing:
            raise RuntimeError(f"aircraft lacks sensed properties: {', '.join(missing)}")
        return [n.get_double_value for n in nodes]

    def sample(self) -> tuple[list[float], tuple[float, float, float],
                              tuple[float, float, float, float]]:
        """Read the aircraft state of the current step: ``(values, omega, sigma)`` as
        :meth:`Measurement.measure` returns them."""
        return self._measure([get() for get in self._getters])

    def _sample_more(self) -> tuple[list[float], tuple[float, float, float],
                                    tuple[float, float, float, float]]:
        """:meth:`sample` with the instruments' block and the logged blocks."""
        v = [get() for get in self._getters]
        for i, (getters, convert) in enumerate(self._logged):
            self.rows[i] = convert([get() for get in getters])
        if self._measured is None:
            return self._measure(v)
        m = list(v)
        for i, get in self._measured:
            m[i] = get()
        _, omega, sigma = self._measure(m)
        return v, omega, sigma
