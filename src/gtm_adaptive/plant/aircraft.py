"""The GTM-like twin-jet in JSBSim as a plant: the FDM, its sensors and its actuators together.

:meth:`JSBSimAircraft.reset` loads the aircraft, sets the scenario's aircraft properties, arms the
damage case and trims; :meth:`JSBSimAircraft.step` writes the command, runs one JSBSim step and
reads the sensors. The damage happens inside the aircraft (its JSBSim systems watch the sim time),
so the plant only arms it.
"""

from __future__ import annotations

from collections.abc import Mapping

from gtm_adaptive.plant import damage as damage_cases
from gtm_adaptive.plant.actuators import Actuators
from gtm_adaptive.plant.base import Measured
from gtm_adaptive.plant.model import FlightCondition, load_fdm
from gtm_adaptive.plant.sensors import Measurement, Sensors
from gtm_adaptive.plant.trim import trim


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
    """

    name = "jsbsim"

    def __init__(self, *, dt: float, condition: FlightCondition,
                 properties: Mapping[str, float] = (), damage=None, damage_time_s: float = 0.0,
                 measurement: Measurement | None = None) -> None:
        self.dt = float(dt)
        self.condition = condition
        self.properties = dict(properties)
        self.damage = damage
        self.damage_time_s = float(damage_time_s)
        self.measurement = measurement or Measurement()
        self.fdm = None
        self.trim = None
        self.delta_max = None

    def reset(self) -> Measured:
        """Load, arm the damage, trim; the measurement of the trimmed aircraft."""
        self.fdm = fdm = load_fdm(self.dt)
        for name, value in self.properties.items():
            fdm[name] = value
        damage_cases.arm(fdm, self.damage, self.damage_time_s if self.damage else None)
        self.trim = trim(fdm, self.condition)
        case = self.damage.case if self.damage is not None else damage_cases.get_case(
            damage_cases.DEFAULT_CASE)
        self.sensors = Sensors(fdm, self.measurement, damage_property=case.state_property)
        self.actuators = Actuators(fdm)
        self.delta_max = self.actuators.delta_max
        self._write = self.actuators.write
        self._run = fdm.run
        self._sample = self.sensors.sample
        return self._sample()

    def step(self, delta) -> Measured:
        """Write ``delta`` (rad), run one JSBSim step, read the sensors."""
        self._write(delta)
        self._run()
        return self._sample()
