"""The GTM-like twin-jet in JSBSim as a plant: the FDM, its sensors and its actuators together.

:meth:`JSBSimAircraft.reset` loads the aircraft, sets the scenario's aircraft properties and its
instruments, arms the damage case, trims, then puts the aircraft in the scenario's air (steady
wind, turbulence: :mod:`~gtm_adaptive.plant.atmosphere`); :meth:`JSBSimAircraft.step` writes the
command (and, at their steps, a gust's start or the wind of a ramp), runs one JSBSim step and
reads the sensors. The damage happens inside the aircraft (its JSBSim systems watch the sim time),
so the plant only arms it.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from gtm_adaptive.flightdata import ATMOSPHERE
from gtm_adaptive.plant import atmosphere as air
from gtm_adaptive.plant import damage as damage_cases
from gtm_adaptive.plant.actuators import Actuators
from gtm_adaptive.plant.instruments import MEASURED, SIGNALS, Instruments
from gtm_adaptive.plant.model import FlightCondition, load_fdm
from gtm_adaptive.plant.sensors import TRUTH_SOURCE, Measurement, Sensors
from gtm_adaptive.plant.trim import trim

#: The :data:`~gtm_adaptive.flightdata.ATMOSPHERE` row of the values of
#: :data:`~gtm_adaptive.plant.atmosphere.READ` (``wn, we, wd, tn, te, td, un, ue, ud, p, q, r``:
#: the wind, the total wind, the turbulence and its rates), as terms of
#: :func:`~gtm_adaptive.plant.sensors.channel_row`: the 1 - cos gust is the total wind less the
#: wind and the turbulence.
DISTURBANCE_TERMS = ((1,), (2,), (3,), (4, -1, -7), (5, -2, -8), (6, -3, -9), (7,), (8,), (9,),
                     (10,), (11,), (12,))


class JSBSimAircraft:
    """The JSBSim aircraft as a plant (:class:`gtm_adaptive.plant.base.Plant`).

    Parameters
    ----------
    dt : float
        Step (s), JSBSim's integration step.
    condition : FlightCondition
        Where it is trimmed.
    properties : mapping of str to float
        Aircraft properties to write before the trim (actuator bandwidth, rate limits).
    damage : Damage, optional
        The damage case flown, happening at ``damage_time_s`` (none if omitted).
    damage_time_s : float
        Simulation time of the damage.
    measurement : Measurement, optional
        The FCC's measurements (noise); default: exact.
    atmosphere : Atmosphere, optional
        The air flown in; default: still.
    instruments : Instruments, optional
        The aircraft's instruments the FCC reads (``Systems/sensors.xml``); default: none, the
        FCC reads the truth.

    Attributes
    ----------
    fdm : jsbsim.FGFDMExec
        The running executive (after :meth:`reset`).
    trim : TrimResult
        The trim the flight starts from.
    delta_max : numpy.ndarray, shape (3,)
        Command limits (rad), read from the aircraft.
    sensors, actuators :
        The property-tree edges (:mod:`~gtm_adaptive.plant.sensors`,
        :mod:`~gtm_adaptive.plant.actuators`).
    channels : tuple of ChannelSpec
        Its step channels beyond the aircraft row (the disturbance's, when the air is not
        still); :attr:`channel_terms` makes their rows of :attr:`row`
        (:func:`~gtm_adaptive.plant.sensors.channel_row`).
    row : ndarray
        The row of the current step (the sensors' row, filled in place each step).
    measurement : Measurement
        The FCC's measurements of the row.
    measures_truth : bool
        Whether the FCC's measurement is the truth row (no instruments, no noise).
    """

    name = "jsbsim"

    def __init__(self, *, dt: float, condition: FlightCondition,
                 properties: Mapping[str, float] = (), damage=None, damage_time_s: float = 0.0,
                 measurement: Measurement | None = None, atmosphere=None,
                 instruments: Instruments | None = None) -> None:
        self.dt = float(dt)
        self.condition = condition
        self.properties = dict(properties)
        self.damage = damage
        self.damage_time_s = float(damage_time_s)
        self.measurement = measurement or Measurement()
        self.atmosphere = atmosphere if atmosphere is not None else air.Atmosphere()
        self.instruments = instruments
        self.channels = () if self.atmosphere.still else (ATMOSPHERE,)
        self.measures_truth = instruments is None and not self.measurement.noisy
        self.channel_terms: tuple = ()
        self.row = None
        self.fdm = None
        self.trim = None
        self.delta_max = None

    def reset(self) -> np.ndarray:
        """Load, arm the damage, trim, put the aircraft in its air; the row of the trimmed
        aircraft."""
        self.fdm = fdm = load_fdm(self.dt)
        for name, value in self.properties.items():
            fdm[name] = value
        if self.instruments is not None:  # before the trim: its last step measures the trim
            for name, value in self.instruments.properties().items():
                fdm[name] = value
        damage_cases.arm(fdm, self.damage, self.damage_time_s if self.damage else None)
        self.trim = trim(fdm, self.condition)
        atmosphere = self.atmosphere
        self._schedule = {}
        if not atmosphere.still:  # after the trim, which is in still air
            air.put_in_wind(fdm, *atmosphere.wind.steady_ned_fps)
            for name, value in atmosphere.turbulence.properties().items():
                fdm[name] = value
            self._schedule = atmosphere.schedule(self.dt)
        case = self.damage.case if self.damage is not None else damage_cases.get_case(
            damage_cases.DEFAULT_CASE)
        self.sensors = Sensors(
            fdm, damage_property=case.state_property,
            measured=([MEASURED[s] for s in SIGNALS] if self.instruments is not None else None),
            logged=((air.READ, DISTURBANCE_TERMS),) if self.channels else ())
        self.measurement.source = np.array(self.sensors.measured_source or TRUTH_SOURCE,
                                           dtype=float)
        self.channel_terms = self.sensors.channel_terms
        self.row = self.sensors.row
        self.actuators = Actuators(fdm)
        self.delta_max = self.actuators.delta_max
        self._write = self.actuators.write
        self._write_normalised = self.actuators.write_normalised
        self._run = fdm.run
        self._sample = self.sensors.sample
        self._k = 0
        if self._schedule:
            self.step = self._step_scheduled
        else:
            self.__dict__.pop("step", None)
        return self._sample()

    def step(self, delta) -> np.ndarray:
        """Write ``delta`` (rad), run one JSBSim step, read the sensors into :attr:`row`."""
        self._write(delta)
        self._run()
        return self._sample()

    def step_normalised(self, a: float, e: float, r: float) -> np.ndarray:
        """:meth:`step` with the command given as the aircraft's normalised inputs (the closed
        loop's kernel normalises it, :func:`~gtm_adaptive.plant.actuators.normalised`)."""
        if self._schedule:
            writes = self._schedule.get(self._k)
            if writes is not None:
                fdm = self.fdm
                for name, value in writes.items():
                    fdm[name] = value
            self._k += 1
        self._write_normalised(a, e, r)
        self._run()
        return self._sample()

    def _step_scheduled(self, delta) -> np.ndarray:
        """:meth:`step` with the atmosphere's writes of this step (a gust's start, a ramp)."""
        writes = self._schedule.get(self._k)
        if writes is not None:
            fdm = self.fdm
            for name, value in writes.items():
                fdm[name] = value
        self._k += 1
        self._write(delta)
        self._run()
        return self._sample()
