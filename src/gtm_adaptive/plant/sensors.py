"""What the flight-control computer reads from the aircraft, in one place.

The sensors read JSBSim's property tree, through held nodes in one pass per step, into the
plant's *row*: the aircraft log row (the truth, :data:`PROPERTIES`), then the properties of the
aircraft's instruments if it flies on them (their JSBSim ``<sensor>`` outputs, see
:mod:`~gtm_adaptive.plant.instruments`), then any further blocks logged in channels of their
own (the disturbance of :mod:`~gtm_adaptive.plant.atmosphere`). The FCC's measurements
``omega = [p, q, r]`` (rad/s) and ``sigma = [alpha, beta, phi, throttle]`` (rad, rad, rad,
norm) are columns of that row (:class:`Measurement`: the truth's own columns by default, or the
instruments'), with optional seeded Gaussian noise (off by default); the kernel :func:`measure`
takes them out of the row each step, and :func:`channel_row` makes a logged block's channel
row of it."""

from __future__ import annotations

import struct

import numpy as np

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.jit import kernel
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


#: The FCC's measurements as they are named in the aircraft row.
MEASURED = ("p_rad_s", "q_rad_s", "r_rad_s", "alpha_rad", "beta_rad", "phi_rad", "throttle_norm")
#: Their columns in the aircraft row: the measurement of the truth.
TRUTH_SOURCE = tuple(AIRCRAFT.index(f) for f in MEASURED)


@kernel
def measure(row, source, noise, k, meas):
    """The FCC's measurements of step ``k``: ``meas[i] = row[source[i]]``, plus ``noise[k, i]``
    when the noise table has a row ``k`` (``meas`` written: ``omega``, then ``sigma``)."""
    if k < noise.shape[0]:
        for i in range(meas.shape[0]):
            meas[i] = row[int(source[i])] + noise[k, i]
    else:
        for i in range(meas.shape[0]):
            meas[i] = row[int(source[i])]


class Measurement:
    """The FCC's measurements of a plant's row: ``omega`` and ``sigma``, with optional noise.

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
    source : sequence of 7 int, optional
        The columns of the plant's row measured as p, q, r, alpha, beta, phi, throttle (default
        :data:`TRUTH_SOURCE`, the truth's own).

    Attributes
    ----------
    source : ndarray, shape (7,)
        The measured columns.
    noise : ndarray, shape (steps, 7)
        The noise of each step (no rows without noise).
    noisy : bool
        Whether noise is added (the measurement is then not the truth).
    """

    def __init__(self, *, noise: bool = False, seed: int = 0, rate_noise_rad_s: float = 0.0,
                 angle_noise_rad: float = 0.0, capacity: int = 0, source=TRUTH_SOURCE) -> None:
        self.source = np.array(source, dtype=float)
        self.noisy = bool(noise)
        self.noise = (sensor_noise(seed, capacity, rate_noise_rad_s, angle_noise_rad) if noise
                      else np.zeros((0, len(MEASURED))))

    @classmethod
    def of_scenario(cls, sensors, capacity: int) -> Measurement:
        """From a scenario's ``[sensors]`` table."""
        return cls(noise=sensors.noise, seed=sensors.seed,
                   rate_noise_rad_s=sensors.rate_noise_rad_s,
                   angle_noise_rad=sensors.angle_noise_rad, capacity=capacity)

    def measure(self, row, k: int) -> tuple[tuple[float, float, float],
                                            tuple[float, float, float, float]]:
        """The measurement ``(omega, sigma)`` of step ``k`` from the plant's ``row``."""
        meas = np.zeros(len(MEASURED))
        measure(np.asarray(row, dtype=float), self.source, self.noise, k, meas)
        m = meas.tolist()
        return (m[0], m[1], m[2]), (m[3], m[4], m[5], m[6])


@kernel
def channel_row(row, terms, out):
    """A channel's row of the plant's ``row`` (``out`` written): column ``i`` is the signed sum
    of the row's columns ``terms[i]`` names, left to right (1-based, negative to subtract, 0
    for none; the first term is added)."""
    for i in range(terms.shape[0]):
        acc = row[int(terms[i, 0]) - 1]
        for t in range(1, terms.shape[1]):
            c = int(terms[i, t])
            if c > 0:
                acc = acc + row[c - 1]
            elif c < 0:
                acc = acc - row[-c - 1]
        out[i] = acc


def terms_table(terms, offset: int) -> np.ndarray:
    """The ``terms`` of :func:`channel_row` for a block of the row at ``offset``: one tuple of
    signed 1-based block columns per channel column (``(4, -1, -7)``: the 4th less the 1st less
    the 7th)."""
    width = max(len(t) for t in terms)
    table = np.zeros((len(terms), width))
    for i, t in enumerate(terms):
        if not t or t[0] <= 0:
            raise ValueError(f"channel column {i}: its first term must be a column to add")
        for j, c in enumerate(t):
            table[i, j] = c + offset if c > 0 else c - offset
    return table


class Sensors:
    """Reads the aircraft's row from JSBSim each step.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The running model.
    damage_property : str, optional
        The property read as ``damage_norm``: the state property of the damage case flown
        (default: that of :data:`~gtm_adaptive.plant.damage.DEFAULT_CASE`, the wing tip).
    measured : sequence of 6 str, optional
        The properties the FCC reads for p, q, r, alpha, beta, phi instead of the truth's (the
        aircraft's instruments), read after the truth; the throttle is the truth's. The
        :class:`Measurement` then takes its ``source`` from :attr:`measured_source`. None: the
        FCC measures the truth.
    logged : sequence of (properties, terms), optional
        Further blocks read each step, after the others, each logged in a channel of its own
        whose row is made of the block by :func:`channel_row` with ``terms``
        (:func:`terms_table`); :attr:`channel_terms` holds their tables.

    Attributes
    ----------
    row : ndarray
        The row of the current step: :data:`PROPERTIES`, then the ``measured`` block, then the
        ``logged`` blocks.
    measured_source : tuple of int or None
        The columns of the row the FCC measures as p, q, r, alpha, beta, phi, throttle.
    channel_terms : tuple of ndarray
        The :func:`channel_row` table of each ``logged`` block.
    """

    def __init__(self, fdm, *, damage_property: str | None = None, measured=None,
                 logged=()) -> None:
        manager = fdm.get_property_manager()
        props = list(PROPERTIES.values())
        if damage_property is not None:
            props[AIRCRAFT.index("damage_norm")] = damage_property
        self.measured_source = None
        if measured is not None:
            if len(measured) != len(MEASURED) - 1:
                raise ValueError(f"the instruments give {len(MEASURED) - 1} properties "
                                 f"({', '.join(MEASURED[:-1])}), got {len(measured)}")
            start = len(props)
            self.measured_source = (*range(start, start + len(measured)),
                                    AIRCRAFT.index("throttle_norm"))
            props += list(measured)
        terms = []
        for block, block_terms in logged:
            terms.append(terms_table(block_terms, len(props)))
            props += list(block)
        self.channel_terms = tuple(terms)
        self._nodes = [manager.get_node(prop, False) for prop in props]
        missing = [p for p, n in zip(props, self._nodes) if n is None]
        if missing:
            raise RuntimeError(f"aircraft lacks sensed properties: {', '.join(missing)}")
        self._getters = [n.get_double_value for n in self._nodes]
        self.row = np.zeros(len(props))
        self._pack = struct.Struct(f"={len(props)}d").pack_into

    def sample(self) -> np.ndarray:
        """Read the aircraft's row of the current step into :attr:`row` (and return it)."""
        row = self.row
        self._pack(row, 0, *[get() for get in self._getters])
        return row
